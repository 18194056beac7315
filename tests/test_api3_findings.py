"""The Python API as a first-time user types it: its imports, its angles, its slips (the api3 stop)."""
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALPHA = ROOT / "examples" / "alpha.toml"


def test_the_api_loads_no_command_module():
    """api.py imported commands.common (motored, to_json) and commands.fly (no_design_cg): the API hung on the
    command line's modules. A --motor load, a refused launch_cg, a flight and its JSON now load none of them."""
    code = ("import sys, windtunnel\n"
            f"r = windtunnel.load({str(ALPHA)!r}, motors='C6-3')\n"
            "try:\n    windtunnel.fly(r, launch_cg=0.2)\nexcept windtunnel.InputError as e:\n    print(e.field)\n"
            "windtunnel.to_json(windtunnel.fly(r))\n"
            "print(sorted(m for m in sys.modules if m.startswith('windtunnel.commands') or m == 'windtunnel.cli'))\n")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["launch_cg", "[]"], run.stdout
