"""margin_in_wind takes the CG where the flight reaches its largest α (the rail exit's moved on by the burn since),
not the rail exit's whenever it is."""
import dataclasses

import pytest

from windtunnel import load
from windtunnel.analysis import analyze
from windtunnel.checks.wind import cg_moved, margin_at, wind_flight_check
from windtunnel.flight.max_mach import cg_at
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.wind import Wind

from conftest import EXAMPLES


def test_the_cg_moved_on_to_burnout_is_the_burnout_cg():
    rocket = load(EXAMPLES / "alpha.toml")
    a = analyze(rocket)
    after = rocket.motor.motor.burn_time + 1.0
    assert cg_moved(rocket, a.launch.cg, 0.0, after) == pytest.approx(a.burnout.cg, abs=1e-9)
    assert cg_moved(rocket, 0.123, 0.2, 0.2) == 0.123 and cg_moved(rocket, 0.123, 0.2, None) == 0.123


def test_the_margin_in_wind_is_at_the_cg_of_the_moment_of_its_largest_alpha():
    rocket = load(EXAMPLES / "alpha.toml")
    a = analyze(rocket)
    flight = fly(rocket, Launch(wind=Wind(speed=5.0)), method="rigid")
    dyn = flight.dynamics
    assert dyn.alpha_max_time == flight.rail_exit.time   # in a steady wind: at rail exit, its CG
    at_exit = wind_flight_check(a, flight, flight.rail_exit)
    assert at_exit.number == margin_at(a, dyn.alpha_max, flight.rail_exit.cg, dyn.alpha_max_mach)[1]
    later = flight.rail_exit.time + 0.5   # as if a gust gave it its largest α half a second on, still burning
    gusted = dataclasses.replace(flight, dynamics=dataclasses.replace(dyn, alpha_max_time=later))
    moved = flight.rail_exit.cg + float(cg_at(rocket, [later])[0] - cg_at(rocket, [flight.rail_exit.time])[0])
    assert moved < flight.rail_exit.cg - 1e-3   # the propellant burnt aft of the CG: it moved forward
    checked = wind_flight_check(a, gusted, flight.rail_exit)
    assert checked.number == pytest.approx(margin_at(a, dyn.alpha_max, moved, dyn.alpha_max_mach)[1], abs=1e-12)
    assert checked.number > at_exit.number
