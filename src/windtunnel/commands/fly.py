"""``windtunnel fly``: the trajectory with drag, ejection and recovery, beside the memo's hand method."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import click
from click.core import ParameterSource

from .. import limits, units
from ..errors import InputError, printable
from ..fly_findings import (broken_rules, turning_most_flown, with_findings, with_launch_rules, with_read_warnings,
                            with_swept_wedges)
from ..option_rules import CHOICES, SPANS
from ..refusals import no_design_cg
from ..judging.day import (DAY_OPTIONS, _conditions, charge_for, day_launch, delay_beside_motor, plugged_motor,
                           rail_length, site_given)
from ..judging.load import load_input, refused, resolve_design, said_weighed
from ..typed_lengths import balance_point
from .common import (Seconds, Tilt, as_it_is, check_outputs, check_plot_format, input_files, input_options,
                     needs_a_body, stage_drag_coefficients, to_json)


def day_options(command):
    """fly's, analyze's and report's --angle, --wind-from, --wind-profile, --wind-height, --turbulence and --seed
    (one definition, read by ``day_launch``: the day a command's checks judge is the one fly flies)."""
    options = [
        click.option("--angle", type=Tilt(0, 60), help="Rail angle from the vertical, degrees [default: the "
                     "design's [launch] rail_angle, else 0]."),
        click.option("--wind-from", "wind_from_text", metavar="DEG",
                     help="Where the wind blows from, degrees clockwise from north or a compass point (W, NNE) "
                          "[default: the design's [launch] wind_from, else 270, a westerly]. The rail leans into it."),
        click.option("--wind-profile", type=click.Choice(["power", "log", "uniform"], case_sensitive=False),
                     help="Wind against height: power law (1/7), logarithmic (z0 3 cm) or uniform [default: the "
                          "design's [launch] wind_profile, else power]."),
        click.option("--wind-height", "wind_height_text", metavar="LENGTH",
                     help='Height the wind speed is measured at, e.g. "2 m" for a handheld meter (a bare number is '
                          "in the design's length unit) [default: the design's [launch] wind_height, else 10 m, the "
                          "standard anemometer]."),
        click.option("--turbulence", "turbulence_text", metavar="PCT",
                     help='Gust intensity σ/U, e.g. "10%" [default: the design\'s [launch] turbulence, else none].'),
        click.option("--seed", type=click.IntRange(**SPANS["seed"].click),
                     help="Seed of the gusts: the same seed, the same flight "
                     "[default: the design's [launch] seed, else 1]."),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def site_options(command):
    """fly's, analyze's and report's --site-altitude and --temperature (one definition)."""
    command = click.option("--temperature", metavar="TEMP",
                           help='Ground temperature at the site, e.g. "30 C", "86 F" [default: the design\'s '
                                "[launch] temperature, else the standard day].")(command)
    return click.option("--site-altitude", "site_text", metavar="LENGTH",
                        help='Launch site above sea level, e.g. "1400 m" or "4600 ft" (a bare number only in a metre '
                             "or foot design, in its unit) [default: the design's [launch] site_altitude, else sea "
                             "level].")(command)


def design_site(path, site_text: str | None, temperature: str | None):
    """The air a design is launched in: --site-altitude and --temperature over its file's ``[launch]``
    site_altitude and temperature (as fly takes them), else the standard day at sea level."""
    from ..flight.rail import site_air
    return site_air(_conditions(path, site_given(site_text, temperature)))


def _with_motor(rocket, spec: str, delay: float | None):
    """The rocket with another motor: a bundled designation ("D12-5") or a RASP .eng file. A --delay beside a
    --motor naming another delay is two values for one thing, refused as a design's [motor] table refuses them."""
    from ..motor_choice import motor_from_spec, with_motor
    motor, spec_delay = motor_from_spec(spec)
    delay, drilled_from = delay_beside_motor(spec, motor, spec_delay, delay)
    from ..inputs.motors import made_with, made_with_said
    if (own := made_with(motor, delay)) is not None:   # "--motor B6 --delay 0" is the booster "B6-0"
        motor = dataclasses.replace(own, chosen=made_with_said(motor, own, delay, "--delay's"))
    rocket = with_motor(rocket, motor, delay)
    return dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, drilled_from=drilled_from)) \
        if drilled_from is not None else rocket


class DelayOrPlugged(Seconds):
    """--delay: a time (``Seconds``), or "P" / "plugged": flown with no ejection charge (inputs/delay_beside.py)."""

    def convert(self, value, param, ctx):
        from ..inputs.delay_beside import PLUGGED, plugged_word
        if plugged_word(value):
            return PLUGGED
        if isinstance(value, str):   # neither: the one word it takes besides a time said too
            try:
                units.parse(value, "time", "s")
            except units.UnitError as exc:
                self.fail(f"{exc}, or P for a plugged motor (no ejection charge)", param, ctx)
        return super().convert(value, param, ctx)


@click.command("fly")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("--motor", "motor_spec", multiple=True, metavar="[STAGE=]MOTOR",
              help='Fly this motor instead: "C6-5", a .eng/.rse file, or FILE:DESIGNATION; a staged design takes one '
                   'per stage, numbered from the top: --motor 1=C6-7 --motor 2=C6-0.')
