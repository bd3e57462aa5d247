r"""Exact planar free-space oracle for a polygon among discs, with a stated error bracket.

Setting
-------
The object is a polygon ``P`` in its own frame (reference point at the
origin). At pose ``(x, y, θ)`` it occupies ``t + R(θ) P`` with ``t = (x, y)``.
It collides with the disc ``D(c, r)`` when their interiors overlap, i.e. when
``dist(c, t + R(θ) P) < r``, i.e. when ``t`` lies in the open C-obstacle
``c + R(θ)(-P) ⊕ B(r)`` (``B(r)`` the open disc of radius ``r``); touching is
allowed. The object *escapes* when a collision-free path joins the start
pose to poses arbitrarily far away. Lengths are in any one unit.

Yaw slices ``θ_k = θ0 + kΔ``, ``k = 0..n-1``, ``n = ceil(2π / yaw_step)`` and
``Δ = 2π / n``. In each slice the free set is a large box (containing every
obstacle with a margin) minus the union of the polygonal C-obstacles; its
connected components are the nodes of a graph, and the component touching
the box's boundary is the *outer* one: from there the object translates away.

Rotation error
    Every point ``p`` of ``P`` has ``|p| <= R_max`` (the largest vertex distance
    from the origin), so for ``|θ - θ'| <= Δ``,
    ``|R(θ)p - R(θ')p| = 2|p| sin(|θ - θ'| / 2) <= ε := 2 R_max sin(Δ / 2)`` and
    ``dist(c, t + R(θ)P)`` changes by at most ``ε``.

Polygonal offsets (exact enclosures)
    ``Q ⊕ B̄(ρ) = Q ∪ ⋃_edges rect(e, ρ) ∪ ⋃_vertices B̄(v, ρ)`` exactly: a point
    within ``ρ`` of ``Q`` is in ``Q`` or within ``ρ`` of a boundary edge, and an
    edge's ``ρ``-neighbourhood is its rectangle of half-width ``ρ`` plus its two
    end discs. Replacing every vertex disc by the regular ``4q``-gon inscribed
    in it gives ``U_in(ρ) ⊆ Q ⊕ B̄(ρ)``; by the one circumscribed about it
    (circumradius ``ρ / cos(π / (4q))``, the inscribed-polygon correction) gives
    ``U_out(ρ) ⊇ Q ⊕ B̄(ρ)``. ``q`` is ``quad_segs`` (segments per quarter
    circle). Shapely's ``buffer`` is not used for this: GEOS rounds the
    number of segments of each fillet, so a fillet chord can span up to 1.5
    times the nominal angle and come closer than ``ρ cos(π / (4q))`` to the
    vertex (0.9906 ρ measured at q = 8, against cos(π/32) = 0.9952), which
    would void the strict bound. The offsets are built once per radius for
    ``Q = -P`` and rotated into each slice (rotation preserves inclusions).

Strict variant (under-approximates free space; a strict escape is real)
    Obstacles ``c + R(θ_k) U_out(r + ε)``. A point ``t`` of the strict free set
    ``S_k`` has ``dist(c, t + R(θ_k)P) >= r + ε`` for every disc, hence
    ``>= r`` at every yaw within ``Δ`` of ``θ_k``: the object can turn in place
    at ``t`` over ``[θ_k - Δ, θ_k + Δ]``. Inside a component it translates at
    ``θ_k``; when components of slices ``k`` and ``k+1`` share a point ``t``,
    it translates to ``t``, turns from ``θ_k`` to ``θ_{k+1}`` and goes on. A
    chain of intersecting components from the start's to an outer one is
    therefore a real escape path.

Lenient variant (over-approximates connectivity; no lenient escape means caged)
    Obstacles ``c + R(θ_k) U_in(r - ε)`` for the discs with ``r > ε``; a disc
    with ``r <= ε`` is dropped (after erosion it constrains nothing; keeping
    ``-P`` itself would be wrong). If ``(t, θ)`` is free and ``|θ - θ_k| <= Δ``
    then ``dist(c, t + R(θ_k)P) >= r - ε``, so ``t`` is outside the open offset
    of radius ``r - ε`` and thus outside the interior of ``U_in``: ``t`` is in
    the lenient free set ``L_k``. Take a real escape path ``(t(s), θ(s))``
    up to its first contact with the box's boundary. The open yaw arcs
    ``J_k = (θ_k - Δ, θ_k + Δ)`` cover the circle, so (Lebesgue number) the path
    splits into finitely many pieces, each with its yaw in one ``J_k`` and so
    its translation in one component of ``L_k``; consecutive pieces share a
    pose whose yaw lies in ``J_k ∩ J_m``, so ``m ∈ {k-1, k, k+1}`` and the two
    components are the same or intersect. The path thus maps to a chain of
    intersecting lenient components from the start's to an outer one.
    Components of one slice that touch at a point are merged into one node
    (as closed sets they are connected), which both arguments allow.

``yaw_window`` restricts both searches to slices with ``|θ_k - θ0| <= W``,
without wrap-around; the arcs ``J_k`` of those slices cover ``[θ0 - W, θ0 + W]``,
so a lenient CAGED verdict then proves that no escape keeps ``|θ - θ0| <= W``.

Verdicts: strict ESCAPES proves an escape; lenient CAGED proves a cage;
lenient START_BLOCKED proves the start pose collides. The strict start can be
blocked while the true start is free (it is then within the margin of a
disc). Not accounted for: floating-point rounding in the overlay operations
(relative 1e-15 or so) and poses at exactly the eroded distance ``r - ε`` that
are interior to ``U_in`` (a null set).

:func:`soft_hold` runs both searches over the start's whole component and
asks whether soft discs (taken as rigid) press on the object everywhere in
it; its docstring gives the argument for each verdict.
"""

