"""The design file's ``[launch]`` table in SI (rail, wind, turbulence, site), and the turbulence intensity as
--turbulence and ``[launch] turbulence`` both take it.
"""
from __future__ import annotations

import math
from pathlib import Path

from ... import limits, units
from ...errors import InputError
from .file_units import _tables
from .keys import LAUNCH_KEYS
from .table import _bare
from .toml_syntax import _read_toml


WIND_PROFILES = ["power", "log", "uniform"]                          # flight/wind.py PROFILES


def launch_conditions(path: str | Path, wind_elsewhere: bool = False) -> dict:
    """The design file's ``[launch]`` table in SI (only the fields it gives; {} without one).

    rail_length (a length), rail_angle from the vertical and rail_bearing (degrees), wind (a speed: "5 m/s",
    a bare number in m/s), wind_from (degrees clockwise from north), wind_profile (power | log | uniform),
    wind_height (the reference height of the wind speed), turbulence (intensity: 0.1 or "10%"), seed,
    site_altitude (a length above sea level) and temperature (°C at the ground; absent: the standard day).
    """
    path = Path(path)
    return launch_table(_read_toml(path, "design file"), str(path), wind_elsewhere)


def wind_dropped(conditions: dict) -> str | None:
    """The key of launch ``conditions`` (SI) that needs a wind, a direction or gusts (``wind_from``, ``turbulence``
    above 0), when they give none: None if they give a wind (0 too: a calm day said so) or need none."""
    if "wind" in conditions:
        return None
    return next((k for k in ("wind_from", "turbulence") if k in conditions and (k == "wind_from" or conditions[k] > 0)),
                None)


NO_WIND = "of no wind: give its speed too (wind = \"5 m/s\"), or leave it out"   # a [launch] direction or gusts alone


def refuse_wind_dropped(conditions: dict, file: str) -> None:
    """Launch ``conditions`` (SI) of a design file whose direction or gusts no wind completes (``wind_dropped``):
    refused naming that [launch] key, as ``launch_table`` refuses them (a Rocket's own, flown with no wind given)."""
    dropped = wind_dropped(conditions)
    if dropped:
        raise InputError(file, f"launch.{dropped}", NO_WIND)


def launch_table(data: dict, file: str, wind_elsewhere: bool = False) -> dict:
    """``launch_conditions`` of a design file's parsed ``data`` (a sweep's variant). A ``wind_from`` or
    ``turbulence`` of no wind is refused unless ``wind_elsewhere``: the caller completes it (fly's --wind)."""
    if "launch" not in data:
        return {}
    table, _, _ = _tables(data, file)
    t = table(data["launch"], "launch", LAUNCH_KEYS)
    out: dict = {}
    if t.has("rail_length"):
        rail, plausible = t.length("rail_length"), limits.RANGES["rail_length"]
        if not plausible.low <= rail <= plausible.high:   # a bare 36 in a mm file: "did you mean "36 in"?"
            raise t.error("rail_length", limits.rail_refused(*units.split(t.data["rail_length"], t.length_unit),
                                                             t.length_unit))
        out["rail_length"] = rail
    for key in ("rail_angle", "rail_bearing", "wind_from"):   # each in its own range (a bearing 0–360°, as --wind-from)
        if t.has(key):
            out[key] = math.degrees(t.angle(key, limit=key, compass=key != "rail_angle"))
    if t.has("wind"):
        try:
            speed = units.parse(t.data["wind"], "speed", "m/s")
        except units.UnitError as exc:
            raise t.error("wind", str(exc)) from None
        limits.check_bare_wind(t.data["wind"], speed, file, t.name("wind"), t.length_unit)
        out["wind"] = limits.check("wind_speed", speed, file, t.name("wind"))
    if t.has("wind_profile"):
        out["wind_profile"] = t.text("wind_profile", choices=WIND_PROFILES)
    if t.has("wind_height"):
        out["wind_height"] = t.length("wind_height", positive=True, limit="wind_height")   # (its own range named)
        raw = _bare(t.data["wind_height"])
        asked = None if raw is None else limits.bare_height_asked(raw, t.length_unit, limits.RANGES["wind_height"])
        if asked:
            raise t.error("wind_height", asked)
    if t.has("turbulence"):
        out["turbulence"] = turbulence_fraction(t.data["turbulence"], file, t.name("turbulence"), out.get("wind"))
    dropped = None if wind_elsewhere or "wind" in out else wind_dropped(out)
    if dropped:   # a direction or gusts of no wind were dropped in silence: the flight was in still air
        raise t.error(dropped, NO_WIND)
    if t.has("seed"):
        seed = t.data["seed"]
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise t.error("seed", f"must be a whole number ≥ 0 (got {seed!r})")
        out["seed"] = seed
    if t.has("site_altitude"):
        raw = _bare(t.data["site_altitude"])
        refused = None if raw is None else limits.bare_site_refused(raw, t.length_unit)
        if refused:
            raise t.error("site_altitude", refused)
        out["site_altitude"] = limits.check("site_altitude", t.height("site_altitude"), file,
                                            t.name("site_altitude"))
    if t.has("temperature"):
        out["temperature"] = limits.temperature_c(t.data["temperature"], file, t.name("temperature"),
                                                  t.length_unit)   # (a bare one in an inch design: asked its unit)
    return out


