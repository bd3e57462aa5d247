"""Mesh erosion (cageplan.geometry.erosion): inside the object, faces moved by κδ..δ, resting parts stay valid."""

from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.optimize import minimize

from cageplan.geometry.erosion import EROSION_KAPPA, cone_offset
from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix
from cageplan.query import check_start
from cageplan.scene import Body, Scene
from cageplan.world import CollisionWorld

REPO = Path(__file__).resolve().parents[1]

#: The project's default contact tolerance, as a fraction of the bounding radius L.
CONTACT = 1e-3


# -- generated meshes ----------------------------------------------------------------


def _polygon_fans(vertices, polygons, outward):
    """Triangles fanning each polygon from its first vertex, wound to face ``outward``."""
    faces = []
    for polygon, normal in zip(polygons, outward):
        points = vertices[polygon]
        newell = np.cross(points, np.roll(points, -1, axis=0)).sum(axis=0)
        if newell @ normal < 0:
            polygon = [polygon[0]] + polygon[1:][::-1]
        faces += [[polygon[0], polygon[i], polygon[i + 1]] for i in range(1, len(polygon) - 1)]
    return np.array(faces)


def sliver_fan_box(size=(1.0, 0.6, 0.4), count=12, spacing=1e-9):
    """A box whose bottom is one fan of extremely thin triangles.

    Each bottom edge carries ``count`` extra points crowded towards its ends
    (gaps down to ``spacing``). The bottom polygon is fanned from a corner,
    so the triangles along the two edges at that corner are exactly
    collinear (zero area) and the others are needles; the walls are fanned
    from a top corner through the same points.
    """
    sx, sy, sz = size
    gaps = spacing * np.cumsum(np.geomspace(1, 1e6, count // 2))
    ts = np.sort(np.r_[gaps, 1 - gaps])
    ts = ts[(ts > 0) & (ts < 1)]
    corners = np.array([[0, 0, 0], [sx, 0, 0], [sx, sy, 0], [0, sy, 0]], dtype=float)
    vertices = [*corners, *(corners + [0, 0, sz])]
    edge_points = []
    for k in range(4):
        start, end = corners[k], corners[(k + 1) % 4]
        edge_points.append(list(range(len(vertices), len(vertices) + len(ts))))
        vertices += [start + t * (end - start) for t in ts]
    vertices = np.array(vertices)
    bottom, walls = [], []
    for k in range(4):
        bottom += [k] + edge_points[k]
        walls.append([4 + k, k] + edge_points[k] + [(k + 1) % 4, 4 + (k + 1) % 4])
    wall_normals = [np.cross(corners[(k + 1) % 4] - corners[k], [0, 0, 1.0]) for k in range(4)]
    polygons = [bottom, [4, 5, 6, 7], *walls]
    outward = [np.array([0, 0, -1.0]), np.array([0, 0, 1.0]), *wall_normals]
    return trimesh.Trimesh(vertices, _polygon_fans(vertices, polygons, outward), process=False)


def t_junction_box(fold=-1e-8, where=0.625):
    """A box whose bottom has a T-junction: vertex ``b`` on the diagonal of the square is a
    vertex of the triangles on one side only, and a near-collinear sliver closes the gap.

    ``fold < 0`` puts ``b`` a hair across the diagonal, so the sliver is folded
    (normal +z). trimesh's angle-weighted normal at ``b`` is then (0, 0, +1)
    and the old erosion pushed ``b`` below the bottom face: the real CAD failure.
    """
    v = np.array([[x, y, z] for z in (0, 0.5) for x, y in ((0, 0), (1, 0), (1, 1), (0, 1))], dtype=float)
    b = np.array([where, where, 0.0]) + fold * np.array([-1.0, 1.0, 0.0]) / np.sqrt(2)
    faces = [
        [0, 2, 1], [0, 3, 8], [8, 3, 2], [0, 8, 2],  # bottom: T1, the split side, the sliver
        [4, 5, 6], [4, 6, 7],
        [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7],
    ]  # fmt: skip
    return trimesh.Trimesh(np.vstack([v, b]), np.array(faces), process=False)


def corner_touching_boxes():
    """Two boxes sharing one vertex and nothing else (a non-manifold fan)."""
    a = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    a.apply_translation([0.5, 0.5, 0.5])
    b = a.copy()
    b.apply_translation([1.0, 1.0, 1.0])
    mesh = trimesh.util.concatenate([a, b])
    mesh.merge_vertices()
    return mesh


def edge_sharing_boxes():
    """Two boxes sharing one edge (four faces on that edge: non-manifold)."""
    a = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    a.apply_translation([0.5, 0.5, 0.5])
    b = a.copy()
    b.apply_translation([1.0, 1.0, 0.0])
    mesh = trimesh.util.concatenate([a, b])
    mesh.merge_vertices()
    return mesh


def random_hull(seed):
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(int(rng.integers(8, 40)), 3)) * rng.uniform(0.2, 1.0, 3)
    return trimesh.convex.convex_hull(points)


def sphere(scale):
    return trimesh.creation.icosphere(subdivisions=3, radius=scale)


MESHES = {
    "sliver_fan_box": sliver_fan_box,
    "t_junction_box": t_junction_box,
    "corner_touching_boxes": corner_touching_boxes,
    "edge_sharing_boxes": edge_sharing_boxes,
    "torus": lambda: trimesh.creation.torus(0.04, 0.008, major_sections=64, minor_sections=32),
    "sphere_1e-6": lambda: sphere(1e-6),
    "sphere_1e3": lambda: sphere(1e3),
    **{f"hull_{seed}": (lambda seed=seed: random_hull(seed)) for seed in range(5)},
}


# -- independent checks ----------------------------------------------------------------


def radius(mesh):
    vertices = np.asarray(mesh.vertices)
    center = 0.5 * (vertices.min(axis=0) + vertices.max(axis=0))
    return float(np.linalg.norm(vertices - center, axis=1).max())


def erode(mesh, delta):
    result = cone_offset(mesh.vertices, mesh.faces, -delta)
    return result, trimesh.Trimesh(result.vertices, result.faces, process=False)


def unit_normals(mesh):
    """Face normals from the vertices, and which faces have a well-defined one (not slivers)."""
    tri = np.asarray(mesh.vertices)[np.asarray(mesh.faces)]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    twice_area = np.linalg.norm(cross, axis=1)
    edges = np.linalg.norm(tri - np.roll(tri, -1, axis=1), axis=2)
    # largest angle below 179 degrees: height over the longest edge above ~1e-2 of the shortest
    well_defined = twice_area / edges.max(axis=1) > 1e-2 * edges.min(axis=1)
    return np.divide(cross, twice_area[:, None], out=np.zeros_like(cross), where=twice_area[:, None] > 0), well_defined


def face_depths(mesh, eroded, delta):
    """(m, 3) float: how far each eroded corner lies inside its original face's plane, over δ."""
    normals, well_defined = unit_normals(mesh)
    moved = np.asarray(eroded.vertices)[np.asarray(eroded.faces)] - np.asarray(mesh.vertices)[np.asarray(mesh.faces)]
    return -np.einsum("fk,fjk->fj", normals, moved) / delta, well_defined


def best_cone(inward):
    """max over unit u of min_f inward_f . u, by SLSQP (independent of the module's Wolfe solver)."""
    axis = inward.mean(axis=0)
    axis = axis / np.linalg.norm(axis) if np.linalg.norm(axis) > 1e-12 else np.array([0, 0, 1.0])
    result = minimize(
        lambda x: -x[3],
        np.r_[axis, np.min(inward @ axis)],
        constraints=[
            {"type": "ineq", "fun": lambda x: inward @ x[:3] - x[3]},
            {"type": "eq", "fun": lambda x: x[:3] @ x[:3] - 1.0},
        ],
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    return float(np.min(inward @ (result.x[:3] / np.linalg.norm(result.x[:3]))))


def signed_distance_scaled(mesh, points, length):
    """trimesh signed distance (> 0 inside) computed at unit scale (trimesh's tolerances are absolute)."""
    unit = trimesh.Trimesh(np.asarray(mesh.vertices) / length, mesh.faces, process=False)
    return trimesh.proximity.signed_distance(unit, np.asarray(points) / length) * length


def surface_samples(mesh, count=4000, seed=0):
    points = trimesh.sample.sample_surface(mesh, count, seed=seed)[0]
    return np.vstack([points, mesh.vertices])


def _triangle_distance(a, b):
    import fcl

    objects = []
    for t in (a, b):
        model = fcl.BVHModel()
        model.beginModel(3, 1)
        model.addSubModel(np.array(t, dtype=np.float64), np.array([[0, 1, 2]]))
        model.endModel()
        objects.append(fcl.CollisionObject(model))
    return fcl.distance(*objects, fcl.DistanceRequest(), fcl.DistanceResult())


def assumption_violations(mesh, eroded, delta, levels=12, limit=None):
    """Pairs of faces (f, g) for which assumption (A) of cageplan.geometry.erosion fails.

    (A) asks, at every point q of f within δ of g, with D(q) the interpolated
    displacement: (a) n_g . D(q) < 0, or (b) a plane with q on or inside it,
    q + D(q) strictly inside it and g on or outside it (the planes tried: those
    of f, of g and of the faces at a vertex of f). The conditions are linear
    in q, so they are checked on the corners of pieces of f: f itself, then
    quarters of the pieces near g (up to ``levels`` times) until each piece
    passes (a), (b) or lies farther than δ from g. Faces without a
    well-defined normal are skipped. Stops after ``limit`` violations.
    """
    vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    out_faces = np.asarray(eroded.faces)
    tri = vertices[faces]
    moved = np.asarray(eroded.vertices)[out_faces] - tri
    normals, well_defined = unit_normals(mesh)
    centroid = tri.mean(axis=1)
    reach = np.linalg.norm(tri - centroid[:, None], axis=2).max(axis=1)
    index = np.flatnonzero(well_defined)
    tol = 1e-12 * radius(mesh)

    def separates(h, points, displaced, g):
        """(k,) bool: the plane of face h has points on or inside, displaced points inside, g on or outside."""
        n, x = normals[h], tri[h][:, 0]
        before = np.einsum("kj,kij->ki", n, points - x[:, None])
        after = np.einsum("kj,kij->ki", n, displaced - x[:, None])
        beyond = np.einsum("kj,kij->ki", n, tri[g] - x[:, None])
        return (before <= tol).all(axis=1) & (after < -tol).all(axis=1) & (beyond >= -tol).all(axis=1)

    pairs = []
    for chunk in np.array_split(index, max(1, len(index) // 256)):
        centres = np.linalg.norm(centroid[chunk, None] - centroid[None, index], axis=2)
        gap = centres - reach[chunk, None] - reach[None, index]
        f, g = np.nonzero(gap <= delta)
        f, g = chunk[f], index[g]
        pairs.append(np.stack([f[f != g], g[f != g]], axis=1))
    f, g = np.concatenate(pairs).T
    a = (np.einsum("kj,kij->ki", normals[g], moved[f]) < 0).all(axis=1)
    ok = a | separates(f, tri[f], tri[f] + moved[f], g) | separates(g, tri[f], tri[f] + moved[f], g)

    corner_faces = {}
    for face, corner in zip(np.repeat(np.arange(len(faces)), 3), out_faces.ravel()):
        corner_faces.setdefault(corner, []).append(face)
    # barycentric corners of the four quarters of a triangle
    halves = np.array([
        [[1, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5]],
        [[0.5, 0.5, 0], [0, 1, 0], [0, 0.5, 0.5]],
        [[0.5, 0, 0.5], [0, 0.5, 0.5], [0, 0, 1]],
        [[0.5, 0.5, 0], [0, 0.5, 0.5], [0.5, 0, 0.5]],
    ])  # fmt: skip
    violations = []
    for fi, gi in zip(f[~ok], g[~ok]):
        if limit is not None and len(violations) >= limit:
            break
        planes = np.array(sorted({fi, gi, *(h for v in out_faces[fi] for h in corner_faces[v] if well_defined[h])}))
        stack = [(tri[fi], moved[fi], 0)]
        while stack:
            points, displacement, level = stack.pop()
            if (displacement @ normals[gi] < 0).all():
                continue
            k = len(planes)
            displaced = points + displacement
            if separates(planes, np.repeat(points[None], k, 0), np.repeat(displaced[None], k, 0), np.full(k, gi)).any():
                continue
            if _triangle_distance(points, tri[gi]) > delta:
                continue
            if level == levels:
                violations.append((int(fi), int(gi)))
                break
            stack += [(w @ points, w @ displacement, level + 1) for w in halves]
    return violations


# -- the old method fails on the generated slivers -------------------------------------------


def test_old_vertex_normal_erosion_pushes_the_t_junction_vertex_below_the_bottom():
    mesh = t_junction_box()
    delta = CONTACT * radius(mesh)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume == pytest.approx(0.5)
    np.testing.assert_array_equal(mesh.vertex_normals[8], [0.0, 0.0, 1.0])  # the reported failure
    old = mesh.vertices - delta * mesh.vertex_normals
    assert old[:, 2].min() == pytest.approx(-delta)  # below the bottom face z = 0
    assert signed_distance_scaled(mesh, old[8:9], 1.0)[0] < -0.9 * delta  # outside the object
    result, eroded = erode(mesh, delta)
    assert eroded.vertices[:, 2].min() >= EROSION_KAPPA * delta
    assert result.slivers == 1 and result.unmoved == 0


def test_old_vertex_normal_erosion_leaves_fan_box_vertices_on_the_bottom():
    # the zero-area fan triangles have no normal: trimesh drops them, so the
    # bottom-edge points only see their wall and slide along the table plane
    mesh = sliver_fan_box()
    delta = CONTACT * radius(mesh)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume == pytest.approx(0.24)
    old = mesh.vertices - delta * mesh.vertex_normals
    assert old[:, 2].min() == pytest.approx(0.0, abs=1e-12 * delta)  # touches the table: no margin
    result, eroded = erode(mesh, delta)
    assert eroded.vertices[:, 2].min() >= EROSION_KAPPA * delta
    assert result.slivers == 24 and result.unmoved == 0  # the collinear triangles along two edges


# -- properties on every generated mesh ----------------------------------------------------


@pytest.mark.parametrize("name", sorted(MESHES))
def test_eroded_surface_is_inside_and_within_delta(name):
    mesh = MESHES[name]()
    L = radius(mesh)
    delta = CONTACT * L
    _, eroded = erode(mesh, delta)
    depth = signed_distance_scaled(mesh, surface_samples(eroded), L)
    assert depth.min() >= -1e-12 * L  # inside the object
    # no corner (hence no point of a face) moves farther than δ: the 2δ bias
    moved = eroded.vertices[eroded.faces] - mesh.vertices[mesh.faces]
    assert np.linalg.norm(moved, axis=2).max() <= delta * (1 + 1e-12)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_every_face_moves_inward_by_kappa_delta_to_delta(name):
    mesh = MESHES[name]()
    delta = CONTACT * radius(mesh)
    result, eroded = erode(mesh, delta)
    depth, well_defined = face_depths(mesh, eroded, delta)
    assert depth.max() <= 1 + 1e-9
    assert depth[well_defined].min() >= result.kappa - 1e-9
    assert result.kappa > 0 and result.unmoved == 0


@pytest.mark.parametrize("name", sorted(MESHES))
def test_each_vertex_reaches_the_target_or_its_best_cone(name):
    """κ_v >= min(EROSION_KAPPA, m_v), with m_v the best achievable, found here by SLSQP."""
    mesh = MESHES[name]()
    delta = CONTACT * radius(mesh)
    _, eroded = erode(mesh, delta)
    depth, well_defined = face_depths(mesh, eroded, delta)
    normals, _ = unit_normals(mesh)
    corners = np.asarray(eroded.faces)[well_defined].ravel()  # the split (eroded) vertex of each corner
    faces = np.repeat(np.flatnonzero(well_defined), 3)
    achieved = depth[well_defined].ravel()
    order = np.argsort(corners, kind="stable")
    for group in np.split(order, np.flatnonzero(np.diff(corners[order])) + 1):
        kappa_v = achieved[group].min()
        if kappa_v >= EROSION_KAPPA - 1e-9:
            continue
        assert kappa_v >= best_cone(-normals[faces[group]]) - 1e-7


@pytest.mark.parametrize(
    "name, kappa",
    [
        *((box, 1 / np.sqrt(3)) for box in ("sliver_fan_box", "t_junction_box", "corner_touching_boxes")),
        ("edge_sharing_boxes", 1 / np.sqrt(3)),
        ("torus", 0.99),  # smooth: every cone is narrow
        ("sphere_1e-6", 0.99),
        ("sphere_1e3", 0.99),
    ],
)
def test_faces_move_by_the_cone_of_the_shape(name, kappa):
    """Box corners allow 1/√3 (slivers, fans and non-manifold contacts must not spoil it), smooth meshes ~1."""
    mesh = MESHES[name]()
    delta = CONTACT * radius(mesh)
    _, eroded = erode(mesh, delta)
    depth, well_defined = face_depths(mesh, eroded, delta)
    assert depth[well_defined].min() >= kappa - 1e-7


def test_known_kappas():
    _, eroded = erode(trimesh.creation.box(extents=[1.0, 2.0, 3.0]), 1e-3)
    depth, _ = face_depths(trimesh.creation.box(extents=[1.0, 2.0, 3.0]), eroded, 1e-3)
    assert depth == pytest.approx(1 / np.sqrt(3))  # cube corner
    corners = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    tetra = trimesh.Trimesh(corners, [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    result, eroded = erode(tetra, 1e-3)
    assert face_depths(tetra, eroded, 1e-3)[0] == pytest.approx(1 / 3)
    assert result.kappa == pytest.approx(1 / 3) and result.solved == 4


def test_non_manifold_vertex_is_split_and_each_box_eroded_into_itself():
    mesh = corner_touching_boxes()
    result, eroded = erode(mesh, 1e-3)
    assert len(mesh.vertices) == 15 and result.split == 1
    shared = np.flatnonzero(np.all(mesh.vertices == 1.0, axis=1))[0]
    copies = eroded.vertices[[shared, len(mesh.vertices)]]
    step = 1e-3 / np.sqrt(3)
    assert sorted(copies.sum(axis=1)) == pytest.approx([3 - 3 * step, 3 + 3 * step])


def test_non_manifold_edge_pairs_faces_into_wedges():
    mesh = edge_sharing_boxes()
    result, eroded = erode(mesh, 1e-3)
    assert result.split == 2 and result.unmoved == 0
    assert face_depths(mesh, eroded, 1e-3)[0].min() == pytest.approx(1 / np.sqrt(3))


def test_growth_moves_every_face_outward_by_at_least_delta():
    for name in ("t_junction_box", "torus", "hull_0", "sphere_1e3"):
        mesh = MESHES[name]()
        delta = CONTACT * radius(mesh)
        result = cone_offset(mesh.vertices, mesh.faces, delta)
        grown = trimesh.Trimesh(result.vertices, result.faces, process=False)
        depth, well_defined = face_depths(mesh, grown, delta)
        assert (-depth[well_defined]).min() >= 1 - 1e-9, name
        outside = signed_distance_scaled(mesh, surface_samples(grown, 2000), radius(mesh))
        assert outside.max() <= 1e-12 * radius(mesh), name


def test_erosion_is_linear_in_the_distance():
    mesh = MESHES["hull_3"]()
    small = cone_offset(mesh.vertices, mesh.faces, -1e-4).vertices - mesh.vertices
    large = cone_offset(mesh.vertices, mesh.faces, -1e-3).vertices - mesh.vertices
    np.testing.assert_allclose(large, 10 * small, rtol=1e-9, atol=1e-15)


def test_generated_meshes_satisfy_the_feature_size_assumption():
    """Assumption (A) of cageplan.geometry.erosion holds at δ = 10⁻³ L, so containment is proved for them."""
    for name, make in MESHES.items():
        mesh = make()
        delta = CONTACT * radius(mesh)
        _, eroded = erode(mesh, delta)
        assert assumption_violations(mesh, eroded, delta) == [], name


@pytest.mark.parametrize("fraction, holds", [(0.9, True), (1.5, False)])
def test_a_slab_thinner_than_delta_violates_the_assumption_and_pokes_out(fraction, holds):
    thickness = 1e-2
    slab = trimesh.creation.box(extents=[1.0, 1.0, thickness]).subdivide().subdivide()  # vertices inside faces
    delta = fraction * thickness
    _, eroded = erode(slab, delta)
    assert (assumption_violations(slab, eroded, delta, limit=1) == []) == holds
    depth = signed_distance_scaled(slab, eroded.vertices, 1.0)
    assert (depth.min() >= 0) == holds  # an interior bottom vertex rises by δ, past the top face z = t/2


# -- resting on a table ----------------------------------------------------------------


@pytest.mark.parametrize("lift", [0.0, 0.5])
@pytest.mark.parametrize("name", sorted(MESHES))
def test_resting_mesh_erodes_above_the_table(name, lift):
    """Lowest point on the table top z = 0 (or δ/2 above): the eroded mesh stays κδ above it."""
    mesh = MESHES[name]()
    delta = CONTACT * radius(mesh)
    mesh.apply_translation([0.0, 0.0, lift * delta - mesh.vertices[:, 2].min()])
    result, eroded = erode(mesh, delta)
    assert eroded.vertices[:, 2].min() >= (lift + result.kappa) * delta * (1 - 1e-9)


def resting_world(mesh, lift):
    """The mesh as the object, its lowest point ``lift * δ`` above the top z = 0 of a table under all of it."""
    L = radius(mesh)
    delta = CONTACT * L
    center = 0.5 * (mesh.bounds[0] + mesh.bounds[1])
    table = Body("table", Shape.primitive("box", extents=[4 * L, 4 * L, 0.1 * L]), pose_matrix([0, 0, -0.05 * L]))
    pose = pose_matrix([-center[0], -center[1], lift * delta - mesh.vertices[:, 2].min()])
    part = Body("part", Shape.from_mesh(mesh, source="part"), pose)
    return CollisionWorld(Scene(part, (), (table,), 0.0), contact=delta, margin=0.5 * delta)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_resting_mesh_part_is_a_valid_start_and_a_sunk_one_is_not(name):
    mesh = MESHES[name]()
    assert check_start(resting_world(mesh, 0.0), "part").ok  # touching
    assert check_start(resting_world(mesh, 0.5), "part").ok  # δ/2 above
    sunk = check_start(resting_world(mesh, -2.0), "part")  # 2δ into the table
    assert not sunk.ok and sunk.pairs == ("table",)


@pytest.mark.parametrize(
    "name, lift", [("t_junction_box", 0.0), ("t_junction_box", 0.5), ("sliver_fan_box", 0.0), ("sphere_1e-6", 0.0)]
)
def test_vertex_normal_erosion_made_these_starts_invalid(name, lift, monkeypatch):
    """The same check with the old erosion (vertices moved along trimesh's vertex normals) fails."""
    from cageplan.geometry import shapes

    def along_vertex_normals(mesh, distance, source):
        moved = mesh.copy()
        moved.vertices = mesh.vertices + distance * mesh.vertex_normals
        return moved

    monkeypatch.setattr(shapes, "_cone_offset_mesh", along_vertex_normals)
    start = check_start(resting_world(MESHES[name](), lift), "part")
    assert not start.ok and start.pairs == ("table",)


@pytest.mark.parametrize("name", ["bracket", "cone_like", "pyramid", "rock", "spindle", "tetrahedron"])
def test_repository_objects_satisfy_the_assumption_and_erode_inside(name):
    mesh = trimesh.load(REPO / "objects" / f"{name}.stl")
    L = radius(mesh)
    delta = CONTACT * L
    result, eroded = erode(mesh, delta)
    assert assumption_violations(mesh, eroded, delta) == []
    assert signed_distance_scaled(mesh, surface_samples(eroded), L).min() >= -1e-12 * L
    depth, well_defined = face_depths(mesh, eroded, delta)
    assert depth[well_defined].min() >= result.kappa - 1e-9 and result.kappa > 0.2
    assert check_start(resting_world(mesh, 0.0), "part").ok
