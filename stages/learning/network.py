"""The networks of the CNN Diffusion Policy: a 1-D temporal U-Net with FiLM conditioning, and the encoders.

The U-Net follows Chi et al. (Diffusion Policy): Conv1d-GroupNorm-Mish blocks, residual blocks whose features
are scaled and shifted (FiLM) by [diffusion step embedding, observation condition], strided down- and
transposed up-sampling. diffusers' UNet1DModel has no global FiLM condition of this kind, so it is written here.
"""

from __future__ import annotations

import math
from pathlib import Path

import torch
from torch import nn


class SinusoidalEmbedding(nn.Module):
    def __init__(self, dim: int):
        super().__init__()
        self.dim = dim

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        half = self.dim // 2
        freqs = torch.exp(-math.log(10_000) * torch.arange(half, device=t.device) / max(half - 1, 1))
        angles = t.float()[:, None] * freqs[None]
        return torch.cat([angles.sin(), angles.cos()], dim=-1)


class ConvBlock(nn.Module):
    def __init__(self, c_in: int, c_out: int, kernel: int, groups: int):
        super().__init__()
        self.block = nn.Sequential(nn.Conv1d(c_in, c_out, kernel, padding=kernel // 2),
                                   nn.GroupNorm(groups, c_out), nn.Mish())  # fmt: skip

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.block(x)


class FiLMResidualBlock(nn.Module):
    """Two conv blocks; the condition scales and shifts the first one's output per channel."""

    def __init__(self, c_in: int, c_out: int, cond_dim: int, kernel: int, groups: int):
        super().__init__()
        self.first, self.second = ConvBlock(c_in, c_out, kernel, groups), ConvBlock(c_out, c_out, kernel, groups)
        self.film = nn.Sequential(nn.Mish(), nn.Linear(cond_dim, 2 * c_out))
        self.skip = nn.Conv1d(c_in, c_out, 1) if c_in != c_out else nn.Identity()

    def forward(self, x: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        scale, shift = self.film(cond).unsqueeze(-1).chunk(2, dim=1)
        return self.second(scale * self.first(x) + shift) + self.skip(x)


class ConditionalUnet1D(nn.Module):
    """Predicts the noise of a (B, T, D) action chunk given the diffusion step and a (B, C) condition."""

    def __init__(self, action_dim: int, cond_dim: int, down_dims: tuple[int, ...], kernel: int = 5, groups: int = 8,
                 step_embed_dim: int = 128):  # fmt: skip
        super().__init__()
        self.step_embedding = nn.Sequential(SinusoidalEmbedding(step_embed_dim),
                                            nn.Linear(step_embed_dim, 4 * step_embed_dim), nn.Mish(),
                                            nn.Linear(4 * step_embed_dim, step_embed_dim))  # fmt: skip
        c = step_embed_dim + cond_dim
        dims = (action_dim, *down_dims)
        self.down = nn.ModuleList()
        for i, (a, b) in enumerate(zip(dims[:-1], dims[1:])):
            last = i == len(down_dims) - 1
            self.down.append(nn.ModuleList([
                FiLMResidualBlock(a, b, c, kernel, groups), FiLMResidualBlock(b, b, c, kernel, groups),
                nn.Identity() if last else nn.Conv1d(b, b, 3, stride=2, padding=1),
            ]))  # fmt: skip
        mid = down_dims[-1]
        self.mid = nn.ModuleList([FiLMResidualBlock(mid, mid, c, kernel, groups) for _ in range(2)])
        self.up = nn.ModuleList()
        for i, (a, b) in enumerate(reversed(list(zip(down_dims[:-1], down_dims[1:])))):
            self.up.append(nn.ModuleList([
                FiLMResidualBlock(2 * b, a, c, kernel, groups), FiLMResidualBlock(a, a, c, kernel, groups),
                nn.ConvTranspose1d(a, a, 4, stride=2, padding=1),
            ]))  # fmt: skip
        self.final = nn.Sequential(ConvBlock(down_dims[0], down_dims[0], kernel, groups),
                                   nn.Conv1d(down_dims[0], action_dim, 1))  # fmt: skip

    def forward(self, sample: torch.Tensor, timestep: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        x = sample.transpose(1, 2)  # (B, D, T): convolve over time
        timestep = timestep.expand(x.shape[0]) if timestep.dim() == 1 else timestep.reshape(-1).expand(x.shape[0])
        c = torch.cat([self.step_embedding(timestep), cond], dim=-1)
        skips = []
        for first, second, down in self.down:
            x = second(first(x, c), c)
            skips.append(x)
            x = down(x)
        for block in self.mid:
            x = block(x, c)
        for first, second, up in self.up:
            x = second(first(torch.cat([x, skips.pop()], dim=1), c), c)
            x = up(x)
        return self.final(x).transpose(1, 2)


def mlp(d_in: int, d_out: int) -> nn.Module:
    return nn.Sequential(nn.Linear(d_in, d_out), nn.Mish(), nn.Linear(d_out, d_out))


def resnet18_groupnorm(feature_dim: int = 512, weights: str | None = None) -> nn.Module:
    """torchvision's ResNet-18 with GroupNorm for BatchNorm (small batches, EMA: as Diffusion Policy), pooled to
    512-d, projected when ``feature_dim`` differs; random init unless a local weight file is given (a state dict
    of the same architecture, e.g. converted ImageNet weights; its BatchNorm entries are not loadable)."""
    from torchvision.models import resnet18

    net = resnet18(weights=None, norm_layer=lambda c: nn.GroupNorm(c // 16, c))
    if weights is not None:
        path = Path(weights)
        if not path.is_file():
            raise FileNotFoundError(f"encoder_weights: {path} is not a file")
        state = torch.load(path, map_location="cpu", weights_only=True)
        missing, _ = net.load_state_dict(state, strict=False)
        if len(missing) > len(state):
            raise ValueError(f"encoder_weights: {path} matches few ResNet-18 parameters (missing {len(missing)})")
    net.fc = nn.Identity() if feature_dim == 512 else nn.Linear(512, feature_dim)
    return net
