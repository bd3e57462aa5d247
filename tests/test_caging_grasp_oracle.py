"""Maeda et al.'s caging-based grasping conditions for a T, checked by brute force against the exact planar oracle.

Measured (the assertions below pin these down; yaw steps as in each test):

- eq. (1) in the equilateral formation is *tight* where ``X - r`` or ``W``
  binds (the oracle's bracket on the escape threshold contains the
  analytic value, ratio analytic / threshold in [0.9937, 1.0056] at 0.2°) and
  *conservative* where ``H`` binds (the oracle proves a cage above it: ratio in
  [0.9958, 0.9987] at 0.05°). Never refuted: no proven escape below it.
- eq. (2) in that formation is conservative: for the 4 x 1 / 1 x 3 T with
  ``r_s = 0.8`` it allows ``s < 2.6`` while the soft parts hold up to
  ``2 (t2 + 2 r_s) / √3 = 3.0022`` (ratio 0.866 = √3/2: the paper's bound uses
  the Euclidean ``d_lm`` where the bar only sees its vertical component); for
  the 6 x 1 / 2 x 2 T it holds nowhere in the feasible formation, while the
  soft parts do hold there.
"""

import math

import pytest
import shapely
from shapely import affinity
from shapely.geometry import Point

from cageplan.analytic.caging_grasp import (
    TShape,
    convex_escapes_between_two_discs,
    minimum_width,
    t_shape_formation,
    t_shape_formation_min_separation,
    t_shape_rigid_caged_max,
    t_shape_rigid_condition,
    t_shape_rigid_max_gap,
    t_shape_soft_condition,
    t_shape_soft_max,
    t_shape_x,
)
from cageplan.bisection import bisect_transition
from cageplan.errors import CageplanError, GeometryError
from cageplan.planar import Disc, PlanarVerdict, ellipse, escape_threshold, planar_escape, rectangle, triangle
from cageplan.planar.free_space import HoldVerdict, soft_hold

SQRT3 = math.sqrt(3.0)


def _centres(shape: TShape, r: float, s: float) -> list[tuple[float, float]]:
    """The formation of side ``s``, moved down by half the vertical play of the T between l and m, n.

    At the formation's own placement m and n touch the bar's underside, and
    the strict search (which needs a margin around the start) could never
    start. The T can translate straight up through its whole vertical play
    (``s √3/2 - t2 - 2r``: nothing is above it but l), so moving the robots
    down by half of it puts the same cage around a pose of the same
    component, now clear of every robot.
    """
    shift = max(0.0, s * SQRT3 / 2 - shape.t2 - 2 * r) / 2
    return [(x, y - shift) for x, y in t_shape_formation(shape, r, s)]


def _clearances(polygon, pose, discs) -> list[float]:
    """``dist(c, t + R(yaw) P) - radius`` for every disc, by shapely (exact discs, no polygonal enclosure)."""
    x, y, yaw = pose
    posed = affinity.translate(affinity.rotate(polygon, yaw, origin=(0, 0), use_radians=True), x, y)
    return [shapely.distance(Point(d.center), posed) - d.radius for d in discs]


# --------------------------------------------------------------------------- the paper's symbols


