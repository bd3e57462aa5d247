"""Known answers for cageplan.planar: polygon builders and the bracketed free-space oracle."""

import math

import numpy as np
import pytest
import shapely
import trimesh
from shapely.geometry import LineString, Point

from cageplan.errors import CageplanError, GeometryError
from cageplan.planar import (
    Disc,
    PlanarVerdict,
    cross_shape,
    ellipse,
    escape_threshold,
    from_vertices,
    h_shape,
    l_shape,
    mesh_footprint,
    planar_escape,
    rectangle,
    t_shape,
    triangle,
    u_shape,
)
from cageplan.planar.free_space import _FreeSets, _offset_polygon, _Oracle, _slicing

ESC, CAGED, BLOCKED = PlanarVerdict.ESCAPES, PlanarVerdict.CAGED, PlanarVerdict.START_BLOCKED


def _min_width(polygon) -> float:
    """Minimum width of the convex hull: min over hull edges of the farthest vertex from the edge's line."""
    hull = np.asarray(polygon.convex_hull.exterior.coords)[:-1]
    best = math.inf
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        e = (b - a) / np.hypot(*(b - a))
        best = min(best, float(np.abs((hull - a) @ np.array([-e[1], e[0]])).max()))
    return best


# --------------------------------------------------------------------------- the bracket on known answers
#
# The "channel" scene. Two gap discs A, B of radius R_GAP on the line y = 0 at
# x = -(R_GAP + g/2) and +(R_GAP + g/2), so their surfaces are g apart. Two
# big discs L, R (radius 100) centred on y = 0 with their inner ends at
# x = -7 and +7 and a big bottom disc (top at y = -40) close a cavity below
# the gap; above the gap L and R leave a channel that widens upwards. For
# g < 14 each gap disc overlaps its big neighbour (A covers (-g/2 - 10, -g/2)
# of the line y = 0, L covers (-207, -7)), so the line y = 0 is covered by
# disc interiors except the gap, and no big disc reaches into |x| < 7 on that
# line. The object starts in the cavity.
#
# Rectangle w x h (w > h): it escapes iff h <= g. If, straight up with its long
# side vertical, it passes (the strip |x| <= h/2 misses every disc). Only if:
# it must cross y = 0 through the gap, where its chord on y = 0 has length <= g.
# At the first moment two of its vertices are on or above y = 0, one of them,
# V, is on the line; the chord through V either is an edge or diagonal (two
# vertices on the line, length >= h) or runs from V to an edge not adjacent to V
# (one vertex above and one below), i.e. to the opposite long or short side,
# at distance >= h. So the chord is >= h, and h <= g.
R_GAP = 5.0


def _channel(g: float) -> list[Disc]:
    return [
        Disc((-(R_GAP + g / 2), 0.0), R_GAP),
        Disc((R_GAP + g / 2, 0.0), R_GAP),
        Disc((-107.0, 0.0), 100.0),
        Disc((107.0, 0.0), 100.0),
        Disc((0.0, -140.0), 100.0),
    ]


def _margins(r: float, r_max: float, delta: float, q: int, tol: float) -> tuple[float, float]:
    """How far above / below the true threshold ``upper`` / ``lower`` can be, for a gap between discs of radius r.

    Strict: its obstacles lie inside discs of radius r_s = (r + eps) / cos(pi / 4q)
    (the circumscribed 4q-gon lies in the circle of its circumradius), so an
    aligned translation in slice 0 is a strict escape once the gap, narrowed
    by 2 (r_s - r), fits the object. Lenient: its obstacles contain discs of
    radius (r - eps) cos(pi / 4q) (the inscribed 4q-gon contains the disc of
    its inradius), and turning between two slices stays within delta / 2 of
    one of them, so a lenient chain is a real motion among discs of radius
    r_l = (r - eps) cos(pi / 4q) - eps_half: the gap widens by at most
    2 (r - r_l). Each bisection adds at most tol.
    """
    eps = 2 * r_max * math.sin(delta / 2)
    eps_half = 2 * r_max * math.sin(delta / 4)
    c = math.cos(math.pi / (4 * q))
    r_s = (r + eps) / c
    r_l = (r - eps) * c - eps_half
    return 2 * (r_s - r) + tol, 2 * (r - r_l) + tol


