"""The diffusion policy's pieces: the paper's loss mask, normalisation, training windows, training and resume."""

import json

import numpy as np
import pytest
import torch

from stages.learning.checkpoint import load_policy, read_config, training_garments
from stages.learning.config import PRESETS, PolicyConfig
from stages.learning.data import WindowSampler, load_demonstrations
from stages.learning.normalize import Normalizer, RangeStats
from stages.learning.policy import DiffusionPolicy, chunk_mask, masked_chunk_loss
from stages.learning.synthetic import write_synthetic_dataset
from stages.learning.train import train_policy
from stages.simulation.action import ACTION_DIM, GRIP

K = 4  # keypoints in the synthetic datasets


def test_chunk_mask_zeroes_the_first_zero_weight_action_and_everything_after_it():
    weights = np.array([[1, 1, 0, 1, 1, 0], [1, 1, 1, 1, 1, 1], [0, 1, 1, 1, 1, 1]], np.float32)
    expected = np.array([[1, 1, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0]], np.float32)
    assert np.array_equal(chunk_mask(weights), expected)


def test_masked_loss_counts_only_masked_in_positions():
    predicted, target = torch.zeros(1, 4, 2), torch.zeros(1, 4, 2)
    target[0, 0] = 1.0  # error 1 per dim at position 0
    target[0, 3] = 3.0  # error 9 per dim at position 3, masked out
    mask = torch.tensor([[1.0, 1.0, 1.0, 0.0]])
    assert masked_chunk_loss(predicted, target, mask).item() == pytest.approx(1.0 / 3.0)


def test_normaliser_maps_ranges_to_plus_minus_one_and_keeps_grippers_binary():
    values = np.zeros((10, ACTION_DIM), np.float32)
    values[:, 0] = np.linspace(-0.3, 0.5, 10)
    values[:, 1] = 0.25  # constant: centred, not scaled
    stats = RangeStats.of(values, tuple(GRIP.values()))  # grippers never closed in the data: still 0 / 1
    norm = Normalizer(stats)
    x = torch.from_numpy(values)
    y = norm(x)
    assert y[:, 0].min().item() == pytest.approx(-1) and y[:, 0].max().item() == pytest.approx(1)
    assert torch.allclose(y[:, 1], torch.zeros(10))
    closed = torch.zeros(1, ACTION_DIM)
    closed[0, GRIP["left"]] = 1.0
    assert norm(closed)[0, GRIP["left"]].item() == pytest.approx(1.0)
    assert norm(torch.zeros(1, ACTION_DIM))[0, GRIP["right"]].item() == pytest.approx(-1.0)
    assert torch.allclose(norm.inverse(y), x, atol=1e-6)


def synthetic_dataset(root, episodes=3, length=12, environment=True, zero_weight_at=None):
    return write_synthetic_dataset(root, episodes, length, K if environment else 0, zero_weight_at=zero_weight_at)


def test_windows_clamp_to_their_episode_and_carry_the_mask(tmp_path):
    root = synthetic_dataset(tmp_path / "d", episodes=2, length=12, zero_weight_at=5)
    data = load_demonstrations([root], "keypoints")
    config = PolicyConfig(n_obs_steps=2, horizon=8, n_action_steps=4, down_dims=(16, 32), n_groups=4)
    sampler = WindowSampler(data, config)
    assert len(sampler) == 24
    assert list(sampler.obs_index[0]) == [0, 0]  # the first frame repeats before the start
    assert list(sampler.action_index[12]) == [12, 12, 13, 14, 15, 16, 17, 18]  # episode 2 starts at 12
    assert list(sampler.action_index[10]) == [9, 10, 11, 11, 11, 11, 11, 11]  # the last frame repeats
    assert list(sampler.mask[3]) == [1, 1, 1, 0, 0, 0, 0, 0]  # chunk 2..9 holds the zero weight at 5
    batch = sampler.batch(np.array([0, 13]))
    assert batch["environment_state"].shape == (2, 2, 3 * K) and batch["action"].shape == (2, 8, ACTION_DIM)
    assert torch.equal(batch["action"][1, 0], torch.from_numpy(data.action[12]))


def test_a_dataset_without_keypoints_is_refused_with_the_file_named(tmp_path):
    root = synthetic_dataset(tmp_path / "old", environment=False)
    with pytest.raises(ValueError, match=r"old/meta/info.json: feature 'observation.environment_state' missing"):
        load_demonstrations([root], "keypoints")


