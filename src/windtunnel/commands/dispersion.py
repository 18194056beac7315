"""``windtunnel dispersion``: a Monte Carlo of flights in an uncertain wind with build tolerances."""
from __future__ import annotations

import math
from pathlib import Path

import click

from ..errors import InputError
from ..option_rules import SPANS
from ..judging.analysis import thresholds, wind_limit
from . import analyze as analyze_command
from .common import (check_plot_format, check_table_target, check_target, engine_options, exit_on_bugs, to_json,
                     write_table)
from ..judging.load import load_input, refused

SHARED = ("mach", "min_margin", "max_margin", "rail_text", "wind_limit_text")   # analyze's, so both read alike
NORMAL = "normal, the ± as 1σ"


@click.command("dispersion")
@click.argument("design", type=click.Path(dir_okay=False))
@click.option("-n", "count", type=int, default=1000, show_default=True, help="Flights (samples).")
@click.option("--wind", "wind_text", metavar="SPEED±SIGMA",
              help=f'Wind at the design\'s [launch] wind_height (10 m without one), e.g. "4 m/s±2" ({NORMAL}, '
                   'truncated at 0) [default: the design\'s, else calm].')
@click.option("--wind-from", "wind_from_text", metavar="DEG±SIGMA",
              help=f'Where it blows from, degrees clockwise from north, e.g. "270±30" ({NORMAL}) '
                   '[default: the design\'s [launch] wind_from, else 270].')
@click.option("--turbulence", "turbulence_text", metavar="PCT",
              help='Gust intensity σ/U, e.g. "10%": each sample has its own gusts [default: the design\'s '
                   '[launch] turbulence, else none].')
@click.option("--mass", "mass_text", metavar="±PCT", help=f'Structure mass (all but the motor), e.g. "±2%" ({NORMAL}).')
@click.option("--cg", "cg_text", metavar="±LENGTH",
              help=f'Launch CG, e.g. "±3 mm" ({NORMAL}; aft positive; a bare number is in the design\'s length unit).')
@click.option("--cd", "cd_text", metavar="±PCT", help=f'Drag coefficient of the flight, e.g. "±5%" ({NORMAL}).')
@click.option("--angle", "angle_text", metavar="[DEG]±SIGMA",
              help=f'Rail angle from the vertical, degrees, e.g. "±1" or "5±1" ({NORMAL}; a negative draw leans '
                   'the rail the other way) [default: the design\'s [launch] rail_angle, else 0].')
@click.option("--impulse", "impulse_text", metavar="±PCT",
              help=f'Motor total impulse (thrust curve and propellant, burn time kept), e.g. "±3%" ({NORMAL}).')
@click.option("--seed", type=click.IntRange(**SPANS["seed"].click), default=1, show_default=True,
              help="Sample i draws from a stream of this seed and i alone: the same seed, the same flights.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), metavar="FILE.csv|.json",
              help="Write the samples (inputs and results) as CSV, or as JSON with the summary.")
@click.option("--json", "as_json", is_flag=True, help="Print the summary and the samples as one JSON object.")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False), metavar="FILE.png",
              help="Draw the landing scatter with its 1σ/2σ/3σ ellipses and the apogee and margin histograms.")
@click.option("--config", "config", metavar="NAME|N", help="OpenRocket: the motor configuration flown, by its "
              "number from 1 or its name [default: the file's default].")
