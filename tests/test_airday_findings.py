"""The day's findings: analyze and report take fly's day options (--turbulence, --wind-height, --wind-from,
--angle, --seed), fly warns of a landing off the field, a bare temperature in an inch design is asked for its unit,
heights and bearings shown to sensible digits."""
from __future__ import annotations

import json

from conftest import EXAMPLES


def _marginal(tmp_path, launch: str = "", name: str = "marginal"):
    """The Alpha on smaller fins with 45 g of ballast (a tester's "Marginal"): GO in 8 m/s of steady wind off a
    0.6 m rail, its margin at the stated gust of 20 % turbulence below zero."""
    text = (EXAMPLES / "alpha.toml").read_text()
    for old, new in (("root_chord = 50", "root_chord = 40"), ("tip_chord = 30", "tip_chord = 20"),
                     ("span = 50 ", "span = 34 ")):
        assert old in text, old
        text = text.replace(old, new)
    text = text.replace("[motor]", '[[mass]]\nname = "ballast"\nmass = 45\nposition = 183\n\n[motor]', 1)
    text = text.replace('file = "Estes_C6.eng"', 'designation = "C6"')
    design = tmp_path / f"{name}.toml"
    design.write_text(text + launch)
    return design


def _checks(run_cli, *args) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    document = json.loads(out)
    return document, {c["name"]: c for c in document["checks"]}


def test_analyze_takes_the_days_options_as_the_designs_launch_table_gives_them(run_cli, tmp_path):
    """analyze had no --turbulence, --wind-height, --wind-from, --angle or --seed: "analyze --turbulence 20%" was
    refused, and a flyer with a handheld reading at 2 m could not say its height. Given as options, they are the
    day the checks judge, exactly as the same values in the design's [launch] are."""
    plain = _marginal(tmp_path)
    base = ("--rail", "0.6 m", "--wind", "8 m/s")
    _, calm = _checks(run_cli, plain, *base)
    options_doc, by_options = _checks(run_cli, plain, *base, "--turbulence", "20%", "--wind-height", "2 m",
                                      "--wind-from", "N", "--angle", "10", "--seed", "3")
    tabled = _marginal(tmp_path, '\n[launch]\nturbulence = "20%"\nwind_height = "2 m"\nwind_from = "N"\n'
                       'rail_angle = 10\nseed = 3\n', "tabled")
    _, by_table = _checks(run_cli, tabled, *base)
    assert "At the stated gust" not in calm["margin_in_wind"]["message"], calm["margin_in_wind"]
    assert options_doc["ready"] == "no-go" and by_options["margin_in_wind"]["status"] == "fail", by_options
    assert by_options["margin_in_wind"]["value"] < calm["margin_in_wind"]["value"] - 0.3, (calm, by_options)
    assert "At the stated gust" in by_options["margin_in_wind"]["message"]
    assert "gust seed 3" in by_options["margin_in_wind"]["message"]
    assert "at 2 m" in by_options["launch_wind"]["message"], by_options["launch_wind"]
    assert by_options["rail_angle"]["value"] == 10, by_options["rail_angle"]
    for name, check in by_table.items():
        assert (check["status"], check["value"]) == (by_options[name]["status"], by_options[name]["value"]), name


def test_report_takes_the_days_options_too(run_cli, tmp_path):
    """report shares analyze's options: its verdict is of the day --turbulence states."""
    code, _, err = run_cli("report", _marginal(tmp_path), "--rail", "0.6 m", "--wind", "8 m/s", "--turbulence",
                           "20%", "-o", tmp_path / "r.pdf")
    assert code == 0, err
    assert "no-go" in err, err


def test_analyze_refuses_gusts_of_no_wind_as_fly_does(run_cli):
    """--turbulence or --wind-from without a wind: refused in one line naming the option, as fly refuses them."""
    for option, value in (("--turbulence", "20%"), ("--wind-from", "N")):
        code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", option, value)
        assert code == 2 and f"{option}: of no wind: give its speed too" in err, err


def test_analyze_all_configs_refuses_the_days_options(run_cli):
    """analyze --all-configs judges each configuration on analyze's defaults: a day option would look applied."""
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--all-configs", "--angle", "5")
    assert code == 2 and "--angle: has no effect on --all-configs" in err, err


