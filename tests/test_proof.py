"""Proven cages (issue #15): inner spheres, rotation grids, distance bounds, the cell test, and proofs of known answers.

Proof budgets are counts of cells, so outcomes do not depend on the machine's load (the time budget only caps a slow
machine). Every proof here takes seconds.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from conftest import REPO
from scenes import (
    SPHERE_PIN_THRESHOLD,
    TORUS_MAJOR,
    TORUS_MINOR,
    closed_box,
    cube_among_pins,
    parallel_plates,
    sphere_four_pins,
    torus_finger,
)

from cageplan.errors import GeometryError
from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix, random_quaternions
from cageplan.proof import ProofOutcome, ProofSettings, central_ball, prove_cage
from cageplan.proof.cells import (
    ROTATION_UNITS,
    RotationGrid,
    RotationKind,
    axis_matrices,
    octahedral_group,
    quat_matrices,
    quat_multiply,
    rotation_grid_for,
)
from cageplan.proof.classify import CellStatus, Classifier, chords
from cageplan.proof.mesh_symmetry import object_rotation_grid
from cageplan.proof.obstacles import ObstacleBound
from cageplan.proof.spheres import depth_function, inner_spheres
from cageplan.query import QuerySettings, Verdict, resolve_tolerances, run_query
from cageplan.scene import Body, Scene
from cageplan.world import CollisionWorld

HEX_NUT = REPO / "objects" / "hex_nut.stl"
#: Generous wall time: the cell budgets decide.
BUDGET_S = 600.0


def prove(scene, max_cells: int = 200_000, **kw):
    return prove_cage(scene, ProofSettings(budget_s=BUDGET_S, max_cells=max_cells, **kw))


def low_palm_torus(tip: float, palm: float = 0.02) -> Scene:
    """The torus under a fingertip with the palm only ``palm`` above the table (4 mm above the ring by default):
    the thin free space keeps the proofs fast."""
    return torus_finger(tip, palm_height=palm)


def sphere_points(count: int) -> np.ndarray:
    """Near-uniform unit vectors (a Fibonacci lattice)."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    phi = np.pi * (1.0 + 5**0.5) * k
    r = np.sqrt(1.0 - z * z)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


# -- inner spheres ----------------------------------------------------------------------------------------------------
PRIMITIVES = [
    Shape.primitive("box", extents=[0.03, 0.02, 0.01]),
    Shape.primitive("box", extents=[0.03, 0.03, 0.03]),
    Shape.primitive("cylinder", radius=0.01, height=0.05),
    Shape.primitive("cone", radius=0.02, height=0.03),
    Shape.primitive("capsule", radius=0.005, height=0.04),
    Shape.primitive("sphere", radius=0.02),
]


@pytest.mark.parametrize("shape", PRIMITIVES, ids=lambda s: s.kind)
def test_inner_spheres_of_primitives_lie_inside_them(shape):
    spheres = inner_spheres(shape)
    depth = depth_function(shape)
    assert len(spheres) >= 1
    boundary = sphere_points(400)
    for c, rho in zip(spheres.centres, spheres.radii):
        assert depth(c[None])[0] >= rho - 1e-12  # the exact depth at the centre bounds the radius
        assert (depth(c + rho * boundary) >= -1e-12).all()  # every point of the ball's surface is inside


def test_the_packing_of_a_box_finds_its_inscribed_spheres():
    cube = inner_spheres(Shape.primitive("box", extents=[0.03, 0.03, 0.03]))
    assert cube.radii.max() == pytest.approx(0.015, abs=1e-9)
    assert np.linalg.norm(cube.centres[np.argmax(cube.radii)]) < 1e-9
    slab = inner_spheres(Shape.primitive("box", extents=[0.03, 0.02, 0.01]))
    assert slab.radii.max() == pytest.approx(0.005, abs=1e-9)


@pytest.mark.parametrize("source", ["torus", "hex_nut"])
def test_inner_spheres_of_meshes_lie_inside_them(source):
    if source == "torus":
        shape = Shape.primitive("torus", major_radius=TORUS_MAJOR, minor_radius=TORUS_MINOR)
    else:
        shape = Shape.from_mesh(trimesh.load(HEX_NUT), source="hex_nut.stl")
    mesh = shape.to_trimesh()
    spheres = inner_spheres(shape)
    assert len(spheres) >= 8
    assert mesh.contains(spheres.centres).all()
    surface, _ = trimesh.sample.sample_surface(mesh, 20_000, seed=3)
    surface = np.concatenate([surface, mesh.vertices])
    distance = np.linalg.norm(surface[:, None, :] - spheres.centres[None], axis=2)
    assert (distance >= spheres.radii[None] - 1e-12).all()


def exact_distance(mesh, points: np.ndarray) -> np.ndarray:
    """Distance from points to a mesh's triangles, every triangle measured."""
    triangles = np.asarray(mesh.triangles)
    nearest = trimesh.triangles.closest_point(
        np.tile(triangles, (len(points), 1, 1)), np.repeat(points, len(triangles), axis=0)
    )
    gaps = np.linalg.norm(nearest - np.repeat(points, len(triangles), axis=0), axis=1)
    return gaps.reshape(len(points), len(triangles)).min(axis=1)


def test_torus_spheres_are_inside_its_mesh_at_every_spin_about_its_axis():
    # an axially symmetric object is modelled by its axis alone: the balls must fit the tessellation turned anyhow
    shape = Shape.primitive("torus", major_radius=TORUS_MAJOR, minor_radius=TORUS_MINOR)
    spheres = inner_spheres(shape)
    assert spheres.radii.min() > TORUS_MINOR * np.cos(np.pi / 32) - 1e-4  # the inscribed mesh costs 0.5 % of r
    mesh = shape.to_trimesh()
    rng = np.random.default_rng(4)
    for angle in rng.uniform(0.0, 2 * np.pi, 5):
        turned = mesh.copy()
        turned.apply_transform(trimesh.transformations.rotation_matrix(angle, [0, 0, 1]))
        assert turned.contains(spheres.centres[:8]).all()
        assert (exact_distance(turned, spheres.centres[:8]) >= spheres.radii[:8] - 1e-12).all()


