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

Cost: time and memory grow about linearly with the hull's size (a
40k-vertex hull: a few seconds, under 0.5 GB). Candidate pairs come from the
Gauss map (the hull's normal cones on the unit sphere) and its antipode: a
double normal lies in a cell of their overlay, and every cell has a corner
that is either a facet normal (paired with the support of the opposite
direction, found by climbing the hull's edges) or a crossing of two arcs
(found by walking each arc through the antipodal map's cells). The exact
tests then run on those candidates only, in blocks of at most
:data:`CHUNK_ENTRIES` entries. A vertex with thousands of edges (the apex of
a cone divided into thousands of sections) costs its degree for every arc
that crosses its cell; qhull itself is slow on such inputs.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError

log = logging.getLogger(__name__)

PAIR_KINDS = ("vertex-vertex", "vertex-face", "edge-edge", "edge-face", "face-face")

#: Entries (candidate pairs, or walks times neighbours) per vectorised block:
#: keeps the temporary arrays at tens of MB whatever the hull's size.
#: Tests shrink it to run the blocked paths on small hulls.
CHUNK_ENTRIES = 1 << 18

#: Extra room with which candidates are gathered beyond what the exact tests
#: accept: radians on the Gauss map, and a fraction of the hull's size for
#: support values. hull_topology merges triangles whose normals differ by up
#: to 1e-6 rad, so the Gauss map built from facet normals can be that far off
#: the edge-based cones of the exact tests; a candidate too many only costs
#: one exact test.
CANDIDATE_SLACK = 1e-5

#: Arcs ending at a facet normal whose opposite support is a face of at most
#: this many vertices are paired with all crease edges of that face: an arc
#: ending next to a corner of the antipodal Gauss map may cross the corner's
#: boundaries within rounding of its end, on either side. Bigger faces (a
#: finely divided cylinder's ends) rely on the walk, which avoids pairing
#: every arc at the corner with every boundary there.
CORNER_CELLS = 32

#: Above this many (facet vertex, opposite support vertex) combinations, a
#: facet's corner candidates are limited to the combinations whose sectors
#: meet (two big parallel faces would otherwise give a quadratic number).
CORNER_PRODUCT = 256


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
    triangles : (t, 3) int, optional
        The hull's triangles (qhull's, before merging), counter-clockwise
        about their outward normals. Their edges join every hull vertex,
        including any that lies inside a merged facet, which the crease
        edges miss.
    """

    vertices: np.ndarray
    facets: list
    normals: np.ndarray
    offsets: np.ndarray
    edges: np.ndarray
    edge_facets: np.ndarray
    neighbours: list
    triangles: np.ndarray | None = None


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
    corner = vertices[triangles[:, 0]]
    cross = _cross(vertices[triangles[:, 1]] - corner, vertices[triangles[:, 2]] - corner)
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
        triangles=triangles,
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
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ]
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

    Notes
    -----
    Time and memory grow about linearly with the hull's vertex count ``h``
    (a 40k-vertex hull needs a few hundred MB); no array has ``h**2``
    entries.
    """
    topo = hull_topology(points)
    scale = float(np.ptp(topo.vertices, axis=0).max())
    tol = tolerance * scale
    graph = _HullGraph.of(topo)
    supports = _supports(topo, graph, tol, CANDIDATE_SLACK * scale)
    crossings = np.concatenate(
        [_arc_crossings(topo, graph, supports, CANDIDATE_SLACK), _corner_crossings(topo, graph, supports)]
    )
    log.debug(
        "hull: %d vertices, %d facets, %d crease edges; %d arc crossings",
        len(topo.vertices),
        len(topo.facets),
        len(topo.edges),
        len(crossings),
    )
    pairs = (
        _vertex_vertex(topo, graph, supports, crossings, tolerance)
        + _facet_pairs(topo, supports, tol)
        + _edge_edge(topo, _meeting_arcs(topo, crossings), tolerance)
    )
    order = {kind: i for i, kind in enumerate(PAIR_KINDS)}
    pairs.sort(key=lambda p: (order[p.kind], round(p.separation / scale, 9), p.labels[0].element))
    return pairs


# -- blocked helpers ----------------------------------------------------------


def _blocks(weights):
    """Slices of consecutive items whose weights sum to at most :data:`CHUNK_ENTRIES` (at least one item each).

    Parameters
    ----------
    weights : (k,) int
        Entries each item will need (e.g. its vertex's degree).
    """
    ends = np.cumsum(np.asarray(weights, dtype=np.int64))
    start = 0
    while start < len(ends):
        base = ends[start - 1] if start else 0
        stop = max(int(np.searchsorted(ends, base + CHUNK_ENTRIES, side="right")), start + 1)
        yield slice(start, stop)
        start = stop


@dataclass(frozen=True)
class _Adjacency:
    """Vertex adjacency as compressed rows.

    Attributes
    ----------
    indptr : (n + 1,) int
    indices : (d,) int
        The neighbours of vertex ``k`` are ``indices[indptr[k]:indptr[k + 1]]``.
    """

    indptr: np.ndarray
    indices: np.ndarray

    @classmethod
    def from_triangles(cls, count: int, triangles) -> _Adjacency:
        """The edges of (t, 3) triangles over ``count`` vertices, each once per direction."""
        t = np.asarray(triangles, dtype=np.int64)
        directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]], t[:, [1, 0]], t[:, [2, 1]], t[:, [0, 2]]])
        keys = np.unique(directed[:, 0] * count + directed[:, 1])
        rows, cols = keys // count, keys % count
        return cls(np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=count))]), cols)

    @property
    def degree(self) -> np.ndarray:
        return np.diff(self.indptr)

    def expand(self, owners):
        """Every neighbour slot of every owner, grouped by owner.

        Parameters
        ----------
        owners : (k,) int
            Vertices.

        Returns
        -------
        item : (d,) int
            Index into ``owners`` of each slot.
        slot : (d,) int
            Index into ``indices`` (and into per-slot data such as edge directions).
        """
        counts = self.degree[owners]
        item = np.repeat(np.arange(len(owners)), counts)
        first = np.cumsum(counts) - counts
        slot = self.indptr[owners][item] + np.arange(len(item)) - first[item]
        return item, slot


