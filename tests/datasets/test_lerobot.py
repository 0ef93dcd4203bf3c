"""LeRobot v2.1 writer and validator: a synthetic dataset validates, round-trips, and every corruption is caught."""

from __future__ import annotations

import json
import pickle
import shutil
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from stages.datasets import (
    DatasetError,
    LeRobotWriter,
    VideoError,
    available_codecs,
    encode_video,
    load_episode,
    validate_dataset,
)
from stages.datasets.lerobot import synthetic_frames

FPS = 10
HEAD = "observation.images.head"
LENGTHS = (12, 7, 20)
TASKS = ("fold the t-shirt", "flatten the trousers", "fold the t-shirt")
H, W = 48, 64
FEATURES = {
    "observation.state": {"dtype": "float32", "shape": [8], "names": [f"s{i}" for i in range(8)]},
    "action": {"dtype": "float32", "shape": [8], "names": None},
    "weight": {"dtype": "float32", "shape": [1], "names": None},
    "stage": {"dtype": "int64", "shape": [1], "names": None},
    "garment_id": {"dtype": "string", "shape": [1], "names": None},
    "joint_angles": {"dtype": "float32", "shape": [14], "names": None},
    HEAD: {"dtype": "video", "shape": None},  # size taken from the first episode
}


def episode(seed: int, length: int, height: int = H, width: int = W) -> tuple[dict, dict]:
    rng = np.random.default_rng(seed)
    frames = {
        "observation.state": rng.normal(size=(length, 8)).astype(np.float32),
        "action": rng.normal(size=(length, 8)).astype(np.float32),
        "weight": rng.uniform(0, 1, length).astype(np.float32),
        "stage": np.minimum(np.arange(length) // 4, 2),
        "garment_id": f"tshirt_short/{seed:04d}",
        "joint_angles": rng.normal(size=(length, 14)).astype(np.float32),
    }
    return frames, {HEAD: synthetic_frames(length, height, width, seed)}


def write(root: Path, count: int = 3, **kwargs) -> list[tuple[dict, dict]]:
    inputs = [episode(e, LENGTHS[e % 3]) for e in range(count)]
    with LeRobotWriter(root, FPS, FEATURES, "foldnet_bimanual", **kwargs) as writer:
        for e, (frames, videos) in enumerate(inputs):
            writer.add_episode(frames, videos, TASKS[e % 3])
    return inputs


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> tuple[Path, list[tuple[dict, dict]]]:
    root = tmp_path_factory.mktemp("lerobot") / "ds"
    return root, write(root)


@pytest.fixture
def copy(written, tmp_path) -> Path:
    """A private copy of the written dataset, to corrupt."""
    target = tmp_path / "ds"
    shutil.copytree(written[0], target)
    return target


def read_info(root: Path) -> dict:
    return json.loads((root / "meta/info.json").read_text())


def jsonl(root: Path, name: str) -> list[dict]:
    return [json.loads(line) for line in (root / "meta" / name).read_text().splitlines()]


# ---------------------------------------------------------------------------------------------- valid output


def test_written_dataset_is_valid_with_lerobot_meta(written):
    root, _ = written
    assert validate_dataset(root) == []
    info = read_info(root)
    assert info["codebase_version"] == "v2.1"
    assert (info["total_episodes"], info["total_frames"], info["total_tasks"]) == (3, sum(LENGTHS), 2)
    assert (info["total_videos"], info["total_chunks"], info["splits"]) == (3, 1, {"train": "0:3"})
    head = info["features"][HEAD]
    assert head["shape"] == [H, W, 3] and head["names"] == ["height", "width", "channels"]
    assert head["info"]["video.codec"] == "h264" and head["info"]["video.pix_fmt"] == "yuv420p"
    assert head["info"]["video.is_depth_map"] is False and head["info"]["has_audio"] is False
    assert list(info["features"])[-5:] == ["timestamp", "frame_index", "episode_index", "index", "task_index"]
    assert jsonl(root, "tasks.jsonl") == [{"task_index": 0, "task": TASKS[0]}, {"task_index": 1, "task": TASKS[1]}]
    assert jsonl(root, "episodes.jsonl") == [
        {"episode_index": e, "tasks": [TASKS[e]], "length": n} for e, n in enumerate(LENGTHS)
    ]
    for e in range(3):
        assert (root / f"data/chunk-000/episode_{e:06d}.parquet").is_file()
        assert (root / f"videos/chunk-000/{HEAD}/episode_{e:06d}.mp4").is_file()
    assert not (root / ".staging").exists()


def test_round_trip_of_columns_index_columns_and_videos(written):
    root, inputs = written
    start = 0
    for e, (frames, videos) in enumerate(inputs):
        df, decoded = load_episode(root, e)
        n = LENGTHS[e]
        for name in ("observation.state", "action", "joint_angles"):
            np.testing.assert_array_equal(np.stack(df[name].to_numpy()), frames[name])
        np.testing.assert_array_equal(df["weight"].to_numpy(), frames["weight"])
        np.testing.assert_array_equal(df["stage"].to_numpy(), frames["stage"])
        assert df["garment_id"].tolist() == [frames["garment_id"]] * n
        np.testing.assert_array_equal(df["timestamp"].to_numpy(), (np.arange(n) / FPS).astype(np.float32))
        np.testing.assert_array_equal(df["frame_index"].to_numpy(), np.arange(n))
        assert set(df["episode_index"]) == {e} and set(df["task_index"]) == {0 if e != 1 else 1}
        np.testing.assert_array_equal(df["index"].to_numpy(), start + np.arange(n))
        start += n
        assert decoded[HEAD].shape == videos[HEAD].shape
        assert np.abs(decoded[HEAD].astype(int) - videos[HEAD]).mean() < 8


def test_episode_stats_are_lerobots(written):
    root, inputs = written
    stats = jsonl(root, "episodes_stats.jsonl")
    assert [s["episode_index"] for s in stats] == [0, 1, 2]
    frames, videos = inputs[2]
    s = stats[2]["stats"]
    np.testing.assert_allclose(s["action"]["mean"], frames["action"].mean(0), rtol=1e-6)
    np.testing.assert_allclose(s["joint_angles"]["std"], frames["joint_angles"].std(0), rtol=1e-5)
    assert s["weight"]["min"] == [pytest.approx(float(frames["weight"].min()))] and s["weight"]["count"] == [20]
    assert s["index"]["min"] == [19] and s["index"]["max"] == [38]
    assert "garment_id" not in s  # LeRobot keeps no statistics of strings
    head = {k: np.asarray(v) for k, v in s[HEAD].items()}
    assert head["mean"].shape == (3, 1, 1) and head["count"].tolist() == [20]
    expected = videos[HEAD].reshape(-1, 3).mean(0) / 255
    np.testing.assert_allclose(head["mean"].ravel(), expected, rtol=1e-6)
    assert 0 <= head["min"].min() <= head["max"].max() <= 1


def test_chunks_and_a_dataset_without_videos(tmp_path):
    features = {"action": {"dtype": "float32", "shape": [8]}, "mode": {"dtype": "int64"}}
    with LeRobotWriter(tmp_path, 5, features, "r", chunks_size=2) as writer:
        for e in range(3):
            info = writer.add_episode({"action": np.zeros((4, 8), np.float32), "mode": [e] * 4}, {}, "t")
    assert info.chunk == 1 and info.data_path == tmp_path / "data/chunk-001/episode_000002.parquet"
    assert read_info(tmp_path)["total_chunks"] == 2 and read_info(tmp_path)["video_path"] is None
    assert validate_dataset(tmp_path) == []


def test_episode_metadata_lands_in_episodes_jsonl_and_may_not_shadow_its_keys(tmp_path):
    features = {"action": {"dtype": "float32", "shape": [2]}}
    with LeRobotWriter(tmp_path, 5, features, "r") as writer:
        writer.add_episode({"action": np.zeros((3, 2), np.float32)}, {}, "t", {"dagger_round": 2})
        with pytest.raises(DatasetError, match="length"):
            writer.add_episode({"action": np.zeros((3, 2), np.float32)}, {}, "t", {"length": 9})
    lines = (tmp_path / "meta/episodes.jsonl").read_text().splitlines()
    assert [json.loads(line) for line in lines] == [{"episode_index": 0, "tasks": ["t"], "length": 3, "dagger_round": 2}]
    assert validate_dataset(tmp_path) == []


@pytest.mark.skipif("av1" not in available_codecs(), reason="PyAV built without libsvtav1")
def test_av1_videos(tmp_path):
    features = {"action": {"dtype": "float32", "shape": [2]}, HEAD: {"dtype": "video", "shape": [64, 64, 3]}}
    frames = synthetic_frames(6, 64, 64)
    with LeRobotWriter(tmp_path, FPS, features, "r", video_codec="av1") as writer:
        writer.add_episode({"action": np.zeros((6, 2), np.float32)}, {HEAD: frames}, "t")
    assert read_info(tmp_path)["features"][HEAD]["info"]["video.codec"] == "av1"
    assert validate_dataset(tmp_path) == []
    assert np.abs(load_episode(tmp_path, 0)[1][HEAD].astype(int) - frames).mean() < 8


def test_episodes_prepared_in_a_worker_are_added_by_the_writer(tmp_path):
    with LeRobotWriter(tmp_path, FPS, FEATURES, "r") as writer:
        fmt = pickle.loads(pickle.dumps(writer.format))  # as a worker process receives it
        frames, videos = episode(0, 200)
        sent = pickle.dumps(fmt.prepare(frames, videos, "t"))  # what goes back to the writer: paths and statistics
        raw = sum(np.asarray(v).nbytes for v in frames.values() if not isinstance(v, str))
        assert len(sent) < raw / 3 < videos[HEAD].nbytes
        prepared = pickle.loads(sent)
        staged = [prepared.columns, *prepared.videos.values()]
        assert all(p.is_file() and p.is_relative_to(tmp_path / ".staging") for p in staged)
        info = writer.add_prepared(prepared)
    assert info.length == 200 and validate_dataset(tmp_path) == []
    np.testing.assert_array_equal(np.stack(load_episode(tmp_path, 0)[0]["action"]), frames["action"])
    assert not (tmp_path / ".staging").exists()


# ---------------------------------------------------------------------------------------------- corruptions


def reencode(path: Path, frames: np.ndarray) -> None:
    encode_video(frames, path, FPS)


def rewrite_column(path: Path, name: str, change) -> None:
    table = pq.read_table(path)
    values = change(table.column(name).to_numpy().copy())
    i = table.schema.get_field_index(name)
    pq.write_table(table.set_column(i, table.schema.field(name), pa.array(values, table.schema.field(name).type)),
                   path)  # fmt: skip


def edit_json(path: Path, edit) -> None:
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data))


