"""Axial symmetry of a scene: a proof over a half-plane of positions instead of all of space.

Reduction
---------
Let ``A`` be a vertical line (world z) through a point ``p``, and ``Z_φ``
the rotation by ``φ`` about it. Replace every obstacle ``K`` by its *axial
core* ``K° = ∩_φ Z_φ K``, the points whose whole circle about ``A`` lies in
``K`` (:func:`axial_core`; an obstacle whose core is empty or not of a known
form is left out). ``K° ⊂ K``, so every pose valid among the obstacles is
valid among the cores, and a proof for the cores is a proof for the scene
(the same argument as leaving out an obstacle,
:meth:`~cageplan.proof.obstacles.ObstacleField.from_scene`). The cores are
symmetric about ``A``: the pose ``(t, R)`` collides iff ``(Z_φ t, Z_φ R)``
does (``Z_φ t`` turning about ``A``).

The far region ``F = {|t - c| >= ρ}`` is symmetric when ``c`` lies on ``A``.
Otherwise, with ``p`` at ``c``'s height, the proof uses
``F' = {|t - p| >= ρ - |p - c|}``, which is symmetric and contains ``F``
(``|t - p| >= |t - c| - |p - c|``): a path that reaches ``F`` reaches ``F'``
first, so a component that never reaches ``F'`` never reaches ``F``. The
candidate axes (:func:`axial_reduction`) are the vertical through ``c`` and
then those of vertical cylinders, capsules, cones and tori among the
effectors (a finger through a ring).

Every pose is such an image of a pose whose position lies in the half-plane
``H = {p + x e_x + z e_z : x >= 0}``. The proof's cells are therefore
``B x Q`` with ``B`` a rectangle of ``H`` (a box whose y range is the single
value ``p_y``); the cell stands for its *orbit* ``∪_φ Z_φ (B x Q)``, a closed
set that is blocked iff the cell is, and the orbits of the cells cover the
configuration space. One translation dimension is gone.

Adjacency of orbits
-------------------
The flood's argument (:mod:`cageplan.proof.flood`) holds for orbits in place
of cells if two cells are joined whenever their orbits' closures meet, that
is, when ``Z_φ (B_1 x Q_1)`` meets ``B_2 x Q_2`` for some ``φ``. The
positions ``Z_φ B_1`` lie in the half-plane turned by ``φ``, which meets
``H`` only on ``A`` unless ``φ = 0``. So either ``φ = 0`` (the ordinary test
of two cells) or both rectangles reach the axis (``x = 0``), their z ranges
meet, and ``Z_φ Q_1`` meets ``Q_2`` for some ``φ``:
:meth:`~cageplan.proof.cells.RotationGrid.axial_adjacent` tests the latter
on the cells' covering balls, minimised over ``φ`` (a superset, as the
ordinary test is). Hence ``CellTree`` joins, besides the ordinary pairs,
every pair of cells on the axis whose z ranges meet and whose rotation
balls pass that test.

When it pays
------------
The cores of boxes the axis crosses (tables, palms) are coaxial cylinders,
which only lose corners far from a cage; a pin beside the axis has no core
at all. :func:`axial_reduction` is therefore offered only when every
*effector* keeps a core (environment bodies may be left out). Measured on
the torus under a fingertip (palm 80 mm up), the reduction took the proof at
0.75 of the threshold from a budget exhausted at 120 s (5D, 500k+ cells) to
proven in about 20 s (4D, 242k cells).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix
from ..scene import Body
from .obstacles import ObstacleBound, ObstacleField

log = logging.getLogger(__name__)

#: The symmetry axis's direction (world z).
AXIS = np.array([0.0, 0.0, 1.0])
#: A core's radius is cut by this fraction of the body's size against rounding: a core must lie inside its body.
CORE_MARGIN = 1e-12
#: Kinds that are symmetric about their local z axis (their core about that axis is themselves).
AXIAL_KINDS = ("cylinder", "capsule", "cone", "torus")


@dataclass(frozen=True, eq=False)
class AxialReduction:
    """The scene's obstacles replaced by their axial cores, and the start turned into the half-plane.

    Attributes
    ----------
    centre : (3,) float
        The point ``p`` of the axis at the far centre's height: the centre of the symmetric far region.
    radius : float
        The symmetric far region's radius, ``ρ - |p - c|`` (see the module docstring).
    field : ObstacleField
        Bounds of the cores.
    kept : tuple of str
        Obstacles that are their own core.
    trimmed : tuple of str
        Obstacles replaced by a smaller core.
    dropped : tuple of str
        Obstacles left out (no core).
    start_position : (3,) float
        The start position turned about the axis into the half-plane ``x >= p_x, y = p_y``.
    start_rotation : (3, 3) float
        The start orientation turned by the same angle.
    """

    centre: np.ndarray
    radius: float
    field: ObstacleField
    kept: tuple
    trimmed: tuple
    dropped: tuple
    start_position: np.ndarray
    start_rotation: np.ndarray


def _turn(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def axial_core(body: Body, centre: np.ndarray) -> Body | None:
    """The largest solid of a known form inside ``body`` that is symmetric about the vertical line through ``centre``.

    - A cylinder, capsule, cone or torus whose axis is that line (exactly: the core must lie inside the body): the
      body itself. (A torus obstacle is bounded through balls that fit its tessellation at every spin,
      :mod:`cageplan.proof.spheres`, so they lie in its core.)
    - A cylinder parallel to the line at distance ``d < r``: the coaxial cylinder of radius ``r - d`` (a circle of
      radius ``ρ`` about the line lies in the disc of radius ``r`` about a point ``d`` away iff ``ρ + d <= r``).
    - A box with an edge direction along the line, which the line crosses at ``p`` inside its cross-section: the
      coaxial cylinder of radius the distance from ``p`` to the cross-section's boundary, with the box's height.
    - A sphere centred on the line: itself.
    - Anything else (meshes, convex pieces, tilted bodies): ``None``.

    Parameters
    ----------
    body : Body
    centre : (3,) float

    Returns
    -------
    core : Body or None
        ``body`` itself when it is its own core.
    """
    shape, pose = body.shape, np.asarray(body.pose, dtype=np.float64)
    if not shape.is_primitive or shape.kind == "ellipsoid":
        return None
    rotation, position = pose[:3, :3], pose[:3, 3]
    margin = CORE_MARGIN * shape.bounding_center_radius()[1]
    distance = float(np.hypot(position[0] - centre[0], position[1] - centre[1]))
    if shape.kind == "sphere":
        return body if distance == 0.0 else None
    # which local axis is vertical: exactly, or the body is not symmetric about any vertical line
    along = rotation.T @ AXIS
    local = int(np.argmax(np.abs(along)))
    if abs(along[local]) != 1.0:
        return None
    if shape.kind in AXIAL_KINDS:
        if local != 2:
            return None
        if distance == 0.0:
            return body
        if shape.kind != "cylinder" or distance + margin >= shape.param("radius"):
            return None
        radius, height = shape.param("radius") - distance - margin, shape.param("height")
    elif shape.kind == "box":
        extents = np.asarray(shape.param("extents"), dtype=np.float64)
        across = [k for k in range(3) if k != local]
        # the line's crossing point in the box's local cross-section
        crossing = rotation.T @ np.array([centre[0] - position[0], centre[1] - position[1], 0.0])
        radius = float(min(0.5 * extents[k] - abs(crossing[k]) for k in across)) - margin
        if radius <= 0.0:
            return None
        height = float(extents[local])
    else:
        return None
    core = Shape.primitive("cylinder", radius=radius, height=height)
    return Body(f"{body.name} (axial core)", core, pose_matrix([centre[0], centre[1], position[2]]))


def candidate_axes(scene, centre: np.ndarray) -> list[np.ndarray]:
    """Points ``p`` (at the far centre's height) of the vertical axes worth trying, best first: the far centre's
    own, then those of vertical axially symmetric effectors.

    Returns
    -------
    points : list of (3,) float
    """
    points = [np.asarray(centre, dtype=np.float64)]
    for body in scene.effectors:
        if body.shape.kind not in AXIAL_KINDS:
            continue
        pose = np.asarray(body.pose, dtype=np.float64)
        if abs(pose[:3, 2] @ AXIS) != 1.0:
            continue
        point = np.array([pose[0, 3], pose[1, 3], centre[2]])
        if not any(np.array_equal(point, known) for known in points):
            points.append(point)
    return points


def axial_reduction(scene, centre, radius: float) -> AxialReduction | None:
    """The scene's axial cores about the first candidate axis (:func:`candidate_axes`) about which every effector
    has a core, or ``None``.

    Parameters
    ----------
    scene : Scene
    centre : (3,) float
        The far region's centre ``c``.
    radius : float
        The far region's radius ``ρ``.

    Returns
    -------
    reduction : AxialReduction or None
    """
    centre = np.asarray(centre, dtype=np.float64)
    effectors = {body.name for body in scene.effectors}
    for point in candidate_axes(scene, centre):
        widened = float(radius - np.linalg.norm(point - centre))
        if widened <= 0.0:
            continue
        bounds, kept, trimmed, dropped = [], [], [], []
        for body in scene.obstacles:
            core = axial_core(body, point)
            if core is None:
                if body.name in effectors:
                    break
                dropped.append(body.name)
                continue
            (kept if core is body else trimmed).append(body.name)
            bounds.append(ObstacleBound.from_body(core))
        else:
            if bounds:
                return _reduction(scene, point, widened, bounds, kept, trimmed, dropped)
    return None


def _reduction(scene, point, radius, bounds, kept, trimmed, dropped) -> AxialReduction:
    position = np.asarray(scene.object.pose[:3, 3], dtype=np.float64)
    rotation = np.asarray(scene.object.pose[:3, :3], dtype=np.float64)
    offset = position - point
    across = float(np.hypot(offset[0], offset[1]))
    angle = float(np.arctan2(offset[1], offset[0])) if across > 0.0 else 0.0
    # exactly in the half-plane (y = p_y), which the cells' y range is
    start = np.array([point[0] + across, point[1], position[2]])
    return AxialReduction(
        point,
        radius,
        ObstacleField(tuple(bounds)),
        tuple(kept),
        tuple(trimmed),
        tuple(dropped),
        start,
        _turn(-angle) @ rotation,
    )
