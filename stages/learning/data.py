"""Training windows straight from LeRobot v2.1 demonstration datasets.

Every frame ``t`` of an episode is one sample: observations at ``t - n_obs + 1 .. t`` and the action chunk
``t - n_obs + 1 .. t - n_obs + horizon``, indices clamped to the episode (the first frame repeats before the start,
the last, a no-op of the padding the demonstrations end with, after the end). The chunk's loss mask is the
paper's m_i (see :func:`stages.learning.policy.chunk_mask`). All low-dimensional columns are held in memory
(a few MB per thousand episodes) and batches are gathered by index, so the loader is never the bottleneck; head
camera frames (image mode) are decoded once into a uint8 memory-mapped cache.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import torch

from stages.datasets import decode_video
from stages.datasets.lerobot import data_file, video_file
from stages.folding.observation import ENVIRONMENT_STATE_KEY as ENVIRONMENT_KEY

from .config import ObservationMode, PolicyConfig
from .policy import chunk_mask

STATE_KEY = "observation.state"
IMAGE_KEY = "observation.images.head"


@dataclass(frozen=True)
class DatasetRef:
    """A dataset a policy was trained on: where it was, what it held (its meta's hash), what it contained."""

    root: str
    dataset_id: str
    episodes: int
    frames: int
    garment_ids: tuple[str, ...]


@dataclass
class Demonstrations:
    """The frames of all episodes of one or more datasets, concatenated."""

    state: np.ndarray  # (N, 8) float32
    action: np.ndarray  # (N, 8) float32
    weight: np.ndarray  # (N,) float32
    environment_state: np.ndarray | None  # (N, 3K) float32, keypoints mode
    images: np.ndarray | None  # (N, H, W, 3) uint8, image mode (memory-mapped)
    episode_start: np.ndarray  # (N,) int64: the global index of each frame's episode's first frame
    episode_end: np.ndarray  # (N,) int64: ... one past its last frame
    datasets: list[DatasetRef] = field(default_factory=list)
    environment_names: list[str] | None = None

    def __len__(self) -> int:
        return len(self.action)

    @property
    def garment_ids(self) -> set[str]:
        return {g for d in self.datasets for g in d.garment_ids}


def _read_info(root: Path) -> dict:
    path = root / "meta" / "info.json"
    if not path.is_file():
        raise FileNotFoundError(f"{root}: not a LeRobot dataset (no meta/info.json)")
    return json.loads(path.read_text())


def dataset_id(root: Path) -> str:
    """A dataset's identity: the hash of its committed meta (info + episode list)."""
    h = hashlib.sha256()
    for name in ("info.json", "episodes.jsonl"):
        h.update((root / "meta" / name).read_bytes())
    return h.hexdigest()[:16]


def _vectors(table, key: str, where: str) -> np.ndarray:
    if key not in table.column_names:
        raise KeyError(f"{where}: column {key!r} missing")
    return np.asarray(table.column(key).to_pylist(), np.float32)


def load_demonstrations(roots: list[Path | str], mode: ObservationMode, image_size_px: tuple[int, int] | None = None,
                        cache_dir: Path | None = None) -> Demonstrations:  # fmt: skip
    """Read every episode of the datasets at ``roots``; raises with the file and field named when a dataset
    lacks what ``mode`` observes (e.g. a dataset written before ``observation.environment_state`` existed)."""
    parts: dict[str, list[np.ndarray]] = {"state": [], "action": [], "weight": [], "env": [], "img": []}
    starts, ends, refs, names, offset = [], [], [], None, 0
    for root in map(Path, roots):
        info = _read_info(root)
        features = info["features"]
        needed = [STATE_KEY, "action", "weight"] + ([ENVIRONMENT_KEY] if mode == "keypoints" else [IMAGE_KEY])
        for key in needed:
            if key not in features:
                raise ValueError(f"{root / 'meta/info.json'}: feature {key!r} missing, needed by {mode} mode "
                                 f"(datasets from before demos-4 lack observation.environment_state: "
                                 f"generate them again)")  # fmt: skip
        if mode == "keypoints":
            these = list(features[ENVIRONMENT_KEY]["names"])
            if names is not None and these != names:
                raise ValueError(f"{root}: environment_state names differ from the first dataset's (another "
                                 f"garment category?): one policy per template")  # fmt: skip
            names = these
        garments: set[str] = set()
        frames = 0
        for e in range(info["total_episodes"]):
            path = root / data_file(info, e)
            table = pq.read_table(path)
            n = table.num_rows
            parts["state"].append(_vectors(table, STATE_KEY, str(path)))
            parts["action"].append(_vectors(table, "action", str(path)))
            parts["weight"].append(_vectors(table, "weight", str(path)).reshape(n))
            if mode == "keypoints":
                parts["env"].append(_vectors(table, ENVIRONMENT_KEY, str(path)))
            else:
                parts["img"].append((root / video_file(info, e, IMAGE_KEY), n))
            if "garment_id" in table.column_names:
                garments.update(table.column("garment_id").to_pylist())
            starts.append(np.full(n, offset, np.int64))
            ends.append(np.full(n, offset + n, np.int64))
            offset += n
            frames += n
        refs.append(DatasetRef(str(root.resolve()), dataset_id(root), info["total_episodes"], frames,
                               tuple(sorted(garments))))  # fmt: skip
    if not parts["action"]:
        raise ValueError(f"no episodes in {', '.join(map(str, roots))}")
    images = None
    if mode == "image":
        images = _frame_cache(parts["img"], offset, image_size_px, cache_dir)
    return Demonstrations(
        state=np.concatenate(parts["state"]), action=np.concatenate(parts["action"]),
        weight=np.concatenate(parts["weight"]),
        environment_state=np.concatenate(parts["env"]) if mode == "keypoints" else None, images=images,
        episode_start=np.concatenate(starts), episode_end=np.concatenate(ends), datasets=refs,
        environment_names=names,
    )  # fmt: skip


def _frame_cache(videos: list[tuple[Path, int]], total: int, size: tuple[int, int] | None,
                 cache_dir: Path | None) -> np.ndarray:  # fmt: skip
    """All episodes' head camera frames, decoded once (and resized to ``size``, (H, W)) into a uint8 memmap
    under ``cache_dir`` (reused when the videos are the same), or into memory without one."""
    from PIL import Image

    first = decode_video(videos[0][0])
    h, w = size or first.shape[1:3]
    key = hashlib.sha256(repr([(str(p.resolve()), p.stat().st_mtime_ns, n) for p, n in videos] + [h, w]).encode())
    if cache_dir is not None:
        cache_dir.mkdir(parents=True, exist_ok=True)
        path = cache_dir / f"frames-{key.hexdigest()[:16]}-{total}x{h}x{w}.u8"
        if path.exists() and path.stat().st_size == total * h * w * 3:
            return np.memmap(path, np.uint8, "r", shape=(total, h, w, 3))
        out = np.memmap(path.with_suffix(".partial"), np.uint8, "w+", shape=(total, h, w, 3))
    else:
        out = np.zeros((total, h, w, 3), np.uint8)
    at = 0
    for video, n in videos:
        frames = decode_video(video)
        if len(frames) != n:
            raise ValueError(f"{video}: {len(frames)} frames, its parquet has {n} rows")
        if frames.shape[1:3] != (h, w):
            frames = np.stack([np.asarray(Image.fromarray(f).resize((w, h), Image.BILINEAR)) for f in frames])
        out[at : at + n] = frames
        at += n
    if cache_dir is not None:
        out.flush()
        del out
        path.with_suffix(".partial").rename(path)
        return np.memmap(path, np.uint8, "r", shape=(total, h, w, 3))
    return out


class WindowSampler:
    """Observation windows and action chunks of every frame, gathered into batches by index."""

    def __init__(self, data: Demonstrations, config: PolicyConfig):
        self.data, self.config = data, config
        t = np.arange(len(data))
        first = t - config.n_obs_steps + 1

        def clamp(idx: np.ndarray) -> np.ndarray:  # into each frame's own episode
            return np.clip(idx, data.episode_start[:, None], data.episode_end[:, None] - 1)

        self.obs_index = clamp(first[:, None] + np.arange(config.n_obs_steps))
        self.action_index = clamp(first[:, None] + np.arange(config.horizon))
        self.mask = chunk_mask(data.weight[self.action_index])

    def __len__(self) -> int:
        return len(self.data)

    def batch(self, indices: np.ndarray, device: str | torch.device = "cpu") -> dict[str, torch.Tensor]:
        d, obs = self.data, self.obs_index[indices]
        out = {"state": d.state[obs], "action": d.action[self.action_index[indices]], "mask": self.mask[indices]}
        if d.environment_state is not None:
            out["environment_state"] = d.environment_state[obs]
        if d.images is not None:
            out["image"] = np.ascontiguousarray(d.images[obs].transpose(0, 1, 4, 2, 3))  # (B, n_obs, 3, H, W)
        return {k: torch.from_numpy(np.ascontiguousarray(v)).to(device) for k, v in out.items()}
