# Ring-type cages of scissors (Makita et al.): fingers hang from a palm
# through the handle holes; s is the fingertip height above the table.
# Analytic expectation: a handle can slip out only once s exceeds the
# vertical thickness of its band along some section (analytic_escape_lower).
units: m
planner: {checks: 150000, time_limit: 20, trials: 3, seed: 1}   # a check budget: the same table on any machine; the time limit only caps a slow one
objects:
  scissors_open: {mesh: ../objects/scissors_open.stl}
  scissors_closed: {mesh: ../objects/scissors_closed.stl}
  ycb_scissors: {mesh: ../objects/ycb_scissors/scissors.stl}
cages:
  - name: parametric-open-2-fingers
    type: ring
    object: scissors_open
    finger: ../effectors/ring_finger.yaml
    separation: {start: 0.004, stop: 0.012, step: 0.001}
  - name: parametric-closed-2-fingers
    type: ring
    object: scissors_closed
    finger: ../effectors/ring_finger.yaml
    separation: {start: 0.004, stop: 0.012, step: 0.001}
  - name: ycb-scan-1-finger
    type: ring
    object: ycb_scissors
    finger: ../effectors/ring_finger.yaml
    holes: [0]                  # the larger handle hole (1030 mm2)
    separation: {start: 0.008, stop: 0.018, step: 0.001}
  - name: ycb-scan-2-fingers
    type: ring
    object: ycb_scissors
    finger: ../effectors/ring_finger.yaml
    separation: {start: 0.008, stop: 0.018, step: 0.001}
  - name: parametric-open-closing
    # the closing motion at a fixed 5 mm tip height: s is the finger spread, from the hole centres down to contact
    type: ring
    object: scissors_open
    finger: ../effectors/ring_finger.yaml
    mode: spread
    tip_height: 0.005
    separation: {start: 0.056, stop: 0.064, step: 0.002}
