"""Checkpoints never give wrong tables or lose rows: hashes of read files, refusal to empty, lock, repair, signals."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import trimesh

from cageplan.checkpoint import Checkpoint, read_checkpoint
from cageplan.cli import main
from cageplan.config import load_config
from cageplan.runner import Runner, read_rows

REPO = Path(__file__).resolve().parents[1]

# A ball mesh among four pins between a table and a lid: escapes iff the pin gap 2 s / sqrt(2) - 2 r exceeds its diameter.
MESH_PINS = """
units: m
planner: {{name: RRT, time_limit: 2.0, checks: 4000, trials: 1, seed: 3}}
objects:
  ball: {{mesh: ball.stl}}
cages:
  - name: pins
    object: ball
    object_pose: {{position: [0, 0, 0.0]}}
    environment:
      - {{name: table, primitive: {{type: box, extents: [0.4, 0.4, 0.02]}}, pose: {{position: [0, 0, -0.031]}}}}
      - {{name: lid, primitive: {{type: box, extents: [0.4, 0.4, 0.02]}}, pose: {{position: [0, 0, 0.031]}}}}
    effectors:
{pins}
    separation: {{values: [{values}]}}
"""


def pins_text(radius=0.005):
    lines = []
    for x, y in ((1, 0), (0, 1), (-1, 0), (0, -1)):
        lines.append(
            f"      - {{name: pin{x}{y}, primitive: {{type: cylinder, radius: {radius}, height: 0.2}}, "
            f"pose: {{position: [0, 0, 0]}}, direction: [{x}, {y}, 0]}}"
        )
    return "\n".join(lines)


def write_ball(path: Path, radius: float) -> None:
    trimesh.creation.icosphere(subdivisions=2, radius=radius).export(path)


def ball_config(tmp_path, radius=0.02, values="0.034"):
    write_ball(tmp_path / "ball.stl", radius)
    path = tmp_path / "pins.yaml"
    path.write_text(MESH_PINS.format(pins=pins_text(), values=values))
    return path


def test_resume_after_the_mesh_file_changed_reruns_instead_of_reusing(tmp_path, capsys):
    # pins at s = 0.034 leave a gap 2 * 0.034 / sqrt(2) - 0.01 = 0.038: caged for a 20 mm ball, not for a 15 mm one
    path = ball_config(tmp_path, radius=0.02)
    out = tmp_path / "out"
    assert main(["verify", str(path), "--out", str(out), "--no-plots"]) == 0
    assert [r.verdict.value for r in read_rows(out / "queries.jsonl")] == ["no_escape_found"]
    first_hash = load_config(path).cages[0].config_hash
    write_ball(tmp_path / "ball.stl", 0.015)  # same YAML text, other bytes behind it
    assert load_config(path).cages[0].config_hash != first_hash
    capsys.readouterr()
    assert main(["verify", str(path), "--out", str(out), "--no-plots", "--resume"]) == 0
    captured = capsys.readouterr()
    assert "1 rows of another config ignored" in captured.err
    document = json.loads((out / "summary.json").read_text())
    assert document["cages"][0]["escape_min"] == 0.034
    provenance = json.loads((out / "provenance.json").read_text())
    ball = str((tmp_path / "ball.stl").resolve())
    assert provenance["files"][ball] == __import__("hashlib").sha256((tmp_path / "ball.stl").read_bytes()).hexdigest()


def test_a_run_without_resume_refuses_to_empty_a_checkpoint(tmp_path, capsys):
    path = ball_config(tmp_path)
    out = tmp_path / "out"
    assert main(["verify", str(path), "--out", str(out), "--no-plots"]) == 0
    before = (out / "queries.jsonl").read_text()
    capsys.readouterr()
    assert main(["verify", str(path), "--out", str(out), "--no-plots"]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  --out: {out / 'queries.jsonl'} already holds 1 rows of an earlier run; "
        "rerun with --resume to continue it, or with --overwrite to start again\n"
    )
    assert (out / "queries.jsonl").read_text() == before
    assert main(["verify", str(path), "--out", str(out), "--no-plots", "--overwrite"]) == 0
    assert len(read_rows(out / "queries.jsonl")) == 1


def test_a_second_run_into_a_folder_in_use_is_refused_and_names_the_holder(tmp_path, capsys):
    out = tmp_path / "out"
    with Checkpoint(out, resume=False):
        path = ball_config(tmp_path)
        assert main(["verify", str(path), "--out", str(out), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        f"error: command line: 1 configuration error\n  --out: {out} is in use by another cageplan verify (pid {os.getpid()} on "
    )
    assert err.endswith("); wait for it to finish or choose another --out\n")
    assert not (out / "queries.jsonl.lock").exists()  # released by the holder


@pytest.mark.parametrize(
    "fragment, reason",
    [
        ('{"cage": "pins", "separ', "line 2: not JSON (a write cut short?)"),
        ("{}", "line 2: missing cage, object, separation, trial, seed, planner, verdict, config_hash"),
        ("null", "line 2: not a row object (got NoneType)"),
    ],
)
def test_resume_repairs_a_damaged_checkpoint_before_appending(tmp_path, caplog, fragment, reason):
    path = ball_config(tmp_path, values="0.034, 0.05")
    config = load_config(path)
    out = tmp_path / "out"
    Runner(config, out).run()
    rows = read_rows(out / "queries.jsonl")
    assert len(rows) == 2
    # keep the first row, then a damaged line where the second row was (a crash mid-write, or a hand edit)
    (out / "queries.jsonl").write_text(json.dumps(rows[0].to_dict()) + "\n" + fragment)
    _, resumed = Runner(config, out, resume=True).run()
    assert f"dropped {reason}" in caplog.text
    contents = read_checkpoint(out / "queries.jsonl")
    assert contents.dropped == []  # rewritten cleanly: the re-run row is not glued onto the fragment
    assert [r["separation"] for r in contents.rows] == [0.034, 0.05]
    assert contents.rows[0] == rows[0].to_dict()
    assert [r.verdict.value for r in resumed] == ["no_escape_found", "escaped"]


def test_a_row_with_an_unknown_verdict_is_dropped(tmp_path):
    rows_file = tmp_path / "queries.jsonl"
    good = {
        "cage": "c",
        "object": "o",
        "separation": 1.0,
        "trial": 0,
        "seed": 1,
        "planner": "RRT",
        "verdict": "escaped",
        "config_hash": "h",
    }
    rows_file.write_text(json.dumps(good) + "\n" + json.dumps({**good, "verdict": "maybe"}) + "\n")
    contents = read_checkpoint(rows_file)
    assert contents.rows == [good]
    assert contents.dropped == ["line 2: unknown verdict 'maybe'"]


def test_out_that_is_a_file_or_cannot_be_created_is_a_clear_error(tmp_path, capsys):
    path = ball_config(tmp_path)
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    assert main(["verify", str(path), "--out", str(blocker)]) == 2
    assert capsys.readouterr().err == (
        f"error: command line: 1 configuration error\n  --out: {blocker} is a file, expected a folder\n"
    )
    assert main(["verify", str(path), "--out", str(blocker / "sub")]) == 2
    assert capsys.readouterr().err == (
        f"error: command line: 1 configuration error\n  --out: cannot create the folder {blocker / 'sub'}: Not a directory\n"
    )


def test_a_batch_over_the_query_limit_is_refused_before_any_work(tmp_path, capsys):
    path = ball_config(tmp_path, values="0.03, 0.031, 0.032")
    out = tmp_path / "out"
    assert main(["verify", str(path), "--out", str(out), "--max-queries", "2"]) == 2
    assert capsys.readouterr().err.endswith(
        f"error: {path}: 1 configuration error\n"
        "  batch: up to 3 queries, more than the limit of 2 (cages[0] (pins): 3); raise it with --max-queries if you mean it\n"
    )
    assert not (out / "queries.jsonl").exists()


def _descendants(pid: int) -> set[int]:
    """Every live process below ``pid`` (children, grandchildren, ...), from /proc."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            parents[int(entry.name)] = int(fields[1])
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def test_sigterm_stops_the_workers_keeps_the_rows_and_resume_completes(tmp_path):
    values = ", ".join(f"{0.030 + 0.0005 * i:.4f}" for i in range(8))  # all caged: each query uses its budget
    path = ball_config(tmp_path, values=values)
    text = path.read_text().replace("time_limit: 2.0, checks: 4000", "time_limit: 1.0, checks: 3000")
    path.write_text(text)
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(REPO))
    command = [sys.executable, "-m", "cageplan", "verify", str(path), "--out", str(out), "--workers", "2", "--no-plots"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    rows_file = out / "queries.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not rows_file.is_file() or len(read_rows(rows_file)) < 2):
        time.sleep(0.05)
    below = _descendants(process.pid)
    assert below  # the fork server and its workers
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 143
    assert "interrupted (SIGTERM): finished rows are saved; rerun with --resume to continue" in stderr
    assert "Traceback" not in stderr and "BrokenPipe" not in stderr
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(_alive(pid) for pid in below):
        time.sleep(0.05)
    assert [pid for pid in below if _alive(pid)] == []
    kept = read_rows(rows_file)
    assert 2 <= len(kept) < 8
    resumed = subprocess.run(command + ["--resume"], capture_output=True, text=True, env=env, timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    rows = read_rows(rows_file)
    assert sorted(r.separation for r in rows) == sorted(float(v) for v in values.split(", "))
    assert rows[: len(kept)] == kept
    assert f"({len(kept)} resumed)" in resumed.stdout
