"""A query server: one warm process that forks a fresh child per query.

A dask worker runs its tasks in a daemonic process, which multiprocessing
forbids to have children, so the local runner's fork server cannot run
there. This server is started with :func:`subprocess.Popen` instead
(``python -m cageplan.query_server``, see :class:`cageplan.cluster.QueryHelper`).
It imports the heavy modules once (:data:`cageplan.jobs.PRELOAD`), then, for
each job read from its stdin, forks a child that runs
:func:`cageplan.jobs.execute` and sends the row back. OMPL's RNG can only
be seeded before it first samples, so a fresh child per query is what makes
a cluster's rows equal a local run's, at the cost of a fork instead of an
interpreter start (about 1 s of imports).

Protocol, on stdin and stdout: frames of an 8-byte big-endian length and a
payload. A request is a pickled job, unpickled only in the child so the
server itself never touches the scene or OMPL. A reply is a pickled
``("ok", row)`` or ``("error", message, traceback_text)``. The server
serves one request at a time and exits when its stdin closes, which is
when the process that started it dies: nothing is left running.

This module imports nothing heavy at import time, so that the client side
can use :func:`read_frame` and :func:`write_frame` cheaply.
"""

from __future__ import annotations

import logging
import os
import pickle
import select
import signal
import struct
import sys
import traceback

log = logging.getLogger(__name__)

_HEADER = struct.Struct("!Q")

#: Seconds between checks that the parent still exists while a query runs.
#: A closed stdin is seen at once; this catches a parent whose pipe was
#: inherited by some other process and so never reads as closed.
PARENT_POLL_S = 1.0


def write_frame(fd: int, payload: bytes) -> None:
    """Write one length-prefixed frame to a file descriptor."""
    _write_all(fd, _HEADER.pack(len(payload)) + payload)


def _read_exactly(fd: int, size: int) -> bytes | None:
    chunks = []
    remaining = size
    while remaining:
        chunk = os.read(fd, min(remaining, 1 << 20))
        if not chunk:
            return None
        chunks.append(chunk)
        remaining -= len(chunk)
    return b"".join(chunks)


def read_frame(fd: int) -> bytes | None:
    """Read one length-prefixed frame; None at end of file.

    Raises
    ------
    EOFError
        The stream ended inside a frame (the writer died while writing).
    """
    header = _read_exactly(fd, _HEADER.size)
    if header is None:
        return None
    (size,) = _HEADER.unpack(header)
    payload = _read_exactly(fd, size)
    if payload is None:
        raise EOFError("stream ended inside a frame")
    return payload


def _run_child(payload: bytes, result_fd: int) -> None:
    """In the forked child: run the job, write the reply, exit without teardown."""
    try:
        from cageplan.jobs import execute

        job = pickle.loads(payload)
        reply = pickle.dumps(("ok", execute(job)), protocol=pickle.HIGHEST_PROTOCOL)
    except BaseException as exc:  # the reply must come back whatever went wrong
        reply = pickle.dumps(("error", f"{type(exc).__name__}: {exc}", traceback.format_exc()))
    try:
        _write_all(result_fd, reply)
    finally:
        # os._exit skips interpreter teardown, where nanobind would print
        # "leaked ..." lines for OMPL objects still alive.
        os._exit(0)


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _exit_status(status: int) -> str:
    if os.WIFSIGNALED(status):
        number = os.WTERMSIG(status)
        try:
            name = signal.Signals(number).name
        except ValueError:
            name = str(number)
        return f"killed by {name}"
    return f"exit code {os.WEXITSTATUS(status)}"


def _wait_for_request(requests: int, parent: int) -> bool:
    """Block until a request (or the end of file) can be read; False once the parent is gone."""
    while True:
        ready, _, _ = select.select([requests], [], [], PARENT_POLL_S)
        if ready:
            return True
        if os.getppid() != parent:
            return False


def _serve_one(payload: bytes, requests: int, replies: int, parent: int) -> bytes | None:
    """Fork a child for one job and return its reply; None if the parent went away."""
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:
        # the child talks only through its own pipe
        os.close(read_end)
        os.close(requests)
        os.close(replies)
        _run_child(payload, write_end)
    os.close(write_end)
    chunks = []
    try:
        while True:
            ready, _, _ = select.select([read_end, requests], [], [], PARENT_POLL_S)
            if requests in ready or os.getppid() != parent:
                # Requests come one at a time, each after the previous reply:
                # input now can only be the end of file of a dead parent.
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                return None
            if read_end in ready:
                chunk = os.read(read_end, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
    finally:
        os.close(read_end)
    _, status = os.waitpid(pid, 0)
    data = b"".join(chunks)
    if data:
        try:
            pickle.loads(data)
            return data
        except Exception:  # a child that died mid-write: report how it ended below
            pass
    return pickle.dumps(("error", f"the query's process ended without a row ({_exit_status(status)})", ""))


def serve() -> None:
    """Serve jobs from stdin until it closes, then exit.

    Never returns: the server leaves with :func:`os._exit`, like its children.
    """
    # The protocol owns the original stdin and stdout. Anything else that
    # writes to fd 1 (a library's print) lands on stderr, so it cannot
    # corrupt a reply, and children cannot read requests by accident.
    requests = os.dup(0)
    replies = os.dup(1)
    os.dup2(2, 1)
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)
    # Ctrl-C in the worker's terminal reaches this process group too; the
    # worker decides what stops, and this server follows its stdin.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()
    from cageplan.jobs import PRELOAD

    for name in PRELOAD:
        __import__(name)
    code = 0
    try:
        while True:
            if not _wait_for_request(requests, parent):
                break
            payload = read_frame(requests)
            if payload is None:
                break
            reply = _serve_one(payload, requests, replies, parent)
            if reply is None:
                break
            write_frame(replies, reply)
    except (EOFError, BrokenPipeError):  # the parent died while talking to us
        pass
    except BaseException:
        traceback.print_exc()
        code = 1
    sys.stderr.flush()
    os._exit(code)


if __name__ == "__main__":
    serve()
