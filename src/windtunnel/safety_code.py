"""Which safety code a rocket flies under, from every motor it carries: a model rocket (NFPA 1122) or a high-power
rocket (NFPA 1127) and the certification level its flyer needs, with its FAA class (14 CFR 101.22).

The rules, each from its text:

- NFPA 1122, Code for Model Rocketry (2018), §4.4.1: "A model rocket shall weigh no more than 1500 g (53 oz) at
  lift-off, including rocket propellant"; §4.4.2: "no more than 125 g (4.4 oz) of rocket propellant"; §4.5: "A model
  rocket's installed motor(s) shall produce a total impulse of no more than 320 N-sec". The NAR Model Rocket Safety
  Code ("Size") and the NAR sporting code (§3.3: "no more than a total of 125 grams" of propellant in its motors)
  say the same. Each motor a model rocket motor: no more than 160 N·s, averaging no more than 80 N (a G; NFPA 1125's
  motor definitions, which NFPA 1122 and 1127 share since 2013).
- NFPA 1127, Code for High Power Rocketry: a rocket beyond any of those limits is a high-power rocket, flown by a
  certified user.
- Certification (NAR and Tripoli high-power certification): Level 1 flies H and I motors, Level 2 J, K and L,
  Level 3 M, N and O, by the largest motor's impulse class; Tripoli bounds the total installed impulse the same way
  ("Level 1 Certification allows Tripoli members to fly High-Power Rockets with a total installed impulse up to 640
  Newton-seconds"; Level 2 5,120, Level 3 40,960 N·s). The level needed is the higher of the two; a high-power
  rocket on a G (heavy, or a G averaging over 80 N) needs Level 1, the lowest. Past O (40,960 N·s) no level covers it.
- 14 CFR 101.22 (FAA): Class 1, model rocket: "(1) Uses no more than 125 grams (4.4 ounces) of propellant; … (5)
  Weighs no more than 1,500 grams (53 ounces), including the propellant" (its material clauses, slow-burning
  propellant, paper, wood or plastic and no substantial metal, are not assessed here); Class 2, high-power: "a motor or
  motors having a combined total impulse of 40,960 Newton-seconds … or less"; Class 3, advanced high-power: any other.

A number the files do not give (a motor file without its propellant mass, a motor not found, a rocket whose mass is
missing, a bare mesh's mass only assumed) is said unknown, never taken as 0: the class is then unknown unless a limit
already known is passed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

from . import kept
from .sided import sided
from .model import (CERTIFIED_SPREAD, MotorMount, Rocket, certified_class_number, class_letter, class_top,
                    impulse_class_number, named_thrust)

MOTOR_IMPULSE = 160.0       # N·s, one model rocket motor at most (a G)
MOTOR_THRUST = 80.0         # N, one model rocket motor's average at most
INSTALLED_IMPULSE = 320.0   # N·s, every motor a model rocket carries together (NFPA 1122 §4.5)
PROPELLANT = 0.125          # kg, of propellant in a model rocket (NFPA 1122 §4.4.2; 14 CFR 101.22(a)(1))
LAUNCH_MASS = 1.5           # kg at lift-off, propellant included (NFPA 1122 §4.4.1; 14 CFR 101.22(a)(5))
# NAR High Power Rocket Safety Code (2012), 7 Size: "My rocket will not weigh more at liftoff than one-third of the
# certified average thrust of the high power rocket motor(s) intended to be ignited at launch."
HIGH_POWER_THRUST_TO_WEIGHT = 3.0
FAA_CLASS_2_IMPULSE = 40960.0   # N·s combined (14 CFR 101.22(b)); an O motor's top, where Level 3 ends
# (Tripoli) the total installed impulse each level flies: Level 1 up to an I's top, Level 2 an L's, Level 3 an O's
TRIPOLI_INSTALLED = ((1, 640.0), (2, 5120.0), (3, FAA_CLASS_2_IMPULSE))
# the largest motor's impulse class (A = 0) each level flies: H, I → 1; J, K, L → 2; M, N, O → 3 (NAR, Tripoli)
LEVEL_BY_CLASS = ((8, 1), (11, 2), (14, 3))
LEVEL_MOTORS = {1: "H and I motors, up to 640 N·s installed", 2: "J to L motors, up to 5,120 N·s",
                3: "M to O motors, up to 40,960 N·s"}


@dataclass(frozen=True)
class Carried:
    """``count`` identical motors the rocket carries (``mount.motor`` their sum), and how: ``role`` "burning"
    (lit on the pad), "unlit" (a stage above, or a second motor in the burning stage) or "pod" (side boosters)."""
    mount: MotorMount
    role: str
    # its numbers (cached_property): the class, the JSON row and the sentence ask each of them several times, and a
    # sweep's variants share their motors' (``_motor_terms`` is kept by value)

    @property
    def count(self) -> int:
        return self.mount.count

    @cached_property
    def impulse(self) -> float:
        """One motor's total impulse, N·s."""
        return self.mount.motor.total_impulse / self.count

    @cached_property
    def certified_class(self) -> int:
        """The impulse class one motor is certified in (``model.certified_class_number``): its designation's letter
        where its curve is within a measured curve's spread of it (an I600R's curve gives 640.14 N·s, 0.02 % over
        the I's 640), else its curve's."""
        return certified_class_number(self.mount.each, self.impulse)

    @cached_property
    def certified_impulse(self) -> float:
        """One motor's impulse as certified, N·s: its curve's, held inside its certified class's bounds (the
        class's top for an I600R's 640.14 N·s): what the limits on impulse (a model rocket's 320 N·s, Tripoli's
        installed totals) are measured in."""
        top = class_top(self.certified_class)
        return min(max(self.impulse, top / 2), top)

    @cached_property
    def class_note(self) -> str:
        """"the I600R is certified an I: its curve's 640.14 N·s is 0.02 % over the I's 640 N·s, …" where its
        certified class is not its curve's; "" otherwise."""
        own = impulse_class_number(self.impulse)
        if own == self.certified_class:
            return ""
        named, bound = class_letter(self.certified_class), self.certified_impulse
        side = "over" if own > self.certified_class else "under"
        return (f"the {self.mount.each} is certified in class {named}, as its designation names: its curve's "
                f"{self.impulse:.2f} N·s is {abs(self.impulse / bound - 1) * 100:.2g} % {side} the {named}'s "
                f"{bound:.0f} N·s, within the {CERTIFIED_SPREAD * 100:g} % a measured curve strays")

    @cached_property
    def average_thrust(self) -> float:
        """One motor's certified average thrust, N (``Motor.certified_average_thrust``: NFPA 1125's burn time)."""
        return self.mount.motor.certified_average_thrust / self.count

    @property
    def model_thrust(self) -> bool:
        """Whether its average is a model rocket motor's (at most ``thrust_limit``)."""
        return self.average_thrust <= self.thrust_limit

    @property
    def thrust_limit(self) -> float:
        """The most a model rocket motor of its name averages, N: MOTOR_THRUST, or CERTIFIED_SPREAD over it for one
        whose designation names at most that (NFPA 1125's motor code: the AeroTech G80's curve averages 80.2 N)."""
        named = named_thrust(self.mount.each)
        spread = 1 + CERTIFIED_SPREAD if named is not None and named <= MOTOR_THRUST else 1
        return MOTOR_THRUST * spread

    @cached_property
    def propellant(self) -> float | None:
        """One motor's propellant, kg, as its file gives it (the header's, else the fall of its tabulated mass
        through the burn); None when the file gives none (an .eng header's 0)."""
        m = self.mount.motor
        kg = m.propellant_mass if m.propellant_mass > 0 else \
            (m.mass_curve[0] - m.mass_curve[-1] if m.mass_curve else 0.0)
        return kg / self.count if kg > 0 else None

    @property
    def words(self) -> str:
        """"G80", "3 × G80" (a cluster), "2 × G80 in side pods", "H148R unlit" (not lit at launch)."""
        where = {"pod": " in side pods", "unlit": " unlit"}.get(self.role, "")
        return (f"{self.count} × {self.mount.each}" if self.count > 1 else self.mount.each) + where

    def to_dict(self) -> dict:
        """The JSON of one ``carried_motors`` row (docs/json.md): one motor's numbers, and how many (a new dict of
        ``_row``'s)."""
        return dict(self._row)

    @cached_property
    def _row(self) -> dict:
        return {"designation": self.mount.each, "count": self.count, "role": self.role,
                "class": class_letter(self.certified_class), "total_impulse": self.impulse,
                "average_thrust": self.average_thrust, "propellant_mass": self.propellant}


