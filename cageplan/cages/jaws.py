"""``type: jaws``: the multi-jaw parallel grippers with rigid and soft parts (caging-based grasping, Maeda et al.).

The gripper comes from above: a flat palm (a box) with a pair of inverted-F
jaws closing symmetrically along x (``count: 2``), plus a pair of cylindrical
jaws closing along y (``count: 4``). Every jaw is made of cylindrical rigid
links of radius ``link_radius``, each covered by a cylindrical soft part up to
``soft_radius`` (a :class:`~cageplan.scene.Body` soft layer of thickness
``soft_radius - link_radius``; the escape queries see only the rigid links).

Geometry (world frame; the gripper axis is vertical through ``centre``,
default the centre of the object's bounds in x and y). With ``s`` the
separation, the distance between the inverted-F posts' axes (the opening):

- the palm: a box ``palm.size[0] x palm.size[1] x palm.thickness``, centred
  on the axis, its underside at ``z_palm = palm.height``;
- inverted-F jaw 1 (``+x``) and jaw 2 (``-x``), each three links:

  - ``jaw1_post``: a vertical cylinder of length ``post_length``, axis at
    ``x = ±s/2``, ``y = 0`` (about the gripper axis), from the palm's
    underside down to ``z_lower = z_palm - post_length``;
  - ``jaw1_lower``: the lower finger, a horizontal cylinder along x, axis at
    height ``z_lower`` (the post's lower end), from the post's axis inward to
    its tip at ``x = ±(s/2 - finger_length)``;
  - ``jaw1_upper``: the upper finger, the same at
    ``z_upper = z_lower + finger_spacing`` (the F's middle bar; the post goes
    on above it up to the palm);

- cylindrical jaws 3 (``+y``) and 4 (``-y``), four-jaw only: vertical
  cylinders ``jaw3`` and ``jaw4`` like the posts, axes at
  ``y = ±opening_ratio * s/2``, ``x = 0``.

Opposing fingers overlap each other when ``s < 2 finger_length``; collisions
between the gripper's own links are not checked.

Defaults, from the object's bounds ``[z_bottom, z_top]`` and ``c =
clearance`` (default ``link_radius``):

- ``z_lower = z_bottom - c - link_radius`` (the lower fingers pass ``c``
  below the object), or ``palm.height - post_length`` when both are given;
- ``z_upper = z_top + c + link_radius`` (the upper fingers pass ``c`` above
  it), unless ``finger_spacing`` is given;
- ``z_palm = palm.height``, else ``z_lower + post_length``, else ``c`` above
  the upper fingers' tops or the object's top, whichever is higher;
- ``finger_length``: half the object's extent along x (the tips meet over
  the axis when the posts touch a centred box); ``palm.thickness``:
  ``2 link_radius``; ``palm.size``: ``2 max(x, y extents) + 4 link_radius``
  square.

Building checks what the numbers alone cannot: the palm must be above the
object's top, the upper fingers below the palm, and closing from wide open
the jaws must first touch the object with a post (a finger that hits the
object first means the jaws cannot close around it). ``contact_separation``
is that first touch; ``soft_contact_max`` is the largest separation at which
every jaw (some soft part of it) presses on the object at its start.

For a sphere, the paper's conditions are reported beside the verdicts
(:mod:`cageplan.analytic.jaws`, which states the reading of ``A``,
``d_tip`` and ``d_soft``): ``condition_rigid`` (the largest ``s`` for which
eq. 5 holds), ``condition_soft`` (eq. 6) and ``object_inside``.

Any object works; tubes, cups, dumbbells and bulbs are primitives
(:mod:`cageplan.geometry.revolve`), and only a sphere has the paper's
conditions.
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from ..bisection import bisect_transition, step_until_fails
from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix, rpy_to_matrix
from ..scene import Body, CageFamily, centred_object
from ..schema import _fmt
from .base import CageParams, build_error, static_bodies
from .contact import ObjectProbe, group_compressions
from .margin import QUERY_MARGIN_KEYS, MarginSpec, measured_margin, parse_margin

log = logging.getLogger(__name__)

JAW_KEYS = (
    "count",
    "link_radius",
    "soft_radius",
    "post_length",
    "finger_length",
    "finger_spacing",
    "clearance",
    "opening_ratio",
    "centre",
    "palm",
)
PALM_KEYS = ("size", "thickness", "height")
POSITIVE_KEYS = ("link_radius", "soft_radius", "post_length", "finger_length", "finger_spacing", "opening_ratio")
COUNTS = (2, 4)
#: Finger links (the ones that must not touch the object first), by name suffix -> the key that places them.
FINGER_KEYS = {"upper": "finger_spacing", "lower": "post_length"}
#: Rotation of a cylinder's axis (local z) onto world x.
ALONG_X = rpy_to_matrix([0.0, 90.0, 0.0])


@dataclass(frozen=True)
class JawsParams(CageParams):
    """A jaws entry, parsed (lengths in config units; ``None``: derived from the object when built).

    Attributes
    ----------
    count : int
        2 or 4.
    link_radius : float
    soft_radius : float or None
        ``> link_radius``; ``None``: rigid jaws.
    post_length, finger_length, finger_spacing, clearance : float or None
    opening_ratio : float
        The cylindrical jaws' axes are ``opening_ratio * s`` apart.
    centre : (2,) float or None
        The gripper axis ``(x, y)``.
    palm_size : (2,) float or None
    palm_thickness, palm_height : float or None
    margin : MarginSpec or None
        ``margin: {samples, seed, checks}``: sample the position margin (:mod:`cageplan.cages.margin`).
    """

    count: int = 4
    link_radius: float = 0.0
    soft_radius: float | None = None
    post_length: float | None = None
    finger_length: float | None = None
    finger_spacing: float | None = None
    clearance: float | None = None
    opening_ratio: float = 1.0
    centre: tuple | None = None
    palm_size: tuple | None = None
    palm_thickness: float | None = None
    palm_height: float | None = None
    margin: MarginSpec | None = None


@dataclass(frozen=True)
class JawsFamily(CageFamily):
    """The jaws at separation ``s`` (see the module docstring for the geometry).

    Attributes
    ----------
    count : int
    centre : (2,) float
        The gripper axis.
    z_palm, z_lower, z_upper : float
        Heights of the palm's underside and of the lower and upper fingers' axes.
    post, finger : Shape
        The rigid cylinders of a post (and cylindrical jaw) and of a finger.
    soft_layer : float
        ``soft_radius - link_radius`` (0: rigid).
    finger_length, opening_ratio : float
    palm : Body or None
    """

    count: int = 4
    centre: tuple = (0.0, 0.0)
    z_palm: float = 0.0
    z_lower: float = 0.0
    z_upper: float = 0.0
    post: Shape | None = None
    finger: Shape | None = None
    soft_layer: float = 0.0
    finger_length: float = 0.0
    opening_ratio: float = 1.0
    palm: Body | None = None
    margin_spec: MarginSpec | None = None  #: ``margin:``: the position margin, measured when a summary asks
    margin_slack: object = None  #: the paper's gap slack at a separation, for the analytic margin (a sphere)

    @functools.cached_property
    def measured(self) -> dict:
        """The position margin's references (:func:`cageplan.cages.margin.measured_margin`)."""
        return measured_margin(self)

    def links_at(self, separation: float) -> tuple:
        """The jaws' links at separation ``s`` (without the palm).

        Returns
        -------
        links : tuple of Body
            ``jaw1_post, jaw1_upper, jaw1_lower, jaw2_post, jaw2_upper,
            jaw2_lower`` and, for four jaws, ``jaw3, jaw4``.
        """
        cx, cy = self.centre
        half, t = 0.5 * separation, self.soft_layer
        post_z = self.z_palm - 0.5 * self.post.param("height")
        links = []
        for index, side in enumerate((1.0, -1.0)):
            name = f"jaw{index + 1}"
            links.append(Body(f"{name}_post", self.post, pose_matrix([cx + side * half, cy, post_z]), soft_layer=t))
            finger_x = cx + side * (half - 0.5 * self.finger_length)
            for level, z in (("upper", self.z_upper), ("lower", self.z_lower)):
                pose = pose_matrix([finger_x, cy, z], ALONG_X)
                links.append(Body(f"{name}_{level}", self.finger, pose, soft_layer=t))
        if self.count == 4:
            for index, side in enumerate((1.0, -1.0)):
                y = cy + side * self.opening_ratio * half
                links.append(Body(f"jaw{index + 3}", self.post, pose_matrix([cx, y, post_z]), soft_layer=t))
        return tuple(links)

    def effectors_at(self, separation: float) -> tuple:
        return self.links_at(separation) + ((self.palm,) if self.palm is not None else ())

    def probe_axes(self) -> tuple:
        # out between each inverted-F post and its neighbouring cylindrical post (the world axes are tried anyway)
        if self.count == 2:
            return ()
        ratio = self.opening_ratio
        return tuple(
            np.array([sx, sy * ratio, 0.0]) / math.hypot(1.0, ratio) for sx in (1.0, -1.0) for sy in (1.0, -1.0)
        )


