"""Atomic local writes: stage under a hidden temporary name beside the target, fsync, rename into place.

A reader sees either the whole file (or folder) or nothing, and a writer killed mid-write leaves only a temporary
name, which readers ignore and recovery deletes. The folder holding the target is fsynced after the rename, so the
rename itself survives a crash. Used by the manifests (immutable part files), the artifact store (staged artifact
folders) and the dataset writer (episode files and meta).
"""

from __future__ import annotations

import errno
import os
import shutil
import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

TMP_SUFFIX = ".tmp"


def temporary_name(path: str | os.PathLike[str]) -> Path:
    """A hidden sibling of ``path``: ``.<name>.<8 hex>.tmp``."""
    path = Path(path)
    return path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}{TMP_SUFFIX}")


def is_temporary(path: Path) -> bool:
    """Whether ``path`` is named like :func:`temporary_name`'s files."""
    return path.name.startswith(".") and path.name.endswith(TMP_SUFFIX)


@contextmanager
def atomic_path(
    path: str | os.PathLike[str], *, tmp: str | os.PathLike[str] | None = None, fsync: bool = True
) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` for the caller to write; on a clean exit rename it over ``path``.

    ``tmp`` names the temporary file (default :func:`temporary_name`); it must be on the same filesystem. With
    ``fsync`` the file is flushed to disk before the rename and the folder after it. On an exception the temporary
    file is removed and the exception propagates; ``path`` is untouched.
    """
    path = Path(path)
    tmp = Path(tmp) if tmp is not None else temporary_name(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        yield tmp
        if fsync:
            fsync_path(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    if fsync:
        fsync_path(path.parent)


@contextmanager
def staged_folder(path: str | os.PathLike[str], prefix: str = ".tmp-") -> Iterator[Path]:
    """Yield a fresh folder beside ``path``; on a clean exit fsync everything in it and rename it to ``path``.

    If ``path`` already exists the existing folder wins (also when another writer renames first) and the staged
    one is discarded. The staged folder is always removed at exit; on an exception it propagates.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=prefix, dir=path.parent)
    try:
        yield Path(tmp)
        fsync_tree(tmp)
        if not path.exists():
            try:
                os.rename(tmp, path)
            except OSError as exc:
                # lost a race with a writer of the same folder: keep theirs
                if exc.errno not in (errno.EEXIST, errno.ENOTEMPTY) or not path.is_dir():
                    raise
            else:
                fsync_path(path.parent)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def fsync_tree(root: str | os.PathLike[str]) -> None:
    """Flush every file and folder under ``root`` (before it is renamed in)."""
    for dirpath, _dirnames, filenames in os.walk(root):
        for name in filenames:
            fsync_path(os.path.join(dirpath, name))
        fsync_path(dirpath)


def fsync_path(path: str | os.PathLike[str]) -> None:
    """fsync a local file or folder (a folder's sync persists the renames in it).

    A file that cannot be synced is an error (its bytes may not be on disk). A folder is skipped silently where
    the platform refuses, e.g. on Windows, which cannot open one.
    """
    folder = os.path.isdir(path)
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        if folder:
            return
        raise
    try:
        os.fsync(fd)
    except OSError:
        if not folder:
            raise
    finally:
        os.close(fd)
