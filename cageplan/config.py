"""Configuration: YAML -> typed, validated dataclasses.

Every problem is collected with its key path (``cages[2].separation.step``),
the bad value and what was expected; :func:`load_config` raises one
:class:`~cageplan.errors.ConfigError` listing all of them.
"""

from __future__ import annotations

import contextlib
import difflib
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import ConfigError, GeometryError
from .limits import DEFAULT_LIMITS, SEED_RANGE, Limits
from .geometry.shapes import PRIMITIVE_PARAMS, Shape
from .geometry.transforms import pose_matrix, quat_to_matrix, rpy_to_matrix
from .planners import DEFAULT_PORTFOLIO, DEFAULT_PROBES, DEFAULT_SEED, DEFAULT_TIME_LIMIT, DEFAULT_TRIALS, check_planner_name

UNITS = ("m", "mm")
SEARCH_METHODS = ("sweep", "bisect")
COLLISION_MODES = ("mesh", "convex")


# --------------------------------------------------------------------------
# Records
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class PlannerSettings:
    """Planning budget of one cage.

    Attributes
    ----------
    names : tuple of str
        Planners, cycled over trials (trial ``i`` uses ``names[i % len]``).
    time_limit : float
        Seconds of planning per query (certification retries included).
    checks : int or None
        Validity checks of planning per query, as well: a budget that gives
        the same table on any machine, however loaded; ``time_limit`` then
        only caps a slow machine. ``None``: the time limit alone.
    trials : int
        Seeded queries per separation.
    seed : int
        Base seed (>= 1); trial ``i`` uses ``seed + i``.
    resolution : float or None
        Largest displacement of any object point between two validity
        checks, in config units; ``None`` picks a fraction of the thinnest feature.
    probes : bool
        Try the straight-line escape probes (:mod:`cageplan.probes`) before
        planning, in the first trial of each separation.
    """

    names: tuple = DEFAULT_PORTFOLIO
    time_limit: float = DEFAULT_TIME_LIMIT
    checks: int | None = None
    trials: int = DEFAULT_TRIALS
    seed: int = DEFAULT_SEED
    resolution: float | None = None
    probes: bool = DEFAULT_PROBES


@dataclass(frozen=True)
class ToleranceSettings:
    """Absolute tolerances in config units; ``None`` means relative to the object size."""

    contact: float | None = None
    margin: float | None = None
    clearance_floor: float | None = None


@dataclass(frozen=True)
class ObjectSpec:
    """A named object: its shape in its own frame.

    Attributes
    ----------
    name : str
    shape : Shape
    collision : str
        ``"mesh"`` or ``"convex"``.
    notes : tuple of str
        Mesh-check warnings and decomposition error, for reports.
    files : dict of str to str
        The files read to build it (resolved path -> sha256 of the bytes).
    """

    name: str
    shape: Shape
    collision: str = "mesh"
    notes: tuple = ()
    files: dict = field(default_factory=dict)  #: files read for the object: path -> sha256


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
class SeparationSpec:
    """Separations to evaluate.

    Attributes
    ----------
    values : tuple of float
        Sorted separations for ``sweep`` (and the bracket for ``bisect``).
    tolerance : float
        Bisection stops when the bracket is at most this wide.
    """

    values: tuple
    tolerance: float
    relative: bool = False  #: values are offsets above the cage's contact separation

    @property
    def low(self) -> float:
        return self.values[0]

    @property
    def high(self) -> float:
        return self.values[-1]


@dataclass(frozen=True)
class CageSpec:
    """One cage family: a builder plus what to search.

    Attributes
    ----------
    name, type, object : str
    family : object
        The cage builder's family; ``family.scene(s)`` gives a Scene.
    separation : SeparationSpec
    search : str
        ``"sweep"`` or ``"bisect"``.
    planner : PlannerSettings
    tolerances : ToleranceSettings
    config_hash : str
        Hash of everything that determines this cage's answers.
    """

    name: str
    type: str
    object: str
    family: object
    separation: SeparationSpec
    search: str
    planner: PlannerSettings
    tolerances: ToleranceSettings
    config_hash: str


