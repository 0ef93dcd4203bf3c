"""A LeRobot v2.1 dataset writer (the format openpi and LeRobot read), written directly with pyarrow and PyAV.

Layout under ``root``::

    meta/info.json                 format version, totals, fps, path templates, every feature
    meta/tasks.jsonl               {"task_index", "task"} per distinct task string
    meta/episodes.jsonl            {"episode_index", "tasks", "length"} per episode
    meta/episodes_stats.jsonl      {"episode_index", "stats": {feature: {min, max, mean, std, count}}}
    data/chunk-000/episode_000000.parquet
    videos/chunk-000/<video_key>/episode_000000.mp4

Crash safety: ``meta/info.json`` is the commit record. An episode's parquet and videos are written under hidden
temporary names (``.<name>.<random>.tmp``, which neither LeRobot nor ``datasets`` picks up), fsynced and renamed
into place; then one line is appended (and fsynced) to each jsonl file; last, ``info.json`` with the new totals
replaces the old one atomically. Meta is therefore committed after every episode, never only at ``close()``:
a crash loses at most the episode being written. Opening an existing root (or any failure while adding an
episode) recovers to what ``info.json`` records: temporary files are deleted, episode files numbered at or past
``total_episodes`` are deleted, and jsonl lines past the committed counts (or a torn last line) are cut off.
The only inconsistent state a crash can leave is that of the few milliseconds between the renames and the
``info.json`` replace: episode files and jsonl lines one episode ahead of ``info.json``; the validator reports
it and reopening the root repairs it.

Workers: ``writer.format`` (an :class:`EpisodeFormat`, picklable) lets a worker process (another machine's, when
the root is a shared path) do the expensive part with ``prepare``: checking columns, encoding the videos, writing
the columns and computing statistics. Its files are staged under ``root/.staging``; the worker hands back a small
:class:`PreparedEpisode` (paths, lengths, statistics), never the frames. The writer process then assigns the
indices, writes the episode's parquet file (the staged columns plus the index columns), renames the staged videos
into place and appends the meta (``add_prepared``).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Self

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from storage.atomic import atomic_path, is_temporary

from .video import PIX_FMT, check_codec, check_frames, encode_video

CODEBASE_VERSION = "v2.1"
DATA_PATH = "data/chunk-{episode_chunk:03d}/episode_{episode_index:06d}.parquet"
VIDEO_PATH = "videos/chunk-{episode_chunk:03d}/{video_key}/episode_{episode_index:06d}.mp4"
DEFAULT_FEATURES: dict[str, dict[str, Any]] = {
    "timestamp": {"dtype": "float32", "shape": [1], "names": None},
    "frame_index": {"dtype": "int64", "shape": [1], "names": None},
    "episode_index": {"dtype": "int64", "shape": [1], "names": None},
    "index": {"dtype": "int64", "shape": [1], "names": None},
    "task_index": {"dtype": "int64", "shape": [1], "names": None},
}
NUMERIC_DTYPES = frozenset(
    ("bool", "int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64", "float16", "float32", "float64")
)
VIDEO_NAMES = ["height", "width", "channels"]
STAT_KEYS = ("min", "max", "mean", "std", "count")
STAGING_DIR = ".staging"
STAGED_COLUMNS = "columns.parquet"  # an episode's non-index columns, as staged by ``prepare``
EPISODE_FILE = re.compile(r"^episode_(\d{6})\.(parquet|mp4)$")

Features = dict[str, dict[str, Any]]


class DatasetError(ValueError):
    """Bad input for the dataset (names the column or video key), or an unusable dataset root."""


@dataclass(frozen=True)
class EpisodeInfo:
    """Where one committed episode went."""

    episode_index: int
    length: int
    task: str
    task_index: int
    chunk: int
    index_start: int  # global ``index`` of its first frame
    data_path: Path
    video_paths: dict[str, Path]


# ---------------------------------------------------------------------------------------------- features


def normalize_features(features: Mapping[str, Mapping[str, Any]]) -> Features:
    """Check a feature spec and return it in info.json form (lists for shapes; index columns left out).

    Each entry is ``{"dtype": ..., "shape": [...], "names": ...}`` as in LeRobot: a numeric dtype
    (``float32``, ``int64``, ``bool``, ...) with shape ``[1]`` (a scalar per step, the default) or ``[n]``
    (a vector), ``string`` with shape ``[1]``, or ``video`` with shape ``[H, W, 3]`` or ``None`` (taken from the
    first episode). The index columns (timestamp, frame_index, episode_index, index, task_index) are added by the
    writer; they may appear in ``features`` only exactly as LeRobot defines them.
    """
    out: Features = {}
    for name, spec in features.items():
        if name in DEFAULT_FEATURES:
            default = DEFAULT_FEATURES[name]
            if spec.get("dtype") != default["dtype"] or list(spec.get("shape", [1])) != default["shape"]:
                raise DatasetError(f"feature {name!r} is written by the writer as {default}")
            continue
        if not isinstance(name, str) or not name or "/" in name or name.startswith("."):
            raise DatasetError(f"feature name {name!r}: must be a non-empty string without '/' or a leading '.'")
        dtype = spec.get("dtype")
        shape = spec.get("shape", None if dtype == "video" else [1])
        names = spec.get("names")
        if dtype == "video":
            if shape is not None and not (_is_shape(shape) and len(shape) == 3 and shape[2] == 3):
                raise DatasetError(f"feature {name!r}: video shape must be [height, width, 3] or None, got {shape}")
            out[name] = {"dtype": "video", "shape": None if shape is None else list(shape), "names": VIDEO_NAMES}
            continue
        if dtype not in NUMERIC_DTYPES and dtype != "string":
            raise DatasetError(f"feature {name!r}: dtype {dtype!r} is not one of video, string, "
                               f"{', '.join(sorted(NUMERIC_DTYPES))}")  # fmt: skip
        if not (_is_shape(shape) and len(shape) == 1) or (dtype == "string" and list(shape) != [1]):
            raise DatasetError(f"feature {name!r}: shape must be [1] or [n] ([1] for strings), got {shape}")
        if names is not None and list(shape) != [1] and len(names) != shape[0]:
            raise DatasetError(f"feature {name!r}: {len(names)} names for shape {list(shape)}")
        out[name] = {"dtype": dtype, "shape": list(shape), "names": _jsonish(names)}
    return out


def _feature_difference(stored: list[str], given: list[str]) -> str:
    """What differs between a dataset's features and those a writer was given, feature by feature."""
    missing = [f"feature {k!r} missing (the writer was given it)" for k in given if k not in stored]
    extra = [f"feature {k!r} not given to the writer" for k in stored if k not in given]
    return "; ".join(missing + extra) or f"features in the order {stored}, the writer was given {given}"


