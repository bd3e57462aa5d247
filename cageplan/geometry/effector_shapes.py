"""Parametric curved effectors, each built in its *contact frame*.

The contact frame has its origin at the effector's contact point and z
pointing towards the object (out of a cup's opening, off a plate's face).
Moving an effector away from the object is a translation along its -z.

| kind | parameters | contact point |
|---|---|---|
| ``hemispherical_cup`` | ``radius`` (inner), ``wall`` | inner pole of the hemisphere |
| ``torus_ring`` | ``inner_radius`` (hole), ``tube_radius`` | centre of the ring |
| ``half_cylinder`` | ``radius`` (inner), ``length``, ``wall`` | middle of the inner bottom line (axis along x) |
| ``plate`` | ``side``, ``thickness`` | centre of the contact face |
| ``cylinder`` | ``radius``, ``length`` | middle of the top line of the side (axis along x) |
"""

from __future__ import annotations

import numpy as np

from .shapes import Shape
from .transforms import pose_matrix, rpy_to_matrix

EFFECTOR_KINDS: dict[str, tuple[str, ...]] = {
    "hemispherical_cup": ("radius", "wall"),
    "torus_ring": ("inner_radius", "tube_radius"),
    "half_cylinder": ("radius", "length", "wall"),
    "plate": ("side", "thickness"),
    "cylinder": ("radius", "length"),
}

ARC_SECTIONS = 48


def effector_shape(kind: str, params: dict) -> tuple[Shape, np.ndarray]:
    """The shape of a parametric effector and its pose in the contact frame.

    Returns
    -------
    shape : Shape
    offset : (4, 4) float
        Pose of the shape's own frame in the contact frame.
    """
    import trimesh

    p = params
    if kind == "hemispherical_cup":
        r, t = p["radius"], p["wall"]
        angles = np.linspace(0.0, 0.5 * np.pi, ARC_SECTIONS)
        # profile in (radial, axial), sphere centre at axial r: the inner arc from
        # the pole (origin) up to the rim, then the outer arc back down to -t
        inner = np.column_stack([r * np.sin(angles), r - r * np.cos(angles)])
        outer = np.column_stack([(r + t) * np.sin(angles), r - (r + t) * np.cos(angles)])[::-1]
        profile = np.vstack([[[0.0, 0.0]], inner[1:], outer[:-1], [[0.0, -t]]])
        mesh = trimesh.creation.revolve(profile[::-1], sections=ARC_SECTIONS * 2)
        mesh.fix_normals()
        return Shape.from_mesh(mesh, source=kind), np.eye(4)
    if kind == "torus_ring":
        hole, tube = p["inner_radius"], p["tube_radius"]
        return Shape.primitive("torus", major_radius=hole + tube, minor_radius=tube), np.eye(4)
    if kind == "half_cylinder":
        r, length, t = p["radius"], p["length"], p["wall"]
        angles = np.linspace(np.pi, 2.0 * np.pi, ARC_SECTIONS)
        inner = np.column_stack([r * np.cos(angles), r + r * np.sin(angles)])
        outer = np.column_stack([(r + t) * np.cos(angles), r + (r + t) * np.sin(angles)])[::-1]
        import shapely

        section = shapely.Polygon(np.vstack([inner, outer]))
        mesh = trimesh.creation.extrude_polygon(section, length)
        # extruded along z: turn so the axis runs along x, the opening faces +z
        mesh.apply_translation([0, 0, -0.5 * length])
        mesh.apply_transform(pose_matrix(rotation=rpy_to_matrix([90, 0, 90])))
        return Shape.from_mesh(mesh, source=kind), np.eye(4)
    if kind == "plate":
        side, thickness = p["side"], p["thickness"]
        return Shape.primitive("box", extents=[side, side, thickness]), pose_matrix([0, 0, -0.5 * thickness])
    if kind == "cylinder":
        r, length = p["radius"], p["length"]
        return (
            Shape.primitive("cylinder", radius=r, height=length),
            pose_matrix([0, 0, -r], rpy_to_matrix([0, 90, 0])),
        )
    raise ValueError(f"unknown effector kind {kind!r}; expected one of {sorted(EFFECTOR_KINDS)}")
