"""One folding episode: the worker function a process pool or a distributed engine calls.

The actor is the expert (``perfect``) or the expert perturbed before execution (``noised``: shifted grasp
points, jittered targets). The monitor watches every grasp; a failed one is taken over by the expert, which
restarts the move from the current keypoints. Steps are labelled with the paper's five stages:

1 actor correct; 2 bad actions before the failed close (weight 0); 3 still-correct actions until the failure is
observed; 4 expert recovery (until its grasp proves good); 5 resumed (the actor again, after a recovery).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Literal

import numpy as np

from stages.garments.mesh import GarmentMesh
from stages.simulation.action import ACTION_DIM, GRIPPERS, POSITION_DIMS, STATE_DIM, Z_DIMS, make_action, state_of
from stages.simulation.env import ClothEnv, Observation, ResetOptions

from .expert import FoldingExpert, NoiseConfig, miss_offsets, waypoint_action
from .metric import FoldMetricConfig, aligned_distance
from .monitor import GraspMonitor, MonitorConfig
from .observation import environment_state, environment_state_names
from .plans import PARK_M, MotionConfig, assign_grippers
from .simulator import DEMO_SIM as DEMO_SIM  # re-exported: the settings episodes are run with

Mode = Literal["perfect", "noised"]
CORRECT, BAD, UNNOTICED, RECOVERY, RESUMED = 1, 2, 3, 4, 5
STAGE_NAMES = {CORRECT: "correct", BAD: "bad_before_failed_close", UNNOTICED: "until_failure_observed",
               RECOVERY: "expert_recovery", RESUMED: "resumed"}  # fmt: skip
#: A vertex further than this from the table centre (or not finite) means the simulation blew up (metres)
DIVERGED_M = 5.0


def diverged(vertices_m: np.ndarray) -> bool:
    return not np.isfinite(vertices_m).all() or float(np.abs(vertices_m).max()) > DIVERGED_M


@dataclass(frozen=True)
class EpisodeConfig:
    mode: Mode = "perfect"
    strategy: str | None = None  # default: the category's (see plans.STRATEGIES)
    reset: ResetOptions = field(default_factory=ResetOptions)
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    monitor: MonitorConfig = field(default_factory=MonitorConfig)
    max_steps: int = 300  # the paper's cut-off
    settle_steps: int = 3  # parked steps after the last move, before judging (0.6 s at DEMO_SIM's 5 Hz)
    pad_steps: int = 8  # no-op steps appended to mark termination
    max_recoveries: int = 6

    def __post_init__(self) -> None:
        if self.mode not in ("perfect", "noised"):
            raise ValueError(f"mode: {self.mode!r} is not 'perfect' or 'noised'")
        if self.max_steps < 1 or self.pad_steps < 0 or self.settle_steps < 0:
            raise ValueError("max_steps must be positive; settle_steps and pad_steps non-negative")


@dataclass(frozen=True)
class Episode:
    """What happened, step by step; ``states[t]`` and ``environment_states[t]`` are observed before ``actions[t]``
    is executed."""

    garment: str  # template name
    strategy: str
    mode: str
    seed: int
    flipped: bool
    states: np.ndarray  # (T, STATE_DIM) float32: gripper tips xyz and closed flags (see action.state_of)
    environment_states: np.ndarray  # (T, 3K) float32: the garment's keypoints (see observation.environment_state)
    actions: np.ndarray  # (T, ACTION_DIM) float32: what was executed
    stages: np.ndarray  # (T,) int64, 1..5
    weights: np.ndarray  # (T,) float32: 0 for stage 2, else 1
    final_vertices: np.ndarray  # (V, 3) after settling
    failures: int  # failed grasps detected (and recovered)
    completed: bool  # the strategy ran to its end within max_steps (and the simulation did not blow up)
    padded: int  # trailing no-op steps
    diverged: bool = False  # the simulation blew up (see DIVERGED_M): the episode stopped there

    @property
    def length(self) -> int:
        return len(self.actions)


def run_episode(
    env: ClothEnv, garment: GarmentMesh, seed: int, config: EpisodeConfig = EpisodeConfig(),
    on_step: Callable[[Observation], None] | None = None,
) -> Episode:  # fmt: skip
    """Reset with ``seed``, fold, settle, pad. ``on_step`` sees every observation an action is chosen from
    (the renderer hooks in there), including the padding's."""
    reach = env.config.grippers.max_speed_m_s * env.config.control_dt_s
    step_m = max(config.motion.step_m, config.motion.fold_step_m)
    if step_m > reach + 1e-9:
        raise ValueError(
            f"MotionConfig.step_m {step_m} m exceeds what the simulator's grippers move per step "
            f"({reach:.3f} m); run the env with DEMO_SIM or plan smaller steps"
        )
    rng = np.random.default_rng(np.random.SeedSequence([seed, 7]))
    obs = env.reset(garment, seed, config.reset)
    expert = FoldingExpert(garment, obs.flipped, config.strategy, config.motion)
    monitor = GraspMonitor(config.monitor)
    noised = config.mode == "noised"
    states, environment_states, actions, stages = [], [], [], []
    mode_stage = CORRECT  # what the actor's steps are labelled: CORRECT, or RESUMED after a recovery
    recovering, failures = False, 0
    move_start = close_step = 0

    def execute(action: np.ndarray, stage: int) -> Observation:
        if on_step is not None:
            on_step(obs)
        states.append(state_of(obs.grippers))
        environment_states.append(environment_state(obs.keypoints, garment.category))
        actions.append(action.astype(np.float32))
        stages.append(stage)
        return env.step(action)

    blown_up = False
    while not expert.done and len(actions) < config.max_steps:
        if diverged(obs.vertices):
            blown_up = True
            break
        if expert.needs_plan:
            move, offsets = expert.advance(obs), None
            if move is None:
                break
            if noised and not recovering:
                offsets = miss_offsets(rng, config.noise, tuple(sorted(assign_grippers(move, obs.keypoints))))
            expert.start_move(obs, offsets)
            move_start = len(actions)
        plan = expert.plan
        waypoint = expert.next_waypoint()
        action = waypoint_action(waypoint)
        if noised and not recovering:
            action[POSITION_DIMS] += rng.normal(0.0, config.noise.jitter_m, POSITION_DIMS.size)
            action[Z_DIMS] = np.maximum(action[Z_DIMS], 0.0)
        obs = execute(action, RECOVERY if recovering else mode_stage)
        if waypoint.phase == "close":
            close_step = len(actions) - 1
            monitor.arm(dict(plan.assignment), dict(plan.pick_m), obs.keypoints)
        if not monitor.armed:
            continue
        good, failed = monitor.check(obs)
        if failed and failures < config.max_recoveries:
            failures += 1
            stages[move_start : close_step + 1] = [BAD] * (close_step + 1 - move_start)
            stages[close_step + 1 :] = [UNNOTICED] * (len(stages) - close_step - 1)
            monitor.reset()
            recovering = True
            obs = _release(execute, obs, config.motion)
            expert.restart_move(obs)
            move_start = len(actions)
        elif good and recovering and not monitor.armed:
            recovering, mode_stage = False, RESUMED
    completed = expert.done and not blown_up
    settle, pad = (0, 0) if blown_up else (config.settle_steps, config.pad_steps)  # nothing more on a blown-up state
    park = make_action(PARK_M, False, PARK_M, False)
    for _ in range(settle):
        obs = execute(park, RECOVERY if recovering else mode_stage)
    final = obs.vertices.copy()
    for _ in range(pad):
        obs = execute(park, RECOVERY if recovering else mode_stage)
    stages_arr = np.asarray(stages, dtype=np.int64)
    environment_dim = len(environment_state_names(garment.category))
    return Episode(
        garment=garment.template, strategy=expert.strategy, mode=config.mode, seed=seed, flipped=obs.flipped,
        states=np.asarray(states, np.float32).reshape(-1, STATE_DIM),
        environment_states=np.asarray(environment_states, np.float32).reshape(-1, environment_dim),
        actions=np.asarray(actions, np.float32).reshape(-1, ACTION_DIM), stages=stages_arr,
        weights=(stages_arr != BAD).astype(np.float32), final_vertices=final, failures=failures,
        completed=completed, padded=pad, diverged=blown_up,
    )  # fmt: skip


