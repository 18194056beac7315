"""A range safety officer's and a teacher's findings (round g): a measured CG labelled as assumed; the whole
rocket, weighed, typed in as one more part; a chute opened by the charge of no motor."""
from __future__ import annotations

import windtunnel
from windtunnel import plausibility
from windtunnel.plausibility import masses

from conftest import EXAMPLES, ROOT, analyzed

MESH = ROOT / "meshes" / "alpha.stl"          # a bare mesh: its build, so its CG, only assumed
ALPHA = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")


def test_a_cg_given_with_cg_is_not_called_assumed_by_pivot(run_cli):
    """pivot meshes/alpha.stl --cg 184mm listed "CG (launch) 184.0 mm (assumed: as solid PLA)", and its plot's legend
    and the report's angle-of-attack and Mach pages said the same, where page 1 says "given, --cg": the point was
    measured, only the mass is assumed. (The bare mesh's CG stays "assumed": test_trial_findings.)"""
    code, out, err = run_cli("pivot", MESH, "--cg", "184 mm")
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.strip().startswith("CG"))
    assert row.rstrip().endswith("184.0 mm") and "assumed" not in row, row


def test_the_whole_rocket_weighed_and_typed_as_a_mass_item_is_asked_about(run_cli, write_design):
    """The Alpha with fins of 27 mm span (0.78 cal, NO-GO) and the finished rocket weighed, 42 g, typed in as a
    [[mass]] at the tube's middle: it was flown at 84.6 g, STABLE 1.77 cal, GO, with no word. Now the item is
    named as weighing what the rest does, with the margin without it; the verdict rests on which is meant."""
    small = ALPHA.replace("span = 50 ", "span = 27 ", 1)
    assert small != ALPHA
    whole = '\n[[mass]]\nname = "rocket"\nmass = 42\nposition = 135\n'
    data, checks = analyzed(run_cli, write_design(small + whole))
    assert data["ready"] == "incomplete", data["ready"]
    size = checks["size"]
    assert size["undecided"] is True and size["status"] == "warn"
    assert "'rocket' (42 g) weighs as much as all the rest of the rocket (42.6 g with its motor)" in size["message"]
    assert "without it the launch margin is 0.78 cal, not 1.77" in size["message"]
    # weighed without its motor (20 g for a 20.4 g airframe): asked about too; a payload that weighs a part of the
    # rocket, or a nose weight as heavy as the rest (inside the nose cone: 25 g of lead in a 28 g rocket is built), not
    empty = write_design(ALPHA + whole.replace("42", "20"), "empty.toml")
    empty = masses._whole_rocket_masses(windtunnel.load(empty))
    assert [f.status for f in empty] == ["warn"] and "(20.4 g without its motor)" in empty[0].message
    for item, name in ((whole.replace("42", "12"), "payload.toml"),            # a part of the rocket's weight
                       (whole.replace("position = 135", "position = 40"), "lead.toml")):   # a nose weight
        assert masses._whole_rocket_masses(windtunnel.load(write_design(ALPHA + item, name))) == []


def test_a_design_with_no_motor_is_not_said_to_open_its_chute_at_the_motor_s_charge(write_design):
    """alpha.toml without its [motor]: page 1 read "Recovery: parachute Ø 300.0 mm, Cd 0.8, at the motor's ejection
    charge." beside "Motor: none in the design". It now says no charge fires it; the Alpha's line is as it was."""
    from windtunnel.present.recovery_text import devices_text
    start, end = ALPHA.index("[motor]"), ALPHA.index("[recovery]")
    bare = windtunnel.load(write_design(ALPHA[:start] + ALPHA[end:], "bare.toml"))
    assert bare.motor is None
    assert devices_text(bare, "mm") == ("parachute Ø 300.0 mm, Cd 0.8, at the motor's ejection charge (no motor "
                                        "flown: no charge to fire it)")
    alpha = windtunnel.load(EXAMPLES / "alpha.toml")
    assert devices_text(alpha, "mm") == "parachute Ø 300.0 mm, Cd 0.8, at the motor's ejection charge"


BERTHA_MM_FINS = """\
name = "Bertha, fins measured in mm"
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
shape = "ogive"
length = 4.75
diameter = 1.637
material = "balsa"
[[component]]
kind = "body"
length = 24
diameter = 1.637
thickness = 0.021
material = "cardboard"
[[fins]]
count = 4
root_chord = ROOT
tip_chord = 2
span = 57
sweep = 2
thickness = 0.125
material = "balsa"
"""


def test_fins_measured_in_mm_in_an_inch_file_are_asked_about_in_mm(run_cli, write_design):
    """An inch file whose fins were measured with a metric ruler: a 102 root was refused as "longer than the 28.75 in
    rocket", a 57 span read NO-GO "check the span", neither naming the mm it fits as. Both now ask."""
    code, _, err = run_cli("analyze", write_design(BERTHA_MM_FINS.replace("ROOT", "102"), "root.toml"))
    assert code == 2 and err.rstrip().endswith("it reaches ahead of the nose tip; did you mean 102 mm?"), err
    rocket = windtunnel.load(write_design(BERTHA_MM_FINS.replace("ROOT", "4"), "span.toml"))
    span = [f for f in plausibility.review(rocket) if f.name == "fins" and f.status == "fail"]
    assert [f.message.endswith("check the span; did you mean 57 mm (2.244 in)?") for f in span] == [True], span
