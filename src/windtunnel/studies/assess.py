"""One design assessed as ``windtunnel analyze`` assesses it, for a study's row: the static analysis, and with
a motor the rail exit and the margins at max Mach and max q, which the verdict weighs too."""
from __future__ import annotations

from dataclasses import dataclass, replace

from .. import kept
from ..analysis import analyze
from ..checks import assess as go_no_go
from ..checks.wind import flies_the_day, wind_flight
from ..envelope import WIND_LIMIT
from ..flight import drag
from ..flight.atmosphere import Atmosphere
from ..flight.max_mach import add_max_mach
from ..flight.vehicle import vehicle_of
from ..stability import Thresholds


@dataclass(frozen=True)
class Conditions:
    """What ``analyze``'s options set: Mach, the verdict's thresholds, the launch rail, the site's air."""
    mach: float = 0.3
    min_margin: float = 1.0
    max_margin: float = 3.0
    wind_limit: float = WIND_LIMIT   # --wind-limit: the crosswind the envelope and a slow departure are held to
    rail_length: float = 1.0
    rail_given: bool = False   # --rail given: it overrides a design's own [launch] rail_length
    atmosphere: Atmosphere = Atmosphere()   # the standard day at sea level unless the design's [launch] says
    # The design's [launch] wind and launcher tilt (a flight.rail.Launch; None: still air, a vertical rail), checked
    # against the safety code, and flown in, as analyze checks and flies them
    day: object = None
    cg: float | None = None   # --cg: a measured balance point (m from the nose tip) the margins and flights take


def with_own_launch(conditions: Conditions, launch: dict) -> Conditions:
    """The conditions on a design's own ``[launch]`` rail (``launch``: its table in SI) unless --rail gave one,
    in its site's air (site_altitude, temperature), as analyze and fly take them, and on its day (wind, tilt)."""
    from ..flight.rail import Launch, site_air
    c = replace(conditions, atmosphere=site_air(launch))
    if launch.get("wind") or launch.get("rail_angle"):
        c = replace(c, day=Launch.from_conditions(launch))
    if c.rail_given or "rail_length" not in launch:
        return c
    return replace(c, rail_length=launch["rail_length"])


def assess(rocket, conditions: Conditions = Conditions(), vehicle=None, stack=None, flown=None, summary: bool = True):
    """The ``Analysis`` the analyze command shows (ValueError: a flight past the Mach range covered).
    ``vehicle``: ``vehicle_for``'s, made beforehand (a sweep chunk's, its flights flown in lock-step).
    ``stack``: a design that flies staged, its staged flight's pieces (``inputs.staged.stack``): as analyze, its
    recovery checks are its staged flight's (its last upper stage's charge, not the stack's booster's).
    ``flown``: that staged flight flown beforehand (``staged_steps``: a sweep chunk's together), or what stopped it.
    ``summary``: the report's summary lines of its flights too, and analyze's CP at 90° (a sweep's row reads none: it
    makes none)."""
    c = conditions
    if c.cg is not None:   # as analyze --cg: the flights and checks see the rocket the analysis judges
        from ..inputs.mesh.construction import measured
        rocket = measured(rocket, c.cg, str(rocket.source or ""))
    result = analyze(rocket, mach=c.mach, cg=c.cg, thresholds=Thresholds(0.0, c.min_margin, c.max_margin),
                     high_alpha=summary)
    return checked(result, c, vehicle, stack, flown, rocket, summary)


def checked(result, conditions: Conditions, vehicle=None, stack=None, flown=None, rocket=None, summary: bool = True):
    """``result`` (an ``Analysis`` of ``conditions``' Mach and CG) with the flights and checks analyze adds: its
    margins at max Mach and max q, the rail exit, the envelope, the day's wind, the checks and go / no-go
    (``assess``'s, and ``windtunnel.report`` of an ``Analysis`` that has none). ``rocket``: the one analysed
    (default: ``result``'s); ``summary``: as ``assess``'s."""
    c, rocket = conditions, rocket if rocket is not None else result.rocket
    vehicle = vehicle or vehicle_for(rocket, c)
    if vehicle is not None:
        result = add_max_mach(result, c.rail_length, launch_cg=c.cg, vehicle=vehicle, summary=summary)
    staged, unflown, late = (staged_flight(stack, c, flown) if stack is not None and vehicle is not None
                             else (None, None, None))
    # in the day's wind or off its tilted launcher, as analyze: the margin at the angle of attack it reaches, its
    # recovery (a staged design's is its staged flight's, flown on that day)
    in_wind = (wind_flight(rocket, replace(c.day, rail_length=c.rail_length, atmosphere=c.atmosphere), c.cg)
               if stack is None and vehicle is not None and flies_the_day(c.day) else None)
    # the rail exit, envelope, checks and ready
    return go_no_go(result, rail_length=c.rail_length, wind_limit=c.wind_limit, launch_cg=c.cg, vehicle=vehicle,
                    staged=staged, unflown=unflown, day=c.day, wind_flight=in_wind, late_staging=late, summary=summary)


def staged_flight(stack, conditions: Conditions, flown=None):
    """(the staged flight of ``stack``'s pieces in the day's wind and the site's air, None, None) as analyze flies
    it; (None, why, None) when a stage flying or falling alone is not whole: its recovery is then not assessed;
    (None, None, (check name, its why)) when it stages only after the stack's apogee: a no-go. ``flown``: the
    value of ``staged_steps`` already flown, or the exception it raised (raised here)."""
    from ..flight.rigid import drive
    from ..flight.staging import LateStaging, NotWhole
    try:
        if flown is None:
            flown = drive(staged_steps(stack, conditions))
        elif isinstance(flown, BaseException):
            raise flown
        return flown, None, None
    except NotWhole as exc:
        return None, str(exc), None
    except LateStaging as exc:
        return None, None, exc.facts


