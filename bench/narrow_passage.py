"""The 1 mm passage of issue #14: which planner settings find the torus's escape under the fingertip every time.

Scene: a torus (R 40 mm, r 8 mm) flat on a table, a finger (r 6 mm) through its hole; the fingertip at s = 17 mm
leaves 1 mm above the tube (16.5 mm: 0.5 mm). Planner only (probes off), 10 seeds, 1 s each, certified escapes.

Variants: RRT with OMPL's goal bias of 0.05; RRT with 0.2 (cageplan's default since this
measurement); RRT with its range cut to 0.1 of the object radius (a step the size of the passage
region); RRTConnect; KPIECE1. OMPL's bridge-test and obstacle-based valid-state samplers serve
roadmap planners only, and PRM hangs with a Python validity checker (docs/architecture.md §10),
so they are not measured here.
"""

from __future__ import annotations

from unittest import mock

from _common import median, report, scenes

import cageplan.planning as planning
from cageplan.planning import seed_process
from cageplan.query import QuerySettings, Verdict, run_query

SEEDS = range(1, 11)


def tuned(goal_bias: float | None = None, range_in_radii: float | None = None):
    """Patches: RRT's SE(3) goal bias in the planner registry, or its range after construction."""
    from contextlib import ExitStack
    from dataclasses import replace

    from cageplan.planners import PLANNERS

    stack = ExitStack()
    if goal_bias is not None:
        stack.enter_context(mock.patch.dict(PLANNERS, {"RRT": replace(PLANNERS["RRT"], goal_bias=goal_bias)}))
    if range_in_radii is not None:
        original = planning.make_planner

        def make(name, si):
            algorithm = original(name, si)
            if hasattr(algorithm, "setRange"):
                algorithm.setRange(range_in_radii)  # state space units are object radii
            return algorithm

        stack.enter_context(mock.patch.object(planning, "make_planner", make))
    return stack


def measure(scene, planner: str) -> dict:
    rows = [run_query(scene, QuerySettings(planner=planner, time_limit=1.0, seed=s, probes=False)) for s in SEEDS]
    escaped = [r for r in rows if r.verdict is Verdict.ESCAPED]
    return {
        "escaped_within_1s": f"{sum(r.time_s <= 1.0 for r in escaped)}/{len(rows)}",
        "median_s": round(median([r.time_s for r in rows]), 4),
        "median_checks": int(median([r.states_checked for r in rows])),
    }


def main() -> None:
    seed_process(1)
    figures = {}
    for tip in (0.017, 0.0165):
        scene = scenes.torus_finger(tip, 0.006)
        case = {}
        with tuned(goal_bias=0.05):
            case["RRT_goal_bias_0.05"] = measure(scene, "RRT")
        with tuned(goal_bias=0.2):
            case["RRT_goal_bias_0.2"] = measure(scene, "RRT")
        with tuned(range_in_radii=0.1):
            case["RRT_range_0.1L"] = measure(scene, "RRT")
        case["RRTConnect"] = measure(scene, "RRTConnect")
        case["KPIECE1"] = measure(scene, "KPIECE1")
        figures[f"s_{tip * 1000:g}mm"] = case
    report("narrow_passage_torus_finger", figures)


if __name__ == "__main__":
    main()
