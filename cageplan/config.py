"""Configuration: YAML -> typed, validated dataclasses.

Every problem is collected with its key path (``cages[2].separation.step``),
the bad value and what was expected; :func:`load_config` raises one
:class:`~cageplan.errors.ConfigError` listing all of them.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .cages import CAGE_TYPES
from .errors import ConfigError, GeometryError
from .limits import DEFAULT_LIMITS, SEED_RANGE
from .planners import (
    DEFAULT_PORTFOLIO,
    DEFAULT_PROBES,
    DEFAULT_SEED,
    DEFAULT_TIME_LIMIT,
    DEFAULT_TRIALS,
    check_planner_name,
)
from .schema import (  # noqa: F401  (parse_* and read_yaml are re-exported: config is where users look)
    COLLISION_MODES,
    BodySpec,
    ObjectSpec,
    Problems,
    _check_mapping_size,
    _fmt,
    _join,
    parse_body,
    parse_object,
    parse_pose,
    parse_primitive,
    parse_shape,
    parse_yaml_text,
    read_yaml,
)

UNITS = ("m", "mm")
SEARCH_METHODS = ("sweep", "bisect")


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
class ProofConfig:
    """``proof:`` of a config or a cage: prove cages by a sound over-approximation (:mod:`cageplan.proof`).

    Attributes
    ----------
    enabled : bool or str
        ``true``, ``false`` or ``"auto"``: prove where it pays (:meth:`runs_for`).
    min_cell : float or None
        Finest slack of a cell that is still split, in config units (``None``: relative to the object).
    budget_s : float
        Seconds per separation.
    max_cells : int
        Cells per separation (memory: about 100 bytes each).
    """

    enabled: object = "auto"
    min_cell: float | None = None
    budget_s: float = 30.0
    max_cells: int = 2_000_000

    def runs_for(self, cage) -> bool:
        """Whether a cage's separations are proven before they are planned.

        ``auto`` proves cages whose object is a sphere: it needs no rotation cells, and a proof there took
        seconds, less than the planner trials it spares (docs/architecture.md §5, "Proofs"). Measured on the
        examples' axially symmetric objects (torus, cylinder) at their tightest separation, proofs used up the
        default 30 s where the planner's trials took 1.5 to 6.8 s (README, "Proven cages"), so ``auto`` leaves
        them out.
        """
        if self.enabled != "auto":
            return bool(self.enabled)
        return cage.object_spec.shape.kind == "sphere"


@dataclass(frozen=True)
class ToleranceSettings:
    """Absolute tolerances in config units; ``None`` means relative to the object size."""

    contact: float | None = None
    margin: float | None = None
    clearance_floor: float | None = None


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
    """One cage entry, parsed: its type's parameters plus what to search.

    Loading a config stops here. The family (hull pairs, holes, FCL contacts,
    analytic references) is built on the first use of :attr:`family`, or for
    every cage at once by :meth:`Config.build`, which lists every build
    problem together.

    Attributes
    ----------
    name, type, object : str
    path : str
        The entry's key path (``cages[2]``).
    params : CageParams
        The type's parsed keys (:mod:`cageplan.cages`).
    object_spec : ObjectSpec
    object_pose : (4, 4) float
    environment : tuple of BodySpec
    requested : SeparationSpec
        The separations as written (``above_contact`` ones are still relative).
    search : str
        ``"sweep"`` or ``"bisect"``.
    planner : PlannerSettings
    tolerances : ToleranceSettings
    proof : ProofConfig
    config_hash : str
        Hash of everything that determines this cage's answers.
    source : str
        The config file, for error messages.
    """

    name: str
    type: str
    object: str
    path: str
    params: object
    object_spec: ObjectSpec
    object_pose: np.ndarray
    environment: tuple
    requested: SeparationSpec
    search: str
    planner: PlannerSettings
    tolerances: ToleranceSettings
    config_hash: str
    source: str = "config"
    contact_key: str = "tolerances.contact"  #: where the contact tolerance was set, for its error
    space: str = "se3"  #: ``se3``, or ``planar``: the object moves in x, y and yaw only (planned in SE(2))
    proof: ProofConfig = ProofConfig()

    @functools.cached_property
    def family(self):
        """The cage family ``s -> Scene``, built on first use.

        Raises
        ------
        ConfigError
            A geometric fact that makes this entry unusable, with its key path.
        """
        problems = self.build_problems()
        if problems:
            raise ConfigError(problems, source=self.source)
        return self.__dict__["family"]

    def build_problems(self) -> list:
        """Build the family (once) and return the problems that stopped it (empty: built)."""
        if "family" in self.__dict__:
            return []
        problems = []
        contact = self.tolerances.contact
        if contact is not None:
            half = 0.5 * self.object_spec.shape.thinnest_feature()
            if contact >= half:
                problems.append(
                    f"{self.contact_key}: must be less than half the thinnest "
                    f"feature of object {self.object!r} ({_fmt(half)}): eroded by it, the object would vanish; "
                    f"got {_fmt(contact)}"
                )
                return problems
        try:
            family = CAGE_TYPES[self.type].build(self.params, self.object_spec, self.object_pose, self.environment)
        except ConfigError as exc:
            return list(exc.problems)
        except GeometryError as exc:
            return [f"{self.path}: {exc}"]
        if self.requested.relative and family.contact_separation is None:
            return [
                f"{self.path}.separation.above_contact: cage type {self.type!r} has no contact separation to start from"
            ]
        self.__dict__["family"] = family
        reach = family.separation_range()
        if reach is not None:
            low, high = reach
            outside = [s for s in self.separation.values if not low - 1e-12 <= s <= high + 1e-12]
            if outside:
                del self.__dict__["family"]
                self.__dict__.pop("separation", None)
                return [
                    f"{self.path}.separation: the effectors reach separations from {_fmt(low)} to {_fmt(high)} "
                    f"only, got {_fmt(outside[0])}"
                ]
        return []

    @functools.cached_property
    def separation(self) -> SeparationSpec:
        """The separations to search, absolute (``above_contact`` is resolved by building the family)."""
        if not self.requested.relative:
            return self.requested
        contact = self.family.contact_separation
        return SeparationSpec(
            values=tuple(round(contact + v, 12) for v in self.requested.values), tolerance=self.requested.tolerance
        )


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

    def build(self) -> "Config":
        """Build every cage's family now, and raise one ConfigError listing every build problem.

        Returns
        -------
        config : Config
            ``self``, for chaining (``load_config(path).build()``).
        """
        problems = [problem for cage in self.cages for problem in cage.build_problems()]
        if problems:
            raise ConfigError(problems, source=str(self.path))
        return self

    @property
    def lengths(self):
        """How this config's lengths are shown (:class:`~cageplan.units.LengthDisplay`)."""
        from .units import LengthDisplay

        return LengthDisplay.for_config(self.units, self.display_units)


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
        trials = (
            problems.integer(_join(path, "trials"), raw["trials"], minimum=1, maximum=DEFAULT_LIMITS.trials)
            or base.trials
        )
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


