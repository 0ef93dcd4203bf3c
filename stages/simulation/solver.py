"""XPBD cloth solver in Taichi (small steps: many substeps, one constraint sweep each).

Per substep: predict (gravity, damping; grasped vertices follow their gripper) -> distance constraints
(stretch/shear on edges, distance-2 bending), Gauss-Seidel by colour -> vertex-triangle self-collision against
candidates from a grid of the vertices' paths, searched as often as the motion needs (rest-pose neighbours
filtered out) -> table contact with static/dynamic friction -> velocities from positions. On the CPU a control step (its
substeps and searches) is one kernel launch.

On the CPU all loops run serially: on this 2-core CPU a Taichi parallel loop costs about 50 us to start, more than the
work of a colour or of a pass over a few thousand vertices, and even the neighbour search measured faster
serial. One process per core (spawned workers, each with its own env) is how the cores are used.
Serial loops also make runs on the CPU exactly reproducible for a seed.
"""

# No `from __future__ import annotations`: Taichi reads kernel annotations at runtime.

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np
import taichi as ti

from . import topology
from .backend import compiling_notice, current_backend
from .topology import MAX_COLOURS, ClothTopology

# GPUs run every loop in parallel (colours make that race-free); FOLDNET_PARALLEL_LOOPS=1 runs that code path on
# the CPU's threads, to test it where there is no GPU
_SERIAL = current_backend() == "cpu" and os.environ.get("FOLDNET_PARALLEL_LOOPS") != "1"
# what the compiled kernels depend on (Taichi's offline cache holds them by their code): see compiling_notice
_KERNELS = hashlib.sha256(
    b"".join(Path(source).read_bytes() for source in (__file__, topology.__file__))
    + f"{ti.__version__} {current_backend()} {_SERIAL}".encode()
).hexdigest()[:16]

CANDIDATES_PER_VERTEX = 12
_MAX_RING = 48  # average size of a vertex's 2-ring neighbourhood we have room for (about 19 on our meshes)
_RAW_PER_VERTEX = 32  # room for a vertex's faces that pass the tests before the rest-pose filter
_GRID_CELLS = 1 << 16  # most cells of the collision grid (coarser cells when a garment's bounds need more)
# A grid cell, in units of the search's cell size: half of one, and a quarter along x (the rows a face scans, where
# more cells cost no more lookups), so that the cells a face looks in hold few vertices that are not near it
_GRID_CELL_SHAPE = (0.25, 0.5, 0.5)
_EPS = 1e-9
# a still vertex's candidates whose nearest face points are closer than this (in thicknesses) push it alike
_SAME_POINT = 0.1
_MAX_FACE_CELLS = 8  # how far a face's search reaches per axis, in search cells (near its rest size: 4 at most)
# Collision tolerances. No pair farther than this from a face's plane is a candidate: it bounds a face's search when
# the travel estimates are large (fast grippers, a blown-up step)
MAX_REACH_M = 0.03
# a vertex's expected travel until the next search, and how far it may be off that on each side, are capped at these
# shares of the max reach: its path box is at most the max reach wide per axis
_MAX_TRAVEL_REACH, _MAX_GROW_REACH = 0.5, 0.25
_MIN_CELL_REACH = 0.5  # the search cell is at least this share of the max reach: a path box spans at most 3 per axis
# a pair is searched for at least this many thicknesses from the face's plane: half a thickness beyond the contact
# distance, for what the travel estimates miss
_MIN_REACH_THICKNESSES = 1.5
# a vertex counts as over a face up to this margin beyond its edges (barycentric: all coordinates above minus this,
# the face scaled by 1 + 3 x 0.05 about its centre), so that one sliding across an edge between searches keeps a
# contact; the scaled face's box is at most _FACE_BOX_SLACK of the face's largest extent larger on each side
_BARY_MARGIN = 0.05
_FACE_BOX_SLACK = 2 * _BARY_MARGIN
_TRAVEL_UNCERTAINTY = 0.5  # a travel estimate (the last step's, a gripper's) may be off by this share of the travel

vec3 = ti.types.vector(3, ti.f32)


@ti.func
def _grid_cells(lo, hi, size):
    """At least the number of cells of this size that a grid over the box from lo to hi needs."""
    extent = (hi - lo) / size + 2.0
    return extent[0] * extent[1] * extent[2]


@ti.func
def _linear(q, origin, dims):
    """A grid cell's index, x fastest."""
    r = q - origin
    return r[0] + dims[0] * (r[1] + dims[1] * r[2])


@ti.func
def _boxes_overlap(lo_a, hi_a, lo_b, hi_b):
    """Whether two boxes overlap (touching counts). Written per component: a vector's ``all()`` makes constant
    vectors, which a parallel loop reloads from memory on every use."""
    return (lo_a[0] <= hi_b[0] and lo_a[1] <= hi_b[1] and lo_a[2] <= hi_b[2] and hi_a[0] >= lo_b[0]
            and hi_a[1] >= lo_b[1] and hi_a[2] >= lo_b[2])  # fmt: skip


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


