"""A welded simulation mesh as other tools load it: trimesh and open3d, read from the file, nothing of ours."""

from pathlib import Path

import numpy as np
import open3d as o3d
import trimesh
from scipy.spatial import cKDTree

from stages.garments.mesh import GarmentMesh


def _sorted_rows(edges: np.ndarray) -> set[tuple[int, int]]:
    return {tuple(e) for e in np.sort(np.asarray(edges, dtype=np.int64).reshape(-1, 2), axis=1).tolist()}


def assert_loads_welded(path: Path, mesh: GarmentMesh) -> None:
    """``path`` loads in trimesh and open3d with the mesh's vertices in its order, the openings as the only open
    edges, edge- and vertex-manifold: the layers stay sewn together in any loader."""
    tm = trimesh.load(path, process=False, force="mesh")
    assert len(tm.vertices) == len(mesh.vertices) and len(tm.faces) == len(mesh.faces)
    np.testing.assert_allclose(tm.vertices, mesh.vertices, atol=1e-6)
    once = trimesh.grouping.group_rows(tm.edges_sorted, require_count=1)
    assert _sorted_rows(tm.edges_sorted[once]) == _sorted_rows(mesh.open_edges), "trimesh: open edges != openings"
    _, uses = np.unique(tm.edges_sorted, axis=0, return_counts=True)
    assert uses.max() == 2, "trimesh: an edge in more than two faces"

    om = o3d.io.read_triangle_mesh(str(path))
    assert len(om.vertices) == len(mesh.vertices) and len(om.triangles) == len(mesh.faces)
    # open3d's OBJ reader renumbers the vertices in the order the faces first use them: map them back by position
    distance_m, ours = cKDTree(mesh.vertices).query(np.asarray(om.vertices))
    assert distance_m.max() < 1e-6 and len(np.unique(ours)) == len(mesh.vertices), "open3d: not the same vertices"
    np.testing.assert_array_equal(ours[np.asarray(om.triangles)], mesh.faces)
    assert om.is_edge_manifold(allow_boundary_edges=True) and om.is_vertex_manifold()
    not_two = ours[np.asarray(om.get_non_manifold_edges(allow_boundary_edges=False))]  # one face each, here
    assert _sorted_rows(not_two) == _sorted_rows(mesh.open_edges), "open3d: open edges != openings"
