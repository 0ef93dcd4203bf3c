"""Preview pictures of garment meshes: each layer's triangulation coloured by part, seams, openings, keypoints."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .mesh import BACK, FRONT, GarmentMesh

_PART_COLOURS = [(225, 225, 232), (190, 215, 240), (200, 235, 200), (245, 215, 180), (230, 200, 235)]
_SEAM = (210, 40, 40)
_OPEN = (40, 90, 210)
_WIRE = (150, 150, 160)


def render_preview(mesh: GarmentMesh, panel_px: int = 420, labels: bool = True) -> Image.Image:
    """Front and back layer side by side, seen from above (the back as if the front were transparent)."""
    xy = mesh.vertices[:, :2]
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    margin = 0.06 * panel_px
    scale = (panel_px - 2 * margin) / float((hi - lo).max())
    font = ImageFont.load_default(size=max(9, panel_px // 42))
    image = Image.new("RGB", (2 * panel_px, panel_px + int(margin)), "white")
    draw = ImageDraw.Draw(image)

    def to_px(points: np.ndarray, panel: int) -> np.ndarray:
        centre = (lo + hi) / 2
        px = (points - centre) * scale * (1, -1) + panel_px / 2
        return px + (panel * panel_px, margin / 2)

    for panel, layer in enumerate((FRONT, BACK)):
        faces = mesh.faces[mesh.face_layer == layer]
        parts = mesh.face_part[mesh.face_layer == layer]
        corners = to_px(xy[faces.reshape(-1)], panel).reshape(-1, 3, 2)
        for tri, part in zip(corners, parts):
            draw.polygon([tuple(p) for p in tri], fill=_PART_COLOURS[part % len(_PART_COLOURS)], outline=_WIRE)
        in_layer = np.zeros(len(xy), dtype=bool)
        in_layer[faces.ravel()] = True
        for edges, colour in ((mesh.seam_edges, _SEAM), (mesh.open_edges, _OPEN)):
            for a, b in edges:
                if in_layer[a] and in_layer[b]:
                    draw.line([tuple(to_px(xy[a], panel)), tuple(to_px(xy[b], panel))], fill=colour, width=3)
        for name, ids in mesh.keypoint_vertices.items():
            ids = [i for i in ids if in_layer[i]]
            if not ids:
                continue
            x, y = to_px(xy[ids[0]], panel)
            draw.ellipse([x - 4, y - 4, x + 4, y + 4], fill="black")
            if labels:  # labels point away from the centre line so they stay inside the panel
                right = x > (panel + 0.5) * panel_px
                draw.text((x - 6 if right else x + 6, y), name, fill="black", font=font, anchor="rm" if right else "lm")
        title = f"{mesh.template} - {'front' if layer == FRONT else 'back'} layer"
        draw.text((panel * panel_px + 6, 4), title, fill="black", font=font)
    legend = f"{len(mesh.vertices)} vertices, {len(mesh.faces)} faces   red: seams   blue: openings"
    draw.text((6, panel_px + margin / 2 - 14), legend, fill="black", font=font)
    return image


def preview_grid(images: Sequence[Image.Image], columns: int = 4, tile_px: int = 360) -> Image.Image:
    """Tile previews (each scaled to ``tile_px`` wide) into one picture."""
    if not images:
        raise ValueError("preview_grid needs at least one image")
    tiles = [im.resize((tile_px, round(im.height * tile_px / im.width)), Image.LANCZOS) for im in images]
    tile_h = max(t.height for t in tiles)
    columns = min(columns, len(tiles))
    rows = -(-len(tiles) // columns)
    grid = Image.new("RGB", (columns * tile_px, rows * tile_h), "white")
    for i, tile in enumerate(tiles):
        grid.paste(tile, ((i % columns) * tile_px, (i // columns) * tile_h))
    return grid


def save_png(image: Image.Image, path: Path) -> Path:
    image.save(path, format="PNG", optimize=True)
    return path
