"""Demonstrations: scripted folding episodes on textured garments, rendered from the head camera and written
as a LeRobot v2.1 dataset, with one manifest row per kept episode.

:func:`demo_worker` is the unit of work (one episode) that a spawned process pool here, or a distributed
engine elsewhere, calls: it runs the episode, judges it against mesh_gt, and for a success renders, encodes and
stages the episode's files (video, columns) in the dataset's staging folder, returning only their paths and
statistics for the single writer to commit (on a cluster the dataset root is a path every node mounts).
Each worker process keeps one simulator, renderer and IK solver (Taichi and GL contexts are per process).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydantic_core import to_jsonable_python
from tqdm import tqdm

from stages.datasets import DatasetError, EpisodeFormat, EpisodeInfo, LeRobotWriter, PreparedEpisode
from stages.executor import POOL, Executor, fan_out
from stages.garments.io import load_garment
from stages.rendering import GripperPose, Renderer, Scene
from stages.robot import JOINT_NAMES, BimanualIK
from stages.simulation.action import ACTION_DIM, AXIS_NAMES, GRIPPERS, STATE_DIM, parse_action
from stages.simulation.env import ResetOptions
from stages.texturing.export import load_texture
from storage import ArtifactStore, artifact_id, canonical_json, content_hash

from .episode import DEMO_SIM, Episode, EpisodeConfig, Mode, ReferenceFolds, fold_score, run_episode
from .expert import NoiseConfig
from .metric import FoldMetricConfig
from .observation import ENVIRONMENT_STATE_KEY, environment_state_feature

# part of every episode id: bumped when the same settings simulate differently or episodes gain a column (2: collision
# searches that estimate travel from the velocity; 3: a resting garment sleeps; both 2026-12-18; 4: the garment's
# keypoints as observation.environment_state, 2026-12-20), so that older episodes are not taken for new ones
DEMOS_CODE_VERSION = "demos-4"
VIDEO_KEY = "observation.images.head"
ROBOT_TYPE = "foldnet_bimanual_ur10e"
FPS = round(1.0 / DEMO_SIM.control_dt_s)


def dataset_features(width_px: int, height_px: int, category: str) -> dict:
    """The dataset's columns: LeRobot's (state, the garment's keypoints as environment state, action, head video)
    and ours (weight, stage, mode, garment, joint angles). One dataset holds one ``category``: its keypoints."""
    return {
        "observation.state": {"dtype": "float32", "shape": [STATE_DIM], "names": list(AXIS_NAMES)},
        ENVIRONMENT_STATE_KEY: environment_state_feature(category),
        "action": {"dtype": "float32", "shape": [ACTION_DIM], "names": list(AXIS_NAMES)},
        VIDEO_KEY: {"dtype": "video", "shape": [height_px, width_px, 3], "names": ["height", "width", "channels"]},
        "weight": {"dtype": "float32", "shape": [1], "names": None},
        "stage": {"dtype": "int64", "shape": [1], "names": None},
        "mode": {"dtype": "string", "shape": [1], "names": None},
        "garment_id": {"dtype": "string", "shape": [1], "names": None},
        "joint_angles": {"dtype": "float32", "shape": [len(JOINT_NAMES)], "names": list(JOINT_NAMES)},
    }


@dataclass(frozen=True)
class DemoConfig:
    mode: Mode = "perfect"
    strategy: str | None = None
    reset: ResetOptions = field(default_factory=ResetOptions)  # the randomized start (ResetOptions(perfect=True): flat)
    width_px: int = 224
    height_px: int = 224
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    metric: FoldMetricConfig = field(default_factory=FoldMetricConfig)

    def __post_init__(self) -> None:
        if self.width_px % 2 or self.height_px % 2 or min(self.width_px, self.height_px) < 32:
            raise ValueError(f"image size {self.width_px}x{self.height_px}: even sides of at least 32 px (yuv420p)")

    def episode_config(self) -> EpisodeConfig:
        return EpisodeConfig(mode=self.mode, strategy=self.strategy, reset=self.reset, noise=self.noise)


@dataclass(frozen=True)
class EpisodeTask:
    garment_id: str
    garment_dir: str  # a textured garment artifact folder (GLB + texture + sidecar)
    seed: int
    config: DemoConfig
    format: EpisodeFormat


@dataclass(frozen=True)
class EpisodeOutcome:
    task: EpisodeTask
    success: bool
    distance_m: float
    length: int
    failures: int
    flipped: bool
    completed: bool
    ik_failures: int  # steps whose targets the robot could not reach (recorded, not clipped)
    prepared: PreparedEpisode | None  # encoded and staged (files under the dataset root), for successes only
    seconds: float
    template: str
    category: str
    strategy: str


class _WorkerContext:
    """One simulator, renderer and IK per process, plus mesh_gt per (garment, strategy, flip)."""

    def __init__(self):
        from stages.simulation.env import ClothEnv

        self.env = ClothEnv(DEMO_SIM)
        self.ik = BimanualIK()
        self.renderers: dict[tuple[int, int], Renderer] = {}
        self.references = ReferenceFolds()

    def renderer(self, width: int, height: int) -> Renderer:
        if (width, height) not in self.renderers:
            self.renderers[(width, height)] = Renderer(self.ik.robot.head_camera(width, height), Scene())
        return self.renderers[(width, height)]


_CONTEXT: _WorkerContext | None = None  # the per-process worker context (see _WorkerContext)


def demo_worker(task: EpisodeTask) -> EpisodeOutcome:
    """Run, judge and (for a success) render and encode one episode."""
    global _CONTEXT
    _CONTEXT = _CONTEXT or _WorkerContext()
    ctx, cfg = _CONTEXT, task.config
    start = time.perf_counter()
    garment = load_garment(task.garment_dir)
    frames: list[tuple[np.ndarray, list[GripperPose]]] = []

    def keep(obs) -> None:
        grippers = [GripperPose(tuple(obs.grippers[g].position), obs.grippers[g].closed) for g in GRIPPERS]
        frames.append((obs.vertices.astype(np.float32), grippers))

    episode = run_episode(ctx.env, garment, task.seed, cfg.episode_config(), on_step=keep)
    reference = ctx.references.get(ctx.env, task.garment_id, garment, episode.strategy, episode.flipped)
    distance, success = fold_score(episode, reference, cfg.metric)
    prepared, ik_failures = None, 0
    if success:
        renderer = ctx.renderer(cfg.width_px, cfg.height_px)
        renderer.set_garment(garment, load_texture(task.garment_dir))
        prepared, ik_failures = encode_episode(task, episode, garment, renderer, ctx.ik, frames)
    return episode_outcome(task, episode, garment, success, distance, prepared, ik_failures, start)


def encode_episode(task, episode: Episode, garment, renderer: Renderer, ik: BimanualIK, frames: list,
                   extra_columns: dict | None = None, metadata: dict | None = None) -> tuple[PreparedEpisode, int]:
    """A kept episode rendered from its recorded ``frames`` (vertices, gripper poses), with joint angles, checked
    and encoded for the writer (``task.format``); and the number of steps the IK could not reach."""
    video = np.stack([renderer.render(v, g, depth=False, mask=False).rgb for v, g in frames])
    joints, unreached = joint_angles(ik, episode.states)
    columns = {
        "observation.state": episode.states, ENVIRONMENT_STATE_KEY: episode.environment_states,
        "action": episode.actions, "weight": episode.weights,
        "stage": episode.stages, "mode": episode.mode, "garment_id": task.garment_id, "joint_angles": joints,
    } | (extra_columns or {})  # fmt: skip
    task_name = task_text(garment.category, episode.strategy)
    return task.format.prepare(columns, {VIDEO_KEY: video}, task_name, metadata), unreached


def episode_outcome(task, episode: Episode, garment, success: bool, distance_m: float,
                    prepared: PreparedEpisode | None, ik_failures: int, started_s: float) -> EpisodeOutcome:  # fmt: skip
    return EpisodeOutcome(
        task=task, success=success, distance_m=distance_m, length=episode.length, failures=episode.failures,
        flipped=episode.flipped, completed=episode.completed, ik_failures=ik_failures, prepared=prepared,
        seconds=time.perf_counter() - started_s, template=garment.template, category=garment.category,
        strategy=episode.strategy,
    )  # fmt: skip


def joint_angles(ik: BimanualIK, states: np.ndarray) -> tuple[np.ndarray, int]:
    """Joint angles (JOINT_NAMES order) that put the tips where the states say, warm-started step to step."""
    out = np.zeros((len(states), len(JOINT_NAMES)), np.float32)
    previous, unreached = None, 0
    for t, state in enumerate(states):
        tips = parse_action(state)  # a state reads as an action: gripper -> (tip xyz, closed)
        result = ik.solve(tips["left"][0], tips["right"][0], q_init=previous)
        unreached += not result.ok
        out[t] = ik.robot.joint_angles(result.arm_q, tips["left"][1], tips["right"][1])
        previous = result
    return out, unreached


def task_text(category: str, strategy: str) -> str:
    how = {"tshirt_lr": "sleeves in, then left onto right"}.get(strategy, "with the scripted keypoint strategy")
    return f"fold the {category} ({how})"


@dataclass(frozen=True)
class DemoRequest:
    garments: list[tuple[str, str]]  # (garment id, garment folder), used round robin
    episodes: int  # attempts; only successes are kept
    config: DemoConfig = field(default_factory=DemoConfig)
    seed: int = 0
    workers: int = 1
    #: stop once the dataset holds this many episodes (the attempts not yet judged are not run; a later request
    #: with a higher ``keep`` takes them up): datasets of equal size across modes whose success rates differ
    keep: int | None = None
    executor: Executor = POOL  # where the episodes run: the spawned pool, or Ray

    def __post_init__(self) -> None:
        if self.keep is not None and self.keep < 1:
            raise ValueError(f"keep: {self.keep} must be at least 1 (or None: keep every success)")


def dataset_folder(data_root: Path | str, mode: str, template: str, template_version: str) -> Path:
    """Where a template's demonstrations of one mode live: one LeRobot dataset per template version
    (``template_version`` is the template snapshot's artifact id), so that episodes of an edited template never
    land beside the old version's: ``<data>/datasets/<mode>/<template>/<template version>``."""
    return Path(data_root) / "datasets" / mode / template / template_version


def template_version_of(store: ArtifactStore, garment_rows: list[dict]) -> str:
    """The template snapshot (artifact id) the garments were made from; they must share one."""
    meshes = store.manifest("meshes").rows(sorted({r["mesh_id"] for r in garment_rows}))
    versions = sorted({m["parent_ids"][0] for m in meshes})
    if len(versions) != 1:
        raise ValueError(f"garments of one dataset must come from one template version, got {versions or 'none'}")
    return versions[0]


def garment_folders(store: ArtifactStore, rows: list[dict]) -> list[tuple[str, str]]:
    """(garment id, folder) of ``garments`` manifest rows, for the requests whose workers open garments:
    demonstrations, evaluation and DAgger rollouts, keypoint captures.

    Workers read the garments and write their outputs (datasets, videos, images) as local files, so the store must
    be local (or a mounted shared filesystem, as on a cluster).
    """
    if not store.is_local:
        raise ValueError(
            f"garment workers need a local data root (garments are read and their outputs written as local files); "
            f"{store.root} is remote: use a local path or a mounted shared filesystem"
        )
    return [(row["id"], str(store.local_path(row["path"]))) for row in rows]


@dataclass(frozen=True)
class DemoSummary:
    attempted: int
    kept: int
    success_rate: float
    lengths: list[int]
    failures_recovered: int
    ik_unreached_steps: int
    seconds: float
    outcomes: list[dict]  # per attempt: garment, seed, success, distance, length, flipped, failures

    @property
    def episodes_per_second(self) -> float:
        return self.attempted / self.seconds if self.seconds else 0.0


DEMOS_STAGE = "folding.demonstrations"


@dataclass(frozen=True)
class Provenance:
    """What the manifest rows of a batch of episodes say made them."""

    stage: str = DEMOS_STAGE
    code_version: str = DEMOS_CODE_VERSION
    maker: str = "scripted-expert"  # the failure rows' provider
    parents: tuple[str, ...] = ()  # besides each episode's garment (e.g. the policy that acted)


def _episode_row(
    *, aid: str, outcome: EpisodeOutcome, info: EpisodeInfo, params: dict, root: Path, partition: str | None,
    run_id: str | None, store: ArtifactStore, made_by: Provenance,
) -> dict:  # fmt: skip
    """The ``demonstrations`` manifest row of a kept episode, committed to the dataset at ``root`` as ``info``."""
    digest, size = content_hash(store.fs, str(info.data_path))
    video = str(next(iter(info.video_paths.values())))
    task = outcome.task
    return {
        "id": aid, "kind": "episode", "stage": made_by.stage, "partition": partition,
        "parent_ids": [task.garment_id, *made_by.parents], "params_json": canonical_json(params), "seed": task.seed,
        "code_version": made_by.code_version, "content_hash": digest, "path": str(info.data_path), "size_bytes": size,
        "run_id": run_id, "template_name": outcome.template, "category": outcome.category,
        "garment_id": task.garment_id,
        "dataset_root": str(Path(root).resolve()), "episode_index": info.episode_index, "video_path": video,
        "mode": task.config.mode, "strategy": outcome.strategy, "length": outcome.length,
        "fold_distance_m": outcome.distance_m, "failures_recovered": outcome.failures, "flipped": outcome.flipped,
        "ik_unreached_steps": outcome.ik_failures,
    }  # fmt: skip


def _failed_row(aid: str, outcome: EpisodeOutcome, partition: str | None, run_id: str | None,
                made_by: Provenance) -> dict:  # fmt: skip
    if not np.isfinite(outcome.distance_m):
        why = "the simulation (of the episode or of its mesh_gt) blew up"
    elif not outcome.completed:
        why = "did not finish within max_steps"
    else:
        why = f"fold distance {outcome.distance_m:.4f} m is not below the success threshold"
    fid = artifact_id("failure", [aid], {}, None, made_by.stage)
    return {
        "id": fid, "kind": "failure", "stage": made_by.stage, "partition": partition,
        "parent_ids": [outcome.task.garment_id, *made_by.parents], "params_json": "{}", "seed": outcome.task.seed,
        "code_version": made_by.code_version, "content_hash": "", "path": "", "size_bytes": 0, "run_id": run_id,
        "item_id": aid, "provider": made_by.maker, "error": f"episode rejected: {why}",
    }  # fmt: skip


def garments_category(garments: list[tuple[str, str]]) -> str:
    """The one category of ``garments`` (id, folder): a dataset's environment state holds that category's
    keypoints, so a dataset holds one category."""
    categories = sorted({load_garment(folder).category for _, folder in garments})
    if len(categories) != 1:
        raise ValueError(f"a demonstration dataset holds garments of one category, got {categories or 'no garments'}")
    return categories[0]


def open_dataset(root: Path, features: dict) -> LeRobotWriter:
    """The dataset at ``root``, new or resumed; one written by an older FoldNet (other features) is refused."""
    try:
        return LeRobotWriter(root, FPS, features, ROBOT_TYPE)
    except DatasetError as error:
        raise DatasetError(f"{error} (this FoldNet writes {DEMOS_CODE_VERSION} demonstrations; those of demos-3 and "
                           f"before have no {ENVIRONMENT_STATE_KEY})") from error  # fmt: skip


def episode_seed(base_seed: int, index: int) -> int:
    return int(np.random.SeedSequence([base_seed, index, 0xF01D]).generate_state(1)[0])


def recipe(config: DemoConfig) -> dict:
    """Everything besides garment and seed that decides an episode (image size, metric and the full episode
    config with its noise, motion, monitor and reset settings; the simulator): part of its artifact id."""
    return to_jsonable_python({"demo": config, "episode": config.episode_config(), "sim": DEMO_SIM})


def generate_demonstrations(
    root: Path, request: DemoRequest, store: ArtifactStore | None = None, progress: bool = False,
    partition: str | None = None, run_id: str | None = None,
) -> DemoSummary:  # fmt: skip
    """Attempt ``request.episodes`` episodes and commit the successful ones to the dataset at ``root``.

    With a ``store``, each kept episode gets a ``demonstrations`` manifest row (parents: its garment) and each
    failed attempt a ``failures`` row; attempts already recorded there for this dataset are not run again."""
    cfg = request.config
    writer = open_dataset(root, dataset_features(cfg.width_px, cfg.height_px, garments_category(request.garments)))
    params = recipe(cfg) | {"dataset_root": str(Path(root).resolve())}
    tasks = {}
    for i in range(request.episodes):
        gid, folder = request.garments[i % len(request.garments)]
        seed = episode_seed(request.seed, i)
        aid = artifact_id("episode", [gid], params, seed, DEMOS_CODE_VERSION)
        tasks[aid] = EpisodeTask(gid, folder, seed, cfg, writer.format)
    batch = EpisodeBatch(params, request.workers, request.keep, executor=request.executor)
    return record_episodes(root, writer, tasks, demo_worker, batch, store, progress, partition, run_id)


@dataclass(frozen=True)
class EpisodeBatch:
    """How :func:`record_episodes` runs and records a batch of episode tasks."""

    params: dict  # what decides an episode besides garment and seed (its rows' params_json)
    workers: int = 1
    keep: int | None = None  # stop once the dataset holds this many episodes
    made_by: Provenance = Provenance()
    executor: Executor = POOL


def record_episodes(
    root: Path, writer: LeRobotWriter, tasks: dict, worker, batch: EpisodeBatch, store: ArtifactStore | None = None,
    progress: bool = False, partition: str | None = None, run_id: str | None = None,
) -> DemoSummary:  # fmt: skip
    """Run ``worker`` on ``tasks`` (episode id -> task with ``garment_id``, ``seed`` and ``config.mode``; the
    worker returns an :class:`EpisodeOutcome`) and commit the successes to ``writer``'s dataset at ``root``; with
    a ``store``, manifest rows of the kept episodes and of the failed attempts, and tasks already recorded there
    are skipped. Closes ``writer``."""
    done = set()
    if store is not None:
        done = store.manifest("demonstrations").ids() | set(store.manifest("failures").read(
            {"stage": batch.made_by.stage}).column("item_id").to_pylist())  # fmt: skip
    todo = {aid: task for aid, task in tasks.items() if aid not in done}
    if batch.keep is not None and writer.total_episodes >= batch.keep:
        todo = {}
    ids = {(task.garment_id, task.seed): aid for aid, task in todo.items()}
    start, kept, records = time.perf_counter(), 0, []
    mode = next(iter(tasks.values())).config.mode if tasks else ""
    bar = tqdm(total=len(todo), desc=f"episodes ({mode})", unit="ep", disable=not progress)
    outcomes = fan_out(worker, list(todo.values()), batch.workers, batch.executor)
    try:
        for n, outcome in enumerate(outcomes, start=1):
            aid = ids[(outcome.task.garment_id, outcome.task.seed)]
            if outcome.prepared is not None:
                info = writer.add_prepared(outcome.prepared)
                kept += 1
                if store is not None:
                    row = _episode_row(aid=aid, outcome=outcome, info=info, params=batch.params, root=root,
                                       partition=partition, run_id=run_id, store=store, made_by=batch.made_by)
                    store.manifest("demonstrations").append([row])
            elif store is not None:
                store.manifest("failures").append([_failed_row(aid, outcome, partition, run_id, batch.made_by)])
            records.append({
                "garment_id": outcome.task.garment_id, "seed": outcome.task.seed, "success": outcome.success,
                "distance_m": outcome.distance_m, "length": outcome.length, "flipped": outcome.flipped,
                "failures": outcome.failures, "completed": outcome.completed, "seconds": outcome.seconds,
                "ik_unreached_steps": outcome.ik_failures,
            })  # fmt: skip
            elapsed = time.perf_counter() - start
            bar.set_postfix(ep_per_s=f"{n / elapsed:.2f}", success=f"{kept / n:.0%}")
            bar.update()
            if batch.keep is not None and writer.total_episodes >= batch.keep:
                break
    finally:
        outcomes.close()  # leaving early (keep reached, or an error) cancels the attempts not started
        bar.close()
        writer.close()
    return DemoSummary(
        attempted=len(records), kept=kept, success_rate=kept / max(len(records), 1),
        lengths=[r["length"] for r in records if r["success"]],
        failures_recovered=sum(r["failures"] for r in records),
        ik_unreached_steps=sum(r["ik_unreached_steps"] for r in records), seconds=time.perf_counter() - start,
        outcomes=records,
    )  # fmt: skip
