"""Combining and filtering for one mesh: K candidate textures, each rendered on the mesh, scored by a judge.

A provider that fails (after its own retries) fails the whole mesh with a :class:`ProviderError`, unless the
providers carry fallbacks: then the failed role is redone by its fallback and the manifest says so.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PIL import Image

from stages.garments.mesh import GarmentMesh
from stages.rendering import Renderer, head_camera

from .describe import GrammarDescriber
from .judge import HeuristicJudge, is_filtering, select_candidate
from .paint import ProceduralPainter
from .types import CandidateView, Describer, Judge, JudgeContext, Painter, ProviderError, TextureDescription


@dataclass(frozen=True)
class TexturingConfig:
    candidates: int = 3  # K textures tried per mesh
    atlas_px: int = 512  # side of the square texture atlas, pixels
    view_width_px: int = 320  # size of the renders the judge sees
    view_height_px: int = 240

    def __post_init__(self) -> None:
        if not 1 <= self.candidates <= 16:
            raise ValueError(f"candidates: {self.candidates} must be in [1, 16]")
        if not 64 <= self.atlas_px <= 4096:
            raise ValueError(f"atlas_px: {self.atlas_px} must be in [64, 4096]")
        if self.view_width_px < 32 or self.view_height_px < 32:
            raise ValueError("view_width_px and view_height_px must be at least 32")


@dataclass(frozen=True)
class Providers:
    """The three roles; a role's fallback (``None``: fail the mesh instead) takes over when it raises."""

    describer: Describer = field(default_factory=GrammarDescriber)
    painter: Painter = field(default_factory=ProceduralPainter)
    judge: Judge = field(default_factory=HeuristicJudge)
    fallback_describer: Describer | None = None
    fallback_painter: Painter | None = None
    fallback_judge: Judge | None = None

    def names(self) -> dict[str, str]:
        """Provider names: part of every candidate set's identity (a different provider is a new artifact)."""
        out = {"describer": self.describer.name, "painter": self.painter.name, "judge": self.judge.name}
        for role in ("describer", "painter", "judge"):
            fallback = getattr(self, f"fallback_{role}")
            if fallback is not None:
                out[f"fallback_{role}"] = fallback.name
        return out

    @classmethod
    def with_offline_fallbacks(cls, describer: Describer, painter: Painter, judge: Judge) -> "Providers":
        return cls(describer, painter, judge, GrammarDescriber(), ProceduralPainter(), HeuristicJudge())


@dataclass(frozen=True)
class CandidateSet:
    descriptions: list[TextureDescription]
    textures: list[Image.Image]
    renders: list[Image.Image]
    scores: list[float]
    chosen: int
    filtered: bool  # False when the judge does not score (the paper's "w/o filter"): the pick was random
    used: dict[str, list[str]]  # role -> provider name per candidate (the judge: one entry), fallbacks included


def _with_fallback(primary, fallback, used: list[str], call):
    """``call(primary)``; on a ProviderError ``call(fallback)`` if there is one. ``used`` gets who answered."""
    try:
        result = call(primary)
        used.append(primary.name)
        return result
    except ProviderError:
        if fallback is None:
            raise
    result = call(fallback)
    used.append(f"fallback:{fallback.name}")
    return result


def candidate_seed(seed: int, index: int) -> int:
    return int(np.random.SeedSequence([seed, index]).generate_state(1)[0])


def resting_on_table(mesh: GarmentMesh) -> np.ndarray:
    """The mesh's rest shape lowered onto the table plane (what the judge looks at)."""
    vertices = mesh.vertices.copy()
    vertices[:, 2] -= vertices[:, 2].min() - 1e-3
    return vertices


def make_candidate_set(
    mesh: GarmentMesh, providers: Providers, config: TexturingConfig, seed: int, renderer: Renderer
) -> CandidateSet:
    """Describe, paint and render K candidates on ``mesh``, score them and choose one (seeded)."""
    used: dict[str, list[str]] = {"describer": [], "painter": [], "judge": []}
    descriptions, textures, renders, views = [], [], [], []
    vertices = resting_on_table(mesh)
    renderer.set_garment(mesh, None)
    for k in range(config.candidates):
        s = candidate_seed(seed, k)
        description = _with_fallback(
            providers.describer, providers.fallback_describer, used["describer"],
            lambda d: d.describe(mesh.category, s),
        )  # fmt: skip
        texture = _with_fallback(
            providers.painter, providers.fallback_painter, used["painter"],
            lambda p: p.paint(description, s, config.atlas_px),
        )  # fmt: skip
        renderer.set_texture(texture)
        frame = renderer.render(vertices, depth=False)
        render = Image.fromarray(frame.rgb)
        descriptions.append(description)
        textures.append(texture)
        renders.append(render)
        views.append(CandidateView(texture=texture, render=render, mask=frame.mask, description=description))
    context = JudgeContext(mesh=mesh, category=mesh.category)

    def scores_of(judge: Judge) -> list[float]:
        scores = [float(x) for x in judge.score(views, context)]
        if len(scores) != len(views) or not all(0.0 <= x <= 100.0 for x in scores):
            raise ProviderError(judge.name, f"returned {scores} for {len(views)} candidates (want one in [0, 100] each)")
        return scores

    scores = _with_fallback(providers.judge, providers.fallback_judge, used["judge"], scores_of)
    judge = providers.fallback_judge if used["judge"][0].startswith("fallback:") else providers.judge
    return CandidateSet(
        descriptions, textures, renders, scores, select_candidate(scores, seed),
        is_filtering(judge), used,
    )  # fmt: skip


def contact_sheet(candidates: CandidateSet, tile_px: int = 200) -> Image.Image:
    """The candidates' renders side by side, the chosen one framed, each with its score written under it."""
    from PIL import ImageDraw

    tiles = []
    for k, render in enumerate(candidates.renders):
        tile = render.copy()
        tile.thumbnail((tile_px, tile_px))
        canvas = Image.new("RGB", (tile.width + 8, tile.height + 28), "white" if k == candidates.chosen else "#222")
        canvas.paste(tile, (4, 4))
        label = f"#{k}  {candidates.scores[k]:.0f}" + ("  chosen" if k == candidates.chosen else "")
        ImageDraw.Draw(canvas).text((6, tile.height + 9), label, fill="black" if k == candidates.chosen else "white")
        tiles.append(canvas)
    sheet = Image.new("RGB", (sum(t.width for t in tiles), max(t.height for t in tiles)), "#222")
    x = 0
    for t in tiles:
        sheet.paste(t, (x, 0))
        x += t.width
    return sheet


def judge_renderer(config: TexturingConfig) -> Renderer:
    """The renderer the judge's views come from: the head camera at the configured view size."""
    return Renderer(head_camera(config.view_width_px, config.view_height_px))
