"""Painters: a texture description -> a square RGB atlas (the paper's text-to-image step).

:class:`ProceduralPainter` is the offline default (numpy, milliseconds). :class:`DiffusersPainter` runs a local
diffusers text-to-image checkpoint (the paper used SDXL); :class:`OpenAIImagesPainter` calls an
OpenAI-compatible images endpoint. The model painters use the generated image as the whole atlas, as the
paper does; the judge's seam criterion is what favours images that happen to match across the seams.
"""

from __future__ import annotations

import base64
import binascii
import io
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
from PIL import Image, ImageDraw, ImageFont, UnidentifiedImageError
from scipy.ndimage import uniform_filter1d

from .lexicon import COLOURS, DIRECTIONS, MOTIFS, PATTERNS, SCALE_RANGE_M, hex_to_rgb, parse_prompt, stable_hash
from .openai_compat import EndpointConfig, call
from .types import ProviderError, TextureDescription

# Garment metres across the atlas height, and across each half's width (the mesh scales both layers by the
# garment's larger extent: 0.7-1.2 m for the packaged templates). Pattern periods in pixels follow from it:
# vertically size_px / ATLAS_SPAN_M pixels per metre, horizontally half that (a half is size_px / 2 wide).
ATLAS_SPAN_M = 1.0
# How much of each half's width a garment uses (u-extent / 0.5; garments taller than wide leave a margin). The
# back half is painted as the front mirrored about this width's centre, so the pattern meets itself at the side
# seams. Means over the packaged templates; trousers vary 0.25-0.34 and vests 0.32-0.38 with the keypoints.
HALF_WIDTH_U: Mapping[str, float] = MappingProxyType({"tshirt": 0.5, "hoodie": 0.5, "vest": 0.35, "trousers": 0.30})
# Centre of a front print in the atlas (u, v): centre chest (below the neck, between the armpits) of the
# packaged templates' means (t-shirts: short sleeve v 0.75, long sleeve v 0.51); trousers: upper left leg.
PRINT_CENTRE_UV: Mapping[str, tuple[float, float]] = MappingProxyType(
    {"tshirt": (0.25, 0.62), "hoodie": (0.25, 0.50), "vest": (0.17, 0.78), "trousers": (0.08, 0.80)}
)
PRINT_SIZE_RANGE_M = (0.14, 0.28)  # print width on the garment, metres
PRINT_WORDS = ("FOLD", "NORTH", "CAMP", "1987", "WAVE", "ATLAS")


@dataclass(frozen=True)
class Plan:
    """Everything the procedural painter draws, decided from the description alone (not the seed)."""

    pattern: str
    colours: np.ndarray  # (n >= 2, 3) float RGB in [0, 1]: pattern colours, main first
    motif_colour: np.ndarray  # (3,)
    scale_m: float
    direction: str
    motif: str | None
    material: str
    category: str
    detail_seed: int  # duty, plaid sett, print size and word


def _shade(rgb: np.ndarray, amount: float) -> np.ndarray:
    """Towards white (amount > 0) or black (amount < 0)."""
    return rgb + (1.0 - rgb) * amount if amount > 0 else rgb * (1.0 + amount)


def _luminance(rgb: np.ndarray) -> np.ndarray:
    return rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722


