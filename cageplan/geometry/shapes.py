"""Shapes: exact primitives, triangle meshes and convex decompositions.

A :class:`Shape` is pure geometry in its own local frame. Primitives are
centred at the origin with their axis along local z, as FCL defines them
(a cone's apex is at ``+height/2``). Conversion to FCL lives in
:mod:`cageplan.world`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Parameters of each primitive type: name -> number of values (1 = scalar).
PRIMITIVE_PARAMS: dict[str, dict[str, int]] = {
    "box": {"extents": 3},
    "sphere": {"radius": 1},
    "cylinder": {"radius": 1, "height": 1},
    "capsule": {"radius": 1, "height": 1},
    "cone": {"radius": 1, "height": 1},
    "torus": {"major_radius": 1, "minor_radius": 1},
}

#: Sections used when a torus (which FCL lacks) is meshed. The tube polygon
#: circumscribes the true circle, so the mesh contains the exact torus.
TORUS_SECTIONS = (64, 24)


@dataclass(frozen=True)
class ConvexPiece:
    """One convex piece of a decomposition.

    Attributes
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int
    """

    vertices: np.ndarray
    faces: np.ndarray


@dataclass(frozen=True)
class Shape:
    """A rigid shape in its local frame.

    Attributes
    ----------
    kind : str
        A key of :data:`PRIMITIVE_PARAMS`, ``"mesh"`` or ``"convex"``.
    params : tuple of (str, value) pairs
        Primitive parameters (empty for meshes).
    mesh : trimesh.Trimesh or None
        The triangle mesh (for meshes, convex sets and tori).
    pieces : tuple of ConvexPiece
        Convex pieces when ``kind == "convex"``.
    source : str
        Where the shape came from, for messages.
    """

    kind: str
    params: tuple = ()
    mesh: object = None
    pieces: tuple = field(default=())
    source: str = ""

    # -- construction -----------------------------------------------------
    @classmethod
    def primitive(cls, kind: str, **params) -> "Shape":
        """Build a primitive from its parameters (see :data:`PRIMITIVE_PARAMS`)."""
        if kind not in PRIMITIVE_PARAMS:
            raise ValueError(f"unknown primitive {kind!r}; expected one of {sorted(PRIMITIVE_PARAMS)}")
        values = []
        for name, count in PRIMITIVE_PARAMS[kind].items():
            value = params[name]
            value = tuple(float(v) for v in value) if count > 1 else float(value)
            values.append((name, value))
        mesh = _torus_mesh(**dict(values)) if kind == "torus" else None
        return cls(kind=kind, params=tuple(values), mesh=mesh, source=kind)

    @classmethod
    def from_mesh(cls, mesh, source: str = "mesh") -> "Shape":
        return cls(kind="mesh", mesh=mesh, source=source)

    # -- queries ------------------------------------------------------------
    @property
    def is_primitive(self) -> bool:
        return self.kind in PRIMITIVE_PARAMS

    def param(self, name: str):
        return dict(self.params)[name]

    def to_trimesh(self):
        """A triangle mesh of the shape (exact for meshes, tessellated for primitives).

        Returns
        -------
        mesh : trimesh.Trimesh
        """
        import trimesh

        if self.mesh is not None:
            return self.mesh
        p = dict(self.params)
        if self.kind == "box":
            return trimesh.creation.box(extents=p["extents"])
        if self.kind == "sphere":
            return trimesh.creation.icosphere(subdivisions=3, radius=p["radius"])
        if self.kind == "cylinder":
            return trimesh.creation.cylinder(radius=p["radius"], height=p["height"], sections=48)
        if self.kind == "capsule":
            return trimesh.creation.capsule(height=p["height"], radius=p["radius"], count=[24, 24])
        if self.kind == "cone":
            cone = trimesh.creation.cone(radius=p["radius"], height=p["height"], sections=48)
            cone.apply_translation([0.0, 0.0, -0.5 * p["height"]])
            return cone
        raise ValueError(f"shape {self.kind!r} has no mesh")

    def local_vertices(self) -> np.ndarray:
        """Vertices bounding the shape, in its local frame.

        Returns
        -------
        vertices : (n, 3) float
        """
        return np.asarray(self.to_trimesh().vertices, dtype=np.float64)

    def bounding_center_radius(self) -> tuple[np.ndarray, float]:
        """Centre of the axis-aligned bounds and the radius about it.

        Returns
        -------
        center : (3,) float
        radius : float
        """
        if self.is_primitive:
            return np.zeros(3), self._primitive_radius()
        vertices = self.local_vertices()
        center = 0.5 * (vertices.min(axis=0) + vertices.max(axis=0))
        return center, float(np.linalg.norm(vertices - center, axis=1).max())

    def _primitive_radius(self) -> float:
        p = dict(self.params)
        if self.kind == "box":
            return 0.5 * float(np.linalg.norm(p["extents"]))
        if self.kind == "sphere":
            return p["radius"]
        if self.kind == "cylinder" or self.kind == "cone":
            return float(np.hypot(p["radius"], 0.5 * p["height"]))
        if self.kind == "capsule":
            return p["radius"] + 0.5 * p["height"]
        return p["major_radius"] + p["minor_radius"]  # torus

    def thinnest_feature(self) -> float:
        """A length no larger than the shape's thinnest part.

        Used to choose a default motion-checking resolution. For meshes it is
        the smallest extent of the oriented bounding box, which is an upper
        bound of the true thinnest section: certification covers the rest.
        """
        p = dict(self.params)
        if self.kind == "box":
            return min(p["extents"])
        if self.kind == "sphere":
            return 2 * p["radius"]
        if self.kind in ("cylinder", "cone"):
            return min(2 * p["radius"], p["height"])
        if self.kind == "capsule":
            return 2 * p["radius"]
        if self.kind == "torus":
            return 2 * p["minor_radius"]
        extents = self.to_trimesh().bounding_box_oriented.primitive.extents
        return float(min(extents))

    # -- transformations ----------------------------------------------------
    def translated(self, offset) -> "Shape":
        """The same shape with its local frame moved so that ``offset`` becomes the origin.

        Only meshes and convex sets can be recentred; primitives are centred already.
        """
        offset = np.asarray(offset, dtype=np.float64)
        if not np.any(offset):
            return self
        if self.is_primitive:
            raise ValueError("primitives are already centred at their origin")
        mesh = self.mesh.copy()
        mesh.apply_translation(-offset)
        pieces = tuple(ConvexPiece(p.vertices - offset, p.faces) for p in self.pieces)
        return Shape(kind=self.kind, params=self.params, mesh=mesh, pieces=pieces, source=self.source)

    def inflated(self, margin: float) -> "Shape":
        """A shape that contains this one grown by ``margin`` in every direction.

        Exact for spheres and capsules, a tight superset for boxes,
        cylinders and cones; meshes are offset along vertex normals, which is
        approximate at sharp features. Only planning uses inflated shapes;
        certification always checks the true shape.
        """
        if margin <= 0:
            return self
        p = dict(self.params)
        if self.kind == "box":
            return Shape.primitive("box", extents=[e + 2 * margin for e in p["extents"]])
        if self.kind == "sphere":
            return Shape.primitive("sphere", radius=p["radius"] + margin)
        if self.kind in ("cylinder", "capsule"):
            height = p["height"] + (2 * margin if self.kind == "cylinder" else 0.0)
            return Shape.primitive(self.kind, radius=p["radius"] + margin, height=height)
        if self.kind == "cone":
            # Grow the cone about its centroid so that every face moves out by >= margin.
            r, h = p["radius"], p["height"]
            slant = np.hypot(r, h)
            scale = 1.0 + margin * max(2.0 / h, slant / (r * h) * 2.0)
            return Shape.primitive("cone", radius=r * scale, height=h * scale)
        if self.kind == "torus":
            return Shape.primitive("torus", major_radius=p["major_radius"], minor_radius=p["minor_radius"] + margin)
        mesh = self.mesh.copy()
        mesh.vertices = mesh.vertices + margin * mesh.vertex_normals
        pieces = tuple(
            ConvexPiece(_grow_convex(piece.vertices, margin), piece.faces) for piece in self.pieces
        )
        return Shape(kind=self.kind, mesh=mesh, pieces=pieces, source=self.source + f" (+{margin:g})")


def _grow_convex(vertices: np.ndarray, margin: float) -> np.ndarray:
    """Push convex-piece vertices away from the piece's centroid by ``margin``."""
    centroid = vertices.mean(axis=0)
    direction = vertices - centroid
    norm = np.linalg.norm(direction, axis=1, keepdims=True)
    norm[norm == 0] = 1.0
    return vertices + margin * 1.8 * direction / norm


def _torus_mesh(major_radius: float, minor_radius: float):
    """Torus mesh about local z whose polygons circumscribe the exact torus."""
    import trimesh

    major_sections, minor_sections = TORUS_SECTIONS
    # Inflate both radii by the polygon's inradius deficit so that the mesh
    # contains the exact torus: the threshold tests compare against 2r.
    tube = minor_radius / np.cos(np.pi / minor_sections)
    ring_outer = (major_radius + tube) / np.cos(np.pi / major_sections)
    ring = ring_outer - tube
    return trimesh.creation.torus(
        major_radius=ring, minor_radius=tube, major_sections=major_sections, minor_sections=minor_sections
    )
