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
from cageplan.planar.puzzles import PLAIN_PUZZLES, TURNING_PUZZLES, puzzle_config
from cageplan.query import Verdict

#: Yaw step of the oracle here (the bench uses a finer one); its error is inside the bracket.
YAW_STEP = math.radians(0.5)
#: Planning budget per query: validity checks, so the answer is the same on any machine.
CHECKS = 40_000
#: One puzzle per outline: T, U and L need a turn of more than 45 degrees, H and the cross do not.
PUZZLES = {spec.shape: spec for spec in reversed(TURNING_PUZZLES + PLAIN_PUZZLES)}
TURNING = {spec.shape for spec in TURNING_PUZZLES}


@pytest.fixture(scope="module", params=sorted(PUZZLES))
def judged(request, tmp_path_factory):
    """A puzzle, its oracle bracket and its cageplan family."""
    puzzle = PUZZLES[request.param].puzzle()
    start = (0.0, 0.0, puzzle.yaw)
    threshold = escape_threshold(puzzle.polygon, start, puzzle.discs_at, 0.0025, 0.04, tol=2e-4, yaw_step=YAW_STEP)
    folder = tmp_path_factory.mktemp(request.param)
    mesh_file = folder / "plate.stl"
    puzzle.mesh().export(mesh_file)
    config = load_config(puzzle_config(puzzle, mesh_file, {"values": [0.01]}), base_dir=folder)
    return puzzle, threshold, config.cages[0].family


def test_the_turn_the_escape_needs(judged):
    """T, U and L need more than 45 degrees; the H and the cross escape within 45 degrees (both proven)."""
    puzzle, threshold, _ = judged
    start = (0.0, 0.0, puzzle.yaw)
    above = puzzle.discs_at(threshold.upper + 0.002)
    windowed = planar_escape(puzzle.polygon, start, above, yaw_step=YAW_STEP, yaw_window=math.radians(45))
    full = planar_escape(puzzle.polygon, start, above, yaw_step=YAW_STEP)
    assert full.strict.verdict is PlanarVerdict.ESCAPES
    if puzzle.name.split("-")[0] in TURNING:
        assert windowed.lenient.verdict is PlanarVerdict.CAGED  # no escape turns by 45 degrees or less
        assert full.strict.max_turn > math.radians(45)
    else:
        assert windowed.strict.verdict is PlanarVerdict.ESCAPES  # an escape within 45 degrees exists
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


def test_an_orbit_probe_rolls_the_l_plate_round_its_corner_pin(tmp_path, monkeypatch):
    """The L-plate 2 mm above its threshold: the straight probes find nothing, an orbit about a disc escapes."""
    import cageplan.probes
    from cageplan.planar.puzzles import PuzzleSpec
    from cageplan.query import Finder, QuerySettings, run_query

    puzzle = PuzzleSpec("L", 0.020, (75.0, 180.0, 315.0)).puzzle()
    threshold = escape_threshold(
        puzzle.polygon, (0.0, 0.0, 0.0), puzzle.discs_at, 0.0025, 0.04, tol=2e-4, yaw_step=math.radians(1.0)
    )
    puzzle.mesh().export(tmp_path / "plate.stl")
    family = load_config(puzzle_config(puzzle, tmp_path / "plate.stl", {"values": [0.01]}), base_dir=tmp_path)
    scene = family.cages[0].family.scene(threshold.upper + 0.002)
    probes_only = QuerySettings(planner="RRT", max_checks=10, seed=1, probes=True)  # no planning to speak of
    found = run_query(scene, probes_only)
    assert found.verdict is Verdict.ESCAPED and found.found_by is Finder.PROBE
    assert found.message.startswith("probe: orbit ")
    monkeypatch.setattr(cageplan.probes, "ORBIT_ANGLES", ())
    monkeypatch.setattr(cageplan.probes, "SCREW_ANGLES", ())
    assert run_query(scene, probes_only).verdict is Verdict.NO_ESCAPE_FOUND  # without turning, no probe escapes
