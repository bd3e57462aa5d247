"""Config parsing pieces shared by every cage type: problems, YAML, poses, shapes and bodies.

This is a leaf of the package (it imports no cage type and no planner), so
that cage types, effector files and arm plans can parse with it and the
config module can import the cage types without a cycle. Every problem is
collected with its key path (``cages[2].separation.step``), the bad value
and what was expected.
"""

from __future__ import annotations

import contextlib
import difflib
import functools
import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import ConfigError, GeometryError
from .geometry.shapes import PRIMITIVE_PARAMS, Shape, unmet_bounds
from .geometry.transforms import pose_matrix, quat_to_matrix, rpy_to_matrix
from .limits import DEFAULT_LIMITS, Limits

COLLISION_MODES = ("mesh", "convex")


@dataclass(frozen=True)
class BodySpec:
    """A static body or an effector.

    Attributes
    ----------
    name : str
    shape : Shape
    pose : (4, 4) float
        Pose at separation 0.
    direction : (3,) float or None
        Effectors move by ``s * direction``; ``None`` for static bodies.
    soft_layer : float
        Thickness of a soft layer around the (rigid) shape; 0 for a rigid body.
    """

    name: str
    shape: Shape
    pose: np.ndarray
    direction: np.ndarray | None = None
    soft_layer: float = 0.0


@dataclass(frozen=True)
class ObjectSpec:
    """A named object, as read: its shape in its own frame.

    Loading a config reads and checks the mesh file but computes nothing from
    it; a convex decomposition (``collision: convex``) runs on the first use
    of :attr:`shape`, when the cage is built.

    Attributes
    ----------
    name : str
    source_shape : Shape
        The primitive or the triangle mesh as read.
    collision : str
        ``"mesh"`` or ``"convex"``.
    read_notes : tuple of str
        Mesh-check warnings from reading the file.
    files : dict of str to str
        The files read for it (resolved path -> sha256 of the bytes).
    outline : Outline or None
        For a ``polygon:`` object, its planar outline (:mod:`cageplan.planar.polygons`); the shape is its prism.
    """

    name: str
    source_shape: Shape
    collision: str = "mesh"
    read_notes: tuple = ()
    files: dict = field(default_factory=dict)
    outline: object = None  #: the planar Outline of a ``polygon:`` object (``None`` for meshes and primitives)

    @functools.cached_property
    def _collision_shape(self) -> tuple:
        if self.collision != "convex" or self.source_shape.is_primitive:
            return self.source_shape, ()
        from .geometry.decompose import decompose

        shape, dec = decompose(self.source_shape.to_trimesh())
        return shape, (f"convex decomposition: {dec.pieces} pieces, max outside {dec.max_outside:.3g}",)

    @property
    def shape(self) -> Shape:
        """The shape collisions use: the mesh, or its convex decomposition."""
        return self._collision_shape[0]

    @property
    def notes(self) -> tuple:
        """Mesh-check warnings and the decomposition's summary, for reports."""
        return self.read_notes + self._collision_shape[1]


# --------------------------------------------------------------------------
# Validation helpers
# --------------------------------------------------------------------------
def _fmt(value) -> str:
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, float):
        return f"{value:g}"
    return json.dumps(value) if isinstance(value, (list, dict)) else str(value)


