"""The launch day as typed (--rail, --wind, --site-altitude, --angle, …, over a design's [launch]) in SI, and a
motor's delay or plug beside it: what analyze, fly, report and the studies fly from."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from .. import limits, units
from ..errors import InputError
from ..typed_lengths import parse_length
from .load import parse_speed


def rail_length(text: str | None, default_unit: str = "m", rocket_length: float | None = None) -> float:
    """The --rail option in metres (default 1 m, the usual launch rod); a bare number is in the design's unit
    (in metres where there is no one design, as for batch and sweep), and one that reads there as a rail under half
    the rocket's length (``rocket_length``, m) where the other measuring system makes it a longer one is asked for its
    unit (``limits.rail_under_rocket``), as one that is no rail at all is."""
    from ..limits import IMPERIAL, RANGES, rail_under_rocket
    if text is None:
        return 1.0
    # every reading that is a rail named, the one a rail is measured in first (limits.rail_refused's)
    rail = parse_length(text, "--rail", default_unit, RANGES["rail_length"],
                        first="ft" if default_unit in IMPERIAL else "m")
    number, typed = units.split(text, "")   # (parse_length took it: a quantity)
    short = not typed and rocket_length is not None and rail_under_rocket(number, default_unit, rocket_length)
    if short:
        raise InputError("", "--rail", short)
    return rail


def design_rail(path, text: str | None, default_unit: str = "m", rocket_length: float | None = None) -> float:
    """The rail a design is launched from: --rail (``rail_length``), else its file's ``[launch] rail_length`` (as fly
    takes it), else 1 m. analyze's rail-exit speed, crosswind envelope and checks are those of the rail fly flies
    from."""
    if text is None:
        return _conditions(path, {}).get("rail_length", 1.0)
    return rail_length(text, default_unit, rocket_length)


def site_altitude(text: str, length_unit: str = "m", source: str = "") -> float:
    """The --site-altitude option in metres; a bare number is in the design's length unit, as its [launch]
    site_altitude is, and only where that is metres or feet (4600 in a foot design is 4600 ft in both; a bare 5280 in
    an inch design is refused in both, naming "5280 m" and "5280 ft", not flown as a 5 km site). ``source``: the
    file the rocket is read from, whose kind says what its unit is."""
    try:
        refused = limits.bare_site_refused(float(text.strip()), length_unit, _unit_said(source))
    except ValueError:
        refused = None                                          # it has a unit (or is no number: parse_length says)
    if refused:
        raise InputError("", "--site-altitude", refused)
    return parse_length(text, "--site-altitude", length_unit, limits.RANGES["site_altitude"],
                        readings=limits.HEIGHTS, kind="height")


def _unit_said(source: str) -> str:
    """What a rocket's length unit is, by the kind of file it is read from: an .ork's (OpenRocket stores metres)
    is the one its bare lengths are read in here, a mesh's is the mesh's, else the design's."""
    from ..inputs import MESH_SUFFIXES
    suffix = Path(source).suffix.lower()
    return ("the unit an .ork's bare lengths are read in here" if suffix == ".ork" else
            "the mesh's length unit" if suffix in MESH_SUFFIXES else "the design's length unit")


def wind_speed(text: str | None, length_unit: str | None = None) -> float | None:
    """--wind in m/s (None: not given); ``length_unit`` the design's (a bare wind in an inch design is asked for its
    unit, as its [launch] wind is)."""
    return None if text is None else parse_speed(text, "--wind", "wind_speed", length_unit)


def _bearing(text: str | None) -> float | None:
    """--wind-from in degrees: a number or a compass point (W: 270)."""
    if text is None:
        return None
    try:
        degrees = units.bearing(text)
    except units.UnitError as exc:
        raise InputError("", "--wind-from", str(exc)) from None
    return limits.check_bearing("wind_from", degrees, "", "--wind-from")


def _turbulence(text: str | None, wind: float | None, path=None) -> float | None:
    """--turbulence's intensity; ``wind``: --wind's (m/s; None: the design file's own, ``path``), the speed a
    gust speed given in its place is read over in the refusal."""
    from ..inputs.design.launch import turbulence_fraction
    if text is None:
        return None
    if wind is None and path is not None and Path(path).suffix.lower() == ".toml" and Path(path).is_file():
        from ..inputs.design.launch import launch_conditions
        try:
            wind = launch_conditions(path, wind_elsewhere=True).get("wind")
        except InputError:   # (the file's own slip is said where its table is read)
            wind = None
    return turbulence_fraction(text, "", "--turbulence", wind)


