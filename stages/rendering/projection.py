"""2D projections of 3D points with a visibility flag from a depth test against a rendered depth map."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .camera import PinholeCamera


@dataclass(frozen=True)
class Projection:
    pixels: np.ndarray  # (N, 2) float, x right / y down, pixel centres at +0.5
    depth_m: np.ndarray  # (N,) along the optical axis
    in_frame: np.ndarray  # (N,) bool: in front of the camera and inside the image
    visible: np.ndarray  # (N,) bool: in frame and not hidden behind other rendered geometry


def project_points(
    camera: PinholeCamera, points_m: np.ndarray, depth_map_m: np.ndarray, tolerance_m: float = 0.006
) -> Projection:
    """Project ``points_m`` and flag those whose depth is within ``tolerance_m`` of the rendered surface at their
    pixel. The tolerance absorbs depth-buffer quantisation and the surface between vertices; a point under
    another layer of cloth (about 5 mm away in our meshes) or under a fold is hidden."""
    if depth_map_m.shape != (camera.height_px, camera.width_px):
        raise ValueError(f"depth map shape {depth_map_m.shape} does not match the camera's image size")
    pixels, depth = camera.project(points_m)
    with np.errstate(invalid="ignore"):
        col, row = np.floor(pixels[:, 0]), np.floor(pixels[:, 1])
        in_frame = (depth > camera.near_m) & (col >= 0) & (col < camera.width_px) & (row >= 0) & (row < camera.height_px)
    visible = np.zeros(len(depth), dtype=bool)
    r, c = row[in_frame].astype(int), col[in_frame].astype(int)
    visible[in_frame] = depth[in_frame] <= depth_map_m[r, c] + tolerance_m
    return Projection(pixels, depth, in_frame, visible)