def test_a_mesh_that_is_not_watertight_is_refused():
    open_box = trimesh.creation.box(extents=[0.02, 0.02, 0.02])
    open_box.update_faces(np.arange(len(open_box.faces)) != 0)
    with pytest.raises(GeometryError) as error:
        inner_spheres(Shape.from_mesh(open_box, source="open.stl"))
    assert str(error.value) == "mesh 'open.stl' is not watertight: inner spheres need a closed surface to be inside of"


def test_an_open_mesh_obstacle_is_left_out_and_an_open_mesh_object_proves_nothing():
    open_box = trimesh.creation.box(extents=[0.5, 0.5, 0.02])
    open_box.update_faces(np.arange(len(open_box.faces)) != 0)
    closed = closed_box(wall=0.001)
    lid = Body("lid", Shape.from_mesh(open_box, source="open.stl"), pose_matrix([0, 0, 0.2]))
    scene = Scene(closed.object, closed.effectors + (lid,), (), 0.0)
    assert prove(scene).outcome is ProofOutcome.PROVEN  # the walls still hold; the open lid is not needed
    hole = trimesh.creation.icosphere(radius=0.02)
    hole.update_faces(np.arange(len(hole.faces)) != 0)
    leaky = Body("ball", Shape.from_mesh(hole, source="leaky.stl"), closed.object.pose)
    result = prove(Scene(leaky, closed.effectors, (), 0.0))
    assert result.outcome is ProofOutcome.NOT_PROVEN
    assert result.message == (
        "not proven: no inner spheres (mesh 'leaky.stl (-2e-05)' is not watertight: "
        "inner spheres need a closed surface to be inside of)"
    )


def test_the_central_ball_of_a_cube_is_its_inscribed_sphere():
    contact = 2e-5
    ball = central_ball(inner_spheres(Shape.primitive("box", extents=[0.03] * 3).offset(-contact)))
    assert ball.radii[0] == pytest.approx(0.015 - contact, abs=1e-9)
    assert not ball.centres.any()


# -- rotation grids ---------------------------------------------------------------------------------------------------
def cells_at(grid: RotationGrid, level: int):
    """Every cell of ``grid`` at a uniform level that the symmetry keeps: (facets, lo, size)."""
    size = ROTATION_UNITS >> level
    steps = np.arange(1 << level) * size
    cube = np.array(np.meshgrid(*[steps] * grid.dims, indexing="ij")).reshape(grid.dims, -1).T
    facets = np.repeat(grid.root_facets(), len(cube))
    lo = np.tile(cube, (len(grid.root_facets()), 1))
    sizes = np.full(len(facets), size)
    keep = grid.in_domain(facets, lo, sizes)
    return facets[keep], lo[keep], sizes[keep]


def locate(grid, facets, lo, size, rotation):
    """Index of a cell holding ``rotation``'s representative."""
    facet, coords = grid.representative(rotation)
    inside = grid.contains(facets, lo, size, facet, coords)
    assert inside.any()
    return int(np.flatnonzero(inside)[0])


@pytest.mark.parametrize(
    "grid",
    [
        RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0.0, 0.0, 0.0]])),
        RotationGrid(RotationKind.SO3, group=octahedral_group()),
        RotationGrid(RotationKind.S2, flip=True),
        RotationGrid(RotationKind.S2, flip=False),
    ],
    ids=["so3", "so3/octahedral", "s2/flip", "s2"],
)
def test_rotation_cells_cover_every_orientation_within_their_radius(grid):
    facets, lo, size = cells_at(grid, 2)
    centres, theta = grid.centres(facets, lo, size)
    rng = np.random.default_rng(5)
    for q in random_quaternions(rng, 300):
        rotation = quat_matrices(q[None])[0]
        cell = locate(grid, facets, lo, size, rotation)
        if grid.kind is RotationKind.SO3:
            assert grid.distance(centres[cell][None], q[None])[0] <= theta[cell] + 1e-12
        else:
            u = rotation[:, 2]
            angle = np.arccos(np.clip(abs(u @ centres[cell]) if grid.flip else u @ centres[cell], -1, 1))
            assert angle <= theta[cell] + 1e-12


