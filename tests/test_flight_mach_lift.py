"""The rigid flight's lift slope and CP at each step's Mach are the static analysis's (Barrowman's at that Mach,
aero/supersonic.py: the transonic blend, 4/β with the tip Mach cone, the fin CP moving aft), and its lock-step
twin ``FreeRows`` is each body's ``free`` to the bit there too."""
import math

import numpy as np
import pytest

from windtunnel import load
from windtunnel.aero.barrowman import barrowman
from windtunnel.flight.body import FreeRows, RigidBody
from windtunnel.flight.vehicle import vehicle_of
from windtunnel.flight.wind import CALM

from conftest import EXAMPLES

ALPHA = 1e-4   # rad: the slope and CP at α → 0 (the α model's crossflow terms, ~α², negligible)


def _coasting(body: RigidBody, mach: float, alpha: float = ALPHA) -> list:
    """A coasting state at sea level flying at ``mach`` with its axis ``alpha`` off its velocity, no rotation."""
    speed = mach * body.air(0.0)[1]
    return [0.0, 0.0, 0.0, 0.0, 0.0, speed, math.sin(alpha), 0.0, math.cos(alpha), 0.0, 0.0, 0.0]


def flight_slope_and_cp(body: RigidBody, mach: float) -> tuple[float, float]:
    """CNα and CP as ``free`` flies them: from its normal force and its pitching moment about the CG."""
    t = body.v.burn_time + 1.0
    s = _coasting(body, mach)
    k = body.free(t, s)
    m, cg, inertia = body.mass_properties(t)
    rho = body.air(0.0)[0]
    qa = 0.5 * rho * s[5] ** 2 * body.v.area
    force = np.array(k[3:6]) * m + np.array([0.0, 0.0, 9.80665 * m])
    u = np.array(s[6:9])
    normal = np.linalg.norm(force - (force @ u) * u)
    cn = normal / qa
    return cn / ALPHA, cg - k[10] * inertia / (qa * cn)


@pytest.mark.parametrize("mach", [0.3, 0.7, 0.95, 1.2, 1.6, 2.0, 2.8])
def test_the_flight_lifts_and_turns_as_barrowman_at_its_mach(mach):
    rocket = load(EXAMPLES / "supersonic.toml")
    body = RigidBody(rocket, vehicle_of(rocket), CALM)
    slope, cp = flight_slope_and_cp(body, mach)
    static = barrowman(rocket, mach)
    assert slope == pytest.approx(static.cn_alpha, rel=2e-3)
    assert cp == pytest.approx(static.cp, abs=5e-4)   # m


def test_past_mach_0_9_the_fins_lift_is_no_longer_held():
    """It rises through the transonic blend to Mach 1.5 and falls as 4/β past it (it was held at Mach 0.9's)."""
    rocket = load(EXAMPLES / "supersonic.toml")
    body = RigidBody(rocket, vehicle_of(rocket), CALM)
    at_09, at_15, at_3 = (flight_slope_and_cp(body, m)[0] for m in (0.9, 1.5, 3.0))
    assert at_15 > 1.4 * at_09 and at_3 < 0.8 * at_09


def test_fast_free_rows_are_each_bodys_free_to_the_bit():
    rockets = [load(EXAMPLES / name) for name in ("supersonic.toml", "alpha.toml", "supersonic.toml",
                                                  "four_fin_cone.toml", "supersonic.toml")]
    bodies = [RigidBody(r, vehicle_of(r), CALM) for r in rockets]
    rows = FreeRows(bodies)
    for machs in ((0.3, 0.2, 0.45, 0.1, 0.4), (0.55, 0.3, 0.95, 0.6, 1.55), (2.2, 0.7, 3.1, 1.0, 0.9)):
        t = np.array([b.v.burn_time * 0.5 for b in bodies])
        s = np.array([_coasting(b, m, 0.05) for b, m in zip(bodies, machs)]).T
        s[9] = 0.3   # a pitch rate: the damping
        columns = rows(t, s).T.tolist()
        for n, body in enumerate(bodies):
            assert columns[n] == body.free(float(t[n]), s[:, n].tolist())