def test_symbols_and_x_on_concrete_ts():
    t = TShape(4.0, 1.0, 1.0, 3.0)
    assert (t.W, t.H, t.t1, t.t2) == (4.0, 4.0, 1.0, 1.0)
    # area 4 + 3 = 7, moment 4 * 3.5 + 3 * 1.5 = 18.5: centroid 18.5 / 7 above the stem's bottom
    assert t.centroid_height == pytest.approx(18.5 / 7, rel=1e-15)
    assert t.polygon().bounds == pytest.approx((-2.0, -18.5 / 7, 2.0, 4.0 - 18.5 / 7), rel=1e-15)
    assert t.y_bar_bottom == pytest.approx(3.0 - 18.5 / 7) and t.y_top == pytest.approx(4.0 - 18.5 / 7)
    r = 0.5
    # X = sqrt((½(4 + 1) + 0.5)² + (1 + 0.5)²) = sqrt(9 + 2.25)
    assert t_shape_x(t, r) == pytest.approx(math.sqrt(11.25), rel=1e-15)
    assert t_shape_rigid_max_gap(t, r) == pytest.approx(math.sqrt(11.25) - 0.5)  # X - r = 2.854 < W = H = 4
    assert t_shape_rigid_caged_max(t, r) == pytest.approx(math.sqrt(11.25) + 0.5)
    assert t_shape_soft_max(t, 0.8) == pytest.approx(2.6)
    # X is the distance from a robot in the armpit (touching bar and stem) to the far end of the bar's top edge
    poly = t.polygon()
    armpit = Point(t.t1 / 2 + r, t.y_bar_bottom - r)
    assert poly.distance(armpit) == pytest.approx(r, rel=1e-12)
    assert armpit.distance(Point(-t.W / 2, t.y_top)) == pytest.approx(t_shape_x(t, r), rel=1e-15)
    # and that corner is the T's farthest point from the armpit robot
    assert max(armpit.distance(Point(p)) for p in poly.exterior.coords) == pytest.approx(t_shape_x(t, r))

    u = TShape(6.0, 1.0, 2.0, 2.0)
    assert (u.W, u.H, u.t1, u.t2) == (6.0, 3.0, 2.0, 1.0)
    # X = sqrt((4 + 0.8)² + 1.8²) = sqrt(26.28); here H = 3 binds: min{6, 3, 4.326}
    assert t_shape_x(u, 0.8) == pytest.approx(math.sqrt(26.28), rel=1e-15)
    assert t_shape_rigid_max_gap(u, 0.8) == 3.0 and t_shape_rigid_caged_max(u, 0.8) == pytest.approx(4.6)
    assert t_shape_soft_max(u, 1.0) == pytest.approx(3.0)  # 2 + min{2, 1}


def test_conditions_are_the_strict_inequalities():
    t = TShape(4.0, 1.0, 1.0, 3.0)
    r, top = 0.5, t_shape_rigid_caged_max(TShape(4.0, 1.0, 1.0, 3.0), 0.5)
    assert t_shape_rigid_condition(t, r, [top - 1e-9] * 3)
    assert not t_shape_rigid_condition(t, r, [top] * 3)  # strict
    assert not t_shape_rigid_condition(t, r, [2.5, 2.5, top + 0.1])  # every pair
    # soft: max{d_lm, d_nl} - 2 r_s < t2 and d_mn - 2 r_s < t1
    rs = 0.8
    assert t_shape_soft_condition(t, rs, 2.59, 2.59, 2.59)
    assert not t_shape_soft_condition(t, rs, 2.6, 2.5, 2.5)  # d_lm - 1.6 = t2: strict
    assert not t_shape_soft_condition(t, rs, 2.5, 2.61, 2.5)  # d_nl counts as d_lm does
    assert not t_shape_soft_condition(t, rs, 2.5, 2.5, 2.61)  # d_mn against t1
    wide_stem = TShape(4.0, 1.0, 2.0, 3.0)
    assert t_shape_soft_condition(wide_stem, rs, 2.5, 2.5, 3.5)  # d_mn - 1.6 = 1.9 < t1 = 2
    assert not t_shape_soft_condition(wide_stem, rs, 2.7, 2.5, 3.5)  # d_lm - 1.6 = 1.1 > t2 = 1


def test_shape_validation():
    with pytest.raises(
        GeometryError, match=r"^TShape: stem_width must be < bar_width, got stem_width=4 and bar_width=4$"
    ):
        TShape(4.0, 1.0, 4.0, 3.0)
    with pytest.raises(GeometryError, match=r"^TShape: bar_height must be a finite number > 0, got -1$"):
        TShape(4.0, -1.0, 1.0, 3.0)
    with pytest.raises(GeometryError, match=r"^t_shape_x: r_rigid must be a finite number > 0, got 0$"):
        t_shape_x(TShape(4.0, 1.0, 1.0, 3.0), 0.0)


