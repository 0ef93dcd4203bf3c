"""The robot's URDF, written here from published arm dimensions: two 6-DoF arms with parallel-jaw grippers.

Arms follow the standard Denavit-Hartenberg parameters Universal Robots publishes for the UR5e and UR10e
(``d``, ``a``, ``alpha``; joint ``i`` rotates about the z axis of frame ``i - 1``), with the joint limits of their
ROS descriptions (every joint +-360 deg except the elbow, +-180 deg) and the published speed and torque limits.
The gripper is our own: an 85 mm stroke parallel jaw whose two fingers slide along the tip frame's y axis.

Frames every consumer relies on (names are the contract, see ``JOINT_NAMES``):

- ``world``: the simulator's table frame (z up, table at z = 0); ``base_link`` is the robot's base in it.
- ``{side}_tip``: the jaw centre, the point the simulator moves; its z axis is the approach direction (out of
  the fingers), its y axis the closing direction of the jaws.
- ``head_camera_optical_frame``: the head camera, OpenCV axes (x right, y down, z forward).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import numpy as np
from scipy.spatial.transform import Rotation

SIDES = ("left", "right")
ARM_JOINT_SUFFIXES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
ARM_JOINTS = {side: tuple(f"{side}_{s}_joint" for s in ARM_JOINT_SUFFIXES) for side in SIDES}
FINGER_JOINTS = {side: (f"{side}_finger_1_joint", f"{side}_finger_2_joint") for side in SIDES}
ARM_JOINT_NAMES = ARM_JOINTS["left"] + ARM_JOINTS["right"]
FINGER_JOINT_NAMES = FINGER_JOINTS["left"] + FINGER_JOINTS["right"]
JOINT_NAMES = ARM_JOINT_NAMES + FINGER_JOINT_NAMES
"""The recorded ``joint_angles`` order: left arm base to wrist, right arm base to wrist, then the fingers
(left 1, left 2, right 1, right 2). Arm joints in radians, finger joints in metres (each finger's travel from
the closed position)."""
TIP_FRAMES = {side: f"{side}_tip" for side in SIDES}
HEAD_CAMERA_FRAME = "head_camera_optical_frame"


@dataclass(frozen=True)
class ArmSpec:
    """A 6-DoF arm of the UR kind: standard DH parameters (metres, radians) and joint limits."""

    name: str
    d_m: tuple[float, ...]
    a_m: tuple[float, ...]
    alpha_rad: tuple[float, ...]
    lower_rad: tuple[float, ...]
    upper_rad: tuple[float, ...]
    velocity_rad_s: tuple[float, ...]
    effort_nm: tuple[float, ...]
    link_radius_m: float  # visual only

    def __post_init__(self) -> None:
        fields = (self.d_m, self.a_m, self.alpha_rad, self.lower_rad, self.upper_rad, self.velocity_rad_s)
        if any(len(f) != 6 for f in fields + (self.effort_nm,)):
            raise ValueError(f"arm {self.name}: every DH and limit table needs 6 entries")
        if any(lo >= hi for lo, hi in zip(self.lower_rad, self.upper_rad)):
            raise ValueError(f"arm {self.name}: a lower joint limit is not below its upper limit")

    @property
    def reach_m(self) -> float:
        """Shoulder to wrist, arm stretched (the two long links)."""
        return abs(self.a_m[1]) + abs(self.a_m[2])


_TWO_PI, _PI, _HALF_PI = 2 * math.pi, math.pi, math.pi / 2
_UR_LIMITS = {
    "lower_rad": (-_TWO_PI, -_TWO_PI, -_PI, -_TWO_PI, -_TWO_PI, -_TWO_PI),
    "upper_rad": (_TWO_PI, _TWO_PI, _PI, _TWO_PI, _TWO_PI, _TWO_PI),
    "alpha_rad": (_HALF_PI, 0.0, 0.0, _HALF_PI, -_HALF_PI, 0.0),
}

ARMS: dict[str, ArmSpec] = {
    "ur5e": ArmSpec(
        "ur5e", d_m=(0.1625, 0, 0, 0.1333, 0.0997, 0.0996), a_m=(0, -0.425, -0.3922, 0, 0, 0),
        velocity_rad_s=(math.radians(180),) * 6, effort_nm=(150, 150, 150, 28, 28, 28), link_radius_m=0.045,
        **_UR_LIMITS,
    ),
    "ur10e": ArmSpec(
        "ur10e", d_m=(0.1807, 0, 0, 0.17415, 0.11985, 0.11655), a_m=(0, -0.6127, -0.57155, 0, 0, 0),
        velocity_rad_s=tuple(math.radians(v) for v in (120, 120, 180, 180, 180, 180)),
        effort_nm=(330, 330, 150, 56, 56, 56), link_radius_m=0.06, **_UR_LIMITS,
    ),
}  # fmt: skip


@dataclass(frozen=True)
class GripperSpec:
    """Parallel-jaw gripper on the flange: a body, two fingers; the tip (jaw centre) ``tip_offset_m`` out."""

    body_length_m: float = 0.11
    finger_length_m: float = 0.045
    tip_offset_m: float = 0.13  # the fingertips reach 0.025 m past the tip, like the simulator's jaw volume
    finger_travel_m: float = 0.0425  # per finger: 85 mm between the jaws fully open
    finger_velocity_m_s: float = 0.15
    finger_effort_n: float = 235.0

    def __post_init__(self) -> None:
        if not 0 < self.body_length_m < self.tip_offset_m < self.body_length_m + self.finger_length_m:
            raise ValueError("gripper: the tip must lie between the fingers' base and their ends")
        if self.finger_travel_m <= 0:
            raise ValueError("gripper: finger travel must be positive")


@dataclass(frozen=True)
class Mounting:
    """Where the parts sit: 4x4 rigid transforms. ``base_in_world``; arms' bases and the camera in the base."""

    base_in_world: np.ndarray
    arm_in_base: dict[str, np.ndarray]
    head_camera_in_base: np.ndarray


