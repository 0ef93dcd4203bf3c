"""Shared test setup: offline, quiet, and helpers to make edited copies of the packaged templates."""

import os
import shutil
from pathlib import Path

import pytest
import yaml

os.environ["HF_HUB_OFFLINE"] = "1"

from stages.garments import DEFAULT_TEMPLATES_DIR  # noqa: E402

TEMPLATE_NAMES = sorted(p.stem for p in DEFAULT_TEMPLATES_DIR.glob("*.yaml"))


@pytest.fixture
def templates_dir(tmp_path: Path) -> Path:
    """A writable copy of the packaged templates."""
    target = tmp_path / "templates"
    shutil.copytree(DEFAULT_TEMPLATES_DIR, target)
    return target


def edited_template(tmp_path: Path, name: str, edit) -> Path:
    """Write ``edit(data)`` of a packaged template's YAML to ``tmp_path/<name>.yaml``."""
    data = yaml.safe_load((DEFAULT_TEMPLATES_DIR / f"{name}.yaml").read_text())
    edit(data)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path
