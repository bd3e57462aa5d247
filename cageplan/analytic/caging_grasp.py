r"""Caging-based grasping of a T-shaped object by three circular robots with rigid and soft parts.

Maeda et al., "caging-based grasping by a robot hand with rigid and soft
parts", cage a planar T with three circular robots ``l``, ``m``, ``n``: each has
a rigid core of radius ``r`` (``r_rigid``) wrapped in a soft layer up to the
radius ``r_s`` (``r_soft``). With ``d_ij`` the distance between the centres of
robots ``i`` and ``j``, the paper gives

- eq. (1), the rigid parts cage the T: ``d_ij - 2r < min{W, H, X - r}`` for
  every pair, with ``X = sqrt((½(W + t1) + r)² + (t2 + r)²)``;
- eq. (2), the soft parts hold it: ``max{d_lm, d_nl} - 2 r_s < t2`` and
  ``d_mn - 2 r_s < t1``.

Reading of W, H, t1, t2. The paper's figure defining them is not available
here, so they are read off the structure of the formulas (this reading is
ours, not the paper's text):

- ``d_ij - 2r`` is the gap between two rigid cores, and ``min{W, H}`` compares
  it with the two overall extents of the T: ``W`` is the overall width (the
  bar's width) and ``H`` the overall height (bar height + stem height);
- eq. (2) compares the gap between soft layers across the stem (``m`` and
  ``n``) with ``t1`` and across the bar (``l`` with ``m`` or ``n``) with ``t2``,
  so ``t1`` is the stem's width and ``t2`` the bar's thickness (its height);
- with that, ``X`` is a distance in the paper's formation: robot ``m``
  nestled in an armpit of the T (tangent to the underside of the bar and to
  the side of the stem) has its centre at ``(t1/2 + r, y_b - r)`` relative
  to the stem's axis, ``y_b`` the height of the bar's underside; the far end
  of the bar's top edge is ``(-W/2, y_b + t2)``. The differences are
  ``dx = t1/2 + r + W/2 = ½(W + t1) + r`` and ``dy = t2 + r``, which is the
  paper's ``X``. ``X - r`` is then the distance from that corner to the
  surface of robot ``m``: how far the far corner of the bar reaches when the
  T turns about ``m``.

The formation used to check the conditions parametrically
(:func:`t_shape_formation`) is an equilateral triangle of side ``s``: ``m``
and ``n`` symmetric about the stem's axis at the armpit height, ``l`` on the
axis above the bar, so that ``d_lm = d_mn = d_nl = s``. Eq. (1) then holds for
``s < 2r + min{W, H, X - r}`` (:func:`t_shape_rigid_caged_max`) and eq. (2) for
``s < 2 r_s + min{t1, t2}`` (:func:`t_shape_soft_max`).

Also here: the general planar fact that a convex object passes between two
discs (through the gap between them) exactly when its minimum width is
smaller than the gap, and the minimum width of a polygon by rotating calipers.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.geometry.polygon import orient

from ..errors import GeometryError
from ..planar.polygons import _fmt, _positive, t_shape

log = logging.getLogger(__name__)

#: Overlap (relative to the T's size) that :func:`t_shape_formation` still counts as touching (rounding).
FORMATION_TOUCH_TOL = 1e-9

#: Names of the robots, in the order :func:`t_shape_formation` returns them.
ROBOTS = ("l", "m", "n")


def _finite(func: str, name: str, value) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise GeometryError(f"{func}: {name} must be a finite number, got {value!r}") from None
    if not math.isfinite(number):
        raise GeometryError(f"{func}: {name} must be a finite number, got {_fmt(number)}")
    return number


@dataclass(frozen=True)
class TShape:
    """A T: a horizontal bar on top of a centred vertical stem, as :func:`~cageplan.planar.polygons.t_shape` builds it.

    Attributes
    ----------
    bar_width, bar_height : float
        Bar extents along x and y, > 0.
    stem_width, stem_height : float
        Stem extents, > 0, ``stem_width < bar_width``.

    The frame is :func:`~cageplan.planar.polygons.t_shape`'s: origin at the
    area centroid, the stem's axis on ``x = 0``, the bar on top.
    """

    bar_width: float
    bar_height: float
    stem_width: float
    stem_height: float

    def __post_init__(self):
        for name in ("bar_width", "bar_height", "stem_width", "stem_height"):
            object.__setattr__(self, name, _positive("TShape", name, getattr(self, name)))
        if self.stem_width >= self.bar_width:
            raise GeometryError(
                f"TShape: stem_width must be < bar_width, got stem_width={_fmt(self.stem_width)} "
                f"and bar_width={_fmt(self.bar_width)}"
            )

    @property
    def W(self) -> float:
        """The paper's ``W``: the overall width, i.e. the bar's width."""
        return self.bar_width

    @property
    def H(self) -> float:
        """The paper's ``H``: the overall height, bar height + stem height."""
        return self.bar_height + self.stem_height

    @property
    def t1(self) -> float:
        """The paper's ``t1``: the stem's width."""
        return self.stem_width

    @property
    def t2(self) -> float:
        """The paper's ``t2``: the bar's thickness (its height)."""
        return self.bar_height

    @property
    def centroid_height(self) -> float:
        """Height of the area centroid above the stem's bottom."""
        sw, sh, bw, bh = self.stem_width, self.stem_height, self.bar_width, self.bar_height
        return (sw * sh * sh / 2 + bw * bh * (sh + bh / 2)) / (sw * sh + bw * bh)

    @property
    def y_bar_bottom(self) -> float:
        """``y`` of the bar's underside (the armpits' roof) in the T's frame."""
        return self.stem_height - self.centroid_height

    @property
    def y_top(self) -> float:
        """``y`` of the bar's top edge in the T's frame."""
        return self.stem_height + self.bar_height - self.centroid_height

    @property
    def y_bottom(self) -> float:
        """``y`` of the stem's bottom edge in the T's frame."""
        return -self.centroid_height

    def polygon(self) -> Polygon:
        """The outline, :func:`~cageplan.planar.polygons.t_shape` of the four dimensions."""
        return t_shape(self.bar_width, self.bar_height, self.stem_width, self.stem_height)


