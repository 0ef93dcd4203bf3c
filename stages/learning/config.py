"""Typed configs of the diffusion policy and its training, and the presets (``tiny``, ``cpu``, ``paper``)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

ObservationMode = Literal["keypoints", "image"]


class PolicyConfig(BaseModel):
    """The network and its diffusion process (Chi et al.'s CNN Diffusion Policy, sizes as FACTS/paper)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    observation: ObservationMode = Field(
        "keypoints", description="image: head camera + robot state (the paper's); keypoints: the garment's detector "
        "keypoints (observation.environment_state) + robot state, no image (CPU scale)",
    )  # fmt: skip
    n_obs_steps: int = Field(2, ge=1, description="observation frames conditioning a chunk (the latest and before)")
    horizon: int = Field(16, ge=4, description="actions per predicted chunk")
    n_action_steps: int = Field(4, ge=1, description="actions executed per chunk, from the latest observation's")
    down_dims: tuple[int, ...] = Field((256, 512, 1024), min_length=1, description="U-Net channels per level")
    kernel_size: int = Field(5, ge=1)
    n_groups: int = Field(8, ge=1, description="GroupNorm groups in the U-Net's conv blocks")
    step_embed_dim: int = Field(128, ge=8, description="diffusion step embedding size")
    observation_feature_dim: int = Field(512, ge=8, description="image (ResNet-18) or keypoint feature size")
    state_feature_dim: int = Field(512, ge=8, description="robot state feature size")
    image_size_px: tuple[int, int] = Field((224, 224), description="(height, width) the encoder sees")
    encoder_weights: str | None = Field(None, description="local ResNet-18 weight file (nothing is downloaded)")
    train_timesteps: int = Field(100, ge=2, description="DDPM steps (training)")
    inference_steps: int = Field(10, ge=1, description="DDIM steps per chunk (inference)")
    beta_schedule: str = "squaredcos_cap_v2"

    @model_validator(mode="after")
    def _check(self) -> PolicyConfig:
        if self.n_action_steps > self.horizon - self.n_obs_steps + 1:
            follow = self.horizon - self.n_obs_steps + 1
            raise ValueError(f"n_action_steps {self.n_action_steps}: at most horizon - n_obs_steps + 1 = {follow} "
                             f"actions follow the latest observation")  # fmt: skip
        if self.horizon % 2 ** (len(self.down_dims) - 1):
            raise ValueError(f"horizon {self.horizon} must be divisible by 2^(levels - 1) = "
                             f"{2 ** (len(self.down_dims) - 1)} (the U-Net halves it per level)")  # fmt: skip
        if self.inference_steps > self.train_timesteps:
            raise ValueError("inference_steps cannot exceed train_timesteps")
        return self


class TrainConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    steps: int = Field(100_000, ge=1, description="optimizer steps")
    batch_size: int = Field(64, ge=1)
    learning_rate: float = Field(1e-4, gt=0)
    weight_decay: float = Field(1e-6, ge=0)
    warmup_steps: int = Field(500, ge=0, description="linear warm-up before the cosine decay")
    ema_power: float = Field(0.75, gt=0, description="EMA warm-up power (decay 1 - (1 + step)^-power)")
    ema_max_decay: float = Field(0.9999, gt=0, lt=1)
    checkpoint_every: int = Field(5_000, ge=1, description="steps between checkpoints (and at the end)")
    open_loop_samples: int = Field(256, ge=0, description="frames each checkpoint's open-loop error is measured on "
                                   "(0: not measured)")  # fmt: skip
    seed: int = 0
    device: Literal["auto", "cpu", "cuda"] = "auto"
    threads: int | None = Field(None, ge=1, description="torch CPU threads (default: torch's)")
    init_from: str | None = Field(None, description="a policy folder whose EMA weights start the run (fine-tuning "
                                  "M_i into M_i+1 in a DAgger loop); None: from scratch")  # fmt: skip


class Preset(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    policy: PolicyConfig
    train: TrainConfig

    def with_train(self, **changes) -> Preset:
        """This preset with some training settings changed (a None keeps the preset's), validated."""
        given = {k: v for k, v in changes.items() if v is not None}
        return self.model_copy(update={"train": TrainConfig.model_validate(self.train.model_dump() | given)})


PRESETS: dict[str, Preset] = {
    # seconds on a CPU: for tests and a first look; folds nothing
    "tiny": Preset(
        policy=PolicyConfig(down_dims=(16, 32), step_embed_dim=16, observation_feature_dim=16, state_feature_dim=16,
                            n_groups=4, train_timesteps=20, inference_steps=4),
        train=TrainConfig(steps=20, batch_size=8, warmup_steps=2, checkpoint_every=10, open_loop_samples=16),
    ),  # fmt: skip
    # keypoints mode, under an hour on 2 CPU cores: a narrow U-Net (1.6M parameters), trained long enough for its
    # actions to land within about a centimetre of the expert's (docs/policy-learning.md: what fewer steps reach)
    "cpu": Preset(
        policy=PolicyConfig(down_dims=(32, 64, 128), step_embed_dim=64, observation_feature_dim=128,
                            state_feature_dim=64),
        train=TrainConfig(steps=24_000, batch_size=64, learning_rate=5e-4, warmup_steps=300, checkpoint_every=2_000),
    ),  # fmt: skip
    # the paper's image policy, for a GPU
    "paper": Preset(
        policy=PolicyConfig(observation="image", down_dims=(512, 1024, 2048)),
        train=TrainConfig(steps=200_000, batch_size=64, checkpoint_every=10_000),
    ),
}
