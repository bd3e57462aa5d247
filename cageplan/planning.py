"""The planning core: an OMPL SE(3) escape query over small callables.

This module is the only one that touches OMPL. It sees the world through
``is_valid(position, quat) -> bool`` only, so tests can plan in analytic
worlds. Positions are normalised by the object radius ``L`` so that
translation and rotation are on comparable scales (docs/architecture.md §3).
"""

from __future__ import annotations

import enum
import logging
import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .errors import PlannerError
from .geometry.transforms import random_quaternions
from .planners import PLANNERS, make_planner

log = logging.getLogger(__name__)

#: Goal samples are drawn in batches so the Python goal sampler stays cheap.
GOAL_BATCH = 512
#: Share of goal samples that keep the start's orientation (the rest are uniform). An object usually leaves a
#: cage without turning; a goal that turns it by a random angle (about 126 degrees on average) makes the final
#: motion sweep the whole object around, which the planner must check and certification must bound (the torus
#: and finger at 20 mm: 90-140 degree final turns, measured).
GOAL_START_TURN_SHARE = 0.5
#: Goal samples a planner may take. BIT* draws all of them in setup(), so
#: this must stay finite; bidirectional trees need only a few valid ones.
MAX_GOAL_SAMPLES = 512


#: Most check states a motion may need (OMPL counts them in an unsigned int; this leaves room).
MAX_MOTION_SEGMENTS = 2**30


class PlanStatus(enum.Enum):
    """What one planner run produced."""

    EXACT = "exact"  #: an exact solution path reaching the far region
    NOT_FOUND = "not_found"  #: budget used up without an exact path
    INVALID_START = "invalid_start"  #: the planner rejected the start state


@dataclass(frozen=True)
class EscapeProblem:
    """An escape query in world units.

    Attributes
    ----------
    is_valid : callable
        ``is_valid(position (3,), quat (4,)) -> bool``.
    start : (7,) float
        ``x, y, z, qw, qx, qy, qz`` of the object's centre.
    length_scale : float
        Object radius ``L``: every object point is within ``L`` of the centre.
    center : (3,) float
        Centre ``C`` of the effectors' bounding sphere.
    goal_radius : float
        The object is "far" once ``|p - C| >= goal_radius``.
    resolution : float
        Largest displacement of any object point between two validity checks.
    """

    is_valid: Callable
    start: np.ndarray
    length_scale: float
    center: np.ndarray
    goal_radius: float
    resolution: float

    @property
    def bounds_half_width(self) -> float:
        return self.goal_radius + 0.25 * self.length_scale


@dataclass(frozen=True)
class PlanOutcome:
    """One planner run.

    Attributes
    ----------
    status : PlanStatus
    path : (n, 7) float
        World-unit states of the exact path; empty unless ``status`` is EXACT.
    time_s : float
    checks : int
        Validity checks the planner made.
    planner : str
    """

    status: PlanStatus
    path: np.ndarray
    time_s: float
    checks: int
    planner: str


_seeded = False


def seed_process(seed: int) -> bool:
    """Seed OMPL's process-wide RNG; only effective before any RNG exists.

    Returns
    -------
    seeded : bool
        False when OMPL had already created an RNG in this process, so
        sampling will not be reproducible (the runner avoids that by giving
        every query a fresh forked process).
    """
    global _seeded
    from ompl import util as ou

    if _seeded:
        log.debug("OMPL RNG already seeded in this process; seed %d not applied", seed)
        return False
    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed))
    ou.setLogLevel(ou.LOG_ERROR)
    _seeded = True
    return True


def _space(problem: EscapeProblem):
    from ompl import base as ob

    space = ob.SE3StateSpace()
    # OMPL's SO3 distance is half the rotation angle; weight 2 makes the SE3
    # distance bound the displacement of any object point (in units of L).
    space.setSubspaceWeight(1, 2.0)
    bounds = ob.RealVectorBounds(3)
    half = problem.bounds_half_width / problem.length_scale
    for axis in range(3):
        c = problem.center[axis] / problem.length_scale
        bounds.setLow(axis, c - half)
        bounds.setHigh(axis, c + half)
    space.setBounds(bounds)
    return space


