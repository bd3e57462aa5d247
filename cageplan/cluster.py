"""Queries on a dask.distributed cluster (``verify --scheduler``, the ``distributed`` extra).

The caller builds every job, scene included, so a config's files need only be
readable where ``verify`` runs; the workers need only cageplan installed.
Rows come back to the caller as they finish and are checkpointed there, so
``--resume`` works as with the local pool, and after losing the scheduler it
can finish the batch locally or on another cluster.

Each query still runs in a fresh process (OMPL's RNG can only be seeded
before it first samples). A ``dask worker`` runs its tasks in a daemonic
process under its nanny, and multiprocessing forbids those to have
children, so each worker thread starts a query server with
:func:`subprocess.Popen` (:mod:`cageplan.query_server`): warm after one
import of the heavy modules, it forks a child per query. One server per
thread keeps ``--nthreads N`` at N concurrent queries.

Losing a worker loses nothing: the scheduler reruns the queries it was
running on the other workers (up to ``distributed.scheduler.allowed-failures``
deaths per query), and each query's row is yielded once, when its future
completes. Losing the scheduler stops the batch with a
:class:`~cageplan.errors.CageplanError`, and so does a scheduler left without
workers for :data:`NO_WORKERS_TIMEOUT_S`: a worker whose cageplan lacks these
modules closes on its first query instead of failing it, and the batch
would otherwise wait for ever.
"""

from __future__ import annotations

import logging
import pickle
import queue
import subprocess
import sys
import threading
import time
from concurrent.futures import CancelledError

from .errors import CageplanError
from .query_server import read_frame, write_frame

log = logging.getLogger(__name__)

#: Seconds to connect to the scheduler. The client also keeps trying to
#: reconnect this long after losing it, in the background, while the batch
#: already stops.
CONNECT_TIMEOUT_S = 30
#: Seconds to close the client; a dead scheduler must not hold up the exit.
CLOSE_TIMEOUT_S = 5
#: Seconds between checks of the connection and the workers while waiting for rows.
HEALTH_POLL_S = 1.0
#: Seconds the batch waits for a worker when the scheduler has none. Long
#: enough for a restarted or newly queued worker to join; a worker that cannot
#: import cageplan's modules closes on its first query, and then this ends the wait.
NO_WORKERS_TIMEOUT_S = 120.0

_MISSING_EXTRA = (
    "--scheduler needs dask.distributed, which is not installed; install it with: pip install 'cageplan[distributed]'"
)


def job_label(job) -> str:
    """How messages name a job, after the word "query" (the local pool's words, :attr:`QueryJob.label`)."""
    return job.label.removeprefix("query ")


class QueryHelper:
    """A query server process (:mod:`cageplan.query_server`) owned by one thread.

    Parameters
    ----------
    command : list of str, optional
        The server's command line; by default this interpreter running
        ``-m cageplan.query_server``.
    """

    def __init__(self, command: list[str] | None = None):
        self.command = command or [sys.executable, "-m", "cageplan.query_server"]
        # stderr is inherited: the server's tracebacks belong in the worker's log
        self.process = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, bufsize=0)

    @property
    def alive(self) -> bool:
        return self.process.poll() is None

    def run(self, label: str, payload: bytes) -> dict:
        """Run one pickled job in a fresh child of the server and return its row.

        Parameters
        ----------
        label : str
            The query's name in error messages.
        payload : bytes
            The pickled :class:`~cageplan.jobs.QueryJob`.

        Raises
        ------
        RuntimeError
            The query raised, or its process or the server died.
        """
        try:
            write_frame(self.process.stdin.fileno(), payload)
            reply = read_frame(self.process.stdout.fileno())
        except (OSError, EOFError):
            reply = None
        if reply is None:
            self.close()
            raise RuntimeError(
                f"query {label} failed: its query server (pid {self.process.pid}) ended with code "
                f"{self.process.returncode}; the worker's log has its output"
            )
        status, *detail = pickle.loads(reply)
        if status == "ok":
            return detail[0]
        message, trace = detail
        if trace:
            log.error("query %s failed in its process:\n%s", label, trace)
        raise RuntimeError(f"query {label} failed: {message}")

    def close(self, timeout: float = 5.0) -> None:
        """Close the server's stdin, which ends it (and a query it runs)."""
        for stream in (self.process.stdin, self.process.stdout):
            try:
                stream.close()
            except OSError:
                pass
        try:
            self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()

    def __del__(self):
        # a thread's helper goes with the thread-local storage of a finished thread
        if getattr(self, "process", None) is not None and self.process.poll() is None:
            self.close()


_local = threading.local()


