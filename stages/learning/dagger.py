"""KG-DAgger rounds: the policy acts, the keypoint monitor judges its grasps, the scripted expert recovers.

Round i rolls policy M_i out on its own training garments from the demonstrations' randomized starts. The
expert runs in the shadow: it holds the strategy's move list and a pointer to the move the policy is on, which
advances when the policy lets go after a grasp the monitor judged good (a move is one grasp, carry and release).
When the policy closes a gripper, the monitor watches the keypoint the shadow's current move assigns that gripper
(the nearest detector keypoint when the move does not use that gripper); when it judges the grasp failed, the
expert takes over: it opens and rises, plans the shadow's move again from the current keypoints (again after a
failed grasp of its own) and, the move done, hands back to the policy: the policy resumes at a move boundary,
grippers open, not in the middle of a carry it did not start. An episode ends when the shadow has no move
left (then settles and pads as demonstrations do), after ``max_steps``, or when the policy stalls (the paper's
rule; ``expert_takes_stalls`` lets the expert take over a stall instead, off by default: the paper gates on
grasp failures only). Steps carry the paper's five stages, exactly as noised demonstrations label them, and the
actor that chose each one (``policy`` or ``expert``); only successful episodes are kept.
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import ClassVar, Protocol

import numpy as np
from pydantic_core import to_jsonable_python

from stages.executor import POOL, Executor
from stages.folding.demos import (
    DemoSummary,
    EpisodeBatch,
    EpisodeOutcome,
    Provenance,
    dataset_features,
    encode_episode,
    episode_outcome,
    episode_seed,
    garments_category,
    open_dataset,
    record_episodes,
)
from stages.folding.episode import BAD, CORRECT, DEMO_SIM, RECOVERY, RESUMED, UNNOTICED, Episode, diverged, fold_score
from stages.folding.expert import FoldingExpert, waypoint_action
from stages.folding.monitor import GraspMonitor
from stages.folding.observation import environment_state, environment_state_names
from stages.folding.plans import MIDPOINT, PARK_M, MotionConfig, assign_grippers, point_of
from stages.garments.io import load_garment
from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from stages.garments.mesh import GarmentMesh
from stages.simulation.action import ACTION_DIM, GRIPPERS, STATE_DIM, Z_DIMS, make_action, state_of
from stages.simulation.env import ClothEnv, Observation
from storage import ArtifactStore, artifact_id

from .checkpoint import WEIGHTS, training_garments
from .evaluate import PolicyRunner, RolloutConfig, gripper_poses, rollout_context, target_step_m

POLICY, EXPERT = "policy", "expert"
DAGGER_STAGE = "learning.dagger_rounds"
#: part of every round episode's id: bumped when the same policy, garment and seed would record another episode
DAGGER_CODE_VERSION = "dagger-1"
ROUND_KEY = "dagger_round"  # the round's index in each episode's line of meta/episodes.jsonl
ACTOR_FEATURE = {"dtype": "string", "shape": [1], "names": None}


@dataclass(frozen=True)
class DaggerConfig:
    mode: ClassVar[str] = "kg_dagger"  # the datasets' ``mode`` column
    rollout: RolloutConfig = field(default_factory=RolloutConfig)  # starts, cut-off, stall rule, monitor, metric
    motion: MotionConfig = field(default_factory=MotionConfig)  # the expert's recoveries
    max_recoveries: int = 6  # expert take-overs per episode; later failed grasps are left to the policy
    expert_takes_stalls: bool = False  # a stalled policy hands over to the expert instead of ending the episode
    pad_steps: int = 8  # no-op steps appended to mark termination, as demonstrations

    def __post_init__(self) -> None:
        if self.max_recoveries < 0 or self.pad_steps < 0:
            raise ValueError("max_recoveries and pad_steps must be non-negative")


class Actor(Protocol):
    """The policy side of a round: chooses actions, and sees the expert's steps it will resume from."""

    def act(self, obs: Observation) -> np.ndarray: ...

    def observe(self, obs: Observation) -> None: ...

    def interrupt(self) -> None: ...


