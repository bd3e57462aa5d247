"""Shapes and the FCL world against hand-computed distances."""

import numpy as np
import pytest
from conftest import SCISSORS_SCAN
from scenes import SPHERE_RADIUS, TABLE, parallel_plates

from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix
from cageplan.query import check_start
from cageplan.scene import Body, Scene
from cageplan.world import CollisionWorld

IDENTITY = np.array([1.0, 0, 0, 0])


def sphere_on_table(z: float) -> Scene:
    sphere = Body("ball", Shape.primitive("sphere", radius=SPHERE_RADIUS), pose_matrix([0, 0, z]))
    return Scene(sphere, (), (TABLE,), 0.0)


@pytest.mark.parametrize(
    "kind, params, thinnest",
    [
        ("box", {"extents": [0.03, 0.01, 0.02]}, 0.01),
        ("cylinder", {"radius": 0.01, "height": 0.005}, 0.005),
        ("torus", {"major_radius": 0.04, "minor_radius": 0.008}, 0.016),
        ("sphere", {"radius": 0.02}, 0.04),
    ],
)
def test_thinnest_feature(kind, params, thinnest):
    assert Shape.primitive(kind, **params).thinnest_feature() == pytest.approx(thinnest)


def test_offset_moves_every_face_by_at_least_the_distance():
    cone = Shape.primitive("cone", radius=0.02, height=0.05)
    grown = cone.offset(0.001)
    # a point 1 mm outside the original side/base must be inside the grown cone
    world_cone = Body("c", grown, np.eye(4))
    mesh = world_cone.shape.to_trimesh()
    original = cone.to_trimesh()
    points, _ = original.sample(300, return_index=True)
    normals = original.face_normals[original.nearest.on_surface(points)[2]]
    assert mesh.contains(points + 0.00099 * normals).all()
    eroded = cone.offset(-0.001)
    assert eroded.param("radius") < 0.02 and eroded.param("height") < 0.05


def test_torus_mesh_rests_exactly_and_has_exact_thickness():
    torus = Shape.primitive("torus", major_radius=0.04, minor_radius=0.008).to_trimesh()
    assert torus.bounds[:, 2] == pytest.approx([-0.008, 0.008], abs=1e-12)
    assert torus.is_watertight


def test_clearance_is_the_gap_to_the_table_minus_the_contact_tolerance():
    world = CollisionWorld(sphere_on_table(0.025), contact=1e-5, margin=5e-6)
    assert world.clearance([0, 0, 0.025], IDENTITY) == pytest.approx(0.005 + 1e-5, abs=1e-9)
    assert world.is_free([0, 0, 0.025], IDENTITY)
    assert world.colliding([0, 0, 0.015], IDENTITY) == ["table"]


def test_touching_the_table_is_a_valid_start():
    world = CollisionWorld(sphere_on_table(SPHERE_RADIUS), contact=2e-5, margin=1e-5)
    assert check_start(world, "ball").ok


def test_squeezed_between_two_plates_is_a_valid_start():
    scene = parallel_plates(0.0)  # inner faces exactly one diameter apart
    world = CollisionWorld(scene, contact=2e-5, margin=1e-5)
    assert check_start(world, "sphere").ok


def test_real_penetration_names_the_pair():
    world = CollisionWorld(sphere_on_table(SPHERE_RADIUS - 0.001), contact=2e-5, margin=1e-5)
    start = check_start(world, "ball")
    assert not start.ok
    assert start.pairs == ("table",)
    assert (
        start.message == "object 'ball' penetrates 'table' at the start pose (deeper than the contact tolerance 2e-05)"
    )


def test_mesh_inside_mesh_is_reported_as_enclosure():
    outer = Shape.from_mesh(Shape.primitive("box", extents=[0.1, 0.1, 0.1]).to_trimesh(), source="outer")
    inner = Shape.from_mesh(Shape.primitive("box", extents=[0.02, 0.02, 0.02]).to_trimesh(), source="inner")
    scene = Scene(Body("cube", inner, np.eye(4)), (Body("shell", outer, np.eye(4)),), (), 0.0)
    world = CollisionWorld(scene, contact=1e-5, margin=5e-6)
    assert world.is_free([0, 0, 0], IDENTITY)  # FCL meshes are surfaces: no collision ...
    start = check_start(world, "cube")  # ... but the start is still invalid
    assert not start.ok and start.pairs == ("shell",)
    assert start.message == "object 'cube' is enclosed by 'shell' at the start pose"


def test_real_scissors_scan_resting_on_a_table_is_a_valid_start():
    from cageplan.geometry.meshes import load_mesh
    from cageplan.scene import centred_object

    mesh, report = load_mesh(SCISSORS_SCAN)
    assert report.watertight and report.faces == 15728
    lowest = mesh.bounds[0, 2]
    table = Body("table", Shape.primitive("box", extents=[0.5, 0.5, 0.02]), pose_matrix([0, 0, lowest - 0.01]))
    scissors = centred_object("scissors", Shape.from_mesh(mesh), np.eye(4))
    L = scissors.shape.bounding_center_radius()[1]
    world = CollisionWorld(Scene(scissors, (), (table,), 0.0), contact=1e-3 * L, margin=5e-4 * L)
    assert check_start(world, "scissors").ok
    sunk = Scene(Body("scissors", scissors.shape, scissors.pose @ pose_matrix([0, 0, -0.002])), (), (table,), 0.0)
    start = check_start(CollisionWorld(sunk, contact=1e-3 * L, margin=5e-4 * L), "scissors")
    assert not start.ok and start.pairs == ("table",)


def test_open_and_degenerate_meshes_are_reported(tmp_path):
    import trimesh

    from cageplan.geometry.meshes import load_mesh

    box = trimesh.creation.box(extents=[0.02, 0.02, 0.02])
    vertices = np.vstack([box.vertices, [[0.01, 0.01, 0.01]]])  # a zero-area sliver
    faces = np.vstack([box.faces[1:], [[0, 0, 1]]])  # one face removed, one degenerate added
    trimesh.Trimesh(vertices, faces, process=False).export(tmp_path / "open.stl")
    mesh, report = load_mesh(tmp_path / "open.stl")
    assert not report.watertight
    assert report.faces == 11 and report.degenerate_faces == 1
    assert report.warnings() == [
        "not watertight: containment checks at the start pose are unreliable",
        "1 degenerate faces removed",
    ]
