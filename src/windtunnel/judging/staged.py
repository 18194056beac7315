"""A staged design (.ork or [[stage]]) flown staged: its boost, its upper stages, their margins and findings
(fly's, and analyze's checks of it)."""
from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from ..motor_choice import by_stage, stage_motors
from .load import resolve_design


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
        from .day import plugged_motor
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
    from .day import delay_beside_motor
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

    from .day import charge_for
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

