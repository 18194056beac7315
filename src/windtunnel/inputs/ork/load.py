"""OpenRocket designs (.ork) → ``Rocket``: the safe container reader, then the component mapping.

``load(path, stage=None)``: the full stack, or with ``stage=N`` the configuration of stages 1…N counted
from the nose (stage 1 alone is the sustainer/upper stage).
"""
from __future__ import annotations

import math
from pathlib import Path

from ... import limits
from ...model import Rocket
from . import container as ork_container


def load(path: str | Path, stage: int | None = None, config: str | None = None,
         motors: dict | None = None) -> Rocket:
    """``config``: a motor configuration's number (from 1) or name; ``motors``: stage number (from the top)
    → (Motor, delay) replacing that stage's motor."""
    from .map import Mapper
    root = ork_container.parse(path)
    check_tree(root.find("rocket"), str(path))
    return Mapper(str(path), root, config, motors).build(stage)


def stack(path: str | Path, config: str | None = None, motors: dict | None = None):
    """The staged flight's pieces: (phases, parts, events). ``phases[k]`` is the stack of stages 1…n−k (the
    full stack first, stage 1 alone last), ``parts[k]`` stage n−k by itself (what separates from phase k),
    ``events`` each stage's separation and ignition (``staging.stage_events``)."""
    from .map import Mapper
    from .staging import stage_events
    root = ork_container.parse(path)
    check_tree(root.find("rocket"), str(path))
    first = Mapper(str(path), root, config, motors)
    full = first.build(None)
    events = stage_events(root, first.config)[:flown_stages(root, config)]   # the stages the configuration flies
    n = len(events)
    phases = [full] + [Mapper(str(path), root, config, _within(motors, k)).build(k) for k in range(n - 1, 0, -1)]
    parts = [Mapper(str(path), root, config, motors).build(None, alone=k) for k in range(n, 1, -1)]
    return phases, parts, events


def _within(motors: dict | None, k: int) -> dict | None:
    """The motors given for stages 1…k (a stack above a stage whose motor was given too)."""
    return None if motors is None else {stage: m for stage, m in motors.items() if stage <= k}


def stages(path: str | Path, config: str | None = None):
    """Each stage by itself from the top (its fore end at 0), and their events: what a design file's
    ``[[stage]]`` groups hold (``design_writer.to_toml_staged``)."""
    from .map import Mapper
    from .staging import stage_events
    root = ork_container.parse(path)
    check_tree(root.find("rocket"), str(path))
    first = Mapper(str(path), root, config)
    first.build(None)
    events = stage_events(root, first.config)[:flown_stages(root, config)]
    return [Mapper(str(path), root, config).build(None, alone=k) for k in range(1, len(events) + 1)], events


def flown_stages(root, config: str | None = None) -> int:
    """How many stages, from the nose, the motor configuration ``config`` (None: the default) flies: all of the
    design's but those it switches off below the ones flown (``Mapper.build`` maps those, and refuses others)."""
    from .motor import choose_configuration, stages_off
    from .read import Reader
    rocket_el = root.find("rocket")
    subs = rocket_el.find("subcomponents")
    n = sum(1 for s in ([] if subs is None else subs) if s.tag == "stage")
    off = [k for k in stages_off(rocket_el, choose_configuration(Reader(""), rocket_el, config)) if k <= n]
    flown = [k for k in range(1, n + 1) if k not in off]
    return len(flown) if flown and flown == list(range(1, len(flown) + 1)) else n


def check_tree(rocket_el, file: str) -> None:
    """Bound what the (recursive) component walk will meet, by an iterative pass: the nesting depth, the
    number of components and the length of every name and material."""
    stack, components = [(rocket_el, 0)], 0
    while stack:
        el, depth = stack.pop()
        if el.tag == "subcomponents":
            depth += 1
            components += len(el)
            limits.check_count("nesting", depth, file, "components nested")
            limits.check_count("components", components, file, "components")
        elif el.tag in ("name", "material"):
            limits.check_text(el.text or "", file, el.tag)
        stack.extend((child, depth) for child in el)


def configurations(path: str | Path) -> list[dict]:
    """The file's motor configurations (see ``motor.configurations``)."""
    from .motor import configurations as listed
    return listed(ork_container.parse(path).find("rocket"))


