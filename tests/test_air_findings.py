"""The wind and launcher findings: the path's tilt from the vertical judged, the crosswind limit compared at one
height, a bare wind speed in an inch design, the wind profile's top."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES, ROOT
from test_deploy_delay import ALPHA_III_APOGEE

LEANING = '\n[launch]\nrail_angle = 30\nwind = "8.9 m/s"\n'


def _checks(run_cli, design, *args) -> dict:
    code, out, err = run_cli("analyze", design, "--json", *args)
    assert code == 0, err
    return {c["name"]: c for c in json.loads(out)["checks"]}


def test_a_staged_flight_off_a_leaning_rail_is_judged_by_its_tilt_from_the_vertical(run_cli, tmp_path):
    """The two-stage example off a legal 30° rail in 20 mph: the sustainer lit 59° from the vertical and burnt out
    64° from it, and analyze said GO (staging_2 only ever warned of the tilt, flight_path read the 34° turn alone).
    Past 45° from the vertical both fail, the tilt their value."""
    design = tmp_path / "ts30.toml"
    design.write_text((EXAMPLES / "two_stage.toml").read_text() + LEANING)
    found = _checks(run_cli, design)
    lit, path = found["staging_2"], found["flight_path"]
    assert lit["status"] == "fail" and lit["value"] > 45 and lit["limit"] == 45 and lit["unit"] == "deg", lit
    assert f"{lit['value']:.0f}° from the vertical: past 45° from the vertical it climbs more sideways" in \
        lit["message"], lit
    assert path["status"] == "fail" and path["value"] > 45 and path["limit"] == 45, path
    code, out, _ = run_cli("analyze", design)
    assert "ready: NO-GO" in out and "staging_2         FAIL" in out, out


def test_the_crosswind_at_the_rails_top_is_weighed_against_the_wind_limit_at_its_own_height(run_cli, tmp_path):
    """The envelope compared its crosswind at the rail's top with the 20 mph limit, a wind at 10 m: the two-stage
    .ork was NO-GO in 15 mph ("A crosswind of 7.0 m/s at rail exit (9.9 m/s at 10 m) puts it at α = 33°"), though
    20 mph at 10 m is only 6.3 m/s at its rail's top; the Alpha on a 36 in rail warned "Fly only in winds below
    8.8 m/s at the rail's top (12.6 m/s at 10 m)", a wind no legal day reaches. Both are now at 10 m."""
    ork = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"   # (in the checkout, not ../shared)
    code, out, err = run_cli("analyze", ork, "--wind", "15 mph", "--json")
    assert code == 0, err
    doc = json.loads(out)
    env, check = doc["envelope"], {c["name"]: c for c in doc["checks"]}["envelope"]
    ratio = env["wind_limit_at_rail_top"] / env["wind_limit"]
    assert env["unstable_crosswind"] < env["wind_limit"] < env["unstable_crosswind"] / ratio   # (the old no-go)
    # its own limit at 10 m is below the day's stated 15 mph: that fails (a stated wind past the rocket's own limit);
    # the 20 mph of the code alone, in still air, warns
    assert check["status"] == "fail" and check["value"] == pytest.approx(env["max_crosswind"] / ratio), check
    assert check["value"] < 15 * 0.44704 and check["fail_limit"] == pytest.approx(15 * 0.44704), check
    assert f"at 10 m ({env['max_crosswind']:.1f} m/s at the rail's top)" in check["message"], check
    code, out, err = run_cli("analyze", ork, "--json")
    still = {c["name"]: c for c in json.loads(out)["checks"]}["envelope"]
    assert still["status"] == "warn" and still["value"] == pytest.approx(check["value"]), still
    design = tmp_path / "w.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text() +
                      '\n[launch]\nwind = "12 mph"\nwind_from = "SW"\nturbulence = "15%"\nrail_length = "36 in"\n'
                      'rail_angle = 5\n')
    check = _checks(run_cli, design)["envelope"]
    assert check["status"] == "pass" and check["value"] > 12 and "Fly only" not in check["message"], check
    assert "wind limit 8.9 m/s at 10 m, 6.3 m/s at the rail's top)." in check["message"], check
    code, out, _ = run_cli("analyze", design)   # the summary's envelope line says the limit at both heights
    assert ("(leaving the rail at 18.5 m/s, Mach 0.05; off the 5° rail, leaning 5° into the wind; wind limit 8.9 m/s "
            "at 10 m, 6.3 m/s at the rail's top)") in out   # (the rail leans into the wind: the crosswind across it)


