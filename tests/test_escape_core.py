"""The planning core in analytic worlds (no FCL): only the small callables."""

import numpy as np
import pytest

from cageplan.certify import certify_path, interpolate
from cageplan.errors import PlannerError
from cageplan.planners import make_planner
from cageplan.planning import EscapeProblem, PlanStatus, plan_escape, space_information, to_state

START = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])


def shell_world(hole: bool):
    """Valid unless the centre lies in the shell 0.5 <= |p| <= 0.6, optionally with a hole around +x."""

    def is_valid(position, quat):
        p = np.asarray(position)
        r = np.linalg.norm(p)
        if 0.5 <= r <= 0.6:
            return hole and p[0] > 0.9 * r
        return True

    return is_valid


def problem(is_valid, resolution=0.01):
    return EscapeProblem(is_valid, START, 0.05, np.zeros(3), 0.8, resolution)


@pytest.mark.parametrize("planner", ["RRT", "RRTConnect", "KPIECE1", "BITstar"])
def test_escape_through_a_hole_reaches_the_far_region(planner):
    outcome = plan_escape(problem(shell_world(hole=True)), planner, 30.0, np.random.default_rng(1), max_checks=50_000)
    assert outcome.status is PlanStatus.EXACT
    assert outcome.path[0] == pytest.approx(START)
    assert np.linalg.norm(outcome.path[-1, :3]) >= 0.8
    assert outcome.checks > 0


def test_closed_shell_gives_no_escape():
    outcome = plan_escape(
        problem(shell_world(hole=False)), "RRTConnect", 30.0, np.random.default_rng(1), max_checks=100_000
    )
    assert outcome.status is PlanStatus.NOT_FOUND
    assert len(outcome.path) == 0


BUDGET_RUN = """
import sys
import numpy as np
from cageplan.planning import EscapeProblem, plan_escape, seed_process

def is_valid(position, quat):  # a closed shell around the start
    return not 0.5 <= float(np.linalg.norm(position)) <= 0.6

seed_process(1)  # OMPL's seed holds only before its first RNG: one fresh process per run
start = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
problem = EscapeProblem(is_valid, start, 0.05, np.zeros(3), 0.8, 0.01)
outcome = plan_escape(problem, sys.argv[1], float(sys.argv[2]), np.random.default_rng(1), 3000)
print(outcome.status.name, outcome.checks)
"""


@pytest.mark.parametrize("planner", ["RRT", "RRTConnect", "KPIECE1"])
def test_a_check_budget_gives_the_same_search_whatever_the_time_limit(planner):
    # the budget, not the clock, ends a search that finds nothing: the same count on any machine, however loaded
    import subprocess
    import sys

    answers = [
        subprocess.run(
            [sys.executable, "-c", BUDGET_RUN, planner, str(limit)], capture_output=True, text=True, check=True
        ).stdout.split()
        for limit in (0.5, 30.0)
    ]
    assert answers[0] == answers[1]
    status, checks = answers[0]
    assert status == "NOT_FOUND"
    assert 3000 <= int(checks) <= 3200  # the planner stops after the motion that crosses the budget


def test_motion_checks_are_spaced_by_the_resolution_as_a_length():
    seen = []

    def record(position, quat):
        seen.append(np.asarray(position))
        return True

    resolution = 0.004
    prob = problem(record, resolution)
    si = space_information(prob)
    a = to_state(si, START, prob.length_scale)
    far = np.array([0.7, 0.0, 0.0, np.cos(0.5), 0.0, 0.0, np.sin(0.5)])  # translate and turn 1 rad
    b = to_state(si, far, prob.length_scale)
    assert si.checkMotion(a, b)
    xs = np.sort([p[0] for p in seen] + [0.0, 0.7])
    steps = np.diff(xs)
    # translation plus rotation of a point at radius L stays within the resolution
    assert (steps.max() + prob.length_scale * 1.0 / len(steps)) <= resolution * 1.0001
    assert len(steps) >= 0.7 / resolution


