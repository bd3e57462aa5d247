"""Top-view silhouettes of meshes and their through-holes.

The silhouette is the exact union of the mesh's triangles projected on the
table plane. (trimesh's fast ``projected(precise=False)`` fills one of the two
handle holes of the YCB scissors scan although vertical rays pass through
it; the exact union does not.)
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from .ellipse import Ellipse, fit_ellipse

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Hole:
    """A through-hole of a top-view silhouette.

    Attributes
    ----------
    ring : (n, 2) float
        Boundary points.
    area : float
    centroid : (2,) float
    ellipse : Ellipse
        Least-squares fit to the boundary.
    inscribed_center : (2,) float
        Centre of the largest circle inside the hole.
    inscribed_radius : float
    """

    ring: np.ndarray
    area: float
    centroid: np.ndarray
    ellipse: Ellipse
    inscribed_center: np.ndarray
    inscribed_radius: float

    @property
    def polygon(self):
        import shapely

        return shapely.Polygon(self.ring)


def top_view(vertices: np.ndarray, faces: np.ndarray):
    """Exact top-view silhouette: the union of the projected triangles.

    Parameters
    ----------
    vertices : (n, 3) float
        World coordinates.
    faces : (m, 3) int

    Returns
    -------
    silhouette : shapely.MultiPolygon or shapely.Polygon
    """
    import shapely

    triangles = np.asarray(vertices, dtype=np.float64)[np.asarray(faces)][:, :, :2]
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    doubled_area = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    keep = doubled_area > 1e-12 * max(float(doubled_area.max()), 1e-300)
    polygons = shapely.polygons(np.concatenate([triangles[keep], triangles[keep][:, :1]], axis=1))
    return shapely.make_valid(shapely.union_all(polygons))


#: Interior rings smaller than this fraction of the silhouette's area are
#: numerical slivers of the triangle union, not holes.
SLIVER_FRACTION = 1e-9


def through_holes(silhouette, min_area: float = 0.0) -> list[Hole]:
    """Interior rings of a silhouette with an area of at least ``min_area``, largest first."""
    import shapely

    polygons = list(getattr(silhouette, "geoms", [silhouette]))
    min_area = max(min_area, SLIVER_FRACTION * float(silhouette.area))
    holes = []
    for polygon in polygons:
        if polygon.geom_type != "Polygon":
            continue
        for interior in polygon.interiors:
            hole = shapely.Polygon(interior)
            if hole.area < min_area or hole.area <= 0:
                continue
            ring = np.asarray(interior.coords)[:-1]
            circle = shapely.maximum_inscribed_circle(hole)
            center = np.asarray(circle.coords[0])
            radius = float(np.linalg.norm(np.asarray(circle.coords[1]) - center))
            # one vectorised call (the same points as 128 interpolate calls, without their Python overhead)
            sampled = shapely.get_coordinates(
                shapely.line_interpolate_point(interior, np.linspace(0, 1, 128, endpoint=False), normalized=True)
            )
            holes.append(
                Hole(
                    ring=ring,
                    area=float(hole.area),
                    centroid=np.asarray(hole.centroid.coords[0]),
                    ellipse=fit_ellipse(sampled),
                    inscribed_center=center,
                    inscribed_radius=radius,
                )
            )
    holes.sort(key=lambda h: -h.area)
    return holes


def handle_pair(holes: list[Hole]) -> tuple[int, ...]:
    """Indices of the handle holes, chosen as the scissors paper does.

    Among all pairs of holes, the pair whose ellipses' major and minor axes
    differ least (``|Δl| + |Δs|`` smallest). With a single hole, that hole.

    Returns
    -------
    indices : tuple of int
        One or two indices into ``holes``; empty when there are none.
    """
    if len(holes) < 2:
        return tuple(range(len(holes)))
    best, best_cost = None, np.inf
    for i in range(len(holes)):
        for j in range(i + 1, len(holes)):
            a, b = holes[i].ellipse, holes[j].ellipse
            cost = abs(2 * a.semi_major - 2 * b.semi_major) + abs(2 * a.semi_minor - 2 * b.semi_minor)
            if cost < best_cost:
                best, best_cost = (i, j), cost
    return best
