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
      soft_radius: 0.006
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
      soft_radius: 0.006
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
        radius: 0.015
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
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      start: 0.006
      stop: 0.024
      step: 0.002
  - name: ring-three-finger
    type: hand
    object: ring
    object_pose:
      position:
      - 0.03
      - 0
      - 0
    hand: *id002
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      start: 0.006
      stop: 0.028
      step: 0.002
  - name: ball-two-finger
    type: hand
    object: ball
    hand: *id001
    separation:
      above_contact:
      - 0.0
      - 0.016
      step: 0.002
  - name: ball-three-finger
    type: hand
    object: ball
    hand: *id002
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: can-two-finger
    type: hand
    object: can
    hand: *id001
    separation:
      above_contact:
      - 0.0
      - 0.016
      step: 0.002
  - name: can-three-finger
    type: hand
    object: can
    hand: *id002
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
cages:
- name: ring-two-finger
  type: hand
  object: ring
  search: sweep
  separations:
  - 0.006
  - 0.008
  - 0.01
  - 0.012
  - 0.014
  - 0.016
  - 0.018
  - 0.02
  - 0.022
  - 0.024
  tolerance: 0.00028125000000000003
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
  config_hash: 4d59431a76bee76d
- name: ring-three-finger
  type: hand
  object: ring
  search: sweep
  separations:
  - 0.006
  - 0.008
  - 0.01
  - 0.012
  - 0.014
  - 0.016
  - 0.018
  - 0.02
  - 0.022
  - 0.024
  - 0.026
  - 0.028
  tolerance: 0.00034375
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
  config_hash: 97e771a7662cb11b
- name: ball-two-finger
  type: hand
  object: ball
  search: sweep
  separations:
  - 0.011761992455
  - 0.013761992455
  - 0.015761992455
  - 0.017761992455
  - 0.019761992455
  - 0.021761992455
  - 0.023761992455
  - 0.025761992455
  - 0.027761992455
  tolerance: 0.00025
  contact_separation: 0.011761992454528785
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
  config_hash: 6abbf372dbf16c2d
- name: ball-three-finger
  type: hand
  object: ball
  search: sweep
  separations:
  - 0.010186185028
  - 0.012186185028
  - 0.014186185028
  - 0.016186185028
  - 0.018186185028
  - 0.020186185028
  - 0.022186185028
  - 0.024186185028
  - 0.026186185028
  - 0.028186185028
  - 0.030186185028
  - 0.032186185028
  - 0.034186185028
  tolerance: 0.000375
  contact_separation: 0.010186185028025475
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
  config_hash: 3df5c716f14a06f1
- name: can-two-finger
  type: hand
  object: can
  search: sweep
  separations:
  - 0.005541022778
  - 0.007541022778
  - 0.009541022778
  - 0.011541022778
  - 0.013541022778
  - 0.015541022778
  - 0.017541022778
  - 0.019541022778
  - 0.021541022778
  tolerance: 0.00025
  contact_separation: 0.005541022777557346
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
  config_hash: 9ebf62230f301ff5
- name: can-three-finger
  type: hand
  object: can
  search: sweep
  separations:
  - 0.004798667099
  - 0.006798667099
  - 0.008798667099
  - 0.010798667099
  - 0.012798667099
  - 0.014798667099
  - 0.016798667099
  - 0.018798667099
  - 0.020798667099
  - 0.022798667099
  - 0.024798667099
  - 0.026798667099
  - 0.028798667099
  tolerance: 0.000375
  contact_separation: 0.004798667098948325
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
  config_hash: 2dbda0fb5f547023