class Problems:
    """Collects validation problems; each names a key path."""

    def __init__(self, base_dir: Path):
        self.items: list[str] = []
        self.base_dir = base_dir
        #: every file read while parsing: resolved path -> sha256 of its bytes
        self.files: dict[str, str] = {}
        self._scopes: list[dict] = []

    def add(self, path: str, message: str) -> None:
        item = f"{path}: {message}"
        if item not in self.items:  # a shared default (``tolerances``) may fail for several cages
            self.items.append(item)

    # -- structure ---------------------------------------------------------
    def mapping(self, path: str, value, allowed, required=()) -> dict | None:
        """Check that ``value`` is a mapping with only ``allowed`` keys and all ``required`` ones."""
        if not isinstance(value, dict):
            self.add(path, f"must be a mapping, got {_fmt(value)}")
            return None
        for key in value:
            if key not in allowed:
                close = difflib.get_close_matches(str(key), list(allowed), n=1)
                hint = f"did you mean {close[0]!r}?" if close else f"expected one of: {', '.join(allowed)}"
                self.add(_join(path, key), f"unknown key; {hint}")
        for key in required:
            if key not in value:
                self.add(_join(path, key), "required key is missing")
        return value

    def choice(self, path: str, value, options):
        if value in options:
            return value
        close = difflib.get_close_matches(str(value), list(options), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        self.add(path, f"must be one of {', '.join(options)}, got {_fmt(value)}{hint}")
        return None

    # -- scalars -------------------------------------------------------------
    def number(self, path: str, value, *, positive=False, nonnegative=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
            hint = ""
            if isinstance(value, str) and _looks_numeric(value):
                # YAML 1.1 reads 1e-3 (no dot) as text
                hint = f" (YAML reads {value} as text; write it with a dot, e.g. {_yaml_float(value)})"
            self.add(path, f"must be a number, got {_fmt(value)}{hint}")
            return None
        if positive and value <= 0:
            self.add(path, f"must be > 0, got {_fmt(value)}")
            return None
        if nonnegative and value < 0:
            self.add(path, f"must be >= 0, got {_fmt(value)}")
            return None
        return float(value)

    def integer(self, path: str, value, *, minimum=None, maximum=None):
        if isinstance(value, bool) or not isinstance(value, int):
            self.add(path, f"must be an integer, got {_fmt(value)}")
            return None
        if minimum is not None and maximum is not None and not minimum <= value <= maximum:
            self.add(path, f"must be an integer from {minimum} to {maximum}, got {value}")
            return None
        if minimum is not None and value < minimum:
            self.add(path, f"must be >= {minimum}, got {value}")
            return None
        if maximum is not None and value > maximum:
            self.add(path, f"must be <= {maximum}, got {value}")
            return None
        return value

    # -- files ---------------------------------------------------------------
    def record_file(self, path) -> None:
        """Note that the config read ``path``: its bytes join the config hash of every open scope.

        A checkpoint row is reused by ``--resume`` only if its config hash
        matches, so a mesh, effector file or image changed on disk must change
        the hash, not only the YAML text that names it.
        """
        path = Path(path).resolve()
        key = str(path)
        if key not in self.files:
            digest = hashlib.sha256()
            with open(path, "rb") as handle:
                for block in iter(lambda: handle.read(2**20), b""):
                    digest.update(block)
            self.files[key] = digest.hexdigest()
        for scope in self._scopes:
            scope[key] = self.files[key]

    @contextlib.contextmanager
    def file_scope(self):
        """Collect, as a dict path -> sha256, the files read inside the ``with`` block."""
        scope: dict[str, str] = {}
        self._scopes.append(scope)
        try:
            yield scope
        finally:
            self._scopes.remove(scope)

    def vector(self, path: str, value, length: int, *, positive=False):
        ok = (
            isinstance(value, (list, tuple))
            and len(value) == length
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) for v in value)
        )
        if not ok:
            self.add(path, f"must be a list of {length} numbers, got {_fmt(value)}")
            return None
        if positive and any(v <= 0 for v in value):
            self.add(path, f"every value must be > 0, got {_fmt(value)}")
            return None
        return np.asarray(value, dtype=np.float64)


def _looks_numeric(text: str) -> bool:
    try:
        return bool(np.isfinite(float(text)))
    except ValueError:
        return False


def _yaml_float(text: str) -> str:
    mantissa, _, exponent = text.lower().partition("e")
    return f"{mantissa if '.' in mantissa else mantissa + '.0'}{'e' + exponent if exponent else ''}"


def _join(path: str, key) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


# --------------------------------------------------------------------------
# Pieces shared by every cage type
# --------------------------------------------------------------------------
def parse_pose(problems: Problems, path: str, raw) -> np.ndarray:
    """``{position: [x,y,z], rpy: [r,p,y] | quaternion: [w,x,y,z]}`` -> (4, 4) float."""
    if raw is None:
        return np.eye(4)
    raw = problems.mapping(path, raw, ("position", "rpy", "quaternion"))
    if raw is None:
        return np.eye(4)
    position = problems.vector(_join(path, "position"), raw.get("position", [0, 0, 0]), 3)
    rotation = None
    if "rpy" in raw and "quaternion" in raw:
        problems.add(path, "give either rpy or quaternion, not both")
    elif "rpy" in raw:
        rpy = problems.vector(_join(path, "rpy"), raw["rpy"], 3)
        rotation = None if rpy is None else rpy_to_matrix(rpy)
    elif "quaternion" in raw:
        quat = problems.vector(_join(path, "quaternion"), raw["quaternion"], 4)
        if quat is not None:
            norm = float(np.linalg.norm(quat))
            if abs(norm - 1.0) > 1e-6:
                problems.add(_join(path, "quaternion"), f"must be a unit quaternion [w, x, y, z], got norm {norm:.6g}")
            else:
                rotation = quat_to_matrix(quat)
    return pose_matrix(position if position is not None else np.zeros(3), rotation)


