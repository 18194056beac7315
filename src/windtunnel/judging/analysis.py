"""A file judged as ``windtunnel analyze`` judges it, from the options as typed: its analysis, its margins in
flight, its checks (in the day's wind, an .ork's saved wind and rod), a staged design's stages. analyze, report,
the .ork's other configurations and batch's rows all judge with it."""
from __future__ import annotations

import math

from ..errors import InputError
from ..typed_lengths import balance_point
from .load import parse_speed
from .ork_notes import ork_launch_notes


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


def judged(path, rocket, inputs, motor_specs=(), mach=0.3, min_margin=1.0, max_margin=3.0, **options):
    """(the Analysis of ``rocket``, read from ``path`` with the input options ``inputs`` and ``motor_specs``, as
    analyze judges it, its flight configurations): ``run``'s, and of a multi-stage design each upper flight
    configuration's margin too, the worst governing (a stack stable on the pad, its sustainer unstable, is no-go).
    ``options``: ``run``'s others, as typed. (analyze, and each row of analyze --all-configs)"""
    from .. import configurations
    from ..checks.stages import with_configurations
    from . import stages as stage_configs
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
    from .day import day_launch, design_rail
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
        from .staged import LateStaging, NotWhole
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


def staged_flight(design, staged_inputs, launch):
    """The staged flight of a multi-stage DESIGN on the day's ``launch`` (a flight.rail.Launch: its rail, tilt,
    wind and air, as fly takes them; None for one that does not fly staged): its last upper stage's recovery is
    what the recovery checks are about, not the stack's booster charge; in a wind, its boost and upper stage give
    the margin in the wind. (A tilted rail was flown vertical here: a GO where fly deployed at 28.9 m/s.)"""
    from .staged import fly_staged_design, is_staged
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

