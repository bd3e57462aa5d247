"""Scissors from a palm camera: the majority vote, handles in the world, stereo distance, the command."""

import json

import cv2
import numpy as np
import pytest
from conftest import REPO
from data.vision_sets import handles_found, scissors_set

from cageplan.cli import main
from cageplan.geometry.transforms import pose_matrix
from cageplan.vision.scissors import locate_scissors, vote_orientation
from cageplan.vision.stereo import handle_stereo, triangulate


def test_the_vote_is_the_sign_of_p_cross_x():
    handles = np.array([[0.0, -0.02], [0.0, 0.02]])  # p along +y: left of p is -x
    midpoints = np.array([[-0.05, 0.001], [-0.08, -0.003], [0.02, 0.0], [-0.1, 0.004]])
    votes, direction, signs = vote_orientation(handles, midpoints)
    assert votes == (3, 1)
    assert signs.tolist() == [1, 1, -1, 1]
    assert direction == pytest.approx([-1.0, 0.0])  # the blades are where most segments are
    tied, undecided, _ = vote_orientation(handles, midpoints[:2] * [[1, 1], [-1, 1]])
    assert tied == (1, 1) and undecided is None


def test_rectified_disparities_give_depth_f_b_over_d():
    matrix = np.array([[450.0, 0, 319.5], [0, 450.0, 239.5], [0, 0, 1]])
    points = triangulate([[364.5, 194.5]], [27.0], matrix, 0.06)
    assert points[0] == pytest.approx([0.1, -0.1, 1.0])  # Z = 450 * 0.06 / 27; X = 45 px * Z / f
    distance = handle_stereo([[419.5, 139.5], [300.0, 250.0]], [[273.0, 250.2], [392.5, 139.6]], matrix, 0.06)
    assert distance.disparities.tolist() == pytest.approx([27.0, 27.0])  # paired along the rows
    assert distance.distance == pytest.approx(1.0)


@pytest.fixture(scope="module")
def simple():
    return list(scissors_set(4, seed=21))


def test_handles_and_orientation_of_plain_scissors_from_above(simple):
    assert {s.name for s in simple} >= {"scissors_open", "ycb"}
    for sample in simple:
        view = locate_scissors(sample.image, sample.camera, 0.0, sample.thickness)
        assert handles_found(sample, view.handles)
        # the centres on the handle plane are within a millimetre of the truth
        error = np.linalg.norm(view.handles[:, None] - sample.handles[None], axis=2).min(axis=1)
        assert error.max() < 1e-3
        assert view.votes[0] != view.votes[1]
        assert np.degrees(np.arccos(view.direction @ sample.blades)) < 5.0


def test_decorated_handles_on_a_tilted_camera():
    # three fixed pictures; bench/vision.py measures the rate on a hundred (some decorations match the table)
    for sample in scissors_set(3, seed=31, decorated=True, tilt_deg=15.0):
        view = locate_scissors(sample.image, sample.camera, 0.0, sample.thickness)
        assert handles_found(sample, view.handles)
        assert np.degrees(np.arccos(view.direction @ sample.blades)) < 5.0


def test_stereo_distance_within_half_a_percent():
    for sample in scissors_set(2, seed=23, stereo=True, heights=(0.25, 0.9)):
        right_camera = sample.camera.with_pose(sample.camera.pose @ pose_matrix([sample.baseline, 0, 0]))
        left = locate_scissors(sample.image, sample.camera, 0.0, sample.thickness)
        right = locate_scissors(sample.right, right_camera, 0.0, sample.thickness)
        distance = handle_stereo(left.handles_image, right.handles_image, sample.camera.matrix, sample.baseline)
        assert distance.distance == pytest.approx(sample.distance, rel=5e-3)


def camera_file(tmp_path, camera, baseline=None) -> str:
    rotation = camera.rotation
    yaw = np.degrees(np.arctan2(rotation[1, 0], rotation[0, 0]))
    assert rotation[:, 2] == pytest.approx([0, 0, -1])  # straight down: rpy [180, 0, yaw]
    text = (
        f"image_size: [{camera.image_size[0]}, {camera.image_size[1]}]\n"
        f"intrinsics: {{fx: {camera.matrix[0, 0]}, fy: {camera.matrix[1, 1]}, cx: {camera.matrix[0, 2]}, "
        f"cy: {camera.matrix[1, 2]}}}\n"
        f"palm: {{position: {camera.centre.tolist()}, rpy: [180, 0, {yaw}]}}\n"
    )
    if baseline:
        text += f"stereo: {{baseline: {baseline}}}\n"
    path = tmp_path / "camera.yaml"
    path.write_text(text)
    return str(path)


def test_scissors_locate_reports_votes_handles_and_distance(tmp_path, capsys):
    sample = next(scissors_set(1, seed=23, stereo=True, heights=(0.4, 0.6)))
    cv2.imwrite(str(tmp_path / "left.png"), sample.image)
    cv2.imwrite(str(tmp_path / "right.png"), sample.right)
    camera = camera_file(tmp_path, sample.camera, sample.baseline)
    argv = [
        "scissors",
        "locate",
        str(tmp_path / "left.png"),
        "--camera",
        camera,
        "--right",
        str(tmp_path / "right.png"),
    ]
    argv += ["--thickness", str(sample.thickness), "--out", str(tmp_path / "out")]
    assert main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("left.png: ") and lines[0].endswith("handle pair [0, 1]")
    assert lines[2].startswith("votes: ") and "orientation" in lines[2]
    result = json.loads((tmp_path / "out" / "left_scissors.json").read_text())
    assert np.array(result["handles"]) == pytest.approx(sample.handles, abs=1e-3)
    assert result["stereo"]["distance"] == pytest.approx(sample.distance, rel=5e-3)
    assert float(lines[3].split()[2]) == pytest.approx(sample.distance, rel=5e-3)
    annotated = cv2.imread(str(tmp_path / "out" / "left_annotated.png"))
    assert annotated.shape == sample.image.shape


def test_scissors_locate_refuses_a_pair_without_a_baseline_and_a_picture_without_scissors(tmp_path, capsys):
    sample = next(scissors_set(1, seed=24))
    cv2.imwrite(str(tmp_path / "left.png"), sample.image)
    camera = camera_file(tmp_path, sample.camera)
    argv = ["scissors", "locate", str(tmp_path / "left.png"), "--camera", camera, "--right", str(tmp_path / "left.png")]
    assert main(argv) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  --right: {camera} gives no stereo baseline; expected a key stereo: {{baseline: B}} (metres)\n"
    )
    table = np.full_like(sample.image, 120)
    cv2.imwrite(str(tmp_path / "table.png"), table)
    assert main(["scissors", "locate", str(tmp_path / "table.png"), "--camera", camera]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  {tmp_path / 'table.png'}: no object found in the image (no pixel differs from the table colour by "
        "more than 6 sigma)\n"
    )


def test_the_bundled_stereo_camera_is_the_sets_camera():
    from cageplan.vision.camera_file import load_camera

    setup = load_camera(REPO / "examples" / "cameras" / "scissors_palm_stereo.yaml")
    sample = next(scissors_set(1, seed=25, heights=(0.5, 0.5)))
    assert setup.camera.matrix == pytest.approx(sample.camera.matrix)
    assert setup.camera.pose == pytest.approx(sample.camera.pose)
    assert setup.baseline == 0.06
