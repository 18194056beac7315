"""RASP .eng motor files (thrustcurve.org format) and the bundled motor library.

Header: ``designation diameter_mm length_mm delays propellant_kg total_kg maker``, then ``time thrust``
pairs ending at zero thrust; ``;`` starts a comment. A file may hold several motors.
"""
from __future__ import annotations

import math
import re
from functools import lru_cache
from importlib import resources
from pathlib import Path

from .. import limits
from ..errors import InputError
from ..model import Motor
from .curve import in_time_order, later_of_repeated_times
from .delays import PLUGGED, normalise_delays
from .files import is_number

G0 = 9.80665    # m/s²: the standard gravity that turns N·s per kg into seconds of specific impulse

# Maker codes of RASP/RockSim files → one spelling per maker (thrustcurve.org's abbreviations; "EM" is Ellis
# Mountain, not Estes: its E12 is a 41 N·s class F motor, the Estes E12 about 30 N·s).
MAKERS = {
    "E": "Estes", "ES": "Estes", "ESTES": "Estes", "EM": "Ellis Mountain", "ELLIS": "Ellis Mountain",
    "AT": "AeroTech", "A": "AeroTech", "AEROTECH": "AeroTech", "AP": "Apogee", "APOGEE": "Apogee",
    "Q": "Quest", "QU": "Quest", "QUEST": "Quest", "CT": "Cesaroni", "CTI": "Cesaroni", "PR": "Cesaroni",
    "CESARONI": "Cesaroni", "LOKI": "Loki Research", "LR": "Loki Research", "KS": "Klima", "KLIMA": "Klima",
    "RATT": "RATT Works", "HY": "Hypertek", "HT": "Hypertek", "HYPERTEK": "Hypertek", "RR": "Roadrunner",
    "ROADRUNNER": "Roadrunner", "PML": "Public Missiles", "AMW": "Animal Motor Works",
    "ANIMAL MOTOR WORKS": "Animal Motor Works", "KBA": "Kosdon by AeroTech", "CE": "Contrail",
    "CONTRAIL": "Contrail", "SF": "WECO Feuerwerk", "WECO": "WECO Feuerwerk", "SCR": "Southern Cross Rocketry",
}
_DELAY_SUFFIX = re.compile(r"^(?P<base>.+?)(?:-(?P<delay>\d+(?:\.\d+)?|P))?$", re.IGNORECASE)


def parse_eng(text: str, source: str = "", strict: bool = True) -> list[Motor]:
    """All motors in a RASP file; raises InputError naming the line that is wrong.

    With ``strict=False`` (the bundled 884-motor database) a malformed motor is skipped instead.
    """
    motors: list[Motor] = []
    header: list[str] | None = None
    points: list[tuple[float, float]] = []
    lines: list[int] = []      # the line of each point, for messages
    header_line = 0

    def finish() -> None:
        if header is None:
            return
        try:
            if not points:
                raise InputError(source, f"line {header_line}", f"motor {header[0]} has no thrust points")
            motors.append(_make_motor(header, points, lines, source, header_line))
        except InputError:
            if strict:
                raise

    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        fields = line.split()
        if is_number(fields[0]) and header is not None:
            if len(fields) != 2 or not is_number(fields[1]):
                raise InputError(source, f"line {number}", f"expected 'time thrust', got {line!r}")
            points.append((float(fields[0]), float(fields[1])))
            lines.append(number)
            continue
        finish()
        if len(fields) < 7 or not all(is_number(f) for f in fields[1:3] + fields[4:6]):
            raise InputError(source, f"line {number}",
                             "expected a RASP header 'name diameter_mm length_mm delays propellant_kg total_kg maker'")
        header, points, lines, header_line = fields, [], [], number
    finish()
    if not motors:
        raise InputError(source, "", "no motor found (not a RASP .eng file?)")
    return motors


def _make_motor(header: list[str], points: list[tuple[float, float]], lines: list[int], source: str,
                line: int) -> Motor:
    name, dia, length, delays, prop, total, maker = header[:7]
    where = f"motor {name} (line {line})"
    limits.check_count("thrust_points", len(points), source, where)
    points, reordered = in_time_order(points, [f"line {n}" for n in lines], source, f"motor {name}")
    points = later_of_repeated_times(points)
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
    limits.check("motor_diameter", float(dia) / 1000.0, source, f"{where} diameter")
    limits.check("motor_length", float(length) / 1000.0, source, f"{where} length")
    if not 0 <= prop_kg <= total_kg:
        raise InputError(source, where,
                         f"propellant mass {prop_kg} kg must be between 0 and the total mass {total_kg} kg")
    if thrusts[-1] != 0.0:  # RASP curves end at zero thrust; close one that does not
        times.append(times[-1] + 1e-3)
        thrusts.append(0.0)
    return physical(Motor(designation=name, manufacturer=maker_name(maker),
                          diameter=float(dia) / 1000.0, length=float(length) / 1000.0,
                          delays=normalise_delays(delays.split("-")), propellant_mass=prop_kg, total_mass=total_kg,
                          time=tuple(times), thrust=tuple(thrusts), source=source,
                          notes=(reordered,) if reordered else ()), source, where)


