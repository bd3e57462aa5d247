"""``verify --scheduler`` on real dask processes on 127.0.0.1, started as the README says.

A ``dask worker`` runs its tasks in a daemonic process under a nanny, which
``LocalCluster(processes=False)`` would hide (issue #16). These tests run the
README's own commands, then lose a worker and the scheduler mid-batch.
"""

import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_cli_runner import comparable

from cageplan.cli import main
from cageplan.config import load_config
from cageplan.runner import Runner, read_rows

REPO = Path(__file__).resolve().parents[1]
DASK = Path(sys.executable).parent / "dask"

# Eight queries: six caged ones that use their whole check budget (0.2-0.4 s
# each, long enough to lose a process in the middle of one) and two escapes.
# A check budget makes every row independent of the machine's load.
BATCH = """
units: m
planner: {name: [RRT, RRTConnect], time_limit: 10, checks: 40000, trials: 2, seed: 5}
objects:
  ring: {primitive: {type: torus, major_radius: 0.04, minor_radius: 0.008}}
cages:
  - name: ring
    object: ring
    object_pose: {position: [0, 0, 0.008]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      - {name: finger, primitive: {type: cylinder, radius: 0.004, height: 0.15}, pose: {position: [0, 0, 0.075]}, direction: [0, 0, 1]}
      - {name: palm, primitive: {type: box, extents: [0.3, 0.3, 0.01]}, pose: {position: [0, 0, 0.155]}}
    separation: {values: [0.010, 0.012, 0.014, 0.022]}
"""
QUERIES = 8


def environment() -> dict:
    """The environment of every process started here: this checkout's cageplan first."""
    path = os.pathsep.join(filter(None, [str(REPO), os.environ.get("PYTHONPATH")]))
    return dict(os.environ, PYTHONPATH=path)


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def is_query_server(process) -> bool:
    import psutil

    try:
        return "cageplan.query_server" in " ".join(process.cmdline())
    except psutil.Error:
        return False


def ended(processes, timeout: float) -> bool:
    """Whether every process is gone (or a zombie nobody reaped) within ``timeout`` seconds."""
    import psutil

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        alive = []
        for process in processes:
            try:
                if process.status() != psutil.STATUS_ZOMBIE:
                    alive.append(process)
            except psutil.NoSuchProcess:
                pass
        if not alive:
            return True
        time.sleep(0.05)
    return False


class DaskProcesses:
    """One ``dask scheduler`` and some ``dask worker``s on 127.0.0.1, run as the README says.

    Parameters
    ----------
    log_dir : Path
        Where each process's output goes (``scheduler.log``, ``worker0.log``, ...).
    workers, nthreads : int
        ``dask worker ... --nthreads NTHREADS``, ``workers`` times.
    new_sessions : bool
        Run each in a session of its own, so that cleanup reaches everything
        it started, query servers included, even after its leader died. A
        benchmark keeps them in its own session instead: with the kernel's
        autogroup scheduling every session gets its own share of a busy CPU.
    """

    def __init__(self, log_dir: Path, workers: int = 2, nthreads: int = 1, new_sessions: bool = True):
        self.log_dir = Path(log_dir)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.count = workers
        self.nthreads = nthreads
        self.new_sessions = new_sessions
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.scheduler = None
        self.workers = []
        self._logs = []

    def _start(self, name: str, command: list) -> subprocess.Popen:
        log = open(self.log_dir / f"{name}.log", "w")
        self._logs.append(log)
        return subprocess.Popen(
            [str(part) for part in command],
            stdout=log,
            stderr=subprocess.STDOUT,
            env=environment(),
            start_new_session=self.new_sessions,
        )

    def start(self, timeout: float = 60) -> "DaskProcesses":
        """Start every process and wait until the workers have registered."""
        from distributed import Client

        self.scheduler = self._start("scheduler", [DASK, "scheduler", "--host", "127.0.0.1", "--port", self.port])
        # workers retry until the scheduler listens: no need to wait for it first
        for index in range(self.count):
            self.workers.append(
                self._start(f"worker{index}", [DASK, "worker", self.address, "--nthreads", self.nthreads])
            )
        with Client(self.address, timeout=timeout, set_as_default=False) as client:  # waits for the scheduler
            if self.count:
                client.wait_for_workers(self.count, timeout=timeout)
        return self

    def log(self, name: str) -> str:
        return (self.log_dir / f"{name}.log").read_text()

    def tree(self, index: int) -> list:
        """The processes of worker ``index``: its nanny (the ``dask worker`` command) and all below it."""
        import psutil

        try:
            nanny = psutil.Process(self.workers[index].pid)
            return [nanny, *nanny.children(recursive=True)]
        except psutil.NoSuchProcess:
            return []

    def query_servers(self, index: int) -> list:
        return [p for p in self.tree(index) if is_query_server(p) and not is_query_server(p.parent() or p)]

    def running_queries(self, index: int) -> list:
        """Forked query processes running under worker ``index``'s query servers."""
        import psutil

        queries = []
        for server in self.query_servers(index):
            try:
                queries.extend(server.children())
            except psutil.NoSuchProcess:
                pass
        return queries

    def kill_worker(self, index: int) -> list:
        """SIGKILL worker ``index``'s dask processes (nanny, worker), as when they crash.

        Returns
        -------
        list of psutil.Process
            The query servers and queries it left, which must end on their own.
        """
        import psutil

        tree = self.tree(index)
        left = [p for p in tree if is_query_server(p)]
        for process in tree:
            if process not in left:
                try:
                    process.send_signal(signal.SIGKILL)
                except psutil.NoSuchProcess:
                    pass
        self.workers[index].wait(10)
        return left

    def kill_scheduler(self) -> None:
        self.scheduler.kill()
        self.scheduler.wait(10)

    def close(self) -> None:
        """Stop everything: SIGTERM, then SIGKILL to whatever is left of each process tree.

        Workers go first: a closing worker tells its scheduler, and waits for
        one that is already going.
        """
        import psutil

        processes = [p for p in [*self.workers, self.scheduler] if p is not None]
        descendants = []
        for process in processes:
            try:
                descendants.extend(psutil.Process(process.pid).children(recursive=True))
            except psutil.NoSuchProcess:
                pass
        for process in processes:
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(5)
                except subprocess.TimeoutExpired:
                    pass
        for process in processes:
            if self.new_sessions:
                try:
                    os.killpg(process.pid, signal.SIGKILL)  # whatever is left in its session
                except (ProcessLookupError, PermissionError):
                    pass
            else:
                process.kill()
            process.wait(10)
        for process in descendants:
            try:
                process.kill()
            except psutil.NoSuchProcess:
                pass
        for log in self._logs:
            log.close()