@dataclass(frozen=True)
class PolicyGrasp:
    """One policy grasp of an episode, as the monitor judged it and as the simulator attached it (recorded with
    ``run_dagger_episode(..., audit=True)``; :mod:`stages.learning.monitor_audit` compares the two)."""

    gripper: str
    close_step: int  # the episode step that closed the gripper
    move_index: int  # the shadow's move pointer at the close
    target: str  # the keypoint the monitor judged the grasp by
    assigned: bool  # the shadow's move assigned it to this gripper (False: the keypoint nearest the tip)
    target_vertices: tuple[int, ...]  # the simulator's vertices of that keypoint (a midpoint's: both keypoints')
    jaw_to_target_m: float  # where the jaws closed (the tip before the closing step) to the keypoint then
    jaw_to_target_xy_m: float  # the same in the table plane
    held_at_close: tuple[int, ...]  # the vertices the gripper attached
    verdict: str = "unjudged"  # "good" | "failed" | "unjudged" (the episode ended first, or a take-over reset it)
    took_over: bool = False  # the failed verdict handed control to the expert (up to ``max_recoveries``)
    end_step: int = -1  # the step the watch ended at (judged, reset or the episode over)
    closed_at_end: bool = False  # the gripper was still closed then (False: let go before it was judged)
    held_at_end: tuple[int, ...] = ()  # attached then, after the lift or carry (empty when open)
    tip_to_target_m: float = float("nan")  # then: the gripper tip to the keypoint (the monitor's follow_m test)
    rise_m: float = float("nan")  # then: the tip's height above where the grasp closed
    travel_xy_m: float = float("nan")  # then: the tip's travel across the table since the close


class _GraspLog:
    """The policy grasps being watched and those whose watch ended (``audit`` on: nothing is kept otherwise)."""

    def __init__(self, env: ClothEnv):
        self.env, self.watched, self.done = env, {}, []

    def closed(self, gripper: str, step: int, move_index: int, target: str, assigned: bool, before: Observation,
               after: Observation) -> None:  # fmt: skip
        self.ended(gripper, after, step)  # a watch still open (none should be: opening judges it)
        jaws = before.grippers[gripper].position
        gap = point_of(before.keypoints, target) - jaws
        vertices = sorted({v for k in target.split(MIDPOINT) for v in self.env.keypoint_vertices[k]})
        self.watched[gripper] = (PolicyGrasp(
            gripper, step, move_index, target, assigned, tuple(int(v) for v in vertices), float(np.linalg.norm(gap)),
            float(np.linalg.norm(gap[:2])), _ids(after.grippers[gripper].grasped_vertices),
        ), after.grippers[gripper].position.copy())  # fmt: skip

    def ended(self, gripper: str, obs: Observation, step: int, verdict: str = "unjudged", took_over: bool = False):
        if gripper not in self.watched:
            return
        grasp, pick = self.watched.pop(gripper)
        tip = obs.grippers[gripper].position
        self.done.append(replace(
            grasp, verdict=verdict, took_over=took_over, end_step=step, closed_at_end=obs.grippers[gripper].closed,
            held_at_end=_ids(obs.grippers[gripper].grasped_vertices),
            tip_to_target_m=float(np.linalg.norm(point_of(obs.keypoints, grasp.target) - tip)),
            rise_m=float(tip[2] - pick[2]), travel_xy_m=float(np.linalg.norm((tip - pick)[:2])),
        ))  # fmt: skip

    def end_all(self, obs: Observation, step: int) -> None:
        for g in list(self.watched):
            self.ended(g, obs, step)


def _ids(vertices: np.ndarray) -> tuple[int, ...]:
    return tuple(int(v) for v in np.asarray(vertices).tolist())


@dataclass(frozen=True)
class DaggerEpisode:
    episode: Episode  # mode "kg_dagger"; ``failures``: grasps the expert took over; ``completed``: shadow done
    actors: np.ndarray  # (T,) str: POLICY or EXPERT per step
    ended: str  # "done" | "stalled" | "max_steps" | "diverged"
    grasps: tuple[PolicyGrasp, ...] = ()  # every policy grasp, in order of their ends (only with ``audit``)


class _Steps:
    """The recorded steps: what was observed, what was done, its stage and actor."""

    def __init__(self, category: str):
        self.category = category
        self.states, self.environment, self.actions, self.stages, self.actors = [], [], [], [], []

    def __len__(self) -> int:
        return len(self.actions)

    def add(self, obs: Observation, action: np.ndarray, stage: int, actor: str) -> None:
        self.states.append(state_of(obs.grippers))
        self.environment.append(environment_state(obs.keypoints, self.category))
        self.actions.append(np.asarray(action, np.float32))
        self.stages.append(stage)
        self.actors.append(actor)

    def mark_failed_attempt(self, attempt_start: int, close_step: int) -> None:
        """Stage 2 from the attempt's start to the failed close, stage 3 after it (the paper's labels)."""
        for t in range(attempt_start, len(self)):
            if self.actors[t] == POLICY:
                self.stages[t] = BAD if t <= close_step else UNNOTICED


