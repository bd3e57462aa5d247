"""Effector definition files (``effectors/*.yaml``).

An effector file gives either a parametric curved effector, built in its
contact frame (see :mod:`cageplan.geometry.effector_shapes`)::

    name: torus-ring-46
    kind: torus_ring
    params: {inner_radius: 0.046, tube_radius: 0.01}

or a plain shape (primitive or mesh, relative to the file)::

    name: ring-finger
    shape: {primitive: {type: cylinder, radius: 0.004, height: 0.12}}
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import ConfigError
from .geometry.effector_shapes import EFFECTOR_KINDS, effector_shape
from .geometry.shapes import Shape
from .schema import Problems, parse_shape, read_yaml

EFFECTOR_KEYS = ("name", "description", "shape", "kind", "params")


@dataclass(frozen=True)
class EffectorSpec:
    """A named effector.

    Attributes
    ----------
    name : str
    shape : Shape
    path : Path
    kind : str
        A key of :data:`~cageplan.geometry.effector_shapes.EFFECTOR_KINDS`, or ``"shape"``.
    params : dict
    offset : (4, 4) float
        Pose of the shape in the effector's contact frame.
    """

    name: str
    shape: Shape
    path: Path
    kind: str = "shape"
    params: dict | None = None
    offset: np.ndarray | None = None


def read_definition_file(problems: Problems, key: str, value, what: str = "effector") -> tuple[Path, dict] | None:
    """Read the YAML file named by config key ``key`` (a path relative to the config).

    Returns
    -------
    (path, raw) or None
        ``None`` after reporting a missing, unreadable or malformed file.
    """
    if not isinstance(value, str) or not value:
        problems.add(key, f"must be the path of a {what} file, got {value!r}")
        return None
    path = (problems.base_dir / value).resolve()
    if not path.is_file():
        problems.add(key, f"{what} file not found: {path}")
        return None
    try:
        raw = read_yaml(path)
    except ConfigError as exc:
        problems.add(key, "; ".join(exc.problems))
        return None
    problems.record_file(path)
    return path, raw


def load_effector(problems: Problems, key: str, value) -> EffectorSpec | None:
    """Load the effector file named by config key ``key`` (path relative to the config).

    Problems inside the file are reported with the file's name and key path.
    """
    loaded = read_definition_file(problems, key, value)
    if loaded is None:
        return None
    path, raw = loaded
    inner = Problems(path.parent)
    inner.mapping("", raw, EFFECTOR_KEYS)
    shape, kind, params, offset = None, "shape", None, np.eye(4)
    if ("shape" in raw) == ("kind" in raw):
        inner.add("shape", "give exactly one of shape or kind (+ params)")
    elif "shape" in raw:
        shape, _, _ = parse_shape(inner, "shape", raw["shape"])
    else:
        kind = inner.choice("kind", raw["kind"], tuple(EFFECTOR_KINDS))
        raw_params = inner.mapping(
            "params", raw.get("params"), EFFECTOR_KINDS.get(kind, ()), EFFECTOR_KINDS.get(kind, ())
        )
        if kind is not None and raw_params is not None:
            params = {
                name: inner.number(f"params.{name}", raw_params.get(name), positive=True)
                for name in EFFECTOR_KINDS[kind]
                if name in raw_params
            }
            if len(params) == len(EFFECTOR_KINDS[kind]) and all(v is not None for v in params.values()):
                shape, offset = effector_shape(kind, params)
    for problem in inner.items:
        problems.add(key, f"{path.name}: {problem}")
    if shape is None or inner.items:
        return None
    return EffectorSpec(
        name=str(raw.get("name", path.stem)), shape=shape, path=path, kind=kind, params=params, offset=offset
    )
