"""Fold success: the final mesh against the reference fold (mesh_gt) after the best rigid alignment."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation


@dataclass(frozen=True)
class FoldMetricConfig:
    #: success when the mean vertex distance to mesh_gt after rigid alignment is below this (metres): set between
    #: what complete scripted folds from randomized starts score and what the same starts score folded without the
    #: strategy's last move, so that an incomplete fold is not taken for a success. The measurements, and when to
    #: repeat them (after a change of the simulator or a strategy): docs/fold-calibration.md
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
