"""When the recovery device deploys: the motor's delay, apogee (electronic deployment) or never."""
from __future__ import annotations

import dataclasses

from ..inputs.delays import delays_text, unlisted, untimed
from ..model import Rocket
from ..sided import pair
from .recovery import recovery_cds


def numeric_delays(motor) -> list[float]:
    """The delays (s) a motor is offered with; "P" (plugged) and other words are not delays."""
    delays = motor.delays
    try:   # (a sweep's flights and checks ask them of the same motor's delays seven times a variant)
        return list(_NUMERIC[delays])
    except KeyError:
        if len(_NUMERIC) >= 64:
            _NUMERIC.clear()
        found = _NUMERIC[delays] = _numeric(delays)
        return list(found)
    except TypeError:   # (delays that cannot be hashed: a motor built by hand with a list)
        return list(_numeric(delays))


_NUMERIC: dict = {}   # the delays' numbers by the delays (a tuple of the motor's words)


def _numeric(delays) -> tuple[float, ...]:
    out = []
    for d in delays:
        try:
            out.append(float(d))
        except ValueError:
            pass
    return tuple(out)


def flyable_delay(rocket: Rocket, ideal: float) -> float | None:
    """The offered delay closest to the ``ideal`` one that a flyer would fly, for the tool to pick when none was
    given (the flight's, ``best_delay``'s): never a booster's 0 s for a single stage with a recovery device, its
    charge firing at burnout, still climbing fast (ejection_delay fails it, a delay the user never chose), unless the
    motor offers no other. A stack's booster lights the stage above, and a rocket with nothing to deploy takes any.
    None: no delay offered. An adjustable delay ("H128W-14A", ``Motor.adjustable``) offers every one up to its
    longest: the ideal in whole seconds (its maker's tool drills the grain to a marked setting; the steps of each
    maker's tool are not known here), at least 1 s."""
    motor = rocket.motor.motor
    if motor.adjustable is not None:
        return float(min(motor.adjustable, max(1, round(ideal))))
    if unlisted(motor):   # (its "0" is no delay it is made with)
        return None
    offered = numeric_delays(motor)
    if not rocket.upper_motors and (rocket.recovery is not None or rocket.drogue is not None):
        offered = [d for d in offered if d > 0] or offered
    return min(offered, key=lambda d: abs(d - ideal)) if offered else None


def ideal_said(ideal: float, digits: int = 1) -> str:
    """"ideal delay 5.5 s", the motor delay that opens the device at apogee; where even a 0 s delay opens it after
    apogee (a device's deployment delay longer than the coast from burnout: 8 s after a 5.7 s coast gave "ideal
    delay -2.3 s"), no delay is: said so, with how late the shortest opens."""
    if ideal >= 0:
        return f"ideal delay {ideal:.{digits}f} s"
    return f"no delay is ideal: even a 0 s one opens it {-ideal:.{digits}f} s after apogee"


def best_said(motor, best: float) -> str:
    """"10 s", or of an adjustable delay drilled down to it "11 s, drilled from 14 s"."""
    drilled = motor.adjustable is not None and best < motor.adjustable
    return f"{best:g} s" + (f", drilled from {motor.adjustable:g} s" if drilled else "")


def booster_passed_over(rocket: Rocket, chosen: float | None, ideal: float) -> str:
    """" other than its 0 s, …" where ``flyable_delay`` passed over a 0 s nearer the ``ideal`` than the ``chosen``
    one (said where the pick is: a delay the tool chose); "" otherwise."""
    near = chosen is not None and chosen > 0 and 0.0 in numeric_delays(rocket.motor.motor) and abs(ideal) < abs(
        chosen - ideal)
    return " other than its 0 s, a booster's (nearer, but fired at burnout)" if near else ""


def untimed_charge(rocket: Rocket) -> bool:
    """Whether the recovery waits for a motor charge whose seconds no one gave: AeroTech's S-M-L delays (short,
    medium, long: they differ from motor to motor) in its file, or none listed (``delays.unlisted``), and no delay
    given. It is not plugged; when it fires is unknown, so the deployment it times is not judged (never a guessed
    delay)."""
    return rocket.motor is not None and rocket.motor.delay is None and first_event(rocket) == "ejection" and \
        _unknown_seconds(rocket.motor.motor)


def _unknown_seconds(motor) -> bool:
    return untimed(motor.delays) or unlisted(motor)


