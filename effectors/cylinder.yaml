name: cylinder
description: Solid cylindrical effector, 15 mm radius, 150 mm long, touching with its side.
kind: cylinder
params: {radius: 0.015, length: 0.15}
