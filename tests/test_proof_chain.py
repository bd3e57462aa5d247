"""Proof chains: each separation takes over the previous one's cells, and proves exactly what a fresh proof does."""

from __future__ import annotations

import numpy as np
import scenes

from cageplan.proof import ProofChain, ProofOutcome, ProofSettings, far_region, prove_cage
from cageplan.proof.classify import CellStatus, Classifier
from cageplan.proof.obstacles import ObstacleField
from cageplan.proof.prove import CHAIN_FRAME_GROWTH

#: The sphere (r 20 mm) passes between two pins (r 5 mm) iff they stand more than 35.36 mm from the centre.
THRESHOLD = scenes.SPHERE_PIN_THRESHOLD
SETTINGS = ProofSettings(budget_s=600.0, max_cells=400_000)


def test_a_chain_proves_below_the_threshold_and_never_above_it_in_either_direction():
    chain = ProofChain(SETTINGS)
    separations = [THRESHOLD - 0.008, THRESHOLD - 0.002, THRESHOLD + 0.001, THRESHOLD - 0.004]
    results = [chain.prove(scenes.sphere_four_pins(s)) for s in separations]
    # above the threshold the pins have moved away from cells they blocked: those cells are classified again
    assert [r.outcome for r in results] == [
        ProofOutcome.PROVEN,
        ProofOutcome.PROVEN,
        ProofOutcome.NOT_PROVEN,
        ProofOutcome.PROVEN,
    ]
    assert results[0].reused_cells == 0 and results[1].reused_cells > 0 and results[3].reused_cells > 0
    # not proven by the reseated tree, so proven again from the roots: never less tight than a fresh proof
    assert results[2].reused_cells == 0 and "reseated, did not prove it" in results[2].message
    assert all(r.cells >= r.reused_cells for r in results)
    fresh = [prove_cage(scenes.sphere_four_pins(s), SETTINGS).outcome for s in separations]
    assert [r.outcome for r in results] == fresh


def test_a_reseated_tree_blocks_exactly_the_cells_a_fresh_classification_blocks():
    chain = ProofChain(SETTINGS)
    chain.prove(scenes.sphere_four_pins(THRESHOLD - 0.008))
    scene = scenes.sphere_four_pins(THRESHOLD - 0.003)
    assert chain.prove(scene).proven
    tree = chain.trees["full"]
    leaves = np.flatnonzero((tree.child[: tree.size] < 0) & (tree.status[: tree.size] != CellStatus.UNKNOWN))
    assert len(leaves) > 100
    fresh = Classifier(tree.classifier.spheres, ObstacleField.from_scene(scene))
    lower, upper = tree.boxes(leaves)
    again = fresh.classify(
        lower,
        upper,
        np.broadcast_to(np.eye(3), (len(leaves), 3, 3)),
        tree.theta(leaves),
        np.broadcast_to(fresh.full_mask(), (len(leaves),) + fresh.full_mask().shape),
    )
    blocked = tree.status[leaves] == CellStatus.BLOCKED
    assert blocked.any() and (~blocked).any()
    np.testing.assert_array_equal(blocked, again.status == CellStatus.BLOCKED)


def test_a_far_region_beyond_the_root_box_starts_a_fresh_tree():
    tight, wide = scenes.sphere_four_pins(THRESHOLD - 0.008), scenes.sphere_four_pins(12 * THRESHOLD)
    assert far_region(wide)[1] > CHAIN_FRAME_GROWTH * far_region(tight)[1]  # the premise: it cannot fit
    chain = ProofChain(SETTINGS)
    assert chain.prove(tight).proven
    result = chain.prove(wide)
    assert result.outcome is ProofOutcome.NOT_PROVEN and result.reused_cells == 0


def test_the_torus_under_a_fingertip_is_proven_along_a_chain_until_the_tip_clears_the_tube():
    """Threshold: the tube diameter, 16 mm. The axial stage's tree is taken over from tip height to tip height."""
    chain = ProofChain(SETTINGS)
    results = [chain.prove(scenes.torus_finger(tip, palm_height=0.02)) for tip in (0.004, 0.008, 0.020)]
    assert [r.outcome for r in results] == [ProofOutcome.PROVEN, ProofOutcome.PROVEN, ProofOutcome.NOT_PROVEN]
    assert [r.stage for r in results[:2]] == ["axial", "axial"] and results[1].reused_cells > 0
