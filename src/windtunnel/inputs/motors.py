"""RASP .eng motor files (thrustcurve.org format) and the bundled motor library.

Header: ``designation diameter_mm length_mm delays propellant_kg total_kg maker``, then ``time thrust``
pairs ending at zero thrust; ``;`` starts a comment. A file may hold several motors.
"""
from __future__ import annotations

import math
import re
from dataclasses import replace
from functools import lru_cache
from importlib import resources
from pathlib import Path

from .. import limits, units
from ..errors import InputError
from ..sentences import article
from ..model import Motor
from .curve import cut_short, in_time_order, later_of_repeated_times, unclosed, without_zero_tail
from .delay_beside import adjustable_seconds, with_named_adjustable
from .delays import PLUGGED, delays_text, merged, none_listed_why, normalise_delays, placeholder, read_delays, \
    seconds, unlisted
from .files import is_number
from .stated_burn import drawn_to_certified

G0 = 9.80665    # m/s²: the standard gravity that turns N·s per kg into seconds of specific impulse

# Maker codes of RASP/RockSim files → one spelling per maker (thrustcurve.org's abbreviations; "EM" is Ellis
# Mountain, not Estes: its E12 is a 41 N·s class F motor, the Estes E12 about 30 N·s).
MAKERS = {
    "E": "Estes", "ES": "Estes", "ESTES": "Estes", "EM": "Ellis Mountain", "ELLIS": "Ellis Mountain",
    "AT": "AeroTech", "A": "AeroTech", "AEROTECH": "AeroTech", "AP": "Apogee", "APOGEE": "Apogee",
    "Q": "Quest", "QU": "Quest", "QUEST": "Quest", "CT": "Cesaroni", "CTI": "Cesaroni", "PR": "Cesaroni",
    "CSR": "Cesaroni",   # (TMT's 2002 test-stand files: thrustcurve.org's index names them Cesaroni Technology)
    "CESARONI": "Cesaroni", "LOKI": "Loki Research", "LR": "Loki Research", "KS": "Klima", "KLIMA": "Klima",
    "RATT": "RATT Works", "HY": "Hypertek", "HT": "Hypertek", "HYPERTEK": "Hypertek", "RR": "Roadrunner",
    "ROADRUNNER": "Roadrunner", "PML": "Public Missiles", "AMW": "Animal Motor Works",
    "ANIMAL MOTOR WORKS": "Animal Motor Works", "KBA": "Kosdon by AeroTech", "CE": "Contrail",
    "CONTRAIL": "Contrail", "SF": "WECO Feuerwerk", "WECO": "WECO Feuerwerk", "SCR": "Southern Cross Rocketry",
    "K": "Kosdon",   # (thrustcurve.org's AMW_J230.eng: "; Kosdon J230 RASP.ENG file", its maker field K)
}
_DELAY_SUFFIX = re.compile(r"^(?P<base>.+?)(?:-(?P<delay>\d+(?:\.\d+)?|P))?$", re.IGNORECASE)


def parse_eng(text: str, source: str = "", strict: bool = True, refused: list | None = None) -> list[Motor]:
    """All motors in a RASP file; raises InputError naming the line that is wrong.

    With ``strict=False`` (the bundled 884-motor database) a malformed motor is skipped instead, and
    (designation, InputError) added to ``refused`` when given: one whose values are refused, or one of whose
    curve lines is no 'time thrust' (its next header starts the next motor).
    """
    motors: list[Motor] = []
    header: list[str] | None = None
    points: list[tuple[float, float]] = []
    lines: list[int] = []      # the line of each point, for messages
    header_line = 0
    broken: InputError | None = None   # the current motor's first malformed curve line (strict=False)
    said: list[str] = []       # the comments of the motor being read: those above its header and before its points
    above: list[str] = []      # the comments since, above the next header

    def finish() -> None:
        if header is None:
            return
        try:
            if broken is not None:
                raise broken
            if not points:
                raise InputError(source, f"line {header_line}", f"motor {header[0]} has no thrust points")
            motors.append(_make_motor(header, points, lines, source, header_line, " ".join(said)))
        except InputError as exc:
            if strict:
                raise
            if refused is not None:
                refused.append((header[0], exc))

    for number, raw in enumerate(text.splitlines(), start=1):
        line, _, comment = raw.partition(";")
        line, fields = line.strip(), line.split()
        if comment.strip():
            (said if header is not None and not points else above).append(comment.strip())
        try:
            if header is not None and ("," in raw or ";" in raw):
                _refuse_spreadsheet_row(raw.strip(), source, number)
            if not line:
                continue
            _refuse_decimal_commas(fields, header is not None, source, number)
            if is_number(fields[0]) and header is not None:
                if len(fields) != 2 or not is_number(fields[1]):
                    raise InputError(source, f"line {number}", f"expected 'time thrust', got {line!r}")
                points.append((float(fields[0]), float(fields[1])))
                lines.append(number)
                continue
        except InputError as exc:
            if strict or header is None or (fields and not is_number(fields[0])):
                raise       # (a header line's own: no motor to skip it with)
            broken = broken or InputError(exc.file, exc.field, f"motor {header[0]}: {exc.message}")
            continue
        if len(fields) < 7 or not all(is_number(f) for f in fields[1:3] + fields[4:6]):
            # (before the motor above is finished: "ten 10" as its second point is this line's fault, not
            # "the curve needs at least two points" at its header)
            inside = " or a curve point 'time thrust'" if header is not None else ""   # ("hello world" in a curve)
            raise InputError(source, f"line {number}", "expected a RASP header 'name diameter_mm length_mm delays "
                                                       f"propellant_kg total_kg maker'{inside}, got {line[:60]!r}")
        finish()
        broken = None
        header, points, lines, header_line, said, above = fields, [], [], number, above, []
    finish()
    if not motors:
        raise InputError(source, "", "no motor found (not a RASP .eng file?)")
    return motors


_SPREADSHEET_ROW = re.compile(r"[-+]?[\d.,]+\s*(;|,(?=\s*[-+]?\d))\s*[-+]?[\d.,]+\s*[;,]?")


def _refuse_spreadsheet_row(line: str, source: str, number: int) -> None:
    """An ``InputError`` for a curve point a spreadsheet wrote ("0.031,0.946", or "0,031;0,946" in a
    European locale), which RASP would read as one number (and ``;`` as the start of a comment)."""
    row = _SPREADSHEET_ROW.fullmatch(line)
    if not row:
        return
    cells = [c.strip() for c in line.rstrip(";,").split(row.group(1))]
    fixed = [c if is_number(c) else units.with_decimal_point(c) for c in cells]
    example = f": write {' '.join(fixed)!r}" if len(cells) == 2 and all(fixed) else ""
    raise InputError(source, f"line {number}", f"{line!r} is a spreadsheet's row: a curve point is 'time thrust' "
                                               f"separated by spaces, with decimal points{example}")


def _refuse_decimal_commas(fields: list[str], in_motor: bool, source: str, number: int) -> None:
    """An ``InputError`` saying what to write for a curve point ("0,031 0,946") or a header's dimensions or
    masses written with decimal commas (a European spreadsheet's export); a header's delays ("4,7") are a list."""
    point = in_motor and bool(fields) and (is_number(fields[0]) or units.with_decimal_point(fields[0]))
    # A header's diameter, length, propellant and total mass (RASP: name dia len delays prop total maker).
    checked = range(len(fields)) if point else [i for i in (1, 2, 4, 5) if i < len(fields)]
    if any(units.with_decimal_point(fields[i]) for i in checked):
        fixed = [units.with_decimal_point(f) or f if i in checked else f for i, f in enumerate(fields)]
        raise InputError(source, f"line {number}", f"{' '.join(fields)!r} is written with decimal commas: write "
                                                   f"{' '.join(fixed)!r} (a decimal point)")


