"""Parametric planar object outlines as shapely polygons.

Every builder returns a valid, counter-clockwise ``shapely.geometry.Polygon``
in float64 whose reference point is the origin of the object frame; each
docstring says where that origin lies on the shape (for the letter shapes,
the area centroid). Dimensions are checked first, and a bad one raises
:class:`~cageplan.errors.GeometryError` with a message of the form
``"<function>: <param> must be <expectation>, got <value>"``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient
from shapely.validation import explain_validity

from ..errors import GeometryError

log = logging.getLogger(__name__)

#: Most vertices :func:`ellipse` will produce (a smaller chord_error is refused).
ELLIPSE_MAX_VERTICES = 100_000

#: Fewest vertices :func:`ellipse` produces, however large chord_error is.
ELLIPSE_MIN_VERTICES = 8

#: Parts and holes of a mesh footprint smaller than this fraction of its area are rounding dust, dropped.
FOOTPRINT_DUST = 1e-9


def _fmt(value) -> str:
    """A number as it appears in error messages: ``30`` for 30.0, ``0.1`` for 0.1."""
    try:
        return f"{float(value):.12g}"
    except (TypeError, ValueError):
        return repr(value)


def _positive(func: str, name: str, value) -> float:
    """``value`` as a float, or GeometryError unless it is finite and > 0."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise GeometryError(f"{func}: {name} must be a finite number > 0, got {value!r}") from None
    if not math.isfinite(number) or number <= 0:
        raise GeometryError(f"{func}: {name} must be a finite number > 0, got {_fmt(number)}")
    return number


def _less(func: str, small: str, small_value: float, big: str, big_value: float, factor: int = 1) -> None:
    """GeometryError unless ``factor * small_value < big_value``."""
    if factor * small_value >= big_value:
        lhs = small if factor == 1 else f"{factor}*{small}"
        raise GeometryError(
            f"{func}: {lhs} must be < {big}, got {small}={_fmt(small_value)} and {big}={_fmt(big_value)}"
        )


def _finish(func: str, coords, centre: bool) -> Polygon:
    """Polygon from (n, 2) coordinates, oriented CCW, optionally moved so its area centroid is the origin."""
    polygon = orient(Polygon(np.asarray(coords, dtype=np.float64)), 1.0)
    if centre:
        c = polygon.centroid
        polygon = shapely.transform(polygon, lambda xy: xy - np.array([c.x, c.y]))
    if not polygon.is_valid or polygon.area <= 0:  # cannot happen with validated dimensions
        raise GeometryError(f"{func}: produced an invalid outline ({explain_validity(polygon)})")
    return polygon


def rectangle(width: float, height: float) -> Polygon:
    """Axis-aligned rectangle centred on the origin.

    Parameters
    ----------
    width, height : float
        Extents along x and y, > 0.

    Returns
    -------
    shapely.geometry.Polygon
        Four vertices, ``[-width/2, width/2] x [-height/2, height/2]``.
    """
    w = _positive("rectangle", "width", width)
    h = _positive("rectangle", "height", height)
    return _finish("rectangle", [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)], centre=False)


def triangle(a: float, b: float, c: float) -> Polygon:
    """Triangle from its three side lengths, centroid at the origin.

    Side ``c`` is parallel to +x at the bottom; ``b`` joins its left end to
    the apex and ``a`` its right end to the apex.

    Parameters
    ----------
    a, b, c : float
        Side lengths, > 0, each strictly less than the sum of the other two.

    Returns
    -------
    shapely.geometry.Polygon
        Three vertices; their mean (the area centroid) is the origin.
    """
    a = _positive("triangle", "a", a)
    b = _positive("triangle", "b", b)
    c = _positive("triangle", "c", c)
    if a >= b + c or b >= a + c or c >= a + b:
        raise GeometryError(
            "triangle: each side must be < the sum of the other two (triangle inequality), "
            f"got a={_fmt(a)}, b={_fmt(b)} and c={_fmt(c)}"
        )
    x = (b * b + c * c - a * a) / (2 * c)
    y = math.sqrt(max(b * b - x * x, 0.0))
    pts = np.array([(0.0, 0.0), (c, 0.0), (x, y)])
    return _finish("triangle", pts - pts.mean(axis=0), centre=False)


