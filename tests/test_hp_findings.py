"""Findings of the hp round: what a plugged motor fires (nothing), a motor's length against its mount, the
sign-off's motor as sold, and the words around them."""
import json
import re
from pathlib import Path

import pytest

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
    assert "The H180W-P is plugged" in check["message"] and 'the recovery\'s deploy = "apogee" (its [stage.recovery])' in \
        check["message"]
    dropped = json.loads(run_cli("fly", path, "--json")[1])["flight"]["dropped"][0]
    assert dropped["descent"] == "unopened" and dropped["ejection"] is None
    electronics = write_design(TWO_STAGE.replace("diameter = 610", 'diameter = 610\ndeploy = "apogee"'), "el.toml")
    check, _ = _check(run_cli, electronics, "spent_stage_2")
    assert check["status"] == "warn" and "under its own recovery" in check["message"]


# A 4 in dual deploy (a tester's dd4): a plugged K550W, the drogue at apogee, the main at 150 m (altimeters).
DUAL = """
name = "DD4 K550"
units = { length = "mm", mass = "g" }
finish = "regular"

[[component]]
kind = "nose"
shape = "ogive"
length = 410
diameter = 102
thickness = 2.5
material = "fibreglass"

[[component]]
name = "payload bay"
kind = "body"
length = 250
diameter = 102
thickness = 1.6
material = "blue tube"

[[component]]
name = "main bay"
kind = "body"
length = 500
diameter = 102
thickness = 1.6
material = "blue tube"

[[component]]
name = "av-bay switch band"
kind = "body"
length = 25
diameter = 102
thickness = 1.6
material = "blue tube"

[[component]]
name = "booster"
kind = "body"
length = 760
diameter = 102
thickness = 1.6
material = "blue tube"

[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 250
tip_chord = 90
span = 115
sweep = 140
thickness = 3.2
material = "fibreglass"

[[mass]]
name = "nose weight (clay)"
mass = 250
position = 200

[[mass]]
name = "payload"
mass = 400
position = 540

[[mass]]
name = "main (60in) + harness"
mass = 450
position = 900

[[mass]]
name = "avionics bay (coupler, sled, 2 altimeters, batteries)"
mass = 550
position = 1175

[[mass]]
name = "drogue (24in) + harness"
mass = 200
position = 1350

[[mass]]
name = "motor mount (54 mm tube, 3 rings, retainer)"
mass = 330
position = 1700

[motor]
designation = "K550W-P"
mount_diameter = 54

[[recovery]]
kind = "parachute"
deploy = "apogee"
diameter = 610
cd = 0.8

[[recovery]]
kind = "parachute"
deploy = "altitude"
deploy_altitude = "150 m"
diameter = 1524
cd = 0.8

[[lug]]
kind = "button"
diameter = 12
height = 8
material = "Delrin"
position = 1100

[[lug]]
kind = "button"
diameter = 12
height = 8
material = "Delrin"
position = 1880

[launch]
rail_length = "8 ft"
"""
DROGUE_AT_APOGEE = 'deploy = "apogee"\ndiameter = 610'


def test_a_drogue_left_on_a_plugged_motor_s_charge_says_what_the_altimeter_still_does(write_design, run_cli):
    """Old: "Nothing deploys before landing: it hits the ground at 126 m/s", and fly's "use --eject apogee". The
    altimeter still fires the main at 150 m, falling at about 125 m/s; the drogue's deploy is the field to set."""
    path = write_design(DUAL.replace(DROGUE_AT_APOGEE, "diameter = 610"))
    check, ready = _check(run_cli, path, "deployment")
    assert check["status"] == "fail" and ready == "no-go"
    assert check["message"].startswith("The drogue never deploys: the rocket falls unslowed and the altimeter "
                                       "fires the main at 150 m at about 12")
    assert "The K550W-P is plugged" in check["message"] and \
        'set the drogue\'s deploy = "apogee" (its [[recovery]])' in check["message"]
    code, out, err = run_cli("fly", path)
    assert code == 0 and "the altimeter fires the main at 150 m at about 12" in out and \
        'the drogue\'s deploy = "apogee"' in out, err


