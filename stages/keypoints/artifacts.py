"""Keypoint datasets, detectors and their evaluations as store artifacts with manifest rows: what the pipeline's
assets and the CLI call. Ids hash the parents (garments; a dataset; a detector and a dataset), the settings and
the seed, so asking again for the same thing finds it already made."""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path

from pydantic_core import to_jsonable_python

from stages.executor import POOL, Executor
from stages.folding.demos import garment_folders
from stages.garments.generate import MeshSetRequest
from stages.garments.template import load_template
from stages.texturing.combine import Providers
from stages.texturing.generate import textured_garments
from stages.texturing.providers import make_judge
from storage import ArtifactStore, artifact_id, canonical_json, content_hash

from .checkpoint import CONFIG, DETECTOR_CODE_VERSION, LOSS_CURVE, WEIGHTS
from .coco import ANNOTATIONS, template_skeleton
from .config import CaptureConfig, Preset
from .dataset import KEYPOINT_DATA_CODE_VERSION, DatasetRequest, make_keypoint_dataset
from .evaluate import evaluate_detector
from .train import train_detector

DATASET_STAGE, DETECTOR_STAGE, EVALUATION_STAGE = "keypoints.images", "keypoints.models", "keypoints.evaluations"
EVALUATION_CODE_VERSION = "keypoint-eval-1"


def _local(store: ArtifactStore) -> Path:
    if not store.is_local:
        raise ValueError(f"keypoint datasets are written and read as local files; {store.root} is remote: use a "
                         f"local path or a mounted shared filesystem")  # fmt: skip
    return Path(store.root)


def judged_garments(store: ArtifactStore, template_path: Path, count: int, seed: int, judge: str = "heuristic",
                    edge_length_m: float | None = None, partition: str | None = None,
                    run_id: str | None = None) -> list[dict]:  # fmt: skip
    """Textured garments of a template (made or found), their texture picked by ``judge``: ``heuristic`` (the
    filter, "Ours") or ``none`` (a random candidate, the paper's "w/o filter" ablation)."""
    from stages.garments.mesh import MeshConfig

    config = MeshConfig() if edge_length_m is None else MeshConfig(edge_length_m=edge_length_m)
    meshes = MeshSetRequest(template_path, count=count, seed=seed, config=config, partition=partition, run_id=run_id)
    return textured_garments(store, meshes, providers=Providers(judge=make_judge(judge))).garments.rows


def unfiltered_twins(store: ArtifactStore, garment_rows: list[dict], partition: str | None = None,
                     run_id: str | None = None) -> list[dict]:  # fmt: skip
    """The same meshes as ``garment_rows`` textured again with the ``none`` judge (a random candidate of the same
    K): the "w/o filter" garments beside judged ones, made or found."""
    from stages.texturing.generate import TexturingRequest, make_garments, make_texture_candidates

    mesh_rows = store.manifest("meshes").rows([g["mesh_id"] for g in garment_rows])
    request = TexturingRequest(mesh_rows, partition=partition, run_id=run_id)
    candidates = make_texture_candidates(store, request, Providers(judge=make_judge("none")))
    return make_garments(store, candidates.rows, mesh_rows, partition, run_id).rows


def _row(store: ArtifactStore, kind: str, aid: str, stage: str, parents: list[str], params: dict, seed: int | None,
         code_version: str, partition: str | None, run_id: str | None) -> dict:  # fmt: skip
    path = store.artifact_path(kind, aid)
    digest, size = content_hash(store.fs, path)
    return {"id": aid, "kind": kind, "stage": stage, "partition": partition, "parent_ids": sorted(parents),
            "params_json": canonical_json(params), "seed": seed, "code_version": code_version,
            "content_hash": digest, "path": path, "size_bytes": size, "run_id": run_id}  # fmt: skip


@dataclass(frozen=True)
class DatasetArtifactRequest:
    template_path: Path
    garments: list[dict]  # garments manifest rows, one category
    images: int
    capture: CaptureConfig = field(default_factory=CaptureConfig)
    seed: int = 0
    workers: int = 1
    judge: str = "heuristic"  # recorded: which texture pick the garments had
    executor: Executor = POOL  # where the captures run (not part of the dataset's id: the images are the same)