def t_shape_x(shape: TShape, r_rigid: float) -> float:
    """The paper's ``X = sqrt((½(W + t1) + r)² + (t2 + r)²)``.

    It is the distance from the centre of a robot of radius ``r`` nestled in
    an armpit (tangent to the bar's underside and to the stem's side) to the
    far end of the bar's top edge: see the module docstring.

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.

    Returns
    -------
    float
    """
    r = _positive("t_shape_x", "r_rigid", r_rigid)
    return math.hypot(0.5 * (shape.W + shape.t1) + r, shape.t2 + r)


def t_shape_rigid_max_gap(shape: TShape, r_rigid: float) -> float:
    """``min{W, H, X - r}``: eq. (1) asks every gap ``d_ij - 2r`` between rigid cores to be below it.

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.

    Returns
    -------
    float
    """
    r = _positive("t_shape_rigid_max_gap", "r_rigid", r_rigid)
    return min(shape.W, shape.H, t_shape_x(shape, r) - r)


def t_shape_rigid_condition(shape: TShape, r_rigid: float, distances: Sequence[float]) -> bool:
    """Eq. (1): ``d_ij - 2r < min{W, H, X - r}`` for every pair (strict).

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.
    distances : (k,) sequence of float
        The pairwise centre distances ``d_ij`` (``d_lm, d_mn, d_nl`` for three robots).

    Returns
    -------
    bool
        True when every pair satisfies the inequality (the paper's sufficient
        condition for the rigid parts to cage the T).
    """
    func = "t_shape_rigid_condition"
    r = _positive(func, "r_rigid", r_rigid)
    ds = [_finite(func, f"distances[{i}]", d) for i, d in enumerate(distances)]
    if not ds:
        raise GeometryError(f"{func}: distances must hold at least one centre distance, got none")
    gap = t_shape_rigid_max_gap(shape, r)
    return all(d - 2 * r < gap for d in ds)


