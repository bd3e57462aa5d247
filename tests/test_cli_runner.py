"""End to end: the batch runner, outputs, determinism, resume, clean stderr."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from cageplan.cli import main
from cageplan.config import load_config
from cageplan.runner import Runner, read_rows

TORUS = """
units: m
planner: {{name: [RRT, RRTConnect], time_limit: 30.0, checks: {checks}, trials: 2, seed: 5}}
objects:
  ring: {{primitive: {{type: torus, major_radius: 0.04, minor_radius: 0.008}}}}
cages:
  - name: ring
    object: ring
    object_pose: {{position: [0, 0, 0.008]}}
    environment:
      - {{name: table, primitive: {{type: box, extents: [0.4, 0.4, 0.02]}}, pose: {{position: [0, 0, -0.01]}}}}
    effectors:
      - {{name: finger, primitive: {{type: cylinder, radius: 0.004, height: 0.15}}, pose: {{position: [0, 0, 0.075]}}, direction: [0, 0, 1]}}
      - {{name: palm, primitive: {{type: box, extents: [0.3, 0.3, 0.01]}}, pose: {{position: [0, 0, 0.155]}}}}
    analytic: {{escape_threshold: 0.016}}
    separation: {separation}
    search: {search}
"""


def torus_config(write_config, separation="{values: [0.012, 0.022]}", search="sweep", checks=60000, name="ring.yaml"):
    # A budget of validity checks gives the same rows on a quiet machine and a loaded one: the planner's escapes at
    # 0.022 take 14,000 checks; the 30 s time limit only caps a slow machine.
    return write_config(TORUS.format(separation=separation, search=search, checks=checks), name)


def test_verify_writes_every_output(write_config, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["verify", str(torus_config(write_config)), "--out", str(out), "--workers", "2"])
    captured = capsys.readouterr()
    assert code == 0
    for name in (
        "queries.jsonl",
        "queries.csv",
        "summary.csv",
        "summary.json",
        "summary.md",
        "config.resolved.yaml",
        "provenance.json",
        "plots/ring.png",
    ):
        assert (out / name).is_file(), name
    with open(out / "summary.csv") as handle:
        summary = list(csv.DictReader(handle))
    assert list(summary[0])[:9] == [
        "cage",
        "object",
        "type",
        "units",
        "contact_separation",
        "caged_max",
        "escape_min",
        "queries",
        "time_s",
    ]
    assert summary[0]["caged_max"] == "0.012" and summary[0]["escape_min"] == "0.022"
    assert summary[0]["contact_separation"] == ""  # unknown for this cage: empty, not "None"
    with open(out / "queries.csv") as handle:
        queries = list(csv.DictReader(handle))
    assert list(queries[0])[:9] == [
        "cage",
        "object",
        "separation",
        "trial",
        "seed",
        "planner",
        "verdict",
        "time_s",
        "states_checked",
    ]
    assert [q["verdict"] for q in queries] == ["no_escape_found"] * 2 + ["escaped"] * 2
    assert "slab" not in queries[0] and "slab_z" in queries[0]  # a nested record spreads into its own columns
    assert {q["planner"] for q in queries} == {"RRT", "RRTConnect"}
    document = json.loads((out / "summary.json").read_text())
    assert document["cages"][0]["verdicts"] == {"0.012": "no_escape_found", "0.022": "escaped"}
    assert document["provenance"]["packages"]["ompl"]
    markdown = (out / "summary.md").read_text()
    assert "| ring | ring | custom | — | 12.00 | 22.00 | yes | 4 |" in markdown  # metres shown in mm
    assert "| 12.00 | no_escape_found |\n| 22.00 | escaped |" in markdown
    assert "![ring](plots/ring.png)" in markdown
    assert (
        "12.00" in captured.out and "[4/4 100%" in captured.err and "escaped 2, caged 2, uncertified 0" in captured.err
    )
    import yaml

    resolved = yaml.safe_load((out / "config.resolved.yaml").read_text())
    assert resolved["cages"][0]["planner"] == {
        "names": ["RRT", "RRTConnect"],
        "time_limit": 30.0,
        "checks": 60000,
        "trials": 2,
        "seed": 5,
        "resolution": None,
        "probes": True,
    }


def test_bisection_brackets_the_tube_diameter(write_config, tmp_path):
    config = load_config(
        torus_config(write_config, separation="{start: 0.010, stop: 0.024, step: 0.002}", search="bisect")
    )
    summaries, rows = Runner(config, tmp_path / "bisect", workers=2).run()
    summary = summaries[0]
    assert 0.016 <= summary.escape_min <= 0.0195
    assert summary.caged_max < summary.escape_min
    assert summary.escape_min - summary.caged_max <= 0.014 / 64 + 1e-12
    assert summary.monotone


def comparable(rows):
    """Everything but timings; a run's budget-limited counts too when no escape was found."""
    keep = []
    for row in (r.to_dict() for r in rows):
        item = {k: row[k] for k in ("cage", "separation", "trial", "seed", "planner", "verdict", "found_by")}
        if row["verdict"] == "escaped":
            item.update(states_checked=row["states_checked"], path_length=round(row["path_length"], 12))
        keep.append(item)
    return keep


