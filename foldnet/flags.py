"""Command-line flags shared by the commands that fan work out (episodes, rollouts, keypoint captures)."""

from __future__ import annotations

import argparse

from stages.executor import EXECUTOR_KINDS, Executor, ExecutorUnavailable


def add_fan_out_flags(p: argparse.ArgumentParser, workers: int = 1) -> None:
    """``--workers``, ``--executor pool|ray`` and ``--ray-address``; read them back with :func:`executor_of`."""
    p.add_argument("--workers", type=int, default=workers, help="parallel workers: spawned processes (one per "
                   "core), or the CPUs of a local Ray (default %(default)s)")  # fmt: skip
    p.add_argument("--executor", choices=EXECUTOR_KINDS, help="pool (the default): spawned processes on this "
                   "machine; ray: Ray tasks, on a local Ray or the cluster of --ray-address (pip install "
                   "'foldnet[ray]'; on a cluster --data must be a path every node mounts)")  # fmt: skip
    p.add_argument("--ray-address", metavar="ADDR", help="join this Ray cluster (e.g. ray://head:10001, head:6379 "
                   "or auto) instead of starting a local Ray; implies --executor ray")  # fmt: skip


def executor_of(args: argparse.Namespace) -> Executor:
    """The executor the flags ask for; exits with the message when it cannot run here (Ray not installed)."""
    kind = args.executor or ("ray" if args.ray_address else "pool")
    try:
        executor = Executor(kind, args.ray_address)
        executor.check()
    except (ExecutorUnavailable, ValueError) as exc:
        raise SystemExit(f"foldnet: {exc}") from None
    return executor
