"""Where an upper stage's motor lights in a staged flight (flight/staging.py): its airspeed, altitude and axis tilt
there, in the day's wind, and whether it lights coming down past the peak of its coast or on the ground after it
has landed unlit; staging_N judges it and fly shows it."""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np


class Lit(NamedTuple):
    """Where the stage above a phase lights."""
    speed: float      # m/s through the air (0: on the ground)
    altitude: float   # m
    tilt: float       # degrees, its airspeed from the vertical (NaN: on the ground)
    time: float       # s since launch
    landed: float | None = None   # s since launch it came back to the ground unlit, before it lights; None: in flight
    peak: tuple | None = None     # (s since launch, m) of the peak it coasted over, lit coming down past it; None


def lighting(staged, k: int, wind) -> Lit:
    """Where the stage above phase ``k`` lights (``Lit``): at the separation, or where it has coasted to by a
    later ignition (the next phase's samples, or the last upper stage's flight on its motor's clock, at that time
    since launch), or on the ground where its samples end before it (landed unlit)."""
    phases = staged.phases
    if k + 1 < len(phases):
        at, t_light = phases[k + 1].track, phases[k + 1].ignition
        t, rows = at.t, (at.z, at.vx, at.vy, at.vz)
    else:
        f, t_light = staged.flight, staged.offset
        t = f.t + staged.offset
        rows = (f.z, f.vx, np.zeros_like(f.t) if f.vy is None else f.vy, f.vz)
    lit_at = t_light
    if t_light <= phases[k].separation.time + 1e-9 or len(t) == 0:   # lit at the separation: its state there
        track, sep = phases[k].track, phases[k].separation
        if track is None or not len(track.t):
            return Lit(sep.speed, sep.altitude, 0.0, lit_at)
        t, rows, t_light = track.t, (track.z, track.vx, track.vy, track.vz), track.t[-1]
    elif t_light > t[-1] + 1e-9:   # its samples end before it lights: only a landing ends them (rigid.ascent_steps)
        return Lit(0.0, 0.0, math.nan, lit_at, landed=float(t[-1]))
    z, vx, vy, vz = (float(np.interp(t_light, t, r)) for r in rows)
    wx, wy, wz = wind.mean(z) if wind is not None else (0.0, 0.0, 0.0)
    ax, ay, az = vx - wx, vy - wy, vz - wz
    speed = math.sqrt(ax * ax + ay * ay + az * az)
    peak = None
    if vz < 0:   # coming down: past the highest point of its coast so far
        i = int(np.argmax(np.where(t <= t_light, rows[0], -np.inf)))
        peak = (float(t[i]), float(rows[0][i]))
    return Lit(speed, z, math.degrees(math.acos(min(1.0, az / max(1e-9, speed)))), lit_at, peak=peak)


def early_charge(staged, k: int, t_light: float, wind) -> Lit | None:
    """Where phase ``k``'s motor's ejection charge fires when it fires before the stage above lights while the
    stages are still joined, whatever lights it later: a timer (``ignition = "burnout"`` and its delay) or that
    very charge with an ``ignition_delay`` after it (``"ejection"`` + 1.5 s): straight into the upper motor's
    nozzle, which is how direct staging lights it (a booster's -0 charge at its burnout), so it lights there, not
    later, and may blow the stages apart; None where the motor has none (plugged, or no delay chosen), or it fires
    after the separation or as the stage lights (lit by the charge itself)."""
    p = staged.phases[k]
    if p.delay is None or p.burnout is None or p.track is None or not len(p.track.t):
        return None
    t_charge = p.burnout.time + p.delay
    if t_charge > p.separation.time + 1e-6 or t_charge > t_light - 0.01:   # (one sample's width: with the timer)
        return None
    track = p.track
    z, vx, vy, vz = (float(np.interp(t_charge, track.t, r)) for r in (track.z, track.vx, track.vy, track.vz))
    wx, wy, wz = wind.mean(z) if wind is not None else (0.0, 0.0, 0.0)
    speed = math.sqrt((vx - wx) ** 2 + (vy - wy) ** 2 + (vz - wz) ** 2)
    return Lit(speed, z, math.degrees(math.acos(min(1.0, (vz - wz) / max(1e-9, speed)))), t_charge)


class Ignition(NamedTuple):
    """An upper stage's static margin as its motor lights in a staged flight."""
    k: int            # the phase it is lit above (staged.phases[k]; k + 1 the stage's position from the pad's)
    rocket: object    # its configuration, as flown (Phase.upper)
    name: str         # its top stage's own name ("sustainer"; "" unnamed)
    mach: float       # its Mach as it lights
    margin: float     # calibers: its CG with its motor unburnt, its CP (Barrowman) at that Mach


def ignition_margins(staged, wind, atmosphere) -> list[Ignition]:
    """Each upper stage's margin as it lights (``Ignition``), in the day's ``wind`` and the site's ``atmosphere``;
    one not assessed (its mass or a part not known alone) is left out. Below 0 it tumbles as it lights: fly warns,
    and analyze judges no recovery on the flight after it (as a single-stage rocket unstable at rail exit)."""
    from ..aero.barrowman import barrowman_cp
    from ..mass import at_time
    names = [p.stage for p in staged.phases[1:]] + [staged.flight_stage]
    out = []
    for k, (p, name) in enumerate(zip(staged.phases, names)):
        rocket = p.upper
        if rocket is None or rocket.incomplete:
            continue
        lit = lighting(staged, k, wind)
        mach = lit.speed / atmosphere.fast(lit.altitude)[1]
        out.append(Ignition(k, rocket, name, mach,
                            (barrowman_cp(rocket, mach) - at_time(rocket).cg) / rocket.reference_diameter))
    return out
