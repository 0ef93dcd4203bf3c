"""Fold success: the final mesh against the reference fold (mesh_gt) after the best rigid alignment."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation


@dataclass(frozen=True)
class FoldMetricConfig:
    #: success when the mean vertex distance to mesh_gt after rigid alignment is below this (metres). Calibrated on
    #: this simulator (42 randomized starts over the five templates): 41 of the same starts folded without the
    #: strategy's last move scored 0.12-0.28, the one below had folded itself before that move (0.064); complete
    #: scripted folds scored 0.008-0.19 (the README's Fold success calibration section has the distributions)
    threshold_m: float = 0.10

    def __post_init__(self) -> None:
        if self.threshold_m <= 0:
            raise ValueError(f"threshold_m: {self.threshold_m} must be positive")


def aligned_distance(final_m: np.ndarray, reference_m: np.ndarray) -> float:
    """Mean distance between corresponding vertices after the rotation + translation that best maps ``final_m``
    onto ``reference_m`` (least squares, Kabsch via scipy)."""
    final_m, reference_m = np.asarray(final_m, float), np.asarray(reference_m, float)
    if final_m.shape != reference_m.shape:
        raise ValueError(f"vertex arrays differ in shape: {final_m.shape} vs {reference_m.shape}")
    a, b = final_m - final_m.mean(axis=0), reference_m - reference_m.mean(axis=0)
    rotation, _ = Rotation.align_vectors(b, a)
    return float(np.linalg.norm(rotation.apply(a) - b, axis=1).mean())
