"""Over the real definitions: a template edit re-runs only that template, through demonstrations, with the
project's settings; the expensive stages are left for the user, marked stale; a code-version bump marks only that
stage and its descendants stale; each template version gets its own demonstrations dataset."""

import shutil
from pathlib import Path

import dagster as dg
import pytest
from dagster._core.definitions.data_version import CachingStaleStatusResolver, StaleStatus
from dagster._core.loader import LoadingContextForTest

from pipeline.definitions import build_definitions
from pipeline.defs.automation import template_file_sensor
from pipeline.defs.templates_sync import sync_templates
from pipeline.settings import load_settings, update_settings
from stages.garments import DEFAULT_TEMPLATES_DIR

pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")

COARSE_M = 0.045  # ~400 vertices for a vest: the same code paths, seconds per episode
SETTINGS = {"garments": 2, "edge_length_m": COARSE_M, "texture_candidates": 2, "demonstrations": 1}
TEMPLATES = ("vest", "trousers")
VEST_PERFECT = dg.MultiPartitionKey({"template": "vest", "mode": "perfect"})
EXPENSIVE = {"policies", "policy_evaluations", "dagger_rounds", "dagger_evaluations", "keypoint_images",
             "keypoint_models", "keypoint_evaluations"}  # fmt: skip


def _run(defs, instance, name, partition, run_config=None):
    job = defs.resolve_implicit_global_asset_job_def()
    result = job.execute_in_process(
        instance=instance, partition_key=partition, asset_selection=[dg.AssetKey(name)], run_config=run_config or {},
        resources=defs.resources,
    )  # fmt: skip
    assert result.success
    return result


def _settle(defs, instance, cursor, ran: list):
    """Evaluate automation and run what it requests, as the automation sensor does, until it requests nothing."""
    for _ in range(8):
        tick = dg.evaluate_automation_conditions(defs=defs, instance=instance, cursor=cursor)
        cursor = tick.cursor
        requested = [(key.path[-1], p) for key in sorted(defs.resolve_asset_graph().materializable_asset_keys)
                     for p in sorted(tick.get_requested_partitions(key))]  # fmt: skip
        if not requested:
            return cursor
        for name, partition in requested:
            _run(defs, instance, name, partition)  # no run config: what an automation run carries
            ran.append((name, str(partition)))
    raise AssertionError(f"automation did not settle: {ran}")


def _latest(instance, name, partition) -> dg.AssetMaterialization:
    records = instance.fetch_materializations(
        dg.AssetRecordsFilter(asset_key=dg.AssetKey(name), asset_partitions=[str(partition)]), limit=1).records
    return records[0].asset_materialization


def _status(defs, instance, name, partition):
    resolver = CachingStaleStatusResolver(instance, defs.resolve_asset_graph(), LoadingContextForTest(instance))
    return resolver.get_status(dg.AssetKey(name), partition)


@pytest.fixture
def project(tmp_path):
    templates = tmp_path / "templates"
    templates.mkdir()
    for name in TEMPLATES:
        shutil.copy(DEFAULT_TEMPLATES_DIR / f"{name}.yaml", templates)
    defs = build_definitions(str(tmp_path / "data"), str(templates))
    update_settings(Path(defs.resources["settings"].path), SETTINGS)  # what `foldnet demo --count 2` leaves
    with dg.instance_for_test() as instance:
        sync_templates(instance, defs.resources["templates"].files())
        for name in TEMPLATES:
            for asset in ("garment_meshes", "texture_candidates", "garments"):
                _run(defs, instance, asset, name)
            _run(defs, instance, "demonstrations", dg.MultiPartitionKey({"template": name, "mode": "perfect"}),
                 {"ops": {"demonstrations": {"config": {"width_px": 64, "height_px": 48}}}})
        _run(defs, instance, "policies", "vest", {"ops": {"policies": {"config": {"preset": "tiny", "steps": 2}}}})
        cursor = _settle(defs, instance, None, ran := [])
        assert ran == [], "a settled project runs nothing (no noised demonstrations nobody asked for)"
        yield defs, instance, templates, cursor


