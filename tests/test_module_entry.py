"""``python -m windtunnel`` runs the command line, also a study on a local cluster (its worker processes import
the main module, ``windtunnel.__main__``, and must not run the command again)."""
import os
import subprocess
import sys

from conftest import EXAMPLES, ROOT


def run_module(*args: str, cwd) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run([sys.executable, "-m", "windtunnel", *args], capture_output=True, text=True, env=env,
                          cwd=cwd, timeout=120)


def test_python_m_windtunnel_runs_a_sweep_on_two_workers(tmp_path):
    assert "Usage: windtunnel" in run_module("--help", cwd=tmp_path).stdout
    out = tmp_path / "sweep.csv"
    done = run_module("sweep", str(EXAMPLES / "alpha.toml"), "--vary", "fins[0].span=20 mm:60 mm:40",
                      "--workers", "2", "-o", str(out), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stderr.strip().splitlines()[-1].startswith("wrote ")
    assert len(out.read_text().splitlines()) == 41 and done.stdout.count("stable") >= 20
