"""The ejection's timing: the delay flown against apogee and the delays the motor is made with, a booster motor's
charge as the rocket's own ejection, and a motor's own charge firing before the electronics' deployment."""
from __future__ import annotations

import numpy as np

from ..sided import sided
from ..flight.ejection import (best_said, booster_passed_over, delay_offered, first_delay, first_event, ideal_said,
                               main_alone, numeric_delays)
from ..flight.results import through_air
from ..inputs.delays import PLUGGED, delays_origin, delays_text
from ..sentences import article as _article
from .check import Check
from .descent import _opens, opening_no_go


EJECTION_SLACK = 1.0            # s: ejection this far from apogee is worth changing the delay


def _ideal(rocket, flight) -> str:
    """The delay that ejects at apogee, and the nearest the motor is offered with, as the ejection_delay check says."""
    if flight.burnout is None:   # its apogee before its burnout: no delay after it is ideal (the burnout check)
        return "no delay is ideal: its motor still burns at apogee"
    return ideal_said(flight.ideal_delay) + (
        f", best offered {best_said(rocket.motor.motor, flight.best_delay)}" if flight.best_delay is not None else "")


def _ejection_words(rocket, flight, made) -> tuple[str, str, str]:
    """(value, limit, message) of the ejection_delay check of a timed ejection (``made``: ``delay_not_made``'s)."""
    err = flight.ejection_error
    when = "before" if err < 0 else "after"
    after = first_delay(rocket)   # an .ork's deploydelay: the device opens that long after the charge
    flown = f"The {flight.delay:g} s delay" if flight.delay is not None else "The ejection at apogee"
    if flight.delay is not None and rocket.motor.delay is None:   # none given: flown as fly flies it
        flown += (f" (none given: the {rocket.motor.motor.designation}'s closest to apogee"
                  f"{booster_passed_over(rocket, flight.delay, flight.ideal_delay)}, flown)")
    if after > 0:   # the charge fires `after` earlier than the opening judged: say what is timed
        flown += f" plus the device's {after:g} s deployment delay opens it"
    else:
        flown += " fires"
    shown, ideal = round(err, 1) + 0.0, _ideal(rocket, flight)   # "+0.0 s", never "-0.0 s" a few hundredths early
    return f"{_off(err)} s", f"±{EJECTION_SLACK:g} s", (
        (f"{flown} within 0.05 s of apogee ({ideal})." if shown == 0.0 else   # "+0.0 s"
         f"{flown} {_off(err)[1:]} s {when} apogee ({ideal}).")            # "0.0 s before"
        + (f" {made[1]}" if made else "") + delays_origin(rocket.motor.motor))


def delay_not_made(motor, delay: float | None) -> tuple[bool, str] | None:
    """(whether it cannot be made at all, the sentence) for a delay flown that the motor is not offered with (a
    design's `delay = 5.4` on a C6, offered with 0, 3, 5 and 7 s, was flown and passed); None for an offered one.
    A reload's delay grain can be drilled shorter (AeroTech's delay drilling tool), never longer: an adjustable one
    ("H128W-14A", ``Motor.adjustable``) is made with every delay up to its longest."""
    if delay is None or delay_offered(motor, delay):
        return None
    offered = numeric_delays(motor)
    made = f"The {motor.designation} is made with {delays_text(motor.delays)} delays, not {delay:g} s"
    if delay > max(offered):
        return True, (f"{made}: no motor of it has so long a delay (for a timer or an altimeter, fly it plugged "
                      "with the recovery's deploy = \"apogee\").")
    from ..inputs.motors import catalogued_case
    longer, case = min(d for d in offered if d > delay), catalogued_case(motor)   # (an .rse's Type, or its namesake's)
    if case == "reloadable":
        return False, (f"{made}: a reload, its {longer:g} s delay can be drilled shorter to it (the maker's delay "
                       "drilling tool).")
    if case == "single-use":
        return False, f"{made}: a single-use motor's delay cannot be drilled shorter to it."
    return False, f"{made}: only a reload's delay can be drilled shorter to it; a single-use motor's cannot."