def _make_motor(header: list[str], points: list[tuple[float, float]], lines: list[int], source: str,
                line: int, comments: str = "") -> Motor:
    """The motor of one RASP header and its curve points; ``comments``: the file's comments about it (those above its
    header): a curve they say is drawn to its certification's numbers ends at its certified burn time
    (inputs/stated_burn.py)."""
    name, dia, length, delays, prop, total, maker = header[:7]
    where = f"motor {name} (line {line})"
    limits.check_count("thrust_points", len(points), source, where)
    thrust = limits.RANGES["thrust"]
    for (t, f), n in zip(points, lines):   # said at its line, before the order is judged (a time of -0.1 or inf)
        if not (math.isfinite(t) and math.isfinite(f)):
            raise InputError(source, f"line {n}", f"motor {name}: {t:g} s, {f:g} N is not a finite number (nan or inf)")
        if t < 0:
            raise InputError(source, f"line {n}", f"motor {name}: the time {t:g} s is before ignition: a curve's "
                                                  "times start at 0")
        if not thrust.low <= f <= thrust.high:   # (a thrust of -10 N, named at its line)
            thrust.check(f, source, f"line {n}: motor {name} thrust")
    points, reordered = in_time_order(points, [f"line {n}" for n in lines], source, f"motor {name}")
    points = later_of_repeated_times(points)
    points, tail = without_zero_tail(points, source, f"motor {name}")
    times = [0.0] + [t for t, _ in points]
    thrusts = [0.0] + [f for _, f in points]
    if points[0][0] == 0.0:  # the curve already starts at t = 0
        times, thrusts = times[1:], thrusts[1:]
    if not all(map(math.isfinite, times + thrusts)):    # one pass in C: the bundled database has 30k points
        raise InputError(source, where, "a thrust-curve value is not a finite number (nan or inf)")
    if any(b <= a for a, b in zip(times, times[1:])):
        raise InputError(source, where, "thrust-curve times must increase")
    limits.check("burn_time", times[-1], source, f"{where} thrust curve")
    for extreme in (min(thrusts), max(thrusts)):
        limits.check("thrust", extreme, source, f"{where} thrust curve")
    if len(points) < 2 or max(thrusts) <= 0:
        raise InputError(source, where, "the thrust curve needs at least two points and some thrust "
                                        "(zero total impulse)")
    prop_kg, total_kg = float(prop), float(total)
    limits.check("motor_mass", total_kg, source, f"{where} total mass")
    for size, value in (("diameter", dia), ("length", length)):
        try:
            limits.check(f"motor_{size}", float(value) / 1000.0, source, f"{where} {size}")
        except InputError as exc:   # a header in inches ("0.94 2.75" for a 24 × 70 mm D12): said so
            raise InputError(exc.file, exc.field, exc.message + in_inches(float(dia) / 1000.0,
                                                                           float(length) / 1000.0, total_kg)) from None
    not_swapped(float(dia), float(length), source, f"line {line}", f"motor {name}: the header's diameter {dia} mm "
                f"and length {length} mm", f"RASP's header is 'name diameter_mm length_mm …': write {length} {dia}")
    if not 0 <= prop_kg <= total_kg:
        raise InputError(source, where,
                         f"propellant mass {prop_kg} kg must be between 0 and the total mass {total_kg} kg")
    notes = tuple(note for note in (reordered, tail) if note)
    if thrusts[-1] != 0.0:  # RASP curves end at zero thrust; close one that does not, and say so if cut short
        notes += (unclosed(times[-1], thrusts[-1], source, f"motor {name}"),) if cut_short(thrusts) else ()
        times.append(times[-1] + 1e-3)
        thrusts.append(0.0)
    return physical(with_named_adjustable(Motor(
        designation=name, manufacturer=maker_name(maker), diameter=float(dia) / 1000.0, length=float(length) / 1000.0,
        delays=_header_delays(name, delays, source, where), propellant_mass=prop_kg, total_mass=total_kg,
        time=tuple(times), thrust=tuple(thrusts), source=source, notes=notes,
        stated_burn=times[-1] if drawn_to_certified(comments) else None)), source, where)


_NAMED_SECONDS = re.compile(r"-(?P<seconds>\d+(?:\.\d+)?)$")   # a designation naming its own delay: "C6-0", "B4-4"


def _header_delays(name: str, field: str, source: str, where: str) -> tuple[str, ...]:
    """A RASP header's delays field, read: its "P" (or RockSim's 100) beside a designation naming its own delay
    ("C6-0", "B4-4") is that delay, not a plugged product. thrustcurve.org's Estes_C6.eng ("C6-0 18 70 P") and
    Estes_B4.eng ("B4-4 18 70 P") say so of the single-use C6 and B4, which Estes makes with delays only (their
    .rse files: 0, 3, 5, 7 and 2, 4 s): read as written, "C6-P" flew plugged, no word said. (A -0 booster has no
    charge to deploy anything, but is sold as a booster, not plugged.)"""
    delays = read_delays(field, source, f"{where} delays")
    named = _NAMED_SECONDS.search(name)
    return (f"{float(named['seconds']):g}",) if named and delays == (PLUGGED,) else delays


def not_swapped(diameter: float, length: float, source: str, field: str, said: str, fix: str) -> None:
    """An InputError when a motor file gives a diameter wider than its length (any unit): no published motor is
    (of the 2,662 bundled curves the stubbiest, Cesaroni's 54 × 69 mm I165, is 1.28 diameters long), so the two
    fields are swapped (a 70 × 18 mm C6 read as 70 mm wide, a no-go as too wide for its mount). ``said`` names
    the fields as the file gives them, ``fix`` what to write."""
    if diameter > length > 0:
        raise InputError(source, field, f"{said} make it wider than it is long, which no published motor is: the "
                                        f"two fields swapped? ({fix})")


def physical(motor: Motor, source: str, where: str, masses_in: str = "kg") -> Motor:
    """``motor`` if its masses can be a motor's, else an InputError naming the number that cannot be, with the unit
    slip that would make it one (``masses_in``: the unit its format writes its masses in, "kg" for a RASP header,
    "g" for RockSim's initWt and propWt).

    Two bounds no real motor crosses, of the 2,662 published curves bundled (thrustcurve.org's, 2015): its mass
    over the cylinder it fills (0.4–4.8 g/cm³ in the files; steel is 7.9, and a motor is a case of propellant
    about 1.8), and the impulse per kilogram of the whole motor (8.3–160 s of specific impulse: Estes' 1/2A6 the
    least, AeroTech's L1500T the most; the best amateur propellants give about 250–265 s by propellant mass alone:
    Sutton & Biblarz, Rocket Propulsion Elements). Outside them a mass is in the wrong unit or misplaced by a
    decimal: thrustcurve.org's Quest D8 .eng (454 g for a 24 × 70 mm motor: 14 g/cm³, denser than lead), the
    database's Hist J125 (2.4 g for 1,233 N·s), an F39's header in grams (59 kg for 49.7 N·s: 0.09 s)."""
    density = _density(motor.diameter, motor.length, motor.total_mass)
    isp = _isp(motor, motor.total_mass)
    if not _plausible_density(density):
        hint = _slip_hint(motor, masses_in) or ": a mass or size in another unit?"
        raise InputError(source, f"{where} total mass", f"{_grams(motor.total_mass)} in a "
                         f"{motor.diameter * 1000:g} × {motor.length * 1000:g} mm motor is "
                         f"{density / 1000:.3g} g/cm³ (published motors: 0.4–5){hint}")
    if not _plausible_isp(isp):
        high = isp > limits.RANGES["motor_specific_impulse"].high
        said = (f"{_grams(motor.total_mass)} cannot deliver the curve's {motor.total_impulse:.4g} N·s" if high
                else f"the curve's {motor.total_impulse:.4g} N·s is too little for {_grams(motor.total_mass)}")
        seconds = f"{isp:.2g}" if isp < 10 else f"{isp:.0f}"
        raise InputError(source, f"{where} total mass", f"{said} ({seconds} s of specific impulse for the whole "
                         f"motor; published motors: {'at most 160' if high else 'at least 8'})"
                         + (_slip_hint(motor, masses_in) or ": a mass in another unit?"))
    return motor


def _density(diameter: float, length: float, mass: float) -> float:
    return mass / (math.pi * diameter ** 2 / 4.0 * length)


def _isp(motor: Motor, mass: float) -> float:
    """s: the whole motor's total impulse over its weight."""
    return motor.total_impulse / (mass * G0)


def _plausible_density(density: float) -> bool:
    return limits.RANGES["motor_density"].low <= density <= limits.RANGES["motor_density"].high


def _plausible_isp(isp: float) -> bool:
    return limits.RANGES["motor_specific_impulse"].low <= isp <= limits.RANGES["motor_specific_impulse"].high


