"""Separation searches and summaries on synthetic verdicts (no planning)."""

from types import SimpleNamespace

import pytest

from cageplan.query import Verdict
from cageplan.rows import QueryRow
from cageplan.search import BisectSearch, SweepSearch, separation_verdict, summarize


def fake_cage(search="sweep"):
    analytic = {"analytic_caged_max": 0.02}
    family = SimpleNamespace(
        contact_separation=0.01, analytic=analytic, soft_contact_max=None, references=lambda: dict(analytic)
    )
    planner = SimpleNamespace(names=("RRT",), trials=2, time_limit=1.0, checks=None)
    return SimpleNamespace(name="c", object="o", type="custom", search=search, family=family, planner=planner)


def rows_for(verdicts: dict):
    return [
        QueryRow(
            cage="c",
            object="o",
            separation=s,
            trial=k,
            seed=1 + k,
            planner="RRT",
            verdict=v,
            time_s=0.5,
            margin=1e-5,
            contact_tolerance=2e-5,
            resolution=1e-3,
        )  # fmt: skip
        for s, vs in verdicts.items()
        for k, v in enumerate(vs)
    ]


def run_search(search, threshold):
    while True:
        batch = search.next_separations()
        if not batch:
            return search
        for s in batch:
            search.record(s, Verdict.ESCAPED if s > threshold else Verdict.NO_ESCAPE_FOUND)


def test_one_certified_escape_decides_a_separation():
    assert separation_verdict([Verdict.NO_ESCAPE_FOUND, Verdict.ESCAPED]) is Verdict.ESCAPED
    assert separation_verdict([Verdict.NO_ESCAPE_FOUND, Verdict.UNCERTIFIED]) is Verdict.UNCERTIFIED
    assert separation_verdict([Verdict.NO_ESCAPE_FOUND] * 3) is Verdict.NO_ESCAPE_FOUND


def test_bisection_converges_to_the_threshold_within_tolerance():
    search = run_search(BisectSearch(0.0, 1.0, 0.01), threshold=0.3337)
    assert search.low <= 0.3337 < search.high
    assert search.high - search.low <= 0.01
    assert len(search.verdicts) == 2 + 7  # endpoints plus ceil(log2(100)) halvings


def test_bisection_stops_when_the_range_does_not_bracket():
    search = run_search(BisectSearch(0.5, 1.0, 0.01), threshold=0.2)
    assert set(search.verdicts) == {0.5, 1.0}


def test_sweep_summary_values_and_monotone_flag():
    verdicts = {
        0.01: [Verdict.NO_ESCAPE_FOUND] * 2,
        0.02: [Verdict.NO_ESCAPE_FOUND, Verdict.UNCERTIFIED],
        0.03: [Verdict.NO_ESCAPE_FOUND, Verdict.ESCAPED],
        0.04: [Verdict.NO_ESCAPE_FOUND] * 2,
    }
    summary = summarize(fake_cage(), "m", rows_for(verdicts))
    assert summary.escape_min == 0.03
    assert summary.caged_max == 0.01  # 0.02 was uncertified: not counted as caged
    assert summary.monotone is False  # 0.04 found no escape above an escape
    assert summary.queries == 8 and summary.time_s == pytest.approx(4.0)
    row = summary.row()
    assert row["analytic_caged_max"] == 0.02 and row["contact_separation"] == 0.01
    assert row["contact_tolerance"] == 2e-5 and row["margin"] == 1e-5


def test_summary_cells_that_do_not_exist_are_none():
    escaped = summarize(fake_cage(), "m", rows_for({0.01: [Verdict.ESCAPED], 0.02: [Verdict.ESCAPED]}))
    assert escaped.caged_max is None and escaped.escape_min == 0.01 and escaped.monotone
    caged = summarize(fake_cage(), "m", rows_for({0.01: [Verdict.NO_ESCAPE_FOUND]}))
    assert caged.escape_min is None and caged.caged_max == 0.01


def test_sweep_asks_once():
    search = SweepSearch([0.1, 0.2])
    assert search.next_separations() == [0.1, 0.2]
    assert search.next_separations() == []


def test_committed_results_never_escape_below_an_analytic_sufficient_bound():
    # A certified escape below analytic_caged_max would mean the planner escaped where theory says no escape
    # exists: a bug in the bound, the placement or the certification. Escapes are certified for the object
    # eroded by the contact tolerance, which lowers a width threshold by 2 delta times the cage's gain
    # (2 sqrt 2 delta for the four-pin gap): 4 delta of slack.
    import json

    from conftest import REPO

    checked = 0
    for path in sorted((REPO / "results").glob("*/summary.json")):
        for row in json.loads(path.read_text())["cages"]:
            bound = row.get("analytic_caged_max")
            if bound is None:
                continue
            checked += 1
            slack = 4.0 * row["contact_tolerance"]
            assert row["escape_min"] is None or row["escape_min"] > bound - slack, (path.parent.name, row["cage"])
    assert checked >= 10  # the curved-effector, four-pin and whole-arm cages with a bound


def test_report_explains_an_escape_just_below_the_analytic_bound():
    from cageplan.report.tables import markdown

    rows = rows_for({0.0199: [Verdict.NO_ESCAPE_FOUND], 0.019999: [Verdict.ESCAPED]})
    summary = summarize(fake_cage(), "m", rows)
    assert summary.escape_min < summary.analytic["analytic_caged_max"]
    text = markdown([summary], {}, {})
    assert "| c | o | custom | 10.00 | 19.90 | 20.00 | yes | 2 | 1.00 | 20.00 |" in text  # the bound's column (mm)
    assert (
        "`escape_min` is 1e-06 m below `analytic_caged_max`: the escape is certified for the object eroded by "
        "δ = 2e-05 m, which narrows it by 2δ." in text
    )


def test_overview_plot_of_a_batch(tmp_path):
    from cageplan.report.plots import plot_overview
    from cageplan.report.tables import markdown

    rows = rows_for({0.0199: [Verdict.NO_ESCAPE_FOUND], 0.03: [Verdict.ESCAPED]})
    summaries = [summarize(fake_cage(), "m", rows), summarize(fake_cage("bisect"), "m", rows)]
    path = plot_overview(summaries, tmp_path / "plots" / "overview.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "![escape distances of every cage](plots/overview.png)" in markdown(summaries, {}, {}, "plots/overview.png")