def test_same_config_and_seed_give_the_same_rows(write_config, tmp_path):
    config = load_config(torus_config(write_config, separation="{values: [0.012, 0.021, 0.024]}"))
    _, first = Runner(config, tmp_path / "a", workers=2).run()
    _, second = Runner(config, tmp_path / "b", workers=1).run()
    assert comparable(first) == comparable(second)
    assert any(row.verdict.value == "escaped" for row in first)


def cli(*args, **kwargs):
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    return subprocess.Popen(
        [sys.executable, "-m", "cageplan", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        **kwargs,
    )


def test_resume_after_a_kill_loses_nothing_and_redoes_nothing(write_config, tmp_path):
    path = torus_config(write_config, separation="{values: [0.010, 0.011, 0.012, 0.013, 0.014]}", checks=40000)
    out = tmp_path / "out"
    rows_file = out / "queries.jsonl"
    process = cli("verify", str(path), "--out", str(out), "--workers", "1", start_new_session=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not rows_file.is_file() or len(read_rows(rows_file)) < 3):
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    before = read_rows(rows_file)
    assert 3 <= len(before) < 10
    resumed = cli("verify", str(path), "--out", str(out), "--workers", "2", "--resume", "-v")
    stdout, stderr = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, stderr
    after = read_rows(rows_file)
    keys = [(r.separation, r.trial) for r in after]
    assert len(keys) == 10 and len(set(keys)) == 10  # nothing lost, nothing done twice
    assert after[: len(before)] == before  # finished rows kept as they were
    assert f"({len(before)} resumed)" in stdout
    assert stderr.count("(resumed)") == len(before)
    assert json.loads((out / "provenance.json").read_text())["queries_resumed"] == len(before)


def test_stderr_is_free_of_nanobind_leak_lines(write_config, tmp_path):
    process = cli("verify", str(torus_config(write_config, separation="{values: [0.022]}")), "--out", str(tmp_path))
    stdout, stderr = process.communicate(timeout=300)
    assert process.returncode == 0, stderr
    assert "leaked" not in stderr
    assert "escaped" in stderr


def test_help_exits_cleanly():
    process = cli("--help")
    stdout, stderr = process.communicate(timeout=60)
    assert process.returncode == 0
    assert "verify" in stdout and stderr == ""


def test_config_error_exit_code_from_the_console(write_config, tmp_path):
    path = torus_config(write_config).with_name("ring.yaml")
    path.write_text(path.read_text().replace("trials: 2", "trials: two"))
    process = cli("verify", str(path), "--out", str(tmp_path))
    stdout, stderr = process.communicate(timeout=60)
    assert process.returncode == 2
    assert stderr == f"error: {path}: 1 configuration error\n  planner.trials: must be an integer, got 'two'\n"
