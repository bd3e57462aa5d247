"""Command line: ``cageplan verify CONFIG``.

Heavy imports happen inside the commands so that ``--help`` is fast.
Exit codes: 0 done, 2 configuration error, 1 any other failure.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
from pathlib import Path

from .limits import DEFAULT_LIMITS

EXIT_OK, EXIT_FAILURE, EXIT_CONFIG = 0, 1, 2

log = logging.getLogger("cageplan")


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived: stop the workers, keep the finished rows."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return value


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {text!r}")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cageplan",
        description="Verify robotic cages: certified OMPL escape queries in an FCL world.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    verify = sub.add_parser("verify", help="run the escape-distance batch of a config file")
    verify.add_argument("config", type=Path, help="YAML configuration")
    verify.add_argument("--out", type=Path, default=None, help="output folder (default: results/<config stem>/)")
    verify.add_argument("--workers", type=int, default=None, help="worker processes (default: up to 2)")
    verify.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run the queries on a dask.distributed cluster, e.g. tcp://10.0.0.5:8786 (the 'distributed' extra)",
    )
    verify.add_argument("--resume", action="store_true", help="skip queries already in queries.jsonl")
    verify.add_argument("--overwrite", action="store_true", help="start again: empty an existing queries.jsonl")
    verify.add_argument(
        "--max-queries",
        type=_positive_int,
        default=None,
        metavar="N",
        help=f"refuse batches of more than N queries (default {DEFAULT_LIMITS.queries})",
    )
    verify.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    verify.add_argument("-v", "--verbose", action="count", default=0, help="a line per query (-vv: debug log too)")
    verify.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    pairs = sub.add_parser("pairs", help="list the antipodal element pairs of a mesh's convex hull")
    pairs.add_argument("mesh", type=Path, help="mesh file (STL, OBJ, PLY, ...)")
    pairs.add_argument("--scale", type=_finite_float, default=1.0, help="uniform scale applied to the mesh")
    pairs.add_argument(
        "--kind", choices=["vertex-vertex", "vertex-face", "edge-edge", "edge-face", "face-face"], help="only this kind"
    )
    pairs.add_argument("--json", action="store_true", help="JSON with contact frames instead of a table")
    pairs.add_argument("-v", "--verbose", action="count", default=0)

    holes = sub.add_parser("holes", help="through-holes of an object in a top-view picture (and the handle pair)")
    holes.add_argument("image", type=Path, help="top-view image (PNG, JPEG, ...)")
    holes.add_argument("--pixels-per-metre", type=_finite_float, required=True, help="camera scale")
    holes.add_argument(
        "--origin",
        type=_finite_float,
        nargs=2,
        default=(0.0, 0.0),
        metavar=("X", "Y"),
        help="table point (m) at the image's top-left corner",
    )
    holes.add_argument("--min-area", type=_finite_float, default=1e-6, help="smallest hole area reported (m^2)")
    holes.add_argument("-v", "--verbose", action="count", default=0)

    plan = sub.add_parser("plan", help="plan the arm's approach-and-squeeze trajectory for a verified cage")
    plan.add_argument(
        "plan", type=Path, help="plan YAML (robot, cage reference, effector links, initial configuration)"
    )
    plan.add_argument("--out", type=Path, default=None, help="output folder (default results/<plan stem>/)")
    plan.add_argument(
        "--results",
        type=Path,
        default=Path("results"),
        help="where verify wrote its results, read when the plan gives no cage.summary (default results/)",
    )
    plan.add_argument("-v", "--verbose", action="count", default=0)

    fourpin = sub.add_parser("fourpin", help="four-pin binary-gripper analysis of a workpiece lying on the table")
    fourpin_sub = fourpin.add_subparsers(dest="fourpin_command", metavar="ANALYSIS", required=True)
    for name, text in (
        ("width", "projection width w(roll, pitch): CSV and heat map"),
        ("region", "caging region w > g over roll x pitch (and the full roll x pitch x yaw x offset grid)"),
        ("place", "ranked pin placements and the attractive (squeeze-stop) region"),
    ):
        command = fourpin_sub.add_parser(name, help=text)
        command.add_argument("mesh", type=Path, help="workpiece mesh, lying on the table (z up)")
        command.add_argument("--scale", type=_finite_float, default=1.0)
        command.add_argument(
            "--out", type=Path, default=None, help="output folder (default results/fourpin/<mesh stem>/)"
        )
        command.add_argument("--tilt", type=_finite_float, default=30.0, help="roll and pitch range +-TILT degrees")
        command.add_argument("--steps", type=_positive_int, default=50, help="grid cells per angle (the paper: 50)")
        if name != "width":
            command.add_argument("--opening", type=_finite_float, required=True, help="opening a between pins 1 and 3")
            command.add_argument("--ratio", type=_finite_float, default=1.0, help="b / a (pins 2-4 over pins 1-3)")
            command.add_argument("--pin-radius", type=_finite_float, default=0.003)
            command.add_argument(
                "--yaws", type=_positive_int, default=20, help="gripper yaws of the placement grid (paper: 20)"
            )
            command.add_argument(
                "--offsets", type=_positive_int, default=20, help="gripper offsets of the placement grid (paper: 20)"
            )
        if name == "place":
            _add_place_from_image(command)
        command.add_argument("-v", "--verbose", action="count", default=0)
    _add_scissors(sub)
    from .view import add_cli as add_view_commands

    add_view_commands(sub)
    return parser


def _setup_logging(verbosity: int) -> None:
    level = logging.WARNING if verbosity <= 0 else logging.INFO if verbosity == 1 else logging.DEBUG
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr, force=True)
    logging.getLogger("trimesh").setLevel(max(level, logging.ERROR))


def main(argv=None) -> int:
    """Entry point; returns the exit code instead of exiting (testable)."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse has printed the usage error (or the help)
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        return EXIT_CONFIG
    _setup_logging(getattr(args, "verbose", 0))
    from .errors import CageplanError, ConfigError

    previous = _install_signal_handlers()
    try:
        if args.command == "verify":
            return verify(args)
        if args.command == "pairs":
            return list_pairs(args)
        if args.command == "holes":
            return list_holes(args)
        if args.command == "plan":
            from .arm.plan import run_plan
            from .errors import PlanningFailure

            try:
                out = args.out or Path("results") / args.plan.stem
                return run_plan(args.plan, out, sys.stdout, results_root=args.results)
            except PlanningFailure as exc:
                sys.stderr.write(f"error: no plan: {exc}\n")
                return EXIT_CONFIG
        if args.command in ("show", "report"):
            from .view import run_cli as run_view

            return run_view(args, sys.stdout)
        if args.command == "fourpin" and getattr(args, "image", None) is not None:
            return place_from_image(args)
        if args.command == "scissors":
            return locate_scissors(args)
        if args.command == "fourpin":
            from .report.four_pin import run_fourpin

            return run_fourpin(args, sys.stdout)
    except ConfigError as exc:
        sys.stderr.write(f"error: {exc}\n")
        return EXIT_CONFIG
    except CageplanError as exc:
        sys.stderr.write(f"error: {exc}\n")
        return EXIT_FAILURE
    except (KeyboardInterrupt, Interrupted) as exc:
        import signal

        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        name = signal.Signals(signum).name
        sys.stderr.write(f"\ninterrupted ({name}): finished rows are saved; rerun with --resume to continue\n")
        return 128 + int(signum)
    except Exception as exc:  # a bug, not a user mistake: say so, keep what was saved
        log.debug("internal failure", exc_info=True)
        sys.stderr.write(
            f"error: internal failure ({type(exc).__name__}: {exc}); finished rows are saved, rerun with --resume; "
            "-vv shows the traceback\n"
        )
        return EXIT_FAILURE
    finally:
        _restore_signal_handlers(previous)
    return EXIT_FAILURE


