"""The flight's safety numbers against closed forms that windtunnel's code does not make: the rail-exit speed and
the max-q point (the dynamic pressure a flyer reads, and the state its margin is judged at).

Independent numbers:
- memo eq. 12b (drag-free, constant thrust T, mass m(t) = m1 − ṁ t, along a rail at θ from horizontal):
  V(t) = v_e ln(m1/m(t)) − g sin θ · t, and its integral s(t) = v_e (t − (m(t)/ṁ) ln(m1/m(t))) − ½ g sin θ · t²,
  v_e = T/ṁ (test_flight.py checks the same at burnout);
- the rail travel by hand from the design's numbers: the rail less the aft lug's height above the tail
  (OpenRocket's "effective launch-rod length", SimulationStatus);
- the US Standard Atmosphere 1976 troposphere written out (T = 288.15 − 0.0065 H, P = 101325 (T/288.15)^5.25588,
  ρ = P/(R T), a = sqrt(1.4 R T), R = 287.053 J/(kg·K)), and q = ½ ρ V².
Nothing here is taken from the code's own constants but g (9.80665 m/s², the standard gravity).
"""
from __future__ import annotations

import math

import pytest
from scipy.optimize import brentq

from windtunnel import analyze
from windtunnel.flight.max_mach import add_max_mach
from windtunnel.flight.trajectory import Launch, fly, rail_exit, structure_mass

from conftest import EXAMPLES
from test_flight import BURN, MOTOR_MASS, PROPELLANT, THRUST, make_rocket, no_drag

G = 9.80665            # m/s², standard gravity
LENGTH = 0.380         # m: nose 80 + body 300 mm; the fins end flush with the tail
LUG_AFT = 0.300        # m: the lug's aft end from the nose tip (position 250 mm + length 50 mm)


def _rocket():
    r = make_rocket(lug=[{"length": 50, "diameter": 5, "inner_diameter": 4, "position": 250, "material": "cardboard"}])
    assert r.length == pytest.approx(LENGTH, abs=1e-12)
    return r


def _eq_12b(m1: float, sin_theta: float):
    """(V(t), s(t)) of memo eq. 12b along the rail, drag-free (module docstring)."""
    mdot, ve = PROPELLANT / BURN, THRUST * BURN / PROPELLANT

    def speed(t):
        return ve * math.log(m1 / (m1 - mdot * t)) - G * sin_theta * t

    def travel(t):
        m = m1 - mdot * t
        return ve * (t - m / mdot * math.log(m1 / m)) - 0.5 * G * sin_theta * t * t
    return speed, travel


def _air(height: float) -> tuple[float, float]:
    """(ρ, speed of sound) of the USSA76 troposphere at ``height`` m above sea level (module docstring)."""
    h = 6356766.0 * height / (6356766.0 + height)     # geopotential altitude (USSA76 eq. 18)
    t = 288.15 - 0.0065 * h
    pressure = 101325.0 * (t / 288.15) ** 5.25588
    return pressure / (287.053 * t), math.sqrt(1.4 * 287.053 * t)


@pytest.mark.parametrize("rail_length, degrees", [(1.0, 0.0), (2.0, 0.0), (1.5, 15.0)])
def test_rail_exit_speed_is_memo_eq_12b_at_the_rail_travel(rail_length, degrees):
    """Drag-free: the rocket leaves where its aft lug leaves the rail, after rail_length − (LENGTH − LUG_AFT) of
    travel, at eq. 12b's speed there. analyze's rail exit (rail.rail_exit, its checks' 15 m/s guideline) and fly's
    agree with it to 1e-6; a rail travel read 10 % short (or long) is a 5 % error in the rail-exit speed."""
    r = _rocket()
    launch = Launch(rail_length=rail_length, angle=math.radians(degrees))
    travel = rail_length - (LENGTH - LUG_AFT)
    speed, along = _eq_12b(structure_mass(r) + MOTOR_MASS, math.cos(math.radians(degrees)))
    t_exit = brentq(lambda t: along(t) - travel, 1e-6, BURN)
    assert 10.0 < speed(t_exit) < 30.0                 # (a rail exit a flyer meets: near the 15 m/s guideline)
    for state in (rail_exit(r, launch, drag=no_drag(r)), fly(r, launch, drag=no_drag(r), eject="apogee").rail_exit):
        assert state.speed == pytest.approx(speed(t_exit), rel=1e-6)
        assert state.time == pytest.approx(t_exit, abs=1e-5)


def test_max_q_drag_free_is_half_rho_v_squared_at_burnout():
    """Drag-free and vertical, the speed peaks at burnout and q = ½ρV² with it (after it V falls at g while ρ
    changes by 1e-4 per metre): fly's max q is eq. 12b's burnout state in the USSA76 air there, its Mach V/a."""
    r = _rocket()
    flight = fly(r, Launch(rail_length=1.0), drag=no_drag(r), eject="apogee")
    speed, along = _eq_12b(structure_mass(r) + MOTOR_MASS, 1.0)
    v2, h2 = speed(BURN), along(BURN)
    rho, sound = _air(h2)
    q = flight.at_max_q
    assert q.time == pytest.approx(BURN, abs=1e-3)
    assert q.speed == pytest.approx(v2, rel=1e-5) and q.altitude == pytest.approx(h2, rel=1e-5)
    assert q.dynamic_pressure == pytest.approx(0.5 * rho * v2 * v2, rel=1e-4)
    assert flight.at_max_mach.mach == pytest.approx(v2 / sound, rel=1e-4)


def test_max_q_of_analyze_and_fly_is_half_rho_v_squared_of_its_own_state():
    """With drag (the Alpha example): the dynamic pressure analyze and fly report at max q is ½ρV² of the speed
    and height they report with it, in the USSA76 air, and its Mach is V/a there."""
    from windtunnel import load
    rocket = load(EXAMPLES / "alpha.toml")
    points = [add_max_mach(analyze(rocket), 1.0).extras["max_q"], fly(rocket, Launch(rail_length=1.0)).at_max_q]
    for p in [p if isinstance(p, dict) else p.to_dict() for p in points]:
        rho, sound = _air(p["altitude"])
        assert p["speed"] > 100.0
        assert p["dynamic_pressure"] == pytest.approx(0.5 * rho * p["speed"] ** 2, rel=1e-4)
        assert p["mach"] == pytest.approx(p["speed"] / sound, rel=1e-4)
