"""Textured garment files: a GLB with the atlas embedded (trimesh, Blender, any glTF viewer) next to the
welded simulation arrays and keypoint sidecar that our own stages load.

glTF has one uv per vertex, so the GLB splits seam vertices (one copy per layer, as the renderer draws them);
``corner_vertex`` in the npz maps each GLB vertex back to its welded simulation vertex.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image

from stages.garments.io import write_garment
from stages.garments.mesh import GarmentMesh
from stages.rendering.renderer import corner_table

GARMENT_GLB, TEXTURE_PNG, GLB_CORNERS = "garment.glb", "texture.png", "glb_corners.npz"
FAST_PNG = {"format": "PNG", "compress_level": 1}  # noisy fabric atlases: level 6 took 5x longer for ~10% less


def png_bytes(image: Image.Image) -> bytes:
    buf = io.BytesIO()
    image.save(buf, **FAST_PNG)
    return buf.getvalue()


class _EncodedPNG:
    """An image trimesh's glTF writer embeds as given: it would otherwise re-encode it at zlib level 6."""

    format = "PNG"

    def __init__(self, data: bytes, size: tuple[int, int]):
        self._data, self.size, self.mode = data, size, "RGB"

    def save(self, f, format=None) -> None:  # noqa: A002 - PIL's signature
        f.write(self._data)


def glb_bytes(mesh: GarmentMesh, texture: Image.Image, texture_png: bytes | None = None) -> tuple[bytes, np.ndarray]:
    """The GLB of ``mesh`` with ``texture`` (``texture_png``: its PNG, if already encoded) and, per GLB vertex,
    its welded vertex id."""
    corner_vertex, corner_uv, faces = corner_table(mesh)
    encoded = _EncodedPNG(texture_png or png_bytes(texture.convert("RGB")), texture.size)
    material = trimesh.visual.material.PBRMaterial(
        baseColorTexture=encoded, metallicFactor=0.0, roughnessFactor=0.9, doubleSided=True
    )
    visual = trimesh.visual.TextureVisuals(uv=mesh.uv[corner_uv], material=material)
    tm = trimesh.Trimesh(mesh.vertices[corner_vertex], faces, visual=visual, process=False)
    return tm.export(file_type="glb"), corner_vertex.astype(np.int32)


def write_textured_garment(
    mesh: GarmentMesh, texture: Image.Image, folder: Path, metrics: dict | None = None, texture_png: bytes | None = None
) -> None:  # fmt: skip
    """garment.glb + texture.png + the mesh sidecar (mesh.npz, garment.json) into ``folder``; ``texture_png``:
    the texture's PNG file when it exists already (it is then stored as it is)."""
    folder = Path(folder)
    write_garment(mesh, folder, metrics, obj=False)
    texture_png = texture_png or png_bytes(texture.convert("RGB"))
    glb, corner_vertex = glb_bytes(mesh, texture, texture_png)
    (folder / GARMENT_GLB).write_bytes(glb)
    np.savez_compressed(folder / GLB_CORNERS, corner_vertex=corner_vertex)
    (folder / TEXTURE_PNG).write_bytes(texture_png)


def load_texture(folder: str | Path) -> Image.Image:
    return Image.open(io.BytesIO((Path(folder) / TEXTURE_PNG).read_bytes())).convert("RGB")
