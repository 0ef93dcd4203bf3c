"""The learning half end to end, through the pipeline's assets: demonstrations -> a tiny policy -> its closed-loop
evaluation on held-out garments, with manifests whose lineage reaches back to the template."""

import json
import shutil
from pathlib import Path

import dagster as dg
import pyarrow.parquet as pq
import pytest

from pipeline.definitions import build_definitions
from pipeline.defs.checks import (
    DATASET_VALID,
    DEMO_SUCCESS_RATE,
    MESHES_VALID,
    POLICY_LOADS,
    SUCCESS_INTERVAL,
    TEXTURE_SCORES,
    dataset_check,
    evaluation_interval_check,
    policy_checkpoint_check,
)
from pipeline.defs.demonstrations import demonstrations
from pipeline.defs.garments import garment_meshes, garment_templates
from pipeline.defs.learning import policies, policy_evaluations
from pipeline.defs.templates_sync import sync_templates
from pipeline.defs.texturing import garments, texture_candidates
from stages.learning.checkpoint import load_policy, training_garments
from storage import ArtifactStore, lineage

ASSETS = [garment_templates, garment_meshes, texture_candidates, garments, demonstrations, policies, policy_evaluations]
COARSE_M = 0.045  # ~400 vertices for a vest: the same code paths, seconds per episode


def _materialize(instance, resources, selection, partition, ops):
    result = dg.materialize(ASSETS, selection=selection, partition_key=partition, instance=instance,
                            resources=resources, run_config={"ops": ops})  # fmt: skip
    assert result.success
    return result


def _checks(*results) -> dict:
    return {(c.asset_key.path[-1], c.check_name): c.passed for r in results for c in r.get_asset_check_evaluations()}


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_demonstrations_train_a_policy_that_is_evaluated_on_held_out_garments(tmp_path):
    root = str(tmp_path / "data")
    defs = build_definitions(root)
    resources = defs.resources
    with dg.instance_for_test() as instance:
        sync_templates(instance, {"vest": resources["templates"].files()["vest"]})
        made = _materialize(instance, resources, [garment_meshes, texture_candidates, garments], "vest",
                            {"garment_meshes": {"config": {"count": 2, "edge_length_m": COARSE_M, "previews": False}}})
        demo_key = dg.MultiPartitionKey({"template": "vest", "mode": "perfect"})
        demos = _materialize(instance, resources, [demonstrations], demo_key,
                             {"demonstrations": {"config": {"episodes": 3, "width_px": 64, "height_px": 48}}})
        learnt = _materialize(instance, resources, [policies, policy_evaluations], "vest", {
            "policies": {"config": {"preset": "tiny", "steps": 6}},
            "policy_evaluations": {"config": {"rollouts": 2, "garments": 1, "workers": 1, "videos": 1,
                                              "max_steps": 12, "edge_length_m": COARSE_M}},
        })  # fmt: skip
    checks = _checks(made, demos, learnt)
    assert set(checks) == {
        ("garment_meshes", MESHES_VALID), ("texture_candidates", TEXTURE_SCORES), ("demonstrations", DATASET_VALID),
        ("demonstrations", DEMO_SUCCESS_RATE), ("policies", POLICY_LOADS), ("policy_evaluations", SUCCESS_INTERVAL),
    }  # fmt: skip
    assert all(passed for key, passed in checks.items() if key != ("demonstrations", DEMO_SUCCESS_RATE)), checks
    store = ArtifactStore(root)
    policy = store.manifest("policies").read().to_pylist()
    evaluation = store.manifest("policy_evaluations").read().to_pylist()
    assert len(policy) == 1 and len(evaluation) == 1
    policy, evaluation = policy[0], evaluation[0]
    assert policy["steps"] == 6 and policy["observation"] == "keypoints" and policy["episodes"] >= 1
    assert load_policy(policy["path"]).config.horizon == 16
    # evaluated on garments the policy never saw
    held_out = set(evaluation["parent_ids"][1:])
    assert evaluation["parent_ids"][0] == policy["id"] and held_out and not held_out & training_garments(policy["path"])
    rows = pq.read_table(Path(evaluation["path"]) / "rollouts.parquet").to_pylist()
    assert len(rows) == evaluation["rollouts"] == 2
    assert all(r["ended"] in ("stalled", "max_steps", "diverged") and r["steps"] <= 12 for r in rows)
    assert 0 <= evaluation["success_low_95"] <= evaluation["success_rate"] <= evaluation["success_high_95"] <= 1
    assert (Path(evaluation["path"]) / rows[0]["video_path"]).is_file() and rows[1]["video_path"] is None
    summary = json.loads((Path(evaluation["path"]) / "summary.json").read_text())
    assert summary["rollouts"] == 2 and (Path(evaluation["path"]) / "summary.png").is_file()
    # lineage: evaluation -> policy -> episodes -> garments -> ... -> template
    kinds = {n["kind"] for n in lineage(store, evaluation["id"]).ancestors}
    assert {"policy", "episode", "garment", "mesh", "template"} <= kinds, kinds
    # the checks fail on what a broken stage or a deleted file leaves: a tampered row, a dataset gone
    assert not evaluation_interval_check(evaluation | {"successes": 3},
                                         Path(evaluation["path"]) / "rollouts.parquet").passed  # fmt: skip
    (dataset,) = policy["dataset_roots"]
    shutil.rmtree(Path(dataset) / "data")
    assert not dataset_check(Path(dataset)).passed
    shutil.rmtree(dataset)
    broken = policy_checkpoint_check(Path(policy["path"]))
    assert not broken.passed and broken.metadata["problems"].value == [f"training dataset {dataset} is missing"]
    (Path(policy["path"]) / "model.safetensors").write_bytes(b"not weights")
    assert "does not load" in policy_checkpoint_check(Path(policy["path"])).metadata["problems"].value[0]
