source: examples/four_pin.yaml
units: m
raw:
  units: m
  planner:
    checks: 60000
    time_limit: 10
    trials: 3
    seed: 1
  definitions:
  - ../effectors/four_pin_gripper.yaml
  objects:
    hex_nut:
      mesh: ../objects/hex_nut.stl
    block:
      primitive:
        type: box
        extents:
        - 0.02
        - 0.014
        - 0.008
    gear:
      mesh: ../objects/gear.stl
    bracket:
      mesh: ../objects/bracket.stl
    piston:
      mesh: ../objects/piston.stl
  cages:
  - name: hex_nut-roll0
    type: four-pin
    object: hex_nut
    object_pose:
      rpy:
      - 0
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0272
      - 0.0304
      - 0.032
      - 0.0336
      - 0.0368
      - 0.0416
  - name: hex_nut-roll20
    type: four-pin
    object: hex_nut
    object_pose:
      rpy:
      - 20
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0272
      - 0.0304
      - 0.032
      - 0.0336
      - 0.0368
      - 0.0416
  - name: block-roll0
    type: four-pin
    object: block
    object_pose:
      rpy:
      - 0
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.024
      - 0.0269
      - 0.0283
      - 0.0297
      - 0.0325
      - 0.0368
  - name: block-roll20
    type: four-pin
    object: block
    object_pose:
      rpy:
      - 20
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.024
      - 0.0269
      - 0.0283
      - 0.0297
      - 0.0325
      - 0.0368
  - name: gear-roll0
    type: four-pin
    object: gear
    object_pose:
      rpy:
      - 0
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0789
      - 0.0882
      - 0.0928
      - 0.0975
      - 0.1068
      - 0.1207
  - name: gear-roll20
    type: four-pin
    object: gear
    object_pose:
      rpy:
      - 20
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0789
      - 0.0882
      - 0.0928
      - 0.0975
      - 0.1068
      - 0.1207
  - name: bracket-roll0
    type: four-pin
    object: bracket
    object_pose:
      rpy:
      - 0
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0433
      - 0.0484
      - 0.0509
      - 0.0535
      - 0.0585
      - 0.0662
  - name: bracket-roll20
    type: four-pin
    object: bracket
    object_pose:
      rpy:
      - 20
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.0433
      - 0.0484
      - 0.0509
      - 0.0535
      - 0.0585
      - 0.0662
  - name: piston-roll0
    type: four-pin
    object: piston
    object_pose:
      rpy:
      - 0
      - 0
      - 0
    gripper_file: ../effectors/four_pin_gripper.yaml
    separation:
      values:
      - 0.1034
      - 0.1155
      - 0.1216
      - 0.1277
      - 0.1399
      - 0.1581
cages:
- name: hex_nut-roll0
  type: four-pin
  object: hex_nut
  search: sweep
  separations:
  - 0.0272
  - 0.0304
  - 0.032
  - 0.0336
  - 0.0368
  - 0.0416
  tolerance: 0.000225
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 91ccdefc59d10a22
- name: hex_nut-roll20
  type: four-pin
  object: hex_nut
  search: sweep
  separations:
  - 0.0272
  - 0.0304
  - 0.032
  - 0.0336
  - 0.0368
  - 0.0416
  tolerance: 0.000225
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 259ff57636570939
- name: block-roll0
  type: four-pin
  object: block
  search: sweep
  separations:
  - 0.024
  - 0.0269
  - 0.0283
  - 0.0297
  - 0.0325
  - 0.0368
  tolerance: 0.00019999999999999998
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 52c1d469dbb514f0
- name: block-roll20
  type: four-pin
  object: block
  search: sweep
  separations:
  - 0.024
  - 0.0269
  - 0.0283
  - 0.0297
  - 0.0325
  - 0.0368
  tolerance: 0.00019999999999999998
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: db1a02b4af76cd53
- name: gear-roll0
  type: four-pin
  object: gear
  search: sweep
  separations:
  - 0.0789
  - 0.0882
  - 0.0928
  - 0.0975
  - 0.1068
  - 0.1207
  tolerance: 0.0006531250000000001
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 07068fb7c777ad2f
- name: gear-roll20
  type: four-pin
  object: gear
  search: sweep
  separations:
  - 0.0789
  - 0.0882
  - 0.0928
  - 0.0975
  - 0.1068
  - 0.1207
  tolerance: 0.0006531250000000001
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: ec513217cdcbda77
- name: bracket-roll0
  type: four-pin
  object: bracket
  search: sweep
  separations:
  - 0.0433
  - 0.0484
  - 0.0509
  - 0.0535
  - 0.0585
  - 0.0662
  tolerance: 0.00035781249999999995
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: af8d9bacf4b47548
- name: bracket-roll20
  type: four-pin
  object: bracket
  search: sweep
  separations:
  - 0.0433
  - 0.0484
  - 0.0509
  - 0.0535
  - 0.0585
  - 0.0662
  tolerance: 0.00035781249999999995
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 093f7933af07edbc
- name: piston-roll0
  type: four-pin
  object: piston
  search: sweep
  separations:
  - 0.1034
  - 0.1155
  - 0.1216
  - 0.1277
  - 0.1399
  - 0.1581
  tolerance: 0.0008546874999999998
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 60000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 0c0f7614727d441a
