"""Append-only Parquet manifests, crash-safe and deduplicated by artifact id.

A manifest is a directory of immutable ``part-<UTC time>-<uuid8>.parquet``
files.  Writers never modify a part: each append writes a new one under a
``.tmp-`` name and renames it into place, so a reader sees either the whole
part or nothing, and a writer killed mid-write leaves only a ``.tmp-`` file
that readers ignore.  Because the same recipe always yields the same id, a
retried stage may append a row twice; readers keep the first one written
(parts sort by name, and names sort by time).
"""

from __future__ import annotations

import os
import posixpath
import re
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from itertools import accumulate
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
from fsspec import AbstractFileSystem
from fsspec.implementations.local import LocalFileSystem

from schemas.manifests import SCHEMA_VERSION
from storage.atomic import atomic_path

_PART_GLOB = re.compile(r"^part-.*\.parquet$")
_PART_TIME = re.compile(r"^part-(\d{8}T\d{12}Z)-[0-9a-f]{8}\.parquet$")
_TIME_FORMAT = "%Y%m%dT%H%M%S%fZ"
_ROW_INDEX = "__foldnet_row"
_MAX_LISTINGS = 20


class ManifestError(ValueError):
    """A manifest row or part file does not match the manifest's schema."""


def align_to_schema(table: pa.Table, schema: pa.Schema, source: str) -> pa.Table:
    """Return ``table`` with exactly ``schema``'s columns, types and metadata.

    Parts written before a nullable column existed get that column as nulls;
    columns no longer in the schema are dropped.  A missing or null-holding
    non-nullable column is an error naming ``source`` (the part file).
    """
    columns: list[pa.ChunkedArray | pa.Array] = []
    for field in schema:
        if field.name not in table.column_names:
            if not field.nullable:
                raise ManifestError(f"{source}: required column {field.name!r} is missing")
            columns.append(pa.nulls(table.num_rows, type=field.type))
            continue
        column = table.column(field.name)
        if not column.type.equals(field.type):
            try:
                column = column.cast(field.type)
            except (pa.ArrowInvalid, pa.ArrowNotImplementedError) as exc:
                raise ManifestError(
                    f"{source}: column {field.name!r} has type {column.type}, cannot cast to {field.type}: {exc}"
                ) from exc
        if not field.nullable and column.null_count:
            raise ManifestError(f"{source}: required column {field.name!r} holds {column.null_count} null value(s)")
        columns.append(column)
    return pa.Table.from_arrays(columns, schema=schema)


