"""``windtunnel fly`` on a multi-stage OpenRocket design: the staged flight (flight/staging.py), phase by phase."""
from __future__ import annotations

import math
from pathlib import Path

from .. import units
from ..errors import InputError, printable
from ..present import spent_stage
from ..motor_choice import by_stage, stage_motors
from .common import resolve_design, to_json


def is_staged(design, inputs) -> bool:
    """An .ork whose chosen configuration has motors in more than one stage, or a design file of more than
    one ``[[stage]]``, flown whole (no --stage)."""
    from ..inputs.staged import flies_staged
    return not inputs.get("stage") and flies_staged(resolve_design(design), inputs.get("config"))


class NotWhole(InputError):
    """``staging.NotWhole`` as the command's line: a stage flying or falling alone is not whole (its mass or a part
    missing); ``analyze`` then leaves its recovery unassessed, ``fly`` refuses it."""

    def __reduce__(self):
        return NotWhole, (self.file, self.field, self.message)


class LateStaging(InputError):
    """``staging.LateStaging`` as the command's line: it stages only after the stack has peaked; ``fly`` refuses
    it, ``analyze`` judges it no-go by the check ``name``."""

    def __init__(self, file: str, field: str, message: str, facts: tuple):
        super().__init__(file, field, message)
        self.facts = facts   # staging.LateStaging.facts
        self.name = facts[0]

    def __reduce__(self):
        return LateStaging, (self.file, self.field, self.message, self.facts)


def fly_staged_design(design, inputs, motor_specs, launch, drag_for, eject, delay, method, cds=None,
                      plugged: bool = False, judged: bool = False):
    """The StagedFlight of DESIGN in its chosen configuration (each ``--motor STAGE=MOTOR`` replaces one);
    ``cds``: measured drag coefficients by stage (``stage_drag_coefficients``), ``drag_for`` the rest's;
    ``plugged``: --delay P, stage 1's motor flown with no charge (``fly.plugged_motor``); ``judged``: fly's, each
    upper configuration's margin said as analyze judges it (``stage_margins``; analyze judges them itself)."""
    from ..flight import staging
    path = resolve_design(design)
    if method != "rigid":
        raise InputError(str(path), "--method", f"a staged flight is flown by the rigid method, not {method}")
    motors = stage_motors(motor_specs or ()) or None
    motors, drilled_from = _stage_one_delay(motor_specs or (), motors, delay)
    from ..inputs.staged import stack
    phases, parts, events = stack(path, inputs.get("config"), motors)
    phases = _last_stage_delay(path, phases, motors, delay, drilled_from)
    if plugged:
        from .fly import plugged_motor
        spec = by_stage(motor_specs, "--motor", "MOTOR", "2=C6-0").get(1) if motor_specs else None
        phases = [*phases[:-1], plugged_motor(path, phases[-1], spec, stage=1)]
    drag = _per_stage_drag(path, phases, drag_for, cds or {})
    try:
        staged = staging.fly_staged(phases, parts, events, launch, drag, eject, delay)
        staged = _with_motor_findings(phases, staged)
        staged = _with_upper_margins(phases, staged, launch, stage_margins(phases, staged) if judged else ())
        return path, phases[0], _with_recovery_findings(phases[0], staged, launch, eject)
    except staging.NotWhole as exc:
        raise NotWhole(str(path), "flight", str(exc)) from None
    except staging.LateStaging as exc:
        raise LateStaging(str(path), "flight", str(exc), exc.facts) from None
    except ValueError as exc:
        raise InputError(str(path), "flight", str(exc)) from None


def _stage_one_delay(motor_specs, motors: dict | None, delay: float | None) -> tuple[dict | None, float | None]:
    """(the --motor motors, stage 1's with the --delay flown; the adjustable delay it is drilled down from, or
    None): --delay is the delay of stage 1's motor, the last to burn, read beside a ``--motor 1=…`` as single-stage
    fly reads it beside its --motor (``fly.delay_beside_motor``): a plugged motor or another delay refused, with the
    alternatives the tool takes, an adjustable one ("H128W-14A") drilled down. (It compared the numbers only: a
    plugged sustainer flew a 5 s ejection.)"""
    from .fly import delay_beside_motor
    if delay is None or not motors or 1 not in motors:
        return motors, None
    spec = by_stage(motor_specs, "--motor", "MOTOR", "2=C6-0")[1]
    motor, named = motors[1]
    flown, drilled_from = delay_beside_motor(spec, motor, named, delay, stage=1)
    return {**motors, 1: (motor, flown)}, drilled_from