@click.option("--delay", type=DelayOrPlugged(*limits.RANGES["delay"].bounds), metavar="S",
              help='Ejection delay after burnout, e.g. "5 s" (a bare number is in seconds), or P: plugged, no charge '
                   "(a reload's plugged forward closure) [default: the design's, else the motor's best].")
@click.option("--eject", type=click.Choice(list(CHOICES["eject"]), case_sensitive=False),
              help="When the recovery deploys: the motor's delay charge, at apogee (plugged motor with "
                   "electronic deployment), or never [default: the recovery's own deployment event "
                   "(OpenRocket's, or deploy = \"apogee\" in [recovery]), else the delay].")
@click.option("--cg", "cg_text", metavar="X", help='Mesh: the measured balance point from the nose tip, motor in, '
              'e.g. "221 mm" (a bare number is in the mesh\'s length unit): the mesh\'s own mass is placed so the '
              'rocket balances there.')
@click.option("--rail", "rail_text", metavar="LENGTH",
              help='Launch rail or rod length [default: the design\'s [launch] rail_length, else 1 m], e.g. "36 in" '
                   '(a bare number is in the design\'s '
                   'length unit).')
@click.option("--wind", "wind_text", metavar="SPEED",
              help='Mean wind at the reference height, e.g. "5 m/s", "12 mph", "10 kn" (a bare number is m/s; above '
                   '20 mph it needs its unit) [default: the design\'s [launch] wind, else still air].')
@day_options
@site_options
@click.option("--cd", "cd_specs", multiple=True, metavar="[STAGE=]CD", help="A measured drag coefficient to use "
              "instead of the build-up (on the body cross-section); a staged design takes one per stage, numbered "
              "from the top like --motor: --cd 2=0.62 for stages 1–2 on stage 2's motor, --cd 1=0.48 for stage 1 "
              "alone (a stage without one takes the build-up).")
@click.option("--finish", type=click.Choice(["rough", "unfinished", "regular", "smooth", "polished"],
                                           case_sensitive=False),
              help="Surface finish (skin-friction roughness) [default: the design's finish, else regular].")
@click.option("--fin-section", type=click.Choice(["square", "rounded", "airfoil", "wedge"], case_sensitive=False),
              help="Fin edge profile (leading- and trailing-edge drag; wedge: sharp edges, a thin wing's wave drag "
              "past Mach 1) [default: the design's, else rounded].")
@click.option("--method", type=click.Choice(list(CHOICES["method"]), case_sensitive=False), default="rigid",
              show_default=True,
              help="rigid: pitch and yaw in the wind; point: a point mass whose nose follows its path, in "
                   "still air; memo: the memo's fixed-step recipe (eqs. 29–35).")
@click.option("--dt", type=Seconds(**SPANS["flight_dt"].click), default=0.005, show_default=True,
              help="Time step of --method memo, s.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (SI units).")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False), metavar="FILE.png",
              help="Write altitude, speed and the signed acceleration along the axis against time to "
                   "landing, the events marked, and the flight path.")
@click.option("--all-configs", is_flag=True, help="OpenRocket: fly every motor configuration (a "
              "multi-stage one staged) and tabulate them.")
