"""The notes of an .ork flown from another rail, tilt or site, or in other air, than its saved OpenRocket
simulations (analyze's, fly's and report's)."""
from __future__ import annotations

from pathlib import Path

from ..errors import printable


THIS_CONFIGURATION = "this configuration"   # the notes' subject, which fly --all-configs names for each


# A tilt this far from the saved run's is another flight: stop 58 found a 30° rail deploying at 32.7 m/s, 6.8 vertical
ANGLE_APART = 1.0   # degrees


# A ground temperature this far from the saved run's: 1 % of the air's density at one pressure (ρ ∝ 1/T, 3 K of
# 288), as the pressure's 1 % below
TEMPERATURE_APART = 3.0   # K


def ork_launch_notes(design, config, rail: float | None, site_altitude: float | None,
                     angle: float | None = None, temperature: float | None = None,
                     rail_given: float | None = None) -> list[str]:
    """For an .ork flown from another rail, tilt or site, or in other air, than its saved OpenRocket simulations
    (an .ork's simulation settings are not the design's: the rail is --rail's, else 1 m; the tilt --angle's, else
    vertical; the site --site-altitude's, else sea level; the air the standard day's pressure), the sentences
    saying so and how to match them. ``rail`` / ``site_altitude`` / ``angle`` (degrees from the vertical): None
    where the user gave it; ``temperature`` the ground temperature flown (K), None where --temperature gave it;
    ``rail_given``: the rail --rail gave, judged from alone (saved_rod.py judges only a rail not given), where a
    shorter saved rod is still said: the file's own launch, a no-go's, may be the one flown."""
    if design is None or Path(design).suffix.lower() != ".ork":
        return []
    from ..flight.atmosphere import standard
    from ..inputs.ork.load import stored_launch
    from ..saved_wind import others_note
    out = [note] if (note := others_note(design, config, rail)) else []   # (none of its own: the file's others', said)
    stored = stored_launch(design, config)
    pressure = stored["site_pressure"]
    at = stored["site_altitude"] or 0.0   # OpenRocket's ExtendedISAModel: the pressure given at the launch altitude
    usual = standard(at)[1]
    if pressure is not None and abs(pressure / usual - 1) > 0.01:   # 1 %: the air's density, the drag
        where = "sea level" if at == 0 else f"its {at:.0f} m site"
        out.append(f"OpenRocket's saved simulation of {THIS_CONFIGURATION} flew in air of {pressure / 100:.0f} hPa at "
                   f"{where} (its extended ISA); windtunnel flies the standard {usual / 100:.0f} hPa there, so "
                   f"the drag, and the apogee, are not that flight's")
    rod = stored["rod"] if rail is not None else None
    if rod is not None and abs(rod - rail) > 0.05 * rail:   # a 40 in rod for the 1 m default is the same launch
        out.append(f"OpenRocket's saved simulation of {THIS_CONFIGURATION} launched from a {rod:.3g} m rod; here the "
                   f"rail is {rail:.3g} m (--rail \"{rod:.4g} m\" for OpenRocket's)")
    elif rail_given is not None and (short := min(stored["rods"], key=lambda r: r[1], default=None)) \
            and short[1] < (1 - 0.05) * rail_given:
        named = "" if len(stored["rods"]) == 1 else f" '{printable(short[0], 60)}'"
        out.append(f"OpenRocket's saved simulation{named} of {THIS_CONFIGURATION} launched from a {short[1]:.3g} m "
                   f"rod, shorter than the {rail_given:.3g} m --rail gives: judged "
                   f"here from the rail given alone (--rail \"{short[1]:.4g} m\" judges it from that rod)")
    elif rail is not None and (off := _apart(stored["rods"], lambda v: abs(v - rail) > 0.05 * rail)):
        out.append(f"OpenRocket's saved simulations of {THIS_CONFIGURATION} launched from rods of "
                   f"{_each(stored['rods'], lambda v: f'{v:.3g} m')}; here the rail is {rail:.3g} m "
                   f"(--rail \"{off[1]:.4g} m\" for '{printable(off[0], 60)}')")
    tilt = stored["angle"] if angle is not None else None
    # (a saved rod leaning not into its wind, a negative angle or a direction of its own: --angle leans the rail into
    # the wind, so the tilt matches and the side does not)
    leans = stored["leaning_elsewhere"]

    def side(names) -> str:
        bearing = next((leans[n] for n in names if n in leans), None)
        return "" if bearing is None else (f", leaning towards {bearing:.0f}°, not into its wind (--angle leans the "
                                           "rail into the wind)")
    if tilt is not None and abs(tilt - angle) > ANGLE_APART:
        out.append(f"OpenRocket's saved simulation of {THIS_CONFIGURATION} launched from a rod {tilt:.3g}° from "
                   f"vertical{side(leans)}; here the rail is {_tilt(angle)} (--angle {tilt:.3g} for OpenRocket's)")
    elif angle is not None and (off := _apart(stored["angles"], lambda v: abs(v - angle) > ANGLE_APART)):
        out.append(f"OpenRocket's saved simulations of {THIS_CONFIGURATION} launched from rods "
                   f"{_each(stored['angles'], lambda v: f'{v:.3g}°')} from vertical{side([off[0]])}; here the rail "
                   f"is {_tilt(angle)} (--angle {off[1]:.3g} for '{printable(off[0], 60)}')")
    for name, bad in stored["not_numbers"]:   # (a NaN stored: no rod or site of it to compare)
        out.append(f"OpenRocket's saved simulation '{printable(name, 60)}' of {THIS_CONFIGURATION} stores its "
                   f"{' and '.join(f'<{t}>' for t in bad)} not as a number: its launch is not compared with this one")
    site = stored["site_altitude"] if site_altitude is not None else None
    site_noted = site is not None and abs(site - site_altitude) > 50.0   # 50 m: under 0.5 % of the air's density
    if site_noted:
        out.append(f"OpenRocket's saved simulation of {THIS_CONFIGURATION} launched from a site {site:.0f} m above sea "
                   f"level; here it is {site_altitude:.0f} m (--site-altitude \"{site:.0f} m\" for OpenRocket's)")
    elif site_altitude is not None and (off := _apart(stored["site_altitudes"],
                                                      lambda v: abs(v - site_altitude) > 50.0)):
        out.append(f"OpenRocket's saved simulations of {THIS_CONFIGURATION} launched from sites "
                   f"{_each(stored['site_altitudes'], lambda v: f'{v:.0f} m')} above sea level; here it is "
                   f"{site_altitude:.0f} m (--site-altitude \"{off[1]:.0f} m\" for '{printable(off[0], 60)}')")
    hot = stored["site_temperature"] if temperature is not None else None
    # (against the air flown once the site note is followed: the standard day's at the saved site)
    after = standard(site)[0] if site_noted else temperature
    if hot is not None and abs(hot - after) > TEMPERATURE_APART:
        out.append(f"OpenRocket's saved simulation of {THIS_CONFIGURATION} flew in {hot - 273.15:.1f} °C at its "
                   f"launch site (its extended ISA); here the ground is {temperature - 273.15:.1f} °C "
                   f"(--temperature \"{hot - 273.15:.3g} C\" for OpenRocket's)")
    return out


def _tilt(angle: float) -> str:
    return "vertical" if angle == 0 else f"{angle:.3g}° from vertical"


def _apart(saved, differs) -> tuple[str, float] | None:
    """The first of the saved simulations' (name, value) that ``differs`` from this launch's, where they do not all
    agree (``stored_launch`` then gives none for them all); None where they agree or none differs."""
    if len({v for _, v in saved}) < 2:
        return None
    return next(((name, v) for name, v in saved if differs(v)), None)


def _each(saved, shown) -> str:
    """The saved simulations' values, each with the names that save it: "3 m ('Sim 4 long rod') and 1 m
    ('Simulation 4')"."""
    names: dict[float, list[str]] = {}
    for name, v in saved:
        names.setdefault(v, []).append(f"'{printable(name, 60)}'")
    parts = [f"{shown(v)} ({', '.join(n)})" for v, n in names.items()]
    return ", ".join(parts[:-1]) + f" and {parts[-1]}"

