"""Taichi start-up: one ``ti.init`` per process (a second one would invalidate every field and kernel).

Parallel workers must be started with the ``spawn`` method: forking a process after ``ti.init`` hangs.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Literal

Backend = Literal["cpu", "cuda", "vulkan"]
_state: dict[str, str] = {}  # the process-wide Taichi runtime is global by nature; this records how it started
COMPILING_NOTICE = "compiling simulator kernels (first run only, about 2 minutes)"
_launched: set[str] = set()  # kernel sets launched in this process (see compiling_notice)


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


@contextlib.contextmanager
def compiling_notice(kernels: str, cache_dir: Path | None = None) -> Iterator[None]:
    """Around the first launch in this process of the kernel set ``kernels`` (a digest of what they are compiled
    from): unless Taichi's offline cache holds them, say so once on stderr, as Taichi compiles them for minutes
    with no word. Taichi tells no cache hits, and writes its cache when the process exits: so does this a marker
    of the set there, once a launch has succeeded (a run stopped while compiling leaves none)."""
    if cache_dir is None:
        import taichi as ti

        cache_dir = Path(ti.lang.impl.current_cfg().offline_cache_file_path)
    marker = cache_dir / f"foldnet-kernels-{kernels}"
    cold = kernels not in _launched and not marker.exists()
    if cold:
        print(COMPILING_NOTICE, file=sys.stderr, flush=True)
    yield
    if kernels not in _launched:
        _launched.add(kernels)
        if cold:
            atexit.register(_touch, marker)


def _touch(marker: Path) -> None:
    with contextlib.suppress(OSError):  # a read-only cache: the notice shows again, nothing else is lost
        marker.parent.mkdir(parents=True, exist_ok=True)
        marker.touch()
