"""Demonstration generation: episodes -> a valid LeRobot dataset, manifest rows, joint angles, resumption."""

import json

import numpy as np
import pytest

from stages.datasets import DatasetError, LeRobotWriter, load_episode, validate_dataset
from stages.datasets.lerobot import synthetic_frames
from stages.folding.demos import (
    FPS, ROBOT_TYPE, VIDEO_KEY, DemoConfig, DemoRequest, dataset_features, garment_folders, generate_demonstrations,
)  # fmt: skip
from stages.folding.observation import ENVIRONMENT_STATE_KEY, environment_state_names
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest
from stages.garments.mesh import MeshConfig
from stages.robot import BimanualIK
from stages.simulation.action import AXIS_NAMES, parse_action
from stages.simulation.env import ResetOptions
from stages.texturing.generate import textured_garments
from storage import ArtifactStore, lineage

SMALL = DemoConfig(width_px=64, height_px=48, reset=ResetOptions(perfect=True))  # flat starts: success by construction


@pytest.fixture(scope="module")
def store_and_garments(tmp_path_factory):
    store = ArtifactStore(tmp_path_factory.mktemp("store"))
    meshes = MeshSetRequest(DEFAULT_TEMPLATES_DIR / "vest.yaml", count=1, config=MeshConfig(edge_length_m=0.045))
    return store, garment_folders(store, textured_garments(store, meshes).garments.rows)


def test_episodes_dataset_manifest_and_resume(store_and_garments, tmp_path):
    store, garments = store_and_garments
    root = tmp_path / "dataset"
    summary = generate_demonstrations(root, DemoRequest(garments, 2, SMALL, seed=1), store)
    assert summary.attempted == summary.kept == 2
    assert validate_dataset(root) == []
    rows = store.manifest("demonstrations").read().to_pylist()
    rejected = store.manifest("failures").read({"stage": "folding.demonstrations"}).to_pylist()
    assert len(rows) == 2 and rejected == []
    frame, videos = load_episode(root, rows[0]["episode_index"])
    assert len(videos["observation.images.head"]) == len(frame) == rows[0]["length"]
    assert videos["observation.images.head"].shape[1:] == (48, 64, 3)
    assert set(frame["stage"]) == {1} and (frame["weight"] == 1).all() and (frame["mode"] == "perfect").all()
    # info.json names every number of the state, the action and the garment's keypoints (the vest's channels)
    features = json.loads((root / "meta/info.json").read_text())["features"]
    assert features["observation.state"]["names"] == features["action"]["names"] == list(AXIS_NAMES)
    names = environment_state_names("vest")
    assert features[ENVIRONMENT_STATE_KEY] == {"dtype": "float32", "shape": [len(names)], "names": names}
    keypoints = np.stack(frame[ENVIRONMENT_STATE_KEY])
    assert keypoints.shape == (len(frame), 30) and np.isfinite(keypoints).all()
    waist, shoulder = (keypoints[:, [names.index(f"{k}_left.x"), names.index(f"{k}_left.y")]]
                       for k in ("waist", "shoulder"))  # fmt: skip
    gap_m = np.linalg.norm(waist - shoulder, axis=1)
    assert gap_m[0] > 0.2 and gap_m[-1] < 0.05  # it follows the fold: bottom up, the waist laid onto the shoulders
    assert [n["kind"] for n in lineage(store, rows[0]["id"]).ancestors][:1] == ["garment"]
    # joint angles put the robot's tips where the recorded state says
    ik = BimanualIK()
    for t in (0, len(frame) // 2, len(frame) - 1):
        joints, state = np.asarray(frame["joint_angles"][t]), parse_action(frame["observation.state"][t])
        tips = ik.robot.fk(joints)
        np.testing.assert_allclose(tips["left"].position_m, state["left"][0], atol=1e-3)
        np.testing.assert_allclose(tips["right"].position_m, state["right"][0], atol=1e-3)
    # a re-run attempts nothing it already recorded; more episodes continue the dataset
    again = generate_demonstrations(root, DemoRequest(garments, 2, SMALL, seed=1), store)
    assert again.attempted == 0
    more = generate_demonstrations(root, DemoRequest(garments, 3, SMALL, seed=1), store)
    assert more.attempted == 1 and validate_dataset(root) == []


def test_spawned_workers_write_the_same_kind_of_dataset(store_and_garments, tmp_path):
    store, garments = store_and_garments
    root = tmp_path / "parallel"
    summary = generate_demonstrations(root, DemoRequest(garments, 2, SMALL, seed=5, workers=2))
    assert summary.attempted == summary.kept == 2 and validate_dataset(root) == []


def test_keep_stops_at_that_many_episodes_and_a_larger_keep_continues(store_and_garments, tmp_path):
    """Equal-sized datasets across modes: attempts after the ``keep``-th success are not run (nor recorded)."""
    store, garments = store_and_garments
    root = tmp_path / "kept"
    first = generate_demonstrations(root, DemoRequest(garments, 6, SMALL, seed=2, workers=2, keep=1), store)
    assert first.kept == 1 and first.attempted < 6
    assert len(store.manifest("demonstrations").read({"dataset_root": str(root.resolve())})) == 1
    assert generate_demonstrations(root, DemoRequest(garments, 6, SMALL, seed=2, keep=1), store).attempted == 0
    more = generate_demonstrations(root, DemoRequest(garments, 6, SMALL, seed=2, keep=2), store)
    assert more.kept == 1 and validate_dataset(root) == []
    with pytest.raises(ValueError, match="keep"):
        DemoRequest(garments, 1, keep=0)


def test_a_dataset_of_an_older_foldnet_is_refused_with_a_clear_error(store_and_garments, tmp_path):
    """A demos-3 dataset (no environment state) is not appended to: the error names its info.json and the feature."""
    store, garments = store_and_garments
    root = tmp_path / "old"
    older = {k: ft for k, ft in dataset_features(64, 48, "vest").items() if k != ENVIRONMENT_STATE_KEY}
    with LeRobotWriter(root, FPS, older, ROBOT_TYPE) as writer:
        columns = {k: "x" if ft["dtype"] == "string" else np.zeros((2, *ft["shape"]), ft["dtype"])
                   for k, ft in older.items() if k != VIDEO_KEY}  # fmt: skip
        writer.add_episode(columns, {VIDEO_KEY: synthetic_frames(2, 48, 64)}, "fold the vest")
    match = rf"{root / 'meta/info.json'}: feature '{ENVIRONMENT_STATE_KEY}' missing.*demos-3 and before"
    with pytest.raises(DatasetError, match=match):
        generate_demonstrations(root, DemoRequest(garments, 1, SMALL, seed=1), store)
    assert validate_dataset(root) == []  # it still reads as the dataset it is


def test_demo_config_is_validated():
    with pytest.raises(ValueError, match="even sides"):
        DemoConfig(width_px=63)
