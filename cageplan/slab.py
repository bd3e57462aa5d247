"""Thin free space: detect a slab at the start, and plan in the plane where the free space is.

A flat object between a table and a palm or lid can move freely in x, y and
yaw but only a fraction of a millimetre in z and a fraction of a degree in
roll and pitch. Uniform SE(3) samples almost never land in such a slab, so a
sampler reports "no escape found" where a planar escape exists (measured:
RRT, KPIECE1 and RRTConnect 30 s each, nothing, 8 mm beyond the true
threshold).

:func:`measure_slab` measures, with the validity checker, the feasible range
of z, roll and pitch at the start with the other coordinates held (stepping
at the planning resolution, then bisecting the blocked step). When it is thin
against the object's size, :func:`plan_planar_escape` plans in SE(2) — x, y
and yaw about the vertical axis through the object's centre — with z, roll
and pitch held at the start, and lifts each state to SE(3). The lifted path
is certified in full SE(3) by the caller exactly like any other path, so
nothing weaker than a certified SE(3) escape is ever reported.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .geometry.transforms import axis_angle_matrix, matrix_to_quat, quat_to_matrix
from .planning import GOAL_BATCH, MAX_GOAL_SAMPLES, EscapeProblem, PlanOutcome, PlanStatus, solve

log = logging.getLogger(__name__)

#: Weight of yaw in the SE(2) distance (x and y are in object radii ``L``). At 1 the distance bounds how far,
#: in units of ``L``, any object point moves, so nearest neighbours and the range mean the same in both.
YAW_WEIGHT = 1.0
#: Extension range of the planar planner, in SE(2) distance units (object radii). Measured on the U-plate
#: puzzle 2 mm above its threshold (a 120-degree turn about a pin in its slot), 8 seeds, 20k checks each:
#: OMPL's default range (about 1.6 L here) solved 4/8, 0.1 L 8/8 in ~5.7k checks, 0.3 L 8/8 in ~2.6k.
PLANAR_RANGE = 0.3
#: The planar planner, whatever the trial's SE(3) planner: on the same puzzle at 0.3 L, RRT solved 8/8,
#: KPIECE1 0/8, RRTConnect 0/8 (3/8 and 7/8 on two others).
PLANAR_PLANNER = "RRT"


@dataclass(frozen=True)
class SlabSettings:
    """When the free space at the start counts as a slab.

    Attributes
    ----------
    thin_z : float
        A z range below this many object radii is thin.
    thin_angle : float
        A roll or pitch range below this many radians is thin.
    max_steps : int
        Resolution steps tried per direction before the range counts as wide.
    """

    thin_z: float = 0.2
    thin_angle: float = 0.2
    max_steps: int = 64


@dataclass(frozen=True)
class Slab:
    """Feasible ranges at the start, each with the other coordinates held.

    Attributes
    ----------
    z : float
        Length of the feasible z interval through the start (a lower bound
        when it reached the step cap).
    roll, pitch : float
        Radians of the feasible rotation intervals about the world x and y
        axes through the object's centre.
    thin : bool
        All three are below the :class:`SlabSettings` thresholds.
    checks : int
        Validity checks spent measuring.
    time_s : float
        Seconds spent measuring.
    """

    z: float
    roll: float
    pitch: float
    thin: bool
    checks: int
    time_s: float = 0.0

    def row(self) -> dict:
        """The row's ``slab`` entry: z in scene units, angles in degrees."""
        return {
            "z": self.z,
            "roll_deg": math.degrees(self.roll),
            "pitch_deg": math.degrees(self.pitch),
            "thin": self.thin,
            "checks": self.checks,
            "time_s": round(self.time_s, 6),
        }


