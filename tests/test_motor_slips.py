"""Motor slips that read as another rocket or another motor, and the report's sign-off of the motor file (tester
"flyer"'s and "teach"'s findings): each once a confident answer, now a no-go, a warning or a refusal."""
import dataclasses
import json
from pathlib import Path

import pytest

import windtunnel

from conftest import EXAMPLES, ROOT

MOTORS = ROOT / "tests" / "data" / "motors"   # the testers' files: the C6 curve named D12, cut short, doubled
ALPHA = (EXAMPLES / "alpha.toml").read_text("utf-8")


def alpha(tmp_path, *replacements, name: str = "rocket.toml") -> Path:
    """examples/alpha.toml with each (old, new) replaced once, written to ``tmp_path``."""
    text = ALPHA
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / name
    path.write_text(text, "utf-8")
    return path


POSITION = ("# position = 270 ", "position = {} # ")
TINY_FINS = ("span = 50 ", "span = 20 ")   # the teach tester's tiny_front: 0.03 cal flush, NO-GO


def analyze_json(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def checks(data: dict) -> dict:
    return {c["name"]: c for c in data["checks"]}


# --- 1. a [motor] position meant as the motor's front ----------------------------------------------------------

def test_a_position_that_puts_the_motor_flush_when_read_as_its_front_is_no_go(run_cli, tmp_path):
    """`position = 200` in the 270 mm Alpha (270 - 70: where the C6's front is, flush with the tail) read 3.18 cal,
    GO with a warning, for a rocket of 1.63 cal flush: the file describes another rocket than it meant."""
    data = analyze_json(run_cli, alpha(tmp_path, (POSITION[0], POSITION[1].format(200))))
    fit = checks(data)["motor_fit"]
    assert data["ready"] == "no-go" and fit["status"] == "fail"
    assert ("position 200 mm plus its 70 mm length is 270 mm, the rocket's aft end: `position` reads as its front"
            in fit["message"]) and "write position = 270, or leave it out" in fit["message"]
    flush = analyze_json(run_cli, EXAMPLES / "alpha.toml")
    assert flush["ready"] == "go" and checks(flush)["motor_fit"]["status"] == "pass"
    assert flush["launch"]["margin_cal"] == pytest.approx(1.63, abs=0.01)
    assert data["launch"]["margin_cal"] == pytest.approx(3.18, abs=0.01)   # (the margin as written: overstated)


def test_a_position_that_puts_the_motor_flush_when_read_as_its_middle_is_no_go(run_cli, tmp_path):
    """`position = 235` (270 - 35: the C6's middle, as a [[mass]]'s position is its CG) of a 27 mm span read 1.57
    cal, GO with a warning, for a rocket of 0.78 cal, NO-GO, flush (the rso tester)."""
    span = ("span = 50 ", "span = 27 ")
    data = analyze_json(run_cli, alpha(tmp_path, (POSITION[0], POSITION[1].format(235)), span))
    fit = checks(data)["motor_fit"]
    assert data["ready"] == "no-go" and fit["status"] == "fail"
    assert "position 235 mm plus half its 70 mm is 270 mm, the rocket's aft end: `position` reads as its middle" \
        in fit["message"] and "every margin here is of the motor 35 mm forward" in fit["message"], fit["message"]
    assert analyze_json(run_cli, alpha(tmp_path, span))["launch"]["margin_cal"] < 1.0 < data["launch"]["margin_cal"]

def test_a_recess_that_is_no_such_coincidence_still_only_warns(run_cli, tmp_path):
    """The plain warning stays for a motor recessed by anything but its own length (150: 120 mm inside), and a
    position within 2 % of the motor's length of the coincidence (201 for 200) is read as it."""
    fit = checks(analyze_json(run_cli, alpha(tmp_path, (POSITION[0], POSITION[1].format(150)))))["motor_fit"]
    assert fit["status"] == "warn" and "is `position` its front or middle?" in fit["message"]
    near = checks(analyze_json(run_cli, alpha(tmp_path, (POSITION[0], POSITION[1].format(201)))))["motor_fit"]
    assert near["status"] == "fail"
    off = checks(analyze_json(run_cli, alpha(tmp_path, (POSITION[0], POSITION[1].format(196)))))["motor_fit"]
    assert off["status"] == "warn"


def test_the_front_read_reaches_every_command(run_cli, tmp_path):
    """The teach tester's tiny fins (0.03 cal flush, NO-GO) read 1.63 cal STABLE, GO: in the report banner, the batch
    row, the worksheet's answer key and fly (whose --json had no warning at all). Each now says the no-go."""
    path = alpha(tmp_path, (POSITION[0], POSITION[1].format(200)), TINY_FINS)
    assert analyze_json(run_cli, path)["ready"] == "no-go"
    code, out, err = run_cli("report", path, "-o", tmp_path / "r.pdf")
    assert code == 0 and "no-go" in err, err
    code, out, err = run_cli("batch", path, "-o", tmp_path / "b.csv")
    assert code == 0, err
    import csv
    (row,) = csv.DictReader((tmp_path / "b.csv").open())
    assert row["ready"] == "no-go" and row["failed_checks"] == "motor_fit"
    code, out, err = run_cli("worksheet", path, "-o", tmp_path / "w.pdf")
    assert code == 0 and out.startswith("no-go — The C6's nozzle is 70 mm ahead of the tail") and \
        "The worksheet's answers are of the rocket as the file describes it." in out, out
    sheet = windtunnel.worksheet(windtunnel.load(path), tmp_path / "w2.pdf")
    assert len(sheet.slips) == 1 and "`position` reads as its front" in sheet.slips[0]
    code, out, err = run_cli("fly", path, "--json")
    assert code == 0, err
    warnings = json.loads(out)["flight"]["warnings"]
    assert "`position` reads as its front" in warnings[0] and "(analyze: no-go); this is the flight of the motor " \
        "where the file places it, not where it was meant" in warnings[0]
    clean = windtunnel.worksheet(windtunnel.load(EXAMPLES / "alpha.toml"), tmp_path / "w3.pdf")
    assert clean.slips == ()


# --- 2. a designation's delay and a delay that disagree --------------------------------------------------------

def test_a_designation_and_a_delay_that_disagree_are_refused_naming_both(run_cli, tmp_path):
    """`designation = "C6-5"` with `delay = 7` flew 7 s without a word."""
    motor = ('file = "Estes_C6.eng" ', 'designation = "C6-5"\ndelay = 7 # ')
    code, out, err = run_cli("analyze", alpha(tmp_path, motor))
    assert code == 2 and out == "" and "Traceback" not in err
    assert err.strip().endswith('motor.delay: 7 s, but designation = "C6-5" names a 5 s delay: give one (designation '
                                '= "C6-7" alone, or designation = "C6" with delay = 7); the C6 is made with 0, 3, 5, '
                                '7 s'), err
    plugged = ('file = "Estes_C6.eng" ', 'designation = "C6-P"\ndelay = 5 # ')
    code, out, err = run_cli("analyze", alpha(tmp_path, plugged))
    assert code == 2 and 'designation = "C6-P" names a plugged motor' in err, err
    for same in ('designation = "C6-5"\ndelay = 5 # ', 'designation = "C6"\ndelay = 7 # '):   # one value: flown
        assert run_cli("analyze", alpha(tmp_path, ('file = "Estes_C6.eng" ', same)))[0] == 0
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6-5", "--delay", "7")
    assert code == 2 and "--delay: 7 s, but --motor C6-5 names a 5 s delay: give one" in err, err
    assert run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6", "--delay", "7")[0] == 0


# --- 3. fly --eject apogee and the motor's own charge ----------------------------------------------------------

def test_eject_apogee_warns_of_the_motors_own_charge_as_an_apogee_design_does(run_cli, tmp_path):
    """`fly --motor C6-3 --eject apogee` hid the C6-3's charge, 2.5 s before apogee at 28 m/s, which the same motor
    in a design with deploy = "apogee" is warned of."""
    said = "The C6-3's own charge fires 2.53 s before apogee, at 27.8 m/s"
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6-3", "--eject", "apogee")
    assert code == 0 and said in out, out
    apogee = alpha(tmp_path, ("diameter = 300 ", 'deploy = "apogee"\ndiameter = 300 '))
    assert said in run_cli("fly", apogee, "--motor", "C6-3")[1]
    assert "own charge" not in run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6-P", "--eject", "apogee")[1]


# --- 4. a motor file whose curve is another class or thrust than its name -------------------------------------

@pytest.mark.parametrize("name", ["h_D12name.eng", "rse_d12.rse"])
def test_a_curve_a_class_below_its_designation_warns_naming_the_file_and_its_numbers(run_cli, name):
    """The C6's curve labelled D12 flew as `Estes D12 (C, 8.82 N·s, … average 4.7 N)`, GO, every check passing."""
    data = analyze_json(run_cli, EXAMPLES / "alpha.toml", "--motor", MOTORS / name)
    curve = checks(data)["motor_curve"]
    assert curve["status"] == "warn" and name in curve["message"]
    assert "The D12's thrust curve" in curve["message"] and "delivers 8.82 N·s (class C) at an average 4.74 N: " \
        "under the 10–20 N·s of the D its letter names" in curve["message"], curve["message"]
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", MOTORS / name)
    assert "under the 10–20 N·s of the D its letter names" in out


@pytest.mark.parametrize("designation, flagged", [("C6", False), ("C7", False), ("C11", False), ("C35", True),
                                                   ("D6", True), ("B6", True)])
def test_the_letter_and_number_are_held_to_the_curve_generously(designation, flagged):
    """The C6's curve (8.82 N·s, 4.74 N average) under other names: a class off by more than 10 % of its bounds, or
    a number more than 5 times its average, warns; a C7 or C11 (2.3 times) is a name real files give so."""
    from windtunnel.plausibility.motor_file import motor_curve
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    motor = dataclasses.replace(rocket.motor.motor, designation=designation)
    found = motor_curve(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor)))
    assert [f.status for f in found] == (["warn"] if flagged else [])