@pytest.fixture
def start_cluster(tmp_path):
    """Start a DaskProcesses cluster (closed after the test)."""
    clusters = []

    def start(workers: int, nthreads: int) -> DaskProcesses:
        cluster = DaskProcesses(tmp_path / f"dask{len(clusters)}", workers=workers, nthreads=nthreads)
        clusters.append(cluster)
        return cluster.start()

    yield start
    for cluster in clusters:
        cluster.close()


@pytest.fixture
def run_verify():
    """Start ``python -m cageplan verify ...`` (killed after the test if still running)."""
    started = []

    def run(*args) -> subprocess.Popen:
        process = subprocess.Popen(
            [sys.executable, "-m", "cageplan", "verify", *map(str, args)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=environment(),
        )
        started.append(process)
        return process

    yield run
    for process in started:
        if process.poll() is None:
            process.kill()
            process.communicate()


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    """The batch's config and the rows of a local run of it."""
    path = tmp_path_factory.mktemp("batch") / "ring.yaml"
    path.write_text(BATCH)
    _, rows = Runner(load_config(path), path.parent / "local", workers=2).run()
    assert [row.verdict.value for row in rows] == ["no_escape_found"] * 6 + ["escaped"] * 2
    return path, rows


def in_order(rows):
    return sorted(rows, key=lambda row: (row.separation, row.trial))


def wait_for(condition, timeout: float, what: str, process: subprocess.Popen) -> None:
    """Poll ``condition`` while ``process`` (the batch) runs; fail with its output if it ends first."""
    deadline = time.monotonic() + timeout
    while not condition():
        if process.poll() is not None:
            stdout, stderr = process.communicate()
            raise AssertionError(f"the batch ended (code {process.returncode}) before {what}:\n{stderr}")
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.02)


def test_a_worker_under_its_nanny_gives_the_same_rows_as_a_local_run(batch, start_cluster, run_verify, tmp_path):
    path, local = batch
    cluster = start_cluster(workers=1, nthreads=2)  # the commands
    out = tmp_path / "out"
    process = run_verify(path, "--scheduler", cluster.address, "--out", out, "--no-plots")
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 0, stderr
    rows = read_rows(out / "queries.jsonl")
    assert len(rows) == QUERIES
    assert comparable(in_order(rows)) == comparable(local)
    assert f"[{QUERIES}/{QUERIES}" in stderr and "leaked" not in stderr
    assert len(cluster.query_servers(0)) == 2  # one per worker thread: two queries at a time
    worker_log = cluster.log("worker0")
    assert "leaked" not in worker_log and "Traceback" not in worker_log


def test_losing_a_worker_mid_batch_reruns_its_queries_on_the_other(batch, start_cluster, run_verify, tmp_path):
    path, local = batch
    cluster = start_cluster(workers=2, nthreads=1)
    out = tmp_path / "out"
    process = run_verify(path, "--scheduler", cluster.address, "--out", out, "--no-plots")
    wait_for(lambda: cluster.running_queries(1), 60, "a query on worker 1", process)
    left = cluster.kill_worker(1)
    assert left  # its query server, and the query it was running
    assert ended(left, 10), "a query server outlived its worker"
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 0, stderr
    assert re.search(
        r"worker tcp://127\.0\.0\.1:\d+ lost; its [1-9]\d* unfinished quer(y is|ies are) retried on the other workers",
        stderr,
    ), stderr
    rows = read_rows(out / "queries.jsonl")
    keys = [(row.separation, row.trial) for row in rows]
    assert len(keys) == QUERIES and len(set(keys)) == QUERIES  # nothing lost, nothing twice
    assert comparable(in_order(rows)) == comparable(local)


