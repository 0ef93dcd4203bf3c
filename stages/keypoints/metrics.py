"""Keypoint detection metrics: mAP over the 4 and 8 pixel thresholds and AKD, on visible keypoints only (the
paper's, after aRTF, Lips et al. 2024).

Per image and channel the detector gives at most one keypoint: its strongest 3x3 peak above the threshold (the
top-N rule with N = 1, the number of ground-truth points of a channel), with that peak's value as its score.
Distances are in the labelled image's pixels (predictions mapped back through the input affine).

- **AP at d px, per channel**: the detections of the channel over all images where its keypoint is visible,
  sorted by score (highest first); a detection is a true positive when it lies within d px of that image's
  keypoint (the nearest and only ground truth, matched once), else a false positive. Precision and recall
  follow down the ranking; AP is the area under the precision-recall curve with precision made monotone
  (all-point interpolation, as VOC and COCO do). Recall counts every visible keypoint, so a **missed keypoint
  (no peak above the threshold) is a false negative**: it caps recall and lowers AP. Detections in images where
  the channel's keypoint is hidden or unlabelled are ignored (neither true nor false: invisible keypoints are not
  evaluated). **mAP_{4,8}** is the mean of AP over channels and the two thresholds (channels without any visible
  keypoint are left out).
- **AKD**: the mean distance between detection and visible keypoint over the visible keypoints that have a
  detection. A miss has no distance: as in aRTF it is not counted in AKD, but the share of visible keypoints
  missed is reported beside it (``miss_rate``), so a detector cannot look good by staying silent.
- **PCK at d px** (reported too): the share of visible keypoints detected within d px, the paper's wording of
  its meanAP ("the proportion of keypoints correctly classified").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

THRESHOLDS_PX = (4.0, 8.0)


def average_precision(scores: np.ndarray, correct: np.ndarray, positives: int) -> float:
    """All-point interpolated AP of detections with ``scores`` and ``correct`` flags against ``positives``
    ground truths (0.0 when there are detections but no ground truth; NaN with neither)."""
    if positives == 0:
        return float("nan")
    order = np.argsort(-np.asarray(scores, float), kind="stable")
    hits = np.asarray(correct, bool)[order]
    tp, fp = np.cumsum(hits), np.cumsum(~hits)
    recall = np.concatenate([[0.0], tp / positives])
    precision = np.concatenate([[1.0], tp / np.maximum(tp + fp, 1)])
    precision = np.maximum.accumulate(precision[::-1])[::-1]  # monotone: the best precision at any higher recall
    return float(np.sum((recall[1:] - recall[:-1]) * precision[1:]))


@dataclass(frozen=True)
class KeypointScores:
    """Per channel (K) and overall figures; ``per_channel`` rows are JSON-ready."""

    map_4_8: float
    ap_px: dict[float, float]  # mean AP over channels, per threshold
    akd_px: float
    miss_rate: float
    pck_px: dict[float, float]
    visible: int
    per_channel: list[dict]

    def as_dict(self) -> dict:
        return {"map_4_8": self.map_4_8, "ap_px": {str(k): v for k, v in self.ap_px.items()}, "akd_px": self.akd_px,
                "miss_rate": self.miss_rate, "pck_px": {str(k): v for k, v in self.pck_px.items()},
                "visible_keypoints": self.visible, "per_channel": self.per_channel}  # fmt: skip


def score_keypoints(predicted: np.ndarray, scores: np.ndarray, truth: np.ndarray, visible: np.ndarray,
                    names: list[str], thresholds_px: tuple[float, ...] = THRESHOLDS_PX) -> KeypointScores:  # fmt: skip
    """Metrics of (N images, K channels) predictions: ``predicted`` (N, K, 2) with NaN where no peak, ``scores``
    (N, K), ``truth`` (N, K, 2), ``visible`` (N, K) bool (see the module's docstring for the rules)."""
    predicted, truth = np.asarray(predicted, float), np.asarray(truth, float)
    visible = np.asarray(visible, bool)
    detected = np.isfinite(predicted).all(axis=2)
    distance = np.where(detected, np.linalg.norm(np.nan_to_num(predicted) - truth, axis=2), np.inf)
    rows, aps = [], {t: [] for t in thresholds_px}
    for k, name in enumerate(names):
        vis, det = visible[:, k], detected[:, k] & visible[:, k]
        row = {"channel": name, "visible": int(vis.sum()), "detected": int(det.sum())}
        for t in thresholds_px:
            ap = average_precision(scores[det, k], distance[det, k] <= t, int(vis.sum()))
            row[f"ap_{t:g}px"] = ap
            if np.isfinite(ap):
                aps[t].append(ap)
        row["akd_px"] = float(distance[det, k].mean()) if det.any() else float("nan")
        rows.append(row)
    n_visible = int(visible.sum())
    found = detected & visible
    ap_px = {t: float(np.mean(v)) if v else float("nan") for t, v in aps.items()}
    return KeypointScores(
        map_4_8=float(np.mean(list(ap_px.values()))), ap_px=ap_px,
        akd_px=float(distance[found].mean()) if found.any() else float("nan"),
        miss_rate=float(1 - found.sum() / n_visible) if n_visible else float("nan"),
        pck_px={t: float((distance[visible] <= t).mean()) if n_visible else float("nan") for t in thresholds_px},
        visible=n_visible, per_channel=rows,
    )  # fmt: skip
