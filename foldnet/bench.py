"""Benchmarks (``foldnet bench ...``): performance figures as JSON, never as timed tests."""

from __future__ import annotations

import os
import platform
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.io import write_garment
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.garments.validity import check_mesh


def bench_meshes(per_template: int = 40, edge_length_m: float = MeshConfig.edge_length_m) -> dict:
    """Synthesis + validity of ``per_template`` garments of every template, in this one process (one core).

    ``meshes_per_second_per_core`` counts synthesis and checks, the work a simulator worker would redo; writing
    the files is timed separately as ``meshes_per_second_with_files``.
    """
    config = MeshConfig(edge_length_m=edge_length_m)
    templates = [load_template(p) for p in sorted(DEFAULT_TEMPLATES_DIR.glob("*.yaml"))]
    for t in templates:  # warm-up: imports, first Triangle call
        check_mesh(synthesize_mesh(t, 0, config))
    per, vertices, faces, invalid = {}, [], [], 0
    start = time.perf_counter()
    for t in templates:
        t0 = time.perf_counter()
        nv = []
        for seed in range(per_template):
            mesh = synthesize_mesh(t, seed, config)
            validity = check_mesh(mesh)
            invalid += not validity.valid
            nv.append(len(mesh.vertices))
            faces.append(len(mesh.faces))
        vertices += nv
        per[t.name] = {
            "meshes_per_second": per_template / (time.perf_counter() - t0),
            "mean_vertices": float(np.mean(nv)),
        }
    elapsed = time.perf_counter() - start
    total = per_template * len(templates)

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        for i in range(min(total, 50)):
            mesh = synthesize_mesh(templates[i % len(templates)], i, config)
            folder = Path(tmp) / str(i)
            folder.mkdir()
            write_garment(mesh, folder, check_mesh(mesh).metrics())
        with_files = min(total, 50) / (time.perf_counter() - t0)

    return {
        "benchmark": "meshes",
        "meshes_per_second_per_core": total / elapsed,
        "meshes_per_second_with_files": with_files,
        "mean_vertices": float(np.mean(vertices)),
        "mean_triangles": float(np.mean(faces)),
        "min_vertices": int(np.min(vertices)),
        "max_vertices": int(np.max(vertices)),
        "edge_length_m": edge_length_m,
        "meshes": total,
        "invalid": invalid,
        "per_template": per,
        "target_meshes_per_second_per_core": 50,
        "machine": {"cpu_count": os.cpu_count(), "processor": platform.processor() or platform.machine(),
                    "python": platform.python_version()},
    }  # fmt: skip


class _HostProbe:
    """The host's speed now: the time per iteration (ns) of a fixed serial Taichi loop, a cache-resident
    gather-scatter sweep like the solver's constraint sweep (about 25 ms). On a shared machine a simulation's
    speed moves with the neighbours' load (on the project's VM the probe ran at 3.5-6.3 ns within two hours, and
    4K half folds at 709-1,144 substeps/s), so a probe well above the machine's usual figure says a run was timed
    on a busy host. It samples only its own moment: a busy second during a run can pass unseen. Taichi must be
    started first."""

    def __init__(self, entries: int = 1 << 16, passes: int = 32):
        import taichi as ti

        self.iterations = entries * passes
        points = ti.Vector.field(3, ti.f32, 4096)
        index = ti.field(ti.i32, entries)
        index.from_numpy(np.random.default_rng(0).integers(0, 4096, entries).astype(np.int32))

        @ti.kernel
        def sweep():
            ti.loop_config(serialize=True)
            for q in range(passes * entries):
                k = q % entries
                d = points[index[k]] - points[index[(k + 1) % entries]]
                points[index[k]] -= d * (0.5 / ti.sqrt(d.dot(d) + 1.0))

        self._sweep, self._sync = sweep, ti.sync
        self.measure_ns()  # compiles the kernel

    def measure_ns(self, repeats: int = 3) -> float:
        """The fastest of ``repeats`` sweeps, in ns per iteration."""
        seconds = timeit.repeat(lambda: (self._sweep(), self._sync()), repeat=repeats, number=1)
        return 1e9 * min(seconds) / self.iterations


