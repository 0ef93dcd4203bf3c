"""The cloth simulator: stability over many randomized drops, stretch at rest, grasping, release, a half fold."""

import multiprocessing

import numpy as np
import pytest

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.simulation.action import ACTION_DIM, make_action, parse_action
from stages.simulation.backend import init_taichi
from stages.simulation.env import ClothEnv, ResetOptions, SimConfig
from stages.simulation.material import ClothMaterial, MaterialRanges
from stages.simulation.quality import count_edge_face_crossings, stretch_ratios, triangle_intersections
from stages.simulation.scripted import PARK, half_fold, half_fold_keypoints, move
from tests.conftest import TEMPLATE_NAMES

COARSE = MeshConfig(edge_length_m=0.045)  # ~700 vertices: the same physics, fast enough for hundreds of drops


def garment(name: str, seed: int = 0, config: MeshConfig = MeshConfig()):
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / f"{name}.yaml"), seed, config)


@pytest.fixture(scope="module")
def env() -> ClothEnv:
    return ClothEnv()


def _energy(env: ClothEnv) -> float:
    """Kinetic + gravitational energy (J) of the cloth."""
    mass = env._topology(env.garment).vertex_area_m2 * env.material.mass_per_area_kg_m2
    x, v = env.solver.positions(), env.solver.velocities()
    return float((0.5 * mass * (v**2).sum(axis=1)).sum() + (mass * 9.81 * x[:, 2]).sum())


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
def test_randomized_drops_stay_finite_and_lose_energy(env, name):
    meshes = [garment(name, s, COARSE) for s in range(4)]
    options = ResetOptions(settle_steps=8, drags=(0, 0))  # drags add work: exercised in the determinism test
    for seed in range(200):
        mesh = meshes[seed % 4]
        obs = env.reset(mesh, seed, ResetOptions(settle_steps=0, drags=(0, 0)))
        start = _energy(env) + 1e-9
        obs = env.reset(mesh, seed, options)
        x = obs.vertices
        assert np.isfinite(x).all() and np.isfinite(env.solver.velocities()).all(), f"seed {seed}"
        assert x[:, 2].min() >= 0.0 and x[:, 2].max() < 0.6, f"seed {seed}: left the table region"
        assert _energy(env) <= start + 1e-3, f"seed {seed}: energy grew"  # a drop only loses energy


def test_flat_garment_rests_near_its_rest_lengths(env):
    mesh = garment("tshirt_short")
    obs = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=30))
    ratios = stretch_ratios(obs.vertices, env._topology(mesh))
    assert np.abs(ratios - 1).mean() < 0.01 and np.percentile(ratios, 99) < 1.03
    assert obs.vertices[:, 2].max() < 0.02, "a garment lies flat: its layers are only the collision gap apart"
    assert np.abs(env.solver.velocities()).max() < 0.05
    assert count_edge_face_crossings(obs.vertices, mesh.faces, env._topology(mesh)) == 0
    assert len(triangle_intersections(obs.vertices, mesh.faces, env._topology(mesh))) == 0


def test_lifting_a_grasped_corner_lifts_the_cloth_and_release_drops_it(env):
    mesh = garment("tshirt_short", 1, COARSE)
    env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=5))
    corner = env.keypoints()["waist_left"]
    tip = corner * (1, 1, 0) + (0, 0, 0.002)
    list(move(env, tip, False, PARK, False))
    obs = env.step(make_action(tip, True, PARK, False))
    assert obs.grippers["left"].grasp_ok and env.grasp_ok("left", "waist_left")
    assert not env.grasp_ok("left", "waist_right"), "the far corner is not in this grasp"
    lifted = tip + (0, 0, 0.3)
    for obs in move(env, lifted, True, PARK, False):
        pass
    x = obs.vertices
    assert abs(obs.keypoints["waist_left"][2] - lifted[2]) < 0.03, "the grasped corner follows the gripper"
    assert x[:, 2].max() <= lifted[2] + 0.03, "the rest hangs below the gripper"
    corner_vertex = mesh.keypoint_vertices["waist_left"][0]
    near_corner = np.linalg.norm(mesh.vertices[:, :2] - mesh.vertices[corner_vertex, :2], axis=1) < 0.06
    assert x[near_corner, 2].mean() > 0.2, "the cloth around the corner is lifted with it"
    assert (x[:, 2] > 0.05).mean() > 0.1, "a good part of the garment is off the table"
    obs = env.step(make_action(lifted, False, PARK, False))
    assert len(obs.grippers["left"].grasped_vertices) == 0 and not obs.grippers["left"].grasp_ok
    assert (env.solver.grasped_mask() == 0).all(), "release leaves no vertex attached"
    for _ in range(20):
        obs = env.step(make_action(lifted, False, PARK, False))
    assert obs.vertices[:, 2].max() < 0.1, "released cloth falls back to the table"


