"""Bad inputs: exact messages, all collected, exit code 2, no traceback."""

import textwrap

import pytest

from cageplan.cli import main
from cageplan.config import load_config
from cageplan.errors import ConfigError

PINS = """
units: m
planner: {time_limit: 0.2, trials: 1}
objects:
  ball: {primitive: {type: sphere, radius: 0.02}}
cages:
  - name: pins
    object: ball
    object_pose: {position: [0, 0, 0.02]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 0.005, height: 0.06}, pose: {position: [0, 0, 0.03]}, direction: [1, 0, 0]}
      - {name: pin2, primitive: {type: cylinder, radius: 0.005, height: 0.06}, pose: {position: [0, 0, 0.03]}, direction: [-1, 0, 0]}
    separation: {start: 0.03, stop: 0.04, step: 0.01}
"""


def run_cli(path, capsys, tmp_path):
    code = main(["verify", str(path), "--out", str(tmp_path / "out")])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return code, captured.err


def error_lines(err: str) -> list[str]:
    """The problems listed under the ``error:`` line (progress lines may come before it)."""
    lines = err.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("error: "))
    return [line.strip() for line in lines[head + 1 :]]


def problems_of(text, write_config) -> list[str]:
    with pytest.raises(ConfigError) as error:
        load_config(write_config(textwrap.dedent(text)))
    return error.value.problems


def test_malformed_yaml(write_config, capsys, tmp_path):
    path = write_config("units: m\nobjects: {a: [1, 2}\n")
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert err == (
        f"error: {path}: 1 configuration error\n"
        "  malformed YAML at line 2, column 19: expected ',' or ']', but got '}'\n"
    )


def test_unknown_key_with_did_you_mean(write_config, capsys, tmp_path):
    path = write_config(PINS.replace("trials: 1", "trails: 1"))
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == ["planner.trails: unknown key; did you mean 'trials'?"]


def test_unknown_key_without_close_match_lists_the_keys(write_config):
    problems = problems_of(PINS.replace("units: m", "units: m\ncolour: red"), write_config)
    assert problems == [
        "colour: unknown key; expected one of: units, display_units, planner, tolerances, proof, definitions, objects, "
        "cages"
    ]


def test_missing_mesh_file(write_config, capsys, tmp_path):
    path = write_config(PINS.replace("{primitive: {type: sphere, radius: 0.02}}", "{mesh: meshes/nut.stl}"))
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [f"objects.ball.mesh: mesh file not found: {tmp_path / 'meshes' / 'nut.stl'}"]


def test_non_mesh_file(write_config, capsys, tmp_path):
    (tmp_path / "notes.stl").write_text("this is not a mesh\n")
    path = write_config(PINS.replace("{primitive: {type: sphere, radius: 0.02}}", "{mesh: notes.stl}"))
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [
        f"objects.ball.mesh: not a readable mesh (no triangles found): {tmp_path / 'notes.stl'}"
    ]


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("radius: 0.02}", "radius: 0}", "objects.ball.primitive.radius: must be > 0, got 0"),
        ("radius: 0.02}", "radius: -0.02}", "objects.ball.primitive.radius: must be > 0, got -0.02"),
        (
            "extents: [0.4, 0.4, 0.02]",
            "extents: [0.4, 0, 0.02]",
            "cages[0].environment[0].primitive.extents: every value must be > 0, got [0.4, 0, 0.02]",
        ),
    ],
)
def test_zero_or_negative_size(write_config, capsys, tmp_path, old, new, message):
    code, err = run_cli(write_config(PINS.replace(old, new, 1)), capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [message]


def test_empty_separation_range(write_config, capsys, tmp_path):
    path = write_config(PINS.replace("{start: 0.03, stop: 0.04, step: 0.01}", "{start: 0.05, stop: 0.04, step: 0.01}"))
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == ["cages[0].separation: empty range: start 0.05 > stop 0.04"]


def test_negative_step(write_config):
    problems = problems_of(PINS.replace("step: 0.01}", "step: -0.01}"), write_config)
    assert problems == ["cages[0].separation.step: must be > 0, got -0.01"]


def test_unknown_planner(write_config, capsys, tmp_path):
    code, err = run_cli(write_config(PINS.replace("time_limit: 0.2", "name: RRTx, time_limit: 0.2")), capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [
        "planner.name: unknown planner 'RRTx'; available: AORRTC, BFMT, BITstar, BKPIECE1, FMT, InformedRRTstar, "
        "KPIECE1, LBKPIECE1, RRT, RRTConnect, RRTstar, SORRTstar"
    ]


def test_hanging_planner_is_refused_with_the_reason(write_config):
    problems = problems_of(PINS.replace("time_limit: 0.2", "name: PRM, time_limit: 0.2"), write_config)
    assert problems == [
        "planner.name: planner 'PRM' is not supported: it hung with a Python validity checker (roadmap grown in a "
        "second thread); available: AORRTC, BFMT, BITstar, BKPIECE1, FMT, InformedRRTstar, KPIECE1, LBKPIECE1, RRT, "
        "RRTConnect, RRTstar, SORRTstar"
    ]


def test_non_unit_quaternion_and_wrong_length_vectors(write_config, capsys, tmp_path):
    text = PINS.replace("{position: [0, 0, 0.02]}", "{position: [0, 0.02], quaternion: [1, 1, 0, 0]}")
    text = text.replace("direction: [1, 0, 0]}", "direction: [1, 0]}")
    code, err = run_cli(write_config(text), capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [
        "cages[0].object_pose.position: must be a list of 3 numbers, got [0, 0.02]",
        "cages[0].object_pose.quaternion: must be a unit quaternion [w, x, y, z], got norm 1.41421",
        "cages[0].effectors[0].direction: must be a list of 3 numbers, got [1, 0]",
    ]


def test_every_error_is_collected_before_exiting(write_config, capsys, tmp_path):
    text = PINS.replace("trials: 1", "trials: 0").replace("radius: 0.02}", "radius: -1}")
    text = text.replace("object: ball", "object: bal").replace("step: 0.01}", "step: 0}")
    code, err = run_cli(write_config(text), capsys, tmp_path)
    assert code == 2
    assert err.splitlines()[0].endswith("4 configuration errors")
    assert error_lines(err) == [
        "planner.trials: must be an integer from 1 to 1000, got 0",
        "objects.ball.primitive.radius: must be > 0, got -1",
        "cages[0].object: unknown object 'bal'; did you mean 'ball'?",
        "cages[0].separation.step: must be > 0, got 0",
    ]


def test_object_penetrating_at_every_separation_is_a_config_error(write_config, capsys, tmp_path):
    path = write_config(PINS.replace("{start: 0.03, stop: 0.04, step: 0.01}", "{values: [0.0, 0.01]}"))
    code, err = run_cli(path, capsys, tmp_path)
    assert code == 2
    assert error_lines(err) == [
        "cages[0] (pins): invalid_start at every separation (0, 0.01): object 'ball' penetrates 'pin1', 'pin2' at "
        "the start pose (deeper than the contact tolerance 2e-05)"
    ]


def test_probes_must_be_a_boolean(write_config):
    problems = problems_of(PINS.replace("trials: 1}", "trials: 1, probes: 'yes'}"), write_config)
    assert problems == ["planner.probes: must be true or false, got 'yes'"]


def test_check_budget_must_be_a_positive_integer(write_config):
    problems = problems_of(PINS.replace("trials: 1}", "trials: 1, checks: 0}"), write_config)
    assert problems == ["planner.checks: must be >= 1, got 0"]