def run_dagger_episode(env: ClothEnv, garment: GarmentMesh, seed: int, actor: Actor,
                       config: DaggerConfig = DaggerConfig(),
                       on_step: Callable[[Observation], None] | None = None,
                       audit: bool = False) -> DaggerEpisode:  # fmt: skip
    """One KG-DAgger episode (see the module's docstring); ``on_step`` sees every observation acted on; ``audit``
    records each policy grasp (:class:`PolicyGrasp`) in the result's ``grasps``."""
    cfg = config.rollout
    obs = env.reset(garment, seed, cfg.reset)
    shadow = FoldingExpert(garment, obs.flipped, cfg.strategy, config.motion)
    monitors = {g: GraspMonitor(cfg.monitor) for g in GRIPPERS}
    channels = DETECTOR_CHANNELS[Category(garment.category)]
    steps = _Steps(garment.category)
    label, recovering, failures = CORRECT, False, 0
    attempt_start, close_step = 0, {g: 0 for g in GRIPPERS}  # stage 2 runs from attempt_start to a failed close
    grasped = False  # a grasp of the shadow's current move proved good
    was_closed = {g: False for g in GRIPPERS}
    previous, still, ended = None, 0, "max_steps"
    log = _GraspLog(env) if audit else None

    def execute(action: np.ndarray, stage: int, who: str) -> None:
        nonlocal obs
        if on_step is not None:
            on_step(obs)
        if who == EXPERT:
            actor.observe(obs)
        steps.add(obs, action, stage, who)
        obs = env.step(action)

    def take_over() -> bool:
        """Open, rise and plan the shadow's move again; False when the shadow has nothing left to redo."""
        for m in monitors.values():
            m.reset()
        if log is not None:
            log.end_all(obs, len(steps))
        actor.interrupt()
        action = make_action(obs.grippers["left"].position, False, obs.grippers["right"].position, False)
        execute(action.copy(), RECOVERY, EXPERT)
        action[Z_DIMS] += config.motion.approach_m
        execute(action, RECOVERY, EXPERT)
        return shadow.restart_move(obs) is not None

    def target_of(gripper: str) -> tuple[str, bool]:
        """The keypoint a policy grasp is judged by: the shadow move's pick for this gripper (True), else the
        nearest (False)."""
        move = shadow.advance(obs)
        assignment = assign_grippers(move, obs.keypoints) if move is not None else {}
        if gripper in assignment:
            return assignment[gripper], True
        tip = obs.grippers[gripper].position
        return min(channels, key=lambda n: float(np.linalg.norm(obs.keypoints[n] - tip))), False

    while len(steps) < cfg.max_steps:
        if diverged(obs.vertices):
            ended = "diverged"
            break
        closed = {g: obs.grippers[g].closed for g in GRIPPERS}
        if recovering and shadow.plan is None:  # the expert's move is done: the policy resumes at a move boundary
            recovering, label, grasped, attempt_start, previous, still = False, RESUMED, False, len(steps), None, 0
        if not recovering and not any(closed.values()) and shadow.advance(obs) is None:
            ended = "done"
            break
        if recovering:
            plan = shadow.plan
            waypoint = shadow.next_waypoint()
            execute(waypoint_action(waypoint), RECOVERY, EXPERT)
            if waypoint.phase == "close":
                for g, k in plan.assignment.items():
                    monitors[g].arm({g: k}, {g: plan.pick_m[g]}, obs.keypoints)
        else:
            action = actor.act(obs)
            if previous is not None:
                still = still + 1 if target_step_m(action, previous) < cfg.stall_m else 0
            previous, before = action, obs
            execute(action, label, POLICY)
            for g in GRIPPERS:
                now_closed = obs.grippers[g].closed
                if now_closed and not was_closed[g]:
                    close_step[g] = len(steps) - 1
                    target, assigned = target_of(g)
                    monitors[g].arm({g: target}, {g: obs.grippers[g].position}, obs.keypoints)
                    if log is not None:
                        log.closed(g, close_step[g], shadow.move_index, target, assigned, before, obs)
                elif was_closed[g] and not now_closed and not any(obs.grippers[h].closed for h in GRIPPERS):
                    if grasped:  # the policy let go after a good grasp: the shadow's move is done
                        shadow.move_index += 1
                        grasped = False
                    attempt_start = len(steps)
            if still >= cfg.stall_actions:
                if not (config.expert_takes_stalls and take_over()):
                    ended = "stalled"
                    break
                recovering, still, previous = True, 0, None
        was_closed = {g: obs.grippers[g].closed for g in GRIPPERS}
        for g, monitor in monitors.items():
            if not monitor.armed:
                continue
            good, failed = monitor.check(obs)
            if log is not None:
                for h in good:
                    log.ended(h, obs, len(steps), "good")
                for h in failed:
                    log.ended(h, obs, len(steps), "failed", failures < config.max_recoveries)
            if failed and failures < config.max_recoveries:
                failures += 1
                if not recovering:
                    steps.mark_failed_attempt(attempt_start, close_step[g])
                recovering = take_over()
                was_closed = {h: False for h in GRIPPERS}
                break
            grasped = grasped or bool(good)
    completed = ended == "done"
    if log is not None:
        log.end_all(obs, len(steps))
    park = make_action(PARK_M, False, PARK_M, False)
    settle, pad = (0, 0) if ended == "diverged" else (cfg.settle_steps, config.pad_steps)
    for _ in range(settle):
        execute(park, label, EXPERT)
    final = obs.vertices.copy()
    for _ in range(pad):
        execute(park, label, EXPERT)
    stages = np.asarray(steps.stages, np.int64)
    episode = Episode(
        garment=garment.template, strategy=shadow.strategy, mode=DaggerConfig.mode, seed=seed, flipped=obs.flipped,
        states=np.asarray(steps.states, np.float32).reshape(-1, STATE_DIM),
        environment_states=np.asarray(steps.environment, np.float32).reshape(
            -1, len(environment_state_names(garment.category))),
        actions=np.asarray(steps.actions, np.float32).reshape(-1, ACTION_DIM), stages=stages,
        weights=(stages != BAD).astype(np.float32), final_vertices=final, failures=failures, completed=completed,
        padded=pad, diverged=ended == "diverged",
    )  # fmt: skip
    return DaggerEpisode(episode, np.asarray(steps.actors), ended, tuple(log.done) if log is not None else ())


