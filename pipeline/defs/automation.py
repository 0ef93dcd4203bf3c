"""Sensors: template files -> partitions + runless materializations, and declarative automation."""
# No `from __future__ import annotations`: Dagster reads the config and resource annotations at runtime.

import dagster as dg

from .resources import TemplatesResource
from .templates_sync import template_changes
from .partitions import template_partitions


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
)
