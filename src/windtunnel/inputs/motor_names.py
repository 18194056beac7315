"""What a person types for a motor, read as the designations the bundled library holds.

Makers print a motor's delay in several ways: Estes ``C6-5`` and ``1/2A3-4T`` (the T of a 13 mm motor after
the delay; thrustcurve.org files it as ``1/2A3T``), AeroTech ``G80-7T`` likewise and ``H128W-14A`` (A: an
adjustable delay, cut to the seconds wanted), ``-P`` plugged (no ejection charge). AeroTech's ``S``, ``M``
and ``L`` (short, medium, long) stand for seconds that differ from motor to motor, so they are not guessed.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

_SUFFIXED = re.compile(r"^(?P<base>.+?)-(?P<delay>\d+(?:\.\d+)?)(?P<suffix>[A-Z]{1,3})$", re.IGNORECASE)
_LETTER = re.compile(r"^(?P<base>.+?)-(?P<letter>[SML])$", re.IGNORECASE)
LETTERS = {"S": "short", "M": "medium", "L": "long"}


@dataclass(frozen=True)
class Reading:
    base: str               # the designation without its delay, as the library files it ("1/2A3T")
    delay: float | None     # seconds (None: none given, or plugged)
    plugged: bool = False


def readings(text: str, split) -> list[Reading]:
    """The ways to read ``text``, as written first ("C6-5": C6 and 5 s), then with a maker's letters after
    the delay put back on the designation ("1/2A3-4T": 1/2A3T, 4 s) or an adjustable delay's "A" dropped
    ("H128W-14A": H128W, 14 s). ``split``: ``motors.split_designation``."""
    text = text.strip()
    base, delay = split(text)
    out = [Reading(base, delay, plugged=text.upper().endswith("-P") and base.upper() != text.upper())]
    m = _SUFFIXED.match(text)
    if m:
        out.append(Reading(m["base"] + m["suffix"], float(m["delay"])))
        if m["suffix"].upper() == "A":
            out.append(Reading(m["base"], float(m["delay"])))
    return out


def delay_letter(text: str) -> tuple[str, str] | None:
    """(the designation, the word) for a delay given as AeroTech's letter ("H128W-M": H128W, "medium")."""
    m = _LETTER.match(text.strip())
    return (m["base"], LETTERS[m["letter"].upper()]) if m else None


def similar(base: str, bases) -> list[str]:
    """The library's designations that are ``base`` with letters after it (what a maker adds for a case or
    a propellant: "1/2A3" → 1/2A3T, "G80" → G80T), upper case, shortest first."""
    wanted = base.upper().replace(" ", "")
    return sorted((b for b in bases if b.startswith(wanted) and b[len(wanted):].isalpha()), key=len)