def test_closing_on_nothing_grasps_nothing(env):
    mesh = garment("vest", 0, COARSE)
    env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=2))
    air = np.array([0.0, 0.0, 0.25])
    list(move(env, air, False, PARK, False))
    obs = env.step(make_action(air, True, PARK, False))
    assert obs.grippers["left"].closed and not obs.grippers["left"].grasp_ok
    assert len(obs.grippers["left"].grasped_vertices) == 0


@pytest.mark.parametrize("name", ["tshirt_short", "tshirt_long", "hoodie", "vest", "trousers"])
def test_half_fold_keeps_layers_apart(env, name, record_property):
    mesh = garment(name)
    env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=5))
    start = env.keypoints()
    frames = half_fold(env)
    x = frames[-1].vertices
    (grasped, _), (target, _) = half_fold_keypoints(mesh.category)
    travelled = np.linalg.norm((frames[-1].keypoints[grasped] - start[grasped])[:2])
    assert travelled > 0.8 * np.linalg.norm((start[target] - start[grasped])[:2]), "the hem is carried to the top"
    topology = env._topology(mesh)
    crossings = count_edge_face_crossings(x, mesh.faces, topology)
    # the independent measure: open3d's intersecting triangle pairs, outside the rest-pose neighbourhoods as ours
    pairs = len(triangle_intersections(x, mesh.faces, topology))
    record_property("edge_face_crossings", crossings)
    record_property("open3d_intersecting_pairs", pairs)
    both = f"{crossings} edge-face crossings, {pairs} open3d intersecting triangle pairs, {len(mesh.faces)} faces"
    print(f"{name}: {both}")
    assert max(crossings, pairs) <= 0.02 * len(mesh.faces), both  # stated tolerance: 2 % of faces
    assert 0.1 <= (pairs + 1) / (crossings + 1) <= 10, f"the two measures disagree: {both}"
    assert np.percentile(stretch_ratios(x, topology), 99) < 1.15


def test_same_seed_same_result_on_cpu(env):
    mesh = garment("trousers", 2, COARSE)
    runs = []
    for _ in range(2):
        env.reset(mesh, 7, ResetOptions(settle_steps=4, drags=(1, 1)))
        runs.append(env.step(make_action(PARK, False, PARK, False)).vertices)
    assert np.array_equal(runs[0], runs[1])
    other = env.reset(mesh, 8, ResetOptions(settle_steps=4, drags=(1, 1))).vertices
    assert not np.array_equal(runs[0], other)


def test_flip_swaps_left_and_right_keypoint_names(env):
    mesh = garment("tshirt_short", 0, COARSE)
    flat = ResetOptions(rotate=False, max_tilt_deg=0, drop_height_m=(0.0, 0.0), drags=(0, 0), settle_steps=2)
    obs = env.reset(mesh, 0, flat.model_copy(update={"flip_probability": 1.0}))
    assert obs.flipped
    assert obs.keypoints["sleeve_left_top"][0] < 0 < obs.keypoints["sleeve_right_top"][0]
    assert set(env.keypoint_vertices["sleeve_left_top"]) == set(mesh.keypoint_vertices["sleeve_right_top"])
    obs = env.reset(mesh, 0, flat.model_copy(update={"flip_probability": 0.0}))
    assert not obs.flipped and obs.keypoints["sleeve_left_top"][0] < 0


def test_action_layout_and_validation():
    action = make_action([0.1, 0.2, 0.3], True, [0.4, 0.5, 0.6], False)
    assert action.shape == (ACTION_DIM,) and action.tolist() == [0.1, 0.2, 0.3, 1.0, 0.4, 0.5, 0.6, 0.0]
    parsed = parse_action(action)
    assert parsed["left"][1] is True and parsed["right"][1] is False
    with pytest.raises(ValueError, match="8 finite numbers"):
        parse_action(np.zeros(7))
    with pytest.raises(ValueError, match="8 finite numbers"):
        parse_action(np.full(8, np.nan))


