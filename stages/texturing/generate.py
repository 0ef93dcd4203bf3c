"""The texturing stages over a set of meshes: candidate sets (K textures, renders, scores), then garments (the
chosen texture on the mesh as a GLB with its sidecar). Idempotent like the mesh stage: ids derive from the
parents, parameters, provider names, seed and code version, so a re-run only makes what is missing.

A mesh whose providers keep failing is recorded in the ``failures`` manifest with its error and left out; it
is retried on the next run. Nothing already made is lost: rows are appended every few items and on exceptions.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from PIL import Image
from tqdm import tqdm

from stages.garments.generate import MeshSetRequest, generate_meshes
from stages.garments.io import load_garment
from stages.garments.preview import preview_grid
from storage import ArtifactStore, artifact_id, canonical_json, content_hash

from .combine import CandidateSet, Providers, TexturingConfig, contact_sheet, judge_renderer, make_candidate_set
from .export import FAST_PNG, png_bytes, write_textured_garment
from .types import ProviderError, TextureDescription

CANDIDATES_STAGE, GARMENTS_STAGE = "texturing.candidates", "texturing.garments"
TEXTURING_CODE_VERSION = "texturing-1"
CANDIDATES_JSON, SHEET_PNG, TEXTURE_JSON = "candidates.json", "sheet.png", "texture.json"
RENDER_JPG = "render.jpg"  # renders are previews: JPEG (atlases, the texture data, stay PNG)
_JPEG = {"format": "JPEG", "quality": 90}
_ROWS_PER_APPEND = 10
_GRID_TILES = 16


@dataclass(frozen=True)
class TexturingRequest:
    """Texture every mesh in ``mesh_rows`` (rows of the ``meshes`` manifest; invalid meshes are skipped)."""

    mesh_rows: list[dict]
    config: TexturingConfig = field(default_factory=TexturingConfig)
    seed: int = 0
    partition: str | None = None
    run_id: str | None = None


@dataclass(frozen=True)
class StageResult:
    rows: list[dict]  # made or found, in mesh order
    failures: list[dict]  # rows appended to the failures manifest in this call
    grid_png: bytes | None  # a preview grid (contact sheets for candidates, renders for garments)

    def digest(self, kind: str) -> str:
        return artifact_id(kind, [r["content_hash"] for r in self.rows], {}, None, TEXTURING_CODE_VERSION)


def mesh_texturing_seed(base_seed: int, mesh_id: str) -> int:
    return int(np.random.SeedSequence([base_seed, int(mesh_id.split("-")[-1][:15], 16)]).generate_state(1)[0])


def _grid(tiles: list[Image.Image], columns: int = 4) -> bytes | None:
    return png_bytes(preview_grid(tiles, columns=columns, tile_px=1440 // columns)) if tiles else None


class _Rows:
    """Rows appended to a manifest in batches; whatever was made is recorded even if the loop raises."""

    def __init__(self, store: ArtifactStore, name: str):
        self.manifest, self.pending = store.manifest(name), []

    def add(self, row: dict) -> None:
        self.pending.append(row)
        if len(self.pending) >= _ROWS_PER_APPEND:
            self.flush()

    def flush(self) -> None:
        self.manifest.append(self.pending)
        self.pending = []


def _failure_row(stage: str, item_id: str, parents: list[str], error: ProviderError, request: TexturingRequest):
    fid = artifact_id("failure", [item_id], {"error": str(error), "run_id": request.run_id}, None, stage)
    return {
        "id": fid, "kind": "failure", "stage": stage, "partition": request.partition, "parent_ids": parents,
        "params_json": "{}", "seed": None, "code_version": TEXTURING_CODE_VERSION, "content_hash": "", "path": "",
        "size_bytes": 0, "run_id": request.run_id, "item_id": item_id, "provider": error.provider,
        "error": str(error),
    }  # fmt: skip


def make_texture_candidates(
    store: ArtifactStore, request: TexturingRequest, providers: Providers, progress: bool = False
) -> StageResult:
    """One candidate set per valid mesh: K atlases, their renders, the judge's scores and the chosen index."""
    params = {"config": request.config.__dict__, "providers": providers.names(), "base_seed": request.seed}
    known = {r["id"]: r for r in store.manifest("texture_candidates").read().to_pylist()}
    rows, failures, tiles = [], [], []
    out, failed = _Rows(store, "texture_candidates"), _Rows(store, "failures")
    renderer = None
    try:
        meshes = [r for r in request.mesh_rows if r.get("valid", True)]
        for mesh_row in tqdm(meshes, desc="texture candidates", disable=not progress, unit="mesh"):
            seed = mesh_texturing_seed(request.seed, mesh_row["id"])
            cid = artifact_id("candidates", [mesh_row["id"]], params, seed, TEXTURING_CODE_VERSION)
            if cid in known and store.exists("candidates", cid):
                row = known[cid]
                if len(tiles) < _GRID_TILES:
                    tiles.append(_open_image(store, f"{row['path']}/{SHEET_PNG}"))
                rows.append(row)
                continue
            renderer = renderer or judge_renderer(request.config)
            with store.local_copy(mesh_row["path"]) as folder:
                mesh = load_garment(folder)
            try:
                cset = make_candidate_set(mesh, providers, request.config, seed, renderer)
            except ProviderError as error:
                failures.append(_failure_row(CANDIDATES_STAGE, cid, [mesh_row["id"]], error, request))
                failed.add(failures[-1])
                continue
            sheet = contact_sheet(cset)
            with store.write_artifact("candidates", cid) as tmp:
                _write_candidates(tmp, cset, sheet)
            row = _artifact_row(
                store, "candidates", cid, CANDIDATES_STAGE, [mesh_row["id"]], params, seed, request.partition,
                request.run_id,
            ) | {  # fmt: skip
                "template_name": mesh_row["template_name"],
                "category": mesh_row["category"], "mesh_id": mesh_row["id"], "n_candidates": len(cset.textures),
                "prompts": [d.prompt for d in cset.descriptions], "scores": cset.scores,
                "chosen_index": cset.chosen, "filtered": cset.filtered, "describers": cset.used["describer"],
                "painters": cset.used["painter"], "judge": cset.used["judge"][0],
            }  # fmt: skip
            if cid not in known:
                out.add(row)
            rows.append(row)
            if len(tiles) < _GRID_TILES:
                tiles.append(sheet)
    finally:
        out.flush()
        failed.flush()
        if renderer is not None:
            renderer.close()
    return StageResult(rows, failures, _grid(tiles, columns=2))


