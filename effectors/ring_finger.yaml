name: ring-finger
description: >
  Vertical cylindrical finger for ring-type cages (scissors paper): 8 mm
  diameter, 120 mm long, hung from a palm through a handle hole.
shape: {primitive: {type: cylinder, radius: 0.004, height: 0.12}}
