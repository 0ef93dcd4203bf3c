"""Policies and their evaluations as store artifacts with manifest rows: what the pipeline's assets call.

A policy's id hashes the demonstration episodes it trains on, its configs and seed, so training again on the
same data with the same settings finds the policy already made. Training runs in ``<root>/training/<id>`` (a
crash resumes there) and only the finished checkpoint becomes the artifact ``artifacts/policy/<id>``.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path

from pydantic_core import to_jsonable_python

from stages.executor import POOL, Executor
from stages.folding.demos import dataset_folder
from storage import ArtifactStore, artifact_id, canonical_json, content_hash

from .checkpoint import CONFIG, LOSS_CURVE, POLICY_CODE_VERSION, WEIGHTS, read_config
from .config import Preset
from .evaluate import EvaluationRequest, RolloutConfig, evaluate_policy
from .train import train_policy

POLICY_STAGE = "learning.policies"
EVALUATION_STAGE = "learning.policy_evaluations"
EVALUATION_CODE_VERSION = "policy-eval-1"


@dataclass(frozen=True)
class PolicyRequest:
    template: str
    category: str
    preset_name: str
    preset: Preset
    modes: tuple[str, ...] = ("perfect",)  # demonstration datasets trained on (stages.folding.demos.dataset_folder)
    datasets: tuple[str, ...] = ()  # these dataset folders instead of the modes' (a DAgger round's M_i)
    extra: dict = field(default_factory=dict)  # more of what decides the policy (a round's index), in its params
    template_version: str = ""  # the template snapshot whose demonstration datasets the modes name


def _local_root(store: ArtifactStore) -> Path:
    if not store.is_local:
        raise ValueError(f"policies train and evaluate on local files; {store.root} is remote: use a local path or a "
                         f"mounted shared filesystem")  # fmt: skip
    return Path(store.root)


def dataset_roots(store: ArtifactStore, template: str, modes: tuple[str, ...], template_version: str) -> list[Path]:
    """The modes' demonstration datasets of this template version (those that exist; at least one)."""
    roots = [dataset_folder(_local_root(store), m, template, template_version) for m in modes]
    found = [r for r in roots if (r / "meta" / "info.json").is_file()]
    if not found:
        raise FileNotFoundError(f"no demonstration dataset for {template} at its current version "
                                f"({', '.join(map(str, roots))}): materialize demonstrations first")  # fmt: skip
    return found


def train_policy_artifact(store: ArtifactStore, request: PolicyRequest, partition: str | None = None,
                          run_id: str | None = None, progress: bool = False) -> dict:  # fmt: skip
    """Train (or find) the policy of ``request`` and return its ``policies`` manifest row (parents: the
    episodes of the datasets it trained on)."""
    roots = [Path(d) for d in request.datasets] or dataset_roots(store, request.template, request.modes,
                                                                 request.template_version)  # fmt: skip
    episodes = store.manifest("demonstrations").read({"dataset_root": [str(r.resolve()) for r in roots]})
    parents = sorted(episodes.column("id").to_pylist())
    params = {"preset": request.preset_name, "policy": request.preset.policy.model_dump(mode="json"),
              "train": request.preset.train.model_dump(mode="json"), "modes": list(request.modes),
              } | request.extra  # fmt: skip
    pid = artifact_id("policy", parents, params, request.preset.train.seed, POLICY_CODE_VERSION)
    manifest = store.manifest("policies")
    if pid in manifest.ids():
        return manifest.rows([pid])[0]
    work = _local_root(store) / "training" / pid
    result = train_policy(roots, request.preset.policy, request.preset.train, work, resume=True, progress=progress,
                          extra={"template": request.template, "preset": request.preset_name} | request.extra)
    with store.write_artifact("policy", pid) as tmp:
        for name in (WEIGHTS, CONFIG, LOSS_CURVE):
            shutil.copy2(work / name, tmp / name)
    path = store.artifact_path("policy", pid)
    digest, size = content_hash(store.fs, path)
    row = {
        "id": pid, "kind": "policy", "stage": POLICY_STAGE, "partition": partition, "parent_ids": parents,
        "params_json": canonical_json(params), "seed": request.preset.train.seed, "code_version": POLICY_CODE_VERSION,
        "content_hash": digest, "path": path, "size_bytes": size, "run_id": run_id,
        "template_name": request.template, "category": request.category,
        "observation": request.preset.policy.observation, "preset": request.preset_name, "steps": result.steps,
        "final_loss": result.final_loss, "episodes": result.episodes, "frames": result.frames,
        "dataset_roots": [str(r) for r in roots], "train_seconds": result.seconds,
    }  # fmt: skip
    manifest.append([row])
    shutil.rmtree(work, ignore_errors=True)
    return row


def evaluate_policy_artifact(store: ArtifactStore, policy_row: dict, garments: list[dict], rollouts: int, seed: int,
                             workers: int = 1, videos: int = 0, config: RolloutConfig = RolloutConfig(),
                             partition: str | None = None, run_id: str | None = None,
                             progress: bool = False, executor: Executor = POOL) -> dict:  # fmt: skip
    """Evaluate a ``policies`` row on held-out ``garments`` rows; the ``policy_evaluations`` row (parents: the
    policy and the garments). ``executor``: where the rollouts run (the results are the same)."""
    folders = [(g["id"], str(store.local_path(g["path"]))) for g in garments]
    params = {"rollouts": rollouts, "videos": videos, "config": canonical_json(to_jsonable_python(config))}
    parents = [policy_row["id"], *sorted(g["id"] for g in garments)]
    eid = artifact_id("policy_evaluation", parents, params, seed, EVALUATION_CODE_VERSION)
    manifest = store.manifest("policy_evaluations")
    if eid in manifest.ids():
        return manifest.rows([eid])[0]
    policy_dir = Path(store.local_path(policy_row["path"]))
    with store.write_artifact("policy_evaluation", eid) as tmp:
        request = EvaluationRequest(policy_dir, folders, rollouts, seed, workers, videos, config, executor)
        summary = evaluate_policy(request, tmp, progress=progress)
    path = store.artifact_path("policy_evaluation", eid)
    digest, size = content_hash(store.fs, path)
    row = {
        "id": eid, "kind": "policy_evaluation", "stage": EVALUATION_STAGE, "partition": partition,
        "parent_ids": parents, "params_json": canonical_json(params), "seed": seed,
        "code_version": EVALUATION_CODE_VERSION, "content_hash": digest, "path": path, "size_bytes": size,
        "run_id": run_id, "template_name": read_config(policy_dir).get("template"), "policy_id": policy_row["id"],
        "rollouts": summary.rollouts, "successes": summary.successes, "success_rate": summary.success_rate,
        "success_low_95": summary.interval_95[0], "success_high_95": summary.interval_95[1],
        "failed_grasps": sum(r["failed_grasps"] for r in summary.rows), "rollouts_per_hour": summary.rollouts_per_hour,
    }  # fmt: skip
    manifest.append([row])
    return row

