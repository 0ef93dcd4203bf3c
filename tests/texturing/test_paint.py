"""The procedural painter: each pattern draws what it says, at the scale it says, prints on the front only."""

import numpy as np
import pytest

from stages.texturing.judge import HeuristicJudge, MeshSamples
from stages.texturing.lexicon import COLOURS, MOTIFS, PATTERNS, hex_to_rgb
from stages.texturing.paint import ATLAS_SPAN_M, PRINT_CENTRE_UV, ProceduralPainter, motif_mask, plan
from stages.texturing.types import CandidateView, TextureDescription

SIZE = 256
NAVY, WHITE, RED = "#1f2a44", "#f0ede6", "#a8282c"
PAINTER = ProceduralPainter()


def describe(pattern: str, prompt: str = "test", palette=(NAVY, WHITE), **fields) -> TextureDescription:
    fields = {"scale_m": 0.04, "material": "polyester", **fields}  # polyester: the least weave noise
    return TextureDescription(category="tshirt", prompt=prompt, pattern=pattern, palette=palette, **fields)


def rgb(description: TextureDescription, seed: int = 0, size: int = SIZE) -> np.ndarray:
    return np.asarray(PAINTER.paint(description, seed, size), dtype=np.float64) / 255.0


def luminance(image: np.ndarray) -> np.ndarray:
    return image @ np.array([0.2126, 0.7152, 0.0722])


def period_px(signal: np.ndarray) -> tuple[float, float]:
    """Dominant period of a 1-D signal, in samples, and the share of the spectrum's power at it."""
    power = np.abs(np.fft.rfft(signal - signal.mean()))[1:] ** 2
    k = int(np.argmax(power)) + 1
    return len(signal) / k, float(power[k - 1] / max(power.sum(), 1e-12))


