"""Training and evaluation samples from COCO keypoint folders: the masked image seen through one affine (the
crop, then the augmentation when training) at the network's input size, and Gaussian targets of the visible
keypoints. The same affine maps predictions back to the image's pixels, where the metrics are measured."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch

from .coco import ANNOTATIONS, VISIBLE, LabelledImage, decode_mask, read_coco
from .config import AugmentConfig, DetectorConfig
from .imaging import (
    colour_jitter,
    compose,
    gaussian_heatmaps,
    input_affine,
    random_affine,
    random_patches,
    square_box,
    transform_points,
    warp,
)


@dataclass(frozen=True)
class Sample:
    image: np.ndarray  # (S, S, 3) uint8, what the network sees
    affine: np.ndarray  # (2, 3): image pixels -> input pixels
    label: LabelledImage


def load_rgb(path: Path) -> np.ndarray:
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise FileNotFoundError(f"{path}: not an image OpenCV can read")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def prepare(label: LabelledImage, images_dir: Path, config: DetectorConfig, rng: np.random.Generator | None = None,
            augment: AugmentConfig | None = None) -> Sample:  # fmt: skip
    """The network input of one labelled image: background masked out (when a mask is known), cropped (square
    around the mask, or the whole image), augmented when ``rng`` and ``augment`` are given."""
    rgb = load_rgb(Path(images_dir) / label.file_name)
    mask = decode_mask(label, images_dir)
    if mask is not None:
        rgb = rgb * mask[..., None].astype(np.uint8)
    full = (0.0, 0.0, float(rgb.shape[1]), float(rgb.shape[0]))
    box = square_box(mask, config.crop_margin) if config.crop == "mask" and mask is not None else full
    side = config.input_px
    affine = input_affine(box, side)
    if rng is not None and augment is not None:
        affine = compose(random_affine(rng, side, augment.rotation_deg, augment.translation, augment.scale), affine)
    image = warp(rgb, affine, side)
    if rng is not None and augment is not None:
        inside = warp(mask.astype(np.uint8), affine, side, nearest=True)[..., None] if mask is not None else 1
        image = colour_jitter(image, rng, augment.brightness, augment.contrast, augment.saturation, augment.hue_deg)
        image = random_patches(image * inside, rng, augment.patches, augment.patch_size)
    return Sample(image, affine, label)


def targets(sample: Sample, config: DetectorConfig) -> np.ndarray:
    """(K, S, S) Gaussian targets of the visible keypoints that stay inside the input."""
    points = transform_points(sample.affine, sample.label.points)
    side = config.input_px
    inside = (points >= 0).all(axis=1) & (points < side).all(axis=1)
    return gaussian_heatmaps(points, (sample.label.flags == VISIBLE) & inside, side, config.sigma_px)


def to_tensor(image: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.ascontiguousarray(image)).permute(2, 0, 1).float().div_(255.0)


class KeypointFolders(torch.utils.data.Dataset):
    """Every labelled image of one or more COCO folders (``annotations.json`` + images), one category."""

    def __init__(self, folders: list[Path], config: DetectorConfig, augment: AugmentConfig | None = None,
                 seed: int = 0):  # fmt: skip
        self.config, self.augment, self.seed = config, augment, seed
        self.items: list[tuple[Path, LabelledImage]] = []
        for folder in folders:
            folder = Path(folder)
            self.items += [(folder, label) for label in read_coco(folder / ANNOTATIONS)]
        categories = sorted({label.category for _, label in self.items})
        if len(categories) != 1:
            raise ValueError(f"a detector learns one category; {[str(f) for f in folders]} hold {categories}")
        self.category, self.names = categories[0], self.items[0][1].names
        self.epoch = 0

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, index: int) -> tuple[torch.Tensor, torch.Tensor]:
        folder, label = self.items[index]
        rng = np.random.default_rng([self.seed, self.epoch, index]) if self.augment is not None else None
        sample = prepare(label, folder, self.config, rng, self.augment)
        return to_tensor(sample.image), torch.from_numpy(targets(sample, self.config))
