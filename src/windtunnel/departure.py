"""A slow departure flown in the wind limit, and a motor still burning at apogee: what a still-air analysis
cannot see by itself.

A rocket that leaves its rail slowly, or climbs slowly on a long burn, has little airspeed for its fins to point
it with: in a crosswind the relative wind comes from far off its axis, and it turns into the wind (weathercocks)
the more the slower it is. A 344 g Alpha on a C6 left a 1 m rail at 4 m/s (thrust-to-weight 1.8) with every
still-air check passing, and turned 90° into a 3 m/s wind; an Alpha on an 8 s D2 left a 1.2 m rail at 16 m/s and
turned 62° in 8.9 m/s. So where the rail-exit speed, the thrust-to-weight to there or the thrust-to-weight over
the whole burn is below its guideline (15 m/s, 5), the rocket is flown in a steady crosswind at the wind limit, as
``analyze --wind`` flies it (flight/rigid.py), whatever the day's wind (as the envelope: it may rise to the limit),
and its turn by burnout judged as ``flight_path`` judges a given wind's: past 30° a warning, past 45° (more
sideways than up), a tumble or a motor still burning at apogee a no-go, with the wind below which it would not. A
departure within all three guidelines turns about 30° at most at the usual 8.9 m/s limit (the bundled examples:
8–30°), and is not flown again.
"""
from __future__ import annotations

import math
from dataclasses import replace

# The flight's turn into the wind from its rail by burnout: past 30° (as far as the NAR code lets a model rocket's
# launcher lean) it has weathercocked more than any launcher may tilt it; past 45° it climbs more sideways than up.
PATH_WARN, PATH_FAIL = 30.0, 45.0   # deg of turn
SLOW_BURN = 5.0                     # thrust-to-weight over the burn below which it climbs slowly all along
BURNING_SAID = {"still burning": "it comes back to the ground with its motor still burning",
                "after apogee": "its motor still burns at its apogee"}   # burning_past_apogee's, in a clause
BISECTIONS = 5                      # the wind it may fly in, to 1/32 of the limit (0.28 m/s of 8.9)
# A motor burns on when its thrust is above this share of its peak: NFPA 1125's burn time (which the NAR and
# thrustcurve.org certify by) ends where the thrust last falls below 5 % of the maximum. The tail below it drives
# nothing: an Alpha on a D2.3 peaked 20 ms before the curve's end, its thrust there 0.12 N (1 % of the 10 N peak,
# 8 % of the weight, 0.001 N·s left of 17), and was no-go "driven down under power".
BURNING_SHARE = 0.05


def tilt_said(bound: float = PATH_FAIL, still: bool = False) -> str:
    """Why a path leaning past ``bound`` degrees from the vertical fails, whatever its turn: the launcher's lean
    (the safety code's ≤ 30° from the vertical for a model rocket, NAR and NFPA 1122; 20° for high power, NFPA 1127)
    and the wind's turn add up, and past 45° (the flight_path check's own bound) it climbs more sideways than up.
    ``still``: a flight in still air, whose path only droops under gravity off its tilted launcher."""
    turn = "its droop under gravity" if still else "the turn in the wind"
    return (f"past {bound:g}° from the vertical it climbs more sideways than up (the launcher's own lean, at most "
            f"the safety code's 30°, and {turn} add up)")


def turn_text(turn: float) -> str:
    """A turn in whole degrees, or to a tenth where whole degrees would read as the bound it passes: a 30.4° turn
    warned as "30°" beside "≤ 30° turn"."""
    past = any(turn > bound >= round(turn) for bound in (PATH_WARN, PATH_FAIL))
    return f"{turn:.1f}°" if past else f"{turn:.0f}°"


def burning_past_apogee(flight, motor, offset: float = 0.0, who: str = "It") -> tuple | None:
    """A flight whose motor still burns at its apogee (a flight records no burnout then): (value, message), else
    None. It lands under power, or turns over and is driven down, or deploys with its motor burning: no flight to
    judge (a C6 under a 480 g Alpha left the rail at 0.7 m/s, peaked 1.1 m up and landed at 1.7 s of its 1.9 s
    burn, every other check passing). A staged design's last upper stage (``who``, "The sustainer") is judged so
    too, its ``flight`` on its motor's clock, lit ``offset`` s after launch (the times said are since launch)."""
    if flight is None or flight.burnout is not None or flight.landing is None or motor is None or \
            (flight.dynamics is not None and flight.dynamics.tumbled) or flight.apogee.time < 0 or \
            not burning_at(motor, flight.apogee.time):   # (a tumble: margin_in_wind says it; a tail: no thrust)
        return None   # (an upper stage peaked before its motor lit, or landed unlit: its staging_N check says it)
    burn = (f"lit at {offset:.2f} s, burning {motor.burn_time:.2f} s to {offset + motor.burn_time:.2f} s" if offset
            else f"{motor.burn_time:.2f} s burn")
    if flight.landing.time < motor.burn_time:
        return ("still burning",
                f"{who} comes back to the ground at {flight.landing.time + offset:.2f} s with its "
                f"{motor.designation} still burning ({burn}), {flight.apogee.altitude:.1f} m at most: too heavy "
                "for its motor (a lighter rocket or a motor with more thrust).")
    return ("after apogee",
            f"{who} peaks at {flight.apogee.time + offset:.2f} s, {flight.apogee.altitude:.0f} m up, before its "
            f"{motor.designation} burns out ({burn}): it turns over and is driven down under power, or deploys "
            "with its motor burning (a lighter rocket or a motor with more thrust).")


