# The scissors paper's motion with a 7-DOF arm: approach from directly above the handle midpoint,
# insert the fingers into the handle holes down to the caged fingertip height, then close.
robot: ../robots/arm7_gripper.urdf
base: {position: [-0.45, 0.0, 0.002]}
cage: {config: scissors.yaml, name: parametric-open-2-fingers, summary: ../results/scissors/summary.json}
margin: 0.001                 # s_pre = caged_max - margin (fingertip height above the table)
effector_links: [fingertip_left, fingertip_right]
initial: [0, 0.3, 0, 1.2, 0, 1.0, 0, 0.04, 0.04]
approach_height: 0.05
time_limit: 3.0
squeeze_steps: 200
