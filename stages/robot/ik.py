"""Inverse kinematics for both arms: tip at a commanded point, approach axis straight down, yaw free.

Per arm, five equations (tip position, approach axis = world -z) in six joints, solved by Levenberg-Marquardt on
pinocchio's frame Jacobian with the error-dependent damping of Sugihara (2011), ``lambda = E + w``: steps shrink
when the target is far (unreachable targets settle at the closest pose instead of diverging) and the method
becomes Gauss-Newton near the solution. Each step is projected onto the joint limits. The free yaw is the
null space of the task; the minimum-norm step keeps it where it was, so warm-started solutions move smoothly.

A target the arm cannot reach is reported (``success`` False, the residuals of the best pose found), never
clipped: the returned angles are the closest pose, within limits.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from pydantic import BaseModel, ConfigDict, Field

from .model import RobotConfig, RobotModel
from .urdf import ARM_JOINTS, JOINT_NAMES, SIDES, TIP_FRAMES

DOWN = np.array([0.0, 0.0, -1.0])


class IKConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    max_iterations: int = Field(60, ge=1, le=10_000, description="per attempt (warm start or one seed)")
    position_tolerance_m: float = Field(1e-4, gt=0, description="success: tip within this of the target")
    orientation_tolerance_deg: float = Field(0.1, gt=0, description="success: approach axis within this of down")
    orientation_weight_m: float = Field(0.3, gt=0, description="metres of position error one radian weighs")
    damping: float = Field(1e-4, gt=0, description="constant part of the LM damping (m^2)")
    restarts: bool = Field(True, description="if an attempt fails, retry from the fixed seed postures")


@dataclass(frozen=True)
class IKResult:
    """Per arm (keys ``left``, ``right``): joint angles (rad, ``ARM_JOINTS[side]`` order), success, residuals."""

    q: dict[str, np.ndarray]
    success: dict[str, bool]
    position_residual_m: dict[str, float]
    orientation_residual_deg: dict[str, float]  # angle between the approach axis and straight down
    iterations: dict[str, int]  # LM steps over all attempts

    @property
    def ok(self) -> bool:
        return all(self.success.values())

    @property
    def arm_q(self) -> np.ndarray:
        """Both arms' 12 angles, left then right (the first 12 entries of ``JOINT_NAMES``)."""
        return np.concatenate([self.q[side] for side in SIDES])


class ArmSolution(NamedTuple):
    q: np.ndarray  # (6,) rad, ARM_JOINTS[side] order
    success: bool
    position_residual_m: float
    orientation_residual_deg: float
    iterations: int


