"""Query and summary tables: CSV, JSON and Markdown."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

from ..units import LengthDisplay

#: Leading columns of queries.csv (docs/architecture.md §8); the rest follow in row order.
QUERY_COLUMNS = (
    "cage",
    "object",
    "separation",
    "trial",
    "seed",
    "planner",
    "verdict",
    "time_s",
    "states_checked",
)


def _cell(value) -> str:
    """A CSV cell: empty where the value does not exist."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float):
        return f"{value:.10g}"
    return str(value)


def write_csv(path: Path, rows: list[dict], leading=()) -> None:
    columns = list(leading)
    for row in rows:
        columns += [key for key in row if key not in columns]
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_cell(row.get(column)) for column in columns])


#: Row fields that hold a record or nothing; spread into ``<field>_<key>`` columns, never a column of their own.
NESTED_RECORDS = ("slab",)


def _flat(row: dict) -> dict:
    """A row with nested records spread into columns (``slab`` -> ``slab_z``, ``slab_roll_deg``, ...)."""
    flat = {}
    for key, value in row.items():
        if isinstance(value, dict):
            flat.update({f"{key}_{inner}": item for inner, item in value.items()})
        elif key not in NESTED_RECORDS:
            flat[key] = value
    return flat


def _json_value(value):
    if isinstance(value, float) and math.isnan(value):
        return None
    return value


def summary_document(summaries, provenance: dict) -> dict:
    return {
        "cages": [
            {
                **{k: _json_value(v) for k, v in s.row().items()},
                "verdicts": {f"{sep:.10g}": verdict.value for sep, verdict in s.verdicts.items()},
            }
            for s in summaries
        ],
        "provenance": provenance,
    }


def write_summary(
    out_dir: Path, summaries, rows: list, provenance: dict, plots: dict, overview: str | None = None, lengths=None
) -> None:
    """Write ``queries.csv``, ``summary.csv``, ``summary.json`` and ``summary.md``.

    Parameters
    ----------
    rows : list of QueryRow
    plots : dict
        cage name -> list of plot paths relative to ``out_dir``.
    overview : str or None
        The batch's overview plot, relative to ``out_dir``.
    lengths : LengthDisplay, optional
        How ``summary.md`` shows lengths (CSV and JSON keep full precision).
    """
    out_dir = Path(out_dir)
    # the certified paths stay in queries.jsonl: a list of states is not a CSV cell
    write_csv(
        out_dir / "queries.csv",
        [_flat({k: v for k, v in row.to_dict().items() if k != "path"}) for row in rows],
        QUERY_COLUMNS,
    )
    write_csv(out_dir / "summary.csv", [s.row() for s in summaries])
    (out_dir / "summary.json").write_text(json.dumps(summary_document(summaries, provenance), indent=2) + "\n")
    (out_dir / "summary.md").write_text(markdown(summaries, provenance, plots, overview, lengths))


def _md(value) -> str:
    text = _cell(value)
    return text if text else "—"


