"""Sound offsets of triangle meshes: each vertex moves inside the cone of its faces.

Moving vertices along (angle-weighted) vertex normals is not sound. At a
T-junction closed by a near-collinear folded sliver, the sliver's flipped
normal (weight about π) cancels the apex's other faces up to the rounding of
their angles, which then decides the sign: an apex on a bottom face gets the
normal (0, 0, +1). Zero-area fan triangles are dropped, leaving a bottom
vertex only its wall. The "eroded" mesh then pokes outside the object, or
stays on its bottom face, and a part resting on a table is an invalid start.
:func:`cone_offset` instead moves every vertex ``v`` by a displacement
``d_v`` inside the cone of the faces at it.

Construction (erosion by ``δ = -distance > 0``)
-----------------------------------------------
Write ``n_f`` for the outward unit normal of face ``f`` and ``F(v)`` for the
faces that constrain vertex ``v``: its incident faces, less slivers, plus
the faces slivers lend (see *Slivers*), within one fan (see *Non-manifold
vertices*). The best inward direction of ``v`` is

    u_v = argmax_{|u| = 1} m(u),    m(u) = min_{f in F(v)} (-n_f . u),

and ``m_v = m(u_v)`` is the cosine of the half-angle of the narrowest cone
about ``u_v`` holding every ``-n_f`` (the smallest enclosing cone). By duality
``m_v`` is the distance from the origin to the convex hull of ``{-n_f}``, and
``u_v`` points to the hull's nearest point (Wolfe's algorithm,
:func:`_min_norm_point`). The vertex moves by

    d_v = δ u_v,    so  |d_v| = δ  and  -n_f . d_v >= m_v δ  for f in F(v).

No displacement with ``|d| <= δ`` does better than ``m_v δ``. For speed the
angle-weighted mean of ``-n_f`` (vectorised over all vertices) is kept
wherever it already gives ``m >= EROSION_KAPPA``; only the other vertices
(sharp corners, thin wedges, unbalanced fans) are solved one by one. Every
vertex therefore gets

    κ_v = min_{f in F(v)} (-n_f . d_v) / δ  >=  min(EROSION_KAPPA, m_v),

and the mesh's ``κ = min_v κ_v`` is returned. A cube corner has
``m_v = 1/√3``, a regular tetrahedron's ``1/3``, a wedge of angle ``α``
``sin(α/2)`` (a knife edge: no fixed κ exists for all meshes with
``|d_v| <= δ``, so κ is the mesh's own and is reported). Where
``m_v <= MIN_MARGIN`` (the normals are not in an open half-space: a crumpled
saddle fan, sheets that meet at a non-manifold edge without alternating
solid wedges) no inward displacement exists: the vertex is left in place
(``d_v = 0``, ``κ_v = 0``) and counted in ``unmoved``, with a warning. That
keeps it inside (on the surface) but gives its faces no margin there.

Guarantees
----------
Unconditional, for every mesh:

(G1) ``|d_v| <= δ``: every point ``q + D`` of the eroded surface
     (``D = Σ λ_i d_i`` for barycentric weights ``λ``) is within ``δ`` of its
     original point ``q``. The eroded object is at most ``δ`` thinner
     anywhere: the documented ``2 δ`` bias of gaps
     (:class:`~cageplan.tolerances.Tolerances`).
(G2) For every constraining face ``f`` and each of its vertices,
     ``κ δ <= -n_f . d_v <= δ`` (with ``κ_v = 0`` at unmoved vertices): the
     eroded face lies in the slab between the planes of ``f`` moved inward by
     ``κ δ`` and by ``δ``. In particular the eroded copy of a face in the
     object's lowest plane ``z = z0`` lies at ``z >= z0 + κ δ``.
(G3) ``d_v`` is linear in ``δ``: ``u_v`` does not depend on it (except
     through which caps count as slivers), so the planning and certified
     erosions (by ``δ - ε`` and ``δ``) move along the same directions.

Containment of the eroded solid in the object does not follow from
conditions on incident faces alone (a slab thinner than ``δ`` is crossed by
its own vertices). It holds under this assumption, a local feature size.
Write ``D(q) = Σ λ_i d_i`` for the displacement of a point ``q = Σ λ_i v_i``
of a face:

(A) The mesh is closed, consistently oriented and manifold (after splitting
    non-manifold vertices), and for every two constraining faces ``f != g``
    and every point ``q`` of ``f`` within ``δ`` of ``g``:

    (a) ``n_g . D(q) < 0``: ``q`` moves into ``g``'s half-space;
    (b) or some plane has ``q`` on or inside it, ``q + D(q)`` strictly inside
        it, and ``g`` on or outside it (in practice the plane of ``f``, of
        ``g`` or of a face at a vertex of ``f``).

Both are linear in ``q``, so it is enough to check them at the corners of
pieces of ``f`` (the tests do, refining ``f`` near ``g``). Faces sharing no
vertex satisfy (A) once ``δ`` is below their distance (the "distance to
non-adjacent surface"). Near a common vertex ``v``, ``D(q) ≈ d_v`` and
``n_g . d_v <= -κ δ``, so (a) holds; near a reflex edge the plane of ``f``
gives (b), near a convex edge the plane of ``g`` does once the far vertex of
``f`` lies more than ``δ`` inside it. So with the default ``δ = 10⁻³ L``
only features thinner than about ``δ`` (thin walls and blades, distinct
vertices closer than ``δ``, triangles smaller than about ``δ`` at sharp
edges) can violate (A). The tests check (A) on every generated mesh and on
the repository's simple objects.

Proof. Take ``q`` on a constraining face ``f`` and the segment
``σ(s) = q + s D(q)``, ``0 < s <= 1``, ending at the eroded point. (1) ``σ``
starts inside (or ``D(q) = 0`` and ``q`` is its own eroded point): a face
``h`` containing ``q`` contains every vertex of ``f`` with non-zero weight in
``q``, so ``n_h . D(q) < 0`` by (G2), and by the
angle-weighted pseudo-normal theorem (Bærentzen and Aanæs 2005) ``σ(s)`` is
inside for small ``s``. (2) Were ``σ(1)`` outside, ``σ`` would leave the
object at some ``x = σ(s*)`` on a face ``g`` with ``n_g . D(q) >= 0`` (were
``n_g . D(q) < 0`` for every face at ``x``, the same theorem keeps ``σ``
inside past ``x``), and ``|x - q| <= |D(q)| <= δ``. That contradicts (a), and
(b): ``σ(s) = (1 - s) q + s (q + D(q))`` is strictly inside the plane for
``s > 0`` while ``g`` is not. ``g = f`` is (b) with the plane of ``f``. So the
eroded surface is inside. (3) (A) for ``d`` implies (A) for ``t d``,
``0 < t <= 1`` (both conditions are convex in ``t``, and ``t δ <= δ``), so the
surfaces ``S + t D`` stay inside while ``t`` goes from 0 to 1: no point
outside the object is ever crossed, its winding number stays 0, and the
eroded *solid* is inside too.

For starts: the eroded object is inside the object, hence above its lowest
plane ``z0``, and the eroded copies of faces in that plane rise by at least
``κ δ`` (G2): a part touching a table, or up to ``κ δ`` into it, is free of
the table, and one hovering above it all the more.

Slivers
-------
A *cap sliver* (largest angle within about ``2 SLIVER_SINE`` of π, and the
apex closer than ``δ`` to the longest edge), or a face whose normal is
numerically meaningless (``2 area <= NORMAL_SINE * longest_edge**2``), is
treated as part of its longest edge: it constrains none of its vertices, and
its apex vertex takes instead the constraints of the faces across that edge
(walking across further slivers, as in a fan of collinear triangles). This
is the T-junction: the apex lies, within the sliver's height, on a face it
is not a vertex of, and the sliver's own normal, flipped by a fold, would
push it out through that face. The eroded sliver then lies at least ``κ δ``
inside the plane of the face across its longest edge; the proof above treats
the sliver as part of that face.

Non-manifold vertices
---------------------
A vertex shared by fans that are not connected through its edges (two parts
touching at a point) is split into one vertex per fan, each with its own
cone: the result may have more vertices than the input. At an edge with more
than two faces, faces are paired around it into solid wedges (the radial
order) when the wedges alternate, and all stay in one fan otherwise.

Growth (``distance = δ > 0``)
-----------------------------
The same cone, outward: ``d_v = -δ u_v / m_v``, so every constraining face's
plane moves *outward* by at least ``δ`` at each of its vertices, as the faces
of the exact offset do (``|d_v| = δ / m_v``: the mitre at a sharp vertex;
``kappa`` is then at least 1). The argument above, for the complement,
puts the grown surface outside the object under (A) for the grown
displacements (with ``max |d_v|`` for ``δ``). It contains the exact offset
on the tested (manifold) meshes; that is not proved, and near non-manifold
contacts it does not hold.
Where ``m_v <= MIN_MARGIN`` no displacement moves every face out: those
vertices move by ``δ`` along the mean normal and are counted in
``unmoved``, with a warning.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)

#: Target of the fraction of the erosion distance by which every face moves
#: inward (the κ of the module docstring). Vertices whose mean direction
#: reaches it keep it; the others get the optimal direction, which reaches
#: ``min(EROSION_KAPPA, m_v)``.
EROSION_KAPPA = 0.5

#: A cap sliver: a face whose apex (the vertex opposite its longest edge) is
#: closer to that edge than this fraction of the face's shortest edge (largest
#: angle above about ``π - 2 SLIVER_SINE``), and closer than the offset distance.
SLIVER_SINE = 1e-3

#: A face with ``2 area <= NORMAL_SINE * longest_edge**2`` has no meaningful
#: normal (the cross product's rounding is about 1e-16 of that scale).
NORMAL_SINE = 1e-12

#: How many slivers in a row the walk across longest edges crosses.
SLIVER_HOPS = 64

#: A vertex whose best cone has ``m_v`` at most this (rounding of unit
#: normals) has no inward cone: it is not moved.
MIN_MARGIN = 1e-9


@dataclass(frozen=True)
class ConeOffset:
    """A mesh offset by :func:`cone_offset`.

    Attributes
    ----------
    vertices : (n', 3) float
        Offset vertices, ``n' >= n``: the first ``n`` correspond to the input
        vertices, any further ones are copies of split non-manifold vertices.
    faces : (m, 3) int
        The input faces, re-indexed onto split vertices.
    kappa : float
        ``min over constraining (face, vertex) of |n_f . d_v| / |distance|``
        over the vertices that moved, or ``nan`` if none did. For erosion
        every constraining face moves inward by between ``kappa |distance|``
        and ``|distance|`` at each of its moved vertices; for growth outward by
        at least ``|distance|``.
    unmoved : int
        Fan vertices with no inward (erosion) or outward (growth) cone, or
        whose faces are all slivers.
    solved : int
        Fan vertices whose direction was optimised one by one.
    slivers : int
        Faces treated as part of their longest edge.
    split : int
        Extra vertices made by splitting non-manifold vertices.
    """

    vertices: np.ndarray
    faces: np.ndarray
    kappa: float
    unmoved: int = 0
    solved: int = 0
    slivers: int = 0
    split: int = 0


def cone_offset(vertices, faces, distance: float) -> ConeOffset:
    """Erode (``distance < 0``) or grow (``distance > 0``) a triangle mesh soundly.

    See the module docstring for the construction, the guarantees and the
    assumption under which the eroded solid lies inside the object.

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int
        Outward-oriented triangles.
    distance : float
        Signed offset distance.

    Returns
    -------
    ConeOffset
    """
    V = np.asarray(vertices, dtype=np.float64)
    F = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    delta = abs(float(distance))
    if delta == 0.0 or len(F) == 0:
        return ConeOffset(V.copy(), F.copy(), float("nan"))
    grow = distance > 0

    normals, angles, constraining, apex, slivers = _face_normals(V, F, delta)
    labels, umbrella_vertex = _umbrellas(V, F)
    n_umbrellas = len(umbrella_vertex)

    # Constraints: (umbrella, face) pairs. Each constraining face constrains
    # the umbrellas of its three corners; a sliver's apex takes the faces
    # across its longest edge instead.
    corner_face = np.repeat(np.arange(len(F)), 3)
    keep = constraining[corner_face]
    c_umb, c_face = labels[keep], corner_face[keep]
    if slivers.any():
        s_umb, s_face = _across_longest_edge(F, labels, constraining, apex, slivers)
        c_umb, c_face = np.concatenate([c_umb, s_umb]), np.concatenate([c_face, s_face])
    order = np.argsort(c_umb, kind="stable")  # grouped by umbrella (repeats are harmless)
    c_umb, c_face = c_umb[order], c_face[order]
    inward = -normals[c_face]  # (k, 3): -n_f of each constraint

    # Angle-weighted mean of -n_f (constraints added for slivers weigh pi).
    angles = angles.ravel()[keep]
    direction = np.zeros((n_umbrellas, 3))
    weighted = -normals[corner_face[keep]] * angles[:, None]
    for axis in range(3):
        direction[:, axis] = np.bincount(labels[keep], weights=weighted[:, axis], minlength=n_umbrellas)
    if slivers.any():
        extra = -normals[s_face] * np.pi
        for axis in range(3):
            direction[:, axis] += np.bincount(s_umb, weights=extra[:, axis], minlength=n_umbrellas)
    length = np.linalg.norm(direction, axis=1)
    has_direction = length > 0
    direction[has_direction] /= length[has_direction, None]

    starts = np.flatnonzero(np.r_[True, c_umb[1:] != c_umb[:-1]]) if len(c_umb) else np.zeros(0, dtype=np.int64)
    constrained = np.zeros(n_umbrellas, dtype=bool)
    constrained[c_umb[starts]] = True
    margin = np.full(n_umbrellas, -np.inf)
    if len(c_umb):
        margin[c_umb[starts]] = np.minimum.reduceat(np.einsum("ij,ij->i", inward, direction[c_umb]), starts)
    margin[~has_direction] = -np.inf

    # Optimise the few vertices whose mean direction is not good enough.
    ends = np.r_[starts[1:], len(c_umb)]
    todo = np.flatnonzero(constrained & (margin < EROSION_KAPPA))
    slot = np.full(n_umbrellas, -1)
    slot[c_umb[starts]] = np.arange(len(starts))
    for umbrella in todo:
        s = slot[umbrella]
        points = inward[starts[s] : ends[s]]
        nearest = _min_norm_point(points)
        size = float(np.linalg.norm(nearest))
        if size <= 0.0 or not np.isfinite(size):
            continue
        u = nearest / size
        best = float(np.min(points @ u))
        if best > margin[umbrella]:
            direction[umbrella], margin[umbrella] = u, best

    moved = constrained & (margin > MIN_MARGIN)
    unmoved = ~moved
    step = np.zeros(n_umbrellas)
    if grow:
        step[moved] = delta / margin[moved]
        displacement = -direction * step[:, None]
        fallback = unmoved & has_direction
        displacement[fallback] = -delta * direction[fallback]
    else:
        step[moved] = delta
        displacement = direction * step[:, None]

    kappa = float("nan")
    if moved.any():
        ratio = np.einsum("ij,ij->i", inward, displacement[c_umb]) / delta
        ratio = ratio if not grow else -ratio
        kappa = float(ratio[moved[c_umb]].min())

    # Output vertices: umbrella i of vertex v is v itself for its first fan, a copy after n otherwise.
    new_index, extra_vertices = _umbrella_indices(umbrella_vertex, len(V))
    out = np.empty((len(V) + len(extra_vertices), 3))
    out[: len(V)] = V
    out[len(V) :] = V[extra_vertices]
    out[new_index] += displacement
    result = ConeOffset(
        vertices=out,
        faces=new_index[labels].reshape(-1, 3),
        kappa=kappa,
        unmoved=int(np.count_nonzero(unmoved)),
        solved=len(todo),
        slivers=int(np.count_nonzero(slivers)),
        split=len(extra_vertices),
    )
    if result.unmoved:
        log.warning(
            "%s: %d of %d vertices have no %s cone (normals not in an open half-space); %s",
            "growth" if grow else "erosion",
            result.unmoved,
            n_umbrellas,
            "outward" if grow else "inward",
            "they move along the mean normal" if grow else "they are not moved",
        )
    log.debug(
        "cone offset %+g: kappa %.3g, %d solved, %d slivers, %d split, %d unmoved",
        float(distance),
        kappa,
        result.solved,
        result.slivers,
        result.split,
        result.unmoved,
    )
    return result


def _face_normals(V: np.ndarray, F: np.ndarray, delta: float):
    """Unit normals, corner angles, which faces constrain, apex corners and slivers.

    Returns
    -------
    normals : (m, 3) float
        Zero for faces without a meaningful normal.
    angles : (m, 3) float
        Interior angle at each corner (``atan2``: accurate for slivers).
    constraining : (m,) bool
    apex : (m,) int
        Corner (0, 1 or 2) opposite the longest edge.
    slivers : (m,) bool
        Non-constraining faces whose apex takes the faces across its longest edge.
    """
    p0, p1, p2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    edges = np.stack([p2 - p1, p0 - p2, p1 - p0], axis=1)  # edge i is opposite corner i
    cross = np.cross(edges[:, 2], -edges[:, 1])
    twice_area = np.sqrt(np.einsum("ij,ij->i", cross, cross))
    lengths = np.sqrt(np.einsum("ijk,ijk->ij", edges, edges))
    # corner i lies between edges i + 1 and i + 2, which leave it as -e_{i+2} and e_{i+1}
    cosine = -np.einsum("ijk,ijk->ij", np.roll(edges, -1, axis=1), np.roll(edges, -2, axis=1))
    angles = np.arctan2(twice_area[:, None], cosine)
    apex = np.argmax(lengths, axis=1)
    longest = lengths.max(axis=1)
    shortest = lengths.min(axis=1)
    height = np.divide(twice_area, longest, out=np.zeros_like(twice_area), where=longest > 0)
    meaningless = twice_area <= NORMAL_SINE * longest**2
    cap = (height <= SLIVER_SINE * shortest) & (height < delta)
    slivers = (meaningless | cap) & (longest > 0)
    constraining = ~(meaningless | cap)
    normals = np.zeros_like(cross)
    normals[constraining] = cross[constraining] / twice_area[constraining, None]
    return normals, angles, constraining, apex, slivers


def _umbrellas(V: np.ndarray, F: np.ndarray):
    """Fans of each vertex: corners connected through the edges at the vertex.

    Two faces on an edge used twice are connected there. At an edge used by
    more faces (non-manifold), faces are paired around the edge so that each
    pair bounds one solid wedge (:func:`_radial_pairs`).

    Returns
    -------
    labels : (3 m,) int
        Fan of each corner (``3 f + i``).
    umbrella_vertex : (u,) int
        Vertex of each fan.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    m = len(F)
    corner = np.arange(3 * m).reshape(m, 3)
    a, b = F, np.roll(F, -1, axis=1)  # edge i runs from corner i to corner i + 1
    ca, cb = corner, np.roll(corner, -1, axis=1)
    c_lo = np.where(a <= b, ca, cb).ravel()
    c_hi = np.where(a <= b, cb, ca).ravel()
    key = np.minimum(a, b).ravel() * np.int64(len(V)) + np.maximum(a, b).ravel()
    order = np.argsort(key, kind="stable")
    key, c_lo, c_hi = key[order], c_lo[order], c_hi[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    counts = np.diff(np.r_[starts, len(key)])
    pairs = starts[counts == 2]
    first, second = [pairs], [pairs + 1]
    for start, count in zip(starts[counts > 2], counts[counts > 2]):
        uses = np.arange(start, start + count)
        i, j = _radial_pairs(V, F, c_lo[uses] // 3, c_lo[uses] % 3, c_hi[uses] % 3)
        first.append(uses[i])
        second.append(uses[j])
    first, second = np.concatenate(first), np.concatenate(second)
    rows = np.concatenate([c_lo[first], c_hi[first]])
    cols = np.concatenate([c_lo[second], c_hi[second]])
    graph = coo_matrix((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(3 * m, 3 * m))
    _, labels = connected_components(graph, directed=False)
    umbrella_vertex = np.empty(labels.max() + 1 if m else 0, dtype=np.int64)
    umbrella_vertex[labels] = F.ravel()
    return labels, umbrella_vertex


def _radial_pairs(V: np.ndarray, F: np.ndarray, faces: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Pair the faces around one non-manifold edge into solid wedges.

    Parameters
    ----------
    faces : (k,) int
        Faces using the edge, ``k > 2``.
    lo, hi : (k,) int
        Corners (0, 1, 2) of the edge's two vertices in each face, the same
        two vertices for every face.

    Returns
    -------
    i, j : (p,) int
        Indices into ``faces`` of paired faces. All consecutive pairs (one
        fan for all) when the faces do not alternate solid / empty wedges.
    """
    tri = V[F[faces]]  # (k, 3, 3)
    rows = np.arange(len(faces))
    origin, tip = tri[rows, lo], tri[rows, hi]
    axis = tip[0] - origin[0]
    axis = axis / np.linalg.norm(axis)
    third = tri[rows, 3 - lo - hi] - origin
    spoke = third - np.outer(third @ axis, axis)
    e1 = spoke[0] / max(np.linalg.norm(spoke[0]), 1e-300)
    e2 = np.cross(axis, e1)
    order = np.argsort(np.arctan2(spoke @ e2, spoke @ e1))
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    # solid wedge just counter-clockwise of a face: its normal points clockwise
    tangent = np.cross(axis, spoke)  # counter-clockwise direction at each face
    solid_after = np.einsum("ij,ij->i", normals, tangent) < 0
    ranked = solid_after[order]
    k = len(order)
    if k % 2 == 0 and (np.all(ranked[0::2]) and not np.any(ranked[1::2])):
        return order[0::2], order[1::2]
    if k % 2 == 0 and (np.all(ranked[1::2]) and not np.any(ranked[0::2])):
        return order[1::2], np.roll(order, -1)[1::2]
    return order[:-1], order[1:]


def _umbrella_indices(umbrella_vertex: np.ndarray, n_vertices: int):
    """Output index of each fan: its vertex for the first fan of a vertex, ``n + k`` for the others."""
    order = np.argsort(umbrella_vertex, kind="stable")
    sorted_vertex = umbrella_vertex[order]
    repeat = np.zeros(len(order), dtype=bool)
    repeat[1:] = sorted_vertex[1:] == sorted_vertex[:-1]
    new_index = np.empty(len(order), dtype=np.int64)
    new_index[order] = sorted_vertex
    extra = order[repeat]
    new_index[extra] = n_vertices + np.arange(len(extra))
    return new_index, umbrella_vertex[extra]


def _across_longest_edge(F, labels, constraining, apex, slivers):
    """(umbrella, face) constraints that slivers' apexes take from across their longest edge.

    Crossing a sliver's longest edge may land on another sliver (a fan of
    collinear triangles along a polygon edge): the walk continues across that
    sliver's longest edge, up to :data:`SLIVER_HOPS` times, and collects the
    first constraining faces it meets.

    Returns
    -------
    umbrellas, faces : (k,) int
    """
    a, b = np.roll(F, -1, axis=1), np.roll(F, 1, axis=1)  # edge i is opposite corner i
    key = np.minimum(a, b) * np.int64(F.max() + 1) + np.maximum(a, b)  # (m, 3)
    flat = key.ravel()
    order = np.argsort(flat, kind="stable")
    sorted_keys, sorted_faces = flat[order], order // 3
    s = np.flatnonzero(slivers)
    origin, current, previous = np.arange(len(s)), s, np.full(len(s), -1)
    found_origin, found_face = [], []
    for _ in range(SLIVER_HOPS):
        if not len(current):
            break
        wanted = key[current, apex[current]]
        left = np.searchsorted(sorted_keys, wanted, side="left")
        counts = np.searchsorted(sorted_keys, wanted, side="right") - left
        rows = np.repeat(np.arange(len(current)), counts)
        within = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
        neighbour = sorted_faces[np.repeat(left, counts) + within]
        fresh = (neighbour != current[rows]) & (neighbour != previous[rows])
        rows, neighbour = rows[fresh], neighbour[fresh]
        good = constraining[neighbour]
        found_origin.append(origin[rows[good]])
        found_face.append(neighbour[good])
        onward = slivers[neighbour] & ~good
        origin, previous, current = origin[rows[onward]], current[rows[onward]], neighbour[onward]
    if not found_origin:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    origin, face = np.concatenate(found_origin), np.concatenate(found_face)
    apex_umbrella = labels[3 * s + apex[s]]
    return apex_umbrella[origin], face


def _min_norm_point(points: np.ndarray) -> np.ndarray:
    """The point of the convex hull of ``points`` nearest the origin (Wolfe 1976).

    Parameters
    ----------
    points : (k, 3) float

    Returns
    -------
    nearest : (3,) float
        Zero (to rounding) if the origin is in the hull.
    """
    P = np.asarray(points, dtype=np.float64)
    squares = np.einsum("ij,ij->i", P, P)
    scale = max(float(squares.max()), 1e-300)
    support = [int(np.argmin(squares))]
    weights = np.ones(1)
    x = P[support[0]].copy()
    for _ in range(4 * len(P) + 8):
        dots = P @ x
        i = int(np.argmin(dots))
        if x @ x - dots[i] <= 1e-13 * scale or i in support or len(support) == 4:
            break
        support.append(i)
        weights = np.append(weights, 0.0)
        for _ in range(8):
            Q = P[support]
            k = len(support)
            system = np.zeros((k + 1, k + 1))
            system[:k, :k] = Q @ Q.T
            system[:k, k] = system[k, :k] = 1.0
            rhs = np.zeros(k + 1)
            rhs[k] = 1.0
            affine = np.linalg.lstsq(system, rhs, rcond=None)[0][:k]
            if (affine > 1e-12).all():
                weights = affine
                break
            low = affine <= 1e-12
            with np.errstate(divide="ignore", invalid="ignore"):
                ratios = weights[low] / (weights[low] - affine[low])
            theta = float(np.min(ratios[np.isfinite(ratios)], initial=1.0))
            weights = weights + theta * (affine - weights)
            alive = weights > 1e-12
            if not alive.any():
                alive[np.argmax(weights)] = True
            support = [p for p, keep in zip(support, alive) if keep]
            weights = weights[alive] / weights[alive].sum()
        x = weights @ P[support]
        if x @ x <= 1e-24 * scale:
            return np.zeros(3)
    return x
