"""Small slips (testers "recheck10" and "rso"): a rail reading out of range suggested, a wood and a laminate
unknown by their names, "5 secs" refused, a bearing of -0 shown as -0.0."""
import math

import pytest

from windtunnel import limits, materials, units

from conftest import EXAMPLES


def test_batch_suggests_only_rail_readings_that_are_rails(run_cli):
    code, out, err = run_cli("batch", EXAMPLES / "alpha.toml", "--rail", "36")
    assert code == 2 and '("36 in", "36 cm")' in err and '"36 m"' not in err, err
    assert limits.rail_readings(1.5) == '"1.5 m", "1.5 ft"'
    assert limits.rail_readings(0.001) == '"1 m", "36 in"'   # no unit makes it a rail: an example


@pytest.mark.parametrize("written, read", [("pine wood", "pine"), ("Pine", "pine"), ("G10", "fibreglass"),
                                           ("g-10", "fibreglass"), ("FR4", "fibreglass"), ("FR-4", "fibreglass")])
def test_a_wood_and_a_laminate_are_read_by_their_names(written, read):
    """"pine wood" was answered "did you mean 'plywood'?", and G10 (the README's fibreglass fin stock) unknown."""
    assert materials.known(written) == read
    assert materials.density(written) == materials.DENSITY[read]


def test_seconds_are_read_as_secs():
    assert units.parse("5 secs", "time", "s") == 5.0 == units.parse("5 sec", "time", "s")


def test_a_bearing_of_minus_zero_is_zero(run_cli):
    assert math.copysign(1.0, limits.check_bearing("wind_from", -0.0)) == 1.0
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "3 m/s", "--wind-from", "-0", "--json")
    assert code == 0, err
    assert "-0.0" not in out


@pytest.mark.parametrize("written, density", [("Delrin", 1420.0), ("acetal", 1420.0), ("POM", 1420.0),
                                              ("Lexan", 1200.0), ("cork", 240.0)])
def test_rail_button_and_other_everyday_materials_are_known(written, density):
    """A rail button of Delrin was refused ("did you mean 'depron'?", a 40 kg/m³ foam): OpenRocket's own rail
    button material, 1420 kg/m³ in its database."""
    assert materials.density(written) == density
