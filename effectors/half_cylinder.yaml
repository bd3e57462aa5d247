name: half-cylinder
description: Open half-cylinder (trough), 25 mm inner radius, 150 mm long, 4 mm wall; an edge lies along its inner bottom line.
kind: half_cylinder
params: {radius: 0.025, length: 0.15, wall: 0.004}