def test_a_single_deploy_on_a_plugged_motor_names_it(write_design, run_cli):
    """Old: "Nothing deploys before landing: it hits the ground at 126 m/s." alone."""
    single = DUAL.replace(DROGUE_AT_APOGEE, "diameter = 610").split("[[recovery]]")
    path = write_design(single[0] + "[recovery]" + single[2].replace('deploy = "altitude"\n', "")
                        .replace('deploy_altitude = "150 m"\n', ""))
    check, _ = _check(run_cli, path, "deployment")
    assert check["message"].startswith("Nothing deploys before landing: it hits the ground at") and \
        'The K550W-P is plugged, with no ejection charge to fire the recovery; for an altimeter or a timer set ' \
        'the recovery\'s deploy = "apogee" (its [recovery]).' in check["message"]


REFERENCE = Path(__file__).resolve().parent / "data" / "ork"   # (the bundled copies of OpenRocket's examples)


def test_a_motor_longer_than_its_mount_fails_motor_fit(write_design, run_cli):
    """Old: a K1050W (676 mm) in a K550W's 410 mm mount passed "fits the motor mount's bore", GO, with no key to
    give the mount's length. Now [motor] mount_length holds it: it fails naming what it runs into."""
    mount = "mount_diameter = 54\nmount_length = 410"
    long = write_design(DUAL.replace("K550W-P", "K1050W-P").replace("mount_diameter = 54", mount))
    check, ready = _check(run_cli, long, "motor_fit")
    assert check["status"] == "fail" and ready == "no-go" and check["value"] == pytest.approx(0.676) and \
        check["limit"] == pytest.approx(0.410)
    assert "The K1050W (676 mm long) reaches 266 mm forward of the fore end of its motor mount tube (1535 mm from " \
        "the nose tip)" in check["message"] and "runs past 'drogue (24in) + harness' (1350 mm)" in check["message"]
    check, _ = _check(run_cli, write_design(DUAL.replace("mount_diameter = 54", mount), "fits.toml"), "motor_fit")
    assert check["status"] == "pass" and check["message"] == "The K550W fits the motor mount's bore."
    check, _ = _check(run_cli, write_design(DUAL, "unsaid.toml"), "motor_fit")
    assert check["status"] == "pass" and check["message"].endswith("; its length is not checked.")


def test_an_ork_s_inner_tube_holds_its_motor_s_length(run_cli, tmp_path):
    """The two-stage .ork's 158.75 mm sustainer mount: an I357T (203 mm) reaches 44 mm past it, into the open tube
    ahead (no mass stated there: a warning, OpenRocket's own example configuration); export keeps it."""
    ork = REFERENCE / "two-stage-high-power-rocket.ork"
    code, out, err = run_cli("analyze", ork, "--motor", "1=I357T", "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")
    assert check["status"] == "warn" and "reaches 44.25 mm forward of the fore end of its motor mount tube" in \
        check["message"] and "stands out into the tube ahead" in check["message"], err
    code, _, err = run_cli("export", ork, "-o", tmp_path / "two.toml")
    assert code == 0 and (tmp_path / "two.toml").read_text().count("mount_length = 158.75") == 2, err


def test_a_drogue_larger_than_its_main_is_asked_as_a_swap_not_a_unit(write_design, run_cli):
    """Old: a 1524 mm drogue at apogee over a 610 mm main, "is the main's diameter in cm, not the file's mm? As
    "610 cm" it would land at 1.7 m/s" (a 6.1 m main in a 4 in rocket), a fail. Now the swap is asked."""
    swapped = write_design(DUAL.replace("diameter = 1524", "diameter = 6100").replace("diameter = 610\n",
                                                                                      "diameter = 1524\n")
                           .replace("diameter = 6100", "diameter = 610"))
    check, _ = _check(run_cli, swapped, "descent_rate")
    assert "in cm, not" not in check["message"] and check["status"] == "warn"
    assert "under a 1524 mm drogue and a 610 mm main: the drogue is larger than the main: are their sizes swapped?" \
        in check["message"]


