"""KG-DAgger episodes: the monitor judges an acting policy's grasps without being told its target; a failed one
is taken over by the expert, recovered and labelled with the five stages; good grasps are left alone."""

import numpy as np
import pytest

from stages.folding.episode import BAD, CORRECT, DEMO_SIM, RECOVERY, RESUMED, UNNOTICED, reference_fold
from stages.folding.expert import FoldingExpert, waypoint_action
from stages.folding.metric import aligned_distance
from stages.folding.plans import PARK_M, assign_grippers
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.learning.dagger import EXPERT, POLICY, DaggerConfig, run_dagger_episode
from stages.learning.evaluate import RolloutConfig
from stages.simulation.action import make_action
from stages.simulation.env import ClothEnv, ResetOptions

FLAT = ResetOptions(rotate=False, flip_probability=0.0, drop_height_m=(0.0, 0.0), max_tilt_deg=0.0, drags=(0, 0),
                    settle_steps=4, randomize_material=False)  # fmt: skip
CONFIG = DaggerConfig(rollout=RolloutConfig(reset=FLAT))


class ScriptedPolicy:
    """The expert in the policy's seat (it says nothing about its targets): perfect, or its first grasp shifted
    ``miss_m`` off the keypoint. Interrupted, it leaves its current move to the expert and goes on to the next."""

    def __init__(self, garment, miss_m: np.ndarray | None = None):
        self.garment, self.miss_m, self.expert = garment, miss_m, None
        self.interrupted = 0

    def act(self, obs):
        self.expert = self.expert or FoldingExpert(self.garment, obs.flipped)
        if self.expert.needs_plan:
            offsets = None
            move = self.expert.advance(obs)
            if move is not None and self.miss_m is not None:
                offsets = {sorted(assign_grippers(move, obs.keypoints))[0]: self.miss_m}
                self.miss_m = None
            self.expert.start_move(obs, offsets)
        if self.expert.done:
            return make_action(PARK_M, False, PARK_M, False)
        return waypoint_action(self.expert.next_waypoint())

    def observe(self, obs):
        pass

    def interrupt(self):
        self.interrupted += 1
        if self.expert is not None:
            self.expert.plan = None
            self.expert.move_index += 1


@pytest.fixture(scope="module")
def env():
    return ClothEnv(DEMO_SIM)


@pytest.fixture(scope="module")
def vest():
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / "vest.yaml"), 2, MeshConfig(edge_length_m=0.045))


def test_good_policy_grasps_are_left_alone_and_the_episode_ends_when_the_strategy_is_done(env, vest):
    policy = ScriptedPolicy(vest)
    run = run_dagger_episode(env, vest, 0, policy, CONFIG)
    episode = run.episode
    assert run.ended == "done" and episode.completed and episode.failures == 0 and policy.interrupted == 0
    assert set(episode.stages.tolist()) == {CORRECT} and (episode.weights == 1).all()
    steps = episode.length - CONFIG.rollout.settle_steps - CONFIG.pad_steps
    assert run.actors[:steps].tolist() == [POLICY] * steps  # the policy did everything; the expert only parks
    assert aligned_distance(episode.final_vertices, reference_fold(env, vest, None, False)) < CONFIG.rollout.metric.threshold_m
    assert episode.mode == "kg_dagger" and len(run.actors) == episode.length


def test_a_missed_policy_grasp_is_judged_failed_recovered_by_the_expert_and_labelled(env, vest):
    policy = ScriptedPolicy(vest, miss_m=np.array([0.07, 0.0, 0.0]))
    run = run_dagger_episode(env, vest, 0, policy, CONFIG)
    episode, stages, actors = run.episode, run.episode.stages.tolist(), run.actors.tolist()
    assert episode.failures >= 1 and policy.interrupted >= 1
    runs = [s for i, s in enumerate(stages) if i == 0 or stages[i - 1] != s]
    assert runs[:4] == [BAD, UNNOTICED, RECOVERY, RESUMED]  # the first move was the missed one
    np.testing.assert_array_equal(episode.weights == 0, episode.stages == BAD)
    # stage 2 ends with the policy's failed close; the expert acts exactly in stage 4; the policy resumes
    last_bad = max(i for i, s in enumerate(stages) if s == BAD)
    assert actors[: last_bad + 1] == [POLICY] * (last_bad + 1)
    assert all(a == EXPERT for a, s in zip(actors, stages) if s == RECOVERY)
    after = stages.index(RESUMED)  # the expert finished the move; every later step is stage 5, the policy's too
    assert set(stages[after:]) == {RESUMED} and RECOVERY not in stages[after:]
    assert run.ended == "done"
    distance = aligned_distance(episode.final_vertices, reference_fold(env, vest, None, False))
    assert distance < CONFIG.rollout.metric.threshold_m  # recovered: it still folds


def test_a_stalled_policy_ends_the_episode_unless_the_expert_may_take_stalls(env, vest):
    class Still:
        def act(self, obs):
            return make_action(PARK_M, False, PARK_M, False)

        def observe(self, obs):
            pass

        def interrupt(self):
            pass

    run = run_dagger_episode(env, vest, 0, Still(), CONFIG)
    assert run.ended == "stalled" and run.episode.failures == 0
    assert run.episode.length == CONFIG.rollout.stall_actions + 1 + CONFIG.rollout.settle_steps + CONFIG.pad_steps
    takes = DaggerConfig(rollout=RolloutConfig(reset=FLAT, max_steps=40), expert_takes_stalls=True)
    taken = run_dagger_episode(env, vest, 0, Still(), takes)
    assert RECOVERY in taken.episode.stages.tolist() and EXPERT in taken.actors.tolist()


