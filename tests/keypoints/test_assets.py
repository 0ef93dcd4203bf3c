"""The keypoint assets in one lineage: garments -> keypoint_images -> keypoint_models -> keypoint_evaluations
(held-out garments), with the metrics as metadata and the evaluation's ancestors reaching the template."""

import dagster as dg
import pytest

from pipeline.definitions import build_definitions
from pipeline.defs.checks import COCO_LOADS, KEYPOINT_VISIBILITY
from pipeline.defs.garments import garment_meshes, garment_templates
from pipeline.defs.keypoints import keypoint_evaluations, keypoint_images, keypoint_models
from pipeline.defs.templates_sync import sync_templates
from pipeline.defs.texturing import garments, texture_candidates
from storage import ArtifactStore, lineage

ASSETS = [garment_templates, garment_meshes, texture_candidates, garments, keypoint_images, keypoint_models,
          keypoint_evaluations]  # fmt: skip
COARSE_M = 0.045


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_keypoint_assets_from_garments_to_a_held_out_evaluation(tmp_path):
    root = str(tmp_path / "data")
    resources = build_definitions(root).resources
    ops = {
        "garment_meshes": {"config": {"count": 2, "edge_length_m": COARSE_M, "previews": False}},
        "keypoint_images": {"config": {"images": 6, "width_px": 160, "height_px": 120}},
        "keypoint_models": {"config": {"preset": "tiny", "steps": 4}},
        "keypoint_evaluations": {"config": {"garments": 1, "images": 3, "width_px": 160, "height_px": 120,
                                            "edge_length_m": COARSE_M}},
    }  # fmt: skip
    with dg.instance_for_test() as instance:
        sync_templates(instance, {"vest": resources["templates"].files()["vest"]})
        result = dg.materialize(ASSETS, selection=ASSETS[1:], partition_key="vest", instance=instance,
                                resources=resources, run_config={"ops": ops})  # fmt: skip
        assert result.success
        checks = {c.check_name: c for c in result.get_asset_check_evaluations()
                  if c.asset_key == dg.AssetKey("keypoint_images")}  # fmt: skip
        assert set(checks) == {COCO_LOADS, KEYPOINT_VISIBILITY} and checks[COCO_LOADS].passed
        assert "per_channel" in checks[KEYPOINT_VISIBILITY].metadata
        metadata = result.asset_materializations_for_node("keypoint_evaluations")[0].metadata
        assert 0.0 <= metadata["map_4_8"].value <= 1.0 and "overlays" in metadata
    store = ArtifactStore(root)
    datasets = store.manifest("keypoint_images").read().to_pylist()
    (model,) = store.manifest("keypoint_models").read().to_pylist()
    (evaluation,) = store.manifest("keypoint_evaluations").read().to_pylist()
    assert sorted(d["images"] for d in datasets) == [3, 6] and model["steps"] == 4
    training = next(d for d in datasets if d["images"] == 6)
    held_out = next(d for d in datasets if d["images"] == 3)
    assert model["parent_ids"] == [training["id"]] and not set(training["parent_ids"]) & set(held_out["parent_ids"])
    assert evaluation["images"] == 3 and set(evaluation["parent_ids"]) == {model["id"], held_out["id"]}
    kinds = {n["kind"] for n in lineage(store, evaluation["id"]).ancestors}
    assert {"keypoint_detector", "keypoint_dataset", "garment", "mesh", "template"} <= kinds, kinds