# --------------------------------------------------------------------------- the formation


def test_formation_is_equilateral_and_touches_at_its_smallest_side():
    t = TShape(4.0, 1.0, 1.0, 3.0)
    r = 0.5
    least = t_shape_formation_min_separation(t, r)
    assert least == pytest.approx(2 * (1.0 + 2 * r) / SQRT3)  # l on the bar's top binds (the stem needs only 2)
    for s in (least, 3.0, 5.5):
        top, m, n = t_shape_formation(t, r, s)  # l, m, n
        assert m == pytest.approx((s / 2, t.y_bar_bottom - r)) and n == pytest.approx((-s / 2, t.y_bar_bottom - r))
        assert top[0] == 0.0
        for a, b in ((top, m), (m, n), (n, top)):
            assert math.dist(a, b) == pytest.approx(s, rel=1e-14)
    poly = t.polygon()
    top, m, n = t_shape_formation(t, r, least)
    assert poly.distance(Point(top)) == pytest.approx(r, rel=1e-12)  # touching
    assert poly.distance(Point(m)) == pytest.approx(r, rel=1e-12)  # under the bar
    with pytest.raises(GeometryError, match="robot l overlaps"):
        t_shape_formation(t, r, least * (1 - 1e-6))
    # a stem shorter than r: m clears the stem's bottom corner, at t1 + 2 sqrt(r² - (r - stem_height)²) = 1.8
    short = TShape(4.0, 0.2, 1.0, 0.2)
    assert t_shape_formation_min_separation(short, 0.5) == pytest.approx(1.8)
    _, m, _ = t_shape_formation(short, 0.5, 1.8)
    assert short.polygon().distance(Point(m)) == pytest.approx(0.5, rel=1e-12)
    with pytest.raises(GeometryError, match="robot m overlaps"):
        t_shape_formation(short, 0.5, 1.8 * (1 - 1e-6))


def test_infeasible_formation_message():
    t = TShape(4.0, 1.0, 1.0, 3.0)
    # l sits sqrt(3) - 1.5 = 0.232 above the bar's top: its disc of radius 0.5 reaches 2 - sqrt(3) = 0.268 into it
    with pytest.raises(GeometryError) as error:
        t_shape_formation(t, 0.5, 2.0)
    assert str(error.value) == (
        "t_shape_formation: at separation 2 robot l overlaps the object by 0.268 "
        "(the smallest feasible separation is 2.3094)"
    )
    # the stem binds: m is 0.75 from the stem's axis, whose side is at 1, with r = 0.8
    with pytest.raises(GeometryError) as error:
        t_shape_formation(TShape(6.0, 1.0, 2.0, 2.0), 0.8, 3.5)
    assert str(error.value) == (
        "t_shape_formation: at separation 3.5 robot m overlaps the object by 0.05 "
        "(the smallest feasible separation is 3.6)"
    )


# --------------------------------------------------------------------------- eq. (1) by brute force

# (dimensions, r, which term of min{W, H, X - r} binds, yaw step in degrees, what the oracle finds)
RIGID_CASES = [
    ((4.0, 1.0, 1.0, 3.0), 0.5, "X - r", 0.2, "tight"),
    ((2.0, 1.5, 0.5, 2.0), 0.5, "W", 0.2, "tight"),
    ((6.0, 1.0, 2.0, 2.0), 0.8, "H", 0.05, "conservative"),
]


