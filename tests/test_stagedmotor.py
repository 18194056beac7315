"""Delays, motor classes and fly's words (testers "recheck11" and "newuser"): a staged fly flew a plugged sustainer's
5 s ejection its single-stage fly refuses; a reload flown plugged was refused; an adjustable delay drilled to 11 s was
called one a single-use motor cannot have; the lift-off weight check read averages with the curve's low tail; a curve
0.02 % over its I read as a J needing Level 2; fly said nothing of the lift-off weight no-go; an en dash in a pasted
motor name, and a motor file given as the design, were answered as a missing motor and an unknown file type."""
import json

import pytest

from conftest import EXAMPLES, ROOT

DATA = ROOT / "tests" / "data" / "stagedmotor"
CURVE = "0.05 5\n0.3 15\n0.5 7.5\n1.6 6.5\n1.7 0\n"   # a C6's curve, about 10 N·s
TWO_STAGE = EXAMPLES / "two_stage.toml"


def test_a_staged_fly_refuses_a_delay_over_its_plugged_sustainer(run_cli):
    """ts_P2.toml's sustainer is a (Klima) C6-P: `fly --delay 5` flew a 5 s ejection and a 3.2 m/s landing, no
    word."""
    code, out, err = run_cli("fly", DATA / "ts_P2.toml", "--delay", "5")
    assert code == 2 and out == "", out
    assert "5 s, but its motor, the C6, is plugged (no ejection charge)" in err and "--motor 1=…" in err, err
    assert run_cli("fly", DATA / "ts_P2.toml")[0] == 0


@pytest.mark.parametrize("motor, delay, said, offered", [
    ("1=C6-P", "5", "names a plugged motor (no ejection charge)", ["1=C6-P", "1=C6 --delay 5"]),
    ("1=G80-7T", "4", "names a 7 s delay", ["1=G80-4T", "1=G80T --delay 4"]),
    ("1=D12-5", "3", "names a 5 s delay", ["1=D12-3", "1=D12 --delay 3"])])
def test_a_staged_fly_reads_delay_beside_its_motor_as_single_stage_fly_does(run_cli, motor, delay, said, offered):
    """--delay beside --motor 1=… is refused as single-stage fly refuses it beside --motor, with the alternatives
    written for a staged design, and each one offered is flown."""
    code, out, err = run_cli("fly", TWO_STAGE, "--motor", motor, "--delay", delay)
    assert code == 2 and out == "" and f"--delay: {delay} s, but --motor {motor} {said}" in err, err
    for alternative in offered:
        assert f"--motor {alternative}" in err, err
        args = alternative.split()
        code, out, err2 = run_cli("fly", TWO_STAGE, "--motor", *args[:1], *args[1:])
        assert code == 0 and "error" not in err2, (alternative, err2)


def test_a_staged_sustainers_adjustable_delay_is_flown_drilled(run_cli):
    code, out, err = run_cli("fly", TWO_STAGE, "--motor", "1=H128W-14A", "--delay", "10")
    assert code == 0, err
    assert "motor AeroTech H128W, delay 10 s (drilled from 14 s), ignites at" in out, out   # (its maker named)
    code, out, err = run_cli("fly", TWO_STAGE, "--motor", "1=H128W-14A", "--delay", "16")
    assert code == 2 and "names an adjustable 14 s delay" in err, err


