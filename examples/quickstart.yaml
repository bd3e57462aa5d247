# Quickstart: a sphere (radius 20 mm) lying on a table among four vertical
# pins (radius 5 mm) under a palm. Each pin sits at distance s from the
# centre, so the gap between neighbouring pins' surfaces is s*sqrt(2) - 10 mm.
# Analytic answer: the sphere escapes iff that gap exceeds its 40 mm
# diameter, i.e. iff s > 50 mm / sqrt(2) = 35.36 mm.
units: mm
planner: {checks: 150000, time_limit: 10, trials: 2, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
objects:
  ball: {primitive: {type: sphere, radius: 20}}
cages:
  - name: sphere-four-pins
    type: custom
    object: ball
    object_pose: {position: [0, 0, 20]}
    environment:
      - {name: table, primitive: {type: box, extents: [400, 400, 20]}, pose: {position: [0, 0, -10]}}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [1, 0, 0]}
      - {name: pin2, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, 1, 0]}
      - {name: pin3, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [-1, 0, 0]}
      - {name: pin4, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, -1, 0]}
      - {name: palm, primitive: {type: box, extents: [200, 200, 10]}, pose: {position: [0, 0, 65]}}
    contact_separation: 25
    analytic: {escape_threshold: 35.355}   # (2 * 20 + 2 * 5) / sqrt(2)
    separation: {start: 27, stop: 43, step: 2}
    search: sweep
