"""What surrounds the garment in a render: background, table, light, gripper looks. Plain typed config."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from PIL import Image

RGB = tuple[float, float, float]  # linear-ish colour components in [0, 1]


def _check_rgb(name: str, rgb: RGB) -> None:
    if len(rgb) != 3 or not all(0.0 <= c <= 1.0 for c in rgb):
        raise ValueError(f"{name}: {rgb} must be three components in [0, 1]")


@dataclass(frozen=True)
class Background:
    """``plain``: one colour; ``procedural``: a seeded vertical gradient with soft noise (a room-ish blur);
    ``image``: a picture file stretched over the frame."""

    kind: Literal["plain", "procedural", "image"] = "plain"
    colour: RGB = (0.18, 0.19, 0.21)
    image_path: Path | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        _check_rgb("background.colour", self.colour)
        if self.kind == "image" and (self.image_path is None or not Path(self.image_path).is_file()):
            raise ValueError(f"background.image_path: {self.image_path} is not a file")

    def image(self, width_px: int = 256, height_px: int = 192) -> Image.Image:
        if self.kind == "image":
            return Image.open(self.image_path).convert("RGB")
        base = np.array(self.colour, dtype=np.float32)
        if self.kind == "plain":
            return Image.fromarray(np.uint8(np.broadcast_to(base * 255, (2, 2, 3))))
        rng = np.random.default_rng(self.seed)
        top = np.clip(base * rng.uniform(1.1, 1.6) + rng.uniform(-0.05, 0.05, 3), 0, 1)
        rows = np.linspace(0, 1, height_px, dtype=np.float32)[:, None, None]
        img = top * (1 - rows) + base * rows
        low = rng.normal(0, 0.04, (height_px // 16 + 1, width_px // 16 + 1, 1)).astype(np.float32)
        img = img + np.kron(low, np.ones((16, 16, 1), np.float32))[:height_px, :width_px]
        return Image.fromarray(np.uint8(np.clip(img, 0, 1) * 255))


@dataclass(frozen=True)
class Table:
    """The plane z = 0, a square of ``size_m`` centred at the origin, with a fine seeded grain."""

    colour: RGB = (0.62, 0.60, 0.57)
    size_m: float = 3.0
    grain: float = 0.04  # amplitude of the brightness noise, 0 for a flat colour
    seed: int = 0

    def __post_init__(self) -> None:
        _check_rgb("table.colour", self.colour)
        if self.size_m <= 0:
            raise ValueError(f"table.size_m: {self.size_m} must be positive")

    def image(self, size_px: int = 256) -> Image.Image:
        rng = np.random.default_rng(self.seed)
        noise = rng.normal(0, self.grain, (size_px, size_px, 1)).astype(np.float32)
        img = np.array(self.colour, np.float32) * (1 + noise)
        return Image.fromarray(np.uint8(np.clip(img, 0, 1) * 255))


@dataclass(frozen=True)
class Light:
    """One directional light plus ambient; the cloth is lit from both sides (two-sided Lambert)."""

    direction: tuple[float, float, float] = (0.3, -0.4, -1.0)  # the way the light travels, world frame
    intensity: float = 0.75
    ambient: float = 0.35

    def __post_init__(self) -> None:
        if np.linalg.norm(self.direction) < 1e-9:
            raise ValueError("light.direction must be non-zero")
        if self.intensity < 0 or self.ambient < 0:
            raise ValueError("light.intensity and light.ambient must be non-negative")


@dataclass(frozen=True)
class Scene:
    background: Background = field(default_factory=Background)
    table: Table = field(default_factory=Table)
    light: Light = field(default_factory=Light)
    gripper_colour: RGB = (0.15, 0.15, 0.17)
    inside_shade: float = 0.8  # the inner side of the fabric (seen through openings) is a bit darker
    # The fabric's inside can only be seen through an opening (neck, cuffs, hem): faces farther than this from
    # every open edge in the flat rest layout are drawn one-sided, which spares llvmpipe most of the hidden
    # layer's triangles. None: every face two-sided.
    inside_visible_within_m: float | None = 0.1
    # Skip every triangle whose outside faces away from the camera, near openings too: the inside seen through
    # them is lost. Halves the triangles.
    cull_inside: bool = False

    def __post_init__(self) -> None:
        if self.inside_visible_within_m is not None and not self.inside_visible_within_m > 0:
            raise ValueError("scene.inside_visible_within_m must be positive (or None: every face two-sided)")
