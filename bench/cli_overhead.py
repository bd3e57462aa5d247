"""`cageplan --help` wall time (target < 1 s) and peak RSS of the quickstart batch."""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time

from _common import ROOT, median, report


def main() -> None:
    times = []
    for _ in range(5):
        began = time.perf_counter()
        subprocess.run([sys.executable, "-m", "cageplan", "--help"], check=True, capture_output=True, cwd=ROOT)
        times.append(time.perf_counter() - began)
    with tempfile.TemporaryDirectory() as out:
        began = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "cageplan", "verify", "examples/quickstart.yaml", "--out", out],
            check=True,
            capture_output=True,
            cwd=ROOT,
        )
        wall = time.perf_counter() - began
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    report(
        "cli_overhead",
        {
            "help_median_s": round(median(times), 3),
            "quickstart_wall_s": round(wall, 2),
            "peak_rss_mib": round(peak_kib / 1024, 1),
        },
    )


if __name__ == "__main__":
    main()