class Manifest:
    """One named manifest: a directory of Parquet parts sharing ``schema``."""

    def __init__(self, fs: AbstractFileSystem, path: str, schema: pa.Schema, name: str) -> None:
        self.fs = fs
        self.schema = schema
        self.name = name
        self._local = isinstance(fs, LocalFileSystem)
        if self._local:  # os-level writes below need a plain absolute path
            path = os.path.abspath(path.removeprefix("file://"))
        self.path = path.rstrip("/")

    def __repr__(self) -> str:
        return f"Manifest(name={self.name!r}, path={self.path!r})"

    # ------------------------------------------------------------------ write

    def append(self, rows: Sequence[Mapping[str, Any]]) -> int:
        """Validate ``rows`` and write them as one new immutable part.

        ``schema_version`` and ``created_at`` are filled in when absent.
        Returns the number of rows written (0, writing nothing, for no rows).
        """
        if not rows:
            return 0
        table = self._to_table([self._complete(i, row) for i, row in enumerate(rows)])
        self._write_part(table, self._next_part_name())
        return table.num_rows

    def _complete(self, index: int, row: Mapping[str, Any]) -> dict[str, Any]:
        """Check one row against the schema and fill the automatic fields."""
        where = f"manifest {self.name!r} row {index}"
        if not isinstance(row, Mapping):
            raise ManifestError(f"{where}: expected a mapping, got {type(row).__name__}")
        unknown = sorted(set(row) - set(self.schema.names))
        if unknown:
            raise ManifestError(f"{where}: unknown field(s) {', '.join(map(repr, unknown))}")
        out = dict(row)
        if out.get("schema_version") is None and "schema_version" in self.schema.names:
            out["schema_version"] = SCHEMA_VERSION
        if out.get("created_at") is None and "created_at" in self.schema.names:
            out["created_at"] = datetime.now(timezone.utc)
        for field in self.schema:
            if not field.nullable and out.get(field.name) is None:
                state = "is null" if field.name in out else "is missing"
                raise ManifestError(f"{where}: required field {field.name!r} {state}")
        return out

    def _to_table(self, rows: list[dict[str, Any]]) -> pa.Table:
        """Build a table with exactly the schema, naming the bad field on failure."""
        arrays = []
        for field in self.schema:
            values = [row.get(field.name) for row in rows]
            try:
                arrays.append(pa.array(values, type=field.type))
            except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError, OverflowError) as exc:
                index = self._first_bad_value(values, field.type)
                raise ManifestError(
                    f"manifest {self.name!r} row {index}: field {field.name!r} "
                    f"value {values[index]!r} is not {field.type}: {exc}"
                ) from exc
        return pa.Table.from_arrays(arrays, schema=self.schema)

    @staticmethod
    def _first_bad_value(values: list[Any], type_: pa.DataType) -> int:
        for index, value in enumerate(values):
            try:
                pa.array([value], type=type_)
            except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError, OverflowError):
                return index
        return 0

    def _next_part_name(self, before_existing: bool = False) -> str:
        """A part name sorting after (or, for compaction, before) every part.

        Using the clock alone could reorder parts when it steps backwards or
        two appends share a microsecond; anchoring to the existing names keeps
        "sorted by name" equal to "order written" for a single writer.
        """
        times = [
            datetime.strptime(m.group(1), _TIME_FORMAT).replace(tzinfo=timezone.utc)
            for m in (_PART_TIME.match(posixpath.basename(p)) for p in self.parts())
            if m
        ]
        step = timedelta(microseconds=1)
        if before_existing:
            stamp = min(times) - step if times else datetime.now(timezone.utc)
        else:
            stamp = datetime.now(timezone.utc)
            if times and stamp <= max(times):
                stamp = max(times) + step
        return f"part-{stamp.strftime(_TIME_FORMAT)}-{uuid.uuid4().hex[:8]}.parquet"

    def _write_part(self, table: pa.Table, part_name: str) -> str:
        """Write ``table`` under a ``.tmp-`` name, then rename it to ``part_name``."""
        self.fs.makedirs(self.path, exist_ok=True)
        tmp = f"{self.path}/.tmp-{uuid.uuid4().hex}.parquet"
        final = f"{self.path}/{part_name}"
        if self._local:
            with atomic_path(final, tmp=tmp) as staged, open(staged, "wb") as fh:
                pq.write_table(table, fh)
            return final
        try:
            with self.fs.open(tmp, "wb") as fh:
                pq.write_table(table, fh)
            self.fs.mv(tmp, final)
        except BaseException:
            try:
                self.fs.rm(tmp)
            except (FileNotFoundError, OSError):
                pass
            raise
        return final

    # ------------------------------------------------------------------- read

    def parts(self) -> list[str]:
        """Paths of the committed part files, oldest first."""
        try:
            self.fs.invalidate_cache(self.path)
            entries = self.fs.ls(self.path, detail=False)
        except FileNotFoundError:
            return []
        parts = [p for p in entries if _PART_GLOB.match(posixpath.basename(p))]
        return sorted(parts, key=posixpath.basename)

    def read(self, filters: Mapping[str, Any] | None = None) -> pa.Table:
        """All current rows (first-written per id), optionally filtered, in the order written.

        ``filters`` maps a column to a value (rows equal to it), to None (rows where it is null) or to a list,
        tuple or set of values (rows equal to any of them; ``[]`` matches nothing); every entry must hold. Each
        part is filtered in Arrow as it is read, so a selective read of a large manifest keeps only its matches
        and the id column in memory. The result is that of filtering the deduplicated rows: a later duplicate of
        an id never stands in for a first-written row that does not match.

        A compaction may delete a part between listing and reading it.  The
        read then lists again and reads only the parts it has not read yet:
        the rows of a vanished part live on in the compacted part that
        replaced it, so the union never loses rows and row counts never
        decrease.  Parts already read are kept, which is harmless because
        content is immutable and duplicates are dropped.
        """
        condition = self._condition(filters) if filters else None
        done: dict[str, pa.Table | _Matches] = {}
        for _ in range(_MAX_LISTINGS):
            try:
                for part in self.parts():
                    if part not in done:
                        table = self._read_part(part)
                        done[part] = table if condition is None else _Matches.of(table, condition)
                break
            except FileNotFoundError:
                continue
        else:
            raise ManifestError(
                f"manifest {self.name!r}: parts kept vanishing during "
                f"{_MAX_LISTINGS} listings of {self.path}; is compaction running in a loop?"
            )
        ordered = [done[p] for p in sorted(done, key=posixpath.basename)]
        return self._combine(ordered) if condition is None else self._combine_matches(ordered)

    def _read_parts(self, parts: Sequence[str]) -> pa.Table:
        return self._combine([self._read_part(p) for p in parts])

    def _combine(self, tables: Sequence[pa.Table]) -> pa.Table:
        if not tables:
            return self.schema.empty_table()
        return _dedupe_first(pa.concat_tables(tables))

    def _combine_matches(self, parts: Sequence[_Matches]) -> pa.Table:
        """The matching rows of ``parts`` (in order) that are the first-written row of their id."""
        if not parts:
            return self.schema.empty_table()
        rows = pa.concat_tables([p.rows for p in parts])
        ids = pa.chunked_array([chunk for p in parts for chunk in p.ids.chunks], type=pa.string())
        if rows.num_rows == 0 or pc.count_distinct(ids).as_py() == len(ids):
            return rows
        offsets = accumulate((len(p.ids) for p in parts[:-1]), initial=0)
        positions = pa.chunked_array([pc.add(p.positions, o) for p, o in zip(parts, offsets)], type=pa.int64())
        return rows.filter(pc.is_in(positions, value_set=_first_positions(ids)))

    def _read_part(self, part: str) -> pa.Table:
        """Read one part aligned to the schema; FileNotFoundError passes through."""
        try:
            with self.fs.open(part, "rb") as fh:
                # Single-threaded: parts are small, and Arrow's reader threads intermittently aborted short
                # processes at exit ("terminate called without an active exception", 1 run in 10-20 of
                # `foldnet lineage`; 0 in 80 without them).
                raw = pq.read_table(fh, use_threads=False)
        except FileNotFoundError:
            raise
        except Exception as exc:  # corrupt parts must never be skipped silently
            raise ManifestError(f"manifest {self.name!r}: cannot read part file {part}: {exc}") from exc
        return align_to_schema(raw, self.schema, part)

    def _condition(self, filters: Mapping[str, Any]) -> pc.Expression:
        """``filters`` (see ``read``) as one Arrow expression, each value checked against its column's type."""
        condition = None
        for column, value in filters.items():
            if column not in self.schema.names:
                raise ManifestError(f"manifest {self.name!r}: cannot filter on unknown column {column!r}")
            field_type = self.schema.field(column).type
            try:
                if value is None:
                    cond = pc.field(column).is_null()
                elif isinstance(value, (list, tuple, set, frozenset)):
                    cond = pc.field(column).isin(pa.array(list(value), type=field_type))
                else:
                    cond = pc.field(column) == pa.scalar(value, type=field_type)
            except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError, OverflowError) as exc:
                raise ManifestError(
                    f"manifest {self.name!r}: filter value {value!r} for column {column!r} is not {field_type}"
                ) from exc
            condition = cond if condition is None else condition & cond
        return condition

    def to_pandas(self, filters: Mapping[str, Any] | None = None) -> pd.DataFrame:
        """``read(filters)`` as a DataFrame."""
        return self.read(filters).to_pandas()

    def get(self, artifact_id: str) -> dict[str, Any] | None:
        """The row for ``artifact_id``, or None when it was never recorded."""
        rows = self.read({"id": artifact_id}).to_pylist()
        return rows[0] if rows else None

    def rows(self, ids: Sequence[str]) -> list[dict[str, Any]]:
        """The rows of ``ids`` in that order (an id may repeat), read with an ``id`` filter.

        KeyError names how many were never recorded, and one of them."""
        if isinstance(ids, str):
            raise TypeError("Manifest.rows: ids must be a sequence of ids, not a str")
        found = {row["id"]: row for row in self.read({"id": list(ids)}).to_pylist()}
        missing = [i for i in ids if i not in found]
        if missing:
            raise KeyError(f"manifest {self.name!r} lacks {len(missing)} of {len(ids)} id(s), e.g. {missing[0]}")
        return [found[i] for i in ids]

    def ids(self) -> set[str]:
        """Ids of every recorded artifact."""
        return set(self.read().column("id").to_pylist())

    def __len__(self) -> int:
        return self.read().num_rows

    # ---------------------------------------------------------------- compact

    def compact(self) -> None:
        """Rewrite the current rows into one part and delete the old parts.

        The new part is named to sort *before* the parts it replaces, so a
        part appended concurrently (sorting after) cannot overtake the rows
        that were first before compaction.  Readers stay correct throughout:
        the new part appears atomically and duplicates are dropped on read;
        a part deleted between a reader's listing and its read is handled by
        the re-list in ``read``.  Run at most one compaction at a time.
        """
        old = self.parts()
        if len(old) <= 1:
            return
        table = self._read_parts(old)
        self._write_part(table, self._next_part_name(before_existing=True))
        for part in old:
            try:
                self.fs.rm(part)
            except FileNotFoundError:
                pass


