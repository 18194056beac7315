"""The safety code's checks (safety_code.py, launch_site.py, launch_rules.py): the rocket's class, a high-power
rocket's lift-off weight, the launch site's smallest side, and the day's wind and launcher tilt."""
from __future__ import annotations

import math

from .. import kept
from ..sided import sided
from ..analysis import assessed
from ..flight.atmosphere import G0
from ..launch_site import launch_site
from ..plausibility.mass_units import outweighing_slip
from ..safety_code import LAUNCH_MASS, classify
from .check import Check, _sentence
from .wind import _wind_of
from .climb import _unit_first


def _lift_off_mass(a) -> float | None:
    """The rocket's lift-off mass where analyze gives one (None: its mass missing, or the model not of the whole
    rocket: the parts modelled weigh less than it)."""
    return a.launch.mass if assessed(a.rocket, "launch.mass") else None


def high_power(rocket, launch_mass: float | None) -> bool:
    """Whether the rocket is high power (NFPA 1127) by every motor it carries and its lift-off mass
    (safety_code.classify)."""
    return _class_of(rocket, launch_mass).rocket_class == "high_power"


def _day(a, day, wind_limit: float, rail_length: float) -> list[Check]:
    """The day's wind and the launcher's tilt against the safety code's limits (launch_rules.py): a high-power
    rocket's launcher is held to 20°, a model rocket's (or one of unknown class) to 30°; the wind named at its
    height, and its mean at the rail's top (gust.rail_top)."""
    from ..launch_rules import day_rules
    rules = day_rules(day.wind.speed, math.degrees(day.angle), high_power(a.rocket, _lift_off_mass(a)), wind_limit,
                      day.wind.turbulence, wind_aloft(a.rocket, day.wind, rail_length, day.angle))
    return [Check(r.name, "fail" if not r.ok else "warn" if r.warn else "pass",
                  f"{sided(r.value, r.bound, 1, 'at_most')} m/s" if r.unit == "m/s" else
                  f"{sided(r.value, r.bound, 0, 'at_most')}°",
                  f"≤ {r.bound:.1f} m/s" if r.unit == "m/s" else f"≤ {r.bound:.0f}°", r.value, r.bound, r.unit,
                  _sentence(r.sentence), "at_most") for r in rules]


def wind_aloft(rocket, wind, rail_length: float, angle: float) -> tuple:
    """launch_rules.day_rules' ``aloft`` of ``wind`` on a launcher (``rail_length`` m, ``angle`` rad)."""
    from ..gust import rail_top
    return wind.reference_height, wind.mean_speed(rail_top(rocket, rail_length, angle)), wind.profile


def _class_of(rocket, launch_mass: float | None):
    """``safety_code.classify``, kept with the rocket: the class check and each canopy opening's ask it alike."""
    return kept.on(rocket, ("safety_code", launch_mass), lambda: classify(rocket, launch_mass))


def _safety_code(a, summary: bool = True) -> list[Check]:
    """The rocket's class (model rocket, NFPA 1122, or high power, NFPA 1127, with the certification level and FAA
    class): information, a warning when it cannot be told (a motor's propellant not given, a mass missing) or no
    certification level covers it; its numbers go in ``extras["safety_code"]`` (``summary``: else not, a sweep's
    row reads none). No motor and within 1,500 g: none (the motor check says there is none to class it by)."""
    found = _class_of(a.rocket, _lift_off_mass(a))
    if summary:
        a.extras["safety_code"] = found.to_dict()
    if a.rocket.motor is None and found.rocket_class is None:
        return []
    # high power by its lift-off mass alone, where bare masses read in g or oz are within a model rocket's
    hint = outweighing_slip(a.rocket, lambda shed: found.launch_mass - shed <= LAUNCH_MASS) \
        if found.exceeds == ("launch_mass",) else None
    code = Check.said("safety_code", "warn" if found.rocket_class is None or found.beyond or hint else "info", None,
                      None, "", lambda: (*found.words, _unit_first(found.sentence, hint)))
    weight = liftoff_weight(a.rocket, _lift_off_mass(a))
    return [code] + ([weight] if weight is not None else [])


