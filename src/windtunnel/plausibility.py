"""Is this a rocket that could be built? Checks of a ``Rocket`` against itself, for every input format.

Each input checks its own numbers' ranges (``limits.py``); what only makes sense for the whole rocket is
here: its size, whether the motor fits the tube it goes into, whether the fins stand on the body, and
whether neighbouring body parts meet. Each finding is a ``Finding`` that ``checks.assess`` shows as a check
(``fail`` makes the analysis no-go); the units slip of a design file is an ``InputError`` at load time
(``units_missing``), since every number of such a file is read in the wrong unit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from . import geometry, kept, materials, units
from .mass import Part, body_part, fin_part, launch_and_burnout, motor_part, structure_parts, tube_fin_part
from .errors import InputError
from .inputs.curve import UNCLOSED, ZERO_TAIL
from .limits import FOAM_LIGHTEST, LB_FT3, RANGES, READINGS, fitting_unit, light_density, reading_near
from .model import (STORED_SIMULATION, BodySegment, Rocket, TubeFinSet, body_radius_at, impulse_class_number,
                    mesh_subject, named_class, named_thrust, part_alone, touching_radius)
from .stability import Thresholds
from .tube_pod_overlap import APART

WIDE_BORE = 1.15       # a bore this much wider than the motor, with no mount tube, leaves it loose
DIAMETER_STEP = 0.01   # relative step between neighbouring body parts that counts as a mismatch
TAPER_SHARE, TAPER_STEP = 0.05, 0.02   # fins on a taper: over 5 % of the root chord, 2 % of the body radius
FIN_SPAN = 6.0    # body diameters: no model rocket's fins reach further (built: under 3; an Estes Big Bertha's 1.2)
FIN_WIDE = 3.0    # ... and from this many a design's span is warned of: the fins' width tip to tip, 2s + d, typed?
# ... and from this many it is said (info; a warning where the tip-to-tip reading flips the verdict): the bundled
# examples and OpenRocket's reference files span 0.2–2.4 diameters (a three-stage booster's 2.42), a Centuri Arrow
# 300's 2.8; LOC-IV-like 3.5 in fins on a 4 in tube typed as their 11 in width read 2.75 and GO for NO-GO
FIN_TIPWIDE = 2.5
SLENDEREST = 40.0   # length over diameter: built rockets 8–30 (a long skinny one's 35)
# Fins' tips trailing the aft end by more than this many root chords, and as many body diameters: a slip of the sweep
# or the tip chord (sweep 200 for 20). Built swept fins trail it by half a root chord at most (OpenRocket's
# examples: 25 mm on a 51 mm root, over a 25 mm tube), their tips unsupported, and the first to break on landing.
FIN_BEHIND = 1.0
FIN_TRAIL = 0.5   # ... more than half of them, as no built one does (OpenRocket's default fins trail by half): warned
# m: a mesh's lengths held to those limits are its float32 vertices' and fitted outlines' (a design's tips exactly one
# root chord behind, exported, read 30.000001 mm behind on a 29.9998 mm root: a fail its design does not have)
MESH_SLACK = 1e-5
FIN_TIP = 2.0     # a tip chord over this many root chords (built: 0–1, a reverse taper a little over 1): 150 for 15?
NOSE_FINENESS = 12.0   # a nose longer than this many base diameters (built noses: 1–8; a blunt one 0.5)
# ... and one shorter than this many, half a hemisphere's 0.5 (the bluntest nose cones built, a scale model's round
# cap), is a length written in calibers or another unit (3 for a 3-caliber cone on a 24 mm body: a 3 mm cone)
NOSE_STUBBY = 0.25
DENSEST = 8000.0   # kg/m³, steel: no rocket weighs more than its outline full of it (built ones: 100–1,000)
FEATHER = 1e-4    # kg: 0.1 g, a mass item under it is none a rocket carries (a strip of tape weighs 0.2 g)
FIN_BLOCK = 0.3   # a fin thicker than this share of its root chord is a block: built fins are 2–12 % (1/8 in balsa
#                   on a 2 in root, 1/2 in plywood on a high-power one's 6 in)
FIN_FILM = 1e-4   # m: a fin thinner than paper (0.1 mm) is a slip of the unit; built fins: card 0.3 mm and up
FIN_BUILT = (3e-4, 0.015)   # m: fin thicknesses built, card to high-power plywood (a thin one's unit hint)
# m: walls built (a thin one's unit hint): a clear payload tube's 0.25 mm and the Estes BT-20's 0.33 mm (0.710 in
# inside, 0.736 in outside) to a high-power fibreglass tube's or printed nose's few millimetres
WALL_BUILT = (2.5e-4, 0.01)
# Of the root chord: a fin thicker than this share is no fin built. OpenRocket's example files' fin sets are
# 1.3–8.5 % (the Wings 2.36 mm on 178 mm, the Horizontal stabilizer 2.36 mm on 27.9 mm; a Cockpit stood in by a
# fin 14 %); the Estes Alpha III's 2.4 mm on 64 mm 3.8 %.
FIN_SHARE = 0.15
FIN_THIN = 0.005   # ... and thinner than this share none is either (1/32 in plywood on a 4 in root: 0.8 %)
# m: the sheets fins are cut from, balsa, plywood and G10 in inch sizes (1/32–1/2 in) and metric ones (0.5–12 mm):
# a small fin of one is built over FIN_SHARE (1/8 in balsa canards on a 1/2 in root: 25 %), never a unit's slip
FIN_STOCK = (*(n / 32 * 0.0254 for n in (1, 2, 3, 4, 5, 6, 8, 10, 12, 16)),
             *(mm / 1000 for mm in (0.5, 0.8, 1, 1.5, 1.6, 2, 2.5, 3, 4, 5, 6, 8, 10, 12)))


@dataclass(frozen=True)
class Finding:
    name: str        # the check it belongs to: size | motor_fit | fins | body
    status: str      # fail | warn | info
    value: str
    limit: str
    message: str
    number: float | None = None      # the value as a number in ``unit`` (checks.Check)
    bound: float | None = None       # the limit as a number
    unit: str = ""
    comparison: str | None = None    # what the limit demands: "at_most", …
    # cal: how far the finding's other reading (a unit slip's, a span read tip to tip, a step's lift the CP leaves
    # out) takes the launch margin down; ``checks.assess`` judges it against the required margin: where the margin
    # shown passes and the other reading's does not, a verdict that flips must not stay GO (``_reading_flips``)
    lowers: float | None = None
    # what a flip makes it: False, the margin shown is known to be overstated (a fail); True, which reading is
    # meant only its builder knows (ready incomplete: one reading GO, the other NO-GO)
    undecided: bool = False


# m: how far a bore may be under a motor's diameter and still take it. A motor's diameter is its nominal class,
# in whole millimetres in RASP files and the thrustcurve.org catalogue; the tubes sold for a class are written to
# the inch: 29 mm motors fly in mount tubes of 1.14 in bore (28.956 mm, 0.044 mm under), 18 mm ones in BT-20
# (0.710 in, 18.03 mm). 0.1 mm takes those and no bore that is really a size smaller (0.5 mm and more).
MOTOR_FIT = 1e-4
LOOSEST_BORE = 3.0   # motor diameters: the widest bore built round one (an 18 mm motor loose in a BT-60's 41 mm)
RULER_READINGS = ("mm", "cm", "in")   # a motor's other readings: feet is too near metres (3.3×) to tell a loose bore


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


def review(rocket: Rocket) -> tuple[Finding, ...]:
    """Every finding about the rocket as a whole (empty for a clean design)."""
    if rocket.mesh is not None:   # (its findings read the mesh's own description)
        return (*_size(rocket), *motor_fit(rocket), *motor_curve(rocket), *motor_mass(rocket), *_fins(rocket),
                *_close_fins(rocket), *_canards(rocket), *_body(rocket), *_steps(rocket),
                *_crammed(rocket.body, rocket.masses, written_unit(rocket), rocket.length_unit, rocket.pods,
                          units_table_of(rocket)),   # (--with's)
                *_twin_masses(rocket), *heavy_part(rocket))
    ahead, after = _unfinned(_Unfinned(rocket.body, rocket.length, rocket.motor, rocket.length_unit, rocket.source,
                                       rocket.unlit_motors, rocket.pod_motors, masses=rocket.masses))
    # (a radius typed as the diameter before the fins' span, which it makes look long)
    return (*ahead, *motor_mass(rocket), *_density(rocket), *_radius_for_diameter(rocket), *_fins(rocket),
            *_close_fins(rocket), *_canards(rocket), *_tube_fins(rocket), *_long_tube_fins(rocket), *after,
            *_swapped_ends(rocket),
            *_steps(rocket), *_walls(rocket),
            *solid_shells(rocket), *_guides(rocket),
            *_pods(rocket), *_featherweights(rocket), *_light_densities(rocket), *_weighed_masses(rocket),
            *_part_cg_origins(rocket), *_whole_rocket_masses(rocket),   # (before the sharper findings of an item)
            *_heavy_bare_masses(rocket),
            *_crammed(rocket.body, rocket.masses, written_unit(rocket), rocket.length_unit, rocket.pods),
            *_twin_masses(rocket), *heavy_part(rocket))


class _Unfinned(NamedTuple):
    """What of a rocket (not a mesh's) the findings other than its fins' read, as the rocket's fields: its body
    and length, motors, unit, source and masses (what a motor past its mount runs into)."""
    body: tuple
    length: float
    motor: object
    length_unit: str
    source: str
    unlit_motors: tuple = ()
    pod_motors: tuple = ()
    mesh: None = None
    masses: tuple = ()


@kept.by_value(64)   # a sweep of the fins has the same body and motor in every variant
def _unfinned(rocket: _Unfinned) -> tuple[tuple[Finding, ...], tuple[Finding, ...]]:
    """``review``'s findings before the fins' (size, motor fit, motor curve) and after them (body)."""
    return (*_size(rocket), *motor_fit(rocket), *motor_curve(rocket)), tuple(_body(rocket))


def _text(rocket: Rocket, x: float) -> str:
    return _text_in(rocket.length_unit, x)


def _text_in(unit: str, x: float, digits: int = 4) -> str:
    return f"{units.to(x, unit):.{digits}g} {unit}"


def written_unit(rocket) -> str | None:
    """The length unit the rocket's loose parts (masses, motor, recovery) were written in: a design file's, a
    mesh's --with file's own (its bare numbers metres, as a design file's: ``load_extras``); None where no file
    of the user's wrote them (an .ork's, a mesh's without --with), so no slip of a unit is theirs."""
    if rocket.mesh is not None:
        return rocket.mesh.extras_unit or None
    return rocket.length_unit if rocket.source.lower().endswith(".toml") else None


def units_table_of(rocket) -> str:
    """" in the --with file extras.toml" where the rocket's loose parts came from a mesh's --with file: the units
    table a mass unit's hint asks for is that file's, not the mesh's (which has none); "" for a design file."""
    mesh = rocket.mesh
    return f" in the --with file {mesh.extras_file}" if mesh is not None and mesh.extras_file else ""


def extras_metres(rocket) -> str:
    """The words, after a size, saying a mesh's --with file gave it in metres ("" for any other): an extras file
    with no units line reads its bare numbers as metres, which a mesh in mm does not say."""
    return (" as the --with file gives it: its bare numbers are metres unless a `units` line says otherwise"
            if rocket.mesh is not None and rocket.mesh.extras_unit == "m" else "")


IMPERIAL = ("in", "ft")   # length units no motor is sized in


def motor_size(unit: str, diameter: float, beside: float | None = None) -> str:
    """A motor's diameter in a file of ``unit``: a metric file's unit ("1.8 cm"), but in an inch or foot file the
    millimetres it is sold by first, "18 mm (0.71 in)" (not "0.7087 in", a size no motor is called by). Set
    ``beside`` a bore (m) to compare it with: the file's unit then gets the digits that tell the two apart."""
    digits = 4 if unit not in IMPERIAL else 2
    if beside is not None:
        digits = apart_digits(unit, diameter, beside, digits)
    said = _text_in(unit, diameter, digits)
    return said if unit not in IMPERIAL else f"{diameter * 1000:.3g} mm ({said})"


def apart_digits(unit: str, a: float, b: float, least: int = 4) -> int:
    """The significant digits (from ``least``, at most 6) that write lengths ``a`` and ``b`` (m) in ``unit`` as
    different numbers: a sentence comparing them must not print "1.1 in" beside "1.14 in" for 29 mm and 28.9 mm."""
    def said(x: float, n: int) -> str:
        return f"{units.to(x, unit):.{n}g}"
    return next((n for n in range(least, 7) if said(a, n) != said(b, n)), least)   # (the same: as few as any)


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


def _featherweights(rocket: Rocket) -> list[Finding]:
    """A mass item, or a design part's weighed ``mass`` with no material to hold it to (``_weighed_masses``), lighter
    than any part a rocket carries (FEATHER): a kilogram number in a file of grams (`mass = 0.008` for an 8 g
    parachute moved the Alpha's margin from 1.63 to 1.03 cal in silence). The launch margin read with each number in
    kg: where the one shown passes and that reading's does not (a 25 g tail weight typed 0.025: GO at 1.63 cal for
    0.41, NO-GO), one reading is GO and the other NO-GO (``Finding.undecided``). A mass written with its own unit is
    no slip of the file's."""
    if rocket.mass_unit == "kg" or not rocket.source.lower().endswith(".toml"):   # (a design's slip)
        return []
    items = [m for m in rocket.masses if 0 < m.mass < FEATHER and m.origin == "given" and not m.written]
    parts = [(name, c, part) for name, c, part in _design_parts(rocket) if c.structure.mass is not None and
             0 < c.structure.mass < FEATHER and not c.structure.written and not c.structure.density > 0]
    if not items and not parts:
        return []
    unit = rocket.mass_unit
    def written(mass: float) -> float:
        return units.to(mass, unit, "mass")   # the number in the file; read as kg it is that many kg
    light = [(m.name, m.mass) for m in items] + [(name, c.structure.mass) for name, c, _ in parts]
    words = "; ".join(f"'{name}' is {written(mass):.3g} {unit} (in kg, {units.to(written(mass), unit, 'mass'):.4g} "
                      f"{unit})" for name, mass in light)
    got = _reread(rocket, [(Part(m.name, "mass", m.mass, m.x, 0.0), Part(m.name, "mass", written(m.mass), m.x, 0.0),
                            1) for m in items] +
                  [(part(c), part(_with_structure(c, mass=written(c.structure.mass))), 1) for _, c, part in parts])
    read, lowers = "", None
    if got.moved and got.margin is not None and not rocket.cg_measured:
        lowers = got.moved[0]
        read = f" (read so, the launch margin is {got.margin - lowers:.2f} cal, not {got.margin:.2f})"
    return [Finding("size", "warn", f"{written(light[0][1]):.3g} {unit}", f"≥ {FEATHER * 1000:g} g",
                    f"{words}: lighter than any part a rocket carries; is a mass in kg in this file of {unit}?{read}",
                    light[0][1], FEATHER, "kg", "at_least", lowers=lowers, undecided=True)]


def _design_parts(rocket: Rocket) -> list[tuple[str, object, object]]:
    """A design's nose cones, body tubes, transitions, fin sets and tube fin sets: (name, the component, a function
    of a component to its ``mass.Part``), each as the components table names it (kept on the rocket: a review asks
    it four times)."""
    return kept.on(rocket, "design parts", lambda: (*((s.name, s, body_part) for s in rocket.body),
                                                    *((f.name, f, fin_part) for f in rocket.fins),
                                                    *((t.name, t, tube_fin_part) for t in rocket.tube_fins)))


def _with_structure(part, **changed):
    """A component ``part`` with its ``structure``'s fields ``changed``."""
    return replace(part, structure=replace(part.structure, **changed))


def _light_densities(rocket: Rocket) -> list[Finding]:
    """A design part whose ``density`` (no material, no weighed mass) is lighter than any foam (``light_density``):
    lb/ft³ typed bare (`density = 10` read 10 kg/m³ in silence, for 160), with the launch margin read so; where it
    passes as shown and fails read so, one reading is GO and the other NO-GO (``Finding.undecided``)."""
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml"):
        return []
    light = [(name, c, part) for name, c, part in _design_parts(rocket) if c.structure.mass is None
             and not materials.known(c.structure.material) and light_density(c.structure.density)]
    if not light:
        return []
    got = _reread(rocket, [(part(c), part(_with_structure(c, density=c.structure.density * LB_FT3)), 1)
                           for _, c, part in light])
    name, c, _ = light[0]
    said = "; ".join(f"'{n}': {light_density(x.structure.density)}" for n, x, _ in light)
    read = ""
    if got.moved and got.margin is not None and not rocket.cg_measured:
        read = f" (read so, the launch margin is {got.margin - got.moved[0]:.2f} cal, not {got.margin:.2f})"
    return [Finding("size", "warn", f"{c.structure.density:g} kg/m³", f"≥ {FOAM_LIGHTEST:g} kg/m³",
                    f"{said}{read}", c.structure.density,
                    FOAM_LIGHTEST,
                    "kg/m³", "at_least", lowers=got.moved[0] if read else None, undecided=True)]


# A weighed part against its own material's mass for its size: the material's spread (balsa 80–250 kg/m³ against the
# table's one number, plywood 450–750), glue, paint and filler take it at most this many times either way from its
# bounds; further, the number is in another unit or wrong (fins' 18.1 g typed 0.0181 in a file of grams read 18 mg).
WEIGHED_SPREAD = 3.0


def _weighed_bounds(c, part) -> tuple[float, float, tuple[str, str]]:
    """(kg, kg, their basis in words) a design part ``c`` (``part``: its ``mass.Part`` maker) of its own material
    weighs: a body tube, a part with a wall given, or a nose cone or transition of a shell material (moulded,
    printed, laid up) from the thinnest wall built (WALL_BUILT's 0.25 mm) to solid; a wooden nose cone or transition
    with no wall, solid (turned from the block); fins and tube fins a plate (a tube) of their own thickness."""
    free = dict(mass=None, cg=None)
    if not isinstance(c, BodySegment):
        plate = part(_with_structure(c, **free)).mass
        return plate, plate, ("cut from their thickness", "")
    solid = part(_with_structure(c, thickness=None, solid=True, **free)).mass
    st = c.structure
    if c.kind != "body" and st.thickness is None and not materials.shell(st.material, st.density):
        return solid, solid, ("solid", "")
    wall = min(WALL_BUILT[0], max(c.r_fore, c.r_aft))
    thin = part(_with_structure(c, thickness=wall, **free)).mass
    return thin, solid, (f"with a {units.to(wall, 'mm'):g} mm wall", "solid")


def _weighed_apart(lo: float, hi: float, mass: float) -> bool:
    """Whether a weighed ``mass`` (kg) lies over WEIGHED_SPREAD times outside a material's bounds ``lo``–``hi``
    (``_weighed_bounds``)."""
    return lo > 0 and not lo / WEIGHED_SPREAD <= mass <= hi * WEIGHED_SPREAD


def _weighed_masses(rocket: Rocket) -> list[Finding]:
    """A design part's weighed ``mass`` beside its own material (a ``material`` or ``density`` given too), over
    WEIGHED_SPREAD times outside what that material weighs for its size (``_weighed_bounds``): a number in another
    unit (the number read in kg, g, oz or lb within them, the nearest to the material's mass as the model reads it,
    said as the mass to write) or a wrong one (a 700 g balsa nose, denser than steel). The launch margin read so (the
    material's mass where no unit fits it) says whether the verdict rests on it: where the one shown passes and that
    reading's does not, one reading is GO and the other NO-GO (``Finding.undecided``); else a warning."""
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml"):
        return []
    slips = []   # (said, the part as read, as meant, whether a unit fits, the finding's value and limit): each part's
    for name, c, part in _design_parts(rocket):
        st = c.structure
        if st.mass is None or not st.mass > 0 or not st.density > 0:
            continue
        lo, hi, basis = _weighed_bounds(c, part)
        if not _weighed_apart(lo, hi, st.mass):
            continue
        least, most = lo / WEIGHED_SPREAD, hi * WEIGHED_SPREAD
        number, unit = units.split(st.written, rocket.mass_unit) if st.written else (
            units.to(st.mass, rocket.mass_unit, "mass"), rocket.mass_unit)
        own = part(_with_structure(c, mass=None, cg=None)).mass   # as the model reads the material, wall or solid
        fits = sorted((u for u in units.MASS if u != unit and least <= number * units.MASS[u] <= most),
                      key=lambda u: abs(math.log(number * units.MASS[u] / own)))
        meant = number * units.MASS[fits[0]] if fits else own
        made = materials.known(st.material) or f"{st.density:g} kg/m³"
        given = f'mass = "{st.written}"' if st.written else f"mass = {units.plain(number, 4)} ({unit})"
        kind = c.kind if isinstance(c, BodySegment) else ""
        fins = "fins" if c in rocket.fins else "tube fins"
        weighs = f"weighs {units.mass_words(lo)} {basis[0]}" + (
            f" to {units.mass_words(hi)} {basis[1]}" if hi != lo else "")
        said = (f"'{name}': {given}, where " + (f"a {made} {kind} of its size {weighs}" if kind else
                                                 f"{made} {fins} of their size {weighs.replace('weighs', 'weigh')}")
                + f" (from {units.mass_words(least)} to {units.mass_words(most)}, {WEIGHED_SPREAD:g} times either "
                "way for the material's spread, glue and paint" + ("; a nose weight inside it is a [[mass]]" if
                                                                   st.mass > most else "") + ")")
        hint = (f': did you mean mass = "{units.plain(number, 4)} {fits[0]}" ({units.mass_words(meant)})?'
                if fits else f": is the number wrong? Read as its material's {units.mass_words(meant)}")
        slips.append((said + hint, part(c), part(_with_structure(c, mass=meant)), bool(fits),
                      units.mass_words(st.mass), f"{units.mass_words(least)}–{units.mass_words(most)}", st.mass))
    if not slips:
        return []
    # every slip read at once (the nose's alone read 5.38 cal where, the fins' too, the rocket meant is 3.14)
    got = _reread(rocket, [(read, meant, 1) for _, read, meant, *_ in slips])
    read, lowers = "", None
    if got.moved and got.margin is not None and not rocket.cg_measured:
        lowers = got.moved[0]
        read = (" Read so," if all(s[3] for s in slips) else ",") + (
            f" the launch margin is {got.margin - lowers:.2f} cal, not {got.margin:.2f}")
    _, _, _, _, value, limit, mass = slips[0]
    return [Finding("size", "warn", value, limit, "; ".join(s[0] for s in slips) + read, mass, None, "kg",
                    lowers=lowers, undecided=True)]


# A part's weighed cg "agrees" with its own shape's centre within this share of the part's length (a tube balanced
# on a finger or a pencil: about 1 %), and is a slip's only when it lies over PART_CG_APART times that from it
PART_CG_NEAR = 0.03
PART_CG_APART = 3.0


def _part_extent(c) -> tuple[float, float]:
    """(fore, aft) m from the nose tip of a design part: a body segment's or tube fins' ends, fins' planform."""
    if isinstance(c, BodySegment):
        return c.x0, c.x1
    if hasattr(c, "planform"):
        xs = [x for x, _ in c.planform]
        return c.x_root_le + min(0.0, *xs), c.x_root_le + max(c.root_chord, *xs)
    return c.x0, c.x0 + c.length


def _part_cg_origins(rocket: Rocket) -> list[Finding]:
    """A design part's weighed ``cg`` (from the nose tip) that lies inside the part, but away from the centre its own
    shape gives, where the same number read from the part's own front end, its aft end or the rocket's tail lands on
    that centre: a cg measured from elsewhere (Big Bertha's 19.25 in tube weighed, cg = 9.625, its middle from its
    own front: 1.57 cal, GO, for a rocket of 0.84, NO-GO). A cg outside the part is refused on reading
    (``_cg_within``); here both readings are said, with the launch margin read so: where the one shown passes and
    that reading's does not, one reading is GO and the other NO-GO (``Finding.undecided``); else a warning."""
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml"):
        return []
    u = rocket.length_unit
    for name, c, part in _design_parts(rocket):
        given = c.structure.cg
        if given is None:
            continue
        fore, aft = _part_extent(c)
        own = part(_with_structure(c, cg=None))
        near = max(PART_CG_NEAR * (aft - fore), 1e-3)
        if not own.mass > 0 or abs(given - own.cg) <= PART_CG_APART * near:
            continue
        number = units.to(given, u)
        readings = [(fore + given, f"from the part's own front end ({units.to(fore, u):.5g} + {number:.5g})")]
        if aft < rocket.length - 1e-6:
            readings.append((aft - given, f"from the part's aft end ({units.to(aft, u):.5g} − {number:.5g})"))
        readings.append((rocket.length - given,
                         f"from the rocket's tail ({units.to(rocket.length, u):.5g} − {number:.5g})"))
        meant = [(x, how) for x, how in readings if abs(x - own.cg) <= near and abs(x - given) > 1e-9]
        if not meant:
            continue
        x, hows = meant[0][0], " or ".join(how for _, how in meant)
        read, lowers = "", None
        got = _reread(rocket, [(part(c), part(_with_structure(c, cg=x)), 1)])
        if got.moved and got.margin is not None and not rocket.cg_measured:
            lowers = got.moved[0]
            read = f" Read so, the launch margin is {got.margin - lowers:.2f} cal, not {got.margin:.2f}"
        return [Finding("size", "warn", _text_in(u, given), f"{_text_in(u, own.cg, 5)} (its centre)",
                        f"'{name}': cg = {number:.5g} {u} from the nose tip lies {_text_in(u, abs(given - own.cg))} "
                        f"{'ahead of' if given < own.cg else 'behind'} the {_text_in(u, own.cg, 5)} its shape "
                        f"balances at; measured {hows}, it is {_text_in(u, x, 5)}, that centre: cg is from the nose "
                        f"tip, did you mean cg = {units.to(x, u):.5g}?{read}", given, own.cg, "m",
                        lowers=lowers, undecided=True)]
    return []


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
    tube = holding_tube(rocket.body, mount.x_aft - mount.motor.length, mount.x_aft)
    if tube is None:
        return []
    bore = 2.0 * (tube.r_fore - (tube.structure.thickness or 0.0))
    side, d = (bore - mount.bore) / 2, rocket.reference_diameter
    if not MOUNT_FLUSH <= side < RING_ROOM or rocket.length / d <= SLENDER:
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


def _twin_masses(rocket: Rocket) -> list[Finding]:
    """A ``[[mass]]`` of a file of the user's (a design's, a mesh's --with file's) given again, its name, mass,
    place and inertia the same: both are counted, as two 3 g lumps of clay at one place may be, so it warns rather
    than refuses; but a table pasted twice reads as twice its mass in silence (two 'clay, 3 g at 20 mm': 2.71 cal
    where the one gives 2.41). An .ork's mass components are each a part in OpenRocket's tree."""
    if written_unit(rocket) is None:
        return []
    counted: dict = {}
    for m in rocket.masses:
        if m.origin == "given" and m.mass > 0:
            counted[m] = counted.get(m, 0) + 1
    twins = [(m, n) for m, n in counted.items() if n > 1]
    if not twins:
        return []
    unit, grams = written_unit(rocket), rocket.mass_unit
    def weight(mass: float) -> str:
        return f"{units.to(mass, grams, 'mass'):.3g} {grams}"
    said = "; ".join(f"'{m.name}' ({weight(m.mass)} at {_text_in(unit, m.x)}) is given {n} times, "
                     f"{weight(n * m.mass)} in all" for m, n in twins)
    m, n = twins[0]
    # the other reading, each given once: where it takes the launch margin below the one required and the margin
    # shown passes, one reading is GO and the other NO-GO (the Alpha's 6 g parachute twice: 1.38 cal, once 0.87)
    once = [] if rocket.cg_measured else [_launch_margin(r) for r in (rocket, replace(rocket, masses=tuple(
        x for k, x in enumerate(rocket.masses) if not (x in counted and x in rocket.masses[:k]))))]
    read, lowers = "", None
    if len(once) == 2 and None not in once and abs(once[0] - once[1]) >= 0.005:
        read, lowers = f" (each given once, the launch margin is {once[1]:.2f} cal, not {once[0]:.2f})", \
            once[0] - once[1]
    return [Finding("size", "warn", f"{n} × {weight(m.mass)}", "each mass once",
                    f"{said}: a [[mass]] table pasted twice? Each is counted; give it once, or as one item of its "
                    f"total mass{read}", lowers=lowers, undecided=True)]


# a [[mass]] within this share of all the rest of the rocket (with its motor, or its airframe alone) weighs what the
# whole rocket does: the finished rocket weighed and typed in as a part, counted twice over
WHOLE_MASS = 0.15


def _whole_rocket_masses(rocket: Rocket) -> list[Finding]:
    """A ``[[mass]]`` of a design file weighing what all its other parts together weigh, with its motor or without:
    the finished rocket put on the scales and written as one more part (the Alpha with 27 mm fins, 0.78 cal, and
    `[[mass]] name = "rocket", mass = 42` at the tube's middle: flown at 84.6 g, 1.77 cal, GO). One inside the nose
    cone is a nose weight (25 g of lead in a 28 g rocket is built), and a payload that heavy is built too (an egg
    lofter's egg), so it warns, with the margin without it; where that fails and the one shown passes, ready is
    INCOMPLETE, one reading GO and the other NO-GO. A part's own weighed ``mass`` that is the whole rocket's is
    asked alike (``_whole_weighed_parts``), the other reading its material's mass."""
    if rocket.mesh is not None:
        return []
    structure = sum(p.mass for p in structure_parts(rocket))
    motor = motor_part(rocket, None)
    flown = structure + (motor.mass if motor is not None else 0.0)
    nose = rocket.body[0].x1 if rocket.body and rocket.body[0].kind == "nose" else 0.0
    grams = rocket.mass_unit

    def weight(kg: float) -> str:
        return f"{units.to(kg, grams, 'mass'):.3g} {grams}"
    # (the part as read, as read the other way, what that way is, the component weighed: None for a [[mass]])
    # (an .ork's mass components are parts of OpenRocket's tree, not a pasted table's: its overrides are asked)
    asked = [(read, replace(read, mass=0.0, inertia=0.0), "without it", None) for m in rocket.masses
             if m.origin == "given" and m.mass > 0 and m.x >= nose and written_unit(rocket) is not None
             for read in [Part(m.name, "mass", m.mass, m.x, m.inertia, m)]]
    asked += [(read, own, f"read as its material's {weight(own.mass)}{wall},", (c, wall)) for read, own, c, wall in
              _whole_weighed_parts(rocket)]
    for read, other, way, weighed in asked:
        # the rest of the rocket, the part read the other way (a [[mass]] left out, a part as its material), without
        # the motor and with it: a part's own mass typed as the whole's replaces that part's, a [[mass]] adds to it
        airframe = structure - read.mass + other.mass
        rests = [(airframe, "without its motor" if motor is not None else "")]
        if motor is not None:
            rests.insert(0, (airframe + motor.mass, "with its motor"))
        near = [(rest, how) for rest, how in rests if rest > 0 and abs(read.mass - rest) <= WHOLE_MASS * rest]
        if not near:
            continue
        rest, how = near[0]
        got = _reread(rocket, [(read, other, 1)])
        text, lowers = "", None
        if got.moved and got.margin is not None and not rocket.cg_measured and abs(got.moved[0]) >= 0.005:
            text, lowers = (f"; {way} the launch margin is {got.margin - got.moved[0]:.2f} cal, not "
                            f"{got.margin:.2f}", got.moved[0])
        rest_said = f"{weight(rest)}{' ' + how if how else ''}"
        if weighed is None:
            said = (f"'{read.name}' ({weight(read.mass)}) weighs as much as all the rest of the rocket ({rest_said}):"
                    f" is it the whole rocket, weighed? A [[mass]] is added to the parts, so the rocket is flown at "
                    f"{weight(flown)}; leave it out (a part weighed goes in that part's own mass), or keep it for a "
                    f"payload that heavy (a measured --cg settles the margin)")
        elif weighed[0].structure.overridden is not None:   # an .ork's <overridemass>, its parts' own alone
            c, _ = weighed
            said = (f"'{read.name}': its mass override {weight(read.mass)} (not for its subcomponents), "
                    f"{read.mass / other.mass:.3g} times what its {c.structure.material or 'material'} weighs for its "
                    f"size ({weight(other.mass)}), and what the whole rocket weighs with it at that ({rest_said}): is "
                    f"it the whole rocket, weighed? OpenRocket counts it as the part's own alone, so the rocket is "
                    f"flown at {weight(flown)}; give the part's own, or the whole rocket's as the stage's mass "
                    f"override with 'override for all subcomponents' ticked (a measured --cg settles the margin)")
        else:
            c, wall = weighed
            said = (f"'{read.name}': mass = {weight(read.mass)}, {read.mass / other.mass:.3g} times what its "
                    f"{materials.known(c.structure.material) or f'{c.structure.density:g} kg/m³'} weighs for its "
                    f"size{wall} ({weight(other.mass)}), and what the whole rocket weighs with it at that "
                    f"({rest_said}): is it the whole rocket, weighed? A part's mass is its own alone, so the rocket "
                    f"is flown at {weight(flown)}; give the part's own, or keep it for a part that heavy (a weight "
                    f"built in is better a [[mass]] at its place; a measured --cg settles the margin)")
        limit = (f"not the {weight(rest)} rocket" if weighed is None else
                 f"≤ {WEIGHED_SPREAD:g} × its {weight(other.mass)}")
        return [Finding("size", "warn", weight(read.mass), limit, said + text, lowers=lowers, undecided=True)]
    return []


def _whole_weighed_parts(rocket: Rocket) -> list[tuple[Part, Part, object, str]]:
    """(the part as read, as its material's, the component, that reading's wall in words) of a design's nose cone,
    body tube, transition or fins whose weighed ``mass`` is over WEIGHED_SPREAD times what its own material gives for
    its size as the model reads it (its wall as given; a shell's with none SHELL_WALL's, a wood's solid): a whole
    rocket's weight, ``_whole_rocket_masses`` asks. A judgement call: a nose weight or a brass tip built in makes a
    nose two or three times its shell (the Alpha's 5.1 g nose weighed 10.6 g is not asked), the whole 43 g rocket
    typed as its mass is 8 times it; a part heavier than its material allows at all is ``_weighed_masses``'s, asked
    there with the unit that fits."""
    found = []
    for _, c, part in _design_parts(rocket):
        st = c.structure
        ork = st.overridden
        if ork is not None:   # an .ork's own mass override, over all its own parts (shoulders too): unless rescaled
            if st.mass is not None and abs(part(c).mass - ork.part_mass) <= 1e-12 and \
                    ork.mass > WEIGHED_SPREAD * ork.material_mass:
                found.append((Part(c.name, "override", ork.mass, ork.cg, 0.0, c),
                              Part(c.name, "override", ork.material_mass, ork.material_cg, 0.0, c), c, ""))
            continue
        if st.mass is None or not st.mass > 0 or not st.density > 0 or \
                _weighed_apart(*_weighed_bounds(c, part)[:2], st.mass):
            continue
        # a shell read solid for want of a wall: as built, with SHELL_WALL's (solid_shells' reading)
        walled = isinstance(c, BodySegment) and _read_solid(c)
        own = part(_with_structure(c, mass=None, **({"thickness": SHELL_WALL} if walled else {})))
        if own.mass > 0 and st.mass > WEIGHED_SPREAD * own.mass:
            found.append((part(c), own, c, f" with a {units.to(SHELL_WALL, 'mm'):.2g} mm wall" if walled else ""))
    return found


# a bare [[mass]] in a file of this mass unit, read in the next smaller unit its builder may have weighed it in
SMALLER_MASS = {"kg": "g", "lb": "oz", "oz": "g"}


def _heavy_bare_masses(rocket: Rocket) -> list[Finding]:
    """A ``[[mass]]`` of a design file, its number bare in the file's ounces, pounds or kilograms, heavier than all
    the rest of the rocket with its motor by more than WHOLE_MASS (within it, ``_whole_rocket_masses`` asks): a
    nose weight weighed in grams typed in a file of ounces (Big Von Kármán's 30 g, read 850 g, OVERSTABLE 5.22 cal,
    GO, where 30 g gives 0.80, NO-GO). A payload that heavy is built too, so it warns, with the margin read in the
    smaller unit; where that fails and the one shown passes, ready is INCOMPLETE (one reading GO, the other NO-GO),
    until the number is written with its unit."""
    if written_unit(rocket) is None or rocket.mesh is not None or rocket.mass_unit not in SMALLER_MASS:
        return []
    big, small = rocket.mass_unit, SMALLER_MASS[rocket.mass_unit]
    flown = _launch_kg(rocket)
    for m in rocket.masses:
        rest = flown - m.mass
        if m.origin != "given" or m.bare_in != big or not rest > 0 or m.mass <= (1.0 + WHOLE_MASS) * rest:
            continue
        number, ratio = units.to(m.mass, big, "mass"), units.MASS[small] / units.MASS[big]
        read = Part(m.name, "mass", m.mass, m.x, m.inertia, m)
        got = _reread(rocket, [(read, replace(read, mass=m.mass * ratio, inertia=m.inertia * ratio), 1)])
        text, lowers = "", None
        if got.moved and got.margin is not None and not rocket.cg_measured:
            text, lowers = (f" Read so, the launch margin is {got.margin - got.moved[0]:.2f} cal, not "
                            f"{got.margin:.2f}", got.moved[0])
        return [Finding("size", "warn", f"{number:.4g} {big}", f"≤ the {units.to(rest, big, 'mass'):.3g} {big} rest",
                        f"'{m.name}' ({number:.4g} {big}, {units.mass_words(m.mass)}) weighs "
                        f"{m.mass / rest:.1f} times all the rest of the rocket with its motor: did you mean mass = "
                        f'"{number:.4g} {small}"? Write it with its unit either way ("{number:.4g} {big}" for a '
                        f"payload that heavy).{text}", lowers=lowers, undecided=True)]
    return []


def _launch_margin(rocket: Rocket) -> float | None:
    """``rocket``'s launch margin in calibers (Barrowman's CP, its parts' CG); None where none is judged."""
    from .aero.barrowman import barrowman
    aero, launch = barrowman(rocket), launch_and_burnout(rocket)[0]
    if math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0:
        return (aero.cp - launch.cg) / rocket.reference_diameter
    return None


@kept.by_value(64)   # a sweep of the fins has the same body and items in every variant
def _crammed(body: tuple[BodySegment, ...], masses: tuple, unit: str | None, shown: str, pods: tuple = (),
             table: str = "") -> tuple[Finding, ...]:
    """A mass item placed where the rocket has no room for it: more than the most tungsten (``ballast_room``)
    whose centre can lie at its position inside the rocket's parts (within their walls) and pods. A parachute's
    "4.7" (inches) in a mm file sat 4.7 mm from an ogive's tip, where the nose is 1.6 mm across: STABLE 1.61 cal
    and GO for a rocket of 0.70 cal, NO-GO; 25 g of lead 20 mm from a BT-50 ogive's tip, where at most 6 g of
    tungsten can be centred, read GO at 4.18 cal for a rocket of 0.95. A part's measured ``cg`` is held to the
    same test within the part's own outline (a nose's 5.1 g at "4.4" meant in cm, 4.4 mm from its tip: GO at
    1.19 cal for a rocket of 0.99, NO-GO). ``unit``: the one the masses were written in (``written_unit``; None:
    no file of the user's wrote them, an .ork's, so no slip of a unit to name); ``shown``: the rocket's length
    unit, the positions are said in. A bare mass read in kg for want of a units mass that fits there in g or oz
    is that slip, not its position's (the Alpha's clay, `mass = 1` meant as 1 g, was "did you mean 20 cm?");
    ``table``: ``units_table_of``'s."""
    if not body:
        return ()
    from .ballast_room import most_ballast
    length = body[-1].x1
    def rocket_room(at: float) -> float:   # a mass item's: anywhere inside the rocket's walls and its pods
        return most_ballast(body, at, 0.0, length, True, pods)
    placed = [(f"'{m.name}'", "is placed", m.mass, m.x, 0.0, length, rocket_room, "the rocket", "its position",
               m.bare_kg, m.position_written) for m in masses if m.mass > 0 and m.origin == "given" and m.placed]
    # a part's measured cg, within its own outline, in a file of the user's (an .ork's part cgs are overrides, or
    # moved with their subtree's: an override's cg outside its part is warned on reading)
    cgs = [s for s in body if s.structure.cg is not None] if unit is not None else []
    placed += [(f"'{s.name}'", "has its cg", part.mass, s.structure.cg, s.x0, s.x1,
                lambda at, s=s: most_ballast((s,), at, s.x0, s.x1, inner=False), f"the {_part_word(s, length)}",
                "its cg", s.structure.bare_kg, s.structure.cg_written) for s in cgs for part in [body_part(s)]
               if part.mass > 0]
    said = shown if unit is None else unit
    for name, verb, mass, x, lo, hi, room, where, check, bare, with_unit in placed:
        most = room(x)
        if mass <= most:
            continue
        at_most = f"at most {units.mass_words(most)} can be centred there, even as tungsten" if most > 0 else (
            "nothing can be centred there")
        read = mass_readings(unit, lambda kg_per: mass * kg_per <= most) if bare and unit is not None else []
        if read:
            return (Finding("size", "fail", _text_in(unit, x), "room for its mass",
                            f"{MASS_UNSAID}: {name} is {units.plain(mass)} kg, and {where} has no room for it "
                            f"{_text_in(unit, x)} from the nose tip ({at_most}); "
                            f"{mass_unit_hint(unit, read, table)}"),)
        fits = []
        if unit is not None and not with_unit:   # a position written with its unit ("1 in") is no slip of the file's
            written = units.to(x, unit)
            fits = [u for u in ("mm", "cm", "in", "m") if u != unit and lo <= (there := written * units.LENGTH[u]) <= hi
                    and mass <= room(there)]
        hint = f"; did you mean {' or '.join(f'{written:g} {u}' for u in fits)}?" if fits else ""
        return (Finding("size", "fail", _text_in(said, x), "room for its mass",
                        f"{name} ({units.mass_words(mass)}) {verb} {_text_in(said, x)} from the nose tip, where "
                        f"{where} has no room for it ({at_most}); check {check}{hint}"),)
    return ()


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
    return sum(p.mass for p in structure_parts(rocket)) + (motor.mass if motor is not None else 0.0)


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
    parts = bare_parts(rocket)
    if not parts:
        return []
    total, motor = _launch_kg(rocket), rocket.motor is not None
    heaviest, bare = max(parts, key=lambda p: p.mass), sum(p.mass for p in parts)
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
    structure = sum(p.mass for p in parts)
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


def holding_tube(body: tuple[BodySegment, ...], x0: float, x1: float) -> BodySegment | None:
    """The body tube of ``body`` (the rocket's, or a pod's) that holds the motor spanning ``x0``…``x1``: the one
    it lies along the most (a motor that overhangs its mount ends in a tail piece behind it), else the last one
    ahead of it."""
    def along(s: BodySegment) -> float:
        return min(s.x1, x1) - max(s.x0, x0)
    tubes = [s for s in body if s.kind == "body" and s.x0 < x1]
    most = max(tubes, key=along, default=None)
    return most if most is None or along(most) > 0 else tubes[-1]


def motor_fit(rocket: Rocket) -> list[Finding]:
    """Every motor the rocket carries against its bore: the burning one, each unlit one (an upper stage's, a second
    in its stage: ``Rocket.unlit_motors``) and the pods' (``pod_motors``). One check, one row: the burning motor's
    finding, a carried one's that fails before it (a motor that does not fit is as unbuildable unlit), or that
    warns (a sustainer's 13 mm motor loose in its 18 mm mount needs the adapter a single stage is told of)."""
    if rocket.mesh is not None and rocket.mesh.info.get("nose_turned"):
        return []   # --nose turned the mesh round (its verdict says so): its motor sits in the nose tip, not its mount
    if rocket.motor is not None and rocket.motor.motor.length > rocket.length and part_alone(rocket):
        return []   # a nose cone alone shorter than its motor (its verdict says so): the motor is in no mount of it
    out = [] if rocket.motor is None else _fit(rocket, rocket.motor)
    carried = [f for mount in (*rocket.unlit_motors, *rocket.pod_motors)
               for f in _fit(rocket, mount, carried=True) if f.status != "pass"]
    found = sorted(out + carried, key=lambda f: f.status != "fail")   # (stable: the burning motor's first)
    found = [f for f in found if f.status != "pass"] if carried else found   # a fail says nothing of one that fits
    if len(found) > 1:   # one check, one row (the report, the JSON's names): the first's numbers, every sentence
        found = [replace(found[0], message="; ".join(f.message for f in found))]
    return found


def _fit(rocket: Rocket, mount, carried: bool = False) -> list[Finding]:
    """One motor against its bore: the mount tube's (or its centering rings') inner diameter, else that of the body
    tube it lies along: the rocket's, or for a pod's motor the pod's own (its axis is not the rocket's). A carried
    motor (``carried``, not burning in this configuration) is named by the tube and the span it sits in."""
    motor = mount.motor
    body = rocket.body if mount.pod is None else mount.pod.body
    tube = holding_tube(body, mount.x_aft - motor.length, mount.x_aft)
    name, holder = motor.designation, "the motor mount"
    if carried:
        u = rocket.length_unit
        span = f"{units.to(mount.x_aft - motor.length, u):.4g}–{units.to(mount.x_aft, u):.4g} {u} from the nose tip"
        pod = f" of pod '{mount.pod.name}'" if mount.pod is not None else ""
        name += (f" carried unlit in '{tube.name}'{pod} ({span})" if tube is not None else f" carried unlit ({span})")
        holder = f"the motor mount of the {name}"
    seen = None   # a mesh's own bore at the motor: its outline is the hull's outside, no bore
    if mount.bore is None and tube is not None and rocket.mesh is not None and mount.pod is None:
        seen = rocket.mesh.motor_bore(mount.x_aft - motor.length, mount.x_aft, tube)
        if seen.diameter is None:
            return [_unseen_bore(rocket, motor, name, seen)]
    if mount.bore is not None:
        bore, where = mount.bore, "the motor mount's bore"
    elif seen is not None:
        bore, where = seen.diameter, seen.where
    elif tube is not None:
        t = tube.structure.thickness or 0.0
        bore, where = 2.0 * (tube.r_fore - t), f"the bore of '{tube.name}'"
    else:   # held to the inside of the parts it runs through, as in a tube: a solid nose gives it no room
        return [_narrowest_part(rocket, mount, body, name) or
                Finding("motor_fit", "warn", motor_size(rocket.length_unit, motor.diameter), "",
                        f"the {name} sits in no body tube")]
    d = motor_size(rocket.length_unit, motor.diameter, beside=bore)
    least = 2 if rocket.length_unit in IMPERIAL else 4   # (as motor_size's: "29 mm (1.1 in) motor  1.1 in bore")
    bore_said = _text_in(rocket.length_unit, bore, apart_digits(rocket.length_unit, motor.diameter, bore, least))
    value, limit = f"{d} motor", f"{bore_said} bore"
    numbers = {"number": motor.diameter, "bound": bore, "unit": "m", "comparison": "at_most"}   # (fit: MOTOR_FIT)
    inner = 2.0 * (tube.r_fore - (tube.structure.thickness or 0.0)) if tube is not None else None
    if mount.bore is not None and inner is not None and bore > inner + 1e-5:   # "54" in an inch file: 54 in
        u = written_unit(rocket) or rocket.length_unit   # (a mesh's --with file's bare 18: 18 m, not "1.8e+04 mm")
        fits = fitting_unit(units.to(bore, u), motor.diameter - MOTOR_FIT, inner, exclude=u,
                            readings=("mm", "cm", "in"))
        hint = f"; did you mean {units.to(bore, u):g} {fits}?" if fits else ""
        return [Finding("motor_fit", "fail", value, f"{_text(rocket, inner)} tube",
                        f"{holder}'s bore ({_text_in(u, bore)}{extras_metres(rocket)}) is wider than the inside of "
                        f"'{tube.name}' ({_text(rocket, inner)}) it stands in: no rocket is built so, its size or "
                        f"unit is off{hint}", bore, inner, "m", "at_most")]
    if mount.bore is None and (open_ := _fit_by_reading(rocket, motor, bore)):   # the mesh's bore, in a unit guessed
        return [Finding("motor_fit", "warn", value, limit, f"the {name} {open_}", **numbers)]
    if motor.diameter > bore + MOTOR_FIT:
        u = written_unit(rocket) if mount.bore is not None else None   # a bore the user typed: its unit's slip?
        fits = u and fitting_unit(units.to(bore, u), motor.diameter - MOTOR_FIT,
                                  inner if inner is not None else LOOSEST_BORE * motor.diameter, exclude=u,
                                  readings=RULER_READINGS)   # (0.71 in a mm file: 0.71 in, 18.03 mm, takes an 18 mm)
        hint = f"; did you mean {units.to(bore, u):g} {fits}?" if fits else ""
        if not hint and (whole := _file_unit_slip(rocket, motor, bore, where)) is not None:
            hint = f"; {whole}"   # the whole file in another unit: its tube is as narrow, so no one field fits
        return [Finding("motor_fit", "fail", value, limit,
                        f"the {name} is {d} wide, {where} only {bore_said}: it does not fit{hint}",
                        **numbers)]
    narrow = _narrowest_part(rocket, mount, body, name)
    if narrow is not None:
        return [narrow]
    if not carried and (clash := _into_motor(rocket, mount, name)) is not None:
        return [clash]
    if (long := _past_mount(rocket, mount, name)) is not None:
        return [long]
    out = [] if carried else _nozzle_inside(rocket, mount)
    if (hanging := _hanging_out(rocket, mount, name)) is not None:
        out.append(hanging)
    if tube is not None and mount.x_aft - motor.length < tube.x0 - 1e-6:
        out.append(Finding("motor_fit", "warn", _text(rocket, motor.length), _text(rocket, tube.length),
                           f"the {motor.designation} ({_text(rocket, motor.length)} long) reaches "
                           f"{_text(rocket, tube.x0 - (mount.x_aft - motor.length))} forward of '{tube.name}', the "
                           f"{_text(rocket, tube.length)} tube it sits in", motor.length, tube.length, "m", "at_most"))
    if (whole := _file_unit_slip(rocket, motor, bore, where)) is not None:
        out.append(Finding("motor_fit", "fail", value, limit, f"the {d} {name} sits in {where} ({_text(rocket, bore)}"
                           f"), {bore / motor.diameter:.3g} times its width, where none is built over "
                           f"{LOOSEST_BORE:g}: {whole}", **numbers))
    elif mount.bore is None and bore > WIDE_BORE * motor.diameter and not (seen and seen.mount):
        out.append(Finding("motor_fit", "warn", value, limit,
                           f"the {d} {name} sits loose in {where} ({_text(rocket, bore)}) with no "
                           f"motor mount: {_mount_hint(rocket)}", **numbers))
    elif bore > WIDE_BORE * motor.diameter:   # a mount of another size: an adapter holds it, or a slip of units
        out.append(Finding("motor_fit", "warn", value, limit,
                           f"the {d} {name} sits loose in {where} ({_text(rocket, bore)}): a motor "
                           "adapter holds it (its mass belongs in the model), or the mount's size or unit is off",
                           **numbers))
    if len(out) > 1:   # one check, one row (the report, the JSON's names): the first's numbers, both sentences
        out = [replace(out[0], message="; ".join(f.message for f in out))]
    unchecked = "" if mount.bore is None or mount.mount_fore is not None or rocket.source.lower().endswith(".ork") \
        else "; its length is not checked"   # ([motor] mount_length gives it: README; one line in the report's table)
    return out or [Finding("motor_fit", "pass", value, limit, f"the {motor.designation} fits {where}{unchecked}",
                           **numbers)]


HELD_SHARE = 0.5   # of a motor's length: held in its mount over less than this, most of it hangs out behind


def _hanging_out(rocket: Rocket, mount, name: str) -> Finding | None:
    """A motor standing out behind its mount tube (``MotorMount.mount_aft``: an .ork's <overhang>) and out of the
    airframe's aft end, held over less than half its length: its thrust is taken by the little held (a slipped
    overhang: 50 mm of a C6's 70 in a 75 mm mount, 55 mm out of the tail). None: most of it is held, no overhang
    is given, or it stands out into the tail parts behind its mount (a tail tube, a boat tail), which hold it."""
    motor = mount.motor
    tail = max((s.x1 for s in rocket.body), default=mount.x_aft)
    if mount.mount_aft is None or mount.x_aft - mount.mount_aft <= 1e-6 or mount.x_aft <= tail + 1e-6:
        return None
    front = mount.x_aft - motor.length
    fore = front if mount.mount_fore is None else max(front, mount.mount_fore)
    held = max(mount.mount_aft - fore, 0.0)
    if held >= HELD_SHARE * motor.length:
        return None
    return Finding("motor_fit", "warn", f"{_text(rocket, held)} held", f"≥ {_text(rocket, HELD_SHARE * motor.length)}",
                   f"the {name} stands {_text(rocket, mount.x_aft - mount.mount_aft)} out behind its mount: "
                   f"{_text(rocket, held)} of its {_text(rocket, motor.length)} held, its aft end "
                   f"{_text(rocket, mount.x_aft - tail)} behind the airframe's aft end; is the mount's overhang off?",
                   held, HELD_SHARE * motor.length, "m", "at_least")


def _file_unit_slip(rocket: Rocket, motor, bore: float, where: str) -> str | None:
    """The words naming a design's units line where its motor says the whole file is in another unit: a bore over
    LOOSEST_BORE motor diameters in the file's unit, that takes the motor read in another unit in which the rocket
    is a model rocket's length too: snugly (within WIDE_BORE: a mount's bore), or within LOOSEST_BORE where the
    file's length is past any usual rocket's and that reading's is not (the Alpha III's mm numbers under units "in":
    a 7.9 m, 323 kg rocket round an 18 mm C6 in an 18 in bore; in mm 312 mm long, an 18 mm bore). A 4 in tube round
    a 29 mm motor with no mount (3.5 times) is no slip: in cm it is 40 mm, and 43 in is a usual length. None: no
    such reading. A bore the motor does not fit at all (an inch kit's 0.736 under units "cm") is read alike, the
    reading taking it snugly."""
    u = written_unit(rocket)
    narrow = bore < motor.diameter - MOTOR_FIT
    if rocket.mesh is not None or u not in units.LENGTH or not (narrow or bore > LOOSEST_BORE * motor.diameter):
        return None
    r, usual = RANGES["rocket_length"], RANGES["usual_rocket_length"].high
    k = units.LENGTH[u]
    odd = rocket.length > usual

    def takes(v: str) -> bool:
        read, long = bore / k * units.LENGTH[v], rocket.length / k * units.LENGTH[v]
        loosest = LOOSEST_BORE if odd and long <= usual and not narrow else WIDE_BORE
        return motor.diameter - MOTOR_FIT <= read <= loosest * motor.diameter and r.low <= long <= r.high
    fits = [v for v in RULER_READINGS if v != u and takes(v)]
    if not fits:
        return None
    v = min(fits, key=lambda x: abs(math.log(bore / k * units.LENGTH[x] / motor.diameter)))   # the snuggest
    as_v = units.LENGTH[v] / k
    return (f"are the file's lengths in {v}, not {u}? Read so the rocket is {_text_in(v, rocket.length * as_v)} "
            f"long, {where} {_text_in(v, bore * as_v)}: change the units line{units_table_of(rocket)} to "
            f"length = \"{v}\"")


def _into_motor(rocket: Rocket, mount, name: str) -> Finding | None:
    """The burning motor running into a motor carried unlit on the axis (an upper stage's alone in its mount: not a
    cluster's, a pod's or one lit beside it): two motors cannot share a length of tube, as a design file's stages are
    refused (inputs/design_stages._no_shared_tube). An .ork with --motor 2=J800-P read GO, "it stands out into the
    tube ahead", its 1219 mm booster motor through the sustainer's J825R."""
    if mount.pod is not None or mount.count != 1:
        return None
    front = mount.x_aft - mount.motor.length
    beside = getattr(rocket, "beside_motors", ())   # (a stand-in rocket of its outline alone has none)
    for other in getattr(rocket, "unlit_motors", ()):
        if other.pod is not None or other.count != 1 or other in beside:
            continue
        ahead = other.x_aft - other.motor.length
        overlap = min(mount.x_aft, other.x_aft) - max(front, ahead)
        if overlap > 1e-4:   # (0.1 mm: a motor flush against the one above it is no overlap, as a design's)
            u = rocket.length_unit

            def span(a: float, b: float) -> str:
                return f"{units.to(a, u):.4g}–{units.to(b, u):.4g} {u}"
            where = f" in '{other.owner}'" if other.owner else ""
            return Finding("motor_fit", "fail", _text(rocket, overlap), "no overlap",
                           f"the {name} ({span(front, mount.x_aft)} from the nose tip) runs {_text(rocket, overlap)} "
                           f"into the {other.motor.designation} carried unlit{where} ({span(ahead, other.x_aft)}): "
                           "two motors cannot share a tube (a shorter motor, or move one)", overlap, 0.0, "m",
                           "at_most")
    return None


# m: how far a motor may run past its mount's fore end and still be held by it: motor files give lengths in whole
# millimetres (an Estes C6's 70 mm, its 2.75 in BT-20 mount 69.85 mm: 0.15 mm over, warned of as a motor standing out)
MOUNT_LENGTH_FIT = 5e-4


def _past_mount(rocket: Rocket, mount, name: str) -> Finding | None:
    """A motor running forward past its mount tube's fore end (``MotorMount.mount_fore``: a design's [motor]
    mount_length, an .ork's inner tube), its aft end free to stand out behind the mount: a fail where a mass stated
    between the two ends would block it (a drogue, a payload), else a warning naming the parts it reaches past. None:
    it fits, or the length is unknown."""
    fore, front = mount.mount_fore, mount.x_aft - mount.motor.length
    if fore is None or front >= fore - MOUNT_LENGTH_FIT:
        return None
    room = mount.x_aft - fore   # the mount's length, and the overhang behind it
    hit = sorted((m for m in rocket.masses if front < m.x < fore and m.origin != "motor"), key=lambda m: m.x)
    into = "; its forward end, " + _text(rocket, front) + " from the nose tip, runs past " + \
        ", ".join(f"'{m.name}' ({_text(rocket, m.x)})" for m in hit) if hit else ""
    # Into a mass stated there (a drogue, a payload, an av-bay) it is no rocket built so; past the open tube ahead, or
    # parts built of a material (a coupler's or a ring's hole may let it through: their shapes are not kept), it may
    # be one, its thrust taken at the aft by a thrust ring or retainer: a warning to check
    blocked = any(m.origin == "given" for m in hit)
    fit = "it does not fit (a longer mount, or a shorter motor)" if blocked else \
        "it stands out into the tube ahead: check that nothing there is in its way and that a thrust ring or " \
        "retainer takes its thrust (or fly a longer mount)"
    return Finding("motor_fit", "fail" if blocked else "warn", _text(rocket, mount.motor.length),
                   f"≤ {_text(rocket, room)}", f"the {name} ({_text(rocket, mount.motor.length)} long) reaches "
                   f"{_text(rocket, fore - front)} forward of the fore end of its motor mount tube "
                   f"({_text(rocket, fore)} from the nose tip): {fit}{into}", mount.motor.length, room, "m", "at_most")


def _fit_by_reading(rocket: Rocket, motor, bore: float) -> str | None:
    """How a motor's fit in a mesh's own ``bore`` (m, in the unit taken) turns on its units, when they are a guess
    and the readings left open disagree (0.72 in a 19.7-unit rocket: an 18 mm motor fits it in inches, not at 7.2 mm
    in cm); None when they agree (then the fit holds whatever the unit) or the unit is not a guess."""
    readings = getattr(rocket.mesh, "units_open", ())
    if len(readings) < 2:
        return None
    taken = units.LENGTH[readings[0]]
    fits = {u: motor.diameter <= bore * units.LENGTH[u] / taken + MOTOR_FIT for u in readings}
    if len(set(fits.values())) < 2:
        return None
    said = {ok: [f"{_text_in('mm', bore * units.LENGTH[u] / taken)} in {u}" for u in readings if fits[u] is ok]
            for ok in (True, False)}
    return (f"fits the mesh's bore as {' or '.join(said[True])}, not as {' or '.join(said[False])}: whether it fits "
            "depends on the units, a guess: give --units")


def _unseen_bore(rocket: Rocket, motor, name: str, seen) -> Finding:
    """The motor of a mesh that shows no bore around it (drawn solid there, or open): not a pass, not a fail."""
    # Each reason worded only for its own case: an open mesh's has no station where it is solid (solid_at None)
    if seen.why == "solid":
        why = f"the mesh is solid on its axis {_text(rocket, seen.solid_at)} from the nose tip, with no inner wall " \
            "there (drawn solid, or plugged)"
    elif seen.why == "open":
        why = "the mesh is open (not watertight), so its inside is not told from its outside and no bore is seen"
    else:
        why = "the mesh has nothing around the motor"
    return Finding("motor_fit", "info", f"{motor_size(rocket.length_unit, motor.diameter)} motor", "bore unknown",
                   f"the bore for the {name} is not known from the mesh: {why}; check that it fits the motor mount "
                   "(or give [motor] mount_diameter in a --with file)")


def _narrowest_part(rocket: Rocket, mount, body: tuple[BodySegment, ...], name: str) -> Finding | None:
    """The fail of a motor wider than the inside of a part it runs through: a body tube's bore, a nose's or a
    transition's (a tail cone's, a boattail's) cavity at each station of the motor's span (its outer radius less
    its wall, ``geometry.inner_radius``; a solid part has none). The narrowest governs; None: it fits every part.
    A mount tube's own wall is not known, so the motor is held to the part's inside (never a false fail). The part
    of a motor that overhangs the tail is in no part (``_nozzle_inside`` and the overhang say that). A mesh's parts
    are its outline only (no wall, no cavity): its motor is held to the tube it lies in alone. OpenRocket checks a
    motor against its mount tube only (its motor chooser's diameter filter), not the parts around it."""
    if rocket.mesh is not None:
        return None
    x0, x1 = mount.x_aft - mount.motor.length, mount.x_aft
    rooms = [room for s in body if min(s.x1, x1) - max(s.x0, x0) > 1e-6
             for room in [_room(s, max(s.x0, x0), min(s.x1, x1))]]
    if not rooms:
        return None
    width, x, seg = min(rooms, key=lambda room: room[0])
    d = mount.motor.diameter
    if not d > width + MOTOR_FIT:
        return None
    into = min(seg.x1, x1) - max(seg.x0, x0)
    aft_end = max(s.x1 for s in body)
    what = _part_word(seg, aft_end)
    at = ("" if seg.kind == "body" else " at its aft end" if x >= seg.x1 - 1e-6 else " at its fore end"
          if x <= seg.x0 + 1e-6 else f" {_text(rocket, x - seg.x0)} aft of its fore end")
    solid = seg.structure.thickness is None and seg.kind != "body"
    inner = _text_in(rocket.length_unit, width, apart_digits(rocket.length_unit, d, width))
    inside = ("which is solid (no wall thickness), with no room for it" if solid else f"which is {inner} inside{at}")
    way = "forward" if x > 0.5 * (x0 + x1) else "aft"
    remedy = f"move the motor {way} or widen " + ("the tail" if what == "tail cone" else f"'{seg.name}'")
    hollow = (f"give '{seg.name}' its wall `thickness` if it is hollow" if rocket.source.lower().endswith(".toml")
              else f"make '{seg.name}' hollow if it is")
    if solid:
        remedy = f"move the motor {way}, or {hollow}"
    if holding_tube(body, x0, x1) is None:   # no tube to move it into: a nose cone and fins alone
        remedy = "add a body tube to hold it (it sits in none)" + (f", or {hollow}" if solid else "")
    called = what if seg.name == what else f"{what} '{seg.name}'"
    size = motor_size(rocket.length_unit, d, beside=width)
    said = f"the {name} ({size}) reaches {_text(rocket, into)} into the {called}, {inside}: {remedy}"
    return Finding("motor_fit", "fail", f"{size} motor", f"{inner} inside", said,
                   d, width, "m", "at_most")


@kept.by_value(64)   # a sweep of other fields asks it of the same segment and span in every variant
def _room(seg: BodySegment, x0: float, x1: float) -> tuple[float, float, BodySegment]:
    """(the narrowest inside diameter of ``seg`` over ``x0``…``x1``, the station of it, the part). A body tube: its
    bore (a tube given no wall, only a measured mass, as thin, as ``_fit`` takes it); a nose or transition: its
    cavity at the span's ends and the segment's own stations between (its narrowest point on a curved profile)."""
    t = seg.structure.thickness
    if seg.kind == "body":
        return 2.0 * (seg.r_fore - (t or 0.0)), x0, seg
    if t is None:   # a solid part: no room at all (anywhere along the span)
        return 0.0, 0.5 * (x0 + x1), seg
    x = seg.stations()
    x = np.concatenate(([x0, x1], x[(x > x0) & (x < x1)]))
    inside = 2.0 * geometry.inner_radius(seg, x)
    i = int(np.argmin(inside))
    return float(inside[i]), float(x[i]), seg


def _part_word(seg: BodySegment, aft_end: float) -> str:
    """What a reader calls the part: a transition narrowing to the tail is its tail cone."""
    if seg.kind == "transition":
        return "tail cone" if seg.r_aft < seg.r_fore and seg.x1 >= aft_end - 1e-9 else "transition"
    return {"nose": "nose cone", "body": "body tube"}.get(seg.kind, seg.kind)


def stage_motor_position(rocket: Rocket, aft_end: str) -> list[Finding]:
    """The burning motor of an upper stage's flight configuration (stages 1…k, stage k's motor lit) against that
    configuration's own aft end, as a single stage's is (``_nozzle_inside``). In the stack it is carried unlit ahead of
    the stages below, where no aft end is its own: a sustainer's ``position = 250`` meant as its front (250 + 70 =
    320, its aft end) read 2.15 cal, GO, for a sustainer of 0.72, NO-GO. ``aft_end``: the words for that end
    ("stage 1's aft end")."""
    return [] if rocket.motor is None else _nozzle_inside(rocket, rocket.motor, aft_end)


def _nozzle_inside(rocket: Rocket, mount, aft_end: str = "") -> list[Finding]:
    """A burning motor whose nozzle lies more than its own diameter ahead of the aft end of the airframe's last tube
    (not a pod's): its exhaust would fill the tube behind it. Most often a position read as the motor's front: a
    design's position that, read so, puts the motor flush with the aft end (``_front_read``) is no-go, the rocket
    judged being another than the one meant. A tail cone behind the last tube is open to the exhaust (a motor
    recessed in a boat tail). ``aft_end``: the words for the rocket's aft end (an upper stage's), else "the tail"."""
    last = max((s for s in rocket.body if s.kind == "body"), key=lambda s: s.x1, default=None)
    if last is None or mount.pod is not None or not last.x1 - mount.x_aft > mount.motor.diameter:
        return []
    inside = last.x1 - mount.x_aft
    tail = (aft_end or "the tail") if last.x1 >= rocket.length - 1e-9 else f"the aft end of '{last.name}'"
    said = (f"the {mount.motor.designation}'s nozzle is {_text(rocket, inside)} ahead of {tail}: its exhaust would "
            "fill the tube; ")
    seat = rocket.mesh.motor_seat() if rocket.mesh is not None else None
    if seat is not None and abs(seat - mount.x_aft) < 1e-5:   # placed at the aft end of the mesh's own mount
        return [Finding("motor_fit", "warn", _text(rocket, inside), f"≤ {_text(rocket, mount.motor.diameter)}",
                        f"the {mount.motor.designation}'s nozzle is {_text(rocket, inside)} ahead of {tail}, where "
                        "the mesh's motor mount ends, recessed (the motor is placed in it): its exhaust would fill "
                        "the tube behind it; a mount drawn short?", inside, mount.motor.diameter, "m", "at_most")]
    # a design's [motor] position, or a mesh's --with file's
    design = rocket.source.lower().endswith(".toml") or rocket.mesh is not None
    flush = _front_read(rocket, mount, last, aft_end) if design else None
    if flush is not None:
        return [Finding("motor_fit", "fail", _text(rocket, inside), f"≤ {_text(rocket, mount.motor.diameter)}",
                        f"the {mount.motor.designation}'s nozzle is {_text(rocket, inside)} ahead of {tail}, and "
                        + flush, inside, mount.motor.diameter, "m", "at_most")]
    said += ("is `position` its front or middle? [motor] position is its aft end from the nose tip" if design
             else "is its mount's position or overhang off?")
    return [Finding("motor_fit", "warn", _text(rocket, inside), f"≤ {_text(rocket, mount.motor.diameter)}", said,
                    inside, mount.motor.diameter, "m", "at_most")]


FRONT_FLUSH = 0.02   # of the motor's length: a position this near "the aft end less the motor" was its front
# What a [motor] position may have been meant as, by the share of the motor's length ahead of its aft end: its
# front, or its middle (a [[mass]]'s position is its CG)
POSITION_READINGS = (("front", 1.0), ("middle", 0.5))
POSITION_READ = "`position` reads as its "   # in the finding's words (fly says what its flight is of then)


def _front_read(rocket: Rocket, mount, last: BodySegment, aft_end: str = "") -> str | None:
    """The words of a design's [motor] position meant as the motor's front or middle: read so, the motor would end
    flush with the aft end (the rocket's, or its last tube's), within FRONT_FLUSH of its length. As [motor] position
    is its aft end, the motor is judged forward of where it was meant, its CG with it: the Alpha's ``position = 200``
    (270 - 70) read STABLE 3.18 cal, GO, for a rocket of 1.63 (a fin span of 20 mm: 1.63 cal, GO, for one of 0.03);
    ``position = 235`` (270 - 35) of a 27 mm span 1.57 cal, GO, for one of 0.78. None: a recess that is no such
    coincidence. ``aft_end``: the words for the rocket's aft end (an upper stage's)."""
    motor = mount.motor
    for reading, share in POSITION_READINGS:
        shift = share * motor.length   # how far forward of where it was meant the motor is judged
        end = next((x for x in (rocket.length, last.x1) if abs(mount.x_aft + shift - x) <= FRONT_FLUSH * motor.length),
                   None)
        if end is not None:
            break
    else:
        return None
    where = (aft_end or "the rocket's aft end") if end == rocket.length else f"the aft end of '{last.name}'"
    # in the unit of the file that holds the position: a mesh's --with file has its own (an inch file's 7.874)
    unit = written_unit(rocket) or rocket.length_unit
    plus = f"its {_text_in(unit, motor.length)} length" if share == 1.0 else \
        f"half its {_text_in(unit, motor.length)}"
    return (f"position {_text_in(unit, mount.x_aft)} plus {plus} is {_text_in(unit, end)}, {where}: {POSITION_READ}"
            f"{reading}, flush there, but [motor] position is its aft end from the nose tip; so every margin here is "
            f"of the motor {_text_in(unit, shift)} forward (the CG forward, the margin overstated): write position = "
            f"{units.to(end, unit):.4g}, or leave it out (flush with the aft end)")


CLASS_SLIP = 2   # impulse classes between a curve and its designation's letter that no published file shows
# A curve a class off its letter by more than this share of the class's bound is no motor at a class boundary: of
# thrustcurve.org's 2,600 curves, those a class off lie within 8.1 % of it (the Cesaroni K1720ST's 1,184 N·s, the
# K's 1,280 over 1.081), but for one that really disagrees (the database's K520F is Kosdon's J520F, 646 N·s); a C6's
# curve named D12 is 13 % under the D's 10 N·s
CLASS_EDGE = 0.10
# The number after the letter is the average thrust in N, loosely: the published curves' own averages (impulse over
# burn time) lie within 0.24–1.5 times it, the widest a black-powder A's long low tail (the Estes A10T's curve
# averages 2.4 N, its A8's 3.2 N; 2 times would flag both): beyond this factor the number is another motor's
# (thrustcurve.org's J3354-15A, Cesaroni's J335 of 321 N), or the curve another's
NAMED_THRUST = 5.0


def motor_curve(rocket: Rocket) -> list[Finding]:
    """The thrust curve against its designation. Of the 3,300 motors of thrustcurve.org's files, 98 % are in their
    letter's class and the rest one class off (a motor at a class boundary); two or more classes off is a file in
    other units (thrust in kgf or lbf, a time in ms) or another motor's curve, and every flight number would rest on
    it: a no-go. A curve a class off by more than CLASS_EDGE, or averaging a thrust NAMED_THRUST times from its
    number's, warns (a C6's curve named D12 flew GO, "every check passes"): the curve is what flies. A curve whose
    file listed its times out of order (inputs/curve.py) is flown sorted, with a warning naming the file and the
    point; its impulse is checked the same."""
    if rocket.motor is None:
        return []
    motor = rocket.motor.motor
    # What reading its file changed (times put in order, a last point not at zero): the curve flown may not be the
    # file's as written
    out = [Finding("motor_curve", "warn", *(("not closed", "last point at 0 N") if UNCLOSED in note else
                                            ("zero tail", "ends at burnout") if ZERO_TAIL in note else
                                            ("reordered", "times in order")), note) for note in motor.notes]
    if motor.chosen:   # the delay asked for picked another maker's motor than the name alone flies (motors.find)
        out.append(Finding("motor_curve", "warn", motor.manufacturer, "the motor its name alone names", motor.chosen))
    if motor.assumed:   # what reading it assumed ("J350W-P" of a motor whose case no file gives: a plugged reload)
        out.append(Finding("motor_curve", "warn", "plugged", "a reload, or sold plugged", motor.assumed))
    if motor.contradicts:   # its file states an impulse its curve does not give
        out.append(Finding("motor_curve", "warn", f"{motor.total_impulse:.4g} N·s", "as its file states",
                           motor.contradicts))
    if motor.namesakes:   # its name and maker name other bundled motors too, of another impulse or mass
        out.append(Finding("motor_curve", "warn", f"{motor.total_impulse:.4g} N·s", "one motor of its name",
                           motor.namesakes))
    if motor.propellant_mass <= 0 and motor.total_impulse > 0 and not motor.mass_curve:
        out.append(Finding("motor_curve", "warn", "no propellant", "propellant mass > 0",
                           f"the {motor.designation}'s file gives no propellant mass ({motor.source or 'its file'}): "
                           "its weight is taken as constant through the burn, so the burnout CG and the flight "
                           "carry propellant that has burned (a lower apogee, a smaller burnout margin)"))
    named = named_class(motor.designation)
    if named is None:
        return out + _propellant_impulse(motor)
    off = impulse_class_number(motor.total_impulse) - named[0]
    if abs(off) >= CLASS_SLIP:
        which = "below" if off < 0 else "above"
        return out + [Finding("motor_curve", "fail", f"{motor.total_impulse:.4g} N·s", f"class {named[1]}",
                              f"the {motor.designation}'s thrust curve delivers {motor.total_impulse:.4g} N·s (class "
                              f"{motor.impulse_class}), {abs(off)} classes {which} the {named[1]} its designation "
                              f"names: check the curve is in newtons and seconds ({motor.source or 'its file'})",
                              motor.total_impulse, None, "N·s")]
    # (a curve two classes off is in other units or another motor's: its impulse says nothing of the propellant)
    return out + _named_mismatch(motor, named) + _propellant_impulse(motor)


# s: the most impulse a kilogram of propellant gives, over standard gravity. The best amateur propellants give about
# 250–265 s at sea level (Sutton & Biblarz, Rocket Propulsion Elements); of the bundled solid motors' files 99 % lie
# under 248 s and all but five under 285 s. Above it the file's propellant mass is too small: the Cesaroni J210 .eng's
# 82.7 g for 836 N·s (1,031 s; its .rse gives 439 g), thrustcurve.org's Contrail hybrids' fuel grain without the
# nitrous oxide burned with it (the I727's 22 g for 616 N·s). Flown so, the burned propellant rides on to apogee.
PROPELLANT_ISP = 300.0
# s: the least a hybrid's propellant gives. Nitrous-oxide hybrids deliver about 150–230 s (Sutton & Biblarz), and a
# hybrid carries no delay or ejection charge to count in with it (black-powder files' propellant does: Estes' 1/2A6
# 44 s, Quest's A8 30 s); under this, more than half its propellant is no propellant. Contrail_G234.rse gives 498 g
# of its 544 g motor for 118 N·s (24 s): flown so, the burnout rocket is some 350 g lighter than the motor leaves it.
HYBRID_ISP = 80.0


def _propellant_impulse(motor) -> list[Finding]:
    """A warning where the motor's curve gives more impulse per kilogram of its file's propellant than any
    propellant gives (``PROPELLANT_ISP``): from burnout the flight carries mass the motor has burned; or, for a
    hybrid, less than any hybrid's (``HYBRID_ISP``): from burnout the flight has shed mass the motor keeps."""
    from .inputs.motors import G0, file_name
    propellant, impulse = motor.propellant_mass, motor.total_impulse
    if not propellant > 0 or not impulse > 0:
        return []
    isp = impulse / (propellant * G0)
    hybrid = motor.case == "hybrid"
    if isp > PROPELLANT_ISP:
        bound, least = PROPELLANT_ISP, impulse / (G0 * PROPELLANT_ISP)
        said = (f"more than any propellant gives ({bound:.0f} s at most: at least {least * 1000:.3g} g burns)"
                + ("; a hybrid's file may give its fuel alone, not the oxidiser burned with it" if hybrid else ""))
        flown = (f"carries at least {(least - propellant) * 1000:.3g} g the motor has burned (a burnout margin, "
                 "apogee and descent rate of a heavier rocket)")
    elif hybrid and isp < HYBRID_ISP:
        bound, most = HYBRID_ISP, impulse / (G0 * HYBRID_ISP)
        said = (f"less than any hybrid's ({bound:.0f} s at least: at most {most * 1000:.3g} g burns; is its loaded "
                "mass given as propellant?)")
        flown = (f"weighs at least {(propellant - most) * 1000:.3g} g less than the motor leaves it (a larger burnout "
                 "margin and a slower descent than it will have)")
    else:
        return []
    return [Finding("motor_curve", "warn", f"{isp:.0f} s", f"{'≤' if isp > bound else '≥'} {bound:.0f} s",
                    f"the {motor.designation}'s file ({file_name(motor) or 'its file'}) gives "
                    f"{propellant * 1000:.3g} g of propellant for its curve's {impulse:.4g} N·s: {isp:.0f} s of "
                    f"specific impulse, {said}"
                    f"{_propellant_elsewhere(motor)}; flown as written, from burnout on the rocket {flown}",
                    isp, bound, "s", "at_most" if isp > bound else "at_least")]


def _propellant_elsewhere(motor) -> str:
    """"; its other files give 396–439 g (…)": the bundled files of ``motor`` whose propellant masses can be."""
    from .inputs.motor_catalogue import SAME_LENGTH, by_identity, identity
    from .inputs.motors import G0, file_name
    files = {file_name(m): m.propellant_mass for m in by_identity().get(identity(motor), ())
             if abs(m.length - motor.length) <= SAME_LENGTH and m.propellant_mass > 0
             and m.total_impulse <= m.propellant_mass * G0 * PROPELLANT_ISP
             and not (motor.case == "hybrid" and m.total_impulse < m.propellant_mass * G0 * HYBRID_ISP)}
    if not files:
        return ""
    lo, hi = min(files.values()) * 1000, max(files.values()) * 1000
    said = f"{lo:.3g}–{hi:.3g} g" if hi > lo else f"{lo:.3g} g"
    return f"; the bundled files of the {motor.manufacturer} {motor.designation} give {said} ({', '.join(files)})"


# A motor file's masses against the bundled catalogue's files of that motor (maker, designation, diameter and length:
# motor_catalogue.identity). 95 % of the catalogue's motors' files agree on the total mass within 3 %, 98 % within
# 9 % (the Estes C6's five: 22.7–23.1 g; their propellant 10.8–12.5 g): a file MOTOR_MASS_SLACK outside that motor's
# own span is another motor's number, or a slip (its empty case's 12.3 g typed as the total flew the Alpha GO at
# 1.72 cal, where the file's 23.1 g gives 0.99, NO-GO).
MOTOR_MASS_SLACK = 0.10
# cal: a mass slip that moves the margin more than this is larger than the method's own uncertainty (Barrowman
# against OpenRocket and the memo's tunnel, about 0.1–0.2 cal): the verdict rests on it, a no-go; less, a warning
MASS_MARGIN = 0.2
PROPELLANT_SHARE = 0.94   # the largest share of its total mass that any bundled motor's file gives as propellant
#                           (0.935; 99.5 % of them under 0.79): more leaves a case no motor has, and burnout's CG


def motor_mass(rocket: Rocket) -> list[Finding]:
    """A motor file's total and propellant mass against the bundled catalogue's files of the motor of that name
    (``MOTOR_MASS_SLACK``), and its propellant's share of its mass against any motor's (``PROPELLANT_SHARE``): how
    far reading the catalogue's mass would move the CG, in calibers, says whether the verdict rests on it
    (``MASS_MARGIN``: a fail) or not (a warning). A bundled motor is the catalogue's own."""
    if rocket.motor is None or rocket.motor.motor.source.startswith("bundled:"):
        return []
    motor = rocket.motor.motor
    total, propellant = motor.total_mass, motor.propellant_mass
    if not total > 0:
        return []
    off, share = _masses_off(motor)
    if not off and not share > PROPELLANT_SHARE:
        return []
    rounding = _mass_rounding(motor)
    launch_shift, burnout_shift = _mass_shifts(rocket, {w: near for w, _, near, _, _ in off},
                                               {w: start for w, _, _, _, start in off})
    step = (f" (stored to {motor.mass_step * 1000:g} g: {{}})" if motor.mass_step else "")
    words = [f"a {w} mass of {v * 1000:.3g} g{step.format(_band(v, rounding[w]))} where the bundled files of the "
             f"{motor.manufacturer} {motor.designation} give {said}" for w, v, _, said, _ in off]
    if share > PROPELLANT_SHARE:
        words.append(f"{share:.0%} of its mass as propellant, more than any motor's ({PROPELLANT_SHARE:.0%} at most): "
                     f"a case of {(total - propellant) * 1000:.3g} g")
    shift = max(launch_shift, burnout_shift)
    moved = (f"; with the catalogue's masses the CG moves {shift:.2g} cal (launch {launch_shift:.2g}, burnout "
             f"{burnout_shift:.2g}){' at the least' if motor.mass_step else ''}, and the margin with it" if off else "")
    status = "fail" if shift > MASS_MARGIN else "warn"
    if motor.source.startswith(STORED_SIMULATION):   # no header: the masses OpenRocket flew, its own motor file's
        who = f"the {motor.designation} as {motor.source} flew it"
        hint = (f"OpenRocket flew them from its own file of the {motor.designation}, not a bundled one: weigh the "
                "motor, or fly a file of it (--motor FILE). The stored masses are what fly")
    else:
        who = f"the {motor.designation}'s file ({motor.source or 'its file'})"
        hint = "is a number of its header another motor's, or mistyped (a case's mass as the total)? The file's " \
               "masses are what fly"
    return [Finding("motor_curve", status, f"{total * 1000:.3g} g", "the motor's own masses",
                    f"{who} gives {'; and '.join(words)}{moved}: {hint}", shift, MASS_MARGIN, "cal", "at_most")]


@kept.by_value(16)   # a sweep's variants fly the same motor: its masses against the catalogue's read once
def _masses_off(motor) -> tuple[tuple, float]:
    """(each of ``motor``'s file's masses off the bundled catalogue's files of it, its propellant's share of its
    total mass) of ``motor_mass``: each off (what, the file's, the catalogue's nearest, span words, its rounding's
    nearest to the catalogue)."""
    total, propellant = motor.total_mass, motor.propellant_mass
    spans, rounding = _catalogue_masses(motor), _mass_rounding(motor)
    off = []
    for what, value, (lo, hi) in zip(("total", "propellant"), (total, propellant), spans or ((None, None),) * 2):
        r = rounding[what]
        if lo is not None and value > 0 and not (lo * (1 - MOTOR_MASS_SLACK) <= value + r
                                                 and value - r <= hi * (1 + MOTOR_MASS_SLACK)):
            said = f"{lo * 1000:.3g}–{hi * 1000:.3g} g" if hi > lo else f"{lo * 1000:.3g} g"
            near = min(max(value, lo), hi)
            off.append((what, value, near, said, value + r if near > value else value - r))
    return tuple(off), propellant / total


def _mass_rounding(motor) -> dict:
    """How far a motor's masses inferred from rounded numbers (an .ork's stored motor mass, to the gram) may lie:
    half a step either side; the propellant, a difference of two of them, a whole step."""
    return {"total": motor.mass_step / 2, "propellant": motor.mass_step}


def _band(value: float, r: float) -> str:
    """"13.5–14.5 g": a mass of ``value`` kg rounded ±``r``."""
    return f"{(value - r) * 1000:.3g}–{(value + r) * 1000:.3g} g"


def _catalogue_masses(motor) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """((least, most) total mass, (least, most) propellant mass) of the bundled catalogue's files of ``motor``
    (every curve it read: ``motor_catalogue.by_digest``), kg; None when no file of the catalogue is of it."""
    from .inputs.motor_catalogue import SAME_LENGTH, by_identity, identity
    files = [m for m in by_identity().get(identity(motor), ())
             if abs(m.length - motor.length) <= SAME_LENGTH and m.total_mass > 0]
    if not files:
        return None
    totals = [m.total_mass for m in files]
    props = [m.propellant_mass for m in files if m.propellant_mass > 0]
    return (min(totals), max(totals)), ((min(props), max(props)) if props else (None, None))


def _mass_shifts(rocket: Rocket, near: dict, start: dict | None = None) -> tuple[float, float]:
    """How far, in calibers, the launch and burnout CGs move when the motor weighs the catalogue's ``near`` masses
    ({"total": kg, "propellant": kg}) in place of its file's (or of ``start``'s: the file's read at the edge of
    their rounding nearest the catalogue): the structure's mass and moment kept, the motor's part (at ignition,
    at burnout) scaled to them."""
    if not near:
        return 0.0, 0.0
    motor = rocket.motor.motor
    start = start or {}

    def masses(given: dict) -> tuple[float, float]:   # (at ignition, at burnout)
        total = given.get("total", motor.total_mass)
        return total, total - given.get("propellant", motor.propellant_mass)
    launch, burnout, _ = launch_and_burnout(rocket)
    ignition = motor_part(rocket, None)
    if ignition is None or not motor.total_mass > 0:
        return 0.0, 0.0
    # the motors the part is (a cluster's), from its mass at ignition: at burnout a file whose propellant is its whole
    # mass leaves a part of 0 g, which scaled by itself read "the CG moves 0 cal" for a case of 12 g read as none
    count = ignition.mass / motor.total_mass
    out = []
    for state, part, then, first in ((launch, ignition, masses(near)[0], masses(start)[0]),
                                     (burnout, motor_part(rocket, motor.burn_time), masses(near)[1],
                                      masses(start)[1])):
        if part is None or not state.mass > 0:
            out.append(0.0)
            continue
        mass, moment = state.mass - part.mass, state.mass * state.cg - part.mass * part.cg

        def cg(weighs: float) -> float:
            other = count * weighs
            return (moment + other * part.cg) / (mass + other)
        out.append(abs(cg(then) - cg(first)) / rocket.reference_diameter)
    return out[0], out[1]


def _named_mismatch(motor, named: tuple[int, str]) -> list[Finding]:
    """The warning of a curve whose impulse lies more than CLASS_EDGE outside the class its designation's letter
    names, or whose average thrust is more than NAMED_THRUST times from its number's ([] when both agree)."""
    impulse, average, number = motor.total_impulse, motor.average_thrust, named_thrust(motor.designation)
    low = 1.25 * 2.0 ** named[0]   # the class's bounds (NFPA 1122: A is 1.25–2.5 N·s, each letter doubles)
    outside = max(low / impulse, impulse / (2.0 * low)) - 1.0
    ratio = average / number if number else 1.0
    wrong = []
    if outside > CLASS_EDGE:
        side = "under" if impulse <= low else "over"
        wrong.append(f"{side} the {low:,g}–{2.0 * low:,g} N·s of the {named[1]} its letter names")
    if not 1.0 / NAMED_THRUST <= ratio <= NAMED_THRUST:
        wrong.append(f"{max(ratio, 1.0 / ratio):.3g} times {'under' if ratio < 1 else 'over'} the {number:g} N its "
                     "number names")
    if not wrong:
        return []
    return [Finding("motor_curve", "warn", f"{impulse:.4g} N·s", f"class {named[1]}",
                    f"the {motor.designation}'s thrust curve ({motor.source or 'its file'}) delivers {impulse:.3g} "
                    f"N·s (class {motor.impulse_class}) at an average {average:.3g} N: {'; '.join(wrong)}; is it "
                    "another motor's curve, or its designation mistyped? The curve is what flies, not its name",
                    impulse, None, "N·s")]


def _mount_hint(rocket: Rocket) -> str:
    """How to give the motor mount in the input the rocket came from."""
    if rocket.source.lower().endswith(".ork"):
        return "add its motor mount tube in OpenRocket (an inner tube marked as motor mount)"
    return "give the mount's inner diameter ([motor] mount_diameter" + (" in the --with file)" if rocket.mesh else ")")


def _fins(rocket: Rocket) -> list[Finding]:
    """The fin findings of the rocket's fins, and of each pod's against the pod's own body (its aft end, its
    tapers, its diameter: a pod's fins stand on it; a pod of fins alone, OpenRocket's phantom body, on nothing)."""
    out = []
    for f in rocket.fins:
        out += _fin_set(rocket, f, rocket.body, rocket.length, f"'{f.name}'", "")
    for pod in rocket.pods:
        aft = max((s.x1 for s in pod.body), default=rocket.length)
        for f in pod.fins:
            out += _fin_set(rocket, f, pod.body, aft, f"'{f.name}' of the pod '{pod.name}'",
                            f" of the pod '{pod.name}'" if pod.body else "", pod.count, pod)
    return out


def _close_fins(rocket: Rocket) -> list[Finding]:
    """Fins at one station much closer in roll than evenly spaced ones (close_fins.py): Barrowman's sum counts each
    plate's lift, with the fin–fin factor of as many evenly spaced fins, where plates so close lift little more than
    one. The truth lies between the sum and the reading of each close group as one fin: where the margin shown
    passes and that reading's does not, which holds is not known (``Finding.undecided``: ready incomplete)."""
    from .close_fins import close_fins
    out = []
    for found in close_fins(rocket):
        shown, read = _launch_margin(rocket), _launch_margin_at_cg(found.reduced, rocket)
        names = _quoted(found.sets)
        gap, even = math.degrees(found.gap), 360.0 / found.count
        said = (f"; read so, the launch margin is {read:.2f} cal, not {shown:.2f}"
                if shown is not None and read is not None else "")
        out.append(Finding("fins", "warn", f"{gap:.1f}°", f"≥ {0.5 * even:.0f}° apart",
                           f"{names} put {found.count} fins at one station, two of them only {gap:.1f}° apart in roll "
                           f"({even:.0f}° evenly spaced): Barrowman's sum counts every plate's lift, with the fin–fin "
                           f"interference of {found.count} evenly spaced fins, but plates so close lift little more "
                           f"than one, and no model here says how much; the margin lies between the sum's and that "
                           f"of each close group read as one fin{said}", gap, 0.5 * even, "°", "at_least",
                           lowers=None if not said else shown - read, undecided=True))
    return out


def _canards(rocket: Rocket) -> list[Finding]:
    """Fin sets lifting ahead of the launch CG (canards) with others behind it: Barrowman's sum takes each set in
    undisturbed air (Barrowman 1966, assumption 1: potential flow, no vortices; OpenRocket's FinSetCalc alike), but
    fins ahead at an angle of attack shed a downwash onto the fins behind, which then lift less than counted: the
    margin shown is likely high, by an amount no model here gives (a warning; the verdict stands on the sum)."""
    if len({f.x_root_le for f in rocket.fins}) < 2:   # (one station: no set ahead of another)
        return []
    from .aero.barrowman import barrowman, fin_cp
    launch = launch_and_burnout(rocket)[0]
    if not launch.mass > 0 or not math.isfinite(launch.cg) or all(fin_cp(f) > launch.cg for f in rocket.fins):
        return []   # (every set's CP behind the CG, as a sweep's variants mostly are: no whole Barrowman sum asked)
    own = {id(f) for f in rocket.fins}
    sets = [c for c in barrowman(rocket).components if id(c.part) in own and c.cn_alpha > 1e-6]   # (lifting)
    ahead, behind = [c for c in sets if c.cp < launch.cg], [c for c in sets if c.cp > launch.cg]
    if not ahead or not behind:
        return []
    share = sum(c.cn_alpha for c in ahead) / sum(c.cn_alpha for c in behind)
    return [Finding("fins", "warn", _quoted(ahead), "fins in undisturbed air",
                    f"{_quoted(ahead)} lift ahead of the CG (CP {_text(rocket, ahead[0].cp)}, the launch CG "
                    f"{_text(rocket, launch.cg)}), {share:.0%} of the lift of {_quoted(behind)} behind it: Barrowman's "
                    "sum takes each fin set in undisturbed air, but fins ahead shed a downwash onto the fins behind, "
                    "which then lift less than counted (not modelled here, nor by OpenRocket): the margin is likely "
                    "below the one shown; fly them with a margin to spare, or test the rocket's stability (a swing "
                    "test)")]


def _quoted(parts) -> str:
    """The parts' (or Barrowman components') names, quoted, joined by "and"."""
    return " and ".join(f"'{p.name}'" for p in parts)


def _launch_margin_at_cg(aero_of: Rocket, rocket: Rocket) -> float | None:
    """The launch margin in calibers of ``aero_of``'s Barrowman CP against ``rocket``'s launch CG (its parts')."""
    from .aero.barrowman import barrowman
    aero, launch = barrowman(aero_of), launch_and_burnout(rocket)[0]
    if math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0:
        return (aero.cp - launch.cg) / rocket.reference_diameter
    return None


def _tail_cone_fins(rocket: Rocket, f, tapered: list[BodySegment], pod, label: str) -> Finding | None:
    """A design's fin set or tube-fin set given no ``position`` that the default (flush with the aft end: the
    rocket's, or its pod's for ``pod``'s fins) stands on a tail cone (``tapered``, narrowing aft): where built fins end
    at the tail cone's front, as OpenRocket places a fin set at the aft end of its own tube, the CP lies well ahead (Big
    Von Kármán's 5 cm fins, 5 of their 14 cm root on its boat tail: 1.36 cal, GO; ahead of it 0.58, NO-GO; six tube
    fins 40 of their 60 mm on a boat tail, 1.36 cal GO, ahead of it 0.10). Both readings are said, with the launch
    margin of the set moved so; where the one shown passes and that one does not, one reading is GO and the other
    NO-GO (``Finding.undecided``). None where no body tube stands ahead of the tail cone to end them on (a nose and
    one long transition, a cone-bodied rocket: ahead of it lies the nose, where none builds fins), nothing to ask."""
    cone, tubes = max(tapered, key=lambda s: s.x1), isinstance(f, TubeFinSet)
    fore, length = (f.x0, f.length) if tubes else (f.x_root_le, f.root_chord)
    x0, u = cone.x0 - length, rocket.length_unit
    body = pod.body if pod is not None else rocket.body
    ahead = [s for s in body if s.x0 < cone.x0 - 1e-9 and s.x1 > x0 + 1e-9]
    if x0 < 0.0 or not ahead or any(s.kind != "body" for s in ahead):
        return None
    said, lowers = "", None
    radius = body_radius_at(pod.body if pod is not None else rocket.body, x0 + 0.5 * length)
    if x0 >= 0.0 and radius > 0:
        cg = f.structure.cg   # (a weighed cg moves with them)
        structure = replace(f.structure, cg=None if cg is None else cg + x0 - fore)
        moved = {"x0": x0} if tubes else {"x_root_le": x0}
        if tubes and abs(f.outer_radius - touching_radius(f.body_radius, f.count)) < 1e-9:
            # the default diameter (touching the body there) is the one touching it where they are moved
            wall = f.outer_radius - f.inner_radius
            moved.update(outer_radius=touching_radius(radius, f.count), inner_radius=touching_radius(radius, f.count)
                         - wall)
        ahead = replace(f, body_radius=radius, structure=structure, **moved)
        margins = [m for m in map(_launch_margin, (rocket, _with_part(rocket, f, ahead, pod))) if m is not None]
        if len(margins) == 2:
            said, lowers = (f"; ending at the front of '{cone.name}' (position = {units.to(x0, u):.4g}) the launch "
                            f"margin is {margins[1]:.2f} cal, not {margins[0]:.2f}"), margins[0] - margins[1]
    whose, edge = "the pod's" if pod is not None else "the", "fore end" if tubes else "root's leading edge"
    return Finding("fins", "warn", f.name, "root on a cylinder",
                   f"{label} have no position, so they sit flush with {whose} aft end, "
                   f"{_text(rocket, min(length, fore + length - cone.x0))} of their {'length' if tubes else 'root'} on "
                   f"'{cone.name}', a tapering surface the model takes at one radius: give their position (their "
                   f"{edge} from the nose tip){said}", lowers=lowers, undecided=True)


def _with_part(rocket: Rocket, f, moved, pod=None) -> Rocket:
    """``rocket`` with its fin set or tube-fin set ``f`` (a fin set of ``pod``'s) replaced by ``moved``."""
    if pod is not None:
        pods = tuple(replace(p, fins=tuple(moved if g is f else g for g in p.fins)) if p is pod else p
                     for p in rocket.pods)
        return replace(rocket, pods=pods)
    if isinstance(f, TubeFinSet):
        return replace(rocket, tube_fins=tuple(moved if g is f else g for g in rocket.tube_fins))
    return replace(rocket, fins=tuple(moved if g is f else g for g in rocket.fins))


def _tip_chord(points: np.ndarray, span: float) -> float:
    """The chord across an outline's points at its ``span`` (within 1e-9 m; 0 with fewer than two there): a few
    points (a trapezoid's 4) as plain floats, many (an elliptical outline's 181) by numpy, the same numbers either
    way (four numpy calls on a trapezoid's cost more than its loop)."""
    if len(points) <= 16:
        tip = [x for x, y in points.tolist() if y >= span - 1e-9]
        return max(tip) - min(tip) if len(tip) >= 2 else 0.0
    tip = points[points[:, 1] >= span - 1e-9, 0]
    return float(tip.max() - tip.min()) if len(tip) >= 2 else 0.0


def _fin_set(rocket: Rocket, f, body: tuple[BodySegment, ...], aft: float, label: str, of: str,
             count: int = 1, pod=None) -> list[Finding]:
    """The findings of one fin set ``f`` (named ``label`` in them) on ``body``, whose aft end is ``aft`` (``of``
    says whose: "" for the rocket's; ``count``: how many of it, a pod's its pods; ``pod``: the pod it is on)."""
    out = []
    x0, x1 = f.x_root_le, f.x_root_le + f.root_chord
    under = [s for s in body if s.x0 < x1 - 1e-9 and s.x1 > x0 + 1e-9]
    tapered = [s for s in under if s.kind in ("nose", "transition") and _tapers_under(s, f, x0, x1)]
    if tapered:
        kinds = " and ".join(sorted({"the nose cone" if s.kind == "nose" else "a transition" for s in tapered}))
        tail = [s for s in tapered if s.kind == "transition" and s.r_aft < s.r_fore]   # (narrowing aft)
        mine = f in rocket.fins or pod is not None
        moved = _tail_cone_fins(rocket, f, tail, pod, label) if tail and mine and not f.placed else None
        out.append(moved or Finding("fins", "warn", f.name, "root on a cylinder",
                                    f"{label} stand on {kinds}: their root follows a tapering surface the "
                                    "model takes at one radius"))
    elif rocket.mesh is None:   # (a mesh's fitted parts: its reader says how the radius varies along the root)
        for s in under:   # on a part that barely tapers there, still not the cylinder Barrowman's fin term takes
            a, b = max(x0, s.x0), min(x1, s.x1)
            if s.kind in ("nose", "transition") and b - a >= TAPER_SHARE * f.root_chord:
                what = "the nose cone" if s.kind == "nose" else "a transition"
                out.append(Finding("fins", "warn", _text(rocket, b - a), "root on a cylinder",
                                   f"{label} run {_text(rocket, b - a)} onto {what} (from {_text(rocket, a)} to "
                                   f"{_text(rocket, b)} of their root, {_text(rocket, x0)} to {_text(rocket, x1)}): "
                                   "Barrowman's fin term takes the root on a cylindrical body"
                                   + (", and a root across the nose cone's joint would glue the nose on"
                                      if s.kind == "nose" else "")))
    if f.root_chord <= 0.0:   # an outline touching the body at one point at most: nothing to divide by
        out.append(Finding("fins", "fail", f.name, "a root chord > 0",
                           f"{label} have no root chord (their outline meets the body at one point at most): "
                           "they do not stand on the body; check the fins' outline"))
    elif f.thickness > FIN_BLOCK * f.root_chord:   # a slip of the decimal point or the unit: its mass and drag off
        out.append(Finding("fins", "warn", _text(rocket, f.thickness), f"≤ {FIN_BLOCK:.0%} of the root chord",
                           f"{label} are {_text(rocket, f.thickness)} thick on a {_text(rocket, f.root_chord)} "
                           f"root chord ({f.thickness / f.root_chord:.0%}): a block, not a fin; check the "
                           "thickness, which sets their mass and drag", f.thickness / f.root_chord, FIN_BLOCK, "",
                           "at_most"))
    film = _thin_fins(rocket, f, label, count)
    out += [film] if film else []
    reach = f.span / (2.0 * f.body_radius) if f.body_radius > 0 else 0.0
    if reach > FIN_SPAN:   # 500 for 50 mm: their lift dwarfs the body's, a margin no one could fly; a no-go,
        # as the size of a rocket none is built as is: a GO for it would judge a rocket that does not exist
        out.append(Finding("fins", "fail", _text(rocket, f.span), f"≤ {FIN_SPAN:g} body diameters",
                           f"{label} span {_text(rocket, f.span)}, {reach:.0f} diameters of the body they stand "
                           f"on: no model rocket's fins reach so far; check the span{_span_unit(rocket, f)}",
                           reach, FIN_SPAN, "", "at_most"))
    elif reach >= FIN_TIPWIDE and written_unit(rocket) is not None and rocket.mesh is None:
        out.append(_wide_fins(rocket, f, label, reach))
    tip_chord = _tip_chord(f.points, f.span)
    if f.root_chord > 0 and tip_chord > FIN_TIP * f.root_chord + (0.0 if rocket.mesh is None else MESH_SLACK):
        # (a slip of its digits or its unit)
        out.append(Finding("fins", "warn", _text(rocket, tip_chord), f"≤ {FIN_TIP:g} root chords",
                           f"{label} are {_text(rocket, tip_chord)} long at the tip on a "
                           f"{_text(rocket, f.root_chord)} root ({tip_chord / f.root_chord:.1f} times): fins are "
                           "rarely built so; check the tip chord", tip_chord / f.root_chord, FIN_TIP, "",
                           "at_most"))
    overhang, diameter = f.x_aft - aft, 2.0 * f.body_radius
    behind = FIN_BEHIND * max(f.root_chord, diameter)
    slack = 1e-9 if rocket.mesh is None else MESH_SLACK
    if overhang > behind + slack:   # a slip of the sweep or the tip chord: the fins' lift, the CP far aft, a false GO
        out.append(Finding("fins", "fail", _text(rocket, overhang), f"≤ {_text(rocket, behind)}",
                           f"the swept tips of {label} reach {_text(rocket, overhang)} behind the aft end{of}, "
                           f"more than their {_text(rocket, f.root_chord)} root chord and the body's "
                           f"{_text(rocket, diameter)} diameter: no model rocket's fins trail so far; "
                           + ("check the sweep and the tip chord" if f.kind == "trapezoidal" else
                              "check the outline's points"), overhang, behind, "m",
                           "at_most"))
    elif overhang > FIN_TRAIL * max(f.root_chord, diameter) * (1 + 1e-9) + 1e-9:   # (OpenRocket's half: a built one)
        out.append(Finding("fins", "warn", _text(rocket, overhang), f"≤ {_text(rocket, FIN_TRAIL * behind)}",
                           f"the swept tips of {label} reach {_text(rocket, overhang)} behind the aft end{of}, "
                           f"more than half their {_text(rocket, f.root_chord)} root chord and the body's "
                           f"{_text(rocket, diameter)} diameter: built fins trail by half a root chord at most (their "
                           "tips unsupported, the first to break on landing); counted in the CP and the outline, but "
                           + ("check the sweep and the tip chord" if f.kind == "trapezoidal" else
                              "check the outline's points"), overhang, FIN_TRAIL * behind, "m", "at_most"))
    elif overhang > 1e-6:
        out.append(Finding("fins", "info", f.name, "", f"the swept tips of {label} reach "
                           f"{_text(rocket, overhang)} behind the aft end{of} (counted in the CP and the outline)"))
    return out + _wedge_mass(rocket, f, label)


def _wedge_mass(rocket: Rocket, f, label: str) -> list[Finding]:
    """A design's wedge fins (sharpened edges) whose mass is their material's: the flat plate's, as for every
    section in a design file, where the bevels cut 1 − a/c̄ of it away (a double wedge, a = c̄/2: half)."""
    if (f.section or rocket.fin_section) != "wedge" or f.structure.mass is not None or rocket.mesh is not None \
            or not f.span > 0:
        return []
    half = 0.5 * geometry.fin_planform(f).area / f.span   # the mean chord's half: drag._bevel's cap
    cut = 0.5 if f.bevel is None or f.bevel >= half else f.bevel / (2.0 * half)
    shape = "a double wedge leaves" if cut == 0.5 else "their bevels leave"
    return [Finding("fins", "info", f.name, "", f"{label} are a wedge section whose mass is taken as the flat "
                    f"plate's, where {shape} about {1.0 - cut:.0%} of it: give their weighed mass")]


def _span_unit(rocket: Rocket, f) -> str:
    """"; did you mean 57 mm (2.244 in)?" where a fin span too long for any rocket, its number read in a smaller
    ruler unit than its design file's, spans what built fins do (under FIN_WIDE body diameters): an inch file's fins
    measured with a metric ruler. "" where none does, or no design file of the user's wrote it."""
    u = written_unit(rocket)
    if u is None or rocket.mesh is not None or f.body_radius <= 0:
        return ""
    number = units.to(f.span, u)
    for v in RULER_READINGS:
        span = number * units.KINDS["length"][v]
        if v != u and span < f.span and span <= FIN_WIDE * 2.0 * f.body_radius:
            return f"; did you mean {units.plain(number, 4)} {v} ({_text(rocket, span)})?"
    return ""


def _wide_fins(rocket: Rocket, f, label: str, reach: float) -> Finding:
    """A design's fins spanning ``reach`` (FIN_TIPWIDE–FIN_SPAN) body diameters, where built ones span under 3 (from
    FIN_WIDE a warning whose other reading, flipping the verdict, leaves it undecided: ``checks._reading_flips``;
    below it, where a few built fins reach (a Centuri Arrow 300's 2.8, a minimum-diameter rocket's), said, and a
    warning where that reading's margin is under 1 cal, but never undecided: every such rocket whose fins it needs
    would be, with no way for its builder to say which span is meant): their width tip to tip (W = 2s + d) typed
    as the span, which is measured from the
    body surface, reads each fin (W − d)/2 too long and the CP far aft (the Alpha's 3.98 in read 1.56 cal, GO, for
    0.85). The margin with the span read so, for the rocket's own fins (the outline's spanwise coordinates scaled: a
    trapezoid's exactly)."""
    d = 2.0 * f.body_radius
    meant = (f.span - d) / 2.0
    said, lowers, read_so = "", None, None
    if f in rocket.fins and meant > 0:
        k = meant / f.span
        narrow = replace(f, planform=tuple((x, y * k) for x, y in f.planform))
        other = replace(rocket, fins=tuple(narrow if g is f else g for g in rocket.fins))
        margins = [m for m in map(_launch_margin, (rocket, other)) if m is not None]
        if len(margins) == 2:
            said = f" (read so, the launch margin is {margins[1]:.2f} cal, not {margins[0]:.2f})"
            lowers, read_so = margins[0] - margins[1], margins[1]
    u = rocket.length_unit
    wide = reach >= FIN_WIDE
    warn = wide or (read_so is not None and read_so < Thresholds().stable)
    return Finding("fins", "warn" if warn else "info", _text(rocket, f.span),
                   f"< {FIN_WIDE if wide else FIN_TIPWIDE:g} body diameters",
                   f"{label} span {_text(rocket, f.span)}, {reach:.1f} diameters of the {_text(rocket, d)} body they "
                   f"stand on, where {'' if wide else 'most '}built fins span under "
                   f"{FIN_WIDE if wide else FIN_TIPWIDE:g}: the span is one fin's, measured from the "
                   "body surface to its tip; if it is the fins' width tip to tip, W, each spans (W − d)/2"
                   + (f": span = {units.to(meant, u):.4g}{said}" if meant > 0 else ""), reach,
                   FIN_WIDE if wide else FIN_TIPWIDE, "",
                   "at_most", lowers=lowers if wide else None, undecided=wide)   # (its builder knows which)


def thinner_than_paper(rocket: Rocket, thickness: float, built: tuple[float, float], check: str, said: str,
                       why: str, reread=None, thin: tuple[float, str] | None = None, stock=()) -> Finding | None:
    """A fin's or a wall's ``thickness`` (m) under FIN_FILM, thinner than paper: a slip of the unit (0.06 in typed
    in a mm file for a 1/16 in wall, 0.002 in an inch file for 2 mm fins), which makes the part's mass and so the CG
    wrong in silence. A finding (``check``'s) whose words are ``said`` (what is that thin), "thinner than paper: ",
    ``why`` (what to check), and the reading of its number in the file's unit within ``built`` (m) where one fits
    ("did you mean 0.06 in?"); None for a thicker one. ``thin``: (m, its words) a limit above FIN_FILM that no part
    built is under either (a fin's FIN_THIN of its root chord), held only to a bare number that has such a reading.
    ``reread(m)``: [(Part as read, Part of that thickness, how many)] where the number was bare in a file of the
    user's: how far its reading moves the CG decides, as ``solid_shells`` and ``motor_mass`` do, a fail where the
    margin falls by over MASS_MARGIN (1/8 in polystyrene fins typed 0.125 in a mm file weigh 0.8 g for 20: the
    Alpha read 1.11 cal, GO, for 0.24), else a warning. ``stock``: thicknesses sold (m), a reading of one first."""
    if not _may_be_thin(thickness, thin[0] if thin is not None else None, reread is not None):
        return None   # (as thick as a part is built: no reading of it is asked)
    u = rocket.length_unit
    number = units.to(thickness, u)
    readings = ("mm", "cm", "m", "in")
    sheets = [r for r in readings if r != u and any(abs(number * units.LENGTH[r] / t - 1) <= 0.015 for t in stock)]
    fits = fitting_unit(number, *built, exclude=u, readings=sheets) or fitting_unit(number, *built, exclude=u,
                                                                                     readings=readings)
    if thickness < FIN_FILM:
        words, limit, bound = "thinner than paper", f"≥ {units.to(FIN_FILM, 'mm'):g} mm", FIN_FILM
    elif fits:
        words, limit, bound = thin[1], f"≥ {_text(rocket, thin[0])}", thin[0]
    else:
        return None
    hint = f"; did you mean {number:g} {fits}?" if fits else ""
    status = "warn"
    if reread is not None and fits:
        got = _reread(rocket, reread(number * units.LENGTH[fits]))
        if got.moved and max(abs(m) for m in got.moved) >= SHELL_NOTED:
            moved, fails = _reread_said(rocket, got)
            status = "fail" if fails else status
            hint += (f" Read so, the CG lies {moved}: write the thickness with its unit (thickness = "
                     f'"{number:g} {fits}", or "{number:g} {u}" if that is meant)')
    return Finding(check, status, _text(rocket, thickness), limit, f"{said}, {words}: {why}{hint}", thickness,
                   bound, "m", "at_least")


def _may_be_thin(thickness: float, thin: float | None, bare: bool) -> bool:
    """Whether ``thinner_than_paper`` may find a part of ``thickness`` thin: under FIN_FILM, or (a bare number,
    ``bare``) under its ``thin`` limit."""
    return thickness < FIN_FILM or thin is not None and thickness < thin and bare


def _thin_fins(rocket: Rocket, f, label: str, count: int) -> Finding | None:
    """``thinner_than_paper`` of a fin set ``f`` (``count`` of them: a pod's its pods), thin too under FIN_THIN of
    its root chord where its bare thickness has a reading of a fin built."""
    def reread(t: float) -> list:
        return [(fin_part(f), fin_part(replace(f, thickness=t, structure=replace(f.structure, thickness=t))), count)]
    bare = f.structure.thickness_bare and written_unit(rocket) is not None
    if not _may_be_thin(f.thickness, FIN_THIN * f.root_chord, bare):   # (its words not made for nothing)
        return None
    share = f"{100 * f.thickness / f.root_chord:.2g} % of their {_text(rocket, f.root_chord)} root chord" \
        if f.root_chord > 0 else ""
    least = max(FIN_BUILT[0], FIN_THIN * f.root_chord)
    return thinner_than_paper(
        rocket, f.thickness, (least, min(FIN_BUILT[1], FIN_SHARE * f.root_chord)), "fins",
        f"{label} are {_text(rocket, f.thickness)} thick", "no fin is built so; check the thickness, which sets "
        "their mass and drag", reread if bare else None,
        (FIN_THIN * f.root_chord, f"{share}, thinner than fins are built ({100 * FIN_THIN:g} % of the root at the "
                                  f"least, card {units.to(FIN_BUILT[0], 'mm'):g} mm and up)"), FIN_STOCK)


def _reread_said(rocket: Rocket, got: _Hollowed) -> tuple[str, bool]:
    """("0.87 cal further aft at launch (…), the launch margin 0.24 cal, not 1.11", whether the verdict rests on
    it: the margin falls by over MASS_MARGIN, its CG its parts' (not --cg's)) of a part read anew (``_reread``)."""
    said = _moved_words(got.moved, "at launch")
    if rocket.cg_measured:   # (--cg: the launch margin is the balance point's; the mass and the flights still not)
        said += "; the launch CG is measured, so the margin does not rest on it, the mass and the flights do"
    elif got.margin is not None and f"{got.margin - got.moved[0]:.2f}" != f"{got.margin:.2f}":
        said += f", the launch margin {got.margin - got.moved[0]:.2f} cal, not {got.margin:.2f}"
    return said, not rocket.cg_measured and max(got.moved) > MASS_MARGIN


def _walls(rocket: Rocket) -> list[Finding]:
    """A nose cone's, body tube's, transition's (the rocket's and its pods') or tube fin's wall thinner than paper
    (``thinner_than_paper``): 0.06 in a mm file, meant in inches, reads a 0.2 g nose for 5 g and flips the verdict."""
    from .aero.barrowman import pod_part_name
    walls = [(s.name, s.structure, s, 1) for s in rocket.body]
    walls += [(pod_part_name(pod, s), s.structure, s, pod.count) for pod in rocket.pods for s in pod.body]
    walls += [(t.name, t.structure, None, 1) for t in rocket.tube_fins]
    out = []
    for name, structure, segment, count in walls:
        if structure.thickness is None or structure.mass is not None:   # solid, or weighed: its mass is not the wall's
            continue
        if not _may_be_thin(structure.thickness, None, False):   # (its words not made for nothing)
            continue
        wall = _text(rocket, structure.thickness)

        def reread(t: float, s=segment, n=count) -> list:   # (a wall as thick as the part's radius: solid)
            return [(body_part(s), body_part(_walled(s, min(t, max(s.r_fore, s.r_aft)))), n)]
        bare = segment is not None and structure.thickness_bare and written_unit(rocket) is not None
        film = thinner_than_paper(rocket, structure.thickness, WALL_BUILT, "body", f"'{name}' has a {wall} wall",
                                  "no rocket's wall is built so; check the thickness, which sets its mass and the CG",
                                  reread if bare else None)
        out += [film] if film else []
    return out


def fin_thickness_slip(number: float, unit: str, root_chord: float) -> str | None:
    """Why a design's bare fin thickness, ``number`` in its file's ``unit``, was likely written in another unit: so
    thick no fin is built — over the thickest fin stock ("usual_fin_thickness"'s 12.7 mm, 1/2 in plywood), or over
    FIN_SHARE of its ``root_chord`` (m) — where another reading of it is a fin built (within both, and over FIN_THIN
    of the root). 1.6 in a cm file, meant in mm, read as 16 mm G10 fins on a 90 mm root: 240 g for 24; 1.3 as 13 mm
    birch on a 14 cm root, 270 g for 27, GO in silence; 0.4 in on a 2.5 in root, 10 mm balsa. The words say how to
    keep it if meant (its unit written). A sheet's thickness (FIN_STOCK, within 1.5 %: 0.188 for 3/16) up to FIN_BLOCK
    of the root is a fin built, in any unit. A mm file has no smaller reading, so its thick fins stay the FIN_BLOCK
    warning's; a whole file in another unit (the Alpha's 2 mm fins on its 50 mm root read in inches) has no reading
    a fin of its root, so it is left to the rocket's size (size_error, units_missing). None: no such slip."""
    usual, thickness = RANGES["usual_fin_thickness"], number * units.LENGTH[unit]
    thick, share = thickness > usual.high, thickness > FIN_SHARE * root_chord
    stock = any(abs(thickness / s - 1) <= 0.015 for s in FIN_STOCK) and thickness <= FIN_BLOCK * root_chord
    if not (thick or share) or stock:
        return None
    fits = fitting_unit(number, max(usual.low, FIN_THIN * root_chord), min(usual.high, FIN_SHARE * root_chord),
                        exclude=unit, readings=("mm", "cm", "in"))
    if fits is None:
        return None
    why = []
    if share:
        why.append(f"{100 * thickness / root_chord:.0f} % of the {units.to(root_chord, unit):.4g} {unit} root chord, "
                   f"where built fins are under {100 * FIN_SHARE:.0f} % (OpenRocket's examples' 1–9 %)")
    if thick:
        why.append(f"over the {units.to(usual.high, unit):.3g} {unit} of the thickest fin stock (1/2 in plywood)")
    return (f"{number:g} {unit} is thicker than fins are built: {', and '.join(why)}; did you mean "
            f'"{number:g} {fits}"? (if {number:g} {unit} is meant, write it with its unit: thickness = '
            f'"{number:g} {unit}")')


def _base_slip(rocket: Rocket, nose: BodySegment, after: tuple[BodySegment, ...]) -> str:
    """", or its diameter: did you mean 0.945 in?" where a nose's base is under half the part after it and another
    unit gives that part's size (a nose typed in inches in a mm file reads as a needle); "" otherwise."""
    d, u = 2.0 * nose.r_aft, rocket.length_unit
    wide = 2.0 * after[0].r_fore if after else 0.0
    if not d < 0.5 * wide:
        return ""
    fits = reading_near(units.to(d, u), wide, u)
    return (f", or its diameter: did you mean {units.to(d, u):.4g} {fits} ('{after[0].name}' after it is "
            f"{_text(rocket, wide)} across)?") if fits else ""


def _tube_fins(rocket: Rocket) -> list[Finding]:
    """A tube fin set whose neighbours cross (twelve 18 mm tubes round a 24 mm body, where seven fit): no rocket is
    built so, and the sum over its tubes (Barrowman eq. 3-106) counts their shared place twice; a no-go, as fins no
    rocket has. Neighbours touching is how tube fins are built (OpenRocket's automatic diameter makes them touch)."""
    out = []
    for t in rocket.tube_fins:
        between = 2.0 * t.axis_distance * math.sin(math.pi / t.count) if t.count > 1 else math.inf
        if between < 2.0 * t.outer_radius - APART:   # neighbours' axes 2R sin(π/n) apart, nearer than a diameter
            fit = math.floor(math.pi / math.asin(min(1.0, t.outer_radius / t.axis_distance)))
            wide = _text(rocket, 2.0 * t.outer_radius)
            out.append(Finding("fins", "fail", f"{t.count} × {wide}", f"≤ {fit} tubes",
                               f"the {t.count} tubes of '{t.name}', {wide} across, cross one another round the "
                               f"{_text(rocket, 2.0 * t.body_radius)} body, where {fit} fit: no rocket is built so; "
                               "check the count and the diameter", t.count, fit, "", "at_most"))
        # tubes on a nose cone or tail cone: glued along a cylinder as built, set here at its radius at their middle
        tapered = [s for s in rocket.body if s.kind in ("nose", "transition") and s.x0 < t.x1 - 1e-9
                   and s.x1 > t.x0 + 1e-9 and _tapers_under(s, t, t.x0, t.x1)]
        tail = [s for s in tapered if s.kind == "transition" and s.r_aft < s.r_fore]   # (narrowing aft)
        if tail and not t.placed:
            out.append(_tail_cone_fins(rocket, t, tail, None, f"'{t.name}'"))
        elif tapered:
            kinds = " and ".join(sorted({"the nose cone" if s.kind == "nose" else "a transition" for s in tapered}))
            out.append(Finding("fins", "warn", t.name, "root on a cylinder",
                               f"'{t.name}' stand on {kinds}: the tubes are set at one radius of a tapering "
                               "surface, which they would not touch along their length"))
    return out


def _long_tube_fins(rocket: Rocket) -> list[Finding]:
    """Tube fins longer than 0.64 bores, read both ways (aero/tube_fins.py): Ribner's ring-wing slope, lifting-line
    theory for short rings, which the CP takes (as OpenRocket's), and slender-body theory's 4π r_i² a tube, the
    long-ring limit, which lifts less there. The truth lies between; where the margin shown passes and the slender
    reading's does not, which holds is not known (``Finding.undecided``: ready incomplete)."""
    from .aero import tube_fins as tf
    from .aero.barrowman import barrowman
    a_ref = rocket.reference_area
    slender = {id(t): (t, tf.slender_cn_alpha(t, a_ref)) for t in rocket.tube_fins}
    long = {k: (t, cn) for k, (t, cn) in slender.items() if cn < tf.cn_alpha(t, a_ref)}
    if not long:
        return []
    aero = barrowman(rocket)
    terms = [(long[id(c.part)][1] if id(c.part) in long else c.cn_alpha, c.cp) for c in aero.components]
    total = sum(cn for cn, _ in terms)
    if not (math.isfinite(aero.cp) and aero.cn_alpha > 0 and total > 0):
        return []
    forward = aero.cp - sum(cn * x for cn, x in terms) / total   # m: how far the slender reading's CP is ahead
    shown = _launch_margin(rocket)
    said = (f"; read so, the CP is {_text(rocket, forward)} further forward and the launch margin is "
            f"{shown - forward / rocket.reference_diameter:.2f} cal, not {shown:.2f}") if shown is not None else ""
    sets = [t for t, _ in long.values()]
    bores = ", ".join(f"{t.length / (2.0 * t.inner_radius):.2f}" for t in sets)
    return [Finding("fins", "warn", f"{bores} bores long", "ring-wing theory",
                    f"{_quoted(sets)}: tubes {bores} bores long. Their lift is Ribner's ring-wing slope (lifting-line "
                    f"theory, for rings shorter than wide; as OpenRocket), CNα "
                    f"{sum(tf.cn_alpha(t, a_ref) for t in sets):.2f} in all; slender-body theory, the limit for long "
                    f"rings, gives {sum(cn for _, cn in long.values()):.2f} (4π r² a tube). The truth lies between, "
                    f"nearer the slender one the longer the tubes{said}",
                    lowers=forward / rocket.reference_diameter if shown is not None else None, undecided=True)]


def _tapers_under(segment: BodySegment, fins, x0: float, x1: float) -> bool:
    """Whether the tapering ``segment`` changes the surface under the fins' root (x0–x1) enough to matter: over
    at least TAPER_SHARE of the root, by at least TAPER_STEP of the body radius. A mesh's tail step a fraction
    of a millimetre under the root's end, or a "transition" that barely tapers, does not."""
    a, b = max(x0, segment.x0), min(x1, segment.x1)
    step = abs(float(segment.radius(np.array([a]))[0]) - float(segment.radius(np.array([b]))[0]))
    return b - a >= TAPER_SHARE * (x1 - x0) and step >= TAPER_STEP * fins.body_radius   # (x1 − x0: the root chord)


def _guides(rocket: Rocket) -> list[Finding]:
    """A launch lug or rail button reaching behind the aft end or ahead of the nose tip: read as it is (every reader
    refuses one whose middle is off the body), its overhang said, as OpenRocket flies it: a guide's aft end is the
    rail's last touch (one ahead of the tip, its front end the first)."""
    out = []
    for g in rocket.lugs:
        over, ahead = g.x + g.length - rocket.length, -g.x
        for beyond, where, on in ((over, "behind the aft end", rocket.length - g.x), (ahead, "ahead of the nose tip",
                                                                                     g.x + g.length)):
            if beyond > 1e-6:
                out.append(Finding("body", "info", g.name, "", f"'{g.name}' reaches {_text(rocket, beyond)} {where} "
                                   f"({_text(rocket, min(on, g.length))} of its {_text(rocket, g.length)} on the "
                                   "body): read as it is, a guide on the rail"))
    return out


def _pods(rocket: Rocket) -> list[Finding]:
    """The warnings of where the pods stand (pod_place.py: a ring tail, a pod sunk into the body), for every input;
    the places that leave no margin to judge are the rocket's ``incomplete`` reasons, given by its reader."""
    from .pod_place import places
    return [Finding("body", "warn", p.pod, "beside the body", p.sentence)
            for p in places(rocket.body, rocket.pods, rocket.length_unit) if not p.incomplete] if rocket.pods else []


def _body(rocket: Rocket) -> list[Finding]:
    """A nose longer than any built (a slip of its length: the rocket, its CG and CP move with it)."""
    out = []
    for i, nose in ((i, s) for i, s in enumerate(rocket.body) if s.kind == "nose" and s.r_aft > 0):
        fineness = (nose.x1 - nose.x0) / (2.0 * nose.r_aft)
        if fineness > NOSE_FINENESS:
            out.append(Finding("body", "fail", _text(rocket, nose.x1 - nose.x0), f"≤ {NOSE_FINENESS:g} diameters",
                               f"'{nose.name}' is {_text(rocket, nose.x1 - nose.x0)} long, {fineness:.3g} times its "
                               f"{_text(rocket, 2.0 * nose.r_aft)} base: no nose cone is built so; check its length"
                               + _base_slip(rocket, nose, rocket.body[i + 1:i + 2]), fineness, NOSE_FINENESS, "",
                               "at_most"))
        elif fineness < NOSE_STUBBY and rocket.mesh is None:   # (a mesh's nose is its own shape, fitted)
            out.append(Finding("body", "warn", _text(rocket, nose.x1 - nose.x0), f"≥ {NOSE_STUBBY:g} diameters",
                               f"'{nose.name}' is {_text(rocket, nose.x1 - nose.x0)} long, {fineness:.2g} times its "
                               f"{_text(rocket, 2.0 * nose.r_aft)} base: no nose cone is built so blunt (a hemisphere "
                               f"is 0.5); check its length{_caliber_slip(rocket, nose)}", fineness, NOSE_STUBBY, "",
                               "at_least"))
    return out


def _caliber_slip(rocket, nose: BodySegment) -> str:
    """"; did you mean 3 calibers (72 mm), or 3 in (76.2 mm)?" for a design's stubby nose whose length, as written,
    is a nose's length in calibers (0.5–12, a hemisphere's to NOSE_FINENESS), and in another unit where one reads a
    nose of that fineness too; "" where no file of the user's wrote it (an .ork's) or no reading fits."""
    u, d = written_unit(rocket), 2.0 * nose.r_aft
    if u is None:
        return ""
    number = units.to(nose.x1 - nose.x0, u)
    said = [f"{number:g} calibers ({_text(rocket, number * d)})"] if 0.5 <= number <= NOSE_FINENESS else []
    other = fitting_unit(number, 0.5 * d, NOSE_FINENESS * d, exclude=u, readings=("mm", "cm", "in"))
    said += [f"{number:g} {other} ({_text(rocket, number * units.LENGTH[other])})"] if other else []
    return f"; did you mean {', or '.join(said)}?" if said else ""


# m: the wall a shell material's nose or tail cone is read with to show what its solid reading moves: 1/16 in, the
# wall of the Estes plastic nose cone in OpenRocket's parts database (Estes.orc: the Dart's polystyrene nose 1.59 mm;
# its Bull Pup tail cone 2.2 mm). Thinner walls (a blow-moulded nose's, a print's two 0.4 mm perimeters) weigh less
# and move the CG further, so the shift said is the least likely one.
SHELL_WALL = 0.0015875
SHELL_LIMIT = "a shell's wall"   # the solid-shell check's limit: how checks.with_configurations finds its row
SHELL_NOTED = 0.05   # cal: a CG moved less than this by the parts read hollow is said (info), not a warning: the
#                      margins print to 0.01 cal, and a GO's headline must not be a pod nose's 0.01 cal


def _solid(rocket: Rocket) -> list[tuple[BodySegment, int, str]]:
    """A design's nose cones and transitions of a shell material (materials.shell) with neither a wall ``thickness``
    nor a weighed ``mass``, read solid: (the segment, how many (a pod's: its pods), its name as the component table
    gives it). An .ork's part is solid only when marked "filled" (its export says ``solid = true``: meant so, as
    ``Structure.solid``); a mesh's is its own shape."""
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml"):
        return []
    from .aero.barrowman import pod_part_name
    segments = [(s, 1, s.name) for s in rocket.body] + [(s, pod.count, pod_part_name(pod, s)) for pod in rocket.pods
                                                         for s in pod.body]
    return [(s, n, name) for s, n, name in segments if s.structure.mass is None and _read_solid(s)]


def _read_solid(s: BodySegment) -> bool:
    """Whether a design's nose cone or transition of a shell material is read solid for want of a wall ``thickness``
    (not said solid), though no such part is built so."""
    st = s.structure
    return (s.kind in ("nose", "transition") and st.thickness is None and not st.solid
            and materials.shell(st.material, st.density) and SHELL_WALL < max(s.r_fore, s.r_aft))


class _Hollowed(NamedTuple):
    moved: list[float]          # cal: how far the CG moves (+ aft) at launch and at burnout, the parts read hollow
    margin: float | None        # cal: the launch margin as read solid; None: no margin to judge
    parts: list                 # [(solid Part, hollow Part, count)]


def _hollowed(rocket: Rocket, solid) -> _Hollowed:
    """What ``solid``'s parts read with a SHELL_WALL wall change of ``rocket``'s CG (each state's, from its parts)."""
    return _reread(rocket, [(body_part(s), body_part(_walled(s, SHELL_WALL)), n)
                            for s, n, _ in solid])


def _walled(s: BodySegment, thickness: float) -> BodySegment:
    """``s`` with a wall ``thickness`` (m)."""
    return replace(s, structure=replace(s.structure, thickness=thickness))


def _reread(rocket: Rocket, parts) -> _Hollowed:
    """How ``rocket``'s CG (each state's) moves when each of ``parts`` [(Part as read, Part read anew, how many)] is
    read anew, and its launch margin as read."""
    from .aero.barrowman import barrowman
    d = rocket.reference_diameter
    launch, burnout, _ = launch_and_burnout(rocket)

    def hollow_cg(state) -> float:
        mass = state.mass + sum(n * (h.mass - p.mass) for p, h, n in parts)
        return (state.mass * state.cg + sum(n * (h.mass * h.cg - p.mass * p.cg) for p, h, n in parts)) / mass
    moved = [(hollow_cg(state) - state.cg) / d for state in (launch, burnout) if state.mass > 0]
    aero = barrowman(rocket)
    judged = math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0
    return _Hollowed(moved, (aero.cp - launch.cg) / d if judged else None, parts)


def _moved_words(moved: list[float], at: str) -> str:
    """"0.73 cal further forward at launch (0.86 at burnout)": the way from the sign (+ aft)."""
    def way(m: float) -> str:
        return "aft" if m > 0 else "forward"
    later = ""
    if len(moved) > 1:
        later = f" ({abs(moved[1]):.2f}{'' if way(moved[1]) == way(moved[0]) else ' ' + way(moved[1])} at burnout)"
    return f"{abs(moved[0]):.2f} cal further {way(moved[0])} {at}{later}"


def solid_shells(rocket: Rocket, uppers=()) -> list[Finding]:
    """A design's nose cone or transition of a shell material (moulded, printed, rolled or laid up: ``_solid``) read
    solid, which no such part is (the Alpha III's polystyrene nose weighed 19.1 g, STABLE 2.08 cal, GO, where its
    1 mm wall gives 3.7 g and 0.12 cal, NO-GO). How far the CG moves with it read hollow (SHELL_WALL) says whether a
    verdict rests on it: moved aft by over MASS_MARGIN (as motor_mass) in a configuration whose CG is its parts', a
    fail; else a warning. Moved forward (a tail cone, behind the CG), the margin shown is the lower one: the verdict
    is conservative. ``uppers``: [(label, Rocket)] of a staged design's upper configurations, judged alike: --cg
    measures the stack's launch CG (``rocket.cg_measured``), never an upper stage's, which is its parts'."""
    solid = _solid(rocket)
    if not solid:
        return []
    stack = _hollowed(rocket, solid)
    if not stack.moved:
        return []
    grams = rocket.mass_unit

    def weight(part, n: int) -> str:
        return f"{units.to(n * part.mass, grams, 'mass'):.3g} {grams}"

    def material(s: BodySegment) -> str:   # (a density alone: materials.SHELL_DENSITY's)
        given = s.structure.material
        return given if materials.known(given) else f"{given}, a plastic's or a laid-up composite's density"
    named = " and ".join(f"'{name}' ({material(s)}, {weight(p, n)} solid, {weight(h, n)} hollow"
                         + (f", its {n} pods together)" if n > 1 else ")")
                         for (s, n, name), (p, h, _) in zip(solid, stack.parts))
    said = _reread_said(rocket, stack)[0]
    resting = [] if rocket.cg_measured else [stack.moved]   # the configurations whose margins rest on the parts
    for label, upper in uppers:
        parts = _solid(upper)
        if not parts:
            continue
        up = _hollowed(upper, parts)
        if not up.moved:
            continue
        resting.append(up.moved)
        whose = " (its CG the parts': --cg measures the stack's)" if rocket.cg_measured else ""
        said += f"; in {label}{whose} it lies {_moved_words(up.moved, 'at ignition')}" + (
            f", its margin {up.margin - up.moved[0]:.2f} cal, not {up.margin:.2f}" if up.margin is not None else "")
    aft = max((max(m) for m in resting), default=None)   # cal: the largest fall of a margin that rests on them
    fails = aft is not None and aft > MASS_MARGIN
    if resting and not fails and min(min(m) for m in resting) < -MASS_MARGIN:
        said += "; read hollow the margin only rises, so the one shown is the lower (conservative)"
    one, its = len(solid) == 1, "its" if len(solid) == 1 else "their"
    least = max(abs(x) for m in [stack.moved, *resting] for x in m) < SHELL_NOTED
    return [Finding("body", "fail" if fails else "info" if least else "warn",
                    f"{weight(stack.parts[0][0], solid[0][1])} solid",
                    SHELL_LIMIT,
                    f"{named} {'has' if one else 'have'} no wall `thickness` and no weighed `mass`, so "
                    f"{'it is' if one else 'they are'} read solid; moulded, printed and laid-up parts are hollow: "
                    f"with a {units.to(SHELL_WALL, rocket.length_unit):.3g} {rocket.length_unit} wall (the 1/16 in of "
                    f"Estes' plastic nose cones) the CG lies {said}: give {its} `thickness`, or {its} weighed `mass` "
                    "(a solid one's too)", aft if aft is not None else max(abs(m) for m in stack.moved),
                    MASS_MARGIN, "cal", "at_most")]


def _meet(r1: float, r2: float) -> bool:
    """Whether two body parts' radii at a joint meet (within DIAMETER_STEP)."""
    return abs(r1 - r2) <= DIAMETER_STEP * max(r1, r2)


def _steps(rocket: Rocket) -> list[Finding]:
    """Neighbouring body parts that do not meet: a step in diameter with no transition between them. Barrowman's
    sum, as OpenRocket's, gives the step no lift, where a transition of no length would give it CNα = 2·(d2² −
    d1²)/d_ref² at the step (Barrowman 1967 eq. 3-64 with the transition's length to 0): a step out facing forward
    (a 30 mm tube behind a 24 mm nose) lifts ahead of the CP, so the margin shown is overstated; a step in, facing
    aft, understated. The physics is left as OpenRocket's; the warning says by about how much, at the CP of the
    analysis's default Mach, and that a transition is what to model."""
    steps = [(fore, aft) for fore, aft in zip(rocket.body, rocket.body[1:])
             if not _meet(fore.r_aft, aft.r_fore)]
    if not steps:
        return []
    moved = _step_shifts(rocket, steps)
    out = []
    for (fore, aft), shift in zip(steps, moved):
        a, b = 2 * fore.r_aft, 2 * aft.r_fore
        facing = "forward" if b > a else "aft"
        effect = "" if shift is None else (
            f": its face ({facing}-facing) lifts as a transition of no length would, which neither this CP nor "
            f"OpenRocket's counts, so the margin shown is {'overstated' if shift > 0 else 'understated'} by about "
            f"{abs(shift):.2g} cal; model the step as a transition")
        out.append(Finding("body", "warn", f"{_text(rocket, a)} → {_text(rocket, b)}", "equal diameters",
                           f"'{fore.name}' ({_text(rocket, a)}) meets '{aft.name}' ({_text(rocket, b)}) "
                           f"with no transition between them{effect}",
                           lowers=shift if shift is not None and shift > 0 else None))   # (overstated: a fail)
    return out


def _swapped_ends(rocket: Rocket) -> list[Finding]:
    """A design's transition whose ``fore_diameter`` and ``aft_diameter`` read the other way round meet the parts
    on either side of it, where as written it steps at an end: the two typed swapped. A boat tail so written is a
    flare behind a step down (nobody builds it), and lifts aft of the CG, where the meant tail cone's lift is
    negative (Barrowman 1967 eq. 3-64): a 24 → 19 mm tail cone typed 19 → 24 read 1.10 cal, GO, for 0.92, NO-GO,
    its step warned as 0.075 cal. Both readings are said, with the launch margin read swapped: where the one shown
    passes and that one does not, one reading is GO and the other NO-GO (``Finding.undecided``)."""
    if rocket.mesh is not None or not rocket.source.lower().endswith(".toml"):
        return []
    out = []
    for i, t in enumerate(rocket.body):
        if t.kind != "transition" or _meet(t.r_fore, t.r_aft) or i == 0:
            continue
        fore, aft = rocket.body[i - 1], rocket.body[i + 1] if i + 1 < len(rocket.body) else None
        written = _meet(fore.r_aft, t.r_fore) and (aft is None or _meet(t.r_aft, aft.r_fore))
        swapped = _meet(fore.r_aft, t.r_aft) and (aft is None or _meet(t.r_fore, aft.r_fore))
        if written or not swapped:
            continue
        turned = replace(t, r_fore=t.r_aft, r_aft=t.r_fore)
        margins = [m for m in map(_launch_margin, (rocket, replace(rocket, body=tuple(
            turned if s is t else s for s in rocket.body)))) if m is not None]
        said, lowers = "", None
        if len(margins) == 2:
            said, lowers = f" Read so, the launch margin is {margins[1]:.2f} cal, not {margins[0]:.2f}", \
                margins[0] - margins[1]
        behind = f" and '{aft.name}' ({_text(rocket, 2 * aft.r_fore)}) behind it" if aft is not None else ""
        u = rocket.length_unit
        out.append(Finding("body", "warn", f"{_text(rocket, 2 * t.r_fore)} → {_text(rocket, 2 * t.r_aft)}",
                           "meets its neighbours",
                           f"'{t.name}' is written fore_diameter = {units.to(2 * t.r_fore, u):.4g}, aft_diameter = "
                           f"{units.to(2 * t.r_aft, u):.4g} ({u}); the other way round "
                           f"it meets '{fore.name}' ({_text(rocket, 2 * fore.r_aft)}) ahead of it{behind}, where as "
                           f"written it steps: fore_diameter is its end toward the nose, did you swap them?{said}",
                           lowers=lowers, undecided=True))
    return out


def _step_shifts(rocket: Rocket, steps) -> list[float | None]:
    """How much each step's lift (a transition of no length at the step) would take off the margin, in calibers
    (negative: add to it), the rest of the CP as Barrowman's sum has it; None where there is no CP to move."""
    from .aero.barrowman import barrowman
    aero = barrowman(rocket)
    d = rocket.reference_diameter
    out = []
    for fore, aft in steps:
        lift = 2.0 * ((2 * aft.r_fore) ** 2 - (2 * fore.r_aft) ** 2) / d ** 2
        total = aero.cn_alpha + lift
        if not (math.isfinite(aero.cp) and aero.cn_alpha > 0 and total > 0):
            out.append(None)
            continue
        out.append((aero.cp - (aero.cn_alpha * aero.cp + lift * aft.x0) / total) / d)
    return out