def test_rectangle_gap_threshold_is_its_min_width():
    w, h = 30.0, 10.0
    step, q, tol = math.radians(0.5), 16, 0.05
    poly = rectangle(w, h)
    start = (0.0, -22.0, math.pi / 2)  # long side vertical, y in [-37, -7]
    found = escape_threshold(poly, start, _channel, 7.0, 13.0, tol=tol, yaw_step=step, quad_segs=q)
    _, delta = _slicing(step)
    above, below = _margins(R_GAP, math.hypot(w / 2, h / 2), delta, q, tol)
    assert found.lower <= h <= found.upper  # sound
    assert found.upper - h <= above and h - found.lower <= below  # and tight
    assert found.upper - found.lower <= above + below  # about 4 eps + 2 eps_half + 2 tol


def test_disc_object_gap_threshold_is_its_diameter():
    # A regular n-gon inscribed in the circle of radius a (n a multiple of 4):
    # it contains the disc of radius a cos(pi/n) and lies in the disc of
    # radius a, and a disc of diameter d passes the gap iff d <= g (its centre
    # must cross y = 0 at distance >= radius + R_GAP from both gap centres), so
    # the threshold lies in [2 a cos(pi/n), 2 a] (and equals the min width
    # 2 a cos(pi/n) of the n-gon).
    a = 5.0
    made = ellipse(a, a, chord_error=0.02)
    poly = made.polygon
    n = len(poly.exterior.coords) - 1
    assert n % 4 == 0
    assert _min_width(poly) == pytest.approx(2 * a * math.cos(math.pi / n), rel=1e-12)
    step, q, tol = math.radians(2.0), 8, 0.05
    found = escape_threshold(poly, (0.0, -20.0, 0.0), _channel, 7.0, 13.0, tol=tol, yaw_step=step, quad_segs=q)
    _, delta = _slicing(step)
    above, below = _margins(R_GAP, a, delta, q, tol)
    inner = 2 * a * math.cos(math.pi / n)
    assert found.lower <= 2 * a and found.upper >= inner  # sound
    assert found.upper - 2 * a <= above and inner - found.lower <= below  # and tight


# The "turning" scene: a square enclosure of overlapping discs (radius 6,
# centres <= 10 apart, so every wall is solid and covers its centre line)
# around the origin, with one gap of width G in the top wall y = 24. The
# 30 x 6 rectangle starts at the origin lying flat (yaw 0); the enclosure's
# free interior contains the square |x| < 22, |y| < 18, so it can turn in
# place (half-diagonal 15.3). With the long side at yaw theta from the gap's
# line, the argument above gives a chord >= min(h / |sin theta|, w / |cos theta|)
# when crossing the top wall; for |theta| <= 46 deg that is >= 6 / sin 46 deg =
# 8.34 > G + 2 (6 - r_l) = 8.06 (the lenient chain's margin at a 1 deg step),
# so no escape turns by at most the window, while fully upright (chord h = 6 < G)
# it passes.
TURN_W, TURN_H, TURN_R, TURN_G = 30.0, 6.0, 6.0, 7.2


def _enclosure(g: float) -> list[Disc]:
    r, top, side = TURN_R, 24.0, 28.0
    discs = []
    for sign in (-1.0, 1.0):
        first = r + g / 2
        xs = np.arange(first, side + 10.0, 10.0)  # top wall, past the corner
        discs += [Disc((sign * x, top), r) for x in xs]
        discs += [Disc((sign * side, y), r) for y in np.linspace(top, -top, 6)]
    discs += [Disc((x, -top), r) for x in np.linspace(-side, side, 7)[1:-1]]
    return discs


