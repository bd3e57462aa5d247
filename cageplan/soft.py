"""Caging-based grasping with rigid and soft parts.

A hand whose fingers carry soft layers (sponge, silicone pads) grasps the way
Maeda et al. describe. The rigid parts *cage* the object, and the soft parts,
squeezed against it, take up the clearance that the cage leaves. Positions
alone then give a grasp, with no force control. cageplan checks the two
conditions apart:

- **caged by the rigid parts**: the escape queries see only the rigid cores
  (``Body.shape``). A soft layer gives way, so a cage must not rely on it.
- **held by the soft parts**: every soft layer is compressed by the object at
  its start pose. A layer of thickness ``t`` around a core at distance ``d``
  from the object is compressed by ``t - d``. That is exact: the layer is the
  set of points within ``t`` of the core, so it meets the object iff ``d < t``.

A separation is a caging-based grasp when both hold. Along a sweep this is
every caged separation up to ``soft_contact_max``, the largest separation at
which every layer still presses on the object. The summary reports it as
``grasp_max``.
"""

from __future__ import annotations

import logging

from .scene import Body, Scene

log = logging.getLogger(__name__)

#: Bisection tolerance of ``soft_contact_max``, in object radii.
CONTACT_TOLERANCE = 1e-7
#: Farthest the search for the loss of soft contact looks, in object radii beyond the start.
SEARCH_SPAN = 100.0


def soft_compressions(scene: Scene) -> dict[str, float]:
    """Compression of each soft layer by the object at its start pose.

    Parameters
    ----------
    scene : Scene

    Returns
    -------
    compressions : dict str -> float
        ``t - d`` for every effector with a soft layer ``t > 0``: positive when
        the layer presses on the object, ``<= 0`` when it does not reach it.
    """
    return {
        body.name: float(body.soft_layer - _distance(scene.object, body))
        for body in scene.effectors
        if body.soft_layer > 0
    }


def soft_contact_max(family, start: float = 0.0) -> float | None:
    """Largest separation at which every soft layer presses on the object.

    Contact is assumed to be lost once as the effectors open (they move away
    from the object). The crossing is found by doubling a step from ``start``,
    then by bisection.

    Parameters
    ----------
    family : CageFamily
        With ``family.scene(s)``.
    start : float
        Separation to search from (the contact separation, or 0).

    Returns
    -------
    soft_contact_max : float or None
        ``None`` when a layer does not touch the object even at ``start``, or
        when contact is never lost within ``SEARCH_SPAN`` object radii.
    """
    scale = family.object.shape.bounding_center_radius()[1]

    def pressed(separation: float) -> bool:
        compressions = soft_compressions(family.scene(separation))
        return bool(compressions) and min(compressions.values()) > 0.0

    if not pressed(start):
        log.warning("soft layers do not all touch the object at separation %.6g: no caging-based grasp", start)
        return None
    low, step = start, scale / 8.0
    high = low + step
    while pressed(high):
        low, step = high, 2.0 * step
        high = low + step
        if high - start > SEARCH_SPAN * scale:
            log.warning("soft layers never leave the object as the effectors open; soft_contact_max undefined")
            return None
    while high - low > CONTACT_TOLERANCE * scale:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if pressed(middle) else (low, middle)
    return float(low)


def _distance(obj: Body, core: Body) -> float:
    """Distance between the object at its start pose and a rigid core (0 when they touch or overlap)."""
    from .geometry.transforms import matrix_to_quat
    from .world import CollisionWorld

    world = CollisionWorld(Scene(obj, (core,), ()), contact=0.0)
    return max(0.0, world.clearance(obj.pose[:3, 3], matrix_to_quat(obj.pose[:3, :3])))
