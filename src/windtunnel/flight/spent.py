"""How a spent stage comes down, decided once for every view of it (analyze's check, fly's lines, the report).

A stage that drops off is flown by itself from its separation state (``staging.fly_staged``):

- ``tumbles``: no recovery device and no corrective moment of its own at separation (its CP ahead of its
  CG). It climbs nose first to its apogee, then comes down as a point mass on its tumbling C_D·A
  (``tumble.py``, OpenRocket technical documentation §3.5), settling at √(2mg / ρ C_D·A). From apogee, as
  OpenRocket 13.05 tumbles it: the climb flown nose first is the highest it can go (a tumbling one turns
  over sooner and peaks lower), so the drift in a wind is the longest; the landing speed is the tumbling
  terminal speed either way once it has fallen a few seconds. Nose first in any wind, with its axis held
  along its airspeed (``nose_first.py``): left to its own moments it would pitch away from its airspeed at the
  first breath of wind and climb nose first in still air, a jump of a quarter of its apogee between the two.
- ``nose_first``: no device, stable on its own: it falls on its nose-first drag, a rocket with no recovery.
- ``recovery``: under its own device, opened at its recovery's event, else its motor's charge.
- ``unopened``: a device that never opens before it lands.

One with a device and no corrective moment of its own climbs nose first too, as ``tumbles`` does, until its
device opens: the bound its words give (``present/spent_stage.climb``).
"""
from __future__ import annotations

from dataclasses import dataclass

from .. import kept
from .ejection import first_event, plugged_charge
from .tumble import tumble_cds

TUMBLES, NOSE_FIRST, RECOVERY, UNOPENED = "tumbles", "nose_first", "recovery", "unopened"
# What the tumbling landing speed rests on, said with it: the techdoc's fit predicts its five drop tests within
# 3-14 % (Table 3.3 as printed: 5-10 % low for the four with fins, 19 % high for the bare tube)
TUMBLE_BASIS = "tumbling drag of OpenRocket's techdoc §3.5, within about 15 % of its drop tests"


@dataclass(frozen=True)
class SpentDescent:
    kind: str                         # TUMBLES | NOSE_FIRST | RECOVERY | UNOPENED
    stable: bool                      # a corrective moment of its own at separation
    landing_speed: float              # m/s: its sink rate tumbling or under its device; else the impact speed
    tumble_cds: float | None = None   # m², its C_D·A tumbling (``tumbles`` only)

    @property
    def climb(self) -> str:
        """How it was flown up to its apogee (or its device): "rigid" on its own moments, or "nose_first" with its
        axis held along its airspeed (no corrective moment of its own: ``nose_first.py``), an upper bound."""
        return "rigid" if self.stable else "nose_first"

    def to_dict(self) -> dict:
        return {"descent": self.kind, "climb": self.climb, "tumble_cd_area": self.tumble_cds}


def fly_spent_steps(part, launch, drag, start, landing_only: bool = False):
    """(its Flight, its SpentDescent), as steps (``rigid.drive``): ``part`` flown by itself (rigid) from ``start`` =
    (t, 12-state) at separation on its own motor's clock, with the drag model ``drag``. ``landing_only``: a Flight
    only its events and landing figures are read of (``fly_steps``' ``recovery_only``: analyze's checks in a
    sweep's row)."""
    from .nose_first import NoseFirstBody
    from .rigid import RigidBody
    from .trajectory import fly_steps
    from .vehicle import vehicle_of
    v = vehicle_of(part, launch.atmosphere, drag)
    t, s = start
    body = RigidBody(part, v, launch.wind)
    stable = body.stability("start", t, body.airspeed(t, s), s[2]).corrective > 0
    flown = body if stable else NoseFirstBody.holding(body)   # (the body that flies it: built once)
    if part.recovery is None and not stable:
        cds = kept.on(part, "tumbling C_D·A", lambda: tumble_cds(part))   # (a sweep chunk's variants share the part)
        flight = yield from fly_steps(part, launch, vehicle=v, eject="apogee", method="rigid", start=start,
                                      descent_cds=cds, recovery_only=landing_only, nose_first=True, body=flown)
        return flight, SpentDescent(TUMBLES, False, flight.descent_rate, cds)
    # Its recovery's own event (apogee), else its motor's charge: none from a plugged motor ("H180W-P": the
    # device never opens, it comes in ballistic), else at apogee (a charge whose seconds are not known).
    by_motor = part.motor is not None and part.motor.delay is not None
    deploys_at_apogee = part.recovery is not None and first_event(part) == "apogee"
    mode = "delay" if by_motor and not deploys_at_apogee else "apogee"
    if part.recovery is not None and not deploys_at_apogee and plugged_charge(part):
        mode = "none"
    flight = yield from fly_steps(part, launch, vehicle=v, eject=mode,
                                  delay=part.motor.delay if mode == "delay" else None, method="rigid", start=start,
                                  recovery_only=landing_only, nose_first=not stable, body=flown)
    if part.recovery is None:
        return flight, SpentDescent(NOSE_FIRST, True, flight.landing.speed)
    if flight.ejection is None:
        return flight, SpentDescent(UNOPENED, stable, flight.landing.speed)
    return flight, SpentDescent(RECOVERY, stable, flight.descent_rate)
