"""Proofs against known answers: proven below an analytic threshold, never proven where an escape is certified."""

from __future__ import annotations

import pytest
import scenes

from cageplan.proof import ProofOutcome, ProofSettings, prove_cage
from cageplan.query import QuerySettings, Verdict, run_query

#: Pins at s from the centre: the sphere (r 20 mm) passes between two pins (r 5 mm) iff s > 35.36 mm.
THRESHOLD = scenes.SPHERE_PIN_THRESHOLD


def prove(scene, budget_s: float = 30.0):
    return prove_cage(scene, ProofSettings(budget_s=budget_s))


@pytest.mark.parametrize("below", [0.008, 0.002])
def test_the_sphere_among_four_pins_is_proven_below_its_threshold(below):
    result = prove(scenes.sphere_four_pins(THRESHOLD - below))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert result.rotation == "none"  # a sphere needs no rotation cells


def test_the_sphere_among_four_pins_is_not_proven_where_it_escapes_and_the_escape_is_certified():
    scene = scenes.sphere_four_pins(THRESHOLD + 0.001)
    result = prove(scene)
    assert result.outcome is ProofOutcome.NOT_PROVEN, result.message
    escape = run_query(scene, QuerySettings(planner="RRT", max_checks=20_000, time_limit=30.0, seed=1))
    assert escape.verdict is Verdict.ESCAPED  # the oracle's other half: the escape the proof left open exists


def test_two_parallel_plates_are_never_proven():
    for gap in (0.0, 0.004):
        assert prove(scenes.parallel_plates(gap)).outcome is ProofOutcome.NOT_PROVEN


def test_a_sphere_inside_a_closed_box_of_one_millimetre_walls_is_proven():
    result = prove(scenes.closed_box(wall=0.001))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert result.min_cell < 0.001  # finer than the wall: the wall's cells can be blocked, not counted free
