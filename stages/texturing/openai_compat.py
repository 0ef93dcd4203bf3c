"""OpenAI-compatible endpoints (OpenAI, vLLM, Ollama, LM Studio...) for the networked providers.

The official ``openai`` client does the HTTP, timeouts and retries (connection errors, 408/409/429/5xx, with
backoff that honours ``Retry-After``); this module only configures it and turns its exceptions into
:class:`ProviderError`. The API key is read from the environment when a request is made and lives only in the
short-lived client: it is never a field of the config, of a provider, of an error message or of a manifest.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import TypeVar

import openai
from pydantic import BaseModel, ConfigDict, Field, field_validator

from .types import ProviderError

T = TypeVar("T")
NO_KEY = "not-needed"  # sent when the endpoint needs no key (local servers ignore it)


class EndpointConfig(BaseModel):
    """Where and how to reach one OpenAI-compatible endpoint (safe to record: it holds no secret)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    base_url: str  # e.g. "https://api.openai.com/v1" or "http://127.0.0.1:8000/v1"
    model: str = Field(min_length=1)
    # The NAME of the variable holding the key; a name pattern, so a pasted key is refused here.
    api_key_env: str = Field("OPENAI_API_KEY", pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    key_required: bool = True  # False for local servers: an unset variable then sends NO_KEY
    timeout_s: float = Field(60.0, gt=0, le=3600)
    max_retries: int = Field(2, ge=0, le=10)

    @field_validator("base_url")
    @classmethod
    def _http_url(cls, value: str) -> str:
        if not value.startswith(("http://", "https://")):
            raise ValueError(f"base_url {value!r} must start with http:// or https://")
        return value.rstrip("/")


def _api_key(endpoint: EndpointConfig, provider: str) -> str:
    key = os.environ.get(endpoint.api_key_env, "")
    if key:
        return key
    if endpoint.key_required:
        raise ProviderError(provider, f"environment variable {endpoint.api_key_env} is not set (the API key)")
    return NO_KEY


def _redact(text: str, secret: str) -> str:
    return text.replace(secret, "[redacted]") if secret and secret != NO_KEY else text


def _describe_error(error: openai.OpenAIError, endpoint: EndpointConfig) -> str:
    tries = f"{endpoint.max_retries + 1} attempt(s)"
    if isinstance(error, openai.APITimeoutError):
        return f"request to {endpoint.base_url} timed out after {endpoint.timeout_s:g} s ({tries})"
    if isinstance(error, openai.APIStatusError):
        return f"HTTP {error.status_code} from {endpoint.base_url} ({tries}): {error.message[:300]}"
    if isinstance(error, openai.APIConnectionError):
        cause = type(error.__cause__).__name__ if error.__cause__ else "connection error"
        return f"cannot reach {endpoint.base_url} ({tries}): {cause}"
    return f"{type(error).__name__}: {str(error)[:300]}"


def make_client(endpoint: EndpointConfig, provider: str) -> openai.OpenAI:
    """An ``openai.OpenAI`` client for ``endpoint`` with the key read from the environment now.

    The client holds the key: use it for one request and close it (``with make_client(...) as client``).
    """
    return openai.OpenAI(
        api_key=_api_key(endpoint, provider),
        base_url=endpoint.base_url,
        timeout=endpoint.timeout_s,
        max_retries=endpoint.max_retries,
    )


def call(endpoint: EndpointConfig, provider: str, request: Callable[[openai.OpenAI], T]) -> T:
    """Run ``request`` with a fresh client for ``endpoint``; any openai failure becomes a ProviderError.

    A client per call keeps the key out of long-lived objects; its construction is cheap next to a request.
    """
    key = _api_key(endpoint, provider)
    try:
        with make_client(endpoint, provider) as client:
            return request(client)
    except openai.OpenAIError as error:
        message = _redact(_describe_error(error, endpoint), key)
    raise ProviderError(provider, message) from None  # from None: the chained error holds the request