@dataclass(frozen=True)
class _HullGraph:
    """The hull's graphs, for walks over it.

    Attributes
    ----------
    walk : _Adjacency
        Edges of the hull's triangles: every vertex is on them, and on a
        convex hull a vertex that no neighbour beats in some direction is a
        support vertex in that direction.
    walk_edge : (w,) int
        Index into ``topo.edges`` of each walk slot that is a crease edge,
        else -1 (a diagonal inside a merged facet).
    crease : _Adjacency
        Crease edges only: the boundaries of the normal cones.
    crease_edge : (d,) int
        Index into ``topo.edges`` of each crease slot.
    crease_units : (d, 3) float
        Unit vector from each vertex to each crease neighbour.
    normal_tree : scipy.spatial.cKDTree
        Mean facet normals of the vertices ``normal_ids``: a good first
        guess of the support vertex in a direction.
    normal_ids : (k,) int
    """

    walk: _Adjacency
    walk_edge: np.ndarray
    crease: _Adjacency
    crease_edge: np.ndarray
    crease_units: np.ndarray
    normal_tree: object
    normal_ids: np.ndarray

    @classmethod
    def of(cls, topo: HullTopology) -> _HullGraph:
        from scipy.spatial import cKDTree

        v, edges = topo.vertices, topo.edges
        n = len(v)
        triangles = topo.triangles if topo.triangles is not None else _fan(topo.facets)
        directed = np.concatenate([edges, edges[:, ::-1]])
        ids = np.concatenate([np.arange(len(edges)), np.arange(len(edges))])
        order = np.argsort(directed[:, 0], kind="stable")
        crease_ptr = np.concatenate([[0], np.cumsum(np.bincount(directed[:, 0], minlength=n))])
        crease = _Adjacency(crease_ptr, directed[order, 1])
        owner = directed[order, 0]
        units = v[crease.indices] - v[owner]
        units /= np.linalg.norm(units, axis=1, keepdims=True)
        sizes = np.array([len(f) for f in topo.facets])
        vertex_normal = np.zeros((n, 3))
        np.add.at(vertex_normal, np.concatenate(topo.facets), np.repeat(topo.normals, sizes, axis=0))
        length = np.linalg.norm(vertex_normal, axis=1)
        with_normal = np.flatnonzero(length > 0)  # vertices inside a merged facet have none
        tree = cKDTree(vertex_normal[with_normal] / length[with_normal, None])
        walk = _Adjacency.from_triangles(n, triangles)
        walk_keys = np.repeat(np.arange(n), walk.degree) * n + walk.indices  # ascending
        walk_edge = -np.ones(len(walk_keys), dtype=np.int64)
        crease_keys = directed[:, 0] * n + directed[:, 1]
        slots = np.searchsorted(walk_keys, crease_keys)
        known = walk_keys[np.minimum(slots, len(walk_keys) - 1)] == crease_keys  # crease edges are triangle edges
        walk_edge[slots[known]] = ids[known]
        return cls(walk, walk_edge, crease, ids[order], units, tree, with_normal)

    def guess(self, directions) -> np.ndarray:
        """(k,) vertices whose mean normal is closest to (k, 3) ``directions``."""
        _, nearest = self.normal_tree.query(directions)
        return self.normal_ids[nearest]


