"""Content-addressed artifact store on a local path or any fsspec filesystem.

Identity works in two layers.  An artifact's *id* is derived from its recipe:
kind, parent ids, parameters, seed and code version.  Parents are themselves
ids, so an id transitively captures the content of every input, and running
the same recipe twice yields the same id (which is what makes stages
idempotent and retries harmless).  The *content hash* is computed separately
from the bytes actually written; comparing it across runs reveals
nondeterministic producers without affecting addressing.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pathlib
import shutil
import tempfile
import uuid
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import Any

import fsspec.core
import numpy as np
from fsspec import AbstractFileSystem
from fsspec.implementations.local import LocalFileSystem

from schemas.manifests import MANIFEST_SCHEMAS
from storage.atomic import staged_folder
from storage.manifest import Manifest

_ID_HEX_CHARS = 16
_CHUNK = 1 << 20


def _jsonable(obj: Any, where: str) -> Any:
    """Plain-JSON copy of ``obj``; ``where`` names the key path for errors."""
    if obj is None or isinstance(obj, (str, bool)):
        return obj
    if isinstance(obj, int):
        return int(obj)
    if isinstance(obj, float):
        if not math.isfinite(obj):
            raise ValueError(f"canonical_json: {where} is {obj!r}, which JSON cannot represent")
        return float(obj)
    if isinstance(obj, np.generic):  # numpy int/float/bool scalars
        return _jsonable(obj.item(), where)
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist(), where)
    if isinstance(obj, Mapping):
        out = {}
        for key, value in obj.items():
            if not isinstance(key, str):
                raise TypeError(f"canonical_json: key {key!r} under {where} is {type(key).__name__}, keys must be str")
            out[key] = _jsonable(value, f"{where}.{key}")
        return out
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v, f"{where}[{i}]") for i, v in enumerate(obj)]
    raise TypeError(f"canonical_json: value at {where} has non-JSON type {type(obj).__name__}")


def canonical_json(obj: Any) -> str:
    """Serialise ``obj`` to one canonical JSON string, suitable for hashing.

    Keys are sorted, there is no whitespace, tuples become lists, numpy
    scalars/arrays become Python values, and floats use Python's shortest
    round-trip repr, so equal values always give equal strings.  Non-JSON
    values raise TypeError (NaN/inf raise ValueError) naming the key path.
    """
    return json.dumps(
        _jsonable(obj, "$"),
        sort_keys=True,
        separators=(",", ":"),
        ensure_ascii=False,
        allow_nan=False,
    )


def artifact_id(
    kind: str,
    parent_ids: Sequence[str],
    params: Mapping[str, Any],
    seed: int | None,
    code_version: str,
) -> str:
    """Deterministic id ``"<kind>-<16 hex>"`` of an artifact's recipe.

    The id hashes the recipe, not the output: parents are content-derived ids
    themselves, so the id pins down all inputs.  Parent order is irrelevant.
    The output bytes are recorded separately as the manifest's content_hash.
    """
    if not kind or "/" in kind or kind.startswith("."):
        raise ValueError(f"artifact_id: invalid kind {kind!r}")
    if isinstance(parent_ids, str):
        raise TypeError("artifact_id: parent_ids must be a sequence of ids, not a str")
    if seed is not None and not isinstance(seed, (int, np.integer)):
        raise TypeError(f"artifact_id: seed must be an int or None, got {type(seed).__name__}")
    recipe = {
        "kind": kind,
        "parent_ids": sorted(parent_ids),
        "params": params,
        "seed": seed,
        "code_version": code_version,
    }
    digest = hashlib.sha256(canonical_json(recipe).encode("utf-8")).hexdigest()
    return f"{kind}-{digest[:_ID_HEX_CHARS]}"


def content_hash(fs: AbstractFileSystem, path: str) -> tuple[str, int]:
    """``(sha256 hex, total bytes)`` of a file or of every file under a directory.

    For a directory each file contributes its posix path relative to the
    directory plus the hash of its bytes, in sorted path order, so renames and
    edits both change the digest but the directory's own location does not.
    A single file is hashed with an empty relative path (its name is ignored).
    """
    info = fs.info(path)
    if info["type"] == "directory":
        base = info["name"].rstrip("/")
        files = []
        for found in fs.find(path, withdirs=False, detail=False):
            if not found.startswith(base + "/"):
                raise ValueError(f"content_hash: {found} is not under {base}")
            files.append((found[len(base) + 1 :], found))
        files.sort()
    else:
        files = [("", info["name"])]
    outer = hashlib.sha256()
    total = 0
    for rel, full in files:
        inner = hashlib.sha256()
        with fs.open(full, "rb") as fh:
            while chunk := fh.read(_CHUNK):
                inner.update(chunk)
                total += len(chunk)
        name = rel.encode("utf-8")
        outer.update(len(name).to_bytes(8, "big") + name + inner.digest())
    return outer.hexdigest(), total


class ArtifactStore:
    """Artifacts under ``<root>/artifacts/<kind>/<id>``, manifests under ``<root>/manifests``."""

    def __init__(self, root: str | os.PathLike[str]) -> None:
        fs, path = fsspec.core.url_to_fs(os.fspath(root))
        self.fs: AbstractFileSystem = fs
        self._local = isinstance(fs, LocalFileSystem)
        if self._local:
            self.root = os.path.abspath(path).rstrip("/") or "/"
        else:  # keep the protocol so recorded paths are usable URLs
            self.root = fs.unstrip_protocol(path).rstrip("/")

    def __repr__(self) -> str:
        return f"ArtifactStore({self.root!r})"

    @property
    def is_local(self) -> bool:
        """True when the store lives on the local filesystem."""
        return self._local

    def _join(self, *parts: str) -> str:
        return "/".join([self.root.rstrip("/"), *parts])

    def artifact_path(self, kind: str, artifact_id: str) -> str:
        """Final location of an artifact (it may not exist yet)."""
        for what, value in (("kind", kind), ("artifact id", artifact_id)):
            if not value or "/" in value or value.startswith("."):
                raise ValueError(f"invalid {what} {value!r}: must be a non-empty name without '/' or a leading '.'")
        return self._join("artifacts", kind, artifact_id)

    def exists(self, kind: str, artifact_id: str) -> bool:
        """Whether the artifact has been committed."""
        return bool(self.fs.exists(self.artifact_path(kind, artifact_id)))

    @contextmanager
    def write_artifact(self, kind: str, artifact_id: str) -> Iterator[pathlib.Path]:
        """Yield a fresh local directory; commit it as the artifact on success.

        Nothing is ever visible at the final path until every file is written.
        If the artifact already exists, the existing copy wins (same id means
        same recipe) and the new files are discarded.  On an exception the
        temporary files are removed and the exception propagates.
        """
        if self._local:
            with self._write_local(kind, artifact_id) as tmp:
                yield tmp
        else:
            with self._write_remote(kind, artifact_id) as tmp:
                yield tmp

    @contextmanager
    def _write_local(self, kind: str, artifact_id: str) -> Iterator[pathlib.Path]:
        """Stage inside the kind directory so the commit is one atomic rename."""
        with staged_folder(self.artifact_path(kind, artifact_id)) as tmp:
            yield tmp

    @contextmanager
    def _write_remote(self, kind: str, artifact_id: str) -> Iterator[pathlib.Path]:
        """Upload to a sibling ``.tmp-`` prefix, then move it to the final path.

        Object stores have no atomic rename: ``mv`` is copy-then-delete, so a
        crash during the move can leave a partial final prefix.  The manifest
        row, written only after this returns, is what marks an artifact done.
        """
        final = self.artifact_path(kind, artifact_id)
        tmp = tempfile.mkdtemp(prefix=".tmp-foldnet-")
        staging = f"{final}.tmp-{uuid.uuid4().hex}"
        try:
            yield pathlib.Path(tmp)
            if not self.fs.exists(final):
                if any(pathlib.Path(tmp).iterdir()):
                    self.fs.put(tmp + "/", staging + "/", recursive=True)
                    self.fs.mv(staging, final, recursive=True)
                else:
                    self.fs.makedirs(final, exist_ok=True)
        except BaseException:
            try:
                self.fs.rm(staging, recursive=True)
            except (FileNotFoundError, OSError):
                pass
            raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def manifest(self, name: str) -> Manifest:
        """The registered manifest ``name`` (KeyError listing known names otherwise)."""
        try:
            schema = MANIFEST_SCHEMAS[name]
        except KeyError:
            known = ", ".join(sorted(MANIFEST_SCHEMAS))
            raise KeyError(f"unknown manifest {name!r}; known manifests: {known}") from None
        return Manifest(self.fs, self._join("manifests", name), schema, name)

    def manifest_names(self) -> list[str]:
        """Registered manifests that hold at least one part file."""
        return [name for name in MANIFEST_SCHEMAS if self.manifest(name).parts()]

    @contextmanager
    def local_copy(self, path: str) -> Iterator[pathlib.Path]:
        """A local directory with the files of the artifact at ``path``: the artifact itself on a local store,
        a temporary download (removed on exit) from a remote one. For readers that need real files."""
        local = self.local_path(path)
        if local is not None:
            yield local
            return
        with tempfile.TemporaryDirectory(prefix="foldnet-fetch-") as tmp:
            self.fs.get(path.rstrip("/") + "/", tmp + "/", recursive=True)
            yield pathlib.Path(tmp)

    def local_path(self, path: str) -> pathlib.Path | None:
        """Local filesystem path for a store path, or None for remote stores."""
        if not self._local:
            return None
        if path.startswith("file://"):
            path = path[len("file://") :]
        elif "://" in path:
            return None
        return pathlib.Path(os.path.abspath(path))
