"""Units at the edges: ``"24.8 mm"``, ``"1 in"``, ``"12 g"`` → SI, and SI → display.

Inside windtunnel every length is in metres and every mass in kilograms.
"""
from __future__ import annotations

import difflib
import math
import re

LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}
MASS = {"kg": 1.0, "g": 0.001, "oz": 0.028349523125, "lb": 0.45359237}
DENSITY = {"kg/m3": 1.0, "kg/m^3": 1.0, "g/cm3": 1000.0, "g/cm^3": 1000.0,
           "lb/ft3": 0.45359237 / 0.3048 ** 3, "lb/in3": 0.45359237 / 0.0254 ** 3}
ANGLE = {"deg": 1.0, "°": 1.0, "rad": 180.0 / math.pi}   # in degrees, as every angle is read


def radian_end(stop: float) -> bool:
    """Whether an angle range's end reads as radians: π/2, π or 2π to 3 digits (1.5708 typed for 90°)."""
    return f"{abs(stop):.3g}" in {f"{c:.3g}" for c in (math.pi / 2, math.pi, 2 * math.pi)}


def bare_radians(bare: float, upto: float) -> bool:
    """Whether one angle typed bare in degrees reads as radians: a fraction, not a whole number, in (0, ``upto``]
    (``upto``: π/2 for a release angle, 2π for a fin roll): no pivot is released, no fin set rolled, by a
    fraction of a degree or two, while π/12 = 0.2618 and π/2 = 1.5708 are the radians of the memo's 15° and 90°."""
    return 0 < round(abs(bare), 3) <= round(upto, 3) and bare != round(bare)   # (1.5708 typed for π/2)


def reads_as_radians(start: float, stop: float, step: float) -> bool:
    """Whether an angle range given in degrees may read as radians, to warn of: its end is one (``radian_end``), or
    the whole range lies within 2π on a step under 0.1 (few degree grids are so fine; a 0–0.5° cant study is)."""
    fine = 0 < max(abs(start), abs(stop)) <= 2 * math.pi and 0 < abs(step) < 0.1
    return radian_end(stop) or fine


SPEED = {"m/s": 1.0, "km/h": 1.0 / 3.6, "mph": 0.44704, "kn": 1852.0 / 3600.0, "ft/s": 0.3048}
TIME = {"s": 1.0, "ms": 0.001, "min": 60.0}   # a motor's delay, a device's deployment delay: "5 s" as natural as 5
# A height above sea level or the ground (a site's altitude, a main's deployment): a length, or in the units only such
# heights are given in, km and the international mile (1609.344 m exactly) — never a part's size
HEIGHT = {**LENGTH, "km": 1000.0, "mi": 1609.344}
KINDS = {"length": LENGTH, "mass": MASS, "density": DENSITY, "angle": ANGLE, "speed": SPEED, "time": TIME,
         "height": HEIGHT}
EXAMPLES = {"length": "24.8 mm", "mass": "45 g", "density": "1240 kg/m3", "angle": "35 deg", "speed": "5 m/s",
            "time": "5 s", "height": "1500 m"}
