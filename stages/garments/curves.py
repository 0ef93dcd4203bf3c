"""Border curves: Bezier curves between two points, resampled by arc length.

Plain arrays in and out; the template (``template.sample_edge``) turns keypoint names into points.
"""

from __future__ import annotations

from collections.abc import Iterable
from math import comb

import numpy as np

_DENSE_SAMPLES = 64  # samples per curve for arc-length estimation; exact enough at garment scale


def control_polygon(start: np.ndarray, end: np.ndarray, controls: Iterable[tuple[float, float]]) -> np.ndarray:
    """Bezier control polygon (k, 2) from point ``start`` to point ``end``.

    ``controls`` are the inner control points in the chord frame, as ``(t, n)``: t along the chord, n to its left
    in chord lengths, so they move with the end points when those are randomized.
    """
    chord = end - start
    left = np.array([-chord[1], chord[0]])
    inner = [start + t * chord + n * left for t, n in controls]
    return np.vstack([start, *inner, end])


def bezier(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Evaluate a Bezier curve of any degree at parameters ``t`` (Bernstein form; degrees here are <= 4)."""
    degree = len(control) - 1
    t = t[:, None]
    basis = [comb(degree, i) * t**i * (1 - t) ** (degree - i) for i in range(degree + 1)]
    return sum(w * p for w, p in zip(basis, control))


def sample_curve(control: np.ndarray, spacing_m: float) -> np.ndarray:
    """Points along the Bezier curve of control polygon ``control`` (k, 2), evenly spaced by arc length.

    Both end points are included exactly; the number of segments is the smallest that keeps each one no longer
    than ``spacing_m``.
    """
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
