"""From textured garments to a scored detector through the command line: `foldnet keypoints dataset` (a few
small images), `view`, `train --preset tiny` (the loss falls), `evaluate` (table, JSON, overlays)."""

import json

import numpy as np

from foldnet.cli import main
from stages.keypoints.coco import VISIBLE, read_coco


def test_dataset_train_evaluate(tmp_path, capsys):
    data, store = tmp_path / "data", tmp_path / "store"
    assert main(["keypoints", "dataset", "--data", str(store), "--template", "vest", "--count", "10",
                 "--garments", "2", "--size", "240x160", "--edge-length", "0.04", "--out", str(data)]) == 0
    labels = read_coco(data / "annotations.json")
    assert len(labels) == 10 and all((data / lb.file_name).is_file() for lb in labels)
    assert all(lb.width_px == 240 and lb.height_px == 160 for lb in labels)
    flags = np.concatenate([lb.flags for lb in labels])
    assert (flags == VISIBLE).mean() > 0.3  # most of a garment lying on the table shows
    visible = np.concatenate([lb.points[lb.flags == VISIBLE] for lb in labels])
    assert (visible >= 0).all() and (visible[:, 0] < 240).all() and (visible[:, 1] < 160).all()
    assert main(["keypoints", "view", str(data), "--out", str(tmp_path / "labels.png"), "--samples", "4"]) == 0
    assert (tmp_path / "labels.png").stat().st_size > 1000

    model = tmp_path / "model"
    assert main(["keypoints", "train", "--data", str(data), "--preset", "tiny", "--out", str(model)]) == 0
    record = json.loads((model / "config.json").read_text())
    assert record["category"] == "vest" and record["step"] == 30 and (model / "loss_curve.png").is_file()
    state = __import__("torch").load(model / "training_state.pt", weights_only=False)
    assert np.mean(state["losses"][-5:]) < np.mean(state["losses"][:5])  # it learns something

    out = tmp_path / "eval"
    assert main(["keypoints", "evaluate", "--model", str(model), "--coco", str(data / "annotations.json"),
                 "--out", str(out), "--overlays", "4"]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["images"] == 10 and 0.0 <= metrics["map_4_8"] <= 1.0
    assert len(metrics["per_channel"]) == 10  # a vest's channels
    assert len(json.loads((out / "images.json").read_text())) == 10
    assert (out / "overlays.png").is_file() and "| vest | 10 |" in (out / "table.md").read_text()
    assert "mAP_4,8" in capsys.readouterr().out


def test_the_keypoint_experiment_compares_both_arms_on_held_out_garments_and_resumes(tmp_path, capsys):
    data, out = tmp_path / "data", tmp_path / "results"
    command = ["experiment", "keypoints", "--data", str(data), "--out", str(out), "--templates", "vest",
               "--train-images", "24", "--test-images", "24", "--garments", "2", "--test-garments", "1",
               "--preset", "tiny", "--train-seeds", "0", "1", "--workers", "1", "--edge-length", "0.045"]  # fmt: skip
    assert main(command) == 0
    result = json.loads((out / "results.json").read_text())
    cells = [(r["arm"], r["test_judge"], r["train_seed"]) for r in result["rows"]]
    assert sorted(cells) == [(arm, judge, seed) for arm in ("Ours", "w/o filter") for judge in ("heuristic", "none")
                             for seed in (0, 1)]  # fmt: skip
    by_seed = {r["train_seed"]: r["map_4_8"] for r in result["rows"] if r["arm"] == "Ours" and r["test_judge"] == "none"}
    ours = f"{100 * (by_seed[0] + by_seed[1]) / 2:.1f} ({100 * by_seed[0]:.1f}, {100 * by_seed[1]:.1f})"
    assert all(r["images"] == 24 and r["train_images"] == 24 and r["training"]["steps"] == 30 for r in result["rows"])
    work = data / "experiments" / "keypoints" / "vest"
    trained = set(json.loads((work / "train-heuristic" / "dataset.json").read_text())["garment_ids"])
    held_out = set(json.loads((work / "test-heuristic" / "dataset.json").read_text())["garment_ids"])
    assert len(trained) == 2 and len(held_out) == 1 and not trained & held_out
    assert f"| vest | w/o filter | 24 | {ours} |" in (out / "results.md").read_text()  # the seeds' mean, then each
    assert (out / "comparison.png").is_file()
    assert all(0 < r["train_texture_spread"] < 100 for r in result["rows"])
    assert (out / "overlays-vest-heuristic.jpg").is_file() and (out / "overlays-vest-none.jpg").is_file()
    # a re-run finds every dataset, detector and evaluation made
    stamps = {p: p.stat().st_mtime_ns for p in (data / "experiments").rglob("*.json")}
    assert main(command) == 0
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    assert "mAP_4,8 Ours" in capsys.readouterr().out


def test_mirror_swaps_counts_detections_that_took_one_side_for_the_other(tmp_path):
    from foldnet.keypoint_experiment import mirror_swaps

    names = ["waist_left", "waist_right", "crotch"]
    rows = [  # waist_left found at waist_right's label: a swap; crotch has no other side
        {"labels": [[10, 10], [100, 10], [50, 50]], "flags": [2, 2, 2], "predicted": [[101, 11], [100, 10], [0, 0]]},
        # waist_left far from both labels: wrong, not a swap; waist_right missed: not counted
        {"labels": [[10, 10], [100, 10], [50, 50]], "flags": [2, 2, 2], "predicted": [[60, 90], None, [50, 50]]},
        # waist_right found where the hidden waist_left lies: a swap too (the label's flag 1 is a position)
        {"labels": [[10, 10], [100, 10], [50, 50]], "flags": [1, 2, 0], "predicted": [[10, 10], [12, 9], None]},
    ]  # fmt: skip
    (tmp_path / "images.json").write_text(json.dumps(rows))
    assert mirror_swaps(tmp_path / "images.json", names) == 2 / 3
    assert mirror_swaps(tmp_path / "images.json", names, radius_px=1.0) == 0.0  # (101, 11) is 1.4 px off