def test_a_template_edit_reruns_only_that_template_through_demonstrations(project):
    defs, instance, templates, cursor = project
    vest = str(VEST_PERFECT)
    before = _latest(instance, "demonstrations", vest)
    assert _status(defs, instance, "policies", "vest") == StaleStatus.FRESH

    path = templates / "vest.yaml"
    path.write_text(path.read_text().replace("width_m: 0.085", "width_m: 0.080"))
    for event in template_file_sensor(dg.build_sensor_context(instance=instance, resources=defs.resources)).asset_events:
        instance.report_runless_asset_event(event)
    _settle(defs, instance, cursor, ran := [])

    assert sorted(ran) == sorted([("garment_meshes", "vest"), ("texture_candidates", "vest"), ("garments", "vest"),
                                  ("demonstrations", vest)])  # fmt: skip
    assert not {name for name, _ in ran} & EXPENSIVE
    # the re-run used the project's settings, not the assets' built-in defaults
    meshes = _latest(instance, "garment_meshes", "vest")
    assert meshes.metadata["dagster/row_count"].value == SETTINGS["garments"]
    # the new template version has a dataset of its own; the old one is listed as superseded
    after = _latest(instance, "demonstrations", vest)
    old, new = before.metadata["dataset"].value, after.metadata["dataset"].value
    assert Path(old).parent == Path(new).parent and old != new
    assert after.metadata["template_version"].value != before.metadata["template_version"].value
    assert after.metadata["superseded_datasets"].value == [old]
    # the policy is not retrained, but the UI shows it stale; trousers' chain is untouched
    assert _status(defs, instance, "policies", "vest") == StaleStatus.STALE
    assert _status(defs, instance, "garments", "trousers") == StaleStatus.FRESH


def test_a_code_version_bump_marks_only_that_stage_stale_and_reruns_nothing_whose_input_is_unchanged(project):
    """Dagster's staleness: an asset is stale when its code version or an input's data version changed. A bumped
    stage is stale, its ancestors are not; its descendants become stale only if the re-run changes its output."""
    defs, instance, _, cursor = project
    bumped = [a.map_asset_specs(lambda s: s.replace_attributes(code_version="texturing-bumped"))
              if a.key == dg.AssetKey("garments") else a for a in defs.assets]  # fmt: skip
    new_defs = dg.Definitions(assets=bumped, sensors=defs.sensors, schedules=defs.schedules, resources=defs.resources)
    for template in TEMPLATES:
        status = {name: _status(new_defs, instance, name, template)
                  for name in ("garment_meshes", "texture_candidates", "garments")}  # fmt: skip
        assert status == {"garment_meshes": StaleStatus.FRESH, "texture_candidates": StaleStatus.FRESH,
                          "garments": StaleStatus.STALE}  # fmt: skip
    _settle(new_defs, instance, cursor, ran := [])
    assert sorted(ran) == [("garments", "trousers"), ("garments", "vest")]  # same content: nothing downstream
    assert _status(new_defs, instance, "garments", "vest") == StaleStatus.FRESH
    assert _status(new_defs, instance, "policies", "vest") == StaleStatus.FRESH


def test_settings_name_the_file_and_field_of_a_bad_value(tmp_path):
    path = tmp_path / "settings.yaml"
    update_settings(path, {"garments": 8}, template="vest")
    assert load_settings(path).for_template("vest").garments == 8
    assert load_settings(path).for_template("hoodie").garments == 100
    path.write_text(path.read_text().replace("garments: 8", "garments: -3"))
    with pytest.raises(ValueError, match=r"(?s)settings.yaml: invalid settings.*vest.*garments"):
        load_settings(path)
    path.write_text("defaults:\n  garmnets: 3\n")
    with pytest.raises(ValueError, match="garmnets"):
        load_settings(path)
