"""Sufficient caging conditions for two curved effectors on an antipodal element pair.

Each function returns the largest separation ``s`` (distance between the
effectors' contact points) below which the paper's §5.1-style argument
proves that no escape exists, or ``None`` where the argument does not
apply. The cage builders (:mod:`cageplan.cages.pairs`) report the value as
``analytic_caged_max``; an empirical ``caged_max`` below it would mean a
certified escape where theory says none exists, which is a bug.

All three arguments use only points of the object that stay rigidly
placed (vertices, or segments of edges) and the fact that a point of the
object inside an effector's hollow can leave it only through the opening:
crossing the solid wall is a collision.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)


def cup_pair_caged_max(length: float, radius_a: float, radius_b: float) -> float | None:
    """Sufficient caging bound of a vertex–vertex pair in two hemispherical cups.

    Derivation. Let the cups' inner poles be ``s`` apart on the pair line,
    with inner radii ``ρa``, ``ρb``, and let the object's vertices ``u``, ``v``
    (``|u - v| = d`` for ever: the object is rigid) start at the poles. A
    cup's inside is a half-ball bounded by its solid wall and its mouth
    disc; a point of the object inside it can leave only through the mouth.
    Escaping needs one vertex to leave first (or both at once), say ``u``
    crossing mouth A while ``v`` is still in half-ball B. The farthest a point
    of mouth A (radius ``ρa``, its centre ``m = s - ρa - ρb`` from B's centre)
    can be from half-ball B is ``sqrt(m² + ρa²) + ρb``. So while
    ``d > sqrt(m² + ρa²) + ρb`` and ``d > sqrt(m² + ρb²) + ρa`` no escape
    exists, i.e. for every ``s < ρa + ρb + min(sqrt((d-ρb)² - ρa²), sqrt((d-ρa)² - ρb²))``.

    Returns
    -------
    caged_max : float or None
        ``None`` when ``d <= ρa + ρb`` (the bound is empty).
    """
    first, second = (length - radius_b) ** 2 - radius_a**2, (length - radius_a) ** 2 - radius_b**2
    if length <= radius_a + radius_b or min(first, second) <= 0:
        return None
    return float(radius_a + radius_b + np.sqrt(min(first, second)))


def cup_plate_caged_max(height: float, face_inradius: float, radius: float) -> float | None:
    """Sufficient caging bound of a vertex–face pair: a hemispherical cup on the vertex, a plate on the face.

    Derivation. Let the cup (inner radius ``ρ``) hold the vertex ``u`` in its
    half-ball, and let the plate's surface be ``s`` from the cup's pole,
    large enough to act as a plane for every point within ``ρ + h + r`` of
    the axis. The object contains the segment from ``u`` to its foot ``p`` on
    the face (length ``h``) and the disc ``D`` of radius ``r`` around ``p`` in
    the face. To escape, ``u`` must cross the cup's mouth disc. At that moment:

    - the direction ``d`` from ``u`` to ``p`` cannot point below the mouth plane,
      since a straight segment from the mouth going down enters the
      half-ball and, as ``h > 2ρ`` puts ``p`` outside it, must leave through
      the cup's wall;
    - ``D`` must lie on the near side of the plate: its highest point,
      ``ρ + h d_z + r sqrt(1 - d_z²)``, is at most ``s``.

    That expression is concave in ``d_z`` on ``[0, 1]``, so it is smallest at
    an end: ``ρ + min(h, r)``. Hence no escape exists while ``s < ρ + min(h, r)``.

    Returns
    -------
    caged_max : float or None
        ``None`` when ``h <= 2ρ`` (the argument does not apply).
    """
    if height <= 2.0 * radius:
        return None
    return float(radius + min(height, face_inradius))


@dataclass(frozen=True)
class Trough:
    """An open half-cylinder effector, as the edge–edge bound sees it.

    Attributes
    ----------
    radius : float
        Inner radius ``R``: the wall's rim (and the mouth) is ``R`` above the
        inner bottom line.
    length : float
        Length ``Λ`` of the wall along the axis; the contact point is its middle.
    """

    radius: float
    length: float


@dataclass(frozen=True)
class EdgeSpan:
    """Where an edge runs, along its own direction, relative to its contact point.

    Attributes
    ----------
    back : float
        Distance from the contact point (the foot of the pair's common
        perpendicular) to the edge's end behind it, ``>= 0``.
    ahead : float
        Distance to the end ahead of it, ``>= 0``.
    """

    back: float
    ahead: float


#: Fractions of an edge's in-trough part tried as the segment the bound holds on to.
SEGMENT_FRACTIONS = (1.0, 0.9, 0.8, 0.7, 0.6, 0.5)


def trough_pair_caged_max(
    length: float,
    cos_angle: float,
    spans: tuple[EdgeSpan, EdgeSpan],
    troughs: tuple[Trough, Trough],
    start_heights: tuple[float, float] = (0.0, 0.0),
) -> float | None:
    """Sufficient caging bound of an edge–edge pair held by two open half-cylinders.

    Set-up. World frame at trough A's contact point: z along the pair's
    common normal ``n`` (towards the object), A's axis along x. The object's
    edges ``e1`` (in A) and ``e2`` (in B) have contact points ``c1`` and
    ``c2 = c1 + h n`` (``h`` = ``length``) and directions ``u1``, ``u2`` with
    ``u1·u2 = cos θ``. Trough B's bottom line lies in the plane ``z = s``
    along ``u2``'s starting direction; its hollow spans ``s - R_B <= z <= s``.
    A trough's hollow ``V`` is the half-disc ``y² + (z - R)² <= R², z <= R``
    swept over its length ``Λ``.

    Take segments ``τ1 = c1 + [a-, a+] u1`` of ``e1`` and ``τ2 = c2 + [b-, b+] u2``
    of ``e2`` (``a- <= 0 <= a+``) that start inside the hollows. Let ``K`` be
    the set of object poses with ``τ1 ⊂ V_A`` and ``τ2 ⊂ V_B``. The hollows are
    convex, so ``τ ⊂ V`` is a condition on the segments' ends. A path out of
    ``K`` must take an end of ``τ1`` or ``τ2`` through its trough's opening,
    since crossing a wall is a collision: through the mouth (``z = R``), or
    out of an open end of the trough. ``K`` is bounded, so showing that
    neither can happen proves the cage.

    Orientation inside ``K``. Write ``A = u1·ẑ``, ``B = u2·ẑ``, ``C = n·ẑ``.
    A segment of length ``ℓ`` in a hollow rises by at most ``R``, so
    ``|A| <= R_A/ℓ1`` and ``|B| <= R_B/ℓ2``. Since ``(u1, u2, n)`` is rigid,
    ``C² = 1 - q(A, B)`` with ``q = (A² + B² - 2AB cos θ)/sin²θ``. If
    ``q < 1`` on that box, ``C`` never vanishes in ``K``: it keeps the sign
    it starts with (``C = 1``), and ``n`` leans at most ``S = sqrt(max q)``
    from vertical.

    Mouth of A. With an end of ``τ1`` at ``z = R_A``, the other end still at
    ``z >= 0`` and all of ``τ2`` at ``z <= s``:
    ``s >= R_A + h C - max(a+ A, a- A) + max(b+ B, b- B)``. The right side
    is concave on each quadrant of the ``(A, B)`` box (``C`` is the square
    root of a concave function, the max terms are linear there), so its
    minimum is at one of the nine corners of the quadrants. Below
    ``R_A + min`` the mouth cannot be reached. The mouth of B is the same with
    the roles swapped: ``s >= R_B + h C + max(a+ A, a- A) - max(b+ B, b- B)``.

    Ends. ``c1`` is in A's hollow, so ``|y(c1)| <= R_A``. ``c2`` is in B's, so
    it is within ``R_B`` of B's axis line in plan view, and ``c1`` is within
    ``R_B + h S`` of it. Those two strips meet at angle θ, which bounds
    ``|x(c1)| <= (R_B + h S + R_A |cos θ|)/sin θ``. ``τ1`` cannot reach an
    open end of A when that bound plus ``max(-a-, a+)`` is below ``Λ_A/2``.
    The same holds for ``τ2`` in B. These conditions do not depend on ``s``.
    If they fail, the argument does not apply. This happens for edges that
    are long next to the troughs: an edge end can then poke out of its
    trough's end while the object stays held.

    The bound is ``min`` over both mouths. Any choice of segments gives a
    valid bound, so the function tries the fractions ``SEGMENT_FRACTIONS``
    of each edge's in-trough part and keeps the largest. It also requires
    that the start lies in ``K``: each edge starts ``start_heights[k] + (s -
    contact)/2`` above its trough's bottom, which must stay ``<= R``.

    Parameters
    ----------
    length : float
        ``h``, the distance between the edges' lines.
    cos_angle : float
        ``u1·u2``.
    spans : (EdgeSpan, EdgeSpan)
        Each edge's extent around its contact point.
    troughs : (Trough, Trough)
    start_heights : (float, float)
        Height of each edge above its trough's bottom line at the contact
        separation (the builder's back-offs; 0 when the troughs rest on the edges).

    Returns
    -------
    caged_max : float or None
        ``None`` when the orientation is not confined or an edge can reach a
        trough's open end.
    """
    sin_angle = float(np.sqrt(max(0.0, 1.0 - cos_angle**2)))
    if sin_angle < 1e-9:
        log.info("edge-edge bound: parallel edges, the object can roll about them")
        return None
    contact = length + sum(start_heights)
    best = None
    for fraction_a in SEGMENT_FRACTIONS:
        for fraction_b in SEGMENT_FRACTIONS:
            segments = [
                _in_trough(span, trough, fraction)
                for span, trough, fraction in zip(spans, troughs, (fraction_a, fraction_b))
            ]
            bound = _segment_bound(length, cos_angle, segments, troughs)
            if bound is None:
                continue
            reach = [start_heights[k] + 0.5 * (bound - contact) for k in range(2)]
            if any(reach[k] > troughs[k].radius for k in range(2)):
                continue
            best = bound if best is None else max(best, bound)
    if best is None:
        log.info("edge-edge bound: no segment choice confines the object (an edge can reach a trough's open end)")
    return best


def _in_trough(span: EdgeSpan, trough: Trough, fraction: float) -> tuple[float, float]:
    half = 0.5 * trough.length
    return -fraction * min(span.back, half), fraction * min(span.ahead, half)


def _segment_bound(length, cos_angle, segments, troughs) -> float | None:
    lean = orientation_lean(length, cos_angle, segments, troughs)
    if lean is None or segments_reach_ends(length, cos_angle, segments, troughs, lean):
        return None
    return min(mouth_bounds(length, cos_angle, segments, troughs))


def _rises(segments, troughs) -> tuple[float, float] | None:
    """Largest ``|u·ẑ|`` of each segment inside its hollow: ``R / ℓ``."""
    spans = [high - low for low, high in segments]
    if min(spans) <= 0.0:
        return None
    return troughs[0].radius / spans[0], troughs[1].radius / spans[1]


def orientation_lean(length, cos_angle, segments, troughs) -> float | None:
    """``S``, the sine of the largest lean of the common normal from vertical while both segments are in their hollows.

    ``None`` when the segments do not keep the normal from lying flat.
    """
    rises = _rises(segments, troughs)
    if rises is None:
        return None
    rise_a, rise_b = rises
    lean_sq = (rise_a**2 + rise_b**2 + 2.0 * rise_a * rise_b * abs(cos_angle)) / (1.0 - cos_angle**2)
    return float(np.sqrt(lean_sq)) if lean_sq < 1.0 else None


def segments_reach_ends(length, cos_angle, segments, troughs, lean) -> bool:
    """Whether either segment might reach its trough's open end (see :func:`trough_pair_caged_max`)."""
    sin_angle = np.sqrt(1.0 - cos_angle**2)
    for k in range(2):
        own, other = troughs[k], troughs[1 - k]
        low, high = segments[k]
        centre = (other.radius + length * lean + own.radius * abs(cos_angle)) / sin_angle
        if centre + max(-low, high) >= 0.5 * own.length:
            return True
    return False


def mouth_bounds(length, cos_angle, segments, troughs) -> tuple[float, float]:
    """Smallest separations at which a segment end can reach trough A's mouth, and B's.

    The minimum of a function concave on each quadrant of the ``(A, B)``
    box, taken over the nine corners of the quadrants.
    """
    (a_low, a_high), (b_low, b_high) = segments
    rise_a, rise_b = _rises(segments, troughs)
    sin_sq = 1.0 - cos_angle**2
    mouth_a, mouth_b = np.inf, np.inf
    for a in (-rise_a, 0.0, rise_a):
        for b in (-rise_b, 0.0, rise_b):
            vertical = np.sqrt(max(0.0, 1.0 - (a * a + b * b - 2.0 * a * b * cos_angle) / sin_sq))
            rise_1 = max(a_high * a, a_low * a)
            rise_2 = max(b_high * b, b_low * b)
            mouth_a = min(mouth_a, troughs[0].radius + length * vertical - rise_1 + rise_2)
            mouth_b = min(mouth_b, troughs[1].radius + length * vertical + rise_1 - rise_2)
    return float(mouth_a), float(mouth_b)
