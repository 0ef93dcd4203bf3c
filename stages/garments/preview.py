"""Preview pictures of garment meshes: each layer's triangulation coloured by part, seams, openings, keypoints."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .mesh import BACK, FRONT, GarmentMesh

_PART_COLOURS = [(225, 225, 232), (190, 215, 240), (200, 235, 200), (245, 215, 180), (230, 200, 235)]
_SEAM = (210, 40, 40)
_OPEN = (40, 90, 210)
_WIRE = (150, 150, 160)
_SHIFT_BITS = 4  # sub-pixel precision of the OpenCV drawing calls
_LINE = {"lineType": cv2.LINE_8, "shift": _SHIFT_BITS}  # no anti-aliasing: colours stay exact, as PIL drew them


def render_preview(mesh: GarmentMesh, panel_px: int = 420, labels: bool = True) -> Image.Image:
    """Front and back layer side by side, seen from above (the back as if the front were transparent).

    The thousands of triangles, seams and dots are drawn by OpenCV, one call per colour (PIL, one call per
    triangle, took 3-4x as long); the text is PIL's, which has fonts and anchors."""
    xy = mesh.vertices[:, :2]
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    margin = 0.06 * panel_px
    scale = (panel_px - 2 * margin) / float((hi - lo).max())
    canvas = np.full((panel_px + int(margin), 2 * panel_px, 3), 255, dtype=np.uint8)

    def to_px(points: np.ndarray, panel: int) -> np.ndarray:
        centre = (lo + hi) / 2
        px = (points - centre) * scale * (1, -1) + panel_px / 2
        return px + (panel * panel_px, margin / 2)

    dots: list[tuple[str, np.ndarray, int]] = []  # (name, pixel, panel) of each keypoint drawn
    for panel, layer in enumerate((FRONT, BACK)):
        faces = mesh.faces[mesh.face_layer == layer]
        parts = mesh.face_part[mesh.face_layer == layer]
        corners = _fixed_point(to_px(xy[faces.reshape(-1)], panel).reshape(-1, 3, 2))
        for part in np.unique(parts):
            cv2.fillPoly(canvas, list(corners[parts == part]), _PART_COLOURS[part % len(_PART_COLOURS)], **_LINE)
        cv2.polylines(canvas, list(corners), True, _WIRE, 1, **_LINE)
        in_layer = np.zeros(len(xy), dtype=bool)
        in_layer[faces.ravel()] = True
        for edges, colour in ((mesh.seam_edges, _SEAM), (mesh.open_edges, _OPEN)):
            if len(drawn := edges[in_layer[edges].all(axis=1)]):
                segments = _fixed_point(to_px(xy[drawn.reshape(-1)], panel).reshape(-1, 2, 2))
                cv2.polylines(canvas, list(segments), False, colour, 2, **_LINE)  # PIL's width 3 looks like this
        for name, ids in mesh.keypoint_vertices.items():
            if ids := [i for i in ids if in_layer[i]]:
                dots.append((name, to_px(xy[ids[0]], panel), panel))
    for _, centre, _ in dots:
        cv2.circle(canvas, tuple(_fixed_point(centre)), 4 << _SHIFT_BITS, (0, 0, 0), -1, **_LINE)

    image = Image.fromarray(canvas)
    draw = ImageDraw.Draw(image)
    font = ImageFont.load_default(size=max(9, panel_px // 42))
    if labels:  # labels point away from the centre line so they stay inside the panel
        for name, (x, y), panel in dots:
            right = x > (panel + 0.5) * panel_px
            draw.text((x - 6 if right else x + 6, y), name, fill="black", font=font, anchor="rm" if right else "lm")
    for panel, layer in enumerate((FRONT, BACK)):
        title = f"{mesh.template} - {'front' if layer == FRONT else 'back'} layer"
        draw.text((panel * panel_px + 6, 4), title, fill="black", font=font)
    legend = f"{len(mesh.vertices)} vertices, {len(mesh.faces)} faces   red: seams   blue: openings"
    draw.text((6, panel_px + margin / 2 - 14), legend, fill="black", font=font)
    return image


def _fixed_point(px: np.ndarray) -> np.ndarray:
    """Pixel coordinates as OpenCV's fixed-point integers (``_SHIFT_BITS`` fractional bits): sub-pixel exact."""
    return np.round(np.asarray(px) * (1 << _SHIFT_BITS)).astype(np.int32)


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
