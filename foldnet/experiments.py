"""Experiments (``foldnet experiment ...``): reproducible runs whose results (JSON + PNG) land in one folder."""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import asdict
from functools import partial
from pathlib import Path

import numpy as np

from stages.datasets import validate_dataset
from stages.executor import POOL, Executor
from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
from stages.folding.episode import RECOVERY
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest
from stages.garments.mesh import MeshConfig
from stages.learning.checkpoint import load_policy, read_config, training_garments
from stages.learning.config import PRESETS
from stages.learning.dagger import EXPERT, DaggerConfig
from stages.learning.data import load_demonstrations
from stages.learning.diagnose import open_loop_error
from stages.learning.evaluate import EvaluationRequest, RolloutConfig, evaluate_policy, paired_comparison
from stages.learning.loop import DaggerLoopRequest, TrainJob, dagger_loop, train_side_by_side
from stages.learning.monitor_audit import (
    REST_RADIUS_M,
    TRUTHS,
    VERDICTS,
    GraspRow,
    audit_rollouts,
    confusion,
    follow_sweep,
    rates,
    truth_sweep,
)
from stages.learning.train import train_policy
from stages.texturing.generate import textured_garments
from storage import ArtifactStore


def policy_experiment(data: Path, out: Path, template: str = "vest", demos: int = 300, garments: int = 100,
                      preset: str = "cpu", steps: int | None = None, rollouts: int = 50, workers: int = 2,
                      videos: int = 50, seed: int = 0, eval_seed: int = 1, max_steps: int = RolloutConfig().max_steps,
                      edge_length_m: float = MeshConfig.edge_length_m, executor: Executor = POOL) -> dict:  # fmt: skip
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
        dataset, DemoRequest(train_folders, demos, DemoConfig(), seed, workers, executor=executor), store,
        progress=True))  # fmt: skip
    if validate_dataset(dataset):
        raise RuntimeError(f"{dataset}: invalid dataset")
    chosen = PRESETS[preset].with_train(steps=steps)
    train = chosen.train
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
                                RolloutConfig(max_steps=max_steps), executor)  # fmt: skip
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


# ---- foldnet experiment demo-methods ------------------------------------------------------------------------------

ARMS = ("perfect", "noised", "kg_dagger")
PAIRS = (("kg_dagger", "noised"), ("noised", "perfect"), ("kg_dagger", "perfect"))  # the paper's order, pair by pair


def _demo_methods_layout(data: Path, template: str, seed: int) -> Path:
    return Path(data) / "experiments" / "demo-methods" / f"{template}-seed{seed}"


def demo_methods_datasets(store: ArtifactStore, work: Path, train_folders: list[tuple[str, str]], trajectories: int,
                          base: int, seed: int, workers: int,
                          executor: Executor = POOL) -> dict[str, Path]:  # fmt: skip
    """The scripted datasets of the three arms, each exactly as large as asked: ``perfect-base`` (``base``
    perfect episodes: KG-DAgger's M_0 trains on them), ``perfect-rest`` (the rest of the Perfect arm's
    ``trajectories``) and ``noised`` (``trajectories`` noised episodes). Attempts are capped at five per kept
    episode; each dataset resumes where it stopped."""
    made = {}
    for name, mode, keep, offset in (("perfect-base", "perfect", base, 0), ("perfect-rest", "perfect",
                                     trajectories - base, 1), ("noised", "noised", trajectories, 2)):  # fmt: skip
        root = work / "datasets" / name
        request = DemoRequest(train_folders, 5 * keep, DemoConfig(mode=mode), seed * 10 + offset, workers, keep,
                              executor)  # fmt: skip
        generate_demonstrations(root, request, store, progress=True)
        if validate_dataset(root):
            raise RuntimeError(f"{root}: invalid dataset")
        made[name] = root
    return made


