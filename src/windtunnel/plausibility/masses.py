"""A design's weighed masses and mass items against the parts they belong to: a mass lighter than anything a rocket
carries, a density lighter than foam, a part's weighed mass or cg far from its material's and its shape's, a
``[[mass]]`` given twice or weighing what the whole rocket does, and a mass placed where the rocket has no room for
it (``_crammed``). Each says the launch margin its other reading gives."""
from __future__ import annotations

import math
from dataclasses import replace

from .. import kept, materials, units
from ..limits import FOAM_LIGHTEST, LB_FT3, light_density
from ..mass import Part, body_part, fin_part, motor_part, structure_parts, tube_fin_part
from ..model import BodySegment, Rocket
from .finding import Finding, _launch_margin, _reread, _text_in, written_unit
from .mass_units import FEATHER, MASS_UNSAID, _launch_kg, mass_readings, mass_unit_hint
from .motor_mount import _part_word
from .thickness import SHELL_WALL, WALL_BUILT, _read_solid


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
    return kept.on(rocket, "design parts", lambda: (*[(s.name, s, body_part) for s in rocket.body],
                                                    *[(f.name, f, fin_part) for f in rocket.fins],
                                                    *[(t.name, t, tube_fin_part) for t in rocket.tube_fins]))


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
    structure = sum([p.mass for p in structure_parts(rocket)])
    motor = motor_part(rocket, None)
    flown = structure + (motor.mass if motor is not None else 0.0)
    nose = rocket.body[0].x1 if rocket.body and rocket.body[0].kind == "nose" else 0.0
    grams = rocket.mass_unit

    def weight(kg: float) -> str:
        return f"{units.to(kg, grams, 'mass'):.3g} {grams}"
    # (the part as read, as read the other way, what that way is, the component weighed: None for a [[mass]])
    # (an .ork's mass components are parts of OpenRocket's tree, not a pasted table's: its overrides are asked)
    # (a [[mass]] read the other way, left out, is made only where it is asked: a sweep's every variant asks this)
    typed = written_unit(rocket) is not None
    asked = [(read, None, "without it", None) for m in rocket.masses
             if m.origin == "given" and m.mass > 0 and m.x >= nose and typed
             for read in [Part(m.name, "mass", m.mass, m.x, m.inertia, m)]]
    asked += [(read, own, f"read as its material's {weight(own.mass)}{wall},", (c, wall)) for read, own, c, wall in
              _whole_weighed_parts(rocket)]
    for read, other, way, weighed in asked:
        # the rest of the rocket, the part read the other way (a [[mass]] left out, a part as its material), without
        # the motor and with it: a part's own mass typed as the whole's replaces that part's, a [[mass]] adds to it
        airframe = structure - read.mass + (0.0 if other is None else other.mass)
        rests = [(airframe, "without its motor" if motor is not None else "")]
        if motor is not None:
            rests.insert(0, (airframe + motor.mass, "with its motor"))
        near = [(rest, how) for rest, how in rests if rest > 0 and abs(read.mass - rest) <= WHOLE_MASS * rest]
        if not near:
            continue
        rest, how = near[0]
        if other is None:
            other = replace(read, mass=0.0, inertia=0.0)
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
    from ..ballast_room import most_ballast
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
