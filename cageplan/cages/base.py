"""What every cage type provides: parse a config entry, then build a family from the parsed parameters.

Parsing reads and validates (key paths, numbers, effector and gripper files)
and computes no geometry. Building is pure geometry from the parameters: it
finds hull element pairs, through-holes, contacts with FCL and the analytic
references, and returns a :class:`~cageplan.scene.CageFamily` or raises
:class:`~cageplan.errors.ConfigError` (a geometric fact about this object
that makes the entry unusable, with the entry's key path) or
:class:`~cageplan.errors.GeometryError`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from ..errors import ConfigError
from ..scene import Body, CageFamily
from ..schema import ObjectSpec, Problems


@dataclass(frozen=True)
class CageParams:
    """Base of every cage type's parsed parameters.

    Attributes
    ----------
    path : str
        The entry's key path (``cages[2]``), which build errors name.
    """

    path: str


@runtime_checkable
class CageType(Protocol):
    """A registry entry: one ``type:`` of cage.

    Attributes
    ----------
    name : str
        The ``type:`` value.
    keys : tuple of str
        Config keys of this type beyond the common ones.
    required : tuple of str
        Those of ``keys`` that must be given.
    """

    name: str
    keys: tuple
    required: tuple

    def parse(self, problems: Problems, path: str, raw: dict) -> CageParams | None:
        """Validate the entry's own keys; ``None`` when ``problems`` got an entry."""
        ...

    def build(self, params: CageParams, obj: ObjectSpec, object_pose: np.ndarray, environment: tuple) -> CageFamily:
        """The family ``s -> Scene`` of this entry for this object at ``object_pose`` (4, 4) float."""
        ...


def build_error(path: str, message: str) -> ConfigError:
    """A build-time fact that makes a config entry unusable, named by its key path."""
    return ConfigError([f"{path}: {message}"])


def static_bodies(environment) -> tuple:
    """The environment's BodySpecs as the family's static Bodies."""
    return tuple(Body(b.name, b.shape, b.pose) for b in environment)
