"""Findings of the tester "mach": a flight past Mach 3 in the studies (a bug to batch and sweep, left out of a
dispersion's probabilities), tube fins' margin past Mach 0.9, a booster motor through the sustainer's."""
from __future__ import annotations

import json

from conftest import ROOT

# A 75 mm minimum-diameter rocket on an AMW M3000ST: Mach 3.03 with a 300 g payload, 2.91 with 600 g.
_DART = """name = "M3000 dart"
units = { length = "mm", mass = "g" }
finish = "smooth"
fin_section = "wedge"
[[component]]
kind = "nose"
shape = "vonkarman"
length = 400
diameter = 79
thickness = 2
material = "fibreglass"
[[component]]
kind = "body"
length = 1300
diameter = 79
thickness = 1.9
material = "fibreglass"
[[fins]]
kind = "trapezoidal"
count = 4
root_chord = 200
tip_chord = 60
span = 85
sweep = 140
thickness = 4
material = "fibreglass"
[[mass]]
name = "avionics and recovery"
mass = {payload}
position = 450
[motor]
designation = "M3000ST-P"
[recovery]
kind = "parachute"
deploy = "apogee"
diameter = 1500
cd = 0.8
"""


def test_a_study_row_past_mach_3_is_not_assessed_not_a_bug(run_cli, write_design):
    """batch (and sweep) put analyze's own refusal, "the flight reaches Mach 3.03, above 3, the range the
    aerodynamics and drag cover", in the row as "internal error (a bug, please report it): ValueError: …" and
    exited 3; it is a limit of the methods: now "not assessed: …", and no bug is counted."""
    path = write_design(_DART.replace("{payload}", "300"), "dart.toml")
    code, out, err = run_cli("batch", path, "--workers", "1", "--json")
    row = json.loads(out)["rows"][0]
    assert code != 3 and "internal error" not in err, err
    assert row["error"].startswith("not assessed: the flight reaches Mach 3.03, above 3, the range the aerodynamics")


def test_a_dispersion_counts_its_samples_past_mach_3_as_incomplete(run_cli, write_design, tmp_path):
    """At Mach 2.91 with ±4 % impulse, 6 of 40 samples pass Mach 3: they were "internal error" rows left out of
    the probabilities ("P(no-go) 0.0 %" from the 34 others, nothing said of the 15 % the model cannot judge). Now
    each is incomplete, counted in P(incomplete), and the summary says why."""
    path = write_design(_DART.replace("{payload}", "600"), "near.toml")
    written = tmp_path / "near.json"
    code, text, err = run_cli("dispersion", path, "-n", "4", "--impulse", "±4%", "--workers", "1", "-o", written)
    assert code == 0 and "internal error" not in err, err
    data = json.loads(written.read_text(encoding="utf-8"))
    summary, rows = data["summary"], data["rows"]
    fast = [r for r in rows if r["error"]]
    assert len(fast) == 1 and fast[0]["ready"] == "incomplete"
    assert fast[0]["error"].startswith("not assessed: the flight reaches Mach 3.0")
    assert summary["assessed"] == 4 and summary["past_mach_range"] == 1 and summary["p_incomplete"] == 0.25
    assert ("1 sample(s) could not be flown (see their error in -o); 1 past the Mach range the methods cover, not "
            "assessed: incomplete, and counted so below") in text
    assert "P(incomplete) 25.0 %" in text and "judged without a flight" not in text


# 57.5 mm on a J540R (Mach 1.14) with six 80 mm tube fins: GO at 2.82 cal on the old code.
_TUBES = """name = "Supersonic tube fins"
units = { length = "mm", mass = "g" }
finish = "smooth"
[[component]]
kind = "nose"
shape = "vonkarman"
length = 285
diameter = 57.5
thickness = 2
material = "fibreglass"
[[component]]
kind = "body"
length = 700
diameter = 57.5
thickness = 1.7
material = "fibreglass"
[[tube_fins]]
count = 6
length = 80
thickness = 1.5
material = "fibreglass"
[[mass]]
name = "avionics and recovery"
mass = 220
position = 330
[motor]
designation = "J540R-P"
[recovery]
kind = "parachute"
deploy = "apogee"
diameter = 1200
cd = 0.8
"""


