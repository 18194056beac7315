"""Testers' findings on motors: a nominal motor diameter against a bore written to the inch, where a motor's delays
come from, a stored simulation's inferred mass, a designation missing its propellant letter."""
import json

import pytest

LOC = '''
name = "LOC Precision IV"
units = { length = "in", mass = "oz" }

[[component]]
kind = "nose"
shape = "ogive"
length = 15
diameter = 4.0
thickness = 0.08
material = "polystyrene"

[[component]]
kind = "body"
length = 34
diameter = 4.0
thickness = 0.062
material = "cardboard"

[[fins]]
count = 4
root_chord = 9
tip_chord = 3.5
span = 4.5
sweep = 5.5
thickness = 0.125
material = "birch plywood"

[[mass]]
name = "29 mm mount, rings, shock cord"
mass = 5.0
position = 42

[motor]
designation = "AeroTech H128W-14A"
mount_diameter = MOUNT
'''


def checks_of(run_cli, path, *args) -> dict:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]}


@pytest.mark.parametrize("mount, status", [("1.14", "pass"), ("1.1", "fail")])
def test_a_29_mm_motor_fits_the_1_14_in_mount_tube_it_is_sold_for(run_cli, write_design, mount, status):
    """1.14 in (28.956 mm) is the bore 29 mm mount tubes are sold with: it was a fail, "29 mm (1.1 in) wide, the
    bore only 1.14 in", the motor reading narrower than the bore. A bore a real size under (1.1 in) still fails,
    its numbers written with the digits that tell them apart."""
    path = write_design(LOC.replace("MOUNT", mount))
    fit = checks_of(run_cli, path)["motor_fit"]
    assert fit["status"] == status and fit["limit"] == pytest.approx(float(mount) * 0.0254)
    if status == "pass":
        row = next(line for line in run_cli("analyze", path)[1].splitlines() if line.strip().startswith("motor_fit"))
        assert "29 mm (1.142 in) motor  1.14 in bore" in row
    else:
        assert fit["message"] == "The H128W is 29 mm (1.14 in) wide, the motor mount's bore only 1.1 in: it does not fit."


def test_a_comparison_of_two_lengths_gives_the_digits_that_part_them():
    from windtunnel.plausibility import motor_size
    assert motor_size("in", 0.029, beside=0.0289) == "29 mm (1.142 in)"   # 1.138 in beside it
    assert motor_size("in", 0.018) == "18 mm (0.71 in)"
    assert motor_size("mm", 0.029, beside=0.02896) == "29 mm"


def _delays_column(out: str) -> list[str]:
    return [line.split("  ")[-1].strip() for line in out.splitlines()[2:] if line.startswith("H")]


def test_a_motor_file_s_placeholder_0_takes_the_catalogue_s_delays_by_one_rule(run_cli):
    """thrustcurve.org's .eng files write a lone 0 where no delay is listed. AeroTech_H55.eng's H55W was listed
    "0 s" (its catalogue entry: 6, 10, 14 s) and AeroTech_H210.eng's H210R "0, 10 s or P" (the 10 and P taken
    silently, the 0 kept): both files now read as the catalogue reads them, and the listing says whose they are."""
    code, out, _ = run_cli("motors", "AeroTech_H55.eng")
    assert code == 0 and _delays_column(out) == ["6, 10, 14 s"]
    assert ("delays of the H55W: the bundled AeroTech H55W's (29 mm; windtunnel motors H55W lists them), as "
            "AeroTech_H55.eng lists 0, RASP's placeholder where none is listed") in out
    assert _delays_column(run_cli("motors", "H55W")[1]) == ["6, 10, 14 s", "6, 10, 14 s"]
    assert _delays_column(run_cli("motors", "AeroTech_H210.eng")[1]) == ["10 s or P"]
    assert _delays_column(run_cli("motors", "H210R")[1]) == ["10 s or P"]
    code, out, _ = run_cli("motors", "B6-0")   # a booster named so: its 0 is a delay
    assert next(line for line in out.splitlines() if line.startswith("B6-0")).endswith("  0 s")
    from windtunnel.inputs.delays import placeholder
    assert placeholder(("0",), "H55W") and not placeholder(("0",), "B6-0") and not placeholder(("0", "4"), "D12")


