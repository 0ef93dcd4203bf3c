"""Where FoldNet keeps its data: one root for artifacts and manifests."""

from __future__ import annotations

import os
from pathlib import Path

DATA_ENV = "FOLDNET_DATA"


def default_data_root() -> str:
    """``<checkout>/data`` when running from a source checkout, else ``~/.foldnet``."""
    checkout = Path(__file__).resolve().parent.parent
    pyproject = checkout / "pyproject.toml"
    if pyproject.is_file() and 'name = "foldnet"' in pyproject.read_text():
        return str(checkout / "data")
    return str(Path.home() / ".foldnet")


def resolve_data_root(explicit: str | os.PathLike | None = None) -> str:
    """The data root: ``explicit`` (a ``--data`` flag), else ``$FOLDNET_DATA``, else :func:`default_data_root`.

    A local path is made absolute; an fsspec URL (``s3://...``, ``memory://...``) is returned unchanged.
    """
    root = str(explicit) if explicit else os.environ.get(DATA_ENV) or default_data_root()
    return root if "://" in root else str(Path(root).expanduser().resolve())
