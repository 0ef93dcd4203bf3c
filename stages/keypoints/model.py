"""The heatmap detector: a U-Net whose encoder is a timm model's feature pyramid (MaxViT-nano in the paper,
after aRTF), a decoder of upsampling blocks with skip connections, and a 1x1 head giving one heatmap logit map
per keypoint channel at the input's resolution.

Nothing is downloaded: the encoder starts from random weights unless ``encoder_weights`` names a local file,
which timm loads through ``pretrained_cfg_overlay`` (its documented way to point at a file).
"""

from __future__ import annotations

from pathlib import Path

import timm
import torch
from torch import nn
from torch.nn import functional as F

from .config import DetectorConfig


def make_encoder(config: DetectorConfig) -> nn.Module:
    kwargs = dict(config.encoder_kwargs)
    if config.encoder.startswith("maxvit"):
        kwargs.setdefault("img_size", config.input_px)  # MaxViT's windows are sized for its input
    if config.encoder_weights:
        path = Path(config.encoder_weights)
        if not path.is_file():
            raise FileNotFoundError(f"encoder_weights: {path} is not a file")
        return timm.create_model(config.encoder, pretrained=True, features_only=True,
                                 pretrained_cfg_overlay={"file": str(path)}, **kwargs)  # fmt: skip
    return timm.create_model(config.encoder, pretrained=False, features_only=True, **kwargs)


class _Up(nn.Module):
    """Upsample x2, concatenate the skip, two 3x3 conv-BN-ReLU."""

    def __init__(self, c_in: int, c_skip: int, c_out: int):
        super().__init__()
        self.block = nn.Sequential(
            nn.Conv2d(c_in + c_skip, c_out, 3, padding=1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True),
            nn.Conv2d(c_out, c_out, 3, padding=1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True),
        )  # fmt: skip

    def forward(self, x: torch.Tensor, skip: torch.Tensor | None) -> torch.Tensor:
        x = F.interpolate(x, scale_factor=2.0, mode="bilinear", align_corners=False)
        if skip is not None:
            x = torch.cat([x, skip], dim=1)
        return self.block(x)


class HeatmapUNet(nn.Module):
    """(B, 3, S, S) images in [0, 1] -> (B, K, S, S) heatmap logits."""

    MEAN, STD = (0.485, 0.456, 0.406), (0.229, 0.224, 0.225)  # ImageNet's, what timm encoders expect

    def __init__(self, config: DetectorConfig, channels: int):
        super().__init__()
        self.config, self.channels = config, channels
        self.encoder = make_encoder(config)
        widths = self.encoder.feature_info.channels()
        if len(config.decoder_channels) > len(widths):
            raise ValueError(f"decoder_channels {config.decoder_channels}: at most {len(widths)} blocks "
                             f"(the encoder's feature levels)")  # fmt: skip
        # from the deepest level up: each block doubles the resolution and takes the next shallower skip
        self.ups = nn.ModuleList()
        c_in = widths[-1]
        skips = list(widths[:-1])[::-1]
        for i, c_out in enumerate(config.decoder_channels):
            c_skip = skips[i] if i < len(skips) else 0
            self.ups.append(_Up(c_in, c_skip, c_out))
            c_in = c_out
        self.head = nn.Conv2d(c_in, channels, 1)
        nn.init.constant_(self.head.bias, -4.0)  # start near the targets' mostly-zero background (sigmoid ~ 0.02)
        self.register_buffer("mean", torch.tensor(self.MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("std", torch.tensor(self.STD).view(1, 3, 1, 1), persistent=False)

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        features = self.encoder((images - self.mean) / self.std)
        x, skips = features[-1], features[:-1][::-1]
        for i, up in enumerate(self.ups):
            x = up(x, skips[i] if i < len(skips) else None)
        logits = self.head(x)
        if logits.shape[-1] != images.shape[-1]:
            logits = F.interpolate(logits, size=images.shape[-2:], mode="bilinear", align_corners=False)
        return logits
