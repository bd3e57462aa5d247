"""``cageplan plan plan.yaml``: from a verified cage to an approach-and-squeeze trajectory.

The whole-arm grasping paper's Algorithm 2 (and the scissors paper's insertion):

1. pre-shape: the cage's effector placement at ``s_pre = caged_max - margin``
   (``caged_max`` from the cage's ``summary.json``), reached by IK;
2. approach: a joint-space OMPL path from the initial configuration, checked
   by FCL against the object, the table and the robot itself, then shortcut
   greedily with every kept segment checked densely;
3. squeeze: the separation only decreases, tracked by damped-least-squares
   IK, until the effectors touch the object; every waypoint keeps
   ``s <= caged_max``.

With ``object_from_image: {image, camera, mesh}`` the object's pose comes
from a picture: the cage (ring or four-pin) is moved to where the picture
shows its object before planning (:mod:`cageplan.arm.from_image`).

Two modes follow the cage type:

- ``ring`` (scissors): the gripper comes down over the handle holes with its
  fingers spread to the holes' distance, inserts them to the caged fingertip
  height, then closes the fingers (spread decreasing) until a finger touches
  the object. The tip height stays at ``s_pre <= caged_max`` throughout.
- pair cages (``vertex-vertex``, ``vertex-face``, ``edge-edge``): two
  effector links reach the contact points at ``s_pre`` and then follow
  them as the separation shrinks to ``contact_separation``.
"""

from __future__ import annotations

import json
import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ConfigError, PlanningFailure
from ..geometry.transforms import pose_matrix
from .approach import RobotWorld, densify, plan_joint_path
from .ik import IKTarget, dls_ik
from .robot import load_robot

log = logging.getLogger(__name__)

PLAN_KEYS = (
    "robot",
    "base",
    "cage",
    "margin",
    "initial",
    "effector_links",
    "approach_height",
    "time_limit",
    "squeeze_steps",
    "standoff",
    "ik_restarts",
    "object_from_image",
)


@dataclass
class Phase:
    name: str
    waypoints: np.ndarray
    seconds: float
    notes: dict = field(default_factory=dict)


@dataclass(frozen=True)
class PlanSettings:
    """One validated plan (a plan file's keys).

    Attributes
    ----------
    path : Path
        The plan file.
    robot : Path
        The URDF.
    base : (4, 4) float
        The robot base's world pose.
    cage_config, cage_name : Path, str
        The verified cage.
    summary : Path
        The ``summary.json`` whose ``caged_max`` the squeeze keeps (``cage.summary``, or
        ``<results_root>/<cage config stem>/summary.json``).
    margin, approach_height, standoff : float
        Squeeze margin below ``caged_max``, approach height above the cage, standoff distance.
    time_limit : float
        Seconds of joint-space planning per phase.
    squeeze_steps, ik_restarts : int
    initial : list of float
        The arm's initial joint values.
    effector_links : list of str
    object_from_image : ImageSource or None
        The picture the object's pose comes from (:mod:`cageplan.arm.from_image`).
    """

    path: Path
    robot: Path
    base: np.ndarray
    cage_config: Path
    cage_name: str
    summary: Path
    margin: float
    approach_height: float
    time_limit: float
    squeeze_steps: int
    standoff: float
    ik_restarts: int
    initial: list
    effector_links: list
    object_from_image: object = None


def load_plans(path: Path, results_root: Path) -> list[PlanSettings]:
    """Validate a plan file: one plan, or ``plans: [...]`` whose entries override the top-level keys.

    Parameters
    ----------
    path : Path
    results_root : Path
        Where ``verify`` wrote its results folders: a plan without ``cage.summary``
        reads ``<results_root>/<cage config stem>/summary.json``.
    """
    from ..schema import read_yaml

    raw = read_yaml(path)
    if "plans" not in raw:
        return [load_plan(path, raw, results_root)]
    entries = raw["plans"]
    if not isinstance(entries, list) or not entries:
        raise ConfigError([f"plans: must be a non-empty list of plans, got {entries!r}"], source=str(path))
    defaults = {k: v for k, v in raw.items() if k != "plans"}
    plans, problems = [], []
    for index, entry in enumerate(entries):
        try:
            plans.append(load_plan(path, {**defaults, **(entry if isinstance(entry, dict) else {})}, results_root))
        except ConfigError as exc:
            problems += [f"plans[{index}].{p}" for p in exc.problems]
    if problems:
        raise ConfigError(problems, source=str(path))
    return plans


