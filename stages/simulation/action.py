"""The 8-d bimanual action: the one definition of its layout.

``[l_x, l_y, l_z, l_grip, r_x, r_y, r_z, r_grip]``: gripper targets in metres in the table frame (z up, table at
z = 0) and grip commands (>= 0.5 closes). Grippers stay absolute under openpi's delta-action mask in this order.
"""

from __future__ import annotations

import numpy as np

ACTION_DIM = 8
GRIPPERS = ("left", "right")
XYZ = {"left": slice(0, 3), "right": slice(4, 7)}
GRIP = {"left": 3, "right": 7}
GRIP_CLOSED_THRESHOLD = 0.5


def make_action(left_xyz, left_closed: bool, right_xyz, right_closed: bool) -> np.ndarray:
    action = np.zeros(ACTION_DIM, dtype=np.float64)
    action[XYZ["left"]], action[GRIP["left"]] = left_xyz, float(left_closed)
    action[XYZ["right"]], action[GRIP["right"]] = right_xyz, float(right_closed)
    return action


def parse_action(action: np.ndarray) -> dict[str, tuple[np.ndarray, bool]]:
    """Gripper name -> (target xyz, closed); raises on a malformed action."""
    action = np.asarray(action, dtype=np.float64)
    if action.shape != (ACTION_DIM,) or not np.isfinite(action).all():
        raise ValueError(f"action must be {ACTION_DIM} finite numbers [l_xyz, l_grip, r_xyz, r_grip], got {action}")
    return {g: (action[XYZ[g]].copy(), bool(action[GRIP[g]] >= GRIP_CLOSED_THRESHOLD)) for g in GRIPPERS}
