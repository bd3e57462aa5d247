"""The articulated hand (``type: hand``): finger kinematics, the loop-crossing parity, the torus oracle, config errors.

Lengths in mm unless the test says otherwise: two fingers on a palm (bases 20 from the axis), links 24, 10 and 10
long, 6 wide and 4 thick (h = 3), soft parts of radius 5 (a 2 thick layer). The torus (R = 30, r = 8) lies flat
with its centre at (-30, 0, 0): its tube crosses the hand's axis at the origin, finger 2 (at x = -20) goes down
through its hole, finger 1 (x = +20) outside it, and the tips close under the tube. The palm's underside is at
z = 12, 4 above the torus.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import REPO

import cageplan.cages
from cageplan.analytic.hand import HandKinematics, disc_crossings, torus_inside
from cageplan.api import default_settings, escape
from cageplan.cages.hand import HandCageType
from cageplan.config import load_config
from cageplan.errors import ConfigError, GeometryError
from cageplan.query import Verdict

B, LENGTHS, r, R = 20.0, (24.0, 10.0, 10.0), 8.0, 30.0
CHECKS = 30_000
TWO = "{fingers: 2, base_radius: 20, link_lengths: [24, 10, 10], link_width: 6, link_thickness: 4, soft_radius: 5, "
TWO += "centre: [0, 0], palm: {height: 12}}"
THREADED = "    object_pose: {position: [-30, 0, 0]}"


@pytest.fixture(autouse=True)
def hand_registered(monkeypatch):
    """``type: hand`` in the registry, as the lines in cageplan/cages/__init__.py will put it."""
    monkeypatch.setitem(cageplan.cages.CAGE_TYPES, "hand", HandCageType())


def hand_text(
    hand: str = TWO, obj: str = "{primitive: {type: torus, major_radius: 30, minor_radius: 8}}", pose=THREADED
):
    return f"""
units: mm
planner: {{checks: {CHECKS}, time_limit: 30.0, trials: 1}}
objects:
  ring: {obj}
