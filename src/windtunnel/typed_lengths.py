"""A length the user typed ("221 mm"; bare, in the design's unit) read and held to where it can be: a measured CG or
a pivot inside the rocket. The commands' options and the Python API's arguments alike (commands.common, api_args)."""
from __future__ import annotations

import math

from . import units
from .errors import InputError


def parse_length(value: str | None, option: str, default_unit: str, plausible=None, readings=None,
                 prefer: float | None = None, kind: str = "length", first: str | None = None) -> float | None:
    """A CLI length such as "221 mm" (a bare number is in the design's own length unit).

    ``plausible`` (a ``limits.Range``): a value outside it is an error naming the reading among ``readings``
    (length units) that would fit, nearest ``prefer`` (m)
    (``--rail: 36 mm is not a launch rail or rod (300–10000 mm); did you mean "36 in"?``); ``first``: every reading
    that fits named, that unit's first (``limits.implausible_length``); ``kind`` "height" takes km and miles too
    (``units.HEIGHT``).
    """
    if value is None:
        return None
    try:
        si = units.parse(value, kind, default_unit)
        number, unit = units.split(value, default_unit)
    except units.UnitError as exc:
        raise InputError("", option, str(exc)) from None
    if not math.isfinite(si):
        raise InputError("", option, f"must be a finite length (got {value!r})")
    if plausible is not None and not plausible.low <= si <= plausible.high:
        from .limits import READINGS, implausible_length
        raise InputError("", option, implausible_length(number, unit, plausible, readings or READINGS, prefer, first))
    return si


def balance_point(value: str | None, option: str, rocket, fore: float = 0.1):
    """A measured CG (or a pivot, ``fore`` = 0) from the nose tip: plausible only inside the rocket, aft of
    ``fore`` of its length (no rocket balances on its nose tip); the hint prefers a reading near 60 %."""
    from .limits import Range, implausible_length
    length = f"{units.to(rocket.length, rocket.length_unit):.4g} {rocket.length_unit}"
    inside = Range(fore * rocket.length, rocket.length, "m", f"a point inside this {length} rocket")
    read_as = rocket.mesh.units_read_as if rocket.mesh is not None else None
    point = parse_length(value, option, rocket.length_unit)
    if read_as and point is not None and not inside.low <= point <= inside.high:
        # The mesh's unit (given or declared) is questioned: a point that fits another reading of the rocket
        # ("62 cm" for "62 mm" on a millimetre rocket read in cm) would lead further from the unit's fault.
        number, unit = units.split(value, rocket.length_unit)
        shown = rocket.length / units.LENGTH[rocket.length_unit] * units.LENGTH[read_as]
        raise InputError("", option, f"{implausible_length(number, unit, inside, readings=())}; but the rocket's "
                                     f"size reads as {read_as} ({shown:.3g} m), not {rocket.length_unit}: check the "
                                     f"units (--units {read_as}) first")
    return parse_length(value, option, rocket.length_unit, inside, prefer=0.6 * rocket.length)