def plugged_charge(rocket: Rocket) -> bool:
    """Whether ``rocket``'s motor fires no charge: no delay given and none it is made with (sold or flown plugged,
    "K550W-P"), nor one whose seconds are merely unknown (``untimed_charge``). A device left on its charge then
    never opens."""
    motor = rocket.motor
    return motor is not None and motor.delay is None and not numeric_delays(motor.motor) and \
        not _unknown_seconds(motor.motor)


def by_charge(rocket: Rocket) -> Rocket:
    """``rocket`` with the recovery of its ``recovery_choices`` its motor opens: a plugged one fires no charge, so
    the devices at apogee are flown (OpenRocket opens each device at its own event); one with a charge, those at
    the ejection, as before. Chosen again whenever the motor changes (``--motor``, ``--delay P``). A stack's burning
    motor is the booster's, whose charge lights the next stage and frees no recovery: its choice is the charged one
    (the top stage flown alone chooses by its own motor)."""
    if not rocket.recovery_choices:
        return rocket
    recovery, drogue = rocket.recovery_choices[1 if plugged_charge(rocket) and not rocket.upper_motors else 0]
    return dataclasses.replace(rocket, recovery=recovery, drogue=drogue)


def plugged_fix(rocket: Rocket, who: str = "", table: str | None = None) -> str:
    """"the K550W-P is plugged, with no ejection charge to fire the drogue; for an altimeter or a timer set the
    drogue's deploy = "apogee" (its [[recovery]])": why a device on the motor's charge (``who``: "drogue",
    "recovery"; by default the first to open) never opens, and the field that gives it electronics (``table``: the
    design's table holding it; an .ork's is its deployment event)."""
    who = who or ("drogue" if rocket.drogue is not None else "recovery")
    said = f"the {rocket.motor.sold_name} is plugged, with no ejection charge to fire the {who}"
    if rocket.source.lower().endswith(".ork"):
        return f"{said}; for an altimeter or a timer set its deployment event to apogee in the .ork"
    table = table or ("[[recovery]]" if rocket.drogue is not None else "[recovery]")
    return f'{said}; for an altimeter or a timer set the {who}\'s deploy = "apogee" (its {table})'


def unfired_main(rocket: Rocket, ejection, z, speed) -> tuple[float, float] | None:
    """(its altitude, the speed there) of a dual deploy's main that the altimeter still fires on a flight whose
    drogue waited for a charge that never came (``ejection`` None: a plugged motor): the rocket falls through the
    main's altitude unslowed (``z``, ``speed``: the flight's samples, read after apogee); None otherwise."""
    import numpy as np
    rec = rocket.recovery
    if ejection is not None or rec is None or rec.deploy != "altitude" or rocket.drogue is None or \
            first_event(rocket) == "apogee" or z is None:
        return None
    top = int(np.argmax(z))
    z, v = np.asarray(z)[top:], np.asarray(speed)[top:]
    if len(z) < 2 or z[0] <= rec.deploy_altitude:
        return None
    return rec.deploy_altitude, float(np.interp(rec.deploy_altitude, z[::-1], v[::-1]))   # (z falls: reversed)


def untimed_sentence(motor) -> str:
    """What ``untimed_charge`` leaves unjudged, and what to give."""
    which = f"delays are AeroTech's {delays_text(motor.delays)}" if untimed(motor.delays) else \
        ("file lists no delays" if motor.delays_unstated else
         "file lists its delays as 0, RASP's placeholder where none is listed") + " (no bundled file of it lists one)"
    return (f"the {motor.designation}'s {which}: when its charge fires "
            "is unknown, so the deployment speed and the ejection delay are not judged (flown deploying at apogee);"
            " give the delay's seconds (fly --delay, the design's [motor] delay, or the motor file's delays)")


def first_event(rocket: Rocket) -> str:
    """What ends the climb on its own: "apogee" or "ejection" (the motor's charge). A main that waits for its
    altitude leaves it to the drogue's event, or to apogee (the altimeter) when it falls free to the main."""
    rec = rocket.recovery
    if rec is None:
        return "ejection"
    if rec.deploy == "altitude":
        return rocket.drogue.deploy if rocket.drogue is not None else "apogee"
    return rec.deploy


