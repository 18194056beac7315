"""An .ork's own wind: where OpenRocket's saved simulation of the configuration flew in wind and the user stated
none, the rocket is judged in calm air and in that wind, the worse governing. The file is the one word on the day
the tool has, and calm air the least likely day: the pods example read "ready: GO" (of calm air) with its first
warning "NO-GO in the wind of OpenRocket's saved simulation (2.24 m/s)" and its envelope's "fly only in winds below
1.5 m/s", and an RSO may read the banner alone. A ``saved_wind`` failure, which the ready line gives, says so with
the margin there; ``--wind 0`` judges calm air alone, ``--wind`` the day's wind (the day stated, it is the one
judged).

A configuration with no saved simulation of its own is judged in the wind, and from the rod, that all the file's
other saved simulations agree on, and said so (``others_note``): a copy of the pods example with its default's
simulation removed read a bare GO of calm air from 1 m where its four others flew in 2.24 m/s from 1.22 m. Where
they disagree, no one of them is this configuration's day: calm air (the rail flown), said so."""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

# Whose saved launch is judged (the messages' subject; "this configuration" as commands.common.THIS_CONFIGURATION,
# which fly --all-configs names for each)
THIS = "OpenRocket's saved simulation of this configuration"
OTHERS = "OpenRocket's saved simulations of the file's other configurations"   # (this one's none: others_note)


def _ork(design) -> bool:
    return design is not None and Path(design).suffix.lower() == ".ork"


def launch_of(design, config) -> dict:
    """``stored_launch``'s wind and rods of ``config``, or, with no saved simulation of its own, the ones all the
    file's others agree on (none where they differ); ``whose``: THIS or OTHERS, and ``others`` as stored_launch's.
    (Read once per file as it is on disk: an analyze asks it some eight times, each a parse of the file, 15 ms for
    the pods example.)"""
    found = os.stat(design)
    return _launch_of(os.fspath(design), found.st_mtime_ns, found.st_size, config)


@lru_cache(maxsize=16)
def _launch_of(design: str, _mtime_ns: int, _size: int, config) -> dict:
    from .inputs.ork.load import stored_launch
    launch = stored_launch(design, config)
    others = launch["others"]
    if others is None:
        return {"wind": launch["wind"], "rods": launch["rods"], "whose": THIS, "others": None,
                "unread": launch["unread"]}
    return {"wind": others["wind"], "rods": [] if others["rod"] is None else [("", others["rod"])],
            "whose": OTHERS, "others": others, "unread": []}


def whose(design, config) -> str:
    """Whose saved launch ``saved_wind`` and ``saved_rod`` judge ``config``'s in: THIS or OTHERS."""
    return launch_of(design, config)["whose"] if _ork(design) else THIS


def saved_wind(design, config, flies: bool, wind_text) -> tuple[float, float] | None:
    """(m/s, turbulence intensity) of the wind OpenRocket's saved simulations of ``config`` flew in, the strongest
    where they differ (ork.load.stored_launch), or with none of its own the one the file's others agree on
    (``launch_of``), for an .ork that flies whole and no --wind given; None otherwise or in calm air."""
    if not flies or wind_text is not None or not _ork(design):
        return None
    wind = launch_of(design, config)["wind"]
    return wind if wind is not None and wind[0] >= 0.05 else None   # (under 0.05 m/s said as 0.0: calm)


