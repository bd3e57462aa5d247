"""Registry of OMPL geometric planners.

Names are listed without importing OMPL, so configs can be validated fast.
"""

from __future__ import annotations

from dataclasses import dataclass

from .errors import PlannerError


@dataclass(frozen=True)
class PlannerInfo:
    """One registered planner.

    Attributes
    ----------
    name : str
        The OMPL class name in ``ompl.geometric``.
    optimizing : bool
        Asymptotically optimal planners keep refining after the first
        solution; they get a cost threshold so that they stop at it.
    bidirectional : bool
        Grows a tree from the goal too (needs goal samples).
    goal_bias : float or None
        The share of iterations that extend towards a goal sample when planning in SE(3) (``None``: OMPL's
        default, 0.05). Planar (SE(2)) planning keeps OMPL's default: there 0.2 found fewer escapes.
    """

    name: str
    optimizing: bool = False
    bidirectional: bool = False
    goal_bias: float | None = None


PLANNERS: dict[str, PlannerInfo] = {
    info.name: info
    for info in [
        # goal bias measured in bench/narrow_passage.py (torus under a fingertip, 10 seeds, 1 s): at 0.5 mm to spare
        # 9/10 escapes in a median 0.22 s against 7/10 in 0.46 s with OMPL's 0.05; at 4 mm 934 checks against 1,696.
        # In SE(2) it hurt: the planar T 0.6 mm inside its oracle bracket escaped 2/12 against 5/12 (20k checks).
        PlannerInfo("RRT", goal_bias=0.2),
        PlannerInfo("RRTConnect", bidirectional=True),
        PlannerInfo("KPIECE1"),
        PlannerInfo("BKPIECE1", bidirectional=True),
        PlannerInfo("LBKPIECE1", bidirectional=True),
        PlannerInfo("RRTstar", optimizing=True),
        PlannerInfo("InformedRRTstar", optimizing=True),
        PlannerInfo("SORRTstar", optimizing=True),
        PlannerInfo("BITstar", optimizing=True),
        PlannerInfo("AORRTC", optimizing=True, bidirectional=True),
        PlannerInfo("FMT", optimizing=True),
        PlannerInfo("BFMT", optimizing=True, bidirectional=True),
    ]
}

#: Planners the bindings have but that hung with a Python validity checker
#: (they grow their roadmap in a second thread; docs/architecture.md §10).
UNSUPPORTED = {
    "PRM": "it hung with a Python validity checker (roadmap grown in a second thread)",
    "PRMstar": "it hung with a Python validity checker (roadmap grown in a second thread)",
}

#: Default portfolio, cycled over trials. Chosen by measurement
#: (bench/planner_portfolio.py, 3 trials of 5 s each): near the torus
#: threshold (fingertip at 1.1 x the tube diameter) RRT escaped 3/3 with a
#: median 0.20 s, RRTConnect 3/3 in 0.40 s, KPIECE1 3/3 in 3.2 s; under a palm
#: (thin slab of free space) RRT 0.06 s, RRTConnect 0.08 s, KPIECE1 0.14 s.
#: KPIECE1 stays in because a prototype here found it alone on the real
#: scissors scan (docs/architecture.md §3).
DEFAULT_PORTFOLIO = ("RRT", "KPIECE1", "RRTConnect")
#: The other planning defaults, shared by the config (``PlannerSettings``) and the API (``QuerySettings``).
DEFAULT_TIME_LIMIT = 1.0
DEFAULT_TRIALS = 3
DEFAULT_SEED = 1
DEFAULT_PROBES = True


def check_planner_name(name: str) -> str | None:
    """Why ``name`` is not a usable planner, or ``None`` when it is."""
    if name in PLANNERS:
        return None
    available = ", ".join(sorted(PLANNERS))
    if name in UNSUPPORTED:
        return f"planner {name!r} is not supported: {UNSUPPORTED[name]}; available: {available}"
    return f"unknown planner {name!r}; available: {available}"


def make_planner(name: str, space_information):
    """Instantiate an OMPL planner by name.

    Raises
    ------
    PlannerError
        For unknown or unsupported names, listing the available ones.
    """
    problem = check_planner_name(name)
    if problem is not None:
        raise PlannerError(problem)
    from ompl import geometric as og
    from ompl import util as ou

    if ou.getLogLevel() in (ou.LOG_DEV2, ou.LOG_DEV1, ou.LOG_DEBUG, ou.LOG_INFO, ou.LOG_WARN):
        ou.setLogLevel(ou.LOG_ERROR)  # OMPL's info lines would mix with cageplan's progress output
    return getattr(og, name)(space_information)
