"""What ``windtunnel fly`` (and the Python API's ``fly``) says of a flight, in analyze's words: the day's rules, the
motor's fit and curve, a plastic part read solid, the model's own warnings and analyze's checks of this flight (its
margin in the wind, its turn into it, its recovery). Pure functions of the rocket, the launch and the flight: the
command only shows them."""
from __future__ import annotations

import dataclasses


def motor_curve_said(rocket) -> list[str]:
    """Analyze's motor_curve findings of the rocket's burning motor (its curve, and its file's masses against the
    catalogue's: the masses it flies), as fly warns of them."""
    from .plausibility.motor_file import motor_curve, motor_mass
    return [f.message + (" (analyze: no-go)" if f.status == "fail" else "")
            for f in (*motor_curve(rocket), *motor_mass(rocket))]


def motor_fit_said(findings) -> list[str]:
    """The first of analyze's motor_fit fails among ``findings``, as fly warns of it: what its flight is of."""
    from .plausibility.motor_mount import POSITION_READ
    return [f"{f.message} (analyze: no-go); " + ("this is the flight of the motor where the file places it, not "
                                                 "where it was meant" if POSITION_READ in f.message else
                                                 "this is the flight of a rocket that cannot be built so")
            for f in findings if f.status == "fail"][:1]


def solid_shells_said(rocket, uppers=(), of: str = "flight") -> list[str]:
    """Analyze's body check of a plastic nose or tail cone read solid (plausibility.solid_shells; ``uppers`` as
    its), as fly and pivot (``of``: "test") warn of it: the CG flown is that solid part's, and its margins and
    apogee with it (the Alpha III's solid nose flew 2.88 cal at rail exit and 343 m, in silence, where its wall
    gives 1.52 cal)."""
    from .plausibility.thickness import solid_shells
    return [f.message + (" (analyze: no-go)" if f.status == "fail" else "") + f"; this {of} is of it read solid"
            for f in solid_shells(rocket, uppers) if f.status != "info"]


def _with_motor_findings(rocket, flight):
    """The flight, its first warnings a motor that does not fit its bore or whose position reads as its front (as
    analyze's motor_fit fails them: the flight is of a rocket that cannot be built so, or not the one meant), a
    plastic part read solid (its body check) and analyze's motor_curve findings (a curve classes off its
    designation, times the file listed out of order, no propellant mass), in analyze's words."""
    from .plausibility.motor_mount import motor_fit
    misfit = motor_fit_said(motor_fit(rocket)) + solid_shells_said(rocket)
    curve = motor_curve_said(rocket)
    if not misfit + curve:
        return flight
    return dataclasses.replace(flight, warnings=tuple(misfit + curve) + tuple(flight.warnings))


def turning_most_flown(rocket, launch, flight, fly_at) -> tuple:
    """(the flight, the roll said) whose turn into the wind fly shows and judges (flight_path): of a rigid
    ``flight`` in a wind and, where the normal force changes with roll, ``fly_at(roll)`` at the roll of the greatest
    restoring moment, the one turned further (checks.turning_most's, as analyze judges it)."""
    if flight.dynamics is None or launch.wind.calm or rocket.incomplete:
        return flight, ""
    from .departure import turning_most
    return turning_most(rocket, flight, fly_at)


def with_findings(rocket, launch, flight, eject: str | None = None, turned: tuple | None = None):
    """(the flight with the warnings fly gives of it, analyze's words: the day's rules, the motor's fit and curve,
    its own checks; analyze's margin_in_wind check of it, or None). ``turned``: ``turning_most_flown``'s."""
    in_wind = margin_in_wind(rocket, flight)
    said = _with_motor_findings(rocket, _with_flight_checks(rocket, launch, flight, in_wind, eject, turned))
    return with_model_warnings(rocket, with_launch_rules(rocket, launch, said)), in_wind


def with_model_warnings(rocket, flight):
    """The flight, its first warnings the model's own (a mesh's units guess, a fin root on a tapering body), as the
    text leads with them: ``--json`` and ``--all-configs``' count carry what the terminal says."""
    said = tuple(dict.fromkeys((*rocket.warnings, *flight.warnings)))
    return dataclasses.replace(flight, warnings=said) if said != tuple(flight.warnings) else flight


def with_read_warnings(stack, flight):
    """A staged flight, its first warnings the reader's of the file, as analyze says them (a stage naming no
    <separationevent>, a shoulder wider than its bore): fly said none of them. Not the stack's unlit upper motor,
    which the staged flight lights (``stacking.of_the_stack_alone``)."""
    from .stacking import of_the_stack_alone
    read = [w for w in stack.warnings if not of_the_stack_alone(w)]
    said = tuple(dict.fromkeys((*read, *flight.warnings)))
    return dataclasses.replace(flight, warnings=said) if said != tuple(flight.warnings) else flight


def margin_in_wind(rocket, flight):
    """Analyze's margin_in_wind check of a rigid flight in a wind: the margin at the largest angle of attack it
    reaches after rail exit, the CP there aero/alpha.py's at the flight's Mach there, the CG at rail exit (checks.
    wind_flight_check); None for a flight in still air, of a model not assessed, or that tumbles (said on its own)."""
    from .checks.wind import in_wind, wind_flight_check
    if flight.dynamics is None or not in_wind(flight) or flight.dynamics.tumbled or rocket.incomplete:
        return None
    from .analysis import analyze
    return wind_flight_check(analyze(rocket), flight, flight.rail_exit)


