"""Image operations of the detector, all OpenCV: the affine from an image to the network input (crop,
augmentation), Gaussian heatmap targets, colour jitter, random patches, 3x3 peak finding, overlays.

Coordinates are continuous pixels, x right and y down, pixel ``k`` covering ``[k, k + 1)`` (a pixel centre is at
``k + 0.5``), as :func:`stages.rendering.project_points` and the COCO files use them. OpenCV's warps address
pixel centres by integers, so an affine ``A`` on continuous coordinates is handed to OpenCV as
``T(-0.5) A T(+0.5)`` (:func:`warp`).
"""

from __future__ import annotations

import cv2
import numpy as np


def _h(affine: np.ndarray) -> np.ndarray:
    return np.vstack([affine, [0.0, 0.0, 1.0]])


def input_affine(box_xywh: tuple[float, float, float, float], side_px: int) -> np.ndarray:
    """The 2x3 affine that maps the box (x, y, w, h) of an image onto a ``side_px`` square (axes scaled apart)."""
    x, y, w, h = box_xywh
    return np.array([[side_px / w, 0.0, -x * side_px / w], [0.0, side_px / h, -y * side_px / h]])


def square_box(mask: np.ndarray, margin: float) -> tuple[float, float, float, float]:
    """A square around the mask's bounding box, ``margin`` of its side added on each side; the whole image when the
    mask is empty."""
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return 0.0, 0.0, float(mask.shape[1]), float(mask.shape[0])
    x0, x1, y0, y1 = xs.min(), xs.max() + 1.0, ys.min(), ys.max() + 1.0
    side = max(x1 - x0, y1 - y0) * (1 + 2 * margin)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    return float(cx - side / 2), float(cy - side / 2), float(side), float(side)


def random_affine(rng: np.random.Generator, side_px: int, rotation_deg: float, translation: float,
                  scale: tuple[float, float]) -> np.ndarray:  # fmt: skip
    """A rotation and scaling about the input's centre, then a shift: the geometric augmentation (2x3)."""
    centre = (side_px / 2, side_px / 2)
    rot = cv2.getRotationMatrix2D(centre, float(rng.uniform(-rotation_deg, rotation_deg)), float(rng.uniform(*scale)))
    rot[:, 2] += rng.uniform(-translation, translation, 2) * side_px
    return rot


def compose(outer: np.ndarray, inner: np.ndarray) -> np.ndarray:
    """``outer`` after ``inner``, both 2x3."""
    return (_h(outer) @ _h(inner))[:2]


def invert(affine: np.ndarray) -> np.ndarray:
    return np.linalg.inv(_h(affine))[:2]


