"""Closed-loop evaluation: a trained policy folds held-out garments in the simulator, judged as demonstrations are.

Each rollout resets the garment from the demonstrations' randomized initial states, lets the policy act at the
demonstrations' 5 Hz until the paper's termination (``max_steps``, or ``stall_actions`` consecutive actions that
move the grippers' targets less than ``stall_m``), settles, and scores the final mesh against mesh_gt (the
expert's fold from the perfect start) with the fold metric. Failed grasps are counted by the keypoint monitor:
the policy names no target, so a grasp's target is taken to be the detector keypoint nearest the jaws when they
close, and the monitor judges whether that keypoint came along.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from pydantic_core import to_jsonable_python
from scipy.stats import binomtest
from tqdm import tqdm

from stages.executor import POOL, Executor, fan_out
from stages.folding.demos import DemoConfig, episode_seed
from stages.folding.episode import DEMO_SIM, ReferenceFolds, diverged
from stages.folding.metric import FoldMetricConfig, aligned_distance
from stages.folding.monitor import GraspMonitor, MonitorConfig
from stages.folding.observation import environment_state
from stages.folding.plans import PARK_M, strategy_for
from stages.garments.io import load_garment
from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from stages.simulation.action import GRIPPERS, make_action, parse_action, state_of
from stages.simulation.env import Observation, ResetOptions

from .checkpoint import load_policy, read_config, training_garments
from .onnx import on_onnx_runtime
from .policy import DiffusionPolicy

Ending = str  # "stalled" | "max_steps" | "diverged"


@dataclass(frozen=True)
class RolloutConfig:
    max_steps: int = 300  # the paper's cut-off (60 s at 5 Hz)
    stall_m: float = 0.001  # an action moving both targets less than this (metres) is still
    stall_actions: int = 4  # this many still actions in a row end the rollout (one executed chunk)
    settle_steps: int = 3  # parked steps before judging, as demonstrations settle
    reset: ResetOptions = field(default_factory=lambda: DemoConfig().reset)
    metric: FoldMetricConfig = field(default_factory=FoldMetricConfig)
    monitor: MonitorConfig = field(default_factory=MonitorConfig)
    image_size_px: tuple[int, int] = (224, 224)  # (width, height) rendered for image policies and videos
    strategy: str | None = None  # the fold mesh_gt is made with (default: the category's, as demonstrations)


PARK = make_action(PARK_M, False, PARK_M, False)


class PolicyRunner:
    """Turns observations into actions: keeps the last ``n_obs_steps`` observations and a queue of the chunk's
    executed actions, sampling a new chunk when the queue runs dry."""

    def __init__(self, policy: DiffusionPolicy, category: str, seed: int = 0):
        self.policy, self.category = policy, category
        self.device = next(policy.parameters()).device
        self.generator = torch.Generator(self.device).manual_seed(seed)
        self.history: deque[dict[str, np.ndarray]] = deque(maxlen=policy.config.n_obs_steps)
        self.queue: deque[np.ndarray] = deque()

    def observe(self, obs: Observation, image: np.ndarray | None = None) -> None:
        """Remember an observation (one the policy acts on, or one of an expert's steps it will resume from)."""
        frame = {"state": state_of(obs.grippers)}
        if self.policy.config.observation == "keypoints":
            frame["environment_state"] = environment_state(obs.keypoints, self.category)
        else:
            frame["image"] = np.ascontiguousarray(image.transpose(2, 0, 1))
        self.history.append(frame)
        while len(self.history) < self.history.maxlen:  # the first observation repeats, as in training
            self.history.appendleft(self.history[0])

    def act(self, obs: Observation, image: np.ndarray | None = None) -> np.ndarray:
        self.observe(obs, image)
        if not self.queue:
            batch = {k: torch.from_numpy(np.stack([f[k] for f in self.history])[None]).to(self.device)
                     for k in self.history[0]}  # fmt: skip
            chunk = self.policy.sample_chunk(batch, self.generator)
            self.queue.extend(self.policy.executed(chunk)[0].cpu().numpy().astype(np.float64))
        return self.queue.popleft()

    def interrupt(self) -> None:
        """Drop the actions queued from an older chunk (someone else acted meanwhile)."""
        self.queue.clear()


class GraspCounter:
    """Failed policy grasps, judged by the keypoint monitor with the nearest keypoint at closing as the target."""

    def __init__(self, category: str, config: MonitorConfig):
        self.names = DETECTOR_CHANNELS[Category(category)]
        self.monitors = {g: GraspMonitor(config) for g in GRIPPERS}
        self.was_closed = {g: False for g in GRIPPERS}
        self.failed = 0
        self.judged = 0

    def observe(self, obs: Observation) -> None:
        for g in GRIPPERS:
            gripper = obs.grippers[g]
            if gripper.closed and not self.was_closed[g]:
                nearest = min(self.names, key=lambda n: float(np.linalg.norm(obs.keypoints[n] - gripper.position)))
                self.monitors[g].arm({g: nearest}, {g: gripper.position}, obs.keypoints)
            self.was_closed[g] = gripper.closed
            if self.monitors[g].armed:
                good, failed = self.monitors[g].check(obs)
                self.judged += len(good) + len(failed)
                self.failed += len(failed)


@dataclass(frozen=True)
class RolloutTask:
    policy_dir: str
    garment_id: str
    garment_dir: str
    seed: int
    config: RolloutConfig
    video_path: str | None = None  # record the head camera as this MP4 (and a strip PNG beside it)


@dataclass(frozen=True)
class RolloutResult:
    garment_id: str
    seed: int
    success: bool
    distance_m: float
    steps: int
    ended: Ending
    failed_grasps: int
    judged_grasps: int
    flipped: bool
    seconds: float
    video_path: str | None = None  # the MP4 the worker wrote (when one was asked for and the rollout took a step)


class RolloutContext:
    """Per process: the simulator, loaded policies, renderers, mesh_gt per (garment, strategy, flip)."""

    def __init__(self):
        from stages.simulation.env import ClothEnv

        torch.set_num_threads(1)  # the workers fill the cores, not torch's threads
        self.env = ClothEnv(DEMO_SIM)
        self.policies: dict[str, DiffusionPolicy] = {}
        self.references = ReferenceFolds()
        self._ik = None
        self.renderers: dict[tuple[int, int], list] = {}  # image size -> [renderer, garment folder it shows]

    def policy(self, folder: str) -> DiffusionPolicy:
        if folder not in self.policies:  # batch-1 chunks on one core: ONNX Runtime's denoiser (see .onnx)
            self.policies[folder] = on_onnx_runtime(load_policy(folder))
        return self.policies[folder]

    @property
    def ik(self):
        """The robot's IK (joint angles of recorded episodes), built on first use."""
        from stages.robot import BimanualIK

        self._ik = self._ik or BimanualIK()
        return self._ik

    def renderer(self, garment, garment_dir: str, size: tuple[int, int]):
        """The head camera's renderer of ``size`` (width, height), showing ``garment``."""
        from stages.rendering import Renderer, Scene
        from stages.texturing.export import load_texture

        if size not in self.renderers:  # one GL renderer per image size and process, as demonstrations keep
            self.renderers[size] = [Renderer(self.ik.robot.head_camera(*size), Scene()), None]
        renderer, shown = self.renderers[size]
        if shown != garment_dir:
            renderer.set_garment(garment, load_texture(garment_dir))
            self.renderers[size][1] = garment_dir
        return renderer

    def render(self, garment, garment_dir: str, obs: Observation, size: tuple[int, int]) -> np.ndarray:
        renderer = self.renderer(garment, garment_dir, size)
        return renderer.render(obs.vertices.astype(np.float32), gripper_poses(obs), depth=False, mask=False).rgb


_CONTEXT: RolloutContext | None = None


def rollout_context() -> RolloutContext:
    """This process's :class:`RolloutContext` (Taichi and GL contexts are per process)."""
    global _CONTEXT
    _CONTEXT = _CONTEXT or RolloutContext()
    return _CONTEXT


def gripper_poses(obs: Observation) -> list:
    from stages.rendering import GripperPose

    return [GripperPose(tuple(obs.grippers[g].position), obs.grippers[g].closed) for g in GRIPPERS]


def target_step_m(action: np.ndarray, previous: np.ndarray) -> float:
    """How far an action moves the grippers' targets from the previous one (the farther gripper, metres): what
    the stall rule compares with ``stall_m``."""
    now, before = parse_action(action), parse_action(previous)
    return max(float(np.linalg.norm(now[g][0] - before[g][0])) for g in GRIPPERS)


def rollout_worker(task: RolloutTask) -> RolloutResult:
    """One closed-loop rollout of the policy on one garment from one randomized start."""
    ctx, cfg = rollout_context(), task.config
    start = time.perf_counter()
    garment = load_garment(task.garment_dir)
    policy = ctx.policy(task.policy_dir)
    runner = PolicyRunner(policy, garment.category, task.seed)
    grasps = GraspCounter(garment.category, cfg.monitor)
    obs = ctx.env.reset(garment, task.seed, cfg.reset)
    render = policy.config.observation == "image" or task.video_path is not None
    frames, previous, still, steps, ended = [], None, 0, 0, "max_steps"
    while steps < cfg.max_steps:
        if diverged(obs.vertices):
            ended = "diverged"
            break
        image = ctx.render(garment, task.garment_dir, obs, cfg.image_size_px) if render else None
        if task.video_path is not None:
            frames.append(image)
        action = runner.act(obs, image)
        if previous is not None:
            still = still + 1 if target_step_m(action, previous) < cfg.stall_m else 0
        previous = action
        obs = ctx.env.step(action)
        steps += 1
        grasps.observe(obs)
        if still >= cfg.stall_actions:
            ended = "stalled"
            break
    if ended != "diverged":
        for _ in range(cfg.settle_steps):
            obs = ctx.env.step(PARK)
    strategy = strategy_for(garment.category, cfg.strategy)[0]
    reference = ctx.references.get(ctx.env, task.garment_id, garment, strategy, obs.flipped)
    blown_up = ended == "diverged" or diverged(obs.vertices) or diverged(reference)
    distance = float("inf") if blown_up else aligned_distance(obs.vertices, reference)
    if frames:  # written here, on the shared path: the frames never travel back to the caller
        write_video(np.stack(frames), Path(task.video_path))
    return RolloutResult(
        garment_id=task.garment_id, seed=task.seed, success=bool(distance < cfg.metric.threshold_m),
        distance_m=distance, steps=steps, ended=ended, failed_grasps=grasps.failed, judged_grasps=grasps.judged,
        flipped=bool(obs.flipped), seconds=time.perf_counter() - start,
        video_path=task.video_path if frames else None,
    )  # fmt: skip


def write_video(frames: np.ndarray, path: Path) -> None:
    """A rollout's frames as an MP4 at the demonstrations' rate, and a strip PNG of a few of them beside it."""
    from stages.datasets import encode_video
    from stages.folding.demos import FPS

    encode_video(frames, path, FPS)
    write_strip(frames, path.with_suffix(".png"))


@dataclass(frozen=True)
class EvaluationRequest:
    policy_dir: Path
    garments: list[tuple[str, str]]  # (garment id, garment folder), used round robin
    rollouts: int
    seed: int = 0  # rollout i starts from episode_seed(seed, i), as demonstration i does
    workers: int = 1
    videos: int = 0  # the first this many rollouts are recorded as MP4
    config: RolloutConfig = field(default_factory=RolloutConfig)
    executor: Executor = POOL  # where the rollouts run: the spawned pool, or Ray


@dataclass(frozen=True)
class EvaluationSummary:
    out: Path
    rollouts: int
    successes: int
    interval_95: tuple[float, float]  # Wilson score interval of the success rate
    seconds: float
    rows: list[dict]

    @property
    def success_rate(self) -> float:
        return self.successes / self.rollouts if self.rollouts else 0.0

    @property
    def rollouts_per_hour(self) -> float:
        return 3600.0 * self.rollouts / self.seconds if self.seconds else 0.0


def wilson_interval(successes: int, trials: int) -> tuple[float, float]:
    if trials == 0:
        return 0.0, 1.0
    ci = binomtest(successes, trials).proportion_ci(0.95, method="wilson")
    return float(ci.low), float(ci.high)


@dataclass(frozen=True)
class PairedComparison:
    """Two evaluations on the same held-out starts. Only the starts that one of them folded and the other did not
    tell them apart: the exact McNemar test is a binomial test on those."""

    starts: int
    both_folded: int
    only_first: int
    only_second: int
    p_value: float  # two-sided, of "the two policies fold as often"


def paired_comparison(first: Path, second: Path) -> PairedComparison:
    """Compare the evaluation folders ``first`` and ``second`` (their ``rollouts.parquet``) start by start; they must
    have rolled out on the same garments from the same seeds."""
    import pyarrow.parquet as pq

    tables = [sorted(pq.read_table(Path(f) / "rollouts.parquet").to_pylist(), key=lambda r: r["rollout"])
              for f in (first, second)]  # fmt: skip
    starts = [[(r["garment_id"], r["seed"]) for r in rows] for rows in tables]
    if starts[0] != starts[1]:
        raise ValueError(f"{first} and {second}: not the same held-out garments and starts; compare evaluations "
                         "made with the same --seed and count")  # fmt: skip
    outcomes = [(a["success"], b["success"]) for a, b in zip(*tables)]
    only_first = sum(a and not b for a, b in outcomes)
    only_second = sum(b and not a for a, b in outcomes)
    discordant = only_first + only_second
    p_value = float(binomtest(min(only_first, only_second), discordant).pvalue) if discordant else 1.0
    return PairedComparison(len(outcomes), sum(a and b for a, b in outcomes), only_first, only_second, p_value)


def check_held_out(policy_dir: Path, garments: list[tuple[str, str]]) -> None:
    seen = training_garments(policy_dir) & {g for g, _ in garments}
    if seen:
        raise ValueError(f"{len(seen)} of the evaluation garments were in {policy_dir}'s training datasets "
                         f"(e.g. {min(seen)}): evaluate on held-out garments (another --seed)")  # fmt: skip


def check_observes(policy_dir: Path, garments: list[tuple[str, str]]) -> None:
    """A keypoints policy reads the keypoints of the category it was trained on: refuse other garments."""
    from stages.folding.observation import environment_state_names

    names = read_config(policy_dir).get("environment_names")
    categories = {load_garment(folder).category for _, folder in garments}
    for category in categories:
        if names is not None and names != environment_state_names(category):
            first = names[0].split(".")[0]
            raise ValueError(f"{policy_dir} observes {len(names) // 3} keypoints ({first}, ...); these garments are "
                             f"{category}s with other keypoints: one policy per template")  # fmt: skip


def evaluate_policy(request: EvaluationRequest, out: Path, progress: bool = False) -> EvaluationSummary:
    """Roll the policy out on held-out garments; write ``rollouts.parquet`` (one row per rollout),
    ``summary.json``, ``summary.png`` and ``videos/rollout_NNN.mp4`` (+ a strip PNG each) under ``out``."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    out = Path(out)
    check_held_out(Path(request.policy_dir), request.garments)
    check_observes(Path(request.policy_dir), request.garments)
    tasks = [
        RolloutTask(str(Path(request.policy_dir).resolve()), *request.garments[i % len(request.garments)],
                    episode_seed(request.seed, i), request.config,
                    str(out / "videos" / f"rollout_{i:03d}.mp4") if i < request.videos else None)
        for i in range(request.rollouts)
    ]  # fmt: skip
    (out / "videos").mkdir(parents=True, exist_ok=True)
    start, rows, successes = time.perf_counter(), [], 0
    bar = tqdm(total=len(tasks), desc="evaluate", unit="rollout", disable=not progress)
    try:
        for i, result in enumerate(fan_out(rollout_worker, tasks, request.workers, request.executor)):
            row = {k: v for k, v in asdict(result).items() if k != "video_path"} | {"rollout": i}
            if result.video_path is not None:
                row["video_path"] = str(Path(result.video_path).relative_to(out))
            rows.append(row)
            successes += result.success
            bar.set_postfix(success=f"{successes}/{len(rows)}")
            bar.update()
    finally:
        bar.close()
    summary = EvaluationSummary(out, len(rows), successes, wilson_interval(successes, len(rows)),
                                time.perf_counter() - start, rows)  # fmt: skip
    pq.write_table(pa.Table.from_pylist(rows), out / "rollouts.parquet")
    (out / "summary.json").write_text(json_summary(summary, request))
    plot_summary(summary, out / "summary.png")
    return summary


def json_summary(summary: EvaluationSummary, request: EvaluationRequest) -> str:
    import json

    ended = {e: sum(r["ended"] == e for r in summary.rows) for e in ("stalled", "max_steps", "diverged")}
    return json.dumps({
        "policy": str(request.policy_dir), "rollouts": summary.rollouts, "successes": summary.successes,
        "success_rate": summary.success_rate, "interval_95": list(summary.interval_95), "seed": request.seed,
        "garments": len(request.garments), "ended": ended, "seconds": summary.seconds,
        "rollouts_per_hour": summary.rollouts_per_hour,
        "failed_grasps": sum(r["failed_grasps"] for r in summary.rows),
        "config": to_jsonable_python(request.config),
    }, indent=1)  # fmt: skip


def write_strip(frames: np.ndarray, path: Path, count: int = 8) -> None:
    """``count`` frames evenly spaced over a rollout, side by side."""
    from PIL import Image

    picks = frames[np.linspace(0, len(frames) - 1, min(count, len(frames))).round().astype(int)]
    Image.fromarray(np.concatenate(list(picks), axis=1)).save(path)


def plot_summary(summary: EvaluationSummary, path: Path, threshold_m: float | None = None) -> None:
    """Fold distance per rollout (sorted, successes green) against the threshold, and how rollouts ended."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    threshold_m = threshold_m or FoldMetricConfig().threshold_m
    rows = sorted(summary.rows, key=lambda r: r["distance_m"])
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.5), dpi=100, gridspec_kw={"width_ratios": [3, 1]})
    d = [min(r["distance_m"], 1.0) for r in rows]
    a.bar(range(len(d)), d, color=["tab:green" if r["success"] else "tab:red" for r in rows])
    a.axhline(threshold_m, color="k", lw=1, ls="--", label=f"success below {threshold_m:.2f} m")
    lo, hi = summary.interval_95
    a.set_title(f"{summary.successes}/{summary.rollouts} folded ({summary.success_rate:.0%}, 95% CI "
                f"{lo:.0%}-{hi:.0%})")  # fmt: skip
    a.set_xlabel("rollout (sorted)")
    a.set_ylabel("fold distance to mesh_gt (m)")
    a.legend()
    ended = ["stalled", "max_steps", "diverged"]
    b.bar(ended, [sum(r["ended"] == e for r in rows) for e in ended], color="tab:gray")
    b.set_title("ended by")
    b.tick_params(axis="x", rotation=30)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
