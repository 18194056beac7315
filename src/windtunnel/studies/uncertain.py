"""The uncertainties of a dispersion, as typed: ``"4 m/s±2"``, ``"270±30"``, ``"±2%"``, ``"±3 mm"``.

Each is a normal distribution with the ± as one standard deviation (1σ) about the nominal value. What
cannot be negative stays physical: the wind speed is a normal truncated at 0 (a draw below 0 is drawn
again), a factor (mass, C_D, impulse) likewise at 0.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .. import limits, units
from ..errors import InputError

_PM = re.compile(r"\s*(?:±|\+/-|\+-)\s*")
_DEGREES = re.compile(r"\s*(?:°|deg|degrees?)\s*$", re.IGNORECASE)   # an angle's unit, which it is in anyway


@dataclass(frozen=True)
class Normal:
    """A nominal value and its 1σ, SI (a factor's nominal is 1, its σ a fraction)."""
    nominal: float
    sigma: float = 0.0

    def to_dict(self) -> dict:
        return {"distribution": "normal", "nominal": self.nominal, "sigma": self.sigma}


def _split(text: str, option: str) -> tuple[str, str | None]:
    parts = _PM.split(text.strip())
    if len(parts) > 2 or (len(parts) == 2 and not parts[1]):
        raise InputError("", option, f"{text!r} is not a value ± its spread (such as \"4 m/s±2\")")
    return parts[0], parts[1] if len(parts) == 2 else None


def quantity(text: str, option: str, kind: str | None, default_unit: str, nominal_range: str,
             sigma_range: str, default: float = 0.0, length_unit: str | None = None) -> Normal:
    """``"4 m/s±2"`` (the spread in the nominal's unit unless it names its own), ``"4±2 mph"`` (a unit written once, at
    the end, is both numbers'), ``"4 m/s"`` (no spread), ``"±3 mm"`` (the nominal ``default``: 0 for a shift); ``kind``
    None: plain numbers (degrees), as typed; ``"bearing"``: a direction, its nominal a number or a compass point
    ("W±30"). A bare wind is asked for its unit as the design reader asks it, by the design's ``length_unit``."""
    head, spread = _split(text, option)
    unit = None
    try:
        if kind in (None, "bearing"):   # degrees as typed, the spread too
            degrees = _DEGREES.sub("", head)
            nominal = default if not head else units.bearing(degrees) if kind else float(degrees)
            sigma = 0.0 if spread is None else float(_DEGREES.sub("", spread))
        else:
            sigma = 0.0 if spread is None else units.parse(spread, kind, _unit_of(head) or default_unit)
            # "4±2 mph" is 4 mph ± 2 mph: a bare nominal takes the spread's unit (read in the default, it was 4 m/s)
            unit = _unit_of(head) or (_unit_of(spread) if spread else None)
            nominal = default if not head else units.parse(head, kind, unit or default_unit)
    except units.UnitError as exc:
        raise InputError("", option, f"{text!r}: {exc}") from None
    except ValueError:
        example = "270±30" if kind else "5±1"
        raise InputError("", option, f"{text!r} is not a number ± its spread (such as \"{example}\")") from None
    if head:
        if nominal_range == "wind_speed" and unit is None:   # "20±5": 20 m/s, or 20 mph without its unit?
            limits.check_bare_wind(head, nominal, "", option, length_unit)
        (limits.check_bearing if kind == "bearing" else limits.check)(nominal_range, nominal, "", option)
    return Normal(nominal, limits.check(sigma_range, sigma, "", f"{option} (its ±)"))


def _unit_of(text: str) -> str | None:
    """The unit written in a quantity ("mph" of "4 mph"), None for a bare number (or no quantity: ``parse`` says
    what is wrong with it)."""
    match = units._QUANTITY.match(text)
    return match.group(2) if match else None


def spread_text(text: str) -> str | None:
    """The spread of ``text`` as typed ("3 in" of "±3 in"), None without one."""
    parts = _PM.split(text.strip())
    return parts[1] if len(parts) == 2 else None


def bare_fraction(text: str) -> str | None:
    """The spread of ``text`` when it is a bare number below 1 that ``fraction`` reads as a fraction ("0.1" of
    "±0.1": 10 %), else None: meant as 0.1 %, it would be 100× too wide, so the reading is said."""
    parts = _PM.split(text.strip())
    spread = parts[-1] if len(parts) == 2 and not parts[0] else ""
    try:
        return spread if not spread.endswith("%") and 0 < float(spread) < 1 else None
    except ValueError:
        return None


def bare_fraction_warning(option: str, spread: str) -> str:
    """The warning on a bare spread read as a fraction (``bare_fraction``)."""
    from ..units import fraction_said
    return fraction_said(option, spread, float(spread), "±")[1]


def fraction(text: str, option: str) -> Normal:
    """``"±2%"`` or ``"±0.02"``: a factor 1 ± σ (a bare spread of 1 or more is read as a percentage)."""
    head, spread = _split(text, option)
    if head or spread is None:   # "10%" without its ±: the spread meant, said ("2 ± 1%" has a nominal: none here)
        given = head.strip() if spread is None else ""
        meant = f': write "±{given}"' if given.rstrip("%").strip().replace(".", "", 1).isdigit() else ""
        raise InputError("", option, f"{text!r} is not a relative spread such as \"±2%\"{meant}")
    try:
        value = float(spread[:-1]) / 100.0 if spread.endswith("%") else float(spread)
    except ValueError:
        advice = units.comma_advice(spread.rstrip("%").strip())   # "±10,5%": a decimal comma
        raise InputError("", option, f"{text!r} is not a relative spread such as \"±2%\""
                         + (f": {advice}" if advice else "")) from None
    # a bare spread of 1 or more is a percentage ("±1" is 1 %: a 1σ of 100 % is no tolerance), below 1 a fraction
    bare, typed = not spread.endswith("%"), value
    value = value / 100.0 if bare and typed >= 1 else value
    try:
        limits.check("dispersion_fraction", 100.0 * value, "", option)   # in percent, as it is typed
    except InputError as exc:
        if bare and typed < 1:   # "±0.5" meant as half a percent?
            raise InputError("", option, f"{exc.message}: a bare {spread} is the fraction {spread}; write "
                                         f"±{spread}% for {spread} %") from None
        raise
    return Normal(1.0, value)
