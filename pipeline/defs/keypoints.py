"""Keypoint detection assets: a synthetic COCO keypoint dataset per template from its garments, a heatmap
detector trained on it, and its scores on a dataset of held-out garments. Manual materializations, like the
learning assets: training is expensive."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import sys

import dagster as dg

from stages.garments.mesh import MeshConfig
from stages.keypoints.artifacts import (
    EVALUATION_CODE_VERSION,
    DatasetArtifactRequest,
    dataset_artifact,
    detector_artifact,
    evaluation_artifact,
    judged_garments,
    unfiltered_twins,
)
from stages.keypoints.checkpoint import DETECTOR_CODE_VERSION
from stages.keypoints.coco import ANNOTATIONS
from stages.keypoints.config import PRESETS, CaptureConfig
from stages.keypoints.dataset import KEYPOINT_DATA_CODE_VERSION

from ..settings import run_or_setting
from .checks import COCO_LOADS, KEYPOINT_VISIBILITY, coco_check, spec, visibility_check
from .outputs import thumbnail_markdown, versioned_output
from .partitions import template_partitions
from .resources import ExecutorResource, SettingsResource, StoreResource, TemplatesResource


class KeypointImagesConfig(dg.Config):
    images: int | None = None  # default: the `keypoint_images` setting of the partition
    judge: str = "heuristic"  # heuristic: the judged garments ("Ours"); none: the same meshes, random textures
    width_px: int = CaptureConfig().width_px
    height_px: int = CaptureConfig().height_px
    seed: int = 0
    workers: int = 1


def _picture(path: str, name: str, width_px: int = 700) -> dict:
    with open(path, "rb") as f:
        return {name: dg.MetadataValue.md(thumbnail_markdown(f.read(), width_px=width_px))}


@dg.asset(
    partitions_def=template_partitions,
    ins={"garments": dg.AssetIn()},
    code_version=KEYPOINT_DATA_CODE_VERSION,
    group_name="keypoints",
    kinds={"coco", "jpeg"},
    check_specs=[spec(COCO_LOADS, "keypoint_images", "pycocotools reads annotations.json; every image exists",
                      blocking=True),
                 spec(KEYPOINT_VISIBILITY, "keypoint_images", "visible / hidden / unlabelled counts per channel")],
)
def keypoint_images(context: dg.AssetExecutionContext, config: KeypointImagesConfig, store: StoreResource,
                    templates: TemplatesResource, settings: SettingsResource, executor: ExecutorResource,
                    garments: list):  # fmt: skip
    """This template's garments deformed in the simulator and rendered from random cameras, labelled as COCO
    keypoints (visible, hidden by the depth test, out of frame). Parents: the garments."""
    artifact_store = store.store()
    rows = artifact_store.manifest("garments").rows(garments)
    if config.judge == "none":
        rows = unfiltered_twins(artifact_store, rows, context.partition_key, context.run.run_id)
    capture = CaptureConfig(width_px=config.width_px, height_px=config.height_px)
    images = run_or_setting(config.images, settings.for_template(context.partition_key).keypoint_images)
    request = DatasetArtifactRequest(templates.path(context.partition_key), rows, images, capture, config.seed,
                                     config.workers, config.judge, executor=executor.executor())  # fmt: skip
    row = dataset_artifact(artifact_store, request, context.partition_key, context.run.run_id, sys.stderr.isatty())
    from stages.keypoints.viewer import label_grid

    grid = label_grid(artifact_store.local_path(row["path"]), artifact_store.local_path(row["path"]) / "labels.png")
    metadata = {
        "dataset": dg.MetadataValue.path(row["path"]), "dagster/row_count": row["images"], "judge": row["judge"],
        "garments": row["garments"], "visible_fraction": round(row["visible_fraction"], 3),
        "hidden_fraction": round(row["hidden_fraction"], 3), "images_per_second": round(row["images_per_second"], 2),
    } | _picture(str(grid), "labels")  # fmt: skip
    yield versioned_output([row["id"]], row["id"], metadata)
    annotations = artifact_store.local_path(row["path"]) / ANNOTATIONS
    yield coco_check(annotations)
    yield visibility_check(annotations)


class KeypointModelConfig(dg.Config):
    preset: str = "cpu"  # tiny (seconds, tests) | cpu (minutes on 2 cores) | paper (MaxViT-nano, a GPU)
    steps: int | None = None
    seed: int = 0


@dg.asset(
    partitions_def=template_partitions,
    ins={"keypoint_images": dg.AssetIn()},
    code_version=DETECTOR_CODE_VERSION,
    group_name="keypoints",
    kinds={"pytorch", "safetensors"},
)
def keypoint_models(context: dg.AssetExecutionContext, config: KeypointModelConfig, store: StoreResource,
                    keypoint_images: list):  # fmt: skip
    """A heatmap U-Net trained on this template's keypoint images: weights + EMA, config, loss curve."""
    if config.preset not in PRESETS:
        raise ValueError(f"preset {config.preset!r}: one of {', '.join(PRESETS)}")
    preset = PRESETS[config.preset]
    train = preset.train.model_copy(update={"seed": config.seed} | ({"steps": config.steps} if config.steps else {}))
    artifact_store = store.store()
    datasets = artifact_store.manifest("keypoint_images").rows(keypoint_images)
    row = detector_artifact(artifact_store, datasets, config.preset, preset.model_copy(update={"train": train}),
                            context.partition_key, context.run.run_id, sys.stderr.isatty())  # fmt: skip
    metadata = {
        "detector": dg.MetadataValue.path(row["path"]), "preset": row["preset"], "steps": row["steps"],
        "first_loss": round(row["first_loss"], 5), "final_loss": round(row["final_loss"], 5), "images": row["images"],
        "train_minutes": round(row["train_seconds"] / 60, 2), "samples_per_second": round(row["samples_per_second"], 1),
    } | _picture(f"{row['path']}/loss_curve.png", "loss_curve", 600)  # fmt: skip
    return versioned_output([row["id"]], row["id"], metadata)


