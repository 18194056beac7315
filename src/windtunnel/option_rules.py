"""What the commands' options and the Python API's arguments take, as data both read: the commands build their click
types from it (commands/), the API holds its arguments to it (api_args), in the same words, so neither layer depends on
the other. The ranges of physical quantities are limits.RANGES'; these are the options' own (a paper, a frame rate,
a count) and the click ranges of those quantities that an option holds as click does (--delay, --cdc, …)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Integral, Real

from .errors import InputError
from .limits import RANGES


@dataclass(frozen=True)
class Span:
    """Numbers from ``low`` to ``high`` (None: no bound), ``low`` itself excluded where ``low_open``, whole numbers
    only where ``whole``."""
    low: float | None
    high: float | None
    low_open: bool = False
    whole: bool = False

    @property
    def click(self) -> dict:
        """The keyword arguments of click's FloatRange or IntRange for it (commands/)."""
        return {"min": self.low, "max": self.high, **({"min_open": True} if self.low_open else {})}

    def check(self, value, field: str):
        """``value`` if it is a number inside the span (a whole one where ``whole``: 99.7 is not cut to 99), else an
        ``InputError`` naming ``field`` in the command line's words for its option (click's: one refusal, whether
        typed or called); a string is refused, not read (the API is in SI), as a bool is."""
        if isinstance(value, bool) or not isinstance(value, Real):
            raise InputError("", field, f"expected {'a whole number' if self.whole else 'a number'}, got "
                                        f"{value!r}"[:200])
        if self.whole and not isinstance(value, Integral):
            raise InputError("", field, f"expected a whole number, got {value!r}")
        if not math.isfinite(value):
            raise InputError("", field, f"{value!r} is not a finite number.")
        number = int(value) if self.whole else float(value)
        if (self.low is None or (number > self.low if self.low_open else number >= self.low)) and \
                (self.high is None or number <= self.high):
            return number
        raise InputError("", field, f"{number} is not in the range {self._described()}.")

    def _described(self) -> str:
        """The span as click's ranges say it in --help and their refusals ("0.0<x<=90.0", "x>=0")."""
        low = "<" if self.low_open else "<="
        if self.high is None:
            return f"x{'>' if self.low_open else '>='}{self.low}"
        return f"x<={self.high}" if self.low is None else f"{self.low}{low}x<={self.high}"


# (each bound written as its option wrote it, an int or a float: click's --help and refusals show it so)
# the options' choices, by option name; a paper's in any case ("A4")
CHOICES = {"paper": ("a4", "letter"), "method": ("rigid", "point", "memo"), "eject": ("delay", "apogee", "none"),
           "axis": ("x", "y", "z"), "nose": ("+", "-"), "length_unit": ("mm", "cm", "m", "in", "ft")}
ANY_CASE = ("paper",)

SPANS = {
    "min_margin": Span(0.0, 10.0),         # cal: the required margin
    "max_margin": Span(0.0, 20.0),         # cal: above it a rocket is overstable
    "release": Span(0.0, 90.0, low_open=True),   # degrees: pivot --low and --high, demo --from
    "demo_duration": Span(0, 120, low_open=True),   # s
    "demo_fps": Span(1, 60),
    "demo_dpi": Span(30, 300, whole=True),
    "pivots": Span(2, 100000, whole=True),   # a count, spread nose to tail
    "flight_dt": Span(1e-4, 0.1),          # s: the memo method's fixed step
    "seed": Span(0, None, whole=True),     # of the gusts
    "stage": Span(1, None, whole=True),    # counted from the nose
    "infill": Span(0, 100),                # %
    # the options whose click range is a physical quantity's (limits.RANGES): its bounds, its option's words
    **{name: Span(*RANGES[name].bounds) for name in ("delay", "crossflow_cd", "crossflow_eta", "fin_cn90")},
}


def choice(name: str, value, field: str) -> str:
    """``value`` as one of ``CHOICES[name]`` (a mesh's length unit spelled out too, "inches"), else an InputError
    naming ``field``."""
    choices = CHOICES[name]
    said = ", ".join(repr(c) for c in choices)
    if not isinstance(value, str):
        raise InputError("", field, f"expected one of {said}, got {value!r}"[:200])
    if name == "length_unit":
        from . import units
        try:
            value = units.unit_name(value, "length")
        except units.UnitError:
            pass   # (refused below, with the choices)
    found = next((c for c in choices if c == value or name in ANY_CASE and c == value.lower()), None)
    if found is None:
        raise InputError("", field, f"{value!r} is not one of {said}."[:200])
    return found
