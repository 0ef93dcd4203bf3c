"""Per-dimension min/max normalisation to [-1, 1], stored with the weights.

Diffusion clips samples to [-1, 1], so every action dimension must span that range. Gripper commands are binary
(0 open, 1 closed): they map to -1 / +1 whatever the data holds (a dataset where a gripper never closes would
otherwise get a zero range), and are thresholded back. A dimension whose data barely varies is centred, not
scaled, so that noise in it is not blown up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

#: a dimension spanning less than this (in its own unit, metres for positions) is centred only
MIN_RANGE = 1e-4


@dataclass(frozen=True)
class RangeStats:
    low: np.ndarray  # (D,) float32
    high: np.ndarray  # (D,) float32

    @classmethod
    def of(cls, values: np.ndarray, binary_dims: tuple[int, ...] = ()) -> RangeStats:
        values = np.asarray(values, np.float32).reshape(-1, values.shape[-1])
        low, high = values.min(axis=0), values.max(axis=0)
        low[list(binary_dims)], high[list(binary_dims)] = 0.0, 1.0
        return cls(low, high)


class Normalizer(torch.nn.Module):
    """x -> [-1, 1] per dimension (buffers, so they travel with the state dict)."""

    def __init__(self, stats: RangeStats):
        super().__init__()
        low, high = torch.as_tensor(stats.low), torch.as_tensor(stats.high)
        span = high - low
        scaled = span >= MIN_RANGE
        self.register_buffer("centre", (low + high) / 2)
        self.register_buffer("half_span", torch.where(scaled, span / 2, torch.ones_like(span)))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.centre) / self.half_span

    def inverse(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.half_span + self.centre
