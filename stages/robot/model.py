"""The robot as configured: where it stands, which arm, the head camera; a pinocchio model with forward kinematics.

Units are in the field names; every pose is in the robot's base frame unless it says ``world`` (the table frame of
the simulator: metres, z up, table at z = 0, garment centred at the origin).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import pinocchio as pin
from pydantic import BaseModel, ConfigDict, Field, model_validator
from scipy.spatial.transform import Rotation

from stages.rendering.camera import PinholeCamera

from .urdf import (
    ARM_JOINT_NAMES,
    ARMS,
    HEAD_CAMERA_FRAME,
    JOINT_NAMES,
    SIDES,
    TIP_FRAMES,
    GripperSpec,
    Mounting,
    build_urdf,
)  # fmt: skip

Vec3 = tuple[float, float, float]


def _transform(xyz, rotation: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = rotation, xyz
    return out


class ArmMount(BaseModel):
    """An arm's base in the robot base frame: position and roll/pitch/yaw (URDF convention, fixed axes x-y-z)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    xyz_m: Vec3
    rpy_deg: Vec3 = (0.0, 0.0, 0.0)

    def transform(self) -> np.ndarray:
        return _transform(self.xyz_m, Rotation.from_euler("xyz", self.rpy_deg, degrees=True).as_matrix())


class CameraIntrinsics(BaseModel):
    """Pinhole intrinsics at a reference image size; other sizes scale them (``PinholeCamera.resized``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    width_px: int = Field(gt=0)
    height_px: int = Field(gt=0)
    fx_px: float = Field(gt=0)
    fy_px: float = Field(gt=0)
    cx_px: float
    cy_px: float

    @classmethod
    def from_hfov(cls, width_px: int, height_px: int, hfov_deg: float) -> CameraIntrinsics:
        """Square pixels, centred principal point, the given horizontal field of view."""
        if not 0 < hfov_deg < 180:
            raise ValueError(f"hfov_deg={hfov_deg} must be in (0, 180)")
        f = 0.5 * width_px / math.tan(math.radians(hfov_deg) / 2)
        return cls(width_px=width_px, height_px=height_px, fx_px=f, fy_px=f, cx_px=width_px / 2, cy_px=height_px / 2)


# The default cell: the base frame sits on the table plane behind the garment area's near edge (world y = -0.6),
# the head camera on a mast above it; the two arms stand on pedestals left and right of the garment area, their
# bases level with the table, halfway along it (world y = 0.15).
_BASE_WORLD_M: Vec3 = (0.0, -0.6, 0.0)
_LEFT_ARM_WORLD_M: Vec3 = (-0.9, 0.15, 0.0)  # yawed 180 deg: a UR arm at zero pan reaches along its base's -x
_RIGHT_ARM_WORLD_M: Vec3 = (0.9, 0.15, 0.0)
_HEAD_EYE_WORLD_M: Vec3 = (0.0, -0.45, 1.0)  # = stages.rendering.head_camera()
_HEAD_TARGET_WORLD_M: Vec3 = (0.0, 0.05, 0.0)


def _in_base(world_xyz: Vec3) -> Vec3:
    return tuple(float(w - b) for w, b in zip(world_xyz, _BASE_WORLD_M))  # type: ignore[return-value]


class RobotConfig(BaseModel):
    """Which robot, where it stands and where its head camera looks. Defaults reproduce the renderer's head view."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    arm: Literal["ur5e", "ur10e"] = Field("ur10e", description="arm kind of the generated URDF (both arms)")
    urdf_path: Path | None = Field(
        None, description="load this URDF instead of generating one; it must have JOINT_NAMES and the tip frames"
    )
    base_xyz_m: Vec3 = Field(_BASE_WORLD_M, description="robot base origin in the world (table) frame")
    base_yaw_deg: float = Field(0.0, ge=-180, le=180, description="robot base heading about the world z axis")
    mounts: dict[Literal["left", "right"], ArmMount] = Field(
        default_factory=lambda: {
            "left": ArmMount(xyz_m=_in_base(_LEFT_ARM_WORLD_M), rpy_deg=(0.0, 0.0, 180.0)),
            "right": ArmMount(xyz_m=_in_base(_RIGHT_ARM_WORLD_M), rpy_deg=(0.0, 0.0, 0.0)),
        },
        description="each arm's base in the robot base frame",
    )
    head_camera_eye_m: Vec3 = Field(_in_base(_HEAD_EYE_WORLD_M), description="camera centre, base frame")
    head_camera_target_m: Vec3 = Field(_in_base(_HEAD_TARGET_WORLD_M), description="point it looks at, base frame")
    head_camera_intrinsics: CameraIntrinsics = Field(
        default_factory=lambda: CameraIntrinsics.from_hfov(480, 360, 65.0),
        description="intrinsics at their reference size (the renderer's default 480x360, 65 deg horizontal)",
    )
    tip_offset_m: float = Field(GripperSpec().tip_offset_m, gt=0.05, le=0.3, description="flange to jaw centre")

    @model_validator(mode="after")
    def _check(self) -> RobotConfig:
        if set(self.mounts) != set(SIDES):
            raise ValueError(f"mounts must name exactly {SIDES}, got {sorted(self.mounts)}")
        if np.linalg.norm(np.subtract(self.head_camera_target_m, self.head_camera_eye_m)) < 1e-6:
            raise ValueError("head_camera_target_m must differ from head_camera_eye_m")
        if self.urdf_path is not None and not self.urdf_path.is_file():
            raise ValueError(f"urdf_path {self.urdf_path} is not a file")
        GripperSpec(tip_offset_m=self.tip_offset_m)  # raises when the tip is not between the fingers
        return self

    def base_in_world(self) -> np.ndarray:
        return _transform(self.base_xyz_m, Rotation.from_euler("z", self.base_yaw_deg, degrees=True).as_matrix())

    def head_camera_in_base(self) -> np.ndarray:
        """Camera-to-base transform, OpenCV axes (the renderer's ``look_at`` construction, world z up)."""
        intr = self.head_camera_intrinsics
        hfov_deg = math.degrees(2 * math.atan(0.5 * intr.width_px / intr.fx_px))
        eye, target = self.head_camera_eye_m, self.head_camera_target_m
        return PinholeCamera.look_at(eye, target, intr.width_px, intr.height_px, hfov_deg).cam_to_world

    def mounting(self) -> Mounting:
        return Mounting(
            base_in_world=self.base_in_world(),
            arm_in_base={side: self.mounts[side].transform() for side in SIDES},
            head_camera_in_base=self.head_camera_in_base(),
        )

    def urdf_xml(self) -> str:
        if self.urdf_path is not None:
            return self.urdf_path.read_text()
        return build_urdf(ARMS[self.arm], GripperSpec(tip_offset_m=self.tip_offset_m), self.mounting())


