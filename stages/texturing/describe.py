"""Describers: what a garment's fabric looks like (the paper's LLM step).

:class:`GrammarDescriber` is the offline default: a seeded, category-aware grammar that fills the structured
fields and writes a matching prompt. :class:`OpenAIChatDescriber` asks an OpenAI-compatible chat model, as the
paper does, and returns free text (``pattern="free"``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from types import MappingProxyType

import numpy as np

from stages.garments.keypoints import Category

from .lexicon import CATEGORY_NOUNS, COLOURS, MOTIFS, PATTERN_PHRASES, PATTERNS, SCALE_RANGE_M, stable_hash
from .openai_compat import EndpointConfig, call
from .types import ProviderError, TextureDescription

# Named palettes of COLOURS names, main colour first.
PALETTES: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        "raw denim": ("dark indigo", "indigo", "mustard"),
        "washed denim": ("faded indigo", "stonewash blue", "off-white"),
        "khaki chino": ("khaki", "sand", "brown"),
        "black basics": ("black", "charcoal", "off-white"),
        "grey marl": ("ash grey", "light grey", "charcoal"),
        "nautical": ("navy", "off-white", "red"),
        "forest": ("forest green", "olive", "cream"),
        "earth": ("rust", "tan", "cream"),
        "burgundy": ("burgundy", "cream", "charcoal"),
        "pastel": ("dusty pink", "mint", "cream"),
        "sky": ("sky blue", "white", "navy"),
        "mustard": ("mustard", "charcoal", "cream"),
        "highland": ("red", "navy", "forest green", "black"),
        "utility": ("olive", "khaki", "black"),
        "oatmeal": ("oatmeal", "camel", "chocolate"),
        "royal": ("royal blue", "white", "mustard"),
        "lavender": ("lavender", "plum", "off-white"),
        "coastal": ("teal", "sand", "off-white"),
        "terracotta": ("terracotta", "cream", "slate blue"),
        "sage": ("sage", "cream", "forest green"),
    }
)


def _table(base: float, weights: Mapping[str, float], names: Sequence[str]) -> dict[str, float]:
    return {name: weights.get(name, base) for name in names}


# Category rules. Trousers lean denim/khaki/black/grey and never get a motif; hoodies lean fleece and heather.
PALETTE_WEIGHTS: Mapping[str, dict[str, float]] = MappingProxyType(
    {
        "trousers": _table(0.15, {"raw denim": 4, "washed denim": 3, "khaki chino": 3, "black basics": 3,
                                  "grey marl": 2, "utility": 2, "nautical": 1.5, "oatmeal": 1}, list(PALETTES)),
        "hoodie": _table(0.5, {"grey marl": 4, "black basics": 3, "nautical": 2, "forest": 2, "burgundy": 2,
                               "oatmeal": 2, "pastel": 1.5, "sage": 1.5, "raw denim": 0.1, "washed denim": 0.1},
                         list(PALETTES)),
        "vest": _table(1.0, {"grey marl": 2, "black basics": 2, "nautical": 1.5, "raw denim": 0.3,
                             "washed denim": 0.3}, list(PALETTES)),
        "tshirt": _table(1.0, {"raw denim": 0.2, "washed denim": 0.3, "khaki chino": 0.5}, list(PALETTES)),
    }
)  # fmt: skip
PATTERN_WEIGHTS: Mapping[str, dict[str, float]] = MappingProxyType(
    {
        "trousers": {"solid": 45, "heather": 10, "stripes": 15, "checks": 8, "plaid": 12, "dots": 2, "gradient": 8},
        "hoodie": {"solid": 35, "heather": 30, "stripes": 10, "checks": 5, "plaid": 5, "dots": 5, "gradient": 10},
        "vest": {"solid": 30, "heather": 15, "stripes": 20, "checks": 10, "plaid": 10, "dots": 5, "gradient": 10},
        "tshirt": {"solid": 25, "heather": 12, "stripes": 20, "checks": 10, "plaid": 8, "dots": 10, "gradient": 15},
    }
)
MATERIAL_WEIGHTS: Mapping[str, dict[str, float]] = MappingProxyType(
    {
        "trousers": {"cotton": 3, "wool": 1, "linen": 1, "polyester": 0.5},
        "hoodie": {"fleece": 4, "cotton": 2, "knit": 1},
        "vest": {"knit": 2, "cotton": 2, "fleece": 1, "polyester": 1},
        "tshirt": {"cotton": 5, "linen": 1, "polyester": 1, "knit": 0.5},
    }
)
MOTIF_PROBABILITY: Mapping[str, float] = MappingProxyType({"tshirt": 0.45, "hoodie": 0.4, "vest": 0.2, "trousers": 0})


def _pick(rng: np.random.Generator, weights: Mapping[str, float]) -> str:
    names = list(weights)
    p = np.array([weights[n] for n in names], dtype=float)
    return names[int(rng.choice(len(names), p=p / p.sum()))]


def _a(word: str) -> str:
    return ("an " if word[0] in "aeiou" else "a ") + word


def _cm(metres: float) -> str:
    return f"{metres * 100:.1f}".rstrip("0").rstrip(".") + " cm"


class GrammarDescriber:
    """A seeded grammar over palettes, patterns, scales, motifs and materials; deterministic in (category, seed).

    Rules: palettes, patterns and materials are drawn from per-category weights (tables above); denim palettes
    make denim; a motif (chest print) only on tops, never on trousers; pattern scales are log-uniform in
    ``SCALE_RANGE_M`` (trouser stripes finer); the prompt names the pattern (``PATTERN_PHRASES``), every colour
    of the palette (the main one first), the material, the repeat in centimetres and the motif, so a
    text-to-image model and the procedural painter read the same texture.
    """

    name = "grammar-1"

    def describe(self, category: Category, seed: int) -> TextureDescription:
        category = Category(category)
        cat = category.value
        rng = np.random.default_rng([seed, stable_hash(cat)])
        palette_name = _pick(rng, PALETTE_WEIGHTS[cat])
        colours = list(PALETTES[palette_name])
        if rng.random() < 0.3:  # not always the palette's first colour as the main one
            colours.insert(0, colours.pop(int(rng.integers(1, len(colours)))))
        pattern = _pick(rng, PATTERN_WEIGHTS[cat])
        material = "denim" if "denim" in palette_name else _pick(rng, MATERIAL_WEIGHTS[cat])
        direction = self._direction(rng, pattern, cat)
        scale_m = self._scale(rng, pattern, cat)
        n_colours = {"solid": 1, "plaid": min(len(colours), 3 + int(rng.integers(0, 2)))}.get(pattern, 2)
        used = colours[:n_colours]
        motif = None
        if rng.random() < MOTIF_PROBABILITY[cat]:
            motif = MOTIFS[int(rng.integers(len(MOTIFS)))]
            if n_colours < len(colours):
                used.append(colours[n_colours])  # the motif's colour is the palette's last (painter's rule)
        prompt = self._prompt(cat, pattern, used[:n_colours], material, direction, scale_m, motif, used[-1])
        return TextureDescription(
            category=cat,
            prompt=prompt,
            pattern=pattern,
            palette=tuple(COLOURS[c] for c in used),
            scale_m=scale_m,
            motif=motif,
            material=material,
        )

    @staticmethod
    def _direction(rng: np.random.Generator, pattern: str, cat: str) -> str | None:
        if pattern == "stripes":
            weights = {"vertical": 8, "horizontal": 1, "diagonal": 1} if cat == "trousers" else {
                "horizontal": 6, "vertical": 3, "diagonal": 1}  # fmt: skip
            return _pick(rng, weights)
        if pattern == "gradient":
            return _pick(rng, {"vertical": 7, "horizontal": 3})
        return None

    @staticmethod
    def _scale(rng: np.random.Generator, pattern: str, cat: str) -> float | None:
        if pattern not in SCALE_RANGE_M:
            return None  # solid and gradient have no period
        lo, hi = (0.008, 0.025) if (pattern, cat) == ("stripes", "trousers") else SCALE_RANGE_M[pattern]
        return round(float(np.exp(rng.uniform(np.log(lo), np.log(hi)))), 4)

    @staticmethod
    def _prompt(
        cat: str,
        pattern: str,
        colours: Sequence[str],
        material: str,
        direction: str | None,
        scale_m: float | None,
        motif: str | None,
        motif_colour: str,
    ) -> str:
        phrase = PATTERN_PHRASES[pattern]
        c = list(colours) + [colours[-1]]
        match pattern:
            case "solid":
                body = f"{phrase} {c[0]} {material} fabric"
            case "stripes":
                body = f"{c[0]} {material} fabric with {direction} {c[1]} {phrase}"
            case "checks":
                body = f"{c[0]} and {c[1]} {phrase} {material} fabric"
            case "plaid":
                body = f"{phrase} {material} fabric in {', '.join(colours[:-1])} and {colours[-1]}"
            case "dots":
                body = f"{c[0]} {material} fabric with {c[1]} {phrase}"
            case "heather":
                body = f"{phrase} {c[0]} {material} fabric flecked with {c[1]}"
            case _:  # gradient
                body = f"{material} fabric with {_a(str(direction))} {phrase} from {c[0]} to {c[1]}"
        if scale_m is not None and pattern != "heather":  # a heather's scale is its fibre length
            body += f", repeating every {_cm(scale_m)}"
        if motif is not None:
            body += {
                "circle": f", with a round {motif_colour} chest print",
                "ring": f", with {_a(motif_colour)} ring logo on the chest",
                "star": f", with {_a(motif_colour)} star print on the chest",
                "band": f", with {_a(motif_colour)} band across the chest",
                "text": f", with {motif_colour} lettering on the chest",
            }[motif]
        return f"Fabric of a {CATEGORY_NOUNS[cat]}: {body}. Flat, evenly lit, realistic {material} texture."


CHAT_SYSTEM = (
    "You write short, concrete descriptions of garment fabrics for a text-to-image model: colours, pattern, "
    "material, scale of the pattern, any print on the chest."
)
CHAT_USER = (
    "Describe a realistic texture for a {noun} in one or two sentences. Describe only the fabric surface as a "
    "flat, evenly lit swatch: no person, no background, no garment outline."
)
MAX_PROMPT_CHARS = 600  # text-to-image encoders read ~77 tokens; a longer reply is cut at a word boundary


def cap_text(text: str, limit: int = MAX_PROMPT_CHARS) -> str:
    """``text`` whitespace-normalised and cut to at most ``limit`` characters at a word boundary."""
    text = " ".join(text.split())
    if len(text) <= limit:
        return text
    cut = text[:limit]
    return cut[: cut.rfind(" ")] if " " in cut else cut


class OpenAIChatDescriber:
    """Asks an OpenAI-compatible chat model for a fabric description (the paper's prompt idea).

    The reply becomes ``prompt`` (stripped, capped at ``MAX_PROMPT_CHARS``) with ``pattern="free"``; the seed
    is sent as the API's ``seed`` so servers that support it are reproducible.
    """

    def __init__(self, endpoint: EndpointConfig, temperature: float = 1.0, max_tokens: int = 160):
        self.endpoint = endpoint
        self.temperature = temperature
        self.max_tokens = max_tokens
        self.name = f"openai-chat:{endpoint.model}"

    def describe(self, category: Category, seed: int) -> TextureDescription:
        cat = Category(category).value
        messages = [
            {"role": "system", "content": CHAT_SYSTEM},
            {"role": "user", "content": CHAT_USER.format(noun=CATEGORY_NOUNS[cat])},
        ]
        reply = call(
            self.endpoint,
            self.name,
            lambda client: client.chat.completions.create(
                model=self.endpoint.model,
                messages=messages,
                temperature=self.temperature,
                max_tokens=self.max_tokens,
                seed=seed,
            ),
        )
        text = cap_text((reply.choices[0].message.content or "") if reply.choices else "")
        if not text:
            raise ProviderError(self.name, "the model returned an empty description")
        return TextureDescription(category=cat, prompt=text, pattern="free")


__all__ = ["PALETTES", "PATTERNS", "GrammarDescriber", "OpenAIChatDescriber", "cap_text"]