class _SecondsLedger:
    """Wall seconds spent on each piece of a resumable experiment, summed over its invocations in ``path``: a
    re-run that finds a piece made adds almost nothing to it, so the totals say what making it took."""

    def __init__(self, path: Path):
        self.path = Path(path)
        if not self.path.is_file() and self.path.parent.is_dir() and any(self.path.parent.iterdir()):
            self._write({"note": "the ledger started on a work folder that held pieces already made: their "
                                 "seconds are missing here"})  # fmt: skip

    def _write(self, spent: dict) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(spent, indent=1))

    def spent(self) -> dict:
        return json.loads(self.path.read_text()) if self.path.is_file() else {}

    def __call__(self, name: str, make):
        start = time.perf_counter()
        try:
            return make()
        finally:  # an interrupted piece's time counts too: the next invocation resumes its work
            spent = self.spent()
            spent[name] = spent.get(name, 0.0) + time.perf_counter() - start
            self._write(spent)


def _evaluate_arm(policy_dir: Path, held_out: list[tuple[str, str]], count: int, seed: int, workers: int,
                  videos: int, config: RolloutConfig, executor: Executor = POOL) -> dict:  # fmt: skip
    """The arm's held-out evaluation (the same garments and initial-state seeds for every arm), made once."""
    out = policy_dir.parent.parent / "evaluations" / f"{policy_dir.name}-seed{seed}-n{count}"
    if not (out / "summary.json").is_file():
        request = EvaluationRequest(policy_dir, held_out, count, seed, workers, videos, config, executor)
        evaluate_policy(request, out, progress=True)
    return json.loads((out / "summary.json").read_text()) | {"folder": str(out)}


def demo_methods_experiment(data: Path, out: Path, template: str = "tshirt_short", trajectories: int = 200,
                            eval_count: int = 100, seed: int = 0, eval_seed: int = 1, garments: int = 100,
                            rounds: int = 1, preset: str = "cpu", steps: int | None = None, workers: int = 2,
                            videos: int = 4, max_steps: int = RolloutConfig().max_steps,
                            edge_length_m: float = MeshConfig.edge_length_m, attempts_per_keep: int = 20,
                            executor: Executor = POOL) -> dict:  # fmt: skip
    """Perfect vs Noised vs KG-DAgger with the same number of training trajectories (the paper's Fig. 7a).

    Perfect: ``trajectories`` perfect demonstrations. Noised: as many noised ones (grasps shifted, recovered by
    the expert). KG-DAgger: M_0 trains on the first half of the Perfect arm's demonstrations (its base set), then
    ``rounds`` rounds roll M_i out on M_0's training garments and keep equal shares of successful recovery
    episodes until the total is ``trajectories`` (less the remainder of that division); the arm's policy trains
    from scratch on all of them (the paper's final model). Every arm trains with the same preset and steps and is evaluated on the same ``eval_count``
    held-out garments of ``eval_seed`` with the same initial-state seeds. Each finished piece (dataset, policy,
    evaluation) is found again on a re-run, so an interrupted run resumes."""
    store = ArtifactStore(data)
    template_path = DEFAULT_TEMPLATES_DIR / f"{template}.yaml"
    work = _demo_methods_layout(data, template, seed)
    timed = _SecondsLedger(work / "seconds.json")

    def rows(count: int, garment_seed: int) -> list[tuple[str, str]]:
        meshes = MeshSetRequest(template_path, count=count, seed=garment_seed, config=MeshConfig(edge_length_m=edge_length_m))
        made = textured_garments(store, meshes, progress=True)
        return garment_folders(store, made.garments.rows)

    base = trajectories // 2
    train_rows = timed("garments_s", lambda: rows(garments, seed))
    datasets = timed("scripted_datasets_s", lambda: demo_methods_datasets(
        store, work, train_rows, trajectories, base, seed, workers, executor))  # fmt: skip
    chosen = PRESETS[preset].with_train(seed=seed, steps=steps)
    rollout = RolloutConfig(max_steps=max_steps)
    loop = DaggerLoopRequest([datasets["perfect-base"]], dict(train_rows), rounds, (trajectories - base) // rounds,
                             chosen, attempts_per_keep, seed=seed, workers=workers,
                             config=DaggerConfig(rollout=rollout), executor=executor)  # fmt: skip
    # Perfect, Noised and KG-DAgger's M_0 do not depend on each other: they train at once, a core each
    arm_data = {"perfect": [datasets["perfect-base"], datasets["perfect-rest"]], "noised": [datasets["noised"]]}
    jobs = [TrainJob(arm_data[arm], chosen, work / "policies" / arm, {"preset": preset, "arm": arm})
            for arm in arm_data] + [loop.m0_training(work)]  # fmt: skip
    trained = timed("perfect_noised_m0_train_s", lambda: train_side_by_side(jobs, workers, executor))
    policies = dict(zip(arm_data, trained))
    records = timed("kg_dagger_rounds_s", lambda: dagger_loop(work, loop, store))  # finds M_0 trained
    policies["kg_dagger"] = Path(records[-1]["policy"])
    held_out = timed("garments_s", lambda: rows(eval_count, eval_seed))
    results = {}
    for arm in ARMS:
        results[arm] = timed(f"{arm}_evaluate_s", partial(_evaluate_arm, policies[arm], held_out, eval_count,
                                                           eval_seed, workers, videos, rollout, executor))  # fmt: skip
        results[arm]["policy"] = str(policies[arm])
        results[arm]["episodes"] = sum(d["episodes"] for d in read_config(policies[arm])["datasets"])
        results[arm]["train_seconds"] = read_config(policies[arm]).get("train_seconds")
        results[arm]["rollout_profile"] = rollout_profile(results[arm]["folder"])
    out.mkdir(parents=True, exist_ok=True)
    result = {"experiment": "demo-methods", "template": template, "trajectories": trajectories, "base": base,
              "rounds": rounds, "dagger_rounds": records, "preset": preset, "steps": steps or PRESETS[preset].train.steps,
              "eval_count": eval_count, "seed": seed, "eval_seed": eval_seed, "arms": results,
              "datasets": {name: dataset_profile(root) for name, root in
                           [*datasets.items(), *((Path(r["dataset"]).name, Path(r["dataset"])) for r in records)]},
              "paired": {f"{a}_vs_{b}": asdict(paired_comparison(results[a]["folder"], results[b]["folder"]))
                         for a, b in PAIRS},
              "seconds": timed.spent()}  # fmt: skip
    (out / "results.json").write_text(json.dumps(result, indent=1))
    (out / "results.md").write_text(_arms_table(result))
    plot_arms(result, out / "success_rates.png")
    for arm in ARMS:
        _copy_strips(Path(results[arm]["folder"]), out, arm)
    return result


