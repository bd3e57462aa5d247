"""Query throughput with --workers 2 vs --workers 1, judged against this machine's own CPU scaling.

Throughput is validity checks per wall second over a batch of fixed-budget
queries (torus under a 14 mm fingertip: no escape, so every query uses its
whole 0.5 s). The machine's scaling is a pure-Python CPU loop in 1 vs 2
processes, measured in the same run. Target: >= 1.7x.
"""

from __future__ import annotations

import multiprocessing
import time

from _common import ROOT, report

from cageplan.config import load_config
from cageplan.runner import Runner

CONFIG = ROOT / "bench" / "workers_scaling.yaml"


def spin(_):
    total = 0
    for i in range(3_000_000):
        total += i * i
    return total


def cpu_scaling() -> float:
    rates = {}
    for workers in (1, 2):
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            began = time.perf_counter()
            pool.map(spin, range(8))
            rates[workers] = 8 / (time.perf_counter() - began)
    return rates[2] / rates[1]


def batch_rate(workers: int, out) -> tuple[float, float]:
    config = load_config(CONFIG)
    began = time.perf_counter()
    _, rows = Runner(config, out / f"w{workers}", workers=workers).run()
    wall = time.perf_counter() - began
    return sum(r["states_checked"] for r in rows) / wall, len(rows) / wall


def main() -> None:
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        checks1, queries1 = batch_rate(1, Path(tmp))
        checks2, queries2 = batch_rate(2, Path(tmp))
    machine = cpu_scaling()
    report(
        "workers_scaling",
        {
            "checks_per_s_w1": round(checks1),
            "checks_per_s_w2": round(checks2),
            "checks_ratio": round(checks2 / checks1, 3),
            "queries_ratio": round(queries2 / queries1, 3),
            "machine_cpu_ratio": round(machine, 3),
            "ratio_vs_machine": round(checks2 / checks1 / machine, 3),
        },
    )


if __name__ == "__main__":
    main()
