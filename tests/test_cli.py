"""The command line, and one end-to-end `foldnet demo` through every stage built so far."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet  # noqa: F401  (fail early if the manifest reader is missing)
import pytest

from foldnet.cli import main
from storage import ArtifactStore, lineage
from tests.conftest import TEMPLATE_NAMES

REPO = Path(__file__).resolve().parent.parent


def test_meshes_command_writes_one_folder_per_garment(tmp_path, capsys):
    assert main(["meshes", "--template", "vest", "--count", "2", "--seed", "3", "--out", str(tmp_path)]) == 0
    folders = sorted(tmp_path.iterdir())
    assert [f.name for f in folders] == ["vest_0000", "vest_0001"]
    for folder in folders:
        assert {p.name for p in folder.iterdir()} == {"mesh.obj", "sim.obj", "mesh.npz", "garment.json", "preview.png"}
        assert json.loads((folder / "garment.json").read_text())["metrics"]["valid"] is True
    assert "2 garments of vest" in capsys.readouterr().out


def test_meshes_command_names_a_bad_template(tmp_path):
    bad = tmp_path / "vest.yaml"
    bad.write_text((REPO / "stages/garments/templates/vest.yaml").read_text().replace("from: neck_left", "from: nek"))
    with pytest.raises(SystemExit, match=r"vest\.yaml: edges\.0\.from: unknown keypoint 'nek'"):
        main(["meshes", "--template", str(bad), "--out", str(tmp_path / "out")])
    with pytest.raises(SystemExit, match="no template 'sock'"):
        main(["meshes", "--template", "sock", "--out", str(tmp_path / "out")])


def test_demo_end_to_end_then_lineage(tmp_path):
    data = tmp_path / "data"
    env = {k: v for k, v in os.environ.items() if k != "DAGSTER_HOME"}
    done = subprocess.run(
        [sys.executable, "-m", "foldnet.cli", "demo", "--data", str(data), "--count", "2", "--demos", "1",
         "--rollouts", "1", "--edge-length", "0.045", "--keypoint-images", "6"],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    for name in ("hoodie", "trousers", "tshirt_long", "tshirt_short", "vest"):
        assert f"{name}" in done.stdout and (data / "previews/garment_meshes" / f"{name}.png").exists()
    assert (data / "dagster" / "dagster.yaml").exists() and str(data / "dagster") in done.stdout

    store = ArtifactStore(data)
    # the held-out garments the tiny policies were evaluated on are made by the evaluation: one per trained template
    evaluations = store.manifest("policy_evaluations").read().to_pylist()
    held_out = {g for e in evaluations for g in e["parent_ids"][1:]}
    # and the keypoint evaluations' (8 images of 2 held-out garments per template)
    held_out |= {g for r in store.manifest("keypoint_images").read().to_pylist() if r["images"] == 8
                 for g in r["parent_ids"]}  # fmt: skip
    meshes = store.manifest("meshes").read().to_pylist()
    assert len(meshes) == 10 + len(held_out) and all(r["valid"] and r["run_id"] for r in meshes)
    garments = store.manifest("garments").read().to_pylist()
    assert held_out <= {g["id"] for g in garments} and len(garments) == len(meshes)
    assert {g["mesh_id"] for g in garments} == {m["id"] for m in meshes}
    garments = [g for g in garments if g["id"] not in held_out]
    assert all((data / "previews" / asset / "vest.png").exists() for asset in ("texture_candidates", "garments"))
    out = subprocess.run(
        [sys.executable, "-m", "foldnet.cli", "lineage", garments[0]["id"], "--data", str(data)],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert out.returncode == 0
    assert all(ancestor in out.stdout for ancestor in (garments[0]["candidates_id"], garments[0]["mesh_id"]))
    assert meshes[0]["parent_ids"][0] in out.stdout  # the template snapshot

    # demonstrations: a LeRobot dataset per template, each kept episode a manifest row under its garment
    from stages.datasets import validate_dataset

    episodes = store.manifest("demonstrations").read().to_pylist()
    assert {e["template_name"] for e in episodes} <= {"hoodie", "trousers", "tshirt_long", "tshirt_short", "vest"}
    assert len(episodes) >= 3 and {e["garment_id"] for e in episodes} <= {g["id"] for g in garments}
    for root in {e["dataset_root"] for e in episodes}:
        assert validate_dataset(Path(root)) == []

    # where episodes were kept, a tiny policy and its evaluation, reaching back to the template
    trained = {e["template_name"] for e in episodes if e["mode"] == "perfect"}
    policies = store.manifest("policies").read().to_pylist()
    assert {p["template_name"] for p in policies} == {e["template_name"] for e in evaluations} == trained
    assert all(e["rollouts"] == 1 and e["policy_id"] in {p["id"] for p in policies} for e in evaluations)
    kinds = {n["kind"] for n in lineage(store, evaluations[0]["id"]).ancestors}
    assert {"policy", "episode", "garment", "template"} <= kinds

    # the runs are in the persistent instance the UI will read
    from dagster import DagsterInstance

    instance = DagsterInstance.from_config(str(data / "dagster"))
    # per template: meshes -> garments, demonstrations, keypoints, and where an episode was kept policy + evaluation
    # and a DAgger round + its evaluation
    assert len(instance.get_runs()) == 15 + 2 * len(trained)
    # the summary table: a row per template, a DAgger round's count only where a policy was trained
    table = done.stdout[done.stdout.index("Summary"):].splitlines()
    rows = {line.split()[0]: line.split() for line in table if line.strip().split(" ")[0] in TEMPLATE_NAMES}
    assert set(rows) == set(TEMPLATE_NAMES) and all(r[1] == "2/2" and r[-2] == "6" for r in rows.values())
    assert {t for t, r in rows.items() if r[5] != "-"} == trained
    # the demo's counts are the project's settings now: a run the UI or a sensor starts makes as many
    from pipeline.settings import load_settings

    assert load_settings(data / "settings.yaml").for_template("vest").garments == 2
    images = store.manifest("keypoint_images").read().to_pylist()
    assert sorted(r["template_name"] for r in images if r["images"] == 6) == TEMPLATE_NAMES
    from dagster import AssetKey

    rounds = instance.fetch_materializations(AssetKey("dagger_rounds"), limit=100).records
    assert {r.partition_key.split("|")[1] for r in rounds} == trained  # keys read night|template


def test_settings_command_shows_sets_and_refuses_a_bad_value(tmp_path, capsys):
    data = ["--data", str(tmp_path)]
    assert main(["settings", *data]) == 0 and "not written yet" in capsys.readouterr().out
    assert main(["settings", "set", "garments=8", "judge=none", "--template", "vest", *data]) == 0
    assert "judge: none" in capsys.readouterr().out
    from pipeline.settings import load_settings

    chosen = load_settings(tmp_path / "settings.yaml")
    assert (chosen.for_template("vest").garments, chosen.for_template("hoodie").garments) == (8, 100)
    with pytest.raises(SystemExit, match="settings.yaml: invalid settings"):
        main(["settings", "set", "demonstrations=-2", *data])
    with pytest.raises(SystemExit, match="KEY=VALUE"):
        main(["settings", "set", "garments", *data])


def test_sim_command_writes_frames_and_pictures(tmp_path):
    import numpy as np

    garments = tmp_path / "garments"
    assert main(["meshes", "--template", "vest", "--count", "1", "--out", str(garments), "--edge-length", "0.05"]) == 0
    out = tmp_path / "sim"
    argv = ["sim", "--garment", str(garments / "vest_0000"), "--motion", "drop", "--steps", "5", "--out", str(out)]
    assert main(argv) == 0
    frames = np.load(out / "frames.npz")
    assert frames["positions"].shape[0] == 6 and np.isfinite(frames["positions"]).all()
    assert json.loads((out / "info.json").read_text())["motion"] == "drop"
    assert (out / "strip.png").read_bytes().startswith(b"\x89PNG")
    from stages.datasets import probe_video

    assert probe_video(out / "video.mp4").frames == frames["positions"].shape[0]


def test_garments_command_without_dagster(tmp_path, capsys):
    out = tmp_path / "store"
    argv = ["garments", "--template", "tshirt_short", "--count", "2", "--candidates", "2", "--out", str(out)]
    assert main(argv) == 0
    store = ArtifactStore(out)
    rows = store.manifest("garments").read().to_pylist()
    assert len(rows) == 2 and all(len(r["scores"]) == 2 for r in rows)
    assert (out / "previews" / "garments.png").exists() and (out / "previews" / "candidates.png").exists()
    assert "2 textured garments of tshirt_short" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="unknown judge 'gpt'"):
        main(argv + ["--judge", "gpt"])
    with pytest.raises(SystemExit, match="--painter-options: not JSON"):
        main(argv + ["--painter-options", "{"])


def test_flag_defaults_are_the_configs():
    from foldnet.cli import build_parser
    from stages.folding.demos import DemoConfig
    from stages.garments.mesh import MeshConfig
    from stages.texturing.combine import Providers, TexturingConfig
    from stages.texturing.providers import build_providers

    parser = build_parser()
    meshes = parser.parse_args(["meshes", "--template", "vest", "--out", "x"])
    demos = parser.parse_args(["demos", "--template", "vest", "--out", "x"])
    garments = parser.parse_args(["garments", "--template", "vest", "--out", "x"])
    assert meshes.edge_length == demos.edge_length == MeshConfig().edge_length_m
    assert demos.size == f"{DemoConfig().width_px}x{DemoConfig().height_px}"
    assert garments.candidates == TexturingConfig().candidates
    assert build_providers(garments.describer, garments.painter, garments.judge).names() == Providers().names()


def test_train_then_evaluate_commands_check_what_the_policy_observes(tmp_path, capsys):
    from stages.learning.synthetic import write_synthetic_dataset

    dataset = write_synthetic_dataset(tmp_path / "synthetic", episodes=2, length=10, keypoints=4)
    policy = tmp_path / "policy"
    assert main(["train", "--data", str(dataset), "--preset", "tiny", "--steps", "3", "--out", str(policy)]) == 0
    assert "3 steps on 2 episodes" in capsys.readouterr().out and (policy / "model.safetensors").is_file()
    with pytest.raises(SystemExit, match="--resume"):
        main(["train", "--data", str(dataset), "--preset", "tiny", "--out", str(policy)])
    with pytest.raises(SystemExit, match="'observation.images.head' missing, needed by image mode"):
        main(["train", "--data", str(dataset), "--preset", "tiny", "--out", str(tmp_path / "image"),
              "--observation", "image"])  # fmt: skip
    with pytest.raises(SystemExit, match="observes 4 keypoints .* vests with other keypoints"):
        main(["evaluate", "--policy", str(policy), "--template", "vest", "--count", "1", "--data", str(tmp_path / "d"),
              "--out", str(tmp_path / "eval"), "--edge-length", "0.045"])


def test_the_policy_experiment_writes_its_results(tmp_path, capsys):
    out = tmp_path / "results"
    assert main(["experiment", "policy", "--data", str(tmp_path / "d"), "--out", str(out), "--demos", "3",
                 "--garments", "1", "--preset", "tiny", "--steps", "2", "--rollouts", "1", "--workers", "1",
                 "--videos", "1", "--max-steps", "6", "--edge-length", "0.045"]) == 0  # fmt: skip
    result = json.loads((out / "result.json").read_text())
    assert result["training"]["steps"] == 2 and result["evaluation"]["rollouts"] == 1
    assert result["evaluation"]["rollouts_table"][0]["steps"] <= 6 and "held-out rollouts folded" in capsys.readouterr().out
    assert (out / "loss_curve.png").is_file() and (out / "evaluation_summary.png").is_file()
    assert len(list(out.glob("*_rollout_000.png"))) == 1  # the one recorded rollout's strip, named by its outcome


def test_the_demo_methods_experiment_and_the_dagger_commands(tmp_path, capsys):
    """Three arms at equal trajectories, evaluated on the same held-out starts; then one round and a loop by hand."""
    data, out = tmp_path / "d", tmp_path / "results"
    tiny = ["--preset", "tiny", "--steps", "2", "--workers", "1", "--max-steps", "8"]
    assert main(["experiment", "demo-methods", "--data", str(data), "--out", str(out), "--template", "vest",
                 "--trajectories", "4", "--eval-count", "2", "--garments", "2", "--rounds", "1",
                 "--attempts-per-keep", "1", "--videos", "1", "--edge-length", "0.045", *tiny]) == 0  # fmt: skip
    result = json.loads((out / "results.json").read_text())
    arms = result["arms"]
    assert set(arms) == {"perfect", "noised", "kg_dagger"}
    assert arms["perfect"]["episodes"] == arms["noised"]["episodes"] == 4  # equal trajectories
    assert 2 <= arms["kg_dagger"]["episodes"] <= 4  # the base set plus what its round kept (at most 2)
    assert all(a["rollouts"] == 2 and a["seed"] == 1 for a in arms.values())  # the same held-out starts
    assert (out / "success_rates.png").is_file() and "| kg_dagger |" in (out / "results.md").read_text()
    printed = capsys.readouterr().out
    assert "perfect: 4 trajectories" in printed and "kg_dagger vs noised: " in printed
    for name, pair in result["paired"].items():  # each pair start by start: the arms' own counts add up
        first, second = (arms[a] for a in name.split("_vs_"))
        assert pair["starts"] == 2 and pair["both_folded"] + pair["only_first"] == first["successes"]
        assert pair["both_folded"] + pair["only_second"] == second["successes"]
    assert main(["compare", arms["noised"]["folder"], arms["perfect"]["folder"], "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == result["paired"]["noised_vs_perfect"]
    profiles = result["datasets"]  # what each arm's data teaches, and how its rollouts went
    assert profiles["noised"]["episodes"] == 4 and sum(profiles["noised"]["steps_per_stage"].values()) > 0
    assert profiles["kg_dagger-round1"]["episodes"] == arms["kg_dagger"]["episodes"] - 2
    assert all(sum(a["ended"].values()) == 2 for a in arms.values())  # the evaluation summary: how rollouts ended
    assert all(0 <= a["rollout_profile"]["flipped_folded"][0] <= a["rollout_profile"]["flipped_folded"][1] <= 2
               for a in arms.values())  # fmt: skip
    spent = result["seconds"]
    assert {"scripted_datasets_s", "perfect_noised_m0_train_s", "kg_dagger_rounds_s", "kg_dagger_evaluate_s"} <= set(spent)
    # a re-run finds every piece: the same results, and the ledger's seconds still say what making them took
    assert main(["experiment", "demo-methods", "--data", str(data), "--out", str(out), "--template", "vest",
                 "--trajectories", "4", "--eval-count", "2", "--garments", "2", "--rounds", "1",
                 "--attempts-per-keep", "1", "--videos", "1", "--edge-length", "0.045", *tiny]) == 0  # fmt: skip
    again = json.loads((out / "results.json").read_text())
    assert again["arms"] == arms and again["dagger_rounds"][0]["policy"] == result["dagger_rounds"][0]["policy"]
    assert again["dagger_rounds"][0]["attempted_now"] == 0  # nothing rolled out again
    assert all(spent[k] <= again["seconds"][k] < 1.5 * spent[k] for k in spent if spent[k] > 5)
    work = data / "experiments" / "demo-methods" / "vest-seed0"
    m0 = work / "policies" / "kg_dagger-m0"
    assert result["dagger_rounds"][0]["rolled_out"] == str(m0)
    # a round by hand from M_0, on its training garments
    round_dir = tmp_path / "round"
    assert main(["dagger-round", "--data", str(data), "--policy", str(m0), "--template", "vest", "--count", "1",
                 "--out", str(round_dir), "--max-steps", "6"]) == 0  # fmt: skip
    assert "round 1: " in capsys.readouterr().out
    # the monitor audited on M_0's grasps (its training garments, as the round)
    audit = tmp_path / "audit"
    assert main(["experiment", "monitor-audit", "--data", str(data), "--policy", str(m0), "--template", "vest",
                 "--count", "1", "--seed", "3", "--max-steps", "6", "--workers", "1", "--out", str(audit)]) == 0
    audited = json.loads((audit / "results.json").read_text())
    assert audited["count"] == len(audited["episodes"]) == 1 and (audit / "monitor_audit.png").is_file()
    assert sum(sum(m.values()) for m in audited["matrix"].values()) == audited["grasps"] == len(audited["rows"])
    assert "policy grasps in 1 episodes" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="training garments"):
        main(["dagger-round", "--data", str(tmp_path / "empty"), "--policy", str(m0), "--template", "vest",
              "--out", str(tmp_path / "r2")])  # fmt: skip
    # the whole loop by hand, fine-tuning M_1 from M_0
    base = work / "datasets" / "perfect-base"
    assert main(["dagger", "--data", str(data), "--template", "vest", "--base", str(base), "--rounds", "1", "--keep",
                 "1", "--attempts-per-keep", "1", "--fine-tune", "--out", str(tmp_path / "loop"), *tiny]) == 0
    final = json.loads((tmp_path / "loop" / "policies" / "kg_dagger" / "config.json").read_text())
    assert final["train"]["init_from"] == str(tmp_path / "loop" / "policies" / "kg_dagger-m0")
