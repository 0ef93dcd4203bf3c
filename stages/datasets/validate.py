"""Check a LeRobot v2.1 dataset against its own meta, file by file; load one episode back.

``validate_dataset(root)`` returns a list of problems, each starting with the file (relative to the root) and
naming the field; an empty list means the dataset is consistent: info.json totals and features agree with the
files, every parquet has exactly the declared columns and types, the index columns are what LeRobot computes
(``timestamp == float32(frame_index / fps)`` exactly, frame_index 0..T-1, episode_index constant and episodes
numbered 0..N-1, a contiguous global index, valid task indices), every video decodes to as many frames as its
parquet has rows, at the declared size and at times ``i / fps``, and statistics exist for every feature and
episode. A vector feature's names, when given, name each of its numbers; ``observation.environment_state`` (optional:
older FoldNet datasets have none) must be float32 xyz triples.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from .lerobot import (
    CODEBASE_VERSION,
    DEFAULT_FEATURES,
    EPISODE_FILE,
    STAT_KEYS,
    arrow_type,
    data_file,
    episode_chunk,
    is_temporary,
    video_file,
    video_keys,
)
from .video import VideoError, decode_video, probe_video

INFO_KEYS = (
    "codebase_version", "robot_type", "total_episodes", "total_frames", "total_tasks", "total_videos",
    "total_chunks", "chunks_size", "fps", "splits", "data_path", "video_path", "features",
)  # fmt: skip
VIDEO_INFO_KEYS = ("video.fps", "video.height", "video.width", "video.codec", "video.pix_fmt",
                   "video.is_depth_map", "has_audio")  # fmt: skip
TIME_TOLERANCE_S = 1e-4  # LeRobot's default tolerance between a requested timestamp and a decoded frame's
#: LeRobot's key for low-dimensional environment state: in FoldNet's datasets the garment's keypoints, xyz each
#: (stages/folding/observation.py)
ENVIRONMENT_STATE_KEY = "observation.environment_state"


def validate_dataset(root: Path | str, *, videos: bool = True) -> list[str]:
    """Every inconsistency found in the dataset at ``root`` ([] = valid). ``videos=False`` skips decoding."""
    root = Path(root)
    problems: list[str] = []
    info = _read_json(root, "meta/info.json", problems)
    if not isinstance(info, dict) or not _check_info(info, problems):
        return problems
    tasks = _read_jsonl(root, "meta/tasks.jsonl", problems)
    episodes = _read_jsonl(root, "meta/episodes.jsonl", problems)
    stats = _read_jsonl(root, "meta/episodes_stats.jsonl", problems)
    task_names = _check_tasks(info, tasks, problems)
    _check_episodes(info, episodes, task_names, problems)
    _check_stats(info, episodes, stats, problems)
    start = 0
    for number, record in enumerate(episodes):
        e = number  # files are expected at 0..N-1 whatever the line says (a wrong number is reported above)
        length = record.get("length") if isinstance(record, dict) else None
        rows = _check_episode_data(root, info, e, length, start, task_names, record, problems)
        if videos and isinstance(rows, int):
            for key in video_keys(info["features"]):
                _check_video(root, info, e, key, rows, problems)
        start += rows if isinstance(rows, int) else (length if isinstance(length, int) else 0)
    _check_files(root, info, len(episodes), problems)
    return problems


def load_episode(root: Path | str, episode_index: int) -> tuple[pd.DataFrame, dict[str, np.ndarray]]:
    """One episode's parquet as a DataFrame (vector features as arrays in object columns) and its videos
    decoded to (T, H, W, 3) uint8 RGB, by video key."""
    root = Path(root)
    info = json.loads((root / "meta" / "info.json").read_text())
    if not 0 <= episode_index < info["total_episodes"]:
        raise IndexError(f"{root}: episode {episode_index} not in 0..{info['total_episodes'] - 1}")
    frame = pq.read_table(root / data_file(info, episode_index)).to_pandas()
    decoded = {key: decode_video(root / video_file(info, episode_index, key)) for key in video_keys(info["features"])}
    return frame, decoded


# ---------------------------------------------------------------------------------------------- meta


def _read_json(root: Path, name: str, problems: list[str]) -> Any:
    try:
        return json.loads((root / name).read_text())
    except FileNotFoundError:
        problems.append(f"{name}: missing")
    except (OSError, ValueError) as exc:
        problems.append(f"{name}: unreadable: {exc}")
    return None


def _read_jsonl(root: Path, name: str, problems: list[str]) -> list[Any]:
    try:
        text = (root / name).read_text()
    except FileNotFoundError:
        problems.append(f"{name}: missing")
        return []
    if text and not text.endswith("\n"):
        problems.append(f"{name}: the last line is incomplete (no newline)")
    records = []
    for number, line in enumerate(text.splitlines(), start=1):
        try:
            records.append(json.loads(line))
        except ValueError as exc:
            problems.append(f"{name} line {number}: not JSON: {exc}")
            records.append(None)
    return records


def _check_info(info: dict[str, Any], problems: list[str]) -> bool:
    """Keys, types and features of info.json; False when it is too broken to check the files against."""
    where = "meta/info.json"
    missing = [k for k in INFO_KEYS if k not in info]
    if missing:
        problems.append(f"{where}: missing keys {missing}")
        return False
    if info["codebase_version"] != CODEBASE_VERSION:
        problems.append(f"{where}: codebase_version {info['codebase_version']!r}, expected {CODEBASE_VERSION!r}")
    for key in ("total_episodes", "total_frames", "total_tasks", "total_videos", "total_chunks"):
        if not isinstance(info[key], int) or info[key] < 0:
            problems.append(f"{where}: {key} {info[key]!r} is not a non-negative integer")
    for key in ("fps", "chunks_size"):
        if not isinstance(info[key], int) or info[key] <= 0:
            problems.append(f"{where}: {key} {info[key]!r} is not a positive integer")
            return False
    features = info["features"]
    if not isinstance(features, dict):
        problems.append(f"{where}: features is not an object")
        return False
    ok = True
    for name, ft in features.items():
        if not isinstance(ft, dict) or not {"dtype", "shape", "names"} <= set(ft):
            problems.append(f"{where}: features.{name} needs dtype, shape and names")
            ok = False
        elif ft["dtype"] == "video":
            ok &= _check_video_feature(info, name, ft, problems)
        else:
            try:
                arrow_type(ft)
            except (TypeError, ValueError, IndexError):
                problems.append(f"{where}: features.{name}: unsupported dtype/shape {ft['dtype']!r} {ft['shape']}")
                ok = False
                continue
            _check_vector_names(name, ft, problems)
    if isinstance(features.get(ENVIRONMENT_STATE_KEY), dict):
        _check_environment_state(features[ENVIRONMENT_STATE_KEY], problems)
    for name, default in DEFAULT_FEATURES.items():
        ft = features.get(name)
        if not isinstance(ft, dict) or ft.get("dtype") != default["dtype"] or list(ft.get("shape", [])) != [1]:
            problems.append(f"{where}: features.{name} must be {{dtype: {default['dtype']}, shape: [1]}}, got {ft}")
            ok = False
    if video_keys(features) and not isinstance(info["video_path"], str):
        problems.append(f"{where}: video_path is {info['video_path']!r} but there are video features")
        ok = False
    return ok


def _check_vector_names(name: str, ft: Mapping[str, Any], problems: list[str]) -> None:
    """A vector feature's names, when it has a list of them, name each number (LeRobot's per-dimension names)."""
    names, size = ft["names"], ft["shape"][0]
    if isinstance(names, list) and list(ft["shape"]) != [1] and len(names) != size:
        problems.append(f"meta/info.json: features.{name}: {len(names)} names for shape {ft['shape']}")


def _check_environment_state(ft: Mapping[str, Any], problems: list[str]) -> None:
    """xyz per keypoint: float32 of shape [3K], K >= 1, a name per number."""
    size = ft["shape"][0] if isinstance(ft.get("shape"), list) and len(ft["shape"]) == 1 else None
    if ft.get("dtype") != "float32" or not isinstance(size, int) or size < 3 or size % 3:
        problems.append(f"meta/info.json: features.{ENVIRONMENT_STATE_KEY} must be float32 of shape [3K] (xyz of K "
                        f"keypoints), got {ft.get('dtype')!r} {ft.get('shape')}")  # fmt: skip
    elif not isinstance(ft.get("names"), list):
        problems.append(f"meta/info.json: features.{ENVIRONMENT_STATE_KEY} needs a name per number, got "
                        f"{ft.get('names')!r}")  # fmt: skip


def _check_video_feature(info: Mapping[str, Any], name: str, ft: Mapping[str, Any], problems: list[str]) -> bool:
    where = f"meta/info.json: features.{name}"
    shape = ft["shape"]
    if not (isinstance(shape, list) and len(shape) == 3 and shape[2] == 3 and all(isinstance(n, int) for n in shape)):
        problems.append(f"{where}: shape {shape} is not [height, width, 3]")
        return False
    if ft["names"] != ["height", "width", "channels"]:
        problems.append(f"{where}: names {ft['names']} are not ['height', 'width', 'channels']")
    vinfo = ft.get("info")
    if not isinstance(vinfo, dict):
        problems.append(f"{where}: no info (video.fps, video.codec, ...)")
        return True
    missing = [k for k in VIDEO_INFO_KEYS if k not in vinfo]
    if missing:
        problems.append(f"{where}.info: missing {missing}")
    expected = {"video.fps": info["fps"], "video.height": shape[0], "video.width": shape[1]}
    for key, value in expected.items():
        if key in vinfo and vinfo[key] != value:
            problems.append(f"{where}.info: {key} is {vinfo[key]!r}, expected {value!r}")
    return True


def _check_tasks(info: Mapping[str, Any], tasks: list[Any], problems: list[str]) -> list[str]:
    names: list[str] = []
    for number, record in enumerate(tasks):
        if (
            not isinstance(record, dict)
            or record.get("task_index") != number
            or not isinstance(record.get("task"), str)
        ):
            problems.append(f"meta/tasks.jsonl line {number + 1}: expected {{task_index: {number}, task: str}}, "
                            f"got {record}")  # fmt: skip
        names.append(record.get("task") if isinstance(record, dict) else None)
    duplicates = sorted({t for t in names if t is not None and names.count(t) > 1})
    if duplicates:
        problems.append(f"meta/tasks.jsonl: tasks listed more than once: {duplicates}")
    if len(tasks) != info["total_tasks"]:
        problems.append(f"meta/info.json: total_tasks is {info['total_tasks']}, meta/tasks.jsonl has {len(tasks)}")
    return names


def _check_episodes(info: Mapping[str, Any], episodes: list[Any], tasks: list[str], problems: list[str]) -> None:
    where = "meta/episodes.jsonl"
    total = 0
    for number, record in enumerate(episodes):
        line = f"{where} line {number + 1}"
        if not isinstance(record, dict):
            problems.append(f"{line}: not an object")
            continue
        if record.get("episode_index") != number:
            problems.append(f"{line}: episode_index {record.get('episode_index')!r}, expected {number} "
                            f"(episodes must be numbered 0..N-1 without gaps)")  # fmt: skip
        length = record.get("length")
        if not isinstance(length, int) or length <= 0:
            problems.append(f"{line}: length {length!r} is not a positive integer")
        else:
            total += length
        listed = record.get("tasks")
        if not isinstance(listed, list) or not listed or any(t not in tasks for t in listed):
            problems.append(f"{line}: tasks {listed!r} are not a non-empty list of tasks in meta/tasks.jsonl")
    n = len(episodes)
    expected = {
        "total_episodes": n,
        "total_frames": total,
        "total_videos": n * len(video_keys(info["features"])),
        "total_chunks": episode_chunk(n - 1, info["chunks_size"]) + 1 if n else 0,
    }
    for key, value in expected.items():
        if info[key] != value:
            problems.append(f"meta/info.json: {key} is {info[key]!r}, the files give {value} ({where})")
    if info["splits"] != {"train": f"0:{n}"}:
        problems.append(f"meta/info.json: splits is {info['splits']!r}, expected {{'train': '0:{n}'}}")


def _check_stats(info: Mapping[str, Any], episodes: list[Any], stats: list[Any], problems: list[str]) -> None:
    where = "meta/episodes_stats.jsonl"
    if len(stats) != len(episodes):
        problems.append(f"{where}: {len(stats)} lines, meta/episodes.jsonl has {len(episodes)}")
    features = info["features"]
    for number, record in enumerate(stats):
        line = f"{where} line {number + 1}"
        if (
            not isinstance(record, dict)
            or record.get("episode_index") != number
            or not isinstance(record.get("stats"), dict)
        ):
            problems.append(f"{line}: expected {{episode_index: {number}, stats: {{...}}}}")
            continue
        episode = episodes[number] if number < len(episodes) and isinstance(episodes[number], dict) else {}
        length, miscounted = episode.get("length"), []
        for name, ft in features.items():
            if ft["dtype"] == "string":
                continue  # LeRobot keeps no statistics of strings
            entry = record["stats"].get(name)
            if not isinstance(entry, dict) or any(k not in entry for k in STAT_KEYS):
                problems.append(f"{line}: stats.{name} missing or without {list(STAT_KEYS)}")
                continue
            shape = [3, 1, 1] if ft["dtype"] == "video" else list(ft["shape"])
            for key in STAT_KEYS[:4]:
                try:
                    got = list(np.asarray(entry[key], dtype=np.float64).shape)
                except (TypeError, ValueError):
                    got = None
                if got != shape:
                    problems.append(f"{line}: stats.{name}.{key} has shape {got}, expected {shape}")
            if ft["dtype"] != "video" and length is not None and entry["count"] != [length]:
                miscounted.append(name)
        if miscounted:
            problems.append(f"{line}: stats count is not [{length}] (the episode's length) for {miscounted}")


# ---------------------------------------------------------------------------------------------- files


def _check_episode_data(
    root: Path, info: Mapping[str, Any], e: int, length: Any, start: int, tasks: list[str], record: Any,
    problems: list[str],
) -> int | None:  # fmt: skip
    """Check episode ``e``'s parquet; its row count, or None when it could not be read."""
    name = data_file(info, e)
    try:
        table = pq.read_table(root / name)
    except FileNotFoundError:
        problems.append(f"{name}: missing")
        return None
    except (OSError, pa.ArrowException) as exc:
        problems.append(f"{name}: unreadable: {exc}")
        return None
    features = {k: ft for k, ft in info["features"].items() if ft["dtype"] != "video"}
    missing = [k for k in features if k not in table.column_names]
    extra = [k for k in table.column_names if k not in features]
    if missing:
        problems.append(f"{name}: missing columns {missing}")
    if extra:
        problems.append(f"{name}: columns not in info.json features {extra}")
    for column in [k for k in features if k in table.column_names]:
        expected = arrow_type(features[column])
        got = table.schema.field(column).type
        if got != expected:
            problems.append(f"{name}: column {column} is {got}, info.json declares {expected}")
    rows = table.num_rows
    if isinstance(length, int) and rows != length:
        problems.append(f"{name}: {rows} rows, meta/episodes.jsonl length is {length}")
    if missing or rows == 0:
        return rows

    def column(key: str) -> np.ndarray:
        return table.column(key).to_numpy()

    frame_index = column("frame_index")
    if not np.array_equal(frame_index, np.arange(rows)):
        problems.append(f"{name}: frame_index is not 0..{rows - 1}")
    timestamp = column("timestamp")
    expected_ts = (np.arange(rows) / info["fps"]).astype(np.float32)
    if timestamp.dtype != np.float32 or not np.array_equal(timestamp, expected_ts):
        bad = int(np.argmax(timestamp != expected_ts)) if timestamp.shape == expected_ts.shape else 0
        problems.append(f"{name}: timestamp is not float32(frame_index / fps) (fps {info['fps']}); first "
                        f"difference at row {bad}: {timestamp[bad]!r} != {expected_ts[bad]!r}")  # fmt: skip
    episode_index = column("episode_index")
    if not np.all(episode_index == e):
        problems.append(f"{name}: episode_index column holds {sorted(set(episode_index.tolist()))[:5]}, expected "
                        f"{e} in every row")  # fmt: skip
    index = column("index")
    if not np.array_equal(index, start + np.arange(rows)):
        problems.append(f"{name}: index is not {start}..{start + rows - 1} (contiguous after the previous episodes)")
    task_index = column("task_index")
    if np.any((task_index < 0) | (task_index >= len(tasks))):
        problems.append(f"{name}: task_index outside 0..{len(tasks) - 1} (meta/tasks.jsonl)")
    elif isinstance(record, dict) and isinstance(record.get("tasks"), list):
        used = sorted({tasks[i] for i in task_index.tolist()}, key=str)
        if used != sorted(record["tasks"], key=str):
            problems.append(f"{name}: task_index names tasks {used}, meta/episodes.jsonl lists {record['tasks']}")
    return rows


