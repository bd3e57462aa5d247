"""Separation search (sweep and bisection) and per-cage summaries.

The searches are small state machines: the runner asks each for the next
separations to evaluate, runs ``trials`` queries at each, and feeds the
per-separation verdicts back. That keeps the search independent of how and
where queries run.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

from .query import Verdict

log = logging.getLogger(__name__)

#: Precedence when trials of one separation disagree: one certified escape decides.
#: A proof counts as caged, below everything else: an escape beside a proof would show the bug, not hide it.
_PRECEDENCE = (Verdict.ESCAPED, Verdict.INVALID_START, Verdict.UNCERTIFIED, Verdict.NO_ESCAPE_FOUND, Verdict.PROVEN)
#: Verdicts of a caged separation: evidence within the budget, or proof.
CAGED = (Verdict.NO_ESCAPE_FOUND, Verdict.PROVEN)


def separation_verdict(verdicts) -> Verdict:
    """The verdict of one separation from its trials' verdicts."""
    verdicts = set(verdicts)
    for verdict in _PRECEDENCE:
        if verdict in verdicts:
            return verdict
    raise ValueError("no trials to aggregate")


class SweepSearch:
    """Evaluate every separation."""

    def __init__(self, values):
        self.values = tuple(values)
        self._asked = False
        self.verdicts: dict[float, Verdict] = {}

    def next_separations(self) -> list[float]:
        if self._asked:
            return []
        self._asked = True
        return list(self.values)

    def record(self, separation: float, verdict: Verdict) -> None:
        self.verdicts[separation] = verdict


class BisectSearch:
    """Bracket the caged/escaped transition and halve it down to ``tolerance``.

    Assumes that a larger separation means an easier escape; the summary's
    ``monotone`` flag tells when the evaluated points contradict that.
    """

    def __init__(self, low: float, high: float, tolerance: float):
        self.low, self.high, self.tolerance = float(low), float(high), float(tolerance)
        self.verdicts: dict[float, Verdict] = {}
        self._pending: list[float] = [self.low, self.high]

    def next_separations(self) -> list[float]:
        if self._pending:
            return [s for s in self._pending if s not in self.verdicts]
        caged = self.verdicts.get(self.low) in CAGED
        escaped = self.verdicts.get(self.high) is Verdict.ESCAPED
        if not (caged and escaped) or self.high - self.low <= self.tolerance:
            return []
        middle = round(0.5 * (self.low + self.high), 12)
        self._pending = [middle]
        return [middle]

    def record(self, separation: float, verdict: Verdict) -> None:
        self.verdicts[separation] = verdict
        if separation in self._pending:
            self._pending.remove(separation)
        if separation not in (self.low, self.high) and self.low < separation < self.high:
            if verdict is Verdict.ESCAPED:
                self.high = separation
            elif verdict in CAGED:
                self.low = separation
            else:  # invalid or uncertified: cannot bracket further
                self.tolerance = float("inf")


def make_search(cage):
    """The search object for a :class:`~cageplan.config.CageSpec`."""
    if cage.search == "bisect":
        return BisectSearch(cage.separation.low, cage.separation.high, cage.separation.tolerance)
    return SweepSearch(cage.separation.values)


@dataclass(frozen=True)
class CageSummary:
    """Escape distances of one cage family.

    Attributes
    ----------
    escape_min : float or None
        Smallest separation with a certified escape.
    caged_max : float or None
        Largest separation below ``escape_min`` where every trial found no
        escape (evidence within the budget, not proof).
    monotone : bool
        False when some separation above an escaped one found no escape.
    verdicts : dict float -> Verdict
    soft_contact_max : float or None
        With soft-layered effectors: the largest separation at which every
        soft layer presses on the object (exact geometry, :mod:`cageplan.soft`).
    grasp_max : float or None
        The largest caged separation (below ``escape_min``) at which no pose
        sampled in the caged component was loose: there the rigid parts cage
        the object and the soft parts hold it (:func:`cageplan.soft.soft_hold`).
    proven_caged_max : float or None
        The largest separation where a proof (:mod:`cageplan.proof`) showed that no escape exists. The three
        levels read: proven up to ``proven_caged_max`` <= ``caged_max`` (evidence) < ``escape_min`` (certified).
    proofs : int
        Separations where a proof ran; ``proof_time_s`` their time.
    planner_time_saved_s : float or None
        The planner time the proven separations did not spend: their trials at the mean time of this cage's caged
        trials (``None`` without caged trials to measure it by).
    planner_trials_skipped : int
        Planner trials the proven separations did not run.
    proof_conflicts : tuple of float
        Proven separations at or above ``escape_min``: a proof beside a certified escape is a bug, and reported.
    """

    cage: str
    object: str
    type: str
    units: str
    contact_separation: float | None
    caged_max: float | None
    escape_min: float | None
    queries: int
    time_s: float
    monotone: bool
    search: str
    verdicts: dict
    planners: tuple
    trials: int
    time_limit: float
    margin: float
    contact_tolerance: float
    resolution: float
    analytic: dict
    soft_contact_max: float | None = None
    grasp_max: float | None = None
    soft_holds: dict = field(default_factory=dict)
    max_checks: int | None = None
    proven_caged_max: float | None = None
    proofs: int = 0
    proof_time_s: float = 0.0
    planner_time_saved_s: float | None = None
    planner_trials_skipped: int = 0
    proof_conflicts: tuple = ()

    def row(self) -> dict:
        """Flat row for ``summary.csv`` (docs/architecture.md §8 columns first)."""
        row = {
            "cage": self.cage,
            "object": self.object,
            "type": self.type,
            "units": self.units,
            "contact_separation": self.contact_separation,
            "caged_max": self.caged_max,
            "escape_min": self.escape_min,
            "queries": self.queries,
            "time_s": round(self.time_s, 3),
            "monotone": self.monotone,
            "search": self.search,
            "separations": len(self.verdicts),
            "planners": "+".join(self.planners),
            "trials": self.trials,
            "time_limit": self.time_limit,
            "checks": self.max_checks,
            "margin": self.margin,
            "contact_tolerance": self.contact_tolerance,
            "resolution": self.resolution,
            "soft_contact_max": self.soft_contact_max,
            "grasp_max": self.grasp_max,
            "proven_caged_max": self.proven_caged_max,
            "proofs": self.proofs,
            "proof_time_s": round(self.proof_time_s, 3),
            "planner_time_saved_s": None if self.planner_time_saved_s is None else round(self.planner_time_saved_s, 3),
            "planner_trials_skipped": self.planner_trials_skipped,
        }
        row.update(self.analytic)
        return row