def _install_signal_handlers() -> dict:
    """SIGTERM behaves like SIGINT: the batch stops at once and keeps its finished rows.

    Only the main thread can take signals; elsewhere (a test calling ``main``
    from a thread) the handlers stay as they are.
    """
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return {}

    def stop(signum, frame):
        raise Interrupted(signum)

    return {signal.SIGTERM: signal.signal(signal.SIGTERM, stop)}


def _restore_signal_handlers(previous: dict) -> None:
    import signal

    for signum, handler in previous.items():
        signal.signal(signum, handler)


def verify(args) -> int:
    from .api import verify as run_batch
    from .checkpoint import check_output
    from .config import load_config
    from .errors import ConfigError
    from .progress import NORMAL, QUIET, VERBOSE, status_lines
    from .runner import default_workers

    if args.workers is not None and args.workers < 1:
        raise ConfigError([f"--workers: must be >= 1, got {args.workers}"], source="command line")
    if args.workers is not None and args.scheduler:
        raise ConfigError(
            [f"--workers: not used with --scheduler (the cluster's workers run the queries), got {args.workers}"],
            source="command line",
        )
    if args.resume and args.overwrite:
        raise ConfigError(
            ["--overwrite: not used with --resume (one keeps the rows, the other empties them)"], source="command line"
        )
    out_dir = args.out or Path("results") / args.config.stem
    check_output(out_dir, resume=args.resume, overwrite=args.overwrite)
    loading = time.perf_counter()
    config = load_config(args.config).build()  # every build problem of every cage in one message
    verbosity = QUIET if args.quiet else VERBOSE if args.verbose else NORMAL
    report = status_lines(None if args.quiet else sys.stderr)
    if report is not None:
        report(
            f"loaded and built {args.config.name}: {len(config.objects)} objects, {len(config.cages)} cages "
            f"({time.perf_counter() - loading:.1f} s)"
        )
    batch = run_batch(
        config,
        out_dir,
        args.workers or default_workers(),
        resume=args.resume,
        overwrite=args.overwrite,
        max_queries=args.max_queries or DEFAULT_LIMITS.queries,
        plots=not args.no_plots,
        scheduler=args.scheduler,
        progress=sys.stderr,
        verbosity=verbosity,
    )
    sys.stdout.write(_summary_text(batch.summaries, out_dir, batch.resumed, config.lengths))
    return EXIT_OK