def motion_fraction(problem: EscapeProblem) -> float:
    """OMPL's resolution fraction that keeps every check step within ``resolution``.

    OMPL splits a motion into ``max`` over subspaces of
    ``ceil(d_i / (fraction * extent_i))`` steps. A position step is at most
    ``fraction * D`` (the bounds diagonal, in units of L) and a rotation step
    at most ``fraction * π/2`` in SO3 distance, i.e. an angle of
    ``fraction * π``, so any object point moves at most ``fraction * L * (D + π)``.
    """
    diagonal = 2.0 * problem.bounds_half_width / problem.length_scale * math.sqrt(3.0)
    fraction = problem.resolution / (problem.length_scale * (diagonal + math.pi))
    if 1.0 / fraction > MAX_MOTION_SEGMENTS:
        # OMPL counts a motion's check states in an unsigned int: past 2^32 the count wraps to a few, and a
        # planner then "checks" a workspace-long motion at a handful of states (measured: paths through a shell)
        raise PlannerError(
            f"the workspace is {1.0 / fraction:.3g} planning resolutions across, more than the "
            f"{MAX_MOTION_SEGMENTS:.3g} "
            f"that OMPL's motion checks can count; expected a coarser resolution than {problem.resolution:g} "
            f"or effectors closer to the object"
        )
    return fraction


def space_information(
    problem: EscapeProblem, counter=None, max_checks: int | None = None, deadline: float | None = None
):
    """OMPL SpaceInformation of an escape problem, its validity checker counting into ``counter[0]``.

    Parameters
    ----------
    problem : EscapeProblem
    counter : list of one int, optional
        Incremented at every validity check.
    max_checks : int or None
    deadline : float or None
        ``time.perf_counter()`` value. Once either budget is spent, every
        check answers "invalid" at once. OMPL tests its termination condition
        only between iterations, and one motion check can hold millions of
        states (an object far from a huge workspace); an exhausted checker
        makes that motion fail at its next state instead. Answering "invalid"
        is the conservative side: it can hide an escape, never invent one.
    """
    from ompl import base as ob

    L = problem.length_scale
    si = ob.SpaceInformation(_space(problem))
    counter = counter if counter is not None else [0]
    is_valid = problem.is_valid
    limit = math.inf if max_checks is None else int(max_checks)
    stop_at = math.inf if deadline is None else float(deadline)
    clock = time.perf_counter

    def validity(state) -> bool:
        counter[0] += 1
        if counter[0] > limit or clock() > stop_at:
            return False
        r = state.rotation()
        # bool(): a numpy bool returned to the bindings raises std::bad_cast in solve().
        return bool(is_valid((state.getX() * L, state.getY() * L, state.getZ() * L), (r.w, r.x, r.y, r.z)))

    si.setStateValidityChecker(validity)
    si.setStateValidityCheckingResolution(motion_fraction(problem))
    si.setup()
    return si


def to_state(si, values, length_scale: float):
    """An OMPL SE3 state from ``(x, y, z, qw, qx, qy, qz)`` in world units."""
    state = si.allocState()
    x, y, z, qw, qx, qy, qz = values
    state.setXYZ(x / length_scale, y / length_scale, z / length_scale)
    rotation = state.rotation()
    rotation.w, rotation.x, rotation.y, rotation.z = qw, qx, qy, qz
    return state


def solve(
    si,
    pdef,
    planner: str,
    time_limit: float,
    counter: list,
    max_checks: int | None,
    planner_range: float | None = None,
    goal_bias: float | None = None,
):
    """Run ``planner`` on a problem definition until an exact solution, the time limit or the check budget.

    Shared by the SE(3) and the planar planners, so both stop the same way. ``planner_range`` (state-space
    distance units) sets the extension range of planners that have one, ``goal_bias`` the share of extensions
    towards goal samples (``None``: OMPL's defaults).

    Returns
    -------
    algorithm : ompl planner
        Call ``clear()`` on it once the solution path has been read.
    status : ompl PlannerStatus
        Only to tell an invalid start; success is ``pdef.hasExactSolution()``.
    elapsed : float
        Seconds in ``solve``.
    """
    from ompl import base as ob

    if PLANNERS[planner].optimizing:
        objective = ob.PathLengthOptimizationObjective(si)
        objective.setCostThreshold(ob.Cost(1e300))  # stop at the first solution
        pdef.setOptimizationObjective(objective)
    algorithm = make_planner(planner, si)
    if planner_range is not None and hasattr(algorithm, "setRange"):
        algorithm.setRange(float(planner_range))
    if goal_bias is not None and hasattr(algorithm, "setGoalBias"):
        algorithm.setGoalBias(float(goal_bias))
    algorithm.setProblemDefinition(pdef)
    algorithm.setup()
    condition = ob.plannerOrTerminationCondition(
        ob.timedPlannerTerminationCondition(float(time_limit)), ob.exactSolnPlannerTerminationCondition(pdef)
    )
    if max_checks is not None:
        limit = int(max_checks)
        condition = ob.plannerOrTerminationCondition(
            condition, ob.PlannerTerminationCondition(lambda: counter[0] >= limit)
        )
    began = time.perf_counter()
    status = algorithm.solve(condition)
    return algorithm, status, time.perf_counter() - began