def _slip_hint(motor: Motor, masses_in: str) -> str:
    """"; did you mean …?" for the readings of a refused motor's numbers that make a motor, each within both bounds
    of ``physical``: its masses in the other unit of mass (a RASP header's in grams, RockSim's in kilograms), then
    its size in inches (``in_inches``), both where both do; "" where neither does. The masses' reading comes first:
    a 24 × 70 mm F39 whose header says 59 for 0.059 kg is 1.86 g/cm³ read in grams, where its size read in inches,
    610 × 1,778 mm, makes a 0.11 g/cm³ motor of 0.09 s."""
    scale = 1e-3 if masses_in == "kg" else 1e3   # the masses as they would be, written in the other unit
    mass = motor.total_mass * scale
    hints = []
    if _plausible_density(_density(motor.diameter, motor.length, mass)) and _plausible_isp(_isp(motor, mass)):
        other = "grams" if masses_in == "kg" else "kilograms"
        # the propellant's read so too, unless that leaves a share of the motor no published one has (the bundled
        # curves': 2.1–94 %) where the propellant as written fits: the database's K975WW gives 1.3573 (kg) of
        # propellant beside 2598.5 (g) in all
        prop = motor.propellant_mass * scale
        if not 0.02 <= prop / mass <= 1 and motor.propellant_mass <= mass:
            prop = motor.propellant_mass
        write = (f"a RASP header's masses are kg: write {prop:.4g} {mass:.4g} (propellant, total)" if masses_in == "kg"
                 else f'RockSim\'s initWt and propWt are grams: write initWt="{mass * 1000:.4g}" '
                      f'propWt="{prop * 1000:.4g}"')
        hints.append(f"{other}? {_grams(mass)} ({_grams(prop)} of propellant) in it is "
                     f"{_density(motor.diameter, motor.length, mass) / 1000:.3g} g/cm³: {write}")
    if _plausible_isp(_isp(motor, motor.total_mass)):   # (a size read again leaves the impulse per kg as it is)
        inches = in_inches(motor.diameter, motor.length, motor.total_mass)
        if inches:
            hints.append(inches.removeprefix("; did you mean "))
    return "; did you mean " + "; or ".join(hints) if hints else ""


def _grams(kg: float) -> str:
    """A mass in grams as a message writes it: "59 g", "22.7 g", "59,000 g" (never "5.9e+04 g")."""
    return f"{kg * 1000:,.0f} g" if kg >= 1 else f"{kg * 1000:.4g} g"


def in_inches(diameter: float, length: float, total_mass: float) -> str:
    """The hint for a motor file's size written in inches where its format takes millimetres (RASP headers and
    RockSim files both do), when the numbers read as inches make a motor: each within its range and its mass over
    that cylinder a motor's density ("0.94 2.75" is the Estes D12's 24 × 70 mm); else ""."""
    mm = 25.4    # one inch in mm: the header's numbers, read as inches, in metres
    d, l = diameter * mm, length * mm
    ranges = limits.RANGES
    if not (ranges["motor_diameter"].low <= d <= ranges["motor_diameter"].high
            and ranges["motor_length"].low <= l <= ranges["motor_length"].high
            and _plausible_density(_density(d, l, total_mass))):
        return ""
    return (f"; did you mean inches? {diameter * 1000:g} × {length * 1000:g} in is a {d * 1000:.1f} × "
            f"{l * 1000:.1f} mm motor: its file gives them in mm (write {d * 1000:.1f} {l * 1000:.1f})")


# Longer spellings in the published files (underscores and hyphens read as spaces, case ignored).
MAKER_SPELLINGS = {
    "cesaroni technology inc.": "Cesaroni", "cesaroni technology inc": "Cesaroni", "ces": "Cesaroni",
    "contrail rockets": "Contrail", "kosdon by aerotech": "Kosdon by AeroTech", "ellis mountain": "Ellis Mountain",
    "gorilla rocket motors": "Gorilla Rocket Motors", "gorilla motors": "Gorilla Rocket Motors",
    "gorilla": "Gorilla Rocket Motors", "ratt works": "RATT Works", "roadrunner rocketry": "Roadrunner",
    # (the database file's own codes: its GM entries are GR_*.eng's curves, its RTW ones headed "RATT Works")
    "gm": "Gorilla Rocket Motors", "rtw": "RATT Works",
    "amw/prox": "AMW ProX", "amw prox": "AMW ProX", "srs": "Sky Ripper Systems",
    "sky ripper systems": "Sky Ripper Systems", "west coast hybrids": "West Coast Hybrids", "wch": "West Coast Hybrids",
    "propulsion polymers": "Propulsion Polymers",
    "pp": "Propulsion Polymers", "rv": "Rocketvision", "rocketvision": "Rocketvision", "animal": "Animal Motor Works",
    "kos": "Kosdon", "kosdon": "Kosdon", "aero": "AeroTech", "at rms": "AeroTech", "at/rcs": "AeroTech",
    "aerotech/rcs": "AeroTech", "rcs/aerotech": "AeroTech", "loki": "Loki Research", "lr ex": "Loki Research",
    # ... and the long forms makers go by (their sites, thrustcurve.org's index, OpenRocket's Manufacturer list),
    # as flyers type them into an .ork's <manufacturer> or --motor: "Estes Industries", "RCS" (AeroTech's maker)
    "estes industries": "Estes", "apogee components": "Apogee", "quest aerospace": "Quest", "rcs": "AeroTech",
    "rcs aerotech": "AeroTech", "aerotech rcs": "AeroTech", "aerotech rms": "AeroTech",
    "cesaroni technology": "Cesaroni", "cesaroni technology incorporated": "Cesaroni",
    "public missiles ltd": "Public Missiles",
    "public missiles ltd.": "Public Missiles", "public missiles limited": "Public Missiles",
    "ellis mountain rocket": "Ellis Mountain", "ellis mountain rockets": "Ellis Mountain",
    "rocket vision": "Rocketvision", "rocketvision flight star": "Rocketvision", "sachsen feuerwerk": "WECO Feuerwerk",
    "weco feuerwerks": "WECO Feuerwerk", "kosdon/aerotech": "Kosdon by AeroTech", "kosdon/at": "Kosdon by AeroTech",
    "contrail rocket": "Contrail", "west coast hybrid": "West Coast Hybrids",
}


def maker_name(code: str) -> str:
    """One spelling per maker: "AT", "Aerotech", "AeroTech" are AeroTech; "Contrail_Rockets" is Contrail."""
    code = code.strip()
    spaced = " ".join(code.replace("_", " ").replace("-", " ").split())
    return MAKERS.get(code.upper()) or MAKERS.get(spaced.upper()) or MAKER_SPELLINGS.get(spaced.lower(), spaced)


def only_motor(found: list[Motor], source: str, refused_names=()) -> Motor:
    """The one motor a file given as a rocket's motor holds; a file of several different motors (a
    concatenated database; ``refused_names``: its entries the reader refused), or of two different curves under
    one designation, is refused, naming them, rather than flying whichever comes first."""
    names = list(dict.fromkeys([*(m.designation for m in found), *refused_names]))
    if len(names) > 1:
        shown = ", ".join(names[:5]) + (f", … ({len(names)} in all)" if len(names) > 5 else "")
        raise InputError(source, "", f"holds {len(names)} different motors ({shown}): give the one to fly as "
                                     "FILE:DESIGNATION (windtunnel motors FILE lists them), or keep it in a file "
                                     "of its own")
    first = found[0]
    for number, other in enumerate(found[1:], start=2):
        differ = [what for what, key in _ENTRY_KEYS.items() if key(other) != key(first)]
        if differ:
            impulses = f" ({first.total_impulse:.3g} and {other.total_impulse:.3g} N·s)" \
                if "thrust curve" in differ else ""
            # two makers' entries are told apart by the maker ("FILE:Quest C6", as ``choose`` reads it)
            by_maker = (f"name the maker to fly one (--motor {Path(source).name}:{other.manufacturer} "
                        f"{first.designation}, or [motor] designation = \"{first.designation}\" with manufacturer = "
                        f"\"{other.manufacturer}\" beside its file), or " if "maker" in differ else "")
            raise InputError(source, "", f"entries 1 and {number} are both {first.designation} but differ in their "
                             f"{' and '.join(differ)}{impulses}: {by_maker}keep the one to fly in a file of its own")
    # the same motor listed again (another delay's entry): one motor with every delay (no published file does it)
    return replace(first, delays=normalise_delays(d for m in found for d in m.delays)) if len(found) > 1 else first


