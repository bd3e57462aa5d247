# Cages for the whole-arm plans: a box on a vertex-vertex pair (two hemispherical cups) and a
# tetrahedron on a vertex-face pair (cup + plate), placed in front of the two-arm robot.
units: m
planner: {checks: 25000, time_limit: 15, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
definitions:
  - &cup ../effectors/hemispherical_cup.yaml
  - &plate ../effectors/plate.yaml
objects:
  box: {mesh: ../objects/box.stl}
  tetrahedron: {mesh: ../objects/tetrahedron.stl}
cages:
  - name: box-vv-cups
    type: vertex-vertex
    object: box
    object_pose: {position: [0.30, 0.0, 0.52], rpy: [0, 0, 90]}   # the diagonal pair runs left-right
    effectors: [*cup, *cup]
    separation: {above_contact: [0, 0.05], step: 0.005}
    search: bisect
    tolerance: 0.0005
  - name: tetrahedron-vf-cup-plate
    type: vertex-face
    object: tetrahedron
    object_pose: {position: [0.30, 0.0, 0.52], rpy: [0, 0, -45]}  # the vertex-face pair runs left-right
    effectors: [*cup, *plate]
    separation: {above_contact: [0, 0.05], step: 0.005}
    search: bisect
    tolerance: 0.0005
