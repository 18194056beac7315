"""Findings of a tester's flights off a tilted launcher in still air (tester air, second round).

analyze and report judged the recovery of a tilted launch by the memo's vertical flight: the Alpha-like with a 60 g
parachute off a 30° rail read GO, deploying at 6.8 m/s 254 m up, where fly's tilted flight peaks at 167 m and
deploys at 33 m/s; any wind at all flew the tilt (a cliff between --wind 0 and --wind 0.5). In still air fly said
its gravity turn was a turn "into the wind".
"""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def _heavy() -> str:
    """The Alpha-like with a 60 g parachute (95.5 g at lift-off): deploys fast off a tilted rail."""
    text = ALPHA.read_text()
    assert text.count("mass = 8\n") == 1
    return text.replace("mass = 8\n", "mass = 60\n")


def _json(run_cli, *args) -> dict:
    code, out, err = run_cli(*map(str, args), "--json")
    assert code == 0, err
    return json.loads(out)


def _checks(doc) -> dict:
    return {c["name"]: c for c in doc["checks"]}


def test_analyze_flies_the_launchers_tilt_in_still_air_as_fly_does(run_cli, write_design):
    heavy = write_design(_heavy(), "heavy.toml")
    flown = _json(run_cli, "fly", heavy, "--angle", "30")["flight"]
    doc = _json(run_cli, "analyze", heavy, "--angle", "30")
    checks, facts = _checks(doc), doc["flight_facts"]
    # the tilted flight's numbers (fly's rigid flight), not the vertical flight's 6.8 m/s at 254 m
    assert checks["deployment_speed"]["status"] == "warn"
    assert checks["deployment_speed"]["value"] == pytest.approx(flown["deployment_speed"], rel=1e-6)
    assert facts["apogee_altitude"] == pytest.approx(flown["apogee"]["altitude"], rel=1e-6)
    assert checks["deployment_speed"]["value"] > 30 and facts["apogee_altitude"] < 200
    assert checks["opening_height"]["value"] < 200 and checks["ejection_delay"]["value"] > 0
    assert facts["method"] == "rigid" and facts["rail_angle_deg"] == pytest.approx(30.0)
    assert checks["flight_path"]["status"] == "pass"
    assert "drooped 13° under gravity from its rail (43° from the vertical)" in checks["flight_path"]["message"]
    assert checks["launch_site"]["status"] == "warn" and "In still air it lands 255 m from the pad" in \
        checks["launch_site"]["message"]
    # a stated calm day is the same day, and so is the design's own [launch] rail_angle
    assert _checks(_json(run_cli, "analyze", heavy, "--angle", "30", "--wind", "0")) == checks
    own = write_design(_heavy() + "\n[launch]\nrail_angle = 30\n", "heavy30.toml")
    assert _checks(_json(run_cli, "analyze", own))["deployment_speed"] == checks["deployment_speed"]


def test_the_reports_flight_line_names_the_launchers_tilt():
    import windtunnel
    from windtunnel.present.report_summary import _flight_facts
    line = next(s for s in _flight_facts(windtunnel.assess(str(ALPHA), windtunnel.Launch(angle_deg=30)))
                if s.startswith("Flight with drag"))
    assert line.startswith("Flight with drag (rigid; no wind, launcher at 30°, sea level, 15 °C): apogee 292 m")
    assert "deploys at 21.5 m/s" in line


def test_a_plumb_still_air_analysis_is_the_memo_flight_as_before(run_cli):
    doc = _json(run_cli, "analyze", ALPHA)
    checks = _checks(doc)
    assert doc["flight_facts"]["method"] == "memo" and doc["flight_facts"]["rail_angle_deg"] == 0
    assert "flight_path" not in checks and checks["launch_site"]["status"] == "info"
    assert checks["deployment_speed"]["value"] == pytest.approx(4.9, abs=0.05)


