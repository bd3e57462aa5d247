"""The multi-jaw parallel grippers (``type: jaws``): config errors, link poses, the paper's sphere conditions, soft parts.

Lengths in mm unless the test says otherwise: a ball of radius 20 at the origin, links of radius 3 covered by soft
parts of radius 6, fingers 20 long. With the default layout (clearance = link radius) the lower fingers' axes are at
z = -26, the upper fingers' at z = 26 and the palm's underside at z = 32.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import REPO

import cageplan.cages
from cageplan.analytic.jaws import (
    JawGripper,
    corner_gap,
    rigid_condition,
    soft_condition,
    soft_gaps,
    sphere_inside,
    tip_gap,
)
from cageplan.api import default_settings, escape
from cageplan.cages.jaws import JawsCageType, jaw_compressions
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import QuerySettings, Verdict
from cageplan.soft import soft_hold

R, LINK, SOFT, FINGER = 20.0, 3.0, 6.0, 20.0
CHECKS = 30_000
FOUR = "{count: 4, link_radius: 3, soft_radius: 6, finger_length: 20}"
#: eq. (5) for the default four-jaw gripper: the gap between neighbouring posts reaches 2R at s = sqrt(2) (2R + 2r)
WALLS = math.sqrt(2.0) * (2 * R + 2 * LINK)


@pytest.fixture(autouse=True)
def jaws_registered(monkeypatch):
    """``type: jaws`` in the registry, as the one line in cageplan/cages/__init__.py will put it."""
    monkeypatch.setitem(cageplan.cages.CAGE_TYPES, "jaws", JawsCageType())


def jaws_text(jaws: str = FOUR, obj: str = "{primitive: {type: sphere, radius: 20}}", pose: str = "") -> str:
    return f"""
units: mm
planner: {{checks: {CHECKS}, time_limit: 30.0, trials: 1}}
objects:
  ball: {obj}
