r"""Meshes and convex pieces of the composite primitives: ellipsoid, tube, cup, dumbbell and bulb.

FCL has none of these solids, so each primitive carries a triangle mesh (what
FCL sees as a BVH surface and what views draw) and a convex decomposition
(:class:`~cageplan.geometry.shapes.ConvexPiece`\ s whose union is the solid
the mesh bounds; a solid FCL can use as ``fcl.Convex`` pieces). All but the
ellipsoid are solids of revolution about local z, centred on the middle of
their bounds:

- ``tube`` (hollow cylinder): the ring ``inner_radius <= ρ <= outer_radius``,
  ``|z| <= height / 2``;
- ``cup`` (bottomed hollow cylinder): a cylinder of ``outer_radius`` and
  ``height`` with a cavity of ``inner_radius`` open at ``+z``, its floor
  ``bottom`` above the cup's underside;
- ``dumbbell``: two spheres of ``sphere_radius`` whose surfaces are
  ``bar_length`` apart along z, joined by a bar (a cylinder of
  ``bar_radius``) between their centres;
- ``bulb``: a sphere of ``radius`` with a neck (a cylinder of
  ``neck_radius``) from its centre up to ``neck_length`` beyond its top;
  the sphere's centre is at ``z = -neck_length / 2``;
- ``ellipsoid``: semi-axes ``radii`` along local x, y and z.

Tessellation error, stated: every vertex lies on the exact surface, except
on surfaces that curve away from the solid (the inner wall of a tube or cup),
whose vertices lie on the circumscribed polygon (radius ``r / cos(π/n)``),
so the mesh and its pieces lie *inside* the exact solid everywhere: a cage
verdict on them is not helped by tessellation. The deepest a face lies inside
is ``ρ (1 - cos(π / n))`` for a ring of radius ``ρ`` (``n`` = ``SECTIONS``
= 48: 0.21 % of ``ρ``), and likewise along the spheres' arcs (steps of at
most ``ARC_STEP``). With ``n`` divisible by 4 and the poles and equators on
the mesh, the axis-aligned extents of every shape are exact.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import GeometryError

#: Sections around the axis (divisible by 4: the extents along x and y are exact).
SECTIONS = 48
#: Longest step along a sphere's meridian arc, in radians (as the sections' 7.5°).
ARC_STEP = 2.0 * math.pi / SECTIONS


def revolve(profile, sections: int = SECTIONS, *, closed: bool = False, circumscribed=()) -> tuple:
    """A closed triangle mesh of a profile turned about the z axis.

    Parameters
    ----------
    profile : (m, 2) float
        ``(ρ, z)`` points, ``ρ >= 0``. Open (``closed=False``): the first
        and last points are on the axis (``ρ = 0``) and no other is. Closed:
        a loop with no point on the axis (its last point joins its first).
    sections : int
    closed : bool
    circumscribed : sequence of int
        Profile points whose ring is the polygon circumscribed about their
        circle (radius ``ρ / cos(π / sections)``) instead of inscribed in it.

    Returns
    -------
    vertices : (k, 3) float
    faces : (f, 3) int
        Outward-facing triangles.
    """
    points = np.asarray(profile, dtype=np.float64)
    scale = 1.0 / math.cos(math.pi / sections)
    angles = 2.0 * math.pi * np.arange(sections) / sections
    cos, sin = np.cos(angles), np.sin(angles)
    vertices, rings = [], []  # rings[i]: vertex indices of point i (one index for a point on the axis)
    for index, (rho, z) in enumerate(points):
        if rho == 0.0:
            rings.append([len(vertices)])
            vertices.append([0.0, 0.0, z])
            continue
        radius = rho * (scale if index in circumscribed else 1.0)
        rings.append(list(range(len(vertices), len(vertices) + sections)))
        vertices.extend(np.column_stack([radius * cos, radius * sin, np.full(sections, z)]).tolist())
    faces = []
    count = len(points)
    for i in range(count if closed else count - 1):
        a, b = rings[i], rings[(i + 1) % count]
        for k in range(sections):
            k1 = (k + 1) % sections
            if len(a) == 1:
                faces.append([a[0], b[k1], b[k]])
            elif len(b) == 1:
                faces.append([a[k], a[k1], b[0]])
            else:
                faces.extend([[a[k], a[k1], b[k1]], [a[k], b[k1], b[k]]])
    vertices, faces = np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int64)
    if _signed_volume(vertices, faces) < 0.0:  # the profile ran the other way round: turn every face over
        faces = faces[:, ::-1].copy()
    return vertices, faces


def _signed_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def arc(centre_z: float, radius: float, start: float, stop: float) -> np.ndarray:
    """``(ρ, z)`` points of a sphere's meridian from latitude ``start`` to ``stop`` (radians), both included.

    Returns
    -------
    points : (k, 2) float
        Steps of at most :data:`ARC_STEP`; the equator is among them when the arc crosses it (so the sphere's
        extent across the axis is exact) and the poles (``±π/2``) land on the axis exactly.
    """
    breaks = [start] + ([0.0] if start < 0.0 < stop else []) + [stop]
    phi = [start]
    for a, b in zip(breaks[:-1], breaks[1:]):
        steps = max(1, math.ceil((b - a) / ARC_STEP - 1e-9))
        phi.extend(np.linspace(a, b, steps + 1)[1:])
    phi = np.asarray(phi)
    rho = radius * np.cos(phi)
    rho[np.isclose(np.abs(phi), 0.5 * math.pi, rtol=0.0, atol=1e-15)] = 0.0
    return np.column_stack([rho, centre_z + radius * np.sin(phi)])


def _sphere_profile(centre_z: float, radius: float, junction: float) -> np.ndarray:
    """A whole sphere's meridian, pole to pole, with the latitude ``junction`` among its points."""
    return np.vstack(
        [arc(centre_z, radius, -0.5 * math.pi, junction), arc(centre_z, radius, junction, 0.5 * math.pi)[1:]]
    )


