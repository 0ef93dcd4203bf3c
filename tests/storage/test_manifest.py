"""Tests for the append-only Parquet manifests."""

from __future__ import annotations

import threading
from datetime import datetime, timezone
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from schemas.manifests import MANIFEST_SCHEMAS, MESHES_SCHEMA, SCHEMA_VERSION, TEMPLATES_SCHEMA
from storage import ArtifactStore, Manifest, ManifestError


def _row(aid: str, **extra) -> dict:
    row = {
        "id": aid,
        "kind": "template",
        "stage": "garments.templates",
        "partition": "tshirt",
        "parent_ids": [],
        "params_json": '{"a":1}',
        "seed": 3,
        "code_version": "v1",
        "content_hash": "ab" * 32,
        "path": f"/store/artifacts/template/{aid}",
        "size_bytes": 123,
        "run_id": "run-1",
        "template_name": "tshirt",
        "category": "tops",
        "source_file": "tshirt.json",
    }
    row.update(extra)
    return row


@pytest.fixture
def manifest(tmp_path: Path) -> Manifest:
    return ArtifactStore(tmp_path).manifest("templates")


def _parts(m: Manifest) -> list[str]:
    return [Path(p).name for p in m.parts()]


def test_schemas_are_versioned() -> None:
    for schema in MANIFEST_SCHEMAS.values():
        assert schema.metadata[b"foldnet.schema_version"] == str(SCHEMA_VERSION).encode()
        assert schema.names[:2] == ["id", "kind"] and "schema_version" in schema.names
    assert MESHES_SCHEMA.field("n_faces").type == pa.int32()
    with pytest.raises(TypeError):
        MANIFEST_SCHEMAS["x"] = TEMPLATES_SCHEMA  # type: ignore[index]


def test_roundtrip_exact_schema(manifest: Manifest) -> None:
    assert manifest.append([]) == 0
    assert manifest.parts() == []
    assert manifest.read().schema.equals(TEMPLATES_SCHEMA, check_metadata=True)
    assert manifest.read().num_rows == 0

    stamp = datetime(2024, 1, 2, 3, 4, 5, 678901, tzinfo=timezone.utc)
    assert manifest.append([_row("t-1", created_at=stamp), _row("t-2", partition=None, seed=None)]) == 2
    table = manifest.read()
    assert table.schema.equals(TEMPLATES_SCHEMA, check_metadata=True)
    first, second = table.to_pylist()
    assert first["id"] == "t-1" and first["created_at"] == stamp
    assert first["schema_version"] == SCHEMA_VERSION and first["parent_ids"] == []
    assert second["partition"] is None and second["seed"] is None
    assert second["created_at"].tzinfo is not None  # filled automatically
    assert len(manifest) == 2 and manifest.ids() == {"t-1", "t-2"}
    assert manifest.get("t-2")["template_name"] == "tshirt"
    assert manifest.get("missing") is None
    assert list(manifest.to_pandas()["id"]) == ["t-1", "t-2"]
    on_disk = pq.read_schema(manifest.parts()[0])  # Parquet renames list items
    assert on_disk.names == TEMPLATES_SCHEMA.names
    assert on_disk.metadata[b"foldnet.schema_version"] == str(SCHEMA_VERSION).encode()


def test_dedupe_keeps_first_written(manifest: Manifest) -> None:
    manifest.append([_row("t-1", run_id="first"), _row("t-1", run_id="same-batch")])
    manifest.append([_row("t-2"), _row("t-1", run_id="second")])
    table = manifest.read()
    assert table.column("id").to_pylist() == ["t-1", "t-2"]
    assert manifest.get("t-1")["run_id"] == "first"
    assert len(_parts(manifest)) == 2


def test_missing_required_field_is_named(manifest: Manifest) -> None:
    row = _row("t-1")
    del row["content_hash"]
    with pytest.raises(ManifestError, match=r"'templates' row 1: required field 'content_hash' is missing"):
        manifest.append([_row("t-0"), row])
    with pytest.raises(ManifestError, match=r"row 0: required field 'stage' is null"):
        manifest.append([_row("t-2", stage=None)])
    assert manifest.parts() == []


