"""Escape probes against the planners on the tetrahedron's edge-edge cage (150 mm half-cylinders).

Lifting edge 1 over its trough's rim and sliding out along edge 2 frees the
object once ``s > contact + R`` (95.7 mm). At 100 mm that escape is a
narrow passage: the lift must land in a window about 4 mm tall. The figures:

- at 100 mm, how many of 3 seeds each planner escapes in 5 s, and whether the probes escape, with their time;
- on the caged side (80 mm), what the probes cost, as a ratio to RRT's planning time under the example's
  budget (20000 checks) in the same query;
- the cube that must turn 45 degrees between pins (``bench/planner_portfolio.py``'s cube45, which no
  planner solved in 3 x 5 s): whether the turn probes escape, and their time.
"""

from __future__ import annotations

from _common import ROOT, report, scenes

from cageplan.config import load_config
from cageplan.planning import seed_process
from cageplan.query import Finder, QuerySettings, Verdict, run_query


def main() -> None:
    seed_process(1)
    config = load_config(ROOT / "examples" / "curved_effectors.yaml")
    family = next(c for c in config.cages if c.name == "tetrahedron-ee-1cm").family
    narrow = family.scene(0.100)
    figures = {}
    for planner in ("RRT", "KPIECE1", "RRTConnect"):
        escaped = sum(
            run_query(narrow, QuerySettings(planner=planner, time_limit=5.0, seed=seed, probes=False)).verdict
            is Verdict.ESCAPED
            for seed in range(1, 4)
        )
        figures[f"{planner}_escaped_in_5s"] = f"{escaped}/3"
    probed = run_query(narrow, QuerySettings(planner="RRT", time_limit=5.0, seed=1, probes=True))
    figures["probes_escaped"] = probed.found_by is Finder.PROBE
    figures["probes_time_s"] = round(probed.probe_time_s, 4)
    caged = run_query(
        family.scene(0.080), QuerySettings(planner="RRT", time_limit=10.0, max_checks=20000, seed=1, probes=True)
    )
    figures["caged_probe_time_s"] = round(caged.probe_time_s, 4)
    figures["caged_plan_time_s"] = round(caged.plan_time_s, 4)
    figures["caged_probe_vs_plan"] = round(caged.probe_time_s / caged.plan_time_s, 3)
    cube = run_query(scenes.cube_among_pins(0.0024), QuerySettings(planner="RRT", time_limit=0.5, seed=1, probes=True))
    figures["cube45_probes_escaped"] = cube.found_by is Finder.PROBE
    figures["cube45_probe_time_s"] = round(cube.probe_time_s, 4)
    report("probes", figures)


if __name__ == "__main__":
    main()