@pytest.mark.parametrize(("dims", "r", "binds", "step_deg", "finding"), RIGID_CASES, ids=["X", "W", "H"])
def test_eq1_against_the_oracle_threshold(dims, r, binds, step_deg, finding):
    """The oracle brackets the separation at which the equilateral formation stops caging.

    ``upper`` is a proven escape, ``lower`` a proven cage. Eq. (1) claims a
    cage for every ``s`` below ``t_shape_rigid_caged_max``, so it is refuted
    if that exceeds ``upper``; it is shown conservative if it is below
    ``lower``. Measured (ratio analytic / threshold, from analytic/upper to
    analytic/lower):

    - X - r binds (4 x 1 bar, 1 x 3 stem, r 0.5): analytic 3.85410, oracle
      [3.83274, 3.87862] at 0.2° (ratio 0.9937 .. 1.0056), [3.84827, 3.86104]
      at 0.05°: tight, as the escape is the T swinging about m with m in its
      armpit, all of it within X of m's centre, which clears l and n once
      ``s - r >= X``.
    - W binds (2 x 1.5 bar, 0.5 x 2 stem, r 0.5): analytic 3, oracle
      [2.98351, 3.01726] at 0.2° (0.9943 .. 1.0055): tight, the bar drops
      between m and n once their gap reaches W.
    - H binds (6 x 1 bar, 2 x 2 stem, r 0.8): analytic 4.6, oracle
      [4.60586, 4.61945] at 0.05° (0.9958 .. 0.9987): conservative by
      0.1-0.4 %; the T must turn a quarter turn to pass with its height across
      a gap, and cannot do it in the cage.
    """
    shape = TShape(*dims)
    poly = shape.polygon()
    terms = {"W": shape.W, "H": shape.H, "X - r": t_shape_x(shape, r) - r}
    assert min(terms, key=terms.get) == binds
    analytic = t_shape_rigid_caged_max(shape, r)
    lo = t_shape_formation_min_separation(shape, r)
    assert lo < analytic
    found = escape_threshold(
        poly,
        (0.0, 0.0, 0.0),
        lambda s: [Disc(c, r) for c in _centres(shape, r, s)],
        lo,
        analytic + 1.0,
        tol=1e-3,
        yaw_step=math.radians(step_deg),
        quad_segs=16,
    )
    assert analytic <= found.upper  # eq. (1) is not refuted: no proven escape where it claims a cage
    assert found.upper - found.lower < 0.015 * analytic  # a bracket narrow enough to mean something
    if finding == "tight":
        assert found.lower <= analytic
    else:
        assert analytic < found.lower  # a proven cage beyond eq. (1)'s bound
        assert found.upper < 1.005 * analytic


# --------------------------------------------------------------------------- eq. (2) by brute force


def _hold(shape, r, rs, s, step_deg, q=8):
    centres = _centres(shape, r, s)
    return soft_hold(
        shape.polygon(),
        (0.0, 0.0, 0.0),
        [Disc(c, r) for c in centres],
        [Disc(c, rs) for c in centres],
        yaw_step=math.radians(step_deg),
        quad_segs=q,
    )


def test_eq2_holds_where_it_claims_and_loosens_well_beyond():
    shape, r, rs = TShape(4.0, 1.0, 1.0, 3.0), 0.5, 0.8
    analytic = t_shape_soft_max(shape, rs)  # 2.6
    assert t_shape_formation_min_separation(shape, r) < 2.35
    for s in (2.35, 2.45, 2.55):
        assert t_shape_soft_condition(shape, rs, s, s, s)
        assert _hold(shape, r, rs, s, 1.0).verdict is HoldVerdict.HELD
    for s in (3.3, 3.6):  # well beyond 2.6, still caged (eq. 1 up to 3.854)
        assert not t_shape_soft_condition(shape, rs, s, s, s)
        found = _hold(shape, r, rs, s, 1.0)
        assert found.verdict is HoldVerdict.LOOSE and found.lenient.verdict is PlanarVerdict.CAGED
        centres = _centres(shape, r, s)
        assert min(_clearances(shape.polygon(), found.witness, [Disc(c, rs) for c in centres])) > 0
        assert min(_clearances(shape.polygon(), found.witness, [Disc(c, r) for c in centres])) > 0
    assert analytic == pytest.approx(2.6)


