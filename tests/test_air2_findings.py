"""The air, second round: the stated gust judged for a staged design and along a leaning rail; a gust past the
turbulence range, the report's one draw of the gusts, and a dispersion wind truncated at 0 said."""
import json
import math

import numpy as np
import pytest

from conftest import EXAMPLES
from windtunnel.flight.wind import Wind


def _check(doc: dict, name: str) -> dict:
    return next(c for c in doc["checks"] if c["name"] == name)


def test_a_staged_design_in_turbulence_is_judged_at_the_stated_gust_too(run_cli):
    """two_stage.toml in 6 m/s at 45 %: its seeded flight (seed 1) reaches α 24.0° at most, 1.17 cal, and it read GO,
    while launch_wind's gust, 4.2 + 2·0.45·6 = 9.6 m/s at the rail's top against its 15.4 m/s rail exit, is
    α 31.9°: past the envelope's own α limit (26.8°), below 1 cal. A single stage fails there (_at_gust)."""
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--wind", "6 m/s", "--turbulence", "45%",
                             "--json")
    doc = json.loads(out)
    check = _check(doc, "margin_in_wind")
    gust = check["gust"]
    assert gust["stated"] == pytest.approx(6 * (1 + 2 * 0.45))   # launch_wind's figure
    assert gust["mean"] == pytest.approx(Wind(speed=6.0, turbulence=0.45).mean_speed(gust["height"]))
    assert gust["speed"] == pytest.approx(gust["mean"] + 5.4) and 0.5 < gust["height"] <= 1.0
    assert gust["rail_speed"] == pytest.approx(doc["envelope"]["rail_speed"])
    assert math.degrees(math.atan2(gust["speed"], gust["rail_speed"])) == pytest.approx(gust["alpha_deg"])
    assert gust["alpha_deg"] > doc["envelope"]["alpha_limit_deg"] and gust["margin_cal"] < 1.0
    assert gust["flight"]["seed"] == 1 and gust["flight"]["margin_cal"] > 1.0   # the seeded flight held
    assert check["status"] == "fail" and doc["ready"] == "no-go", check
    assert check["value"] == pytest.approx(gust["margin_cal"])
    assert "gust seed 1, one possible flight" in check["message"]
    # fly's staged flight says it as analyze does
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "6 m/s", "--turbulence", "45%")
    assert "margin in the wind: " in out and "FAIL" in next(line for line in out.splitlines()
                                                           if "margin in the wind" in line)
    assert "At the stated gust, not one sample" in out



def _met(w: float, v: float, lean: float) -> float:
    """deg between a rail along r (its ``lean`` = r·e along the wind) left at v and the air met, v r − w e."""
    return math.degrees(math.acos((v - w * lean) / math.sqrt(v * v + w * w - 2 * v * w * lean)))


def test_the_stated_gust_off_a_leaning_rail_meets_it_at_the_rail_s_own_angle():
    """Off a plumb rail a gust W meets a rocket leaving at V as a crosswind, atan(W/V); leaning 20° downwind the
    air comes more across its axis, leaning into the wind less (the seeded flights: 20.4° and 16.5°)."""
    from windtunnel.gust import gust_at
    wind, lean = Wind(speed=7.1, turbulence=0.3), math.sin(math.radians(20))
    plumb = gust_at(wind, 0.874, 19.8)
    assert math.degrees(plumb.alpha) == pytest.approx(math.degrees(math.atan2(plumb.speed, 19.8)))
    for sign in (1, -1):
        found = gust_at(wind, 0.874, 19.8, sign * lean)
        assert found.speed == plumb.speed
        assert math.degrees(found.alpha) == pytest.approx(_met(found.speed, 19.8, sign * lean))
    assert gust_at(wind, 0.874, 19.8, lean).alpha > plumb.alpha > gust_at(wind, 0.874, 19.8, -lean).alpha


