"""The scripted expert: a closed-loop keypoint policy that plans each move from the keypoints it sees."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stages.garments.mesh import GarmentMesh
from stages.simulation.action import GRIPPERS, make_action
from stages.simulation.env import Observation

from .plans import MotionConfig, Move, PlannedMove, Waypoint, canonical_layout, needed, plan_move, strategy_for


@dataclass(frozen=True)
class NoiseConfig:
    """How the noised mode perturbs the expert before execution (metres)."""

    miss_probability: float = 0.3  # per move: one gripper's grasp point is shifted off the keypoint
    miss_offset_m: tuple[float, float] = (0.045, 0.08)  # the shift, beyond the jaw radius
    jitter_m: float = 0.003  # std of the per-step noise on executed gripper targets

    def __post_init__(self) -> None:
        if not 0 <= self.miss_probability <= 1:
            raise ValueError(f"miss_probability: {self.miss_probability} is not in [0, 1]")
        if not 0 <= self.miss_offset_m[0] <= self.miss_offset_m[1]:
            raise ValueError(f"miss_offset_m: {self.miss_offset_m} must be 0 <= min <= max")
        if self.jitter_m < 0:
            raise ValueError("jitter_m must be non-negative")


class FoldingExpert:
    """Moves of one strategy, each planned when it starts (or restarts, for a recovery) from current keypoints."""

    def __init__(self, garment: GarmentMesh, flipped: bool, strategy: str | None = None, motion=MotionConfig()):
        self.strategy, self.moves = strategy_for(garment.category, strategy)
        self.layout = canonical_layout(garment, flipped)
        self.motion = motion
        self.move_index = 0
        self.plan: PlannedMove | None = None
        self.cursor = 0

    @property
    def done(self) -> bool:
        return self.move_index >= len(self.moves)

    def advance(self, obs: Observation) -> Move | None:
        """The move to plan next (skipping aligning drags that have nothing to do), or None when done."""
        while not self.done and not needed(self.moves[self.move_index], obs.keypoints, self.layout):
            self.move_index += 1
        return None if self.done else self.moves[self.move_index]

    def start_move(self, obs: Observation, pick_offsets_m=None) -> PlannedMove | None:
        """Plan the next move (see :meth:`advance`) from the current keypoints; None when done."""
        move = self.advance(obs)
        if move is None:
            return None
        grippers = {g: obs.grippers[g].position for g in GRIPPERS}
        self.plan = plan_move(move, obs.keypoints, grippers, self.layout, self.motion, pick_offsets_m, obs.vertices)
        self.cursor = 0
        return self.plan

    def next_waypoint(self) -> Waypoint:
        """The current move's next waypoint; finishing a move advances to the next one."""
        waypoint = self.plan.waypoints[self.cursor]
        self.cursor += 1
        if self.cursor >= len(self.plan.waypoints):
            self.move_index += 1
            self.plan = None
        return waypoint

    @property
    def needs_plan(self) -> bool:
        return self.plan is None and not self.done

    def restart_move(self, obs: Observation) -> PlannedMove:
        """Recovery: plan the current move again from where the keypoints are now, starting with open grippers."""
        return self.start_move(obs)


def waypoint_action(waypoint: Waypoint) -> np.ndarray:
    p, c = waypoint.positions, waypoint.closed
    return make_action(p["left"], c["left"], p["right"], c["right"])


def miss_offsets(rng: np.random.Generator, noise: NoiseConfig, grippers: tuple[str, ...]) -> dict | None:
    """With ``miss_probability``, shift one active gripper's grasp point horizontally off its keypoint."""
    if not grippers or rng.random() >= noise.miss_probability:
        return None
    g = grippers[int(rng.integers(len(grippers)))]
    angle = rng.uniform(0, 2 * np.pi)
    r = rng.uniform(*noise.miss_offset_m)
    return {g: np.array([r * np.cos(angle), r * np.sin(angle), 0.0])}
