"""Benchmarks (``foldnet bench ...``): performance figures as JSON, never as timed tests."""

from __future__ import annotations

import os
import platform
import tempfile
import time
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


def bench_sim(vertex_targets: tuple[int, ...] = (2000, 4000, 8000), self_collision: bool = True) -> list[dict]:
    """Half folds of a short-sleeved t-shirt at several resolutions: substeps per second with everything a step
    does (self-collision searches, grippers, reading the state back), and the real-time factor of the fold."""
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
        env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=0))
        start = time.perf_counter()
        frames = half_fold(env)
        wall = time.perf_counter() - start
        substeps = len(frames) * config.substeps
        results.append({
            "vertices": len(mesh.vertices),
            "self_collision": self_collision,
            "substeps_per_second": substeps / wall,
            "ms_per_substep": 1e3 * wall / substeps,
            "substep_dt_s": config.control_dt_s / config.substeps,
            "collision_searches_per_step": config.collision_detections if self_collision else 0,
            "action": "half fold (grasp both waist corners, carry to the shoulders, release, settle)",
            "simulated_s": frames[-1].time_s,
            "wall_s": wall,
            "real_time_factor": frames[-1].time_s / wall,
            "target_substeps_per_second_at_4k": 1000,
            "machine": {"cpu_count": os.cpu_count(), "backend": config.backend},
        })  # fmt: skip
    return results
