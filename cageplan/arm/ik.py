"""Inverse kinematics: closed-form planar 3R (both elbows) and damped least squares."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PlanningFailure


def planar_3r_fk(lengths, q) -> tuple[float, float, float]:
    """End point ``(x, y)`` and orientation ``phi`` of a planar 3R chain."""
    l1, l2, l3 = lengths
    a1, a12, a123 = q[0], q[0] + q[1], q[0] + q[1] + q[2]
    x = l1 * np.cos(a1) + l2 * np.cos(a12) + l3 * np.cos(a123)
    y = l1 * np.sin(a1) + l2 * np.sin(a12) + l3 * np.sin(a123)
    return float(x), float(y), float(a123)


def planar_3r_ik(lengths, x: float, y: float, phi: float) -> list[np.ndarray]:
    """Both closed-form solutions of a planar 3R chain reaching ``(x, y)`` with orientation ``phi``.

    The wrist point ``(x, y) - l3 (cos phi, sin phi)`` is reached by the 2R
    sub-chain; the cosine law gives the elbow angle ``±acos(...)``.

    Returns
    -------
    solutions : list of (3,) float
        ``[elbow_down, elbow_up]`` (the elbow angle's sign), identical at the workspace boundary.

    Raises
    ------
    PlanningFailure
        When the wrist point is out of the 2R sub-chain's reach.
    """
    l1, l2, l3 = lengths
    wx, wy = x - l3 * np.cos(phi), y - l3 * np.sin(phi)
    distance = float(np.hypot(wx, wy))
    cosine = (distance**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if cosine > 1 + 1e-12 or cosine < -1 - 1e-12:
        raise PlanningFailure(
            f"planar 3R target ({x:.4g}, {y:.4g}, phi {np.degrees(phi):.4g} deg) is out of reach: wrist at distance "
            f"{distance:.4g}, reachable {abs(l1 - l2):.4g}..{l1 + l2:.4g}"
        )
    cosine = float(np.clip(cosine, -1.0, 1.0))
    solutions = []
    for elbow in (np.arccos(cosine), -np.arccos(cosine)):
        shoulder = np.arctan2(wy, wx) - np.arctan2(l2 * np.sin(elbow), l1 + l2 * np.cos(elbow))
        solutions.append(np.array([shoulder, elbow, phi - shoulder - elbow]))
    return [np.arctan2(np.sin(s), np.cos(s)) for s in solutions]


@dataclass(frozen=True)
class IKTarget:
    """A pose (or position) a link must reach.

    Attributes
    ----------
    link : str
    pose : (4, 4) float
    point : (3,) float
        The point on the link (link frame) that must reach ``pose``'s origin.
    orientation : bool
        Also match the rotation.
    """

    link: str
    pose: np.ndarray
    point: np.ndarray | None = None
    orientation: bool = True


@dataclass(frozen=True)
class IKResult:
    """Outcome of damped least squares.

    Attributes
    ----------
    q : (n,) float
    converged : bool
    position_residual : float
        Largest position error over the targets.
    rotation_residual : float
        Largest rotation error (rad).
    iterations : int
    """

    q: np.ndarray
    converged: bool
    position_residual: float
    rotation_residual: float
    iterations: int


def _errors(robot, q, targets):
    poses = robot.forward(q)
    rows, pos_err, rot_err = [], 0.0, 0.0
    for target in targets:
        pose = poses[target.link]
        local = np.zeros(3) if target.point is None else target.point
        point = pose[:3, :3] @ local + pose[:3, 3]
        dp = target.pose[:3, 3] - point
        pos_err = max(pos_err, float(np.linalg.norm(dp)))
        if target.orientation:
            r = target.pose[:3, :3] @ pose[:3, :3].T
            angle_axis = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
            # small-angle-safe rotation error vector
            sin_angle = np.linalg.norm(angle_axis)
            cos_angle = (np.trace(r) - 1) / 2
            angle = np.arctan2(sin_angle, cos_angle)
            dw = angle_axis * (angle / sin_angle) if sin_angle > 1e-12 else angle_axis
            rot_err = max(rot_err, float(angle))
            rows.append(np.concatenate([dp, dw]))
        else:
            rows.append(dp)
    return np.concatenate(rows), pos_err, rot_err


def dls_ik(
    robot, targets, q0, *, damping=0.01, tolerance=1e-5, rotation_tolerance=1e-4, max_iterations=300, active=None
) -> IKResult:
    """Damped least squares for several targets at once, within the joint limits.

    Parameters
    ----------
    robot : RobotModel
    targets : list of IKTarget
    q0 : (n,) float
        Start configuration.
    active : sequence of int, optional
        Joint indices that may move (default: all).
    """
    lower, upper = robot.limits()
    q = np.clip(np.asarray(q0, dtype=np.float64), lower, upper)
    columns = np.arange(robot.dof) if active is None else np.asarray(active)
    error, pos_err, rot_err = _errors(robot, q, targets)
    for iteration in range(1, max_iterations + 1):
        if pos_err < tolerance and rot_err < rotation_tolerance:
            return IKResult(q, True, pos_err, rot_err, iteration - 1)
        blocks = []
        for target in targets:
            jac = robot.jacobian(q, target.link, target.point)
            blocks.append(jac if target.orientation else jac[:3])
        jac = np.vstack(blocks)[:, columns]
        step = jac.T @ np.linalg.solve(jac @ jac.T + damping**2 * np.eye(len(jac)), error)
        scale = min(1.0, 0.2 / max(1e-12, float(np.abs(step).max())))  # at most 0.2 rad (or m) per step
        trial = q.copy()
        trial[columns] = np.clip(q[columns] + scale * step, lower[columns], upper[columns])
        trial_error, trial_pos, trial_rot = _errors(robot, trial, targets)
        if np.linalg.norm(trial_error) >= np.linalg.norm(error) and scale * np.abs(step).max() < 1e-10:
            break
        q, error, pos_err, rot_err = trial, trial_error, trial_pos, trial_rot
    return IKResult(q, pos_err < tolerance and rot_err < rotation_tolerance, pos_err, rot_err, max_iterations)
