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


# -- the composite primitives: ellipsoid, tube, cup, dumbbell, bulb ---------------------------------------------------

#: Lengths in mm. Each with its closed-form volume and the half extents of its bounds.
COMPOSITES = {
    "ellipsoid": {"radii": [30.0, 20.0, 10.0]},
    "tube": {"outer_radius": 20.0, "inner_radius": 15.0, "height": 30.0},
    "cup": {"outer_radius": 20.0, "inner_radius": 16.0, "height": 30.0, "bottom": 4.0},
    "dumbbell": {"sphere_radius": 12.0, "bar_radius": 5.0, "bar_length": 30.0},
    "bulb": {"radius": 15.0, "neck_radius": 6.0, "neck_length": 20.0},
}


#: How far the reference's polygonal arcs (4096 segments) lie inside the circles: R (1 - cos(pi / 4096)) < 1e-5 mm.
REFERENCE = 1e-5


def cap(big: float, small: float) -> tuple[float, float]:
    """``(h, V)``: the height and volume of the cap that a cylinder of radius ``small`` cuts from a sphere of ``big``."""
    h = big - np.sqrt(big * big - small * small)
    return h, np.pi * h * h * (3 * big - h) / 3


def closed_form(kind: str, p: dict) -> tuple[float, list]:
    """The exact volume and half extents (x, y, z)."""
    if kind == "ellipsoid":
        return 4 / 3 * np.pi * np.prod(p["radii"]), list(p["radii"])
    if kind == "tube":
        R, r, h = p["outer_radius"], p["inner_radius"], p["height"]
        return np.pi * (R * R - r * r) * h, [R, R, h / 2]
    if kind == "cup":
        R, r, h, b = p["outer_radius"], p["inner_radius"], p["height"], p["bottom"]
        return np.pi * (R * R * h - r * r * (h - b)), [R, R, h / 2]
    if kind == "dumbbell":  # two spheres, the bar between them outside them, less the two caps inside the bar
        R, r, gap = p["sphere_radius"], p["bar_radius"], p["bar_length"]
        h, v = cap(R, r)
        return 8 / 3 * np.pi * R**3 + np.pi * r * r * (gap + 2 * h) - 2 * v, [R, R, 2 * R + gap / 2]
    R, r, neck = p["radius"], p["neck_radius"], p["neck_length"]  # bulb
    h, v = cap(R, r)
    return 4 / 3 * np.pi * R**3 + np.pi * r * r * (neck + h) - v, [R, R, R + neck / 2]


def meridian(kind: str, p: dict):
    """The exact solid's section by the plane y = 0 (x across the axis, z along it), arcs within ``REFERENCE``."""
    import shapely
    from shapely.geometry import Point, box

    def disc(z, radius):
        return Point(0.0, z).buffer(radius, quad_segs=1024)

    if kind == "tube":
        R, r, h = p["outer_radius"], p["inner_radius"], p["height"]
        return box(-R, -h / 2, R, h / 2).difference(box(-r, -h, r, h))
    if kind == "cup":
        R, r, h, b = p["outer_radius"], p["inner_radius"], p["height"], p["bottom"]
        return box(-R, -h / 2, R, h / 2).difference(box(-r, -h / 2 + b, r, h))
    if kind == "dumbbell":
        R, r, c = p["sphere_radius"], p["bar_radius"], p["sphere_radius"] + p["bar_length"] / 2
        return shapely.union_all([disc(-c, R), disc(c, R), box(-r, -c, r, c)])
    R, r, neck = p["radius"], p["neck_radius"], p["neck_length"]  # bulb
    return disc(-neck / 2, R).union(box(-r, -neck / 2, r, R + neck / 2))


def signed_distance(kind: str, p: dict, points: np.ndarray) -> np.ndarray:
    """Lower bounds of ``|distance|`` to the exact surface, negative inside.

    A solid of revolution: the distance in the meridian plane through the point (the nearest surface point of a
    body of revolution lies in it). The ellipsoid: on the scaled surface ``k E`` a point is at least
    ``|k - 1| a_min`` from ``E``'s surface (``E`` convex, its support at least ``a_min``).
    """
    import shapely

    if kind == "ellipsoid":
        k = np.linalg.norm(points / np.asarray(p["radii"]), axis=1)
        return (k - 1.0) * min(p["radii"])
    section = meridian(kind, p)
    rho = np.linalg.norm(points[:, :2], axis=1)
    distance = shapely.distance(section.boundary, shapely.points(rho, points[:, 2]))
    return np.where(shapely.contains_xy(section, rho, points[:, 2]), -distance, distance)


