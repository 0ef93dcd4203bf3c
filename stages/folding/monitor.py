"""Failed-grasp monitor: from keypoints and gripper state only (what a real system could also estimate)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from stages.simulation.env import Observation

from .plans import point_of


@dataclass(frozen=True)
class MonitorConfig:
    rise_m: float = 0.015  # the grasp is judged once the closed gripper has risen this far above its grasp point
    follow_m: float = 0.04  # ...and the target keypoint must then be within this distance of the gripper tip
    #: ...or once it has carried this far across the table (a drag that starts on a heap and goes down never rises;
    #: twice follow_m, so a keypoint left behind is judged missed)
    carry_m: float = 0.08


@dataclass
class GraspWatch:
    """Grasps closed in the current move, waiting to be judged: gripper -> (keypoint, grasp point)."""

    pending: dict[str, tuple[str, np.ndarray]] = field(default_factory=dict)


class GraspMonitor:
    def __init__(self, config: MonitorConfig = MonitorConfig()):
        self.config = config
        self.watch = GraspWatch()

    def arm(self, assignment: dict[str, str], picks: dict[str, np.ndarray]) -> None:
        """Start watching the grasps just closed (gripper -> keypoint, gripper -> grasp point)."""
        self.watch.pending = {g: (k, np.asarray(picks[g], float)) for g, k in assignment.items()}

    @property
    def armed(self) -> bool:
        return bool(self.watch.pending)

    def check(self, obs: Observation) -> tuple[list[str], list[str]]:
        """(grippers whose grasp just proved good, grippers whose grasp failed); judged grasps stop being watched.

        A grasp fails when the gripper is open again without having lifted or carried it, or when, risen
        ``rise_m`` or carried ``carry_m`` across the table, its target keypoint did not come along."""
        good, failed = [], []
        for g, (keypoint, pick) in list(self.watch.pending.items()):
            gripper = obs.grippers[g]
            if not gripper.closed:
                failed.append(g)
            elif (
                gripper.position[2] - pick[2] >= self.config.rise_m
                or np.linalg.norm((gripper.position - pick)[:2]) >= self.config.carry_m
            ):
                gap = float(np.linalg.norm(point_of(obs.keypoints, keypoint) - gripper.position))
                (good if gap <= self.config.follow_m else failed).append(g)
            else:
                continue
            del self.watch.pending[g]
        return good, failed

    def reset(self) -> None:
        self.watch.pending = {}
