"""Border curves on plain arrays, and the template's edges sampled through them."""

import numpy as np

from stages.garments.curves import control_polygon, sample_curve
from stages.garments.template import Edge, sample_edge


def test_a_straight_curve_is_evenly_spaced_with_exact_ends():
    start, end = np.array([0.0, 0.0]), np.array([0.3, 0.0])
    out = sample_curve(control_polygon(start, end, ()), spacing_m=0.1)
    assert np.array_equal(out[[0, -1]], [start, end])
    assert np.allclose(out, [[0.0, 0.0], [0.1, 0.0], [0.2, 0.0], [0.3, 0.0]])


def test_controls_live_in_the_chord_frame():
    control = control_polygon(np.array([1.0, 1.0]), np.array([1.0, 3.0]), [(0.5, 0.25)])
    assert np.allclose(control, [[1.0, 1.0], [0.5, 2.0], [1.0, 3.0]])  # a quarter chord to the left of "up"
    out = sample_curve(control, spacing_m=0.05)
    assert np.all(np.linalg.norm(np.diff(out, axis=0), axis=1) <= 0.05 + 1e-9)
    assert out[:, 0].min() < 1.0 - 0.2  # the curve bulges left, half way to the control point


def test_sample_edge_runs_either_way_along_an_edge():
    edge = Edge("a", "b", ((0.3, 0.2), (0.7, -0.1)), seam=False)
    points = {"a": np.array([0.0, 0.0]), "b": np.array([0.4, 0.1])}
    forward = sample_edge(edge, points, "a", "b", 0.02)
    backward = sample_edge(edge, points, "b", "a", 0.02)
    assert np.array_equal(forward[0], points["a"]) and np.array_equal(backward[0], points["b"])
    assert np.allclose(backward[::-1], forward)