def plan(description: TextureDescription) -> Plan:
    """The structured choices for ``description``.

    Structured fields are used as given. A free-text description (``pattern="free"``, an LLM's) is read with
    :func:`~stages.texturing.lexicon.parse_prompt`: colour names in order of mention (main first, the last one
    for a print), pattern, material, motif and direction words; no pattern word means solid, no material word
    cotton. What the text leaves open (colours when none is named, scale, direction, an unnamed print's shape)
    is drawn from a hash of the text, so one prompt always gives one texture. A structured description's
    missing palette is read from its prompt the same way, and so is the direction of stripes and gradients
    for every description (no field holds it; the grammar's prompts name it).
    """
    parsed = parse_prompt(description.prompt)
    detail = stable_hash(description.to_json())
    rng = np.random.default_rng([stable_hash(description.prompt), 7])
    free = description.pattern == "free"
    pattern = (parsed.pattern or "solid") if free else description.pattern
    if pattern not in PATTERNS:
        raise ValueError(f"unknown pattern {pattern!r}; expected one of {PATTERNS} or 'free'")
    hexes = list(description.palette) or [COLOURS[c] for c in parsed.colours]
    if not hexes:
        specific = [name for name in COLOURS if " " in name or name in ("navy", "khaki", "olive", "teal", "rust")]
        hexes = [COLOURS[specific[int(rng.integers(len(specific)))]]]
    rgb = [hex_to_rgb(h) for h in hexes]
    main = rgb[0]
    second = rgb[1] if len(rgb) > 1 else _shade(main, 0.45 if _luminance(main) < 0.5 else -0.45)
    motif = description.motif
    if free and parsed.motif is not None:
        motif = parsed.motif or [m for m in MOTIFS if m != "band"][int(rng.integers(len(MOTIFS) - 1))]
    if motif is not None and motif not in MOTIFS:
        motif = MOTIFS[detail % len(MOTIFS)]  # an LLM's own motif word: keep a print, of a known shape
    motif_colour = rgb[-1] if len(rgb) > 1 else np.full(3, 0.95 if _luminance(main) < 0.5 else 0.15, np.float32)
    colours = rgb if pattern == "plaid" and len(rgb) > 2 else [main, second]
    lo, hi = SCALE_RANGE_M.get(pattern, (0.02, 0.05))
    scale = description.scale_m or float(np.exp(rng.uniform(math.log(lo), math.log(hi))))
    direction = parsed.direction or DIRECTIONS[int(rng.integers(2))]  # horizontal or vertical
    material = (parsed.material or "cotton") if free else description.material
    return Plan(
        pattern=pattern,
        colours=np.array(colours, dtype=np.float32),
        motif_colour=np.asarray(motif_colour, dtype=np.float32),
        scale_m=float(scale),
        direction=direction,
        motif=motif,
        material=material,
        category=description.category,
        detail_seed=detail,
    )


class _Grid:
    """Garment coordinates of every atlas pixel: x (mirrored onto the back) per column, y per row, metres."""

    def __init__(self, size: int, category: str):
        self.size = size
        u = (np.arange(size) + 0.5) / size
        v = 1.0 - (np.arange(size) + 0.5) / size
        self.front = u < 0.5  # (W,)
        width = HALF_WIDTH_U.get(category, 0.5)
        self.x_u = np.where(self.front, u, width - (u - 0.5))  # front u; back mirrored about the used width
        self.x = (self.x_u * 2.0 * ATLAS_SPAN_M).astype(np.float32)[None, :]  # (1, W)
        self.y = (v * ATLAS_SPAN_M).astype(np.float32)[:, None]  # (H, 1)
        self.v = v.astype(np.float32)[:, None]
        self.width_u = width
        # The front pixel each column shows (itself on the front): indexing a random field's columns with it
        # makes the field continue across the seams like the patterns do.
        self.source_col = np.clip(np.round(self.x_u * size - 0.5), 0, size - 1).astype(np.int64)
        self.px_y = ATLAS_SPAN_M / size  # metres per pixel, vertically
        self.px_x = 2.0 * self.px_y  # and horizontally


def _band(t: np.ndarray, width: float, aa: float) -> np.ndarray:
    """Coverage of the band [0, width) of the unit period at phase ``t``, edges antialiased over ``aa``."""
    d = np.abs((t - width / 2 + 0.5) % 1.0 - 0.5)
    return np.clip((width / 2 - d) / max(aa, 1e-6) + 0.5, 0.0, 1.0)