@input_options
def command(design, motor_spec, delay, eject, cg_text, rail_text, wind_text, site_text, temperature, cd_specs, finish,
            fin_section, method, dt, as_json, plot_path, all_configs, **inputs):
    """Fly DESIGN (.toml, .stl or .ork; default: the bundled Alpha-like example)."""
    from ..flight import drag as drag_mod
    from ..flight.memo import hand_method
    from ..flight.trajectory import fly

    check_plot_format(plot_path)
    plugged, delay = delay == "P", (None if delay == "P" else delay)   # --delay P: no charge (plugged_motor)
    if plugged and all_configs:
        raise InputError("", "--delay", "P flies one motor plugged: give its configuration (--config N)")
    if method != "memo" and click.get_current_context().get_parameter_source("dt") != ParameterSource.DEFAULT:
        raise InputError("", "--dt", f"is the time step of --method memo's fixed-step recipe; the {method} method "
                                     "chooses its own steps: add --method memo, or leave --dt out")

    day = {k: inputs.pop(k) for k in DAY_OPTIONS}

    def launch_for(path: Path, rocket):   # a bare --rail or --wind-height is in the design's length unit
        rail = rail_length(rail_text, rocket.length_unit, rocket.length) if rail_text is not None else None
        return day_launch(path, rocket, rail, wind_text, site_text, temperature, **day)

    cds = stage_drag_coefficients(cd_specs)

    def build_up(r):
        return drag_mod.build(r, finish, fin_section)

    def drag_for(r):   # the one --cd of a flight flown as one rocket, else the build-up
        return drag_mod.constant(r, cds[0]) if 0 in cds else build_up(r)
    if all_configs:
        if cg_text is not None:   # an OpenRocket design's configurations: their CG is their parts'
            no_design_cg(design)
        whole = load_input(design, **inputs)[1]   # (an OpenRocket design's, in mm)
        launch = launch_for(Path(design or ""), whole)
        if motor_spec or plot_path:
            raise InputError("", "--all-configs", "flies each configuration's own motor; leave out --motor and --plot")
        if set(cds) - {0}:
            raise InputError("", "--cd", "STAGE=CD is for one staged flight (--config N); --all-configs takes one "
                                         "--cd CD, for its configurations flown as one rocket")
        from .configs import fly_all

        def fly_one(r):   # with the warnings fly --config N gives of it
            def fly_at(roll=None):
                return fly(r, launch, drag=drag_for(r), eject=eject, delay=delay, method=method, dt=dt, roll=roll)
            flight = fly_at()
            said = with_findings(r, launch, flight, eject, turning_most_flown(r, launch, flight, fly_at))[0]
            return with_swept_wedges(r, fin_section, said)

        def fly_stack(number):
            from .fly_staged import with_stack_findings
            from ..judging.staged import fly_staged_design
            stack, staged = fly_staged_design(design, {**inputs, "config": str(number)}, None, launch, build_up,
                                              eject, delay, method, judged=True)[1:]
            staged = with_stack_findings(stack, launch, staged)[0]
            return dataclasses.replace(staged, flight=with_read_warnings(stack, staged.flight))
        def notes(path, number):   # as fly --config N notes them: its OpenRocket run's rod, site or air
            return _launch_said(path, rail_text, site_text, str(number), launch, day["angle"], temperature)
        click.echo(fly_all(design, inputs, fly_one, as_json, fly_stack, cd_given=bool(cds),
                           rail=launch.rail_length, notes=notes))
        if not as_json:   # the day's wind and tilt, as every configuration flies them
            for said in broken_rules(whole, launch):
                click.echo(f"  warning: {said}")
        return
    if any(not spec.strip() for spec in motor_spec):
        raise InputError("", "--motor", 'is empty (give a motor such as "D12-5" or a .eng file)')
    from ..judging.staged import is_staged
    design = str(resolve_design(design))   # once: the bundled example is announced once
    if is_staged(design, inputs):
        if cg_text is not None:
            no_design_cg(design)
        from ..judging.staged import fly_staged_design
        from . import fly_staged as staged_cmd
        path = Path(design)
        launch = launch_for(path, load_input(design, **inputs)[1])   # (the whole stack on the rail)
        stack, staged = fly_staged_design(design, inputs, motor_spec, launch, build_up, eject, delay,
                                          method, cds, plugged, judged=True)[1:]
        staged, in_wind = staged_cmd.with_stack_findings(stack, launch, staged)
        staged = dataclasses.replace(staged, flight=with_swept_wedges(
            stack, fin_section, with_launch_rules(stack, launch, with_read_warnings(stack, staged.flight))))
        check_outputs(input_files(path, stack), plot=plot_path)
        if plot_path:
            from ..present.staged_plot import plot_staged
            plot_staged(staged, plot_path, title=f"{stack.name}: staged flight, {staged.motors_fired}")
        if as_json:   # (its launch notes, as the text's note lines say them)
            click.echo(staged_cmd.as_json(path, stack, launch, staged, plot_path, cds, in_wind, _launch_said(
                path, rail_text, site_text, inputs.get("config"), launch, day["angle"], temperature,
                wind_text is None)))
        else:
            click.echo(staged_cmd.render(path, stack, launch, staged, plot_path, cds, in_wind))
        if not as_json:
            _launch_notes(path, rail_text, site_text, inputs, launch, day["angle"], temperature, wind_text is None)
        if plot_path and not as_json:
            click.echo(f"  plot written to {plot_path}")
        return
    path, rocket = load_input(design, **inputs)
    needs_a_body(path, rocket, "fly")
    why = (f"with --stage {inputs['stage']} its stages fly as one rocket on the lowest one's motor"
           if inputs.get("stage") else "this one flies as one")
    if any("=" in spec for spec in motor_spec):
        raise InputError(str(path), "--motor", f"STAGE=MOTOR is for a staged flight; {why}: give one --motor MOTOR")
    if len(motor_spec) > 1:   # (no STAGE= typed: say what several mean, not the form no one used)
        times = "twice" if len(motor_spec) == 2 else f"{len(motor_spec)} times"
        shown = ", ".join(f"'{m}'" for m in motor_spec[:-1]) + f" and '{motor_spec[-1]}'"
        one = why if inputs.get("stage") else "a rocket of one stage flies one motor"
        raise InputError(str(path), "--motor", f"given {times}, {shown}: {one}; give one --motor MOTOR (several are "
                                               "for a staged design, one a stage: --motor STAGE=MOTOR)")
    if set(cds) - {0}:
        raise InputError(str(path), "--cd", f"STAGE=CD is for a staged flight; {why}: give one --cd CD")
    if motor_spec:
        rocket = said_weighed(_with_motor(rocket, motor_spec[0], delay), inputs.get("mass_text"), rocket)
    elif delay is not None:
        charge_for(path, rocket, delay)
    if plugged:
        rocket = plugged_motor(path, rocket, motor_spec[0] if motor_spec else None)
    check_outputs(input_files(path, rocket, inputs.get("extras")), plot=plot_path)
    from ..refusals import no_flight
    refused(path, no_flight(rocket))   # no motor, its mass or a part missing: no flight of the rocket
    if cg_text is not None:
        rocket = balanced(path, rocket, cg_text)
    launch = launch_for(path, rocket)
    drag = drag_for(rocket)
    def fly_at(roll=None):
        return fly(rocket, launch, drag=drag, eject=eject, delay=delay, method=method, dt=dt, roll=roll)
    try:
        flight = fly_at()
        turned = turning_most_flown(rocket, launch, flight, fly_at)
    except ValueError as exc:
        raise InputError(str(path), "flight", str(exc)) from None
    flight, in_wind = with_findings(rocket, launch, flight, eject, turned)
    flight = with_swept_wedges(rocket, fin_section, flight)
    from ..flight.ejection import as_flown
    hand = hand_method(as_flown(rocket, flight), launch, None if eject == "apogee" else flight.delay)
    if plot_path:
        from ..present.flight_plots import plot_flight
        verdict = flight.dynamics.tumbled.split(":")[0] if flight.dynamics and flight.dynamics.tumbled else ""
        from ..flight.ejection import charge_event, first_delay
        # the device's opening and the motor's charge before it, named as fly's rows name them
        plot_flight(flight, plot_path, title=f"{rocket.name}: {rocket.motor.motor.manufacturer} "
                                             f"{rocket.motor.motor.designation}"
                                             + (f" — {verdict}: not a flight to expect" if verdict else ""),
                    opening="deployment" if first_delay(rocket) > 0 else "ejection",
                    charge=flight.charge if flight.opens_nothing else charge_event(rocket, flight))
    if as_json:
        notes = _launch_said(path, rail_text, site_text, inputs.get("config"), launch, day["angle"], temperature,
                             wind_text is None)
        click.echo(to_json({**_json(rocket, launch, drag, flight, hand, plot_path, in_wind), "notes": notes}))
    else:
        click.echo(render(rocket, launch, drag, flight, hand, in_wind, turned))
        _launch_notes(path, rail_text, site_text, inputs, launch, day["angle"], temperature, wind_text is None)
        if plot_path:
            click.echo(f"  plot written to {plot_path}")