@engine_options
def command(design, count, wind_text, wind_from_text, turbulence_text, mass_text, cg_text, cd_text, angle_text,
            impulse_text, seed, output, as_json, plot_path, config, workers, scheduler, timeout, mach, min_margin,
            max_margin, rail_text, wind_limit_text):
    """Fly N samples of DESIGN as rigid bodies in their wind (a staged design staged): landing scatter, apogee,
    margins, P(check fails)."""
    from .. import limits
    from ..analysis import configuration_dict
    from ..flight.rail import site_dict
    from ..inputs import MESH_SUFFIXES
    from ..studies import engine
    from ..studies.dispersion import COLUMNS, DispersionOptions
    from ..studies.dispersion_summary import flights, summary, summary_text
    from ..judging.day import _turbulence, bare_turbulence_said, launch_from, rail_length, refuse_without_wind

    thresholds(min_margin, max_margin)   # 0 ≤ min < max, as analyze asks
    limits.check("dispersion_samples", count, "", "-n")
    check_plot_format(plot_path)
    check_table_target(output, (design,))
    check_target("--plot", plot_path, (design,))
    path, rocket = load_input(design, None, None, None, None, None, None, None, None, None, None, config)
    if rocket.motor is None and path.suffix.lower() in MESH_SUFFIXES:   # its motor would come from --with
        raise InputError(str(path), "motor", "missing: a mesh has no motor, and dispersion takes no --with (nor "
                                             "the mesh options): fly it with `windtunnel fly --with`; dispersion "
                                             "flies design (.toml) and OpenRocket (.ork) files")
    from ..refusals import named_motors, no_flight
    if rocket.motor is None:   # a motor named but not found said as analyze says it, not "missing"
        raise InputError(str(path), "motor", f"{named_motors(rocket)}, and a dispersion flies the rocket: name in "
                                             "the file a motor `windtunnel motors` lists" if rocket.motors_missing else
                         f"none, and a dispersion needs one: add {rocket.where_a_motor_goes}")   # as fly says it
    refused(path, no_flight(rocket))   # its mass or a part missing: each sample would fly another rocket
    stack = _stack(design, config)   # flown as one rocket a staged design would climb on its booster alone
    upper = stack and (stack[2][0]["name"] or "stage 1")   # its last upper stage, whose flight the rows give
    rail = rail_length(rail_text, rocket.length_unit, rocket.length) if rail_text else None
    # in the design's [launch] conditions, its site's air too
    turbulence = _turbulence(turbulence_text, None, path)   # (a gust speed read over the design's own wind)
    launch = launch_from(path, {"rail_length": rail, "turbulence": turbulence},
                         wind_elsewhere=wind_text is not None)   # (--wind completes the design's direction)
    if wind_text is None:   # every sample flown in the same still air, its spread of no wind: refused, as fly does
        refuse_without_wind(launch, wind_from_text is not None, turbulence)
    bare_turbulence_said(turbulence_text, turbulence, path)   # (a bare 0.3 read as 30 %: said, as a bare spread is)
    u = _uncertainties(launch, rocket.length_unit, wind_text, wind_from_text, mass_text, cg_text, cd_text, angle_text,
                       impulse_text)
    if cg_text:
        _cg_not_too_fine(u.cg, cg_text, rocket.length_unit)
        _cg_inside(u.cg, rocket, cg_text)
    if wind_text:
        _bare_wind_spread(wind_text, path, rocket.length_unit)
    from ..studies.uncertain import bare_fraction, bare_fraction_warning
    fractions = {key: spread for key, text in (("mass", mass_text), ("cd", cd_text), ("impulse", impulse_text))
                 if text and (spread := bare_fraction(text))}
    warnings = [bare_fraction_warning(f"--{key}", spread) for key, spread in fractions.items()]
    warnings += _ork_launch_said(design, config, rail_text, wind_text, angle_text, launch)
    bare = {key: f"±{spread}" for key, spread in fractions.items()}   # each bare reading said on the summary line
    if cg_text and (typed := _bare_cg(cg_text, rocket.length_unit)):
        bare["cg"] = typed
    options = DispersionOptions(mach=mach, min_margin=min_margin, max_margin=max_margin,
                                wind_limit=wind_limit(wind_limit_text, rocket.length_unit),
                                rail_length=launch.rail_length, atmosphere=launch.atmosphere, seed=seed)
    from ..studies import dispersion, dispersion_staged
    run_chunk, flown = (dispersion.run_chunk, rocket) if stack is None else (dispersion_staged.run_chunk, stack)
    rows = engine.run(run_chunk, lambda chunk: (flown, launch, u, chunk, options), list(range(count)),
                      workers=workers, scheduler=scheduler, progress=not as_json, timeout=timeout, label="dispersion")
    facts = summary(rows, min_margin)
    names = list(COLUMNS)
    if stack is not None:   # each upper motor's own impulse factor, and where each spent stage lands
        at = names.index("impulse_factor") + 1
        names[at:at] = dispersion_staged.impulse_columns(len(stack[0]))
        names[-1:-1] = dispersion_staged.spent_columns(len(stack[0]))
    document = {"design": design, "motor_configuration": configuration_dict(rocket), "n": count, "seed": seed,
                "staged": stack is not None,
                "rail_length": launch.rail_length,
                "wind_profile": launch.wind.profile, "wind_height": launch.wind.reference_height,
                "turbulence": launch.wind.turbulence,
                "site": site_dict(launch.atmosphere),
                "uncertainties": u.to_dict(), "warnings": warnings, "summary": facts, "columns": names,
                "rows": [{n: row.get(n) for n in names} for row in rows]}
    if output:
        write_table(output, rows, names, document)
    if plot_path:
        from ..present.dispersion_plot import dispersion_plot
        staged = f", flown staged (the landing and apogee of '{upper}')" if upper else ""
        which = f", {rocket.motor_configuration.short()}" if rocket.configuration_words else ""   # an .ork's
        dispersion_plot(rows, facts, plot_path, min_margin, title=f"{rocket.name}{which}: {flights(count)}{staged}",
                        staged=bool(upper))
    click.echo(to_json(document) if as_json else summary_text(facts, u, launch, rocket, bare, warnings, upper))
    if output or plot_path:
        click.echo(f"wrote {' and '.join(p for p in (output, plot_path) if p)}", err=True)
    exit_on_bugs(rows)