def _is_shape(shape: object) -> bool:
    return isinstance(shape, (list, tuple)) and all(isinstance(n, int) and n > 0 for n in shape)


def _jsonish(obj: Any) -> Any:
    """``obj`` as it reads back from JSON (tuples become lists)."""
    return json.loads(json.dumps(obj))


def video_keys(features: Mapping[str, Mapping[str, Any]]) -> list[str]:
    return [k for k, ft in features.items() if ft["dtype"] == "video"]


def arrow_type(ft: Mapping[str, Any]) -> pa.DataType:
    """The parquet column type of a non-video feature, as Hugging Face ``datasets`` writes it."""
    value = pa.string() if ft["dtype"] == "string" else pa.from_numpy_dtype(np.dtype(ft["dtype"]))
    return value if list(ft["shape"]) == [1] else pa.list_(value, ft["shape"][0])


def arrow_array(values: np.ndarray, ft: Mapping[str, Any]) -> pa.Array:
    """A column checked by ``_column`` as the Arrow array of its feature's type."""
    type_ = arrow_type(ft)
    if isinstance(type_, pa.FixedSizeListType):
        return pa.FixedSizeListArray.from_arrays(pa.array(values.reshape(-1)), type=type_)
    return pa.array(values, type=type_)


def _hf_feature(ft: Mapping[str, Any]) -> dict[str, Any]:
    value = {"dtype": ft["dtype"], "_type": "Value"}
    return value if list(ft["shape"]) == [1] else {"feature": value, "length": ft["shape"][0], "_type": "Sequence"}


