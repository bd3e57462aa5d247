"""Shortcuts of escape paths (:mod:`cageplan.shortcut`): coarse proposals, the fine fallback, the far-region cut.

An analytic world in the plane z = 0 with the identity orientation: a wall 0.1 thick at 0.45 < x < 0.55, |y| < 1.
"""

from __future__ import annotations

import numpy as np

from cageplan.certify import certify_path
from cageplan.shortcut import SHORTCUT_COARSENING, shortcut_path

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
RESOLUTION = 0.05  # the wall is 2 steps thick: a 4x coarser check steps over it


def in_wall(position) -> bool:
    return 0.45 < position[0] < 0.55 and abs(position[1]) < 1.0


def is_valid(position, quat) -> bool:
    return not in_wall(position)


def wall_clearance(position, quat) -> float:
    """Distance of a point object from the wall box (0 inside)."""
    dx = max(0.45 - position[0], 0.0, position[0] - 0.55)
    dy = max(abs(position[1]) - 1.0, 0.0)
    return float(np.hypot(dx, dy))


def states(*points) -> np.ndarray:
    return np.array([[x, y, 0.0, *IDENTITY] for x, y in points])


#: Around the wall: up with a kink, across above it, and down behind it.
AROUND = states((0.0, 0.0), (0.2, 1.2), (0.4, 1.5), (1.0, 1.5), (1.0, 0.0))


def crosses_wall(path: np.ndarray, samples: int = 2000) -> bool:
    for a, b in zip(path[:-1], path[1:]):
        for t in np.linspace(0.0, 1.0, samples):
            if in_wall(a[:3] + t * (b[:3] - a[:3])):
                return True
    return False


def test_the_coarse_shortcut_steps_over_a_thin_wall_and_certification_rejects_it():
    assert SHORTCUT_COARSENING == 4.0
    coarse = shortcut_path(AROUND, is_valid, 0.0, RESOLUTION)
    # checked every 0.2 along the straight jump, at x = 0.2, 0.4, 0.6, 0.8: the wall between is missed
    assert len(coarse.path) == 2 and crosses_wall(coarse.path)
    certificate = certify_path(coarse.path, wall_clearance, 0.0, 1e-6)
    assert not certificate.certified and certificate.failed_segment == 0


def test_the_fine_shortcut_the_query_falls_back_to_keeps_clear_of_the_wall_and_is_certified():
    fine = shortcut_path(AROUND, is_valid, 0.0, RESOLUTION, coarsening=1.0)
    assert not crosses_wall(fine.path)
    assert fine.length_after < fine.length_before  # it still cut the corners it could
    assert certify_path(fine.path, wall_clearance, 0.0, 1e-6).certified


def test_the_shortcut_ends_where_the_path_first_reaches_the_far_region():
    path = states((0.0, 0.0), (0.0, 1.5), (3.0, 1.5), (3.0, 0.0))
    short = shortcut_path(path, is_valid, 0.0, RESOLUTION, center=np.zeros(3), goal_radius=2.0)
    assert np.isclose(np.linalg.norm(short.path[-1, :3]), 2.0)
    assert not crosses_wall(short.path)