# ---- a round: rollouts on the policy's training garments, written as a LeRobot dataset ----------------------------


@dataclass(frozen=True)
class DaggerTask:
    policy_dir: str
    garment_id: str
    garment_dir: str
    seed: int
    config: DaggerConfig
    format: object  # the dataset's EpisodeFormat
    round_index: int


class _RenderedPolicy:
    """A :class:`PolicyRunner` fed head-camera images when it observes them (image policies)."""

    def __init__(self, runner: PolicyRunner, image: Callable[[Observation], np.ndarray | None]):
        self.runner, self.image = runner, image

    def act(self, obs: Observation) -> np.ndarray:
        return self.runner.act(obs, self.image(obs))

    def observe(self, obs: Observation) -> None:
        self.runner.observe(obs, self.image(obs))

    def interrupt(self) -> None:
        self.runner.interrupt()


def policy_episode(policy_dir: str, garment_id: str, garment_dir: str, seed: int, config: DaggerConfig,
                   on_step: Callable[[Observation], None] | None = None,
                   audit: bool = False) -> tuple[GarmentMesh, DaggerEpisode, float, bool]:  # fmt: skip
    """A round's episode of the policy on one garment, in this process's rollout context: (the garment, the run,
    its fold's distance to mesh_gt, whether that is within the success threshold)."""
    ctx = rollout_context()
    garment = load_garment(garment_dir)
    policy = ctx.policy(policy_dir)
    size = config.rollout.image_size_px
    sees_images = policy.config.observation == "image"

    def image(obs: Observation) -> np.ndarray | None:
        return ctx.render(garment, garment_dir, obs, size) if sees_images else None

    actor = _RenderedPolicy(PolicyRunner(policy, garment.category, seed), image)
    run = run_dagger_episode(ctx.env, garment, seed, actor, config, on_step, audit)
    episode = run.episode
    reference = ctx.references.get(ctx.env, garment_id, garment, episode.strategy, episode.flipped)
    distance, _ = fold_score(episode, reference, config.rollout.metric)
    return garment, run, distance, bool(np.isfinite(distance) and distance < config.rollout.metric.threshold_m)


