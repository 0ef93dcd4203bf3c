"""Small scripted manipulations for exercising the simulator (drags, lifts, a half fold).

The folding policies proper live in ``stages/folding``; these are the simulator's own test motions.
"""

from __future__ import annotations

from typing import Iterator

import numpy as np

from .action import make_action
from .env import ClothEnv, Observation
from .grippers import HOME_M

PARK = np.array(HOME_M)  # where an idle gripper waits


def move(env: ClothEnv, left, left_closed: bool, right, right_closed: bool, tolerance_m: float = 0.002,
         max_steps: int = 200) -> Iterator[Observation]:  # fmt: skip
    """Step towards the targets until both grippers are there (speed-capped by the env)."""
    action = make_action(left, left_closed, right, right_closed)
    for _ in range(max_steps):
        obs = env.step(action)
        yield obs
        if all(
            np.linalg.norm(obs.grippers[g].position - t) < tolerance_m for g, t in (("left", left), ("right", right))
        ):
            return


# (grasped keypoints, where they are laid down) of a bottom-to-top half fold, per category
_HALF_FOLD = {
    "trousers": (("leg_left_outer", "leg_right_outer"), ("waist_left", "waist_right")),
}
_HALF_FOLD_DEFAULT = (("waist_left", "waist_right"), ("shoulder_left", "shoulder_right"))


def half_fold_keypoints(category: str) -> tuple[tuple[str, str], tuple[str, str]]:
    """(grasped keypoints, the keypoints they are laid on) of a category's half fold."""
    return _HALF_FOLD.get(category, _HALF_FOLD_DEFAULT)


def half_fold(env: ClothEnv, lift_m: float = 0.08, settle_steps: int = 10) -> list[Observation]:
    """Grasp both bottom corners, carry them over to the top corners, lay them down, let go, settle."""
    grasped, targets = half_fold_keypoints(env.garment.category)
    kp = env.keypoints()
    grasp = [kp[n] * (1, 1, 0) + (0, 0, 0.002) for n in grasped]
    place = [kp[n] * (1, 1, 0) + (0, 0, 0.01) for n in targets]
    up = np.array([0.0, 0.0, lift_m])
    frames: list[Observation] = []
    frames += move(env, grasp[0] + up, False, grasp[1] + up, False)
    frames += move(env, grasp[0], False, grasp[1], False)
    frames += move(env, grasp[0], True, grasp[1], True, max_steps=1)
    frames += move(env, grasp[0] + up, True, grasp[1] + up, True)
    frames += move(env, place[0] + up, True, place[1] + up, True)
    frames += move(env, place[0], True, place[1], True)
    frames += move(env, place[0], False, place[1], False, max_steps=1)
    frames += move(env, place[0] + up, False, place[1] + up, False)
    for _ in range(settle_steps):
        frames.append(env.step(make_action(PARK, False, PARK, False)))
    return frames
