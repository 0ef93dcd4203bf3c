"""Tests for lineage queries across manifests."""

from __future__ import annotations

from pathlib import Path

import pytest

from storage import ArtifactStore, Lineage, format_lineage, lineage


def _row(aid: str, kind: str, parents: list[str], **extra) -> dict:
    return {
        "id": aid,
        "kind": kind,
        "stage": f"garments.{kind}s",
        "partition": "tshirt",
        "parent_ids": parents,
        "params_json": "{}",
        "seed": None,
        "code_version": "v1",
        "content_hash": "0" * 64,
        "path": f"/store/artifacts/{kind}/{aid}",
        "size_bytes": 1,
        "run_id": None,
        **extra,
    }


@pytest.fixture
def store(tmp_path: Path) -> ArtifactStore:
    """Graph (parents above children):

    tA     tB
    |  \\  /
    mA  mAB      (mAB has parents tA and tB)
      \\ /
      mD         (diamond: tA reached via mA and via mAB)
    """
    s = ArtifactStore(tmp_path)
    s.manifest("templates").append([_row("tA", "template", []), _row("tB", "template", [], partition=None)])
    meshes = s.manifest("meshes")
    meshes.append([_row("mA", "mesh", ["tA"]), _row("mAB", "mesh", ["tA", "tB"])])
    meshes.append([_row("mD", "mesh", ["mA", "mAB"])])
    return s


def _ids(rows: list[dict]) -> list[str]:
    return [r["id"] for r in rows]


def test_chain_and_diamond(store: ArtifactStore) -> None:
    lin = lineage(store, "mD")
    assert isinstance(lin, Lineage)
    assert lin.artifact["id"] == "mD" and lin.artifact["manifest"] == "meshes"
    assert _ids(lin.ancestors) == ["mA", "mAB", "tA", "tB"]  # nearest first, tA once
    assert lin.descendants == []
    assert {r["manifest"] for r in lin.ancestors} == {"meshes", "templates"}

    up = lineage(store, "tA")
    assert up.ancestors == []
    assert _ids(up.descendants) == ["mA", "mAB", "mD"]
    assert _ids(lineage(store, "tB").descendants) == ["mAB", "mD"]


def test_missing_parent_is_reported(store: ArtifactStore) -> None:
    store.manifest("meshes").append([_row("mX", "mesh", ["t-gone"])])
    (missing,) = lineage(store, "mX").ancestors
    assert missing == {"id": "t-gone", "manifest": None, "missing": True}
    assert "t-gone" in format_lineage(lineage(store, "mX"))


def test_cycle_terminates(store: ArtifactStore) -> None:
    meshes = store.manifest("meshes")
    meshes.append([_row("c1", "mesh", ["c2"]), _row("c2", "mesh", ["c1"])])
    lin = lineage(store, "c1")
    assert _ids(lin.ancestors) == ["c2"] and _ids(lin.descendants) == ["c2"]
    assert "c2" in format_lineage(lin)


def test_format_lineage(store: ArtifactStore) -> None:
    text = format_lineage(lineage(store, "mAB"))
    lines = text.splitlines()
    assert lines[0].startswith("mAB  kind=mesh  partition=tshirt  path=/store/artifacts/mesh/mAB")
    assert lines[1] == "ancestors:"
    assert any(line.startswith("  tA  template  tshirt  ") for line in lines)
    assert any(line.startswith("  tB  template  -  ") for line in lines)
    assert lines[lines.index("descendants:") + 1].startswith("  mD  mesh  tshirt  ")

    deep = format_lineage(lineage(store, "mD")).splitlines()
    assert "    tA  template  tshirt  " in "\n".join(deep)  # depth-2 indentation
    assert any(line.strip() == "tA  (see above)" for line in deep)  # diamond shown once
    assert format_lineage(lineage(store, "tB")).splitlines()[2] == "  (none)"


def test_unknown_id_raises(store: ArtifactStore) -> None:
    with pytest.raises(KeyError, match="unknown artifact id 'nope'"):
        lineage(store, "nope")
