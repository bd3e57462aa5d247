# Caging-based grasping in the plane (Maeda et al.): circular robots with a rigid core and a soft layer around
# flat objects. The rigid parts must cage (no certified escape of the object in x, y and yaw); the soft parts must
# hold (no placement inside the cage that no soft layer touches). s is each robot's distance moved out from where
# it touches the object (formation `rays`) or from the paper's l-m-n placement (the T).
units: m
display_units: mm
planner: {name: RRT, checks: 20000, time_limit: 30.0, trials: 2, seed: 1}
definitions:
  robot: &robot {r_rigid: 0.020, r_soft: 0.025}
  sweep: &sweep {start: 0.0, stop: 0.030, step: 0.002}
  # position_margin, sampled where the T's closed form does not apply (beside it: position_margin_sampled): the
  # largest per-robot error e such that the formation backed off until every robot is e clear of the object, each
  # robot then moved by up to e (16 seeded draws), stays caged and held by the exact planar oracle
  margin: &margin {samples: 16, seed: 1}
objects:
  tee: {polygon: {type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}, thickness: 0.010}
  ell: {polygon: {type: l_shape, width: 0.110, height: 0.090, thickness: 0.025}, thickness: 0.010}
  aitch: {polygon: {type: h_shape, width: 0.100, height: 0.100, bar_thickness: 0.020, post_thickness: 0.020}, thickness: 0.010}
  you: {polygon: {type: u_shape, width: 0.100, height: 0.100, thickness: 0.020}, thickness: 0.010}
  cross: {polygon: {type: cross_shape, arm_length: 0.110, arm_width: 0.025}, thickness: 0.010}
  rectangle: {polygon: {type: rectangle, width: 0.100, height: 0.050}, thickness: 0.010}
cages:
  # the paper's T: l above the bar, m and n in the armpits (0.2 mm clear of the T at s = 0)
  - {name: tee-lmn, type: robots, space: planar, object: tee, robots: *robot, separation: *sweep, margin: *margin,
     formation: {positions: [[0.0, 0.05297], [-0.0327, -0.01243], [0.0327, -0.01243]]}}
  - {name: ell-rays, type: robots, space: planar, object: ell, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [75, 180, 315]}}}
  - {name: aitch-rays, type: robots, space: planar, object: aitch, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [0, 90, 270]}}}
  - {name: you-rays, type: robots, space: planar, object: you, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [90, 210, 300]}}}
  - {name: cross-rays, type: robots, space: planar, object: cross, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [45, 135, 225]}}}
  - {name: rectangle-three, type: robots, space: planar, object: rectangle, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [90, 210, 330]}}}
  - {name: rectangle-two, type: robots, space: planar, object: rectangle, robots: *robot, separation: *sweep, margin: *margin,
     formation: {rays: {angles: [0, 180]}}}
