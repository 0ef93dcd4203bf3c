"""A trained policy's folder: ``model.safetensors`` (weights and their EMA, normalisation buffers included),
``config.json`` (the typed configs, the normalisation ranges, the datasets trained on), ``training_state.pt``
(optimizer, schedule, EMA and RNG state: what ``--resume`` continues from) and ``loss_curve.png``."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch
from safetensors.torch import load_file, save_file

from storage.atomic import atomic_path

from .config import PolicyConfig, TrainConfig
from .data import DatasetRef
from .normalize import RangeStats
from .policy import DiffusionPolicy, PolicyStats

WEIGHTS, CONFIG, TRAINING_STATE, LOSS_CURVE = "model.safetensors", "config.json", "training_state.pt", "loss_curve.png"
#: part of every policy's id: bumped when the same config and data would train a different policy
POLICY_CODE_VERSION = "policy-1"


def _ranges(stats: RangeStats | None) -> dict | None:
    return None if stats is None else {"low": stats.low.tolist(), "high": stats.high.tolist()}


def _stats_from(record: dict | None) -> RangeStats | None:
    if record is None:
        return None
    return RangeStats(np.asarray(record["low"], np.float32), np.asarray(record["high"], np.float32))


def save_checkpoint(out: Path, policy: DiffusionPolicy, ema_weights: dict[str, torch.Tensor], train: TrainConfig,
                    step: int, datasets: list[DatasetRef], extra: dict) -> None:  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    tensors = {f"model.{k}": v.detach().cpu().contiguous() for k, v in policy.state_dict().items()}
    tensors |= {f"ema.{k}": v.detach().cpu().contiguous() for k, v in ema_weights.items()}
    with atomic_path(out / WEIGHTS) as tmp:
        save_file(tensors, str(tmp))
    record = {
        "code_version": POLICY_CODE_VERSION, "step": step, "policy": policy.config.model_dump(mode="json"),
        "train": train.model_dump(mode="json"),
        "stats": {"action": _ranges(policy.stats.action), "state": _ranges(policy.stats.state),
                  "environment_state": _ranges(policy.stats.environment_state)},
        "datasets": [asdict(d) for d in datasets],
    } | extra  # fmt: skip
    with atomic_path(out / CONFIG) as tmp:
        tmp.write_text(json.dumps(record, indent=1))


def read_config(folder: Path | str) -> dict:
    path = Path(folder) / CONFIG
    if not path.is_file():
        raise FileNotFoundError(f"{folder}: not a policy folder (no {CONFIG})")
    return json.loads(path.read_text())


def load_policy(folder: Path | str, ema: bool = True, device: str = "cpu") -> DiffusionPolicy:
    """The policy saved in ``folder``, with its EMA weights (what is evaluated) unless ``ema=False``."""
    record = read_config(folder)
    s = record["stats"]
    stats = PolicyStats(_stats_from(s["action"]), _stats_from(s["state"]), _stats_from(s["environment_state"]))
    policy = DiffusionPolicy(PolicyConfig.model_validate(record["policy"]), stats)
    policy.load_state_dict(saved_state(folder, ema))
    return policy.to(device).eval()


def saved_state(folder: Path | str, ema: bool = False) -> dict[str, torch.Tensor]:
    """The saved state dict: the trained weights, or their EMA (buffers such as the normalisers are shared)."""
    tensors = load_file(str(Path(folder) / WEIGHTS))
    state = {k[len("model."):]: v for k, v in tensors.items() if k.startswith("model.")}
    if ema:
        state |= {k[len("ema."):]: v for k, v in tensors.items() if k.startswith("ema.")}
    return state


def training_garments(folder: Path | str) -> set[str]:
    """Ids of every garment in the datasets the policy was trained on (evaluation refuses them)."""
    return {g for d in read_config(folder)["datasets"] for g in d["garment_ids"]}
