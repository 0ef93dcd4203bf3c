"""open3d's mesh checks: an independent second opinion beside our own, on the welded mesh.

Our validity checks prove manifoldness and separated layers from how the mesh is built; open3d knows nothing of
that and tests the triangles as given, so the two agreeing is evidence that neither is wrong. open3d is imported
on first use: its import takes seconds, which a command that checks no mesh should not pay.

open3d's self-intersection search tests every pair of triangles (0.15-0.5 s for a 4-7K-face garment, ten times
synthesis and our checks together), so it is given the mesh block by block: the triangles over one cell of an xy
grid at a time (20-60 ms in all). Its test decides every pair; the blocks only leave out pairs that cannot touch.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import open3d

_BLOCKED_FROM_FACES = 1000  # below this one all-pairs call is as quick as the blocks
_CELL_PER_EXTENT = 2.5  # cell side / a triangle's median xy extent: 1-5 measured within 30 %, 2.5-3.5 the best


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


def _open3d_pairs(mesh: open3d.geometry.TriangleMesh, faces: np.ndarray) -> np.ndarray:
    """open3d's intersecting pairs among ``faces`` (on ``mesh``'s vertices, which are converted once for all
    blocks), as (k, 2) rows into ``faces``."""
    import open3d as o3d

    mesh.triangles = o3d.utility.Vector3iVector(np.asarray(faces, dtype=np.int32))
    return np.asarray(mesh.get_self_intersecting_triangles(), dtype=np.int64).reshape(-1, 2)


def self_intersecting_pairs(vertices_m: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(k, 2) sorted ids of the triangle pairs that intersect, by open3d's test (it skips pairs sharing a vertex:
    neighbours touch), each pair once.

    Why the blocks miss nothing: two triangles that meet share a point; it lies in some grid cell and inside both
    triangles' bounding boxes, and a cell's block holds every triangle whose box overlaps the cell in xy."""
    vertices_m, faces = np.asarray(vertices_m, dtype=np.float64), np.asarray(faces, dtype=np.int64)
    mesh = open3d_mesh(vertices_m, faces[:0])
    if len(faces) < _BLOCKED_FROM_FACES or not np.isfinite(vertices_m).all():
        return _unique_pairs(_open3d_pairs(mesh, faces))
    corners = vertices_m[faces][:, :, :2]
    lo, hi = corners.min(axis=1), corners.max(axis=1)
    extent_m = (hi - lo).max(axis=1)
    # a box then spans at most two cells per axis, so its cells are those of its corners
    cell_m = max(_CELL_PER_EXTENT * float(np.median(extent_m)), float(extent_m.max()))
    if cell_m == 0:  # every triangle a point: no grid to make
        return _unique_pairs(_open3d_pairs(mesh, faces))
    origin = lo.min(axis=0)
    first, last = np.floor((lo - origin) / cell_m).astype(np.int64), np.floor((hi - origin) / cell_m).astype(np.int64)
    rows = last[:, 1].max() + 1
    cells = np.stack([x[:, 0] * rows + y[:, 1] for x in (first, last) for y in (first, last)], axis=1)
    triangle = np.repeat(np.arange(len(faces)), 4)
    cell, keep = np.unique(cells.ravel() * len(faces) + triangle, return_index=True)  # each (cell, triangle) once
    cell, triangle = cell // len(faces), triangle[keep]
    starts = np.flatnonzero(np.r_[True, cell[1:] != cell[:-1]])
    found = [
        block[_open3d_pairs(mesh, faces[block])]
        for block in np.split(triangle, starts[1:])
        if len(block) > 1
    ]
    return _unique_pairs(np.concatenate(found)) if found else np.zeros((0, 2), dtype=np.int64)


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
