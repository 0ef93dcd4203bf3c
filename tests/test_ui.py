"""`foldnet ui` stopped as a supervisor stops it (SIGTERM to its pid) leaves no process behind and frees its port."""

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _answers(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def _session_members(sid: int) -> list[str]:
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


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.25)
    return condition()


@pytest.mark.slow  # 20-55 s on the 2-core VM, nearly all of it Dagster starting its webserver and code server
def test_ui_stopped_by_sigterm_leaves_nothing_running(tmp_path):
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if k != "DAGSTER_HOME"} | {"FOLDNET_DATA": str(tmp_path / "data")}
    ui = subprocess.Popen(
        [sys.executable, "-m", "foldnet.cli", "ui", "--port", str(port)], cwd=REPO, env=env,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
    )  # fmt: skip
    try:
        assert _wait(lambda: _answers(port) or ui.poll() is not None, 90), "the UI did not open its port"
        assert ui.poll() is None, f"foldnet ui exited early ({ui.returncode})"
        ui.send_signal(signal.SIGTERM)
        ui.wait(timeout=60)
        assert _wait(lambda: not _session_members(ui.pid), 30), _session_members(ui.pid)
        assert not _answers(port)
    finally:
        for member in _session_members(ui.pid):  # what a failed run left: the processes this test started
            os.kill(int(member.split()[0]), signal.SIGKILL)