def bench_sim(vertex_targets: tuple[int, ...] = (2000, 4000, 8000), self_collision: bool = True,
              repeats: int = 3) -> list[dict]:  # fmt: skip
    """Half folds of a short-sleeved t-shirt at several resolutions: substeps per second with everything a step
    does (self-collision searches, grippers, reading the state back), and the real-time factor of the fold.

    Each fold is run ``repeats`` times (the same trajectory: a perfect start, seed 0); the figures are the fastest
    run's, as ``timeit`` reports, because on a shared machine the slower runs measure the neighbours' load (the
    runs' rates are listed too). Substeps are those the solver ran: steps the garment slept through (see
    ``ClothEnv.asleep``) count towards the real-time factor only. ``host_probe_ns_runs`` is the host's speed just
    before each run (see :class:`_HostProbe`): one well above the machine's usual figure marks a busy host."""
    from stages.simulation.env import ClothEnv, ResetOptions, SimConfig
    from stages.simulation.scripted import half_fold

    config = SimConfig(self_collision=self_collision)
    env = ClothEnv(config)
    probe = _HostProbe()
    template = load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml")
    reference = len(synthesize_mesh(template, 0).vertices)
    results = []
    for target in vertex_targets:
        edge = MeshConfig.edge_length_m * float(np.sqrt(reference / target))
        mesh = synthesize_mesh(template, 0, MeshConfig(edge_length_m=edge))
        env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=1))  # compiles kernels on first use
        walls, probes = [], []
        for _ in range(repeats):
            probes.append(probe.measure_ns())
            env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=0))
            steps_before, start = env.simulated_steps, time.perf_counter()
            frames = half_fold(env)
            walls.append(time.perf_counter() - start)
        wall = min(walls)
        simulated = env.simulated_steps - steps_before  # the runs follow one trajectory: the last run's count
        substeps = simulated * config.substeps  # the steps the garment slept through are not counted
        results.append({
            "vertices": len(mesh.vertices),
            "self_collision": self_collision,
            "substeps_per_second": substeps / wall,
            "substeps_per_second_runs": [substeps / w for w in walls],
            "ms_per_substep": 1e3 * wall / substeps,
            "substep_dt_s": config.control_dt_s / config.substeps,
            "collision_searches_per_step": config.collision_detections if self_collision else 0,
            "steps": len(frames),
            "steps_asleep": len(frames) - simulated,
            "action": "half fold (grasp both waist corners, carry to the shoulders, release, settle)",
            "simulated_s": frames[-1].time_s,
            "wall_s": wall,
            "real_time_factor": frames[-1].time_s / wall,
            "target_substeps_per_second_at_4k": 1000,
            "host_probe_ns_runs": probes,
            "machine": {"cpu_count": os.cpu_count(), "backend": config.backend},
        })  # fmt: skip
    return results


def _machine() -> dict:
    return {"cpu_count": os.cpu_count(), "processor": platform.processor() or platform.machine()}


def _render_scene(width: int, height: int, cull_inside: bool, target_vertices: int = 4000):
    """The render benchmark's scene: a textured ~4K-vertex hoodie, two grippers, 8 jittered vertex sets."""
    from stages.rendering import GripperPose, Renderer, Scene, head_camera
    from stages.texturing.describe import GrammarDescriber
    from stages.texturing.paint import ProceduralPainter

    template = load_template(DEFAULT_TEMPLATES_DIR / "hoodie.yaml")
    reference = len(synthesize_mesh(template, 0).vertices)
    config = MeshConfig(edge_length_m=MeshConfig.edge_length_m * np.sqrt(reference / target_vertices))
    mesh = synthesize_mesh(template, 0, config)
    renderer = Renderer(head_camera(width, height), Scene(cull_inside=cull_inside))
    renderer.set_garment(mesh, ProceduralPainter().paint(GrammarDescriber().describe("hoodie", 0), 0, 512))
    rng = np.random.default_rng(0)
    poses = [mesh.vertices + rng.normal(0, 0.002, mesh.vertices.shape) for _ in range(8)]
    grippers = [GripperPose((0.3, 0.1, 0.12)), GripperPose((-0.3, 0.1, 0.12), closed=True)]
    return renderer, mesh, poses, grippers


def _render_frames(renderer, poses, grippers, frames: int, **outputs) -> float:
    """Seconds for ``frames`` frames (vertices change every frame, like a simulation's), after one warm-up."""
    renderer.render(poses[0], grippers, **outputs)
    start = time.perf_counter()
    for i in range(frames):
        renderer.render(poses[i % len(poses)], grippers, **outputs)
    return time.perf_counter() - start


def _render_worker(width: int, height: int, frames: int, barrier, seconds) -> None:
    """One of the parallel renderers: set up, wait for the others, render, report the seconds taken."""
    from stages.rendering import rasterize_in_calling_thread

    rasterize_in_calling_thread()
    renderer, _, poses, grippers = _render_scene(width, height, cull_inside=False)
    renderer.render(poses[0], grippers)
    barrier.wait()
    seconds.put(_render_frames(renderer, poses, grippers, frames))