def edit_jsonl(path: Path, line: int, edit) -> None:
    records = [json.loads(text) for text in path.read_text().splitlines()]
    edit(records[line])
    path.write_text("".join(json.dumps(r) + "\n" for r in records))


VIDEO_1 = f"videos/chunk-000/{HEAD}/episode_000001.mp4"
DATA_2 = "data/chunk-000/episode_000002.parquet"


def corrupt_missing_video(root: Path) -> None:
    (root / VIDEO_1).unlink()


def corrupt_short_video(root: Path) -> None:
    reencode(root / VIDEO_1, synthetic_frames(LENGTHS[1] - 1, H, W, 1))


def corrupt_video_size(root: Path) -> None:
    reencode(root / VIDEO_1, synthetic_frames(LENGTHS[1], H + 2, W, 1))


def corrupt_timestamp(root: Path) -> None:
    rewrite_column(root / DATA_2, "timestamp", lambda ts: ts + np.float32(1e-3) * (np.arange(len(ts)) == 3))


def corrupt_episode_index_column(root: Path) -> None:
    rewrite_column(root / DATA_2, "episode_index", lambda e: e + 1)


def corrupt_episode_numbering(root: Path) -> None:
    edit_jsonl(root / "meta/episodes.jsonl", 2, lambda r: r.update(episode_index=3))


