"""The launch the Python API assesses and flies a design from: the caller's ``Launch``, checked against the limits
the commands hold --rail, --angle, --wind and the site to (limits.py), else the Rocket's own (its design file's
``[launch]``, ``Rocket.launch_table``), read as ``windtunnel analyze`` and ``windtunnel fly`` read the file's."""
from __future__ import annotations

import math
from . import limits
from .api_args import real
from .errors import InputError


def own_conditions(rocket) -> dict:
    """The rocket's own launch conditions (SI), a direction or gusts of no wind refused as analyze refuses them."""
    from .inputs.design.launch import refuse_wind_dropped
    own = rocket.launch_conditions
    refuse_wind_dropped(own, rocket.source)
    return own


def flight_launch(rocket, launch=None):
    """The ``Launch`` ``windtunnel.fly`` flies ``rocket`` from: ``launch``, else the rocket's own, as fly does."""
    from .flight.rail import Launch
    return checked(launch) if launch is not None else Launch.from_conditions(own_conditions(rocket))


def assessed_conditions(rocket, launch=None):
    """The ``studies.assess.Conditions`` ``windtunnel.assess`` judges ``rocket`` in: ``launch``'s rail, air, wind and
    tilt (the whole launch, as --rail, --site-altitude and --wind replace the file's), else the rocket's own."""
    from .studies.assess import Conditions, with_own_launch
    if launch is None:
        return with_own_launch(Conditions(), own_conditions(rocket))
    launch = checked(launch)
    day = launch if not launch.wind.calm or launch.angle != 0.0 else None   # (with_own_launch's rule)
    return Conditions(rail_length=launch.rail_length, rail_given=True, atmosphere=launch.atmosphere, day=day)


def tilt_note(launch) -> tuple[str, ...]:
    """The note a caller's tilted ``launch`` adds to the warnings of fly and assess: its angle in radians, as
    degrees (a Launch's bearing and its wind's are degrees; 0.5 meant as 0.5° leans it 28.6°, inside every limit)."""
    if launch is None or launch.angle == 0.0:
        return ()
    rad = launch.angle
    return (f"Launch.angle {rad:.4g} rad = {math.degrees(rad):.1f}° from the vertical (a Launch's angle is in "
            f"radians; Launch(angle_deg={math.degrees(rad):.3g}) gives it in degrees)",)


def number(value, name: str, field: str, what: str = "a number in SI units") -> float:
    """``value``, a number in SI (``what``: its unit, as a refusal says it), within ``limits.RANGES[name]``; else an
    ``InputError`` naming ``field``."""
    return limits.check(name, real(value, field, what), "", field)


def checked(launch):
    """``launch`` (a ``flight.trajectory.Launch``) if each of its numbers is one the command line takes."""
    from .flight.atmosphere import Atmosphere
    from .flight.rail import Launch, site_dict
    if not isinstance(launch, Launch):
        raise InputError("", "launch", f"expected a windtunnel.flight.trajectory.Launch, got {launch!r}"[:200])
    number(launch.rail_length, "rail_length", "launch.rail_length")
    try:
        limits.check("rail_angle", math.degrees(real(launch.angle, "launch.angle", "a number of radians")), "",
                     "launch.angle")
    except InputError as exc:   # (the limit is in degrees, as --angle's; a Launch's angle is in radians)
        raise InputError("", "launch.angle", f"{launch.angle:g} rad: {exc.message}") from None
    if launch.bearing is not None:
        limits.check_bearing("rail_bearing", real(launch.bearing, "launch.bearing", "degrees"), "", "launch.bearing")
    from .flight.wind import Wind
    if not isinstance(launch.wind, Wind):   # (a bare 5 is refused, not read: m/s, or a Wind's gusts and bearing?)
        raise InputError("", "launch.wind", f"expected a windtunnel.flight.wind.Wind, such as Wind(speed=5) for "
                                            f"5 m/s, got {launch.wind!r}"[:200])
    wind = launch.wind
    number(wind.speed, "wind_speed", "launch.wind.speed")
    limits.check_bearing("wind_from", real(wind.from_bearing, "launch.wind.from_bearing", "degrees"), "",
                         "launch.wind.from_bearing")
    number(wind.reference_height, "wind_height", "launch.wind.reference_height")
    number(wind.turbulence, "turbulence", "launch.wind.turbulence")
    from .api_args import option
    option("seed", wind.seed, "launch.wind.seed")   # as --seed: from 0
    if wind.calm and wind.turbulence > 0:   # as fly's --turbulence of no --wind: gusts of no wind, dropped in silence
        raise InputError("", "launch.wind.turbulence", "of no wind: give its speed too (Wind(speed=…)), or leave "
                                                       "it out")
    if not isinstance(launch.atmosphere, Atmosphere):
        raise InputError("", "launch.atmosphere", f"expected a windtunnel.flight.atmosphere.Atmosphere, got "
                                                  f"{launch.atmosphere!r}"[:200])
    site = site_dict(launch.atmosphere)
    number(site["site_altitude"], "site_altitude", "launch.atmosphere.site_altitude")
    number(site["ground_temperature_c"], "site_temperature", "launch.atmosphere (its ground temperature, °C)")
    return launch