def test_long_rectangle_must_turn_to_escape():
    poly = rectangle(TURN_W, TURN_H)
    discs = _enclosure(TURN_G)
    step, q = math.radians(1.0), 8
    window = math.radians(45)
    narrow = planar_escape(poly, (0.0, 0.0, 0.0), discs, yaw_step=step, quad_segs=q, yaw_window=window)
    full = planar_escape(poly, (0.0, 0.0, 0.0), discs, yaw_step=step, quad_segs=q)
    assert narrow.lenient.verdict is CAGED  # proves: no escape within +-45 deg
    assert narrow.strict.verdict is CAGED
    assert narrow.lenient.slices_built <= 2 * 45 + 1
    assert full.strict.verdict is ESC and full.lenient.verdict is ESC and full.certain
    # the strict chain is a real escape, so it turns by more than the window
    assert window < full.strict.max_turn < math.radians(135)
    chain = full.strict.chain
    assert chain[0] == (0, 0.0)
    steps = np.diff([yaw for _, yaw in chain])
    assert np.allclose(np.abs(steps), full.yaw_step)
    assert full.strict.max_turn == pytest.approx(max(abs(yaw) for _, yaw in chain))
    n = round(2 * math.pi / full.yaw_step)
    assert all(k == round(yaw / full.yaw_step) % n for k, yaw in chain)


def test_a_wider_gap_needs_no_turn():
    # with the gap at 40 (wider than the rectangle's length) it escapes by translation alone
    poly = rectangle(TURN_W, TURN_H)
    found = planar_escape(poly, (0.0, 0.0, 0.0), _enclosure(40.0), yaw_step=math.radians(1.0), quad_segs=8)
    assert found.strict.verdict is ESC and found.strict.max_turn == 0.0
    assert found.strict.slices_built == 1 and found.strict.chain == ((0, 0.0),)


def test_start_blocked_when_the_start_overlaps_a_disc():
    poly = rectangle(20.0, 10.0)
    step = math.radians(1.0)
    inside = planar_escape(poly, (0.0, 0.0, 0.0), [Disc((0.0, 0.0), 1.0)], yaw_step=step, quad_segs=8)
    assert inside.strict.verdict is BLOCKED and inside.lenient.verdict is BLOCKED and inside.certain
    assert inside.strict.chain == () and inside.strict.max_turn == 0.0
    # clear of the disc by less than the rotation margin: only strict refuses the start
    eps = 2 * math.hypot(10.0, 5.0) * math.sin(step / 2)
    near = planar_escape(poly, (0.0, 0.0, 0.0), [Disc((0.0, 6.0 + eps / 2), 1.0)], yaw_step=step, quad_segs=8)
    assert near.epsilon == pytest.approx(eps)
    assert near.strict.verdict is BLOCKED and near.lenient.verdict is ESC and not near.certain
    # nothing at all: escapes at once
    free = planar_escape(poly, (3.0, 4.0, 1.0), [], yaw_step=step)
    assert free.strict.verdict is ESC and free.lenient.verdict is ESC and free.strict.chain == ((0, 1.0),)


@pytest.mark.parametrize("contain", [True, False])
@pytest.mark.parametrize("shape", ["t", "ellipse"])
def test_offsets_enclose_the_true_offset(shape, contain):
    # strict needs offset ⊇ P ⊕ disc (every boundary point at distance >= rho),
    # lenient needs offset ⊆ P ⊕ disc (every point at distance <= rho)
    poly = t_shape(40, 10, 10, 30) if shape == "t" else ellipse(20, 8, 0.05).polygon
    rho, q = 5.0, 8
    out = _offset_polygon(poly, rho, q, contain)
    boundary = shapely.get_coordinates(shapely.segmentize(out.exterior, rho / 100))
    dist = shapely.distance(shapely.points(boundary), poly)
    if contain:
        assert dist.min() >= rho * (1 - 1e-12)
        assert out.contains(poly)
    else:
        xs, ys = np.meshgrid(*(np.linspace(lo, hi, 120) for lo, hi in zip(out.bounds[:2], out.bounds[2:])))
        grid = shapely.points(np.column_stack([xs.ravel(), ys.ravel()]))
        inside = grid[shapely.contains(out, grid)]
        assert dist.max() <= rho * (1 + 1e-12)
        assert shapely.distance(inside, poly).max() <= rho * (1 + 1e-12)
    # within the polygonal correction of the true offset
    assert dist.max() <= rho / math.cos(math.pi / (4 * q)) * (1 + 1e-12)
    assert dist.min() >= rho * math.cos(math.pi / (4 * q)) * (1 - 1e-12)


