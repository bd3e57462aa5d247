"""``type: hand``: the articulated hand with rigid and soft parts (caging-based grasping, Maeda et al.).

Two or three fingers on a flat palm, circularly symmetric about the palm's
vertical axis through ``centre`` (default: the centre of the object's bounds
in x and y). The joint law, the separation ``s = d_tip`` and ``D`` are stated
in :mod:`cageplan.analytic.hand`.

Geometry (world frame):

- the palm: a ``cylinder`` disc (diameter ``palm.size``) or a square
  ``box`` (side ``palm.size``), ``palm.thickness`` thick, centred on the
  axis, its underside at ``z_palm = palm.height``;
- finger ``k`` (``finger{k+1}_link1`` ... ``_link3``): three cuboid links,
  ``link_width`` across the finger's plane and ``link_thickness`` in it, each
  the box around its centre line from joint to joint
  (:meth:`~cageplan.analytic.hand.HandKinematics.joints`). Link 1 hangs
  straight down from the palm at ``base_radius`` from the axis.

Soft parts: each link carries a cylindrical soft part of radius
``soft_radius``, modelled as a :class:`~cageplan.scene.Body` soft layer of
thickness ``soft_radius - h``, ``h = max(link_width, link_thickness) / 2``
(the escape queries see only the rigid links).

Defaults: ``palm.height``: the object's top plus ``clearance`` (default
``2 h``); ``palm.thickness``: ``2 h``; ``palm.size``: ``2 base_radius + 4 h``;
``palm.shape``: ``cylinder``. Collisions between the hand's own links are not
checked.

Building checks what the numbers alone cannot, as the jaws do: the open hand
(fingers straight, ``s = d_tip(0)``) must be clear of the object at its start,
and the straight fingertips must reach below the middle of the object's
bounds (else the links are too short to close around it). Closing from open,
``contact_separation`` is the separation at which a rigid link first touches
the object (``None`` when none does down to the most bent fingers), and with
soft parts ``soft_contact_max`` is the largest separation at which every
finger (some soft part of it) presses on the object at its start
(:func:`cageplan.cages.jaws.groups_soft_contact_max`, searched from the
contact separation, else from the smallest one). :meth:`HandFamily.row_fields`
gives a row's ``d_tip`` and ``D`` (:class:`~cageplan.rows.QueryRow` fields).

For a torus the paper's references are reported beside the verdicts:
``condition_rigid`` (eq. 3), ``condition_soft`` (eq. 4) and
``object_inside`` (:func:`cageplan.analytic.hand.torus_conditions`).
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from ..analytic.hand import HandKinematics, torus_conditions
from ..bisection import bisect_transition, step_until_fails
from ..errors import GeometryError
from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix
from ..scene import Body, CageFamily, centred_object
from ..schema import _fmt
from .base import CageParams, build_error, static_bodies
from .contact import ObjectProbe
from .jaws import groups_soft_contact_max, world_bounds
from .margin import QUERY_MARGIN_KEYS, MarginSpec, measured_margin, parse_margin

log = logging.getLogger(__name__)

HAND_KEYS = ("fingers", "base_radius", "link_lengths", "link_width", "link_thickness", "soft_radius", "clearance")
HAND_KEYS += ("centre", "palm")
REQUIRED = ("fingers", "base_radius", "link_lengths", "link_width", "link_thickness")
PALM_KEYS = ("shape", "size", "thickness", "height")
PALM_SHAPES = ("cylinder", "box")
FINGERS = (2, 3)


@dataclass(frozen=True)
class HandParams(CageParams):
    """A hand entry, parsed (lengths in config units; ``None``: derived from the object when built).

    Attributes
    ----------
    fingers : int
        2 or 3.
    base_radius : float
    link_lengths : (3,) tuple of float
    link_width, link_thickness : float
    soft_radius : float or None
        ``> max(link_width, link_thickness) / 2``; ``None``: rigid links.
    clearance : float or None
    centre : (2,) tuple of float or None
    palm_shape : str
    palm_size, palm_thickness, palm_height : float or None
    margin : MarginSpec or None
        ``margin: {samples, seed, checks}``: sample the position margin (:mod:`cageplan.cages.margin`).
    """

    fingers: int = 2
    base_radius: float = 0.0
    link_lengths: tuple = (0.0, 0.0, 0.0)
    link_width: float = 0.0
    link_thickness: float = 0.0
    soft_radius: float | None = None
    clearance: float | None = None
    centre: tuple | None = None
    palm_shape: str = "cylinder"
    palm_size: float | None = None
    palm_thickness: float | None = None
    palm_height: float | None = None
    margin: MarginSpec | None = None


@dataclass(frozen=True)
class HandFamily(CageFamily):
    """The hand at separation ``s = d_tip`` (see the module docstring for the geometry).

    Attributes
    ----------
    kinematics : HandKinematics
    link_width, link_thickness : float
    soft_layer : float
        ``soft_radius - h`` (0: rigid).
    palm : Body or None
    """

    kinematics: HandKinematics | None = None
    link_width: float = 0.0
    link_thickness: float = 0.0
    soft_layer: float = 0.0
    palm: Body | None = None
    margin_spec: MarginSpec | None = None  #: ``margin:``: the position margin, measured when a summary asks
    margin_slack: object = None  #: the paper's gap slack at a separation, for the analytic margin (a torus)

    @functools.cached_property
    def measured(self) -> dict:
        """The position margin's references (:func:`cageplan.cages.margin.measured_margin`)."""
        return measured_margin(self)

    def distances(self, separation: float) -> tuple[float, float]:
        """``(d_tip, D)`` at a separation (:meth:`~cageplan.analytic.hand.HandKinematics.distances`)."""
        return self.kinematics.distances(separation)

    def row_fields(self, separation: float) -> dict:
        """What every query row of this cage carries besides its verdict: ``d_tip`` and ``D`` (:meth:`distances`).

        Returns
        -------
        fields : dict
            ``{"d_tip": float, "D": float}``, :class:`~cageplan.rows.QueryRow` fields.
        """
        d_tip, gap = self.distances(separation)
        return {"d_tip": d_tip, "D": gap}

    def separation_range(self) -> tuple:
        """``(low, high)`` fingertip distances the fingers can reach (:meth:`HandKinematics.separation_range`)."""
        return self.kinematics.separation_range()

    def links_at(self, separation: float) -> tuple:
        """The fingers' links at separation ``s`` (without the palm).

        Returns
        -------
        links : tuple of Body
            ``finger1_link1, finger1_link2, finger1_link3, finger2_link1, ...``:
            boxes ``link_width x link_thickness x length`` whose local z runs
            along the link (from the palm toward the tip) and local x across
            the finger's plane.
        """
        kin = self.kinematics
        points = kin.joints(kin.theta_of(separation))
        links = []
        for k in range(kin.fingers):
            out = kin.radial(k)
            across = np.array([-out[1], out[0], 0.0])
            for index in range(3):
                start, end = points[k, index], points[k, index + 1]
                along = (end - start) / kin.link_lengths[index]
                rotation = np.column_stack([across, np.cross(along, across), along])
                shape = Shape.primitive("box", extents=[self.link_width, self.link_thickness, kin.link_lengths[index]])
                pose = pose_matrix(0.5 * (start + end), rotation)
                links.append(Body(f"finger{k + 1}_link{index + 1}", shape, pose, soft_layer=self.soft_layer))
        return tuple(links)

    def effectors_at(self, separation: float) -> tuple:
        return self.links_at(separation) + ((self.palm,) if self.palm is not None else ())


