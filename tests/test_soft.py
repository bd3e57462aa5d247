"""Caging-based grasping with rigid and soft parts: the rigid parts cage, the soft layers hold."""

import numpy as np
import pytest

from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import QuerySettings, Verdict, run_query
from cageplan.runner import Runner
from cageplan.soft import soft_compressions
from conftest import REPO

RADIUS, PIN, SLEEVE, PAD = 20.0, 5.0, 2.0, 3.0  # mm, as in examples/soft_grasp.yaml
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
        for pin in ("pin1", "pin2", "pin3", "pin4"):
            assert compressions[pin] == pytest.approx(SLEEVE - gap, abs=1e-9)
        assert compressions["palm"] == pytest.approx(PAD - 1.0, abs=1e-9)  # its rigid part is 1 mm above the ball


def test_soft_contact_is_lost_where_the_sleeves_leave_the_ball(write_config):
    assert soft_cage(write_config).family.soft_contact_max == pytest.approx(SOFT_THRESHOLD, abs=1e-5)


def test_escape_queries_see_only_the_rigid_parts(write_config):
    family = soft_cage(write_config).family
    # rigid pins 1 mm too close for the ball, even before counting the sleeves: caged
    caged = run_query(family.scene(RIGID_THRESHOLD - 1.0), QuerySettings(planner="RRT", time_limit=0.5, seed=3))
    assert caged.verdict is Verdict.NO_ESCAPE_FOUND
    # rigid gap 2.8 mm wider than the ball, sleeves' gap 2.8 mm narrower: the ball squeezes through the soft parts
    squeeze = run_query(
        family.scene(RIGID_THRESHOLD + 2.0), QuerySettings(planner="RRT", time_limit=0.5, seed=3, probes=True)
    )
    assert squeeze.verdict is Verdict.ESCAPED, squeeze.message


def test_grasp_max_is_the_caged_range_within_soft_contact(write_config, tmp_path):
    config = soft_config(write_config, values="[26, 30, 38]")
    (summary,), _ = Runner(config, tmp_path / "out").run()
    assert summary.caged_max == 30.0 and summary.escape_min == 38.0
    assert summary.soft_contact_max == pytest.approx(SOFT_THRESHOLD, abs=1e-5)
    assert summary.grasp_max == pytest.approx(SOFT_THRESHOLD, abs=1e-5)  # min(caged_max, soft_contact_max)
    assert summary.row()["grasp_max"] == summary.grasp_max


def test_negative_soft_layer_is_a_config_error(write_config):
    text = (REPO / "examples" / "soft_grasp.yaml").read_text().replace("soft_layer: 3}", "soft_layer: -3}")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == ["cages[0].effectors[4].soft_layer: must be >= 0, got -3"]