def test_a_rotation_cells_radius_is_exact_and_its_children_cover_it():
    grid = RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0.0, 0.0, 0.0]]))
    rng = np.random.default_rng(6)
    facets, lo, size = np.array([2]), np.array([[ROTATION_UNITS // 4, 0, ROTATION_UNITS // 2]]), np.array([1 << 18])
    centre, theta = grid.centres(facets, lo, size)
    coords = -1.0 + 2.0 * (lo + rng.random((2000, 3)) * size[:, None]) / ROTATION_UNITS
    points = grid.facet_points(np.full(2000, 2), coords)
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    angles = grid.distance(np.repeat(centre, 2000, axis=0), points)
    assert angles.max() <= theta[0] + 1e-12
    corner = grid.facet_points(np.array([2]), -1.0 + 2.0 * lo / ROTATION_UNITS)
    assert grid.distance(centre, corner / np.linalg.norm(corner))[0] <= theta[0] + 1e-12
    assert angles.max() > 0.9 * theta[0]  # the radius is not loose: samples come close to it
    parent, child_facets, child_lo, child_size = grid.children(facets, lo, size)
    assert len(parent) == 8 and (child_size == size[0] // 2).all()
    child_centres, child_theta = grid.centres(child_facets, child_lo, child_size)
    for point, c in zip(points[:200], coords[:200]):
        holder = np.flatnonzero(grid.contains(child_facets, child_lo, child_size, 2, c))
        assert len(holder) >= 1
        k = holder[0]
        assert grid.distance(child_centres[k][None], point[None])[0] <= child_theta[k] + 1e-12


def test_the_octahedral_quotient_keeps_one_facet_and_drops_cells_outside_its_domain():
    grid = RotationGrid(RotationKind.SO3, group=octahedral_group())
    assert grid.root_facets() == [0] and grid.order == 24
    facets, lo, size = cells_at(grid, 3)
    assert len(facets) < 512  # level 3 of the w facet has 512 cells; the domain |a|,|b|,|c| <= 0.414 drops many
    rng = np.random.default_rng(8)
    centres, theta = grid.centres(facets, lo, size)
    for q in random_quaternions(rng, 300):
        cell = locate(grid, facets, lo, size, quat_matrices(q[None])[0])
        assert grid.distance(centres[cell][None], q[None])[0] <= theta[cell] + 1e-12  # modulo the 24 rotations


def test_symmetry_groups_are_groups_and_shapes_get_theirs():
    for group in (octahedral_group(),):
        products = quat_multiply(group[:, None, :], group[None, :, :]).reshape(-1, 4)
        closest = np.abs(products @ group.T).max(axis=1)  # each product is ± a member
        assert closest == pytest.approx(np.ones(len(products)))
    kinds = {
        "sphere": (RotationKind.NONE, 1),
        "torus": (RotationKind.S2, 2),
        "cylinder": (RotationKind.S2, 2),
        "capsule": (RotationKind.S2, 2),
        "cone": (RotationKind.S2, 1),
    }
    for shape in PRIMITIVES + [Shape.primitive("torus", major_radius=0.04, minor_radius=0.008)]:
        grid = rotation_grid_for(shape)
        if shape.kind in kinds:
            assert (grid.kind, grid.order) == kinds[shape.kind]
    assert rotation_grid_for(Shape.primitive("box", extents=[0.03, 0.03, 0.03])).order == 24
    assert rotation_grid_for(Shape.primitive("box", extents=[0.03, 0.02, 0.01])).order == 4
    assert rotation_grid_for(Shape.primitive("box", extents=[0.02, 0.02, 0.01])).order == 8
    # a mesh gets the rotations that map it onto itself about its frame's origin (tests/test_mesh_symmetry.py):
    # the raw nut file has its origin on the base, so only the six turns about its axis
    assert rotation_grid_for(Shape.from_mesh(trimesh.load(HEX_NUT))).order == 1  # the primitives' rule
    assert object_rotation_grid(Shape.from_mesh(trimesh.load(HEX_NUT))).order == 6


@pytest.mark.parametrize("levels", [(2, 5), (4, 7)])
def test_fast_rotation_adjacency_agrees_with_the_quotient_distance(levels):
    # the fast test (cosines, identity only inside the domain) must never miss a pair the distance joins
    from cageplan.proof.flood import RotationTable

    grid = RotationGrid(RotationKind.SO3, group=octahedral_group())
    rng = np.random.default_rng(levels[0])
    level = rng.integers(*levels, 30_000)
    size = ROTATION_UNITS >> level
    lo = (rng.integers(0, ROTATION_UNITS, (len(size), 3)) // size[:, None]) * size[:, None]
    keep = grid.in_domain(np.zeros(len(size), dtype=np.int64), lo, size)
    table = RotationTable(grid)
    ids = table.add(np.zeros(keep.sum(), dtype=np.int64), lo[keep], size[keep])
    a, b = rng.choice(ids, 300_000), rng.choice(ids, 300_000)
    fast = grid.adjacent(
        table.centre[a], table.theta[a], table.centre[b], table.theta[b], table.inner[a] & table.inner[b]
    )
    slow = grid.distance(table.centre[a], table.centre[b]) <= table.theta[a] + table.theta[b] + 1e-9
    assert (fast == slow).all()
    assert slow.sum() > 1000 and (~slow).sum() > 1000  # both answers occur


def test_cells_on_either_side_of_a_facet_boundary_are_adjacent():
    grid = RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0.0, 0.0, 0.0]]))
    q = np.array([1.0, 1.0, 0.3, -0.2])  # |w| = |x|: on the boundary between the w and x facets
    q /= np.linalg.norm(q)
    facets, lo, size = cells_at(grid, 4)
    coords_w, coords_x = np.delete(q / q[0], 0), np.delete(q / q[1], 1)
    in_w = np.flatnonzero(grid.contains(facets, lo, size, 0, coords_w))[0]
    in_x = np.flatnonzero(grid.contains(facets, lo, size, 1, coords_x))[0]
    centres, theta = grid.centres(facets, lo, size)
    assert facets[in_w] == 0 and facets[in_x] == 1
    assert grid.adjacent(centres[[in_w]], theta[[in_w]], centres[[in_x]], theta[[in_x]])[0]


def test_axis_rotations_take_z_to_the_direction():
    u = sphere_points(50)
    u = np.concatenate([u, [[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]]])
    m = axis_matrices(u)
    assert np.allclose(m[:, :, 2], u)
    assert np.allclose(np.einsum("nij,nkj->nik", m, m), np.eye(3))


# -- distance bounds ----------------------------------------------------------------------------------------------------
def solid_distance(kind, params, local):
    """Exact distance from local points to a solid primitive."""
    if kind == "box":
        return np.linalg.norm(np.maximum(np.abs(local) - 0.5 * np.asarray(params["extents"]), 0.0), axis=1)
    if kind == "sphere":
        return np.maximum(np.linalg.norm(local, axis=1) - params["radius"], 0.0)
    rho = np.hypot(local[:, 0], local[:, 1])
    gap = np.maximum(np.abs(local[:, 2]) - 0.5 * params["height"], 0.0)
    if kind == "cylinder":
        return np.hypot(np.maximum(rho - params["radius"], 0.0), gap)
    return np.maximum(np.hypot(rho, gap) - params["radius"], 0.0)  # capsule


OBSTACLES = [
    ("box", {"extents": [0.04, 0.02, 0.01]}),
    ("sphere", {"radius": 0.01}),
    ("cylinder", {"radius": 0.005, "height": 0.06}),
    ("capsule", {"radius": 0.005, "height": 0.03}),
]


@pytest.mark.parametrize("kind, params", OBSTACLES, ids=[k for k, _ in OBSTACLES])
@pytest.mark.parametrize("turned", [False, True], ids=["axis-aligned", "turned"])
def test_distance_bounds_over_boxes_bracket_every_point(kind, params, turned):
    rng = np.random.default_rng(11)
    rotation = quat_matrices(random_quaternions(rng, 1))[0] if turned else np.eye(3)[[1, 2, 0]]
    pose = pose_matrix([0.01, -0.02, 0.03], rotation)
    bound = ObstacleBound.from_body(Body("k", Shape.primitive(kind, **params), pose))
    lower = rng.uniform(-0.05, 0.05, (200, 3)) + pose[:3, 3]
    upper = lower + rng.uniform(0.0, 0.03, (200, 3))
    below, above = bound.bounds(lower, upper)
    samples = lower[:, None, :] + rng.random((200, 300, 3)) * (upper - lower)[:, None, :]
    corners = np.array(np.meshgrid([0, 1], [0, 1], [0, 1], indexing="ij")).reshape(3, -1).T
    samples = np.concatenate([samples, lower[:, None, :] + corners[None] * (upper - lower)[:, None, :]], axis=1)
    exact = solid_distance(kind, params, (samples.reshape(-1, 3) - pose[:3, 3]) @ rotation).reshape(200, -1)
    assert (below <= exact.min(axis=1) + 1e-12).all()
    assert (exact.max(axis=1) <= above + 1e-12).all()
    if not turned:  # exact bounds: the largest distance over a box of a convex solid's is at a corner
        assert above == pytest.approx(exact[:, -8:].max(axis=1), abs=1e-12)


def test_distance_bounds_of_a_mesh_obstacle_bracket_every_point():
    body = Body("ring", Shape.primitive("torus", major_radius=0.02, minor_radius=0.005), pose_matrix([0, 0, 0.01]))
    bound = ObstacleBound.from_body(body)
    mesh = body.shape.to_trimesh().copy()
    mesh.apply_transform(body.pose)
    rng = np.random.default_rng(12)
    lower = rng.uniform(-0.04, 0.04, (40, 3))
    upper = lower + rng.uniform(0.0, 0.02, (40, 3))
    below, above = bound.bounds(lower, upper)
    samples = (lower[:, None, :] + rng.random((40, 12, 3)) * (upper - lower)[:, None, :]).reshape(-1, 3)
    exact = np.where(mesh.contains(samples), 0.0, exact_distance(mesh, samples)).reshape(40, -1)
    assert (below <= exact.min(axis=1) + 1e-12).all()
    assert (exact.max(axis=1) <= above + 1e-12).all()


# -- the cell test against FCL ------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "scene, below, above, tilt",
    [
        (sphere_four_pins(0.033), [-0.03, -0.03, -0.005], [0.03, 0.03, 0.02], 0.0),
        (cube_among_pins(-0.002), [-0.012, -0.012, -0.002], [0.012, 0.012, 0.01], 10.0),
    ],
    ids=["sphere", "cube"],
)
def test_blocked_cells_collide_everywhere_and_clear_cells_are_free(scene, below, above, tilt):
    contact = resolve_tolerances(scene, QuerySettings())["contact_tolerance"]
    world = CollisionWorld(scene, contact=contact)
    shape = scene.object.shape
    spheres = inner_spheres(shape.offset(-contact))
    from cageplan.proof.obstacles import ObstacleField

    field = ObstacleField.from_scene(scene)
    classifier = Classifier(spheres, field)
    grid = rotation_grid_for(shape)
    rng = np.random.default_rng(13)
    n = 400
    start = scene.object.pose[:3, 3]
    half = rng.uniform(0.0002, 0.003, (n, 1)) * np.ones((1, 3))
    centre = start + rng.uniform(below, above, (n, 3))
    lower, upper = centre - half, centre + half
    if grid.kind is RotationKind.NONE:
        quats, theta = np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)), np.zeros(n)
    else:  # a rotation cell of random radius about an orientation within ``tilt`` degrees of the start's
        axis = rng.normal(size=(n, 3))
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        angle = rng.uniform(0.0, np.radians(tilt), n)
        quats = np.column_stack([np.cos(angle / 2), np.sin(angle / 2)[:, None] * axis])
        theta = rng.uniform(0.0, 0.05, n)
    rotations = quat_matrices(quats)
    masks = np.broadcast_to(classifier.full_mask(), (n,) + classifier.full_mask().shape).copy()
    result = classifier.classify(lower, upper, rotations, theta, masks)
    L = scene.object_radius
    counts = {status: 0 for status in CellStatus}
    for k in range(n):
        status = CellStatus(result.status[k])
        counts[status] += 1
        if status is CellStatus.BLOCKED:
            for _ in range(20):  # every pose of a blocked cell collides
                t = rng.uniform(lower[k], upper[k])
                axis = rng.normal(size=3)
                angle = rng.uniform(0, theta[k])
                turn = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis / np.linalg.norm(axis)])
                q = quat_multiply(turn, quats[k])
                assert world.clearance(t, q) <= 0.0
        else:  # no inner sphere reaches deeper into an obstacle than the cell's depth, at any of its poses
            for _ in range(20):
                t = rng.uniform(lower[k], upper[k])
                axis = rng.normal(size=3)
                angle = rng.uniform(0, theta[k])
                turn = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis / np.linalg.norm(axis)])
                points = spheres.centres @ quat_matrices(quat_multiply(turn, quats[k])[None])[0].T + t
                distance = np.min([obstacle.bounds(points, points)[1] for obstacle in field.obstacles], axis=0)
                assert (spheres.radii - distance).max() <= result.depth[k] + 1e-12
        h = float(np.linalg.norm(half[k]))
        if world.clearance(centre[k], quats[k]) > h + theta[k] * L:  # the free test implies ours
            assert status is CellStatus.FREE
    assert min(counts[CellStatus.BLOCKED], counts[CellStatus.FREE], counts[CellStatus.MIXED]) > 10, counts
    assert (result.depth[result.status == CellStatus.MIXED] > 0).all()


