"""Parts' thickness: a fin or a wall thinner than paper or than built (``thinner_than_paper``: a unit's slip), a
design's bare fin thickness thicker than fins are built (``fin_thickness_slip``, asked on reading), and a nose cone
or transition of a shell material with no wall, read solid (``solid_shells``)."""
from __future__ import annotations

from dataclasses import replace

from .. import materials, units
from ..aero.barrowman import pod_part_name
from ..limits import RANGES, fitting_unit
from ..mass import body_part, fin_part
from ..model import BodySegment, Rocket
from .finding import Finding, MASS_MARGIN, _Hollowed, _moved_words, _reread, _reread_said, _text, written_unit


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


def _walls(rocket: Rocket) -> list[Finding]:
    """A nose cone's, body tube's, transition's (the rocket's and its pods') or tube fin's wall thinner than paper
    (``thinner_than_paper``): 0.06 in a mm file, meant in inches, reads a 0.2 g nose for 5 g and flips the verdict."""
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
    if not (thick or share):   # (before the stock sizes are searched: most fins are neither)
        return None
    if any(abs(thickness / s - 1) <= 0.015 for s in FIN_STOCK) and thickness <= FIN_BLOCK * root_chord:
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
    segments = [(s, 1, s.name) for s in rocket.body] + [(s, pod.count, pod_part_name(pod, s)) for pod in rocket.pods
                                                         for s in pod.body]
    return [(s, n, name) for s, n, name in segments if s.structure.mass is None and _read_solid(s)]


def _read_solid(s: BodySegment) -> bool:
    """Whether a design's nose cone or transition of a shell material is read solid for want of a wall ``thickness``
    (not said solid), though no such part is built so."""
    st = s.structure
    return (s.kind in ("nose", "transition") and st.thickness is None and not st.solid
            and materials.shell(st.material, st.density) and SHELL_WALL < max(s.r_fore, s.r_aft))


def _hollowed(rocket: Rocket, solid) -> _Hollowed:
    """What ``solid``'s parts read with a SHELL_WALL wall change of ``rocket``'s CG (each state's, from its parts)."""
    return _reread(rocket, [(body_part(s), body_part(_walled(s, SHELL_WALL)), n)
                            for s, n, _ in solid])


def _walled(s: BodySegment, thickness: float) -> BodySegment:
    """``s`` with a wall ``thickness`` (m)."""
    return replace(s, structure=replace(s.structure, thickness=thickness))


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