def parse_proof(problems: Problems, path: str, raw, base: ProofConfig) -> ProofConfig:
    if raw is None:
        return base
    raw = problems.mapping(path, raw, ("enabled", "min_cell", "budget_s", "max_cells"))
    if raw is None:
        return base
    values = dict(base.__dict__)
    if "enabled" in raw:
        if isinstance(raw["enabled"], bool) or raw["enabled"] == "auto":
            values["enabled"] = raw["enabled"]
        else:
            problems.add(_join(path, "enabled"), f"must be true, false or auto, got {_fmt(raw['enabled'])}")
    if raw.get("min_cell") is not None:
        values["min_cell"] = problems.number(_join(path, "min_cell"), raw["min_cell"], positive=True)
    if "budget_s" in raw:
        values["budget_s"] = problems.number(_join(path, "budget_s"), raw["budget_s"], positive=True) or base.budget_s
    if "max_cells" in raw:
        values["max_cells"] = (
            problems.integer(_join(path, "max_cells"), raw["max_cells"], minimum=1000, maximum=100_000_000)
            or base.max_cells
        )
    return ProofConfig(**values)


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
            problems.add(
                _join(path, "above_contact"), f"must be [low, high] with 0 <= low <= high, got {_fmt(bracket.tolist())}"
            )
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
TOP_KEYS = ("units", "display_units", "planner", "tolerances", "proof", "definitions", "objects", "cages")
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
    "proof",
    "space",
)
SPACES = ("se3", "planar")


