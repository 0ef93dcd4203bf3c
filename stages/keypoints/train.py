"""Training the heatmap detector: pixel-wise BCE against Gaussian targets, AdamW with a cosine schedule after a
linear warm-up, an EMA of the weights (what is evaluated), checkpoints that ``resume`` continues, a loss curve."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F
from tqdm import tqdm

from stages.learning.train import pick_device
from storage.atomic import atomic_path

from .checkpoint import LOSS_CURVE, TRAINING_STATE, read_config, save_detector, saved_state
from .config import DetectorConfig, TrainConfig
from .data import KeypointFolders
from .model import HeatmapUNet


@dataclass(frozen=True)
class TrainResult:
    out: Path
    steps: int
    first_loss: float  # mean of the first 10 steps
    final_loss: float  # mean of the last 50 steps
    seconds: float
    samples_per_second: float
    images: int


def _schedule(train: TrainConfig):
    def factor(step: int) -> float:
        if step < train.warmup_steps:
            return (step + 1) / train.warmup_steps
        progress = (step - train.warmup_steps) / max(1, train.steps - train.warmup_steps)
        return 0.5 * (1 + math.cos(math.pi * min(progress, 1.0)))

    return factor


def heatmap_loss(logits: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Pixel-wise binary cross-entropy (logistic regression on the Gaussian blobs)."""
    return F.binary_cross_entropy_with_logits(logits, target)


def train_detector(folders: list[Path], detector: DetectorConfig, train: TrainConfig, out: Path, resume: bool = False,
                   progress: bool = True, extra: dict | None = None) -> TrainResult:  # fmt: skip
    """Train on every labelled image of ``folders`` (COCO keypoint folders of one category) into ``out``."""
    out, device = Path(out), pick_device(train.device)
    started = (out / TRAINING_STATE).exists()
    if started and not resume:
        raise FileExistsError(f"{out}: holds a training run; pass --resume to continue it or choose another --out")
    torch.set_num_threads(train.threads or torch.get_num_threads())
    torch.manual_seed(train.seed)
    data = KeypointFolders(folders, detector, train.augment, train.seed)
    model = HeatmapUNet(detector, len(data.names)).to(device)
    ema = torch.optim.swa_utils.AveragedModel(model, multi_avg_fn=torch.optim.swa_utils.get_ema_multi_avg_fn(
        train.ema_decay), use_buffers=True)  # fmt: skip
    optimizer = torch.optim.AdamW(model.parameters(), lr=train.learning_rate, weight_decay=train.weight_decay)
    schedule = torch.optim.lr_scheduler.LambdaLR(optimizer, _schedule(train))
    step, losses, seconds_before = 0, [], 0.0
    record = {"category": data.category, "channels": data.names, "train": train.model_dump(mode="json"),
              "datasets": [str(Path(f).resolve()) for f in folders], "images": len(data)} | (extra or {})  # fmt: skip
    if resume and started:
        saved = read_config(out)
        if saved["detector"] != detector.model_dump(mode="json") or saved["datasets"] != record["datasets"]:
            raise ValueError(f"{out}: --resume with another detector config or other datasets than the run's")
        model.load_state_dict(saved_state(out, ema=False))
        ema.module.load_state_dict(saved_state(out, ema=True))
        state = torch.load(out / TRAINING_STATE, map_location="cpu", weights_only=False)
        optimizer.load_state_dict(state["optimizer"])
        schedule.load_state_dict(state["schedule"])
        step, losses, seconds_before = state["step"], list(state["losses"]), state["seconds"]
        ema.n_averaged.fill_(step)
    start, first = time.perf_counter(), step

    def checkpoint() -> None:
        seconds = seconds_before + time.perf_counter() - start
        save_detector(out, model, ema.module.state_dict(), record | {
            "step": step, "train_seconds": seconds, "final_loss": float(np.mean(losses[-50:])),
            "samples_per_second": step * train.batch_size / seconds if seconds else 0.0})  # fmt: skip
        with atomic_path(out / TRAINING_STATE) as tmp:
            torch.save({"step": step, "losses": losses, "seconds": seconds, "optimizer": optimizer.state_dict(),
                        "schedule": schedule.state_dict()}, tmp)  # fmt: skip
        plot_losses(losses, out / LOSS_CURVE)

    loader = torch.utils.data.DataLoader(data, batch_size=train.batch_size, shuffle=True, drop_last=False,
                                         num_workers=train.workers, generator=torch.Generator().manual_seed(
                                             train.seed + step))  # fmt: skip
    model.train()
    bar = tqdm(total=train.steps, initial=step, desc="train keypoints", unit="step", disable=not progress)
    try:
        while step < train.steps:
            for images, target in loader:
                loss = heatmap_loss(model(images.to(device)), target.to(device))
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
                schedule.step()
                ema.update_parameters(model)
                step += 1
                losses.append(loss.item())
                bar.update()
                bar.set_postfix(loss=f"{np.mean(losses[-20:]):.5f}")
                if step % train.checkpoint_every == 0 or step == train.steps:
                    checkpoint()
                if step >= train.steps:
                    break
            data.epoch += 1  # new augmentations each pass
    finally:
        bar.close()
    seconds = time.perf_counter() - start
    return TrainResult(
        out=out, steps=step, first_loss=float(np.mean(losses[:10])), final_loss=float(np.mean(losses[-50:])),
        seconds=seconds, samples_per_second=(step - first) * train.batch_size / seconds if seconds else 0.0,
        images=len(data),
    )  # fmt: skip


def plot_losses(losses: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=100)
    if losses:
        steps = np.arange(1, len(losses) + 1)
        window = max(1, len(losses) // 50)
        ax.plot(steps, losses, lw=0.5, alpha=0.35, label="loss")
        ax.plot(steps[window - 1 :], np.convolve(losses, np.ones(window) / window, mode="valid"), lw=1.5,
                label=f"mean of {window}")  # fmt: skip
        ax.set_yscale("log")
        ax.legend()
    ax.set_xlabel("step")
    ax.set_ylabel("heatmap BCE")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
