"""Bare masses read in another unit than meant: masses written as bare numbers, read in kg for want of a units mass
(or in the one declared), that make the rocket implausible where another reading does not: the hint to write
(``mass_unit_slip``), and a part outweighing the rest of the rocket (``heavy_part``)."""
from __future__ import annotations

import math

from .. import units
from ..mass import motor_part, structure_parts
from ..model import Rocket
from .finding import Finding, IMPERIAL, units_table_of, written_unit


FEATHER = 1e-4    # kg: 0.1 g, a mass item under it is none a rocket carries (a strip of tape weighs 0.2 g)
# A bare mass in a file whose units give none is read in kg; written in grams or ounces, it reads 1,000 or 35 times
# too heavy (lb, 2.2 times, is too near kg to tell). Ounces first in a file of inches or feet, as its builder weighs.
MASS_READINGS = ("g", "oz")
MASS_UNSAID = "no mass unit is given (units has no mass), so bare masses are read in kg"


def mass_readings(length_unit: str, fits, read_in: str = "kg") -> list[str]:
    """The units of ``MASS_READINGS`` lighter than ``read_in`` a bare mass read in it was likely written in: those
    for which ``fits(kg per unit read)`` (the rocket, its bare masses read in that unit, is plausible), in the order
    its builder would weigh in."""
    order = MASS_READINGS[::-1] if length_unit in IMPERIAL else MASS_READINGS
    return [u for u in order if units.MASS[u] < units.MASS[read_in] and fits(units.MASS[u] / units.MASS[read_in])]


class UnitHint(str):
    """A mass unit's hint ("did you mean units = { … mass = "g" }?") that says how its bare masses were read
    (``read``: MASS_UNSAID, or the units table's declared unit), the words put before it."""
    read: str


def bare_read(rocket: Rocket) -> str:
    """The unit the rocket's bare masses were read in: kg for want of a units mass, else the one its table
    declares (one file's: a design's, or a mesh's --with file's)."""
    return next((u for p in bare_parts(rocket) for u in [_bare_in(p)] if u), "kg")


def _bare_in(part) -> str:
    return getattr(part.source, "bare_in", "") or getattr(getattr(part.source, "structure", None), "bare_in", "")


def as_read(rocket: Rocket, kg: float) -> str:
    """A bare mass as its file gives it: "0.227 kg" read for want of a unit, "8 oz (227 g)" in a declared one."""
    u = bare_read(rocket)
    return f"{units.plain(kg)} kg" if u == "kg" else f"{units.plain(kg / units.MASS[u])} {u} ({units.mass_words(kg)})"


def mass_unit_hint(length_unit: str, readings: list[str], where: str = "") -> str:
    """'did you mean units = { length = "in", mass = "oz" } (or mass = "g")?': the units table to write (``where``:
    the file it goes in, when it is not the one the message names: ``units_table_of``)."""
    length = f'length = "{length_unit}", ' if length_unit != "m" else ""
    return (f'did you mean units = {{ {length}mass = "{readings[0]}" }}'
            + "".join(f' (or mass = "{u}")' for u in readings[1:]) + f"{where}?")


def bare_parts(rocket: Rocket) -> list:
    """The rocket's parts (``mass.Part``) whose masses were written as bare numbers in a file whose units give no
    mass (read as kg), or in one whose units declare it (read in that unit: ``bare_read``)."""
    return [p for p in structure_parts(rocket) if getattr(p.source, "bare_kg", False)
            or getattr(getattr(p.source, "structure", None), "bare_kg", False) or _bare_in(p)]


def bare_kg(rocket: Rocket) -> float:
    """The kg of the rocket's masses written as bare numbers in a file whose units give no mass (read as kg)."""
    return sum(p.mass for p in bare_parts(rocket))


