"""Ctrl-C during a study on a local cluster: a terminal sends SIGINT to the whole foreground process group, the
worker processes too. The study stops with one line ("windtunnel: aborted"), no worker's traceback, and no
process of it is left running."""
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import EXAMPLES, ROOT

pytestmark = pytest.mark.skipif(not os.path.exists("/proc/self/status"), reason="Linux: process groups, /proc")


def group_of(pgid: int) -> list[int]:
    """The processes of process group ``pgid`` (ps)."""
    listing = subprocess.run(["ps", "-eo", "pid=,pgid="], capture_output=True, text=True).stdout.split()
    pairs = zip(listing[::2], listing[1::2])
    return [int(pid) for pid, group in pairs if int(group) == pgid]


def ignores_interrupt(pid: int) -> bool:
    """Whether process ``pid`` ignores SIGINT now (its SigIgn mask in /proc; the study's own process does while it
    starts its workers)."""
    with open(f"/proc/{pid}/status") as status:
        mask = next(line for line in status if line.startswith("SigIgn:")).split()[1]
    return bool(int(mask, 16) & (1 << (signal.SIGINT - 1)))


def from_a_terminal() -> None:
    """The study started as from a terminal, Ctrl-C its default: a suite run in the background of a shell without
    job control (`.ci/run &`) ignores SIGINT, and its children inherit that, as the study then rightly keeps it."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_stops_a_study_on_a_local_cluster_in_one_line(tmp_path):
    process = subprocess.Popen([sys.executable, str(ROOT / "cli.py"), "sweep", str(EXAMPLES / "alpha.toml"),
                                "--vary", "fins[0].span=20 mm:60 mm:100", "--vary", "fins[0].root_chord=40 mm:80 mm:100",
                                "--workers", "2", "-o", str(tmp_path / "sweep.csv")],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
                               preexec_fn=from_a_terminal)
    try:
        deadline = time.monotonic() + 60
        # its workers started (this one and two more) and its own Ctrl-C handler back: the study running
        while (len(group_of(process.pid)) < 3 or ignores_interrupt(process.pid)) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert process.poll() is None, "the study ended before its workers started"
        time.sleep(0.5)
        os.killpg(process.pid, signal.SIGINT)
        err = process.communicate(timeout=60)[1]
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == 130   # (128 + SIGINT, the shell's: it was 1, a failure's)
    assert err.strip().splitlines()[-1] == "windtunnel: aborted"
    assert "Traceback" not in err and "ERROR" not in err, err[-2000:]
    time.sleep(2.0)
    assert group_of(process.pid) == []
    assert not (tmp_path / "sweep.csv").exists()
