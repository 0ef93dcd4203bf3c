"""open3d's mesh checks: an independent second opinion beside our own, on the welded mesh.

Our validity checks prove manifoldness and separated layers from how the mesh is built; open3d knows nothing of
that and tests the triangles as given, so the two agreeing is evidence that neither is wrong. open3d is imported
on first use: its import takes seconds, which a command that checks no mesh should not pay.

open3d's self-intersection search tries every pair of triangles (0.1-0.3 s for a 4-7K-face garment, ten times
synthesis and our checks together), so it is given the mesh block by block: the triangles near one cell of an xy
grid at a time. Its test decides every pair; the blocks only leave out pairs too far apart to touch.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import open3d

_BLOCKED_FROM_FACES = 1000  # below this one all-pairs call is as quick as the blocks
_CELL_PER_REACH = 2.0  # cell side / reach: the fewest pair tests (a block holds (1 + 2 / c)^2 cells of triangles)


@dataclass(frozen=True)
class Open3dReport:
    """What open3d says of a mesh."""

    edge_manifold: bool  # every edge in one or two triangles (open edges allowed: the openings)
    vertex_manifold: bool  # every vertex's triangles form one fan
    open_edges: np.ndarray  # (k, 2) sorted vertex ids of the edges in exactly one triangle
    self_intersecting_pairs: np.ndarray  # (k, 2) triangle ids that intersect and share no vertex


def open3d_mesh(vertices_m: np.ndarray, faces: np.ndarray) -> open3d.geometry.TriangleMesh:
    """An open3d triangle mesh of these arrays, vertex and face order kept."""
    import open3d as o3d

    return o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(np.asarray(vertices_m, dtype=np.float64)),
        o3d.utility.Vector3iVector(np.asarray(faces, dtype=np.int32)),
    )


def _open3d_pairs(vertices_m: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """open3d's intersecting pairs among ``faces``, as (k, 2) rows into ``faces``."""
    found = open3d_mesh(vertices_m, faces).get_self_intersecting_triangles()
    return np.asarray(found, dtype=np.int64).reshape(-1, 2)


def self_intersecting_pairs(vertices_m: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(k, 2) sorted ids of the triangle pairs that intersect, by open3d's test (it skips pairs sharing a vertex:
    neighbours touch), each pair once.

    Why the blocks miss nothing: two triangles that meet share a point within ``r`` of both centres (``r``: the
    largest centre-to-corner distance), so their centres lie within ``2 r``; the block of a cell holds every
    triangle whose centre is within ``2 r`` of the cell in xy, so the pair is in the block of either's cell."""
    vertices_m, faces = np.asarray(vertices_m, dtype=np.float64), np.asarray(faces, dtype=np.int64)
    if len(faces) < _BLOCKED_FROM_FACES or not np.isfinite(vertices_m).all():
        return _unique_pairs(_open3d_pairs(vertices_m, faces))
    corners = vertices_m[faces]
    centres = corners.mean(axis=1)
    reach_m = 2 * float(np.linalg.norm(corners - centres[:, None], axis=2).max())
    if reach_m == 0:  # every triangle a point: no grid to make
        return _unique_pairs(_open3d_pairs(vertices_m, faces))
    cell_m = _CELL_PER_REACH * reach_m
    origin = centres[:, :2].min(axis=0)
    cells = np.floor((centres[:, :2] - origin) / cell_m).astype(np.int64)
    found = []
    for cell in np.unique(cells, axis=0):
        lo = origin + cell * cell_m - reach_m
        block = np.flatnonzero(((centres[:, :2] >= lo) & (centres[:, :2] <= lo + cell_m + 2 * reach_m)).all(axis=1))
        found.append(block[_open3d_pairs(vertices_m, faces[block])])
    return _unique_pairs(np.concatenate(found))


def _unique_pairs(pairs: np.ndarray) -> np.ndarray:
    return np.unique(np.sort(pairs.reshape(-1, 2), axis=1), axis=0)


def open_edges(mesh: open3d.geometry.TriangleMesh) -> np.ndarray:
    """(k, 2) sorted vertex ids of the edges in exactly one triangle. open3d lists the edges not in exactly two
    triangles; on an edge-manifold mesh those are the open ones."""
    edges = np.asarray(mesh.get_non_manifold_edges(allow_boundary_edges=False), dtype=np.int64).reshape(-1, 2)
    return np.unique(np.sort(edges, axis=1), axis=0)


def open3d_report(vertices_m: np.ndarray, faces: np.ndarray) -> Open3dReport:
    """Manifoldness, open edges and self-intersections as open3d finds them."""
    mesh = open3d_mesh(vertices_m, faces)
    return Open3dReport(
        edge_manifold=bool(mesh.is_edge_manifold(allow_boundary_edges=True)),
        vertex_manifold=bool(mesh.is_vertex_manifold()),
        open_edges=open_edges(mesh),
        self_intersecting_pairs=self_intersecting_pairs(vertices_m, faces),
    )
