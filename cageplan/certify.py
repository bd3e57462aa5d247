"""Certification of escape paths by conservative advancement (docs/architecture.md §5).

Motion bounds
-------------
Along a segment from state ``a`` to ``b`` (linear translation ``Δp``,
slerp rotation by ``θ`` about a fixed world axis ``w``, as OMPL
interpolates), a point at ``r`` from the object's centre moves, between
parameters ``t0`` and ``t1 = t0 + Δt``, by

    u = Δt Δp + (Rot(w, Δt θ) - I) r',   r' = R(t0) r.

The rotational part lies in the plane normal to ``w`` and is no longer than
``Δt θ |r'_⊥| <= Δt θ L_i``, where ``L_i`` bounds the distance of the
piece's points from the centre. Hence, for any unit ``n``,

    |u| <= Δt (|Δp| + θ L_i)                          (isotropic)
    n . u <= Δt (max(0, n . Δp) + θ L_i sqrt(1 - (n . w)^2))   (towards n)

(the projection of a vector normal to ``w`` on ``n`` is at most its length
times ``|n - (n . w) w|``). Both bounds grow with ``Δt``, so they hold for
every parameter in the step, and they add up over consecutive steps and
segments.

Stepping
--------
Each pair (object piece ``A_i``, obstacle geometry ``B_j``) is measured at
some state: its distance ``d`` and, when the world offers it
(:class:`Separations`), a unit direction ``n`` with the slab width
``g = min_B n.x - max_A n.x`` from exact support functions. No point of
``A_i`` can reach ``B_j`` while its isotropic motion since the measurement
stays below ``d``: every point of ``A_i`` is at least ``d`` from ``B_j``. Nor
while its motion towards ``n`` stays below ``g``: ``A_i`` stays inside the
half-space ``n . x < min_B n . x`` that ``B_j`` lies beyond (this needs no
convexity of ``A_i``; ``B_j``'s support is taken over the hull of what FCL
holds). Either bound suffices, so a pair keeps two budgets,
``STEP_SAFETY d`` and ``STEP_SAFETY g``, which every step spends at the
rates above; the step is the largest that leaves every pair one unspent
budget, and only the pairs that ran out are measured again. An object
sliding along a table it touches spends nothing of the table's
directional budget (``n . Δp = 0``), so the slide costs a few steps where
the isotropic bound needs ``|Δp| / c`` of them.

Without a :class:`Separations` oracle the whole object is one pair measured
by ``clearance``: the isotropic advancement of the first versions. A
measured distance below the floor ``ε`` fails the path: it is never reported
as an escape.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .geometry.transforms import quat_angle, quat_to_matrix, slerp

log = logging.getLogger(__name__)

#: Fraction of a measured distance (or slab width) a step may spend, so a step never exactly closes the gap.
STEP_SAFETY = 0.95


@dataclass(frozen=True)
class Separations:
    """A world's per-pair separation oracle for directional advancement.

    Attributes
    ----------
    measure : callable
        ``measure(position (3,), quat (4,), pair) -> (distance, direction (3,), gap)``; ``gap`` is ``-inf``
        when no separating slab is known (see :meth:`cageplan.world.CollisionWorld.separation`).
    radii : (k,) float
        ``L_i`` of each pair's object piece.
    """

    measure: Callable
    radii: np.ndarray

    def remembering(self, position: np.ndarray, quat: np.ndarray) -> "Separations":
        """The same oracle, measuring each pair at one pose (the start) only once.

        Every probe and every certified path begins at the start: its first
        step measures every pair there, and so does the start's clearance.

        Parameters
        ----------
        position : (3,) float
        quat : (4,) float
        """
        anchor = (np.array(position, dtype=np.float64), np.array(quat, dtype=np.float64))
        memo: dict = {}
        measure = self.measure

        def measured(at_position, at_quat, pair):
            if np.array_equal(at_position, anchor[0]) and np.array_equal(at_quat, anchor[1]):
                if pair not in memo:
                    memo[pair] = measure(at_position, at_quat, pair)
                return memo[pair]
            return measure(at_position, at_quat, pair)

        return Separations(measured, self.radii)

    def smallest(self, position: np.ndarray, quat: np.ndarray) -> float:
        """The smallest distance over every pair at a pose: the clearance (:meth:`CollisionWorld.clearance`)."""
        return min(self.measure(position, quat, pair)[0] for pair in range(len(self.radii)))


@dataclass(frozen=True)
class Certificate:
    """Outcome of certifying one path.

    Attributes
    ----------
    certified : bool
    min_clearance : float
        Smallest distance measured along the path.
    steps : int
        States at which distances were measured.
    failed_segment : int
        Index of the first segment that failed, or -1.
    failed_at : (7,) float or None
        The state where the clearance fell below the floor.
    reason : str
        Empty when certified.
    queries : int
        Distance measurements (pairs times states measured; equals ``steps`` for isotropic advancement).
    """

    certified: bool
    min_clearance: float
    steps: int
    failed_segment: int = -1
    failed_at: np.ndarray | None = None
    reason: str = ""
    queries: int = 0


def interpolate(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    """OMPL SE(3) interpolation between two ``(7,)`` states."""
    position = a[:3] + t * (b[:3] - a[:3])
    return np.concatenate([position, slerp(a[3:], b[3:], t)])


def rotation_axis(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The fixed world axis ``(3,)`` of the slerp from quaternion ``a`` to ``b`` (any unit vector if they agree)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if float(a @ b) < 0.0:
        b = -b
    # relative rotation a^-1 b in the body frame; its axis turned into the world by R(a)
    w0, v0 = a[0], -a[1:]
    w1, v1 = b[0], b[1:]
    vector = w0 * v1 + w1 * v0 + np.cross(v0, v1)
    length = float(np.linalg.norm(vector))
    if length < 1e-15:
        return np.array([0.0, 0.0, 1.0])
    return quat_to_matrix(a) @ (vector / length)


def certify_path(
    path: np.ndarray,
    clearance: Callable,
    radius: float,
    floor: float,
    max_steps: int = 200_000,
    separations: Separations | None = None,
) -> Certificate:
    """Certify a piecewise SE(3) path.

    Parameters
    ----------
    path : (n, 7) float
        States ``x, y, z, qw, qx, qy, qz``.
    clearance : callable
        ``clearance(position (3,), quat (4,)) -> float``, the distance to the nearest obstacle (true geometry,
        solids); used when ``separations`` is ``None``.
    radius : float
        ``L``, the largest distance of an object point from its centre.
    floor : float
        Smallest distance accepted.
    max_steps : int
        Budget of states measured; exceeding it fails the path.
    separations : Separations, optional
        Per-pair distances and separating directions: directional advancement (module docstring).

    Returns
    -------
    certificate : Certificate
    """
    path = np.asarray(path, dtype=np.float64)
    if len(path) == 0:
        return Certificate(False, np.nan, 0, reason="empty path")
    if separations is None:
        measure = _whole_object(clearance)
        radii = np.array([float(radius)])
    else:
        measure, radii = separations.measure, np.asarray(separations.radii, dtype=np.float64)
    pairs = len(radii)
    near = np.zeros(pairs)  # isotropic budget left per pair
    slab = np.full(pairs, -np.inf)  # directional budget left per pair
    normal = np.zeros((pairs, 3))
    steps = queries = 0
    lowest = np.inf

    def remeasure(state: np.ndarray, which) -> str:
        """Measure ``which`` pairs at ``state``; the failure text if one is closer than the floor."""
        nonlocal queries, lowest
        for k in which:
            d, n, g = measure(state[:3], state[3:], int(k))
            queries += 1
            lowest = min(lowest, d)
            if d < floor:
                return f"clearance {d:.3g} below floor {floor:.3g}"
            near[k] = STEP_SAFETY * d
            slab[k] = STEP_SAFETY * g if g > 0.0 else -np.inf
            normal[k] = n
        return ""

    failure = remeasure(path[0], range(pairs))
    steps += 1
    if failure:
        return Certificate(False, lowest, steps, 0, path[0], failure + " on segment 0", queries)
    for index in range(len(path) - 1):
        a, b = path[index], path[index + 1]
        shift = b[:3] - a[:3]
        theta = quat_angle(a[3:], b[3:])
        axis = rotation_axis(a[3:], b[3:])
        iso_rate = float(np.linalg.norm(shift)) + theta * radii
        t = 0.0
        while True:
            towards = np.maximum(0.0, normal @ shift)
            sine = np.sqrt(np.maximum(0.0, 1.0 - (normal @ axis) ** 2))
            dir_rate = towards + theta * radii * sine
            horizon = np.maximum(_reach(near, iso_rate), _reach(slab, dir_rate))
            step = max(0.0, float(horizon.min()))
            if t + step >= 1.0:
                near -= (1.0 - t) * iso_rate
                slab -= (1.0 - t) * dir_rate
                break
            near -= step * iso_rate
            slab -= step * dir_rate
            t += step
            state = interpolate(a, b, t)
            steps += 1
            failure = remeasure(state, np.flatnonzero(horizon <= step * (1.0 + 1e-9) + 1e-15))
            if failure:
                return Certificate(False, lowest, steps, index, state, f"{failure} on segment {index}", queries)
            if steps >= max_steps:
                return Certificate(False, lowest, steps, index, state, f"step budget {max_steps} used up", queries)
    return Certificate(True, float(lowest), steps, queries=queries)


def _reach(budget: np.ndarray, rate) -> np.ndarray:
    """Parameter each budget lasts at its rate: ``inf`` at rate 0, ``-inf`` for no budget."""
    with np.errstate(divide="ignore", invalid="ignore"):
        reach = np.where(rate > 0.0, budget / np.where(rate > 0.0, rate, 1.0), np.inf)
    return np.where(np.isneginf(budget), -np.inf, reach)


def _whole_object(clearance: Callable) -> Callable:
    """The whole object as one pair measured by ``clearance`` (isotropic advancement)."""

    def measure(position, quat, pair):
        return float(clearance(position, quat)), np.zeros(3), -np.inf

    return measure
