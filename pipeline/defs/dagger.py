"""KG-DAgger rounds as assets, one round per template and night, and the schedule that runs them.

Partitioning: template x night, with each night's round depending on the previous night's. Dagster allows an
asset to depend on itself only along a time dimension, and forbids cycles between two assets (round data ->
policy -> next round's data), so one asset, ``dagger_rounds``, does a whole round: roll the latest policy out
with expert recovery, write the round's dataset, train the next policy on the base data plus every round so far.
The graph shows ``policies`` (M_0) -> ``dagger_rounds`` (a self-dependency) -> ``dagger_evaluations``; the
manifests hold the per-artifact chain (M_i's parents are the round's episodes, whose parents are M_{i-1} and
their garments). Dynamic round partitions added by a sensor would lose that graph edge between rounds.
"""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import datetime as dt
import json
import os
import sys
import warnings
import zlib
from pathlib import Path

import dagster as dg

from stages.garments.keypoints import Category
from stages.garments.template import load_template
from stages.learning.artifacts import (
    EVALUATION_CODE_VERSION,
    PolicyRequest,
    train_policy_artifact,
)
from stages.learning.checkpoint import read_config, training_garments
from stages.learning.config import PRESETS
from stages.learning.dagger import (
    DAGGER_CODE_VERSION,
    DaggerConfig,
    DaggerRoundRequest,
    round_episodes,
    run_dagger_round,
)
from stages.learning.evaluate import RolloutConfig

from .checks import (
    DATASET_VALID,
    dataset_check,
    evaluation_check_spec,
    nothing_to_check,
    policy_check_spec,
    policy_checkpoint_check,
    spec,
)
from .learning import PolicyEvaluationConfig, evaluate_on_held_out, policies
from .outputs import versioned_output
from .partitions import template_partitions
from .resources import ExecutorResource, StoreResource, TemplatesResource
from .run_tags import GPU_RUN_TAGS

NIGHTS_START = "2026-12-01"
nights = dg.DailyPartitionsDefinition(start_date=NIGHTS_START)
round_partitions = dg.MultiPartitionsDefinition({"template": template_partitions, "night": nights})
#: the setting that starts the nightly schedule running (else it is off until toggled on in the UI)
NIGHTLY_ENV = "FOLDNET_NIGHTLY_DAGGER"

with warnings.catch_warnings():
    warnings.simplefilter("ignore", dg.BetaWarning)
    _PREVIOUS_NIGHT = dg.MultiPartitionMapping({
        "template": dg.DimensionPartitionMapping("template", dg.IdentityPartitionMapping()),
        "night": dg.DimensionPartitionMapping("night", dg.TimeWindowPartitionMapping(
            start_offset=-1, end_offset=-1, allow_nonexistent_upstream_partitions=True)),
    })  # fmt: skip
    _TEMPLATE = dg.MultiToSingleDimensionPartitionMapping("template")


def round_policies(store, template: str) -> list[dict]:
    """The template's policies that came out of finished rounds, oldest round first."""
    rows = store.manifest("policies").read({"template_name": template}).to_pylist()
    made = [r for r in rows if "dagger_round" in json.loads(r["params_json"])]
    return sorted(made, key=lambda r: json.loads(r["params_json"])["dagger_round"])


def base_policy(store, template: str) -> dict:
    """M_0: the template's latest policy trained on scripted demonstrations (the ``policies`` asset)."""
    rows = [r for r in store.manifest("policies").read({"template_name": template}).to_pylist()
            if "dagger_round" not in json.loads(r["params_json"])]  # fmt: skip
    if not rows:
        raise dg.Failure(f"no policy for {template} yet: materialize `policies` (M_0) first")
    return rows[-1]


def earlier_rounds(store, template: str, night: str) -> list[dict]:
    """The policies of the template's rounds that finished on nights before ``night``, oldest first (a failed
    round left no policy row)."""
    return [r for r in round_policies(store, template) if json.loads(r["params_json"])["night"] < night]


def parent_policy(store, template: str, night: str) -> dict:
    """The policy a round rolls out: the newest from a round of an earlier night that finished (a failed round
    is not built upon), else M_0."""
    earlier = earlier_rounds(store, template, night)
    return earlier[-1] if earlier else base_policy(store, template)


class DaggerRoundConfig(dg.Config):
    keep: int = 50  # successful episodes the round keeps
    attempts_per_keep: int = 20  # the round gives up after this many rollouts per episode to keep
    preset: str = "cpu"
    steps: int | None = None  # override the preset's optimizer steps
    fine_tune: bool = False  # M_i starts from M_i-1's weights (else from scratch, as the paper's final model)
    expert_takes_stalls: bool = False  # off: the paper gates on grasp failures only
    workers: int = 2
    max_steps: int = RolloutConfig().max_steps


