"""Mesh symmetry groups (cageplan.proof.mesh_symmetry): known groups, the grid over them, and sound inner spheres."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from conftest import REPO
from test_proof import cells_at, locate

from cageplan.errors import GeometryError
from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import random_quaternions
from cageplan.proof.cells import RotationGrid, RotationKind, quat_matrices, quat_multiply, rotation_grid_for
from cageplan.proof.flood import RotationTable
from cageplan.proof.mesh_symmetry import (
    SYMMETRY_TOLERANCE,
    exact_group,
    mesh_rotation_group,
    object_rotation_grid,
    symmetric_spheres,
)
from cageplan.proof.spheres import InnerSpheres, TriangleIndex, _mesh_distances, inner_spheres
from cageplan.scene import centred_object

OBJECTS = REPO / "objects"


def centred(name: str) -> Shape:
    """An object of objects/ in the centred frame the proof sees (scene.centred_object)."""
    return centred_object("object", Shape.from_mesh(trimesh.load(OBJECTS / name)), np.eye(4)).shape


def same_rotations(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two sets of unit quaternions hold the same rotations (``q ~ -q``)."""
    return len(a) == len(b) and (np.abs(a @ b.T).max(axis=1) > 1 - 1e-12).all()


def assert_group(group: np.ndarray) -> None:
    assert group[0] == pytest.approx([1.0, 0.0, 0.0, 0.0], abs=1e-15)
    assert np.linalg.norm(group, axis=1) == pytest.approx(np.ones(len(group)), abs=1e-15)
    products = quat_multiply(group[:, None, :], group[None, :, :]).reshape(-1, 4)
    # exact to rounding: the grid's domain test has a margin of 1e-9 only
    assert np.abs(products @ group.T).max(axis=1) == pytest.approx(np.ones(len(products)), abs=1e-13)
    assert (np.abs(group @ group.T)[~np.eye(len(group), dtype=bool)] < 1 - 1e-6).all()  # no element twice


def max_gap(mesh, rotation: np.ndarray) -> float:
    """The largest distance from the rotated vertices and centroids to the surface (every triangle measured)."""
    points = np.vstack([mesh.vertices, mesh.triangles.mean(axis=1)]) @ rotation.T
    return float(_mesh_distances(mesh, points)[0].max())


# -- known groups ----------------------------------------------------------------------------------------------------
def test_the_hex_nut_is_d6_about_its_centre_and_c6_about_its_base():
    mesh = centred("hex_nut.stl").to_trimesh()
    group = mesh_rotation_group(mesh)
    assert len(group) == 12
    assert_group(group)
    sixty = np.array([np.cos(np.pi / 6), 0.0, 0.0, np.sin(np.pi / 6)])
    assert np.abs(group @ sixty).max() == pytest.approx(1.0, abs=1e-15)
    about_z = np.abs(group[:, 3]) ** 2 + group[:, 0] ** 2 > 1 - 1e-12
    assert about_z.sum() == 6  # the turns by k 60 degrees ...
    assert np.abs(group[~about_z, 0]).max() < 1e-12 and np.abs(group[~about_z, 3]).max() < 1e-12  # ... and 6 flips
    radius = np.linalg.norm(mesh.vertices, axis=1).max()
    flip = group[~about_z][0]
    for rotation in quat_matrices(np.array([sixty, flip])):  # the generators, measured on every triangle
        assert max_gap(mesh, rotation) <= SYMMETRY_TOLERANCE * radius
    # the STL's own frame has its origin on the nut's base: only the turns about z remain
    raw = mesh_rotation_group(trimesh.load(OBJECTS / "hex_nut.stl"))
    assert len(raw) == 6 and same_rotations(raw, group[about_z])


@pytest.mark.parametrize("extents, order", [([0.03, 0.02, 0.01], 4), ([0.02, 0.02, 0.01], 8), ([0.03] * 3, 24)])
def test_box_meshes_get_the_groups_of_box_primitives(extents, order):
    group = mesh_rotation_group(trimesh.creation.box(extents=extents))
    assert len(group) == order
    assert_group(group)
    primitive = rotation_grid_for(Shape.primitive("box", extents=extents))
    assert primitive.order == order and same_rotations(group, primitive.group)
    assert object_rotation_grid(Shape.from_mesh(trimesh.creation.box(extents=extents))).order == order


@pytest.mark.parametrize(
    "name, order",
    [
        ("bracket.stl", 1),
        ("rock.stl", 1),
        ("cone_like.stl", 1),
        ("tetrahedron.stl", 12),
        ("spindle.stl", 12),  # a hexagonal bipyramid: D6
        ("pyramid.stl", 4),
        ("cone.stl", 32),  # 32 rim vertices, the apex on one side: no half-turns across the axis
        ("gear.stl", 40),  # 20 teeth: D20
    ],
)
def test_objects_get_their_groups(name, order):
    group = mesh_rotation_group(centred(name).to_trimesh())
    assert len(group) == order
    assert_group(group)