def mass_unit_slip(rocket: Rocket, fits, alone=None) -> str | None:
    """The hint to write a mass unit where the rocket's bare kg masses make it implausible and another reading of
    them does not: ``fits(kg)`` says whether it is plausible with that many kg taken off it (``alone``: the same
    where only the heaviest bare part is read anew, by default ``fits``). The file's units table
    (``mass_unit_hint``) where every bare mass read in a unit fits; where that makes one lighter than anything a
    rocket carries (FEATHER: 0.012 for a 12 g chute, meant in kg, read as 12 mg) but the heaviest alone read in it
    fits, that part (``part_unit_hint``: a bare 20 meant as grams beside masses rightly in kg was "did you mean
    units = { length = "mm", mass = "oz" }?", 20 oz that a C6 never lifts). Each unit in the order its builder
    weighs in (g first in a metric file): the whole file's reading, then the one part's. None: no bare masses, or
    no reading that fits."""
    parts, unit, read_in = bare_parts(rocket), written_unit(rocket), bare_read(rocket)
    bare = sum(p.mass for p in parts)
    if not bare > 0 or unit is None:
        return None
    lightest = min(p.mass for p in parts if p.mass > 0)
    heaviest = max(parts, key=lambda p: p.mass)
    def all_read(kg_per: float) -> bool:
        return lightest * kg_per >= FEATHER and fits(bare * (1.0 - kg_per))
    def one_read(kg_per: float) -> bool:   # (a single bare part: its reading is the file's)
        return len(parts) > 1 and (alone or fits)(heaviest.mass * (1.0 - kg_per))
    read = mass_readings(unit, all_read, read_in)
    hint = None
    for u in mass_readings(unit, lambda kg_per: True, read_in):
        if u in read:
            hint = mass_unit_hint(unit, read[read.index(u):], units_table_of(rocket))
        elif one_read(units.MASS[u] / units.MASS[read_in]):
            hint = part_unit_hint(heaviest.name, heaviest.mass / units.MASS[read_in], u, units_table_of(rocket))
        if hint is not None:
            said = UnitHint(hint)
            said.read = f'units gives mass = "{read_in}", so bare masses are read in {read_in}' \
                if any(_bare_in(p) for p in parts) else MASS_UNSAID
            return said
    return None


def part_unit_hint(name: str, number: float, unit: str, where: str = "") -> str:
    """'did you mean mass = "20 g" for 'nose weight'?': one bare mass (``number`` as written) with its unit."""
    return f'did you mean mass = "{number:g} {unit}" for \'{name}\'{where}?'


HEAVIEST = 3.0   # times the rest of the rocket, its motor too: no part a rocket carries outweighs it so (an
                 # Egglofter's egg, a heavy payload, is about half of the rest; a nose weight a fraction)


def _launch_kg(rocket: Rocket) -> float:
    """The rocket's mass at lift-off, kg: its structure and its motor."""
    motor = motor_part(rocket, None)
    return sum([p.mass for p in structure_parts(rocket)]) + (motor.mass if motor is not None else 0.0)


def outweighing_slip(rocket: Rocket, fits) -> str | None:
    """``mass_unit_slip`` where the bare masses also outweigh the rest of the rocket (its motor too) HEAVIEST times:
    a check merely near its limit (a rail exit at 13.9 m/s with a 60 g payload written 0.06) is no sign of a slip
    of the unit by itself; 0.3 oz of parachute read as 300 g on a 42 g kit is."""
    bare = bare_kg(rocket)
    if not bare > HEAVIEST * (_launch_kg(rocket) - bare):
        return None
    return mass_unit_slip(rocket, fits)


def heavy_part(rocket: Rocket) -> list[Finding]:
    """A part whose mass, a bare number read in kg for want of a units mass, is over HEAVIEST times the rest of the
    rocket where its unit's other readings are not: that unit is the slip to name (a 0.3 oz parachute's
    `mass = 0.3` in an inch file read 300 g, 7 times the rest of a BT-50 kit: a margin of 7.53 cal for 3.04, and
    "use a longer rail or a motor with more thrust")."""
    total = _launch_kg(rocket)
    # (no part at all outweighing the rest so, no bare one does: asked first, as most rockets' parts are not)
    top = max([p.mass for p in structure_parts(rocket)], default=0.0)
    if not top > HEAVIEST * (total - top):
        return []
    parts = bare_parts(rocket)
    if not parts:
        return []
    motor = rocket.motor is not None
    heaviest, bare = max(parts, key=lambda p: p.mass), sum([p.mass for p in parts])
    rest = total - heaviest.mass
    if not heaviest.mass > HEAVIEST * rest:
        return []
    def fits(shed: float) -> bool:   # each bare mass read in another unit: ``shed`` of them taken off, in proportion
        part = heaviest.mass * (1.0 - shed / bare)
        return part <= HEAVIEST * (total - shed - part)
    def alone(shed: float) -> bool:   # the heaviest alone read in another unit: ``shed`` taken off it
        return heaviest.mass - shed <= HEAVIEST * rest
    hint = mass_unit_slip(rocket, fits, alone)
    if hint is None:
        return []
    times = heaviest.mass / rest if rest > 0 else math.inf
    return [Finding("size", "warn", f"{times:.3g} ×", f"≤ {HEAVIEST:g} × the rest",
                    f"{hint.read}: '{heaviest.name}' is {as_read(rocket, heaviest.mass)}, {times:.3g} times the rest "
                    f"of the rocket ({units.mass_words(rest)}{' with its motor' if motor else ''}); {hint}", times,
                    HEAVIEST, "", "at_most")]
