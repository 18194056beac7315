"""How it leaves the rail and climbs: the motor check (a rocket that cannot be flown says so), rail-exit speed and
thrust-to-weight, a slow departure flown at the wind limit (departure.py), and the flight path by burnout."""
from __future__ import annotations

import math
from bisect import bisect_left
from itertools import accumulate

from .. import kept, units
from ..sided import sided, nearest
from ..departure import (PATH_FAIL, PATH_WARN, in_wind_limit, slow_departure, tilt_said, turn_rolls, turn_text,
                         turning_most)
from ..envelope import WIND_LIMIT
from ..flight.atmosphere import G0
from ..flight.rail import RAIL_SPEED_GUIDELINE, air_of
from ..flight.vehicle import rail_short, rail_unguided
from ..model import part_alone
from ..plausibility.mass_units import mass_unit_slip, outweighing_slip
from ..sentences import capitalised
from .check import Check, _sentence
from .wind import in_wind, wind_flight


THRUST_TO_WEIGHT_WARN = 5.0     # NAR / Tripoli practice: at least 5:1 for a straight climb off the rail


def _departure(a, checks, launch_of, wind_limit: float, launch_cg) -> list[Check]:
    """A slow departure (departure.py) flown in a crosswind at the wind limit: its turn by burnout. ``launch_of()``:
    the launch it leaves by, made only for a slow departure (most rockets' is not)."""
    motor = a.rocket.motor
    burn_ratio = motor.motor.average_thrust / (a.launch.mass * G0) if motor is not None else math.inf
    slow = slow_departure(checks, burn_ratio)
    judged = slow and in_wind_limit(a.rocket, launch_of(), wind_limit, *slow, burn_ratio,
                                    lambda day, roll: wind_flight(a.rocket, day, launch_cg, roll),
                                    turn_rolls(a.rocket, launch_cg))
    if not judged:
        return []
    status, value, number, message = judged
    if status != "pass" and motor is not None:   # bare masses read in kg for want of a units mass: that unit first
        lighter = _lighter(a, motor.motor, launch_of().rail_length)
        hint = outweighing_slip(a.rocket, lambda shed: lighter(shed)[0] >= RAIL_SPEED_GUIDELINE and
                                 lighter(shed)[1] >= THRUST_TO_WEIGHT_WARN)
        message = _unit_first(message, hint)
    return [Check("departure", status, value, f"≤ {PATH_WARN:g}° turn", number, PATH_WARN, "deg", message,
                  "at_most")]


def departure_from(rocket, launch, wind_limit: float = WIND_LIMIT) -> Check | None:
    """Analyze's ``departure`` check of ``rocket`` leaving the ``launch``'s rail in its air (``fly``'s words of it,
    whatever wind it flies in): None where analyze gives none (a fast departure, a model not assessed)."""
    from ..analysis import analyze
    from ..flight.rail import launch_in, rail_exit
    from ..flight.vehicle import vehicle_of
    if rocket.motor is None or rocket.incomplete or not rocket.flies_whole:
        return None
    vehicle = vehicle_of(rocket, launch.atmosphere)
    rail = rail_exit(rocket, launch_in(launch.rail_length, vehicle), vehicle=vehicle)   # analyze's, on a plumb rail
    if rail is None:
        return None
    a = analyze(rocket)
    found = _departure(a, _motor(a, rail, launch.rail_length), lambda: launch, wind_limit, None)
    return found[0] if found else None

def path_turning_most(rocket, flight, day, cg: float | None = None) -> list[Check]:
    """``path_at_burnout`` of ``rocket``'s ``flight`` on the ``day`` (``wind_flight``'s), or of the same flight at the
    roll turning it further into the wind (departure.turning_most: a rocket whose normal force changes with roll)."""
    if day is None:
        return path_at_burnout(flight)
    turned, at_roll = turning_most(rocket, flight, lambda roll: wind_flight(rocket, day, cg, roll), cg)
    return path_at_burnout(turned, at_roll=at_roll)


