"""``verify --scheduler`` on this machine vs ``--workers 2``, and what each cluster query costs on top.

Throughput: queries per wall second of ``cageplan verify`` (a subprocess, as
a user runs it) on one fixed-work batch (a check budget, so every query does
the same work on both paths), on two ``dask worker
... --nthreads 1`` processes under their nannies, started as the README says,
against the local pool with ``--workers 2``. The local pool starts its fork
server in every run, as ``verify`` does; the cluster's query servers start
with the first ``verify`` on a new cluster (``queries_ratio_cold``, with
``server_start_s`` per worker thread) and stay for every later one. The two
alternate three times more with warm servers, and ``queries_ratio`` is the
median of those three ratios, so that a change in the machine's load (it is
shared) hits both sides. Target: >= 0.9.

Per-query overhead: wall time minus the query's own ``time_s``, on a query
that ends at its start check (about 1 ms of work), one at a time:
- ``fork_overhead_s``: a warm query server forks a child (the cluster path);
- ``subprocess_overhead_s``: a new ``python -m cageplan.query_server`` per
  query, the alternative design (interpreter start and imports every time);
- ``cluster_overhead_s``: the whole cluster round trip (client, scheduler,
  worker, query server) with warm servers;
- ``local_overhead_s``: the local fork-server pool, for reference.
"""

from __future__ import annotations

import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, report

from cageplan.config import load_config
from cageplan.runner import jobs_for

# 24 queries that use their whole check budget (no escape): the same work on any path.
BATCH = """
units: m
planner: {name: [RRT, RRTConnect], time_limit: 30, checks: 50000, trials: 4, seed: 1}
objects:
  ring: {primitive: {type: torus, major_radius: 0.04, minor_radius: 0.008}}
cages:
  - name: ring
    object: ring
    object_pose: {position: [0, 0, 0.008]}
    environment:
      - {name: table, primitive: {type: box, extents: [0.4, 0.4, 0.02]}, pose: {position: [0, 0, -0.01]}}
    effectors:
      - name: finger
        primitive: {type: cylinder, radius: 0.004, height: 0.15}
        pose: {position: [0, 0, 0.075]}
        direction: [0, 0, 1]
      - {name: palm, primitive: {type: box, extents: [0.3, 0.3, 0.01]}, pose: {position: [0, 0, 0.155]}}
    separation: {values: [0.009, 0.010, 0.011, 0.012, 0.013, 0.014]}
"""
#: The quickstart's sphere at a separation where the pins penetrate it: the
#: query ends at its start check, so nearly all of its wall time is overhead.
TINY_SEPARATION = 20
SAMPLES = 20
ROUNDS = 3


def tiny_jobs(count: int) -> list:
    cage = load_config(ROOT / "examples" / "quickstart.yaml").cages[0]
    jobs = []
    while len(jobs) < count:
        jobs.extend(jobs_for(cage, TINY_SEPARATION))
    return jobs[:count]


def batch_rate(out: Path, *where: str) -> float:
    """Queries per second of ``cageplan verify`` on the batch, run as a user runs it."""
    from cageplan.runner import read_rows

    config = out.parent / "batch.yaml"
    command = [sys.executable, "-m", "cageplan", "verify", str(config), "--out", str(out), "--no-plots", *where]
    began = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return len(read_rows(out / "queries.jsonl")) / (time.perf_counter() - began)


def overhead(run, jobs) -> float:
    """Median of wall time minus the query's own time, one query at a time."""
    values = []
    for job in jobs:
        began = time.perf_counter()
        row = run(job)
        values.append(time.perf_counter() - began - float(row["time_s"]))
    return statistics.median(values)


def main() -> None:
    # Imported here, not at the top: the local pool's processes re-import this
    # file as their main module, and would otherwise pay for pytest each time.
    from test_cluster import DaskProcesses, environment

    from cageplan.cluster import ClusterPool, QueryHelper
    from cageplan.runner import _Pool

    # processes started here must import this checkout, not an installed copy
    os.environ["PYTHONPATH"] = environment()["PYTHONPATH"]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "batch.yaml").write_text(BATCH)
        jobs = tiny_jobs(SAMPLES)

        began = time.perf_counter()
        helper = QueryHelper()
        row = helper.run("first", pickle.dumps(jobs[0]))
        server_start = time.perf_counter() - began - float(row["time_s"])
        fork = overhead(lambda job: helper.run("tiny", pickle.dumps(job)), jobs)
        helper.close()

        def fresh_interpreter(job):
            once = QueryHelper()
            try:
                return once.run("tiny", pickle.dumps(job))
            finally:
                once.close()

        subprocess_cost = overhead(fresh_interpreter, jobs[:5])

        with _Pool(1) as pool:
            list(pool.map_unordered(jobs[:1]))
            local_cost = overhead(lambda job: next(iter(pool.map_unordered([job]))), jobs)

        # in this process's session: the kernel's autogroup scheduling would
        # give a worker in a session of its own a share of a busy CPU to itself
        cluster = DaskProcesses(tmp / "dask", workers=2, nthreads=1, new_sessions=False)
        try:
            cluster.start()
            local, remote = ("--workers", "2"), ("--scheduler", cluster.address)
            cold = batch_rate(tmp / "local-cold", *local), batch_rate(tmp / "cluster-cold", *remote)
            with ClusterPool(cluster.address) as pool:
                round_trip = overhead(lambda job: next(iter(pool.map_unordered([job]))), jobs)
            rates = []
            for turn in range(ROUNDS):
                local_rate = batch_rate(tmp / f"local{turn}", *local)
                rates.append((local_rate, batch_rate(tmp / f"cluster{turn}", *remote)))
        finally:
            cluster.close()
    local_rate, cluster_rate = sorted(rates, key=lambda pair: pair[1] / pair[0])[ROUNDS // 2]
    report(
        "cluster",
        {
            "queries_per_s_local_w2": round(local_rate, 3),
            "queries_per_s_cluster_2x1": round(cluster_rate, 3),
            "queries_ratio": round(cluster_rate / local_rate, 3),
            "queries_ratios": [round(remote_rate / local_rate, 3) for local_rate, remote_rate in rates],
            "queries_ratio_cold": round(cold[1] / cold[0], 3),
            "server_start_s": round(server_start, 3),
            "fork_overhead_s": round(fork, 4),
            "subprocess_overhead_s": round(subprocess_cost, 3),
            "cluster_overhead_s": round(round_trip, 4),
            "local_overhead_s": round(local_cost, 4),
        },
    )


if __name__ == "__main__":
    main()
