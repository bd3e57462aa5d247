"""Four-pin caging analysis on the paper's grid (50 roll x 50 pitch x 20 yaw x 20 offsets) vs its reported times.

The paper: 59.05 s for a nut (24 hull vertices), 391.86 s for a piston (594) on a 2.27 GHz PC.
Targets here: under 0.6 s and under 4 s. Different machine (this one: see "machine"), so the
ratio is indicative only. Our piston's hull has more vertices than the paper's (see hull_vertices).
"""

from __future__ import annotations

import time

import numpy as np
import trimesh
from _common import ROOT, median, report

from cageplan.analytic.four_pin import FourPinGripper, cage_table
from cageplan.geometry.projection import projection_grid
from cageplan.report.four_pin import placement_offsets

CASES = {"hex_nut": (0.030, 59.05), "piston": (0.12, 391.86)}


def main() -> None:
    figures = {}
    angles = np.linspace(-30, 30, 50)
    yaws = np.linspace(0, 180, 20, endpoint=False)
    for name, (opening, paper_s) in CASES.items():
        mesh = trimesh.load(ROOT / "objects" / f"{name}.stl")
        gripper = FourPinGripper(0.003, opening, opening)
        offsets = placement_offsets(gripper, 20)
        times = []
        for _ in range(3):
            began = time.perf_counter()
            grid = projection_grid(mesh.vertices, angles, angles)
            table = cage_table(grid, gripper, yaws, offsets)
            times.append(time.perf_counter() - began)
        seconds = median(times)
        figures[name] = {
            "hull_vertices": len(mesh.convex_hull.vertices),
            "cells": int(table.size),
            "median_s": round(seconds, 3),
            "paper_s": paper_s,
            "speedup_vs_paper": round(paper_s / seconds, 1),
        }
    report("four_pin_grid", figures)


if __name__ == "__main__":
    main()
