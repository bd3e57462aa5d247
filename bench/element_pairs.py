"""Algorithm 1 (antipodal element pairs) on a 162-vertex hull vs the paper's 0.02 s (C++).

Objects: the rock (objects/rock.stl, 642 vertices, 162 on the hull) and a
random 162-point convex polytope. Reports the median of 20 runs.
"""

from __future__ import annotations

import time
from collections import Counter

import numpy as np
import trimesh
from _common import ROOT, median, report

from cageplan.geometry.hull import element_pairs


def timed(points, runs=20):
    element_pairs(points)
    times = []
    for _ in range(runs):
        began = time.perf_counter()
        pairs = element_pairs(points)
        times.append(time.perf_counter() - began)
    return median(times), Counter(p.kind for p in pairs)


def main() -> None:
    rock = trimesh.load(ROOT / "objects" / "rock.stl")
    rng = np.random.default_rng(0)
    sphere = rng.normal(size=(162, 3))
    sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
    figures = {}
    for name, points in (("rock", rock.vertices), ("random162", sphere * [1.3, 1.0, 0.7])):
        hull_vertices = len(trimesh.convex.convex_hull(points).vertices)
        seconds, counts = timed(points)
        figures[name] = {
            "hull_vertices": hull_vertices,
            "median_s": round(seconds, 4),
            "ratio_vs_paper": round(0.02 / seconds, 2),
            **counts,
        }
    report("element_pairs", figures)


if __name__ == "__main__":
    main()
