r"""Caging-based grasping of a sphere by the multi-jaw parallel grippers with rigid and soft parts.

Maeda et al. build a two-jaw gripper (a palm with a pair of inverted-F jaws)
and a four-jaw gripper (the same plus a pair of cylindrical jaws on the
perpendicular axis), every jaw made of cylindrical rigid links covered by
cylindrical soft parts. For a sphere of radius ``R`` they give

- eq. (5), the rigid parts cage the sphere: ``max{A, d_tip} < 2R``, with the
  sphere's centre inside the prism formed by the rigid parts;
- eq. (6), the soft parts hold it: ``min{d_soft_x, d_soft_y, d_soft_z} < 2R``.

The gripper (:mod:`cageplan.cages.jaws` builds it) has a vertical axis at
``centre``. The inverted-F jaws close along x: jaw ``k`` has a vertical post
at ``x = ±s/2`` (axis to axis, ``s`` is the separation) and two horizontal
fingers along x, pointing inward from the post's axis over ``finger_length``
``f``, their axes at the heights ``z_lower`` and ``z_upper``. The cylindrical
jaws (four-jaw) are vertical posts at ``y = ±ρ s/2`` (``ρ``: the opening
ratio). Every link is a cylinder of radius ``r`` with a soft layer up to
``r_s``.

Reading of A, d_tip and d_soft. The paper's figure defining them is not
available here, so they are read off the structure of the formulas and this
geometry (the reading is ours, not the paper's text):

- ``d_tip`` is the gap between opposing finger tips, flat end to flat end:
  ``d_tip = s - 2f`` (the same for the upper and the lower pair). The sphere
  must not drop out between the lower tips, nor rise between the upper ones.
- ``A`` is the largest opening of the cage's side walls. The walls' rigid
  parts are the vertical posts; the widest gap between them is between an
  inverted-F post and a neighbouring cylindrical post, surface to surface:
  ``A = ½ s √(1 + ρ²) - 2r``. (The other openings, e.g. between a lower finger
  and the end of a cylindrical post, ``ρ s/2 - 2r``, are narrower.) The
  two-jaw gripper has no wall across y, so ``A = ∞`` and eq. (5) never holds
  for a sphere: it slides out along y (the two-jaw gripper cages objects with
  a neck through its jaws' windows, not spheres).
- ``max{A, d_tip} < 2R`` then says that no opening of the cage is as wide as
  the sphere. The sphere passes between two parallel cylinders exactly when
  their gap is at least ``2R``, so the ``A`` term is tight; the ``d_tip`` term
  ignores that the tip gap is bounded across y only by the cylindrical posts,
  so a sphere can slip past thin tips slightly before ``d_tip`` reaches ``2R``.
- The prism formed by the rigid parts is the rhombus of the four posts' axes,
  ``|x|/(s/2) + |y|/(ρ s/2) < 1`` about the gripper axis, between the lower
  and the upper fingers' axes, ``z_lower < z < z_upper`` (open; flat, hence
  empty, for the two-jaw gripper).
- ``d_soft_x = s - 2 r_s`` and ``d_soft_y = ρ s - 2 r_s`` are the gaps between
  the soft parts of opposing posts, along x and y through the gripper axis;
  ``d_soft_z`` is the gap between the soft parts of the upper and the lower
  fingers along the gripper axis itself. A finger's soft layer (within
  ``t = r_s - r`` of its core) meets the axis only while its tip is less than
  ``t`` from it, ``δ = s/2 - f < t``; the layer then reaches
  ``r + √(t² - δ²)`` from the finger's axis height (``r_s`` once ``δ <= 0``),
  so ``d_soft_z = (z_upper - z_lower) - 2 (r + √(t² - max(δ, 0)²))``, and
  ``∞`` for ``δ >= t``. Eq. (6) asks that along at least one axis the sphere,
  centred, is squeezed by the soft parts.

Every gap grows with ``s``, so each condition holds on ``[0, s*)``:
:func:`rigid_condition_max` and :func:`soft_condition_max` give ``s*`` in
closed form (the ``condition_rigid`` and ``condition_soft`` of the cage's
analytic references).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

from ..errors import GeometryError

log = logging.getLogger(__name__)


def _positive(func: str, name: str, value) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise GeometryError(f"{func}: {name} must be a number > 0, got {value!r}") from None
    if not (math.isfinite(number) and number > 0):
        raise GeometryError(f"{func}: {name} must be a number > 0, got {number:g}")
    return number


@dataclass(frozen=True)
class JawGripper:
    """The dimensions of a multi-jaw gripper that eqs. (5) and (6) need.

    Attributes
    ----------
    count : int
        2 (a pair of inverted-F jaws) or 4 (plus a pair of cylindrical jaws).
    link_radius : float
        ``r``, radius of every rigid link, > 0.
    finger_length : float
        ``f``, from a post's axis to the finger's tip, > 0.
    z_lower, z_upper : float
        Heights of the lower and the upper fingers' axes, ``z_lower < z_upper``.
    soft_radius : float or None
        ``r_s > r``, outer radius of the soft parts (``None``: rigid jaws).
    opening_ratio : float
        ``ρ``: the cylindrical jaws' axes are ``ρ s`` apart.
    centre : (2,) float
        The gripper axis ``(x, y)``.
    """

    count: int
    link_radius: float
    finger_length: float
    z_lower: float
    z_upper: float
    soft_radius: float | None = None
    opening_ratio: float = 1.0
    centre: tuple = (0.0, 0.0)

    def __post_init__(self):
        if self.count not in (2, 4):
            raise GeometryError(f"JawGripper: count must be 2 or 4, got {self.count!r}")
        for name in ("link_radius", "finger_length", "opening_ratio"):
            object.__setattr__(self, name, _positive("JawGripper", name, getattr(self, name)))
        if not self.z_lower < self.z_upper:
            raise GeometryError(
                f"JawGripper: z_lower must be < z_upper, got z_lower={self.z_lower:g} and z_upper={self.z_upper:g}"
            )
        if self.soft_radius is not None and not self.soft_radius > self.link_radius:
            raise GeometryError(
                f"JawGripper: soft_radius must be > link_radius ({self.link_radius:g}), got {self.soft_radius:g}"
            )

    @property
    def spacing(self) -> float:
        """Vertical distance between the upper and the lower fingers' axes."""
        return self.z_upper - self.z_lower


