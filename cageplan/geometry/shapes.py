"""Shapes: exact primitives, triangle meshes and convex decompositions.

A :class:`Shape` is pure geometry in its own local frame. Primitives are
centred at the origin with their axis along local z, as FCL defines them
(a cone's apex is at ``+height/2``). The composite primitives (ellipsoid,
tube, cup, dumbbell, bulb), which FCL lacks, carry a mesh and a convex
decomposition built by :mod:`cageplan.geometry.revolve`, centred on the
middle of their bounds. Conversion to FCL lives in :mod:`cageplan.world`.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass, field

import numpy as np

from ..errors import GeometryError

log = logging.getLogger(__name__)

#: Parameters of each primitive type: name -> number of values (1 = scalar).
PRIMITIVE_PARAMS: dict[str, dict[str, int]] = {
    "box": {"extents": 3},
    "sphere": {"radius": 1},
    "cylinder": {"radius": 1, "height": 1},
    "capsule": {"radius": 1, "height": 1},
    "cone": {"radius": 1, "height": 1},
    "torus": {"major_radius": 1, "minor_radius": 1},
    "ellipsoid": {"radii": 3},
    "tube": {"outer_radius": 1, "inner_radius": 1, "height": 1},
    "cup": {"outer_radius": 1, "inner_radius": 1, "height": 1, "bottom": 1},
    "dumbbell": {"sphere_radius": 1, "bar_radius": 1, "bar_length": 1},
    "bulb": {"radius": 1, "neck_radius": 1, "neck_length": 1},
}

#: Primitives FCL lacks that carry a mesh and a convex decomposition (:mod:`cageplan.geometry.revolve`).
COMPOSITE_KINDS = ("ellipsoid", "tube", "cup", "dumbbell", "bulb")

#: Consistency of a primitive's parameters: ``(name, bound)`` pairs, each asking ``params[name] < params[bound]``.
PRIMITIVE_BOUNDS: dict[str, tuple] = {
    "torus": (("minor_radius", "major_radius"),),
    "tube": (("inner_radius", "outer_radius"),),
    "cup": (("inner_radius", "outer_radius"), ("bottom", "height")),
    "dumbbell": (("bar_radius", "sphere_radius"),),
    "bulb": (("neck_radius", "radius"),),
}

#: Hull size above which a mesh's oriented box is computed from a subset of its hull vertices.
OBB_HULL_VERTICES = 4000

#: Sections used when a torus (which FCL lacks) is meshed. Vertices lie on
#: the exact surface; with tube sections divisible by 4 the mesh's lowest and
#: highest points are exact, so a torus at z = minor_radius rests exactly on
#: a table and its vertical thickness is exactly 2 * minor_radius. Between
#: vertices the mesh lies inside the torus, by at most
#: (R + r) (1 - cos(pi/64)) + r (1 - cos(pi/32)) (0.12 % of R + r, plus 0.5 % of r),
#: except on the hole's side: there its chords across the concave ring reach
#: into the hole by up to (R - r) (1 - cos(pi/64)) (0.12 % of R - r; 38 µm for
#: R 40, r 8 mm). Measured against FCL on random poses (session 6).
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
        The triangle mesh (for meshes, convex sets, tori and the :data:`COMPOSITE_KINDS`).
    pieces : tuple of ConvexPiece
        Convex pieces when ``kind == "convex"``, and the convex decomposition of a composite primitive.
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
        given = dict(values)
        for name, bound in unmet_bounds(kind, given):
            raise GeometryError(f"{kind}: {name} must be < {bound} ({given[bound]:g}), got {given[name]:g}")
        mesh, pieces = None, ()
        if kind == "torus":
            mesh = _torus_mesh(**given)
        elif kind in COMPOSITE_KINDS:
            import trimesh

            from .revolve import composite

            if min(np.ravel(list(given.values()))) <= 0.0:
                raise GeometryError(f"{kind}: every parameter must be > 0, got {given}")
            (vertices, faces), parts = composite(kind, given)
            mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
            pieces = tuple(ConvexPiece(v, f) for v, f in parts)
        return cls(kind=kind, params=tuple(values), mesh=mesh, pieces=pieces, source=kind)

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
        if self.kind == "ellipsoid":
            return max(p["radii"])
        if self.kind in ("tube", "cup"):
            return float(np.hypot(p["outer_radius"], 0.5 * p["height"]))
        if self.kind == "dumbbell":
            return 2.0 * p["sphere_radius"] + 0.5 * p["bar_length"]
        if self.kind == "bulb":  # the neck's rim, as far from the centre of the bounds as the sphere's pole
            return float(np.hypot(p["neck_radius"], p["radius"] + 0.5 * p["neck_length"]))
        return p["major_radius"] + p["minor_radius"]  # torus

    def thinnest_feature(self) -> float:
        """A length no larger than the shape's thinnest part.

        Used to choose a default motion-checking resolution. For meshes it is
        the smallest extent of the oriented bounding box, which is an upper
        bound of the true thinnest section: certification covers the rest.
        The box is computed once per shape and travels with it when pickled:
        trimesh's exact box is quadratic in the hull's size (88 s for a
        160k-vertex hull), so a hull of more than ``OBB_HULL_VERTICES``
        vertices is boxed from an evenly spaced subset of them.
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
        if self.kind == "ellipsoid":
            return 2 * min(p["radii"])
        if self.kind == "tube":
            return min(p["outer_radius"] - p["inner_radius"], p["height"])
        if self.kind == "cup":
            return min(p["outer_radius"] - p["inner_radius"], p["bottom"])
        if self.kind == "dumbbell":
            return 2 * p["bar_radius"]
        if self.kind == "bulb":
            return 2 * p["neck_radius"]
        return self._mesh_thinnest

    @functools.cached_property
    def _mesh_thinnest(self) -> float:
        import trimesh

        mesh = self.to_trimesh()
        hull = mesh.convex_hull.vertices
        if len(hull) <= OBB_HULL_VERTICES:
            extents = mesh.bounding_box_oriented.primitive.extents
        else:
            order = np.lexsort(hull.T[::-1])  # a subset that does not depend on the hull's vertex order
            subset = hull[order[:: int(np.ceil(len(hull) / OBB_HULL_VERTICES))]]
            _, extents = trimesh.bounds.oriented_bounds(subset)
        return float(min(extents))

    def __reduce__(self):
        # A trimesh pickles its caches too (normals, adjacency, an oriented box): 224 MB for a 328k-face mesh
        # against 12 MB of vertices and faces. Jobs carry shapes to every worker process: send only the geometry.
        mesh = None
        if self.mesh is not None:
            mesh = (np.asarray(self.mesh.vertices, dtype=np.float64), np.asarray(self.mesh.faces, dtype=np.int64))
        return (
            _rebuild_shape,
            (self.kind, self.params, mesh, self.pieces, self.source, self.__dict__.get("_mesh_thinnest")),
        )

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

        Primitives: the result *contains* the exact offset set. It is exact
        for spheres, capsules, boxes, cylinders and tori, and a scaled copy
        for cones. The composite primitives stay of their kind (tubes erode
        exactly; cups, dumbbells and bulbs keep the sharp edge where two
        parts meet, which the exact erosion rounds): see
        :func:`_composite_offset`.

        Meshes (and the mesh of a convex decomposition): every vertex moves
        inside the cone of its incident faces (:func:`~cageplan.geometry.erosion.cone_offset`).
        Eroding by ``δ = -distance``, every face moves inward by between
        ``κ δ`` and ``δ`` and no point moves farther than ``δ``; the eroded
        solid lies inside the object while ``δ`` is below the mesh's local
        feature size (assumption (A) of :mod:`cageplan.geometry.erosion`,
        which also derives the bounds). Growing, every face moves outward by
        at least ``δ``. The mesh may gain vertices (non-manifold vertices are
        split).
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
        if self.kind in COMPOSITE_KINDS:
            return _composite_offset(self.kind, p, d)
        mesh = _cone_offset_mesh(self.mesh, d, self.source)
        pieces = tuple(ConvexPiece(_offset_convex(piece.vertices, d), piece.faces) for piece in self.pieces)
        return Shape(kind=self.kind, mesh=mesh, pieces=pieces, source=f"{self.source} ({d:+g})")