def episode_chunk(episode_index: int, chunks_size: int) -> int:
    return episode_index // chunks_size


def data_file(info: Mapping[str, Any], episode_index: int) -> str:
    """The episode's parquet path relative to the root, from info.json's template."""
    chunk = episode_chunk(episode_index, info["chunks_size"])
    return info["data_path"].format(episode_chunk=chunk, episode_index=episode_index)


def video_file(info: Mapping[str, Any], episode_index: int, key: str) -> str:
    chunk = episode_chunk(episode_index, info["chunks_size"])
    return info["video_path"].format(episode_chunk=chunk, video_key=key, episode_index=episode_index)


# ---------------------------------------------------------------------------------------------- statistics


def feature_stats(values: np.ndarray) -> dict[str, np.ndarray]:
    """LeRobot's per-episode statistics of a (T,) or (T, n) column: arrays of the feature's shape, count [T]."""
    keep = values.ndim == 1
    return {
        "min": np.min(values, axis=0, keepdims=keep),
        "max": np.max(values, axis=0, keepdims=keep),
        "mean": np.mean(values, axis=0, keepdims=keep),
        "std": np.std(values, axis=0, keepdims=keep),
        "count": np.array([len(values)]),
    }


def sample_indices(length: int) -> np.ndarray:
    """LeRobot's frame sample for image statistics: all of up to 100 frames, else ~T^0.75 evenly spaced."""
    count = max(min(100, length), min(int(length**0.75), 10_000))
    return np.round(np.linspace(0, length - 1, count)).astype(int)


def video_stats(frames: np.ndarray) -> dict[str, np.ndarray]:
    """Per-channel statistics over sampled frames scaled to [0, 1], each of shape (3, 1, 1), as LeRobot computes
    them (frames whose larger side is >= 300 px are subsampled by int(side / 150) first). Mean and std come from
    exact integer sums of the uint8 values (several times faster than float reductions over the pixels)."""
    sample = frames[sample_indices(len(frames))]
    height, width = sample.shape[1:3]
    if max(height, width) >= 300:
        step = int(max(height, width) / 150)
        sample = sample[:, ::step, ::step]
    channel: dict[str, list[float]] = {"min": [], "max": [], "mean": [], "std": []}
    for c in range(3):
        values = np.ascontiguousarray(sample[..., c]).reshape(-1)
        wide = values.astype(np.uint32)
        n, s1, s2 = len(values), int(values.sum(dtype=np.uint64)), int((wide * wide).sum(dtype=np.uint64))
        channel["min"].append(int(values.min()))
        channel["max"].append(int(values.max()))
        channel["mean"].append(s1 / n)
        channel["std"].append(np.sqrt((n * s2 - s1 * s1) / n**2))  # python ints: no cancellation
    stats = {k: np.asarray(v, dtype=np.float64).reshape(3, 1, 1) / 255.0 for k, v in channel.items()}
    return stats | {"count": np.array([len(sample)])}


def _stats_json(stats: Mapping[str, Mapping[str, np.ndarray]]) -> dict[str, dict[str, list]]:
    return {key: {k: np.asarray(v).tolist() for k, v in s.items()} for key, s in stats.items()}


# ---------------------------------------------------------------------------------------------- episodes


@dataclass
class PreparedEpisode:
    """An episode checked, encoded and summarised, its files staged, waiting for its indices (small and
    picklable: send it to the writer)."""

    task: str
    length: int
    columns: Path  # staged parquet of the non-video features, checked and cast (no index columns)
    videos: dict[str, Path]  # staged MP4 files
    video_shapes: dict[str, tuple[int, int, int]]
    stats: dict[str, dict[str, np.ndarray]]
    video_codec: str
    metadata: dict[str, Any] = field(default_factory=dict)  # extra keys of its meta/episodes.jsonl line

    def discard(self) -> None:
        """Delete the staged files (when the episode is not going to be added, or once it is)."""
        staged = [self.columns, *self.videos.values()]
        for path in staged:
            path.unlink(missing_ok=True)
        for parent in {p.parent for p in staged}:
            _rmdir_quietly(parent)