def carried(rocket: Rocket) -> tuple[Carried, ...]:
    """Every motor the rocket carries, each mount once: the burning one, every other stage's and a second motor in
    the burning stage (``unlit_motors``), and the side boosters' (``pod_motors``)."""
    return _motor_terms(rocket.motor, rocket.unlit_motors, rocket.pod_motors, rocket.motors_missing)[0]


@dataclass(frozen=True)
class Classification:
    """The rocket's class and what it rests on. ``exceeds``: the model-rocket limits it passes, each a word
    (``motor_impulse``, ``motor_average_thrust``, ``installed_impulse``, ``motor_propellant``, ``propellant``,
    ``launch_mass``); ``unknown``: what could not be read, each a phrase ("the X's propellant mass (its file gives
    none)"). ``rocket_class`` "model", "high_power" or None (unknown); ``level`` the certification needed (0: none;
    None: unknown, or past Level 3 when ``beyond``); ``faa_class`` 1–3 or None."""
    motors: tuple[Carried, ...]
    installed_impulse: float | None     # N·s, every motor carried (None: a motor not found)
    propellant: float | None            # kg, every motor's (None: one's unknown, or a motor not found)
    launch_mass: float | None           # kg, the rocket at lift-off with every motor (None: its mass is missing)
    exceeds: tuple[str, ...]
    unknown: tuple[str, ...]
    rocket_class: str | None
    level: int | None
    beyond: bool                        # past O: over 40,960 N·s, no certification level covers it
    faa_class: int | None

    @property
    def words(self) -> tuple[str, str]:
        """(the class, the code and level) as the checklist shows them: ("model", "NFPA 1122"), ("high power",
        "NFPA 1127 L2"), ("unknown", "NFPA 1122/1127")."""
        if self.rocket_class == "model":
            return "model", "NFPA 1122"
        if self.rocket_class is None:
            return "unknown", "NFPA 1122/1127"
        return "high power", "NFPA 1127" + (f" L{self.level}" if self.level else "")

    @property
    def sentence(self) -> str:
        """What the class is, why, and what it asks of the flyer, for the range safety officer."""
        return self._classed() + "".join(f" {note[0].upper()}{note[1:]}." for note in
                                         dict.fromkeys(m.class_note for m in self.motors if m.class_note))

    def _classed(self) -> str:
        faa = f"FAA Class {self.faa_class}" + (" by its propellant and mass" if self.faa_class == 1 else "") \
            if self.faa_class else "FAA class unknown"
        if self.rocket_class == "model":
            return (f"A model rocket (NFPA 1122): {self._totals()} (at most 160 N·s and 80 N a motor, 320 N·s, 125 g "
                    f"and 1,500 g); no certification needed; {faa}.")
        if self.rocket_class is None:
            return (f"Not known: {', '.join(self.unknown)}; within 320 N·s, 125 g of propellant and 1,500 g it is a "
                    "model rocket (NFPA 1122), beyond any high power (NFPA 1127).")
        if self.beyond:
            need = "over O (40,960 N·s): no NAR or Tripoli certification level covers it"
        elif self.level is None:
            need = "the certification level follows from its motors, not known here"
        else:
            need = f"its flyer needs Level {self.level} certification (NAR, Tripoli: {LEVEL_MOTORS[self.level]})"
        return f"A high-power rocket (NFPA 1127): {'; '.join(self._over())}; {need}; {faa}."

    def _totals(self) -> str:
        grams = f"{1000 * self.propellant:.0f} g of propellant" if self.propellant is not None else ""
        mass = f"{_mass(self.launch_mass)} at lift-off" if self.launch_mass is not None else ""
        return ", ".join(w for w in (f"{self.installed_impulse:.0f} N·s in all", grams, mass) if w)

    def _over(self) -> list[str]:
        """Each limit passed, said with its number: a motor's together ("the J540R gives 1146 N·s (over 160 N·s) and
        averages 499 N (over 80 N)"), then the totals of more than one motor, then the lift-off mass."""
        out = list(_motors_over(self.motors, self.exceeds))
        if "launch_mass" in self.exceeds:
            shown = f"{sided(self.launch_mass, LAUNCH_MASS, 2)} kg" if self.launch_mass >= 1 else \
                _mass(self.launch_mass)
            out.append(f"{shown} at lift-off (over 1,500 g)")
        return out

    def to_dict(self) -> dict:
        """The JSON ``safety_code`` object (docs/json.md)."""
        return {"rocket_class": self.rocket_class,
                "code": {"model": "NFPA 1122", "high_power": "NFPA 1127"}.get(self.rocket_class),
                "certification_level": self.level, "faa_class": self.faa_class,
                "installed_impulse": self.installed_impulse, "installed_propellant_mass": self.propellant,
                "launch_mass": self.launch_mass, "exceeds": list(self.exceeds),
                "carried_motors": [m.to_dict() for m in self.motors]}


