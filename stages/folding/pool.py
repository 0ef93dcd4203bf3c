"""The local fan-out of episode-sized work (demonstrations, rollouts, DAgger rollouts) over spawned processes."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from typing import TypeVar

Task = TypeVar("Task")
Result = TypeVar("Result")


def fan_out(worker: Callable[[Task], Result], tasks: Iterable[Task], workers: int) -> Iterator[Result]:
    """``worker(task)`` for each task, results in task order: in this process for ``workers <= 1``, else on
    ``workers`` spawned processes. Closing the iterator early (a caller that has what it needs) cancels the tasks
    not yet started instead of waiting for them."""
    if workers <= 1:
        yield from map(worker, tasks)
        return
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
