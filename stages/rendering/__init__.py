"""Headless rendering: pinhole camera, scene config, moderngl/EGL rasterizer, projection with visibility."""

from .camera import PinholeCamera, head_camera
from .projection import Projection, project_points
from .renderer import GripperPose, Renderer, RendererUnavailable, RenderResult, rasterize_in_calling_thread
from .scene import Background, Light, Scene, Table

__all__ = [
    "Background", "GripperPose", "Light", "PinholeCamera", "Projection", "Renderer", "RendererUnavailable",
    "RenderResult", "Scene", "Table", "head_camera", "project_points", "rasterize_in_calling_thread",
]  # fmt: skip