# What people also type for those units ("36 inches", '36"', "8'" for a rail, "5 knots"), read as the unit itself.
# Inch and foot marks as word processors and keyboards give them too: the double prime ″, curly quotes ” “, two
# apostrophes '' for an inch; the prime ′ and the curly ’ for a foot.
ALIASES = {"inch": "in", "inches": "in", '"': "in", "'": "ft", "″": "in", "”": "in", "“": "in", "''": "in",
           "′′": "in", "′": "ft", "’": "ft", "foot": "ft", "feet": "ft", "meter": "m", "meters": "m",
           "metre": "m", "metres": "m", "millimeter": "mm", "millimeters": "mm", "millimetre": "mm",
           "millimetres": "mm", "centimeter": "cm", "centimeters": "cm", "centimetre": "cm", "centimetres": "cm",
           "gram": "g", "grams": "g", "kilo": "kg", "kilos": "kg", "kilogram": "kg", "kilograms": "kg",
           "ounce": "oz", "ounces": "oz", "lbs": "lb",
           "pound": "lb", "pounds": "lb", "knot": "kn", "knots": "kn", "kt": "kn", "kts": "kn", "kph": "km/h",
           "kmh": "km/h", "mps": "m/s", "fps": "ft/s", "kg/m³": "kg/m3", "g/cm³": "g/cm3", "g/cc": "g/cm3",
           "g/ml": "g/cm3", "lb/ft³": "lb/ft3", "lb/in³": "lb/in3", "degrees": "deg", "degree": "deg",
           "radian": "rad", "radians": "rad", "sec": "s", "secs": "s",
           "seconds": "s", "second": "s", "msec": "ms", "millisecond": "ms", "milliseconds": "ms", "mins": "min",
           "minute": "min", "minutes": "min", "kilometre": "km", "kilometres": "km", "kilometer": "km",
           "kilometers": "km", "mile": "mi", "miles": "mi",
           # everyday spellings refused before ("10 km/hr", "5 m/sec", "36 in.", "10º" on a Spanish keyboard)
           "km/hr": "km/h", "km/hour": "km/h", "kmph": "km/h", "m/sec": "m/s", "m s^-1": "m/s", "m s-1": "m/s",
           "m·s⁻¹": "m/s", "m s⁻¹": "m/s", "ms^-1": "m/s", "ms-1": "m/s", "ft/sec": "ft/s", "mi/h": "mph",
           "mi/hr": "mph", "in.": "in", "ft.": "ft", "oz.": "oz", "lb.": "lb", "lbs.": "lb", "º": "°", "deg.": "deg",
           "degs": "deg"}
# Units are read in any case ("10 MPH", "5 M/S", "24.8 MM": each unit's symbols are unlike in lower case), but for a
# capital letter alone that is another symbol: M is mega (and the nautical mile), G giga (and g, an acceleration):
# "3 M" and "45 G" are refused, not read as metres and grams.
CASE_KEPT = {"M": "mega, or the nautical mile", "G": "giga, or g the acceleration"}
_FOLDED = {unit.lower(): unit for table in KINDS.values() for unit in table}

# The 16 points of the compass, clockwise from north: a wind "from W" blows from 270°.
COMPASS = {point: 22.5 * i for i, point in enumerate(("N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE", "S", "SSW",
                                                       "SW", "WSW", "W", "WNW", "NW", "NNW"))}

_SPELLED = {"NORTH": "N", "EAST": "E", "SOUTH": "S", "WEST": "W", "NORTHEAST": "NE", "SOUTHEAST": "SE",
            "SOUTHWEST": "SW", "NORTHWEST": "NW"}

_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([^\s\d].*?)?\s*$")


# A fraction as kit instructions and hobby shops write one: "1/8 in", '3/16"', a whole number before it after a space
# or a hyphen ("1 1/2 in", "1-1/2 in"); whole numbers only. "1 - 1/2" (a sum?) and "1.5/2" are refused, not guessed.
_FRACTION = re.compile(r"^\s*([-+]?)(?:(\d+)(?:\s+|-))?(\d+)\s*/\s*(\d+)\s*([^\s\d/].*?)?\s*$")
_SLASHED = re.compile(r"^\s*[-+]?[\d.\s-]*/")   # a slash in the number ("5 m/s" has its slash in the unit)
# Default units a bare fraction is not meant in: "1/8" in a file of mm is 1/8 in, not 0.125 mm (fractions are of
# inches and ounces), so its unit is asked for.
_NO_FRACTIONS = {"m", "cm", "mm", "kg", "g"}
FRACTION_UNIT = {"length": "in", "mass": "oz"}
# The fractions of one character a word processor or a phone writes ("⅛ in", "7½ in"; U+2044, the fraction slash,
# in "1⁄8"): read as the ASCII fractions they are ("1/8 in", "7 1/2 in").
_VULGAR = {"½": "1/2", "⅓": "1/3", "⅔": "2/3", "¼": "1/4", "¾": "3/4", "⅕": "1/5", "⅖": "2/5", "⅗": "3/5", "⅘": "4/5",
           "⅙": "1/6", "⅚": "5/6", "⅛": "1/8", "⅜": "3/8", "⅝": "5/8", "⅞": "7/8"}
