"""Re-check stored garments: the files on disk still hash to their manifest rows and still pass validity."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Iterable, Mapping

from storage import ArtifactStore, content_hash

from .io import load_garment
from .validity import check_mesh


def verify_mesh_rows(store: ArtifactStore, rows: Iterable[Mapping]) -> dict[str, str]:
    """Problems by artifact id (empty when every garment is intact and valid)."""
    problems: dict[str, str] = {}
    for row in rows:
        path = row["path"]
        if not store.fs.exists(path):
            problems[row["id"]] = "files missing"
            continue
        digest, _ = content_hash(store.fs, path)
        if digest != row["content_hash"]:
            problems[row["id"]] = "content hash differs from the manifest"
            continue
        local = store.local_path(path)
        with tempfile.TemporaryDirectory() as tmp:
            if local is None:  # remote store: fetch a copy to read
                store.fs.get(path + "/", tmp + "/", recursive=True)
                local = Path(tmp)
            validity = check_mesh(load_garment(local))
        if not validity.valid:
            problems[row["id"]] = "; ".join(validity.problems)
    return problems
