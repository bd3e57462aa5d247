"""``cageplan plan`` with ``object_from_image``: the cage moved to the detected pose, checked against the pictures'
true poses (examples/images/truth.json, written by examples/images/make_images.py), and exact key errors."""

import json

import numpy as np
import pytest
from conftest import REPO
from test_arm import CUSTOM  # the small custom cage of the arm tests: a cage type with no picture step

from cageplan.arm.plan import load_plans
from cageplan.arm.robot import load_robot
from cageplan.cli import main
from cageplan.errors import ConfigError
from cageplan.geometry.transforms import matrix_to_quat, pose_matrix

EXAMPLES = REPO / "examples"
TRUTH = json.loads((EXAMPLES / "images" / "truth.json").read_text())
#: the issue's vision targets: position within 1 mm, yaw within 2 degrees
POSITION, YAW = 1e-3, 2.0


def run_example(tmp_path_factory, name):
    out = tmp_path_factory.mktemp(name)
    assert main(["plan", str(EXAMPLES / f"plan_from_image_{name}.yaml"), "--out", str(out)]) == 0
    return out, json.loads((out / "plan_summary.json").read_text())


@pytest.fixture(scope="module")
def nut_plan(tmp_path_factory):
    return run_example(tmp_path_factory, "hex_nut")


@pytest.fixture(scope="module")
def scissors_plan(tmp_path_factory):
    return run_example(tmp_path_factory, "scissors")


def final_positions(out, robot, links, waypoint=-1):
    """Link origins at one waypoint of the written trajectory, from forward kinematics: (k, 3)."""
    q = np.array(json.loads((out / "trajectory.json").read_text())["positions"][waypoint])
    poses = robot.forward(q)
    return np.array([poses[link][:3, 3] for link in links])


def inserted_waypoint(summary) -> int:
    entry = next(p for p in summary["phases"] if p["phase"] == "insertion")
    return entry["first_waypoint"] + entry["waypoints"] - 1


def yaw_difference(a, b, period=360.0):
    return abs((a - b + 0.5 * period) % period - 0.5 * period)


def test_the_nut_is_found_at_its_true_pose_and_the_cage_moved_there(nut_plan):
    out, summary = nut_plan
    record, truth = summary["object_from_image"], TRUTH["hex_nut"]
    detection, motion = record["detection"], record["motion"]
    assert detection["resting_pose"] == 0 and detection["symmetry"] == 6  # lying flat: yaw modulo 60 degrees
    # the nut's centre of mass sits on its mesh frame's z axis: the detected centre is the true shift
    assert np.hypot(detection["x"] - truth["x"], detection["y"] - truth["y"]) < POSITION
    # the cage holds the nut in its mesh frame (object_pose identity): the motion is the true one
    assert np.hypot(motion["x"] - truth["x"], motion["y"] - truth["y"]) < POSITION
    assert yaw_difference(motion["yaw_deg"], truth["yaw_deg"], 60.0) < YAW
    assert motion["z"] == 0.0 and np.array(motion["matrix"])[2, 2] == 1.0
    assert (out / record["annotated"]).is_file() and record["annotated"] == "hex_nut_annotated.png"


def test_the_pins_close_around_the_detected_nut_not_around_the_origin(nut_plan):
    import shapely

    from cageplan.geometry.meshes import load_mesh
    from cageplan.geometry.silhouette import top_view

    out, summary = nut_plan
    robot = load_robot(REPO / "robots" / "industrial6_fourpin.urdf", base=pose_matrix([-0.35, 0.0, 0.002]))
    links = ["pin1", "pin2", "pin3", "pin4"]
    detection = summary["object_from_image"]["detection"]
    pins = final_positions(out, robot, links)[:, :2]
    # the pins' centroid is the gripper centre: on the detected nut, 22 mm from where the cage was verified
    assert np.linalg.norm(pins.mean(axis=0) - [detection["x"], detection["y"]]) < POSITION
    assert np.linalg.norm(pins.mean(axis=0)) > 0.02
    # and around the true nut: every pin clear of its footprint at the pre-shape opening, the nut inside them
    mesh, _ = load_mesh(REPO / TRUTH["hex_nut"]["mesh"])
    transform = np.array(TRUTH["hex_nut"]["transform"])
    nut = top_view(mesh.vertices @ transform[:3, :3].T + transform[:3, 3], mesh.faces)
    inserted = final_positions(out, robot, links, inserted_waypoint(summary))[:, :2]
    assert min(nut.distance(shapely.Point(p)) for p in inserted) > 0.003  # the pin radius
    assert shapely.Polygon(inserted).contains(shapely.Point(TRUTH["hex_nut"]["x"], TRUTH["hex_nut"]["y"]))
    assert summary["squeeze_separation"]["all_within_cage"]