def test_unknown_field_is_named(manifest: Manifest) -> None:
    with pytest.raises(ManifestError, match=r"'templates' row 0: unknown field\(s\) 'colour'"):
        manifest.append([_row("t-1", colour="red")])


def test_wrong_type_names_field_and_row(manifest: Manifest) -> None:
    with pytest.raises(ManifestError, match=r"row 1: field 'size_bytes'"):
        manifest.append([_row("t-1"), _row("t-2", size_bytes="big")])


def test_leftover_tmp_file_is_ignored(manifest: Manifest) -> None:
    manifest.append([_row("t-1")])
    Path(manifest.path, ".tmp-killed-writer.parquet").write_bytes(b"\x00garbage PAR1")
    assert manifest.ids() == {"t-1"}
    assert len(_parts(manifest)) == 1


def test_corrupt_part_raises_naming_file(manifest: Manifest) -> None:
    manifest.append([_row("t-1")])
    bad = Path(manifest.path, "part-20990101T000000000000Z-deadbeef.parquet")
    bad.write_bytes(b"not a parquet file at all")
    with pytest.raises(ManifestError, match=bad.name):
        manifest.read()


def test_older_part_without_nullable_column_reads_nulls(manifest: Manifest) -> None:
    old_schema = pa.schema([f for f in TEMPLATES_SCHEMA if f.name != "source_file"])
    old_row = {k: v for k, v in _row("t-old").items() if k != "source_file"}
    old_row.update(created_at=datetime.now(timezone.utc), schema_version=SCHEMA_VERSION)
    Path(manifest.path).mkdir(parents=True)
    pq.write_table(
        pa.Table.from_pylist([old_row], schema=old_schema),
        Path(manifest.path, "part-20000101T000000000000Z-00000000.parquet"),
    )
    manifest.append([_row("t-new")])
    table = manifest.read()
    assert table.schema.equals(TEMPLATES_SCHEMA, check_metadata=True)
    assert table.column("id").to_pylist() == ["t-old", "t-new"]
    assert table.column("source_file").to_pylist() == [None, "tshirt.json"]


def test_older_part_without_required_column_is_an_error(manifest: Manifest) -> None:
    schema = pa.schema([f for f in TEMPLATES_SCHEMA if f.name != "content_hash"])
    row = {k: v for k, v in _row("t-old").items() if k != "content_hash"}
    row.update(created_at=datetime.now(timezone.utc), schema_version=SCHEMA_VERSION)
    Path(manifest.path).mkdir(parents=True)
    name = "part-20000101T000000000000Z-00000000.parquet"
    pq.write_table(pa.Table.from_pylist([row], schema=schema), Path(manifest.path, name))
    with pytest.raises(ManifestError, match=f"{name}.*'content_hash'"):
        manifest.read()


def test_concurrent_append_and_read(manifest: Manifest) -> None:
    errors: list[BaseException] = []
    done = threading.Event()

    def writer() -> None:
        try:
            for i in range(50):
                manifest.append([_row(f"t-{i}")])
        except BaseException as exc:  # surfaced in the main thread
            errors.append(exc)
        finally:
            done.set()

    thread = threading.Thread(target=writer)
    thread.start()
    counts = []
    while not done.is_set():
        counts.append(manifest.read().num_rows)
    thread.join()
    counts.append(manifest.read().num_rows)
    assert errors == []
    assert counts == sorted(counts), "row count decreased during concurrent appends"
    assert counts[-1] == 50 and len(counts) > 1
    assert len(_parts(manifest)) == 50


def test_compact_keeps_content_and_first_wins(manifest: Manifest) -> None:
    manifest.append([_row("t-1", run_id="first")])
    manifest.append([_row("t-2"), _row("t-3", partition="dress")])
    manifest.append([_row("t-1", run_id="dup")])
    before = manifest.read()
    manifest.compact()
    assert len(_parts(manifest)) == 1
    after = manifest.read()
    assert after.equals(before)
    # an append after compaction still loses to the first-written row
    manifest.append([_row("t-1", run_id="late")])
    assert manifest.get("t-1")["run_id"] == "first"
    assert manifest.ids() == {"t-1", "t-2", "t-3"}