INCH = ALPHA_III_APOGEE + "[launch]\nrail_length = 36\n"   # the Estes Alpha III in inches and ounces


def test_a_bare_wind_in_an_inch_design_is_asked_for_its_unit(run_cli, tmp_path):
    """`wind = 8` in an inch/ounce design flew 8 m/s (18 mph) without a word ("wind 8 m/s from 270°"); its flyer
    most likely meant 8 mph. A bare wind other than 0 there is refused naming both readings, as a bare site
    altitude is, in the file and on the command line (--wind, --wind-limit), in fly and analyze alike."""
    windy = tmp_path / "inch.toml"
    windy.write_text(INCH + "wind = 8\n")
    for command in ("fly", "analyze"):
        code, out, err = run_cli(command, windy)
        assert code == 2 and err.strip().endswith(
            'launch.wind: a bare 8 reads as 8 m/s (17.9 mph), but the design measures in inches, where a wind is '
            'most likely in mph: give its unit ("8 mph" or "8 m/s")'), (command, err)
    calm = tmp_path / "calm.toml"
    calm.write_text(INCH)
    for args in (("--wind", "8"), ("--wind-limit", "5")):
        code, out, err = run_cli("analyze", calm, *args)
        assert code == 2 and f"{args[0]}: a bare {args[1]} reads as {args[1]} m/s" in err, err
    code, out, err = run_cli("fly", calm, "--wind", "8")
    assert code == 2 and "--wind: a bare 8 reads as 8 m/s" in err, err
    for args in (("--wind", "8 mph"), ("--wind", "0")):   # a unit, or a calm day (0 in any unit), flies
        code, out, err = run_cli("fly", calm, *args)
        assert code == 0, err
    code, out, err = run_cli("fly", calm, "--wind", "8 mph")
    assert "  wind 3.58 m/s from 270° at 10 m" in out, out
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "8")   # a mm design: m/s, as before
    assert code == 0, err


def test_a_swept_bare_wind_is_refused_before_the_rows_where_a_row_would_refuse_it(run_cli, tmp_path):
    """`sweep --vary 'launch.wind=0:10:6'` noted "bare, read in m/s", then refused its 10 row in the error column
    ("10 has no unit"), exit 0. The --vary is now refused once, as the design reader would refuse its bare 10."""
    code, out, err = run_cli("sweep", EXAMPLES / "alpha.toml", "--vary", "launch.wind=0:10:6")
    assert code == 2 and out == "" and "--vary launch.wind=0:10:6: 10 has no unit" in err and \
        '"0 mph:10 mph:6"' in err, (out, err)
    calm = tmp_path / "calm.toml"
    calm.write_text(INCH)
    code, out, err = run_cli("sweep", calm, "--vary", "launch.wind=0,4")
    assert code == 2 and "a bare 4 reads as 4 m/s" in err and '"0 mph,4 mph"' in err, err


def test_a_bare_wind_in_an_inch_design_is_asked_for_its_unit_by_the_studies_and_pivot_too(run_cli, tmp_path):
    """`dispersion --wind "8±2"` of an inch design flew 8 m/s about, and its --wind-limit 5 (as pivot's and sweep's)
    was 5 m/s, where analyze and fly refuse both bare numbers there: they are refused alike now."""
    calm = tmp_path / "calm.toml"
    calm.write_text(INCH)
    for args in (("dispersion", calm, "-n", "2", "--wind", "8±2"), ("dispersion", calm, "-n", "2", "--wind",
                 "8 mph±2", "--wind-limit", "5"), ("pivot", calm, "--wind-limit", "5"),
                 ("sweep", calm, "--vary", "fins[0].span=1 in,2 in", "--wind-limit", "5")):
        code, out, err = run_cli(*args)
        bare = args[-1].split("±")[0]
        assert code == 2 and f"a bare {bare} reads as {bare} m/s" in err and "the design measures in inches" in err, \
            (args, err)
    code, out, err = run_cli("dispersion", calm, "-n", "2", "--wind", "8 mph±2", "--wind-limit", "5 mph")
    assert code == 0, err
