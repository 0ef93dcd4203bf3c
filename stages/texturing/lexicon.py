"""The texturing vocabulary: named garment colours, pattern/material/motif words, and a free-text parser.

One table serves both directions, so the grammar's prompts and the procedural painter's reading of any prompt
(an LLM's included) agree: the grammar writes ``PATTERN_PHRASES`` and colour names, and :func:`parse_prompt`
finds the same words again.
"""

from __future__ import annotations

import re
import zlib
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

# Realistic dyed-fabric colours (not screen primaries). Basic words at the end let free text map too.
COLOURS: Mapping[str, str] = MappingProxyType(
    {
        "dark indigo": "#1d2a4a",
        "indigo": "#2f4470",
        "faded indigo": "#5b7299",
        "stonewash blue": "#8fa6c4",
        "navy": "#1f2a44",
        "royal blue": "#2f4f9e",
        "sky blue": "#8db4d9",
        "slate blue": "#4f6580",
        "teal": "#1f6f73",
        "mint": "#a8d5c2",
        "forest green": "#2c4a35",
        "olive": "#5f6238",
        "sage": "#9aa88a",
        "khaki": "#b5a47c",
        "sand": "#d2c3a3",
        "tan": "#a9805a",
        "camel": "#b08858",
        "brown": "#5b3d2b",
        "chocolate": "#3e2a20",
        "rust": "#9a4a2a",
        "terracotta": "#b8613f",
        "mustard": "#c89a2c",
        "burgundy": "#5e1f2b",
        "red": "#a8282c",
        "coral": "#e07a64",
        "dusty pink": "#c99a9a",
        "lavender": "#a99bc2",
        "plum": "#5a3552",
        "cream": "#ece3cf",
        "oatmeal": "#d6ccb8",
        "off-white": "#f0ede6",
        "white": "#f5f5f2",
        "light grey": "#c4c4c2",
        "ash grey": "#9c9d9b",
        "grey": "#8a8a88",
        "charcoal": "#3a3c40",
        "black": "#232325",
        # Basic words, for free text (BASIC_COLOURS).
        "blue": "#3a5a9a",
        "green": "#3f6b45",
        "yellow": "#d8b845",
        "orange": "#d0702c",
        "purple": "#5e3f7a",
        "pink": "#d48aa0",
        "beige": "#d5c4a5",
        "maroon": "#5a1e24",
        "gray": "#8a8a88",
    }
)

BASIC_COLOURS = frozenset(
    ("blue", "green", "yellow", "orange", "purple", "pink", "beige", "maroon", "gray", "grey", "red", "brown",
     "white", "black")
)  # fmt: skip

PATTERNS = ("solid", "stripes", "checks", "plaid", "dots", "heather", "gradient")
MATERIALS = ("cotton", "denim", "knit", "linen", "fleece", "polyester", "wool")
MOTIFS = ("circle", "ring", "star", "band", "text")
DIRECTIONS = ("horizontal", "vertical", "diagonal")

# How the grammar names each pattern; every phrase contains a word of PATTERN_WORDS for the same pattern.
PATTERN_PHRASES: Mapping[str, str] = MappingProxyType(
    {
        "solid": "solid",
        "stripes": "stripes",
        "checks": "gingham check",
        "plaid": "tartan plaid",
        "dots": "polka dots",
        "heather": "heathered",
        "gradient": "gradient",
    }
)

# Word stems (whole words, with the endings of _SUFFIX) -> meaning. The earliest match in a text wins.
PATTERN_WORDS: Mapping[str, str] = MappingProxyType(
    {
        "plaid": "plaid", "tartan": "plaid", "buffalo": "plaid",
        "check": "checks", "gingham": "checks", "houndstooth": "checks",
        "stripe": "stripes", "pinstripe": "stripes", "breton": "stripes",
        "polka": "dots", "dot": "dots", "spot": "dots",
        "gradient": "gradient", "ombre": "gradient", "ombré": "gradient", "dip-dye": "gradient",
        "heather": "heather", "marl": "heather", "melange": "heather", "mélange": "heather", "speckle": "heather",
        "solid": "solid", "plain": "solid",
    }
)  # fmt: skip
MATERIAL_WORDS: Mapping[str, str] = MappingProxyType(
    {
        "denim": "denim", "jean": "denim", "chambray": "denim",
        "fleece": "fleece", "brushed": "fleece", "sweatshirt": "fleece",
        "knit": "knit", "rib": "knit", "cable": "knit",
        "linen": "linen", "hemp": "linen",
        "polyester": "polyester", "nylon": "polyester", "technical": "polyester", "satin": "polyester",
        "wool": "wool", "tweed": "wool", "flannel": "wool", "cashmere": "wool",
        "cotton": "cotton", "twill": "cotton", "canvas": "cotton", "chino": "cotton", "poplin": "cotton",
    }
)  # fmt: skip
# "logo", "print"... name no shape: the parser then picks one by the text's hash.
MOTIF_WORDS: Mapping[str, str | None] = MappingProxyType(
    {
        "star": "star", "circle": "circle", "round": "circle", "ring": "ring", "band": "band",
        "text": "text", "lettering": "text", "slogan": "text", "letter": "text", "word": "text",
        "logo": None, "emblem": None, "badge": None, "graphic": None, "print": None, "motif": None,
    }
)  # fmt: skip
DIRECTION_WORDS: Mapping[str, str] = MappingProxyType(
    {"horizontal": "horizontal", "breton": "horizontal", "vertical": "vertical", "pinstripe": "vertical",
     "diagonal": "diagonal", "bias": "diagonal"}
)  # fmt: skip