def _last_stage_delay(path: Path, phases: list, motors: dict | None, delay: float | None,
                      drilled_from: float | None) -> list:
    """``phases``, the last (stage 1 alone) carrying the adjustable delay its motor is drilled down from; a --delay
    over the design's own stage-1 motor refused where that motor is plugged, as single-stage fly refuses it."""
    import dataclasses

    from .fly import charge_for
    last = phases[-1]
    if delay is not None and not (motors and 1 in motors):
        charge_for(path, last, delay, "--motor 1=…")
    if drilled_from is None or last.motor is None:
        return phases
    mount = dataclasses.replace(last.motor, delay=delay, drilled_from=drilled_from)
    return [*phases[:-1], dataclasses.replace(last, motor=mount)]


def _with_motor_findings(phases, staged):
    """The staged flight, its warnings first analyze's motor_fit fails (the stack's, and each upper stage's motor
    against its own aft end: plausibility.stage_motor_position), its body check of a plastic part read solid (the
    stack's, with each upper configuration's as analyze names it) and motor_curve findings of each stage's motor (a
    curve in kgf, times out of order, no propellant mass), naming the stage: each phase burns its bottom stage's
    motor, the last its upper stage's (as single-stage fly says them, fly_findings.py)."""
    import dataclasses

    from ..configurations import label
    from ..fly_findings import motor_curve_said, motor_fit_said, solid_shells_said
    from ..plausibility.motor_mount import motor_fit, stage_motor_position
    names = [p.stage or p.name for p in staged.phases] + [staged.flight_stage or staged.flight_name]
    fits = [*motor_fit(phases[0]), *(f for name, rocket in zip(names[1:], phases[1:])
                                     for f in stage_motor_position(rocket, f"the {name}'s aft end"))]
    n = len(phases)   # phases[j]: stages 1…n − j
    solid = solid_shells_said(phases[0], [(label(n - j, n), phases[j]) for j in range(1, n)])
    said = motor_fit_said(fits) + solid + [f"{name}: {line}" for name, rocket in zip(names, phases)
                                           for line in motor_curve_said(rocket)]
    if not said:
        return staged
    return dataclasses.replace(staged, flight=dataclasses.replace(staged.flight, warnings=(*said,
                                                                                         *staged.flight.warnings)))


def stage_margins(phases, staged) -> list:
    """analyze's margin_stage_k rows (checks.stage_margin_checks) of the configurations flown (``phases[j]``: stages
    1…n − j), each analysed statically as analyze analyses it, the last upper stage's at its own burn's max Mach."""
    from .. import configurations
    from ..checks.stages import stage_margin_checks
    from ..stability import GO_MACH, Thresholds
    n, t = len(phases), Thresholds()   # (analyze's defaults: fly takes no --mach nor --min-margin)
    configs = configurations.each(n, lambda k: phases[n - k],
                                  configurations.static(GO_MACH, t.stable, t.overstable, margins_only=True))
    return stage_margin_checks(configs[0][1], configs, staged) if configs else []


