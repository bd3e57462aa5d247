import numpy as np
import pytest

from cageplan.geometry.transforms import (
    matrix_to_quat,
    quat_angle,
    quat_to_matrix,
    random_quaternions,
    rpy_to_matrix,
    slerp,
)


def test_rpy_yaw_90_maps_x_to_y():
    rotation = rpy_to_matrix([0, 0, 90])
    assert rotation @ np.array([1.0, 0, 0]) == pytest.approx([0, 1, 0], abs=1e-12)
    assert rotation.dtype == np.float64


def test_quaternion_matrix_round_trip():
    rng = np.random.default_rng(3)
    for quat in random_quaternions(rng, 50):
        back = matrix_to_quat(quat_to_matrix(quat))
        assert abs(abs(np.dot(back, quat)) - 1.0) < 1e-12
        assert np.linalg.det(quat_to_matrix(quat)) == pytest.approx(1.0)


def test_slerp_endpoints_and_half_angle():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = matrix_to_quat(rpy_to_matrix([0, 0, 90]))
    assert slerp(q0, q1, 0.0) == pytest.approx(q0)
    assert abs(np.dot(slerp(q0, q1, 1.0), q1)) == pytest.approx(1.0)
    assert quat_angle(q0, slerp(q0, q1, 0.5)) == pytest.approx(np.pi / 4)
    # the shorter arc is taken whatever the sign of q1
    assert quat_angle(q0, slerp(q0, -q1, 0.5)) == pytest.approx(np.pi / 4)
