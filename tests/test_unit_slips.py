"""Everyday unit slips in options (the tester's "flyer" findings): each read as written, or refused in one line."""
import json

import pytest

from windtunnel import limits, units
from windtunnel.errors import InputError
from windtunnel.studies.uncertain import Normal, quantity

from conftest import EXAMPLES
from test_plausibility import error_line

MPH, KMH, INCH = 0.44704, 1 / 3.6, 0.0254
BIG = EXAMPLES / "big_vonkarman.toml"   # a 100 cm rocket, its length in cm
ALPHA = EXAMPLES / "alpha.toml"         # a 270 mm rocket, in mm


def _wind(text):
    return quantity(text, "--wind", "speed", "m/s", "wind_speed", "dispersion_wind_sigma")


@pytest.mark.parametrize("typed, nominal, sigma", [
    ("4±2 mph", 4 * MPH, 2 * MPH),            # was 4 m/s ± 2 mph
    ("8±3 mph", 8 * MPH, 3 * MPH),            # was 8 m/s
    ("10±5 km/h", 10 * KMH, 5 * KMH),         # was "10 has no unit"
    ("4 m/s±2", 4.0, 2.0),                    # a unit after the mean is the spread's too
    ("4 mph±2 m/s", 4 * MPH, 2.0),            # two units, each its own number's
    ("4±2", 4.0, 2.0),                        # bare: m/s
])
def test_a_unit_written_once_at_the_end_is_both_numbers(typed, nominal, sigma):
    got = _wind(typed)
    assert got.nominal == pytest.approx(nominal) and got.sigma == pytest.approx(sigma)


def test_a_cg_spread_s_unit_is_its_shift_s_too():
    """`--cg "+0.1±0.1 in"` was a 0.1 mm shift ± 2.54 mm in a mm design."""
    got = quantity("+0.1±0.1 in", "--cg", "length", "mm", "dispersion_cg_shift", "dispersion_cg_sigma")
    assert got.nominal == pytest.approx(0.1 * INCH) and got.sigma == pytest.approx(0.1 * INCH)
    assert quantity("±3 mm", "--cg", "length", "in", "dispersion_cg_shift", "dispersion_cg_sigma") == \
        Normal(0.0, pytest.approx(0.003))


def test_a_bare_fast_wind_and_a_bad_unit_on_the_spread_are_still_refused():
    with pytest.raises(InputError, match="20 has no unit"):
        _wind("20±5")
    with pytest.raises(InputError, match="unknown speed unit 'mhp' in '2 mhp'"):
        _wind("4±2 mhp")


def test_dispersion_says_the_wind_it_read(run_cli):
    code, out, err = run_cli("dispersion", ALPHA, "-n", "3", "--wind", "4±2 mph", "--workers", "1")
    assert code == 0 and "wind 1.79 ± 0.894 m/s" in out, err


RAIL_SLIP = ('windtunnel: error: --rail: 36 cm is shorter than this 100 cm rocket; did you mean "36 in"? (a bare '
             'number is in the design\'s cm: "36 cm" for a rail that short)')


@pytest.mark.parametrize("command, more", [
    ("analyze", ()), ("fly", ()), ("pivot", ()), ("report", ("-o", "{tmp}/r.pdf")),
    ("dispersion", ("-n", "2", "--workers", "1")),
    ("sweep", ("--vary", "fins[0].span=5:6:2", "--workers", "1")),
])
def test_a_bare_rail_shorter_than_the_rocket_in_its_unit_is_asked_for_its_unit(run_cli, tmp_path, command, more):
    """`analyze big_vonkarman.toml --rail 36` flew from a 0.36 m rail under the 1 m rocket (GO) where a mm design's
    bare 36 was refused, "did you mean 36 in?": every command that takes --rail asks the same."""
    args = [a.format(tmp=tmp_path) for a in more]
    assert error_line(run_cli, command, BIG, "--rail", "36", *args) == RAIL_SLIP


def test_a_rail_with_its_unit_or_as_long_as_the_rocket_is_taken(run_cli):
    for rail, metres in (("36 cm", 0.36), ("150", 1.5), ("36 in", 36 * INCH)):
        code, out, err = run_cli("analyze", BIG, "--json", "--rail", rail)
        assert code == 0 and json.loads(out)["rail_exit"]["rail_length"] == pytest.approx(metres), (rail, err)


def test_the_rail_rule_is_one_for_every_unit():
    """Shorter than the rocket where another unit makes it a longer rail: asked, whatever the file's unit."""
    assert '"36 in"' in limits.rail_under_rocket(36, "cm", 1.0)
    assert '"30 in"' in limits.rail_under_rocket(30, "cm", 0.8)
    assert limits.rail_under_rocket(1, "m", 1.2) is None       # 1 ft is shorter still: 1 m it is
    assert limits.rail_under_rocket(36, "in", 1.02) is None    # 36 ft is no rail
    assert limits.rail_under_rocket(150, "cm", 1.0) is None    # as long as the rocket
    assert limits.rail_under_rocket(90, "cm", 1.0) is None     # a 3 ft rod under a 1 m rocket: usual
    assert limits.rail_under_rocket(900, "mm", 1.2) is None    # 900 mm it is: no one types a rail's cm in a mm file
    assert '"1.5 m"' in limits.rail_under_rocket(1.5, "ft", 1.2)   # a rail's metres bare in a feet file


