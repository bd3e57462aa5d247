"""Ring-type caging (scissors paper): what the handle band allows.

With a finger through a handle hole down to a fingertip height ``s`` above
the table, and the finger running up to the palm, the handle can leave the
finger only by sliding a whole cross-section of its band under the
fingertip. A radial section at angle θ around the hole must then pass
through the gap of height ``s`` between table and fingertip, so no escape
exists while ``s`` is below the band's vertical thickness along every
section. The thinnest section, ``analytic_escape_lower``, is where escape
first becomes possible for a flat-lying object (tilting only makes a band
whose width exceeds its thickness taller).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry.silhouette import Hole


@dataclass(frozen=True)
class BandProfile:
    """Vertical thickness of the band around one hole.

    Attributes
    ----------
    angles_deg : (k,) float
        Directions of the radial sections, from the hole's inscribed centre.
    thickness : (k,) float
        Largest vertical thickness met along each section, from the hole's
        edge out to the silhouette's outside.
    """

    angles_deg: np.ndarray
    thickness: np.ndarray

    @property
    def thinnest(self) -> float:
        return float(self.thickness.min())

    @property
    def thickest(self) -> float:
        return float(self.thickness.max())

    @property
    def thinnest_angle_deg(self) -> float:
        return float(self.angles_deg[int(np.argmin(self.thickness))])


def band_profile(mesh, hole: Hole, silhouette, sections: int = 72, step: float | None = None) -> BandProfile:
    """Thickness of the band around ``hole`` by vertical ray casting.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        In world coordinates, lying on the table (z up).
    hole : Hole
    silhouette : shapely geometry
        The mesh's top view.
    sections : int
        Radial sections, evenly spaced in angle.
    step : float, optional
        Sample spacing along a section; 1/40 of the hole's inscribed diameter by default.
    """
    import shapely

    step = step or hole.inscribed_radius / 20.0
    center = np.asarray(hole.inscribed_center, dtype=np.float64)
    reach = float(np.linalg.norm(np.ptp(np.asarray(mesh.bounds)[:, :2], axis=0)))
    top = float(mesh.bounds[1, 2]) + 1.0
    angles = np.linspace(0.0, 360.0, sections, endpoint=False)
    thickness = np.zeros(sections)
    distances = np.arange(0.0, reach, step)
    for k, angle in enumerate(angles):
        direction = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
        points = center + distances[:, None] * direction
        inside = shapely.contains_xy(silhouette, points[:, 0], points[:, 1])
        if not inside.any():
            continue
        first = int(np.argmax(inside))  # the hole's edge
        outside_after = np.where(~inside[first:])[0]
        last = first + (int(outside_after[0]) if len(outside_after) else len(points) - first)
        samples = points[first:last]
        origins = np.column_stack([samples, np.full(len(samples), top)])
        rays = np.tile([0.0, 0.0, -1.0], (len(samples), 1))
        locations, ray_index, _ = mesh.ray.intersects_location(origins, rays, multiple_hits=True)
        if len(locations) == 0:
            continue
        high = np.full(len(samples), -np.inf)
        low = np.full(len(samples), np.inf)
        np.maximum.at(high, ray_index, locations[:, 2])
        np.minimum.at(low, ray_index, locations[:, 2])
        hit = np.isfinite(high)
        thickness[k] = float((high[hit] - low[hit]).max()) if hit.any() else 0.0
    return BandProfile(angles_deg=angles, thickness=thickness)