class JawsCageType:
    """``type: jaws`` (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    name = "jaws"
    keys = ("jaws", "margin")
    required = ("jaws",)

    def parse(self, problems, path, raw) -> JawsParams | None:
        base = f"{path}.jaws"
        if "jaws" not in raw:
            return None  # the entry's missing required key is reported already
        spec = problems.mapping(base, raw["jaws"], JAW_KEYS, required=("count", "link_radius"))
        if spec is None:
            return None
        before = len(problems.items)
        count = spec.get("count")
        if "count" in spec and not (isinstance(count, int) and not isinstance(count, bool) and count in COUNTS):
            problems.add(f"{base}.count", f"must be 2 or 4, got {_fmt(count)}")
        values = {}
        for key in POSITIVE_KEYS:
            if key in spec:
                values[key] = problems.number(f"{base}.{key}", spec[key], positive=True)
        if "clearance" in spec:
            values["clearance"] = problems.number(f"{base}.clearance", spec["clearance"], nonnegative=True)
        radius, soft = values.get("link_radius"), values.get("soft_radius")
        if radius is not None and soft is not None and soft <= radius:
            problems.add(
                f"{base}.soft_radius",
                f"must be > link_radius ({_fmt(radius)}): the soft part covers the rigid link, got {_fmt(soft)}",
            )
        spacing, length = values.get("finger_spacing"), values.get("post_length")
        if radius is not None and spacing is not None and spacing <= 2 * radius:
            problems.add(
                f"{base}.finger_spacing",
                f"must be > 2 * link_radius ({_fmt(2 * radius)}) so that the fingers do not overlap, "
                f"got {_fmt(spacing)}",
            )
        elif radius is not None and spacing is not None and length is not None and spacing > length - radius:
            problems.add(
                f"{base}.finger_spacing",
                f"must be <= post_length - link_radius ({_fmt(length - radius)}) so that the upper fingers hang "
                f"below the palm, got {_fmt(spacing)}",
            )
        if "opening_ratio" in spec and count == 2:
            problems.add(
                f"{base}.opening_ratio", "applies to the cylindrical jaws of count: 4 only; remove it or set count: 4"
            )
        centre = problems.vector(f"{base}.centre", spec["centre"], 2) if "centre" in spec else None
        palm = {}
        if "palm" in spec:
            palm = problems.mapping(f"{base}.palm", spec["palm"], PALM_KEYS) or {}
        size = problems.vector(f"{base}.palm.size", palm["size"], 2, positive=True) if "size" in palm else None
        thickness = (
            problems.number(f"{base}.palm.thickness", palm["thickness"], positive=True) if "thickness" in palm else None
        )
        height = problems.number(f"{base}.palm.height", palm["height"]) if "height" in palm else None
        margin = parse_margin(problems, f"{path}.margin", raw["margin"], QUERY_MARGIN_KEYS) if "margin" in raw else None
        if len(problems.items) > before or radius is None or count is None:
            return None
        return JawsParams(
            path=path,
            count=int(count),
            link_radius=radius,
            soft_radius=soft,
            post_length=length,
            finger_length=values.get("finger_length"),
            finger_spacing=spacing,
            clearance=values.get("clearance"),
            opening_ratio=values.get("opening_ratio", 1.0),
            centre=None if centre is None else tuple(float(v) for v in centre),
            palm_size=None if size is None else tuple(float(v) for v in size),
            palm_thickness=thickness,
            palm_height=height,
            margin=margin,
        )

    def build(self, params: JawsParams, obj, object_pose, environment) -> JawsFamily:
        base = f"{params.path}.jaws"
        bounds = world_bounds(obj.shape, object_pose)
        bottom, top = float(bounds[0, 2]), float(bounds[1, 2])
        extents = bounds[1] - bounds[0]
        r = params.link_radius
        gap = r if params.clearance is None else params.clearance
        centre = params.centre if params.centre is not None else tuple(0.5 * (bounds[0, :2] + bounds[1, :2]))
        layout = _layout(params, base, obj.name, bottom, top, gap)
        z_palm, z_lower, z_upper = layout
        finger_length = params.finger_length if params.finger_length is not None else 0.5 * float(extents[0])
        thickness = params.palm_thickness if params.palm_thickness is not None else 2.0 * r
        side = 2.0 * float(max(extents[0], extents[1])) + 4.0 * r
        size = params.palm_size if params.palm_size is not None else (side, side)
        palm = Body(
            "palm",
            Shape.primitive("box", extents=[size[0], size[1], thickness]),
            pose_matrix([centre[0], centre[1], z_palm + 0.5 * thickness]),
        )
        soft = 0.0 if params.soft_radius is None else params.soft_radius - r
        family = JawsFamily(
            object=centred_object(obj.name, obj.shape, object_pose),
            environment=static_bodies(environment),
            count=params.count,
            centre=(float(centre[0]), float(centre[1])),
            z_palm=z_palm,
            z_lower=z_lower,
            z_upper=z_upper,
            post=Shape.primitive("cylinder", radius=r, height=z_palm - z_lower),
            finger=Shape.primitive("cylinder", radius=r, height=finger_length),
            soft_layer=soft,
            finger_length=finger_length,
            opening_ratio=params.opening_ratio,
            palm=palm,
        )
        probe = ObjectProbe(family.object)
        contact = _contact_separation(family, bounds, base, probe)
        family = replace(family, contact_separation=contact, analytic=_conditions(obj, family, params))
        if soft > 0:
            family = replace(family, soft_contact_max=jaws_soft_contact_max(family, contact or 0.0, probe))
        if params.margin is not None:
            family = replace(family, margin_spec=params.margin, margin_slack=_sphere_slack(obj, family, params))
        log.debug(
            "jaws %s: palm at z=%.6g, fingers at z=%.6g and %.6g, contact at s=%s",
            params.path,
            z_palm,
            z_lower,
            z_upper,
            contact,
        )
        return family


def world_bounds(shape: Shape, pose: np.ndarray) -> np.ndarray:
    """Axis-aligned bounds of a shape at a pose: exact for spheres, boxes, cylinders and capsules.

    Parameters
    ----------
    shape : Shape
    pose : (4, 4) float

    Returns
    -------
    bounds : (2, 3) float
        ``[min, max]`` corners.
    """
    rotation, position = np.asarray(pose[:3, :3]), np.asarray(pose[:3, 3])
    if shape.kind == "sphere":
        half = np.full(3, shape.param("radius"))
    elif shape.kind == "box":
        half = np.abs(rotation) @ (0.5 * np.asarray(shape.param("extents")))
    elif shape.kind in ("cylinder", "capsule"):
        axis, radius, height = rotation[:, 2], shape.param("radius"), shape.param("height")
        across = radius * np.sqrt(np.clip(1.0 - axis * axis, 0.0, 1.0)) if shape.kind == "cylinder" else radius
        half = 0.5 * height * np.abs(axis) + across
    else:
        mesh = shape.to_trimesh().copy()
        mesh.apply_transform(pose)
        return np.asarray(mesh.bounds, dtype=np.float64)
    return np.array([position - half, position + half])


def _layout(params: JawsParams, base: str, name: str, bottom: float, top: float, gap: float) -> tuple:
    """``(z_palm, z_lower, z_upper)`` from the given keys and the defaults, or a build error naming the key."""
    r = params.link_radius
    if params.palm_height is not None and params.post_length is not None:
        z_lower = params.palm_height - params.post_length
    else:
        z_lower = bottom - gap - r  # the lower fingers pass the clearance below the object
    default = params.finger_spacing is None
    spacing = top + gap + r - z_lower if default else params.finger_spacing
    z_upper = z_lower + spacing
    if params.palm_height is not None:
        z_palm = params.palm_height
    elif params.post_length is not None:
        z_palm = z_lower + params.post_length
    else:
        z_palm = max(top, z_upper + r) + gap
    if z_palm < top:
        if params.palm_height is not None:
            raise build_error(
                f"{base}.palm.height",
                f"the palm's underside at z = {z_palm:.6g} is below the top of object {name!r} (z = {top:.6g}); "
                f"the gripper comes from above: expected a height >= {top:.6g}",
            )
        raise build_error(
            f"{base}.post_length",
            f"puts the palm's underside at z = {z_palm:.6g}, below the top of object {name!r} (z = {top:.6g}), "
            f"with the lower fingers at z = {z_lower:.6g}; expected post_length >= {top - z_lower:.6g}, "
            f"got {params.post_length:.6g}",
        )
    if z_upper + r > z_palm:
        given = "the default: clearance above the object's top" if default else "given"
        raise build_error(
            f"{base}.finger_spacing",
            f"puts the upper fingers' axes at z = {z_upper:.6g}, into the palm (its underside at z = {z_palm:.6g}); "
            f"expected finger_spacing <= post_length - link_radius = {z_palm - z_lower - r:.6g}, "
            f"got {spacing:.6g} ({given})",
        )
    return float(z_palm), float(z_lower), float(z_upper)


def touching(family: JawsFamily, separation: float, probe: ObjectProbe | None = None) -> list:
    """Names of the rigid jaw links (not the palm) that touch or overlap the object at its start at ``separation``."""
    probe = probe or ObjectProbe(family.object)
    return [link.name for link in family.links_at(separation) if probe.overlaps(link)]


def _contact_separation(family: JawsFamily, bounds: np.ndarray, base: str, probe: ObjectProbe) -> float | None:
    """The separation at which a rigid jaw first touches the object, closing from wide open.

    Raises a build error when the first touch is a finger's: the jaws cannot close around the object.
    """
    r = family.post.param("radius")
    corners = np.array([[x, y] for x in bounds[:, 0] for y in bounds[:, 1]]) - np.asarray(family.centre)
    reach = float(np.linalg.norm(corners, axis=1).max())
    far = 2.0 * (reach + family.finger_length + 2.0 * r) / min(1.0, family.opening_ratio)
    size = float(np.linalg.norm(bounds[1] - bounds[0]))

    def clear(separation: float) -> bool:
        return not touching(family, separation, probe)

    inward = step_until_fails(clear, far, -r / 8.0, far)
    if inward is None:
        log.warning("the jaws never touch object %r as they close to s = 0", family.object.name)
        return None
    transition = bisect_transition(clear, inward.holds, inward.fails, 1e-7 * size)
    hits = touching(family, transition.fails, probe)
    fingers = [h for h in hits if h.rsplit("_", 1)[-1] in FINGER_KEYS]
    if fingers:
        level = fingers[0].rsplit("_", 1)[-1]
        z = family.z_upper if level == "upper" else family.z_lower
        bottom, top = float(bounds[0, 2]), float(bounds[1, 2])
        if level == "upper":
            fix = f"finger_spacing >= {top + r - family.z_lower:.6g}"
        else:
            fix = f"post_length >= {family.z_palm - bottom + r:.6g}"
        raise build_error(
            f"{base}.{FINGER_KEYS[level]}",
            f"the {level} fingers (axes at z = {z:.6g}) hit object {family.object.name!r} at "
            f"s = {transition.fails:.6g} as the jaws close, before the posts reach it, so the jaws cannot close "
            f"around it; expected fingers that pass above or below the object (z from {bottom:.6g} to {top:.6g}), "
            f"e.g. {fix}",
        )
    return transition.holds


def jaw_compressions(family: JawsFamily, separation: float, probe: ObjectProbe | None = None) -> dict:
    """Each jaw's largest soft compression by the object at its start (:func:`group_compressions`).

    Parameters
    ----------
    family : JawsFamily
    separation : float
    probe : ObjectProbe, optional
        The object's collision geometry, to reuse across calls.

    Returns
    -------
    compressions : dict str -> float
        ``jaw1`` ... -> the largest ``t - d`` over the jaw's links (positive:
        the jaw presses); empty for rigid jaws.
    """
    if family.soft_layer <= 0:
        return {}
    return group_compressions(family.links_at(separation), probe or ObjectProbe(family.object))


def groups_soft_contact_max(
    family, start: float, probe: ObjectProbe, what: str, within: float | None = None
) -> float | None:
    """Largest separation at which every jaw (or finger) presses on the object at its start, through some soft part.

    As :func:`cageplan.soft.soft_contact_max`, with the links of a group
    taken together (:func:`group_compressions`): the search is
    :func:`cageplan.soft.contact_limit`'s.

    Parameters
    ----------
    family : CageFamily
        With ``links_at(s)`` and ``soft_layer`` > 0.
    start : float
        Separation to search from (the contact separation).
    probe : ObjectProbe
    what : str
        For the warnings ("the jaws' soft parts").
    within : float, optional
        The largest separation the effectors can take (a hand's straight
        fingers): beyond it nothing presses, so a grip that holds up to there
        reports it.

    Returns
    -------
    soft_contact_max : float or None
        ``None`` when some group does not press even at ``start``, or never lets go.
    """
    from ..soft import contact_limit

    scale = family.object.shape.bounding_center_radius()[1]

    def pressed(separation: float) -> bool:
        if within is not None and separation > within:
            return False
        groups = group_compressions(family.links_at(separation), probe)
        return bool(groups) and min(groups.values()) > 0.0

    return contact_limit(pressed, start, scale, what)


def jaws_soft_contact_max(family: JawsFamily, start: float = 0.0, probe: ObjectProbe | None = None) -> float | None:
    """Largest separation at which every jaw presses on the object at its start (:func:`groups_soft_contact_max`).

    Parameters
    ----------
    family : JawsFamily
    start : float
        Separation to search from (the contact separation).
    probe : ObjectProbe, optional

    Returns
    -------
    soft_contact_max : float or None
        ``None`` when some jaw does not press even at ``start``, or never lets go.
    """
    return groups_soft_contact_max(family, start, probe or ObjectProbe(family.object), "the jaws' soft parts")


def gripper_of(family: JawsFamily, soft_radius: float | None = None):
    """The family's gripper as :class:`~cageplan.analytic.jaws.JawGripper` (for the paper's conditions)."""
    from ..analytic.jaws import JawGripper

    return JawGripper(
        count=family.count,
        link_radius=family.post.param("radius"),
        finger_length=family.finger_length,
        z_lower=family.z_lower,
        z_upper=family.z_upper,
        soft_radius=soft_radius,
        opening_ratio=family.opening_ratio,
        centre=family.centre,
    )


def _conditions(obj, family: JawsFamily, params: JawsParams) -> dict:
    """Eqs. (5) and (6) and the centre-in-prism test, for a sphere; nothing for other objects."""
    if obj.shape.kind != "sphere":
        return {}
    from ..analytic.jaws import sphere_conditions

    return sphere_conditions(
        gripper_of(family, params.soft_radius), obj.shape.param("radius"), family.object.pose[:3, 3]
    )


def _sphere_slack(obj, family: JawsFamily, params: JawsParams):
    """How far eqs. (5) and (6) let their gaps grow at a separation, for a sphere (``None`` for other objects).

    Eq. (5) needs ``max{A, d_tip} < 2R`` and eq. (6) ``min{d_soft} < 2R``; moving each jaw by ``e`` changes
    every gap by at most ``2 e`` (:func:`cageplan.cages.margin.analytic_margin`).
    """
    if obj.shape.kind != "sphere":
        return None
    return functools.partial(sphere_slack, gripper_of(family, params.soft_radius), 2.0 * obj.shape.param("radius"))


def sphere_slack(gripper, diameter: float, separation: float) -> float:
    """The smallest slack of eqs. (5) and, with soft parts, (6) at ``separation`` (see :func:`_sphere_slack`)."""
    from ..analytic.jaws import corner_gap, soft_gaps, tip_gap

    rigid = diameter - max(corner_gap(gripper, separation), tip_gap(gripper, separation))
    if gripper.soft_radius is None:
        return rigid
    return min(rigid, diameter - min(soft_gaps(gripper, separation)))