def _check_video(root: Path, info: Mapping[str, Any], e: int, key: str, rows: int, problems: list[str]) -> None:
    name = video_file(info, e, key)
    path = root / name
    if not path.exists():
        problems.append(f"{name}: missing")
        return
    try:
        probe = probe_video(path)
    except VideoError as exc:
        problems.append(f"{name}: {exc}")
        return
    if probe.frames != rows:
        problems.append(f"{name}: {probe.frames} video frames, {data_file(info, e)} has {rows} rows")
    height, width = info["features"][key]["shape"][:2]
    if (probe.height, probe.width) != (height, width):
        problems.append(f"{name}: {probe.width}x{probe.height} pixels, features.{key} declares {width}x{height}")
    vinfo = info["features"][key].get("info") or {}
    for field, got in (("video.codec", probe.codec), ("video.pix_fmt", probe.pix_fmt)):
        if field in vinfo and vinfo[field] != got:
            problems.append(f"{name}: {field} {got!r}, features.{key}.info says {vinfo[field]!r}")
    n = min(rows, probe.frames)
    expected = np.arange(n) / info["fps"]
    off = np.abs(probe.times_s[:n] - expected) > TIME_TOLERANCE_S
    if np.any(off):
        first = int(np.argmax(off))
        problems.append(f"{name}: frame {first} is at {probe.times_s[first]:.6f} s, expected {expected[first]:.6f} s")


def _check_files(root: Path, info: Mapping[str, Any], listed: int, problems: list[str]) -> None:
    """Episode files info.json does not commit (total_episodes is the commit record), and temporary files an
    interrupted write left."""
    n = info["total_episodes"] if isinstance(info["total_episodes"], int) else listed
    expected = {data_file(info, e) for e in range(n)}
    expected |= {video_file(info, e, k) for e in range(n) for k in video_keys(info["features"])}
    for folder in ("data", "videos", "meta"):
        for path in sorted((root / folder).rglob("*")) if (root / folder).exists() else []:
            if not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            if is_temporary(path):
                problems.append(f"{rel}: temporary file left by an interrupted write (reopen the writer to clean)")
            elif EPISODE_FILE.match(path.name) and rel not in expected:
                problems.append(
                    f"{rel}: episode file not listed in the meta (info.json total_episodes {n}; uncommitted episode?)"
                )
