"""Resources: where artifacts live, where the template files are, and which texturing providers run.

Resources import no asset module: the asset modules import them."""

from __future__ import annotations

import os
from pathlib import Path

import dagster as dg

from stages.garments import DEFAULT_TEMPLATES_DIR, TEMPLATES_ENV
from stages.texturing.combine import Providers
from stages.texturing.providers import DEFAULT_DESCRIBER, DEFAULT_JUDGE, DEFAULT_PAINTER, build_providers
from storage import ArtifactStore, resolve_data_root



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


class TexturingProvidersResource(dg.ConfigurableResource):
    """Which describer, painter and judge run, with their options as JSON (endpoints, checkpoint paths...).

    Keys never go here: networked providers name the environment variable that holds theirs.
    """

    describer: str = DEFAULT_DESCRIBER  # grammar | openai
    describer_options_json: str = "{}"
    painter: str = DEFAULT_PAINTER  # procedural | diffusers | openai
    painter_options_json: str = "{}"
    judge: str = DEFAULT_JUDGE  # heuristic | openai | none (the "w/o filter" ablation)
    judge_options_json: str = "{}"
    offline_fallbacks: bool = False  # a failing provider hands over to the offline one instead of failing the mesh

    def providers(self) -> Providers:
        return build_providers(
            self.describer, self.painter, self.judge,
            describer_options=self.describer_options_json, painter_options=self.painter_options_json,
            judge_options=self.judge_options_json, offline_fallbacks=self.offline_fallbacks,
            options_label="texturing resource, {role}_options_json",
        )  # fmt: skip


def default_resources(data_root: str | None = None, templates_dir: str | None = None) -> dict:
    """Resources from flags, else the environment (``$FOLDNET_DATA``, ``$FOLDNET_TEMPLATES``), else defaults.

    Asset values (lists of artifact ids) go through Dagster's default IO manager, into the instance's storage."""
    templates = templates_dir or os.environ.get(TEMPLATES_ENV) or str(DEFAULT_TEMPLATES_DIR)
    return {
        "store": StoreResource(root=resolve_data_root(data_root)),
        "templates": TemplatesResource(directory=str(Path(templates).resolve())),
        "texturing": TexturingProvidersResource(),
    }
