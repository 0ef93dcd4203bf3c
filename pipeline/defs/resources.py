"""Resources: where artifacts live and where the template files are."""

from __future__ import annotations

import os
from pathlib import Path

import dagster as dg

from stages.garments import DEFAULT_TEMPLATES_DIR
from storage import ArtifactStore, resolve_data_root

TEMPLATES_ENV = "FOLDNET_TEMPLATES"


class StoreResource(dg.ConfigurableResource):
    """The artifact store: a local path or an fsspec URL."""

    root: str

    def store(self) -> ArtifactStore:
        return ArtifactStore(self.root)


class TemplatesResource(dg.ConfigurableResource):
    """The folder of editable template files; each ``<name>.yaml`` is partition ``<name>``."""

    directory: str

    def files(self) -> dict[str, Path]:
        folder = Path(self.directory)
        if not folder.is_dir():
            raise FileNotFoundError(f"template folder {folder} does not exist (set ${TEMPLATES_ENV})")
        return {p.stem: p for p in sorted(folder.glob("*.yaml"))}

    def path(self, partition_key: str) -> Path:
        files = self.files()
        if partition_key not in files:
            raise KeyError(f"no template file {partition_key}.yaml in {self.directory}")
        return files[partition_key]


def default_resources(data_root: str | None = None, templates_dir: str | None = None) -> dict:
    """Resources from flags, else the environment (``$FOLDNET_DATA``, ``$FOLDNET_TEMPLATES``), else defaults.

    Asset values (lists of artifact ids) go through Dagster's default IO manager, into the instance's storage."""
    from .texturing import TexturingProvidersResource  # its module imports the asset modules, which import this

    templates = templates_dir or os.environ.get(TEMPLATES_ENV) or str(DEFAULT_TEMPLATES_DIR)
    return {
        "store": StoreResource(root=resolve_data_root(data_root)),
        "templates": TemplatesResource(directory=str(Path(templates).resolve())),
        "texturing": TexturingProvidersResource(),
    }