def load_plan(path: Path, raw: dict, results_root: Path) -> PlanSettings:
    """Validate one plan's keys (raises ConfigError listing every problem)."""
    from ..schema import Problems, parse_pose

    problems = Problems(path.parent.resolve())
    problems.mapping("", raw, PLAN_KEYS, required=("robot", "cage", "initial", "effector_links"))
    settings = {"path": path}
    robot_path = (problems.base_dir / str(raw.get("robot", ""))).resolve()
    if "robot" in raw and not robot_path.is_file():
        problems.add("robot", f"URDF file not found: {robot_path}")
    settings["robot"] = robot_path
    settings["base"] = parse_pose(problems, "base", raw.get("base"))
    cage = problems.mapping("cage", raw.get("cage", {}), ("config", "name", "summary"), required=("config", "name"))
    if cage is not None and "config" in cage:
        settings["cage_config"] = (problems.base_dir / str(cage["config"])).resolve()
        settings["cage_name"] = str(cage.get("name"))
        summary = cage.get("summary")
        default = Path(results_root) / settings["cage_config"].stem / "summary.json"
        settings["summary"] = (problems.base_dir / str(summary)).resolve() if summary else default
    settings["margin"] = problems.number("margin", raw.get("margin", 0.001), positive=True)
    settings["approach_height"] = problems.number("approach_height", raw.get("approach_height", 0.05), positive=True)
    settings["time_limit"] = problems.number("time_limit", raw.get("time_limit", 2.0), positive=True)
    settings["squeeze_steps"] = problems.integer("squeeze_steps", raw.get("squeeze_steps", 100), minimum=2)
    settings["standoff"] = problems.number("standoff", raw.get("standoff", 0.0), nonnegative=True)
    settings["ik_restarts"] = problems.integer("ik_restarts", raw.get("ik_restarts", 50), minimum=0)
    settings["initial"] = raw.get("initial")
    initial = settings["initial"]
    if "initial" in raw and not (
        isinstance(initial, list)
        and initial
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) for v in initial)
    ):
        problems.add("initial", f"must be a list of finite joint values, got {initial!r}")
    links = raw.get("effector_links")
    if not (isinstance(links, list) and links and all(isinstance(x, str) for x in links)):
        problems.add("effector_links", f"must be a list of link names, got {links!r}")
    settings["effector_links"] = links
    if "object_from_image" in raw:
        from .from_image import parse_object_from_image

        settings["object_from_image"] = parse_object_from_image(problems, raw["object_from_image"], plan=str(path))
    if problems.items:
        raise ConfigError(problems.items, source=str(path))
    return PlanSettings(**settings)


def _caged_max(settings, cage, config=None) -> float:
    """``caged_max`` of the cage: from its ``summary.json``, or verified inline when there is none."""
    summary = settings.summary
    if Path(summary).is_file():
        value = _summary_caged_max(Path(summary), cage.name)
        source = str(summary)
    elif config is not None:
        import dataclasses
        import tempfile

        from ..runner import Runner

        log.warning("no %s: verifying cage %r inline", summary, cage.name)
        with tempfile.TemporaryDirectory() as scratch:
            summaries, _ = Runner(dataclasses.replace(config, cages=(cage,)), Path(scratch)).run()
        value, source = summaries[0].caged_max, "an inline verification"
    else:
        raise PlanningFailure(f"no summary.json for cage {cage.name!r} at {summary}")
    if value is None:
        raise PlanningFailure(f"cage {cage.name!r} has no caged_max in {source}: it was not verified as caged")
    return float(value)


