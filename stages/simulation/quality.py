"""Physical-quality measures of a cloth state: stretch against rest lengths, and surface crossings.

Interpenetration is measured twice, independently: our edge-face crossings (an exact segment-triangle test on
k-d tree candidates) and open3d's self-intersecting triangle pairs (its triangle-triangle test over all pairs).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from stages.garments.open3d_checks import self_intersecting_pairs

from .topology import ClothTopology


def stretch_ratios(positions: np.ndarray, topology: ClothTopology) -> np.ndarray:
    """Current length / rest length of every mesh edge (bending pairs excluded)."""
    pairs = topology.constraint_pairs[~topology.constraint_is_bend]
    rest = topology.constraint_rest_m[~topology.constraint_is_bend]
    return np.linalg.norm(positions[pairs[:, 0]] - positions[pairs[:, 1]], axis=1) / rest


def _rest_neighbours(topology: ClothTopology, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per row, whether any vertex of ``a[i]`` lies in the rest-pose neighbourhood (two rings) of any vertex of
    ``b[i]``: such pairs touch at a seam by design and are not counted as crossings."""
    n = len(topology.ring_starts) - 1
    rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(topology.ring_starts))
    near = np.sort(rows * n + topology.ring_ids)
    codes = a[:, :, None].astype(np.int64) * n + b[:, None, :]
    return np.isin(codes, near).reshape(len(a), -1).any(axis=1)


def triangle_intersections(
    positions: np.ndarray, faces: np.ndarray, topology: ClothTopology | None = None
) -> np.ndarray:
    """(k, 2) face ids of the triangle pairs that intersect, by open3d (pairs sharing a vertex are skipped);
    with ``topology``, as :func:`edge_face_crossings`, pairs within each other's rest-pose neighbourhood too."""
    faces = np.asarray(faces, dtype=np.int64)
    pairs = self_intersecting_pairs(positions, faces)
    if topology is not None and len(pairs):
        pairs = pairs[~_rest_neighbours(topology, faces[pairs[:, 0]], faces[pairs[:, 1]])]
    return pairs


def count_edge_face_crossings(positions: np.ndarray, faces: np.ndarray, topology: ClothTopology | None = None) -> int:
    return len(edge_face_crossings(positions, faces, topology)[0])


def edge_face_crossings(
    positions: np.ndarray, faces: np.ndarray, topology: ClothTopology | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(edges (k, 2), face ids (k,)) of the pairs sharing no vertex where the edge pierces the face: none for a
    surface that does not pass through itself. Candidate pairs come from a k-d tree of face centres; the test is exact.

    With ``topology``, pairs within each other's rest-pose neighbourhood (two rings, as the solver's
    self-collision) are not counted: at a seam the layers meet within the collision thickness by design."""
    faces = np.asarray(faces, dtype=np.int64)
    edges = np.unique(np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1), axis=0)
    tri = positions[faces]
    centres = tri.mean(axis=1)
    face_radius = np.linalg.norm(tri - centres[:, None], axis=2).max()
    mid = positions[edges].mean(axis=1)
    half_edge = np.linalg.norm(positions[edges[:, 0]] - positions[edges[:, 1]], axis=1).max() / 2
    pairs = cKDTree(mid).query_ball_tree(cKDTree(centres), r=face_radius + half_edge)
    e_idx = np.repeat(np.arange(len(edges)), [len(p) for p in pairs])
    f_idx = np.fromiter((f for p in pairs for f in p), dtype=np.int64, count=len(e_idx))
    shares = (faces[f_idx] == edges[e_idx, 0:1]).any(axis=1) | (faces[f_idx] == edges[e_idx, 1:2]).any(axis=1)
    keep = ~shares
    if topology is not None:
        keep &= ~_rest_neighbours(topology, edges[e_idx], faces[f_idx])
    e_idx, f_idx = e_idx[keep], f_idx[keep]
    # Moller-Trumbore for the segment p0 + t (p1 - p0), t in [0, 1]
    p0, p1 = positions[edges[e_idx, 0]], positions[edges[e_idx, 1]]
    a, b, c = tri[f_idx, 0], tri[f_idx, 1], tri[f_idx, 2]
    d = p1 - p0
    e1, e2 = b - a, c - a
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p0 - a
    u = inv * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = inv * np.einsum("ij,ij->i", d, q)
    t = inv * np.einsum("ij,ij->i", e2, q)
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)
    return edges[e_idx[hit]], f_idx[hit]