def others_note(design, config, rail: float | None) -> str | None:
    """For a configuration with no saved simulation of its own, the sentence saying what the file's others flew
    in and what, with no --wind (--rail) given, it is judged in therefore; None where it has its own or the file
    none. ``rail``: the rail flown, None where --rail gave it (judged from alone)."""
    others = launch_of(design, config)["others"] if _ork(design) else None
    if others is None or not (others["winds"] or others["rods"]):
        return None
    from .saved_rod import SHORTER
    winds, rods = others["winds"], others["rods"]
    flew = [f"in {' and '.join('calm air' if w[0] < 0.05 else f'{w[0]:.3g} m/s' for w in winds)}" if winds else "",
            f"from {'a ' if len(rods) == 1 else ''}{' and '.join(f'{r:.3g} m' for r in rods)} "
            f"rod{'s' if len(rods) > 1 else ''}" if rods else ""]
    flew = " ".join(filter(None, flew))
    said = [f"No saved OpenRocket simulation of this configuration; the file's others flew {flew}"]
    if others["wind"] is not None and others["wind"][0] >= 0.05:   # (where they disagree: with_split_warning)
        said.append("judged in that wind too where no --wind is given")
    if len(rods) == 1 and rail is not None and rods[0] < (1 - SHORTER) * rail:
        said.append(f"judged from that rod too, no --rail given (here the rail is {rail:.3g} m)")
    elif len(rods) == 1 and rail is not None and rods[0] > (1 + SHORTER) * rail:
        said.append(f"here the rail is {rail:.3g} m (--rail \"{rods[0]:.4g} m\" for theirs)")
    return "; ".join(said)


def with_split_warning(result, design, config, wind_given: bool, rail_given: bool, rail: float):
    """``result`` with a ``saved_wind`` (``saved_rod``) warning where ``config`` has no saved simulation of its own
    and the file's others disagree on the wind (the rod), none given: no one of theirs is this configuration's
    day, so it is judged in calm air (from ``rail``), and said so beside the verdict; where it has its own, but none
    with a plausible wind (rod), likewise (``_with_unread_warnings``). Placed after the envelope's check."""
    from .analysis import changed
    from .checks import Check
    if not _ork(design):
        return result
    launch = launch_of(design, config)
    others = launch["others"]
    if others is None:
        return _with_unread_warnings(result, launch, wind_given, rail_given, rail)
    split = [(what, " and ".join(values)) for what, values, given in (
        ("wind", [f"{w[0]:.3g} m/s" for w in others["winds"]], wind_given),
        ("rod", [f"{r:.3g} m" for r in others["rods"]], rail_given)) if len(values) > 1 and not given]
    if not split:
        return result
    judged = " ".join(filter(None, ["in calm air" if split[0][0] == "wind" else "",
                                    f"from the {rail:.3g} m rail" if split[-1][0] == "rod" else ""]))
    options = " and ".join(f"--{'rail' if what == 'rod' else what}" for what, _ in split)
    message = (f"No saved OpenRocket simulation of this configuration, and the file's others disagree on the "
               f"{' and the '.join(f'{what} ({values})' for what, values in split)}: judged {judged}, "
               f"not in theirs; {options} {'give' if len(split) > 1 else 'gives'} the day's.")
    check = Check(f"saved_{split[0][0]}", "warn", "disagree", "one saved day", None, None, "", message)
    checks = list(result.checks)
    at = next((i + 1 for i, c in enumerate(checks) if c.name == "envelope"), len(checks))
    return changed(result, checks=tuple(checks[:at] + [check] + checks[at:]))


def _with_unread_warnings(result, launch: dict, wind_given: bool, rail_given: bool, rail: float):
    """``result`` with a ``saved_wind`` (``saved_rod``) warning where the configuration's saved simulations write
    their wind (rod) but none as a plausible one, none given: the 3D-printable example with its <windaverage> "x"
    or 500 read a bare GO of calm air, where its readable 2 m/s is NO-GO; said, with what is judged instead."""
    from . import limits
    from .analysis import changed
    from .checks import Check
    from .errors import printable
    added = []
    for what, given, judged, option, plausible in (
            ("wind", wind_given or launch["wind"] is not None, "in calm air, not in its wind", "--wind", "wind_speed"),
            ("rod", rail_given or bool(launch["rods"]), f"from the {rail:.3g} m rail, not from its rod", "--rail",
             "rail_length")):
        unread = [(name, text) for name, kind, text in launch["unread"] if kind == what]
        if given or not unread:
            continue
        name, text = unread[0]
        low, high = limits.RANGES[plausible].bounds
        unit = limits.RANGES[plausible].unit
        message = (f"OpenRocket's saved simulation '{printable(name, 60)}' of this configuration stores its {what} as "
                   f"'{printable(text, 30)}', no {what} of {low:g}–{high:g} {unit}: judged {judged}; {option} gives "
                   "the day's.")
        added.append(Check(f"saved_{what}", "warn", "unread", f"{low:g}–{high:g} {unit}", None, None, "", message))
    if not added:
        return result
    checks = list(result.checks)
    at = next((i + 1 for i, c in enumerate(checks) if c.name == "envelope"), len(checks))
    return changed(result, checks=tuple(checks[:at] + added + checks[at:]))


