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

pytestmark = pytest.mark.skipif(not hasattr(os, "killpg"), reason="POSIX process groups")


def group_of(pgid: int) -> list[int]:
    """The processes of process group ``pgid`` (ps)."""
    listing = subprocess.run(["ps", "-eo", "pid=,pgid="], capture_output=True, text=True).stdout.split()
    pairs = zip(listing[::2], listing[1::2])
    return [int(pid) for pid, group in pairs if int(group) == pgid]


def test_ctrl_c_stops_a_study_on_a_local_cluster_in_one_line(tmp_path):
    process = subprocess.Popen([sys.executable, str(ROOT / "cli.py"), "sweep", str(EXAMPLES / "alpha.toml"),
                                "--vary", "fins[0].span=20 mm:60 mm:100", "--vary", "fins[0].root_chord=40 mm:80 mm:100",
                                "--workers", "2", "-o", str(tmp_path / "sweep.csv")],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while len(group_of(process.pid)) < 3 and time.monotonic() < deadline:   # this one and two workers
            time.sleep(0.2)
        assert process.poll() is None, "the study ended before its workers started"
        time.sleep(1.0)   # the workers at work
        os.killpg(process.pid, signal.SIGINT)
        err = process.communicate(timeout=60)[1]
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode != 0
    assert err.strip().splitlines()[-1] == "windtunnel: aborted"
    assert "Traceback" not in err and "ERROR" not in err, err[-2000:]
    time.sleep(2.0)
    assert group_of(process.pid) == []
    assert not (tmp_path / "sweep.csv").exists()
