"""Effector definition files (``effectors/*.yaml``).

An effector file names a shape (primitive or mesh, relative to the file)::

    name: ring-finger
    description: vertical finger for ring-type cages
    shape: {primitive: {type: cylinder, radius: 0.004, height: 0.12}}
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .config import Problems, parse_shape, read_yaml
from .errors import ConfigError
from .geometry.shapes import Shape

EFFECTOR_KEYS = ("name", "description", "shape")


@dataclass(frozen=True)
class EffectorSpec:
    """A named effector shape in its own frame."""

    name: str
    shape: Shape
    path: Path


def load_effector(problems: Problems, key: str, value) -> EffectorSpec | None:
    """Load the effector file named by config key ``key`` (path relative to the config).

    Problems inside the file are reported with the file's name and key path.
    """
    if not isinstance(value, str) or not value:
        problems.add(key, f"must be an effector file path, got {value!r}")
        return None
    path = (problems.base_dir / value).resolve()
    if not path.is_file():
        problems.add(key, f"effector file not found: {path}")
        return None
    try:
        raw = read_yaml(path)
    except ConfigError as exc:
        problems.add(key, "; ".join(exc.problems))
        return None
    inner = Problems(path.parent)
    inner.mapping("", raw, EFFECTOR_KEYS, required=("shape",))
    shape = None
    if "shape" in raw:
        shape, _, _ = parse_shape(inner, "shape", raw["shape"])
    for problem in inner.items:
        problems.add(key, f"{path.name}: {problem}")
    if shape is None or inner.items:
        return None
    return EffectorSpec(name=str(raw.get("name", path.stem)), shape=shape, path=path)