def _write_candidates(folder: Path, cset: CandidateSet, sheet: Image.Image) -> None:
    for k, (texture, render) in enumerate(zip(cset.textures, cset.renders)):
        texture.save(folder / f"atlas_{k}.png", **FAST_PNG)
        render.save(folder / f"render_{k}.jpg", **_JPEG)
    sheet.save(folder / SHEET_PNG, **FAST_PNG)
    info = {
        "descriptions": [json.loads(d.to_json()) for d in cset.descriptions], "scores": cset.scores,
        "chosen": cset.chosen, "filtered": cset.filtered, "providers_used": cset.used,
    }  # fmt: skip
    (folder / CANDIDATES_JSON).write_text(json.dumps(info, indent=1, sort_keys=True))


def make_garments(
    store: ArtifactStore, candidate_rows: list[dict], mesh_rows: list[dict], partition: str | None = None,
    run_id: str | None = None, progress: bool = False,
) -> StageResult:  # fmt: skip
    """The chosen candidate of each set on its mesh: a textured garment artifact (GLB + sidecar + render)."""
    meshes = {r["id"]: r for r in mesh_rows}
    known = {r["id"]: r for r in store.manifest("garments").read().to_pylist()}
    rows, tiles = [], []
    out = _Rows(store, "garments")
    try:
        for crow in tqdm(candidate_rows, desc="garments", disable=not progress, unit="garment"):
            gid = artifact_id("garment", [crow["id"]], {}, None, TEXTURING_CODE_VERSION)
            if gid in known and store.exists("garment", gid):
                row = known[gid]
                if len(tiles) < _GRID_TILES:
                    tiles.append(_open_image(store, f"{row['path']}/{RENDER_JPG}"))
                rows.append(row)
                continue
            with store.local_copy(meshes[crow["mesh_id"]]["path"]) as folder:
                mesh = load_garment(folder)
            cdir = crow["path"]
            info = json.loads(_read(store, f"{cdir}/{CANDIDATES_JSON}"))
            k = crow["chosen_index"]
            description = TextureDescription.from_json(json.dumps(info["descriptions"][k]))
            atlas_png = _read(store, f"{cdir}/atlas_{k}.png")
            texture = Image.open(io.BytesIO(atlas_png)).convert("RGB")
            render = _open_image(store, f"{cdir}/render_{k}.jpg")
            texture_info = {
                "description": json.loads(description.to_json()), "chosen_index": k, "scores": crow["scores"],
                "filtered": crow["filtered"], "providers_used": info["providers_used"], "candidates_id": crow["id"],
            }  # fmt: skip
            with store.write_artifact("garment", gid) as tmp:
                write_textured_garment(mesh, texture, tmp, texture_png=atlas_png)
                render.save(tmp / RENDER_JPG, **_JPEG)
                (tmp / TEXTURE_JSON).write_text(json.dumps(texture_info, indent=1, sort_keys=True))
            row = _artifact_row(
                store, "garment", gid, GARMENTS_STAGE, [crow["id"], crow["mesh_id"]], {}, None, partition, run_id
            ) | {  # fmt: skip
                "template_name": crow["template_name"], "category": crow["category"],
                "mesh_id": crow["mesh_id"], "candidates_id": crow["id"], "chosen_index": k,
                "chosen_score": crow["scores"][k], "scores": crow["scores"], "prompt": description.prompt,
                "description_json": description.to_json(), "describer": crow["describers"][k],
                "painter": crow["painters"][k], "judge": crow["judge"], "n_vertices": len(mesh.vertices),
            }  # fmt: skip
            if gid not in known:
                out.add(row)
            rows.append(row)
            if len(tiles) < _GRID_TILES:
                tiles.append(render)
    finally:
        out.flush()
    return StageResult(rows, [], _grid(tiles))