def upper_margin_warnings(phases, staged, launch, judged=()) -> list[str]:
    """What the staged flight says of each upper stage's margin as its motor lights, as single-stage fly says its
    rail exit's (``rail_exit_warnings``): below 0 or the rule's caliber, the CG at its ignition (its motor unburnt)
    and the CP at the Mach it lights at (``phases[j]``: stages 1…n − j, lit above phase j − 1; one not assessed,
    its mass or a part not known alone, is not said; nor the last one's below 0 where its own flight says it
    unstable or tumbled, with its banner). (A sustainer of 0.23 cal, NO-GO in analyze, flew in still air with no
    word.) ``judged``: analyze's margin_stage_k rows of phases[1:] (``stage_margins``), one said where it fails or
    warns, in place of this margin at the Mach it lights at where that is not below 0 (one number, analyze's: the
    SS two-stage's sustainer fails at 0.73 cal at ignition, and lit at Mach 1.06 read 1.0, with no word)."""
    from ..checks.recovery import as_fly_says
    from ..flight.lighting import ignition_margins
    from ..flight.results import rail_exit_warnings
    dyn = staged.flight.dynamics
    banner = dyn is not None and dyn.tumbled   # (the last stage's own flight says it unstable)
    told = {k for k, c in enumerate(judged) if c.status in ("fail", "warn")}   # (judged[k]: phases[k + 1]'s)
    said = [as_fly_says(c) for k, c in enumerate(judged) if k in told
            and not (banner and k == len(phases) - 2 and c.number is not None and c.number < 0)]
    for lit in ignition_margins(staged, launch.wind, launch.atmosphere):
        if lit.margin < 0 and lit.k == len(phases) - 2 and banner:
            continue
        if lit.k in told and lit.margin >= 0:
            continue
        who = f"the {lit.name}'s" if lit.name else "the upper stage's"
        said += [w + " (analyze: no-go)" if w.startswith("UNSTABLE") else w
                 for w in rail_exit_warnings(lit.margin, None, "staged flight",
                                             f"at {who} ignition (Mach {lit.mach:.2f})")]
    return said


def phase_edge_warnings(phases, staged, launch) -> list[str]:
    """The subsonic-edge warning (max_mach.edge_bound_line, as single-stage fly and the last upper stage's own
    flight say it) at the max Mach and max q of each configuration flown to a separation: the stack's first burn
    and each middle upper stage's, whose samples (``Phase.track``) have no Flight of their own to say it (analyze
    bounds them: margin_max_mach, margin_stage_k). Their Mach is the airspeed through the day's wind over the speed
    of sound at their altitude; their times on their own motor's clock, as ``cg_at`` takes them."""
    import numpy as np
    from ..flight.max_mach import edge_bound_line, peaks
    said = []
    for k, p in enumerate(staged.phases):
        rocket = phases[k]
        tr = p.track
        if rocket.incomplete or rocket.motor is None or tr is None or len(tr.t) < 2:
            continue
        since = tr.t >= (p.rail_exit_time if p.rail_exit_time is not None else tr.t[0])   # (off the rail: results.py)
        wind = [launch.wind.mean(float(z)) if launch.wind is not None else (0.0, 0.0, 0.0) for z in tr.z[since]]
        w = np.array(wind, dtype=float).reshape(-1, 3)
        air = np.sqrt((tr.vx[since] - w[:, 0]) ** 2 + (tr.vy[since] - w[:, 1]) ** 2 + (tr.vz[since] - w[:, 2]) ** 2)
        rho, sound, _ = launch.atmosphere.fast_array(tr.z[since])
        mach = air / sound
        if len(mach) == 0 or mach.max() <= 1.0:   # (a leading edge is subsonic only past Mach 1)
            continue
        try:
            at_mach, at_q = peaks(rocket, tr.t[since] - p.ignition, mach, air, tr.z[since], 0.5 * rho * air ** 2)
        except ValueError:   # the CP there not covered: the flight's own words say so
            continue
        who = "the stack's first burn" if k == 0 else f"the {p.stage or f'stage {len(phases) - k}'}'s burn"
        said += [f"{who}: {line}" for pt in ((at_mach,) if at_q.time == at_mach.time else (at_mach, at_q))
                 if (line := edge_bound_line(rocket, pt)) is not None]
    return said


def _with_upper_margins(phases, staged, launch, judged=()):
    """The staged flight, each upper stage's margin at its ignition said first (``upper_margin_warnings``, with
    analyze's rows ``judged``), and each configuration's flown to a separation past Mach 1 on a subsonic leading
    edge (``phase_edge_warnings``)."""
    import dataclasses
    said = upper_margin_warnings(phases, staged, launch, judged) + phase_edge_warnings(phases, staged, launch)
    if not said:
        return staged
    return dataclasses.replace(staged, flight=dataclasses.replace(staged.flight, warnings=(*said,
                                                                                         *staged.flight.warnings)))


