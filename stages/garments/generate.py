"""The garment-mesh stage: N seeded garments of one template into the artifact store, with manifest rows.

Idempotent: a garment's id derives from (template content, parameters, seed, code version), so a re-run finds
the garments it already made and only records or writes what is missing.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from PIL import Image
from tqdm import tqdm

from storage import ArtifactStore, artifact_id, canonical_json, content_hash

from .io import PREVIEW_PNG, write_garment
from .mesh import MESH_CODE_VERSION, MeshConfig, synthesize_mesh
from .preview import preview_grid, render_preview
from .template import GarmentTemplate, load_template
from .validity import MeshValidity, check_mesh

TEMPLATE_STAGE, MESH_STAGE = "garments.templates", "garments.meshes"
TEMPLATE_CODE_VERSION = "templates-1"
_ROWS_PER_APPEND = 25  # a crash loses at most this many manifest rows; their files are re-recorded on re-run
_GRID_TILES = 16


@dataclass(frozen=True)
class MeshSetRequest:
    """What to make: ``count`` garments of the template at ``template_path``."""

    template_path: Path
    count: int = 100
    seed: int = 0
    config: MeshConfig = field(default_factory=MeshConfig)
    previews: bool = True  # a PNG per garment (and a grid for the set)
    partition: str | None = None  # the Dagster partition, recorded in the manifest
    run_id: str | None = None  # the Dagster run, recorded in the manifest

    def __post_init__(self) -> None:
        if self.count < 1:
            raise ValueError(f"count: {self.count} must be at least 1")


@dataclass(frozen=True)
class MeshSetResult:
    template_sha256: str  # of the template file as read in this run
    template_row: dict
    mesh_rows: list[dict]  # in garment index order
    grid_png: bytes | None  # preview grid of the first garments

    @property
    def invalid_rows(self) -> list[dict]:
        return [r for r in self.mesh_rows if not r["valid"]]

    def digest(self) -> str:
        """A digest of the set's content, used as its data version."""
        return artifact_id("meshset", [r["content_hash"] for r in self.mesh_rows], {}, None, MESH_CODE_VERSION)


def garment_seed(base_seed: int, index: int) -> int:
    """Independent, reproducible seed of garment ``index`` in a set drawn with ``base_seed``."""
    return int(np.random.SeedSequence([base_seed, index]).generate_state(1)[0])


def template_artifact_id(template: GarmentTemplate) -> str:
    return f"template-{template.sha256[:16]}"


def register_template(
    store: ArtifactStore, template: GarmentTemplate, partition: str | None = None, run_id: str | None = None
) -> dict:
    """Snapshot the template file into the store (once per content) and return its manifest row."""
    manifest = store.manifest("templates")
    tid = template_artifact_id(template)
    if (row := manifest.get(tid)) is not None:
        return row
    with store.write_artifact("template", tid) as tmp:
        (tmp / "template.yaml").write_bytes(Path(template.source).read_bytes())
    path = store.artifact_path("template", tid)
    digest, size = content_hash(store.fs, path)
    row = {
        "id": tid, "kind": "template", "stage": TEMPLATE_STAGE, "partition": partition, "parent_ids": [],
        "params_json": canonical_json({"sha256": template.sha256}), "seed": None,
        "code_version": TEMPLATE_CODE_VERSION, "content_hash": digest, "path": path, "size_bytes": size,
        "run_id": run_id, "template_name": template.name, "category": template.category.value,
        "source_file": template.source,
    }  # fmt: skip
    manifest.append([row])
    return manifest.get(tid)


def generate_meshes(store: ArtifactStore, request: MeshSetRequest, progress: bool = False) -> MeshSetResult:
    """Make (or find) the garments of ``request`` and record them; invalid garments are kept and flagged."""
    template = load_template(request.template_path)
    template_row = register_template(store, template, request.partition, request.run_id)
    manifest = store.manifest("meshes")
    known = {r["id"]: r for r in manifest.read().to_pylist()}
    rows, pending, tiles = [], [], []
    try:
        for index in tqdm(range(request.count), desc=f"meshes {template.name}", disable=not progress, unit="mesh"):
            seed = garment_seed(request.seed, index)
            params = {
                "edge_length_m": request.config.edge_length_m, "min_angle_deg": request.config.min_angle_deg,
                "base_seed": request.seed, "index": index,
            }  # fmt: skip
            mid = artifact_id("mesh", [template_row["id"]], params, seed, MESH_CODE_VERSION)
            row = known.get(mid)
            want_tile = request.previews and len(tiles) < _GRID_TILES
            if row is not None and store.exists("mesh", mid):
                tile = _load_preview(store, row["path"]) if want_tile else None
            else:
                row, tile = _make_garment(store, template, template_row["id"], request, mid, seed, params)
                if mid not in known:
                    pending.append(row)
            if want_tile and tile is not None:
                tiles.append(tile)
            rows.append(row)
            if len(pending) >= _ROWS_PER_APPEND:
                manifest.append(pending)
                pending = []
    finally:  # an exception loses no finished garment: record what was made
        manifest.append(pending)
    grid = None
    if tiles:
        buf = io.BytesIO()
        preview_grid(tiles).save(buf, format="PNG")
        grid = buf.getvalue()
    return MeshSetResult(template.sha256, template_row, rows, grid)


def make_garment(
    template: GarmentTemplate, seed: int, config: MeshConfig, folder: Path, preview: bool = True
) -> tuple[MeshValidity, Image.Image | None]:
    """Synthesize, check and write one garment into ``folder``; return its validity and preview picture."""
    mesh = synthesize_mesh(template, seed, config)
    validity = check_mesh(mesh)
    write_garment(mesh, folder, validity.metrics())
    image = None
    if preview:
        image = render_preview(mesh)
        image.save(folder / PREVIEW_PNG)
    return validity, image


def _make_garment(
    store: ArtifactStore, template: GarmentTemplate, template_id: str, request: MeshSetRequest, mid: str,
    seed: int, params: dict,
) -> tuple[dict, Image.Image | None]:  # fmt: skip
    """One garment written atomically into the store; its manifest row and preview."""
    with store.write_artifact("mesh", mid) as tmp:
        validity, image = make_garment(template, seed, request.config, tmp, request.previews)
    path = store.artifact_path("mesh", mid)
    digest, size = content_hash(store.fs, path)
    row = {
        "id": mid, "kind": "mesh", "stage": MESH_STAGE, "partition": request.partition, "parent_ids": [template_id],
        "params_json": canonical_json(params), "seed": seed, "code_version": MESH_CODE_VERSION,
        "content_hash": digest, "path": path, "size_bytes": size, "run_id": request.run_id,
        "template_name": template.name, "category": template.category.value, **validity.metrics(),
    }  # fmt: skip
    return row, image


def _load_preview(store: ArtifactStore, path: str) -> Image.Image | None:
    preview = f"{path}/{PREVIEW_PNG}"
    if not store.fs.exists(preview):
        return None
    with store.fs.open(preview, "rb") as f:
        return Image.open(io.BytesIO(f.read())).convert("RGB")
