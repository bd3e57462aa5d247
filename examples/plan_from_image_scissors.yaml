# The scissors plan of plan_scissors.yaml, with the scissors where a picture from the palm camera shows them:
# the handle pair and the blades' side come from images/scissors.png (cageplan.vision.scissors, the paper's
# Hough vote), the verified ring cage is moved there, and the arm inserts its fingers and closes them.
# The picture is rendered by images/make_images.py with the true pose: objects/scissors_open.stl turned
# 15 deg about the vertical and moved by (20, 15) mm.
robot: ../robots/arm7_gripper.urdf
base: {position: [-0.45, 0.0, 0.002]}
cage: {config: scissors.yaml, name: parametric-open-2-fingers, summary: ../results/scissors/summary.json}
object_from_image: {image: images/scissors.png, camera: cameras/scissors_palm_stereo.yaml, mesh: ../objects/scissors_open.stl}
margin: 0.001                 # s_pre = caged_max - margin (fingertip height above the table)
effector_links: [fingertip_left, fingertip_right]
initial: [0, 0.3, 0, 1.2, 0, 1.0, 0, 0.04, 0.04]
approach_height: 0.05
time_limit: 3.0
squeeze_steps: 200