def dataset_profile(root: Path) -> dict:
    """What a demonstration dataset teaches: steps per stage (1 right, 2 before a failed grasp, 3 the failure, 4 the
    recovery, 5 after it), episodes with a recovery, and, for a KG-DAgger round, the share of steps the expert chose."""
    import pyarrow.dataset as ds

    files = sorted(str(f) for f in (Path(root) / "data").glob("chunk-*/*.parquet"))
    if not files:  # a round that kept nothing
        return {"episodes": 0, "steps": 0, "steps_per_stage": {}, "episodes_with_recovery": 0}
    dataset = ds.dataset(files, format="parquet")
    columns = [c for c in ("episode_index", "stage", "actor") if c in dataset.schema.names]
    frame = dataset.to_table(columns=columns).to_pandas()
    profile = {"episodes": int(frame["episode_index"].nunique()), "steps": len(frame),
               "steps_per_stage": {int(k): int(v) for k, v in frame["stage"].value_counts().sort_index().items()},
               "episodes_with_recovery": int(frame.loc[frame["stage"] == RECOVERY, "episode_index"].nunique())}  # fmt: skip
    if "actor" in frame:
        profile["expert_share"] = float((frame["actor"] == EXPERT).mean())
    return profile


def rollout_profile(evaluation: Path) -> dict:
    """What an arm's held-out rollouts looked like, folded against not: medians of the fold distance, the grasps the
    monitor judged and those it judged failed (no expert steps in at evaluation: the policy itself must grasp again),
    and how many flipped starts folded (how the rollouts ended is the evaluation summary's ``ended``)."""
    import pyarrow.parquet as pq

    rows = pq.read_table(Path(evaluation) / "rollouts.parquet").to_pylist()
    profile = {"flipped_folded": [sum(r["flipped"] and r["success"] for r in rows), sum(r["flipped"] for r in rows)]}
    for kind, group in (("folded", [r for r in rows if r["success"]]), ("failed", [r for r in rows if not r["success"]])):
        profile[kind] = {key: float(np.median([r[key] for r in group])) if group else None
                         for key in ("distance_m", "judged_grasps", "failed_grasps", "steps")}  # fmt: skip
    return profile