cages:
  - name: ring-hand
    type: hand
    object: ring
    hand: {hand}
    separation: {{values: [16]}}
{pose}"""


def family_of(write_config, hand: str = TWO, **kwargs):
    return load_config(write_config(hand_text(hand, **kwargs))).cages[0].family


# -- kinematics ------------------------------------------------------------------------------------------------------


def test_straight_fingers_put_the_tips_on_the_base_circle():
    for n in (2, 3):
        hand = HandKinematics(n, B, LENGTHS, z_palm=12.0, centre=(1.0, -2.0))
        tips = hand.joints(0.0)[:, 3]
        for k, tip in enumerate(tips):
            phi = 2 * math.pi * k / n
            assert tip == pytest.approx([1.0 + B * math.cos(phi), -2.0 + B * math.sin(phi), 12.0 - 44.0])
        assert hand.d_tip(0.0) == pytest.approx(np.linalg.norm(tips[0] - tips[1]))  # 40, and 20 sqrt(3)


def test_the_tips_at_45_degrees_against_hand_numbers():
    # link 2 at 45 deg inward, link 3 horizontal: rho = 20 - 10 / sqrt(2) - 10, z = 12 - 24 - 10 / sqrt(2)
    rho, z = 10.0 - 10.0 / math.sqrt(2.0), 12.0 - 24.0 - 10.0 / math.sqrt(2.0)
    two = HandKinematics(2, B, LENGTHS, z_palm=12.0)
    assert two.joints(math.pi / 4)[:, 3] == pytest.approx(np.array([[rho, 0.0, z], [-rho, 0.0, z]]), abs=1e-12)
    assert two.d_tip(math.pi / 4) == pytest.approx(2 * rho)
    three = HandKinematics(3, B, LENGTHS, z_palm=12.0)
    tips = three.joints(math.pi / 4)[:, 3]
    assert tips[1] == pytest.approx([-0.5 * rho, 0.5 * math.sqrt(3.0) * rho, z])
    sides = [np.linalg.norm(tips[i] - tips[(i + 1) % 3]) for i in range(3)]
    assert sides == pytest.approx([math.sqrt(3.0) * rho] * 3) and three.d_tip(math.pi / 4) == pytest.approx(sides[0])


def test_d_tip_decreases_and_theta_of_inverts_it():
    hand = HandKinematics(2, B, LENGTHS, soft_radius=5.0)
    # rho' = -l2 cos t - 2 l3 cos 2t vanishes at cos t = (-1 + sqrt(33)) / 8 before rho reaches 0
    assert hand.theta_max == pytest.approx(math.acos((-1.0 + math.sqrt(33.0)) / 8.0), abs=1e-9)
    theta = np.linspace(0.0, hand.theta_max, 400)
    assert np.all(np.diff(hand.d_tip(theta)) < 0)
    low, high = hand.separation_range()
    assert high == pytest.approx(40.0) and low == pytest.approx(float(hand.d_tip(hand.theta_max)))
    for t in (0.0, 0.3, 0.7, 0.9):
        assert hand.theta_of(float(hand.d_tip(t))) == pytest.approx(t, abs=1e-9)
    assert hand.d_tip(hand.theta_of(low)) == pytest.approx(low, abs=1e-9)  # d_tip is flat there: theta to ~1e-8
    assert hand.distances(16.0) == pytest.approx((16.0, 6.0))  # D = d_tip - 2 r_s
    with pytest.raises(GeometryError, match=r"must be from 4\.79655 .* to 40 \(fingers straight\), got 41"):
        hand.theta_of(41.0)


def test_the_links_are_boxes_between_the_joints(write_config):
    family = family_of(write_config)
    links = {body.name: body for body in family.effectors_at(16.0)}
    assert list(links) == [f"finger{k}_link{i}" for k in (1, 2) for i in (1, 2, 3)] + ["palm"]
    points = family.kinematics.joints(family.kinematics.theta_of(16.0))
    assert points[0, 3] == pytest.approx([8.0, 0.0, points[0, 3, 2]]) and points[1, 3, 0] == pytest.approx(-8.0)
    link = links["finger1_link3"]
    assert link.shape.param("extents") == pytest.approx((6.0, 4.0, 10.0))
    assert link.pose[:3, 3] == pytest.approx(0.5 * (points[0, 2] + points[0, 3]))
    assert link.pose[:3, 2] == pytest.approx((points[0, 3] - points[0, 2]) / 10.0)  # local z along the link
    assert link.pose[:3, 0] == pytest.approx([0.0, 1.0, 0.0])  # the width across the finger's plane
    assert links["finger2_link1"].pose[:3, 3] == pytest.approx([-20.0, 0.0, 0.0])  # from z = 12 down to -12
    assert links["palm"].shape.kind == "cylinder" and links["palm"].shape.param("radius") == pytest.approx(26.0)
    assert links["palm"].pose[:3, 3] == pytest.approx([0.0, 0.0, 15.0])  # 6 thick on z = 12
    assert all(b.soft_layer == pytest.approx(2.0) for n, b in links.items() if n != "palm")
    assert family.distances(16.0) == pytest.approx((16.0, 6.0))


# -- the loop through the hand and the torus's hole ------------------------------------------------------------------


def test_crossing_counts_on_hand_made_polylines():
    disc = (np.zeros(3), np.array([0.0, 0.0, 2.0]), 1.0)  # the unit disc in z = 0 (the normal's length is free)
    above = [[0.5, 0.5, 1.0], [-0.5, 0.5, 1.0], [-0.5, -0.5, 1.0], [0.5, 0.5, 1.0]]
    outside = [[2.0, 0.0, 1.0], [2.0, 0.0, -1.0], [3.0, 0.0, -1.0], [3.0, 0.0, 1.0], [2.0, 0.0, 1.0]]
    linked = [[0.5, 0.0, 1.0], [0.5, 0.0, -1.0], [2.0, 0.0, -1.0], [2.0, 0.0, 1.0], [0.5, 0.0, 1.0]]
    twice = [[0.5, 0.0, 1.0], [0.5, 0.0, -1.0], [-0.5, 0.0, -1.0], [-0.5, 0.0, 1.0], [0.5, 0.0, 1.0]]
    assert [disc_crossings(p, *disc) for p in (above, outside, linked, twice)] == [0, 0, 1, 2]
    assert disc_crossings([[0, 0, 1], [0, 0, 0], [0, 0, -1]], *disc) == 1  # through a vertex on the plane: once
    assert disc_crossings([[0, 0, 1], [0, 0, 0], [0, 0, 1]], *disc) == 0  # touching it from above: no crossing


def test_the_finger_loop_threads_the_torus_and_misses_one_beside_it(write_config):
    family = family_of(write_config)
    assert family.analytic == {
        "condition_rigid": pytest.approx(2 * r),  # eq. 3: d_tip <= 2r
        "condition_soft": pytest.approx(2 * r + 2 * 5.0),  # eq. 4: D = d_tip - 2 r_s < 2r
        "object_inside": True,
        "separation_min": pytest.approx(family.kinematics.separation_range()[0]),
        "separation_max": pytest.approx(40.0),
    }
    hand = family.kinematics
    pose = family.object.pose
    assert all(torus_inside(hand, hand.theta_of(s), R, pose) for s in (8.0, 16.0, 40.0))
    beside = family_of(write_config, pose="    object_pose: {position: [61, 0, 0]}")  # its tube 1 clear of finger 1
    assert beside.analytic["object_inside"] is False
    # upright in the plane x = 0, between the fingers: hanging with its top tube on the closed tips, it is threaded;
    # 50 lower, the tips are above its hole and the loop misses it (a hand that high cannot close around it at all:
    # building refuses it, test_fingers_too_short_to_reach_below_the_object_cannot_close)
    hanging = family_of(write_config, pose="    object_pose: {position: [0, 0, -30], rpy: [0, 90, 0]}")
    assert hanging.analytic["object_inside"] is True
    below = hanging.object.pose.copy()
    below[2, 3] -= 50.0
    assert not any(torus_inside(hand, hand.theta_of(s), R, below) for s in (8.0, 16.0, 40.0))


# -- the oracle: escape queries against eq. (3) ----------------------------------------------------------------------


def query(family, separation: float, checks: int = CHECKS):
    return escape(family.scene(separation), default_settings(max_checks=checks, time_limit=30.0))


def test_no_escape_where_eq_3_holds_and_escape_when_open_wide(write_config):
    family = family_of(write_config)
    assert family.analytic["condition_rigid"] == pytest.approx(16.0) and family.analytic["object_inside"]
    caged = query(family, 16.0)
    assert caged.verdict is not Verdict.ESCAPED, caged.message
    assert caged.verdict is Verdict.NO_ESCAPE_FOUND, caged.message
    # eq. 3 is sufficient, not tight: the tube passes between the tips' inner corners, d_tip - 4 cos 2θ apart (the
    # links 4 thick), once that reaches 2r, at s = 18.91 (θ = 21.6 deg); the queries find escapes from s = 19
    for s in (20.0, 40.0):  # 40: fingers straight down, 36 between the links
        wide = query(family, s)
        assert wide.verdict is Verdict.ESCAPED, (s, wide.message)
        assert wide.path[-1, 2] < wide.path[0, 2] - r  # out through the bottom, between the tips


# -- config errors ---------------------------------------------------------------------------------------------------


def test_every_bad_key_is_named_with_its_value_and_what_was_expected(write_config):
    hand = "{fingers: 4, base_radius: 20, link_lengths: [10, -1], link_width: 6, link_thickness: 4, soft_radius: 2}"
    with pytest.raises(ConfigError) as error:
        load_config(write_config(hand_text(hand)))
    assert error.value.problems == [
        "cages[0].hand.fingers: must be 2 or 3, got 4",
        "cages[0].hand.link_lengths: must be a list of 3 numbers > 0 ([l1, l2, l3], palm to tip), got [10, -1]",
        "cages[0].hand.soft_radius: must be > max(link_width, link_thickness) / 2 (3): the soft part covers the "
        "rigid link, got 2",
    ]


def test_missing_keys_and_a_bad_palm(write_config):
    with pytest.raises(ConfigError) as error:
        load_config(write_config(hand_text("{fingers: 2, link_lengths: [1, 2, 0], palm: {shape: disc}}")))
    assert error.value.problems == [
        "cages[0].hand.base_radius: required key is missing",
        "cages[0].hand.link_width: required key is missing",
        "cages[0].hand.link_thickness: required key is missing",
        "cages[0].hand.link_lengths: must be a list of 3 numbers > 0 ([l1, l2, l3], palm to tip), got [1, 2, 0]",
        "cages[0].hand.palm.shape: must be one of cylinder, box, got 'disc'",
    ]


def test_a_palm_too_small_for_the_finger_bases(write_config):
    config = load_config(write_config(hand_text(TWO.replace("height: 12", "height: 12, size: 30"))))
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].hand.palm.size: puts the finger bases (at base_radius = 20 from the axis) off the palm; "
        "expected a size >= 2 * base_radius = 40, got 30"
    ]


def test_an_open_hand_overlapping_the_object_is_refused_naming_its_bodies(write_config):
    ball = "{primitive: {type: sphere, radius: 25}}"  # the straight fingers, 20 from the axis, cut into it
    config = load_config(write_config(hand_text(obj=ball, pose="")))
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].hand: finger1_link1, finger1_link2, finger2_link1, finger2_link2, palm overlap object 'ring' at its "
        "start with the fingers straight (s = d_tip = 40); expected the open hand clear of the object (move the "
        "object, the hand's centre or palm.height, or change base_radius)"
    ]
    ball = "{primitive: {type: sphere, radius: 15}}"  # clear of the fingers, but its top is above the palm at z = 12
    config = load_config(write_config(hand_text(obj=ball, pose="")))
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].hand.palm.height: palm overlaps object 'ring' at its start with the fingers straight (s = d_tip = "
        "40); expected the open hand clear of the object (move the object, the hand's centre or palm.height, or "
        "change base_radius)"
    ]


def test_fingers_too_short_to_reach_below_the_object_cannot_close(write_config):
    short = TWO.replace("[24, 10, 10]", "[5, 5, 5]").replace("palm: {height: 12}", "palm: {}")
    config = load_config(write_config(hand_text(short, obj="{primitive: {type: sphere, radius: 15}}", pose="")))
    with pytest.raises(ConfigError) as error:
        config.build()
    # the palm's default height: the ball's top (15) plus 2 h = 6
    assert error.value.problems == [
        "cages[0].hand.link_lengths: the straight fingertips reach down to z = 6, not below the middle of object "
        "'ring' (z = 0), so the fingers cannot close around it; expected l1 + l2 + l3 > 21 (the palm's underside at "
        "z = 21), got 15"
    ]


def inner_corner(theta: float) -> float:
    """How far from the axis the tip link's inner corner is: rho_tip - (thickness / 2) cos 2θ (the link 4 thick)."""
    return B - 10.0 * math.sin(theta) - 10.0 * math.sin(2 * theta) - 2.0 * math.cos(2 * theta)


