"""Time to a certified escape, split into probes / planning / certification, on the torus-and-finger scene.

The scene of issue #14: a torus (R 40 mm, r 8 mm) flat on a table, a finger (r 6 mm) through its hole hanging
from a palm; s is the fingertip height (the tube is 16 mm tall).

- s = 20 mm: RRT with the probes off (planner and certification only, 40 seeds) and with the defaults (probes
  first, 10 seeds). Medians of the whole query and of each part; the certification / planning ratio.
- s = 17 mm (1 mm to spare), 10 seeds, the defaults: how many seeds give a certified escape within 1 s.
- s = 12 mm (caged): what a query spends before "no escape found" under a 1 s limit (checks per second).

Targets (#14): certification <= planning (median) at 20 mm; the median certified time to escape under 0.03 s with
RRT; 10/10 at 17 mm within 1 s each.
"""

from __future__ import annotations

from _common import median, report, scenes

from cageplan.planning import seed_process
from cageplan.query import QuerySettings, Verdict, run_query

SEEDS = range(1, 11)
#: The certification / planning ratio at 20 mm: medians of a few hundredths of a second are noisy over 10 seeds.
RATIO_SEEDS = range(1, 41)


def split(scene, seeds=SEEDS, **settings) -> dict:
    rows = [run_query(scene, QuerySettings(seed=seed, **settings)) for seed in seeds]
    escaped = [r for r in rows if r.verdict is Verdict.ESCAPED]
    return {
        "escaped": f"{len(escaped)}/{len(rows)}",
        "within_1s": f"{sum(r.time_s <= 1.0 for r in escaped)}/{len(rows)}",
        "median_s": round(median([r.time_s for r in rows]), 4),
        "probe_median_s": round(median([r.probe_time_s for r in rows]), 4),
        "plan_median_s": round(median([r.plan_time_s for r in rows]), 4),
        "certify_median_s": round(median([r.certify_time_s for r in rows]), 4),
        "found_by": sorted({r.found_by.value for r in escaped}),
        "checks_per_s": round(sum(r.states_checked for r in rows) / max(1e-9, sum(r.time_s for r in rows))),
    }


def main() -> None:
    seed_process(1)
    figures = {}
    s20 = scenes.torus_finger(0.020, 0.006)
    split(s20, planner="RRT", probes=False)  # warm-up: imports and the shared FCL geometries of this scene
    planner_only = split(s20, RATIO_SEEDS, planner="RRT", time_limit=5.0, probes=False)
    planner_only["certify_vs_plan"] = round(planner_only["certify_median_s"] / planner_only["plan_median_s"], 2)
    figures["s20_rrt_no_probes"] = planner_only
    figures["s20_defaults"] = split(s20, time_limit=5.0)
    figures["s17_defaults"] = split(scenes.torus_finger(0.017, 0.006), time_limit=1.0)
    figures["s17_rrt_no_probes"] = split(scenes.torus_finger(0.017, 0.006), planner="RRT", time_limit=1.0, probes=False)
    figures["s12_caged_1s"] = split(scenes.torus_finger(0.012, 0.006), planner="RRT", time_limit=1.0)
    report("escape_time_torus_finger", figures)


if __name__ == "__main__":
    main()
