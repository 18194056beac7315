"""Findings of the API's testers: a part alone refused as such before its missing motor."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import windtunnel

ROOT = Path(__file__).resolve().parents[1]
NOSE = Path("/work/shared/reference/realmesh/olx_nose.stl")
needs_nose = pytest.mark.skipif(not NOSE.is_file(), reason="the real meshes are not here")
PART_ALONE = "model: not of the whole rocket, and a flight needs every part: a nose cone alone"


@needs_nose
def test_fly_of_a_nose_cone_alone_names_the_part_not_the_motor():
    """A nose cone's mesh (no motor) was refused as "motor: none, and a flight needs one": a motor would not make
    it a rocket."""
    with pytest.raises(ValueError) as got:
        windtunnel.fly(windtunnel.load(NOSE))
    assert PART_ALONE in str(got.value) and "motor: none" not in str(got.value)
    run = subprocess.run([sys.executable, "-m", "windtunnel", "fly", str(NOSE)], capture_output=True, text=True,
                         cwd=ROOT, env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"})
    assert run.returncode == 2 and PART_ALONE in run.stderr and "motor: none" not in run.stderr
