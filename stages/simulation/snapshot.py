"""Quick pictures of simulation states (top and side views) until the real renderer exists."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

_FRONT, _BACK = np.array([70, 120, 200]), np.array([225, 140, 60])


def snapshot(vertices: np.ndarray, faces: np.ndarray, face_layer: np.ndarray, size_px: int = 360,
             extent_m: float = 0.9, grippers: list[np.ndarray] | None = None) -> Image.Image:  # fmt: skip
    """Top view (left) and side view (right) of a cloth state; faces painted far-to-near, front layer blue."""
    image = Image.new("RGB", (2 * size_px, size_px), (245, 245, 240))
    draw = ImageDraw.Draw(image)
    scale = size_px / (2 * extent_m)
    tris = vertices[faces]
    z_span = max(float(np.ptp(vertices[:, 2])), 1e-3)
    for panel, (u, v, depth) in enumerate(((0, 1, 2), (0, 2, 1))):
        order = np.argsort(tris[:, :, depth].mean(axis=1) * (1 if depth == 2 else -1))
        for f in order:
            tri = tris[f]
            shade = 0.6 + 0.4 * (tri[:, 2].mean() - vertices[:, 2].min()) / z_span
            colour = tuple(int(c) for c in (_FRONT if face_layer[f] > 0 else _BACK) * shade)
            px = [(panel * size_px + size_px / 2 + p[u] * scale, size_px * (0.5 if v == 1 else 0.9) - p[v] * scale)
                  for p in tri]  # fmt: skip
            draw.polygon(px, fill=colour)
        for tip in grippers or []:
            x, y = panel * size_px + size_px / 2 + tip[u] * scale, size_px * (0.5 if v == 1 else 0.9) - tip[v] * scale
            draw.ellipse([x - 5, y - 5, x + 5, y + 5], outline="black", width=2)
    draw.line([(size_px, 0), (size_px, size_px)], fill="gray")
    draw.text((6, 4), "top", fill="black")
    draw.text((size_px + 6, 4), "side (table at the bottom line)", fill="black")
    return image
