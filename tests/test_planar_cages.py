"""Planar caging (``space: planar``, ``type: robots``, ``polygon:`` objects) against known answers and the oracle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cageplan.api import default_settings, escape
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.planar.free_space import escape_threshold
from cageplan.planar.puzzles import TURNING_PUZZLES
from cageplan.query import Space, Verdict

CHECKS = 30_000


def robots_config(outline: str, formation: str, robots: str = "{r_rigid: 0.025}", space: str = "planar") -> str:
    return f"""
units: m
planner: {{name: RRT, checks: {CHECKS}, time_limit: 30.0, trials: 1, seed: 1}}
objects:
  plate: {{polygon: {outline}, thickness: 0.004}}
cages:
  - name: plate-robots
    type: robots
    space: {space}
    object: plate
    robots: {robots}
    formation: {formation}
    separation: {{values: [0.01]}}
"""


U_SPEC = next(spec for spec in TURNING_PUZZLES if spec.shape == "U")
U_OUTLINE = "{type: u_shape, width: 0.100, height: 0.100, thickness: 0.020}"
U_RAYS = "{rays: {angles: [" + ", ".join(f"{a:g}" for a in U_SPEC.angles_deg) + "]}}"


@pytest.fixture(scope="module")
def u_cage(tmp_path_factory):
    """The U-plate puzzle as a planar robots cage, and the oracle's bracket of its threshold."""
    folder = tmp_path_factory.mktemp("u")
    path = folder / "u.yaml"
    path.write_text(robots_config(U_OUTLINE, U_RAYS, "{r_rigid: %g}" % U_SPEC.radius))
    family = load_config(path).cages[0].family
    puzzle = U_SPEC.puzzle()
    threshold = escape_threshold(
        puzzle.polygon, (0.0, 0.0, 0.0), puzzle.discs_at, 0.0025, 0.04, tol=2e-4, yaw_step=math.radians(0.5)
    )
    return family, puzzle, threshold


def test_the_rays_formation_touches_the_plate_where_the_oracle_does(u_cage):
    family, puzzle, _ = u_cage
    assert family.offsets == pytest.approx(puzzle.disc_offsets, abs=2e-6)  # FCL bisection vs shapely bisection
    assert family.contact_separation == pytest.approx(0.0, abs=2e-6)
    for robot, disc in zip(family.effectors_at(0.003), puzzle.discs_at(0.003)):
        assert robot.pose[:2, 3] == pytest.approx(disc.center, abs=2e-6)


def planar():
    return default_settings(max_checks=CHECKS, time_limit=30.0, space=Space.PLANAR)


def out_of_plane(path: np.ndarray) -> float:
    """How far a path leaves the start's plane: the largest height change plus the largest tilt (radians)."""
    from cageplan.geometry.transforms import quat_to_matrix

    tilts = [math.acos(min(1.0, abs(quat_to_matrix(q)[2, 2]))) for q in path[:, 3:]]
    return float(np.max(np.abs(path[:, 2] - path[0, 2])) + max(tilts))


def test_a_planar_query_escapes_two_millimetres_above_the_oracle(u_cage):
    family, _, threshold = u_cage
    result = escape(family.scene(threshold.upper + 0.002), planar())
    assert result.verdict is Verdict.ESCAPED, result.message
    assert result.slab is None  # planar space: no slab to measure, SE(2) from the start
    assert out_of_plane(result.path) == pytest.approx(0.0, abs=1e-9)  # it never leaves the plane


def test_a_planar_query_finds_nothing_two_millimetres_below_the_oracle(u_cage):
    family, _, threshold = u_cage
    result = escape(family.scene(threshold.lower - 0.002), planar())
    assert result.verdict is Verdict.NO_ESCAPE_FOUND, result.message
    assert "RRT in SE(2)" in result.message


def test_planar_space_forbids_lifting_over_short_robots(write_config):
    # Robots twice the plate's thickness: in SE(3) the plate lifts over them; in the plane it cannot.
    text = robots_config(U_OUTLINE, U_RAYS, "{r_rigid: %g}" % U_SPEC.radius)
    se3 = load_config(write_config(text.replace("space: planar", "space: se3"), "se3.yaml")).cages[0]
    plane = load_config(write_config(text, "planar.yaml")).cages[0]
    assert (se3.space, plane.space) == ("se3", "planar")
    lifted = escape(se3.family.scene(0.001), default_settings(max_checks=CHECKS, time_limit=30.0))
    assert lifted.verdict is Verdict.ESCAPED and out_of_plane(lifted.path) > 1e-3  # over or tilted past a robot
    held = escape(plane.family.scene(0.001), planar())
    assert held.verdict is Verdict.NO_ESCAPE_FOUND


