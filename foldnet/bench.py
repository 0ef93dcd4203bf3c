"""Benchmarks (``foldnet bench ...``): performance figures as JSON, never as timed tests."""

from __future__ import annotations

import functools
import os
import platform
import tempfile
import time
import timeit
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.io import write_garment
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.garments.validity import check_mesh

if TYPE_CHECKING:
    from stages.robot import RobotConfig


def _probed(bench: Callable[..., dict]) -> Callable[..., dict]:
    """``bench`` with ``host_probe_ns``: the host's speed just before and just after its runs (see
    :func:`host_probe_ns`), so its figures can be read against how busy the host was."""

    @functools.wraps(bench)
    def run(*args, **kwargs) -> dict:
        before = host_probe_ns()
        return bench(*args, **kwargs) | {"host_probe_ns": [before, host_probe_ns()]}

    return run


MESHES_PER_TEMPLATE = 40  # bench meshes: garments of each template


@_probed
def bench_meshes(per_template: int = MESHES_PER_TEMPLATE, edge_length_m: float = MeshConfig.edge_length_m) -> dict:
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


@functools.cache
def _host_probe() -> _HostProbe:
    from stages.simulation.backend import init_taichi

    init_taichi()  # the CPU backend, as the simulator starts it (a no-op once it has)
    return _HostProbe()


def host_probe_ns() -> float:
    """The host's speed now, ns per iteration of :class:`_HostProbe`'s sweep (one probe per process, compiled on
    first use): every benchmark records it around its runs."""
    return _host_probe().measure_ns()


def bench_sim(vertex_targets: tuple[int, ...] = (2000, 4000, 8000), self_collision: bool = True,
              repeats: int = 3) -> list[dict]:  # fmt: skip
    """Half folds of a short-sleeved t-shirt at several resolutions: substeps per second with everything a step
    does (self-collision searches, grippers, reading the state back), and the real-time factor of the fold.

    Each fold is run ``repeats`` times (the same trajectory: a perfect start, seed 0); the figures are the fastest
    run's, as ``timeit`` reports, because on a shared machine the slower runs measure the neighbours' load (the
    runs' rates are listed too). Substeps are those the solver ran: steps the garment slept through (see
    ``ClothEnv.asleep``) count towards the real-time factor only. ``host_probe_ns_runs`` is the host's speed just
    before each run (see :func:`host_probe_ns`): one well above the machine's usual figure marks a busy host."""
    from stages.simulation.env import ClothEnv, ResetOptions, SimConfig
    from stages.simulation.scripted import half_fold

    config = SimConfig(self_collision=self_collision)
    env = ClothEnv(config)
    template = load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml")
    reference = len(synthesize_mesh(template, 0).vertices)
    results = []
    for target in vertex_targets:
        edge = MeshConfig.edge_length_m * float(np.sqrt(reference / target))
        mesh = synthesize_mesh(template, 0, MeshConfig(edge_length_m=edge))
        env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=1))  # compiles kernels on first use
        walls, probes = [], []
        for _ in range(repeats):
            probes.append(host_probe_ns())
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


@_probed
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


@_probed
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


