"""The rocket's size in its file's units: a length no model or high-power rocket has (``size_problem``), a design
file with no length unit (``units_missing``, its motor as a ruler), a rocket heavier than its outline full of steel
(``density_problem``), body diameters given as their radius. ``refuse_implausible`` refuses a length or a density
no rocket has on loading; ``review`` shows them as the size check."""
from __future__ import annotations

import math
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from .. import kept, units
from ..errors import InputError
from ..limits import RANGES, READINGS, fitting_unit
from ..mass import structure_parts
from ..model import BodySegment, Rocket, mesh_subject
from .finding import Finding, _launch_margin, _text, _text_in
from .mass_units import MASS_UNSAID, as_read, mass_readings, mass_unit_slip
from .motor_mount import LOOSEST_BORE, MOTOR_FIT, RULER_READINGS, holding_tube


SLENDEREST = 40.0   # length over diameter: built rockets 8–30 (a long skinny one's 35)
DENSEST = 8000.0   # kg/m³, steel: no rocket weighs more than its outline full of it (built ones: 100–1,000)


class Ruler(NamedTuple):
    """A motor as a ruler of a file's length unit: its diameter is a real length (from its file or the catalogue),
    the bore it sits in a number of the file."""
    motor: str       # its designation
    diameter: float  # m
    bore: float      # the bore's number in the file (m when read in metres)

    def holds(self, unit: str) -> bool:
        """Whether the bore read in ``unit`` takes the motor: no narrower than it, no more than LOOSEST_BORE wider."""
        bore = self.bore * units.LENGTH[unit]
        return self.diameter - MOTOR_FIT <= bore <= LOOSEST_BORE * self.diameter


def motor_ruler(body: tuple[BodySegment, ...], mount) -> Ruler | None:
    """The ruler of a design's motor (``mount``) in ``body``: its mount's bore, else that of the body tube holding
    it (``_fit``'s); None with no motor or no bore."""
    if mount is None:
        return None
    motor = mount.motor
    tube = holding_tube(body, mount.x_aft - motor.length, mount.x_aft) if mount.bore is None else None
    bore = mount.bore if tube is None else 2.0 * (tube.r_fore - (tube.structure.thickness or 0.0))
    return None if bore is None or not bore > 0 else Ruler(motor.designation, motor.diameter, bore)


def units_missing(length: float, file: str, table: bool = False, ruler: Ruler | None = None) -> None:
    """A design file with no length unit (no ``units`` table, or ``table``: one without ``length``) is read in
    metres: a size no rocket has there, or a motor (``ruler``) far from its bore there where another reading fits
    it (a 5-inch mini read as 5 m around a 13 mm motor in a 0.52 m tube), means the numbers were written in another
    unit. The error names the readings that fit the rocket's length and, where any does, its motor too."""
    r = RANGES["rocket_length_in_metres"]
    def long_enough(u: str) -> bool:   # (and short enough)
        return r.low <= length * units.LENGTH[u] <= r.high
    holds = ruler is not None and ruler.holds("m")
    if long_enough("m") and (ruler is None or holds):
        return
    middle = math.sqrt(r.low * r.high)   # the nearest reading to the middle of the range first
    lengths = sorted((u for u in READINGS if u != "m" and long_enough(u)),
                     key=lambda u: abs(math.log(length * units.LENGTH[u] / middle)))
    # the snuggest first: a 13 mm motor in a 13.1 mm bore (cm) before one loose in a 33 mm one (in)
    ruled = sorted((u for u in lengths if u in RULER_READINGS and ruler.holds(u)),
                   key=lambda u: ruler.bore * units.LENGTH[u]) if ruler is not None and not holds else []
    if long_enough("m") and not ruled:   # the motor fits no reading: motor_fit says so, in the file's numbers
        return
    # the next unit that makes it a model rocket too: 31 is 31 in or 31 cm, which only its builder knows
    fits = (ruled or lengths or ["mm"])[:2]
    def said(u: str) -> str:
        return f"{length * units.LENGTH[u]:.3g} m" + (f", a {ruler.bore * units.LENGTH[u] * 1000:.3g} mm bore"
                                                     if ruled else "")
    add = f'length = "{fits[0]}" to units' if table else f'units = {{ length = "{fits[0]}" }}'
    also = "".join(f', or "{u}" ({said(u)})' for u in fits[1:])
    bore = (f", its {ruler.diameter * 1000:.3g} mm {ruler.motor} in a {ruler.bore:.3g} m bore" if ruled else "")
    raise InputError(file, "units.length" if table else "units",
                     f"missing; in metres this rocket is {length:.4g} m long{bore} — add {add} ({said(fits[0])})"
                     f"{also}" + (": the unit you measured in" if also else ""))


