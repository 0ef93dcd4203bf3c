"""Resources: where artifacts live, where the template files are, and which texturing providers run.

Resources import no asset module: the asset modules import them."""

from __future__ import annotations

import os
from pathlib import Path

import dagster as dg

from stages.executor import Executor
from stages.garments import DEFAULT_TEMPLATES_DIR, TEMPLATES_ENV
from stages.texturing.combine import Providers
from stages.texturing.providers import build_providers
from storage import ArtifactStore, resolve_data_root

from ..settings import PartitionSettings, load_settings, settings_path_for

EXECUTOR_ENV, RAY_ADDRESS_ENV = "FOLDNET_EXECUTOR", "FOLDNET_RAY_ADDRESS"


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


class SettingsResource(dg.ConfigurableResource):
    """The project settings file (``pipeline/settings.py``): what each template partition gets when a run's
    config does not say (garments, episodes, texturing providers). Read at run time, so an edit applies to the
    next run, whoever launches it."""

    path: str

    def for_template(self, template: str) -> PartitionSettings:
        return load_settings(Path(self.path)).for_template(template)


class ExecutorResource(dg.ConfigurableResource):
    """Where episode-sized work fans out inside a run (demonstrations, rollouts, DAgger rollouts, keypoint
    renders): ``pool`` (spawned processes on the run's machine) or ``ray`` (tasks on a local Ray, or on the
    cluster at ``ray_address``; the data root must then be a path every node mounts)."""

    kind: str = "pool"  # pool | ray
    ray_address: str = ""  # ray only: ray://head:10001, head:6379 or auto; empty: a local Ray

    def executor(self) -> Executor:
        chosen = Executor(self.kind, self.ray_address or None)  # type: ignore[arg-type]  # validated there
        chosen.check()  # a missing Ray fails the run now, naming the extra to install
        return chosen


class TexturingProvidersResource(dg.ConfigurableResource):
    """How to reach the texturing providers: their options as JSON (endpoints, checkpoint paths...). Which
    describer, painter and judge a template gets is a project setting.

    Keys never go here: networked providers name the environment variable that holds theirs.
    """

    describer_options_json: str = "{}"
    painter_options_json: str = "{}"
    judge_options_json: str = "{}"
    offline_fallbacks: bool = False  # a failing provider hands over to the offline one instead of failing the mesh

    def providers(self, chosen: PartitionSettings) -> Providers:
        return build_providers(
            chosen.describer, chosen.painter, chosen.judge,
            describer_options=self.describer_options_json, painter_options=self.painter_options_json,
            judge_options=self.judge_options_json, offline_fallbacks=self.offline_fallbacks,
            options_label="texturing resource, {role}_options_json",
        )  # fmt: skip


def default_resources(data_root: str | None = None, templates_dir: str | None = None) -> dict:
    """Resources from flags, else the environment (``$FOLDNET_DATA``, ``$FOLDNET_TEMPLATES``), else defaults.

    ``$FOLDNET_EXECUTOR`` (``ray``) and ``$FOLDNET_RAY_ADDRESS`` choose the executor of every run.
    Asset values (lists of artifact ids) go through Dagster's default IO manager, into the instance's storage."""
    templates = templates_dir or os.environ.get(TEMPLATES_ENV) or str(DEFAULT_TEMPLATES_DIR)
    root = resolve_data_root(data_root)
    return {
        "store": StoreResource(root=root),
        "settings": SettingsResource(path=str(settings_path_for(root))),
        "templates": TemplatesResource(directory=str(Path(templates).resolve())),
        "texturing": TexturingProvidersResource(),
        "executor": ExecutorResource(
            kind=os.environ.get(EXECUTOR_ENV, "pool"), ray_address=os.environ.get(RAY_ADDRESS_ENV, "")
        ),
    }