@pytest.mark.parametrize("kind", list(COMPOSITES))
def test_composite_volume_and_extents_against_closed_forms(kind):
    shape = Shape.primitive(kind, **COMPOSITES[kind])
    mesh = shape.to_trimesh()
    volume, half = closed_form(kind, COMPOSITES[kind])
    assert mesh.is_watertight and mesh.is_winding_consistent
    # the mesh lies inside the exact solid (never helping a cage), and misses at most 1 % of it
    assert 0.99 * volume < mesh.volume < volume
    assert mesh.bounds == pytest.approx(np.array([[-v for v in half], half]), abs=1e-9)
    assert shape.bounding_center_radius()[1] == pytest.approx(np.linalg.norm(mesh.vertices, axis=1).max())
    assert np.all(signed_distance(kind, COMPOSITES[kind], mesh.vertices) < REFERENCE)
    # the convex pieces: each convex, all inside the solid, together what the mesh bounds
    import trimesh

    pieces = [trimesh.Trimesh(piece.vertices, piece.faces, process=False) for piece in shape.pieces]
    assert all(piece.volume == pytest.approx(piece.convex_hull.volume, rel=1e-9) for piece in pieces)
    assert all(np.all(signed_distance(kind, COMPOSITES[kind], piece.vertices) < REFERENCE) for piece in pieces)
    if kind in ("ellipsoid", "tube", "cup"):  # pieces that do not overlap: their volumes add up to the mesh's
        assert sum(piece.volume for piece in pieces) == pytest.approx(mesh.volume, rel=1e-9)


@pytest.mark.parametrize("kind", list(COMPOSITES))
def test_composite_fcl_solids_agree_with_point_membership(kind):
    import fcl

    from cageplan.world import fcl_geometries, fcl_transform

    shape = Shape.primitive(kind, **COMPOSITES[kind])
    solid = Shape(kind="convex", pieces=shape.pieces)  # the pieces as FCL sees a convex decomposition
    pieces = [fcl.CollisionObject(g, fcl.Transform()) for g in fcl_geometries(solid)]
    surface = [fcl.CollisionObject(g, fcl.Transform()) for g in fcl_geometries(shape)]
    _, half = closed_form(kind, COMPOSITES[kind])
    rng = np.random.default_rng(7)
    points = rng.uniform(-1.1, 1.1, size=(1500, 3)) * np.asarray(half)
    depth = signed_distance(kind, COMPOSITES[kind], points)
    probe_radius = 0.01
    tessellation = max(half) * (1.0 - np.cos(np.pi / 48)) + probe_radius  # how far inside the faces may lie

    def hits(objects, point) -> bool:
        probe = fcl.CollisionObject(fcl.Sphere(probe_radius), fcl_transform(pose_matrix(point)))
        return any(fcl.collide(probe, o, fcl.CollisionRequest(), fcl.CollisionResult()) for o in objects)

    inside, outside = depth < -tessellation, depth > probe_radius
    assert inside.sum() > 150 and outside.sum() > 150 and (inside | outside).mean() > 0.95
    assert all(hits(pieces, x) for x in points[inside])
    assert not any(hits(pieces, x) for x in points[outside])
    # FCL's surface (BVH) view: nothing outside touches it, and points on the surface do
    assert not any(hits(surface, x) for x in points[outside])
    assert all(hits(surface, x) for x in shape.to_trimesh().vertices[::7])


def test_a_ball_on_the_tube_axis_has_the_exact_clearance_to_its_inner_wall():
    # the inner wall is the polygon circumscribed about the circle: its faces touch the exact wall
    tube = Body("tube", Shape.primitive("tube", outer_radius=20.0, inner_radius=15.0, height=30.0), np.eye(4))
    ball = Body("ball", Shape.primitive("sphere", radius=10.0), pose_matrix([0.0, 0.0, 5.0]))
    world = CollisionWorld(Scene(ball, (tube,), (), 0.0), contact=0.01, margin=0.005)
    assert world.clearance([0.0, 0.0, 5.0], IDENTITY) == pytest.approx(15.0 - 10.0 + 0.01, abs=1e-6)
    assert world.colliding([4.0, 0.0, 5.0], IDENTITY) == [] and world.colliding([5.1, 0.0, 5.0], IDENTITY) == ["tube"]


def junctions(kind: str) -> list:
    """``(ρ, z)`` of the circles where two parts of a composite meet at a concave edge."""
    p = COMPOSITES[kind]
    if kind == "cup":
        return [(p["inner_radius"], -p["height"] / 2 + p["bottom"])]
    if kind == "dumbbell":
        R, r = p["sphere_radius"], p["bar_radius"]
        z = R + p["bar_length"] / 2 - np.sqrt(R * R - r * r)
        return [(r, -z), (r, z)]
    if kind == "bulb":
        return [(p["neck_radius"], -p["neck_length"] / 2 + np.sqrt(p["radius"] ** 2 - p["neck_radius"] ** 2))]
    return []