@dataclass(frozen=True)
class EllipsePolygon:
    """An inscribed polygon of an ellipse and its stated error.

    Attributes
    ----------
    polygon : shapely.geometry.Polygon
        Vertices on the ellipse ``(x/a)^2 + (y/b)^2 = 1``, centre at the origin.
    chord_error : float
        Upper bound, attained, on the Hausdorff distance between the polygon's
        boundary and the ellipse: ``max(a, b) * (1 - cos(pi / n))`` for ``n``
        vertices. The polygon lies inside the ellipse.
    """

    polygon: Polygon
    chord_error: float


def ellipse(a: float, b: float, chord_error: float) -> EllipsePolygon:
    """Inscribed polygon of the ellipse with semi-axes ``a`` (along x) and ``b``, centred on the origin.

    The vertices are at equal steps ``2 pi / n`` of the parameter ``t`` of
    ``(a cos t, b sin t)``, offset by half a step so that an edge is centred on
    each axis end. The ellipse is the image of the unit circle under
    ``A = diag(a, b)``; an arc of parameter width ``2 pi / n`` and its chord are
    the images of a circular arc and chord whose radial gap is at most
    ``1 - cos(pi / n)``, and ``A`` stretches no vector by more than
    ``max(a, b)``, so pairing each arc point with the chord point on the same
    pre-image radius bounds the Hausdorff distance by
    ``max(a, b) (1 - cos(pi / n))``; the edge centred on the major axis end
    attains it. ``n`` is the smallest multiple of 4 (at least 8) meeting the
    requested error, so the polygon is symmetric about both axes.

    Parameters
    ----------
    a, b : float
        Semi-axes along x and y, > 0.
    chord_error : float
        Largest allowed distance between polygon and ellipse, > 0.

    Returns
    -------
    EllipsePolygon
        The polygon and the achieved error (<= ``chord_error``).
    """
    a = _positive("ellipse", "a", a)
    b = _positive("ellipse", "b", b)
    err = _positive("ellipse", "chord_error", chord_error)
    major = max(a, b)
    half_step = math.acos(max(1.0 - err / major, -1.0))  # pi / n must not exceed this
    n = max(ELLIPSE_MIN_VERTICES, 4 * math.ceil(math.pi / half_step / 4))
    while major * (1 - math.cos(math.pi / n)) > err:  # guard against rounding in the acos
        n += 4
    if n > ELLIPSE_MAX_VERTICES:
        least = major * (1 - math.cos(math.pi / ELLIPSE_MAX_VERTICES))
        raise GeometryError(
            f"ellipse: chord_error must be >= {_fmt(least)} (at most {ELLIPSE_MAX_VERTICES} vertices) "
            f"for a={_fmt(a)} and b={_fmt(b)}, got {_fmt(err)}"
        )
    t = (2 * np.arange(n) + 1) * math.pi / n
    polygon = _finish("ellipse", np.column_stack([a * np.cos(t), b * np.sin(t)]), centre=False)
    achieved = major * (1 - math.cos(math.pi / n))
    log.debug("ellipse a=%g b=%g: %d vertices, chord error %.3g", a, b, n, achieved)
    return EllipsePolygon(polygon=polygon, chord_error=achieved)