def stored_launch(path: str | Path, config: str | None = None) -> dict:
    """The launch OpenRocket's saved simulations of the motor configuration flew from, the file read once:
    ``rod`` its launch rod length (m, <launchrodlength>), ``site_altitude`` the site above sea level (m,
    <launchaltitude>), ``site_pressure`` the pressure an extended ISA gives at that site (Pa, <atmosphere
    model="extendedisa"><basepressure>) and ``site_temperature`` its ground temperature there (K,
    <basetemperature>); each None when none is saved, the saved ones differ, or it is not
    plausible; ``angle`` likewise its rod's tilt from the vertical (degrees, <launchrodangle>). ``rods``,
    ``site_altitudes`` and ``angles``: (simulation's name, value) of each that saves a plausible one, in
    the file's order, so that saved ones that differ (a "long rod" copy of a run) can be named each. ``wind``:
    (m/s, turbulence intensity) of the wind they all flew in (<windaverage>, <windturbulence>; OpenRocket's
    average wind is the same at every height; a multi-level one's at 10 m, stored_wind.py), the strongest where
    they differ, None where none is saved. ``others``: None where the configuration has saved simulations of its
    own (or the file none at all); else what the file's other saved simulations flew in, ``_others``. ``unread``:
    (simulation's name, "wind" or "rod", the text) of each whose wind speed or rod is written but is no plausible
    one (``_unread``)."""
    from .motor import motor_configuration
    from .read import Reader
    root = ork_container.parse(path)
    reader = Reader(str(path))   # its warnings (a stage left out) are the loaded design's, said with it
    wanted = motor_configuration(reader, root.find("rocket"), config) or ""
    sims = root.find("simulations")
    chosen = [s for s in (sims if sims is not None else ()) if (s.findtext("conditions/configid") or "") == wanted]
    rods = _saved(chosen, "launchrodlength", "rail_length")
    sites = _saved(chosen, "launchaltitude", "site_altitude")
    # (degrees from the vertical, as OpenRocket writes it; its sign the side the rod leans to: OpenRocket's GUI takes
    # ±60°, and a negative one leans the rod away from its direction, the wind's by default)
    angles = _saved(chosen, "launchrodangle", "rail_angle", magnitude=True)
    leans = {name: bearing for name, bearing in map(_lean, chosen) if bearing is not None}
    from .stored_flight import not_numbers
    winds = {wind for wind in map(_flown_wind, chosen) if wind is not None}
    return {"rod": _agreed(rods), "site_altitude": _agreed(sites), "angle": _agreed(angles), "angles": angles,
            "leaning_elsewhere": leans,
            # (saved runs in different winds: the strongest, the one a no-go in any of them is found in)
            "wind": max(winds, default=None),
            "site_pressure": _agreed(_saved(chosen, "atmosphere/basepressure", "site_pressure")),
            "site_temperature": _agreed(_saved_temperature(chosen)),
            "rods": rods, "site_altitudes": sites,
            # (simulation's name, the tags of its rod and site written but not as numbers: a stored NaN)
            "not_numbers": [(n, bad) for n, bad in (((sim.findtext("name") or "").strip(), not_numbers(
                sim.find("conditions"), ("launchrodlength", "launchaltitude"))) for sim in chosen) if bad],
            "unread": [found for sim in chosen for found in _unread(sim)],
            "others": None if chosen or sims is None or not len(sims) else _others(list(sims))}


def _unread(sim) -> list[tuple[str, str, str]]:
    """(name, "wind" or "rod", the text) of the wind speed (<windaverage>, else <wind model="average"><speed>) and
    the rod (<launchrodlength>) ``sim`` writes but not as a plausible one ("x", "NaN", 500 m/s, a 0 m rod),
    which ``_flown_wind`` and ``_saved`` pass over: so that the calm air or rail judged in their place is said."""
    from .stored_wind import AVERAGE_MODELS
    c = sim.find("conditions")
    if c is None:
        return []
    name = (sim.findtext("name") or "").strip()
    average = next((w for w in c.findall("wind") if (w.get("model") or "").lower() in AVERAGE_MODELS), None)
    wind = (c.findtext("windaverage") or "").strip() or ("" if average is None else
                                                         (average.findtext("speed") or "").strip())
    rod = (c.findtext("launchrodlength") or "").strip()
    return [(name, what, text) for what, text, read in (("wind", wind, _flown_wind(sim)),
                                                        ("rod", rod, _saved([sim], "launchrodlength", "rail_length")))
            if text and not read]