def test_chords_bound_the_displacement_of_rotated_points():
    rng = np.random.default_rng(14)
    q0 = random_quaternions(rng, 1)[0]
    for theta in (0.01, 0.3, 1.5, 3.0):
        axis = rng.normal(size=(500, 3))
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        angle = rng.uniform(0, theta, 500)
        turn = np.column_stack([np.cos(angle / 2), np.sin(angle / 2)[:, None] * axis])
        moved = quat_matrices(quat_multiply(turn, q0)) @ np.array([0.0, 0.0, 1.0])
        base = quat_matrices(q0[None])[0] @ np.array([0.0, 0.0, 1.0])
        assert np.linalg.norm(moved - base, axis=1).max() <= chords(np.array([theta]))[0] + 1e-12


# -- proofs of known answers ------------------------------------------------------------------------------------------
def test_the_sphere_among_four_pins_is_proven_at_97_percent_of_its_threshold():
    # pins at s from the centre: the sphere (r 20) passes two pins (r 5) iff s sqrt(2) > 2 (20 + 5), s > 35.36 mm
    for fraction in (0.90, 0.97):
        result = prove(sphere_four_pins(fraction * SPHERE_PIN_THRESHOLD))
        assert result.outcome is ProofOutcome.PROVEN, result.message
        assert (result.rotation, result.symmetry, result.spheres) == ("none", 1, 1)
        assert result.message.startswith("proven (full stage): the start's component (")
        assert result.cells > result.visited > 0 and result.time_s > 0 and result.memory_bytes > 0
    above = prove(sphere_four_pins(SPHERE_PIN_THRESHOLD + 0.002))
    assert above.outcome is ProofOutcome.NOT_PROVEN
    assert above.message == (
        "not proven: a leak to the far region runs through cells no refinement will split "
        "(free, or mixed at the minimum size 0.0002)"
    )


