"""The launch site's air (``[launch] site_altitude``, ``temperature``; ``--site-altitude``, ``--temperature``) in
every flight analyze's checks fly, as fly flies there.

Independent numbers: the US Standard Atmosphere 1976 troposphere in closed form (T = 288.15 − 0.0065 H,
P = 101325 (T/288.15)^5.25588, ρ = P/(R T) with the measured ground temperature), and the terminal speed
under a canopy ∝ 1/√ρ (memo eq. 26).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

ALPHA = (Path(__file__).resolve().parents[1] / "examples" / "alpha.toml").read_text(encoding="utf-8")
SITE = 3904 * 0.3048    # m: Black Rock's playa, 3904 ft
# The Alpha lands at 3.0 m/s under its 300 mm canopy; with a 160 mm one it lands at 5.5–5.9 m/s at sea level
# (checked below), under the 6 m/s descent limit, which the same rocket crosses in Black Rock's hot air.
SMALL_CANOPY = "diameter = 160 "


def _rho_ratio(altitude: float, celsius: float) -> float:
    """ρ0/ρ at a site ``altitude`` m above sea level on a ``celsius`` day (USSA76 troposphere, closed form)."""
    h = 6356766.0 * altitude / (6356766.0 + altitude)    # geopotential altitude (USSA76 eq. 18)
    pressure = 101325.0 * ((288.15 - 0.0065 * h) / 288.15) ** 5.25588
    return 1.225 / (pressure / (287.053 * (celsius + 273.15)))


def _design(write_design, launch: str = "", name: str = "site.toml") -> Path:
    motor = str(Path(__file__).resolve().parents[1] / "src" / "windtunnel" / "data" / "motors" / "Estes_C6.eng")
    text = ALPHA.replace('file = "Estes_C6.eng"', f"file = {json.dumps(motor)}")
    text = text.replace("diameter = 300 ", SMALL_CANOPY)
    assert SMALL_CANOPY in text and motor in text   # the example still reads so
    if launch:
        text = text.replace("[motor]", f"[launch]\n{launch}\n\n[motor]")
    return write_design(text, name)


HOT_PLAYA = 'site_altitude = "3904 ft"\ntemperature = "40 C"'


def _analyze(run_cli, path, *args) -> dict:
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code == 0, err
    return json.loads(out)


def _check(document: dict, name: str) -> dict:
    return next(c for c in document["checks"] if c["name"] == name)


def test_the_design_s_site_lands_it_faster_by_the_closed_form_and_the_check_warns(write_design, run_cli):
    sea = _analyze(run_cli, _design(write_design, name="sea.toml"))
    site = _analyze(run_cli, _design(write_design, HOT_PLAYA))
    assert 5.5 <= sea["flight_facts"]["descent_rate"] <= 5.9
    ratio = site["flight_facts"]["descent_rate"] / sea["flight_facts"]["descent_rate"]
    assert ratio == pytest.approx(math.sqrt(_rho_ratio(SITE, 40.0)), rel=0.01)
    assert _check(sea, "descent_rate")["status"] == "pass"
    assert _check(site, "descent_rate")["status"] == "warn"
    assert site["site"]["site_altitude"] == pytest.approx(SITE)
    assert site["site"]["ground_temperature_c"] == pytest.approx(40.0)
    assert sea["site"] == {"site_altitude": 0.0, "ground_temperature_c": pytest.approx(15.0)}
    # the thinner air drags less: it climbs higher
    assert site["flight_facts"]["apogee_altitude"] > sea["flight_facts"]["apogee_altitude"]


def test_the_options_give_the_same_air_as_the_table_and_override_it(write_design, run_cli):
    table = _analyze(run_cli, _design(write_design, HOT_PLAYA))
    plain = _design(write_design, name="plain.toml")
    given = _analyze(run_cli, plain, "--site-altitude", "3904 ft", "--temperature", "40 C")
    assert given["flight_facts"] == table["flight_facts"] and given["rail_exit"] == table["rail_exit"]
    assert given["at_max_mach"] == table["at_max_mach"]
    # the option over the file's value, as --rail over [launch] rail_length
    back = _analyze(run_cli, _design(write_design, HOT_PLAYA), "--site-altitude", "0 m", "--temperature", "15")
    assert back["flight_facts"]["descent_rate"] == pytest.approx(
        _analyze(run_cli, plain)["flight_facts"]["descent_rate"], rel=1e-6)


def test_a_temperature_in_fahrenheit_or_kelvin_is_that_day(write_design, run_cli):
    """104 °F and 313.15 K are the hot playa's 40 °C, on the command line and in the file's [launch] table."""
    table = _analyze(run_cli, _design(write_design, HOT_PLAYA))["flight_facts"]
    fahrenheit = _design(write_design, HOT_PLAYA.replace('temperature = "40 C"', 'temperature = "104 F"'), "f.toml")
    plain = _design(write_design, name="plain.toml")
    kelvin = _analyze(run_cli, plain, "--site-altitude", "3904 ft", "--temperature", "313.15 K")["flight_facts"]
    for facts in (_analyze(run_cli, fahrenheit)["flight_facts"], kelvin):
        assert facts.keys() == table.keys()
        for key, value in table.items():
            assert facts[key] == (value if not isinstance(value, float) else pytest.approx(value, rel=1e-9)), key
    assert table["descent_rate"] != _analyze(run_cli, plain)["flight_facts"]["descent_rate"]   # (a hotter day)


def test_fly_of_the_design_is_fly_at_the_site(write_design, run_cli):
    def flight(*args):
        code, out, err = run_cli("fly", *args, "--json", "--method", "point")
        assert code == 0, err
        return json.loads(out)

    table = flight(_design(write_design, HOT_PLAYA))
    given = flight(_design(write_design, name="plain.toml"), "--site-altitude", "3904 ft", "--temperature", "40 C")
    assert table["flight"] == given["flight"] and table["conditions"] == given["conditions"]
    cooler = flight(_design(write_design, HOT_PLAYA), "--temperature", "0")
    assert cooler["conditions"]["ground_temperature_c"] == pytest.approx(0.0)
    assert cooler["conditions"]["site_altitude"] == pytest.approx(SITE)


def test_the_terminal_says_where_the_flights_are(write_design, run_cli):
    out = run_cli("analyze", _design(write_design, HOT_PLAYA))[1]
    assert "flights at site 1190 m, 40 °C" in out and "sea level" not in out
    out = run_cli("analyze", _design(write_design, name="plain.toml"))[1]
    assert "flights at sea level, 15 °C" in out and "[launch] site_altitude" in out


@pytest.mark.parametrize("launch, field, words", [
    ('site_altitude = "9000 m"', "launch.site_altitude", "9000 m is outside -500–6000 m"),
    ('temperature = "90 C"', "launch.temperature", "90 °C is outside -60–60 °C"),
    # a bare number hotter than any launch day: a °F without its unit (59 °F is the standard day's 15 °C)
    ("temperature = 59", "launch.temperature", '59 has no unit: 59 °C is hotter than any launch day; give its unit '
                                               '("59 F" is 15 °C, "59 C")'),
    # 300 in K is a warm day, named first; in °F no launch day's
    ("temperature = 300", "launch.temperature", 'give its unit ("300 K" is 27 °C, "300 F" is 149 °C, "300 C")'),
    # a launch day in °C and in °F both (45 °C, or 7 °C): its unit asked for, as a bare --wind over 20 mph's
    ("temperature = 45", "launch.temperature", '45 has no unit: 45 °C is a very hot day, and 45 °F a cool one (7 °C); '
                                               'give its unit ("45 C" or "45 F")'),
    ('temperature = "hot"', "launch.temperature", "'hot' is not a temperature"),
    ('temperature = "20 X"', "launch.temperature", "unknown temperature unit 'X'"),
])
def test_a_bad_site_is_one_line_exit_2(write_design, run_cli, launch, field, words):
    code, out, err = run_cli("analyze", _design(write_design, launch))
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and field in err and words in err, err


def test_batch_assesses_a_design_at_its_own_site(write_design, run_cli):
    """batch takes the design's [launch] air as analyze does: the same rail exit and max-Mach margin, not
    the sea-level ones."""
    def row(path):
        code, out, err = run_cli("batch", path, "--json")
        assert code in (0, 1), err
        return json.loads(out)["rows"][0]

    path = _design(write_design, HOT_PLAYA)
    site, alone = row(path), _analyze(run_cli, path)
    sea = row(_design(write_design, name="plain.toml"))
    assert site["rail_exit_speed"] == pytest.approx(alone["rail_exit"]["speed"], rel=1e-12)
    assert site["at_max_mach_margin_cal"] == pytest.approx(alone["at_max_mach"]["margin_cal"], rel=1e-12)
    assert site["rail_exit_speed"] != pytest.approx(sea["rail_exit_speed"], rel=1e-6)


@pytest.mark.parametrize("written", ["1190", '"1190"'], ids=["bare", "quoted, no unit"])
def test_a_bare_site_altitude_in_a_millimetre_file_asks_for_its_unit(write_design, run_cli, written):
    """1190 in a mm file would be a site 1.19 m above sea level, inside the plausible range: a silent
    sea-level flight for a 1,190 m site. A bare number is taken only where the file's unit is m or ft; quoted
    without a unit, it says no more (it flew at "site 1 m")."""
    code, _, err = run_cli("analyze", _design(write_design, f"site_altitude = {written}"))
    assert code == 2
    assert "launch.site_altitude" in err and '"1190 m"' in err and len(err.strip().splitlines()) == 1


def test_a_dispersion_flies_at_the_design_s_site(write_design, run_cli):
    """Each sample flies in the design's site air: with no spread, its descent is the sea-level one × √(ρ0/ρ)
    (memo eq. 26), as analyze's is."""
    def first_row(path) -> dict:
        code, out, err = run_cli("dispersion", path, "-n", "1", "--workers", "1", "--json")
        assert code == 0, err
        return json.loads(out)["rows"][0]
    sea, site = first_row(_design(write_design, name="sea.toml")), first_row(_design(write_design, HOT_PLAYA))
    ratio = site["descent_rate"] / sea["descent_rate"]
    assert ratio == pytest.approx(math.sqrt(_rho_ratio(SITE, 40.0)), rel=0.01)
    assert site["apogee_altitude"] > sea["apogee_altitude"]   # the thinner air drags less


