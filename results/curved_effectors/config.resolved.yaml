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
  config_hash: 344d218b5da525ab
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
  config_hash: ea20f6fd4bd1a718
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
  config_hash: 7ea77e679a1c081a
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
  config_hash: c7aaba8d616db777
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
  config_hash: 806a0dd3194b962f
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
  config_hash: f4ce2121dcaad62f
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
  config_hash: 3505edcc2659ed3f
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
  config_hash: fee81c1e4cd8049d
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
  config_hash: ca30f9a9e0b4b48d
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
  config_hash: aac665a8d454ea73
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
  config_hash: 864c2bc8ec2935df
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
  config_hash: d6a4aa43bbcb1c9f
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
  config_hash: ad85bd36a1ed215d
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
  config_hash: 19f392e9fc42b1b3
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
  config_hash: 2787ffe05d0792be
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
  config_hash: 307d54e10b02982f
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
  config_hash: e27ad03535f7889c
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
  config_hash: d275e2119f889b5b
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
  config_hash: b3bcd5da6658dd56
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
  config_hash: c9c11845d965a083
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
  config_hash: 97c70faaccaeb1b2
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
  config_hash: 5b61918d53c328a1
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
  config_hash: 31198ec6c7ba9002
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
  config_hash: d40ba253ed7f259d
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
  config_hash: 97a9f738dc277b3b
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
  config_hash: 9167f5a8174f2987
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
  config_hash: f820d7302ea3816d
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
  config_hash: 90e8645a15b22cf6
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
  config_hash: 942ff4e57db529c1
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
  config_hash: abe3f1469a46ecd6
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
  config_hash: abcec5521b116b60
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
  config_hash: 2cf50bcaa6321ecc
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
  config_hash: f95b3c89afdb04e5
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
  config_hash: e54aa0100ba3d9c4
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
  config_hash: 438aa31669010a1d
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
  config_hash: 24ee127d0f0e2915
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
  config_hash: 30d3d7d7011fc4ce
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
  config_hash: 02ec15d09cb0bd4c
