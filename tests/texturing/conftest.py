"""Texturing test setup: offline, a small mesh, and a scripted OpenAI-compatible server on 127.0.0.1."""

import json
import os
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

os.environ["HF_HUB_OFFLINE"] = "1"

from stages.garments import DEFAULT_TEMPLATES_DIR  # noqa: E402
from stages.garments.mesh import MeshConfig, synthesize_mesh  # noqa: E402
from stages.garments.template import load_template  # noqa: E402


@pytest.fixture(scope="session")
def tshirt_mesh():
    return synthesize_mesh(
        load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml"), 3, MeshConfig(edge_length_m=0.045)
    )


@dataclass
class Reply:
    body: object  # a JSON-able object, or bytes sent as they are
    status: int = 200
    delay_s: float = 0.0
    headers: dict = field(default_factory=dict)


@dataclass
class FakeAPI:
    """Answers POSTs with the scripted replies in order (500 once they run out) and records every request."""

    base_url: str = ""
    replies: deque = field(default_factory=deque)
    requests: list = field(default_factory=list)

    def script(self, *replies: Reply) -> None:
        self.replies.extend(replies)

    @staticmethod
    def chat(text: str | None, **options) -> Reply:
        """A chat completion whose message is ``text``."""
        message = {"role": "assistant", "content": text}
        body = {"id": "c1", "object": "chat.completion", "created": 0, "model": "test-model",
                "choices": [{"index": 0, "message": message, "finish_reason": "stop"}]}  # fmt: skip
        return Reply(body, **options)

    @staticmethod
    def images(b64: str | None, **options) -> Reply:
        return Reply({"created": 0, "data": [{"b64_json": b64}] if b64 is not None else []}, **options)

    @staticmethod
    def error(status: int, message: str, **options) -> Reply:
        return Reply({"error": {"message": message, "type": "test"}}, status, **options)


def _handler(api: FakeAPI) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        def do_POST(self):  # noqa: N802 (http.server's naming)
            body = self.rfile.read(int(self.headers.get("content-length", 0)))
            api.requests.append(
                {
                    "path": self.path,
                    "headers": {k.lower(): v for k, v in self.headers.items()},
                    "json": json.loads(body or b"{}"),
                }
            )
            reply = api.replies.popleft() if api.replies else Reply({"error": {"message": "unscripted"}}, 500)
            time.sleep(reply.delay_s)
            data = reply.body if isinstance(reply.body, bytes) else json.dumps(reply.body).encode()
            try:
                self.send_response(reply.status)
                self.send_header("content-type", "application/json")
                self.send_header("content-length", str(len(data)))
                for name, value in reply.headers.items():
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):  # the client gave up (timeout tests)
                pass

        def log_message(self, *args):
            pass

    return Handler


@pytest.fixture
def fake_api():
    api = FakeAPI()
    server = ThreadingHTTPServer(("127.0.0.1", 0), _handler(api))
    server.daemon_threads = True
    api.base_url = f"http://127.0.0.1:{server.server_address[1]}/v1"
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)
    thread.start()
    yield api
    server.shutdown()
    server.server_close()
