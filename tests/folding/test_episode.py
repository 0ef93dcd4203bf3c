"""Episodes in the simulator: the perfect start folds by construction, injected misses are detected,
recovered and labelled with the five stages."""

import dataclasses

import numpy as np
import pytest

from stages.folding.episode import (
    BAD, CORRECT, DEMO_SIM, RECOVERY, RESUMED, UNNOTICED, EpisodeConfig, fold_score, reference_fold, run_episode,
)  # fmt: skip
from stages.folding.expert import NoiseConfig
from stages.folding.observation import environment_state_names, keypoint_channels
from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.simulation.action import GRIP, STATE_DIM
from stages.simulation.env import ClothEnv, ResetOptions

COARSE = MeshConfig(edge_length_m=0.045)
FLAT = ResetOptions(rotate=False, flip_probability=0.0, drop_height_m=(0.0, 0.0), max_tilt_deg=0.0, drags=(0, 0),
                    settle_steps=4, randomize_material=False)  # fmt: skip


@pytest.fixture(scope="module")
def env():
    return ClothEnv(DEMO_SIM)


@pytest.fixture(scope="module")
def vest():
    return synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / "vest.yaml"), 2, COARSE)


def test_the_perfect_start_is_a_success_by_construction(env, vest):
    reference = reference_fold(env, vest, None, flipped=False)
    episode = run_episode(env, vest, 0, EpisodeConfig(reset=FLAT))
    distance, success = fold_score(episode, reference)
    assert episode.completed and success and distance < 1e-6
    assert set(episode.stages.tolist()) == {CORRECT} and (episode.weights == 1).all()
    assert episode.states.shape == episode.actions.shape == (episode.length, STATE_DIM)
    assert episode.environment_states.shape == (episode.length, 3 * len(keypoint_channels("vest")))
    np.testing.assert_array_equal(episode.actions[-episode.padded :], episode.actions[-1:].repeat(episode.padded, 0))
    # the fold really changed the garment: the flat start is far from mesh_gt
    assert fold_score(run_episode(env, vest, 0, EpisodeConfig(reset=FLAT, strategy="vest", max_steps=1)), reference)[0] > 0.05


def test_an_episode_stops_where_the_simulation_blows_up(env, vest, monkeypatch):
    real_step = env.step
    steps = []

    def blowing_up(action):
        obs = real_step(action)
        steps.append(action)
        if len(steps) >= 5:  # from the 5th step on a vertex lies 100 m up
            vertices = obs.vertices.copy()
            vertices[0, 2] = 100.0
            obs = dataclasses.replace(obs, vertices=vertices)
        return obs

    monkeypatch.setattr(env, "step", blowing_up)
    episode = run_episode(env, vest, 0, EpisodeConfig(reset=FLAT))
    assert episode.diverged and not episode.completed
    assert episode.length == len(steps) == 5  # no settling or padding on a blown-up state
    assert fold_score(episode, vest.vertices) == (float("inf"), False)
    monkeypatch.undo()
    calm = run_episode(env, vest, 0, EpisodeConfig(reset=FLAT, max_steps=5))
    assert not calm.diverged and fold_score(calm, np.full_like(vest.vertices, np.nan)) == (float("inf"), False)


def test_injected_misses_are_detected_recovered_and_labelled(env, vest):
    config = EpisodeConfig(mode="noised", reset=FLAT, noise=NoiseConfig(miss_probability=1.0, jitter_m=0.0))
    episode = run_episode(env, vest, 3, config)
    stages = episode.stages.tolist()
    assert episode.failures >= 1 and episode.completed
    assert {BAD, UNNOTICED, RECOVERY, RESUMED} <= set(stages)
    np.testing.assert_array_equal(episode.weights == 0, episode.stages == BAD)
    first_bad = stages.index(BAD)
    assert set(stages[:first_bad]) <= {CORRECT}  # correct until the first bad move
    # each failure: bad actions up to the failed close, then unnoticed steps, then the expert's recovery
    runs = [s for i, s in enumerate(stages) if i == 0 or stages[i - 1] != s]
    for i, s in enumerate(runs):
        if s == BAD:
            assert runs[i + 1 : i + 3] == [UNNOTICED, RECOVERY]
    last_bad = max(i for i, s in enumerate(stages) if s == BAD)
    closed_by_bad_close = episode.states[last_bad + 1, list(GRIP.values())].max() == 1  # the bad run ends closing
    assert closed_by_bad_close
    assert stages[-1] in (RESUMED, RECOVERY)


def test_the_environment_state_is_the_observed_keypoints_in_channel_order(env, vest):
    """Each step records the keypoints its action was chosen from, the detector channels' xyz in order; on a flipped
    start under the simulator's names (``neck_left`` is the template's right neck corner, lying on the left now)."""
    seen = []
    flipped = FLAT.model_copy(update={"flip_probability": 1.0})
    config = EpisodeConfig(reset=flipped, max_steps=2, settle_steps=0, pad_steps=1)
    episode = run_episode(env, vest, 0, config, on_step=seen.append)
    channels = keypoint_channels("vest")
    expected = [np.concatenate([obs.keypoints[name] for name in channels]) for obs in seen]
    assert episode.flipped and len(seen) == episode.length == 3
    np.testing.assert_array_equal(episode.environment_states, np.float32(expected))
    assert environment_state_names("vest")[:4] == ["neck_left.x", "neck_left.y", "neck_left.z", "neck_right.x"]
    first = dict(zip(channels, episode.environment_states[0].reshape(-1, 3)))
    template_right = seen[0].vertices[list(vest.keypoint_vertices["neck_right"])].mean(axis=0)
    np.testing.assert_allclose(first["neck_left"], template_right, atol=1e-6)
    assert first["neck_left"][0] < first["neck_right"][0] and first["waist_left"][0] < first["waist_right"][0]


def test_plans_must_fit_the_simulators_step(vest):
    with pytest.raises(ValueError, match="DEMO_SIM"):
        run_episode(ClothEnv(), vest, 0, EpisodeConfig(reset=FLAT))  # default env: 0.05 s steps


def test_episode_config_is_validated():
    with pytest.raises(ValueError, match="mode"):
        EpisodeConfig(mode="dagger")
    with pytest.raises(ValueError, match="miss_probability"):
        NoiseConfig(miss_probability=2)
