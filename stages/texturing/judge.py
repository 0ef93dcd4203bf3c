"""Judges: score K candidate textures rendered on one garment (the paper's VLM filter).

:class:`HeuristicJudge` is the offline default, :class:`OpenAIVisionJudge` asks an OpenAI-compatible vision
model as the paper does, and :class:`NoFilterJudge` is the paper's "w/o filter" ablation. The combine step
picks with :func:`select_candidate`, which breaks ties by a seeded draw; with the ablation every score ties,
so the pick is uniformly random, and :func:`is_filtering` tells the combiner (and its manifest) that no
scoring took place.
"""

from __future__ import annotations

import base64
import io
import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np
from PIL import Image
from scipy.ndimage import maximum_filter

from stages.garments.mesh import BACK, FRONT, SEAM, GarmentMesh

from .lexicon import CATEGORY_NOUNS
from .openai_compat import EndpointConfig, call
from .types import CandidateView, JudgeContext, ProviderError

NEUTRAL_SCORE = 50.0


def select_candidate(scores: Sequence[float], seed: int) -> int:
    """Index of the best score; ties (all of them, with :class:`NoFilterJudge`) broken by a seeded draw."""
    if not scores:
        raise ValueError("no candidates to select from")
    values = np.asarray(scores, dtype=float)
    best = np.flatnonzero(values == values.max())
    return int(best[np.random.default_rng(seed).integers(len(best))])


def is_filtering(judge: object) -> bool:
    """False for a judge that does not score (the ablation): its scores are placeholders, not judgements."""
    return bool(getattr(judge, "filters", True))


class NoFilterJudge:
    """The paper's "w/o filter" ablation: every candidate gets ``NEUTRAL_SCORE``, so the pick is random."""

    name = "none-random"
    filters = False

    def score(self, candidates: Sequence[CandidateView], context: JudgeContext) -> list[float]:
        return [NEUTRAL_SCORE] * len(candidates)


# --- heuristic judge ---------------------------------------------------------------------------------------

WEIGHTS: Mapping[str, float] = MappingProxyType({"colour": 0.30, "contrast": 0.20, "seam": 0.30, "coverage": 0.20})
ANALYSIS_PX = 128  # atlases are judged at this size (box-filtered), so weave noise does not count as detail
_BARYCENTRIC = np.array([[1, 1, 1], [4, 1, 1], [1, 4, 1], [1, 1, 4]], dtype=np.float64) / np.array([[3], [6], [6], [6]])


