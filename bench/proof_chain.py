"""Proof chains (issue #15, "reuse cells between neighbouring separations"): the time of a chain's proofs against
fresh proofs of the same separations, measured interleaved in one run.

Each row proves a sweep of separations upwards twice: once fresh (``prove_cage`` per separation) and once with a
``ProofChain``, which reseats the previous separation's tree (its splits, depth targets and neighbour lists) in
the next scene and classifies every cell again. The two runs of a separation follow each other, so the machine's
load hits both alike. Reported per row: the outcomes (they must agree), cells, and the ratio of the chain's total
time to the fresh total, over the separations after the first (the first has nothing to take over).

Run: ``python bench/proof_chain.py`` (about 2 minutes of one core).

Measured in one run (2 cores shared with two other jobs, load average about 3):

| row | separations (x threshold) | chain / fresh time, after the first | outcomes |
|---|---|---|---|
| torus under a fingertip, palm 80 mm | 0.25, 0.375, 0.5, 0.625 | 0.49 (7.9 s against 16.2 s) | all proven, both |
| torus, palm 20 mm | 0.25, 0.5, 0.75, 0.875, 0.9375 | 1.55 (21.5 s against 13.9 s) | all proven, both |
| sphere among four pins | 0.8, 0.85, 0.9, 0.95, 0.97, 0.98, 0.99 | 0.92 (4.1 s against 4.5 s) | all proven, both |

Where the next separation needs the cells of the last one (the torus from 0.375 to 0.625, 47k cells each) the
chain takes half the time: the neighbour lists, 56 % of a fresh proof, are kept. Where the tree must grow (the
sphere near its threshold) it gains little. On the low palm at 0.9375 the reseated tree did not prove the cage
(its splits were chosen for 0.875) and a fresh tree did, after it: 16.6 s against 8.95 s fresh. Before that
fallback the chain ran out of 120 s there at 811k cells.
"""

from __future__ import annotations

import argparse
import sys
import time

from _common import report, scenes

from cageplan.proof import ProofChain, ProofSettings, prove_cage

ROWS = {
    "torus": (2 * scenes.TORUS_MINOR, scenes.torus_finger, (0.25, 0.375, 0.5, 0.625)),
    "torus-low": (
        2 * scenes.TORUS_MINOR,
        lambda tip: scenes.torus_finger(tip, palm_height=0.02),
        (0.25, 0.5, 0.75, 0.875, 0.9375),
    ),
    "sphere": (scenes.SPHERE_PIN_THRESHOLD, scenes.sphere_four_pins, (0.8, 0.85, 0.9, 0.95, 0.97, 0.98, 0.99)),
}


def run_row(name: str, budget_s: float) -> dict:
    threshold, scene_at, fractions = ROWS[name]
    settings = ProofSettings(budget_s=budget_s)
    chain = ProofChain(settings)
    fresh_times, chain_times, agree, cells = [], [], True, []
    for fraction in fractions:
        scene = scene_at(fraction * threshold)
        began = time.perf_counter()
        fresh = prove_cage(scene, settings)
        fresh_times.append(time.perf_counter() - began)
        began = time.perf_counter()
        reused = chain.prove(scene)
        chain_times.append(time.perf_counter() - began)
        agree &= fresh.outcome is reused.outcome
        cells.append((fresh.cells, reused.cells, reused.reused_cells))
        print(
            f"  {name} at {fraction:.4g}: fresh {fresh.outcome.value} {fresh.cells} cells {fresh_times[-1]:.2f} s; "
            f"chain {reused.outcome.value} {reused.cells} cells ({reused.reused_cells} reused) {chain_times[-1]:.2f} s",
            file=sys.stderr,
        )
    return {
        "row": name,
        "fractions": list(fractions),
        "outcomes_agree": agree,
        "fresh_s_after_first": round(sum(fresh_times[1:]), 3),
        "chain_s_after_first": round(sum(chain_times[1:]), 3),
        "chain_over_fresh": round(sum(chain_times[1:]) / sum(fresh_times[1:]), 3),
        "cells_fresh_chain_reused": cells,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", nargs="+", default=list(ROWS), choices=list(ROWS))
    parser.add_argument("--budget", type=float, default=120.0, help="seconds per proof")
    args = parser.parse_args(argv)
    for name in args.rows:
        report("proof_chain", run_row(name, args.budget))
    return 0


if __name__ == "__main__":
    sys.exit(main())