def test_tiny_training_writes_a_loadable_checkpoint_and_resume_continues_it(tmp_path):
    root = synthetic_dataset(tmp_path / "d", episodes=3)
    preset = PRESETS["tiny"]
    out = tmp_path / "policy"
    first = train_policy([root], preset.policy, preset.train.model_copy(update={"steps": 10}), out, progress=False)
    assert first.steps == 10 and np.isfinite(first.final_loss)
    for name in ("model.safetensors", "config.json", "training_state.pt", "loss_curve.png"):
        assert (out / name).is_file(), name
    record = read_config(out)
    assert record["step"] == 10 and record["datasets"][0]["episodes"] == 3
    assert training_garments(out) == {"g0", "g1", "g2"}
    with pytest.raises(FileExistsError, match="--resume"):
        train_policy([root], preset.policy, preset.train, out, progress=False)
    second = train_policy([root], preset.policy, preset.train, out, resume=True, progress=False)
    assert second.steps == preset.train.steps and read_config(out)["step"] == preset.train.steps
    policy, raw = load_policy(out), load_policy(out, ema=False)
    assert any(not torch.equal(a, b) for a, b in zip(policy.parameters(), raw.parameters())), "EMA differs"
    obs = {"state": torch.zeros(1, 2, ACTION_DIM), "environment_state": torch.zeros(1, 2, 3 * K)}
    chunk = policy.sample_chunk(obs)
    assert chunk.shape == (1, preset.policy.horizon, ACTION_DIM)
    grips = chunk[..., list(GRIP.values())]
    assert torch.all((grips == 0) | (grips == 1))
    json.loads((out / "config.json").read_text())


def test_resume_refuses_other_datasets(tmp_path):
    preset = PRESETS["tiny"]
    a, b = synthetic_dataset(tmp_path / "a"), synthetic_dataset(tmp_path / "b", episodes=2)
    train_policy([a], preset.policy, preset.train.model_copy(update={"steps": 2}), tmp_path / "p", progress=False)
    with pytest.raises(ValueError, match="other datasets"):
        train_policy([b], preset.policy, preset.train, tmp_path / "p", resume=True, progress=False)


def test_training_reduces_the_loss_on_a_learnable_mapping(tmp_path):
    root = synthetic_dataset(tmp_path / "d", episodes=4, length=16)
    preset = PRESETS["tiny"]
    config = preset.train.model_copy(update={"steps": 150, "batch_size": 32, "learning_rate": 1e-3})
    result = train_policy([root], preset.policy, config, tmp_path / "p", progress=False)
    losses = torch.load(tmp_path / "p" / "training_state.pt", weights_only=False)["losses"]
    assert np.mean(losses[-20:]) < 0.9 * np.mean(losses[:20]), (np.mean(losses[:20]), np.mean(losses[-20:]))
    assert result.loader_samples_per_second > 3 * result.samples_per_second


def test_open_loop_error_is_zero_only_for_the_expert_s_own_actions(tmp_path):
    from stages.learning.diagnose import open_loop_error

    root = synthetic_dataset(tmp_path / "d", episodes=2, length=12)
    preset = PRESETS["tiny"]
    train_policy([root], preset.policy, preset.train.model_copy(update={"steps": 2}), tmp_path / "p", progress=False)
    policy = load_policy(tmp_path / "p")
    data = load_demonstrations([root], "keypoints")
    error = open_loop_error(policy, data, samples=16)
    assert error["left_median_mm"] > 1 and 0 <= error["grip_mismatch"] <= 1  # an untrained policy is far off
    policy.sample_chunk = lambda obs, generator=None: obs["action"]  # a stand-in that returns the expert's chunk
    exact = open_loop_error(policy, data, samples=16)
    assert exact["left_median_mm"] == exact["right_mean_mm"] == exact["grip_mismatch"] == 0


