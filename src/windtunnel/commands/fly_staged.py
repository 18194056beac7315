"""``windtunnel fly`` on a multi-stage OpenRocket design: the staged flight (flight/staging.py), phase by phase."""
from __future__ import annotations

import math
from pathlib import Path

from .. import units
from ..errors import printable
from ..present import spent_stage
from .common import to_json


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