def test_eq2_is_conservative_by_sqrt3_over_2_in_the_formation():
    """Bracket the separation where the soft parts stop holding, by bisection on the verdicts.

    Loose needs the bar clear of l above and of m, n below (vertical room
    ``s √3/2 - 2 r_s >= t2``) and the stem clear of m and n
    (``s - 2 r_s >= t1``): by translation alone the T is loose from
    ``max{2 (t2 + 2 r_s) / √3, 2 r_s + t1} = 3.0022``. Measured at 0.25°:
    held up to 2.9742, loose from 3.0304, around that bound (turning does not
    loosen it earlier); eq. (2)'s 2.6 is 0.866 of it.
    """
    shape, r, rs = TShape(4.0, 1.0, 1.0, 3.0), 0.5, 0.8
    analytic = t_shape_soft_max(shape, rs)
    loose_by_translation = max(2 * (shape.t2 + 2 * rs) / SQRT3, 2 * rs + shape.t1)
    assert loose_by_translation == pytest.approx(3.0022, abs=1e-4)

    def verdict(s):
        return _hold(shape, r, rs, s, 0.25, q=16).verdict

    a, b = 2.4, 3.6
    assert verdict(a) is HoldVerdict.HELD and verdict(b) is HoldVerdict.LOOSE
    held = bisect_transition(lambda s: verdict(s) is HoldVerdict.HELD, a, b, 2e-3).holds
    loose = bisect_transition(lambda s: verdict(s) is not HoldVerdict.LOOSE, held, b, 2e-3).fails
    assert analytic < held  # eq. (2) is sufficient here, and conservative
    assert held <= loose_by_translation  # sound: a loose pose exists from there on
    assert loose - held < 0.07 and abs(loose - loose_by_translation) < 0.04
    assert 0.85 < analytic / loose < analytic / held < 0.88


def test_eq2_holds_nowhere_in_a_formation_that_the_soft_parts_do_hold():
    # 6 x 1 bar, 2 x 2 stem, r 0.8, r_s 1: eq. (2) needs s < 2 + min{2, 1} = 3, the formation needs s >= 3.6;
    # by translation the T is loose only from max{2 (1 + 2) / √3, 2 + 2} = 4
    shape, r, rs = TShape(6.0, 1.0, 2.0, 2.0), 0.8, 1.0
    assert t_shape_soft_max(shape, rs) < t_shape_formation_min_separation(shape, r) == pytest.approx(3.6)
    s = 3.7
    assert not t_shape_soft_condition(shape, rs, s, s, s)
    assert _hold(shape, r, rs, s, 1.0).verdict is HoldVerdict.HELD
    assert _hold(shape, r, rs, 4.3, 1.0).verdict is HoldVerdict.LOOSE


# --------------------------------------------------------------------------- soft_hold known answers

# A 24-gon inscribed in the unit circle among three rigid discs of radius 1 at 120°, 2.2 from its centre.
# Gap between rigid discs 2.2 √3 - 2 = 1.81 < its min width 2 cos(π/24) = 1.983: caged; it can turn freely.
# It contains the disc of radius ρ = cos(π/24) about its centre p, so dist(c_i, polygon) <= |c_i - p| - ρ, and
# min_i |c_i - p| <= 2.2 wherever p can go (its centre cannot cross the triangle's sides: |p - c1| + |p - c2| =
# 3.81 there, < 2 (ρ + 1)). At p = 0 with edges facing c1 (yaw 0, edge midpoints every 15°) the distance is
# 2.2 - ρ for all three. So the soft discs of radius r_s at the same centres hold it iff r_s > 2.2 - ρ = 1.20856.
RING_D, RING_R = 2.2, 1.0
RING_CENTRES = [(RING_D * math.cos(a), RING_D * math.sin(a)) for a in (0.0, 2 * math.pi / 3, 4 * math.pi / 3)]


def _disc_object():
    poly = ellipse(1.0, 1.0, 0.01).polygon
    assert len(poly.exterior.coords) - 1 == 24
    return poly


def test_soft_hold_squeezed_disc_is_held():
    poly = _disc_object()
    rigid = [Disc(c, RING_R) for c in RING_CENTRES]
    found = soft_hold(poly, (0.15, 0.0, 0.0), rigid, [Disc(c, 1.3) for c in RING_CENTRES], yaw_step=math.radians(2))
    assert found.verdict is HoldVerdict.HELD and found.witness is None
    assert found.lenient.verdict is PlanarVerdict.CAGED and found.lenient.slices_built == 180  # it turns freely
    assert found.epsilon == pytest.approx(2 * math.sin(math.radians(1)))