def corner_gap(gripper: JawGripper, separation: float) -> float:
    """``A``: the gap between an inverted-F post and a neighbouring cylindrical post, surface to surface.

    Parameters
    ----------
    gripper : JawGripper
    separation : float
        ``s``, the distance between the inverted-F posts' axes.

    Returns
    -------
    float
        ``½ s √(1 + ρ²) - 2r``; ``inf`` for the two-jaw gripper (no wall across y).
    """
    if gripper.count == 2:
        return math.inf
    return 0.5 * separation * math.hypot(1.0, gripper.opening_ratio) - 2.0 * gripper.link_radius


def tip_gap(gripper: JawGripper, separation: float) -> float:
    """``d_tip = s - 2f``: the gap between opposing finger tips (negative: the fingers overlap)."""
    return separation - 2.0 * gripper.finger_length


def soft_gaps(gripper: JawGripper, separation: float) -> tuple[float, float, float]:
    """``(d_soft_x, d_soft_y, d_soft_z)``: gaps between soft parts along x, y and the gripper axis.

    Parameters
    ----------
    gripper : JawGripper
        With a ``soft_radius``.
    separation : float

    Returns
    -------
    gaps : (3,) tuple of float
        ``inf`` where no soft part lies on that line (y for two jaws; z while
        the fingers' soft layers do not reach the axis).
    """
    if gripper.soft_radius is None:
        raise GeometryError("soft_gaps: the gripper has no soft parts (soft_radius is None)")
    r, rs = gripper.link_radius, gripper.soft_radius
    layer = rs - r
    along_x = separation - 2.0 * rs
    along_y = math.inf if gripper.count == 2 else gripper.opening_ratio * separation - 2.0 * rs
    reach = 0.5 * separation - gripper.finger_length  # the tips' distance from the axis
    if reach >= layer:
        along_z = math.inf
    else:
        along_z = gripper.spacing - 2.0 * (r + math.sqrt(layer * layer - max(reach, 0.0) ** 2))
    return along_x, along_y, along_z


def rigid_condition(gripper: JawGripper, radius: float, separation: float) -> bool:
    """Eq. (5), strict: ``max{A, d_tip} < 2R`` (the centre-in-prism half is :func:`sphere_inside`)."""
    diameter = 2.0 * _positive("rigid_condition", "radius", radius)
    return max(corner_gap(gripper, separation), tip_gap(gripper, separation)) < diameter


def soft_condition(gripper: JawGripper, radius: float, separation: float) -> bool:
    """Eq. (6), strict: ``min{d_soft_x, d_soft_y, d_soft_z} < 2R``."""
    diameter = 2.0 * _positive("soft_condition", "radius", radius)
    return min(soft_gaps(gripper, separation)) < diameter


