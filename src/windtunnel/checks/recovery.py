"""The recovery checks of the flight to landing, put together (descent rate, deployment speed, main opening,
opening height, ejection delay, motor charge), one that cannot be flown, and ``fly``'s words of them."""
from __future__ import annotations

import math
from dataclasses import replace

from ..flight.ejection import (as_flown, main_alone, main_first, main_never_opens, main_set_above, opened_together,
                               plugged_charge, plugged_fix, unfired_main, untimed_charge, untimed_sentence)
from ..flight.recovery import device_cds
from ..flight.results import DEPLOYMENT_SPEED_WARNING, through_air
from ..sentences import capitalised
from .check import Check, _sentence
from .safety import _lift_off_mass, high_power
from .descent import (DESCENT_FAIL, DESCENT_GOAL, DESCENT_WARN, _descent, _devices, _opening, _opens, _sinking_speed,
                      cd_above_any, cd_said, drogue_cd_above_any, hard_landing, landing_text, opening_height,
                      turned_device, turned_question, turned_streamer, with_turned)
from .sizes import _drogue_slip, _goal_parachute, _size_slip, _thin_air, size_check, swapped_roles
from .ejection import EJECTION_SLACK, _booster, _charged, _ejection_words, _ideal, _off, delay_not_made, live_charge


def _unflown_recovery(a, why: str) -> Check:
    """A flight to landing that cannot be flown leaves its recovery unknown: a no-go, said, never the recovery
    checks left out of a GO. A canopy a thousand times too small (0.3 for 0.3 m in a mm file) falls past Mach 3:
    its sinking speed under the device by memo eq. 26 at the burnout mass in sea-level air says so."""
    rocket = a.rocket
    if rocket.recovery is not None:
        rate = _sinking_speed(a)
        if rate > DESCENT_FAIL:
            slip = _size_slip(rocket, rate, sinking=rate, memo=True)
            return _descent("fail", rate, slip[0] if slip else
                            f"Under its {rocket.recovery.kind} it would sink at {rate:.0f} m/s (memo eq. 26), so fast "
                            f"its flight to landing cannot be flown ({why}): check the {rocket.recovery.kind}'s size.")
        if (slip := _drogue_slip(rocket, rate)) is not None:   # a main that opens in time, below a drogue too small
            return Check("main_opening", "fail", "not assessed", "a flight to landing", None, None, "",
                         f"Its flight to landing cannot be flown ({why}). {slip[0]}")
    return Check("recovery", "fail", "not assessed", "a flight to landing", None, None, "",
                 _sentence(f"Recovery not assessed: its flight to landing cannot be flown ({why})"))


