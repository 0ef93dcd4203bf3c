"""Training a diffusion policy on demonstration datasets: AdamW, cosine schedule with warm-up, EMA, checkpoints
that ``resume`` continues, a loss curve beside them."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from diffusers.optimization import get_cosine_schedule_with_warmup
from diffusers.training_utils import EMAModel
from tqdm import tqdm

from storage.atomic import atomic_path

from .checkpoint import LOSS_CURVE, TRAINING_STATE, read_config, save_checkpoint, saved_state
from .config import PolicyConfig, TrainConfig
from .data import Demonstrations, WindowSampler, load_demonstrations
from .diagnose import open_loop_error
from .normalize import RangeStats
from .policy import BINARY_DIMS, DiffusionPolicy, PolicyStats


@dataclass(frozen=True)
class TrainResult:
    out: Path
    steps: int
    final_loss: float  # mean over the last 100 steps
    seconds: float
    samples_per_second: float  # training, loader included
    loader_samples_per_second: float  # batch gathering alone
    frames: int
    episodes: int


def pick_device(requested: str) -> torch.device:
    if requested == "cuda" or (requested == "auto" and torch.cuda.is_available()):
        if not torch.cuda.is_available():
            raise RuntimeError("device 'cuda' requested but torch sees no CUDA device")
        return torch.device("cuda")
    return torch.device("cpu")


def fit_stats(data: Demonstrations) -> PolicyStats:
    env = None if data.environment_state is None else RangeStats.of(data.environment_state)
    return PolicyStats(RangeStats.of(data.action, BINARY_DIMS), RangeStats.of(data.state, BINARY_DIMS), env)


def train_policy(datasets: list[Path], policy_config: PolicyConfig, train_config: TrainConfig, out: Path,
                 resume: bool = False, progress: bool = True, extra: dict | None = None) -> TrainResult:  # fmt: skip
    """Train on every frame of ``datasets`` and write the policy folder ``out`` (see :mod:`.checkpoint`).

    ``resume`` continues the run saved in ``out`` (same datasets, same configs) from its last checkpoint; without
    it an existing policy folder is refused rather than overwritten."""
    out = Path(out)
    if (out / TRAINING_STATE).exists() and not resume:
        raise FileExistsError(f"{out}: holds a training run; pass --resume to continue it or choose another --out")
    if train_config.threads:
        torch.set_num_threads(train_config.threads)
    torch.manual_seed(train_config.seed)
    device = pick_device(train_config.device)
    data = load_demonstrations(datasets, policy_config.observation, tuple(policy_config.image_size_px),
                               out / "frame_cache")  # fmt: skip
    sampler = WindowSampler(data, policy_config)
    policy = DiffusionPolicy(policy_config, fit_stats(data)).to(device)
    if train_config.init_from and not (resume and (out / TRAINING_STATE).exists()):
        start_from(policy, Path(train_config.init_from))
    optimizer = torch.optim.AdamW(policy.parameters(), lr=train_config.learning_rate,
                                  weight_decay=train_config.weight_decay)  # fmt: skip
    schedule = get_cosine_schedule_with_warmup(optimizer, train_config.warmup_steps, train_config.steps)
    ema = EMAModel(policy.parameters(), decay=train_config.ema_max_decay, use_ema_warmup=True,
                   power=train_config.ema_power)  # fmt: skip
    rng = np.random.default_rng(train_config.seed)
    step, losses, seconds_before, open_loop = 0, [], 0.0, []
    if resume and (out / TRAINING_STATE).exists():
        step, losses, rng, seconds_before, open_loop = _restore(out, policy, optimizer, schedule, ema, data,
                                                                policy_config, train_config)  # fmt: skip
    extra = (extra or {}) | {"environment_names": data.environment_names}
    start, loader_s, first_step = time.perf_counter(), 0.0, step

    def checkpoint() -> None:
        seconds = seconds_before + time.perf_counter() - start
        if train_config.open_loop_samples:  # the EMA weights (what is evaluated) against the demonstrations
            ema.store(policy.parameters())
            ema.copy_to(policy.parameters())
            policy.eval()
            try:
                open_loop.append({"step": step} | open_loop_error(policy, data, train_config.open_loop_samples))
            finally:
                ema.restore(policy.parameters())
                policy.train()
        extra.update(train_seconds=seconds, samples_per_second=step * train_config.batch_size / seconds,
                     open_loop_error=open_loop[-1] if open_loop else None)  # fmt: skip
        ema_weights = dict(zip((n for n, _ in policy.named_parameters()), ema.shadow_params))
        save_checkpoint(out, policy, ema_weights, train_config, step, data.datasets, extra)
        state = {"step": step, "losses": losses, "seconds": seconds, "open_loop": open_loop,
                 "optimizer": optimizer.state_dict(),
                 "rng": rng.bit_generator.state,
                 "schedule": schedule.state_dict(), "ema": ema.state_dict(), "torch_rng": torch.get_rng_state()}
        with atomic_path(out / TRAINING_STATE) as tmp:  # a crash mid-save keeps the last checkpoint whole
            torch.save(state, tmp)
        plot_loss(losses, out / LOSS_CURVE, open_loop)

    policy.train()
    bar = tqdm(total=train_config.steps, initial=step, desc="train", unit="step", disable=not progress)
    try:
        while step < train_config.steps:
            t0 = time.perf_counter()
            batch = sampler.batch(rng.integers(0, len(sampler), train_config.batch_size), device)
            loader_s += time.perf_counter() - t0
            loss = policy.loss(batch)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            optimizer.step()
            schedule.step()
            ema.step(policy.parameters())
            step += 1
            losses.append(loss.item())
            bar.update()
            if step % 10 == 0:
                bar.set_postfix(loss=f"{np.mean(losses[-100:]):.4f}", lr=f"{schedule.get_last_lr()[0]:.1e}")
            if step % train_config.checkpoint_every == 0 or step == train_config.steps:
                checkpoint()
    finally:
        bar.close()
    seconds = time.perf_counter() - start
    samples = (step - first_step) * train_config.batch_size
    return TrainResult(
        out=out, steps=step, final_loss=float(np.mean(losses[-100:])) if losses else float("nan"), seconds=seconds,
        samples_per_second=samples / seconds if seconds else 0.0,
        loader_samples_per_second=samples / loader_s if loader_s else float("inf"),
        frames=len(data), episodes=sum(d.episodes for d in data.datasets),
    )  # fmt: skip


NORMALISERS = ("action_norm.", "state_norm.", "environment_norm.")


def start_from(policy: DiffusionPolicy, folder: Path) -> None:
    """Load another policy's EMA weights into ``policy`` (same network config); the normalisers keep the ranges
    fit on this run's data, which may be wider than the old run's."""
    saved = read_config(folder)
    if saved["policy"] != policy.config.model_dump(mode="json"):
        raise ValueError(f"train.init_from {folder}: its policy config differs from this run's; fine-tuning needs "
                         f"the same network")  # fmt: skip
    weights = {k: v for k, v in saved_state(folder, ema=True).items() if not k.startswith(NORMALISERS)}
    missing, unexpected = policy.load_state_dict(weights, strict=False)
    if unexpected or any(not k.startswith(NORMALISERS) for k in missing):
        raise ValueError(f"train.init_from {folder}: weights do not match (missing {missing}, unexpected {unexpected})")


def _restore(out, policy, optimizer, schedule, ema, data: Demonstrations, policy_config, train_config):
    saved = read_config(out)
    if [d["dataset_id"] for d in saved["datasets"]] != [d.dataset_id for d in data.datasets]:
        raise ValueError(f"{out}: --resume with other datasets than the run was started on "
                         f"({[d['root'] for d in saved['datasets']]})")  # fmt: skip
    if saved["policy"] != policy_config.model_dump(mode="json"):
        raise ValueError(f"{out}: --resume with another policy config than the run was started with")
    policy.load_state_dict(saved_state(out))
    state = torch.load(out / TRAINING_STATE, map_location="cpu", weights_only=False)
    optimizer.load_state_dict(state["optimizer"])
    schedule.load_state_dict(state["schedule"])
    ema.load_state_dict(state["ema"])
    torch.set_rng_state(state["torch_rng"])
    rng = np.random.default_rng()
    rng.bit_generator.state = state["rng"]
    # runs saved before time and open-loop tracking (policy-1 of 2026-12-21) lack them
    return state["step"], list(state["losses"]), rng, float(state.get("seconds", 0.0)), list(state.get("open_loop", []))


def plot_loss(losses: list[float], path: Path, open_loop: list[dict] | None = None) -> None:
    """The training loss per step and its running mean (log scale) and, where measured, the open-loop error of the
    checkpoints (see :func:`open_loop_error`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2 if open_loop else 1, figsize=(11 if open_loop else 6, 3.5), dpi=100, squeeze=False)
    ax = axes[0, 0]
    if losses:
        steps = np.arange(1, len(losses) + 1)
        window = max(1, len(losses) // 50)
        smooth = np.convolve(losses, np.ones(window) / window, mode="valid")
        ax.plot(steps, losses, lw=0.5, alpha=0.35, label="loss")
        ax.plot(steps[window - 1 :], smooth, lw=1.5, label=f"mean of {window}")
        ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("masked denoising loss")
    ax.legend()
    if open_loop:
        ax = axes[0, 1]
        steps = [r["step"] for r in open_loop]
        for g in ("left", "right"):
            ax.plot(steps, [r[f"{g}_median_mm"] for r in open_loop], marker="o", label=f"{g} gripper, median")
        ax.set_xlabel("step")
        ax.set_ylabel("open-loop action error (mm)")
        ax.set_ylim(bottom=0)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
