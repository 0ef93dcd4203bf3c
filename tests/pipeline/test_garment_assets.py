"""The Dagster layer: assets materialize, the check runs, and editing one template re-runs only its partition."""

import dagster as dg
import pytest

from pipeline.definitions import build_definitions
from pipeline.defs.automation import template_file_sensor
from pipeline.defs.checks import MESHES_VALID
from pipeline.defs.garments import garment_meshes, garment_templates
from pipeline.defs.partitions import template_partitions
from pipeline.defs.templates_sync import sync_templates, template_changes
from tests.conftest import TEMPLATE_NAMES

MESHES = dg.AssetKey("garment_meshes")
SMALL = {"ops": {"garment_meshes": {"config": {"count": 2, "previews": False}}}}


@pytest.fixture
def setup(tmp_path, templates_dir):
    defs = build_definitions(str(tmp_path / "data"), str(templates_dir))
    with dg.instance_for_test() as instance:
        yield defs, instance, templates_dir


def _materialize(defs, instance, key, run_config=SMALL):
    return dg.materialize(
        [garment_templates, garment_meshes],
        selection=[garment_meshes],
        partition_key=key,
        instance=instance,
        resources=defs.resources,
        run_config=run_config,
    )


def _requested(result) -> set[str]:
    return set(result.get_requested_partitions(MESHES))


def test_definitions_load_with_graph_and_sensors(setup):
    defs, _, _ = setup
    graph = defs.resolve_asset_graph()
    assert graph.get(MESHES).parent_keys == {dg.AssetKey("garment_templates")}
    assert {s.name for s in defs.sensors} == {"template_file_sensor", "foldnet_automation"}


def test_materialize_one_partition_records_metadata_and_check(setup):
    defs, instance, templates = setup
    sync_templates(instance, defs.resources["templates"].files())
    assert set(instance.get_dynamic_partitions(template_partitions.name)) == set(TEMPLATE_NAMES)
    result = _materialize(defs, instance, "vest", {"ops": {"garment_meshes": {"config": {"count": 2}}}})
    assert result.success
    meta = result.asset_materializations_for_node("garment_meshes")[0].metadata
    assert meta["dagster/row_count"].value == 2 and meta["valid"].value == 2
    assert "data:image/jpeg;base64," in meta["preview"].value
    checks = result.get_asset_check_evaluations()
    assert [(c.check_name, c.passed) for c in checks] == [(MESHES_VALID, True)]
    record = instance.get_latest_materialization_event(MESHES)
    assert record.asset_materialization.tags["dagster/code_version"] == garment_meshes.code_versions_by_key[MESHES]
    assert record.asset_materialization.tags["dagster/data_version"].startswith("meshset-")


def test_sensor_reports_only_new_or_edited_templates(setup):
    defs, instance, templates = setup
    context = dg.build_sensor_context(instance=instance, resources=defs.resources)
    first = template_file_sensor(context)
    assert {e.partition for e in first.asset_events} == set(TEMPLATE_NAMES)
    assert first.dynamic_partitions_requests[0].partition_keys == TEMPLATE_NAMES
    sync_templates(instance, defs.resources["templates"].files())
    assert template_changes(instance, defs.resources["templates"].files()) == ([], [])
    path = templates / "vest.yaml"
    path.write_text(path.read_text().replace("width_m: 0.085", "width_m: 0.080"))
    again = template_file_sensor(dg.build_sensor_context(instance=instance, resources=defs.resources))
    assert [e.partition for e in again.asset_events] == ["vest"] and not again.dynamic_partitions_requests


def test_editing_one_template_reruns_only_its_partition(setup):
    defs, instance, templates = setup
    files = defs.resources["templates"].files()
    sync_templates(instance, files)
    for key in files:
        assert _materialize(defs, instance, key).success

    settled = dg.evaluate_automation_conditions(defs=defs, instance=instance)
    settled = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=settled.cursor)
    assert _requested(settled) == set(), "nothing changed, nothing to run"

    # Re-reporting an unchanged template must not trigger anything either.
    sync_templates(instance, files)
    quiet = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=settled.cursor)
    assert _requested(quiet) == set()

    path = templates / "trousers.yaml"
    path.write_text(path.read_text().replace("thickness_m: 0.04", "thickness_m: 0.045"))
    events = template_file_sensor(dg.build_sensor_context(instance=instance, resources=defs.resources)).asset_events
    for event in events:
        instance.report_runless_asset_event(event)
    after_edit = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=quiet.cursor)
    assert _requested(after_edit) == {"trousers"}

    # A new template file becomes a new partition, and only that one is requested.
    (templates / "vest_b.yaml").write_text((templates / "vest.yaml").read_text().replace("name: vest", "name: vest_b"))
    result = template_file_sensor(dg.build_sensor_context(instance=instance, resources=defs.resources))
    instance.add_dynamic_partitions(template_partitions.name, result.dynamic_partitions_requests[0].partition_keys)
    for event in result.asset_events:
        instance.report_runless_asset_event(event)
    added = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=after_edit.cursor)
    assert _requested(added) == {"vest_b"}
