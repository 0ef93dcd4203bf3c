"""Validity of a garment mesh: the checks every mesh passes before it is used, and its quality metrics.

Why the layer test is complete: each layer is a planar triangulation lifted as a height field (so a layer
cannot cross itself if no triangle is inverted in xy), the front lies in z >= 0 and the back in z <= 0, and
only sewn seam vertices sit at z = 0. Two layers can then only meet in the plane z = 0, where each triangle
contributes just its seam vertices and the edges between them. So the layers meet only along the seams iff
no triangle has three seam vertices and every edge between two seam vertices is a seam segment.

Where open3d has the check (edge- and vertex-manifold, the open edges, self-intersecting triangles), open3d
makes it, on the welded mesh (the arrays ``sim.obj`` stores): an independent second opinion on what the construction
above already implies. Ours remain where open3d has nothing: orientation, layers meeting only at seams, angles,
keypoints. The self-intersecting pair count is the paper's own mesh check and goes into the manifest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .mesh import BACK, FRONT, SEAM, GarmentMesh
from .open3d_checks import open3d_report

MIN_VALID_ANGLE_DEG = 10.0  # smallest 3D triangle angle we accept (the xy triangulation itself is >= 28 deg)
MAX_KEYPOINT_ERROR_M = 1e-9
_MIN_AREA_M2 = 1e-10
_MIN_LAYER_GAP_M = 1e-7  # a non-seam vertex this close to z = 0 would touch the other layer


@dataclass(frozen=True)
class MeshValidity:
    n_vertices: int
    n_faces: int
    n_seam_vertices: int
    min_angle_deg: float
    edge_length_mean_m: float
    edge_length_min_m: float
    edge_length_max_m: float
    edge_length_std_m: float
    max_keypoint_error_m: float
    self_intersecting_pairs: int  # open3d's triangle pairs that intersect and share no vertex
    problems: tuple[str, ...]

    @property
    def valid(self) -> bool:
        return not self.problems

    def metrics(self) -> dict:
        """The manifest columns of a mesh row."""
        out = {k: v for k, v in self.__dict__.items() if k != "problems"}
        return out | {"valid": self.valid, "problems": "; ".join(self.problems)}


def _edge_keys(edges: np.ndarray, n: int) -> np.ndarray:
    edges = np.sort(edges, axis=1).astype(np.int64)
    return edges[:, 0] * n + edges[:, 1]


def check_mesh(mesh: GarmentMesh) -> MeshValidity:
    """Run every check; problems are listed, never raised, so a bad mesh can be reported and inspected."""
    problems: list[str] = []
    v, f = mesh.vertices, mesh.faces.astype(np.int64)
    n = len(v)
    if not np.isfinite(v).all():
        problems.append("non-finite vertex coordinates")
    if f.min() < 0 or f.max() >= n:
        raise ValueError("face indices out of range")

    # Degenerate and inverted triangles: in xy, the front is counter-clockwise and the back clockwise.
    p0, p1, p2 = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    signed_xy = 0.5 * ((p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p2[:, 0] - p0[:, 0]) * (p1[:, 1] - p0[:, 1]))
    area3d = 0.5 * np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    expected_sign = np.where(mesh.face_layer == FRONT, 1.0, -1.0)
    if (degenerate := int((area3d < _MIN_AREA_M2).sum())) > 0:
        problems.append(f"{degenerate} degenerate triangles")
    if (inverted := int((signed_xy * expected_sign <= 0).sum())) > 0:
        problems.append(f"{inverted} inverted triangles")

    # open3d: manifold edges and vertices, the border is exactly the openings, no triangle pierces another.
    report = open3d_report(v, f)
    if not report.edge_manifold:
        problems.append("non-manifold edges (open3d)")
    if not report.vertex_manifold:
        problems.append("non-manifold vertices (open3d)")
    border = set(_edge_keys(report.open_edges, n).tolist())
    openings = set(_edge_keys(mesh.open_edges, n).tolist())
    if border != openings:
        problems.append(f"border differs from the openings ({len(border ^ openings)} edges)")
    if (crossing := len(report.self_intersecting_pairs)) > 0:
        problems.append(f"{crossing} self-intersecting triangle pairs (open3d)")

    # The two layers touch only along seams (see the module docstring).
    layer = mesh.vertex_layer
    z = v[:, 2]
    if (z[layer == FRONT] < _MIN_LAYER_GAP_M).any() or (z[layer == BACK] > -_MIN_LAYER_GAP_M).any():
        problems.append("a layer vertex crosses or touches z = 0")
    if (z[layer == SEAM] != 0).any():
        problems.append("a seam vertex is off z = 0")
    seam_vertex = layer == SEAM
    keys = np.unique(_edge_keys(np.vstack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), n))
    if (flat := int(seam_vertex[f].all(axis=1).sum())) > 0:
        problems.append(f"{flat} triangles with three seam vertices")
    both_seam = keys[seam_vertex[keys // n] & seam_vertex[keys % n]]
    if (chords := len(set(both_seam.tolist()) - set(_edge_keys(mesh.seam_edges, n).tolist()))) > 0:
        problems.append(f"{chords} edges join seam vertices across the garment")

    # Quality: 3D angles (what a simulator sees) and edge lengths.
    corners = [(p0, p1, p2), (p1, p2, p0), (p2, p0, p1)]
    cosines = []
    for a, b, c in corners:
        u, w = b - a, c - a
        cosines.append(np.einsum("ij,ij->i", u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1) + 1e-30))
    min_angle = float(np.degrees(np.arccos(np.clip(np.max(cosines), -1.0, 1.0))))
    if min_angle < MIN_VALID_ANGLE_DEG:
        problems.append(f"minimum angle {min_angle:.1f} deg < {MIN_VALID_ANGLE_DEG} deg")
    unique_edges = np.column_stack([keys // n, keys % n])
    lengths = np.linalg.norm(v[unique_edges[:, 0]] - v[unique_edges[:, 1]], axis=1)

    # Keypoints sit exactly at their sampled positions.
    errors = [
        np.linalg.norm(v[list(ids), :2] - np.asarray(mesh.keypoints_xy[name]), axis=1).max()
        for name, ids in mesh.keypoint_vertices.items()
    ]
    max_error = float(max(errors)) if errors else float("inf")
    if max_error > MAX_KEYPOINT_ERROR_M:
        problems.append(f"keypoint vertices are {max_error:.3g} m off their sampled positions")
    if missing := sorted(set(mesh.keypoints_xy) - {k for k, ids in mesh.keypoint_vertices.items() if ids}):
        problems.append(f"keypoints without a vertex: {', '.join(missing)}")

    return MeshValidity(
        n_vertices=n,
        n_faces=len(f),
        n_seam_vertices=int(seam_vertex.sum()),
        min_angle_deg=min_angle,
        edge_length_mean_m=float(lengths.mean()),
        edge_length_min_m=float(lengths.min()),
        edge_length_max_m=float(lengths.max()),
        edge_length_std_m=float(lengths.std()),
        max_keypoint_error_m=max_error,
        self_intersecting_pairs=crossing,
        problems=tuple(problems),
    )
