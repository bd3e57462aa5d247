"""Planar caging: polygons in the plane of the table, discs, and an exact free-space oracle."""

from .free_space import (
    Disc,
    FreeSpaceResult,
    OracleThreshold,
    PlanarVerdict,
    SliceSearch,
    escape_threshold,
    planar_escape,
)
from .polygons import (
    EllipsePolygon,
    cross_shape,
    ellipse,
    from_vertices,
    h_shape,
    l_shape,
    mesh_footprint,
    rectangle,
    t_shape,
    triangle,
    u_shape,
)

__all__ = [
    "Disc",
    "EllipsePolygon",
    "FreeSpaceResult",
    "OracleThreshold",
    "PlanarVerdict",
    "SliceSearch",
    "cross_shape",
    "ellipse",
    "escape_threshold",
    "from_vertices",
    "h_shape",
    "l_shape",
    "mesh_footprint",
    "planar_escape",
    "rectangle",
    "t_shape",
    "triangle",
    "u_shape",
]
