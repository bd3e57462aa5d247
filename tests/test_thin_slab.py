"""Thin free space against an exact planar oracle: plates under a lid among discs (issue: thin slabs).

Each catalogue puzzle is a T-, L-, H-, U- or cross-shaped plate lying on a table
under a lid with 0.5 mm of room, among three vertical discs that touch it at
s = 0 and move out along their rays by s. The planar oracle
(:mod:`cageplan.planar.free_space`) brackets the separation at which an escape
first exists, with its grid error; cageplan must find a certified escape 2 mm
above the bracket and none 2 mm below it. Every puzzle needs a turn: the oracle
finds no escape that turns by at most 45 degrees, 2 mm above the threshold.
"""

from __future__ import annotations

import math

import pytest

from cageplan.api import default_settings, escape
from cageplan.config import load_config
from cageplan.planar.free_space import PlanarVerdict, escape_threshold, planar_escape
from cageplan.planar.puzzles import TURNING_PUZZLES, puzzle_config
from cageplan.query import Verdict

#: Yaw step of the oracle here (the bench uses a finer one); its error is inside the bracket.
YAW_STEP = math.radians(0.5)
#: Planning budget per query: validity checks, so the answer is the same on any machine.
CHECKS = 40_000
#: One puzzle per outline.
PUZZLES = {spec.shape: spec for spec in reversed(TURNING_PUZZLES)}


@pytest.fixture(scope="module", params=sorted(PUZZLES))
def judged(request, tmp_path_factory):
    """A puzzle, its oracle bracket and its cageplan family."""
    puzzle = PUZZLES[request.param].puzzle()
    start = (0.0, 0.0, puzzle.yaw)
    threshold = escape_threshold(
        puzzle.polygon, start, puzzle.discs_at, 0.0025, 0.04, tol=2e-4, yaw_step=YAW_STEP
    )
    folder = tmp_path_factory.mktemp(request.param)
    mesh_file = folder / "plate.stl"
    puzzle.mesh().export(mesh_file)
    config = load_config(puzzle_config(puzzle, mesh_file, {"values": [0.01]}), base_dir=folder)
    return puzzle, threshold, config.cages[0].family


def test_the_puzzle_needs_a_turn_of_45_degrees(judged):
    puzzle, threshold, _ = judged
    start = (0.0, 0.0, puzzle.yaw)
    above = puzzle.discs_at(threshold.upper + 0.002)
    windowed = planar_escape(puzzle.polygon, start, above, yaw_step=YAW_STEP, yaw_window=math.radians(45))
    assert windowed.lenient.verdict is PlanarVerdict.CAGED  # no escape turns by 45 degrees or less
    full = planar_escape(puzzle.polygon, start, above, yaw_step=YAW_STEP)
    assert full.strict.verdict is PlanarVerdict.ESCAPES and full.strict.max_turn > math.radians(45)
    assert threshold.upper - threshold.lower < 0.004  # the grid error, stated: the bracket is this narrow


def test_a_certified_escape_two_millimetres_above_the_oracle_threshold(judged):
    _, threshold, family = judged
    result = escape(family.scene(threshold.upper + 0.002), default_settings(max_checks=CHECKS, time_limit=30.0))
    assert result.verdict is Verdict.ESCAPED, result.message


def test_no_escape_two_millimetres_below_the_oracle_threshold(judged):
    _, threshold, family = judged
    result = escape(family.scene(threshold.lower - 0.002), default_settings(max_checks=CHECKS, time_limit=30.0))
    assert result.verdict is Verdict.NO_ESCAPE_FOUND, result.message
    assert result.slab is not None and result.slab.thin  # the start was seen as a slab
    assert result.slab.z < 0.001  # 0.5 mm of room above the plate
