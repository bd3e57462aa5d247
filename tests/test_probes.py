"""Escape probes: straight lift-and-slide escapes, certified like planner paths."""

import numpy as np
import pytest
from scenes import SPHERE_PIN_THRESHOLD, cube_among_pins, sphere_four_pins

from cageplan.geometry.transforms import matrix_to_quat, quat_angle
from cageplan.probes import probe_directions, run_probes
from cageplan.query import Finder, QuerySettings, Verdict, run_query
from cageplan.scene import Scene
from cageplan.world import CollisionWorld

DIAGONAL = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)


def test_directions_are_unit_both_signs_and_not_repeated():
    directions = probe_directions([np.array([0.0, 0.0, 2.0]), np.array([1.0, 1.0, 0.0]), np.zeros(3)])
    assert directions.shape == (8, 3)  # x, y, z and the diagonal; z given twice, the zero vector dropped
    assert np.allclose(np.linalg.norm(directions, axis=1), 1.0)
    assert np.allclose(directions[6], DIAGONAL) and np.allclose(directions[7], -DIAGONAL)


def probe(scene, axes):
    # run_query's default tolerances for a 20 mm sphere: contact 20 um, margin 10 um, floor 1 um
    world = CollisionWorld(scene, contact=2e-5, margin=1e-5)
    pose = scene.object.pose
    start = np.concatenate([pose[:3, 3], matrix_to_quat(pose[:3, :3])])
    center, radius = scene.effector_sphere()
    return run_probes(
        world.is_free,
        world.clearance,
        start,
        axes,
        center,
        radius + 0.03,
        0.02,
        5e-4,
        1e-6,
        200_000,
        separations=world.separations(),
    )


@pytest.mark.parametrize("offset, escapes", [(-0.001, False), (0.001, True)])
def test_sphere_slides_out_between_two_pins_iff_the_gap_exceeds_its_diameter(offset, escapes):
    scene = sphere_four_pins(SPHERE_PIN_THRESHOLD + offset)
    outcome = probe(scene, [DIAGONAL])
    assert outcome.escaped is escapes
    if escapes:
        # straight out between two pins, rolling on the table: the first family tried
        assert outcome.description == "probe: straight out along (0.707, 0.707, 0)"
        assert outcome.certify_steps < 10  # directional advancement: the table's slab is not spent by the slide
        slide = outcome.path[2, :3] - outcome.path[1, :3]
        assert np.allclose(slide / np.linalg.norm(slide), DIAGONAL)
        assert outcome.min_clearance > 0
    # along the world axes alone, every straight way out runs into a pin or the palm
    assert probe(scene, []).escaped is False


def test_probe_escape_is_reported_as_found_by_the_probe_and_planning_is_skipped():
    scene = sphere_four_pins(SPHERE_PIN_THRESHOLD + 0.002)
    scene = Scene(scene.object, scene.effectors, scene.environment, scene.separation, probe_axes=(DIAGONAL,))
    result = run_query(scene, QuerySettings(planner="RRT", time_limit=30.0, max_checks=2_500, seed=2, probes=True))
    assert result.verdict is Verdict.ESCAPED
    assert result.found_by is Finder.PROBE
    assert result.plan_time_s == 0.0 and result.attempts == 0
    assert np.allclose(result.path[-1, :2] / np.linalg.norm(result.path[-1, :2]), DIAGONAL[:2])
    below = sphere_four_pins(SPHERE_PIN_THRESHOLD - 0.0015)
    below = Scene(below.object, below.effectors, below.environment, below.separation, probe_axes=(DIAGONAL,))
    caged = run_query(below, QuerySettings(planner="RRT", time_limit=30.0, max_checks=30_000, seed=2, probes=True))
    assert caged.verdict is Verdict.NO_ESCAPE_FOUND and caged.found_by is None


@pytest.mark.parametrize("spare, escapes", [(0.0024, True), (-0.001, False)])
def test_a_square_block_turns_45_degrees_to_pass_a_gap_its_face_fits(spare, escapes):
    # its 42.4 mm diagonal faces the gaps; its 30 mm face fits a 32.4 mm gap, not a 29 mm one
    scene = cube_among_pins(spare)
    world = CollisionWorld(scene, contact=2e-5, margin=1e-5)
    start = np.concatenate([scene.object.pose[:3, 3], [1.0, 0.0, 0.0, 0.0]])
    center, radius = scene.effector_sphere()
    outcome = run_probes(
        world.is_free, world.clearance, start, scene.probe_axes, center, radius + 0.03, 0.026, 5e-4, 1e-6, 200_000
    )
    assert outcome.escaped is escapes
    if escapes:
        assert outcome.description.startswith("probe: turn 45 deg about (0, 0, 1), then out along (0.707, ")
        assert quat_angle(outcome.path[1, 3:], start[3:]) == pytest.approx(np.pi / 4)
