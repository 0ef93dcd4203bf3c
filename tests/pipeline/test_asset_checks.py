"""Every asset check can fail: each fed what a broken stage would leave behind, and what a sound one leaves."""

import json

import dagster as dg
import pyarrow as pa
import pyarrow.parquet as pq
from PIL import Image

from pipeline.defs.checks import (
    coco_check,
    dataset_check,
    evaluation_interval_check,
    success_rate_check,
    texture_scores_check,
    visibility_check,
)
from stages.learning.evaluate import wilson_interval


def _candidates(scores, chosen=0):
    return {"id": "candidates-x", "scores": scores, "chosen_index": chosen}


def test_texture_scores_must_be_present_in_range_and_chosen_among():
    assert texture_scores_check([_candidates([10.0, 99.5], 1)]).passed
    for bad in (_candidates([]), _candidates([50.0, 120.0]), _candidates([50.0, None]), _candidates([5.0], 3)):
        result = texture_scores_check([_candidates([1.0]), bad])
        assert not result.passed and len(result.metadata["problems"].value) == 1


def test_a_low_demonstration_success_rate_warns():
    assert success_rate_check(5, 10).passed
    low = success_rate_check(1, 10)
    assert not low.passed and low.severity == dg.AssetCheckSeverity.WARN and low.metadata["rate"].value == 0.1
    assert not success_rate_check(0, 0).passed  # nothing attempted is nothing to train on


def test_a_missing_dataset_fails_its_check(tmp_path):
    result = dataset_check(tmp_path / "nowhere")
    assert not result.passed and "no dataset" in result.metadata["problems"].value[0]


def _rollouts(tmp_path, outcomes):
    path = tmp_path / "rollouts.parquet"
    pq.write_table(pa.table({"success": outcomes}), path)
    successes = sum(outcomes)
    lo, hi = wilson_interval(successes, len(outcomes))
    row = {"rollouts": len(outcomes), "successes": successes, "success_rate": successes / len(outcomes),
           "success_low_95": lo, "success_high_95": hi}  # fmt: skip
    return path, row


def test_the_evaluation_interval_must_be_that_of_the_rollouts_on_file(tmp_path):
    path, row = _rollouts(tmp_path, [True, False, True, False])
    assert evaluation_interval_check(row, path).passed
    assert not evaluation_interval_check(row | {"successes": 3, "success_rate": 0.75}, path).passed
    assert not evaluation_interval_check(row | {"success_high_95": 1.0}, path).passed
    assert not evaluation_interval_check(row | {"rollouts": 5}, path).passed
    assert not evaluation_interval_check(row, tmp_path / "gone.parquet").passed


def _coco(tmp_path, flags_per_image, names=("left_shoulder", "right_shoulder")):
    images, annotations = [], []
    for i, flags in enumerate(flags_per_image):
        Image.new("RGB", (8, 8)).save(tmp_path / f"{i}.jpg")
        images.append({"id": i, "file_name": f"{i}.jpg", "width": 8, "height": 8})
        keypoints = [v for f in flags for v in (1.0, 2.0, f)]
        annotations.append({"id": i, "image_id": i, "category_id": 1, "keypoints": keypoints,
                            "num_keypoints": flags.count(2), "bbox": [0, 0, 8, 8], "area": 64.0, "iscrowd": 0})
    path = tmp_path / "annotations.json"
    path.write_text(json.dumps({"images": images, "annotations": annotations,
                                "categories": [{"id": 1, "name": "vest", "keypoints": list(names), "skeleton": []}]}))
    return path


def test_the_coco_file_must_load_and_name_existing_images(tmp_path):
    path = _coco(tmp_path, [[2, 2], [2, 1]])
    assert coco_check(path).passed
    (tmp_path / "1.jpg").unlink()
    missing = coco_check(path)
    assert not missing.passed and "1.jpg is missing" in missing.metadata["problems"].value[0]
    path.write_text(path.read_text()[:-10])
    assert not coco_check(path).passed


def test_visibility_counts_fail_on_a_channel_never_seen(tmp_path):
    seen = visibility_check(_coco(tmp_path, [[2, 2], [2, 1], [0, 2]]))
    assert seen.passed and seen.metadata["per_channel"].value["right_shoulder"] == {
        "visible": 2, "hidden": 1, "unlabelled": 0}
    never = visibility_check(_coco(tmp_path, [[2, 1], [2, 0]]))
    assert not never.passed and never.metadata["problems"].value == ["right_shoulder is never visible"]
    mostly_hidden = visibility_check(_coco(tmp_path, [[2, 1]] + [[1, 1]] * 4 + [[1, 2]]))
    assert not mostly_hidden.passed and "labels visible" in mostly_hidden.metadata["problems"].value[-1]