CAGE_NAME = re.compile(r"[A-Za-z0-9._-]+")


def _cage_types() -> dict:
    return CAGE_TYPES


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
    proof = parse_proof(problems, "proof", raw.get("proof"), ProofConfig())

    objects: dict[str, ObjectSpec] = {}
    raw_objects = raw.get("objects", {})
    if isinstance(raw_objects, dict):
        for name, spec in raw_objects.items():
            parsed = parse_object(problems, f"objects.{name}", str(name), spec)
            if parsed is not None:
                objects[name] = parsed
    elif "objects" in raw:
        problems.add("objects", f"must be a mapping of name -> shape, got {_fmt(raw_objects)}")

    cages = []
    raw_cages = raw.get("cages", [])
    if not isinstance(raw_cages, list) or (not raw_cages and "cages" in raw):
        problems.add("cages", f"must be a non-empty list, got {_fmt(raw_cages)}")
        raw_cages = []
    names_seen = set()
    for index, raw_cage in enumerate(raw_cages):
        cage = parse_cage(
            problems,
            f"cages[{index}]",
            raw_cage,
            index,
            objects,
            raw_objects,
            planner,
            tolerances,
            proof,
            source=str(path),
        )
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


def parse_cage(
    problems, path, raw, index, objects, raw_objects, planner, tolerances, proof, source: str = "config"
) -> CageSpec | None:
    cage_types = _cage_types()
    if not isinstance(raw, dict):
        problems.add(path, f"must be a mapping, got {_fmt(raw)}")
        return None
    kind = problems.choice(_join(path, "type"), raw.get("type", "custom"), tuple(cage_types))
    if kind is None:
        return None
    cage_type = cage_types[kind]
    problems.mapping(
        path, raw, COMMON_CAGE_KEYS + cage_type.keys, required=("object", "separation") + cage_type.required
    )
    name = str(raw.get("name", f"cage{index}"))
    if not CAGE_NAME.fullmatch(name):
        # names become file names (plots/<name>.png): no path separators, nothing a shell or a browser trips on
        problems.add(
            _join(path, "name"),
            f"must match [A-Za-z0-9._-]+ (letters, digits, '.', '_', '-'), got {_fmt(raw.get('name'))}",
        )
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
    space = problems.choice(_join(path, "space"), raw.get("space", "se3"), SPACES) or "se3"
    separation = None
    if "separation" in raw:
        separation = parse_separation(
            problems, _join(path, "separation"), raw["separation"], search, raw.get("tolerance")
        )
    cage_planner = parse_planner(problems, _join(path, "planner"), raw.get("planner"), planner)
    cage_tolerances = parse_tolerances(problems, _join(path, "tolerances"), raw.get("tolerances"), tolerances)
    cage_proof = parse_proof(problems, _join(path, "proof"), raw.get("proof"), proof)
    object_pose = parse_pose(problems, _join(path, "object_pose"), raw.get("object_pose"))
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
    # Types validate their keys even without a usable object, so every problem is reported in one go.
    with problems.file_scope() as cage_files:
        params = cage_type.parse(problems, path, raw)
    if params is None or obj is None or separation is None or len(problems.items) > count_before:
        return None
    digest = hashlib.sha256(
        json.dumps(
            {
                "cage": raw,
                "object": raw_objects.get(object_name),
                "planner": cage_planner.__dict__,
                "tolerances": cage_tolerances.__dict__,
                "proof": cage_proof.__dict__,
                # the bytes of every file behind the cage: meshes, effector files, images
                "files": sorted({**(obj.files if obj is not None else {}), **cage_files}.items()),
            },
            sort_keys=True,
            default=str,
        ).encode()
    ).hexdigest()[:16]
    own_contact = isinstance(raw.get("tolerances"), dict) and "contact" in raw["tolerances"]
    return CageSpec(
        name=name,
        type=kind,
        object=str(object_name),
        path=path,
        params=params,
        object_spec=obj,
        object_pose=object_pose,
        environment=tuple(environment),
        requested=separation,
        search=search,
        planner=cage_planner,
        tolerances=cage_tolerances,
        config_hash=digest,
        source=source,
        contact_key=_join(path, "tolerances.contact") if own_contact else "tolerances.contact",
        space=space,
        proof=cage_proof,
    )
