"""Open-loop checks of a policy against its demonstrations: how far its executed actions land from the expert's on
recorded observations. Closed-loop failures start here: an error comparable to a grasp's tolerance (a few
centimetres) compounds over a fold."""

from __future__ import annotations

import numpy as np
import torch

from stages.simulation.action import GRIP, XYZ

from .data import Demonstrations, WindowSampler
from .policy import DiffusionPolicy


def open_loop_error(policy: DiffusionPolicy, data: Demonstrations, samples: int = 256, seed: int = 0) -> dict:
    """Median and mean distance (mm) between the executed part of sampled chunks and the expert's actions, per
    gripper, and the share of gripper commands that differ, over ``samples`` random frames."""
    sampler = WindowSampler(data, policy.config)
    index = np.random.default_rng(seed).integers(0, len(sampler), samples)
    batch = sampler.batch(index, next(policy.parameters()).device)
    with torch.inference_mode():
        chunk = policy.sample_chunk(batch, torch.Generator(batch["action"].device).manual_seed(seed))
    predicted, expert = policy.executed(chunk).cpu().numpy(), policy.executed(batch["action"]).cpu().numpy()
    out = {"samples": samples}
    for g in ("left", "right"):
        mm = 1000 * np.linalg.norm((predicted - expert)[..., XYZ[g]], axis=-1)
        out[f"{g}_median_mm"], out[f"{g}_mean_mm"] = float(np.median(mm)), float(mm.mean())
    grips = list(GRIP.values())
    out["grip_mismatch"] = float((predicted[..., grips] != expert[..., grips]).mean())
    return out