def test_dagger_config_is_validated():
    with pytest.raises(ValueError, match="non-negative"):
        DaggerConfig(max_recoveries=-1)


@pytest.fixture(scope="module")
def tiny_policy(tmp_path_factory):
    """A store with two coarse vests, a 2-episode perfect dataset on them and a tiny policy trained on it."""
    from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
    from stages.garments.generate import MeshSetRequest
    from stages.learning.config import PRESETS
    from stages.learning.train import train_policy
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore

    root = tmp_path_factory.mktemp("dagger")
    store = ArtifactStore(root / "data")
    request = MeshSetRequest(DEFAULT_TEMPLATES_DIR / "vest.yaml", count=2, seed=4, config=MeshConfig(edge_length_m=0.045))
    folders = garment_folders(store, textured_garments(store, request).garments.rows)
    generate_demonstrations(root / "base", DemoRequest(folders, 2, DemoConfig(width_px=64, height_px=48)), store)
    tiny = PRESETS["tiny"]
    train_policy([root / "base"], tiny.policy, tiny.train.model_copy(update={"steps": 4}), root / "m0",
                 progress=False)  # fmt: skip
    return store, folders, root


def test_a_round_writes_a_kg_dagger_dataset_on_training_garments_only(tiny_policy):
    import json

    from stages.datasets import load_episode, validate_dataset
    from stages.folding.metric import FoldMetricConfig
    from stages.learning.dagger import DaggerRoundRequest, run_dagger_round
    from stages.learning.data import load_demonstrations

    store, folders, root = tiny_policy
    # every rollout counts as a success here (a 10 m threshold), so that the tiny policy's episodes are written
    anything = RolloutConfig(max_steps=12, image_size_px=(64, 48), metric=FoldMetricConfig(threshold_m=10.0))
    request = DaggerRoundRequest(root / "m0", folders, 2, round_index=1, seed=3, config=DaggerConfig(rollout=anything),
                                 policy_id="policy-m0")  # fmt: skip
    summary = run_dagger_round(root / "round1", request, store)
    assert summary.attempted == summary.kept == 2 and validate_dataset(root / "round1") == []
    frame, videos = load_episode(root / "round1", 0)
    assert set(frame["mode"]) == {"kg_dagger"} and set(frame["actor"]) <= {"policy", "expert"}
    assert "policy" in set(frame["actor"]) and len(videos["observation.images.head"]) == len(frame)
    lines = (root / "round1/meta/episodes.jsonl").read_text().splitlines()
    assert [json.loads(line)["dagger_round"] for line in lines] == [1, 1]
    rows = store.manifest("demonstrations").read({"mode": "kg_dagger"}).to_pylist()
    assert len(rows) == 2 and all(r["parent_ids"][1:] == ["policy-m0"] for r in rows)
    assert all(r["stage"] == "learning.dagger_rounds" for r in rows)
    # M_1's data: the base and the round, aggregated by reference
    data = load_demonstrations([root / "base", root / "round1"], "keypoints")
    assert len(data.datasets) == 2 and data.datasets[1].episodes == 2
    # a re-run finds the round done; garments the policy never trained on are refused
    assert run_dagger_round(root / "round1", request, store).attempted == 0
    from dataclasses import replace

    with pytest.raises(ValueError, match="training garments only"):
        run_dagger_round(root / "other", replace(request, garments=[("garment-unseen", folders[0][1])]), store)


def test_trainings_side_by_side_make_the_policies_trained_one_at_a_time_and_are_found_again(tiny_policy):
    """Two spawned trainings (a torch thread each) give the weights of the same runs made in this process."""
    import torch
    from safetensors.torch import load_file

    from stages.learning.config import PRESETS
    from stages.learning.loop import TrainJob, train_side_by_side

    _, _, root = tiny_policy
    presets = [PRESETS["tiny"].with_train(steps=3, seed=seed) for seed in (0, 1)]
    jobs = [TrainJob([root / "base"], p, root / "side" / f"seed{i}") for i, p in enumerate(presets)]
    assert train_side_by_side(jobs, workers=2) == [j.out for j in jobs]
    threads = torch.get_num_threads()
    try:
        alone = train_side_by_side([TrainJob(j.datasets, j.preset, root / "alone" / j.out.name, threads=1)
                                    for j in jobs], workers=1)  # fmt: skip
    finally:
        torch.set_num_threads(threads)
    weights = [load_file(folder / "model.safetensors") for folder in [j.out for j in jobs] + alone]
    assert all(torch.equal(weights[0][k], weights[2][k]) and torch.equal(weights[1][k], weights[3][k])
               for k in weights[0])  # fmt: skip
    assert any(not torch.equal(weights[0][k], weights[1][k]) for k in weights[0])  # the seeds differ
    stamps = [(j.out / "model.safetensors").stat().st_mtime_ns for j in jobs]
    train_side_by_side(jobs, workers=2)  # found finished: nothing is retrained
    assert [(j.out / "model.safetensors").stat().st_mtime_ns for j in jobs] == stamps