def test_soft_hold_small_soft_discs_are_loose_with_a_checked_witness():
    poly = _disc_object()
    rigid = [Disc(c, RING_R) for c in RING_CENTRES]
    soft = [Disc(c, 1.15) for c in RING_CENTRES]
    start = (0.15, 0.0, 0.0)
    assert min(_clearances(poly, start, soft)) < 0  # the start itself is pressed by soft disc 1
    found = soft_hold(poly, start, rigid, soft, yaw_step=math.radians(2), quad_segs=8)
    assert found.verdict is HoldVerdict.LOOSE
    assert found.strict.verdict is PlanarVerdict.CAGED and found.lenient.verdict is PlanarVerdict.CAGED
    # the witness touches no soft disc and no rigid one, both with the rotation margin
    assert min(_clearances(poly, found.witness, soft)) > found.epsilon * 0.999
    assert min(_clearances(poly, found.witness, rigid)) > found.epsilon * 0.999
    # and it lies in the rigid cage (the only bounded component here)
    assert planar_escape(poly, found.witness, rigid, yaw_step=math.radians(2), quad_segs=8).lenient.verdict is (
        PlanarVerdict.CAGED
    )


def test_soft_hold_threshold_on_the_disc_is_exact_within_its_margins():
    poly = _disc_object()
    rigid = [Disc(c, RING_R) for c in RING_CENTRES]
    exact = RING_D - math.cos(math.pi / 24)
    step, q, tol = math.radians(2), 8, 2e-3
    eps, c = 2 * math.sin(step / 2), math.cos(math.pi / (4 * q))

    def verdict(rs):
        return soft_hold(poly, (0.15, 0.0, 0.0), rigid, [Disc(x, rs) for x in RING_CENTRES], yaw_step=step, quad_segs=q)

    a, b = 1.05, 1.35
    assert verdict(a).verdict is HoldVerdict.LOOSE and verdict(b).verdict is HoldVerdict.HELD
    loose = bisect_transition(lambda rs: verdict(rs).verdict is HoldVerdict.LOOSE, a, b, tol).holds
    held = bisect_transition(lambda rs: verdict(rs).verdict is not HoldVerdict.HELD, loose, b, tol).fails
    assert loose <= exact < held  # sound both ways
    # and tight: strict finds the loose pose at p = 0 once (r_s + eps) / c < 2.2 - ρ, lenient proves the hold
    # once (r_s - eps) c > 2.2 - ρ (the lenient component adds rotation slack of about eps more)
    assert exact * c - eps - tol <= loose
    assert held <= exact / c + 2 * eps + tol


def test_soft_hold_escape_and_start_errors():
    poly = _disc_object()
    wide = [Disc((3.0 * math.cos(a), 3.0 * math.sin(a)), 0.5) for a in (0.0, 2 * math.pi / 3, 4 * math.pi / 3)]
    found = soft_hold(poly, (0.0, 0.0, 0.0), wide, [Disc(d.center, 5.0) for d in wide], yaw_step=math.radians(5))
    assert found.verdict is HoldVerdict.ESCAPES and found.lenient is None and found.witness is None
    assert found.strict.verdict is PlanarVerdict.ESCAPES
    rigid = [Disc(c, RING_R) for c in RING_CENTRES]
    with pytest.raises(CageplanError, match=r"^soft_hold: the start pose must not overlap a rigid disc"):
        soft_hold(poly, (0.5, 0.0, 0.0), rigid, [], yaw_step=math.radians(5))
    with pytest.raises(CageplanError, match=r"^soft_hold: soft: discs\[0\] must be a Disc, got tuple$"):
        soft_hold(poly, (0.0, 0.0, 0.0), rigid, [((0.0, 0.0), 1.0)])
    # no soft disc at all: every pose is loose
    none = soft_hold(poly, (0.0, 0.0, 0.0), rigid, [], yaw_step=math.radians(5))
    assert none.verdict is HoldVerdict.LOOSE and none.witness[2] == 0.0


