"""The diffusion policy: observations -> a chunk of future actions, by denoising (DDPM training, DDIM inference).

Observations are the last ``n_obs_steps`` frames of the robot state plus either the head camera image
(``image`` mode) or the garment's keypoints (``keypoints`` mode, ``observation.environment_state``). Each frame is
encoded (image/keypoints -> ``observation_feature_dim``, state -> ``state_feature_dim``), all frames concatenated
into the U-Net's FiLM condition. The chunk starts at the oldest observed frame; the actions executed start at
the latest one (index ``n_obs_steps - 1``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from diffusers import DDIMScheduler, DDPMScheduler
from torch import nn

from stages.simulation.action import ACTION_DIM, GRIP

from .config import PolicyConfig
from .network import ConditionalUnet1D, mlp, resnet18_groupnorm
from .normalize import Normalizer, RangeStats

BINARY_DIMS = tuple(GRIP.values())  # gripper commands and closed flags (action and robot state share the layout)


@dataclass(frozen=True)
class PolicyStats:
    """Ranges the policy normalises with (from its training data)."""

    action: RangeStats
    state: RangeStats
    environment_state: RangeStats | None  # keypoints mode only

    @property
    def environment_dim(self) -> int:
        return 0 if self.environment_state is None else len(self.environment_state.low)


def masked_chunk_loss(predicted: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """The paper's loss: squared error per chunk position weighted by m_i (B, T), averaged over what counts."""
    per_position = ((predicted - target) ** 2).mean(dim=-1)
    return (per_position * mask).sum() / mask.sum().clamp(min=1.0)


def chunk_mask(weights: np.ndarray) -> np.ndarray:
    """m_i over a chunk's action weights (..., T): 1 until the first zero-weight action, 0 from it on."""
    return np.cumprod(np.asarray(weights) > 0, axis=-1).astype(np.float32)


class DiffusionPolicy(nn.Module):
    def __init__(self, config: PolicyConfig, stats: PolicyStats):
        super().__init__()
        if config.observation == "keypoints" and stats.environment_state is None:
            raise ValueError("keypoints mode needs environment_state statistics (observation.environment_state)")
        self.config = config
        self.stats = stats
        self.action_norm = Normalizer(stats.action)
        self.state_norm = Normalizer(stats.state)
        if config.observation == "keypoints":
            self.environment_norm = Normalizer(stats.environment_state)
            self.observation_encoder = mlp(stats.environment_dim, config.observation_feature_dim)
        else:
            self.observation_encoder = resnet18_groupnorm(config.observation_feature_dim, config.encoder_weights)
        self.state_encoder = mlp(ACTION_DIM, config.state_feature_dim)
        cond_dim = config.n_obs_steps * (config.observation_feature_dim + config.state_feature_dim)
        self.unet = ConditionalUnet1D(ACTION_DIM, cond_dim, config.down_dims, config.kernel_size, config.n_groups,
                                      config.step_embed_dim)  # fmt: skip
        schedule = dict(num_train_timesteps=config.train_timesteps, beta_schedule=config.beta_schedule,
                        clip_sample=True, prediction_type="epsilon")  # fmt: skip
        self.denoiser = None  # inference's U-Net when not the module itself (see stages.learning.onnx)
        self.train_scheduler = DDPMScheduler(**schedule)
        self.inference_scheduler = DDIMScheduler(**schedule)

    # ---- observation ---------------------------------------------------------------------------------------
    def condition(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:
        """obs: ``state`` (B, n_obs, 8) and ``environment_state`` (B, n_obs, 3K) or ``image`` (B, n_obs, 3, H, W)
        uint8 -> (B, condition)."""
        state = obs["state"]
        b, n = state.shape[:2]
        if self.config.observation == "keypoints":
            features = self.observation_encoder(self.environment_norm(obs["environment_state"]))
        else:
            images = obs["image"].flatten(0, 1).float() / 127.5 - 1.0
            size = tuple(self.config.image_size_px)
            if images.shape[-2:] != size:
                images = nn.functional.interpolate(images, size=size, mode="bilinear", align_corners=False)
            features = self.observation_encoder(images).reshape(b, n, -1)
        return torch.cat([features, self.state_encoder(self.state_norm(state))], dim=-1).reshape(b, -1)

    # ---- training ------------------------------------------------------------------------------------------
    def loss(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """Masked denoising loss of a batch: observations (see :meth:`condition`), ``action`` (B, T, 8), ``mask``
        (B, T)."""
        cond = self.condition(batch)
        actions = self.action_norm(batch["action"])
        noise = torch.randn_like(actions)
        steps = torch.randint(0, self.config.train_timesteps, (actions.shape[0],), device=actions.device)
        noisy = self.train_scheduler.add_noise(actions, noise, steps)
        return masked_chunk_loss(self.unet(noisy, steps, cond), noise, batch["mask"])

    # ---- inference -----------------------------------------------------------------------------------------
    @torch.no_grad()
    def sample_chunk(self, obs: dict[str, torch.Tensor], generator: torch.Generator | None = None) -> torch.Tensor:
        """A denoised chunk (B, horizon, 8) in the action's units; gripper dimensions thresholded to 0/1."""
        cond = self.condition(obs)
        shape = (cond.shape[0], self.config.horizon, ACTION_DIM)
        x = torch.randn(shape, generator=generator, device=cond.device)
        scheduler = self.inference_scheduler
        scheduler.set_timesteps(self.config.inference_steps)
        denoise = self.denoiser or self.unet
        for t in scheduler.timesteps:
            x = scheduler.step(denoise(x, t.reshape(1).to(cond.device), cond), t, x).prev_sample
        actions = self.action_norm.inverse(x)
        grips = list(BINARY_DIMS)
        actions[..., grips] = (actions[..., grips] >= 0.5).float()
        return actions

    def executed(self, chunk: torch.Tensor) -> torch.Tensor:
        """The actions of a chunk that run: ``n_action_steps`` from the latest observation's."""
        start = self.config.n_obs_steps - 1
        return chunk[:, start : start + self.config.n_action_steps]
