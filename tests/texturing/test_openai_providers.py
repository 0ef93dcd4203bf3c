"""The OpenAI-compatible describer, painter and judge against a scripted local server."""

import base64
import io
import time

import numpy as np
import pytest
from PIL import Image
from pydantic import ValidationError

from stages.garments.keypoints import Category
from stages.texturing.describe import MAX_PROMPT_CHARS, OpenAIChatDescriber
from stages.texturing.judge import OpenAIVisionJudge, parse_scores
from stages.texturing.openai_compat import NO_KEY, EndpointConfig
from stages.texturing.paint import OpenAIImagesPainter
from stages.texturing.types import CandidateView, JudgeContext, ProviderError, TextureDescription

SECRET = "sk-test-0123456789abcdef-SECRET"
KEY_ENV = "FOLDNET_TEST_API_KEY"


@pytest.fixture
def endpoint(fake_api, monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)
    return EndpointConfig(base_url=fake_api.base_url, model="test-model", api_key_env=KEY_ENV, timeout_s=2.0,
                          max_retries=0)  # fmt: skip


def _png_b64(colour=(40, 60, 120), size=(64, 48)) -> str:
    buffer = io.BytesIO()
    Image.new("RGB", size, colour).save(buffer, format="PNG")
    return base64.b64encode(buffer.getvalue()).decode()


def _candidates(k: int, context_mesh) -> tuple[list[CandidateView], JudgeContext]:
    description = TextureDescription(category="tshirt", prompt="navy cotton")
    views = []
    for i in range(k):
        image = Image.new("RGB", (32, 24), (20 * i, 80, 120))
        views.append(CandidateView(image, image, np.ones((24, 32), bool), description))
    return views, JudgeContext(mesh=context_mesh, category="tshirt")


def test_endpoint_config_is_validated():
    with pytest.raises(ValidationError, match="base_url"):
        EndpointConfig(base_url="127.0.0.1:8000", model="m")
    with pytest.raises(ValidationError, match="api_key_env"):
        EndpointConfig(base_url="http://h/v1", model="m", api_key_env=SECRET)  # a key pasted where a name goes
    with pytest.raises(ValidationError, match="timeout_s"):
        EndpointConfig(base_url="http://h/v1", model="m", timeout_s=0)
    with pytest.raises(ValidationError, match="extra"):
        EndpointConfig(base_url="http://h/v1", model="m", api_key=SECRET)
    assert EndpointConfig(base_url="http://h/v1/", model="m").base_url == "http://h/v1"


def test_chat_describer_returns_the_reply_and_sends_key_and_seed(fake_api, endpoint):
    fake_api.script(fake_api.chat("  A heathered navy cotton fleece\n with thin white stripes.  "))
    describer = OpenAIChatDescriber(endpoint)
    description = describer.describe(Category.HOODIE, seed=7)
    assert description.prompt == "A heathered navy cotton fleece with thin white stripes."
    assert (description.pattern, description.category) == ("free", "hoodie")
    assert describer.name == "openai-chat:test-model"
    request = fake_api.requests[0]
    assert request["path"] == "/v1/chat/completions"
    assert request["headers"]["authorization"] == f"Bearer {SECRET}"
    assert request["json"]["seed"] == 7 and request["json"]["model"] == "test-model"
    assert "hoodie" in request["json"]["messages"][-1]["content"]
    # The key lives only in the environment: not in the result, the provider or its config.
    for text in (description.to_json(), repr(vars(describer)), endpoint.model_dump_json()):
        assert SECRET not in text


def test_chat_reply_is_capped_and_empty_reply_fails(fake_api, endpoint):
    fake_api.script(fake_api.chat("word " * 400), fake_api.chat("   "), fake_api.chat(None))
    describer = OpenAIChatDescriber(endpoint)
    long = describer.describe(Category.TSHIRT, seed=1).prompt
    assert 0 < len(long) <= MAX_PROMPT_CHARS and long.endswith("word")
    for _ in range(2):
        with pytest.raises(ProviderError, match="openai-chat:test-model: .*empty"):
            describer.describe(Category.TSHIRT, seed=1)


def test_missing_key_fails_unless_optional(fake_api, monkeypatch):
    monkeypatch.delenv(KEY_ENV, raising=False)
    required = EndpointConfig(base_url=fake_api.base_url, model="m", api_key_env=KEY_ENV, max_retries=0)
    with pytest.raises(ProviderError, match=KEY_ENV):
        OpenAIChatDescriber(required).describe(Category.TSHIRT, seed=0)
    assert fake_api.requests == []
    fake_api.script(fake_api.chat("plain olive linen"))
    local = required.model_copy(update={"key_required": False})
    assert OpenAIChatDescriber(local).describe(Category.TSHIRT, seed=0).prompt == "plain olive linen"
    assert fake_api.requests[0]["headers"]["authorization"] == f"Bearer {NO_KEY}"


def test_http_500_is_retried_then_succeeds(fake_api, endpoint):
    fake_api.script(fake_api.error(500, "overloaded", headers={"retry-after-ms": "1"}), fake_api.chat("rust twill"))
    describer = OpenAIChatDescriber(endpoint.model_copy(update={"max_retries": 1}))
    assert describer.describe(Category.TROUSERS, seed=0).prompt == "rust twill"
    assert len(fake_api.requests) == 2


def test_http_errors_name_status_and_never_the_key(fake_api, endpoint):
    fake_api.script(fake_api.error(401, f"Incorrect API key provided: {SECRET}"))
    with pytest.raises(ProviderError) as caught:
        OpenAIChatDescriber(endpoint).describe(Category.TSHIRT, seed=0)
    message = str(caught.value)
    assert "HTTP 401" in message and "openai-chat:test-model" in message and SECRET not in message
    assert caught.value.__cause__ is None and SECRET not in repr(caught.value.args)


