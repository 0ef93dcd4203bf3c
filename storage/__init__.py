"""Artifact storage: content-addressed artifacts, Parquet manifests, lineage."""

from storage.locations import DATA_ENV, resolve_data_root
from storage.lineage import Lineage, format_lineage, lineage
from storage.manifest import Manifest, ManifestError
from storage.store import ArtifactStore, artifact_id, canonical_json, content_hash

__all__ = [
    "ArtifactStore",
    "DATA_ENV",
    "Lineage",
    "Manifest",
    "ManifestError",
    "artifact_id",
    "canonical_json",
    "content_hash",
    "format_lineage",
    "lineage",
    "resolve_data_root",
]