from __future__ import annotations

import enum
import logging
import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.validation import explain_validity

from ..bisection import bisect_transition
from ..errors import CageplanError
from .polygons import _fmt

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Disc:
    """A disc obstacle in the plane.

    Attributes
    ----------
    center : tuple of float
        ``(x, y)``.
    radius : float
        ``>= 0``; the interior is the obstacle (a disc of radius 0 blocks nothing).
    """

    center: tuple[float, float]
    radius: float


class PlanarVerdict(enum.Enum):
    """What one variant of the slice search found."""

    ESCAPES = "escapes"  #: the start's component reaches the outer component
    CAGED = "caged"  #: it does not
    START_BLOCKED = "start_blocked"  #: no free component contains the start


@dataclass(frozen=True)
class SliceSearch:
    """One variant's result.

    Attributes
    ----------
    verdict : PlanarVerdict
    slices_built : int
        Yaw slices computed by the lazy search (at most ``n``).
    max_turn : float
        Largest ``|yaw - θ0|`` (radians, unwrapped) along the chain found; 0 if
        the search did not escape.
    chain : tuple of (int, float)
        ``(slice index, yaw)`` for each node of the chain from the start's
        component to the outer one; the index is in ``0..n-1``
        (``θ_k = θ0 + kΔ`` modulo 2π) and the yaw is unwrapped, so it tells the
        turning direction. Empty if the search did not escape.
    """

    verdict: PlanarVerdict
    slices_built: int
    max_turn: float
    chain: tuple[tuple[int, float], ...]


@dataclass(frozen=True)
class FreeSpaceResult:
    """Both variants of :func:`planar_escape`.

    Attributes
    ----------
    strict : SliceSearch
        Under-approximated free space: ESCAPES proves an escape.
    lenient : SliceSearch
        Over-approximated connectivity: CAGED proves there is no escape,
        START_BLOCKED that the start pose collides.
    epsilon : float
        Rotation error ``2 R_max sin(yaw_step / 2)`` used by both.
    yaw_step : float
        The slice spacing used, ``2π / n`` (radians).
    """

    strict: SliceSearch
    lenient: SliceSearch
    epsilon: float
    yaw_step: float

    @property
    def certain(self) -> bool:
        """True when the bracket decides the question.

        That is when strict escapes (then lenient does too) or lenient does not
        escape. It equals "strict and lenient agree" except for strict
        START_BLOCKED with lenient CAGED, which is certainly caged.
        """
        return self.strict.verdict is PlanarVerdict.ESCAPES or self.lenient.verdict is not PlanarVerdict.ESCAPES


@dataclass(frozen=True)
class OracleThreshold:
    """Bracket on the separation at which an escape first exists.

    Assuming escapes are monotone in the separation ``s``, the true threshold
    ``s*`` (caged below, escaping above) satisfies ``lower <= s* <= upper``.
    Both ends are separations that were evaluated, so the bisection tolerance
    is already inside the bracket: its width is at most the gap between the
    strict and lenient thresholds plus ``2 * tol``.

    Attributes
    ----------
    lower : float
        Largest separation found lenient-CAGED (no escape there).
    upper : float
        Smallest separation found strict-ESCAPES (an escape there).
    evaluations : int
        Slice searches run (each one variant at one separation).
    """

    lower: float
    upper: float
    evaluations: int = 0


# --------------------------------------------------------------------------- validation


