"""Cage builders: pure geometry from a config entry to a family ``s -> Scene``.

Each builder module exposes ``keys`` (its extra config keys), ``required``
and ``build(problems, path, raw, obj, object_pose, environment)``.
"""

from . import custom, ring

#: type name -> builder module
CAGE_TYPES = {
    "custom": custom,
    "ring": ring,
}
