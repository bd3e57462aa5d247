"""Batch runner: queries in a process pool, checkpointed row by row.

Every query runs in a process of its own, forked from a clean fork server:
OMPL's RNG can only be seeded before it first samples, so a fresh process
per query is what makes ``seed`` reproducible whatever ran before it
(docs/architecture.md §10). Rows are appended to ``queries.jsonl`` as they finish, and
``--resume`` skips the keys already there.
"""

from __future__ import annotations

import logging
import math
import multiprocessing
import os
from pathlib import Path

from .checkpoint import ROWS_FILE, Checkpoint, key_of, read_rows, row_key  # noqa: F401  (re-exported)
from .cluster import ClusterPool
from .errors import ConfigError
from .jobs import (  # noqa: F401  (re-exported)
    PRELOAD,
    STOPPING_OUTCOMES,
    ProofChainJob,
    QueryJob,
    _execute_in_worker,
    execute,
    jobs_for,
    proof_job_for,
)
from .limits import DEFAULT_LIMITS
from .progress import NORMAL, BatchProgress
from .query import Verdict
from .rows import QueryRow
from .search import make_search, separation_verdict, summarize

log = logging.getLogger(__name__)


class Runner:
    """Runs every cage of a config.

    Parameters
    ----------
    config : Config
    out_dir : Path
    workers : int
    resume : bool
        Reuse rows of ``queries.jsonl`` whose keys match.
    progress : text stream or None
    verbosity : int
        ``progress.QUIET``, ``NORMAL`` (a bar, or a line per tenth) or ``VERBOSE`` (a line per query too).
    scheduler : str or None
        Address of a dask.distributed scheduler: the queries run on its
        workers instead of a local pool (:class:`~cageplan.cluster.ClusterPool`).
    pictures : bool
        Draw ``plots/<cage>-proof.png``, the component of the largest proven separation
        (:mod:`cageplan.proof.picture`).
    """

    def __init__(
        self,
        config,
        out_dir: Path,
        workers: int = 1,
        resume: bool = False,
        progress=None,
        scheduler: str | None = None,
        overwrite: bool = False,
        max_queries: int = DEFAULT_LIMITS.queries,
        verbosity: int = NORMAL,
        pictures: bool = True,
    ):
        self.config = config
        self.out_dir = Path(out_dir)
        self.workers = max(1, int(workers))
        self.resume = resume
        self.overwrite = overwrite
        self.max_queries = max_queries
        self.progress_stream = progress
        self.verbosity = verbosity
        self.scheduler = scheduler
        self.pictures = pictures
        self.reused = 0
        self.foreign = 0
        #: Per cage, the lowest separation whose proof did not prove it: no proof runs at or above it.
        self.proof_ceiling: dict[str, float] = {}
        #: Per cage, the separation whose proof picture ``plots/<cage>-proof.png`` shows.
        self.proof_pictures: dict[str, float] = {}

    def run(self) -> tuple[list, list[QueryRow]]:
        """Run the batch.

        Returns
        -------
        summaries : list of CageSummary
        rows : list of QueryRow
        """
        check_query_budget(self.config, self.max_queries)
        checkpoint = Checkpoint(
            self.out_dir,
            resume=self.resume,
            overwrite=self.overwrite,
            hashes={cage.config_hash for cage in self.config.cages},
        )
        with checkpoint:
            self.foreign = checkpoint.foreign
            if self.resume:
                log.info("resuming: %d finished queries found in %s", len(checkpoint.done), checkpoint.path)
            return self._run(checkpoint)

    def _run(self, checkpoint: Checkpoint) -> tuple[list, list[QueryRow]]:
        if not self.resume:  # a proof picture of an earlier run must not stand for this one's
            for cage in self.config.cages:
                (self.out_dir / "plots" / f"{cage.name}-proof.png").unlink(missing_ok=True)
        searches = {cage.name: make_search(cage) for cage in self.config.cages}
        cages = {cage.name: cage for cage in self.config.cages}
        collected: dict[str, list[QueryRow]] = {name: [] for name in cages}
        progress = BatchProgress(
            self.progress_stream,
            self.config.lengths,
            self.verbosity,
            total=sum(query_upper_bound(cage) for cage in self.config.cages),
        )
        self.progress = progress
        try:
            self._loop(checkpoint, searches, cages, collected, progress)
        finally:
            progress.close()  # a live bar must give the terminal back, whatever stopped the batch
        order = {cage.name: i for i, cage in enumerate(self.config.cages)}
        rows = sorted(
            (row for name in cages for row in collected[name]),
            key=lambda r: (order[r.cage], r.separation, r.trial),
        )
        summaries = [summarize(cage, self.config.units, collected[cage.name]) for cage in self.config.cages]
        return summaries, rows

    def _loop(self, checkpoint, searches, cages, collected, progress) -> None:
        """Rounds of jobs until every search is done: each round is the searches' next separations.

        A round first proves the separations of cages whose ``proof`` runs (:class:`~cageplan.jobs.ProofJob`);
        a proven separation's one row is its proof, and only the others get their trials' queries.
        """
        done = checkpoint.done
        pool_context = ClusterPool(self.scheduler) if self.scheduler else _Pool(self.workers)
        with pool_context as pool:
            while True:
                wanted = [(name, s) for name, search in searches.items() for s in search.next_separations()]
                if not wanted:
                    break
                proven, fields = self._prove(pool, checkpoint, cages, wanted, progress)
                jobs = [
                    job
                    for name, separation in wanted
                    if (name, separation) not in proven
                    for job in jobs_for(cages[name], separation, fields.get((name, separation), ()))
                ]
                batch: dict[tuple, QueryRow] = {}
                todo = []
                for job in jobs:
                    if job.key in done:
                        batch[job.key] = done[job.key]
                        self.reused += 1
                        progress.update(done[job.key], reused=True)
                    else:
                        todo.append(job)
                for row in pool.map_unordered(todo):
                    checkpoint.append(row)
                    batch[row.key] = row
                    progress.update(row)
                by_cage: dict[tuple, list] = {}
                for (name, separation), row in proven.items():
                    collected[name].append(row)
                    by_cage[(name, separation)] = [row.verdict]
                for job in jobs:
                    collected[job.cage].append(batch[job.key])
                    by_cage.setdefault((job.cage, job.separation), []).append(batch[job.key].verdict)
                for (name, separation), verdicts in by_cage.items():
                    searches[name].record(separation, separation_verdict(verdicts))
        progress.set_total(progress.counts.done)

    def _prove(self, pool, checkpoint, cages, wanted, progress) -> tuple[dict, dict]:
        """Prove the separations that want it; ``(proven rows, proof fields of the others)`` by (cage, s).

        Each cage's proofs go upwards in one worker (:class:`~cageplan.jobs.ProofChainJob`; the cages' chains run
        side by side), each taking over the cells of the one before, and stop at the first separation that is
        not proven: a wider cage is rarely proven where a tighter one was not, and every failed proof costs up
        to its whole budget. Separations at or above a cage's lowest unproven one (:attr:`proof_ceiling`, kept
        across rounds, so a bisection is not proven above it either) get no proof. An invalid start does not
        stop the chain: the cage is not tight there, it is impossible.
        """
        done = checkpoint.done
        proven, fields = {}, {}
        chains = []
        by_cage: dict[str, list[float]] = {}
        for name, separation in sorted(wanted, key=lambda item: item[1]):
            if cages[name].proof.runs_for(cages[name]):
                by_cage.setdefault(name, []).append(separation)
        for name, separations in by_cage.items():
            todo = []
            for separation in separations:
                if separation >= self.proof_ceiling.get(name, math.inf):
                    break
                job = proof_job_for(cages[name], separation)
                earlier = done.get(job.key)
                if earlier is None:
                    todo.append(job)
                elif earlier.verdict is Verdict.PROVEN:  # resumed: the trial-0 row says what the proof found
                    proven[(name, separation)] = earlier
                    self.reused += 1
                    progress.update(earlier, reused=True)
                elif earlier.proof in STOPPING_OUTCOMES:
                    self._lower_ceiling(name, separation)
            if todo:
                lengths = (self.config.lengths.display, self.config.lengths.scale) if self.pictures else None
                chains.append(ProofChainJob(tuple(todo), lengths))
        proofs = {job.key: job for chain in chains for job in chain.proofs}
        for records in pool.map_unordered(chains):
            for record in records:
                job = proofs[record.job_key]
                if record.proven:
                    checkpoint.append(record.row)
                    progress.update(record.row)
                    proven[(job.cage, job.separation)] = record.row
                    if record.picture is not None:
                        self._keep_picture(job.cage, job.separation, record.picture)
                else:
                    fields[(job.cage, job.separation)] = record.fields
                    if record.outcome in STOPPING_OUTCOMES:
                        self._lower_ceiling(job.cage, job.separation)
        return proven, fields

    def _keep_picture(self, cage: str, separation: float, png: bytes) -> None:
        """Write ``plots/<cage>-proof.png``, the picture of the largest separation proven so far in this run."""
        if separation < self.proof_pictures.get(cage, -math.inf):
            return
        self.proof_pictures[cage] = separation
        path = self.out_dir / "plots" / f"{cage}-proof.png"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(png)

    def _lower_ceiling(self, cage: str, separation: float) -> None:
        self.proof_ceiling[cage] = min(self.proof_ceiling.get(cage, math.inf), separation)
        log.info("proofs of %s stop at s = %.6g and above: not proven there", cage, separation)


