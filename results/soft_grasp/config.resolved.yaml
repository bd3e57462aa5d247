source: examples/soft_grasp.yaml
units: mm
raw:
  units: mm
  planner:
    checks: 75000
    time_limit: 10
    trials: 3
    seed: 1
  objects:
    ball:
      primitive:
        type: sphere
        radius: 20
  cages:
  - name: soft-sleeved-pins
    type: soft
    object: ball
    object_pose:
      position:
      - 0
      - 0
      - 20
    environment:
    - name: table
      primitive:
        type: box
        extents:
        - 400
        - 400
        - 20
      pose:
        position:
        - 0
        - 0
        - -10
    effectors:
    - name: pin1
      primitive:
        type: cylinder
        radius: 5
        height: 60
      pose:
        position:
        - 0
        - 0
        - 30
      direction:
      - 1
      - 0
      - 0
      soft_layer: 2
    - name: pin2
      primitive:
        type: cylinder
        radius: 5
        height: 60
      pose:
        position:
        - 0
        - 0
        - 30
      direction:
      - 0
      - 1
      - 0
      soft_layer: 2
    - name: pin3
      primitive:
        type: cylinder
        radius: 5
        height: 60
      pose:
        position:
        - 0
        - 0
        - 30
      direction:
      - -1
      - 0
      - 0
      soft_layer: 2
    - name: pin4
      primitive:
        type: cylinder
        radius: 5
        height: 60
      pose:
        position:
        - 0
        - 0
        - 30
      direction:
      - 0
      - -1
      - 0
      soft_layer: 2
    - name: palm
      primitive:
        type: box
        extents:
        - 200
        - 200
        - 10
      pose:
        position:
        - 0
        - 0
        - 65
    contact_separation: 25
    analytic:
      escape_threshold: 35.355
      soft_contact_threshold: 27
    separation:
      start: 25
      stop: 43
      step: 1
    search: sweep
cages:
- name: soft-sleeved-pins
  type: soft
  object: ball
  search: sweep
  separations:
  - 25.0
  - 26.0
  - 27.0
  - 28.0
  - 29.0
  - 30.0
  - 31.0
  - 32.0
  - 33.0
  - 34.0
  - 35.0
  - 36.0
  - 37.0
  - 38.0
  - 39.0
  - 40.0
  - 41.0
  - 42.0
  - 43.0
  tolerance: 0.28125
  contact_separation: 25.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 75000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 7dd395db4a9f1d63