class KeypointEvaluationConfig(dg.Config):
    garments: int = 10  # held-out garments, made with `garments_seed` (never the training garments' seed)
    garments_seed: int = 1_000_000
    images: int = 96
    judge: str = "heuristic"
    width_px: int = CaptureConfig().width_px
    height_px: int = CaptureConfig().height_px
    seed: int = 1
    workers: int = 1
    edge_length_m: float = MeshConfig.edge_length_m  # the held-out garments' mesh resolution, metres


@dg.asset(
    partitions_def=template_partitions,
    ins={"keypoint_models": dg.AssetIn()},
    code_version=EVALUATION_CODE_VERSION,
    group_name="keypoints",
    kinds={"json", "png"},
)
def keypoint_evaluations(context: dg.AssetExecutionContext, config: KeypointEvaluationConfig, store: StoreResource,
                         templates: TemplatesResource, executor: ExecutorResource, keypoint_models: list):  # fmt: skip
    """The detector scored on keypoint images of held-out garments: mAP_{4,8}, AKD, misses, overlays."""
    artifact_store = store.store()
    detector = artifact_store.manifest("keypoint_models").rows(keypoint_models)[0]
    template = templates.path(context.partition_key)
    held_out = judged_garments(artifact_store, template, config.garments, config.garments_seed, config.judge,
                               config.edge_length_m, context.partition_key, context.run.run_id)  # fmt: skip
    capture = CaptureConfig(width_px=config.width_px, height_px=config.height_px)
    request = DatasetArtifactRequest(template, held_out, config.images, capture, config.seed, config.workers,
                                     config.judge, executor=executor.executor())  # fmt: skip
    dataset = dataset_artifact(artifact_store, request, context.partition_key, context.run.run_id)
    row = evaluation_artifact(artifact_store, detector, dataset, context.partition_key, context.run.run_id)
    metadata = {
        "evaluation": dg.MetadataValue.path(row["path"]), "images": row["images"],
        "map_4_8": round(row["map_4_8"], 4), "ap_4px": round(row["ap_4px"], 4), "ap_8px": round(row["ap_8px"], 4),
        "akd_px": round(row["akd_px"], 2), "miss_rate": round(row["miss_rate"], 4),
        "ms_per_image": round(row["ms_per_image"], 1),
    } | _picture(f"{row['path']}/overlays.png", "overlays")  # fmt: skip
    return versioned_output([row["id"]], row["id"], metadata)