def _clearance(poly, discs, t, theta):
    """(m,) smallest dist(c, t + R(theta) P) - r over the discs, for (m, 2) translations t."""
    c, s = math.cos(theta), math.sin(theta)
    posed = shapely.transform(poly, lambda xy: xy @ np.array([[c, s], [-s, c]]))
    return np.min([shapely.distance(shapely.points(np.asarray(d.center) - t), posed) - d.radius for d in discs], axis=0)


@pytest.mark.parametrize("strict", [True, False])
def test_slice_free_sets_obey_the_rotation_lemmas(strict):
    # An asymmetric shape and scene (a wrong yaw sign would show), a coarse
    # 10 deg step (eps = 2 R_max sin 5 deg, several mm) and a 0.5 mm grid.
    # strict: a point free in slice k is free at every yaw within delta of theta_k.
    # lenient: a pose free at a yaw between theta_k and theta_k+1 is in both slices' free sets.
    poly = l_shape(30.0, 20.0, 6.0)
    discs = [Disc((3.0, -22.0), 6.0), Disc((-24.0, 9.0), 4.0), Disc((19.0, 16.0), 7.0), Disc((0.5, 1.0), 0.3)]
    oracle = _Oracle(poly, 8)
    _, delta = _slicing(math.radians(10.0))
    sets = _FreeSets(oracle, discs, delta, strict, (0.0, 0.0))
    assert sets.eps == pytest.approx(2 * oracle.r_max * math.sin(delta / 2)) and sets.eps > 2.0
    theta_k = 0.7
    xs, ys = np.meshgrid(np.arange(-45, 45.01, 0.5), np.arange(-45, 45.01, 0.5))
    grid = np.column_stack([xs.ravel(), ys.ravel()])
    here = shapely.points(grid)
    if strict:
        free = grid[shapely.covers(sets.at(theta_k), here)]
        assert len(free) > 1000
        near = _clearance(poly, discs, free, theta_k)
        assert near.min() < 1.25 * sets.eps  # the margin band is sampled
        for theta in np.linspace(theta_k - delta, theta_k + delta, 21):
            assert _clearance(poly, discs, free, theta).min() >= -1e-9
    else:
        slices = sets.at(theta_k), sets.at(theta_k + delta)
        for theta in np.linspace(theta_k, theta_k + delta, 6):
            real = _clearance(poly, discs, grid, theta) >= 0
            assert 1000 < real.sum() < len(grid)
            for free in slices:
                assert shapely.covers(free, here[real]).all()


def test_escape_threshold_rejects_a_wrong_bracket():
    poly = rectangle(30.0, 10.0)
    start = (0.0, -22.0, math.pi / 2)
    kw = dict(yaw_step=math.radians(2.0), quad_segs=8)
    with pytest.raises(CageplanError) as err:
        escape_threshold(poly, start, _channel, 11.0, 13.0, **kw)
    assert str(err.value) == (
        "escape_threshold: the lenient search must not escape at lo, got an escape at lo=11; lower lo"
    )
    with pytest.raises(CageplanError) as err:
        escape_threshold(poly, start, _channel, 7.0, 9.0, **kw)
    assert str(err.value) == "escape_threshold: the strict search must escape at hi, got caged at hi=9; raise hi"
    with pytest.raises(CageplanError) as err:
        escape_threshold(poly, start, _channel, 9.0, 9.0, **kw)
    assert str(err.value) == "escape_threshold: lo and hi must be finite with lo < hi, got lo=9 and hi=9"


