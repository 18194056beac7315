"""``windtunnel pivot``: the emulated wind-tunnel pivot experiment and CP against angle of attack."""
from __future__ import annotations

import dataclasses
import math

import click

from .. import limits
from ..option_rules import SPANS
from ..typed_lengths import balance_point
from . import analyze as analyze_command
from .common import (AngleNotRadians, Finite, as_it_is, check_outputs, input_files, input_options, mach_option,
                     needs_a_body, radians_as_degrees, to_json)
from ..judging.load import load_input


def parse_alpha_range(text: str):
    """'0:90:1' (degrees: start, stop, step; the step defaults to 1) → α grid in rad."""
    from ..errors import InputError
    from ..pivot import alpha_grid

    parts = text.split(":")
    try:
        numbers = [float(p) for p in parts]
    except ValueError:
        raise InputError("", "--alpha", f"expected START:STOP[:STEP] in degrees, such as 0:90:1 (got {text!r})") \
            from None
    if len(numbers) not in (2, 3) or not all(map(math.isfinite, numbers)):
        raise InputError("", "--alpha", f"expected START:STOP[:STEP] in degrees, such as 0:90:1 (got {text!r})")
    start, stop, step = (numbers + [1.0])[:3]
    if step > 0 and math.isfinite(stop / step):     # count the angles before allocating them
        limits.check_count("alpha_angles", int(abs(stop) / step) + 1, "", "--alpha")
    try:
        return alpha_grid(start, stop, step)
    except ValueError as exc:
        raise InputError("", "--alpha", f"{exc} (got {text!r})") from None


def coefficient_options(f):
    """--cdc, --eta, --fin-cn90, --roll: the α model's coefficients (aero/alpha.py)."""
    # (bounded as a design's fin roll: --roll 400 was printed "roll 400°" and drawn at 40°)
    f = click.option("--roll", type=AngleNotRadians(*limits.RANGES["roll"].bounds, upto=2 * math.pi), metavar="DEG",
                     help="Fin roll angle of the whole curve, its small-α (Barrowman) and high-α terms alike, as the "
                          "side view draws it [default: the centre-of-lateral-area roll for the high-α terms, the "
                          "least stable for Barrowman's].")(f)
    f = click.option("--fin-cn90", type=Finite(*limits.RANGES["fin_cn90"].bounds), default=1.2, show_default=True,
                     help="Flat-plate normal-force coefficient of the fins at 90° (Hoerner).")(f)
    f = click.option("--eta", type=Finite(*limits.RANGES["crossflow_eta"].bounds), metavar="ETA",
                     help="Body crossflow factor η [default: by fineness, 0.68 at 10 to 0.75 at 20, "
                          "Jorgensen fig. 3].")(f)
    f = click.option("--cdc", type=Finite(*limits.RANGES["crossflow_cd"].bounds), default=1.2, show_default=True,
                     help="Crossflow drag coefficient of the body (Jorgensen).")(f)
    return f


def coefficients_from(cdc, eta, fin_cn90, roll):
    from ..aero.alpha import Coefficients

    return Coefficients(cdc=cdc, eta=eta, fin_cn90=fin_cn90, roll=None if roll is None else math.radians(roll))


def stability_envelope(exp, rocket, min_margin: float, rail_text, wind_limit_text, launch_cg, path=None):
    """The envelope of the pivot's own CP curve (its coefficients) at the launch CG and, with a motor, at
    rail exit with its crosswind, its CP curve at the rail exit's Mach then (envelope.py)."""
    from ..aero.alpha import at_mach
    from ..envelope import envelope, with_rail_exit
    from ..judging.analysis import wind_limit
    from .fly import design_site
    from ..judging.day import design_rail

    env = envelope(exp.model, {"launch": exp.cg}, min_margin,
                   wind_limit=wind_limit(wind_limit_text, rocket.length_unit))
    if rocket.motor is None or rocket.incomplete:
        return env if not rocket.incomplete else None
    from ..flight.rail import Launch, rail_exit
    launch = Launch(rail_length=design_rail(path, rail_text, rocket.length_unit, rocket.length),
                    atmosphere=design_site(path, None, None))
    state = rail_exit(rocket, launch, launch_cg=launch_cg)   # from the design's rail, in its site's air
    from ..checks import envelope_aloft, envelope_rail   # (the limit, a wind at 10 m, weighed at the rail's top)
    from ..judging.day import _conditions
    # the design's [launch] tilt, bearing and wind: the crosswind taken across its rail and the limit at its top, as
    # analyze's (a 20° rail leaning downwind reached its α limit at 12.1 m/s at 10 m, read 13.3 across a plumb one)
    day = Launch.from_conditions(_conditions(path, {})) if path is not None else None
    return with_rail_exit(env, state.cg, state.speed, model=at_mach(exp.model, rocket, state.mach),
                          aloft=envelope_aloft(rocket, day, launch.rail_length),
                          rail=envelope_rail(day)) if state is not None else env


