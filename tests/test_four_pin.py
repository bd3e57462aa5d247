"""Four-pin gripper analysis: projection widths known by hand, calipers, placements, and the 3D check."""

import numpy as np
import pytest
import shapely
import trimesh
from conftest import REPO

from cageplan.analytic.four_pin import FourPinGripper, cage_table, pins_in_object_frame, placement_grid, rank_placements
from cageplan.config import load_config
from cageplan.geometry.projection import caliper_widths, convex_hull_2d, polygon_width, projection_grid
from cageplan.query import QuerySettings, Verdict, run_query

ANGLES = np.linspace(-60, 60, 13)


def test_cube_width_is_its_edge_flat_and_about_one_horizontal_axis():
    a = 0.03
    cube = trimesh.creation.box(extents=[a, a, a]).vertices
    assert projection_grid(cube, ANGLES, [0.0]).width[:, 0] == pytest.approx(np.full(13, a), abs=1e-12)
    assert projection_grid(cube, [0.0], ANGLES).width[0] == pytest.approx(np.full(13, a), abs=1e-12)
    # the projection is an a x a(|cos|+|sin|) rectangle: its long side grows with the angle
    grid = projection_grid(cube, [25.0], [0.0])
    hull = grid.hulls[0][grid.mask[0]]
    extents = np.ptp(hull, axis=0)
    assert sorted(extents) == pytest.approx(sorted([a, a * (np.cos(np.radians(25)) + np.sin(np.radians(25)))]))


@pytest.mark.parametrize("radius, length", [(0.01, 0.05), (0.02, 0.015)])
def test_cylinder_on_its_side_has_width_min_of_diameter_and_length(radius, length):
    cylinder = trimesh.creation.cylinder(radius=radius, height=length, sections=720)
    cylinder.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    width = projection_grid(cylinder.vertices, [0.0], [0.0]).width[0, 0]
    assert width == pytest.approx(min(2 * radius, length), rel=1e-5)


def test_standing_hexagonal_prism_has_its_flat_to_flat_width():
    prism = trimesh.creation.cylinder(radius=0.02, height=0.01, sections=6)  # corner radius 20 mm
    assert projection_grid(prism.vertices, [0.0], [0.0]).width[0, 0] == pytest.approx(0.02 * np.sqrt(3), rel=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_rotating_calipers_match_brute_force_over_3600_directions(seed):
    rng = np.random.default_rng(seed)
    hull = convex_hull_2d(rng.normal(size=(60, 2)) * rng.uniform(0.5, 2, size=2))
    exact = caliper_widths(hull[None], np.array([len(hull)]))[0]
    assert exact == pytest.approx(polygon_width(hull)[0], rel=1e-12)  # O(k) pass == O(k^2) edge scan
    theta = np.radians(np.arange(3600) / 10)
    projections = hull @ np.stack([np.cos(theta), np.sin(theta)])
    brute = (projections.max(axis=0) - projections.min(axis=0)).min()
    assert exact <= brute + 1e-12
    # w(theta) grows linearly away from an edge normal (a kink), by at most the diameter per radian
    diameter = np.linalg.norm(hull[:, None] - hull[None], axis=2).max()
    assert brute - exact <= diameter * np.radians(0.05)


def nut():
    return trimesh.load(REPO / "objects" / "hex_nut.stl")


def test_placements_never_put_a_pin_inside_the_projection():
    mesh = nut()
    grid = projection_grid(mesh.vertices, [0.0], [0.0])
    hull = grid.hulls[0][grid.mask[0]]
    gripper = FourPinGripper(0.003, 0.030, 0.030)
    poses = placement_grid(
        np.linspace(0, 180, 36, endpoint=False),
        np.array([(x, y) for x in np.linspace(-0.008, 0.008, 9) for y in np.linspace(-0.008, 0.008, 9)]),
    )
    placements = rank_placements(hull, grid.width[0, 0], gripper, poses)
    assert len(placements) > 10
    polygon = shapely.Polygon(hull)
    margins = [p.margin for p in placements]
    assert margins == sorted(margins, reverse=True)
    for p in placements:
        for x, y in pins_in_object_frame(gripper, np.array([[p.x, p.y, p.yaw_deg]]))[0]:
            assert polygon.distance(shapely.Point(x, y)) > gripper.pin_radius
        assert polygon.contains(shapely.Point(p.x, p.y))


def test_full_grid_cages_are_confirmed_by_exact_polygon_tests():
    mesh = nut()
    grid = projection_grid(mesh.vertices, np.linspace(-30, 30, 7), np.linspace(-30, 30, 7))
    gripper = FourPinGripper(0.003, 0.030, 0.030)
    yaws, offsets = (
        np.linspace(0, 180, 12, endpoint=False),
        np.array([(x, y) for x in (-0.004, 0, 0.004) for y in (-0.004, 0, 0.004)]),
    )
    table = cage_table(grid, gripper, yaws, offsets)
    assert 0 < table.mean() < 1
    checked = 0
    for i, j, y, t in np.argwhere(table)[::7]:
        polygon = shapely.Polygon(grid.hulls[i * 7 + j][grid.mask[i * 7 + j]])
        pins = pins_in_object_frame(gripper, np.array([[offsets[t][0], offsets[t][1], yaws[y]]]))[0]
        assert all(polygon.distance(shapely.Point(*pin)) > gripper.pin_radius for pin in pins)
        checked += 1
    assert checked > 10


CONFIG = f"""
units: m
objects:
  nut: {{mesh: {REPO / "objects" / "hex_nut.stl"}}}
  block: {{primitive: {{type: box, extents: [0.02, 0.014, 0.008]}}}}
cages:
  - {{name: nut, type: four-pin, object: nut, gripper_file: {REPO / "effectors" / "four_pin_gripper.yaml"}, separation: {{values: [0.03]}}}}
  - {{name: block, type: four-pin, object: block, object_pose: {{position: [0.1, 0.2, 0.3], rpy: [0, 0, 90]}}, gripper_file: {REPO / "effectors" / "four_pin_gripper.yaml"}, separation: {{values: [0.03]}}}}
"""


@pytest.mark.parametrize("name", ["nut", "block"])
def test_analytic_cage_has_no_certified_escape_in_3d(write_config, name):
    cage = {c.name: c for c in load_config(write_config(CONFIG)).cages}[name]
    bound = cage.family.analytic["analytic_caged_max"]
    inside = cage.family.scene(0.97 * bound)
    for planner in ("RRT", "KPIECE1", "RRTConnect"):
        result = run_query(inside, QuerySettings(planner=planner, time_limit=30.0, max_checks=60_000, seed=8))
        assert result.verdict is Verdict.NO_ESCAPE_FOUND, (planner, result.message)
    outside = run_query(
        cage.family.scene(1.5 * bound), QuerySettings(planner="KPIECE1", time_limit=30.0, max_checks=15_000, seed=8)
    )
    assert outside.verdict is Verdict.ESCAPED  # the check can fail: well outside, it escapes


def test_block_bound_is_the_box_width_formula(write_config):
    cage = {c.name: c for c in load_config(write_config(CONFIG)).cages}["block"]
    # a 20 x 14 x 8 box under a palm 4 mm above it can tilt only a little, so its narrowest
    # reachable top view stays its 14 mm side: g < 14 mm <=> a < sqrt(2) (14 + 2 * 3) mm
    assert cage.family.analytic["reachable_width_min"] == pytest.approx(0.014, abs=1e-9)
    assert cage.family.analytic["analytic_caged_max"] == pytest.approx(np.sqrt(2) * 0.020, abs=1e-9)