def test_the_torus_under_a_fingertip_is_proven_below_its_tube_diameter_and_not_above():
    result = prove(low_palm_torus(0.004))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert (result.rotation, result.symmetry, result.spheres) == ("s2", 2, 64)  # the axis alone, up to a flip
    assert result.stage == "axial"  # finger, palm and table have cores about the finger's axis
    above = prove(low_palm_torus(0.024, palm=0.03))  # 1.5 tube diameters: it slips under the tip
    assert above.outcome is ProofOutcome.NOT_PROVEN, above.message
    assert above.stage == "full"  # the axial stage was decided unproven, so the full one ran too


def test_the_torus_under_a_palm_80_mm_up_is_proven_at_half_its_tube_diameter_by_the_axial_stage():
    # the palm high above leaves the torus free to tilt: five dimensions of poses, four about the finger's axis
    result = prove(torus_finger(TORUS_MINOR))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert (result.stage, result.rotation, result.symmetry) == ("axial", "s2", 2)
    assert result.message.startswith("proven (axial stage): the start's component (")
    assert result.slack == result.history[-1].motion > 0.0
    without = prove(torus_finger(TORUS_MINOR), max_cells=50_000, axial=False)
    assert without.outcome is ProofOutcome.BUDGET_EXHAUSTED and without.stage == "full"


def test_the_cube_among_pins_is_proven_when_the_gaps_are_narrower_than_its_width():
    # neighbouring pins' surfaces are 30 mm + spare apart; the cube's smallest width is its 30 mm edge
    result = prove(cube_among_pins(-0.001))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert result.stage == "central" and result.rotation == "none"  # its inscribed ball needs no rotation cells
    wider = prove(cube_among_pins(0.003), max_cells=20_000)
    assert wider.outcome is ProofOutcome.BUDGET_EXHAUSTED
    assert wider.message == f"budget exhausted (cells: {BUDGET_S:g} s, 20000 cells)"
    assert (wider.stage, wider.rotation, wider.symmetry) == ("full", "so3", 24)  # the central ball alone leaked


@pytest.mark.parametrize("gap", [0.0, 0.01, 0.03])
def test_two_parallel_plates_are_never_proven(gap):
    assert prove(parallel_plates(gap)).outcome is ProofOutcome.NOT_PROVEN


def test_a_box_of_one_millimetre_walls_is_proven():
    # a coarse planner tunnels through these walls (test_known_answers); the proof's blocked cells do not
    result = prove(closed_box(wall=0.001))
    assert result.outcome is ProofOutcome.PROVEN, result.message
    assert result.min_cell < 0.001  # finer than the wall: the wall's cells can be blocked, not counted free
    # the largest motion within a cell counted free is less than the sphere's radius, which the walls must stop
    assert 0.0 < result.slack < 0.02


def test_a_penetrating_start_is_invalid_and_a_start_in_the_far_region_is_not_proven():
    result = prove(sphere_four_pins(0.02))  # pins at 20 mm cut into the 20 mm sphere
    assert result.outcome is ProofOutcome.INVALID_START
    assert result.message.startswith("object 'sphere' penetrates 'pin1', 'pin2', 'pin3', 'pin4' at the start pose")
    plates = parallel_plates(0.01)
    far = Body("sphere", plates.object.shape, pose_matrix([0.0, 0.5, 0.0]))
    outside = prove(Scene(far, plates.effectors, (), 0.01))
    assert outside.outcome is ProofOutcome.NOT_PROVEN and outside.message == "the start already lies in the far region"


def test_a_proof_is_deterministic():
    first, second = (prove(sphere_four_pins(0.034)) for _ in range(2))
    assert (first.outcome, first.cells, first.visited, first.passes) == (
        second.outcome,
        second.cells,
        second.visited,
        second.passes,
    )


# -- soundness: a proof and a certified escape never meet -----------------------------------------------------------
ABOVE = [
    ("sphere", lambda: sphere_four_pins(SPHERE_PIN_THRESHOLD + 0.002), {}),
    ("torus", lambda: low_palm_torus(0.024, palm=0.03), {}),
    ("torus-palm-80", lambda: torus_finger(2.5 * TORUS_MINOR), {}),  # 1.25 tube diameters, axial stage first
    ("cube", lambda: cube_among_pins(0.003), {"max_cells": 20_000}),
    ("plates", lambda: parallel_plates(0.01), {}),
]


@pytest.mark.parametrize("name, build, budget", ABOVE, ids=[a[0] for a in ABOVE])
def test_no_separation_is_both_proven_and_escaped(name, build, budget):
    scene = build()
    escape = run_query(scene, QuerySettings(planner="RRT", time_limit=30.0, max_checks=20_000, seed=3))
    proof = prove(scene, **budget)
    assert escape.verdict is Verdict.ESCAPED  # the scenes are above their thresholds: the oracle certifies it
    assert not (escape.verdict is Verdict.ESCAPED and proof.proven), f"{name}: proven where an escape is certified"


# -- axial symmetry: cores, the reduced start, adjacency of orbits ----------------------------------------------------
def random_points_in_cylinder(rng, body, count: int) -> np.ndarray:
    """World points uniformly inside a cylinder body."""
    r, h = body.shape.param("radius"), body.shape.param("height")
    angle, radius = rng.uniform(0, 2 * np.pi, count), r * np.sqrt(rng.random(count))
    local = np.column_stack([radius * np.cos(angle), radius * np.sin(angle), rng.uniform(-0.5 * h, 0.5 * h, count)])
    return local @ body.pose[:3, :3].T + body.pose[:3, 3]