def _others(sims) -> dict:
    """What the saved simulations of a file's other configurations flew in, for one with none of its own: ``winds``
    (m/s, turbulence) and ``rods`` (m), each distinct one saved, in order; ``wind`` and ``rod`` the one they all
    agree on, None where they differ or none is saved (no one of them is this configuration's day then)."""
    winds = sorted({wind for wind in map(_flown_wind, sims) if wind is not None})
    rods = sorted({value for _, value in _saved(sims, "launchrodlength", "rail_length")})
    return {"winds": winds, "rods": rods, "wind": winds[0] if len(winds) == 1 else None,
            "rod": rods[0] if len(rods) == 1 else None}


def _lean(sim) -> tuple[str, float | None]:
    """(name, the bearing its rod leans towards, degrees clockwise from north) of a saved run whose tilted rod does
    not lean into its wind (None: it does, or stands vertical, or the air is calm, where the side changes nothing).
    OpenRocket's rod points along <launchroddirection>, or the wind's direction with <launchintowind> (its default),
    tilted by the signed <launchrodangle> (SimulationStatus), so a negative angle leans it the other way."""
    from .read import finite_text
    from .stored_wind import flown
    c = sim.find("conditions")
    name = (sim.findtext("name") or "").strip()
    angle = finite_text(c, "launchrodangle") if c is not None else None
    speed, _, wind = flown(c) if c is not None else (None, None, None)
    if not angle or not speed or speed <= 0 or wind is None:
        return name, None
    wind = math.degrees(wind) % 360.0
    into = (c.findtext("launchintowind") or "true").strip().lower() == "true"
    pointed = wind if into else finite_text(c, "launchroddirection")
    if pointed is None:
        return name, None
    bearing = (pointed + (180.0 if angle < 0 else 0.0)) % 360.0
    apart = abs((bearing - wind + 180.0) % 360.0 - 180.0)
    return name, (round(bearing, 1) if apart > 1.0 else None)   # (1°: ANGLE_APART, the tilt's own tolerance)


def _saved_temperature(sims) -> list[tuple[str, float]]:
    """(name, K) of the ground temperature each of ``sims`` flew in an extended ISA (<atmosphere
    model="extendedisa"><basetemperature>, kelvin at the launch altitude: OpenRocket's ExtendedISAModel), within
    ``limits.RANGES["site_temperature"]``; a standard-day run (model "isa", whose temperature OpenRocket's
    AtmosphereHandler does not read) saves none."""
    low, high = limits.RANGES["site_temperature"].bounds
    out = []
    for sim in sims:
        air = sim.find("conditions/atmosphere")
        if air is None or (air.get("model") or "").strip().lower() != "extendedisa":
            continue
        try:
            kelvin = float(air.findtext("basetemperature") or "nan")
        except ValueError:
            continue
        if math.isfinite(kelvin) and low <= kelvin - 273.15 <= high:
            out.append(((sim.findtext("name") or "").strip(), round(kelvin, 2)))
    return out


def _saved(sims, tag: str, plausible: str, magnitude: bool = False) -> list[tuple[str, float]]:
    """(name, value) of ``conditions/<tag>`` of each of ``sims`` that saves one within ``limits.RANGES[plausible]``
    (its size, with ``magnitude``)."""
    out = []
    for sim in sims:
        try:
            value = float(sim.findtext(f"conditions/{tag}") or "nan")
        except ValueError:
            continue
        value = abs(value) if magnitude else value
        low, high = limits.RANGES[plausible].bounds
        if math.isfinite(value) and low <= value <= high:
            out.append(((sim.findtext("name") or "").strip(), round(value, 4)))
    return out


def _flown_wind(sim) -> tuple[float, float] | None:
    """(m/s, turbulence intensity) of the wind ``sim`` flew (stored_wind.flown: a multi-level wind's at 10 m),
    None where its speed is not a plausible one; an implausible turbulence is none."""
    from .stored_wind import flown
    site = _saved([sim], "launchaltitude", "site_altitude")
    speed, turbulence, _ = flown(sim.find("conditions"), site[0][1] if site else 0.0)

    def plausible(value, name):
        low, high = limits.RANGES[name].bounds
        return value is not None and low <= value <= high
    if not plausible(speed, "wind_speed"):
        return None
    return round(speed, 4), (round(turbulence, 4) if plausible(turbulence, "turbulence") else 0.0)


def _agreed(saved: list[tuple[str, float]]) -> float | None:
    """The value all the ``saved`` agree on; None when none is saved or they differ."""
    values = {value for _, value in saved}
    return values.pop() if len(values) == 1 else None
