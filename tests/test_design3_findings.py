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


# LOC-IV-like: a 4 in tube, 43 in long, three 3.5 in plywood fins, a G64: 0.47 cal, NO-GO, as built.
LOC = """name = "LOC-IV"
units = {{ length = "in", mass = "oz" }}
motor = {{ designation = "G64-8", mount_diameter = "29 mm", mount_length = {mount} }}
recovery = {{ kind = "parachute", diameter = 36 }}

[[component]]
kind = "nose"
shape = "ogive"
length = 13
diameter = 4.0
thickness = "2 mm"
material = "polystyrene"

[[component]]
kind = "body"
length = 30
diameter = 4.0
thickness = 0.05
material = "kraft phenolic"

[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 8
tip_chord = 3.5
span = {span}
sweep = 3.5
thickness = "1/8 in"
material = "birch plywood"

[[mass]]
name = "chute"
mass = 4
position = 18

[[mass]]
name = "mount, rings"
mass = 5
position = 36
"""


def loc(tmp_path, span=3.5, mount=7.5, name="loc.toml"):
    path = tmp_path / name
    path.write_text(LOC.format(span=span, mount=mount))
    return path


def test_a_span_typed_tip_to_tip_under_3_diameters_warns(run_cli, tmp_path):
    """span = 11 (2 × 3.5 + 4.0 in, the width tip to tip: 2.75 diameters) read GO at 1.64 cal with no word of the
    span, from 3 diameters up alone warned of; read as built (3.5 in) it is 0.47 cal, NO-GO. Under 3 diameters,
    where some built fins reach, it warns, not undecided: a real rocket so built whose fins it needs would be
    INCOMPLETE with no way out (the Alpha III with 65 mm fins, 2.6 diameters: read so 20 mm)."""
    code, out, err = run_cli("analyze", loc(tmp_path, span=11))
    assert code == 0, err
    line = ready_line(out)
    assert "GO — 3 warnings, the first: '3 trapezoidal fins' span 11 in, 2.8 diameters of the 4 in body they stand " \
           "on, where most built fins span under 2.5" in line, line
    assert "span = 3.5 (read so, the launch margin is 0.47 cal, not 1.64)" in line
    fins = next(x for x in out.splitlines() if x.strip().startswith("fins "))
    assert " warn " in fins, fins
    # what span was read is said under the components
    assert "  3 trapezoidal fins: span 11.00 in, the body's surface to the tip (2.75 body diameters; the tips " \
           "26.00 in across)" in out, out
    code, out, err = run_cli("analyze", alpha(tmp_path, span=65), "--json")
    data = json.loads(out)
    fins = [c for c in data["checks"] if c["name"] == "fins" and "tip to tip" in c["message"]]
    assert "span = 20.1 (read so, the launch margin is -0.72 cal, not 1.03)" in fins[0]["message"], fins
    assert data["ready"] == "go" and [c["status"] for c in fins] == ["warn"] and not fins[0].get("undecided")


def test_a_wide_span_that_decides_nothing_is_said_not_warned(run_cli, tmp_path):
    """2.5–3 diameters, built by a few (a Centuri Arrow 300's 2.8): where the tip-to-tip reading passes too (the Alpha
    with 65 mm fins and 20 g of clay in the nose: 3.34 cal, read so 1.84), an info row, not a warning, and GO: no
    crying wolf on a real rocket with wide fins. Under 2.5 diameters nothing is said of the span."""
    clay = '\n[[mass]]\nname = "clay"\nmass = 20\nposition = 30\n'
    code, out, err = run_cli("analyze", alpha(tmp_path, span=65, extra=clay), "--json")
    assert code == 0, err
    data = json.loads(out)
    fins = [c for c in data["checks"] if c["name"] == "fins" and "tip to tip" in c["message"]]
    assert [c["status"] for c in fins] == ["info"] and not fins[0].get("undecided"), fins
    assert "span = 20.1 (read so, the launch margin is 1.84 cal, not 3.34)" in fins[0]["message"]
    assert data["ready"] == "go"
    code, out, err = run_cli("analyze", alpha(tmp_path, span=60, extra=clay), "--json")
    assert not [c for c in json.loads(out)["checks"] if c["name"] == "fins" and "tip to tip" in c["message"]]


def streamer(tmp_path, length, width, name="s.toml"):
    path = alpha(tmp_path, name=name)
    path.write_text(path.read_text().replace('recovery = { kind = "parachute", diameter = 305 }',
                                             f'recovery = {{ kind = "streamer", length = {length}, width = {width} }}'))
    return path


