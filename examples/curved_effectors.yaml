# Curved-effector cages on antipodal element pairs (whole-arm grasping paper, Seo, Kim, Yim and Kumar).
# Every object x pair type that its convex hull has, with the paper's effectors: torus rings
# (46 mm inner radius) on vertices, a plate on faces, half-cylinders along edges. Each cage is
# swept at the paper's 1 cm resolution and bisected to 1 mm. Two extra cages use hemispherical
# cups where an analytic bound exists (spindle tips; the squat pyramid's apex over its base) or is
# asked for (cup on the cone's apex).
# The tetrahedron's edge pair also sits in 300 mm half-cylinders, long enough for the edge-edge
# analytic bound (its edges can reach the open ends of the 150 mm ones).
# Pairs that do not exist on a hull (a box has no strict vertex-face or edge-edge pair: its
# width pairs are face-face) are listed by `cageplan pairs`, not caged.
units: m
# a check budget: the same table on any machine; the time limit only caps a slow one (at 10 s it bound on a loaded
# 2-core machine in 46 rows, and a KPIECE1 run that had found the cone's escape at 80k checks stopped at 65k)
planner: {checks: 20000, time_limit: 60, trials: 3, seed: 1}
definitions:   # free-form; holds YAML anchors
  - &ring ../effectors/torus_ring.yaml
  - &plate ../effectors/plate.yaml
  - &trough ../effectors/half_cylinder.yaml
  - &cup ../effectors/hemispherical_cup.yaml
  - &large_plate ../effectors/plate_large.yaml
  - &long_trough ../effectors/half_cylinder_long.yaml
objects:
  tetrahedron: {mesh: ../objects/tetrahedron.stl}
  box: {mesh: ../objects/box.stl}
  cone: {mesh: ../objects/cone.stl}
  cone_like: {mesh: ../objects/cone_like.stl}
  spindle: {mesh: ../objects/spindle.stl}
  rock: {mesh: ../objects/rock.stl}
  pyramid: {mesh: ../objects/pyramid.stl}
cages:
  - name: tetrahedron-vv-1cm
    type: vertex-vertex
    object: tetrahedron
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: tetrahedron-vv-1mm
    type: vertex-vertex
    object: tetrahedron
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: tetrahedron-vf-1cm
    type: vertex-face
    object: tetrahedron
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: tetrahedron-vf-1mm
    type: vertex-face
    object: tetrahedron
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
    # the passage near the threshold is narrow: RRT found it in 1 of 6 seeds with 20k checks, 2 of 4 with 100k
    planner: {checks: 100000}
  - name: tetrahedron-ee-1cm
    type: edge-edge
    object: tetrahedron
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: tetrahedron-ee-1mm
    type: edge-edge
    object: tetrahedron
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: box-vv-1cm
    type: vertex-vertex
    object: box
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: box-vv-1mm
    type: vertex-vertex
    object: box
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: cone-vv-1cm
    type: vertex-vertex
    object: cone
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: cone-vv-1mm
    type: vertex-vertex
    object: cone
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: cone-vf-1cm
    type: vertex-face
    object: cone
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: cone-vf-1mm
    type: vertex-face
    object: cone
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: cone_like-vv-1cm
    type: vertex-vertex
    object: cone_like
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: cone_like-vv-1mm
    type: vertex-vertex
    object: cone_like
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  # The escape just above contact is a narrow passage: KPIECE1 needs 46k-78k checks for it (7 of 8 seeds at
  # contact + 0.55 mm, measured), so these two cages get 80k where the others get 20k.
  - name: cone_like-vf-1cm
    type: vertex-face
    object: cone_like
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    planner: {checks: 80000}
  - name: cone_like-vf-1mm
    type: vertex-face
    object: cone_like
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
    planner: {checks: 80000}
  - name: cone_like-ee-1cm
    type: edge-edge
    object: cone_like
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: cone_like-ee-1mm
    type: edge-edge
    object: cone_like
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: spindle-vv-1cm
    type: vertex-vertex
    object: spindle
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: spindle-vv-1mm
    type: vertex-vertex
    object: spindle
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: rock-vv-1cm
    type: vertex-vertex
    object: rock
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: rock-vv-1mm
    type: vertex-vertex
    object: rock
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: rock-vf-1cm
    type: vertex-face
    object: rock
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: rock-vf-1mm
    type: vertex-face
    object: rock
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: rock-ee-1cm
    type: edge-edge
    object: rock
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: rock-ee-1mm
    type: edge-edge
    object: rock
    effectors: [*trough, *trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: pyramid-vv-1cm
    type: vertex-vertex
    object: pyramid
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: pyramid-vv-1mm
    type: vertex-vertex
    object: pyramid
    effectors: [*ring, *ring]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: pyramid-vf-1cm
    type: vertex-face
    object: pyramid
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: pyramid-vf-1mm
    type: vertex-face
    object: pyramid
    effectors: [*ring, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: spindle-vv-cups-1cm
    type: vertex-vertex
    object: spindle
    effectors: [*cup, *cup]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: cone-vf-cup-1cm
    type: vertex-face
    object: cone
    effectors: [*cup, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: spindle-vv-cups-1mm
    type: vertex-vertex
    object: spindle
    effectors: [*cup, *cup]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: cone-vf-cup-1mm
    type: vertex-face
    object: cone
    effectors: [*cup, *plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: pyramid-vf-cup-1cm
    type: vertex-face
    object: pyramid
    effectors: [*cup, *large_plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: pyramid-vf-cup-1mm
    type: vertex-face
    object: pyramid
    effectors: [*cup, *large_plate]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
  - name: tetrahedron-ee-long-1cm
    type: edge-edge
    object: tetrahedron
    effectors: [*long_trough, *long_trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
  - name: tetrahedron-ee-long-1mm
    type: edge-edge
    object: tetrahedron
    effectors: [*long_trough, *long_trough]
    separation: {above_contact: [0, 0.07], step: 0.01}
    search: bisect
    tolerance: 0.001