def _off(err: float) -> str:
    """A time off apogee, signed, beside ``EJECTION_SLACK`` ("+1.04", not "+1.0" for one outside "±1 s"; "+0.0",
    never "-0.0", for one a few hundredths early)."""
    off = sided(abs(err), EJECTION_SLACK, 1, "at_most")
    return f"{'-' if err < 0 and float(off) != 0 else '+'}{off}"


def _booster(rocket, flight) -> Check:
    """A booster motor (delay 0) deploying the recovery: its charge fires at burnout, still climbing fast, to
    light the stage above; as the rocket's own ejection it is no-go (NAR safety code: motors only as their
    maker intends; a -0 motor is a booster)."""
    from ..inputs.motors import split_designation
    base = split_designation(rocket.motor.motor.designation)[0]
    err = flight.ejection_error
    best = flight.best_delay
    fires = (f"its charge fires at burnout, {abs(err):.1f} s before apogee, opening the recovery at "
             f"{flight.deployment_speed:.0f} m/s{through_air(flight.wind)}")
    if rocket.motor.motor.adjustable is not None:   # a reload's delay grain drilled away: no booster, a drilling
        return Check("ejection_delay", "fail", f"{err:+.1f} s", f"±{EJECTION_SLACK:g} s", err, EJECTION_SLACK, "s",
                     f"The {rocket.motor.sold_name}: {fires}; drill it to "
                     f"{f'{best:g} s' if best else 'the delay nearest apogee'} instead (the maker's delay drilling "
                     "tool).")
    if not best:   # a booster entry offers only its 0: the delays of its maker's same motor (the B6's, for B6-0)
        from ..inputs.delays import seconds
        from ..inputs.motors import same_product
        offered = [d for m in same_product(rocket.motor.motor) for d in seconds(m.delays) if d > 0]
        best = min(offered, key=lambda d: abs(d - flight.ideal_delay), default=None)
    named = f"{base}-{best:g}" if best else ""
    instead = f"fly {_article(named)} {named}" if best else \
        "fly a motor with a delay, or a plugged one with electronics deploying at apogee"
    return Check("ejection_delay", "fail", f"{err:+.1f} s", f"±{EJECTION_SLACK:g} s", err, EJECTION_SLACK, "s",
                 f"The {base}-0 is a booster motor: {fires}; boosters light an upper stage, so {instead}.")


