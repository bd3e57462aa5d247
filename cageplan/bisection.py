"""Bisection of a boolean predicate along one parameter: the one helper behind every "where does contact start" search.

The cage builders look for a transition of a monotone (or locally monotone)
predicate: where an effector backed off along its axis stops touching the
object, where closing fingers first touch it, where soft layers stop pressing.
Each is the same two steps: bracket the transition, then bisect the bracket.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable


@dataclass(frozen=True)
class Transition:
    """A bracketed transition of a predicate.

    Attributes
    ----------
    holds : float
        A parameter where the predicate is True.
    fails : float
        A parameter where it is False, at most the tolerance from ``holds``.
    """

    holds: float
    fails: float


def bisect_transition(predicate: Callable[[float], bool], holds: float, fails: float, tolerance: float) -> Transition:
    """Narrow ``[holds, fails]`` (either order) to at most ``tolerance`` wide.

    Parameters
    ----------
    predicate : callable float -> bool
        True at ``holds``, False at ``fails`` (the caller has checked both).
    holds, fails : float
        The bracket's ends.
    tolerance : float
        Width to stop at, > 0.

    Returns
    -------
    transition : Transition
        ``predicate(transition.holds)`` is True, ``predicate(transition.fails)`` False.
    """
    if not tolerance > 0.0:
        raise ValueError(f"bisect_transition: tolerance must be > 0, got {tolerance!r}")
    while abs(fails - holds) > tolerance:
        middle = 0.5 * (holds + fails)
        if predicate(middle):
            holds = middle
        else:
            fails = middle
    return Transition(float(holds), float(fails))


def step_until_fails(
    predicate: Callable[[float], bool], start: float, step: float, limit: float, *, growth: float = 1.0
) -> Transition | None:
    """Walk from ``start`` (where the predicate holds) by ``step`` until it fails.

    Parameters
    ----------
    predicate : callable float -> bool
        True at ``start``.
    start : float
    step : float
        First step, signed: the direction of the walk.
    limit : float
        Give up (return ``None``) once the walk passes this far from ``start``.
    growth : float
        Each step is ``growth`` times the previous (1: constant, 2: doubling).

    Returns
    -------
    transition : Transition or None
        The last point that held and the first that failed (one step apart),
        or ``None`` if the predicate held all the way to ``limit``.
    """
    holds = start
    while True:
        candidate = holds + step
        if abs(candidate - start) > limit:
            return None
        if not predicate(candidate):
            return Transition(float(holds), float(candidate))
        holds, step = candidate, step * growth
