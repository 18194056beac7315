"""The air, second round: a staged design in turbulence judged at the stated gust, as a single stage is."""
import json
import math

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

