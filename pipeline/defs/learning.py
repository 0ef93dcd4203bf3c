"""Learning assets: a diffusion policy per template, trained on its demonstration datasets, and its closed-loop
evaluation on held-out garments. Manual (or scheduled) materializations: training is the expensive stage."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import sys
import warnings
from pathlib import Path

import dagster as dg

from stages.garments.generate import MeshSetRequest, template_artifact_id
from stages.garments.keypoints import Category
from stages.garments.mesh import MeshConfig
from stages.garments.template import load_template
from stages.learning.artifacts import (
    EVALUATION_CODE_VERSION,
    PolicyRequest,
    evaluate_policy_artifact,
    train_policy_artifact,
)
from stages.learning.checkpoint import POLICY_CODE_VERSION
from stages.learning.config import PRESETS
from stages.learning.evaluate import RolloutConfig
from stages.texturing.generate import textured_garments

from .checks import evaluation_check_spec, evaluation_interval_check, policy_check_spec, policy_checkpoint_check
from .demonstrations import demonstrations
from .outputs import thumbnail_markdown, versioned_output
from .partitions import template_partitions
from .resources import ExecutorResource, StoreResource, TemplatesResource

with warnings.catch_warnings():  # the mapping is marked beta; it is the documented way to read a 1-D upstream
    warnings.simplefilter("ignore", dg.BetaWarning)
    _ALL_MODES = dg.MultiToSingleDimensionPartitionMapping("template")


class PolicyConfig(dg.Config):
    preset: str = "cpu"  # tiny (seconds, folds nothing) | cpu (keypoints, about an hour on 2 cores) | paper (GPU)
    modes: list[str] = ["perfect"]  # noqa: RUF012 - pydantic copies it; the demonstration datasets trained on
    steps: int | None = None  # override the preset's optimizer steps
    seed: int = 0


@dg.asset(
    partitions_def=template_partitions,
    deps=[dg.AssetDep(demonstrations, partition_mapping=_ALL_MODES)],
    code_version=POLICY_CODE_VERSION,
    group_name="learning",
    kinds={"pytorch", "safetensors"},
    check_specs=[policy_check_spec("policies")],
)
def policies(context: dg.AssetExecutionContext, config: PolicyConfig, store: StoreResource,
             templates: TemplatesResource):  # fmt: skip
    """A diffusion policy trained on the demonstration datasets of this template's current version
    (`<data>/datasets/<mode>/<template>/<template version>`): weights + EMA, config, normalisation, loss curve.
    Parents: the episodes it trained on."""
    if config.preset not in PRESETS:
        raise ValueError(f"preset {config.preset!r}: one of {', '.join(PRESETS)}")
    chosen = PRESETS[config.preset].with_train(seed=config.seed, steps=config.steps)
    template = context.partition_key
    current = load_template(templates.path(template))
    request = PolicyRequest(template, Category(current.category).value, config.preset, chosen, tuple(config.modes),
                            template_version=template_artifact_id(current))  # fmt: skip
    artifact_store = store.store()
    row = train_policy_artifact(artifact_store, request, context.partition_key, context.run.run_id,
                                progress=sys.stderr.isatty())  # fmt: skip
    metadata = {
        "policy": dg.MetadataValue.path(row["path"]), "preset": row["preset"], "observation": row["observation"],
        "steps": row["steps"], "final_loss": round(row["final_loss"], 5), "episodes": row["episodes"],
        "frames": row["frames"], "train_minutes": round(row["train_seconds"] / 60, 2),
        "template_version": request.template_version,
    }  # fmt: skip
    with open(f"{row['path']}/loss_curve.png", "rb") as f:
        metadata["loss_curve"] = dg.MetadataValue.md(thumbnail_markdown(f.read(), width_px=600))
    yield versioned_output([row["id"]], row["id"], metadata)
    yield policy_checkpoint_check(Path(artifact_store.local_path(row["path"])))


class PolicyEvaluationConfig(dg.Config):
    rollouts: int = 50
    garments: int = 50  # held-out garments, made with `garments_seed` (never the training garments' seed)
    garments_seed: int = 1_000_000
    seed: int = 0  # rollout i starts from the demonstrations' start i of this seed
    workers: int = 2
    videos: int = 4
    max_steps: int = RolloutConfig().max_steps  # the paper's cut-off
    edge_length_m: float = MeshConfig.edge_length_m  # the held-out garments' mesh resolution, metres


@dg.asset(
    partitions_def=template_partitions,
    ins={"policies": dg.AssetIn()},
    code_version=EVALUATION_CODE_VERSION,
    group_name="learning",
    kinds={"parquet", "mp4"},
    check_specs=[evaluation_check_spec("policy_evaluations")],
)
def policy_evaluations(context: dg.AssetExecutionContext, config: PolicyEvaluationConfig, store: StoreResource,
                       templates: TemplatesResource, executor: ExecutorResource, policies: list):  # fmt: skip
    """Closed-loop rollouts of the template's policy on held-out garments in the simulator: success rate with its
    95 % Wilson interval, one row per rollout, videos and a summary picture."""
    artifact_store = store.store()
    policy_row = artifact_store.manifest("policies").rows(policies)[0]
    yield from evaluate_on_held_out(context, config, artifact_store, templates, executor, context.partition_key,
                                    policy_row)  # fmt: skip


def evaluate_on_held_out(context: dg.AssetExecutionContext, config: PolicyEvaluationConfig, artifact_store,
                         templates: TemplatesResource, executor: ExecutorResource, template: str, policy_row: dict,
                         **metadata):  # fmt: skip
    """A ``policies`` row evaluated on the template's held-out garments: the asset output, with the success rate
    and its interval, the rollouts and a summary picture (plus ``metadata``) as metadata, then its check."""
    meshes = MeshSetRequest(templates.path(template), count=config.garments, seed=config.garments_seed,
                            config=MeshConfig(edge_length_m=config.edge_length_m),
                            partition=template, run_id=context.run.run_id)  # fmt: skip
    made = textured_garments(artifact_store, meshes)
    rollout = RolloutConfig(max_steps=config.max_steps)
    row = evaluate_policy_artifact(artifact_store, policy_row, made.garments.rows, config.rollouts, config.seed,
                                   config.workers, config.videos, rollout, partition=template,
                                   run_id=context.run.run_id, progress=sys.stderr.isatty(),
                                   executor=executor.executor())  # fmt: skip
    lo, hi = row["success_low_95"], row["success_high_95"]
    metadata = {
        "evaluation": dg.MetadataValue.path(row["path"]), "success_rate": round(row["success_rate"], 3),
        "success_95": f"{lo:.0%}-{hi:.0%}", "rollouts": row["rollouts"], "failed_grasps": row["failed_grasps"],
        "rollouts_per_hour": round(row["rollouts_per_hour"], 1),
    } | metadata  # fmt: skip
    with open(f"{row['path']}/summary.png", "rb") as f:
        metadata["summary"] = dg.MetadataValue.md(thumbnail_markdown(f.read(), width_px=700))
    yield versioned_output([row["id"]], row["id"], metadata)
    yield evaluation_interval_check(row, Path(artifact_store.local_path(row["path"])) / "rollouts.parquet")
