"""The position margin of hands and jaws (:mod:`cageplan.cages.margin`): closed forms, samples, escape queries.

Lengths in mm. The four-jaw gripper holds a ball of radius 20 with links of radius 3 in soft parts of radius 6
(fingers 20 long); the two-finger hand cages a torus of tube radius 6 with rigid links.
"""

from __future__ import annotations

import numpy as np
import pytest

from cageplan.cages.margin import (
    MARGIN_TOLERANCE,
    MarginSpec,
    margin_scale,
    margin_scenes,
    unit_draws,
)
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import QuerySettings, Verdict, run_query

JAWS = """
units: mm
planner: {checks: 2000, time_limit: 10.0, trials: 1}
objects:
  ball: {primitive: {type: sphere, radius: 20}}
cages:
  - name: ball-four-jaw
    type: jaws
    object: ball
    jaws: {count: 4, link_radius: 3, soft_radius: 6, finger_length: 20}
    MARGIN
    separation: {values: [50]}
"""

HAND = """
units: mm
planner: {checks: 2000, time_limit: 10.0, trials: 1}
objects:
  ring: {primitive: {type: torus, major_radius: 30, minor_radius: 6}}
cages:
  - name: ring-two-finger
    type: hand
    object: ring
    object_pose: {position: [-30, 0, 0]}
    hand: {fingers: 2, base_radius: 20, link_lengths: [24, 10, 10], link_width: 6, link_thickness: 4, centre: [0, 0]}
    MARGIN
    separation: {values: [8]}
"""


def family_of(write_config, text: str, margin: str):
    return load_config(write_config(text.replace("MARGIN", f"margin: {margin}"))).cages[0].family


def test_the_jaws_margin_on_a_ball_has_its_closed_form_and_the_samples_never_fall_below_it(write_config):
    """Placed e clear, the posts are at s = 46 + 2e: the soft gap across is 34 + 2e against 2R = 40, so eq. (6)
    survives errors of e while 6 - 2e > 2e, i.e. up to 1.5 mm (eq. 5 has more slack). No draw within that moves a
    jaw's soft part off the ball (its core is at most 2e < 3 away), so the sampled margin is at least as large."""
    family = family_of(write_config, JAWS, "{samples: 4, seed: 2, checks: 800}")
    analytic = family.references()
    tolerance = MARGIN_TOLERANCE * 3.0  # the search's tolerance: the soft layer's 3 mm is its scale
    assert 1.5 - tolerance <= analytic["position_margin_analytic"] <= 1.5
    assert analytic["position_margin"] >= analytic["position_margin_analytic"] - tolerance
    assert analytic["position_margin_samples"] == 4
    assert analytic["position_margin_fails_by"] == "loose"  # the soft hold gives way first, not the cage
    assert analytic["position_margin_verified"] is True
    # each draw's formation is the margin clear of the ball before it is moved
    draws = margin_scenes(family, MarginSpec(samples=4, seed=2, checks=800))
    assert draws.separation(1.0) == pytest.approx(48.0, abs=1e-6)
    assert draws.directions.shape == (4, 4, 3) and np.all(np.linalg.norm(draws.directions, axis=2) <= 1.0)


def test_the_hand_margin_on_a_torus_is_half_the_slack_of_eq3_and_its_worst_draw_escapes(write_config):
    """Rigid fingers, no contact (the tube sits between them): the formation starts at the closest the tips get,
    d_tip = 4.797 mm, so eq. (3) (d_tip <= 2r = 12) keeps errors up to (12 - 4.797) / 2. The sampled draws fail
    by a certified escape, which an escape query on the worst draw finds again."""
    family = family_of(write_config, HAND, "{samples: 3, seed: 1, checks: 600}")
    low = family.separation_range()[0]
    assert low == pytest.approx(4.79655, abs=1e-4)
    analytic = family.references()
    scale = margin_scale(family, low)
    assert scale == 2.0  # half the links' 4 mm thickness
    assert (12.0 - low) / 2 - MARGIN_TOLERANCE * scale <= analytic["position_margin_analytic"] <= (12.0 - low) / 2
    assert analytic["position_margin"] >= analytic["position_margin_analytic"]
    assert analytic["position_margin_fails_by"] == "escapes" and analytic["position_margin_verified"] is True
    # the worst draw just above the margin: the same seeded query escapes again, and the margin holds for it
    spec = MarginSpec(samples=3, seed=1, checks=600)
    draws = margin_scenes(family, spec)
    worst, failing = analytic["position_margin_worst_draw"], analytic["position_margin_fails_at"]
    assert failing - analytic["position_margin"] <= MARGIN_TOLERANCE * scale + 1e-12
    found = run_query(draws.scene(failing, worst), QuerySettings(max_checks=600, seed=1 + worst))
    assert found.verdict is Verdict.ESCAPED
    kept = run_query(draws.scene(analytic["position_margin"], worst), QuerySettings(max_checks=2400, seed=1 + worst))
    assert kept.verdict is Verdict.NO_ESCAPE_FOUND


def test_unit_draws_fill_the_ball_and_disc_uniformly():
    ball = unit_draws(4000, 1, 5, 3)[:, 0]
    disc = unit_draws(4000, 1, 5, 2)[:, 0]
    assert np.all(np.linalg.norm(ball, axis=1) <= 1.0) and np.all(np.linalg.norm(disc, axis=1) <= 1.0)
    # the share within radius 1/2 is (1/2)^3 in a ball and (1/2)^2 in a disc
    assert abs(np.mean(np.linalg.norm(ball, axis=1) < 0.5) - 0.125) < 0.02
    assert abs(np.mean(np.linalg.norm(disc, axis=1) < 0.5) - 0.25) < 0.025
    assert abs(ball.mean(axis=0)).max() < 0.03


def test_margin_config_errors_name_the_key_and_the_value(write_config):
    text = JAWS.replace("MARGIN", "margin: {samples: 3, checks: 50, seed: x, every: 2}")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [
        "cages[0].margin.every: unknown key; expected one of: samples, seed, checks",
        "cages[0].margin.seed: must be a whole number >= 0, got 'x'",
        "cages[0].margin.checks: must be a whole number >= 100 (validity checks per query), got 50",
    ]
