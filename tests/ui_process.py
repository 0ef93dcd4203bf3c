"""Start `foldnet ui` as a subprocess in its own session, and find what is left of it: shared by the UI tests."""

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def answers(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def session_members(sid: int) -> list[str]:
    """Live processes of session ``sid`` (children keep their parent's session even once orphaned), from /proc."""
    members = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:  # it ended while we looked
            continue
        name, fields = text[text.index("(") + 1 : text.rindex(")")], text[text.rindex(")") + 2 :].split()
        if fields[0] != "Z" and int(fields[3]) == sid:  # state, ppid, pgrp, session
            members.append(f"{stat.parent.name} {name}")
    return members


def wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.25)
    return condition()


def start_ui(port: int, *args: str, env: dict[str, str] | None = None, log: Path | None = None) -> subprocess.Popen:
    """``foldnet ui --port PORT ARGS...`` in a new session (its pid is the session id), without the caller's
    ``$DAGSTER_HOME``; ``env`` is added to the environment; output goes to ``log`` (discarded without one)."""
    environment = {k: v for k, v in os.environ.items() if k != "DAGSTER_HOME"} | (env or {})
    out = open(log, "wb") if log else subprocess.DEVNULL  # noqa: SIM115 (the child holds it; closed below)
    try:
        return subprocess.Popen(
            [sys.executable, "-m", "foldnet.cli", "ui", "--port", str(port), *args], cwd=REPO, env=environment,
            stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
        )  # fmt: skip
    finally:
        if log:
            out.close()


def kill_session(sid: int) -> None:
    """SIGKILL what a failed run left of session ``sid``: only processes the test started."""
    for member in session_members(sid):
        try:
            os.kill(int(member.split()[0]), signal.SIGKILL)
        except ProcessLookupError:
            pass