def t_shape_soft_condition(shape: TShape, r_soft: float, d_lm: float, d_nl: float, d_mn: float) -> bool:
    """Eq. (2): ``max{d_lm, d_nl} - 2 r_s < t2`` and ``d_mn - 2 r_s < t1`` (strict).

    Parameters
    ----------
    shape : TShape
    r_soft : float
        Outer radius ``r_s`` of the soft layers, > 0.
    d_lm, d_nl, d_mn : float
        Centre distances: ``l`` (on top of the bar) to ``m`` and to ``n`` (in
        the armpits), and ``m`` to ``n`` (across the stem).

    Returns
    -------
    bool
        True when both hold (the paper's condition for the soft parts to hold the T).
    """
    func = "t_shape_soft_condition"
    rs = _positive(func, "r_soft", r_soft)
    lm, nl, mn = (_finite(func, name, v) for name, v in (("d_lm", d_lm), ("d_nl", d_nl), ("d_mn", d_mn)))
    return max(lm, nl) - 2 * rs < shape.t2 and mn - 2 * rs < shape.t1


def t_shape_rigid_caged_max(shape: TShape, r_rigid: float) -> float:
    """Supremum of the equilateral side ``s`` for which eq. (1) holds: ``2r + min{W, H, X - r}``.

    Eq. (1) holds for every ``s`` below it and fails at it (strict inequality).

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.

    Returns
    -------
    float
    """
    r = _positive("t_shape_rigid_caged_max", "r_rigid", r_rigid)
    return 2 * r + t_shape_rigid_max_gap(shape, r)


def t_shape_soft_max(shape: TShape, r_soft: float) -> float:
    """Supremum of the equilateral side ``s`` for which eq. (2) holds: ``2 r_s + min{t1, t2}``.

    Parameters
    ----------
    shape : TShape
    r_soft : float
        Outer radius ``r_s`` of the soft layers, > 0.

    Returns
    -------
    float
    """
    rs = _positive("t_shape_soft_max", "r_soft", r_soft)
    return 2 * rs + min(shape.t1, shape.t2)


def t_shape_formation_min_separation(shape: TShape, r_rigid: float) -> float:
    """Smallest side ``s`` at which the formation of :func:`t_shape_formation` does not overlap the T.

    ``m`` at ``(s/2, y_b - r)`` clears the stem's side (or, for a stem
    shorter than ``r``, its bottom corner) once
    ``s >= t1 + 2 sqrt(r² - max(0, r - stem_height)²)``; it is tangent to the
    bar's underside (or clear of the bar's end) for every ``s``. ``l`` at
    ``(0, y_b - r + s √3/2)`` clears the bar's top once ``s √3/2 >= t2 + 2r``.
    At the returned ``s`` the robots touch the T; above it they are clear.

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.

    Returns
    -------
    float
    """
    r = _positive("t_shape_formation_min_separation", "r_rigid", r_rigid)
    below = max(0.0, r - shape.stem_height)
    stem = shape.t1 + 2 * math.sqrt(r * r - below * below)
    top = 2 * (shape.t2 + 2 * r) / math.sqrt(3)
    return max(stem, top)