def markdown(summaries, provenance: dict, plots: dict, overview: str | None = None, lengths=None) -> str:
    units = summaries[0].units if summaries else "m"
    length = lengths or LengthDisplay.for_config(units)
    shown = length.number
    lines = [
        f"# Escape distances: {provenance.get('config', '')}",
        "",
        "`escape_min` is the smallest separation with a *certified* escape. `caged_max` is the largest separation "
        "below it where no escape was found within the budget: evidence, not proof. `—` means the value does "
        "not exist.",
        "",
    ]
    if any(s.proofs for s in summaries):
        lines += [
            "`proven_caged_max` is the largest separation where a proof ran and showed that no escape exists: the "
            "start's component of a sound over-approximation of the free space never reaches the far region "
            "(`cageplan/proof`). The three levels read: proven up to `proven_caged_max` ≤ `caged_max` (evidence) "
            "< `escape_min` (certified).",
            "",
        ]
    # the sufficient bound beside the empirical range, where any cage of the batch has one
    bounded = any("analytic_caged_max" in s.analytic for s in summaries)
    proofs = any(s.proofs for s in summaries)
    extra = (" analytic_caged_max |" if bounded else "") + (" proven_caged_max |" if proofs else "")
    lines += [
        f"Lengths in {length.display} (full precision, in {units}, in summary.csv and summary.json).",
        "",
        "| cage | object | type | contact_separation | caged_max | escape_min | monotone | queries | time_s |" + extra,
        "|---|---|---|---|---|---|---|---|---|" + ("---|" if bounded else "") + ("---|" if proofs else ""),
    ]
    for s in summaries:
        lines.append(
            f"| {s.cage} | {s.object} | {s.type} | {shown(s.contact_separation)} | {shown(s.caged_max)} | "
            f"{shown(s.escape_min)} | {'yes' if s.monotone else 'no'} | {s.queries} | {s.time_s:.2f} |"
            + (f" {shown(s.analytic.get('analytic_caged_max'))} |" if bounded else "")
            + (f" {shown(s.proven_caged_max)} |" if proofs else "")
        )
    if overview:
        lines += ["", f"![escape distances of every cage]({overview})"]
    for s in summaries:
        lines += [
            "",
            f"## {s.cage}",
            "",
            f"Budget per query: planners {', '.join(s.planners)} (cycled over {s.trials} trials), "
            + (
                f"{s.time_limit:g} s each"
                if s.max_checks is None
                else f"{s.max_checks} validity checks each (capped at {s.time_limit:g} s)"
            )
            + f"; search `{s.search}`; final resolution {s.resolution:.3g} {s.units}. "
            f"Contact tolerance δ = {s.contact_tolerance:.3g} {s.units}: escapes are certified for the object eroded "
            f"by δ, so they may pass gaps up to 2δ narrower than the object; planning margin ε = {s.margin:.3g} "
            f"{s.units}.",
        ]
        if s.analytic:
            lines.append("")
            lines.append("Analytic reference: " + ", ".join(f"`{k}` = {_md(v)}" for k, v in s.analytic.items()))
            bound = s.analytic.get("analytic_caged_max")
            if bound is not None and s.escape_min is not None and s.escape_min <= bound:
                lines.append("")
                lines.append(
                    f"`escape_min` is {bound - s.escape_min:.3g} {s.units} below `analytic_caged_max`: the escape is "
                    f"certified for the object eroded by δ = {s.contact_tolerance:.3g} {s.units}, which narrows "
                    "it by 2δ."
                )
        if s.proofs:
            saved = (
                ""
                if s.planner_time_saved_s is None
                else f", about {s.planner_time_saved_s:.3g} s at this cage's caged-trial time"
            )
            lines += [
                "",
                f"Proofs ran at {s.proofs} separations ({s.proof_time_s:.3g} s): `proven_caged_max` = "
                f"{_md(s.proven_caged_max)}. Proven separations ran no planner: {s.planner_trials_skipped} planner "
                f"trials skipped{saved}.",
            ]
            if s.proof_conflicts:
                lines += [
                    "",
                    f"**A proof at {', '.join(_md(c) for c in s.proof_conflicts)} lies at or above `escape_min`: a "
                    "proof beside a certified escape is a bug. Please report it.**",
                ]
        if s.soft_contact_max is not None:
            lines.append("")
            lines.append(
                f"Caging-based grasp: every soft layer presses on the object at its start up to `soft_contact_max` = "
                f"{_md(s.soft_contact_max)}. `grasp_max` = {_md(s.grasp_max)} is the largest caged separation at which "
                + (
                    "the exact planar check proved every placement in the cage touched by a soft part."
                    if any(isinstance(h, str) for h in s.soft_holds.values())
                    else "no pose sampled in the caged component was loose (evidence from samples, like `caged_max`)."
                )
            )
        if s.soft_holds:
            lines += ["", f"| separation ({length.display}) | verdict | soft hold |", "|---|---|---|"]
            for sep, verdict in s.verdicts.items():
                hold = s.soft_holds.get(sep)
                if isinstance(hold, str):  # the exact planar check
                    cell = f"exact: {hold}"
                else:
                    cell = "—" if hold is None else f"{hold[0]} loose / {hold[1]} sampled poses"
                lines.append(f"| {shown(sep)} | {verdict.value} | {cell} |")
        else:
            lines += ["", f"| separation ({length.display}) | verdict |", "|---|---|"]
            lines += [f"| {shown(sep)} | {verdict.value} |" for sep, verdict in s.verdicts.items()]
        for plot in plots.get(s.cage, []):
            lines += ["", f"![{s.cage}]({plot})"]
    lines.append("")
    return "\n".join(lines)