def thread_helper() -> QueryHelper:
    """This thread's query server, started on first use (or after it died)."""
    helper = getattr(_local, "helper", None)
    if helper is None or not helper.alive:
        helper = _local.helper = QueryHelper()
        log.info("started query server pid %d for thread %s", helper.process.pid, threading.current_thread().name)
    return helper


def cageplan_query(label: str, payload: bytes) -> dict:
    """The dask task: run one pickled job in a fresh process on this worker.

    The job arrives pickled by the caller and is unpickled only in the
    query's own process, so the worker itself never imports OMPL or builds
    a scene.
    """
    return thread_helper().run(label, payload)


class ClusterPool:
    """Queries on the workers of a dask.distributed cluster.

    Used like the local pool: a context manager whose
    :meth:`map_unordered` yields each job's row once, as it finishes.

    Parameters
    ----------
    address : str
        The scheduler, e.g. ``tcp://10.0.0.5:8786``.
    """

    def __init__(self, address: str):
        self.address = address
        self._client = None
        self._workers: set[str] = set()
        self._no_workers_since: float | None = None  # monotonic time the last worker left
        self._pending: set = set()  # keys of this pool's unfinished futures

    def __enter__(self):
        try:
            from distributed import Client
        except ImportError:
            raise CageplanError(_MISSING_EXTRA) from None
        try:
            self._client = Client(self.address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise CageplanError(f"--scheduler: cannot reach the dask scheduler at {self.address!r}: {exc}") from None
        try:
            self._workers = set(self._worker_info())
            if not self._workers:
                self._no_workers_since = time.monotonic()
                log.warning(
                    "the dask scheduler at %s has no workers yet; the queries wait up to %.0f s for one to connect",
                    self.address,
                    NO_WORKERS_TIMEOUT_S,
                )
            self._check_versions()
            # Scheduler events say when a worker leaves, and which tasks it was running.
            self._client.subscribe_topic("all", self._on_event)
        except (OSError, TimeoutError) as exc:
            self.__exit__(None, None, None)  # a failed __enter__ gets no __exit__ from the with statement
            raise self._scheduler_lost(exc) from None
        return self

    def _worker_info(self) -> dict:
        try:
            info = self._client.scheduler_info(n_workers=-1)  # some versions list only 5 workers by default
        except TypeError:  # versions without the argument list them all
            info = self._client.scheduler_info()
        return info.get("workers", {})

    def _check_versions(self) -> None:
        """Warn about workers whose cageplan differs from ours: their rows could differ too."""
        try:
            versions = self._client.get_versions(packages=["cageplan"])
        except Exception:  # only a diagnosis: never stop a batch for it
            log.debug("could not compare package versions", exc_info=True)
            return
        ours = versions.get("client", {}).get("packages", {}).get("cageplan")
        for worker, info in sorted(versions.get("workers", {}).items()):
            theirs = info.get("packages", {}).get("cageplan")
            if theirs != ours:
                log.warning(
                    "worker %s has cageplan %s, this machine %s; install the same cageplan on every worker",
                    worker,
                    theirs or "(not installed)",
                    ours,
                )

    def _on_event(self, event) -> None:
        """Handle a scheduler event (runs on the client's event-loop thread)."""
        _, message = event
        if not isinstance(message, dict):
            return
        action = message.get("action")
        worker = message.get("worker")
        if action == "add-worker" and worker:
            if self._no_workers_since is not None:
                log.warning("worker %s joined; the queries continue", worker)
            self._workers.add(worker)
            self._no_workers_since = None
        elif action == "remove-worker" and worker:
            self._workers.discard(worker)
            if not self._workers and self._no_workers_since is None:
                self._no_workers_since = time.monotonic()
            keys = set(message.get("processing-tasks", ())) | set(message.get("lost-computed-tasks", ()))
            count = len(keys & self._pending)
            queries = f"{count} unfinished {'query' if count == 1 else 'queries'}"
            if not self._workers:
                log.warning(
                    "worker %s lost, and no workers are left; the batch's queries wait up to %.0f s for one to connect",
                    worker,
                    NO_WORKERS_TIMEOUT_S,
                )
            elif count:
                log.warning(
                    "worker %s lost; its %s %s retried on the other workers",
                    worker,
                    queries,
                    "is" if count == 1 else "are",
                )
            else:
                log.info("worker %s left; none of this batch's queries were running on it", worker)

    def map_unordered(self, jobs):
        """Run the jobs on the cluster; yield each one's row as it finishes."""
        jobs = list(jobs)
        if not jobs:
            return iter(())
        return self._rows(jobs)

    def _rows(self, jobs):
        from distributed import KilledWorker

        labels = [job_label(job) for job in jobs]
        payloads = [pickle.dumps(job, protocol=pickle.HIGHEST_PROTOCOL) for job in jobs]
        try:
            futures = self._client.map(cageplan_query, labels, payloads, pure=False)
        except (OSError, TimeoutError) as exc:
            raise self._scheduler_lost(exc) from None
        label_of = {future.key: label for future, label in zip(futures, labels)}
        self._pending.update(label_of)
        # A future's done-callback fires once, however often its query was
        # rerun after a worker died: each job gives exactly one row.
        finished: queue.SimpleQueue = queue.SimpleQueue()
        for future in futures:
            future.add_done_callback(finished.put)
        try:
            for _ in futures:
                future = self._next_finished(finished)
                try:
                    row = future.result()
                except KilledWorker as exc:
                    allowed = getattr(exc, "allowed_failures", None)
                    limit = "" if allowed is None else f" ({allowed})"
                    raise CageplanError(
                        f"query {label_of[future.key]}: more workers died while running it than the scheduler's "
                        f"distributed.scheduler.allowed-failures{limit} allows (the workers' logs say why); "
                        "the finished rows are saved; rerun with --resume"
                    ) from None
                except ImportError as exc:
                    raise CageplanError(
                        f"a dask worker cannot run the queries ({type(exc).__name__}: {exc}); install the same "
                        "cageplan on every worker; the finished rows are saved; rerun with --resume"
                    ) from None
                except CancelledError as exc:
                    # losing the scheduler cancels every future of the client
                    if getattr(exc, "reason", None) == "scheduler-connection-lost" or self._client.status != "running":
                        raise self._scheduler_lost(exc) from None
                    raise CageplanError(
                        f"query {label_of[future.key]} was cancelled on the cluster ({exc}); the finished rows are "
                        "saved; rerun with --resume"
                    ) from None
                except (OSError, TimeoutError) as exc:  # a closed comm (an OSError) while fetching a row
                    raise self._scheduler_lost(exc) from None
                self._pending.discard(future.key)
                future.release()  # the row is here now; let the cluster forget it
                yield row
        finally:
            unfinished = [future for future in futures if future.key in self._pending]
            self._pending.difference_update(label_of)
            if unfinished and self._client.status == "running":
                try:
                    self._client.cancel(unfinished)
                except Exception:  # best effort: the scheduler forgets them anyway when we disconnect
                    log.debug("could not cancel %d queries", len(unfinished), exc_info=True)

    def _next_finished(self, finished: queue.SimpleQueue):
        """The next finished future; raises if the cluster can no longer finish any."""
        while True:
            try:
                return finished.get(timeout=HEALTH_POLL_S)
            except queue.Empty:
                self._check_health()

    def _check_health(self) -> None:
        if self._client.status != "running":  # reconnecting, or closed after failing to
            raise self._scheduler_lost(ConnectionError(f"the client is {self._client.status}"))
        since = self._no_workers_since
        if since is None or time.monotonic() - since < NO_WORKERS_TIMEOUT_S:
            return
        # the events may have missed a worker that joined as we subscribed
        self._workers = set(self._worker_info())
        if self._workers:
            self._no_workers_since = None
            return
        raise CageplanError(
            f"the dask scheduler at {self.address} has had no workers for {NO_WORKERS_TIMEOUT_S:.0f} s; a worker "
            "that cannot import this cageplan closes when it receives a query (its log says so); the finished rows "
            "are saved; rerun with --resume (locally or on a new cluster)"
        )

    def _scheduler_lost(self, exc: BaseException) -> CageplanError:
        if getattr(exc, "reason", None) == "scheduler-connection-lost":
            reason = "the connection closed"
        else:
            reason = f"{type(exc).__name__}: {exc}"
        return CageplanError(
            f"lost the dask scheduler at {self.address}: {reason}; the finished rows are saved; "
            "rerun with --resume (locally or on a new cluster)"
        )

    def __exit__(self, *exc):
        if self._client is not None:
            client_log = logging.getLogger("distributed.client")
            # Closing a client that is trying to reconnect ends its retry loop,
            # which then logs "Failed to reconnect ... after 30.00 seconds"
            # however long it tried: our own message already says what happened.
            client_log.addFilter(_drop_reconnect_failure)
            try:
                self._client.close(timeout=CLOSE_TIMEOUT_S)
            except Exception:  # the scheduler is gone: nothing left to close cleanly
                log.debug("closing the dask client failed", exc_info=True)
            finally:
                client_log.removeFilter(_drop_reconnect_failure)
            self._client = None
        return False


def _drop_reconnect_failure(record: logging.LogRecord) -> bool:
    return not str(record.msg).startswith("Failed to reconnect to scheduler")