def _with_recovery_findings(stack, staged, launch, eject: str | None = None):
    """The staged flight, its warnings first analyze's where the stack on the pad is too heavy for its lit motor
    (liftoff_weight, a high-power rocket's), an upper stage lights too slow or tipped too far
    (staging_K, in the ``launch``'s wind), its fins pass Mach 0.8 (fin_flutter), a recovery deploys too low to open
    and slow its stage before the ground (opening_height: the last upper stage's, and each spent stage's, naming
    it), the last stage lands too fast under it (descent_rate), still burns at its apogee (burnout), flies a delay
    its motor is not made with (ejection_delay), or its motor's charge fires before its apogee
    deployment (motor_charge; ``stack``: the whole rocket, whose class says whether that opening is a no-go; --eject
    apogee deploys at apogee whatever the design says, and the motor's own charge still fires, as single-stage fly
    says it)."""
    import dataclasses

    from ..checks import burning_at_apogee
    from ..checks.descent import opening_height
    from ..checks.ejection import delay_not_made
    from ..checks.margins import fin_flutter
    from ..checks.recovery import as_fly_says, recovery_sayings
    from ..checks.safety import high_power, liftoff_weight
    from ..checks.stages import upper_ignitions
    from ..flight.rail import site_dict
    from ..mass import at_time
    weight = liftoff_weight(stack, at_time(stack).mass)   # (the whole stack on the pad, its bottom motor lit)
    burning = burning_at_apogee(stack, staged.flight, staged)   # (analyze's burnout check: the last stage's)
    made = delay_not_made(staged.last.motor.motor, staged.flight.delay)   # (--delay 4 on a C6: single-stage fly's)
    spent = [opening_height(part, f, f"the spent {p.stage or p.name}'s")
             for p, part, (_, f, _) in zip(staged.phases, staged.spent_parts, staged.dropped)]
    fast = fin_flutter(staged.last, staged.flight.max_mach, staged.flight.max_speed)   # (the last stage's path)
    said = [as_fly_says(c) for c in (weight, *upper_ignitions(staged, launch.wind))
            if c is not None and c.status != "pass"]
    said += [f"{burning[1]} (analyze: no-go)"] if burning is not None else []
    said += [made[1] + (" (analyze: no-go)" if made[0] else "")] if made else []
    said += recovery_sayings(staged.last, staged.flight, high_power(stack, at_time(stack).mass),
                             "apogee" if eject == "apogee" else None, site_dict(launch.atmosphere)) + \
        [as_fly_says(c) for c in (*spent, fast) if c is not None and c.status != "pass"]
    if not said:
        return staged
    return dataclasses.replace(staged, flight=dataclasses.replace(staged.flight, warnings=(*said,
                                                                                         *staged.flight.warnings)))


def _per_stage_drag(path: Path, phases, drag_for, cds: dict):
    """The drag model of each flying vehicle: ``--cd K=`` is the measured C_D of stages 1…K flying together on
    stage K's motor (``phases[n − K]``); the others, and the spent stages falling alone, take ``drag_for``'s.
    A bare ``--cd`` is refused: the stack and the sustainer alone do not share a C_D."""
    from ..flight import drag as drag_mod
    n = len(phases)
    if 0 in cds:
        raise InputError(str(path), "--cd", f"the stack and the stages above do not share a C_D: give one per "
                                           f"stage ({_cd_example(n)}); one without takes the build-up")
    beyond = sorted(k for k in cds if k > n)
    if beyond:
        raise InputError(str(path), "--cd", f"stage {beyond[0]}: this design has {n} stages ({_cd_example(n)})")
    by_vehicle = {id(phases[n - k]): value for k, value in cds.items()}   # the vehicles by identity

    def drag(rocket):
        value = by_vehicle.get(id(rocket))
        return drag_mod.constant(rocket, value) if value is not None else drag_for(rocket)
    return drag


def _cd_example(n: int) -> str:
    """The ``--cd`` forms of an n-stage design, the stack's first."""
    forms = [f"--cd {k}=… for stages 1–{k} on stage {k}'s motor" for k in range(n, 1, -1)]
    return ", ".join(forms + ["--cd 1=… for stage 1 alone"])


