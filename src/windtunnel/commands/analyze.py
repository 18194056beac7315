"""``windtunnel analyze``: the static-stability analysis of a design, mesh or OpenRocket file."""
from __future__ import annotations

import math

import click

from ..errors import InputError
from ..option_rules import SPANS
from ..typed_lengths import balance_point
from .common import (AngleNotRadians, Calibers, input_options, load_input, mach_option, ork_launch_notes,
                     parse_speed, to_json)
from .fly import DAY_OPTIONS, day_options, site_options


def thresholds(min_margin: float, max_margin: float):
    """The verdict's margin band from --min-margin and --max-margin: 0 ≤ min < max."""
    from ..stability import Thresholds
    if min_margin < 0:
        raise InputError("", "--min-margin", f"must be ≥ 0 calibers (got {min_margin:g})")
    if max_margin <= min_margin:
        raise InputError("", "--max-margin", f"must be larger than --min-margin ({max_margin:g} ≤ {min_margin:g})")
    return Thresholds(0.0, min_margin, max_margin)


def add_flight_margins(result, rail: float, cg, design, atmosphere):
    """(``result`` with the margins at max Mach and max q of the powered flight (flight/max_mach.py), the
    rocket's ``Vehicle`` in the site's ``atmosphere``, which the checks' flights share)."""
    from ..flight.max_mach import add_max_mach
    from ..flight.vehicle import vehicle_of
    try:
        vehicle = vehicle_of(result.rocket, atmosphere)
        return add_max_mach(result, rail, launch_cg=cg, vehicle=vehicle), vehicle
    except ValueError as exc:
        raise InputError(str(design or ""), "motor", str(exc)) from None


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


def judged(path, rocket, inputs, motor_specs=(), mach=0.3, min_margin=1.0, max_margin=3.0, **options):
    """(the Analysis of ``rocket``, read from ``path`` with the input options ``inputs`` and ``motor_specs``, as
    analyze judges it, its flight configurations): ``run``'s, and of a multi-stage design each upper flight
    configuration's margin too, the worst governing (a stack stable on the pad, its sustainer unstable, is no-go).
    ``options``: ``run``'s others, as typed. (analyze, and each row of analyze --all-configs)"""
    from .. import configurations
    from ..checks.stages import with_configurations
    from . import stage_configs
    result = run(rocket, mach=mach, min_margin=min_margin, max_margin=max_margin, design=path,
                 config=inputs.get("config"), staged_inputs=(inputs, motor_specs), **options)
    configs = stage_configs.flight_configurations(path, inputs, motor_specs,
                                                  configurations.static(mach, min_margin, max_margin), full=result)
    if configs:   # the table keeps each configuration's own verdict
        result, configs = with_configurations(result, configs)
    return result, configs


