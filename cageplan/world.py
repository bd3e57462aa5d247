"""Collision world: a Scene turned into FCL objects, built once.

The object is the only moving body. Two versions of it are kept (see
:class:`~cageplan.tolerances.Tolerances`):

- the *certified* shape, the object eroded by the contact tolerance ``δ``:
  touching within ``δ`` is contact, not collision. Start checks and
  certification use it.
- the *planning* shape, eroded by only ``δ - ε``: the planner's paths then
  keep about ``ε`` of clearance from the certified shape (docs/architecture.md §5).
"""

from __future__ import annotations

import logging
from collections import OrderedDict

import numpy as np

from .certify import Separations
from .geometry.shapes import Shape
from .geometry.support import primitive_support, vertex_support
from .scene import Scene

log = logging.getLogger(__name__)


#: Shapes FCL sees as surfaces (BVH meshes) rather than solids.
SURFACE_KINDS = ("mesh", "torus", "ellipsoid", "tube", "cup", "dumbbell", "bulb")


def fcl_geometries(shape: Shape) -> list:
    """FCL geometries of a shape in its local frame.

    Primitives are exact solids; meshes (and tori, which FCL lacks) are BVH
    surfaces; convex decompositions are one ``fcl.Convex`` per piece.
    """
    return [geometry for geometry, _ in fcl_parts(shape)]


def fcl_parts(shape: Shape) -> list:
    """``(fcl geometry, Support or None)`` pairs of a shape, the support built from what FCL is given.

    Returns
    -------
    parts : list of (fcl.CollisionGeometry, Support)
        See :func:`fcl_geometries`; :mod:`cageplan.geometry.support` for the supports.
    """
    import fcl

    if shape.kind in FCL_PRIMITIVES:
        geometry = FCL_PRIMITIVES[shape.kind](fcl, shape)
        return [(geometry, primitive_support(shape.kind, shape))]
    if shape.kind == "convex":
        parts = []
        for piece in shape.pieces:
            faces = np.asarray(piece.faces, dtype=np.int64)
            flat = np.column_stack([np.full(len(faces), 3), faces]).ravel()
            vertices = np.asarray(piece.vertices, dtype=np.float64)
            parts.append((fcl.Convex(vertices, len(faces), flat), vertex_support(vertices)))
        return parts
    mesh = shape.to_trimesh()
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    bvh = fcl.BVHModel()
    bvh.beginModel(len(mesh.vertices), len(mesh.faces))
    bvh.addSubModel(vertices, np.asarray(mesh.faces, dtype=np.int64))
    bvh.endModel()
    # a surface lies inside the hull of its vertices, so their maximum bounds it
    return [(bvh, vertex_support(vertices))]


#: Worlds built lately share their FCL geometries and meshes: a BVH of a 4,000-triangle torus takes 7 ms to build,
#: more than a whole escape query at an easy separation. Shapes are immutable, so (the shape itself, what) is the key.
PARTS_CACHE_SIZE = 32
_parts_cache: OrderedDict = OrderedDict()


def shared_parts(shape: Shape, offset: float) -> list:
    """:func:`fcl_parts` of ``shape.offset(offset)``, reusing those of a recent world (geometries are read-only).

    Parameters
    ----------
    shape : Shape
    offset : float
        Growth (> 0) or erosion (< 0), as :meth:`Shape.offset`.

    Returns
    -------
    parts : list of (fcl.CollisionGeometry, Support)
    """
    return _shared(shape, ("parts", float(offset)), lambda: fcl_parts(shape.offset(offset)))


def shared_mesh(shape: Shape):
    """:meth:`Shape.to_trimesh`, reusing a recent world's (read-only: tessellating a cylinder takes 3 ms)."""
    return _shared(shape, ("mesh",), shape.to_trimesh)


def _shared(shape: Shape, what: tuple, build):
    """What ``build()`` makes of ``shape``, from the cache when a recent world made it already."""
    key = (id(shape),) + what
    hit = _parts_cache.get(key)
    if hit is not None and hit[0] is shape:
        _parts_cache.move_to_end(key)
        return hit[1]
    made = build()
    _parts_cache[key] = (shape, made)  # holding the shape keeps its id from being reused
    while len(_parts_cache) > PARTS_CACHE_SIZE:
        _parts_cache.popitem(last=False)
    return made


