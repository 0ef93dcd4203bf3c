"""Failed-grasp monitor: from keypoints and gripper state only (what a real system could also estimate)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from stages.simulation.env import Observation

from .plans import MIDPOINT, point_of


@dataclass(frozen=True)
class MonitorConfig:
    rise_m: float = 0.015  # a grasp is judged once the closed gripper has risen this far above its grasp point
    #: ...or carried it this far across the table (a drag that starts on a heap and goes down never rises; twice
    #: follow_m, so a keypoint left behind is judged missed)
    carry_m: float = 0.08
    follow_m: float = 0.04  # it held if its target keypoint is then within this distance of the gripper tip
    #: a midpoint target that spans cloth (see :meth:`GraspMonitor.check`) also held if it moved at least this
    #: share of the gripper's travel across the table since the close
    span_follow_ratio: float = 0.5


@dataclass
class GraspWatch:
    """Grasps closed in the current move, waiting to be judged: gripper -> (keypoint, grasp point, where the
    keypoint was at the close, whether it spans cloth: see :meth:`GraspMonitor.check`)."""

    pending: dict[str, tuple[str, np.ndarray, np.ndarray, bool]] = field(default_factory=dict)
    followed: dict[str, bool] = field(default_factory=dict)  # gripper -> whether the keypoint followed, last step closed


class GraspMonitor:
    def __init__(self, config: MonitorConfig = MonitorConfig()):
        self.config = config
        self.watch = GraspWatch()

    def arm(self, assignment: dict[str, str], picks: dict[str, np.ndarray], keypoints: Mapping[str, np.ndarray]):
        """Start watching the grasps just closed (gripper -> keypoint, gripper -> grasp point, the keypoints now)."""
        self.watch = GraspWatch({
            g: (k, np.asarray(picks[g], float), point_of(keypoints, k), self._spans(k, keypoints))
            for g, k in assignment.items()
        })  # fmt: skip

    def _spans(self, keypoint: str, keypoints: Mapping[str, np.ndarray]) -> bool:
        """Whether a midpoint's keypoints lie apart (a cuff's corners), not stacked on one another."""
        parts = [np.asarray(keypoints[k], float) for k in keypoint.split(MIDPOINT)]
        return max(float(np.linalg.norm(p - np.mean(parts, axis=0))) for p in parts) > self.config.follow_m

    @property
    def armed(self) -> bool:
        return bool(self.watch.pending)

    def check(self, obs: Observation) -> tuple[list[str], list[str]]:
        """(grippers whose grasp just proved good, grippers whose grasp failed); judged grasps stop being watched.

        A grasp is judged once the gripper has risen ``rise_m`` above its grasp point or carried it ``carry_m``
        across the table; it held when its target keypoint came along, to within ``follow_m`` of the gripper tip
        (a grasp a few centimetres off a corner lifts the corner too, but hanging: judged failed). A gripper open
        again before that failed.

        A midpoint target (``a|b``) whose keypoints lie more than ``follow_m`` apart at the close (the middle of a
        cuff; not corners stacked by a fold) is no point of the cloth: lifting the cloth there leaves ``a`` and
        ``b`` on the table, so their mean neither rises nor comes near a gripper high above it. It is judged in
        the table plane only, once carried ``carry_m`` or when the gripper opens (a short fold), and
        held also when it moved ``span_follow_ratio`` times as far as the gripper: a fold lays a cuff's middle
        past the gripper while its corners lag behind.

        Any other grasp let go before it could be judged (a drag shorter than ``carry_m``, carried low) is judged
        on its last step closed: once let go, a corner dragged a few centimetres may spring back.
        """
        good, failed = [], []
        for g, (keypoint, pick, start, spans) in list(self.watch.pending.items()):
            gripper = obs.grippers[g]
            now = point_of(obs.keypoints, keypoint)
            axes = slice(0, 2) if spans else slice(0, 3)  # the coordinates judged
            travel_xy = float(np.linalg.norm((gripper.position - pick)[:2]))
            followed = np.linalg.norm((now - gripper.position)[axes]) <= self.config.follow_m
            if spans:  # ...or drawn along, a share of the way
                moved_xy = float(np.linalg.norm((now - start)[:2]))
                followed = followed or moved_xy >= self.config.span_follow_ratio * travel_xy
            carried = travel_xy >= self.config.carry_m
            risen = not spans and gripper.position[2] - pick[2] >= self.config.rise_m
            if gripper.closed and not (carried or risen):
                self.watch.followed[g] = bool(followed)
                continue  # too early to judge
            if not gripper.closed and not spans:
                followed = self.watch.followed.get(g, False)  # let go before it could be judged
            (good if followed else failed).append(g)
            del self.watch.pending[g]
            self.watch.followed.pop(g, None)
        return good, failed

    def reset(self) -> None:
        self.watch = GraspWatch()
