"""Garment folders on disk: ``mesh.obj`` (textured) and ``sim.obj`` (welded) for other tools, ``mesh.npz`` (exact
arrays) and ``garment.json``.

``mesh.obj`` keeps the welded vertices and gives each face corner its own texture coordinate (``f v/vt``), but
loaders that want one uv per vertex (trimesh, open3d, MuJoCo through them) split every seam vertex into a front
and a back copy there, so the layers come apart. ``sim.obj`` is the mesh to simulate: positions and faces only,
one vertex per simulation vertex in the npz's order, so every loader sees the seams closed and the openings as
the only open edges. Our own stages load the npz + json pair, which round-trips exactly.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np

from .mesh import GarmentMesh

MESH_OBJ, MESH_ARRAYS, GARMENT_JSON, PREVIEW_PNG = "mesh.obj", "mesh.npz", "garment.json", "preview.png"
SIM_OBJ = "sim.obj"
FORMAT_VERSION = 1
_ARRAYS = (
    "vertices", "faces", "face_layer", "face_part", "vertex_layer", "vertex_part",
    "uv", "face_uv", "seam_edges", "open_edges",
)  # fmt: skip


def obj_text(mesh: GarmentMesh) -> str:
    """Wavefront OBJ with the two layers as groups ``front`` and ``back``."""
    buf = io.StringIO()
    buf.write(f"# FoldNet garment: template {mesh.template}, {len(mesh.vertices)} vertices\n")
    np.savetxt(buf, mesh.vertices, fmt="v %.6f %.6f %.6f")
    np.savetxt(buf, mesh.uv, fmt="vt %.6f %.6f")
    corners = np.stack([mesh.faces + 1, mesh.face_uv + 1], axis=2).reshape(len(mesh.faces), 6)
    for name, layer in (("front", 1), ("back", -1)):
        buf.write(f"g {name}\n")
        np.savetxt(buf, corners[mesh.face_layer == layer], fmt="f %d/%d %d/%d %d/%d")
    return buf.getvalue()


def sim_obj_text(mesh: GarmentMesh) -> str:
    """Wavefront OBJ of the welded simulation mesh: ``v`` and ``f`` lines only (no uv, no groups), so no loader
    has a reason to split or reorder a vertex."""
    buf = io.StringIO()
    buf.write(f"# FoldNet simulation mesh: template {mesh.template}, {len(mesh.vertices)} welded vertices\n")
    np.savetxt(buf, mesh.vertices, fmt="v %.6f %.6f %.6f")
    np.savetxt(buf, mesh.faces + 1, fmt="f %d %d %d")
    return buf.getvalue()


def write_garment(mesh: GarmentMesh, folder: Path, metrics: dict | None = None, obj: bool = True) -> None:
    """Write the files of a garment into ``folder`` (which must exist); ``obj=False`` skips the textured OBJ (for
    artifacts that carry another textured format). The welded ``sim.obj`` is always written."""
    folder = Path(folder)
    if obj:
        (folder / MESH_OBJ).write_text(obj_text(mesh))
    (folder / SIM_OBJ).write_text(sim_obj_text(mesh))
    np.savez_compressed(folder / MESH_ARRAYS, **{k: getattr(mesh, k) for k in _ARRAYS})
    meta = {
        "format_version": FORMAT_VERSION,
        "template": mesh.template,
        "category": mesh.category,
        "params": mesh.params,
        "part_names": list(mesh.part_names),
        "keypoints": {
            name: {"xy": list(mesh.keypoints_xy[name]), "vertices": list(mesh.keypoint_vertices[name])}
            for name in mesh.keypoints_xy
        },
        "metrics": metrics or {},
    }
    (folder / GARMENT_JSON).write_text(json.dumps(meta, indent=1, sort_keys=True))


def load_garment(folder: str | Path) -> GarmentMesh:
    """Load a garment folder written by :func:`write_garment`."""
    folder = Path(folder)
    meta = json.loads((folder / GARMENT_JSON).read_text())
    if meta.get("format_version") != FORMAT_VERSION:
        raise ValueError(
            f"{folder / GARMENT_JSON}: format_version {meta.get('format_version')} is not {FORMAT_VERSION}"
        )
    with np.load(folder / MESH_ARRAYS) as arrays:
        data = {k: arrays[k] for k in _ARRAYS}
    keypoints = meta["keypoints"]
    return GarmentMesh(
        template=meta["template"],
        category=meta["category"],
        part_names=tuple(meta["part_names"]),
        keypoints_xy={k: tuple(v["xy"]) for k, v in keypoints.items()},
        keypoint_vertices={k: tuple(v["vertices"]) for k, v in keypoints.items()},
        params=meta["params"],
        **data,
    )
