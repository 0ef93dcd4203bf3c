"""The atomic write helpers: a target appears whole or not at all, and no temporary name is left behind."""

from __future__ import annotations

import pytest

from storage.atomic import atomic_path, fsync_path, is_temporary, staged_folder, temporary_name


def test_atomic_path_replaces_the_target_whole(tmp_path):
    target = tmp_path / "sub" / "info.json"
    with atomic_path(target) as tmp:
        assert is_temporary(tmp) and tmp.parent == target.parent
        tmp.write_bytes(b"new")
        assert not target.exists()  # nothing at the final name until the block ends
    assert target.read_bytes() == b"new"
    with atomic_path(target, fsync=False) as tmp:
        tmp.write_bytes(b"newer")
    assert target.read_bytes() == b"newer"
    assert sorted(p.name for p in target.parent.iterdir()) == ["info.json"]


def test_atomic_path_failure_keeps_the_old_file_and_removes_the_temporary(tmp_path):
    target = tmp_path / "part.parquet"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_path(target, tmp=tmp_path / ".tmp-x.parquet") as tmp:
        assert tmp.name == ".tmp-x.parquet"
        tmp.write_bytes(b"half")
        raise RuntimeError("killed mid-write")
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["part.parquet"]


def test_staged_folder_commits_once_and_the_first_copy_wins(tmp_path):
    final = tmp_path / "mesh" / "mesh-1"
    with staged_folder(final) as tmp:
        assert tmp.name.startswith(".tmp-") and tmp.parent == final.parent
        (tmp / "a.txt").write_text("first")
        assert not final.exists()
    with staged_folder(final) as tmp:
        (tmp / "a.txt").write_text("second")
    assert (final / "a.txt").read_text() == "first"
    with pytest.raises(ValueError), staged_folder(tmp_path / "mesh" / "mesh-2") as tmp:
        (tmp / "a.txt").write_text("half")
        raise ValueError("failed")
    assert sorted(p.name for p in final.parent.iterdir()) == ["mesh-1"]


def test_fsync_path_syncs_files_and_folders_and_names_a_missing_file(tmp_path):
    (tmp_path / "f").write_bytes(b"x")
    fsync_path(tmp_path / "f")
    fsync_path(tmp_path)
    with pytest.raises(FileNotFoundError):
        fsync_path(tmp_path / "missing")
    assert is_temporary(temporary_name(tmp_path / "episode_000000.parquet"))
    assert not is_temporary(tmp_path / "episode_000000.parquet")
