"""Thin slabs: cageplan's certified escape_min against the exact planar oracle on 10 plate puzzles.

Each puzzle (cageplan.planar.puzzles.TURNING_PUZZLES: seven T, U and L plates
whose escape needs a turn of more than 45 degrees, then PLAIN_PUZZLES: two H
and a cross; all 4 mm thick under a lid with 0.5 mm of room, among three
discs) is judged twice:

- the planar oracle brackets the threshold separation at a fine yaw step
  (its grid error is the bracket's width);
- ``cageplan verify`` bisects the separation with the default portfolio and
  budget (three trials per separation, 1 s each, probes on).

Target: ``escape_min`` within 1 mm of the oracle's threshold in at least 9 of
the 10 puzzles (``escape_min - upper <= 1 mm``; a certified escape below
``lower`` would be a soundness bug and is counted apart). Also measured: the
time to a certified escape 2 mm above the threshold (default settings, one
query per seed) and the slab detection's cost per query.

``python bench/thin_slab.py [COUNT]``
"""

import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

from _common import report

import cageplan
from cageplan.api import default_settings, escape
from cageplan.planar.free_space import escape_threshold
from cageplan.planar.puzzles import PLAIN_PUZZLES, TURNING_PUZZLES, puzzle_config

YAW_STEP = math.radians(0.2)
SEEDS = (1, 2, 3)


def judge(spec, folder: Path) -> dict:
    puzzle = spec.puzzle()
    began = time.perf_counter()
    threshold = escape_threshold(
        puzzle.polygon, (0.0, 0.0, puzzle.yaw), puzzle.discs_at, 0.0025, 0.04, tol=1e-4, yaw_step=YAW_STEP
    )
    oracle_s = time.perf_counter() - began
    mesh_file = folder / f"{puzzle.name}.stl"
    puzzle.mesh().export(mesh_file)
    separation = {"start": 0.0005, "stop": round(threshold.upper + 0.006, 6), "step": 0.0005}
    config = puzzle_config(puzzle, mesh_file, separation)
    config["cages"][0].update(search="bisect", tolerance=0.00025)
    loaded = cageplan.load_config(config, base_dir=folder)
    batch = cageplan.verify(loaded, out=folder / puzzle.name, workers=2)
    summary = batch.summary(puzzle.name)
    family = loaded.cages[0].family
    times = []
    for seed in SEEDS:
        result = escape(family.scene(threshold.upper + 0.002), default_settings(seed=seed))
        times.append(result.time_s if result.verdict is cageplan.Verdict.ESCAPED else float("inf"))
    slabs = [row.slab for row in batch.rows if row.slab is not None]
    return {
        "puzzle": puzzle.name,
        "oracle_mm": [round(threshold.lower * 1e3, 3), round(threshold.upper * 1e3, 3)],
        "oracle_s": round(oracle_s, 1),
        "escape_min_mm": None if summary.escape_min is None else round(summary.escape_min * 1e3, 3),
        "caged_max_mm": None if summary.caged_max is None else round(summary.caged_max * 1e3, 3),
        "within_1mm": summary.escape_min is not None and summary.escape_min - threshold.upper <= 0.001,
        "below_oracle": summary.escape_min is not None and summary.escape_min < threshold.lower,
        "escape_s_at_plus_2mm": times,
        "found_by": sorted({row.found_by for row in batch.rows if row.found_by}),
        "slab_checks_per_query": statistics.mean(s["checks"] for s in slabs) if slabs else None,
        "slab_s_per_query": round(statistics.mean(s["time_s"] for s in slabs), 5) if slabs else None,
        "queries": summary.queries,
    }


def main(count: int) -> None:
    with tempfile.TemporaryDirectory(prefix="thin-slab-") as scratch:
        rows = [judge(spec, Path(scratch)) for spec in (TURNING_PUZZLES + PLAIN_PUZZLES)[:count]]
    for row in rows:
        sys.stderr.write(f"{row}\n")
    finite = [t for row in rows for t in row["escape_s_at_plus_2mm"] if t != float("inf")]
    report(
        "thin_slab",
        {
            "puzzles": len(rows),
            "within_1mm": sum(row["within_1mm"] for row in rows),
            "target_within_1mm": 9,
            "escapes_below_the_oracle": sum(row["below_oracle"] for row in rows),
            "escape_at_plus_2mm_found": f"{len(finite)}/{len(rows) * len(SEEDS)}",
            "escape_at_plus_2mm_median_s": round(statistics.median(finite), 3) if finite else None,
            "slab_s_per_query_mean": round(statistics.mean(r["slab_s_per_query"] for r in rows), 5),
            "rows": rows,
        },
    )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10)