def front(image: np.ndarray) -> np.ndarray:
    return image[:, : image.shape[1] // 2]


def test_deterministic_and_seed_only_moves_the_noise():
    d = describe("stripes", "horizontal", material="denim")
    a, b, c = (PAINTER.paint(d, seed, SIZE).tobytes() for seed in (1, 1, 2))
    assert a == b and a != c
    assert abs(rgb(d, 1).mean() - rgb(d, 2).mean()) < 2 / 255


@pytest.mark.parametrize("size", [64, 101, 512])
@pytest.mark.parametrize("pattern", PATTERNS)
def test_sizes_and_mode(pattern, size):
    image = PAINTER.paint(describe(pattern, palette=(NAVY, WHITE, RED)), 0, size)
    assert (image.size, image.mode) == ((size, size), "RGB")


def test_solid_is_flat_and_the_palette_colour():
    image = rgb(describe("solid"))
    assert luminance(image).std() < 0.02
    assert np.abs(image.reshape(-1, 3).mean(axis=0) - hex_to_rgb(NAVY)).max() < 3 / 255


def test_horizontal_stripes_vary_along_rows_at_the_scale():
    lum = front(luminance(rgb(describe("stripes", "horizontal stripes"))))
    period, share = period_px(lum.mean(axis=1))
    assert period == pytest.approx(0.04 * SIZE / ATLAS_SPAN_M, rel=0.1) and share > 0.3
    assert lum.mean(axis=0).std() < 0.1 * lum.mean(axis=1).std()


def test_vertical_stripes_vary_along_columns_at_the_scale():
    lum = front(luminance(rgb(describe("stripes", "vertical stripes", scale_m=0.08))))
    period, share = period_px(lum.mean(axis=0))
    assert period == pytest.approx(0.08 * SIZE / (2 * ATLAS_SPAN_M), rel=0.1) and share > 0.3  # half as many px/m
    assert lum.mean(axis=1).std() < 0.1 * lum.mean(axis=0).std()


def test_diagonal_stripes_vary_along_neither_axis_alone():
    lum = front(luminance(rgb(describe("stripes", "diagonal stripes"))))
    assert lum.std() > 0.2
    assert lum.mean(axis=0).std() < 0.2 * lum.std() and lum.mean(axis=1).std() < 0.2 * lum.std()


def test_checks_are_periodic_both_ways():
    lum = front(luminance(rgb(describe("checks"))))
    assert period_px(lum.mean(axis=1))[0] == pytest.approx(0.04 * SIZE, rel=0.1)
    assert period_px(lum.mean(axis=0))[0] == pytest.approx(0.04 * SIZE / 2, rel=0.1)
    # gingham: a third tone where the two stripe sets cross
    tones = np.histogram(lum, bins=12, range=(0, 1))[0] / lum.size
    assert (tones > 0.05).sum() >= 3


def test_plaid_weaves_every_palette_colour():
    image = rgb(describe("plaid", palette=(NAVY, WHITE, RED), scale_m=0.12))
    for colour in (NAVY, WHITE, RED):
        share = (np.linalg.norm(image - hex_to_rgb(colour), axis=-1) < 0.1).mean()
        assert share > 0.03, colour


def test_dots_cover_a_fraction_at_the_spacing():
    image = rgb(describe("dots"))
    share = (np.linalg.norm(image - hex_to_rgb(WHITE), axis=-1) < 0.2).mean()
    assert 0.05 < share < 0.4
    assert period_px(front(luminance(image)).mean(axis=1))[0] == pytest.approx(0.04 * SIZE, rel=0.1)


def test_heather_is_fine_grained_but_even():
    lum = luminance(rgb(describe("heather", palette=(NAVY, "#8a8a88"), scale_m=0.006)))
    blocks = lum.reshape(SIZE // 16, 16, SIZE // 16, 16).mean(axis=(1, 3))
    assert lum.std() > 0.02 and blocks.std() < lum.std() / 3


def test_gradients_run_the_way_they_say():
    vertical = front(luminance(rgb(describe("gradient", "vertical gradient", material="polyester"))))
    assert np.corrcoef(vertical.mean(axis=1), np.arange(SIZE))[0, 1] < -0.95  # light (white) at the top
    horizontal = front(luminance(rgb(describe("gradient", "horizontal gradient"))))
    assert np.corrcoef(horizontal.mean(axis=0), np.arange(SIZE // 2))[0, 1] > 0.95


@pytest.mark.parametrize("motif", MOTIFS)
def test_print_lies_on_the_front_chest_only(motif):
    size = 512
    image = rgb(describe("solid", palette=(NAVY, RED), motif=motif), size=size)
    red = (image[..., 0] > 0.4) & (image[..., 1] < 0.3)
    rows, cols = np.nonzero(red)
    assert len(rows) > 100
    assert cols.max() < size // 2  # never on the back
    centre_u, centre_v = PRINT_CENTRE_UV["tshirt"]
    assert abs(cols.mean() / size - centre_u) < 0.05 and abs(1 - rows.mean() / size - centre_v) < 0.05


def test_text_print_reads_left_to_right():
    d = describe("solid", palette=(NAVY, RED), motif="text")
    image = rgb(d, size=512)
    rows, cols = np.nonzero((image[..., 0] > 0.4) & (image[..., 1] < 0.3))
    found = np.zeros((rows.max() - rows.min() + 1, cols.max() - cols.min() + 1), bool)
    found[rows - rows.min(), cols - cols.min()] = True
    expected = motif_mask("text", found.shape[1], found.shape[0], plan(d).detail_seed) > 0.5

    def iou(a, b):
        return (a & b).sum() / (a | b).sum()

    assert iou(found, expected) > 0.45 and iou(found, expected) > iou(found, expected[:, ::-1]) + 0.2


@pytest.mark.parametrize(
    "prompt, check",
    [
        ("A navy blue brushed cotton fabric", lambda c: c[2] > c[0] + 0.05 and c[2] > c[1]),
        ("Deep red wool flannel", lambda c: c[0] > c[1] + 0.2 and c[0] > c[2] + 0.2),
        ("olive green linen", lambda c: c[1] > c[2] + 0.05),
        ("charcoal jersey", lambda c: c.max() < 0.35 and c.max() - c.min() < 0.05),
    ],
)
def test_free_text_colours(prompt, check):
    colour = rgb(TextureDescription(category="hoodie", prompt=prompt)).reshape(-1, 3).mean(axis=0)
    assert check(colour), colour


def test_free_text_patterns_and_prints():
    striped = TextureDescription(category="tshirt", prompt="White and navy vertical pinstripe shirting")
    p = plan(striped)
    assert (p.pattern, p.direction) == ("stripes", "vertical")
    assert np.allclose(p.colours[:2], [hex_to_rgb(COLOURS["white"]), hex_to_rgb(NAVY)])
    assert plan(TextureDescription(category="tshirt", prompt="A grey hoodie with a logo")).motif in MOTIFS
    assert plan(TextureDescription(category="tshirt", prompt="A grey hoodie")).motif is None
    vague = TextureDescription(category="vest", prompt="Something soft and cosy")
    assert plan(vague).pattern == "solid"
    assert PAINTER.paint(vague, 3, 64).tobytes() == PAINTER.paint(vague, 3, 64).tobytes()


def test_unknown_pattern_is_refused():
    with pytest.raises(ValueError, match="unknown pattern 'zigzag'"):
        PAINTER.paint(describe("zigzag"), 0, 32)


@pytest.mark.parametrize("pattern", PATTERNS)
def test_patterns_continue_across_the_seams(pattern, tshirt_mesh):
    texture = PAINTER.paint(describe(pattern, "vertical", palette=(NAVY, WHITE, RED), material="cotton"), 0, 512)
    view = CandidateView(texture, texture, np.ones((512, 512), bool), describe(pattern))
    assert HeuristicJudge().criteria(view, MeshSamples.of(tshirt_mesh))["seam"] > 90