def _launch_site(a, flight) -> list[Check]:
    """The smallest side of the launch site the safety code asks for (launch_site.py), by every motor's total
    installed impulse and the class ``_safety_code`` found; half the ``flight``'s apogee for a high-power rocket, and
    where a flight in a wind lands. Information (the field is not known here), a warning where that flight lands
    beyond half the side from the pad: off a field of that size. None without a motor."""
    check = launch_site_check(a.rocket, _lift_off_mass(a), flight)
    return [] if check is None else [check]


def launch_site_check(rocket, launch_mass: float | None, flight) -> Check | None:
    """``_launch_site``'s check of the ``rocket`` weighing ``launch_mass`` (kg; None: not known) and its ``flight``
    (None: not flown): analyze's, and fly's where it warns (a landing off the field). None without a motor."""
    found = _class_of(rocket, launch_mass)
    apogee = flight.apogee.altitude if flight is not None else None
    # where it lands, when that is off the pad: in a wind, or off a tilted launcher in still air (a 30° launcher
    # landed the Alpha 270 m out, beyond the 61 m to a 400 ft field's edge); a plumb still-air flight's 1e-14 m not
    off = flight is not None and (_wind_of(flight) > 0 or flight.landing.distance >= 0.5)
    landing = (flight.landing.distance, _wind_of(flight)) if off else None
    site = launch_site(found, apogee, landing) if rocket.motor is not None else None
    if site is None:
        return None
    shown = f"{site.feet:,.0f} ft" if site.feet is not None else "not known"
    return Check("launch_site", "warn" if site.beyond else "info", shown, "smallest side", site.metres, None, "m",
                 site.sentence)


def off_the_field(rocket, launch_mass: float | None, flight) -> str | None:
    """fly's words for a ``flight`` in a wind, or off a tilted launcher, that lands beyond half the launch site's
    smallest side from the pad (``launch_site_check``'s warning, as analyze gives it); None where it lands within
    it, or at the pad."""
    check = launch_site_check(rocket, launch_mass, flight)
    return check.message if check is not None and check.status == "warn" else None


def liftoff_weight(rocket, launch_mass: float | None) -> Check | None:
    """The ``liftoff_weight`` check of a high-power rocket weighing ``launch_mass`` (kg; None: not known): analyze's
    and fly's. None: no motor, not high power, or its mass not known."""
    found = _class_of(rocket, launch_mass)
    if found.rocket_class != "high_power" or found.launch_mass is None or rocket.motor is None:
        return None
    return _liftoff_weight(found, rocket)


def _liftoff_weight(found, rocket) -> Check:
    """A high-power rocket's lift-off weight against the average thrust of the motors lit on the pad: the NAR High
    Power Rocket Safety Code allows a third of it at most (safety_code.HIGH_POWER_THRUST_TO_WEIGHT); a 2.09 kg
    rocket on an H55W (58.6 N) read GO."""
    from ..safety_code import HIGH_POWER_THRUST_TO_WEIGHT as LEAST, pad_thrust
    thrust, weight = pad_thrust(found), found.launch_mass * G0
    ratio = thrust / weight
    hint = None if ratio >= LEAST else \
        outweighing_slip(rocket, lambda shed: thrust >= LEAST * (found.launch_mass - shed) * G0)

    def texts() -> tuple[str, str, str]:
        shown = sided(ratio, LEAST, 1, "at_least")   # (2.96 is not "3.0" beside "≥ 3")
        lit = [m for m in found.motors if m.role == "burning"]
        said = (f"The {' + '.join(m.words for m in lit)} average{'s' * (sum(m.count for m in lit) == 1)} "
                f"{thrust:.0f} N, {shown} times the {found.launch_mass:.2f} kg lift-off weight ({weight:.1f} N)")
        if ratio >= LEAST:
            return shown, f"≥ {LEAST:g}", f"{said}: at least {LEAST:g}, as the NAR High Power Rocket Safety Code " \
                "asks."
        return shown, f"≥ {LEAST:g}", _unit_first(
            f"{said}: the NAR High Power Rocket Safety Code allows a lift-off weight of a third of it at most "
            f"({thrust / LEAST / G0:.2f} kg): a lighter rocket or a motor with more thrust.", hint)
    return Check.said("liftoff_weight", "pass" if ratio >= LEAST else "fail", ratio, LEAST, "", texts, "at_least")
