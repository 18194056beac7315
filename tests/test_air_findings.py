"""The wind and launcher findings: the path's tilt from the vertical judged, the crosswind limit compared at one
height, a bare wind speed in an inch design, the wind profile's top."""
from __future__ import annotations

import json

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