def test_the_same_motor_as_a_file_or_a_name_flies_the_same_delay_and_limits(run_cli):
    """big_vonkarman with --motor AeroTech_H55.eng was no-go (its charge at burnout, 147 m/s, "≤ 30 m/s"), with
    --motor H55W go (the 10 s delay, "≤ 25 m/s"): one motor, one delay, and the deployment limit the rocket's."""
    from conftest import EXAMPLES
    by_file = checks_of(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", "AeroTech_H55.eng")
    by_name = checks_of(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", "H55W")
    for checks in (by_file, by_name):
        assert checks["deployment_speed"]["status"] == "pass" and checks["deployment_speed"]["limit"] == 25
        assert checks["ejection_delay"]["message"].startswith("The 10 s delay (none given")
    assert "Its delays (6, 10, 14 s) are the bundled AeroTech H55W's" in by_file["ejection_delay"]["message"]
    # by name, the certification .eng flown (its "0") takes the .rse's delays, and says whose they are too
    assert "Its delays (6, 10, 14 s) are the bundled AeroTech H55W's of 172 mm (AeroTech_H55.rse)" in \
        by_name["ejection_delay"]["message"]
    row = next(line for line in run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", "H55W")[1].splitlines()
               if line.strip().startswith("deployment_speed"))
    assert "≤ 25 m/s (no-go > 30)" in row   # a high-power rocket: its no-go beside the warning's limit


def test_a_stored_simulation_s_masses_are_judged_within_their_rounding_and_not_as_a_header(run_cli):
    """pods-airframes-and-winglets.ork's configuration 1: its A8's digest names no bundled curve, so it flies the
    thrust and motor mass OpenRocket stored (14 → 10 g, written to the gram). That was NO-GO: "gives a total mass
    of 14 g where the bundled files give 16.4 g … 0.22 cal … is a number of its header another motor's?". Read
    anywhere in its rounding (13.5–14.5 g; the propellant 3–5 g, the catalogue's 3.3 among them) the least move is
    0.13 cal: a warning, in words for a stored simulation."""
    from conftest import ROOT
    path = ROOT / "tests" / "data" / "ork" / "pods-airframes-and-winglets.ork"
    code, out, err = run_cli("analyze", path, "--config", "1", "--json")
    data = json.loads(out)
    assert code == 0 and data["ready"] == "go", err
    mass = next(c for c in data["checks"] if c["name"] == "motor_curve" and "the bundled files of" in c["message"])
    assert mass["status"] == "warn" and mass["value"] == pytest.approx(0.13, abs=0.01)
    assert mass["message"].startswith("The A8 as OpenRocket's stored simulation 'Simulation 1' flew it gives a total "
                                      "mass of 14 g (stored to 1 g: 13.5–14.5 g) where the bundled files of the "
                                      "Estes A8 give 16.4 g;")
    assert "propellant" not in mass["message"] and "header" not in mass["message"]
    assert "OpenRocket flew them from its own file of the A8, not a bundled one" in mass["message"]


def test_a_stored_number_s_step_is_the_last_digit_it_is_written_to():
    from windtunnel.inputs.ork.motor import _written_step
    assert _written_step("0.014") == pytest.approx(0.001) and _written_step("1.4E-2") == pytest.approx(0.001)
    assert _written_step("0.0143") == pytest.approx(0.0001) and _written_step("x") == float("inf")


@pytest.mark.parametrize("typed, meant", [("H128-14A", "H128W-14A"), ("H128-14", "H128W-14"), ("H128", "H128W")])
def test_a_designation_missing_its_propellant_letter_is_offered_with_its_delay(run_cli, typed, meant):
    """"H128-14A" had no suggestion (its delay read as part of the name); "H128" had "did you mean H128W?"."""
    from conftest import EXAMPLES
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", typed)
    assert code == 2 and f"no motor '{typed}' in the bundled library; did you mean {meant}?" in err


def test_a_motor_the_catalogue_names_adjustable_is_drilled_whatever_it_is_called():
    """thrustcurve.org's AeroTech G125T-14A lists only its 14 s, AeroTech's adjustable delay: "G125T-10" was refused
    ("no bundled G125T offers a 10 s delay") and "G125T-14A" flown as if no shorter delay could be had. The
    H128W's files list 6, 10 and 14 s and name none adjustable: "H128W-14" is the 14 s of those, "H128W-14A" the
    adjustable reload (the flyer's A)."""
    from windtunnel.inputs import motors
    motor, delay = motors.find("G125T-10")
    assert (motor.adjustable, delay) == (14.0, 10.0)
    assert motors.find("G125T-14A")[0].adjustable == 14.0 and motors.find("G125T-14A")[1] == 14.0
    assert motors.find("G125T")[0].adjustable == 14.0
    with pytest.raises(KeyError):
        motors.find("G125T-16")
    assert motors.find("H128W-14")[0].adjustable is None and motors.find("H128W-14A")[0].adjustable == 14.0
    cesaroni = motors.find("24-E22-SS-13A")[0]   # its file lists the adjustment tool's settings: offered as listed
    assert cesaroni.adjustable is None and cesaroni.delays == ("4", "6", "8", "10", "13")