def _release(execute, obs: Observation, motion: MotionConfig) -> Observation:
    """Open both grippers where they are and rise: the start of a recovery."""
    tips = {g: obs.grippers[g].position.copy() for g in GRIPPERS}
    action = make_action(tips["left"], False, tips["right"], False)
    obs = execute(action.copy(), RECOVERY)
    action[Z_DIMS] += motion.approach_m
    return execute(action, RECOVERY)


def reference_fold(env: ClothEnv, garment: GarmentMesh, strategy: str | None, flipped: bool) -> np.ndarray:
    """mesh_gt: the expert's fold from the perfect flat start (front up, or flipped), default material."""
    options = ResetOptions(
        rotate=False, flip_probability=1.0 if flipped else 0.0, drop_height_m=(0.0, 0.0), max_tilt_deg=0.0,
        drags=(0, 0), settle_steps=4, randomize_material=False,
    )  # fmt: skip
    episode = run_episode(env, garment, 0, EpisodeConfig(mode="perfect", strategy=strategy, reset=options))
    return episode.final_vertices


class ReferenceFolds:
    """mesh_gt per (garment id, strategy, flip), folded once per process: episodes and rollouts repeat garments."""

    def __init__(self) -> None:
        self._made: dict[tuple[str, str, bool], np.ndarray] = {}

    def get(self, env: ClothEnv, garment_id: str, garment: GarmentMesh, strategy: str, flipped: bool) -> np.ndarray:
        key = (garment_id, strategy, flipped)
        if key not in self._made:
            self._made[key] = reference_fold(env, garment, strategy, flipped)
        return self._made[key]


def fold_score(episode: Episode, reference_m: np.ndarray, metric: FoldMetricConfig = FoldMetricConfig()):
    """(mean aligned vertex distance to mesh_gt in metres, success); infinity where the episode's simulation or
    mesh_gt's blew up."""
    if episode.diverged or diverged(reference_m):
        return float("inf"), False
    distance = aligned_distance(episode.final_vertices, reference_m)
    return distance, bool(episode.completed and distance < metric.threshold_m)