def bench_render(frames: int = 300, workers: int | None = None) -> dict:
    """Frames per second for a textured ~4K-vertex hoodie with table and two grippers, RGB + depth + mask read
    back every frame, at 480x360 and 224x224.

    ``fps_WxH`` is the machine's throughput as data generation uses it: ``workers`` processes (default: one per
    core), each with its own renderer rasterizing in its own thread, all rendering at once. ``_one_renderer``
    is a single renderer in one process with llvmpipe's own raster threads (a closed-loop policy's view).
    """
    import multiprocessing

    workers = workers or os.cpu_count() or 1
    result: dict = {"benchmark": "render", "frames": frames, "workers": workers}
    spawn = multiprocessing.get_context("spawn")
    for width, height in ((480, 360), (224, 224)):
        barrier, seconds = spawn.Barrier(workers), spawn.Queue()
        procs = [spawn.Process(target=_render_worker, args=(width, height, frames, barrier, seconds))
                 for _ in range(workers)]  # fmt: skip
        for proc in procs:
            proc.start()
        slowest = max(seconds.get(timeout=600) for _ in procs)
        for proc in procs:
            proc.join()
        result[f"fps_{width}x{height}"] = workers * frames / slowest
        for cull in (False, True):
            renderer, mesh, poses, grippers = _render_scene(width, height, cull)
            with renderer:
                name = f"fps_{width}x{height}_one_renderer{'_culled' if cull else ''}"
                result[name] = frames / _render_frames(renderer, poses, grippers, frames)
                if not cull:
                    rgb_only = _render_frames(renderer, poses, grippers, frames, depth=False, mask=False)
                    result[f"{name}_rgb_only"] = frames / rgb_only
        result |= {"vertices": len(mesh.vertices), "triangles": len(mesh.faces)}
    result |= {
        "note": "fps_WxH: `workers` processes rendering at once, one renderer each (llvmpipe rasterizing in the "
        "calling thread); _one_renderer: one process and renderer; the default Scene (faces within 10 cm of an "
        "opening two-sided), RGB + depth + mask read back unless _rgb_only; _culled: Scene(cull_inside=True)",
        "target_fps_480x360": 300, "target_fps_224x224": 500, "machine": _machine(),
        "gl_renderer": _gl_renderer(),
    }  # fmt: skip
    return result


def _gl_renderer() -> str:
    import moderngl

    ctx = moderngl.create_context(standalone=True, backend="egl")
    try:
        return ctx.info["GL_RENDERER"]
    finally:
        ctx.release()


def bench_garments(per_template: int = 6, candidates: int = 3) -> dict:
    """Textured garments per second on the offline providers, K candidates each, everything included: describe,
    paint, render, judge, choose, write the candidate and garment artifacts (meshes are made beforehand)."""
    from stages.garments.generate import MeshSetRequest, generate_meshes
    from stages.texturing.combine import Providers, TexturingConfig
    from stages.texturing.generate import TexturingRequest, make_garments, make_texture_candidates
    from storage import ArtifactStore

    with tempfile.TemporaryDirectory() as tmp:
        store = ArtifactStore(tmp)
        sets = [
            generate_meshes(store, MeshSetRequest(path, count=per_template, previews=False)).mesh_rows
            for path in sorted(DEFAULT_TEMPLATES_DIR.glob("*.yaml"))
        ]
        config = TexturingConfig(candidates=candidates)
        start = time.perf_counter()
        made = 0
        for rows in sets:
            cands = make_texture_candidates(store, TexturingRequest(rows, config), Providers())
            made += len(make_garments(store, cands.rows, rows).rows)
        elapsed = time.perf_counter() - start
    return {
        "benchmark": "garments", "garments_per_second": made / elapsed, "seconds_per_garment": elapsed / made,
        "garments": made, "candidates": candidates, "atlas_px": config.atlas_px,
        "providers": Providers().names(), "target_garments_per_second": 2, "machine": _machine(),
    }  # fmt: skip


def bench_demos(episodes: int = 4, workers: int = 2, width_px: int = 224, height_px: int = 224) -> dict:
    """Rendered demonstrations on this machine: ``episodes`` perfect-mode t-shirt episodes over two garments with
    ``workers`` spawned processes, everything included (simulation, mesh_gt, IK, rendering, encoding, writing)."""
    from stages.datasets import validate_dataset
    from stages.folding.demos import DemoConfig, DemoRequest, generate_demonstrations
    from storage import ArtifactStore

    from .cli import textured_garments

    with tempfile.TemporaryDirectory() as tmp:
        store = ArtifactStore(Path(tmp) / "store")
        garments = textured_garments(store, DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml", 2, 0, progress=False)
        request = DemoRequest(garments, episodes, DemoConfig(width_px=width_px, height_px=height_px), 0, workers)
        summary = generate_demonstrations(Path(tmp) / "dataset", request, store)
        valid = not validate_dataset(Path(tmp) / "dataset")
    per_demo = summary.seconds / max(summary.kept, 1)  # a demonstration is a kept (successful, rendered) episode
    return {
        "benchmark": "demos", "demos_per_day": 86400 / per_demo, "seconds_per_demo": per_demo,
        "attempts_per_day": 86400 * summary.attempted / summary.seconds,
        "attempted": summary.attempted, "kept": summary.kept, "mean_length": float(np.mean(summary.lengths or [0])),
        "workers": workers, "image": f"{width_px}x{height_px}", "dataset_valid": valid,
        "note": "includes worker start-up (Taichi compile) and each garment's mesh_gt reference fold",
        "target_demos_per_day": 2000, "machine": _machine(),
    }  # fmt: skip


def bench_ik() -> dict:
    from stages.robot import bench_ik as run

    return {"benchmark": "ik", **run(), "machine": _machine()}


def bench_writer() -> dict:
    from stages.datasets import bench_writer as run

    return {"benchmark": "writer", **run(), "machine": _machine()}
