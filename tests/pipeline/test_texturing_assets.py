"""The texturing assets: meshes -> texture candidates -> garments per template partition, and their automation."""

from pathlib import Path

import dagster as dg
import pytest

from pipeline.definitions import build_definitions
from pipeline.defs.automation import template_file_sensor
from pipeline.defs.garments import garment_meshes, garment_templates
from pipeline.defs.resources import TexturingProvidersResource
from pipeline.defs.templates_sync import sync_templates
from pipeline.defs.texturing import garments, texture_candidates
from pipeline.settings import PartitionSettings, update_settings

ASSETS = [garment_templates, garment_meshes, texture_candidates, garments]
CANDIDATES = dg.AssetKey("texture_candidates")
SMALL = {
    "ops": {
        "garment_meshes": {"config": {"count": 2, "previews": False, "edge_length_m": 0.045}},
        "texture_candidates": {"config": {"candidates": 2, "atlas_px": 128, "view_width_px": 96,
                                          "view_height_px": 72}},
    }
}  # fmt: skip


@pytest.fixture
def setup(tmp_path, templates_dir):
    defs = build_definitions(str(tmp_path / "data"), str(templates_dir))
    with dg.instance_for_test() as instance:
        sync_templates(instance, defs.resources["templates"].files())
        yield defs, instance, templates_dir


def _materialize(defs, instance, key, selection=ASSETS[1:], resources=None):
    ops = {op: config for op, config in SMALL["ops"].items() if op in {a.key.path[-1] for a in selection}}
    return dg.materialize(
        ASSETS, selection=selection, partition_key=key, instance=instance,
        resources=resources or defs.resources, run_config={"ops": ops},
    )  # fmt: skip


def test_one_partition_through_garments(setup):
    defs, instance, _ = setup
    result = _materialize(defs, instance, "vest")
    assert result.success
    cands = result.asset_materializations_for_node("texture_candidates")[0].metadata
    made = result.asset_materializations_for_node("garments")[0].metadata
    assert cands["dagster/row_count"].value == 2 and cands["failed"].value == 0
    assert cands["providers"].value == {"describer": "grammar-1", "painter": "procedural-1", "judge": "heuristic-1"}
    assert 0 <= cands["mean_score"].value <= cands["mean_chosen_score"].value <= 100
    assert made["dagster/row_count"].value == 2 and "data:image/jpeg;base64," in made["preview"].value
    assert result.output_for_node("garments") and len(result.output_for_node("texture_candidates")) == 2
    first = instance.get_latest_materialization_event(dg.AssetKey("garments")).asset_materialization
    assert _materialize(defs, instance, "vest").success  # a re-run finds everything: the same data version
    again = instance.get_latest_materialization_event(dg.AssetKey("garments")).asset_materialization
    assert again.tags["dagster/data_version"] == first.tags["dagster/data_version"]


def test_the_no_filter_ablation_is_a_per_template_setting(setup):
    defs, instance, _ = setup
    update_settings(Path(defs.resources["settings"].path), {"judge": "none"}, template="vest")
    judges = {}
    for key in ("vest", "hoodie"):
        meta = _materialize(defs, instance, key).asset_materializations_for_node("texture_candidates")[0].metadata
        judges[key] = meta["providers"].value["judge"]
    assert judges == {"vest": "none-random", "hoodie": "heuristic-1"}


def test_unknown_provider_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown painter 'stable'"):
        TexturingProvidersResource().providers(PartitionSettings(painter="stable"))
    with pytest.raises(ValueError, match="judge_options_json"):
        TexturingProvidersResource(judge_options_json="{oops").providers(PartitionSettings())


def test_an_edited_template_flows_down_to_its_garments_only(setup):
    defs, instance, templates = setup
    for key in ("trousers", "vest"):
        assert _materialize(defs, instance, key).success
    cursor = None
    for _ in range(2):
        cursor = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=cursor).cursor
    path = templates / "trousers.yaml"
    path.write_text(path.read_text().replace("thickness_m: 0.04", "thickness_m: 0.045"))
    for event in template_file_sensor(
        dg.build_sensor_context(instance=instance, resources=defs.resources)
    ).asset_events:
        instance.report_runless_asset_event(event)
    assert _materialize(defs, instance, "trousers", selection=[garment_meshes]).success  # what the sensor runs
    after = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=cursor)
    assert set(after.get_requested_partitions(CANDIDATES)) == {"trousers"}
