"""What a user types for a motor (``--motor``, ``designation =``, ``windtunnel motors``): either a flight to
trust or one line (exit 2) naming what is wrong and what to do."""
import json
import math
import re
import zipfile

import pytest

from conftest import EXAMPLES
from windtunnel.errors import InputError
from windtunnel.inputs import motors

ALPHA = EXAMPLES / "alpha.toml"


def _checks(run_cli, *args) -> tuple[str, dict]:
    code, out, err = run_cli("analyze", ALPHA, "--json", *args)
    assert code == 0, err
    result = json.loads(out)
    return result["ready"], {c["name"]: c for c in result["checks"]}


def test_a_plugged_motor_fires_no_charge(run_cli):
    """"C6-P" flew the Alpha with the C6's best delay, GO: a plugged motor has no ejection charge, so nothing
    opens the parachute of a rocket without electronics. (The C6 sold plugged is Klima's: the Estes C6 is made with
    delays only.)"""
    motor, delay = motors.find("C6-P")
    assert motor.delays == ("P",) and delay is None and motor.total_impulse == motors.find("Klima C6")[0].total_impulse
    with pytest.raises(KeyError, match=r"no bundled Estes C6 is sold plugged \(delays: 0, 3, 5, 7\)"):
        motors.find("Estes C6-P")
    ready, checks = _checks(run_cli, "--motor", "C6-P")
    assert ready == "no-go" and checks["deployment"]["status"] == "fail"
    assert _checks(run_cli, "--motor", "Estes C6-5")[0] == "go"
    with pytest.raises(KeyError, match=r"no bundled G80 is sold plugged \(delays: 4, 7, 10\)"):
        motors.find("G80-P")


def test_a_booster_motor_in_a_single_stage_is_no_go(run_cli):
    """"C6-0" was GO with two warnings: the charge fires at burnout, seconds before apogee, at the rocket's top
    speed. Its ejection check now fails, naming the booster and the delay to fly; at apogee by electronics
    (no charge needed) it is no booster's failure."""
    ready, checks = _checks(run_cli, "--motor", "C6-0")
    check = checks["ejection_delay"]
    assert ready == "no-go" and check["status"] == "fail"
    assert "C6-0 is a booster motor" in check["message"] and "fly a C6-5" in check["message"]
    # The charge fires at burnout (the C6's 1.86 s): before apogee by the flight's own coast time.
    assert check["value"] < -3 and checks["deployment_speed"]["value"] > 100


def test_a_booster_with_electronic_deployment_is_not_failed_for_its_charge(run_cli, tmp_path):
    text = ALPHA.read_text().replace('kind = "parachute"', 'kind = "parachute"\ndeploy = "apogee"')
    design = tmp_path / "electronic.toml"
    design.write_text(text)
    code, out, err = run_cli("analyze", design, "--json", "--motor", "C6-0")
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    assert code == 0 and not [c for c in checks.values() if "booster" in c["message"]]
    # (its charge still fires at burnout: the recovery deploys there, as flown, and motor_charge judges it)
    speed = checks["deployment_speed"]
    assert speed["value"] > 100 and "at the C6-0's own charge" in speed["message"], speed
    assert checks["motor_charge"]["status"] == "fail"


@pytest.mark.parametrize("typed, base, delay", [("1/2A3-4T", "1/2A3T", 4.0), ("Estes 1/2A3-4T", "1/2A3T", 4.0),
                                                ("G80-7T", "G80T", 7.0), ("H128W-14A", "H128W", 14.0),
                                                ("c6-5", "C6", 5.0), ("Estes C6", "C6", None)])
def test_designations_as_makers_print_them(typed, base, delay):
    """Estes prints 1/2A3-4T (thrustcurve.org files the motor as 1/2A3T), AeroTech G80-7T and H128W-14A (A: an
    adjustable delay): each was "no motor"."""
    motor, got = motors.find(typed)
    assert (motor.designation, got) == (base, delay)