class HandCageType:
    """``type: hand`` (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    name = "hand"
    keys = ("hand", "margin")
    required = ("hand",)

    def parse(self, problems, path, raw) -> HandParams | None:
        base = f"{path}.hand"
        if "hand" not in raw:
            return None  # the entry's missing required key is reported already
        spec = problems.mapping(base, raw["hand"], HAND_KEYS, required=REQUIRED)
        if spec is None:
            return None
        before = len(problems.items)
        fingers = spec.get("fingers")
        if "fingers" in spec and not (
            isinstance(fingers, int) and not isinstance(fingers, bool) and fingers in FINGERS
        ):
            problems.add(f"{base}.fingers", f"must be 2 or 3, got {_fmt(fingers)}")
        values = {}
        for key in ("base_radius", "link_width", "link_thickness", "soft_radius"):
            if key in spec:
                values[key] = problems.number(f"{base}.{key}", spec[key], positive=True)
        if "clearance" in spec:
            values["clearance"] = problems.number(f"{base}.clearance", spec["clearance"], nonnegative=True)
        lengths = None
        if "link_lengths" in spec:
            raw_lengths = spec["link_lengths"]
            ok = (
                isinstance(raw_lengths, (list, tuple))
                and len(raw_lengths) == 3
                and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0
                    for v in raw_lengths
                )
            )
            if ok:
                lengths = tuple(float(v) for v in raw_lengths)
            else:
                problems.add(
                    f"{base}.link_lengths",
                    f"must be a list of 3 numbers > 0 ([l1, l2, l3], palm to tip), got {_fmt(raw_lengths)}",
                )
        width, thickness, soft = values.get("link_width"), values.get("link_thickness"), values.get("soft_radius")
        if width is not None and thickness is not None and soft is not None:
            half = 0.5 * max(width, thickness)
            if soft <= half:
                problems.add(
                    f"{base}.soft_radius",
                    f"must be > max(link_width, link_thickness) / 2 ({_fmt(half)}): the soft part covers the "
                    f"rigid link, got {_fmt(soft)}",
                )
        centre = problems.vector(f"{base}.centre", spec["centre"], 2) if "centre" in spec else None
        palm = {}
        if "palm" in spec:
            palm = problems.mapping(f"{base}.palm", spec["palm"], PALM_KEYS) or {}
        shape = problems.choice(f"{base}.palm.shape", palm["shape"], PALM_SHAPES) if "shape" in palm else "cylinder"
        size = problems.number(f"{base}.palm.size", palm["size"], positive=True) if "size" in palm else None
        palm_thickness = (
            problems.number(f"{base}.palm.thickness", palm["thickness"], positive=True) if "thickness" in palm else None
        )
        height = problems.number(f"{base}.palm.height", palm["height"]) if "height" in palm else None
        margin = parse_margin(problems, f"{path}.margin", raw["margin"], QUERY_MARGIN_KEYS) if "margin" in raw else None
        if len(problems.items) > before or None in (fingers, lengths, width, thickness, values.get("base_radius")):
            return None
        return HandParams(
            path=path,
            fingers=int(fingers),
            base_radius=values["base_radius"],
            link_lengths=lengths,
            link_width=width,
            link_thickness=thickness,
            soft_radius=soft,
            clearance=values.get("clearance"),
            centre=None if centre is None else tuple(float(v) for v in centre),
            palm_shape=shape,
            palm_size=size,
            palm_thickness=palm_thickness,
            palm_height=height,
            margin=margin,
        )

    def build(self, params: HandParams, obj, object_pose, environment) -> HandFamily:
        base = f"{params.path}.hand"
        bounds = world_bounds(obj.shape, object_pose)
        half = 0.5 * max(params.link_width, params.link_thickness)
        gap = 2.0 * half if params.clearance is None else params.clearance
        centre = (
            params.centre
            if params.centre is not None
            else tuple(float(v) for v in 0.5 * (bounds[0, :2] + bounds[1, :2]))
        )
        z_palm = params.palm_height if params.palm_height is not None else float(bounds[1, 2]) + gap
        thickness = params.palm_thickness if params.palm_thickness is not None else 2.0 * half
        size = params.palm_size if params.palm_size is not None else 2.0 * params.base_radius + 4.0 * half
        if size < 2.0 * params.base_radius:
            raise build_error(
                f"{base}.palm.size",
                f"puts the finger bases (at base_radius = {params.base_radius:.6g} from the axis) off the palm; "
                f"expected a size >= 2 * base_radius = {2.0 * params.base_radius:.6g}, got {size:.6g}",
            )
        if params.palm_shape == "box":
            palm_shape = Shape.primitive("box", extents=[size, size, thickness])
        else:
            palm_shape = Shape.primitive("cylinder", radius=0.5 * size, height=thickness)
        palm = Body("palm", palm_shape, pose_matrix([centre[0], centre[1], z_palm + 0.5 * thickness]))
        try:
            kinematics = HandKinematics(
                fingers=params.fingers,
                base_radius=params.base_radius,
                link_lengths=params.link_lengths,
                z_palm=float(z_palm),
                centre=(float(centre[0]), float(centre[1])),
                soft_radius=params.soft_radius,
                half_size=half,
            )
        except GeometryError as error:
            raise build_error(base, str(error)) from None
        family = HandFamily(
            object=centred_object(obj.name, obj.shape, object_pose),
            environment=static_bodies(environment),
            kinematics=kinematics,
            link_width=params.link_width,
            link_thickness=params.link_thickness,
            soft_layer=0.0 if params.soft_radius is None else params.soft_radius - half,
            palm=palm,
        )
        probe = ObjectProbe(family.object)
        low, high = kinematics.separation_range()
        _check_open_hand(family, base, obj.name, high, probe, bounds)
        contact = _contact_separation(family, probe, low, high)
        family = replace(family, contact_separation=contact)
        if family.soft_layer > 0:
            start = low if contact is None else contact
            soft = groups_soft_contact_max(family, start, probe, "the fingers' soft parts", within=high)
            family = replace(family, soft_contact_max=soft)
        analytic = {}
        if obj.shape.kind == "torus":
            analytic = torus_conditions(
                kinematics,
                obj.shape.param("minor_radius"),
                obj.shape.param("major_radius"),
                np.asarray(object_pose, dtype=np.float64),
            )
        analytic = {**analytic, "separation_min": low, "separation_max": high}
        if params.margin is not None:
            slack = _torus_slack(obj, kinematics) if obj.shape.kind == "torus" else None
            family = replace(family, margin_spec=params.margin, margin_slack=slack)
        log.debug(
            "hand %s: palm at z=%.6g, separations %.6g to %.6g, contact at s=%s, %s",
            params.path,
            z_palm,
            low,
            high,
            contact,
            analytic,
        )
        return replace(family, analytic=analytic)


def _check_open_hand(family: HandFamily, base: str, name: str, high: float, probe: ObjectProbe, bounds) -> None:
    """Refuse a hand that overlaps the object when open, or whose straight fingers end above the object's middle."""
    hits = [body.name for body in family.effectors_at(high) if probe.overlaps(body)]
    if hits:
        key = f"{base}.palm.height" if hits == ["palm"] else base
        raise build_error(
            key,
            f"{', '.join(hits)} overlap{'s' if len(hits) == 1 else ''} object {name!r} at its start with the fingers "
            f"straight (s = d_tip = {high:.6g}); expected the open hand clear of the object (move the object, the "
            "hand's centre or palm.height, or change base_radius)",
        )
    kin = family.kinematics
    tip = kin.z_palm - sum(kin.link_lengths)
    middle = 0.5 * float(bounds[0, 2] + bounds[1, 2])
    if tip >= middle:
        raise build_error(
            f"{base}.link_lengths",
            f"the straight fingertips reach down to z = {tip:.6g}, not below the middle of object {name!r} "
            f"(z = {middle:.6g}), so the fingers cannot close around it; expected l1 + l2 + l3 > "
            f"{kin.z_palm - middle:.6g} (the palm's underside at z = {kin.z_palm:.6g}), "
            f"got {sum(kin.link_lengths):.6g}",
        )


