"""The row checkpoint of a batch: ``queries.jsonl``, locked, repaired, appended.

A batch writes each row as it finishes, so a crash loses at most the queries
that were running. The checkpoint is the only copy of hours of planning, so
it is guarded:

- a second ``verify`` into the same folder is refused while the first runs
  (an advisory ``flock`` on ``queries.jsonl.lock``, released by the kernel
  when the process dies, so a crash leaves no stale lock);
- a run without ``--resume`` never empties an existing checkpoint unless
  told to (``--overwrite``);
- on resume, a truncated last line or a line that is not a complete row is
  dropped with a warning and the file is rewritten cleanly *before* any
  append, so a new row is never glued onto a fragment;
- rows of another config hash (the config or a file it reads changed) are
  counted, kept in the file, and never mixed into the tables.
"""

from __future__ import annotations

import errno
import json
import logging
import os
import socket
from dataclasses import dataclass, field
from pathlib import Path

from .errors import ConfigError
from .query import Verdict
from .rows import QueryRow, row_key

log = logging.getLogger(__name__)

ROWS_FILE = "queries.jsonl"
LOCK_FILE = ROWS_FILE + ".lock"

#: Keys without which a row cannot be reused; the others are informative.
REQUIRED_KEYS = ("cage", "object", "separation", "trial", "seed", "planner", "verdict", "config_hash")


def key_of(row: dict) -> tuple:
    """The :func:`~cageplan.rows.row_key` of a row as read from the file."""
    return row_key(row["cage"], row["separation"], row["trial"], row["seed"], row["config_hash"])


def row_problem(row) -> str | None:
    """Why a parsed line is not a usable row, or ``None`` when it is one."""
    if not isinstance(row, dict):
        return f"not a row object (got {type(row).__name__})"
    missing = [key for key in REQUIRED_KEYS if key not in row]
    if missing:
        return f"missing {', '.join(missing)}"
    try:
        Verdict(row["verdict"])
    except ValueError:
        return f"unknown verdict {row['verdict']!r}"
    try:
        key_of(row)
    except (TypeError, ValueError) as exc:
        return f"bad key field ({exc})"
    return None


@dataclass
class CheckpointContents:
    """What a checkpoint file held.

    Attributes
    ----------
    rows : list of dict
        Complete rows, in file order.
    dropped : list of str
        One description per line that was not a complete row.
    """

    rows: list = field(default_factory=list)
    dropped: list = field(default_factory=list)


def read_checkpoint(path: Path) -> CheckpointContents:
    """Parse a checkpoint, separating complete rows from fragments."""
    contents = CheckpointContents()
    path = Path(path)
    if not path.is_file():
        return contents
    with open(path, "rb") as handle:
        data = handle.read()
    for number, raw in enumerate(data.split(b"\n"), start=1):
        if not raw.strip():
            continue
        try:
            row = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            contents.dropped.append(f"line {number}: not JSON (a write cut short?)")
            continue
        problem = row_problem(row)
        if problem is not None:
            contents.dropped.append(f"line {number}: {problem}")
            continue
        contents.rows.append(row)
    return contents


def read_rows(path: Path) -> list[QueryRow]:
    """The complete rows of a checkpoint file (fragments skipped), typed."""
    return [QueryRow.from_dict(row) for row in read_checkpoint(path).rows]


