"""XPBD cloth solver in Taichi (small steps: many substeps, one constraint sweep each).

Per substep: predict (gravity, damping; grasped vertices follow their gripper) -> distance constraints
(stretch/shear on edges, distance-2 bending), Gauss-Seidel by colour -> vertex-triangle self-collision against
candidates from a spatial hash, searched as often as the motion needs (rest-pose neighbours filtered out) ->
table contact with static/dynamic friction -> velocities from positions.

On the CPU all loops run serially: on this 2-core CPU a Taichi parallel loop costs about 50 us to start, more than the
work of a colour or of a pass over a few thousand vertices, and even the neighbour search measured faster
serial. One process per core (spawned workers, each with its own env) is how the cores are used.
Serial loops also make runs on the CPU exactly reproducible for a seed.
"""

# No `from __future__ import annotations`: Taichi reads kernel annotations at runtime.

import numpy as np
import taichi as ti

from .backend import current_backend
from .topology import MAX_COLOURS, ClothTopology

_SERIAL = current_backend() == "cpu"  # GPUs run every loop in parallel (colours make that race-free)

CANDIDATES_PER_VERTEX = 12
_MAX_RING = 48  # average size of a vertex's 2-ring neighbourhood we have room for (about 19 on our meshes)
_CELLS_PER_FACE = 27  # a face's grown bounding box spans at most 3 cells per axis
_HASH_SLOTS = 1 << 16
_EPS = 1e-9

vec3 = ti.types.vector(3, ti.f32)


@ti.func
def _cell_hash(c):
    h = (c[0] * 73856093) ^ (c[1] * 19349663) ^ (c[2] * 83492791)
    return h & (_HASH_SLOTS - 1)


@ti.func
def _barycentric(p, a, b, c):
    """Barycentric coordinates of p's projection onto the triangle's plane (all >= 0 inside)."""
    v0, v1, v2 = b - a, c - a, p - a
    d00, d01, d11 = v0.dot(v0), v0.dot(v1), v1.dot(v1)
    d20, d21 = v2.dot(v0), v2.dot(v1)
    den = d00 * d11 - d01 * d01
    out = ti.Vector([-1.0, -1.0, -1.0])
    if den > _EPS * _EPS:
        v = (d11 * d20 - d01 * d21) / den
        w = (d00 * d21 - d01 * d20) / den
        out = ti.Vector([1.0 - v - w, v, w])
    return out


