"""Border curves: Bezier curves through keypoints, resampled by arc length."""

from __future__ import annotations

from math import comb
from typing import TYPE_CHECKING, Mapping

import numpy as np

if TYPE_CHECKING:
    from .template import Edge

_DENSE_SAMPLES = 64  # samples per curve for arc-length estimation; exact enough at garment scale


def control_polygon(edge: Edge, points: Mapping[str, np.ndarray]) -> np.ndarray:
    """Bezier control polygon (k, 2) from ``edge.start`` to ``edge.end``.

    Control points are stored in the chord frame (t along the chord, n to its left in chord lengths), so they
    move with the keypoints when those are randomized.
    """
    a, b = points[edge.start], points[edge.end]
    chord = b - a
    left = np.array([-chord[1], chord[0]])
    inner = [a + t * chord + n * left for t, n in edge.controls]
    return np.vstack([a, *inner, b])


def bezier(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Evaluate a Bezier curve of any degree at parameters ``t`` (Bernstein form; degrees here are <= 4)."""
    degree = len(control) - 1
    t = t[:, None]
    basis = [comb(degree, i) * t**i * (1 - t) ** (degree - i) for i in range(degree + 1)]
    return sum(w * p for w, p in zip(basis, control))


def sample_edge(edge: Edge, points: Mapping[str, np.ndarray], start: str, end: str, spacing_m: float) -> np.ndarray:
    """Points along the edge from keypoint ``start`` to ``end``, evenly spaced by arc length.

    Both keypoints are included exactly; the number of segments is the smallest that keeps each one no longer
    than ``spacing_m``.
    """
    control = control_polygon(edge, points)
    if (edge.start, edge.end) != (start, end):
        control = control[::-1]
    if len(control) == 2:
        dense = control
    else:
        dense = bezier(control, np.linspace(0.0, 1.0, _DENSE_SAMPLES))
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    segments = max(1, int(np.ceil(arc[-1] / spacing_m)))
    targets = np.linspace(0.0, arc[-1], segments + 1)
    out = np.column_stack([np.interp(targets, arc, dense[:, 0]), np.interp(targets, arc, dense[:, 1])])
    out[0], out[-1] = control[0], control[-1]
    return out
