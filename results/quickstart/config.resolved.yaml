source: examples/quickstart.yaml
units: mm
raw:
  units: mm
  planner:
    checks: 150000
    time_limit: 10
    trials: 2
    seed: 1
  objects:
    ball:
      primitive:
        type: sphere
        radius: 20
  cages:
  - name: sphere-four-pins
    type: custom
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
    separation:
      start: 27
      stop: 43
      step: 2
    search: sweep
cages:
- name: sphere-four-pins
  type: custom
  object: ball
  search: sweep
  separations:
  - 27.0
  - 29.0
  - 31.0
  - 33.0
  - 35.0
  - 37.0
  - 39.0
  - 41.0
  - 43.0
  tolerance: 0.25
  contact_separation: 25.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 150000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 6aa44aca212fd890