def test_material_is_validated_and_ranges_sample_inside():
    with pytest.raises(ValueError):
        ClothMaterial(mass_per_area_kg_m2=-1)
    with pytest.raises(ValueError, match="friction_dynamic"):
        ClothMaterial(friction_static=0.3, friction_dynamic=0.5)
    ranges = MaterialRanges()
    for seed in range(20):
        m = ranges.sample(np.random.default_rng(seed))
        assert ranges.mass_per_area_kg_m2[0] <= m.mass_per_area_kg_m2 <= ranges.mass_per_area_kg_m2[1]
        assert m.friction_dynamic <= m.friction_static


def test_one_backend_per_process():
    assert init_taichi("cpu") == "cpu"  # again: a no-op
    with pytest.raises(RuntimeError, match="cannot switch"):
        init_taichi("cuda")


def test_the_first_launch_says_that_kernels_compile_unless_they_are_cached(tmp_path, capsys, monkeypatch):
    """Once per process, and only while Taichi's cache lacks them: their marker is written at exit after a launch
    that succeeded (Taichi writes its cache at exit too), none after one stopped while compiling."""
    from types import SimpleNamespace

    from stages.simulation import backend

    at_exit = []
    monkeypatch.setattr(backend, "atexit", SimpleNamespace(register=lambda *call: at_exit.append(call)))
    monkeypatch.setattr(backend, "_launched", set())
    with pytest.raises(KeyboardInterrupt), backend.compiling_notice("k", tmp_path):
        raise KeyboardInterrupt  # stopped while compiling
    assert capsys.readouterr().err == backend.COMPILING_NOTICE + "\n" and not at_exit
    for _ in range(2):
        with backend.compiling_notice("k", tmp_path):
            pass
    assert capsys.readouterr().err == backend.COMPILING_NOTICE + "\n", "said once per process"
    for function, *arguments in at_exit:
        function(*arguments)
    monkeypatch.setattr(backend, "_launched", set())  # the next process: the kernels are cached
    with backend.compiling_notice("k", tmp_path):
        pass
    assert capsys.readouterr().err == ""


def _spawned_worker(queue):
    env = ClothEnv(SimConfig(substeps=5))
    obs = env.reset(garment("vest", 0, COARSE), 3, ResetOptions(settle_steps=2, drags=(0, 0)))
    queue.put(bool(np.isfinite(obs.vertices).all()))


def test_spawned_workers_each_run_their_own_simulator():
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    worker = context.Process(target=_spawned_worker, args=(queue,))
    worker.start()
    assert queue.get(timeout=120) is True
    worker.join(timeout=60)
    assert worker.exitcode == 0


def _half_fold_with_parallel_loops(queue):
    import os

    os.environ["FOLDNET_PARALLEL_LOOPS"] = "1"  # before the env imports the solver
    env = ClothEnv()
    from stages.simulation import solver

    mesh = garment("tshirt_short")  # as the half-fold test: a coarse mesh crosses more than its tolerance
    env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=5))
    x = half_fold(env)[-1].vertices
    crossings = count_edge_face_crossings(x, mesh.faces, env._topology(mesh))
    queue.put((solver._SERIAL, bool(np.isfinite(x).all()), crossings / len(mesh.faces), float(np.ptp(x[:, 1]))))


def test_the_gpu_code_path_folds_on_cpu_threads():
    """CI has no GPU: the GPU code path (a kernel per phase, every loop parallel, as on CUDA/Vulkan) runs on the
    CPU's threads here and must fold as well as the serial one. Short loops finish before a second thread wakes up,
    so this catches what breaks that path as a whole and races in the long loops (the faces' pass), not all races."""
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    worker = context.Process(target=_half_fold_with_parallel_loops, args=(queue,))
    worker.start()
    try:
        serial, finite, crossed, width_m = queue.get(timeout=180)
    finally:
        worker.join(timeout=60)
    mesh = garment("tshirt_short")
    assert not serial and finite
    assert crossed <= 0.02  # the half-fold test's tolerance
    assert width_m < 0.75 * np.ptp(mesh.vertices[:, 1]), "folded: the shirt is shorter than laid flat"