class _ArmSolver:
    """LM on one arm's reduced model (the other arm and the fingers locked: the tip hangs off the flange)."""

    def __init__(self, robot: RobotModel, side: str, config: IKConfig):
        other = [robot.model.getJointId(n) for n in robot.model.names[1:] if n not in ARM_JOINTS[side]]
        self.model = pin.buildReducedModel(robot.model, other, pin.neutral(robot.model))
        names = tuple(self.model.names[1:])
        if names != ARM_JOINTS[side]:
            raise ValueError(f"{side} arm: reduced model joints {names} != {ARM_JOINTS[side]}")
        self.data = self.model.createData()
        self.frame_id = self.model.getFrameId(TIP_FRAMES[side])
        self.lower, self.upper = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
        self.config = config
        self.seeds = _seeds()

    def _attempt(self, target: np.ndarray, q0: np.ndarray) -> tuple[np.ndarray, float, float, int, float]:
        """One LM run: (q, position error m, axis error rad, steps, weighted squared error)."""
        cfg, w = self.config, self.config.orientation_weight_m
        tol_p, cos_tol = cfg.position_tolerance_m, np.cos(np.radians(cfg.orientation_tolerance_deg))
        q = np.clip(q0, self.lower, self.upper)
        J = np.empty((6, 6))
        e = np.empty(6)
        for step in range(cfg.max_iterations + 1):
            jac = pin.computeFrameJacobian(self.model, self.data, q, self.frame_id, pin.LOCAL_WORLD_ALIGNED)
            placement = self.data.oMf[self.frame_id]
            axis = placement.rotation[:, 2]
            e[:3] = target - placement.translation
            e[3:] = w * (DOWN - axis)
            pos_err = float(np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2))
            if (pos_err <= tol_p and -axis[2] >= cos_tol) or step == cfg.max_iterations:
                break
            # rows: d(tip)/dq and w d(axis)/dq, with d(axis)/dt = omega x axis; e is target minus current
            J[:3] = jac[:3]
            ax, ay, az = axis
            wx, wy, wz = jac[3], jac[4], jac[5]
            J[3], J[4], J[5] = w * (wy * az - wz * ay), w * (wz * ax - wx * az), w * (wx * ay - wy * ax)
            energy = 0.5 * float(e @ e)
            H = J.T @ J
            H.flat[::7] += energy + cfg.damping
            q = np.clip(q + np.linalg.solve(H, J.T @ e), self.lower, self.upper)
        angle = float(np.arccos(np.clip(-axis[2], -1.0, 1.0)))
        return q, pos_err, angle, step, float(e @ e)

    def solve(self, target: np.ndarray, q_init: np.ndarray | None) -> ArmSolution:
        cfg = self.config
        starts = [q_init] if q_init is not None else []
        if cfg.restarts or not starts:
            starts += self.seeds
        best, best_cost, steps = None, np.inf, 0
        for q0 in starts:
            q, pos_err, angle, n, cost = self._attempt(target, np.asarray(q0, dtype=np.float64))
            steps += n
            angle_deg = float(np.degrees(angle))
            ok = pos_err <= cfg.position_tolerance_m and angle_deg <= cfg.orientation_tolerance_deg
            if cost < best_cost:
                best, best_cost = (q, ok, pos_err, angle_deg), cost
            if ok:
                break
        return ArmSolution(*best, steps)


def _seeds() -> list[np.ndarray]:
    """Fixed start postures, all elbow up with the tool straight down (for UR kinematics: wrist_2 = -pi/2 and
    lift + elbow + wrist_1 = -pi/2); the first is the cold start (home), the others sweep the pan and reach."""
    postures = [(0.0, -1.6, 2.3), (0.7, -1.6, 2.3), (-0.7, -1.6, 2.3), (0.5, -1.0, 1.4), (-0.5, -1.0, 1.4)]
    return [np.array([pan, lift, elbow, -np.pi / 2 - lift - elbow, -np.pi / 2, 0.0]) for pan, lift, elbow in postures]


class BimanualIK:
    """Both arms' IK. ``solve(..., q_init=None)`` is a cold start from the home posture; pass the previous
    result's ``arm_q`` (or ``q`` dict) as ``q_init`` to warm-start along a trajectory."""

    def __init__(self, robot: RobotModel | RobotConfig | None = None, config: IKConfig | None = None):
        if robot is None or isinstance(robot, RobotConfig):
            robot = RobotModel(robot)
        self.robot, self.config = robot, config or IKConfig()
        self._arms = {side: _ArmSolver(robot, side, self.config) for side in SIDES}

    def home(self) -> np.ndarray:
        """The cold-start posture of both arms (12 angles)."""
        return np.concatenate([self._arms[s].seeds[0] for s in SIDES])

    def solve_arm(self, side: str, tip_xyz, q_init=None) -> ArmSolution:
        """One arm: ``q_init`` its 6 angles (warm start) or None (cold start from home)."""
        if side not in self._arms:
            raise ValueError(f"side must be one of {SIDES}, got {side!r}")
        target = np.asarray(tip_xyz, dtype=np.float64)
        if target.shape != (3,) or not np.isfinite(target).all():
            raise ValueError(f"{side} tip target must be 3 finite numbers, got {tip_xyz}")
        return self._arms[side].solve(target, None if q_init is None else np.asarray(q_init, dtype=np.float64))

    def solve(self, left_tip_xyz, right_tip_xyz, q_init=None) -> IKResult:
        """Both tips (world xyz, metres). ``q_init``: None (cold), an ``IKResult``, a per-side dict, or a vector
        of 12 arm angles (or all ``JOINT_NAMES``)."""
        init = _split_init(q_init)
        sol = {side: self.solve_arm(side, xyz, init[side]) for side, xyz in zip(SIDES, (left_tip_xyz, right_tip_xyz))}
        return IKResult(*({side: getattr(sol[side], f) for side in SIDES} for f in ArmSolution._fields))


