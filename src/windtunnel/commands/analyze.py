"""``windtunnel analyze``: the static-stability analysis of a design, mesh or OpenRocket file."""
from __future__ import annotations

import click

from ..errors import InputError
from ..judging.analysis import judged, thresholds
from ..judging.day import DAY_OPTIONS
from ..judging.load import load_input
from ..option_rules import SPANS
from .common import AngleNotRadians, Calibers, input_options, mach_option, to_json
from .fly import day_options, site_options


@click.command("analyze")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@mach_option(0.3, "Mach number for the fin lift slope and CP (0–3; subsonic, transonic or supersonic).")
@click.option("--cg", "cg_text", metavar="X", help='Measured balance point from the nose tip, e.g. "221 mm" '
              "(a bare number is in the design's length unit).")
@click.option("--alpha", type=AngleNotRadians(0.0, 90.0), metavar="DEG",
              help="Also give the CP and normal-force coefficient at this angle of attack, degrees (a bare fraction "
                   'that reads as radians, 0.26, is warned of: write "0.26 rad" or "15 deg").')
@click.option("--min-margin", type=Calibers(**SPANS["min_margin"].click), default=1.0, show_default=True,
              help='The required margin, calibers ("1.5" or "1.5 cal"): below it the verdict is marginal and the '
                   "analysis no-go.")
@click.option("--max-margin", type=Calibers(**SPANS["max_margin"].click), default=3.0, show_default=True,
              help="Calibers above which the verdict is overstable.")
@click.option("--wind-limit", "wind_limit_text", metavar="SPEED", help='The crosswind the rocket must take with the '
              'required margin at rail exit [default: 20 mph, the NFPA 1122 / NAR limit], e.g. "8.9 m/s", '
              '"15 mph" (a bare number is in m/s).')
@click.option("--wind", "flight_wind_text", metavar="SPEED", help='Also fly the rocket as a rigid body in this '
              'wind (e.g. "5 m/s") and check the margin at the largest angle of attack it reaches after rail exit '
              "[default: the design's [launch] wind, else still air].")
@click.option("--check", "check_only", is_flag=True, help="Exit with status 1 unless the analysis is go "
              "(for scripts and CI).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (SI units).")
@click.option("--mach-sweep", "sweep", is_flag=True, help="Also give CNα, CP and the margins against Mach, 0–3 "
              "(a table in steps of 0.1; --json: steps of 0.01).")
@input_options
@click.option("--compare", is_flag=True, help="OpenRocket: show OpenRocket's stored CG/CP next to ours.")
@click.option("--rail", "rail_text", metavar="LENGTH", help='Launch rail length for the rail-exit speed and '
              "margin when the design names a motor [default: the design's [launch] rail_length, else 1 m], e.g. "
              '"36 in" (a bare number is in the design\'s length unit).')
@click.option("--motor", "motor_specs", multiple=True, metavar="[STAGE=]MOTOR",
              help='Use this motor instead: "C6-5", a .eng/.rse file, or FILE:DESIGNATION (one of its motors); a '
                   'staged design (.ork or [[stage]]) takes one per stage, numbered from the top: --motor 1=C6-7 '
                   '--motor 2=C6-0.')
@day_options
@site_options
@click.option("--all-configs", is_flag=True, help="OpenRocket: tabulate every motor configuration of the file, each "
              "with its verdict, go / no-go and failed checks.")
def command(design, mach, cg_text, alpha, min_margin, max_margin, wind_limit_text, flight_wind_text, check_only,
            as_json, sweep, compare, rail_text, motor_specs, site_text, temperature, all_configs, **inputs):
    """Analyse DESIGN (.toml, .stl or .ork; default: the bundled Alpha-like example)."""
    from ..present import summary

    day = {name: inputs.pop(name) for name in DAY_OPTIONS}   # (fly.day_options': not load_input's)
    if all_configs:
        from .configs import analyze_all
        unused = {"--cg": cg_text, "--alpha": alpha, "--wind-limit": wind_limit_text, "--wind": flight_wind_text,
                  "--check": check_only or None, "--mach-sweep": sweep or None, "--compare": compare or None,
                  "--rail": rail_text, "--site-altitude": site_text, "--temperature": temperature,
                  **{_option_name(name): value for name, value in day.items()}}
        given = [name for name, value in unused.items() if value is not None]
        if given:   # silently dropped, they would look applied to the table
            raise InputError(str(design or ""), given[0], "has no effect on --all-configs, a table of each "
                             "configuration judged with analyze's defaults; analyse one configuration with --config N")
        if motor_specs:   # each row is named by its configuration's own motors: one replaced would mislabel it
            raise InputError(str(design or ""), "--motor", "--all-configs tabulates each configuration's own "
                             "motors; leave out --motor, or analyse one configuration with --config N --motor")
        thresholds(min_margin, max_margin)   # (refused before any configuration is judged)
        click.echo(analyze_all(design, inputs, mach, min_margin, max_margin, as_json))
        return
    path, rocket = load_input(design, **inputs, motor_specs=motor_specs)
    if compare and path.suffix.lower() != ".ork":   # (a line saying so, exit 0, read as a comparison that agreed)
        raise InputError(str(path), "--compare", "applies to OpenRocket (.ork) files only: it sets OpenRocket's "
                                                 "stored CG and CP beside ours")
    result, configs = judged(path, rocket, inputs, motor_specs, mach=mach, cg_text=cg_text, min_margin=min_margin,
                             max_margin=max_margin, wind_limit_text=wind_limit_text, rail_text=rail_text, alpha=alpha,
                             compare=compare, flight_wind_text=flight_wind_text, site_text=site_text,
                             temperature=temperature, day=day)
    from . import stage_configs
    document = result.to_dict()
    out = summary.render(result)
    if configs:
        document["configurations"] = stage_configs.to_dict(configs)
        out += "\n\n" + stage_configs.render(configs)
    if sweep:   # of no whole rocket (its CP not assessed) there is none: not computed, null in --json
        curve = _mach_sweep(rocket, design) if rocket.cp_assessed else None
        document["mach_sweep"] = curve.to_dict() if curve is not None else None
        out += "\n\n" + summary.render_mach_sweep(result, curve)
    click.echo(to_json(document) if as_json else out)
    if check_only and result.ready != "go":
        raise click.exceptions.Exit(1)


def _option_name(name: str) -> str:
    """A parameter's option as typed ("wind_from_text" → "--wind-from")."""
    return "--" + name.removesuffix("_text").replace("_", "-")


def _mach_sweep(rocket, design):
    """CNα and CP against Mach 0–3 (aero/mach_sweep.py); a geometry outside its methods is the option's error."""
    from ..aero.mach_sweep import default_machs, mach_sweep
    try:
        return mach_sweep(rocket, default_machs())
    except ValueError as exc:
        raise InputError(str(design or ""), "--mach-sweep", str(exc)) from None
