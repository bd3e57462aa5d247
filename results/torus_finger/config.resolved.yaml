source: examples/torus_finger.yaml
units: m
raw:
  units: m
  planner:
    name:
    - RRT
    - RRTConnect
    - KPIECE1
    checks: 115000
    time_limit: 10
    trials: 3
    seed: 1
  objects:
    ring:
      primitive:
        type: torus
        major_radius: 0.04
        minor_radius: 0.008
  cages:
  - name: ring-under-fingertip
    type: custom
    object: ring
    object_pose:
      position:
      - 0
      - 0
      - 0.008
    environment:
    - name: table
      primitive:
        type: box
        extents:
        - 0.4
        - 0.4
        - 0.02
      pose:
        position:
        - 0
        - 0
        - -0.01
    effectors:
    - name: finger
      primitive:
        type: cylinder
        radius: 0.004
        height: 0.15
      pose:
        position:
        - 0
        - 0
        - 0.075
      direction:
      - 0
      - 0
      - 1
    - name: palm
      primitive:
        type: box
        extents:
        - 0.3
        - 0.3
        - 0.01
      pose:
        position:
        - 0
        - 0
        - 0.155
    contact_separation: 0.0
    analytic:
      escape_threshold: 0.016
    separation:
      start: 0.01
      stop: 0.024
      step: 0.002
    search: sweep
  - name: ring-under-fingertip-bisect
    type: custom
    object: ring
    object_pose:
      position:
      - 0
      - 0
      - 0.008
    environment:
    - name: table
      primitive:
        type: box
        extents:
        - 0.4
        - 0.4
        - 0.02
      pose:
        position:
        - 0
        - 0
        - -0.01
    effectors:
    - name: finger
      primitive:
        type: cylinder
        radius: 0.004
        height: 0.15
      pose:
        position:
        - 0
        - 0
        - 0.075
      direction:
      - 0
      - 0
      - 1
    - name: palm
      primitive:
        type: box
        extents:
        - 0.3
        - 0.3
        - 0.01
      pose:
        position:
        - 0
        - 0
        - 0.155
    contact_separation: 0.0
    analytic:
      escape_threshold: 0.016
    separation:
      start: 0.01
      stop: 0.024
      step: 0.002
    search: bisect
    tolerance: 0.0005
cages:
- name: ring-under-fingertip
  type: custom
  object: ring
  search: sweep
  separations:
  - 0.01
  - 0.012
  - 0.014
  - 0.016
  - 0.018
  - 0.02
  - 0.022
  - 0.024
  tolerance: 0.00021875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - RRTConnect
    - KPIECE1
    time_limit: 10.0
    checks: 115000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: b1ebc99a62b2fc6f
- name: ring-under-fingertip-bisect
  type: custom
  object: ring
  search: bisect
  separations:
  - 0.01
  - 0.012
  - 0.014
  - 0.016
  - 0.018
  - 0.02
  - 0.022
  - 0.024
  tolerance: 0.0005
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - RRTConnect
    - KPIECE1
    time_limit: 10.0
    checks: 115000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: d6ab4792a3d2df71
