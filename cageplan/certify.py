"""Certification of escape paths by conservative advancement (docs/architecture.md §5).

Along a segment (linear translation, slerp rotation, as OMPL interpolates),
no object point moves farther than ``(|Δp| + L θ) Δt`` for a parameter step
``Δt``, where ``θ`` is the segment's rotation angle and ``L`` bounds every
point's distance to the centre. At a state with clearance ``c`` any step
whose bound is below ``c`` is collision-free, so the certifier advances by
that step and measures again. A clearance below the floor ``ε`` anywhere
fails the path: it is never reported as an escape.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .geometry.transforms import quat_angle, slerp

log = logging.getLogger(__name__)

#: Fraction of the clearance used per step, so a step never exactly closes the gap.
STEP_SAFETY = 0.95


@dataclass(frozen=True)
class Certificate:
    """Outcome of certifying one path.

    Attributes
    ----------
    certified : bool
    min_clearance : float
        Smallest clearance met along the path.
    steps : int
        Clearance evaluations made.
    failed_segment : int
        Index of the first segment that failed, or -1.
    failed_at : (7,) float or None
        The state where the clearance fell below the floor.
    reason : str
        Empty when certified.
    """

    certified: bool
    min_clearance: float
    steps: int
    failed_segment: int = -1
    failed_at: np.ndarray | None = None
    reason: str = ""


def interpolate(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    """OMPL SE(3) interpolation between two ``(7,)`` states."""
    position = a[:3] + t * (b[:3] - a[:3])
    return np.concatenate([position, slerp(a[3:], b[3:], t)])


def certify_path(
    path: np.ndarray,
    clearance: Callable,
    radius: float,
    floor: float,
    max_steps: int = 200_000,
) -> Certificate:
    """Certify a piecewise SE(3) path.

    Parameters
    ----------
    path : (n, 7) float
        States ``x, y, z, qw, qx, qy, qz``.
    clearance : callable
        ``clearance(position (3,), quat (4,)) -> float``, the signed distance to
        the nearest obstacle (true geometry, solids).
    radius : float
        ``L``, the largest distance of an object point from its centre.
    floor : float
        Smallest clearance accepted.
    max_steps : int
        Evaluation budget; exceeding it fails the path.

    Returns
    -------
    certificate : Certificate
    """
    path = np.asarray(path, dtype=np.float64)
    steps = 0
    lowest = np.inf
    if len(path) == 0:
        return Certificate(False, np.nan, 0, reason="empty path")
    for index in range(max(1, len(path) - 1)):
        a = path[index]
        b = path[index + 1] if len(path) > 1 else a
        speed = float(np.linalg.norm(b[:3] - a[:3])) + radius * quat_angle(a[3:], b[3:])
        t = 0.0
        while True:
            state = interpolate(a, b, t)
            c = clearance(state[:3], state[3:])
            steps += 1
            lowest = min(lowest, c)
            if c < floor:
                return Certificate(
                    False, lowest, steps, index, state, f"clearance {c:.3g} below floor {floor:.3g} on segment {index}"
                )
            if steps >= max_steps:
                return Certificate(False, lowest, steps, index, state, f"step budget {max_steps} used up")
            if t >= 1.0 or speed == 0.0:
                break
            t = min(1.0, t + STEP_SAFETY * c / speed)
    return Certificate(True, float(lowest), steps)