def corrupt_total_frames(root: Path) -> None:
    edit_json(root / "meta/info.json", lambda info: info.update(total_frames=info["total_frames"] + 1))


def corrupt_total_episodes(root: Path) -> None:
    edit_json(root / "meta/info.json", lambda info: info.update(total_episodes=4))


def corrupt_index(root: Path) -> None:
    rewrite_column(root / DATA_2, "index", lambda i: i + 1)


def corrupt_length(root: Path) -> None:
    edit_jsonl(root / "meta/episodes.jsonl", 0, lambda r: r.update(length=11))


def corrupt_dtype(root: Path) -> None:
    table = pq.read_table(root / DATA_2)
    i = table.schema.get_field_index("weight")
    pq.write_table(table.set_column(i, "weight", table.column("weight").cast(pa.float64())), root / DATA_2)


def corrupt_stats(root: Path) -> None:
    edit_jsonl(root / "meta/episodes_stats.jsonl", 1, lambda r: r["stats"].pop("joint_angles"))


def corrupt_task_index(root: Path) -> None:
    rewrite_column(root / DATA_2, "task_index", lambda t: t + 5)


def corrupt_stray_episode(root: Path) -> None:
    shutil.copy(root / DATA_2, root / "data/chunk-000/episode_000003.parquet")