def _trousers_start_7(queue):
    from stages.folding.episode import DEMO_SIM, EpisodeConfig, run_episode
    from stages.garments.generate import garment_seed

    env = ClothEnv(DEMO_SIM)
    episode = run_episode(env, garment("trousers", garment_seed(0, 7)), 107, EpisodeConfig(mode="perfect"))
    queue.put(bool(np.isfinite(episode.final_vertices).all()))


@pytest.mark.slow
def test_a_blown_up_fold_does_not_stall_the_collision_search():
    """Trousers start 7 squeezed free vertices between grasped layers until a step blew up (the contact
    correction capped since keeps it from blowing up); its search then ran over millions of cells for minutes. With
    a face's search range capped a blown-up episode still ends in about a minute. Run in a worker so that a
    regression fails here instead of hanging the run."""
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    worker = context.Process(target=_trousers_start_7, args=(queue,))
    worker.start()
    try:
        assert queue.get(timeout=600) is True
    finally:
        worker.kill()
        worker.join()


def _padded(solver, rows: np.ndarray) -> np.ndarray:
    """Per-vertex rows padded to the solver's capacity, for writing a field directly."""
    from stages.simulation.solver import _pad  # imported once Taichi runs (the module needs its backend)

    return _pad(rows, solver.max_vertices)


def _search(env: ClothEnv) -> tuple[int, set[tuple[int, int]]]:
    """A collision search for a whole 0.05 s step with the episode's step parameters, as a step runs it: how many
    vertices were active, and the (vertex, face) candidate pairs."""
    from stages.simulation import solver as module  # imported once Taichi runs (the module needs its backend)

    solver, p, n = env.solver, env._step_params, env.solver.n_vertices
    active = solver._mark_active_kernel(
        n=n, fraction=1.0, interval_s=0.05, still_m=p.still_m, max_travel_m=module._MAX_TRAVEL_REACH * p.max_reach_m,
        max_grow_m=module._MAX_GROW_REACH * p.max_reach_m,
    )  # fmt: skip
    solver._find_candidates_kernel(n=n, n_faces=solver.n_faces, cell_m=p.cell_m, thickness_m=p.thickness_m,
                                   max_reach_m=p.max_reach_m)  # fmt: skip
    counts, faces = solver.n_candidates.to_numpy()[:n], solver.candidate.to_numpy()[:n]
    return active, {(i, int(faces[i, k])) for i in range(n) for k in range(counts[i])}


def _searched_pairs(env: ClothEnv, x: np.ndarray, v: np.ndarray | None = None) -> set[tuple[int, int]]:
    """(vertex, face) candidate pairs of a fresh collision search with the cloth at ``x``, still or moving at
    ``v`` (m/s, over a 0.05 s interval)."""
    solver = env.solver
    solver.x.from_numpy(_padded(solver, x))
    solver.n_candidates.fill(0)
    solver.assume_motion(0.0)
    solver.v.from_numpy(_padded(solver, np.zeros_like(x) if v is None else v))
    solver.x_ref.fill(np.inf)  # every vertex active: nothing is kept from an earlier search
    return _search(env)[1]


def _away_from(pairs: set[tuple[int, int]], far: int, faces: np.ndarray) -> set[tuple[int, int]]:
    """The pairs of neither vertex ``far`` nor a face it is a corner of."""
    touching = {f for f, face in enumerate(faces) if far in face}
    return {p for p in pairs if p[0] != far and p[1] not in touching}


def test_a_far_flung_vertex_coarsens_the_collision_grid_without_losing_pairs(env):
    """One vertex thrown 80 m away (a blown-up step) makes the grid's cells metres wide so that it fits its
    capacity; every pair away from that vertex is still found, and a non-finite vertex does not break the search."""
    mesh = garment("tshirt_short", 0, COARSE)
    x = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=4)).vertices
    reference = _searched_pairs(env, x)
    assert len(reference) > 0.3 * len(x), "the two layers of a flat shirt are candidates of each other"
    far = int(np.argmax(x[:, 0]))
    blown = x.copy()
    blown[far] = (80.0, -60.0, 40.0)
    assert _away_from(reference, far, mesh.faces) <= _searched_pairs(env, blown)
    blown[far] = np.nan
    assert _away_from(reference, far, mesh.faces) <= _searched_pairs(env, blown)


