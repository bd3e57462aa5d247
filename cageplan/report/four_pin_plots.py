"""Four-pin figures: width map (the paper's Fig. 10/24b), caging region (Fig. 13-15), attractive region (Fig. 18/20)."""

from __future__ import annotations

from pathlib import Path


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_width_map(grid, path: Path, title: str, gap: float | None = None) -> Path:
    """Heat map of w(roll, pitch); with ``gap``, the caging region w > g is outlined."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(5.6, 4.4), dpi=110)
    extent = [grid.pitch_deg[0], grid.pitch_deg[-1], grid.roll_deg[0], grid.roll_deg[-1]]
    image = axes.imshow(grid.width * 1000, origin="lower", extent=extent, aspect="auto", cmap="viridis")
    figure.colorbar(image, ax=axes, label="projection width w [mm]")
    if gap is not None and grid.width.min() < gap < grid.width.max():
        axes.contour(grid.pitch_deg, grid.roll_deg, grid.width, levels=[gap], colors="w", linewidths=1.5)
        axes.contourf(grid.pitch_deg, grid.roll_deg, grid.width > gap, levels=[0.5, 1.5], colors="none", hatches=["//"])
    axes.set_xlabel("pitch [deg]")
    axes.set_ylabel("roll [deg]")
    axes.set_title(title + (f"  (hatched: caged, w > g = {gap * 1000:.2f} mm)" if gap is not None else ""), fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
    return path


def plot_attractive_region(yaw_deg, offsets, stop, gripper_opening, path: Path, title: str, start=None) -> Path:
    """Squeeze-stop opening over object yaw x offset; low values are deep (near form-closure) basins."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(5.6, 4.4), dpi=110)
    opening = (1.0 - stop) * gripper_opening * 1000
    image = axes.imshow(
        opening,
        origin="lower",
        aspect="auto",
        cmap="magma",
        extent=[offsets[0] * 1000, offsets[-1] * 1000, yaw_deg[0], yaw_deg[-1]],
    )
    figure.colorbar(image, ax=axes, label="opening a at the squeeze stop [mm]")
    if start is not None:
        axes.plot(start[1] * 1000, start[0], "c*", ms=12, label="initial cage")
        axes.legend(fontsize=7)
    axes.set_xlabel("object offset along the gripper x axis [mm]")
    axes.set_ylabel("object yaw relative to the gripper [deg]")
    axes.set_title(title, fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
    return path
