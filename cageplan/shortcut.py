"""Greedy line-of-sight shortcuts of an escape path, before it is certified.

A planner's path wanders: RRT joins random extensions. Certification measures
distances along every segment, so fewer, shorter segments cost fewer
measurements. From each kept state the shortcut jumps to the farthest later
state that a straight SE(3) motion (linear translation, slerp rotation, as
certification interpolates) reaches with every discrete check free, at
``SHORTCUT_COARSENING`` times the resolution the planner checked its own
motions. The result is only a candidate: it is certified like any path, and
the caller falls back to a shortcut checked at the planning resolution and then
to the planner's own path if it fails, so a coarse check that misses an
obstacle costs time, never soundness, and no escape the finer shortcut would
have given is lost.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .certify import interpolate
from .geometry.transforms import quat_angle

log = logging.getLogger(__name__)

#: Validity checks a shortcut may spend, as a multiple of the states the planner's path has when discretised at the
#: planning resolution: a failed jump costs up to a full segment of checks, and a path of n states tries up to
#: n (n - 1) / 2 jumps.
SHORTCUT_CHECK_FACTOR = 4.0
#: The shortcut checks its jumps this many times coarser than the planning resolution. Measured on the torus at
#: 20 mm (60 RRT queries each, interleaved): certification / planning 0.91 at 1x, 0.78 at 2x, 0.52 at 4x, where one
#: shortcut in 60 failed certification and its planned path was certified instead.
SHORTCUT_COARSENING = 4.0


@dataclass(frozen=True)
class Shortcut:
    """A shortened path.

    Attributes
    ----------
    path : (m, 7) float
        The kept states, first and last included (``m <= n``).
    checks : int
        Validity checks spent.
    length_before, length_after : float
        Translational length of the path before and after.
    """

    path: np.ndarray
    checks: int
    length_before: float
    length_after: float


def path_length(path: np.ndarray) -> float:
    """Translational length of an ``(n, 7)`` path."""
    path = np.asarray(path, dtype=np.float64)
    if len(path) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(path[:, :3], axis=0), axis=1).sum())


def motion_steps(a: np.ndarray, b: np.ndarray, length_scale: float, resolution: float) -> int:
    """Discrete checks that keep every object point's motion between two checks within ``resolution``."""
    motion = float(np.linalg.norm(b[:3] - a[:3])) + length_scale * quat_angle(a[3:], b[3:])
    return max(1, math.ceil(motion / resolution))


def shortcut_path(
    path: np.ndarray,
    is_valid: Callable,
    length_scale: float,
    resolution: float,
    center: np.ndarray | None = None,
    goal_radius: float = math.inf,
    coarsening: float = SHORTCUT_COARSENING,
) -> Shortcut:
    """Greedy line-of-sight shortcuts, then turns dropped where the straight moves stay free.

    1. **Far-region cut.** The path ends where its centre first reaches ``goal_radius`` from ``center``: the
       escape is complete there, and the planner's goal sample lies farther, at a random orientation.
    2. **Line of sight.** From each kept state, jump to the farthest later state a straight motion reaches.
    3. **No needless turns.** Each later state takes its predecessor's orientation where both motions next to it
       stay free: a planner's random orientations make every point of the object sweep, and certification pays
       for a turn in proportion to the object's radius.

    Parameters
    ----------
    path : (n, 7) float
        A path whose own segments passed the planner's discrete checks.
    is_valid : callable
        ``is_valid(position (3,), quat (4,)) -> bool`` at the planning margin.
    length_scale : float
        ``L``, the object's radius.
    resolution : float
        The planning resolution: the largest motion of an object point between two of the planner's checks
        (the shortcut checks ``coarsening`` times coarser).
    center : (3,) float, optional
        Centre of the far region (with ``goal_radius``); no cut without it.
    goal_radius : float
    coarsening : float
        How much coarser than ``resolution`` the jumps are checked (``SHORTCUT_COARSENING``; 1: as planned).

    Returns
    -------
    shortcut : Shortcut
    """
    path = np.asarray(path, dtype=np.float64)
    before = path_length(path)
    resolution = coarsening * resolution
    if center is not None:
        path = _cut_at_far_region(path, np.asarray(center, dtype=np.float64), goal_radius)
    if len(path) < 2:
        return Shortcut(path, 0, before, path_length(path))
    own = sum(motion_steps(path[i], path[i + 1], length_scale, resolution) for i in range(len(path) - 1))
    budget = int(SHORTCUT_CHECK_FACTOR * own)
    checks = 0

    def line_of_sight(a: np.ndarray, b: np.ndarray) -> bool:
        nonlocal checks
        steps = motion_steps(a, b, length_scale, resolution)
        if checks + steps - 1 > budget:
            return False
        # the midpoints first: a blocked jump is usually blocked away from its ends
        for k in _bisection_order(steps):
            checks += 1
            state = interpolate(a, b, k / steps)
            if not is_valid(state[:3], state[3:]):
                return False
        return True

    kept = [0]
    while kept[-1] < len(path) - 1:
        i = kept[-1]
        nxt = i + 1
        for j in range(len(path) - 1, i + 1, -1):
            if line_of_sight(path[i], path[j]):
                nxt = j
                break
        kept.append(nxt)
    short = path[kept].copy()
    for i in range(1, len(short)):
        if np.array_equal(short[i, 3:], short[i - 1, 3:]):
            continue
        candidate = np.concatenate([short[i, :3], short[i - 1, 3:]])
        if not is_valid(candidate[:3], candidate[3:]):
            continue
        checks += 1
        last = i == len(short) - 1
        if line_of_sight(short[i - 1], candidate) and (last or line_of_sight(candidate, short[i + 1])):
            short[i] = candidate
    after = path_length(short)
    log.debug("shortcut: %d -> %d states, length %.4g -> %.4g, %d checks", len(path), len(short), before, after, checks)
    return Shortcut(short, checks, before, after)


def _cut_at_far_region(path: np.ndarray, center: np.ndarray, goal_radius: float) -> np.ndarray:
    """The path up to the first state whose centre is ``goal_radius`` from ``center`` (interpolated on its segment)."""
    reach = np.linalg.norm(path[:, :3] - center, axis=1)
    beyond = np.flatnonzero(reach >= goal_radius)
    if len(beyond) == 0 or beyond[0] == 0:
        return path
    j = int(beyond[0])
    a, b = path[j - 1], path[j]
    # |a + t (b - a) - c| = R on the segment: the larger root of a quadratic in t, in (0, 1]
    d, f = b[:3] - a[:3], a[:3] - center
    qa, qb, qc = d @ d, 2.0 * (f @ d), f @ f - goal_radius**2
    t = (-qb + math.sqrt(max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa)
    t = min(1.0, max(0.0, t))
    end = interpolate(a, b, t)
    if np.linalg.norm(end[:3] - center) < goal_radius:  # rounding: keep the planner's own state
        end = b
    return np.vstack([path[:j], end[None, :]])


def _bisection_order(steps: int) -> list[int]:
    """Interior indices ``1 .. steps-1`` ordered coarse to fine (midpoint, quarters, ...)."""
    order, seen = [], set()
    level = 1
    while len(order) < steps - 1:
        for k in range(1, 2**level, 2):
            index = round(k * steps / 2**level)
            if 0 < index < steps and index not in seen:
                seen.add(index)
                order.append(index)
        level += 1
        if 2**level > 4 * steps:
            order.extend(k for k in range(1, steps) if k not in seen)
            break
    return order