def _disc_profile(radius: float, low: float, high: float) -> np.ndarray:
    return np.array([[0.0, low], [radius, low], [radius, high], [0.0, high]])


def _sector(inner: float, outer: float, low: float, high: float, k: int, sections: int):
    """One convex sector of a ring: ``k``-th of ``sections``, its inner edge on the circumscribed polygon."""
    inner = inner / math.cos(math.pi / sections)
    t0, t1 = 2.0 * math.pi * k / sections, 2.0 * math.pi * (k + 1) / sections
    corners = [(inner, t0), (outer, t0), (outer, t1), (inner, t1)]
    ring = [[rho * math.cos(t), rho * math.sin(t)] for rho, t in corners]
    vertices = np.array([[x, y, low] for x, y in ring] + [[x, y, high] for x, y in ring], dtype=np.float64)
    # a hexahedron: bottom 0-3, top 4-7, the quadrilateral (0, 1, 2, 3) counter-clockwise seen from +z
    quads = [(3, 2, 1, 0), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    faces = np.array([tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))], dtype=np.int64)
    return vertices, faces


def _tessellation_allows(inner: float, outer: float, kind: str) -> None:
    limit = outer * math.cos(math.pi / SECTIONS)
    if inner >= limit:
        raise GeometryError(
            f"{kind}: inner_radius must be < outer_radius * cos(pi / {SECTIONS}) ({limit:.6g}) so that the "
            f"tessellated inner wall stays inside the outer one, got {inner:.6g}"
        )


def composite(kind: str, p: dict) -> tuple:
    """The mesh and the convex pieces of a composite primitive.

    Parameters
    ----------
    kind : str
        ``ellipsoid``, ``tube``, ``cup``, ``dumbbell`` or ``bulb``.
    p : dict
        Its parameters (:data:`~cageplan.geometry.shapes.PRIMITIVE_PARAMS`), consistent.

    Returns
    -------
    mesh : ((k, 3) float, (f, 3) int)
        Vertices and outward faces.
    pieces : tuple of ((k, 3) float, (f, 3) int)
        Convex pieces, outward faces; their union is the solid the mesh bounds.
    """
    if kind == "ellipsoid":
        vertices, faces = revolve(arc(0.0, 1.0, -0.5 * math.pi, 0.5 * math.pi))
        vertices = vertices * np.asarray(p["radii"], dtype=np.float64)  # an affine image of a convex polytope
        return (vertices, faces), ((vertices, faces),)
    if kind == "tube":
        outer, inner, half = p["outer_radius"], p["inner_radius"], 0.5 * p["height"]
        _tessellation_allows(inner, outer, kind)
        profile = [[inner, -half], [outer, -half], [outer, half], [inner, half]]
        mesh = revolve(profile, closed=True, circumscribed=(0, 3))
        return mesh, tuple(_sector(inner, outer, -half, half, k, SECTIONS) for k in range(SECTIONS))
    if kind == "cup":
        outer, inner, half = p["outer_radius"], p["inner_radius"], 0.5 * p["height"]
        _tessellation_allows(inner, outer, kind)
        floor = -half + p["bottom"]
        profile = [[0.0, -half], [outer, -half], [outer, half], [inner, half], [inner, floor], [0.0, floor]]
        mesh = revolve(profile, circumscribed=(3, 4))
        walls = tuple(_sector(inner, outer, floor, half, k, SECTIONS) for k in range(SECTIONS))
        return mesh, (revolve(_disc_profile(outer, -half, floor)),) + walls
    if kind == "dumbbell":
        big, small = p["sphere_radius"], p["bar_radius"]
        centre = big + 0.5 * p["bar_length"]
        junction = math.asin(math.sqrt(big * big - small * small) / big)  # the latitude where the bar leaves a sphere
        lower = arc(-centre, big, -0.5 * math.pi, junction)
        upper = arc(centre, big, -junction, 0.5 * math.pi)
        mesh = revolve(np.vstack([lower, upper]))
        pieces = (
            revolve(_sphere_profile(-centre, big, junction)),
            revolve(_sphere_profile(centre, big, -junction)),
            revolve(_disc_profile(small, -centre, centre)),
        )
        return mesh, pieces
    if kind == "bulb":
        big, small, neck = p["radius"], p["neck_radius"], p["neck_length"]
        centre, top = -0.5 * neck, big + 0.5 * neck
        junction = math.asin(math.sqrt(big * big - small * small) / big)
        profile = np.vstack([arc(centre, big, -0.5 * math.pi, junction), [[small, top], [0.0, top]]])
        pieces = (revolve(_sphere_profile(centre, big, junction)), revolve(_disc_profile(small, centre, top)))
        return revolve(profile), pieces
    raise ValueError(f"{kind!r} is not a composite primitive")
