"""Providers by name, so a config can say ``describer: openai`` with options beside it.

Networked providers take their endpoint either as ``endpoint=`` (an :class:`EndpointConfig` or a mapping) or as
the endpoint's own fields given flat (``base_url=..., model=...``); the remaining options go to the provider.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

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