def test_a_wind_bearing_is_one_rule_in_a_design_and_on_the_command_line(run_cli, write_design):
    """`wind_from = 400` said "outside -360–360 ° (a fin roll angle)"; `wind_from = -45` flew as 315° where
    `--wind-from -90` was refused: a bearing 0–360 in both, a negative one named as the bearing it would be."""
    alpha = ALPHA.read_text()
    for value, said in (("400", "400 ° is outside 0–360 ° (a wind's bearing, where it blows from, clockwise from "
                                "north)"),
                        ("-45", "-45 ° is outside 0–360 ° (a wind's bearing, where it blows from, clockwise from "
                                "north): for 45° anticlockwise from north give 315")):
        path = write_design(alpha.replace("[motor]", f'[launch]\nwind = "4 m/s"\nwind_from = {value}\n\n[motor]'))
        assert error_line(run_cli, "fly", path) == f"windtunnel: error: {path}: launch.wind_from: {said}"
    said = ("-90 ° is outside 0–360 ° (a wind's bearing, where it blows from, clockwise from north): for 90° "
            "anticlockwise from north give 270")
    assert error_line(run_cli, "fly", ALPHA, "--wind", "4", "--wind-from", "-90") == \
        f"windtunnel: error: --wind-from: {said}"
    assert error_line(run_cli, "dispersion", ALPHA, "-n", "2", "--wind", "4", "--wind-from", "-90±10") == \
        f"windtunnel: error: --wind-from: {said}"
    path = write_design(alpha.replace("[motor]", '[launch]\nrail_angle = 5\nrail_bearing = -30\n\n[motor]'))
    assert "launch.rail_bearing: -30 ° is outside 0–360 ° (a bearing, the way a launch rail leans" in \
        error_line(run_cli, "fly", path)
    for value in ("0", "360", '"NW"'):
        path = write_design(alpha.replace("[motor]", f'[launch]\nwind = "4 m/s"\nwind_from = {value}\n\n[motor]'))
        assert run_cli("fly", path, "--json")[0] == 0, value


def test_time_options_convert_their_units(run_cli):
    """`--delay 5000ms` was told to give "5000 s"; --dt and a design's delays take the same units."""
    from windtunnel.commands.common import Seconds
    assert Seconds().convert("5000 ms", None, None) == pytest.approx(5.0)
    assert Seconds().convert("0.5 min", None, None) == pytest.approx(30.0)
    assert units.parse("250 msec", "time", "s") == pytest.approx(0.25)
    memo = [run_cli("fly", ALPHA, "--method", "memo", "--dt", dt, "--json") for dt in ("0.002", "2 ms")]
    assert memo[0][0] == 0 and memo[0][1] == memo[1][1]


@pytest.mark.parametrize("typed, kind, si", [
    ("10 MPH", "speed", 10 * MPH), ("5 M/S", "speed", 5.0), ("18 KM/H", "speed", 5.0),
    ("10 KT", "speed", 10 * 0.514444),
    ("24.8 MM", "length", 0.0248), ("3 FT", "length", 0.9144), ("36 IN", "length", 36 * INCH), ("2 CM", "length", 0.02),
    ("45 KG", "mass", 45.0), ("5 S", "time", 5.0), ("500 MS", "time", 0.5), ("35 DEG", "angle", 35.0),
])
def test_units_are_read_in_any_case(typed, kind, si):
    assert units.parse(typed, kind, "m") == pytest.approx(si, rel=1e-5)


@pytest.mark.parametrize("typed, kind, meaning", [("3 M", "length", "mega, or the nautical mile"),
                                                   ("45 G", "mass", "giga, or g the acceleration")])
def test_a_capital_that_is_another_symbol_is_not_read_as_the_lower_case_unit(typed, kind, meaning):
    with pytest.raises(units.UnitError, match=f"{typed.split()[1]} is {meaning}: write '{typed.split()[1].lower()}'"):
        units.parse(typed, kind, "m")


def test_the_command_line_reads_a_capitalised_wind(run_cli):
    """`--wind "10 MPH"` and `--wind "5 M/S"` were refused for their capitals."""
    for shouted, written in (("10 MPH", "10 mph"), ("5 M/S", "5 m/s")):
        flights = [run_cli("fly", ALPHA, "--wind", w, "--json") for w in (shouted, written)]
        assert flights[0][0] == 0 and flights[0][1] == flights[1][1], flights[0][2]


def test_a_wind_height_past_its_range_names_the_feet_that_fit(run_cli):
    assert error_line(run_cli, "fly", ALPHA, "--wind", "4", "--wind-height", "200 m") == \
        ('windtunnel: error: --wind-height: 200 m is not the height a wind speed is measured at (1–100 m); did you '
         'mean "200 ft"?')
    # bare, in the design's mm (as its [launch] wind_height is read): the feet still named, not 200 in (5 m)
    assert error_line(run_cli, "fly", ALPHA, "--wind", "4", "--wind-height", "200").endswith(
        '200 mm is not the height a wind speed is measured at (1–100 m); did you mean "200 ft"?')
