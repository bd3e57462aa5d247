"""Hostile input: every user mistake is exit 2 with an exact message naming the key, the value and the limit."""

import json
import textwrap

import pytest

from cageplan.cli import main

BASE = """
units: m
planner: {time_limit: 0.2, trials: 1}
objects:
  ball: {primitive: {type: sphere, radius: 0.02}}
cages:
  - name: pins
    object: ball
    object_pose: {position: [0, 0, 0.02]}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 0.005, height: 0.06}, pose: {position: [0, 0, 0.03]}, direction: [1, 0, 0]}
    separation: {start: 0.03, stop: 0.04, step: 0.01}
"""

# Eight levels of ten: 10^8 leaves from a dozen lines.
BOMB = "\n".join(
    ["definitions:", '  l0: &l0 ["x", "x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    + [f"  l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 10)}]" for i in range(1, 8)]
)


def verify_errors(tmp_path, capsys, text: str, *extra) -> tuple[int, str]:
    path = tmp_path / "config.yaml"
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    code = main(["verify", str(path), "--out", str(tmp_path / "out"), *extra])
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal failure" not in err
    return code, err


def one_problem(err: str) -> str:
    head, *lines = err.splitlines()
    assert head.endswith("1 configuration error"), err
    assert len(lines) == 1, err
    return lines[0].strip()


@pytest.mark.parametrize("where", ["units", "cage name", "analytic"])
def test_a_yaml_alias_bomb_is_refused_before_it_expands(tmp_path, capsys, where):
    text = BASE
    if where == "units":
        text = text.replace("units: m", "units: *l7")
    elif where == "cage name":
        text = text.replace("name: pins", "name: *l7")
    else:
        text = text.replace("    separation: {start", "    analytic: {escape_threshold: *l7}\n    separation: {start")
    code, err = verify_errors(tmp_path, capsys, BOMB + text)
    assert code == 2
    assert one_problem(err) == (
        "definitions.l5: expands to 1111111 YAML nodes through aliases (*name), more than the limit of 200000; "
        "expected a config without alias bombs"
    )


@pytest.mark.parametrize(
    "change, message",
    [
        (("trials: 1}", "trials: 1000000000}"), "planner.trials: must be an integer from 1 to 1000, got 1000000000"),
        (
            ("step: 0.01}", "step: 1.0e-300}"),
            "cages[0].separation.step: gives 1e+298 separations, more than the limit of 10000; "
            "expected a step of at least 1.0001e-06, got 1e-300",
        ),
        (
            ("step: 0.01}", "step: 1e-3}"),
            "cages[0].separation.step: must be a number, got '1e-3' (YAML reads 1e-3 as text; write it with a dot, "
            "e.g. 1.0e-3)",
        ),
        (
            ("trials: 1}", "trials: 1, seed: 4294967296}"),
            "planner.seed: must be an integer from 1 to 4294967295, got 4294967296",
        ),
        (("trials: 1}", "trials: 1, seed: -1}"), "planner.seed: must be an integer from 1 to 4294967295, got -1"),
        (
            ("trials: 1}", "trials: 3, seed: 4294967295}"),
            "planner.seed: seed + trials - 1 must be <= 4294967295 (OMPL seeds are unsigned 32-bit), got 4294967295 + 3 - 1",
        ),
        (
            ("name: pins", "name: ../../x"),
            "cages[0].name: must match [A-Za-z0-9._-]+ (letters, digits, '.', '_', '-'), got '../../x'",
        ),
        (
            ("name: pins", "name: 'a b'"),
            "cages[0].name: must match [A-Za-z0-9._-]+ (letters, digits, '.', '_', '-'), got 'a b'",
        ),
        (("name: pins", "name: '..'"), "cages[0].name: must not be '..', which names a folder"),
        (
            ("trials: 1}", "trials: 1}\ntolerances: {contact: 0.05}"),
            "tolerances.contact: must be less than half the thinnest feature of object 'ball' (0.02): "
            "eroded by it, the object would vanish; got 0.05",
        ),
        (
            ("trials: 1}", "trials: 1, trials: 2}"),
            "line 3, column 39: duplicate key 'trials' (first at line 3); expected each key once",
        ),
        (
            ("    object: ball\n", "    object: ball\n    object: ball\n"),
            "line 9, column 5: duplicate key 'object' (first at line 8); expected each key once",
        ),
    ],
)
def test_bad_config_values_have_exact_messages(tmp_path, capsys, change, message):
    old, new = change
    assert old in BASE
    code, err = verify_errors(tmp_path, capsys, BASE.replace(old, new, 1))
    assert code == 2
    assert one_problem(err) == message


def test_a_config_that_is_not_utf8_names_the_byte(tmp_path, capsys):
    code, err = verify_errors(tmp_path, capsys, b"units: m\n# caf\xe9\n")
    assert code == 2
    assert one_problem(err) == "not UTF-8 text: byte 0xe9 at line 2 (offset 14); save the file as UTF-8"


def test_a_config_path_that_is_a_directory(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the default --out is results/<config stem> here
    config = tmp_path / "configs"
    config.mkdir()
    assert main(["verify", str(config)]) == 2
    assert capsys.readouterr().err == (
        f"error: {config}: 1 configuration error\n  {config}: is a directory, expected a YAML file\n"
    )
    assert not (tmp_path / "results").exists()  # a refused config leaves no output folder behind


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["holes", "x.png", "--pixels-per-metre", "nan"],
            "argument --pixels-per-metre: must be a finite number, got 'nan'",
        ),
        (
            ["holes", "x.png", "--pixels-per-metre", "1", "--origin", "0", "inf"],
            "argument --origin: must be a finite number, got 'inf'",
        ),
        (["pairs", "x.stl", "--scale=-inf"], "argument --scale: must be a finite number, got '-inf'"),
        (["fourpin", "place", "x.stl", "--opening", "nan"], "argument --opening: must be a finite number, got 'nan'"),
        (["fourpin", "width", "x.stl", "--steps", "0"], "argument --steps: must be >= 1, got '0'"),
        (["verify", "x.yaml", "--max-queries", "ten"], "argument --max-queries: must be a whole number, got 'ten'"),
    ],
)
def test_non_finite_or_malformed_cli_numbers_are_usage_errors(capsys, argv, message):
    assert main(argv) == 2
    assert capsys.readouterr().err.splitlines()[-1].endswith(f"error: {message}")