def t_shape_formation(shape: TShape, r_rigid: float, separation: float) -> list[tuple[float, float]]:
    """Centres of robots ``l``, ``m``, ``n`` in an equilateral formation of side ``separation`` around the T.

    ``m`` and ``n`` sit symmetrically about the stem's axis at the armpit
    height, one radius below the bar's underside: ``m = (s/2, y_b - r)``,
    ``n = (-s/2, y_b - r)`` (so they touch the underside while below the bar,
    and ``d_mn = s`` spans the stem); ``l = (0, y_b - r + s √3/2)`` sits on the
    stem's axis above the bar, so that ``d_lm = d_nl = s``. The frame is the
    T's (origin at its area centroid, as :meth:`TShape.polygon`). At
    :func:`t_shape_formation_min_separation` the paper's placement is reached
    as far as an equilateral triangle allows (a robot touches the stem or
    the bar's top).

    Parameters
    ----------
    shape : TShape
    r_rigid : float
        Radius ``r`` of the rigid cores, > 0.
    separation : float
        Side ``s`` of the triangle, > 0.

    Returns
    -------
    list of (float, float)
        ``[l, m, n]``, shape (3, 2).

    Raises
    ------
    GeometryError
        If a robot's interior overlaps the T at this separation (beyond a
        rounding tolerance of ``FORMATION_TOUCH_TOL`` times the T's size), e.g.
        ``"t_shape_formation: at separation 2 robot l overlaps the object by
        0.268 (the smallest feasible separation is 2.3094)"``; the robot
        named is the one overlapping most, the overlap is how far its disc
        reaches into the outline (``r`` minus the signed distance from its
        centre to the outline, negative inside).
    """
    func = "t_shape_formation"
    r = _positive(func, "r_rigid", r_rigid)
    s = _positive(func, "separation", separation)
    yb = shape.y_bar_bottom
    centres = [(0.0, yb - r + s * math.sqrt(3) / 2), (s / 2, yb - r), (-s / 2, yb - r)]
    polygon = shape.polygon()
    depths = []
    for x, y in centres:
        here = Point(x, y)
        signed = -polygon.exterior.distance(here) if polygon.contains(here) else polygon.distance(here)
        depths.append(r - signed)
    worst = int(np.argmax(depths))
    tol = FORMATION_TOUCH_TOL * max(shape.W, shape.H, r)
    if depths[worst] > tol:
        least = t_shape_formation_min_separation(shape, r)
        raise GeometryError(
            f"{func}: at separation {s:.6g} robot {ROBOTS[worst]} overlaps the object by {depths[worst]:.3g} "
            f"(the smallest feasible separation is {least:.6g})"
        )
    log.debug("%s: s=%.6g, clearances %s", func, s, ", ".join(f"{-d:.3g}" for d in depths))
    return [(float(x), float(y)) for x, y in centres]


# --------------------------------------------------------------------------- convex objects


def convex_escapes_between_two_discs(min_width: float, gap: float) -> bool:
    """Whether a convex object passes between two discs: ``min_width < gap``.

    A convex object passes through the gap between two discs (the segment
    joining their surfaces along the centre line, ``gap`` long) exactly when
    its minimum width is below the gap: with its narrowest direction along
    the centre line it translates through, and otherwise its chord on that
    line, which must lie in the gap as it crosses, is at some moment at
    least its minimum width. At equality the object passes touching both
    discs, which contact that allows (a boundary case); the paper's strict
    form is kept here.

    Parameters
    ----------
    min_width : float
        The object's minimum width (:func:`minimum_width`), > 0.
    gap : float
        Distance between the discs' surfaces.

    Returns
    -------
    bool
    """
    w = _positive("convex_escapes_between_two_discs", "min_width", min_width)
    g = _finite("convex_escapes_between_two_discs", "gap", gap)
    return w < g


def minimum_width(polygon: Polygon) -> float:
    """Minimum width of a polygon's convex hull, by rotating calipers.

    The minimum over directions of the distance between two parallel
    supporting lines is attained with one line along a hull edge; for each
    edge the farthest hull vertex from its line (the antipodal vertex,
    advanced monotonically around the hull) gives that edge's width.

    Parameters
    ----------
    polygon : shapely.geometry.Polygon
        Any valid polygon with area > 0 (only its convex hull matters).

    Returns
    -------
    float

    Raises
    ------
    GeometryError
        For anything but a valid polygon with area > 0.
    """
    if not isinstance(polygon, Polygon) or polygon.is_empty or not polygon.is_valid or polygon.area <= 0:
        raise GeometryError(f"minimum_width: polygon must be a valid Polygon with area > 0, got {polygon!r:.80}")
    hull = orient(polygon.convex_hull, 1.0)
    xy = np.asarray(hull.exterior.coords, dtype=np.float64)[:-1]
    n = len(xy)

    def height(i: int, j: int) -> float:
        """Distance of vertex j from the line of edge (i, i+1); >= 0 on a counter-clockwise hull."""
        a, b, p = xy[i], xy[(i + 1) % n], xy[j % n]
        e = b - a
        return float((e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])) / math.hypot(e[0], e[1]))

    best = math.inf
    j = 1
    for i in range(n):
        j = max(j, i + 1)
        while height(i, j + 1) >= height(i, j) and j + 1 < i + n:
            j += 1
        best = min(best, height(i, j))
    return best
