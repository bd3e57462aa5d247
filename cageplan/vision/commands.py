"""The vision commands: ``cageplan fourpin place MESH --image IMG --camera CAM`` and ``cageplan scissors locate``.

The argparse wiring lives in :mod:`cageplan.cli` (it must stay free of
numpy for a fast ``--help``); these functions run the commands. A picture
that shows no object, several objects or no handle pair is a configuration
error (exit code 2) that names the file, as for ``cageplan holes``.
"""

from __future__ import annotations

import csv
import json
import logging
from pathlib import Path

import numpy as np

from ..errors import ConfigError, GeometryError

log = logging.getLogger(__name__)

EXIT_OK = 0


def _command_line(problems) -> ConfigError:
    return ConfigError(problems, source="command line")


def _read_inputs(args):
    """(setup, image) of a vision command; every problem as a command-line ConfigError."""
    from .camera_file import load_camera
    from .contour import load_image

    setup = load_camera(args.camera)  # a ConfigError naming the file's bad keys
    try:
        image = load_image(args.image, colour=True)
        setup.camera.check_image(image, str(args.image))
    except GeometryError as exc:
        raise _command_line([str(exc)]) from None
    return setup, image


def _gripper(args):
    from ..analytic.four_pin import FourPinGripper

    problems = []
    for name in ("opening", "ratio", "pin_radius"):
        if getattr(args, name) <= 0:
            problems.append(f"--{name.replace('_', '-')}: must be > 0, got {getattr(args, name):g}")
    if args.scale <= 0:
        problems.append(f"--scale: must be > 0, got {args.scale:g}")
    if problems:
        raise _command_line(problems)
    gripper = FourPinGripper(args.pin_radius, args.opening, args.ratio * args.opening)
    if gripper.gap <= 0:
        least = 4 * args.pin_radius / np.hypot(1.0, args.ratio)
        raise _command_line(
            [
                f"--opening: the pins would overlap (gap between neighbouring pins {gripper.gap:g}); expected an "
                f"opening greater than {least:g} for --pin-radius {args.pin_radius:g} and --ratio {args.ratio:g}, "
                f"got {args.opening:g}"
            ]
        )
    return gripper