def pad_thrust(c: Classification) -> float:
    """The average thrust of the motors lit on the pad (the burning stage's, a cluster's every one; not the side
    boosters' or an off-axis pod's, which are carried), N: each its certified average thrust, the total impulse over
    NFPA 1125's burn time (5 % of the peak on the rise to 5 % on the tail: ``Motor.certified_average_thrust``), as
    the NAR High Power Rocket Safety Code's "certified average thrust" means; the curve's low tail read 3.5 % lower
    at the median of the bundled H–M motors, and failed a 3.2:1 rocket as 2.9:1."""
    return sum(m.mount.motor.certified_average_thrust for m in c.motors if m.role == "burning")


@kept.by_value(64)   # a sweep's variants carry the same motors: only their lift-off masses differ
def _motors_over(motors: tuple[Carried, ...], exceeds: tuple[str, ...]) -> tuple[str, ...]:
    """``Classification._over``'s phrases of the motors' limits passed (a motor's, then the totals of several)."""
    each = {}   # a motor's phrases, by the motor's place in ``motors``
    for key, value, said in (
            ("motor_impulse", lambda c: c.certified_impulse, _impulse_over),
            ("motor_average_thrust", lambda c: c.average_thrust, _thrust_over),
            ("motor_propellant", lambda c: 1000 * (c.propellant or 0.0),
             lambda c: f"carries {sided(1000 * c.propellant, 1000 * PROPELLANT)} g of propellant"
                       f"{' each' * (c.count > 1)} (over 125 g)")):
        if key in exceeds:
            i = max(range(len(motors)), key=lambda k: value(motors[k]))
            each.setdefault(i, []).append(said(motors[i]))
    out = [f"the {motors[i].words} " + (", ".join(p[:-1]) + " and " if len(p) > 1 else "") + p[-1]
           for i, p in each.items()]
    several = sum(m.count for m in motors) > 1
    totals = []   # (the total, its limit) of more than one motor
    if "installed_impulse" in exceeds and several:
        totals.append((f"{sided(sum(m.impulse * m.count for m in motors), INSTALLED_IMPULSE)} N·s", "320 N·s"))
    if "propellant" in exceeds and several:
        known = sum(m.propellant * m.count for m in motors if m.propellant is not None)
        totals.append((f"{sided(1000 * known, 1000 * PROPELLANT)} g of propellant", "125 g"))
    if totals:
        out.append(f"{' and '.join(t for t, _ in totals)} in all ({' + '.join(m.words for m in motors)}; "
                   f"over {' and '.join(limit for _, limit in totals)})")
    return tuple(out)


