source: examples/caging_grasp_hand.yaml
units: m
raw:
  units: m
  display_units: mm
  planner:
    checks: 20000
    time_limit: 30.0
    trials: 1
  definitions:
    two: &id001
      fingers: 2
      base_radius: 0.02
      link_lengths:
      - 0.024
      - 0.01
      - 0.01
      link_width: 0.006
      link_thickness: 0.004
      soft_radius: 0.004
      centre:
      - 0
      - 0
    three: &id002
      fingers: 3
      base_radius: 0.02
      link_lengths:
      - 0.024
      - 0.01
      - 0.01
      link_width: 0.006
      link_thickness: 0.004
      soft_radius: 0.004
      centre:
      - 0
      - 0
  objects:
    ring:
      primitive:
        type: torus
        major_radius: 0.03
        minor_radius: 0.006
    ball:
      primitive:
        type: sphere
        radius: 0.015
    can:
      primitive:
        type: cylinder
        radius: 0.012
        height: 0.02
  cages:
  - name: ring-two-finger
    type: hand
    object: ring
    object_pose:
      position:
      - -0.03
      - 0
      - 0
    hand: *id001
    separation:
      start: 0.008
      stop: 0.04
      step: 0.008
  - name: ring-three-finger
    type: hand
    object: ring
    object_pose:
      position:
      - 0.03
      - 0
      - 0
    hand: *id002
    separation:
      start: 0.008
      stop: 0.032
      step: 0.008
  - name: ball-two-finger
    type: hand
    object: ball
    hand: *id001
    separation:
      start: 0.02
      stop: 0.04
      step: 0.01
  - name: ball-three-finger
    type: hand
    object: ball
    hand: *id002
    separation:
      start: 0.018
      stop: 0.034
      step: 0.008
  - name: can-three-finger
    type: hand
    object: can
    hand: *id002
    separation:
      start: 0.01
      stop: 0.034
      step: 0.008
cages:
- name: ring-two-finger
  type: hand
  object: ring
  search: sweep
  separations:
  - 0.008
  - 0.016
  - 0.024
  - 0.032
  - 0.04
  tolerance: 0.0005
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 30.0
    checks: 20000
    trials: 1
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 0031563a7c7a8f3c
- name: ring-three-finger
  type: hand
  object: ring
  search: sweep
  separations:
  - 0.008
  - 0.016
  - 0.024
  - 0.032
  tolerance: 0.000375
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 30.0
    checks: 20000
    trials: 1
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8f615a3b1e61d53a
- name: ball-two-finger
  type: hand
  object: ball
  search: sweep
  separations:
  - 0.02
  - 0.03
  - 0.04
  tolerance: 0.0003125
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 30.0
    checks: 20000
    trials: 1
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8a2dbc38f4714392
- name: ball-three-finger
  type: hand
  object: ball
  search: sweep
  separations:
  - 0.018
  - 0.026
  - 0.034
  tolerance: 0.00025000000000000006
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 30.0
    checks: 20000
    trials: 1
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a3cda546a79c66c2
- name: can-three-finger
  type: hand
  object: can
  search: sweep
  separations:
  - 0.01
  - 0.018
  - 0.026
  - 0.034
  tolerance: 0.000375
  contact_separation: null
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 30.0
    checks: 20000
    trials: 1
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 32c30e93da67389b
