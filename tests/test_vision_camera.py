"""The pinhole camera on the palm, back-projection, distortion and camera files."""

import numpy as np
import pytest

from cageplan.errors import ConfigError, GeometryError
from cageplan.geometry.transforms import pose_matrix, rpy_to_matrix
from cageplan.vision.camera import PinholeCamera, TopViewCamera, intrinsic_matrix
from cageplan.vision.camera_file import load_camera

K = intrinsic_matrix(500.0, 500.0, 319.5, 239.5)
# palm at (0.1, -0.2, 0.5), turned Rz(90) Rx(180): R_palm = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]
PALM = pose_matrix([0.1, -0.2, 0.5], rpy_to_matrix([180.0, 0.0, 90.0]))


def test_palm_rotation_is_the_hand_computed_one():
    assert PALM[:3, :3] == pytest.approx(np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]]), abs=1e-12)


def test_camera_point_maps_to_the_world_by_eq_1():
    # p_w = p_palm + R_palm p_c: (0.1, -0.2, 0.5) + (0.02, 0.01, -0.3)
    camera = PinholeCamera.on_palm(K, (640, 480), PALM)
    assert camera.to_world([[0.01, 0.02, 0.3]])[0] == pytest.approx([0.12, -0.19, 0.2], abs=1e-12)
    assert camera.to_camera([[0.12, -0.19, 0.2]])[0] == pytest.approx([0.01, 0.02, 0.3], abs=1e-12)


def test_a_camera_mounted_off_the_palm_composes_its_mount():
    # 5 cm along the palm's y: the centre moves by R_palm (0, 0.05, 0) = (0.05, 0, 0)
    camera = PinholeCamera.on_palm(K, (640, 480), PALM, pose_matrix([0.0, 0.05, 0.0]))
    assert camera.centre == pytest.approx([0.15, -0.2, 0.5], abs=1e-12)
    assert camera.to_world([[0.01, 0.02, 0.3]])[0] == pytest.approx([0.17, -0.19, 0.2], abs=1e-12)


def test_back_projection_onto_the_table_is_the_hand_computed_point():
    camera = PinholeCamera.on_palm(K, (640, 480), PALM)
    # 100 px right of the principal point: ray (0.2, 0, 1) in the camera, (0, 0.2, -1) in the world
    points = camera.back_project([[419.5, 239.5], [319.5, 239.5]], 0.0)
    assert points[0] == pytest.approx([0.1, -0.1, 0.0], abs=1e-12)
    assert points[1] == pytest.approx([0.1, -0.2, 0.0], abs=1e-12)
    # on a plane 0.1 m up the ray has 0.4 m to go: 0.08 m sideways
    assert camera.to_table([[419.5, 239.5]], 0.1)[0] == pytest.approx([0.1, -0.12], abs=1e-12)
    assert camera.metres_per_pixel([0.1, -0.2, 0.0]) == pytest.approx(0.5 / 500.0)


def test_pixels_that_miss_the_table_are_refused():
    camera = PinholeCamera.on_palm(K, (640, 480), PALM)
    with pytest.raises(GeometryError) as error:
        camera.back_project([[319.5, 239.5]], 0.6)  # a plane above the camera
    assert str(error.value) == "1 pixel rays do not meet the plane z = 0.6 in front of the camera (camera at z = 0.5)"


def test_projection_and_back_projection_invert_each_other_through_a_distorted_lens():
    camera = PinholeCamera.on_palm(K, (640, 480), PALM, distortion=[-0.25, 0.08, 0.001, -0.0015, 0.0])
    rng = np.random.default_rng(3)
    points = np.column_stack([rng.uniform(-0.15, 0.35, 50), rng.uniform(-0.4, 0.0, 50), np.zeros(50)])
    pixels = camera.project(points)
    ideal = camera.without_distortion().project(points)
    assert np.abs(pixels - ideal).max() > 5.0  # the lens bends by pixels, so the test can fail
    assert camera.back_project(pixels, 0.0) == pytest.approx(points, abs=1e-7)


def test_undistorting_an_image_straightens_a_line():
    import cv2

    camera = PinholeCamera.looking_down(500.0, (640, 480), [0, 0, 0.5], distortion=[-0.3, 0.1, 0, 0, 0])
    # a straight table line seen through the lens, drawn where the lens puts it
    world = np.column_stack([np.linspace(-0.25, 0.25, 400), np.full(400, 0.18), np.zeros(400)])
    image = np.zeros((480, 640), np.uint8)
    for u, v in camera.project(world):
        cv2.circle(image, (int(round(16 * u)), int(round(16 * v))), 24, 255, -1, cv2.LINE_AA, 4)
    straight = camera.undistort_image(image)

    def centre_rows(picture):
        weights = picture.astype(np.float64)
        columns = np.flatnonzero(weights.sum(axis=0) > 0)
        return (weights[:, columns] * np.arange(480)[:, None]).sum(axis=0) / weights[:, columns].sum(axis=0)

    assert np.ptp(centre_rows(image)) > 10  # bent by more than 10 rows
    assert np.ptp(centre_rows(straight)) < 1.0  # straight again


