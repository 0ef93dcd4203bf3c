"""Template files -> partitions and runless materializations of ``garment_templates``.

Only files whose content hash differs from the latest recorded data version produce an event, so an
unchanged template never makes its meshes re-run. Used by the template sensor and by ``foldnet demo``.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import dagster as dg

from .partitions import template_partitions

TEMPLATES_KEY = dg.AssetKey("garment_templates")
DATA_VERSION_TAG = "dagster/data_version"


def file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def latest_template_version(instance: dg.DagsterInstance, partition: str) -> str | None:
    records = instance.fetch_materializations(
        dg.AssetRecordsFilter(asset_key=TEMPLATES_KEY, asset_partitions=[partition]), limit=1
    ).records
    if not records:
        return None
    return records[0].asset_materialization.tags.get(DATA_VERSION_TAG)


def template_changes(
    instance: dg.DagsterInstance, files: dict[str, Path]
) -> tuple[list[str], list[dg.AssetMaterialization]]:
    """(partition keys to add, materializations for new or edited template files)."""
    known = set(instance.get_dynamic_partitions(template_partitions.name))
    new_keys = [k for k in files if k not in known]
    events = []
    for key, path in files.items():
        digest = file_digest(path)
        if latest_template_version(instance, key) != digest:
            events.append(
                dg.AssetMaterialization(
                    asset_key=TEMPLATES_KEY,
                    partition=key,
                    tags={DATA_VERSION_TAG: digest},
                    metadata={"path": dg.MetadataValue.path(str(path)), "sha256": digest},
                    description=f"template file {path.name} is new or changed",
                )
            )
    return new_keys, events


def sync_templates(instance: dg.DagsterInstance, files: dict[str, Path]) -> list[str]:
    """Apply :func:`template_changes` directly to an instance (outside a sensor); returns changed keys."""
    new_keys, events = template_changes(instance, files)
    if new_keys:
        instance.add_dynamic_partitions(template_partitions.name, new_keys)
    for event in events:
        instance.report_runless_asset_event(event)
    return [e.partition for e in events]