def test_losing_the_scheduler_stops_the_batch_and_resume_finishes_it_locally(
    batch, start_cluster, run_verify, tmp_path
):
    path, local = batch
    cluster = start_cluster(workers=1, nthreads=2)
    out = tmp_path / "out"
    rows_file = out / "queries.jsonl"
    process = run_verify(path, "--scheduler", cluster.address, "--out", out, "--no-plots")
    wait_for(lambda: rows_file.is_file() and len(read_rows(rows_file)) >= 2, 60, "two rows", process)
    cluster.kill_scheduler()
    began = time.monotonic()
    stdout, stderr = process.communicate(timeout=60)
    assert time.monotonic() - began < 15  # stops promptly; no 30 s reconnect wait
    assert process.returncode == 1, stderr
    assert stderr.splitlines()[-1] == (
        f"error: lost the dask scheduler at {cluster.address}: the connection closed; the finished rows are saved; "
        "rerun with --resume (locally or on a new cluster)"
    )
    assert "Failed to reconnect" not in stderr
    before = read_rows(rows_file)
    assert 2 <= len(before) < QUERIES
    resumed = run_verify(path, "--out", out, "--no-plots", "--resume", "--workers", "2")
    stdout, stderr = resumed.communicate(timeout=120)
    assert resumed.returncode == 0, stderr
    after = read_rows(rows_file)
    keys = [(row.separation, row.trial) for row in after]
    assert len(keys) == QUERIES and len(set(keys)) == QUERIES
    assert after[: len(before)] == before  # the cluster's rows kept as they were
    assert comparable(in_order(after)) == comparable(local)


def test_a_scheduler_without_workers_stops_the_batch_after_a_while(batch, tmp_path, monkeypatch, caplog):
    import cageplan.cluster
    from cageplan.errors import CageplanError

    path, _ = batch
    monkeypatch.setattr(cageplan.cluster, "NO_WORKERS_TIMEOUT_S", 1.0)
    cluster = DaskProcesses(tmp_path / "dask", workers=0)
    try:
        cluster.start()
        with pytest.raises(CageplanError, match=r"has had no workers for 1 s; a worker that cannot import"):
            Runner(load_config(path), tmp_path / "out", scheduler=cluster.address).run()
    finally:
        cluster.close()
    assert "has no workers yet; the queries wait up to 1 s for one to connect" in caplog.text


def test_a_query_server_reports_a_failed_query_and_serves_the_next(batch, monkeypatch):
    import pickle

    from cageplan.cluster import QueryHelper
    from cageplan.runner import jobs_for

    path, local = batch
    monkeypatch.setenv("PYTHONPATH", environment()["PYTHONPATH"])
    config = load_config(path)
    job = jobs_for(config.cages[0], 0.022)[1]
    helper = QueryHelper()
    try:
        with pytest.raises(RuntimeError, match=r"^query broken failed: UnpicklingError"):
            helper.run("broken", b"not a pickled job")
        row = helper.run("escape", pickle.dumps(job))
    finally:
        helper.close()
    assert helper.process.returncode == 0  # it left when its stdin closed
    assert comparable([row]) == comparable([local[-1]])


def test_scheduler_errors_say_what_to_do(write_config, tmp_path, capsys, monkeypatch):
    path = write_config(BATCH, "ring.yaml")
    assert main(["verify", str(path), "--scheduler", "tcp://127.0.0.1:9", "--workers", "2"]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        "  --workers: not used with --scheduler (the cluster's workers run the queries), got 2\n"
    )
    monkeypatch.setitem(sys.modules, "distributed", None)  # as if the extra were not installed
    assert main(["verify", str(path), "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path / "out")]) == 1
    assert capsys.readouterr().err.splitlines()[-1] == (
        "error: --scheduler needs dask.distributed, which is not installed; "
        "install it with: pip install 'cageplan[distributed]'"
    )


def test_proof_chains_run_on_the_cluster_and_give_the_local_rows(start_cluster, run_verify, tmp_path):
    """Proofs travel to dask workers as one chain per cage and come back as the local pool's rows and picture."""
    from test_proof_batch import SPHERE_AMONG_PINS

    path = tmp_path / "pins.yaml"
    path.write_text(SPHERE_AMONG_PINS)
    _, local = Runner(load_config(path), tmp_path / "local", workers=2).run()
    cluster = start_cluster(workers=1, nthreads=2)
    out = tmp_path / "out"
    process = run_verify(path, "--scheduler", cluster.address, "--out", out)
    stdout, stderr = process.communicate(timeout=180)
    assert process.returncode == 0, stderr
    rows = read_rows(out / "queries.jsonl")
    assert comparable(in_order(rows)) == comparable(in_order(local))
    assert [r.separation for r in rows if r.verdict.value == "proven"] == [28.0, 33.0]
    assert (out / "plots" / "pins-proof.png").read_bytes()[:4] == b"\x89PNG"
