"""The architecture's promises: imports flow one way, loading a config computes no geometry, records are typed."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import numpy as np
import pytest

import cageplan
from cageplan.bisection import bisect_transition, step_until_fails
from cageplan.cages import CAGE_TYPES, CageType, build_cage
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import Verdict
from cageplan.rows import QueryRow

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "cageplan"
EXAMPLES = REPO / "examples"
EFFECTORS = REPO / "effectors"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _import_graph() -> dict[str, set[str]]:
    """Module -> the cageplan modules it imports anywhere in its text (function-local imports included).

    Importing ``a.b.c`` also runs the packages ``a.b`` and ``a``, so those count as imported too
    (except for a module of that package, whose package is already running).
    """
    modules = {_module_name(path): path for path in PACKAGE.rglob("*.py")}
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        targets = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module != "__future__":
                if node.level:
                    base = package.split(".")
                    base = base[: len(base) - (node.level - 1)]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                for alias in node.names:
                    candidate = f"{target}.{alias.name}"
                    targets.add(candidate if candidate in modules else target)
            elif isinstance(node, ast.Import):
                targets.update(alias.name for alias in node.names)
        # a package's own modules run inside it: their implicit import of it is not a dependency
        ancestors = {".".join(name.split(".")[:k]) for k in range(1, name.count(".") + 1)}
        closed = set()
        for target in targets:
            parts = target.split(".")
            closed.update(".".join(parts[:k]) for k in range(1, len(parts) + 1))
        graph[name] = {t for t in closed if t in modules and t != name and (t not in ancestors or t in targets)}
    return graph


def _cycles(graph) -> list[list[str]]:
    """Every elementary cycle (Johnson's algorithm via networkx)."""
    import networkx as nx

    return list(nx.simple_cycles(nx.DiGraph([(a, b) for a, targets in graph.items() for b in targets])))


def test_the_import_graph_has_no_cycle():
    graph = _import_graph()
    assert "cageplan.schema" in graph["cageplan.config"]  # the graph sees imports
    assert "cageplan.cages" in graph["cageplan.config"]
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_a_planted_cycle():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert sorted(map(sorted, _cycles(graph))) == [["a", "b", "c"]]


def test_schema_and_the_cage_types_import_no_config():
    graph = _import_graph()
    leaf_side = ["cageplan.schema"] + [m for m in graph if m.startswith("cageplan.cages")]
    for module in leaf_side:
        assert "cageplan.config" not in graph[module], module
        assert "cageplan.runner" not in graph[module], module
    assert not any(m.startswith("cageplan.runner") for m in graph["cageplan.report.outputs"])


@pytest.fixture
def no_geometry(monkeypatch):
    """Make every geometry entry point of the cage builders fail loudly."""
    import fcl

    def refuse(*args, **kwargs):
        raise AssertionError("geometry ran while loading a config")

    for name in ("collide", "distance", "CollisionObject"):
        monkeypatch.setattr(fcl, name, refuse)
    for module, name in (
        ("cageplan.cages.pairs", "element_pairs"),
        ("cageplan.cages.ring", "top_view"),
        ("cageplan.cages.ring", "through_holes"),
        ("cageplan.cages.four_pin", "projection_grid"),
        ("cageplan.geometry.decompose", "decompose"),
        ("cageplan.soft", "soft_contact_max"),
    ):
        monkeypatch.setattr(f"{module}.{name}", refuse)


@pytest.mark.parametrize("name", ["curved_effectors.yaml", "four_pin.yaml", "scissors.yaml", "soft_grasp.yaml"])
def test_loading_a_config_computes_no_geometry(no_geometry, name):
    config = load_config(EXAMPLES / name)
    assert config.cages
    for cage in config.cages:
        assert "family" not in cage.__dict__  # nothing built yet
    with pytest.raises(AssertionError, match="geometry ran"):
        config.cages[0].family  # building is where the geometry is


def test_build_problems_of_every_cage_come_in_one_error(write_config):
    cup, plate = EFFECTORS / "hemispherical_cup.yaml", EFFECTORS / "plate.yaml"
    text = f"""
units: m
objects:
  cube: {{primitive: {{type: box, extents: [0.04, 0.04, 0.04]}}}}
  ball: {{primitive: {{type: sphere, radius: 0.02}}}}
cages:
  - name: no-pair
    type: vertex-face
    object: ball
    effectors: [{cup}, {plate}]
    separation: {{values: [0.05]}}
  - name: out-of-range
    type: vertex-vertex
    object: cube
    pair: 99
    effectors: [{cup}, {cup}]
    separation: {{values: [0.07]}}
"""
    config = load_config(write_config(text))  # parses: both entries are well-formed
    with pytest.raises(ConfigError) as error:
        config.build()
    problems = error.value.problems
    assert len(problems) == 2
    assert problems[0] == "cages[0].type: object 'ball' has no vertex-face pair on its convex hull"
    assert problems[1].startswith("cages[1].pair: object 'cube' has ") and problems[1].endswith(", got 99")


def test_every_registry_entry_is_a_cage_type():
    assert set(CAGE_TYPES) == {
        "custom", "soft", "ring", "vertex-vertex", "vertex-face", "edge-edge", "four-pin", "robots", "jaws", "hand"
    }  # fmt: skip
    for name, entry in CAGE_TYPES.items():
        assert isinstance(entry, CageType), name
        assert entry.name == name


def test_build_cage_from_python_matches_the_config(write_config):
    gripper = EFFECTORS / "four_pin_gripper.yaml"
    cube = cageplan.Shape.primitive("box", extents=[0.03, 0.02, 0.01])
    family = build_cage("four-pin", cube, gripper_file=str(gripper), gripper={"x": 0.0, "y": 0.0, "yaw": 0.0})
    text = f"""
units: m
objects:
  plate: {{primitive: {{type: box, extents: [0.03, 0.02, 0.01]}}}}
cages:
  - name: pins
    type: four-pin
    object: plate
    gripper_file: {gripper}
    gripper: {{x: 0.0, y: 0.0, yaw: 0.0}}
    separation: {{values: [0.05]}}
"""
    from_config = load_config(write_config(text)).cages[0].family
    assert family.analytic == pytest.approx(from_config.analytic)
    assert [b.pose.tolist() for b in family.effectors_at(0.05)] == [
        b.pose.tolist() for b in from_config.effectors_at(0.05)
    ]


def test_build_cage_errors_name_the_keyword():
    cube = cageplan.Shape.primitive("box", extents=[0.03, 0.02, 0.01])
    with pytest.raises(ConfigError) as error:
        build_cage("four-pin", cube, gripper_fle="x.yaml", tilt_range=-1)
    assert error.value.problems == [
        "four-pin.gripper_fle: unknown key; did you mean 'gripper_file'?",
        "four-pin.gripper_file: required key is missing",
        "four-pin.tilt_range: must be > 0, got -1",
    ]
    with pytest.raises(ConfigError) as error:
        build_cage("four_pin", cube)
    assert error.value.problems == [
        "type: must be one of custom, soft, ring, vertex-vertex, vertex-face, edge-edge, four-pin, robots, jaws, "
        "hand, got 'four_pin'"
    ]


def test_query_rows_round_trip_and_read_older_rows():
    row = QueryRow(
        cage="c", object="o", separation=0.02, trial=1, seed=7, planner="RRT", verdict=Verdict.ESCAPED,
        min_clearance=float("nan"), path=[[0, 0, 0, 1, 0, 0, 0]], config_hash="abc",
    )  # fmt: skip
    line = json.loads(json.dumps(row.to_dict()))
    assert line["verdict"] == "escaped" and line["min_clearance"] is None
    assert list(line)[:7] == ["cage", "object", "separation", "trial", "seed", "planner", "verdict"]
    assert list(line)[-1] == "config_hash"
    again = QueryRow.from_dict(line)
    assert again == QueryRow(**{**row.__dict__, "min_clearance": None})
    assert again.key == ("c", "0.02", 1, 7, "abc")
    older = {k: line[k] for k in ("cage", "object", "separation", "trial", "seed", "planner", "verdict", "config_hash")}
    older["retired_field"] = 3  # a key this version does not know
    typed = QueryRow.from_dict(older)
    assert typed.slab is None and typed.path is None and typed.verdict is Verdict.ESCAPED


def test_bisect_transition_finds_a_known_threshold():
    transition = bisect_transition(lambda x: x * x < 2.0, 0.0, 2.0, 1e-9)
    assert transition.holds < np.sqrt(2.0) <= transition.fails
    assert transition.fails - transition.holds <= 1e-9
    downward = bisect_transition(lambda x: x > 1.25, 4.0, 0.0, 1e-6)  # either order
    assert downward.fails <= 1.25 < downward.holds
    with pytest.raises(ValueError, match="^bisect_transition: tolerance must be > 0, got 0$"):
        bisect_transition(lambda x: True, 0.0, 1.0, 0)


def test_step_until_fails_brackets_or_gives_up():
    bracket = step_until_fails(lambda x: x < 1.0, 0.0, 0.3, 10.0)
    assert (bracket.holds, bracket.fails) == pytest.approx((0.9, 1.2))
    doubling = step_until_fails(lambda x: x < 5.0, 0.0, 1.0, 100.0, growth=2.0)
    assert (doubling.holds, doubling.fails) == (3.0, 7.0)
    assert step_until_fails(lambda x: True, 0.0, 1.0, 5.0) is None