def test_a_sweeps_tilted_variant_is_checked_as_analyze_checks_it(run_cli, write_design):
    code, out, err = run_cli("sweep", str(ALPHA), "--vary", "launch.rail_angle=0,30", "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    for row, angle in zip(rows, ("0", "30")):
        checks = _json(run_cli, "analyze", ALPHA, "--angle", angle)["checks"]
        assert row["warned_checks"].split() == [c["name"] for c in checks if c["status"] == "warn"]
        assert row["failed_checks"].split() == [c["name"] for c in checks if c["status"] == "fail"]
    assert rows[1]["warned_checks"] == "launch_site" and rows[0]["warned_checks"] == ""


def test_in_still_air_the_path_droops_under_gravity_and_fly_and_analyze_judge_it_alike(run_cli):
    code, out, err = run_cli("fly", str(ALPHA), "--angle", "45")
    assert code == 0, err
    said = next(line for line in out.splitlines() if "By burnout" in line)
    assert "drooped 8° under gravity from its rail (53° from the vertical)" in said and "wind" not in said
    checks = _checks(_json(run_cli, "analyze", ALPHA, "--angle", "45"))
    assert checks["flight_path"]["status"] == "fail" and checks["flight_path"]["message"] in said


def _error(run_cli, *args) -> str:
    code, out, err = run_cli(*map(str, args))
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, (code, err)
    return err.strip()


def test_a_rail_no_unit_makes_a_rail_of_offers_every_reading_that_does_the_designs_own_first(run_cli, write_design,
                                                                                              tmp_path):
    assert _error(run_cli, "fly", ALPHA, "--rail", "10").endswith(
        'is not a launch rail or rod (300–10000 mm); did you mean "10 m" or "10 ft"?')
    from test_airday_findings import _inch_design
    assert _error(run_cli, "fly", _inch_design(tmp_path), "--rail", "3").endswith(
        'is not a launch rail or rod (11.9–393 in); did you mean "3 ft" or "3 m"?')
    from windtunnel.limits import RANGES, rail_refused
    assert RANGES["rail_length"].low > 3 * 0.0254
    assert rail_refused(3, "in", "in").endswith('did you mean "3 ft" or "3 m"?')
    assert rail_refused(3, "in", "mm").endswith('did you mean "3 m" or "3 ft"?')
    assert rail_refused(36, "mm", "mm").endswith('did you mean "36 in" or "36 cm"?')
    # a design's own [launch] rail_length is read the same way
    line = _error(run_cli, "analyze", write_design(ALPHA.read_text() + "\n[launch]\nrail_length = 10\n", "r.toml"))
    assert line.endswith('did you mean "10 m" or "10 ft"?')


def test_a_wind_height_or_profile_of_no_wind_is_refused_as_a_direction_is(run_cli):
    for option, value in (("--wind-height", "2 m"), ("--wind-profile", "log"), ("--wind-from", "90")):
        for command in ("fly", "analyze"):
            assert _error(run_cli, command, ALPHA, option, value) == f"windtunnel: error: {option}: of no wind: " \
                "give its speed too (--wind, or wind in the design's [launch])"
    code, out, err = run_cli("fly", str(ALPHA), "--wind", "3 m/s", "--wind-height", "2 m", "--wind-profile", "log")
    assert code == 0, err


def test_fly_help_gives_the_designs_launch_table_as_the_default():
    from click.testing import CliRunner
    from windtunnel.cli import cli
    for command in ("fly", "analyze"):
        said = " ".join(CliRunner().invoke(cli, [command, "--help"], terminal_width=400).output.split())
        assert "[default: the design's [launch] rail_length, else 1 m]" in said
        assert "[default: 1 m]" not in said
    said = " ".join(CliRunner().invoke(cli, ["fly", "--help"], terminal_width=400).output.split())
    assert "[default: the design's [launch] wind_profile, else power]" in said


def test_a_calm_days_wind_from_still_names_where_the_rail_leans(run_cli):
    """`fly --wind 0 --wind-from NW --angle 10` leaned the rail towards 90° (still air's default) and landed 98 m
    east, the NW dropped without a word; with no --wind the same --wind-from is refused. The bearing named now leans
    it, as a wind from there would; an explicit rail_bearing still governs, and no bearing at all leans it at 90°."""
    from windtunnel.flight.rail import Launch
    assert Launch.from_conditions({"wind": 0.0, "wind_from": 315.0, "rail_angle": 10.0}).rail_bearing == 315.0
    assert Launch.from_conditions({"wind": 0.0, "wind_from": 315.0, "rail_bearing": 135.0}).rail_bearing == 135.0
    assert Launch.from_conditions({"wind": 0.0, "rail_angle": 10.0}).rail_bearing == 90.0
    assert Launch.from_conditions({"wind": 4.0, "wind_from": 300.0, "rail_angle": 10.0}).rail_bearing == 300.0
    code, out, err = run_cli("fly", ALPHA, "--wind", "0", "--wind-from", "NW", "--angle", "10", "--method", "point")
    assert code == 0, err
    assert "still air; rail leaning towards 315°" in out and "away towards 315°" in out


@pytest.mark.parametrize("given", ["0.17", "0.5"])
def test_a_bare_tilt_below_one_degree_is_said_to_read_as_radians(run_cli, write_design, given):
    """[launch] rail_angle = 0.17 (and --angle 0.17) flew at 0.17° without a word, though 0.17 rad is 9.7°: no
    launcher is set to a fraction of a degree. A bare tilt between 0 and 1 is still flown in degrees, with a warning
    giving the degrees it would be in radians; a tilt with its unit, 0 and real small tilts (1°, 2.5°) say nothing."""
    import math
    text = ALPHA.read_text()
    assert "[launch]" not in text
    design = write_design(text + f"\n[launch]\nwind = \"4 m/s\"\nrail_angle = {given}\n", "tilt.toml")
    code, out, err = run_cli("analyze", design, "--json")
    assert code in (0, 1), err
    degrees = f"{given} rad = {math.degrees(float(given)):.1f}°"
    assert f"launch.rail_angle = {given} is flown as {given}°" in err and degrees in err, err
    code, out, err = run_cli("fly", ALPHA, "--angle", given, "--json")
    assert code == 0 and f"--angle {given} is flown as {given}°" in err and degrees in err, err
    for quiet in ("1", "2.5", f"{given} deg", "0"):
        code, out, err = run_cli("fly", ALPHA, "--angle", quiet, "--json")
        assert code == 0 and "radians" not in err, (quiet, err)
    plumb = write_design(text + "\n[launch]\nwind = \"4 m/s\"\nrail_angle = 2.5\n", "plumb.toml")
    code, out, err = run_cli("analyze", plumb, "--json")
    assert "radians" not in err, err