@dataclass(frozen=True)
class TipPose:
    position_m: np.ndarray  # (3,) world
    rotation: np.ndarray  # (3, 3) tip frame axes in world columns; column 2 is the approach axis


class RobotModel:
    """The pinocchio model of a ``RobotConfig`` and the index maps between its ``q`` and ``JOINT_NAMES``."""

    def __init__(self, config: RobotConfig | None = None):
        self.config = config = config or RobotConfig()
        self.urdf = config.urdf_xml()
        self.model = pin.buildModelFromXML(self.urdf)
        self.data = self.model.createData()
        missing = [n for n in JOINT_NAMES if not self.model.existJointName(n)]
        frames = list(TIP_FRAMES.values()) + [HEAD_CAMERA_FRAME]
        missing += [f for f in frames if not self.model.existFrame(f)]
        if missing:
            raise ValueError(f"URDF lacks {missing}")
        if self.model.nq != len(JOINT_NAMES):
            raise ValueError(f"URDF has {self.model.nq} joint coordinates, expected {len(JOINT_NAMES)}")
        self.q_index = np.array([self.model.joints[self.model.getJointId(n)].idx_q for n in JOINT_NAMES])
        """``pinocchio_q[q_index] == joint_angles`` (in JOINT_NAMES order)."""
        self.lower = self.model.lowerPositionLimit[self.q_index].copy()
        self.upper = self.model.upperPositionLimit[self.q_index].copy()
        self.tip_frame_id = {side: self.model.getFrameId(TIP_FRAMES[side]) for side in SIDES}
        self.arm_slice = {side: slice(6 * i, 6 * i + 6) for i, side in enumerate(SIDES)}
        """Where each arm's joints sit in a ``JOINT_NAMES``-ordered vector."""
        self.finger_travel_m = float(self.upper[len(ARM_JOINT_NAMES) :].min())  # the fingers follow the arms

    def to_pinocchio(self, joint_angles: np.ndarray) -> np.ndarray:
        q = np.zeros(self.model.nq)
        q[self.q_index] = np.asarray(joint_angles, dtype=np.float64)
        return q

    def joint_angles(self, arm_q: np.ndarray, left_closed: bool, right_closed: bool) -> np.ndarray:
        """The recorded vector in ``JOINT_NAMES`` order from both arms' 12 angles and the grip states."""
        arm_q = np.asarray(arm_q, dtype=np.float64)
        if arm_q.shape != (12,):
            raise ValueError(f"arm_q must hold 12 angles (left then right arm), got shape {arm_q.shape}")
        fingers = [self.finger_positions_m(c) for c in (left_closed, right_closed)]
        return np.concatenate([arm_q, *fingers])

    def finger_positions_m(self, closed: bool) -> np.ndarray:
        """Both finger joints of one gripper: 0 closed, full travel open."""
        return np.full(2, 0.0 if closed else self.finger_travel_m)

    def finger_opening_m(self, closed: bool) -> float:
        """Distance between the jaws."""
        return float(self.finger_positions_m(closed).sum())

    def fk(self, joint_angles: np.ndarray) -> dict[str, TipPose]:
        """World poses of both tips for a ``JOINT_NAMES``-ordered vector (16 values; 12 arm angles also accepted)."""
        joint_angles = np.asarray(joint_angles, dtype=np.float64)
        if joint_angles.shape == (12,):
            joint_angles = np.concatenate([joint_angles, np.zeros(4)])
        if joint_angles.shape != (len(JOINT_NAMES),):
            raise ValueError(f"joint_angles must have {len(JOINT_NAMES)} (or 12) entries, got {joint_angles.shape}")
        pin.framesForwardKinematics(self.model, self.data, self.to_pinocchio(joint_angles))
        out = {}
        for side in SIDES:
            placement = self.data.oMf[self.tip_frame_id[side]]
            out[side] = TipPose(placement.translation.copy(), placement.rotation.copy())
        return out

    def head_camera(self, width_px: int = 480, height_px: int = 360) -> PinholeCamera:
        """The head camera as the renderer's ``PinholeCamera`` at this image size (intrinsics scaled)."""
        pin.framesForwardKinematics(self.model, self.data, pin.neutral(self.model))
        pose = self.data.oMf[self.model.getFrameId(HEAD_CAMERA_FRAME)].homogeneous.copy()
        intr = self.config.head_camera_intrinsics
        cam = PinholeCamera(intr.width_px, intr.height_px, intr.fx_px, intr.fy_px, intr.cx_px, intr.cy_px, pose)
        return cam.resized(width_px, height_px)
