"""Proofs in batches: proven separations skip the planner, summaries read proven <= caged_max < escape_min."""

from __future__ import annotations

import json

import pytest
import yaml
from conftest import REPO

from cageplan.api import verify
from cageplan.config import load_config
from cageplan.errors import ConfigError
from cageplan.query import Verdict

#: The quickstart's sphere (r 20) among four pins (r 5) under a palm: it escapes iff s > 50 / sqrt(2) = 35.36 mm.
SPHERE_AMONG_PINS = """
units: mm
planner: {checks: 3000, time_limit: 20, trials: 2, seed: 1}
proof: {enabled: true, budget_s: 60}
objects:
  ball: {primitive: {type: sphere, radius: 20}}
cages:
  - name: pins
    type: custom
    object: ball
    object_pose: {position: [0, 0, 20]}
    environment:
      - {name: table, primitive: {type: box, extents: [400, 400, 20]}, pose: {position: [0, 0, -10]}}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [1, 0, 0]}
      - {name: pin2, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, 1, 0]}
      - {name: pin3, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [-1, 0, 0]}
      - {name: pin4, primitive: {type: cylinder, radius: 5, height: 60}, pose: {position: [0, 0, 30]}, direction: [0, -1, 0]}
      - {name: palm, primitive: {type: box, extents: [200, 200, 10]}, pose: {position: [0, 0, 65]}}
    separation: {values: [20, 28, 33, 38, 41]}
"""


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    folder = tmp_path_factory.mktemp("proof")
    (folder / "pins.yaml").write_text(SPHERE_AMONG_PINS)
    return verify(load_config(folder / "pins.yaml"), out=folder / "out", workers=2, plots=True), folder


def test_separations_below_the_threshold_are_proven_and_run_no_planner(batch):
    result, _ = batch
    rows = {(r.separation, r.trial): r for r in result.rows}
    assert rows[(20.0, 0)].proof == "invalid_start"  # the pins cut into the ball; the chain goes on above it
    assert rows[(33.0, 0)].message.endswith(
        "cells taken over from the previous separation; no planner ran at this separation"
    )  # one worker proves the cage upwards, each proof reusing the cells of the one before
    for s in (28.0, 33.0):
        assert rows[(s, 0)].verdict is Verdict.PROVEN and rows[(s, 0)].proof == "proven"
        assert rows[(s, 0)].planner == "proof" and rows[(s, 0)].states_checked == 0
        assert (s, 1) not in rows  # no planner trial at a proven separation
    above = rows[(38.0, 0)]
    assert above.verdict is Verdict.ESCAPED and above.proof == "not_proven"  # 2.6 mm above the threshold
    assert rows[(38.0, 1)].proof == "skipped"  # the proof runs once per separation, in its trial-0 row
    # proofs go upwards and stop at the first separation they do not prove: 41 gets its planner trials only
    assert rows[(41.0, 0)].proof == "skipped" and rows[(41.0, 0)].verdict is Verdict.ESCAPED
    summary = result.summary("pins")
    assert (summary.proven_caged_max, summary.caged_max, summary.escape_min) == (33.0, 33.0, 38.0)
    assert summary.proofs == 4 and summary.proof_conflicts == () and summary.planner_trials_skipped == 4


def test_the_summary_states_the_three_levels_and_resume_proves_nothing_twice(batch):
    result, folder = batch
    markdown = (folder / "out" / "summary.md").read_text()
    assert "The three levels read: proven up to `proven_caged_max` ≤ `caged_max` (evidence) < `escape_min`" in markdown
    assert "| pins | ball | custom | — | 33.00 | 38.00 | yes | 8 |" in markdown
    # the picture of the largest proven separation's component, written when its proof finished
    assert (folder / "out" / "plots" / "pins-proof.png").read_bytes()[:4] == b"\x89PNG"
    assert "plots/pins-proof.png" in markdown
    again = verify(load_config(folder / "pins.yaml"), out=folder / "out", workers=1, resume=True)
    assert [r.to_dict() for r in again.rows] == [r.to_dict() for r in result.rows]


def test_resume_keeps_the_proofs_stopped_above_the_first_separation_not_proven(batch, tmp_path):
    _, folder = batch
    rows = (folder / "out" / "queries.jsonl").read_text().splitlines()
    kept = [line for line in rows if json.loads(line)["separation"] != 41.0]
    assert len(kept) == len(rows) - 2  # the two planner trials at 41
    out = tmp_path / "out"
    out.mkdir()
    (out / "queries.jsonl").write_text("\n".join(kept) + "\n")
    again = verify(load_config(folder / "pins.yaml"), out=out, workers=1, resume=True)
    redone = {(r.separation, r.trial): r for r in again.rows}
    assert redone[(41.0, 0)].proof == "skipped"  # 38's not-proven row, read back, still stops the proofs


def test_bad_proof_keys_are_named_with_their_values():
    text = SPHERE_AMONG_PINS.replace(
        "proof: {enabled: true, budget_s: 60}", "proof: {enabled: 3, budget_s: -1, max_cells: 10, cells: 5}"
    )
    with pytest.raises(ConfigError) as error:
        load_config(yaml.safe_load(text))
    assert error.value.problems == [
        "proof.cells: unknown key; did you mean 'max_cells'?",
        "proof.enabled: must be true, false or auto, got 3",
        "proof.budget_s: must be > 0, got -1",
        "proof.max_cells: must be an integer from 1000 to 100000000, got 10",
    ]


def test_auto_proves_sphere_objects_only():
    config = load_config(REPO / "examples" / "quickstart.yaml")
    assert config.cages[0].proof.enabled == "auto" and config.cages[0].proof.runs_for(config.cages[0])
    curved = load_config(REPO / "examples" / "torus_finger.yaml")
    assert not curved.cages[0].proof.runs_for(curved.cages[0])


@pytest.mark.parametrize("summary_file", sorted((REPO / "results").glob("*/summary.json")), ids=lambda p: p.parent.name)
def test_no_committed_proof_lies_at_or_above_a_certified_escape(summary_file):
    """The essential soundness check of #15 on every committed result."""
    for cage in json.loads(summary_file.read_text())["cages"]:
        proven, escape = cage.get("proven_caged_max"), cage.get("escape_min")
        if proven is not None and escape is not None:
            assert proven < escape, cage["cage"]
        for separation, verdict in cage["verdicts"].items():
            if verdict == "proven" and escape is not None:
                assert float(separation) < escape, (cage["cage"], separation)


def test_every_job_has_one_name_for_the_local_pool_and_the_cluster():
    """A proof chain sent to a dask cluster is labelled like a query (its label once lacked the trial and failed)."""
    from cageplan.cluster import job_label
    from cageplan.jobs import ProofChainJob, jobs_for, proof_job_for

    cage = load_config(yaml.safe_load(SPHERE_AMONG_PINS)).cages[0]
    query, proof = jobs_for(cage, 28.0)[1], proof_job_for(cage, 28.0)
    chain = ProofChainJob((proof, proof_job_for(cage, 33.0)))
    assert [job.label for job in (query, proof, chain)] == [
        "query pins s=28.0 trial=1",
        "proof pins s=28.0",
        "proofs pins s=28, 33",
    ]
    assert [job_label(job) for job in (query, proof, chain)] == [
        "pins s=28.0 trial=1",
        "proof pins s=28.0",
        "proofs pins s=28, 33",
    ]
