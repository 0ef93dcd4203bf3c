"""Tests for ids, canonical JSON, content hashing and atomic artifact writes."""

from __future__ import annotations

import os
import uuid
from pathlib import Path

import numpy as np
import pytest

from storage import ArtifactStore, artifact_id, canonical_json, content_hash

RECIPE = dict(
    kind="mesh",
    parent_ids=["template-aaaa", "template-bbbb"],
    params={"resolution": 0.01, "smooth": True},
    seed=7,
    code_version="v1",
)


def _row(aid: str) -> dict:
    return {
        "id": aid,
        "kind": "template",
        "stage": "garments.templates",
        "partition": None,
        "parent_ids": [],
        "params_json": "{}",
        "seed": None,
        "code_version": "v1",
        "content_hash": "0" * 64,
        "path": f"/x/{aid}",
        "size_bytes": 1,
        "run_id": None,
    }


# ------------------------------------------------------------ canonical_json


def test_canonical_json_sorts_keys_and_drops_whitespace() -> None:
    assert canonical_json({"b": 1, "a": {"d": 2, "c": (1, 2)}}) == '{"a":{"c":[1,2],"d":2},"b":1}'
    assert canonical_json({"a": 1, "b": 2}) == canonical_json({"b": 2, "a": 1})


def test_canonical_json_converts_numpy() -> None:
    value = {
        "i": np.int64(3),
        "f": np.float64(0.1),
        "b": np.bool_(True),
        "arr": np.array([[1, 2], [3, 4]], dtype=np.int32),
    }
    assert canonical_json(value) == '{"arr":[[1,2],[3,4]],"b":true,"f":0.1,"i":3}'


def test_canonical_json_floats_are_repr_stable() -> None:
    assert canonical_json([0.1 + 0.2, 1.0, 1e-300]) == "[0.30000000000000004,1.0,1e-300]"


def test_canonical_json_names_offending_key() -> None:
    with pytest.raises(TypeError, match=r"\$\.outer\.bad"):
        canonical_json({"outer": {"bad": object()}})
    with pytest.raises(TypeError, match=r"\$\.xs\[1\]"):
        canonical_json({"xs": [1, {2, 3}]})
    with pytest.raises(TypeError, match="keys must be str"):
        canonical_json({1: "a"})
    with pytest.raises(ValueError, match=r"\$\.x"):
        canonical_json({"x": float("nan")})


# --------------------------------------------------------------- artifact_id


def test_artifact_id_is_deterministic_and_shaped() -> None:
    aid = artifact_id(**RECIPE)
    assert aid == artifact_id(**RECIPE)
    prefix, digest = aid.split("-")
    assert prefix == "mesh" and len(digest) == 16 and int(digest, 16) >= 0


def test_artifact_id_ignores_parent_order_and_param_key_order() -> None:
    swapped = dict(
        RECIPE,
        parent_ids=list(reversed(RECIPE["parent_ids"])),
        params={"smooth": True, "resolution": 0.01},
    )
    assert artifact_id(**swapped) == artifact_id(**RECIPE)


@pytest.mark.parametrize(
    "change",
    [
        {"kind": "sim"},
        {"parent_ids": ["template-aaaa"]},
        {"params": {"resolution": 0.02, "smooth": True}},
        {"seed": 8},
        {"seed": None},
        {"code_version": "v2"},
    ],
)
def test_artifact_id_changes_with_each_input(change: dict) -> None:
    digest = artifact_id(**RECIPE).rsplit("-", 1)[1]
    assert artifact_id(**dict(RECIPE, **change)).rsplit("-", 1)[1] != digest  # hash, not just prefix


def test_artifact_id_rejects_str_parents() -> None:
    with pytest.raises(TypeError, match="parent_ids"):
        artifact_id("mesh", "template-aaaa", {}, None, "v1")


# -------------------------------------------------------------- content_hash