def turbulence_note(raw, value: float | None, where: str) -> str | None:
    """The warning on a bare turbulence below 1 (``raw`` as typed, ``value`` as read) at ``where`` (the option, or
    the file and field): read as a fraction, where 0.3 meant as 0.3 % flies gusts 100× too strong; said alike for
    --turbulence and [launch] turbulence, as dispersion says a bare spread it reads so. None: not a bare fraction."""
    bare = _bare(raw)
    if bare is None or not value or not 0 < value < 1 or bare != value:
        return None
    return units.fraction_said(where, raw.strip() if isinstance(raw, str) else f"{raw:g}", value)[1]


def _own_launch(path, key: str) -> tuple[Path, object] | None:
    """(the file's path, its ``[launch]`` ``key`` as written) of a design file that has one, else None."""
    path = Path(path) if path is not None else None
    if path is None or path.suffix.lower() != ".toml" or not path.is_file():
        return None
    launch = _read_toml(path, "design file").get("launch")
    return (path, launch[key]) if isinstance(launch, dict) and key in launch else None


def launch_turbulence_note(path) -> str | None:
    """``turbulence_note`` of a design file's own ``[launch] turbulence`` (None: none, or not a design file)."""
    if (own := _own_launch(path, "turbulence")) is None:
        return None
    path, raw = own
    return turbulence_note(raw, turbulence_fraction(raw, str(path), "launch.turbulence"),
                           f"{path}: launch.turbulence =")


def launch_tilt_note(path) -> str | None:
    """``limits.radian_tilt_note`` of a design file's own bare ``[launch] rail_angle`` (None: none, not a bare
    fraction, or not a design file)."""
    if (own := _own_launch(path, "rail_angle")) is None:
        return None
    path, raw = own
    return limits.radian_tilt_note(_bare(raw), f"{path}: launch.rail_angle =")


def _gust_reading(raw, wind: float | None) -> str:
    """The words after a turbulence refused that is a speed (``raw``, "5 m/s": the gusts' σ, not the intensity
    σ/U), the intensity it reads as over ``wind`` (m/s; None or 0: not known), as the Dryden model takes it
    (flight/wind: σ_u = I · U_ref, IEC 61400-1); "" if it is no speed."""
    try:
        gust = units.parse(raw, "speed", "m/s") if isinstance(raw, str) and _bare(raw) is None else None
    except units.UnitError:
        gust = None
    if gust is None or not math.isfinite(gust) or gust <= 0:
        return ""
    if not wind:
        return (f", a speed: the intensity is the gusts' σ over the wind's speed ({gust:g} m/s over a 10 m/s wind is "
                f"{gust / 10:.3g}, \"{10 * gust:.3g}%\"); give the wind and the intensity")
    fraction, r = gust / wind, limits.RANGES["turbulence"]
    give = f"\"{100 * fraction:.3g}%\"" if fraction <= r.high else f"above the {100 * r.high:g} % taken"
    return (f", a speed: over the {wind:.3g} m/s wind it reads as {fraction:.3g} ({100 * fraction:.3g} %), {give} "
            "(the intensity is the gusts' σ over the wind's speed)")


def turbulence_fraction(raw, file: str, field: str, wind: float | None = None) -> float:
    """A turbulence intensity, --turbulence's and [launch] turbulence's alike: "10%", or a bare number, a
    percentage from 1 up (10: 10 %; 1: 1 %, its fraction 100 % no turbulence) and a fraction below 1 (0.1: 10 %,
    said by ``turbulence_note``); a bare fraction past the range (0.9: 90 %, or 0.9 %?) is refused. A speed ("5 m/s",
    the gusts' own) is refused with the intensity it reads as over ``wind`` (m/s, the day's; None: not known)."""
    try:
        value, percent = units.percent(raw)   # (true, [10], {…}: no number)
        percent = percent or value >= 1   # a bare number from 1 up is a percentage, below 1 a fraction
        value = value / 100.0 if percent else value
    except ValueError:
        raise InputError(file, field, f"expected a turbulence intensity such as \"10%\" or 0.1, got {raw!r}"
                                      + _gust_reading(raw, wind)) from None
    r = limits.RANGES["turbulence"]
    if not percent and r.high < value < 1:   # a bare 0.9: a fraction past the range, or 0.9 percent meant?
        raise InputError(file, field, f"a bare {value:g} reads as a fraction, {100 * value:g} %, outside "
                                      f"{100 * r.low:g}–{100 * r.high:g} % ({r.what}): write \"{value:g}%\" for "
                                      f"{value:g} percent")
    if percent and math.isfinite(value) and not r.low <= value <= r.high:   # in the percent it was written in
        raise InputError(file, field, f"{100 * value:g} % is outside {100 * r.low:g}–{100 * r.high:g} % ({r.what})"
                         + (_gust_past(value, wind) if value > r.high else ""))
    return r.check(value, file, field)


def _gust_past(fraction: float, wind: float | None) -> str:
    """The words after a turbulence refused past the range: a forecast's "10 gusting 25 mph" is 75 %, whose gust
    (the mean plus GUST_SIGMAS σ, launch_rules) nothing at the highest taken reaches; it is judged as a wind itself."""
    from ...launch_rules import GUST_SIGMAS
    high = limits.RANGES["turbulence"].high
    here = f" ({wind * (1 + GUST_SIGMAS * fraction):.3g} m/s here)" if wind else ""
    return (f"; a gust over {1 + GUST_SIGMAS * high:g} times the mean wind (the mean plus {GUST_SIGMAS:g} σ at "
            f"{100 * high:g} %) is judged as a wind: give the gust itself as the wind{here}")
