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

#: Sections used when a torus (which FCL lacks) is meshed. Vertices lie on
#: the exact surface; with tube sections divisible by 4 the mesh's lowest and
#: highest points are exact, so a torus at z = minor_radius rests exactly on
#: a table and its vertical thickness is exactly 2 * minor_radius. Between
#: vertices the mesh is inside the torus by at most r (1 - cos(pi/32)) = 0.5 % r.
TORUS_SECTIONS = (64, 32)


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

    def offset(self, distance: float) -> "Shape":
        """The shape grown (``distance > 0``) or eroded (``distance < 0``) by ``|distance|``.

        The result always *contains* the exact offset set: it is exact for
        spheres, capsules, boxes, cylinders and tori, and a scaled copy for
        cones. Meshes are moved along vertex normals, which is approximate at
        sharp features (certification sees the same approximation; the
        offsets used are tiny against any feature).
        """
        if distance == 0:
            return self
        d = float(distance)
        p = dict(self.params)
        if self.kind == "box":
            return Shape.primitive("box", extents=[e + 2 * d for e in p["extents"]])
        if self.kind == "sphere":
            return Shape.primitive("sphere", radius=p["radius"] + d)
        if self.kind in ("cylinder", "capsule"):
            height = p["height"] + (2 * d if self.kind == "cylinder" else 0.0)
            return Shape.primitive(self.kind, radius=p["radius"] + d, height=height)
        if self.kind == "cone":
            # Scaling about the centre moves the base out by (k-1) h/2 and the
            # side by (k-1) h r / (2 slant): choose k so that every face moves by
            # at least d when growing and by at most |d| when eroding.
            r, h = p["radius"], p["height"]
            rates = (2.0 / h, 2.0 * np.hypot(r, h) / (h * r))
            scale = 1.0 + d * (max(rates) if d > 0 else min(rates))
            return Shape.primitive("cone", radius=r * scale, height=h * scale)
        if self.kind == "torus":
            return Shape.primitive("torus", major_radius=p["major_radius"], minor_radius=p["minor_radius"] + d)
        mesh = self.mesh.copy()
        mesh.vertices = mesh.vertices + d * mesh.vertex_normals
        pieces = tuple(ConvexPiece(_offset_convex(piece.vertices, d), piece.faces) for piece in self.pieces)
        return Shape(kind=self.kind, mesh=mesh, pieces=pieces, source=f"{self.source} ({d:+g})")


def _offset_convex(vertices: np.ndarray, distance: float) -> np.ndarray:
    """Move convex-piece vertices away from (or towards) the piece's centroid."""
    centroid = vertices.mean(axis=0)
    direction = vertices - centroid
    norm = np.linalg.norm(direction, axis=1, keepdims=True)
    norm[norm == 0] = 1.0
    return vertices + distance * direction / norm


def _torus_mesh(major_radius: float, minor_radius: float):
    """Torus mesh about local z with its vertices on the exact surface."""
    import trimesh

    major_sections, minor_sections = TORUS_SECTIONS
    return trimesh.creation.torus(
        major_radius=major_radius,
        minor_radius=minor_radius,
        major_sections=major_sections,
        minor_sections=minor_sections,
    )