def t_shape(bar_width: float, bar_height: float, stem_width: float, stem_height: float) -> Polygon:
    """A horizontal bar on top of a vertical stem (a "T"), origin at the area centroid.

    Parameters
    ----------
    bar_width, bar_height : float
        Bar extents along x and y, > 0.
    stem_width, stem_height : float
        Stem extents, > 0, ``stem_width < bar_width``. The stem is centred
        under the bar.

    Returns
    -------
    shapely.geometry.Polygon
        Eight vertices; area ``bar_width*bar_height + stem_width*stem_height``.
    """
    bw = _positive("t_shape", "bar_width", bar_width)
    bh = _positive("t_shape", "bar_height", bar_height)
    sw = _positive("t_shape", "stem_width", stem_width)
    sh = _positive("t_shape", "stem_height", stem_height)
    _less("t_shape", "stem_width", sw, "bar_width", bw)
    top = sh + bh
    coords = [
        (-sw / 2, 0.0),
        (sw / 2, 0.0),
        (sw / 2, sh),
        (bw / 2, sh),
        (bw / 2, top),
        (-bw / 2, top),
        (-bw / 2, sh),
        (-sw / 2, sh),
    ]
    return _finish("t_shape", coords, centre=True)


def l_shape(width: float, height: float, thickness: float) -> Polygon:
    """An "L": a vertical leg on the left and a foot along the bottom, origin at the area centroid.

    Parameters
    ----------
    width, height : float
        Overall extents along x and y, > 0.
    thickness : float
        Thickness of both the leg and the foot, > 0, ``< width`` and ``< height``.

    Returns
    -------
    shapely.geometry.Polygon
        Six vertices; area ``thickness * (width + height - thickness)``.
    """
    w = _positive("l_shape", "width", width)
    h = _positive("l_shape", "height", height)
    t = _positive("l_shape", "thickness", thickness)
    _less("l_shape", "thickness", t, "width", w)
    _less("l_shape", "thickness", t, "height", h)
    coords = [(0.0, 0.0), (w, 0.0), (w, t), (t, t), (t, h), (0.0, h)]
    return _finish("l_shape", coords, centre=True)


def h_shape(width: float, height: float, bar_thickness: float, post_thickness: float) -> Polygon:
    """An "H": two vertical posts joined by a horizontal bar at mid-height, origin at the area centroid.

    Parameters
    ----------
    width, height : float
        Overall extents along x and y, > 0.
    bar_thickness : float
        Vertical thickness of the cross bar, > 0, ``< height``.
    post_thickness : float
        Horizontal thickness of each post, > 0, ``2 * post_thickness < width``.

    Returns
    -------
    shapely.geometry.Polygon
        Twelve vertices; area ``2*post_thickness*height + (width - 2*post_thickness)*bar_thickness``.
        The shape is symmetric, so the centroid is the centre of its bounding box.
    """
    w = _positive("h_shape", "width", width)
    h = _positive("h_shape", "height", height)
    b = _positive("h_shape", "bar_thickness", bar_thickness)
    p = _positive("h_shape", "post_thickness", post_thickness)
    _less("h_shape", "post_thickness", p, "width", w, factor=2)
    _less("h_shape", "bar_thickness", b, "height", h)
    y0, y1 = (h - b) / 2, (h + b) / 2
    coords = [
        (0.0, 0.0),
        (p, 0.0),
        (p, y0),
        (w - p, y0),
        (w - p, 0.0),
        (w, 0.0),
        (w, h),
        (w - p, h),
        (w - p, y1),
        (p, y1),
        (p, h),
        (0.0, h),
    ]
    return _finish("h_shape", coords, centre=True)


def u_shape(width: float, height: float, thickness: float) -> Polygon:
    """A square "U": a base along the bottom and two vertical arms, origin at the area centroid.

    Parameters
    ----------
    width, height : float
        Overall extents along x and y, > 0.
    thickness : float
        Thickness of the base and of each arm, > 0, ``2 * thickness < width``
        and ``thickness < height``.

    Returns
    -------
    shapely.geometry.Polygon
        Eight vertices; area ``width*thickness + 2*thickness*(height - thickness)``.
    """
    w = _positive("u_shape", "width", width)
    h = _positive("u_shape", "height", height)
    t = _positive("u_shape", "thickness", thickness)
    _less("u_shape", "thickness", t, "width", w, factor=2)
    _less("u_shape", "thickness", t, "height", h)
    coords = [(0.0, 0.0), (w, 0.0), (w, h), (w - t, h), (w - t, t), (t, t), (t, h), (0.0, h)]
    return _finish("u_shape", coords, centre=True)


