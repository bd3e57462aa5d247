name: torus-ring
description: Torus ring like the whole-arm grasping paper's, 46 mm inner (hole) radius, 10 mm tube radius.
kind: torus_ring
params: {inner_radius: 0.046, tube_radius: 0.01}