def _mix(a: np.ndarray, b: np.ndarray, m: np.ndarray) -> np.ndarray:
    return a + (b - a) * m[..., None]


def _pattern(p: Plan, g: _Grid, noise: np.random.Generator) -> np.ndarray:
    """(H, W, 3) float32 base colours of ``p.pattern``."""
    c0, c1 = p.colours[0], p.colours[1]
    s, detail = p.scale_m, np.random.default_rng([p.detail_seed, 1])
    shape = (g.size, g.size)
    if p.pattern == "solid":
        return np.broadcast_to(c0, (*shape, 3)).astype(np.float32)
    if p.pattern == "stripes":
        duty = detail.uniform(0.2, 0.5)
        phase, aa = {
            "horizontal": (g.y, g.px_y),
            "vertical": (g.x, g.px_x),
            "diagonal": ((g.x + g.y) / math.sqrt(2.0), 1.5 * g.px_y),
        }[p.direction]
        m = _band(phase / s % 1.0, duty, aa / s)
        return _mix(c0, c1, np.broadcast_to(m, shape))
    if p.pattern == "checks":  # gingham: two half-opacity stripe sets
        m = 0.5 * (_band(g.x / s % 1.0, 0.5, g.px_x / s) + _band(g.y / s % 1.0, 0.5, g.px_y / s))
        return _mix(c0, c1, m)
    if p.pattern == "plaid":  # a tartan sett, the same for warp and weft, woven as a 2/2 twill
        n = int(detail.integers(4, 8))
        widths = detail.dirichlet(np.full(n, 1.5))
        edges = np.cumsum(widths)[:-1]
        idx = detail.integers(0, len(p.colours), n)
        idx[int(np.argmax(widths))] = 0  # the main colour is the widest band
        warp = p.colours[idx[np.searchsorted(edges, g.x[0] / s % 1.0)]]  # (W, 3)
        weft = p.colours[idx[np.searchsorted(edges, g.y[:, 0] / s % 1.0)]]  # (H, 3)
        i, j = np.ogrid[: g.size, : g.size]
        twill = ((i + j) % 4) < 2
        return np.where(twill[..., None], warp[None, :, :], weft[:, None, :]).astype(np.float32)
    if p.pattern == "dots":  # half-drop grid
        radius = s * detail.uniform(0.18, 0.32)
        row = np.floor(g.y / s)
        dx = ((g.x / s + 0.5 * (row % 2)) % 1.0 - 0.5) * s
        dy = ((g.y / s) % 1.0 - 0.5) * s
        m = np.clip((radius - np.hypot(dx, dy)) / (1.5 * g.px_y) + 0.5, 0.0, 1.0)
        return _mix(c0, c1, m)
    if p.pattern == "heather":  # fibres: noise streaked along the courses, thresholded into flecks
        length = max(2, round(s / g.px_x))
        fibres = _streaks(noise, shape, length, axis=1)[:, g.source_col]
        return _mix(c0, c1, 0.8 * np.clip((fibres - 0.4) / 1.2, 0.0, 1.0))
    # gradient: "vertical" varies bottom to top, "horizontal" left to right (mirrored on the back)
    t = np.broadcast_to(g.v if p.direction != "horizontal" else (g.x_u / g.width_u)[None, :], shape)
    t = np.clip(t, 0.0, 1.0)
    return _mix(c0, c1, (t * t * (3.0 - 2.0 * t)).astype(np.float32))


def _noise(rng: np.random.Generator, shape: tuple[int, int]) -> np.ndarray:
    """Zero-mean, unit-variance white noise (uniform: a fifth of the cost of Gaussian, and looks the same)."""
    return (rng.random(shape, dtype=np.float32) - np.float32(0.5)) * np.float32(math.sqrt(12.0))


def _streaks(rng: np.random.Generator, shape: tuple[int, int], length: int, axis: int) -> np.ndarray:
    """Unit-variance noise correlated over ``length`` pixels along ``axis`` (fibres, slubs, warp threads)."""
    white = _noise(rng, shape)
    return uniform_filter1d(white, size=length, axis=axis, mode="wrap") * math.sqrt(length)