def _thrust_over(c: Carried) -> str:
    """How one motor passes a model rocket motor's average: over 80 N, and for one whose designation names at most
    that, over the CERTIFIED_SPREAD its measured curve may stray (``Carried.thrust_limit``)."""
    allowed = c.thrust_limit
    beyond = f", more than the {CERTIFIED_SPREAD * 100:g} % a measured curve strays" if allowed > MOTOR_THRUST else ""
    return f"averages {sided(c.average_thrust, allowed)} N{' each' * (c.count > 1)} (over 80 N{beyond})"


def _impulse_over(c: Carried) -> str:
    """How one motor passes a model rocket motor's 160 N·s: its curve's impulse, or (a curve within the spread under
    it) the class it is certified in."""
    if c.impulse > MOTOR_IMPULSE:
        return f"gives {sided(c.impulse, MOTOR_IMPULSE)} N·s{' each' * (c.count > 1)} (over 160 N·s)"
    return f"is certified in class {class_letter(c.certified_class)} (over 160 N·s; its curve {c.impulse:.0f} N·s)"


def _mass(kg: float) -> str:
    return f"{1000 * kg:.0f} g" if kg < 1 else f"{kg:.2f} kg"


def classify(rocket: Rocket, launch_mass: float | None) -> Classification:
    """The rocket's class by NFPA 1122 / 1127, its certification level and FAA class (the rules above), from every
    motor it carries (``carried``) and ``launch_mass`` (kg, with every motor; None: not known)."""
    motors, missing, unknown_propellant, impulse, certified, known, propellant, known_propellant, by_motors = \
        _motor_terms(rocket.motor, rocket.unlit_motors, rocket.pod_motors, rocket.motors_missing)
    unknown = list(missing)
    if rocket.mass_assumed:   # a bare mesh's solid-PLA weight is no rocket's: the motors alone decide, or nothing
        launch_mass = None
        unknown.append("its lift-off mass (the mesh's build is only assumed: weigh it, --mass)")
    elif launch_mass is None or not math.isfinite(launch_mass):
        launch_mass = None
        unknown.append("its lift-off mass")
    unknown += unknown_propellant
    exceeds = by_motors + (("launch_mass",) if launch_mass is not None and launch_mass > LAUNCH_MASS else ())
    rocket_class = "high_power" if exceeds else None if unknown or not motors else "model"
    level, beyond = _level(motors, certified) if rocket_class == "high_power" else \
        (0 if rocket_class else None, False)
    faa = _faa_class(propellant, known_propellant, launch_mass, certified, known) if motors else None
    return Classification(motors, impulse, propellant, launch_mass, exceeds, tuple(unknown), rocket_class, level,
                          beyond, faa)


