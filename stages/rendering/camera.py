"""Pinhole camera: intrinsics in pixels, pose as camera-to-world, OpenCV axes (x right, y down, z forward).

The same object projects points in numpy (keypoint labels, visibility) and gives the OpenGL matrices the
rasterizer uses, so a projected keypoint and the rendered pixel agree by construction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# OpenCV camera axes -> OpenGL camera axes (y up, looking down -z).
_CV_TO_GL = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True, eq=False)
class PinholeCamera:
    width_px: int
    height_px: int
    fx_px: float
    fy_px: float
    cx_px: float  # principal point, pixels from the left edge of the image
    cy_px: float  # principal point, pixels from the top edge
    cam_to_world: np.ndarray  # (4, 4) rigid transform, metres
    near_m: float = 0.05
    far_m: float = 10.0

    def __post_init__(self) -> None:
        if self.width_px < 1 or self.height_px < 1:
            raise ValueError(f"image size {self.width_px}x{self.height_px} must be positive")
        if self.fx_px <= 0 or self.fy_px <= 0:
            raise ValueError(f"focal lengths fx_px={self.fx_px}, fy_px={self.fy_px} must be positive")
        if not 0 < self.near_m < self.far_m:
            raise ValueError(f"clip range near_m={self.near_m}, far_m={self.far_m} must satisfy 0 < near < far")
        pose = np.asarray(self.cam_to_world, dtype=np.float64)
        if pose.shape != (4, 4) or not np.allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-6):
            raise ValueError("cam_to_world must be a 4x4 rigid transform")
        object.__setattr__(self, "cam_to_world", pose)

    @classmethod
    def look_at(
        cls, eye_m, target_m, width_px: int, height_px: int, hfov_deg: float, up=(0.0, 0.0, 1.0)
    ) -> "PinholeCamera":
        """A camera at ``eye_m`` looking at ``target_m`` with square pixels and a centred principal point."""
        eye, target = np.asarray(eye_m, float), np.asarray(target_m, float)
        forward = target - eye
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, np.asarray(up, float))
        if np.linalg.norm(right) < 1e-9:
            raise ValueError("look_at: the view direction is parallel to `up`")
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        pose = np.eye(4)
        pose[:3, :3] = np.column_stack([right, down, forward])
        pose[:3, 3] = eye
        f = 0.5 * width_px / math.tan(math.radians(hfov_deg) / 2)
        return cls(width_px, height_px, f, f, width_px / 2, height_px / 2, pose)

    @property
    def intrinsics(self) -> np.ndarray:
        """The 3x3 matrix K."""
        return np.array([[self.fx_px, 0, self.cx_px], [0, self.fy_px, self.cy_px], [0, 0, 1.0]])

    @property
    def world_to_cam(self) -> np.ndarray:
        rot, t = self.cam_to_world[:3, :3], self.cam_to_world[:3, 3]
        out = np.eye(4)
        out[:3, :3] = rot.T
        out[:3, 3] = -rot.T @ t
        return out

    def resized(self, width_px: int, height_px: int) -> "PinholeCamera":
        """The same view at another image size (intrinsics scaled)."""
        sx, sy = width_px / self.width_px, height_px / self.height_px
        return PinholeCamera(
            width_px, height_px, self.fx_px * sx, self.fy_px * sy, self.cx_px * sx, self.cy_px * sy,
            self.cam_to_world, self.near_m, self.far_m,
        )  # fmt: skip

    def project(self, points_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N, 2) (x right, y down; pixel centres at +0.5) and depth along the optical axis
        (N,), metres. Points behind the camera get NaN pixels."""
        pts = np.asarray(points_m, dtype=np.float64).reshape(-1, 3)
        cam = pts @ self.world_to_cam[:3, :3].T + self.world_to_cam[:3, 3]
        depth = cam[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.column_stack(
                [self.fx_px * cam[:, 0] / depth + self.cx_px, self.fy_px * cam[:, 1] / depth + self.cy_px]
            )
        px[depth <= 0] = np.nan
        return px, depth

    def gl_view(self) -> np.ndarray:
        """World -> OpenGL eye coordinates."""
        return _CV_TO_GL @ self.world_to_cam

    def gl_projection(self) -> np.ndarray:
        """OpenGL clip matrix matching the intrinsics exactly (image row 0 at the top of the framebuffer
        after the vertical flip done on readback)."""
        w, h, n, f = self.width_px, self.height_px, self.near_m, self.far_m
        return np.array(
            [
                [2 * self.fx_px / w, 0, 1 - 2 * self.cx_px / w, 0],
                [0, 2 * self.fy_px / h, 2 * self.cy_px / h - 1, 0],
                [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                [0, 0, -1, 0],
            ]
        )

    def linear_depth(self, ndc_depth: np.ndarray) -> np.ndarray:
        """Window depth in [0, 1] (as read from the depth buffer) -> metres along the axis; inf at the far plane."""
        n, f = self.near_m, self.far_m
        d = np.asarray(ndc_depth, dtype=np.float32)
        z = d * np.float32(-(f - n))  # z = n f / (f - d (f - n)), in place in float32 (a frame's worth of pixels)
        z += np.float32(f)
        with np.errstate(divide="ignore"):
            np.divide(np.float32(n * f), z, out=z)
        z[d >= 1.0] = np.inf
        return z


def head_camera(width_px: int = 480, height_px: int = 360) -> PinholeCamera:
    """The default head-mounted view: above and behind the robot's side of the table, looking down at the
    garment area (about 1.4 m x 1.1 m of table at the garment's distance)."""
    return PinholeCamera.look_at((0.0, -0.45, 1.0), (0.0, 0.05, 0.0), width_px, height_px, hfov_deg=65.0)
