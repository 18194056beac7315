"""The wind an OpenRocket simulation flew in, as one speed at windtunnel's wind height (10 m above the site).

OpenRocket saves both of its wind models in a simulation's <conditions> and flies the one <windmodeltype> names
(SimulationConditionsHandler): the "average" one (``<windaverage>`` m/s, ``<windturbulence>`` σ/U; a newer
OpenRocket names it PinkNoise), the same at every height, or the multi-level one (OpenRocket 24.12:
``<wind model="multilevel" altituderef="msl|agl">`` with ``<windlevel altitude speed direction
standarddeviation>``), which MultiLevelPinkNoiseWindModel interpolates linearly between levels, as velocity
vectors, and holds at the end levels beyond them. A file flown in a multi-level wind keeps the unused average
model's 2 m/s default beside it: read as the flown wind, a design judged GO in 2 m/s was NO-GO in the
9.5 m/s its designer's simulation flew in.
"""
from __future__ import annotations

import math

from .read import finite_text

AVERAGE_MODELS = ("average", "pinknoise")   # (OpenRocket 24.12 writes Average; its later WindModelType PinkNoise)
WIND_HEIGHT = 10.0   # m above the site: the height --wind gives the speed at (flight/wind.py's profile)


def _attr(el, name: str) -> float | None:
    try:
        value = float(el.get(name, ""))
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def is_multilevel(conditions) -> bool:
    """Whether the simulation flew OpenRocket's multi-level wind."""
    model = (conditions.findtext("windmodeltype") or "average").strip().lower() if conditions is not None else ""
    return model.replace("-", "").replace("_", "") == "multilevel"


def levels(conditions) -> list[tuple[float, float, float, float]]:
    """(altitude m, speed m/s, direction rad, standard deviation m/s) of each readable level, lowest first."""
    wind = next((w for w in conditions.findall("wind") if (w.get("model") or "").lower() == "multilevel"), None)
    out = []
    for level in ([] if wind is None else wind.findall("windlevel")):
        altitude, speed = _attr(level, "altitude"), _attr(level, "speed")
        if altitude is None or speed is None or speed < 0:
            continue
        out.append((altitude, speed, _attr(level, "direction") or 0.0, max(_attr(level, "standarddeviation") or 0.0,
                                                                             0.0)))
    return sorted(out)


def at_height(conditions, site: float) -> tuple[float, float, float] | None:
    """(speed m/s, turbulence σ/U, direction rad) of a multi-level wind at WIND_HEIGHT above the site (a level's
    altitude above sea level where altituderef is msl, OpenRocket's default), as MultiLevelPinkNoiseWindModel
    gives it there; None with no readable level."""
    found = levels(conditions)
    if not found:
        return None
    wind = next(w for w in conditions.findall("wind") if (w.get("model") or "").lower() == "multilevel")
    height = WIND_HEIGHT + (0.0 if (wind.get("altituderef") or "msl").lower() == "agl" else site)
    below = [lv for lv in found if lv[0] <= height]
    above = [lv for lv in found if lv[0] > height]
    lo, hi = (below[-1] if below else found[0]), (above[0] if above else found[-1])
    f = 0.0 if hi[0] == lo[0] else min(max((height - lo[0]) / (hi[0] - lo[0]), 0.0), 1.0)

    def vector(lv):   # (OpenRocket's PinkNoiseWindModel: speed along its direction)
        return lv[1] * math.sin(lv[2]), lv[1] * math.cos(lv[2])
    (x0, y0), (x1, y1) = vector(lo), vector(hi)
    x, y = x0 + f * (x1 - x0), y0 + f * (y1 - y0)
    speed = math.hypot(x, y)
    sigma = lo[3] + f * (hi[3] - lo[3])
    return speed, (sigma / speed if speed > 0 else 0.0), math.atan2(x, y) % (2 * math.pi)


def average(conditions) -> tuple[float | None, float | None, float | None]:
    """(speed m/s, turbulence σ/U, direction rad) of the average model: <windaverage>, <windturbulence> and
    <winddirection>, each where not stored as a number from the <wind model="average"> OpenRocket 24.12 writes
    beside them (<speed>, <standarddeviation> m/s, so σ/U = it / speed, <direction>): a file that keeps that
    alone read calm, the 3D-printable example a GO where its saved 2 m/s is NO-GO."""
    legacy = [finite_text(conditions, tag) for tag in ("windaverage", "windturbulence", "winddirection")]
    wind = next((w for w in conditions.findall("wind") if (w.get("model") or "").lower() in AVERAGE_MODELS), None)
    if wind is None:
        return tuple(legacy)
    speed, sigma, direction = (finite_text(wind, tag) for tag in ("speed", "standarddeviation", "direction"))
    turbulence = sigma / speed if sigma is not None and speed else None
    return tuple(old if old is not None else new for old, new in zip(legacy, (speed, turbulence, direction)))


def flown(conditions, site: float = 0.0) -> tuple[float | None, float | None, float | None]:
    """(speed m/s, turbulence σ/U, direction rad) of the wind the simulation flew, each None where not stored as a
    number: the multi-level model's at WIND_HEIGHT where it flew that one, else the average model's."""
    if conditions is None:
        return None, None, None
    if is_multilevel(conditions):
        got = at_height(conditions, site)
        if got is not None:
            return got
    return average(conditions)
