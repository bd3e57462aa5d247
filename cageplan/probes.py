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
    start ⟿ turning about the vertical through the object's centre while sliding out by D·d   (screw out)
    start ⟿ orbit by φ about the vertical through an effector → + D·d   (roll round a pin, then slide out)

The last two turn while they move (⟿: a polyline of states a few degrees
apart): a flat object between a table and a lid often escapes only by
turning as it slides between two effectors, which no straight probe does.
They have their own check budget (``ProbeSettings.max_turn_checks``).

The directions and turn axes are the world axes and the cage's own
(``Scene.probe_axes``: the pair's normal, the effectors' axes, the ways out
between effectors). The lifts ``t`` are spread over the free stretch along
``d1``, the turns ``θ`` are ``TURN_ANGLES``, and ``D`` reaches the goal sphere. The slides are tried in
that order: straight, then lifted, then turned. (They were once sorted widest start first, because isotropic
certification of a slide grazing the table cost thousands of steps; directional certification slides along
the table in a few, and the sort's clearance queries cost more than the probes they ordered: measured, the
tetrahedron's narrow edge-edge escape was found in 0.06 s instead of 0.32 s, the torus under a fingertip in
0.04 s instead of 0.13 s.) A cage type tries only the families that its committed results show to escape
(:meth:`cageplan.scene.CageFamily.probe_kinds`). A probe that passes the discrete
check at the planning resolution is certified exactly like a planner path,
so an escape found by a probe is as trustworthy as any other. Probes use no randomness, and their
work is capped by a number of validity checks, not by time. The same scene
therefore always gives the same answer.
"""

from __future__ import annotations

import enum
import logging
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .certify import Separations, certify_path, interpolate
from .geometry.transforms import axis_angle_matrix, matrix_to_quat, quat_angle, quat_to_matrix

log = logging.getLogger(__name__)

#: Directions closer than this (|cos|) count as one.
SAME_DIRECTION = 0.999
#: A slide must leave the lift direction by at least this angle (|cos| below).
SLIDE_SPREAD = 0.9
#: Turns (degrees) tried in place about each axis before a straight slide out.
TURN_ANGLES = (45.0, -45.0, 90.0, -90.0, 30.0, -30.0, 60.0, -60.0, 15.0, -15.0)
#: Turns (degrees) of the object about its own vertical axis while it slides out (screw probes).
SCREW_ANGLES = (45.0, -45.0, 90.0, -90.0, 180.0, -180.0)
#: Orbits (degrees) about the vertical axis through an effector before a straight slide out.
ORBIT_ANGLES = (30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 135.0, -135.0)
#: Largest turn (degrees) between two states of a turning probe's polyline.
TURN_STEP_DEG = 5.0
#: The vertical: turning probes turn about it (cages stand on a table whose normal is +z).
VERTICAL = np.array([0.0, 0.0, 1.0])


class ProbeKind(enum.Enum):
    """The families of probes (module docstring), in the order a query tries them."""

    STRAIGHT = "straight"  #: straight out
    LIFT = "lift"  #: lift, then slide out
    TURN = "turn"  #: turn in place, then slide out
    SCREW = "screw"  #: turn about the object's vertical while sliding out
    ORBIT = "orbit"  #: orbit an effector's vertical, then slide out


#: Every probe family.
ALL_PROBES = tuple(ProbeKind)
#: The families a cage tries unless its type says otherwise (:meth:`cageplan.scene.CageFamily.probe_kinds`).
#: Measured on every committed example (1,941 rows, before this default): screw probes certified no escape
#: anywhere, orbits only for planar robots (12 rows), and turning families cost most when they fail
#: (docs/architecture.md §5, "Probe families").
DEFAULT_PROBES = (ProbeKind.STRAIGHT, ProbeKind.LIFT, ProbeKind.TURN)
#: Straight and lifted slides only: the turn probes never escaped first in these cage types' committed rows.
SLIDE_PROBES = (ProbeKind.STRAIGHT, ProbeKind.LIFT)


@dataclass(frozen=True)
class ProbeSettings:
    """How hard the probes try.

    Attributes
    ----------
    lifts : int
        Lift lengths tried along each direction, spread over its free stretch.
    max_lift : float
        Longest lift, in object radii ``L``.
    max_checks : int
        Discrete validity checks over all probes of one query.
    max_candidates : int
        Probes that pass the discrete check (and go on to certification) before the search stops.
    max_certify_steps : int
        Clearance evaluations over all certifications of one query.
    max_turn_checks : int
        Discrete validity checks of the turning probes (screws and orbits), besides ``max_checks``.
    """

    lifts: int = 10
    max_lift: float = 1.5
    max_checks: int = 40_000
    max_candidates: int = 64
    max_certify_steps: int = 20_000
    max_turn_checks: int = 20_000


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
    pivots=(),
    planar: bool = False,
    separations: Separations | None = None,
    kinds: tuple = ALL_PROBES,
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
    pivots : sequence of (3,) float
        Points whose vertical axes the orbit probes turn about (the effectors' centres).
    planar : bool
        The object moves in the plane (``space: planar``): only horizontal slides and turns about the vertical.
    separations : Separations, optional
        Per-pair separations for directional certification (:func:`~cageplan.certify.certify_path`).
    kinds : tuple of ProbeKind
        The probe families to try (in their fixed order).

    Returns
    -------
    outcome : ProbeOutcome
    """
    start = np.asarray(start, dtype=np.float64)
    position, quat = start[:3], start[3:]
    checks = steps = tried = turn_checks = 0
    directions = probe_directions(axes)
    if planar:
        directions = directions[np.abs(directions @ VERTICAL) < 1e-9]
    turn_axes = [VERTICAL] if planar else directions[::2]  # one sign per axis: the angles carry both senses

    def spent() -> bool:
        return checks >= settings.max_checks or steps >= settings.max_certify_steps or tried >= settings.max_candidates

    def free_stretch(origin, direction, longest, refine=False, turn=quat) -> float:
        """How far ``origin`` moves along ``direction`` before the first invalid check.

        With ``refine``, the blocked step is bisected down to 1/64 of the
        resolution: a lift must be able to land in a window narrower than a step.
        """
        nonlocal checks
        count = int(min(np.ceil(longest / resolution), settings.max_checks - checks))
        if count * resolution < longest:
            # the budget ends before the stretch does: report only what was checked (blocked beyond)
            longest = max(0, count - 1) * resolution
        for k in range(1, count + 1):
            checks += 1
            if not is_free(origin + k * resolution * direction, turn):
                low, high = (k - 1) * resolution, k * resolution
                while refine and high - low > resolution / 64:
                    middle = 0.5 * (low + high)
                    checks += 1
                    low, high = (middle, high) if is_free(origin + middle * direction, turn) else (low, middle)
                return low
        return longest

    def polyline_free(states: np.ndarray) -> bool:
        """Every state along the polyline is free, checked at the resolution (turning probes' own budget)."""
        nonlocal turn_checks
        for first, second in zip(states[:-1], states[1:]):
            motion = _motion_bound(first, second, length_scale)
            count = max(1, int(np.ceil(motion / resolution)))
            for k in range(1, count + 1):
                if turn_checks >= settings.max_turn_checks:
                    return False
                turn_checks += 1
                state = interpolate(first, second, k / count)
                if not is_free(state[:3], state[3:]):
                    return False
        return True

    def certified(path: np.ndarray, words: str) -> ProbeOutcome | None:
        nonlocal steps, tried
        tried += 1
        allowed = min(max_certify_steps, settings.max_certify_steps - steps)
        certificate = certify_path(path, clearance, length_scale, floor, allowed, separations)
        steps += certificate.steps
        if certificate.certified:
            return ProbeOutcome(True, checks + turn_checks, steps, path, certificate.min_clearance, words)
        log.debug("probe rejected by certification: %s", certificate.reason)
        return None

    def slide_out(corner, turn, words, skip=None, lead=None) -> ProbeOutcome | None:
        """The first straight slide out from ``corner`` (at orientation ``turn``) that is certified.

        ``lead`` : (k, 7) float, the states between the start and the corner (an orbit), if any.
        """
        nonlocal steps, tried
        for slide_direction in directions:
            if skip is not None and abs(slide_direction @ skip) >= SLIDE_SPREAD:
                continue
            if spent():
                return None
            distance = _distance_to_sphere(corner, slide_direction, goal_center, goal_radius)
            if free_stretch(corner, slide_direction, distance, turn=turn) < distance:
                continue
            ends = ((position, quat), (corner, turn), (corner + distance * slide_direction, turn))
            path = np.array([np.concatenate(e) for e in ends])
            if lead is not None:
                path = np.vstack([path[:1], lead, path[1:]])
            outcome = certified(path, f"{words}out along {_fmt(slide_direction)}")
            if outcome is not None:
                return outcome
        return None

    start_rotation = quat_to_matrix(quat)

    def corners():
        """Corners where a slide may start, lazily: the start itself (straight out), lifted poses, turned poses.

        Each is made only when the slides from the ones before failed: a lift's stretch costs checks that a
        straight escape does not need.
        """
        nonlocal checks
        if ProbeKind.STRAIGHT in kinds:
            yield position, quat, "probe: straight ", None
        for direction in directions if ProbeKind.LIFT in kinds else ():
            if spent():
                return
            out = _distance_to_sphere(position, direction, goal_center, goal_radius)
            reach = min(free_stretch(position, direction, out, refine=True), settings.max_lift * length_scale)
            for lift in _lifts(reach, resolution, settings.lifts):
                yield position + lift * direction, quat, f"probe: {lift:.4g} along {_fmt(direction)}, then ", direction
        for axis in turn_axes if ProbeKind.TURN in kinds else ():
            for degrees in TURN_ANGLES:
                if spent():
                    return
                turned = matrix_to_quat(axis_angle_matrix(axis, np.radians(degrees)) @ start_rotation)
                turns = int(np.ceil(np.radians(abs(degrees)) * length_scale / resolution))
                if turns > settings.max_checks - checks:
                    break
                free = True
                for k in range(1, turns + 1):
                    checks += 1
                    if not is_free(position, interpolate(start, np.concatenate([position, turned]), k / turns)[3:]):
                        free = False
                        break
                if free:
                    yield position, turned, f"probe: turn {degrees:g} deg about {_fmt(axis)}, then ", None

    # 2. slides out of each corner, in the order they are made
    for corner in corners():
        if spent():
            break
        found = slide_out(*corner)
        if found is not None:
            return found
    # 3. turning probes: screw out about the object's own vertical, or orbit an effector and slide out
    horizontal = [d for d in directions if abs(d @ VERTICAL) < 1e-9]
    for direction in horizontal if ProbeKind.SCREW in kinds else ():
        distance = _distance_to_sphere(position, direction, goal_center, goal_radius)
        for degrees in SCREW_ANGLES:
            if turn_checks >= settings.max_turn_checks or steps >= settings.max_certify_steps:
                return ProbeOutcome(False, checks + turn_checks, steps)
            path = _screw_states(start, position, direction * distance, degrees)
            if polyline_free(path):
                found = certified(
                    path, f"probe: turn {degrees:g} deg about the vertical while sliding out along {_fmt(direction)}"
                )
                if found is not None:
                    return found
    for pivot in pivots if ProbeKind.ORBIT in kinds else ():
        pivot = np.array([pivot[0], pivot[1], position[2]], dtype=np.float64)
        for degrees in ORBIT_ANGLES:
            if turn_checks >= settings.max_turn_checks or steps >= settings.max_certify_steps:
                return ProbeOutcome(False, checks + turn_checks, steps)
            arc = _orbit_states(start, pivot, degrees)
            if not polyline_free(arc):
                continue
            corner = arc[-1]
            found = slide_out(
                corner[:3],
                corner[3:],
                f"probe: orbit {degrees:g} deg about the vertical through {_fmt(pivot)}, then ",
                lead=arc[1:-1],
            )
            if found is not None:
                return found
    return ProbeOutcome(False, checks + turn_checks, steps)