@pytest.mark.parametrize(
    "kind, erode, expected",
    [
        ("tube", 0.5, {"outer_radius": 19.5, "inner_radius": 15.5, "height": 29.0}),
        ("cup", 0.5, {"outer_radius": 19.5, "inner_radius": 16.5, "height": 29.0, "bottom": 3.0}),
        ("dumbbell", 0.5, {"sphere_radius": 11.5, "bar_radius": 4.5, "bar_length": 31.0}),
        ("bulb", 0.5, {"radius": 14.5, "neck_radius": 5.5, "neck_length": 20.0}),
        ("ellipsoid", 0.5, {"radii": (29.5, 19.5, 9.5)}),
    ],
)
def test_composite_offsets_keep_the_kind_and_move_every_surface(kind, erode, expected):
    shape = Shape.primitive(kind, **COMPOSITES[kind])
    eroded = shape.offset(-erode)
    assert eroded.kind == kind
    assert {k: np.ravel(v).tolist() for k, v in eroded.params} == {
        k: pytest.approx(np.ravel(v)) for k, v in expected.items()
    }
    # every exact surface point moved inward by the erosion stays in the eroded solid (up to its tessellation)
    grown = shape.offset(erode)
    _, half = closed_form(kind, COMPOSITES[kind])
    rng = np.random.default_rng(11)
    points = rng.uniform(-1.2, 1.2, size=(4000, 3)) * np.asarray(half)
    depth = signed_distance(kind, COMPOSITES[kind], points)
    tessellation = (max(half) + erode) * (1.0 - np.cos(np.pi / 48))
    deep = depth < -(erode + tessellation + 1e-6)
    # the sharp edge kept where two parts meet: the exact erosion's fillet there is within sqrt(2) erode of the edge
    rho = np.linalg.norm(points[:, :2], axis=1)
    fillets = [np.hypot(rho - a, points[:, 2] - b) < np.sqrt(2.0) * erode + 1e-6 for a, b in junctions(kind)]
    deep &= ~np.any(fillets, axis=0)
    assert deep.sum() > 100 and np.all(signed_distance(kind, dict(eroded.params), points[deep]) < 0)
    # ... and nothing within the erosion of the surface is left: a solid of revolution erodes exactly, but for
    # where two parts meet (there the sharp edge is kept, inside the exact erosion's fillet); an ellipsoid's
    # erosion is a superset, inside the ellipsoid
    shallow = depth > (0.0 if kind == "ellipsoid" else -erode + 1e-6)
    assert np.all(signed_distance(kind, dict(eroded.params), points[shallow]) > 0)
    near = depth < erode - tessellation - 1e-6  # within the grown offset, clear of its tessellation
    assert np.all(signed_distance(kind, dict(grown.params), points[near]) < 0)


def test_composite_thinnest_features():
    thinnest = {kind: Shape.primitive(kind, **p).thinnest_feature() for kind, p in COMPOSITES.items()}
    assert thinnest == pytest.approx({"ellipsoid": 20.0, "tube": 5.0, "cup": 4.0, "dumbbell": 10.0, "bulb": 12.0})


def test_a_grown_tube_with_no_hole_left_is_a_cylinder_and_shapes_pickle_with_their_pieces():
    import pickle

    tube = Shape.primitive("tube", outer_radius=20.0, inner_radius=1.0, height=30.0)
    assert tube.offset(1.5).kind == "cylinder" and dict(tube.offset(1.5).params) == {"radius": 21.5, "height": 33.0}
    again = pickle.loads(pickle.dumps(tube))
    assert again.kind == "tube" and len(again.pieces) == 48
    assert np.array_equal(again.pieces[5].vertices, tube.pieces[5].vertices)


def test_inconsistent_composite_parameters_are_named(write_config):
    from cageplan.config import load_config
    from cageplan.errors import ConfigError

    text = """
units: mm
objects:
  pipe: {primitive: {type: tube, outer_radius: 10, inner_radius: 12, height: 30}}
  mug: {primitive: {type: cup, outer_radius: 10, inner_radius: 8, height: 30, bottom: 30}}
  bell: {primitive: {type: dumbbell, sphere_radius: 5, bar_radius: 5, bar_length: 20}}
  lamp: {primitive: {type: bulb, radius: 5, neck_radius: 6, neck_length: 20}}
  thin: {primitive: {type: tube, outer_radius: 10, inner_radius: 9.99, height: 30}}
  egg: {primitive: {type: ellipsoid, radii: [3, 2]}}
  ring: {primitive: {type: torus, major_radius: 3, minor_radius: 4}}
cages:
  - name: c
    type: custom
    object: pipe
    effectors: [{name: pin, primitive: {type: sphere, radius: 1}, pose: {position: [50, 0, 0]}, direction: [1, 0, 0]}]
    separation: {values: [1]}
"""
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [
        "objects.pipe.primitive.inner_radius: must be < outer_radius (10), got 12",
        "objects.mug.primitive.bottom: must be < height (30), got 30",
        "objects.bell.primitive.bar_radius: must be < sphere_radius (5), got 5",
        "objects.lamp.primitive.neck_radius: must be < radius (5), got 6",
        "objects.thin.primitive: tube: inner_radius must be < outer_radius * cos(pi / 48) (9.97859) so that the "
        "tessellated inner wall stays inside the outer one, got 9.99",
        "objects.egg.primitive.radii: must be a list of 3 numbers, got [3, 2]",
        "objects.ring.primitive.minor_radius: must be < major_radius (3), got 4",
    ]
