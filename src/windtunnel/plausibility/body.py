"""The body's parts: a nose cone longer or blunter than any built, neighbouring parts stepping in diameter, a
transition written with its ends swapped, a launch guide reaching off the body, and where the pods stand."""
from __future__ import annotations

import math
from dataclasses import replace

from .. import units
from ..limits import fitting_unit, reading_near
from ..model import BodySegment, Rocket, body_radius_at
from .finding import Finding, _launch_margin, _text, written_unit


DIAMETER_STEP = 0.01   # relative step between neighbouring body parts that counts as a mismatch
NOSE_FINENESS = 12.0   # a nose longer than this many base diameters (built noses: 1–8; a blunt one 0.5)
# ... and one shorter than this many, half a hemisphere's 0.5 (the bluntest nose cones built, a scale model's round
# cap), is a length written in calibers or another unit (3 for a 3-caliber cone on a 24 mm body: a 3 mm cone)
NOSE_STUBBY = 0.25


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


# A lug's bore takes a launch rod: 1/8–1/2 in rods (3.2–12.7 mm), and 1/16 in micro rods; a bore under 1.5 mm takes
# none. The readings a slip of its unit may be (a lug written 0.2 in a mm file for a 0.2 in bore).
LUG_BORE = (1.5e-3, 14e-3)


def _lug_sizes(rocket: Rocket) -> list[Finding]:
    """A launch lug wider than the body it stands on (its drag and mass a part's none builds: a fail, as a nose
    too long is) or with a bore no launch rod passes (a warning), each with the reading in another unit that fits
    where the rocket's numbers are a file of the user's (5.9 in an inch file, meant mm: a 150 mm lug on a 25 mm tube,
    read GO in silence)."""
    out, u, typed = [], rocket.length_unit, written_unit(rocket) is not None
    for g in [g for g in rocket.lugs if g.kind == "lug"]:
        wide = 2.0 * body_radius_at(rocket.body, min(max(g.x + g.length / 2, 0.0), rocket.length))
        if wide > 0 and g.outer_diameter > wide:
            fits = fitting_unit(units.to(g.outer_diameter, u), 0.0, 0.5 * wide, exclude=u,
                                readings=("mm", "in")) if typed else None
            hint = f"; did you mean {units.to(g.outer_diameter, u):.4g} {fits}?" if fits else ""
            out.append(Finding("body", "fail", _text(rocket, g.outer_diameter), f"≤ {_text(rocket, wide)}",
                               f"'{g.name}' is {_text(rocket, g.outer_diameter)} across, wider than the "
                               f"{_text(rocket, wide)} body it stands on: no launch lug is built so; check its "
                               f"diameter{hint}", units.to(g.outer_diameter, u), units.to(wide, u), u, "at_most"))
        elif 0 < g.inner_diameter < LUG_BORE[0]:
            fits = fitting_unit(units.to(g.inner_diameter, u), *LUG_BORE, exclude=u,
                                readings=("mm", "in")) if typed else None
            hint = f"; did you mean {units.to(g.inner_diameter, u):.4g} {fits}?" if fits else ""
            out.append(Finding("body", "warn", _text(rocket, g.inner_diameter), f"≥ {LUG_BORE[0] * 1000:g} mm",
                               f"'{g.name}' has a {_text(rocket, g.inner_diameter)} bore, which no launch rod passes "
                               f"(the thinnest, 1/16 in, is 1.6 mm): check its inner_diameter{hint}"))
    return out


def _pods(rocket: Rocket) -> list[Finding]:
    """The warnings of where the pods stand (pod_place.py: a ring tail, a pod sunk into the body), for every input;
    the places that leave no margin to judge are the rocket's ``incomplete`` reasons, given by its reader."""
    if not rocket.pods:
        return []
    from ..pod_place import places
    return [Finding("body", "warn", p.pod, "beside the body", p.sentence)
            for p in places(rocket.body, rocket.pods, rocket.length_unit) if not p.incomplete]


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
    from ..aero.barrowman import barrowman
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