def _turned(start: np.ndarray, pivot: np.ndarray, degrees: float, shift: np.ndarray) -> np.ndarray:
    """``start`` (7,) turned by ``degrees`` about the vertical through ``pivot`` (3,), then moved by ``shift`` (3,)."""
    turn = axis_angle_matrix(VERTICAL, np.radians(degrees))
    position = pivot + turn @ (start[:3] - pivot) + shift
    return np.concatenate([position, matrix_to_quat(turn @ quat_to_matrix(start[3:]))])


def _screw_states(start: np.ndarray, centre: np.ndarray, travel: np.ndarray, degrees: float) -> np.ndarray:
    """States (n, 7) of the object turning about its own vertical by ``degrees`` while it moves by ``travel``."""
    count = max(2, int(np.ceil(abs(degrees) / TURN_STEP_DEG)))
    return np.array([_turned(start, centre, degrees * t, travel * t) for t in np.linspace(0.0, 1.0, count + 1)])


def _orbit_states(start: np.ndarray, pivot: np.ndarray, degrees: float) -> np.ndarray:
    """States (n, 7) of the object orbiting the vertical through ``pivot`` by ``degrees`` (turning with it)."""
    count = max(2, int(np.ceil(abs(degrees) / TURN_STEP_DEG)))
    return np.array([_turned(start, pivot, degrees * t, np.zeros(3)) for t in np.linspace(0.0, 1.0, count + 1)])