def burning_at(motor, t: float) -> bool:
    """Whether ``motor``'s thrust at ``t`` s, or any after it, is above BURNING_SHARE of its peak: a thrust that
    matters, not the curve's tail."""
    import numpy as np
    time, thrust = np.asarray(motor.time, dtype=float), np.asarray(motor.thrust, dtype=float)
    floor = BURNING_SHARE * float(thrust.max())
    return float(np.interp(t, time, thrust)) > floor or bool((thrust[time > t] > floor).any())


def no_burnout_said(flight, motor) -> str:
    """fly's burnout row of a flight that records none (it ends before its motor's burn does): what happened."""
    if flight.landing is not None and flight.landing.time < motor.burn_time:
        return "none: it hit the ground still burning"
    return f"none: it peaked at {flight.apogee.time:.2f} s, before its {motor.burn_time:.2f} s burn ended"


def slow_departure(checks, burn_ratio: float) -> tuple[float, float] | None:
    """(rail-exit speed m/s, thrust-to-weight to rail exit) when either is below its guideline (its check warns) or
    the thrust-to-weight over the whole burn (``burn_ratio``: a long-burn motor's sustain) is below 5, else None."""
    found = {c.name: c for c in checks if c.name in ("rail_exit_speed", "thrust_to_weight")}
    if len(found) < 2 or any(c.status == "fail" for c in found.values()) or \
            (all(c.status != "warn" for c in found.values()) and burn_ratio >= SLOW_BURN):
        return None
    return found["rail_exit_speed"].number, found["thrust_to_weight"].number


def turn_rolls(rocket, cg: float | None = None) -> tuple:
    """The rolls a flight in a crosswind is flown at to judge its turn into the wind: the analysis's (None: the
    least stable, the static margin's) and, where the normal force changes with roll, the one of the greatest
    restoring moment about the launch ``cg`` (the design's without one), which turns it hardest into the wind
    (flight/body.py ``most_restoring_roll``): an Alpha with a pair of 60 mm fins crossed with a pair of 25 mm ones
    turned 17° at the first, 19° at the second (as four 60 mm fins)."""
    from .flight.body import most_restoring_roll, roll_changes_lift
    if not roll_changes_lift(rocket):
        return (None,)
    from .mass import at_time
    most = most_restoring_roll(rocket, at_time(rocket).cg if cg is None else cg)
    return (None,) if most is None else (None, most)


def roll_said(rocket, roll: float | None, rolls: tuple) -> str:
    """"at the roll turning it most into the wind, N°" of a turn judged at the worse of several ``rolls`` (``roll``
    the one that turned it more; None the analysis's, Barrowman's least stable at Mach 0.3 as the flight's tables
    take it), else ""."""
    if len(rolls) < 2:
        return ""
    if roll is None:
        from .aero.barrowman import barrowman
        roll = barrowman(rocket).roll
    return f"at the roll turning it most into the wind, {math.degrees(roll):.0f}°"


def turning_most(rocket, flight, fly_at, cg: float | None = None) -> tuple:
    """(the flight, ``roll_said``'s words) whose turn into the wind is shown and judged (``fly``'s weathercocking,
    ``flight_path``): of ``rocket``'s rigid ``flight`` in a wind, at the analysis's roll, and ``fly_at(roll)``, the
    same flight at the other of ``turn_rolls(rocket, cg)``, the one turned further (``turned_most``)."""
    rolls = turn_rolls(rocket, cg)
    if len(rolls) < 2:
        return flight, ""
    flown, roll = turned_most(flight, fly_at, rolls)
    return flown, roll_said(rocket, roll, rolls)


def turned_most(flight, fly_at, rolls: tuple) -> tuple:
    """(the flight, its roll) of ``flight`` (flown at the analysis's roll, None) and ``fly_at(roll)`` at the other
    ``rolls`` that turned furthest into the wind by burnout; one whose turn is not judged (a tumble, no burnout,
    no landing: ``checks.path_at_burnout``) is not taken over ``flight``."""
    best, best_roll = flight, None
    for roll in rolls[1:]:
        other = fly_at(roll)
        if _judged(best) and _judged(other) and abs(other.dynamics.weathercock) > abs(best.dynamics.weathercock):
            best, best_roll = other, roll
    return best, best_roll