@pytest.mark.parametrize(
    ("corrupt", "names"),
    [
        (corrupt_missing_video, [VIDEO_1, "missing"]),
        (corrupt_short_video, [VIDEO_1, f"{LENGTHS[1] - 1} video frames", f"{LENGTHS[1]} rows"]),
        (corrupt_video_size, [VIDEO_1, f"{W}x{H + 2} pixels"]),
        (corrupt_timestamp, [DATA_2, "timestamp", "row 3"]),
        (corrupt_episode_index_column, [DATA_2, "episode_index", "expected 2"]),
        (corrupt_episode_numbering, ["meta/episodes.jsonl line 3", "episode_index 3, expected 2"]),
        (corrupt_total_frames, ["meta/info.json", "total_frames is 40", "39"]),
        (corrupt_total_episodes, ["meta/info.json", "total_episodes is 4"]),
        (corrupt_index, [DATA_2, "index is not 19..38"]),
        (corrupt_length, ["data/chunk-000/episode_000000.parquet", "12 rows", "length is 11"]),
        (corrupt_dtype, [DATA_2, "column weight is double", "float"]),
        (corrupt_stats, ["meta/episodes_stats.jsonl line 2", "stats.joint_angles"]),
        (corrupt_task_index, [DATA_2, "task_index outside 0..1"]),
        (corrupt_stray_episode, ["data/chunk-000/episode_000003.parquet", "not listed"]),
    ],
    ids=lambda v: v.__name__.removeprefix("corrupt_") if callable(v) else None,
)
def test_validator_names_the_file_and_field_of_each_corruption(copy, corrupt, names):
    corrupt(copy)
    problems = validate_dataset(copy)
    assert any(all(n in p for n in names) for p in problems), problems


def test_validator_reports_missing_meta(copy):
    (copy / "meta/info.json").unlink()
    assert validate_dataset(copy) == ["meta/info.json: missing"]


# ---------------------------------------------------------------------------------------------- crashes and resume


def test_resume_after_a_crash_cleans_up_and_continues_the_indices(copy):
    # What a writer killed while adding episode 3 can leave: a temp parquet, a renamed video, torn jsonl lines.
    (copy / "data/chunk-000/.episode_000003.parquet.0123abcd.tmp").write_bytes(b"partial")
    shutil.copy(copy / VIDEO_1, copy / f"videos/chunk-000/{HEAD}/episode_000003.mp4")
    with open(copy / "meta/episodes.jsonl", "a") as fh:
        fh.write('{"episode_index": 3, "tasks": ["fold the t-shirt"], "len')
    (copy / ".staging/episode-x").mkdir(parents=True)
    (copy / ".staging/episode-x" / f"{HEAD}.mp4").write_bytes(b"orphan")
    problems = validate_dataset(copy)
    assert any(".episode_000003.parquet.0123abcd.tmp" in p and "temporary" in p for p in problems), problems
    assert any("episode_000003.mp4" in p and "not listed" in p for p in problems), problems

    with LeRobotWriter(copy, FPS, FEATURES, "foldnet_bimanual") as writer:
        assert writer.total_episodes == 3 and writer.total_frames == sum(LENGTHS)
        assert not any(copy.rglob("*.tmp")) and not (copy / ".staging").exists()
        info = writer.add_episode(*episode(3, 5), "a new task")
    assert (info.episode_index, info.index_start, info.task_index) == (3, sum(LENGTHS), 2)
    assert validate_dataset(copy) == []
    df, _ = load_episode(copy, 3)
    np.testing.assert_array_equal(df["index"].to_numpy(), sum(LENGTHS) + np.arange(5))


