"""Scoring a detector on any folder of images with COCO keypoint labels (synthetic, or a user's real photos):
``metrics.json`` (per category and channel), ``table.md`` (the paper's table layout: mAP_{4,8} and AKD per
category), ``images.json`` (per image: predictions, scores, labels, distances) and ``overlays.png`` (predictions
as crosses against labels as circles, a line between them)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch

from storage.atomic import atomic_path

from .checkpoint import load_detector
from .coco import VISIBLE, read_coco
from .data import load_rgb, prepare, to_tensor
from .imaging import draw_keypoints, invert, strongest_peaks, tile, transform_points
from .metrics import KeypointScores, score_keypoints

METRICS_JSON, TABLE_MD, IMAGES_JSON, OVERLAYS_PNG = "metrics.json", "table.md", "images.json", "overlays.png"
_LABEL, _PREDICTION = (60, 220, 60), (255, 60, 200)


@dataclass(frozen=True)
class Evaluation:
    category: str
    images: int
    scores: KeypointScores
    ms_per_image: float  # preprocessing and network, this machine


def predict(model, label, images_dir: Path, device: str = "cpu") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The strongest peak per channel in image pixels (K, 2; NaN where none), its score (K,), and the input."""
    sample = prepare(label, images_dir, model.config)
    with torch.no_grad():
        heatmaps = torch.sigmoid(model(to_tensor(sample.image)[None].to(device)))[0].cpu().numpy()
    points, scores = strongest_peaks(heatmaps, model.config.peak_threshold)
    found = np.isfinite(points).all(axis=1)
    points[found] = transform_points(invert(sample.affine), points[found])
    return points, scores, sample.image


def evaluate_detector(model_dir: Path, coco_file: Path, out: Path, images_dir: Path | None = None,
                      overlays: int = 16, device: str = "cpu") -> Evaluation:  # fmt: skip
    """Run the detector in ``model_dir`` on every labelled image of ``coco_file`` (images under ``images_dir``,
    default the file's folder) and write the results into ``out``; ``overlays`` images, spread over the file, are
    drawn into ``overlays.png``."""
    import time

    model, record = load_detector(model_dir, device=device)
    images_dir = Path(images_dir or Path(coco_file).parent)
    labels = [lb for lb in read_coco(Path(coco_file)) if lb.category == record["category"]]
    if not labels:
        raise ValueError(f"{coco_file}: no image of the detector's category {record['category']!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    predicted, scores, rows, tiles = [], [], [], []
    # overlays spread evenly over the file: consecutive images are often one garment seen from several cameras
    drawn = set(np.linspace(0, len(labels) - 1, min(overlays, len(labels))).round().astype(int)) if overlays else set()
    start = time.perf_counter()
    for i, label in enumerate(labels):
        points, score, _ = predict(model, label, images_dir, device)
        predicted.append(points)
        scores.append(score)
        visible = label.flags == VISIBLE
        distance = np.linalg.norm(points - label.points, axis=1)
        rows.append({"image_id": label.image_id, "file_name": label.file_name,
                     "predicted": np.where(np.isfinite(points), points, None).tolist(), "scores": score.tolist(),
                     "labels": label.points.tolist(), "flags": label.flags.tolist(),
                     "distance_px": [float(d) if v and np.isfinite(d) else None for d, v in zip(distance, visible)]})
        if i in drawn:
            tiles.append(overlay(load_rgb(images_dir / label.file_name), label, points))
    ms = 1000 * (time.perf_counter() - start) / len(labels)
    names = labels[0].names
    result = score_keypoints(np.array(predicted), np.array(scores), np.array([lb.points for lb in labels]),
                             np.array([lb.flags == VISIBLE for lb in labels]), names)  # fmt: skip
    evaluation = Evaluation(record["category"], len(labels), result, ms)
    summary = {"model": str(Path(model_dir).resolve()), "coco": str(Path(coco_file).resolve()),
               "category": evaluation.category, "images": evaluation.images, "ms_per_image": ms} | result.as_dict()
    with atomic_path(out / METRICS_JSON) as tmp:
        tmp.write_text(json.dumps(summary, indent=1, default=_json_float))
    with atomic_path(out / IMAGES_JSON) as tmp:
        tmp.write_text(json.dumps(rows, default=_json_float))
    with atomic_path(out / TABLE_MD) as tmp:
        tmp.write_text(table_markdown([evaluation]))
    if tiles:
        grid = tile(tiles, 4, 360)
        cv2.imwrite(str(out / OVERLAYS_PNG), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))
    return evaluation


def _json_float(value):
    return float(value) if isinstance(value, np.floating) else None


def overlay(rgb: np.ndarray, label, predicted: np.ndarray) -> np.ndarray:
    """Labels (visible ones) as green circles with names, predictions as magenta crosses, joined by a line."""
    visible = label.flags == VISIBLE
    out = np.ascontiguousarray(rgb).copy()
    for p, q, v in zip(predicted, label.points, visible):
        if v and np.isfinite(p).all():
            cv2.line(out, tuple(int(c) for c in q), tuple(int(c) for c in p), (255, 255, 0), 1, cv2.LINE_AA)
    out = draw_keypoints(out, np.where(visible[:, None], label.points, np.nan), label.names, _LABEL)
    return draw_keypoints(out, predicted, label.names, _PREDICTION, labels=False, cross=True)


def table_markdown(evaluations: list[Evaluation], columns: list[str] | None = None) -> str:
    """The paper's table: one row per category, mAP_{4,8} (%) and AKD (px), plus the miss rate; several
    evaluations of one category (e.g. "Ours" and "w/o filter") become columns named by ``columns``."""
    if columns is None:
        lines = ["| category | images | mAP_4,8 (%) | AP_4 | AP_8 | AKD (px) | missed (%) | PCK_8 (%) |",
                 "| --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
        for e in evaluations:
            s = e.scores
            lines.append(f"| {e.category} | {e.images} | {100 * s.map_4_8:.1f} | {100 * s.ap_px[4.0]:.1f} | "
                         f"{100 * s.ap_px[8.0]:.1f} | {s.akd_px:.1f} | {100 * s.miss_rate:.1f} | "
                         f"{100 * s.pck_px[8.0]:.1f} |")  # fmt: skip
        return "\n".join(lines) + "\n"
    head = " | ".join(f"mAP_4,8 {c}" for c in columns) + " | " + " | ".join(f"AKD {c}" for c in columns)
    lines = [f"| category | {head} |", "| --- " * (1 + 2 * len(columns)) + "|"]
    maps = " | ".join(f"{100 * e.scores.map_4_8:.1f}" for e in evaluations)
    akds = " | ".join(f"{e.scores.akd_px:.1f}" for e in evaluations)
    lines.append(f"| {evaluations[0].category} | {maps} | {akds} |")
    return "\n".join(lines) + "\n"
