"""The smallest side of the launch site the safety codes ask for, from the rocket's total installed impulse (every
motor it carries: a cluster's, every stage's, side boosters') and its class (``safety_code.classify``).

- A model rocket: the NAR Model Rocket Safety Code's Launch Site Dimensions table (NFPA 1122 the same), by total
  installed impulse: up to 1.25 N·s 50 ft, 2.5 100 ft, 5 200 ft, 10 400 ft, 20 500 ft, 40 to 160 1,000 ft, 320
  (two Gs) 1,500 ft.
- A high-power rocket: the minimum launch site dimensions by total installed impulse (NFPA 1127's table, which
  Tripoli's code follows; H 1,500 ft, I 2,500, J and K 5,280, L 10,560, M 15,840, N 21,120, O 26,400 ft), and the
  NAR High Power Rocket Safety Code's Launch Site rule: at least 1,500 ft "or one-half of the maximum altitude to
  which rockets are allowed to be flown at that site, whichever is greater": half the flight's apogee, where it
  is flown, is the least that rule allows it; "or 1000 feet for rockets with a combined total impulse of less than
  160 N-sec, a total liftoff weight of less than 1500 grams, and a maximum expected altitude of less than 610
  meters" (a high-power rocket by its propellant or thrust alone), its impulse a certified G's at most.
The field itself is not known here: the figure is information for the range safety officer, not a check passed; a
flight in the wind that lands beyond half that side from the pad (standing at the field's middle) lands off such a
field, which is a warning.
"""
from __future__ import annotations

from typing import NamedTuple

from . import kept
from .model import class_letter, impulse_class_number

FOOT = 0.3048   # m
# (total installed impulse at most, N·s; smallest side, ft)
MODEL_SITE = ((1.25, 50), (2.5, 100), (5.0, 200), (10.0, 400), (20.0, 500), (40.0, 1000), (80.0, 1000),
              (160.0, 1000), (320.0, 1500))
HIGH_POWER_SITE = ((320.0, 1500), (640.0, 2500), (1280.0, 5280), (2560.0, 5280), (5120.0, 10560),
                   (10240.0, 15840), (20480.0, 21120), (40960.0, 26400))
SMALL_HIGH_POWER = (160.0, 1.5, 610.0, 1000)   # N·s, kg, m apogee: under all three, 1,000 ft (NAR HPR code)


class Site(NamedTuple):
    feet: float | None      # the smallest side asked for, ft (None: not known, or past the tables)
    sentence: str           # what it rests on, for the range safety officer
    beyond: bool = False    # a flight lands farther from the pad than half that side: off such a field

    @property
    def metres(self) -> float | None:
        return None if self.feet is None else self.feet * FOOT


def _by_impulse(table, impulse: float) -> float | None:
    return next((feet for top, feet in table if impulse <= top), None)


def _ft_m(feet: float) -> str:
    return f"{feet:,.0f} ft ({feet * FOOT:.0f} m)"


def launch_site(found, apogee: float | None = None, landing: tuple[float, float] | None = None) -> Site | None:
    """The launch site ``found`` (a ``safety_code.Classification``) asks for: ``apogee`` the flight's, m above the
    site (None: not flown); ``landing`` (m from the pad, the wind's m/s: 0 in still air, off a tilted launcher)
    where a flight lands away from the pad. None: no motor."""
    site = _asked(found, apogee)
    if site is None or site.feet is None or landing is None:
        return site
    distance, wind = landing
    half = site.feet * FOOT / 2   # the pad at the field's middle: half its smallest side to the edge
    where = f"{f'in the {wind:.1f} m/s wind' if wind > 0 else 'in still air'} it lands {distance:.0f} m from the pad"
    if distance <= half:
        return Site(site.feet, f"{site.sentence[:-1]}; {where}.")
    return Site(site.feet, f"{where[0].upper()}{where[1:]}, beyond half ({half:.0f} m) the {_ft_m(site.feet)} "
                           f"side of the site it needs, off such a field: {site.sentence[0].lower()}"
                           f"{site.sentence[1:]}", True)


def _asked(found, apogee: float | None) -> Site | None:
    """``launch_site`` without a landing."""
    if found.rocket_class == "model":   # (its site reads neither the apogee nor the lift-off mass)
        return _model_site(_ModelClass(found.motors, found.installed_impulse))
    return _site(found, apogee)


class _ModelClass(NamedTuple):
    """What the site of a model rocket's class (a ``safety_code.Classification``) reads of it: its motors."""
    motors: tuple
    installed_impulse: float | None
    rocket_class: str = "model"


@kept.by_value(16)   # a sweep's variants of one motor: one site, whatever each weighs and however high it flies
def _model_site(found: _ModelClass) -> Site | None:
    return _site(found, None)


def _site(found, apogee: float | None) -> Site | None:
    """``_asked``'s site of the class ``found``, the flight's ``apogee`` (m; None: not flown)."""
    if not found.motors:
        return None
    if found.installed_impulse is None:
        return Site(None, "Not known: a motor not found; the launch site's smallest side follows from the total "
                          "installed impulse (NAR safety code, NFPA 1127).")
    # (in the motors' certified impulses, as the class is: an I600R's curve's 640.14 N·s is an I's 640)
    impulse = sum(m.certified_impulse * m.count for m in found.motors)
    total = f"{found.installed_impulse:.0f} N·s installed, class {class_letter(impulse_class_number(impulse))}"
    if abs(found.installed_impulse - impulse) >= 0.5:   # the curve's figure is not the one judged: said so
        total += f" (as certified, {impulse:.0f} N·s: what the codes' limits are read in)"
    high = _by_impulse(HIGH_POWER_SITE, impulse)
    if high is None:
        return Site(None, f"No code's table covers {total}: past O (40,960 N·s).")
    if found.rocket_class == "model":
        feet = _by_impulse(MODEL_SITE, impulse)
        said = f"At least {_ft_m(feet)} for {total} (NAR safety code)"
    else:
        impulse_under, mass_under, apogee_under, small = SMALL_HIGH_POWER
        # "less than 160 N·s" in the certified impulse, as the class is (NFPA 1125's classes end at their bound: a G
        # is 80.01–160.00 N·s): a G138T certified a G (its curve 166.7 N·s, held at the G's 160) was called class G
        # and denied the G's exception by a strict "<"
        if found.rocket_class == "high_power" and impulse <= impulse_under and found.launch_mass is not None and \
                found.launch_mass < mass_under and apogee is not None and 0 < apogee < apogee_under:
            return Site(small, f"At least {_ft_m(small)} for {total}, under 1,500 g and flying to {apogee:.0f} m, "
                               "under 610 m (NAR High Power Rocket Safety Code).")
        half = apogee / 2 / FOOT if apogee is not None and apogee > 0 else 0.0
        feet = max(high, half)
        said = f"At least {_ft_m(high)} for {total} (NFPA 1127; NAR High Power Rocket Safety Code)"
        if half > high:
            said += f", or half its {apogee:.0f} m apogee, which is more: {_ft_m(feet)}"
        elif half:
            said += f"; half its {apogee:.0f} m apogee is less"
        if found.rocket_class is None:   # not known whether a model rocket: the larger, and the model's beside it
            model = _by_impulse(MODEL_SITE, impulse)
            said = f"Its class unknown: {said[0].lower()}{said[1:]}" + \
                (f"; as a model rocket, {_ft_m(model)}" if model is not None else "")
    return Site(feet, said + ".")
