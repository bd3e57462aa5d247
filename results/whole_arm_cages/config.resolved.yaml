source: examples/whole_arm_cages.yaml
units: m
raw:
  units: m
  planner:
    checks: 25000
    time_limit: 15
    trials: 3
    seed: 1
  definitions:
  - ../effectors/hemispherical_cup.yaml
  - ../effectors/plate.yaml
  objects:
    box:
      mesh: ../objects/box.stl
    tetrahedron:
      mesh: ../objects/tetrahedron.stl
  cages:
  - name: box-vv-cups
    type: vertex-vertex
    object: box
    object_pose:
      position:
      - 0.3
      - 0.0
      - 0.52
      rpy:
      - 0
      - 0
      - 90
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/hemispherical_cup.yaml
    separation:
      above_contact:
      - 0
      - 0.05
      step: 0.005
    search: bisect
    tolerance: 0.0005
  - name: tetrahedron-vf-cup-plate
    type: vertex-face
    object: tetrahedron
    object_pose:
      position:
      - 0.3
      - 0.0
      - 0.52
      rpy:
      - 0
      - 0
      - -45
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.05
      step: 0.005
    search: bisect
    tolerance: 0.0005
cages:
- name: box-vv-cups
  type: vertex-vertex
  object: box
  search: bisect
  separations:
  - 0.19184313122
  - 0.19684313122
  - 0.20184313122
  - 0.20684313122
  - 0.21184313122
  - 0.21684313122
  - 0.22184313122
  - 0.22684313122
  - 0.23184313122
  - 0.23684313122
  - 0.24184313122
  tolerance: 0.0005
  contact_separation: 0.19184313122013424
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 15.0
    checks: 25000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a6ecbc73f1c544b8
- name: tetrahedron-vf-cup-plate
  type: vertex-face
  object: tetrahedron
  search: bisect
  separations:
  - 0.081649661857
  - 0.086649661857
  - 0.091649661857
  - 0.096649661857
  - 0.101649661857
  - 0.106649661857
  - 0.111649661857
  - 0.116649661857
  - 0.121649661857
  - 0.126649661857
  - 0.131649661857
  tolerance: 0.0005
  contact_separation: 0.08164966185731187
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 15.0
    checks: 25000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 5e903d583b2d9202