@pytest.mark.parametrize("dash", ["\u2013", "\u2014", "\u2212", "\u2010", "\u2011", "\uff0d"])
def test_a_dash_pasted_for_a_motor_names_hyphen_reads_as_the_hyphen(run_cli, dash):
    """`--motor 'C6–5'` (an en dash from a web page) was "give its thrust-curve file instead"."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", f"C6{dash}5")
    assert code == 0 and "motor Estes C6 (C" in out and "delay 5 s" in out, err
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", f"C6{dash}P", "--delay", "5")
    assert code == 2 and "names a plugged motor" in err, err
    assert "D12" in run_cli("motors", f"D12{dash}5")[1]


@pytest.mark.parametrize("name", ["Estes_C6.eng", "C6.RSE"])
def test_a_motor_file_given_as_the_design_is_said_to_be_one(run_cli, tmp_path, name):
    """`analyze Estes_C6.eng` was "unknown file type '.eng'"; the --motor it points to is taken."""
    source = ROOT / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng"
    path = tmp_path / name
    path.write_bytes(source.read_bytes())
    code, out, err = run_cli("analyze", path)
    assert code == 2 and "is a motor file" in err and f"--motor {path}" in err, err   # (as typed)
    if name.endswith(".eng"):
        assert run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", path)[0] == 0


def test_the_lift_off_weight_check_takes_the_certified_average_thrust(run_cli):
    """hpr3.toml, 4.91 kg on an H128W: NFPA 1125's burn time (5 % of the peak to 5 %) gives 153 N, 3.2:1; the
    average to the curve's last point, 137.5 N, failed it as 2.9:1."""
    code, out, err = run_cli("analyze", DATA / "hpr3.toml", "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "liftoff_weight")
    assert check["status"] == "pass" and check["value"] == pytest.approx(3.18, abs=0.01), check
    assert "averages 153 N" in check["message"]


def test_fly_warns_of_the_lift_off_weight_no_go(run_cli, tmp_path):
    """fly said nothing of analyze's liftoff_weight no-go (it warns of departure, launch wind and motor fit)."""
    heavy = tmp_path / "heavy.toml"
    heavy.write_text((DATA / "hpr3.toml").read_text("utf-8").replace("mass = 4200", "mass = 4800"), "utf-8")
    code, out, err = run_cli("fly", heavy)
    assert code == 0, err
    assert "warning: The H128W averages 153 N, 2.8 times the 5.51 kg lift-off weight" in out, out
    assert "allows a lift-off weight of a third of it at most" in out and "(analyze: no-go)" in out
    assert "lift-off weight" not in run_cli("fly", DATA / "hpr3.toml")[1]


def test_a_curve_a_hair_over_its_letters_class_is_certified_by_its_letter(run_cli):
    """hpr_i600.toml's I600R: both bundled curves give 640.14 N·s, 0.02 % over an I's 640 N·s; it showed as a J and
    its flyer as needing Level 2."""
    code, out, err = run_cli("analyze", DATA / "hpr_i600.toml", "--json")
    found = json.loads(out)["safety_code"]
    assert found["certification_level"] == 1 and found["carried_motors"][0]["class"] == "I", found
    code, out, err = run_cli("analyze", DATA / "hpr_i600.toml")
    assert "motor AeroTech I600R (I, 640.14 N·s" in out, out
    assert "its flyer needs Level 1 certification" in out
    assert "The I600R is certified in class I, as its designation names: its curve's 640.14 N·s is 0.022 % over " \
           "the I's 640 N·s" in out, out
    # a J's curve well past the I (the J350W) is a J still
    code, out, err = run_cli("analyze", DATA / "hpr_i600.toml", "--motor", "J350W-10", "--json")
    assert json.loads(out)["safety_code"]["certification_level"] == 2


def test_an_adjustable_delay_drilled_between_its_kits_is_one_it_is_made_with(run_cli):
    """bv_d11.toml, an H128W-14A drilled to 11 s: the motor line said "drilled from 14 s" while ejection_delay called
    11 s a delay only a reload's grain can be drilled to, and offered 10 s as best for an ideal 10.8 s."""
    code, out, err = run_cli("analyze", DATA / "bv_d11.toml", "--json")
    data = json.loads(out)
    check = next(c for c in data["checks"] if c["name"] == "ejection_delay")
    assert check["status"] == "pass" and "not 11 s" not in check["message"], check
    assert "best offered 11 s, drilled from 14 s" in check["message"], check
    assert data["flight_facts"]["best_delay"] == 11
    code, out, err = run_cli("fly", DATA / "bv_d11.toml")
    assert "best delay          11 s, drilled from 14 s (ideal 10.80 s)" in out, out
    # the same motor named by its fixed 10 s delay is made with 6, 10 and 14 s: 10 is the best of them
    code, out, err = run_cli("fly", DATA / "bv_d11.toml", "--motor", "H128W-10")
    assert "best delay          10 s (ideal" in out, out


def _i600_with(tmp_path, motor_lines: str):
    path = tmp_path / "rocket.toml"
    path.write_text((DATA / "hpr_i600.toml").read_text("utf-8").replace('designation = "I600R-10"', motor_lines),
                    "utf-8")
    return path


@pytest.mark.parametrize("lines", ['designation = "J350W-P"', 'designation = "J350W"\ndelay = "P"',
                                   'designation = "J350W"\ndelay = "plugged"'])
def test_a_reload_is_flown_plugged(run_cli, tmp_path, lines):
    """A reload (thrustcurve.org's .rse Type "reloadable") is flown with a plugged forward closure for dual deploy:
    "J350W-P" was "no bundled J350W is sold plugged", delay = "P" "'P' is not a number with a unit"."""
    code, out, err = run_cli("analyze", _i600_with(tmp_path, lines))
    assert code == 0, err
    assert "motor AeroTech J350W (J, 689.75 N·s, burn 1.98 s, plugged)" in out, out
    assert "does not say whether it is a reload" not in out


def test_a_plugged_motor_given_on_fly_s_command_line(run_cli):
    code, out, err = run_cli("fly", DATA / "hpr_i600.toml", "--delay", "P")
    assert code == 0 and "delays P (plugged)" in out, err
    code, out, err = run_cli("fly", DATA / "hpr_i600.toml", "--motor", "J350W", "--delay", "plugged")
    assert code == 0 and "motor AeroTech J350W (J" in out and "delays P (plugged)" in out, err
    code, out, err = run_cli("fly", DATA / "hpr_i600.toml", "--motor", "J350W-10", "--delay", "P")
    assert code == 2 and "names a 10 s delay: give one (--motor J350W-10 alone, or --motor J350W --delay P)" in err
    code, out, err = run_cli("fly", TWO_STAGE, "--motor", "1=H128W", "--delay", "P")
    assert code == 0 and "C6 is plugged" not in out and "the H128W-P is plugged, with no ejection charge" in out, out


def test_a_motor_of_a_case_no_file_gives_is_flown_plugged_with_the_assumption_said(run_cli, tmp_path):
    """Cesaroni's K711-WH: no bundled file gives its case; flown plugged, saying it was taken as a reload."""
    code, out, err = run_cli("fly", DATA / "hpr_i600.toml", "--motor", "K711-WH-P")
    assert code == 0 and "delays P (plugged)" in out, err
    assert "K711-WH-P: the 2377-K711-WH-18A's file does not say whether it is a reload: flown plugged (no ejection " \
           "charge) as a reload with a plugged forward closure" in out, out


@pytest.mark.parametrize("how", ["designation", "delay", "option"])
def test_a_single_use_motor_made_only_with_delays_keeps_its_refusal(run_cli, tmp_path, how):
    """The Estes D12 (single-use, 0, 3, 5, 7 s) has no plugged form: -P, delay = "P" and --delay P are refused, and a
    designation naming a delay beside "P" offers only what is taken."""
    if how == "option":
        code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "D12", "--delay", "P")
    else:
        lines = 'designation = "D12-P"' if how == "designation" else 'designation = "D12"\ndelay = "P"'
        code, out, err = run_cli("analyze", _i600_with(tmp_path, lines))
    assert code == 2 and "single-use motor" in err, err
    code, out, err = run_cli("analyze", _i600_with(tmp_path, 'designation = "D12-5"\ndelay = "P"'))
    assert code == 2 and 'give one (designation = "D12-5" alone); the D12 is a single-use motor' in err, err


