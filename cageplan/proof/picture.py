"""A picture of a proof: the start's component of the over-approximated free space, projected onto positions.

A proven cage is the statement that the cells the last flood visited (:meth:`~cageplan.proof.flood.CellTree.flood`)
hold every pose the object can reach, and that none of them reaches the far region. Their translation boxes,
projected onto a plane, show where the object's centre can go: free cells in green, mixed cells counted as free
(the over-approximation's slack) in orange, with the obstacles cut by the plane through the start (grey), the
object's outline there (blue), the start and the far region's circle.
The axial stage's cells live in the half-plane of radius and height about its axis
(:mod:`cageplan.proof.symmetry`), which is what its picture shows.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from .classify import CellStatus

log = logging.getLogger(__name__)

#: Margin around the component in the picture, as a share of its extent.
FRAME_PAD = 0.15
#: And in object radii: what holds the object lies within its radius of the cells.
VIEW_REACH = 1.15


@dataclass(frozen=True)
class ProofComponent:
    """The visited cells of a proof's deciding flood, as translation boxes.

    Attributes
    ----------
    lower, upper : (n, 3) float
        World boxes of object-centre positions (the axial stage: ``x`` is the axis's ``x`` plus the radius).
    mixed : (n,) bool
        Mixed cells counted as free (the others are free).
    start : (3,) float
    far_centre : (3,) float
    far_radius : float
    axial : bool
        The cells are the axial stage's (radius and height about the vertical through ``far_centre``).
    separation : float
    """

    lower: np.ndarray
    upper: np.ndarray
    mixed: np.ndarray
    start: np.ndarray
    far_centre: np.ndarray
    far_radius: float
    axial: bool
    separation: float


def component_of(tree, far_centre, far_radius: float, separation: float) -> ProofComponent:
    """The cells the tree's last flood visited (its start's component).

    Parameters
    ----------
    tree : CellTree
    far_centre : (3,) float
    far_radius : float
    separation : float

    Returns
    -------
    component : ProofComponent
    """
    ids = np.flatnonzero(tree.visit[: tree.size] == tree.passes)
    lower, upper = tree.boxes(ids)
    return ProofComponent(
        lower,
        upper,
        tree.status[ids] == CellStatus.MIXED,
        np.array(tree.start_position, dtype=np.float64),
        np.asarray(far_centre, dtype=np.float64),
        float(far_radius),
        bool(tree.axial),
        float(separation),
    )


def _cut(
    ax, body, origin, normal: int, a: int, b: int, scale: float, radial_about=None, colour="0.6", filled=True
) -> None:
    """A body's cross-section by the plane through ``origin`` normal to axis ``normal`` (filled, or its outline)."""
    mesh = body.shape.to_trimesh().copy()
    mesh.apply_transform(body.pose)
    direction = np.zeros(3)
    direction[normal] = 1.0
    section = mesh.section(plane_origin=origin, plane_normal=direction)
    if section is None:
        return
    for loop in section.discrete:
        loop = np.asarray(loop, dtype=np.float64)
        if radial_about is not None:  # the axial half-plane: radius about the vertical axis
            loop = loop.copy()
            loop[:, 0] = radial_about[0] + np.hypot(loop[:, 0] - radial_about[0], loop[:, 1] - radial_about[1])
        if filled:
            ax.fill(loop[:, a] * scale, loop[:, b] * scale, facecolor=colour, alpha=0.45, edgecolor=colour, lw=0.8)
        else:
            ax.plot(loop[:, a] * scale, loop[:, b] * scale, color=colour, lw=1.2)


def plot_component(component: ProofComponent, scene, path, units: str = "m", scale: float = 1.0) -> None:
    """Draw a proof's component: a top view (x, y) and a side view (x, z), or the axial stage's (r, z); the cells
    are projected, the obstacles cut through the start.

    Parameters
    ----------
    component : ProofComponent
    scene : Scene
        The proven separation's scene (for the obstacles' outlines).
    path : path-like
        The PNG to write.
    units : str
        Length unit of the axes' labels; ``scale`` converts scene units to it.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    views = [(0, 2)] if component.axial else [(0, 1), (0, 2)]
    names = "xyz"
    fig, axes = plt.subplots(1, len(views), figsize=(5.2 * len(views), 4.6), squeeze=False)
    lower, upper = component.lower * scale, component.upper * scale
    for ax, (a, b) in zip(axes[0], views):
        order = np.argsort(component.mixed)  # mixed cells on top: the slack shows
        boxes = np.stack(
            [
                np.column_stack([lower[order, a], lower[order, b]]),
                np.column_stack([upper[order, a], lower[order, b]]),
                np.column_stack([upper[order, a], upper[order, b]]),
                np.column_stack([lower[order, a], upper[order, b]]),
            ],
            axis=1,
        )
        colours = np.where(component.mixed[order], "tab:orange", "tab:green")
        ax.add_collection(PolyCollection(boxes, facecolors=colours, edgecolors="none", alpha=0.35))
        normal = ({0, 1, 2} - {a, b}).pop()
        axis = component.far_centre if component.axial else None
        for body in scene.obstacles:  # cut through the start, normal to the view
            _cut(ax, body, component.start, normal, a, b, scale, axis)
        if not component.axial:  # the object itself, at its start
            _cut(ax, scene.object, component.start, normal, a, b, scale, colour="tab:blue", filled=False)
        start = component.start * scale
        ax.plot(start[a], start[b], "k+", ms=10, mew=2, label="start")
        if not component.axial and b == 1:
            ax.add_patch(
                plt.Circle(
                    (component.far_centre[a] * scale, component.far_centre[b] * scale),
                    component.far_radius * scale,
                    fill=False,
                    ls="--",
                    color="tab:red",
                    label="far region",
                )
            )
        low = np.minimum(lower[:, [a, b]].min(axis=0), start[[a, b]])
        high = np.maximum(upper[:, [a, b]].max(axis=0), start[[a, b]])
        # the obstacles that hold the object lie within its radius of where its centre can go
        pad = FRAME_PAD * np.maximum(high - low, 1e-9) + VIEW_REACH * scene.object_radius * scale
        ax.set_xlim(low[0] - pad[0], high[0] + pad[0])
        ax.set_ylim(low[1] - pad[1], high[1] + pad[1])
        ax.set_aspect("equal")
        horizontal = "radius from the axis + axis x" if component.axial else names[a]
        ax.set_xlabel(f"{horizontal} [{units}]")
        ax.set_ylabel(f"{names[b]} [{units}]")
        ax.grid(True, lw=0.3)
    free, mixed = int((~component.mixed).sum()), int(component.mixed.sum())
    stage = "axial stage, " if component.axial else ""
    fig.suptitle(
        f"proven at s = {component.separation * scale:.4g} {units}: the object's centre stays in these cells "
        f"({stage}{free} free, {mixed} mixed counted free)",
        fontsize=10,
    )
    axes[0][0].legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


__all__ = ["ProofComponent", "component_of", "plot_component"]