def dataset_artifact(store: ArtifactStore, request: DatasetArtifactRequest, partition: str | None = None,
                     run_id: str | None = None, progress: bool = False) -> dict:  # fmt: skip
    """The ``keypoint_images`` row of a COCO dataset captured from ``request.garments`` (parents)."""
    template = load_template(request.template_path)
    parents = [g["id"] for g in request.garments]
    params = {"images": request.images, "capture": to_jsonable_python(request.capture), "judge": request.judge}
    aid = artifact_id("keypoint_dataset", parents, params, request.seed, KEYPOINT_DATA_CODE_VERSION)
    manifest = store.manifest("keypoint_images")
    if aid in manifest.ids():
        return manifest.rows([aid])[0]
    folders = garment_folders(store, request.garments)
    with store.write_artifact("keypoint_dataset", aid) as tmp:
        summary = make_keypoint_dataset(tmp, DatasetRequest(folders, request.images, request.capture, request.seed,
                                                            request.workers, template_skeleton(template),
                                                            request.executor),
                                        progress=progress, info={"template": template.name})  # fmt: skip
    row = _row(store, "keypoint_dataset", aid, DATASET_STAGE, parents, params, request.seed,
               KEYPOINT_DATA_CODE_VERSION, partition, run_id) | {
        "template_name": template.name, "category": summary.category, "images": summary.images,
        "garments": summary.garments, "judge": request.judge, "visible_fraction": summary.visible_fraction,
        "hidden_fraction": summary.hidden_fraction, "images_per_second": summary.images_per_second,
    }  # fmt: skip
    manifest.append([row])
    return row


def detector_artifact(store: ArtifactStore, dataset_rows: list[dict], preset_name: str, preset: Preset,
                      partition: str | None = None, run_id: str | None = None, progress: bool = False) -> dict:
    """Train (or find) a detector on the datasets of ``dataset_rows``; its ``keypoint_models`` row."""
    parents = [r["id"] for r in dataset_rows]
    params = {"preset": preset_name, "detector": preset.detector.model_dump(mode="json"),
              "train": preset.train.model_dump(mode="json")}  # fmt: skip
    aid = artifact_id("keypoint_detector", parents, params, preset.train.seed, DETECTOR_CODE_VERSION)
    manifest = store.manifest("keypoint_models")
    if aid in manifest.ids():
        return manifest.rows([aid])[0]
    work = _local(store) / "training" / aid
    folders = [Path(store.local_path(r["path"])) for r in dataset_rows]
    result = train_detector(folders, preset.detector, preset.train, work, resume=True, progress=progress,
                            extra={"preset": preset_name})  # fmt: skip
    with store.write_artifact("keypoint_detector", aid) as tmp:
        for name in (WEIGHTS, CONFIG, LOSS_CURVE):
            shutil.copy2(work / name, tmp / name)
    row = _row(store, "keypoint_detector", aid, DETECTOR_STAGE, parents, params, preset.train.seed,
               DETECTOR_CODE_VERSION, partition, run_id) | {
        "template_name": dataset_rows[0]["template_name"], "category": dataset_rows[0]["category"],
        "preset": preset_name, "steps": result.steps, "first_loss": result.first_loss,
        "final_loss": result.final_loss, "images": result.images, "train_seconds": result.seconds,
        "samples_per_second": result.samples_per_second,
    }  # fmt: skip
    manifest.append([row])
    shutil.rmtree(work, ignore_errors=True)
    return row


def evaluation_artifact(store: ArtifactStore, detector_row: dict, dataset_row: dict, partition: str | None = None,
                        run_id: str | None = None) -> dict:  # fmt: skip
    """Score a detector on a (held-out) dataset; the ``keypoint_evaluations`` row."""
    parents = [detector_row["id"], dataset_row["id"]]
    aid = artifact_id("keypoint_evaluation", parents, {}, None, EVALUATION_CODE_VERSION)
    manifest = store.manifest("keypoint_evaluations")
    if aid in manifest.ids():
        return manifest.rows([aid])[0]
    data = Path(store.local_path(dataset_row["path"]))
    with store.write_artifact("keypoint_evaluation", aid) as tmp:
        evaluation = evaluate_detector(Path(store.local_path(detector_row["path"])), data / ANNOTATIONS, tmp)
    s = evaluation.scores
    row = _row(store, "keypoint_evaluation", aid, EVALUATION_STAGE, parents, {}, None, EVALUATION_CODE_VERSION,
               partition, run_id) | {
        "template_name": dataset_row["template_name"], "category": evaluation.category,
        "detector_id": detector_row["id"], "dataset_id": dataset_row["id"], "images": evaluation.images,
        "map_4_8": s.map_4_8, "ap_4px": s.ap_px[4.0], "ap_8px": s.ap_px[8.0], "akd_px": s.akd_px,
        "miss_rate": s.miss_rate, "ms_per_image": evaluation.ms_per_image,
    }  # fmt: skip
    manifest.append([row])
    return row
