"""Synthetic demonstration datasets in the real layout, for benchmarks and tests: episodes whose actions are a
known function of the keypoints (so a policy can learn them), written by the real LeRobot writer."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stages.datasets import LeRobotWriter
from stages.datasets.lerobot import synthetic_frames
from stages.simulation.action import ACTION_DIM, AXIS_NAMES, GRIP, XYZ

from .data import ENVIRONMENT_KEY, IMAGE_KEY


def write_synthetic_dataset(root: Path, episodes: int = 3, length: int = 12, keypoints: int = 4,
                            image_size_px: tuple[int, int] | None = None, zero_weight_at: int | None = None,
                            garment: str = "g", seed: int = 0) -> Path:  # fmt: skip
    """A dataset at ``root``: the left gripper follows keypoint 0 and the right keypoint 1, the left closes half
    way; ``keypoints=0`` leaves ``observation.environment_state`` out (as datasets before demos-4);
    ``image_size_px`` (H, W) adds a head camera video; ``zero_weight_at`` marks one step weight 0."""
    rng = np.random.default_rng(seed)
    features = {
        "observation.state": {"dtype": "float32", "shape": [ACTION_DIM], "names": list(AXIS_NAMES)},
        "action": {"dtype": "float32", "shape": [ACTION_DIM], "names": list(AXIS_NAMES)},
        "weight": {"dtype": "float32", "shape": [1], "names": None},
        "garment_id": {"dtype": "string", "shape": [1], "names": None},
    }
    if keypoints:
        names = [f"k{i}.{c}" for i in range(keypoints) for c in "xyz"]
        features[ENVIRONMENT_KEY] = {"dtype": "float32", "shape": [len(names)], "names": names}
    if image_size_px:
        features[IMAGE_KEY] = {"dtype": "video", "shape": [*image_size_px, 3], "names": ["height", "width", "channels"]}
    with LeRobotWriter(root, 5, features, "synthetic") as writer:
        for e in range(episodes):
            kp = rng.uniform(-0.3, 0.3, (length, 3 * max(keypoints, 2))).astype(np.float32)
            action = np.zeros((length, ACTION_DIM), np.float32)
            action[:, XYZ["left"]], action[:, XYZ["right"]] = kp[:, 0:3], kp[:, 3:6]
            action[length // 2 :, GRIP["left"]] = 1.0
            weight = np.ones(length, np.float32)
            if zero_weight_at is not None:
                weight[zero_weight_at] = 0.0
            frames = {"observation.state": np.roll(action, 1, axis=0), "action": action, "weight": weight,
                      "garment_id": f"{garment}{e}"}  # fmt: skip
            if keypoints:
                frames[ENVIRONMENT_KEY] = kp
            videos = {IMAGE_KEY: synthetic_frames(length, *image_size_px, seed=e)} if image_size_px else {}
            writer.add_episode(frames, videos, "fold")
    return Path(root)