def test_tube_fins_margin_past_mach_0_9_is_not_assessed(run_cli, write_design):
    """Tube fins lift by Ribner's subsonic ring-wing slope at every Mach (20 /rad from Mach 0 to 3), which analyze
    --mach 1.2 itself says has no transonic or supersonic method here; yet the go / no-go's margin at max Mach
    (1.14) passed, "3.63 cal", and read GO with no word of it. Now no margin rests on it there: incomplete, saying
    why, as for fins whose supersonic lift is not covered; the fin-flutter warning at Mach 1.14 stays."""
    path = write_design(_TUBES, "tubes.toml")
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    checks = {c["name"]: c for c in data["checks"]}
    assert data["verdict"] == "incomplete" and data["ready"] == "incomplete"
    assert "margin_max_mach" not in checks and checks["coverage"]["status"] == "fail"
    assert ("'6 tube fins': at Mach 1.14 tube fins lift by Ribner's subsonic ring-wing slope, and no transonic or "
            "supersonic method for them is here") in checks["coverage"]["message"]
    assert checks["fin_flutter"]["status"] == "warn" and round(checks["fin_flutter"]["value"], 2) == 1.14
    out = run_cli("analyze", path, "--mach", "1.2")[1]
    assert ("tube fins: their ring-wing lift slope is the subsonic one at Mach 1.2 too (no transonic or supersonic "
            "method for them here), and no margin in flight is taken at such a Mach") in out
    assert "upper bound" not in out   # (a fin's uncovered lift is; the tubes' is not known either way)
    out = run_cli("analyze", path, "--mach-sweep")[1]   # its table of constant rows said so, as the report's page
    assert "the body terms do not change; the tube fins' subsonic slope at every Mach)" in out


def test_tube_fins_below_mach_0_9_keep_their_margin_in_flight(run_cli, write_design):
    """The same rocket on a G80 stays subsonic: its margins at max Mach are given as before."""
    path = write_design(_TUBES.replace("J540R-P", "G80-4T").replace('deploy = "apogee"\n', ""), "slow.toml")
    data = json.loads(run_cli("analyze", path, "--json")[1])
    checks = {c["name"]: c for c in data["checks"]}
    assert data["at_max_mach"]["mach"] < 0.9 and "coverage" not in checks
    assert checks["margin_max_mach"]["status"] == "pass"


def test_a_booster_motor_running_into_the_sustainer_s_motor_is_no_go(run_cli):
    """two-stage-high-power-rocket.ork with --motor 1=J825R-P --motor 2=J800-P (a 1219 mm hybrid in the booster's
    159 mm mount): the J800 (832–2051 mm) ran through the sustainer's J825R (937–1416 mm) and read GO, warned only that
    "it stands out into the tube ahead"; a design file's stack is refused for it. Now motor_fit fails, naming both;
    the file's own motors still fit."""
    ork = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"
    data = json.loads(run_cli("analyze", ork, "--motor", "1=J825R-P", "--motor", "2=J800-P", "--json")[1])
    fit = next(c for c in data["checks"] if c["name"] == "motor_fit")
    assert data["ready"] == "no-go" and fit["status"] == "fail"
    assert fit["message"].startswith("The J800 (831.8–2051 mm from the nose tip) runs 479 mm into the J825R carried "
                                     "unlit (937–1416 mm): two motors cannot share a tube")
    data = json.loads(run_cli("analyze", ork, "--json")[1])
    assert next(c for c in data["checks"] if c["name"] == "motor_fit")["status"] == "pass"


def test_a_mach_just_past_the_range_is_said_as_typed_and_minus_0_as_0(run_cli):
    """--mach 3.0000000001 was refused as "3 is outside 0–3"; --mach -0 printed "Mach -0" in the header."""
    code, out, err = run_cli("analyze", ROOT / "examples" / "supersonic.toml", "--mach", "3.0000000001")
    assert code == 2 and "--mach: 3.0000000001 is outside 0–3" in err
    code, out, err = run_cli("analyze", ROOT / "examples" / "supersonic.toml", "--mach", "-0")
    assert code == 0 and "diameter 57.5 mm, Mach 0\n" in out
