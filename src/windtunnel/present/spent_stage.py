"""What a flyer needs to know of a spent stage (a booster after separation): how it comes down, and only the
warnings that matter for its safety. It gives no stability verdict: a spent booster is meant to tumble, or
to fall under its own recovery device; its ejection delay, its margins at max Mach and its timing against
apogee are the stack's business, not its own.
"""
from __future__ import annotations


def climb(flight, offset: float) -> str:
    """Where it peaks: flown nose first, so for one that tumbles at once this is as high as it can go."""
    from ..flight.staging import stable_alone
    bound = "" if stable_alone(flight) else " at most"
    return f"coasts up to {flight.apogee.altitude:.0f} m{bound} ({flight.apogee.time + offset:.2f} s)"


def descent(flight, offset: float) -> str:
    """How it comes down, in one clause: "under its recovery from 5.59 s, landing 25.86 s at 8.2 m/s, 111 m
    towards 90°", or with no device, tumbling or falling nose first on its own drag."""
    from ..flight.staging import stable_alone
    land = flight.landing
    where = f"{land.distance:.0f} m from the pad" + (f" towards {land.bearing:.0f}°" if land.distance >= 1 else "")
    if flight.terminal_speed is not None and flight.ejection is None:      # a device that never opened
        return f"landing {land.time + offset:.2f} s at {land.speed:.1f} m/s with its recovery still packed, {where}"
    if flight.terminal_speed is not None:   # a device of its own opened
        main = (f", its main at {flight.main_deployment.time + offset:.2f} s ({flight.main_deployment.altitude:.0f} m)"
                if flight.main_deployment is not None else "")
        return (f"under its recovery from {flight.ejection.time + offset:.2f} s{main}, landing "
                f"{land.time + offset:.2f} s at {flight.descent_rate:.1f} m/s, {where}")
    if stable_alone(flight):
        return (f"no recovery device: stable on its own, it falls nose first, landing {land.time + offset:.2f} s "
                f"at {land.speed:.1f} m/s, {where}")
    # Flown on its nose-first drag: tumbling, it has more drag and lands slower, so this is an upper bound.
    return (f"no recovery device: unstable on its own, it tumbles down, landing {land.time + offset:.2f} s at up "
            f"to {land.speed:.1f} m/s (the nose-first fall), {where}")


def safety_notes(flight) -> list[str]:
    """The warnings about a spent stage that matter on the field (each without its name)."""
    from ..flight.results import DEPLOYMENT_SPEED_WARNING
    from ..flight.staging import stable_alone
    notes = []
    if flight.terminal_speed is None and stable_alone(flight):
        notes.append(f"stable on its own with no recovery device: it can come down nose first at "
                     f"{flight.landing.speed:.0f} m/s; give it a streamer or a parachute, or let it tumble")
    if flight.terminal_speed is not None:
        if flight.ejection is None:
            notes.append(f"its recovery never deploys: it hits the ground at {flight.landing.speed:.0f} m/s")
        elif flight.deployment_speed is not None and flight.deployment_speed > DEPLOYMENT_SPEED_WARNING:
            notes.append(f"its recovery deploys at {flight.deployment_speed:.0f} m/s: risk of a torn canopy or "
                         "zippered tube")
        if flight.main_deployment is not None and flight.main_deployment.speed > DEPLOYMENT_SPEED_WARNING:
            notes.append(f"its main opens at {flight.main_deployment.speed:.0f} m/s: risk of a torn canopy or "
                         "zippered tube")
    return notes


def motor_delay(rocket, staged) -> str:
    """", delay 7 s" for a motor line; nothing for a staged stack's, whose bottom motor lights the stage above
    (its delay is the staging event's, not a recovery's: the recovery is the upper stage's)."""
    if staged is not None or rocket.motor is None or rocket.motor.delay is None:
        return ""
    return f", delay {rocket.motor.delay:g} s"


def lines(staged) -> list[str]:
    """A sentence per spent stage: how it climbs and comes down, then its safety notes."""
    out = []
    for p, (_, d, off) in zip(staged.phases, staged.dropped):
        notes = "".join(f"; {n}" for n in safety_notes(d))
        out.append(f"the spent {p.stage} {climb(d, off)}; {descent(d, off)}{notes}")
    return out
