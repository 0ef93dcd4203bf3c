"""Experiments (``foldnet experiment ...``): reproducible runs whose results (JSON + PNG) land in one folder."""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

from stages.datasets import validate_dataset
from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest
from stages.learning.checkpoint import load_policy, read_config
from stages.learning.config import PRESETS
from stages.learning.data import load_demonstrations
from stages.learning.diagnose import open_loop_error
from stages.garments.mesh import MeshConfig
from stages.learning.evaluate import EvaluationRequest, RolloutConfig, evaluate_policy
from stages.learning.train import train_policy
from stages.texturing.generate import textured_garments
from storage import ArtifactStore


def policy_experiment(data: Path, out: Path, template: str = "vest", demos: int = 300, garments: int = 100,
                      preset: str = "cpu", steps: int | None = None, rollouts: int = 50, workers: int = 2,
                      videos: int = 50, seed: int = 0, eval_seed: int = 1, max_steps: int = RolloutConfig().max_steps,
                      edge_length_m: float = MeshConfig.edge_length_m) -> dict:  # fmt: skip
    """Perfect-mode demonstrations of ``template`` (``demos`` attempts over ``garments`` garments of ``seed``) ->
    a ``preset`` policy -> ``rollouts`` closed-loop rollouts on held-out garments of ``eval_seed``. Work files go
    under ``data`` (re-running finds what is made and resumes training); ``out`` gets ``result.json``, the loss
    curve, the evaluation summary and rollout strips."""
    store = ArtifactStore(data)
    template_path = DEFAULT_TEMPLATES_DIR / f"{template}.yaml"
    timings = {}
    meshes = MeshConfig(edge_length_m=edge_length_m)

    def timed(name, fn):
        start = time.perf_counter()
        value = fn()
        timings[name] = time.perf_counter() - start
        return value

    dataset = Path(data) / "datasets" / "perfect" / template
    training_meshes = MeshSetRequest(template_path, count=garments, seed=seed, config=meshes)
    train_folders = timed("garments_s", lambda: garment_folders(
        store, textured_garments(store, training_meshes, progress=True).garments.rows))  # fmt: skip
    summary = timed("demos_s", lambda: generate_demonstrations(
        dataset, DemoRequest(train_folders, demos, DemoConfig(), seed, workers), store, progress=True))  # fmt: skip
    if validate_dataset(dataset):
        raise RuntimeError(f"{dataset}: invalid dataset")
    chosen = PRESETS[preset]
    train = chosen.train.model_copy(update={"steps": steps} if steps else {})
    policy_dir = Path(data) / "policies" / f"{template}-{preset}-{train.steps}"
    trained = timed("train_s", lambda: train_policy([dataset], chosen.policy, train, policy_dir, resume=True,
                                                    extra={"preset": preset, "template": template}))  # fmt: skip
    policy = read_config(policy_dir)
    open_loop = open_loop_error(load_policy(policy_dir), load_demonstrations([dataset], chosen.policy.observation))
    held_out = garment_folders(store, textured_garments(
        store, MeshSetRequest(template_path, count=rollouts, seed=eval_seed, config=meshes), progress=True
    ).garments.rows)  # fmt: skip
    evaluation_dir = Path(data) / "evaluations" / f"{policy_dir.name}-seed{eval_seed}"
    request = EvaluationRequest(policy_dir, held_out, rollouts, eval_seed, workers, videos,
                                RolloutConfig(max_steps=max_steps))  # fmt: skip
    evaluation = timed("evaluate_s", lambda: evaluate_policy(request, evaluation_dir, progress=True))
    out.mkdir(parents=True, exist_ok=True)
    shutil.copy2(policy_dir / "loss_curve.png", out / "loss_curve.png")
    shutil.copy2(evaluation_dir / "summary.png", out / "evaluation_summary.png")
    rows = evaluation.rows
    for kind in (True, False):  # one strip of a successful rollout and one of a failed one, where recorded
        recorded = [r for r in rows if r["success"] == kind and r.get("video_path")]
        if recorded:
            strip = (evaluation_dir / recorded[0]["video_path"]).with_suffix(".png")
            shutil.copy2(strip, out / f"{'success' if kind else 'failure'}_rollout_{recorded[0]['rollout']:03d}.png")
    result = {
        "experiment": "policy", "template": template, "preset": preset, "seed": seed, "eval_seed": eval_seed,
        "demonstrations": {"episodes": trained.episodes, "frames": trained.frames, "garments": garments,
                           "attempted_now": summary.attempted, "kept_now": summary.kept},
        "training": {"steps": trained.steps, "final_loss": trained.final_loss,
                     "minutes": policy.get("train_seconds", float("nan")) / 60,
                     "samples_per_second": policy.get("samples_per_second"),
                     "open_loop_error": open_loop},
        "evaluation": {"rollouts": evaluation.rollouts, "successes": evaluation.successes,
                       "success_rate": evaluation.success_rate, "interval_95": list(evaluation.interval_95),
                       "rollouts_per_hour": evaluation.rollouts_per_hour,
                       "ended": {e: sum(r["ended"] == e for r in rows) for e in ("stalled", "max_steps", "diverged")},
                       "failed_grasps": sum(r["failed_grasps"] for r in rows),
                       "rollouts_table": [{k: r[k] for k in ("rollout", "garment_id", "success", "distance_m",
                                                             "steps", "ended", "failed_grasps", "flipped")}
                                          for r in rows]},
        "seconds": timings,
    }  # fmt: skip
    (out / "result.json").write_text(json.dumps(result, indent=1))
    return result


EXPERIMENTS = {"policy": policy_experiment}
