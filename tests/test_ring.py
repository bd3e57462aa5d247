"""Ring-type cages (scissors paper): hole detection, band thickness, escape heights."""

import numpy as np
import pytest
import trimesh
from conftest import REPO, SCISSORS_SCAN

from cageplan.analytic.ring import band_profile
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.geometry.silhouette import handle_pair, through_holes, top_view
from cageplan.query import QuerySettings, Verdict, run_query
from cageplan.runner import Runner

OBJECTS = REPO / "objects"
FINGER = REPO / "effectors" / "ring_finger.yaml"


def holes_of(path, min_area=0.0):
    mesh = trimesh.load(path)
    silhouette = top_view(mesh.vertices, mesh.faces)
    return mesh, silhouette, through_holes(silhouette, min_area)


def rotated(xy, degrees):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([c * xy[0] - s * xy[1], s * xy[0] + c * xy[1]])


@pytest.mark.parametrize("variant, opening", [("scissors_closed", 0.0), ("scissors_open", 12.0)])
def test_parametric_scissors_handle_holes(variant, opening):
    _, _, holes = holes_of(OBJECTS / f"{variant}.stl")
    assert len(holes) == 3  # two handles and the pivot's screw hole
    upper, lower = handle_pair(holes)
    assert holes[upper].ellipse.center == pytest.approx(rotated((-0.058, 0.020), -opening), abs=1e-3)
    assert holes[lower].ellipse.center == pytest.approx(rotated((-0.058, -0.020), opening), abs=1e-3)
    assert holes[upper].ellipse.semi_major == pytest.approx(0.0135, abs=2e-4)
    assert holes[lower].ellipse.semi_minor == pytest.approx(0.0080, abs=2e-4)


def test_parametric_band_thickness_by_ray_casting():
    mesh, silhouette, holes = holes_of(OBJECTS / "scissors_open.stl")
    profile = band_profile(mesh, holes[0], silhouette)
    assert profile.thinnest == pytest.approx(0.006, abs=1e-6)  # the ring band
    assert profile.thickest == pytest.approx(0.008, abs=1e-6)  # through the shank to the pivot boss


def test_real_scan_through_holes():
    mesh, _, holes = holes_of(SCISSORS_SCAN, min_area=1e-6)
    assert [round(h.area * 1e6) for h in holes] == [1031, 691, 34]
    big = holes[0]
    assert big.area == pytest.approx(1030e-6, rel=0.02)
    assert big.centroid == pytest.approx([-0.0645, -0.0197], abs=5e-4)
    # The second handle is open too: vertical rays through its middle miss the mesh.
    # (trimesh's fast projected(precise=False) silhouette fills it.)
    middle = holes[1].inscribed_center
    origins = np.array(
        [[middle[0] + dx, middle[1] + dy, 0.2] for dx in (-0.004, 0, 0.004) for dy in (-0.004, 0, 0.004)]
    )
    assert not mesh.ray.intersects_any(origins, np.tile([0.0, 0.0, -1.0], (len(origins), 1))).any()
    # the pivot slot cannot take an 8 mm finger
    assert holes[2].inscribed_radius < 0.004 < min(holes[0].inscribed_radius, holes[1].inscribed_radius)


RING_CAGE = f"""
units: m
planner: {{name: [RRT, RRTConnect], time_limit: 30.0, checks: 40000, trials: 2, seed: 3}}
objects:
  ring: {{primitive: {{type: torus, major_radius: 0.04, minor_radius: 0.008}}}}
  scissors: {{mesh: {OBJECTS / "scissors_open.stl"}}}
cages:
  - name: torus-ring
    type: ring
    object: ring
    object_pose: {{position: [0.01, -0.02, 0.008], rpy: [0, 0, 30]}}
    finger: {FINGER}
    separation: {{start: 0.012, stop: 0.022, step: 0.001}}
    search: bisect
    tolerance: 0.001
"""


