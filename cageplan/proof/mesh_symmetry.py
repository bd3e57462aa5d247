"""Rotation symmetry of a triangle mesh: the finite group the proof's rotation grid may quotient out.

The proof's object is the mesh in its centred frame, and its rotation grid
(:mod:`cageplan.proof.cells`) identifies ``R`` with ``R g`` for the rotations
``g`` of a group ``G`` about that frame's *origin* (``t + R g O`` is
``t + R O`` only if ``g O = O`` about the point the pose rotates about). So
:func:`mesh_rotation_group` looks for proper rotations about the origin that
map the mesh's surface onto itself within a tolerance, not about its centroid.

Candidates
----------
A rotation about the origin that maps the surface ``S`` onto itself maps the
points of ``S`` farthest from the origin onto themselves. ``|x|²`` is strictly
convex, so on a triangle it peaks only at vertices: those points are the
*outer shell*, a set of vertices. Pick ``v0`` in it and, when the shell is not
on one line, ``v1`` in it off ``v0``'s line; every symmetry takes
``(v0, v1)`` to a pair ``(w0, w1)`` of the shell with the same lengths and dot
product, and is the one rotation doing so. When the shell lies on a line
``ℓ`` (a spindle's tips), every symmetry maps ``ℓ`` onto itself and keeps the
distance from ``ℓ``: ``v1`` and its images are then the vertices farthest from
``ℓ``. The candidates are therefore every symmetry (of the mesh as stored:
the rounding of its coordinates, float32 in an STL, moves a vertex by far
less than the tolerance) and some rotations that are not, which the check
removes. A shape that is symmetric only as its tessellation approximates a
round part (a polygon with a number of sides the turn does not divide) has
no vertex where the turn takes ``v0``: the turns by ``2π / n``
(``n <= 12``) about the principal axes of the surface's second moment about
the origin, which every symmetry preserves, are tried as well
(:func:`axis_turns`).

Check
-----
An evenly spaced sample of the points below is measured first (most
candidates fail there at once). A candidate ``g`` passes when every vertex and every triangle centroid of
``S``, rotated by ``g``, lies within the tolerance of ``S`` (first against the
vertices and centroids by a k-d tree, a sufficient test; the rest by exact
point-triangle distances, :class:`~cageplan.proof.spheres.TriangleIndex`).
Points of ``g S`` near ``S`` and, as the group holds ``g⁻¹``, points of
``S`` near ``g S`` (``dist(x, g S) = dist(g⁻¹ x, S)``): the check is
symmetric.

Group
-----
Rotations that pass one by one need not form a group (errors add up), and the
rotation grid needs an exact one: its fundamental domain is bounded by the
bisectors of ``1`` and ``g`` and covers every orbit only when products of
elements are elements (:meth:`~cageplan.proof.cells.RotationGrid.in_domain`
drops a cell by a margin of ``1e-9``). The passed candidates are therefore
added one at a time: the closure of the group so far and the candidate is
recognised as one of the finite rotation groups (cyclic ``C_n``, dihedral
``D_n``, tetrahedral, octahedral, icosahedral: by its order and the largest
order of an element), rebuilt exactly in the frame its axes give (axes within
the tolerance of a coordinate axis are snapped onto it, so that the grid sees
the half-turns about the axes), and every rebuilt element is checked again; a
candidate whose group fails is left out.

Soundness does not rest on any of this: the proof shrinks its inner spheres
to lie inside every image ``g O`` (:func:`symmetric_spheres`),
so a group found to a tolerance, or even a wrong one, can only make the proof
weaker, never wrong.
"""

from __future__ import annotations

import hashlib
import logging
from collections import OrderedDict

import numpy as np

from ..errors import GeometryError
from .cells import RotationGrid, RotationKind, octahedral_group, quat_matrices, quat_multiply, rotation_grid_for
from .spheres import InnerSpheres, TriangleIndex, depth_function

log = logging.getLogger(__name__)

