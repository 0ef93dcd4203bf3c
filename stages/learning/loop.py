"""The KG-DAgger loop without Dagster: M_0 on base demonstrations, then round i (M_{i-1} rolled out with expert
recovery) and M_i trained on the base data plus every round so far, aggregated by reference.

Layout under ``work``: ``policies/<name>-m0 .. <name>-m{R-1}``, ``policies/<name>`` (M_R, the loop's final
policy) and ``datasets/<name>-round{i}``. Every piece is found again when it is finished and resumed when it is
not, so an interrupted loop continues where it stopped.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from stages.executor import POOL, Executor, fan_out
from storage import ArtifactStore

from .checkpoint import CONFIG, read_config, training_garments
from .config import Preset
from .dagger import DaggerConfig, DaggerRoundRequest, round_episodes, run_dagger_round
from .train import train_policy


def train_once(datasets: list[Path], preset: Preset, out: Path, extra: dict | None = None,
               progress: bool = True) -> Path:  # fmt: skip
    """The policy at ``out`` trained on ``datasets``: found when finished, resumed when interrupted."""
    if not (out / CONFIG).is_file() or read_config(out)["step"] < preset.train.steps:
        train_policy(datasets, preset.policy, preset.train, out, resume=True, progress=progress, extra=extra)
    return out


@dataclass(frozen=True)
class TrainJob:
    """One :func:`train_once` call, to be run beside others (:func:`train_side_by_side`)."""

    datasets: list[Path]
    preset: Preset
    out: Path
    extra: dict | None = None
    threads: int | None = None  # torch CPU threads of the process that trains it (None: leave torch's)


def _train_job(job: TrainJob) -> Path:
    if job.threads:
        import torch

        torch.set_num_threads(job.threads)  # not in the saved config: a run may resume with another count
    return train_once(job.datasets, job.preset, job.out, job.extra)


def train_side_by_side(jobs: list[TrainJob], workers: int, executor: Executor = POOL) -> list[Path]:
    """Independent trainings at once, one process and one torch thread each when ``workers`` > 1: a small
    policy's optimizer step does not scale past a core or two, so separate runs fill the cores better."""
    if workers > 1:
        jobs = [replace(j, threads=j.threads or 1) for j in jobs]
    return list(fan_out(_train_job, jobs, workers, executor))


@dataclass(frozen=True)
class DaggerLoopRequest:
    base: list[Path]  # the demonstration datasets M_0 trains on
    garments: dict[str, str]  # garment id -> folder: where the policies' training garments are found
    rounds: int
    keep_per_round: int  # successful episodes each round keeps
    preset: Preset
    attempts_per_keep: int = 20  # a round stops after this many rollouts per episode to keep
    fine_tune: bool = False  # M_i starts from M_{i-1}'s weights (else from scratch, as the paper's final model)
    seed: int = 0
    workers: int = 1
    config: DaggerConfig = field(default_factory=DaggerConfig)
    name: str = "kg_dagger"
    executor: Executor = POOL  # where each round's rollouts run

    def __post_init__(self) -> None:
        if self.rounds < 1 or self.keep_per_round < 1:
            raise ValueError(f"rounds ({self.rounds}) and keep_per_round ({self.keep_per_round}) must be at least 1")

    def policy_folder(self, work: Path, round_index: int) -> Path:
        """Where the loop keeps M_i: ``policies/<name>-m{i}``, and ``policies/<name>`` for the final one."""
        name = self.name if round_index == self.rounds else f"{self.name}-m{round_index}"
        return Path(work) / "policies" / name

    def m0_training(self, work: Path) -> TrainJob:
        """M_0 on the base demonstrations (a caller may train it beside other work before the loop finds it)."""
        return TrainJob(list(self.base), self.preset, self.policy_folder(work, 0), {"dagger_round": 0})


def dagger_loop(work: Path, request: DaggerLoopRequest, store: ArtifactStore | None = None,
                progress: bool = True) -> list[dict]:  # fmt: skip
    """Run the loop; one record per round: its dataset, the policy it rolled out and the one it trained."""
    work = Path(work)
    datasets = list(request.base)
    m0 = request.m0_training(work)
    current = train_once(m0.datasets, m0.preset, m0.out, m0.extra, progress)
    records = []
    for i in range(1, request.rounds + 1):
        trained_on = [(g, request.garments[g]) for g in sorted(training_garments(current)) if g in request.garments]
        if not trained_on:
            raise ValueError(f"none of {current}'s training garments are among the {len(request.garments)} given")
        root = work / "datasets" / f"{request.name}-round{i}"
        round_request = DaggerRoundRequest(current, trained_on, request.attempts_per_keep * request.keep_per_round,
                                           i, request.seed * 10 + 2 + i, request.workers, request.keep_per_round,
                                           request.config, executor=request.executor)  # fmt: skip
        summary = run_dagger_round(root, round_request, store, progress=progress)
        if round_episodes(root):  # a round that kept nothing adds nothing (M_i then retrains on the same data)
            datasets.append(root)
        preset = request.preset
        if request.fine_tune:
            preset = preset.with_train(init_from=str(current))
        trained = train_once(list(datasets), preset, request.policy_folder(work, i), {"dagger_round": i}, progress)
        records.append({"round": i, "dataset": str(root), "rolled_out": str(current), "policy": str(trained),
                        "attempted_now": summary.attempted, "kept_now": summary.kept})  # fmt: skip
        current = trained
    return records