# Pattern period ranges on the garment, metres (stripe pitch, check size, plaid sett, dot spacing, fibre length).
SCALE_RANGE_M: Mapping[str, tuple[float, float]] = MappingProxyType(
    {"stripes": (0.01, 0.08), "checks": (0.01, 0.05), "plaid": (0.06, 0.2), "dots": (0.015, 0.06),
     "heather": (0.003, 0.01)}
)  # fmt: skip

CATEGORY_NOUNS: Mapping[str, str] = MappingProxyType(
    {"tshirt": "t-shirt", "vest": "sleeveless vest", "hoodie": "hoodie", "trousers": "pair of trousers"}
)


def hex_to_rgb(colour: str) -> np.ndarray:
    """``"#rrggbb"`` -> float32 RGB in [0, 1]."""
    if not re.fullmatch(r"#[0-9a-fA-F]{6}", colour):
        raise ValueError(f"colour {colour!r} is not '#rrggbb'")
    return np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)], dtype=np.float32) / 255.0


def stable_hash(text: str) -> int:
    """A process-independent 32-bit hash (Python's ``hash`` of a str changes per process)."""
    return zlib.crc32(text.encode("utf-8"))


# Endings a stem may take ("striped", "dotted", "checkered", "lettering") without matching other words
# ("texture" is not "text").
_SUFFIX = r"(?:s|es|d|ed|ted|bed|ered|ing)?"


def _first(text: str, words: Mapping[str, object]) -> tuple[int, object] | None:
    """(position, meaning) of the earliest word stem of ``words`` starting a word of ``text``."""
    hits = [
        (m.start(), meaning)
        for stem, meaning in words.items()
        for m in re.finditer(rf"\b{re.escape(stem)}{_SUFFIX}\b", text)
    ]
    return min(hits, key=lambda hit: hit[0]) if hits else None


def find_colours(text: str) -> list[str]:
    """Colour names of :data:`COLOURS` in ``text`` in order of appearance, each once.

    Longer names win ("light grey" is not "grey"), and a basic word right after a name is part of it ("navy
    blue" is navy, "forest green" is forest green), so "navy blue and white" reads as two colours.
    """
    text = text.lower()
    spans: list[tuple[int, int, str]] = []
    taken = np.zeros(len(text) + 1, dtype=bool)
    for name in sorted(COLOURS, key=len, reverse=True):
        for m in re.finditer(rf"\b{re.escape(name)}\b", text):
            if not taken[m.start() : m.end()].any():
                taken[m.start() : m.end()] = True
                spans.append((m.start(), m.end(), name))
    spans.sort()
    names = [
        name
        for i, (start, _, name) in enumerate(spans)
        if not (name in BASIC_COLOURS and i > 0 and text[spans[i - 1][1] : start] in (" ", "-"))
    ]
    return list(dict.fromkeys(names))


@dataclass(frozen=True)
class ParsedPrompt:
    """What :func:`parse_prompt` could read from a text; ``None`` where the text says nothing."""

    colours: tuple[str, ...]  # COLOURS names, in order of appearance
    pattern: str | None
    material: str | None
    motif: str | None  # a MOTIFS shape, or "" for a print of unnamed shape
    direction: str | None


def parse_prompt(text: str) -> ParsedPrompt:
    """Read colours, pattern, material, motif and direction words from free text (case-insensitive)."""
    lower = text.lower()
    pattern, material, motif, direction = (
        _first(lower, words) for words in (PATTERN_WORDS, MATERIAL_WORDS, MOTIF_WORDS, DIRECTION_WORDS)
    )
    return ParsedPrompt(
        colours=tuple(find_colours(lower)),
        pattern=pattern[1] if pattern else None,
        material=material[1] if material else None,
        motif=(motif[1] or "") if motif else None,
        direction=direction[1] if direction else None,
    )