def _origin(transform: np.ndarray) -> str:
    xyz = " ".join(f"{v:.17g}" for v in transform[:3, 3])
    rpy = " ".join(f"{v:.17g}" for v in Rotation.from_matrix(transform[:3, :3]).as_euler("xyz"))
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


def _dh_offset(d: float, a: float, alpha: float) -> np.ndarray:
    """The fixed part of one DH step, ``Tz(d) Tx(a) Rx(alpha)``."""
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[1, 0, 0, a], [0, c, -s, 0], [0, s, c, d], [0, 0, 0, 1.0]])


def _cylinder(name: str, xyz, rpy, radius: float, length: float, material: str) -> str:
    xyz_s, rpy_s = " ".join(f"{v:.6g}" for v in xyz), " ".join(f"{v:.6g}" for v in rpy)
    return (
        f'<visual name={quoteattr(name)}><origin xyz="{xyz_s}" rpy="{rpy_s}"/>'
        f'<geometry><cylinder radius="{radius:.4g}" length="{length:.6g}"/></geometry>'
        f'<material name="{material}"/></visual>'
    )


def _box(name: str, xyz, size, material: str) -> str:
    xyz_s, size_s = " ".join(f"{v:.6g}" for v in xyz), " ".join(f"{v:.6g}" for v in size)
    return (
        f'<visual name={quoteattr(name)}><origin xyz="{xyz_s}" rpy="0 0 0"/>'
        f'<geometry><box size="{size_s}"/></geometry><material name="{material}"/></visual>'
    )


def _link_visuals(link: str, d: float, a: float, radius: float) -> str:
    """A joint housing along the link's z axis and tubes along the next DH offsets (d along z, then a along x)."""
    parts = [_cylinder(f"{link}_housing", (0, 0, 0), (0, 0, 0), radius, 2 * radius, "arm_grey")]
    if abs(d) > 1e-9:
        parts.append(_cylinder(f"{link}_d", (0, 0, d / 2), (0, 0, 0), 0.8 * radius, abs(d), "arm_blue"))
    if abs(a) > 1e-9:
        parts.append(_cylinder(f"{link}_a", (a / 2, 0, d), (0, _HALF_PI, 0), 0.8 * radius, abs(a), "arm_blue"))
    return "".join(parts)


def _fixed(name: str, parent: str, child: str, transform: np.ndarray) -> str:
    return (
        f'<joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
        f"{_origin(transform)}</joint>"
    )