@dataclass(frozen=True)
class EpisodeFormat:
    """What an episode must look like, and how its videos are encoded; ``prepare`` runs anywhere (a worker)."""

    fps: int
    features: Features  # normalized, without the index columns
    video_codec: str = "h264"
    crf: int = 30
    gop: int = 2
    staging_dir: Path | None = None  # where videos are encoded; best on the dataset's filesystem

    def prepare(self, frames: Mapping[str, Any], videos: Mapping[str, np.ndarray], task: str,
                metadata: Mapping[str, Any] | None = None) -> PreparedEpisode:  # fmt: skip
        """Check every column and video against the features, encode the videos, compute the statistics.
        ``metadata``: JSON-able keys added to the episode's line in ``meta/episodes.jsonl`` (e.g. a DAgger round)."""
        reserved = {"episode_index", "tasks", "length"} & set(metadata or {})
        if reserved:
            raise DatasetError(f"episode metadata may not set {sorted(reserved)} (meta/episodes.jsonl's own keys)")
        if not isinstance(task, str) or not task:
            raise DatasetError(f"task must be a non-empty string, got {task!r}")
        vkeys = video_keys(self.features)
        _same_keys("frames", frames, [k for k in self.features if k not in vkeys])
        _same_keys("videos", videos, vkeys)
        length = _episode_length(frames, videos, self.features)
        columns = {name: _column(name, self.features[name], value, length) for name, value in frames.items()}
        stats = {name: feature_stats(col) for name, col in columns.items() if self.features[name]["dtype"] != "string"}
        shapes: dict[str, tuple[int, int, int]] = {}
        for key in vkeys:
            array = check_frames(videos[key], f"videos[{key!r}]")
            _check_video_shape(key, array.shape[1:], self.features[key]["shape"])
            shapes[key] = tuple(int(n) for n in array.shape[1:])
            stats[key] = video_stats(array)
        staged: dict[str, Path] = {}
        if self.staging_dir is not None:
            Path(self.staging_dir).mkdir(parents=True, exist_ok=True)
        folder = Path(tempfile.mkdtemp(prefix="episode-", dir=self.staging_dir))
        try:
            table = pa.table({name: arrow_array(columns[name], self.features[name]) for name in columns})
            pq.write_table(table, folder / STAGED_COLUMNS)
            for key in vkeys:
                staged[key] = folder / f"{key}.mp4"
                encode_video(videos[key], staged[key], self.fps, self.video_codec, self.crf, self.gop)
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
        return PreparedEpisode(task, length, folder / STAGED_COLUMNS, staged, shapes, stats, self.video_codec,
                               dict(metadata or {}))  # fmt: skip


def _check_video_shape(key: str, shape: Iterable[int], declared: list[int] | None) -> None:
    if declared is not None and list(shape) != declared:
        raise DatasetError(f"videos[{key!r}]: frames are {list(shape)} (H, W, C), but the dataset's {key!r} videos "
                           f"are {declared} (every episode of a video key has the same size)")  # fmt: skip


def _same_keys(what: str, given: Mapping[str, Any], expected: list[str]) -> None:
    missing = [k for k in expected if k not in given]
    unknown = [k for k in given if k not in expected]
    if missing or unknown:
        parts = ([f"missing {missing}"] if missing else []) + ([f"not in the features {unknown}"] if unknown else [])
        raise DatasetError(f"{what}: {'; '.join(parts)}")


def _episode_length(frames: Mapping[str, Any], videos: Mapping[str, Any], features: Features) -> int:
    """The one length every per-step column and video has (a single string is broadcast and does not count)."""
    lengths = {}
    for what, columns in (("frames", frames), ("videos", videos)):
        for key, value in columns.items():
            if isinstance(value, str) and what == "frames" and features[key]["dtype"] == "string":
                continue
            if np.ndim(value) == 0:
                raise DatasetError(f"{what}[{key!r}]: expected one value per step, got {type(value).__name__}")
            lengths[f"{what}[{key!r}]"] = len(value)
    if not lengths:
        raise DatasetError("the episode has no per-step column or video to take its length from")
    if len(set(lengths.values())) > 1:
        listing = ", ".join(f"{k}: {n}" for k, n in lengths.items())
        raise DatasetError(f"columns and videos disagree in length (steps): {listing}")
    length = next(iter(lengths.values()))
    if length == 0:
        raise DatasetError("the episode has no steps")
    return length


