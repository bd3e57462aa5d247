name: four-pin-binary-gripper
description: >
  Binary industrial gripper with four vertical pins (paper's assumption 2):
  pins 1 and 3 on the gripper's x axis, pins 2 and 4 on its y axis, opposite
  pins symmetric about the centre. opening_ratio = b / a (b: pins 2-4, a: pins 1-3).
  The palm sits palm_gap above the object's top; the pins run from the table to the palm.
pin_radius: 0.003
opening_ratio: 1.0
palm_thickness: 0.006
palm_gap: 0.004
