"""The Python API: one query, one proof, a whole batch, with the CLI's defaults.

>>> import cageplan
>>> config = cageplan.load_config("examples/quickstart.yaml")
>>> scene = config.cages[0].family.scene(40)       # s = 40 in the config's units (mm)
>>> cageplan.escape(scene).verdict              # doctest: +SKIP
<Verdict.ESCAPED: 'escaped'>

Seeding. OMPL seeds its process-wide RNG once, before its first sample; a
second seed in the same process is ignored. :func:`escape` therefore runs
each query in a fresh process by default (``isolated=True``), exactly as
``verify`` does, so the same scene and seed give the same answer whatever ran
before. ``isolated=False`` runs in this process (no fork, a few ms less);
its seed applies only if nothing in the process has planned yet, and a
warning says so otherwise.
"""

from __future__ import annotations

import logging
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .config import load_config
from .errors import ConfigError
from .limits import DEFAULT_LIMITS
from .progress import NORMAL, QUIET, status_lines
from .query import EscapeResult, QuerySettings, run_query

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class BatchResult:
    """What :func:`verify` returns.

    Attributes
    ----------
    summaries : tuple of CageSummary
        One per cage, in config order: ``caged_max``, ``escape_min``, ...
    rows : tuple of QueryRow
        Every query's row (``row.to_dict()`` is its line in ``queries.jsonl``).
    out_dir : Path or None
        Where the outputs were written (``None``: not kept).
    resumed : int
        Rows taken from the checkpoint by ``resume`` (not recomputed).
    """

    summaries: tuple
    rows: tuple
    out_dir: Path | None
    resumed: int = 0

    def summary(self, cage: str):
        """The summary of one cage by name."""
        for summary in self.summaries:
            if summary.cage == cage:
                return summary
        raise KeyError(f"no cage {cage!r}; cages: {', '.join(s.cage for s in self.summaries)}")


def default_settings(**overrides) -> QuerySettings:
    """The settings of ``verify``'s first trial at a separation (the shared defaults), with overrides."""
    import dataclasses

    return dataclasses.replace(QuerySettings(), **overrides)


def escape(scene, settings: QuerySettings | None = None, *, isolated: bool = True) -> EscapeResult:
    """Can the object of ``scene`` escape? A certified answer within the settings' budget.

    Parameters
    ----------
    scene : Scene
        E.g. ``config.cages[i].family.scene(separation)``.
    settings : QuerySettings, optional
        Planner, budget, seed and tolerances; default :func:`default_settings`.
    isolated : bool
        Run in a fresh process so that ``settings.seed`` applies (see the
        module docstring). ``False`` runs here.

    Returns
    -------
    result : EscapeResult
        ``result.verdict`` is a :class:`~cageplan.query.Verdict`; an escape
        carries its certified path.
    """
    settings = settings if settings is not None else default_settings()
    if not isolated:
        from .planning import seed_process

        if not seed_process(settings.seed):
            log.warning(
                "OMPL was seeded earlier in this process: seed %d is not applied (use isolated=True)", settings.seed
            )
        return run_query(scene, settings)
    import multiprocessing

    from .jobs import PRELOAD

    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(PRELOAD)
    with context.Pool(1, maxtasksperchild=1) as pool:
        return pool.apply(_escape_seeded, (scene, settings))


def prove(scene, settings=None):
    """Is the object of ``scene`` provably caged? A sound proof, or "not proven" (never "escapes").

    The other half of :func:`escape`: an escape is certified, and a cage can be proven
    (:mod:`cageplan.proof`). The proof needs no seed (it samples nothing) and runs in this process.

    Parameters
    ----------
    scene : Scene
        E.g. ``config.cages[i].family.scene(separation)``.
    settings : ProofSettings, optional
        Budget (``budget_s``, ``max_cells``) and resolution (``min_cell``); default ``ProofSettings()``, 60 s.

    Returns
    -------
    result : ProofResult
        ``result.outcome`` is a :class:`~cageplan.proof.ProofOutcome` (``PROVEN``, ``NOT_PROVEN``,
        ``BUDGET_EXHAUSTED`` or ``INVALID_START``), with the cells, floods, slack and time it took.
    """
    from .proof import ProofSettings, prove_cage

    return prove_cage(scene, settings if settings is not None else ProofSettings())


def _escape_seeded(scene, settings: QuerySettings) -> EscapeResult:
    from .planning import seed_process

    seed_process(settings.seed)
    return run_query(scene, settings)


def verify(
    config,
    out=None,
    workers: int = 1,
    *,
    resume: bool = False,
    overwrite: bool = False,
    max_queries: int = DEFAULT_LIMITS.queries,
    plots: bool = False,
    scheduler: str | None = None,
    progress=None,
    verbosity: int = NORMAL,
) -> BatchResult:
    """Run the escape-distance batch of a config, as ``cageplan verify`` does.

    Parameters
    ----------
    config : Config, path-like or dict
        A loaded config, a YAML file or a mapping (see :func:`~cageplan.config.load_config`).
    out : path-like, optional
        Output folder for the checkpoint, tables and (with ``plots``) plots.
        ``None``: a temporary folder, removed afterwards.
    workers : int
        Local worker processes.
    resume, overwrite : bool
        As ``--resume`` and ``--overwrite``.
    max_queries : int
        Refuse larger batches (``--max-queries``).
    plots : bool
        Write the PNG plots too.
    scheduler : str, optional
        A dask.distributed scheduler's address: run the queries on its workers.
    progress : text stream, optional
        Where the preflight lines and the batch's progress go (``None``: nowhere).
    verbosity : int
        ``cageplan.progress.QUIET``, ``NORMAL`` or ``VERBOSE``.

    Returns
    -------
    result : BatchResult

    Raises
    ------
    ConfigError
        A bad config, or a cage that cannot start at any separation (preflight).
    """
    import time

    from .preflight import preflight_problems
    from .report.outputs import write_outputs
    from .runner import Runner, check_query_budget

    if not hasattr(config, "cages"):
        config = load_config(config)
    config.build()  # every cage's build problems in one ConfigError, before any query
    check_query_budget(config, max_queries)  # before preflight's collision checks
    problems = preflight_problems(config, report=status_lines(progress if verbosity > QUIET else None))
    if problems:
        raise ConfigError(problems, source=str(config.path))
    began = time.time()

    def run(folder: Path) -> BatchResult:
        runner = Runner(
            config,
            folder,
            workers=workers,
            resume=resume,
            overwrite=overwrite,
            max_queries=max_queries,
            progress=progress,
            scheduler=scheduler,
            verbosity=verbosity,
            pictures=plots,
        )
        summaries, rows = runner.run()
        write_outputs(
            config,
            folder,
            summaries,
            rows,
            started=began,
            workers=scheduler or workers,
            plots=plots,
            resumed=runner.reused,
        )
        return BatchResult(tuple(summaries), tuple(rows), folder if out is not None else None, runner.reused)

    if out is not None:
        return run(Path(out))
    with tempfile.TemporaryDirectory(prefix="cageplan-") as scratch:
        return run(Path(scratch))
