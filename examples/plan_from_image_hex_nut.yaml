# The four-pin plan of plan_four_pin.yaml, with the hex nut where a picture shows it instead of at the origin:
# its resting pose, position and yaw come from images/hex_nut.png (cageplan.vision.pose, silhouette matching),
# the verified cage hex_nut-roll0 is moved there, and the arm comes down over it and closes.
# The picture is rendered by images/make_images.py with the true pose: the nut of objects/hex_nut.stl turned
# 15 deg about the vertical and moved to (20, 10) mm (yaw modulo 60 deg: the nut's symmetry).
robot: ../robots/industrial6_fourpin.urdf
base: {position: [-0.35, 0.0, 0.002]}
cage: {config: four_pin.yaml, name: hex_nut-roll0, summary: ../results/four_pin/summary.json}
object_from_image: {image: images/hex_nut.png, camera: cameras/nut_top_down.yaml, mesh: ../objects/hex_nut.stl}
margin: 0.0005
effector_links: [pin1, pin2, pin3, pin4]
initial: [0, 0.2, 0.6, 0, 0.8, 0, 0.02, 0.02, 0.02, 0.02]
approach_height: 0.04
time_limit: 3.0
squeeze_steps: 200
