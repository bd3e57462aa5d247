# Two finite parallel plates never cage a sphere: it slides out between them.
# s is the extra gap beyond the sphere's diameter (s = 0: touching both plates).
units: mm
planner: {checks: 100000, time_limit: 10, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
objects:
  ball: {primitive: {type: sphere, radius: 20}}
cages:
  - name: sphere-between-plates
    type: custom
    object: ball
    effectors:
      - {name: left, primitive: {type: box, extents: [4, 80, 80]}, pose: {position: [-22, 0, 0]}, direction: [-0.5, 0, 0]}
      - {name: right, primitive: {type: box, extents: [4, 80, 80]}, pose: {position: [22, 0, 0]}, direction: [0.5, 0, 0]}
    contact_separation: 0
    separation: {start: 0, stop: 20, step: 5}