def test_polygon_objects_are_prisms_of_their_outline(write_config):
    family = load_config(write_config(robots_config(U_OUTLINE, U_RAYS))).cages[0].family
    mesh = family.object.shape.to_trimesh()
    assert mesh.is_watertight
    assert mesh.volume == pytest.approx(U_SPEC.puzzle().polygon.area * 0.004, rel=1e-9)
    assert np.ptp(mesh.vertices[:, 2]) == pytest.approx(0.004)


def test_the_triangle_formation_puts_robots_a_side_apart(write_config):
    tee = "{type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    family = load_config(write_config(robots_config(tee, "{triangle: {yaw: 0}}", "{r_rigid: 0.02, r_soft: 0.025}")))
    family = family.cages[0].family
    positions = family.robot_positions(0.2)
    distances = [np.linalg.norm(positions[i] - positions[(i + 1) % 3]) for i in range(3)]
    assert distances == pytest.approx([0.2, 0.2, 0.2])
    assert positions[0][1] > family.centre[1] and positions[0][0] == pytest.approx(family.centre[0])  # l on top
    assert family.soft_layer == pytest.approx(0.005)


def test_the_t_conditions_by_bisection_match_their_closed_form(write_config):
    from cageplan.analytic.caging_grasp import TShape, t_shape_rigid_caged_max, t_shape_soft_max

    tee = "{type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    config = load_config(write_config(robots_config(tee, "{triangle: {}}", "{r_rigid: 0.02, r_soft: 0.025}")))
    analytic = config.cages[0].family.analytic
    shape = TShape(0.110, 0.025, 0.025, 0.075)
    assert analytic["condition_rigid"] == pytest.approx(t_shape_rigid_caged_max(shape, 0.02), abs=1e-9)
    assert analytic["condition_soft"] == pytest.approx(t_shape_soft_max(shape, 0.025), abs=1e-9)


def test_robot_config_errors(write_config):
    tee = "{type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    both = robots_config(tee, "{triangle: {}, positions: [[0, 0.1], [0.1, 0]]}", "{r_rigid: 0.02, r_soft: 0.01}")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(both))
    assert error.value.problems == [
        "cages[0].robots.r_soft: must be > r_rigid (0.02), got 0.01",
    ]
    ambiguous = robots_config(tee, "{triangle: {}, positions: [[0, 0.1], [0.1, 0]]}")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(ambiguous))
    assert error.value.problems == [
        "cages[0].formation: give exactly one of triangle, positions or rays, got triangle and positions"
    ]
    bad_tee = "{type: t_shape, bar_width: 0.02, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    with pytest.raises(ConfigError) as error:
        load_config(write_config(robots_config(bad_tee, "{triangle: {}}")))
    assert error.value.problems == [
        "objects.plate.polygon: t_shape: stem_width must be < bar_width, got stem_width=0.025 and bar_width=0.02"
    ]
    overlapping = robots_config(tee, "{positions: [[0.0, 0.0], [0.2, 0.0], [0.0, 0.2]]}")
    config = load_config(write_config(overlapping))  # parses: whether a robot overlaps the plate is geometry
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].formation.positions[0]: robot 1 at (0, 0) overlaps object 'plate' at its start; "
        "expected every robot clear of the object at s = 0"
    ]


def test_the_position_margin_is_the_displacement_the_t_conditions_survive(write_config):
    from cageplan.analytic.caging_grasp import TShape, t_shape_rigid_condition, t_shape_soft_condition

    tee = "{type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    lmn = "{positions: [[0.0, 0.05297], [-0.0327, -0.01243], [0.0327, -0.01243]]}"
    family = load_config(write_config(robots_config(tee, lmn, "{r_rigid: 0.02, r_soft: 0.025}"))).cages[0].family
    margin = family.analytic["position_margin"]
    assert margin > 0
    shape = TShape(0.110, 0.025, 0.025, 0.075)
    l_xy, m_xy, n_xy = family.robot_positions(family.contact_separation)

    def both_hold(e: float) -> bool:
        # every pair pushed apart by 2e: the worst any displacement of e per robot can do to a distance
        d = {k: float(np.linalg.norm(a - b)) + 2.0 * e for k, (a, b) in
             {"lm": (l_xy, m_xy), "nl": (n_xy, l_xy), "mn": (m_xy, n_xy)}.items()}  # fmt: skip
        return t_shape_rigid_condition(shape, 0.02, list(d.values())) and t_shape_soft_condition(
            shape, 0.025, d["lm"], d["nl"], d["mn"]
        )

    assert both_hold(0.99 * margin) and not both_hold(1.01 * margin)


