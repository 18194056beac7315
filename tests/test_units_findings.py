"""Everyday unit slips: a swept bare launch field read row by row, a European thousands point in a height, the
spellings of units people type."""
from __future__ import annotations

import pytest

from conftest import EXAMPLES
from test_air_findings import INCH

ALPHA = EXAMPLES / "alpha.toml"


def test_a_swept_bare_temperature_or_site_altitude_is_asked_once_before_any_row(run_cli, tmp_path):
    """`--vary launch.temperature=30:90:3` flew its 30 row at 30 °C (a range of °F: −1 °C there) and refused its 60
    and 90 rows in the error column, exit 0; `launch.site_altitude=0:4600:3` in a mm design flew the 0 row and
    refused the others so. The design reader's bare rule now refuses the --vary once, naming the unit to give."""
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.temperature=30:90:3")
    assert code == 2 and out == "" and "--vary launch.temperature=30:90:3: 60 has no unit" in err and \
        '"30 F:90 F:3"' in err, (out, err)
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.site_altitude=0:4600:3")
    assert code == 2 and out == "" and "a bare 2300 reads as 2300 mm" in err and '"0 m:4600 m:3"' in err, err
    inch = tmp_path / "inch.toml"
    inch.write_text(INCH)
    code, out, err = run_cli("sweep", inch, "--workers", "1", "--vary", "launch.site_altitude=0,4600")
    assert code == 2 and '"0 ft,4600 ft"' in err, err
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.temperature=0:30:3")
    assert code == 0 and out.count("go     stable") == 3, (out, err)   # °C below 32: read so, as analyze does


def test_a_height_whose_points_may_group_thousands_is_asked_not_read_as_a_decimal(run_cli, tmp_path):
    """`fly --site-altitude "1.400 m"` (1400 m as German or Spanish write it) flew at "site 1 m, 15.0 °C", apogee
    379 m, where 1400 m gives 408 m. A height with points between groups of three is now asked for, in one line."""
    from windtunnel import units

    for typed, meant in (("1.400 m", '"1400 m" for 1,400 m, or "1.4 m"'), ("4.600 ft", '"4600 ft"'),
                         ("1.524 m", '"1524 m" for 1,524 m, or "1.5240 m"'), ("1.400.000 m", '"1400000 m"')):
        with pytest.raises(units.UnitError, match="may group thousands with a point") as refused:
            units.parse(typed, "height", "m")
        assert meant in str(refused.value), refused.value
    for typed, metres in (("1400 m", 1400.0), ("1.4 m", 1.4), ("1.5240 m", 1.524), ("0.400 km", 400.0),
                          ("1.524 km", 1524.0)):
        assert units.parse(typed, "height", "m") == pytest.approx(metres)
    assert units.parse("1.400 m", "length", "mm") == pytest.approx(1.4)   # a part's size, not a height: as before
    code, out, err = run_cli("fly", ALPHA, "--site-altitude", "1.400 m")
    assert code == 2 and out == "" and err.count("\n") == 1 and "--site-altitude: '1.400 m' may group" in err, err
    design = tmp_path / "site.toml"
    design.write_text(ALPHA.read_text() + '\n[launch]\nsite_altitude = "4.600 ft"\n')
    code, out, err = run_cli("analyze", design)
    assert code == 2 and "launch.site_altitude: '4.600 ft' may group thousands" in err, err
    design.write_text(ALPHA.read_text() + '\n[launch]\nsite_altitude = "10 ft"\n')   # 3.048 m, written back unasked
    code, _, err = run_cli("export", design, "-o", tmp_path / "copy.toml")
    assert code == 0 and 'site_altitude = "3.0480 m"' in (tmp_path / "copy.toml").read_text(), err
    code, out, err = run_cli("analyze", tmp_path / "copy.toml")
    assert code == 0, err


def test_everyday_spellings_of_units_are_read_and_an_unknown_one_is_named(run_cli):
    """`--wind "10 km/hr"`, `"5 m/sec"`, `"5 m s^-1"`, `--rail "36 in."`, `--angle "10º"` (º: a Spanish keyboard's
    degree), `--temperature "86 degF"`, `"30 celsius"` were each "unknown unit"; a slip or a unit of another quantity
    ("10 knts", "15 ft" for a wind) listed the known units only. They are read now, or named."""
    from windtunnel import limits, units

    for typed, kind, si in (("10 km/hr", "speed", 10 / 3.6), ("10 kmph", "speed", 10 / 3.6), ("5 m/sec", "speed", 5),
                            ("5 m s^-1", "speed", 5), ("5 ms-1", "speed", 5), ("15 ft/sec", "speed", 4.572),
                            ("10 mi/h", "speed", 4.4704), ("36 in.", "length", 0.9144), ("2 lbs.", "mass", 0.90718474),
                            ("10º", "angle", 10)):
        assert units.parse(typed, kind, "m") == pytest.approx(si), typed
    for typed, celsius in (("86 degF", 30), ("30 deg C", 30), ("30 ºC", 30), ("86 fahrenheit", 30),
                           ("30 celsius", 30), ("300 kelvin", 26.85)):
        assert limits.temperature_c(typed) == pytest.approx(celsius), typed
    for typed, kind, said in (("10 knts", "speed", "did you mean 'knots'?"), ("8 gr", "mass", "did you mean 'g'?"),
                              ("15 ft", "speed", "ft is a unit of length, not of speed"),
                              ("8 mm", "mass", "mm is a unit of length, not of mass")):
        with pytest.raises(units.UnitError, match="unknown") as refused:
            units.parse(typed, kind, "m")
        assert str(refused.value).endswith(said), refused.value
    for typed, kind in (("10 mhp", "speed"), ("1 km", "length"), ("1 yd", "length")):   # no misleading hint
        with pytest.raises(units.UnitError) as refused:
            units.parse(typed, kind, "m")
        assert str(refused.value).endswith(")"), refused.value
    code, out, err = run_cli("analyze", ALPHA, "--wind", "10 knts")
    assert code == 2 and out == "" and err.count("\n") == 1 and "did you mean 'knots'?" in err, err