def _dedupe_first(table: pa.Table) -> pa.Table:
    """Keep the first row of each id, preserving the original row order."""
    if table.num_rows == 0 or pc.count_distinct(table.column("id")).as_py() == table.num_rows:
        return table
    firsts = _first_positions(table.column("id"))
    return table.take(pc.take(firsts, pc.sort_indices(firsts)))


def _first_positions(ids: pa.ChunkedArray) -> pa.Array:
    """The position of each distinct id's first occurrence in ``ids`` (in no particular order)."""
    indexed = pa.table({"id": ids, _ROW_INDEX: pa.array(range(len(ids)), type=pa.int64())})
    return indexed.group_by("id", use_threads=False).aggregate([(_ROW_INDEX, "min")]).column(f"{_ROW_INDEX}_min")


@dataclass(frozen=True)
class _Matches:
    """One part read with a filter: its matching rows, their positions in the part, and every id in the part
    (which the read needs to tell first-written rows from later duplicates)."""

    rows: pa.Table
    positions: pa.ChunkedArray
    ids: pa.ChunkedArray

    @classmethod
    def of(cls, table: pa.Table, condition: pc.Expression) -> _Matches:
        numbered = table.append_column(_ROW_INDEX, pa.array(range(table.num_rows), type=pa.int64()))
        matched = numbered.filter(condition)
        return cls(matched.drop_columns([_ROW_INDEX]), matched.column(_ROW_INDEX), table.column("id"))