def test_planar_escape_validates_its_inputs():
    poly = rectangle(2.0, 1.0)
    with pytest.raises(CageplanError) as err:
        planar_escape(poly, (0, 0, 0), [], yaw_step=1.0)
    assert str(err.value) == "planar_escape: yaw_step must be in (0, pi/4] radians, got 1"
    with pytest.raises(CageplanError) as err:
        planar_escape(poly, (0, 0, 0), [Disc((5.0, 0.0), -1.0)])
    assert str(err.value) == "planar_escape: discs[0].radius must be a finite number >= 0, got -1"
    with pytest.raises(CageplanError) as err:
        planar_escape(poly, (0, 0), [])
    assert str(err.value) == "planar_escape: start must be three finite numbers (x, y, yaw), got (0, 0)"
    with pytest.raises(CageplanError) as err:
        planar_escape(poly, (0, 0, 0), [Disc((math.nan, 0.0), 1.0)])
    assert str(err.value) == "planar_escape: discs[0].center must be two finite numbers, got (nan, 0.0)"


# --------------------------------------------------------------------------- polygon builders


def _check_outline(poly, area):
    assert poly.is_valid and poly.exterior.is_ccw
    assert poly.area == pytest.approx(area, rel=1e-12)
    assert np.asarray(poly.exterior.coords).dtype == np.float64


def _centred(poly):
    c = poly.centroid
    assert abs(c.x) < 1e-9 and abs(c.y) < 1e-9


def test_rectangle_and_triangle():
    r = rectangle(4.0, 3.0)
    _check_outline(r, 12.0)
    assert r.bounds == (-2.0, -1.5, 2.0, 1.5)
    assert r.minimum_rotated_rectangle.area == pytest.approx(12.0)
    a, b, c = 5.0, 6.0, 7.0
    t = triangle(a, b, c)
    s = (a + b + c) / 2
    _check_outline(t, math.sqrt(s * (s - a) * (s - b) * (s - c)))
    _centred(t)
    xy = np.asarray(t.exterior.coords)[:-1]
    sides = sorted(np.hypot(*(np.roll(xy, -1, axis=0) - xy).T))
    assert sides == pytest.approx([a, b, c], rel=1e-12)


def test_t_shape_area_centroid_and_extents():
    bw, bh, sw, sh = 40.0, 10.0, 10.0, 30.0
    t = t_shape(bw, bh, sw, sh)
    area = bw * bh + sw * sh
    _check_outline(t, area)
    _centred(t)
    minx, miny, maxx, maxy = t.bounds
    assert (maxx - minx, maxy - miny) == pytest.approx((bw, bh + sh))
    # the stem's foot sits at minus the centroid height above it
    ybar = (sw * sh * sh / 2 + bw * bh * (sh + bh / 2)) / area
    assert miny == pytest.approx(-ybar, abs=1e-12)
    assert minx == pytest.approx(-bw / 2, abs=1e-12)


def test_l_u_h_cross_shapes():
    w, h, t = 20.0, 30.0, 4.0
    shape = l_shape(w, h, t)
    area = t * (w + h - t)
    _check_outline(shape, area)
    _centred(shape)
    xbar = (w * t * w / 2 + t * (h - t) * t / 2) / area
    assert shape.bounds[0] == pytest.approx(-xbar, abs=1e-12)
    assert shape.minimum_rotated_rectangle.area == pytest.approx(w * h)

    shape = u_shape(w, h, t)
    area = w * t + 2 * t * (h - t)
    _check_outline(shape, area)
    _centred(shape)
    ybar = (w * t * t / 2 + 2 * t * (h - t) * (t + (h - t) / 2)) / area
    assert shape.bounds[1] == pytest.approx(-ybar, abs=1e-12)
    assert shape.bounds[2] - shape.bounds[0] == pytest.approx(w)

    bar, post = 5.0, 3.0
    shape = h_shape(w, h, bar, post)
    _check_outline(shape, 2 * post * h + (w - 2 * post) * bar)
    _centred(shape)
    assert shape.bounds == pytest.approx((-w / 2, -h / 2, w / 2, h / 2))

    length, width = 30.0, 6.0
    shape = cross_shape(length, width)
    _check_outline(shape, 2 * length * width - width**2)
    _centred(shape)
    # the hull is an octagon, narrowest across a diagonal: (length + width) / sqrt(2)
    assert _min_width(shape) == pytest.approx((length + width) / math.sqrt(2), rel=1e-12)
    assert shape.minimum_rotated_rectangle.area == pytest.approx((length + width) ** 2 / 2)
    assert shape.bounds == pytest.approx((-length / 2, -length / 2, length / 2, length / 2))