def size_problem(rocket: Rocket) -> str | None:
    """Why no model or high-power rocket is this long (limits.py "rocket_length"), else None."""
    r = RANGES["rocket_length"]
    if r.low <= rocket.length <= r.high:
        return None
    what = subject(rocket)
    if what == "rocket":
        return (f"the rocket is {_text(rocket, rocket.length)} long, outside the {r.low:g}–{r.high:g} m of model and "
                "high-power rockets")
    if rocket.length < r.low:
        return None     # a part alone (a transition, a nose cone) is shorter than a rocket, and gets no verdict
    return (f"the {what} is {_text(rocket, rocket.length)} long, longer than any model or high-power rocket "
            f"({r.high:g} m)")


TYPICAL_LENGTH = 0.5   # m: the reading nearest it is named first (most model rockets are 0.3–1 m long)
SECOND_READING = 0.15  # m: another reading is named too from this length (a rocket under 15 cm is rare)


def refuse_implausible(rocket: Rocket, file: str, units_given: bool = False) -> None:
    """Refuse a rocket whose length no model or high-power rocket has (``size_error``), or that is heavier than
    its outline full of steel (``density_error``): as every command and a batch's row read a file.
    ``units_given``: the user gave --units."""
    field = ("--units" if units_given or rocket.mesh is not None else "units" if file.lower().endswith(".toml")
             else "length")
    error = size_error(rocket, field, file) or density_error(rocket, file)
    if error is not None:
        raise error


def size_error(rocket: Rocket, field: str, file: str) -> InputError | None:
    """The refusal of a rocket whose length no model or high-power rocket has: a mesh read in the wrong unit
    (--units m on a millimetre export: a 400 m rocket of 43,000 t), a design's units table off (an inch file
    declared mm: a 11 mm rocket). Every number of it would be confidently wrong; the reading that fits is named
    (``field``: --units, a design's units, or an .ork's length, which has no unit to give). None: a plausible size."""
    problem = size_problem(rocket)
    if problem is None:
        return None
    unit = rocket.length_unit
    number = units.to(rocket.length, unit)
    if subject(rocket) == "rocket":
        r, usual = RANGES["rocket_length"], RANGES["usual_rocket_length"]
        fits = [fitting_unit(number, r.low, r.high, exclude=unit, prefer=TYPICAL_LENGTH)]
        # every usual reading, the nearest first: cm numbers declared mm fit cm (0.27 m) and inches (0.686 m)
        # alike, and naming one sent a cm file to inches, a GO for a rocket 2.54 times its size
        fits += [u for u in READINGS if u not in (unit, fits[0]) and
                 SECOND_READING <= number * units.LENGTH[u] <= usual.high]
    else:   # a part alone may be shorter than any rocket: the reading its width fits an airframe in says more
        d = RANGES["airframe_diameter"]
        fits = [fitting_unit(units.to(rocket.reference_diameter, unit), d.low, d.high, exclude=unit)]
    if fits[0] is None or field == "length":
        return InputError(file, field, problem)
    how = [f"--units {u}" if field == "--units" else f'units = {{ length = "{u}" }}' for u in fits]
    said = " or ".join(f"{h} ({number * units.LENGTH[u]:.3g} m)" for h, u in zip(how, fits))
    return InputError(file, field, f"{problem}; did you mean {said}?" + (
        " (measure the rocket to tell which)" if len(fits) > 1 else ""))


def subject(rocket: Rocket) -> str:
    """What the model is, as a sentence's subject: "rocket", or a mesh's part alone ("nose cone", "part")."""
    info = rocket.mesh.info if rocket.mesh is not None else {}
    return mesh_subject(info.get("kind", "whole"), info.get("part", ""))


def _size(rocket: Rocket) -> list[Finding]:
    problem = size_problem(rocket)
    if problem is None:
        return []
    # No model rocket is this size: every number of it rests on a unit misread (the CLI refuses it on loading)
    r = RANGES["rocket_length"]
    return [Finding("size", "fail", _text(rocket, rocket.length), f"{r.low:g}–{r.high:g} m",
                    f"{problem}: check the design's units")]


def _density(rocket: Rocket) -> list[Finding]:
    """A rocket heavier than its outline full of steel (``density_problem``): a size check that fails."""
    problem = density_problem(rocket)
    if problem is None:
        return []
    density, said = problem
    return [Finding("size", "fail", f"{density:,.0f} kg/m³", f"≤ {DENSEST:,.0f} kg/m³", said, density, DENSEST,
                    "kg/m³", "at_most")]