def test_no_consistent_published_file_is_flagged_by_its_name():
    """Every motor of every file of the reference catalogue (thrustcurve.org's 1,700 files and the database, as the
    bundled archive holds them) through motor_curve: of its 2,600 curves, the name warnings fall on two that really
    disagree, and the bundled library's on those two too. The database's K520F is Kosdon's J520F (646 N·s, a J:
    its own .rse says J520F), and the J335 .rse's code "J3354-15A" names a 3,354 N motor for a curve averaging
    321 N (its .eng and thrustcurve.org's index: J335). The Estes A8 (3.2 N) and A10T (2.4 N), a quarter to half
    their numbers, are real certified curves with a black-powder tail and pass."""
    from windtunnel.inputs import motor_file, motors
    from windtunnel.plausibility.motor_file import motor_curve
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")

    def named(m):
        return [f for f in motor_curve(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=m)))
                if "its letter names" in f.message or "its number names" in f.message]
    folder = ROOT.parent / "shared" / "reference" / "motors"
    if folder.is_dir():
        paths = sorted(p for p in folder.rglob("*") if p.suffix.lower() in (".eng", ".rse"))
        assert len(paths) > 1700
        flagged = set()
        for path in paths:
            try:
                found = motor_file.load_all(path, [])
            except windtunnel.errors.InputError:   # (four files the reader refuses, each for its own reason)
                continue
            flagged |= {(path.name, m.designation) for m in found if named(m)}
        assert flagged == {("thrustcurve-database.eng", "K520F"), ("Cesaroni_J335.rse", "J3354-15A")}, flagged
    assert sorted(m.designation for m in motors.library() if named(m)) == ["J3354-15A", "K520F"]


