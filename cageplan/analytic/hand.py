r"""Caging-based grasping of a torus by the articulated hand with rigid and soft parts (Maeda et al.).

The hand (:mod:`cageplan.cages.hand` builds its bodies) has ``n`` = 2 or 3
fingers on a flat palm, circularly symmetric about the palm's vertical axis
through ``centre``: finger ``k`` has its base on the palm's underside
(height ``z_palm``) at ``base_radius`` ``b`` from the axis, at the azimuth
``φ_k = 2πk/n``. Each finger has three straight links of lengths
``l1, l2, l3`` and two rotary joints (between links 1-2 and 2-3), bending in
the finger's vertical plane through the axis.

Joint law (ours): link 1 hangs straight down; both joints turn by the same
angle ``θ`` toward the axis (``θ1 = θ2 = θ``, equal on every finger), so
link 2 points ``θ`` and link 3 ``2θ`` inward from straight down. In the
finger's plane (``ρ`` outward from the axis, ``z`` up) the fingertip (the far
end of link 3's centre line) is at

    ``ρ_tip(θ) = b - l2 sin θ - l3 sin 2θ``,
    ``z_tip(θ) = z_palm - l1 - l2 cos θ - l3 cos 2θ``.

The closing parameter, the separation ``s`` of the cage, is the fingertip
distance ``d_tip``: the distance between the two fingertips for two fingers
(``d_tip = 2 ρ_tip``), the side of the fingertips' equilateral triangle for
three (``d_tip = √3 ρ_tip``). ``θ`` runs over ``[0, θ_max]``, where
``θ_max`` is the first angle (at most 90°) at which ``ρ_tip`` stops
decreasing or reaches the axis; ``d_tip`` is strictly decreasing there, and
:meth:`HandKinematics.theta_of` inverts it by bisection. The separations are
``[d_tip(θ_max), d_tip(0) = c_n b]``.

``D``, the distance between the soft parts at the tips, is
``d_tip - 2 r_s`` (``r_s``: the soft radius; without soft parts the rigid
half-size ``h = max(width, thickness)/2`` stands in, a lower bound of the
rigid gap).

The paper's conditions for a torus of tube (minor) radius ``r``:

- eq. (3), the rigid part cages: ``d_tip <= 2r`` (the tube cannot pass
  between the fingertips): holds for ``s <= 2r``, so ``condition_rigid = 2r``;
- eq. (4), the soft part holds: ``D < 2r``, for ``s < 2r + 2 r_s``:
  ``condition_soft = 2r + 2 r_s``;
- the object is inside: the closed curve through the hand (palm centre ->
  finger ``i`` base -> its joints -> tip ``i`` -> tip ``j`` -> finger ``j``'s
  joints -> base ``j`` -> palm centre) crosses the torus's hole an odd number
  of times, the hole being the disc of radius ``R`` (the major radius) in the
  torus's mid-plane, centred on its axis (:func:`disc_crossings`). For three
  fingers any pair's loop counts.

Both conditions are sufficient, not tight: the rigid tips have width, so the
rigid gap is narrower than ``d_tip``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import GeometryError

log = logging.getLogger(__name__)

#: ``d_tip = TIP_FACTOR[n] * ρ_tip``: two tips across the axis, or the side of the tips' triangle.
TIP_FACTOR = {2: 2.0, 3: math.sqrt(3.0)}
_SAMPLES = 4096


@dataclass(frozen=True)
class HandKinematics:
    """The articulated hand's fingers: the joint law ``θ1 = θ2 = θ`` and ``s = d_tip(θ)``.

    Attributes
    ----------
    fingers : int
        ``n``, 2 or 3.
    base_radius : float
        ``b``, > 0.
    link_lengths : (3,) tuple of float
        ``(l1, l2, l3)``, each > 0.
    z_palm : float
        Height of the palm's underside (the finger bases).
    centre : (2,) tuple of float
        The palm's axis ``(x, y)``.
    soft_radius : float or None
        ``r_s`` of the soft parts (``None``: rigid).
    half_size : float
        ``h``, half the link's larger cross-section side.
    """

    fingers: int
    base_radius: float
    link_lengths: tuple
    z_palm: float = 0.0
    centre: tuple = (0.0, 0.0)
    soft_radius: float | None = None
    half_size: float = 0.0

    def __post_init__(self):
        if self.fingers not in TIP_FACTOR:
            raise GeometryError(f"HandKinematics: fingers must be 2 or 3, got {self.fingers!r}")
        lengths = tuple(float(v) for v in self.link_lengths)
        if len(lengths) != 3 or not all(math.isfinite(v) and v > 0 for v in lengths):
            raise GeometryError(f"HandKinematics: link_lengths must be 3 numbers > 0, got {self.link_lengths!r}")
        object.__setattr__(self, "link_lengths", lengths)
        if not (math.isfinite(self.base_radius) and self.base_radius > 0):
            raise GeometryError(f"HandKinematics: base_radius must be a number > 0, got {self.base_radius!r}")

    @property
    def factor(self) -> float:
        """``c_n``: ``d_tip = c_n ρ_tip``."""
        return TIP_FACTOR[self.fingers]

    def tip_radius(self, theta):
        """``ρ_tip(θ)``: the fingertip's distance from the axis (signed: negative past it), float or (k,) array."""
        _, l2, l3 = self.link_lengths
        return self.base_radius - l2 * np.sin(theta) - l3 * np.sin(2.0 * theta)

    def d_tip(self, theta):
        """``d_tip(θ) = c_n ρ_tip(θ)``, float or (k,) array."""
        return self.factor * self.tip_radius(theta)

    @cached_property
    def theta_max(self) -> float:
        """The largest bending angle: where ``ρ_tip`` first stops decreasing or reaches 0, at most π/2."""
        _, l2, l3 = self.link_lengths
        theta = np.linspace(0.0, 0.5 * math.pi, _SAMPLES)
        slope = -l2 * np.cos(theta) - 2.0 * l3 * np.cos(2.0 * theta)
        bad = (slope >= 0.0) | (self.tip_radius(theta) <= 0.0)
        if not bad.any():
            return 0.5 * math.pi
        first = int(np.argmax(bad))
        lo, hi = float(theta[first - 1]), float(theta[first])

        def ok(t: float) -> bool:
            return -l2 * math.cos(t) - 2.0 * l3 * math.cos(2.0 * t) < 0.0 and self.tip_radius(t) > 0.0

        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if ok(mid) else (lo, mid)
        return lo

    def separation_range(self) -> tuple[float, float]:
        """``(d_tip(θ_max), d_tip(0))``: the separations the hand can take."""
        return float(self.d_tip(self.theta_max)), float(self.d_tip(0.0))

    def theta_of(self, separation: float) -> float:
        """The bending angle ``θ`` with ``d_tip(θ) = s`` (bisection; ``d_tip`` decreases on ``[0, θ_max]``).

        Raises
        ------
        GeometryError
            ``s`` outside :meth:`separation_range`.
        """
        s = float(separation)
        low, high = self.separation_range()
        tol = 1e-12 * max(1.0, high)
        if not (low - tol <= s <= high + tol):
            raise GeometryError(
                f"hand: separation (the fingertip distance d_tip) must be from {low:.6g} (fingers bent by "
                f"{math.degrees(self.theta_max):.4g} deg) to {high:.6g} (fingers straight), got {s:.6g}"
            )
        lo, hi = 0.0, self.theta_max
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.d_tip(mid) > s else (lo, mid)
        return 0.5 * (lo + hi)

    def distances(self, separation: float) -> tuple[float, float]:
        """``(d_tip, D)`` at a separation: ``d_tip = s`` and ``D = d_tip - 2 r_s`` (``r_s``, else ``h``)."""
        self.theta_of(separation)  # range check
        radius = self.soft_radius if self.soft_radius is not None else self.half_size
        return float(separation), float(separation) - 2.0 * radius

    def radial(self, finger: int) -> np.ndarray:
        """(3,) unit vector from the axis out to finger ``finger``'s base (azimuth ``2π k/n``)."""
        phi = 2.0 * math.pi * finger / self.fingers
        return np.array([math.cos(phi), math.sin(phi), 0.0])

    def joints(self, theta: float) -> np.ndarray:
        """The fingers' centre-line points at a bending angle.

        Returns
        -------
        points : (n, 4, 3) float
            Per finger: its base (on the palm's underside), the joints 1-2 and
            2-3, and its tip.
        """
        l1, l2, l3 = self.link_lengths
        axis = np.array([self.centre[0], self.centre[1], self.z_palm])
        down = np.array([0.0, 0.0, -1.0])
        points = np.empty((self.fingers, 4, 3))
        for k in range(self.fingers):
            out = self.radial(k)
            points[k, 0] = axis + self.base_radius * out
            points[k, 1] = points[k, 0] + l1 * down
            points[k, 2] = points[k, 1] + l2 * (math.cos(theta) * down - math.sin(theta) * out)
            points[k, 3] = points[k, 2] + l3 * (math.cos(2 * theta) * down - math.sin(2 * theta) * out)
        return points

    def loops(self, theta: float) -> list:
        """Closed polylines through the hand: palm centre, finger ``i`` down to its tip, tip ``j`` up to its base.

        Returns
        -------
        loops : list of (11, 3) float
            One per pair of fingers (one for two fingers, three for three);
            first point repeated last.
        """
        points = self.joints(theta)
        axis = np.array([self.centre[0], self.centre[1], self.z_palm])
        pairs = [(0, 1)] if self.fingers == 2 else [(0, 1), (1, 2), (2, 0)]
        return [np.vstack([axis, points[i], points[j][::-1], axis]) for i, j in pairs]


