"""Known answers: analytic escape thresholds, checked through full certified queries.

Budgets are small counts of validity checks, so that the answers do not depend
on the machine's load (the time limit only caps a slow machine); below-threshold
cases use every planner of the default portfolio, so "no escape" is not an
artefact of one planner.
"""

import numpy as np
import pytest
from scenes import SPHERE_PIN_THRESHOLD, TORUS_MINOR, closed_box, parallel_plates, sphere_four_pins, torus_finger

from cageplan.planners import DEFAULT_PORTFOLIO
from cageplan.query import QuerySettings, Verdict, run_query


def query(scene, planner, max_checks=50_000, **kw):
    return run_query(scene, QuerySettings(planner=planner, time_limit=30.0, max_checks=max_checks, seed=7, **kw))


def assert_certified_escape(result, scene):
    assert result.verdict is Verdict.ESCAPED, result.message
    assert result.path[0, :3] == pytest.approx(scene.object.pose[:3, 3])
    center, radius = scene.effector_sphere()
    assert np.linalg.norm(result.path[-1, :3] - center) >= radius + scene.object_radius
    assert result.min_clearance >= result.clearance_floor


@pytest.mark.parametrize("planner", DEFAULT_PORTFOLIO)
def test_sphere_cannot_pass_pins_narrower_than_its_diameter(planner):
    result = query(sphere_four_pins(SPHERE_PIN_THRESHOLD - 0.0015), planner)
    assert result.verdict is Verdict.NO_ESCAPE_FOUND
    assert result.states_checked > 1000
    assert "no escape found within budget" in result.message


def test_sphere_escapes_pins_a_few_millimetres_wider_than_its_diameter():
    scene = sphere_four_pins(SPHERE_PIN_THRESHOLD + 0.002)
    assert_certified_escape(query(scene, "RRT", max_checks=20_000), scene)


@pytest.mark.parametrize("planner", ["RRTConnect", "RRT"])
def test_torus_cannot_slip_under_a_fingertip_lower_than_the_tube_diameter(planner):
    result = query(torus_finger(2 * TORUS_MINOR - 0.002), planner)
    assert result.verdict is Verdict.NO_ESCAPE_FOUND


def test_torus_slips_under_a_fingertip_higher_than_the_tube_diameter():
    scene = torus_finger(1.25 * 2 * TORUS_MINOR)
    assert_certified_escape(query(scene, "RRT", max_checks=6_000), scene)


@pytest.mark.parametrize("gap", [0.0, 0.01, 0.03])
def test_two_finite_parallel_plates_never_cage_a_sphere(gap):
    scene = parallel_plates(gap)
    assert_certified_escape(query(scene, "RRTConnect", max_checks=5_000), scene)


def test_certification_catches_a_tunnel_through_thin_walls():
    # A sphere in a closed box of 1 mm walls has no escape; at a 200 mm
    # resolution the planner's motion checks step straight through the walls.
    result = query(closed_box(), "RRT", max_checks=200_000, resolution=0.2)
    assert result.tunnels_caught >= 1
    assert result.verdict in (Verdict.UNCERTIFIED, Verdict.NO_ESCAPE_FOUND)
    assert result.attempts >= 2  # planning went on at a finer resolution
    assert result.resolution < 0.2
    if result.verdict is Verdict.UNCERTIFIED:
        assert result.message.startswith(f"{result.tunnels_caught} planner path(s) failed certification")


def test_penetrating_start_is_invalid_and_names_the_pair():
    scene = sphere_four_pins(0.02)  # pins at 20 mm cut into a 20 mm sphere
    result = query(scene, "RRT")
    assert result.verdict is Verdict.INVALID_START
    assert result.invalid_pairs == ("pin1", "pin2", "pin3", "pin4")
    assert result.states_checked <= 1