def test_timeout_fails_quickly(fake_api, endpoint):
    fake_api.script(fake_api.chat("too late", delay_s=3.0))
    describer = OpenAIChatDescriber(endpoint.model_copy(update={"timeout_s": 0.2}))
    start = time.perf_counter()
    with pytest.raises(ProviderError, match="timed out after 0.2 s"):
        describer.describe(Category.TSHIRT, seed=0)
    assert time.perf_counter() - start < 2.0


def test_unreachable_endpoint_fails(monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)
    closed = EndpointConfig(base_url="http://127.0.0.1:9/v1", model="m", api_key_env=KEY_ENV, max_retries=0,
                            timeout_s=1.0)  # fmt: skip
    with pytest.raises(ProviderError, match="cannot reach http://127.0.0.1:9/v1"):
        OpenAIChatDescriber(closed).describe(Category.TSHIRT, seed=0)


def test_images_painter_decodes_and_resizes(fake_api, endpoint):
    fake_api.script(fake_api.images(_png_b64((40, 60, 120))))
    painter = OpenAIImagesPainter(endpoint, image_size="256x256")
    description = TextureDescription(category="vest", prompt="navy wool twill")
    image = painter.paint(description, seed=0, size_px=32)
    assert (image.size, image.mode) == ((32, 32), "RGB")
    assert np.abs(np.asarray(image, dtype=int) - (40, 60, 120)).max() <= 1
    request = fake_api.requests[0]
    assert request["path"] == "/v1/images/generations"
    assert request["json"]["response_format"] == "b64_json" and request["json"]["size"] == "256x256"
    assert "navy wool twill" in request["json"]["prompt"]


@pytest.mark.parametrize("b64", [None, "", "not base64 at all!", base64.b64encode(b"not a png").decode()])
def test_images_painter_malformed_reply_fails(fake_api, endpoint, b64):
    fake_api.script(fake_api.images(b64))
    with pytest.raises(ProviderError, match="openai-images:test-model"):
        OpenAIImagesPainter(endpoint).paint(TextureDescription(category="vest", prompt="x"), seed=0, size_px=16)


MESSY_REPLIES = [
    '```json\n{"scores": [85, 70, 40]}\n```',
    'Sure! Here are my ratings:\n{"scores": [85, 70.0, 40]}\nThe first looks most like cotton.',
    "Candidate 1: 85\nCandidate 2: 70\nCandidate 3: 40",
    "**Candidate 1**: 85/100\n- Candidate 2 - 70\n* Candidate 3: 40",
    "1: 85\n2: 70\n3: 40",
    '[{"candidate": 2, "score": 70}, {"candidate": 1, "score": 85}, {"candidate": 3, "score": 40}]',
    'The scores are {"1": 85, "2": "70", "3": 40}.',
]


@pytest.mark.parametrize("reply", MESSY_REPLIES)
def test_vision_judge_parses_messy_replies(fake_api, endpoint, tshirt_mesh, reply):
    fake_api.script(fake_api.chat(reply))
    candidates, context = _candidates(3, tshirt_mesh)
    assert OpenAIVisionJudge(endpoint).score(candidates, context) == [85.0, 70.0, 40.0]
    content = fake_api.requests[0]["json"]["messages"][0]["content"]
    urls = [part["image_url"]["url"] for part in content if part["type"] == "image_url"]
    assert len(urls) == 3 and all(url.startswith("data:image/png;base64,") for url in urls)
    assert "0 to 100" in content[0]["text"] and "t-shirt" in content[0]["text"]


def test_vision_judge_retries_an_incomplete_reply(fake_api, endpoint, tshirt_mesh):
    fake_api.script(fake_api.chat('{"scores": [85, 70]}'), fake_api.chat('{"scores": [85, 70, 12]}'))
    candidates, context = _candidates(3, tshirt_mesh)
    judge = OpenAIVisionJudge(endpoint.model_copy(update={"max_retries": 1}))
    assert judge.score(candidates, context) == [85.0, 70.0, 12.0]
    assert len(fake_api.requests) == 2


def test_vision_judge_gives_up_after_retries(fake_api, endpoint, tshirt_mesh):
    fake_api.script(
        fake_api.chat('{"scores": [85, 70]}'),  # partial
        fake_api.chat('{"scores": [85, 170, 40]}'),  # out of range
        fake_api.chat('{"scores": ["good", "bad", "ugly"]}'),  # not numbers
        fake_api.chat('{"scores": [1, 2, 3]}'),  # never asked for
    )
    candidates, context = _candidates(3, tshirt_mesh)
    with pytest.raises(ProviderError, match="openai-vision:test-model: no complete set of 3 scores .* 3 replies"):
        OpenAIVisionJudge(endpoint.model_copy(update={"max_retries": 2})).score(candidates, context)
    assert len(fake_api.requests) == 3


def test_parse_scores_rejects_incomplete_and_out_of_range():
    assert parse_scores('{"scores": [85, 70]}', 3) == (None, "scores for candidates [1, 2], expected 1..3")
    assert parse_scores("[85, 101, 3]", 3)[1] == "candidate 2: score 101 outside [0, 100]"
    assert "non-numeric" in parse_scores('{"scores": [85, null, 3]}', 3)[1]
    assert parse_scores("I cannot judge these images.", 2) == (None, "no scores found in the reply")
    # A later valid set wins over an earlier unusable one.
    assert parse_scores('Example: {"scores": [1]}. Answer: {"scores": [10, 20]}', 2) == ([10.0, 20.0], "")