def dagger_worker(task: DaggerTask) -> EpisodeOutcome:
    """One round episode: roll out, judge against mesh_gt, and for a success render and encode it."""
    ctx, cfg = rollout_context(), task.config
    start = time.perf_counter()
    frames = []

    def keep(obs: Observation) -> None:
        frames.append((obs.vertices.astype(np.float32), gripper_poses(obs)))

    garment, run, distance, success = policy_episode(task.policy_dir, task.garment_id, task.garment_dir, task.seed,
                                                     cfg, on_step=keep)  # fmt: skip
    episode = run.episode
    size = cfg.rollout.image_size_px
    prepared, ik_failures = None, 0
    if success:
        renderer = ctx.renderer(garment, task.garment_dir, size)
        prepared, ik_failures = encode_episode(task, episode, garment, renderer, ctx.ik, frames,
                                               {"actor": run.actors}, {ROUND_KEY: task.round_index})  # fmt: skip
    return episode_outcome(task, episode, garment, success, distance, prepared, ik_failures, start)


def round_features(width_px: int, height_px: int, category: str) -> dict:
    """A round dataset's columns: the demonstrations' plus who chose each step."""
    return dataset_features(width_px, height_px, category) | {"actor": ACTOR_FEATURE}


def round_episodes(root: Path) -> int:
    """Episodes a round's dataset holds (0 where it kept none: the writer commits its meta with the first)."""
    info = Path(root) / "meta" / "info.json"
    return json.loads(info.read_text())["total_episodes"] if info.is_file() else 0


def policy_fingerprint(policy_dir: Path | str) -> str:
    """The checkpoint's identity: the hash of its weights (a retrained M_i is another policy)."""
    return hashlib.sha256((Path(policy_dir) / WEIGHTS).read_bytes()).hexdigest()[:16]


@dataclass(frozen=True)
class DaggerRoundRequest:
    policy_dir: Path
    garments: list[tuple[str, str]]  # (garment id, folder): the policy's training garments, used round robin
    rollouts: int  # attempts; only successes are kept
    round_index: int = 1
    seed: int = 0  # rollout i starts from episode_seed(seed, i)
    workers: int = 1
    keep: int | None = None  # stop once the round's dataset holds this many episodes
    config: DaggerConfig = field(default_factory=DaggerConfig)
    policy_id: str | None = None  # the policy's artifact id, when it is one (a parent of every episode)
    executor: Executor = POOL  # where the rollouts run: the spawned pool, or Ray

    def __post_init__(self) -> None:
        if self.rollouts < 1 or self.round_index < 1:
            raise ValueError(f"rollouts ({self.rollouts}) and round_index ({self.round_index}) must be at least 1")


def check_training_garments(policy_dir: Path, garments: list[tuple[str, str]]) -> None:
    """A round rolls out on garments the policy trained on, never on held-out ones (evaluation's)."""
    trained = training_garments(policy_dir)
    unseen = sorted({g for g, _ in garments} - trained)
    if unseen:
        raise ValueError(f"{len(unseen)} of the round's garments are not in {policy_dir}'s training datasets (e.g. "
                         f"{unseen[0]}): a DAgger round rolls out on training garments only")  # fmt: skip


def run_dagger_round(root: Path, request: DaggerRoundRequest, store: ArtifactStore | None = None,
                     progress: bool = False, partition: str | None = None,
                     run_id: str | None = None) -> DemoSummary:  # fmt: skip
    """Roll ``request.policy_dir`` out with expert recovery and commit the successful episodes to the round's
    LeRobot dataset at ``root`` (``mode`` kg_dagger, the round in each episode's metadata); with a ``store``,
    ``demonstrations`` manifest rows whose parents are the garment (and the policy). Resumable, as demonstrations."""
    check_training_garments(Path(request.policy_dir), request.garments)
    cfg = request.config
    width, height = cfg.rollout.image_size_px
    writer = open_dataset(root, round_features(width, height, garments_category(request.garments)))
    fingerprint = policy_fingerprint(request.policy_dir)
    params = to_jsonable_python({"dagger": cfg, "sim": DEMO_SIM}) | {
        "policy": fingerprint, "round": request.round_index, "dataset_root": str(Path(root).resolve())}
    tasks = {}
    for i in range(request.rollouts):
        gid, folder = request.garments[i % len(request.garments)]
        seed = episode_seed(request.seed, i)
        aid = artifact_id("episode", [gid, fingerprint], params, seed, DAGGER_CODE_VERSION)
        tasks[aid] = DaggerTask(str(Path(request.policy_dir).resolve()), gid, folder, seed, cfg, writer.format,
                                request.round_index)  # fmt: skip
    made_by = Provenance(DAGGER_STAGE, DAGGER_CODE_VERSION, "kg-dagger",
                         (request.policy_id,) if request.policy_id else ())  # fmt: skip
    batch = EpisodeBatch(params, request.workers, request.keep, made_by, request.executor)
    return record_episodes(root, writer, tasks, dagger_worker, batch, store, progress, partition, run_id)