@dataclass(frozen=True)
class TexturedGarments:
    candidates: StageResult  # its ``failures``: the meshes whose providers failed, left out of ``garments``
    garments: StageResult


def textured_garments(
    store: ArtifactStore, meshes: MeshSetRequest, config: TexturingConfig | None = None,
    providers: Providers | None = None, progress: bool = False,
) -> TexturedGarments:  # fmt: skip
    """Meshes -> candidate sets -> garments of one template, made or found in ``store``: the chain the pipeline's
    assets run, for callers without Dagster (the CLI, benchmarks). The texturing seed is the meshes' seed;
    ``providers`` default to the offline ones; the meshes' partition and run are recorded on every row."""
    mesh_rows = generate_meshes(store, meshes, progress=progress).mesh_rows
    request = TexturingRequest(mesh_rows, config or TexturingConfig(), meshes.seed, meshes.partition, meshes.run_id)
    candidates = make_texture_candidates(store, request, providers or Providers(), progress)
    made = make_garments(store, candidates.rows, mesh_rows, meshes.partition, meshes.run_id, progress=progress)
    return TexturedGarments(candidates, made)


def _artifact_row(
    store: ArtifactStore, kind: str, aid: str, stage: str, parents: list[str], params: dict, seed: int | None,
    partition: str | None, run_id: str | None,
) -> dict:  # fmt: skip
    """The manifest fields every artifact of these stages shares (hashing its files as written)."""
    path = store.artifact_path(kind, aid)
    digest, size = content_hash(store.fs, path)
    return {
        "id": aid, "kind": kind, "stage": stage, "partition": partition, "parent_ids": parents,
        "params_json": canonical_json(params), "seed": seed, "code_version": TEXTURING_CODE_VERSION,
        "content_hash": digest, "path": path, "size_bytes": size, "run_id": run_id,
    }  # fmt: skip


def _read(store: ArtifactStore, path: str) -> bytes:
    with store.fs.open(path, "rb") as f:
        return f.read()


def _open_image(store: ArtifactStore, path: str) -> Image.Image:
    return Image.open(io.BytesIO(_read(store, path))).convert("RGB")