def run(rocket, mach=0.3, cg_text=None, min_margin=1.0, max_margin=3.0, wind_limit_text=None, rail_text=None,
        alpha=None, compare=False, design=None, config=None, flight_wind_text=None, staged_inputs=None,
        site_text=None, temperature=None, day=None, own_launch=True):
    """The analysis, its margins in flight (max Mach, max q), its rail exit and envelope, and its checks,
    from the options as typed (analyze, report). ``staged_inputs``: (input options, --motor values) of DESIGN;
    when it flies staged, its recovery checks and flight facts are the staged flight's. Every flight flies in
    the site's air (--site-altitude, --temperature over the design's [launch]; else sea level). ``day``: fly's
    other day options as typed (``fly.day_options``: --angle, --wind-from, --wind-height, --turbulence, …), which
    the checks judge as fly flies them."""
    from .. import units
    from ..analysis import analyze
    from ..checks import assess
    from ..checks.wind import flies_the_day, wind_flight
    from ..errors import NotCovered
    from ..inputs.mesh.construction import measured
    from .fly import day_launch, design_rail
    from ..saved_rod import saved_rod, with_saved_rod
    from ..saved_wind import day_of, options_text, saved_wind, whose, with_saved_wind, with_split_warning

    given_rocket = rocket
    given = dict(mach=mach, cg_text=cg_text, min_margin=min_margin, max_margin=max_margin, alpha=alpha, design=design,
                 wind_limit_text=wind_limit_text, rail_text=rail_text, config=config, staged_inputs=staged_inputs,
                 site_text=site_text, temperature=temperature)   # (the saved wind's run below: the same options)
    day_given = day or {}
    cg = balance_point(cg_text, "--cg", rocket)
    if cg is not None:    # measured: the flights and checks below see the rocket the analysis judges
        # a mesh's own mass placed so it balances there, as fly places it (its parts' table then adds up)
        rocket = measured(rocket, cg, str(design or ""))
    rail = design_rail(design, rail_text, rocket.length_unit, rocket.length)
    if rail_text is not None and units.split(rail_text, "")[1] == "":   # said with the unit it was read in: "36 in"
        rail_text = f"{rail_text.strip()} {rocket.length_unit}"
    # The day, as fly takes it: --wind over the design's [launch] wind, its launcher's tilt, the site's air
    # (its gusts the wind check's: a bare 0.3 read as 30 %, said as fly)
    angle_given = (day or {}).get("angle") is not None
    day = day_launch(design, rocket, rail, flight_wind_text, site_text, temperature, **(day or {}))
    air = day.atmosphere
    wind = wind_limit(wind_limit_text, rocket.length_unit)
    options = {"alpha": alpha} if alpha is not None else {}
    try:
        result = analyze(rocket, mach=mach, cg=cg, thresholds=thresholds(min_margin, max_margin), **options)
    except NotCovered as exc:   # (stubby fins past Mach 0.9: no fin CP there)
        raise InputError(str(design or ""), "--mach", f"{mach:g}: {exc}") from None
    if compare:
        from ..inputs.ork import compare_with_openrocket
        result = compare_with_openrocket(result, config=config)
    vehicle = None   # with a motor: one for the max-Mach flight, the rail exit and the recovery flight
    flies = rocket.motor is not None and rocket.flies_whole   # a part or a mass missing: another rocket would fly
    if flies:
        result, vehicle = add_flight_margins(result, rail, cg, design, air)
        notes = ork_launch_notes(design, config, rail if rail_text is None else None,
                                 air.site_altitude if site_text is None else None,
                                 None if angle_given else math.degrees(day.angle),
                                 air.state(0.0).temperature if temperature is None else None,
                                 rail if rail_text is not None else None)
        if notes:   # with the OpenRocket comparison's lines (the report's method page), and on its summary page
            result.extras.setdefault("openrocket_lines", []).extend(notes)
            result.extras["launch_notes"] = notes
    staged, unflown, late = None, None, None
    if staged_inputs is not None and flies:
        from .fly_staged import LateStaging, NotWhole
        try:
            staged = staged_flight(design, staged_inputs, day)
        except NotWhole as exc:   # a stage of unknown mass alone: its margin and its recovery are not assessed
            unflown = exc.message
        except LateStaging as exc:   # no flight of it, but a no-go
            late = exc.facts
    # One rocket in the wind or off a tilted launcher; a staged design's flight there is the staged one (its boost
    # and upper stage).
    in_wind = wind_flight(rocket, day, cg) if flies_the_day(day) and staged is None and flies else None
    try:
        assessed = assess(result, rail_length=rail, wind_limit=wind, launch_cg=cg, wind_flight=in_wind, staged=staged,
                          vehicle=vehicle, unflown=unflown, day=day, late_staging=late, rail_text=rail_text)
    except ValueError as exc:     # the rail phase's fixed step diverged (flight.vehicle.DIVERGED)
        raise InputError(str(design or ""), "motor", str(exc)) from None
    # An .ork whose saved simulation flew in wind, none stated here: judged in that wind too (saved_wind.py), and
    # from its saved rod where that is shorter than the rail flown (saved_rod.py); not again in those runs themselves
    saved = saved_wind(design, config, flies and day.wind.calm, flight_wind_text) if own_launch else None
    rod = saved_rod(design, config, flies, given["rail_text"] is not None, rail) if own_launch else None
    if own_launch and flies:   # (none of its own, the file's others disagreeing: calm air, from the rail, said)
        assessed = with_split_warning(assessed, design, config, not (day.wind.calm and flight_wind_text is None),
                                      given["rail_text"] is not None, rail)
    if saved is not None and assessed.ready != "no-go":
        wind_text, windy_day = day_of(*saved, day_given)
        windy = run(given_rocket, **given, flight_wind_text=wind_text, day=windy_day, own_launch=False)
        assessed = with_saved_wind(assessed, windy, *saved, whose(design, config))
    if rod is None or assessed.ready == "no-go":
        return assessed
    wind_text, rod_day = day_of(*saved, day_given) if saved is not None else (flight_wind_text, day_given)
    short = run(given_rocket, **{**given, "rail_text": f"{rod:.4g} m"}, flight_wind_text=wind_text, day=rod_day,
                own_launch=False)
    return with_saved_rod(assessed, short, rod, rail, "" if saved is None else options_text(*saved),
                          whose(design, config))


def _option_name(name: str) -> str:
    """A parameter's option as typed ("wind_from_text" → "--wind-from")."""
    return "--" + name.removesuffix("_text").replace("_", "-")


def staged_flight(design, staged_inputs, launch):
    """The staged flight of a multi-stage DESIGN on the day's ``launch`` (a flight.rail.Launch: its rail, tilt,
    wind and air, as fly takes them; None for one that does not fly staged): its last upper stage's recovery is
    what the recovery checks are about, not the stack's booster charge; in a wind, its boost and upper stage give
    the margin in the wind. (A tilted rail was flown vertical here: a GO where fly deployed at 28.9 m/s.)"""
    from .fly_staged import fly_staged_design, is_staged
    inputs, motor_specs = staged_inputs
    if design is None or not is_staged(design, inputs):
        return None
    from ..flight import drag as drag_mod
    return fly_staged_design(design, inputs, motor_specs, launch, drag_mod.build, None, None, "rigid")[2]


def wind_limit(text: str | None, length_unit: str | None = None) -> float:
    """--wind-limit in m/s (default 20 mph); a bare number is in m/s (asked for its unit in a design of inches or
    feet, ``length_unit``: limits.check_bare_wind)."""
    from ..envelope import WIND_LIMIT
    return WIND_LIMIT if text is None else parse_speed(text, "--wind-limit", "wind_limit", length_unit)


def _mach_sweep(rocket, design):
    """CNα and CP against Mach 0–3 (aero/mach_sweep.py); a geometry outside its methods is the option's error."""
    from ..aero.mach_sweep import default_machs, mach_sweep
    try:
        return mach_sweep(rocket, default_machs())
    except ValueError as exc:
        raise InputError(str(design or ""), "--mach-sweep", str(exc)) from None