TILT = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(0.3), -np.sin(0.3)], [0.0, np.sin(0.3), np.cos(0.3)]])
HAIR = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(1e-7), -np.sin(1e-7)], [0.0, np.sin(1e-7), np.cos(1e-7)]])
ON_ITS_SIDE = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # local x vertical
CORES = [
    # (body, expected core radius and height, or None for no core); the axis is the vertical through the origin
    ("centred-box", "box", {"extents": [0.3, 0.2, 0.01]}, pose_matrix([0, 0, 0.08]), (0.1, 0.01)),
    ("offset-box", "box", {"extents": [0.3, 0.2, 0.01]}, pose_matrix([0.04, -0.03, 0.08]), (0.07, 0.01)),
    ("box-on-its-side", "box", {"extents": [0.02, 0.3, 0.2]}, pose_matrix([0, 0, 0.08], ON_ITS_SIDE), (0.1, 0.02)),
    ("tilted-box", "box", {"extents": [0.3, 0.2, 0.01]}, pose_matrix([0, 0, 0.08], TILT), None),
    ("box-beside", "box", {"extents": [0.03, 0.03, 0.01]}, pose_matrix([0.05, 0, 0]), None),
    ("finger", "cylinder", {"radius": 0.004, "height": 0.07}, pose_matrix([0, 0, 0.045]), "itself"),
    # only exactly: a body a hair off the axis is not symmetric about it
    ("finger-a-hair-off", "cylinder", {"radius": 0.004, "height": 0.07}, pose_matrix([1e-9, 0, 0.045]), (0.004, 0.07)),
    ("finger-a-hair-tilted", "cylinder", {"radius": 0.004, "height": 0.07}, pose_matrix([0, 0, 0.045], HAIR), None),
    ("offset-cylinder", "cylinder", {"radius": 0.01, "height": 0.05}, pose_matrix([0.006, 0, 0]), (0.004, 0.05)),
    ("pin", "cylinder", {"radius": 0.005, "height": 0.06}, pose_matrix([0.03, 0, 0.03]), None),
    ("ring", "torus", {"major_radius": 0.04, "minor_radius": 0.008}, pose_matrix([0, 0, 0.01]), "itself"),
    ("ball", "sphere", {"radius": 0.01}, pose_matrix([0, 0, 0.02]), "itself"),
    ("ball-beside", "sphere", {"radius": 0.01}, pose_matrix([0.001, 0, 0.02]), None),
]


@pytest.mark.parametrize("name, kind, params, pose, expected", CORES, ids=[c[0] for c in CORES])
def test_axial_cores_lie_inside_their_bodies_and_turn_onto_themselves(name, kind, params, pose, expected):
    from cageplan.proof.symmetry import axial_core

    body = Body(name, Shape.primitive(kind, **params), pose)
    core = axial_core(body, np.zeros(3))
    if expected is None:
        assert core is None
        return
    if expected == "itself":
        assert core is body
        return
    assert core.shape.kind == "cylinder" and core.name == f"{name} (axial core)"
    radius, height = core.shape.param("radius"), core.shape.param("height")
    assert (radius, height) == pytest.approx(expected, abs=2e-9)
    assert radius < expected[0]  # never above the analytic core: cut by the rounding margin
    assert np.allclose(core.pose[:2, 3], 0.0) and np.allclose(core.pose[:3, :3], np.eye(3))  # coaxial
    rng = np.random.default_rng(21)
    points = random_points_in_cylinder(rng, core, 2000)
    local = (points - pose[:3, 3]) @ pose[:3, :3]
    assert (solid_distance(kind, params, local) <= 1e-12).all()  # inside the body
    # a point just beyond the core's radius, in the direction where the body is thinnest, leaves the body
    probe = np.array([[0.0, 0.0, core.pose[2, 3]]])
    directions = np.column_stack([np.cos(np.linspace(0, 2 * np.pi, 721)), np.sin(np.linspace(0, 2 * np.pi, 721))])
    beyond = np.repeat(probe, len(directions), axis=0)
    beyond[:, :2] = (radius + 1e-6) * directions
    outside = solid_distance(kind, params, (beyond - pose[:3, 3]) @ pose[:3, :3])
    assert outside.max() > 0.0  # the core is the largest coaxial cylinder of that height


def test_the_axial_reduction_of_the_torus_scene_and_of_pins():
    from cageplan.proof.prove import far_region
    from cageplan.proof.symmetry import axial_reduction

    scene = torus_finger(0.012)
    centre, radius = far_region(scene)
    reduction = axial_reduction(scene, centre, radius)
    assert (reduction.kept, reduction.trimmed, reduction.dropped) == (("finger",), ("palm", "table"), ())
    assert [b.kind for b in reduction.field.obstacles] == ["cylinder", "cylinder", "cylinder"]
    assert np.allclose(reduction.start_position, [centre[0], centre[1], TORUS_MINOR])  # on the axis already
    assert (reduction.centre, reduction.radius) == (pytest.approx(centre), radius)  # the far centre is on it
    # pins beside the axis have no core: a reduction would lose the cage
    assert axial_reduction(sphere_four_pins(0.03), *far_region(sphere_four_pins(0.03))) is None
    # a finger beside the far centre: its own axis, with the far region widened about it to contain the true one
    shifted = Body("finger", scene.effectors[0].shape, pose_matrix([0.01, 0.0, 0.0]) @ scene.effectors[0].pose)
    offset = Scene(scene.object, (shifted, scene.effectors[1]), scene.environment, 0.012)
    c, r = far_region(offset)
    assert c[0] == pytest.approx(0.005)  # the mean of the finger's and the palm's centres
    beside = axial_reduction(offset, c, r)
    assert beside.centre == pytest.approx([0.01, 0.0, c[2]]) and beside.radius == pytest.approx(r - 0.005)
    assert beside.kept == ("finger",) and beside.trimmed == ("palm", "table")
    # a start beside the axis is turned into the half-plane x >= c_x, y = c_y: the same pose, turned about the axis
    moved = Body("ring", scene.object.shape, pose_matrix([0.003, 0.004, TORUS_MINOR], TILT))
    turned = axial_reduction(Scene(moved, scene.effectors, scene.environment, 0.012), centre, radius)
    assert turned.start_position == pytest.approx([centre[0] + 0.005, centre[1], TORUS_MINOR], abs=1e-15)
    angle = np.arctan2(0.004, 0.003)
    back = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    assert np.allclose(back @ turned.start_rotation, TILT)
    assert np.allclose(back @ (turned.start_position - centre) + centre, moved.pose[:3, 3])


