"""Antipodal element pairs of a convex hull (the whole-arm grasping paper's Algorithm 1).

A pair of hull elements is *antipodal* when parallel support planes touch
the hull at them. The pairs that matter for two-effector cages are the
critical points of the distance between the two support planes:

- **vertex–vertex**: double normals ``(u, v)``: ``u - v`` lies strictly inside
  the normal cone of ``u`` and ``v - u`` inside that of ``v``. These are the
  local maxima of the distance between antipodal vertices; the diameter is
  one of them.
- **vertex–face**: a facet ``F`` and the unique vertex ``u`` farthest from
  it, whose foot on ``F``'s plane lies strictly inside ``F``: the width in
  direction ``n_F`` is then a local minimum.
- **edge–edge**: two crease edges whose common perpendicular ``n`` lies
  strictly inside both edges' normal arcs (``n`` for one, ``-n`` for the
  other) and whose feet lie strictly inside both edges: a local minimum of
  the width.

Degenerate width pairs, where the antipodal element of a facet is a
parallel edge or facet (a box's opposite faces), are reported as
``edge-face`` and ``face-face``.

Every pair carries a *label*: one frame per contact, at the contact point,
with z along the inward contact normal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError

PAIR_KINDS = ("vertex-vertex", "vertex-face", "edge-edge", "edge-face", "face-face")


@dataclass(frozen=True)
class ContactLabel:
    """One side of an element pair.

    Attributes
    ----------
    point : (3,) float
        Contact point on the hull.
    normal : (3,) float
        Unit inward normal (into the object).
    frame : (4, 4) float
        Origin at ``point``, z along ``normal``; x along the element's edge
        for edges, else an arbitrary perpendicular.
    element : tuple of int
        Hull vertex indices of the element (1 vertex, 2 for an edge, the
        facet's vertices).
    """

    point: np.ndarray
    normal: np.ndarray
    frame: np.ndarray
    element: tuple


@dataclass(frozen=True)
class ElementPair:
    """An antipodal element pair.

    Attributes
    ----------
    kind : str
        One of :data:`PAIR_KINDS`.
    separation : float
        Distance between the two contact points (the pair's length).
    labels : tuple of ContactLabel
        ``(first, second)``; for ``vertex-face`` the vertex first.
    """

    kind: str
    separation: float
    labels: tuple

    @property
    def direction(self) -> np.ndarray:
        """Unit vector from the first contact to the second."""
        return self.labels[0].normal.copy()


@dataclass(frozen=True)
class HullTopology:
    """A convex hull with coplanar triangles merged into facets.

    Attributes
    ----------
    vertices : (n, 3) float
    facets : list of (k,) int arrays
        Vertex indices of each facet, counter-clockwise about its normal.
    normals : (f, 3) float
        Outward unit normals of the facets.
    offsets : (f,) float
        ``normals @ x == offsets`` on each facet plane.
    edges : (e, 2) int
        Crease edges (between two different facets).
    edge_facets : (e, 2) int
        The two facets of each crease edge.
    neighbours : list of (k,) int arrays
        Vertices joined to each vertex by a crease edge.
    """

    vertices: np.ndarray
    facets: list
    normals: np.ndarray
    offsets: np.ndarray
    edges: np.ndarray
    edge_facets: np.ndarray
    neighbours: list


def hull_topology(points, angle_tolerance: float = 1e-6) -> HullTopology:
    """Convex hull of points (qhull), with coplanar triangles merged.

    Parameters
    ----------
    points : (n, 3) float
    angle_tolerance : float
        Triangles whose normals differ by less than this (radians) and share
        an edge are one facet.
    """
    from scipy.spatial import ConvexHull, QhullError

    points = np.asarray(points, dtype=np.float64)
    try:
        hull = ConvexHull(points)
    except (QhullError, ValueError) as exc:
        raise GeometryError(f"convex hull failed (flat or degenerate points?): {exc}") from None
    used = np.unique(hull.simplices)
    remap = -np.ones(len(points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    vertices = points[used]
    triangles = remap[hull.simplices]
    normals = hull.equations[:, :3]
    # orient every triangle counter-clockwise about its outward normal
    cross = _cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]], vertices[triangles[:, 2]] - vertices[triangles[:, 0]])
    flip = np.einsum("ij,ij->i", cross, normals) < 0
    triangles[flip] = triangles[flip][:, [0, 2, 1]]

    # union-find over triangles sharing an edge with (nearly) the same plane
    parent = np.arange(len(triangles))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    edge_owner: dict[tuple, list] = {}
    for t, tri in enumerate(triangles):
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            edge_owner.setdefault((min(a, b), max(a, b)), []).append(t)
    cos_tol = np.cos(angle_tolerance)
    for owners in edge_owner.values():
        if len(owners) == 2 and float(normals[owners[0]] @ normals[owners[1]]) > cos_tol:
            ra, rb = find(owners[0]), find(owners[1])
            if ra != rb:
                parent[ra] = rb
    roots = np.array([find(t) for t in range(len(triangles))])
    facet_ids = {r: k for k, r in enumerate(dict.fromkeys(roots.tolist()))}
    triangle_facet = np.array([facet_ids[r] for r in roots])
    facet_normals = np.zeros((len(facet_ids), 3))
    for t, f in enumerate(triangle_facet):
        facet_normals[f] += normals[t] * np.linalg.norm(cross[t])
    facet_normals /= np.linalg.norm(facet_normals, axis=1, keepdims=True)

    crease_edges, crease_facets = [], []
    boundary: dict[int, list] = {f: [] for f in range(len(facet_ids))}
    for (a, b), owners in edge_owner.items():
        fa, fb = triangle_facet[owners[0]], triangle_facet[owners[-1]]
        if fa != fb:
            crease_edges.append((a, b))
            crease_facets.append((fa, fb))
            boundary[fa].append((a, b))
            boundary[fb].append((a, b))
    facets = []
    counts = np.bincount(triangle_facet, minlength=len(facet_ids))
    first_triangle = {f: t for t, f in reversed(list(enumerate(triangle_facet)))}
    for f in range(len(facet_ids)):
        if counts[f] == 1:  # a lone triangle is already counter-clockwise
            facets.append(triangles[first_triangle[f]].copy())
            continue
        ids = np.unique(np.array(boundary[f]).ravel()) if boundary[f] else np.unique(triangles[triangle_facet == f])
        facets.append(_ccw(vertices, ids, facet_normals[f]))
    offsets = np.array([facet_normals[f] @ vertices[facets[f][0]] for f in range(len(facets))])
    edges = np.array(crease_edges, dtype=np.int64).reshape(-1, 2)
    neighbours = [[] for _ in range(len(vertices))]
    for a, b in edges:
        neighbours[a].append(b)
        neighbours[b].append(a)
    return HullTopology(
        vertices=vertices,
        facets=facets,
        normals=facet_normals,
        offsets=offsets,
        edges=edges,
        edge_facets=np.array(crease_facets, dtype=np.int64).reshape(-1, 2),
        neighbours=[np.array(n, dtype=np.int64) for n in neighbours],
    )


def _ccw(vertices, ids, normal):
    """Facet vertex ids sorted counter-clockwise about ``normal``."""
    pts = vertices[ids]
    center = pts.mean(axis=0)
    x = pts[0] - center
    x -= normal * (x @ normal)
    x /= np.linalg.norm(x)
    y = _cross(normal[None], x[None])[0]
    angles = np.arctan2((pts - center) @ y, (pts - center) @ x)
    return ids[np.argsort(angles)]


def _cross(a, b):
    """Row-wise cross product of (k, 3) arrays (numpy.cross is slow on small inputs)."""
    return np.column_stack(
        [a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2], a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]]
    )


def _frames(points, normals, x_hints=None) -> np.ndarray:
    """(k, 4, 4) frames at ``points`` with z along ``normals`` and x along ``x_hints`` where given."""
    points = np.atleast_2d(np.asarray(points, dtype=np.float64))
    z = np.atleast_2d(np.asarray(normals, dtype=np.float64))
    z = z / np.linalg.norm(z, axis=1, keepdims=True)
    fallback = np.where(np.abs(z[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    hints = fallback if x_hints is None else np.atleast_2d(np.asarray(x_hints, dtype=np.float64))
    x = hints - z * np.einsum("ij,ij->i", hints, z)[:, None]
    norm = np.linalg.norm(x, axis=1)
    bad = norm < 1e-9 * np.maximum(np.linalg.norm(hints, axis=1), 1e-300)
    if bad.any():
        x[bad] = fallback[bad] - z[bad] * np.einsum("ij,ij->i", fallback[bad], z[bad])[:, None]
        norm = np.linalg.norm(x, axis=1)
    x /= norm[:, None]
    frames = np.tile(np.eye(4), (len(points), 1, 1))
    frames[:, :3, 0], frames[:, :3, 1], frames[:, :3, 2], frames[:, :3, 3] = x, _cross(z, x), z, points
    return frames


def _labels(points, inward, elements, x_hints=None) -> list[ContactLabel]:
    inward = np.atleast_2d(np.asarray(inward, dtype=np.float64))
    inward = inward / np.linalg.norm(inward, axis=1, keepdims=True)
    frames = _frames(points, inward, x_hints)
    return [
        ContactLabel(frames[k, :3, 3].copy(), inward[k], frames[k], tuple(int(i) for i in elements[k]))
        for k in range(len(frames))
    ]


def element_pairs(points, tolerance: float = 1e-9) -> list[ElementPair]:
    """All antipodal element pairs of the convex hull of ``points``.

    Parameters
    ----------
    points : (n, 3) float
        Mesh vertices (only the hull matters).
    tolerance : float
        Relative tolerance of the strict-interior tests.

    Returns
    -------
    pairs : list of ElementPair
        Sorted by kind (in :data:`PAIR_KINDS` order), then by separation.
    """
    topo = hull_topology(points)
    scale = float(np.ptp(topo.vertices, axis=0).max())
    tol = tolerance * scale
    pairs = _vertex_vertex(topo, tolerance) + _facet_pairs(topo, tol) + _edge_edge(topo, tolerance)
    order = {kind: i for i, kind in enumerate(PAIR_KINDS)}
    pairs.sort(key=lambda p: (order[p.kind], round(p.separation / scale, 9), p.labels[0].element))
    return pairs


def _vertex_vertex(topo: HullTopology, tolerance: float) -> list[ElementPair]:
    v = topo.vertices
    n = len(v)
    width = max(len(nb) for nb in topo.neighbours)
    padded = np.array([np.pad(nb, (0, width - len(nb)), constant_values=nb[0]) for nb in topo.neighbours])
    # unit directions from each vertex to its neighbours: (n, width, 3)
    to_neighbours = v[padded] - v[:, None, :]
    to_neighbours /= np.linalg.norm(to_neighbours, axis=2, keepdims=True)
    i, j = np.triu_indices(n, 1)
    d = v[i] - v[j]
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    # d in int N(v_i): d . (w - v_i) < 0 for every neighbour w of i; -d in int N(v_j)
    inside_i = (np.einsum("pk,pwk->pw", d, to_neighbours[i]) < -tolerance).all(axis=1)
    inside_j = (np.einsum("pk,pwk->pw", -d, to_neighbours[j]) < -tolerance).all(axis=1)
    keep = np.where(inside_i & inside_j)[0]
    a, b = i[keep], j[keep]
    direction = v[b] - v[a]
    first = _labels(v[a], direction, a[:, None])
    second = _labels(v[b], -direction, b[:, None])
    lengths = np.linalg.norm(direction, axis=1)
    return [ElementPair("vertex-vertex", float(lengths[k]), (first[k], second[k])) for k in range(len(keep))]


def _inside_polygon(point, polygon_points, normal, tol) -> bool:
    """Strictly inside a convex planar polygon (counter-clockwise about ``normal``)?"""
    nxt = np.roll(polygon_points, -1, axis=0)
    side = _cross(nxt - polygon_points, point - polygon_points) @ normal
    return bool((side > tol).all())


def _facet_pairs(topo: HullTopology, tol: float) -> list[ElementPair]:
    """Vertex–face pairs, and the degenerate edge–face / face–face width pairs."""
    v = topo.vertices
    depth = topo.offsets[:, None] - topo.normals @ v.T  # (f, n): distance of each vertex below each facet plane
    far = depth.max(axis=1)
    support_count = (depth > far[:, None] - tol).sum(axis=1)
    nearest = depth.argmax(axis=1)
    feet = v[nearest] + far[:, None] * topo.normals
    inside = np.zeros(len(topo.facets), dtype=bool)
    triangular = np.array([len(f) == 3 for f in topo.facets])
    simple = np.where((support_count == 1) & triangular)[0]
    if len(simple):  # vectorised strict point-in-triangle test
        tri = np.array([topo.facets[f] for f in simple])
        corners = v[tri]
        point = feet[simple]
        normal = topo.normals[simple]
        sides = []
        for k in range(3):
            edge = corners[:, (k + 1) % 3] - corners[:, k]
            sides.append(np.einsum("ij,ij->i", _cross(edge, point - corners[:, k]), normal))
        inside[simple] = (np.min(sides, axis=0) > tol * far[simple])
    for f in np.where((support_count == 1) & ~triangular)[0]:
        inside[f] = _inside_polygon(feet[f], v[topo.facets[f]], topo.normals[f], tol * far[f])
    vf = np.where(inside)[0]
    pairs = []
    if len(vf):
        first = _labels(v[nearest[vf]], topo.normals[vf], nearest[vf][:, None])
        second = _labels(feet[vf], -topo.normals[vf], [tuple(topo.facets[f]) for f in vf])
        pairs += [ElementPair("vertex-face", float(far[f]), (first[k], second[k])) for k, f in enumerate(vf)]
    pairs += _degenerate_facet_pairs(topo, np.where(support_count > 1)[0], depth, far, tol)
    return pairs


def _degenerate_facet_pairs(topo, facets, depth, far, tol) -> list[ElementPair]:
    """Facets whose antipodal element is a parallel edge (edge-face) or facet (face-face)."""
    import shapely

    v = topo.vertices
    pairs = []
    seen_face_face = set()
    for f in facets:
        facet, n_f = topo.facets[f], topo.normals[f]
        support = np.where(depth[f] > far[f] - tol)[0]
        basis = topo_basis(n_f)
        face_2d = shapely.Polygon(v[facet] @ basis.T)
        far_2d = v[support] @ basis.T
        kind = "edge-face" if len(support) == 2 else "face-face"
        if kind == "face-face":
            key = frozenset([frozenset(facet.tolist()), frozenset(support.tolist())])
            if key in seen_face_face:
                continue
            seen_face_face.add(key)
            overlap = face_2d.intersection(shapely.MultiPoint(far_2d).convex_hull)
            if overlap.is_empty or overlap.area <= tol * tol:
                continue
        else:
            overlap = face_2d.intersection(shapely.LineString(far_2d))
            if overlap.is_empty or overlap.length <= tol:
                continue
        center_2d = np.asarray(overlap.centroid.coords[0])
        on_face = center_2d @ basis + topo.offsets[f] * n_f
        on_far = on_face - far[f] * n_f
        hint = v[support[1]] - v[support[0]] if kind == "edge-face" else None
        labels = _labels([on_far, on_face], [n_f, -n_f], [tuple(support), tuple(facet)], None if hint is None else [hint, hint])
        pairs.append(ElementPair(kind, float(far[f]), tuple(labels)))
    return pairs


def topo_basis(normal) -> np.ndarray:
    """(2, 3) orthonormal basis of the plane perpendicular to ``normal``."""
    hint = np.array([1.0, 0, 0]) if abs(normal[0]) < 0.9 else np.array([0, 1.0, 0])
    x = hint - normal * (hint @ normal)
    x /= np.linalg.norm(x)
    return np.vstack([x, _cross(normal[None], x[None])[0]])


def _edge_edge(topo: HullTopology, tolerance: float) -> list[ElementPair]:
    v, edges = topo.vertices, topo.edges
    if len(edges) < 2:
        return []
    a, b = v[edges[:, 0]], v[edges[:, 1]]
    n1, n2 = topo.normals[topo.edge_facets[:, 0]], topo.normals[topo.edge_facets[:, 1]]
    # Gauss-map prefilter: edge i's normal arc and the antipode of edge j's arc
    # must meet, so their midpoints are at most the sum of half-angles apart.
    middle = n1 + n2
    middle /= np.linalg.norm(middle, axis=1, keepdims=True)
    half = 0.5 * np.arccos(np.clip(np.einsum("ij,ij->i", n1, n2), -1.0, 1.0))
    apart = np.arccos(np.clip(-(middle @ middle.T), -1.0, 1.0))
    meet = apart <= half[:, None] + half[None, :] + 1e-9
    i, j = np.nonzero(np.triu(meet, 1))
    ei, ej = edges[i], edges[j]
    share = (ei[:, 0] == ej[:, 0]) | (ei[:, 0] == ej[:, 1]) | (ei[:, 1] == ej[:, 0]) | (ei[:, 1] == ej[:, 1])
    i, j = i[~share], j[~share]
    da, db = b[i] - a[i], b[j] - a[j]
    normal = _cross(da, db)
    length = np.linalg.norm(normal, axis=1)
    lengths = np.linalg.norm(da, axis=1) * np.linalg.norm(db, axis=1)
    ok = length > 1e-9 * lengths  # not parallel
    i, j, da, db, normal, length = i[ok], j[ok], da[ok], db[ok], normal[ok], length[ok]
    normal /= length[:, None]
    # orient the normal outward at edge i (from edge j towards edge i)
    sign = np.sign(np.einsum("ij,ij->i", normal, a[i] - a[j]))
    normal *= np.where(sign == 0, 1.0, sign)[:, None]

    def in_arc(nvec, e):
        """Strictly between the outward normals of the two facets of edge e."""
        p, q = n1[e], n2[e]
        pq = np.einsum("ij,ij->i", p, q)
        gram = 1.0 - pq * pq
        s, t = np.einsum("ij,ij->i", nvec, p), np.einsum("ij,ij->i", nvec, q)
        alpha = (s - pq * t) / np.where(gram > 0, gram, 1.0)
        beta = (t - pq * s) / np.where(gram > 0, gram, 1.0)
        return (alpha > tolerance) & (beta > tolerance) & (gram > 0)

    arc = in_arc(normal, i) & in_arc(-normal, j)
    i, j, da, db, normal = i[arc], j[arc], da[arc], db[arc], normal[arc]
    # feet of the common perpendicular: a_i + s da = a_j + t db + h n
    r = a[j] - a[i]
    dd = np.einsum("ij,ij->i", da, db)
    aa, bb = np.einsum("ij,ij->i", da, da), np.einsum("ij,ij->i", db, db)
    ra, rb = np.einsum("ij,ij->i", r, da), np.einsum("ij,ij->i", r, db)
    den = aa * bb - dd * dd
    s = (ra * bb - rb * dd) / den
    t = (ra * dd - rb * aa) / den
    feet = (s > tolerance) & (s < 1 - tolerance) & (t > tolerance) & (t < 1 - tolerance)
    keep = np.where(feet)[0]
    p_i = a[i[keep]] + s[keep, None] * da[keep]
    p_j = a[j[keep]] + t[keep, None] * db[keep]
    first = _labels(p_i, -normal[keep], edges[i[keep]], da[keep])
    second = _labels(p_j, normal[keep], edges[j[keep]], db[keep])
    lengths = np.linalg.norm(p_i - p_j, axis=1)
    return [ElementPair("edge-edge", float(lengths[k]), (first[k], second[k])) for k in range(len(keep))]