@dataclass(frozen=True)
class MeshSamples:
    """Where a judge looks on one mesh's atlas (at ``ANALYSIS_PX``): the used pixels and the seams' uv pairs."""

    used_pixels: np.ndarray  # (N,) flat indices of atlas pixels under the mesh (4 points inside every face)
    used_cells: np.ndarray  # (N,) 0-63: each used pixel's cell of an 8 x 8 grid over the used area
    seam_front_uv: np.ndarray  # (S, 2): the front copy of every seam vertex
    seam_back_uv: np.ndarray  # (S, 2): its back copy

    @classmethod
    def of(cls, mesh: GarmentMesh) -> MeshSamples:
        # A seam vertex is shared by both layers but has one uv per layer: the corner uv of its front faces and
        # that of its back faces.
        per_layer = []
        for layer in (FRONT, BACK):
            rows = mesh.face_layer == layer
            uv_of = np.full(len(mesh.vertices), -1, dtype=np.int64)
            uv_of[mesh.faces[rows].ravel()] = mesh.face_uv[rows].ravel()
            per_layer.append(uv_of)
        front, back = per_layer
        seam = np.flatnonzero((mesh.vertex_layer == SEAM) & (front >= 0) & (back >= 0))
        corners = mesh.uv[mesh.face_uv].astype(np.float64)  # (F, 3, 2)
        points = np.einsum("kc,fcd->fkd", _BARYCENTRIC, corners).reshape(-1, 2)
        rows, cols = _pixel(points, ANALYSIS_PX)
        pixels = np.unique(rows * ANALYSIS_PX + cols)
        rows, cols = np.divmod(pixels, ANALYSIS_PX)
        cells = [np.clip((x - x.min()) * 8 // max(x.max() - x.min() + 1, 1), 0, 7) for x in (rows, cols)]
        return cls(pixels, cells[0] * 8 + cells[1], mesh.uv[front[seam]].astype(np.float64),
                   mesh.uv[back[seam]].astype(np.float64))  # fmt: skip


def _pixel(uv: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) of the atlas pixels at ``uv`` (row 0 is v = 1)."""
    cols = np.clip((uv[:, 0] * size).astype(np.int64), 0, size - 1)
    rows = np.clip(((1.0 - uv[:, 1]) * size).astype(np.int64), 0, size - 1)
    return rows, cols


def _srgb_to_lab(rgb: np.ndarray) -> np.ndarray:
    """CIE L*a*b* (D65) of sRGB in [0, 1]; differences of ~2 are just visible, ~50 is black against white."""
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    xyz = linear @ np.array([[0.4124, 0.2126, 0.0193], [0.3576, 0.7152, 0.1192], [0.1805, 0.0722, 0.9505]])
    xyz = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 216 / 24389, np.cbrt(xyz), (24389 / 27 * xyz + 16) / 116)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], axis=-1)


def _sample(atlas: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Nearest atlas pixels at ``uv``."""
    rows, cols = _pixel(uv, atlas.shape[0])
    return atlas[rows, cols]


def _channel_extremes(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-row (min, max) of an (N, 3) array (elementwise over columns: much faster than axis=1 reductions)."""
    r, g, b = rgb[:, 0], rgb[:, 1], rgb[:, 2]
    return np.minimum(np.minimum(r, g), b), np.maximum(np.maximum(r, g), b)


def _ramp(x: np.ndarray | float, lo: float, hi: float) -> np.ndarray:
    """0 below ``lo``, 1 above ``hi``, linear between."""
    return np.clip((np.asarray(x, dtype=np.float64) - lo) / (hi - lo), 0.0, 1.0)


class HeuristicJudge:
    """Scores candidates by four documented criteria, each 0-100, combined with ``WEIGHTS``.

    - colour (0.30): colour plausibility on the used UV area. A sample is implausible when neon (HSV
      saturation above 0.8 and value above 0.7, fully so at 0.95 / 0.95) or at an extreme no dyed fabric
      reaches (value below 0.06: pure black; value above 0.97 with saturation below 0.06: pure white).
      Score = 100 x (1 - mean implausibility).
    - contrast (0.20): the garment against its surroundings in the render: CIE76 colour difference between
      the mean L*a*b* of the masked pixels and of a ring around the mask (3% of the image size); 0 -> 0,
      30 or more -> 100. An empty mask scores 0; a mask without surroundings scores ``NEUTRAL_SCORE``.
    - seam (0.30): continuity across the seams: mean colour difference between the atlas at a seam vertex's
      front uv and at its back uv; 0 -> 100, 25 or more -> 0. A mesh without seams scores 100.
    - coverage (0.20): no blank regions and no wildly uneven colouring over the used UV area. The used area's
      bounding box is cut into 8 x 8 cells; a cell is blank when 60% of its samples are pure white (all
      channels above 0.97) or pure black (all below 0.03). Score = 100 x (1 - blank fraction) x (1 - 0.5 x
      unevenness), unevenness rising from 0 to 1 as the spread (std) of the cells' mean L* goes from 15 to 35.

    Atlases are read box-filtered to ``ANALYSIS_PX`` pixels. Deterministic; about a millisecond per candidate
    plus the mesh sampling, done once per call.
    """

    name = "heuristic-1"
    filters = True

    def score(self, candidates: Sequence[CandidateView], context: JudgeContext) -> list[float]:
        samples = MeshSamples.of(context.mesh)
        return [self.total(self.criteria(c, samples)) for c in candidates]

    @staticmethod
    def total(criteria: Mapping[str, float]) -> float:
        return float(sum(WEIGHTS[name] * criteria[name] for name in WEIGHTS))

    def criteria(self, candidate: CandidateView, samples: MeshSamples) -> dict[str, float]:
        """The four criterion scores of one candidate (``samples``: ``MeshSamples.of(context.mesh)``)."""
        atlas = candidate.texture.convert("RGB").resize((ANALYSIS_PX, ANALYSIS_PX), Image.Resampling.BOX)
        atlas_rgb = np.asarray(atlas, dtype=np.float64) / 255.0
        used = atlas_rgb.reshape(-1, 3)[samples.used_pixels]
        return {
            "colour": self._colour(used),
            "contrast": self._contrast(candidate.render, candidate.mask),
            "seam": self._seam(atlas_rgb, samples),
            "coverage": self._coverage(used, samples.used_cells),
        }

    @staticmethod
    def _colour(rgb: np.ndarray) -> float:
        low, value = _channel_extremes(rgb)
        saturation = (value - low) / np.maximum(value, 1e-6)
        neon = _ramp(saturation, 0.8, 0.95) * _ramp(value, 0.7, 0.95)
        extreme = np.maximum(1 - _ramp(value, 0.0, 0.06), _ramp(value, 0.97, 1.0) * (1 - _ramp(saturation, 0.0, 0.06)))
        return float(100.0 * (1.0 - np.maximum(neon, extreme).mean()))

    @staticmethod
    def _contrast(render: Image.Image, mask: np.ndarray) -> float:
        rgb = np.asarray(render.convert("RGB"))  # uint8: only two means are taken, in float
        mask = np.asarray(mask, dtype=bool)
        if mask.shape != rgb.shape[:2]:
            raise ValueError(f"mask shape {mask.shape} differs from the render's {rgb.shape[:2]}")
        if not mask.any():
            return 0.0
        reach = max(2, round(0.03 * max(mask.shape)))
        ring = maximum_filter(mask.astype(np.uint8), size=2 * reach + 1).astype(bool) & ~mask
        if not ring.any():
            return NEUTRAL_SCORE
        garment, surroundings = (_srgb_to_lab(rgb[m].mean(axis=0) / 255.0) for m in (mask, ring))
        difference = np.linalg.norm(garment - surroundings)
        return float(100.0 * _ramp(difference, 0.0, 30.0))

    @staticmethod
    def _seam(atlas: np.ndarray, samples: MeshSamples) -> float:
        if len(samples.seam_front_uv) == 0:
            return 100.0
        front = _srgb_to_lab(_sample(atlas, samples.seam_front_uv))
        back = _srgb_to_lab(_sample(atlas, samples.seam_back_uv))
        return float(100.0 * (1.0 - _ramp(np.linalg.norm(front - back, axis=1).mean(), 0.0, 25.0)))

    @staticmethod
    def _coverage(rgb: np.ndarray, cell: np.ndarray) -> float:
        count = np.bincount(cell, minlength=64)
        occupied = count > 0
        low, high = _channel_extremes(rgb)
        blank = (low > 0.97) | (high < 0.03)
        blank_cells = np.bincount(cell, weights=blank, minlength=64)[occupied] >= 0.6 * count[occupied]
        lightness = _srgb_to_lab(rgb)[:, 0]
        cell_lightness = np.bincount(cell, weights=lightness, minlength=64)[occupied] / count[occupied]
        uneven = float(_ramp(cell_lightness.std(), 15.0, 35.0))
        return float(100.0 * (1.0 - blank_cells.mean()) * (1.0 - 0.5 * uneven))


# --- vision-language model judge ---------------------------------------------------------------------------

VISION_PROMPT = (
    "Below are {k} renders of the same {noun} lying on a table, each wearing a different candidate texture, "
    "numbered 1 to {k}. Score each candidate from 0 to 100 for how realistic a garment texture it is: a "
    "plausible fabric, colours and pattern for a {noun}, looking like one continuous piece of clothing. "
    'Reply with JSON only, exactly {{"scores": [s1, ..., s{k}]}}, one number per candidate in order.'
)
_LINE = re.compile(
    r"^[\s*#>\-]*(?:candidate|image|texture|option)?\s*#?\s*(\d+)\s*\**\s*[:=)\].\-–]\s*\**\s*(-?\d+(?:\.\d+)?)",
    re.IGNORECASE | re.MULTILINE,
)
_FENCE = re.compile(r"```[a-zA-Z]*\s*(.*?)```", re.DOTALL)


def _number(value: Any) -> float | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value.strip())
        except ValueError:
            return None
    if isinstance(value, dict) and "score" in value:
        return _number(value["score"])
    return None


def _from_json(obj: Any) -> dict[int, Any] | None:
    """Candidate number (1-based) -> raw score from a parsed JSON reply, or None if it holds no scores."""
    if isinstance(obj, dict):
        for key in ("scores", "score", "ratings", "results"):
            if key in obj and isinstance(obj[key], (list, dict)):
                return _from_json(obj[key])
        numbered = {int(m.group()): v for k, v in obj.items() if (m := re.search(r"\d+", str(k)))}
        return numbered or None
    if isinstance(obj, list) and obj:
        if all(isinstance(item, dict) for item in obj):
            out = {}
            for position, item in enumerate(obj, start=1):
                index = next((item[k] for k in ("candidate", "id", "index") if k in item), position)
                out[int(index) if _number(index) is not None else position] = item.get("score", item)
            return out
        return {position: item for position, item in enumerate(obj, start=1)}
    return None


def _json_values(text: str) -> list[Any]:
    """Every JSON object or list that starts somewhere in ``text`` (the outermost first)."""
    decoder, values, end = json.JSONDecoder(), [], 0
    for match in re.finditer(r"[\[{]", text):
        if match.start() < end:
            continue
        try:
            value, end = decoder.raw_decode(text, match.start())
        except json.JSONDecodeError:
            continue
        values.append(value)
    return values


def _validate(raw: dict[int, Any], k: int) -> tuple[list[float] | None, str]:
    if sorted(raw) != list(range(1, k + 1)):
        return None, f"scores for candidates {sorted(raw)}, expected 1..{k}"
    scores = []
    for index in range(1, k + 1):
        value = _number(raw[index])
        if value is None or not math.isfinite(value):
            return None, f"candidate {index}: non-numeric score {raw[index]!r}"
        if not 0.0 <= value <= 100.0:
            return None, f"candidate {index}: score {value:g} outside [0, 100]"
        scores.append(value)
    return scores, ""


def parse_scores(text: str, k: int) -> tuple[list[float] | None, str]:
    """``k`` scores in [0, 100] from a model's reply, else (None, why).

    Tried in order, the first complete and valid set wins: JSON inside code fences, JSON anywhere in the text
    (``{"scores": [...]}``, ``{"1": 85, ...}``, ``[85, 70]``, ``[{"candidate": 1, "score": 85}]``), then lines
    like ``Candidate 2: 70`` or ``1: 85``.
    """
    found: list[dict[int, Any]] = []
    for block in [*_FENCE.findall(text), text]:
        found += [raw for raw in map(_from_json, _json_values(block)) if raw]
    lines: dict[int, str] = {}
    for match in _LINE.finditer(text):
        lines.setdefault(int(match.group(1)), match.group(2))
    if lines:
        found.append(lines)
    problems = []
    for raw in found:
        scores, why = _validate(raw, k)
        if scores is not None:
            return scores, ""
        problems.append(why)
    return None, problems[0] if problems else "no scores found in the reply"


def _data_url(image: Image.Image, max_px: int) -> str:
    image = image.convert("RGB")
    image.thumbnail((max_px, max_px), Image.Resampling.LANCZOS)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


class OpenAIVisionJudge:
    """All K renders in one chat request to an OpenAI-compatible vision model, scores parsed from its reply.

    A reply without a complete, in-range set of scores is asked again, up to ``endpoint.max_retries`` more
    times (HTTP failures are retried by the client itself); then :class:`ProviderError`.
    """

    filters = True

    def __init__(self, endpoint: EndpointConfig, max_image_px: int = 512, temperature: float = 0.0):
        self.endpoint = endpoint
        self.max_image_px = max_image_px
        self.temperature = temperature
        self.name = f"openai-vision:{endpoint.model}"

    def score(self, candidates: Sequence[CandidateView], context: JudgeContext) -> list[float]:
        k = len(candidates)
        if k == 0:
            return []
        noun = CATEGORY_NOUNS.get(context.category, context.category)
        content: list[dict[str, Any]] = [{"type": "text", "text": VISION_PROMPT.format(k=k, noun=noun)}]
        for index, candidate in enumerate(candidates, start=1):
            content.append({"type": "text", "text": f"Candidate {index}:"})
            content.append({"type": "image_url", "image_url": {"url": _data_url(candidate.render, self.max_image_px)}})
        messages = [{"role": "user", "content": content}]
        problem, attempts = "", self.endpoint.max_retries + 1
        for _ in range(attempts):
            reply = call(
                self.endpoint,
                self.name,
                lambda client: client.chat.completions.create(
                    model=self.endpoint.model, messages=messages, temperature=self.temperature, max_tokens=300
                ),
            )
            text = (reply.choices[0].message.content or "") if reply.choices else ""
            scores, problem = parse_scores(text, k)
            if scores is not None:
                return scores
        raise ProviderError(self.name, f"no complete set of {k} scores in [0, 100] in {attempts} replies: {problem}")
