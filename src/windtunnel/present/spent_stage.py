"""What a flyer needs to know of a spent stage (a booster after separation): how it comes down, and only the
warnings that matter for its safety: ``flight/spent.py``'s one classification in words. It gives no stability
verdict: a spent booster is meant to tumble, or to fall under its own recovery device; its ejection delay, its
margins at max Mach and its timing against apogee are the stack's business, not its own.
"""
from __future__ import annotations

from ..units import compass_text


def climb(flight, how, offset: float) -> str:
    """Where it peaks. One with no corrective moment of its own (it tumbles, or would before its device opens) is
    flown nose first, its axis held along its airspeed in any wind (flight/nose_first.py): as high as it can go."""
    at = f"{flight.apogee.time + offset:.2f} s"
    if how.stable:
        return f"coasts up to {flight.apogee.altitude:.0f} m ({at})"
    opened = flight.ejection
    if opened is not None and opened.time < flight.apogee.time:   # its device open on the way up: it trails it
        return (f"coasts up to {flight.apogee.altitude:.0f} m at most ({at}; under its recovery from "
                f"{opened.time + offset:.2f} s, its body's drag counted nose first: it peaks lower)")
    return f"coasts up to {flight.apogee.altitude:.0f} m at most ({at}; flown nose first: tumbling, it peaks lower)"


def descent(flight, how, offset: float, part=None) -> str:
    """How it comes down (``flight.spent``'s classification), in one clause: "under its recovery from 5.59 s,
    landing 25.86 s at 8.2 m/s, 111 m towards 90°", or with no device, tumbling or falling nose first. ``part``:
    the spent stage's Rocket, whose recovery deployed too low to slow it lands it faster (checks.opening_height)."""
    from ..flight import spent
    land = flight.landing
    where = f"{land.distance:.0f} m from the pad" + \
        (f" towards {compass_text(land.bearing)}" if land.distance >= 1 else "")
    judged = _landing_judged(flight, how, part)   # (opening_height's estimate where it opens too low)
    about = "about " if judged is not how else ""
    # (as its note and spent_stage_K say it beside the landing check's limits)
    from ..checks.descent import landing_text
    at = f"landing {land.time + offset:.2f} s at {about}{landing_text(judged.landing_speed)} m/s"
    if how.kind == spent.UNOPENED:
        return f"{at} with its recovery still packed, {where}"
    if how.kind == spent.RECOVERY:
        main = (f", its main at {flight.main_deployment.time + offset:.2f} s ({flight.main_deployment.altitude:.0f} m)"
                if flight.main_deployment is not None else "")
        return f"under its recovery from {flight.ejection.time + offset:.2f} s{main}, {at}, {where}"
    if how.kind == spent.NOSE_FIRST:
        return f"no recovery device: stable on its own, it falls nose first, {at}, {where}"
    return (f"no recovery device: unstable on its own, it tumbles down from its apogee, {at} ({spent.TUMBLE_BASIS}), "
            f"{where}")


def unopened_why(part) -> str:
    """Why a spent stage's device left on its motor's charge never opens where that motor fires none (the
    "H180W-P"), and the field that gives it electronics, as a clause after a colon or a semicolon; "" otherwise
    (its charge fires after it has landed: the H180W-14's)."""
    from ..flight.ejection import first_event, plugged_charge, plugged_fix
    if part is None or part.recovery is None or first_event(part) == "apogee" or not plugged_charge(part):
        return ""
    return plugged_fix(part, table="[[stage.recovery]]" if part.drogue is not None else "[stage.recovery]")