@kept.by_value(64)   # a sweep's variants share their motor mounts: only their lift-off masses differ
def _motor_terms(motor: MotorMount | None, unlit: tuple, pods: tuple, missing: tuple[str, ...]) -> tuple:
    """What ``classify`` finds of the motors alone (the mounts of ``Rocket.motor``, ``unlit_motors``,
    ``pod_motors``; ``motors_missing``): (``carried``'s motors, what is unknown of them (a motor not found; the
    propellants not given), the installed impulse and what is known of it, the propellant and what is known of
    it, the limits they pass)."""
    motors = (*((Carried(motor, "burning"),) if motor is not None else ()), *(Carried(m, "unlit") for m in unlit),
              *(Carried(m, "pod") for m in pods))
    not_found = (f"the motor{'s' if len(missing) > 1 else ''} not found",) if missing else ()
    unknown_propellant = tuple(f"the {m.mount.each}'s propellant mass (its file gives none)" for m in motors
                               if m.propellant is None)
    impulse = None if missing else sum(m.impulse * m.count for m in motors)
    # the limits on impulse are in the motors' certified impulses (Carried.certified_impulse); the totals shown are
    # their curves'
    certified = None if missing else sum(m.certified_impulse * m.count for m in motors)
    known = sum(m.certified_impulse * m.count for m in motors)      # what is known of it: a lower bound
    propellant = None if missing or any(m.propellant is None for m in motors) else \
        sum(m.propellant * m.count for m in motors)
    known_propellant = sum(m.propellant * m.count for m in motors if m.propellant is not None)
    tests = (("motor_impulse", any(m.certified_class > impulse_class_number(MOTOR_IMPULSE) for m in motors)),
             ("motor_average_thrust", any(not m.model_thrust for m in motors)),
             ("installed_impulse", known > INSTALLED_IMPULSE),
             ("motor_propellant", any((m.propellant or 0.0) > PROPELLANT for m in motors)),
             ("propellant", known_propellant > PROPELLANT))
    return (motors, not_found, unknown_propellant, impulse, certified, known, propellant, known_propellant,
            tuple(name for name, passed in tests if passed))


def _level(motors: tuple[Carried, ...], installed: float | None) -> tuple[int | None, bool]:
    """(the certification level a high-power rocket needs, whether it is past Level 3): the higher of its largest
    motor's class (NAR, Tripoli) and its total installed impulse (Tripoli); Level 1 at least."""
    largest = max((m.certified_class for m in motors), default=0)
    if installed is None or not motors:   # a motor not found, or none: its class is not known
        return None, False
    if largest > LEVEL_BY_CLASS[-1][0] or installed > FAA_CLASS_2_IMPULSE:
        return None, True
    by_class = next((level for top, level in LEVEL_BY_CLASS if largest <= top), 1)
    by_total = next(level for level, top in TRIPOLI_INSTALLED if installed <= top)
    return max(1, by_class, by_total), False


def _faa_class(propellant, known_propellant, launch_mass, impulse, known) -> int | None:
    """14 CFR 101.22 by propellant, mass and combined impulse (its material clauses not assessed): None when a
    number it needs is unknown."""
    if known_propellant <= PROPELLANT and (launch_mass is None or launch_mass <= LAUNCH_MASS):
        return 1 if propellant is not None and launch_mass is not None else None
    if known > FAA_CLASS_2_IMPULSE:
        return 3
    return 2 if impulse is not None else None
