name: half-cylinder-long
description: Open half-cylinder (trough), 25 mm inner radius, 300 mm long, 4 mm wall. Long enough that an edge of the example objects cannot reach its open ends while held, which the edge-edge analytic bound needs.
kind: half_cylinder
params: {radius: 0.025, length: 0.3, wall: 0.004}