def test_the_icosahedron_gets_all_sixty_rotations_and_a_sphere_tessellation_is_not_mistaken_for_more():
    group = mesh_rotation_group(trimesh.creation.icosahedron())
    assert len(group) == 60
    assert_group(group)
    # a subdivided icosahedron pushed onto the sphere keeps exactly the icosahedron's rotations
    assert len(mesh_rotation_group(trimesh.creation.icosphere(subdivisions=2))) == 60


def test_a_perturbation_beyond_the_tolerance_breaks_the_symmetry_and_one_within_it_does_not():
    box = trimesh.creation.box(extents=[0.03, 0.02, 0.01])
    radius = np.linalg.norm(box.vertices, axis=1).max()
    corner = int(np.argmax(box.vertices @ [1.0, 1.0, 1.0]))
    outward = np.ones(3) / np.sqrt(3.0)
    for shift, order in ((3.0, 1), (0.3, 4)):
        moved = box.copy()
        vertices = moved.vertices.copy()
        vertices[corner] += shift * SYMMETRY_TOLERANCE * radius * outward
        moved.vertices = vertices
        assert len(mesh_rotation_group(moved)) == order, shift
    # and an explicit tolerance decides in the same way
    moved = box.copy()
    vertices = moved.vertices.copy()
    vertices[corner] += 1e-6 * outward
    moved.vertices = vertices
    assert len(mesh_rotation_group(moved, tolerance=2e-6)) == 4
    assert len(mesh_rotation_group(moved, tolerance=0.5e-6)) == 1


def test_exact_groups_are_rebuilt_from_approximate_elements():
    rng = np.random.default_rng(3)
    for group in (mesh_rotation_group(trimesh.creation.icosahedron()), object_rotation_grid(centred_nut()).group):
        noisy = group + 1e-7 * rng.standard_normal(group.shape)
        noisy /= np.linalg.norm(noisy, axis=1, keepdims=True)
        rebuilt = exact_group(noisy, 1e-5)
        assert len(rebuilt) == len(group)
        assert np.abs(rebuilt @ noisy.T).max(axis=1) == pytest.approx(np.ones(len(group)), abs=1e-10)
        assert_group(rebuilt)
    assert exact_group(np.array([[1.0, 0, 0, 0], [np.cos(0.1), np.sin(0.1), 0, 0]]), 1e-5) is None  # not a group


def centred_nut() -> Shape:
    return centred("hex_nut.stl")


# -- the rotation grid over a mesh's group ---------------------------------------------------------------------------
def tilted(group: np.ndarray) -> np.ndarray:
    """The group conjugated by a fixed rotation (its axes off the coordinate axes)."""
    q = np.array([0.9, 0.3, -0.2, 0.25])
    q /= np.linalg.norm(q)
    conj = q * np.array([1.0, -1.0, -1.0, -1.0])
    out = quat_multiply(quat_multiply(q[None], group), conj[None])
    return out * np.where(out[:, :1] < 0, -1.0, 1.0)


def nut_grids():
    group = object_rotation_grid(centred_nut()).group
    return [RotationGrid(RotationKind.SO3, group=group), RotationGrid(RotationKind.SO3, group=tilted(group))]


def test_the_nut_grid_keeps_the_w_facet_only_and_the_tilted_one_all_four():
    aligned, turned = nut_grids()
    assert aligned.order == turned.order == 12
    assert aligned.root_facets() == [0] and turned.root_facets() == [0, 1, 2, 3]


@pytest.mark.parametrize("which", [0, 1], ids=["d6", "d6/tilted"])
@pytest.mark.parametrize("level", [2, 3])
def test_every_orientation_maps_into_a_kept_cell_of_the_d6_domain(which, level):
    grid = nut_grids()[which]
    facets, lo, size = cells_at(grid, level)
    full = len(grid.root_facets()) * 8**level
    # the domain is a twelfth of the rotations (a third of the w facet, which the half-turns already quotient out)
    assert len(facets) < (full if level == 2 else full / 2)
    centres, theta = grid.centres(facets, lo, size)
    rng = np.random.default_rng(10 + level)
    for q in random_quaternions(rng, 400):
        cell = locate(grid, facets, lo, size, quat_matrices(q[None])[0])
        assert grid.distance(centres[cell][None], q[None])[0] <= theta[cell] + 1e-12


