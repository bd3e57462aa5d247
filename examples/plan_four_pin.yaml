# A 6-DOF industrial arm with the four-pin binary gripper comes down over the hex nut with its
# pins at the verified opening (caged_max - margin), then closes until a pin touches the nut.
# Run `cageplan verify examples/four_pin.yaml` first.
robot: ../robots/industrial6_fourpin.urdf
base: {position: [-0.35, 0.0, 0.002]}
cage: {config: four_pin.yaml, name: hex_nut-roll0, summary: ../results/four_pin/summary.json}
margin: 0.0005
effector_links: [pin1, pin2, pin3, pin4]
initial: [0, 0.2, 0.6, 0, 0.8, 0, 0.02, 0.02, 0.02, 0.02]
approach_height: 0.04
time_limit: 3.0
squeeze_steps: 200