def test_a_streamer_unit_hint_names_no_streamer_longer_than_five_rocket_lengths(run_cli, tmp_path):
    """A 600 × 50 mm streamer on a 525 mm rocket was asked "600 cm?", a 6 m strip no one flies; on the 312 mm Alpha a
    200 mm one was offered as 200 cm (6.4 lengths). A 100 mm one read as 100 cm (1 m, 3.2 lengths) still is."""
    code, out, err = run_cli("analyze", streamer(tmp_path, 200, 20))
    descent = next(line for line in out.splitlines() if line.strip().startswith("descent_rate"))
    assert "It lands at 29.2 m/s, more than twice the 6 m/s that damages a model: its streamer hardly slows it" \
           in descent and "not the file's mm" not in descent, descent
    code, out, err = run_cli("analyze", streamer(tmp_path, 100, 10))
    descent = next(line for line in out.splitlines() if line.strip().startswith("descent_rate"))
    assert "is its length and width in cm, not the file's mm? As \"100 cm\" it would land at 4.3 m/s" in descent


def test_a_mount_longer_than_the_rocket_is_refused_with_its_reading(run_cli, tmp_path):
    """`mount_length = 190` (meant mm) in an inch file: a 4.83 m mount in a 1.09 m rocket read `motor_fit pass`, the
    motor's reach past it checked against nothing. Refused, naming the unit it fits in; 7.5 in is flown."""
    path = loc(tmp_path, mount=190)
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err
    assert err.strip() == (f"windtunnel: error: {path}: motor.mount_length: 190 in is longer than the rocket ahead "
                           "of the mount's aft end (43 in from the nose tip); did you mean 190 mm?"), err
    written = loc(tmp_path, mount='"190 in"', name="written.toml")
    code, out, err = run_cli("analyze", written)
    assert code == 2 and err.strip().endswith("(43 in from the nose tip)"), err
    assert run_cli("analyze", loc(tmp_path, mount=7.5, name="ok.toml"))[0] == 0


def test_a_whole_mm_file_labelled_in_or_cm_is_named_by_its_motor(run_cli, tmp_path):
    """The Alpha's mm numbers under units "in" read STABLE 1.38 cal, a 7.9 m, 322.8 kg rocket, NO-GO only as the C6
    cannot lift it, its motor "loose" in an 18 in bore (an adapter?). The motor is a real length: it says the file is
    in mm, naming the units line; so for "cm" (10 times)."""
    for unit, times in (("in", "25.4"), ("cm", "10")):
        code, out, err = run_cli("analyze", alpha(tmp_path, name=f"{unit}.toml", unit=unit))
        assert code == 0, err
        fit = next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))
        assert " FAIL " in fit and f"{times} times its width, where none is built over 3: are the file's lengths " \
            f"in mm, not {unit}? Read so the rocket is 312 mm long, the motor mount's bore 18 mm: change the units " \
            'line to length = "mm".' in fit, fit
        assert "NO-GO" in ready_line(out)


INCH_KIT = """name = "inch kit"
units = { length = "cm", mass = "oz" }
[[component]]
kind = "nose"
shape = "ogive"
length = 2.75
diameter = 0.976
thickness = 0.06
material = "polystyrene"
[[component]]
kind = "body"
length = 7.75
diameter = 0.976
thickness = 0.02
material = "cardboard"
[[fins]]
kind = "trapezoidal"
count = 3
root_chord = 2
tip_chord = 1.25
span = 2
sweep = 0.75
thickness = 0.0625
material = "balsa"
[motor]
designation = "C6-5"
mount_diameter = 0.736
[recovery]
kind = "parachute"
diameter = 12
"""


def test_a_whole_inch_file_labelled_cm_is_named_by_its_too_narrow_bore(run_cli, tmp_path):
    """An inch kit's numbers under units "cm" read "The C6 is 1.8 cm wide, the motor mount's bore only 0.736 cm: it
    does not fit", no word of the slip: its tube is as narrow, so no reading of the bore alone fits. Read as inches
    the bore is 18.7 mm, the C6's own, and the units line is named; a bore that is just too small is not."""
    path = tmp_path / "kit.toml"
    path.write_text(INCH_KIT, "utf-8")
    code, out, err = run_cli("analyze", path)
    assert code == 0, err
    assert "it does not fit; are the file's lengths in in, not cm? Read so the rocket is 10.5 in long, the motor " \
        'mount\'s bore 0.736 in: change the units line to length = "in"' in ready_line(out), out
    small = tmp_path / "small.toml"
    small.write_text(INCH_KIT.replace('"cm"', '"in"').replace("0.736", "0.5"), "utf-8")
    code, out, err = run_cli("analyze", small)
    assert code == 0 and "does not fit" in ready_line(out) and "units line" not in ready_line(out), out


def test_a_wide_tube_round_its_motor_with_no_mount_is_no_unit_slip(run_cli, tmp_path):
    """A 4 in tube round a 29 mm motor with no mount_diameter (3.5 times; in cm a 40 mm bore, and 43 cm a rocket too)
    keeps its own warning: 43 in is a usual length, so the inches are not called into question."""
    path = loc(tmp_path)
    path.write_text(path.read_text().replace('mount_diameter = "29 mm", ', ""))
    code, out, err = run_cli("analyze", path)
    fit = next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))
    assert " warn " in fit and "with no motor mount" in fit and "units line" not in fit, fit
