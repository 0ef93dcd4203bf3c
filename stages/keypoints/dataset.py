"""A synthetic keypoint dataset: capture episodes fanned out as demonstrations are (spawned workers or Ray; the
workers write the images and masks and return their labels), the labels gathered into one COCO keypoints file
(``annotations.json``) beside ``images/`` (JPEG) and ``masks/`` (PNG), plus ``dataset.json`` (what made it).

Deterministic given the seed: episode ``i`` uses garment ``i mod G`` and its own seed, and its images have the
ids ``i * per_episode ...``, whichever worker runs it.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from stages.executor import POOL, Executor, fan_out
from stages.garments.io import load_garment
from storage.atomic import atomic_path

from .capture import CaptureTask, capture_worker
from .coco import ANNOTATIONS, VISIBLE, coco_category, write_coco
from .config import CaptureConfig

DATASET_JSON = "dataset.json"
#: part of every keypoint dataset's id: bumped when the same settings would capture other images
KEYPOINT_DATA_CODE_VERSION = "keypoint-data-1"


@dataclass(frozen=True)
class DatasetRequest:
    garments: list[tuple[str, str]]  # (garment id, folder), one category, used round robin
    images: int
    config: CaptureConfig = field(default_factory=CaptureConfig)
    seed: int = 0
    workers: int = 1
    skeleton: list[tuple[str, str]] = field(default_factory=list)  # keypoint name pairs (the template's edges)
    executor: Executor = POOL  # where the captures run: the spawned pool, or Ray


@dataclass(frozen=True)
class DatasetSummary:
    out: Path
    images: int
    garments: int
    category: str
    visible_fraction: float  # of all keypoint labels
    hidden_fraction: float
    seconds: float
    sim_seconds: float  # summed over workers
    render_seconds: float

    @property
    def images_per_second(self) -> float:
        return self.images / self.seconds if self.seconds else 0.0


def episode_seed(base_seed: int, index: int) -> int:
    return int(np.random.SeedSequence([base_seed, index, 0x6B9]).generate_state(1)[0])


def make_keypoint_dataset(out: Path, request: DatasetRequest, progress: bool = False,
                          info: dict | None = None) -> DatasetSummary:  # fmt: skip
    """Capture ``request.images`` labelled images into ``out`` (a new or emptied folder's content is replaced)."""
    if not request.garments:
        raise ValueError("a keypoint dataset needs at least one garment")
    out = Path(out)
    (out / "images").mkdir(parents=True, exist_ok=True)
    (out / "masks").mkdir(exist_ok=True)
    categories = sorted({load_garment(folder).category for _, folder in request.garments})
    if len(categories) != 1:
        raise ValueError(f"a keypoint dataset holds one garment category, got {categories}")
    cfg = request.config
    per_episode = (cfg.folds_per_garment + 1) * cfg.views_per_state
    tasks = []
    for i in range(-(-request.images // per_episode)):
        gid, folder = request.garments[i % len(request.garments)]
        count = min(per_episode, request.images - i * per_episode)
        tasks.append(CaptureTask(gid, folder, episode_seed(request.seed, i), i * per_episode, count, str(out), cfg))
    start = time.perf_counter()
    images, annotations, sim_s, render_s = [], [], 0.0, 0.0
    flags_all = []
    bar = tqdm(total=request.images, desc="keypoint images", unit="img", disable=not progress)
    outcomes = fan_out(capture_worker, tasks, request.workers, request.executor)
    try:
        for outcome in outcomes:
            sim_s, render_s = sim_s + outcome.sim_seconds, render_s + outcome.render_seconds
            for im in outcome.images:
                images.append({
                    "id": im.image_id, "file_name": im.file_name, "width": cfg.width_px, "height": cfg.height_px,
                    "mask_file": im.mask_file, "garment_id": im.garment_id, "state": im.state, "view": im.view,
                    "flipped": im.flipped, "camera": im.camera,
                })  # fmt: skip
                annotations.append(im.annotation)
                flags_all.append(im.flags)
            bar.update(len(outcome.images))
            bar.set_postfix(img_per_s=f"{len(images) / (time.perf_counter() - start):.2f}")
    finally:
        outcomes.close()
        bar.close()
    seconds = time.perf_counter() - start
    category = categories[0]
    meta = {"description": "FoldNet synthetic garment keypoints", "category": category, "seed": request.seed,
            "code_version": KEYPOINT_DATA_CODE_VERSION, "capture": cfg.model_dump(mode="json")} | (info or {})
    write_coco(out / ANNOTATIONS, images, annotations, [coco_category(category, request.skeleton)], meta)
    flags = np.concatenate(flags_all) if flags_all else np.zeros(0)
    summary = DatasetSummary(
        out=out, images=len(images), garments=len({g for g, _ in request.garments}), category=category,
        visible_fraction=float(np.mean(flags == VISIBLE)) if len(flags) else 0.0,
        hidden_fraction=float(np.mean(flags == 1)) if len(flags) else 0.0, seconds=seconds, sim_seconds=sim_s,
        render_seconds=render_s,
    )  # fmt: skip
    record = meta | {"garment_ids": sorted({g for g, _ in request.garments}), "images": summary.images,
                     "visible_fraction": summary.visible_fraction, "hidden_fraction": summary.hidden_fraction,
                     "seconds": seconds, "images_per_second": summary.images_per_second}  # fmt: skip
    with atomic_path(out / DATASET_JSON) as tmp:
        tmp.write_text(json.dumps(record, indent=1))
    return summary
