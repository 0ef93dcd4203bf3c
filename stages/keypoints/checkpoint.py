"""A detector's folder: ``model.safetensors`` (weights and their EMA), ``config.json`` (detector and training
configs, category and channel names, the datasets trained on, figures), ``training_state.pt`` (what
``--resume`` continues from) and ``loss_curve.png``."""

from __future__ import annotations

import json
from pathlib import Path

import torch
from safetensors.torch import load_file, save_file

from storage.atomic import atomic_path

from .config import DetectorConfig
from .model import HeatmapUNet

WEIGHTS, CONFIG, TRAINING_STATE, LOSS_CURVE = "model.safetensors", "config.json", "training_state.pt", "loss_curve.png"
#: part of every detector's id: bumped when the same config and data would train a different detector
DETECTOR_CODE_VERSION = "keypoint-detector-1"


def save_detector(out: Path, model: HeatmapUNet, ema: dict[str, torch.Tensor], record: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    tensors = {f"model.{k}": v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    tensors |= {f"ema.{k}": v.detach().cpu().clone().contiguous() for k, v in ema.items()}
    with atomic_path(out / WEIGHTS) as tmp:
        save_file(tensors, str(tmp))
    record = {"code_version": DETECTOR_CODE_VERSION, "detector": model.config.model_dump(mode="json")} | record
    with atomic_path(out / CONFIG) as tmp:
        tmp.write_text(json.dumps(record, indent=1))


def read_config(folder: Path | str) -> dict:
    path = Path(folder) / CONFIG
    if not path.is_file():
        raise FileNotFoundError(f"{folder}: not a keypoint detector folder (no {CONFIG})")
    return json.loads(path.read_text())


def saved_state(folder: Path | str, ema: bool) -> dict[str, torch.Tensor]:
    tensors = load_file(str(Path(folder) / WEIGHTS))
    prefix = "ema." if ema else "model."
    return {k[len(prefix):]: v for k, v in tensors.items() if k.startswith(prefix)}


def load_detector(folder: Path | str, ema: bool = True, device: str = "cpu") -> tuple[HeatmapUNet, dict]:
    """The detector in ``folder`` (its EMA weights unless ``ema=False``) and its config record. A local encoder
    weight file named at training is not needed: the trained weights replace it."""
    record = read_config(folder)
    config = DetectorConfig.model_validate(record["detector"] | {"encoder_weights": None})
    model = HeatmapUNet(config, len(record["channels"]))
    model.load_state_dict(saved_state(folder, ema))
    return model.to(device).eval(), record