def test_filters(manifest: Manifest) -> None:
    manifest.append([_row("t-1"), _row("t-2", partition="dress"), _row("t-3", partition=None)])
    assert manifest.read({"partition": "dress"}).column("id").to_pylist() == ["t-2"]
    assert manifest.read({"partition": None}).column("id").to_pylist() == ["t-3"]
    assert manifest.read({"partition": "tshirt", "seed": 3}).column("id").to_pylist() == ["t-1"]
    assert manifest.read({"partition": "tshirt", "seed": 4}).num_rows == 0
    assert list(manifest.to_pandas({"id": "t-2"})["partition"]) == ["dress"]
    with pytest.raises(ManifestError, match="unknown column 'nope'"):
        manifest.read({"nope": 1})
    with pytest.raises(ManifestError, match="filter value 'three' for column 'seed' is not int64"):
        manifest.read({"seed": "three"})


def test_membership_filters(manifest: Manifest) -> None:
    manifest.append([_row("t-1"), _row("t-2", partition="dress")])
    manifest.append([_row("t-3", partition=None), _row("t-4", seed=4)])

    def ids(filters: dict) -> list[str]:
        return manifest.read(filters).column("id").to_pylist()

    assert ids({"id": ["t-4", "t-1", "t-9"]}) == ["t-1", "t-4"]  # the manifest's order, not the list's
    assert ids({"id": {"t-2", "t-3"}, "partition": ("dress",)}) == ["t-2"]
    assert ids({"partition": ["dress", None]}) == ["t-2", "t-3"]
    assert ids({"id": []}) == []
    assert manifest.read({"id": []}).schema.equals(TEMPLATES_SCHEMA, check_metadata=True)
    with pytest.raises(ManifestError, match="for column 'seed' is not int64"):
        manifest.read({"seed": [3, "four"]})


def test_rows_by_id_in_the_order_asked(manifest: Manifest) -> None:
    manifest.append([_row("t-1"), _row("t-2", partition="dress")])
    manifest.append([_row("t-1", run_id="retry")])
    rows = manifest.rows(["t-2", "t-1", "t-2"])
    assert [(r["id"], r["run_id"]) for r in rows] == [("t-2", "run-1"), ("t-1", "run-1"), ("t-2", "run-1")]
    assert manifest.rows([]) == []
    with pytest.raises(KeyError, match="manifest 'templates' lacks 2 of 3 id\\(s\\), e.g. t-8"):
        manifest.rows(["t-8", "t-1", "t-9"])
    with pytest.raises(TypeError):
        manifest.rows("t-1")


def test_filters_apply_to_the_first_written_row_of_each_id(manifest: Manifest) -> None:
    """A later duplicate that matches never stands in for a first row that does not (filtering deduplicated rows)."""
    manifest.append([_row("t-1", run_id="first"), _row("t-2", run_id="first")])
    manifest.append([_row("t-1", run_id="retry"), _row("t-3", run_id="retry")])
    manifest.append([_row("t-2", run_id="retry")])
    for filters in ({"run_id": "retry"}, {"run_id": ["retry"]}, {"run_id": "first"}, {"id": ["t-1", "t-3"]}, {}):
        deduped = manifest.read()
        if filters:
            mask = [all(row[k] in (v if isinstance(v, list) else [v]) for k, v in filters.items())
                    for row in deduped.to_pylist()]  # fmt: skip
            deduped = deduped.filter(pa.array(mask))
        assert manifest.read(filters).equals(deduped), filters
    assert manifest.read({"run_id": "retry"}).column("id").to_pylist() == ["t-3"]
    manifest.compact()
    assert manifest.read({"run_id": "first"}).column("id").to_pylist() == ["t-1", "t-2"]


def test_reads_survive_concurrent_compaction(manifest: Manifest) -> None:
    errors: list[BaseException] = []
    done = threading.Event()

    def writer() -> None:
        try:
            for i in range(30):
                manifest.append([_row(f"t-{i}")])
                if i % 5 == 4:
                    manifest.compact()
        except BaseException as exc:
            errors.append(exc)
        finally:
            done.set()

    thread = threading.Thread(target=writer)
    thread.start()
    counts = []
    while not done.is_set():
        counts.append(len(manifest.ids()))
    thread.join()
    assert errors == []
    assert counts == sorted(counts)
    assert manifest.ids() == {f"t-{i}" for i in range(30)}
    assert len(_parts(manifest)) == 1
