"""Providers by name, so a config can say ``describer: openai`` with options beside it.

Networked providers take their endpoint either as ``endpoint=`` (an :class:`EndpointConfig` or a mapping) or as
the endpoint's own fields given flat (``base_url=..., model=...``); the remaining options go to the provider.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from typing import Any

from .combine import Providers
from .describe import GrammarDescriber, OpenAIChatDescriber
from .judge import HeuristicJudge, NoFilterJudge, OpenAIVisionJudge
from .openai_compat import EndpointConfig
from .paint import DiffusersPainter, OpenAIImagesPainter, ProceduralPainter
from .types import Describer, Judge, Painter


def _with_endpoint(cls: Callable[..., Any]) -> Callable[..., Any]:
    """A constructor taking ``endpoint`` as a config, a mapping, or flat ``EndpointConfig`` fields."""

    def build(**options: Any) -> Any:
        endpoint = options.pop("endpoint", None)
        if endpoint is None:
            fields = {k: options.pop(k) for k in list(options) if k in EndpointConfig.model_fields}
            endpoint = EndpointConfig(**fields)
        elif isinstance(endpoint, Mapping):
            endpoint = EndpointConfig(**endpoint)
        return cls(endpoint=endpoint, **options)

    return build


DESCRIBERS: Mapping[str, Callable[..., Describer]] = {
    "grammar": GrammarDescriber,
    "openai": _with_endpoint(OpenAIChatDescriber),
}
PAINTERS: Mapping[str, Callable[..., Painter]] = {
    "procedural": ProceduralPainter,
    "diffusers": DiffusersPainter,
    "openai": _with_endpoint(OpenAIImagesPainter),
}
JUDGES: Mapping[str, Callable[..., Judge]] = {
    "heuristic": HeuristicJudge,
    "openai": _with_endpoint(OpenAIVisionJudge),
    "none": NoFilterJudge,
}
# the offline providers, the ones ``Providers()`` holds: what a config or the CLI runs unless told otherwise
DEFAULT_DESCRIBER, DEFAULT_PAINTER, DEFAULT_JUDGE = "grammar", "procedural", "heuristic"


def _make(role: str, table: Mapping[str, Callable[..., Any]], name: str, options: dict[str, Any]) -> Any:
    if name not in table:
        raise ValueError(f"unknown {role} {name!r}; known: {', '.join(sorted(table))}")
    try:
        return table[name](**options)
    except TypeError as error:  # an option the provider does not take
        raise ValueError(f"{role} {name!r}: {error}") from None


def make_describer(name: str, **options: Any) -> Describer:
    """``"grammar"`` or ``"openai"`` (``endpoint``, ``temperature``, ``max_tokens``)."""
    return _make("describer", DESCRIBERS, name, options)


def make_painter(name: str, **options: Any) -> Painter:
    """``"procedural"``, ``"diffusers"`` (``checkpoint_path``, ...) or ``"openai"`` (``endpoint``, ``image_size``)."""
    return _make("painter", PAINTERS, name, options)


def make_judge(name: str, **options: Any) -> Judge:
    """``"heuristic"``, ``"openai"`` (``endpoint``, ``max_image_px``) or ``"none"`` (the no-filter ablation)."""
    return _make("judge", JUDGES, name, options)


def build_providers(
    describer: str = DEFAULT_DESCRIBER, painter: str = DEFAULT_PAINTER, judge: str = DEFAULT_JUDGE, *,
    describer_options: str = "{}", painter_options: str = "{}", judge_options: str = "{}",
    offline_fallbacks: bool = False, options_label: str = "{role} options",
) -> Providers:  # fmt: skip
    """The providers a config or the command line names, each role's options as JSON text; with
    ``offline_fallbacks`` a failing provider hands over to the offline one instead of failing the mesh.

    A ValueError says what is wrong; ``options_label`` names a role's options there as the caller's user wrote
    them (``"--{role}-options"`` on the command line)."""
    texts = {"describer": describer_options, "painter": painter_options, "judge": judge_options}
    options = {}
    for role, text in texts.items():
        try:
            options[role] = json.loads(text)
        except json.JSONDecodeError as error:
            raise ValueError(f"{options_label.format(role=role)}: not JSON ({error})") from None
    made = (
        make_describer(describer, **options["describer"]),
        make_painter(painter, **options["painter"]),
        make_judge(judge, **options["judge"]),
    )
    return Providers.with_offline_fallbacks(*made) if offline_fallbacks else Providers(*made)