@dataclass(frozen=True)
class Config:
    """A validated configuration file."""

    path: Path
    units: str
    objects: dict
    cages: tuple
    raw: dict = field(repr=False, default_factory=dict)
    files: dict = field(default_factory=dict)  #: every file the config read: path -> sha256
    display_units: str = "mm"  #: the unit people read lengths in (CSV and JSON keep ``units``)

    @property
    def lengths(self):
        """How this config's lengths are shown (:class:`~cageplan.units.LengthDisplay`)."""
        from .units import LengthDisplay

        return LengthDisplay.for_config(self.units, self.display_units)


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
                problems.add(
                    _join(path, "quaternion"), f"must be a unit quaternion [w, x, y, z], got norm {norm:.6g}"
                )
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
    notes = tuple(report.warnings())
    if collision == "convex":
        from .geometry.decompose import decompose

        shape, dec = decompose(mesh)
        notes += (f"convex decomposition: {dec.pieces} pieces, max outside {dec.max_outside:.3g}",)
    return shape, collision, notes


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
    if ok and kind == "torus" and values["minor_radius"] >= values["major_radius"]:
        problems.add(
            _join(path, "minor_radius"),
            f"must be < major_radius ({_fmt(values['major_radius'])}), got {_fmt(values['minor_radius'])}",
        )
        ok = False
    return Shape.primitive(kind, **values) if ok else None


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


def parse_planner(problems: Problems, path: str, raw, base: PlannerSettings) -> PlannerSettings:
    if raw is None:
        return base
    raw = problems.mapping(path, raw, ("name", "time_limit", "checks", "trials", "seed", "resolution", "probes"))
    if raw is None:
        return base
    names = base.names
    if "name" in raw:
        value = raw["name"]
        listed = value if isinstance(value, list) else [value]
        if not listed or not all(isinstance(n, str) for n in listed):
            problems.add(_join(path, "name"), f"must be a planner name or a list of names, got {_fmt(value)}")
        else:
            bad = [(n, check_planner_name(n)) for n in listed]
            for n, problem in bad:
                if problem is not None:
                    problems.add(_join(path, "name"), problem)
            names = tuple(listed)
    time_limit = base.time_limit
    if "time_limit" in raw:
        time_limit = problems.number(_join(path, "time_limit"), raw["time_limit"], positive=True) or base.time_limit
    checks = base.checks
    if raw.get("checks") is not None:
        checks = problems.integer(_join(path, "checks"), raw["checks"], minimum=1) or base.checks
    trials = base.trials
    if "trials" in raw:
        trials = problems.integer(_join(path, "trials"), raw["trials"], minimum=1, maximum=DEFAULT_LIMITS.trials) or base.trials
    seed = base.seed
    if "seed" in raw:
        low, high = SEED_RANGE
        seed = problems.integer(_join(path, "seed"), raw["seed"], minimum=low, maximum=high) or base.seed
    if seed + trials - 1 > SEED_RANGE[1]:
        # trial i runs with seed + i: every one must be a valid OMPL seed
        problems.add(
            _join(path, "seed"),
            f"seed + trials - 1 must be <= {SEED_RANGE[1]} (OMPL seeds are unsigned 32-bit), got {seed} + {trials} - 1",
        )
    resolution = base.resolution
    if "resolution" in raw and raw["resolution"] is not None:
        resolution = problems.number(_join(path, "resolution"), raw["resolution"], positive=True)
    probes = base.probes
    if "probes" in raw:
        if isinstance(raw["probes"], bool):
            probes = raw["probes"]
        else:
            problems.add(_join(path, "probes"), f"must be true or false, got {_fmt(raw['probes'])}")
    return PlannerSettings(
        names=names,
        time_limit=time_limit,
        checks=checks,
        trials=trials,
        seed=seed,
        resolution=resolution,
        probes=probes,
    )


def parse_tolerances(problems: Problems, path: str, raw, base: ToleranceSettings) -> ToleranceSettings:
    if raw is None:
        return base
    raw = problems.mapping(path, raw, ("contact", "margin", "clearance_floor"))
    if raw is None:
        return base
    values = {}
    for key in ("contact", "margin", "clearance_floor"):
        values[key] = getattr(base, key)
        if key in raw:
            values[key] = problems.number(_join(path, key), raw[key], nonnegative=True)
    return ToleranceSettings(**values)