def _fan(facets) -> np.ndarray:
    """(t, 3) fan triangulation of polygons (for a HullTopology built without triangles)."""
    return np.array([(f[0], f[k], f[k + 1]) for f in facets for k in range(1, len(f) - 1)], dtype=np.int64)


def _group_max(values, counts):
    """(k,) maxima of consecutive groups of ``values`` with (k,) ``counts`` (all >= 1)."""
    return np.maximum.reduceat(values, np.cumsum(counts) - counts)


def _climb(vertices, walk: _Adjacency, directions, start) -> np.ndarray:
    """Support vertices by steepest ascent over the hull's edges.

    Parameters
    ----------
    vertices : (n, 3) float
    walk : _Adjacency
    directions : (k, 3) float
    start : (k,) int
        First guesses.

    Returns
    -------
    support : (k,) int
        A vertex maximising ``directions[i] @ vertices`` (no neighbour is
        strictly better: on a convex hull, a global maximum).
    """
    current = np.array(start, dtype=np.int64)
    value = np.einsum("ij,ij->i", directions, vertices[current])
    active = np.arange(len(current))
    while len(active):
        moved, targets, values = [], [], []
        for block in _blocks(walk.degree[current[active]]):
            ks = active[block]
            counts = walk.degree[current[ks]]
            item, slot = walk.expand(current[ks])
            w = walk.indices[slot]
            d = np.einsum("ij,ij->i", directions[ks[item]], vertices[w])
            best = _group_max(d, counts)
            better = best > value[ks]
            hit = np.flatnonzero((d == best[item]) & better[item])
            groups, first = np.unique(item[hit], return_index=True)
            moved.append(ks[groups])
            targets.append(w[hit[first]])
            values.append(best[groups])
        active = np.concatenate(moved)
        current[active] = np.concatenate(targets)
        value[active] = np.concatenate(values)
    return current


def _depth(topo: HullTopology, facets, vertices) -> np.ndarray:
    """(k,) distance of ``vertices[i]`` below the plane of ``facets[i]``."""
    return topo.offsets[facets] - np.einsum("ij,ij->i", topo.normals[facets], topo.vertices[vertices])


# -- supports of the facets' opposite directions --------------------------------


@dataclass(frozen=True)
class _Supports:
    """What lies deepest below each facet plane: the support in direction ``-normal``.

    Attributes
    ----------
    far : (f,) float
        Depth of the deepest vertex: the hull's width along the facet normal.
    nearest : (f,) int
        The deepest vertex (the lowest index among exact ties).
    count : (f,) int
        Vertices within ``tol`` of ``far``.
    tight_ptr : (f + 1,) int
    tight : (c,) int
        Those vertices, ascending, facet by facet.
    loose_ptr : (f + 1,) int
    loose : (l,) int
        The vertices within ``loose`` (a superset), for candidate pairs.
    """

    far: np.ndarray
    nearest: np.ndarray
    count: np.ndarray
    tight_ptr: np.ndarray
    tight: np.ndarray
    loose_ptr: np.ndarray
    loose: np.ndarray

    def support(self, f: int) -> np.ndarray:
        return self.tight[self.tight_ptr[f] : self.tight_ptr[f + 1]]


