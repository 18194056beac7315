"""The motor's own file: its thrust curve against its designation (``motor_curve``: its class, average thrust,
propellant's specific impulse, what reading the file changed) and its masses against the bundled catalogue's files
of the motor (``motor_mass``)."""
from __future__ import annotations

from .. import kept
from ..inputs.curve import UNCLOSED, ZERO_TAIL
from ..mass import launch_and_burnout, motor_part
from ..model import Rocket, STORED_SIMULATION, impulse_class_number, named_class, named_thrust
from .finding import Finding, MASS_MARGIN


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
    from ..inputs.motors import G0, file_name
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
    from ..inputs.motor_catalogue import SAME_LENGTH, by_identity, identity
    from ..inputs.motors import G0, file_name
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
    from ..inputs.motor_catalogue import SAME_LENGTH, by_identity, identity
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
