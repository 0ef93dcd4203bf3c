"""open3d's mesh checks: an independent second opinion beside our own, on the welded mesh.

Our validity checks prove manifoldness and separated layers from how the mesh is built; open3d knows nothing of
that and tests the triangles as given, so the two agreeing is evidence that neither is wrong. open3d is imported
on first use: its import takes seconds, which a command that checks no mesh should not pay.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import open3d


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


def self_intersecting_pairs(mesh: open3d.geometry.TriangleMesh) -> np.ndarray:
    """(k, 2) ids of the triangle pairs that intersect; open3d skips pairs sharing a vertex (neighbours touch)."""
    return np.asarray(mesh.get_self_intersecting_triangles(), dtype=np.int64).reshape(-1, 2)


def open_edges(mesh: open3d.geometry.TriangleMesh) -> np.ndarray:
    """(k, 2) sorted vertex ids of the edges in exactly one triangle. open3d lists the edges not in exactly two
    triangles; on an edge-manifold mesh those are the open ones."""
    edges = np.asarray(mesh.get_non_manifold_edges(allow_boundary_edges=False), dtype=np.int64).reshape(-1, 2)
    return np.unique(np.sort(edges, axis=1), axis=0)


def open3d_report(mesh: open3d.geometry.TriangleMesh) -> Open3dReport:
    """Manifoldness, open edges and self-intersections as open3d finds them."""
    return Open3dReport(
        edge_manifold=bool(mesh.is_edge_manifold(allow_boundary_edges=True)),
        vertex_manifold=bool(mesh.is_vertex_manifold()),
        open_edges=open_edges(mesh),
        self_intersecting_pairs=self_intersecting_pairs(mesh),
    )