def drag_text(cds: dict | None) -> str:
    """What drag the staged flight used, for its header."""
    measured = [f"C_D {v:g} for stage{'s 1–' if k > 1 else ' '}{k}"
                for k, v in sorted((cds or {}).items(), reverse=True)]
    return (f"measured {', '.join(measured)} (--cd), the build-up's for any other and the spent stages" if measured
            else "drag build-up")


def with_stack_findings(stack, launch, staged):
    """(the staged flight, its warnings first analyze's of the stack's own flight: a margin at rail exit below 0 or
    the rule's caliber, and in a wind its turn into it by the last stage's burnout (flight_path) and the margin at
    the angle of attack it reaches (margin_in_wind); that check, None in still air or for a model not assessed).
    The stack's flight to separation has no Flight, nor warnings, of its own: as a single-stage fly says them."""
    import dataclasses

    from ..analysis import analyze
    from ..checks.climb import path_at_burnout
    from ..checks.recovery import as_fly_says
    from ..checks.safety import off_the_field
    from ..checks.wind import in_wind, staged_wind_check, tilted
    from ..flight.rail import launch_in, rail_exit
    from ..flight.results import rail_exit_warnings
    from ..mass import at_time
    from ..studies.assess import Conditions, vehicle_for
    if stack.incomplete:
        return staged, None
    vehicle = vehicle_for(stack, Conditions(rail_length=launch.rail_length, atmosphere=launch.atmosphere))
    rail = rail_exit(stack, launch_in(launch.rail_length, vehicle), vehicle=vehicle)
    said = [w + " (analyze: no-go)" if w.startswith("UNSTABLE") else w
            for w in rail_exit_warnings(rail.margin_calibers, None, "staged flight")] if rail is not None else []
    check = None
    if in_wind(staged.flight) or tilted(launch):   # (off a tilted launcher its path droops in still air: analyze's)
        a = analyze(stack)
        check = staged_wind_check(a, staged, rail) if a.envelope is not None and in_wind(staged.flight) else None
        turned = path_at_burnout(staged.flight, staged.offset, staged.flight_stage or staged.flight_name)
        said += [as_fly_says(c) for c in (check, *turned) if c is not None and c.status != "pass"]
        off = off_the_field(stack, at_time(stack).mass, staged.flight)   # (analyze's launch_site warning)
        said += [off] if off else []
    if not said:
        return staged, check
    flight = dataclasses.replace(staged.flight, warnings=(*said, *staged.flight.warnings))
    return dataclasses.replace(staged, flight=flight), check


def stack_notes(staged) -> list[str]:
    """The stack's own warnings (its flight to separation has no Flight, nor warnings, of its own): a rail exit
    below the guideline."""
    from ..flight.results import rail_exit_warnings
    return rail_exit_warnings(None, staged.phases[0].rail_exit_speed if staged.phases else None)


def _lit_words(lit) -> str:
    """Where the stage above lights (``flight.lighting.Lit``), after "the stage above lights at"."""
    if lit.landed is not None:
        return f"{lit.time:.2f} s on the ground, {lit.time - lit.landed:.1f} s after it came down unlit"
    how = (f"coming down {lit.time - lit.peak[0]:.2f} s past the peak of its coast ({lit.peak[1]:.0f} m at "
           f"{lit.peak[0]:.2f} s)" if lit.peak is not None else f"{lit.tilt:.0f}° from the vertical")
    return f"{lit.time:.2f} s, {lit.altitude:.0f} m, {lit.speed:.1f} m/s through the air, {how}"


def _maker_and(rocket, designation: str) -> str:
    """A phase's motor as sold and flown, its maker first ("Quest C6-0", "Estes C6-7": the delay chosen, or a
    booster's C6-0 and a sustainer's C6-7 both read "Estes C6"); the designation alone where its Rocket or maker is
    not known. An adjustable delay drilled shorter is said in the sustainer's own line."""
    mount = rocket.motor if rocket is not None else None
    if mount is None:
        return designation
    name = mount.sold_name if mount.motor.designation == designation and mount.motor.adjustable is None \
        else designation
    return f"{mount.motor.manufacturer} {name}" if mount.motor.manufacturer else name


