"""Provenance queries over every manifest of a store.

Lineage is reconstructed from ``parent_ids`` alone, so it works across
manifests and needs no separate graph database.  The walk is breadth-first
(nearest relatives first) and tracks visited ids, so diamonds are listed once
and a corrupt, cyclic parent graph cannot loop forever.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from storage.store import ArtifactStore


@dataclass(frozen=True)
class Lineage:
    """An artifact with its ancestors and descendants, nearest first.

    Each dict is a manifest row plus ``"manifest"`` (the manifest's name).  A
    parent id recorded in a row but present in no manifest appears among the
    ancestors as ``{"id": ..., "manifest": None, "missing": True}`` so broken
    provenance is visible rather than silently cut off.
    """

    artifact: dict[str, Any]
    ancestors: list[dict[str, Any]]
    descendants: list[dict[str, Any]]


def _index(store: ArtifactStore) -> tuple[dict[str, dict[str, Any]], dict[str, list[str]]]:
    """Rows by id and child ids by parent id, over all manifests."""
    by_id: dict[str, dict[str, Any]] = {}
    children: dict[str, list[str]] = {}
    for name in store.manifest_names():
        for row in store.manifest(name).read().to_pylist():
            if row["id"] in by_id:  # same id in two manifests: keep the first seen
                continue
            by_id[row["id"]] = {**row, "manifest": name}
            for parent in row["parent_ids"]:
                children.setdefault(parent, []).append(row["id"])
    return by_id, children


def _bfs(start: str, neighbours: Mapping[str, Iterable[str]]) -> list[str]:
    """Ids reachable from ``start`` in breadth-first order, excluding ``start``."""
    seen = {start}
    order: list[str] = []
    queue = deque([start])
    while queue:
        for nxt in neighbours.get(queue.popleft(), ()):
            if nxt not in seen:
                seen.add(nxt)
                order.append(nxt)
                queue.append(nxt)
    return order


def lineage(store: ArtifactStore, artifact_id: str) -> Lineage:
    """Ancestors and descendants of ``artifact_id`` across the store's manifests."""
    by_id, children = _index(store)
    if artifact_id not in by_id:
        raise KeyError(f"unknown artifact id {artifact_id!r} (not in any manifest of {store.root})")
    parents = {aid: row["parent_ids"] for aid, row in by_id.items()}

    def row_of(aid: str) -> dict[str, Any]:
        return by_id.get(aid) or {"id": aid, "manifest": None, "missing": True}

    return Lineage(
        artifact=by_id[artifact_id],
        ancestors=[row_of(a) for a in _bfs(artifact_id, parents)],
        descendants=[by_id[d] for d in _bfs(artifact_id, children)],
    )


def _line(row: Mapping[str, Any], depth: int) -> str:
    created = row.get("created_at")
    fields = [
        row["id"],
        row.get("kind") or "?",
        row.get("partition") or "-",
        created.isoformat() if created is not None else ("(missing)" if row.get("missing") else "-"),
    ]
    return "  " * depth + "  ".join(fields)


def _tree(
    roots: Iterable[str],
    neighbours: Mapping[str, list[str]],
    rows: Mapping[str, Mapping[str, Any]],
) -> list[str]:
    """Depth-indented tree; an id already printed is shown once more as a reference."""
    lines: list[str] = []
    printed: set[str] = set()

    def visit(aid: str, depth: int) -> None:
        if aid in printed:
            lines.append("  " * depth + f"{aid}  (see above)")
            return
        printed.add(aid)
        lines.append(_line(rows[aid], depth))
        for nxt in neighbours.get(aid, []):
            if nxt in rows:
                visit(nxt, depth + 1)

    for root in roots:
        if root in rows:
            visit(root, 1)
    return lines or ["  (none)"]


def format_lineage(lin: Lineage) -> str:
    """Human-readable lineage: the artifact, then ancestor and descendant trees."""
    art = lin.artifact
    head = f"{art['id']}  kind={art.get('kind')}  partition={art.get('partition') or '-'}  path={art.get('path')}"
    up_rows = {r["id"]: r for r in lin.ancestors}
    up = {aid: list(r.get("parent_ids") or []) for aid, r in up_rows.items()}
    down_rows = {r["id"]: r for r in lin.descendants}
    down: dict[str, list[str]] = {}
    for row in lin.descendants:
        for parent in row.get("parent_ids") or []:
            down.setdefault(parent, []).append(row["id"])
    return "\n".join(
        [
            head,
            "ancestors:",
            *_tree(art.get("parent_ids") or [], up, up_rows),
            "descendants:",
            *_tree(down.get(art["id"], []), down, down_rows),
        ]
    )
