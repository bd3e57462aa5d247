"""Validity checks per second inside OMPL planning vs. a raw python-fcl loop over the same poses.

Scene: the torus (BVH mesh) lying on a table under a finger and a palm, fingertip
at 14 mm (caged), so the planner runs its whole budget. The raw loop replays the
poses the planner checked, calling fcl.collide exactly as the world does.
Target: ratio >= 0.8.
"""

from __future__ import annotations

import time

import numpy as np
from _common import report, scenes

from cageplan.planning import EscapeProblem, plan_escape, seed_process
from cageplan.query import QuerySettings, resolve_tolerances
from cageplan.world import CollisionWorld


def main() -> None:
    seed_process(1)
    scene = scenes.torus_finger(0.014)
    tol = resolve_tolerances(scene, QuerySettings())
    world = CollisionWorld(scene, contact=tol["contact_tolerance"], margin=tol["margin"])
    poses = []

    def recording(position, quat):
        poses.append((position, quat))
        return world.is_free(position, quat)

    center, radius = scene.effector_sphere()
    L = scene.object_radius
    start = np.concatenate([scene.object.pose[:3, 3], [1.0, 0, 0, 0]])
    results = {}
    for planner in ("RRT", "RRTConnect", "KPIECE1"):
        plain = EscapeProblem(world.is_free, start, L, center, radius + 1.1 * L, tol["resolution"])
        outcome = plan_escape(plain, planner, 2.0, np.random.default_rng(1))
        results[planner] = outcome.checks / outcome.time_s
    # the poses of one run, replayed through a bare python-fcl loop
    poses.clear()
    recorded = EscapeProblem(recording, start, L, center, radius + 1.1 * L, tol["resolution"])
    plan_escape(recorded, "RRT", 1.0, np.random.default_rng(2))
    import fcl

    obj = world._planning_object[0]
    obstacles = [o for _, o in world._obstacles]
    request, result = fcl.CollisionRequest(), fcl.CollisionResult()
    p, q = np.zeros(3), np.zeros(4)
    began = time.perf_counter()
    for position, quat in poses:
        p[:] = position
        q[:] = quat
        obj.setTranslation(p)
        obj.setQuatRotation(q)
        for other in obstacles:
            if fcl.collide(obj, other, request, result):
                break
    raw = len(poses) / (time.perf_counter() - began)
    report(
        "validity_throughput",
        {
            "raw_fcl_checks_per_s": round(raw),
            **{f"{k}_checks_per_s": round(v) for k, v in results.items()},
            **{f"{k}_ratio": round(v / raw, 3) for k, v in results.items()},
        },
    )


if __name__ == "__main__":
    main()