def _finite(value) -> float | None:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def _check_polygon(func: str, polygon) -> Polygon:
    if not isinstance(polygon, Polygon):
        raise CageplanError(f"{func}: polygon must be a shapely Polygon, got {type(polygon).__name__}")
    if polygon.is_empty or not polygon.is_valid:
        reason = "empty" if polygon.is_empty else explain_validity(polygon)
        raise CageplanError(f"{func}: polygon must be a valid, non-empty Polygon, got {reason}")
    if not np.isfinite(np.asarray(polygon.exterior.coords)).all() or polygon.area <= 0:
        raise CageplanError(f"{func}: polygon must have finite coordinates and area > 0, got area {_fmt(polygon.area)}")
    return polygon


def _check_start(func: str, start) -> tuple[float, float, float]:
    try:
        values = tuple(_finite(v) for v in start)
    except TypeError:
        values = ()
    if len(values) != 3 or any(v is None for v in values):
        raise CageplanError(f"{func}: start must be three finite numbers (x, y, yaw), got {start!r}")
    return values  # type: ignore[return-value]


def _check_discs(func: str, discs) -> list[Disc]:
    out = []
    for i, disc in enumerate(discs):
        if not isinstance(disc, Disc):
            raise CageplanError(f"{func}: discs[{i}] must be a Disc, got {type(disc).__name__}")
        try:
            centre = tuple(_finite(v) for v in disc.center)
        except TypeError:
            centre = ()
        if len(centre) != 2 or any(v is None for v in centre):
            raise CageplanError(f"{func}: discs[{i}].center must be two finite numbers, got {disc.center!r}")
        radius = _finite(disc.radius)
        if radius is None or radius < 0:
            raise CageplanError(f"{func}: discs[{i}].radius must be a finite number >= 0, got {_fmt(disc.radius)}")
        out.append(Disc(center=centre, radius=radius))  # type: ignore[arg-type]
    return out


def _check_settings(func: str, yaw_step, quad_segs, yaw_window) -> tuple[float, int, float | None]:
    step = _finite(yaw_step)
    if step is None or not 0 < step <= math.pi / 4:
        raise CageplanError(f"{func}: yaw_step must be in (0, pi/4] radians, got {_fmt(yaw_step)}")
    if isinstance(quad_segs, bool) or not isinstance(quad_segs, (int, np.integer)) or quad_segs < 1:
        raise CageplanError(f"{func}: quad_segs must be an integer >= 1, got {quad_segs!r}")
    if yaw_window is not None:
        window = _finite(yaw_window)
        if window is None or window < 0:
            raise CageplanError(
                f"{func}: yaw_window must be None or a finite number >= 0 radians, got {_fmt(yaw_window)}"
            )
        yaw_window = window
    return step, int(quad_segs), yaw_window


# --------------------------------------------------------------------------- geometry


#: Vertices of an offset closer than this (relative to its extent) are merged.
REPEATED_POINT_TOL = 1e-12


def _offset_polygon(polygon: Polygon, radius: float, quad_segs: int, contain: bool):
    """Polygonal enclosure of ``polygon ⊕ B̄(radius)``.

    ``contain=True``: a superset (vertex discs replaced by circumscribed
    ``4q``-gons); ``contain=False``: a subset (inscribed ``4q``-gons). The
    edges' rectangles are exact in both.
    """
    if radius <= 0:
        return polygon
    m = 4 * quad_segs
    angles = 2 * np.pi * np.arange(m) / m
    circ = radius / math.cos(math.pi / m) if contain else radius
    unit = np.column_stack([np.cos(angles), np.sin(angles)]) * circ
    pieces = [polygon]
    for ring in (polygon.exterior, *polygon.interiors):
        xy = np.asarray(ring.coords, dtype=np.float64)[:-1]
        nxt = np.roll(xy, -1, axis=0)
        edge = nxt - xy
        length = np.hypot(edge[:, 0], edge[:, 1])
        ok = length > 0
        normal = np.column_stack([-edge[ok, 1], edge[ok, 0]]) / length[ok, None] * radius
        a, b = xy[ok], nxt[ok]
        pieces.extend(shapely.polygons(np.stack([a + normal, b + normal, b - normal, a - normal], axis=1)))
        pieces.extend(shapely.polygons(xy[:, None, :] + unit[None, :, :]))
    # every piece touches the (connected) polygon, so this is one Polygon, possibly with holes
    union = shapely.union_all(pieces)
    # A vertex polygon's corner landing on an edge rectangle's leaves edges ~1e-16 long; turned into some slices
    # they make the outline self-intersect and GEOS raises a TopologyException (seen with a 24-gon at a few
    # yaws). Merging vertices that close moves the boundary by rounding amounts only.
    extent = float(np.abs(shapely.get_coordinates(union)).max())
    return shapely.remove_repeated_points(union, REPEATED_POINT_TOL * (1.0 + extent))