def closing_to(corner: float) -> float:
    """The d_tip = 2 rho_tip at which the inner corner reaches ``corner`` (bisection on the closed form)."""
    lo, hi = 0.0, 0.8  # the corner moves inward monotonically here
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if inner_corner(mid) > corner else (lo, mid)
    theta = 0.5 * (lo + hi)
    return 2.0 * (B - 10.0 * math.sin(theta) - 10.0 * math.sin(2 * theta))


def test_closing_on_a_block_first_touch_and_the_loss_of_soft_contact_in_closed_form(write_config):
    # a block 16 wide (faces at x = +-8), deep along y and 40 tall below z = 0: closing, the tips' inner corners are
    # the hand's innermost points, so a rigid link first touches where they reach x = 8, and the soft parts (2 thick)
    # stop pressing where they are 2 farther out
    block = "{primitive: {type: box, extents: [16, 100, 40]}}"
    family = family_of(write_config, obj=block, pose="    object_pose: {position: [0, 0, -20]}")
    assert family.contact_separation == pytest.approx(closing_to(8.0), abs=1e-5)  # 18.912
    assert family.soft_contact_max == pytest.approx(closing_to(10.0), abs=1e-5)  # 23.348
    assert family.scene(family.contact_separation + 1e-4).effectors  # the hand is built on either side of contact
    fields = family.row_fields(20.0)
    assert fields == {"d_tip": pytest.approx(20.0), "D": pytest.approx(10.0)}  # D = d_tip - 2 r_s, r_s = 5


