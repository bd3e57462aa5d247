source: examples/curved_effectors.yaml
units: m
raw:
  units: m
  planner:
    checks: 20000
    time_limit: 60
    trials: 3
    seed: 1
  definitions:
  - ../effectors/torus_ring.yaml
  - ../effectors/plate.yaml
  - ../effectors/half_cylinder.yaml
  - ../effectors/hemispherical_cup.yaml
  - ../effectors/plate_large.yaml
  - ../effectors/half_cylinder_long.yaml
  objects:
    tetrahedron:
      mesh: ../objects/tetrahedron.stl
    box:
      mesh: ../objects/box.stl
    cone:
      mesh: ../objects/cone.stl
    cone_like:
      mesh: ../objects/cone_like.stl
    spindle:
      mesh: ../objects/spindle.stl
    rock:
      mesh: ../objects/rock.stl
    pyramid:
      mesh: ../objects/pyramid.stl
  cages:
  - name: tetrahedron-vv-1cm
    type: vertex-vertex
    object: tetrahedron
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: tetrahedron-vv-1mm
    type: vertex-vertex
    object: tetrahedron
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: tetrahedron-vf-1cm
    type: vertex-face
    object: tetrahedron
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: tetrahedron-vf-1mm
    type: vertex-face
    object: tetrahedron
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
    planner:
      checks: 100000
  - name: tetrahedron-ee-1cm
    type: edge-edge
    object: tetrahedron
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: tetrahedron-ee-1mm
    type: edge-edge
    object: tetrahedron
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: box-vv-1cm
    type: vertex-vertex
    object: box
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: box-vv-1mm
    type: vertex-vertex
    object: box
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: cone-vv-1cm
    type: vertex-vertex
    object: cone
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: cone-vv-1mm
    type: vertex-vertex
    object: cone
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: cone-vf-1cm
    type: vertex-face
    object: cone
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: cone-vf-1mm
    type: vertex-face
    object: cone
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: cone_like-vv-1cm
    type: vertex-vertex
    object: cone_like
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: cone_like-vv-1mm
    type: vertex-vertex
    object: cone_like
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: cone_like-vf-1cm
    type: vertex-face
    object: cone_like
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    planner:
      checks: 80000
  - name: cone_like-vf-1mm
    type: vertex-face
    object: cone_like
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
    planner:
      checks: 80000
  - name: cone_like-ee-1cm
    type: edge-edge
    object: cone_like
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: cone_like-ee-1mm
    type: edge-edge
    object: cone_like
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: spindle-vv-1cm
    type: vertex-vertex
    object: spindle
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: spindle-vv-1mm
    type: vertex-vertex
    object: spindle
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: rock-vv-1cm
    type: vertex-vertex
    object: rock
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: rock-vv-1mm
    type: vertex-vertex
    object: rock
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: rock-vf-1cm
    type: vertex-face
    object: rock
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: rock-vf-1mm
    type: vertex-face
    object: rock
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: rock-ee-1cm
    type: edge-edge
    object: rock
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: rock-ee-1mm
    type: edge-edge
    object: rock
    effectors:
    - ../effectors/half_cylinder.yaml
    - ../effectors/half_cylinder.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: pyramid-vv-1cm
    type: vertex-vertex
    object: pyramid
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: pyramid-vv-1mm
    type: vertex-vertex
    object: pyramid
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/torus_ring.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: pyramid-vf-1cm
    type: vertex-face
    object: pyramid
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: pyramid-vf-1mm
    type: vertex-face
    object: pyramid
    effectors:
    - ../effectors/torus_ring.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: spindle-vv-cups-1cm
    type: vertex-vertex
    object: spindle
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/hemispherical_cup.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: cone-vf-cup-1cm
    type: vertex-face
    object: cone
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: spindle-vv-cups-1mm
    type: vertex-vertex
    object: spindle
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/hemispherical_cup.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: cone-vf-cup-1mm
    type: vertex-face
    object: cone
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/plate.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: pyramid-vf-cup-1cm
    type: vertex-face
    object: pyramid
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/plate_large.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: pyramid-vf-cup-1mm
    type: vertex-face
    object: pyramid
    effectors:
    - ../effectors/hemispherical_cup.yaml
    - ../effectors/plate_large.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
  - name: tetrahedron-ee-long-1cm
    type: edge-edge
    object: tetrahedron
    effectors:
    - ../effectors/half_cylinder_long.yaml
    - ../effectors/half_cylinder_long.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
  - name: tetrahedron-ee-long-1mm
    type: edge-edge
    object: tetrahedron
    effectors:
    - ../effectors/half_cylinder_long.yaml
    - ../effectors/half_cylinder_long.yaml
    separation:
      above_contact:
      - 0
      - 0.07
      step: 0.01
    search: bisect
    tolerance: 0.001