def test_ellipse_chord_error_bound_by_dense_sampling():
    a, b, wanted = 20.0, 8.0, 0.05
    made = ellipse(a, b, wanted)
    poly = made.polygon
    assert made.chord_error <= wanted
    _check_outline(poly, poly.area)
    _centred(poly)
    xy = np.asarray(poly.exterior.coords)[:-1]
    assert np.allclose((xy[:, 0] / a) ** 2 + (xy[:, 1] / b) ** 2, 1.0, atol=1e-12)  # vertices on the ellipse
    t = np.linspace(0, 2 * np.pi, 40_000, endpoint=False)
    dense = np.column_stack([a * np.cos(t), b * np.sin(t)])
    to_poly = shapely.distance(shapely.points(dense), poly.exterior)
    # ellipse -> polygon: within the stated error, which is attained (at the end of the major axis)
    assert to_poly.max() <= made.chord_error * (1 + 1e-9)
    assert to_poly.max() >= made.chord_error * (1 - 1e-6)
    # polygon -> ellipse (the dense polyline is within a(1 - cos(pi/40000)) ~ 6e-8 of the ellipse)
    edges = shapely.get_coordinates(shapely.segmentize(poly.exterior, 0.05))
    to_curve = shapely.distance(shapely.points(edges), LineString(np.vstack([dense, dense[:1]])))
    assert to_curve.max() <= made.chord_error + 1e-7
    assert shapely.contains(poly, Point(0, 0)) and poly.area < math.pi * a * b


def test_from_vertices_and_mesh_footprint():
    cw = [(0, 0), (0, 2), (3, 2), (3, 0)]
    poly = from_vertices(cw)
    _check_outline(poly, 6.0)
    assert from_vertices(cw + [cw[0]]).equals(poly)
    box = trimesh.creation.box(extents=(2.0, 3.0, 1.0))
    foot = mesh_footprint(box)
    _check_outline(foot, 6.0)
    assert foot.bounds == pytest.approx((-1.0, -1.5, 1.0, 1.5))
    ring = mesh_footprint(trimesh.creation.annulus(r_min=1.0, r_max=2.0, height=1.0))
    assert len(ring.interiors) == 1 and ring.is_valid and ring.exterior.is_ccw


def _message(call, *args):
    with pytest.raises(GeometryError) as err:
        call(*args)
    return str(err.value)


def test_error_messages():
    assert (
        _message(t_shape, 20, 10, 30, 30)
        == "t_shape: stem_width must be < bar_width, got stem_width=30 and bar_width=20"
    )
    assert _message(rectangle, -1, 2) == "rectangle: width must be a finite number > 0, got -1"
    assert _message(triangle, 1, 2, 3) == (
        "triangle: each side must be < the sum of the other two (triangle inequality), got a=1, b=2 and c=3"
    )
    assert _message(u_shape, 10, 20, 5) == "u_shape: 2*thickness must be < width, got thickness=5 and width=10"
    assert _message(ellipse, 2, 1, 0) == "ellipse: chord_error must be a finite number > 0, got 0"
    assert _message(from_vertices, [(0, 0), (1, 1), (1, 0), (0, 1)]) == (
        "from_vertices: the outline must be a simple polygon, got Self-intersection[0.5 0.5]"
    )
    assert _message(from_vertices, [(0, 0), (1, 1)]) == "from_vertices: xy must have at least 3 vertices, got 2"
    assert _message(from_vertices, [(0, 0), (1, 1), (2, 2)]) == (
        "from_vertices: the outline must enclose a non-zero area, got all 3 vertices on one line"
    )
    assert _message(from_vertices, [(0, 0), (1, math.inf), (2, 0)]) == (
        "from_vertices: xy must be finite, got [1.0, inf] at row 1"
    )
    two = trimesh.util.concatenate(
        [trimesh.creation.box(extents=(2, 3, 1)), trimesh.creation.box(extents=(2, 3, 1)).apply_translation((5, 0, 0))]
    )
    assert _message(mesh_footprint, two) == (
        "mesh_footprint: the footprint must be one connected outline, got 2 separate parts"
    )