def boundary_points(grid: RotationGrid, rng, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Pairs ``(p, p g⁻¹)`` of quaternions of the fundamental domain that are one rotation: points on its boundary."""
    group = grid.group
    first, second = [], []
    while len(first) < count:
        g, sign = group[rng.integers(1, len(group))], rng.choice([-1.0, 1.0])
        normal = np.array([1.0, 0.0, 0.0, 0.0]) - sign * g
        x = rng.standard_normal(4)
        x -= (x @ normal) / (normal @ normal) * normal  # on the bisector of 1 and s g: |p_w| = |<p, g>|
        p = x / np.linalg.norm(x)
        if np.abs(p @ group[1:].T).max() > abs(p[0]) + 1e-12:
            continue  # beyond another bisector: not in the domain
        other = quat_multiply(p[None], (g * np.array([1.0, -1.0, -1.0, -1.0]))[None])[0]
        first.append(p)
        second.append(other)
    return np.asarray(first), np.asarray(second)


def holders(grid, facets, lo, size, q: np.ndarray) -> np.ndarray:
    """Every cell whose closure holds the quaternion ``q`` (of the domain) itself."""
    found = []
    for k in grid.root_facets():
        if abs(q[k]) < np.abs(q).max() - 1e-12:
            continue
        p = q if q[k] > 0 else -q
        found.append(np.flatnonzero(grid.contains(facets, lo, size, k, np.delete(p / p[k], k))))
    return np.concatenate(found)


@pytest.mark.parametrize("which", [0, 1], ids=["d6", "d6/tilted"])
def test_cells_touching_across_the_d6_domain_boundary_are_adjacent(which):
    grid = nut_grids()[which]
    facets, lo, size = cells_at(grid, 3)
    table = RotationTable(grid)
    ids = table.add(facets, lo, size)
    rng = np.random.default_rng(20 + which)
    first, second = boundary_points(grid, rng, 300)
    pairs = []
    for p, other in zip(first, second):
        a, b = holders(grid, facets, lo, size, p), holders(grid, facets, lo, size, other)
        assert len(a) and len(b)  # both points are covered: the domain keeps them
        pairs += [(i, j) for i in a for j in b]
    a, b = np.array(pairs).T
    assert table.adjacent(ids[a], ids[b]).all()
    apart = np.linalg.norm(table.centre[ids[a]] - table.centre[ids[b]], axis=1)
    assert (apart > 3 * table.theta[ids[a]]).sum() > 50  # most such pairs are far apart as quaternions


# -- inner spheres inside every image ----------------------------------------------------------------------------------
def assert_inside_every_image(spheres, mesh, group) -> None:
    for rotation in quat_matrices(group):
        back = spheres.centres @ rotation  # g⁻¹ c
        distance, inside = _mesh_distances(mesh, back)
        assert inside.all()
        assert (distance >= spheres.radii - 1e-15).all()


def test_the_nut_spheres_shrunk_for_d6_lie_inside_every_image_and_lose_almost_nothing():
    shape = centred_nut().offset(-1e-5)
    spheres = inner_spheres(shape)
    group = object_rotation_grid(centred_nut()).group
    shrunk = symmetric_spheres(spheres, shape, group)
    assert_inside_every_image(shrunk, shape.to_trimesh(), group)
    assert len(shrunk) == len(spheres)
    radius = np.linalg.norm(shape.to_trimesh().vertices, axis=1).max()
    assert (spheres.radii - shrunk.radii).max() <= SYMMETRY_TOLERANCE * radius
    assert (shrunk.radii <= spheres.radii).all()


def test_spheres_shrunk_for_a_group_that_is_no_symmetry_are_still_inside_every_image():
    shape = centred("bracket.stl")
    spheres = inner_spheres(shape)
    wrong = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])  # the half-turn about z: not the bracket's
    shrunk = symmetric_spheres(spheres, shape, wrong)
    assert_inside_every_image(shrunk, shape.to_trimesh(), wrong)
    assert 0 < len(shrunk) < len(spheres)  # it had to drop some


def test_box_spheres_need_no_cut_for_the_box_group_and_the_identity_changes_nothing():
    shape = Shape.primitive("box", extents=[0.03, 0.02, 0.01])
    spheres = inner_spheres(shape)
    shrunk = symmetric_spheres(spheres, shape, rotation_grid_for(shape).group)
    assert shrunk.radii == pytest.approx(spheres.radii, abs=1e-15)
    assert symmetric_spheres(spheres, shape, np.array([[1.0, 0, 0, 0]])) is spheres


def test_a_group_that_leaves_no_sphere_is_refused():
    shape = Shape.primitive("box", extents=[0.1, 0.01, 0.01])
    off_centre = InnerSpheres(np.array([[0.04, 0.0, 0.0]]), np.array([0.004]))
    quarter_turns = rotation_grid_for(Shape.primitive("box", extents=[0.02, 0.02, 0.01])).group  # about z
    with pytest.raises(GeometryError) as error:
        symmetric_spheres(off_centre, shape, quarter_turns)
    assert str(error.value) == "no inner sphere of 'box' lies inside all 8 images of its symmetry group"


def test_capped_distances_agree_with_measuring_every_triangle():
    mesh = centred_nut().to_trimesh()
    rng = np.random.default_rng(4)
    points = rng.uniform(mesh.bounds[0] - 0.002, mesh.bounds[1] + 0.002, (300, 3))
    exact = _mesh_distances(mesh, points)[0]
    caps = rng.uniform(0.0, 0.004, len(points))
    assert TriangleIndex.of(mesh).distances(points, caps) == pytest.approx(np.minimum(exact, caps), abs=1e-15)
    assert (exact < caps).sum() > 50 and (exact > caps).sum() > 50
