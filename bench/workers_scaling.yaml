# 12 fixed-budget queries (no escape: each uses its whole budget).
units: m
planner: {name: RRT, time_limit: 0.5, trials: 4, seed: 1}
objects:
  ring: {primitive: {type: torus, major_radius: 0.04, minor_radius: 0.008}}
cages:
  - name: ring
    object: ring
    object_pose: {position: [0, 0, 0.008]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      - {name: finger, primitive: {type: cylinder, radius: 0.004, height: 0.15}, pose: {position: [0, 0, 0.075]}, direction: [0, 0, 1]}
      - {name: palm, primitive: {type: box, extents: [0.3, 0.3, 0.01]}, pose: {position: [0, 0, 0.155]}}
    separation: {values: [0.010, 0.012, 0.014]}