@pytest.mark.parametrize("typed, message", [
    ("H128W-M", "'M' is AeroTech's medium delay, whose seconds differ from motor to motor: give them, e.g. H128W-10 "
                "(the bundled H128W offers 6, 10, 14 s)"),
    ("1/2A3", "no motor '1/2A3' in the bundled library; did you mean 1/2A3T?"),
    # a class and thrust no bundled motor has: the class's nearest in average thrust named (C7-5 named none)
    ("C12", "no motor 'C12' in the bundled library; of its class the nearest in average thrust: C11 (24 mm), C10 "
            "(18 mm), C6 (13, 18 mm); or give its thrust-curve file instead (.eng or .rse"),
    ("C7-5", "no motor 'C7-5' in the bundled library; of its class the nearest in average thrust: C6 (13, 18 mm)"),
    ("Z9-5", "no motor 'Z9-5' in the bundled library: give its thrust-curve file instead (.eng or .rse"),
    ("D8", "'D8': its bundled file is left out (give a corrected .eng or .rse instead): Quest_D8.eng"),
    ("C6-9", "C6-9: no bundled C6 offers a 9 s delay"),
    # a hyphen after the class letter, a space for the delay's hyphen: was "no motor …", nothing to try
    ("D-12", "no motor 'D-12' in the bundled library; did you mean D12?"),
    ("D12 5", "no motor 'D12 5' in the bundled library; did you mean D12-5?"),
    ("Estes D-12-5", "no motor 'Estes D-12-5' in the bundled library; did you mean Estes D12-5?"),
    # its delay's hyphen left out: "C65" got no hint
    ("C65", "no motor 'C65' in the bundled library; did you mean C6-5?"),
    ("G8010", "no motor 'G8010' in the bundled library; did you mean G80-10?")])
def test_a_motor_not_flown_is_one_line_saying_what_to_do(run_cli, typed, message):
    code, out, err = run_cli("analyze", ALPHA, "--motor", typed)
    assert code == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err
    code, out, err = run_cli("motors", typed)
    if typed == "1/2A3":      # the listing shows what it is the start of
        assert code == 0 and out.splitlines()[2].startswith("1/2A3T")
    else:
        assert code == 2 and message in err


@pytest.mark.parametrize("spec, message", [("/nonexistent/x.eng", "no such file"), ("{tmp}", "is a folder, not a "
                                           "motor file"), ("{tmp}/curve.txt", "not a motor file: give a RASP .eng or "
                                           "a RockSim .rse file")])
def test_a_motor_path_that_is_no_motor_file(run_cli, tmp_path, spec, message):
    """A folder or a .txt was "no motor '/tmp' in the bundled library": it is a path, and said as one."""
    (tmp_path / "curve.txt").write_text("C6 18 70 0 0.01 0.02 E\n0.5 10\n1 0\n")
    spec = spec.format(tmp=tmp_path)
    code, _, err = run_cli("analyze", ALPHA, "--motor", spec)
    assert code == 2 and err.startswith(f"windtunnel: error: {spec}: {message}") and "Traceback" not in err


def test_a_bundled_file_by_its_name_and_an_rse_file_in_a_design(run_cli, tmp_path):
    """`--motor AeroTech_G80.eng` was "no such file" though a design file's `file =` finds it; an .rse (the
    file with every delay) was refused in a design file."""
    g80 = motors.bundled_file("AeroTech_G80.eng")
    ready, checks = _checks(run_cli, "--motor", "AeroTech_G80.eng")
    assert "G80" in checks["motor_fit"]["message"]
    with zipfile.ZipFile(motors.bundled_file("thrustcurve-org-2015.zip")) as z:
        (tmp_path / "Estes_C6.rse").write_bytes(z.read("Estes_C6.rse"))
    design = tmp_path / "alpha.toml"
    design.write_text(ALPHA.read_text().replace('file = "Estes_C6.eng"', 'file = "Estes_C6.rse"'))
    code, out, err = run_cli("analyze", design, "--json")
    assert code == 0, err
    from windtunnel import load
    rocket = load(design)
    assert rocket.motor.motor.source.endswith("Estes_C6.rse")
    from windtunnel.inputs.motor_file import load as load_motor_file
    assert checks["motor_fit"]["value"] == pytest.approx(load_motor_file(g80).diameter)


def test_motors_query_matches_designations_from_a_words_start():
    """`motors C12` listed Hypertek's I205-300CC125J (a "c12" inside a word), and "C1" the C11: a designation
    is matched from the start of one of its words, not into a longer number."""
    assert motors.search("C12") == []
    assert {m.designation for m in motors.search("I175")} >= {"I175-WH-14A"}
    assert all(m.designation.upper().startswith("C11") for m in motors.search("C11"))
    assert motors.search("C1") == []
    assert [m.designation for m in motors.search("1/2A3")] == ["1/2A3T"]


