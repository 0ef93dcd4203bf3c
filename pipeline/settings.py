"""Project settings: how much each template partition gets, kept in one YAML file beside the data.

A run launched by a sensor, the automation sensor or the UI's Materialize button carries no run config of the
user's; these settings are what it uses, so an edit of ``vest.yaml`` re-runs vest with the garment count, episode
count and texturing providers the project chose, not an asset's built-in defaults. A run config value still wins
for that one run. ``foldnet settings`` prints and edits the file; each materialization records what it used.

```yaml
defaults:            # every template
  garments: 100
  demonstrations: 4
templates:           # per-template overrides of any default
  vest: {garments: 8, judge: none}
```
"""

from __future__ import annotations

import os
from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from stages.garments.mesh import MeshConfig
from stages.texturing.combine import TexturingConfig
from stages.texturing.providers import DEFAULT_DESCRIBER, DEFAULT_JUDGE, DEFAULT_PAINTER
from storage.atomic import atomic_path

SETTINGS_ENV = "FOLDNET_SETTINGS"
SETTINGS_FILE = "settings.yaml"


class PartitionSettings(BaseModel):
    """What one template partition gets when a run does not say otherwise."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    garments: int = Field(100, ge=1, le=100_000, description="meshes (and textured garments) per template")
    seed: int = Field(0, ge=0, description="seed of the garments and of the demonstrations")
    edge_length_m: float = Field(MeshConfig.edge_length_m, ge=0.003, le=0.2, description="mesh edge length, metres")
    texture_candidates: int = Field(TexturingConfig.candidates, ge=1, le=16, description="K textures tried per mesh")
    describer: str = Field(DEFAULT_DESCRIBER, description="grammar | openai")
    painter: str = Field(DEFAULT_PAINTER, description="procedural | diffusers | openai")
    judge: str = Field(DEFAULT_JUDGE, description="heuristic | openai | none (the 'w/o filter' ablation)")
    demonstrations: int = Field(4, ge=0, le=100_000, description="episodes attempted per template and data mode")
    keypoint_images: int = Field(480, ge=1, le=1_000_000, description="keypoint-detection images per template")


class ProjectSettings(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    defaults: PartitionSettings = PartitionSettings()
    templates: dict[str, dict] = Field(default_factory=dict, description="template -> overrides of defaults")

    def for_template(self, template: str) -> PartitionSettings:
        overrides = self.templates.get(template, {})
        try:
            return PartitionSettings(**(self.defaults.model_dump() | overrides))
        except ValidationError as exc:
            raise ValueError(f"settings for template {template!r}: {exc}") from None


def settings_path_for(data_root: str) -> Path:
    """``$FOLDNET_SETTINGS``, else ``<data root>/settings.yaml`` (``~/.foldnet/settings.yaml`` for a remote root)."""
    if os.environ.get(SETTINGS_ENV):
        return Path(os.environ[SETTINGS_ENV]).expanduser().resolve()
    if "://" in data_root:
        return Path.home() / ".foldnet" / SETTINGS_FILE
    return Path(data_root) / SETTINGS_FILE


def load_settings(path: Path) -> ProjectSettings:
    """The file's settings (built-in defaults when it does not exist); an invalid file names itself and the field."""
    if not path.is_file():
        return ProjectSettings()
    try:
        raw = yaml.safe_load(path.read_text()) or {}
        settings = ProjectSettings.model_validate(raw)
        for template in settings.templates:
            settings.for_template(template)  # a bad override fails here, not in some later run
    except (yaml.YAMLError, ValidationError, ValueError) as exc:
        raise ValueError(f"{path}: invalid settings: {exc}") from None
    return settings


def save_settings(path: Path, settings: ProjectSettings) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    body = {"defaults": settings.defaults.model_dump(), "templates": settings.templates}
    with atomic_path(path) as tmp:  # a crash mid-write leaves the old file, never half a new one
        tmp.write_text("# FoldNet project settings: what each template partition gets (see `foldnet settings`).\n"
                       + yaml.safe_dump(body, sort_keys=False))  # fmt: skip


def update_settings(path: Path, values: dict, template: str | None = None) -> ProjectSettings:
    """Set ``values`` in the defaults, or in one template's overrides, validate, and write the file."""
    current = load_settings(path)
    try:
        if template is None:
            updated = ProjectSettings(defaults=PartitionSettings(**(current.defaults.model_dump() | values)),
                                      templates=current.templates)  # fmt: skip
        else:
            overrides = current.templates | {template: current.templates.get(template, {}) | values}
            updated = ProjectSettings(defaults=current.defaults, templates=overrides)
            updated.for_template(template)
    except ValueError as exc:  # pydantic's ValidationError is one
        raise ValueError(f"{path}: invalid settings: {exc}") from None
    save_settings(path, updated)
    return updated


def run_or_setting(run_value, setting):
    """A run config value when the run set one, else the project setting."""
    return setting if run_value is None else run_value
