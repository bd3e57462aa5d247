"""``cageplan show`` and ``cageplan report``: the argparse wiring, kept free of heavy imports."""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path

log = logging.getLogger(__name__)

EXIT_OK = 0


def _separation(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return value


def add_cli(subparsers) -> None:
    """Add the ``show`` and ``report`` commands to the CLI's sub-parsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``parser.add_subparsers()`` returned.
    """
    show = subparsers.add_parser(
        "show",
        help="one self-contained HTML page (and a .glb) of a cage: the object, effectors and certified escape path",
    )
    show.add_argument("results", type=Path, metavar="RESULTS_DIR", help="output folder of `cageplan verify`")
    show.add_argument("--cage", default=None, metavar="NAME", help="cage to show (may be omitted when the run has one)")
    show.add_argument(
        "--separation",
        type=_separation,
        default=None,
        metavar="S",
        help="a queried separation (default: escape_min, else caged_max)",
    )
    show.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="FILE.html",
        help="default RESULTS_DIR/views/<cage>-s<S>.html; the .glb goes beside it",
    )
    show.add_argument("-v", "--verbose", action="count", default=0, help="log what is read and written (-vv: debug)")
    report = subparsers.add_parser(
        "report", help="one self-contained HTML report: summary tables, plots and a 3D view of every cage"
    )
    report.add_argument("results", type=Path, metavar="RESULTS_DIR", help="output folder of `cageplan verify`")
    report.add_argument("--out", type=Path, default=None, metavar="FILE.html", help="default RESULTS_DIR/report.html")
    report.add_argument("-v", "--verbose", action="count", default=0, help="log what is read and written (-vv: debug)")


def _size(path: Path) -> str:
    size = path.stat().st_size
    return f"{size / 1e6:.1f} MB" if size >= 1e6 else f"{size / 1e3:.0f} kB"


def run_cli(args, stdout) -> int:
    """Run ``show`` or ``report`` from parsed arguments.

    Parameters
    ----------
    args : argparse.Namespace
        From a parser set up by :func:`add_cli`.
    stdout : text stream
        Where the written files are named.

    Returns
    -------
    code : int
        0; errors raise :class:`~cageplan.errors.ConfigError` (the CLI's exit 2)
        or another :class:`~cageplan.errors.CageplanError`.
    """
    from .html import write_report, write_show

    if args.command == "show":
        path = write_show(args.results, args.cage, args.separation, args.out)
        stdout.write(f"wrote {path} ({_size(path)}) and {path.with_suffix('.glb')}\n")
        return EXIT_OK
    if args.command == "report":
        path = write_report(args.results, args.out)
        stdout.write(f"wrote {path} ({_size(path)})\n")
        return EXIT_OK
    raise ValueError(f"not a view command: {args.command!r}")