cages:
- name: tetrahedron-vv-1cm
  type: vertex-vertex
  object: tetrahedron
  search: sweep
  separations:
  - 0.058436596197
  - 0.068436596197
  - 0.078436596197
  - 0.088436596197
  - 0.098436596197
  - 0.108436596197
  - 0.118436596197
  - 0.128436596197
  tolerance: 0.00109375
  contact_separation: 0.05843659619683032
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a020b87730d9936f
- name: tetrahedron-vv-1mm
  type: vertex-vertex
  object: tetrahedron
  search: bisect
  separations:
  - 0.058436596197
  - 0.068436596197
  - 0.078436596197
  - 0.088436596197
  - 0.098436596197
  - 0.108436596197
  - 0.118436596197
  - 0.128436596197
  tolerance: 0.001
  contact_separation: 0.05843659619683032
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: add64090e734d856
- name: tetrahedron-vf-1cm
  type: vertex-face
  object: tetrahedron
  search: sweep
  separations:
  - 0.019840385488
  - 0.029840385488
  - 0.039840385488
  - 0.049840385488
  - 0.059840385488
  - 0.069840385488
  - 0.079840385488
  - 0.089840385488
  tolerance: 0.00109375
  contact_separation: 0.019840385488341446
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8aa70044bb79076d
- name: tetrahedron-vf-1mm
  type: vertex-face
  object: tetrahedron
  search: bisect
  separations:
  - 0.019840385488
  - 0.029840385488
  - 0.039840385488
  - 0.049840385488
  - 0.059840385488
  - 0.069840385488
  - 0.079840385488
  - 0.089840385488
  tolerance: 0.001
  contact_separation: 0.019840385488341446
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 100000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c3148495d6fe471a
- name: tetrahedron-ee-1cm
  type: edge-edge
  object: tetrahedron
  search: sweep
  separations:
  - 0.070738719211
  - 0.080738719211
  - 0.090738719211
  - 0.100738719211
  - 0.110738719211
  - 0.120738719211
  - 0.130738719211
  - 0.140738719211
  tolerance: 0.00109375
  contact_separation: 0.07073871921140498
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c9c9d55532c76a70
- name: tetrahedron-ee-1mm
  type: edge-edge
  object: tetrahedron
  search: bisect
  separations:
  - 0.070738719211
  - 0.080738719211
  - 0.090738719211
  - 0.100738719211
  - 0.110738719211
  - 0.120738719211
  - 0.130738719211
  - 0.140738719211
  tolerance: 0.001
  contact_separation: 0.07073871921140498
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: d6c6418d252cba48
- name: box-vv-1cm
  type: vertex-vertex
  object: box
  search: sweep
  separations:
  - 0.129531686509
  - 0.139531686509
  - 0.149531686509
  - 0.159531686509
  - 0.169531686509
  - 0.179531686509
  - 0.189531686509
  - 0.199531686509
  tolerance: 0.00109375
  contact_separation: 0.12953168650924285
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c6e88a5ca998b71f
- name: box-vv-1mm
  type: vertex-vertex
  object: box
  search: bisect
  separations:
  - 0.129531686509
  - 0.139531686509
  - 0.149531686509
  - 0.159531686509
  - 0.169531686509
  - 0.179531686509
  - 0.189531686509
  - 0.199531686509
  tolerance: 0.001
  contact_separation: 0.12953168650924285
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 02f1b18a1ebacc4d
- name: cone-vv-1cm
  type: vertex-vertex
  object: cone
  search: sweep
  separations:
  - 0.059174334305
  - 0.069174334305
  - 0.079174334305
  - 0.089174334305
  - 0.099174334305
  - 0.109174334305
  - 0.119174334305
  - 0.129174334305
  tolerance: 0.00109375
  contact_separation: 0.05917433430469863
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: e2a3c02b2675e018
- name: cone-vv-1mm
  type: vertex-vertex
  object: cone
  search: bisect
  separations:
  - 0.059174334305
  - 0.069174334305
  - 0.079174334305
  - 0.089174334305
  - 0.099174334305
  - 0.109174334305
  - 0.119174334305
  - 0.129174334305
  tolerance: 0.001
  contact_separation: 0.05917433430469863
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8aa93466771e8a14
- name: cone-vf-1cm
  type: vertex-face
  object: cone
  search: sweep
  separations:
  - 0.10000000149
  - 0.11000000149
  - 0.12000000149
  - 0.13000000149
  - 0.14000000149
  - 0.15000000149
  - 0.16000000149
  - 0.17000000149
  tolerance: 0.00109375
  contact_separation: 0.10000000149011612
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: b7326fd321323457
- name: cone-vf-1mm
  type: vertex-face
  object: cone
  search: bisect
  separations:
  - 0.10000000149
  - 0.11000000149
  - 0.12000000149
  - 0.13000000149
  - 0.14000000149
  - 0.15000000149
  - 0.16000000149
  - 0.17000000149
  tolerance: 0.001
  contact_separation: 0.10000000149011612
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 2d6e99f4a9c8fbf6
- name: cone_like-vv-1cm
  type: vertex-vertex
  object: cone_like
  search: sweep
  separations:
  - 0.060727858347
  - 0.070727858347
  - 0.080727858347
  - 0.090727858347
  - 0.100727858347
  - 0.110727858347
  - 0.120727858347
  - 0.130727858347
  tolerance: 0.00109375
  contact_separation: 0.060727858347438185
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8f05903ad6cf0f81
- name: cone_like-vv-1mm
  type: vertex-vertex
  object: cone_like
  search: bisect
  separations:
  - 0.060727858347
  - 0.070727858347
  - 0.080727858347
  - 0.090727858347
  - 0.100727858347
  - 0.110727858347
  - 0.120727858347
  - 0.130727858347
  tolerance: 0.001
  contact_separation: 0.060727858347438185
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8b9c5a1f2a1af6a6
- name: cone_like-vf-1cm
  type: vertex-face
  object: cone_like
  search: sweep
  separations:
  - 0.034365454635
  - 0.044365454635
  - 0.054365454635
  - 0.064365454635
  - 0.074365454635
  - 0.084365454635
  - 0.094365454635
  - 0.104365454635
  tolerance: 0.00109375
  contact_separation: 0.03436545463463507
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 80000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 3ad16db98ec51d2c
- name: cone_like-vf-1mm
  type: vertex-face
  object: cone_like
  search: bisect
  separations:
  - 0.034365454635
  - 0.044365454635
  - 0.054365454635
  - 0.064365454635
  - 0.074365454635
  - 0.084365454635
  - 0.094365454635
  - 0.104365454635
  tolerance: 0.001
  contact_separation: 0.03436545463463507
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 80000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 6badc149fd983d87
- name: cone_like-ee-1cm
  type: edge-edge
  object: cone_like
  search: sweep
  separations:
  - 0.082110374651
  - 0.092110374651
  - 0.102110374651
  - 0.112110374651
  - 0.122110374651
  - 0.132110374651
  - 0.142110374651
  - 0.152110374651
  tolerance: 0.00109375
  contact_separation: 0.08211037465056073
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: faf6cb888ba651f9
- name: cone_like-ee-1mm
  type: edge-edge
  object: cone_like
  search: bisect
  separations:
  - 0.082110374651
  - 0.092110374651
  - 0.102110374651
  - 0.112110374651
  - 0.122110374651
  - 0.132110374651
  - 0.142110374651
  - 0.152110374651
  tolerance: 0.001
  contact_separation: 0.08211037465056073
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c615ab5d8de4a7c1
- name: spindle-vv-1cm
  type: vertex-vertex
  object: spindle
  search: sweep
  separations:
  - 0.140000000596
  - 0.150000000596
  - 0.160000000596
  - 0.170000000596
  - 0.180000000596
  - 0.190000000596
  - 0.200000000596
  - 0.210000000596
  tolerance: 0.00109375
  contact_separation: 0.14000000059604645
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a7221444059d3198
- name: spindle-vv-1mm
  type: vertex-vertex
  object: spindle
  search: bisect
  separations:
  - 0.140000000596
  - 0.150000000596
  - 0.160000000596
  - 0.170000000596
  - 0.180000000596
  - 0.190000000596
  - 0.200000000596
  - 0.210000000596
  tolerance: 0.001
  contact_separation: 0.14000000059604645
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 1b8b77efdbf0b92f
- name: rock-vv-1cm
  type: vertex-vertex
  object: rock
  search: sweep
  separations:
  - 0.058440321286
  - 0.068440321286
  - 0.078440321286
  - 0.088440321286
  - 0.098440321286
  - 0.108440321286
  - 0.118440321286
  - 0.128440321286
  tolerance: 0.00109375
  contact_separation: 0.05844032128620866
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 18fdd7a658d8dae8
- name: rock-vv-1mm
  type: vertex-vertex
  object: rock
  search: bisect
  separations:
  - 0.058440321286
  - 0.068440321286
  - 0.078440321286
  - 0.088440321286
  - 0.098440321286
  - 0.108440321286
  - 0.118440321286
  - 0.128440321286
  tolerance: 0.001
  contact_separation: 0.05844032128620866
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 6c0147b45323057f
- name: rock-vf-1cm
  type: vertex-face
  object: rock
  search: sweep
  separations:
  - 0.076133232846
  - 0.086133232846
  - 0.096133232846
  - 0.106133232846
  - 0.116133232846
  - 0.126133232846
  - 0.136133232846
  - 0.146133232846
  tolerance: 0.00109375
  contact_separation: 0.07613323284645897
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 2045e350e80969c9
- name: rock-vf-1mm
  type: vertex-face
  object: rock
  search: bisect
  separations:
  - 0.076133232846
  - 0.086133232846
  - 0.096133232846
  - 0.106133232846
  - 0.116133232846
  - 0.126133232846
  - 0.136133232846
  - 0.146133232846
  tolerance: 0.001
  contact_separation: 0.07613323284645897
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: db9643bf66930cef
- name: rock-ee-1cm
  type: edge-edge
  object: rock
  search: sweep
  separations:
  - 0.118082139266
  - 0.128082139266
  - 0.138082139266
  - 0.148082139266
  - 0.158082139266
  - 0.168082139266
  - 0.178082139266
  - 0.188082139266
  tolerance: 0.00109375
  contact_separation: 0.11808213926625327
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c5a5631027862a33
- name: rock-ee-1mm
  type: edge-edge
  object: rock
  search: bisect
  separations:
  - 0.118082139266
  - 0.128082139266
  - 0.138082139266
  - 0.148082139266
  - 0.158082139266
  - 0.168082139266
  - 0.178082139266
  - 0.188082139266
  tolerance: 0.001
  contact_separation: 0.11808213926625327
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: f71b2e738ecc504f
- name: pyramid-vv-1cm
  type: vertex-vertex
  object: pyramid
  search: sweep
  separations:
  - 0.08598996887
  - 0.09598996887
  - 0.10598996887
  - 0.11598996887
  - 0.12598996887
  - 0.13598996887
  - 0.14598996887
  - 0.15598996887
  tolerance: 0.00109375
  contact_separation: 0.08598996887016226
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 5342a8100e12f512
- name: pyramid-vv-1mm
  type: vertex-vertex
  object: pyramid
  search: bisect
  separations:
  - 0.08598996887
  - 0.09598996887
  - 0.10598996887
  - 0.11598996887
  - 0.12598996887
  - 0.13598996887
  - 0.14598996887
  - 0.15598996887
  tolerance: 0.001
  contact_separation: 0.08598996887016226
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 5339b6878bab8b97
- name: pyramid-vf-1cm
  type: vertex-face
  object: pyramid
  search: sweep
  separations:
  - 0.034672746767
  - 0.044672746767
  - 0.054672746767
  - 0.064672746767
  - 0.074672746767
  - 0.084672746767
  - 0.094672746767
  - 0.104672746767
  tolerance: 0.00109375
  contact_separation: 0.034672746766579166
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 002632555e71bda6
- name: pyramid-vf-1mm
  type: vertex-face
  object: pyramid
  search: bisect
  separations:
  - 0.034672746767
  - 0.044672746767
  - 0.054672746767
  - 0.064672746767
  - 0.074672746767
  - 0.084672746767
  - 0.094672746767
  - 0.104672746767
  tolerance: 0.001
  contact_separation: 0.034672746766579166
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 04120312874a4d4f
- name: spindle-vv-cups-1cm
  type: vertex-vertex
  object: spindle
  search: sweep
  separations:
  - 0.140000000596
  - 0.150000000596
  - 0.160000000596
  - 0.170000000596
  - 0.180000000596
  - 0.190000000596
  - 0.200000000596
  - 0.210000000596
  tolerance: 0.00109375
  contact_separation: 0.14000000059604645
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: c0e9512e48b5870b
- name: cone-vf-cup-1cm
  type: vertex-face
  object: cone
  search: sweep
  separations:
  - 0.10000000149
  - 0.11000000149
  - 0.12000000149
  - 0.13000000149
  - 0.14000000149
  - 0.15000000149
  - 0.16000000149
  - 0.17000000149
  tolerance: 0.00109375
  contact_separation: 0.10000000149011612
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 7dbcab552483647d
- name: spindle-vv-cups-1mm
  type: vertex-vertex
  object: spindle
  search: bisect
  separations:
  - 0.140000000596
  - 0.150000000596
  - 0.160000000596
  - 0.170000000596
  - 0.180000000596
  - 0.190000000596
  - 0.200000000596
  - 0.210000000596
  tolerance: 0.001
  contact_separation: 0.14000000059604645
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 21e5ae40cf78f4e6
- name: cone-vf-cup-1mm
  type: vertex-face
  object: cone
  search: bisect
  separations:
  - 0.10000000149
  - 0.11000000149
  - 0.12000000149
  - 0.13000000149
  - 0.14000000149
  - 0.15000000149
  - 0.16000000149
  - 0.17000000149
  tolerance: 0.001
  contact_separation: 0.10000000149011612
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: a6fcd26837c8a63b
- name: pyramid-vf-cup-1cm
  type: vertex-face
  object: pyramid
  search: sweep
  separations:
  - 0.072019101989
  - 0.082019101989
  - 0.092019101989
  - 0.102019101989
  - 0.112019101989
  - 0.122019101989
  - 0.132019101989
  - 0.142019101989
  tolerance: 0.00109375
  contact_separation: 0.07201910198890471
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 0c926a8010ce5024
- name: pyramid-vf-cup-1mm
  type: vertex-face
  object: pyramid
  search: bisect
  separations:
  - 0.072019101989
  - 0.082019101989
  - 0.092019101989
  - 0.102019101989
  - 0.112019101989
  - 0.122019101989
  - 0.132019101989
  - 0.142019101989
  tolerance: 0.001
  contact_separation: 0.07201910198890471
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 5a2d9e9a805dfbb3
- name: tetrahedron-ee-long-1cm
  type: edge-edge
  object: tetrahedron
  search: sweep
  separations:
  - 0.070738719211
  - 0.080738719211
  - 0.090738719211
  - 0.100738719211
  - 0.110738719211
  - 0.120738719211
  - 0.130738719211
  - 0.140738719211
  tolerance: 0.00109375
  contact_separation: 0.07073871921140498
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 94d43df912c8e972
- name: tetrahedron-ee-long-1mm
  type: edge-edge
  object: tetrahedron
  search: bisect
  separations:
  - 0.070738719211
  - 0.080738719211
  - 0.090738719211
  - 0.100738719211
  - 0.110738719211
  - 0.120738719211
  - 0.130738719211
  - 0.140738719211
  tolerance: 0.001
  contact_separation: 0.07073871921140498
  planner:
    names:
    - RRT
    - KPIECE1
    - RRTConnect
    time_limit: 60.0
    checks: 20000
    trials: 3
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 8852157dba851135