def test_a_failure_while_committing_rolls_back_to_the_last_episode(copy, monkeypatch):
    writer = LeRobotWriter(copy, FPS, FEATURES, "foldnet_bimanual")
    real = LeRobotWriter._write_atomic

    def failing(self, path, data):
        if path.name == "info.json":
            raise OSError("disk full")
        real(self, path, data)

    monkeypatch.setattr(LeRobotWriter, "_write_atomic", failing)
    with pytest.raises(OSError, match="disk full"):
        writer.add_episode(*episode(3, 5), "a new task")
    assert validate_dataset(copy) == []  # files and jsonl lines of the failed episode are gone
    assert writer.total_episodes == 3 and writer.tasks == [TASKS[0], TASKS[1]]
    monkeypatch.setattr(LeRobotWriter, "_write_atomic", real)
    assert writer.add_episode(*episode(3, 5), "a new task").episode_index == 3
    assert validate_dataset(copy) == []


def test_reopening_with_other_settings_is_refused(copy):
    with pytest.raises(DatasetError, match="fps is 10"):
        LeRobotWriter(copy, 15, FEATURES, "foldnet_bimanual")
    with pytest.raises(DatasetError, match="feature 'action'"):
        LeRobotWriter(copy, FPS, FEATURES | {"action": {"dtype": "float32", "shape": [7]}}, "foldnet_bimanual")
    if "av1" in available_codecs():
        with pytest.raises(DatasetError, match="encoded as h264"):
            LeRobotWriter(copy, FPS, FEATURES, "foldnet_bimanual", video_codec="av1")


def test_reopening_with_other_features_names_the_file_and_the_feature(copy):
    """An older dataset (here: without a feature the writer now writes) is refused with what differs, not a crash."""
    newer = FEATURES | {"observation.environment_state": {"dtype": "float32", "shape": [3]}}
    with pytest.raises(DatasetError, match=r"meta/info.json: feature 'observation.environment_state' missing.*"
                                           r"write to a new folder or delete this one"):  # fmt: skip
        LeRobotWriter(copy, FPS, newer, "foldnet_bimanual")
    older = {k: ft for k, ft in FEATURES.items() if k != "weight"}
    with pytest.raises(DatasetError, match="feature 'weight' not given to the writer"):
        LeRobotWriter(copy, FPS, older, "foldnet_bimanual")
    with pytest.raises(DatasetError, match="features in the order"):
        LeRobotWriter(copy, FPS, dict(reversed(FEATURES.items())), "foldnet_bimanual")
    assert validate_dataset(copy) == []  # refused before anything was touched


def test_the_environment_state_is_optional_but_checked_when_present(tmp_path):
    """Datasets with and without observation.environment_state validate; a malformed one is reported."""
    key, names = "observation.environment_state", ["crotch.x", "crotch.y", "crotch.z", "waist_front.x"]
    features = {k: ft for k, ft in FEATURES.items() if k != HEAD}
    for size, problem in ((3, None), (4, "must be float32 of shape [3K]")):
        root = tmp_path / str(size)
        frames, _ = episode(0, 5)
        frames[key] = np.zeros((5, size), np.float32)
        spec = {"dtype": "float32", "shape": [size], "names": names[:size]}
        with LeRobotWriter(root, FPS, features | {key: spec}, "r") as writer:
            writer.add_episode(frames, {}, "t")
        problems = validate_dataset(root)
        assert problems == [] if problem is None else any(problem in p and key in p for p in problems), problems
    edit_json(root / "meta/info.json", lambda info: info["features"][key].update(names=names[:2]))
    assert any(f"features.{key}: 2 names for shape [4]" in p for p in validate_dataset(root))


