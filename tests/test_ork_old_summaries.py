"""What the summaries of older OpenRocket versions measure, where ``fly`` differed from them (the brief's two
unexplained rows): neither is a modelling error here.

simplerocket-v1.2.ork, OpenRocket 1.1.3, its run marked "outdated" by OpenRocket itself (the design changed after it):
apogee 47.27 m, max velocity 27.47 m/s, max acceleration 134.8 m/s², ours +3.8 %, +6.0 %, +6.5 %. Not the motor: its
<digest> is the bundled A8's own curve. Today's OpenRocket (24.12) flying the same rocket on that curve
(a-simple-model-rocket.ork, rounded fin edges where this file's are square) stored 29.25 m/s and 143.6 m/s²; ours
29.12 and 143.6. The 1.1.3 summary fits a rocket some 3.5 g heavier at a C_D near 0.5 (ours 0.82 at Mach 0.08,
0.23 of it the square edges): OpenRocket 1.1.3's own mass and drag, or a design since changed.

epr1_rocket.ork, OpenRocket 15.03: max acceleration 197.27 m/s², ours 201.2 (+2.0 %): OpenRocket's is the largest
of its rows (FlightData.calculateMaxAcceleration), the Klima C6's 15 N peak a spike 0.06 s wide at 0.291 s, its
rows 10 ms or more apart off the rod; ours is 197.27 3 ms before the peak and 8 ms after. Ground hit 6.302 m/s,
ours 6.62 in a uniform 2 m/s wind (+5 %): OpenRocket 15.03's BasicLandingStepper stores as "Total velocity" the
airspeed |v + wind|, under a canopy drifting with the wind its sink rate; ours 6.31 (+0.1 %), the flight time
57.77 s for its 57.94 (OpenRocket 24.12 stores the ground speed: a-simple's 4.681 with 4.151 vertical)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.inputs.motor_digest import digests
from windtunnel.inputs.ork import container

DATA = Path(__file__).parent / "data" / "ork"
EPR1 = Path("/work/shared/reference/realmesh/epr1_rocket.ork")


def _stored(path, configid: str | None = None):
    """The <flightdata> of the first stored run (of ``configid``)."""
    for sim in container.parse(path).find("simulations"):
        if configid is None or sim.findtext("conditions/configid") == configid:
            return sim.find("flightdata"), sim.findtext("conditions/configid")


def test_the_outdated_one_one_three_summary_is_not_todays_openrocket_on_the_same_rocket():
    old_path = DATA / "simplerocket-v1.2.ork"
    old, configid = _stored(old_path)
    rocket = load(old_path)
    digest = container.parse(old_path).find(".//motor").findtext("digest")
    assert digest in digests(rocket.motor.motor)     # the very curve OpenRocket 1.1.3 flew
    today, _ = _stored(DATA / "a-simple-model-rocket.ork", configid)   # OpenRocket 24.12, the same A8 configuration
    flight = fly(rocket, Launch(rail_length=1.0))
    for key, ours in (("maxvelocity", flight.max_speed), ("maxacceleration", flight.max_acceleration)):
        assert ours == pytest.approx(float(today.get(key)), rel=0.01), key       # today's OpenRocket's (−0.4, 0 %)
        assert float(old.get(key)) < 0.95 * float(today.get(key)), key          # 1.1.3's: −6.1 % of both


@pytest.mark.skipif(not EPR1.exists(), reason="reference mesh folder not present")
def test_openrocket_1503s_max_acceleration_is_a_row_beside_the_thrust_peak():
    stored = float(_stored(EPR1)[0].get("maxacceleration"))
    flight = fly(load(EPR1), Launch(rail_length=1.0))
    t, a = flight.t, flight.acceleration
    peak = int(np.argmax(np.where(t < flight.burnout.time, a, 0.0)))
    assert flight.max_acceleration == pytest.approx(a[peak]) and a[peak] > stored * 1.01   # the spike's top
    below = np.flatnonzero(a < stored)     # ours at OpenRocket's value: the last sample below it before the peak, the
    before, after = below[below < peak][-1], below[below > peak][0]      # first after, interpolated to it
    rising = np.interp(stored, a[before:before + 2], t[before:before + 2])
    falling = np.interp(-stored, -a[after - 1:after + 1], t[after - 1:after + 1])
    assert t[peak] - rising < 0.01 and falling - t[peak] < 0.01, (rising, t[peak], falling)


@pytest.mark.skipif(not EPR1.exists(), reason="reference mesh folder not present")
def test_openrocket_1503s_ground_hit_is_the_airspeed_under_the_canopy():
    stored = _stored(EPR1)[0]
    flight = fly(load(EPR1), Launch(rail_length=1.0))
    assert flight.descent_rate == pytest.approx(float(stored.get("groundhitvelocity")), rel=0.01)   # +0.1 %
    assert flight.landing.time == pytest.approx(float(stored.get("flighttime")), rel=0.01)          # −0.3 %
