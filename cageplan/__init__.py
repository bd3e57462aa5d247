"""cageplan: certified caging verification with OMPL and FCL.

The public API (see the README's "Python API" and :mod:`cageplan.api`):

- records: :class:`Shape`, :class:`Body`, :class:`Scene`, :class:`QuerySettings`,
  :class:`EscapeResult`, :class:`Verdict`, :class:`BatchResult`;
- :func:`escape` (one certified query), :func:`prove` (one sound proof:
  :class:`ProofSettings`, :class:`ProofResult`, :class:`ProofOutcome`), :func:`load_config` (a file or a
  mapping), :func:`verify` (a whole batch, as ``cageplan verify``), whose
  rows are :class:`QueryRow`;
- :func:`build_cage`: one cage family from keyword arguments;
- errors: :class:`CageplanError` and its subclasses.

Heavy modules (OMPL, FCL, trimesh) load on first use of a name, so
``cageplan --help`` stays fast.
"""

from .errors import CageplanError, ConfigError, GeometryError, PlannerError, PlanningFailure

__version__ = "0.1.0"

#: Public name -> the module that defines it (imported on first use).
_LAZY = {
    "Shape": "cageplan.geometry.shapes",
    "Body": "cageplan.scene",
    "Scene": "cageplan.scene",
    "QuerySettings": "cageplan.query",
    "EscapeResult": "cageplan.query",
    "Verdict": "cageplan.query",
    "Finder": "cageplan.query",
    "load_config": "cageplan.config",
    "escape": "cageplan.api",
    "prove": "cageplan.api",
    "ProofSettings": "cageplan.proof",
    "ProofResult": "cageplan.proof",
    "ProofOutcome": "cageplan.proof",
    "verify": "cageplan.api",
    "default_settings": "cageplan.api",
    "BatchResult": "cageplan.api",
    "QueryRow": "cageplan.rows",
    "build_cage": "cageplan.cages",
    "write_show": "cageplan.view",
    "write_report": "cageplan.view",
}

__all__ = sorted(_LAZY) + ["CageplanError", "ConfigError", "GeometryError", "PlannerError", "PlanningFailure"]


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'cageplan' has no attribute {name!r}")
