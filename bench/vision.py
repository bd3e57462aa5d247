"""From pictures to grasps, measured: the issue's table on generated image sets with ground truth.

Sets (``tests/data/vision_sets.py``, fixed seeds, ``--count`` pictures each, 100 by default):

- handle pair, plain handles, camera straight down 0.2-1.0 m above the table;
- handle pair, decorated handles (2-4 random colours in stripes, speckled), camera tilted up to 15 degrees;
- orientation by the paper's vote, among the pictures whose handle pair was found (both sets);
- stereo distance 0.2-1.0 m on rectified pairs (60 mm baseline): the handle centres' disparities and SIFT
  matches along the epipolar lines;
- hex nut and piston: resting pose, position and yaw from one picture, and the pins of the best four-pin
  placement (opening 0.9 of the largest caging opening of the detected pose) checked against the true
  workpiece. Placements whose margin is below the outline deviation of the fit (at least a pixel) are
  dropped (``cageplan.vision.four_pin``); a picture left without one counts under ``no_placement``.
  ``turned_by_shading`` counts the pictures whose end-for-end choice the shading reversed.

A handle pair is found when both detected centres lie inside distinct true handle holes with a 4 mm finger's
clearance; the orientation is correct within 15 degrees of the true perpendicular of the handle line towards
the blades. Yaw errors are modulo the footprint's symmetry (none for a standing piston). Times are medians of
this run on this machine. Run: ``python bench/vision.py [--count N] [--sets a,b,...]``.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
from _common import median, report

SETS = ("handles", "decorated", "stereo", "hex_nut", "piston")


def scissors_rates(samples) -> dict:
    from data.vision_sets import handles_found

    from cageplan.errors import GeometryError
    from cageplan.vision.scissors import locate_scissors

    found = correct = located = 0
    angles, render_s, locate_s, failures = [], [], [], {}
    count = 0
    for sample in samples:
        count += 1
        render_s.append(sample.render_s)
        began = time.perf_counter()
        try:
            view = locate_scissors(sample.image, sample.camera, 0.0, sample.thickness)
        except GeometryError as exc:
            reason = str(exc).split(":")[0].split("(")[0].strip()
            failures[reason] = failures.get(reason, 0) + 1
            continue
        finally:
            locate_s.append(time.perf_counter() - began)
        located += 1
        if not handles_found(sample, view.handles):
            failures["wrong handle pair"] = failures.get("wrong handle pair", 0) + 1
            continue
        found += 1
        if view.direction is not None:
            angle = float(np.degrees(np.arccos(np.clip(view.direction @ sample.blades, -1.0, 1.0))))
            angles.append(angle)
            correct += angle < 15.0
    return {
        "pictures": count,
        "located": located,
        "handle_pair_found": found,
        "found_pct": 100.0 * found / count,
        "orientation_correct": correct,
        "orientation_pct": 100.0 * correct / max(found, 1),
        "orientation_error_deg_median": median(angles),
        "failures": failures,
        "render_s_median": median(render_s),
        "locate_s_median": median(locate_s),
    }


def stereo_rates(samples) -> dict:
    from cageplan.errors import GeometryError
    from cageplan.geometry.transforms import pose_matrix
    from cageplan.vision.scissors import locate_scissors
    from cageplan.vision.stereo import feature_stereo, handle_stereo

    rows, count, failed = [], 0, 0
    for sample in samples:
        count += 1
        right_camera = sample.camera.with_pose(sample.camera.pose @ pose_matrix([sample.baseline, 0.0, 0.0]))
        try:
            left = locate_scissors(sample.image, sample.camera, 0.0, sample.thickness)
            right = locate_scissors(sample.right, right_camera, 0.0, sample.thickness)
            handles = handle_stereo(left.handles_image, right.handles_image, sample.camera.matrix, sample.baseline)
            sift = feature_stereo(
                sample.image, sample.right, left.mask.mask, right.mask.mask, sample.camera.matrix, sample.baseline
            )
        except GeometryError:
            failed += 1
            continue
        rows.append((sample.distance, handles.distance / sample.distance - 1.0, sift.distance / sample.distance - 1.0))
    rows = np.array(rows).reshape(-1, 3)
    bins = {}
    for low in (0.2, 0.4, 0.6, 0.8):
        inside = (rows[:, 0] >= low) & (rows[:, 0] < low + 0.2)
        if inside.any():
            bins[f"{int(1000 * low)}-{int(1000 * low + 200)} mm"] = {
                "pairs": int(inside.sum()),
                "handles_mean_abs_pct": float(100 * np.abs(rows[inside, 1]).mean()),
                "sift_mean_abs_pct": float(100 * np.abs(rows[inside, 2]).mean()),
            }
    return {
        "pairs": count,
        "measured": len(rows),
        "failed": failed,
        "distance_range_m": [float(rows[:, 0].min()), float(rows[:, 0].max())] if len(rows) else None,
        "handles_mean_abs_pct": float(100 * np.abs(rows[:, 1]).mean()),
        "handles_std_pct": float(100 * rows[:, 1].std()),
        "handles_max_abs_pct": float(100 * np.abs(rows[:, 1]).max()),
        "sift_mean_abs_pct": float(100 * np.abs(rows[:, 2]).mean()),
        "sift_std_pct": float(100 * rows[:, 2].std()),
        "sift_max_abs_pct": float(100 * np.abs(rows[:, 2]).max()),
        "by_distance": bins,
    }


def workpiece_rates(name: str, samples, poses, mesh) -> dict:
    import shapely

    from cageplan.analytic.four_pin import FourPinGripper, caged_opening_max
    from cageplan.errors import GeometryError
    from cageplan.geometry.silhouette import top_view
    from cageplan.vision.four_pin import place_from_image
    from cageplan.vision.pose import estimate_pose, yaw_error

    count = within = class_ok = pins_ok = all_pins_ok = no_placement = failed = flipped = turned = 0
    positions, yaws, render_s, pose_s, footprints, required, dropped = [], [], [], [], [], [], []
    radius = 0.003
    for sample in samples:
        count += 1
        render_s.append(sample.render_s)
        truth_pose = poses[sample.pose_index]
        try:
            began = time.perf_counter()
            estimate = estimate_pose(mesh, sample.image, sample.camera, poses=poses)
            pose_s.append(time.perf_counter() - began)
        except GeometryError:
            failed += 1
            continue
        best = estimate.best
        position = float(np.hypot(best.x - sample.x, best.y - sample.y))
        yaw = yaw_error(best.yaw_deg, sample.yaw_deg, truth_pose)
        positions.append(position)
        yaws.append(yaw)
        class_ok += best.pose.index == sample.pose_index
        within += position <= 1e-3 and yaw <= 2.0
        flipped += truth_pose.symmetry == 1 and abs(yaw - 180.0) <= 2.0  # turned end for end
        turned += estimate.end_for_end is not None and estimate.end_for_end.flipped
        # where the footprint is (what the pins depend on), whatever the resting pose or a flip says
        world = mesh.vertices @ sample.transform[:3, :3].T + sample.transform[:3, 3]
        seen = mesh.vertices @ estimate.transform[:3, :3].T + estimate.transform[:3, 3]
        centre = 0.5 * (world[:, :2].min(axis=0) + world[:, :2].max(axis=0))
        seen_centre = 0.5 * (seen[:, :2].min(axis=0) + seen[:, :2].max(axis=0))
        footprints.append(float(np.linalg.norm(centre - seen_centre)))
        opening = 0.9 * caged_opening_max(best.pose.width, radius)
        gripper = FourPinGripper(radius, opening, opening)
        result = place_from_image(mesh, sample.image, sample.camera, gripper, poses=poses, estimate=estimate)
        required.append(result.required_margin)
        dropped.append(result.dropped)
        if not result.placements:
            no_placement += 1
            continue
        truth = top_view(world, mesh.faces)

        def outside(placed) -> bool:
            return min(truth.distance(shapely.Point(p)) for p in placed.pins) > radius

        pins_ok += outside(result.placements[0])
        all_pins_ok += all(outside(p) for p in result.placements)
    positions, yaws = np.array(positions), np.array(yaws)
    placed = max(count - failed - no_placement, 1)
    return {
        "pictures": count,
        "refused": failed,
        "resting_pose_correct_pct": 100.0 * class_ok / count,
        "within_1mm_2deg_pct": 100.0 * within / count,
        "position_error_mm_median": float(1e3 * np.median(positions)),
        "position_error_mm_p95": float(1e3 * np.percentile(positions, 95)),
        "position_error_mm_max": float(1e3 * positions.max()),
        "yaw_error_deg_median": float(np.median(yaws)),
        "yaw_error_deg_p95": float(np.percentile(yaws, 95)),
        "yaw_error_deg_max": float(yaws.max()),
        "flipped_end_for_end": flipped,
        "turned_by_shading": turned,
        "footprint_box_centre_error_mm_p95": float(1e3 * np.percentile(footprints, 95)),
        "best_pins_outside_pct": 100.0 * pins_ok / placed,
        "all_ranked_pins_outside_pct": 100.0 * all_pins_ok / placed,
        "no_placement": no_placement,
        "no_placement_note": "no caging placement with a margin the picture supports (outline deviation, >= 1 px)",
        "required_margin_mm_median": float(1e3 * np.median(required)) if required else None,
        "required_margin_mm_max": float(1e3 * np.max(required)) if required else None,
        "dropped_placements_median": median(dropped),
        "render_s_median": median(render_s),
        "pose_s_median": median(pose_s),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=100, help="pictures (or stereo pairs) per set")
    parser.add_argument("--sets", default=",".join(SETS), help=f"comma-separated subset of {','.join(SETS)}")
    args = parser.parse_args()
    warnings.simplefilter("ignore", RuntimeWarning)
    from data.vision_sets import scissors_set, workpiece, workpiece_set

    chosen = args.sets.split(",")
    figures, began = {}, time.perf_counter()
    if "handles" in chosen:
        figures["handles"] = scissors_rates(scissors_set(args.count, seed=101))
        print("handles", figures["handles"], flush=True)
    if "decorated" in chosen:
        figures["decorated"] = scissors_rates(scissors_set(args.count, seed=202, decorated=True, tilt_deg=15.0))
        print("decorated", figures["decorated"], flush=True)
    if "stereo" in chosen:
        figures["stereo"] = stereo_rates(scissors_set(args.count, seed=303, stereo=True, samples=1))
        print("stereo", figures["stereo"], flush=True)
    for name, width in (("hex_nut", 640), ("piston", 320)):
        if name in chosen:
            mesh, poses = workpiece(name)
            figures[name] = workpiece_rates(name, workpiece_set(name, args.count, seed=404, width=width), poses, mesh)
            figures[name]["width_px"] = width
            print(name, figures[name], flush=True)
    figures["total_s"] = round(time.perf_counter() - began, 1)
    lines = ["| task | paper | target | measured |", "|---|---|---|---|"]
    if "handles" in figures:
        h = figures["handles"]
        lines.append(
            f"| handle pair found, simple handles, top-down | > 90 % | >= 98 % | {h['found_pct']:.0f} % "
            f"({h['handle_pair_found']}/{h['pictures']}) |"
        )
    if "decorated" in figures:
        d = figures["decorated"]
        lines.append(
            f"| handle pair found, decorated handles | 33 % | >= 80 % | {d['found_pct']:.0f} % "
            f"({d['handle_pair_found']}/{d['pictures']}) |"
        )
    if "handles" in figures and "decorated" in figures:
        h, d = figures["handles"], figures["decorated"]
        ok, of = h["orientation_correct"] + d["orientation_correct"], h["handle_pair_found"] + d["handle_pair_found"]
        lines.append(
            f"| orientation correct when the handles are found | > 90 % | >= 98 % | {100 * ok / max(of, 1):.0f} % "
            f"({ok}/{of}) |"
        )
    if "stereo" in figures:
        s = figures["stereo"]
        lines.append(
            f"| stereo distance error, 200-1000 mm | 4 +- 2 % | <= 2 % mean | handles {s['handles_mean_abs_pct']:.2f} "
            f"+- {s['handles_std_pct']:.2f} %, SIFT {s['sift_mean_abs_pct']:.2f} +- {s['sift_std_pct']:.2f} % "
            f"({s['measured']}/{s['pairs']} pairs) |"
        )
    for name in ("hex_nut", "piston"):
        if name in figures:
            w = figures[name]
            lines.append(
                f"| {name} pose from one image | (qualitative) | <= 1 mm and <= 2 deg in >= 95 % | "
                f"{w['within_1mm_2deg_pct']:.0f} % (position p95 {w['position_error_mm_p95']:.2f} mm, yaw p95 "
                f"{w['yaw_error_deg_p95']:.2f} deg; resting pose right {w['resting_pose_correct_pct']:.0f} %; "
                f"{w['flipped_end_for_end']} turned end for end, {w['turned_by_shading']} set right by shading) |"
            )
            lines.append(
                f"| {name} pins outside the object | | 100 % | best placement {w['best_pins_outside_pct']:.0f} %, "
                f"every ranked placement {w['all_ranked_pins_outside_pct']:.0f} % ({w['no_placement']} pictures "
                f"without a caging placement; margin kept >= {w['required_margin_mm_median'] or np.nan:.2f} mm, "
                "median) |"
            )
    print("\n".join(lines))
    report("vision", figures)


if __name__ == "__main__":
    main()
