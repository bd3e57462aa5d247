"""Antipodal element pairs (Algorithm 1) and the curved-effector cages built on them."""

from collections import Counter

import numpy as np
import pytest
import trimesh
from conftest import REPO

from cageplan.analytic.pairs import (
    EdgeSpan,
    Trough,
    cup_pair_caged_max,
    cup_plate_caged_max,
    mouth_bounds,
    trough_pair_caged_max,
)
from cageplan.cli import main
from cageplan.config import load_config
from cageplan.geometry.hull import element_pairs
from cageplan.geometry.transforms import matrix_to_quat
from cageplan.query import Finder, QuerySettings, Verdict, run_query
from cageplan.scene import Scene
from cageplan.world import CollisionWorld

A = 0.1  # edge of the regular tetrahedron and of the prism's triangle


def summary(points):
    pairs = element_pairs(points)
    return (
        pairs,
        Counter(p.kind for p in pairs),
        {kind: sorted({round(p.separation, 9) for p in pairs if p.kind == kind}) for kind in {p.kind for p in pairs}},
    )


def test_box_pairs():
    _, counts, seps = summary(trimesh.creation.box(extents=[0.3, 0.2, 0.1]).vertices)
    assert counts == {"vertex-vertex": 4, "face-face": 3}  # body diagonals; widths are face-face
    assert seps["vertex-vertex"] == [round(np.sqrt(0.3**2 + 0.2**2 + 0.1**2), 9)]
    assert seps["face-face"] == [0.1, 0.2, 0.3]


def test_regular_tetrahedron_pairs():
    vertices = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) * A / (2 * np.sqrt(2))
    _, counts, seps = summary(vertices)
    assert counts == {"vertex-vertex": 6, "vertex-face": 4, "edge-edge": 3}
    assert seps["vertex-vertex"] == [round(A, 9)]  # every edge is a double normal
    assert seps["vertex-face"] == [round(A * np.sqrt(2 / 3), 9)]  # the height
    assert seps["edge-edge"] == [round(A / np.sqrt(2), 9)]  # opposite edges


def test_triangular_prism_pairs():
    triangle = np.array([[0, 0], [A, 0], [A / 2, A * np.sqrt(3) / 2]])
    length = 0.15
    vertices = np.vstack([np.column_stack([triangle, np.zeros(3)]), np.column_stack([triangle, np.full(3, length)])])
    _, counts, seps = summary(vertices)
    # a vertex of one end with each other vertex of the other end
    assert counts == {"vertex-vertex": 6, "edge-face": 3, "face-face": 1}
    assert seps["vertex-vertex"] == [round(np.hypot(A, length), 9)]
    assert seps["edge-face"] == [round(A * np.sqrt(3) / 2, 9)]  # side face vs the opposite lateral edge
    assert seps["face-face"] == [round(length, 9)]