def bare_turbulence_said(text: str | None, value: float | None, path=None) -> None:
    """A bare --turbulence below 1, read as the fraction ``value``, said on stderr as dispersion says a bare spread
    it reads so (0.3 meant as 0.3 % flies gusts 100× too strong); with no --turbulence, the design file's (``path``)
    own [launch] turbulence so read, said alike. After refuse_without_wind, which refuses gusts of no wind in one
    line of its own."""
    from ..inputs.design.launch import launch_turbulence_note, turbulence_note
    note = turbulence_note(text, value, "--turbulence") if text is not None else launch_turbulence_note(path)
    if note:
        click.echo(f"windtunnel: warning: {note}", err=True)


def wind_height(text: str | None, length_unit: str) -> float | None:
    """--wind-height in metres (None: not given); a bare number is in the design's length unit, as --rail's and
    [launch] wind_height's are (a bare 10 in a mm file is refused, naming "10 m", in both)."""
    if not text:
        return None
    height = parse_length(text, "--wind-height", length_unit, limits.RANGES["wind_height"], readings=limits.HEIGHTS)
    try:   # a bare number (anemometers' heights are said in metres or feet: one in mm or inches is asked)
        asked = limits.bare_height_asked(float(text.strip()), length_unit, limits.RANGES["wind_height"])
    except ValueError:
        asked = None   # (a unit given)
    if asked:
        raise InputError("", "--wind-height", asked)
    return height


# The day's options beside --wind and the site's, fly's and analyze's (and report's): their names as ``day_launch``
# takes them
DAY_OPTIONS = ("angle", "wind_from_text", "wind_profile", "wind_height_text", "turbulence_text", "seed")


def day_launch(path, rocket, rail: float | None, wind_text: str | None, site_text: str | None,
               temperature: str | None, angle=None, wind_from_text=None, wind_profile=None, wind_height_text=None,
               turbulence_text=None, seed=None):
    """The Launch of the day the options state (``day_options``' as typed, --wind's, the site's, ``rail`` in m or
    None) over DESIGN's [launch] (``launch_from``): a bare --wind or --wind-height read in the ``rocket``'s length
    unit, a direction or gusts of no wind refused, a bare turbulence fraction said (fly's, analyze's, report's)."""
    wind = wind_speed(wind_text, rocket.length_unit)
    given = dict(rail_length=rail, rail_angle=angle, wind=wind,
                 wind_from=_bearing(wind_from_text), wind_profile=wind_profile,
                 wind_height=wind_height(wind_height_text, rocket.length_unit),
                 turbulence=_turbulence(turbulence_text, wind, path), seed=seed,
                 **site_given(site_text, temperature, rocket.length_unit, rocket.source))
    launch = launch_from(path, given)
    if wind_text is None:   # (a height or profile of no wind too: flown in still air, they said nothing)
        refuse_without_wind(launch, given["wind_from"] is not None, given["turbulence"],
                            given["wind_height"] is not None, wind_profile is not None)
    bare_turbulence_said(turbulence_text, given["turbulence"], path)
    from ..inputs.design.launch import launch_tilt_note
    if angle is None and (note := launch_tilt_note(path)):   # (a bare --angle's is said as it is read, Tilt)
        click.echo(f"windtunnel: warning: {note}", err=True)
    return launch


def site_given(site_text: str | None, temperature: str | None, length_unit: str = "m", source: str = "") -> dict:
    """The launch conditions --site-altitude and --temperature give (None: not given, the design's then);
    ``length_unit``: the design's, ``source`` its file (``site_altitude``)."""
    return {"site_altitude": None if site_text is None else site_altitude(site_text, length_unit, source),
            "temperature": None if temperature is None else limits.temperature_c(temperature, "", "--temperature",
                                                                                  length_unit)}


def _conditions(path, given: dict, wind_elsewhere: bool = True) -> dict:
    """The command-line options over the design file's [launch] table (SI); unless ``wind_elsewhere`` (a study's
    own --wind), a direction or gusts of the table's that no wind completes, the table's or --wind, are refused."""
    table = {}
    if path is not None and Path(path).suffix.lower() == ".toml" and Path(path).is_file():
        from ..inputs.design.launch import launch_conditions, wind_dropped
        table = launch_conditions(path, wind_elsewhere=True)
        merged = {**table, **{k: v for k, v in given.items() if v is not None}}
        dropped = None if wind_elsewhere else wind_dropped(merged)
        if dropped is not None and given.get(dropped) is None:   # (an option's own: its command says so)
            raise InputError(str(path), f"launch.{dropped}", "of no wind: give its speed too (wind = \"5 m/s\" "
                                                             "there, or --wind), or leave it out")
    return {**table, **{k: v for k, v in given.items() if v is not None}}