# ---------------------------------------------------------------------------------------------- bad input


@pytest.fixture
def writer(tmp_path):
    with LeRobotWriter(tmp_path, FPS, FEATURES, "r") as w:
        yield w


def test_mismatched_lengths_name_the_columns(writer):
    frames, videos = episode(0, 6)
    frames["action"] = frames["action"][:5]
    with pytest.raises(DatasetError, match=r"frames\['action'\]: 5.*frames\['weight'\]: 6"):
        writer.add_episode(frames, videos, "t")
    frames, videos = episode(0, 6)
    videos[HEAD] = videos[HEAD][:4]
    with pytest.raises(DatasetError, match=r"videos\['observation.images.head'\]: 4"):
        writer.add_episode(frames, videos, "t")


def test_wrong_image_size_for_a_key_is_refused_and_leaves_nothing(writer, tmp_path):
    writer.add_episode(*episode(0, 6), "t")
    frames, videos = episode(1, 6, height=H + 2)
    with pytest.raises(DatasetError, match=r"videos\['observation.images.head'\]: frames are \[50, 64, 3\]"):
        writer.add_episode(frames, videos, "t")
    assert writer.total_episodes == 1 and validate_dataset(tmp_path) == []
    assert not any((tmp_path / ".staging").rglob("*.mp4"))


def test_episodes_prepared_before_the_size_was_known_are_checked_when_added(tmp_path):
    with LeRobotWriter(tmp_path, FPS, FEATURES, "r") as writer:
        fmt = writer.format  # the head camera's size is not known yet
        first, second = fmt.prepare(*episode(0, 6), "t"), fmt.prepare(*episode(1, 6, width=W + 2), "t")
        writer.add_prepared(first)
        with pytest.raises(DatasetError, match=r"videos\['observation.images.head'\]: frames are \[48, 66, 3\]"):
            writer.add_prepared(second)
        assert not any(p.exists() for p in second.videos.values())
    assert read_info(tmp_path)["total_episodes"] == 1 and validate_dataset(tmp_path) == []


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (lambda f, v: f.update(weight=np.array(["a"] * 6)), r"frames\['weight'\]: dtype <U1 cannot be stored"),
        (lambda f, v: f.update(stage=np.zeros(6, np.float32)), r"frames\['stage'\]: dtype float32 cannot be stored"),
        (lambda f, v: f.update(action=np.zeros((6, 7), np.float32)), r"frames\['action'\]: shape \(6, 7\)"),
        (lambda f, v: f.update(garment_id=[1] * 6), r"frames\['garment_id'\]: expected one string or 6 strings"),
        (lambda f, v: f.pop("joint_angles"), r"frames: missing \['joint_angles'\]"),
        (lambda f, v: f.update(extra=np.zeros(6)), r"frames: not in the features \['extra'\]"),
        (lambda f, v: v.update({HEAD: v[HEAD].astype(np.float32)}), r"videos\['observation.images.head'\]: expected"),
        (lambda f, v: v.update({HEAD: synthetic_frames(6, 47, 64)}), "even width and height"),
    ],
)
def test_bad_columns_and_videos_are_named(writer, change, match):
    frames, videos = episode(0, 6)
    change(frames, videos)
    with pytest.raises((DatasetError, VideoError), match=match):
        writer.add_episode(frames, videos, "t")
    assert writer.total_episodes == 0


def test_bad_feature_specs_are_refused(tmp_path):
    with pytest.raises(DatasetError, match="feature 'x': dtype 'float'"):
        LeRobotWriter(tmp_path, FPS, {"x": {"dtype": "float", "shape": [2]}}, "r")
    with pytest.raises(DatasetError, match="feature 'img': video shape"):
        LeRobotWriter(tmp_path, FPS, {"img": {"dtype": "video", "shape": [48, 64]}}, "r")
    with pytest.raises(DatasetError, match="feature 'timestamp'"):
        LeRobotWriter(tmp_path, FPS, {"timestamp": {"dtype": "float64", "shape": [1]}}, "r")