def test_cone_pairs():
    radius, height, sections = 0.05, 0.12, 16
    _, counts, seps = summary(trimesh.creation.cone(radius=radius, height=height, sections=sections).vertices)
    # apex to every rim vertex (the cone is taller than wide) and the 8 rim diameters
    assert counts == {"vertex-vertex": 16 + 8, "vertex-face": 1, "edge-face": 16}
    assert seps["vertex-vertex"] == [round(2 * radius, 9), round(np.hypot(radius, height), 9)]
    assert seps["vertex-face"] == [round(height, 9)]  # apex over the base


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_pairs_agree_with_brute_force_diameter_and_width(seed):
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(40, 3)) * [1.0, 0.6, 0.3]
    pairs = element_pairs(points)
    hull = trimesh.convex.convex_hull(points).vertices
    diameter = max(np.linalg.norm(hull[:, None] - hull[None], axis=2).ravel())
    assert max(p.separation for p in pairs if p.kind == "vertex-vertex") == pytest.approx(diameter, rel=1e-9)
    directions = rng.normal(size=(200_000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    projections = hull @ directions.T
    sampled_width = (projections.max(axis=0) - projections.min(axis=0)).min()
    pair_width = min(p.separation for p in pairs if p.kind != "vertex-vertex")
    assert pair_width <= sampled_width + 1e-12  # pairs find the exact minimum ...
    assert pair_width == pytest.approx(sampled_width, rel=2e-3)  # ... that sampling approaches


def test_labels_are_frames_on_the_hull_with_inward_normals():
    rng = np.random.default_rng(5)
    points = rng.normal(size=(30, 3))
    centre = trimesh.convex.convex_hull(points).centroid
    for pair in element_pairs(points):
        a, b = pair.labels
        for label in (a, b):
            rotation = label.frame[:3, :3]
            assert rotation.T @ rotation == pytest.approx(np.eye(3), abs=1e-12)
            assert np.linalg.det(rotation) == pytest.approx(1.0)
            assert label.frame[:3, 2] == pytest.approx(label.normal)
            assert label.normal @ (centre - label.point) > 0  # points into the object
        assert np.linalg.norm(b.point - a.point) == pytest.approx(pair.separation)
        assert a.normal == pytest.approx(-b.normal)


def test_pairs_command_prints_the_table(capsys):
    assert main(["pairs", str(REPO / "objects" / "tetrahedron.stl"), "--kind", "edge-edge"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("tetrahedron.stl: 4 vertices; pairs: 6 vertex-vertex, 4 vertex-face, 3 edge-edge (")
    assert [line.split()[:3] for line in out[2:]] == [["edge-edge", str(i), "0.0707107"] for i in range(3)]


def test_cup_pair_bound_formula():
    # equal cups: s < 2 rho + sqrt(d (d - 2 rho))
    assert cup_pair_caged_max(0.14, 0.03, 0.03) == pytest.approx(0.06 + np.sqrt(0.14 * 0.08))
    assert cup_pair_caged_max(0.05, 0.03, 0.03) is None  # vertices closer than two radii: no bound


CAGES = f"""
units: m
planner: {{time_limit: 0.5, trials: 1, seed: 1}}
definitions:
  - &ring {REPO / "effectors" / "torus_ring.yaml"}
  - &plate {REPO / "effectors" / "plate.yaml"}
  - &trough {REPO / "effectors" / "half_cylinder.yaml"}
  - &cup {REPO / "effectors" / "hemispherical_cup.yaml"}
  - &large_plate {REPO / "effectors" / "plate_large.yaml"}
  - &long_trough {REPO / "effectors" / "half_cylinder_long.yaml"}
objects:
  tetrahedron: {{mesh: {REPO / "objects" / "tetrahedron.stl"}}}
  cone: {{mesh: {REPO / "objects" / "cone.stl"}}}
  spindle: {{mesh: {REPO / "objects" / "spindle.stl"}}}
  pyramid: {{mesh: {REPO / "objects" / "pyramid.stl"}}}
  rock: {{mesh: {REPO / "objects" / "rock.stl"}}}
cages:
  - {{name: vv, type: vertex-vertex, object: tetrahedron, object_pose: POSE, effectors: [*ring, *ring], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: vf, type: vertex-face, object: tetrahedron, object_pose: POSE, effectors: [*cup, *plate], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: ee, type: edge-edge, object: tetrahedron, object_pose: POSE, effectors: [*trough, *trough], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: cone-cup, type: vertex-face, object: cone, object_pose: POSE, effectors: [*cup, *plate], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: pyramid-cup-plate, type: vertex-face, object: pyramid, object_pose: POSE, effectors: [*cup, *large_plate], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: ee-long, type: edge-edge, object: tetrahedron, object_pose: POSE, effectors: [*long_trough, *long_trough], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: rock-ee, type: edge-edge, object: rock, object_pose: POSE, effectors: [*long_trough, *long_trough], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
  - {{name: spindle-cups, type: vertex-vertex, object: spindle, object_pose: POSE, effectors: [*cup, *cup], separation: {{above_contact: [0, 0.05], step: 0.01}}}}
"""
MOVED = "{position: [0.3, -0.2, 0.5], rpy: [30, -50, 110]}"


def cages(write_config, pose="{position: [0, 0, 0]}"):
    return {c.name: c for c in load_config(write_config(CAGES.replace("POSE", pose))).cages}


#: Validity-check budgets of the queries expected to find no escape: about what one second of planning gave each
#: planner on these cages (KPIECE1 makes far fewer checks per second here). The time limit only caps a slow machine.
CAGED_CHECKS = {"RRT": 50_000, "RRTConnect": 100_000, "KPIECE1": 5_000}


def caged_settings(planner, seed):
    return QuerySettings(planner=planner, time_limit=30.0, max_checks=CAGED_CHECKS[planner], seed=seed)


def test_effectors_touch_their_elements_at_contact_separation_for_any_pose(write_config):
    still, moved = cages(write_config), cages(write_config, MOVED)
    for name, cage in moved.items():
        family = cage.family
        assert family.contact_separation == pytest.approx(still[name].family.contact_separation, abs=1e-6)
        assert cage.separation.values[0] == pytest.approx(family.contact_separation)
        scene = family.scene(family.contact_separation)
        position, quat = scene.object.pose[:3, 3], matrix_to_quat(scene.object.pose[:3, :3])
        for body in scene.effectors:
            # touching: the object eroded by 1 um clears the effector, by less than 3 um
            alone = Scene(scene.object, (body,), (), scene.separation)
            clearance = CollisionWorld(alone, contact=1e-6).clearance(position, quat)
            assert 0.0 < clearance < 3e-6, (name, body.name, clearance)
        # 2 mm further apart (1 mm back-off each, along axes inclined to the faces), nothing touches
        apart = family.scene(family.contact_separation + 0.002)
        assert CollisionWorld(apart).clearance(position, quat) > 1e-4


def test_cup_on_cone_apex_is_caged_at_contact_and_escapes_above(write_config):
    cage = cages(write_config)["cone-cup"]
    contact = cage.family.contact_separation
    assert contact == pytest.approx(0.1, abs=1e-6)  # the cup sits on the apex: the pair's length
    for planner in ("RRT", "RRTConnect"):
        # the start lies in a thin slab: half of the budget goes to the planar planner, which checks slowly
        settings = QuerySettings(planner=planner, time_limit=30.0, max_checks=40_000, seed=4)
        result = run_query(cage.family.scene(contact), settings)
        assert result.verdict is Verdict.NO_ESCAPE_FOUND
    above = run_query(
        cage.family.scene(contact + 0.05), QuerySettings(planner="RRT", time_limit=30.0, max_checks=15_000, seed=4)
    )
    assert above.verdict is Verdict.ESCAPED  # escape_min > contact_separation


def test_no_escape_below_the_analytic_cup_bound(write_config):
    family = cages(write_config, MOVED)["spindle-cups"].family
    bound = family.analytic["analytic_caged_max"]
    assert family.contact_separation == pytest.approx(0.14, abs=1e-6)
    assert bound == pytest.approx(cup_pair_caged_max(0.14, 0.03, 0.03), abs=1e-9)
    for planner in ("RRT", "RRTConnect", "KPIECE1"):
        result = run_query(family.scene(bound - 0.002), caged_settings(planner, seed=5))
        assert result.verdict is Verdict.NO_ESCAPE_FOUND, planner


def test_cup_plate_bound_formula():
    # s < rho + min(h, r), valid once h > 2 rho
    assert cup_plate_caged_max(0.065, 0.06, 0.03) == pytest.approx(0.09)
    assert cup_plate_caged_max(0.065, 0.08, 0.03) == pytest.approx(0.095)
    assert cup_plate_caged_max(0.05, 0.06, 0.03) is None


def test_no_escape_below_the_analytic_cup_plate_bound(write_config):
    family = cages(write_config, MOVED)["pyramid-cup-plate"].family
    bound = family.analytic["analytic_caged_max"]
    assert bound == pytest.approx(0.03 + 0.06, abs=1e-6)  # rho + the base's inradius (< its 65 mm height)
    assert family.contact_separation < bound
    for planner in ("RRT", "RRTConnect", "KPIECE1"):
        result = run_query(family.scene(bound - 0.002), caged_settings(planner, seed=6))
        assert result.verdict is Verdict.NO_ESCAPE_FOUND, planner


TROUGH_RADIUS = 0.025


def relaxed_mouth_separations(length, cos_angle, segments, troughs, rotations):
    """Brute force over object orientations: the separation each needs for an end of segment 1 at A's mouth.

    Object frame: c1 at the origin, u1 = x, n = z, c2 = h n, u2 in the xy-plane
    at the pair's angle. Only the vertical constraints of the bound's
    derivation are imposed: each segment rises by at most its trough's radius.
    """
    u1 = np.array([1.0, 0.0, 0.0])
    u2 = np.array([cos_angle, np.sqrt(1.0 - cos_angle**2), 0.0])
    needed = []
    for rotation in rotations:
        ends_1 = np.array([t * (rotation @ u1) for t in segments[0]])
        ends_2 = np.array([length * rotation[:, 2] + t * (rotation @ u2) for t in segments[1]])
        z1, z2 = ends_1[:, 2], ends_2[:, 2]
        if np.ptp(z1) > troughs[0].radius or np.ptp(z2) > troughs[1].radius or rotation[2, 2] <= 0:
            continue
        lift = troughs[0].radius - z1.max()  # the higher end of segment 1 at A's mouth
        needed.append(lift + z2.max())  # segment 2 below B's bottom line
    return np.array(needed)


def test_edge_edge_mouth_bound_is_the_minimum_over_orientations():
    from scipy.spatial.transform import Rotation

    length, cos_angle = 0.06, 0.5
    segments = ((-0.04, 0.07), (-0.05, 0.03))
    troughs = (Trough(TROUGH_RADIUS, 0.4), Trough(0.02, 0.4))
    bound_a, _ = mouth_bounds(length, cos_angle, segments, troughs)
    rotations = Rotation.from_rotvec(np.random.default_rng(3).normal(scale=0.25, size=(40000, 3))).as_matrix()
    needed = relaxed_mouth_separations(length, cos_angle, segments, troughs, rotations)
    assert len(needed) > 5000
    assert needed.min() >= bound_a - 1e-12  # no orientation beats the closed form
    assert needed.min() < bound_a + 1e-3  # and the closed form is attained, not just a lower bound


def test_edge_edge_bound_of_the_regular_tetrahedron():
    # Both mouths: R + h sqrt(1 - (R/a)^2) - R/2, with the edge tilted until it rises by R.
    a, h = 0.1, 0.1 / np.sqrt(2)
    expected = TROUGH_RADIUS / 2 + h * np.sqrt(1 - (TROUGH_RADIUS / a) ** 2)
    spans = (EdgeSpan(a / 2, a / 2), EdgeSpan(a / 2, a / 2))
    long_troughs = (Trough(TROUGH_RADIUS, 0.3), Trough(TROUGH_RADIUS, 0.3))
    assert trough_pair_caged_max(h, 0.0, spans, long_troughs) == pytest.approx(expected, abs=1e-12)
    # In 150 mm troughs an edge end can reach an open end while the object is held: no bound.
    short_troughs = (Trough(TROUGH_RADIUS, 0.15), Trough(TROUGH_RADIUS, 0.15))
    assert trough_pair_caged_max(h, 0.0, spans, short_troughs) is None
    assert trough_pair_caged_max(h, 1.0, spans, long_troughs) is None  # parallel edges roll


def test_edge_edge_builder_reports_the_bound_only_where_it_holds(write_config):
    moved = cages(write_config, MOVED)
    a, h = 0.1, 0.1 / np.sqrt(2)
    expected = TROUGH_RADIUS / 2 + h * np.sqrt(1 - (TROUGH_RADIUS / a) ** 2)
    assert moved["ee-long"].family.analytic["analytic_caged_max"] == pytest.approx(expected, abs=1e-6)
    assert "analytic_caged_max" not in moved["ee"].family.analytic  # 150 mm troughs
    assert "analytic_caged_max" not in moved["rock-ee"].family.analytic  # its hull edge bridges a concavity


def lift_and_slide(family, separation, trough_radius):
    """The escape the edge-edge bound leaves room for: lift edge 1 over A's rim, slide along edge 2, out of B's end."""
    scene = family.scene(separation)
    start = scene.object.pose[:3, 3]
    up, along = family.contact_frames[0][:3, 2], family.contact_frames[1][:3, 0]
    lift = 0.5 * trough_radius  # midway between the rim (R - back_off) and B's bottom (back_off)
    quat = matrix_to_quat(scene.object.pose[:3, :3])
    points = [start, start + lift * up, start + lift * up + 0.4 * along]
    return scene, np.array([np.concatenate([p, quat]) for p in points])


def test_no_escape_below_the_edge_edge_bound_and_a_lift_escape_above_contact_plus_radius(write_config):
    from cageplan.certify import certify_path

    family = cages(write_config, MOVED)["ee-long"].family
    bound = family.analytic["analytic_caged_max"]
    for planner in ("RRT", "RRTConnect", "KPIECE1"):
        result = run_query(family.scene(bound - 0.002), caged_settings(planner, seed=7))
        assert result.verdict is Verdict.NO_ESCAPE_FOUND, planner
    # The bound is not the threshold: once s > contact + R, lifting edge 1 over its rim frees the object.
    for separation, certified in ((family.contact_separation + TROUGH_RADIUS + 0.003, True), (bound - 0.002, False)):
        scene, path = lift_and_slide(family, separation, TROUGH_RADIUS)
        world = CollisionWorld(scene, contact=1e-6)
        certificate = certify_path(path, world.clearance, scene.object.shape.bounding_center_radius()[1], 1e-7)
        assert certificate.certified is certified, (separation, certificate.reason)
    # the probes find that escape by themselves, although the window for the lift is a third of a planning step
    lifted = run_query(
        family.scene(family.contact_separation + TROUGH_RADIUS + 0.002),
        QuerySettings(planner="RRT", time_limit=30.0, max_checks=10_000, seed=7, probes=True),
    )
    assert lifted.verdict is Verdict.ESCAPED and lifted.found_by is Finder.PROBE, lifted.message