def _arms_table(result: dict) -> str:
    lines = ["| arm | trajectories | folded | success | 95% interval | failed grasps | train min |",
             "|---|---|---|---|---|---|---|"]  # fmt: skip
    for arm in ARMS:
        r = result["arms"][arm]
        lo, hi = r["interval_95"]
        minutes = (r.get("train_seconds") or float("nan")) / 60
        lines.append(f"| {arm} | {r['episodes']} | {r['successes']}/{r['rollouts']} | {r['success_rate']:.0%} | "
                     f"{lo:.0%}-{hi:.0%} | {r['failed_grasps']} | {minutes:.1f} |")  # fmt: skip
    lines += ["", "Pair by pair on the same starts (exact McNemar test):", "",
              "| arms | both folded | only the first | only the second | p |", "|---|---|---|---|---|"]  # fmt: skip
    for name, c in result["paired"].items():
        lines.append(f"| {name.replace('_vs_', ' vs ')} | {c['both_folded']} | {c['only_first']} | "
                     f"{c['only_second']} | {c['p_value']:.2f} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def plot_arms(result: dict, path: Path) -> None:
    """Success rate per arm with its 95% Wilson interval, as the paper's Fig. 7(a)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rates = [result["arms"][a]["success_rate"] for a in ARMS]
    low = [r - result["arms"][a]["interval_95"][0] for a, r in zip(ARMS, rates)]
    high = [result["arms"][a]["interval_95"][1] - r for a, r in zip(ARMS, rates)]
    fig, ax = plt.subplots(figsize=(5, 3.5), dpi=100)
    labels = [f"{a}\n({result['arms'][a]['episodes']})" for a in ARMS]
    ax.bar(labels, rates, yerr=[low, high], capsize=6, color=["tab:gray", "tab:blue", "tab:green"])
    ax.set_ylim(0, 1)
    ax.set_ylabel("held-out success rate")
    ax.set_title(f"{result['template']}: {result['eval_count']} rollouts per arm (95% CI)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _copy_strips(evaluation: Path, out: Path, arm: str) -> None:
    """A strip of one failed rollout of the arm (and one success), where recorded."""
    import pyarrow.parquet as pq

    for row in pq.read_table(evaluation / "rollouts.parquet").to_pylist():
        if row.get("video_path"):
            kind = "success" if row["success"] else "failure"
            target = out / f"{arm}_{kind}.png"
            if not target.exists():
                shutil.copy2((evaluation / row["video_path"]).with_suffix(".png"), target)


EXPERIMENTS["demo-methods"] = demo_methods_experiment


# ---- foldnet experiment monitor-audit -----------------------------------------------------------------------------


def _finite(value):
    """JSON without Infinity/NaN: non-finite floats as null."""
    if isinstance(value, float):
        return value if np.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


def monitor_audit_experiment(data: Path, policy: Path, out: Path, template: str = "vest", count: int = 16,
                             seed: int = 0, workers: int = 1, max_steps: int = RolloutConfig().max_steps,
                             radius_m: float = REST_RADIUS_M, executor: Executor = POOL) -> dict:  # fmt: skip
    """Are the keypoint monitor's verdicts on a policy's grasps right? ``count`` DAgger episodes of ``policy`` on
    its training garments (the ``template`` garments of ``data`` it trained on, round robin from starts
    ``episode_seed(seed, i)``, as a round draws them), every policy grasp recorded with the monitor's verdict and
    the simulator's ground truth (:mod:`stages.learning.monitor_audit`). ``out`` gets ``results.json`` (the
    confusion matrix, its rates, a ``follow_m`` sweep and every grasp) and ``monitor_audit.png``."""
    store = ArtifactStore(data)
    known = dict(garment_folders(store, store.manifest("garments").read({"template_name": template}).to_pylist()))
    trained = sorted(training_garments(policy) & set(known))
    if not trained:
        raise ValueError(f"none of {policy}'s training garments are {template} garments in {store.root}")
    started = time.perf_counter()
    config = DaggerConfig(rollout=RolloutConfig(max_steps=max_steps))
    episodes = audit_rollouts(str(Path(policy).resolve()), [(g, known[g]) for g in trained], count, seed, workers,
                              config, radius_m, executor)  # fmt: skip
    rows = [GraspRow(**{**g, "held_keypoints": tuple(g["held_keypoints"])}) for e in episodes for g in e["grasps"]]
    matrix = confusion(rows)
    opened = {}  # rollout -> its first policy close
    for r in rows:
        opened[r.rollout] = min(opened.get(r.rollout, r.close_step), r.close_step)
    first = [r for r in rows if r.close_step == opened[r.rollout]]  # each episode's first grasp (both grippers')
    result = {
        "experiment": "monitor-audit", "policy": str(policy), "template": template, "count": count, "seed": seed,
        "garments": len(trained), "radius_m": radius_m, "monitor": asdict(config.rollout.monitor),
        "truth": f"good: still closed when judged, holding the keypoint's vertex or one within {radius_m} m of it "
                 "along the rest mesh's edges", "grasps": len(rows), "matrix": matrix, "rates": rates(matrix),
        "first_grasps": {"matrix": confusion(first), "rates": rates(confusion(first))},
        "truth_sweep": truth_sweep(rows), "by_kind": _audit_kinds(rows), "follow_sweep": follow_sweep(rows, (0.04, 0.05, 0.06, 0.08, 0.10, 0.15)),
        "episodes": [{k: v for k, v in e.items() if k != "grasps"} for e in episodes],
        "rows": [asdict(r) for r in rows], "seconds": time.perf_counter() - started,
    }  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(_finite(result), indent=1))
    plot_audit(rows, matrix, out / "monitor_audit.png", f"{template}: {len(rows)} policy grasps, {count} episodes")
    return result


def _audit_kinds(rows: list[GraspRow]) -> dict[str, int]:
    """What the failed verdicts' grasps held: their keypoint, another keypoint, other cloth, nothing; and let go."""
    failed = [r for r in rows if r.verdict == "failed"]
    return {
        "failed_holding_target": sum(r.truth == "good" for r in failed),
        "failed_let_go_holding_target": sum(not r.closed_at_end and r.target_held_at_close for r in failed),
        "failed_holding_other_keypoint": sum(r.truth == "bad" and r.target_held_at_close is False
                                             and bool(r.held_keypoints) for r in failed),
        "failed_holding_other_cloth": sum(r.truth == "bad" and not r.target_held_at_close and not r.held_keypoints
                                          and r.held_at_close > 0 for r in failed),
        "failed_holding_nothing": sum(r.held_at_close == 0 for r in failed),
        "targets_not_assigned": sum(not r.assigned for r in rows),
    }  # fmt: skip


