"""Which planners find narrow-passage escapes: the measurement behind the default portfolio.

Scenes:
- cube45: a cube of edge 30 mm on a table among four pins under a palm. The
  gap between neighbouring pins is 32.4 mm (2.4 mm to spare), and the cube
  starts square to the pins, so its 42.4 mm diagonal faces the gaps: it
  must turn 45 degrees about z to pass.
  The palm is 10 mm above the cube.
- slab: the same cube under the palm with the pins removed: an easy escape
  through a thin slab of free space (the table-and-palm setting of the
  four-pin and scissors cages).
- torus: the ring under a fingertip at 1.1 x the tube diameter.
Each planner gets 3 trials of 5 s. Reports successes and median time.
"""

from __future__ import annotations

from _common import median, report, scenes

from cageplan.planning import seed_process
from cageplan.query import QuerySettings, Verdict, run_query
from cageplan.scene import Scene

SPARE = 0.0024


def main() -> None:
    seed_process(1)
    cube = scenes.cube_among_pins(SPARE)
    cases = {
        "cube45": cube,
        "slab": Scene(cube.object, cube.effectors[4:], cube.environment, 0.0),
        "torus1.1d": scenes.torus_finger(1.1 * 2 * scenes.TORUS_MINOR),
    }
    figures = {}
    for name, scene in cases.items():
        for planner in ("KPIECE1", "RRT", "RRTConnect", "BKPIECE1"):
            results = [
                run_query(scene, QuerySettings(planner=planner, time_limit=5.0, seed=s, probes=False))
                for s in (1, 2, 3)
            ]
            wins = [r for r in results if r.verdict is Verdict.ESCAPED]
            figures[f"{name}_{planner}"] = f"{len(wins)}/3, median {median([r.time_s for r in wins]):.2f} s"
    report("planner_portfolio", figures)


if __name__ == "__main__":
    main()