# --------------------------------------------------------------------------- convex objects between two discs


def test_minimum_width_closed_forms():
    assert minimum_width(rectangle(3.0, 2.0)) == pytest.approx(2.0, rel=1e-15)
    assert minimum_width(rectangle(1.0, 7.0)) == pytest.approx(1.0, rel=1e-15)
    # a triangle: its smallest altitude, 2 area / longest side; Heron for 12, 13, 14
    s = 19.5
    area = math.sqrt(s * (s - 12) * (s - 13) * (s - 14))
    assert minimum_width(triangle(12.0, 13.0, 14.0)) == pytest.approx(2 * area / 14, rel=1e-14)
    # a regular hexagon of circumradius a: flat to flat, √3 a (not the corner-to-corner 2a)
    hexagon = shapely.Polygon([(2 * math.cos(k * math.pi / 3), 2 * math.sin(k * math.pi / 3)) for k in range(6)])
    assert minimum_width(hexagon) == pytest.approx(2 * SQRT3, rel=1e-14)
    rotated = affinity.rotate(hexagon, 17.0, origin=(0, 0))
    assert minimum_width(rotated) == pytest.approx(2 * SQRT3, rel=1e-14)
    # a non-convex T: the width of its hull (here H = 4, W = 4, the slanted sides are farther)
    assert minimum_width(TShape(4.0, 1.0, 1.0, 3.0).polygon()) == pytest.approx(4.0, rel=1e-14)
    assert convex_escapes_between_two_discs(2.0, 2.0 + 1e-9) and not convex_escapes_between_two_discs(2.0, 2.0)
    with pytest.raises(GeometryError, match="^minimum_width: polygon must be a valid Polygon"):
        minimum_width(Point(0, 0))


R_GAP = 5.0


def _channel(g: float) -> list[Disc]:
    """Two gap discs with surfaces g apart on y = 0, walled off by big discs so y = 0 is blocked but for the gap.

    The scene of tests/test_planar_free_space.py: below the gap a cavity
    (|x| < 7 at y = 0, wider below) where the object starts, above it a
    widening channel. A convex object crossing y = 0 must pass between the
    two gap discs.
    """
    return [
        Disc((-(R_GAP + g / 2), 0.0), R_GAP),
        Disc((R_GAP + g / 2, 0.0), R_GAP),
        Disc((-107.0, 0.0), 100.0),
        Disc((107.0, 0.0), 100.0),
        Disc((0.0, -140.0), 100.0),
    ]


def test_a_triangle_passes_between_two_discs_iff_its_min_width_fits():
    tri = triangle(12.0, 13.0, 14.0)
    width = minimum_width(tri)  # 10.33: it must turn its longest side across the line to pass
    step, q, tol = math.radians(0.5), 16, 0.02
    found = escape_threshold(tri, (0.0, -20.0, math.pi / 2), _channel, 7.0, 13.0, tol=tol, yaw_step=step, quad_segs=q)
    assert not convex_escapes_between_two_discs(width, found.lower)  # lenient: caged at lower
    assert convex_escapes_between_two_discs(width, found.upper)  # strict: escapes at upper
    # margins of the bracket (derived in tests/test_planar_free_space.py::_margins): the strict gap discs are
    # at most (R + eps) / c, the lenient ones at least (R - eps) c - eps_half, c = cos(π / 4q)
    r_max = max(math.hypot(x, y) for x, y in tri.exterior.coords)
    eps, eps_half, c = 2 * r_max * math.sin(step / 2), 2 * r_max * math.sin(step / 4), math.cos(math.pi / (4 * q))
    assert found.upper - width <= 2 * ((R_GAP + eps) / c - R_GAP) + tol
    assert width - found.lower <= 2 * (R_GAP - ((R_GAP - eps) * c - eps_half)) + tol