def summarize(cage, units: str, rows: list[dict]) -> CageSummary:
    """Summarize one cage's query rows.

    Parameters
    ----------
    cage : CageSpec
    units : str
    rows : list of QueryRow
        This cage's query rows.
    """
    by_separation: dict[float, list[Verdict]] = {}
    for row in rows:
        by_separation.setdefault(row.separation, []).append(row.verdict)
    verdicts = {s: separation_verdict(v) for s, v in sorted(by_separation.items())}
    escaped = [s for s, v in verdicts.items() if v is Verdict.ESCAPED]
    escape_min = min(escaped) if escaped else None
    caged = [s for s, v in verdicts.items() if v in CAGED and (escape_min is None or s < escape_min)]
    caged_max = max(caged) if caged else None
    proven = [s for s, v in verdicts.items() if v is Verdict.PROVEN]
    monotone = not any(v in CAGED and escape_min is not None and s > escape_min for s, v in verdicts.items())
    proofs = [r for r in rows if r.proof not in (None, "skipped")]
    caged_rows = [r for r in rows if r.verdict is Verdict.NO_ESCAPE_FOUND]
    per_trial = sum(r.time_s for r in caged_rows) / len(caged_rows) if caged_rows else None
    margins = [float(r.margin) for r in rows if r.margin is not None]
    contacts = [float(r.contact_tolerance) for r in rows if r.contact_tolerance is not None]
    resolutions = [float(r.resolution) for r in rows if r.resolution is not None]
    # the exact planar hold where it ran, else the sampled one (no loose sample)
    held = {r.separation for r in rows if r.soft_exact == "held" or (r.soft_samples and r.soft_loose == 0)}
    holds = {r.separation: (int(r.soft_loose), int(r.soft_samples)) for r in rows if r.soft_samples is not None}
    holds.update({r.separation: r.soft_exact for r in rows if r.soft_exact is not None})
    grasped = [s for s in caged if s in held]
    grasp_max = max(grasped) if grasped else None
    return CageSummary(
        cage=cage.name,
        object=cage.object,
        type=cage.type,
        units=units,
        contact_separation=cage.family.contact_separation,
        caged_max=caged_max,
        escape_min=escape_min,
        queries=len(rows),
        time_s=float(sum(r.time_s for r in rows)),
        monotone=monotone,
        search=cage.search,
        verdicts=verdicts,
        planners=tuple(cage.planner.names),
        trials=cage.planner.trials,
        time_limit=cage.planner.time_limit,
        max_checks=cage.planner.checks,
        margin=max(margins) if margins else 0.0,
        contact_tolerance=max(contacts) if contacts else 0.0,
        resolution=min(resolutions) if resolutions else float("nan"),
        analytic=dict(cage.family.references()),
        soft_contact_max=cage.family.soft_contact_max,
        grasp_max=grasp_max,
        soft_holds=holds,
        proven_caged_max=max(proven) if proven else None,
        proofs=len(proofs),
        proof_time_s=float(sum(r.proof_time_s or 0.0 for r in proofs)),
        # a proven separation runs no planner: its trials would have cost about what caged trials cost here
        planner_time_saved_s=None if per_trial is None else per_trial * cage.planner.trials * len(proven),
        planner_trials_skipped=cage.planner.trials * len(proven),
        proof_conflicts=tuple(s for s in proven if escape_min is not None and s >= escape_min),
    )
