"""Queries as jobs: everything a worker needs to run one query, and the function it runs.

The local pool (:mod:`cageplan.runner`), the cluster's query servers
(:mod:`cageplan.query_server`) and :func:`cageplan.api.escape` all run
:func:`execute` on a :class:`QueryJob` in a fresh process, which is what makes
``seed`` reproducible (docs/architecture.md §10).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace

from .query import QuerySettings, Space, Verdict, run_query
from .rows import QueryRow, row_key
from .soft import has_soft_parts, soft_hold

log = logging.getLogger(__name__)

#: Modules the fork server imports once, so that each forked query starts warm.
PRELOAD = ["cageplan.jobs", "cageplan.planning", "cageplan.world", "trimesh", "fcl", "ompl.base", "ompl.geometric"]


@dataclass(frozen=True)
class QueryJob:
    """One query to run: everything a worker needs, picklable.

    Attributes
    ----------
    cage, object : str
    separation : float
    trial, seed : int
    config_hash : str
    scene : Scene
    settings : QuerySettings
    """

    cage: str
    object: str
    separation: float
    trial: int
    seed: int
    config_hash: str
    scene: object
    settings: QuerySettings
    exact_hold: tuple | None = None  #: (polygon, start (x, y, yaw), rigid discs, soft discs) for the exact planar hold
    row_fields: tuple = ()  #: (name, value) pairs the family adds to every row (a hand's d_tip and D)

    @property
    def key(self) -> tuple:
        return row_key(self.cage, self.separation, self.trial, self.seed, self.config_hash)

    @property
    def label(self) -> str:
        """How messages name the job (the local pool's and the cluster's alike)."""
        return f"query {self.cage} s={self.separation} trial={self.trial}"


@dataclass(frozen=True)
class ProofJob:
    """A proof of one separation (:mod:`cageplan.proof`), run before its trials; picklable.

    Its key is the trial-0 row's: a proven separation's one row is that row, and otherwise the trial-0 query
    row carries the proof's fields, so ``--resume`` never proves a separation twice.

    Attributes
    ----------
    cage, object : str
    separation : float
    seed : int
        The trial-0 seed.
    config_hash : str
    scene : Scene
    settings : ProofSettings
    query : QuerySettings
        The trial-0 query's settings (tolerances; and a soft hold if the cage has soft parts).
    row_fields : tuple
    """

    cage: str
    object: str
    separation: float
    seed: int
    config_hash: str
    scene: object
    settings: object
    query: QuerySettings
    row_fields: tuple = ()

    @property
    def key(self) -> tuple:
        return row_key(self.cage, self.separation, 0, self.seed, self.config_hash)

    @property
    def label(self) -> str:
        return f"proof {self.cage} s={self.separation}"


@dataclass(frozen=True)
class ProofRecord:
    """What a :class:`ProofJob` found.

    Attributes
    ----------
    job_key : tuple
        The trial-0 key.
    outcome : str
        A :class:`~cageplan.proof.ProofOutcome` value.
    fields : tuple of (str, value)
        The :class:`~cageplan.rows.QueryRow` proof fields (``proof``, ``proof_slack``, ``proof_cells``,
        ``proof_time_s``), for the trial-0 row of a separation that was not proven.
    row : QueryRow or None
        The separation's one row when it was proven (verdict ``proven``), else ``None``.
    picture : bytes or None
        A PNG of the proof's component (:mod:`cageplan.proof.picture`): on the largest proven separation of a
        :class:`ProofChainJob` that asked for one.
    """

    job_key: tuple
    outcome: str
    fields: tuple
    row: QueryRow | None = None
    picture: bytes | None = None

    @property
    def proven(self) -> bool:
        return self.row is not None


#: Proof outcomes that end a cage's upward chain of proofs (:class:`ProofChainJob`, :meth:`Runner._prove`).
STOPPING_OUTCOMES = ("not_proven", "budget_exhausted")


@dataclass(frozen=True)
class ProofChainJob:
    """Proofs of one cage at increasing separations, in one worker; picklable.

    Each proof takes over the cells of the one before (:class:`~cageplan.proof.ProofChain`), and the chain
    stops at the first separation not proven (an outcome in :data:`STOPPING_OUTCOMES`).

    Attributes
    ----------
    proofs : tuple of ProofJob
        One cage's, by increasing separation.
    lengths : (str, float)
        The display unit and its scale from config units, for the picture of the largest proven separation
        (:mod:`cageplan.proof.picture`; ``None``: no picture).
    """

    proofs: tuple
    lengths: tuple | None = None

    @property
    def seed(self) -> int:
        return self.proofs[0].seed

    @property
    def label(self) -> str:
        return f"proofs {self.proofs[0].cage} s={', '.join(f'{p.separation:g}' for p in self.proofs)}"


def proof_job_for(cage, separation: float) -> ProofJob:
    """The proof of one cage at one separation (``cage.proof.runs_for(cage)`` should hold)."""
    from .proof import ProofSettings

    settings = ProofSettings(
        min_cell=cage.proof.min_cell,
        budget_s=cage.proof.budget_s,
        max_cells=cage.proof.max_cells,
        contact=cage.tolerances.contact,
    )
    first = _query_settings(cage, 0)
    extra = tuple(cage.family.row_fields(separation).items())
    scene = cage.family.scene(separation)
    return ProofJob(
        cage.name, cage.object, float(separation), first.seed, cage.config_hash, scene, settings, first, extra
    )


def _query_settings(cage, trial: int) -> QuerySettings:
    return QuerySettings(
        planner=cage.planner.names[trial % len(cage.planner.names)],
        time_limit=cage.planner.time_limit,
        max_checks=cage.planner.checks,
        seed=cage.planner.seed + trial,
        resolution=cage.planner.resolution,
        contact=cage.tolerances.contact,
        margin=cage.tolerances.margin,
        clearance_floor=cage.tolerances.clearance_floor,
        # probes use no randomness: later trials would repeat the first one's
        probes=cage.planner.probes and trial == 0,
        space=Space(cage.space),
    )


def jobs_for(cage, separation: float, proof_fields: tuple = ()) -> list[QueryJob]:
    """The ``trials`` seeded queries of one cage at one separation.

    ``proof_fields`` are the fields of a proof that ran here and did not prove the cage; the trial-0 row carries
    them.
    """
    scene = cage.family.scene(separation)
    extra = tuple(cage.family.row_fields(separation).items())
    jobs = []
    for trial in range(cage.planner.trials):
        settings = _query_settings(cage, trial)
        exact = _exact_hold_problem(cage, separation) if trial == 0 else None
        fields = extra + (tuple(proof_fields) if trial == 0 else ())
        jobs.append(
            QueryJob(
                cage.name,
                cage.object,
                float(separation),
                trial,
                settings.seed,
                cage.config_hash,
                scene,
                settings,
                exact,
                fields,
            )
        )
    return jobs


#: Yaw step of the exact planar soft hold (radians); its error is inside its HELD / LOOSE verdicts.
EXACT_HOLD_YAW_STEP = math.radians(1.0)


def _exact_hold_problem(cage, separation: float) -> tuple | None:
    """The exact planar soft-hold question of a planar robots cage around a polygon, else ``None``."""
    family = cage.family
    outline = getattr(cage.object_spec, "outline", None)
    if cage.space != "planar" or outline is None or not hasattr(family, "robot_positions") or family.soft_layer <= 0:
        return None
    from .planar.free_space import Disc

    pose = cage.object_pose
    start = (float(pose[0, 3]), float(pose[1, 3]), math.atan2(pose[1, 0], pose[0, 0]))
    rigid = family.robot.param("radius")
    centres = [tuple(map(float, p)) for p in family.robot_positions(separation)]
    return (
        outline.polygon,
        start,
        [Disc(c, rigid) for c in centres],
        [Disc(c, rigid + family.soft_layer) for c in centres],
    )


def execute(job):
    """Run one job (runs inside a worker process).

    Returns
    -------
    outcome : QueryRow or ProofRecord
        A :class:`QueryJob`'s row, or a :class:`ProofJob`'s record.
    """
    from .planning import seed_process

    seed_process(job.seed)
    if isinstance(job, ProofChainJob):
        return _execute_chain(job)
    if isinstance(job, ProofJob):
        return _execute_proof(job)
    result = run_query(job.scene, job.settings)
    hold = exact = None
    if job.trial == 0 and result.verdict is Verdict.NO_ESCAPE_FOUND and has_soft_parts(job.scene):
        if job.exact_hold is not None:
            exact = _exact_hold(job.exact_hold)
        else:
            hold = soft_hold(job.scene, job.settings, job.seed)
    return QueryRow(
        cage=job.cage,
        object=job.object,
        separation=job.separation,
        trial=job.trial,
        seed=job.seed,
        planner=result.planner,
        verdict=result.verdict,
        found_by=result.found_by.value if result.found_by is not None else "",
        time_s=round(result.time_s, 6),
        states_checked=result.states_checked,
        plan_time_s=round(result.plan_time_s, 6),
        probe_time_s=round(result.probe_time_s, 6),
        certify_time_s=round(result.certify_time_s, 6),
        attempts=result.attempts,
        tunnels_caught=result.tunnels_caught,
        resolution=result.resolution,
        margin=result.margin,
        contact_tolerance=result.contact_tolerance,
        min_clearance=_finite_or_none(result.min_clearance),
        path_states=len(result.path),
        path_length=result.path_length,
        planned_path_length=_finite_or_none(result.planned_path_length),
        certify_steps=result.certify_steps,
        probe_checks=result.probe_checks,
        # the certified path itself (x, y, z, qw, qx, qy, qz per state), so that a viewer can replay it
        path=result.path.tolist() if result.verdict is Verdict.ESCAPED else None,
        invalid_pairs=";".join(result.invalid_pairs),
        message=result.message,
        # thin free space at the start: z in scene units, roll and pitch in degrees (None: planning did not run)
        slab=None if result.slab is None else result.slab.row(),
        soft_samples=None if hold is None else hold.samples,
        soft_loose=None if hold is None else hold.loose,
        soft_exact=exact,
        **dict(job.row_fields),
        config_hash=job.config_hash,
    )


def _execute_chain(job: ProofChainJob) -> tuple:
    """The records of a chain's proofs, up to and including the first one not proven."""
    from .proof import ProofChain

    chain = ProofChain(job.proofs[0].settings)
    records, shown = [], None

    def prove(scene):
        nonlocal shown
        result = chain.prove(scene)
        if result.proven and job.lengths is not None:
            from .proof import far_region
            from .proof.picture import component_of

            centre, radius = far_region(scene)
            shown = (len(records), scene, component_of(chain.trees[result.stage], centre, radius, scene.separation))
        return result

    for proof in job.proofs:
        records.append(_execute_proof(proof, prove))
        if records[-1].outcome in STOPPING_OUTCOMES:
            break
    if shown is not None:
        index, scene, component = shown
        records[index] = replace(records[index], picture=_component_png(component, scene, job.lengths))
    return tuple(records)


