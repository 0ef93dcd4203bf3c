"""The environment API every policy uses: reset with a garment, step with an 8-d action, read the state.

Frame: metres, z up, the table is the plane z = 0, the garment starts centred at the origin.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from scipy.spatial.transform import Rotation

from stages.garments.keypoints import mirror_name
from stages.garments.mesh import GarmentMesh

from .action import GRIPPERS, make_action, parse_action
from .backend import Backend, init_taichi
from .grippers import HOME_M, Gripper, GripperConfig, grasp_succeeded, vertices_in_jaws
from .material import ClothMaterial, MaterialRanges
from .topology import ClothTopology, build_topology

if TYPE_CHECKING:
    from .solver import StepParams

_UNKNOWN_MOTION_M = 0.05  # assumed cloth travel per step before the first step has been measured
# how far a vertex may be off its expected travel (none) in the first step: the assumed travel, and half again as
# a measured travel's estimate may be off by half of it
_UNKNOWN_UNCERTAINTY_M = 1.5 * _UNKNOWN_MOTION_M
_STILL_THICKNESSES = 0.1  # a vertex that moved less than this since its last collision search is still
# Collision searches: as often as the motion needs, about once per this many thicknesses of the fastest free
# vertex's travel in the last step (the margin a search keeps beyond the contact distance), at most
# `collision_detections` times a step (faster motion: the search's travel estimates cover it)
_SEARCH_TRAVEL_THICKNESSES = 0.5


class SimConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    backend: Backend = "cpu"
    control_dt_s: float = Field(0.05, gt=0, le=0.5, description="simulated time per env step (one action)")
    substeps: int = Field(20, ge=1, le=200, description="solver substeps per env step")
    # 4 per 0.05 s keeps a half fold's crossed faces well under the 2 % the tests allow (the figures per setting:
    # docs/simulator-performance.md)
    collision_detections: int = Field(
        4, ge=1, le=200,
        description="how often self-collision candidates are searched at most: every substeps // n substeps "
        "(n = 4 at 20 substeps: every 5th substep; more: fewer leaks)",
    )
    self_collision: bool = True
    # a 4K shirt laid flat (a perfect reset) moves slower than this everywhere after about 15 steps (0.75 s)
    sleep_speed_m_s: float = Field(
        4e-4, ge=0,
        description="while nothing is held and no free vertex moved faster than this over the last step, the garment "
        "sleeps: it is held still and its steps are not simulated (0: never)",
    )  # fmt: skip
    gravity_m_s2: float = Field(9.81, ge=0)
    material: ClothMaterial = ClothMaterial()
    grippers: GripperConfig = GripperConfig()


class ResetOptions(BaseModel):
    """How to start an episode. ``perfect`` lays the garment flat, unrotated, front up (reference runs)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    perfect: bool = False
    rotate: bool = True  # random rotation about the vertical axis
    flip_probability: float = Field(0.5, ge=0, le=1)  # turn back-up (left/right keypoint names swap)
    drop_height_m: tuple[float, float] = (0.05, 0.2)
    max_tilt_deg: float = Field(35.0, ge=0, le=90)
    drags: tuple[int, int] = (0, 2)  # random small drags after the drop, inclusive range
    settle_steps: int = Field(30, ge=0)
    randomize_material: bool = True
    material_ranges: MaterialRanges = MaterialRanges()


@dataclass(frozen=True)
class GripperView:
    name: str
    position: np.ndarray
    closed: bool
    grasped_vertices: np.ndarray
    grasp_ok: bool


@dataclass(frozen=True)
class Observation:
    time_s: float
    vertices: np.ndarray  # (V, 3)
    keypoints: dict[str, np.ndarray]  # name -> xyz (the mean of the keypoint's vertices)
    grippers: dict[str, GripperView]
    flipped: bool