def _launch_notes(path, rail_text, site_text, inputs, launch, angle=None, temperature=None, still=False) -> None:
    """An .ork flown from the default rail, tilt, site or air where its OpenRocket simulation had another: said.
    ``angle``, ``temperature``: --angle and --temperature as given (None: not given); ``still``: no --wind given."""
    for note in _launch_said(path, rail_text, site_text, inputs.get("config"), launch, angle, temperature, still):
        click.echo(f"  note: {note}")


def _launch_said(path, rail_text, site_text, config, launch, angle=None, temperature=None, still=False) -> list[str]:
    """Those sentences (common.ork_launch_notes) of configuration ``config`` (None: the one flown), and, ``still``
    (no --wind given), the wind its saved simulation flew in where this flight is in still air: the pods' C6 flew
    "still air" with no word of its 2.24 m/s, where analyze judges it NO-GO there (saved_wind.py)."""
    from ..judging.ork_notes import ork_launch_notes
    from ..saved_wind import options_text, saved_wind, whose
    said = ork_launch_notes(path, config, launch.rail_length if rail_text is None else None,
                            launch.atmosphere.site_altitude if site_text is None else None,
                            None if angle is not None else math.degrees(launch.angle),
                            launch.atmosphere.state(0.0).temperature if temperature is None else None,
                            launch.rail_length if rail_text is not None else None)
    saved = saved_wind(path, config, still and launch.wind.calm, None)
    if saved is not None:
        air = f"{saved[0]:.3g} m/s" + (f", turbulence {100 * saved[1]:.0f} %" if saved[1] > 0 else "")
        said.append(f"{whose(path, config)} flew in wind ({air}); here still air "
                    f"({options_text(*saved)} for OpenRocket's; analyze judges it in that wind)")
    return said


def coasted_words(flight, offset: float = 0.0) -> str | None:
    """Where the climb had peaked with nothing deployed, where an early ejection cut it (the ballistic apogee that
    the "ejection … before apogee" warning times it against), or None: single-stage and staged fly say it alike
    (``offset``: a staged flight's last stage's ignition, its times from launch)."""
    peak = flight.coast_apogee
    if peak is None or abs(peak.time - flight.apogee.time) <= 0.05:
        return None
    return f"{peak.altitude:.0f} m at {peak.time + offset:.2f} s (the early ejection cut the climb)"


def _cg_word(rocket) -> str:
    """The CG's label beside a margin: "CG assumed" where the build is only assumed (the CG not known)."""
    return "CG assumed" if rocket.assumed_cg is not None else "CG"


def _cal(rocket, margin: float) -> str:
    """A margin as fly shows it: none for a model the analysis cannot assess (Rocket.incomplete), as analyze."""
    return "not assessed, incomplete" if rocket.incomplete else f"{margin:.2f} cal"


def _at(x_si: float, unit: str) -> str:
    """A CG or CP from the nose tip with analyze's digits: "183.0 mm", not :.4g's "183 mm" beside "223.3 mm"."""
    from ..present.drawing import units_text
    return units_text(x_si, unit, si=True)