def _split_init(q_init) -> dict[str, np.ndarray | None]:
    if q_init is None:
        return {side: None for side in SIDES}
    if isinstance(q_init, IKResult):
        return dict(q_init.q)
    if isinstance(q_init, dict):
        return {side: None if q_init.get(side) is None else np.asarray(q_init[side], float) for side in SIDES}
    q = np.asarray(q_init, dtype=np.float64)
    if q.shape not in ((12,), (len(JOINT_NAMES),)):
        raise ValueError(f"q_init must hold 12 arm angles (or all {len(JOINT_NAMES)} joints), got {q.shape}")
    return {side: q[6 * i : 6 * i + 6] for i, side in enumerate(SIDES)}


# The simulator's garment area (stages/simulation/env.py) and the strip both arms must reach.
GARMENT_AREA_M = {"x": (-0.65, 0.65), "y": (-0.45, 0.75), "z": (0.005, 0.40)}
CENTRE_STRIP_HALF_WIDTH_M = 0.15


def garment_area_grid(step_m: float = 0.1) -> np.ndarray:
    """Tip targets over the garment area, about ``step_m`` apart, bounds included: (N, 3)."""
    axes = [np.linspace(lo, hi, max(2, round((hi - lo) / step_m) + 1)) for lo, hi in GARMENT_AREA_M.values()]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def reachability(ik: BimanualIK, step_m: float = 0.1) -> dict:
    """Cold-start IK over the garment-area grid. Each arm is tried on its side of the table plus the centre
    strip (|x| <= 0.15 m); ``required`` counts the points reached by the arm of their side, and in the strip
    by both. Also lists the points that failed a requirement."""
    grid = garment_area_grid(step_m)
    strip = CENTRE_STRIP_HALF_WIDTH_M + 1e-9
    share = {"left": grid[:, 0] <= strip, "right": grid[:, 0] >= -strip}
    reached = {side: np.zeros(len(grid), dtype=bool) for side in SIDES}
    for side in SIDES:
        for i in np.flatnonzero(share[side]):
            reached[side][i] = ik.solve_arm(side, grid[i]).success
    required = np.where(share["left"], reached["left"], True) & np.where(share["right"], reached["right"], True)
    return {
        "grid_points": len(grid),
        "grid_step_m": step_m,
        "left": float(reached["left"][share["left"]].mean()),
        "right": float(reached["right"][share["right"]].mean()),
        "union": float((reached["left"] | reached["right"]).mean()),
        "centre_strip_both": float((reached["left"] & reached["right"])[share["left"] & share["right"]].mean()),
        "required": float(required.mean()),
        "unreached": grid[~required].round(4).tolist(),
    }


def scripted_trajectory(max_step_m: float = 0.025) -> np.ndarray:
    """A fold-like bimanual tip path, (T, 2, 3) [step, left/right, xyz]: from above the garment down to two
    corners, lift, carry across, lower, rise. Steps at most ``max_step_m`` (the simulator's speed cap over one
    0.05 s control step); about 120 steps like a demonstration."""
    waypoints = np.array([
        [[-0.30, 0.20, 0.30], [0.30, 0.20, 0.30]],
        [[-0.45, -0.30, 0.02], [0.45, -0.30, 0.02]],
        [[-0.45, -0.30, 0.005], [0.45, -0.30, 0.005]],
        [[-0.40, 0.15, 0.25], [0.40, 0.15, 0.25]],
        [[-0.35, 0.60, 0.03], [0.35, 0.60, 0.03]],
        [[-0.10, 0.55, 0.35], [0.12, 0.50, 0.38]],
    ])  # fmt: skip
    path = [waypoints[0]]
    for a, b in itertools.pairwise(waypoints):
        n = int(np.ceil(np.abs(b - a).max() / max_step_m * np.sqrt(3)))
        path += [a + (b - a) * t for t in np.linspace(0, 1, n + 1)[1:]]
    return np.array(path)
