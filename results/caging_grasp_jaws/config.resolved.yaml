source: examples/caging_grasp_jaws.yaml
units: m
raw:
  units: m
  display_units: mm
  planner:
    checks: 20000
    time_limit: 30.0
    trials: 1
  definitions:
    gripper: &id001
      count: 4
      link_radius: 0.003
      soft_radius: 0.006
      finger_length: 0.02
    cuboid_gripper: &id002
      count: 4
      link_radius: 0.003
      soft_radius: 0.006
      finger_length: 0.02
      opening_ratio: 0.75
    ring_gripper: &id003
      count: 4
      link_radius: 0.003
      soft_radius: 0.006
      finger_length: 0.03
  objects:
    ball:
      primitive:
        type: sphere
        radius: 0.02
    cuboid:
      primitive:
        type: box
        extents:
        - 0.04
        - 0.03
        - 0.025
    ring:
      primitive:
        type: torus
        major_radius: 0.02
        minor_radius: 0.007
    can:
      primitive:
        type: cylinder
        radius: 0.02
        height: 0.03
    tube:
      primitive:
        type: tube
        outer_radius: 0.02
        inner_radius: 0.014
        height: 0.03
    cup:
      primitive:
        type: cup
        outer_radius: 0.02
        inner_radius: 0.016
        height: 0.03
        bottom: 0.004
    dumbbell:
      primitive:
        type: dumbbell
        sphere_radius: 0.012
        bar_radius: 0.005
        bar_length: 0.016
    bulb:
      primitive:
        type: bulb
        radius: 0.016
        neck_radius: 0.006
        neck_length: 0.014
  cages:
  - name: ball-four-jaw
    type: jaws
    object: ball
    jaws: *id001
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      start: 0.046
      stop: 0.072
      step: 0.002
  - name: cuboid-four-jaw
    type: jaws
    object: cuboid
    jaws: *id002
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: ring-four-jaw
    type: jaws
    object: ring
    jaws: *id003
    margin:
      samples: 16
      seed: 1
      checks: 4000
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: can-four-jaw
    type: jaws
    object: can
    jaws: *id001
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: tube-four-jaw
    type: jaws
    object: tube
    jaws: *id001
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: cup-four-jaw
    type: jaws
    object: cup
    jaws: *id001
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: dumbbell-four-jaw
    type: jaws
    object: dumbbell
    object_pose:
      rpy:
      - 0
      - 90
      - 0
    jaws:
      count: 4
      link_radius: 0.003
      soft_radius: 0.006
      finger_length: 0.03
      opening_ratio: 0.25
      clearance: 0.004
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
  - name: bulb-four-jaw
    type: jaws
    object: bulb
    object_pose:
      rpy:
      - 0
      - 90
      - 0
    jaws:
      count: 4
      link_radius: 0.003
      soft_radius: 0.006
      finger_length: 0.02
      opening_ratio: 0.7
    separation:
      above_contact:
      - 0.0
      - 0.024
      step: 0.002
cages:
- name: ball-four-jaw
  type: jaws
  object: ball
  search: sweep
  separations:
  - 0.046
  - 0.048
  - 0.05
  - 0.052
  - 0.054
  - 0.056
  - 0.058
  - 0.06
  - 0.062
  - 0.064
  - 0.066
  - 0.068
  - 0.07
  - 0.072
  tolerance: 0.00040624999999999993
  contact_separation: 0.046000001921803625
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
  config_hash: f5d18763a513c9f6
- name: cuboid-four-jaw
  type: jaws
  object: cuboid
  search: sweep
  separations:
  - 0.047999557495
  - 0.049999557495
  - 0.051999557495
  - 0.053999557495
  - 0.055999557495
  - 0.057999557495
  - 0.059999557495
  - 0.061999557495
  - 0.063999557495
  - 0.065999557495
  - 0.067999557495
  - 0.069999557495
  - 0.071999557495
  tolerance: 0.000375
  contact_separation: 0.0479995574951175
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
  config_hash: 2616f0d815cb25fd
- name: ring-four-jaw
  type: jaws
  object: ring
  search: sweep
  separations:
  - 0.059999757405
  - 0.061999757405
  - 0.063999757405
  - 0.065999757405
  - 0.067999757405
  - 0.069999757405
  - 0.071999757405
  - 0.073999757405
  - 0.075999757405
  - 0.077999757405
  - 0.079999757405
  - 0.081999757405
  - 0.083999757405
  tolerance: 0.000375
  contact_separation: 0.059999757404769025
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
  config_hash: 592e87d416b9ba87
- name: can-four-jaw
  type: jaws
  object: can
  search: sweep
  separations:
  - 0.046000001922
  - 0.048000001922
  - 0.050000001922
  - 0.052000001922
  - 0.054000001922
  - 0.056000001922
  - 0.058000001922
  - 0.060000001922
  - 0.062000001922
  - 0.064000001922
  - 0.066000001922
  - 0.068000001922
  - 0.070000001922
  tolerance: 0.000375
  contact_separation: 0.046000001921803625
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
  config_hash: 546055881a84c2eb
- name: tube-four-jaw
  type: jaws
  object: tube
  search: sweep
  separations:
  - 0.045999979034
  - 0.047999979034
  - 0.049999979034
  - 0.051999979034
  - 0.053999979034
  - 0.055999979034
  - 0.057999979034
  - 0.059999979034
  - 0.061999979034
  - 0.063999979034
  - 0.065999979034
  - 0.067999979034
  - 0.069999979034
  tolerance: 0.000375
  contact_separation: 0.045999979033620034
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
  config_hash: 122b1333c38f7ec8
- name: cup-four-jaw
  type: jaws
  object: cup
  search: sweep
  separations:
  - 0.045999767318
  - 0.047999767318
  - 0.049999767318
  - 0.051999767318
  - 0.053999767318
  - 0.055999767318
  - 0.057999767318
  - 0.059999767318
  - 0.061999767318
  - 0.063999767318
  - 0.065999767318
  - 0.067999767318
  - 0.069999767318
  tolerance: 0.000375
  contact_separation: 0.0459997673179218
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
  config_hash: 9b18b5411ae4ee8b
- name: dumbbell-four-jaw
  type: jaws
  object: dumbbell
  search: sweep
  separations:
  - 0.069999893837
  - 0.071999893837
  - 0.073999893837
  - 0.075999893837
  - 0.077999893837
  - 0.079999893837
  - 0.081999893837
  - 0.083999893837
  - 0.085999893837
  - 0.087999893837
  - 0.089999893837
  - 0.091999893837
  - 0.093999893837
  tolerance: 0.000375
  contact_separation: 0.06999989383697011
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
  config_hash: 0f2d334158009b45
- name: bulb-four-jaw
  type: jaws
  object: bulb
  search: sweep
  separations:
  - 0.052000004644
  - 0.054000004644
  - 0.056000004644
  - 0.058000004644
  - 0.060000004644
  - 0.062000004644
  - 0.064000004644
  - 0.066000004644
  - 0.068000004644
  - 0.070000004644
  - 0.072000004644
  - 0.074000004644
  - 0.076000004644
  tolerance: 0.000375
  contact_separation: 0.05200000464408972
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
  config_hash: bda5ec7c591e850f
