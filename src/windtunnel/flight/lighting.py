"""Where an upper stage's motor lights in a staged flight (flight/staging.py): its airspeed, altitude and axis tilt
there, in the day's wind; staging_N judges it and fly shows it."""
from __future__ import annotations

import math

import numpy as np


def lighting(staged, k: int, wind) -> tuple[float, float, float]:
    """(airspeed m/s, altitude m, tilt of the airspeed from the vertical in degrees) of the stage above phase ``k``
    as its motor lights: at the separation, or where it has coasted to by a later ignition (the next phase's
    samples, or the last upper stage's flight on its motor's clock, at that time since launch)."""
    phases = staged.phases
    if k + 1 < len(phases):
        at, t_light = phases[k + 1].track, phases[k + 1].ignition
        t, rows = at.t, (at.z, at.vx, at.vy, at.vz)
    else:
        f, t_light = staged.flight, staged.offset
        t = f.t + staged.offset
        rows = (f.z, f.vx, np.zeros_like(f.t) if f.vy is None else f.vy, f.vz)
    if t_light <= phases[k].separation.time + 1e-9 or len(t) == 0:   # lit at the separation: its state there
        track, sep = phases[k].track, phases[k].separation
        if track is None or not len(track.t):
            return sep.speed, sep.altitude, 0.0
        t, rows, t_light = track.t, (track.z, track.vx, track.vy, track.vz), track.t[-1]
    z, vx, vy, vz = (float(np.interp(t_light, t, r)) for r in rows)
    wx, wy, wz = wind.mean(z) if wind is not None else (0.0, 0.0, 0.0)
    ax, ay, az = vx - wx, vy - wy, vz - wz
    speed = math.sqrt(ax * ax + ay * ay + az * az)
    return speed, z, math.degrees(math.acos(min(1.0, az / max(1e-9, speed))))