def list_pairs(args) -> int:
    import json

    from .errors import ConfigError, GeometryError
    from .geometry.hull import element_pairs
    from .geometry.meshes import load_mesh

    if args.scale <= 0:
        raise ConfigError([f"--scale: must be > 0, got {args.scale:g}"], source="command line")
    try:
        mesh, _ = load_mesh(args.mesh, args.scale)
    except GeometryError as exc:
        raise ConfigError([str(exc)], source="command line") from None
    began = time.perf_counter()
    pairs = element_pairs(mesh.vertices)
    elapsed = time.perf_counter() - began
    index: dict[str, int] = {}
    rows = []
    for pair in pairs:
        number = index.get(pair.kind, 0)
        index[pair.kind] = number + 1
        if args.kind is None or pair.kind == args.kind:
            rows.append((pair, number))
    if args.json:
        document = [
            {
                "kind": pair.kind,
                "index": number,
                "separation": pair.separation,
                "labels": [
                    {
                        "element": list(label.element),
                        "point": label.point.tolist(),
                        "normal": label.normal.tolist(),
                        "frame": label.frame.tolist(),
                    }
                    for label in pair.labels
                ],
            }
            for pair, number in rows
        ]
        sys.stdout.write(json.dumps(document, indent=1) + "\n")
        return EXIT_OK
    counts = ", ".join(f"{count} {kind}" for kind, count in index.items()) or "none"
    lines = [
        f"{args.mesh.name}: {len(mesh.vertices)} vertices; pairs: {counts} ({elapsed * 1000:.1f} ms)",
        f"{'kind':<14} {'#':>3} {'separation':>12}  {'first contact':<30} {'second contact':<30} elements",
    ]
    for pair, number in rows:
        a, b = pair.labels
        point = lambda p: "(" + ", ".join(f"{v:.4g}" for v in p) + ")"  # noqa: E731
        lines.append(
            f"{pair.kind:<14} {number:>3} {pair.separation:>12.6g}  {point(a.point):<30} {point(b.point):<30} "
            f"{list(a.element)} / {list(b.element)}"
        )
    sys.stdout.write("\n".join(lines) + "\n")
    return EXIT_OK


def list_holes(args) -> int:
    import numpy as np

    from .errors import ConfigError, GeometryError
    from .geometry.silhouette import handle_pair
    from .vision import TopViewCamera, holes_from_image, load_image

    if args.pixels_per_metre <= 0:
        raise ConfigError([f"--pixels-per-metre: must be > 0, got {args.pixels_per_metre:g}"], source="command line")
    try:
        image = load_image(args.image)
    except GeometryError as exc:
        raise ConfigError([str(exc)], source="command line") from None
    try:
        holes = holes_from_image(image, TopViewCamera(args.pixels_per_metre, np.asarray(args.origin)), args.min_area)
    except GeometryError as exc:
        raise ConfigError([f"{args.image}: {exc}"], source="command line") from None
    pair = handle_pair(holes)
    lines = [
        f"{args.image.name}: {len(holes)} through-holes; handle pair {list(pair)}",
        f"{'#':>3} {'area_mm2':>10} {'centre_x':>10} {'centre_y':>10} {'major_mm':>9} {'minor_mm':>9} {'angle':>7}",
    ]
    for index, hole in enumerate(holes):
        e = hole.ellipse
        lines.append(
            f"{index:>3} {hole.area * 1e6:>10.1f} {e.center[0]:>10.5f} {e.center[1]:>10.5f} "
            f"{2e3 * e.semi_major:>9.2f} {2e3 * e.semi_minor:>9.2f} {e.angle_deg:>7.1f}"
        )
    sys.stdout.write("\n".join(lines) + "\n")
    return EXIT_OK