def test_ring_cage_of_a_torus_escapes_just_above_the_tube_diameter(write_config, tmp_path):
    config = load_config(write_config(RING_CAGE))
    family = config.cages[0].family
    assert family.fingers[0].xy == pytest.approx([0.01, -0.02], abs=1e-6)  # finger in the hole's centre
    assert family.analytic["analytic_escape_lower"] == pytest.approx(0.016, abs=2e-5)  # mesh: 0.5 % r below
    summaries, _ = Runner(config, tmp_path / "out", workers=2).run()
    assert 0.016 < summaries[0].escape_min <= 0.019
    assert summaries[0].caged_max >= 0.012


@pytest.mark.parametrize("planner", ["RRT", "RRTConnect"])
def test_parametric_scissors_no_escape_below_the_thinnest_band(write_config, planner):
    config = load_config(write_config(RING_CAGE.replace("object: ring", "object: scissors")))
    family = config.cages[0].family
    below = family.analytic["analytic_escape_lower"] - 0.001
    result = run_query(family.scene(below), QuerySettings(planner=planner, time_limit=30.0, max_checks=60_000, seed=2))
    assert result.verdict is Verdict.NO_ESCAPE_FOUND


def test_parametric_scissors_escape_well_above_the_thickest_band(write_config):
    config = load_config(write_config(RING_CAGE.replace("object: ring", "object: scissors")))
    family = config.cages[0].family
    assert len(family.fingers) == 2
    above = family.analytic["band_thickest"] + 0.003
    result = run_query(family.scene(above), QuerySettings(planner="RRT", time_limit=30.0, max_checks=8_000, seed=2))
    assert result.verdict is Verdict.ESCAPED


def test_ring_cage_errors(write_config, tmp_path):
    text = RING_CAGE.replace(f"finger: {FINGER}", "finger: missing.yaml\n    holes: [5]")
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [f"cages[0].finger: effector file not found: {tmp_path / 'missing.yaml'}"]
    text = RING_CAGE.replace(f"finger: {FINGER}", f"finger: {FINGER}\n    holes: [3]")
    config = load_config(write_config(text))  # parsing finds nothing wrong: the holes are geometry
    with pytest.raises(ConfigError) as error:
        config.build()
    assert error.value.problems == [
        "cages[0].holes: holes [3] do not exist or cannot take a finger of radius 0.004; found: "
        "[0] area 0.003212, inscribed radius 0.03196"
    ]


SPREAD = f"""
units: m
objects:
  scissors: {{mesh: {OBJECTS / "scissors_open.stl"}}}
cages:
  - name: closing
    type: ring
    object: scissors
    finger: {FINGER}
    mode: spread
    tip_height: 0.004
    separation: {{values: [0.06]}}
"""


def test_spread_mode_closes_the_fingers_at_a_fixed_tip_height(write_config):
    family = load_config(write_config(SPREAD)).cages[0].family
    a, b = (finger.xy for finger in family.fingers)
    hole_spread = float(np.linalg.norm(a - b))
    contact = family.contact_separation
    assert 0.05 < contact < hole_spread
    scene = family.scene(contact + 0.001)
    tips = [body.pose[2, 3] - 0.5 * body.shape.param("height") for body in scene.effectors if body.name != "palm"]
    assert tips == pytest.approx([family.table_top + 0.004] * 2)
    fingers = [body.pose[:2, 3] for body in scene.effectors if body.name != "palm"]
    assert np.linalg.norm(fingers[0] - fingers[1]) == pytest.approx(contact + 0.001)
    # the tip stays below the 6 mm band: no escape anywhere along the closing motion
    for spread in (contact + 0.001, hole_spread):
        result = run_query(
            family.scene(spread), QuerySettings(planner="RRT", time_limit=30.0, max_checks=80_000, seed=3)
        )
        assert result.verdict is Verdict.NO_ESCAPE_FOUND


def test_spread_mode_needs_a_tip_height(write_config):
    with pytest.raises(ConfigError) as error:
        load_config(write_config(SPREAD.replace("    tip_height: 0.004\n", "")))
    assert error.value.problems == [
        "cages[0].tip_height: required key is missing (mode: spread closes the fingers at a fixed tip height)"
    ]
