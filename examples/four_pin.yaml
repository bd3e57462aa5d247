# Four-pin binary-gripper cages (vision-based caging paper), verified in 3D.
# Each workpiece lies on the table under the palm, at an initial (roll, pitch); the separation is
# the opening a of pins 1-3 (b = a). analytic_caged_max is the four-pin lemma over every (roll,
# pitch) that fits under the palm; the sweep straddles it (0.85x to 1.3x). Agreement: no
# certified escape at any opening below analytic_caged_max. The analytic maps (width, caging
# region, placements, attractive region) come from `cageplan fourpin`, see results/four_pin/.
units: m
planner: {checks: 60000, time_limit: 10, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
definitions:
  - &gripper ../effectors/four_pin_gripper.yaml
objects:
  hex_nut: {mesh: ../objects/hex_nut.stl}
  block: {primitive: {type: box, extents: [0.02, 0.014, 0.008]}}
  gear: {mesh: ../objects/gear.stl}
  bracket: {mesh: ../objects/bracket.stl}
  piston: {mesh: ../objects/piston.stl}
cages:
  - {name: hex_nut-roll0, type: four-pin, object: hex_nut, object_pose: {rpy: [0, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0272, 0.0304, 0.0320, 0.0336, 0.0368, 0.0416]}}
  - {name: hex_nut-roll20, type: four-pin, object: hex_nut, object_pose: {rpy: [20, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0272, 0.0304, 0.0320, 0.0336, 0.0368, 0.0416]}}
  - {name: block-roll0, type: four-pin, object: block, object_pose: {rpy: [0, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0240, 0.0269, 0.0283, 0.0297, 0.0325, 0.0368]}}
  - {name: block-roll20, type: four-pin, object: block, object_pose: {rpy: [20, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0240, 0.0269, 0.0283, 0.0297, 0.0325, 0.0368]}}
  - {name: gear-roll0, type: four-pin, object: gear, object_pose: {rpy: [0, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0789, 0.0882, 0.0928, 0.0975, 0.1068, 0.1207]}}
  - {name: gear-roll20, type: four-pin, object: gear, object_pose: {rpy: [20, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0789, 0.0882, 0.0928, 0.0975, 0.1068, 0.1207]}}
  - {name: bracket-roll0, type: four-pin, object: bracket, object_pose: {rpy: [0, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0433, 0.0484, 0.0509, 0.0535, 0.0585, 0.0662]}}
  - {name: bracket-roll20, type: four-pin, object: bracket, object_pose: {rpy: [20, 0, 0]}, gripper_file: *gripper, separation: {values: [0.0433, 0.0484, 0.0509, 0.0535, 0.0585, 0.0662]}}
  - {name: piston-roll0, type: four-pin, object: piston, object_pose: {rpy: [0, 0, 0]}, gripper_file: *gripper, separation: {values: [0.1034, 0.1155, 0.1216, 0.1277, 0.1399, 0.1581]}}
