"""A study's progress bar on a real terminal (a pseudo-terminal here): its carriage returns and cursor codes reach
the terminal as they are (what windtunnel prints otherwise has its control characters escaped, cli.py's ``_SafeText``:
test_hostile_input.py)."""
import os
import subprocess
import sys

import pytest

from conftest import EXAMPLES, ROOT

pty = pytest.importorskip("pty")   # (POSIX)


def test_the_progress_bar_draws_on_a_terminal_and_only_it_writes_control_codes(tmp_path):
    leader, follower = pty.openpty()
    out = tmp_path / "sweep.csv"
    with os.fdopen(leader, "rb", buffering=0) as terminal:
        process = subprocess.Popen([sys.executable, str(ROOT / "cli.py"), "sweep", str(EXAMPLES / "alpha.toml"),
                                    "--vary", "fins[0].span=20 mm:60 mm:30", "-o", str(out), "--workers", "1"],
                                   stdout=subprocess.DEVNULL, stderr=follower, stdin=subprocess.DEVNULL)
        os.close(follower)
        seen = b""
        try:
            while chunk := terminal.read(4096):
                seen += chunk
        except OSError:   # the terminal closed with the process (EIO)
            pass
        assert process.wait(timeout=120) == 0
    text = seen.decode("utf-8", "replace")
    assert "sweep" in text and "30/30" in text
    assert "\r" in text and "\x1b[?25l" in text     # the bar redrawn in place, the cursor hidden while it runs
    assert "\\u000d" not in text and "\\u001b" not in text
    assert "wrote" in text and out.exists()