def _recovery(a, flight, rocket) -> list[Check]:
    """Descent rate, deployment speed and ejection delay, from the flight to landing of ``rocket``: ``a``'s own, or
    a staged design's last upper stage (its motor's charge and delays, not the stack's booster's: a sustainer on a
    C6-0 deploys at its burnout, and nothing above it lights)."""
    if rocket.motor is None or flight is None:
        return []
    meant, rocket = rocket, as_flown(rocket, flight)   # (a main alone pushed out by the charge: judged as flown)
    unlit = bool(meant.upper_motors)   # the stack's own flight, not a staged one's last upper stage (_opening)
    out = []
    if flight.ejection is None:
        return [Check("deployment", "fail", "none", "before landing", None, None, "", _undeployed(rocket, flight))]
    v = flight.deployment_speed   # through the air (the canopy's load), in a wind not the speed over the ground
    air = through_air(flight.wind)
    main = flight.main_deployment
    high = main_set_above(rocket, flight.apogee)   # it opens at once as the rocket turns down: the long drift
    first_main = main_first(flight)   # it fell free to its altitude, a late drogue opening after it
    never = main_never_opens(rocket, flight.ejection, main)   # its deployment delay outlasts the fall
    rate = flight.descent_rate
    low = opening_height(rocket, flight)
    if never is not None:   # it lands under the drogue, or falling free: that is the descent to judge
        out.append(_descent_without_main(rocket, rate))
    elif rocket.recovery is None and rocket.unopened:   # fitted, but set never to open (an .ork's deployevent)
        names = " and ".join(f"'{n}'" for n in rocket.unopened)
        out.append(_descent("fail", rate, f"Its {names} never open{'s' if len(rocket.unopened) == 1 else ''} (its "
                                          f"deployment event): it falls at {rate:.0f} m/s (NAR safety code: a "
                                          "parachute or streamer must open)."))
    elif rocket.recovery is None:
        out.append(_descent("fail", rate, f"No recovery device: it falls at {rate:.0f} m/s (NAR safety code: use a "
                                          "parachute or streamer)."))
    elif (sized := size_check(rocket, flight, low, a.extras.get("site"), a.burnout.mass)) is not None:
        out.append(sized)
    elif low is not None and low.status != "pass" and flight.terminal_speed:
        # it lands before its device has slowed it (opening_height): the descent judged is the one under it (eq. 26)
        sink = flight.terminal_speed
        out.append(_descent("fail" if sink > DESCENT_FAIL else "warn" if sink > DESCENT_WARN else "pass", sink,
                            f"Once open it sinks at {landing_text(sink)} m/s, but it deploys too low to open and slow "
                            "before the ground (opening_height)."))
    elif rate > DESCENT_FAIL:
        out.append(_descent("fail", rate, f"It lands at {landing_text(rate)} m/s, more than twice the "
                                          f"{DESCENT_WARN:g} m/s that damages a model: its "
                                          f"{rocket.recovery.kind} hardly slows it ({_goal_parachute(a, rate)} "
                                          f"would give {DESCENT_GOAL:g} m/s)."))
    elif (high_cd := cd_above_any(rocket.recovery, rate)) is not None:
        # judged at the highest cd a device of its kind has: a cd none has must not pass a landing none would
        out.append(_descent(high_cd[0], rate, high_cd[1]))
    elif rate > DESCENT_WARN:
        out.append(_descent("warn", rate, lambda: f"It lands at {landing_text(rate)} m/s under "
                                                  f"{_devices(rocket.recovery)}: {_goal_parachute(a, rate)} "
                                                  f"would give {DESCENT_GOAL:g} m/s."))
    else:
        out.append(_descent("pass", rate,
                            lambda: f"It lands at {landing_text(rate)} m/s under {_devices(rocket.recovery)}."))
    if out[-1].name == "descent_rate" and out[-1].status == "pass" and (roles := swapped_roles(rocket)) is not None:
        out[-1] = replace(out[-1], status="warn", message=f"{out[-1].message} {roles}")
    if (said := cd_said(rocket.recovery)) and out[-1].name == "descent_rate":
        out[-1] = replace(out[-1], message=f"{out[-1].message} {said}")
    if out[-1].name == "descent_rate" and (turned := turned_streamer(rocket, rate)) is not None:
        out[-1] = with_turned(out[-1], *turned)
    if rocket.recovery is None and rocket.drogue is None:   # its charge opens nothing: no opening, no delay to judge
        return out
    # A drogue-less dual deploy falls free to its main; one set above the first event opens there at once
    free_fall = (main is not None or never is not None) and rocket.drogue is None and not high
    if free_fall:   # nothing opens at the first event
        out.append(Check("deployment_speed", "info", f"{v:.1f} m/s", "", v, None, "m/s",
                         f"No drogue: nothing opens at the first event ({v:.1f} m/s{air}); it falls free to the main's "
                         f"{(main.altitude if main else rocket.recovery.deploy_altitude):.0f} m."))
    else:   # the first opening: a rocket with a drogue has one, so only an ejection nearer apogee slows it
        at_apogee = flight.ejection_error is not None and abs(flight.ejection_error) <= 0.5   # (its speed: the top's)
        advice = ("a larger drogue" if at_apogee else "a deployment nearer apogee") if rocket.drogue else \
            "a drogue" if at_apogee else "a drogue, a deployment nearer apogee"
        by = f" at the {_charged(rocket)[1]}'s own charge" if flight.charge_first else ""
        out.append(_opening(a, "deployment_speed", v,
                            lambda: f"{_first_opening(rocket, flight)}{by} at {_opens(v)} m/s{air}", advice,
                            rocket.drogue or rocket.recovery, unlit))
    if main is not None:   # dual deploy: the main opens on the way down, at its altitude
        # Set above the first event it opens there, at that speed: the sentence after says to set it lower (with
        # a drogue, which then slows it); else a free fall, slowed by a drogue, or a fall under a drogue too small.
        if high:
            advice = "a deployment nearer apogee" if rocket.drogue is None else None
        else:
            advice = "a drogue" if free_fall else "the drogue deployed nearer apogee" if first_main else \
                "a larger drogue"
        fell = " after a free fall" if free_fall else \
            f" after a free fall, the drogue deploying only {flight.ejection.time - main.time:.1f} s later" \
            if first_main else ""
        check = _opening(a, "main_opening", main.airspeed, f"The main opens at {main.altitude:.0f} m, falling at "
                         f"{_opens(main.airspeed)} m/s{air}{fell}", advice, rocket.recovery, unlit)
        slowed = not free_fall and not first_main   # a drogue open above it slowed its fall
        if slowed and (drogue_high := drogue_cd_above_any(rocket.drogue, main.airspeed)) is not None:
            # judged at the highest cd a drogue of its kind has: one none has must not pass an opening none would
            judged = _opening(a, "main_opening", drogue_high[1], "", advice, rocket.recovery, unlit).status
            check = replace(check, status=judged if judged == "fail" else "warn",
                            message=f"{check.message} {drogue_high[0]}")
        if slowed and (turned := turned_device(rocket.drogue)) is not None:
            # a drogue streamer written wider than long: the main opens at its sinking speed, v ∝ 1/√(C_D·S)
            v = main.airspeed * math.sqrt(device_cds(rocket.drogue) / device_cds(turned))
            judged = _opening(a, "main_opening", v, "", advice, rocket.recovery, unlit).status
            check = with_turned(check, judged, turned_question(rocket.drogue, turned, rocket.length_unit,
                                                               "drogue streamer", f"opens the main at {_opens(v)} m/s"))
        if check.status != "pass" and slowed and not high and \
                (slip := _drogue_slip(rocket, _sinking_speed(a), _thin_air(a))) is not None:
            # a drogue written in another unit than the file's: no-go, as a main's; units near (2.54×): warned
            check = replace(check, status="warn" if slip[1] < 5.0 and check.status == "warn" else "fail",
                            message=f"{check.message} {slip[0]}")
        if high:   # its own advice stands beside any other: set the altitude below the apogee
            check = replace(check, status="warn", message=_sentence(high)) if check.status == "pass" else \
                replace(check, message=f"{check.message} {_sentence(high)}")
        out.append(check)
    elif never is not None:   # a no-go: it lands under the drogue, or falling free, not under its main
        out.append(Check("main_opening", "fail", "none", "before landing", None, None, "",
                         _sentence(f"{never}, at {flight.descent_rate:.1f} m/s")))
    if low is not None:
        out.append(low)
    if untimed_charge(rocket):   # AeroTech's S-M-L, no seconds given: the deployment it times is not judged
        said = _sentence(untimed_sentence(rocket.motor.motor))
        return [c for c in out if c.name not in ("deployment_speed", "opening_height")] + \
            [Check(name, "warn", "not assessed", "", None, None, "", said)
             for name in ("deployment_speed", "ejection_delay")]
    err = flight.ejection_error
    live = live_charge(meant, flight, high_power(rocket, _lift_off_mass(a)))
    if flight.charge_first and live is not None:   # the motor's own charge deployed it: motor_charge judges it
        event = f"main's {meant.recovery.deploy_altitude:.0f} m" if main_alone(meant) else "apogee event"
        return out + [Check("ejection_delay", "info", live.value, "", live.number, None, "s",
                            f"The {event} (electronics) comes after the {_charged(rocket)[1]}'s own "
                            "charge has deployed the recovery (motor_charge)."), live]
    if flight.delay == 0 and not rocket.upper_motors:   # a stack's booster lights the stage above instead
        out.append(_booster(rocket, flight))
        return out
    made = delay_not_made(rocket.motor.motor, flight.delay)
    status = "fail" if made and made[0] else "warn" if made or abs(err) > EJECTION_SLACK else "pass"
    if free_fall and flight.delay is None:   # the altimeter's apogee opens nothing: no ejection to time
        out.append(Check.said("ejection_delay", "info", err, None, "s", lambda: (
            f"{_off(err)} s", "", f"Nothing deploys at apogee: the main waits for its "
            f"{rocket.recovery.deploy_altitude:.0f} m on the way down (electronics), so no ejection is timed "
            f"({_ideal(rocket, flight)}).")))
    else:
        out.append(Check.said("ejection_delay", status, err, EJECTION_SLACK, "s",
                              lambda: _ejection_words(rocket, flight, made)))
    if live is not None:   # electronics at apogee, and the motor's own charge before it
        out.append(live)
    return out


