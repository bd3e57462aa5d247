"""Four-pin placements from one picture: pins outside the true workpiece, the command and its 3D check."""

import csv
import json

import cv2
import numpy as np
import pytest
import shapely
from conftest import REPO
from data.vision_sets import workpiece, workpiece_set

from cageplan.analytic.four_pin import FourPinGripper, caged_opening_max, pins_in_object_frame
from cageplan.cli import main
from cageplan.geometry.silhouette import top_view
from cageplan.vision.four_pin import place_from_image

CAMERA = REPO / "examples" / "cameras" / "nut_top_down.yaml"
NUT = REPO / "objects" / "hex_nut.stl"


@pytest.fixture(scope="module")
def flat_nut():
    """A picture of the hex nut lying flat (the first flat one of a fixed set)."""
    return next(s for s in workpiece_set("hex_nut", 6, seed=41) if s.pose_index == 0)


def test_ranked_pins_stay_outside_the_true_nut_and_match_the_placement_on_the_true_pose(flat_nut):
    mesh, poses = workpiece("hex_nut")
    gripper = FourPinGripper(0.003, 0.030, 0.030)  # g = 15.2 mm < the nut's 16.6 mm width
    result = place_from_image(mesh, flat_nut.image, flat_nut.camera, gripper, poses=poses)
    assert len(result.placements) > 20 and result.candidates == 400
    world = mesh.vertices @ flat_nut.transform[:3, :3].T + flat_nut.transform[:3, 3]
    truth = top_view(world, mesh.faces)
    for placed in result.placements:
        clearance = min(truth.distance(shapely.Point(p)) for p in placed.pins) - gripper.pin_radius
        assert clearance > 0.0
    # the best placement's pins clear the true nut's hull by its margin, give or take the pose error
    best = result.placements[0]
    hull = truth.convex_hull.exterior
    clearance = min(hull.distance(shapely.Point(p)) for p in best.pins) - gripper.pin_radius
    assert clearance >= best.placement.margin - 2e-4
    # and they are where the same placement on the true pose (the symmetric yaw nearest the estimate) puts them
    period = poses[0].yaw_period
    yaw = flat_nut.yaw_deg + period * np.round((result.estimate.best.yaw_deg - flat_nut.yaw_deg) / period)
    local = pins_in_object_frame(gripper, np.array([[best.placement.x, best.placement.y, best.placement.yaw_deg]]))[0]
    c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    expected = local @ np.array([[c, -s], [s, c]]).T + [flat_nut.x, flat_nut.y]
    assert np.linalg.norm(best.pins - expected, axis=1).max() < 2e-4
    # pins in the picture are where the table points project
    pixels = flat_nut.camera.project(np.column_stack([best.pins, np.zeros(4)]))
    assert best.pins_image == pytest.approx(pixels)


def test_fourpin_place_from_a_picture_writes_pose_placements_and_annotation(tmp_path, capsys, flat_nut):
    cv2.imwrite(str(tmp_path / "nut.png"), flat_nut.image)
    _, poses = workpiece("hex_nut")
    opening = 0.9 * caged_opening_max(poses[0].width, 0.003)
    argv = ["fourpin", "place", str(NUT), "--opening", f"{opening:.5f}", "--image", str(tmp_path / "nut.png")]
    argv += ["--camera", str(CAMERA), "--out", str(tmp_path / "out"), "--verify", "--checks", "3000"]
    assert main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("nut.png: resting pose 0 of ")
    pose = json.loads((tmp_path / "out" / "nut_pose.json").read_text())
    assert np.hypot(pose["x"] - flat_nut.x, pose["y"] - flat_nut.y) < 2e-4
    assert pose["resting_pose"] == 0 and pose["stable_poses"] == list(poses[0].members)
    assert pose["verify"]["verdict"] == "no_escape_found"  # below the lemma's bound: caged, and the 3D check agrees
    assert pose["verify"]["opening"] < pose["verify"]["analytic_caged_max"]
    with open(tmp_path / "out" / "nut_placements.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == pose["placements"] > 0
    assert float(rows[0]["margin"]) >= float(rows[-1]["margin"])
    assert any(line.startswith("3D check at opening ") and "no_escape_found" in line for line in lines)
    assert cv2.imread(str(tmp_path / "out" / "nut_annotated.png")).shape == flat_nut.image.shape


def test_fourpin_place_names_the_picture_that_shows_no_workpiece_or_two(tmp_path, capsys):
    import trimesh

    from cageplan.vision.render import render

    mesh, _ = workpiece("hex_nut")
    camera = next(workpiece_set("hex_nut", 1, seed=1)).camera
    cv2.imwrite(str(tmp_path / "empty.png"), np.full((480, 640, 3), 90, np.uint8))
    two = trimesh.util.concatenate(
        [mesh.copy().apply_translation([-0.02, 0, 0]), mesh.copy().apply_translation([0.02, 0, 0])]
    )
    cv2.imwrite(str(tmp_path / "two.png"), render(two, np.eye(4), camera).image)
    base = ["fourpin", "place", str(NUT), "--opening", "0.026", "--camera", str(CAMERA), "--out", str(tmp_path)]
    assert main(base + ["--image", str(tmp_path / "empty.png")]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  {tmp_path / 'empty.png'}: no object found in the image (no pixel differs from the table colour by more "
        "than 6 sigma)\n"
    )
    assert main(base + ["--image", str(tmp_path / "two.png")]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  {tmp_path / 'two.png'}: image has 2 candidate objects (areas 9014, 8951 pixels; each at least 20% of "
        "the largest): expected one object on the table\n"
    )
    assert main(["fourpin", "place", str(NUT), "--opening", "0.026", "--image", str(tmp_path / "two.png")]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        "  --camera: required with --image (the camera YAML the picture was taken with)\n"
    )


def test_a_camera_file_with_a_bad_key_stops_the_command(tmp_path, capsys):
    bad = tmp_path / "camera.yaml"
    bad.write_text(CAMERA.read_text().replace("fx:", "f_x:"))
    cv2.imwrite(str(tmp_path / "empty.png"), np.full((480, 640, 3), 90, np.uint8))
    argv = ["fourpin", "place", str(NUT), "--opening", "0.026", "--image", str(tmp_path / "empty.png")]
    assert main(argv + ["--camera", str(bad)]) == 2
    assert capsys.readouterr().err == (
        f"error: {bad}: 2 configuration errors\n"
        "  intrinsics.f_x: unknown key; did you mean 'fx'?\n"
        "  intrinsics.fx: required key is missing\n"
    )