def _summary_caged_max(path: Path, cage_name: str):
    """``caged_max`` of one cage from a ``summary.json`` written by ``verify`` (ConfigError if it is not one)."""
    try:
        document = json.loads(path.read_text())
        rows = {row["cage"]: row for row in document["cages"]}
        value = rows.get(cage_name, {}).get("caged_max")
        if value is not None and not (isinstance(value, (int, float)) and np.isfinite(value)):
            raise ValueError(f"caged_max of {cage_name!r} is {value!r}")
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError, AttributeError, ValueError) as exc:
        reason = f"{type(exc).__name__}: {exc}" if not isinstance(exc, json.JSONDecodeError) else f"not JSON ({exc})"
        raise ConfigError(
            [
                f"cage.summary: {path} is not a summary.json written by cageplan verify ({reason}); "
                'expected {"cages": [{"cage": ..., "caged_max": ...}, ...]}'
            ],
            source="plan",
        ) from None
    return value


def run_plan(path: Path, out_dir: Path, stdout, results_root: Path) -> int:
    """Plan every plan of a file; one plan writes into ``out_dir``, several into ``out_dir/<cage>/``."""
    plans = load_plans(Path(path), Path(results_root))
    for settings in plans:
        run_one(settings, Path(out_dir) / settings.cage_name if len(plans) > 1 else Path(out_dir), stdout)
    return 0


def run_one(settings: PlanSettings, out_dir: Path, stdout) -> None:
    """Plan one cage and write ``trajectory.csv``, ``trajectory.json`` and ``plan_summary.json``."""
    from ..config import load_config

    path = settings.path
    began = time.perf_counter()
    config = load_config(settings.cage_config)
    cages = {c.name: c for c in config.cages}
    if settings.cage_name not in cages:
        raise ConfigError(
            [f"cage.name: no cage {settings.cage_name!r} in {settings.cage_config.name}; cages: {', '.join(cages)}"],
            source=str(path),
        )
    cage = cages[settings.cage_name]
    robot = load_robot(settings.robot, base=settings.base)
    for link in settings.effector_links:
        if link not in robot.links:
            raise ConfigError(
                [f"effector_links: robot {robot.name!r} has no link {link!r}; links: {', '.join(robot.links)}"],
                source=str(path),
            )
    initial = np.asarray(settings.initial, dtype=np.float64) if settings.initial is not None else None
    if initial is None or initial.shape != (robot.dof,):
        raise ConfigError(
            [
                f"initial: must be a list of {robot.dof} joint values ({', '.join(robot.actuated)}), got "
                f"{settings.initial!r}"
            ],
            source=str(path),
        )
    caged_max = _caged_max(settings, cage, config)
    s_pre = caged_max - settings.margin
    scene = None
    if settings.object_from_image is not None:
        from .from_image import scene_from_image

        scene = scene_from_image(settings.object_from_image, cage)
    planner = {"ring": RingPlan, "four-pin": FourPinPlan}.get(cage.type, EffectorTrackingPlan)
    family = scene.family if scene is not None else None
    phases, notes = planner(robot, cage, settings, s_pre, caged_max, family).run(initial)
    trajectory = time_parameterize(robot, np.vstack([p.waypoints for p in phases]))
    if scene is not None:
        from .from_image import report

        links = settings.effector_links
        notes["object_from_image"] = report(scene, robot, trajectory, phases, links, s_pre, out_dir)
    write_trajectory(
        out_dir,
        robot,
        trajectory,
        phases,
        notes
        | {
            "cage": {
                "config": os.path.relpath(settings.cage_config),
                "name": cage.name,
                "type": cage.type,
                "caged_max": caged_max,
                "s_pre": s_pre,
            },
            "robot": robot.name,
            "total_planning_s": round(time.perf_counter() - began, 4),
        },
    )
    stdout.write(
        f"{cage.name}: s_pre {s_pre:.6g} (caged_max {caged_max:.6g}); "
        + ", ".join(f"{p.name} {len(p.waypoints)} waypoints in {p.seconds * 1000:.1f} ms" for p in phases)
        + f"; trajectory {trajectory[-1, 0]:.2f} s written to {out_dir}/\n"
    )
    if scene is not None:
        stdout.write(
            f"{cage.name}: object from {settings.object_from_image.image_path.name}: cage moved by "
            f"({1e3 * scene.motion[0, 3]:.2f}, {1e3 * scene.motion[1, 3]:.2f}) mm, turned {scene.yaw_deg:.2f} deg; "
            f"annotated picture {notes['object_from_image']['annotated']}\n"
        )