def measure_slab(
    is_free: Callable,
    start: np.ndarray,
    length_scale: float,
    resolution: float,
    settings: SlabSettings = SlabSettings(),
) -> Slab:
    """Measure the z, roll and pitch ranges of the free space through ``start``.

    Parameters
    ----------
    is_free : callable
        ``is_free(position (3,), quat (4,)) -> bool`` at the planning margin.
    start : (7,) float
        ``x, y, z, qw, qx, qy, qz``.
    length_scale : float
        ``L``: rotations step by ``resolution / L`` radians (a point at
        radius ``L`` then moves one resolution per step).
    resolution : float
    settings : SlabSettings

    Returns
    -------
    slab : Slab
    """
    began = time.perf_counter()
    start = np.asarray(start, dtype=np.float64)
    position, rotation = start[:3], quat_to_matrix(start[3:])
    checks = 0

    def reach(pose_at, step: float) -> float:
        """How far ``pose_at(t)`` stays free from t = 0, in units of t (capped at max_steps steps)."""
        nonlocal checks
        for k in range(1, settings.max_steps + 1):
            checks += 1
            if not is_free(*pose_at(k * step)):
                low, high = (k - 1) * step, k * step
                while high - low > step / 16:
                    middle = 0.5 * (low + high)
                    checks += 1
                    low, high = (middle, high) if is_free(*pose_at(middle)) else (low, middle)
                return low
        return settings.max_steps * step

    def lifted(t, sign):
        return position + sign * t * np.array([0.0, 0.0, 1.0]), start[3:]

    def turned(axis, sign):
        return lambda t: (position, matrix_to_quat(axis_angle_matrix(axis, sign * t) @ rotation))

    z = reach(lambda t: lifted(t, 1.0), resolution) + reach(lambda t: lifted(t, -1.0), resolution)
    angle_step = resolution / length_scale
    roll = sum(reach(turned(np.eye(3)[0], sign), angle_step) for sign in (1.0, -1.0))
    pitch = sum(reach(turned(np.eye(3)[1], sign), angle_step) for sign in (1.0, -1.0))
    thin = z < settings.thin_z * length_scale and roll < settings.thin_angle and pitch < settings.thin_angle
    return Slab(z=z, roll=roll, pitch=pitch, thin=thin, checks=checks, time_s=time.perf_counter() - began)


