"""Caging-based grasping with rigid and soft parts.

A hand whose fingers carry soft layers (sponge, silicone pads) grasps the way
Maeda et al. describe. The rigid parts *cage* the object, and the soft parts,
squeezed against it, take up the clearance that the cage leaves. Positions
alone then give a grasp, with no force control. cageplan checks the two
conditions apart:

- **caged by the rigid parts**: the escape queries see only the rigid cores
  (``Body.shape``). A soft layer gives way, so a cage must not rely on it.
- **held by the soft parts**: wherever the object goes inside its cage, some
  soft layer presses on it, so it cannot sit loose. A layer of thickness
  ``t`` around a core at distance ``d`` from the object is compressed by
  ``t - d``. That is exact: the layer is the set of points within ``t`` of
  the core, so it meets the object iff ``d < t``.

Two figures come out of the second condition:

- ``soft_contact_max``: the largest separation at which every layer presses
  on the object at its start pose (exact geometry, by bisection);
- per caged separation, :func:`soft_hold`: poses sampled in the object's
  caged component by a seeded tree grown from the start, and how many of
  them no soft layer touches (``loose``). Like "no escape found", a hold is
  evidence from samples, not a proof.

A separation is a caging-based grasp when the rigid parts cage the object and
no sampled pose is loose. The summary reports the largest such separation as
``grasp_max``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from .bisection import bisect_transition, step_until_fails
from .scene import Scene

log = logging.getLogger(__name__)

#: Bisection tolerance of ``soft_contact_max``, in object radii.
CONTACT_TOLERANCE = 1e-7
#: Farthest the search for the loss of soft contact looks, in object radii beyond the start.
SEARCH_SPAN = 100.0
#: Poses sampled in the caged component, start included.
HOLD_SAMPLES = 200
#: Extension attempts allowed per sample before the tree stops growing (a tight cage rejects most).
HOLD_ATTEMPTS_PER_SAMPLE = 20
#: Longest tree edge, in planning resolutions.
HOLD_STEP = 4.0


@dataclass(frozen=True)
class SoftHold:
    """Whether the soft layers hold the object anywhere in its caged component.

    Attributes
    ----------
    samples : int
        Poses sampled in the component (the start included).
    loose : int
        Sampled poses that no soft layer touches.
    loose_pose : (7,) float
        The first loose pose (empty when none).
    """

    samples: int
    loose: int
    loose_pose: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    @property
    def held(self) -> bool:
        return self.samples > 0 and self.loose == 0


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
    from .geometry.transforms import matrix_to_quat

    pose = scene.object.pose
    position, quat = pose[:3, 3], matrix_to_quat(pose[:3, :3])
    return {name: float(t - max(0.0, world.clearance(position, quat))) for name, world, t in _soft_worlds(scene)}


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

    return contact_limit(pressed, start, scale, "soft layers")


def contact_limit(pressed, start: float, scale: float, what: str) -> float | None:
    """The largest separation from ``start`` at which ``pressed`` still holds (contact is lost once as s grows).

    Doubling steps from ``start`` bracket the loss, bisection narrows it to ``CONTACT_TOLERANCE * scale``.

    Parameters
    ----------
    pressed : callable float -> bool
    start : float
    scale : float
        The object's radius.
    what : str
        What presses, for the warnings ("soft layers", "the jaws' soft parts").

    Returns
    -------
    limit : float or None
        ``None`` when nothing presses at ``start``, or contact is never lost within ``SEARCH_SPAN`` radii.
    """
    if not pressed(start):
        log.warning("%s do not all touch the object at separation %.6g: no caging-based grasp", what, start)
        return None
    bracket = step_until_fails(pressed, start, scale / 8.0, SEARCH_SPAN * scale, growth=2.0)
    if bracket is None:
        log.warning("%s never leave the object as the effectors open; soft_contact_max undefined", what)
        return None
    return bisect_transition(pressed, bracket.holds, bracket.fails, CONTACT_TOLERANCE * scale).holds


def has_soft_parts(scene: Scene) -> bool:
    return any(body.soft_layer > 0 for body in scene.effectors)


def soft_hold(scene: Scene, settings, seed: int, samples: int = HOLD_SAMPLES) -> SoftHold:
    """Sample the object's caged component and count the poses no soft layer touches.

    The component is sampled by a tree grown from the start pose against the
    rigid parts only, at the query's planning margin and resolution: random
    targets within one object radius ``L`` of the start, in any orientation
    (in a planar cage: in the plane, turned about the vertical),
    reached in steps of at most ``HOLD_STEP`` resolutions (the metric is
    translation plus ``L`` times the rotation angle). Each tree pose is then
    tested against every soft layer.

    Parameters
    ----------
    scene : Scene
    settings : QuerySettings
        Tolerances and resolution, as for the escape query.
    seed : int
    samples : int

    Returns
    -------
    hold : SoftHold
    """
    from .certify import interpolate
    from .geometry.transforms import axis_angle_matrix, matrix_to_quat, quat_to_matrix, random_quaternions
    from .query import Space, check_start, resolve_tolerances
    from .world import CollisionWorld

    tolerances = resolve_tolerances(scene, settings)
    world = CollisionWorld(scene, contact=tolerances["contact_tolerance"], margin=tolerances["margin"])
    start = check_start(world, scene.object.name)
    if not start.ok:
        return SoftHold(0, 0)
    scale, step = scene.object_radius, HOLD_STEP * tolerances["resolution"]
    rng = np.random.default_rng(seed)
    planar = settings.space is Space.PLANAR
    start_rotation = quat_to_matrix(start.quat)
    nodes = np.zeros((samples, 7))
    nodes[0] = np.concatenate([start.position, start.quat])
    count = 1
    for _ in range(samples * HOLD_ATTEMPTS_PER_SAMPLE):
        if count >= samples:
            break
        if planar:  # x, y within L of the start, any yaw about the vertical: the plane the object moves in
            offset = np.append(rng.normal(size=2), 0.0)
            offset *= scale * np.sqrt(rng.random()) / np.linalg.norm(offset)
            turn = axis_angle_matrix(np.array([0.0, 0.0, 1.0]), rng.uniform(-np.pi, np.pi))
            target = np.concatenate([nodes[0, :3] + offset, matrix_to_quat(turn @ start_rotation)])
        else:
            offset = rng.normal(size=3)
            offset *= scale * rng.random() ** (1.0 / 3.0) / np.linalg.norm(offset)
            target = np.concatenate([nodes[0, :3] + offset, random_quaternions(rng, 1)[0]])
        tree = nodes[:count]
        turns = 2.0 * np.arccos(np.minimum(1.0, np.abs(tree[:, 3:] @ target[3:])))
        gaps = np.linalg.norm(tree[:, :3] - target[:3], axis=1) + scale * turns
        nearest = int(np.argmin(gaps))
        fraction = min(1.0, step / max(float(gaps[nearest]), 1e-12))
        new = interpolate(tree[nearest], target, fraction)
        checks = max(1, int(np.ceil(fraction * gaps[nearest] / tolerances["resolution"])))
        if all(world.is_free(*_split(interpolate(tree[nearest], new, k / checks))) for k in range(1, checks + 1)):
            nodes[count] = new
            count += 1
    nodes = nodes[:count]
    soft_worlds = _soft_worlds(scene)
    loose = [n for n in nodes if all(w.clearance(*_split(n)) >= t for _, w, t in soft_worlds)]
    return SoftHold(len(nodes), len(loose), loose[0] if loose else np.zeros(0))


def _split(state):
    return state[:3], state[3:]


def _soft_worlds(scene: Scene) -> list:
    """(name, world of the object and that rigid core alone, layer thickness) for each soft effector.

    A world's clearance is the distance from the object to the core: 0 when they touch or overlap.
    """
    from .world import CollisionWorld

    return [
        (body.name, CollisionWorld(Scene(scene.object, (body,), ()), contact=0.0), body.soft_layer)
        for body in scene.effectors
        if body.soft_layer > 0
    ]