def staged_steps(stack, conditions: Conditions, checks_only: bool = False):
    """``staged_flight``'s flight as steps (``flight.rigid.drive``); ``checks_only``: one only the checks read
    (``staging.fly_staged_steps``': a sweep's rows, which write no report of it)."""
    from ..flight.staging import fly_staged_steps
    from ..flight.trajectory import Launch
    launch = Launch(rail_length=conditions.rail_length, atmosphere=conditions.atmosphere)
    if conditions.day is not None:   # as analyze's staged flight: the day's wind and launcher tilt
        launch = replace(conditions.day, rail_length=conditions.rail_length, atmosphere=conditions.atmosphere)
    return fly_staged_steps(*stack, launch, drag_of, checks_only=checks_only)


def vehicle_for(rocket, conditions: Conditions):
    """The one vehicle, in the site's air, of the assessment's flights (the max-Mach flight, the rail exit and
    the recovery flight); None without a motor or, as analyze, with a part or a mass missing (it would fly
    another rocket)."""
    if rocket.motor is None or not rocket.flies_whole:
        return None
    return vehicle_of(rocket, conditions.atmosphere, drag_of(rocket))


def drag_of(rocket):
    """``flight.drag.build(rocket)`` (a pure function of it), kept with the rocket: its assessment's vehicle and a
    staged design's flight of the stack share it (both modules imported with this one's own imports: an import
    in here cost more than the look-up, asked several times per flight of a staged sweep's variant)."""
    return kept.on(rocket, "drag build-up", lambda: drag.build(rocket))


def assess_file(path, rocket, conditions: Conditions):
    """``rocket``, read from the file ``path``, assessed as analyze assesses it: a file that flies staged with its
    staged flight's recovery checks, and each upper configuration's margin (batch's row, ``windtunnel.assess``)."""
    from ..inputs import load, stage_count, staged
    stack = staged.stack(path) if staged.flies_staged(path) else None
    return with_upper_stages(assess(rocket, conditions, stack=stack), stage_count(path),
                             lambda k: load(path, stage=k), conditions)


def with_saved_wind(path, rocket, result, conditions: Conditions, config: str | None = None):
    """``result`` (``assess_file``'s, of calm air) with analyze's ``saved_wind`` failure: an .ork whose saved
    simulation of the configuration flew in wind, judged in that wind too where the day gives none
    (saved_wind.py). A batch row of the 3D-printable example read a bare go where analyze leads with
    "NO-GO in the wind of OpenRocket's saved simulation" (0.64 cal there). ``config``: the motor configuration whose
    saved runs are read, as --config names it (None: the file's default)."""
    from ..flight.rail import Launch
    from ..saved_wind import as_read, saved_wind, whose, with_saved_wind as warned, with_split_warning
    calm = conditions.day is None or conditions.day.wind.calm
    flies = rocket.motor is not None and rocket.flies_whole and calm
    if rocket.motor is not None and rocket.flies_whole:   # (none of its own, the file's others disagreeing: said)
        result = with_split_warning(result, path, config, not calm, conditions.rail_given, conditions.rail_length)
    saved = saved_wind(path, config, flies, None)
    if saved is None or result.ready == "no-go":
        return result
    # the wind as analyze judges it there: read from its --wind and --turbulence as typed, at 10 m on the power-law
    # profile
    speed, turbulence = as_read(*saved)
    day = Launch.from_conditions({"wind": speed, "turbulence": turbulence})
    windy = assess_file(path, rocket, replace(conditions, day=day))
    return warned(result, windy, *saved, whose(path, config))


def with_saved_rod(path, rocket, result, conditions: Conditions, config: str | None = None):
    """``result`` (``with_saved_wind``'s) with analyze's ``saved_rod`` failure: an .ork whose saved simulations of
    the configuration launched from a rod shorter than the rail assessed, judged from that rod too (in the saved
    wind too, where the day gives none), unless a rail was given (``rail_given``; saved_rod.py). ``config``: as
    ``with_saved_wind``'s."""
    from ..flight.rail import Launch
    from ..saved_rod import saved_rod, with_saved_rod as warned
    from ..saved_wind import as_read, options_text, saved_wind, whose
    flies = rocket.motor is not None and rocket.flies_whole
    rod = saved_rod(path, config, flies, conditions.rail_given, conditions.rail_length)
    if rod is None or result.ready == "no-go":
        return result
    wind = saved_wind(path, config, flies and (conditions.day is None or conditions.day.wind.calm), None)
    day = conditions.day if wind is None else Launch.from_conditions(dict(zip(("wind", "turbulence"), as_read(*wind))))
    short = assess_file(path, rocket, replace(conditions, rail_length=rod, day=day))
    return warned(result, short, rod, conditions.rail_length, "" if wind is None else options_text(*wind),
                  whose(path, config))


def with_upper_stages(result, n: int, load_stage, conditions: Conditions = Conditions()):
    """A multi-stage rocket's assessment (``n`` stages; ``load_stage(k)``: the Rocket of stages 1…k) with each
    upper flight configuration's margin checked and the worst governing, as ``analyze`` gives it."""
    if n < 2:
        return result
    from .. import configurations
    from ..checks.stages import with_configurations
    c = conditions
    # (the configurations' own analyses are not kept: only what with_configurations reads of them is made; each
    # kept on its Rocket, which a sweep chunk's variants share where they leave its stages alone)
    static = configurations.static(c.mach, c.min_margin, c.max_margin, margins_only=True)
    key = ("upper configuration's margins", c.mach, c.min_margin, c.max_margin)
    return with_configurations(result, configurations.each(n, load_stage, lambda r: kept.on(r, key, lambda: static(r)),
                                                           full=result))[0]
