"""Pictures of how a cage was set up, for the cage types that derive it from geometry."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def setup_plot(cage_type: str, family, path: Path) -> Path | None:
    """Write the set-up figure of a cage family, if its type has one (:data:`SETUP_PLOTS`)."""
    plot = SETUP_PLOTS.get(cage_type)
    return None if plot is None else plot(family, path)


def plot_ring_setup(family, path: Path) -> Path:
    """Top view (silhouette, holes, fitted ellipses, fingers) and the band thickness profiles."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (top, profile) = plt.subplots(1, 2, figsize=(11, 4), dpi=110, gridspec_kw={"width_ratios": [1.6, 1]})
    for polygon in getattr(family.silhouette, "geoms", [family.silhouette]):
        x, y = polygon.exterior.xy
        top.fill(x, y, color="0.8", zorder=1)
    for index, hole in enumerate(family.holes):
        used = index in family.used_holes
        top.fill(*hole.ring.T, color="white", zorder=2)
        top.plot(*np.vstack([hole.ring, hole.ring[:1]]).T, color="tab:red" if used else "0.5", lw=1, zorder=3)
        ellipse = hole.ellipse.points(96)
        top.plot(*np.vstack([ellipse, ellipse[:1]]).T, "--", color="tab:blue", lw=0.8, zorder=3)
        label_at = (hole.centroid[0], hole.ring[:, 1].max())
        top.annotate(f"[{index}] {hole.area:.3g}", label_at, fontsize=7, ha="center", va="bottom")
    radius = family.fingers[0].shape.param("radius") if family.fingers else 0.0
    for finger in family.fingers:
        top.add_patch(plt.Circle(finger.xy, radius, color="tab:green", zorder=4))
        top.annotate(finger.name, finger.xy, fontsize=7, xytext=(4, -10), textcoords="offset points")
    top.set_aspect("equal")
    top.set_title("top view: holes (red: used), ellipse fits, fingers")
    for hole_index, band in zip(family.used_holes, family.band_profiles):
        profile.plot(band.angles_deg, band.thickness, label=f"hole [{hole_index}] (thinnest {band.thinnest:.4g})")
    profile.axhline(family.analytic["analytic_escape_lower"], color="k", ls=":", lw=1, label="analytic_escape_lower")
    profile.set_xlabel("section direction [deg]")
    profile.set_ylabel("band thickness (vertical)")
    profile.set_title("handle band thickness by ray casting")
    profile.legend(fontsize=7)
    profile.grid(alpha=0.3)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
    return path


#: cage ``type:`` -> its set-up figure (types whose set-up is derived from geometry)
SETUP_PLOTS = {"ring": plot_ring_setup}
