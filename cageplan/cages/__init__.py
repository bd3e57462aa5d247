"""Cage types: parse a config entry into parameters, build parameters into a family ``s -> Scene``.

Every registry entry is a :class:`~cageplan.cages.base.CageType`: its
``parse`` validates an entry without geometry, and its ``build`` is pure
geometry from the parsed parameters. :func:`build_cage` is the same pair
from Python, with keyword arguments.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import ConfigError
from .base import CageParams, CageType, build_error
from .custom import CustomCageType, SoftCageType
from .four_pin import FourPinCageType
from .hand import HandCageType
from .jaws import JawsCageType
from .pairs import PairCageType
from .ring import RingCageType
from .robots import RobotsCageType

__all__ = ["CAGE_TYPES", "CageParams", "CageType", "build_cage", "build_error"]

#: ``type:`` name -> its CageType
CAGE_TYPES: dict[str, CageType] = {
    entry.name: entry
    for entry in (
        CustomCageType(),
        SoftCageType(),
        RingCageType(),
        PairCageType("vertex-vertex"),
        PairCageType("vertex-face"),
        PairCageType("edge-edge"),
        FourPinCageType(),
        RobotsCageType(),
        JawsCageType(),
        HandCageType(),
    )
}


def build_cage(type: str, object, *, object_pose=None, environment=(), base_dir=None, name: str = "object", **keys):
    """Build one cage family from Python, with the config entry's keys as keyword arguments.

    Parameters
    ----------
    type : str
        A ``type:`` of :data:`CAGE_TYPES`.
    object : Shape
        The object in its own frame.
    object_pose : (4, 4) float, optional
        Its pose in the world (default: identity).
    environment : sequence of BodySpec
        Static bodies.
    base_dir : path-like, optional
        Where relative file names (effector and gripper files, images) are
        resolved (default: the current folder).
    name : str
        The object's name in the scene.
    **keys
        The entry's own keys, e.g. ``effectors=["effectors/cup.yaml", ...]``
        for a pair cage, or ``gripper_file=...`` for ``four-pin``.

    Returns
    -------
    family : CageFamily
        ``family.scene(s)`` is the Scene at separation ``s``.

    Raises
    ------
    ConfigError
        An unknown type or bad keys (all of them listed), or a geometric fact
        that makes the cage impossible (no such element pair, no hole).
    GeometryError
        An unusable object or effector shape.
    """
    from ..schema import ObjectSpec, Problems

    if type not in CAGE_TYPES:
        raise ConfigError([f"type: must be one of {', '.join(CAGE_TYPES)}, got {type!r}"], source="build_cage")
    cage_type = CAGE_TYPES[type]
    problems = Problems(Path(base_dir if base_dir is not None else Path.cwd()).resolve())
    problems.mapping(type, keys, cage_type.keys, required=cage_type.required)
    params = cage_type.parse(problems, type, keys)
    if problems.items or params is None:
        raise ConfigError(problems.items or [f"{type}: the keys give no cage"], source="build_cage")
    pose = np.eye(4) if object_pose is None else np.array(object_pose, dtype=np.float64)
    if pose.shape != (4, 4):
        raise ConfigError([f"object_pose: must be a (4, 4) matrix, got shape {pose.shape}"], source="build_cage")
    return cage_type.build(params, ObjectSpec(name=name, source_shape=object), pose, tuple(environment))