def _component_png(component, scene, lengths: tuple) -> bytes | None:
    """The picture of a proof's component as PNG bytes (``None`` if it cannot be drawn: the proof stands)."""
    import io

    from .proof.picture import plot_component

    buffer = io.BytesIO()
    try:
        plot_component(component, scene, buffer, units=lengths[0], scale=lengths[1])
    except Exception:  # a picture must never cost a proof
        log.exception("the picture of a proof failed")
        return None
    return buffer.getvalue()


def _execute_proof(job: ProofJob, prove=None) -> ProofRecord:
    """A proof's record; ``prove(scene) -> ProofResult`` (default: a fresh :func:`~cageplan.proof.prove_cage`)."""
    from .proof import prove_cage

    result = prove(job.scene) if prove is not None else prove_cage(job.scene, job.settings)
    fields = (
        ("proof", result.outcome.value),
        ("proof_slack", _finite_or_none(result.slack)),
        ("proof_cells", int(result.cells)),
        ("proof_time_s", round(result.time_s, 6)),
    )
    if not result.proven:
        return ProofRecord(job.key, result.outcome.value, fields)
    hold = None
    if has_soft_parts(job.scene):  # a proven cage is caged: the soft parts' hold decides grasp_max as usual
        hold = soft_hold(job.scene, job.query, job.seed)
    row = QueryRow(
        cage=job.cage,
        object=job.object,
        separation=job.separation,
        trial=0,
        seed=job.seed,
        planner="proof",
        verdict=Verdict.PROVEN,
        time_s=round(result.time_s, 6),
        contact_tolerance=result.contact_tolerance,
        message=f"proven caged: {result.message}; no planner ran at this separation",
        soft_samples=None if hold is None else hold.samples,
        soft_loose=None if hold is None else hold.loose,
        config_hash=job.config_hash,
        **dict(fields),
        **dict(job.row_fields),
    )
    return ProofRecord(job.key, result.outcome.value, fields, row)


def _finite_or_none(value: float) -> float | None:
    """A row's float, or ``None`` for nan (no such value: JSON has no nan)."""
    return None if value != value else float(value)


def _execute_in_worker(job):
    try:
        return execute(job)
    except Exception as exc:  # a crash in one query must not lose the batch
        log.exception("%s failed", job.label)
        raise RuntimeError(f"{job.label} failed: {exc}") from None


def _exact_hold(problem: tuple) -> str:
    """The verdict of the exact planar soft hold, as its text (an undecidable start counts as undecided)."""
    from .errors import CageplanError
    from .planar.free_space import soft_hold as exact_soft_hold

    polygon, start, rigid, soft = problem
    try:
        return exact_soft_hold(polygon, start, rigid, soft, yaw_step=EXACT_HOLD_YAW_STEP).verdict.value
    except CageplanError as exc:  # the oracle's start overlaps a rigid disc by more than the contact tolerance
        log.info("exact soft hold not decided: %s", exc)
        return "undecided"
