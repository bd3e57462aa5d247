# Caging-based grasping with the articulated hand (Maeda et al.): two or three fingers on a flat palm, circularly
# symmetric about the palm's vertical axis; each finger three cuboid links (6 x 4 mm, 24, 10 and 10 mm long) with
# two rotary joints, both bent by the same angle theta, each link covered by a cylindrical soft part of radius 6 mm
# (a soft layer of 6 - 3 = 3 mm around the rigid link; the escape queries see only the rigid links and the palm).
# s is the fingertip distance d_tip: between the two tips, or the side of the three tips' triangle
# (cageplan/analytic/hand.py states the joint law); D = d_tip - 2 r_s is the distance between the soft parts.
# For the torus (tube radius r = 6 mm) the paper's conditions are reported beside the verdicts: condition_rigid = 2r
# = 12 mm (eq. 3, d_tip <= 2r), condition_soft = 2r + 2 r_s = 24 mm (eq. 4, D = d_tip - 2 r_s < 2r) and
# object_inside (the loop through palm and fingers links the torus). The torus lies flat, its tube across the hand's
# axis: one finger through its hole, the others outside it.
# contact_separation is where a rigid link first touches the object as the hand closes from open (none for the torus:
# its tube sits between the fingers), soft_contact_max where the soft parts of some finger stop pressing on it, and
# grasp_max the largest caged separation at which no pose sampled inside the cage is loose.
# position_margin (torus, ball and can with three fingers; the torus with two): the largest error e of every finger
# (16 seeded unit-ball draws, each finger moved rigidly by e times its draw, from where every link is e clear of the
# object) that keeps each finger's soft part pressing on the object and the rigid cage (an escape query of 4000 checks
# per draw, the worst draw at the margin again with 16000). For the torus, position_margin_analytic is half the slack of
# eqs. (3) and (4) (cageplan/cages/margin.py); its soft parts never press on it, so its sampled margin is none.
# The ball and the can (diameter 30 mm) start at that first touch: s is measured above it (above_contact).
units: m
display_units: mm
planner: {checks: 20000, time_limit: 30.0, trials: 1}
definitions:
  two: &two {fingers: 2, base_radius: 0.02, link_lengths: [0.024, 0.01, 0.01], link_width: 0.006,
             link_thickness: 0.004, soft_radius: 0.006, centre: [0, 0]}
  three: &three {fingers: 3, base_radius: 0.02, link_lengths: [0.024, 0.01, 0.01], link_width: 0.006,
                 link_thickness: 0.004, soft_radius: 0.006, centre: [0, 0]}
objects:
  ring: {primitive: {type: torus, major_radius: 0.03, minor_radius: 0.006}}
  ball: {primitive: {type: sphere, radius: 0.015}}
  can: {primitive: {type: cylinder, radius: 0.015, height: 0.02}}
cages:
  - name: ring-two-finger
    type: hand
    object: ring
    object_pose: {position: [-0.03, 0, 0]}   # finger 2 (at -x) through the hole, finger 1 outside
    hand: *two
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {start: 0.006, stop: 0.024, step: 0.002}
  - name: ring-three-finger
    type: hand
    object: ring
    object_pose: {position: [0.03, 0, 0]}    # finger 1 (at +x) through the hole, fingers 2 and 3 outside
    hand: *three
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {start: 0.006, stop: 0.028, step: 0.002}
  - name: ball-two-finger
    type: hand
    object: ball
    hand: *two
    separation: {above_contact: [0.0, 0.016], step: 0.002}
  - name: ball-three-finger
    type: hand
    object: ball
    hand: *three
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
  - name: can-two-finger
    type: hand
    object: can
    hand: *two
    separation: {above_contact: [0.0, 0.016], step: 0.002}
  - name: can-three-finger
    type: hand
    object: can
    hand: *three
    margin: {samples: 16, seed: 1, checks: 4000}
    separation: {above_contact: [0.0, 0.024], step: 0.002}