def _quiet_worker() -> None:
    """Workers leave Ctrl-C to the parent, which stops them and keeps the finished rows."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


class _Pool:
    """A pool whose every task gets a fresh process forked from a clean server."""

    def __init__(self, workers: int):
        self.workers = workers
        self._pool = None

    def __enter__(self):
        return self

    def map_unordered(self, jobs):
        if not jobs:
            return iter(())
        if self._pool is None:
            context = multiprocessing.get_context("forkserver")
            context.set_forkserver_preload(PRELOAD)
            self._pool = context.Pool(self.workers, initializer=_quiet_worker, maxtasksperchild=1)
        return self._pool.imap_unordered(_execute_in_worker, jobs)

    def __exit__(self, *exc):
        if self._pool is not None:
            if exc[0] is None:
                self._pool.close()
            else:
                self._pool.terminate()
            self._pool.join()
        return False


def query_upper_bound(cage) -> int:
    """The most queries a cage's search can run: every sweep value, or a full bisection."""
    trials = cage.planner.trials
    if cage.search == "sweep":
        return len(cage.separation.values) * trials
    span = cage.separation.high - cage.separation.low
    steps = max(0, math.ceil(math.log2(max(span / cage.separation.tolerance, 1.0))))
    return (2 + steps) * trials


def check_query_budget(config, max_queries: int) -> None:
    """Refuse, before any work, a batch of more than ``max_queries`` queries."""
    counts = [(index, cage, query_upper_bound(cage)) for index, cage in enumerate(config.cages)]
    total = sum(count for _, _, count in counts)
    if total <= max_queries:
        return
    largest = sorted(counts, key=lambda item: -item[2])[:3]
    detail = "; ".join(f"cages[{i}] ({cage.name}): {count}" for i, cage, count in largest)
    raise ConfigError(
        [
            f"batch: up to {total} queries, more than the limit of {max_queries} ({detail}); "
            "raise it with --max-queries if you mean it"
        ],
        source=str(config.path),
    )


def default_workers() -> int:
    return max(1, min(os.cpu_count() or 1, 2))
