"""Caging-based grasping with rigid and soft parts: the rigid parts cage, the soft layers hold."""

import numpy as np
import pytest
from conftest import REPO

from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import QuerySettings, Verdict, run_query
from cageplan.runner import Runner
from cageplan.soft import soft_compressions, soft_hold

RADIUS, PIN, SLEEVE = 20.0, 5.0, 2.0  # mm, as in examples/soft_grasp.yaml
RIGID_THRESHOLD = (2 * RADIUS + 2 * PIN) / np.sqrt(2)  # pins' surfaces 40 mm apart
SOFT_THRESHOLD = RADIUS + PIN + SLEEVE  # sleeves leave the ball


def soft_config(write_config, values=None):
    text = (REPO / "examples" / "soft_grasp.yaml").read_text()
    if values is not None:
        text = text.replace("separation: {start: 25, stop: 43, step: 1}", f"separation: {{values: {values}}}")
        text = text.replace("trials: 3", "trials: 1")
    return load_config(write_config(text))


def soft_cage(write_config):
    return soft_config(write_config).cages[0]


def test_each_soft_layer_is_compressed_by_its_thickness_minus_the_gap(write_config):
    family = soft_cage(write_config).family
    for separation in (25.0, 26.0, 26.5, 30.0):
        compressions = soft_compressions(family.scene(separation))
        gap = separation - RADIUS - PIN
        assert sorted(compressions) == ["pin1", "pin2", "pin3", "pin4"]  # the palm is rigid
        for pin in ("pin1", "pin2", "pin3", "pin4"):
            assert compressions[pin] == pytest.approx(SLEEVE - gap, abs=1e-9)


def test_soft_contact_is_lost_where_the_sleeves_leave_the_ball(write_config):
    assert soft_cage(write_config).family.soft_contact_max == pytest.approx(SOFT_THRESHOLD, abs=1e-5)


def test_escape_queries_see_only_the_rigid_parts(write_config):
    family = soft_cage(write_config).family
    # rigid pins 1 mm too close for the ball, even before counting the sleeves: caged
    caged = run_query(
        family.scene(RIGID_THRESHOLD - 1.0), QuerySettings(planner="RRT", time_limit=30.0, max_checks=60_000, seed=3)
    )
    assert caged.verdict is Verdict.NO_ESCAPE_FOUND
    # rigid gap 2.8 mm wider than the ball, sleeves' gap 2.8 mm narrower: the ball squeezes through the soft parts
    squeeze = run_query(
        family.scene(RIGID_THRESHOLD + 2.0),
        QuerySettings(planner="RRT", time_limit=30.0, max_checks=4_000, seed=3, probes=True),
    )
    assert squeeze.verdict is Verdict.ESCAPED, squeeze.message


def test_the_sleeves_hold_the_ball_everywhere_in_its_cage_iff_they_reach_it_at_the_centre(write_config):
    family = soft_cage(write_config).family
    held = soft_hold(family.scene(SOFT_THRESHOLD - 0.5), QuerySettings(), seed=1)
    assert held.samples > 20 and held.loose == 0  # 1.5 mm from every core: the nearest sleeve always presses
    loose = soft_hold(family.scene(SOFT_THRESHOLD + 1.0), QuerySettings(), seed=1)
    assert loose.loose > 0
    assert np.allclose(loose.loose_pose[:3], family.object.pose[:3, 3])  # the start is already loose


def test_grasp_max_is_the_largest_caged_separation_where_the_ball_is_held(write_config, tmp_path):
    config = soft_config(write_config, values="[26, 28, 30, 38]")
    (summary,), rows = Runner(config, tmp_path / "out").run()
    assert summary.caged_max == 30.0 and summary.escape_min == 38.0
    assert summary.soft_contact_max == pytest.approx(SOFT_THRESHOLD, abs=1e-5)
    assert summary.grasp_max == 26.0  # at 28 and 30 the rigid pins still cage the ball, but it sits loose
    assert summary.soft_holds[26.0][0] == 0 and summary.soft_holds[28.0][0] > 0
    assert summary.row()["grasp_max"] == 26.0
    assert [row.soft_samples is None for row in rows] == [False, False, False, True]  # no hold check once escaped


def test_a_soft_cage_needs_a_soft_layer(write_config):
    text = (REPO / "examples" / "soft_grasp.yaml").read_text().replace(", soft_layer: 2}", "}")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [
        "cages[0].effectors: a soft cage needs at least one effector with soft_layer > 0, got none"
    ]


def test_negative_soft_layer_is_a_config_error(write_config):
    text = (
        (REPO / "examples" / "soft_grasp.yaml")
        .read_text()
        .replace("[0, -1, 0], soft_layer: 2}", "[0, -1, 0], soft_layer: -2}")
    )
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == ["cages[0].effectors[3].soft_layer: must be >= 0, got -2"]


def test_verify_prints_grasp_max_for_soft_cages(write_config, tmp_path, capsys):
    from cageplan.cli import main

    text = (REPO / "examples" / "soft_grasp.yaml").read_text()
    text = text.replace("separation: {start: 25, stop: 43, step: 1}", "separation: {values: [26, 28, 38]}")
    path = write_config(text.replace("trials: 3", "trials: 1"))
    assert main(["verify", str(path), "--out", str(tmp_path / "out"), "--no-plots"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "lengths in mm"
    # a sphere: its caged separations are proven (proof: auto), which the table shows first
    assert lines[1].split() == ["cage", "object", "proven", "caged_max", "escape_min", "queries", "grasp_max"]
    assert lines[2].split() == ["soft-sleeved-pins", "ball", "28.00", "28.00", "38.00", "3", "26.00"]
