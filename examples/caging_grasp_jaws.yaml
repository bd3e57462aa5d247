# Caging-based grasping with the four-jaw parallel gripper (Maeda et al.): a palm, a pair of inverted-F jaws
# closing along x and a pair of cylindrical jaws closing along y, every link a rigid cylinder (radius 3 mm)
# covered by a soft part (radius 6 mm). The gripper comes from above; each object hangs in free space at the
# origin. s is the distance between the inverted-F posts' axes (cageplan/cages/jaws.py states the geometry).
# - caged by the rigid parts: the escape queries see only the rigid links and the palm;
# - held by the soft parts: soft_contact_max is where the soft parts of every jaw stop pressing on the object,
#   grasp_max the largest caged separation at which no sampled pose inside the cage is loose.
# For the ball the paper's sufficient conditions are reported beside the verdicts (cageplan/analytic/jaws.py):
# condition_rigid = sqrt(2) (2R + 2r) = 65.05 mm (eq. 5, the gap between neighbouring posts reaches the ball's
# diameter; escapes are certified from 65.2 mm), condition_soft = 2 (R + r_s) = 52 mm (eq. 6).
# position_margin (ball, cuboid, ring): the largest error e of every jaw (16 seeded unit-ball draws, each jaw moved
# rigidly by e times its draw, the jaws placed e clear of the object) that keeps every jaw's soft part pressing on the
# object and the rigid cage (an escape query of 4000 checks per draw; the worst draw at the margin again with 16000).
# For the ball, position_margin_analytic is half the slack of eqs. (5) and (6): 1.5 mm (cageplan/cages/margin.py).
# The hollow cylinder (tube), the bottomed one (cup), the dumbbell and the bulb are primitives with a convex
# decomposition (cageplan/geometry/revolve.py), the solid cylinder (can) one of FCL's; the paper gives no condition
# for them. The can, the tube and the cup stand
# upright (the cup open at the top); the dumbbell and the bulb lie along x, and the cylindrical jaws close on the
# dumbbell's bar between its spheres (opening_ratio 0.25: 8.75 mm from the bar's axis when the posts touch the spheres;
# its fingers pass 4 mm above and below it, out of reach of their 3 mm soft parts).
units: m
display_units: mm
planner: {checks: 20000, time_limit: 30.0, trials: 1}
definitions:
  gripper: &gripper {count: 4, link_radius: 0.003, soft_radius: 0.006, finger_length: 0.02}
  # the cylindrical jaws close at 3/4 of the inverted-F opening, as the cuboid is 30 mm deep and 40 mm wide
  cuboid_gripper: &cuboid_gripper {count: 4, link_radius: 0.003, soft_radius: 0.006, finger_length: 0.02, opening_ratio: 0.75}
  # longer fingers for the wider ring
  ring_gripper: &ring_gripper {count: 4, link_radius: 0.003, soft_radius: 0.006, finger_length: 0.03}
objects:
  ball: {primitive: {type: sphere, radius: 0.02}}
  cuboid: {primitive: {type: box, extents: [0.04, 0.03, 0.025]}}
  ring: {primitive: {type: torus, major_radius: 0.02, minor_radius: 0.007}}
  can: {primitive: {type: cylinder, radius: 0.02, height: 0.03}}
  tube: {primitive: {type: tube, outer_radius: 0.02, inner_radius: 0.014, height: 0.03}}
  cup: {primitive: {type: cup, outer_radius: 0.02, inner_radius: 0.016, height: 0.03, bottom: 0.004}}
  dumbbell: {primitive: {type: dumbbell, sphere_radius: 0.012, bar_radius: 0.005, bar_length: 0.016}}
  bulb: {primitive: {type: bulb, radius: 0.016, neck_radius: 0.006, neck_length: 0.014}}
cages:
  - name: ball-four-jaw
    type: jaws
    object: ball
    jaws: *gripper
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {start: 0.046, stop: 0.072, step: 0.002}
  - name: cuboid-four-jaw
    type: jaws
    object: cuboid
    jaws: *cuboid_gripper
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  # the ring lies flat; the fingers pass 3 mm below and above it (the default clearance, one link radius)
  - name: ring-four-jaw
    type: jaws
    object: ring
    jaws: *ring_gripper
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: can-four-jaw
    type: jaws
    object: can
    jaws: *gripper
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: tube-four-jaw
    type: jaws
    object: tube
    jaws: *gripper
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: cup-four-jaw
    type: jaws
    object: cup
    jaws: *gripper
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: dumbbell-four-jaw
    type: jaws
    object: dumbbell
    object_pose: {rpy: [0, 90, 0]}          # its axis along x: 64 mm from end to end
    jaws: {count: 4, link_radius: 0.003, soft_radius: 0.006, finger_length: 0.03, opening_ratio: 0.25, clearance: 0.004}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: bulb-four-jaw
    type: jaws
    object: bulb
    object_pose: {rpy: [0, 90, 0]}          # the neck toward +x
    jaws: {count: 4, link_radius: 0.003, soft_radius: 0.006, finger_length: 0.02, opening_ratio: 0.7}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
