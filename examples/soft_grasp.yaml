# Caging-based grasping with rigid and soft parts (Maeda et al.): the sphere of the quickstart
# (radius 20 mm) on a table among four rigid pins (radius 5 mm), each sleeved in a 2 mm soft layer,
# under a rigid palm.
# - caged by the rigid parts: the escape queries see only the rigid pins and palm; the sphere
#   escapes iff s > (2 * 20 + 2 * 5) / sqrt(2) = 35.36 mm;
# - held by the soft parts: the sleeves press on the sphere at its start while s < 20 + 5 + 2 = 27 mm,
#   and wherever it moves inside the cage (sampled);
# So s in [25, 27] mm is a caging-based grasp: the summary's grasp_max. Above it the ball sits loose.
units: mm
planner: {checks: 75000, time_limit: 10, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
objects:
  ball: {primitive: {type: sphere, radius: 20}}
cages:
  - name: soft-sleeved-pins
    type: soft
    object: ball
    object_pose: {position: [0, 0, 20]}
    environment:
      - {name: table, primitive: {type: box, extents: [400, 400, 20]}, pose: {position: [0, 0, -10]}}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [1, 0, 0], soft_layer: 2}
      - {name: pin2, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, 1, 0], soft_layer: 2}
      - {name: pin3, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [-1, 0, 0], soft_layer: 2}
      - {name: pin4, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, -1, 0], soft_layer: 2}
      - {name: palm, primitive: {type: box, extents: [200, 200, 10]}, pose: {position: [0, 0, 65]}}
    contact_separation: 25
    analytic: {escape_threshold: 35.355, soft_contact_threshold: 27}
    separation: {start: 25, stop: 43, step: 1}
    search: sweep