def test_unknown_planner_lists_the_available_ones():
    with pytest.raises(PlannerError) as error:
        make_planner("RRTx", None)
    assert str(error.value) == (
        "unknown planner 'RRTx'; available: AORRTC, BFMT, BITstar, BKPIECE1, FMT, InformedRRTstar, KPIECE1, "
        "LBKPIECE1, RRT, RRTConnect, RRTstar, SORRTstar"
    )


def slab_clearance(position, quat):
    """Distance of a point object of radius 0.01 to a wall |x| <= 0.001, |y| <= 0.1."""
    x, y = position[0], position[1]
    dx = max(abs(x) - 0.001, 0.0)
    dy = max(abs(y) - 0.1, 0.0)
    return float(np.hypot(dx, dy)) - 0.01


def test_certification_rejects_a_straight_tunnel_through_a_thin_wall():
    through = np.array([[-0.05, 0, 0, 1, 0, 0, 0], [0.05, 0, 0, 1, 0, 0, 0]], dtype=float)
    certificate = certify_path(through, slab_clearance, 0.01, 1e-6)
    assert not certificate.certified
    assert certificate.failed_segment == 0
    assert slab_clearance(certificate.failed_at[:3], None) < 1e-6


def test_certification_accepts_a_path_around_the_wall():
    around = np.array(
        [[-0.05, 0, 0, 1, 0, 0, 0], [-0.05, 0.15, 0, 1, 0, 0, 0], [0.05, 0.15, 0, 1, 0, 0, 0]], dtype=float
    )
    certificate = certify_path(around, slab_clearance, 0.01, 1e-6)
    assert certificate.certified
    assert certificate.min_clearance == pytest.approx(0.05 - 0.001 - 0.01)


def test_interpolation_matches_ompl_slerp_midpoint():
    a = np.array([0, 0, 0, 1, 0, 0, 0], dtype=float)
    b = np.array([1, 2, 0, np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)])
    mid = interpolate(a, b, 0.5)
    assert mid[:3] == pytest.approx([0.5, 1.0, 0.0])
    assert mid[3:] == pytest.approx([np.cos(np.pi / 8), 0, 0, np.sin(np.pi / 8)])


@pytest.mark.parametrize("planner", ["RRT", "KPIECE1", "RRTConnect"])
def test_the_check_budget_bounds_motion_checks_inside_one_planner_step(planner):
    # A closed shell 20 km across checked every millimetre: one motion check of a single RRT step holds
    # millions of states, and OMPL tests its termination condition only between steps.
    calls = [0]

    def is_valid(position, quat):
        calls[0] += 1
        return not 0.5e4 <= float(np.linalg.norm(position)) <= 0.6e4

    huge = EscapeProblem(is_valid, START, 0.05, np.zeros(3), 1e4, 1e-3)
    outcome = plan_escape(huge, planner, 600.0, np.random.default_rng(1), max_checks=2000)
    assert outcome.status is PlanStatus.NOT_FOUND
    assert calls[0] == 2000  # not one check past the budget reaches the world
    assert outcome.checks == 2000


def test_the_time_limit_bounds_motion_checks_inside_one_planner_step():
    calls = [0]

    def is_valid(position, quat):
        calls[0] += 1
        return not 0.5e4 <= float(np.linalg.norm(position)) <= 0.6e4

    huge = EscapeProblem(is_valid, START, 0.05, np.zeros(3), 1e4, 1e-3)
    outcome = plan_escape(huge, "RRT", 0.2, np.random.default_rng(1))
    assert outcome.status is PlanStatus.NOT_FOUND
    # a run past the deadline answers "invalid" without calling the world: the calls stop where the time did
    assert calls[0] < outcome.checks


def test_a_workspace_too_many_resolutions_across_is_refused():
    # OMPL would count a motion's states in an unsigned int that wraps: such a planner "checks" a motion at 5 states
    huge = EscapeProblem(lambda p, q: True, START, 0.05, np.zeros(3), 1e6, 1e-3)
    with pytest.raises(PlannerError) as error:
        plan_escape(huge, "RRT", 1.0, np.random.default_rng(1), max_checks=100)
    assert str(error.value) == (
        "the workspace is 3.46e+09 planning resolutions across, more than the 1.07e+09 that OMPL's motion checks can "
        "count; expected a coarser resolution than 0.001 or effectors closer to the object"
    )