def refuse_without_wind(launch, direction: bool, turbulence: float | None, height: bool = False,
                        profile: bool = False) -> None:
    """--wind-from (``direction`` given), a --turbulence above 0, --wind-height or --wind-profile (``height``,
    ``profile`` given) when the launch, no --wind given, is in still air: dropped in silence, they were flown so
    (fly's, analyze's and dispersion's)."""
    if not launch.wind.calm:
        return
    for option, given in (("--wind-from", direction), ("--turbulence", bool(turbulence)),   # (--turbulence 0: still)
                          ("--wind-height", height), ("--wind-profile", profile)):
        if given:
            raise InputError("", option, "of no wind: give its speed too (--wind, or wind in the design's [launch])")


def launch_from(path: Path, given: dict, wind_elsewhere: bool = False):
    """The Launch: the command-line options over the design file's [launch] table over the defaults (its air
    from them too: the site's); ``wind_elsewhere``: the caller gives the wind (dispersion's --wind)."""
    from .. import limits
    from ..flight.trajectory import Launch
    c = _conditions(path, given, wind_elsewhere)
    if "wind_height" in c:
        limits.check("wind_height", c["wind_height"], "", "--wind-height")
    return Launch.from_conditions(c)


def delay_beside_motor(spec: str, motor, spec_delay: float | None, delay: float | None, stage: int | None = None) \
        -> tuple[float | None, float | None]:
    """(the delay flown, the adjustable delay it is drilled down from or None) of --delay beside ``--motor [STAGE=]
    SPEC`` (``motor``, naming ``spec_delay``), read as a design's [motor] delay beside its designation is
    (inputs/delay_beside.py): refused naming a plugged motor or another delay, with the alternatives the tool takes
    (looked up in the library for a bundled designation). No --delay: the one ``spec`` names. A bare motor file's
    (the delay its own designation names, motor_file.own_delay: "B6-4") is no delay the user wrote: --delay over it.
    """
    from ..inputs import motor_file, motors
    from ..inputs.delay_beside import beside
    if delay is None:
        return spec_delay, None
    if motor_file.looks_like_a_file(spec) and not motor_file.file_and_designation(spec):
        spec_delay = None
    try:
        return beside(spec, spec_delay, delay, motor, _wording(stage), None if _names_a_file(spec) else motors.find)
    except ValueError as exc:
        raise InputError("", "--delay", str(exc)) from None


def charge_for(path: Path, rocket, delay: float, motor_option: str = "--motor") -> None:
    """A --delay over a design whose motor is plugged (no ejection charge) flew a charge it lacks: refused, as
    --delay beside a --motor naming a plugged one is (inputs/delay_beside.py); ``motor_option``: how to give another
    motor ("--motor 1=…" for a staged design's last stage)."""
    from ..inputs.delay_beside import plugged_only
    if rocket.motor is not None and plugged_only(rocket.motor.motor):
        raise InputError(str(path), "--delay", f"{delay:g} s, but its motor, the {rocket.motor.motor.designation}, "
                                               "is plugged (no ejection charge): give one of them (the design's "
                                               f"motor without --delay, or {motor_option} with a motor that has a "
                                               "charge)")


def _names_a_file(spec: str) -> bool:
    """Whether ``--motor SPEC`` names a motor file (or FILE:DESIGNATION), not a bundled designation."""
    from ..inputs import motor_file
    return bool(motor_file.file_and_designation(spec) or motor_file.looks_like_a_file(spec))


def _wording(stage: int | None):
    """How --motor/--delay name a motor in advice (inputs/delay_beside.py): ``--motor STAGE=…`` for a stage."""
    from ..inputs.delay_beside import OPTION
    return OPTION if stage is None else dataclasses.replace(OPTION, stage=stage)


def plugged_motor(path: Path, rocket, spec: str | None = None, stage: int | None = None):
    """The rocket, its motor flown plugged for --delay P: ``--motor [STAGE=]SPEC``'s (refused where that names a
    delay, or is a single-use motor made only with delays), else the design's own (its delay given over)."""
    from ..inputs.delay_beside import as_plugged, plugged_beside
    from ..inputs.motors import split_designation
    if rocket.motor is None:
        return rocket
    try:
        if spec is None:
            motor = as_plugged(rocket.motor.motor)
        else:
            named = None if _names_a_file(spec) else spec
            motor = plugged_beside(named, split_designation(named)[1] if named else None, rocket.motor.motor,
                                   _wording(stage))
    except ValueError as exc:
        raise InputError(str(path) if spec is None else "", "--delay", str(exc).removeprefix("P, but ")
                         if spec is None else str(exc)) from None
    from ..flight.ejection import by_charge   # (an .ork's devices at apogee open without a charge)
    return by_charge(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor, delay=None,
                                                                          drilled_from=None)))

