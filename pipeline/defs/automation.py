"""Sensors (template files -> partitions + runless materializations) and the automation conditions of assets.

No asset module is imported here: the asset modules import their conditions from this one."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import dagster as dg

from .partitions import template_partitions
from .resources import TemplatesResource
from .run_tags import CPU_RUN_TAGS
from .templates_sync import template_changes

# Re-run a partition when its template's content changes, when the code version changes, or when it is new.
# Plain eager() would also fire on an upstream event whose data version did not change.
meshes_automation = (
    (
        dg.AutomationCondition.newly_missing()
        | dg.AutomationCondition.any_deps_match(dg.AutomationCondition.data_version_changed())
        | dg.AutomationCondition.code_version_changed()
    ).since_last_handled()
    & ~dg.AutomationCondition.any_deps_missing()
    & ~dg.AutomationCondition.any_deps_in_progress()
    & ~dg.AutomationCondition.in_progress()
).with_label("template_content_changed")

# Demonstrations follow an edit of what they were made from, but are never started by automation for a partition
# nobody materialized (a mode, a new template): episodes cost minutes each, so the first dataset is the user's call.
# Policies, DAgger rounds and keypoint models have no condition at all: manual or scheduled, shown stale meanwhile.
demonstrations_automation = (
    (
        dg.AutomationCondition.any_deps_match(dg.AutomationCondition.data_version_changed())
        | dg.AutomationCondition.code_version_changed()
    ).since_last_handled()
    & ~dg.AutomationCondition.missing()
    & ~dg.AutomationCondition.any_deps_missing()
    & ~dg.AutomationCondition.any_deps_in_progress()
    & ~dg.AutomationCondition.in_progress()
).with_label("upstream_changed_after_first_run")


@dg.sensor(minimum_interval_seconds=10, default_status=dg.DefaultSensorStatus.RUNNING)
def template_file_sensor(context: dg.SensorEvaluationContext, templates: TemplatesResource) -> dg.SensorResult:
    """Hash the template files; record new or edited ones so that automation re-runs only their partitions."""
    new_keys, events = template_changes(context.instance, templates.files())
    requests = [template_partitions.build_add_request(new_keys)] if new_keys else []
    return dg.SensorResult(asset_events=events, dynamic_partitions_requests=requests)


automation_sensor = dg.AutomationConditionSensorDefinition(
    "foldnet_automation",
    target=dg.AssetSelection.all(),
    default_status=dg.DefaultSensorStatus.RUNNING,
    minimum_interval_seconds=15,
    run_tags=CPU_RUN_TAGS,  # it re-runs meshes, textures, garments and demonstrations: CPU stages
)