_ONE_CHARACTER = re.compile(r"(?:(?<=\d)[ -])?([" + "".join(_VULGAR) + "])")   # "7½", "7 ½" and "7-½" alike


def _ascii_fractions(value: str) -> str:
    """``value`` with its one-character fractions written as ASCII ones (``_VULGAR``): "7½ in" → "7 1/2 in"."""
    typed = value.replace("\u2044", "/")
    return _ONE_CHARACTER.sub(lambda m: (" " if typed[:m.start()][-1:].isdigit() else "") + _VULGAR[m[1]], typed)

_DECIMAL_COMMA = re.compile(r"[-+]?\d*,\d+(?:[eE][-+]?\d+)?")
# A comma that may group thousands: "1,000", "12,500" (a decimal comma too?), "1,000,000", "1,000.5" (surely).
_MAYBE_THOUSANDS = re.compile(r"[-+]?[1-9]\d{0,2},\d{3}")
_THOUSANDS = re.compile(r"[-+]?[1-9]\d{0,2}(?:,\d{3}){2,}(?:\.\d+)?|[-+]?[1-9]\d{0,2},\d{3}\.\d+")
# The European way round: points between the thousands, a decimal comma ("1.000,5").
_POINT_THOUSANDS = re.compile(r"[-+]?[1-9]\d{0,2}(?:\.\d{3})+,\d+")
_COMMA_NUMBER = re.compile(r"[-+]?[\d.]*\d,[\d.,]*\d(?:[eE][-+]?\d+)?|[-+]?,\d+(?:[eE][-+]?\d+)?")


class UnitError(ValueError):
    """A value that is not a number with a known unit; the message says why."""


def with_decimal_point(word: str) -> str | None:
    """A number written with a decimal comma ("2,5", as German or French users write it) with a decimal
    point instead ("2.5", ",5" as "0.5"); None for any other word. Where a comma may also group thousands ("1,000" typed
    as a quantity: a thousand, or 1.000?) ``comma_advice`` asks instead; in a file of space-separated
    numbers (a RASP curve, an OBJ vertex) a comma is the decimal one."""
    if not _DECIMAL_COMMA.fullmatch(word):
        return None
    # ",5" as "0.5": TOML takes no ".5" (a float needs a digit before its point), and nobody misreads "0.5"
    return re.sub(r"^([-+]?),", r"\g<1>0,", word).replace(",", ".")


def typed_decimal(word: str) -> str | None:
    """``with_decimal_point`` for a number a user typed, where a comma may group thousands: None for "1,000"."""
    return None if _MAYBE_THOUSANDS.fullmatch(word) else with_decimal_point(word)


def comma_advice(word: str) -> str | None:
    """What to write for a number typed with a comma (None: ``word`` is no such number). A decimal comma
    ("1,5") is read back with a point; thousands separators ("1,000,000", "1.000,5") are taken out; a lone
    group of three ("1,000") is either, so the sentence asks rather than guesses (never 1.0 nor 1000 unseen)."""
    dotted = typed_decimal(word)
    if dotted is not None:
        return f"write {dotted} (a decimal point, not a comma)"
    if _POINT_THOUSANDS.fullmatch(word):
        return (f"write {word.replace('.', '').replace(',', '.')} (a decimal point, no thousands separator)")
    if _THOUSANDS.fullmatch(word):
        return f"write {word.replace(',', '')} (no thousands separator)"
    if _MAYBE_THOUSANDS.fullmatch(word):
        return (f"write {word.replace(',', '')} if the comma groups thousands, or {word.replace(',', '.')} if it is "
                "a decimal comma")
    if _COMMA_NUMBER.fullmatch(word):
        return "write the number with one decimal point and no commas"
    return None


