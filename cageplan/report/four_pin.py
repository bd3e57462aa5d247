"""``cageplan fourpin width|region|place``: the four-pin analyses written to a folder."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from ..analytic.four_pin import (
    FourPinGripper,
    attractive_region,
    cage_table,
    caging_region,
    placement_grid,
    rank_placements,
)
from ..errors import ConfigError, GeometryError
from ..geometry.projection import projection_grid
from ..limits import DEFAULT_LIMITS
from .four_pin_plots import plot_attractive_region, plot_width_map
from .tables import write_csv


def _load(args):
    from ..geometry.meshes import load_mesh

    problems = []
    if args.scale <= 0:
        problems.append(f"--scale: must be > 0, got {args.scale:g}")
    if not 2 <= args.steps <= DEFAULT_LIMITS.fourpin_steps:
        problems.append(f"--steps: must be from 2 to {DEFAULT_LIMITS.fourpin_steps}, got {args.steps}")
    elif hasattr(args, "yaws"):
        cells = args.steps**2 * args.yaws * args.offsets
        if cells > DEFAULT_LIMITS.fourpin_grid_cells:
            problems.append(
                f"--steps, --yaws, --offsets: the placement grid has {args.steps}^2 x {args.yaws} x "
                f"{args.offsets} = {cells} cells, "
                f"more than the limit of {DEFAULT_LIMITS.fourpin_grid_cells}"
            )
    if not 0 < args.tilt < 90:
        problems.append(f"--tilt: must be in (0, 90) degrees, got {args.tilt:g}")
    for name in ("opening", "ratio", "pin_radius"):
        if getattr(args, name, 1.0) <= 0:
            problems.append(f"--{name.replace('_', '-')}: must be > 0, got {getattr(args, name):g}")
    if not problems and hasattr(args, "opening"):
        gripper = FourPinGripper(args.pin_radius, args.opening, args.ratio * args.opening)
        if gripper.gap <= 0:
            least = 4 * args.pin_radius / np.hypot(1.0, args.ratio)
            problems.append(
                f"--opening: the pins would overlap (gap between neighbouring pins {gripper.gap:g}); "
                f"expected an opening greater than {least:g} for --pin-radius {args.pin_radius:g} and --ratio "
                f"{args.ratio:g}, "
                f"got {args.opening:g}"
            )
    if problems:
        raise ConfigError(problems, source="command line")
    try:
        mesh, _ = load_mesh(args.mesh, args.scale)
    except GeometryError as exc:
        raise ConfigError([str(exc)], source="command line") from None
    mesh.apply_translation([0, 0, -mesh.bounds[0, 2]])
    return mesh


def placement_offsets(gripper: FourPinGripper, count: int) -> np.ndarray:
    """``count`` gripper-centre offsets: a near-square grid (5 x 4 for 20) of half-width g/2."""
    columns = max(1, int(np.ceil(np.sqrt(count))))
    rows = max(1, int(np.ceil(count / columns)))
    half = 0.5 * max(gripper.gap, 1e-9)
    grid = np.array([(x, y) for x in np.linspace(-half, half, columns) for y in np.linspace(-half, half, rows)])
    return grid[:count]


def run_fourpin(args, stdout) -> int:
    mesh = _load(args)
    out = args.out or Path("results") / "fourpin" / args.mesh.stem
    out.mkdir(parents=True, exist_ok=True)
    angles = np.linspace(-args.tilt, args.tilt, args.steps)
    began = time.perf_counter()
    grid = projection_grid(mesh.vertices, angles, angles)
    width_s = time.perf_counter() - began
    rows = [
        {"roll_deg": r, "pitch_deg": p, "width": grid.width[i, j], "height": grid.height[i, j]}
        for i, r in enumerate(grid.roll_deg)
        for j, p in enumerate(grid.pitch_deg)
    ]
    write_csv(out / "width.csv", rows)
    lines = [
        f"{args.mesh.name}: projection width over {args.steps} x {args.steps} (roll, pitch) in {width_s:.3f} s; "
        f"w in [{grid.width.min():.6g}, {grid.width.max():.6g}]"
    ]
    if args.fourpin_command == "width":
        plot_width_map(grid, out / "width.png", f"{args.mesh.stem}: projection width")
        stdout.write("\n".join(lines + [f"written: {out / 'width.csv'}, {out / 'width.png'}"]) + "\n")
        return 0

    gripper = FourPinGripper(args.pin_radius, args.opening, args.ratio * args.opening)
    region = caging_region(grid, gripper)
    plot_width_map(grid, out / "region.png", f"{args.mesh.stem}: caging region, a = {args.opening:g}", gripper.gap)
    write_csv(out / "region.csv", [dict(row, caged=bool(c)) for row, c in zip(rows, region.ravel())])
    yaws = np.linspace(0.0, 180.0, args.yaws, endpoint=False)
    offsets = placement_offsets(gripper, args.offsets)
    poses = placement_grid(yaws, offsets)
    began = time.perf_counter()
    table = cage_table(grid, gripper, yaws, offsets)
    table_s = time.perf_counter() - began
    summary = {
        "object": args.mesh.name,
        "hull_vertices": int(len(mesh.convex_hull.vertices)),
        "grid": [args.steps, args.steps, args.yaws, len(offsets)],
        "gap": gripper.gap,
        "caged_fraction_roll_pitch": float(region.mean()),
        "caged_fraction_full_grid": float(table.mean()),
        "width_s": round(width_s, 4),
        "full_grid_s": round(width_s + table_s, 4),
    }
    lines.append(
        f"gap g = {gripper.gap:.6g}; caged (w > g) in {100 * region.mean():.1f} % of (roll, pitch); full "
        f"{'x'.join(map(str, summary['grid']))} grid in {width_s + table_s:.3f} s, caged {100 * table.mean():.1f} %"
    )
    if args.fourpin_command == "region":
        (out / "region_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        stdout.write("\n".join(lines + [f"written: {out}/region.csv, region.png, region_summary.json"]) + "\n")
        return 0

    flat = grid.hulls[np.argmin(np.abs(grid.roll_deg)) * len(grid.pitch_deg) + np.argmin(np.abs(grid.pitch_deg))]
    flat_width = float(grid.width[np.argmin(np.abs(grid.roll_deg)), np.argmin(np.abs(grid.pitch_deg))])
    placements = rank_placements(flat, flat_width, gripper, poses)
    write_csv(out / "placements.csv", [p.__dict__ for p in placements])
    region_a = attractive_region(flat, gripper, np.linspace(-45, 45, 37), np.linspace(-gripper.gap, gripper.gap, 21))
    start = (len(region_a.yaw_deg) // 2, len(region_a.offsets) // 2)
    bottom = region_a.descend(*start)
    form_closure = bool(region_a.touching[bottom] == 4)
    plot_attractive_region(
        region_a.yaw_deg,
        region_a.offsets,
        region_a.stop,
        gripper.opening_a,
        out / "attractive.png",
        f"{args.mesh.stem}: squeeze-stop opening (basin bottom: {region_a.touching[bottom]} pins touch)",
        start=(region_a.yaw_deg[start[0]], region_a.offsets[start[1]]),
    )
    summary.update(
        placements=len(placements),
        best_placement=placements[0].__dict__ if placements else None,
        basin_bottom={
            "yaw_deg": float(region_a.yaw_deg[bottom[0]]),
            "offset": float(region_a.offsets[bottom[1]]),
            "pins_touching": int(region_a.touching[bottom]),
            "form_closure": form_closure,
        },
    )
    (out / "placement_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    best = (
        f"best margin {placements[0].margin:.4g} at ({placements[0].x:.4g}, {placements[0].y:.4g}, yaw "
        f"{placements[0].yaw_deg:g})"
        if placements
        else "none"
    )
    lines.append(f"{len(placements)} caging placements of {len(poses)}; {best}")
    lines.append(
        f"initial cage (yaw 0, centred) squeezes into a basin whose bottom has {region_a.touching[bottom]} pins "
        "touching: " + ("a form-closure grasp" if form_closure else "not a four-contact grasp")
    )
    stdout.write("\n".join(lines + [f"written: {out}/placements.csv, attractive.png, placement_summary.json"]) + "\n")
    return 0
