"""Pictures of how a cage was set up, for the cage types that derive it from geometry."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def setup_plot(cage_type: str, family, path: Path, separation: float | None = None) -> Path | None:
    """Write the set-up figure of a cage family, if its type has one (:data:`SETUP_PLOTS`).

    ``separation`` is the one to draw where a figure shows a single one (the scene views): the batch passes
    ``caged_max`` (else ``escape_min``); without it, the contact separation.
    """
    plot = SETUP_PLOTS.get(cage_type)
    if plot is None:
        return None
    if plot is plot_scene_views:
        return plot(family, path, separation)
    return plot(family, path)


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
    return _save(figure, path)


def plot_robots_setup(family, path: Path) -> Path:
    """Top view of circular robots around an object: rigid cores filled, soft layers dashed, at two separations.

    The left panel is at the contact separation, the right one a fifth of the object's size wider, so
    the way the formation opens is visible.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..planar.polygons import mesh_footprint

    mesh = family.object.shape.to_trimesh().copy()
    mesh.apply_transform(family.object.pose)
    outline = mesh_footprint(mesh)
    size = float(np.ptp(np.asarray(outline.exterior.coords), axis=0).max())
    contact = family.contact_separation or 0.0
    radius = family.robot.param("radius")
    figure, panels = plt.subplots(1, 2, figsize=(9, 4.2), dpi=110)
    for axes, separation in zip(panels, (contact, contact + 0.2 * size)):
        axes.fill(*outline.exterior.xy, color="0.75", zorder=1)
        for interior in outline.interiors:
            axes.fill(*interior.xy, color="white", zorder=2)
        for index, xy in enumerate(family.robot_positions(separation)):
            axes.add_patch(plt.Circle(xy, radius, color="tab:blue", alpha=0.8, zorder=3))
            if family.soft_layer > 0:
                soft = plt.Circle(xy, radius + family.soft_layer, fill=False, ls="--", color="tab:orange", zorder=3)
                axes.add_patch(soft)
            axes.annotate(f"{index + 1}", xy, color="white", ha="center", va="center", fontsize=8, zorder=4)
        axes.set_aspect("equal")
        axes.autoscale_view()
        axes.set_title(f"s = {separation:.4g}" + (" (contact)" if separation == contact else ""), fontsize=9)
        axes.grid(alpha=0.3)
    figure.suptitle("robots: rigid cores (blue), soft layers (dashed), object (grey)", fontsize=9)
    return _save(figure, path)


def plot_scene_views(family, path: Path, separation: float | None = None) -> Path:
    """Top (x-y) and front (x-z) views of a cage at ``separation`` (default: contact): every body's triangles, filled.

    Drawn straight from the scene's meshes, so the picture is what the queries check: the object grey,
    rigid effectors blue, soft layers (drawn as the rigid core grown by the layer) orange, the environment light.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    if separation is None:
        separation = family.contact_separation or 0.0
    scene = family.scene(separation)
    bodies = [(scene.object, "0.55", 3)] + [(b, "tab:blue", 2) for b in scene.effectors]
    bodies += [(b, "0.9", 1) for b in scene.environment]
    figure, panels = plt.subplots(1, 2, figsize=(10, 4.4), dpi=110)
    for axes, (i, j), title in zip(panels, ((0, 1), (0, 2)), ("top view (x, y)", "front view (x, z)")):
        for body, colour, order in bodies:
            mesh = body.shape.to_trimesh().copy()
            mesh.apply_transform(body.pose)
            triangles = mesh.vertices[mesh.faces][:, :, [i, j]]
            if body.soft_layer > 0:  # the soft layer is every point within soft_layer of the rigid core
                grown = body.shape.offset(body.soft_layer).to_trimesh().copy()
                grown.apply_transform(body.pose)
                soft = grown.vertices[grown.faces][:, :, [i, j]]
                axes.add_collection(PolyCollection(soft, facecolor="tab:orange", edgecolor="none", alpha=0.25))
            # seen from above, a palm covers its jaws: effectors translucent there
            alpha = 0.35 if (i, j) == (0, 1) and order == 2 else 1.0
            axes.add_collection(
                PolyCollection(triangles, facecolor=colour, edgecolor="none", zorder=order, alpha=alpha)
            )
        object_mesh = scene.object.shape.to_trimesh().copy()
        object_mesh.apply_transform(scene.object.pose)
        low, high = object_mesh.bounds[:, [i, j]]
        reach = 1.6 * float(max(high - low))
        centre = 0.5 * (low + high)
        axes.set_xlim(centre[0] - reach, centre[0] + reach)
        axes.set_ylim(centre[1] - reach, centre[1] + reach)
        axes.set_aspect("equal")
        axes.set_title(f"{title}, s = {separation:.4g}", fontsize=9)
        axes.grid(alpha=0.3)
    figure.suptitle("object (grey), rigid effectors (blue), soft layers (orange)", fontsize=9)
    return _save(figure, path)


#: cage ``type:`` -> its set-up figure (types whose set-up is derived from geometry)
SETUP_PLOTS = {"ring": plot_ring_setup, "robots": plot_robots_setup, "jaws": plot_scene_views, "hand": plot_scene_views}


def _save(figure, path: Path) -> Path:
    """Lay out, write and close a set-up figure."""
    import matplotlib.pyplot as plt

    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
    return path