def test_content_hash_changes_when_a_byte_changes(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    d = tmp_path / "art"
    (d / "sub").mkdir(parents=True)
    (d / "a.bin").write_bytes(b"hello")
    (d / "sub" / "b.bin").write_bytes(b"world!")
    digest, size = content_hash(store.fs, str(d))
    assert size == 11
    assert content_hash(store.fs, str(d)) == (digest, size)
    (d / "sub" / "b.bin").write_bytes(b"world?")
    assert content_hash(store.fs, str(d))[0] != digest
    (d / "sub" / "b.bin").write_bytes(b"world!")
    assert content_hash(store.fs, str(d))[0] == digest
    (d / "sub" / "b.bin").rename(d / "sub" / "c.bin")
    assert content_hash(store.fs, str(d))[0] != digest


def test_content_hash_single_file(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    (tmp_path / "f").write_bytes(b"abc")
    digest, size = content_hash(store.fs, str(tmp_path / "f"))
    assert size == 3 and len(digest) == 64


# ------------------------------------------------------------- ArtifactStore


def _leftovers(path: Path) -> list[str]:
    return [p.name for p in path.iterdir() if p.name.startswith(".tmp-")]


def test_root_is_absolute_and_paths_are_layout(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    store = ArtifactStore("rel")
    assert store.root == str(tmp_path / "rel")
    assert store.artifact_path("mesh", "mesh-1") == f"{tmp_path}/rel/artifacts/mesh/mesh-1"
    assert store.local_path(store.artifact_path("mesh", "mesh-1")) == tmp_path / "rel/artifacts/mesh/mesh-1"
    assert ArtifactStore(f"file://{tmp_path}").root == str(tmp_path)
    with pytest.raises(ValueError, match="artifact id"):
        store.artifact_path("mesh", "../escape")


def test_write_artifact_commits_on_success(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    assert not store.exists("mesh", "mesh-1")
    with store.write_artifact("mesh", "mesh-1") as d:
        assert d.name.startswith(".tmp-")
        (d / "mesh.obj").write_text("v 0 0 0\n")
        (d / "meta").mkdir()
        (d / "meta" / "info.json").write_text("{}")
        final = Path(store.artifact_path("mesh", "mesh-1"))
        assert not final.exists()  # nothing visible before commit
    assert store.exists("mesh", "mesh-1")
    assert (final / "mesh.obj").read_text() == "v 0 0 0\n"
    assert (final / "meta" / "info.json").read_text() == "{}"
    assert _leftovers(final.parent) == []


def test_write_artifact_exception_leaves_nothing(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    with pytest.raises(RuntimeError, match="boom"):
        with store.write_artifact("mesh", "mesh-1") as d:
            (d / "partial.obj").write_text("v")
            raise RuntimeError("boom")
    final = Path(store.artifact_path("mesh", "mesh-1"))
    assert not final.exists()
    assert not store.exists("mesh", "mesh-1")
    assert _leftovers(final.parent) == []


def test_write_artifact_keeps_existing(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    with store.write_artifact("mesh", "mesh-1") as d:
        (d / "f").write_text("first")
    with store.write_artifact("mesh", "mesh-1") as d:
        (d / "f").write_text("second")
        (d / "extra").write_text("x")
    final = Path(store.artifact_path("mesh", "mesh-1"))
    assert (final / "f").read_text() == "first"
    assert sorted(os.listdir(final)) == ["f"]
    assert _leftovers(final.parent) == []


def test_manifest_lookup(tmp_path: Path) -> None:
    store = ArtifactStore(tmp_path)
    with pytest.raises(KeyError, match="templates"):
        store.manifest("nope")
    assert store.manifest_names() == []
    store.manifest("templates").append([_row("t-1")])
    assert store.manifest_names() == ["templates"]
    assert store.manifest("templates").path == f"{tmp_path}/manifests/templates"


def test_memory_store_artifacts_and_manifests(tmp_path: Path) -> None:
    store = ArtifactStore(f"memory://foldnet-test-{uuid.uuid4().hex}")
    try:
        assert store.root.startswith("memory://")
        assert store.local_path(store.artifact_path("mesh", "mesh-1")) is None
        with store.write_artifact("mesh", "mesh-1") as d:
            (d / "mesh.obj").write_bytes(b"v 1 2 3\n")
            (d / "sub").mkdir()
            (d / "sub" / "x.bin").write_bytes(b"\x00\x01")
        assert store.exists("mesh", "mesh-1")
        digest, size = content_hash(store.fs, store.artifact_path("mesh", "mesh-1"))
        local = ArtifactStore(tmp_path)
        with local.write_artifact("mesh", "mesh-1") as d:
            (d / "mesh.obj").write_bytes(b"v 1 2 3\n")
            (d / "sub").mkdir()
            (d / "sub" / "x.bin").write_bytes(b"\x00\x01")
        assert content_hash(local.fs, local.artifact_path("mesh", "mesh-1")) == (digest, size)
        assert size == 10

        with pytest.raises(RuntimeError):
            with store.write_artifact("mesh", "mesh-2") as d:
                (d / "mesh.obj").write_bytes(b"partial")
                raise RuntimeError("fail")
        assert not store.exists("mesh", "mesh-2")
        leftovers = [p for p in store.fs.find(store.root) if ".tmp-" in p]
        assert leftovers == []

        manifest = store.manifest("templates")
        assert manifest.append([_row("t-1"), _row("t-2")]) == 2
        assert manifest.append([_row("t-1")]) == 1
        assert sorted(manifest.read().column("id").to_pylist()) == ["t-1", "t-2"]
        assert store.manifest_names() == ["templates"]
    finally:
        store.fs.rm(store.root, recursive=True)