# --- 5. the report's sign-off names the motor file ------------------------------------------------------------

def test_the_sign_off_hashes_the_motor_file_given_by_motor_or_by_the_design(run_cli, tmp_path):
    """`report alpha.toml --motor C6_x2.eng` signed only the design; the README says every input file."""
    import pypdf

    from windtunnel.present.report_text import sha256

    def signed(pdf: Path) -> str:
        return " ".join(page.extract_text() for page in pypdf.PdfReader(pdf).pages).replace("\n", " ")
    code, out, err = run_cli("report", EXAMPLES / "alpha.toml", "--motor", MOTORS / "C6_x2.eng",
                             "-o", tmp_path / "a.pdf")
    assert code == 0, err
    text = signed(tmp_path / "a.pdf")
    assert f"C6_x2.eng (SHA-256 {sha256(MOTORS / 'C6_x2.eng')[:12]}…)" in text
    assert sha256(MOTORS / "C6_x2.eng") in text
    assert f"alpha.toml (SHA-256 {sha256(EXAMPLES / 'alpha.toml')[:12]}" in text
    (tmp_path / "mine.eng").write_bytes((MOTORS / "C6_x2.eng").read_bytes())   # a design's own `file =`
    design = alpha(tmp_path, ('file = "Estes_C6.eng"', 'file = "mine.eng"'))
    assert run_cli("report", design, "-o", tmp_path / "b.pdf")[0] == 0
    assert f"mine.eng (SHA-256 {sha256(tmp_path / 'mine.eng')[:12]}…)" in signed(tmp_path / "b.pdf")