def disc_crossings(polyline, centre, normal, radius: float) -> int:
    """How many segments of a polyline cross a disc.

    A segment crosses when its ends lie on opposite sides of the disc's plane
    (an end on the plane counts as on the positive side, so a polyline that
    touches the plane at a vertex is counted consistently) and the segment
    meets the plane strictly inside the disc.

    Parameters
    ----------
    polyline : (k, 3) float
        Its vertices, in order (close a loop by repeating the first).
    centre : (3,) float
    normal : (3,) float
        The disc's plane normal (any length > 0).
    radius : float

    Returns
    -------
    int
        The number of crossings; odd for a closed loop that links the disc's rim.
    """
    points = np.asarray(polyline, dtype=np.float64)
    centre, normal = np.asarray(centre, dtype=np.float64), np.asarray(normal, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise GeometryError(f"disc_crossings: polyline must be a (k, 3) array, got shape {points.shape}")
    scale = float(np.linalg.norm(normal))
    if not scale > 0:
        raise GeometryError(f"disc_crossings: normal must be non-zero, got {normal.tolist()}")
    heights = (points - centre) @ (normal / scale)
    count = 0
    for a, b, ha, hb in zip(points[:-1], points[1:], heights[:-1], heights[1:]):
        if (ha >= 0.0) == (hb >= 0.0):
            continue
        hit = a + (ha / (ha - hb)) * (b - a)
        if np.linalg.norm(hit - centre) < radius:
            count += 1
    return count


def torus_inside(hand: HandKinematics, theta: float, major_radius: float, pose) -> bool:
    """Whether some finger loop of the hand at ``θ`` crosses the torus's hole disc an odd number of times.

    Parameters
    ----------
    hand : HandKinematics
    theta : float
    major_radius : float
        ``R``: the disc's radius.
    pose : (4, 4) float
        The torus's pose (its axis is its local z).
    """
    pose = np.asarray(pose, dtype=np.float64)
    return any(disc_crossings(loop, pose[:3, 3], pose[:3, 2], major_radius) % 2 == 1 for loop in hand.loops(theta))


def torus_conditions(hand: HandKinematics, minor_radius: float, major_radius: float, pose) -> dict:
    """The paper's references for a torus in the hand, for the cage's ``analytic`` dict.

    Parameters
    ----------
    hand : HandKinematics
    minor_radius, major_radius : float
        ``r`` (tube) and ``R``.
    pose : (4, 4) float
        The torus's start pose.

    Returns
    -------
    references : dict
        ``condition_rigid``: ``2r``, the largest ``s`` with eq. (3), absent
        when below the hand's smallest separation (capped at the largest);
        ``condition_soft``: ``2r + 2 r_s``, the supremum of eq. (4) (absent
        without soft parts; capped likewise); ``object_inside``: the loop
        test at ``condition_rigid`` (False when eq. (3) never holds).
    """
    low, high = hand.separation_range()
    references = {}
    rigid = 2.0 * minor_radius
    if rigid >= low:
        references["condition_rigid"] = min(rigid, high)
    if hand.soft_radius is not None and rigid + 2.0 * hand.soft_radius > low:
        references["condition_soft"] = min(rigid + 2.0 * hand.soft_radius, high)
    at = references.get("condition_rigid")
    references["object_inside"] = bool(at is not None and torus_inside(hand, hand.theta_of(at), major_radius, pose))
    log.debug("torus r=%.6g R=%.6g in a %d-finger hand: %s", minor_radius, major_radius, hand.fingers, references)
    return references