#: Default tolerance of the symmetry check, as a fraction of the mesh's radius about its origin. Round features are
#: tessellated, and a polygon is symmetric only as far as it approximates its circle: the hex nut's 256-gon bore,
#: turned by 60 degrees, lies 3.5e-5 of the radius from itself (its vertices within 1e-7: float32 rounding). 1e-4 keeps
#: such meshes and is still a tenth of the contact tolerance (1e-3 of the radius), below any feature that matters to a
#: cage; the inner spheres lose about this much at most (:func:`symmetric_spheres`).
SYMMETRY_TOLERANCE = 1e-4
#: Largest group order considered. The largest finite rotation groups other than cyclic and dihedral ones have 60
#: elements (icosahedral); larger groups come from finely tessellated surfaces of revolution, for which the grid's
#: adjacency test (a maximum over the group) grows with the order.
MAX_GROUP_ORDER = 120
#: Largest order of the turns tried about the principal axes (:func:`axis_turns`).
MAX_AXIS_ORDER = 12
#: Shells and candidate pairs are matched with this multiple of the tolerance (the check decides).
MATCH_SLACK = 4.0
#: Points of the cheap first check of a candidate (evenly spaced over the vertices and centroids).
SAMPLE_POINTS = 64
#: Groups cached by mesh content (a shape's group is asked for by every proof of it).
CACHE_SIZE = 32
#: Points in the first batch of exact distances (batches then double; a check stops at the first batch with a point
#: too far, and a rotation that is no symmetry has one among the points farthest from every vertex and centroid).
CHECK_FIRST = 32

_CACHE: OrderedDict = OrderedDict()


# -- small rotation helpers ----------------------------------------------------------------------------------------
def _quaternions(matrices: np.ndarray) -> np.ndarray:
    from ..geometry.transforms import matrix_to_quat

    return np.array([matrix_to_quat(m) for m in matrices]).reshape(-1, 4)


def _turn(axis: np.ndarray, angle: float) -> np.ndarray:
    """Quaternion of the rotation by ``angle`` about the unit vector ``axis``."""
    return np.concatenate([[np.cos(0.5 * angle)], np.sin(0.5 * angle) * np.asarray(axis, dtype=np.float64)])


def _canonical(quats: np.ndarray) -> np.ndarray:
    """Each quaternion with its first component of magnitude above 1e-12 positive (``q`` and ``-q`` are one
    rotation)."""
    quats = np.array(quats, dtype=np.float64).reshape(-1, 4)
    for q in quats:
        lead = np.flatnonzero(np.abs(q) > 1e-12)
        if len(lead) and q[lead[0]] < 0:
            q *= -1.0
    return quats