def _supports(topo: HullTopology, graph: _HullGraph, tol: float, loose: float) -> _Supports:
    """Deepest vertices below every facet plane, without the (facets x vertices) depth matrix.

    Each facet's search starts at the vertex whose mean facet normal is
    closest to the opposite direction, climbs the hull's edges to a deepest
    vertex (:func:`_climb`), then collects the vertices within ``loose`` of
    it by a breadth-first search: they form a cap of the hull, which its
    edges connect.

    Parameters
    ----------
    topo : HullTopology
    graph : _HullGraph
    tol : float
        Ties within this are support vertices (as in the strict tests).
    loose : float
        Vertices within this are kept for candidate pairs (``loose >= tol``).
    """
    walk = graph.walk
    n, nf = len(topo.vertices), len(topo.facets)
    current = _climb(topo.vertices, walk, -topo.normals, graph.guess(-topo.normals))
    value = _depth(topo, np.arange(nf), current)

    # breadth-first search of each facet's loose cap; far grows if a deeper vertex turns up
    far = value.copy()
    member_f, member_v, member_d = [np.arange(nf)], [current], [value]
    seen = set((np.arange(nf, dtype=np.int64) * n + current).tolist())
    frontier_f, frontier_v = np.arange(nf), current
    while len(frontier_f):
        new_f, new_v, new_d = [], [], []
        for block in _blocks(walk.degree[frontier_v]):
            fs, vs = frontier_f[block], frontier_v[block]
            item, slot = walk.expand(vs)
            ff, w = fs[item], walk.indices[slot]
            d = _depth(topo, ff, w)
            near = d > far[ff] - loose
            ff, w, d = ff[near], w[near], d[near]
            keys, first = np.unique(ff * n + w, return_index=True)
            fresh = np.fromiter((k not in seen for k in keys.tolist()), dtype=bool, count=len(keys))
            seen.update(keys[fresh].tolist())
            new_f.append(ff[first[fresh]])
            new_v.append(w[first[fresh]])
            new_d.append(d[first[fresh]])
        frontier_f, frontier_v, found = np.concatenate(new_f), np.concatenate(new_v), np.concatenate(new_d)
        np.maximum.at(far, frontier_f, found)
        member_f.append(frontier_f)
        member_v.append(frontier_v)
        member_d.append(found)
    mf, mv, md = np.concatenate(member_f), np.concatenate(member_v), np.concatenate(member_d)
    order = np.lexsort((mv, mf))
    mf, mv, md = mf[order], mv[order], md[order]
    keep = md > far[mf] - loose
    mf, mv, md = mf[keep], mv[keep], md[keep]
    tight = md > far[mf] - tol
    deepest = np.flatnonzero(md == far[mf])
    _, first = np.unique(mf[deepest], return_index=True)  # every facet has one: far is a member's depth
    return _Supports(
        far=far,
        nearest=mv[deepest[first]],
        count=np.bincount(mf[tight], minlength=nf),
        tight_ptr=np.searchsorted(mf[tight], np.arange(nf + 1)),
        tight=mv[tight],
        loose_ptr=np.searchsorted(mf, np.arange(nf + 1)),
        loose=mv,
    )


# -- Gauss-map arcs --------------------------------------------------------------


def _arc_crossings(topo: HullTopology, graph: _HullGraph, supports: _Supports, slack: float) -> np.ndarray:
    """Crease edges whose Gauss-map arc crosses the antipodal arc of another.

    The arc of crease edge ``e`` runs from the normal ``p`` of one of its
    facets to the normal of the other. Along it, the cell of the antipodal
    Gauss map holding the point is that of the vertex minimising
    ``x @ v``; the walk starts in the cell at ``p`` (a climb) and moves
    from cell to cell, through the boundary the arc leaves by first. Each
    boundary is the antipodal arc of an edge of the cell's vertex: the
    triangles' edges bound the cells of all vertices, also of those inside
    a merged facet (no crease edge); only crease edges are reported.
    The walk visits as many cells as the arc crosses, so the cost is linear
    in the size of the overlay, not quadratic in the number of arcs (long
    arcs converging on a big facet's normal, as on a finely divided
    cylinder, would make a proximity search quadratic).

    Parameters
    ----------
    topo : HullTopology
    graph : _HullGraph
    supports : _Supports
        The cell at an arc's start is its facet's support when that is
        unique (within ``loose``): no search, which matters at a vertex with
        thousands of edges (a cone's apex) that thousands of arcs start in.
    slack : float
        Boundaries the arc meets within this many radians of where it
        leaves a cell (near a corner of the overlay), or of its ends, are
        reported too: merged facets' normals can be that far off.

    Returns
    -------
    crossings : (k, 2) int
        ``(e, e2)``: the arc of ``topo.edges[e]`` meets the antipodal arc
        of ``topo.edges[e2]``; unordered, possibly repeated.
    """
    v, edges = topo.vertices, topo.edges
    count = len(edges)
    p = topo.normals[topo.edge_facets[:, 0]]
    q = topo.normals[topo.edge_facets[:, 1]]
    cos_theta = np.clip(np.einsum("ij,ij->i", p, q), -1.0, 1.0)
    theta = np.arccos(cos_theta)  # > 0: facets are merged below angle_tolerance
    u = q - cos_theta[:, None] * p  # unit tangent at p towards q: x(t) = cos t p + sin t u
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    # steps past each crossing, so that the walk always advances
    step = 1e-9 * theta

    def point(ids, t):
        return np.cos(t)[:, None] * p[ids] + np.sin(t)[:, None] * u[ids]

    ids = np.arange(count)
    t = step.copy()
    start_facet = topo.edge_facets[:, 0]
    cell = supports.nearest[start_facet].copy()
    # a tie at the start (the arc starts at a corner of the antipodal map): the cell just along the arc
    tied = ids[np.diff(supports.loose_ptr)[start_facet] > 1]
    if len(tied):
        guess = graph.guess(-point(tied, np.minimum(0.5 * theta[tied], 1e-3)))
        cell[tied] = _climb(v, graph.walk, -point(tied, t[tied]), guess)
    found = []
    active = ids
    first_round = True
    rounds = 0
    while len(active):
        next_e, next_t, next_guess = [], [], []
        for block in _blocks(graph.walk.degree[cell[active]]):
            es = active[block]
            j = cell[es]
            counts = graph.walk.degree[j]
            item, slot = graph.walk.expand(j)
            arc = es[item]
            w = graph.walk.indices[slot]
            d = v[w] - v[j[item]]
            # x(t) @ d = a cos t + b sin t = r cos(t - phi): the arc is on j's side while positive
            a, b = np.einsum("ij,ij->i", p[arc], d), np.einsum("ij,ij->i", u[arc], d)
            crossing = np.hypot(a, b) > 1e-12 * np.linalg.norm(d, axis=1)  # else the edges are parallel
            phi = np.arctan2(b, a)
            now = t[arc]
            since = now - step[arc]  # a corner passed a hair ago still counts
            down = np.where(crossing, since + np.mod(phi + 0.5 * np.pi - since, 2 * np.pi), np.inf)
            leave = np.minimum.reduceat(down, np.cumsum(counts) - counts)
            limit = np.minimum(leave, theta[es]) + slack
            hit = down <= limit[item]
            if first_round:  # boundaries entered just before the arc's start
                up = now + np.mod(phi - 0.5 * np.pi - now + np.pi, 2 * np.pi) - np.pi
                hit |= crossing & (up >= -slack) & (up <= now)
            hit &= graph.walk_edge[slot] >= 0
            found.append(np.column_stack([arc[hit], graph.walk_edge[slot[hit]]]))
            go = leave < theta[es]
            exits = np.flatnonzero((down == leave[item]) & go[item])
            groups, first = np.unique(item[exits], return_index=True)
            next_e.append(es[groups])
            next_t.append(np.maximum(leave[groups], t[es[groups]]) + step[es[groups]])
            next_guess.append(w[exits[first]])
        active = np.concatenate(next_e)
        t[active] = np.concatenate(next_t)
        cell[active] = _climb(v, graph.walk, -point(active, t[active]), np.concatenate(next_guess))
        first_round = False
        rounds += 1
        if rounds > count + 8:  # each round crosses a different boundary of every arc still walking
            raise GeometryError(
                f"convex hull: the Gauss-map walk did not finish after {rounds} steps (degenerate hull?)"
            )
    return np.concatenate(found) if found else np.zeros((0, 2), dtype=np.int64)