class _Plan:
    def __init__(self, robot, cage, settings, s_pre, caged_max, family=None):
        self.robot, self.cage, self.settings = robot, cage, settings
        self.s_pre, self.caged_max = s_pre, caged_max
        # a scene from a picture brings the cage moved to the detected pose
        self.family = cage.family if family is None else family
        obstacles = [self.family.object] + list(self.family.environment)
        self.world = RobotWorld(robot, obstacles)

    def solve(self, targets, q0, active=None, label="pre-shape", restarts=0):
        """DLS IK from ``q0``, then from seeded random starts: the first converged, collision-free solution."""
        began = time.perf_counter()
        rng = np.random.default_rng(len(label))  # seeded: the same plan file gives the same trajectory
        lower, upper = self.robot.limits()
        movable = np.zeros(len(q0), dtype=bool)
        movable[np.arange(len(q0)) if active is None else np.asarray(active)] = True
        best = None
        for attempt in range(restarts + 1):
            start = q0 if attempt == 0 else np.where(movable, rng.uniform(lower, upper), q0)
            result = dls_ik(self.robot, targets, start, active=active)
            if best is None or result.position_residual < best.position_residual:
                best = result
            if result.converged and not self.world.colliding(result.q):
                return result, time.perf_counter() - began
        if best.converged:
            raise PlanningFailure(
                f"every IK solution for the {label} collides ({restarts + 1} starts): "
                f"{self.world.colliding(best.q)[:3]}"
            )
        raise PlanningFailure(
            f"no IK for the {label}: residual {best.position_residual:.3g} m, "
            f"{np.degrees(best.rotation_residual):.3g} deg "
            f"after {restarts + 1} starts"
        )