def test_rows_carry_d_tip_and_d_and_older_rows_still_read():
    from cageplan.rows import QueryRow

    base = {"cage": "c", "object": "o", "separation": 16.0, "trial": 0, "seed": 1, "planner": "RRT"}
    old = QueryRow.from_dict({**base, "verdict": "no_escape_found"})
    assert old.d_tip is None and old.D is None
    row = QueryRow.from_dict({**base, "verdict": "escaped", "d_tip": 16.0, "D": 6.0})
    assert (row.d_tip, row.D) == (16.0, 6.0) and QueryRow.from_dict(row.to_dict()) == row
    names = list(row.to_dict())
    assert names[-3:] == ["d_tip", "D", "config_hash"]


def test_the_jobs_of_a_hand_cage_carry_d_tip_and_d_into_their_rows(write_config):
    from cageplan.jobs import jobs_for

    cage = load_config(write_config(hand_text())).cages[0]
    job = jobs_for(cage, 16.0)[0]
    d_tip, gap = cage.family.distances(16.0)
    assert dict(job.row_fields) == {"d_tip": d_tip, "D": gap}
    assert d_tip == pytest.approx(16.0)


def test_a_separation_the_fingers_cannot_reach_is_refused_at_build_time(write_config):
    low, high = HandKinematics(2, B, LENGTHS).separation_range()
    text = hand_text().replace("separation: {values: [16]}", "separation: {values: [16, 500]}")
    config = load_config(write_config(text))
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        f"cages[0].separation: the effectors reach separations from {low:.6g} to {high:.6g} only, got 500"
    ]