def test_image_mode_trains_from_the_head_camera_video_through_a_frame_cache(tmp_path):
    root = write_synthetic_dataset(tmp_path / "d", episodes=2, length=8, keypoints=0, image_size_px=(32, 48))
    tiny = PRESETS["tiny"]
    policy_config = tiny.policy.model_copy(update={"observation": "image", "image_size_px": (32, 32)})
    out = tmp_path / "p"
    train_policy([root], policy_config, tiny.train.model_copy(update={"steps": 2, "batch_size": 2}), out,
                 progress=False)  # fmt: skip
    cache = list((out / "frame_cache").glob("frames-*.u8"))
    assert len(cache) == 1 and cache[0].stat().st_size == 16 * 32 * 32 * 3  # decoded once, resized to the input
    data = load_demonstrations([root], "image", (32, 32), out / "frame_cache")
    assert data.images.shape == (16, 32, 32, 3) and data.environment_state is None
    policy = load_policy(out)
    batch = WindowSampler(data, policy.config).batch(np.array([0, 9]))
    assert batch["image"].shape == (2, 2, 3, 32, 32) and batch["image"].dtype == torch.uint8
    assert policy.sample_chunk(batch).shape == (2, tiny.policy.horizon, ACTION_DIM)


def test_an_image_policy_rolls_out_closed_loop_on_rendered_head_camera_frames(tmp_path, monkeypatch):
    """Evaluation renders the head camera for an image policy every step and feeds it, as the dataset recorded."""
    from stages.folding.demos import garment_folders
    from stages.garments import DEFAULT_TEMPLATES_DIR
    from stages.garments.generate import MeshSetRequest
    from stages.garments.mesh import MeshConfig
    from stages.learning.evaluate import EvaluationRequest, RolloutConfig, evaluate_policy
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore

    root = write_synthetic_dataset(tmp_path / "d", episodes=2, length=8, keypoints=0, image_size_px=(32, 48))
    tiny = PRESETS["tiny"]
    config = tiny.policy.model_copy(update={"observation": "image", "image_size_px": (32, 32)})
    train_policy([root], config, tiny.train.model_copy(update={"steps": 1, "batch_size": 2}), tmp_path / "p",
                 progress=False)  # fmt: skip
    store = ArtifactStore(tmp_path / "store")
    vests = MeshSetRequest(DEFAULT_TEMPLATES_DIR / "vest.yaml", count=1, seed=5, config=MeshConfig(edge_length_m=0.045))
    garments = garment_folders(store, textured_garments(store, vests).garments.rows)
    seen = []
    real_condition = DiffusionPolicy.condition

    def condition(self, obs):
        seen.append(tuple(obs["image"].shape))
        return real_condition(self, obs)

    monkeypatch.setattr(DiffusionPolicy, "condition", condition)  # workers=1: the rollout runs in this process
    rollout = RolloutConfig(max_steps=8, image_size_px=(48, 32))
    summary = evaluate_policy(EvaluationRequest(tmp_path / "p", garments, 1, config=rollout), tmp_path / "eval")
    assert summary.rollouts == 1 and summary.rows[0]["steps"] <= 8
    assert seen and all(shape == (1, 2, 3, 32, 48) for shape in seen)  # rendered frames, resized inside the policy


def test_the_onnx_runtime_denoiser_samples_the_same_chunks(tmp_path):
    """Rollouts denoise on ONNX Runtime: the same chunks as PyTorch's (to float rounding), at any batch size."""
    from stages.learning.onnx import on_onnx_runtime

    dataset = synthetic_dataset(tmp_path / "d")
    tiny = PRESETS["tiny"]
    train_policy([dataset], tiny.policy, tiny.train.model_copy(update={"steps": 3}), tmp_path / "p", progress=False)
    policy = load_policy(tmp_path / "p")
    obs = {"state": torch.rand(2, 2, ACTION_DIM), "environment_state": torch.rand(2, 2, 12)}
    plain = policy.sample_chunk(obs, torch.Generator().manual_seed(3))
    fast = on_onnx_runtime(policy).sample_chunk(obs, torch.Generator().manual_seed(3))
    assert policy.denoiser is not None and fast.shape == plain.shape == (2, 16, ACTION_DIM)
    np.testing.assert_allclose(fast.numpy(), plain.numpy(), atol=1e-4)
    assert not torch.equal(policy.sample_chunk(obs, torch.Generator().manual_seed(4)), fast)  # it does sample
    assert not any(k.startswith("denoiser") for k in policy.state_dict())  # not part of the weights


def test_a_preset_with_other_training_settings_keeps_the_rest_and_is_validated():
    cpu = PRESETS["cpu"]
    changed = cpu.with_train(steps=7, seed=None)
    assert changed.train.steps == 7 and changed.train.seed == cpu.train.seed and changed.policy == cpu.policy
    with pytest.raises(ValueError, match="steps"):
        cpu.with_train(steps=0)