@dataclass(frozen=True)
class StepParams:
    """What a control step depends on besides the grippers' motion: fixed by the config, the material and the
    garment, so built once per reset, and passed by name (two swapped floats would silently change the physics)."""

    dt_s: float  # one substep's
    substeps: int  # per control step
    damping_factor: float  # the share of a free vertex's velocity kept per substep
    gravity_m_s2: float
    thickness_m: float  # collision distance between cloth surfaces (the table's: half of it)
    self_collision: bool
    mu_static: float  # table friction
    mu_dynamic: float
    mu_cloth: float  # cloth-on-cloth friction
    cell_m: float  # the collision search's cell: at least a face's longest edge
    still_m: float  # a vertex that may have moved less than this since it was last active keeps its pairs
    max_reach_m: float = MAX_REACH_M


class _Phases(NamedTuple):
    """A control step's phases: ti.funcs inlined into one kernel, or kernels of their own."""

    one_kernel: bool
    begin_step: Callable
    mark_active: Callable
    find_candidates: Callable
    substep: Callable
    end_step: Callable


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
        self.inv_denominator = ti.field(ti.f32, C)  # 1 / (w_i + w_j + compliance / dt^2), per control step
        self.colour_start = ti.field(ti.i32, MAX_COLOURS + 1)
        self.face = ti.Vector.field(3, ti.i32, F)
        self.cell_count = ti.field(ti.i32, 2 * _GRID_CELLS)  # the grid's cells: active vertices', then still ones'
        self.cell_start = ti.field(ti.i32, 2 * _GRID_CELLS + 1)
        self.cell_fill = ti.field(ti.i32, 2 * _GRID_CELLS)
        self.box_lo = ti.Vector.field(3, ti.f32, V)  # a vertex's path box until the next search
        self.box_hi = ti.Vector.field(3, ti.f32, V)
        self.hashed = ti.field(ti.i32, V)  # vertex ids by the cell of their path box's lowest corner
        self.hashed_lo = ti.Vector.field(3, ti.f32, V)  # their path's box
        self.hashed_hi = ti.Vector.field(3, ti.f32, V)
        self.x_step = ti.Vector.field(3, ti.f32, V)  # positions at the start of the control step
        # travel in the last control step; a held vertex's: its gripper's in this one
        self.motion = ti.Vector.field(3, ti.f32, V)
        self.uncertain = ti.field(ti.f32, V)  # how far a travel estimate may be off: half that travel
        self.travel = ti.Vector.field(3, ti.f32, V)  # expected travel until the next search
        self.grow = ti.field(ti.f32, V)  # how far the vertex may be off that
        self.raw_face = ti.field(ti.i32, (V, _RAW_PER_VERTEX))
        self.raw_signed = ti.field(ti.f32, (V, _RAW_PER_VERTEX))
        self.n_raw = ti.field(ti.i32, V)
        self.x_ref = ti.Vector.field(3, ti.f32, V)  # where the vertex was when it was last active
        self.active = ti.field(ti.i32, V)  # may have moved since: its pairs are searched again
        self.previous_distance = ti.field(ti.f32, (V, K))
        self.candidate = ti.field(ti.i32, (V, K))
        self.candidate_distance = ti.field(ti.f32, (V, K))
        self.candidate_side = ti.field(ti.f32, (V, K))
        self.candidate_point = ti.Vector.field(3, ti.f32, (V, K))  # the face point nearest the vertex, at search
        self.n_candidates = ti.field(ti.i32, V)
        # each candidate face's corners, stored with it: every substep's contacts read them (one load fewer)
        self.candidate_corners = ti.Vector.field(3, ti.i32, (V, K))
        self.previous = ti.field(ti.i32, (V, K))  # last search's candidates, whose recorded sides persist
        self.previous_side = ti.field(ti.f32, (V, K))
        self.n_previous = ti.field(ti.i32, V)
        self.ring_start = ti.field(ti.i32, V + 1)
        self.ring_id = ti.field(ti.i32, V * _MAX_RING)
        # substeps since the last collision search: the searches keep their spacing across control steps
        self.since_search = ti.field(ti.i32, ())
        # the search grid, handed from the binning to the faces' pass through fields (see _face_pass)
        self.grid_box = ti.Vector.field(3, ti.f32, 3)  # lowest corner, highest corner, cell size (metres)
        self.grid_shape = ti.Vector.field(3, ti.i32, 2)  # first cell, cells per axis
        self.grid_used = ti.field(ti.i32, ())  # cells in use
        self.grid_reach = ti.Vector.field(3, ti.f32, 2)  # per axis: the widest path box of an active vertex, of a still one
        self.n_vertices = 0
        self.n_faces = 0
        self._phase_funcs = _Phases(True, self._begin_step, self._mark_active, self._find_candidates, self._substep,
                                    self._end_step)  # fmt: skip
        self._phase_kernels = _Phases(False, self._begin_step_kernel, self._mark_active_kernel,
                                      self._find_candidates_kernel, self._substep_kernel, self._end_step_kernel)
        self._launched = False  # a step's kernels: compiled on the first launch (see compiling_notice)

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
        self.dx.fill(0.0)
        self.contacts.fill(0.0)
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
        self.assume_motion(0.0)
        self.x_ref.fill(np.inf)  # every vertex is active at the first search
        self.search_next_substep()

    def positions(self) -> np.ndarray:
        return self._read_vectors(self.x)

    def velocities(self) -> np.ndarray:
        return self._read_vectors(self.v)

    def _read_vectors(self, field) -> np.ndarray:
        """The loaded garment's rows of a per-vertex vector field (``to_numpy`` would copy the whole capacity)."""
        out = np.empty((self.n_vertices, 3), np.float64)
        self._copy_rows(field, self.n_vertices, out)
        return out

    @ti.kernel
    def _copy_rows(self, field: ti.template(), n: ti.i32, out: ti.types.ndarray(dtype=ti.f64, ndim=2)):
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            for d in ti.static(range(3)):
                out[i, d] = field[i][d]

    def grasped_mask(self) -> np.ndarray:
        """Per vertex: 1 while held by a gripper."""
        return (self.grasped_by.to_numpy()[: self.n_vertices] >= 0).astype(np.int8)

    def set_grasp(self, grasped_by: np.ndarray, offsets: np.ndarray) -> None:
        """Per vertex: -1 or the gripper index holding it, and its offset from that gripper."""
        self.grasped_by.from_numpy(_pad(grasped_by, self.max_vertices, np.int32, fill=-1))
        self.grasp_offset.from_numpy(_pad(offsets, self.max_vertices))
        self._refresh_inverse_mass(self.n_vertices)
        self.search_next_substep()  # held vertices now move with their gripper

    def hold_still(self) -> None:
        """Stop every vertex where it is (a garment put to sleep; its next step starts from rest)."""
        self.v.fill(0.0)

    def search_next_substep(self) -> None:
        """Search collision candidates before the next substep, whenever the last search was."""
        self.since_search[None] = 1 << 30

    @ti.kernel
    def _refresh_inverse_mass(self, n: ti.i32):
        for i in range(n):
            self.w[i] = self.inv_mass[i] if self.grasped_by[i] < 0 else 0.0

    # ---- one control step ----------------------------------------------------------------------------------
    def step(self, params: StepParams, *, starts: tuple[np.ndarray, np.ndarray],
             ends: tuple[np.ndarray, np.ndarray], searches: int) -> float:  # fmt: skip
        """``params.substeps`` substeps while the grippers move from ``starts`` to ``ends`` (left, right), with
        ``searches`` collision candidate searches spread over them; returns the largest travel of a free vertex.

        Candidates: see :meth:`_find_candidates`. On the CPU the whole step is one kernel launch (a launch costs
        about as much as a substep's work); elsewhere a kernel per phase (:meth:`_control_step` drives both).
        """
        p = params
        arguments = dict(
            n=self.n_vertices, n_faces=self.n_faces, every=max(1, p.substeps // searches),
            left0=starts[0], right0=starts[1], left1=ends[0], right1=ends[1],
            dt_s=p.dt_s, substeps=p.substeps, damping_factor=p.damping_factor, gravity_m_s2=p.gravity_m_s2,
            thickness_m=p.thickness_m, self_collision=bool(p.self_collision), mu_static=p.mu_static,
            mu_dynamic=p.mu_dynamic, mu_cloth=p.mu_cloth, cell_m=max(p.cell_m, _MIN_CELL_REACH * p.max_reach_m),
            still_m=p.still_m, max_reach_m=p.max_reach_m,
        )  # fmt: skip
        if not self._launched:
            with compiling_notice(_KERNELS):
                largest = self._launch(arguments)
            self._launched = True
            return largest
        return self._launch(arguments)

    def _launch(self, arguments: dict) -> float:
        if _SERIAL:
            return self._step_serial(**arguments)
        return self._control_step(phases=self._phase_kernels, **arguments)

    @ti.kernel
    def _step_serial(self, n: ti.i32, n_faces: ti.i32, every: ti.i32, left0: vec3, right0: vec3, left1: vec3,
                     right1: vec3, dt_s: ti.f32, substeps: ti.i32, damping_factor: ti.f32, gravity_m_s2: ti.f32,
                     thickness_m: ti.f32, self_collision: ti.template(), mu_static: ti.f32, mu_dynamic: ti.f32,
                     mu_cloth: ti.f32, cell_m: ti.f32, still_m: ti.f32, max_reach_m: ti.f32) -> ti.f32:  # fmt: skip
        return self._control_step(
            phases=self._phase_funcs, n=n, n_faces=n_faces, every=every, left0=left0, right0=right0, left1=left1,
            right1=right1, dt_s=dt_s, substeps=substeps, damping_factor=damping_factor, gravity_m_s2=gravity_m_s2,
            thickness_m=thickness_m, self_collision=self_collision, mu_static=mu_static, mu_dynamic=mu_dynamic,
            mu_cloth=mu_cloth, cell_m=cell_m, still_m=still_m, max_reach_m=max_reach_m,
        )  # fmt: skip

    @ti.pyfunc
    def _control_step(self, phases: ti.template(), n, n_faces, every, left0, right0, left1, right1, dt_s, substeps,
                      damping_factor, gravity_m_s2, thickness_m, self_collision: ti.template(), mu_static, mu_dynamic,
                      mu_cloth, cell_m, still_m, max_reach_m):  # fmt: skip
        """A control step's substeps and searches, searched every ``every`` substeps (the spacing kept across
        steps). Written once for both paths: compiled into one kernel with the phases' ti.funcs, or run in Python
        with a kernel per phase, so that each phase's loops are a kernel's outermost loops and run in parallel."""
        phases.begin_step(n=n, left_travel=left1 - left0, right_travel=right1 - right0, dt_s=dt_s)
        since = self.since_search[None]
        if ti.static(phases.one_kernel):
            ti.loop_config(serialize=True)  # the substeps in order (a kernel's outermost loop would run in parallel)
        for s in range(substeps):
            if ti.static(self_collision):
                if since >= every:
                    since = 0
                    active = phases.mark_active(n=n, fraction=every / substeps, interval_s=every * dt_s,
                                                still_m=still_m, max_travel_m=_MAX_TRAVEL_REACH * max_reach_m,
                                                max_grow_m=_MAX_GROW_REACH * max_reach_m)  # fmt: skip
                    if active > 0:
                        phases.find_candidates(n=n, n_faces=n_faces, cell_m=cell_m, thickness_m=thickness_m,
                                               max_reach_m=max_reach_m)  # fmt: skip
                since += 1
            u = (s + 1) / substeps
            phases.substep(n=n, dt_s=dt_s, damping_factor=damping_factor, gravity_m_s2=gravity_m_s2,
                           left=left0 + u * (left1 - left0), right=right0 + u * (right1 - right0),
                           thickness_m=thickness_m, self_collision=self_collision, mu_static=mu_static,
                           mu_dynamic=mu_dynamic, mu_cloth=mu_cloth)  # fmt: skip
        self.since_search[None] = since
        return phases.end_step(n=n)

    @ti.kernel
    def _begin_step_kernel(self, n: ti.i32, left_travel: vec3, right_travel: vec3, dt_s: ti.f32):
        self._begin_step(n=n, left_travel=left_travel, right_travel=right_travel, dt_s=dt_s)

    @ti.kernel
    def _mark_active_kernel(self, n: ti.i32, fraction: ti.f32, interval_s: ti.f32, still_m: ti.f32,
                            max_travel_m: ti.f32, max_grow_m: ti.f32) -> ti.i32:  # fmt: skip
        return self._mark_active(n=n, fraction=fraction, interval_s=interval_s, still_m=still_m,
                                 max_travel_m=max_travel_m, max_grow_m=max_grow_m)  # fmt: skip

    @ti.kernel
    def _find_candidates_kernel(self, n: ti.i32, n_faces: ti.i32, cell_m: ti.f32, thickness_m: ti.f32,
                                max_reach_m: ti.f32):  # fmt: skip
        self._find_candidates(n=n, n_faces=n_faces, cell_m=cell_m, thickness_m=thickness_m, max_reach_m=max_reach_m)

    @ti.kernel
    def _substep_kernel(self, n: ti.i32, dt_s: ti.f32, damping_factor: ti.f32, gravity_m_s2: ti.f32, left: vec3,
                        right: vec3, thickness_m: ti.f32, self_collision: ti.template(), mu_static: ti.f32,
                        mu_dynamic: ti.f32, mu_cloth: ti.f32):  # fmt: skip
        self._substep(n=n, dt_s=dt_s, damping_factor=damping_factor, gravity_m_s2=gravity_m_s2, left=left,
                      right=right, thickness_m=thickness_m, self_collision=self_collision, mu_static=mu_static,
                      mu_dynamic=mu_dynamic, mu_cloth=mu_cloth)  # fmt: skip

    @ti.kernel
    def _end_step_kernel(self, n: ti.i32) -> ti.f32:
        return self._end_step(n=n)

    # ---- one substep ---------------------------------------------------------------------------------------
    @ti.func
    def _substep(self, n, dt_s, damping_factor, gravity_m_s2, left, right, thickness_m, self_collision: ti.template(),
                 mu_static, mu_dynamic, mu_cloth):
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):  # predict
            self.x_prev[i] = self.x[i]
            g = self.grasped_by[i]
            if g >= 0:
                self.x[i] = (left if g == 0 else right) + self.grasp_offset[i]
            else:
                self.v[i] = self.v[i] * damping_factor + ti.Vector([0.0, 0.0, -gravity_m_s2]) * dt_s
                self.x[i] += self.v[i] * dt_s

        for colour in ti.static(range(MAX_COLOURS)):  # distance constraints, Gauss-Seidel by colour
            ti.loop_config(serialize=_SERIAL)
            for k in range(self.colour_start[colour], self.colour_start[colour + 1]):
                i, j = self.pair[k][0], self.pair[k][1]
                d = self.x[i] - self.x[j]
                length2 = d.dot(d)
                if length2 > _EPS * _EPS:
                    inv_length = 1.0 / ti.sqrt(length2)
                    # XPBD: lambda = -C / (w_i + w_j + alpha / dt^2), C = |d| - rest; the step along d / |d|
                    step = d * (-(length2 * inv_length - self.rest_length[k]) * inv_length * self.inv_denominator[k])
                    self.x[i] += self.w[i] * step
                    self.x[j] -= self.w[j] * step

        # a compile-time branch: loops inside a run-time `if` would not be outermost, so never parallel
        if ti.static(self_collision):
            ti.loop_config(serialize=_SERIAL)  # corrections also go to the face's vertices (atomic when parallel)
            for i in range(n):  # vertex-triangle: restore `thickness` on the side recorded at detection
                for k in range(self.n_candidates[i]):
                    f = self.candidate_corners[i, k]
                    a, b, c = self.x[f[0]], self.x[f[1]], self.x[f[2]]
                    normal = (b - a).cross(c - a)
                    ln = normal.norm()
                    if ln > _EPS:
                        normal /= ln
                        side = self.candidate_side[i, k]
                        gap = (self.x[i] - a).dot(normal) * side
                        bary = _barycentric(self.x[i], a, b, c)
                        if gap < thickness_m and bary.min() >= -_BARY_MARGIN:
                            bary = ti.max(bary, 0.0)
                            bary /= bary.sum()
                            # an inequality constraint on (vertex, face point), shared by inverse mass
                            w_face = ti.Vector([self.w[f[0]], self.w[f[1]], self.w[f[2]]])
                            wf = bary[0] ** 2 * w_face[0] + bary[1] ** 2 * w_face[1] + bary[2] ** 2 * w_face[2]
                            wsum = self.w[i] + wf
                            if wsum > 0.0:
                                # no vertex moves further than the penetration: where the vertex and the face's
                                # near corners are held, the free far corner's share would be 1 / its weight
                                share = ti.max(self.w[i], (bary * w_face).max())
                                depth = thickness_m - gap
                                push = normal * side * depth
                                # Coulomb friction, position-based like the table's: the vertex's slide over the
                                # face point this substep, along the face, is taken back up to mu x the depth
                                slide = self.x[i] - self.x_prev[i]
                                for m in ti.static(range(3)):
                                    slide -= bary[m] * (self.x[f[m]] - self.x_prev[f[m]])
                                slide -= slide.dot(normal) * normal
                                ls = slide.norm()
                                if ls > _EPS:
                                    push -= slide * ti.min(mu_cloth * depth / ls, 1.0)
                                push /= ti.max(wsum, share)
                                self.dx[i] += self.w[i] * push
                                self.contacts[i] += 1.0
                                for m in ti.static(range(3)):
                                    self.dx[f[m]] -= bary[m] * self.w[f[m]] * push
                                    self.contacts[f[m]] += bary[m]

        half = 0.5 * thickness_m
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):  # the contacts' corrections, table at z = 0 with friction, then velocities
            if ti.static(self_collision):  # overlapping contacts averaged (Jacobi) so that they do not overshoot
                self.x[i] += self.dx[i] / ti.max(1.0, self.contacts[i])
                self.dx[i], self.contacts[i] = ti.Vector([0.0, 0.0, 0.0]), 0.0  # ready for the next substep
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
            self.v[i] = (self.x[i] - self.x_prev[i]) / dt_s

    # ---- collision candidates, searched as often as the motion needs ----------------------------------------
    def assume_motion(self, travel_m: float) -> None:
        """Before any step has been measured: each vertex may travel this far in any direction per step."""
        self.motion.fill(0.0)
        self.uncertain.fill(travel_m)

    @ti.func
    def _begin_step(self, n, left_travel, right_travel, dt_s):
        """Record where the step starts; a held vertex will move as its gripper does this step. The constraints'
        XPBD denominators are fixed for the step (the inverse masses change only between steps)."""
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            self.x_step[i] = self.x[i]
            g = self.grasped_by[i]
            if g >= 0:
                self.motion[i] = left_travel if g == 0 else right_travel
                self.uncertain[i] = _TRAVEL_UNCERTAINTY * self.motion[i].norm()
        inv_dt2 = 1.0 / (dt_s * dt_s)
        ti.loop_config(serialize=_SERIAL)
        for k in range(self.colour_start[MAX_COLOURS]):
            i, j = self.pair[k][0], self.pair[k][1]
            wsum = self.w[i] + self.w[j]
            self.inv_denominator[k] = 0.0
            if wsum > 0.0:
                self.inv_denominator[k] = 1.0 / (wsum + self.compliance[k] * inv_dt2)

    @ti.func
    def _end_step(self, n):
        """Each vertex's travel over the step (the next step's estimate); returns the largest of the free ones."""
        largest = 0.0
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            moved = self.x[i] - self.x_step[i]
            self.motion[i] = moved
            self.uncertain[i] = _TRAVEL_UNCERTAINTY * moved.norm()
            if self.grasped_by[i] < 0:
                ti.atomic_max(largest, moved.norm())
        return largest

    @ti.func
    def _mark_active(self, n, fraction, interval_s, still_m, max_travel_m, max_grow_m):
        """Each vertex's expected travel until the next search, ``interval_s`` away (``fraction`` of the step):
        a held vertex's is its gripper's, a free vertex's its velocity's (the last step's mean motion lags it: with
        that, free vertices left the boxes searched around them 17 times as often in a half fold). Marks the
        vertices that may have moved since they were last active; returns how many."""
        active = 0
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            travel = fraction * self.motion[i] if self.grasped_by[i] >= 0 else interval_s * self.v[i]
            length = travel.norm()
            if length > max_travel_m:
                travel *= max_travel_m / length
            self.travel[i] = travel
            self.grow[i] = ti.min(fraction * self.uncertain[i], max_grow_m)
            self.active[i] = 0
            if travel.norm() + self.grow[i] + (self.x[i] - self.x_ref[i]).norm() > still_m:
                self.active[i] = 1
                self.x_ref[i] = self.x[i]
                active += 1
        return active

    @ti.func
    def _find_candidates(self, n, n_faces, cell_m, thickness_m, max_reach_m):
        """Faces near each vertex (projection inside the face), its rest-pose neighbours excluded.

        Until the next search a vertex is expected to travel as :meth:`_mark_active` says, give or take half its
        last step's travel scaled to the interval (``grow``); a face travels with its corners. A pair is a
        candidate when the vertex is within reach of the face's plane now or at its expected place at the next
        search, or crosses the plane in between: reach is the thickness plus both uncertainties, at least
        ``_MIN_REACH_THICKNESSES``; pairs farther than ``max_reach_m`` now are left out. Co-moving cloth thus needs
        no more reach than still cloth. Vertices are binned once each, by the lowest corner of their path's box, into
        a dense grid over all their boxes; each face visits the cells of its path's box grown by its reach along its
        normal, and below it by the widest vertex box (a still face: only the active vertices there), and tests the
        boxes there. A still vertex keeps its candidates among still faces.
        """
        self._bin_vertices(n, cell_m)
        self._face_pass(n_faces, cell_m, thickness_m, max_reach_m)
        self._merge_candidates(n, thickness_m)

    @ti.func
    def _bin_vertices(self, n, cell_m):
        """Keep the last candidates as previous ones and bin the vertices' path boxes into the grid."""
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            self.n_previous[i] = self.n_candidates[i]
            for k in range(self.n_candidates[i]):
                self.previous[i, k] = self.candidate[i, k]
                self.previous_side[i, k] = self.candidate_side[i, k]
                self.previous_distance[i, k] = self.candidate_distance[i, k]
            self.n_raw[i] = 0
        # Bin the vertices into a dense grid over their path boxes' bounds, each once, by the cell of its box's
        # lowest corner: active vertices first, then the still ones, each part sorted by cell with x fastest, so
        # that the cells of a row of a face's box are one contiguous run of entries (no per-cell lookups). A face
        # finds the boxes it overlaps by looking as far below its own box as the part's widest box.
        grid_lo = ti.Vector([np.inf, np.inf, np.inf])
        grid_hi = -grid_lo
        reach_active, reach_still = ti.Vector([0.0, 0.0, 0.0]), ti.Vector([0.0, 0.0, 0.0])
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            box_lo, box_hi = self._path_box(i)
            self.box_lo[i], self.box_hi[i] = box_lo, box_hi
            ti.atomic_min(grid_lo, box_lo)  # a reduction when the loop runs in parallel
            ti.atomic_max(grid_hi, box_hi)
            if self.active[i]:
                ti.atomic_max(reach_active, box_hi - box_lo)
            else:
                ti.atomic_max(reach_still, box_hi - box_lo)
        size = cell_m * ti.Vector(_GRID_CELL_SHAPE)
        cells, tries = _grid_cells(grid_lo, grid_hi, size), 0
        while cells > _GRID_CELLS and tries < 64:  # a blown-up garment: coarser cells
            size *= ti.max(1.1, ti.pow(cells / _GRID_CELLS, 1.0 / 3.0))
            cells, tries = _grid_cells(grid_lo, grid_hi, size), tries + 1
        origin = ti.floor(grid_lo / size, ti.i32)
        dims = ti.floor(grid_hi / size, ti.i32) - origin + 1
        used = dims[0] * dims[1] * dims[2]
        if not ((dims >= 1).all() and (dims <= _GRID_CELLS).all() and used <= _GRID_CELLS):
            origin, dims, used = ti.Vector([0, 0, 0]), ti.Vector([1, 1, 1]), 1  # non-finite positions: one cell
        self.grid_box[0], self.grid_box[1], self.grid_box[2] = grid_lo, grid_hi, size
        self.grid_shape[0], self.grid_shape[1] = origin, dims
        self.grid_used[None] = used
        # rounding must not cost a pair whose boxes just touch: the reach is widened by a micrometre
        self.grid_reach[0], self.grid_reach[1] = reach_active + 1e-6, reach_still + 1e-6
        ti.loop_config(serialize=_SERIAL)
        for s in range(2 * used):
            self.cell_count[s] = 0
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            self.cell_count[self._vertex_slot(i, size, origin, dims, used)] += 1
        ti.loop_config(serialize=True)  # prefix sum: serial on every backend
        for s in range(2 * used):
            self.cell_start[s + 1] = self.cell_start[s] + self.cell_count[s]
            self.cell_fill[s] = self.cell_start[s]
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            e = ti.atomic_add(self.cell_fill[self._vertex_slot(i, size, origin, dims, used)], 1)
            self.hashed[e], self.hashed_lo[e], self.hashed_hi[e] = i, self.box_lo[i], self.box_hi[i]

    @ti.func
    def _face_pass(self, n_faces, cell_m, thickness_m, max_reach_m):
        """Each face tests the vertices binned near it and records the pairs that pass in their raw lists."""
        ti.loop_config(serialize=_SERIAL)
        for f in range(n_faces):
            # Read from fields inside the loop: values from the kernel's top level become global temporaries,
            # which a parallel loop reloads on every use (measured: docs/simulator-performance.md)
            grid_lo, grid_hi, size = self.grid_box[0], self.grid_box[1], self.grid_box[2]
            origin, dims, used = self.grid_shape[0], self.grid_shape[1], self.grid_used[None]
            t = self.face[f]
            a, b, c = self.x[t[0]], self.x[t[1]], self.x[t[2]]
            e0, e1 = b - a, c - a
            normal = e0.cross(e1)
            ln = normal.norm()
            d00, d01, d11 = e0.dot(e0), e0.dot(e1), e1.dot(e1)
            det = d00 * d11 - d01 * d01
            if ln > _EPS and det > _EPS * _EPS:
                normal /= ln
                inv = 1.0 / det
                active = self.active[t[0]] | self.active[t[1]] | self.active[t[2]]
                face_travel = (self.travel[t[0]] + self.travel[t[1]] + self.travel[t[2]]) / 3.0
                face_grow = ti.max(self.grow[t[0]], self.grow[t[1]], self.grow[t[2]])
                lo_x, hi_x = ti.min(a, b, c), ti.max(a, b, c)
                for m in ti.static(range(3)):
                    end = self.x[t[m]] + self.travel[t[m]]
                    lo_x, hi_x = ti.min(lo_x, end), ti.max(hi_x, end)
                # The points within reach of the face's plane whose projection lies inside it (up to _BARY_MARGIN:
                # the scaled face, whose box is at most _FACE_BOX_SLACK of the face's size larger) form a prism: its
                # box is that box grown by the reach times the normal's components.
                slack = _FACE_BOX_SLACK * (ti.max(a, b, c) - ti.min(a, b, c)).max()
                least_reach = _MIN_REACH_THICKNESSES * thickness_m
                grown = ti.max(thickness_m + face_grow, least_reach) * ti.abs(normal) + slack
                lo_x -= grown
                # a torn or non-finite face must not stall the search: it reaches at most this far
                hi_x = ti.min(hi_x + grown, lo_x + _MAX_FACE_CELLS * cell_m)
                if _boxes_overlap(lo_x, hi_x, grid_lo, grid_hi):
                    hi = self._grid_cell(hi_x, size, origin, dims)
                    for part in ti.static(range(2)):  # a still face: only the active vertices
                        if part == 0 or active:
                            lo = self._grid_cell(lo_x - self.grid_reach[part], size, origin, dims)
                            for qz in range(lo[2], hi[2] + 1):
                                for qy in range(lo[1], hi[1] + 1):
                                    row = part * used + _linear(ti.Vector([lo[0], qy, qz]), origin, dims)
                                    for e in range(self.cell_start[row], self.cell_start[row + hi[0] - lo[0] + 1]):
                                        if _boxes_overlap(lo_x, hi_x, self.hashed_lo[e], self.hashed_hi[e]):
                                            i = self.hashed[e]
                                            # the face's own corners are in its box: skipped before the pair test
                                            if i != t[0] and i != t[1] and i != t[2]:
                                                p, w, g = self.x[i], self.travel[i], self.grow[i]
                                                reach = ti.min(ti.max(thickness_m + g + face_grow, least_reach),
                                                               max_reach_m)  # fmt: skip
                                                self._test_pair(i, f, p - a, p + w - a - face_travel, reach,
                                                                max_reach_m, normal, e0, e1, d00, d01, d11,
                                                                inv)  # fmt: skip

    @ti.func
    def _merge_candidates(self, n, thickness_m):
        """Each vertex's candidates: the still faces it keeps, then its raw pairs beyond its rest neighbourhood."""
        ti.loop_config(serialize=_SERIAL)
        for i in range(n):
            count = 0
            if self.active[i] == 0:  # still: keep the faces that are still too
                for k in range(self.n_previous[i]):
                    f = self.previous[i, k]
                    t = self.face[f]
                    if self.active[t[0]] + self.active[t[1]] + self.active[t[2]] == 0:
                        count = self._insert_candidate(i, count, f, self.previous_distance[i, k],
                                                       self.previous_side[i, k])  # fmt: skip
            for k in range(ti.min(self.n_raw[i], _RAW_PER_VERTEX)):
                f, signed = self.raw_face[i, k], self.raw_signed[i, k]
                if not self._rest_neighbours(i, self.face[f]):
                    # A pair already in contact keeps its side, so a vertex that sank into a face
                    # is pushed back out rather than locked in on the wrong side.
                    side = 1.0 if signed >= 0 else -1.0
                    for m in range(self.n_previous[i]):
                        if self.previous[i, m] == f:
                            side = self.previous_side[i, m]
                    count = self._insert_candidate(i, count, f, ti.abs(signed), side)
            # only a still vertex's: a sliding one leaves the kept face for a dropped one before the next search
            # (dropping the moving ones' too doubled the faces crossed: docs/simulator-performance.md)
            if self.active[i] == 0:
                count = self._drop_same_points(i, count, _SAME_POINT * thickness_m)
            self.n_candidates[i] = count
            for k in range(count):
                self.candidate_corners[i, k] = self.face[self.candidate[i, k]]

    @ti.func
    def _drop_same_points(self, i, count, tolerance):
        """Keep one of the candidates whose nearest face points coincide: a vertex over a vertex of the other
        layer lies over all the faces around it, and over an edge over both its faces, each pushing it the same way.
        Returns the new count (the order, by distance, is kept)."""
        kept = 0
        for k in range(count):
            t = self.face[self.candidate[i, k]]
            a, b, c = self.x[t[0]], self.x[t[1]], self.x[t[2]]
            bary = ti.max(_barycentric(self.x[i], a, b, c), 0.0)
            point = (bary[0] * a + bary[1] * b + bary[2] * c) / ti.max(bary.sum(), _EPS)
            same = False
            for j in range(kept):
                if (point - self.candidate_point[i, j]).norm() < tolerance:
                    same = True
            if not same:
                self.candidate[i, kept] = self.candidate[i, k]
                self.candidate_distance[i, kept] = self.candidate_distance[i, k]
                self.candidate_side[i, kept] = self.candidate_side[i, k]
                self.candidate_point[i, kept] = point
                kept += 1
        return kept

    @ti.func
    def _test_pair(self, i, f, d, d_next, reach_m, max_reach_m, normal, e0, e1, d00, d01, d11, inv):
        """Record face f for vertex i if within ``reach_m`` of its plane now or at the next search, or crossing it
        in between (``d``, ``d_next``: from the face's first corner), with its projection inside the face."""
        signed, signed_next = d.dot(normal), d_next.dot(normal)
        if (ti.min(ti.abs(signed), ti.abs(signed_next)) < reach_m or signed * signed_next <= 0.0) and ti.abs(
            signed
        ) < max_reach_m:
            if self._inside(d, e0, e1, d00, d01, d11, inv) or self._inside(d_next, e0, e1, d00, d01, d11, inv):
                k = ti.atomic_add(self.n_raw[i], 1)
                if k < _RAW_PER_VERTEX:
                    self.raw_face[i, k] = f
                    self.raw_signed[i, k] = signed

    @ti.func
    def _inside(self, d, e0, e1, d00, d01, d11, inv) -> ti.i32:
        d20, d21 = d.dot(e0), d.dot(e1)
        v = (d11 * d20 - d01 * d21) * inv
        w = (d00 * d21 - d01 * d20) * inv
        return ti.min(v, w, 1.0 - v - w) >= -_BARY_MARGIN

    @ti.func
    def _rest_neighbours(self, i, t):
        """Whether a vertex of face ``t`` lies in vertex i's rest-pose neighbourhood (its two rings)."""
        near = False
        first, last = self.ring_start[i], self.ring_start[i + 1]  # never empty: a ring holds its vertex
        # The ring's ids are sorted, and the layers' vertices are numbered apart: a face of the other layer has no
        # corner within the ring's id range (true of most pairs that are not neighbours)
        lowest, highest = self.ring_id[first], self.ring_id[last - 1]
        if ((lowest <= t[0] and t[0] <= highest) or (lowest <= t[1] and t[1] <= highest)
                or (lowest <= t[2] and t[2] <= highest)):  # fmt: skip
            for q in range(first, last):
                r = self.ring_id[q]
                if r == t[0] or r == t[1] or r == t[2]:
                    near = True
        return near

    @ti.func
    def _grid_cell(self, p, size, origin, dims):
        """The grid cell holding point p (clamped to the grid)."""
        return ti.min(ti.max(ti.floor(p / size, ti.i32), origin), origin + dims - 1)

    @ti.func
    def _vertex_slot(self, i, size, origin, dims, used):
        """Vertex i's cell in the grid's parts (active vertices' cells, then still ones'): its path box's lowest
        corner's."""
        return (1 - self.active[i]) * used + _linear(self._grid_cell(self.box_lo[i], size, origin, dims), origin, dims)

    @ti.func
    def _path_box(self, i):
        """The box around vertex i's path until the next search."""
        p, w, g = self.x[i], self.travel[i], self.grow[i]
        return ti.min(p, p + w) - g, ti.max(p, p + w) + g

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