def _motion_bound(first: np.ndarray, second: np.ndarray, length_scale: float) -> float:
    """The farthest any object point (within ``length_scale`` of the centre) moves on the segment's interpolation."""
    return float(np.linalg.norm(second[:3] - first[:3]) + quat_angle(first[3:], second[3:]) * length_scale)


def _lifts(reach: float, resolution: float, count: int) -> list[float]:
    """Lift lengths within ``reach``: ``count`` spread evenly, and small ones doubling from a quarter step.

    The small ones matter where only a low lift is free to slide: a handle
    sliding out under a fingertip must stay below it, however high it could
    rise around the finger.
    """
    if reach <= 0:
        return []
    even = [reach * (k + 0.5) / count for k in range(count)]
    small, lift = [], 0.25 * resolution
    while lift < even[0]:
        small.append(lift)
        lift *= 2.0
    return small + even


def _distance_to_sphere(point, direction, center, radius) -> float:
    """Distance along ``direction`` from ``point`` to just beyond the sphere (``point`` inside it)."""
    offset = point - center
    b = float(direction @ offset)
    c = float(offset @ offset) - (1.0 + 1e-6) ** 2 * radius**2
    return max(0.0, -b + np.sqrt(max(0.0, b * b - c)))


def _fmt(vector) -> str:
    return "(" + ", ".join(f"{v:.3g}" for v in vector) + ")"
