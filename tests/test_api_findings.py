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


def test_a_launch_tilt_in_radians_is_said_in_degrees_and_angle_deg_takes_degrees():
    """Launch(angle=…) is radians beside its bearing's degrees: angle=0.5 meant as 0.5° flew at 28.6°, inside every
    limit, with no word of it. Now fly's and assess's warnings say it first, and angle_deg takes degrees."""
    import math
    rocket = windtunnel.load(ROOT / "examples" / "alpha.toml")
    note = ("Launch.angle 0.5 rad = 28.6° from the vertical (a Launch's angle is in radians; Launch(angle_deg=28.6) "
            "gives it in degrees)")
    assert windtunnel.fly(rocket, launch=windtunnel.Launch(angle=0.5)).to_dict()["warnings"][0] == note
    assert windtunnel.assess(rocket, launch=windtunnel.Launch(angle=0.5)).to_dict()["warnings"][0] == note
    assert windtunnel.Launch(angle_deg=5) == windtunnel.Launch(angle=math.radians(5))
    assert not any("Launch.angle" in w for w in windtunnel.fly(rocket).warnings)   # the design's own: no note
    with pytest.raises(windtunnel.InputError, match="give the tilt once"):
        windtunnel.Launch(angle=0.1, angle_deg=5)
    with pytest.raises(windtunnel.InputError, match="launch.angle_deg: expected degrees"):
        windtunnel.Launch(angle_deg="5")
