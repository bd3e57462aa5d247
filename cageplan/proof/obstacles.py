"""Distance bounds from boxes of points to the obstacles, vectorised.

For a box ``P`` of query points (the places an inner sphere's centre can take
in a cell) every obstacle gives two numbers:

- ``upper >= max_{p in P} dist(p, K)``: if ``upper < ρ`` the obstacle meets
  the ball of radius ``ρ`` about every point of ``P`` (the blocked test);
- ``lower <= min_{p in P} dist(p, K)``: if ``lower >= ρ`` it meets none of them.

``dist(p, K)`` is the Euclidean distance to the solid ``K`` (0 inside).

Exact bounds
------------
For box, sphere, cylinder and capsule obstacles the query box is taken into
the obstacle's frame. Its local axis-aligned bounds contain it (they *are* it
when the obstacle's rotation permutes the axes, as for tables, palms and
vertical pins), so bounds over them are bounds over ``P``. In that frame the
distance is a non-decreasing function of independent per-axis terms:

- box of half-extents ``e``: ``sqrt(Σ_k g_k²)``, ``g_k = max(0, |x_k| - e_k)``;
- sphere of radius ``r``: ``max(0, |x| - r)``;
- cylinder of radius ``r``, half-height ``H`` along z:
  ``sqrt(max(0, ρ - r)² + max(0, |z| - H)²)`` with ``ρ = |(x, y)|``;
- capsule (segment of half-length ``H`` along z, radius ``r``):
  ``max(0, sqrt(ρ² + max(0, |z| - H)²) - r)``.

Over a box (a product of intervals) each term is extremal at an interval end
or, for the minimum, at the point of the interval nearest the obstacle; ``ρ``
is a distance to a point in the plane, whose maximum over a rectangle is at a
corner and whose minimum is at the clamped point. Both bounds are then exact
for the local box.

Other obstacles
---------------
Meshes, tori (their tessellation), cones and convex pieces are bounded through
their own inner spheres (:mod:`cageplan.proof.spheres`): ``K`` contains every
ball ``B(k_j, κ_j)``, so ``dist(p, K) <= min_j max(0, |p - k_j| - κ_j)``, and
the maximum over the box is at its farthest corner from ``k_j``. The lower
bound is the distance to the obstacle's local bounding box, which contains it.
A loose lower bound costs refinement, never soundness.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from .spheres import InnerSpheres, inner_spheres

log = logging.getLogger(__name__)

#: Primitive kinds whose bounds are exact.
EXACT_KINDS = ("box", "sphere", "cylinder", "capsule")
#: Inner spheres per obstacle that has no exact bound.
OBSTACLE_SPHERES = 128


def _interval_gap(a: np.ndarray, b: np.ndarray, half) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest of ``max(0, |x| - half)`` over ``x in [a, b]`` (per component)."""
    low = np.maximum(np.maximum(a - half, -half - b), 0.0)
    high = np.maximum(np.maximum(np.abs(a), np.abs(b)) - half, 0.0)
    return low, high


