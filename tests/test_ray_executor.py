"""The Ray executor: the same worker functions on a local Ray cluster give the same datasets as the spawned pool
(episode ids, manifest hashes, every file's bytes), results in task order, early closing cancels, and a missing
Ray is named with the extra that installs it."""

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from foldnet.cli import build_parser
from foldnet.flags import executor_of
from stages.datasets import decode_video
from stages.executor import Executor, ExecutorUnavailable, fan_out
from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest
from stages.garments.mesh import MeshConfig
from stages.keypoints.config import CaptureConfig
from stages.keypoints.dataset import DatasetRequest, make_keypoint_dataset
from stages.simulation.env import ResetOptions
from stages.texturing.generate import textured_garments
from storage import ArtifactStore

SMALL = DemoConfig(width_px=64, height_px=48, reset=ResetOptions(perfect=True))  # as tests/folding/test_demos.py
RAY = Executor("ray")
# built on import, before the garments fixture opens a GL context in this process: importing triton (diffusers,
# which the parser's defaults import) once Mesa's llvmpipe is loaded crashes the interpreter
PARSER = build_parser()
ROW_KEYS = ("id", "content_hash", "size_bytes", "episode_index", "length", "path", "video_path", "fold_distance_m")


@pytest.fixture(scope="module")
def ray_cluster():
    """A local Ray of 2 CPUs in its own short temp folder (Ray's socket paths must stay short)."""
    import ray

    folder = tempfile.mkdtemp(prefix="ray", dir="/tmp")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, _temp_dir=folder)
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # this module's workers travel by value
    yield ray
    ray.shutdown()
    shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture(scope="module")
def garments(tmp_path_factory):
    store = ArtifactStore(tmp_path_factory.mktemp("store"))
    meshes = MeshSetRequest(DEFAULT_TEMPLATES_DIR / "vest.yaml", count=1, config=MeshConfig(edge_length_m=0.045))
    return garment_folders(store, textured_garments(store, meshes).garments.rows)


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _where(task: int) -> tuple[int, int, str | None, bool]:
    import ray

    in_task = ray.is_initialized() and ray.get_runtime_context().get_task_id() is not None
    return task, os.getpid(), os.environ.get("LP_NUM_THREADS"), in_task


def _nap(seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def test_ray_tasks_run_in_ray_workers_initialized_as_the_pool_in_task_order(ray_cluster):
    results = list(fan_out(_where, list(range(6)), 2, RAY))
    assert [r[0] for r in results] == list(range(6))
    assert all(pid != os.getpid() and in_task for _, pid, _, in_task in results)
    assert {lp for _, _, lp, _ in results} == {"0"}  # rasterize_in_calling_thread ran in each worker process


def test_closing_a_ray_fan_out_early_cancels_the_rest(ray_cluster):
    """Ten 2 s naps on 2 CPUs take 10 s; closed after the first result, only those already running are waited for."""
    results = fan_out(_nap, [0.0] + [2.0] * 10, 2, RAY)
    assert next(results) == 0.0
    start = time.perf_counter()
    results.close()
    assert time.perf_counter() - start < 5.0


def test_two_demonstrations_on_ray_are_those_of_the_pool(ray_cluster, garments, tmp_path):
    """Same dataset root (episode ids include it), one manifest store per run: same ids, hashes and bytes. The MP4
    bitstreams may differ as two pool runs' sometimes do (libx264 under load; the rendered frames are the same:
    meta/episodes_stats.jsonl, exact integer sums over every frame, is byte-identical), so videos are compared
    decoded."""
    root = tmp_path / "dataset"
    made = {}
    for name, executor in (("pool", Executor()), ("ray", RAY)):
        store = ArtifactStore(tmp_path / f"{name}-store")
        summary = generate_demonstrations(root, DemoRequest(garments, 2, SMALL, seed=1, workers=2, executor=executor),
                                          store)  # fmt: skip
        assert summary.attempted == summary.kept == 2
        rows = store.manifest("demonstrations").read().to_pylist()
        made[name] = ([{k: r[k] for k in ROW_KEYS} for r in rows], _files(root))
        assert not (root / ".staging").exists()  # every staged episode file was moved in
        root.rename(tmp_path / f"{name}-dataset")
    (pool_rows, pool_files), (ray_rows, ray_files) = made["pool"], made["ray"]
    assert len(pool_rows) == 2 and ray_rows == pool_rows
    assert sorted(ray_files) == sorted(pool_files) and any(name.endswith(".mp4") for name in pool_files)
    assert {k: v for k, v in ray_files.items() if not k.endswith(".mp4")} == {
        k: v for k, v in pool_files.items() if not k.endswith(".mp4")}  # parquet, info.json, tasks, episodes, stats
    for name in (k for k in pool_files if k.endswith(".mp4")):
        pool_video, ray_video = (decode_video(tmp_path / f"{run}-dataset" / name).astype(int) for run in ("pool", "ray"))
        assert pool_video.shape == ray_video.shape and np.abs(pool_video - ray_video).mean() < 0.5


def test_keypoint_captures_on_ray_are_those_of_the_pool(ray_cluster, garments, tmp_path):
    capture = CaptureConfig(width_px=64, height_px=48, folds_per_garment=0, views_per_state=2)
    made = {}
    for name, executor in (("pool", Executor()), ("ray", RAY)):
        out = tmp_path / name
        make_keypoint_dataset(out, DatasetRequest(garments, 4, capture, seed=3, workers=2, executor=executor))
        made[name] = {k: v for k, v in _files(out).items() if k != "dataset.json"}  # dataset.json has timings
    assert made["ray"] == made["pool"]
    coco = json.loads(made["ray"]["annotations.json"])
    assert len(coco["images"]) == len(coco["annotations"]) == 4


def test_a_missing_ray_is_named_with_its_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now raises ImportError
    with pytest.raises(ExecutorUnavailable, match=r"pip install 'foldnet\[ray\]'"):
        RAY.check()
    with pytest.raises(ExecutorUnavailable, match=r"foldnet\[ray\]"):
        next(fan_out(abs, [1], 1, RAY))
    args = PARSER.parse_args(["demos", "--template", "vest", "--out", "x", "--executor", "ray"])
    with pytest.raises(SystemExit, match=r"foldnet\[ray\]"):
        executor_of(args)


def test_executor_flags_on_every_fan_out_command():
    parser = PARSER
    commands = [["demos", "--template", "vest", "--out", "x"], ["evaluate", "--policy", "p", "--template", "vest",
                "--out", "x"], ["dagger-round", "--policy", "p", "--template", "vest", "--out", "x"],
                ["dagger", "--template", "vest", "--base", "b", "--out", "x"], ["experiment", "policy", "--out", "x"],
                ["keypoints", "dataset", "--template", "vest", "--out", "x"]]  # fmt: skip
    for command in commands:
        assert executor_of(parser.parse_args(command)) == Executor()
        joined = executor_of(parser.parse_args([*command, "--ray-address", "head:6379"]))
        assert joined == Executor("ray", "head:6379")
    with pytest.raises(SystemExit, match="ray executor"):
        executor_of(parser.parse_args([*commands[0], "--executor", "pool", "--ray-address", "head:6379"]))