def plan_escape(
    problem: EscapeProblem, planner: str, time_limit: float, rng: np.random.Generator, max_checks: int | None = None
) -> PlanOutcome:
    """Run one planner on an escape problem.

    Parameters
    ----------
    problem : EscapeProblem
    planner : str
        A name from :data:`cageplan.planners.PLANNERS`.
    time_limit : float
        Seconds.
    rng : numpy.random.Generator
        Drives the goal sampler.
    max_checks : int or None
        Stop after this many validity checks as well. Unlike time, a check
        budget gives the same answer on a loaded machine as on a quiet one.

    Returns
    -------
    outcome : PlanOutcome
        ``EXACT`` only for ``ProblemDefinition.hasExactSolution()``; an
        approximate solution is *not* an escape.
    """
    from ompl import base as ob

    L = problem.length_scale
    counter = [0]
    # the planner's clock starts at solve(); setup is a few milliseconds, so the deadline is set here
    si = space_information(problem, counter, max_checks, time.perf_counter() + float(time_limit))
    start = to_state(si, problem.start, L)

    pdef = ob.ProblemDefinition(si)
    pdef.addStartState(start)
    goal = _FarRegion(si, problem, rng)
    pdef.setGoal(goal)
    algorithm, status, elapsed = solve(
        si, pdef, planner, time_limit, counter, max_checks, goal_bias=PLANNERS[planner].goal_bias
    )
    counter[0] = (
        min(counter[0], int(max_checks)) if max_checks is not None else counter[0]
    )  # refused calls are no checks
    # Status enums are unreliable (AORRTC reports INVALID_GOAL with exact
    # solutions; APPROXIMATE_SOLUTION is truthy): ask the problem definition.
    if pdef.hasExactSolution():
        solution = pdef.getSolutionPath()
        states = [solution.getState(i) for i in range(solution.getStateCount())]
        path = np.array(
            [
                (
                    s.getX() * L,
                    s.getY() * L,
                    s.getZ() * L,
                    s.rotation().w,
                    s.rotation().x,
                    s.rotation().y,
                    s.rotation().z,
                )
                for s in states
            ]
        )
        outcome = PlanOutcome(PlanStatus.EXACT, path, elapsed, counter[0], planner)
    else:
        invalid = status.getStatus() == ob.PlannerStatus.INVALID_START
        kind = PlanStatus.INVALID_START if invalid else PlanStatus.NOT_FOUND
        outcome = PlanOutcome(kind, np.zeros((0, 7)), elapsed, counter[0], planner)
    algorithm.clear()
    return outcome


def _goal_region_class():
    from ompl import base as ob

    class FarRegion(ob.GoalSampleableRegion):
        """States whose centre is at least ``goal_radius`` from ``C``, sampled on that sphere."""

        def __init__(self, si, problem: EscapeProblem, rng: np.random.Generator):
            super().__init__(si)
            # A Python GoalRegion with threshold 0 never succeeds here (docs/architecture.md §3).
            self.setThreshold(1e-9)
            self._center = np.asarray(problem.center, dtype=np.float64) / problem.length_scale
            self._radius = problem.goal_radius / problem.length_scale
            self._sample_radius = self._radius + 0.05
            self._rng = rng
            self._start_quat = np.asarray(problem.start[3:], dtype=np.float64)
            self._batch = np.zeros((0, 7))
            self._next = 0

        def distanceGoal(self, state) -> float:
            dx = state.getX() - self._center[0]
            dy = state.getY() - self._center[1]
            dz = state.getZ() - self._center[2]
            return max(0.0, self._radius - math.sqrt(dx * dx + dy * dy + dz * dz))

        def _refill(self) -> None:
            directions = self._rng.normal(size=(GOAL_BATCH, 3))
            directions /= np.linalg.norm(directions, axis=1, keepdims=True)
            positions = self._center + self._sample_radius * directions
            quats = random_quaternions(self._rng, GOAL_BATCH)
            quats[: int(GOAL_START_TURN_SHARE * GOAL_BATCH)] = self._start_quat
            self._batch = np.hstack([positions, quats[self._rng.permutation(GOAL_BATCH)]])
            self._next = 0

        def sampleGoal(self, state) -> None:
            # Invalid samples (below a table) are rejected by the planners'
            # own validity check on goal states.
            if self._next >= len(self._batch):
                self._refill()
            x, y, z, qw, qx, qy, qz = self._batch[self._next]
            self._next += 1
            state.setXYZ(x, y, z)
            r = state.rotation()
            r.w, r.x, r.y, r.z = qw, qx, qy, qz

        def maxSampleCount(self) -> int:
            return MAX_GOAL_SAMPLES

        def couldSample(self) -> bool:
            return True

    return FarRegion


_FAR_REGION = None


def _FarRegion(si, problem, rng):
    global _FAR_REGION
    if _FAR_REGION is None:
        _FAR_REGION = _goal_region_class()
    return _FAR_REGION(si, problem, rng)