def _judged(flight) -> bool:
    return flight is not None and flight.dynamics is not None and not flight.dynamics.tumbled and \
        flight.landing is not None and flight.burnout is not None


def _on_the_rail(motor, flight) -> str:
    """Why a motor burnt out on the rail gives no turn by burnout to judge: the flight leaves coasting."""
    return (f"its {motor.designation} burns out on the rail, at {flight.burnout.time:.2f} s and "
            f"{flight.burnout.speed:.1f} m/s: it leaves the rail coasting and slowing, with no thrust to drive it into "
            "the wind, so its turn by burnout (0°) judges nothing of its departure; a motor burning past the rail "
            "exit, or a shorter rail, leaves faster.")


def in_wind_limit(rocket, launch, wind_limit: float, speed: float, ratio: float, burn_ratio: float,
                  fly_in, rolls: tuple = (None,)) -> tuple | None:
    """The ``departure`` check's (status, value, number, message) for a slow departure (``speed`` m/s off the rail,
    thrust-to-weight ``ratio`` to there, ``burn_ratio`` over the burn): flown by ``fly_in(launch, roll)``
    (checks.wind_flight) in a crosswind at ``wind_limit`` from the ``launch``'s own direction, in its air, at each
    of ``rolls`` (``turn_rolls``'), the worse judged. None when that flight cannot be flown."""
    def judged_at(w: float, roll):
        flight = fly_in(replace(launch, wind=replace(launch.wind, speed=w, turbulence=0.0)), roll)   # steady
        if flight is None:
            return None, None
        if flight.dynamics.tumbled:
            return math.inf, ("tumbles", "its angle of attack passes 45°: it no longer flies nose first")
        if (burning := burning_past_apogee(flight, rocket.motor.motor)) is not None:
            return math.inf, (burning[0], BURNING_SAID[burning[0]])
        if flight.burnout is None:
            return None, None
        if flight.rail_exit is not None and flight.burnout.time < flight.rail_exit.time:   # no powered turn to judge
            return 0.0, ("on the rail", _on_the_rail(rocket.motor.motor, flight))
        return math.degrees(abs(flight.dynamics.weathercock)), None

    def judged(w: float):   # the worse roll's (turn, why, roll); the analysis's when another's cannot be judged
        first = (*judged_at(w, rolls[0]), rolls[0])
        if first[0] is None:
            return first
        others = [(*judged_at(w, roll), roll) for roll in rolls[1:]]
        return max([first, *(found for found in others if found[0] is not None)], key=lambda found: found[0])

    turn, why, roll = judged(wind_limit)
    if turn is None:
        return None
    off = (f"Leaving the rail at {speed:.1f} m/s (thrust-to-weight {ratio:.1f} to there, {burn_ratio:.1f} over the "
           f"{rocket.motor.motor.burn_time:.1f} s burn), in a crosswind at the "
           f"{wind_limit:.1f} m/s wind limit (as analyze --wind \"{wind_limit:.1f} m/s\" flies it)")
    if at_roll := roll_said(rocket, roll, rolls):
        off += f", {at_roll},"
    if why is not None and why[0] == "on the rail":   # (its 0° "by burnout" judged nothing: said, not passed)
        return "warn", why[0], None, f"{off}, {why[1]}"
    if turn <= PATH_WARN:
        return "pass", turn_text(turn), turn, f"{off} it turns {turn_text(turn)} into the wind by burnout."
    worst = PATH_FAIL if turn > PATH_FAIL else PATH_WARN
    lo, hi = 0.0, wind_limit   # the wind below which it turns at most ``worst``: the turn grows with the wind
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        t = judged(mid)[0]
        lo, hi = (mid, hi) if t is not None and t <= worst else (lo, mid)
    value, said = why or (turn_text(turn), f"it turns {turn_text(turn)} into the wind by burnout")
    if turn > PATH_FAIL:
        return ("fail", value, turn,
                f"{off} {said}" + ("" if why else f": past {PATH_FAIL:g}° it climbs more sideways than up") +
                (f". Fly it only in winds below {lo:.1f} m/s (--wind-limit), or" if lo >= 0.05 else
                 f", even in {wind_limit / 2 ** BISECTIONS:.1f} m/s of wind: do not fly it as it is;") +
                " give it a longer rail or a motor with more thrust.")
    return ("warn", value, turn, f"{off} {said}: more than {PATH_WARN:g}°, it weathercocks strongly "
            f"(below {lo:.1f} m/s of wind, less than {PATH_WARN:g}°).")