def _column(name: str, ft: Mapping[str, Any], value: Any, length: int) -> np.ndarray:
    where = f"frames[{name!r}]"
    if ft["dtype"] == "string":
        if isinstance(value, str):
            return np.full(length, value, dtype=object)
        array = np.asarray(value, dtype=object)
        if array.shape != (length,) or not all(isinstance(v, str) for v in array):
            raise DatasetError(f"{where}: expected one string or {length} strings")
        return array
    array = np.asarray(value)
    dtype = np.dtype(ft["dtype"])
    floats = array.dtype.kind == "f" and dtype.kind == "f"  # float64 -> float32 is the usual narrowing
    if array.dtype.kind not in "biuf" or not (floats or np.can_cast(array.dtype, dtype, casting="safe")):
        raise DatasetError(f"{where}: dtype {array.dtype} cannot be stored as {dtype}; cast it first")
    width = ft["shape"][0]
    if ft["shape"] == [1] and array.shape in ((length,), (length, 1)):
        return array.reshape(length).astype(dtype, copy=False)
    if ft["shape"] != [1] and array.shape == (length, width):
        return array.astype(dtype, copy=False)
    expected = f"({length},)" if ft["shape"] == [1] else f"({length}, {width})"
    raise DatasetError(f"{where}: shape {array.shape}, expected {expected} for feature shape {ft['shape']}")


# ---------------------------------------------------------------------------------------------- the writer


@dataclass
class _State:
    """What info.json commits, plus the tasks in index order."""

    episodes: int = 0
    frames: int = 0
    tasks: list[str] = field(default_factory=list)