def test_an_ork_simulated_at_a_site_says_so_where_it_is_flown_at_sea_level(tmp_path, run_cli):
    """OpenRocket's saved simulations record their launch site (<launchaltitude>); an .ork's simulation
    settings are not the design's, so analyze and fly fly at sea level unless told, and say where OpenRocket
    flew it (its stored results are at that site) and how to match it."""
    import re
    import zipfile
    source = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"
    ork = tmp_path / "at_1400_m.ork"
    with zipfile.ZipFile(source) as z, zipfile.ZipFile(ork, "w") as out:
        for name in z.namelist():
            data = z.read(name)
            if name.endswith(".ork"):
                data, n = re.subn(rb"<launchaltitude>[^<]*</launchaltitude>",
                                  b"<launchaltitude>1400.0</launchaltitude>", data)
                assert n > 0
            out.writestr(name, data)
    note = 'launched from a site 1400 m above sea level; here it is 0 m (--site-altitude "1400 m"'
    assert note in run_cli("fly", ork)[1]
    assert note in run_cli("analyze", ork)[1]
    assert "launched from a site" not in run_cli("fly", ork, "--site-altitude", "1400 m")[1]
    assert "launched from a site" not in run_cli("analyze", source)[1]   # simulated at sea level: nothing to say


def test_pivot_s_rail_exit_is_analyze_s_at_the_site(write_design, run_cli):
    """The pivot's envelope at rail exit flies the rail in the design's site air, as analyze's does."""
    path = _design(write_design, HOT_PLAYA)
    code, out, err = run_cli("pivot", path, "--json")
    assert code == 0, err
    assert json.loads(out)["envelope"]["rail_speed"] == pytest.approx(_analyze(run_cli, path)["rail_exit"]["speed"],
                                                                      rel=1e-12)


def test_a_high_site_s_faster_descent_is_not_read_as_a_unit_slip(run_cli):
    """big_vonkarman's 60 cm canopy lands at 6.6 m/s at sea level, 7.3 m/s at 2,000 m (√(ρ₀/ρ) ≈ 1.10): there it was
    asked "is its diameter in in, not the file's cm?". The size is judged on the sea-level rate."""
    rates = {}
    big = Path(__file__).resolve().parents[1] / "examples" / "big_vonkarman.toml"
    for site in ("0", "2000 m"):
        doc = json.loads(run_cli("analyze", big, "--site-altitude", site, "--json")[1])
        rates[site] = {c["name"]: c for c in doc["checks"]}["descent_rate"]
    assert rates["2000 m"]["value"] > rates["0"]["value"] > 6
    assert all("not the file's cm" not in r["message"] and "parachute would give 4.5 m/s" in r["message"]
               for r in rates.values())
