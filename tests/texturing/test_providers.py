"""Providers by name."""

import json

import pytest

from stages.texturing.combine import Providers
from stages.texturing.describe import GrammarDescriber, OpenAIChatDescriber
from stages.texturing.judge import HeuristicJudge, NoFilterJudge, OpenAIVisionJudge
from stages.texturing.openai_compat import EndpointConfig
from stages.texturing.paint import DiffusersPainter, OpenAIImagesPainter, ProceduralPainter
from stages.texturing.providers import build_providers, make_describer, make_judge, make_painter

URL = "http://127.0.0.1:8000/v1"


def test_offline_defaults():
    assert isinstance(make_describer("grammar"), GrammarDescriber)
    assert isinstance(make_painter("procedural"), ProceduralPainter)
    assert isinstance(make_judge("heuristic"), HeuristicJudge)
    assert isinstance(make_judge("none"), NoFilterJudge)
    assert isinstance(make_painter("diffusers", checkpoint_path="/models/sdxl"), DiffusersPainter)


def test_endpoint_given_flat_nested_or_as_config():
    flat = make_describer("openai", base_url=URL, model="llama3", key_required=False, temperature=0.7)
    assert isinstance(flat, OpenAIChatDescriber) and flat.temperature == 0.7
    assert flat.endpoint == EndpointConfig(base_url=URL, model="llama3", key_required=False)
    nested = make_judge("openai", endpoint={"base_url": URL, "model": "qwen-vl"}, max_image_px=256)
    assert isinstance(nested, OpenAIVisionJudge) and nested.name == "openai-vision:qwen-vl"
    config = EndpointConfig(base_url=URL, model="dall-e-3")
    painter = make_painter("openai", endpoint=config, image_size="512x512")
    assert isinstance(painter, OpenAIImagesPainter) and painter.endpoint is config


def test_unknown_names_and_options_are_refused():
    with pytest.raises(ValueError, match="unknown painter 'sdxl'; known: diffusers, openai, procedural"):
        make_painter("sdxl")
    with pytest.raises(ValueError, match="judge 'heuristic'"):
        make_judge("heuristic", threshold=3)
    with pytest.raises(ValueError, match="model"):
        make_describer("openai", base_url=URL)


def test_build_providers_from_names_and_json_options():
    assert build_providers().names() == Providers().names()  # the defaults are the offline providers
    options = json.dumps({"base_url": URL, "model": "llama3", "key_required": False})
    built = build_providers("openai", judge="none", describer_options=options, offline_fallbacks=True)
    assert built.names() == {
        "describer": "openai-chat:llama3", "painter": "procedural-1", "judge": "none-random",
        "fallback_describer": "grammar-1", "fallback_painter": "procedural-1", "fallback_judge": "heuristic-1",
    }  # fmt: skip
    with pytest.raises(ValueError, match="unknown judge 'gpt'"):
        build_providers(judge="gpt")
    with pytest.raises(ValueError, match=r"^--painter-options: not JSON"):
        build_providers(painter_options="{", options_label="--{role}-options")
