"""Resource limits: what cageplan refuses before it starts work.

A config or command line that would run for days or exhaust memory is a
mistake far more often than an intent. Each limit here is checked before any
work, and the error names the key path, the value and the limit, so a user
who does mean it knows which flag or key to change.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Caps on inputs, checked before any work starts.

    Attributes
    ----------
    yaml_nodes : int
        Nodes of a YAML document after expanding its aliases (``*name``).
        An alias bomb (a few lines that expand to billions of nodes) is
        refused instead of hanging the loader or the config hash.
    yaml_bytes : int
        Size of a YAML file.
    trials : int
        ``planner.trials`` per separation.
    separations : int
        Separations of one cage's range, counted from ``start``, ``stop``
        and ``step`` before the range is expanded.
    queries : int
        Queries of one ``verify`` batch (an upper bound for ``bisect``),
        unless ``--max-queries`` raises it.
    fourpin_steps : int
        Grid cells per angle of the ``fourpin`` analyses.
    fourpin_grid_cells : int
        Cells of the full roll x pitch x yaw x offset placement grid.
    """

    yaml_nodes: int = 200_000
    yaml_bytes: int = 16 * 2**20
    trials: int = 1000
    separations: int = 10_000
    queries: int = 100_000
    fourpin_steps: int = 400
    fourpin_grid_cells: int = 50_000_000


DEFAULT_LIMITS = Limits()

#: OMPL seeds are unsigned 32-bit integers, and 0 means "seed from the clock".
SEED_RANGE = (1, 2**32 - 1)
