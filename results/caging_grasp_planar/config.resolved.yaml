source: examples/caging_grasp_planar.yaml
units: m
raw:
  units: m
  display_units: mm
  planner:
    name: RRT
    checks: 20000
    time_limit: 30.0
    trials: 2
    seed: 1
  definitions:
    robot: &id001
      r_rigid: 0.02
      r_soft: 0.025
    sweep: &id002
      start: 0.0
      stop: 0.03
      step: 0.002
    margin: &id003
      samples: 16
      seed: 1
  objects:
    tee:
      polygon:
        type: t_shape
        bar_width: 0.11
        bar_height: 0.025
        stem_width: 0.025
        stem_height: 0.075
      thickness: 0.01
    ell:
      polygon:
        type: l_shape
        width: 0.11
        height: 0.09
        thickness: 0.025
      thickness: 0.01
    aitch:
      polygon:
        type: h_shape
        width: 0.1
        height: 0.1
        bar_thickness: 0.02
        post_thickness: 0.02
      thickness: 0.01
    you:
      polygon:
        type: u_shape
        width: 0.1
        height: 0.1
        thickness: 0.02
      thickness: 0.01
    cross:
      polygon:
        type: cross_shape
        arm_length: 0.11
        arm_width: 0.025
      thickness: 0.01
    rectangle:
      polygon:
        type: rectangle
        width: 0.1
        height: 0.05
      thickness: 0.01
  cages:
  - name: tee-lmn
    type: robots
    space: planar
    object: tee
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      positions:
      - - 0.0
        - 0.05297
      - - -0.0327
        - -0.01243
      - - 0.0327
        - -0.01243
  - name: ell-rays
    type: robots
    space: planar
    object: ell
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 75
        - 180
        - 315
  - name: aitch-rays
    type: robots
    space: planar
    object: aitch
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 0
        - 90
        - 270
  - name: you-rays
    type: robots
    space: planar
    object: you
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 90
        - 210
        - 300
  - name: cross-rays
    type: robots
    space: planar
    object: cross
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 45
        - 135
        - 225
  - name: rectangle-three
    type: robots
    space: planar
    object: rectangle
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 90
        - 210
        - 330
  - name: rectangle-two
    type: robots
    space: planar
    object: rectangle
    robots: *id001
    separation: *id002
    margin: *id003
    formation:
      rays:
        angles:
        - 0
        - 180
cages:
- name: tee-lmn
  type: robots
  object: tee
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: f22f4ad1c07517b9
- name: ell-rays
  type: robots
  object: ell
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 3d4389be0c318e05
- name: aitch-rays
  type: robots
  object: aitch
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: ad8a2f8b6f8fca8e
- name: you-rays
  type: robots
  object: you
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 5da95df07f08c606
- name: cross-rays
  type: robots
  object: cross
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: e14b4a945eddcc06
- name: rectangle-three
  type: robots
  object: rectangle
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 3e20092ba5a1288e
- name: rectangle-two
  type: robots
  object: rectangle
  search: sweep
  separations:
  - 0.0
  - 0.002
  - 0.004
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
  - 0.03
  tolerance: 0.00046875
  contact_separation: 0.0
  planner:
    names:
    - RRT
    time_limit: 30.0
    checks: 20000
    trials: 2
    seed: 1
    resolution: null
    probes: true
  tolerances:
    contact: null
    margin: null
    clearance_floor: null
  config_hash: 506cb308c1824cb4