def parse_shape(problems: Problems, path: str, raw, allowed_extra=()) -> tuple[Shape | None, str, tuple]:
    """A ``primitive`` or ``mesh`` (+ ``scale``, ``collision``) entry.

    Returns
    -------
    shape : Shape or None
    collision : str
    notes : tuple of str
    """
    keys = ("primitive", "mesh", "scale", "collision") + tuple(allowed_extra)
    raw = problems.mapping(path, raw, keys)
    if raw is None:
        return None, "mesh", ()
    has_primitive, has_mesh = "primitive" in raw, "mesh" in raw
    if has_primitive == has_mesh:
        problems.add(path, "give exactly one of primitive or mesh")
        return None, "mesh", ()
    collision = problems.choice(_join(path, "collision"), raw.get("collision", "mesh"), COLLISION_MODES) or "mesh"
    if has_primitive:
        return parse_primitive(problems, _join(path, "primitive"), raw["primitive"]), collision, ()
    scale = problems.number(_join(path, "scale"), raw.get("scale", 1.0), positive=True)
    mesh_path = raw["mesh"]
    if not isinstance(mesh_path, str) or not mesh_path:
        problems.add(_join(path, "mesh"), f"must be a file path, got {_fmt(mesh_path)}")
        return None, collision, ()
    if scale is None:
        return None, collision, ()
    from .geometry.meshes import load_mesh

    full = (problems.base_dir / mesh_path).resolve()
    try:
        mesh, report = load_mesh(full, scale)
    except GeometryError as exc:
        problems.add(_join(path, "mesh"), str(exc).replace(f"{full}: ", "") + f": {full}")
        return None, collision, ()
    problems.record_file(full)
    shape = Shape.from_mesh(mesh, source=str(full))
    # a convex decomposition is geometry: ObjectSpec runs it when the cage is built
    return shape, collision, tuple(report.warnings())


OBJECT_KEYS = ("primitive", "mesh", "scale", "collision", "polygon", "thickness")


def parse_object(problems: Problems, path: str, name: str, raw):
    """An ``objects:`` entry: a primitive, a mesh, or ``polygon: {type, ...}`` with a ``thickness`` (a prism).

    Returns
    -------
    object : ObjectSpec or None
    """
    if isinstance(raw, dict) and "polygon" in raw:
        problems.mapping(path, raw, ("polygon", "thickness", "collision"), required=("thickness",))
        outline = parse_outline(problems, _join(path, "polygon"), raw["polygon"])
        thickness = None
        if "thickness" in raw:
            thickness = problems.number(_join(path, "thickness"), raw["thickness"], positive=True)
        if outline is None or thickness is None:
            return None
        from .planar.polygons import prism

        shape = Shape.from_mesh(prism(outline.polygon, thickness), source=f"{path} ({outline.kind})")
        collision = problems.choice(_join(path, "collision"), raw.get("collision", "mesh"), COLLISION_MODES) or "mesh"
        return ObjectSpec(name=name, source_shape=shape, collision=collision, outline=outline)
    with problems.file_scope() as files:
        shape, collision, notes = parse_shape(problems, path, raw, allowed_extra=())
    if shape is None:
        return None
    return ObjectSpec(name=name, source_shape=shape, collision=collision, read_notes=notes, files=files)


