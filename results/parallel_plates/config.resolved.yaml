source: examples/parallel_plates.yaml
units: mm
raw:
  units: mm
  planner:
    checks: 100000
    time_limit: 10
    trials: 3
    seed: 1
  objects:
    ball:
      primitive:
        type: sphere
        radius: 20
  cages:
  - name: sphere-between-plates
    type: custom
    object: ball
    effectors:
    - name: left
      primitive:
        type: box
        extents:
        - 4
        - 80
        - 80
      pose:
        position:
        - -22
        - 0
        - 0
      direction:
      - -0.5
      - 0
      - 0
    - name: right
      primitive:
        type: box
        extents:
        - 4
        - 80
        - 80
      pose:
        position:
        - 22
        - 0
        - 0
      direction:
      - 0.5
      - 0
      - 0
    contact_separation: 0
    separation:
      start: 0
      stop: 20
      step: 5
cages:
- name: sphere-between-plates
  type: custom
  object: ball
  search: sweep
  separations:
  - 0.0
  - 5.0
  - 10.0
  - 15.0
  - 20.0
  tolerance: 0.3125
  contact_separation: 0.0
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 10.0
    checks: 100000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 403cf30adcdcf35b
