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

import numpy as np

from .geometry.shapes import Shape
from .scene import Scene

log = logging.getLogger(__name__)


#: Shapes FCL sees as surfaces (BVH meshes) rather than solids.
SURFACE_KINDS = ("mesh", "torus")


def fcl_geometries(shape: Shape) -> list:
    """FCL geometries of a shape in its local frame.

    Primitives are exact solids; meshes (and tori, which FCL lacks) are BVH
    surfaces; convex decompositions are one ``fcl.Convex`` per piece.
    """
    import fcl

    if shape.kind == "box":
        return [fcl.Box(*shape.param("extents"))]
    if shape.kind == "sphere":
        return [fcl.Sphere(shape.param("radius"))]
    if shape.kind == "cylinder":
        return [fcl.Cylinder(shape.param("radius"), shape.param("height"))]
    if shape.kind == "capsule":
        return [fcl.Capsule(shape.param("radius"), shape.param("height"))]
    if shape.kind == "cone":
        return [fcl.Cone(shape.param("radius"), shape.param("height"))]
    if shape.kind == "convex":
        geometries = []
        for piece in shape.pieces:
            faces = np.asarray(piece.faces, dtype=np.int64)
            flat = np.column_stack([np.full(len(faces), 3), faces]).ravel()
            geometries.append(fcl.Convex(np.asarray(piece.vertices, dtype=np.float64), len(faces), flat))
        return geometries
    mesh = shape.to_trimesh()
    bvh = fcl.BVHModel()
    bvh.beginModel(len(mesh.vertices), len(mesh.faces))
    bvh.addSubModel(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64))
    bvh.endModel()
    return [bvh]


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
        for index, body in enumerate(scene.obstacles):
            self.names.append(body.name)
            transform = fcl_transform(body.pose)
            for geometry in fcl_geometries(body.shape):
                self._obstacles.append((index, fcl.CollisionObject(geometry, transform)))
        certified = scene.object.shape.offset(-self.contact)
        planning = scene.object.shape.offset(self.margin - self.contact)
        self._object = [fcl.CollisionObject(g, fcl.Transform()) for g in fcl_geometries(certified)]
        self._planning_object = [fcl.CollisionObject(g, fcl.Transform()) for g in fcl_geometries(planning)]
        self._surface_object = scene.object.shape.kind in SURFACE_KINDS
        self._position = np.zeros(3)
        self._quat = np.array([1.0, 0.0, 0.0, 0.0])
        self._request = fcl.CollisionRequest()
        self._result = fcl.CollisionResult()
        # Unsigned distances: python-fcl's signed (GJK/EPA) distance overshoots
        # a sphere-box gap by ~2e-6 here, the unsigned one is exact. A lower
        # bound is what conservative advancement needs; depth is not.
        self._clearance_request = fcl.DistanceRequest(enable_signed_distance=False)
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
        object_mesh = self.scene.object.shape.to_trimesh()
        object_point = object_mesh.vertices[0] @ rotation.T + np.asarray(position)
        enclosed = []
        for body in self.scene.obstacles:
            body_is_surface = body.shape.kind in SURFACE_KINDS
            if not (body_is_surface or self._surface_object):
                continue
            body_mesh = body.shape.to_trimesh()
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
