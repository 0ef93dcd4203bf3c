from pathlib import Path

import pytest

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest, garment_seed, generate_meshes
from stages.garments.verify import verify_mesh_rows
from storage import ArtifactStore, lineage

VEST = DEFAULT_TEMPLATES_DIR / "vest.yaml"


@pytest.fixture
def store(tmp_path) -> ArtifactStore:
    return ArtifactStore(tmp_path / "data")


def test_mesh_set_is_recorded_with_provenance(store):
    result = generate_meshes(store, MeshSetRequest(VEST, count=3, seed=4, partition="vest", run_id="r1"))
    rows = store.manifest("meshes").read().to_pylist()
    assert [r["id"] for r in rows] == [r["id"] for r in result.mesh_rows]
    template_id = result.template_row["id"]
    for index, row in enumerate(rows):
        assert row["parent_ids"] == [template_id]
        assert row["seed"] == garment_seed(4, index)
        assert row["partition"] == "vest" and row["run_id"] == "r1" and row["valid"]
        assert row["code_version"] and len(row["content_hash"]) == 64 and row["size_bytes"] > 0
        files = {p.name for p in Path(row["path"]).iterdir()}
        assert files == {"mesh.obj", "sim.obj", "mesh.npz", "garment.json", "preview.png"}
        assert row["self_intersecting_pairs"] == 0
    assert result.grid_png.startswith(b"\x89PNG")
    # the template is snapshotted, so lineage survives later edits of the file
    assert (Path(result.template_row["path"]) / "template.yaml").read_bytes() == VEST.read_bytes()
    lin = lineage(store, rows[0]["id"])
    assert [a["id"] for a in lin.ancestors] == [template_id]
    assert {d["id"] for d in lineage(store, template_id).descendants} == {r["id"] for r in rows}


def test_rerun_is_idempotent(store):
    first = generate_meshes(store, MeshSetRequest(VEST, count=3, previews=False))
    second = generate_meshes(store, MeshSetRequest(VEST, count=3, previews=False))
    assert [r["id"] for r in first.mesh_rows] == [r["id"] for r in second.mesh_rows]
    assert first.digest() == second.digest()
    assert len(store.manifest("meshes")) == 3 and len(store.manifest("templates")) == 1
    other = generate_meshes(store, MeshSetRequest(VEST, count=3, seed=1, previews=False))
    assert not {r["id"] for r in other.mesh_rows} & {r["id"] for r in first.mesh_rows}


def test_crash_before_recording_is_recovered(store, monkeypatch):
    import stages.garments.generate as generate

    calls = {"n": 0}
    real = generate.check_mesh

    def failing(mesh):
        calls["n"] += 1
        if calls["n"] == 3:
            raise RuntimeError("killed")
        return real(mesh)

    monkeypatch.setattr(generate, "check_mesh", failing)
    with pytest.raises(RuntimeError):
        generate_meshes(store, MeshSetRequest(VEST, count=4, previews=False))
    monkeypatch.setattr(generate, "check_mesh", real)
    result = generate_meshes(store, MeshSetRequest(VEST, count=4, previews=False))
    assert len(store.manifest("meshes")) == 4 and all(r["valid"] for r in result.mesh_rows)
    assert not list((Path(store.root) / "artifacts" / "mesh").glob(".tmp-*"))


def test_verify_detects_changed_files(store):
    result = generate_meshes(store, MeshSetRequest(VEST, count=2, previews=False))
    assert verify_mesh_rows(store, result.mesh_rows) == {}
    victim = result.mesh_rows[1]
    (Path(victim["path"]) / "garment.json").write_text("{}")
    assert verify_mesh_rows(store, result.mesh_rows) == {victim["id"]: "content hash differs from the manifest"}


def test_memory_store_works_end_to_end():
    store = ArtifactStore("memory://foldnet-test-generate")
    result = generate_meshes(store, MeshSetRequest(VEST, count=2, previews=False))
    assert len(store.manifest("meshes")) == 2
    assert verify_mesh_rows(store, result.mesh_rows) == {}