# --- 6. a delay the tool picks itself ----------------------------------------------------------------------------

def test_a_delay_picked_for_the_flyer_is_never_a_single_stages_booster(run_cli, tmp_path):
    """A 200 g nose weight in the Alpha, in a 3 m/s wind: the C6's delay closest to apogee is 0 s, and analyze
    failed `ejection_delay` for a booster motor the user never chose (in still air it picks 3 s). It now flies the
    3 s, saying so."""
    heavy = alpha(tmp_path, ("[[lug]]", '[[mass]]\nname = "nose weight"\nmass = 200\nposition = 60\n\n[[lug]]'))
    data = analyze_json(run_cli, heavy, "--wind", "3 m/s")
    delay = checks(data)["ejection_delay"]
    assert delay["status"] != "fail" and "booster motor" not in delay["message"]
    assert delay["message"].startswith("The 3 s delay (none given: the C6's closest to apogee other than its 0 s, a "
                                       "booster's (nearer, but fired at burnout), flown)"), delay["message"]
    assert data["flight_facts"]["best_delay"] == 3
    code, out, err = run_cli("fly", heavy, "--wind", "3 m/s")
    assert "no delay given: flying 3 s, the C6 delay closest to apogee other than its 0 s" in out
    still = checks(analyze_json(run_cli, heavy))["ejection_delay"]   # (3 s nearer anyway: nothing passed over)
    assert "(none given: the C6's closest to apogee, flown)" in still["message"]


def test_a_stack_or_a_booster_only_motor_still_flies_its_0_s():
    """The pick keeps a 0 s where a flyer flies one: a booster-only motor (nothing else offered), a stack's booster."""
    from windtunnel.flight.ejection import flyable_delay
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    # (named -0 as boosters are: a lone "0" of a motor named without it is RASP's placeholder, none listed)
    booster = dataclasses.replace(rocket.motor.motor, designation="C6-0", delays=("0",))
    assert flyable_delay(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=booster)), 1) == 0
    assert flyable_delay(rocket, 1.4) == 3 and flyable_delay(rocket, 5.4) == 5
    bare = dataclasses.replace(rocket, recovery=None)
    assert flyable_delay(bare, 1.4) == 0      # nothing to deploy: the charge's timing opens nothing
    stack = windtunnel.load(EXAMPLES / "two_stage.toml")
    assert stack.upper_motors and flyable_delay(stack, 0.2) == 0


# --- 7. a curve that does not end at zero thrust ---------------------------------------------------------------

def test_a_curve_ending_above_zero_thrust_warns_saying_what_is_flown(run_cli):
    """C6_nozero.eng (the C6 without its last three points, ending at 4.45 N) was read in silence."""
    curve = checks(analyze_json(run_cli, EXAMPLES / "alpha.toml", "--motor", MOTORS / "C6_nozero.eng"))["motor_curve"]
    assert curve["status"] == "warn" and curve["value_text"] == "not closed"
    assert "C6_nozero.eng: motor C6's thrust curve does not end at zero thrust (its last point is 4.448 N at 1.821 " \
        "s; RASP curves end at zero): flown as written, the thrust falling to zero in the millisecond after it" \
        in curve["message"], curve["message"]
    assert "does not end at zero thrust" in run_cli("fly", EXAMPLES / "alpha.toml", "--motor",
                                                    MOTORS / "C6_nozero.eng")[1]
    assert "motor_curve" not in checks(analyze_json(run_cli, EXAMPLES / "alpha.toml"))


def test_an_rse_curve_ending_above_zero_thrust_warns_as_an_eng_does(tmp_path):
    """11 of thrustcurve.org's 799 .rse files end above zero (Cesaroni's M1300 at 121 N): read in silence."""
    from windtunnel.inputs.rse import parse_rse
    text = (MOTORS / "rse_d12.rse").read_text("utf-8")
    last = text[:text.rindex("<eng-data")].rindex("<eng-data")   # the curve without its closing point
    cut = text[:last] + text[text.index("</data>"):]
    (closed,), (open_,) = parse_rse(text, "rse_d12.rse"), parse_rse(cut, "cut.rse")
    assert not any("end at zero" in n for n in closed.notes)
    assert open_.thrust[-1] == 0.0 and open_.thrust[-2] > 0.0
    assert any(n.startswith("cut.rse: engine D12's thrust curve does not end at zero thrust") and
               "RockSim curves end at zero" in n for n in open_.notes)
    # a tail written short of zero, under 2 % of the peak (SCR's A3 .rse ends at 0.017 N), is closed but not said
    last = cut[cut.rindex('<eng-data'):cut.index('</data>')]
    tail = cut.replace(last, '<eng-data cg="35." f="0.1" m="0." t="1.9"/>\n')
    (short,) = parse_rse(tail, "tail.rse")
    assert short.thrust[-2:] == (0.1, 0.0) and short.notes == ()