class Checkpoint:
    """Exclusive, append-only access to one output folder's ``queries.jsonl``.

    Parameters
    ----------
    out_dir : Path
    resume : bool
        Keep the rows already there (repairing the file); otherwise the
        file must be absent or empty, unless ``overwrite``.
    overwrite : bool
        Start again: empty an existing checkpoint.
    hashes : set of str
        Config hashes of this run's cages: rows with another hash are
        counted as "of another config" and not reused.

    Use as a context manager; :attr:`done` maps row keys to reusable rows.
    """

    def __init__(self, out_dir: Path, *, resume: bool, overwrite: bool = False, hashes=frozenset()):
        self.out_dir = Path(out_dir)
        self.path = self.out_dir / ROWS_FILE
        self.resume = resume
        self.overwrite = overwrite
        self.hashes = set(hashes)
        self.done: dict[tuple, QueryRow] = {}
        self.foreign = 0
        self.dropped: list[str] = []
        self._lock = None
        self._sink = None

    # -- opening ------------------------------------------------------------
    def __enter__(self) -> "Checkpoint":
        _check_writable_folder(self.out_dir)
        self._acquire_lock()
        try:
            self._open()
        except BaseException:
            self._release_lock()
            raise
        return self

    def _acquire_lock(self) -> None:
        import fcntl

        lock_path = self.out_dir / LOCK_FILE
        try:
            handle = open(lock_path, "a+")
        except OSError as exc:
            raise ConfigError(
                [f"--out: the folder {self.out_dir} is not writable: {exc.strerror}"], source="command line"
            ) from None
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            if exc.errno not in (errno.EAGAIN, errno.EACCES):
                handle.close()
                raise
            handle.seek(0)
            holder = handle.read().strip() or "an unknown process"
            handle.close()
            raise ConfigError(
                [
                    f"--out: {self.out_dir} is in use by another cageplan verify ({holder}); "
                    "wait for it to finish or choose another --out"
                ],
                source="command line",
            ) from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"pid {os.getpid()} on {socket.gethostname()}\n")
        handle.flush()
        self._lock = handle

    def _open(self) -> None:
        contents = read_checkpoint(self.path)
        existing = len(contents.rows) + len(contents.dropped)
        if not self.resume:
            if existing and not self.overwrite:
                raise _refusal(self.path, contents)
            self.path.write_text("")
        else:
            self.dropped = contents.dropped
            for line in contents.dropped:
                log.warning("%s: dropped %s", self.path, line)
            for row in contents.rows:
                if row["config_hash"] in self.hashes:
                    self.done[key_of(row)] = QueryRow.from_dict(row)
                else:
                    self.foreign += 1
            if self.foreign:
                log.warning(
                    "%s: %d rows of another config ignored (the config, or a file it reads, changed since they ran)",
                    self.path,
                    self.foreign,
                )
            if contents.dropped:
                _rewrite(self.path, contents.rows)
        self._sink = open(self.path, "a")

    # -- writing ------------------------------------------------------------
    def append(self, row: QueryRow) -> None:
        """Write one finished row and flush it to the file."""
        self._sink.write(json.dumps(row.to_dict()) + "\n")
        self._sink.flush()

    def __exit__(self, *exc) -> bool:
        if self._sink is not None:
            self._sink.close()
        self._release_lock()
        return False

    def _release_lock(self) -> None:
        if self._lock is not None:
            try:
                (self.out_dir / LOCK_FILE).unlink()
            except OSError:
                pass
            self._lock.close()  # closing the descriptor releases the flock
            self._lock = None


def check_output(out_dir: Path, *, resume: bool, overwrite: bool) -> None:
    """Refuse, before any work, an output folder that :class:`Checkpoint` would refuse.

    The same checks run again when the batch opens the checkpoint (the
    folder may change in between); this only saves a user the wait for
    config loading and preflight before a predictable refusal. It reads,
    never repairs.
    """
    out_dir = Path(out_dir)
    if not out_dir.exists():
        # nothing there yet: no rows to refuse and no run holding it; create nothing before the config loads
        _check_creatable(out_dir)
        return
    probe = Checkpoint(out_dir, resume=resume, overwrite=overwrite)
    _check_writable_folder(probe.out_dir)
    probe._acquire_lock()
    try:
        if not resume and not overwrite:
            contents = read_checkpoint(probe.path)
            if contents.rows or contents.dropped:
                raise _refusal(probe.path, contents)
    finally:
        probe._release_lock()


def _refusal(path: Path, contents: CheckpointContents) -> ConfigError:
    return ConfigError(
        [
            f"--out: {path} already holds {len(contents.rows)} rows of an earlier run; "
            "rerun with --resume to continue it, or with --overwrite to start again"
        ],
        source="command line",
    )


def _rewrite(path: Path, rows: list[dict]) -> None:
    """Replace the checkpoint with its complete rows, atomically."""
    temporary = path.with_name(path.name + ".repair")
    with open(temporary, "w") as handle:
        for row in rows:
            handle.write(json.dumps(row) + "\n")
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(temporary, path)


def _check_creatable(out_dir: Path) -> None:
    """``--out`` does not exist yet: its nearest existing ancestor must be a folder this process can write."""
    ancestor = out_dir
    while not ancestor.exists() and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    reason = None
    if not ancestor.is_dir():
        reason = "Not a directory"
    elif not os.access(ancestor, os.W_OK | os.X_OK):
        reason = "Permission denied"
    if reason is not None:
        raise ConfigError([f"--out: cannot create the folder {out_dir}: {reason}"], source="command line")


def _check_writable_folder(out_dir: Path) -> None:
    """``--out`` must be a folder cageplan can create and write."""
    if out_dir.exists() and not out_dir.is_dir():
        raise ConfigError([f"--out: {out_dir} is a file, expected a folder"], source="command line")
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(
            [f"--out: cannot create the folder {out_dir}: {exc.strerror}"], source="command line"
        ) from None
