"""Proven cages (issue #15): tightness and time per separation of ``prove_cage`` on scenes of known threshold.

tightness = proven_caged_max / true threshold, where proven_caged_max is the largest separation of the row's list
that the proof proves (the separations are fractions of the threshold). Time per separation: the median and the
largest over the list; each proof gets the row's target time as its budget (``--budget-scale`` scales it).

Rows (``--rows``; the default runs the cheap ones: sphere, torus, torus-low, cube):

- sphere: a 20 mm sphere among four 5 mm pins under a palm (tests/scenes.py), threshold a* = (2R + 2r)/sqrt(2)
  = 35.36 mm; target >= 0.97 in <= 5 s.
- torus: a torus (R 40, r 8 mm) on a table, a 4 mm fingertip through its hole hanging from a palm 80 mm up,
  threshold the tube diameter 16 mm (tip height); target >= 0.75 in <= 120 s.
- torus-low: the same with the palm 20 mm up (4 mm above the ring): not a row of the issue; it measures what the
  free space's volume costs (same threshold).
- cube: a 30 mm cube among four pins under a palm 10 mm above it, separation the pins' distance from the centre;
  threshold (30 + 2 * 5) / sqrt(2) = 28.28 mm, where the gaps equal the cube's smallest width; target >= 0.8,
  <= 120 s.
- nut: examples/four_pin.yaml hex_nut-roll0, against the four-pin lemma's analytic_caged_max (a lower bound of the
  true threshold); target >= 0.8, <= 120 s.
- scissors: examples/scissors.yaml ycb-scan-1-finger (the real scan), against analytic_escape_lower (the thinnest
  handle band); target >= 0.6, <= 300 s.

Run: ``python bench/proof.py`` (about 3 minutes of one core, two of them the cube's unproven 0.994),
``python bench/proof.py --rows nut scissors`` (about 16 minutes).

Measured (2 cores shared with other jobs, load average 3.5 to 4.6 during the runs):

| row | tightness (target) | time per separation, median / max (target) | cells | memory |
|---|---|---|---|---|
| sphere | 0.99 (0.97) | 0.4 / 0.8 s (5 s) | 21857 | 4.5 MB |
| torus | 0.75 (0.75) | 4.3 / 16.7 s (120 s); axial stage | 241687 | 102.5 MB |
| torus-low | 0.938 (0.75) | 1.1 / 6.9 s (120 s); axial stage | 89951 | 19.4 MB |
| cube | 0.988 (0.8) | 0.9 / 120 s (120 s); 0.994 runs out of time | 138523 | 79.6 MB |
| nut | 0 (0.8) | 122 / 123 s (120 s); budget at 0.8, 0.9, 0.95; no group | 1621250 | 407 MB |
| nut | 0 (0.8) | 120.2 / 120.8 s (120 s); budget at 0.8, 0.9, 0.95; D6, load 2.9 to 4.7 | 647185 | 231 MB |
| scissors | 0 (0.6) | 2.4 / 2.5 s (300 s); not proven (leak) at 0.6, 0.8 | 34608 | 4.2 MB |

The nut is six-dimensional and thin everywhere. Without a symmetry group, at 0.8 the first flood (target 1.2 mm)
had split its cells to 0.55 mm boxes and 1.5 degree rotation cells, and 923k cells did not finish it. Its mesh maps
onto itself under the dihedral group D6 (12 rotations, :mod:`cageplan.proof.mesh_symmetry`; its 256-gon bore within
3.5e-5 of the radius, the inner spheres shrunk into every image by at most 0.24 um), which the second row quotients
out: the first flood still did not finish at any of the three separations (492k, 344k and 647k cells; 201, 109 and
231 MB), nor at 0.8 with ``--budget-scale 2.5`` (300 s: 1.19M cells, 184k of them visited, all mixed, 330 MB).
The fundamental domain is a twelfth of SO(3), so most rotation cells touch its boundary and their adjacency takes
the maximum over the group: a profile of 60 s at 0.8 spent 45% of the time in the rotation adjacency of the
neighbour lists (``RotationTable.adjacent``) against 13% in classifying cells, and cells were made at 4k/s against
13k/s without the group at a similar load: per cell the quotient costs about three times as much, and since
no first flood finished, with or without it, these runs do not say how many cells it saves.

The scissors' 64 inner spheres leave the handle ring open, so free cells join the start to the far region; with 256
spheres (239 kept) the leak closes, and the 1.6 mm level ran out of 120 s at 2.2M cells and 650 MB. Balls packed
densely where the scan meets the finger (a 1 to 2 mm contact packing of 512 to 4096 balls, thinned to the 821
that reach highest or lowest over 2 mm columns, plus the 56 global ones) also close the leak, but every 300 s
attempt at 0.6 then ran out in the axial stage, at the 3.3 mm or the 1.6 mm level (1.5M to 3.9M cells, up to
1.6 GB of cells), and at 900 s the 4M-cell cap stopped it in the 1.6 mm level. Why 0.6 is out of reach this way:
at a level of target T a leak may push each ball T into the table and T into the finger, and the balls cover at
best 9.4 mm of the 10.8 mm band at its thinnest, so a proof at 0.6 (tip 6.54 mm up) needs 9.4 - 6.54 > 2T, first
met at the 1.05 mm level; cells grew about tenfold per halving (13k, 1.8M, more than 4M), so that level needs well
over 10M cells (over 5 GB at 540 bytes a cell with 877 balls). At 0.8 the covered thickness would have to exceed
8.72 + 2.1 mm, more than any packing reached. The contact packing itself (a 1 mm grid near the effectors) is also
slow, and it is not part of cageplan.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

from _common import ROOT, report, scenes

sys.path.insert(0, str(Path(__file__).resolve().parent))

from cageplan.proof import ProofSettings, prove_cage  # noqa: E402
from cageplan.scene import Scene  # noqa: E402


def low_palm_torus(tip: float, palm: float = 0.02) -> Scene:
    """The torus under a fingertip with the palm only ``palm`` above the table (4 mm above the ring by default):
    the thin free space keeps the proofs fast."""
    return scenes.torus_finger(tip, palm_height=palm)


def config_family(config: str, cage: str):
    from cageplan.config import load_config

    spec = next(c for c in load_config(ROOT / "examples" / config).cages if c.name == cage)
    return spec.family


def rows() -> dict:
    """Each row: (threshold, scene of a separation, fractions of the threshold, target tightness, target seconds)."""
    cube_threshold = (scenes.CUBE_EDGE + 2 * scenes.PIN_RADIUS) / 2**0.5

    def cube(separation: float) -> Scene:
        return scenes.cube_among_pins(separation * 2**0.5 - scenes.CUBE_EDGE - 2 * scenes.PIN_RADIUS)

    def nut():
        family = config_family("four_pin.yaml", "hex_nut-roll0")
        return family.analytic["analytic_caged_max"], family.scene

    def scissors():
        family = config_family("scissors.yaml", "ycb-scan-1-finger")
        return family.analytic["analytic_escape_lower"], family.scene

    return {
        "sphere": (lambda: (scenes.SPHERE_PIN_THRESHOLD, scenes.sphere_four_pins), (0.95, 0.97, 0.98, 0.99), 0.97, 5),
        "torus": (lambda: (2 * scenes.TORUS_MINOR, scenes.torus_finger), (0.25, 0.5, 0.75), 0.75, 120),
        "torus-low": (lambda: (2 * scenes.TORUS_MINOR, low_palm_torus), (0.25, 0.5, 0.75, 0.875, 0.9375), 0.75, 120),
        "cube": (lambda: (cube_threshold, cube), (0.925, 0.975, 0.9875, 0.99375), 0.8, 120),
        "nut": (nut, (0.8, 0.9, 0.95), 0.8, 120),
        "scissors": (scissors, (0.6, 0.8), 0.6, 300),
    }


def run_row(name: str, build, fractions, target: float, seconds: float, scale: float) -> dict:
    threshold, scene_at = build()
    settings = ProofSettings(budget_s=seconds * scale)
    results = []
    loads = [os.getloadavg()[0]]
    for fraction in fractions:
        began = time.perf_counter()
        result = prove_cage(scene_at(fraction * threshold), settings)
        results.append((fraction, result, time.perf_counter() - began))
        loads.append(os.getloadavg()[0])
        print(
            f"  {name} at {fraction:.4g} x threshold: {result.outcome.value} ({result.stage}), {result.cells} cells, "
            f"{result.passes} floods, {result.memory_bytes / 1e6:.1f} MB, slack {result.slack:.3g}, "
            f"{result.time_s:.1f} s, load {loads[-1]:.1f}",
            file=sys.stderr,
        )
    proven = [f for f, r, _ in results if r.proven]
    times = [t for _, _, t in results]
    return {
        "row": name,
        "threshold": threshold,
        "tightness": max(proven) if proven else 0.0,
        "target_tightness": target,
        "outcomes": {f"{f:.4g}": r.outcome.value for f, r, _ in results},
        "stages": {f"{f:.4g}": r.stage for f, r, _ in results},
        "times_s": {f"{f:.4g}": round(t, 1) for f, _, t in results},
        "time_median_s": round(statistics.median(times), 3),
        "time_max_s": round(max(times), 3),
        "target_time_s": seconds,
        "budget_s": seconds * scale,
        "cells_max": max(r.cells for _, r, _ in results),
        "memory_max_mb": round(max(r.memory_bytes for _, r, _ in results) / 1e6, 1),
        "slack": results[-1][1].slack,
        "rotation": results[-1][1].rotation,
        "symmetry": results[-1][1].symmetry,
        "load_average": round(max(loads), 2),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", nargs="+", default=["sphere", "torus", "torus-low", "cube"], choices=list(rows()))
    parser.add_argument("--budget-scale", type=float, default=1.0, help="multiplies every row's time budget")
    args = parser.parse_args(argv)
    table = rows()
    figures = []
    for name in args.rows:
        build, fractions, target, seconds = table[name]
        figures.append(run_row(name, build, fractions, target, seconds, args.budget_scale))
        report("proof", figures[-1])
    print("\n| row | tightness (target) | time per separation, median / max (target) | cells | memory | load |")
    print("|---|---|---|---|---|---|")
    for f in figures:
        print(
            f"| {f['row']} | {f['tightness']:.3g} ({f['target_tightness']}) | {f['time_median_s']:.1f} / "
            f"{f['time_max_s']:.1f} s ({f['target_time_s']} s) | {f['cells_max']} | {f['memory_max_mb']} MB | "
            f"{f['load_average']} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
