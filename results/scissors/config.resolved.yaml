source: examples/scissors.yaml
units: m
raw:
  units: m
  planner:
    checks: 150000
    time_limit: 20
    trials: 3
    seed: 1
  objects:
    scissors_open:
      mesh: ../objects/scissors_open.stl
    scissors_closed:
      mesh: ../objects/scissors_closed.stl
    ycb_scissors:
      mesh: ../objects/ycb_scissors/scissors.stl
  cages:
  - name: parametric-open-2-fingers
    type: ring
    object: scissors_open
    finger: ../effectors/ring_finger.yaml
    separation:
      start: 0.004
      stop: 0.012
      step: 0.001
  - name: parametric-closed-2-fingers
    type: ring
    object: scissors_closed
    finger: ../effectors/ring_finger.yaml
    separation:
      start: 0.004
      stop: 0.012
      step: 0.001
  - name: ycb-scan-1-finger
    type: ring
    object: ycb_scissors
    finger: ../effectors/ring_finger.yaml
    holes:
    - 0
    separation:
      start: 0.008
      stop: 0.018
      step: 0.001
  - name: ycb-scan-2-fingers
    type: ring
    object: ycb_scissors
    finger: ../effectors/ring_finger.yaml
    separation:
      start: 0.008
      stop: 0.018
      step: 0.001
  - name: parametric-open-closing
    type: ring
    object: scissors_open
    finger: ../effectors/ring_finger.yaml
    mode: spread
    tip_height: 0.005
    separation:
      start: 0.056
      stop: 0.064
      step: 0.002
cages:
- name: parametric-open-2-fingers
  type: ring
  object: scissors_open
  search: sweep
  separations:
  - 0.004
  - 0.005
  - 0.006
  - 0.007
  - 0.008
  - 0.009
  - 0.01
  - 0.011
  - 0.012
  tolerance: 0.000125
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 20.0
    checks: 150000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a63b4f5f9f28dc3e
- name: parametric-closed-2-fingers
  type: ring
  object: scissors_closed
  search: sweep
  separations:
  - 0.004
  - 0.005
  - 0.006
  - 0.007
  - 0.008
  - 0.009
  - 0.01
  - 0.011
  - 0.012
  tolerance: 0.000125
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 20.0
    checks: 150000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 0df211050cc8a17b
- name: ycb-scan-1-finger
  type: ring
  object: ycb_scissors
  search: sweep
  separations:
  - 0.008
  - 0.009
  - 0.01
  - 0.011
  - 0.012
  - 0.013
  - 0.014
  - 0.015
  - 0.016
  - 0.017
  - 0.018
  tolerance: 0.00015624999999999998
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 20.0
    checks: 150000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 48deff869c5cc016
- name: ycb-scan-2-fingers
  type: ring
  object: ycb_scissors
  search: sweep
  separations:
  - 0.008
  - 0.009
  - 0.01
  - 0.011
  - 0.012
  - 0.013
  - 0.014
  - 0.015
  - 0.016
  - 0.017
  - 0.018
  tolerance: 0.00015624999999999998
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 20.0
    checks: 150000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 124ea3005dbfda68
- name: parametric-open-closing
  type: ring
  object: scissors_open
  search: sweep
  separations:
  - 0.056
  - 0.058
  - 0.06
  - 0.062
  - 0.064
  tolerance: 0.000125
  contact_separation: 0.05513190484107633
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 20.0
    checks: 150000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: f14794ccc1f57bfb