# What makes two entries of one designation different motors (their delays do not).
_ENTRY_KEYS = {"maker": lambda m: m.manufacturer, "thrust curve": lambda m: (m.time, m.thrust),
               "size": lambda m: (m.diameter, m.length),
               "mass": lambda m: (m.total_mass, m.propellant_mass, m.mass_curve, m.cg_curve)}


@lru_cache(maxsize=1)
def library() -> tuple[Motor, ...]:
    """Every bundled motor, merged and de-duplicated (inputs/motor_catalogue.py; cached after first use)."""
    from . import motor_catalogue
    return motor_catalogue.load()


@lru_cache(maxsize=1)
def _by_base() -> dict[str, tuple[Motor, ...]]:
    """The library's motors by designation without its delay, upper case ("C6"), in library order: ``find``
    looks a design's motor up in every sweep variant, so the ~1,300 designations are split once."""
    from .motor_names import aliases, with_diameter
    index: dict[str, list[Motor]] = {}
    for m in library():   # (spaces left out, as ``of_base`` looks them up: Quest's "Micro Maxx", "232 H123-14A")
        index.setdefault(split_designation(m.designation)[0].upper().replace(" ", ""), []).append(m)
    for m in library():   # then the shorter names (motor_names.aliases), after every motor of that exact name
        base = split_designation(m.designation)[0].upper()
        # (and the name with its diameter after it, as a RockSim file writes it: "J242 (38)", motor_names)
        for alias in aliases(base) + [with_diameter(base, m.diameter)]:
            index.setdefault(alias.replace(" ", ""), []).append(m)
    for name, found in _lettered_names().items():   # last, a name no motor of the library has: "F40W"
        if name not in index and len({(m.manufacturer, split_designation(m.designation)[0]) for m in found}) == 1:
            index[name] = list(found)
    return {base: tuple(found) for base, found in index.items()}


@lru_cache(maxsize=1)
def _lettered_names() -> dict[str, tuple[Motor, ...]]:
    """The names thrustcurve.org's index gives bundled motors with the maker's propellant or case letters after the
    designation their files give (AeroTech_F40.rse's F40 is its "F40W", the White Lightning F40 AeroTech prints
    "F40-7W"), upper case, each with the motors it names: ``_by_base`` answers to one that names one maker's motor
    of one designation; one naming more (thrustcurve.org's "J230SKP": Animal Motor Works' J230SK and Kosdon's J230)
    is only said by ``not_found``."""
    from .motor_catalogue import index_designations
    from .motor_names import _compact
    named = index_designations()
    out: dict[str, list[Motor]] = {}
    for m in library():
        base, given = _compact(split_designation(m.designation)[0]), _compact(named.get(file_name(m), ""))
        if given.startswith(base) and given[len(base):].isalpha():
            out.setdefault(given, []).append(m)
    return {name: tuple(found) for name, found in out.items()}


@lru_cache(maxsize=1)
def _makers() -> tuple[str, ...]:
    """The library's maker names, longest first: a name that begins another maker's is tried after it."""
    return tuple(sorted({m.manufacturer for m in library()}, key=len, reverse=True))


def of_base(base: str) -> tuple[Motor, ...]:
    """The bundled motors of designation ``base`` (no delay; any case, spaces ignored), in library order."""
    return _by_base().get(base.upper().replace(" ", ""), ())


def bundled_file(name: str) -> Path | None:
    path = _bundled_folder() / name
    return path if path.is_file() else None


def bundled_folder() -> Path:
    """The folder of the bundled motor files."""
    return _bundled_folder()


@lru_cache(maxsize=1)
def _bundled_folder() -> Path:
    """The bundled motor files' folder, found once (a sweep's design names its motor file in every variant)."""
    return Path(str(resources.files("windtunnel") / "data" / "motors"))


def split_designation(designation: str) -> tuple[str, float | None]:
    """``"C6-5"`` → ("C6", 5.0); ``"C6"`` → ("C6", None); ``"G80-P"`` → ("G80", None)."""
    m = _DELAY_SUFFIX.match(designation.strip())
    if m is None:
        raise KeyError(designation)     # an empty designation names no motor
    delay = m.group("delay")
    return m.group("base"), (float(delay) if delay and delay.upper() != "P" else None)


def find(designation: str, manufacturer: str | None = None) -> tuple[Motor, float | None]:
    """Look a motor up in the bundled library by designation (and maker); returns it with the delay asked for. Any
    dash reads as a hyphen ("C6–5" pasted from a web page is the C6-5)."""
    from .motor_names import hyphens
    designation = hyphens(designation)
    if manufacturer is None:              # "Estes C6-5", the maker's name as it is printed on the motor
        maker, text = _split_maker(designation.strip())
        if maker:
            try:
                return _as_product(*_find_reading(text, maker))
            except KeyError as exc:   # named as the user wrote it
                if exc.args[0] != text:
                    raise
                raise KeyError(designation) from None
    return _as_product(*_find_reading(designation.strip(), manufacturer))


def _as_product(motor: Motor, delay: float | None) -> tuple[Motor, float | None]:
    """The motor named as the product its delays are (``_with_product_delays``): a file whose designation names one
    delay ("B6-0", thrustcurve.org's Estes B6) flown with another ("B6-6") was shown as "B6-0 … delay 6 s", which a
    range safety officer reads as a booster motor."""
    base, named = split_designation(motor.designation)
    keep = named is None or _named_product(motor) or base == motor.designation
    return (motor if keep else replace(motor, designation=base)), delay


def _named_product(motor: Motor) -> bool:
    """Whether ``motor`` offers only the delay its designation names: that product (the booster "B6-0", which the
    catalogue keeps apart from the B6's files: motor_catalogue._named_apart), not a file's name for its curve."""
    named = split_designation(motor.designation)[1]
    return named is not None and motor.delays == (f"{named:g}",)


def without_maker(designation: str) -> str:
    """``designation`` without the maker it starts with: "Estes C6-5" → "C6-5" (``_split_maker``)."""
    return _split_maker(designation.strip())[1] or designation


def split_maker(text: str) -> tuple[str | None, str]:
    """(the maker a written designation starts with, the rest): "Estes C6" → ("Estes", "C6"); (None, text)."""
    return _split_maker(text.strip())


def _split_maker(text: str) -> tuple[str | None, str]:
    """(the maker ``text`` starts with, by any name its motors answer to (motor_makers.py), the rest): "Estes C6-5"
    → ("Estes", "C6-5"), "Loki J320-LR-8" → ("Loki Research", "J320-LR-8"); (None, text). The most words that
    name one first ("Kosdon by AeroTech K1750R" is not Kosdon's "by AeroTech K1750R")."""
    from . import motor_makers
    words = text.split()
    for k in range(len(words), 0, -1):
        named = " ".join(words[:k])
        if motor_makers.known(named) or named in _makers():
            return (motor_makers.called(named) if motor_makers.known(named) else named), " ".join(words[k:])
    return None, text


def _of_maker(m: Motor, manufacturer: str) -> bool:
    """Whether ``m`` is ``manufacturer``'s: its maker's name begins so ("Cesaroni Tech"), or it answers to it by a
    name of the catalogue's (motor_makers.py: "CTI", "KBA", thrustcurve.org's "AMW")."""
    from .motor_makers import made_by
    return m.manufacturer.lower().startswith(manufacturer.lower()) or made_by(m, manufacturer)