def day_of(speed: float, turbulence: float, day: dict) -> tuple[str, dict]:
    """(--wind as typed, the day options) of the saved wind: its speed and turbulence as --wind and --turbulence
    read them (at 10 m on the power-law profile), the user's other day options kept. Not OpenRocket's own "average"
    wind, the same at every height (stored_flight.py): on that profile the envelope's check against the code's 20
    mph is made at the rail's top, and the two-stage example failed it for the profile, not for its 2 m/s."""
    return f"{speed:.4g} m/s", {**day, "turbulence_text": f"{100 * turbulence:.3g} %"}


def as_read(speed: float, turbulence: float) -> tuple[float, float]:
    """(m/s, intensity) of the saved wind as analyze reads its ``day_of`` text: 2.235 m/s for the pods' 2.2352."""
    from . import units
    from .inputs.design.launch import turbulence_fraction
    wind, day = day_of(speed, turbulence, {})
    typed = units.parse(wind, "speed", "m/s")
    return typed, turbulence_fraction(day["turbulence_text"], "", "--turbulence", typed)


def options_text(speed: float, turbulence: float) -> str:
    """The options that judge it in that wind, as typed."""
    wind, day = day_of(speed, turbulence, {})
    return f'--wind "{wind}"' + (f' --turbulence "{day["turbulence_text"]}"' if turbulence > 0 else "")


def with_saved_wind(result, windy, speed: float, turbulence: float, saved_by: str = THIS):
    """``result`` (its calm air's) with the ``saved_wind`` failure, and so no-go, where ``windy``, the same analysis
    in the saved wind, is no-go and ``result`` is not; ``result`` itself otherwise. Placed after the envelope's
    check. ``saved_by``: whose wind it is (``whose``)."""
    from .analysis import changed
    from .checks import Check
    from .ready_line import headline
    if windy.ready != "no-go" or result.ready == "no-go":
        return result
    failed = [c for c in windy.checks if c.status == "fail"]
    flown = next((c for c in windy.checks if c.name == "margin_in_wind"), None)
    lead = flown if flown is not None and flown.status == "fail" else next(iter(failed), None)
    air = f"{speed:.3g} m/s" + (f", turbulence {100 * turbulence:.0f} %" if turbulence > 0 else "")
    others = [c.name for c in failed if c is not lead]
    also = f"; {' and '.join(others)} {'fails' if len(others) == 1 else 'fail'} too" if others else ""
    if lead is None:   # (no-go without a failure: none is made so; its reason then)
        there = f"{headline(windy)}{also}"
    elif lead is flown:
        there = f"margin {flown.value} there ({flown.limit} required{also})"
    else:
        there = f"{lead.name} fails there: {lead.message.rstrip('.')}{also}"
    message = (f"Judged in the wind of {saved_by} ({air}), no --wind "
               f"given: {there}. In calm air {result.ready.upper()}: --wind 0 judges calm air alone, --wind the "
               "day's wind.")
    if lead is flown:
        check = Check("saved_wind", "fail", flown.value, f"{flown.limit} in {speed:.3g} m/s", flown.number,
                      flown.bound, flown.unit, message)
    else:
        check = Check("saved_wind", "fail", "no-go", f"go in {speed:.3g} m/s", None, None, "", message)
    checks = list(result.checks)
    at = next((i + 1 for i, c in enumerate(checks) if c.name == "envelope"), len(checks))
    return changed(result, checks=tuple(checks[:at] + [check] + checks[at:]), ready="no-go")