def cross_shape(arm_length: float, arm_width: float) -> Polygon:
    """A plus sign of two equal perpendicular bars, origin at the centre (the area centroid).

    Parameters
    ----------
    arm_length : float
        Full length of each bar (tip to tip), > 0.
    arm_width : float
        Width of each bar, > 0, ``< arm_length``.

    Returns
    -------
    shapely.geometry.Polygon
        Twelve vertices; area ``2*arm_length*arm_width - arm_width**2``.
    """
    length = _positive("cross_shape", "arm_length", arm_length)
    wid = _positive("cross_shape", "arm_width", arm_width)
    _less("cross_shape", "arm_width", wid, "arm_length", length)
    l2, w2 = length / 2, wid / 2
    coords = [
        (-w2, -l2),
        (w2, -l2),
        (w2, -w2),
        (l2, -w2),
        (l2, w2),
        (w2, w2),
        (w2, l2),
        (-w2, l2),
        (-w2, w2),
        (-l2, w2),
        (-l2, -w2),
        (-w2, -w2),
    ]
    return _finish("cross_shape", coords, centre=True)


def from_vertices(xy) -> Polygon:
    """Polygon from an outline given as vertices, oriented counter-clockwise.

    The coordinates are kept as given: the origin is the origin of ``xy``'s
    frame. A repeated closing vertex (last equal to first) is accepted.

    Parameters
    ----------
    xy : (n, 2) array_like of float
        At least 3 finite vertices of a simple polygon with non-zero area, in
        either orientation.

    Returns
    -------
    shapely.geometry.Polygon

    Raises
    ------
    GeometryError
        For a wrong shape, fewer than 3 vertices, a non-finite value, an
        outline with zero area or one that intersects itself (the message
        quotes shapely's ``explain_validity``).
    """
    try:
        pts = np.asarray(xy, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise GeometryError(f"from_vertices: xy must be an (n, 2) array of numbers, got {exc}") from None
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise GeometryError(f"from_vertices: xy must have shape (n, 2), got shape {pts.shape}")
    if len(pts) >= 4 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) < 3:
        raise GeometryError(f"from_vertices: xy must have at least 3 vertices, got {len(pts)}")
    bad = ~np.isfinite(pts).all(axis=1)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise GeometryError(f"from_vertices: xy must be finite, got {pts[row].tolist()} at row {row}")
    spread = np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)
    if spread[1] <= 1e-12 * max(spread[0], np.finfo(float).tiny):
        raise GeometryError(
            f"from_vertices: the outline must enclose a non-zero area, got all {len(pts)} vertices on one line"
        )
    polygon = Polygon(pts)
    if not polygon.is_valid:
        raise GeometryError(f"from_vertices: the outline must be a simple polygon, got {explain_validity(polygon)}")
    if polygon.area <= 0:
        raise GeometryError("from_vertices: the outline must enclose a non-zero area, got area 0")
    return orient(polygon, 1.0)


def _without_pinholes(polygon: Polygon, dust: float) -> Polygon:
    holes = [h for h in polygon.interiors if Polygon(h).area > dust]
    return polygon if len(holes) == len(polygon.interiors) else Polygon(polygon.exterior, holes)


