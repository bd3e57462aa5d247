# The whole-arm grasping paper's experiments 4-6: the two-arm robot (z-y-z spine, two planar 3R
# arms) squeezes a box on a vertex-vertex pair and a tetrahedron on a vertex-face pair. The
# effector links reach the cage's contact points at s_pre = caged_max - margin, then follow
# them while the separation shrinks to contact. Run `cageplan verify examples/whole_arm_cages.yaml` first.
robot: ../robots/planar_two_arm.urdf
margin: 0.0005
standoff: 0.045           # effector mounts sit this far behind the contact points (cup depth)
initial: [0, 0, 0, 1.5, 0, 0, -1.5, 0, 0]   # arms spread sideways, clear of the object
time_limit: 3.0
squeeze_steps: 40
plans:
  - cage: {config: whole_arm_cages.yaml, name: box-vv-cups, summary: ../results/whole_arm_cages/summary.json}
    effector_links: [right_effector, left_effector]   # the pair's first contact is on the right (-y)
  - cage: {config: whole_arm_cages.yaml, name: tetrahedron-vf-cup-plate, summary: ../results/whole_arm_cages/summary.json}
    effector_links: [left_effector, right_effector]
