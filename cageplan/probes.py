"""Escape probes: straight-line escapes tried before the sampling planner.

Some escapes are a narrow passage for a sampler but simple to describe: lift
an edge just over its trough's rim and slide it out along the other trough
(an edge–edge cage a few millimetres above its threshold), push the object
straight out between two pins, or turn a square block 45° so that its face
fits a gap its diagonal does not. A probe is a path of at most three states,
tried in this order:

    start → start + D·d                           (straight out)
    start → start + t·d1 → start + t·d1 + D·d2    (lift, then slide out)
    start → start turned by θ about a → + D·d     (turn in place, then slide out)

The directions and turn axes are the world axes and the cage's own
(``Scene.probe_axes``: the pair's normal, the effectors' axes, the ways out
between effectors). The lifts ``t`` are spread over the free stretch along
``d1``, the turns ``θ`` are ``TURN_ANGLES``, and ``D`` reaches the goal sphere. A probe that passes the discrete check at the planning
resolution is certified exactly like a planner path, so an escape found by
a probe is as trustworthy as any other. Probes use no randomness, and their
work is capped by a number of validity checks, not by time. The same scene
therefore always gives the same answer.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .certify import certify_path, interpolate
from .geometry.transforms import axis_angle_matrix, matrix_to_quat, quat_to_matrix

log = logging.getLogger(__name__)

#: Directions closer than this (|cos|) count as one.
SAME_DIRECTION = 0.999
#: A slide must leave the lift direction by at least this angle (|cos| below).
SLIDE_SPREAD = 0.9
#: Turns (degrees) tried in place about each axis before a straight slide out.
TURN_ANGLES = (45.0, -45.0, 90.0, -90.0, 30.0, -30.0, 60.0, -60.0, 15.0, -15.0)


@dataclass(frozen=True)
class ProbeSettings:
    """How hard the probes try.

    Attributes
    ----------
    lifts : int
        Lift lengths tried along each direction, spread over its free stretch.
    max_lift : float
        Longest lift, in object radii ``L``.
    max_work : int
        Validity checks plus certification steps over all probes of one query.
    """

    lifts: int = 10
    max_lift: float = 1.5
    max_work: int = 40_000


@dataclass(frozen=True)
class ProbeOutcome:
    """What the probes found.

    Attributes
    ----------
    escaped : bool
        A probe path was certified.
    path : (n, 7) float
        The certified path (empty otherwise).
    min_clearance : float
        Its smallest clearance (nan otherwise).
    checks : int
        Validity checks spent.
    certify_steps : int
        Clearance evaluations spent certifying.
    description : str
        The escaping probe, in words.
    """

    escaped: bool
    checks: int
    certify_steps: int
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)), repr=False)
    min_clearance: float = float("nan")
    description: str = ""


def probe_directions(axes) -> np.ndarray:
    """Unit directions, both signs, of the world axes and ``axes``, without repeats.

    Parameters
    ----------
    axes : sequence of (3,) float

    Returns
    -------
    directions : (k, 3) float
    """
    candidates = [np.eye(3)[i] for i in range(3)] + [np.asarray(a, dtype=np.float64) for a in axes]
    unique: list[np.ndarray] = []
    for axis in candidates:
        norm = np.linalg.norm(axis)
        if norm < 1e-12:
            continue
        axis = axis / norm
        if all(abs(axis @ u) < SAME_DIRECTION for u in unique):
            unique.append(axis)
    return np.array([sign * u for u in unique for sign in (1.0, -1.0)])


def run_probes(
    is_free: Callable,
    clearance: Callable,
    start: np.ndarray,
    axes,
    goal_center: np.ndarray,
    goal_radius: float,
    length_scale: float,
    resolution: float,
    floor: float,
    max_certify_steps: int,
    settings: ProbeSettings = ProbeSettings(),
) -> ProbeOutcome:
    """Try lift-and-slide escapes from ``start``.

    Parameters
    ----------
    is_free : callable
        ``is_free(position (3,), quat (4,)) -> bool`` at the planning margin.
    clearance : callable
        ``clearance(position, quat) -> float``, as for certification.
    start : (7,) float
        Start state ``x, y, z, qw, qx, qy, qz``.
    axes : sequence of (3,) float
        The cage's own directions, besides the world axes.
    goal_center : (3,) float
    goal_radius : float
        A path escapes when it ends this far from ``goal_center``.
    length_scale : float
        ``L``, the object's radius.
    resolution : float
        Spacing of the discrete validity checks (a length).
    floor : float
        Smallest clearance a certified path may have.
    max_certify_steps : int
        Certification budget per path (the probes' own budget may cut it shorter).
    settings : ProbeSettings

    Returns
    -------
    outcome : ProbeOutcome
    """
    start = np.asarray(start, dtype=np.float64)
    position, quat = start[:3], start[3:]
    checks = steps = 0
    directions = probe_directions(axes)
    budget = settings.max_work

    def free_stretch(origin, direction, longest, refine=False, turn=quat) -> tuple[float, int]:
        """How far ``origin`` moves along ``direction`` before the first invalid check, and the checks spent.

        With ``refine``, the blocked step is bisected down to 1/64 of the
        resolution: a lift must be able to land in a window narrower than a step.
        """
        count = int(np.ceil(longest / resolution))
        for k in range(1, count + 1):
            if not is_free(origin + k * resolution * direction, turn):
                low, high, used = (k - 1) * resolution, k * resolution, k
                while refine and high - low > resolution / 64:
                    middle = 0.5 * (low + high)
                    used += 1
                    low, high = (middle, high) if is_free(origin + middle * direction, turn) else (low, middle)
                return low, used
        return longest, count

    def certified(points, quats=None) -> tuple[bool, np.ndarray, float]:
        nonlocal steps
        quats = quats or [quat] * len(points)
        path = np.array([np.concatenate([p, q]) for p, q in zip(points, quats)])
        allowed = max(1, min(max_certify_steps, budget - checks - steps))
        certificate = certify_path(path, clearance, length_scale, floor, allowed)
        steps += certificate.steps
        if not certificate.certified:
            log.debug("probe rejected by certification: %s", certificate.reason)
        return certificate.certified, path, certificate.min_clearance

    # straight escapes first: the simplest path wins
    reaches = []
    for direction in directions:
        if checks + steps >= budget:
            break
        out = _distance_to_sphere(position, direction, goal_center, goal_radius)
        reach, used = free_stretch(position, direction, out, refine=True)
        checks += used
        reaches.append(reach)
        if reach >= out:
            ok, path, lowest = certified([position, position + out * direction])
            if ok:
                return ProbeOutcome(True, checks, steps, path, lowest, f"probe: straight out along {_fmt(direction)}")
    def slide_out(corner, turn, skip=None) -> tuple[np.ndarray, float, np.ndarray] | None:
        """A certified path start → ``corner`` → straight out, at orientation ``turn`` from ``corner`` on."""
        nonlocal checks
        for slide_direction in directions:
            if skip is not None and abs(slide_direction @ skip) >= SLIDE_SPREAD:
                continue
            if checks + steps >= budget:
                return None
            distance = _distance_to_sphere(corner, slide_direction, goal_center, goal_radius)
            stretch, used = free_stretch(corner, slide_direction, distance, turn=turn)
            checks += used
            if stretch < distance:
                continue
            ok, path, lowest = certified([position, corner, corner + distance * slide_direction], [quat, turn, turn])
            if ok:
                return path, lowest, slide_direction
        return None

    for lift_direction, reach in zip(directions, reaches):
        reach = min(reach, settings.max_lift * length_scale)
        for lift in (reach * (k + 0.5) / settings.lifts for k in range(settings.lifts) if reach > 0):
            found = slide_out(position + lift * lift_direction, quat, skip=lift_direction)
            if found is not None:
                path, lowest, slide = found
                words = f"probe: {lift:.4g} along {_fmt(lift_direction)}, then out along {_fmt(slide)}"
                return ProbeOutcome(True, checks, steps, path, lowest, words)
    axes_once = directions[::2]  # one sign per axis: the angles carry both senses
    start_rotation = quat_to_matrix(quat)
    for axis in axes_once:
        for degrees in TURN_ANGLES:
            if checks + steps >= budget:
                break
            turned = matrix_to_quat(axis_angle_matrix(axis, np.radians(degrees)) @ start_rotation)
            turns = int(np.ceil(np.radians(abs(degrees)) * length_scale / resolution))
            blocked = False
            for k in range(1, turns + 1):
                checks += 1
                if not is_free(position, interpolate(start, np.concatenate([position, turned]), k / turns)[3:]):
                    blocked = True
                    break
            if blocked:
                continue
            found = slide_out(position, turned)
            if found is not None:
                path, lowest, slide = found
                words = f"probe: turn {degrees:g} deg about {_fmt(axis)}, then out along {_fmt(slide)}"
                return ProbeOutcome(True, checks, steps, path, lowest, words)
    return ProbeOutcome(False, checks, steps)


def _distance_to_sphere(point, direction, center, radius) -> float:
    """Distance along ``direction`` from ``point`` to just beyond the sphere (``point`` inside it)."""
    offset = point - center
    b = float(direction @ offset)
    c = float(offset @ offset) - (1.0 + 1e-6) ** 2 * radius**2
    return max(0.0, -b + np.sqrt(max(0.0, b * b - c)))


def _fmt(vector) -> str:
    return "(" + ", ".join(f"{v:.3g}" for v in vector) + ")"