def _arm(side: str, arm: ArmSpec, gripper: GripperSpec, mount: np.ndarray) -> list[str]:
    out = [_fixed(f"{side}_mount_joint", "base_link", f"{side}_arm_base_link", mount)]
    out.append(
        f'<link name="{side}_arm_base_link">{_box(f"{side}_pedestal", (0, 0, -0.05), (0.2, 0.2, 0.1), "torso_grey")}</link>'
    )
    parent, offset = f"{side}_arm_base_link", np.eye(4)
    for i, joint in enumerate(ARM_JOINTS[side]):
        link = f"{side}_{ARM_JOINT_SUFFIXES[i]}_link"
        out.append(
            f'<joint name="{joint}" type="revolute"><parent link="{parent}"/><child link="{link}"/>'
            f'{_origin(offset)}<axis xyz="0 0 1"/>'
            f'<limit lower="{arm.lower_rad[i]:.12g}" upper="{arm.upper_rad[i]:.12g}" '
            f'velocity="{arm.velocity_rad_s[i]:.6g}" effort="{arm.effort_nm[i]:.6g}"/></joint>'
        )
        out.append(f'<link name="{link}">{_link_visuals(link, arm.d_m[i], arm.a_m[i], arm.link_radius_m)}</link>')
        parent, offset = link, _dh_offset(arm.d_m[i], arm.a_m[i], arm.alpha_rad[i])
    out.append(_fixed(f"{side}_flange_joint", parent, f"{side}_flange", offset))
    body = _box(
        f"{side}_gripper_body", (0, 0, gripper.body_length_m / 2), (0.05, 0.12, gripper.body_length_m), "gripper_black"
    )
    out.append(f'<link name="{side}_flange">{body}</link>')
    finger_base = np.eye(4)
    finger_base[2, 3] = gripper.body_length_m
    for j, (joint, sign) in enumerate(zip(FINGER_JOINTS[side], (1.0, -1.0)), start=1):
        link = f"{side}_finger_{j}_link"
        finger = _box(
            f"{link}_pad",
            (0, sign * 0.006, gripper.finger_length_m / 2),
            (0.02, 0.012, gripper.finger_length_m),
            "gripper_black",
        )
        out.append(
            f'<joint name="{joint}" type="prismatic"><parent link="{side}_flange"/><child link="{link}"/>'
            f'{_origin(finger_base)}<axis xyz="0 {sign:g} 0"/>'
            f'<limit lower="0" upper="{gripper.finger_travel_m:.6g}" velocity="{gripper.finger_velocity_m_s:.6g}" '
            f'effort="{gripper.finger_effort_n:.6g}"/></joint>'
        )
        out.append(f'<link name="{link}">{finger}</link>')
    tip = np.eye(4)
    tip[2, 3] = gripper.tip_offset_m
    out.append(_fixed(f"{side}_tip_joint", f"{side}_flange", TIP_FRAMES[side], tip))
    out.append(f'<link name="{TIP_FRAMES[side]}"/>')
    return out


def build_urdf(arm: ArmSpec, gripper: GripperSpec, mounting: Mounting, name: str = "foldnet_bimanual") -> str:
    """The whole robot as URDF text, rooted at ``world`` (the table frame)."""
    if set(mounting.arm_in_base) != set(SIDES):
        raise ValueError(f"mounting needs exactly the arms {SIDES}, got {sorted(mounting.arm_in_base)}")
    materials = {
        "arm_grey": "0.75 0.75 0.78 1", "arm_blue": "0.35 0.55 0.75 1", "torso_grey": "0.4 0.4 0.42 1",
        "gripper_black": "0.1 0.1 0.1 1",
    }  # fmt: skip
    parts = [f'<?xml version="1.0"?>\n<robot name="{name}">']
    parts += [f'<material name="{k}"><color rgba="{v}"/></material>' for k, v in materials.items()]
    parts.append('<link name="world"/>')
    parts.append(_fixed("base_joint", "world", "base_link", mounting.base_in_world))
    cam = mounting.head_camera_in_base[:3, 3]
    mast = _box("torso_mast", (0, 0, cam[2] / 2), (0.12, 0.12, max(cam[2], 1e-3)), "torso_grey")
    parts.append(f'<link name="base_link">{mast}</link>')
    parts.append(_fixed("head_camera_joint", "base_link", HEAD_CAMERA_FRAME, mounting.head_camera_in_base))
    parts.append(f'<link name="{HEAD_CAMERA_FRAME}"/>')
    for side in SIDES:
        parts += _arm(side, arm, gripper, mounting.arm_in_base[side])
    parts.append("</robot>\n")
    return "\n".join(parts)