def table(exp, env=None, notes=()) -> str:
    """The terminal view: pivot ranges and their behaviour, the emulated CPs and the marks."""
    from .. import units
    from ..errors import printable
    from ..pivot import high_behind_low, high_behind_low_note
    from ..present.pin_roll import degrees, pin_roll
    from ..present.report_text import cg_assumed_text
    from ..stability import cg_name, launch_state

    r, lu = exp.rocket, exp.rocket.length_unit
    digits = 1 if lu == "mm" else 3 if lu in ("m", "ft") else 2

    def f(x):
        return "—" if x is None or not math.isfinite(x) else f"{units.to(x, lu):.{digits}f} {lu}"

    s = exp.sweep
    m = exp.model
    turn = pin_roll(r, m.roll, None)      # the roll this model's answers are for (--roll, or the lateral area's)
    lines = [f"{printable(r.name, 120)}  ({printable(r.source)})"]
    if r.incomplete:      # a part is a real object in a tunnel, but not the rocket: no margin, no envelope
        lines.append(f"  incomplete — the pivot test of this model {as_it_is(r)}: "
                     + printable("; ".join(r.incomplete), 400))
    lines += [f"  the pivot experiment: α {math.degrees(s.alpha[0]):g}–{math.degrees(s.alpha[-1]):g}° "
             f"({len(s.alpha)} angles), {len(s.pivots)} pivots from {f(s.pivots[0])} to {f(s.pivots[-1])}",
             f"  model: body crossflow η·C_dc = {m.eta:.3g}·{m.coefficients.cdc:g}, "
             + (f"fin C_N90 = {m.coefficients.fin_cn90:g}, fins at roll {degrees(math.degrees(m.roll))}"
                if r.fins or r.tube_fins or any(p.fins for p in r.pods) else "no fins"),
             *([f"  on a real pin: {turn} (the CP changes with roll)"] if turn else []),
             "", f"  {'pivot from':>12}{'to':>12}   behaviour"]
    for g in exp.ranges:
        # a range of one pivot is that pivot: "187.2 mm  only", not "187.2 mm – 187.2 mm"
        lines.append(f"  {f(g.start):>12}{f(g.stop) if g.stop != g.start else 'only':>12}   {g.behaviour}")
    lines += ["", "  emulated readings (the pivot at which the model no longer tends to return):"]
    for rd in exp.readings:
        deg = math.degrees(rd.displacement)
        name = "low-α CP " if rd is exp.readings[0] else "high-α CP" if rd is exp.readings[-1] else "CP       "
        extra = ""
        if math.isfinite(rd.returns_limit) and abs(rd.returns_limit - rd.cp) > 0.5 * s.spacing:
            extra = f"   (returns all the way to 0° only ahead of {f(rd.returns_limit)})"
        lines.append(f"    {name} (displaced {deg:g}°)  {f(rd.cp):>12}{extra}")
    if high_behind_low(exp.readings, s.reference_diameter):
        lines.append(f"    note: {high_behind_low_note(r, m)}")
    lines += ["",
              f"  Barrowman CP             {f(exp.barrowman_cp):>12}",
              f"  centre of lateral area   {f(exp.lateral_centroid):>12}   at roll "
              f"{math.degrees(exp.lateral_roll):.0f}°",
              f"  {cg_name(r):<25}{'not known' if r.mass_only and not r.cg_measured else f(exp.cg):>12}"
              + cg_assumed_text(r)]   # as the plot's legend says it (an assumed build's CG is not passed off as known)
    if env is not None:
        from ..present.summary import envelope_line
        lines += ["", "  " + envelope_line(env, launch_state(r))]
    lines += [f"  warning: {w}" for w in (*notes, *warnings(r))]
    return "\n".join(lines)


def warnings(rocket) -> list[str]:
    """The model's own warnings, as analyze and fly lead with them (a mesh's 'units: assumed mm', on which every CP
    and pivot position rests, was said by analyze and not here), then what analyze's checks of the build say of the
    CG the test and its envelope are at: a plastic part read solid (as fly says it: the Alpha III's solid nose gave
    26.3 m/s of crosswind, in silence)."""
    from ..fly_findings import solid_shells_said
    return list(dict.fromkeys((*rocket.warnings, *solid_shells_said(rocket, of="test"))))