def delay_offered(motor, delay: float) -> bool:
    """Whether ``delay`` is one the motor is made with: offered (within 0.05 s), within an adjustable one's longest
    (``Motor.adjustable``), or any where its file lists none (``delays.unlisted``: nothing to hold it to)."""
    offered = [] if unlisted(motor) else numeric_delays(motor)
    return not offered or any(abs(delay - d) < 0.05 for d in offered) or \
        (motor.adjustable is not None and delay <= motor.adjustable)


def live_delay(rocket: Rocket) -> float | None:
    """The design's motor delay whose charge fires beside electronics deploying at apogee (``first_event``
    "apogee"): electronics do not stop a motor's charge, so whichever comes first deploys the recovery. None: the
    motor's charge is the event anyway, no delay given (plugged, or which is in it is not known), a stack (the
    booster's charge lights the stage above), or a delay not known to be in it: one the motor is not made with, or
    an .ork's (OpenRocket fires no charge at a device deployed at apogee, so its file's delay says nothing of one)."""
    motor = rocket.motor
    if motor is None or motor.delay is None or rocket.upper_motors or first_event(rocket) != "apogee" or \
            rocket.source.lower().endswith(".ork") or not delay_offered(motor.motor, motor.delay):
        return None
    return motor.delay


def main_alone(rocket: Rocket) -> bool:
    """A main that waits for its altitude with no drogue: nothing opens at apogee, so a motor's live charge
    anywhere before that altitude pushes the main out there (electronics do not stop it)."""
    rec = rocket.recovery
    return rec is not None and rec.deploy == "altitude" and rocket.drogue is None


def charged_main(rocket: Rocket) -> Rocket:
    """``rocket`` as a flight deployed at its motor's live charge flies it (``Flight.charge_first``): a main alone
    at its altitude (``main_alone``) is pushed out by the charge, at once, as a single deployment; any other
    rocket as it is."""
    import dataclasses
    if not main_alone(rocket):
        return rocket
    return dataclasses.replace(rocket, recovery=dataclasses.replace(rocket.recovery, deploy="ejection",
                                                                     deploy_altitude=None, deploy_delay=0.0))


def as_flown(rocket: Rocket, flight) -> Rocket:
    """``charged_main`` of ``rocket`` where ``flight`` deployed at the motor's charge, else ``rocket``: the
    recovery a flight's checks and rows judge (a main alone at 100 m flown opening at a C6-5's charge, 307 m up,
    judged 'never opens' beside the design's altitude)."""
    return charged_main(rocket) if flight is not None and flight.charge_first else rocket


def first_delay(rocket: Rocket) -> float:
    """The seconds from the first event (apogee, the motor's charge) to the opening of the device it fires
    (OpenRocket's deployDelay): the drogue's in a dual deploy; 0 for a main that waits for its altitude with no
    drogue (nothing opens at the first event) or no recovery at all."""
    rec = rocket.recovery
    if rec is not None and rec.deploy == "altitude":
        rec = rocket.drogue
    return rec.deploy_delay if rec is not None else 0.0


def charge_event(rocket: Rocket, flight):
    """Where the motor's charge fires when the device it frees opens ``first_delay`` later (an .ork's deploydelay
    after the motor's delay): ``flight.ejection`` is that opening, this the charge ``after`` s before it (an Event
    read off the flown samples); None when the charge opens it at once, or the first event is apogee."""
    return charge_before(flight, first_delay(rocket))


def charge_before(flight, after: float):
    """``charge_event``'s Event of ``flight`` whose first device opens ``after`` s after the motor's charge."""
    if after <= 0 or flight.delay is None or flight.ejection is None:
        return None
    return event_at(flight, flight.ejection.time - after)


def event_at(flight, t: float):
    """The motor's charge at ``t`` s, an Event read off ``flight``'s samples."""
    import numpy as np

    from .results import Event

    def at(values):
        return float(np.interp(t, flight.t, values)) if values is not None else 0.0
    return Event("charge", t, at(flight.x), at(flight.z), at(flight.speed), y=at(flight.y), climb=at(flight.vz))


def ejection_time(mode: str, delay: float | None, burn_time: float, t_apogee: float, after: float) -> float | None:
    """When the first device opens: ``after`` s (``first_delay``) from its event, apogee or the motor's charge at
    burnout + ``delay`` (mode "delay", or "charge": a live charge ahead of the electronics' apogee, ``live_delay``);
    None for no deployment (mode "none")."""
    if mode == "none":
        return None
    return (t_apogee if mode == "apogee" else burn_time + (delay or 0.0)) + after


