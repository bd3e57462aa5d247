"""Thin free space: slab detection at the start, and planar planning where SE(3) sampling starves."""

import numpy as np
import pytest

from cageplan.config import load_config
from cageplan.geometry.transforms import quat_to_matrix
from cageplan.query import Finder, QuerySettings, Verdict, check_start, resolve_tolerances, run_query
from cageplan.slab import measure_slab
from cageplan.world import CollisionWorld

# A 50 x 16 x 4 mm plate on a table under a lid with 0.5 mm to spare, among three robots (r 10 mm) at 120 degrees,
# s from the centre. At s = 35 mm every gap (35 sqrt(3) - 20 = 40.6 mm) is wider than the plate (16 mm) but the
# gap below it is shorter than its length (50 mm). The plate may leave turned, or slide out unturned through one of
# the other two gaps: across their centre lines, 60 degrees off its long axis, it is 25 + 16 cos 30 = 38.9 mm wide.
PLATE = """
units: m
planner: {{name: RRT, time_limit: 10.0, checks: 20000, trials: 1, probes: {probes}}}
objects:
  plate: {{primitive: {{type: box, extents: [0.05, 0.016, 0.004]}}}}
cages:
  - name: plate
    object: plate
    object_pose: {{position: [0, 0, 0.002]}}
    environment:
      - {{name: table, primitive: {{type: box, extents: [0.5, 0.5, 0.02]}}, pose: {{position: [0, 0, -0.01]}}}}
      - {{name: lid, primitive: {{type: box, extents: [0.5, 0.5, 0.02]}}, pose: {{position: [0, 0, {lid}]}}}}
    effectors:
      - {{name: r1, primitive: {{type: cylinder, radius: 0.01, height: 0.004}}, pose: {{position: [0, 0, 0.002]}}, direction: [0, 1, 0]}}
      - {{name: r2, primitive: {{type: cylinder, radius: 0.01, height: 0.004}}, pose: {{position: [0, 0, 0.002]}}, direction: [-0.8660254, -0.5, 0]}}
      - {{name: r3, primitive: {{type: cylinder, radius: 0.01, height: 0.004}}, pose: {{position: [0, 0, 0.002]}}, direction: [0.8660254, -0.5, 0]}}
    separation: {{values: [0.035]}}
"""


def plate_scene(write_config, lid_clearance=0.0005, probes="false"):
    text = PLATE.format(probes=probes, lid=0.004 + lid_clearance + 0.01)
    return load_config(write_config(text)).cages[0].family.scene(0.035)


def slab_of(scene):
    tolerances = resolve_tolerances(scene, QuerySettings())
    world = CollisionWorld(scene, contact=tolerances["contact_tolerance"], margin=tolerances["margin"])
    start = check_start(world, scene.object.name)
    assert start.ok
    return measure_slab(
        world.is_free, np.concatenate([start.position, start.quat]), scene.object_radius, tolerances["resolution"]
    ), tolerances


def test_a_plate_under_a_lid_is_a_slab_of_the_lids_clearance(write_config):
    slab, tolerances = slab_of(plate_scene(write_config))
    # the planning shape is eroded by delta - epsilon, so z may range over the clearance plus twice that
    erosion = tolerances["contact_tolerance"] - tolerances["margin"]
    assert slab.z == pytest.approx(0.0005 + 2 * erosion, abs=tolerances["resolution"] / 16)
    assert slab.thin
    assert slab.roll < np.radians(1) and slab.pitch < np.radians(1)


def test_a_plate_with_room_above_is_no_slab(write_config):
    slab, _ = slab_of(plate_scene(write_config, lid_clearance=0.03))
    assert not slab.thin
    assert slab.z > 0.02


def test_the_planar_escape_in_a_slab_is_found_and_certified_in_se3(write_config):
    scene = plate_scene(write_config)
    result = run_query(scene, QuerySettings(planner="RRT", time_limit=10.0, max_checks=20000, seed=3, probes=False))
    assert result.verdict is Verdict.ESCAPED and result.found_by is Finder.SLAB
    assert result.slab.thin
    # in the plane all the way: z held in the slab, and the plate's long axis stays horizontal
    assert np.allclose(result.path[:, 2], result.path[0, 2])
    assert all(abs(quat_to_matrix(q)[2, 0]) < 1e-9 for q in result.path[:, 3:])
    # out through a gap between two robots: its centre ends beyond their circle (35 mm + their 10 mm radius)
    assert np.linalg.norm(result.path[-1, :2]) > 0.045
    assert result.states_checked <= 20000 + result.slab.checks


def test_the_slab_planner_respects_the_check_budget(write_config):
    scene = plate_scene(write_config)
    result = run_query(scene, QuerySettings(planner="RRT", time_limit=10.0, max_checks=50, seed=3, probes=False))
    assert result.verdict is Verdict.NO_ESCAPE_FOUND
    assert result.states_checked <= 50 + result.slab.checks