def refuse_decimal_comma(value: str) -> None:
    """A ``UnitError`` saying what to write if ``value`` starts with a number written with a comma (a
    decimal comma, or one grouping thousands)."""
    number = comma_number(value)
    if not number:
        return
    dotted = typed_decimal(number)
    if dotted is not None:
        shown = value.strip().replace(number, dotted, 1)
        raise UnitError(f"{value!r} is written with a decimal comma: write {shown!r} (a decimal point, "
                        "no thousands separator)")
    raise UnitError(f"{value!r} has a comma in its number: {comma_advice(number)}")


def comma_number(value: str) -> str | None:
    """The number written with a comma that ``value`` starts with, whole ("1,000.5" of "1,000.5 mm"), or None."""
    number = re.match(rf"\s*({_COMMA_NUMBER.pattern})(?![\d,.])", value)
    return number.group(1) if number else None


def bearing(value) -> float:
    """Degrees clockwise from north: a compass point ("W", "nne") or an angle as ``parse`` reads one (bare: °)."""
    point = value.strip().upper().replace("-", "").replace(" ", "") if isinstance(value, str) else ""
    point = _SPELLED.get(point, point)
    if point in COMPASS:
        return COMPASS[point]
    try:
        return parse(value, "angle", "deg")
    except UnitError:
        raise UnitError(f"{value!r} is not a direction: degrees clockwise from north (270: from the west) or a "
                        "compass point (W, NNE, …)") from None


def percent(raw) -> tuple[float, bool]:
    """A percentage as typed, --turbulence's and --infill's alike: (its number, whether it was written with the
    sign): "20%" and "20 %" are (20.0, True), a bare 20 or "20" (20.0, False); what a bare number means is the
    caller's. ValueError for anything else (true, [10], "20 pc")."""
    if isinstance(raw, str) and raw.strip().endswith("%"):
        return float(raw.strip()[:-1]), True
    if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
        raise ValueError(raw)
    return float(raw), False


def fraction_said(option: str, shown: str, fraction: float, sign: str = "") -> tuple[float, str]:
    """(the percentage, the warning) of a percentage option's bare number below 1, read as a fraction as every such
    option reads it (--turbulence 0.3 is 30 %, --infill 0.2 is 20 %: a slicer's and OpenRocket's way of writing it;
    dispersion's spread ±0.1 is ±10 %, ``sign`` "±"): the one wording of that reading, naming both it and the
    0.3 % it may have meant."""
    percent = float(f"{100 * fraction:.12g}")   # (0.2 × 100 is 20.000000000000004)
    return percent, (f"{option} {sign}{shown} is read as the fraction {sign}{percent:g} %; write {sign}{percent:g}% or "
                     f"{sign}{shown}% to say which")


def height_text(metres: float) -> str:
    """A height above the ground as shown, to 0.1 m: "10.1 m" for the 33 ft (10.0584 m) of an anemometer, "10 m"."""
    return f"{round(metres, 1):g} m"


def compass_text(degrees: float, turn: float = 360.0) -> str:
    """A bearing in whole degrees as shown: 359.6° reads 0°, not 360° (``turn`` 180 for an axis's direction)."""
    return f"{round(degrees) % turn:.0f}°"


def parse(value, kind: str, default_unit: str) -> float:
    """A number in ``default_unit`` or a string ``"<number> <unit>"``, converted to SI.

    >>> parse("1 in", "length", "m")
    0.0254
    """
    table = KINDS[kind]
    a = "an" if kind[0] in "aeiou" else "a"   # "an angle"
    if isinstance(value, bool):
        raise UnitError(f"expected {a} {kind}, got {value!r}")
    if isinstance(value, (int, float)):
        return _finite(float(value) * table[default_unit], value)
    if not isinstance(value, str):   # (its example of the kind: a mass as "45 g", never "24 mm")
        raise UnitError(f"expected {a} {kind} (a number or a string such as \"{EXAMPLES.get(kind, '24.8 mm')}\"), "
                        f"got {value!r}")
    number, written = _quantity(value, EXAMPLES[kind])
    if kind == "height":
        _refuse_point_thousands(value, default_unit)
    if written is None and "/" in _ascii_fractions(value) and default_unit in _NO_FRACTIONS:
        raise UnitError(f"{value!r} is a fraction with no unit, where a bare number is {default_unit}: give its "
                        f"unit (\"{value.strip()} {FRACTION_UNIT.get(kind, default_unit)}\")")
    unit = _canonical(written or default_unit)
    if unit not in table:
        raise UnitError(f"unknown {kind} unit {unit!r} in {value!r} (known: {', '.join(table)})"
                        f"{_case_kept(unit) or _unit_hint(unit, kind)}")
    return _finite(number * table[unit], value)


