"""Plots of a batch: per cage, verdict and time to escape against separation; an overview of the escape distances."""

from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger(__name__)

VERDICT_STYLE = {
    "escaped": ("tab:red", "o"),
    "no_escape_found": ("tab:blue", "s"),
    "proven": ("tab:green", "D"),
    "uncertified": ("tab:orange", "^"),
    "invalid_start": ("tab:gray", "x"),
}


def plot_cage(summary, rows: list, path: Path) -> Path:
    """Write a PNG: query time per trial against separation, coloured by verdict.

    Escaped points show the time to a certified escape; the others show the
    budget they used. Vertical lines mark ``caged_max`` and ``escape_min``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6.4, 3.6), dpi=110)
    for verdict, (color, marker) in VERDICT_STYLE.items():
        points = [(r.separation, r.time_s) for r in rows if r.verdict.value == verdict]
        if points:
            xs, ys = zip(*points)
            axes.scatter(xs, ys, c=color, marker=marker, label=verdict.replace("_", " "), zorder=3)
    if summary.caged_max is not None:
        axes.axvline(summary.caged_max, color="tab:blue", ls="--", lw=1, label=f"caged_max {summary.caged_max:.4g}")
    if summary.escape_min is not None:
        axes.axvline(summary.escape_min, color="tab:red", ls="--", lw=1, label=f"escape_min {summary.escape_min:.4g}")
    if summary.soft_contact_max is not None:
        axes.axvline(
            summary.soft_contact_max,
            color="tab:green",
            ls="-.",
            lw=1,
            label=f"soft_contact_max {summary.soft_contact_max:.4g}",
        )
    for name, value in summary.analytic.items():
        # only the separations a reference predicts (analytic_*, condition_*); widths, margins and flags are not
        is_separation = name.startswith(("analytic_", "condition_"))
        if is_separation and isinstance(value, (int, float)) and not isinstance(value, bool) and value == value:
            axes.axvline(value, color="k", ls=":", lw=1, label=f"{name} {value:.4g}")
    axes.set_xlabel(f"separation s [{summary.units}]")
    axes.set_ylabel("query time [s]")
    axes.set_yscale("log")
    axes.set_title(f"{summary.cage} ({summary.object})")
    axes.grid(True, which="both", alpha=0.3)
    return _save(figure, axes, path)


def plot_overview(summaries, path: Path) -> Path:
    """Write a PNG: one row per cage, from its contact separation to ``caged_max``, then ``escape_min``.

    The caged range (evidence within the budget) is a bar, the first certified
    escape a red mark, and ``analytic_caged_max`` a black tick, so the
    empirical range and the sufficient bound can be compared at a glance.
    Cages without a contact separation start their bar at the smallest
    separation that was queried.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7.2, 0.9 + 0.28 * len(summaries)), dpi=110)
    labels = {"caged": "caged range (no escape found)", "escape": "escape_min", "bound": "analytic_caged_max"}
    for row, summary in enumerate(summaries):
        low = (
            summary.contact_separation
            if summary.contact_separation is not None
            else min(summary.verdicts, default=None)
        )
        if summary.caged_max is not None and low is not None:
            axes.plot(
                [low, summary.caged_max],
                [row, row],
                color="tab:blue",
                lw=5,
                solid_capstyle="butt",
                label=labels.pop("caged", None),
            )
        if summary.escape_min is not None:
            axes.plot(summary.escape_min, row, "o", color="tab:red", ms=5, label=labels.pop("escape", None))
        bound = summary.analytic.get("analytic_caged_max")
        if bound is not None:
            axes.plot(bound, row, "|", color="k", ms=12, mew=2, label=labels.pop("bound", None))
    axes.set_yticks(range(len(summaries)))
    axes.set_yticklabels([summary.cage for summary in summaries], fontsize=7)
    axes.invert_yaxis()
    units = summaries[0].units if summaries else ""
    axes.set_xlabel(f"separation s [{units}]")
    axes.grid(True, axis="x", alpha=0.3)
    return _save(figure, axes, path)


def _save(figure, axes, path: Path) -> Path:
    """Legend, layout, PNG, and the figure closed (a batch draws many)."""
    import matplotlib.pyplot as plt

    axes.legend(fontsize=7, loc="best")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
    return path
