"""The stated gust at the rail's top: what the margin in a turbulent wind is judged at, whatever the seed.

A flight in turbulence meets one draw of the gusts (flight/wind.py, its seed): one possible flight. Judged on it
alone, a design's go rested on luck: freeform fins with a tail weight in 7 m/s at 25 % turbulence flew seeds 6–25
GO down to 0.03 cal but seed 8 NO-GO (−0.22 cal at α 30.8°). So the margin in wind is also judged at the gust
launch_wind states, the mean plus GUST_SIGMAS σ_u (launch_rules.py), brought to the rail's top as the flight meets
the wind there: the profile's mean at that height plus the same GUST_SIGMAS σ_u (flight/wind.py: σ_u = I·U_ref,
the gust field the same at every height), met at rail exit: off a plumb rail as a crosswind W, α = atan(W/V)
(envelope.py); off a leaning one at the angle between the rail and the air it meets there, V r − W e (r the rail's
direction, e the wind's), larger leaning downwind: a 20° lean put the Alpha's 9.3 m/s gust at 27.6°, not 25.1°.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .launch_rules import GUST_SIGMAS


def rail_top(rocket, rail_length: float, angle: float = 0.0) -> float:
    """m above the pad where the rocket leaves its rail, as the rigid flight has it (flight/rigid.py: from z = 0,
    the rail's travel along its direction, tilted ``angle`` rad from the vertical)."""
    from .flight.vehicle import rail_travel
    return max(rail_travel(rocket, rail_length), 0.0) * math.cos(angle)


def at_reference(wind, height: float, speed: float) -> float:
    """A mean wind of ``speed`` m/s at ``height`` as ``wind``'s profile gives it at its reference height (the
    day's wind, or the 10 m a wind is given at without one): the profile's ratio inverted (flight/wind.py)."""
    from .flight.wind import Wind
    unit = Wind(speed=1.0, profile=wind.profile, reference_height=wind.reference_height).mean_speed(height)
    return speed / unit if unit > 0 else math.inf


class Gust(NamedTuple):
    stated: float            # m/s at ``reference_height``: launch_wind's gust, the mean plus GUST_SIGMAS σ_u
    reference_height: float  # m, where the day's wind is given
    height: float            # m above the pad: the rail's top, where the flight leaves its rail
    mean: float              # m/s, the profile's mean wind there
    speed: float             # m/s, the gust there: ``mean`` + GUST_SIGMAS σ_u
    alpha: float             # rad, the angle of attack it gives at rail exit: atan(speed / V)


def stated_gust(flight, rail_speed: float) -> Gust | None:
    """The stated gust of the wind a rigid ``flight`` flew in, at the height it left its rail at (its own samples:
    the rail's travel along its direction), met at the rail-exit speed ``rail_speed`` (m/s); None in a steady wind
    (its flight is the one flight it flies) or still air."""
    if flight.rail_exit is None:
        return None
    t = flight.rail_exit.time
    at = [None if v is None else float(np.interp(t, flight.t, v)) for v in (flight.vx, flight.vy, flight.vz)]
    return gust_at(flight.wind, float(np.interp(t, flight.t, flight.z)), rail_speed, _lean(flight.wind, *at))


def staged_gust(staged, rail_speed: float) -> Gust | None:
    """``stated_gust`` of a staged flight (flight/staging.py): the stack's, at the height its first phase left the
    rail at (its track's samples, on the time since launch), in the wind the stages flew; None as there."""
    phase = staged.phases[0] if staged.phases else None
    if phase is None or phase.track is None or phase.rail_exit_time is None:
        return None
    track, t = phase.track, phase.rail_exit_time
    at = [float(np.interp(t, track.t, v)) for v in (track.vx, track.vy, track.vz)]
    return gust_at(staged.flight.wind, float(np.interp(t, track.t, track.z)), rail_speed,
                   _lean(staged.flight.wind, *at))


def _lean(wind, vx, vy, vz) -> float:
    """The rail's direction (the velocity along it at rail exit, east, north, up) along the way the ``wind`` blows:
    sin(tilt)·cos(its bearing from downwind), 0 off a plumb rail, + leaning downwind."""
    if wind is None or wind.speed <= 0:
        return 0.0
    vy = vy or 0.0
    norm = math.sqrt(vx * vx + vy * vy + vz * vz)
    east, north = wind.downwind
    return (vx * east + vy * north) / norm if norm > 0 else 0.0


def gust_at(wind, height: float, rail_speed: float, lean: float = 0.0) -> Gust | None:
    """The stated gust of ``wind`` at ``height`` m above the pad, met at the rail-exit speed ``rail_speed`` off a rail
    whose direction has ``lean`` along the wind (``_lean``); None in a steady wind or still air."""
    if wind is None or wind.speed <= 0 or wind.turbulence <= 0 or not rail_speed > 0:
        return None
    sigmas = GUST_SIGMAS * wind.turbulence * wind.speed
    mean = wind.mean_speed(height)
    speed = mean + sigmas
    # the air it meets, V r − W e: across the rail W √(1 − lean²), against it V − W·lean (a plumb rail's atan(W/V))
    alpha = math.atan2(speed * math.sqrt(max(1.0 - lean * lean, 0.0)), rail_speed - speed * lean)
    return Gust(wind.speed + sigmas, wind.reference_height, height, mean, speed, alpha)