def _corner_crossings(topo: HullTopology, graph: _HullGraph, supports: _Supports) -> np.ndarray:
    """(k, 2) ``(e, e2)``: arc ``e`` ends at the normal of a facet whose opposite support holds crease edge ``e2``.

    Only supports of at most :data:`CORNER_CELLS` vertices (see there).
    """
    n = len(topo.vertices)
    sizes = np.diff(supports.loose_ptr)
    small = sizes <= CORNER_CELLS
    owner = np.repeat(np.arange(len(sizes)), sizes)
    keep = small[owner]
    cap_f, cap_v = owner[keep], supports.loose[keep]
    keys = cap_f * n + cap_v  # ascending: loose is sorted by facet, then vertex
    # crease edges with both ends in the same small cap
    item, slot = graph.crease.expand(cap_v)
    f, w = cap_f[item], graph.crease.indices[slot]
    where = np.minimum(np.searchsorted(keys, f * n + w), len(keys) - 1) if len(keys) else np.zeros(0, np.int64)
    inside = (keys[where] == f * n + w) if len(keys) else np.zeros(0, bool)
    pair_keys = np.unique(f[inside] * len(topo.edges) + graph.crease_edge[slot[inside]])
    facet_of, edge_of = pair_keys // len(topo.edges), pair_keys % len(topo.edges)
    counts = np.bincount(facet_of, minlength=len(sizes))
    ptr = np.concatenate([[0], np.cumsum(counts)])
    found = []
    for side in range(2):
        ends = topo.edge_facets[:, side]
        arc = np.repeat(np.arange(len(topo.edges)), counts[ends])
        first = np.cumsum(counts[ends]) - counts[ends]
        rank = np.arange(len(arc)) - first[np.repeat(np.arange(len(ends)), counts[ends])]
        found.append(np.column_stack([arc, edge_of[ptr[ends][np.repeat(np.arange(len(ends)), counts[ends])] + rank]]))
    return np.concatenate(found)


