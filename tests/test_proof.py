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
    assert rotation_grid_for(Shape.from_mesh(trimesh.load(HEX_NUT))).order == 1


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

    classifier = Classifier(spheres, ObstacleField.from_scene(scene))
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
        h = float(np.linalg.norm(half[k]))
        if world.clearance(centre[k], quats[k]) > h + theta[k] * L:  # the free test implies ours
            assert status is CellStatus.FREE
    assert min(counts[CellStatus.BLOCKED], counts[CellStatus.FREE], counts[CellStatus.MIXED]) > 10, counts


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
    above = prove(low_palm_torus(0.024, palm=0.03))  # 1.5 tube diameters: it slips under the tip
    assert above.outcome is ProofOutcome.NOT_PROVEN, above.message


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
    assert result.slack < 0.001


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