@dataclass
class _Slice:
    nodes: list  # geometry per node (Polygon or MultiPolygon of touching polygons)
    outer: list  # bool per node


def _slicing(step: float) -> tuple[int, float]:
    """(n, Δ): the number of slices for a requested yaw step and the spacing used, 2π / n."""
    n = max(8, math.ceil(2 * math.pi / step - 1e-9))
    return n, 2 * math.pi / n


class _FreeSets:
    """One variant's free set in any yaw slice: a box minus the polygonal C-obstacles.

    Strict: obstacles ``c + R(θ) U_out(r + ε)``; lenient: ``c + R(θ) U_in(r - ε)``
    for the discs with ``r > ε``.
    """

    def __init__(self, oracle: _Oracle, discs: list[Disc], delta: float, strict: bool, anchor):
        self.eps = 2 * oracle.r_max * math.sin(delta / 2)
        groups: dict[float, list[tuple[float, float]]] = {}
        for disc in discs:
            radius = disc.radius + self.eps if strict else disc.radius - self.eps
            if radius > 0:
                groups.setdefault(radius, []).append(disc.center)
        self.shapes = []
        reach = 0.0
        for radius, centres in groups.items():
            shape, extent = oracle.offset(radius, contain=strict)
            self.shapes.append((shape, np.asarray(centres, dtype=np.float64)))
            reach = max(reach, extent)
        pts = np.array([c for _, cs in self.shapes for c in cs] + [tuple(anchor)], dtype=np.float64)
        margin = reach + oracle.r_max  # any margin > 0 keeps every obstacle off the box's boundary
        self.box = shapely.box(*(pts.min(axis=0) - margin), *(pts.max(axis=0) + margin))

    def obstacles(self, theta: float):
        """Union of the slice's polygonal C-obstacles at yaw ``theta`` (a Polygon or MultiPolygon), or None if none."""
        c, s = math.cos(theta), math.sin(theta)
        rot_t = np.array([[c, s], [-s, c]])  # row vectors: xy @ R^T
        obstacles = []
        for shape, centres in self.shapes:
            rotated = shapely.transform(shape, lambda xy, r=rot_t: xy @ r)
            for centre in centres:
                obstacles.append(shapely.transform(rotated, lambda xy, o=centre: xy + o))
        return shapely.union_all(obstacles) if obstacles else None

    def at(self, theta: float):
        """Free set (Polygon or MultiPolygon) of the slice at yaw ``theta``."""
        union = self.obstacles(theta)
        return self.box if union is None else self.box.difference(union)