def _separation_count(problems: Problems, path: str, span: float, step: float) -> int | None:
    """How many separations ``span / step`` gives, refused before expanding when over the limit."""
    count = np.floor(span / step + 1e-9) + 1
    if not np.isfinite(count) or count > DEFAULT_LIMITS.separations:
        shown = f"{count:.3g}" if np.isfinite(count) else "infinitely many"
        problems.add(
            path,
            f"gives {shown} separations, more than the limit of {DEFAULT_LIMITS.separations}; "
            f"expected a step of at least {_fmt(span / (DEFAULT_LIMITS.separations - 1))}, got {_fmt(step)}",
        )
        return None
    return int(count)


def parse_separation(problems: Problems, path: str, raw, search: str, tolerance_raw) -> SeparationSpec | None:
    if not isinstance(raw, dict):
        problems.add(path, f"must be a mapping {{start, stop, step}} or {{values}}, got {_fmt(raw)}")
        return None
    relative = "above_contact" in raw
    if relative:
        raw = problems.mapping(path, raw, ("above_contact", "step"), required=("above_contact", "step"))
        bracket = problems.vector(_join(path, "above_contact"), raw.get("above_contact"), 2)
        step = problems.number(_join(path, "step"), raw.get("step"), positive=True) if "step" in raw else None
        if bracket is None or step is None:
            return None
        if bracket[0] < 0 or bracket[0] > bracket[1]:
            problems.add(_join(path, "above_contact"), f"must be [low, high] with 0 <= low <= high, got {_fmt(bracket.tolist())}")
            return None
        count = _separation_count(problems, _join(path, "step"), bracket[1] - bracket[0], step)
        if count is None:
            return None
        values = tuple(float(round(bracket[0] + i * step, 12)) for i in range(count))
    elif "values" in raw:
        problems.mapping(path, raw, ("values",))
        values = raw["values"]
        if not isinstance(values, list) or not values:
            problems.add(_join(path, "values"), f"must be a non-empty list of numbers, got {_fmt(values)}")
            return None
        parsed = [problems.number(f"{path}.values[{i}]", v, nonnegative=True) for i, v in enumerate(values)]
        if any(v is None for v in parsed):
            return None
        values = tuple(sorted(set(parsed)))
    else:
        raw = problems.mapping(path, raw, ("start", "stop", "step"), required=("start", "stop", "step"))
        if raw is None or not all(k in raw for k in ("start", "stop", "step")):
            return None
        start = problems.number(_join(path, "start"), raw["start"], nonnegative=True)
        stop = problems.number(_join(path, "stop"), raw["stop"], nonnegative=True)
        step = problems.number(_join(path, "step"), raw["step"], positive=True)
        if start is None or stop is None or step is None:
            return None
        if start > stop:
            problems.add(path, f"empty range: start {_fmt(start)} > stop {_fmt(stop)}")
            return None
        count = _separation_count(problems, _join(path, "step"), stop - start, step)
        if count is None:
            return None
        values = tuple(float(round(start + i * step, 12)) for i in range(count))
    default_tolerance = (values[-1] - values[0]) / 64 if len(values) > 1 else 1.0
    tolerance = default_tolerance
    if tolerance_raw is not None:
        tolerance = problems.number(_join(path.rsplit(".", 1)[0], "tolerance"), tolerance_raw, positive=True)
        if tolerance is None:
            return None
    if search == "bisect" and len(values) < 2:
        problems.add(path, f"bisect needs a range with start < stop, got {_fmt(list(values))}")
        return None
    return SeparationSpec(values=values, tolerance=float(tolerance), relative=relative)


# --------------------------------------------------------------------------
# Top level
# --------------------------------------------------------------------------
#: ``definitions`` is free-form and ignored: a place for YAML anchors (&name) to reuse.
TOP_KEYS = ("units", "display_units", "planner", "tolerances", "definitions", "objects", "cages")
COMMON_CAGE_KEYS = (
    "name",
    "type",
    "object",
    "object_pose",
    "environment",
    "separation",
    "search",
    "tolerance",
    "planner",
    "tolerances",
)