def live_charge(rocket, flight, high: bool, event: str | None = None) -> Check | None:
    """A recovery deployed by electronics at apogee (``deploy = "apogee"``) or a main alone at its altitude
    (``ejection.main_alone``) on a motor whose own charge has a delay (C6-3, or a booster's C6-0) that fires before
    that event: electronics do not stop a motor's charge, which deploys the recovery there, fast (flown at apogee,
    the C6-0 read 'deploys at 0.0 m/s', a go; the flight now deploys at such a charge where it is known to be in the
    motor: ejection.live_delay). For an apogee deployment, one more than EJECTION_SLACK early; for a main alone,
    any before it opens (a C6-7 firing 1.2 s after apogee still pushes a 100 m main out 300 m up: an 8× drift).
    None: a plugged motor, no delay given (which is in it is not known), or a charge after the event (a backup). As
    ``ejection_delay`` judges a charge: a booster's a no-go (``_booster``), an early one a warning, a no-go at a
    speed ``_opening`` fails; a delay the motor is not made with, a warning to check. ``event``: the
    first event flown instead of the design's (``fly --eject apogee``). A flight deployed at that charge
    (``Flight.charge_first``: flown as it happens) passes one within EJECTION_SLACK of apogee."""
    delay = rocket.motor.delay
    if (event or first_event(rocket)) != "apogee" or delay is None or rocket.upper_motors or flight.burnout is None:
        return None
    fires = flight.burnout.time + delay
    early = (flight.coast_apogee or flight.apogee).time - fires
    alone = main_alone(rocket)
    opens = flight.main_deployment.time if flight.main_deployment is not None else flight.landing.time
    # measured against the opening the file sets: apogee plus the device's deployment delay (an .ork's
    # deploydelay; a C6-5 firing 0.96 s before apogee is 2.96 s before an apogee + 2 s opening, and frees it there)
    after = 0.0 if alone else first_delay(rocket)
    lead = early + after
    if not flight.charge_first and (fires >= opens if alone else lead <= EJECTION_SLACK):
        return None
    # (flown at it, opening at once: the speed deployment_speed says, at the flight's own step)
    # (through the air, as the flight flew there: the canopy's load)
    speed = flight.deployment_speed if flight.charge_first and first_delay(rocket) == 0 else \
        flight.airspeed_at(fires)
    base = _charged(rocket)[0]
    plugged = f"a plugged {base}-P" if PLUGGED in rocket.motor.motor.delays else "a motor sold plugged"
    # a delay the motor is not made with, or an .ork's (OpenRocket fires no charge at a device deployed at apogee
    # or an altitude, so its file's delay says nothing of one: its two-stage example's sustainer H148R has 0 s):
    # to be checked that it is plugged, not a no-go
    doubtful = delay_not_made(rocket.motor.motor, delay) is not None or rocket.source.lower().endswith(".ork")
    charge = f"If a charge is in it, the {base}-{delay:g}'s" if doubtful else f"The {base}-{delay:g}'s own charge"
    # (its times to 0.01 s, as fly's rows give them: "1.1 s" in fly beside "1.04 s" in analyze read as two)
    when = f"{early:.2f} s before apogee" if early >= 0 else f"{-early:.2f} s after apogee"
    if alone:   # the electronics deploy nothing at apogee, but the charge pushes the main out: any delay does
        height = float(np.interp(fires, flight.t, flight.z))
        said = (f"{charge} fires {when}, {height:.0f} m up at {_opens(speed)} m/s{through_air(flight.wind)}, where "
                f"the main is to deploy at {rocket.recovery.deploy_altitude:.0f} m on the way down (electronics): "
                "they do not stop a motor's charge, which deploys the main there"
                + (", as flown" if flight.charge_first else
                   f" and drifts it from {height:.0f} m: flown here as the file sets it, opening at "
                   f"{rocket.recovery.deploy_altitude:.0f} m") + f" (fly {plugged})")
    else:
        opening = "at apogee (electronics)" if after <= 0 else \
            (f"{after:g} s after apogee (electronics and the device's deployment delay), {lead:.2f} s after the "
             "charge")
        said = (f"{charge} fires {when}, at {_opens(speed)} m/s{through_air(flight.wind)}, where the recovery is "
                f"to deploy {opening}: they do not stop a motor's charge, which deploys it there"
                + (f", {float(np.interp(fires, flight.t, flight.z)):.0f} m up" if after > 0 else "")
                + (", as flown" if flight.charge_first else "")
                + (f" (fly {plugged}, or a delay near {flight.ideal_delay + after:.2f} s)" if lead > EJECTION_SLACK
                   else f", within {EJECTION_SLACK:g} s of {'apogee' if after <= 0 else 'that opening'}"))
    bound = opening_no_go(high, rocket.drogue or rocket.recovery)   # (``high``: a high-power rocket, as _opening's)
    torn = bound is not None and speed > bound
    status = "fail" if (delay == 0 or torn) and not doubtful else "warn" if lead > EJECTION_SLACK or alone \
        else "pass"
    return Check("motor_charge", status, f"{-early:+.2f} s" if alone else f"{-lead:.2f} s",
                 "" if alone else f"±{EJECTION_SLACK:g} s", -early if alone else -lead,
                 None if alone else EJECTION_SLACK, "s", f"{said}.")


def _charged(rocket) -> tuple[str, str]:
    """(the motor's name without its delay, with the design's: "C6", "C6-5"; "C6" twice where it gives none)."""
    from ..inputs.motors import split_designation
    base = split_designation(rocket.motor.motor.designation)[0]
    return base, base if rocket.motor.delay is None else f"{base}-{rocket.motor.delay:g}"
