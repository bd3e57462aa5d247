"""Rigid transforms in float64.

Quaternions are ``(w, x, y, z)`` with unit norm, as OMPL's SO3 and FCL use.
Euler angles are roll-pitch-yaw in degrees, applied as ``Rz(yaw) Ry(pitch) Rx(roll)``.
"""

from __future__ import annotations

import numpy as np


def rpy_to_matrix(rpy_deg) -> np.ndarray:
    """Rotation matrix from roll, pitch, yaw in degrees.

    Parameters
    ----------
    rpy_deg : (3,) float
        Roll about x, pitch about y, yaw about z, in degrees.

    Returns
    -------
    rotation : (3, 3) float
    """
    roll, pitch, yaw = np.radians(np.asarray(rpy_deg, dtype=np.float64))
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def quat_to_matrix(quat) -> np.ndarray:
    """Rotation matrix of a unit quaternion.

    Parameters
    ----------
    quat : (4,) float
        ``(w, x, y, z)``.

    Returns
    -------
    rotation : (3, 3) float
    """
    w, x, y, z = np.asarray(quat, dtype=np.float64)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quat(rotation) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` with ``w >= 0`` of a rotation matrix.

    Parameters
    ----------
    rotation : (3, 3) float

    Returns
    -------
    quat : (4,) float
    """
    m = np.asarray(rotation, dtype=np.float64)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    q = np.asarray(q, dtype=np.float64)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def pose_matrix(position=(0.0, 0.0, 0.0), rotation=None) -> np.ndarray:
    """Homogeneous transform from a position and a rotation matrix.

    Parameters
    ----------
    position : (3,) float
    rotation : (3, 3) float, optional
        Identity when omitted.

    Returns
    -------
    transform : (4, 4) float
    """
    transform = np.eye(4)
    transform[:3, 3] = np.asarray(position, dtype=np.float64)
    if rotation is not None:
        transform[:3, :3] = np.asarray(rotation, dtype=np.float64)
    return transform


def axis_angle_matrix(axis, angle: float) -> np.ndarray:
    """Rotation by ``angle`` (radians) about ``axis`` (Rodrigues).

    Parameters
    ----------
    axis : (3,) float
        Need not be unit.
    angle : float

    Returns
    -------
    rotation : (3, 3) float
    """
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    cross = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * (cross @ cross)


def quat_angle(q0, q1) -> float:
    """Rotation angle in radians between two unit quaternions (sign-invariant)."""
    dot = abs(float(np.dot(q0, q1)))
    return 2.0 * float(np.arccos(min(1.0, dot)))


def slerp(q0, q1, t: float) -> np.ndarray:
    """Spherical interpolation along the shorter arc, as OMPL's SO3 does.

    Parameters
    ----------
    q0, q1 : (4,) float
        Unit quaternions ``(w, x, y, z)``.
    t : float
        In ``[0, 1]``.

    Returns
    -------
    quat : (4,) float
    """
    q0 = np.asarray(q0, dtype=np.float64)
    q1 = np.asarray(q1, dtype=np.float64)
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 1.0 - 1e-12:
        q = q0 + t * (q1 - q0)
        return q / np.linalg.norm(q)
    theta = np.arccos(dot)
    s = np.sin(theta)
    return (np.sin((1.0 - t) * theta) * q0 + np.sin(t * theta) * q1) / s


def random_quaternions(rng: np.random.Generator, count: int) -> np.ndarray:
    """Uniformly distributed unit quaternions (Shoemake's method).

    Returns
    -------
    quats : (count, 4) float
    """
    u1, u2, u3 = rng.random((3, count))
    a, b = np.sqrt(1.0 - u1), np.sqrt(u1)
    return np.column_stack(
        [a * np.sin(2 * np.pi * u2), a * np.cos(2 * np.pi * u2), b * np.sin(2 * np.pi * u3), b * np.cos(2 * np.pi * u3)]
    )[:, [3, 0, 1, 2]]