def _undeployed(rocket, flight) -> str:
    """The deployment check's words for a flight on which nothing opened: what still happens (a dual deploy's
    altimeter fires the main at its altitude, at the speed it has fallen to) and why (a plugged motor fires no
    charge: the field that gives the device electronics)."""
    plugged = plugged_charge(rocket) and rocket.recovery is not None
    why = f" {_sentence(plugged_fix(rocket))}" if plugged else ""
    main = unfired_main(rocket, flight.ejection, flight.z, flight.speed) if plugged else None
    if main is None:
        return (f"Nothing deploys before landing: it hits the ground at {flight.landing.speed:.0f} m/s."
                f"{why or _charge_too_late(rocket, flight)}")
    return (f"The drogue never deploys: the rocket falls unslowed and the altimeter fires the main at {main[0]:.0f} m "
            f"at about {main[1]:.0f} m/s: risk of a torn canopy or zippered tube (a canopy opening above "
            f"{DEPLOYMENT_SPEED_WARNING:g} m/s).{why}")


def _charge_too_late(rocket, flight) -> str:
    """" Its 8 s delay fires the F10-8's charge at 15.05 s, after it lands at 14.68 s: …" where the motor's delay
    outlasts the flight (burnout + delay after the landing), with the offered delay nearest the ideal; "" else."""
    if flight.delay is None or flight.burnout is None or flight.landing is None:
        return ""
    fires = flight.burnout.time + flight.delay
    if fires <= flight.landing.time:   # (it fired, and its device's own deployment delay outlasted the fall)
        return ""
    best = (f": a shorter delay ejects nearer apogee ({_ideal(rocket, flight)})" if flight.best_delay is not None
            and flight.best_delay < flight.delay else "")
    motor = f"{_charged(rocket)[0]}-{flight.delay:g}"
    return (f" Its {flight.delay:g} s delay fires the {motor}'s charge at {fires:.2f} s, after it lands at "
            f"{flight.landing.time:.2f} s{best}.")