# m a side: a mount tube's wall (BT-20's 0.33 mm) and a centering ring round it take at least this between the
# mount's bore and the body's (Estes' smallest, a 13 mm BT-5 mount in BT-20, leaves 2.5 mm); a mount within
# MOUNT_FLUSH of the body's bore is the body tube itself (a minimum-diameter rocket)
RING_ROOM = 1.5e-3
MOUNT_FLUSH = 2e-4
SLENDER = 20.0   # body diameters long: over it (Big Bertha 15, the Alpha 11), with no room for rings, a radius?


def _radius_for_diameter(rocket: Rocket) -> list[Finding]:
    """A design's body diameters given as their radius: a declared motor mount (``[motor] mount_diameter``) narrower
    than the body's bore but with no room round it for the mount's wall and centering rings (RING_ROOM), on a rocket
    over SLENDER diameters long (Big Bertha's 1.637 in written 0.8185: its 0.72 in mount 0.7 mm a side in the 0.776
    in bore, 29 diameters long, OVERSTABLE 3.71 cal, GO, for a rocket of 0.84, NO-GO). The launch margin read with
    every body diameter doubled: where the one shown passes and that reading's does not, one reading is GO and the
    other NO-GO (``Finding.undecided``); else a warning."""
    mount = rocket.motor
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml") or mount is None or \
            mount.bore is None or mount.pod is not None or rocket.pods or rocket.tube_fins:
        return []
    # (first: most rockets are not that slender, whatever their mount; no body's width, no bore to have room in)
    d = rocket.reference_diameter if rocket.body else 0.0
    if not d > 0 or rocket.length / d <= SLENDER:
        return []
    tube = holding_tube(rocket.body, mount.x_aft - mount.motor.length, mount.x_aft)
    if tube is None:
        return []
    bore = 2.0 * (tube.r_fore - (tube.structure.thickness or 0.0))
    side = (bore - mount.bore) / 2
    if not MOUNT_FLUSH <= side < RING_ROOM:
        return []
    doubled = replace(rocket, body=tuple(replace(b, r_fore=2 * b.r_fore, r_aft=2 * b.r_aft) for b in rocket.body),
                      fins=tuple(replace(f, body_radius=2 * f.body_radius) for f in rocket.fins))
    u = rocket.length_unit
    read, lowers = "", None
    margins = [] if rocket.cg_measured else [_launch_margin(r) for r in (rocket, doubled)]
    if len(margins) == 2 and None not in margins:
        read, lowers = f" (read so, the launch margin is {margins[1]:.2f} cal, not {margins[0]:.2f})", \
            margins[0] - margins[1]
    given = units.to(2 * tube.r_fore, u)
    return [Finding("size", "warn", f"{rocket.length / d:.3g} diameters", f"≤ {SLENDER:g} diameters",
                    f"'{tube.name}' is {given:.5g} {u} across, its bore {_text_in(u, bore)}: the "
                    f"{_text_in(u, mount.bore)} motor mount in it has {units.to(side, 'mm'):.2g} mm a side, no room "
                    f"for a mount tube's wall and centering rings, and the rocket is {rocket.length / d:.3g} diameters "
                    f"long (built rockets under {SLENDER:g}): radius? Each diameter is the width across, "
                    f"diameter = {2 * given:.5g}{read}", rocket.length / d, SLENDER, "", "at_most",
                    lowers=lowers, undecided=True)]


def density_problem(rocket: Rocket) -> tuple[float, str] | None:
    """(kg/m³, the sentence) of a rocket (its structure, without the motor) heavier than its outline full of steel:
    a mass in another unit (8 for 8 g in a file of kilograms, a units table without its mass). None: a plausible
    mass. A mesh checks its own (its --mass over its volume). Kept on the rocket: its refusal and its check ask."""
    return kept.on(rocket, "density_problem", lambda: _density_problem(rocket))