class _Oracle:
    """The polygon-dependent part of a search, with offsets cached per (radius, variant)."""

    def __init__(self, polygon: Polygon, quad_segs: int):
        self.reflected = shapely.transform(polygon, lambda xy: -xy)
        xy = np.asarray(polygon.exterior.coords)
        self.r_max = float(np.hypot(xy[:, 0], xy[:, 1]).max())
        self.quad_segs = quad_segs
        self._offsets: dict[tuple[float, bool], tuple[object, float]] = {}

    def offset(self, radius: float, contain: bool) -> tuple[object, float]:
        """(offset of -P, largest vertex distance of the offset from the origin)."""
        key = (radius, contain)
        if key not in self._offsets:
            shape = _offset_polygon(self.reflected, radius, self.quad_segs, contain)
            xy = shapely.get_coordinates(shape)
            self._offsets[key] = (shape, float(np.hypot(xy[:, 0], xy[:, 1]).max()))
        return self._offsets[key]

    def search(
        self, start, discs: list[Disc], step: float, window: float | None, strict: bool, visit=None
    ) -> SliceSearch:
        """One variant of the lazy breadth-first slice search.

        ``visit(k, m, geometry)``, if given, is called once per reached node that is not outer (``k`` its slice
        index in ``0..n-1``, yaw ``θ_k = yaw0 + k Δ``; ``m`` the unwrapped slice step, yaw ``yaw0 + m Δ``):
        the soft-hold check looks at every node of a caged component that way. The search stops at the first
        outer node (ESCAPES, with its chain) and otherwise exhausts the component (CAGED).
        """
        x0, y0, yaw0 = start
        n, delta = _slicing(step)
        wrap = window is None or window >= math.pi
        k_max = None if wrap else int(math.floor(window / delta + 1e-9))
        sets = _FreeSets(self, discs, delta, strict, (x0, y0))
        box_ring = sets.box.exterior
        cache: dict[int, _Slice] = {}

        def build(k: int) -> _Slice:
            free = sets.at(yaw0 + k * delta)
            polys = [g for g in getattr(free, "geoms", [free]) if isinstance(g, Polygon) and not g.is_empty]
            nodes = _merge_touching(polys)
            outer = [bool(g.intersects(box_ring)) for g in nodes]
            return _Slice(nodes=nodes, outer=outer)

        def get(k: int) -> _Slice:
            key = k % n if wrap else k
            if key not in cache:
                cache[key] = build(key)
            return cache[key]

        def result(verdict, chain=()):
            turn = max((abs(yaw - yaw0) for _, yaw in chain), default=0.0)
            return SliceSearch(verdict=verdict, slices_built=len(cache), max_turn=turn, chain=tuple(chain))

        first = get(0)
        here = Point(x0, y0)
        start_node = next((i for i, g in enumerate(first.nodes) if g.covers(here)), None)
        if start_node is None:
            return result(PlanarVerdict.START_BLOCKED)
        # node key: (slice key, component); value: (parent key, unwrapped slice step)
        parent: dict[tuple[int, int], tuple[tuple[int, int] | None, int]] = {(0, start_node): (None, 0)}
        queue = deque([(0, start_node)])
        found = (0, start_node) if first.outer[start_node] else None
        if found is None and visit is not None:
            visit(0, 0, first.nodes[start_node])
        while queue and found is None:
            key = queue.popleft()
            k, i = key
            m = parent[key][1]
            geom = cache[k].nodes[i]
            for dm in (1, -1):
                m2 = m + dm
                if not wrap and abs(m2) > k_max:
                    continue
                nxt = get(m2)
                k2 = m2 % n if wrap else m2
                # a slice has a handful of components: plain tests beat an STRtree (measured)
                for j, other in enumerate(nxt.nodes):
                    key2 = (k2, j)
                    if key2 in parent or not geom.intersects(other):
                        continue
                    parent[key2] = (key, m2)
                    if nxt.outer[j]:
                        found = key2
                        break
                    if visit is not None:
                        visit(k2, m2, other)
                    queue.append(key2)
                if found is not None:
                    break
        if found is None:
            return result(PlanarVerdict.CAGED)
        chain = []
        key = found
        while key is not None:
            back, m = parent[key]
            chain.append((m % n, yaw0 + m * delta))
            key = back
        return result(PlanarVerdict.ESCAPES, chain[::-1])


def _merge_touching(polys: list[Polygon]) -> list:
    """Group polygons that intersect (touch at a point or more) into one node each."""
    if len(polys) <= 1:
        return polys
    root = list(range(len(polys)))

    def find(a):
        while root[a] != a:
            root[a] = root[root[a]]
            a = root[a]
        return a

    for a in range(len(polys)):
        for b in range(a + 1, len(polys)):
            if polys[a].intersects(polys[b]):
                ra, rb = find(a), find(b)
                if ra != rb:
                    root[ra] = rb
    groups: dict[int, list[Polygon]] = {}
    for i, p in enumerate(polys):
        groups.setdefault(find(i), []).append(p)
    return [g[0] if len(g) == 1 else MultiPolygon(g) for g in groups.values()]


# --------------------------------------------------------------------------- public API


def planar_escape(
    polygon: Polygon,
    start,
    discs: Sequence[Disc],
    *,
    yaw_step: float = math.radians(0.5),
    quad_segs: int = 32,
    yaw_window: float | None = None,
) -> FreeSpaceResult:
    """Whether a polygon can escape to infinity from a start pose among disc obstacles.

    Runs the strict and the lenient slice search described in the module
    docstring.

    Parameters
    ----------
    polygon : shapely.geometry.Polygon
        The object in its frame; its reference point is the origin.
    start : (3,) float
        ``(x, y, yaw)`` of the start pose (yaw in radians).
    discs : sequence of Disc
        Obstacles; their interiors must not overlap the object's.
    yaw_step : float
        Requested slice spacing in (0, π/4] radians; the spacing used is
        ``2π / ceil(2π / yaw_step)``.
    quad_segs : int
        Segments per quarter circle of the polygonal disc enclosures (>= 1).
    yaw_window : float or None
        If given (radians), only yaws with ``|yaw - start yaw| <= yaw_window``
        are explored, without wrap-around; ``None`` (or >= π) is the full circle.

    Returns
    -------
    FreeSpaceResult

    Raises
    ------
    CageplanError
        For an invalid polygon, start, disc or setting.
    """
    func = "planar_escape"
    polygon = _check_polygon(func, polygon)
    start = _check_start(func, start)
    discs = _check_discs(func, discs)
    step, quad_segs, window = _check_settings(func, yaw_step, quad_segs, yaw_window)
    oracle = _Oracle(polygon, quad_segs)
    strict = oracle.search(start, discs, step, window, strict=True)
    lenient = oracle.search(start, discs, step, window, strict=False)
    _, delta = _slicing(step)
    eps = 2 * oracle.r_max * math.sin(delta / 2)
    log.debug(
        "planar_escape: strict %s (%d slices), lenient %s (%d slices), eps %.3g",
        strict.verdict.value,
        strict.slices_built,
        lenient.verdict.value,
        lenient.slices_built,
        eps,
    )
    return FreeSpaceResult(strict=strict, lenient=lenient, epsilon=eps, yaw_step=delta)