class _DownwardGripperPlan(_Plan):
    """Grippers that come down from above with a palm facing the table (ring fingers, four pins)."""

    def palm_rotation(self, y_axis) -> np.ndarray:
        y = np.append(np.asarray(y_axis, dtype=np.float64)[:2], 0.0)
        y /= np.linalg.norm(y)
        z = np.array([0.0, 0.0, -1.0])
        return np.column_stack([np.cross(y, z), y, z])

    def come_down(self, q, centre_xy, rotation, tip_offset, tip_height, arm):
        """Approach path to above the object, then the straight insertion down to ``tip_height``."""

        def palm_target(height):
            return IKTarget(
                "palm", pose_matrix([centre_xy[0], centre_xy[1], self.family.table_top + height + tip_offset], rotation)
            )

        above = tip_height + self.settings.approach_height
        ik_above, ik_seconds = self.solve(
            [palm_target(above)],
            q,
            active=arm,
            label="approach pose above the object",
            restarts=self.settings.ik_restarts,
        )
        path = plan_joint_path(self.world, q, ik_above.q, self.settings.time_limit)
        insertion, tracking_s, q_insert = [ik_above.q], 0.0, ik_above.q
        for height in np.linspace(above, tip_height, 11)[1:]:
            result, seconds = self.solve(
                [palm_target(height)], q_insert, active=arm, label=f"insertion at tip height {height:.4g}"
            )
            tracking_s += seconds
            q_insert = result.q
            insertion.append(q_insert)
        insertion = np.array(insertion)
        for q_check in densify(insertion):
            hits = self.world.colliding(q_check)
            if hits:
                raise PlanningFailure(f"insertion collides on the way down to tip height {tip_height:.4g}: {hits[:3]}")
        return ik_above, ik_seconds, path, insertion, tracking_s

    def report(
        self, ik_above, ik_seconds, path, insertion, tracking_s, squeeze, squeeze_s, contact, half_values, quantity
    ):
        """Phases and summary notes of a come-down-and-close plan; separations are twice the joint values."""
        values = [2 * v for v in half_values]
        phases = [
            Phase(
                "approach",
                densify(path.waypoints),
                path.plan_time_s,
                {"waypoints_planned": len(path.waypoints), "checks": path.checks},
            ),
            Phase("insertion", insertion[1:], tracking_s),
            Phase(
                "squeeze", squeeze, squeeze_s, {"contact": {quantity: 2 * contact["value"], "links": contact["links"]}}
            ),
        ]
        notes = {
            "pre_shape_ik": {
                "seconds": round(ik_seconds, 5),
                "position_residual": ik_above.position_residual,
                "rotation_residual": ik_above.rotation_residual,
                "iterations": ik_above.iterations,
            },
            "squeeze_separation": {
                "quantity": quantity,
                "values": values,
                "monotone": bool(np.all(np.diff(values) <= 0)),
            },
        }
        return phases, notes

    def close(self, q_start, joints, values, contact_links):
        """Close the gripper joints through ``values`` (decreasing) until a contact link touches the object."""
        squeeze, began = [q_start], time.perf_counter()
        for value in values[1:]:
            q_next = squeeze[-1].copy()
            for name, sign in joints:
                q_next[self.robot.index(name)] = sign * value
            squeeze.append(q_next)
            touching = [f for f in contact_links if self.world.distance(q_next, f, self.family.object.name) <= 1e-4]
            if touching:
                return (
                    np.array(squeeze[1:]),
                    time.perf_counter() - began,
                    {"value": float(value), "links": touching},
                    list(values[: len(squeeze)]),
                )
        raise PlanningFailure("the gripper closed fully without touching the object: the squeeze never reaches a grasp")


class RingPlan(_DownwardGripperPlan):
    """Approach from above the handle midpoint, insert the fingers, close them."""

    def run(self, initial):
        links = self.settings.effector_links
        fingers = [finger.xy for finger in self.family.fingers]
        if len(fingers) != 2 or len(links) != 2:
            raise PlanningFailure("ring plans need a two-finger cage and two effector links (left, right fingertips)")
        robot = self.robot
        finger_joints = [j.name for j in robot.joints if j.kind == "prismatic" and j.child.startswith("finger")]
        arm = [i for i, n in enumerate(robot.actuated) if n not in finger_joints]
        spread = float(np.linalg.norm(fingers[0] - fingers[1]))
        q = initial.copy()
        for name in finger_joints:
            q[robot.index(name)] = 0.5 * spread
        rotation = self.palm_rotation(fingers[0] - fingers[1])
        poses = robot.forward(q)
        tip_offset = float((poses[links[0]][:3, 3] - poses["palm"][:3, 3]) @ poses["palm"][:3, 2])
        middle = 0.5 * (fingers[0] + fingers[1])
        ik_above, ik_seconds, path, insertion, tracking_s = self.come_down(
            q, middle, rotation, tip_offset, self.s_pre, arm
        )
        finger_links = [robot.chain(link)[-1].parent if not robot.collisions.get(link) else link for link in links]
        lower = robot.limits()[0][robot.index(finger_joints[0])]
        half_spreads = np.linspace(0.5 * spread, lower, self.settings.squeeze_steps)
        squeeze, squeeze_s, contact, values = self.close(
            insertion[-1], [(n, 1.0) for n in finger_joints], half_spreads, finger_links
        )
        phases, notes = self.report(
            ik_above, ik_seconds, path, insertion, tracking_s, squeeze, squeeze_s, contact, values, "spread"
        )
        notes["tip_height"] = {"value": self.s_pre, "caged_max": self.caged_max, "kept": self.s_pre <= self.caged_max}
        return phases, notes