def path_at_burnout(flight, offset: float = 0.0, stage: str = "", at_roll: str = "") -> list[Check]:
    """How far the flight in the wind has turned into it from its rail by burnout (``flight_path``: the weathercocking,
    flight/rigid.py's); in still air off a tilted rail, how far it has drooped under gravity. An overstable rocket in
    8 m/s turned 36° off a vertical rail (61° from the vertical off a 25° one: apogee 71 m, ejecting 43 m up at 31 m/s)
    with every other check passing. Past 30° (as far as the safety code lets a model rocket's launcher lean) it warns;
    past 45° its climb has become more sideways than up, and it fails. So does a path tilted past 45° from the vertical
    there, the rail's lean and the turn added (a legal 30° rail and a 17° turn in 20 mph: 47°, apogee 219 m of 379 m,
    was GO); the rail's own lean alone is the rail_angle check's. No check of a flight that tumbles (margin_in_wind
    says) or burns out on the ground. A staged flight's is its last upper ``stage``'s flight, whose turn is from the
    launch rail (``offset``: its clock's start, s after launch). ``at_roll``: the roll it was flown at, where its normal
    force changes with roll (``turning_most``)."""
    dyn = flight.dynamics
    if dyn.tumbled or flight.landing is None:
        return []
    if flight.burnout is None:   # burning to its apogee (the burnout check): no climb to judge, so said why not
        whose = f"the {stage} motor" if stage else "its motor"
        return [Check("flight_path", "info", "not judged", f"≤ {PATH_WARN:g}° turn", None, PATH_WARN, "deg",
                      f"Its {'turn into the wind' if in_wind(flight) else 'path'} is not judged: {whose} still "
                      f"burns at its apogee "
                      f"({flight.apogee.time + offset:.2f} s), with no burnout to judge it at (the burnout check).",
                      "at_most")]
    turn, tilt = math.degrees(abs(dyn.weathercock)), math.degrees(dyn.burnout_tilt)
    when = f"the {stage} motor's burnout" if stage else "burnout"
    # in still air (no wind to turn into) the path off a tilted rail only droops under gravity: the gravity turn
    still = not in_wind(flight)
    how = "drooped {} under gravity" if still else \
        f"turned {{}} {'into' if dyn.weathercock >= 0 else 'away from'} the wind"
    said = (f"By {when} ({flight.burnout.time + offset:.2f} s) the flight{', ' + at_roll + ',' if at_roll else ''} has "
            f"{how.format(turn_text(turn))} from its rail ({turn_text(tilt)} from the vertical)")
    limit = f"≤ {PATH_WARN:g}° turn"
    if tilt > PATH_FAIL and turn <= PATH_FAIL:   # a legal lean plus a modest turn: 30° + 17° flew 219 m, GO
        return [Check("flight_path", "fail", f"{turn_text(tilt)} tilt", f"≤ {PATH_FAIL:g}° tilt", tilt, PATH_FAIL,
                      "deg", f"{said}: {tilt_said(still=still)}; {'' if still else 'less wind, '}a launcher nearer "
                      "the vertical, a longer rail or faster off it.", "at_most")]
    if turn > PATH_FAIL:
        return [Check("flight_path", "fail", turn_text(turn), limit, turn, PATH_WARN, "deg",
                      f"{said}: past {PATH_FAIL:g}° it {'droops' if still else 'weathercocks'} more sideways than up "
                      f"({'a launcher nearer the vertical' if still else 'less wind'}, a longer rail or faster off it"
                      f"{'' if still else ', or a margin less overstable'}).", "at_most")]
    if turn > PATH_WARN:
        return [Check("flight_path", "warn", turn_text(turn), limit, turn, PATH_WARN, "deg",
                      f"{said}: more than {PATH_WARN:g}°, it "
                      f"{'droops far under gravity' if still else 'weathercocks strongly'}.", "at_most")]
    return [Check("flight_path", "pass", turn_text(turn), limit, turn, PATH_WARN, "deg", f"{said}.", "at_most")]


NOT_CHECKED = "the rail exit, thrust-to-weight and recovery cannot be checked"   # what no flight leaves


def _not_flown(value_text: str, limit_text: str, message: str) -> list[Check]:
    """The motor check of a rocket not flown (no motor, one not found, a part or a mass missing): a warning."""
    return [Check("motor", "warn", value_text, limit_text, None, None, "", message)]