def _json(rocket, launch, drag, flight, hand, plot_path, in_wind=None) -> dict:
    from ..analysis import configuration_dict
    from ..flight.rail import site_dict
    m = rocket.motor.motor
    summary = flight.summary()   # (its "charge": the motor's charge where the device opens after it)
    _stability_margins(rocket, flight, summary)
    if rocket.incomplete:   # no margin of what the model cannot assess (docs/json.md), as analyze --json
        from ..analysis import no_margins, null_keys
        no_margins(summary)
        if rocket.assumed_cg is not None:   # no dynamics judged at a CG not known (a mesh's assumed build)
            null_keys(summary, ("regime",))
    return {
        "name": rocket.name, "source": rocket.source, "incomplete": list(rocket.incomplete),
        "motor_configuration": configuration_dict(rocket),
        "motor": {"designation": m.designation, "manufacturer": m.manufacturer, "class": m.certified_class,
                  "total_impulse": m.total_impulse, "burn_time": m.burn_time, "average_thrust": m.average_thrust,
                  "delays": list(m.delays)},
        "conditions": {"rail_length": launch.rail_length, "rail_angle_deg": math.degrees(launch.angle),
                       "rail_bearing_deg": launch.rail_bearing, "wind": launch.wind.to_dict(),
                       **site_dict(launch.atmosphere),
                       "drag": "measured" if drag.finish == "measured" else "build-up",
                       "finish": drag.finish, "fin_section": drag.fin_section},
        "flight": summary, "hand_method": hand.to_dict(), "plot": plot_path,
        "margin_in_wind": None if in_wind is None else in_wind.to_dict(),
    }


def _stability_margins(rocket, flight, summary: dict) -> None:
    """Beside each dynamic-stability row's ``regime`` (ζ's word alone), the margin its C1 rests on, at α 0 and at
    the α flown there, as the terminal's word weighs them: a 0.14 cal row read ``"well_behaved"`` with no number
    of it, where the terminal said "damped well, but a low margin". In place; nulled with every margin where the
    model is incomplete (``_json``)."""
    rows = summary.get("dynamic_stability") or {}
    if flight.dynamics is None or not rows:
        return
    flown = _margins_flown(rocket, flight) if rocket.assumed_cg is None else {}
    for st in flight.dynamics.stability:
        row = rows.get(("at_" if st.name == "max_speed" else "") + st.name)
        if row is not None:
            alpha, at_alpha = flown.get(st.name, (None, None))
            row.update(margin_cal=(st.cp - st.cg) / rocket.reference_diameter, margin_at_alpha_cal=at_alpha,
                       alpha_deg=None if alpha is None else math.degrees(alpha))


def _air(launch, method: str) -> str:
    """The air flown in: the wind, or still air for the point mass and the memo's steps (which fly no wind)."""
    if method == "rigid" or launch.wind.calm:
        return launch.wind.describe()
    return f"still air: the {method} method flies no wind (the {launch.wind.describe()} needs --method rigid)"


def balanced(path, rocket, cg_text: str, user: str = "fly flies"):
    """The mesh's rocket balanced at the measured --cg (its own mass placed so, inputs/mesh/construction.py).
    A design's CG comes from its parts, each where the file puts it: there is no one mass to move (``user``: the
    command refusing it, as ``no_design_cg`` says it)."""
    if rocket.mesh is None:
        no_design_cg(path, user)
    from ..inputs.mesh.construction import balanced_at
    return balanced_at(rocket, balance_point(cg_text, "--cg", rocket), str(path))


def _in_wind_rows(row, in_wind) -> None:
    """The margin at the α the flight reached (analyze's margin_in_wind); in turbulence that flight's alone (one draw
    of the gusts, its seed said on the row above) and the margin at the stated gust beside it (checks._at_gust),
    each with its own verdict."""
    gust = in_wind.gust
    if gust is None:
        row("  margin at that α", checked_value(in_wind))
        return
    from ..stability import Thresholds
    t, flown = Thresholds(), gust["flight"]

    def judged(m: float, status: str) -> str:
        return f"{m:.2f} cal" + ("" if status == "pass" else
                                 f" ({'FAIL' if status == 'fail' else 'LOW'}: {in_wind.limit} required)")
    m = flown["margin_cal"]
    row("  margin at that α", judged(m, "pass" if m >= t.stable else "fail"))   # (checks._in_wind_check's rule)
    margin = judged(gust["margin_cal"], gust["status"])
    row("  at stated gust", f"{gust['speed']:.1f} m/s at the rail's top ({gust['height']:.1f} m up, not one "
                            f"sample): α {gust['alpha_deg']:.1f}°, margin {margin}")


def _margins_flown(rocket, flight) -> dict:
    """Per dynamic-stability row's name, (α, the margin at that α) the flight had there: aero/alpha.py's CP at that
    α and the flight's Mach then, the row's own CG (checks.margin_at, as margin_in_wind weighs it); none of a model
    not assessed."""
    if rocket.incomplete or flight.alpha is None:
        return {}
    import numpy as np

    from ..analysis import analyze
    from ..checks.wind import margin_at
    a = analyze(rocket)
    if a.envelope is None:
        return {}
    return {st.name: margin_at(a, float(np.interp(st.time, flight.t, flight.alpha)), st.cg,
                               float(np.interp(st.time, flight.t, flight.mach)))
            for st in flight.dynamics.stability}


def checked_value(check) -> str:
    """A check's value as fly shows it, with its verdict where it does not pass: "0.30 cal (LOW: ≥ 1 cal required)"."""
    if check.status == "pass":
        return check.value
    return f"{check.value} ({'FAIL' if check.status == 'fail' else 'LOW'}: {check.limit} required)"


def _delay_flown(rocket, delay: float, first: bool = False) -> str:
    """"delay 10 s, ", and of an adjustable delay drilled down ("H128W-14A" with delay = 10) what it was; ``first``:
    the motor's own charge, ahead of the electronics' apogee event (``Flight.charge_first``)."""
    drilled = rocket.motor.drilled_from if rocket.motor is not None and rocket.motor.delay == delay else None
    return f"delay {delay:g} s" + (f" (drilled from {drilled:g} s)" if drilled is not None else "") + \
        (" (the motor's own charge, ahead of the electronics)" if first else "") + ", "


