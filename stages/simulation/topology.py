"""Constraint topology of a garment mesh (plain numpy, computed once per garment).

Rest lengths are measured in the flat xy layout: a garment is sewn from flat panels, so it lies flat at rest
and its layers stay apart only by collision. Stretch and shear: every mesh edge. Bending: a distance constraint
between the two vertices opposite each interior edge. Constraints are greedily coloured so that no two in a
colour share a vertex (Gauss-Seidel colour by colour; on a GPU each colour runs in parallel without races).
Self-collision ignores each vertex's rest-pose neighbourhood: the vertices within two edges of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAX_COLOURS = 32


@dataclass(frozen=True, eq=False)
class ClothTopology:
    rest_positions: np.ndarray  # (V, 3) metres: the mesh as synthesized (layers apart)
    faces: np.ndarray  # (F, 3)
    vertex_area_m2: np.ndarray  # (V,) a third of the adjacent (flat) triangle areas
    constraint_pairs: np.ndarray  # (C, 2), sorted by colour
    constraint_rest_m: np.ndarray  # (C,)
    constraint_is_bend: np.ndarray  # (C,) bool
    colour_starts: np.ndarray  # (MAX_COLOURS + 1,) offsets of each colour in the constraint arrays
    max_edge_m: float
    ring_starts: np.ndarray  # (V + 1,) CSR offsets of each vertex's rest-pose neighbourhood (2 rings)
    ring_ids: np.ndarray  # sorted vertex ids in each neighbourhood: self-collision ignores these

    @property
    def n_vertices(self) -> int:
        return len(self.rest_positions)


def _greedy_colours(pairs: np.ndarray, n_vertices: int) -> np.ndarray:
    used = [0] * n_vertices  # bit c set: the vertex is already in a constraint of colour c
    colours = []
    for a, b in pairs.tolist():
        taken = used[a] | used[b]
        c = (~taken & (taken + 1)).bit_length() - 1  # lowest clear bit: the first free colour
        if c >= MAX_COLOURS:
            raise ValueError(f"constraint graph needs more than {MAX_COLOURS} colours (a vertex of very high degree)")
        colours.append(c)
        used[a] |= 1 << c
        used[b] |= 1 << c
    return np.array(colours, dtype=np.int64)


def build_topology(rest_positions: np.ndarray, faces: np.ndarray) -> ClothTopology:
    faces = np.asarray(faces, dtype=np.int64)
    n = len(rest_positions)
    half = np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    opposite = np.concatenate([faces[:, 2], faces[:, 0], faces[:, 1]])
    keys = np.sort(half, axis=1)
    code = keys[:, 0] * n + keys[:, 1]
    order = np.argsort(code, kind="stable")
    code_sorted = code[order]
    edges = np.unique(keys, axis=0)
    # interior edges: two half-edges with the same key; their opposite vertices form a bending pair
    same = np.flatnonzero(code_sorted[1:] == code_sorted[:-1])
    bend = np.column_stack([opposite[order[same]], opposite[order[same + 1]]])
    bend = np.unique(np.sort(bend[bend[:, 0] != bend[:, 1]], axis=1), axis=0)
    edge_codes = set((edges[:, 0] * n + edges[:, 1]).tolist())
    bend = bend[[int(a * n + b) not in edge_codes for a, b in bend]] if len(bend) else bend

    pairs = np.vstack([edges, bend])
    is_bend = np.concatenate([np.zeros(len(edges), bool), np.ones(len(bend), bool)])
    colours = _greedy_colours(pairs, n)
    order = np.argsort(colours, kind="stable")
    pairs, is_bend, colours = pairs[order], is_bend[order], colours[order]
    starts = np.searchsorted(colours, np.arange(MAX_COLOURS + 1))
    flat = rest_positions[:, :2]
    rest = np.linalg.norm(flat[pairs[:, 0]] - flat[pairs[:, 1]], axis=1)

    ring_starts, ring_ids = _two_rings(edges, n)
    p = rest_positions[:, :2]
    a, b, c = p[faces[:, 0]], p[faces[:, 1]], p[faces[:, 2]]
    area = 0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]))
    vertex_area = np.bincount(faces.ravel(), weights=np.repeat(area / 3.0, 3), minlength=n)
    return ClothTopology(
        rest_positions=np.asarray(rest_positions, dtype=np.float64),
        faces=faces.astype(np.int32),
        vertex_area_m2=vertex_area,
        constraint_pairs=pairs.astype(np.int32),
        constraint_rest_m=rest,
        constraint_is_bend=is_bend,
        colour_starts=starts.astype(np.int32),
        max_edge_m=float(rest[~is_bend].max()),
        ring_starts=ring_starts,
        ring_ids=ring_ids,
    )


def _two_rings(edges: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices within two edges of each vertex (itself included), as CSR arrays."""
    from scipy.sparse import coo_matrix, identity

    a = coo_matrix((np.ones(2 * len(edges)), (edges.ravel(), edges[:, ::-1].ravel())), shape=(n, n)).tocsr()
    a = a + identity(n, format="csr")
    rings = (a @ a).tocsr()
    rings.sort_indices()
    return rings.indptr.astype(np.int32), rings.indices.astype(np.int32)
