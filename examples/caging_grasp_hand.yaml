# Caging-based grasping with the articulated hand (Maeda et al.): two or three fingers on a flat palm, circularly
# symmetric about the palm's vertical axis; each finger three cuboid links (6 x 4 mm, 24, 10 and 10 mm long) with
# two rotary joints, both bent by the same angle theta, each link covered by a cylindrical soft part of radius 4 mm
# (a soft layer of 4 - 3 = 1 mm around the rigid link; the escape queries see only the rigid links and the palm).
# s is the fingertip distance d_tip: between the two tips, or the side of the three tips' triangle
# (cageplan/analytic/hand.py states the joint law). For the torus (tube radius r = 6 mm) the paper's conditions are
# reported beside the verdicts: condition_rigid = 2r = 12 mm (eq. 3, d_tip <= 2r), condition_soft = 2r + 2 r_s
# = 20 mm (eq. 4, D = d_tip - 2 r_s < 2r) and object_inside (the loop through palm and fingers links the torus).
# The torus lies flat, its tube across the hand's axis: one finger through its hole, the others outside it.
units: m
display_units: mm
planner: {checks: 20000, time_limit: 30.0, trials: 1}
definitions:
  two: &two {fingers: 2, base_radius: 0.02, link_lengths: [0.024, 0.01, 0.01], link_width: 0.006,
             link_thickness: 0.004, soft_radius: 0.004, centre: [0, 0]}
  three: &three {fingers: 3, base_radius: 0.02, link_lengths: [0.024, 0.01, 0.01], link_width: 0.006,
                 link_thickness: 0.004, soft_radius: 0.004, centre: [0, 0]}
objects:
  ring: {primitive: {type: torus, major_radius: 0.03, minor_radius: 0.006}}
  ball: {primitive: {type: sphere, radius: 0.015}}
  can: {primitive: {type: cylinder, radius: 0.012, height: 0.02}}
cages:
  - name: ring-two-finger
    type: hand
    object: ring
    object_pose: {position: [-0.03, 0, 0]}   # finger 2 (at -x) through the hole, finger 1 outside
    hand: *two
    separation: {start: 0.008, stop: 0.04, step: 0.008}
  - name: ring-three-finger
    type: hand
    object: ring
    object_pose: {position: [0.03, 0, 0]}    # finger 1 (at +x) through the hole, fingers 2 and 3 outside
    hand: *three
    separation: {start: 0.008, stop: 0.032, step: 0.008}
  - name: ball-two-finger
    type: hand
    object: ball
    hand: *two
    separation: {start: 0.02, stop: 0.04, step: 0.01}   # at 0.01 the bent links cut into the ball
  - name: ball-three-finger
    type: hand
    object: ball
    hand: *three
    separation: {start: 0.018, stop: 0.034, step: 0.008}
  - name: can-three-finger
    type: hand
    object: can
    hand: *three
    separation: {start: 0.01, stop: 0.034, step: 0.008}