def _meeting_arcs(topo: HullTopology, crossings: np.ndarray) -> np.ndarray:
    """(k, 2) sorted pairs ``i < j`` of the crossings that pass the edge-edge prefilter.

    The prefilter: the arc of edge i and the antipode of arc j have
    midpoints at most the sum of their half-lengths (plus 1e-9) apart.
    """
    count = len(topo.edges)
    i, j = crossings[:, 0], crossings[:, 1]
    distinct = i != j
    keys = np.unique(np.minimum(i[distinct], j[distinct]) * count + np.maximum(i[distinct], j[distinct]))
    i, j = keys // count, keys % count
    n1, n2 = topo.normals[topo.edge_facets[:, 0]], topo.normals[topo.edge_facets[:, 1]]
    middle = n1 + n2
    middle /= np.linalg.norm(middle, axis=1, keepdims=True)
    half = 0.5 * np.arccos(np.clip(np.einsum("ij,ij->i", n1, n2), -1.0, 1.0))
    apart = np.arccos(np.clip(-np.einsum("ij,ij->i", middle[i], middle[j]), -1.0, 1.0))
    meet = apart <= half[i] + half[j] + 1e-9
    return np.column_stack([i[meet], j[meet]])


# -- vertex-vertex ---------------------------------------------------------------


def _vertex_vertex(
    topo: HullTopology, graph: _HullGraph, supports: _Supports, crossings: np.ndarray, tolerance: float
) -> list[ElementPair]:
    """Double normals among the candidate vertex pairs.

    A double normal ``(u, v)`` has ``u - v`` inside the normal cone of ``u``
    and ``v - u`` inside that of ``v``: its direction lies in a cell of the
    overlay of the Gauss map and its antipode. Each cell has a corner that
    is a facet normal (candidates: the facet's vertices with the support of
    the opposite direction) or a crossing of two arcs (candidates: the ends
    of the two edges), so these candidates hold every double normal.
    """
    v = topo.vertices
    n = len(v)
    crease, units = graph.crease, graph.crease_units
    keys = [_corner_candidates(topo, supports)]
    ends_i, ends_j = topo.edges[crossings[:, 0]], topo.edges[crossings[:, 1]]
    for a in range(2):
        for b in range(2):
            keys.append(_pair_keys(ends_i[:, a], ends_j[:, b], n))
    keys = np.unique(np.concatenate(keys))
    i, j = keys // n, keys % n
    # a vertex without crease edges (inside a merged facet) has no full normal cone
    usable = (crease.degree[i] > 0) & (crease.degree[j] > 0)
    i, j = i[usable], j[usable]
    log.debug("vertex-vertex: %d candidate pairs of %d vertices", len(i), n)

    kept = []
    for block in _blocks(crease.degree[i] + crease.degree[j]):
        bi, bj = i[block], j[block]
        d = v[bi] - v[bj]
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        # d in int N(v_i): d . (w - v_i) < 0 for every neighbour w of i; -d in int N(v_j)
        item, slot = crease.expand(bi)
        inside_i = _group_max(np.einsum("pk,pk->p", d[item], units[slot]), crease.degree[bi]) < -tolerance
        item, slot = crease.expand(bj)
        inside_j = _group_max(np.einsum("pk,pk->p", -d[item], units[slot]), crease.degree[bj]) < -tolerance
        kept.append(np.flatnonzero(inside_i & inside_j) + block.start)
    keep = np.concatenate(kept) if kept else np.zeros(0, dtype=np.int64)
    a, b = i[keep], j[keep]
    direction = v[b] - v[a]
    first = _labels(v[a], direction, a[:, None])
    second = _labels(v[b], -direction, b[:, None])
    lengths = np.linalg.norm(direction, axis=1)
    return [ElementPair("vertex-vertex", float(lengths[k]), (first[k], second[k])) for k in range(len(keep))]


def _pair_keys(a, b, n: int) -> np.ndarray:
    """Keys ``min * n + max`` of the vertex pairs ``(a[k], b[k])`` with ``a[k] != b[k]``."""
    a, b = np.asarray(a, dtype=np.int64), np.asarray(b, dtype=np.int64)
    distinct = a != b
    a, b = a[distinct], b[distinct]
    return np.minimum(a, b) * n + np.maximum(a, b)