def test_fourpin_refuses_overlapping_pins_and_oversized_grids(capsys):
    assert main(["fourpin", "place", "x.stl", "--opening", "0.001", "--pin-radius", "0.003"]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        "  --opening: the pins would overlap (gap between neighbouring pins -0.00529289); expected an opening greater "
        "than 0.00848528 for --pin-radius 0.003 and --ratio 1, got 0.001\n"
    )
    assert main(["fourpin", "width", "x.stl", "--steps", "100000"]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n  --steps: must be from 2 to 400, got 100000\n"
    )
    assert (
        main(["fourpin", "region", "x.stl", "--opening", "0.05", "--steps", "400", "--yaws", "400", "--offsets", "400"])
        == 2
    )
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        "  --steps, --yaws, --offsets: the placement grid has 400^2 x 400 x 400 = 25600000000 cells, "
        "more than the limit of 50000000\n"
    )


PLAN = """
robot: {robot}
cage: {{config: {config}, name: pins, summary: summary.json}}
effector_links: [fingertip_left, fingertip_right]
initial: {initial}
"""


def test_plan_refuses_nan_joints_and_a_malformed_summary(tmp_path, capsys):
    from conftest import REPO

    robot = REPO / "robots" / "arm7_gripper.urdf"
    config = tmp_path / "cage.yaml"
    config.write_text(textwrap.dedent(BASE))
    plan = tmp_path / "plan.yaml"
    plan.write_text(PLAN.format(robot=robot, config=config, initial="[0, .nan, 0]"))
    assert main(["plan", str(plan), "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err == (
        f"error: {plan}: 1 configuration error\n  initial: must be a list of finite joint values, got [0, nan, 0]\n"
    )
    plan.write_text(PLAN.format(robot=robot, config=config, initial="[0, 0, 0, 0, 0, 0, 0, 0, 0]"))
    (tmp_path / "summary.json").write_text('{"cages": 3}')
    assert main(["plan", str(plan), "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err == (
        "error: plan: 1 configuration error\n"
        f"  cage.summary: {tmp_path / 'summary.json'} is not a summary.json written by cageplan verify "
        '(TypeError: \'int\' object is not iterable); expected {"cages": [{"cage": ..., "caged_max": ...}, ...]}\n'
    )
    (tmp_path / "summary.json").write_text(json.dumps({"cages": [{"cage": "pins", "caged_max": "wide"}]}))
    assert main(["plan", str(plan), "--out", str(tmp_path / "out")]) == 2
    assert "(ValueError: caged_max of 'pins' is 'wide')" in capsys.readouterr().err


def test_an_object_placed_far_from_its_cage_escapes_with_no_motion_and_a_bounded_budget(tmp_path):
    from cageplan.config import load_config
    from cageplan.query import Finder, QuerySettings, Verdict, run_query

    path = tmp_path / "far.yaml"
    path.write_text(BASE.replace("position: [0, 0, 0.02]", "position: [1000000, 0, 0.02]"))
    scene = load_config(path).cages[0].family.scene(0.03)
    result = run_query(scene, QuerySettings(planner="RRT", time_limit=0.5, max_checks=2000, probes=True))
    assert result.verdict is Verdict.ESCAPED and result.found_by is Finder.START
    assert result.states_checked < 100  # the start checks only: no probe or planner ran
    assert result.message.startswith("the start is already outside the cage: 1e+06 from the effectors' centre")


def test_a_start_resting_on_weakly_eroded_blades_can_still_escape():
    # The parametric closed scissors' blades are so sharp that their sound erosion lifts the resting mesh only
    # 0.05 delta off the table, just under the default clearance floor: every path would fail at its first state
    # unless the floor yields to the start. With the tip 2 mm above the 6 mm handle band the scissors slide out.
    from conftest import REPO

    from cageplan.config import load_config
    from cageplan.query import QuerySettings, Verdict, run_query

    cage = next(
        c for c in load_config(REPO / "examples" / "scissors.yaml").cages if c.name == "parametric-closed-2-fingers"
    )
    settings = QuerySettings(planner="RRT", time_limit=5.0, max_checks=20000, probes=True)
    result = run_query(cage.family.scene(0.008), settings)
    assert result.verdict is Verdict.ESCAPED, result.message
    assert result.clearance_floor < 5e-5 * cage.family.scene(0.008).object_radius  # below the default floor