def test_a_rail_leaning_downwind_is_judged_at_the_larger_angle_its_gust_meets(run_cli, tmp_path):
    """alpha.toml off a 20° rail leaning downwind (bearing 90 in a wind from 270), 7.1 m/s at 30 %: the stated gust,
    9.3 m/s at the rail's top, was met at 25.1° (1.01 cal, GO) as off a plumb rail; along the leaning rail it meets
    the air at 27.6°, past the 25.5° α limit: 0.94 cal, NO-GO."""
    design = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8").replace(
        "[recovery]", '[launch]\nrail_angle = 20\nrail_bearing = 90\nwind = "7.1 m/s"\nturbulence = "30%"\n\n'
                      "[recovery]")
    path = tmp_path / "leaning.toml"
    path.write_text(design, encoding="utf-8")
    code, out, err = run_cli("analyze", path, "--json")
    doc = json.loads(out)
    check = _check(doc, "margin_in_wind")
    gust = check["gust"]
    assert gust["alpha_deg"] == pytest.approx(_met(gust["speed"], gust["rail_speed"], math.sin(math.radians(20))),
                                              abs=0.05)
    assert gust["alpha_deg"] > doc["envelope"]["alpha_limit_deg"] > math.degrees(math.atan2(gust["speed"],
                                                                                            gust["rail_speed"]))
    assert gust["margin_cal"] < 1.0 and check["status"] == "fail" and doc["ready"] == "no-go", check


def test_a_turbulence_past_the_range_says_to_judge_its_gust_as_the_wind(run_cli):
    """A forecast's "10 gusting 25 mph" is 75 % (25 = 10 (1 + 2I)): refused as past 50 %, with no word of the gust
    nothing at 50 % reaches (10 mph's 20). The refusal names it, 4.47 m/s · 2.5 = 11.2 m/s, to give as the wind."""
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "10 mph", "--turbulence", "75%")
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert "75 % is outside 0–50 %" in err and "give the gust itself as the wind (11.2 m/s here)" in err, err


def test_the_report_s_flight_line_says_it_is_one_draw_of_the_gusts():
    """report --wind "5 m/s" --turbulence 20 % read "Flight with drag (rigid; in 5 m/s of wind, …): apogee 365 m", the
    apogee and landing of seed 1's gusts, said nowhere on that line."""
    import windtunnel
    from windtunnel.present.report_summary import _flight_facts
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    checked = windtunnel.assess(rocket, launch=windtunnel.Launch(wind=Wind(speed=5.0, turbulence=0.2, seed=3)))
    facts = checked.extras["flight_facts"]
    assert facts["turbulence"] == pytest.approx(0.2) and facts["gust_seed"] == 3
    line = next(text for text in _flight_facts(checked) if text.startswith("Flight with drag"))
    assert "in 5 m/s of wind with 20 % turbulence, one possible flight (gust seed 3)" in line, line


def test_a_dispersion_wind_reaching_below_0_says_the_winds_it_flew():
    """--wind "2±5" printed "wind 2 ± 5 m/s" as a normal; its draws below 0 are drawn again, so the winds flown average
    4.8 m/s (its median landing 659 m where 2 m/s lands about 330 m). The summary now says so, from the same law the
    draws follow; a spread that barely reaches 0 ("4±2") reads as before."""
    from windtunnel.studies.dispersion import Uncertainties, draw
    from windtunnel.studies.dispersion_summary import _normal
    from windtunnel.studies.uncertain import Normal
    wide = Normal(2.0, 5.0)
    flown = np.mean([draw(Uncertainties(wind=wide), 1, i)["wind_speed"] for i in range(4000)])
    said = _normal(wide, "wind")
    assert said.startswith("2 ± 5 m/s (truncated at 0: the 34 % below drawn again"), said
    assert f"average {flown:.2g} m/s" in said, (said, flown)
    assert _normal(Normal(4.0, 2.0), "wind") == "4 ± 2 m/s"


def test_a_tilt_given_in_radians_is_shown_to_the_digits_it_has(run_cli):
    """--angle "0.17 rad" printed "rail 1.00 m at 9.74028° from vertical": six digits of a conversion."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--angle", "0.17 rad")
    assert code == 0 and "rail 1.00 m at 9.74° from vertical" in out, out


def test_a_range_converted_to_the_unit_typed_is_shown_to_3_digits_rounded_inward(run_cli):
    """--wind-height "1000 ft" printed its range 1–100 m as "(3.2808–328.08 ft)": five digits of a conversion."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5", "--wind-height", "1000 ft")
    assert code == 2 and err.strip().endswith("is not the height a wind speed is measured at (3.29–328 ft)"), err
    from windtunnel import units
    from windtunnel.limits import RANGES
    low, high = (units.to(b, "ft") for b in RANGES["wind_height"].bounds)
    assert low <= 3.29 and 328 <= high   # each end inside the range: no value shown inside it is refused
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5", "--wind-height", "3.29 ft")
    assert code == 0, err