cages:
  - name: ball-jaws
    type: jaws
    object: ball
    jaws: {jaws}
    separation: {{values: [50]}}
{pose}"""


def family_of(write_config, jaws: str = FOUR, **kwargs):
    return load_config(write_config(jaws_text(jaws, **kwargs))).cages[0].family


def build_problems(write_config, jaws: str) -> list:
    config = load_config(write_config(jaws_text(jaws)))  # parses: the numbers alone are fine
    with pytest.raises(ConfigError) as error:
        config.build()
    return error.value.problems


# -- config errors ---------------------------------------------------------------------------------------------------


def test_every_bad_key_is_named_with_its_value_and_what_was_expected(write_config):
    jaws = "{count: 3, link_radius: 3, soft_radius: 2, finger_spacing: 5, palm: {size: [80], hieght: 40}}"
    with pytest.raises(ConfigError) as error:
        load_config(write_config(jaws_text(jaws)))
    assert error.value.problems == [
        "cages[0].jaws.count: must be 2 or 4, got 3",
        "cages[0].jaws.soft_radius: must be > link_radius (3): the soft part covers the rigid link, got 2",
        "cages[0].jaws.finger_spacing: must be > 2 * link_radius (6) so that the fingers do not overlap, got 5",
        "cages[0].jaws.palm.hieght: unknown key; did you mean 'height'?",
        "cages[0].jaws.palm.size: must be a list of 2 numbers, got [80]",
    ]


def test_keys_that_do_not_fit_the_jaw_count_or_are_missing(write_config):
    with pytest.raises(ConfigError) as error:
        load_config(write_config(jaws_text("{count: 2, opening_ratio: 0.5, finger_length: -1}")))
    assert error.value.problems == [
        "cages[0].jaws.link_radius: required key is missing",
        "cages[0].jaws.finger_length: must be > 0, got -1",
        "cages[0].jaws.opening_ratio: applies to the cylindrical jaws of count: 4 only; remove it or set count: 4",
    ]


@pytest.mark.parametrize(
    ("jaws", "problem"),
    [
        (  # the upper fingers at the ball's equator: their tips hit it at s = 2 (R + f) = 80
            "{count: 4, link_radius: 3, finger_length: 20, finger_spacing: 26}",
            "cages[0].jaws.finger_spacing: the upper fingers (axes at z = 0) hit object 'ball' at s = 80 as the jaws "
            "close, before the posts reach it, so the jaws cannot close around it; expected fingers that pass above "
            "or below the object (z from -20 to 20), e.g. finger_spacing >= 49",
        ),
        (  # the lower fingers at z = -15: the rim of a tip, 12 below the axis, meets the ball 16 out: s = 2 (16 + 20)
            "{count: 4, link_radius: 3, finger_length: 20, post_length: 45, palm: {height: 30}}",
            "cages[0].jaws.post_length: the lower fingers (axes at z = -15) hit object 'ball' at s = 72 as the jaws "
            "close, before the posts reach it, so the jaws cannot close around it; expected fingers that pass above "
            "or below the object (z from -20 to 20), e.g. post_length >= 53",
        ),
        (
            "{count: 4, link_radius: 3, palm: {height: 10}}",
            "cages[0].jaws.palm.height: the palm's underside at z = 10 is below the top of object 'ball' (z = 20); "
            "the gripper comes from above: expected a height >= 20",
        ),
        (
            "{count: 4, link_radius: 3, post_length: 30}",
            "cages[0].jaws.post_length: puts the palm's underside at z = 4, below the top of object 'ball' (z = 20), "
            "with the lower fingers at z = -26; expected post_length >= 46, got 30",
        ),
        (
            "{count: 4, link_radius: 3, palm: {height: 25}}",
            "cages[0].jaws.finger_spacing: puts the upper fingers' axes at z = 26, into the palm (its underside at "
            "z = 25); expected finger_spacing <= post_length - link_radius = 48, got 52 (the default: clearance "
            "above the object's top)",
        ),
    ],
)
def test_jaws_that_cannot_be_laid_out_or_closed_around_the_object_are_build_errors(write_config, jaws, problem):
    assert build_problems(write_config, jaws) == [problem]


def test_loading_computes_no_geometry(write_config, monkeypatch):
    import cageplan.cages.jaws

    def refuse(*args, **kwargs):
        raise AssertionError("geometry ran while loading a config")

    monkeypatch.setattr(cageplan.cages.jaws, "ObjectProbe", refuse)
    cage = load_config(write_config(jaws_text())).cages[0]
    assert "family" not in cage.__dict__
    with pytest.raises(AssertionError, match="geometry ran"):
        cage.family


# -- geometry --------------------------------------------------------------------------------------------------------


def test_the_links_sit_where_the_separation_puts_them(write_config):
    # the ball 30 above the origin and off the z axis: bounds z from 10 to 50, the gripper axis through (10, -5)
    family = family_of(
        write_config,
        "{count: 4, link_radius: 3, soft_radius: 6, finger_length: 20, opening_ratio: 0.8}",
        pose="    object_pose: {position: [10, -5, 30]}",
    )
    assert (family.z_lower, family.z_upper, family.z_palm) == pytest.approx((4.0, 56.0, 62.0))  # palm: 3 over 56 + 3
    links = {body.name: body for body in family.effectors_at(50.0)}
    assert list(links) == [
        "jaw1_post", "jaw1_upper", "jaw1_lower", "jaw2_post", "jaw2_upper", "jaw2_lower", "jaw3", "jaw4", "palm"
    ]  # fmt: skip
    centres = {name: body.pose[:3, 3] for name, body in links.items()}
    post_z = 0.5 * (62.0 + 4.0)  # from the palm's underside down to the lower fingers
    assert centres["jaw1_post"] == pytest.approx([35.0, -5.0, post_z])
    assert centres["jaw2_post"] == pytest.approx([-15.0, -5.0, post_z])
    assert links["jaw1_post"].shape.param("height") == pytest.approx(58.0)
    assert centres["jaw1_upper"] == pytest.approx([25.0, -5.0, 56.0])
    assert centres["jaw2_lower"] == pytest.approx([-5.0, -5.0, 4.0])
    assert centres["jaw3"] == pytest.approx([10.0, 15.0, post_z])  # 0.8 * 50 / 2 = 20 off the axis along y
    assert centres["jaw4"] == pytest.approx([10.0, -25.0, post_z])
    assert centres["palm"] == pytest.approx([10.0, -5.0, 65.0]) and links["palm"].shape.param("extents") == (
        pytest.approx((92.0, 92.0, 6.0))  # 2 * 40 + 4 * 3 square, 2 * 3 thick
    )
    for name, side, tip_x in (("jaw1_upper", 1, 15.0), ("jaw2_upper", -1, 5.0), ("jaw1_lower", 1, 15.0)):
        axis = links[name].pose[:3, 2]  # a cylinder's axis is its local z
        assert axis == pytest.approx([1.0, 0.0, 0.0])
        tip = centres[name] - side * 0.5 * FINGER * axis
        assert tip == pytest.approx([tip_x, -5.0, centres[name][2]])  # s/2 - f = 5 inward of the axis
    assert all(body.soft_layer == pytest.approx(3.0) for name, body in links.items() if name != "palm")
    assert links["palm"].soft_layer == 0.0
    # the cylindrical jaws touch first: at 0.8 s / 2 = R + r
    assert family.contact_separation == pytest.approx(2 * (R + LINK) / 0.8, abs=1e-5)


def test_the_sphere_conditions_are_reported_in_closed_form(write_config):
    family = family_of(
        write_config, "{count: 4, link_radius: 3, soft_radius: 6, finger_length: 20, opening_ratio: 0.8}"
    )
    assert family.analytic == {
        "condition_rigid": pytest.approx(2 * (2 * R + 2 * LINK) / math.hypot(1.0, 0.8)),  # walls before tips (80)
        "condition_soft": pytest.approx((2 * R + 2 * SOFT) / 0.8),  # the cylindrical jaws squeeze longest
        "object_inside": True,
    }
    assert family.contact_separation == pytest.approx(2 * (R + LINK) / 0.8, abs=1e-5)


def test_the_gaps_of_eqs_5_and_6_against_hand_numbers():
    gripper = JawGripper(count=4, link_radius=LINK, finger_length=FINGER, z_lower=-26.0, z_upper=26.0, soft_radius=SOFT)
    assert corner_gap(gripper, 60.0) == pytest.approx(30.0 * math.sqrt(2.0) - 6.0)
    assert tip_gap(gripper, 60.0) == pytest.approx(20.0)
    assert soft_gaps(gripper, 40.0) == pytest.approx((28.0, 28.0, 40.0))  # tips on the axis: 52 - 2 r_s
    assert soft_gaps(gripper, 44.0)[2] == pytest.approx(52.0 - 2 * (3.0 + math.sqrt(9.0 - 4.0)))  # tips 2 off it
    assert soft_gaps(gripper, 46.0)[2] == math.inf  # tips 3 = r_s - r off the axis: no soft part on it
    assert rigid_condition(gripper, R, WALLS - 1e-6) and not rigid_condition(gripper, R, WALLS + 1e-6)
    assert soft_condition(gripper, R, 52.0 - 1e-6) and not soft_condition(gripper, R, 52.0)
    # the prism: the rhombus of the posts' axes, between the fingers' axes
    assert sphere_inside(gripper, 60.0, (20.0, 9.0, 0.0)) and not sphere_inside(gripper, 60.0, (20.0, 11.0, 0.0))
    assert not sphere_inside(gripper, 60.0, (0.0, 0.0, 26.0))
    two = JawGripper(count=2, link_radius=LINK, finger_length=FINGER, z_lower=-26.0, z_upper=26.0)
    assert corner_gap(two, 60.0) == math.inf and not sphere_inside(two, 60.0, (0.0, 0.0, 0.0))


def test_a_ball_above_the_upper_fingers_is_not_inside_the_prism(write_config):
    # lower fingers at z = -55, upper at -25 (their tops 2 below the ball), the palm 5 above it
    jaws = "{count: 4, link_radius: 3, finger_length: 20, post_length: 80, finger_spacing: 30, palm: {height: 25}}"
    family = family_of(write_config, jaws)
    assert (family.z_lower, family.z_upper) == pytest.approx((-55.0, -25.0))
    assert family.analytic["object_inside"] is False
    assert family.analytic["condition_rigid"] == pytest.approx(WALLS)


# -- the oracle: escape queries against eq. (5) --------------------------------------------------------------------


def query(family, separation: float, checks: int = CHECKS):
    return escape(family.scene(separation), default_settings(max_checks=checks, time_limit=30.0))


def test_no_escape_where_eq_5_holds_and_the_ball_is_inside(write_config):
    family = family_of(write_config)
    assert family.analytic["condition_rigid"] == pytest.approx(WALLS)  # 65.05: the walls (the tips: 2R + 2f = 80)
    assert family.analytic["object_inside"] is True
    gripper_gaps = (0.5 * 60.0 * math.sqrt(2.0) - 2 * LINK, 60.0 - 2 * FINGER)  # A = 36.4, d_tip = 20 < 2R
    assert max(gripper_gaps) < 2 * R
    result = query(family, 60.0)
    assert result.verdict is Verdict.NO_ESCAPE_FOUND, result.message


def test_the_ball_escapes_between_neighbouring_posts_three_mm_past_eq_5(write_config):
    family = family_of(write_config)
    result = query(family, WALLS + 3.0)
    assert result.verdict is Verdict.ESCAPED, result.message
    out = result.path[-1, :2] - result.path[0, :2]
    assert abs(abs(out[0]) - abs(out[1])) < 0.25 * np.linalg.norm(out)  # out along a diagonal, between two posts


def test_short_fingers_let_the_ball_slip_past_their_tips_before_d_tip_reaches_2r(write_config):
    # f = 10: eq. (5) holds up to 2R + 2f = 60 (the tips), but the tips are thin and the cylindrical jaws far:
    # the ball slides sideways off the fingers' line and drops between the tips, from s = 59.32 (the ball clears the
    # tips' rims, r + sqrt(R^2 - (s/2 - f)^2) off the line, and the cylindrical jaw, s/2 - R - r off it)
    family = family_of(write_config, "{count: 4, link_radius: 3, finger_length: 10}")
    assert family.analytic["condition_rigid"] == pytest.approx(60.0)
    result = query(family, 59.8)
    assert result.verdict is Verdict.ESCAPED, result.message
    assert result.path[-1, 2] < result.path[0, 2] - R  # out through the bottom


@pytest.mark.parametrize(
    "obj",
    [
        "{primitive: {type: tube, outer_radius: 20, inner_radius: 14, height: 30}}",
        "{primitive: {type: cup, outer_radius: 20, inner_radius: 16, height: 30, bottom: 4}}",
    ],
)
def test_an_upright_tube_or_cup_is_caged_like_a_ball_of_its_outer_radius(write_config, obj):
    # the posts' gap is what bounds a disc's way out (the paper's eq. 5 for a ball of the same radius, read in the
    # plane: neighbouring posts s / sqrt(2) apart, 2r thick): caged 3 mm below it, out between two posts 3 mm above
    family = family_of(write_config, obj=obj)
    assert family.contact_separation == pytest.approx(2 * (R + LINK), abs=1e-5)  # the posts on the outer wall
    assert family.soft_contact_max == pytest.approx(2 * (R + SOFT), abs=1e-5)  # their soft parts leave it
    caged = query(family, WALLS - 3.0)
    assert caged.verdict is Verdict.NO_ESCAPE_FOUND, caged.message
    wide = query(family, WALLS + 3.0)
    assert wide.verdict is Verdict.ESCAPED, wide.message
    out = wide.path[-1, :2] - wide.path[0, :2]
    assert abs(abs(out[0]) - abs(out[1])) < 0.25 * np.linalg.norm(out)  # out along a diagonal, between two posts


def test_the_two_jaw_gripper_does_not_cage_a_ball(write_config):
    family = family_of(write_config, "{count: 2, link_radius: 3, finger_length: 20}")
    assert [b.name for b in family.effectors_at(50.0)] == [
        "jaw1_post", "jaw1_upper", "jaw1_lower", "jaw2_post", "jaw2_upper", "jaw2_lower", "palm"
    ]  # fmt: skip
    assert family.analytic == {"object_inside": False}  # A is infinite: eq. (5) never holds
    result = query(family, 50.0)
    assert result.verdict is Verdict.ESCAPED, result.message
    moves = result.path[:, :3] - result.path[0, :3]
    # by sliding along y alone it gets clear of the jaws' plane (|y| <= r), where nothing stands in its way
    assert any(abs(y) > R + LINK and abs(x) < 1.0 and abs(z) < 1.0 for x, y, z in moves), moves


# -- soft parts ----------------------------------------------------------------------------------------------------


def test_soft_contact_is_lost_where_the_soft_posts_leave_the_ball(write_config):
    family = family_of(write_config)
    assert family.soft_contact_max == pytest.approx(2 * (R + SOFT), abs=1e-5)  # s/2 - r_s = R
    assert family.analytic["condition_soft"] == pytest.approx(2 * (R + SOFT))  # eq. (6): d_soft_x < 2R
    # the soft hold, sampled in the rigid cage: held on the near side of 52, loose (at the centre) beyond it
    assert soft_hold(family.scene(51.0), QuerySettings(), seed=1).loose == 0
    loose = soft_hold(family.scene(53.0), QuerySettings(), seed=1)
    assert loose.loose > 0 and np.allclose(loose.loose_pose[:3], 0.0)


def test_every_jaw_must_press_for_soft_contact_while_eq_6_asks_for_one_axis(write_config):
    family = family_of(
        write_config, "{count: 4, link_radius: 3, soft_radius: 6, finger_length: 20, opening_ratio: 0.9}"
    )
    # at 51.5 the inverted-F posts are 25.75 - 23 = 2.75 from the ball, the cylindrical ones 0.9 * 25.75 - 23 = 0.175
    expected = {"jaw1": 0.25, "jaw2": 0.25, "jaw3": 2.825, "jaw4": 2.825}
    assert jaw_compressions(family, 51.5) == pytest.approx(expected, abs=1e-6)
    assert family.soft_contact_max == pytest.approx(2 * (R + SOFT), abs=1e-5)  # the inverted-F jaws let go first
    assert family.analytic["condition_soft"] == pytest.approx(2 * (R + SOFT) / 0.9)  # the cylindrical ones still press


# -- the example -----------------------------------------------------------------------------------------------------


def test_the_example_parses_and_builds():
    config = load_config(REPO / "examples" / "caging_grasp_jaws.yaml").build()
    assert [(c.name, c.object, c.type, c.params.count) for c in config.cages] == [
        ("ball-four-jaw", "ball", "jaws", 4),
        ("cuboid-four-jaw", "cuboid", "jaws", 4),
        ("ring-four-jaw", "ring", "jaws", 4),
        ("can-four-jaw", "can", "jaws", 4),
        ("tube-four-jaw", "tube", "jaws", 4),
        ("cup-four-jaw", "cup", "jaws", 4),
        ("dumbbell-four-jaw", "dumbbell", "jaws", 4),
        ("bulb-four-jaw", "bulb", "jaws", 4),
    ]
    assert all(c.planner.checks == 20_000 and c.planner.trials == 1 for c in config.cages)
    ball, cuboid, ring, can, tube, cup, dumbbell, bulb = (c.family for c in config.cages)
    for family in (can, tube, cup):  # the posts touch the outer wall, and their soft parts leave it 6 mm later
        assert family.contact_separation == pytest.approx(2 * (0.02 + 0.003), abs=1e-6)
        # the can is FCL's cylinder, whose distance to the post's cylinder comes from GJK (to about 1e-5 m)
        assert family.soft_contact_max == pytest.approx(2 * (0.02 + 0.006), abs=2e-5 if family is can else 1e-6)
    # along x: the posts on the spheres' ends (64 mm apart; the bulb's 46), the dumbbell's cylindrical jaws on its bar
    assert dumbbell.contact_separation == pytest.approx(0.064 + 0.006, abs=1e-6)
    assert dumbbell.soft_contact_max == pytest.approx(0.064 + 0.012, abs=1e-6)
    assert bulb.contact_separation == pytest.approx(0.046 + 0.006, abs=1e-6)
    assert ball.analytic["condition_rigid"] == pytest.approx(math.sqrt(2.0) * 0.046)
    assert ball.soft_contact_max == pytest.approx(0.052, abs=1e-8)
    assert cuboid.contact_separation == pytest.approx((0.03 + 0.006) / 0.75, abs=1e-6)  # the cylindrical jaws
    assert ring.contact_separation == pytest.approx(2 * (0.027 + 0.003), abs=1e-6)
    assert config.cages[1].separation.values[0] == pytest.approx(cuboid.contact_separation, abs=1e-9)