class FourPinPlan(_DownwardGripperPlan):
    """Come down over the workpiece with the pins at the verified opening, then close the binary gripper."""

    def run(self, initial):
        robot = self.robot
        pins = [j for j in robot.joints if j.kind == "prismatic" and j.child.startswith("pin")]
        if len(pins) != 4:
            raise PlanningFailure(
                f"four-pin plans need a robot with four prismatic pin joints, {robot.name!r} has {len(pins)}"
            )
        arm = [i for i, n in enumerate(robot.actuated) if n not in {j.name for j in pins}]
        q = initial.copy()
        for j in pins:
            q[robot.index(j.name)] = 0.5 * self.s_pre
        yaw = np.radians(self.family.yaw_deg)
        rotation = self.palm_rotation([np.cos(yaw + np.pi / 2), np.sin(yaw + np.pi / 2)])
        # palm origin to pin tip along the palm's z (pins hang below the palm)
        poses = robot.forward(q)
        tip = poses[pins[0].child] @ pose_matrix([0, 0, robot.collisions[pins[0].child][0][0].param("height") + 0.01])
        tip_offset = float((tip[:3, 3] - poses["palm"][:3, 3]) @ poses["palm"][:3, 2])
        ik_above, ik_seconds, path, insertion, tracking_s = self.come_down(
            q, self.family.centre, rotation, tip_offset, 0.0005, arm
        )
        lower = max(robot.limits()[0][robot.index(j.name)] for j in pins)
        openings = np.linspace(0.5 * self.s_pre, lower, self.settings.squeeze_steps)
        squeeze, squeeze_s, contact, values = self.close(
            insertion[-1], [(j.name, 1.0) for j in pins], openings, [j.child for j in pins]
        )
        phases, notes = self.report(
            ik_above, ik_seconds, path, insertion, tracking_s, squeeze, squeeze_s, contact, values, "opening"
        )
        separation = notes["squeeze_separation"]
        separation.update(caged_max=self.caged_max, all_within_cage=bool(max(separation["values"]) <= self.caged_max))
        return phases, notes