def mesh_footprint(mesh) -> Polygon:
    """Top-view footprint of a triangle mesh: the union of its triangles projected onto the xy plane.

    The mesh frame is kept: the origin is the projection of the mesh's
    origin. Triangles whose projection has (near) zero area (vertical faces)
    are dropped before the union. Holes of the footprint (e.g. a ring's) are
    kept; parts and holes smaller than ``FOOTPRINT_DUST`` times the area
    (rounding pinholes of the union) are dropped.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Vertices (v, 3), faces (f, 3).

    Returns
    -------
    shapely.geometry.Polygon
        Counter-clockwise exterior (clockwise holes).

    Raises
    ------
    GeometryError
        If no face has a non-degenerate projection, or the footprint falls
        apart into several separate parts.
    """
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1:] != (3,) or len(faces) == 0:
        raise GeometryError(f"mesh_footprint: mesh must have at least one triangle, got faces of shape {faces.shape}")
    tri = vertices[faces][:, :, :2]  # (f, 3, 2)
    if not np.isfinite(tri).all():
        raise GeometryError("mesh_footprint: mesh vertices must be finite, got a non-finite coordinate")
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    area2 = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    extent = float(np.ptp(tri.reshape(-1, 2), axis=0).max())
    keep = np.abs(area2) > 1e-12 * extent * extent
    if not keep.any():
        raise GeometryError(
            f"mesh_footprint: mesh must have a face with non-zero area in the xy plane, "
            f"got all {len(faces)} faces degenerate in projection"
        )
    union = shapely.union_all(shapely.polygons(tri[keep]))
    parts = [p for p in getattr(union, "geoms", [union]) if isinstance(p, Polygon) and p.area > 0]
    # the union of many triangles leaves slivers and pinholes of rounding size (1e-30 of the area)
    dust = FOOTPRINT_DUST * sum(p.area for p in parts)
    parts = [_without_pinholes(p, dust) for p in parts if p.area > dust]
    if len(parts) != 1:
        raise GeometryError(
            f"mesh_footprint: the footprint must be one connected outline, got {len(parts)} separate parts"
        )
    log.debug("mesh footprint: %d of %d faces, area %.6g", int(keep.sum()), len(faces), parts[0].area)
    return orient(parts[0], 1.0)


@dataclass(frozen=True)
class Outline:
    """A named planar outline as a config gives it, with the polygon it builds.

    Attributes
    ----------
    kind : str
        A key of :data:`OUTLINE_PARAMS` (``t_shape``, ``rectangle``...), ``vertices`` or ``footprint``.
    params : tuple of (str, float) pairs
        Its named dimensions (empty for ``vertices`` and ``footprint``).
    polygon : shapely.geometry.Polygon
        The outline, reference point at the origin.
    chord_error : float
        How far the polygon may lie inside the true curve (ellipses; 0 for polygons).
    """

    kind: str
    params: tuple
    polygon: Polygon
    chord_error: float = 0.0

    def param(self, name: str) -> float:
        return dict(self.params)[name]


#: Outline type -> (builder, its named dimensions in order).
OUTLINE_PARAMS = {
    "rectangle": (rectangle, ("width", "height")),
    "triangle": (triangle, ("a", "b", "c")),
    "ellipse": (ellipse, ("a", "b", "chord_error")),
    "t_shape": (t_shape, ("bar_width", "bar_height", "stem_width", "stem_height")),
    "l_shape": (l_shape, ("width", "height", "thickness")),
    "h_shape": (h_shape, ("width", "height", "bar_thickness", "post_thickness")),
    "u_shape": (u_shape, ("width", "height", "thickness")),
    "cross_shape": (cross_shape, ("arm_length", "arm_width")),
}


def build_outline(kind: str, **dimensions) -> Outline:
    """The outline of a parametric type of :data:`OUTLINE_PARAMS` (raises GeometryError on bad dimensions)."""
    builder, names = OUTLINE_PARAMS[kind]
    built = builder(*(dimensions[name] for name in names))
    params = tuple((name, float(dimensions[name])) for name in names)
    if isinstance(built, EllipsePolygon):
        return Outline(kind, params, built.polygon, built.chord_error)
    return Outline(kind, params, built)


def prism(outline: Polygon, thickness: float):
    """The outline extruded to a prism (trimesh), centred on z = 0: ``z`` from ``-thickness/2`` to ``thickness/2``."""
    import trimesh

    mesh = trimesh.creation.extrude_polygon(outline, thickness)
    mesh.apply_translation([0.0, 0.0, -0.5 * thickness])
    return mesh
