"""The garment's keypoints as a policy observes them: LeRobot's ``observation.environment_state``.

One definition for the datasets that record it and the policies that read it: the category's detector channels
(:data:`stages.garments.keypoints.DETECTOR_CHANNELS`, in channel order), each as xyz in the table frame (metres,
z up), flattened to 3K float32 numbers named ``<keypoint>.x``, ``.y``, ``.z``. The names are the simulator's current
ones (``Observation.keypoints``): on a flipped garment ``sleeve_left_top`` is the cuff corner lying on the left
now, as the expert sees it. The robot state beside it is :func:`stages.simulation.action.state_of`.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from stages.datasets.validate import ENVIRONMENT_STATE_KEY as ENVIRONMENT_STATE_KEY  # re-exported: the feature's key
from stages.garments.keypoints import DETECTOR_CHANNELS, Category

AXES = ("x", "y", "z")


def keypoint_channels(category: str) -> tuple[str, ...]:
    """The keypoints the environment state holds for ``category``, in order."""
    try:
        return DETECTOR_CHANNELS[Category(category)]
    except ValueError:
        known = ", ".join(c.value for c in Category)
        raise ValueError(f"unknown garment category {category!r}; known: {known}") from None


def environment_state_names(category: str) -> list[str]:
    """The name of each number of the environment state: ``<keypoint>.x``, ``.y``, ``.z``, keypoint by keypoint."""
    return [f"{name}.{axis}" for name in keypoint_channels(category) for axis in AXES]


def environment_state(keypoints: Mapping[str, np.ndarray], category: str) -> np.ndarray:
    """The environment state (3K float32) of observed keypoints (name -> xyz, e.g. ``Observation.keypoints``)."""
    channels = keypoint_channels(category)
    missing = [name for name in channels if name not in keypoints]
    if missing:
        raise ValueError(f"keypoints {missing} of a {category} are not observed (got {sorted(keypoints)})")
    return np.concatenate([np.asarray(keypoints[name], np.float64).reshape(3) for name in channels]).astype(np.float32)


def environment_state_feature(category: str) -> dict:
    """The dataset feature (LeRobot spec) that holds the environment state of ``category``'s garments."""
    names = environment_state_names(category)
    return {"dtype": "float32", "shape": [len(names)], "names": names}
