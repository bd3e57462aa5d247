"""The record of one query: what the runner writes, the search summarizes and the reports show.

A :class:`QueryRow` is built by the worker that ran the query, appended to
``queries.jsonl`` as :meth:`QueryRow.to_dict` (one JSON object per line) and
read back with :meth:`QueryRow.from_dict`, which accepts rows of earlier
cageplan versions (their missing informative fields take the defaults).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from .query import Verdict


def row_key(cage: str, separation: float, trial: int, seed: int, config_hash: str) -> tuple:
    """The identity of a query: what ``--resume`` matches rows by."""
    return (cage, f"{float(separation):.12g}", int(trial), int(seed), config_hash)


@dataclass(frozen=True)
class QueryRow:
    """One query's outcome (the columns of ``queries.csv``, in order).

    Attributes
    ----------
    cage, object : str
    separation : float
        In config units.
    trial, seed : int
    planner : str
    verdict : Verdict
    found_by : str
        Which stage found the escape (``probe``, ``planner``, ``slab``...), empty otherwise.
    time_s, plan_time_s, probe_time_s, certify_time_s : float
        Wall time of the query and of its stages.
    states_checked : int
        Validity checks spent.
    attempts, tunnels_caught : int
        Certification attempts, and planner paths refuted by certification.
    resolution, margin, contact_tolerance : float or None
        What the query used, in config units.
    min_clearance : float or None
        Smallest clearance along the certified path.
    path_states : int
    path_length : float
        Translational length of the certified path (after shortcuts).
    planned_path_length : float or None
        Its length as the planner or probe found it, before shortcuts (:mod:`cageplan.shortcut`).
    certify_steps : int
        States measured to certify the reported path (directional advancement, :mod:`cageplan.certify`).
    probe_checks : int
        Validity checks the probes spent (part of ``states_checked``; their time is ``probe_time_s``).
    path : list of list of float or None
        The certified path, ``(n, 7)`` rows ``x, y, z, qw, qx, qy, qz`` (escapes only).
    invalid_pairs : str
        Bodies in collision at the start, ``;``-separated.
    message : str
    slab : dict or None
        Thin free space at the start (:meth:`cageplan.slab.Slab.row`).
    soft_samples, soft_loose : int or None
        Soft-hold sampling (:func:`cageplan.soft.soft_hold`).
    soft_exact : str or None
        The exact planar soft hold (``held``, ``loose``, ``undecided``; :func:`cageplan.planar.free_space.soft_hold`)
        of a planar cage of circular robots around a polygon, which replaces the sampling there.
    proof : str
        ``proven``, ``not_proven``, ``budget_exhausted`` or ``invalid_start`` where a proof ran at this separation
        (:mod:`cageplan.proof`; once per separation, in its trial-0 row), ``skipped`` elsewhere.
    proof_slack, proof_cells, proof_time_s : float, int, float or None
        The proof's slack (the largest ``h + 2 sin(θ/2) L`` of a mixed cell counted as free), cells and time.
    d_tip, D : float or None
        A hand's fingertip distance and the distance between its soft parts at this separation
        (:meth:`cageplan.cages.hand.HandFamily.row_fields`); ``None`` for other cages.
    config_hash : str
    """

    cage: str
    object: str
    separation: float
    trial: int
    seed: int
    planner: str
    verdict: Verdict
    found_by: str = ""
    time_s: float = 0.0
    states_checked: int = 0
    plan_time_s: float = 0.0
    probe_time_s: float = 0.0
    certify_time_s: float = 0.0
    attempts: int = 0
    tunnels_caught: int = 0
    resolution: float | None = None
    margin: float | None = None
    contact_tolerance: float | None = None
    min_clearance: float | None = None
    path_states: int = 0
    path_length: float = 0.0
    planned_path_length: float | None = None
    certify_steps: int = 0
    probe_checks: int = 0
    path: list | None = None
    invalid_pairs: str = ""
    message: str = ""
    slab: dict | None = None
    soft_samples: int | None = None
    soft_loose: int | None = None
    soft_exact: str | None = None
    proof: str = "skipped"
    proof_slack: float | None = None
    proof_cells: int | None = None
    proof_time_s: float | None = None
    d_tip: float | None = None
    D: float | None = None
    config_hash: str = ""

    @property
    def key(self) -> tuple:
        """The checkpoint identity (:func:`row_key`)."""
        return row_key(self.cage, self.separation, self.trial, self.seed, self.config_hash)

    def to_dict(self) -> dict:
        """The row as a JSON-ready mapping (``verdict`` as its text, NaN as ``None``)."""
        row = {}
        for item in dataclasses.fields(self):
            value = getattr(self, item.name)
            if isinstance(value, Verdict):
                value = value.value
            elif isinstance(value, float) and math.isnan(value):
                value = None
            row[item.name] = value
        return row

    @classmethod
    def from_dict(cls, raw: dict) -> "QueryRow":
        """A row from ``queries.jsonl`` (checked by :func:`cageplan.checkpoint.row_problem` first).

        Keys this version does not know are ignored; informative keys that an
        older version did not write take their defaults.
        """
        known = {item.name for item in dataclasses.fields(cls)}
        values = {key: value for key, value in raw.items() if key in known}
        values["verdict"] = Verdict(values["verdict"])
        values["separation"] = float(values["separation"])
        return cls(**values)
