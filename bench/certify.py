"""Isotropic against directional conservative advancement on sliding cases, side by side in one run.

Cases:

- a block sliding 0.5 mm above the table (158 mm, no effectors);
- the torus (R 40, r 8 mm) sliding out under a fingertip (finger r 6 mm) at s = 20 and 17 mm;
- the real scissors scan resting on the table, slid out of its ring cage under the fingers
  (examples/scissors.yaml, its widest separation);
- RRT's own escape paths in the torus scene at s = 20 mm (10 seeds, as planned and after shortcuts).

For each: steps (states measured), distance queries and time, and the ratios isotropic / directional.
"""

from __future__ import annotations

import time

import numpy as np
from _common import ROOT, median, report, scenes

from cageplan.certify import certify_path
from cageplan.config import load_config
from cageplan.planning import EscapeProblem, plan_escape, seed_process
from cageplan.query import QuerySettings, resolve_tolerances
from cageplan.scene import Body, Scene
from cageplan.shortcut import shortcut_path
from cageplan.world import CollisionWorld

IDENTITY = [1.0, 0.0, 0.0, 0.0]


def both(world: CollisionWorld, path: np.ndarray, floor: float) -> dict:
    radius = world.scene.object_radius
    figures = {}
    for name, separations in (("isotropic", None), ("directional", world.separations())):
        began = time.perf_counter()
        certificate = certify_path(path, world.clearance, radius, floor, 500_000, separations)
        elapsed = time.perf_counter() - began
        queries = certificate.queries if separations is not None else certificate.steps * world.pair_count
        figures[name] = (certificate.certified, certificate.steps, queries, elapsed)
    return figures


def slide_cases():
    from cageplan.geometry.shapes import Shape

    block = Body("block", Shape.primitive("box", extents=[0.04, 0.02, 0.01]), np.eye(4))
    yield "block_0.5mm_above_table", Scene(block, (), (scenes.TABLE,), 0.0), [0.0, 0.0, 0.0055], [0.15, 0.05, 0.0]
    for tip in (0.020, 0.017):
        scene = scenes.torus_finger(tip, 0.006)
        yield f"torus_under_fingertip_{tip * 1000:.0f}mm", scene, None, [0.12, 0.0, 0.0]
    config = load_config(ROOT / "examples" / "scissors.yaml")
    cage = next(c for c in config.cages if c.name == "ycb-scan-2-fingers")
    scene = cage.family.scene(0.018)  # its widest separation: the handles slide out under the fingertips
    yield f"scissors_scan_{cage.name}", scene, None, [0.0, -0.25, 0.0]


def main() -> None:
    seed_process(1)
    figures = {}
    for name, scene, start, shift in slide_cases():
        tolerances = resolve_tolerances(scene, QuerySettings())
        world = CollisionWorld(scene, contact=tolerances["contact_tolerance"], margin=tolerances["margin"])
        origin = np.asarray(start if start is not None else scene.object.pose[:3, 3], dtype=np.float64)
        if start is None:
            from cageplan.geometry.transforms import matrix_to_quat

            quat = matrix_to_quat(scene.object.pose[:3, :3])
        else:
            quat = np.array(IDENTITY)
        path = np.array([np.concatenate([origin, quat]), np.concatenate([origin + shift, quat])])
        result = both(world, path, tolerances["clearance_floor"])
        iso, dirn = result["isotropic"], result["directional"]
        figures[name] = {
            "certified": f"{iso[0]}/{dirn[0]}",
            "steps": f"{iso[1]}/{dirn[1]}",
            "queries": f"{iso[2]}/{dirn[2]}",
            "time_s": f"{iso[3]:.4f}/{dirn[3]:.4f}",
            "time_ratio": round(iso[3] / max(dirn[3], 1e-9), 1),
        }
    # RRT's own paths in the torus scene
    scene = scenes.torus_finger(0.020, 0.006)
    tolerances = resolve_tolerances(scene, QuerySettings())
    world = CollisionWorld(scene, contact=tolerances["contact_tolerance"], margin=tolerances["margin"])
    center, effector_radius = scene.effector_sphere()
    L = scene.object_radius
    goal = effector_radius + 1.1 * L
    start = np.concatenate([scene.object.pose[:3, 3], IDENTITY])
    times = {"isotropic": [], "directional": [], "directional_shortcut": []}
    for seed in range(1, 11):
        problem = EscapeProblem(world.is_free, start, L, center, goal, tolerances["resolution"])
        outcome = plan_escape(problem, "RRT", 5.0, np.random.default_rng(seed))
        planned = both(world, outcome.path, tolerances["clearance_floor"])
        short = shortcut_path(outcome.path, world.is_free, L, tolerances["resolution"], center, goal)
        shortened = both(world, short.path, tolerances["clearance_floor"])
        times["isotropic"].append(planned["isotropic"][3])
        times["directional"].append(planned["directional"][3])
        times["directional_shortcut"].append(shortened["directional"][3])
    figures["torus_rrt_paths_median_s"] = {k: round(median(v), 4) for k, v in times.items()}
    figures["torus_rrt_paths_ratio"] = round(median(times["isotropic"]) / median(times["directional_shortcut"]), 1)
    report("certify_isotropic_vs_directional", figures)


if __name__ == "__main__":
    main()