def _with_flight_checks(rocket, launch, flight, in_wind=None, eject: str | None = None, turned: tuple | None = None):
    """The flight, with analyze's words where its own checks of this flight warn or fail: a high-power rocket heavier
    than a third of its motor's certified average thrust (liftoff_weight); the margin at the angle of attack its wind
    gave (``in_wind``, margin_in_wind's) and its turn into the wind by burnout (flight_path; a
    flight in a wind), its turn in a crosswind at the wind limit after a slow departure from the ``launch``'s rail
    (departure), its fins past Mach 0.8 (fin_flutter), a recovery deployed too low to open in time
    (opening_height) or landing too fast under it (descent_rate), a delay the motor is not made with or its charge
    firing before an apogee deployment (ejection_delay). ``turned``: the flight whose turn is judged and its roll
    said (``turning_most_flown``'s; ``flight`` itself without)."""
    from .checks.climb import departure_from, path_at_burnout
    from .checks.ejection import delay_not_made
    from .checks.margins import fin_flutter
    from .checks.recovery import as_fly_says, recovery_sayings
    from .checks.safety import high_power, liftoff_weight, off_the_field
    from .departure import burning_past_apogee
    from .flight.rail import site_dict
    from .mass import at_time
    turned, at_roll = turned or (flight, "")
    if rocket.assumed_cg is not None:   # (the turn rests on the margin: said of the CG it was flown at)
        at_roll = ", ".join(filter(None, (at_roll, "at the CG assumed")))
    checks = [liftoff_weight(rocket, at_time(rocket).mass), in_wind] + \
        (path_at_burnout(turned, at_roll=at_roll) if flight.dynamics and flight.dynamics.wind else [])
    # a slow departure flown at the wind limit, whatever the day's wind (analyze's): also of a flight peaking in
    # its motor's tail, which records no burnout but is no flight under power (departure.burning_past_apogee)
    if flight.burnout is not None or burning_past_apogee(flight, rocket.motor.motor) is None:
        checks.append(departure_from(rocket, launch))
    checks.append(fin_flutter(rocket, flight.max_mach, flight.max_speed))
    said = [as_fly_says(c) for c in checks if c is not None and c.status != "pass"]
    # --eject apogee deploys at apogee whatever the design says: the motor's own charge still fires (unless plugged)
    said += recovery_sayings(rocket, flight, high_power(rocket, at_time(rocket).mass),
                             "apogee" if eject == "apogee" else None, site_dict(launch.atmosphere))
    said += _nominal_cd_said(rocket, flight)
    off = off_the_field(rocket, at_time(rocket).mass, flight)   # (analyze's launch_site warning)
    said += [off] if off else []
    made = delay_not_made(rocket.motor.motor, flight.delay)
    if made:
        said.append(made[1] + (" (analyze: no-go)" if made[0] else ""))
    return dataclasses.replace(flight, warnings=tuple(said) + tuple(flight.warnings)) if said else flight


def with_swept_wedges(rocket, fin_section, flight):
    """The flight, with a warning for each wedge fin set whose swept leading edge stays behind the Mach cone
    (``drag.swept_wedges_said``: its wave drag, and so the apogee's shortfall, likely overstated), and for each
    canted one (its cant recorded but not modelled, as analyze says)."""
    from .analysis import cant_said
    from .flight.drag import swept_wedges_said
    said = swept_wedges_said(rocket, fin_section, flight.max_mach or 0.0) + cant_said(rocket)
    return dataclasses.replace(flight, warnings=tuple(flight.warnings) + tuple(said)) if said else flight


def _nominal_cd_said(rocket, flight) -> list[str]:
    """Analyze's descent_rate warning of a recovery ``cd`` above any device's of its kind (the memo's 1.3 on a
    canopy's nominal diameter, a canopy's 0.8 on a streamer), where it lands under it and not hard (said on its
    own), and main_opening's of a dual deploy's drogue with such a cd (the main opening slower than it would)."""
    from .checks.descent import DESCENT_FAIL, drogue_cd_above_any, nominal_cd_above_any_canopy
    from .flight.ejection import as_flown, main_never_opens
    rate = flight.descent_rate
    if rocket.recovery is None or flight.ejection is None or not rate or \
            main_never_opens(as_flown(rocket, flight), flight.ejection, flight.main_deployment) is not None:
        return []
    said = nominal_cd_above_any_canopy(rocket.recovery, rate) if rate <= DESCENT_FAIL else None
    main = flight.main_deployment
    drogue = drogue_cd_above_any(rocket.drogue, main.airspeed) if main is not None else None
    return [w for w in (said, drogue and drogue[0]) if w]


def with_launch_rules(rocket, launch, flight):
    """The flight, its first warnings the day's wind or launcher tilt beyond the safety code (launch_rules.py,
    as analyze's launch_wind and rail_angle checks fail them)."""
    broken = broken_rules(rocket, launch)
    return dataclasses.replace(flight, warnings=broken + tuple(flight.warnings)) if broken else flight


def broken_rules(rocket, launch) -> tuple[str, ...]:
    """The safety code's rules the day's wind and launcher tilt break (launch_rules.py), each a sentence."""
    import math

    from .checks.safety import high_power, wind_aloft
    from .launch_rules import day_rules
    from .mass import at_time
    rules = day_rules(launch.wind.speed, math.degrees(launch.angle), high_power(rocket, at_time(rocket).mass),
                      turbulence=launch.wind.turbulence,
                      aloft=wind_aloft(rocket, launch.wind, launch.rail_length, launch.angle))
    return tuple(f"{r.sentence} (analyze: no-go)" if not r.ok else r.sentence for r in rules if not r.ok or r.warn)
