"""The offline grammar describer and the shared vocabulary."""

from collections import Counter

import pytest

from stages.garments.keypoints import Category
from stages.texturing.describe import PALETTES, GrammarDescriber, cap_text
from stages.texturing.lexicon import COLOURS, PATTERN_PHRASES, PATTERNS, SCALE_RANGE_M, find_colours, parse_prompt

NAME_OF = {hex_: name for name, hex_ in reversed(list(COLOURS.items()))}  # first name of each hex wins
SEEDS = range(200)


@pytest.fixture(scope="module")
def samples():
    grammar = GrammarDescriber()
    return {c: [grammar.describe(c, s) for s in SEEDS] for c in Category}


def test_deterministic_per_seed_and_varied_across_seeds(samples):
    grammar = GrammarDescriber()
    for category in Category:
        assert grammar.describe(category, 5) == samples[category][5]
        assert len({d.to_json() for d in samples[category][:20]}) >= 18
    assert GrammarDescriber().describe("tshirt", 5) == samples[Category.TSHIRT][5]


def test_fields_are_well_formed(samples):
    for category, descriptions in samples.items():
        for d in descriptions:
            assert d.category == category.value and d.pattern in PATTERNS
            assert d.palette and all(h in NAME_OF for h in d.palette)
            if d.pattern in SCALE_RANGE_M:
                assert min(SCALE_RANGE_M[d.pattern][0], 0.008) <= d.scale_m <= SCALE_RANGE_M[d.pattern][1]
            else:
                assert d.scale_m is None
            assert d.from_json(d.to_json()) == d


def test_category_rules(samples):
    trousers = samples[Category.TROUSERS]
    assert all(d.motif is None for d in trousers)
    trouser_families = {
        "dark indigo", "indigo", "faded indigo", "stonewash blue", "khaki", "sand", "black", "charcoal", "ash grey",
        "light grey", "olive", "navy", "brown", "off-white", "oatmeal",
    }  # fmt: skip
    assert sum(NAME_OF[d.palette[0]] in trouser_families for d in trousers) >= 0.8 * len(trousers)
    hoodies = samples[Category.HOODIE]
    assert Counter(d.pattern for d in hoodies)["heather"] >= 0.2 * len(hoodies)
    assert Counter(d.material for d in hoodies).most_common(1)[0][0] == "fleece"
    tshirts = samples[Category.TSHIRT]
    assert 0.3 <= sum(d.motif is not None for d in tshirts) / len(tshirts) <= 0.6
    assert {d.pattern for d in tshirts} == set(PATTERNS)
    # Denim palettes make denim, and denim shows up for trousers.
    assert all(d.material == "denim" for ds in samples.values() for d in ds if NAME_OF[d.palette[0]].endswith("indigo"))
    assert sum(d.material == "denim" for d in trousers) >= 0.15 * len(trousers)


def test_prompt_names_pattern_colours_and_material(samples):
    for descriptions in samples.values():
        for d in descriptions:
            names = [NAME_OF[h] for h in d.palette]
            assert PATTERN_PHRASES[d.pattern] in d.prompt
            assert all(name in d.prompt for name in names)
            assert d.material in d.prompt
            # The painter's reader finds the same pattern, main colour and material again.
            parsed = parse_prompt(d.prompt)
            assert (parsed.pattern, parsed.material) == (d.pattern, d.material), d.prompt
            assert parsed.colours[0] == names[0], d.prompt
            assert (parsed.motif is not None) == (d.motif is not None), d.prompt


def test_palettes_use_known_colours():
    assert all(name in COLOURS for palette in PALETTES.values() for name in palette)


def test_free_text_reading():
    parsed = parse_prompt("A Navy Blue and white Breton-striped cotton tee with a small chest logo")
    assert parsed.colours == ("navy", "white")
    assert (parsed.pattern, parsed.material, parsed.motif, parsed.direction) == ("stripes", "cotton", "", "horizontal")
    assert parse_prompt("soft texture").motif is None  # "texture" is not "text"
    assert find_colours("light grey, grey and forest green") == ["light grey", "grey", "forest green"]


def test_cap_text_cuts_at_a_word():
    assert cap_text("  a   b\nc ") == "a b c"
    assert cap_text("alpha beta gamma", 12) == "alpha beta"