def plan_planar_escape(
    problem: EscapeProblem,
    planner: str,
    time_limit: float,
    rng: np.random.Generator,
    max_checks: int | None = None,
) -> PlanOutcome:
    """Plan an escape in x, y and yaw with z, roll and pitch held at the start.

    States are SE(2) ``(x / L, y / L, yaw)``; yaw turns the start orientation
    about the vertical axis through the object's centre. A point of the
    object moves at most ``L (|Δxy| / L + |Δyaw|)`` between two states, so
    the check fraction below keeps every step within ``problem.resolution``.
    The goal is the part of the far sphere at the start's height: the circle
    of radius ``sqrt(R² - (z0 - C_z)²)`` about the centre's vertical.

    Returns
    -------
    outcome : PlanOutcome
        ``path`` holds lifted SE(3) states ``(n, 7)``, for certification.
    """
    from ompl import base as ob

    L = problem.length_scale
    start = np.asarray(problem.start, dtype=np.float64)
    z0 = float(start[2])
    height = z0 - float(problem.center[2])
    ring = math.sqrt(max(problem.goal_radius**2 - height**2, 0.0))
    half = (ring + 0.25 * L) / L
    space = ob.SE2StateSpace()
    space.setSubspaceWeight(1, YAW_WEIGHT)
    bounds = ob.RealVectorBounds(2)
    for axis in range(2):
        bounds.setLow(axis, problem.center[axis] / L - half)
        bounds.setHigh(axis, problem.center[axis] / L + half)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    counter = [0]
    limit = math.inf if max_checks is None else int(max_checks)
    deadline = time.perf_counter() + float(time_limit)
    clock = time.perf_counter
    is_valid = problem.is_valid

    w0, x0, y0, k0 = (float(v) for v in start[3:])

    def lift(x: float, y: float, yaw: float) -> tuple:
        # the start orientation turned by yaw about the world vertical: q = (cos, 0, 0, sin)(yaw / 2) * q0,
        # written out (numpy matrices per state cost more than the collision check they feed)
        c, s = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
        quat = np.array([c * w0 - s * k0, c * x0 - s * y0, c * y0 + s * x0, c * k0 + s * w0])
        return np.array([x * L, y * L, z0]), quat

    def validity(state) -> bool:
        counter[0] += 1
        if counter[0] > limit or clock() > deadline:
            return False  # budget spent: fail the rest of this motion at once (as in planning.py)
        return bool(is_valid(*lift(state.getX(), state.getY(), state.getYaw())))

    si.setStateValidityChecker(validity)
    diagonal = 2.0 * half * math.sqrt(2.0)
    si.setStateValidityCheckingResolution(problem.resolution / (L * (diagonal + math.pi)))
    si.setup()
    begin = si.allocState()
    begin.setX(start[0] / L)
    begin.setY(start[1] / L)
    begin.setYaw(0.0)
    pdef = ob.ProblemDefinition(si)
    pdef.addStartState(begin)
    goal = _planar_goal(si, problem.center[:2] / L, ring / L, rng)
    pdef.setGoal(goal)
    algorithm, _, elapsed = solve(si, pdef, planner, time_limit, counter, max_checks, PLANAR_RANGE)
    checks = min(counter[0], limit) if max_checks is not None else counter[0]
    if pdef.hasExactSolution():  # never the planner status: an approximate solution is truthy
        solution = pdef.getSolutionPath()
        states = [solution.getState(i) for i in range(solution.getStateCount())]
        path = np.array([np.concatenate(lift(s.getX(), s.getY(), s.getYaw())) for s in states])
        outcome = PlanOutcome(PlanStatus.EXACT, path, elapsed, checks, planner)
    else:
        outcome = PlanOutcome(PlanStatus.NOT_FOUND, np.zeros((0, 7)), elapsed, checks, planner)
    algorithm.clear()
    return outcome


def _planar_goal(si, center, radius: float, rng: np.random.Generator):
    global _PLANAR_GOAL
    if _PLANAR_GOAL is None:
        _PLANAR_GOAL = _planar_goal_class()
    return _PLANAR_GOAL(si, center, radius, rng)


_PLANAR_GOAL = None


def _planar_goal_class():
    from ompl import base as ob

    class FarRing(ob.GoalSampleableRegion):
        """SE(2) states at least ``radius`` from ``center``, sampled just beyond that circle."""

        def __init__(self, si, center, radius: float, rng: np.random.Generator):
            super().__init__(si)
            self.setThreshold(1e-9)  # a Python goal with threshold 0 never succeeds (docs/architecture.md §3)
            self._center = np.asarray(center, dtype=np.float64)
            self._radius = float(radius)
            self._rng = rng
            self._batch = np.zeros((0, 3))
            self._next = 0

        def distanceGoal(self, state) -> float:
            return max(0.0, self._radius - math.hypot(state.getX() - self._center[0], state.getY() - self._center[1]))

        def sampleGoal(self, state) -> None:
            if self._next >= len(self._batch):
                angles = self._rng.uniform(0.0, 2 * math.pi, GOAL_BATCH)
                yaws = self._rng.uniform(-math.pi, math.pi, GOAL_BATCH)
                r = self._radius + 0.05
                self._batch = np.column_stack(
                    [self._center[0] + r * np.cos(angles), self._center[1] + r * np.sin(angles), yaws]
                )
                self._next = 0
            x, y, yaw = self._batch[self._next]
            self._next += 1
            state.setX(x)
            state.setY(y)
            state.setYaw(yaw)

        def maxSampleCount(self) -> int:
            return MAX_GOAL_SAMPLES

        def couldSample(self) -> bool:
            return True

    return FarRing