def test_a_mesh_motor_placed_by_its_front_in_the_with_file_is_no_go(run_cli, tmp_path):
    """A mesh's motor is placed off flush only by its --with file's [motor] position, the design format's aft end:
    `position = 200` for the Alpha mesh's 70 mm C6 (270 - 70) read GO at 1.43 cal, flush it is 0.92, NO-GO."""
    def extras(position: int) -> Path:
        path = tmp_path / f"with{position}.toml"
        path.write_text('units = { length = "mm", mass = "g" }\n[[mass]]\nname = "camera"\nmass = 35\nposition = 250\n'
                        f'[motor]\ndesignation = "C6-5"\nmount_diameter = 18\nposition = {position}\n'
                        '[recovery]\nkind = "parachute"\ndiameter = 300\n', "utf-8")
        return path
    mesh = ("analyze", ROOT / "meshes" / "alpha.stl", "--units", "mm", "--material", "PLA", "--wall", "1.2 mm",
            "--infill", "20", "--json", "--with")
    front = checks(json.loads(run_cli(*mesh, extras(200))[1]))["motor_fit"]
    assert front["status"] == "fail" and "reads as its front" in front["message"]
    recessed = checks(json.loads(run_cli(*mesh, extras(230))[1]))["motor_fit"]   # a recess, no coincidence: warned
    assert recessed["status"] == "warn"


# --- a motor file whose own designation names its delay ----------------------------------------------------------

def test_a_motor_file_named_with_its_delay_flies_it(run_cli, tmp_path):
    """recheck15: a file "C6-5 … 0" (its delay in its name, RASP's placeholder 0 in the delays field) flew "no delay
    given: flying 3 s, the C6-5 delay closest to apogee", where designation = "C6-5" in a design flies 5 s. Its
    name's delay is flown (its design's or fly's own --delay over it); a file listing its delays keeps them."""
    bundled = ROOT / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng"
    text = bundled.read_text("utf-8")
    assert "\nC6 18 70 0-3-5-7 " in text
    (tmp_path / "C6-5.eng").write_text(text.replace("\nC6 18 70 0-3-5-7 ", "\nC6-5 18 70 0 ", 1), "utf-8")
    design = alpha(tmp_path, ('file = "Estes_C6.eng"', 'file = "C6-5.eng"'))
    out = run_cli("fly", design)[1]
    assert "delay 5 s, " in out and "no delay given" not in out, out
    assert checks(analyze_json(run_cli, design))["ejection_delay"]["message"].startswith("The 5 s delay")
    assert "delay 3 s, " in run_cli("fly", design, "--delay", "3")[1]
    given = alpha(tmp_path, ('file = "Estes_C6.eng"', 'file = "C6-5.eng"\ndelay = 3'), name="given.toml")
    assert "delay 3 s, " in run_cli("fly", given)[1]
    other = EXAMPLES / "alpha.toml"
    assert "delay 5 s, " in run_cli("fly", other, "--motor", tmp_path / "C6-5.eng")[1]
    code, out, err = run_cli("fly", other, "--motor", tmp_path / "C6-5.eng", "--delay", "7")
    assert code == 0 and "delay 7 s, " in out, err
    assert "no delay given" in run_cli("fly", other)[1]   # (Estes_C6.eng lists 0-3-5-7: its best flown)


def test_a_maker_in_the_designation_and_another_in_manufacturer_names_the_maker_once(run_cli, tmp_path):
    """``designation = "Estes C6-5"`` with ``manufacturer = "AeroTech"`` read "no AeroTech Estes C6-5 …; the Estes
    Estes C6-5 is": the maker typed in the designation is said once."""
    path = alpha(tmp_path, ('file = "Estes_C6.eng"', 'designation = "Estes C6-5"\nmanufacturer = "AeroTech"'))
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "Estes Estes" not in err
    assert "no AeroTech C6-5 in the bundled library; the Estes C6-5 is: give manufacturer = \"Estes\"" in err