def main_deployment(rocket: Rocket) -> tuple[float, float, float] | None:
    """(altitude above the site, the C_D·S from there: the main's and the drogue's, the seconds from falling
    through that altitude to its opening) of a main that opens on the way down; None: no dual deploy."""
    rec = rocket.recovery
    if rec is None or rec.deploy != "altitude":
        return None
    return rec.deploy_altitude, recovery_cds(rocket), rec.deploy_delay


def main_set_above(rocket: Rocket, apogee) -> str | None:
    """The sentence for a main whose altitude is at or above the ``apogee`` (the Event where the rocket turns down,
    under a drogue ejected climbing its own: a main set for 150 m on a flight that peaks at 80 m, or 2500 m on one
    to 1900 m): it is below its altitude as the rocket turns down, so it opens there at once, as an altimeter fires
    it (OpenRocket's altitude event waits for a fall through it that never comes), and the rocket drifts under it
    from that height; None when the main waits for its altitude, as set."""
    rec = rocket.recovery
    if rec is None or rec.deploy != "altitude" or apogee is None or rec.deploy_altitude < apogee.altitude:
        return None
    set_at, top = pair(rec.deploy_altitude, apogee.altitude)   # (149.6 m is no "150 m, above the 150 m")
    return (f"the main is set to open at {set_at} m, above the {top} m apogee: it opens there at once as the rocket "
            "turns down, and drifts down under it from that height; set its altitude below the apogee")


def main_first(flight) -> bool:
    """Whether a dual deploy's main opened before its first device (a drogue on a late charge or a long deployment
    delay, below the main's altitude: the altimeter fires the main falling through it regardless): it fell free
    to it, and the drogue opens beside it after."""
    main, first = flight.main_deployment, flight.ejection
    return main is not None and first is not None and main.time < first.time - OPENED_TOGETHER


def opened_together(flight) -> bool:
    """Whether a dual deploy's main opened with its first device (set above the apogee, a drogue opening there)."""
    main, first = flight.main_deployment, flight.ejection
    return main is not None and first is not None and abs(main.time - first.time) <= OPENED_TOGETHER


OPENED_TOGETHER = 1e-6   # s: two openings this close are one event (the flights open both on the same state)


def main_never_opens(rocket: Rocket, ejection, main) -> str | None:
    """The sentence for a dual deploy's main that has not opened by the landing (``main``, its Event, None): its
    deployment delay (OpenRocket's deployDelay) outlasts the fall from its altitude; None when it opened, or
    nothing deployed at all (``ejection`` None: said on its own)."""
    rec = rocket.recovery
    if rec is None or rec.deploy != "altitude" or ejection is None or main is not None:
        return None
    return (f"the main never opens: set for {rec.deploy_altitude:.0f} m and {rec.deploy_delay:g} s after it (its "
            "deployment delay), it lands before that")


def plan_ejection(rocket: Rocket, eject: str | None, delay: float | None,
                  warnings: list[str]) -> tuple[str, float | None]:
    """('delay', s) | ('apogee', None) | ('none', None) | ('best', None): when the recovery is deployed.

    'best' asks the caller to fly to the ballistic apogee first and pick the offered delay closest to it.
    ``eject`` None follows the recovery device's own deployment event (``Recovery.deploy``).
    """
    if eject is None:
        eject = "apogee" if first_event(rocket) == "apogee" else "delay"
    if eject == "apogee":
        return "apogee", None
    if eject == "none":
        return "none", None
    motor = rocket.motor.motor
    if delay is None and rocket.motor.delay is not None:
        delay = rocket.motor.delay
    offered = numeric_delays(motor)
    if delay is None and _unknown_seconds(motor):
        warnings.append(untimed_sentence(motor))
        return "apogee", None
    if delay is None:
        if not offered:
            warnings.append(f"{plugged_fix(rocket)} (fly --eject apogee flies it so)")
            return "none", None
        if offered == [0.0]:
            warnings.append(f"{motor.designation} is a booster (delay 0): it ejects at burnout")
            return "delay", 0.0
        return "best", None
    if delay == 0:
        warnings.append("delay 0: the ejection fires at burnout, far below apogee")
    return "delay", delay
