"""How the thin-slab puzzle catalogue (cageplan.planar.puzzles.TURNING_PUZZLES) was chosen.

For each plate outline (T, L, H, U, cross), every set of three disc rays
among directions 30 degrees apart (``THIN_SLAB_RAY_STEP``) and every disc radius of RADII is judged by
the exact planar oracle at a 1 degree yaw step:

- caged at s = 2.5 mm (the lenient search finds no escape);
- a finite escape threshold in [2.5, 40] mm;
- at threshold + 2 mm, no escape while turning at most 45 degrees (lenient, yaw window 45).

It prints one JSON line per puzzle that passes: ``python bench/thin_slab_search.py [SHAPE]``.
"""

import itertools
import json
import math
import os
import sys

from cageplan.planar.free_space import PlanarVerdict, escape_threshold, planar_escape
from cageplan.planar.puzzles import OUTLINES, SlabPuzzle, touching_offsets

RADII = (0.015, 0.020, 0.025, 0.030)
STEP = math.radians(1.0)
#: Caged at least this far beyond contact (metres), so that "no escape 2 mm below the threshold" can be tested.
LOWEST = 0.0025


def judge(name, outline, radius, angles):
    offsets = touching_offsets(outline, angles, radius)
    puzzle = SlabPuzzle(name, outline, radius, angles, offsets)
    start = (0.0, 0.0, 0.0)
    if planar_escape(outline, start, puzzle.discs_at(LOWEST), yaw_step=STEP).lenient.verdict is not PlanarVerdict.CAGED:
        return None
    try:
        threshold = escape_threshold(outline, start, puzzle.discs_at, LOWEST, 0.04, tol=2e-4, yaw_step=STEP)
    except Exception:  # no escape within 40 mm: not a puzzle of this kind
        return None
    windowed = planar_escape(
        outline, start, puzzle.discs_at(threshold.upper + 2e-3), yaw_step=STEP, yaw_window=math.radians(45)
    )
    if windowed.lenient.verdict is not PlanarVerdict.CAGED:
        return None
    return {"shape": name, "radius": radius, "angles_deg": [round(math.degrees(a)) for a in angles],
            "threshold_mm": [round(threshold.lower * 1e3, 2), round(threshold.upper * 1e3, 2)]}


def main(shapes) -> None:
    step = int(os.environ.get("THIN_SLAB_RAY_STEP", "30"))
    directions = [math.radians(d) for d in range(0, 360, step)]
    for name in shapes:
        outline = OUTLINES[name]()
        for angles in itertools.combinations(directions, 3):
            for radius in RADII:
                found = judge(name, outline, radius, angles)
                if found is not None:
                    print(json.dumps(found), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:] or sorted(OUTLINES))