def escape_threshold(
    polygon: Polygon,
    start,
    discs_at: Callable[[float], Sequence[Disc]],
    lo: float,
    hi: float,
    *,
    tol: float = 0.05,
    yaw_step: float = math.radians(0.5),
    quad_segs: int = 32,
    yaw_window: float | None = None,
) -> OracleThreshold:
    """Bracket the separation at which an escape first exists, by two bisections.

    Assumes that escapes are monotone in the separation ``s`` (``discs_at(s)``
    widens the gaps as ``s`` grows). The lenient threshold is bisected first
    (to ``tol``) from ``[lo, hi]``, then the strict one from ``[lower, hi]``:
    the strict free set lies inside the lenient one, so strict cannot escape
    where lenient does not.

    Parameters
    ----------
    polygon, start, yaw_step, quad_segs, yaw_window
        As for :func:`planar_escape`.
    discs_at : callable
        ``discs_at(s)`` returns the obstacles at separation ``s``.
    lo, hi : float
        Separations with lenient not escaping at ``lo`` and strict escaping at
        ``hi``; ``lo < hi``.
    tol : float
        Bisection tolerance, > 0.

    Returns
    -------
    OracleThreshold

    Raises
    ------
    CageplanError
        For invalid inputs, or when the bracket is wrong (lenient escapes at
        ``lo`` or strict does not escape at ``hi``).
    """
    func = "escape_threshold"
    polygon = _check_polygon(func, polygon)
    start = _check_start(func, start)
    step, quad_segs, window = _check_settings(func, yaw_step, quad_segs, yaw_window)
    lo_f, hi_f, tol_f = _finite(lo), _finite(hi), _finite(tol)
    if lo_f is None or hi_f is None or lo_f >= hi_f:
        raise CageplanError(f"{func}: lo and hi must be finite with lo < hi, got lo={_fmt(lo)} and hi={_fmt(hi)}")
    if tol_f is None or tol_f <= 0:
        raise CageplanError(f"{func}: tol must be a finite number > 0, got {_fmt(tol)}")
    oracle = _Oracle(polygon, quad_segs)
    count = 0

    def verdict(s: float, strict: bool) -> PlanarVerdict:
        nonlocal count
        count += 1
        discs = _check_discs(f"{func}: discs_at({_fmt(s)})", discs_at(s))
        found = oracle.search(start, discs, step, window, strict=strict).verdict
        log.debug("%s: s=%.6g %s %s", func, s, "strict" if strict else "lenient", found.value)
        return found

    at_lo = verdict(lo_f, strict=False)
    if at_lo is PlanarVerdict.ESCAPES:
        raise CageplanError(
            f"{func}: the lenient search must not escape at lo, got an escape at lo={_fmt(lo_f)}; lower lo"
        )
    at_hi = verdict(hi_f, strict=True)
    if at_hi is not PlanarVerdict.ESCAPES:
        raise CageplanError(
            f"{func}: the strict search must escape at hi, got {at_hi.value} at hi={_fmt(hi_f)}; raise hi"
        )
    # lenient: no escape at lo, an escape at hi (strict escapes there, and strict free space is inside lenient's)
    lower = bisect_transition(lambda s: verdict(s, strict=False) is not PlanarVerdict.ESCAPES, lo_f, hi_f, tol_f).holds
    # strict: no escape at lower (lenient has none there), an escape at hi
    upper = bisect_transition(lambda s: verdict(s, strict=True) is not PlanarVerdict.ESCAPES, lower, hi_f, tol_f).fails
    log.debug("%s: bracket [%.6g, %.6g] after %d searches", func, lower, upper, count)
    return OracleThreshold(lower=lower, upper=upper, evaluations=count)


# --------------------------------------------------------------------------- soft hold


class HoldVerdict(enum.Enum):
    """What :func:`soft_hold` proved about the soft discs holding the object in its rigid cage."""

    HELD = "held"  #: the rigid discs cage the object and every pose of the cage touches a soft disc
    LOOSE = "loose"  #: a pose of the start's component touches no soft disc (``witness``)
    ESCAPES = "escapes"  #: the rigid discs do not cage the object (a strict escape)
    UNDECIDED = "undecided"  #: the bracket proves none of the above


