"""The 8-d bimanual action: the one definition of its layout, which the observed robot state shares.

``[l_x, l_y, l_z, l_grip, r_x, r_y, r_z, r_grip]``: gripper targets in metres in the table frame (z up, table at
z = 0) and grip commands (>= 0.5 closes). Grippers stay absolute under openpi's delta-action mask in this order.
The state (``observation.state``) is the same vector with the tips' positions and closed flags (0 or 1), so one
layout serves both; callers index it through the names below, never by hand.
"""

from __future__ import annotations

from typing import Mapping, Protocol

import numpy as np

ACTION_DIM = 8
STATE_DIM = ACTION_DIM  # the observed state shares the action's layout
GRIPPERS = ("left", "right")
XYZ = {"left": slice(0, 3), "right": slice(4, 7)}
GRIP = {"left": 3, "right": 7}
GRIP_CLOSED_THRESHOLD = 0.5


def _axis_names() -> tuple[str, ...]:
    names = [""] * ACTION_DIM
    for g in GRIPPERS:
        for axis, i in zip("xyz", range(XYZ[g].start, XYZ[g].stop)):
            names[i] = f"{g}_{axis}"
        names[GRIP[g]] = f"{g}_grip"
    return tuple(names)


#: each dimension's name, in layout order (the datasets' ``names`` of ``action`` and ``observation.state``)
AXIS_NAMES = _axis_names()
#: the position dimensions of both grippers (every xyz), and their heights (z)
POSITION_DIMS = np.r_[XYZ["left"], XYZ["right"]]
Z_DIMS = np.array([XYZ[g].start + 2 for g in GRIPPERS])


class Tip(Protocol):
    """What :func:`state_of` reads of a gripper (the simulator's ``GripperView`` and ``Gripper`` have it)."""

    position: np.ndarray
    closed: bool


def make_action(left_xyz, left_closed: bool, right_xyz, right_closed: bool) -> np.ndarray:
    action = np.zeros(ACTION_DIM, dtype=np.float64)
    action[XYZ["left"]], action[GRIP["left"]] = left_xyz, float(left_closed)
    action[XYZ["right"]], action[GRIP["right"]] = right_xyz, float(right_closed)
    return action


def state_of(grippers: Mapping[str, Tip]) -> np.ndarray:
    """The robot state (float32, this layout): each gripper's tip xyz and closed flag."""
    left, right = grippers["left"], grippers["right"]
    return make_action(left.position, left.closed, right.position, right.closed).astype(np.float32)


def parse_action(action: np.ndarray) -> dict[str, tuple[np.ndarray, bool]]:
    """Gripper name -> (target xyz, closed) of an action, or (tip xyz, closed) of a state; raises on a malformed
    vector."""
    action = np.asarray(action, dtype=np.float64)
    if action.shape != (ACTION_DIM,) or not np.isfinite(action).all():
        raise ValueError(f"action must be {ACTION_DIM} finite numbers [l_xyz, l_grip, r_xyz, r_grip], got {action}")
    return {g: (action[XYZ[g]].copy(), bool(action[GRIP[g]] >= GRIP_CLOSED_THRESHOLD)) for g in GRIPPERS}
