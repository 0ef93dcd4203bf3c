"""The metrics and the image operations on hand-made cases (see stages/keypoints/metrics.py for the rules)."""

import numpy as np
import pytest

from stages.keypoints.imaging import (
    compose,
    gaussian_heatmaps,
    input_affine,
    invert,
    random_affine,
    strongest_peaks,
    transform_points,
    warp,
)
from stages.keypoints.metrics import average_precision, score_keypoints

TRUTH = np.array([[[10.0, 10.0], [50.0, 50.0]], [[20.0, 30.0], [70.0, 10.0]]])  # 2 images x 2 channels
NAMES = ["a", "b"]
ALL_VISIBLE = np.ones((2, 2), bool)


def test_perfect_predictions_score_one_and_zero_distance():
    s = score_keypoints(TRUTH, np.ones((2, 2)), TRUTH, ALL_VISIBLE, NAMES)
    assert s.map_4_8 == pytest.approx(1.0) and s.akd_px == pytest.approx(0.0) and s.miss_rate == 0.0


def test_five_pixels_off_passes_8_px_and_fails_4_px():
    s = score_keypoints(TRUTH + [3.0, 4.0], np.ones((2, 2)), TRUTH, ALL_VISIBLE, NAMES)
    assert s.ap_px[4.0] == pytest.approx(0.0) and s.ap_px[8.0] == pytest.approx(1.0)
    assert s.map_4_8 == pytest.approx(0.5) and s.akd_px == pytest.approx(5.0)
    assert s.pck_px[8.0] == pytest.approx(1.0)


def test_a_miss_lowers_ap_but_not_akd_and_is_counted():
    predicted = TRUTH + [0.0, 2.0]
    predicted[1, 0] = np.nan  # no peak for channel a in image 1
    scores = np.ones((2, 2))
    scores[1, 0] = 0.0
    s = score_keypoints(predicted, scores, TRUTH, ALL_VISIBLE, NAMES)
    assert s.per_channel[0]["ap_4px"] == pytest.approx(0.5)  # recall stops at 1 of 2
    assert s.per_channel[1]["ap_4px"] == pytest.approx(1.0)
    assert s.akd_px == pytest.approx(2.0)  # over the three detections
    assert s.miss_rate == pytest.approx(0.25)


def test_hidden_keypoints_are_ignored():
    predicted = TRUTH.copy()
    predicted[0, 1] = [400.0, 400.0]  # far off, but its keypoint is hidden
    visible = ALL_VISIBLE.copy()
    visible[0, 1] = False
    s = score_keypoints(predicted, np.ones((2, 2)), TRUTH, visible, NAMES)
    assert s.map_4_8 == pytest.approx(1.0) and s.akd_px == pytest.approx(0.0) and s.visible == 3


def test_ap_ranks_by_score():
    # one right and one wrong detection: AP is higher when the right one is more confident
    assert average_precision(np.array([0.9, 0.5]), np.array([False, True]), 2) == pytest.approx(0.25)
    assert average_precision(np.array([0.5, 0.9]), np.array([False, True]), 2) == pytest.approx(0.5)
    assert np.isnan(average_precision(np.array([]), np.array([], bool), 0))


def test_gaussian_peak_is_found_where_it_was_put_and_weak_blobs_are_not():
    points = np.array([[10.5, 20.5], [40.5, 8.5], [30.0, 30.0]])
    heatmaps = gaussian_heatmaps(points, np.array([True, True, False]), 64, 1.5)
    heatmaps[1] *= 0.005  # below the 0.01 threshold
    found, scores = strongest_peaks(heatmaps, 0.01)
    assert np.allclose(found[0], [10.5, 20.5]) and scores[0] == pytest.approx(1.0)
    assert np.isnan(found[1]).all() and np.isnan(found[2]).all() and scores[2] == 0.0


def test_warp_moves_a_pixel_where_transform_points_says():
    image = np.zeros((48, 72, 3), np.uint8)
    image[30, 50] = 255  # the pixel whose centre is (50.5, 30.5)
    rng = np.random.default_rng(3)
    affine = compose(random_affine(rng, 64, 25.0, 0.05, (0.9, 1.1)), input_affine((20.0, 5.0, 48.0, 48.0), 64))
    warped = warp(image, affine, 64)
    row, col = np.unravel_index(np.argmax(warped[..., 0]), warped.shape[:2])
    expected = transform_points(affine, [[50.5, 30.5]])[0]
    assert np.hypot(col + 0.5 - expected[0], row + 0.5 - expected[1]) < 1.0
    assert np.allclose(transform_points(invert(affine), [expected]), [[50.5, 30.5]])
