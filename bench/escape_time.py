"""Median time to a certified escape on the torus-and-finger scene at a fingertip height of 1.25 x the tube diameter.

Target: under 0.3 s. Each planner runs 10 queries with different seeds.
"""

from __future__ import annotations

from _common import median, report, scenes

from cageplan.planning import seed_process
from cageplan.query import QuerySettings, Verdict, run_query


def main() -> None:
    seed_process(1)
    scene = scenes.torus_finger(1.25 * 2 * scenes.TORUS_MINOR)
    figures = {}
    for planner in ("RRT", "RRTConnect", "KPIECE1"):
        times, escaped = [], 0
        for seed in range(1, 11):
            result = run_query(scene, QuerySettings(planner=planner, time_limit=5.0, seed=seed, probes=False))
            escaped += result.verdict is Verdict.ESCAPED
            times.append(result.time_s)
        figures[f"{planner}_median_s"] = round(median(times), 4)
        figures[f"{planner}_escaped"] = f"{escaped}/10"
    report("escape_time_torus_1.25d", figures)


if __name__ == "__main__":
    main()