def test_fly_warns_of_a_landing_off_the_field_in_analyzes_words(run_cli):
    """fly printed "landing 121.1 s, 1407 m away towards 90°" in 20 mph with no word, where analyze warned of the
    same flight (launch_site: beyond half the site's 400 ft side): fly says it in analyze's words."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "20 mph")
    assert code == 0, err
    code, analysed, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "20 mph", "--json")
    site = next(c for c in json.loads(analysed)["checks"] if c["name"] == "launch_site")
    assert site["status"] == "warn", site
    assert f"  warning: {site['message']}" in out, out
    assert "m from the pad, beyond half (61 m) the 400 ft (122 m) side" in out, out


def test_fly_says_nothing_of_the_field_in_still_air_or_within_it(run_cli):
    """In still air the landing is by the pad: no word of the field."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml")
    assert code == 0, err
    assert "side of the site it needs" not in out, out


def test_a_staged_fly_warns_of_its_landing_off_the_field_too(run_cli):
    """The staged flight's last stage lands off the field in a 5 m/s wind: said as analyze's launch_site says it."""
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "5 m/s")
    assert code == 0, err
    assert "  warning: In the 5.0 m/s wind it lands" in out and "side of the site it needs, off such a field" in out, \
        out



def _inch_design(tmp_path, launch: str = ""):
    """A small design in inches (a tester's "Inchy"), with ``launch`` as its [launch] table's lines."""
    text = ('name = "Inchy"\nunits = { length = "in", mass = "oz" }\n'
            '[[component]]\nkind = "nose"\nshape = "ogive"\nlength = 2.75\ndiameter = 0.976\nthickness = 0.06\n'
            'material = "polystyrene"\n[[component]]\nkind = "body"\nlength = 7.9\ndiameter = 0.976\n'
            'thickness = 0.02\nmaterial = "cardboard"\n[[fins]]\nkind = "trapezoidal"\ncount = 3\nroot_chord = 2\n'
            'tip_chord = 1.2\nspan = 2\nsweep = 0.8\nthickness = 0.08\nmaterial = "balsa"\n[[mass]]\n'
            'name = "parachute"\nmass = 0.28\nposition = 4.7\n[motor]\ndesignation = "C6-5"\n[recovery]\n'
            'kind = "parachute"\ndiameter = 12\ncd = 0.8\n' + (f"[launch]\n{launch}\n" if launch else ""))
    design = tmp_path / "inch.toml"
    design.write_text(text)
    return design


def test_a_bare_temperature_in_an_inch_design_is_asked_for_its_unit(run_cli, tmp_path):
    """`fly inch.toml --temperature 25` flew 25 °C with no word, where a bare --wind or --site-altitude is refused
    there: 25 °F is −4 °C, air 11 % denser. Refused, naming both readings, for the option and the [launch] field."""
    design = _inch_design(tmp_path)
    code, _, err = run_cli("fly", design, "--temperature", "25")
    assert code == 2, err
    assert ('--temperature: a bare 25 reads as 25 °C, but the design measures in inches, where a temperature is most '
            'likely in °F (25 °F is -4 °C): give its unit ("25 F" or "25 C")') in err, err
    code, out, err = run_cli("fly", design, "--temperature", "25 F")
    assert code == 0 and "site 0 m, -3.9 °C" in out, err
    code, _, err = run_cli("analyze", _inch_design(tmp_path, "temperature = 25"))
    assert code == 2 and "launch.temperature: a bare 25 reads as 25 °C" in err, err


def test_a_bare_temperature_in_a_metric_design_is_still_celsius(run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--temperature", "25")
    assert code == 0 and "site 0 m, 25.0 °C" in out, err


def test_a_wind_height_in_feet_is_shown_to_a_tenth_of_a_metre(run_cli, tmp_path):
    """wind_height = "33 ft" was shown "at 10.0584 m" in fly's wind line and analyze's checks: now "at 10.1 m"."""
    design = tmp_path / "ft.toml"
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6"')
    design.write_text(text + '\n[launch]\nwind = "10 kn"\nwind_height = "33 ft"\n')
    code, out, err = run_cli("fly", design)
    assert code == 0, err
    assert "wind 5.14 m/s from 270° at 10.1 m (power profile)" in out, out
    code, out, err = run_cli("analyze", design)
    assert code == 0, err
    assert "10.0584" not in out and "wind at 10.1 m (" in out, out


def test_the_json_landing_bearing_is_rounded_to_a_hundredth_of_a_degree(run_cli):
    """A landing due east was "landing_bearing_deg": 89.99999999999999."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json")
    assert code == 0, err
    bearing = json.loads(out)["flight"]["landing_bearing_deg"]
    assert bearing == 90.0, bearing


def test_a_wind_heights_range_is_said_in_metres_in_a_millimetre_design(run_cli):
    """`--wind-height 200` in a mm design named its range "1000–1e+05 mm"."""
    code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5", "--wind-height", "200")
    assert code == 2, err
    assert "--wind-height: 200 mm is not the height a wind speed is measured at (1–100 m); did you mean " \
           '"200 ft"?' in err, err