def test_the_scissors_are_found_at_their_true_pose_and_the_cage_moved_there(scissors_plan):
    out, summary = scissors_plan
    record, truth = summary["object_from_image"], TRUTH["scissors"]
    motion = record["motion"]
    assert np.hypot(motion["x"] - truth["x"], motion["y"] - truth["y"]) < POSITION
    assert yaw_difference(motion["yaw_deg"], truth["yaw_deg"]) < YAW
    detection = record["detection"]
    assert detection["votes"]["left"] + detection["votes"]["right"] > 0
    assert detection["handle_spacing"] == pytest.approx(detection["cage_handle_spacing"], rel=0.01)
    assert (out / record["annotated"]).is_file()


def test_the_fingers_go_into_the_true_handle_holes(scissors_plan):
    import shapely

    from cageplan.config import load_config

    out, summary = scissors_plan
    cage = {c.name: c for c in load_config(EXAMPLES / "scissors.yaml").cages}["parametric-open-2-fingers"]
    family = cage.family
    transform = np.array(TRUTH["scissors"]["transform"])
    holes = [family.holes[i].ring @ transform[:2, :2].T + transform[:2, 3] for i in family.used_holes]
    robot = load_robot(REPO / "robots" / "arm7_gripper.urdf", base=pose_matrix([-0.45, 0.0, 0.002]))
    tips = final_positions(out, robot, ["fingertip_left", "fingertip_right"], inserted_waypoint(summary))
    radius = family.fingers[0].shape.param("radius")
    for tip, ring in zip(tips, holes):
        hole = shapely.Polygon(ring)
        point = shapely.Point(tip[:2])
        assert hole.contains(point) and hole.exterior.distance(point) > radius  # the finger fits, in the true hole
    # at the caged height: the tips are s_pre above the table
    assert tips[:, 2] == pytest.approx(summary["cage"]["s_pre"], abs=1e-5)
    # where the cage would have put them without the picture, they miss the true holes
    assert not any(shapely.Polygon(ring).contains(shapely.Point(f.xy)) for f, ring in zip(family.fingers, holes))


def assert_moved(a, b, motion):
    """Body ``b`` is body ``a`` moved by ``motion``."""
    expected = motion @ a.pose
    assert a.name == b.name and b.pose[:3, 3] == pytest.approx(expected[:3, 3], abs=1e-12)
    # pins and fingers are cylinders about z (a turn about it is no turn); palms and tables turn
    columns = [2] if a.shape.kind == "cylinder" else [0, 1, 2]
    assert b.pose[:3, columns] == pytest.approx(expected[:3, columns], abs=1e-12)


def test_a_moved_cage_is_the_verified_cage_moved_rigidly():
    from cageplan.arm.from_image import place_family, planar_motion
    from cageplan.config import load_config
    from cageplan.world import CollisionWorld

    motion = planar_motion(0.02, 0.01, 0.003, 75.0)
    cages = {c.name: c for c in load_config(EXAMPLES / "four_pin.yaml").cages}
    for family in (cages["hex_nut-roll0"].family, cages["block-roll0"].family):
        moved = place_family(family, motion)
        for separation in (0.024, 0.03):
            before, after = family.scene(separation), moved.scene(separation)
            for a, b in zip(before.effectors + before.environment, after.effectors + after.environment):
                assert_moved(a, b, motion)
            # distances do not change under a rigid motion: the same clearance at the start
            start, end = family.object.pose, moved.object.pose
            assert end == pytest.approx(motion @ start, abs=1e-12)
            clearance = CollisionWorld(before).clearance(start[:3, 3], matrix_to_quat(start[:3, :3]))
            assert CollisionWorld(after).clearance(end[:3, 3], matrix_to_quat(end[:3, :3])) == pytest.approx(
                clearance, abs=1e-9
            )
        assert [a @ [1.0, 0.0, 0.0] for a in moved.probe_axes()] == pytest.approx(
            [(motion[:3, :3] @ a) @ [1.0, 0.0, 0.0] for a in family.probe_axes()], abs=1e-12
        )


