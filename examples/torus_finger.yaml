# A torus (ring) lying on a table, a finger through its hole hanging from a
# palm. s is the fingertip height above the table. Analytic answer: the ring
# can slip out under the fingertip iff s exceeds the tube diameter, 16 mm.
units: m
planner: {name: [RRT, RRTConnect, KPIECE1], checks: 115000, time_limit: 10, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
objects:
  ring: {primitive: {type: torus, major_radius: 0.04, minor_radius: 0.008}}
cages:
  - name: ring-under-fingertip
    type: custom
    object: ring
    object_pose: {position: [0, 0, 0.008]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      # finger from z = s to z = 0.15 (its centre moves up by s/2 while it shortens: modelled
      # as a fixed-length finger whose lower end is at s, sliding up through the palm)
      - {name: finger, primitive: {type: cylinder, radius: 0.004, height: 0.15}, pose: {position: [0, 0, 0.075]}, direction: [0, 0, 1]}
      - {name: palm, primitive: {type: box, extents: [0.3, 0.3, 0.01]}, pose: {position: [0, 0, 0.155]}}
    contact_separation: 0.0
    analytic: {escape_threshold: 0.016}
    separation: {start: 0.010, stop: 0.024, step: 0.002}
    search: sweep
  - name: ring-under-fingertip-bisect
    type: custom
    object: ring
    object_pose: {position: [0, 0, 0.008]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      - {name: finger, primitive: {type: cylinder, radius: 0.004, height: 0.15}, pose: {position: [0, 0, 0.075]}, direction: [0, 0, 1]}
      - {name: palm, primitive: {type: box, extents: [0.3, 0.3, 0.01]}, pose: {position: [0, 0, 0.155]}}
    contact_separation: 0.0
    analytic: {escape_threshold: 0.016}
    separation: {start: 0.010, stop: 0.024, step: 0.002}
    search: bisect
    tolerance: 0.0005