def over_ground(row, flight, event) -> None:
    """Under an opening's row (its speed through the air, what loads the canopy), in a wind its speed over the ground
    too: what OpenRocket's stored deployment velocity gives."""
    from ..flight.results import through_air
    if through_air(flight.wind):
        row("", f"through the air; {event.speed:.1f} m/s over the ground")


def render(rocket, launch, drag, flight, hand, in_wind=None, turned: tuple | None = None) -> str:
    from ..departure import no_burnout_said
    from ..flight.ejection import best_said, charge_event, first_delay, ideal_said, main_first, main_set_above
    from ..flight.memo import still_climbing
    from ..flight.vehicle import rail_short, rail_unguided
    from ..inputs.delays import motor_delays_text
    from ..stability import Thresholds
    m = rocket.motor.motor
    atm = launch.atmosphere
    f, h = flight, hand
    re = f.rail_exit
    lines = [f"{printable(rocket.name, 120)}  ({printable(rocket.source)})",
             # a part alone (Rocket.incomplete) flies as the part it is, not as the rocket it belongs to
             *([f"  incomplete — the flight of this model {as_it_is(rocket)}: "
                f"{printable('; '.join(rocket.incomplete), 400)}"] if rocket.incomplete else []),
             *([f"  *** {f.dynamics.tumbled} ***"] if f.dynamics and f.dynamics.tumbled else []),
             f"  motor {m.manufacturer} {m.designation} ({m.certified_class}, {m.total_impulse:.2f} N·s, "
             f"burn {m.burn_time:.2f} s, average {m.average_thrust:.1f} N, delays {motor_delays_text(m)})",
             *([f"  {printable(rocket.configuration_words, 400)}"] if rocket.configuration_words else []),
             f"  rail {launch.rail_length:.2f} m at {math.degrees(launch.angle):.3g}° from vertical; site "
             f"{atm.site_altitude:.0f} m, {atm.state(0.0).temperature - 273.15:.1f} °C; "
             + _drag_text(drag, rocket) + f"; method {f.method}",
             f"  {_air(launch, f.method)}"
             + (f"; rail leaning towards {launch.rail_bearing:g}°" if launch.angle else ""),
             "",
             f"  {'':<20}{'with drag (' + f.method + ')':<36}  memo hand method, no drag"]

    def row(label, numeric, memo=""):
        lines.append(f"  {label:<20}{numeric:<36}  {memo}".rstrip())   # a long number still apart from the memo's

    dyn = f.dynamics
    lu = rocket.length_unit
    if re:
        ok = "ok" if re.guideline_ok else "LOW"
        from ..flight.rail import RAIL_SPEED_GUIDELINE
        from ..sided import sided   # (14.998 m/s is no "15.0 m/s … LOW")
        row("rail exit", f"{sided(re.speed, RAIL_SPEED_GUIDELINE, 1, 'at_least')} m/s at {re.time:.2f} s "
                         f"({RAIL_SPEED_GUIDELINE:g} m/s guideline: {ok})")
        short = rail_short(rocket, launch.rail_length)
        if short:
            row("  rail too short", short)
        elif unguided := rail_unguided(rocket, launch.rail_length):
            row("  no guide", unguided)
        row("  margin there", f"{_cal(rocket, re.margin_calibers)} ({_cg_word(rocket)} {_at(re.cg, lu)}, "
                              f"CP {_at(re.cp, lu)})")
    if dyn:
        seed = (dyn.wind or {}).get("seed")   # (a turbulent wind's: one draw of its gusts)
        row("  angle of attack", f"{math.degrees(dyn.alpha_rail_exit):.1f}° at rail exit, "
                                 f"{math.degrees(dyn.alpha_max):.1f}° at most after it"
                                 + ("" if seed is None else f" (gust seed {seed}: one possible flight)"))
        if in_wind is not None:   # the margin above is at α 0: at this α the CP has moved forward
            _in_wind_rows(row, in_wind)
        turned, at_roll = turned or (f, "")   # the turn judged: at the roll turning it most (turning_most_flown)
        if not launch.wind.calm and f.burnout and re and f.burnout.time < re.time:   # no powered turn to judge
            row("weathercocking", f"none by burnout: it burns out on the rail at {f.burnout.time:.2f} s and "
                                  f"coasts off it unpowered at {re.time:.2f} s")
        elif not launch.wind.calm and f.burnout:
            turn = turned.dynamics
            into = "into" if turn.weathercock >= 0 else "away from"
            row("weathercocking", f"{abs(math.degrees(turn.weathercock)):.1f}° {into} the wind by burnout "
                                  f"{at_roll + ' ' if at_roll else ''}(path {math.degrees(turn.burnout_tilt):.1f}° "
                                  "from vertical)" + (", at the CG assumed" if rocket.assumed_cg is not None else ""))
    row("burnout", f"{f.burnout.speed:.1f} m/s, {f.burnout.altitude:.0f} m" if f.burnout else
        no_burnout_said(f, rocket.motor.motor), f"{h.burnout_speed:.1f} m/s, {h.burnout_altitude:.0f} m")
    row("max speed", f"{f.climb_max_speed:.1f} m/s, Mach {f.climb_max_mach:.2f}")   # the climb's (results.py)
    for label, p in (("  margin there", f.at_max_mach), ("max q", f.at_max_q)):   # CP at that Mach
        if p is not None:
            where = (f"{p.dynamic_pressure / 1e3:.1f} kPa at {p.time:.2f} s, Mach {p.mach:.2f}: "
                     if p.what == "max q" else "")
            row(label, f"{where}{_cal(rocket, p.margin_calibers)} ({_cg_word(rocket)} {_at(p.cg, lu)}, "
                       f"CP {_at(p.cp, lu)})")
    row("max acceleration", f"{f.max_acceleration:.0f} m/s² ({f.max_acceleration / 9.80665:.1f} g)")
    # a late ejection's fall outran the climb: what the deployment meets, not the climb (with nothing deployed
    # before landing, the impact row below says it)
    if f.fall is not None and f.ejection is not None:
        row("fall to ejection", f"{f.fall.speed:.1f} m/s at {f.fall.time:.2f} s, {f.fall.altitude:.0f} m "
                                f"({f.fall.time - (f.coast_apogee or f.apogee).time:.2f} s after apogee): faster "
                                "than the climb, what the deployment meets")
    where = f", {f.apogee.distance:.0f} m towards {units.compass_text(f.apogee.bearing)}" \
        if f.apogee.distance >= 1 else ""
    row("apogee", f"{f.apogee.altitude:.0f} m ({f.apogee.altitude / 0.3048:.0f} ft){where}",
        f"{h.apogee:.0f} m (eq. 18)")
    row("time to apogee", f"{f.apogee.time:.2f} s", f"{h.apogee_time:.2f} s")
    if (coasted := coasted_words(f)) is not None:
        row("  had it coasted", coasted)
    after = first_delay(rocket)   # an .ork's deploydelay: the device opens that long after its event
    if f.ejection and f.opens_nothing:   # a main alone flown as set: no ejection at apogee (analyze's ejection_delay)
        _nothing_at_apogee(row, rocket, f, f"{h.ejection_time:.2f} s, {h.ejection_altitude:.0f} m"
                           if h.ejection_time else "")
    elif f.ejection:
        err = f.ejection_error
        when = "after" if err >= 0 else "before"
        delay = _delay_flown(rocket, f.delay, f.charge_first) if f.delay is not None else \
            "the device's deployment delay: " if after > 0 else "at apogee, "
        memo = f"{h.ejection_time:.2f} s, {h.ejection_altitude:.0f} m" if h.ejection_time else ""
        charge = charge_event(rocket, f)
        if charge is not None:   # the motor's charge, then the opening: two events, each row one (as analyze says)
            early = charge.time - (f.coast_apogee or f.apogee).time
            row("ejection (charge)", f"{charge.time:.2f} s, {charge.altitude:.0f} m, {charge.speed:.1f} m/s", memo)
            row("", f"{delay}{abs(early):.2f} s {'after' if early >= 0 else 'before'} apogee")
            memo = "at the charge (no deployment delay)" if memo else ""   # the memo's parachute opens at once
            delay = f"the device's {after:g} s deployment delay after it: "
        row("deployment" if after > 0 else "ejection",
            f"{f.ejection.time:.2f} s, {f.ejection.altitude:.0f} m, {f.deployment_speed:.1f} m/s", memo)
        over_ground(row, f, f.ejection)
        climbing = h.ejection_vertical_speed if still_climbing(h) else None   # (the note below says why)
        row("", f"{delay}{abs(err):.2f} s {when} apogee",
            f"still climbing at {climbing:.0f} m/s (see the note)" if climbing is not None else "")
    if f.main_deployment:
        m_ev = f.main_deployment
        row("main opens", f"{m_ev.time:.2f} s, {m_ev.altitude:.0f} m, {m_ev.airspeed:.1f} m/s",
            f"{h.main_time:.2f} s, {h.main_altitude:.0f} m" if h.main_time is not None else "")
        over_ground(row, f, m_ev)
        row("", "at once as it turns down (set above the apogee)" if main_set_above(rocket, f.apogee) else
            f"after falling free at {f.drogue_rate:.2f} m/s, before the drogue" if main_first(f) else
            f"after {f.drogue_rate:.2f} m/s under the drogue" if rocket.drogue is not None else
            f"after falling free at {f.drogue_rate:.2f} m/s",
            f"after {h.drogue_rate:.2f} m/s under the drogue (eq. 26)" if h.drogue_rate is not None else "")
    best = best_said(rocket.motor.motor, f.best_delay) if f.best_delay is not None else "none offered"
    if f.burnout is None:   # its apogee before its burnout: no delay after it is ideal (analyze's ejection_delay)
        row("best delay", "no delay is ideal: its motor still burns at apogee")
    else:
        ideal = f"ideal {f.ideal_delay:.2f} s" if f.ideal_delay >= 0 else ideal_said(f.ideal_delay, 2)
        row("best delay", f"{best} ({ideal}" + (   # the motor's delay, its device's after it
            f": with the device's {after:g} s deployment delay, it deploys at apogee)" if after > 0 and
            f.delay is not None and f.ideal_delay >= 0 else ")"))
    memo_rate = f"{h.descent_rate:.2f} m/s (eq. 26)" if h.descent_rate else ""
    if f.ejection is not None:
        terminal = f" (eq. 26: {f.terminal_speed:.2f})" if f.terminal_speed else \
            " (no recovery device)" if rocket.recovery is None else " (falling free: nothing open)"   # a main too late
        row("descent rate", f"{f.descent_rate:.2f} m/s{terminal}", memo_rate)
    else:   # (the memo's method always lands under its parachute: no hand figure of a fall with nothing open)
        row("impact speed", f"{f.landing.speed:.1f} m/s (nothing deployed)")
    towards = f" towards {units.compass_text(f.landing.bearing)}" if f.landing.distance >= 1 else ""
    row("landing", f"{f.landing.time:.1f} s, {f.landing.distance:.0f} m away{towards}",
        f"{h.landing_time:.1f} s, {h.landing_distance:.0f} m away" if f.ejection is not None else "")
    if dyn:
        flown_margins = _margins_flown(rocket, f) if rocket.assumed_cg is None else {}
        lines += ["", "  dynamic stability (Mandell et al.: I θ'' + C2 θ' + C1 θ = 0)",
                  f"  {'':<12}{'airspeed':>10}{'C1 N·m/rad':>12}{'C2 N·m·s/rad':>14}{'f_n Hz':>8}{'ζ':>7}  "]
        for st in dyn.stability:
            fn = f"{st.natural_frequency:8.2f}" if st.corrective > 0 else f"{'—':>8}"
            zeta = f"{st.damping_ratio:7.3f}" if st.corrective > 0 else f"{'—':>7}"
            # (none judged at a CG not known; a low static margin there said beside ζ's word)
            guidance = "" if rocket.assumed_cg is not None else st.guidance_beside(
                rocket.reference_diameter, Thresholds().stable, flown_margins.get(st.name))
            lines.append(f"  {st.name.replace('_', ' '):<12}{st.airspeed:>8.1f} m/s{st.corrective:>10.3f}"
                         f"{st.damping:>14.5f}{fn}{zeta}  {guidance}".rstrip())
        lines.append("  ζ about 0.05–0.3 is well behaved; far below, the rocket oscillates long after a gust; "
                     "far above, it returns slowly (a weak corrective moment C1 gives a high ζ too)")
        if rocket.assumed_cg is not None:   # C1 and ζ rest on the CG's distance from the CP
            lines.append("  the CG is not known (see the first line): these figures are of the CG assumed, and "
                         "none is judged")
        if dyn.tumbled:   # the linear figures at each instant assume the nose-first flight it did not keep
            lines.append(f"  the flight tumbled ({dyn.tumbled}): these linear figures describe the nose-first flight "
                         "it did not keep")
    lines += ["", "  drag coefficient against Mach (at the Reynolds numbers of the ground air at the site):"]
    for i in range(0, len(f.cd_table), 8):
        lines.append("  " + "  ".join(f"M {mach:.1f}: {c:.3f}" for mach, c in f.cd_table[i:i + 8]))
    # the model's own (a fin root on a tapering body, an override added as OpenRocket adds it): it is what flew
    said = [*rocket.warnings, *(w for w in f.warnings if not (f.dynamics and w == f.dynamics.tumbled))]
    if said:
        lines.append("")
        lines += [f"  warning: {w}" for w in dict.fromkeys(said)]
    if f.ejection and still_climbing(h):
        lines += ["", f"  note: {still_climbing(h)}"]
    if h.apogee < f.apogee.altitude:   # a slow, front-loaded climb: the hand column is then no upper bound
        lines += ["", f"  note: the memo's drag-free apogee ({h.apogee:.0f} m) is below this flight's: it flies the "
                      "average thrust throughout (fig. 9-5), where this curve's early peak climbs higher by burnout, "
                      "so here it is no upper bound"]
    return "\n".join(lines)


