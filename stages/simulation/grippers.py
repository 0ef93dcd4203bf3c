"""Two kinematic parallel grippers: capped-speed motion, grasping by jaw volume, an explicit success test."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydantic import BaseModel, ConfigDict, Field


HOME_M = (0.0, 0.0, 0.35)  # where grippers start and idle: above the table centre


class GripperConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    max_speed_m_s: float = Field(0.5, gt=0, description="speed cap of the gripper tip")
    jaw_radius_m: float = Field(0.02, gt=0, description="horizontal radius of the volume between the jaws")
    jaw_below_m: float = Field(0.025, ge=0, description="how far below the tip the jaws reach")
    jaw_above_m: float = Field(0.01, ge=0, description="how far above the tip the jaws reach")
    min_grasped_vertices: int = Field(1, ge=1, description="fewer attached vertices than this is a failed grasp")


@dataclass
class Gripper:
    """State of one gripper; ``grasped`` are the vertex ids it holds (empty when open or holding nothing)."""

    name: str
    position: np.ndarray
    closed: bool = False
    grasped: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    def move_towards(self, target: np.ndarray, max_step_m: float) -> np.ndarray:
        """The new position after one control step at the capped speed (returns it and stores it)."""
        delta = np.asarray(target, dtype=np.float64) - self.position
        length = float(np.linalg.norm(delta))
        if length > max_step_m:
            delta *= max_step_m / length
        self.position = self.position + delta
        return self.position


def vertices_in_jaws(positions: np.ndarray, tip: np.ndarray, config: GripperConfig) -> np.ndarray:
    """Vertex ids inside the jaw volume: a vertical cylinder around the tip."""
    horizontal = np.linalg.norm(positions[:, :2] - tip[:2], axis=1)
    dz = positions[:, 2] - tip[2]
    inside = (horizontal <= config.jaw_radius_m) & (dz >= -config.jaw_below_m) & (dz <= config.jaw_above_m)
    return np.flatnonzero(inside)


def grasp_succeeded(
    gripper: Gripper, config: GripperConfig, positions: np.ndarray, target_vertices=None, tolerance_m: float = 0.03
) -> bool:
    """A grasp holds at least ``min_grasped_vertices``; with a target keypoint, one of its vertices is held or
    lies within ``tolerance_m`` of a held vertex (so it moves with the gripper)."""
    if not gripper.closed or len(gripper.grasped) < config.min_grasped_vertices:
        return False
    if target_vertices is None:
        return True
    target = np.asarray(list(target_vertices), dtype=np.int64)
    if np.isin(target, gripper.grasped).any():
        return True
    held = positions[gripper.grasped]
    gap = np.linalg.norm(positions[target][:, None, :] - held[None, :, :], axis=2).min()
    return bool(gap <= tolerance_m)
