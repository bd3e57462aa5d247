"""Inner spheres: balls ``B(c_i, ρ_i)`` inside a solid, for the blocked test of :mod:`cageplan.proof.classify`.

Soundness needs only one thing of them: every ball lies inside the solid the
collision checks see. How well they fill it decides how tight a proof can be.

- Sphere: the ball itself.
- Capsule: balls of the capsule's radius along its segment.
- Torus: balls on the tube's centre circle. The collision checks see the torus
  as its tessellation (:data:`~cageplan.geometry.shapes.TORUS_SECTIONS`),
  inscribed in the exact torus, so each radius is the exact distance from the
  centre to that mesh.
- Box, cylinder, cone, convex pieces: a greedy medial packing on the exact
  signed distance of the primitive (positive inside): the deepest point, then
  the deepest point farther than ``spacing * ρ`` from every centre so far, and
  so on; each centre is then pushed uphill on the distance by a pattern
  search. The radius is the exact distance to the boundary at the final centre.
- Mesh: the same packing on the Euclidean distance transform of a voxelised
  mesh (an estimate), then every ball is verified on the mesh itself: its
  radius becomes the exact distance from the centre to the nearest triangle,
  and a centre the mesh does not contain is dropped. A watertight mesh is
  required (containment has no meaning otherwise).

Symmetry
--------
With a symmetry group ``G`` (right multiplication, :mod:`cageplan.proof.cells`)
the proof treats the object at ``R`` and at ``R g`` as the same, but a mesh's
group is only checked to a tolerance (:mod:`cageplan.proof.mesh_symmetry`).
:func:`~cageplan.proof.mesh_symmetry.symmetric_spheres` makes the balls sound for it anyway: each radius
becomes ``min_g depth(g⁻¹ c_i)`` (the exact inside distance), so that
``B(c_i, ρ_i) ⊂ g O`` for every ``g``, a ball whose centre some ``g⁻¹`` takes
outside ``O`` is dropped. Derivation: ``G`` is a group, so this is
``g S ⊂ O`` for every ``g`` (``S`` the union of the balls). A valid pose
``(t, R)`` of a path has ``t + R O`` free, hence ``t + R g S`` free for every
``g``: the balls do not collide at any representative ``R g`` of the pose, so
no cell holding one is blocked, and the flood over the fundamental domain
(whose adjacency joins cells modulo ``G``) follows the path as it follows it
without symmetry. Only the blocked test uses the balls; a free or mixed call
merely joins the over-approximation, so the clearance side needs nothing.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError
from ..geometry.shapes import TORUS_SECTIONS

log = logging.getLogger(__name__)

#: Default number of inner spheres of an object.
DEFAULT_MAX_SPHERES = 64
#: A new centre must be farther than this multiple of an earlier sphere's radius from its centre.
DEFAULT_SPACING = 0.5
#: Spheres smaller than this fraction of the deepest one are not worth their cost.
MIN_RADIUS_FRACTION = 0.1
#: Grid points per side of the bounding box when packing.
GRID_POINTS = 48
#: Points sampled on one period of a torus's centre circle to bound the distance to its mesh at every spin.
TORUS_PERIOD_SAMPLES = 65
#: Relative allowance for the rounding of the tessellation's coordinates (its periodicity is exact up to it).
ROUNDING = 1e-12
#: Point-triangle pairs measured per batch when verifying balls on a mesh.
MESH_PAIRS = 1 << 20
#: Pattern-search halvings of the step when pushing a centre uphill.
UPHILL_HALVINGS = 8


@dataclass(frozen=True)
class InnerSpheres:
    """Balls inside a solid, in its local frame.

    Attributes
    ----------
    centres : (m, 3) float
    radii : (m,) float
        All positive.
    """

    centres: np.ndarray
    radii: np.ndarray

    def __len__(self) -> int:
        return len(self.radii)

    @property
    def reach(self) -> float:
        """Largest distance of a centre from the local origin (the lever arm rotations act on)."""
        return float(np.linalg.norm(self.centres, axis=1).max()) if len(self) else 0.0

    def transformed(self, pose: np.ndarray) -> "InnerSpheres":
        """The same balls under a (4, 4) pose."""
        return InnerSpheres(self.centres @ pose[:3, :3].T + pose[:3, 3], self.radii.copy())


# -- exact signed distances of primitives (positive inside) -------------------------------------------------------
def _box_depth(points: np.ndarray, extents) -> np.ndarray:
    half = 0.5 * np.asarray(extents, dtype=np.float64)
    inside = (half - np.abs(points)).min(axis=1)
    outside = np.linalg.norm(np.maximum(np.abs(points) - half, 0.0), axis=1)
    return np.where(inside > 0, inside, -outside)


def _cylinder_depth(points: np.ndarray, radius: float, height: float) -> np.ndarray:
    radial = radius - np.hypot(points[:, 0], points[:, 1])
    axial = 0.5 * height - np.abs(points[:, 2])
    inside = np.minimum(radial, axial)
    outside = np.hypot(np.maximum(-radial, 0.0), np.maximum(-axial, 0.0))
    return np.where(inside > 0, inside, -outside)


def _cone_depth(points: np.ndarray, radius: float, height: float) -> np.ndarray:
    """Depth inside a cone (apex at ``+height/2``): for interior points the distance to the nearer of base and side."""
    rho = np.hypot(points[:, 0], points[:, 1])
    z = points[:, 2]
    base = z + 0.5 * height
    slant = np.hypot(radius, height)
    # The side's line in the (rho, z) half-plane passes through (0, h/2) and (r, -h/2), inward normal -(h, r)/slant.
    side = (-(height * rho) - radius * (z - 0.5 * height)) / slant
    inside = np.minimum(base, side)
    return np.where(inside > 0, inside, np.minimum(inside, 0.0))


def _convex_depth(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Depth inside a convex polytope: the smallest distance to its faces' planes (exact inside)."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    normals = np.cross(b - a, c - a)
    lengths = np.linalg.norm(normals, axis=1)
    keep = lengths > 1e-300
    normals = normals[keep] / lengths[keep, None]
    centroid = vertices.mean(axis=0)
    offsets = np.einsum("fk,fk->f", normals, a[keep])
    flip = normals @ centroid > offsets  # make every normal point outwards
    normals[flip], offsets[flip] = -normals[flip], -offsets[flip]
    return (offsets[None, :] - points @ normals.T).min(axis=1)


def depth_function(shape):
    """A vectorised lower bound of the distance to the boundary inside ``shape`` (exact for primitives).

    Returns ``None`` for meshes (whose depth comes from a voxel grid, then verified).
    """
    p = dict(shape.params)
    if shape.kind == "box":
        return lambda x: _box_depth(x, p["extents"])
    if shape.kind == "cylinder":
        return lambda x: _cylinder_depth(x, p["radius"], p["height"])
    if shape.kind == "cone":
        return lambda x: _cone_depth(x, p["radius"], p["height"])
    if shape.kind == "sphere":
        return lambda x: p["radius"] - np.linalg.norm(x, axis=1)
    if shape.kind == "capsule":

        def capsule(x):
            along = np.clip(x[:, 2], -0.5 * p["height"], 0.5 * p["height"])
            return p["radius"] - np.linalg.norm(x - np.column_stack([0 * along, 0 * along, along]), axis=1)

        return capsule
    if shape.kind == "convex":
        pieces = [(np.asarray(q.vertices, dtype=np.float64), np.asarray(q.faces)) for q in shape.pieces]
        # a ball inside one piece is inside their union: the deepest piece bounds the union's depth
        return lambda x: np.max([_convex_depth(x, v, f) for v, f in pieces], axis=0)
    return None


# -- packing -------------------------------------------------------------------------------------------------------
def greedy_centres(points: np.ndarray, depth: np.ndarray, count: int, spacing: float, floor: float) -> np.ndarray:
    """Indices of a greedy medial packing: deepest first, each farther than ``spacing * depth`` from earlier ones.

    Parameters
    ----------
    points : (n, 3) float
    depth : (n,) float
    count : int
    spacing : float
    floor : float
        Points shallower than this are never chosen.

    Returns
    -------
    chosen : (k,) int
    """
    alive = depth > floor
    chosen = []
    while len(chosen) < count and alive.any():
        index = int(np.argmax(np.where(alive, depth, -np.inf)))
        chosen.append(index)
        alive &= np.linalg.norm(points - points[index], axis=1) > spacing * depth[index]
    return np.asarray(chosen, dtype=np.int64)


def push_uphill(centres: np.ndarray, depth_fn, step: float, halvings: int = UPHILL_HALVINGS) -> np.ndarray:
    """Pattern search on the depth: each centre moves to its deepest neighbour on a shrinking 3×3×3 stencil."""
    stencil = np.array(np.meshgrid(*[[-1.0, 0.0, 1.0]] * 3, indexing="ij")).reshape(3, -1).T
    centres = centres.copy()
    for _ in range(halvings):
        for _ in range(4):
            trial = centres[:, None, :] + step * stencil[None]
            values = depth_fn(trial.reshape(-1, 3)).reshape(len(centres), -1)
            best = values.argmax(axis=1)
            centres = trial[np.arange(len(centres)), best]
        step *= 0.5
    return centres


def _grid(lower: np.ndarray, upper: np.ndarray, points: int) -> tuple[np.ndarray, float]:
    pitch = float((upper - lower).max()) / points
    axes = [np.arange(lo + 0.5 * pitch, hi, pitch) for lo, hi in zip(lower, upper)]
    return np.array(np.meshgrid(*axes, indexing="ij")).reshape(3, -1).T, pitch


def _dedupe(spheres: InnerSpheres, tolerance: float) -> InnerSpheres:
    """Drop balls contained in a bigger one (pattern search may move two centres to the same place)."""
    order = np.argsort(-spheres.radii)
    keep: list[int] = []
    for i in order:
        c, r = spheres.centres[i], spheres.radii[i]
        if all(np.linalg.norm(c - spheres.centres[j]) + r > spheres.radii[j] + tolerance for j in keep):
            keep.append(int(i))
    keep_array = np.asarray(keep, dtype=np.int64)
    return InnerSpheres(spheres.centres[keep_array], spheres.radii[keep_array])


def _primitive_packing(shape, count: int, spacing: float) -> InnerSpheres:
    depth_fn = depth_function(shape)
    if shape.kind == "convex":
        vertices = np.concatenate([np.asarray(q.vertices) for q in shape.pieces])
        lower, upper = vertices.min(axis=0), vertices.max(axis=0)
    else:
        vertices = shape.local_vertices()
        lower, upper = vertices.min(axis=0), vertices.max(axis=0)
    points, pitch = _grid(lower, upper, GRID_POINTS)
    depth = depth_fn(points)
    deepest = float(depth.max())
    if deepest <= 0:
        raise GeometryError(f"shape {shape.source!r} has no interior to pack spheres in")
    chosen = greedy_centres(points, depth, count, spacing, MIN_RADIUS_FRACTION * deepest)
    centres = push_uphill(points[chosen], depth_fn, pitch)
    radii = depth_fn(centres)
    keep = radii > MIN_RADIUS_FRACTION * deepest
    return _dedupe(InnerSpheres(centres[keep], radii[keep]), 1e-9 * deepest)


def _mesh_distances(mesh, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact distance from each point to the mesh's triangles, and whether the mesh contains it.

    Every triangle is measured: ``trimesh.proximity.closest_point`` prunes candidates by bounding boxes and was
    seen to miss the nearest triangle (0.2 µm too far on the hex nut), which would put a ball partly outside.
    """
    from trimesh.triangles import closest_point

    triangles = np.asarray(mesh.triangles, dtype=np.float64)
    distance = np.empty(len(points))
    chunk = max(1, MESH_PAIRS // len(triangles))
    for start in range(0, len(points), chunk):
        part = points[start : start + chunk]
        nearest = closest_point(np.tile(triangles, (len(part), 1, 1)), np.repeat(part, len(triangles), axis=0))
        gaps = np.linalg.norm(nearest - np.repeat(part, len(triangles), axis=0), axis=1)
        distance[start : start + chunk] = gaps.reshape(len(part), len(triangles)).min(axis=1)
    return distance, np.asarray(mesh.contains(points), dtype=bool)


@dataclass(frozen=True, eq=False)
class TriangleIndex:
    """A mesh's triangles with their bounding boxes in an R-tree: exact point-mesh distances up to a cap.

    A triangle within ``cap`` of a point ``p`` has its bounding box within ``cap`` of ``p`` in every coordinate, and
    it lies in the ball of radius ``reach`` (its centroid's largest distance to a vertex) about its centroid. Only
    the triangles whose box meets the cube of half-side ``cap`` about ``p`` (found by the R-tree) and that neither
    the box's nor the ball's distance puts beyond the cap are measured (exactly, with
    ``trimesh.triangles.closest_point``): the answer is the exact distance wherever that is below the cap, without
    measuring every triangle as :func:`_mesh_distances` does. (``trimesh.proximity.closest_point`` sizes its search
    box from an estimate, which is how it came to miss triangles; here the box is the cap.)

    Attributes
    ----------
    triangles : (f, 3, 3) float
    centroids : (f, 3) float
    reach : (f,) float
    lower, upper : (f, 3) float
        Bounding boxes.
    tree : rtree.index.Index
        Over the boxes.
    """

    triangles: np.ndarray
    centroids: np.ndarray
    reach: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    tree: object

    @classmethod
    def of(cls, mesh) -> "TriangleIndex":
        from trimesh.util import bounds_tree

        triangles = np.asarray(mesh.triangles, dtype=np.float64)
        centroids = triangles.mean(axis=1)
        reach = np.linalg.norm(triangles - centroids[:, None, :], axis=2).max(axis=1)
        lower, upper = triangles.min(axis=1), triangles.max(axis=1)
        tree = bounds_tree(np.column_stack([lower, upper])) if len(triangles) else None
        return cls(triangles, centroids, reach, lower, upper, tree)

    def _pairs(self, points: np.ndarray, caps: np.ndarray, slack: float) -> tuple[np.ndarray, np.ndarray]:
        """(point, triangle) pairs whose box meets the cube of half-side ``cap`` about the point (a superset)."""
        reach = (caps + slack)[:, None]
        which, counts = self.tree.intersection_v(points - reach, points + reach)
        return np.repeat(np.arange(len(points)), counts.astype(np.int64)), np.asarray(which, dtype=np.int64)

    def distances(self, points: np.ndarray, caps) -> np.ndarray:
        """``min(cap, distance to the nearest triangle)`` per point.

        Parameters
        ----------
        points : (n, 3) float
        caps : (n,) float
            Non-negative.

        Returns
        -------
        distance : (n,) float
        """
        from trimesh.triangles import closest_point

        points = np.asarray(points, dtype=np.float64)
        caps = np.array(np.broadcast_to(np.asarray(caps, dtype=np.float64), (len(points),)))
        out = caps.copy()
        if len(points) == 0 or len(self.triangles) == 0:
            return out
        # rounding of the bounds: a triangle at the cap must never be skipped
        slack = ROUNDING * (float(np.abs(self.centroids).max()) + float(self.reach.max()) + float(caps.max()))
        who, which = self._pairs(points, caps, slack)
        at = points[who]
        ball = np.linalg.norm(at - self.centroids[which], axis=1) - self.reach[which]
        box = np.linalg.norm(np.maximum(np.maximum(self.lower[which] - at, at - self.upper[which]), 0.0), axis=1)
        keep = np.maximum(ball, box) <= caps[who] + slack
        who, which = who[keep], which[keep]
        for start in range(0, len(who), MESH_PAIRS):
            w, t = who[start : start + MESH_PAIRS], which[start : start + MESH_PAIRS]
            lengths = np.linalg.norm(closest_point(self.triangles[t], points[w]) - points[w], axis=1)
            np.minimum.at(out, w, lengths)
        return out


def _verified(mesh, centres: np.ndarray, radii: np.ndarray) -> InnerSpheres:
    distance, inside = _mesh_distances(mesh, centres)
    radii = np.minimum(radii, distance)
    keep = inside & (radii > 0)
    return InnerSpheres(centres[keep], radii[keep])


def _torus_packing(shape, count: int) -> InnerSpheres:
    """Balls on the tube's centre circle, inside the tessellated torus at *every* spin about its axis.

    An axially symmetric object is modelled by its axis alone (:mod:`cageplan.proof.cells`), so a ball must be
    inside the mesh turned by any angle about z: its radius is the smallest distance from the centre circle to the
    mesh. The tessellation repeats every ``2π / m`` about z (``m`` sections), so one period of the circle is
    sampled every ``s``; the distance is 1-Lipschitz, so the minimum is at least the sampled one less ``s / 2``.
    """
    major, sections = shape.param("major_radius"), TORUS_SECTIONS[0]
    mesh = shape.to_trimesh()
    around = (2.0 * np.pi / sections) * np.linspace(0.0, 1.0, TORUS_PERIOD_SAMPLES)
    circle = np.column_stack([major * np.cos(around), major * np.sin(around), np.zeros(len(around))])
    distance, inside = _mesh_distances(mesh, circle)
    if not inside.all():
        raise GeometryError(f"torus {shape.source!r}: its mesh does not contain the tube's centre circle")
    spacing = 2.0 * major * np.sin(np.pi / sections / (TORUS_PERIOD_SAMPLES - 1))
    radius = min(float(distance.min()) - 0.5 * spacing - ROUNDING * major, shape.param("minor_radius"))
    angles = 2.0 * np.pi * (np.arange(count) + 0.5) / count
    centres = np.column_stack([major * np.cos(angles), major * np.sin(angles), np.zeros(count)])
    return InnerSpheres(centres, np.full(count, radius))


def _mesh_packing(shape, count: int, spacing: float) -> InnerSpheres:
    from scipy import ndimage

    mesh = shape.to_trimesh()
    if not mesh.is_watertight:
        raise GeometryError(
            f"mesh {shape.source!r} is not watertight: inner spheres need a closed surface to be inside of"
        )
    lower, upper = mesh.bounds
    pitch = float((upper - lower).max()) / GRID_POINTS
    voxels = mesh.voxelized(pitch).fill()
    inside = np.asarray(voxels.matrix, dtype=bool)
    # distance (in voxels) to the nearest voxel outside: an estimate of the depth, verified on the mesh below
    depth = (ndimage.distance_transform_edt(np.pad(inside, 1))[1:-1, 1:-1, 1:-1] - 1.0) * pitch
    index = np.argwhere(inside)
    points = np.asarray(voxels.indices_to_points(index), dtype=np.float64)
    values = depth[inside]
    if len(values) == 0 or values.max() <= 0:
        raise GeometryError(f"mesh {shape.source!r} is thinner than the packing grid ({pitch:.3g})")
    chosen = greedy_centres(points, values, count, spacing, MIN_RADIUS_FRACTION * float(values.max()))
    spheres = _verified(mesh, points[chosen], values[chosen] + pitch)  # the exact distance caps the estimate
    floor = MIN_RADIUS_FRACTION * float(spheres.radii.max()) if len(spheres) else 0.0
    keep = spheres.radii > floor
    return InnerSpheres(spheres.centres[keep], spheres.radii[keep])


def inner_spheres(shape, max_spheres: int = DEFAULT_MAX_SPHERES, spacing: float = DEFAULT_SPACING) -> InnerSpheres:
    """Balls inside the solid that the collision checks see for ``shape``.

    Parameters
    ----------
    shape : Shape
        In its local frame (pass the certified, eroded shape for the moving object).
    max_spheres : int
    spacing : float
        Greedy packing: a centre is farther than ``spacing * ρ`` from every earlier centre.

    Returns
    -------
    spheres : InnerSpheres
    """
    if shape.kind == "sphere":
        return InnerSpheres(np.zeros((1, 3)), np.array([shape.param("radius")]))
    if shape.kind == "capsule":
        radius, height = shape.param("radius"), shape.param("height")
        count = int(np.clip(np.ceil(height / (spacing * radius)) + 1, 2, max_spheres))
        z = np.linspace(-0.5 * height, 0.5 * height, count)
        return InnerSpheres(np.column_stack([0 * z, 0 * z, z]), np.full(count, radius))
    if shape.kind == "torus":
        return _torus_packing(shape, max_spheres)
    if shape.kind == "mesh":
        spheres = _mesh_packing(shape, max_spheres, spacing)
    else:
        spheres = _primitive_packing(shape, max_spheres, spacing)
    if len(spheres) == 0:
        raise GeometryError(f"no inner sphere fits in {shape.source!r}")
    radii = spheres.radii
    log.debug("%d inner spheres in %s, radii %.3g..%.3g", len(spheres), shape.source, radii.min(), radii.max())
    return spheres