def plot_audit(rows: list[GraspRow], matrix: dict, path: Path, title: str) -> None:
    """Left: the confusion matrix as bars (verdict x truth); right: the jaws' distance to the judged keypoint at
    the close, by verdict and truth."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), dpi=100)
    x = np.arange(len(VERDICTS))
    for i, (truth, color) in enumerate(zip(TRUTHS, ("tab:green", "tab:red"))):
        counts = [matrix[v][truth] for v in VERDICTS]
        bars = left.bar(x + (i - 0.5) * 0.38, counts, 0.38, color=color, label=f"truly {truth}")
        left.bar_label(bars)
    left.set_xticks(x, [f"monitor: {v}" for v in VERDICTS])
    left.set_ylabel("policy grasps")
    left.legend()
    left.set_title(title)
    bins = np.linspace(0, 0.2, 21)
    for verdict, truth, color in (("good", "good", "tab:green"), ("failed", "good", "tab:orange"),
                                  ("failed", "bad", "tab:red"), ("good", "bad", "tab:purple")):  # fmt: skip
        d = [min(r.jaw_to_target_m, 0.199) for r in rows if r.verdict == verdict and r.truth == truth]
        if d:
            right.hist(d, bins, histtype="step", linewidth=2, color=color, label=f"{verdict} / truly {truth} ({len(d)})")
    right.set_xlabel("jaws to the judged keypoint at the close (m; last bin: farther)")
    right.set_ylabel("policy grasps")
    right.legend(title="monitor / truth")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


EXPERIMENTS["monitor-audit"] = monitor_audit_experiment