@ti.data_oriented
class ClothSolver:
    """Taichi fields sized once to a capacity and reused for every garment loaded into them."""

    def __init__(self, max_vertices: int = 16384, max_faces: int = 32768, max_constraints: int = 98304):
        self.max_vertices, self.max_faces, self.max_constraints = max_vertices, max_faces, max_constraints
        V, F, C, K = max_vertices, max_faces, max_constraints, CANDIDATES_PER_VERTEX
        self.x = ti.Vector.field(3, ti.f32, V)
        self.x_prev = ti.Vector.field(3, ti.f32, V)
        self.v = ti.Vector.field(3, ti.f32, V)
        self.inv_mass = ti.field(ti.f32, V)  # of the free vertex
        self.w = ti.field(ti.f32, V)  # effective: 0 while grasped
        self.grasped_by = ti.field(ti.i32, V)  # -1, or the gripper index
        self.grasp_offset = ti.Vector.field(3, ti.f32, V)
        self.dx = ti.Vector.field(3, ti.f32, V)
        self.contacts = ti.field(ti.f32, V)
        self.pair = ti.Vector.field(2, ti.i32, C)
        self.rest_length = ti.field(ti.f32, C)
        self.compliance = ti.field(ti.f32, C)
        self.colour_start = ti.field(ti.i32, MAX_COLOURS + 1)
        self.face = ti.Vector.field(3, ti.i32, F)
        self.slot_count = ti.field(ti.i32, _HASH_SLOTS)
        self.slot_start = ti.field(ti.i32, _HASH_SLOTS + 1)
        self.slot_fill = ti.field(ti.i32, _HASH_SLOTS)
        self.hashed_faces = ti.field(ti.i32, F * _CELLS_PER_FACE)
        # per-face data computed once per search: corner a, unit normal, edges, projection basis
        self.face_a = ti.Vector.field(3, ti.f32, F)
        self.face_normal = ti.Vector.field(3, ti.f32, F)
        self.face_e0 = ti.Vector.field(3, ti.f32, F)
        self.face_e1 = ti.Vector.field(3, ti.f32, F)
        self.face_basis = ti.Vector.field(4, ti.f32, F)  # d00, d01, d11, 1/det (0 when degenerate)
        self.candidate = ti.field(ti.i32, (V, K))
        self.candidate_distance = ti.field(ti.f32, (V, K))
        self.candidate_side = ti.field(ti.f32, (V, K))
        self.n_candidates = ti.field(ti.i32, V)
        self.previous = ti.field(ti.i32, (V, K))  # last search's candidates, whose recorded sides persist
        self.previous_side = ti.field(ti.f32, (V, K))
        self.n_previous = ti.field(ti.i32, V)
        self.ring_start = ti.field(ti.i32, V + 1)
        self.ring_id = ti.field(ti.i32, V * _MAX_RING)
        self.n_vertices = 0
        self.n_faces = 0

    # ---- loading -------------------------------------------------------------------------------------------
    def load(self, topology: ClothTopology, positions: np.ndarray, mass_per_area: float,
             stretch_compliance: float, bend_compliance: float) -> None:  # fmt: skip
        n, f, c = topology.n_vertices, len(topology.faces), len(topology.constraint_pairs)
        if n > self.max_vertices or f > self.max_faces or c > self.max_constraints:
            raise ValueError(f"garment of {n} vertices / {f} faces / {c} constraints exceeds the solver capacity")
        self.n_vertices, self.n_faces = n, f
        mass = np.maximum(topology.vertex_area_m2 * mass_per_area, 1e-9)
        inv_mass = np.zeros(self.max_vertices, np.float32)
        inv_mass[:n] = 1.0 / mass
        self.inv_mass.from_numpy(inv_mass)
        self.w.from_numpy(inv_mass)
        self.grasped_by.fill(-1)
        self.x.from_numpy(_pad(positions, self.max_vertices))
        self.x_prev.from_numpy(_pad(positions, self.max_vertices))
        self.v.fill(0.0)
        self.pair.from_numpy(_pad(topology.constraint_pairs, self.max_constraints, np.int32))
        self.rest_length.from_numpy(_pad(topology.constraint_rest_m, self.max_constraints))
        compliance = np.where(topology.constraint_is_bend, bend_compliance, stretch_compliance)
        self.compliance.from_numpy(_pad(compliance, self.max_constraints))
        self.colour_start.from_numpy(topology.colour_starts.astype(np.int32))
        self.face.from_numpy(_pad(topology.faces, self.max_faces, np.int32))
        if len(topology.ring_ids) > self.max_vertices * _MAX_RING:
            raise ValueError("rest-pose neighbourhoods exceed the solver capacity")
        self.ring_start.from_numpy(
            _pad(topology.ring_starts, self.max_vertices + 1, np.int32, fill=topology.ring_starts[-1])
        )
        self.ring_id.from_numpy(_pad(topology.ring_ids, self.max_vertices * _MAX_RING, np.int32))
        self.n_candidates.fill(0)
        self.n_previous.fill(0)

    def positions(self) -> np.ndarray:
        return self.x.to_numpy()[: self.n_vertices].astype(np.float64)

    def velocities(self) -> np.ndarray:
        return self.v.to_numpy()[: self.n_vertices].astype(np.float64)

    def grasped_mask(self) -> np.ndarray:
        """Per vertex: 1 while held by a gripper."""
        return (self.grasped_by.to_numpy()[: self.n_vertices] >= 0).astype(np.int8)

    def set_grasp(self, grasped_by: np.ndarray, offsets: np.ndarray) -> None:
        """Per vertex: -1 or the gripper index holding it, and its offset from that gripper."""
        self.grasped_by.from_numpy(_pad(grasped_by, self.max_vertices, np.int32, fill=-1))
        self.grasp_offset.from_numpy(_pad(offsets, self.max_vertices))
        self._refresh_inverse_mass(self.n_vertices)

    @ti.kernel
    def _refresh_inverse_mass(self, n: ti.i32):
        for i in range(n):
            self.w[i] = self.inv_mass[i] if self.grasped_by[i] < 0 else 0.0

    # ---- one substep ---------------------------------------------------------------------------------------
    @ti.kernel
    def substep(self, n: ti.i32, dt: ti.f32, damping_factor: ti.f32, gravity: ti.f32, left: vec3, right: vec3,
                thickness: ti.f32, self_collision: ti.i32, mu_static: ti.f32, mu_dynamic: ti.f32):  # fmt: skip
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):  # predict
            self.x_prev[i] = self.x[i]
            g = self.grasped_by[i]
            if g >= 0:
                self.x[i] = (left if g == 0 else right) + self.grasp_offset[i]
            else:
                self.v[i] = self.v[i] * damping_factor + ti.Vector([0.0, 0.0, -gravity]) * dt
                self.x[i] += self.v[i] * dt

        inv_dt2 = 1.0 / (dt * dt)
        for colour in ti.static(range(MAX_COLOURS)):  # distance constraints, Gauss-Seidel by colour
            ti.loop_config(serialize=_SERIAL)
            for k in range(self.colour_start[colour], self.colour_start[colour + 1]):
                i, j = self.pair[k][0], self.pair[k][1]
                wsum = self.w[i] + self.w[j]
                d = self.x[i] - self.x[j]
                length = d.norm()
                if wsum > 0.0 and length > _EPS:
                    lam = -(length - self.rest_length[k]) / (wsum + self.compliance[k] * inv_dt2)
                    step = d * (lam / length)
                    self.x[i] += self.w[i] * step
                    self.x[j] -= self.w[j] * step

        if self_collision:
            ti.loop_config(serialize=_SERIAL)
            for i in range(n):
                self.dx[i] = ti.Vector([0.0, 0.0, 0.0])
                self.contacts[i] = 0.0
            ti.loop_config(serialize=_SERIAL)  # corrections also go to the face's vertices (atomic when parallel)
            for i in range(n):  # vertex-triangle: restore `thickness` on the side recorded at detection
                for k in range(self.n_candidates[i]):
                    f = self.face[self.candidate[i, k]]
                    a, b, c = self.x[f[0]], self.x[f[1]], self.x[f[2]]
                    normal = (b - a).cross(c - a)
                    ln = normal.norm()
                    if ln > _EPS:
                        normal /= ln
                        side = self.candidate_side[i, k]
                        gap = (self.x[i] - a).dot(normal) * side
                        bary = _barycentric(self.x[i], a, b, c)
                        if gap < thickness and bary.min() >= -0.05:
                            bary = ti.max(bary, 0.0)
                            bary /= bary.sum()
                            # an inequality constraint on (vertex, face point), shared by inverse mass
                            wf = bary[0] ** 2 * self.w[f[0]] + bary[1] ** 2 * self.w[f[1]] + bary[2] ** 2 * self.w[f[2]]
                            wsum = self.w[i] + wf
                            if wsum > 0.0:
                                push = normal * side * ((thickness - gap) / wsum)
                                self.dx[i] += self.w[i] * push
                                self.contacts[i] += 1.0
                                for m in ti.static(range(3)):
                                    self.dx[f[m]] -= bary[m] * self.w[f[m]] * push
                                    self.contacts[f[m]] += bary[m]
            for i in range(n):  # average overlapping contacts (Jacobi) so that they do not overshoot
                self.x[i] += self.dx[i] / ti.max(1.0, self.contacts[i])

        half = 0.5 * thickness
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):  # table at z = 0, position-based friction, then velocities
            if self.grasped_by[i] < 0:
                depth = half - self.x[i][2]
                if depth > 0.0:
                    self.x[i][2] = half
                    slide = self.x[i] - self.x_prev[i]
                    slide[2] = 0.0
                    ls = slide.norm()
                    if ls < mu_static * depth:
                        self.x[i][0], self.x[i][1] = self.x_prev[i][0], self.x_prev[i][1]
                    elif ls > _EPS:
                        self.x[i] -= slide * ti.min(mu_dynamic * depth / ls, 1.0)
            self.v[i] = (self.x[i] - self.x_prev[i]) / dt

    # ---- collision candidates, once per control step -------------------------------------------------------
    @ti.kernel
    def find_candidates(self, n: ti.i32, n_faces: ti.i32, cell: ti.f32, reach: ti.f32):
        """Faces within ``reach`` of each vertex (projection inside the face), its rest-pose neighbours excluded.

        Each face is hashed into every cell its bounding box (grown by ``reach``) touches, so a vertex looks in
        its own cell only (a face touches at most 27 cells, which the entry buffer has room for).
        """
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            self.n_previous[i] = self.n_candidates[i]
            for k in range(self.n_candidates[i]):
                self.previous[i, k] = self.candidate[i, k]
                self.previous_side[i, k] = self.candidate_side[i, k]
        ti.loop_config(serialize=_SERIAL)
        ti.loop_config(serialize=_SERIAL)
        for f in range(n_faces):
            t = self.face[f]
            a = self.x[t[0]]
            e0, e1 = self.x[t[1]] - a, self.x[t[2]] - a
            normal = e0.cross(e1)
            ln = normal.norm()
            d00, d01, d11 = e0.dot(e0), e0.dot(e1), e1.dot(e1)
            det = d00 * d11 - d01 * d01
            inv = 0.0
            if ln > _EPS and det > _EPS * _EPS:
                inv = 1.0 / det
            self.face_a[f], self.face_e0[f], self.face_e1[f] = a, e0, e1
            self.face_normal[f] = normal / ti.max(ln, _EPS)
            self.face_basis[f] = ti.Vector([d00, d01, d11, inv])
        for s in range(_HASH_SLOTS):
            self.slot_count[s] = 0
        ti.loop_config(serialize=_SERIAL)
        for f in range(n_faces):
            lo, hi = self._face_cells(f, cell, reach)
            for c in ti.grouped(ti.ndrange((lo[0], hi[0] + 1), (lo[1], hi[1] + 1), (lo[2], hi[2] + 1))):
                ti.atomic_add(self.slot_count[_cell_hash(c)], 1)
        ti.loop_config(serialize=True)  # prefix sum: serial on every backend
        for s in range(_HASH_SLOTS):
            self.slot_start[s + 1] = self.slot_start[s] + self.slot_count[s]
        ti.loop_config(serialize=_SERIAL)
        for s in range(_HASH_SLOTS):
            self.slot_fill[s] = self.slot_start[s]
        ti.loop_config(serialize=_SERIAL)
        for f in range(n_faces):  # candidates are ranked by (distance, face id): the fill order does not matter
            lo, hi = self._face_cells(f, cell, reach)
            for c in ti.grouped(ti.ndrange((lo[0], hi[0] + 1), (lo[1], hi[1] + 1), (lo[2], hi[2] + 1))):
                self.hashed_faces[ti.atomic_add(self.slot_fill[_cell_hash(c)], 1)] = f
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            count = 0
            s = _cell_hash(ti.floor(self.x[i] / cell, ti.i32))
            for q in range(self.slot_start[s], self.slot_start[s + 1]):
                f = self.hashed_faces[q]
                d = self.x[i] - self.face_a[f]
                signed = d.dot(self.face_normal[f])
                basis = self.face_basis[f]
                if ti.abs(signed) < reach and basis[3] != 0.0:
                    d20, d21 = d.dot(self.face_e0[f]), d.dot(self.face_e1[f])
                    v = (basis[2] * d20 - basis[1] * d21) * basis[3]
                    w = (basis[0] * d21 - basis[1] * d20) * basis[3]
                    t = self.face[f]
                    if ti.min(v, w, 1.0 - v - w) >= -0.05 and t[0] != i and t[1] != i and t[2] != i:
                        if not self._rest_neighbours(i, t):
                            # A pair already in contact keeps its side, so a vertex that sank into a face
                            # is pushed back out rather than locked in on the wrong side.
                            side = 1.0 if signed >= 0 else -1.0
                            for k in range(self.n_previous[i]):
                                if self.previous[i, k] == f:
                                    side = self.previous_side[i, k]
                            count = self._insert_candidate(i, count, f, ti.abs(signed), side)
            self.n_candidates[i] = count

    @ti.func
    def _rest_neighbours(self, i, t):
        """Whether a vertex of face ``t`` lies in vertex i's rest-pose neighbourhood (its two rings)."""
        near = False
        for q in range(self.ring_start[i], self.ring_start[i + 1]):
            r = self.ring_id[q]
            if r == t[0] or r == t[1] or r == t[2]:
                near = True
        return near

    @ti.func
    def _face_cells(self, f, cell, reach):
        t = self.face[f]
        a, b, c = self.x[t[0]], self.x[t[1]], self.x[t[2]]
        lo = ti.floor((ti.min(a, b, c) - reach) / cell, ti.i32)
        hi = ti.floor((ti.max(a, b, c) + reach) / cell, ti.i32)
        return lo, ti.min(hi, lo + 2)  # faces are smaller than two cells (see the caller's cell size)

    @ti.func
    def _insert_candidate(self, i, count, f, dist, side):
        """Keep the nearest faces, ordered by (distance, face id) so the result is independent of hash order."""
        duplicate = False
        for k in range(count):
            if self.candidate[i, k] == f:
                duplicate = True
        new_count = count
        if not duplicate:
            pos = count
            if count == CANDIDATES_PER_VERTEX:
                pos = CANDIDATES_PER_VERTEX - 1
                last_d, last_f = self.candidate_distance[i, pos], self.candidate[i, pos]
                if dist > last_d or (dist == last_d and f > last_f):
                    pos = -1
            else:
                new_count = count + 1
            if pos >= 0:
                while pos > 0:
                    prev_d, prev_f = self.candidate_distance[i, pos - 1], self.candidate[i, pos - 1]
                    if prev_d < dist or (prev_d == dist and prev_f < f):
                        break
                    self.candidate[i, pos] = prev_f
                    self.candidate_distance[i, pos] = prev_d
                    self.candidate_side[i, pos] = self.candidate_side[i, pos - 1]
                    pos -= 1
                self.candidate[i, pos] = f
                self.candidate_distance[i, pos] = dist
                self.candidate_side[i, pos] = side
        return new_count


def _pad(array: np.ndarray, length: int, dtype=np.float32, fill=0) -> np.ndarray:
    array = np.asarray(array)
    out = np.full((length, *array.shape[1:]), fill, dtype=dtype)
    out[: len(array)] = array
    return out