def parse_outline(problems: Problems, path: str, raw):
    """``{type: t_shape, bar_width: ..., ...}``, ``{type: vertices, points: [[x, y], ...]}`` or
    ``{type: footprint, mesh: FILE, scale: 1}`` -> Outline or None."""
    from .planar import polygons

    kinds = tuple(polygons.OUTLINE_PARAMS) + ("vertices", "footprint")
    if not isinstance(raw, dict):
        problems.add(path, f"must be a mapping with a type ({', '.join(kinds)}), got {_fmt(raw)}")
        return None
    kind = problems.choice(_join(path, "type"), raw.get("type"), kinds)
    if kind is None:
        return None
    try:
        if kind == "vertices":
            problems.mapping(path, raw, ("type", "points"), required=("points",))
            if "points" not in raw:
                return None
            return polygons.Outline(kind, (), polygons.from_vertices(raw["points"]))
        if kind == "footprint":
            problems.mapping(path, raw, ("type", "mesh", "scale"), required=("mesh",))
            shape, _, _ = parse_shape(problems, path, {k: v for k, v in raw.items() if k != "type"})
            if shape is None:
                return None
            return polygons.Outline(kind, (), polygons.mesh_footprint(shape.to_trimesh()))
        _, names = polygons.OUTLINE_PARAMS[kind]
        problems.mapping(path, raw, ("type",) + names, required=names)
        values = {n: problems.number(_join(path, n), raw[n], positive=True) for n in names if n in raw}
        if len(values) < len(names) or None in values.values():
            return None
        return polygons.build_outline(kind, **values)
    except (GeometryError, TypeError, ValueError) as exc:
        problems.add(path, str(exc))
        return None


def parse_primitive(problems: Problems, path: str, raw) -> Shape | None:
    if not isinstance(raw, dict):
        problems.add(path, f"must be a mapping with a type, got {_fmt(raw)}")
        return None
    kind = problems.choice(_join(path, "type"), raw.get("type"), tuple(PRIMITIVE_PARAMS))
    if kind is None:
        return None
    spec = PRIMITIVE_PARAMS[kind]
    problems.mapping(path, raw, ("type",) + tuple(spec), required=tuple(spec))
    values, ok = {}, True
    for name, count in spec.items():
        if name not in raw:
            ok = False
            continue
        key = _join(path, name)
        value = (
            problems.vector(key, raw[name], count, positive=True)
            if count > 1
            else problems.number(key, raw[name], positive=True)
        )
        ok = ok and value is not None
        values[name] = value
    for name, bound in unmet_bounds(kind, values) if ok else ():  # torus: minor < major; tube, cup: inner < outer...
        problems.add(_join(path, name), f"must be < {bound} ({_fmt(values[bound])}), got {_fmt(values[name])}")
        ok = False
    if not ok:
        return None
    try:
        return Shape.primitive(kind, **values)
    except GeometryError as exc:  # a wall too thin for the tessellation
        problems.add(path, str(exc))
        return None


def parse_body(problems: Problems, path: str, raw, index: int, *, moving: bool) -> BodySpec | None:
    extra = ("name", "pose") + (("direction", "soft_layer") if moving else ())
    shape, _, _ = parse_shape(problems, path, raw, allowed_extra=extra)
    if not isinstance(raw, dict):
        return None
    pose = parse_pose(problems, _join(path, "pose"), raw.get("pose"))
    direction = None
    if moving:
        direction = problems.vector(_join(path, "direction"), raw.get("direction", [0, 0, 0]), 3)
    name = raw.get("name", f"{'effector' if moving else 'environment'}{index}")
    soft_layer = 0.0
    if moving and raw.get("soft_layer") is not None:
        soft_layer = problems.number(_join(path, "soft_layer"), raw["soft_layer"], nonnegative=True)
    if shape is None or (moving and direction is None) or soft_layer is None:
        return None
    return BodySpec(name=str(name), shape=shape, pose=pose, direction=direction, soft_layer=float(soft_layer))


def read_yaml(path: Path, limits: Limits = DEFAULT_LIMITS) -> dict:
    """Parse a YAML file safely.

    Malformed YAML, text that is not UTF-8, a duplicate key and a document
    whose aliases expand past ``limits.yaml_nodes`` are each a
    :class:`ConfigError` that says where.
    """
    path = Path(path)
    if path.is_dir():
        raise ConfigError([f"{path}: is a directory, expected a YAML file"], source=str(path))
    if not path.is_file():
        raise ConfigError([f"{path}: file not found"], source=str(path))
    size = path.stat().st_size
    if size > limits.yaml_bytes:
        raise ConfigError(
            [f"file is {size} bytes, more than the limit of {limits.yaml_bytes} for a YAML file"], source=str(path)
        )
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ConfigError(
            [
                f"not UTF-8 text: byte 0x{data[exc.start]:02x} at line {line} (offset {exc.start}); save the "
                "file as UTF-8"
            ],
            source=str(path),
        ) from None
    return parse_yaml_text(text, str(path), limits)