def test_a_single_use_motor_named_without_its_propellant_letter_keeps_its_refusal(run_cli, tmp_path):
    """AeroTech's "G80" .eng gives no case; its .rse, "G80T" (the T its propellant), says single-use: G80-P and
    delay = "P" are refused, not flown plugged as a motor of a case not known."""
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "G80-P")
    assert code == 2 and "no bundled G80 is sold plugged" in err and "single-use" in err, err
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--delay", "P")
    assert code == 2 and "single-use" in err, err


def test_a_motor_of_a_file_named_plugged_is_flown_plugged_as_the_bundled_one_is(run_cli, tmp_path):
    """`--motor FILE:C6-P` flew the file's C6 with a 5 s charge ("no delay given"): the -P was dropped. Now it is flown
    plugged where the bundled C6 of its maker is sold so (Klima's), and refused for a single-use motor (the Estes C6
    and D12) as `--motor D12-P` is."""
    klima = tmp_path / "Klima_C6.eng"   # the Klima C6's curve in a file that lists no P
    klima.write_text(f"C6 18 70 0-3-5 0.0096 0.0205 Klima\n{CURVE}", "utf-8")
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", f"{klima}:C6-P")
    assert code == 0 and "delays P (plugged)" in out and "no delay given" not in err + out, err
    for spec in ("Estes_C6.eng:C6-P", "Estes_D12.eng:D12-P", "D12-P"):
        code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", spec)
        assert code == 2 and "single-use motor" in err, (spec, err)
    design = tmp_path / "d.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"',
                                                                   'file = "Estes_D12.eng"\ndesignation = "D12-P"'))
    code, out, err = run_cli("analyze", design)
    assert code == 2 and "designation" in err and "single-use motor" in err, err
