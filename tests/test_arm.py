"""Arm planner: kinematics against known answers, IK, approach paths, squeezes, outside URDFs."""

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import REPO

from cageplan.arm.approach import RobotWorld, densify, plan_joint_path
from cageplan.arm.ik import IKTarget, dls_ik, planar_3r_fk, planar_3r_ik
from cageplan.arm.robot import load_robot
from cageplan.cli import main
from cageplan.errors import PlanningFailure
from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix
from cageplan.scene import Body

LENGTHS = (0.2, 0.18, 0.1)


def test_planar_3r_ik_gives_both_elbows_that_reach_the_target():
    rng = np.random.default_rng(0)
    for _ in range(50):
        q = rng.uniform(-np.pi, np.pi, 3)
        x, y, phi = planar_3r_fk(LENGTHS, q)
        down, up = planar_3r_ik(LENGTHS, x, y, phi)
        assert down[1] * up[1] <= 0  # opposite elbows
        for solution in (down, up):
            fx, fy, fphi = planar_3r_fk(LENGTHS, solution)
            assert (fx, fy) == pytest.approx((x, y), abs=1e-12)
            assert np.cos(fphi - phi) == pytest.approx(1.0)
        assert any(np.allclose(np.cos(s - q), 1.0) for s in (down, up))  # one of them is the original


def test_planar_3r_target_out_of_reach_is_a_clear_error():
    with pytest.raises(PlanningFailure) as error:
        planar_3r_ik(LENGTHS, 0.6, 0.0, 0.0)
    assert str(error.value) == (
        "planar 3R target (0.6, 0, phi 0 deg) is out of reach: wrist at distance 0.5, reachable 0.02..0.38"
    )


@pytest.fixture(scope="module")
def arm7():
    return load_robot(REPO / "robots" / "arm7_gripper.urdf")


def test_jacobian_matches_finite_differences(arm7):
    rng = np.random.default_rng(1)
    lower, upper = arm7.limits()
    q = rng.uniform(lower, upper) * 0.7
    jac = arm7.jacobian(q, "palm", [0.0, 0.01, 0.02])
    eps = 1e-6
    for i in range(arm7.dof):
        dq = np.zeros(arm7.dof)
        dq[i] = eps
        plus, minus = arm7.forward(q + dq)["palm"], arm7.forward(q - dq)["palm"]
        point = lambda pose: pose[:3, :3] @ [0.0, 0.01, 0.02] + pose[:3, 3]  # noqa: E731
        assert jac[:3, i] == pytest.approx((point(plus) - point(minus)) / (2 * eps), abs=1e-7)
        dr = (plus[:3, :3] - minus[:3, :3]) / (2 * eps) @ arm7.forward(q)["palm"][:3, :3].T
        assert jac[3:, i] == pytest.approx([dr[2, 1], dr[0, 2], dr[1, 0]], abs=1e-7)


def test_dls_ik_converges_on_random_reachable_targets_of_the_7dof_arm(arm7):
    rng = np.random.default_rng(2)
    lower, upper = arm7.limits()
    for _ in range(15):
        target = arm7.forward(rng.uniform(lower, upper) * 0.8)["palm"]
        result = dls_ik(arm7, [IKTarget("palm", target)], np.zeros(arm7.dof))
        assert result.converged, (result.position_residual, result.rotation_residual)
        reached = arm7.forward(result.q)["palm"]
        assert reached[:3, 3] == pytest.approx(target[:3, 3], abs=1e-5)
        assert np.all(result.q >= lower - 1e-12) and np.all(result.q <= upper + 1e-12)


def wall():
    return Body("wall", Shape.primitive("box", extents=[0.05, 0.6, 0.6]), pose_matrix([0.45, 0.0, 0.5]))