def _add_place_from_image(command) -> None:
    """``fourpin place --image IMG --camera CAMERA.yaml [--verify]``: the placement from one top-view picture."""
    command.add_argument(
        "--image", type=Path, default=None, help="top-view picture of the workpiece on the table (PNG, JPEG, ...)"
    )
    command.add_argument("--camera", type=Path, default=None, help="camera YAML of the picture (examples/cameras/)")
    command.add_argument("--verify", action="store_true", help="run the 3D four-pin cage check on the detected pose")
    command.add_argument(
        "--checks", type=_positive_int, default=20_000, help="validity-check budget of the --verify query"
    )
    command.add_argument("--seed", type=int, default=1, help="planner seed of the --verify query")


def _add_scissors(sub) -> None:
    """``scissors locate IMG --camera CAMERA.yaml [--right IMG2]``: handles, orientation and distance."""
    scissors = sub.add_parser("scissors", help="scissors from a palm camera: handle pair, orientation, stereo distance")
    scissors_sub = scissors.add_subparsers(dest="scissors_command", metavar="ANALYSIS", required=True)
    locate = scissors_sub.add_parser("locate", help="handle pair, orientation by majority vote, world handle positions")
    locate.add_argument("image", type=Path, help="picture from the palm camera (the left one of a stereo pair)")
    locate.add_argument("--camera", type=Path, required=True, help="camera YAML (palm pose; baseline for --right)")
    locate.add_argument("--right", type=Path, default=None, help="right picture of a rectified pair: stereo distance")
    locate.add_argument(
        "--stereo", choices=["handles", "sift"], default="handles", help="disparities of the handle centres or SIFT"
    )
    locate.add_argument("--thickness", type=_finite_float, default=0.006, help="handle thickness (m)")
    locate.add_argument("--finger-radius", type=_finite_float, default=0.004, help="radius of the finger (m)")
    locate.add_argument("--out", type=Path, default=None, help="output folder (default results/scissors/<image stem>/)")
    locate.add_argument("-v", "--verbose", action="count", default=0)


def place_from_image(args) -> int:
    from .vision.commands import run_place_from_image

    return run_place_from_image(args, sys.stdout)


def locate_scissors(args) -> int:
    from .vision.commands import run_scissors_locate

    return run_scissors_locate(args, sys.stdout)


def _summary_text(summaries, out_dir: Path, reused: int, lengths) -> str:
    cell = lengths.number
    soft = any(s.soft_contact_max is not None for s in summaries)  # caging-based grasps: show how far they hold
    proofs = any(s.proofs for s in summaries)  # proofs ran: show how far they reach
    lines = [
        f"lengths in {lengths.display}",
        f"{'cage':<28} {'object':<14}"
        + (f" {'proven':>10}" if proofs else "")
        + f" {'caged_max':>10} {'escape_min':>10} {'queries':>7}"
        + (f" {'grasp_max':>10}" if soft else ""),
    ]
    for s in summaries:
        lines.append(
            f"{s.cage:<28} {s.object:<14}"
            + (f" {cell(s.proven_caged_max):>10}" if proofs else "")
            + f" {cell(s.caged_max):>10} {cell(s.escape_min):>10} {s.queries:>7}"
            + (f" {cell(s.grasp_max):>10}" if soft else "")
        )
    note = f" ({reused} resumed)" if reused else ""
    lines.append(f"results written to {out_dir}/{note}")
    return "\n".join(lines) + "\n"


def console_main() -> None:
    """Console-script entry: exit without running interpreter teardown.

    nanobind prints "leaked ..." lines when OMPL objects survive until
    interpreter shutdown; skipping the teardown keeps stderr clean.
    """
    code = main()
    sys.stdout.flush()
    sys.stderr.flush()
    logging.shutdown()
    os._exit(code)


if __name__ == "__main__":
    console_main()