def _frame(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The rotation whose columns are ``a``, ``b`` made orthogonal to it, and their cross product."""
    x = a / np.linalg.norm(a)
    y = b - (b @ x) * x
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def _snap(axis: np.ndarray, angle: float) -> np.ndarray:
    """``axis`` (unit) replaced by the coordinate axis within ``angle`` of it, if any."""
    k = int(np.argmax(np.abs(axis)))
    if abs(axis[k]) >= np.cos(angle):
        snapped = np.zeros(3)
        snapped[k] = np.sign(axis[k])
        return snapped
    return axis


def _contains(group: np.ndarray, quats: np.ndarray, angle: float) -> np.ndarray:
    """Whether each quaternion is within rotation ``angle`` of an element of ``group``."""
    if len(quats) == 0:
        return np.zeros(0, dtype=bool)
    return np.abs(quats @ group.T).max(axis=1) >= np.cos(0.5 * angle)


def _element_order(q: np.ndarray, angle: float, limit: int) -> int:
    """The smallest ``n <= limit`` with ``q^n`` within rotation ``angle`` of the identity (0 if none)."""
    power = np.array([1.0, 0.0, 0.0, 0.0])
    for n in range(1, limit + 1):
        power = quat_multiply(power, q)
        if abs(power[0]) >= np.cos(0.5 * angle):
            return n
    return 0


def _closure(group: np.ndarray, extra: np.ndarray, angle: float, limit: int) -> np.ndarray | None:
    """The closure of ``group`` and ``extra`` under products, merging elements within ``angle``; ``None`` past
    ``limit`` elements."""
    elements = np.vstack([group, extra[None, :]])
    while True:
        products = quat_multiply(elements[:, None, :], elements[None, :, :]).reshape(-1, 4)
        fresh = products[~_contains(elements, products, angle)]
        if len(fresh) == 0:
            return elements
        new = [fresh[0]]
        for q in fresh[1:]:
            if not _contains(np.asarray(new), q[None], angle)[0]:
                new.append(q)
        elements = np.vstack([elements, new])
        if len(elements) > limit:
            return None


# -- the standard groups -------------------------------------------------------------------------------------------
def _tetrahedral() -> np.ndarray:
    rows = [list(row) for row in np.eye(4)]
    rows += [[0.5, sx * 0.5, sy * 0.5, sz * 0.5] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    return np.asarray(rows)


def _icosahedral() -> np.ndarray:
    """The 60 rotations of the icosahedron: the tetrahedral group and the even permutations of
    ``(0, ±1, ±1/φ, ±φ) / 2`` (the unit icosians, modulo sign)."""
    phi = 0.5 * (1.0 + np.sqrt(5.0))
    values = np.array([0.0, 1.0, 1.0 / phi, phi]) * 0.5
    even = [p for p in _permutations(4) if _parity(p) == 0]
    rows = list(_tetrahedral())
    for perm in even:
        for signs in np.array(np.meshgrid([1, -1], [1, -1], [1, -1], indexing="ij")).reshape(3, -1).T:
            q = np.zeros(4)
            q[list(perm)] = values * np.concatenate([[1.0], signs])
            rows.append(q)
    return _dedupe(_canonical(rows))


def _permutations(n: int) -> list:
    import itertools

    return list(itertools.permutations(range(n)))


def _parity(perm) -> int:
    perm, swaps = list(perm), 0
    for i in range(len(perm)):
        while perm[i] != i:
            j = perm[i]
            perm[i], perm[j] = perm[j], perm[i]
            swaps += 1
    return swaps % 2


def _dedupe(quats: np.ndarray) -> np.ndarray:
    kept: list = []
    for q in quats:
        if not kept or not _contains(np.asarray(kept), q[None], 1e-9)[0]:
            kept.append(q)
    return np.asarray(kept)


def _conjugated(standard: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """``Q g Q⁻¹`` for the rotation ``Q = frame`` and every ``g`` of ``standard``."""
    q = _quaternions(frame[None])[0]
    conj = q * np.array([1.0, -1.0, -1.0, -1.0])
    return quat_multiply(quat_multiply(q[None, :], standard), conj[None, :])


def _axes_of(elements: np.ndarray, orders: np.ndarray, order: int) -> np.ndarray:
    """Unit axes of the elements of a given order."""
    v = elements[orders == order, 1:]
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _pair_frame(axes: np.ndarray, cosine: float, angle: float) -> np.ndarray | None:
    """A frame from the first axis and an axis at ``cosine`` (up to sign) from it, both snapped."""
    first = _snap(axes[0], angle)
    dots = axes @ first
    k = int(np.argmin(np.abs(np.abs(dots) - cosine)))
    if abs(abs(dots[k]) - cosine) > 1e-3:
        return None
    second = _snap(axes[k] * np.sign(dots[k]) if dots[k] != 0 else axes[k], angle)
    return _frame(first, second)


def exact_group(elements: np.ndarray, angle: float) -> np.ndarray | None:
    """The finite rotation group near ``elements`` (a closure, within ``angle``), rebuilt exactly.

    Parameters
    ----------
    elements : (k, 4) float
        Unit quaternions closed under products within rotation ``angle``, identity first.
    angle : float
        Rotation angle within which two rotations count as one (also snaps axes onto coordinate axes).

    Returns
    -------
    group : (k, 4) float or None
        Identity first; ``None`` when the elements are not near one of ``C_n``, ``D_n``, ``T``, ``O``, ``I``.
    """
    k = len(elements)
    if k == 1:
        return np.array([[1.0, 0.0, 0.0, 0.0]])
    orders = np.array([_element_order(q, angle, k) for q in elements])
    if (orders == 0).any():
        return None
    top = int(orders.max())
    if top == k or 2 * top == k:  # cyclic C_n (n = top), or dihedral D_n with an n-fold axis (D_2: three half-turns)
        n = top
        u = _snap(_axes_of(elements, orders, n)[0], angle)
        rows = [_turn(u, 2.0 * np.pi * j / n) for j in range(n)]
        if 2 * top == k:
            twofold = _axes_of(elements, orders, 2)
            across = twofold[np.abs(twofold @ u) < 0.5]  # half-turns perpendicular to the n-fold axis
            if len(across) == 0:
                return None
            snapped = [_snap(a, angle) for a in across]
            a0 = next((a for a in snapped if np.abs(a).max() == 1.0), snapped[0])
            a0 = a0 - (a0 @ u) * u
            a0 /= np.linalg.norm(a0)
            b0 = np.cross(u, a0)
            rows += [_turn(np.cos(np.pi * j / n) * a0 + np.sin(np.pi * j / n) * b0, np.pi) for j in range(n)]
        group = np.asarray(rows)
    elif k == 12 and top == 3:  # tetrahedral: its three half-turn axes are perpendicular
        frame = _pair_frame(_axes_of(elements, orders, 2), 0.0, angle)
        group = None if frame is None else _conjugated(_tetrahedral(), frame)
    elif k == 24 and top == 4:  # octahedral: its three quarter-turn axes are perpendicular
        frame = _pair_frame(_axes_of(elements, orders, 4), 0.0, angle)
        group = None if frame is None else _conjugated(octahedral_group(), frame)
    elif k == 60 and top == 5:  # icosahedral: two neighbouring five-fold axes fix the icosahedron
        standard = _icosahedral()
        std_orders = np.array([_element_order(q, 1e-9, 60) for q in standard])
        std_axes = _axes_of(standard, std_orders, 5)
        dots = np.abs(std_axes @ std_axes[0])
        cosine = float(dots[dots < 1.0 - 1e-9].max())  # the nearest other five-fold axis (1/sqrt(5))
        frame = _pair_frame(_axes_of(elements, orders, 5), cosine, angle)
        reference = _pair_frame(std_axes, cosine, 0.0)
        group = None if frame is None or reference is None else _conjugated(standard, frame @ reference.T)
    else:
        return None
    if group is None:
        return None
    group = _canonical(group)
    identity = int(np.argmax(np.abs(group[:, 0])))
    return np.vstack([group[identity], np.delete(group, identity, axis=0)])


# -- candidates and the check --------------------------------------------------------------------------------------
def candidate_rotations(vertices: np.ndarray, slack: float) -> np.ndarray:
    """Rotations about the origin that take the outer shell's reference pair onto a matching pair (module
    docstring).

    Parameters
    ----------
    vertices : (n, 3) float
    slack : float
        Lengths and dot products (over a length) match within this.

    Returns
    -------
    rotations : (m, 3, 3) float
        Not including the identity; every rotation mapping the vertices onto themselves is among them.
    """
    radii = np.linalg.norm(vertices, axis=1)
    r = float(radii.max())
    if r <= slack:
        return np.zeros((0, 3, 3))
    shell = vertices[radii >= r - slack]
    v0 = shell[0]
    u0 = v0 / np.linalg.norm(v0)
    off = np.linalg.norm(np.cross(shell, u0), axis=1)
    if off.max() > slack:
        images0, images1 = shell, shell
        v1 = shell[int(np.argmax(off))]
    else:  # the shell lies on a line: the vertices farthest from it
        across = np.linalg.norm(np.cross(vertices, u0), axis=1)
        if across.max() <= slack:
            return np.zeros((0, 3, 3))
        images0, images1 = shell, vertices[across >= across.max() - slack]
        v1 = images1[0]
    length1, dot = np.linalg.norm(v1), v0 @ v1
    lengths1 = np.linalg.norm(images1, axis=1)
    dots = images0 @ images1.T  # (a, b)
    match = (np.abs(lengths1 - length1) <= slack)[None, :] & (np.abs(dots - dot) <= slack * (r + length1))
    a, b = np.nonzero(match)
    reference = _frame(v0, v1)
    rotations = []
    for i, j in zip(a, b):
        w0, w1 = images0[i], images1[j]
        if np.linalg.norm(np.cross(w0, w1)) <= slack * r:  # w1 on w0's line: no frame
            continue
        rotations.append(_frame(w0, w1) @ reference.T)
    rotations = np.asarray(rotations).reshape(-1, 3, 3)
    moved = np.linalg.norm(rotations - np.eye(3), axis=(1, 2)) > 1e-12
    return rotations[moved]


def axis_turns(triangles: np.ndarray, max_order: int) -> np.ndarray:
    """Turns by ``2π / n`` (``n = 2 .. max_order``) about the principal axes of the surface's second moment about
    the origin, which every symmetry preserves (an axis of order 3 or more is one of them, and so is every half-turn
    axis when the moments differ): symmetries of the modelled shape that the vertices miss, as when a polygon
    approximates a circle.

    Parameters
    ----------
    triangles : (f, 3, 3) float
    max_order : int

    Returns
    -------
    rotations : (3 (max_order - 1), 3, 3) float
    """
    area = 0.5 * np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1)
    total = triangles.sum(axis=1)
    # ∫ x xᵀ dA over a triangle = A / 12 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c
    moment = np.einsum("f,fvk,fvl->kl", area, triangles, triangles) + np.einsum("f,fk,fl->kl", area, total, total)
    _, axes = np.linalg.eigh(moment / 12.0)
    rows = [_turn(axis, 2.0 * np.pi / n) for axis in axes.T for n in range(2, max_order + 1)]
    return quat_matrices(np.asarray(rows))


class _Checker:
    """The symmetry check of one mesh (module docstring)."""

    def __init__(self, mesh, tolerance: float):
        from scipy.spatial import cKDTree

        self.index = TriangleIndex.of(mesh)
        used = np.unique(np.asarray(mesh.faces))
        self.vertices = np.asarray(mesh.vertices, dtype=np.float64)[used]
        self.points = np.vstack([self.vertices, self.index.centroids])
        self.tree = cKDTree(self.points)
        self.vertex_tree = cKDTree(self.vertices)
        self.sample = self.points[:: max(1, len(self.points) // SAMPLE_POINTS)]
        self.tolerance = tolerance

    def refined(self, rotation: np.ndarray) -> np.ndarray:
        """The rotation fitted (least squares) to the vertex pairs it matches, when it matches every vertex."""
        moved = self.vertices @ rotation.T
        gap, nearest = self.vertex_tree.query(moved)
        if gap.max() > self.tolerance:
            return rotation
        u, _, vt = np.linalg.svd(self.vertices[nearest].T @ self.vertices)
        fix = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
        return u @ fix @ vt

    def plausible(self, rotation: np.ndarray) -> bool:
        """The check on an evenly spaced sample of the points (a necessary condition, cheap)."""
        moved = self.sample @ rotation.T
        return bool((self.index.distances(moved, np.full(len(moved), 2.0 * self.tolerance)) <= self.tolerance).all())

    def passes(self, rotation: np.ndarray) -> bool:
        moved = self.points @ rotation.T
        gap, _ = self.tree.query(moved)  # to the nearest vertex or centroid: at least the distance to the surface
        far = np.flatnonzero(gap > self.tolerance)
        far = far[np.argsort(-gap[far], kind="stable")]  # the likeliest failures first: a wrong turn fails at once
        start, batch = 0, CHECK_FIRST
        while start < len(far):
            part = moved[far[start : start + batch]]
            if (self.index.distances(part, np.full(len(part), 2.0 * self.tolerance)) > self.tolerance).any():
                return False
            start, batch = start + batch, 2 * batch
        return True


def mesh_rotation_group(mesh, tolerance: float | None = None) -> np.ndarray:
    """The proper rotations about the origin that map a mesh's surface onto itself within ``tolerance``.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        In the frame whose origin the rotations turn about (a shape's centred frame).
    tolerance : float, optional
        Largest distance of a rotated vertex or centroid from the surface; ``None``:
        :data:`SYMMETRY_TOLERANCE` times the mesh's radius about the origin.

    Returns
    -------
    group : (k, 4) float
        Unit quaternions ``(w, x, y, z)``, identity first, a group to rounding (see the module docstring).
    """
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    identity = np.array([[1.0, 0.0, 0.0, 0.0]])
    if len(faces) == 0:
        return identity
    radius = float(np.linalg.norm(vertices[np.unique(faces)], axis=1).max())
    if radius == 0.0:
        return identity
    tolerance = SYMMETRY_TOLERANCE * radius if tolerance is None else float(tolerance)
    key = (hashlib.sha1(vertices.tobytes() + faces.tobytes()).hexdigest(), tolerance)
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key].copy()
    checker = _Checker(mesh, tolerance)
    angle = tolerance / radius  # a turn by this moves no point of the mesh by more than the tolerance
    candidates = np.concatenate(
        [
            candidate_rotations(checker.vertices, MATCH_SLACK * tolerance),
            axis_turns(checker.index.triangles, MAX_AXIS_ORDER),
        ]
    )
    quats = _canonical(_quaternions(candidates))
    order = np.argsort(-np.abs(quats[:, 0]), kind="stable")  # small turns first: they generate the most
    group, checked, passed = identity, identity, 0
    for index in order:
        q = quats[index]
        if _contains(group, q[None], MATCH_SLACK * angle)[0]:
            continue
        if not checker.plausible(candidates[index]):
            continue
        rotation = checker.refined(candidates[index])
        if not checker.passes(rotation):
            continue
        passed += 1
        q = _canonical(_quaternions(rotation[None]))[0]
        closed = _closure(group, q, MATCH_SLACK * angle, MAX_GROUP_ORDER)
        exact = None if closed is None else exact_group(closed, MATCH_SLACK * angle)
        if exact is not None:
            fresh = exact[~_contains(checked, exact, 1e-6)]  # a rebuilt group often repeats checked elements exactly
            if not all(checker.passes(m) for m in _matrices(fresh)):
                exact = None
            else:
                checked = np.vstack([checked, fresh])
        if exact is None:
            log.debug("mesh symmetry: a rotation passed alone but its group did not (%s)", np.round(q, 6))
            continue
        group = exact
    log.debug("mesh symmetry: %d candidates, %d passed alone, group of order %d", len(quats), passed, len(group))
    _CACHE[key] = group
    while len(_CACHE) > CACHE_SIZE:
        _CACHE.popitem(last=False)
    return group.copy()


def _matrices(quats: np.ndarray) -> np.ndarray:
    return quat_matrices(np.asarray(quats, dtype=np.float64).reshape(-1, 4))


def object_rotation_grid(shape) -> RotationGrid:
    """The rotation grid of a proof's object: a mesh's own symmetry group (:func:`mesh_rotation_group`, checked to
    a tolerance, which :func:`symmetric_spheres` makes sound), else the primitive's (:func:`rotation_grid_for`).

    Parameters
    ----------
    shape : Shape
        In its centred frame.

    Returns
    -------
    grid : RotationGrid
    """
    if shape.kind == "mesh":
        return RotationGrid(RotationKind.SO3, group=mesh_rotation_group(shape.to_trimesh()))
    return rotation_grid_for(shape)


def symmetric_spheres(spheres: InnerSpheres, shape, group: np.ndarray | None) -> InnerSpheres:
    """The balls shrunk (or dropped) so that each lies inside every image ``g O`` of the solid (see the module
    docstring).

    Parameters
    ----------
    spheres : InnerSpheres
        Inside ``shape`` (as :func:`inner_spheres` returns them).
    shape : Shape
        The solid they were packed in (the certified, eroded shape).
    group : (g, 4) float or None
        Unit quaternions of the symmetry group (``RotationGrid.group``); ``None`` or the identity alone changes
        nothing.

    Returns
    -------
    spheres : InnerSpheres
        ``B(c_i, ρ'_i) ⊂ g O`` for every ``g``, with ``ρ'_i = min(ρ_i, min_g depth(g⁻¹ c_i)) > 0``.

    Raises
    ------
    GeometryError
        When no ball is left.
    """
    if group is None or len(group) <= 1 or len(spheres) == 0:
        return spheres
    rotations = quat_matrices(np.asarray(group, dtype=np.float64))
    # g⁻¹ c for every g (the group holds the inverses, but this does not rely on it): c @ g is g^T c = g⁻¹ c
    moved = np.einsum("mk,gkl->gml", spheres.centres, rotations).reshape(-1, 3)
    caps = np.tile(spheres.radii, len(group))
    depth_fn = depth_function(shape)
    if depth_fn is not None:  # exact for primitives
        depth = np.minimum(depth_fn(moved), caps)
    else:
        mesh = shape.to_trimesh()
        inside = np.asarray(mesh.contains(moved), dtype=bool)
        depth = np.where(inside, TriangleIndex.of(mesh).distances(moved, caps), -np.inf)
    radii = depth.reshape(len(group), len(spheres)).min(axis=0)
    keep = radii > 0
    if not keep.any():
        raise GeometryError(
            f"no inner sphere of {shape.source!r} lies inside all {len(group)} images of its symmetry group"
        )
    if not keep.all() or (radii < spheres.radii).any():
        log.debug(
            "symmetric spheres of %s: %d of %d kept, largest cut %.3g",
            shape.source,
            int(keep.sum()),
            len(spheres),
            float(np.max(np.where(keep, spheres.radii - radii, 0.0))),
        )
    return InnerSpheres(spheres.centres[keep], radii[keep])


__all__ = [
    "MAX_GROUP_ORDER",
    "SYMMETRY_TOLERANCE",
    "axis_turns",
    "candidate_rotations",
    "exact_group",
    "mesh_rotation_group",
]