# -- the example -----------------------------------------------------------------------------------------------------


def test_the_example_parses_and_builds():
    config = load_config(REPO / "examples" / "caging_grasp_hand.yaml").build()
    assert [(c.name, c.object, c.type, c.params.fingers) for c in config.cages] == [
        ("ring-two-finger", "ring", "hand", 2),
        ("ring-three-finger", "ring", "hand", 3),
        ("ball-two-finger", "ball", "hand", 2),
        ("ball-three-finger", "ball", "hand", 3),
        ("can-two-finger", "can", "hand", 2),
        ("can-three-finger", "can", "hand", 3),
    ]
    assert all(c.planner.checks == 20_000 and c.planner.trials == 1 for c in config.cages)
    families = [c.family for c in config.cages]
    for family in families[:2]:
        assert family.analytic["condition_rigid"] == pytest.approx(0.012)
        assert family.analytic["condition_soft"] == pytest.approx(0.024)
        assert family.analytic["object_inside"] is True
        assert family.contact_separation is None  # the tube lies between the fingers: no link touches it closing
    for cage, family in zip(config.cages[2:], families[2:]):  # ball and can: s from the first touch
        assert family.contact_separation is not None and family.soft_contact_max > family.contact_separation
        assert cage.separation.values[0] == pytest.approx(family.contact_separation, abs=1e-9)
    for cage, family in zip(config.cages, families):
        for s in cage.separation.values:
            assert len(family.scene(s).effectors) == 3 * cage.params.fingers + 1