def _unit_hint(unit: str, kind: str) -> str:
    """What an unknown unit of ``kind`` most likely is: a unit of another quantity ("5 ft" for a wind: a length),
    or a slip of a letter from one of this kind's ("10 knts": knots); "" for neither."""
    if unit.strip() == "%":   # ("5 %" for a mass: a share of something, not the quantity)
        return f"; a percentage is no {kind}: give the {kind} itself (such as \"{EXAMPLES[kind]}\")"
    other = next((k for k, t in KINDS.items() if unit in t and k != kind), None)
    if other:   # (km for a length is a height's, and no slip of a letter: no hint)
        return "" if {other, kind} == {"length", "height"} else f"; {unit} is a unit of {other}, not of {kind}"
    near = nearest_unit(unit, kind) if unit.strip() else None
    # a slip of a letter only ("mhp" is no "mps", the one difflib names), and no quote mark for a letter ("5 g")
    close = near and _edits(unit.lower(), near) <= max(1, len(unit) // 3) and any(c.isalpha() for c in near)
    return f"; did you mean {near!r}?" if close else ""


# Points between groups of three, as German, Spanish or Italian write thousands ("1.400 m" for 1400 m), with no
# decimal part: a height above sea level or the ground is given to the metre or foot, not the millimetre (in km or
# miles three decimals are that metre).
_GROUPED_BY_POINTS = re.compile(r"\s*[-+]?[1-9]\d{0,2}(?:\.\d{3})+(?![\d.])")


def height_number(text: str) -> str:
    """A height's number as written out, with a zero added where its points would be asked about
    (``_refuse_point_thousands``): "3.048" (10 ft in m) → "3.0480", which reads back the same."""
    return f"{text}0" if _GROUPED_BY_POINTS.fullmatch(text) else text


def _refuse_point_thousands(value: str, default_unit: str) -> None:
    """A ``UnitError`` for a height whose number may group thousands with points ("1.400 m": 1.4 m, or 1400 m?),
    asked rather than read as 1.4 m: a site typed so flew at sea level, 7.7 % lower than at 1400 m."""
    grouped = _GROUPED_BY_POINTS.match(value)
    if not grouped:
        return
    digits, unit = grouped.group(0).strip(), _canonical(value[grouped.end():].strip() or default_unit)
    if unit not in ("m", "ft"):   # "1.524 km" is to the metre: a decimal point, never 1524 km
        return
    thousands = digits.replace(".", "")
    said = (f"{value.strip()!r} may group thousands with a point: write \"{thousands} {unit}\" for "
            f"{int(thousands):,} {unit}")
    if digits.count(".") == 1:   # one point may be a decimal one too ("1.524" kept as "1.5240")
        decimal = f"{float(digits):g}" if f"{float(digits):g}" != digits.lstrip("+") else f"{digits}0"
        said += f", or \"{decimal} {unit}\" if the point is a decimal one"
    raise UnitError(said)


def _case_kept(unit: str) -> str:
    """Why a capital read as no unit (``CASE_KEPT``) is not the lower-case one ("" for any other unit)."""
    return f"; {unit} is {CASE_KEPT[unit]}: write {unit.lower()!r}" if unit in CASE_KEPT else ""


def _finite(si: float, value) -> float:
    if not math.isfinite(si):
        raise UnitError(f"{value!r} is not a finite number")
    return si


def split(value, default_unit: str) -> tuple[float, str]:
    """(number, unit) of a quantity as written: ``"36"`` → (36.0, default_unit), ``"2 in"`` → (2.0, "in")."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value), default_unit
    number, unit = _quantity(str(value), EXAMPLES["length"])
    return number, _canonical(unit or default_unit)


# A minus a word processor or a web page writes ("−10 mm", U+2212, as motor designations' dashes are read): the
# minus sign before a digit (a sign or an exponent's), an en dash, small or full-width hyphen-minus as the sign alone
# ("10–20 mm" stays a range, refused)
_MINUS = re.compile(r"\u2212(?=[\d.])|^(\s*)[\u2013\ufe63\uff0d](?=[\d.])")


def _quantity(value: str, example: str) -> tuple[float, str | None]:
    """(number, the unit as written or None) of a quantity typed: a decimal ("0.125 in") or a fraction ("1/8 in",
    "1 1/2 in", "1-1/2 in"); anything else is a ``UnitError`` (``example``: a quantity of the kind to show)."""
    written, value = value, _MINUS.sub(lambda m: (m[1] or "") + "-", value)
    try:
        return _typed(value, example)
    except UnitError as exc:   # said of the value as written
        raise UnitError(str(exc).replace(repr(value), repr(written))) from None


# A length or a mass in two units, as a US kit's plans or a kitchen scale give one: feet and inches ("3 ft 2 in",
# `3' 2"`, "5 ft 6 1/2 in"), pounds and ounces ("1 lb 4 oz"): a whole number of the larger unit, then under one of it
# in the smaller, read as the sum in the smaller (38 in, 20 oz). Any other pair ("1 m 20 cm") is refused, not read.
_TWO_UNITS = re.compile(r"^\s*([-+]?)(\d+(?:\.\d+)?)(?![\d.eE])\s*([^\W\d_]+\.?|['′’\"″”“]{1,2})"   # 3 ft
                        r"\s*,?\s*(\d.*?)\s*$")   # 2 in
COMPOUND = {"ft": ("in", 12, "a foot"), "lb": ("oz", 16, "a pound")}   # the larger: (the smaller, how many, said)


def _two_units(value: str, example: str) -> tuple[float, str] | None:
    """``_quantity`` of a quantity written in two units (``_TWO_UNITS``), None for one written in one."""
    match = _TWO_UNITS.match(value)
    if not match:
        return None
    sign, big, big_unit, rest = match.groups()
    small, small_unit = _typed(rest, example)
    pair = COMPOUND.get(_canonical(big_unit))
    if pair is None or small_unit is None or _canonical(small_unit) != pair[0] or float(big) != int(float(big)):
        raise UnitError(f"{value!r} is two quantities: write it as one, in one unit (such as \"{example}\"; "
                        "feet and inches, \"3 ft 2 in\", and pounds and ounces, \"1 lb 4 oz\", are read)")
    unit, per, one = pair
    if not 0 <= small < per:
        raise UnitError(f"{value!r}: {small:g} {unit} is {one} or more: write \"{int(float(big)) + int(small // per)} "
                        f"{_canonical(big_unit)} {small % per:g} {unit}\" or \"{float(big) * per + small:g} {unit}\"")
    total = float(big) * per + small
    return (-total if sign == "-" else total), unit


def _typed(value: str, example: str) -> tuple[float, str | None]:
    """``_quantity`` of ``value`` with its minus as ASCII."""
    if "," in value:   # (a number written with a comma has one; most have none)
        refuse_decimal_comma(value)
    if (both := _two_units(value, example)) is not None:
        return both
    if _SLASHED.match(typed := _ascii_fractions(value)):
        return _fraction(typed, value)
    match = _QUANTITY.match(value)
    if not match:
        raise UnitError(f"{value!r} is not a number with a unit (such as \"{example}\")")
    return float(match.group(1)), match.group(2)


def _fraction(typed: str, value: str) -> tuple[float, str | None]:
    """``_quantity`` of a fraction: whole numbers over a whole number, after a whole number and a space or hyphen
    (``typed``: ``value`` with its one-character fractions in ASCII)."""
    match = _FRACTION.match(typed)
    if not match:
        raise UnitError(f"{value!r} is not a fraction windtunnel reads: write it with whole numbers (\"1/8 in\", "
                        "\"1 1/2 in\" or \"1-1/2 in\") or as a decimal (\"0.125 in\")")
    sign, whole, top, bottom, unit = match.groups()
    if int(bottom) == 0:
        raise UnitError(f"{value!r} divides by zero")
    number = int(whole or 0) + int(top) / int(bottom)
    return (-number if sign == "-" else number), unit


def unit_name(text: str, kind: str) -> str:
    """A unit written alone (a design file's ``units = { length = "inches" }``) → its name in the tables
    ("in"), the same spellings a quantity accepts; an unknown one is a ``UnitError`` listing the known."""
    unit = _canonical(text)
    if unit not in KINDS[kind]:
        near = nearest_unit(unit, kind) if unit.strip() else None   # (nothing typed is near the inch sign '"')
        hint = f"did you mean '{near}'? " if near else ""
        raise UnitError(f"unknown value {text!r} ({hint}choose from {', '.join(KINDS[kind])}, or spelled "
                        f"out: {_spellings(kind)})")
    return unit


# The unit a slip of one letter most likely meant, where two are as near ("mn": m or mm): the commoner first.
COMMON = {"length": ("mm", "in", "cm", "m", "ft"), "mass": ("g", "oz", "kg", "lb")}


def _edits(a: str, b: str) -> int:
    """Levenshtein distance (insertions, deletions, substitutions)."""
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, cb in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (ca != cb))
    return row[-1]


def nearest_unit(typed: str, kind: str) -> str | None:
    """The unit of ``kind`` (or a spelling of one) fewest edits from ``typed``, ties to one of its first letter, then
    to the commoner (``COMMON``): "mn" → "mm", where difflib's ratio named "m"; else difflib's nearest, or None."""
    names = list(KINDS[kind]) + [a for a, u in ALIASES.items() if u in KINDS[kind]]
    order = COMMON.get(kind, ())
    typed = typed.lower()

    def rank(name: str) -> tuple:
        unit = ALIASES.get(name, name)
        return (_edits(typed, name), name[:1] != typed[:1],       # ("cn": cm before in)
                order.index(unit) if unit in order else len(order),
                -difflib.SequenceMatcher(None, typed, name).ratio())     # ("inchs": inches before inch)
    best = min(names, key=rank)
    if _edits(typed, best) <= max(1, len(typed) // 3):
        return best
    near = difflib.get_close_matches(typed, names, n=1)   # a longer spelling's slip ("milimetres")
    return near[0] if near else None


def _spellings(kind: str) -> str:
    """One spelled-out name per unit of ``kind`` that has one ("inches, feet, metres, …"): the last in
    ``ALIASES``, which puts each unit's name to show (metres, millimetres, kilograms) after its other spellings."""
    spelled = {u: a for a, u in ALIASES.items() if u in KINDS[kind] and a.isalpha() and len(a) > 3}
    return ", ".join(spelled.values())


def _canonical(unit: str) -> str:
    """A unit as typed, in any case but ``CASE_KEPT``'s → its name in the tables ("inches" → "in", "MPH" → "mph");
    an unknown one as it is."""
    unit = unit.strip()
    if unit in CASE_KEPT:
        return unit
    folded = unit.lower()
    return ALIASES.get(folded) or _FOLDED.get(folded, unit)


canonical = _canonical   # (public: sweep --vary reads its values' units so, "35 degree" as "35 deg")


def plain(x: float, digits: int = 3) -> str:
    """``x`` to ``digits`` significant digits, no exponent, no trailing zeros: 1000 → "1,000", 0.4 → "0.4"."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    places = max(0, digits - 1 - math.floor(math.log10(abs(x))))
    text = f"{round(x, places):,.{places}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def mass_words(kg: float) -> str:
    """A mass as a sentence says it: grams under a kilogram, kilograms from one ("500 g", "11.3 g", "1 kg",
    "8.04 kg"; never "1e+03 g")."""
    return f"{plain(kg)} kg" if kg >= 1 else f"{plain(kg * 1000)} g"


def to(value_si: float, unit: str, kind: str = "length") -> float:
    """An SI value expressed in ``unit``."""
    return value_si / KINDS[kind][unit]
