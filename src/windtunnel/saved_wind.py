"""An .ork's own wind: where OpenRocket's saved simulation of the configuration flew in wind and the user stated
none, the rocket is judged in calm air and in that wind, the worse governing. The file is the one word on the day
the tool has, and calm air the least likely day: the pods example read "ready: GO" (of calm air) with its first
warning "NO-GO in the wind of OpenRocket's saved simulation (2.24 m/s)" and its envelope's "fly only in winds below
1.5 m/s", and an RSO may read the banner alone. A ``saved_wind`` failure, which the ready line gives, says so with
the margin there; ``--wind 0`` judges calm air alone, ``--wind`` the day's wind (the day stated, it is the one
judged)."""
from __future__ import annotations

from pathlib import Path


def saved_wind(design, config, flies: bool, wind_text) -> tuple[float, float] | None:
    """(m/s, turbulence intensity) of the wind OpenRocket's saved simulations of ``config`` flew in, the strongest
    where they differ (ork.load.stored_launch), for an .ork that flies whole and no --wind given; None otherwise or
    in calm air."""
    if not flies or wind_text is not None or design is None or Path(design).suffix.lower() != ".ork":
        return None
    from .inputs.ork.load import stored_launch
    wind = stored_launch(design, config)["wind"]
    return wind if wind is not None and wind[0] >= 0.05 else None   # (under 0.05 m/s said as 0.0: calm)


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


def with_saved_wind(result, windy, speed: float, turbulence: float):
    """``result`` (its calm air's) with the ``saved_wind`` failure, and so no-go, where ``windy``, the same analysis
    in the saved wind, is no-go and ``result`` is not; ``result`` itself otherwise. Placed after the envelope's
    check."""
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
    message = (f"Judged in the wind of OpenRocket's saved simulation of this configuration ({air}), no --wind "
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