def parse_yaml_text(text: str, source: str, limits: Limits = DEFAULT_LIMITS) -> dict:
    """Parse YAML text as :func:`read_yaml` does (``source`` names it in errors)."""
    import yaml

    loader = _StrictLoader(text)
    loader.cageplan_source = source
    try:
        node = loader.get_single_node()
        if node is None:
            raise ConfigError(["top level: must be a mapping, got an empty document"], source=source)
        _check_expansion(node, limits.yaml_nodes, source)
        data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError([f"malformed YAML{where}: {problem}"], source=source) from None
    finally:
        loader.dispose()
    if not isinstance(data, dict):
        raise ConfigError([f"top level: must be a mapping, got {_fmt(data)}"], source=source)
    return data


def _check_mapping_size(raw, source: str, limit: int = DEFAULT_LIMITS.yaml_nodes) -> None:
    """A mapping given from Python is held to the YAML node limit too (shared objects count each time)."""
    count, stack = 0, [raw]
    while stack:
        value = stack.pop()
        count += 1
        if count > limit:
            raise ConfigError([f"top level: more than {limit} values, the limit of a config"], source=source)
        if isinstance(value, dict):
            stack.extend(value.keys())
            stack.extend(value.values())
        elif isinstance(value, (list, tuple)):
            stack.extend(value)


def _strict_loader_class():
    import yaml

    class StrictLoader(yaml.SafeLoader):
        """SafeLoader that refuses duplicate keys (YAML keeps the last one silently)."""

        def construct_mapping(self, node, deep=False):
            seen = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    hash(key)
                except TypeError:
                    continue  # the base class reports unhashable keys
                if key in seen:
                    mark = key_node.start_mark
                    raise ConfigError(
                        [
                            f"line {mark.line + 1}, column {mark.column + 1}: duplicate key {key!r} "
                            f"(first at line {seen[key] + 1}); expected each key once"
                        ],
                        source=self.cageplan_source,
                    )
                seen[key] = key_node.start_mark.line
            return super().construct_mapping(node, deep=deep)

    return StrictLoader


def _StrictLoader(text: str):
    global _STRICT_LOADER
    if _STRICT_LOADER is None:
        _STRICT_LOADER = _strict_loader_class()
    return _STRICT_LOADER(text)


_STRICT_LOADER = None


def _check_expansion(root, limit: int, source: str) -> None:
    """Refuse a YAML node graph whose aliases expand to more than ``limit`` nodes.

    Aliases make the parsed document a DAG: its expanded size is computed in
    time linear in the *distinct* nodes (memoised), so a bomb is measured,
    never expanded. The error names the smallest key path that is over.
    """
    import yaml

    sizes: dict[int, int] = {}
    active: set[int] = set()

    def children(node):
        if isinstance(node, yaml.MappingNode):
            return [item for pair in node.value for item in pair]
        if isinstance(node, yaml.SequenceNode):
            return list(node.value)
        return []

    def size(node) -> int:
        key = id(node)
        if key in sizes:
            return sizes[key]
        if key in active:
            raise ConfigError(
                [f"recursive YAML alias at line {node.start_mark.line + 1}: a node contains itself"], source=source
            )
        active.add(key)
        total = 1
        stack = children(node)
        for child in stack:
            total += size(child)
        active.discard(key)
        sizes[key] = total
        return total

    import sys

    depth = sys.getrecursionlimit()
    sys.setrecursionlimit(max(depth, 20000))
    try:
        total = size(root)
    finally:
        sys.setrecursionlimit(depth)
    if total <= limit:
        return
    # descend to the smallest subtree that is still over the limit: its key path is the culprit
    path, node = "", root
    while True:
        if isinstance(node, yaml.MappingNode):
            entries = [(_join(path, k.value if isinstance(k, yaml.ScalarNode) else "?"), v) for k, v in node.value]
        elif isinstance(node, yaml.SequenceNode):
            entries = [(_join(path, i), v) for i, v in enumerate(node.value)]
        else:
            break
        over = [(p, v) for p, v in entries if sizes[id(v)] > limit]
        if not over:
            break
        path, node = over[0]
    raise ConfigError(
        [
            f"{path or 'top level'}: expands to {sizes[id(node)]} YAML nodes through aliases (*name), "
            f"more than the limit of {limit}; expected a config without alias bombs"
        ],
        source=source,
    )
