"""cageplan from Python: a scene, one certified query, a separation search and a plot.

A sphere (r 10 mm) among four pins (r 5 mm) between a table and a lid escapes once the gap between two
neighbouring pins, 2 s / sqrt(2) - 2 r_pin, exceeds its diameter: for s > 21.21 mm.
"""

import sys

import cageplan

pin = {"primitive": {"type": "cylinder", "radius": 0.005, "height": 0.04}, "pose": {"position": [0, 0, 0.01]}}
slab = {"primitive": {"type": "box", "extents": [0.3, 0.3, 0.01]}}
CAGE = {
    "name": "ball-pins",
    "object": "ball",
    "object_pose": {"position": [0, 0, 0.01]},
    "environment": [{**slab, "pose": {"position": [0, 0, -0.005]}}, {**slab, "pose": {"position": [0, 0, 0.03]}}],
    "effectors": [
        {**pin, "name": f"pin{i}", "direction": d} for i, d in enumerate([[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    ],
    "separation": {"start": 0.015, "stop": 0.03, "step": 0.001},
    "search": "bisect",
    "tolerance": 0.0005,
}

if __name__ == "__main__":  # queries run in fresh processes: a script that starts them needs this guard
    import matplotlib.pyplot as plt

    config = cageplan.load_config(
        {
            "planner": {"name": "RRT", "time_limit": 2.0, "checks": 20000, "trials": 1},
            "objects": {"ball": {"primitive": {"type": "sphere", "radius": 0.01}}},
            "cages": [CAGE],
        }
    )
    print("s = 25 mm:", cageplan.escape(config.cages[0].family.scene(0.025)).verdict.value)
    summary = (batch := cageplan.verify(config, workers=2)).summary("ball-pins")
    print(f"caged up to {summary.caged_max * 1e3:.2f} mm, certified escape from {summary.escape_min * 1e3:.2f} mm")
    rows = sorted(batch.rows, key=lambda r: r.separation)
    plt.plot([r.separation * 1e3 for r in rows], [r.verdict is cageplan.Verdict.ESCAPED for r in rows], "o")
    (
        plt.xlabel("pin separation s (mm)"),
        plt.ylabel("escaped"),
        plt.savefig(sys.argv[1] if len(sys.argv) > 1 else "api.png"),
    )
