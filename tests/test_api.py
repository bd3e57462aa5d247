"""The Python API: the example runs, escape and verify give the CLI's answers, one source of defaults."""

import os
import re
import subprocess
import sys

import pytest
from conftest import REPO

import cageplan
from cageplan.config import PlannerSettings

# sphere r 10 mm among four pins r 5 mm: escapes for s > (2 * 10 + 2 * 5) / sqrt(2) mm
THRESHOLD_MM = 30 / 2**0.5


def test_the_api_example_runs_and_brackets_the_known_threshold(tmp_path):
    plot = tmp_path / "api.png"
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg")
    done = subprocess.run(
        [sys.executable, str(REPO / "examples" / "api.py"), str(plot)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    assert "s = 25 mm: escaped" in done.stdout
    caged, escaped = map(
        float, re.search(r"caged up to ([\d.]+) mm, certified escape from ([\d.]+) mm", done.stdout).groups()
    )
    assert caged < THRESHOLD_MM < escaped
    assert escaped - caged <= 0.5 + 1e-9  # the bisection tolerance
    assert plot.stat().st_size > 1000


def test_query_defaults_are_the_configs_first_trial():
    planner = PlannerSettings()
    settings = cageplan.QuerySettings()
    assert (settings.planner, settings.time_limit, settings.seed, settings.probes) == (
        planner.names[0],
        planner.time_limit,
        planner.seed,
        planner.probes,
    )
    assert cageplan.default_settings(planner="KPIECE1").planner == "KPIECE1"


def ball_config(**planner):
    from examples_api import CAGE

    return cageplan.load_config(
        {
            "planner": {"name": "RRT", "trials": 1, **planner},
            "objects": {"ball": {"primitive": {"type": "sphere", "radius": 0.01}}},
            "cages": [CAGE],
        }
    )


@pytest.fixture(autouse=True)
def _example_module(monkeypatch):
    monkeypatch.syspath_prepend(str(REPO / "examples"))
    import importlib.util

    spec = importlib.util.spec_from_file_location("examples_api", REPO / "examples" / "api.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setitem(sys.modules, "examples_api", module)


def test_isolated_escape_is_reproducible_whatever_ran_before():
    scene = ball_config().cages[0].family.scene(0.0225)
    settings = cageplan.default_settings(time_limit=5.0, max_checks=20000, probes=False, seed=11)
    first, second = cageplan.escape(scene, settings), cageplan.escape(scene, settings)
    assert first.verdict is second.verdict is cageplan.Verdict.ESCAPED
    assert first.states_checked == second.states_checked
    assert first.path.tolist() == second.path.tolist()


def test_verify_from_python_writes_the_outputs_and_returns_typed_summaries(tmp_path):
    config = ball_config(time_limit=2.0, checks=20000)
    result = cageplan.verify(config, out=tmp_path / "out", workers=1)
    summary = result.summary("ball-pins")
    assert summary.caged_max * 1e3 < THRESHOLD_MM < summary.escape_min * 1e3
    assert (tmp_path / "out" / "summary.json").is_file() and result.out_dir == tmp_path / "out"
    assert len(result.rows) == summary.queries
    with pytest.raises(KeyError, match="no cage 'other'; cages: ball-pins"):
        result.summary("other")


def test_a_bad_mapping_is_a_config_error_with_key_paths():
    with pytest.raises(cageplan.ConfigError) as error:
        cageplan.load_config({"objects": {"ball": {"primitive": {"type": "sphere", "radius": -1}}}, "cages": []})
    assert error.value.problems == [
        "objects.ball.primitive.radius: must be > 0, got -1",
        "cages: must be a non-empty list, got []",
    ]


def test_prove_answers_the_sphere_among_pins_on_both_sides_of_its_threshold():
    """The quickstart's sphere escapes iff s > 50 mm / sqrt(2) = 35.36 mm: proven at 30, not at 38, impossible at 15."""
    family = cageplan.load_config(REPO / "examples" / "quickstart.yaml").cages[0].family
    settings = cageplan.ProofSettings(budget_s=60)
    below, above = cageplan.prove(family.scene(30), settings), cageplan.prove(family.scene(38), settings)  # mm
    assert below.outcome is cageplan.ProofOutcome.PROVEN and below.proven
    assert above.outcome is cageplan.ProofOutcome.NOT_PROVEN and not above.proven
    assert cageplan.prove(family.scene(15), settings).outcome is cageplan.ProofOutcome.INVALID_START
    assert isinstance(below, cageplan.ProofResult) and below.cells > 0 and below.rotation == "none"
