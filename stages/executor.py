"""Where episode-sized work fans out: the local spawned pool, or Ray (a local Ray or a cluster).

One worker function, the same results in task order, whichever executor runs it: demonstrations
(:mod:`stages.folding.demos`), evaluation rollouts (:mod:`stages.learning.evaluate`), DAgger rollouts
(:mod:`stages.learning.dagger`) and keypoint captures (:mod:`stages.keypoints.dataset`) all call :func:`fan_out`.
Workers read garments and write their large outputs (videos, episode columns, images) as files under the data
root, and return small records: on a cluster the data root must be a path every node mounts.

Ray is optional (``pip install 'foldnet[ray]'``) and imported only when an :class:`Executor` of kind ``ray``
runs something.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from functools import cache
from typing import Literal, TypeVar

Task = TypeVar("Task")
Result = TypeVar("Result")
ExecutorKind = Literal["pool", "ray"]
EXECUTOR_KINDS: tuple[ExecutorKind, ...] = ("pool", "ray")
RAY_EXTRA = "pip install 'foldnet[ray]'"


class ExecutorUnavailable(RuntimeError):
    """The executor asked for cannot run here (Ray not installed); the message says what to install."""


@dataclass(frozen=True)
class Executor:
    """How :func:`fan_out` runs its tasks (the worker count is the caller's ``workers``).

    ``pool``: in the calling process for ``workers <= 1``, else on ``workers`` spawned processes.
    ``ray``: one Ray task per unit of work (``num_cpus=1`` each). A Ray already initialized in this process (a
    test's, a Dagster resource's) is used as it is; else, with no ``ray_address``, a local Ray with ``workers``
    CPUs is started (and kept for the process), and with an address (``ray://head:10001``, ``head:6379`` or
    ``auto``) that cluster is joined and schedules the tasks over all its CPUs.
    """

    kind: ExecutorKind = "pool"
    ray_address: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in EXECUTOR_KINDS:
            raise ValueError(f"executor {self.kind!r}: one of {', '.join(EXECUTOR_KINDS)}")
        if self.ray_address is not None and self.kind != "ray":
            raise ValueError(f"a Ray address ({self.ray_address}) is for the ray executor, not {self.kind!r}")

    def check(self) -> None:
        """Raise :class:`ExecutorUnavailable` now (not at the first task) when this executor cannot run here."""
        if self.kind == "ray":
            _import_ray()


POOL = Executor()


def fan_out(worker: Callable[[Task], Result], tasks: Iterable[Task], workers: int,
            executor: Executor = POOL) -> Iterator[Result]:  # fmt: skip
    """``worker(task)`` for each task, results in task order, on ``executor`` (see :class:`Executor`). Closing the
    iterator early (a caller that has what it needs) cancels the tasks not yet started instead of waiting for them.
    ``worker`` must be a module-level function (it is sent to other processes by name)."""
    if executor.kind == "ray":
        yield from _ray_fan_out(worker, list(tasks), workers, executor.ray_address)
        return
    if workers <= 1:
        yield from map(worker, tasks)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from stages.rendering import rasterize_in_calling_thread

    spawn = multiprocessing.get_context("spawn")  # never fork a process that may hold Taichi, GL or torch state
    # each worker renders in its own thread: the workers, not llvmpipe's threads, fill the cores
    pool = ProcessPoolExecutor(workers, mp_context=spawn, initializer=rasterize_in_calling_thread)
    try:
        futures = [pool.submit(worker, task) for task in tasks]
        for future in futures:
            yield future.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


# ---------------------------------------------------------------------------------------------- Ray


def _import_ray():
    try:
        import ray
    except ImportError as error:
        raise ExecutorUnavailable(f"the ray executor needs Ray, which is not installed: {RAY_EXTRA}") from error
    return ray


_WORKER_READY = False  # per Ray worker process: the pool's initializer has run


def _in_ray_worker(worker: Callable[[Task], Result], task: Task) -> Result:
    """A Ray task: the pool's process initializer once per worker process, then the worker."""
    global _WORKER_READY
    if not _WORKER_READY:
        from stages.rendering import rasterize_in_calling_thread

        rasterize_in_calling_thread()  # before the process's first renderer, as the pool's initializer does
        _WORKER_READY = True
    return worker(task)


@cache
def _remote(ray):
    return ray.remote(num_cpus=1)(_in_ray_worker)


def _connect(ray, workers: int, address: str | None) -> None:
    if ray.is_initialized():
        return
    if address is None:
        ray.init(num_cpus=max(workers, 1), include_dashboard=False)
    else:
        ray.init(address=address)


def _ray_fan_out(worker, tasks: list, workers: int, address: str | None) -> Iterator:
    ray = _import_ray()
    _connect(ray, workers, address)
    remote = _remote(ray)
    refs = [remote.remote(worker, task) for task in tasks]
    done = 0
    try:
        for ref in refs:
            yield ray.get(ref)
            done += 1
    finally:
        pending = refs[done:]
        for ref in pending:  # queued tasks are dropped (a running one may be interrupted, or finish)
            ray.cancel(ref)
        if pending:  # wait until the running ones have ended, as the pool's shutdown does
            ray.wait(pending, num_returns=len(pending))