def test_moving_vertices_are_found_by_every_face_their_path_boxes_overlap(env):
    """Each vertex is binned once, by its path box's lowest corner, so a face must look below its own box by the
    widest vertex box: the search on the fine grid finds the same pairs as on metre-wide cells (one vertex thrown
    far away), where every face tests nearly every vertex."""
    mesh = garment("tshirt_short", 0, COARSE)
    x = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=4)).vertices
    rng = np.random.default_rng(0)
    v = np.zeros_like(x)
    moving = rng.random(len(x)) < 0.3  # a third of the cloth sweeps up to 15 mm in any direction, the rest is still
    v[moving] = rng.uniform(-0.3, 0.3, (moving.sum(), 3))
    far = int(np.argmax(x[:, 0]))
    fine = _away_from(_searched_pairs(env, x, v), far, mesh.faces)
    blown = x.copy()
    blown[far] = (80.0, -60.0, 40.0)
    coarse = _away_from(_searched_pairs(env, blown, v), far, mesh.faces)
    assert len({p for p in fine if moving[p[0]]}) > 0.1 * moving.sum(), "moving vertices have candidates"
    assert fine == coarse


def test_no_candidate_face_touches_the_vertex_s_rest_neighbourhood(env):
    """The search drops faces with a corner in the vertex's two rings; it skips the ring's scan when no corner lies
    within the ring's id range, so the ids must be sorted (the layers' vertices are numbered apart)."""
    mesh = garment("tshirt_short", 0, COARSE)
    x = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=4)).vertices
    topology = env._topology(env.garment)
    starts, ids = topology.ring_starts, topology.ring_ids
    rings = [ids[starts[i] : starts[i + 1]] for i in range(len(x))]
    assert all((np.diff(ring) > 0).all() for ring in rings)
    v = np.random.default_rng(1).uniform(-0.2, 0.2, x.shape)  # crumpling motion: faces of all kinds come near
    pairs = _searched_pairs(env, x, v)
    assert len(pairs) > len(x)
    assert not [p for p in pairs if np.isin(mesh.faces[p[1]], rings[p[0]]).any()]


def _nearest_face_points(x: np.ndarray, faces: np.ndarray, vertex: int, face_ids) -> np.ndarray:
    """The points of the faces nearest the vertex's projection (barycentric coordinates clamped to the face)."""
    points = []
    for f in face_ids:
        a, b, c = x[faces[f]]
        v0, v1, v2 = b - a, c - a, x[vertex] - a
        d00, d01, d11, d20, d21 = v0 @ v0, v0 @ v1, v1 @ v1, v2 @ v0, v2 @ v1
        v = (d11 * d20 - d01 * d21) / (d00 * d11 - d01 * d01)
        w = (d00 * d21 - d01 * d20) / (d00 * d11 - d01 * d01)
        bary = np.maximum([1 - v - w, v, w], 0.0)
        points.append(bary @ np.array([a, b, c]) / bary.sum())
    return np.array(points).reshape(-1, 3)


def test_a_still_vertex_keeps_one_candidate_per_face_point(env):
    """The layers of a flat shirt lie vertex over vertex in places: such a vertex lies over all the faces around
    the one below it, each pushing it the same way. Once the cloth is still, a search keeps one of them; every
    face point a vertex had is still covered by a kept candidate."""
    mesh = garment("tshirt_short")
    x = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=4)).vertices
    moving = _searched_pairs(env, x)  # every vertex active: nothing dropped
    active, still = _search(env)
    assert active == 0
    n, thickness = env.solver.n_vertices, env.material.thickness_m
    assert still < moving and len(still) < 0.8 * len(moving)
    for i in range(n):
        before = [f for v, f in moving if v == i]
        if not before:
            continue
        kept = _nearest_face_points(x, mesh.faces, i, [f for v, f in still if v == i])
        assert len(kept) > 0
        gaps = np.linalg.norm(kept[:, None] - kept[None], axis=2)[np.triu_indices(len(kept), 1)]
        assert (gaps >= 0.1 * thickness).all(), "two kept candidates push at the same point"
        dropped = _nearest_face_points(x, mesh.faces, i, before)
        assert np.linalg.norm(dropped[:, None] - kept[None], axis=2).min(axis=1).max() < 0.1 * thickness