def _density_problem(rocket: Rocket) -> tuple[float, str] | None:
    volume = _enclosed(rocket.body)
    if rocket.mass_only or not volume > 0:
        return None
    # the design's own masses, without the motor: a motor too big for the rocket is said as such (motor_fit,
    # "reaches ahead of the nose tip"), not as a mass in another unit (a motor file's masses are checked on reading)
    parts = structure_parts(rocket)
    structure = sum([p.mass for p in parts])
    density, unit = structure / volume, rocket.mass_unit
    if not density > DENSEST:
        return None
    heaviest = max(parts, key=lambda p: p.mass, default=None)
    def weight(kg: float) -> str:
        return f"{units.plain(units.to(kg, unit, 'mass'), 4)} {unit}"
    said = (f"the rocket weighs {weight(structure)}{' without its motor' if rocket.motor is not None else ''}, more "
            "than its outline full of steel")
    hint = mass_unit_slip(rocket, lambda shed: (structure - shed) / volume <= DENSEST)
    # (an 8 g parachute's `mass = 8` in a file whose units give none; a declared unit's bare masses are read as
    # the file's, each out of scale among the others named below)
    if hint is not None and hint.read == MASS_UNSAID:
        heavy = f" (its heaviest part, '{heaviest.name}', {as_read(rocket, heaviest.mass)})" if heaviest else ""
        return density, f"{hint.read}: {said}{heavy}; {hint}"
    structure_of = getattr(heaviest.source, "structure", None) if heaviest is not None else None
    def meant(written: str) -> str | None:   # the heaviest part's mass read in the unit it was likely meant in
        return _meant(rocket, written, lambda kg: (structure - heaviest.mass + kg) / volume <= DENSEST)
    written = _written(heaviest) if heaviest is not None else ""
    if written:   # its own unit the slip ("20 kg" in a file of grams), not the units table
        fits = meant(written)
        return density, (f"{said}; its heaviest part, '{heaviest.name}', is written \"{written}\" "
                         f"({weight(heaviest.mass)}): " + (f'did you mean mass = "{fits}"?' if fits else
                                                           "is its unit a slip?"))
    if heaviest is not None:
        said += f"; its heaviest part, '{heaviest.name}', is {weight(heaviest.mass)}"
    given = structure_of is None or structure_of.mass is not None   # a mass written, not computed from a size
    if heaviest is not None and given and rocket.source.lower().endswith(".toml"):
        # a bare number in the file's unit out of scale among the others (a 5 meant as grams in a file of kg)
        fits = meant(f"{units.to(heaviest.mass, unit, 'mass'):g} {unit}")
        if fits:
            return density, said + f': did you mean mass = "{fits}" for it?'
    if structure_of is not None and structure_of.mass is None:   # computed from its size and material: a length
        # slip (fins 50 cm out in a file of metres, diameters in cm in a mm file) weighs it so
        return density, said + " from its size and material: is a size of it in another unit?"
    wide = 2.0 * max(max(seg.r_fore, seg.r_aft) for seg in rocket.body)
    if rocket.length > SLENDEREST * wide:   # 2.4 for 24 mm: an outline too thin to hold what it carries
        said += (f": are its diameters in another unit ({_text(rocket, rocket.length)} long, {_text(rocket, wide)} "
                 "across), or is a mass?")
        return density, said
    said += ": is a mass in another unit?"
    if rocket.source.lower().endswith(".toml") and rocket.mass_unit == "kg":   # (a table that says g is no cause)
        said += ' (a design\'s units table gives masses in kg unless it says mass = "g")'
    return density, said


def _written(part) -> str:
    """A part's mass (``mass.Part``) as written with its own unit ("20 kg"), else ""."""
    return getattr(part.source, "written", "") or getattr(getattr(part.source, "structure", None), "written", "")


def _meant(rocket: Rocket, written: str, fits) -> str | None:
    """The mass ``written`` with its own unit ("20 kg") in the unit it was likely meant in ("20 g"): the file's own
    mass unit, else grams or ounces (``mass_readings``), the first for which ``fits(kg)``; None: none does."""
    number, unit = units.split(written, rocket.mass_unit)
    others = [u for u in dict.fromkeys((rocket.mass_unit, *mass_readings(rocket.length_unit, lambda kg_per: True)))
              if u != unit]
    return next((f"{number:g} {u}" for u in others if fits(number * units.MASS[u])), None)


def density_error(rocket: Rocket, file: str) -> InputError | None:
    """The refusal of a rocket heavier than its outline full of steel: every margin of it would be confidently
    wrong, as a rocket of no plausible length's (``size_error``). None: a plausible mass."""
    problem = density_problem(rocket)
    return None if problem is None else InputError(file, "mass", problem[1])


@kept.by_value(64)
def _enclosed(body: tuple[BodySegment, ...], lo: float = -math.inf, hi: float = math.inf) -> float:
    """The volume, m³, inside the body's outline (the solid of revolution of its profile), between ``lo`` and
    ``hi`` from the nose tip (default: all of it)."""
    total = 0.0
    for s in body:
        a, b = max(s.x0, lo), min(s.x1, hi)
        if not b > a:
            continue
        x = s.stations()
        if a > s.x0 or b < s.x1:   # a part cut by the bounds: its own stations between them, and its ends
            x = np.concatenate(([a], x[(x > a) & (x < b)], [b]))
        area = np.pi * s.radius(x) ** 2
        total += float(np.sum(0.5 * (area[1:] + area[:-1]) * np.diff(x)))   # the trapezoid rule
    return total