def _descent_without_main(rocket, rate: float) -> Check:
    """The landing of a dual deploy whose main never opens (main_opening says why, a no-go): under the drogue,
    judged as any descent, or with no drogue a free fall, as with no recovery device. No larger parachute
    is advised: the main it carries would do, opening in time."""
    if rocket.drogue is None:
        return _descent("fail", rate, f"It lands falling free at {rate:.0f} m/s: it has no drogue, and its main "
                                      "never opens.")
    return _descent("warn" if rate > DESCENT_WARN else "pass", rate,
                    f"It lands at {landing_text(rate)} m/s under the drogue alone, as its main never opens.")


def _first_opening(rocket, flight) -> str:
    """What opens at the first event, with its verb, as deployment_speed names it: a dual deploy's drogue, beside
    the main where both open there (``ejection.opened_together``: the main set above the apogee); a drogue-less
    one's main so set; else the recovery's devices ("The parachute deploys", "Its parachute and streamer deploy")."""
    together = opened_together(flight)
    if rocket.drogue is not None:
        return "The drogue and the main deploy" if together else "The drogue deploys"
    if together:
        return "The main deploys"
    devices = _devices(rocket.recovery)
    return capitalised(devices) + (" deploy" if devices.startswith("its ") else " deploys")


def recovery_sayings(rocket, flight, high: bool, event: str | None = None, site: dict | None = None) -> list[str]:
    """``fly``'s words for analyze's recovery findings of ``flight`` that warn or fail: a recovery deployed too low
    (opening_height), a motor's charge before an apogee deployment (motor_charge, where no charge is flown;
    ``high``: a high-power rocket; ``event``: as ``live_charge``'s), a recovery size implausible for it
    (descent_rate's ``size_check``: ``site``, the air it flew in, flight.rail.site_dict's), else a landing too
    fast (descent_rate), and a recovery C_D assumed (``cd_said``)."""
    live = live_charge(rocket, flight, high, event) if flight.delay is None or flight.charge_first else None
    rocket = as_flown(rocket, flight)   # (as _recovery judges it)
    low = opening_height(rocket, flight)
    said = [as_fly_says(c) for c in (low, live) if c is not None and c.status != "pass"]
    sized = None
    if rocket.recovery is not None and flight.ejection is not None and \
            main_never_opens(rocket, flight.ejection, flight.main_deployment) is None:   # (as _recovery's)
        from ..mass import launch_and_burnout
        sized = size_check(rocket, flight, low, site, launch_and_burnout(rocket)[1].mass)
    landing = [as_fly_says(sized)] if sized else [hard] if (hard := hard_landing(rocket, flight)) else []
    if flight.ejection is not None and (turned := turned_streamer(rocket, flight.descent_rate)) is not None:
        landing.append(turned[1] + (" (analyze: incomplete)" if turned[0] == "fail" else ""))
    if (roles := swapped_roles(rocket)) is not None and not any("are their sizes swapped?" in w for w in landing):
        landing.append(roles)   # (as descent_rate asks it)
    # a C_D the file did not give, as descent_rate says it (an .ork's estimate is said on loading, a warning)
    assumed = cd_said(rocket.recovery) if flight.ejection is not None and not rocket.source.lower().endswith(
        ".ork") else ""
    return said + landing + ([assumed] if assumed else [])


def as_fly_says(check: Check) -> str:
    """A check's message as ``fly`` notes it, a no-go said so."""
    return check.message + (" (analyze: no-go)" if check.status == "fail" else "")