def _drag_text(drag, rocket) -> str:
    """The drag the flight used, for its header: a measured C_D, or the build-up with any C_D typed in for a part
    (an .ork's <overridecd>, Rocket.drag_overrides)."""
    if drag.finish == "measured":
        return f"measured C_D {drag.value:g}"
    built = f"{drag.finish} finish, {drag.fin_section} fin edges" if drag.finish else "no part's own drag"
    typed = "; ".join(f"{o.name} {o.cd:g}" for o in rocket.drag_overrides)
    return f"drag build-up ({built}{', C_D typed in: ' + typed if typed else ''})"


def _nothing_at_apogee(row, rocket, f, memo: str) -> None:
    """The rows of a main alone at its altitude flown as the file sets it: the apogee opens nothing, and the motor's
    charge, where a delay is known, is an event of its own (it opens nothing flown: motor_charge says what it does)."""
    row("nothing deploys", f"{f.ejection.time:.2f} s, {f.ejection.altitude:.0f} m, at apogee", memo)
    row("", f"no drogue: the main waits for its {rocket.recovery.deploy_altitude:.0f} m")
    charge = f.charge
    if charge is not None:
        early = charge.time - (f.coast_apogee or f.apogee).time
        row("motor's charge", f"{charge.time:.2f} s, {charge.altitude:.0f} m, {charge.speed:.1f} m/s")
        row("", f"the {rocket.motor.delay:g} s delay, {abs(early):.2f} s {'after' if early >= 0 else 'before'} "
                "apogee: flown opening nothing (see the warning)")
