"""Cage builders: pure geometry from a config entry to a family ``s -> Scene``.

Each builder module exposes ``keys`` (its extra config keys), ``required``
and ``build(problems, path, raw, obj, object_pose, environment)``.
"""

from . import custom, four_pin, ring
from .custom import SoftCageType
from .pairs import PairCageType

#: type name -> builder module
CAGE_TYPES = {
    "custom": custom,
    "soft": SoftCageType(),
    "ring": ring,
    "vertex-vertex": PairCageType("vertex-vertex"),
    "vertex-face": PairCageType("vertex-face"),
    "edge-edge": PairCageType("edge-edge"),
    "four-pin": four_pin,
}
