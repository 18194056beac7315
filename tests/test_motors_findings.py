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