def _planar_radius(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest distance to the z axis over boxes (columns x and y of ``a``, ``b``)."""
    nearest = np.maximum(np.maximum(a[:, :2], -b[:, :2]), 0.0)
    farthest = np.maximum(np.abs(a[:, :2]), np.abs(b[:, :2]))
    return np.linalg.norm(nearest, axis=1), np.linalg.norm(farthest, axis=1)


@dataclass(frozen=True, eq=False)
class ObstacleBound:
    """One obstacle's distance bounds.

    Attributes
    ----------
    name : str
    kind : str
    params : dict
    rotation : (3, 3) float
    position : (3,) float
    spheres : InnerSpheres or None
        World-frame inner spheres, for kinds without exact bounds.
    local_lower, local_upper : (3,) float
        Local bounding box (for the lower bound of kinds without exact bounds).
    """

    name: str
    kind: str
    params: dict
    rotation: np.ndarray
    position: np.ndarray
    spheres: InnerSpheres | None = None
    local_lower: np.ndarray | None = None
    local_upper: np.ndarray | None = None

    @classmethod
    def from_body(cls, body) -> "ObstacleBound":
        shape = body.shape
        rotation, position = np.asarray(body.pose[:3, :3], dtype=np.float64), np.asarray(body.pose[:3, 3])
        params = dict(shape.params)
        if shape.kind in EXACT_KINDS:
            return cls(body.name, shape.kind, params, rotation, position)
        spheres = inner_spheres(shape, max_spheres=OBSTACLE_SPHERES).transformed(body.pose)
        if shape.kind == "convex":
            vertices = np.concatenate([np.asarray(p.vertices) for p in shape.pieces])
        else:
            vertices = shape.local_vertices()
        return cls(
            body.name, shape.kind, params, rotation, position, spheres, vertices.min(axis=0), vertices.max(axis=0)
        )

    def bounds(self, lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds of the distance to the obstacle over world boxes.

        Parameters
        ----------
        lower, upper : (k, 3) float

        Returns
        -------
        below, above : (k,) float
        """
        if self.spheres is not None:
            return self._sphere_bounds(lower, upper)
        centre = 0.5 * (lower + upper)
        half = 0.5 * (upper - lower)
        local = (centre - self.position) @ self.rotation
        spread = half @ np.abs(self.rotation)  # local bounds of the rotated box: exact for axis permutations
        a, b = local - spread, local + spread
        p = self.params
        if self.kind == "box":
            low, high = _interval_gap(a, b, 0.5 * np.asarray(p["extents"]))
            return np.linalg.norm(low, axis=1), np.linalg.norm(high, axis=1)
        if self.kind == "sphere":
            low, high = _interval_gap(a, b, 0.0)
            r = p["radius"]
            return np.maximum(np.linalg.norm(low, axis=1) - r, 0.0), np.maximum(np.linalg.norm(high, axis=1) - r, 0.0)
        rho_low, rho_high = _planar_radius(a, b)
        z_low, z_high = _interval_gap(a[:, 2], b[:, 2], 0.5 * p["height"])
        r = p["radius"]
        if self.kind == "cylinder":
            return (
                np.hypot(np.maximum(rho_low - r, 0.0), z_low),
                np.hypot(np.maximum(rho_high - r, 0.0), z_high),
            )
        return np.maximum(np.hypot(rho_low, z_low) - r, 0.0), np.maximum(np.hypot(rho_high, z_high) - r, 0.0)  # capsule

    def _sphere_bounds(self, lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        centre = 0.5 * (lower + upper)
        half = 0.5 * (upper - lower)
        local = (centre - self.position) @ self.rotation
        spread = half @ np.abs(self.rotation)
        gap = np.maximum(np.maximum(local - spread - self.local_upper, self.local_lower - local - spread), 0.0)
        below = np.linalg.norm(gap, axis=1)
        above = np.full(len(lower), np.inf)
        k, kappa = self.spheres.centres, self.spheres.radii
        for start in range(0, len(k), 32):
            kk, rr = k[start : start + 32], kappa[start : start + 32]
            far = np.maximum(np.abs(lower[:, None, :] - kk[None]), np.abs(upper[:, None, :] - kk[None]))
            above = np.minimum(above, np.maximum(np.linalg.norm(far, axis=2) - rr[None], 0.0).min(axis=1))
        return below, above


@dataclass(frozen=True, eq=False)
class ObstacleField:
    """Every obstacle of a scene, with the bounds of the nearest one.

    Attributes
    ----------
    obstacles : tuple of ObstacleBound
    """

    obstacles: tuple

    @classmethod
    def from_scene(cls, scene) -> "ObstacleField":
        """Bounds of every obstacle of ``scene``.

        An obstacle that holds no inner sphere (an open mesh) is left out, with a warning: fewer obstacles mean
        a larger free space, so the proof stays sound and merely loses what that body would have blocked.
        """
        from ..errors import GeometryError

        bounds = []
        for body in scene.obstacles:
            try:
                bounds.append(ObstacleBound.from_body(body))
            except GeometryError as error:
                log.warning("proof: obstacle %r left out (%s)", body.name, error)
        return cls(tuple(bounds))

    def __len__(self) -> int:
        return len(self.obstacles)

    def bounds(self, lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of the distance to the union of the obstacles (the nearest one's).

        Returns
        -------
        below, above : (k,) float
            ``min_K lower_K`` and ``min_K upper_K``.
        """
        below = np.full(len(lower), np.inf)
        above = np.full(len(lower), np.inf)
        for obstacle in self.obstacles:
            low, high = obstacle.bounds(lower, upper)
            np.minimum(below, low, out=below)
            np.minimum(above, high, out=above)
        return below, above
