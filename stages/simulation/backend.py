"""Taichi start-up: one ``ti.init`` per process (a second one would invalidate every field and kernel).

Parallel workers must be started with the ``spawn`` method: forking a process after ``ti.init`` hangs.
"""

from __future__ import annotations

import contextlib
import os
import sys
from typing import Literal

Backend = Literal["cpu", "cuda", "vulkan"]
_state: dict[str, str] = {}  # the process-wide Taichi runtime is global by nature; this records how it started


def init_taichi(backend: Backend = "cpu", threads: int | None = None) -> str:
    """Start Taichi once for ``backend``; later calls with the same backend are no-ops."""
    import taichi as ti

    if "backend" in _state:
        if _state["backend"] != backend:
            raise RuntimeError(
                f"Taichi already runs on {_state['backend']!r} in this process; cannot switch to {backend!r}"
            )
        return _state["backend"]
    arch = {"cpu": ti.cpu, "cuda": ti.cuda, "vulkan": ti.vulkan}[backend]
    kwargs = {"offline_cache": True, "random_seed": 0, "log_level": ti.WARN}
    if backend == "cpu":
        kwargs["cpu_max_num_threads"] = threads or os.cpu_count() or 1
    with contextlib.redirect_stdout(sys.stderr):  # "[Taichi] Starting on arch=..." is not program output
        ti.init(arch=arch, **kwargs)
    _state["backend"] = backend
    return backend


def current_backend() -> str:
    """The backend Taichi was started on in this process."""
    if "backend" not in _state:
        raise RuntimeError("Taichi is not started: call init_taichi() first")
    return _state["backend"]