def test_the_orthographic_camera_is_unchanged():
    camera = TopViewCamera(4000.0, np.array([0.1, 0.2]))
    assert camera.to_table([[40.0, 80.0]])[0] == pytest.approx([0.11, 0.18])
    assert camera.to_pixels([[0.11, 0.18]])[0] == pytest.approx([40.0, 80.0])


CAMERA_FILE = """
image_size: [640, 480]
intrinsics: {fx: 800.0, fy: 810.0, cx: 319.5, cy: 239.5}
distortion: [-0.1, 0.01, 0.0, 0.0, 0.0]
palm: {position: [0.1, -0.2, 0.5], rpy: [180, 0, 90]}
camera_in_palm: {position: [0.0, 0.05, 0.0]}
table_height: 0.01
stereo: {baseline: 0.06}
"""


def test_a_camera_file_gives_the_camera_it_describes(tmp_path):
    path = tmp_path / "camera.yaml"
    path.write_text(CAMERA_FILE)
    setup = load_camera(path)
    camera = setup.camera
    assert camera.matrix == pytest.approx(intrinsic_matrix(800.0, 810.0, 319.5, 239.5))
    assert camera.image_size == (640, 480)
    assert camera.distortion == pytest.approx([-0.1, 0.01, 0.0, 0.0, 0.0])
    assert camera.centre == pytest.approx([0.15, -0.2, 0.5])
    assert setup.table_z == 0.01
    # the right camera of the rectified pair: 6 cm along the left camera's x, which is world +y here
    assert setup.right.centre == pytest.approx([0.15, -0.14, 0.5])
    assert setup.right.rotation == pytest.approx(camera.rotation)


def test_the_bundled_camera_files_load():
    from conftest import REPO

    for path in sorted((REPO / "examples" / "cameras").glob("*.yaml")):
        setup = load_camera(path)
        assert setup.camera.rotation[2, 2] == pytest.approx(-1.0)  # they all look straight down


def test_bad_keys_of_a_camera_file_are_named_with_value_and_expectation(tmp_path):
    path = tmp_path / "camera.yaml"
    path.write_text(
        """
image_size: [640, 480.5]
intrinsics: {fx: -800, fy: 800, cx: 319.5, cz: 239.5}
distortion: [0.1, 0.2, 0.3]
palm: {position: [0, 0, 0.5], rpy: [180, 0]}
stereo: {baseline: -0.06}
tabel_height: 0.0
"""
    )
    with pytest.raises(ConfigError) as error:
        load_camera(path)
    assert error.value.problems == [
        "tabel_height: unknown key; did you mean 'table_height'?",
        "image_size: must be [width, height], two whole numbers of pixels > 0, got [640, 480.5]",
        "intrinsics.cz: unknown key; expected one of: fx, fy, cx, cy",
        "intrinsics.cy: required key is missing",
        "intrinsics.fx: must be > 0, got -800",
        "distortion: must be a list of 4, 5 or 8 numbers (OpenCV's k1, k2, p1, p2[, k3[, k4, k5, k6]]), "
        "got [0.1, 0.2, 0.3]",
        "palm.rpy: must be a list of 3 numbers, got [180, 0]",
        "stereo.baseline: must be > 0, got -0.06",
    ]
    assert str(error.value).splitlines()[0] == f"{path}: 8 configuration errors"


def test_a_camera_looking_up_or_below_the_table_is_refused(tmp_path):
    path = tmp_path / "camera.yaml"
    path.write_text(
        "image_size: [640, 480]\nintrinsics: {fx: 800, fy: 800, cx: 319.5, cy: 239.5}\n"
        "palm: {position: [0, 0, 0.5], rpy: [0, 0, 0]}\n"
    )
    with pytest.raises(ConfigError) as error:
        load_camera(path)
    assert error.value.problems == [
        "palm: the camera must look down at the table (its optical axis, camera z, pointing below the horizon), "
        "got an axis of [0.0, 0.0, 1.0] in the world"
    ]
    path.write_text(
        "image_size: [640, 480]\nintrinsics: {fx: 800, fy: 800, cx: 700, cy: 239.5}\n"
        "palm: {position: [0, 0, -0.5], rpy: [180, 0, 0]}\n"
    )
    with pytest.raises(ConfigError) as error:
        load_camera(path)
    assert error.value.problems == ["intrinsics.cx: must lie inside the image, from 0 to 639 pixels, got 700"]
