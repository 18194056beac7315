"""Where the rail lets the rocket go: the travel to its aft guide's clearing the top."""
from __future__ import annotations

import pytest
from conftest import EXAMPLES


def test_swept_fins_reaching_behind_the_tail_stand_the_rocket_on_their_tips(tmp_path):
    """The rocket stands on the pad on its lowest point: fin tips swept 40 mm behind the tail ride the rail 40 mm
    less (OpenRocket's SimulationStatus takes the effective rod length to the configuration's bounds); the rail
    exit was the same 19.81 m/s with the tips flush and 40 mm behind."""
    import windtunnel
    from windtunnel.flight.vehicle import rail_travel
    text = (EXAMPLES / "alpha.toml").read_text()
    (tmp_path / "swept.toml").write_text(text.replace("sweep = 20 ", "sweep = 60 "))
    flush, swept = windtunnel.load(EXAMPLES / "alpha.toml"), windtunnel.load(tmp_path / "swept.toml")
    assert flush.lowest_point == flush.length
    assert swept.lowest_point == pytest.approx(swept.length + 0.040, abs=1e-12)
    assert rail_travel(flush, 1.0) - rail_travel(swept, 1.0) == pytest.approx(0.040, abs=1e-12)
    speeds = [windtunnel.assess(r).extras["rail_exit"]["speed"] for r in (flush, swept)]
    assert speeds[1] < speeds[0]