def _stack(design, config):
    """The staged flight's pieces of a design that flies staged (None for one that does not); one whose stages
    cannot fly alone (a mass or a part missing) is refused, as fly refuses it."""
    from ..flight.staging import unflown
    from ..inputs.staged import stack
    from ..judging.staged import is_staged
    if not is_staged(design, {"config": config}):
        return None
    pieces = stack(Path(design), config)
    why = unflown(*pieces[:2])
    if why:
        raise InputError(design, "flight", why)
    return pieces


def _ork_launch_said(design, config, rail_text, wind_text, angle_text, launch) -> list[str]:
    """An .ork flown from another rail, tilt or site than its saved OpenRocket simulations (common.ork_launch_notes),
    or in calm air where they flew in wind and no --wind is given (saved_wind.py): said, as fly and analyze say it.
    Unsaid, the pods' "P(no-go) 0.0 %" was of calm air on a 1 m rail, where analyze leads with NO-GO in its saved
    2.24 m/s (0.90 cal there) and fly notes its 1.22 m rod."""
    from ..saved_wind import options_text, saved_wind, whose
    from .fly import _launch_said
    said = _launch_said(design, rail_text, None, config, launch, angle_text)   # (no --site-altitude here)
    saved = saved_wind(design, config, True, wind_text)   # (a rocket that cannot fly whole is refused above)
    if saved is not None:
        speed, turbulence = saved
        air = f"{speed:.3g} m/s" + (f", turbulence {100 * turbulence:.0f} %" if turbulence > 0 else "")
        said.append(f"{whose(design, config)} flew in wind ({air}); these flights are "
                    f"in calm air: {options_text(speed, turbulence)} flies them in it (a ± on --wind spreads it)")
    return said


CG_FINEST = 1e-4   # m: 0.1 mm, finer than any balance point is found


def _cg_not_too_fine(cg, text: str, unit: str) -> None:
    """A bare --cg (in the design's length unit) whose shift or spread is under CG_FINEST is refused with its
    reading: "±0.003" meant in metres, as the JSON gives lengths, read ±0.003 mm in a mm design, a thousandth of
    the scatter meant, P(margin below 1 cal) then far too low, in silence."""
    from .. import units
    tiny = [x for x in (cg.sigma, cg.nominal) if x and abs(x) < CG_FINEST]
    if not tiny or any(ch.isalpha() for ch in text):
        return
    typed = abs(units.to(tiny[0], unit))   # the number as typed, in the design's unit
    raise InputError("", "--cg", f"{text!r} is in the design's {unit}: {typed:.3g} {unit}, finer than a balance point "
                     f"is found; give the unit (\"±3 mm\"; read as metres it would be {typed * 1000:.3g} mm)")


def _bare_cg(text: str, unit: str) -> str | None:
    """A --cg typed without a unit, with the design's length unit it is read in ("±1 in"), where that is not the
    mm the summary shows it in (a bare ±1 in an inch design is ±25.4 mm: said, as a bare fraction is)."""
    if unit == "mm" or any(ch.isalpha() for ch in text):
        return None
    return f"{text.strip()} {unit}"


def _bare_wind_spread(text: str, path, length_unit: str) -> None:
    """A bare --wind spread about the design's own wind ("±2") asked for its unit where it could be meant in
    another than the m/s it reads in: in a design of inches or feet, as a bare wind is there
    (limits.bare_wind_refused), or beside a [launch] wind typed in mph, km/h or knots ("10 mph" ± 2 m/s)."""
    from .. import limits, units
    from ..studies.uncertain import _PM
    parts = _PM.split(text.strip())
    if len(parts) != 2 or parts[0] or units.split(parts[1], "")[1] or not float(parts[1]):
        return   # a nominal typed gives the spread its unit (a bare one is asked as a bare --wind is)
    typed = _design_wind_unit(path)
    if length_unit in limits.IMPERIAL or typed not in (None, "", "m/s"):
        spread = parts[1]
        why = (f"the design's wind is typed in {typed}" if typed not in (None, "", "m/s")
               else f"the design measures in {'inches' if length_unit == 'in' else 'feet'}, where a wind is most "
                    f"likely in mph")
        raise InputError("", "--wind", f"{text!r}: a bare spread reads as ±{spread} m/s, but {why}: give its unit "
                                       f"(\"±{spread} mph\" or \"±{spread} m/s\")")


