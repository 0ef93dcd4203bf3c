"""Re-check stored garments: the files on disk still hash to their manifest rows and still pass validity."""

from __future__ import annotations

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
        with store.local_copy(path) as local:
            validity = check_mesh(load_garment(local))
        if not validity.valid:
            problems[row["id"]] = "; ".join(validity.problems)
    return problems