def _periodic(index: np.ndarray, period: float) -> np.ndarray:
    """cos(2 pi index / period) as float32 (index is a row or a column: broadcasting keeps it cheap)."""
    return np.cos(2 * np.pi * index / period).astype(np.float32)


def _twill(size: int, period: int, right_hand: bool) -> np.ndarray:
    """Diagonal ribs cos(2 pi (i -/+ j) / period), tiled from one period (no per-pixel trigonometry)."""
    k = np.arange(period)
    tile = _periodic((k[:, None] - k[None, :]) if right_hand else (k[:, None] + k[None, :]), period)
    reps = -(-size // period)
    return np.tile(tile, (reps, reps))[:size, :size]


def _blur(field: np.ndarray, size: int) -> np.ndarray:
    """A separable box blur (two passes of it are close to a Gaussian, at a fraction of the cost)."""
    return uniform_filter1d(uniform_filter1d(field, size, axis=0, mode="wrap"), size, axis=1, mode="wrap")


def _material(material: str, g: _Grid, rng: np.random.Generator) -> np.ndarray:
    """(H, W) float32 luminance multiplier around 1: the weave or knit of ``material`` plus fibre noise."""
    shape = (g.size, g.size)
    i, j = np.ogrid[: g.size, : g.size]
    fine = _noise(rng, shape)
    plain = 0.5 * (_periodic(i, 3.0) + _periodic(j, 3.0))  # a 3-pixel plain weave
    if material == "denim":  # right-hand twill, warp slubs, white weft showing through
        return 1 + 0.05 * _twill(g.size, 6, True) + 0.035 * _streaks(rng, shape, 24, axis=0) + 0.03 * fine
    if material == "wool":
        return 1 + 0.03 * _twill(g.size, 4, False) + 0.3 * _blur(fine, 3)
    if material == "knit":  # ribs (columns about 4 mm apart) and stitch rows
        rib = _periodic(j, max(3.0, 0.004 / g.px_x))
        rows = _periodic(i, max(3.0, 0.003 / g.px_y))
        return 1 + 0.05 * rib + 0.015 * rows + 0.02 * fine
    if material == "fleece":  # soft fuzz
        return 1 + 0.5 * _blur(_blur(fine, 3), 3) + 0.01 * fine
    if material == "linen":  # slubs in both directions
        slubs = _streaks(rng, shape, 16, axis=1) + _streaks(rng, shape, 16, axis=0)
        return 1 + 0.025 * slubs + 0.02 * plain + 0.02 * fine
    amplitude = np.float32(0.01 if material == "polyester" else 0.02)  # cotton and anything unknown: plain weave
    return 1 + amplitude * plain + amplitude * fine


def motif_mask(motif: str, width_px: int, height_px: int, detail_seed: int) -> np.ndarray:
    """(height_px, width_px) coverage in [0, 1] of a print, upright as seen from the front (row 0 on top)."""
    if motif == "band":
        return np.ones((height_px, width_px), dtype=np.float32)
    side = 4 * max(height_px, 8)  # drawn isotropically and supersampled, then squeezed to the atlas box
    if motif == "text":
        word = PRINT_WORDS[detail_seed % len(PRINT_WORDS)]
        font = ImageFont.load_default(size=side)
        left, top, right, bottom = font.getbbox(word)
        canvas = Image.new("L", (right - left, bottom - top), 0)
        ImageDraw.Draw(canvas).text((-left, -top), word, fill=255, font=font)
    else:
        canvas = Image.new("L", (side, side), 0)
        draw = ImageDraw.Draw(canvas)
        if motif in ("circle", "ring"):
            draw.ellipse((0, 0, side - 1, side - 1), fill=255)
            if motif == "ring":
                inset = side * 0.18
                draw.ellipse((inset, inset, side - 1 - inset, side - 1 - inset), fill=0)
        else:  # star: five points, one straight up
            angles = np.pi / 2 + np.arange(10) * np.pi / 5
            radii = np.where(np.arange(10) % 2 == 0, 0.5, 0.2) * side
            centre = side / 2
            draw.polygon([(centre + r * np.cos(a), centre - r * np.sin(a)) for r, a in zip(radii, angles)], fill=255)
    small = canvas.resize((max(1, width_px), max(1, height_px)), Image.Resampling.BOX)
    return np.asarray(small, dtype=np.float32) / 255.0


def _apply_motif(rgb: np.ndarray, p: Plan, g: _Grid) -> None:
    """Blend the print into the front half in place (never onto the back)."""
    detail = np.random.default_rng([p.detail_seed, 2])
    size_m = float(np.exp(detail.uniform(*np.log(PRINT_SIZE_RANGE_M))))
    cu, cv = PRINT_CENTRE_UV.get(p.category, PRINT_CENTRE_UV["tshirt"])
    if p.motif == "band":
        w_px, h_px = round(g.width_u * g.size), max(1, round(detail.uniform(0.03, 0.07) / g.px_y))
        cu = g.width_u / 2
    else:
        aspect = 0.3 if p.motif == "text" else 1.0  # height / width on the garment
        w_px, h_px = max(1, round(size_m / g.px_x)), max(1, round(size_m * aspect / g.px_y))
    mask = motif_mask(p.motif, w_px, h_px, p.detail_seed)
    top, left = round((1.0 - cv) * g.size - h_px / 2), round(cu * g.size - w_px / 2)
    half = g.size // 2
    r0, r1, c0, c1 = max(top, 0), min(top + h_px, g.size), max(left, 0), min(left + w_px, half)
    if r1 <= r0 or c1 <= c0:
        return
    m = mask[r0 - top : r1 - top, c0 - left : c1 - left]
    region = rgb[r0:r1, c0:c1]
    region += (p.motif_colour - region) * m[..., None]


class ProceduralPainter:
    """Paints the atlas from the structured description with numpy, in milliseconds (``foldnet bench paint``).

    Patterns: solid, stripes (horizontal/vertical/diagonal), gingham checks, tartan plaid (twill-woven sett),
    half-drop dots, heather (streaked fibre flecks), vertical/horizontal gradients; a print (circle, ring,
    star, band, text) on the front's centre chest only; the material's weave or knit as luminance noise over
    everything. Pattern coordinates are garment metres (``ATLAS_SPAN_M``); the back half is the front mirrored
    (``HALF_WIDTH_U``), so patterns continue across the side and shoulder seams. The description decides what
    is drawn (see :func:`plan`), the seed only the fibre noise.
    """

    name = "procedural-1"

    def paint(self, description: TextureDescription, seed: int, size_px: int) -> Image.Image:
        if size_px < 8:
            raise ValueError(f"size_px {size_px} is below 8")
        p = plan(description)
        grid = _Grid(size_px, p.category)
        noise = np.random.default_rng([seed, p.detail_seed, size_px])
        rgb = np.array(_pattern(p, grid, noise), dtype=np.float32)
        if p.motif is not None:
            _apply_motif(rgb, p, grid)
        rgb *= _material(p.material, grid, noise)[..., None]
        return Image.fromarray((np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8), "RGB")


TEXTURE_PREFIX = "Seamless flat fabric texture swatch, top-down, evenly lit, filling the whole frame. "
NEGATIVE_PROMPT = "person, mannequin, garment outline, folds, background, shadow, watermark, frame"


def texture_prompt(description: TextureDescription) -> str:
    """The text a text-to-image model receives: the description, asked for as a flat swatch."""
    return TEXTURE_PREFIX + description.prompt


def _square(image: Image.Image, size_px: int) -> Image.Image:
    return image.convert("RGB").resize((size_px, size_px), Image.Resampling.LANCZOS)


class DiffusersPainter:
    """A local diffusers text-to-image checkpoint (a ``save_pretrained`` folder; nothing is downloaded).

    The pipeline loads on first use (``AutoPipelineForText2Image``, ``local_files_only``) and stays on the
    instance; a ``torch.Generator`` seeded per call makes the image a function of (prompt, seed, settings).
    """

    def __init__(
        self,
        checkpoint_path: str | Path,
        num_inference_steps: int = 30,
        guidance_scale: float = 7.0,
        device: str = "cpu",
        resolution_px: int | None = None,  # generation size; None: the checkpoint's own
        negative_prompt: str | None = NEGATIVE_PROMPT,
    ):
        self.checkpoint_path = Path(checkpoint_path)
        self.num_inference_steps = num_inference_steps
        self.guidance_scale = guidance_scale
        self.device = device
        self.resolution_px = resolution_px
        self.negative_prompt = negative_prompt
        self.name = f"diffusers:{self.checkpoint_path.name}"
        self._pipeline: Any = None

    def _load(self) -> Any:
        if not (self.checkpoint_path / "model_index.json").is_file():
            raise FileNotFoundError(
                f"diffusers checkpoint not found: {self.checkpoint_path} (expected a folder with model_index.json, "
                "as written by save_pretrained)"
            )
        from diffusers import AutoPipelineForText2Image

        pipeline = AutoPipelineForText2Image.from_pretrained(self.checkpoint_path, local_files_only=True)
        pipeline = pipeline.to(self.device)
        pipeline.set_progress_bar_config(disable=True)
        return pipeline

    def paint(self, description: TextureDescription, seed: int, size_px: int) -> Image.Image:
        import torch

        if self._pipeline is None:
            self._pipeline = self._load()
        extra = {"height": self.resolution_px, "width": self.resolution_px} if self.resolution_px else {}
        try:
            result = self._pipeline(
                prompt=texture_prompt(description),
                negative_prompt=self.negative_prompt,
                num_inference_steps=self.num_inference_steps,
                guidance_scale=self.guidance_scale,
                generator=torch.Generator(device=self.device).manual_seed(seed),
                output_type="pil",
                **extra,
            )
        except RuntimeError as error:  # torch failures (out of memory...) fail this item, not the run
            raise ProviderError(self.name, f"generation failed: {error}") from error
        return _square(result.images[0], size_px)


class OpenAIImagesPainter:
    """An OpenAI-compatible images endpoint (``images.generate``), base64 PNG replies.

    ``response_format=None`` omits the parameter (gpt-image models always answer base64 and refuse it). The
    endpoint has no seed, so a remote image is not reproducible; the manifest records it as painted.
    """

    def __init__(
        self, endpoint: EndpointConfig, image_size: str = "1024x1024", response_format: str | None = "b64_json"
    ):
        self.endpoint = endpoint
        self.image_size = image_size
        self.response_format = response_format
        self.name = f"openai-images:{endpoint.model}"

    def paint(self, description: TextureDescription, seed: int, size_px: int) -> Image.Image:
        extra = {"response_format": self.response_format} if self.response_format else {}
        reply = call(
            self.endpoint,
            self.name,
            lambda client: client.images.generate(
                model=self.endpoint.model, prompt=texture_prompt(description), n=1, size=self.image_size, **extra
            ),
        )
        encoded = reply.data[0].b64_json if reply.data else None
        if not encoded:
            raise ProviderError(self.name, "the reply holds no base64 image (data[0].b64_json)")
        try:
            image = Image.open(io.BytesIO(base64.b64decode(encoded, validate=True)))
            image.load()
        except (binascii.Error, ValueError, OSError, UnidentifiedImageError) as error:
            raise ProviderError(self.name, f"the reply's image cannot be decoded: {type(error).__name__}") from None
        return _square(image, size_px)