class LeRobotWriter:
    """Appends episodes to a LeRobot v2.1 dataset at ``root``, committing the meta after each one.

    ``features`` is a LeRobot feature spec (see :func:`normalize_features`); the writer adds the index columns.
    Opening an existing dataset resumes after its last committed episode; its fps, robot type, chunk size,
    features and video codec must match (a video feature declared with shape None takes the stored one).
    """

    def __init__(
        self,
        root: Path | str,
        fps: int,
        features: Mapping[str, Mapping[str, Any]],
        robot_type: str,
        video_codec: str = "h264",
        chunks_size: int = 1000,
        *,
        crf: int = 30,
        gop: int = 2,
        fsync: bool = True,
    ) -> None:
        if not isinstance(fps, int) or fps <= 0:
            raise DatasetError(f"fps must be a positive integer, got {fps!r}")
        if not isinstance(chunks_size, int) or chunks_size <= 0:
            raise DatasetError(f"chunks_size must be a positive integer, got {chunks_size!r}")
        self.root = Path(root)
        self.fps, self.robot_type, self.chunks_size, self.video_codec = fps, robot_type, chunks_size, video_codec
        self.crf, self.gop, self._fsync = crf, gop, fsync
        user = normalize_features(features)
        if video_keys(user):
            check_codec(video_codec)
        self.root.mkdir(parents=True, exist_ok=True)
        info = self._read_info()
        if info is not None:
            user = self._resume_features(info, user)
        self.features: Features = user | _jsonish(DEFAULT_FEATURES)
        self._state = self._recover(clean_staging=True)
        self.closed = False

    # -- public API

    @property
    def format(self) -> EpisodeFormat:
        """The picklable episode format for workers; its staging folder is inside the root (cheap renames)."""
        user = {k: ft for k, ft in self.features.items() if k not in DEFAULT_FEATURES}
        return EpisodeFormat(self.fps, user, self.video_codec, self.crf, self.gop, self.root / STAGING_DIR)

    @property
    def total_episodes(self) -> int:
        return self._state.episodes

    @property
    def total_frames(self) -> int:
        return self._state.frames

    @property
    def tasks(self) -> list[str]:
        return list(self._state.tasks)

    def add_episode(self, frames: Mapping[str, Any], videos: Mapping[str, np.ndarray], task: str,
                    metadata: Mapping[str, Any] | None = None) -> EpisodeInfo:  # fmt: skip
        """Check, encode and commit one episode: ``frames`` maps every non-video feature to its (T, ...) column
        (a string feature may be one string), ``videos`` every video feature to (T, H, W, 3) uint8 RGB;
        ``metadata``: extra keys of its ``meta/episodes.jsonl`` line."""
        return self.add_prepared(self.format.prepare(frames, videos, task, metadata))

    def add_prepared(self, episode: PreparedEpisode) -> EpisodeInfo:
        """Commit an episode made by ``format.prepare`` (perhaps in another process); its staged videos are moved."""
        if self.closed:
            raise DatasetError(f"{self.root}: the writer is closed")
        try:
            self._check_prepared(episode)
        except DatasetError:
            episode.discard()
            raise
        try:
            return self._commit(episode)
        except BaseException:
            episode.discard()
            self._state = self._recover(clean_staging=False)  # workers may still be staging episodes
            raise

    def close(self) -> None:
        """Nothing is pending after ``add_episode`` returns; this removes the empty staging folder."""
        _rmdir_quietly(self.root / STAGING_DIR)
        self.closed = True

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- committing

    def _check_prepared(self, episode: PreparedEpisode) -> None:
        if episode.videos and episode.video_codec != self.video_codec:
            raise DatasetError(f"episode encoded as {episode.video_codec}, the dataset is {self.video_codec}")
        expected = {k for k, ft in self.features.items() if k not in DEFAULT_FEATURES and ft["dtype"] != "video"}
        if set(pq.read_schema(episode.columns).names) != expected or set(episode.videos) != set(
                video_keys(self.features)):  # fmt: skip
            raise DatasetError("episode prepared for other features than this dataset's")
        for key, shape in episode.video_shapes.items():
            _check_video_shape(key, shape, self.features[key]["shape"])

    def _commit(self, episode: PreparedEpisode) -> EpisodeInfo:
        state = self._state
        e, n = state.episodes, episode.length
        tasks = list(state.tasks)
        if episode.task not in tasks:
            tasks.append(episode.task)
        task_index = tasks.index(episode.task)
        frame_index = np.arange(n, dtype=np.int64)
        index_columns = {
            "timestamp": (frame_index / self.fps).astype(np.float32),
            "frame_index": frame_index,
            "episode_index": np.full(n, e, dtype=np.int64),
            "index": state.frames + frame_index,
            "task_index": np.full(n, task_index, dtype=np.int64),
        }
        staged = pq.read_table(episode.columns)
        columns = {name: staged.column(name) for name in staged.column_names} | {
            name: arrow_array(values, self.features[name]) for name, values in index_columns.items()}
        stats = episode.stats | {k: feature_stats(v) for k, v in index_columns.items()}
        features = {k: dict(ft) for k, ft in self.features.items()}
        for key, shape in episode.video_shapes.items():
            features[key]["shape"] = list(shape)
            features[key]["info"] = self._video_info(shape)
        info = self._info(features, state.episodes + 1, state.frames + n, len(tasks))

        data_path = self.root / data_file(info, e)
        self._write_parquet(data_path, columns, features)
        video_paths = {key: self.root / video_file(info, e, key) for key in episode.videos}
        for key, staged in episode.videos.items():
            self._move_into(staged, video_paths[key])
        episode.discard()  # the staging folder
        if len(tasks) > len(state.tasks):
            self._append_line("tasks.jsonl", {"task_index": task_index, "task": episode.task})
        self._append_line("episodes.jsonl", {"episode_index": e, "tasks": [episode.task], "length": n}
                          | episode.metadata)
        self._append_line("episodes_stats.jsonl", {"episode_index": e, "stats": _stats_json(stats)})
        self._write_atomic(self.root / "meta" / "info.json", json.dumps(info, indent=4).encode())  # the commit
        self.features = features
        self._state = _State(state.episodes + 1, state.frames + n, tasks)
        return EpisodeInfo(e, n, episode.task, task_index, episode_chunk(e, self.chunks_size), state.frames,
                           data_path, video_paths)  # fmt: skip

    def _video_info(self, shape: tuple[int, ...] | list[int]) -> dict[str, Any]:
        return {
            "video.fps": self.fps, "video.height": shape[0], "video.width": shape[1], "video.channels": shape[2],
            "video.codec": self.video_codec, "video.pix_fmt": PIX_FMT, "video.is_depth_map": False,
            "has_audio": False,
        }  # fmt: skip

    def _info(self, features: Features, episodes: int, frames: int, tasks: int) -> dict[str, Any]:
        vkeys = video_keys(features)
        return {
            "codebase_version": CODEBASE_VERSION,
            "robot_type": self.robot_type,
            "total_episodes": episodes,
            "total_frames": frames,
            "total_tasks": tasks,
            "total_videos": episodes * len(vkeys),
            "total_chunks": episode_chunk(episodes - 1, self.chunks_size) + 1 if episodes else 0,
            "chunks_size": self.chunks_size,
            "fps": self.fps,
            "splits": {"train": f"0:{episodes}"},
            "data_path": DATA_PATH,
            "video_path": VIDEO_PATH if vkeys else None,
            "features": features,
        }

    def _write_parquet(self, path: Path, columns: Mapping[str, pa.Array | pa.ChunkedArray],
                       features: Features) -> None:  # fmt: skip
        arrays, fields = [], []
        for name, ft in features.items():
            if ft["dtype"] == "video":
                continue
            arrays.append(columns[name])
            fields.append(pa.field(name, arrow_type(ft)))
        hf = {"info": {"features": {f.name: _hf_feature(features[f.name]) for f in fields}}}
        schema = pa.schema(fields, metadata={"huggingface": json.dumps(hf)})
        table = pa.Table.from_arrays(arrays, schema=schema)
        self._place(path, lambda tmp: pq.write_table(table, tmp))

    def _move_into(self, src: Path, dst: Path) -> None:
        def move(tmp: Path) -> None:
            try:
                os.replace(src, tmp)
            except OSError:  # another filesystem
                shutil.copyfile(src, tmp)

        self._place(dst, move)

    def _append_line(self, name: str, record: Mapping[str, Any]) -> None:
        path = self.root / "meta" / name
        with open(path, "ab") as fh:
            fh.write(json.dumps(record).encode() + b"\n")
            fh.flush()
            if self._fsync:
                os.fsync(fh.fileno())

    def _write_atomic(self, path: Path, data: bytes) -> None:
        self._place(path, lambda tmp: tmp.write_bytes(data))

    def _place(self, path: Path, produce: Callable[[Path], object]) -> None:
        """Make ``path`` atomically: ``produce(tmp)`` writes a hidden temporary file beside it, which is fsynced
        and renamed over ``path`` (the folder is fsynced too, to keep the rename)."""
        with atomic_path(path, fsync=self._fsync) as tmp:
            produce(tmp)

    # -- opening and recovery

    def _read_info(self) -> dict[str, Any] | None:
        path = self.root / "meta" / "info.json"
        if not path.exists():
            return None
        try:
            info = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise DatasetError(f"{path}: unreadable ({exc}); refusing to append") from exc
        if info.get("codebase_version") != CODEBASE_VERSION:
            raise DatasetError(f"{path}: codebase_version {info.get('codebase_version')!r}, this writer writes "
                               f"{CODEBASE_VERSION!r}")  # fmt: skip
        return info

    def _resume_features(self, info: Mapping[str, Any], user: Features) -> Features:
        """The stored features, after checking the dataset settings and ``user`` agree with them."""
        where = self.root / "meta" / "info.json"
        for key, mine in (("fps", self.fps), ("robot_type", self.robot_type), ("chunks_size", self.chunks_size)):
            if info.get(key) != mine:
                raise DatasetError(f"{where}: {key} is {info.get(key)!r}, the writer was given {mine!r}")
        stored = {k: ft for k, ft in info["features"].items() if k not in DEFAULT_FEATURES}
        if list(stored) != list(user):
            raise DatasetError(f"{where}: {_feature_difference(list(stored), list(user))}; a dataset keeps the "
                               f"features it was started with: write to a new folder or delete this one")  # fmt: skip
        for name, ft in user.items():
            old = stored[name]
            same_shape = ft["shape"] == old["shape"] or (ft["dtype"] == "video" and ft["shape"] is None)
            if ft["dtype"] != old["dtype"] or not same_shape or ft["names"] != old["names"]:
                raise DatasetError(f"{where}: feature {name!r} is {old}, the writer was given {ft}")
            codec = old.get("info", {}).get("video.codec", self.video_codec)
            if ft["dtype"] == "video" and codec != self.video_codec:
                raise DatasetError(f"{where}: feature {name!r} is encoded as {codec}, the writer was given "
                                   f"{self.video_codec}")  # fmt: skip
        return {name: dict(ft) for name, ft in stored.items()}

    def _recover(self, clean_staging: bool) -> _State:
        """Bring the files back to what info.json commits (see the module docstring); return that state."""
        info = self._read_info()
        episodes = info["total_episodes"] if info else 0
        frames = info["total_frames"] if info else 0
        ntasks = info["total_tasks"] if info else 0
        meta = self.root / "meta"
        meta.mkdir(parents=True, exist_ok=True)
        tasks = [r["task"] for r in self._truncate_jsonl("tasks.jsonl", ntasks, "task_index")]
        lengths = [r["length"] for r in self._truncate_jsonl("episodes.jsonl", episodes, "episode_index")]
        self._truncate_jsonl("episodes_stats.jsonl", episodes, "episode_index")
        if sum(lengths) != frames:
            raise DatasetError(f"{meta / 'episodes.jsonl'}: lengths sum to {sum(lengths)}, info.json total_frames "
                               f"is {frames}; refusing to append")  # fmt: skip
        for path in _files_under(self.root, ("data", "videos", "meta")):
            match = EPISODE_FILE.match(path.name)
            if is_temporary(path) or (match and int(match.group(1)) >= episodes):
                path.unlink()
        if clean_staging:  # staged videos of episodes never added (a crashed writer's)
            shutil.rmtree(self.root / STAGING_DIR, ignore_errors=True)
        return _State(episodes, frames, tasks)

    def _truncate_jsonl(self, name: str, count: int, index_key: str) -> list[dict[str, Any]]:
        """The first ``count`` records of meta/<name> (which must be numbered 0..count-1); later lines dropped."""
        path = self.root / "meta" / name
        lines = path.read_bytes().split(b"\n") if path.exists() else []
        records, kept = [], 0
        for number, line in enumerate(lines[:count]):
            try:
                record = json.loads(line)
                ok = record[index_key] == number
            except (ValueError, KeyError, TypeError):
                ok = False
            if not ok or (number == len(lines) - 1):  # a record must end with a newline
                break
            records.append(record)
            kept += len(line) + 1
        if len(records) < count:
            raise DatasetError(f"{path}: {len(records)} complete records numbered from 0, info.json commits "
                               f"{count}; refusing to append")  # fmt: skip
        if not path.exists() or path.stat().st_size != kept:
            self._write_atomic(path, b"".join(line + b"\n" for line in lines[:count]))
        return records