def physical(motor: Motor, source: str, where: str) -> Motor:
    """``motor`` if its masses can be a motor's, else an InputError naming the number that cannot be.

    Two bounds no real motor crosses, of the 2,600 published curves: its mass over the cylinder it fills
    (0.4–4.8 g/cm³ in the files; steel is 7.9, and a motor is a case of propellant about 1.8), and the
    impulse per kilogram of the whole motor (8–160 s of specific impulse; the best amateur propellants
    give about 250–265 s by propellant mass alone: Sutton & Biblarz, Rocket Propulsion Elements).
    Outside them a mass is in the wrong unit or misplaced by a decimal: thrustcurve.org's Quest D8 .eng
    (454 g for a 24 × 70 mm motor: 14 g/cm³, denser than lead), the database's Hist J125 (2.4 g for
    1,233 N·s)."""
    import math
    volume = math.pi * motor.diameter ** 2 / 4.0 * motor.length
    density = motor.total_mass / volume
    if not limits.RANGES["motor_density"].low <= density <= limits.RANGES["motor_density"].high:
        raise InputError(source, f"{where} total mass", f"{motor.total_mass * 1000:.4g} g in a "
                         f"{motor.diameter * 1000:g} × {motor.length * 1000:g} mm motor is "
                         f"{density / 1000:.3g} g/cm³ (published motors: 0.4–5 g/cm³): is the mass, the diameter or "
                         "the length in another unit?")
    isp = motor.total_impulse / (motor.total_mass * G0)
    if isp > limits.RANGES["motor_specific_impulse"].high:
        raise InputError(source, f"{where} total mass", f"{motor.total_mass * 1000:.4g} g cannot deliver the "
                         f"curve's {motor.total_impulse:.4g} N·s ({isp:.0f} s of specific impulse for the whole "
                         "motor; real motors give at most about 160): is the mass in another unit?")
    return motor


# Longer spellings in the published files (underscores and hyphens read as spaces, case ignored).
MAKER_SPELLINGS = {
    "cesaroni technology inc.": "Cesaroni", "cesaroni technology inc": "Cesaroni", "ces": "Cesaroni",
    "contrail rockets": "Contrail", "kosdon by aerotech": "Kosdon by AeroTech", "ellis mountain": "Ellis Mountain",
    "gorilla rocket motors": "Gorilla Rocket Motors", "gorilla motors": "Gorilla Rocket Motors",
    "gorilla": "Gorilla Rocket Motors", "ratt works": "RATT Works", "roadrunner rocketry": "Roadrunner",
    "amw/prox": "AMW ProX", "amw prox": "AMW ProX", "srs": "Sky Ripper Systems", "sky ripper systems": "Sky Ripper Systems",
    "west coast hybrids": "West Coast Hybrids", "wch": "West Coast Hybrids", "propulsion polymers": "Propulsion Polymers",
    "pp": "Propulsion Polymers", "rv": "Rocketvision", "rocketvision": "Rocketvision", "animal": "Animal Motor Works",
    "kos": "Kosdon", "kosdon": "Kosdon", "aero": "AeroTech", "at rms": "AeroTech", "at/rcs": "AeroTech",
    "aerotech/rcs": "AeroTech", "rcs/aerotech": "AeroTech", "loki": "Loki Research", "lr ex": "Loki Research",
}


def maker_name(code: str) -> str:
    """One spelling per maker: "AT", "Aerotech", "AeroTech" are AeroTech; "Contrail_Rockets" is Contrail."""
    code = code.strip()
    spaced = " ".join(code.replace("_", " ").replace("-", " ").split())
    return MAKERS.get(code.upper()) or MAKERS.get(spaced.upper()) or MAKER_SPELLINGS.get(spaced.lower(), spaced)


def load_eng(path: str | Path) -> Motor:
    """The motor of a RASP file."""
    from . import files
    return only_motor(parse_eng(files.read_text(path, "motor file", lenient=True), str(path)), str(path))


def only_motor(found: list[Motor], source: str) -> Motor:
    """The one motor a file given as a rocket's motor holds; a file of several different motors (a
    concatenated database) is refused, naming them, rather than flying whichever comes first."""
    names = list(dict.fromkeys(m.designation for m in found))
    if len(names) > 1:
        shown = ", ".join(names[:5]) + (f", … ({len(names)} in all)" if len(names) > 5 else "")
        raise InputError(source, "", f"holds {len(names)} different motors ({shown}): keep the one to fly in a "
                                     "file of its own, or give its designation (windtunnel motors lists them)")
    return found[0]


