"""Everything ``cageplan verify`` writes into its output folder."""

from __future__ import annotations

import json
import logging
import platform
import sys
import time
from pathlib import Path

from .plots import plot_cage, plot_overview
from .setup_plots import setup_plot
from .tables import write_summary

log = logging.getLogger(__name__)


def resolved_config(config) -> dict:
    """The config as run: the raw file plus every default the run filled in."""
    return {
        "source": str(config.path),
        "units": config.units,
        "raw": config.raw,
        "cages": [
            {
                "name": cage.name,
                "type": cage.type,
                "object": cage.object,
                "search": cage.search,
                "separations": list(cage.separation.values),
                "tolerance": cage.separation.tolerance,
                "contact_separation": cage.family.contact_separation,
                "planner": {**cage.planner.__dict__, "names": list(cage.planner.names)},
                "tolerances": dict(cage.tolerances.__dict__),
                "config_hash": cage.config_hash,
            }
            for cage in config.cages
        ],
    }


def python_environment() -> dict:
    """Versions of the packages that determine results, for provenance."""
    from importlib import metadata

    versions = {"python": sys.version.split()[0]}
    for package in ("cageplan", "ompl", "python-fcl", "trimesh", "numpy", "coacd", "pyyaml", "matplotlib"):
        try:
            versions[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            versions[package] = None
    return versions


def provenance(config, started: float, workers: int, resumed: int = 0) -> dict:
    return {
        "config": config.path.name,
        "config_hashes": {cage.name: cage.config_hash for cage in config.cages},
        # the bytes behind the config: a changed mesh changes these and the config hashes
        "files": dict(sorted(config.files.items())),
        "seeds": {cage.name: cage.planner.seed for cage in config.cages},
        "packages": python_environment(),
        "platform": platform.platform(),
        "cpus": __import__("os").cpu_count(),
        "workers": workers,
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z", time.localtime(started)),
        "wall_s": round(time.time() - started, 3),
        # rows taken from the checkpoint by --resume: their time is not in wall_s
        "queries_resumed": resumed,
    }


def write_outputs(
    config, out_dir: Path, summaries, rows, *, started: float, workers: int, plots: bool = True, resumed: int = 0
) -> None:
    import yaml

    out_dir = Path(out_dir)
    info = provenance(config, started, workers, resumed)
    plot_paths: dict[str, list[str]] = {}
    overview = None
    if plots:
        cages = {cage.name: cage for cage in config.cages}
        for summary in summaries:
            cage_rows = [r for r in rows if r.cage == summary.cage]
            relative = Path("plots") / f"{summary.cage}.png"
            plot_cage(summary, cage_rows, out_dir / relative)
            plot_paths[summary.cage] = [relative.as_posix()]
            setup = Path("plots") / f"{summary.cage}-setup.png"
            cage = cages[summary.cage]
            shown = summary.caged_max if summary.caged_max is not None else summary.escape_min
            if setup_plot(cage.type, cage.family, out_dir / setup, shown) is not None:
                plot_paths[summary.cage].append(setup.as_posix())
            proof = Path("plots") / f"{summary.cage}-proof.png"  # written by the runner when a proof succeeds
            if summary.proven_caged_max is not None and (out_dir / proof).exists():
                plot_paths[summary.cage].append(proof.as_posix())
        if len(summaries) > 1:
            overview = (Path("plots") / "overview.png").as_posix()
            plot_overview(summaries, out_dir / overview)
    write_summary(out_dir, summaries, rows, info, plot_paths, overview, config.lengths)
    (out_dir / "config.resolved.yaml").write_text(yaml.safe_dump(resolved_config(config), sort_keys=False))
    (out_dir / "provenance.json").write_text(json.dumps(info, indent=2) + "\n")