# What single-stage fly gives that a staged flight does not (README "What it reports")
NOT_WORKED_OUT = "weathercocking and dynamic stability are not worked out for a staged flight"


def render(path: Path, stack, launch, staged, plot_path=None, cds=None, in_wind=None) -> str:
    from ..flight.rail import RAIL_SPEED_GUIDELINE
    from ..sided import sided
    f, t0 = staged.flight, staged.offset
    lines = [f"{stack.name}  ({path})  staged flight, {len(staged.phases) + 1} stages",
             *([f"  {printable(stack.configuration_words, 400)}"] if stack.configuration_words else []),
             f"  rail {launch.rail_length:.2f} m at {math.degrees(launch.angle):.3g}° from vertical; "
             f"{launch.wind.describe()}; {drag_text(cds)}; method rigid", ""]
    from ..flight.lighting import lighting
    from ..flight.vehicle import rail_unguided
    for k, p in enumerate(staged.phases):
        burning = stack if k == 0 else staged.phases[k - 1].upper   # (the configuration lit above the one before)
        lines.append(f"  {p.name}: motor {_maker_and(burning, p.motor)} ignites at {p.ignition:.2f} s")
        if p.rail_exit_speed is not None:
            ok = p.rail_exit_speed >= RAIL_SPEED_GUIDELINE
            shown = sided(p.rail_exit_speed, RAIL_SPEED_GUIDELINE, 1, "at_least")
            lines.append(f"    rail exit {shown} m/s ({RAIL_SPEED_GUIDELINE:g} m/s guideline: {'ok' if ok else 'LOW'})"
                         + (f"; {unguided}" if (unguided := rail_unguided(stack, launch.rail_length)) else ""))
        if p.alpha_rail_exit is not None:   # the stack leaves the rail as one rocket (single-stage fly's row)
            lines.append(f"    angle of attack {math.degrees(p.alpha_rail_exit):.1f}° at rail exit ({NOT_WORKED_OUT})")
        if p.burnout is not None:
            lines.append(f"    burnout {p.burnout.time:.2f} s, {p.burnout.altitude:.0f} m, {p.burnout.speed:.1f} m/s")
        s = p.separation
        lines.append(f"    separation {s.time:.2f} s, {s.altitude:.0f} m, {s.speed:.1f} m/s")
        lines.append(f"    the stage above lights at {_lit_words(lighting(staged, k, launch.wind))}")   # (staging_N's)
    drilled = staged.last.motor.drilled_from if staged.last is not None and staged.last.motor is not None else None
    lines.append(f"  {staged.flight_name}: motor {_maker_and(staged.last, staged.flight_motor)}, "
                 + (f"delay {f.delay:g} s (drilled from {drilled:g} s), " if drilled and f.delay is not None else "")
                 + f"ignites at {t0:.2f} s")
    if f.burnout is not None:
        lines.append(f"    burnout {f.burnout.time + t0:.2f} s, {f.burnout.altitude:.0f} m, {f.burnout.speed:.1f} m/s")
    elif f.landing.time < 0:   # it came down before its motor lit (staging_N fails it: said under the warnings)
        lines.append(f"    burnout none: it came back to the ground unlit at {f.landing.time + t0:.2f} s")
    else:   # (analyze's burnout check fails it: said under the warnings)
        lines.append("    burnout none: its motor still burns at its apogee")
    lines.append(f"    max speed {f.max_speed:.1f} m/s, Mach {f.max_mach:.2f}")
    lines.append(f"    apogee {f.apogee.altitude:.0f} m ({f.apogee.altitude / 0.3048:.0f} ft) "
                 f"at {f.apogee.time + t0:.2f} s")
    from .fly import coasted_words   # (the apogee the ejection warning times it against, as single-stage fly's)
    if (coasted := coasted_words(f, t0)) is not None:
        lines.append(f"      had it coasted {coasted}")
    if f.ejection is not None:   # the charge, and the opening its device's deployment delay later (fly's rows)
        from ..flight.ejection import charge_event, first_delay
        from ..flight.results import through_air
        after = first_delay(staged.last) if staged.last is not None else 0.0
        charge = charge_event(staged.last, f) if after > 0 else None
        if charge is not None:
            lines.append(f"    ejection (charge) {charge.time + t0:.2f} s, {charge.altitude:.0f} m, "
                         f"{charge.speed:.1f} m/s")
        lines.append(f"    {'deployment' if after > 0 else 'ejection'} {f.ejection.time + t0:.2f} s, "
                     f"{f.ejection.altitude:.0f} m, {f.deployment_speed:.1f} m/s"
                     + (f" through the air ({f.ejection.speed:.1f} m/s over the ground)" if through_air(f.wind) else "")
                     + (f" (the device's {after:g} s deployment delay after {'it' if charge else 'apogee'})"
                        if after > 0 else ""))
    if f.main_deployment is not None:
        m = f.main_deployment
        lines.append(f"    main opens {m.time + t0:.2f} s, {m.altitude:.0f} m, falling at {f.drogue_rate:.1f} m/s")
    towards = f" towards {units.compass_text(f.landing.bearing)}" if f.landing.distance >= 1 else ""
    # (its descent rate, as fly's single-stage "descent rate": the JSON's landing.speed adds the drift's)
    from ..checks.descent import landing_text   # (beside descent_rate's limits, as analyze says it)
    lines.append(f"    landing {f.landing.time + t0:.2f} s, descending at {landing_text(f.descent_rate)} m/s, "
                 f"{f.landing.distance:.0f} m from the pad{towards}")
    if in_wind is not None:   # the margins of the stages' analyses are at α 0: in the wind the CP moves forward
        from .fly import checked_value
        lines.append(f"  margin in the wind: {checked_value(in_wind)}")
    parts = staged.spent_parts or (None,) * len(staged.phases)
    for p, (_, d, off), how, part in zip(staged.phases, staged.dropped, staged.descents, parts):   # how it lands
        lines.append(f"  {p.stage} (spent, on its own from {p.separation.time:.2f} s)")
        lines.append(f"    {spent_stage.climb(d, how, off)}")
        lines.append(f"    {spent_stage.descent(d, how, off, part)}")
    notes = warnings(staged)
    lines += ([""] + [f"  warning: {w}" for w in notes]) if notes else []   # (single-stage fly's)
    # an unstable stack or upper stage on top, as single-stage fly's banner: the figures below assume it flies
    tumbled = f.dynamics.tumbled if f.dynamics is not None else None   # the last upper stage's (flight/rigid.py)
    lines[1:1] = [f"  *** {staged.flight_name if w == tumbled else staged.phases[0].name}: {w} ***"
                  for w in notes if w == tumbled or w.startswith("UNSTABLE")]
    return "\n".join(lines)