@dataclass(frozen=True)
class SoftHoldResult:
    """The result of :func:`soft_hold`.

    Attributes
    ----------
    verdict : HoldVerdict
    witness : (3,) tuple of float or None
        ``(x, y, yaw)`` of a pose proven to lie in the start's component of
        the rigid free space with every rigid disc at least ``r + epsilon``
        and every soft disc at least ``r_s + epsilon`` away (strictly more, up
        to rounding), when the verdict is LOOSE; the yaw is a slice yaw,
        unwrapped from the start's. None otherwise.
    strict : SliceSearch
        The strict rigid search over the start's whole component: ESCAPES
        proves an escape (then it stopped there), CAGED means the component
        was exhausted, START_BLOCKED that the start is within the margin of a
        rigid disc (no witness can then be found).
    lenient : SliceSearch or None
        The lenient rigid search over the start's whole component: CAGED
        proves the cage. None when it was not run (strict proved an escape).
    epsilon : float
        Rotation error ``2 R_max sin(yaw_step / 2)``.
    yaw_step : float
        The slice spacing used, ``2π / n`` (radians).
    """

    verdict: HoldVerdict
    witness: tuple[float, float, float] | None
    strict: SliceSearch
    lenient: SliceSearch | None
    epsilon: float
    yaw_step: float


class _SoftObstacles:
    """One variant's soft C-obstacles per slice index, computed lazily and cached (None: no obstacle)."""

    def __init__(self, sets: _FreeSets, yaw0: float, delta: float):
        self.sets, self.yaw0, self.delta = sets, yaw0, delta
        self.cache: dict[int, object] = {}

    def at(self, k: int):
        if k not in self.cache:
            self.cache[k] = self.sets.obstacles(self.yaw0 + k * self.delta)
        return self.cache[k]