def unmet_bounds(kind: str, params: dict) -> list:
    """The ``(name, bound)`` pairs of :data:`PRIMITIVE_BOUNDS` that ``params`` break (``name >= bound``)."""
    return [(name, bound) for name, bound in PRIMITIVE_BOUNDS.get(kind, ()) if params[name] >= params[bound]]


def _composite_offset(kind: str, p: dict, d: float) -> Shape:
    """A composite primitive grown (``d > 0``) or eroded (``d < 0``) by ``|d|``: the same kind, new parameters.

    - tube: outer radius ``+ d``, inner ``- d``, height ``+ 2d``. Eroding is
      exact (the distance to a solid of revolution is the distance in its
      meridian plane, and a rectangle erodes to a rectangle); growing gives a
      superset of the exact offset (whose edges are rounded). An inner radius
      that would reach 0 leaves a cylinder.
    - cup: the same, and the bottom ``+ 2d`` (its underside and the cavity's
      floor both move by ``d``). Growing: a superset; eroding: exact except at the
      edge where the floor meets the inner wall, which the exact erosion
      rounds (radius ``|d|``) and this keeps sharp, omitting a ring of
      cross-section ``(1 - π/4) d²``.
    - dumbbell and bulb: every radius ``+ d``, the spheres' centres (and the
      neck's far end, ``+ d``) where they follow. A union's offset is the
      union of its parts' offsets: growing gives a superset (the bar's ends
      are inside the spheres); eroding omits the fillet that the exact
      erosion puts where the bar or neck meets a sphere.
    - ellipsoid: semi-axes ``a_i - |d|`` eroding, which contains the exact
      erosion (its support function ``||(a_i u_i)|| - |d|`` is at most
      ``||((a_i - |d|) u_i)||`` by the triangle inequality); growing,
      ``a_i + d a_max / a_min``, which contains the exact offset.
    """
    if kind == "ellipsoid":
        radii = np.asarray(p["radii"], dtype=np.float64)
        grow = d if d < 0 else d * radii.max() / radii.min()
        return Shape.primitive("ellipsoid", radii=radii + grow)
    if kind in ("tube", "cup"):
        outer, inner, height = p["outer_radius"] + d, p["inner_radius"] - d, p["height"] + 2 * d
        if inner <= 0.0:  # grown past the axis: the cavity is gone
            return Shape.primitive("cylinder", radius=outer, height=height)
        extra = {"bottom": p["bottom"] + 2 * d} if kind == "cup" else {}
        return Shape.primitive(kind, outer_radius=outer, inner_radius=inner, height=height, **extra)
    if kind == "dumbbell":
        centres = 2.0 * p["sphere_radius"] + p["bar_length"]
        if p["bar_length"] - 2 * d <= 0.0:  # grown until the spheres meet: the capsule around them contains it
            return Shape.primitive("capsule", radius=p["sphere_radius"] + d, height=centres)
        return Shape.primitive(
            "dumbbell",
            sphere_radius=p["sphere_radius"] + d,
            bar_radius=p["bar_radius"] + d,
            bar_length=p["bar_length"] - 2 * d,
        )
    return Shape.primitive(
        "bulb", radius=p["radius"] + d, neck_radius=p["neck_radius"] + d, neck_length=p["neck_length"]
    )


def _cone_offset_mesh(mesh, distance: float, source: str):
    """A trimesh offset by :func:`~cageplan.geometry.erosion.cone_offset`."""
    import trimesh

    from .erosion import cone_offset

    result = cone_offset(mesh.vertices, mesh.faces, distance)
    log.debug("%s offset by %+g: kappa %.3g", source, distance, result.kappa)
    return trimesh.Trimesh(vertices=result.vertices, faces=result.faces, process=False)


def _rebuild_shape(kind, params, mesh, pieces, source, thinnest=None) -> Shape:
    """Unpickle a :class:`Shape` from its geometry (see ``Shape.__reduce__``)."""
    if mesh is not None:
        import trimesh

        mesh = trimesh.Trimesh(vertices=mesh[0], faces=mesh[1], process=False)
    shape = Shape(kind=kind, params=params, mesh=mesh, pieces=pieces, source=source)
    if thinnest is not None:
        shape.__dict__["_mesh_thinnest"] = thinnest  # what cached_property would have stored
    return shape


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