def run_place_from_image(args, stdout) -> int:
    """``cageplan fourpin place MESH --opening A --image IMG --camera CAM [--verify] [--out DIR]``."""
    from ..geometry.meshes import load_mesh
    from .annotate import annotate_placement
    from .four_pin import place_from_image, verify_placement, write_gripper_file

    if args.camera is None:
        raise _command_line(["--camera: required with --image (the camera YAML the picture was taken with)"])
    gripper = _gripper(args)
    try:
        mesh, _ = load_mesh(args.mesh, args.scale)
    except GeometryError as exc:
        raise _command_line([str(exc)]) from None
    setup, image = _read_inputs(args)
    try:
        result = place_from_image(
            mesh, image, setup.camera, gripper, table_z=setup.table_z, yaws=args.yaws, offsets=args.offsets
        )
    except GeometryError as exc:
        raise _command_line([f"{args.image}: {exc}"]) from None
    out = args.out or Path("results") / "fourpin" / args.mesh.stem
    out.mkdir(parents=True, exist_ok=True)
    stem = args.image.stem
    estimate, best = result.estimate, result.estimate.best
    pose = {
        "image": str(args.image),
        "camera": str(args.camera),
        "resting_pose": best.pose.index,
        "stable_poses": list(best.pose.members),
        "probability": best.pose.probability,
        "symmetry": best.pose.symmetry,
        "x": best.x,
        "y": best.y,
        "yaw_deg": best.yaw_deg,
        "table_z": estimate.table_z,
        "residual": best.residual,
        "transform": estimate.transform.tolist(),
        "alternatives": [
            {"resting_pose": f.pose.index, "residual": f.residual, "x": f.x, "y": f.y, "yaw_deg": f.yaw_deg}
            for f in estimate.fits[1:]
        ],
        "ambiguous_with": list(estimate.ambiguous),
        "pose_s": round(estimate.seconds, 3),
        "gap": gripper.gap,
        "placements": len(result.placements),
        "candidates": result.candidates,
        "required_margin": result.required_margin,
        "dropped_placements": result.dropped,
    }
    if estimate.end_for_end is not None:
        turned = estimate.end_for_end
        pose["end_for_end"] = {
            "turned_by_shading": turned.flipped,
            "silhouette_residuals": list(turned.silhouette),
            "shading_unexplained": None if turned.shading is None else list(turned.shading),
        }
    columns = ["rank", "margin", "x_object", "y_object", "yaw_object_deg", "centre_x", "centre_y", "yaw_deg"]
    columns += [f"pin{k}_{axis}" for k in range(1, 5) for axis in ("x", "y", "u", "v")]
    with open(out / f"{stem}_placements.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(columns)
        for rank, placed in enumerate(result.placements):
            p = placed.placement
            row = [rank, p.margin, p.x, p.y, p.yaw_deg, *placed.centre, placed.yaw_deg]
            for pin, pixel in zip(placed.pins, placed.pins_image):
                row += [*pin, *pixel]
            writer.writerow([f"{v:.9g}" if isinstance(v, float) else v for v in row])
    import cv2

    ideal = setup.camera.without_distortion()
    cv2.imwrite(
        str(out / f"{stem}_annotated.png"), annotate_placement(setup.camera.undistort_image(image), ideal, result)
    )
    lines = [
        f"{args.image.name}: resting pose {best.pose.index} of {len(estimate.fits)} (stable poses "
        f"{list(best.pose.members)[:6]}{' ...' if len(best.pose.members) > 6 else ''}, "
        f"p = {best.pose.probability:.3f}), "
        f"silhouette residual {100 * best.residual:.2f} % ({estimate.seconds:.2f} s)",
        f"position ({1e3 * best.x:.2f}, {1e3 * best.y:.2f}) mm, yaw {best.yaw_deg:.2f} deg"
        + (f" (modulo {best.pose.yaw_period:g})" if best.pose.symmetry > 1 else "")
        + (" (any: the footprint is round)" if best.pose.symmetry == 0 else ""),
    ]
    if estimate.ambiguous:
        lines.append(f"note: resting poses {list(estimate.ambiguous)} fit almost as well")
    if estimate.end_for_end is not None and estimate.end_for_end.shading is not None:
        turned = estimate.end_for_end
        lines.append(
            f"end for end: {'turned by' if turned.flipped else 'kept by'} the shading (unexplained variance "
            f"{100 * turned.shading[0]:.1f} % vs {100 * turned.shading[1]:.1f} % turned; silhouette residuals "
            f"{100 * turned.silhouette[0]:.2f} % vs {100 * turned.silhouette[1]:.2f} %)"
        )
    if result.dropped:
        lines.append(
            f"{result.dropped} caging placements dropped: margin below {1e3 * result.required_margin:.3f} mm, "
            "the outline deviation between the picture and the fitted pose (at least a pixel)"
        )
    if result.placements:
        top = result.placements[0]
        lines.append(
            f"{len(result.placements)} caging placements of {result.candidates}; best margin "
            f"{1e3 * top.placement.margin:.3f} mm: gripper at ({1e3 * top.centre[0]:.2f}, "
            f"{1e3 * top.centre[1]:.2f}) mm, "
            f"yaw {top.yaw_deg:.1f} deg"
        )
        lines.append(
            "pins (mm): " + ", ".join(f"{k + 1}: ({1e3 * x:.2f}, {1e3 * y:.2f})" for k, (x, y) in enumerate(top.pins))
        )
    else:
        lines.append(
            f"no caging placement among {result.candidates} (gap g = {gripper.gap:.4g}) with a margin of at least "
            f"{1e3 * result.required_margin:.3f} mm"
        )
    if args.verify and result.placements:
        gripper_file = write_gripper_file(out / f"{stem}_gripper.yaml", gripper)
        check = verify_placement(
            mesh, estimate, result.placements[0], gripper, gripper_file, checks=args.checks, seed=args.seed
        )
        verdict = check.result.verdict.value
        pose["verify"] = {
            "opening": check.opening,
            "verdict": verdict,
            "found_by": check.result.found_by.value if check.result.found_by else None,
            "states_checked": check.result.states_checked,
            "checks_budget": args.checks,
            "time_s": round(check.result.time_s, 3),
            "analytic_caged_max": check.analytic_caged_max,
        }
        bound = f", analytic_caged_max {check.analytic_caged_max:.5g}" if check.analytic_caged_max else ""
        lines.append(
            f"3D check at opening {check.opening:g}: {verdict} ({check.result.states_checked} states checked of "
            f"{args.checks}{bound})"
        )
    (out / f"{stem}_pose.json").write_text(json.dumps(pose, indent=2) + "\n")
    lines.append(f"written: {out}/{stem}_pose.json, {stem}_placements.csv, {stem}_annotated.png")
    stdout.write("\n".join(lines) + "\n")
    return EXIT_OK


def run_scissors_locate(args, stdout) -> int:
    """``cageplan scissors locate IMG --camera CAM [--right IMG2] [--thickness T] [--out DIR]``."""
    import cv2

    from .annotate import annotate_scissors
    from .contour import load_image
    from .scissors import locate_scissors
    from .stereo import feature_stereo, handle_stereo

    problems = []
    for name in ("thickness", "finger_radius"):
        if getattr(args, name) <= 0:
            problems.append(f"--{name.replace('_', '-')}: must be > 0, got {getattr(args, name):g}")
    if problems:
        raise _command_line(problems)
    setup, image = _read_inputs(args)
    if args.right is not None and setup.baseline is None:
        raise _command_line(
            [f"--right: {args.camera} gives no stereo baseline; expected a key stereo: {{baseline: B}} (metres)"]
        )
    try:
        view = locate_scissors(image, setup.camera, setup.table_z, args.thickness, args.finger_radius)
    except GeometryError as exc:
        raise _command_line([f"{args.image}: {exc}"]) from None
    distance = None
    if args.right is not None:
        try:
            right = load_image(args.right, colour=True)
            setup.camera.check_image(right, str(args.right))
        except GeometryError as exc:
            raise _command_line([str(exc)]) from None
        right_camera = setup.right
        try:
            right_view = locate_scissors(right, right_camera, setup.table_z, args.thickness, args.finger_radius)
            if args.stereo == "handles":
                distance = handle_stereo(
                    view.handles_image, right_view.handles_image, setup.camera.matrix, setup.baseline
                )
            else:
                distance = feature_stereo(
                    setup.camera.undistort_image(image),
                    right_camera.undistort_image(right),
                    view.mask.mask,
                    right_view.mask.mask,
                    setup.camera.matrix,
                    setup.baseline,
                )
        except GeometryError as exc:
            raise _command_line([f"{args.right}: {exc}"]) from None
    out = args.out or Path("results") / "scissors" / args.image.stem
    out.mkdir(parents=True, exist_ok=True)
    stem = args.image.stem
    document = {
        "image": str(args.image),
        "camera": str(args.camera),
        "holes": [
            {
                "area": h.area,
                "centre": h.ellipse.center.tolist(),
                "major": 2 * h.ellipse.semi_major,
                "minor": 2 * h.ellipse.semi_minor,
                "angle_deg": h.ellipse.angle_deg,
                "inscribed_radius": h.inscribed_radius,
            }
            for h in view.holes
        ],
        "handle_pair": list(view.pair),
        "handles": view.handles.tolist(),
        "handles_pixels": view.handles_image.tolist(),
        "plane_z": view.plane_z,
        "votes": {"left": view.votes[0], "right": view.votes[1]},
        "direction": None if view.direction is None else view.direction.tolist(),
        "orientation_deg": view.orientation_deg,
        "finger_fits": [bool(view.holes[i].inscribed_radius >= args.finger_radius) for i in view.pair],
    }
    if distance is not None:
        document["stereo"] = {
            "method": distance.method,
            "distance": distance.distance,
            "disparities": distance.disparities.tolist(),
            "rejected": distance.rejected,
            "baseline": setup.baseline,
        }
    (out / f"{stem}_scissors.json").write_text(json.dumps(document, indent=2) + "\n")
    annotated = annotate_scissors(
        setup.camera.undistort_image(image), setup.camera.without_distortion(), view, distance
    )
    cv2.imwrite(str(out / f"{stem}_annotated.png"), annotated)
    lines = [
        f"{args.image.name}: {len(view.holes)} through-holes; handle pair {list(view.pair)}",
        "handles (world, m): "
        + ", ".join(f"({x:.5f}, {y:.5f}, {view.plane_z:.5f})" for x, y in view.handles)
        + ("" if all(document["finger_fits"]) else f" (a finger of radius {args.finger_radius:g} does not fit all)"),
        f"votes: {view.votes[0]} left, {view.votes[1]} right of p; "
        + (
            f"orientation {view.orientation_deg:.2f} deg (blades)"
            if view.direction is not None
            else "orientation undecided (tied vote)"
        ),
    ]
    if distance is not None:
        lines.append(
            f"stereo distance {distance.distance:.4f} m ({distance.method}, {len(distance.disparities)} disparities)"
        )
    lines.append(f"written: {out}/{stem}_scissors.json, {stem}_annotated.png")
    stdout.write("\n".join(lines) + "\n")
    return EXIT_OK