def _files_under(root: Path, folders: Iterable[str]) -> list[Path]:
    return [p for folder in folders if (root / folder).exists() for p in (root / folder).rglob("*") if p.is_file()]


def _rmdir_quietly(path: Path) -> None:
    try:
        path.rmdir()
    except OSError:
        pass


# ------------------------------------------------------------------- synthetic frames (tests, benchmarks)


def synthetic_frames(length: int, height: int, width: int, seed: int = 0) -> np.ndarray:
    """Smooth moving colour gradients, (T, H, W, 3) uint8: a stand-in for rendered frames."""
    phase = np.random.default_rng(seed).uniform(0, 2 * np.pi, 3)
    t = np.arange(length, dtype=np.float32)[:, None, None]
    y = np.arange(height, dtype=np.float32)[None, :, None]
    x = np.arange(width, dtype=np.float32)[None, None, :]
    out = np.empty((length, height, width, 3), np.uint8)
    out[..., 0] = 128 + 90 * np.sin(x / width * 2 * np.pi + 0.2 * t + phase[0])  # (T, 1, W), broadcast over y
    out[..., 1] = 128 + 90 * np.cos(y / height * 2 * np.pi + 0.1 * t + phase[1])
    out[..., 2] = 128 + 60 * np.sin((x + y) / (width + height) * 4 * np.pi - 0.15 * t + phase[2])
    return out