#: Shapes FCL has as exact solids, and how each is made.
FCL_PRIMITIVES = {
    "box": lambda fcl, shape: fcl.Box(*shape.param("extents")),
    "sphere": lambda fcl, shape: fcl.Sphere(shape.param("radius")),
    "cylinder": lambda fcl, shape: fcl.Cylinder(shape.param("radius"), shape.param("height")),
    "capsule": lambda fcl, shape: fcl.Capsule(shape.param("radius"), shape.param("height")),
    "cone": lambda fcl, shape: fcl.Cone(shape.param("radius"), shape.param("height")),
}


def fcl_transform(pose: np.ndarray):
    """fcl.Transform of a (4, 4) float pose."""
    import fcl

    return fcl.Transform(np.asarray(pose[:3, :3], dtype=np.float64), np.asarray(pose[:3, 3], dtype=np.float64))


class CollisionWorld:
    """FCL objects of one Scene.

    Parameters
    ----------
    scene : Scene
    contact : float
        Contact tolerance ``δ``, in scene units.
    margin : float
        Planning margin ``ε`` (< ``δ`` for touching starts to be valid).
    """

    def __init__(self, scene: Scene, contact: float = 0.0, margin: float = 0.0):
        import fcl

        self._fcl = fcl
        self.scene = scene
        self.contact = float(contact)
        self.margin = float(margin)
        self.names: list[str] = []
        self._obstacles: list = []  # (name index, CollisionObject)
        # per obstacle geometry: its support and pose, for directional advancement (separation)
        self._obstacle_supports: list = []
        for index, body in enumerate(scene.obstacles):
            self.names.append(body.name)
            transform = fcl_transform(body.pose)
            for geometry, support in shared_parts(body.shape, 0.0):
                self._obstacles.append((index, fcl.CollisionObject(geometry, transform)))
                pose = np.asarray(body.pose, dtype=np.float64)
                self._obstacle_supports.append((support, pose[:3, :3].copy(), pose[:3, 3].copy()))
        certified_parts = shared_parts(scene.object.shape, -self.contact)
        planning_parts = shared_parts(scene.object.shape, self.margin - self.contact)
        self._object = [fcl.CollisionObject(g, fcl.Transform()) for g, _ in certified_parts]
        self._object_supports = [support for _, support in certified_parts]
        self._planning_object = [fcl.CollisionObject(g, fcl.Transform()) for g, _ in planning_parts]
        self._surface_object = scene.object.shape.kind in SURFACE_KINDS
        self._position = np.zeros(3)
        self._quat = np.array([1.0, 0.0, 0.0, 0.0])
        self._request = fcl.CollisionRequest()
        self._result = fcl.CollisionResult()
        # Unsigned distances: python-fcl's signed (GJK/EPA) distance overshoots
        # a sphere-box gap by ~2e-6 here, the unsigned one is exact. A lower
        # bound is what conservative advancement needs; depth is not.
        self._clearance_request = fcl.DistanceRequest(enable_signed_distance=False)
        self._separation_request = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=False)
        self.checks = 0

    # -- posing ----------------------------------------------------------------
    def _place(self, objects, position, quat) -> None:
        p, q = self._position, self._quat
        p[0], p[1], p[2] = position
        q[0], q[1], q[2], q[3] = quat
        for obj in objects:
            obj.setTranslation(p)
            obj.setQuatRotation(q)

    # -- checks ------------------------------------------------------------------
    def is_free(self, position, quat) -> bool:
        """Planning check: the planning shape touches nothing.

        Parameters
        ----------
        position : (3,) float
            Centre of the (centred) object.
        quat : (4,) float
            ``(w, x, y, z)``.
        """
        self.checks += 1
        self._place(self._planning_object, position, quat)
        collide, request, result = self._fcl.collide, self._request, self._result
        for obj in self._planning_object:
            for _, obstacle in self._obstacles:
                if collide(obj, obstacle, request, result):
                    return False
        return True

    def colliding(self, position, quat, planning: bool = False) -> list[str]:
        """Names of the obstacles the certified (or planning) shape collides with at this pose."""
        objects = self._planning_object if planning else self._object
        self._place(objects, position, quat)
        hits = []
        for index, obstacle in self._obstacles:
            for obj in objects:
                if self._fcl.collide(obj, obstacle, self._request, self._fcl.CollisionResult()):
                    hits.append(self.names[index])
                    break
        return sorted(set(hits), key=hits.index)

    def clearance(self, position, quat) -> float:
        """Smallest signed distance of the certified shape to any obstacle (<= 0: deeper than δ)."""
        self._place(self._object, position, quat)
        best = np.inf
        distance, request, result_type = self._fcl.distance, self._clearance_request, self._fcl.DistanceResult
        for _, obstacle in self._obstacles:
            for obj in self._object:
                d = distance(obj, obstacle, request, result_type())
                if d < best:
                    best = d
                    if best <= 0.0:
                        return float(best)
        return float(best)

    # -- directional conservative advancement ------------------------------------
    @property
    def pair_count(self) -> int:
        """Pairs (certified object piece, obstacle geometry) that :meth:`separation` measures."""
        return len(self._object) * len(self._obstacles)

    @property
    def pair_radii(self) -> np.ndarray:
        """``(pair_count,)`` float: each pair's object piece's largest distance from the object's centre."""
        radii = [support.radius for support in self._object_supports]
        return np.repeat(np.asarray(radii, dtype=np.float64), len(self._obstacles))

    def separations(self) -> Separations:
        """This world's per-pair oracle for directional certification (:func:`cageplan.certify.certify_path`)."""
        return Separations(self.separation, self.pair_radii)

    def separation(self, position, quat, pair: int) -> tuple:
        """Distance and a separating direction of one pair at a pose.

        Parameters
        ----------
        position : (3,) float
        quat : (4,) float
        pair : int
            ``piece * len(obstacle geometries) + obstacle geometry``.

        Returns
        -------
        distance : float
            FCL's (unsigned) distance between the certified piece and the obstacle geometry.
        direction : (3,) float
            Unit world direction from the piece's nearest point to the obstacle's.
        gap : float
            ``min_B n . x - max_A n . x`` along that direction, from the exact support functions
            (:mod:`cageplan.geometry.support`): when positive, the plane between them separates the pair, whatever
            FCL's accuracy. ``-inf`` when it cannot be computed (touching, or a geometry without a support).
        """
        piece, obstacle = divmod(int(pair), len(self._obstacles))
        obj = self._object[piece]
        obj.setTranslation(np.asarray(position, dtype=np.float64))
        obj.setQuatRotation(np.asarray(quat, dtype=np.float64))
        result = self._fcl.DistanceResult()
        d = float(self._fcl.distance(obj, self._obstacles[obstacle][1], self._separation_request, result))
        own = self._object_supports[piece]
        other, rotation, origin = self._obstacle_supports[obstacle]
        a, b = result.nearest_points
        n = np.asarray(b, dtype=np.float64) - np.asarray(a, dtype=np.float64)
        length = float(np.sqrt(n @ n))
        if d <= 0.0 or length <= 0.0 or own is None or other is None:
            return d, np.zeros(3), -np.inf
        n /= length
        own_rotation = obj.getRotation()
        top = float(n @ position) + own.value(own_rotation.T @ n)
        bottom = float(n @ origin) - other.value(-(rotation.T @ n))
        return d, n, bottom - top

    def contained_in(self, position, quat) -> list[str]:
        """Obstacles that enclose the object (or that it encloses) without touching.

        FCL meshes are surfaces, so a mesh object floating inside a mesh
        effector reports no collision. Checks one vertex of each side against
        the other's mesh; only meaningful for watertight meshes.
        """
        from .geometry.transforms import quat_to_matrix

        surfaces = [body for body in self.scene.obstacles if body.shape.kind in SURFACE_KINDS]
        if not surfaces and not self._surface_object:
            return []  # solids only: FCL already reports containment as collision
        rotation = quat_to_matrix(quat)
        object_mesh = shared_mesh(self.scene.object.shape)
        object_point = object_mesh.vertices[0] @ rotation.T + np.asarray(position)
        enclosed = []
        for body in self.scene.obstacles:
            body_is_surface = body.shape.kind in SURFACE_KINDS
            if not (body_is_surface or self._surface_object):
                continue
            body_mesh = shared_mesh(body.shape)
            if body_is_surface and body_mesh.is_watertight:
                local = (object_point - body.pose[:3, 3]) @ body.pose[:3, :3]
                if bool(body_mesh.contains(local[None])[0]):
                    enclosed.append(body.name)
                    continue
            if self._surface_object and object_mesh.is_watertight:
                point = body.pose[:3, :3] @ body_mesh.vertices[0] + body.pose[:3, 3]
                local = (point - np.asarray(position)) @ rotation
                if bool(object_mesh.contains(local[None])[0]):
                    enclosed.append(body.name)
        return enclosed
