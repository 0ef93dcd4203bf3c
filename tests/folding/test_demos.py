"""Demonstration generation: episodes -> a valid LeRobot dataset, manifest rows, joint angles, resumption."""

import numpy as np
import pytest

from stages.datasets import load_episode, validate_dataset
from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest
from stages.garments.mesh import MeshConfig
from stages.robot import BimanualIK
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
    assert [n["kind"] for n in lineage(store, rows[0]["id"]).ancestors][:1] == ["garment"]
    # joint angles put the robot's tips where the recorded state says
    ik = BimanualIK()
    for t in (0, len(frame) // 2, len(frame) - 1):
        joints, state = np.asarray(frame["joint_angles"][t]), np.asarray(frame["observation.state"][t])
        tips = ik.robot.fk(joints)
        np.testing.assert_allclose(tips["left"].position_m, state[0:3], atol=1e-3)
        np.testing.assert_allclose(tips["right"].position_m, state[4:7], atol=1e-3)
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


def test_demo_config_is_validated():
    with pytest.raises(ValueError, match="even sides"):
        DemoConfig(width_px=63)
