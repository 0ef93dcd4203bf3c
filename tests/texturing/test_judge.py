"""The heuristic judge's criteria, the no-filter ablation and the pick."""

import numpy as np
import pytest
from PIL import Image

from stages.garments.keypoints import Category
from stages.texturing.describe import GrammarDescriber
from stages.texturing.judge import (
    NEUTRAL_SCORE,
    WEIGHTS,
    HeuristicJudge,
    MeshSamples,
    NoFilterJudge,
    is_filtering,
    select_candidate,
)
from stages.texturing.paint import ProceduralPainter
from stages.texturing.types import CandidateView, JudgeContext, TextureDescription

JUDGE = HeuristicJudge()
DESCRIPTION = TextureDescription(category="tshirt", prompt="test")
TABLE = (128, 110, 90)


def view(atlas: Image.Image, garment_rgb=None, background=TABLE, mask: np.ndarray | None = None) -> CandidateView:
    """A stand-in render: the garment as one flat patch of its atlas's mean colour on a plain table."""
    if mask is None:
        mask = np.zeros((90, 120), bool)
        mask[20:70, 30:90] = True
    if garment_rgb is None:
        garment_rgb = np.asarray(atlas.convert("RGB").resize((1, 1), Image.Resampling.BOX)).reshape(3)
    render = np.empty((*mask.shape, 3), np.uint8)
    render[:] = background
    render[mask] = garment_rgb
    return CandidateView(atlas, Image.fromarray(render), mask, DESCRIPTION)


def flat(colour, size=128) -> Image.Image:
    return Image.new("RGB", (size, size), colour)


@pytest.fixture(scope="module")
def context(tshirt_mesh):
    return JudgeContext(mesh=tshirt_mesh, category="tshirt")


@pytest.fixture(scope="module")
def samples(tshirt_mesh):
    return MeshSamples.of(tshirt_mesh)


def test_seam_samples_pair_the_layers(tshirt_mesh, samples):
    assert len(samples.seam_front_uv) > 20 and samples.seam_front_uv.shape == samples.seam_back_uv.shape
    assert (samples.seam_front_uv[:, 0] <= 0.5).all() and (samples.seam_back_uv[:, 0] >= 0.5).all()
    # Mirrored atlas of a left-right symmetric garment: the back copy sits at u' = 1 - u.
    assert np.allclose(samples.seam_back_uv[:, 0], 1 - samples.seam_front_uv[:, 0], atol=1e-3)
    assert np.allclose(samples.seam_back_uv[:, 1], samples.seam_front_uv[:, 1])


def test_halves_of_different_colours_break_the_seams(samples, context):
    split = np.zeros((128, 128, 3), np.uint8)
    split[:, :64] = (31, 42, 68)
    split[:, 64:] = (200, 170, 60)
    split_view, uniform_view = view(Image.fromarray(split)), view(flat((31, 42, 68)))
    assert JUDGE.criteria(split_view, samples)["seam"] < 10
    assert JUDGE.criteria(uniform_view, samples)["seam"] > 95
    split_score, uniform_score = JUDGE.score([split_view, uniform_view], context)
    assert split_score < uniform_score


def test_neon_is_less_plausible_than_cotton(samples, context):
    neon, navy, black, white = (view(flat(c)) for c in ((57, 255, 20), (31, 42, 68), (0, 0, 0), (255, 255, 255)))
    assert JUDGE.criteria(neon, samples)["colour"] < 20 and JUDGE.criteria(navy, samples)["colour"] > 95
    assert JUDGE.criteria(black, samples)["colour"] < 10 and JUDGE.criteria(white, samples)["colour"] < 10
    assert JUDGE.score([neon], context)[0] < JUDGE.score([navy], context)[0]


def test_contrast_with_the_table(samples):
    same = view(flat(TABLE))
    distinct = view(flat((31, 42, 68)))
    assert JUDGE.criteria(same, samples)["contrast"] < 5 and JUDGE.criteria(distinct, samples)["contrast"] > 90
    assert JUDGE.criteria(view(flat(TABLE), mask=np.zeros((90, 120), bool)), samples)["contrast"] == 0
    assert JUDGE.criteria(view(flat(TABLE), mask=np.ones((90, 120), bool)), samples)["contrast"] == NEUTRAL_SCORE
    with pytest.raises(ValueError, match="mask shape"):
        JUDGE.criteria(CandidateView(flat(TABLE), flat(TABLE), np.ones((4, 4), bool), DESCRIPTION), samples)


def test_blank_atlas_regions_lower_coverage(samples):
    half_blank = np.full((128, 128, 3), 255, np.uint8)
    half_blank[64:] = (31, 42, 68)  # the top half (v > 0.5) left white
    blank = JUDGE.criteria(view(Image.fromarray(half_blank), garment_rgb=(31, 42, 68)), samples)["coverage"]
    assert blank < 75 and JUDGE.criteria(view(flat((31, 42, 68))), samples)["coverage"] == 100


def test_scores_are_in_range_and_deterministic(context):
    rng = np.random.default_rng(0)
    grammar, painter = GrammarDescriber(), ProceduralPainter()
    atlases = [painter.paint(grammar.describe(Category.TSHIRT, s), s, 256) for s in range(4)]
    atlases.append(Image.fromarray(rng.integers(0, 256, (256, 256, 3), dtype=np.uint8)))
    views = [view(a) for a in atlases]
    scores = JUDGE.score(views, context)
    assert scores == JUDGE.score(views, context)
    assert len(scores) == len(views) and all(0 <= s <= 100 for s in scores)
    assert min(scores[:4]) > scores[4]  # grammar textures beat noise
    criteria = JUDGE.criteria(views[0], MeshSamples.of(context.mesh))
    assert HeuristicJudge.total(criteria) == pytest.approx(scores[0]) and set(criteria) == set(WEIGHTS)


def test_no_filter_judge_ties_everything_and_says_so(context):
    views = [view(flat(c)) for c in ((57, 255, 20), (31, 42, 68), (128, 110, 90))]
    judge = NoFilterJudge()
    assert judge.name == "none-random" and judge.score(views, context) == [NEUTRAL_SCORE] * 3
    assert not is_filtering(judge) and is_filtering(JUDGE)
    picks = [select_candidate(judge.score(views, context), seed) for seed in range(300)]
    assert set(picks) == {0, 1, 2} and max(np.bincount(picks)) < 130
    assert picks == [select_candidate([50.0] * 3, seed) for seed in range(300)]


def test_select_candidate_takes_the_best():
    assert all(select_candidate([10, 90, 40], seed) == 1 for seed in range(20))
    assert {select_candidate([90, 10, 90], seed) for seed in range(50)} == {0, 2}
    with pytest.raises(ValueError):
        select_candidate([], 0)
