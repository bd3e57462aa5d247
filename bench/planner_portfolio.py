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

import numpy as np

from _common import median, report, scenes
from cageplan.escape import seed_process
from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix
from cageplan.query import QuerySettings, Verdict, run_query
from cageplan.scene import Body, Scene

EDGE, PIN, SPARE, PALM_GAP = 0.03, 0.005, 0.0024, 0.01


def cube45() -> Scene:
    cube = Body("cube", Shape.primitive("box", extents=[EDGE] * 3), pose_matrix([0, 0, EDGE / 2]))
    a = (EDGE + SPARE + 2 * PIN) / np.sqrt(2)  # neighbouring pins' surfaces EDGE + SPARE apart
    pins = tuple(
        Body(f"pin{i}", Shape.primitive("cylinder", radius=PIN, height=0.04),
             pose_matrix([a * np.cos(i * np.pi / 2), a * np.sin(i * np.pi / 2), 0.02]))
        for i in range(4)
    )
    palm = Body("palm", Shape.primitive("box", extents=[0.2, 0.2, 0.01]), pose_matrix([0, 0, EDGE + PALM_GAP + 0.005]))
    return Scene(cube, pins + (palm,), (scenes.TABLE,), a)


def main() -> None:
    seed_process(1)
    cube = cube45()
    cases = {
        "cube45": cube,
        "slab": Scene(cube.object, cube.effectors[4:], cube.environment, 0.0),
        "torus1.1d": scenes.torus_finger(1.1 * 2 * scenes.TORUS_MINOR),
    }
    figures = {}
    for name, scene in cases.items():
        for planner in ("KPIECE1", "RRT", "RRTConnect", "BKPIECE1"):
            results = [run_query(scene, QuerySettings(planner=planner, time_limit=5.0, seed=s)) for s in (1, 2, 3)]
            wins = [r for r in results if r.verdict is Verdict.ESCAPED]
            figures[f"{name}_{planner}"] = f"{len(wins)}/3, median {median([r.time_s for r in wins]):.2f} s"
    report("planner_portfolio", figures)


if __name__ == "__main__":
    main()