def _design_wind_unit(path) -> str | None:
    """The unit the design file's [launch] wind is typed in ("mph" of "10 mph"; "" bare), None without one (or
    not a design file: an .ork's wind is stored in m/s)."""
    from .. import units
    from ..inputs.design.toml_syntax import read_toml_text
    if path.suffix.lower() != ".toml":
        return None
    wind = read_toml_text(path, "design file")[1].get("launch", {}).get("wind")
    return None if wind is None else units.split(wind, "")[1] if isinstance(wind, str) else ""


def _cg_inside(cg, rocket, text: str) -> None:
    """The --cg shift and spread refused when their 3σ reach puts the launch CG outside the rocket (ahead of a tenth
    of its length, as analyze's --cg, or behind its tail): such draws are no build of it ("±3 in" meant as mm put
    one CG in six outside the Alpha), and each would be flown and judged as if it were."""
    from .. import units
    from ..mass import at_time
    from ..studies.uncertain import spread_text
    u, length = rocket.length_unit, rocket.length
    centre = at_time(rocket).cg + cg.nominal
    lo, hi = centre - 3 * cg.sigma, centre + 3 * cg.sigma
    if 0.1 * length <= lo and hi <= length:
        return
    def shown(x):
        return f"{units.to(x, u):.1f}" if u == "mm" else f"{units.to(x, u):.4g}"
    number, unit = units.split(spread_text(text) or "0", u)
    mm = number * 1e-3   # the spread's number read in mm: a build tolerance's usual unit
    hint = (f'; did you mean "±{number:g} mm"?' if unit != "mm" and
            0.1 * length <= centre - 3 * mm and centre + 3 * mm <= length else "")
    base = at_time(rocket).cg
    if not cg.sigma and not text.strip().startswith(("+", "-")) and 0.1 * length <= cg.nominal <= length:
        # as analyze's --cg 190 reads, a balance point measured 190 mm from the nose: here a shift of the CG
        hint = (f"; --cg shifts the computed CG, {shown(base)} {u}: a balance point measured at {shown(cg.nominal)} "
                f'{u} is --cg "{units.to(cg.nominal - base, u):+.4g} {u}"')
    # a shift with no spread is one CG, no ± 3σ reach
    reach = f", ± 3σ reaches from {shown(lo)} to {shown(hi)} {u}," if cg.sigma > 0 else " is"
    raise InputError("", "--cg", f"{text!r}: the launch CG, {shown(centre)} {u}{reach} outside this {shown(length)} "
                                 f"{u} rocket ({shown(0.1 * length)}–{shown(length)} {u}): such draws are no build of "
                                 f"it{hint}")


def _uncertainties(launch, length_unit, wind_text, wind_from_text, mass_text, cg_text, cd_text, angle_text,
                   impulse_text):
    """The options as normals; what is not given is the launch's own (the design's [launch] table, else calm).
    A bare --cg is in the design's length unit, as analyze's --cg and --rail are."""
    import dataclasses

    from ..studies.dispersion import Uncertainties
    from ..studies.uncertain import Normal, fraction, quantity
    u = Uncertainties(wind=Normal(launch.wind.speed), wind_from=Normal(launch.wind.from_bearing),
                      angle=Normal(math.degrees(launch.angle)))
    given = {
        "wind": wind_text and quantity(wind_text, "--wind", "speed", "m/s", "wind_speed", "dispersion_wind_sigma",
                                         launch.wind.speed, length_unit),
        "wind_from": wind_from_text and quantity(wind_from_text, "--wind-from", "bearing", "deg", "wind_from",
                                                 "dispersion_bearing_sigma", launch.wind.from_bearing),
        "angle": angle_text and quantity(angle_text, "--angle", None, "deg", "rail_angle",
                                         "dispersion_angle_sigma", math.degrees(launch.angle)),
        "cg": cg_text and quantity(cg_text, "--cg", "length", length_unit, "dispersion_cg_shift",
                                   "dispersion_cg_sigma"),
        "mass": mass_text and fraction(mass_text, "--mass"), "cd": cd_text and fraction(cd_text, "--cd"),
        "impulse": impulse_text and fraction(impulse_text, "--impulse")}
    return dataclasses.replace(u, **{k: v for k, v in given.items() if v})


command.params += [p for p in analyze_command.command.params if p.name in SHARED]
