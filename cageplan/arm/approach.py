"""Joint-space approach: robot links against the scene in FCL, planned with OMPL, re-checked densely."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..errors import PlanningFailure
from ..world import fcl_geometries, fcl_transform

log = logging.getLogger(__name__)

#: Joint-space step (rad or m) of the dense re-check of a planned path.
RECHECK_STEP = 0.005


class RobotWorld:
    """FCL collision checks of a robot's links against static bodies and against each other.

    Parameters
    ----------
    robot : RobotModel
    obstacles : sequence of Body
        Static bodies (object, table, ...).
    ignore : set of (link, body) pairs
        Link-obstacle contacts that are allowed (e.g. fingers touching the object at the squeeze's end).
    q_reference : (n,) float, optional
        Link pairs already in contact here are treated as always in contact (mounted parts).
    """

    def __init__(self, robot, obstacles, ignore=frozenset(), q_reference=None):
        import fcl

        self._fcl = fcl
        self.robot = robot
        self.ignore = set(ignore)
        self.links = []  # (link name, local pose, CollisionObject)
        spheres = []  # bounding sphere of each link geometry in its shape frame: a broad phase
        for link, shapes in robot.collisions.items():
            for shape, local in shapes:
                centre, radius = shape.bounding_center_radius()
                for geometry in fcl_geometries(shape):
                    self.links.append((link, local, fcl.CollisionObject(geometry, fcl.Transform())))
                    spheres.append((local[:3, :3] @ centre + local[:3, 3], radius))
        self._link_centres = np.array([c for c, _ in spheres]).reshape(-1, 3)
        self._link_locals = np.array([local for _, local, _ in self.links]).reshape(-1, 4, 4)
        self._link_radii = np.array([r for _, r in spheres])
        self.obstacles = []
        obstacle_spheres = []
        for body in obstacles:
            centre, radius = body.bounding_sphere()
            for geometry in fcl_geometries(body.shape):
                self.obstacles.append((body.name, fcl.CollisionObject(geometry, fcl_transform(body.pose))))
                obstacle_spheres.append((centre, radius))
        self._obstacle_centres = np.array([c for c, _ in obstacle_spheres]).reshape(-1, 3)
        self._obstacle_radii = np.array([r for _, r in obstacle_spheres])
        self._request, self._result = fcl.CollisionRequest(), fcl.CollisionResult()
        adjacent = {(j.parent, j.child) for j in robot.joints} | {(j.child, j.parent) for j in robot.joints}
        pairs = [
            (a, b)
            for a in range(len(self.links))
            for b in range(a + 1, len(self.links))
            if self.links[a][0] != self.links[b][0] and (self.links[a][0], self.links[b][0]) not in adjacent
        ]
        q_reference = np.zeros(robot.dof) if q_reference is None else q_reference
        self._place(q_reference)
        self.self_pairs = [(a, b) for a, b in pairs if not self._collide(self.links[a][2], self.links[b][2])]
        pair_array = np.array(self.self_pairs, dtype=np.int64).reshape(-1, 2)
        self._pair_a, self._pair_b = pair_array[:, 0], pair_array[:, 1]
        self._pair_reach = self._link_radii[self._pair_a] + self._link_radii[self._pair_b]
        self.checks = 0

    def _collide(self, a, b) -> bool:
        return bool(self._fcl.collide(a, b, self._request, self._result))

    def _place(self, q) -> np.ndarray:
        """Pose every link geometry; returns the world centres of their bounding spheres, (g, 3)."""
        poses = self.robot.forward(q)
        links = np.array([poses[link] for link, _, _ in self.links]).reshape(-1, 4, 4)
        for (_, _, obj), pose in zip(self.links, links @ self._link_locals):
            obj.setTransform(fcl_transform(pose))
        return np.einsum("gij,gj->gi", links[:, :3, :3], self._link_centres) + links[:, :3, 3]

    def colliding(self, q) -> list[tuple[str, str]]:
        """All colliding (link, body-or-link) pairs at ``q``."""
        self._place(q)
        hits = []
        for link, _, obj in self.links:
            for name, obstacle in self.obstacles:
                if (link, name) not in self.ignore and self._collide(obj, obstacle):
                    hits.append((link, name))
        for a, b in self.self_pairs:
            if self._collide(self.links[a][2], self.links[b][2]):
                hits.append((self.links[a][0], self.links[b][0]))
        return hits

    def is_valid(self, q) -> bool:
        self.checks += 1
        centres = self._place(q)
        # broad phase: only pairs whose bounding spheres overlap reach FCL
        gap = np.linalg.norm(centres[:, None, :] - self._obstacle_centres[None], axis=2)
        near = gap <= self._link_radii[:, None] + self._obstacle_radii[None]
        for g, o in zip(*np.nonzero(near)):
            link, _, obj = self.links[g]
            name, obstacle = self.obstacles[o]
            if (link, name) not in self.ignore and self._collide(obj, obstacle):
                return False
        apart = np.linalg.norm(centres[self._pair_a] - centres[self._pair_b], axis=1)
        for k in np.nonzero(apart <= self._pair_reach)[0]:
            if self._collide(self.links[self._pair_a[k]][2], self.links[self._pair_b[k]][2]):
                return False
        return True

    def distance(self, q, link: str, body: str) -> float:
        """Distance between one link and one obstacle at ``q``."""
        self._place(q)
        request = self._fcl.DistanceRequest()
        best = np.inf
        for name_link, _, obj in self.links:
            if name_link != link:
                continue
            for name, obstacle in self.obstacles:
                if name == body:
                    best = min(best, self._fcl.distance(obj, obstacle, request, self._fcl.DistanceResult()))
        return float(best)


@dataclass(frozen=True)
class JointPath:
    """A checked joint-space path.

    Attributes
    ----------
    waypoints : (k, n) float
    plan_time_s : float
    checks : int
    """

    waypoints: np.ndarray
    plan_time_s: float
    checks: int


def densify(waypoints: np.ndarray, step: float = RECHECK_STEP) -> np.ndarray:
    """Waypoints with intermediate configurations no farther than ``step`` apart (max norm)."""
    dense = [waypoints[0]]
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        count = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        dense.extend(a + (b - a) * t for t in np.linspace(0, 1, count + 1)[1:])
    return np.array(dense)


def shortcut(waypoints: np.ndarray, is_valid, step: float = RECHECK_STEP) -> np.ndarray | None:
    """Greedy line-of-sight shortcutting, with every kept segment checked densely.

    From each kept waypoint, jump to the farthest later waypoint that a
    straight segment reaches with every configuration ``step`` apart (max
    norm) valid. Deterministic, and cheaper than OMPL's ``simplifyMax`` by the
    many random shortcut attempts it makes.

    Parameters
    ----------
    waypoints : (k, n) float
    is_valid : callable
        ``is_valid(q (n,)) -> bool``.
    step : float

    Returns
    -------
    path : (m, n) float or None
        ``None`` when even consecutive waypoints fail the dense check.
    """

    def clear(a, b) -> bool:
        count = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        return all(is_valid(a + (b - a) * t) for t in np.linspace(0.0, 1.0, count + 1)[1:])

    kept, here = [waypoints[0]], 0
    while here < len(waypoints) - 1:
        for there in range(len(waypoints) - 1, here, -1):
            if clear(waypoints[here], waypoints[there]):
                kept.append(waypoints[there])
                here = there
                break
        else:
            return None
    return np.array(kept)


def plan_joint_path(
    world: RobotWorld, q_start, q_goal, time_limit: float = 2.0, planner: str = "RRTConnect"
) -> JointPath:
    """Plan from ``q_start`` to ``q_goal``, then shortcut with densely checked segments (:func:`shortcut`).

    Raises
    ------
    PlanningFailure
        Invalid start or goal (naming the colliding pairs), no exact path in
        time, or a planned path whose segments fail the dense check.
    """
    from ompl import base as ob

    from ..planners import make_planner

    robot = world.robot
    for label, q in (("start", q_start), ("goal", q_goal)):
        hits = world.colliding(q)
        if hits:
            pairs = ", ".join(f"{a}-{b}" for a, b in hits[:6])
            raise PlanningFailure(f"approach {label} configuration is in collision: {pairs}")
    lower, upper = robot.limits()
    space = ob.RealVectorStateSpace(robot.dof)
    bounds = ob.RealVectorBounds(robot.dof)
    for i in range(robot.dof):
        bounds.setLow(i, float(lower[i]))
        bounds.setHigh(i, float(upper[i]))
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    n = robot.dof
    values = np.zeros(n)

    def validity(state) -> bool:
        for i in range(n):
            values[i] = state[i]
        return bool(world.is_valid(values))

    si.setStateValidityChecker(validity)
    extent = float(np.linalg.norm(upper - lower))
    si.setStateValidityCheckingResolution(min(0.5, RECHECK_STEP * 4 / extent))
    si.setup()

    def state_of(q):
        state = si.allocState()
        for i in range(n):
            state[i] = float(q[i])
        return state

    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(state_of(q_start), state_of(q_goal), 1e-6)
    algorithm = make_planner(planner, si)
    algorithm.setProblemDefinition(pdef)
    algorithm.setup()
    began = time.perf_counter()
    checks_before = world.checks
    algorithm.solve(
        ob.plannerOrTerminationCondition(
            ob.timedPlannerTerminationCondition(float(time_limit)), ob.exactSolnPlannerTerminationCondition(pdef)
        )
    )
    if not pdef.hasExactSolution():
        raise PlanningFailure(f"no collision-free approach path found within {time_limit:g} s ({planner})")
    path = pdef.getSolutionPath()
    planned = np.array([[path.getState(k)[i] for i in range(n)] for k in range(path.getStateCount())])
    waypoints = shortcut(planned, world.is_valid)
    elapsed = time.perf_counter() - began
    if waypoints is None:
        raise PlanningFailure(
            f"the planned approach path fails the dense check (every {RECHECK_STEP:g} rad) between two of its "
            f"{len(planned)} states"
        )
    return JointPath(waypoints, elapsed, world.checks - checks_before)
