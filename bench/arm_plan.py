"""Scissors plan timings vs the scissors paper's 10 ms (caging posture) and 10 ms (path), PA10.

Measures on examples/plan_scissors.yaml, 5 runs each: the pre-shape IK (the posture above the
handles, DLS from the initial configuration), and the joint-space approach (RRTConnect,
simplification and the dense re-check). Different robot model and machine: indicative only.
"""

from __future__ import annotations

import time

import numpy as np
from _common import ROOT, median, report

from cageplan.arm.approach import plan_joint_path
from cageplan.arm.ik import IKTarget, dls_ik
from cageplan.arm.plan import RingPlan, _caged_max, load_plans
from cageplan.arm.robot import load_robot
from cageplan.config import load_config
from cageplan.geometry.transforms import pose_matrix
from cageplan.planning import seed_process


def main() -> None:
    seed_process(1)
    settings = load_plans(ROOT / "examples" / "plan_scissors.yaml", ROOT / "results")[0]
    cage = {c.name: c for c in load_config(settings.cage_config).cages}[settings.cage_name]
    robot = load_robot(settings.robot, base=settings.base)
    caged_max = _caged_max(settings, cage)
    plan = RingPlan(robot, cage, settings, caged_max - settings.margin, caged_max)
    initial = np.asarray(settings.initial, dtype=np.float64)
    fingers = [finger.xy for finger in cage.family.fingers]
    middle = 0.5 * (fingers[0] + fingers[1])
    y = np.append((fingers[0] - fingers[1]) / np.linalg.norm(fingers[0] - fingers[1]), 0.0)
    z = np.array([0.0, 0.0, -1.0])
    target = pose_matrix(
        [middle[0], middle[1], cage.family.table_top + plan.s_pre + settings.approach_height + 0.16],
        np.column_stack([np.cross(y, z), y, z]),
    )
    arm = list(range(7))
    ik_times, path_times, q_goal = [], [], None
    for _ in range(5):
        began = time.perf_counter()
        result = dls_ik(robot, [IKTarget("palm", target)], initial, active=arm)
        ik_times.append(time.perf_counter() - began)
        q_goal = result.q
    for _ in range(5):
        path = plan_joint_path(plan.world, initial, q_goal, settings.time_limit)
        path_times.append(path.plan_time_s)
    report(
        "arm_plan_scissors",
        {
            "pre_shape_ik_median_s": round(median(ik_times), 4),
            "approach_path_median_s": round(median(path_times), 4),
            "paper_posture_s": 0.010,
            "paper_path_s": 0.010,
            "ik_ratio_vs_paper": round(median(ik_times) / 0.010, 2),
            "path_ratio_vs_paper": round(median(path_times) / 0.010, 2),
        },
    )


if __name__ == "__main__":
    main()