def test_free_vertices_are_expected_to_travel_at_their_velocity_held_ones_with_their_gripper(env):
    """The travel a search allows for until the next one: a free vertex's velocity times the interval (the last
    step's mean motion lags it), a held vertex's share of its gripper's travel this step."""
    mesh = garment("vest", 0, COARSE)
    env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=2))
    solver, n = env.solver, env.solver.n_vertices
    held = np.full(n, -1, np.int32)
    held[:5] = 0  # the first five vertices held by the left gripper
    solver.set_grasp(held, np.zeros((n, 3)))
    velocity = np.array([0.2, -0.1, 0.05])
    solver.v.from_numpy(_padded(solver, np.tile(velocity, (n, 1))))
    gripper_travel = np.array([0.0, 0.02, 0.01])  # this step's, metres
    solver._begin_step_kernel(n=n, left_travel=gripper_travel, right_travel=np.zeros(3), dt_s=0.0025)
    solver._mark_active_kernel(n=n, fraction=0.25, interval_s=0.0125, still_m=1e-4, max_travel_m=0.015,
                               max_grow_m=0.0075)  # fmt: skip
    travel = solver.travel.to_numpy()[:n]
    np.testing.assert_allclose(travel[5:], np.tile(0.0125 * velocity, (n - 5, 1)), rtol=1e-5)
    np.testing.assert_allclose(travel[:5], np.tile(0.25 * gripper_travel, (5, 1)), rtol=1e-5)


def test_grasping_squeezed_layers_does_not_fling_the_cloth(env):
    """The jaws hold both layers of a stack pressed closer than the collision thickness: each held vertex keeps
    pushing on the held faces below it, and where a face's only free corner has a small barycentric weight that
    corner's share of the correction was 1 / its weight, metres in one step (a cuff grasped again after a failed
    grasp blew up that way). Closing and lifting at 40 spots must move no free vertex much more than the lift."""
    mesh = garment("tshirt_short")
    rng = np.random.default_rng(0)
    home, lift_m, worst_m = np.array(PARK), 0.04, []
    for _ in range(40):
        x = env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=0)).vertices.copy()
        layer = np.sign(x[:, 2] - x[:, 2].mean())
        x[:, 2] = env.material.thickness_m * (0.5 + 0.2 * layer)  # the layers 0.4 thickness apart
        env.solver.x.from_numpy(_padded(env.solver, x))
        env.solver.x_prev.from_numpy(_padded(env.solver, x))
        tip = x[rng.integers(len(x))] * (1, 1, 0) + (0, 0, 0.01)
        env.grippers["left"].position = tip.copy()
        env.step(make_action(tip, True, home, False))
        before = env.solver.positions()
        obs = env.step(make_action(tip + (0, 0, lift_m), True, home, False))
        assert len(obs.grippers["left"].grasped_vertices) > 0
        free = np.setdiff1d(np.arange(len(x)), obs.grippers["left"].grasped_vertices)
        worst_m.append(float(np.linalg.norm(obs.vertices[free] - before[free], axis=1).max()))
    assert max(worst_m) < 2 * lift_m, f"a free vertex moved {max(worst_m):.3g} m in a step that lifted {lift_m} m"


