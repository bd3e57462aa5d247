"""Progress of a batch on stderr: a bar with ETA on a terminal, sparse lines elsewhere.

Three levels (``verify --quiet``, default, ``-v``):

- quiet: nothing;
- default: on a terminal one live bar (rich) with the ETA, the current cage
  and separation, and the counts of escaped, caged and uncertified queries;
  elsewhere (a log file, CI) one line at every tenth of the batch;
- verbose: one line per query as well.

The total is an upper bound while a bisection runs (it may finish early), so
the ETA is one too. Notes (a lost worker, a retry) always print.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from .units import LengthDisplay

QUIET, NORMAL, VERBOSE = 0, 1, 2

#: Verdict value -> the counter it adds to.
COUNTED = {
    "escaped": "escaped",
    "no_escape_found": "caged",
    "proven": "caged",
    "uncertified": "uncertified",
    "invalid_start": "invalid",
}


def status_lines(stream):
    """A writer of status lines before the batch starts: one updating line on a terminal, plain lines elsewhere.

    Returns ``None`` for no stream, so callers can pass it on as "no report".
    """
    if stream is None:
        return None
    tty = hasattr(stream, "isatty") and stream.isatty()

    def write(text: str) -> None:
        stream.write(("\r\x1b[K" + text) if tty else text + "\n")
        stream.flush()

    return write


@dataclass
class Counts:
    """Finished queries of a batch by outcome."""

    escaped: int = 0
    caged: int = 0
    uncertified: int = 0
    invalid: int = 0
    resumed: int = 0
    done: int = 0
    computed_s: float = field(default=0.0, repr=False)  #: wall time of the computed (not resumed) queries so far

    def text(self) -> str:
        parts = [f"escaped {self.escaped}", f"caged {self.caged}", f"uncertified {self.uncertified}"]
        if self.invalid:
            parts.append(f"invalid start {self.invalid}")
        if self.resumed:
            parts.append(f"resumed {self.resumed}")
        return ", ".join(parts)


def _duration(seconds: float) -> str:
    seconds = max(0, int(round(seconds)))
    if seconds < 60:
        return f"{seconds}s"
    minutes, seconds = divmod(seconds, 60)
    if minutes < 60:
        return f"{minutes}m{seconds:02d}s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours}h{minutes:02d}m"


class BatchProgress:
    """Reports a batch's progress on a text stream.

    Parameters
    ----------
    stream : text stream or None
        ``None`` reports nothing.
    lengths : LengthDisplay
        How separations are shown.
    level : int
        ``QUIET``, ``NORMAL`` or ``VERBOSE``.
    total : int
        Queries expected (an upper bound with bisections).
    """

    def __init__(self, stream, lengths: LengthDisplay, level: int = NORMAL, total: int = 0):
        self.stream = stream if level > QUIET else None
        self.lengths = lengths
        self.level = level
        self.total = total
        self.counts = Counts()
        self.began = time.perf_counter()
        self._next_line = 0.1
        self._bar = None
        self._task = None
        if self.stream is not None and hasattr(self.stream, "isatty") and self.stream.isatty():
            self._start_bar()

    # -- the live bar (terminals) ---------------------------------------------
    def _start_bar(self) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        console = Console(file=self.stream, stderr=True)
        self._bar = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            TextColumn("ETA {task.fields[eta]}"),
            TextColumn("{task.fields[counts]}"),
            console=console,
            transient=False,
        )
        self._bar.start()
        self._task = self._bar.add_task("starting", total=max(self.total, 1), eta="?", counts="")

    # -- reporting --------------------------------------------------------------
    def set_total(self, total: int) -> None:
        """The queries expected now (a bisection that ends early lowers the bound)."""
        self.total = max(total, self.counts.done)
        if self._bar is not None:
            self._bar.update(self._task, total=max(self.total, 1))

    def eta(self) -> float | None:
        """Seconds left, from the wall time per computed query so far."""
        computed = self.counts.done - self.counts.resumed
        if computed <= 0:
            return None
        per_query = (time.perf_counter() - self.began) / computed
        return per_query * max(0, self.total - self.counts.done)

    def update(self, row, reused: bool = False) -> None:
        """One query finished (or was taken from the checkpoint)."""
        counts = self.counts
        counts.done += 1
        if reused:
            counts.resumed += 1
        key = COUNTED.get(row.verdict.value)
        if key is not None:
            setattr(counts, key, getattr(counts, key) + 1)
        if self.stream is None:
            return
        where = f"{row.cage} s={self.lengths(row.separation)}"
        eta = self.eta()
        eta_text = "?" if eta is None else _duration(eta)
        if self._bar is not None:
            self._bar.update(self._task, completed=counts.done, description=where, eta=eta_text, counts=counts.text())
            if self.level >= VERBOSE:
                self._bar.console.print(self._query_line(row, reused), highlight=False)
            return
        if self.level >= VERBOSE:
            self._write(self._query_line(row, reused))
        fraction = counts.done / max(self.total, 1)
        if fraction >= self._next_line or counts.done == self.total:
            while self._next_line <= fraction:
                self._next_line += 0.1
            self._write(
                f"[{counts.done}/{self.total} {fraction:4.0%}, {_duration(time.perf_counter() - self.began)} elapsed, "
                f"ETA {eta_text}] {counts.text()}; last: {where}"
            )

    def _query_line(self, row, reused: bool) -> str:
        elapsed = time.perf_counter() - self.began
        tail = " (resumed)" if reused else f" ({row.time_s:.2f} s)"
        return (
            f"[{self.counts.done}/{self.total} {elapsed:6.1f}s] {row.cage} s={self.lengths(row.separation)} "
            f"trial {row.trial} {row.planner}: {row.verdict.value}{tail}"
        )

    def note(self, text: str) -> None:
        """A line that always shows (a lost worker, a retried query)."""
        if self._bar is not None:
            self._bar.console.print(text, highlight=False)
        elif self.stream is not None:
            self._write(text)

    def _write(self, text: str) -> None:
        self.stream.write(text + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None
