"""``type: robots``: circular robots around an object in the plane (caging-based grasping, Maeda et al.).

Each robot is a vertical cylinder of radius ``r_rigid`` (its rigid part),
optionally wrapped in a soft layer up to ``r_soft``. The object is usually a
``polygon:`` prism and the cage usually ``space: planar`` (the object moves
in x, y and yaw), but neither is required. A formation places the robots:

- ``formation: {triangle: {centre: [x, y], yaw: deg}}``: an equilateral
  triangle whose side is the separation ``s`` (the paper's ``d_ij``), centred
  on the origin of the object's frame (a polygon's area centroid) unless
  ``centre`` is given; robot ``l`` sits at
  ``yaw + 90°`` (above the object when ``yaw`` is 0), ``m`` and ``n`` at
  ``+210°`` and ``+330°``;
- ``formation: {positions: [[x, y], ...]}``: robots at the given points at
  ``s = 0``, each moving ``s`` away from the points' centroid;
- ``formation: {rays: {angles: [deg, ...]}}``: each robot on a ray from the
  origin of the object's frame, touching the object at ``s = 0`` (coming in from outside)
  and ``s`` farther out along its ray at separation ``s``.

``contact_separation`` is the separation at which a rigid robot first
touches the object, coming in from outside. For a T-shaped outline in a
triangle formation the paper's sufficient conditions are reported beside the
verdicts (:mod:`cageplan.analytic.caging_grasp`): ``condition_rigid`` (the
largest side for which eq. 1 holds), ``condition_soft`` (eq. 2) and
``position_margin`` (the largest per-robot displacement that keeps both at the
contact separation: every centre distance changes by at most twice it).

Elsewhere there is no closed form, and ``margin: {samples, seed}`` samples it
for a ``polygon:`` object (:func:`sampled_position_margin`, with the exact
planar oracle): ``position_margin`` (``position_margin_sampled`` beside the T's
analytic value) and ``position_margin_samples`` (the count).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from ..bisection import bisect_transition, step_until_fails
from ..errors import CageplanError, GeometryError
from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix
from ..probes import DEFAULT_PROBES, ProbeKind
from ..scene import Body, CageFamily, centred_object
from .base import CageParams, build_error, static_bodies
from .margin import (  # noqa: F401  (MARGIN_TOLERANCE: the search's tolerance in rigid radii, for callers)
    MARGIN_TOLERANCE,
    DrawOutcome,
    PositionMargin,
    clear_separation,
    margin_fields,
    parse_margin,
    search_margin,
    unit_draws,
)

log = logging.getLogger(__name__)

FORMATIONS = ("triangle", "positions", "rays")
ROBOT_KEYS = ("r_rigid", "r_soft", "height")
#: Yaw step of the exact planar oracle in the margin's checks (radians), as the exact soft hold of the rows.
MARGIN_YAW_STEP = math.radians(1.0)


@dataclass(frozen=True)
class RobotsParams(CageParams):
    """A robots entry, parsed.

    Attributes
    ----------
    r_rigid : float
    r_soft : float or None
        Outer radius of the soft part (``> r_rigid``), if any.
    height : float or None
        Cylinder height; ``None``: twice the object's height.
    formation : str
        ``"triangle"`` or ``"positions"``.
    positions : tuple of (2,) float
        The robots at ``s = 0`` (``positions`` formation).
    centre : (2,) float or None
        The triangle's centre (``None``: the object's).
    yaw_deg : float
        The triangle's turn.
    ray_angles : tuple of float
        Degrees of the rays (``rays`` formation).
    margin_samples : int
        Perturbations sampled for the position margin (0: not sampled).
    margin_seed : int
    """

    r_rigid: float = 0.0
    r_soft: float | None = None
    height: float | None = None
    formation: str = "triangle"
    positions: tuple = ()
    centre: tuple | None = None
    yaw_deg: float = 0.0
    ray_angles: tuple = ()
    margin_samples: int = 0
    margin_seed: int = 1


@dataclass(frozen=True)
class RobotsFamily(CageFamily):
    """Cylindrical robots at formation positions that spread with ``s``."""

    robot: Shape | None = None
    soft_layer: float = 0.0
    z: float = 0.0
    formation: str = "triangle"
    anchors: tuple = ()  #: (2,) positions at s = 0 (positions), or unit directions from the centre (triangle, rays)
    centre: np.ndarray | None = None
    offsets: tuple = ()  #: rays: each robot's distance from the centre at s = 0 (touching)
    margin: object = None  #: the sampled PositionMargin, when the entry asks for one
    polygon: object = None  #: the object's outline (shapely, in its frame), kept with a sampled margin
    #: ``(x, y, yaw)`` of the object's own frame (a polygon's reference point) at its start, yaw in radians
    start: tuple = (0.0, 0.0, 0.0)

    def margin_scene(self, error: float | None = None, sample: int | None = None):
        """The scene of one sampled perturbation of the position margin, for an escape query.

        Parameters
        ----------
        error : float, optional
            ``e`` (default: the margin found).
        sample : int, optional
            Which draw (default: the worst, the first that failed just above the margin).

        Returns
        -------
        scene : Scene
            The formation at :func:`margin_separation` for ``e``, robot ``i`` moved by ``e * directions[sample, i]``.
        """
        from ..scene import Scene

        if self.margin is None:
            raise GeometryError("margin_scene: this cage sampled no position margin (give the entry a margin: key)")
        e = self.margin.margin if error is None else float(error)
        k = self.margin.worst if sample is None else int(sample)
        if e is None or k is None:
            raise GeometryError(f"margin_scene: no margin or worst sample to place (margin {e}, sample {k})")
        separation = margin_separation(self, self.polygon, e)
        effectors = self.perturbed_effectors(separation, e * self.margin.directions[k])
        return Scene(
            self.object,
            effectors,
            self.environment,
            separation,
            probe_axes=self.probe_axes(),
            probe_kinds=self.probe_kinds(),
        )

    def perturbed_effectors(self, separation: float, displacements) -> tuple:
        """The robots at ``separation``, robot ``i`` moved by ``displacements[i]`` ((n, 2) float) in the plane."""
        moved = []
        for body, shift in zip(self.effectors_at(separation), np.asarray(displacements, dtype=np.float64)):
            pose = body.pose.copy()
            pose[:2, 3] += shift
            moved.append(Body(body.name, body.shape, pose, soft_layer=body.soft_layer))
        return tuple(moved)

    def robot_positions(self, separation: float) -> list:
        """``(x, y)`` of every robot at separation ``s``."""
        if self.formation == "triangle":
            circumradius = separation / math.sqrt(3.0)
            return [self.centre + circumradius * np.asarray(u) for u in self.anchors]
        if self.formation == "rays":
            return [self.centre + (d + separation) * np.asarray(u) for u, d in zip(self.anchors, self.offsets)]
        return [np.asarray(p) + separation * _unit(np.asarray(p) - self.centre) for p in self.anchors]

    def effectors_at(self, separation: float) -> tuple:
        return tuple(
            Body(f"robot{i + 1}", self.robot, pose_matrix([xy[0], xy[1], self.z]), soft_layer=self.soft_layer)
            for i, xy in enumerate(self.robot_positions(separation))
        )

    def probe_kinds(self) -> tuple:
        # planar robots are the one committed cage type where orbits escaped first (12 rows)
        return DEFAULT_PROBES + (ProbeKind.ORBIT,)

    def probe_axes(self) -> tuple:
        # towards each robot and out between each two neighbours, in the plane
        points = self.robot_positions(1.0)
        axes = []
        for i, point in enumerate(points):
            axes.append(_unit(np.append(point - self.centre, 0.0)))
            middle = 0.5 * (point + points[(i + 1) % len(points)]) - self.centre
            if np.linalg.norm(middle) > 1e-12:
                axes.append(_unit(np.append(middle, 0.0)))
        return tuple(axes)


class RobotsCageType:
    """``type: robots`` (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    name = "robots"
    keys = ("robots", "formation", "margin")
    required = ("robots", "formation")

    def parse(self, problems, path, raw) -> RobotsParams | None:
        robots = problems.mapping(f"{path}.robots", raw.get("robots", {}), ROBOT_KEYS, required=("r_rigid",))
        values = {}
        for key in ROBOT_KEYS:
            if isinstance(robots, dict) and key in robots:
                values[key] = problems.number(f"{path}.robots.{key}", robots[key], positive=True)
        r_rigid, r_soft = values.get("r_rigid"), values.get("r_soft")
        if r_rigid is not None and r_soft is not None and r_soft <= r_rigid:
            problems.add(f"{path}.robots.r_soft", f"must be > r_rigid ({r_rigid:g}), got {r_soft:g}")
            return None
        formation = raw.get("formation")
        if not isinstance(formation, dict):
            problems.add(
                f"{path}.formation", f"must be {{triangle: {{...}}}} or {{positions: [...]}}, got {formation!r}"
            )
            return None
        given = [k for k in FORMATIONS if k in formation]
        unknown = [k for k in formation if k not in FORMATIONS]
        for key in unknown:
            problems.add(f"{path}.formation.{key}", f"unknown key; expected one of: {', '.join(FORMATIONS)}")
        if len(given) != 1:
            problems.add(
                f"{path}.formation",
                "give exactly one of triangle, positions or rays, got " + (" and ".join(given) if given else "none"),
            )
            return None
        kind = given[0]
        params = dict(path=path, r_rigid=r_rigid or 0.0, r_soft=r_soft, height=values.get("height"), formation=kind)
        if kind == "triangle":
            spec = problems.mapping(f"{path}.formation.triangle", formation["triangle"] or {}, ("centre", "yaw"))
            spec = spec or {}
            centre = (
                problems.vector(f"{path}.formation.triangle.centre", spec["centre"], 2) if "centre" in spec else None
            )
            yaw = problems.number(f"{path}.formation.triangle.yaw", spec.get("yaw", 0.0))
            if yaw is None or ("centre" in spec and centre is None):
                return None
            params.update(centre=None if centre is None else tuple(centre), yaw_deg=yaw)
        elif kind == "rays":
            spec = problems.mapping(f"{path}.formation.rays", formation["rays"] or {}, ("angles",), ("angles",))
            angles = (spec or {}).get("angles")
            if not (isinstance(angles, list) and len(angles) >= 2):
                problems.add(f"{path}.formation.rays.angles", f"must be a list of two or more degrees, got {angles!r}")
                return None
            parsed = [problems.number(f"{path}.formation.rays.angles[{i}]", a) for i, a in enumerate(angles)]
            if None in parsed:
                return None
            params.update(ray_angles=tuple(parsed))
        else:
            points = formation["positions"]
            if not isinstance(points, list) or len(points) < 2:
                problems.add(f"{path}.formation.positions", f"must be a list of two or more [x, y], got {points!r}")
                return None
            parsed = [problems.vector(f"{path}.formation.positions[{i}]", p, 2) for i, p in enumerate(points)]
            if any(p is None for p in parsed):
                return None
            centroid = np.mean(parsed, axis=0)
            for i, point in enumerate(parsed):
                if np.linalg.norm(point - centroid) < 1e-12:
                    problems.add(
                        f"{path}.formation.positions[{i}]",
                        "is the formation's centroid, so it has no direction to move in as s grows; "
                        "move it off the centroid",
                    )
                    return None
            params.update(positions=tuple(tuple(p) for p in parsed))
        if "margin" in raw:
            margin = parse_margin(problems, f"{path}.margin", raw["margin"])
            if margin is None:
                return None
            params.update(margin_samples=margin.samples, margin_seed=margin.seed)
        if r_rigid is None:
            return None
        return RobotsParams(**params)

    def build(self, params: RobotsParams, obj, object_pose, environment) -> RobotsFamily:
        body = centred_object(obj.name, obj.shape, object_pose)
        mesh = obj.shape.to_trimesh().copy()
        mesh.apply_transform(object_pose)
        bounds = np.asarray(mesh.bounds)
        z = float(0.5 * (bounds[0, 2] + bounds[1, 2]))
        height = params.height or 2.0 * float(bounds[1, 2] - bounds[0, 2])
        robot = Shape.primitive("cylinder", radius=params.r_rigid, height=height)
        soft = 0.0 if params.r_soft is None else params.r_soft - params.r_rigid
        if params.formation == "triangle":
            origin = object_pose[:2, 3]  # the object's frame: a polygon's reference point (its area centroid)
            centre = np.asarray(params.centre if params.centre is not None else origin, dtype=np.float64)
            angles = [math.radians(params.yaw_deg + 90.0 + 120.0 * k) for k in range(3)]
            anchors = tuple((math.cos(a), math.sin(a)) for a in angles)
        elif params.formation == "rays":
            centre = np.asarray(object_pose[:2, 3], dtype=np.float64)
            anchors = tuple((math.cos(math.radians(a)), math.sin(math.radians(a))) for a in params.ray_angles)
        else:
            anchors = params.positions
            centre = np.mean(np.asarray(anchors), axis=0)
        family = RobotsFamily(
            object=body,
            environment=static_bodies(environment),
            robot=robot,
            soft_layer=soft,
            z=z,
            formation=params.formation,
            anchors=anchors,
            centre=centre,
            start=(
                float(object_pose[0, 3]),
                float(object_pose[1, 3]),
                math.atan2(object_pose[1, 0], object_pose[0, 0]),
            ),
        )
        if params.formation == "positions":
            _check_clear_at_start(family, params.path)
        if params.formation == "rays":
            family = replace(family, offsets=_touching_offsets(family, bounds))
        contact = _contact_separation(family, bounds)
        family = replace(family, contact_separation=contact, analytic=_conditions(obj, family, params))
        outline = getattr(obj, "outline", None)
        if params.margin_samples and outline is None:
            raise build_error(
                f"{params.path}.margin",
                f"samples the planar oracle, which needs a polygon: object; object {obj.name!r} is not one",
            )
        if params.margin_samples:
            result = sampled_position_margin(family, outline.polygon, params.margin_samples, params.margin_seed)
            key = "position_margin_sampled" if "position_margin" in family.analytic else "position_margin"
            sampled = margin_fields(result, key)
            family = replace(family, analytic={**family.analytic, **sampled}, margin=result, polygon=outline.polygon)
        if soft > 0:
            from ..soft import soft_contact_max

            family = replace(family, soft_contact_max=soft_contact_max(family, start=contact))
        return family


def _unit(vector: np.ndarray) -> np.ndarray:
    return vector / np.linalg.norm(vector)


def _overlaps(family: RobotsFamily, separation: float) -> list:
    """Indices of the rigid robots that overlap the object at its start at ``separation``."""
    from ..geometry.transforms import matrix_to_quat
    from ..scene import Scene
    from ..world import CollisionWorld

    pose = family.object.pose
    position, quat = pose[:3, 3], matrix_to_quat(pose[:3, :3])
    rigid = tuple(Body(b.name, b.shape, b.pose) for b in family.effectors_at(separation))
    hits = []
    for index, robot in enumerate(rigid):
        world = CollisionWorld(Scene(family.object, (robot,), (), separation))
        if world.colliding(position, quat):
            hits.append(index)
    return hits


def _touching_offsets(family: RobotsFamily, bounds: np.ndarray) -> tuple:
    """Each ray's distance at which its robot, coming in from outside, first touches the object."""
    radius = family.robot.param("radius")
    size = float(np.linalg.norm(bounds[1, :2] - bounds[0, :2]))
    far = size + 2.0 * radius
    offsets = []
    for index, direction in enumerate(family.anchors):
        alone = replace(family, anchors=(direction,), offsets=(0.0,))

        def clear(distance: float, alone=alone) -> bool:
            return not _overlaps(alone, distance)

        inward = step_until_fails(clear, far, -radius / 8.0, far)
        offsets.append(
            0.0 if inward is None else bisect_transition(clear, inward.holds, inward.fails, 1e-6 * size).holds
        )
    return tuple(offsets)


def _check_clear_at_start(family: RobotsFamily, path: str) -> None:
    hits = _overlaps(family, 0.0)
    if hits:
        index = hits[0]
        x, y = family.anchors[index]
        raise build_error(
            f"{path}.formation.positions[{index}]",
            f"robot {index + 1} at ({x:g}, {y:g}) overlaps object {family.object.name!r} at its start; "
            "expected every robot clear of the object at s = 0",
        )


def _contact_separation(family: RobotsFamily, bounds: np.ndarray) -> float:
    """The separation at which a rigid robot first touches the object, the robots coming in from far out."""
    radius = family.robot.param("radius")
    size = float(np.linalg.norm(bounds[1, :2] - bounds[0, :2]))
    far = 4.0 * (size + 2.0 * radius)
    step = radius / 8.0

    def clear(separation: float) -> bool:
        return not _overlaps(family, separation)

    if not clear(far):  # the object is larger than this formation will ever be
        return far
    inward = step_until_fails(clear, far, -step, far)
    if inward is None:
        return 0.0
    return bisect_transition(clear, inward.holds, inward.fails, 1e-6 * size).holds


def _conditions(obj, family: RobotsFamily, params: RobotsParams) -> dict:
    """The paper's sufficient conditions, where they apply: a T-shaped outline among three robots (l, m, n).

    Robots are taken in formation order as the paper's ``l`` (above the bar), ``m`` and ``n`` (the armpits).
    Every pairwise distance grows with ``s`` in both formations, so each condition holds on an interval
    ``[0, s*)``; ``condition_rigid`` and ``condition_soft`` are those ``s*``, found by bisection on the
    conditions themselves (for the triangle, ``s* = 2 r + min{W, H, X - r}`` in closed form).
    """
    outline = getattr(obj, "outline", None)
    if outline is None or outline.kind != "t_shape" or len(family.anchors) != 3:
        return {}
    from ..analytic.caging_grasp import TShape, t_shape_rigid_condition, t_shape_soft_condition

    shape = TShape(*(outline.param(n) for n in ("bar_width", "bar_height", "stem_width", "stem_height")))

    def distances(separation: float) -> dict:
        l_xy, m_xy, n_xy = family.robot_positions(separation)
        return {
            "lm": float(np.linalg.norm(l_xy - m_xy)),
            "nl": float(np.linalg.norm(n_xy - l_xy)),
            "mn": float(np.linalg.norm(m_xy - n_xy)),
        }

    def rigid(separation: float) -> bool:
        return t_shape_rigid_condition(shape, params.r_rigid, list(distances(separation).values()))

    def soft(separation: float) -> bool:
        d = distances(separation)
        return t_shape_soft_condition(shape, params.r_soft, d["lm"], d["nl"], d["mn"])

    conditions = {}
    scale = shape.W + shape.H
    at_contact = distances(family.contact_separation or 0.0)
    conditions["position_margin"] = _t_shape_margin(shape, params, at_contact)
    for key, holds in (("condition_rigid", rigid), ("condition_soft", soft if params.r_soft else None)):
        if holds is None or not holds(0.0):
            continue
        bracket = step_until_fails(holds, 0.0, 0.05 * scale, 20.0 * scale, growth=2.0)
        if bracket is not None:
            conditions[key] = bisect_transition(holds, bracket.holds, bracket.fails, 1e-9 * scale).fails
    return conditions


def _t_shape_margin(shape, params: RobotsParams, d: dict) -> float:
    """The paper's robustness claim, measured: the largest per-robot displacement ``e`` that keeps eq. (1) and (2).

    Moving each robot by at most ``e`` changes every centre distance by at most ``2 e``, so both conditions survive
    every such perturbation when ``2 e`` is below each condition's slack. Evaluated at the formation's contact
    separation (where the squeeze ends); negative when a condition already fails there. Analytic, from the
    conditions: a lower bound on the margin of the true cage and hold, which the conditions under-approximate.
    """
    from ..analytic.caging_grasp import t_shape_rigid_max_gap

    rigid = t_shape_rigid_max_gap(shape, params.r_rigid) - (max(d.values()) - 2.0 * params.r_rigid)
    slack = [rigid]
    if params.r_soft is not None:
        slack.append(shape.t2 - (max(d["lm"], d["nl"]) - 2.0 * params.r_soft))
        slack.append(shape.t1 - (d["mn"] - 2.0 * params.r_soft))
    return 0.5 * min(slack)


def sampled_position_margin(family: RobotsFamily, polygon, samples: int, seed: int) -> PositionMargin:
    """The paper's robustness claim, sampled where no closed form gives it: the largest per-robot error ``e`` kept.

    The formation is placed at the smallest separation from ``contact_separation`` at which every rigid robot is
    at least ``e`` clear of the object's start (backed off by the error it must tolerate, so that no error of
    ``e`` puts a robot into the object), then each robot is moved by ``e`` times a point drawn uniformly from the
    unit disc (``samples`` draws of all robots, seeded by ``seed``; the same draws at every ``e``). A draw is
    judged by the exact planar oracle (:mod:`cageplan.planar.free_space`) at its yaw step of ``MARGIN_YAW_STEP``:
    it keeps the cage and the hold when :func:`~cageplan.planar.free_space.soft_hold` proves HELD (with no soft
    parts: when :func:`~cageplan.planar.free_space.planar_escape`'s lenient search proves CAGED); LOOSE, ESCAPES
    and an undecided bracket count against it. The margin is bracketed by doubling steps from
    ``MARGIN_FIRST_STEP`` rigid radii and bisected to ``MARGIN_TOLERANCE`` radii, as every contact search is
    (:mod:`cageplan.bisection`); it assumes that a larger error does not help. Evidence from samples: an
    unsampled perturbation within the margin may fail.

    Parameters
    ----------
    family : RobotsFamily
    polygon : shapely.geometry.Polygon
        The object's outline in its frame.
    samples, seed : int

    Returns
    -------
    margin : PositionMargin
    """
    from ..planar.free_space import Disc, PlanarVerdict, planar_escape, soft_hold

    start = family.start
    rigid = family.robot.param("radius")
    soft = rigid + family.soft_layer if family.soft_layer > 0 else None
    directions = unit_draws(samples, len(family.anchors), seed, 2)
    placements = {}  # e -> separation: every draw at one error shares its placement

    def judge(e: float, k: int) -> DrawOutcome:
        """``HELD``, or why not."""
        if e not in placements:
            placements[e] = margin_separation(family, polygon, e)
        separation = placements[e]
        centres = [np.asarray(p) + e * directions[k, i] for i, p in enumerate(family.robot_positions(separation))]
        discs = [Disc((float(c[0]), float(c[1])), rigid) for c in centres]
        if soft is None:
            result = planar_escape(polygon, start, discs, yaw_step=MARGIN_YAW_STEP).lenient.verdict
            if result is PlanarVerdict.CAGED:
                return DrawOutcome.HELD
            return DrawOutcome.ESCAPES if result is PlanarVerdict.ESCAPES else DrawOutcome.UNDECIDED
        softs = [Disc(d.center, soft) for d in discs]
        try:
            result = soft_hold(polygon, start, discs, softs, yaw_step=MARGIN_YAW_STEP).verdict
        except CageplanError:  # within the oracle's rotation error of the start: it cannot judge
            return DrawOutcome.UNDECIDED
        return DrawOutcome(result.value)

    return search_margin(judge, samples, directions, rigid)


def margin_separation(family: RobotsFamily, polygon, e: float) -> float:
    """Where :func:`sampled_position_margin` places the formation for an error ``e``.

    The smallest separation from ``contact_separation`` at which every rigid robot is at least ``e`` clear of
    the object's start (bisected to 1e-9 rigid radii; the clearance grows with the separation).
    """
    placed = shapely_placed(polygon, family.start)
    rigid = family.robot.param("radius")

    def clearance(separation: float) -> float:
        return min(placed.distance(_point(p)) for p in family.robot_positions(separation)) - rigid

    base = family.contact_separation or 0.0
    return clear_separation(clearance, base, e, base + 1e3 * rigid, 1e-9 * rigid)


def shapely_placed(polygon, start):
    """The outline at its start ``(x, y, yaw)`` in the plane."""
    from shapely import affinity

    turned = affinity.rotate(polygon, start[2], origin=(0.0, 0.0), use_radians=True)
    return affinity.translate(turned, start[0], start[1])


def _point(xy):
    from shapely.geometry import Point

    return Point(float(xy[0]), float(xy[1]))
