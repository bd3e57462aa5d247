"""Exception hierarchy.

Every error a user can cause derives from :class:`CageplanError`, so the CLI
can turn it into a clear message and an exit code instead of a traceback.
"""

from __future__ import annotations


class CageplanError(Exception):
    """Base class of every error cageplan raises on purpose."""


class ConfigError(CageplanError):
    """One or more problems in a configuration file.

    Parameters
    ----------
    problems : list of str
        Each entry names a key path, the bad value and what was expected,
        e.g. ``cages[2].separation.step: must be > 0, got -0.01``.
    source : str
        The file (or other source) the configuration came from.
    """

    def __init__(self, problems, source: str = "config"):
        self.problems = list(problems)
        self.source = source
        count = len(self.problems)
        head = f"{source}: {count} configuration error{'s' if count != 1 else ''}"
        super().__init__("\n".join([head] + [f"  {p}" for p in self.problems]))


class GeometryError(CageplanError):
    """A mesh or primitive that cannot be used (missing, unreadable, degenerate)."""


class PlannerError(CageplanError):
    """An unknown planner name or an unusable planner setting."""


class PlanningFailure(CageplanError):
    """An arm-planning step that has no solution (no IK, no path)."""
