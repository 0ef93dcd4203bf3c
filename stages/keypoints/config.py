"""Typed configs of the keypoint experiment: the synthetic dataset, the heatmap detector, its training, and the
presets (``tiny`` for tests, ``cpu`` for minutes on 2 cores, ``paper`` for a GPU)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class CaptureConfig(_Frozen):
    """How a dataset image is made: a deformed garment (the demonstrations' reset, then random folds) seen by a
    randomized camera in a randomized scene."""

    width_px: int = Field(720, ge=32, description="image width (the paper: 480x720)")
    height_px: int = Field(480, ge=32)
    folds_per_garment: int = Field(2, ge=0, description="random folds after the reset; images after each")
    views_per_state: int = Field(8, ge=1, description="camera poses rendered per deformed state (the simulation is "
                                 "most of an image's cost)")
    gripper_probability: float = Field(0.3, ge=0, le=1, description="a view shows the grippers where they are")
    flip_probability: float = Field(0.5, ge=0, le=1, description="reset turns the garment back-up (names swap)")
    drags: tuple[int, int] = Field((0, 2), description="random drags after the drop, inclusive range")
    camera_distance_m: tuple[float, float] = (1.0, 1.5)
    camera_elevation_deg: tuple[float, float] = Field((55.0, 90.0), description="90: straight down")
    camera_hfov_deg: tuple[float, float] = (50.0, 65.0)
    target_jitter_m: float = Field(0.08, ge=0, description="camera aim off the garment's centre, per axis")
    visibility_tolerance_m: float = Field(0.006, gt=0, description="depth-test slack (see project_points)")


class DetectorConfig(_Frozen):
    """A U-Net: a timm encoder's feature pyramid, upsampling blocks with skips, one heatmap per channel at the
    input's resolution."""

    encoder: str = Field("maxvit_nano_rw_256", description="timm model name (features_only)")
    encoder_kwargs: dict = Field(default_factory=dict, description="extra timm create_model arguments")
    encoder_weights: str | None = Field(None, description="local encoder weight file (nothing is downloaded)")
    input_px: int = Field(256, ge=32, description="square network input and heatmap side")
    decoder_channels: tuple[int, ...] = Field((256, 128, 64, 32), description="per upsampling block, deep first")
    crop: Literal["mask", "full"] = Field(
        "full", description="full: the whole image resized to the input (the paper's); mask: a square around the "
        "garment mask (known, as the paper assumes), so the garment fills the input",
    )  # fmt: skip
    crop_margin: float = Field(0.1, ge=0, description="mask crop: margin per side, fraction of the box side")
    sigma_px: float = Field(2.0, gt=0, description="Gaussian target std, heatmap pixels")
    peak_threshold: float = Field(0.01, gt=0, lt=1, description="a peak is a 3x3 local maximum above this")


class AugmentConfig(_Frozen):
    rotation_deg: float = Field(20.0, ge=0)
    translation: float = Field(0.08, ge=0, description="fraction of the input side")
    scale: tuple[float, float] = (0.85, 1.15)
    brightness: float = Field(0.25, ge=0)
    contrast: float = Field(0.25, ge=0)
    saturation: float = Field(0.25, ge=0)
    hue_deg: float = Field(8.0, ge=0)
    patches: int = Field(2, ge=0, description="random patches (most), each a filled rectangle")
    patch_size: float = Field(0.15, ge=0, le=1, description="patch side at most, fraction of the input side")


class TrainConfig(_Frozen):
    steps: int = Field(20_000, ge=1)
    batch_size: int = Field(16, ge=1)
    learning_rate: float = Field(3e-4, gt=0)
    weight_decay: float = Field(1e-4, ge=0)
    warmup_steps: int = Field(200, ge=0)
    ema_decay: float = Field(0.999, gt=0, lt=1)
    checkpoint_every: int = Field(1_000, ge=1)
    workers: int = Field(0, ge=0, description="torch DataLoader worker processes")
    seed: int = 0
    device: Literal["auto", "cpu", "cuda"] = "auto"
    threads: int | None = Field(None, ge=1)
    augment: AugmentConfig = Field(default_factory=AugmentConfig)


class Preset(_Frozen):
    detector: DetectorConfig
    train: TrainConfig

    @model_validator(mode="after")
    def _check(self) -> Preset:
        if self.detector.input_px % 32:
            raise ValueError(f"input_px {self.detector.input_px} must be a multiple of 32 (the encoder's stride)")
        return self


# A quarter-width ResNet-10: at 128 px a training sample costs a few hundred MFLOPs instead of MaxViT's ~5 GFLOPs.
_SMALL_RESNET = {"channels": (32, 64, 128, 256), "stem_width": 16}

PRESETS: dict[str, Preset] = {
    "tiny": Preset(
        detector=DetectorConfig(encoder="resnet10t", encoder_kwargs={"channels": (8, 16, 32, 64), "stem_width": 8},
                                input_px=64, decoder_channels=(32, 16, 16, 8), crop="mask", sigma_px=1.5),
        train=TrainConfig(steps=30, batch_size=4, learning_rate=3e-3, warmup_steps=2, checkpoint_every=15),
    ),
    "cpu": Preset(
        detector=DetectorConfig(encoder="resnet10t", encoder_kwargs=_SMALL_RESNET, input_px=128,
                                decoder_channels=(64, 32, 16, 16), crop="mask", sigma_px=1.5),
        train=TrainConfig(steps=600, batch_size=16, learning_rate=2e-3, warmup_steps=50, ema_decay=0.99,
                          checkpoint_every=200),
    ),
    "paper": Preset(detector=DetectorConfig(), train=TrainConfig()),
}