@dg.asset(
    partitions_def=round_partitions,
    deps=[dg.AssetDep("dagger_rounds", partition_mapping=_PREVIOUS_NIGHT),
          dg.AssetDep(policies, partition_mapping=_TEMPLATE)],
    code_version=DAGGER_CODE_VERSION,
    group_name="learning",
    kinds={"lerobot", "pytorch"},
    check_specs=[spec(DATASET_VALID, "dagger_rounds", "the round's LeRobot dataset passes validate_dataset"),
                 policy_check_spec("dagger_rounds")],
)  # fmt: skip
def dagger_rounds(context: dg.AssetExecutionContext, config: DaggerRoundConfig, store: StoreResource,
                  templates: TemplatesResource, executor: ExecutorResource):  # fmt: skip
    """One KG-DAgger round: the template's latest policy M_i rolled out on its training garments, failed grasps
    recovered by the expert, the successful episodes written as `<data>/datasets/kg_dagger/<template>/<night>`,
    and M_i+1 trained on the base demonstrations plus every round so far (a round that kept nothing trains nothing:
    M_i stays the current policy)."""
    keys = context.partition_key.keys_by_dimension
    template, night = keys["template"], keys["night"]
    artifact_store = store.store()
    parent = parent_policy(artifact_store, template, night)
    round_index = len(earlier_rounds(artifact_store, template, night)) + 1
    known = {r["id"]: str(artifact_store.local_path(r["path"]))
             for r in artifact_store.manifest("garments").read({"template_name": template}).to_pylist()}  # fmt: skip
    garments = [(g, known[g]) for g in sorted(training_garments(parent["path"])) if g in known]
    root = Path(artifact_store.root) / "datasets" / "kg_dagger" / template / night
    dagger = DaggerConfig(rollout=RolloutConfig(max_steps=config.max_steps),
                          expert_takes_stalls=config.expert_takes_stalls)  # fmt: skip
    request = DaggerRoundRequest(Path(parent["path"]), garments, config.attempts_per_keep * config.keep, round_index,
                                 zlib.crc32(f"{template}/{night}".encode()), config.workers, config.keep, dagger,
                                 parent["id"], executor=executor.executor())  # fmt: skip
    summary = run_dagger_round(root, request, artifact_store, progress=sys.stderr.isatty(),
                               partition=template, run_id=context.run.run_id)  # fmt: skip
    metadata = {
        "round": round_index, "rolled_out": parent["id"], "kept_now": summary.kept, "attempted_now": summary.attempted,
        "round_success_rate": round(summary.success_rate, 3), "failed_grasps_recovered": summary.failures_recovered,
        "dataset": dg.MetadataValue.path(str(root)),
    }  # fmt: skip
    if not round_episodes(root):  # nothing to learn from: the parent stays the current policy
        context.log.warning(f"round {round_index} of {template} kept no episode in {summary.attempted} rollouts of "
                            f"{parent['id']}; no new policy")  # fmt: skip
        yield versioned_output([parent["id"]], parent["id"], metadata | {"new_policy": False})
        yield nothing_to_check(DATASET_VALID, "the round kept no episode: no dataset")
        yield policy_checkpoint_check(Path(artifact_store.local_path(parent["path"])))
        return
    datasets = [d["root"] for d in read_config(parent["path"])["datasets"]]
    datasets = [*dict.fromkeys([*datasets, str(root)])]  # the parent's data (base + earlier rounds) and this round
    preset = PRESETS[config.preset].with_train(steps=config.steps,
                                               init_from=parent["path"] if config.fine_tune else None)  # fmt: skip
    category = Category(load_template(templates.path(template)).category).value
    row = train_policy_artifact(artifact_store, PolicyRequest(
        template, category, config.preset, preset, ("kg_dagger",),
        tuple(datasets), {"dagger_round": round_index, "night": night, "rolled_out": parent["id"]},
    ), template, context.run.run_id, progress=sys.stderr.isatty())  # fmt: skip
    metadata |= {"new_policy": True, "policy": dg.MetadataValue.path(row["path"]), "episodes_trained_on": row["episodes"]}
    yield versioned_output([row["id"]], row["id"], metadata)
    yield dataset_check(root)
    yield policy_checkpoint_check(Path(artifact_store.local_path(row["path"])))


@dg.asset(
    partitions_def=round_partitions,
    ins={"dagger_rounds": dg.AssetIn()},
    code_version=EVALUATION_CODE_VERSION,
    group_name="learning",
    kinds={"parquet", "mp4"},
    check_specs=[evaluation_check_spec("dagger_evaluations")],
)
def dagger_evaluations(context: dg.AssetExecutionContext, config: PolicyEvaluationConfig, store: StoreResource,
                       templates: TemplatesResource, executor: ExecutorResource, dagger_rounds: list):  # fmt: skip
    """The round's policy on held-out garments: its success rate (plotted across rounds in the UI) and interval."""
    template = context.partition_key.keys_by_dimension["template"]
    artifact_store = store.store()
    policy_row = artifact_store.manifest("policies").rows(dagger_rounds)[0]
    round_index = json.loads(policy_row["params_json"]).get("dagger_round", 0)  # 0: M_0 (no round kept anything)
    yield from evaluate_on_held_out(context, config, artifact_store, templates, executor, template, policy_row,
                                    round=round_index)  # fmt: skip


nightly_round_job = dg.define_asset_job("nightly_dagger_round", selection=[dagger_rounds, dagger_evaluations],
                                        tags=GPU_RUN_TAGS)  # the round trains M_i+1  # fmt: skip


@dg.schedule(job=nightly_round_job, cron_schedule="0 2 * * *",
             default_status=dg.DefaultScheduleStatus.RUNNING if os.environ.get(NIGHTLY_ENV) == "1"
             else dg.DefaultScheduleStatus.STOPPED)  # fmt: skip
def nightly_dagger_round(context: dg.ScheduleEvaluationContext, store: StoreResource):
    """At 02:00, one round (and its evaluation) per template that has a policy: last night's partition, rolling
    out the newest policy of a finished round (or M_0). Off by default: toggle it on in the UI, or set
    FOLDNET_NIGHTLY_DAGGER=1."""
    night = (context.scheduled_execution_time - dt.timedelta(days=1)).strftime("%Y-%m-%d")  # the night just over
    artifact_store = store.store()
    templates = sorted({r["template_name"] for r in artifact_store.manifest("policies").read().to_pylist()})
    for template in templates:
        parent = parent_policy(artifact_store, template, night)
        yield dg.RunRequest(
            run_key=f"{template}/{night}", partition_key=dg.MultiPartitionKey({"template": template, "night": night}),
            tags={"foldnet/rolls_out": parent["id"]},
        )  # fmt: skip