def test_approach_path_goes_around_an_obstacle_and_passes_the_dense_recheck(arm7):
    world = RobotWorld(arm7, [wall()])
    start = np.array([1.2, 0.9, 0, 0.5, 0, 0.3, 0, 0.03, 0.03])
    goal = np.array([-1.2, 0.9, 0, 0.5, 0, 0.3, 0, 0.03, 0.03])
    assert world.is_valid(start) and world.is_valid(goal)
    assert not all(world.is_valid(q) for q in densify(np.array([start, goal])))  # the straight line hits the wall
    path = plan_joint_path(world, start, goal, time_limit=5.0)
    assert path.waypoints[0] == pytest.approx(start) and path.waypoints[-1] == pytest.approx(goal)
    dense = densify(path.waypoints)
    assert np.abs(np.diff(dense, axis=0)).max() <= 0.005 + 1e-12
    assert all(world.is_valid(q) for q in dense)


def test_colliding_goal_is_reported_with_the_pairs(arm7):
    world = RobotWorld(arm7, [wall()])
    inside = np.array([0.0, 1.3, 0, 0.3, 0, 0.0, 0, 0.03, 0.03])
    with pytest.raises(PlanningFailure) as error:
        plan_joint_path(world, np.array([1.2, 0.9, 0, 0.5, 0, 0.3, 0, 0.03, 0.03]), inside, time_limit=1.0)
    assert str(error.value).startswith("approach goal configuration is in collision: ")
    assert "-wall" in str(error.value)


@pytest.fixture(scope="module")
def scissors_plan(tmp_path_factory):
    out = tmp_path_factory.mktemp("plan_scissors")
    assert main(["plan", str(REPO / "examples" / "plan_scissors.yaml"), "--out", str(out)]) == 0
    return out


def achieved(plan_dir, robot, links, phase):
    """Fingertip positions along one phase of a written trajectory, from forward kinematics: (n, 2, 3)."""
    summary = json.loads((plan_dir / "plan_summary.json").read_text())
    entry = next(p for p in summary["phases"] if p["phase"] == phase)
    positions = np.array(json.loads((plan_dir / "trajectory.json").read_text())["positions"])
    span = positions[entry["first_waypoint"] : entry["first_waypoint"] + entry["waypoints"]]
    return np.array([[robot.forward(q)[link][:3, 3] for link in links] for q in span])