def _sliding_travel_m(env: ClothEnv, mu_cloth: float) -> tuple[float, float]:
    """A square sheet lying on another on the table, thrown along x at 0.3 m/s: how far (top, bottom) travel in
    0.1 s with cloth-on-cloth friction ``mu_cloth``."""
    from stages.simulation.solver import StepParams
    from stages.simulation.topology import build_topology

    m, t, side, spacing = env.material, env.material.thickness_m, 8, 0.015
    u, v = np.meshgrid(np.arange(side), np.arange(side), indexing="ij")
    flat = np.column_stack([u.ravel(), v.ravel(), np.zeros(side * side)]) * spacing
    cells = (u[:-1, :-1] * side + v[:-1, :-1]).ravel()
    sheet = np.vstack([np.column_stack([cells, cells + side, cells + 1]),
                       np.column_stack([cells + 1, cells + side, cells + side + 1])])  # fmt: skip
    rest = np.vstack([flat, flat + (0.03, 0.0, 0.0)])  # the top sheet's rest pose apart: no rest-pose neighbours
    x = np.vstack([flat + (0, 0, 0.5 * t), flat + (0.0, 0.0, 1.5 * t)])
    env.solver.load(build_topology(rest, np.vstack([sheet, sheet + side * side])), x, m.mass_per_area_kg_m2,
                    m.stretch_compliance_m_per_n, m.bend_compliance_m_per_n)  # fmt: skip
    thrown = np.zeros_like(x)
    thrown[side * side :, 0] = 0.3
    env.solver.v.from_numpy(_padded(env.solver, thrown))
    park, dt_s = np.array(PARK), 0.05 / 20
    params = StepParams(dt_s=dt_s, substeps=20, damping_factor=np.exp(-m.damping_per_s * dt_s), gravity_m_s2=9.81,
                        thickness_m=t, self_collision=True, mu_static=m.friction_static, mu_dynamic=m.friction_dynamic,
                        mu_cloth=mu_cloth, cell_m=2 * spacing, still_m=0.1 * t)  # fmt: skip
    for _ in range(2):
        env.solver.step(params, starts=(park, park), ends=(park, park), searches=6)
    travel = env.solver.positions()[:, 0] - x[:, 0]
    return float(travel[side * side :].mean()), float(travel[: side * side].mean())


def test_cloth_on_cloth_friction_stops_a_sliding_layer_as_coulomb_friction_would(env):
    free_top, free_bottom = _sliding_travel_m(env, 0.0)
    assert free_top > 0.025  # frictionless: only damping slows it (0.3 m/s for 0.1 s)
    for mu in (0.25, 0.5):
        top, bottom = _sliding_travel_m(env, mu)
        assert top == pytest.approx(0.3**2 / (2 * mu * 9.81), rel=0.3)  # decelerated at mu g until it stops
        assert abs(bottom) < 0.001  # the table's friction holds the bottom sheet
    assert abs(free_bottom) < 0.001


def test_the_sim_benchmark_reports_the_fastest_of_its_identical_runs():
    from foldnet.bench import bench_sim

    (result,) = bench_sim((400,), repeats=2)
    runs = result["substeps_per_second_runs"]
    assert len(runs) == 2 and all(rate > 0 for rate in runs)
    assert result["substeps_per_second"] == max(runs)
    assert result["ms_per_substep"] == pytest.approx(1e3 / max(runs))
    assert 300 < result["vertices"] < 600
    probes = result["host_probe_ns_runs"]  # the host's speed before each run: a sweep takes 1-100 ns an iteration
    assert len(probes) == 2 and all(0.1 < ns < 100 for ns in probes)


def test_a_settled_garment_sleeps_until_a_gripper_grasps_it():
    """Nothing held and every vertex slower than the sleep speed: steps are not simulated and nothing moves, while
    the grippers move about above it; a grasp wakes the garment and lifts its corner. With the sleep speed 0 the
    same settling is simulated throughout."""
    mesh = garment("tshirt_short", 1, COARSE)
    sleeper, insomniac = ClothEnv(), ClothEnv(SimConfig(sleep_speed_m_s=0.0))
    for env in (sleeper, insomniac):
        env.reset(mesh, 0, ResetOptions(perfect=True, settle_steps=40))
    assert sleeper.asleep() and not insomniac.asleep()
    assert sleeper.simulated_steps < 40 == insomniac.simulated_steps
    x, ran = sleeper.solver.positions(), sleeper.simulated_steps
    corner = sleeper.keypoints()["waist_left"]
    tip = corner * (1, 1, 0) + (0, 0, 0.002)
    for obs in move(sleeper, tip, False, PARK, False):  # the open gripper comes down onto the cloth
        np.testing.assert_array_equal(obs.vertices, x)
    assert sleeper.simulated_steps == ran
    assert np.abs(sleeper.solver.velocities()).max() == 0.0, "a sleeping garment is at rest"
    np.testing.assert_allclose(x, insomniac.solver.positions(), atol=2e-4)  # asleep where it would have rested
    sleeper.step(make_action(tip, True, PARK, False))
    assert not sleeper.asleep()
    for obs in move(sleeper, tip + (0, 0, 0.2), True, PARK, False):
        pass
    assert sleeper.simulated_steps > ran
    assert obs.keypoints["waist_left"][2] > 0.15, "the grasp woke the garment and lifted its corner"
