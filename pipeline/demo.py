"""``foldnet demo``: materialize the whole lineage, for every template, in a persistent instance."""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import dagster as dg

from storage import ArtifactStore

from .definitions import build_definitions
from .defs.checks import DEMO_SUCCESS_RATE
from .defs.dagger import dagger_evaluations, dagger_rounds
from .defs.demonstrations import demonstrations
from .defs.garments import garment_meshes, garment_templates
from .defs.keypoints import keypoint_evaluations, keypoint_images, keypoint_models
from .defs.learning import policies, policy_evaluations
from .defs.templates_sync import sync_templates
from .defs.texturing import garments, texture_candidates
from .instance import local_instance
from .settings import update_settings


@dataclass(frozen=True)
class DemoReport:
    data_root: str
    dagster_home: str
    settings: str  # the project settings file the demo's counts were written to
    manifests: dict[str, str]
    partitions: dict[str, dict]  # template -> {meshes, valid, garments, failed, preview grids}


def run_demo(
    data_root: str,
    count: int = 100,
    seed: int = 0,
    edge_length_m: float | None = None,
    templates_dir: str | None = None,
    on_partition: Callable[[str, dict], None] | None = None,
    demos: int = 2,
    rollouts: int = 2,
    keypoint_images: int = 24,
) -> DemoReport:
    """Every stage for every template, one Dagster run per asset group and partition, like runs from the UI:
    meshes, texture candidates and garments; ``demos`` attempted perfect-mode demonstrations (0: none); where
    episodes were kept, a ``tiny`` policy (seconds of training: it folds nothing, it shows the lineage),
    ``rollouts`` evaluation rollouts of it on held-out garments and one KG-DAgger round; ``keypoint_images``
    keypoint images, a tiny detector and its held-out evaluation (0: none). ``on_partition`` reports progress.

    The counts become the project's settings (``<data>/settings.yaml``), so runs the UI or a sensor starts later
    (a template edit) make as many garments and episodes as this one did."""
    instance = local_instance(data_root)
    defs = build_definitions(data_root, templates_dir)
    resources = defs.resources
    chosen = {"garments": count, "seed": seed, "demonstrations": demos, "keypoint_images": max(keypoint_images, 1)}
    chosen |= {"edge_length_m": edge_length_m} if edge_length_m else {}
    update_settings(Path(resources["settings"].path), chosen)
    files = resources["templates"].files()
    sync_templates(instance, files)
    partitions = {}
    for key in files:
        result = dg.materialize(
            ALL_ASSETS, selection=[garment_meshes, texture_candidates, garments], partition_key=key,
            instance=instance, resources=resources, run_config=QUIET, tags=DEMO_TAGS,
        )  # fmt: skip
        meta = {
            node: result.asset_materializations_for_node(node)[0].metadata
            for node in ("garment_meshes", "texture_candidates", "garments")
        }
        partitions[key] = {
            "meshes": meta["garment_meshes"]["dagster/row_count"].value,
            "valid": meta["garment_meshes"]["valid"].value,
            "garments": meta["garments"]["dagster/row_count"].value,
            "failed": meta["texture_candidates"]["failed"].value,
            "mesh_grid": _grid(meta["garment_meshes"]),
            "candidates_grid": _grid(meta["texture_candidates"]),
            "garments_grid": _grid(meta["garments"]),
        }
        if demos:
            demo_run = dg.materialize(
                ALL_ASSETS, selection=[demonstrations], instance=instance, resources=resources,
                partition_key=dg.MultiPartitionKey({"template": key, "mode": "perfect"}), run_config=QUIET,
                tags=DEMO_TAGS,
            )  # fmt: skip
            meta = demo_run.asset_materializations_for_node("demonstrations")[0].metadata
            # the success-rate check counts the whole dataset's attempts (a re-run attempts none and keeps them)
            rate = next(c for c in demo_run.get_asset_check_evaluations() if c.check_name == DEMO_SUCCESS_RATE)
            partitions[key] |= {"episodes": meta["dagster/row_count"].value, "dataset": meta["dataset"].value,
                                "attempted": rate.metadata["attempted"].value}  # fmt: skip
            if rollouts and partitions[key]["episodes"]:
                partitions[key] |= _learn(instance, resources, key, rollouts, edge_length_m)
        if keypoint_images:
            partitions[key] |= _keypoints(instance, resources, key, edge_length_m)
        if on_partition is not None:
            on_partition(key, partitions[key])
    store = ArtifactStore(data_root)
    manifests = {name: f"{store.root}/manifests/{name}" for name in store.manifest_names()}
    return DemoReport(store.root, str(Path(instance.root_directory)), resources["settings"].path, manifests,
                      partitions)  # fmt: skip