def test_a_motor_mass_no_motor_can_have_is_refused():
    """thrustcurve.org's Quest D8 .eng gives 454 g for a 24 × 70 mm motor: over the cylinder it fills, denser
    than lead (the D8 weighs about 45 g); the database's Hist J125, 2.4 g for a 1,233 N·s curve."""
    with zipfile.ZipFile(motors.bundled_file("thrustcurve-org-2015.zip")) as z:
        d8 = z.read("Quest_D8.eng").decode("latin-1")
    density = 0.454 / (math.pi * 0.012 ** 2 * 0.070) / 1000      # g/cm³
    with pytest.raises(InputError, match=f"454 g in a 24 × 70 mm motor is {density:.3g} g/cm³"):
        motors.parse_eng(d8, "Quest_D8.eng")
    database = motors.bundled_file("thrustcurve-database.eng").read_text(errors="replace")
    start = database.index("\nJ125 54 334")
    entry = database[start:database.index(";", start)]
    density = 0.002425 / (math.pi * 0.027 ** 2 * 0.334) / 1000
    with pytest.raises(InputError, match=f"2.425 g in a 54 × 334 mm motor is {density:.3g} g/cm³"):
        motors.parse_eng(entry, "j125.eng")
    # A C6's 10 N·s from a 1 g motor (7 × 18 mm, 1.44 g/cm³): 1,020 s of specific impulse, no propellant's. (Not
    # 18 × 7 mm: a motor wider than long is refused as its fields swapped, motors.not_swapped.)
    tiny = "C6 7 18 0 0.0005 0.001 E\n0.5 10\n1.0 10\n1.5 0\n"
    with pytest.raises(InputError, match=f"1 g cannot deliver the curve's 10 N·s \\({10 / 0.001 / 9.80665:.0f} s"):
        motors.parse_eng(tiny, "tiny.eng")
    # A header in inches (the D12's 24 × 70 mm as 0.94 2.75) was "0.00094 m is outside 0.001–1 m", no hint; one
    # whose diameter passes (a 1.5 in, 38 mm motor) was "a mass or size in another unit?". Each says inches now.
    d12 = motors.bundled_file("Estes_D12.eng").read_text()
    with pytest.raises(InputError, match=r"diameter: 0.00094 m is outside 0.001–1 m \(a motor's diameter\); did you "
                                         r"mean inches\? 0.94 × 2.75 in is a 23.9 × 69.8 mm motor: its file gives "
                                         r"them in mm \(write 23.9 69.8\)"):
        motors.parse_eng(d12.replace("D12 24 70", "D12 0.94 2.75"), "d12.eng")
    with pytest.raises(InputError, match=r"g/cm³ \(published motors: 0.4–5\); did you mean inches\? 1.5 × 2.75 in"):
        motors.parse_eng(d12.replace("D12 24 70", "D12 1.5 2.75"), "d12.eng")
    with pytest.raises(InputError, match=r"did you mean grams\? 42.6 g \(21.1 g of propellant\) in it is 1.35 g/cm³: a "
                                         r"RASP header's masses are kg: write 0.0211 0.0426 \(propellant, total\)$"):
        motors.parse_eng(d12.replace("0.0211 0.0426", "21.1 42.6"), "d12.eng")     # grams: no inches to read
    with pytest.raises(InputError, match=r"a mass or size in another unit\?$"):     # nothing reads as a motor
        motors.parse_eng(d12.replace("0.0211 0.0426", "2110 4260"), "d12.eng")
    # The same bounds pass every other curve of the archive and the database (the whole catalogue reads them).
    assert all(motors.physical(m, "", "") is m for m in motors.library())


def test_a_plugged_motor_in_an_openrocket_file_fires_no_charge(run_cli, tmp_path):
    """OpenRocket writes a plugged motor's delay as "none": it was flown with the motor's best delay."""
    from pathlib import Path

    from windtunnel import load
    source = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"
    with zipfile.ZipFile(source) as z:
        members = {n: z.read(n) for n in z.namelist()}
    import re
    members["rocket.ork"] = re.sub(rb"<delay>[^<]*</delay>", b"<delay>none</delay>", members["rocket.ork"])
    plugged = tmp_path / "plugged.ork"
    with zipfile.ZipFile(plugged, "w") as z:
        for name, data in members.items():
            z.writestr(name, data)
    mount = load(plugged).motor
    assert (mount.motor.designation, mount.motor.delays, mount.delay) == ("C6", ("P",), None)
    code, out, err = run_cli("analyze", plugged, "--json")
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    assert code == 0 and checks["deployment"]["status"] == "fail"
    assert load(source).motor.delay == 5.0     # as OpenRocket stored it: C6-5