CAGE_NAME = re.compile(r"[A-Za-z0-9._-]+")


def _check_contact_tolerance(problems: Problems, path: str, raw: dict, obj: ObjectSpec, contact: float) -> None:
    """The object eroded by the contact tolerance must keep some volume."""
    half = 0.5 * obj.shape.thinnest_feature()
    if contact >= half:
        where = "tolerances.contact" if "tolerances" in raw and "contact" in (raw.get("tolerances") or {}) else None
        key = _join(path, where) if where else "tolerances.contact"
        problems.add(
            key,
            f"must be less than half the thinnest feature of object {obj.name!r} ({_fmt(half)}): "
            f"eroded by it, the object would vanish; got {_fmt(contact)}",
        )


def _cage_types() -> dict:
    from .cages import CAGE_TYPES

    return CAGE_TYPES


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
        raise ConfigError([f"file is {size} bytes, more than the limit of {limits.yaml_bytes} for a YAML file"], source=str(path))
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ConfigError(
            [f"not UTF-8 text: byte 0x{data[exc.start]:02x} at line {line} (offset {exc.start}); save the file as UTF-8"],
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
            raise ConfigError([f"recursive YAML alias at line {node.start_mark.line + 1}: a node contains itself"], source=source)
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


def load_config(source, base_dir=None) -> Config:
    """Load and validate a configuration: a YAML file, or the same content as a mapping.

    Parameters
    ----------
    source : path-like or dict
        A YAML file, or a mapping with the file's keys (``units``,
        ``objects``, ``cages``, ...).
    base_dir : path-like, optional
        Where relative file paths of a mapping are resolved (default: the
        current folder). A file's paths are relative to the file.

    Raises
    ------
    ConfigError
        Listing every problem found.
    """
    if isinstance(source, dict):
        import copy

        raw = copy.deepcopy(source)
        base = Path(base_dir if base_dir is not None else Path.cwd()).resolve()
        path = base / "<mapping>"
        _check_mapping_size(raw, str(path))
    else:
        path = Path(source)
        raw = read_yaml(path)
        base = path.parent.resolve()
    problems = Problems(base)
    problems.mapping("", raw, TOP_KEYS, required=("objects", "cages"))
    units = problems.choice("units", raw.get("units", "m"), UNITS) or "m"
    display_units = problems.choice("display_units", raw.get("display_units", "mm"), UNITS) or "mm"
    planner = parse_planner(problems, "planner", raw.get("planner"), PlannerSettings())
    tolerances = parse_tolerances(problems, "tolerances", raw.get("tolerances"), ToleranceSettings())

    objects: dict[str, ObjectSpec] = {}
    raw_objects = raw.get("objects", {})
    if isinstance(raw_objects, dict):
        for name, spec in raw_objects.items():
            with problems.file_scope() as files:
                shape, collision, notes = parse_shape(problems, f"objects.{name}", spec)
            if shape is not None:
                objects[name] = ObjectSpec(name=str(name), shape=shape, collision=collision, notes=notes, files=files)
    elif "objects" in raw:
        problems.add("objects", f"must be a mapping of name -> shape, got {_fmt(raw_objects)}")

    cages = []
    raw_cages = raw.get("cages", [])
    if not isinstance(raw_cages, list) or (not raw_cages and "cages" in raw):
        problems.add("cages", f"must be a non-empty list, got {_fmt(raw_cages)}")
        raw_cages = []
    names_seen = set()
    for index, raw_cage in enumerate(raw_cages):
        cage = parse_cage(problems, f"cages[{index}]", raw_cage, index, objects, raw_objects, planner, tolerances)
        if cage is not None:
            if cage.name in names_seen:
                problems.add(f"cages[{index}].name", f"duplicate cage name {cage.name!r}")
            names_seen.add(cage.name)
            cages.append(cage)
    if problems.items:
        raise ConfigError(problems.items, source=str(path))
    return Config(
        path=path,
        units=units,
        objects=objects,
        cages=tuple(cages),
        raw=raw,
        files=dict(problems.files),
        display_units=display_units,
    )


def parse_cage(problems, path, raw, index, objects, raw_objects, planner, tolerances) -> CageSpec | None:
    cage_types = _cage_types()
    if not isinstance(raw, dict):
        problems.add(path, f"must be a mapping, got {_fmt(raw)}")
        return None
    kind = problems.choice(_join(path, "type"), raw.get("type", "custom"), tuple(cage_types))
    if kind is None:
        return None
    builder = cage_types[kind]
    problems.mapping(path, raw, COMMON_CAGE_KEYS + builder.keys, required=("object", "separation") + builder.required)
    name = str(raw.get("name", f"cage{index}"))
    if not CAGE_NAME.fullmatch(name):
        # names become file names (plots/<name>.png): no path separators, nothing a shell or a browser trips on
        problems.add(_join(path, "name"), f"must match [A-Za-z0-9._-]+ (letters, digits, '.', '_', '-'), got {_fmt(raw.get('name'))}")
    elif name in (".", ".."):
        problems.add(_join(path, "name"), f"must not be {name!r}, which names a folder")
    object_name = raw.get("object")
    obj = None
    if object_name is not None and object_name not in objects:
        if isinstance(raw_objects, dict) and object_name in raw_objects:
            pass  # the object itself is invalid: already reported
        else:
            known = [str(k) for k in raw_objects] if isinstance(raw_objects, dict) else []
            close = difflib.get_close_matches(str(object_name), known, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else f"; defined: {', '.join(known) or 'none'}"
            problems.add(_join(path, "object"), f"unknown object {_fmt(object_name)}{hint}")
    else:
        obj = objects.get(object_name)
    search = problems.choice(_join(path, "search"), raw.get("search", "sweep"), SEARCH_METHODS) or "sweep"
    separation = None
    if "separation" in raw:
        separation = parse_separation(problems, _join(path, "separation"), raw["separation"], search, raw.get("tolerance"))
    cage_planner = parse_planner(problems, _join(path, "planner"), raw.get("planner"), planner)
    cage_tolerances = parse_tolerances(problems, _join(path, "tolerances"), raw.get("tolerances"), tolerances)
    object_pose = parse_pose(problems, _join(path, "object_pose"), raw.get("object_pose"))
    if obj is not None and cage_tolerances.contact is not None:
        _check_contact_tolerance(problems, path, raw, obj, cage_tolerances.contact)
    environment = []
    raw_env = raw.get("environment", [])
    if not isinstance(raw_env, list):
        problems.add(_join(path, "environment"), f"must be a list of bodies, got {_fmt(raw_env)}")
        raw_env = []
    for i, body in enumerate(raw_env):
        parsed = parse_body(problems, f"{path}.environment[{i}]", body, i, moving=False)
        if parsed is not None:
            environment.append(parsed)
    count_before = len(problems.items)
    # Builders validate their keys even without a usable object, so every
    # problem is reported in one go; they return None when obj is None.
    with problems.file_scope() as cage_files:
        family = builder.build(problems, path, raw, obj, object_pose, tuple(environment))
    if family is None or separation is None or len(problems.items) > count_before:
        return None
    if separation.relative:
        if family.contact_separation is None:
            problems.add(_join(path, "separation.above_contact"), f"cage type {kind!r} has no contact separation to start from")
            return None
        contact = family.contact_separation
        separation = SeparationSpec(
            values=tuple(round(contact + v, 12) for v in separation.values), tolerance=separation.tolerance
        )
    digest = hashlib.sha256(
        json.dumps(
            {
                "cage": raw,
                "object": raw_objects.get(object_name),
                "planner": cage_planner.__dict__,
                "tolerances": cage_tolerances.__dict__,
                # the bytes of every file behind the cage: meshes, effector files, images
                "files": sorted({**(obj.files if obj is not None else {}), **cage_files}.items()),
            },
            sort_keys=True,
            default=str,
        ).encode()
    ).hexdigest()[:16]
    return CageSpec(
        name=name,
        type=kind,
        object=str(object_name),
        family=family,
        separation=separation,
        search=search,
        planner=cage_planner,
        tolerances=cage_tolerances,
        config_hash=digest,
    )
