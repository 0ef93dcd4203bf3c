"""The data and provider interfaces of the texturing stage (the paper's LLM -> text-to-image -> VLM filter).

Three provider roles, each with an offline default and networked/model-backed alternatives:

- a :class:`Describer` writes a fabric description for a garment category (the paper's LLM),
- a :class:`Painter` turns a description into a texture atlas image (the paper's text-to-image model),
- a :class:`Judge` scores renders of K candidate textures on one mesh (the paper's VLM filter).

Atlas convention (shared with ``stages.garments.mesh``): a square RGB image over UV [0, 1]^2, the front layer in
the left half (u < 0.5), the back layer in the right half, mirrored so that a print reads right from behind.
Image row 0 is v = 1 (PIL's top row), as in OBJ/glTF.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Protocol, Sequence

import numpy as np
from PIL import Image

from stages.garments.keypoints import Category
from stages.garments.mesh import GarmentMesh


class ProviderError(RuntimeError):
    """A provider failed for one item after its retries; the message names the provider and the cause."""

    def __init__(self, provider: str, message: str):
        super().__init__(f"{provider}: {message}")
        self.provider = provider


@dataclass(frozen=True)
class TextureDescription:
    """What a texture should look like. ``prompt`` is the full text a text-to-image model receives.

    Structured fields are filled by the offline grammar; an LLM provider may fill only ``prompt`` (and leave
    ``pattern="free"``). Painters that cannot read free text (the procedural one) use the structured fields.
    """

    category: str
    prompt: str
    pattern: str = "free"  # solid | stripes | checks | plaid | dots | heather | gradient | free
    palette: tuple[str, ...] = ()  # "#rrggbb" colours, main colour first
    scale_m: float | None = None  # pattern period on the garment, metres (stripe pitch, dot spacing...)
    motif: str | None = None  # a print or logo on the front: e.g. "circle", "star", "band", "text"
    material: str = "cotton"  # cotton | denim | knit | linen | fleece | polyester ...

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> "TextureDescription":
        data = json.loads(text)
        data["palette"] = tuple(data.get("palette", ()))
        return cls(**data)


class Describer(Protocol):
    name: str  # recorded in the manifest, e.g. "grammar-1" or "openai-chat:llama3"

    def describe(self, category: Category, seed: int) -> TextureDescription: ...


class Painter(Protocol):
    name: str

    def paint(self, description: TextureDescription, seed: int, size_px: int) -> Image.Image:
        """A ``size_px`` x ``size_px`` RGB atlas image for ``description`` (see the module docstring)."""
        ...


@dataclass(frozen=True)
class CandidateView:
    """One candidate texture as a judge sees it: its atlas, a render of it on the mesh, and the render's mask."""

    texture: Image.Image  # the atlas
    render: Image.Image  # RGB render of the textured garment on the table (head camera)
    mask: np.ndarray  # (H, W) bool, garment pixels of ``render``
    description: TextureDescription


@dataclass(frozen=True)
class JudgeContext:
    """What every candidate of one garment shares."""

    mesh: GarmentMesh
    category: str
    extra: dict = field(default_factory=dict)


class Judge(Protocol):
    name: str

    def score(self, candidates: Sequence[CandidateView], context: JudgeContext) -> list[float]:
        """One score in [0, 100] per candidate (higher is a more realistic garment texture).

        Raises :class:`ProviderError` when no complete set of scores could be obtained.
        """
        ...