def turn_about_z(angle: float) -> np.ndarray:
    return np.array([[np.cos(angle), -np.sin(angle), 0.0], [np.sin(angle), np.cos(angle), 0.0], [0.0, 0.0, 1.0]])


@pytest.mark.parametrize(
    "grid, level",
    [
        (RotationGrid(RotationKind.S2, flip=True), 3),
        (RotationGrid(RotationKind.S2, flip=False), 3),
        (RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0.0, 0.0, 0.0]])), 2),
        (RotationGrid(RotationKind.SO3, group=octahedral_group()), 4),
    ],
    ids=["s2/flip", "s2", "so3", "so3/octahedral"],
)
def test_axial_adjacency_joins_every_pair_some_turn_about_the_axis_joins(grid, level):
    # the closed form of min over the turn must never miss a pair that a dense scan of turns joins
    rng = np.random.default_rng(22)
    axis = np.array([0.0, 0.0, 1.0])
    facets, lo, size = cells_at(grid, level)
    centres, theta = grid.centres(facets, lo, size)
    keys = grid.axial_keys(centres, axis)
    a, b = rng.integers(0, len(facets), 3000), rng.integers(0, len(facets), 3000)
    fast = grid.axial_adjacent(keys[a], theta[a], keys[b], theta[b], axis)
    turns = np.linspace(0.0, 2 * np.pi, 721)
    reach = theta[a] + theta[b]
    best = np.full(len(a), np.inf)
    for phi in turns:
        if grid.kind is RotationKind.S2:
            turned = centres[a] @ turn_about_z(phi).T
            best = np.minimum(best, grid.distance(turned, centres[b]))
        else:
            z = np.array([np.cos(phi / 2), 0.0, 0.0, np.sin(phi / 2)])
            best = np.minimum(best, grid.distance(quat_multiply(z[None], centres[a]), centres[b]))
    slow = best <= reach
    assert (fast | ~slow).all()  # a superset
    step = 2 * np.pi / 720  # the scan's resolution: a turn moves a direction by at most this much
    assert (~fast | (best <= reach + step + 1e-9)).all()  # and no looser than the scan's resolution
    assert slow.sum() > 100 and (~fast).sum() > 100  # both answers occur


