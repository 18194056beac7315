"""Tester "design"'s third findings: a [[mass]] pasted twice that flips the verdict, a fin span typed as the
width tip to tip under 3 diameters, a streamer's unit hint of a streamer no one builds, a mount longer than the
rocket, and a whole mm file labelled in inches."""
from __future__ import annotations

import json

# Estes Alpha III (#1256) as the tester wrote it: MARGINAL 0.87 cal, NO-GO, as it stands.
ALPHA = """name = "Alpha III"
units = {{ length = "{unit}", mass = "g" }}
motor = {{ designation = "C6-5", mount_diameter = 18 }}
recovery = {{ kind = "parachute", diameter = 305 }}

# BT-50 and its plastic ogive
[[component]]
kind = "nose"
shape = "ogive"
length = 70
diameter = 24.8
thickness = 1.0
material = "polystyrene"

[[component]]
kind = "body"
length = 242
diameter = 24.8
thickness = 0.35
material = "cardboard"

[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 57
tip_chord = 25
span = {span}
sweep = 35
thickness = 2
material = "polystyrene"

[[mass]]
name = "parachute"
mass = 6
position = 120
{extra}"""

CHUTE = """
[[mass]]
name = "parachute"
mass = 6
position = 120
"""


def alpha(tmp_path, name="a.toml", unit="mm", span=45, extra=""):
    path = tmp_path / name
    path.write_text(ALPHA.format(unit=unit, span=span, extra=extra))
    return path


def ready_line(out: str) -> str:
    return next(line for line in out.splitlines() if line.strip().startswith("ready:"))


def test_a_mass_pasted_twice_that_flips_the_verdict_is_incomplete_and_leads(run_cli, tmp_path):
    """The Alpha's 6 g parachute given twice read GO at 1.38 cal, the 'pasted twice?' warning second; given once it
    is 0.87 cal, NO-GO. One reading GO, the other NO-GO: ready is incomplete, that warning its line."""
    code, out, err = run_cli("analyze", alpha(tmp_path, extra=CHUTE))
    assert code == 0, err
    line = ready_line(out)
    assert "INCOMPLETE — One reading of the design is GO, the other NO-GO: 'parachute' (6 g at 120 mm) is given " \
           "2 times" in line, line
    assert "(each given once, the launch margin is 0.87 cal, not 1.38); that is below the 1 cal required" in line
    code, out, err = run_cli("analyze", alpha(tmp_path, extra=CHUTE), "--json")
    data = json.loads(out)
    assert data["ready"] == "incomplete"
    assert [c["name"] for c in data["checks"] if c.get("undecided")] == ["size"]


def test_a_mass_twice_that_decides_nothing_stays_a_warning(run_cli, tmp_path):
    """A 1 g tag pasted twice at the CG's side of a stable rocket: the margin given once passes too, a warning."""
    tag = '\n[[mass]]\nname = "tag"\nmass = 1\nposition = 150\n'
    code, out, err = run_cli("analyze", alpha(tmp_path, span=60, extra=tag + tag))
    size = next(line for line in out.splitlines() if line.strip().startswith("size "))
    assert " warn " in size and "'tag' (1 g at 150 mm) is given 2 times" in size, size
    assert "One reading" not in out and "INCOMPLETE" not in ready_line(out), out