def test_scissors_plan_inserts_then_closes_monotonically_within_the_cage(scissors_plan):
    summary = json.loads((scissors_plan / "plan_summary.json").read_text())
    assert [p["phase"] for p in summary["phases"]] == ["approach", "insertion", "squeeze"]
    # what the arm achieves, not what was commanded: the fingertips' spread from forward kinematics
    robot = load_robot(REPO / "robots" / "arm7_gripper.urdf", base=pose_matrix([-0.45, 0.0, 0.002]))
    tips = achieved(scissors_plan, robot, ("fingertip_left", "fingertip_right"), "squeeze")
    spread = np.linalg.norm(tips[:, 0, :2] - tips[:, 1, :2], axis=1)
    assert np.all(np.diff(spread) < 0)
    assert spread[-1] < spread[0] - 0.005  # it closed by more than 5 mm
    # the fingertips stay at the caged height through the squeeze (the table top is at z = 0)
    heights = tips[:, :, 2].max(axis=1)
    assert np.all(heights <= summary["cage"]["caged_max"] + 1e-6)
    header = (scissors_plan / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header[:2] == ["time_s", "joint1"] and len(header) == 10
    times = np.array(json.loads((scissors_plan / "trajectory.json").read_text())["time_s"])
    assert np.all(np.diff(times) >= 0) and times[-1] == pytest.approx(summary["duration_s"])


def test_scissors_squeeze_stops_at_first_contact(scissors_plan, arm7):
    from cageplan.config import load_config

    trajectory = np.array(json.loads((scissors_plan / "trajectory.json").read_text())["positions"])
    cage = {c.name: c for c in load_config(REPO / "examples" / "scissors.yaml").cages}["parametric-open-2-fingers"]
    robot = load_robot(REPO / "robots" / "arm7_gripper.urdf", base=pose_matrix([-0.45, 0.0, 0.002]))
    world = RobotWorld(robot, [cage.family.object] + list(cage.family.environment))
    distance = lambda q: min(world.distance(q, f, cage.family.object.name) for f in ("finger_left", "finger_right"))  # noqa: E731
    assert distance(trajectory[-1]) <= 1e-4  # touching at the end ...
    assert distance(trajectory[-2]) > 1e-4  # ... and not one step before
    assert all(not world.colliding(q) for q in trajectory[:-1])  # contact is allowed only at the end


def test_whole_arm_squeeze_follows_the_pair_down_to_contact(tmp_path):
    assert main(["plan", str(REPO / "examples" / "plan_whole_arm.yaml"), "--out", str(tmp_path)]) == 0
    robot = load_robot(REPO / "robots" / "planar_two_arm.urdf")
    for name in ("box-vv-cups", "tetrahedron-vf-cup-plate"):
        summary = json.loads((tmp_path / name / "plan_summary.json").read_text())
        # achieved, from forward kinematics: both effector mounts move along the pair's normal, so the change of the
        # vector between them has the length by which the contact separation closed
        mounts = achieved(tmp_path / name, robot, ("right_effector", "left_effector"), "squeeze")
        between = mounts[:, 0] - mounts[:, 1]
        closing = np.linalg.norm(between - between[0], axis=1)
        # never opens (the waypoints alternate between the arms, so every other step holds)
        assert np.all(np.diff(closing) >= -1e-12) and np.all(np.diff(closing)[::2] > 0)
        closed = summary["cage"]["s_pre"] - summary["phases"][-1]["contact"]["separation"]
        if name == "box-vv-cups":  # cups on two vertices: the mounts do not turn, so they close exactly as the pair
            assert closing[-1] == pytest.approx(closed, abs=1e-4)
        else:  # the plate's mount turns with the face it follows: it closes by a little less than the pair's contacts
            assert 0.9 * closed < closing[-1] <= closed
        assert summary["cage"]["s_pre"] <= summary["cage"]["caged_max"]


def test_no_ik_exits_with_code_2_and_the_reason(tmp_path, capsys):
    plan = (REPO / "examples" / "plan_scissors.yaml").read_text().replace("[-0.45, 0.0, 0.002]", "[-3.0, 0.0, 0.002]")
    plan = plan.replace("config: scissors.yaml", f"config: {REPO / 'examples' / 'scissors.yaml'}")
    plan = plan.replace("../robots/", f"{REPO / 'robots'}/").replace("../results/", f"{REPO / 'results'}/")
    path = tmp_path / "far.yaml"
    path.write_text(plan)
    assert main(["plan", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: no plan: no IK for the approach pose above the object: residual ")


def test_a_urdf_from_outside_the_project_loads_and_plans():
    rtbdata = pytest.importorskip("rtbdata")
    urdf = (
        Path(rtbdata.__file__).parent
        / "xacro"
        / "kuka_description"
        / "kuka_lbr_iiwa"
        / "urdf"
        / "lbr_iiwa_14_r820.urdf"
    )
    robot = load_robot(urdf)
    assert robot.dof == 7 and robot.actuated[0] == "joint_a1"
    assert all(shape.kind == "mesh" for shapes in robot.collisions.values() for shape, _ in shapes)  # its own meshes
    lower, upper = robot.limits()
    rng = np.random.default_rng(4)
    target = robot.forward(rng.uniform(lower, upper) * 0.5)["tool0"]
    result = dls_ik(robot, [IKTarget("tool0", target)], np.zeros(7))
    assert result.converged
    obstacle = Body("box", Shape.primitive("box", extents=[0.1, 0.1, 0.1]), pose_matrix([0.6, 0.6, 0.1]))
    world = RobotWorld(robot, [obstacle])
    path = plan_joint_path(world, np.zeros(7), result.q, time_limit=5.0)
    assert all(world.is_valid(q) for q in densify(path.waypoints))


def test_four_pin_plan_closes_the_binary_gripper_within_the_cage(tmp_path):
    assert main(["plan", str(REPO / "examples" / "plan_four_pin.yaml"), "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "plan_summary.json").read_text())
    # achieved, from forward kinematics: the opening a is the distance between pins 1 and 3
    robot = load_robot(REPO / "robots" / "industrial6_fourpin.urdf", base=pose_matrix([-0.35, 0.0, 0.002]))
    opening = lambda pins: np.linalg.norm(pins[:, 0, :2] - pins[:, 1, :2], axis=1)  # noqa: E731
    pre_shape = opening(achieved(tmp_path, robot, ("pin1", "pin3"), "approach"))[-1]
    openings = opening(achieved(tmp_path, robot, ("pin1", "pin3"), "squeeze"))
    assert pre_shape == pytest.approx(summary["cage"]["s_pre"], abs=1e-6) and pre_shape <= summary["cage"]["caged_max"]
    assert np.all(np.diff(np.concatenate([[pre_shape], openings])) < 0)
    contact = summary["phases"][-1]["contact"]
    assert contact["opening"] == pytest.approx(openings[-1], abs=1e-6) and set(contact["links"]) <= {
        "pin1",
        "pin2",
        "pin3",
        "pin4",
    }
    # the nut is 16.6 mm across its narrowest width: the pins (3 mm radius) stop at an opening a bit above 16.6 + 6 mm
    assert 0.0226 <= contact["opening"] <= 0.0315


CUSTOM = """
units: m
planner: {time_limit: 0.3, trials: 1, seed: 2}
objects:
  ball: {primitive: {type: sphere, radius: 0.015}}
cages:
  - name: two-balls
    object: ball
    object_pose: {position: [0.30, 0.0, 0.52]}
    effectors:
      - {name: left, primitive: {type: sphere, radius: 0.035}, pose: {position: [0.30, 0.05, 0.52]}, direction: [0, 1, 0]}
      - {name: right, primitive: {type: sphere, radius: 0.035}, pose: {position: [0.30, -0.05, 0.52]}, direction: [0, -1, 0]}
    separation: {values: [0.0, 0.02]}
"""


def test_custom_cage_plan_tracks_the_effectors_down_to_first_contact(tmp_path):
    (tmp_path / "cages.yaml").write_text(CUSTOM)
    (tmp_path / "summary.json").write_text(json.dumps({"cages": [{"cage": "two-balls", "caged_max": 0.02}]}))
    (tmp_path / "plan.yaml").write_text(
        f"robot: {REPO / 'robots' / 'planar_two_arm.urdf'}\n"
        "cage: {config: cages.yaml, name: two-balls, summary: summary.json}\n"
        "margin: 0.001\nsqueeze_steps: 20\n"
        "initial: [0, 0, 0, 1.5, 0, 0, -1.5, 0, 0]\n"
        "effector_links: [left_effector, right_effector]\n"
    )
    assert main(["plan", str(tmp_path / "plan.yaml"), "--out", str(tmp_path / "out")]) == 0
    summary = json.loads((tmp_path / "out" / "plan_summary.json").read_text())
    values = summary["squeeze_separation"]["values"]
    assert values[0] == pytest.approx(0.019) and np.all(np.diff(values) < 0)
    assert values[-1] == pytest.approx(0.0, abs=0.019 / 80 + 1e-12)  # the balls touch the object at s = 0
    robot = load_robot(REPO / "robots" / "planar_two_arm.urdf")
    final = np.array(json.loads((tmp_path / "out" / "trajectory.json").read_text())["positions"][-1])
    poses = robot.forward(final)
    assert poses["left_effector"][:3, 3] == pytest.approx([0.30, 0.05 + values[-1], 0.52], abs=1e-4)


def test_missing_summary_verifies_the_cage_inline(tmp_path):
    from cageplan.arm.plan import _caged_max
    from cageplan.config import load_config

    (tmp_path / "cages.yaml").write_text(CUSTOM)
    config = load_config(tmp_path / "cages.yaml")
    # _caged_max reads only these two of the plan's settings
    settings = SimpleNamespace(summary=tmp_path / "missing.json", cage_config=tmp_path / "cages.yaml")
    with pytest.raises(PlanningFailure) as error:  # two balls never cage a sphere: verified inline, and refused
        _caged_max(settings, config.cages[0], config)
    assert (
        str(error.value) == "cage 'two-balls' has no caged_max in an inline verification: it was not verified as caged"
    )
