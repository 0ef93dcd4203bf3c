"""The nightly KG-DAgger schedule over the real definitions: night k+1 rolls out round k's policy; a round whose
training failed (it left no policy) is not built upon; the schedule is off unless switched on."""

import datetime as dt

import dagster as dg

from pipeline.definitions import build_definitions
from pipeline.defs.dagger import nightly_dagger_round
from storage import ArtifactStore, canonical_json


def _policy_row(pid: str, params: dict) -> dict:
    return {
        "id": pid, "kind": "policy", "stage": "learning.policies", "partition": "vest", "parent_ids": [],
        "params_json": canonical_json(params), "seed": 0, "code_version": "policy-1", "content_hash": "x",
        "path": f"/nowhere/{pid}", "size_bytes": 1, "run_id": None, "template_name": "vest", "category": "vest",
        "observation": "keypoints", "preset": "tiny", "steps": 1, "final_loss": 0.1, "episodes": 1, "frames": 1,
        "dataset_roots": [], "train_seconds": 1.0,
    }  # fmt: skip


def _requests(defs, night_after: str) -> list:
    schedule = defs.get_schedule_def("nightly_dagger_round")
    when = dt.datetime.fromisoformat(f"{night_after}T02:00:00+00:00")
    with dg.instance_for_test() as instance:
        instance.add_dynamic_partitions("template", ["vest"])
        with dg.build_schedule_context(instance, scheduled_execution_time=when, resources=defs.resources,
                                       repository_def=defs.get_repository_def()) as context:  # fmt: skip
            return schedule.evaluate_tick(context).run_requests


def test_each_night_rolls_out_the_newest_finished_rounds_policy(tmp_path):
    defs = build_definitions(str(tmp_path / "data"))
    store = ArtifactStore(tmp_path / "data")
    policies = store.manifest("policies")
    policies.append([_policy_row("policy-m0", {"preset": "tiny"})])
    first = _requests(defs, "2026-12-05")
    assert [r.partition_key for r in first] == [dg.MultiPartitionKey({"template": "vest", "night": "2026-12-04"})]
    assert first[0].tags["foldnet/rolls_out"] == "policy-m0"
    # round 1 (night 12-04) trained M_1: night 12-05 rolls M_1 out
    policies.append([_policy_row("policy-m1", {"dagger_round": 1, "night": "2026-12-04", "rolled_out": "policy-m0"})])
    second = _requests(defs, "2026-12-06")
    assert second[0].partition_key.keys_by_dimension["night"] == "2026-12-05"
    assert second[0].tags["foldnet/rolls_out"] == "policy-m1"
    # night 12-05's training failed: no policy row; night 12-06 builds on M_1 still, not on the failed round
    third = _requests(defs, "2026-12-07")
    assert third[0].tags["foldnet/rolls_out"] == "policy-m1"
    # a round's own night never rolls out its own policy (a re-run of night 12-04 takes M_0 again)
    assert _requests(defs, "2026-12-05")[0].tags["foldnet/rolls_out"] == "policy-m0"


def test_the_schedule_is_off_by_default_and_runs_the_round_then_its_evaluation():
    assert nightly_dagger_round.default_status == dg.DefaultScheduleStatus.STOPPED
    job = build_definitions().get_repository_def().get_job("nightly_dagger_round")
    keys = {k.to_user_string() for k in job.asset_layer.selected_asset_keys}
    assert keys == {"dagger_rounds", "dagger_evaluations"}
    graph = build_definitions().resolve_asset_graph()
    parents = {name: {k.to_user_string() for k in graph.get(dg.AssetKey(name)).parent_keys}
               for name in ("dagger_rounds", "dagger_evaluations")}  # fmt: skip
    assert parents == {"dagger_rounds": {"dagger_rounds", "policies"}, "dagger_evaluations": {"dagger_rounds"}}
