"""Findings of the hp round: what a plugged motor fires (nothing), a motor's length against its mount, the
sign-off's motor as sold, and the words around them."""
import json

# A 3 in two-stage (a tester's ts3): a timer-lit J350W sustainer over an H180W booster with its own parachute
# left on the motor's charge (deploy's default).
TWO_STAGE = """
name = "TS3 H-J"
units = { length = "mm", mass = "g" }

[[stage]]
name = "sustainer"
ignition = "burnout"
ignition_delay = 0.5

[[stage.component]]
kind = "nose"
shape = "ogive"
length = 300
diameter = 79
thickness = 2
material = "fibreglass"

[[stage.component]]
kind = "body"
length = 1000
diameter = 79
thickness = 1.6
material = "blue tube"

[[stage.fins]]
count = 3
root_chord = 180
tip_chord = 70
span = 80
sweep = 100
thickness = 3.2
material = "fibreglass"

[[stage.mass]]
name = "timer/altimeter bay"
mass = 250
position = 420

[[stage.mass]]
name = "36in chute + harness"
mass = 250
position = 650

[[stage.mass]]
name = "38 mm mount"
mass = 150
position = 1120

[stage.motor]
designation = "J350W-14"
mount_diameter = 38

[stage.recovery]
kind = "parachute"
diameter = 914
cd = 0.8

[[stage.lug]]
kind = "button"
diameter = 12
height = 8
material = "Delrin"
position = 800

[[stage]]
name = "booster"

[[stage.component]]
kind = "body"
length = 450
diameter = 79
thickness = 1.6
material = "blue tube"

[[stage.fins]]
count = 3
root_chord = 200
tip_chord = 80
span = 100
sweep = 110
thickness = 3.2
material = "fibreglass"

[[stage.mass]]
name = "booster chute 24in + interstage coupler"
mass = 220
position = 1380

[[stage.mass]]
name = "29 mm mount"
mass = 100
position = 1600

[stage.motor]
designation = "H180W-P"
mount_diameter = 29

[stage.recovery]
kind = "parachute"
diameter = 610
cd = 0.8

[[stage.lug]]
kind = "button"
diameter = 12
height = 8
material = "Delrin"
position = 1700

[launch]
rail_length = "8 ft"
"""


def _check(run_cli, path, name):
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    return next(c for c in data["checks"] if c["name"] == name), data["ready"]


def test_a_plugged_booster_s_parachute_on_its_charge_never_opens(write_design, run_cli):
    """Old: flown opening at apogee, "lands at 8.0 m/s under its own recovery", GO. Nothing fires it: it comes
    in ballistic, and the fail names the plugged motor and the field for electronics."""
    path = write_design(TWO_STAGE)
    check, ready = _check(run_cli, path, "spent_stage_2")
    assert check["status"] == "fail" and ready == "no-go"
    assert "The H180W-P is plugged" in check["message"] and 'deploy = "apogee" in its [stage.recovery]' in \
        check["message"]
    dropped = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    assert dropped["descent"] == "unopened" and dropped["ejection"] is None
    electronics = write_design(TWO_STAGE.replace("diameter = 610", 'diameter = 610\ndeploy = "apogee"'), "el.toml")
    check, _ = _check(run_cli, electronics, "spent_stage_2")
    assert check["status"] == "warn" and "under its own recovery" in check["message"]
