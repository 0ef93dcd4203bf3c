"""A project-local, persistent Dagster instance (sqlite) sized for a laptop."""

from __future__ import annotations

import os
from pathlib import Path

import dagster as dg

DAGSTER_HOME_ENV = "DAGSTER_HOME"

# Two cores: at most two runs at once; no telemetry from an offline machine.
_DAGSTER_YAML = """\
# Written by foldnet. Local sqlite storage (the default) under this folder.
telemetry:
  enabled: false
concurrency:
  runs:
    max_concurrent_runs: 2
"""


def dagster_home_for(data_root: str) -> Path:
    """``$DAGSTER_HOME`` if set, else ``<data root>/dagster`` (``~/.foldnet/dagster`` for a remote data root)."""
    if os.environ.get(DAGSTER_HOME_ENV):
        return Path(os.environ[DAGSTER_HOME_ENV]).expanduser().resolve()
    if "://" in data_root:
        return Path.home() / ".foldnet" / "dagster"
    return Path(data_root) / "dagster"


def prepare_dagster_home(data_root: str) -> Path:
    """Create the instance folder and its ``dagster.yaml`` (kept if the user edited it); export DAGSTER_HOME."""
    home = dagster_home_for(data_root)
    home.mkdir(parents=True, exist_ok=True)
    config = home / "dagster.yaml"
    if not config.exists():
        config.write_text(_DAGSTER_YAML)
    os.environ[DAGSTER_HOME_ENV] = str(home)  # absolute, as Dagster requires; inherited by `dagster dev`
    return home


def local_instance(data_root: str) -> dg.DagsterInstance:
    prepare_dagster_home(data_root)
    return dg.DagsterInstance.get()