def soft_hold(
    polygon: Polygon,
    start,
    rigid_discs: Sequence[Disc],
    soft_discs: Sequence[Disc],
    *,
    yaw_step: float = math.radians(0.5),
    quad_segs: int = 32,
) -> SoftHoldResult:
    r"""Whether soft discs hold the object wherever it can go inside the cage of the rigid discs, exactly.

    The question. Let ``C`` be the start's connected component of the free
    space of the *rigid* discs (all poses ``(x, y, yaw)`` reachable from the
    start without overlapping a rigid disc's interior). A pose is *loose*
    when the object overlaps no soft disc's interior, i.e.
    ``dist(c, t + R(θ)P) >= r_s`` for every soft disc ``D(c, r_s)``: there a
    soft layer (a soft disc taken as rigid, usually at a rigid disc's centre
    with a larger radius) does not press on it. The soft parts *hold* the
    object when ``C`` is bounded and contains no loose pose.

    Method. Both rigid searches of :func:`planar_escape` are run over the
    start's whole component (they do not stop before exhausting it unless
    they reach the outer component), and every reached node (a component of
    a yaw slice ``θ_k``) is compared with the same variant's C-obstacles of
    the soft discs in that slice.

    LOOSE is proven from the strict side. A point ``t`` of a strict node
    reached from the start's is a real pose ``(t, θ_k)`` of ``C`` (the strict
    lemma of the module docstring: the chain of intersecting strict
    components is a real motion). If ``t`` also lies outside the strict soft
    obstacles ``c + R(θ_k) U_out(r_s + ε)`` (which contain the closed
    offsets), then ``dist(c, t + R(θ_k)P) > r_s + ε`` for every soft disc:
    the pose is loose, with margin ε (and stays loose over ``[θ_k - Δ, θ_k + Δ]``).
    The witness is a point inside the largest such region.

    HELD is proven from the lenient side. (a) Every pose ``(t, θ)`` of ``C``
    has, for some slice ``k`` with ``|θ - θ_k| < Δ``, its translation ``t`` in a
    lenient node of slice ``k`` reached by the lenient search: the lenient
    lemma of the module docstring, applied to a path from the start to
    ``(t, θ)`` instead of to the box. (b) If ``(t, θ)`` is loose, then for
    that (as for any) ``k`` with ``|θ - θ_k| <= Δ``,
    ``dist(c, t + R(θ_k)P) >= r_s - ε``: ``t`` is outside the open offset of
    radius ``r_s - ε`` and so not in the interior of the inscribed enclosure
    ``c + R(θ_k) U_in(r_s - ε)`` (a soft disc with ``r_s <= ε`` is dropped,
    which only enlarges the loose set). Hence if every reached lenient node
    lies in the *interior* of its slice's lenient soft obstacles (shapely's
    ``contains_properly``: no common boundary point), no pose of ``C`` is
    loose; and if the lenient search does not reach the outer component,
    ``C`` is bounded. Both over-approximations point the same way: the
    lenient component contains ``C``'s slices and the complement of the
    eroded soft obstacles contains the loose poses' slices, so an empty
    intersection of the two over-approximations is a proof.

    ESCAPES: the strict rigid search reached the outer component (the rigid
    discs do not cage the object; looseness is then moot). Otherwise, LOOSE
    when a witness was found (whether or not the cage is proven: see
    ``lenient``), HELD when the lenient argument succeeds, UNDECIDED when
    neither side decides (a loose region thinner than the bracket, or an
    uncertain cage). Not accounted for, as in :func:`planar_escape`:
    floating-point rounding of the overlays, and the null set of poses at
    exactly the eroded distance that are interior to ``U_in``.

    Parameters
    ----------
    polygon : shapely.geometry.Polygon
        The object in its frame; its reference point is the origin.
    start : (3,) float
        ``(x, y, yaw)`` of the start pose (yaw in radians); it must not
        overlap a rigid disc.
    rigid_discs : sequence of Disc
        The rigid parts: the obstacles of the cage.
    soft_discs : sequence of Disc
        The soft parts taken as rigid discs (e.g. the rigid discs' centres
        with the soft radius). They are not obstacles: they only decide which
        poses are loose.
    yaw_step : float
        Requested slice spacing in (0, π/4] radians; the spacing used is
        ``2π / ceil(2π / yaw_step)``.
    quad_segs : int
        Segments per quarter circle of the polygonal disc enclosures (>= 1).

    Returns
    -------
    SoftHoldResult

    Raises
    ------
    CageplanError
        For an invalid polygon, start, disc or setting, or a start pose that
        overlaps a rigid disc (lenient START_BLOCKED proves it).
    """
    func = "soft_hold"
    polygon = _check_polygon(func, polygon)
    start = _check_start(func, start)
    rigid = _check_discs(func, rigid_discs)
    soft = _check_discs(f"{func}: soft", soft_discs)
    step, quad_segs, _ = _check_settings(func, yaw_step, quad_segs, None)
    oracle = _Oracle(polygon, quad_segs)
    _, delta = _slicing(step)
    eps = 2 * oracle.r_max * math.sin(delta / 2)
    anchor = (start[0], start[1])

    # strict side: a loose region in a reached strict node is a proven loose pose
    strict_soft = _SoftObstacles(_FreeSets(oracle, soft, delta, True, anchor), start[2], delta)
    witness: list[tuple[float, float, float]] = []

    def look_for_witness(k: int, m: int, node) -> None:
        if witness:
            return
        union = strict_soft.at(k)
        loose = node if union is None else node.difference(union)
        parts = [g for g in getattr(loose, "geoms", [loose]) if isinstance(g, Polygon) and g.area > 0]
        if parts:
            point = max(parts, key=lambda g: g.area).representative_point()
            witness.append((float(point.x), float(point.y), float(start[2] + m * delta)))

    strict = oracle.search(start, rigid, step, None, True, look_for_witness)
    lenient = None
    if strict.verdict is PlanarVerdict.ESCAPES:
        verdict = HoldVerdict.ESCAPES
    else:
        # lenient side: every reached node must lie inside the eroded soft obstacles, boundary excluded
        lenient_soft = _SoftObstacles(_FreeSets(oracle, soft, delta, False, anchor), start[2], delta)
        unheld: list[int] = []

        def check_held(k: int, m: int, node) -> None:
            if unheld or witness:  # HELD is already out of reach
                return
            union = lenient_soft.at(k)
            if union is None or not shapely.contains_properly(union, node):
                unheld.append(k)

        lenient = oracle.search(start, rigid, step, None, False, check_held)
        if lenient.verdict is PlanarVerdict.START_BLOCKED:
            raise CageplanError(f"{func}: the start pose must not overlap a rigid disc, got {start!r} overlapping one")
        if witness:
            verdict = HoldVerdict.LOOSE
        elif lenient.verdict is PlanarVerdict.CAGED and not unheld:
            verdict = HoldVerdict.HELD
        else:
            verdict = HoldVerdict.UNDECIDED
    log.debug(
        "%s: %s; strict %s (%d slices), lenient %s (%d slices), eps %.3g",
        func,
        verdict.value,
        strict.verdict.value,
        strict.slices_built,
        lenient.verdict.value if lenient else "-",
        lenient.slices_built if lenient else 0,
        eps,
    )
    return SoftHoldResult(
        verdict=verdict,
        witness=witness[0] if witness and verdict is HoldVerdict.LOOSE else None,
        strict=strict,
        lenient=lenient,
        epsilon=eps,
        yaw_step=delta,
    )