def test_the_motor_is_named_as_sold_and_as_flown(write_design, run_cli):
    """Old: the sign-off named "K550W (bundled)" for the K550W-P and "H128W-8 (bundled)", no product, for an
    H128W-14A drilled to 8 s; a staged header "staged H180W → J350W-14" for the plugged booster."""
    from windtunnel.inputs import load
    from windtunnel.present.report_summary import _bundled_words
    assert _bundled_words(load(write_design(DUAL)).motor) == "K550W-P (bundled)"
    drilled = DUAL.replace('designation = "K550W-P"', 'designation = "H128W-14A"\ndelay = 8').replace(
        "mount_diameter = 54", "mount_diameter = 29")
    assert _bundled_words(load(write_design(drilled, "h128.toml")).motor) == "H128W-14A drilled to 8 s (bundled)"
    code, out, err = run_cli("analyze", write_design(TWO_STAGE, "two.toml"))
    assert "staged H180W-P → J350W-14" in out, err


def test_an_adjustable_delay_drilled_to_0_is_told_to_drill_to_the_best(write_design, run_cli):
    """Old: "The H128W-0 is a booster motor … fly a H128W-11" for an H128W-14A drilled to 0 s (a reload)."""
    drilled = DUAL.replace('designation = "K550W-P"', 'designation = "H128W-14A"\ndelay = 0').replace(
        "mount_diameter = 54", "mount_diameter = 29").replace(DROGUE_AT_APOGEE, "diameter = 610")
    check, _ = _check(run_cli, write_design(drilled), "ejection_delay")
    assert check["status"] == "fail" and check["message"].startswith(
        "The H128W-14A drilled to 0 s: its charge fires at burnout") and "booster" not in check["message"]
    assert re.search(r"; drill it to \d+ s instead \(the maker's delay drilling tool\)\.$", check["message"])
    from windtunnel.sentences import article as _article
    assert [_article(w) for w in ("H128W-11", "J350W-14", "8 s", "F15-4")] == ["an", "a", "an", "an"]


INCH_H128 = DUAL.replace('designation = "K550W-P"', 'designation = "H128W-14A"\ndelay = 8').replace(
    "mount_diameter = 54", 'mount_diameter = "29 mm"')


def test_the_small_words_of_the_motor(write_design, run_cli):
    """An inch file's "29 mm (1.14173 in) motor  1.14173 in bore" (a motor as wide as its bore: six digits);
    [[motor]] twice "expected a table, got [{…}]"; delay = "6-10" "unknown time unit '-10'"; "a 8 s delay"."""
    inch = INCH_H128.replace('units = { length = "mm", mass = "g" }', 'units = { length = "in", mass = "g" }')
    inch = re.sub(r"^(length|diameter|position|root_chord|tip_chord|span|sweep|height) = ([0-9.]+)$",
                  lambda m: f"{m[1]} = {float(m[2]) / 25.4:.4g}", inch, flags=re.M)
    inch = re.sub(r"^thickness = ([0-9.]+)$", lambda m: f"thickness = {float(m[1]) / 25.4:.3g}", inch, flags=re.M)
    code, out, err = run_cli("analyze", write_design(inch, "inch.toml"))
    row = next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))
    assert "29 mm (1.1 in) motor  1.1 in bore" in row and "1.14173" not in out, err or row
    twice = INCH_H128.replace("[motor]", "[[motor]]") + '\n[[motor]]\ndesignation = "H128W-14A"\n'
    code, _, err = run_cli("analyze", write_design(twice, "twice.toml"))
    assert code == 2 and "motor: given 2 times ([[motor]]) where one table is read: a design holds one motor (a " \
        "cluster comes from an .ork); write one [motor] table" in err, err
    code, _, err = run_cli("analyze", write_design(INCH_H128.replace("delay = 8", 'delay = "6-10"'), "d.toml"))
    assert code == 2 and "motor.delay: '6-10' lists several delays" in err and "give the one flown, delay = 6" in err
    code, _, err = run_cli("analyze", write_design(INCH_H128.replace('"H128W-14A"\ndelay = 8', '"H128W-8A"'), "a.toml"))
    assert code == 2 and "no bundled H128W offers an 8 s delay" in err, err