def transform_points(affine: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(N, 2) continuous pixel coordinates through a 2x3 affine."""
    pts = np.asarray(points, np.float64).reshape(-1, 2)
    return pts @ affine[:, :2].T + affine[:, 2]


def warp(image: np.ndarray, affine: np.ndarray, side_px: int, nearest: bool = False) -> np.ndarray:
    """``image`` seen through ``affine`` (continuous coordinates) on a ``side_px`` square, zeros outside."""
    centres = compose(compose(np.array([[1.0, 0, -0.5], [0, 1.0, -0.5]]), affine), np.array([[1.0, 0, 0.5],
                                                                                            [0, 1.0, 0.5]]))
    flags = cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR
    return cv2.warpAffine(image, centres, (side_px, side_px), flags=flags, borderMode=cv2.BORDER_CONSTANT)


def gaussian_heatmaps(points: np.ndarray, present: np.ndarray, side_px: int, sigma_px: float) -> np.ndarray:
    """(K, side, side) float32 targets: a unit-peak Gaussian of ``sigma_px`` at each present point (continuous
    heatmap coordinates), zeros for the others."""
    grid = np.arange(side_px, dtype=np.float32) + 0.5
    out = np.zeros((len(points), side_px, side_px), np.float32)
    for k, ((x, y), keep) in enumerate(zip(points, present)):
        if keep:
            gx = np.exp(-((grid - x) ** 2) / (2 * sigma_px**2))
            gy = np.exp(-((grid - y) ** 2) / (2 * sigma_px**2))
            out[k] = np.outer(gy, gx)
    return out


def peaks(heatmap: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """Local maxima of a 2-D heatmap in a 3x3 window (cv2.dilate) above ``threshold``: their continuous
    coordinates (N, 2) at pixel centres and their values (N,), strongest first."""
    dilated = cv2.dilate(heatmap.astype(np.float32), np.ones((3, 3), np.uint8))
    rows, cols = np.nonzero((heatmap >= dilated) & (heatmap > threshold))
    values = heatmap[rows, cols]
    order = np.argsort(-values, kind="stable")
    return np.column_stack([cols[order] + 0.5, rows[order] + 0.5]).astype(np.float64), values[order]


def strongest_peaks(heatmaps: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """Per channel of (K, H, W) heatmaps its strongest peak: coordinates (K, 2) (NaN where none) and scores (K,)
    (0 where none)."""
    points, scores = np.full((len(heatmaps), 2), np.nan), np.zeros(len(heatmaps))
    for k, heatmap in enumerate(heatmaps):
        found, values = peaks(heatmap, threshold)
        if len(values):
            points[k], scores[k] = found[0], values[0]
    return points, scores


def colour_jitter(rgb: np.ndarray, rng: np.random.Generator, brightness: float, contrast: float, saturation: float,
                  hue_deg: float) -> np.ndarray:  # fmt: skip
    """Random brightness, contrast, saturation and hue of a uint8 RGB image."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV).astype(np.float32)
    hsv[..., 0] = (hsv[..., 0] + rng.uniform(-hue_deg, hue_deg) / 2) % 180  # OpenCV's hue is degrees / 2
    hsv[..., 1] *= rng.uniform(1 - saturation, 1 + saturation)
    out = cv2.cvtColor(np.clip(hsv, 0, 255).astype(np.uint8), cv2.COLOR_HSV2RGB).astype(np.float32)
    mean = out.mean()
    out = (out - mean) * rng.uniform(1 - contrast, 1 + contrast) + mean
    out *= rng.uniform(1 - brightness, 1 + brightness)
    return np.clip(out, 0, 255).astype(np.uint8)


def random_patches(rgb: np.ndarray, rng: np.random.Generator, count: int, max_side: float) -> np.ndarray:
    """Up to ``count`` filled rectangles of random colour (occluders the labels ignore), sides up to
    ``max_side`` of the image side."""
    out = rgb.copy()
    h, w = rgb.shape[:2]
    for _ in range(int(rng.integers(0, count + 1))):
        pw, ph = (rng.uniform(0.2, 1.0, 2) * max_side * np.array([w, h])).astype(int) + 1
        x, y = int(rng.integers(0, max(w - pw, 1))), int(rng.integers(0, max(h - ph, 1)))
        cv2.rectangle(out, (x, y), (x + pw, y + ph), tuple(int(c) for c in rng.integers(0, 256, 3)), thickness=-1)
    return out


def draw_keypoints(rgb: np.ndarray, points: np.ndarray, names: list[str], colour: tuple[int, int, int],
                   labels: bool = True, radius_px: int = 4, cross: bool = False) -> np.ndarray:  # fmt: skip
    """``rgb`` with a circle (or a cross) per finite point and, with ``labels``, its name beside it."""
    out = np.ascontiguousarray(rgb).copy()
    for (x, y), name in zip(points, names):
        if not np.isfinite(x) or not np.isfinite(y):
            continue
        centre = (round(x - 0.5), round(y - 0.5))
        if cross:
            cv2.drawMarker(out, centre, colour, cv2.MARKER_TILTED_CROSS, 2 * radius_px + 2, 2, cv2.LINE_AA)
        else:
            cv2.circle(out, centre, radius_px, colour, 2, cv2.LINE_AA)
        if labels:
            cv2.putText(out, name, (centre[0] + radius_px + 2, centre[1] - radius_px), cv2.FONT_HERSHEY_SIMPLEX, 0.35,
                        colour, 1, cv2.LINE_AA)  # fmt: skip
    return out


def tile(images: list[np.ndarray], columns: int, tile_px: int) -> np.ndarray:
    """Images side by side on a grid, each fitted into a ``tile_px`` square (aspect kept, black bars)."""
    rows = -(-len(images) // columns)
    grid = np.zeros((rows * tile_px, columns * tile_px, 3), np.uint8)
    for i, image in enumerate(images):
        h, w = image.shape[:2]
        f = tile_px / max(h, w)
        small = cv2.resize(image, (max(1, round(w * f)), max(1, round(h * f))), interpolation=cv2.INTER_AREA)
        r, c = divmod(i, columns)
        y, x = r * tile_px + (tile_px - small.shape[0]) // 2, c * tile_px + (tile_px - small.shape[1]) // 2
        grid[y : y + small.shape[0], x : x + small.shape[1]] = small
    return grid