def safety_notes(flight, how, part=None) -> list[str]:
    """The warnings about a spent stage that matter on the field (each without its name); ``part``: its Rocket
    (why its recovery never opens)."""
    from ..flight import spent
    from ..flight.results import DEPLOYMENT_SPEED_WARNING, opening_no_go_mark, through_air
    if how.kind == spent.NOSE_FIRST:
        return [f"stable on its own with no recovery device: it can come down nose first at "
                f"{how.landing_speed:.0f} m/s; give it a streamer or a parachute, or let it tumble"]
    if how.kind == spent.UNOPENED:
        why = unopened_why(part)
        return [f"its recovery never deploys: it hits the ground at {how.landing_speed:.0f} m/s"
                + (f"; {why}" if why else "")]
    from ..checks.descent import DESCENT_WARN, cd_above_any, landing_text
    from ..checks.stages import SPENT_LANDING_WORDS, spent_landing
    notes = []
    judged = _landing_judged(flight, how, part)
    status = spent_landing(judged)   # as analyze's spent_stage_K judges it
    if status in ("warn", "fail"):
        how_down = "tumbles down" if how.kind == spent.TUMBLES else "lands under its own recovery"
        notes.append(f"it {how_down} at {landing_text(judged.landing_speed)} m/s, above the {DESCENT_WARN:g} m/s of "
                     f"the landing check{SPENT_LANDING_WORDS[how.kind][status]}"
                     + (" (analyze: no-go)" if status == "fail" else ""))
    if how.kind == spent.RECOVERY and part is not None and (high := cd_above_any(part.recovery, how.landing_speed)):
        # a cd above any device's of its kind, as analyze's spent_stage_K judges it
        notes.append(high[1][0].lower() + high[1][1:].rstrip(".") + (" (analyze: no-go)" if high[0] == "fail" else ""))
    if how.kind == spent.RECOVERY:
        device = part.recovery if part is not None else None   # (a canopy past 50 m/s: analyze's spent_stage_K no-go)
        if flight.deployment_speed is not None and flight.deployment_speed > DEPLOYMENT_SPEED_WARNING:
            notes.append(f"its recovery deploys at {flight.deployment_speed:.0f} m/s{through_air(flight.wind)}: risk "
                         "of a torn canopy or zippered tube"
                         + opening_no_go_mark(flight.deployment_speed, (part.drogue or device) if part else None))
        if flight.main_deployment is not None and flight.main_deployment.airspeed > DEPLOYMENT_SPEED_WARNING:
            notes.append(f"its main opens at {flight.main_deployment.airspeed:.0f} m/s{through_air(flight.wind)}: "
                         "risk of a torn canopy or zippered tube" + opening_no_go_mark(flight.main_deployment.airspeed,
                                                                                        device))
    return notes


def _landing_judged(flight, how, part):
    """``how`` with the landing speed ``descent`` gives: opening_height's estimate where its device opens too low
    to slow it (the flight's own sink rate is under a canopy it never fills)."""
    from dataclasses import replace

    from ..checks.descent import lowest_opening
    from ..flight import spent
    low = lowest_opening(part, flight) if part is not None and how.kind == spent.RECOVERY else None
    if low is not None and low[0].height < low[0].needed:
        return replace(how, landing_speed=low[0].landing)
    return how


def motor_delay(rocket, staged) -> str:
    """", delay 7 s" for a motor line; nothing for a staged stack's, whose bottom motor lights the stage above
    (its delay is the staging event's, not a recovery's: the recovery is the upper stage's)."""
    if staged is not None or rocket.motor is None:
        return ""
    if rocket.motor.delay is None:
        return ", plugged" if rocket.motor.motor.delays == ("P",) else ""
    drilled = rocket.motor.drilled_from   # an adjustable delay ("H128W-14A") drilled down to it
    return f", delay {rocket.motor.delay:g} s" + (f" (drilled from {drilled:g} s)" if drilled is not None else "")


def lines(staged) -> list[str]:
    """A sentence per spent stage: how it climbs and comes down, then its safety notes."""
    out = []
    parts = staged.spent_parts or (None,) * len(staged.phases)
    for p, (_, f, off), d, part in zip(staged.phases, staged.dropped, staged.descents, parts):
        notes = "".join(f"; {n}" for n in safety_notes(f, d, part))
        out.append(f"the spent {p.stage} {climb(f, d, off)}; {descent(f, d, off, part)}{notes}")
    return out