@pytest.mark.parametrize("design", [EXAMPLES / "two_stage.toml",
                                    EXAMPLES.parent / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"])
def test_a_stacks_booster_is_no_booster_failure(design):
    """A stack assessed as one rocket (as a batch or sweep row assesses it): its bottom motor's -0 charge lights
    the stage above, so the booster check is not made; the stage carries its upper motors as masses."""
    from windtunnel import load
    from windtunnel.studies.assess import assess
    rocket = load(design)
    assert rocket.upper_motors == 1 and rocket.motor.delay == 0
    assert not [c for c in assess(rocket).checks if "booster" in c.message]
    assert load(design, stage=1).upper_motors == 0


def test_a_delay_that_picks_another_makers_motor_is_said(run_cli):
    """"C6-4" flew Apogee's 13 mm C6 saying nothing but its maker on the motor line: the Estes C6 that "C6" names
    has no 4 s delay. Every check list (analyze, report, a sweep's row) and fly now say which motor flies, why,
    and the Estes delays; a maker named ("Apogee C6-4") or a delay the Estes C6 offers says nothing."""
    said = ("C6-4 flies the Apogee C6 (13 mm, 9.98 N·s, delays 4, 7, 10 s): the Estes C6 (18 mm), which C6 alone "
            "names, offers no 4 s delay (delays 0, 3, 5, 7 s)")
    ready, checks = _checks(run_cli, "--motor", "C6-4")
    assert ready == "go" and said in checks["motor_curve"]["message"]
    code, out, err = run_cli("fly", ALPHA, "--motor", "C6-4")
    assert code == 0 and f"warning: {said}" in out, err
    for quiet in ("Apogee C6-4", "C6-3", "C6"):
        assert "motor_curve" not in _checks(run_cli, "--motor", quiet)[1]


BIG = EXAMPLES / "big_vonkarman.toml"     # a 29 mm mount: an H55W fits it


def test_a_name_the_catalogue_holds_as_several_motors_says_which_flies_and_how_to_choose(run_cli, tmp_path):
    """`--motor H55W` flew the certification .eng's 161 N·s, 188 g where a user's .rse says 200 N·s, 140 g, and
    L1500T 5,056 N·s / 4,659 g where the .rse says 3,616 / 2,300, with no word: the motor line names only the maker,
    the same for both. The check list (analyze, its JSON, the report), and fly, now name the one flown (impulse,
    mass, who measured it, its file), the others, and how to fly another; from --motor and from a design file's
    designation alike, and never after --motor has put another motor in its place."""
    said = motors.find("L1500T")[0].namesakes
    for words in ("L1500T names 2 different bundled motors: flown, the AeroTech L1500T of 5056 N·s, 4659 g, 443 mm "
                  "(cert: a NAR, TRA or CAR certification test, AeroTech_L1500.eng); not the AeroTech L1500T of "
                  "3616 N·s, 2300 g, 665 mm (user: a user's digitisation, AeroTech_L1500.rse)",
                  "give its file by the name shown (--motor NAME, or [motor] file = NAME)"):
        assert words in said
    h55 = "H55W names 2 different bundled motors: flown, the AeroTech H55W of 161.2 N·s"
    code, out, err = run_cli("analyze", BIG, "--motor", "H55W", "--json")
    check = {c["name"]: c for c in json.loads(out)["checks"]}["motor_curve"]
    assert code == 0 and check["status"] == "warn" and h55 in check["message"] and "200.1 N·s, 140 g" in \
        check["message"], err
    code, out, err = run_cli("fly", BIG, "--motor", "H55W")
    assert code == 0 and f"warning: {h55}" in out, err
    design = tmp_path / "h55.toml"
    design.write_text(BIG.read_text().replace('designation = "G80-7"', 'designation = "H55W-10"'))
    code, out, err = run_cli("analyze", design)   # (its envelope passes: 9.9 m/s at 10 m against the 8.9 there)
    assert code == 0 and "ready: GO — 3 warnings, the first: H55W-10 names 2 different bundled motors" in out, err
    assert re.search(r"motor_curve +warn .* H55W-10 names 2 different bundled motors", out), out
    code, out, err = run_cli("report", design, "-o", tmp_path / "h55.pdf")
    import pypdf
    text = " ".join(" ".join(p.extract_text().split()) for p in pypdf.PdfReader(tmp_path / "h55.pdf").pages)
    assert code == 0 and "H55W-10 names 2 different bundled motors" in text, err
    assert "names 2" not in run_cli("analyze", design, "--motor", "G80-7")[1]     # the motor flown is the G80
    # Another maker's motor of the name is named with how to fly it; a maker given narrows the list to its own.
    f32 = motors.find("F32")[0].namesakes
    assert "nor the Rocketvision F32 of 81.34 N·s" in f32 and 'put its name first ("Rocketvision F32")' in f32
    assert "Rocketvision" not in motors.find("AeroTech F32")[0].namesakes
    assert motors.find("Rocketvision F32")[0].namesakes == ""


@pytest.mark.parametrize("name", ["C6-5", "D12-5", "A8-3", "G80-7", "C6-7", "C6-0", "J540R-P", "J800T", "K550W"])
def test_a_name_of_one_motor_of_its_maker_says_nothing_new(name):
    """C6-5 and A8-3 are made by several makers, and the catalogue flies the Estes (its rule: the makers of the
    single bundled files first), named on the motor line: no maker of them files two different C6s. The J800T's two
    files are one motor, their masses 4.2 % apart (rounding), within NAMESAKE_DIFFERENCE. (The G80's entry says its
    merged files disagree, motors.merged_said: one motor of its name still, its other curve named.)"""
    said = motors.find(name)[0].namesakes
    assert "different bundled motors" not in said and (said == "" or name == "G80-7"), said


def test_the_bundled_examples_carry_no_namesakes():
    from windtunnel import load
    for design in sorted(EXAMPLES.glob("*.toml")):
        rocket = load(design)
        # (the G80's: its entry's files disagree, motors.merged_said; no other motor of its name)
        assert rocket.motor is None or "different bundled motors" not in rocket.motor.motor.namesakes, design


def test_aerotech_s_m_l_delays_are_an_untimed_charge_not_a_refusal(run_cli, tmp_path):
    """A file whose delays are AeroTech's "S-M-L" (short, medium, long; the seconds differ by motor) was refused
    ("is not a list of delays"). It is read as an adjustable charge of unknown seconds: not plugged (nothing
    deploys, a no-go), nor a guessed delay; the deployment it times is not assessed, go / no-go incomplete, and a
    delay given times it."""
    c6 = motors.bundled_file("Estes_C6.eng").read_text()
    sml = tmp_path / "sml.eng"
    sml.write_text(c6.replace("C6 18 70 0-3-5-7 0.0108 0.0231 ES", "C6 18 70 S-M-L 0.0108 0.0231 AT"))
    from windtunnel.inputs.motor_file import load
    assert load(sml).delays == ("S", "M", "L")
    ready, checks = _checks(run_cli, "--motor", sml)
    assert ready == "incomplete" and "deployment" not in checks
    for name in ("deployment_speed", "ejection_delay"):
        assert checks[name]["status"] == "warn" and checks[name]["value_text"] == "not assessed"
        assert "delays are AeroTech's S-M-L (seconds not given): when its charge fires is unknown" in \
            checks[name]["message"]
    code, out, err = run_cli("fly", ALPHA, "--motor", sml)
    assert code == 0 and "warning: the C6's delays are AeroTech's S-M-L" in out and "plugged" not in out, err
    code, out, err = run_cli("fly", ALPHA, "--motor", sml, "--delay", "5")
    assert code == 0 and "delay 5 s, 0.53 s before apogee" in out and "charge fires is unknown" not in out


def test_a_motor_whose_file_names_one_delay_is_named_as_the_product(run_cli):
    """thrustcurve.org's Estes B6 file is designated "B6-0": `--motor B6-6` was shown as "Estes B6-0 (… delay 6 s)"
    and "The B6-0 fits", which a range safety officer reads as a booster motor. It is the B6, flown with 6 s."""
    motor, delay = motors.find("B6-6")
    assert (motor.designation, delay) == ("B6", 6.0) and motors.find("B6-0")[0].designation == "B6-0"   # the booster
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", "B6-6")
    assert code == 0 and "motor Estes B6 (B, 4.33 N·s, burn 0.86 s, delay 6 s)" in out and "B6-0" not in out, out


def test_a_catalogue_file_is_flown_by_the_name_its_warning_and_motors_show(run_cli, write_design):
    """The shared name's warning and `windtunnel motors` name a file inside the bundled catalogue
    (AeroTech_F32_1.rse, the user's 79.2 N·s F32): --motor and a design's [motor] file said "no such file"."""
    code, out, err = run_cli("analyze", BIG, "--motor", "AeroTech_F32_1.rse", "--json")
    assert code == 0, err
    assert json.loads(out)["motor"]["total_impulse"] == pytest.approx(79.2, abs=0.05)
    design = write_design(BIG.read_text().replace('designation = "G80-7"', 'file = "AeroTech_F32_1.rse"\ndelay = 5'))
    code, out, err = run_cli("analyze", design, "--json")
    assert code == 0 and json.loads(out)["motor"]["total_impulse"] == pytest.approx(79.2, abs=0.05), err
