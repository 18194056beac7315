"""An .ork's own launch rod: where OpenRocket's saved simulations of the configuration launched from a rod shorter
than the rail flown (no --rail given: 1 m), the rocket is judged from that rod too. The simple rocket saved with a
0.3 m rod read a bare GO from the 1 m default (15.8 m/s off the rail), with one line below the table naming the rod;
from its own rod it leaves at 4.6 m/s and is NO-GO. A rod the designer typed into OpenRocket is the club's
hardware, as likely the launch day's as the wind its simulation flew in (saved_wind.py): a ``saved_rod`` failure,
and so no-go, which the ready line gives, says so with the options that judge it from the rail alone. A longer
saved rod only helps, and stays the note it was (commands/common.ork_launch_notes). A --rail given is the launch
the user judges: from it alone, the shorter saved rod said in a note (ork_launch_notes), not a warning."""
from __future__ import annotations

from pathlib import Path

from .saved_wind import THIS

# A saved rod this much shorter than the rail flown is another launch (ork_launch_notes' 5 %: a 40 in rod is 1 m)
SHORTER = 0.05


def saved_rod(design, config, flies: bool, rail_given: bool, rail: float) -> float | None:
    """The shortest rod (m) OpenRocket's saved simulations of ``config`` launched from (ork.load.stored_launch), for
    an .ork that flies whole with no rail given, where it is shorter than the ``rail`` flown; None otherwise."""
    if not flies or rail_given or design is None or Path(design).suffix.lower() != ".ork":
        return None
    from .saved_wind import launch_of   # (with none of its own, the rod the file's others agree on)
    rod = min((value for _, value in launch_of(design, config)["rods"]), default=None)
    return rod if rod is not None and rod < (1 - SHORTER) * rail else None


def with_saved_rod(result, short, rod: float, rail: float, wind_options: str = "", saved_by: str = THIS):
    """``result`` (from the ``rail`` flown) with the ``saved_rod`` failure, and so no-go, where ``short``, the
    same analysis from the saved ``rod`` (in the saved wind too where there is one: ``wind_options``, as typed), is
    no-go and ``result`` is not; ``result`` itself otherwise. Placed after the envelope's check, with the saved
    wind's. ``saved_by``: whose rod it is (saved_wind.whose)."""
    from .analysis import changed
    from .checks import Check
    from .ready_line import headline
    if short.ready != "no-go" or result.ready == "no-go":
        return result
    failed = [c for c in short.checks if c.status == "fail"]
    others = [c.name for c in failed[1:]]
    also = f"; {' and '.join(others)} {'fails' if len(others) == 1 else 'fail'} too" if others else ""
    there = f"{failed[0].name} fails there: {failed[0].message.rstrip('.')}{also}" if failed else headline(short)
    message = (f"Judged from the {rod:.3g} m rod of {saved_by}"
               f"{' (in its wind)' if wind_options else ''}, no --rail given: {there}. From a {rail:.3g} m rail "
               f"{result.ready.upper()}: --rail \"{rail:.4g} m\" judges it from that rail alone.")
    check = Check("saved_rod", "fail", "no-go", f"go from a {rod:.3g} m rod", None, None, "", message)
    checks = list(result.checks)
    at = max((i + 1 for i, c in enumerate(checks) if c.name in ("saved_wind", "envelope")), default=len(checks))
    return changed(result, checks=tuple(checks[:at] + [check] + checks[at:]), ready="no-go")
