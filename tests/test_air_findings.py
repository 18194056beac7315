"""The wind and launcher findings: the path's tilt from the vertical judged, the crosswind limit compared at one
height, a bare wind speed in an inch design, the wind profile's top."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES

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
    ork = "/work/shared/reference/openrocket/two-stage-high-power-rocket.ork"
    code, out, err = run_cli("analyze", ork, "--wind", "15 mph", "--json")
    assert code == 0, err
    doc = json.loads(out)
    env, check = doc["envelope"], {c["name"]: c for c in doc["checks"]}["envelope"]
    ratio = env["wind_limit_at_rail_top"] / env["wind_limit"]
    assert env["unstable_crosswind"] < env["wind_limit"] < env["unstable_crosswind"] / ratio   # (the old no-go)
    assert check["status"] == "warn" and check["value"] == pytest.approx(env["max_crosswind"] / ratio), check
    assert f"at 10 m ({env['max_crosswind']:.1f} m/s at the rail's top)" in check["message"], check
    design = tmp_path / "w.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text() +
                      '\n[launch]\nwind = "12 mph"\nwind_from = "SW"\nturbulence = "15%"\nrail_length = "36 in"\n'
                      'rail_angle = 5\n')
    check = _checks(run_cli, design)["envelope"]
    assert check["status"] == "pass" and check["value"] > 12 and "Fly only" not in check["message"], check
    assert "wind limit 8.9 m/s at 10 m, 6.3 m/s at the rail's top)." in check["message"], check
    code, out, _ = run_cli("analyze", design)   # the summary's envelope line says the limit at both heights
    assert "(leaving the rail at 18.5 m/s, Mach 0.05; wind limit 8.9 m/s at 10 m, 6.3 m/s at the rail's top)" in out