ALL_ASSETS = [garment_templates, garment_meshes, texture_candidates, garments, demonstrations, policies,
              policy_evaluations, dagger_rounds, dagger_evaluations, keypoint_images, keypoint_models,
              keypoint_evaluations]  # fmt: skip
QUIET = {"loggers": {"console": {"config": {"log_level": "WARNING"}}}}
DEMO_TAGS = {"foldnet/source": "demo"}


def _learn(instance, resources, key: str, rollouts: int, edge_length_m: float | None) -> dict:
    """A tiny policy on the template's perfect demonstrations and its evaluation on ``rollouts`` held-out starts,
    then one KG-DAgger round of it (``rollouts`` attempts; a tiny policy rarely folds, so the round usually keeps
    nothing and its policy stays M_0) and the round policy's evaluation."""
    evaluation = {"rollouts": rollouts, "garments": rollouts, "workers": 1, "videos": 1, "max_steps": 100} | (
        {"edge_length_m": edge_length_m} if edge_length_m else {})  # fmt: skip
    run = dg.materialize(
        ALL_ASSETS, selection=[policies, policy_evaluations], instance=instance, resources=resources,
        partition_key=key, tags=DEMO_TAGS,
        run_config={"ops": {"policies": {"config": {"preset": "tiny"}},
                            "policy_evaluations": {"config": evaluation}}} | QUIET,
    )  # fmt: skip
    policy = run.asset_materializations_for_node("policies")[0].metadata
    meta = run.asset_materializations_for_node("policy_evaluations")[0].metadata
    night = (dt.date.today() - dt.timedelta(days=1)).isoformat()  # the partition the nightly schedule runs now
    round_config = {"keep": 1, "attempts_per_keep": rollouts, "preset": "tiny", "workers": 1, "max_steps": 100}
    round_run = dg.materialize(
        ALL_ASSETS, selection=[dagger_rounds, dagger_evaluations], instance=instance, resources=resources,
        partition_key=dg.MultiPartitionKey({"template": key, "night": night}), tags=DEMO_TAGS,
        run_config={"ops": {"dagger_rounds": {"config": round_config},
                            "dagger_evaluations": {"config": evaluation}}} | QUIET,
    )  # fmt: skip
    dagger = round_run.asset_materializations_for_node("dagger_rounds")[0].metadata
    return {"policy": policy["policy"].value, "success_rate": meta["success_rate"].value,
            "evaluation": meta["evaluation"].value, "dagger_round_kept": dagger["kept_now"].value}  # fmt: skip


def _keypoints(instance, resources, key: str, edge_length_m: float | None) -> dict:
    """The template's keypoint images (the `keypoint_images` setting), a tiny detector trained on them and its
    evaluation on images of two held-out garments: the lineage, not a detector worth using."""
    evaluation = {"garments": 2, "images": 8} | ({"edge_length_m": edge_length_m} if edge_length_m else {})
    run = dg.materialize(
        ALL_ASSETS, selection=[keypoint_images, keypoint_models, keypoint_evaluations], instance=instance,
        resources=resources, partition_key=key, tags=DEMO_TAGS,
        run_config={"ops": {"keypoint_models": {"config": {"preset": "tiny"}},
                            "keypoint_evaluations": {"config": evaluation}}} | QUIET,
    )  # fmt: skip
    images = run.asset_materializations_for_node("keypoint_images")[0].metadata
    scored = run.asset_materializations_for_node("keypoint_evaluations")[0].metadata
    return {"keypoint_images": images["dagster/row_count"].value, "keypoint_map": scored["map_4_8"].value,
            "keypoint_evaluation": scored["evaluation"].value}  # fmt: skip


def _grid(metadata) -> str | None:
    return metadata["preview_grid"].value if "preview_grid" in metadata else None
