"""The rigid flight's plain-float thrust and mass (flight/motor_curve.py) are the vehicle's own to the bit: ``interp``
is ``np.interp`` on every knot of real motor curves, between them and outside them, and ``thrust_and_mass`` is
``(Vehicle.thrust, Vehicle.mass)`` through the burn, with a motor file's mass table and without."""
import math
import random

import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight.motor_curve import interp, thrust_and_mass
from windtunnel.flight.vehicle import vehicle_of

from conftest import EXAMPLES

TABULATED = ("four_fin_cone", "freeform", "two_stage")     # RockSim files with a mass table
BY_IMPULSE = ("alpha", "big_vonkarman", "supersonic")     # mass burned in proportion to impulse


def _times(xs, seed=7):
    """Every knot, a hair either side of it, the midpoints, random points through the curve and past its ends."""
    rng = random.Random(seed)
    out = list(xs) + [math.nextafter(x, math.inf) for x in xs] + [math.nextafter(x, -math.inf) for x in xs]
    out += [0.5 * (a + b) for a, b in zip(xs, xs[1:])] + [a + (b - a) / 3 for a, b in zip(xs, xs[1:])]
    out += [rng.uniform(xs[0] - 0.5, xs[-1] + 0.5) for _ in range(300)] + [-1.0, xs[-1] + 10.0]
    return out


def _same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize("name", TABULATED + BY_IMPULSE)
def test_interp_is_numpys_on_real_motor_curves(name):
    v = vehicle_of(load(EXAMPLES / f"{name}.toml"))
    curves = [v.thrusts, v.cumulative] + ([v.mass_table] if v.mass_table is not None else [])
    for ys in curves:
        for t in _times(v.times):
            assert _same(interp(t, v.times, ys), float(np.interp(t, v.times, ys))), t


def test_interp_is_numpys_on_repeated_knots_a_late_start_and_nan():
    xs, ys = [0.1, 0.2, 0.2, 0.5, 0.9, 0.9], [3.0, 5.0, 7.5, 1.25, 0.0, 2.0]
    for t in _times(xs) + [float("nan")]:
        assert _same(interp(t, xs, ys), float(np.interp(t, xs, ys))), t


@pytest.mark.parametrize("name", TABULATED + BY_IMPULSE)
def test_thrust_and_mass_are_the_vehicles(name):
    v = vehicle_of(load(EXAMPLES / f"{name}.toml"))
    at = thrust_and_mass(v)
    for t in _times(v.times):
        assert at(t) == (v.thrust(t), v.mass(t)), t