def test_a_planar_robots_batch_holds_by_the_exact_check(write_config, tmp_path):
    """The paper's T with soft layers: the exact planar hold decides grasp_max (held at 4 mm, loose at 8 mm)."""
    from cageplan.runner import Runner

    tee = "{type: t_shape, bar_width: 0.110, bar_height: 0.025, stem_width: 0.025, stem_height: 0.075}"
    lmn = "{positions: [[0.0, 0.05297], [-0.0327, -0.01243], [0.0327, -0.01243]]}"
    text = robots_config(tee, lmn, "{r_rigid: 0.02, r_soft: 0.025}").replace(
        "{values: [0.01]}", "{values: [0.004, 0.008]}"
    )
    (summary,), rows = Runner(load_config(write_config(text)), tmp_path / "out").run()
    assert [(row.separation, row.verdict, row.soft_exact) for row in rows] == [
        (0.004, Verdict.NO_ESCAPE_FOUND, "held"),
        (0.008, Verdict.NO_ESCAPE_FOUND, "loose"),
    ]
    assert all(row.soft_samples is None for row in rows)  # the exact check replaces the sampling
    assert summary.grasp_max == 0.004 and summary.caged_max == 0.008


CROSS = "{type: cross_shape, arm_length: 0.110, arm_width: 0.025}"
CROSS_RAYS = "{rays: {angles: [45, 135, 225]}}"


def test_the_sampled_position_margin_is_checked_by_the_oracle_and_by_escape_queries(write_config):
    """The cross among three robots (no closed form): the margin the samples keep, and its worst draw queried."""
    import shapely

    from cageplan.cages.robots import MARGIN_TOLERANCE, margin_separation
    from cageplan.planar.free_space import Disc, HoldVerdict, PlanarVerdict, planar_escape, soft_hold

    text = robots_config(CROSS, CROSS_RAYS, "{r_rigid: 0.02, r_soft: 0.025}") + "    margin: {samples: 12, seed: 3}\n"
    family = load_config(write_config(text)).cages[0].family
    margin = family.margin
    assert family.analytic["position_margin"] == margin.margin and family.analytic["position_margin_samples"] == 12
    assert margin.directions.shape == (12, 3, 2) and np.all(np.linalg.norm(margin.directions, axis=2) <= 1.0)
    assert 0.002 < margin.margin < 0.01 and margin.failing - margin.margin <= MARGIN_TOLERANCE * 0.02 + 1e-12

    def discs(scene, radius):
        return [Disc(tuple(map(float, b.pose[:2, 3])), radius) for b in scene.effectors]

    # every robot is the margin clear of the cross before it is moved, so no draw pushes a robot into it
    placed = shapely.affinity.translate(family.polygon, *family.start[:2])
    separation = margin_separation(family, family.polygon, margin.margin)
    assert min(placed.distance(shapely.Point(p)) for p in family.robot_positions(separation)) - 0.02 >= margin.margin
    # at the margin every draw is held (the oracle proves cage and hold), and the planner finds no way out of the worst
    for k in range(12):
        scene = family.margin_scene(sample=k)
        assert soft_hold(family.polygon, family.start, discs(scene, 0.02), discs(scene, 0.025),
                         yaw_step=math.radians(1.0)).verdict is HoldVerdict.HELD  # fmt: skip
    worst = family.margin_scene()
    assert escape(worst, planar()).verdict is Verdict.NO_ESCAPE_FOUND
    # the worst draw grown until the strict oracle proves an escape: there the planner finds it too
    error = margin.failing
    while planar_escape(family.polygon, family.start, discs(family.margin_scene(error), 0.02)).strict.verdict \
            is not PlanarVerdict.ESCAPES:  # fmt: skip
        error += 0.002
        assert error < 0.02
    found = escape(family.margin_scene(error), planar())
    assert found.verdict is Verdict.ESCAPED, (error, found.message)


def test_margin_config_errors(write_config):
    text = robots_config(CROSS, CROSS_RAYS) + "    margin: {samples: 0, seed: -1}\n"
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [
        "cages[0].margin.samples: must be a whole number from 1 to 256, got 0",
        "cages[0].margin.seed: must be a whole number >= 0, got -1",
    ]
    box = robots_config(CROSS, CROSS_RAYS).replace(
        "plate: {polygon: " + CROSS + ", thickness: 0.004}",
        "plate: {primitive: {type: box, extents: [0.1, 0.1, 0.01]}}",
    )
    config = load_config(write_config(box + "    margin: {}\n"))
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].margin: samples the planar oracle, which needs a polygon: object; object 'plate' is not one"
    ]