def _corner_candidates(topo: HullTopology, supports: _Supports) -> np.ndarray:
    """Keys of (vertex of facet f, support vertex opposite f) pairs, over all facets.

    Up to :data:`CORNER_PRODUCT` combinations per facet, all of them;
    beyond (two big parallel faces), only those whose sectors at the
    corner meet (:func:`_sector_pairs`).
    """
    n = len(topo.vertices)
    sizes = np.array([len(f) for f in topo.facets], dtype=np.int64)
    caps = np.diff(supports.loose_ptr)
    product = sizes * caps
    small = np.flatnonzero(product <= CORNER_PRODUCT)
    keys = []
    facet_ptr = np.concatenate([[0], np.cumsum(sizes)])
    corners = np.concatenate(topo.facets)
    for block in _blocks(product[small]):
        fs = small[block]
        # one row per (facet, facet vertex, cap vertex): facet vertex k of cap entry e
        entry = np.repeat(np.arange(len(fs)), product[fs])
        first = np.cumsum(product[fs]) - product[fs]
        rank = np.arange(len(entry)) - first[entry]
        facet_vertex = corners[facet_ptr[fs][entry] + rank // caps[fs][entry]]
        cap_vertex = supports.loose[supports.loose_ptr[fs][entry] + rank % caps[fs][entry]]
        keys.append(_pair_keys(facet_vertex, cap_vertex, n))
    for f in np.flatnonzero(product > CORNER_PRODUCT):
        cap = supports.loose[supports.loose_ptr[f] : supports.loose_ptr[f + 1]]
        ka, kb = _sector_pairs(topo, f, cap)
        keys.append(_pair_keys(topo.facets[f][ka], cap[kb], n))
    return np.concatenate(keys) if keys else np.zeros(0, dtype=np.int64)


def _sector_pairs(topo: HullTopology, f: int, cap: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(facet vertex, cap vertex) index pairs whose cells meet near the facet normal.

    Near ``n_f`` the cell of facet vertex ``a`` is the 2-D normal cone of
    ``a`` in the facet polygon, and the antipodal cell of cap vertex ``c``
    is minus the 2-D normal cone of ``c`` in the cap's polygon (both in the
    facet's plane): two cyclic partitions of the circle of directions, whose
    overlapping sectors (widened by :data:`CANDIDATE_SLACK`) are found by a
    sorted search. Cap vertices that are not corners of the cap's polygon
    (near-ties) are paired with every facet vertex.

    Returns
    -------
    facet_index, cap_index : (k,) int
        Indices into ``topo.facets[f]`` and ``cap``.
    """
    from scipy.spatial import ConvexHull, QhullError

    facet = topo.facets[f]

    def everything():
        return np.repeat(np.arange(len(facet)), len(cap)), np.tile(np.arange(len(cap)), len(facet))

    basis = topo_basis(topo.normals[f])
    polygon = topo.vertices[facet] @ basis.T  # counter-clockwise: topo_basis is right-handed about the normal
    points = topo.vertices[cap] @ basis.T
    if len(cap) < 3:
        return everything()
    try:
        corners = ConvexHull(points).vertices  # counter-clockwise in 2-D
    except (QhullError, ValueError):  # the cap is an edge (collinear points)
        return everything()

    def sector_starts(ring):
        """Angle at which each ring vertex's 2-D normal cone starts: the outward normal of its incoming edge."""
        incoming = ring - np.roll(ring, 1, axis=0)
        return np.arctan2(-incoming[:, 0], incoming[:, 1])

    two_pi = 2 * np.pi
    starts = np.mod(sector_starts(polygon), two_pi)
    order = np.argsort(starts, kind="stable")
    sorted_starts = starts[order]
    doubled = np.concatenate([sorted_starts, sorted_starts + two_pi])
    ring = points[corners]
    begin = sector_starts(ring)
    width = np.mod(np.roll(begin, -1) - begin, two_pi)
    low = np.mod(begin + np.pi - CANDIDATE_SLACK, two_pi)  # minus the cone: turned by pi
    span = np.minimum(width + 2 * CANDIDATE_SLACK, two_pi)
    # the facet sector holding `low`, then every facet sector starting within the span
    holder = (np.searchsorted(sorted_starts, low, side="right") - 1) % len(order)
    count = np.searchsorted(doubled, low + span, side="right") - np.searchsorted(doubled, low, side="right")
    count = np.minimum(count, len(order) - 1) + 1
    item = np.repeat(np.arange(len(corners)), count)
    step = np.arange(len(item)) - (np.cumsum(count) - count)[item]
    facet_index = order[(holder[item] + step) % len(order)]
    cap_index = corners[item]
    inner = np.setdiff1d(np.arange(len(cap)), corners)
    if len(inner):
        facet_index = np.concatenate([facet_index, np.repeat(np.arange(len(facet)), len(inner))])
        cap_index = np.concatenate([cap_index, np.tile(inner, len(facet))])
    return facet_index, cap_index


# -- facet pairs -----------------------------------------------------------------


def _inside_polygon(point, polygon_points, normal, tol) -> bool:
    """Strictly inside a convex planar polygon (counter-clockwise about ``normal``)?"""
    nxt = np.roll(polygon_points, -1, axis=0)
    side = _cross(nxt - polygon_points, point - polygon_points) @ normal
    return bool((side > tol).all())


def _facet_pairs(topo: HullTopology, supports: _Supports, tol: float) -> list[ElementPair]:
    """Vertex–face pairs, and the degenerate edge–face / face–face width pairs."""
    v = topo.vertices
    far, nearest, support_count = supports.far, supports.nearest, supports.count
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
        inside[simple] = np.min(sides, axis=0) > tol * far[simple]
    for f in np.where((support_count == 1) & ~triangular)[0]:
        inside[f] = _inside_polygon(feet[f], v[topo.facets[f]], topo.normals[f], tol * far[f])
    vf = np.where(inside)[0]
    pairs = []
    if len(vf):
        first = _labels(v[nearest[vf]], topo.normals[vf], nearest[vf][:, None])
        second = _labels(feet[vf], -topo.normals[vf], [tuple(topo.facets[f]) for f in vf])
        pairs += [ElementPair("vertex-face", float(far[f]), (first[k], second[k])) for k, f in enumerate(vf)]
    pairs += _degenerate_facet_pairs(topo, np.where(support_count > 1)[0], supports, tol)
    return pairs


def _degenerate_facet_pairs(topo: HullTopology, facets, supports: _Supports, tol: float) -> list[ElementPair]:
    """Facets whose antipodal element is a parallel edge (edge-face) or facet (face-face)."""
    import shapely

    v = topo.vertices
    far = supports.far
    found = []  # (kind, facet, support, point on the far element, point on the face)
    seen_face_face = set()
    for f in facets:
        facet, n_f = topo.facets[f], topo.normals[f]
        support = supports.support(f)
        kind = "edge-face" if len(support) == 2 else "face-face"
        if kind == "face-face":
            # each parallel pair of faces once; checked before any geometry, which is most of the cost
            key = frozenset([frozenset(facet.tolist()), frozenset(support.tolist())])
            if key in seen_face_face:
                continue
            seen_face_face.add(key)
        basis = topo_basis(n_f)
        face_2d = shapely.Polygon(v[facet] @ basis.T)
        far_2d = v[support] @ basis.T
        if kind == "face-face":
            overlap = face_2d.intersection(shapely.MultiPoint(far_2d).convex_hull)
            if overlap.is_empty or overlap.area <= tol * tol:
                continue
        else:
            overlap = face_2d.intersection(shapely.LineString(far_2d))
            if overlap.is_empty or overlap.length <= tol:
                continue
        center_2d = np.asarray(overlap.centroid.coords[0])
        on_face = center_2d @ basis + topo.offsets[f] * n_f
        found.append((kind, f, support, on_face - far[f] * n_f, on_face))
    # frames are computed row by row: one call per kind gives the same labels as one call per pair
    labels = {}
    for kind in ("edge-face", "face-face"):
        rows = [item for item in found if item[0] == kind]
        if not rows:
            continue
        points = np.array([p for _, _, _, on_far, on_face in rows for p in (on_far, on_face)])
        inward = np.array([m for _, f, _, _, _ in rows for m in (topo.normals[f], -topo.normals[f])])
        elements = [e for _, f, support, _, _ in rows for e in (tuple(support), tuple(topo.facets[f]))]
        hints = None
        if kind == "edge-face":
            hints = np.array([h for _, _, support, _, _ in rows for h in 2 * [v[support[1]] - v[support[0]]]])
        made = _labels(points, inward, elements, hints)
        labels.update({id(item): (made[2 * k], made[2 * k + 1]) for k, item in enumerate(rows)})
    return [ElementPair(item[0], float(far[item[1]]), labels[id(item)]) for item in found]


def topo_basis(normal) -> np.ndarray:
    """(2, 3) orthonormal basis of the plane perpendicular to ``normal``."""
    hint = np.array([1.0, 0, 0]) if abs(normal[0]) < 0.9 else np.array([0, 1.0, 0])
    x = hint - normal * (hint @ normal)
    x /= np.linalg.norm(x)
    return np.vstack([x, _cross(normal[None], x[None])[0]])


# -- edge-edge -------------------------------------------------------------------


def _edge_edge(topo: HullTopology, meet: np.ndarray, tolerance: float) -> list[ElementPair]:
    """Edge-edge width pairs among the (k, 2) crease-edge pairs ``meet`` whose arcs may cross."""
    pairs = []
    for block in _blocks(np.ones(len(meet), dtype=np.int64)):
        pairs += _edge_edge_block(topo, meet[block, 0], meet[block, 1], tolerance)
    return pairs


def _edge_edge_block(topo: HullTopology, i: np.ndarray, j: np.ndarray, tolerance: float) -> list[ElementPair]:
    v, edges = topo.vertices, topo.edges
    a, b = v[edges[:, 0]], v[edges[:, 1]]
    n1, n2 = topo.normals[topo.edge_facets[:, 0]], topo.normals[topo.edge_facets[:, 1]]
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