def rigid_condition_max(gripper: JawGripper, radius: float) -> float | None:
    """Supremum of the separations at which eq. (5) holds.

    ``A < 2R`` for ``s < 2 (2R + 2r) / √(1 + ρ²)`` and ``d_tip < 2R`` for
    ``s < 2R + 2f``; eq. (5) holds below the smaller and fails at it.

    Parameters
    ----------
    gripper : JawGripper
    radius : float
        ``R``, the sphere's radius, > 0.

    Returns
    -------
    float or None
        ``None`` for the two-jaw gripper, where eq. (5) never holds.
    """
    R = _positive("rigid_condition_max", "radius", radius)
    if gripper.count == 2:
        return None
    walls = 2.0 * (2.0 * R + 2.0 * gripper.link_radius) / math.hypot(1.0, gripper.opening_ratio)
    tips = 2.0 * R + 2.0 * gripper.finger_length
    return min(walls, tips)


def soft_condition_max(gripper: JawGripper, radius: float) -> float | None:
    """Supremum of the separations at which eq. (6) holds.

    Eq. (6) holds while any one gap is below ``2R``: ``d_soft_x`` for
    ``s < 2R + 2 r_s``, ``d_soft_y`` for ``s < (2R + 2 r_s) / ρ`` (four jaws),
    and ``d_soft_z`` for ``s < 2 (f + √(t² - q₊²))`` when
    ``q = ½ (z_upper - z_lower) - r - R < t`` (the fingers' soft layers
    squeeze the sphere from above and below while their tips are near enough
    to the axis). The supremum is the largest of the three.

    Parameters
    ----------
    gripper : JawGripper
        With a ``soft_radius``.
    radius : float
        ``R``, > 0.

    Returns
    -------
    float or None
        ``None`` without soft parts.
    """
    R = _positive("soft_condition_max", "radius", radius)
    if gripper.soft_radius is None:
        return None
    r, rs, f = gripper.link_radius, gripper.soft_radius, gripper.finger_length
    layer = rs - r
    bounds = [2.0 * R + 2.0 * rs]
    if gripper.count == 4:
        bounds.append((2.0 * R + 2.0 * rs) / gripper.opening_ratio)
    excess = 0.5 * gripper.spacing - r - R
    if excess < layer:
        bounds.append(2.0 * (f + math.sqrt(layer * layer - max(excess, 0.0) ** 2)))
    return max(bounds)


def sphere_inside(gripper: JawGripper, separation: float, centre) -> bool:
    """Whether a point lies strictly inside the prism formed by the rigid parts at a separation.

    Parameters
    ----------
    gripper : JawGripper
    separation : float
    centre : (3,) float
        The sphere's centre, world frame.

    Returns
    -------
    bool
        ``|x'|/(s/2) + |y'|/(ρ s/2) < 1`` about the gripper axis and
        ``z_lower < z < z_upper``; always False for the two-jaw gripper (a flat prism).
    """
    x, y, z = (float(v) for v in centre)
    if gripper.count == 2 or separation <= 0:
        return False
    dx, dy = abs(x - gripper.centre[0]), abs(y - gripper.centre[1])
    half = 0.5 * separation
    return dx / half + dy / (gripper.opening_ratio * half) < 1.0 and gripper.z_lower < z < gripper.z_upper


def sphere_conditions(gripper: JawGripper, radius: float, centre) -> dict:
    """The analytic references of a sphere in the gripper, for the cage's ``analytic`` dict.

    Parameters
    ----------
    gripper : JawGripper
    radius : float
        ``R``, > 0.
    centre : (3,) float
        The sphere's centre at its start, world frame.

    Returns
    -------
    references : dict
        ``condition_rigid`` (:func:`rigid_condition_max`, absent for two
        jaws), ``condition_soft`` (:func:`soft_condition_max`, absent without
        soft parts) and ``object_inside``: whether the centre lies in the
        prism at ``condition_rigid`` (the prism grows with ``s``, so the centre
        is then inside on an interval of separations just below it, where both
        halves of eq. (5) hold; False for two jaws).
    """
    references = {}
    rigid = rigid_condition_max(gripper, radius)
    if rigid is not None:
        references["condition_rigid"] = rigid
    soft = soft_condition_max(gripper, radius)
    if soft is not None:
        references["condition_soft"] = soft
    references["object_inside"] = bool(rigid is not None and sphere_inside(gripper, rigid, centre))
    log.debug("sphere R=%.6g in a %d-jaw gripper: %s", radius, gripper.count, references)
    return references