@lru_cache(maxsize=1)
def library() -> tuple[Motor, ...]:
    """Every bundled motor, merged and de-duplicated (inputs/motor_catalogue.py; cached after first use)."""
    from . import motor_catalogue
    return motor_catalogue.load()


@lru_cache(maxsize=1)
def _by_base() -> dict[str, tuple[Motor, ...]]:
    """The library's motors by designation without its delay, upper case ("C6"), in library order: ``find``
    looks a design's motor up in every sweep variant, so the ~1,300 designations are split once."""
    index: dict[str, list[Motor]] = {}
    for m in library():
        index.setdefault(split_designation(m.designation)[0].upper(), []).append(m)
    return {base: tuple(found) for base, found in index.items()}


@lru_cache(maxsize=1)
def _makers() -> tuple[str, ...]:
    """The library's maker names, longest first: a name that begins another maker's is tried after it."""
    return tuple(sorted({m.manufacturer for m in library()}, key=len, reverse=True))


def of_base(base: str) -> tuple[Motor, ...]:
    """The bundled motors of designation ``base`` (no delay; any case, spaces ignored), in library order."""
    return _by_base().get(base.upper().replace(" ", ""), ())


def bundled_file(name: str) -> Path | None:
    path = resources.files("windtunnel") / "data" / "motors" / name
    return Path(str(path)) if path.is_file() else None


def split_designation(designation: str) -> tuple[str, float | None]:
    """``"C6-5"`` → ("C6", 5.0); ``"C6"`` → ("C6", None); ``"G80-P"`` → ("G80", None)."""
    m = _DELAY_SUFFIX.match(designation.strip())
    if m is None:
        raise KeyError(designation)     # an empty designation names no motor
    delay = m.group("delay")
    return m.group("base"), (float(delay) if delay and delay.upper() != "P" else None)


def find(designation: str, manufacturer: str | None = None) -> tuple[Motor, float | None]:
    """Look a motor up in the bundled library by designation (and maker); returns it with the delay asked for."""
    if manufacturer is None:              # "Estes C6-5", the maker's name as it is printed on the motor
        text = designation.strip()
        for maker in _makers():
            if text.lower().startswith(maker.lower() + " "):
                try:
                    return find(text[len(maker):].strip(), maker)
                except KeyError as exc:   # named as the user wrote it
                    raise KeyError(designation if exc.args[0] == text[len(maker):].strip() else exc.args[0]) from None
    base, delay = split_designation(designation)
    candidates = of_base(base)
    if manufacturer:
        candidates = [m for m in candidates if m.manufacturer.lower().startswith(manufacturer.lower())]
    if not candidates:
        raise KeyError(designation)
    if delay is not None:
        with_delay = [m for m in candidates if _offers_delay(m, delay)]
        if not with_delay:
            offered = sorted({d for m in candidates for d in m.delays}, key=_delay_order)
            raise KeyError(f"{designation}: no bundled {(manufacturer + ' ') if manufacturer else ''}{base} offers a "
                           f"{delay:g} s delay (delays: {', '.join(offered)})")
        candidates = with_delay
    return candidates[0], delay


def not_found(exc: KeyError, designation: str) -> str:
    """What ``find``'s KeyError for ``designation`` tells a user, with where to look."""
    detail = (exc.args[0] if exc.args and exc.args[0] != designation
              else f"no motor {designation!r} in the bundled library")
    return f"{detail} (windtunnel motors lists them)"


def _delay_order(delay: str) -> tuple:
    """Delays in the order of their seconds ("3" before "10"), a plugged one ("P") last."""
    try:
        return (0, float(delay))
    except ValueError:
        return (1, delay)


def _offers_delay(motor: Motor, delay: float) -> bool:
    return any(d.replace(".", "", 1).isdigit() and float(d) == delay for d in motor.delays)


def search(query: str = "", diameter: float | None = None) -> list[Motor]:
    """Bundled motors matching ``query`` (case-insensitive), optionally of one ``diameter`` (m, ±0.5 mm).

    A designation with a delay ("D12-5") lists the motors of that designation offering that delay; a bare
    class letter ("G", "1/2A") lists that class only; anything else matches part of a designation or maker.
    """
    q = query.strip().lower()
    class_only = re.fullmatch(r"(1/\d+)?[a-z]", q) is not None
    base, delay = split_designation(query) if q else ("", None)
    with_delay = q and delay is not None or q.upper().endswith("-P")
    found = []
    for m in library():
        if diameter is not None and abs(m.diameter - diameter) > 0.0005:
            continue
        if class_only:
            ok = q == m.impulse_class.lower()
        elif with_delay:
            ok = split_designation(m.designation)[0].upper() == base.upper().replace(" ", "") and (
                PLUGGED in m.delays if delay is None else _offers_delay(m, delay))
        else:
            ok = not q or q in m.designation.lower() or q in m.manufacturer.lower() or q == m.impulse_class.lower()
        if ok:
            found.append(m)
    return found