def _contact_separation(family: HandFamily, probe: ObjectProbe, low: float, high: float) -> float | None:
    """Closing from open (``s = high``), the separation at which a rigid link first touches the object.

    Steps of a quarter of the links' half-size ``h`` in ``d_tip``, then bisection to ``1e-7`` of the object's
    radius; ``None`` when no link touches down to ``low``.
    """
    scale = family.object.shape.bounding_center_radius()[1]

    def clear(separation: float) -> bool:
        return not any(probe.overlaps(link) for link in family.links_at(separation))

    step = 0.25 * family.kinematics.half_size
    inward = step_until_fails(lambda s: clear(max(s, low)), high, -step, high - low + step)
    if inward is None:
        return None
    fails = max(inward.fails, low)
    return bisect_transition(clear, inward.holds, fails, 1e-7 * scale).holds


def _torus_slack(obj, kinematics: HandKinematics):
    """How far eqs. (3) and (4) let their gaps grow at a separation: ``d_tip <= 2r`` and ``D < 2r``.

    Moving each finger by ``e`` changes every distance between tips (and between soft parts) by at most ``2 e``
    (:func:`cageplan.cages.margin.analytic_margin`).
    """
    return functools.partial(torus_slack, kinematics, 2.0 * obj.shape.param("minor_radius"))


def torus_slack(kinematics: HandKinematics, diameter: float, separation: float) -> float:
    """The smallest slack of eqs. (3) and, with soft parts, (4) at ``separation`` (see :func:`_torus_slack`)."""
    d_tip, gap = kinematics.distances(separation)
    return diameter - (d_tip if kinematics.soft_radius is None else max(d_tip, gap))