def test_a_delay_written_bare_in_milliseconds_is_named(run_cli, tmp_path):
    """`[motor] delay = 5000` (5 s in ms) was "5000 s is outside 0–60 s" with no word of the unit; it now asks
    'did you mean "5000 ms" (5 s)?'. A bare 70 (no delay in ms either: 0.07 s) is refused as before."""
    text = ALPHA.read_text()
    assert 'file = "Estes_C6.eng"' in text
    for delay, said in (("5000", 'motor.delay: 5000 s is outside 0–60 s (an ejection delay); did you mean "5000 ms" '
                                 '(5 s)?'), ("70", "motor.delay: 70 s is outside 0–60 s (an ejection delay)\n")):
        design = tmp_path / f"d{delay}.toml"
        design.write_text(text.replace('file = "Estes_C6.eng"', f'designation = "C6"\ndelay = {delay}'))
        code, out, err = run_cli("analyze", design)
        assert code == 2 and err.endswith(said if said.endswith("\n") else said + "\n"), err


def test_a_delay_option_written_bare_in_milliseconds_is_named_as_the_design_field_is(run_cli):
    """`fly --delay 5000` got click's "5000.0 is not in the range 0.0<=x<=60.0." while `[motor] delay = 5000` asks
    'did you mean "5000 ms" (5 s)?'; the option now asks the same, by the same rule (limits.bare_ms_meant): a bare
    70 (0.07 s as ms) keeps click's range message, and `--dt 5` (5 ms is under a second) gets no such hint."""
    code, out, err = run_cli("fly", ALPHA, "--delay", "5000")
    said = "'--delay': 5000 s is outside 0–60 s; did you mean \"5000 ms\" (5 s)?"
    assert code == 2 and out == "" and said in err, err
    for option, value in (("--delay", "70"), ("--dt", "5")):
        code, out, err = run_cli("fly", ALPHA, option, value)
        assert code == 2 and "is not in the range" in err and "did you mean" not in err, err


def test_the_api_s_delay_written_in_milliseconds_is_named_as_the_option_s_is():
    """`windtunnel.fly(rocket, delay=5000)` said only "5000.0 is not in the range 0.0<=x<=60.0." where `--delay 5000`
    asks about milliseconds; it now names the seconds to give, by the same rule (70, 0.07 s as ms, and -1 keep the
    range's words); the seconds it names fly as that delay."""
    import windtunnel
    rocket = windtunnel.load(ALPHA)
    with pytest.raises(windtunnel.InputError) as said:
        windtunnel.fly(rocket, delay=5000)
    assert "delay: 5000 s is outside 0–60 s; did you mean milliseconds? delay=5 is 5000 ms" in str(said.value)
    for value in (70, -1):
        with pytest.raises(windtunnel.InputError, match="is not in the range 0.0<=x<=60.0") as said:
            windtunnel.fly(rocket, delay=value)
        assert "milliseconds" not in str(said.value)


def test_an_infill_takes_the_percent_sign_as_turbulence_does(run_cli):
    """`--infill "20%"` was refused "'20%' is not a valid float" while `--turbulence "10%"` takes the sign; both now
    read it by one rule (units.percent): "20%" is the print a bare 20 is (a bare number from 1 up a percentage, as
    --turbulence reads one), and a word that is no percentage is refused naming the form."""
    import json
    mesh = ("analyze", EXAMPLES.parent / "meshes" / "alpha.stl", "--material", "PLA", "--wall", "1.2 mm", "--json")
    launches = []
    for infill in ("20%", "20"):
        code, out, err = run_cli(*mesh, "--infill", infill)
        assert code == 0, err
        launches.append(json.loads(out)["launch"])
    assert launches[0] == launches[1] and launches[0]["mass"] > 0
    code, out, err = run_cli(*mesh, "--infill", "20 pc")
    assert code == 2 and "'--infill': expected a percentage such as \"20%\" or 20, got '20 pc'" in err, err