def _motor(a, rail, rail_length: float) -> list[Check]:
    """Rail-exit speed and thrust-to-weight (nothing without a motor but a note)."""
    rocket = a.rocket
    if rocket.motor is None and rocket.motors_missing:   # named in the design: the reason says what to give
        return _not_flown("not flown", "a motor", _sentence(f"{rocket.no_motor_words}: {NOT_CHECKED} (give its thrust "
                                                            "curve with --motor FILE.eng, or a motor windtunnel motors "
                                                            "lists)"))
    # a mass is missing (another motor's, the airframe's), or a mesh's is not known (its units a guess, shells
    # doubled): not flown; a mesh of a part alone is said to be one first (the coverage's reason leads with it)
    if rocket.motor is not None and rocket.mass_only and not part_alone(rocket):
        why = f"{rocket.no_motor_words}, so its mass is missing" if rocket.motors_missing else \
            "the mesh's mass is not known: see the coverage" if rocket.mesh is not None else \
            "the airframe's mass is missing"
        return _not_flown("not flown", "a rocket's mass",
                          f"The {rocket.motor.motor.designation} is not flown ({why}): {NOT_CHECKED}.")
    if rocket.motor is not None and not rocket.cp_assessed:   # a part is missing: its flight is another rocket's
        return _not_flown("not flown", "every part modelled",
                          f"The {rocket.motor.motor.designation} is not flown: the model is not of the whole rocket "
                          "(see the coverage), and a flight of the parts modelled is another rocket's, so "
                          f"{NOT_CHECKED}.")
    if rocket.motor is not None and rocket.mass_assumed:   # a bare mesh's solid-PLA weight: no rocket's flight
        from ..refusals import MASS_ASSUMED, MASS_REMEDY
        return _not_flown("not flown", "a rocket's mass",
                          f"The {rocket.motor.motor.designation} is not flown: its mass is only assumed "
                          f"({MASS_ASSUMED}), so {NOT_CHECKED}; {MASS_REMEDY}.")
    if rocket.motor is None and rocket.unlit:   # OpenRocket flies nothing: no go, not a flight of another rocket
        return [Check("motor", "fail", "none lit", "one lit at launch", None, None, "", _sentence(rocket.unlit))]
    if rocket.motor is None:
        return _not_flown("none", "a motor", f"No motor in the design: {NOT_CHECKED} (add one: "
                                             f"{rocket.motor_advice}).")
    motor = rocket.motor.motor
    weight = a.launch.mass * G0
    t_end = rail.time if rail is not None else motor.burn_time
    ratio = _average_thrust(motor, t_end) / weight if weight > 0 else math.inf
    out, lighter = [], _lighter(a, motor, rail_length)

    def speed() -> str:   # the rail-exit speed as shown, on its side of the guideline
        return sided(rail.speed, RAIL_SPEED_GUIDELINE, 1, "at_least")
    if rail is None:
        # bare masses read in kg for want of a units mass (the Big Bertha's ounces, 820 g on a C6): that unit first
        hint = mass_unit_slip(rocket, lambda shed: _average_thrust(motor, t_end) > (a.launch.mass - shed) * G0)
        said = (f"{hint.read}: the {motor.designation} never lifts its {units.mass_words(a.launch.mass)} off a "
                f"{rail_length:g} m rail; {hint}" if hint else
                f"The {motor.designation} never lifts it off a {rail_length:g} m rail.")
        out.append(Check("rail_exit_speed", "fail", "0 m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s", 0.0,
                         RAIL_SPEED_GUIDELINE, "m/s", _sentence(said)))
    elif short := rail_short(rocket, rail_length):
        # No guidance at all, whatever the speed after a centimetre: the NAR Model Rocket Safety Code (6, Launcher)
        # asks for "rigid guidance until the rocket has attained a speed that ensures a stable flight".
        out.append(Check("rail_exit_speed", "fail", f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
                         rail.speed, RAIL_SPEED_GUIDELINE, "m/s",
                         f"It leaves the {rail_length:.3g} m rail at {speed()} m/s unguided: {short}."))
    elif rail.speed < RAIL_SPEED_GUIDELINE:
        hint = outweighing_slip(rocket, lambda shed: lighter(shed)[0] >= RAIL_SPEED_GUIDELINE)
        out.append(Check("rail_exit_speed", "warn", f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
                         rail.speed, RAIL_SPEED_GUIDELINE, "m/s",
                         _unit_first(f"It leaves the {rail_length:.3g} m rail at {speed()} m/s, below the "
                                     f"{RAIL_SPEED_GUIDELINE:g} m/s guideline: use a longer rail or a motor with more "
                                     f"thrust{_unguided(rocket, rail_length)}.", hint)))
    else:
        out.append(Check.said("rail_exit_speed", "pass", rail.speed, RAIL_SPEED_GUIDELINE, "m/s", lambda: (
            f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
            f"It leaves the {rail_length:.3g} m rail at {speed()} m/s{_unguided(rocket, rail_length)}.")))
    status = "fail" if ratio <= 1 else "warn" if ratio < THRUST_TO_WEIGHT_WARN else "pass"
    hint = outweighing_slip(rocket, lambda shed: lighter(shed)[1] >= THRUST_TO_WEIGHT_WARN) \
        if status != "pass" and rail is not None else None
    out.append(Check.said("thrust_to_weight", status, ratio, THRUST_TO_WEIGHT_WARN, "",
                          lambda: _thrust_to_weight_words(ratio, status, motor, hint)))
    return out


