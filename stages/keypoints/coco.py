"""COCO keypoints, the exchange format of keypoint datasets (aRTF's and most keypoint tools read it).

One COCO category per garment category, its ``keypoints`` the category's detector channels in channel order
(:data:`stages.garments.keypoints.DETECTOR_CHANNELS`) and its ``skeleton`` the template's border edges between
them (1-based, as COCO counts). One annotation per image: ``keypoints`` as ``[x, y, v] * K`` in continuous pixel
coordinates with COCO's flags: 2 labelled and visible, 1 labelled but hidden (by the garment itself or a
gripper, decided by the depth test), 0 not labelled (out of frame; x = y = 0). ``segmentation`` is the garment
mask as COCO RLE, ``bbox`` its box.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from storage.atomic import atomic_path

ANNOTATIONS = "annotations.json"
VISIBLE, HIDDEN, UNLABELLED = 2, 1, 0
CATEGORY_IDS = {c.value: i + 1 for i, c in enumerate(Category)}  # stable: the enum's order


def coco_category(category: str, skeleton_names: list[tuple[str, str]] = ()) -> dict:
    names = list(DETECTOR_CHANNELS[Category(category)])
    skeleton = sorted({tuple(sorted((names.index(a) + 1, names.index(b) + 1))) for a, b in skeleton_names
                       if a in names and b in names})  # fmt: skip
    return {"id": CATEGORY_IDS[category], "name": category, "supercategory": "garment", "keypoints": names,
            "skeleton": [list(pair) for pair in skeleton]}  # fmt: skip


def template_skeleton(template) -> list[tuple[str, str]]:
    """The template's border edges as keypoint name pairs (a :class:`GarmentTemplate`)."""
    return [tuple(sorted(edge.key)) for edge in template.edges]


def mask_rle(mask: np.ndarray) -> dict:
    from pycocotools import mask as mask_utils

    rle = mask_utils.encode(np.asfortranarray(mask.astype(np.uint8)))
    return {"size": list(rle["size"]), "counts": rle["counts"].decode("ascii")}


def annotation(ann_id: int, image_id: int, category: str, pixels: np.ndarray, flags: np.ndarray,
               mask: np.ndarray) -> dict:  # fmt: skip
    """The COCO annotation of one garment: keypoints (K, 2) with flags (K,) and its mask."""
    triples = []
    for (x, y), v in zip(pixels, flags):
        triples += [0.0, 0.0, UNLABELLED] if v == UNLABELLED else [round(float(x), 2), round(float(y), 2), int(v)]
    ys, xs = np.nonzero(mask)
    bbox = [float(xs.min()), float(ys.min()), float(xs.max() - xs.min() + 1), float(ys.max() - ys.min() + 1)] \
        if len(xs) else [0.0, 0.0, 0.0, 0.0]  # fmt: skip
    return {
        "id": ann_id, "image_id": image_id, "category_id": CATEGORY_IDS[category], "keypoints": triples,
        "num_keypoints": int(np.count_nonzero(flags == VISIBLE)), "bbox": bbox, "area": float(mask.sum()),
        "iscrowd": 0, "segmentation": mask_rle(mask),
    }  # fmt: skip


def write_coco(path: Path, images: list[dict], annotations: list[dict], categories: list[dict],
               info: dict) -> None:  # fmt: skip
    with atomic_path(Path(path)) as tmp:
        tmp.write_text(json.dumps({"info": info, "images": images, "annotations": annotations,
                                   "categories": categories}))  # fmt: skip


@dataclass(frozen=True)
class LabelledImage:
    """One image's labels read back: ``points`` (K, 2) in the category's channel order, ``flags`` (K,)."""

    image_id: int
    file_name: str
    width_px: int
    height_px: int
    category: str
    names: list[str]
    points: np.ndarray
    flags: np.ndarray
    mask_file: str | None
    segmentation: dict | list | None
    extra: dict


def read_coco(path: Path) -> list[LabelledImage]:
    """Every annotated image of a COCO keypoints file (the first annotation of an image; FoldNet writes one). A
    category's keypoint names must be detector channel names of a known category, in any order: points are
    re-ordered to the channel order, absent channels come back unlabelled."""
    data = json.loads(Path(path).read_text())
    categories = {}
    for c in data["categories"]:
        name = c["name"]
        if name not in CATEGORY_IDS:
            raise ValueError(f"{path}: category {name!r} is not one of {sorted(CATEGORY_IDS)}")
        channels = list(DETECTOR_CHANNELS[Category(name)])
        unknown = sorted(set(c["keypoints"]) - set(channels))
        if unknown:
            raise ValueError(f"{path}: category {name!r} names keypoints {unknown} that are not its detector "
                             f"channels {channels}")  # fmt: skip
        categories[c["id"]] = (name, channels, c["keypoints"])
    images = {im["id"]: im for im in data["images"]}
    out, seen = [], set()
    for ann in data["annotations"]:
        if ann["image_id"] in seen:
            continue
        seen.add(ann["image_id"])
        name, channels, names = categories[ann["category_id"]]
        triples = np.asarray(ann["keypoints"], np.float64).reshape(-1, 3)
        points, flags = np.zeros((len(channels), 2)), np.zeros(len(channels), np.int64)
        for (x, y, v), kp in zip(triples, names):
            points[channels.index(kp)], flags[channels.index(kp)] = (x, y), int(v)
        im = images[ann["image_id"]]
        extra = {k: v for k, v in im.items() if k not in ("id", "file_name", "width", "height", "mask_file")}
        out.append(LabelledImage(
            image_id=im["id"], file_name=im["file_name"], width_px=im["width"], height_px=im["height"], category=name,
            names=channels, points=points, flags=flags, mask_file=im.get("mask_file"),
            segmentation=ann.get("segmentation"), extra=extra,
        ))  # fmt: skip
    return out


def decode_mask(label: LabelledImage, images_dir: Path) -> np.ndarray | None:
    """The garment mask of an image: its mask file, else the annotation's segmentation (RLE or polygons), else
    None (no mask known: nothing is masked out)."""
    import cv2

    if label.mask_file:
        return cv2.imread(str(Path(images_dir) / label.mask_file), cv2.IMREAD_GRAYSCALE) > 127
    seg = label.segmentation
    if not seg:
        return None
    from pycocotools import mask as mask_utils

    h, w = label.height_px, label.width_px
    if isinstance(seg, list):
        rle = mask_utils.merge(mask_utils.frPyObjects(seg, h, w))
    elif isinstance(seg["counts"], list):
        rle = mask_utils.frPyObjects(seg, h, w)
    else:
        rle = {"size": seg["size"], "counts": seg["counts"].encode("ascii")}
    return mask_utils.decode(rle).astype(bool)
