"""What the effectors' searches ask of the object at its start: distances to links, and soft compressions.

A jaw's or a hand's finger's links form a *group*: the links whose names share
the part before the first ``_`` (``jaw1_post`` and ``jaw1_upper`` are ``jaw1``,
``finger2_link3`` is ``finger2``). The contact searches of :mod:`.jaws` and
:mod:`.hand` and the position margin (:mod:`.margin`) take groups together.
"""

from __future__ import annotations

import math

from ..scene import Body


def group_of(name: str) -> str:
    """The group of a link: its name up to the first ``_``."""
    return name.split("_", 1)[0]


class ObjectProbe:
    """The object's FCL geometry at its start pose, built once, tested against one rigid link at a time.

    The cage's searches (the first touch, the loss of soft contact) test
    hundreds of separations; building a :class:`~cageplan.world.CollisionWorld`
    for each would rebuild a mesh object's BVH every time.

    Parameters
    ----------
    body : Body
        The object at its start.
    """

    def __init__(self, body: Body):
        import fcl

        from ..world import fcl_geometries, fcl_transform

        self._fcl, self._geometries, self._transform = fcl, fcl_geometries, fcl_transform
        transform = fcl_transform(body.pose)
        self._objects = [fcl.CollisionObject(g, transform) for g in fcl_geometries(body.shape)]
        self._request = fcl.DistanceRequest(enable_signed_distance=False)
        self._cache: dict = {}

    def _link(self, body: Body) -> list:
        key = id(body.shape)
        if key not in self._cache:
            self._cache[key] = (body.shape, self._geometries(body.shape))  # the shape is held: its id stays unique
        transform = self._transform(body.pose)
        return [self._fcl.CollisionObject(g, transform) for g in self._cache[key][1]]

    def overlaps(self, body: Body) -> bool:
        """Whether the body's rigid shape overlaps the object (touching counts)."""
        fcl = self._fcl
        return any(
            fcl.collide(o, link, fcl.CollisionRequest(), fcl.CollisionResult())
            for link in self._link(body)
            for o in self._objects
        )

    def distance(self, body: Body) -> float:
        """Distance from the body's rigid shape to the object (0 when they touch or overlap)."""
        fcl = self._fcl
        gaps = [
            fcl.distance(o, link, self._request, fcl.DistanceResult())
            for link in self._link(body)
            for o in self._objects
        ]
        return float(max(0.0, min(gaps)))


def group_compressions(links, probe: ObjectProbe) -> dict:
    """Each group's largest soft compression by the object at its start, a group being the links of one jaw or finger.

    A soft layer of thickness ``t`` around a core at distance ``d`` from the
    object is compressed by ``t - d`` (:mod:`cageplan.soft`); a jaw (or a
    hand's finger) presses on the object when any of its links does. A
    link's group is its name up to the first ``_``: ``jaw1_post`` and
    ``jaw1_upper`` are ``jaw1``, ``finger2_link3`` is ``finger2``.

    Parameters
    ----------
    links : sequence of Body
        With soft layers.
    probe : ObjectProbe

    Returns
    -------
    compressions : dict str -> float
        Group -> the largest ``t - d`` over its links (positive: it presses).
    """
    groups: dict[str, float] = {}
    for link in links:
        group = group_of(link.name)
        groups[group] = max(groups.get(group, -math.inf), link.soft_layer - probe.distance(link))
    return groups