def document(exp, env, notes=()) -> dict:
    """The --json object; a model whose mass is missing (Rocket.mass_only) has no launch mass, CG (but one measured
    with --cg) or inertia: null, and named in ``not_assessed``, present for every incomplete model as in analyze
    --json (docs/json.md; empty when nothing is nulled)."""
    out = {**exp.to_dict(), "envelope": env.to_dict() if env else None,
           "warnings": [*notes, *warnings(exp.rocket)]}
    if exp.rocket.incomplete:
        from ..analysis import MASS_KEYS, measured_keys, null_keys
        keep = tuple(path.removeprefix("launch.") for path in measured_keys(exp.rocket))
        nulled = null_keys(out["launch"], MASS_KEYS if exp.rocket.mass_only else (), keep)
        out["not_assessed"] = [f"launch.{k}" for k in nulled]
    return out


@click.command("pivot")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("--alpha", "alpha_text", default="0:90:1", show_default=True, metavar="0:STOP:STEP",
              help="Angles of attack to sweep, degrees, from 0 (the released state each pivot starts from).")
@click.option("--pivots", type=click.IntRange(**SPANS["pivots"].click), default=200, show_default=True,
              help="Number of pivot positions from the nose tip to the tail.")
@click.option("--low", "low", type=AngleNotRadians(**SPANS["release"].click), default=15.0, show_default=True,
              metavar="DEG", help="Displacement for the low-α CP reading (the memo's ~15°).")
@click.option("--high", "high", type=AngleNotRadians(**SPANS["release"].click), default=90.0, show_default=True,
              metavar="DEG", help="Displacement for the high-α CP reading (the memo's ~90°).")
@mach_option(0.3, "Mach number for the fin lift slope and CP (0–3).")
@click.option("--cg", "cg_text", metavar="X", help='Measured balance point from the nose tip, e.g. "221 mm" '
              "(drawn and listed; the pivot moments do not depend on it).")
@coefficient_options
@input_options
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (SI units, angles in degrees).")
@click.option("--plot", "plot", type=click.Path(dir_okay=False), metavar="FILE.png",
              help="Write CP vs α and the pivot × α moment map to FILE (png, pdf or svg).")
def command(design, alpha_text, pivots, low, high, mach, cg_text, cdc, eta, fin_cn90, roll, units, axis, nose,
            material, density, wall, infill, mass_text, extras, stage, config, as_json, plot, min_margin, rail_text,
            wind_limit_text, motor_specs=()):
    """The emulated pivot experiment on DESIGN (.toml, .stl or .ork; default: the bundled Alpha-like example)."""
    from ..errors import InputError
    from ..pivot import experiment as run

    if low >= high:   # the low-α reading is the one taken at the smaller displacement
        raise InputError("", "--low", f"{low:g}° must be below --high ({high:g}°)")
    alpha = parse_alpha_range(alpha_text)
    # π/2 typed for 90° ran the test to 1.6° unsaid: said where the range reads as radians
    start, stop, step = ([float(p) for p in alpha_text.split(":")] + [1.0])[:3]   # (parsed above)
    notes = [n for n in [radians_as_degrees(start, stop, step, "--alpha", alpha_text)] if n]
    limits.check_count("pivot_cells", pivots * len(alpha), "", "--pivots × --alpha angles")
    path, rocket = load_input(design, units, axis, nose, material, density, wall, infill, mass_text, extras, stage,
                              config, motor_specs)
    needs_a_body(path, rocket, "pivot")
    if plot and not plot.lower().endswith((".png", ".pdf", ".svg")):
        raise InputError(plot, "--plot", "the plot is written as .png, .pdf or .svg")
    check_outputs(input_files(path, rocket, extras), plot=plot)
    try:
        exp = run(rocket, alpha=alpha, pivots=pivots, displacements=(low, high), mach=mach,
                  coefficients=coefficients_from(cdc, eta, fin_cn90, roll))
    except ValueError as exc:
        raise InputError(str(path), "pivot", str(exc)) from None
    cg = balance_point(cg_text, "--cg", rocket)
    if cg is not None:    # measured: an assumed mass distribution no longer keeps the model incomplete
        rocket = rocket.with_measured_cg()
        exp = dataclasses.replace(exp, cg=cg, rocket=rocket)
    env = stability_envelope(exp, rocket, min_margin, rail_text, wind_limit_text, cg, path)
    if plot:
        from ..present import pivot_plots
        pivot_plots.save(pivot_plots.pivot_figure(exp), plot)
    click.echo(to_json(document(exp, env, notes)) if as_json else table(exp, env, notes))
    if plot and not as_json:
        click.echo(f"\n  plot written to {plot}")


# The envelope's options and --motor are analyze's own, so both commands read them alike (a motor as analyze
# resolves it: common.load_input)
command.params += [p for p in analyze_command.command.params
                   if p.name in ("min_margin", "rail_text", "wind_limit_text", "motor_specs")]