class ClothEnv:
    """One garment at a time on a table, two grippers. Create one per process (Taichi is per process)."""

    def __init__(self, config: SimConfig = SimConfig()):
        self.config = config
        init_taichi(config.backend)
        from .solver import ClothSolver  # after ti.init

        self.solver = ClothSolver()
        self._topology_cache: tuple[GarmentMesh, ClothTopology] | None = None
        self.garment: GarmentMesh | None = None
        self.material = config.material
        self.grippers = {g: Gripper(g, np.array(HOME_M)) for g in GRIPPERS}
        self.keypoint_vertices: dict[str, tuple[int, ...]] = {}
        self.flipped = False
        self.time_s = 0.0
        self.simulated_steps = 0  # control steps the solver ran (a sleeping garment's are skipped), since creation
        self._last_motion_m = _UNKNOWN_MOTION_M
        self._step_params: StepParams | None = None  # built at reset

    # ---- episode -------------------------------------------------------------------------------------------
    def reset(self, garment: GarmentMesh, seed: int, options: ResetOptions = ResetOptions()) -> Observation:
        rng = np.random.default_rng(seed)
        self.garment = garment
        topology = self._topology(garment)
        self.material = (
            options.material_ranges.sample(rng, self.config.material)
            if options.randomize_material and not options.perfect
            else self.config.material
        )
        positions, self.flipped = _initial_pose(garment.vertices, self.material.thickness_m, options, rng)
        self.keypoint_vertices = {
            name: garment.keypoint_vertices[mirror_name(name) if self.flipped else name]
            for name in garment.keypoint_vertices
        }
        m = self.material
        self.solver.load(topology, positions, m.mass_per_area_kg_m2, m.stretch_compliance_m_per_n,
                         m.bend_compliance_m_per_n)  # fmt: skip
        self._step_params = self._make_step_params(topology)
        self.time_s = 0.0
        self._last_motion_m = _UNKNOWN_MOTION_M
        self.solver.assume_motion(_UNKNOWN_UNCERTAINTY_M)
        for g in self.grippers.values():
            g.closed, g.grasped = False, np.zeros(0, dtype=np.int64)
            g.position = np.array(HOME_M)
        self._sync_grasps()
        self._settle(options.settle_steps // 2)
        if not options.perfect:
            for _ in range(int(rng.integers(options.drags[0], options.drags[1] + 1))):
                self._random_drag(rng)
        self._settle(options.settle_steps - options.settle_steps // 2)
        self.time_s = 0.0
        return self.observe()

    def step(self, action: np.ndarray) -> Observation:
        commands = parse_action(action)
        cfg = self.config
        max_step = cfg.grippers.max_speed_m_s * cfg.control_dt_s
        starts = {g: self.grippers[g].position.copy() for g in GRIPPERS}
        ends = {g: self.grippers[g].move_towards(commands[g][0], max_step) for g in GRIPPERS}
        changed = False
        for g in GRIPPERS:
            closed = commands[g][1]
            gripper = self.grippers[g]
            if closed and not gripper.closed:
                gripper.closed = True
                gripper.grasped = vertices_in_jaws(self.solver.positions(), starts[g], cfg.grippers)
                changed = True
            elif not closed and gripper.closed:
                gripper.closed, gripper.grasped = False, np.zeros(0, dtype=np.int64)
                changed = True
        if changed:
            self._sync_grasps(starts)
        self._advance(starts, ends)
        return self.observe()

    def observe(self) -> Observation:
        x = self.solver.positions()
        views = {
            g.name: GripperView(
                g.name, g.position.copy(), g.closed, g.grasped.copy(), grasp_succeeded(g, self.config.grippers, x)
            )  # fmt: skip
            for g in self.grippers.values()
        }
        return Observation(self.time_s, x, self.keypoints(x), views, self.flipped)

    def keypoints(self, positions: np.ndarray | None = None) -> dict[str, np.ndarray]:
        x = self.solver.positions() if positions is None else positions
        return {name: x[list(ids)].mean(axis=0) for name, ids in self.keypoint_vertices.items()}

    def grasp_ok(self, gripper: str, keypoint: str | None = None) -> bool:
        """The explicit grasp predicate (see :func:`grasp_succeeded`), optionally for a target keypoint."""
        target = self.keypoint_vertices[keypoint] if keypoint else None
        return grasp_succeeded(self.grippers[gripper], self.config.grippers, self.solver.positions(), target)

    def asleep(self) -> bool:
        """Whether the garment sleeps through the next step: nothing held and the last step's fastest free vertex
        slower than ``sleep_speed_m_s`` (as rigid-body engines put resting bodies to sleep; nothing but a grasp
        can move it then, since the grippers touch the cloth only through what they hold)."""
        limit_m = self.config.sleep_speed_m_s * self.config.control_dt_s
        return self._last_motion_m < limit_m and not any(len(g.grasped) for g in self.grippers.values())

    # ---- internals -----------------------------------------------------------------------------------------
    def _topology(self, garment: GarmentMesh) -> ClothTopology:
        """The current garment's topology, built once per garment (episodes usually repeat a garment)."""
        if self._topology_cache is None or self._topology_cache[0] is not garment:
            self._topology_cache = (garment, build_topology(garment.vertices, garment.faces))
        return self._topology_cache[1]

    def _sync_grasps(self, tips: dict[str, np.ndarray] | None = None) -> None:
        n = self.solver.n_vertices
        grasped_by = np.full(n, -1, dtype=np.int32)
        offsets = np.zeros((n, 3))
        x = self.solver.positions()
        for index, g in enumerate(GRIPPERS):
            ids = self.grippers[g].grasped
            tip = (tips or {}).get(g, self.grippers[g].position)
            grasped_by[ids] = index
            offsets[ids] = x[ids] - tip
        self.solver.set_grasp(grasped_by, offsets)

    def _make_step_params(self, topology: ClothTopology) -> StepParams:
        """What every step of this episode depends on: the config, the material, the garment."""
        from .solver import StepParams  # after ti.init

        cfg, m = self.config, self.material
        dt_s = cfg.control_dt_s / cfg.substeps
        return StepParams(
            dt_s=dt_s, substeps=cfg.substeps, damping_factor=float(np.exp(-m.damping_per_s * dt_s)),
            gravity_m_s2=cfg.gravity_m_s2, thickness_m=m.thickness_m, self_collision=cfg.self_collision,
            mu_static=m.friction_static, mu_dynamic=m.friction_dynamic, mu_cloth=m.friction_cloth,
            cell_m=topology.max_edge_m, still_m=_STILL_THICKNESSES * m.thickness_m,
        )  # fmt: skip

    def _advance(self, starts: dict[str, np.ndarray], ends: dict[str, np.ndarray], steps: int = 1) -> None:
        cfg, m = self.config, self.material
        spacing_m = _SEARCH_TRAVEL_THICKNESSES * m.thickness_m
        for _ in range(steps):
            if self.asleep():
                self.solver.hold_still()
                self.time_s += cfg.control_dt_s
                continue
            searches = int(np.clip(np.ceil(self._last_motion_m / spacing_m), 1, cfg.collision_detections))
            self._last_motion_m = self.solver.step(
                self._step_params, starts=(starts["left"], starts["right"]), ends=(ends["left"], ends["right"]),
                searches=searches,
            )
            self.time_s += cfg.control_dt_s
            self.simulated_steps += 1

    def _settle(self, steps: int) -> None:
        still = {g: self.grippers[g].position.copy() for g in GRIPPERS}
        self._advance(still, still, steps)

    def _random_drag(self, rng: np.random.Generator) -> None:
        """Pinch a random vertex, lift it a little, drag it 5-15 cm in a random direction, let go."""
        x = self.solver.positions()
        vertex = int(rng.integers(len(x)))
        angle = rng.uniform(0, 2 * np.pi)
        distance = rng.uniform(0.05, 0.15)
        tip = x[vertex] + (0.0, 0.0, 0.005)
        lifted = tip + (0.0, 0.0, 0.04)
        moved = lifted + distance * np.array([np.cos(angle), np.sin(angle), 0.0])
        self.grippers["left"].position = tip.copy()  # the drag is set-up, not part of the episode: no travel
        idle = self.grippers["right"].position
        for target, closed in ((tip, True), (lifted, True), (moved, True), (moved, False)):
            for _ in range(6):
                self.step(make_action(target, closed, idle, False))


def _initial_pose(rest: np.ndarray, thickness: float, options: ResetOptions, rng: np.random.Generator):
    """The flat layout centred on the table, layers apart by the collision thickness (the z profile clipped),
    then (unless perfect) flipped, rotated, tilted and lifted to drop."""
    x = rest - rest.mean(axis=0) * (1.0, 1.0, 0.0)
    x[:, 2] = np.clip(x[:, 2], -0.5 * thickness, 0.5 * thickness)
    flipped = False
    if not options.perfect:
        if rng.random() < options.flip_probability:
            x = x * (-1.0, 1.0, -1.0)  # half a turn about the y axis: back up, left and right swap
            flipped = True
        if options.rotate:
            x = Rotation.from_rotvec([0.0, 0.0, rng.uniform(0, 2 * np.pi)]).apply(x)
        tilt_axis = np.array([*rng.normal(size=2), 0.0])
        tilt = np.radians(rng.uniform(0, options.max_tilt_deg))
        x = Rotation.from_rotvec(tilt * tilt_axis / np.linalg.norm(tilt_axis)).apply(x)
    x[:, 2] += 0.5 * thickness - x[:, 2].min()
    if not options.perfect:
        x[:, 2] += rng.uniform(*options.drop_height_m)
    return x, flipped