@_probed
def bench_demos(episodes: int = 4, workers: int = 2) -> dict:
    """Rendered demonstrations on this machine: ``episodes`` perfect-mode t-shirt episodes over two garments with
    ``workers`` spawned processes, everything included (simulation, mesh_gt, IK, rendering, encoding, writing);
    images of the dataset's default size."""
    from stages.datasets import validate_dataset
    from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
    from stages.garments.generate import MeshSetRequest
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore

    config = DemoConfig()
    with tempfile.TemporaryDirectory() as tmp:
        store = ArtifactStore(Path(tmp) / "store")
        made = textured_garments(store, MeshSetRequest(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml", count=2))
        request = DemoRequest(garment_folders(store, made.garments.rows), episodes, config, 0, workers)
        summary = generate_demonstrations(Path(tmp) / "dataset", request, store)
        valid = not validate_dataset(Path(tmp) / "dataset")
    per_demo = summary.seconds / max(summary.kept, 1)  # a demonstration is a kept (successful, rendered) episode
    return {
        "benchmark": "demos", "demos_per_day": 86400 / per_demo, "seconds_per_demo": per_demo,
        "attempts_per_day": 86400 * summary.attempted / summary.seconds,
        "attempted": summary.attempted, "kept": summary.kept, "mean_length": float(np.mean(summary.lengths or [0])),
        "workers": workers, "image": f"{config.width_px}x{config.height_px}", "dataset_valid": valid,
        "note": "includes worker start-up (Taichi compile) and each garment's mesh_gt reference fold",
        "target_demos_per_day": 2000, "machine": _machine(),
    }  # fmt: skip


@_probed
def bench_paint(repeats: int = 5, atlas_px: int | None = None) -> dict:
    """Milliseconds per atlas of the procedural painter for each pattern, with its costliest options (three
    colours, denim weave, a text print): the median of ``repeats`` seeds after a warm-up. ``atlas_px``: the
    texturing stage's atlas unless given."""
    from stages.texturing.combine import TexturingConfig
    from stages.texturing.lexicon import PATTERNS
    from stages.texturing.paint import ProceduralPainter
    from stages.texturing.types import TextureDescription

    px = atlas_px or TexturingConfig.atlas_px
    painter, per_pattern = ProceduralPainter(), {}
    for pattern in PATTERNS:
        description = TextureDescription(
            category="tshirt", prompt=f"{pattern} denim with a text print", pattern=pattern,
            palette=("#1f2a44", "#f0ede6", "#a8282c"), scale_m=0.04, motif="text", material="denim",
        )  # fmt: skip
        painter.paint(description, 0, px)  # warm-up: fonts, caches
        paint = functools.partial(painter.paint, description, size_px=px)
        seconds = [timeit.timeit(functools.partial(paint, seed=seed), number=1) for seed in range(repeats)]
        per_pattern[pattern] = 1e3 * float(np.median(seconds))
    return {
        "benchmark": "paint", "ms_per_atlas_median": float(np.median(list(per_pattern.values()))),
        "ms_per_atlas_max": max(per_pattern.values()), "ms_per_atlas": per_pattern, "atlas_px": px,
        "repeats": repeats, "painter": painter.name, "machine": _machine(),
    }  # fmt: skip


@_probed
def bench_ik(robot: RobotConfig | None = None, grid_step_m: float = 0.1, repeats: int = 3) -> dict:
    """IK speed and reach of a robot configuration (``None``: the default one): warm-started bimanual solves
    along ``scripted_trajectory`` (each step starts from the previous solution), cold solves of the same
    targets, and ``reachability``."""
    from stages.robot import BimanualIK, reachability, scripted_trajectory

    ik = BimanualIK(robot)
    path = scripted_trajectory()
    warm_s, cold_s, warm_it, cold_it, ok = [], [], [], [], 0
    for _ in range(repeats):
        prev = ik.solve(*path[0])
        for left, right in path[1:]:
            t0 = time.perf_counter()
            prev = ik.solve(left, right, q_init=prev)
            warm_s.append(time.perf_counter() - t0)
            warm_it.append(sum(prev.iterations.values()))
            ok += prev.ok
    for left, right in path:
        t0 = time.perf_counter()
        res = ik.solve(left, right)
        cold_s.append(time.perf_counter() - t0)
        cold_it.append(sum(res.iterations.values()))
    reach = reachability(ik, grid_step_m)
    return {
        "benchmark": "ik",
        "trajectory_steps": len(path),
        "warm_ms_per_bimanual_solve": 1e3 * float(np.mean(warm_s)),
        "warm_ms_median": 1e3 * float(np.median(warm_s)),
        "warm_ms_p95": 1e3 * float(np.percentile(warm_s, 95)),
        "warm_iterations_per_solve": float(np.mean(warm_it)),
        "warm_success_rate": ok / len(warm_s),
        "cold_ms_per_bimanual_solve": 1e3 * float(np.mean(cold_s)),
        "cold_iterations_per_solve": float(np.mean(cold_it)),
        "grid_success_rate": reach["required"],
        "reachability": {k: v for k, v in reach.items() if k != "unreached"},
        "unreached_points": len(reach["unreached"]),
        "machine": _machine(),
    }


@_probed
def bench_writer(steps: int = 120, sizes: Iterable[tuple[int, int]] = ((224, 224), (480, 360)),
                 video_codec: str = "h264") -> dict:  # fmt: skip
    """Seconds to write one ``steps``-step episode (state, action, one camera) per video size (width x height),
    and the encoder's frames per second on the same frames; synthetic smooth frames, fsync on."""
    from stages.datasets import LeRobotWriter, encode_video
    from stages.datasets.lerobot import synthetic_frames
    from stages.datasets.video import ENCODERS

    result: dict = {"benchmark": "writer", "steps": steps, "video_codec": video_codec,
                    "encoder": ENCODERS[video_codec]}  # fmt: skip
    rng = np.random.default_rng(0)
    columns = {k: rng.normal(size=(steps, 8)).astype(np.float32) for k in ("observation.state", "action")}
    for width, height in sizes:
        frames = synthetic_frames(steps, height, width)
        features = {k: {"dtype": "float32", "shape": [8]} for k in columns}
        features["observation.images.head"] = {"dtype": "video", "shape": [height, width, 3]}
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            encode_video(frames, Path(tmp) / "bench.mp4", 10, video_codec)
            encode_s = time.perf_counter() - start
            with LeRobotWriter(Path(tmp) / "ds", 10, features, "bench", video_codec) as writer:
                start = time.perf_counter()
                writer.add_episode(columns, {"observation.images.head": frames}, "bench")
                write_s = time.perf_counter() - start
        size = f"{width}x{height}"
        result |= {f"write_s_{size}": write_s, f"encode_s_{size}": encode_s, f"encode_fps_{size}": steps / encode_s}
    result["machine"] = _machine()
    return result


def _policy_stats(environment_dim: int):
    from stages.learning.normalize import RangeStats
    from stages.learning.policy import PolicyStats
    from stages.simulation.action import ACTION_DIM

    unit = RangeStats(np.full(ACTION_DIM, -0.5, np.float32), np.full(ACTION_DIM, 0.5, np.float32))
    env = RangeStats(np.full(environment_dim, -0.5, np.float32), np.full(environment_dim, 0.5, np.float32))
    return PolicyStats(unit, unit, env if environment_dim else None)


def _untrained_vest_policy(tmp: Path, trained_on: bool) -> tuple[Path, list[tuple[str, str]]]:
    """An untrained ``cpu`` keypoints policy for vests and two textured vests, in a store under ``tmp``; with
    ``trained_on``, the policy's config names the vests as its training garments (what a DAgger round needs)."""
    from stages.folding.demos import garment_folders
    from stages.garments.generate import MeshSetRequest
    from stages.learning.checkpoint import save_checkpoint
    from stages.learning.config import PRESETS
    from stages.learning.data import DatasetRef
    from stages.learning.policy import DiffusionPolicy
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore

    store = ArtifactStore(tmp / "store")
    made = textured_garments(store, MeshSetRequest(DEFAULT_TEMPLATES_DIR / "vest.yaml", count=2, seed=1))
    garments = garment_folders(store, made.garments.rows)
    vest = DiffusionPolicy(PRESETS["cpu"].policy, _policy_stats(30))
    weights = {name: p.detach().clone() for name, p in vest.named_parameters()}  # the EMA of an untrained net
    datasets = [DatasetRef("none", "none", 0, 0, tuple(g for g, _ in garments))] if trained_on else []
    save_checkpoint(tmp / "policy", vest, weights, PRESETS["cpu"].train, 0, datasets, {})
    return tmp / "policy", garments


def _ms_per_chunk(policy, obs: dict, repeats: int) -> float:
    import torch

    with torch.inference_mode():
        policy.sample_chunk(obs)  # warm-up
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            policy.sample_chunk(obs)
            times.append(time.perf_counter() - start)
    return 1000 * float(np.median(times))


@_probed
def bench_policy(rollouts: int = 4, workers: int = 2) -> dict:
    """Policy inference and closed-loop evaluation speed. ``ms_per_chunk_*``: one action chunk (DDIM with the
    preset's steps, batch 1; one thread with the denoiser on ONNX Runtime as in the rollout workers, ``_torch``
    the same in PyTorch, ``_all_threads`` PyTorch on every thread) of the ``cpu`` preset's network in both
    observation modes: keypoints (a t-shirt's 42 keypoint numbers) and image (ResNet-18 on 2 frames at 224x224);
    ``_image_paper``: the ``paper`` preset's image policy, whose 306M-parameter U-Net reads about 1.2 GB of weights
    per denoising pass, bound by memory bandwidth on a CPU (a GPU model). ``rollouts_per_hour``:
    ``rollouts`` vest rollouts of an untrained ``cpu`` policy on ``workers`` processes; an untrained policy never
    stalls, so each runs to the 300-step cut-off: the worst case, start-up included."""
    import torch

    from stages.learning.config import PRESETS
    from stages.learning.evaluate import EvaluationRequest, evaluate_policy
    from stages.learning.onnx import on_onnx_runtime
    from stages.learning.policy import DiffusionPolicy
    from stages.simulation.action import ACTION_DIM

    keypoints = DiffusionPolicy(PRESETS["cpu"].policy, _policy_stats(42)).eval()
    image = DiffusionPolicy(PRESETS["cpu"].policy.model_copy(update={"observation": "image"}), _policy_stats(0)).eval()
    paper = DiffusionPolicy(PRESETS["paper"].policy, _policy_stats(0)).eval()
    kp_obs = {"state": torch.zeros(1, 2, ACTION_DIM), "environment_state": torch.zeros(1, 2, 42)}
    img_obs = {"state": torch.zeros(1, 2, ACTION_DIM), "image": torch.zeros(1, 2, 3, 224, 224, dtype=torch.uint8)}
    threads = torch.get_num_threads()
    out = {"benchmark": "policy", "ddim_steps": PRESETS["cpu"].policy.inference_steps, "threads": threads}
    out["ms_per_chunk_keypoints_all_threads"] = _ms_per_chunk(keypoints, kp_obs, 20)
    out["ms_per_chunk_image_all_threads"] = _ms_per_chunk(image, img_obs, 10)
    out["ms_per_chunk_image_paper_all_threads"] = _ms_per_chunk(paper, img_obs, 3)
    torch.set_num_threads(1)
    try:  # the rollout workers' way: one thread, the denoiser on ONNX Runtime; and plain PyTorch
        out["ms_per_chunk_keypoints_torch"] = _ms_per_chunk(keypoints, kp_obs, 20)
        out["ms_per_chunk_image_torch"] = _ms_per_chunk(image, img_obs, 10)
        out["ms_per_chunk_image_paper_torch"] = _ms_per_chunk(paper, img_obs, 3)
        out["ms_per_chunk_keypoints"] = _ms_per_chunk(on_onnx_runtime(keypoints), kp_obs, 20)
        out["ms_per_chunk_image"] = _ms_per_chunk(on_onnx_runtime(image), img_obs, 10)
        out["ms_per_chunk_image_paper"] = _ms_per_chunk(on_onnx_runtime(paper), img_obs, 3)
        keypoints.denoiser = image.denoiser = paper.denoiser = None
    finally:
        torch.set_num_threads(threads)
    if torch.cuda.is_available():
        on_gpu = {k: v.cuda() for k, v in kp_obs.items()}
        out["ms_per_chunk_keypoints_cuda"] = _ms_per_chunk(keypoints.cuda(), on_gpu, 20)
        on_gpu = {k: v.cuda() for k, v in img_obs.items()}
        out["ms_per_chunk_image_cuda"] = _ms_per_chunk(image.cuda(), on_gpu, 10)
        out["ms_per_chunk_image_paper_cuda"] = _ms_per_chunk(paper.cuda(), on_gpu, 10)
    with tempfile.TemporaryDirectory() as tmp:
        policy_dir, garments = _untrained_vest_policy(Path(tmp), trained_on=False)
        request = EvaluationRequest(policy_dir, garments, rollouts, workers=workers)
        summary = evaluate_policy(request, Path(tmp) / "evaluation")
    out |= {
        "rollouts_per_hour": summary.rollouts_per_hour, "rollouts": rollouts, "workers": workers,
        "mean_rollout_steps": float(np.mean([r["steps"] for r in summary.rows])),
        "target_ms_per_chunk_keypoints": 20, "target_ms_per_chunk_image": 150, "target_rollouts_per_hour": 300,
        "machine": _machine(),
    }  # fmt: skip
    return out


@_probed
def bench_dagger(rollouts: int = 4, workers: int = 2) -> dict:
    """KG-DAgger rollouts on this machine: ``rollouts`` vest rollouts of an untrained ``cpu`` policy with the
    monitor and the expert's recoveries on ``workers`` processes (start-up, mesh_gt and, for kept episodes,
    rendering and encoding included), beside ``rollouts`` scripted perfect demonstrations of the same garments.
    An untrained policy never stalls and rarely folds: each rollout runs to the cut-off, the worst case."""
    from stages.folding.demos import DemoRequest, generate_demonstrations
    from stages.learning.dagger import DaggerRoundRequest, run_dagger_round

    with tempfile.TemporaryDirectory() as tmp:
        policy_dir, garments = _untrained_vest_policy(Path(tmp), trained_on=True)
        dagger = run_dagger_round(Path(tmp) / "round", DaggerRoundRequest(policy_dir, garments, rollouts,
                                                                          workers=workers))  # fmt: skip
        demos = generate_demonstrations(Path(tmp) / "demos", DemoRequest(garments, rollouts, workers=workers))
    return {
        "benchmark": "dagger", "dagger_rollouts_per_hour": 3600 * dagger.attempted / dagger.seconds,
        "scripted_demos_per_hour": 3600 * demos.attempted / demos.seconds, "rollouts": rollouts, "workers": workers,
        "dagger_kept": dagger.kept, "failed_grasps_recovered": dagger.failures_recovered,
        "mean_dagger_steps": float(np.mean([o["length"] for o in dagger.outcomes])), "machine": _machine(),
    }  # fmt: skip


@_probed
def bench_train(steps: int = 5) -> dict:
    """Training throughput per preset on a synthetic dataset of the real layout (t-shirt-sized keypoints;
    224x224 video for the image preset): ``samples_per_second`` of whole optimizer steps (the preset's batch;
    at most 8 for the image preset, whose batch of 64 takes minutes a step on a CPU) and of the loader alone."""
    import torch

    from stages.learning.config import PRESETS
    from stages.learning.data import WindowSampler, load_demonstrations
    from stages.learning.policy import DiffusionPolicy
    from stages.learning.synthetic import write_synthetic_dataset
    from stages.learning.train import fit_stats, pick_device

    device = pick_device("auto")
    out = {"benchmark": "train", "device": str(device), "threads": torch.get_num_threads(), "presets": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for name, preset in PRESETS.items():
            image = preset.policy.observation == "image"
            root = write_synthetic_dataset(Path(tmp) / name, episodes=4, length=60, keypoints=14,
                                           image_size_px=(224, 224) if image else None)  # fmt: skip
            data = load_demonstrations([root], preset.policy.observation, tuple(preset.policy.image_size_px))
            sampler = WindowSampler(data, preset.policy)
            policy = DiffusionPolicy(preset.policy, fit_stats(data)).to(device)
            optimizer = torch.optim.AdamW(policy.parameters(), lr=preset.train.learning_rate)
            batch_size = min(preset.train.batch_size, 8) if image and device.type == "cpu" else preset.train.batch_size
            rng = np.random.default_rng(0)
            loader_s, step_s = 0.0, []
            for i in range(steps + 1):  # the first step warms up
                t0 = time.perf_counter()
                batch = sampler.batch(rng.integers(0, len(sampler), batch_size), device)
                t1 = time.perf_counter()
                loss = policy.loss(batch)
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                if device.type == "cuda":
                    torch.cuda.synchronize()
                if i:
                    loader_s += t1 - t0
                    step_s.append(time.perf_counter() - t0)
            out["presets"][name] = {
                "samples_per_second": batch_size * steps / sum(step_s),
                "loader_samples_per_second": batch_size * steps / loader_s,
                "batch_size": batch_size, "seconds_per_step": float(np.median(step_s)),
                "parameters_m": sum(p.numel() for p in policy.parameters()) / 1e6,
                "preset_steps": preset.train.steps,
                "preset_hours_at_this_rate": preset.train.steps * preset.train.batch_size * sum(step_s)
                / (batch_size * steps) / 3600,
            }  # fmt: skip
    out["machine"] = _machine()
    return out


def bench_keypoints(images: int = 96, workers: int = 2, steps: int = 3, repeats: int = 5) -> dict:
    """The keypoint experiment's costs. ``images_per_second``: a COCO dataset of 480x720 images from two textured
    t-shirts with ``workers`` spawned processes, everything included (worker start-up, the simulated drop, drags,
    flip and folds, renders, labels, JPEG/PNG files, annotations.json). ``ms_per_image``: detector inference (the
    input prepared from the image, the network, the peaks) per preset at its input size, 256x256 for ``paper``.
    ``samples_per_second``: whole training steps (augmentation and loader included) per preset, at most 4
    samples a step for ``paper`` on a CPU. Probed by hand, not by ``_probed``: torch must be imported before the
    probe starts Taichi (importing it afterwards hung here)."""
    import torch

    before = host_probe_ns()
    from stages.folding.demos import garment_folders
    from stages.garments.generate import MeshSetRequest
    from stages.keypoints.coco import ANNOTATIONS, read_coco
    from stages.keypoints.config import PRESETS
    from stages.keypoints.data import KeypointFolders
    from stages.keypoints.dataset import DatasetRequest, make_keypoint_dataset
    from stages.keypoints.evaluate import predict
    from stages.keypoints.model import HeatmapUNet
    from stages.keypoints.train import heatmap_loss, pick_device
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore

    device = pick_device("auto")
    out = {"benchmark": "keypoints", "device": str(device), "threads": torch.get_num_threads(), "presets": {}}
    with tempfile.TemporaryDirectory() as tmp:
        store = ArtifactStore(Path(tmp) / "store")
        made = textured_garments(store, MeshSetRequest(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml", count=2))
        folders = garment_folders(store, made.garments.rows)
        data = Path(tmp) / "data"
        summary = make_keypoint_dataset(data, DatasetRequest(folders, images, workers=workers))
        out |= {"images_per_second": summary.images_per_second, "images": summary.images, "workers": workers,
                "image": "720x480", "sim_seconds_per_image": summary.sim_seconds / summary.images,
                "render_seconds_per_image": summary.render_seconds / summary.images,
                "target_images_per_second": 5}  # fmt: skip
        labels = read_coco(data / ANNOTATIONS)
        for name, preset in PRESETS.items():
            model = HeatmapUNet(preset.detector, len(labels[0].names)).to(device)
            model.eval()
            times = []
            for label in labels[: repeats + 1]:  # the first warms up
                t0 = time.perf_counter()
                predict(model, label, data, str(device))
                times.append(time.perf_counter() - t0)
            batch = min(preset.train.batch_size, 4) if name == "paper" and device.type == "cpu" else \
                preset.train.batch_size  # fmt: skip
            loader = torch.utils.data.DataLoader(KeypointFolders([data], preset.detector, preset.train.augment),
                                                 batch_size=batch, shuffle=True)  # fmt: skip
            optimizer = torch.optim.AdamW(model.parameters(), lr=preset.train.learning_rate)
            model.train()
            step_s, batches = [], iter(loader)
            for i in range(steps + 1):
                t0 = time.perf_counter()
                x, y = next(batches)
                loss = heatmap_loss(model(x.to(device)), y.to(device))
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                if i:
                    step_s.append(time.perf_counter() - t0)
            out["presets"][name] = {
                "input_px": preset.detector.input_px, "encoder": preset.detector.encoder,
                "ms_per_image": 1000 * float(np.median(times[1:])), "samples_per_second": batch * steps / sum(step_s),
                "batch_size": batch, "parameters_m": sum(p.numel() for p in model.parameters()) / 1e6,
            }  # fmt: skip
    out["detector_ms_per_image_256"] = out["presets"]["paper"]["ms_per_image"]
    return out | {"machine": _machine(), "host_probe_ns": [before, host_probe_ns()]}


BENCHMARKS: dict[str, Callable[..., dict | list[dict]]] = {
    "meshes": bench_meshes, "sim": bench_sim, "render": bench_render, "garments": bench_garments,
    "paint": bench_paint, "demos": bench_demos, "ik": bench_ik, "writer": bench_writer, "policy": bench_policy,
    "train": bench_train, "keypoints": bench_keypoints, "dagger": bench_dagger,
}  # fmt: skip