def _thrust_to_weight_words(ratio: float, status: str, motor, hint: str | None) -> tuple[str, str, str]:
    """(value, limit, message) of the thrust_to_weight check of ``motor``'s ``ratio`` (``hint``: ``_unit_first``'s)."""
    words = {"fail": "it cannot climb off the rail", "warn": f"below {THRUST_TO_WEIGHT_WARN:g}: a slow, "
             "wind-prone departure", "pass": f"at least {THRUST_TO_WEIGHT_WARN:g}"}
    # (beside the nearer of its two limits: 1.0004 is no "1.0", which "cannot climb"; 4.9987 no "5.0")
    shown = nearest(ratio, ((1.0, "at_most"), (THRUST_TO_WEIGHT_WARN, "at_least")), 1)
    return shown, f"≥ {THRUST_TO_WEIGHT_WARN:g}", _unit_first(
        f"Thrust-to-weight {shown} (the {motor.designation}'s average thrust until rail exit over the lift-off "
        f"weight): {words[status]}.", hint)


def _unguided(rocket, rail_length: float) -> str:
    """" (no launch lug or rail button in the design: …)" where the rail-exit speed assumes the whole rail guides
    it (``rail_unguided``), else ""."""
    said = rail_unguided(rocket, rail_length)
    return f" ({said})" if said else ""


def _unit_first(message: str, hint: str | None) -> str:
    """``message`` after the mass unit's ``hint`` (``mass_unit_slip``'s; None: ``message`` as it is): where bare masses
    read in kg make it so, the unit is the likelier slip than its remedy's."""
    if hint is None:
        return message
    return f"{capitalised(hint.read)}; {hint} As read, {message[:1].lower()}{message[1:]}"


def _lighter(a, motor, rail_length: float):
    """shed kg → (rail-exit speed m/s, thrust-to-weight to there) of ``a``'s rocket that much lighter (its bare
    masses read in another unit, ``mass_unit_slip``'s), each shed flown once, from the rail in the site's air."""
    found = {}
    def of(shed: float) -> tuple[float, float]:   # (made only when asked: a sweep's every variant has its motor checks)
        if shed not in found:
            from ..flight.rail import Launch, lighter_rail_exit
            exit_ = lighter_rail_exit(a.rocket, Launch(rail_length, atmosphere=air_of(a.extras.get("site"))), shed)
            weight = (a.launch.mass - shed) * G0
            found[shed] = (0.0, 0.0) if exit_ is None or not weight > 0 else \
                (exit_[1], _average_thrust(motor, exit_[0]) / weight)
        return found[shed]
    return of


def _average_thrust(motor, t_end: float) -> float:
    """The mean thrust over [0, t_end] (trapezoids through every curve point)."""
    if t_end <= 0:
        return float(motor.thrust_at(0.0))
    if not math.isfinite(t_end):
        t = sorted({0.0, t_end, *(k for k in motor.time if k < t_end)})   # np.unique of them, without its cost
        f = motor.thrust_at(t).tolist()
        # a few trapezoids: summed on plain floats (numpy's sum of them agrees to rounding), without its overhead
        return sum(0.5 * (f[i + 1] + f[i]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)) / t_end
    # the trapezoids through the curve's points before t_end, summed in order as above (kept with the motor: each
    # variant of a sweep asks it to its own rail exit), and the last one to t_end
    t, f, sums = _curve_sums(motor)
    j = bisect_left(t, t_end)   # (0.0 among them: one at least)
    return (sums[j - 1] + 0.5 * (float(motor.thrust_at(t_end)) + f[j - 1]) * (t_end - t[j - 1])) / t_end


@kept.by_value(16)
def _curve_sums(motor) -> tuple[list, list, list]:
    """(the thrust curve's times and 0.0, in order, each once; the thrust at each; the sums of the trapezoids
    between them from the first, as ``sum`` adds them from 0: the k-th, of the first k) of ``_average_thrust``."""
    t = sorted({0.0, *motor.time})
    f = motor.thrust_at(t).tolist()
    return t, f, list(accumulate((0.5 * (f[i + 1] + f[i]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)),
                                 initial=0))