@pytest.mark.parametrize(
    "grid",
    [RotationGrid(RotationKind.S2, flip=True), RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0, 0, 0]]))],
    ids=["s2/flip", "so3"],
)
def test_the_facet_test_is_exact_and_finer_than_the_balls(grid):
    rng = np.random.default_rng(23)
    d, n = grid.dims, 3000
    # cells of levels 3 to 6 holding a common point: a vertex of the level-7 grid, often on several cells' boundaries
    vertex = rng.integers(1, 1 << 7, (n, d)) * (ROTATION_UNITS >> 7)
    levels = rng.integers(3, 7, (2, n))
    size_a, size_b = ROTATION_UNITS >> levels[0], ROTATION_UNITS >> levels[1]
    # the cell of each level whose closure holds the vertex: floor, or one below when the vertex is on its low side
    lo_a = (vertex // size_a[:, None] - rng.integers(0, 2, (n, d)) * (vertex % size_a[:, None] == 0)) * size_a[:, None]
    lo_b = (vertex // size_b[:, None] - rng.integers(0, 2, (n, d)) * (vertex % size_b[:, None] == 0)) * size_b[:, None]
    facets, inner = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=bool)
    decided, meet = grid.facet_adjacent(facets, lo_a, size_a, facets, lo_b, size_b, inner)
    assert decided.all() and meet.all()  # cells sharing a point are joined
    ca, ta = grid.centres(facets, lo_a, size_a)
    cb, tb = grid.centres(facets, lo_b, size_b)
    assert grid.adjacent(ca, ta, cb, tb).all()  # as the balls' test joins them
    # random pairs: the exact test joins a subset of what the balls' test joins
    lo_b = np.clip(lo_a + rng.integers(-3, 4, (n, d)) * size_b[:, None], 0, ROTATION_UNITS - size_b[:, None])
    lo_b -= lo_b % size_b[:, None]
    meet = grid.facet_adjacent(facets, lo_a, size_a, facets, lo_b, size_b, inner)[1]
    cb, tb = grid.centres(facets, lo_b, size_b)
    balls = grid.adjacent(ca, ta, cb, tb)
    assert (balls | ~meet).all() and (balls & ~meet).sum() > 50 and meet.sum() > 50
    other = grid.facet_adjacent(facets, lo_a, size_a, facets + 1, lo_b, size_b, inner)[0]
    assert not other.any()  # across facets the balls decide


def random_tree(scene, axial: bool, splits: int, seed: int):
    """A cell tree of ``scene`` with ``splits`` rounds of random splits (classification is not needed to split)."""
    from cageplan.proof.cells import TranslationFrame
    from cageplan.proof.flood import CellTree
    from cageplan.proof.obstacles import ObstacleField
    from cageplan.proof.prove import far_region

    centre, radius = far_region(scene)
    classifier = Classifier(inner_spheres(scene.object.shape, max_spheres=8), ObstacleField.from_scene(scene))
    tree = CellTree(
        TranslationFrame(centre, radius),
        rotation_grid_for(scene.object.shape),
        classifier,
        [centre[0], centre[1], centre[2]],
        np.eye(3),
        axial=axial,
    )
    rng = np.random.default_rng(seed)
    for _ in range(splits):
        leaves = np.flatnonzero(tree.child[: tree.size] < 0)
        leaves = leaves[tree.status[leaves] != CellStatus.EXCLUDED]
        chosen = rng.choice(leaves, min(len(leaves), 40), replace=False)
        tree.axis[chosen] = rng.integers(0, 4, len(chosen))
        tree.split(np.sort(chosen))
        yield tree, rng


def passing(tree, query: int) -> set:
    """Every leaf that passes the adjacency test with ``query``: neighbours can be no more than these."""
    leaves = np.flatnonzero(tree.child[: tree.size] < 0)
    ok = tree.touching(np.full(len(leaves), query), leaves)
    return set(leaves[ok].tolist())


def s2_boundary_points(grid, facet: int, lo: np.ndarray, size: int, step: int) -> np.ndarray:
    """Unnormalised points (exact floats) on the closed boundary of an S2 cell, every ``step`` units."""
    k = np.arange(0, size + 1, step)
    edges = np.concatenate(
        [
            np.column_stack([lo[0] + k, np.full(len(k), lo[1])]),
            np.column_stack([lo[0] + k, np.full(len(k), lo[1] + size)]),
            np.column_stack([np.full(len(k), lo[0]), lo[1] + k]),
            np.column_stack([np.full(len(k), lo[0] + size), lo[1] + k]),
        ]
    )
    return grid.facet_points(np.full(len(edges), facet), -1.0 + 2.0 * edges / ROTATION_UNITS)


def s2_holds(grid, facet: int, lo: np.ndarray, size: int, points: np.ndarray) -> bool:
    """Whether the closed cell holds one of the points (modulo the flip): exact for points on the cube's surface."""
    axis, sign = facet % 3, (1.0 if facet < 3 else -1.0)
    candidates = [points, -points] if grid.flip else [points]
    for p in candidates:
        on = p[:, axis] == sign  # the point lies on this facet's square
        units = (np.delete(p[on], axis, axis=1) * sign + 1.0) * 0.5 * ROTATION_UNITS
        if ((units >= lo) & (units <= lo + size)).all(axis=1).any():
            return True
    return False


def certainly_touching(tree, query: int) -> set:
    """Leaves whose closure certainly meets the query's (orbits' closures, for an axial tree): a brute force over
    every leaf, exact for boxes and for S2 cells (boundary points on the cube), the same facet only for SO3.

    Two closed cells meet iff a boundary point of one lies in the other (if neither boundary meets the other cell,
    one lies inside the other, whose boundary then lies in it), and the cells' intersections have dyadic ends, which
    the boundary points every ``min(size)`` units hit. Modulo a turn about the axis, S2 cells on the axis meet where
    the ranges of their angles from the axis overlap; the ranges over sampled boundary points are inside the true
    ones, so overlapping sampled ranges certainly overlap.
    """
    leaves = np.flatnonzero((tree.child[: tree.size] < 0) & (tree.status[: tree.size] != CellStatus.EXCLUDED))
    leaves = leaves[leaves != query]
    box_q, boxes = tree.box[query], tree.box[leaves]
    near = ((boxes[:, :3] <= box_q[3:]) & (box_q[:3] <= boxes[:, 3:])).all(axis=1)
    table, grid, out = tree.rotations, tree.grid, set()
    rq = tree.rid[query]

    def cell(r):
        return int(table.facet[r]), table.lo[r, : grid.dims], int(table.size[r])

    def angles(r):
        if grid.kind is not RotationKind.S2:
            return None
        f, lo, size = cell(r)
        points = s2_boundary_points(grid, f, lo, size, max(size // 16, 1))
        points = points / np.linalg.norm(points, axis=1, keepdims=True)
        folded = np.abs(points[:, 2]) if grid.flip else points[:, 2]
        alpha = np.arccos(np.clip(folded, -1.0, 1.0))
        return alpha.min(), alpha.max()

    on_axis_q = tree.axial and box_q[0] == tree.axis_units
    range_q = angles(rq) if on_axis_q else None
    for leaf in leaves[near]:
        r = tree.rid[leaf]
        if grid.kind is RotationKind.NONE or r == rq:
            out.add(int(leaf))
            continue
        fq, lq, sq = cell(rq)
        fl, ll, sl = cell(r)
        meet = fq == fl and ((lq <= ll + sl) & (ll <= lq + sq)).all()
        if not meet and grid.kind is RotationKind.S2:
            step = min(sq, sl)
            meet = s2_holds(grid, fl, ll, sl, s2_boundary_points(grid, fq, lq, sq, step)) or s2_holds(
                grid, fq, lq, sq, s2_boundary_points(grid, fl, ll, sl, step)
            )
        if not meet and on_axis_q and tree.box[leaf, 0] == tree.axis_units and range_q is not None:
            lo_l, hi_l = angles(r)
            meet = lo_l <= range_q[1] and range_q[0] <= hi_l
        if meet:
            out.add(int(leaf))
    return out


def check_neighbours(tree, queries) -> None:
    q, n = tree.neighbours(queries)
    for query in queries:
        found = set(n[q == query].tolist())
        assert certainly_touching(tree, query) <= found <= passing(tree, query)


@pytest.mark.parametrize(
    "build, axial",
    [
        (lambda: low_palm_torus(0.004), True),
        (lambda: low_palm_torus(0.004), False),
        (lambda: cube_among_pins(0.0), False),
    ],
    ids=["s2-axial", "s2", "so3"],
)
def test_neighbours_hold_every_touching_leaf_after_splits_from_remembered_lists(build, axial):
    from cageplan.proof import flood

    for round_, (tree, rng) in enumerate(random_tree(build(), axial, 14, seed=24)):
        if round_ % 3:
            continue
        leaves = np.flatnonzero((tree.child[: tree.size] < 0) & (tree.status[: tree.size] != CellStatus.EXCLUDED))
        queries = np.sort(rng.choice(leaves, min(len(leaves), 12), replace=False))
        check_neighbours(tree, queries)  # from the remembered lists of earlier rounds where cells have them
    # the same after the lists are compacted, and after the store is full and everything is forgotten
    leaves = np.flatnonzero((tree.child[: tree.size] < 0) & (tree.status[: tree.size] != CellStatus.EXCLUDED))
    queries = np.sort(rng.choice(leaves, 12, replace=False))  # leaves now (the last round split some)
    tree._compact()
    check_neighbours(tree, queries)
    limit = flood.NEIGHBOUR_STORE_LIMIT
    flood.NEIGHBOUR_STORE_LIMIT = 16
    tree.nb_store = tree.nb_store[: tree.nb_used].copy()  # full: the next lists need room
    try:
        q, n = tree.neighbours(queries)
        assert tree.nb_used == len(n)  # everything else forgotten
        check_neighbours(tree, queries)
    finally:
        flood.NEIGHBOUR_STORE_LIMIT = limit
    if axial:  # the turn about the axis joins cells on it whose rotation cells are apart
        on_axis = leaves[tree.box[leaves, 0] == tree.axis_units]
        assert len(on_axis) > 10
