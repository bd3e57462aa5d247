name: hemispherical-cup
description: Hemispherical cup, 30 mm inner radius, 4 mm wall; a vertex rests at its inner pole.
kind: hemispherical_cup
params: {radius: 0.03, wall: 0.004}