def test_a_moved_ring_cage_carries_its_holes_and_fingers():
    from cageplan.arm.from_image import place_family, planar_motion
    from cageplan.config import load_config

    motion = planar_motion(0.02, 0.015, 0.0, 105.0)
    family = {c.name: c for c in load_config(EXAMPLES / "scissors.yaml").cages}["parametric-open-2-fingers"].family
    moved = place_family(family, motion)
    for a, b in zip(family.effectors_at(0.004) + family.environment, moved.effectors_at(0.004) + moved.environment):
        assert_moved(a, b, motion)
    for a, b in zip(family.holes, moved.holes):
        assert b.ellipse.center == pytest.approx(motion[:2, :2] @ a.ellipse.center + motion[:2, 3], abs=1e-12)
        # the major axis turns with the scissors (an axis: modulo 180 degrees), and stays in (-90, 90]
        assert yaw_difference(b.ellipse.angle_deg, a.ellipse.angle_deg + 105.0, 180.0) < 1e-9
        assert -90.0 < b.ellipse.angle_deg <= 90.0
        assert b.inscribed_radius == a.inscribed_radius
    assert moved.silhouette.area == pytest.approx(family.silhouette.area, rel=1e-12)


# --------------------------------------------------------------------------
# Errors
# --------------------------------------------------------------------------
PLAN = """robot: {robots}/industrial6_fourpin.urdf
base: {{position: [-0.35, 0.0, 0.002]}}
cage: {{config: {examples}/four_pin.yaml, name: hex_nut-roll0, summary: {results}/four_pin/summary.json}}
object_from_image: {entry}
margin: {margin}
effector_links: [pin1, pin2, pin3, pin4]
initial: [0, 0.2, 0.6, 0, 0.8, 0, 0.02, 0.02, 0.02, 0.02]
squeeze_steps: 20
"""


def write_plan(tmp_path, entry, margin="0.0005"):
    path = tmp_path / "plan.yaml"
    text = PLAN.format(robots=REPO / "robots", examples=EXAMPLES, results=REPO / "results", entry=entry, margin=margin)
    path.write_text(text)
    return path


def problems_of(path):
    with pytest.raises(ConfigError) as error:
        load_plans(path, REPO / "results")
    return error.value.problems


IMAGE, CAMERA, MESH = EXAMPLES / "images" / "hex_nut.png", EXAMPLES / "cameras", REPO / "objects"


def test_a_missing_image_file_names_the_key_and_the_path(tmp_path):
    entry = f"{{image: missing.png, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/hex_nut.stl}}"
    assert problems_of(write_plan(tmp_path, entry)) == [
        f"object_from_image.image: image file not found: {tmp_path / 'missing.png'}"
    ]


def test_unknown_and_missing_keys_are_collected_with_the_plan_s_other_errors(tmp_path):
    entry = f"{{imgae: {IMAGE}, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/hex_nut.stl, scale: 2}}"
    assert problems_of(write_plan(tmp_path, entry, margin="-1")) == [
        "margin: must be > 0, got -1",
        "object_from_image.imgae: unknown key; did you mean 'image'?",
        "object_from_image.scale: unknown key; expected one of: image, camera, mesh",
        "object_from_image.image: required key is missing",
    ]


def test_not_a_mapping_and_not_a_path(tmp_path):
    assert problems_of(write_plan(tmp_path, "hex_nut.png")) == [
        "object_from_image: must be a mapping, got 'hex_nut.png'"
    ]
    entry = f"{{image: 3, camera: {CAMERA}/nut_top_down.yaml, mesh: [a]}}"
    assert problems_of(write_plan(tmp_path, entry)) == [
        "object_from_image.image: must be the path of an image file, got 3",
        "object_from_image.mesh: must be the path of a mesh file, got ['a']",
    ]