def warnings(staged) -> list[str]:
    """The staged flight's warnings, each once, as ``fly`` prints them (``render``) and ``--json`` gives them
    (``flight.warnings``): the stack's own, the last upper stage's flight's, then each spent stage's safety notes."""
    notes = stack_notes(staged) + list(staged.flight.warnings)
    parts = staged.spent_parts or (None,) * len(staged.phases)
    for p, (_, d, _), how, part in zip(staged.phases, staged.dropped, staged.descents, parts):
        notes += [f"the spent {p.stage}: {w}" for w in spent_stage.safety_notes(d, how, part)]
    return list(dict.fromkeys(notes))


def as_json(path: Path, stack, launch, staged, plot_path=None, cds=None, in_wind=None, notes=()) -> str:
    """``notes``: the launch's note lines (an .ork's saved simulation flown from another rod, site or air)."""
    from ..analysis import configuration_dict
    return to_json({"name": stack.name, "source": str(path), "staged": True, "plot": plot_path,
                    "motor_configuration": configuration_dict(stack),
                    "conditions": {"rail_length": launch.rail_length, "rail_angle_deg": math.degrees(launch.angle),
                                   "wind": launch.wind.to_dict(),
                                   # measured C_D by stage number (the stages 1…K flying on stage K's motor)
                                   "cd_by_stage": {str(k): v for k, v in sorted((cds or {}).items())}},
                    "flight": {"apogee_altitude": staged.apogee, **staged.summary(), "warnings": warnings(staged),
                               "not_worked_out": NOT_WORKED_OUT},
                    "margin_in_wind": None if in_wind is None else in_wind.to_dict(), "notes": list(notes)})