class EffectorTrackingPlan(_Plan):
    """Effector links follow the cage's effectors from ``s_pre`` down to contact (pair and custom cages).

    Link ``k`` of ``effector_links`` carries the cage's effector ``k``: for
    pair cages its target is the effector's contact point, backed off by
    ``standoff`` along the outward normal (where the effector is mounted);
    for custom cages it is the effector's own origin.
    """

    def targets(self, separation):
        bodies = self.family.effectors_at(separation)
        links = self.settings.effector_links
        offsets = getattr(self.family, "effector_shapes", None)
        targets = []
        for k, link in enumerate(links):
            if offsets:
                frame = bodies[k].pose @ np.linalg.inv(offsets[k][2])
                pose = frame @ pose_matrix([0.0, 0.0, -self.settings.standoff])
            else:
                pose = bodies[k].pose
            targets.append(IKTarget(link, pose, orientation=False))
        return targets

    def contact_separation(self) -> float:
        """Contact separation; custom cages: the first ``s`` below ``s_pre`` where an effector touches."""
        if self.family.contact_separation is not None:
            return float(self.family.contact_separation)
        from ..geometry.transforms import matrix_to_quat
        from ..world import CollisionWorld

        pose = self.family.object.pose
        for separation in np.linspace(self.s_pre, 0.0, 4 * self.settings.squeeze_steps + 1):
            world = CollisionWorld(self.family.scene(separation))
            if world.clearance(pose[:3, 3], matrix_to_quat(pose[:3, :3])) <= 1e-4:
                return float(separation)
        raise PlanningFailure(
            f"no effector touches the object for any s in [0, {self.s_pre:.6g}]: the squeeze never reaches a grasp"
        )

    def run(self, initial):
        count = len(self.family.effectors_at(self.s_pre))
        if len(self.settings.effector_links) > count:
            raise PlanningFailure(
                f"{len(self.settings.effector_links)} effector links for a cage with {count} effectors"
            )
        contact = self.contact_separation()
        if self.s_pre < contact:
            raise PlanningFailure(
                f"s_pre = caged_max - margin = {self.s_pre:.6g} is below the contact separation "
                f"{contact:.6g}: the verified caging range is narrower than the margin"
            )
        pre, pre_s = self.solve(self.targets(self.s_pre), initial, restarts=self.settings.ik_restarts)
        path = plan_joint_path(self.world, initial, pre.q, self.settings.time_limit)
        separations = np.linspace(self.s_pre, contact, self.settings.squeeze_steps)
        squeeze, tracking_s, q = [], 0.0, pre.q
        for separation in separations[1:]:
            result, seconds = self.solve(self.targets(separation), q, label=f"squeeze at s = {separation:.4g}")
            tracking_s += seconds
            q = result.q
            hits = self.world.colliding(q)
            if hits:
                raise PlanningFailure(
                    f"the robot cannot follow the squeeze: collision at s = {separation:.4g}: {hits[:3]}"
                )
            squeeze.append(q)
        phases = [
            Phase(
                "approach",
                densify(path.waypoints),
                path.plan_time_s,
                {"waypoints_planned": len(path.waypoints), "checks": path.checks},
            ),
            Phase("squeeze", np.array(squeeze), tracking_s, {"contact": {"separation": contact}}),
        ]
        notes = {
            "pre_shape_ik": {
                "seconds": round(pre_s, 5),
                "position_residual": pre.position_residual,
                "iterations": pre.iterations,
            },
            "squeeze_separation": {
                "quantity": "effector separation",
                "values": separations.tolist(),
                "monotone": bool(np.all(np.diff(separations) <= 0)),
                "caged_max": self.caged_max,
                "all_within_cage": bool(np.all(separations <= self.caged_max)),
            },
        }
        return phases, notes


def time_parameterize(robot, waypoints: np.ndarray) -> np.ndarray:
    """Timestamps under the joint velocity limits: each segment takes max |dq_i| / v_i.

    Returns
    -------
    trajectory : (k, 1 + n) float
        Time, then joint values.
    """
    velocity = robot.velocity_limits()
    steps = np.abs(np.diff(waypoints, axis=0)) / velocity
    times = np.concatenate([[0.0], np.cumsum(steps.max(axis=1))])
    return np.column_stack([times, waypoints])


def write_trajectory(out_dir: Path, robot, trajectory: np.ndarray, phases, summary: dict) -> None:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    header = ["time_s"] + robot.actuated
    lines = [",".join(header)] + [",".join(f"{v:.9g}" for v in row) for row in trajectory]
    (out_dir / "trajectory.csv").write_text("\n".join(lines) + "\n")
    (out_dir / "trajectory.json").write_text(
        json.dumps(
            {
                "joint_names": robot.actuated,
                "time_s": trajectory[:, 0].tolist(),
                "positions": trajectory[:, 1:].tolist(),
            }
        )
        + "\n"
    )
    boundaries, start = [], 0
    for phase in phases:
        boundaries.append(
            {
                "phase": phase.name,
                "first_waypoint": start,
                "waypoints": len(phase.waypoints),
                "planning_s": round(phase.seconds, 5),
                **phase.notes,
            }
        )
        start += len(phase.waypoints)
    summary = {**summary, "phases": boundaries, "duration_s": float(trajectory[-1, 0])}
    (out_dir / "plan_summary.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")
