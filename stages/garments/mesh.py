"""Two-layer garment mesh synthesis from a template.

Steps: sample keypoints (seeded) -> sample every border curve once by arc length -> triangulate each layer in
the xy-plane with Triangle (quality and area constrained; border points kept exactly, so keypoints are
vertices and seam points match between layers) -> weld the layers along seams -> lift by the heuristic z
profile (front z > 0, back z < 0, seams z = 0) -> UV atlas (front in the left half, back in the right half).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import triangle
from scipy.spatial import cKDTree
from shapely.geometry import Polygon

from .template import BODY_PART, LAYERS, GarmentTemplate, sample_edge

FRONT, BACK, SEAM = 1, -1, 0  # values of vertex_layer (face_layer uses FRONT and BACK)
# Bump when synthesis output changes for the same inputs: it is part of every mesh id and the Dagster code version.
MESH_CODE_VERSION = "meshes-2"  # 2: a garment folder holds the welded sim.obj; open3d counts self-intersections


class MeshSynthesisError(ValueError):
    """A sampled garment cannot be meshed (e.g. its randomized outline crosses itself)."""


@dataclass(frozen=True)
class MeshConfig:
    """The resolution knob of mesh synthesis."""

    edge_length_m: float = 0.023  # target edge length, metres; 0.023 gives 2-4K vertices (simulation scale)
    min_angle_deg: float = 28.0  # Triangle's quality bound on the xy triangulation

    def __post_init__(self) -> None:
        if not 0.003 <= self.edge_length_m <= 0.2:
            raise ValueError(f"edge_length_m: {self.edge_length_m} is outside [0.003, 0.2] metres")
        if not 10.0 <= self.min_angle_deg <= 33.0:
            raise ValueError(f"min_angle_deg: {self.min_angle_deg} is outside [10, 33] (Triangle may not end)")


@dataclass(frozen=True, eq=False)
class GarmentMesh:
    """A welded two-layer garment mesh with its annotations (plain arrays, metres)."""

    template: str
    category: str
    vertices: np.ndarray  # (V, 3) float64
    faces: np.ndarray  # (F, 3) int32, counter-clockwise seen from outside (front +z, back -z)
    face_layer: np.ndarray  # (F,) int8: FRONT or BACK
    face_part: np.ndarray  # (F,) int16, index into part_names
    vertex_layer: np.ndarray  # (V,) int8: FRONT, BACK, or SEAM (shared by both layers)
    vertex_part: np.ndarray  # (V,) int16; a vertex on a cut between parts takes one of them
    uv: np.ndarray  # (U, 2) float32 texture coordinates (atlas: front u < 0.5, back u >= 0.5)
    face_uv: np.ndarray  # (F, 3) int32, index into uv per face corner (seam vertices have one uv per layer)
    part_names: tuple[str, ...]
    keypoints_xy: dict[str, tuple[float, float]]  # the sampled keypoints
    keypoint_vertices: dict[str, tuple[int, ...]]  # one vertex on a seam, one per layer elsewhere (front first)
    seam_edges: np.ndarray  # (S, 2) int32 vertex pairs along sewn seams
    open_edges: np.ndarray  # (O, 2) int32 vertex pairs along openings (hem, cuffs, neck...), per layer
    params: dict = field(default_factory=dict)  # what produced it: template sha, seed, config


@dataclass
class _Border:
    """Every border curve of a garment sampled once: shared point ids make the layers match exactly."""

    points: np.ndarray  # (B, 2)
    keypoint_ids: dict[str, int]  # keypoint name -> border point id
    polylines: dict[tuple[str, str], np.ndarray]  # (start, end) as stored in the template -> border point ids
    welded: np.ndarray  # (B,) bool: the point lies on a seam

    def ids(self, a: str, b: str) -> np.ndarray:
        """Border point ids from keypoint ``a`` to keypoint ``b`` along their edge."""
        ids = self.polylines.get((a, b))
        return ids if ids is not None else self.polylines[(b, a)][::-1]


def _sample_border(template: GarmentTemplate, keypoints: dict[str, np.ndarray], spacing_m: float) -> _Border:
    names = sorted(keypoints)
    keypoint_ids = {n: i for i, n in enumerate(names)}
    chunks = [np.array([keypoints[n] for n in names])]
    polylines, next_id, seam_ids = {}, len(names), []
    for edge in template.edges:
        inner = sample_edge(edge, keypoints, edge.start, edge.end, spacing_m)[1:-1]
        ids = np.concatenate(
            [[keypoint_ids[edge.start]], np.arange(next_id, next_id + len(inner)), [keypoint_ids[edge.end]]]
        )
        chunks.append(inner)
        next_id += len(inner)
        polylines[(edge.start, edge.end)] = ids
        if edge.seam:
            seam_ids.append(ids)
    welded = np.zeros(next_id, dtype=bool)
    if seam_ids:
        welded[np.concatenate(seam_ids)] = True
    return _Border(np.vstack(chunks), keypoint_ids, polylines, welded)


@dataclass
class _Layer:
    border_ids: np.ndarray  # border point id of each of the first len(border_ids) local vertices
    vertices: np.ndarray  # (n, 2): the border loop first, then cut points and Steiner points
    triangles: np.ndarray  # (t, 3) counter-clockwise in xy
    parts: np.ndarray  # (t,) part index
    runs: list[tuple[tuple[str, str], np.ndarray]]  # the outline: (keypoint pair, local vertex ids along it)

    def welded(self, border: _Border) -> np.ndarray:
        """Mask of local vertices that are seam points (shared with the other layer)."""
        mask = np.zeros(len(self.vertices), dtype=bool)
        mask[: len(self.border_ids)] = border.welded[self.border_ids]
        return mask


def _triangulate_layer(
    template: GarmentTemplate, layer: str, border: _Border, config: MeshConfig, part_names: tuple[str, ...]
) -> _Layer:
    loop = template.spec.layers[layer]
    pairs = [(a, loop[(j + 1) % len(loop)]) for j, a in enumerate(loop)]
    border_ids = np.concatenate([border.ids(a, b)[:-1] for a, b in pairs])
    local_of = np.full(len(border.points), -1, dtype=np.int64)
    local_of[border_ids] = np.arange(len(border_ids))
    runs = [((a, b), local_of[border.ids(a, b)]) for a, b in pairs]
    n = len(border_ids)
    points = [border.points[border_ids]]
    segments = [np.column_stack([np.arange(n), np.roll(np.arange(n), -1)])]

    # Parts: straight cuts between their keypoints where no border edge runs, and one seed point per part
    # from which Triangle floods the part's attribute up to the surrounding segments.
    spacing = config.edge_length_m
    cuts: dict[frozenset[str], np.ndarray] = {}
    regions = []
    for part_index, part in enumerate(part_names[1:], start=1):
        part_loop = template.spec.parts[part]
        if not set(loop).issuperset(part_loop):
            continue
        outline = []
        for j, a in enumerate(part_loop):
            b = part_loop[(j + 1) % len(part_loop)]
            if template.edge_between(a, b) is not None:
                outline.append(border.points[border.ids(a, b)[:-1]])
                continue
            pa, pb = border.points[border.keypoint_ids[a]], border.points[border.keypoint_ids[b]]
            key = frozenset((a, b))
            if key not in cuts:
                steps = max(1, int(np.ceil(np.linalg.norm(pb - pa) / spacing)))
                inner = pa + (pb - pa) * (np.arange(1, steps) / steps)[:, None]
                first = sum(len(p) for p in points)
                ids = np.concatenate(
                    [
                        [local_of[border.keypoint_ids[a]]],
                        np.arange(first, first + len(inner)),
                        [local_of[border.keypoint_ids[b]]],
                    ]
                )
                points.append(inner)
                segments.append(np.column_stack([ids[:-1], ids[1:]]))
                cuts[key] = ids
            outline.append(pa[None])
        seed = Polygon(np.vstack(outline)).point_on_surface()
        regions.append([seed.x, seed.y, float(part_index), 0.0])

    pslg = {"vertices": np.vstack(points), "segments": np.vstack(segments)}
    if regions:
        pslg["regions"] = np.array(regions)
    max_area = np.sqrt(3.0) / 4.0 * spacing**2  # an equilateral triangle of the target edge length
    # p: PSLG, q: minimum angle, a: maximum area, Y: no Steiner points on the border (seams stay shared by
    # both layers, keypoints stay vertices), A: region attributes, Q: quiet.
    out = triangle.triangulate(pslg, f"pq{config.min_angle_deg:g}a{max_area:.12f}YAQ")
    triangles = out["triangles"].astype(np.int64)
    _check_covers_outline(template, layer, border.points[border_ids], out["vertices"], triangles)
    if regions:
        parts = out["triangle_attributes"][:, 0].round().astype(np.int16)
    else:
        parts = np.zeros(len(triangles), dtype=np.int16)
    return _Layer(border_ids, out["vertices"], triangles, parts, runs)


def _check_covers_outline(
    template: GarmentTemplate, layer: str, outline: np.ndarray, vertices: np.ndarray, triangles: np.ndarray
) -> None:
    """The triangles must tile exactly the area inside the outline; a self-crossing outline breaks that."""
    x, y = outline[:, 0], outline[:, 1]
    outline_area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    tiled = 0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])).sum()
    if len(vertices) < len(outline) or abs(tiled - outline_area) > 1e-6 * max(outline_area, 1e-12):
        raise MeshSynthesisError(
            f"{template.source}: layers.{layer}: the sampled outline crosses itself; narrow the keypoint ranges"
        )


def _seam_distance(points: np.ndarray, seam_a: np.ndarray, seam_b: np.ndarray) -> np.ndarray:
    """Distance from each point to the nearest seam segment (a_i, b_i).

    The exact point-segment distance is taken to the few segments whose midpoints are nearest: with segments
    of near-uniform length along a polyline the nearest segment is among them.
    """
    k = min(4, len(seam_a))
    _, idx = cKDTree((seam_a + seam_b) / 2).query(points, k=k)
    idx = idx.reshape(len(points), k)
    a, b = seam_a[idx], seam_b[idx]
    ab = b - a
    t = np.clip(np.einsum("nkd,nkd->nk", points[:, None] - a, ab) / np.einsum("nkd,nkd->nk", ab, ab), 0.0, 1.0)
    closest = a + t[..., None] * ab
    return np.linalg.norm(points[:, None] - closest, axis=2).min(axis=1)


def quarter_ellipse_height(distance_m: np.ndarray, half_thickness_m: float, width_m: float) -> np.ndarray:
    """Height above the seam plane: 0 on the seam, rising as a quarter ellipse to full height at ``width_m``."""
    s = np.clip(distance_m / width_m, 0.0, 1.0)
    return half_thickness_m * np.sqrt(1.0 - (1.0 - s) ** 2)


def synthesize_mesh(template: GarmentTemplate, seed: int, config: MeshConfig = MeshConfig()) -> GarmentMesh:
    """Sample one garment of ``template``; deterministic in (template file, seed, config)."""
    rng = np.random.default_rng(seed)
    keypoints = template.sample_keypoints(rng)
    border = _sample_border(template, keypoints, config.edge_length_m)
    part_names = (BODY_PART, *template.spec.parts)
    front, back = (_triangulate_layer(template, layer, border, config, part_names) for layer in LAYERS)

    # Weld: the front's vertices keep their indices; the back's seam points map onto the front's copies.
    n_front = len(front.vertices)
    front_of_border = np.full(len(border.points), -1, dtype=np.int64)
    front_of_border[front.border_ids] = np.arange(len(front.border_ids))
    welded_front, welded_back = front.welded(border), back.welded(border)
    back_global = np.empty(len(back.vertices), dtype=np.int64)
    back_global[welded_back] = front_of_border[back.border_ids[welded_back[: len(back.border_ids)]]]
    n_back_own = int((~welded_back).sum())
    back_global[~welded_back] = n_front + np.arange(n_back_own)

    xy = np.vstack([front.vertices, back.vertices[~welded_back]])
    vertex_layer = np.concatenate([np.full(n_front, FRONT, np.int8), np.full(n_back_own, BACK, np.int8)])
    vertex_layer[:n_front][welded_front] = SEAM

    # Heuristic z profile by distance to the nearest seam.
    profile = template.spec.profile
    z = np.zeros(len(xy))
    seam_runs = [ids for (a, b), ids in border.polylines.items() if template.edge_between(a, b).seam]
    if seam_runs:
        seg = np.vstack([np.column_stack([ids[:-1], ids[1:]]) for ids in seam_runs])
        free = vertex_layer != SEAM
        dist = _seam_distance(xy[free], border.points[seg[:, 0]], border.points[seg[:, 1]])
        z[free] = quarter_ellipse_height(dist, profile.thickness_m / 2, profile.width_m)
        seam_edges = front_of_border[seg]
    else:
        z[:] = profile.thickness_m / 2
        seam_edges = np.zeros((0, 2), dtype=np.int64)
    z[vertex_layer == BACK] *= -1.0
    vertices = np.column_stack([xy, z])

    # Faces: the back layer is seen from below, so its triangles are reversed to face outwards (-z).
    back_faces = back_global[back.triangles[:, ::-1]]
    faces = np.vstack([front.triangles, back_faces]).astype(np.int32)
    face_layer = np.concatenate(
        [np.full(len(front.triangles), FRONT, np.int8), np.full(len(back_faces), BACK, np.int8)]
    )
    face_part = np.concatenate([front.parts, back.parts]).astype(np.int16)
    vertex_part = np.zeros(len(vertices), dtype=np.int16)
    vertex_part[faces.ravel()] = np.repeat(face_part, 3)

    # UV atlas: both layers scaled alike (aspect kept); the back is mirrored so a print reads right from behind.
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    scale = float((hi - lo).max())
    uv_front = (front.vertices - lo) / scale * (0.5, 1.0)
    uv_back = np.column_stack(
        [0.5 + (hi[0] - back.vertices[:, 0]) / scale * 0.5, (back.vertices[:, 1] - lo[1]) / scale]
    )
    uv = np.vstack([uv_front, uv_back]).astype(np.float32)
    face_uv = np.vstack([front.triangles, n_front + back.triangles[:, ::-1]]).astype(np.int32)

    # Keypoints -> vertices: the front copy and, off the seams, the back copy.
    keypoint_vertices = {}
    back_of_border = np.full(len(border.points), -1, dtype=np.int64)
    back_of_border[back.border_ids] = back_global[: len(back.border_ids)]
    for name, g in border.keypoint_ids.items():
        ids = [int(i) for i in (front_of_border[g], back_of_border[g]) if i >= 0]
        keypoint_vertices[name] = tuple(dict.fromkeys(ids))

    open_edges = []
    for layer, to_global in ((front, np.arange(n_front)), (back, back_global)):
        for (a, b), local in layer.runs:
            if not template.edge_between(a, b).seam:
                open_edges.append(np.column_stack([to_global[local[:-1]], to_global[local[1:]]]))

    return GarmentMesh(
        template=template.name,
        category=template.category.value,
        vertices=vertices,
        faces=faces,
        face_layer=face_layer,
        face_part=face_part,
        vertex_layer=vertex_layer,
        vertex_part=vertex_part,
        uv=uv,
        face_uv=face_uv,
        part_names=part_names,
        keypoints_xy={k: (float(v[0]), float(v[1])) for k, v in sorted(keypoints.items())},
        keypoint_vertices=keypoint_vertices,
        seam_edges=seam_edges.astype(np.int32),
        open_edges=(np.vstack(open_edges) if open_edges else np.zeros((0, 2))).astype(np.int32),
        params={
            "template_sha256": template.sha256,
            "seed": int(seed),
            "edge_length_m": config.edge_length_m,
            "min_angle_deg": config.min_angle_deg,
        },
    )