def _find_reading(text: str, manufacturer: str | None) -> tuple[Motor, float | None]:
    """``find`` once the maker is known: the first reading of ``text`` (motor_names.py) that names bundled
    motors, with the delay asked for offered; a plugged one ("C6-P") is that motor with only "P" offered,
    so that no flight fires a charge it does not have."""
    from . import motor_names
    maker = (manufacturer + " ") if manufacturer else ""
    for reading in motor_names.readings(text, split_designation):
        candidates = [m for m in of_base(reading.base) if not manufacturer or _of_maker(m, manufacturer)]
        if candidates:
            break
    else:
        letter = motor_names.delay_letter(text)
        named = of_base(letter[0]) if letter else ()
        if named:
            seconds = sorted({d for m in named for d in m.delays if d != PLUGGED}, key=_delay_order) or ["0"]
            example = seconds[{"short": 0, "medium": len(seconds) // 2, "long": -1}[letter[1]]]
            raise KeyError(f"{text}: '{text[-1]}' is AeroTech's {letter[1]} delay, whose seconds differ from motor "
                           f"to motor: give them, e.g. {letter[0]}-{example} (the bundled {letter[0]} offers "
                           f"{', '.join(seconds)} s)")
        raise KeyError(text)
    base, delay = reading.base, reading.delay
    # a library designation naming its adjustable delay ("G125T-14A") names the delay it is shipped with, as the
    # same delay read off the name ("H128W-14A": H128W, 14 s) does
    shipped = delay is None and base.upper() == text.upper() and adjustable_seconds(text) is not None
    candidates = [_with_lettered_case(m) for m in _with_product_delays(candidates)]
    # ... where its file offers it: Cesaroni's "68-F240-VM-15A" (15 s at most, drilled shorter) lists 3-5-6-8-9-10,
    # its adjustment tool's settings, and is that motor with those, as the bare name is (never refused as listed)
    shipped = shipped and any(_offers_delay(m, adjustable_seconds(text)) for m in candidates)
    delay = adjustable_seconds(text) if shipped else delay
    if reading.plugged:   # sold plugged, else a reload (or a hybrid) flown plugged, else one of a case not known
        from .delay_beside import FLOWN_PLUGGED, as_plugged
        sold = [m for m in candidates if PLUGGED in m.delays or m.designation.upper() == text.upper()]
        # (one of a case not known only where the motor the name alone names is one: never another maker's for it)
        plugged = sold or [m for m in candidates if m.case in FLOWN_PLUGGED] or \
            [m for m in candidates if not m.case and not candidates[0].case]
        if not plugged:
            raise NotOffered(f"{text}: no bundled {maker}{base} is sold plugged (delays: {_offered(candidates)}): a "
                             "single-use motor; only a reload's forward closure is plugged", text, manufacturer)
        first = replace(plugged[0], delays=(PLUGGED,)) if sold else as_plugged(plugged[0], text)
        flown = _chosen(first, candidates[0], text, "is not sold plugged", manufacturer)
        return _with_namesakes(flown, plugged, text), None
    if delay is not None:
        with_delay = [m for m in candidates if _offers_delay(m, delay)]
        if not with_delay:
            raise NotOffered(f"{text}: no bundled {maker}{base} offers {article(f'{delay:g}')} {delay:g} s delay (delays: "
                             f"{_offered(candidates)})", text, manufacturer)
        flown = _chosen(with_delay[0], candidates[0], text, f"offers no {delay:g} s delay", manufacturer)
        flown = replace(flown, adjustable=delay) if _adjustable_named(text) and not shipped else flown
        return _with_namesakes(flown, with_delay, text), delay
    # a bare name is not the products named for one delay ("B6" is not the booster "B6-0"), but where only they are
    candidates = [m for m in candidates if not _named_product(m)] or candidates
    return _with_namesakes(candidates[0], candidates, text), delay


class NotOffered(KeyError):
    """``find``'s refusal of a motor the library has, without the delay (or the plug) asked for: ``text`` as
    looked up, with its ``manufacturer`` (None: any), for ``not_found`` to name the motors named as it is with
    letters after it that do offer it (a bare "G125" is Sky Ripper's 38 mm G125: "G125-14A" means AeroTech's
    G125T-14A or Cesaroni's G125-RL)."""

    def __init__(self, message: str, text: str, manufacturer: str | None):
        super().__init__(message)
        self.text, self.manufacturer = text, manufacturer


def flown_plugged(motor: Motor, name: str) -> Motor:
    """A motor file's ``motor`` flown plugged ("FILE:C6-P"), as ``find`` flies a bundled one: sold plugged where the
    bundled motors of its maker, designation and diameter offer "P", else ``delay_beside.as_plugged`` of it (which
    takes the case they give where its file gives none: an Estes D12 .eng is single-use, as the catalogue's .rse
    says); ValueError: a single-use motor made only with delays."""
    from .delay_beside import as_plugged
    if any(PLUGGED in m.delays for m in same_product(motor)):
        return replace(motor, delays=(PLUGGED,))
    return as_plugged(motor, name)


def catalogued_case(motor: Motor) -> str:
    """``motor.case``, else the one the bundled motors of its maker, designation and diameter give (a motor file's
    .eng gives none; the catalogue's .rse does), else that of those named as it is with letters after it
    (``_with_lettered_case``); "" where none says, or they differ."""
    if motor.case:
        return motor.case
    cases = {m.case for m in same_product(motor)} - {""}
    return cases.pop() if len(cases) == 1 else _with_lettered_case(motor).case


def same_product(motor: Motor) -> list[Motor]:
    """The bundled motors of ``motor``'s maker, designation (without its delay) and diameter."""
    return [m for m in of_base(split_designation(motor.designation)[0])
            if m.manufacturer.lower() == motor.manufacturer.lower()
            and round(m.diameter * 1000) == round(motor.diameter * 1000)]


def with_product_delays(motor: Motor) -> Motor:
    """A motor file's ``motor``, its delays its own, but for RASP's placeholder "0" (``delays.placeholder``): then
    those of the bundled motors of its maker, designation and diameter (``delays.merged``, as the catalogue merges
    its own files), said in ``Motor.delays_from``. Read as the file says, AeroTech_H55.eng's H55W flew its charge
    at burnout (no-go at 147 m/s) where ``H55W`` flew the 10 s delay it is made with (go). So too a file listing
    one delay the bundled motor offers among others (``_lone_delay``: AeroTech_H128.eng's H128W lists only the 14
    of its .rse's 6, 10, 14 s), read as the catalogue reads that very file, not as the motor's only choice."""
    lone = not placeholder(motor.delays, motor.designation) and _lone_delay(motor)
    if not (placeholder(motor.delays, motor.designation) or lone):
        return motor
    same = same_product(motor)
    delays = merged([(motor.delays, motor.designation), *((m.delays, m.designation) for m in same)])
    if delays == motor.delays or (lone and not set(motor.delays) < set(delays)):
        return motor
    base = split_designation(motor.designation)[0]
    why = f"lists only {delays_text(motor.delays)}" if lone else none_listed_why(motor)
    said = (f"the bundled {same[0].manufacturer} {base}'s ({motor.diameter * 1000:.0f} mm; windtunnel motors {base} "
            f"lists them), as {Path(file_name(motor)).name} {why}")
    return replace(motor, delays=delays, delays_from=said, delays_listed=delays)


def _lone_delay(motor: Motor) -> bool:
    """Whether a motor file lists one delay in seconds, its name naming none (a booster "B6-0", a "C6-5" keep
    theirs) and no adjustable one: a thrustcurve.org .eng is one test's record, its header that test's delay."""
    if len(motor.delays) != 1 or not seconds(motor.delays) or motor.adjustable is not None:
        return False
    try:
        return split_designation(motor.designation)[1] is None
    except KeyError:
        return False


def _with_lettered_case(motor: Motor) -> Motor:
    """``motor``, its case (``Motor.case``) where no file of it gives one taken from the bundled motors of its maker
    and diameter named as it is with letters after it (``motor_names.similar``), where those that give one agree:
    AeroTech's "G80" .eng is the single-use G80T its .rse files, the T its propellant."""
    if motor.case:
        return motor
    case = _lettered_case(motor.manufacturer, round(motor.diameter * 1000), split_designation(motor.designation)[0])
    return replace(motor, case=case) if case else motor


@lru_cache(maxsize=256)   # (a sweep's variants look their motor up again)
def _lettered_case(maker: str, diameter_mm: int, base: str) -> str:
    from .motor_names import similar
    cases = {m.case for name in similar(base, _by_base()) for m in _by_base()[name]
             if m.manufacturer == maker and round(m.diameter * 1000) == diameter_mm} - {""}
    return cases.pop() if len(cases) == 1 else ""


def _adjustable_named(text: str) -> bool:
    """Whether ``text`` names an adjustable delay ("H128W-14A": 14 s, drilled shorter; inputs/delay_beside.py)."""
    return adjustable_seconds(text) is not None


# A relative difference in total impulse or total mass above which two bundled motors of one name and maker are
# different motors to fly: the apogee follows the impulse about in proportion, and the margins the mass. Files of
# one motor differ by less where only their rounding does (AeroTech J800T's two files: masses 4.2 % apart, the same
# curve; Loki M3000-LW likewise), and by far more where they are other motors under one name (L1500T: 28 % in
# impulse, 51 % in mass; H55W 19 %; F32 28 %).
NAMESAKE_DIFFERENCE = 0.05


def _with_namesakes(flown: Motor, offered: list[Motor], text: str) -> Motor:
    """``flown`` carrying ``namesakes_said`` of the motors ``offered`` under its name (those that give the delay
    asked for), and ``merged_said`` of the curves its own entry merged, when that says anything."""
    said = "; and ".join(s for s in (namesakes_said(flown, offered, text), merged_said(flown, text)) if s)
    return replace(flown, namesakes=said) if said else flown


def merged_said(flown: Motor, text: str) -> str:
    """The sentence naming the bundled curves the catalogue merged into ``flown``'s entry (one maker, designation and
    size: motor_catalogue.identity) whose total impulse differs from the one flown by more than NAMESAKE_DIFFERENCE,
    with how to fly one; "" when none does. The entry lists one curve, so nothing else told of them: AeroTech's
    2006 G80 recertification of 94.0 N·s (AeroTech_G80_2.eng) merged into the 116.25 N·s G80 flown. Curves outside
    their designation's class are left out: the catalogue already gives them way as another class's data."""
    others = merged_apart(flown)
    if not others:
        return ""
    def off(impulse: float) -> str:
        change = impulse / flown.total_impulse - 1
        return f"{abs(change) * 100:.0f} % {'more' if change > 0 else 'less'}"
    listed = ", nor ".join(f"{file}'s of {impulse:.2f} N·s ({off(impulse)}; {source or '-'})"
                           for file, impulse, source in others[:4]) + \
        (f", nor {len(others) - 4} more" if len(others) > 4 else "")
    return (f"the bundled files of the {flown.manufacturer} {split_designation(flown.designation)[0]} disagree: "
            f"{text} flies {file_name(flown)}'s curve of {flown.total_impulse:.2f} N·s, not {listed}; to fly "
            f"another, give its file (--motor FILE, or [motor] file = FILE)")


def merged_apart(m: Motor) -> tuple:
    """``_merged_apart`` of the bundled motor ``m``: the curves of its entry too far from its impulse."""
    base, named = split_designation(m.designation)
    return _merged_apart(m.manufacturer, base, round(m.diameter * 1000), round(m.length, 4), m.total_impulse,
                         None if named is None else f"{named:g}")


@lru_cache(maxsize=256)   # (a sweep's variants look their motor up again)
def _merged_apart(maker: str, base: str, diameter_mm: int, length: float, impulse: float, named: str | None) -> tuple:
    """(file, total impulse, data source) of each bundled curve of the catalogue entry of ``maker``'s ``base`` of
    that size (motor_catalogue.identity, SAME_LENGTH) whose impulse differs from ``impulse`` by more than
    NAMESAKE_DIFFERENCE, in its designation's class; the least impulse first. A file named for one delay ("C6-0")
    is of that entry only (motor_catalogue._named_apart's booster), ``named`` the delay the entry's name names."""
    from .motor_catalogue import SAME_LENGTH, _named_delay, by_identity, in_its_class
    found = {}
    for m in by_identity().get((maker.lower(), base.upper().replace(" ", ""), diameter_mm), ()):
        if abs(m.length - length) <= SAME_LENGTH and in_its_class(m) and _named_delay(m) == named \
                and abs(m.total_impulse / impulse - 1) > NAMESAKE_DIFFERENCE:
            found.setdefault(file_name(m), (file_name(m), m.total_impulse, m.data_source))
    return tuple(sorted(found.values(), key=lambda f: (f[1], f[0])))


def namesakes_said(flown: Motor, offered: list[Motor], text: str) -> str:
    """The sentence naming the bundled motors ``offered`` under the name ``text`` that are not ``flown``, when one
    of its own maker's differs from it by more than NAMESAKE_DIFFERENCE in total impulse or mass ("L1500T": the
    certification .eng of 5,056 N·s and 4,659 g flies, a user's .rse of 3,616 N·s and 2,300 g does not): nothing
    but the file told the two apart, and the motor line names only the maker. The other makers' motors of that
    name are listed too, with how to fly one (its maker's name first); another maker's alone says nothing, as
    the motor line names the maker flown and a bare "C6-5" means the Estes C6 by the catalogue's rule
    (motor_catalogue.build_all). ""  when no motor of the maker differs."""
    def differs(m: Motor) -> bool:
        return any(abs(a / b - 1) > NAMESAKE_DIFFERENCE for a, b in
                   ((m.total_impulse, flown.total_impulse), (m.total_mass, flown.total_mass)))
    same = [m for m in offered if m.manufacturer == flown.manufacturer and differs(m)]
    others = [m for m in offered if m.manufacturer != flown.manufacturer]
    base = split_designation(flown.designation)[0]
    # Where no single file's maker makes it, the maker flown is the catalogue's first of the name, which nothing in
    # the name chose: "E16-4" flew AeroTech's 38.4 N·s, 107 g E16 for Estes' 33.6 N·s, 82 g E16-4, unsaid.
    rivals = [] if flown.chosen or (flown.manufacturer, base.upper()) in _single_file_products() else \
        [m for m in others if differs(m)]
    if not same and not rivals:
        return ""
    shown = [*same, *others]
    listed = ", nor ".join(_namesake(m) for m in shown[:4]) + (f", nor {len(shown) - 4} more" if len(shown) > 4 else "")
    how = [f"to fly another {flown.manufacturer} {base}, give its file by the name shown (--motor NAME, or [motor] "
           "file = NAME)"] if same else []
    if others and _of_maker(flown, others[0].manufacturer):   # "Cesaroni" names Pro38's too: only its file tells
        how.append(f"{'another' if same else 'to fly another'} maker's, give its file by the name shown (--motor "
                   f"{file_name(others[0])})")
    elif others:
        how.append(f"{'another' if same else 'to fly another'} maker's, put its name first "
                   f"(\"{others[0].manufacturer} {text}\")")
    why = "" if same else f" (the catalogue's first maker of the {base}: nothing in the name chose it)"
    return (f"{text} names {len(shown) + 1} different bundled motors: flown, {_namesake(flown)}{why}; not {listed}; "
            f"{'; '.join(how)}; windtunnel motors {base} lists them")


@lru_cache(maxsize=1)
def _single_file_products() -> frozenset:
    """(maker, designation without its delay in upper case) of the bundled single files (the common Estes and
    AeroTech motors): a name several makers share means theirs (motor_catalogue.build_all's order)."""
    from .motor_catalogue import DATABASE
    out = set()
    for f in bundled_folder().glob("*.eng"):
        if f.name != DATABASE:
            for m in parse_eng(f.read_bytes().decode("utf-8", errors="replace"), f"bundled:{f.name}", strict=False,
                               refused=[]):
                out.add((m.manufacturer, split_designation(m.designation)[0].upper()))
    return frozenset(out)


def _namesake(m: Motor) -> str:
    """One bundled motor of a shared name, told apart: maker, impulse, mass, length, who measured it, its file."""
    from .motor_catalogue import CURVE_FROM
    source = CURVE_FROM.get(m.data_source, "its source not stated")
    file = file_name(m)
    return (f"the {m.manufacturer} {m.designation} of {m.total_impulse:.4g} N·s, {m.total_mass * 1000:.4g} g, "
            f"{m.length * 1000:.0f} mm ({m.data_source or '-'}: {source}, {file})")


def _chosen(motor: Motor, first: Motor, text: str, why: str, manufacturer: str | None) -> Motor:
    """``motor`` with the sentence saying it is not ``first``, the motor its name alone flies ("C6": the Estes
    C6), when the delay asked for ("C6-4", which the Estes C6 lacks) picked another maker's or another size's:
    a flyer who typed C6-4 for an Estes C6 would otherwise fly Apogee's 13 mm C6 unawares. A name with its
    maker ("Apogee C6-4") says which maker; another size of the same maker's is said still (AeroTech's
    "F32-15" is its 124 mm F32, the 90 mm one having 4, 6, 8 s), its file named to fly it without the warning."""
    if (motor.manufacturer, motor.diameter, motor.length) == (first.manufacturer, first.diameter, first.length) \
            or (manufacturer and motor.manufacturer != first.manufacturer):
        return motor
    base = split_designation(first.designation)[0]
    same_maker = motor.manufacturer == first.manufacturer
    size = (lambda m: f"{m.diameter * 1000:g} × {m.length * 1000:.0f} mm") if same_maker else \
        (lambda m: f"{m.diameter * 1000:g} mm")
    how = f"give its file (--motor {file_name(motor)})" if same_maker else \
        f"give the maker (\"{motor.manufacturer} {text}\")"
    said = (f"{text} flies the {motor.manufacturer} {motor.designation} ({size(motor)}, "
            f"{motor.total_impulse:.3g} N·s, delays {delays_text(motor.delays)}): the {first.manufacturer} "
            f"{first.designation} ({size(first)}), which {base} alone names, {why} "
            f"(delays {delays_text(first.delays)}); {how} to fly it without this warning")
    return replace(motor, chosen=said)


def _with_product_delays(candidates: list[Motor]) -> list[Motor]:
    """Each entry with its own files' delays (the catalogue's merge of one motor's files), but for one whose files
    list none but RASP's placeholder "0" (``delays.unlisted``: many high-power certification ``.eng`` files, kept
    apart by length from the same motor's ``.rse`` of ``6-10-14`` or ``P``): that one takes those of the bundled
    entries of its maker, designation and diameter (``delays.merged``, as a motor file's own placeholder does:
    ``with_product_delays``), said in ``Motor.delays_from``, else a bare ``K1100T`` would fly as a booster. Two
    entries that list delays keep their own: AeroTech's F32 of 90 mm (4, 6, 8 s) and of 124 mm (5, 10, 15 s) are
    two motors, and an F32-15 is the long one."""
    def product(m: Motor) -> tuple:
        return m.manufacturer, m.designation, round(m.diameter * 1000)
    groups: dict[tuple, list[Motor]] = {}
    for m in candidates:
        groups.setdefault(product(m), []).append(m)
    out = []
    for m in candidates:
        group = groups[product(m)]
        delays, said, listed = m.delays, m.delays_from, m.delays_listed
        if unlisted(m):
            delays = merged((f.delays, f.designation) for f in group)
            lenders = [f for f in group if f.delays != m.delays and not unlisted(f)]
            if lenders:
                said = (f"the bundled {m.manufacturer} {split_designation(m.designation)[0]}'s of "
                        + " and ".join(f"{f.length * 1000:.0f} mm ({file_name(f)})" for f in lenders)
                        + f", as {file_name(m)} {none_listed_why(m)}")
                listed = delays
        cases = {f.case for f in group} - {""}   # (the case too: an .rse says it, an .eng not)
        case = next(iter(cases)) if len(cases) == 1 else m.case
        out.append(m if (delays, case) == (m.delays, m.case) else
                   replace(m, delays=delays, case=case, delays_from=said, delays_listed=listed))
    return out


def file_name(m: Motor) -> str:
    """A bundled motor's file as ``windtunnel motors`` shows it ("AeroTech_F32_1.rse")."""
    from .motor_catalogue import ARCHIVE
    return m.source.removeprefix("bundled:").removeprefix(f"{ARCHIVE}/")


def _offered(candidates) -> str:
    """The delays the ``candidates`` offer; each entry's where two of one maker's differ ("4, 6, 8 for the 24 × 90 mm
    AeroTech F32 (AeroTech_F32.rse); 5, 10, 15 for the 24 × 124 mm …"): the maker does not tell those apart."""
    def listed(m: Motor) -> str:
        return ", ".join(sorted(m.delays, key=_delay_order)) or "none"
    of_maker: dict[str, set] = {}
    for m in candidates:
        of_maker.setdefault(m.manufacturer, set()).add(m.delays)
    if all(len(d) == 1 for d in of_maker.values()):
        return ", ".join(sorted({d for m in candidates for d in m.delays}, key=_delay_order))
    return "; ".join(f"{listed(m)} for the {m.diameter * 1000:g} × {m.length * 1000:.0f} mm {m.manufacturer} "
                     f"{m.designation} ({file_name(m)})" for m in candidates[:4]) + \
        (f"; {len(candidates) - 4} more" if len(candidates) > 4 else "")


def not_found(exc: KeyError, designation: str, listing: str = "windtunnel motors lists them",
              manufacturer: str | None = None) -> str:
    """What ``find``'s KeyError for ``designation`` (of ``manufacturer``, when the [motor] table gives one) tells a
    user: why, the bundled designations it is the start of ("1/2A3": 1/2A3T) or how to fly a motor the library
    lacks, and (``listing``) where to look."""
    from . import motor_names
    after = f" ({listing})" if listing else ""
    if isinstance(exc, NotOffered):   # the motor of that exact name lacks the delay: those with letters after it
        near = _similar_named(exc.text, exc.manufacturer)
        named = " or ".join(f"{n} ({m.manufacturer}, {m.diameter * 1000:g} mm)" for n, m in near[:3])
        return f"{exc.args[0]}" + (f"; did you mean {named}?" if near else "") + after
    if exc.args and exc.args[0] != designation:
        return f"{exc.args[0]}{after}"
    maker, text = _split_maker(designation.strip())
    if maker and not text.strip():   # "Estes" alone: a maker names no motor (and no designation is left to read)
        return _maker_alone(designation, maker, after)
    maker = maker or manufacturer
    try:
        base = split_designation(text)[0]
    except KeyError:
        base = ""
    from .motor_catalogue import refused
    why = refused().get(base.upper().replace(" ", ""))
    if why:
        return f"{designation!r}: its bundled file is left out (give a corrected .eng or .rse instead): {why}"
    shown = maker + " " if maker and not manufacturer else ""   # (a [motor] manufacturer is not the name's)
    if (after_it := _maker_after(designation)) is not None:   # "C6-5 Estes", "D12-5 (Estes)", "Estes:C6-5"
        return f"no motor {designation!r} in the bundled library; did you mean {after_it}?{after}"
    mended = motor_names.respelt(text)
    if mended and _names_a_motor(mended, maker):
        return f"no motor {designation!r} in the bundled library; did you mean {shown}{mended}?{after}"
    for cut in (1, 2):   # its delay's hyphen left out: "C65" for C6-5, "G8010" for G80-10
        glued = text.strip()
        if len(glued) > cut + 1 and glued[-cut - 1:].isdigit() and _names_a_motor(f"{glued[:-cut]}-{glued[-cut:]}",
                                                                                   maker):
            return (f"no motor {designation!r} in the bundled library; did you mean {shown}"
                    f"{glued[:-cut]}-{glued[-cut:]}?{after}")
    lettered = _other_letters(text, maker)
    if lettered:
        return f"no motor {designation!r} in the bundled library{lettered}{after}"
    for cut in (1, 2):   # a letter or two after its delay: "C6-5T" for C6-5, "H128W-14AT" for H128W-14A
        bare = text.strip()[:-cut]
        if text.strip()[-cut:].isalpha() and "-" in bare and _names_a_motor(bare, maker):
            return f"no motor {designation!r} in the bundled library; did you mean {shown}{bare}?{after}"
    near = _similar_named(text, maker)
    if near:   # with the maker as typed: "A3T" alone flies Estes' A3T, not the Quest one "Quest A3" is short of
        return (f"no motor {designation!r} in the bundled library; did you mean "
                f"{' or '.join(shown + n for n, _ in near[:3])}?{after}")
    near = _same_class(text, maker)
    return (f"no motor {designation!r} in the bundled library" + (f"{near}; or give" if near else ": give")
            + f" its thrust-curve file instead (.eng or .rse, from thrustcurve.org){after}")


_CLASS_THRUST = re.compile(r"(?P<cls>\d+/\d+A|[A-O])(?P<thrust>\d+)", re.IGNORECASE)


def _same_class(text: str, maker: str | None) -> str:
    """"; of its class the nearest in average thrust: Estes C6 (18 mm), …" for a designation of a class and an
    average thrust no bundled motor has ("C7-5": NAR's letter is the total impulse, the number the average thrust in
    N); "" for one that reads as no such designation."""
    try:
        typed = _CLASS_THRUST.fullmatch(split_designation(text)[0].strip())
    except KeyError:
        return ""
    if typed is None:
        return ""
    cls, thrust = typed["cls"].upper(), int(typed["thrust"])
    near: dict[str, tuple[int, set[float]]] = {}   # designation: (how far its thrust is, its diameters in mm)
    for m in library():
        found = _CLASS_THRUST.fullmatch(split_designation(m.designation)[0].strip())
        if found and found["cls"].upper() == cls and (maker is None or m.manufacturer.lower() == maker.lower()):
            near.setdefault(found.group().upper(), (abs(int(found["thrust"]) - thrust), set()))[1].add(
                round(m.diameter * 1000, 1))
    nearest = sorted(near.items(), key=lambda kv: (kv[1][0], int(_CLASS_THRUST.fullmatch(kv[0])["thrust"])))[:3]
    shown = f"{maker} " if maker else ""
    return "; of its class the nearest in average thrust: " + ", ".join(
        f"{shown}{base} ({', '.join(f'{d:g}' for d in sorted(sizes))} mm)" for base, (_, sizes) in nearest) \
        if nearest else ""


def _other_letters(text: str, maker: str | None) -> str:
    """What the catalogue's index says of a name with letters after its delay that names no motor (``_lettered_names``),
    after "no motor …": the motors an ambiguous one names, each by its file ("D7-3RCT": AeroTech's D7 and D7RC), or
    the letters it gives the motors of that designation ("F40-7T": "did you mean F40-7W?"); "" for none."""
    from .motor_names import _compact, suffixed
    parts = suffixed(text)
    if parts is None:
        return ""
    base, delay, letters = parts
    names = _lettered_names()
    found = names.get(_compact(base + letters), ())
    if found and _compact(base + letters) not in _by_base():
        listed = ", ".join(f"{m.manufacturer} {m.designation} in {file_name(m)}" for m in found[:4])
        return (f": thrustcurve.org's {base}{letters.upper()} is {len(found)} bundled motors: {listed}; give the one "
                f"meant by its file (--motor FILE)")
    offered = sorted(name[len(_compact(base)):] for name, motors in names.items() if name in _by_base()
                     and any(split_designation(m.designation)[0].upper() == base.upper() for m in motors))
    offered = [o for o in offered if _names_a_motor(f"{base}-{delay}{o}", maker)]   # (with the delay and the maker)
    shown = f"{maker} " if maker else ""
    return f"; did you mean {' or '.join(f'{shown}{base}-{delay}{o}' for o in offered)}?" if offered else ""


def _maker_alone(designation: str, maker: str, after: str) -> str:
    """What ``not_found`` says of a maker's name given as the motor: give one of its motors, as the library
    spells one."""
    example = next((m for m in library() if _of_maker(m, maker)), None)
    e_g = f', e.g. "{maker} {example.designation}"' if example else ""
    return f"{designation.strip()!r} is a motor maker's name, not a motor: give the motor's designation too{e_g}{after}"


def _similar_named(text: str, maker: str | None) -> list[tuple[str, Motor]]:
    """The library's designations ``text`` is short of letters of (``motor_names.similar``: "H128" → H128W), each
    with the delay it was written with where one is ("H128-14A" → H128W-14A, as ``motor_names.readings`` reads the
    delay), that name a motor of ``maker`` (None: any): one name each, with the motor it names (AeroTech's
    G125T-14A is filed as G125T too: "G125-14A" → G125T-14A, never G125T-14A-14A)."""
    from . import motor_names
    for reading in motor_names.readings(text.strip(), split_designation):
        if not text.strip().upper().startswith(reading.base.upper()):
            continue   # (a reading that moves a maker's letters: "1/2A3-4T" read as 1/2A3T)
        rest = text.strip()[len(reading.base):]
        near: dict[tuple, tuple[str, Motor]] = {}
        for name in motor_names.similar(reading.base, _by_base()):
            try:
                motor = _find_reading(f"{name}{rest}", maker)[0]
            except KeyError:
                continue
            near.setdefault((motor.manufacturer, motor.designation, motor.diameter), (f"{name}{rest}", motor))
        if near:
            return list(near.values())
    return []


def _maker_after(designation: str) -> str | None:
    """"Estes C6-5" for a name with its maker after it or set off by punctuation ("C6-5 Estes", "D12-5 (Estes)",
    "Estes:C6-5") where that names a bundled motor; None otherwise."""
    words = [w for w in re.split(r"[\s():,;]+", designation.strip()) if w]
    if len(words) < 2:
        return None
    for order in (words, words[1:] + words[:1]):
        maker, rest = _split_maker(" ".join(order))
        if maker and rest and " ".join(order) != designation.strip() and _names_a_motor(rest, maker):
            return f"{maker} {rest}"
    return None


def _names_a_motor(text: str, maker: str | None) -> bool:
    try:
        _find_reading(text, maker)
    except KeyError:
        return False
    return True


def _delay_order(delay: str) -> tuple:
    """Delays in the order of their seconds ("3" before "10"), a plugged one ("P") last."""
    try:
        return (0, float(delay))
    except ValueError:
        return (1, delay)


def _offers_delay(motor: Motor, delay: float) -> bool:
    """Whether ``motor`` is made with ``delay``: one it lists, or one an adjustable delay drills down to; any, for
    a motor no file lists delays of (``delays.unlisted``: the flyer's word is all there is)."""
    return any(d.replace(".", "", 1).isdigit() and float(d) == delay for d in motor.delays) or \
        (motor.adjustable is not None and 0 < delay <= motor.adjustable) or unlisted(motor)


def made_with(motor: Motor, delay: float | None) -> Motor | None:
    """The bundled entry of a bundled ``motor``'s maker, designation and diameter made with ``delay`` where ``motor``
    is not: the one the catalogue keeps apart, named for that delay (motor_catalogue._named_apart: the Estes B6-0
    booster, whose 0 s the B6 .rse lists too, the B6 entry then 2, 4, 6 s), as "B6-0" finds it; None where
    ``motor`` is made with it, is a motor file of the user's, or no such entry is."""
    if delay is None or not motor.source.startswith("bundled:") or _offers_delay(motor, delay):
        return None
    return next((m for m in same_product(motor) if _offers_delay(m, delay) and not unlisted(m)), None)


def made_with_said(motor: Motor, own: Motor, delay: float, whose: str) -> str:
    """The sentence of a ``made_with`` motor flown for ``motor``: ``whose`` names what gave the delay."""
    return (f"{whose} {delay:g} s delay of the {motor.manufacturer} {motor.designation} "
            f"({file_name(motor)}, {1000 * motor.total_mass:.1f} g, delays {delays_text(motor.delays)}) is the "
            f"bundled {own.designation}'s, a motor of its own: flown with it ({file_name(own)}, "
            f"{1000 * own.total_mass:.1f} g)")


def search(query: str = "", diameter: float | None = None) -> list[Motor]:
    """Bundled motors matching ``query`` (case-insensitive), optionally of one ``diameter`` (m, ±0.5 mm).

    A designation with a delay ("D12-5", "Estes C6-P", "1/2A3-4T") lists the motors ``find`` reads it as,
    offering that delay; a class letter ("G", "1/2A", or after a maker: "Estes E") lists that class only; anything
    else matches a maker in part, or a designation from the start of one of its words and not into a longer number
    ("C12" is not Hypertek's I205-300CC125J, nor "A8" the 1/2A8). Each with its motor's delays and named as ``find``
    names it: the product ("B6", offered with 0, 2, 4 and 6 s), not its file's one delay ("B6-0").
    """
    from .motor_names import hyphens
    return [_as_product(m, None)[0] for m in _with_product_delays(_matching(hyphens(query), diameter))]


def _matching(query: str, diameter: float | None) -> list[Motor]:
    pool = [m for m in library() if diameter is None or abs(m.diameter - diameter) <= 0.0005]
    q = query.strip().lower()
    if not q:
        return pool
    maker, text = _split_maker(query.strip())
    if maker:
        pool = [m for m in pool if m.manufacturer == maker or _of_maker(m, maker)]
        if not text:
            return pool
    if re.fullmatch(r"(1/\d+)?[a-z]", text.strip().lower()):   # a class, alone or after a maker ("Estes E")
        return [m for m in pool if m.certified_class.lower() == text.strip().lower()]
    from . import motor_names
    readings = motor_names.readings(text, split_designation)
    if any(r.delay is not None or r.plugged for r in readings):
        for r in readings:
            named = {id(m) for m in of_base(r.base)}     # its designation or a shorter name of it ("K711-WH")
            found = [m for m in _with_product_delays([m for m in pool if id(m) in named])
                     if (PLUGGED in m.delays if r.plugged else r.delay is not None and _offers_delay(m, r.delay))]
            if found:
                return found
        return []
    word = re.compile(rf"(?<![a-z0-9]){re.escape(text.lower())}(?!\d)")
    return [m for m in pool if word.search(m.designation.lower()) or (not maker and q in m.manufacturer.lower())]
