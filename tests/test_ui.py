"""`foldnet ui` stopped as a supervisor stops it (SIGTERM to its pid) leaves no process behind and frees its port."""

import signal

import pytest

from tests.ui_process import answers, free_port, kill_session, session_members, start_ui, wait


@pytest.mark.slow  # 20-55 s on the 2-core VM, nearly all of it Dagster starting its webserver and code server
def test_ui_stopped_by_sigterm_leaves_nothing_running(tmp_path):
    port = free_port()
    ui = start_ui(port, env={"FOLDNET_DATA": str(tmp_path / "data")})
    try:
        assert wait(lambda: answers(port) or ui.poll() is not None, 90), "the UI did not open its port"
        assert ui.poll() is None, f"foldnet ui exited early ({ui.returncode})"
        ui.send_signal(signal.SIGTERM)
        ui.wait(timeout=60)
        assert wait(lambda: not session_members(ui.pid), 30), session_members(ui.pid)
        assert not answers(port)
    finally:
        kill_session(ui.pid)  # what a failed run left: the processes this test started
