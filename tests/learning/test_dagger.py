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
