"""The bimanual robot: URDF contract, forward kinematics, IK (reach, accuracy, limits, warm start), head camera."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from pydantic import ValidationError

from stages.rendering import head_camera
from stages.robot.ik import DOWN, BimanualIK, garment_area_grid, reachability, scripted_trajectory
from stages.robot.model import ArmMount, RobotConfig, RobotModel
from stages.robot.urdf import ARMS, JOINT_NAMES

EXPECTED_JOINT_NAMES = [
    f"{side}_{j}_joint" for side in ("left", "right")
    for j in ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
] + ["left_finger_1_joint", "left_finger_2_joint", "right_finger_1_joint", "right_finger_2_joint"]  # fmt: skip


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return RobotModel()


@pytest.fixture(scope="module")
def ik(robot) -> BimanualIK:
    return BimanualIK(robot)


def _arm_limits(robot: RobotModel, side: str) -> tuple[np.ndarray, np.ndarray]:
    sl = robot.arm_slice[side]
    return robot.lower[sl], robot.upper[sl]


def _dh_tip(config: RobotConfig, side: str, q6: np.ndarray) -> np.ndarray:
    """World tip pose by multiplying the DH table directly (independent of the URDF and pinocchio)."""
    arm = ARMS[config.arm]
    T = config.base_in_world() @ config.mounts[side].transform()
    for theta, d, a, alpha in zip(q6, arm.d_m, arm.a_m, arm.alpha_rad):
        ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
        T = T @ np.array(
            [[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]]
        )
    tip = np.eye(4)
    tip[2, 3] = config.tip_offset_m
    return T @ tip


def test_urdf_parses_with_the_documented_joint_order(robot):
    assert list(JOINT_NAMES) == EXPECTED_JOINT_NAMES
    root = ET.fromstring(robot.urdf)
    movable = {j.get("name"): j for j in root.iter("joint") if j.get("type") != "fixed"}
    assert set(movable) == set(JOINT_NAMES)
    assert [movable[n].get("type") for n in JOINT_NAMES] == ["revolute"] * 12 + ["prismatic"] * 4
    assert robot.model.nq == 16
    for i, name in enumerate(JOINT_NAMES):  # q_index maps JOINT_NAMES order onto pinocchio's q
        assert robot.model.joints[robot.model.getJointId(name)].idx_q == robot.q_index[i]
    # realistic limits: UR joints +-360 deg, elbow +-180 deg, fingers 0..42.5 mm each
    for side in ("left", "right"):
        lo, hi = _arm_limits(robot, side)
        np.testing.assert_allclose(hi, [2 * np.pi, 2 * np.pi, np.pi, 2 * np.pi, 2 * np.pi, 2 * np.pi])
        np.testing.assert_allclose(lo, -hi)
    np.testing.assert_allclose(robot.lower[12:], 0.0)
    np.testing.assert_allclose(robot.upper[12:], 0.0425)


def test_zero_pose_matches_the_published_ur10e_geometry():
    """UR10e at all-zero angles: flange at (a2 + a3, -(d4 + d6), d1 - d5) in the arm base frame, tool along -y."""
    config = RobotConfig(
        base_xyz_m=(0, 0, 0), mounts={"left": ArmMount(xyz_m=(0, 0, 0)), "right": ArmMount(xyz_m=(2, 0, 0))}
    )
    tip = RobotModel(config).fk(np.zeros(16))["left"]
    np.testing.assert_allclose(tip.rotation[:, 2], [0, -1, 0], atol=1e-12)
    np.testing.assert_allclose(tip.position_m, [-1.18425, -0.2907 - config.tip_offset_m, 0.06085], atol=1e-9)


def test_fk_matches_the_dh_chain(robot):
    rng = np.random.default_rng(0)
    for _ in range(20):
        q = rng.uniform(robot.lower, robot.upper)
        tips = robot.fk(q)
        for side in ("left", "right"):
            expected = _dh_tip(robot.config, side, q[robot.arm_slice[side]])
            np.testing.assert_allclose(tips[side].position_m, expected[:3, 3], atol=1e-9)
            np.testing.assert_allclose(tips[side].rotation, expected[:3, :3], atol=1e-9)


def test_fingers_open_and_close(robot):
    assert robot.finger_opening_m(closed=False) == pytest.approx(0.085)
    assert robot.finger_opening_m(closed=True) == 0.0
    angles = robot.joint_angles(np.arange(12.0), left_closed=True, right_closed=False)
    np.testing.assert_array_equal(angles, np.r_[np.arange(12.0), 0, 0, 0.0425, 0.0425])
    with pytest.raises(ValueError):
        robot.joint_angles(np.zeros(6), True, True)


def test_ik_round_trip_on_random_targets(ik, robot):
    rng = np.random.default_rng(1)
    lo, hi = np.array([-0.65, -0.45, 0.005]), np.array([0.65, 0.75, 0.40])
    for _ in range(30):
        left, right = rng.uniform(lo, hi), rng.uniform(lo, hi)
        left[0], right[0] = -abs(left[0]), abs(right[0])  # each arm on its side of the table
        res = ik.solve(left, right)
        assert res.ok, (left, right, res)
        tips = robot.fk(res.arm_q)
        for side, target in (("left", left), ("right", right)):
            assert np.linalg.norm(tips[side].position_m - target) < 1e-3
            axis_deg = np.degrees(np.arccos(np.clip(tips[side].rotation[:, 2] @ DOWN, -1, 1)))
            assert axis_deg < 1.0
            assert res.position_residual_m[side] == pytest.approx(
                np.linalg.norm(tips[side].position_m - target), abs=1e-9
            )
            assert res.orientation_residual_deg[side] == pytest.approx(axis_deg, abs=1e-6)


def test_the_centre_strip_is_reached_by_both_arms(ik):
    for target in ([0.15, 0.75, 0.005], [-0.15, -0.45, 0.4], [0.0, 0.15, 0.2]):
        res = ik.solve(target, target)
        assert res.ok, (target, res)


def test_warm_start_takes_fewer_iterations_than_cold(ik):
    path = scripted_trajectory()
    prev, warm, cold = ik.solve(*path[0]), 0, 0
    for left, right in path[1:]:
        prev = ik.solve(left, right, q_init=prev)
        assert prev.ok
        warm += sum(prev.iterations.values())
        cold += sum(ik.solve(left, right).iterations.values())
    assert warm < 0.8 * cold, (warm, cold)
    assert warm / (len(path) - 1) <= 6  # a few LM steps per bimanual solve


def test_warm_started_trajectory_is_smooth(ik):
    """Consecutive solutions stay on one branch: joint steps stay small when the tip moves 2.5 cm."""
    path = scripted_trajectory()
    prev = ik.solve(*path[0])
    for left, right in path[1:]:
        res = ik.solve(left, right, q_init=prev)
        assert np.abs(res.arm_q - prev.arm_q).max() < 0.3
        prev = res


def test_unreachable_target_is_reported_not_clipped(ik, robot):
    res = ik.solve([-0.3, 0.2, 0.1], [3.0, 0.0, 0.2])
    assert res.success == {"left": True, "right": False}
    assert not res.ok
    assert res.position_residual_m["right"] > 0.5
    tip = robot.fk(res.arm_q)["right"].position_m
    assert res.position_residual_m["right"] == pytest.approx(np.linalg.norm(tip - [3.0, 0.0, 0.2]), abs=1e-9)
    lo, hi = _arm_limits(robot, "right")
    assert np.all(res.q["right"] >= lo) and np.all(res.q["right"] <= hi)
    above = ik.solve([-0.3, 0.2, 2.5], [0.3, 0.2, 0.1])  # 2.3 m over the shoulder: past the 1.2 m reach
    assert not above.success["left"] and above.success["right"]
    assert above.position_residual_m["left"] > 0.5


def test_joint_limits_are_always_respected(ik, robot):
    rng = np.random.default_rng(2)
    for _ in range(15):
        left, right = rng.uniform([-3, -3, -1], [3, 3, 2], size=(2, 3))
        q_init = rng.uniform(-10, 10, size=12)  # even a start outside the limits is projected
        res = ik.solve(left, right, q_init=q_init)
        assert np.all(res.arm_q >= robot.lower[:12]) and np.all(res.arm_q <= robot.upper[:12])


def test_narrowed_joint_limits_bind(tmp_path):
    """A URDF whose elbow may only bend 0.5..1.0 rad: solutions obey it, and a target needing more fails."""
    urdf = RobotModel().urdf
    narrowed = []
    for line in urdf.splitlines():
        if "_elbow_joint" in line and "<limit" in line:
            line = line.replace(f'lower="{-np.pi:.12g}" upper="{np.pi:.12g}"', 'lower="0.5" upper="1.0"')
            assert 'lower="0.5"' in line
        narrowed.append(line)
    path = tmp_path / "narrow.urdf"
    path.write_text("\n".join(narrowed))
    robot = RobotModel(RobotConfig(urdf_path=path))
    ik = BimanualIK(robot)
    near = ik.solve([-0.6, 0.15, 0.005], [0.6, 0.15, 0.005])  # close to the bases: needs a sharp elbow
    for side in ("left", "right"):
        elbow = near.q[side][2]
        assert 0.5 <= elbow <= 1.0
        assert not near.success[side]


def test_urdf_file_round_trip(tmp_path, robot):
    path = tmp_path / "robot.urdf"
    path.write_text(robot.urdf)
    loaded = RobotModel(RobotConfig(urdf_path=path))
    q = np.random.default_rng(3).uniform(robot.lower, robot.upper)
    for side in ("left", "right"):
        np.testing.assert_allclose(loaded.fk(q)[side].position_m, robot.fk(q)[side].position_m, atol=1e-12)


def test_ik_is_deterministic():
    a, b = BimanualIK(), BimanualIK()
    targets = [
        ([-0.4, 0.5, 0.02], [0.3, -0.2, 0.3]),
        ([-0.1, 0.0, 0.2], [0.5, 0.7, 0.005]),
        ([3, 0, 0], [0.1, 0.1, 0.1]),
    ]
    prev_a = prev_b = None
    for left, right in targets:
        ra, rb = a.solve(left, right, q_init=prev_a), b.solve(left, right, q_init=prev_b)
        np.testing.assert_array_equal(ra.arm_q, rb.arm_q)
        assert ra.iterations == rb.iterations and ra.position_residual_m == rb.position_residual_m
        prev_a, prev_b = ra, rb


def test_head_camera_is_the_renderers(robot):
    for size in ((480, 360), (960, 720), (240, 180)):
        ours, theirs = robot.head_camera(*size), head_camera(*size)
        np.testing.assert_allclose(ours.cam_to_world, theirs.cam_to_world, atol=1e-12)
        np.testing.assert_allclose(ours.intrinsics, theirs.intrinsics, atol=1e-9)
        assert (ours.width_px, ours.height_px) == size
    # the camera rides on the base: turning the robot turns the view
    turned = RobotModel(RobotConfig(base_yaw_deg=90.0)).head_camera()
    eye = turned.cam_to_world[:3, 3]
    np.testing.assert_allclose(eye, [-0.15, -0.6, 1.0], atol=1e-12)


def test_intrinsics_scale_with_image_size(robot):
    half = robot.head_camera(240, 180)
    full = robot.head_camera(480, 360)
    np.testing.assert_allclose(half.intrinsics[:2], full.intrinsics[:2] / 2)


def test_config_is_validated(tmp_path):
    with pytest.raises(ValidationError):
        RobotConfig(mounts={"left": ArmMount(xyz_m=(0, 0, 0))})
    with pytest.raises(ValidationError):
        RobotConfig(urdf_path=tmp_path / "missing.urdf")
    with pytest.raises(ValidationError):
        RobotConfig(head_camera_eye_m=(0, 0, 1), head_camera_target_m=(0, 0, 1))
    with pytest.raises(ValidationError):
        RobotConfig(arm="ur3")
    with pytest.raises(ValueError):
        BimanualIK().solve([0, 0], [0, 0, 0])
    with pytest.raises(ValueError):
        BimanualIK().solve([0, 0, 0], [0, 0, 0], q_init=np.zeros(5))


def test_the_garment_area_is_covered():
    grid = garment_area_grid(0.2)
    assert grid.min(axis=0) == pytest.approx([-0.65, -0.45, 0.005]) and grid.max(axis=0) == pytest.approx(
        [0.65, 0.75, 0.4]
    )
    reach = reachability(BimanualIK(), step_m=0.2)
    assert reach["required"] == 1.0 and reach["unreached"] == []
    # a smaller arm in the same mounts does not cover it, and the measure says so
    small = reachability(BimanualIK(RobotConfig(arm="ur5e")), step_m=0.2)
    assert small["required"] < 0.9 and len(small["unreached"]) > 0
