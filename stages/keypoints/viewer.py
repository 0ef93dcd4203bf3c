"""A picture of a keypoint dataset's labels: a grid of samples with the visible keypoints as circles (named)
and the hidden ones as crosses."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from .coco import ANNOTATIONS, HIDDEN, VISIBLE, read_coco
from .data import load_rgb
from .imaging import draw_keypoints, tile

_VISIBLE, _HIDDEN = (60, 220, 60), (230, 40, 40)


def label_grid(folder: Path, out_png: Path, samples: int = 12, columns: int = 4, tile_px: int = 480,
               seed: int = 0) -> Path:  # fmt: skip
    """Draw ``samples`` images of the COCO folder ``folder`` (chosen with ``seed``) into ``out_png``."""
    labels = read_coco(Path(folder) / ANNOTATIONS)
    if not labels:
        raise ValueError(f"{folder}: no labelled image")
    rng = np.random.default_rng(seed)
    chosen = sorted(rng.choice(len(labels), size=min(samples, len(labels)), replace=False))
    tiles = []
    for i in chosen:
        label = labels[i]
        image = load_rgb(Path(folder) / label.file_name)
        for flag, colour, cross in ((VISIBLE, _VISIBLE, False), (HIDDEN, _HIDDEN, True)):
            points = np.where((label.flags == flag)[:, None], label.points, np.nan)
            image = draw_keypoints(image, points, label.names, colour, labels=not cross, cross=cross)
        tiles.append(image)
    out_png = Path(out_png)
    out_png.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out_png), cv2.cvtColor(tile(tiles, columns, tile_px), cv2.COLOR_RGB2BGR))
    return out_png