def test_a_bad_camera_file_names_the_file_and_its_key(tmp_path):
    camera = (CAMERA / "nut_top_down.yaml").read_text().replace("fx: 1000.0", "fx: -1000.0")
    (tmp_path / "bad.yaml").write_text(camera)
    entry = f"{{image: {IMAGE}, camera: bad.yaml, mesh: {MESH}/hex_nut.stl}}"
    assert problems_of(write_plan(tmp_path, entry)) == [
        "object_from_image.camera (bad.yaml).intrinsics.fx: must be > 0, got -1000"
    ]
    entry = f"{{image: {IMAGE}, camera: none.yaml, mesh: {MESH}/hex_nut.stl}}"
    assert problems_of(write_plan(tmp_path, entry)) == [
        f"object_from_image.camera: camera file not found: {tmp_path / 'none.yaml'}"
    ]


def test_a_picture_of_another_size_than_the_camera_s(tmp_path):
    entry = f"{{image: {EXAMPLES / 'images' / 'hex_nut.png'}, camera: {CAMERA}/piston_top_down.yaml, mesh: x.stl}}"
    (tmp_path / "x.stl").write_text("solid x\nendsolid x\n")
    problems = problems_of(write_plan(tmp_path, entry))
    assert problems[0].startswith("object_from_image.mesh: ")  # an empty STL
    import cv2

    small = cv2.imread(str(IMAGE))[:240, :320]
    cv2.imwrite(str(tmp_path / "small.png"), small)
    entry = f"{{image: small.png, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/hex_nut.stl}}"
    assert problems_of(write_plan(tmp_path, entry)) == [
        "object_from_image.image: small.png is 320 x 240 pixels; expected the 640 x 480 that camera "
        "nut_top_down.yaml is calibrated for"
    ]


def test_a_mesh_that_is_not_the_cage_s_object_is_refused(tmp_path, capsys):
    entry = f"{{image: {IMAGE}, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/gear.stl}}"
    path = write_plan(tmp_path, entry)
    assert main(["plan", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.splitlines()[0] == f"error: {path}: 1 configuration error"
    assert err.splitlines()[1] == (
        "  object_from_image.mesh: gear.stl (544 vertices, 59.93 x 59.93 x 10.00 mm) is not the cage's object "
        "'hex_nut' (536 vertices, 16.63 x 17.00 x 8.00 mm); "
        "expected the mesh the verified cage holds"
    )
    assert not (tmp_path / "out").exists()


def test_a_cage_type_without_an_image_step_is_refused(tmp_path, capsys):
    (tmp_path / "cages.yaml").write_text(CUSTOM)
    (tmp_path / "summary.json").write_text(json.dumps({"cages": [{"cage": "two-balls", "caged_max": 0.02}]}))
    (tmp_path / "plan.yaml").write_text(
        f"robot: {REPO / 'robots' / 'planar_two_arm.urdf'}\n"
        "cage: {config: cages.yaml, name: two-balls, summary: summary.json}\n"
        f"object_from_image: {{image: {IMAGE}, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/hex_nut.stl}}\n"
        "initial: [0, 0, 0, 1.5, 0, 0, -1.5, 0, 0]\n"
        "effector_links: [left_effector, right_effector]\n"
    )
    assert main(["plan", str(tmp_path / "plan.yaml"), "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err.splitlines()[1] == (
        "  object_from_image: cage 'two-balls' is a custom cage; a scene from an image needs a four-pin or ring cage"
    )


def test_a_picture_of_the_nut_on_its_side_is_not_the_verified_cage_s_pose(tmp_path, capsys):
    import cv2

    from cageplan.geometry.meshes import load_mesh
    from cageplan.vision.camera_file import load_camera
    from cageplan.vision.pose import resting_poses
    from cageplan.vision.render import render

    mesh, _ = load_mesh(MESH / "hex_nut.stl")
    poses = resting_poses(mesh)
    setup = load_camera(CAMERA / "nut_top_down.yaml")
    image = render(mesh, poses[1].world_transform(0.01, 0.0, 30.0), setup.camera, samples=2, noise=1.0).image
    cv2.imwrite(str(tmp_path / "side.png"), image)
    entry = f"{{image: side.png, camera: {CAMERA}/nut_top_down.yaml, mesh: {MESH}/hex_nut.stl}}"
    assert main(["plan", str(write_plan(tmp_path, entry)), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.splitlines()[1] == (
        f"  object_from_image.image: side.png shows the object in resting pose 1 (stable poses "
        f"{list(poses[1].members)[:6]}, height {1e3 * poses[1].height:.2f} mm), 90.0 deg away from the pose cage 'hex_nut-roll0' holds it in; "
        "expected the resting pose the cage was verified in"
    )
