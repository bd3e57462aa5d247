"""Time to the first query and peak memory of a batch on a 500k-face mesh.

The batch (two separations, one trial each, a 2,000-check budget) runs as
``python -m cageplan verify`` in a subprocess. The peak RSS is the largest
sum over the process tree (main process, fork server, workers), polled
every 50 ms from /proc. ``--source DIR`` runs another checkout of cageplan
(e.g. a ``git worktree`` of an older commit) on the same mesh and config, so
"before" and "after" are measured side by side in one run:

    git worktree add /tmp/cageplan-before 6741fda
    python bench/large_mesh.py --source /tmp/cageplan-before
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, report

CONFIG = """
units: m
planner: {{name: RRT, time_limit: 5.0, checks: 2000, trials: 1, probes: false}}
objects:
  ring: {{mesh: {mesh}}}
cages:
  - name: pins
    object: ring
    object_pose: {{position: [0, 0, 0.01]}}
    environment:
      - {{name: table, primitive: {{type: box, extents: [0.6, 0.6, 0.02]}}, pose: {{position: [0, 0, -0.01]}}}}
    effectors:
      - {{name: finger, primitive: {{type: cylinder, radius: 0.004, height: 0.15}},
         pose: {{position: [0, 0, 0.075]}}, direction: [0, 0, 1]}}
      - {{name: palm, primitive: {{type: box, extents: [0.3, 0.3, 0.01]}}, pose: {{position: [0, 0, 0.155]}}}}
    separation: {{values: [0.012, 0.03]}}
"""


def make_mesh(path: Path) -> int:
    import trimesh

    # a torus (R 40 mm, r 10 mm) with 500k faces: 1000 x 250 sections
    mesh = trimesh.creation.torus(major_radius=0.04, minor_radius=0.01, major_sections=1000, minor_sections=250)
    mesh.export(path)
    return len(mesh.faces)


def tree_rss(pid: int) -> int:
    """Resident bytes of ``pid`` and every process below it."""
    parents, rss = {}, {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(entry.name)] = int(stat[1])
        rss[int(entry.name)] = int(stat[21]) * os.sysconf("SC_PAGE_SIZE")
    tree, frontier = {pid}, {pid}
    while frontier:
        frontier = {p for p, parent in parents.items() if parent in frontier} - tree
        tree |= frontier
    return sum(rss.get(p, 0) for p in tree)


def measure(source: Path, config: Path, out: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(source))
    command = [
        sys.executable,
        "-m",
        "cageplan",
        "verify",
        str(config),
        "--out",
        str(out),
        "--workers",
        "2",
        "--no-plots",
    ]
    began = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    rows = out / "queries.jsonl"
    first = None
    peak = 0
    while process.poll() is None:
        peak = max(peak, tree_rss(process.pid))
        if first is None and rows.is_file() and rows.read_text().strip():
            first = time.perf_counter() - began
        time.sleep(0.05)
    total = time.perf_counter() - began
    return {
        "exit": process.returncode,
        "first_row_s": round(first if first is not None else total, 2),
        "total_s": round(total, 2),
        "peak_rss_mb": round(peak / 2**20, 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", type=Path, default=None, help="another cageplan checkout to compare with")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        faces = make_mesh(scratch / "torus.stl")
        config = scratch / "torus.yaml"
        config.write_text(CONFIG.format(mesh="torus.stl"))
        figures = {"faces": faces, "after": measure(ROOT, config, scratch / "after")}
        if args.source is not None:
            figures["before"] = measure(args.source, config, scratch / "before")
            figures["first_row_ratio"] = round(figures["before"]["first_row_s"] / figures["after"]["first_row_s"], 2)
            figures["peak_rss_ratio"] = round(figures["before"]["peak_rss_mb"] / figures["after"]["peak_rss_mb"], 2)
    report("large_mesh", figures)


if __name__ == "__main__":
    main()
