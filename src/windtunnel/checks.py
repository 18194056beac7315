"""One go / no-go: the checks a range safety officer reads, each pass | warn | fail | info with one sentence.

``assess`` completes an ``Analysis`` with what needs the motor's burn: the rail exit (``flight/rail.py``),
the stability envelope there (``envelope.py``) and a flight to landing for the recovery facts: the
rigid flight in the wind or off a tilted launcher when one is given (``analyze --wind``, ``--angle``, a
dispersion's sample), else the memo's fixed-step method in still air off a plumb rail (``flight.trajectory.fly``,
scipy-free). Then every check is made:

- the static margin at launch, at rail exit, at burnout and where the flight is fastest (max Mach, max q:
  the CP at that Mach) against the required margin (``--min-margin``);
  overstable above ``--max-margin`` (more margin than it needs);
- the envelope: the crosswind at rail exit the rocket takes with the required margin, against the usual
  launch limit of 20 mph (NFPA 1122; NAR safety code); fail when a wind within that limit makes it unstable;
- rail-exit speed (15 m/s guideline), thrust-to-weight (average thrust until rail exit over the lift-off
  weight: warn below 5, fail at or below 1, NAR/Tripoli practice); below either, or below 5 over the whole
  burn, the departure flown in a steady crosswind at the wind limit (departure.py); a motor still burning at
  apogee;
- motor fit and geometry (``plausibility.py``);
- the safety code it flies under (``safety_code.py``): a model rocket (NFPA 1122) or high power (NFPA 1127) and
  the certification level, from every motor it carries, their propellant and its lift-off mass;
- recovery: descent rate (warn above 6 m/s, naming the parachute that gives 4.5 m/s), deployment speed,
  ejection delay against the optimum;
- the memo's conservative design rule, as information.

``ready`` is ``no-go`` if any check fails, else ``incomplete`` when the model cannot assess the rocket
(``Rocket.incomplete``: no margin is then judged) or has no motor to check the flight with, else ``go``.
"""
from __future__ import annotations

import functools
import math
import re
from bisect import bisect_left
from dataclasses import dataclass, replace
from itertools import accumulate

import numpy as np

from . import kept, stability, units
from .sided import sided, nearest, pair
from .aero.alpha import at_mach
from .aero.barrowman import barrowman, edge_bound_margin
from .analysis import NOT_ASSESSED, assessed, changed
from .departure import (PATH_FAIL, PATH_WARN, burning_past_apogee, in_wind_limit, slow_departure, tilt_said,
                        turn_rolls, turn_text, turning_most)
from .envelope import WIND_LIMIT, rail_said, with_rail_exit
from .flight.atmosphere import G0
from .flight.ejection import (as_flown, best_said, booster_passed_over, delay_offered, first_delay, first_event,
                              main_alone, main_never_opens, main_set_above, numeric_delays, plugged_charge, plugged_fix,
                              unfired_main, untimed_charge, untimed_sentence)
from .flight.lighting import early_charge, ignition_margins, lighting
from .flight.opening import FILL_DIAMETERS, opening
from .flight.recovery import RIPSTOP, STREAMER_CD_MAX, device_cds, recovery_cds, streamer_cd
from .flight.rail import RAIL_SPEED_GUIDELINE, air_of, launch_in, rail_exit_into
from .flight.results import DEPLOYMENT_SPEED_NO_GO, DEPLOYMENT_SPEED_WARNING, through_air
from .flight.vehicle import rail_short, rail_unguided
from .inputs.delays import PLUGGED, delays_origin, delays_text
from .launch_rules import GUST_SIGMAS
from .limits import SAFETY_CODE_WIND
from .lumped import design_of
from .model import PARACHUTE_CD, part_alone
from .ready_line import NOT_FLOWN
from .plausibility import review
from .plausibility.finding import written_unit
from .plausibility.mass_units import mass_unit_slip, outweighing_slip
from .plausibility.motor_file import motor_curve
from .plausibility.motor_mount import stage_motor_position
from .plausibility.thickness import SHELL_LIMIT, solid_shells
from .safety_code import LAUNCH_MASS, classify
from .sentences import article as _article, capitalised

THRUST_TO_WEIGHT_WARN = 5.0     # NAR / Tripoli practice: at least 5:1 for a straight climb off the rail
DESCENT_WARN = 6.0              # m/s: above it a model is likely damaged on landing
DESCENT_GOAL = 4.5              # m/s: the usual target descent rate under a parachute
DESCENT_FAIL = 2 * DESCENT_WARN   # m/s: four times the landing energy that damages a model: a recovery that hardly
#                                   slows it (a 45 mm canopy on the Alpha lands it at 20 m/s; with none, 43 m/s)
DESCENT_FLOAT = 1.5             # m/s: below it a parachute is three times the goal's size (a slip of its size)
EJECTION_SLACK = 1.0            # s: ejection this far from apogee is worth changing the delay
# A canopy opening faster than about 100 ft/s (30 m/s, the top of the 50–100 ft/s drogue descent rates high-power
# fliers use) on a high-power rocket is a no-go: the opening load goes as V² (Knacke, Parachute Recovery Systems
# Design Manual, 1992, ch. 5), a torn canopy or zippered tube brings a heavy rocket in ballistic, and the NAR
# High Power and Tripoli safety codes ask for a recovery that returns it "safely and undamaged". Low and mid power:
# a warning (DEPLOYMENT_SPEED_WARNING), a light rocket's worst case is its own damage, up to four times that load
# (DEPLOYMENT_SPEED_NO_GO, 50 m/s): past it any canopy or cord gives way and it comes in ballistic, a no-go.
OPENING_NO_GO = 30.0            # m/s
# From here to past Mach 1 the flutter boundary of a thin fin is at its lowest (NACA TN 4197, Martin 1958)
FLUTTER_MACH = 0.8


@dataclass(frozen=True, init=False)
class Check:
    name: str
    status: str                 # pass | warn | fail | info
    value: str                  # as shown: "20.8 m/s", "tumbles"
    limit: str                  # as shown: "≥ 15 m/s", "before landing"
    number: float | None        # the value as a number, in ``unit`` (None: a word, not a number)
    bound: float | None         # the limit as a number, in ``unit`` (None: no numeric limit)
    unit: str                   # "cal", "m/s", "s", "deg", "m", "" (a ratio)
    message: str
    comparison: str | None = None   # what the limit demands (None: as the limit's sign says, "≥ 1 cal")
    # where ``bound`` only warns, the value past which it fails, in ``unit`` (a high-power rocket's canopy opening:
    # "≤ 25 m/s (no-go > 30)"); None: ``bound`` is the one limit
    fail_bound: float | None = None
    # margin_in_wind in turbulence: the margin at the stated gust and the seeded flight's (checks._at_gust; the
    # JSON row's ``gust`` object, docs/json.md); None otherwise
    gust: dict | None = None
    # a warning one of whose readings gives GO and the other NO-GO (``_reading_flips``): ready is then incomplete,
    # and the ready line leads with it (the JSON row's ``undecided``)
    undecided: bool = False

    def __init__(self, name: str, status: str, value: str, limit: str, number: float | None, bound: float | None,
                 unit: str, message: str, comparison: str | None = None, fail_bound: float | None = None,
                 gust: dict | None = None, undecided: bool = False):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: an assessment makes a
        # dozen checks, a sweep's every variant as many)
        self.__dict__.update(name=name, status=status, value=value, limit=limit, number=number, bound=bound,
                             unit=unit, message=message, comparison=comparison, fail_bound=fail_bound, gust=gust,
                             undecided=undecided)

    @classmethod
    def said(cls, name: str, status: str, number: float | None, bound: float | None, unit: str, texts,
             comparison: str | None = None, fail_bound: float | None = None) -> "Check":
        """A check whose words, ``texts()``: (value, limit, message) as shown, are worked out when first read: a
        sweep's row reads only its checks' names, statuses and numbers (every variant's dozen sentences and the
        digits that keep each number on its side of its limit, ``sided``, are a third of a row's checks). Not for
        a check that says it was not flown or not assessed (``NOT_FLOWN``, read without its words made)."""
        check = object.__new__(cls)
        check.__dict__.update(name=name, status=status, number=number, bound=bound, unit=unit, comparison=comparison,
                              fail_bound=fail_bound, gust=None, undecided=False, _texts=texts)
        return check

    def __getattr__(self, attr: str):
        """(Only asked for a field not set: the words of a check made by ``said``, worked out now.)"""
        found = self.__dict__
        if attr not in _WORDS:
            raise AttributeError(attr)
        texts = found.get("_texts")
        if texts is not None:
            value, limit, message = texts()
            found.update(value=value, limit=limit, message=message)
            found.pop("_texts", None)
        try:
            return found[attr]
        except KeyError:
            raise AttributeError(attr) from None

    def __getstate__(self) -> dict:
        """Its fields, the words worked out (pickled or copied: what works them out is neither)."""
        if "_texts" in self.__dict__:
            self.__getattr__("value")
        return dict(self.__dict__)

    def to_dict(self) -> dict:
        """The JSON row (docs/json.md): ``value`` and ``limit`` as numbers with their ``unit`` and the
        ``comparison`` the limit makes; the shown words as ``value_text`` / ``limit_text`` only where a
        number cannot say it (a word such as "tumbles", an unbounded crosswind, a geometry finding); ``fail_limit``
        where ``limit`` only warns and a value past another fails (a high-power rocket's canopy opening above 30
        m/s, beside its 25)."""
        out = {"name": self.name, "status": self.status, "value": self.number, "limit": self.bound,
               "unit": self.unit,
               "comparison": (self.comparison or _comparison(self.limit)) if self.bound is not None else None}
        if self.number is None or not math.isfinite(self.number):
            out["value_text"] = self.value
        if self.bound is None and self.limit:
            out["limit_text"] = self.limit
        if self.fail_bound is not None:
            out["fail_limit"] = self.fail_bound
        if self.gust is not None:
            out["gust"] = self.gust
        if self.undecided:
            out["undecided"] = True
        out["message"] = self.message
        return out


_WORDS = ("value", "limit", "message")   # a Check's fields that ``Check.said`` works out when first read


def _comparison(limit: str) -> str | None:
    """What a limit as shown demands: "≥ 1 cal" → "at_least", "≤ 6 m/s" → "at_most", "±1 s" → "within"."""
    return {"≥": "at_least", "≤": "at_most", "±": "within"}.get(limit.strip()[:1])


def _missing(rocket) -> tuple[str, str]:
    """(value, limit) of the coverage row: what the model lacks, and what it needs. A bare mesh's CG unknown is
    about how it is built, not a part missing ("every part modelled" read as a fault in the shape); a mass missing
    leaves the aerodynamics whole."""
    reasons = rocket.incomplete
    cg = rocket.assumed_cg.reason if rocket.assumed_cg is not None else None
    parts = [r for r in reasons if r != cg and r not in rocket.mass_only]
    if parts or not reasons:   # (none: a margin in flight outside the methods, analysis.reason says which)
        return "incomplete", "every part modelled"
    if all(r == cg for r in reasons):
        return "CG not known", "a known CG"
    return "mass missing", "every part's mass"


def assess(analysis, rail_length: float = 1.0, wind_limit: float = WIND_LIMIT, launch_cg: float | None = None,
           wind_flight=None, staged=None, vehicle=None, unflown: str | None = None, day=None, late_staging=None,
           rail_text: str | None = None, summary: bool = True):
    """``analysis`` with the rail exit, the envelope there, the checks and ``ready`` (a new ``Analysis``).

    ``wind_flight``: a rigid-body flight in a given wind or off the ``day``'s tilted launcher (flight/rigid.py,
    ``flies_the_day``); the margin at the largest angle of attack it reaches after rail exit is then checked too
    (none in still air, as analyze's), its path by burnout (flight_path), and the recovery checks are that
    flight's.
    ``staged``: the staged flight of a multi-stage design (flight/staging.py): its last upper stage's
    recovery is checked instead, not the booster's charge (that flight is in still air).
    ``vehicle``: the rocket's ``flight.vehicle.Vehicle`` in the launch site's air (flight.rail.site_air),
    shared with ``add_max_mach`` (the rail phase is then flown once for both); every flight here flies in
    its air, the standard air at sea level without one. ``unflown``: why a staged design's flight is not flown
    (a stage of unknown mass alone, ``staging.unflown``): its recovery is then not assessed, not the stack's.
    ``day``: the launch as the user gave it (a ``flight.rail.Launch``: --wind or a design's [launch] wind, the
    launcher's tilt): the wind and the tilt are then checked against the safety code (launch_rules.py).
    ``late_staging``: ``staging.LateStaging.facts`` of a staged design that stages only after its stack's apogee,
    or whose upper stage its charge cannot light: a no-go, its staged flight not flown (its recovery, then, not
    assessed).
    ``rail_text``: the rail as typed (--rail "3 ft"), said with its SI value. ``summary``: the rail exit's summary
    line too (a report's: a sweep's row reads none)."""
    if late_staging is not None and not unflown:
        unflown = late_staging[4]
    rocket = analysis.rocket
    # A copy to attach the rail exit to: the analysis given stays as it was.
    extras = {**analysis.extras, "summary_lines": list(analysis.extras.get("summary_lines", []))}
    # A model missing a part or a mass (an airframe of no mass flies as its motor alone) would fly another rocket:
    # no flight of it says anything (Rocket.flies_whole).
    rail = (rail_exit_into(extras, rocket, rail_length, launch_cg, vehicle, rail_text, summary) if rocket.flies_whole
            else None)
    env, aloft = analysis.envelope, envelope_aloft(rocket, day, rail_length)
    if env is not None:   # (one copy of it: with the rail exit, at its Mach, or with the wind limit alone)
        env = with_rail_exit(env, rail.cg, rail.speed, wind_limit, at_mach(env.model, rocket, rail.mach), aloft,
                             envelope_rail(day)) if rail is not None else replace(env, wind_limit=wind_limit)
    a = changed(analysis, extras=extras, envelope=env)
    # The flight assumes nose-first flight, which a rocket unstable at rail exit does not fly.
    nose_first = rail is not None and (rocket.incomplete or rail.margin_calibers >= 0)
    # The recovery facts from a staged design's last upper stage's flight, else from the flight in the wind or off
    # the tilted launcher when there is one (rigid, in the day's air), else from a plumb still-air flight by the
    # memo's steps.
    flight, offset = None, 0.0
    if nose_first and not unflown:
        if staged is not None:
            # an upper stage unstable as it lights tumbles from there: the flight after is no more flown nose
            # first than an unstable single stage's (a −2.77 cal sustainer's "deploys at 5.1 m/s" passed)
            lit = ignition_margins(staged, day.wind if day is not None else None,
                                   launch_in(rail_length, vehicle).atmosphere)
            if not any(stage.margin < 0 for stage in lit):
                flight, offset = staged.flight, staged.offset
        else:
            flight = wind_flight or _flight(rocket, rail_length, launch_cg, vehicle)
    unflyable = flight if isinstance(flight, str) else None
    flight = None if unflyable else flight
    # Whether it can be built as described first (a motor that does not fit is the plainest no-go).
    findings = review(design_of(rocket))   # (a dispersion sample's: its design's build)
    shown = static_margins(a)[0] if not rocket.incomplete and any(f.lowers for f in findings) else None
    checks = [_reading_flips(f, shown, a.thresholds.stable) for f in findings]
    checks += [*_stability(a, rail), *(_measured_cg(a) or _probe_cg(a)), *_fins_at_speed(a),
               *_motor(a, rail, rail_length),
               *_safety_code(a), *_launch_site(a, flight),
               *_recovery(a, flight, staged.last if staged is not None else a.rocket)]
    if unflyable and rocket.motor is not None:
        checks.append(_unflown_recovery(a, unflyable))
    # how it leaves, beside the rail-exit and thrust-to-weight checks
    after = next((k + 1 for k, c in enumerate(checks) if c.name == "thrust_to_weight"), len(checks))
    burning = burning_at_apogee(rocket, flight, staged)
    if burning is not None:   # (a staged design's: its last upper stage's, flown as a single stage's)
        checks.insert(after, Check("burnout", "fail", burning[0], "before apogee", None, None, "", burning[1]))
    if (burning is None or staged is not None) and not rocket.incomplete:   # whatever the day's wind, as the
        # envelope: the wind may rise to the limit (a staged design's stack flown on its booster to its burnout)
        checks[after:after] = _departure(a, checks, lambda: replace(day or launch_in(rail_length, vehicle),
                                                                    rail_length=rail_length), wind_limit, launch_cg)
    if day is not None:
        checks += _day(a, day, wind_limit, rail_length)
    if unflown:   # the stack alone with its booster's charge would be another flight than the staged one
        checks.append(Check("recovery", "info", "not assessed", "", None, None, "",
                            _sentence(f"Recovery not assessed: the staged flight is not flown: {unflown}")))
    # (a flight in still air, a calm dispersion sample's, has no margin in wind: analyze flies none there; off a
    # tilted launcher its path still droops under gravity, judged as fly judges it)
    judged = not rocket.incomplete and env is not None
    if wind_flight is not None and in_wind(wind_flight) and judged:
        checks.append(wind_flight_check(a, wind_flight, rail))
        flown = day and replace(day, rail_length=rail_length, atmosphere=(vehicle or day).atmosphere)   # (its own)
        checks += path_turning_most(rocket, wind_flight, flown, launch_cg)
        checks = _envelope_beside_flight(checks, env, wind_flight.dynamics.wind)
    elif wind_flight is not None and tilted(day) and judged:
        checks += path_at_burnout(wind_flight)
    elif staged is not None and (in_wind(staged.flight) or tilted(day)) and judged:
        windy = in_wind(staged.flight)
        checks += [staged_wind_check(a, staged, rail)] if windy else []
        checks += path_at_burnout(staged.flight, staged.offset, staged.flight_stage or staged.flight_name)
        checks = _envelope_beside_flight(checks, env, staged.flight.dynamics.wind) if windy else checks
    if staged is not None:
        checks += upper_ignitions(staged, day.wind if day is not None else None) + _spent_stages(a, staged)
    if late_staging is not None:   # its upper motor would light coming down, on the ground, or never
        name, why, value, limit, _ = late_staging
        checks.append(Check(name, "fail", value, limit, None, None, "", f"{why[0].upper()}{why[1:]}."))
    # What the model cannot assess: parts it lacks, or a margin in flight (max Mach) outside its methods.
    # (an unstable one keeps its verdict, its margin in flight not assessed: add_max_mach)
    in_flight = analysis.extras.get("not_assessed_in_flight")
    unassessed = analysis.verdict == "incomplete" or bool(in_flight)
    if unassessed:
        checks.insert(0, Check("coverage", "fail", *_missing(rocket), None, None, "", in_flight or analysis.reason))
    failed = any(c.status == "fail" and c.name != "coverage" for c in checks)
    # No motor, or one not flown (a mass only assumed: a mesh's CG measured, its weight not), nor its recovery timed:
    # what flies cannot be checked, so no go either.
    # (a check whose words are made when read, Check.said's, never says either: its words are not made for this)
    not_flown = any((c.name, vars(c).get("value")) in NOT_FLOWN for c in checks)
    undecided = any(c.undecided for c in checks)
    ready = "no-go" if failed else "incomplete" if unassessed or rocket.motor is None or not_flown or undecided \
        else "go"
    if flight is not None:
        leaning = day is not None and (flight is wind_flight or staged) and day.angle   # (the memo's: vertical)
        a.extras["flight_facts"] = _facts(flight, offset, staged is not None, day.angle if leaning else 0.0,
                                          day.rail_bearing if leaning else None)
    if staged is not None:
        a.extras["staged_flight"] = staged   # for with_configurations: the last upper stage's own burn
    return changed(a, checks=tuple(checks), ready=ready)


def envelope_aloft(rocket, day, rail_length: float) -> tuple:
    """``envelope.with_rail_exit``'s ``aloft`` of an assessment: the day's wind (else one given at 10 m,
    flight/wind.py's default) and the rail's top on its launcher (gust.rail_top)."""
    from .flight.wind import CALM
    from .gust import rail_top
    given = day is not None and not day.wind.calm
    return day.wind if given else CALM, rail_top(rocket, rail_length, day.angle if day is not None else 0.0)


def envelope_rail(day) -> tuple[float, float | None]:
    """``envelope.with_rail_exit``'s ``rail`` of an assessment: the day's launcher tilt (rad) and the rail's lean
    along the day's wind (gust._lean: sin(tilt)·cos(its bearing from downwind)); None in still air, where no wind
    direction is given (the envelope then takes the wind's worst bearing)."""
    if day is None or not day.angle:
        return 0.0, None
    if day.wind.calm:
        return day.angle, None
    (east, north), (vx, vy, _) = day.wind.downwind, day.rail_direction()
    return day.angle, vx * east + vy * north


def burning_at_apogee(rocket, flight, staged) -> tuple | None:
    """burning_past_apogee of the flight the recovery is judged on: ``rocket``'s, or a staged design's last upper
    stage's (an 8 s D2.3 sustainer peaking at 10.26 s, burning to 11.29 s, read GO)."""
    if staged is None:
        return burning_past_apogee(flight, rocket.motor.motor) if rocket.motor else None
    who = f"The {staged.flight_stage}" if staged.flight_stage else "Its last upper stage"
    return burning_past_apogee(flight, staged.last.motor.motor, staged.offset, who)


def with_configurations(analysis, configs):
    """A multi-stage rocket: (``analysis`` with a check per upper flight configuration, the configurations).

    ``analysis`` is the full stack's (from ``assess``), ``configs`` [(label, Analysis)] from
    ``configurations.each``, the full stack first. Each upper configuration's smallest margin — at its
    ignition and burnout, and for the last upper stage, when ``assess`` was given the staged flight, at the
    max Mach and max q of its own burn (the CP at that Mach) — is checked against the required one, and the
    worst governs the verdict and ``ready``: a stack stable on the pad whose sustainer flies on unstable is
    no-go."""
    from .stability import verdict
    if len(configs) < 2 or analysis.rocket.incomplete:
        return analysis, configs
    configs = _last_flown(configs, analysis.extras.get("staged_flight"))
    t = analysis.thresholds
    added, worst, unassessed = upper_margins(analysis, configs)
    # fin flutter where the flight is fastest: a sustainer's burn, not the stack's boost
    flutter = _fins_at_speed(max([analysis, *(c for _, c in configs[1:])],
                                 key=lambda c: (c.extras.get("max_mach") or {}).get("mach", 0.0)))
    checks = (*_with_upper_fits(_with_upper_shells(tuple(c for c in analysis.checks if c.name != "fin_flutter"),
                                                   analysis.rocket, configs), configs), *added, *flutter)
    failed = any(c.status == "fail" and c.name != "coverage" for c in checks)
    word, reason, ready, extras = analysis.verdict, analysis.reason, analysis.ready, analysis.extras
    if analysis.verdict != "incomplete" and worst is not None and not worst[0] >= t.stable:
        word, reason = verdict(worst[0], t, f"for {worst[1]} {worst[2]}")
        # whose margin the verdict is, for the lines that give a margin beside it (report --png, its terminal line)
        extras = {**extras, "governing": {"configuration": worst[1], "where": worst[2], "margin_cal": worst[0]}}
    elif analysis.verdict != "incomplete" and unassessed:   # a margin not known is no verdict of stability
        word, reason = "incomplete", _sentence(f"Cannot assess the {unassessed[0]}: {unassessed[1]}")
    if unassessed and ready == "go":
        ready = "incomplete"
    return (replace(analysis, checks=checks, ready="no-go" if failed else ready, verdict=word, reason=reason,
                    extras=extras), configs)


def _last_flown(configs, staged) -> list:
    """``configs`` with the last upper stage's Analysis given the max Mach and max q of its own burn in the staged
    flight ``staged`` (None: not flown; past the Mach range the methods cover, the static margins stand)."""
    from .flight.max_mach import add_max_mach
    if staged is None:
        return configs
    name, last = configs[-1]
    try:
        # (on a copy of its extras: add_max_mach attaches its points to the analysis it is given)
        extras = {**last.extras, "summary_lines": list(last.extras.get("summary_lines", []))}
        last = add_max_mach(replace(last, extras=extras), flight=staged.flight, since=staged.offset)
        return [*configs[:-1], (name, last)]
    except ValueError:
        return configs


def upper_margins(analysis, configs) -> tuple[list, tuple | None, tuple | None]:
    """(the checks of each upper configuration of ``configs`` (its motor curve's findings, then its margin_stage_k,
    in configurations.each's order), the worst margin (margin, label, where), the first not assessed (label,
    why)) of ``with_configurations``; ``analysis``: the full stack's. Staged fly says the same rows
    (``stage_margin_checks``)."""
    t = analysis.thresholds
    added, worst, unassessed = [], None, None
    for k, (name, c) in zip(range(len(configs) - 1, 0, -1), configs[1:]):   # (configurations.each's order)
        # its motor's curve, as the stack's own (review): a file in kgf or with times out of order, naming the stage
        added += [_of_finding(f, f"{name[:1].upper()}{name[1:]}: {f.message}") for f in motor_curve(c.rocket)]
        check_name = "margin_" + name.replace(" after separation", "").replace("–", "_").replace(" ", "_")
        if c.verdict == "incomplete":   # its mass or a part not known alone: no margin of it is judged
            why = "; ".join(c.rocket.incomplete) or c.reason
            added.append(Check(check_name, "info", "not assessed", f"≥ {t.stable:g} cal", None, t.stable, "cal",
                               _sentence(f"{name[:1].upper()}{name[1:]}: not assessed: {why}")))
            unassessed = unassessed or (name, why)
            continue
        m, where = _smallest_margin(c)
        ok = m >= t.stable
        cal = lambda v: f"{stability.margin_text(v, t)} cal" if math.isfinite(v) else _cal(v)   # (sided.py's)
        others = [f"{w} {cal(v)}" for v, w in _margins(c) if w != where and math.isfinite(v)]
        what = ("nothing gives a restoring normal force" if not math.isfinite(m) else
                f"the margin {where} is {cal(m)}" + ("" if ok else f", below the {t.stable:g} cal required")
                + (f" (the smallest; {', '.join(others)})" if others else ""))
        added.append(_on_parts(analysis, c, k, _edge_bounded(c, Check(
            check_name, "pass" if ok else "fail", cal(m), f"≥ {t.stable:g} cal", m, t.stable, "cal",
            _sentence(f"{name[:1].upper()}{name[1:]}: {what}")), stage=True)))
        if worst is None or _ordered(m) < _ordered(worst[0]):
            worst = (m, name, where)
    return added, worst, unassessed


def stage_margin_checks(stack, configs, staged) -> list[Check]:
    """The margin_stage_k rows analyze judges (``upper_margins``) of ``configs`` (configurations.each's, static),
    the last upper stage's at the max Mach and max q of its own burn in the staged flight ``staged``; ``stack``: the
    full stack's Analysis. (Staged fly was silent on a sustainer analyze failed at 0.73 cal at ignition.)"""
    if len(configs) < 2 or stack.rocket.incomplete:
        return []
    added = upper_margins(stack, _last_flown(configs, staged))[0]
    return [c for c in added if c.name.startswith("margin_stage")]


def _on_parts(analysis, c, k: int, check: Check) -> Check:
    """An upper configuration's margin ``check`` (stages 1…``k``, ``c`` its Analysis) where the stack's launch CG is
    measured (--cg): its own CG is its parts', which --cg does not measure, so said; and where the stack balances
    aft of where its parts put it by more than this margin's excess over the required one (in its own calibers), a
    pass warns: were its own parts as far off, it would fail (two_stage.toml at --cg 292 mm: the parts' CG 21 mm
    forward of it, the sustainer's 1.78 cal passed on those parts with no word: 0.92 were they as far off)."""
    if not analysis.cg_given or analysis.predicted_cg is None or check.number is None:
        return check
    stages, unit, t = ("stage 1" if k == 1 else f"stages 1–{k}"), c.rocket.length_unit, analysis.thresholds
    how = f"balance {stages} alone, ready to fly, and give it with --stage {k} --cg"
    aft = analysis.launch.cg - analysis.predicted_cg   # > 0: the stack balances aft of its parts' CG
    low = check.number - aft / c.rocket.reference_diameter
    if check.status == "pass" and aft > 0 and not low >= t.stable:
        return replace(check, status="warn", message=(
            f"{check.message} The stack balances {units.to(aft, unit):.3g} {unit} aft of where its parts put it "
            f"(--cg), and this margin is its parts': were those of {stages} as far off, it would be "
            f"{stability.margin_text(low, t)} cal, below the {t.stable:g} cal required: {how}."))
    return replace(check, message=f"{check.message} Its CG is its parts' (--cg measures the stack's alone): {how}.")


def _with_upper_shells(checks: tuple, rocket, configs) -> tuple:
    """``checks`` with the stack's row of a plastic part read solid (plausibility.solid_shells) judged in every upper
    configuration too: --cg measures the stack's launch CG alone, each upper stage's is its parts' (a sustainer's
    solid nose, GO on the stack's measured CG, left it 0.33 cal at ignition read hollow)."""
    # (its row is a finding of the body: only such a row's words are made to find it, not every check's, which a
    # sweep's row never reads)
    at = next((i for i, c in enumerate(checks) if c.name == "body" and c.limit == SHELL_LIMIT), None)
    if at is None:
        return checks
    found = solid_shells(design_of(rocket), [(name, design_of(c.rocket)) for name, c in configs[1:]
                                             if c.verdict != "incomplete"])
    return (*checks[:at], *map(_of_finding, found), *checks[at + 1:])


def _with_upper_fits(checks: tuple, configs) -> tuple:
    """``checks`` with each upper configuration's motor against its own aft end (plausibility.stage_motor_position:
    a nozzle recessed, a position meant as the motor's front or middle) in the stack's motor_fit row: one check, one
    row, the worst first with its numbers, every sentence (as plausibility.motor_fit joins a carried motor's)."""
    found = [_of_finding(f) for k, (_, c) in zip(range(len(configs) - 1, 0, -1), configs[1:])
             for f in stage_motor_position(c.rocket, f"stage {k}'s aft end")]
    if not found:
        return checks
    at = next((i for i, c in enumerate(checks) if c.name == "motor_fit"), None)
    rows = sorted([*found, *([checks[at]] if at is not None and checks[at].status != "pass" else [])],
                  key=lambda c: c.status != "fail")
    row = replace(rows[0], message=" ".join(c.message for c in rows))
    return (row, *checks) if at is None else (*checks[:at], row, *checks[at + 1:])


GO_MACH = stability.GO_MACH   # (the static states' Mach for the go / no-go: stability.py says why)


def static_margins(a) -> tuple[float, float]:
    """(launch, burnout) margins of Analysis ``a``, calibers, with the CP at GO_MACH (its own at --mach 0.3)."""
    if a.mach == GO_MACH:
        return a.launch_margin.calibers, a.burnout_margin.calibers
    cp, d = barrowman(a.rocket, GO_MACH).cp, a.rocket.reference_diameter
    return (cp - a.launch.cg) / d, (cp - a.burnout.cg) / d


def _smallest_margin(a) -> tuple[float, str]:
    """(the smallest margin an Analysis has, where): at launch, at burnout (at GO_MACH), at max Mach or max q."""
    return min(_margins(a), key=lambda pair: _ordered(pair[0]))


def _margins(a) -> list[tuple[float, str]]:
    """(margin, where) of an upper configuration's Analysis: at its ignition and burnout (at GO_MACH), and, where
    its own burn was flown (the last upper stage's, ``with_configurations``), at its max Mach and max q: one point
    where they are one (within 0.02 s, as ``add_max_mach`` says them)."""
    launch, burnout = static_margins(a)
    found = [(launch, "at ignition"), (burnout, "at burnout")]
    fastest, hardest = a.extras.get("max_mach"), a.extras.get("max_q")
    if fastest and hardest and abs(fastest["time"] - hardest["time"]) < 0.02:
        return [*found, (fastest["margin_cal"], f"at max Mach and max q of its own burn (Mach {fastest['mach']:.2f})")]
    for point, what in ((fastest, "at max Mach"), (hardest, "at max q")):
        if point:
            found.append((point["margin_cal"], f"{what} of its own burn (Mach {point['mach']:.2f})"))
    return found


def _ordered(margin: float) -> float:
    """A margin as it ranks: one that is not a number (no restoring force at all) is the worst."""
    return margin if math.isfinite(margin) else -math.inf


def _of_finding(f, message: str | None = None) -> Check:
    """A plausibility finding (plausibility.review's, motor_curve's) as a check, its ``message`` (default the
    finding's) a sentence."""
    return Check.said(f.name, f.status, f.number, f.bound, f.unit,
                      lambda: (f.value, f.limit, _sentence(message or f.message)), f.comparison)


def _reading_flips(f, shown: float | None, required: float) -> Check:
    """A finding as a check (``_of_finding``), judged by its other reading (``Finding.lowers``): where the launch
    margin ``shown`` passes the ``required`` one and that reading's (shown − lowers) does not, the verdict rests on
    which is right. A margin known to be overstated (a step's lift) fails; an ambiguous reading (a span tip to tip,
    a mass in another unit) leaves ready incomplete, its warning first on the ready line."""
    if f.lowers is None or shown is None or not (shown >= required > shown - f.lowers) or f.status == "fail":
        return _of_finding(f)
    below = f"below the {required:g} cal required"
    said = f"{f.message}; that is {below}" if "the launch margin is" in f.message else (
        f"{f.message}: read so, the launch margin is {shown - f.lowers:.2f} cal, {below}")
    if not f.undecided:
        return _of_finding(replace(f, status="fail"), said)
    # (a finding only said, an info, warns where its other reading flips the verdict: a span of 2.5–3 diameters)
    check = _of_finding(replace(f, status="warn") if f.status == "info" else f,
                        f"One reading of the design is GO, the other NO-GO: {said}")
    check.__dict__["undecided"] = True
    return check


def _sentence(text: str) -> str:
    """``text`` as a sentence: capitalised (a first word naming a file kept as written) and ended."""
    return capitalised(text) + ("" if text.endswith((".", "?")) else ".")


FLIGHT_STEP = 0.02   # s: the memo's fixed step; deployment speed within 0.4 m/s, ejection timing 0.05 s of
                     # the solve_ivp flight on the bundled examples, at a tenth of its cost (no scipy import)


def _flight(rocket, rail_length: float, launch_cg, vehicle=None):
    """The flight to landing for the recovery checks (memo's fixed steps: no scipy), or why it cannot be flown:
    its events and recovery figures only (the assessment's rail exit and max-Mach margins are its own)."""
    try:
        return _fly()(rocket, launch_in(rail_length, vehicle), method="memo", dt=FLIGHT_STEP, launch_cg=launch_cg,
                   vehicle=vehicle, recovery_only=True)
    except ValueError as exc:
        return str(exc)


@functools.cache
def _fly():
    """``flight.trajectory.fly``, imported when first asked (a design without a motor flies nothing), once: an
    import statement costs about 2 µs each time it runs, and a sweep's every variant flies."""
    from .flight.trajectory import fly
    return fly


def _sinking_speed(a) -> float:
    """``sinking_speed`` of the analysis' rocket at its burnout mass."""
    return sinking_speed(a.rocket, a.burnout.mass)


def sinking_speed(rocket, burnout_mass: float) -> float:
    """Memo eq. 26 under its recovery alone, at the burnout mass in sea-level air (m/s): the speed that goes as
    1/size, where a landing's own (body drag beside a canopy far too small) does not."""
    from .flight.atmosphere import R_AIR, standard
    temperature, pressure = standard(0.0)
    return math.sqrt(2.0 * burnout_mass * G0 / (recovery_cds(rocket) * pressure / (R_AIR * temperature)))


def _unflown_recovery(a, why: str) -> Check:
    """A flight to landing that cannot be flown leaves its recovery unknown: a no-go, said, never the recovery
    checks left out of a GO. A canopy a thousand times too small (0.3 for 0.3 m in a mm file) falls past Mach 3:
    its sinking speed under the device by memo eq. 26 at the burnout mass in sea-level air says so."""
    rocket = a.rocket
    if rocket.recovery is not None:
        rate = _sinking_speed(a)
        if rate > DESCENT_FAIL:
            slip = _size_slip(rocket, rate, sinking=rate, memo=True)
            return _descent("fail", rate, slip[0] if slip else
                            f"Under its {rocket.recovery.kind} it would sink at {rate:.0f} m/s (memo eq. 26), so fast "
                            f"its flight to landing cannot be flown ({why}): check the {rocket.recovery.kind}'s size.")
        if (slip := _drogue_slip(rocket, rate)) is not None:   # a main that opens in time, below a drogue too small
            return Check("main_opening", "fail", "not assessed", "a flight to landing", None, None, "",
                         f"Its flight to landing cannot be flown ({why}). {slip[0]}")
    return Check("recovery", "fail", "not assessed", "a flight to landing", None, None, "",
                 _sentence(f"Recovery not assessed: its flight to landing cannot be flown ({why})"))


def _facts(flight, offset: float = 0.0, staged: bool = False, angle: float = 0.0,
           bearing: float | None = None) -> dict:
    """The flight and recovery numbers the report's page 1 states (a staged flight's last upper stage, its
    times since launch: ``offset`` after its own motor's clock); ``angle``: its launcher's tilt, rad; ``bearing``:
    the compass bearing it leans towards, degrees (Launch.rail_bearing; None: plumb)."""
    return {"apogee_altitude": flight.apogee.altitude, "apogee_time": flight.apogee.time + offset,
            "max_speed": flight.max_speed,
            "max_mach": flight.max_mach, "delay": flight.delay, "ideal_delay": flight.ideal_delay,
            # (a main alone flown as set opens nothing at apogee: no ejection to time, no deployment speed)
            "best_delay": flight.best_delay, "ejection_minus_apogee": None if flight.opens_nothing else
            flight.ejection_error, "deployment_speed": None if flight.opens_nothing else flight.deployment_speed,
            "opens_nothing": flight.opens_nothing, "descent_rate": flight.descent_rate,
            "main_deployment_altitude": flight.main_deployment.altitude if flight.main_deployment else None,
            "drogue_descent_rate": flight.drogue_rate,
            "landing_time": flight.landing.time + offset, "method": "staged " + flight.method if staged else
            flight.method, "wind_speed": _wind_of(flight), "rail_angle_deg": math.degrees(angle),
            "rail_bearing_deg": bearing,
            **_gusts_of(flight)}


def _gusts_of(flight) -> dict:
    """``turbulence`` (σ/U, 0: a steady wind or still air) and ``gust_seed`` (None: no gusts) a flight flew in: its
    apogee and landing are then one draw of the gusts, which the report's page 1 says."""
    wind = flight.dynamics.wind if flight.dynamics is not None else None
    turbulence = float(wind["turbulence"]) if wind else 0.0
    return {"turbulence": turbulence, "gust_seed": wind.get("seed") if wind and turbulence > 0 else None}


def _wind_of(flight) -> float:
    """The wind speed a flight flew in, m/s (0: still air; a rigid flight's dynamics say its wind)."""
    wind = flight.dynamics.wind if flight.dynamics is not None else None
    return float(wind["speed"]) if wind else 0.0


def _deg(angle: float | None) -> float | None:
    return None if angle is None else math.degrees(angle)


def _cal(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{x:.2f} cal"


def _stability(a, rail) -> list[Check]:
    """Margins of each state, overstability, the envelope against the wind limit, the memo's rule."""
    if a.rocket.incomplete:
        return []
    t = a.thresholds
    # Without a motor the rocket is not one that flies (a motor in the tail moves the CG aft): said so.
    launch, burnout = static_margins(a)
    at = "" if a.mach == GO_MACH else f" (CP at Mach {GO_MACH:g}, as the go / no-go takes it whatever --mach)"
    states = [("margin_launch", stability.launch_state(a.rocket) + at, launch)]
    if rail is not None:
        states.append(("margin_rail_exit", "at rail exit", rail.margin_calibers))
    unknown = a.rocket.motor is not None and not assessed(a.rocket, "burnout.cg")
    if a.rocket.motor is not None and not unknown:
        states.append(("margin_burnout", "at burnout" + at, burnout))
    states += [(name, f"at {state}", m) for name, state, m in _flight_states(a)]
    out = [_edge_bounded(a, _state_margin(name, where, m, t)) for name, where, m in states]
    if unknown:
        out.append(burnout_unknown(a))
    finite = [(m, where) for _, where, m in states if math.isfinite(m)]
    if finite and max(finite)[0] > t.overstable:
        out.append(_overstable(*max(finite), t))
    out.append(_envelope_check(a.envelope, rail))
    memo = min((a.lateral.centroid - p.cg) / a.rocket.reference_diameter
               for p in ((a.launch,) if unknown else (a.launch, a.burnout)))
    out.append(_memo_rule(memo))
    return out


def _edge_bounded(a, check: Check, stage: bool = False) -> Check:
    """A passing margin at max Mach or max q whose fins' leading edge is subsonic there (aero/supersonic.py
    ``edge_lift_ratio``): strip theory's lift, which its CP takes, overstates theirs, so with linear theory's (the
    fin and its image a delta of that sweep) the margin is worked out again, and below the required one it warns:
    a swept fin at Mach 2 lifting 45 % more than it can read GO at any margin. ``stage``: ``a`` is an upper stage's
    configuration and ``check`` its margin_stage_k, its smallest margin, judged so at its own burn's max Mach and
    max q (a sustainer's supersonic burn passed on strip theory's lift alone)."""
    names = ("max_mach", "max_q") if stage else \
        ({"margin_max_mach": "max_mach", "margin_max_q": "max_q"}.get(check.name, ""),)
    points = [(n, a.extras[n]) for n in names if a.extras.get(n)]
    if check.status != "pass" or not points:
        return check
    bounds = [(b, n, p) for n, p in points if (b := edge_bound_margin(a.rocket, p["mach"], p["cg"])) is not None]
    if not bounds or min(b[0] for b, _, _ in bounds) >= a.thresholds.stable:
        return check
    (low, fins, ratio, sweep), name, point = min(bounds, key=lambda bnp: bnp[0][0])
    there = f"at its {name.replace('_', ' ')} (Mach {point['mach']:.2f})" if stage else "there"
    return replace(check, status="warn", message=(
        f"{check.message} Its fins '{fins.name}' have a subsonic leading edge {there} (swept {sweep:.0f}°): the "
        f"supersonic lift taken is strip theory's, {(1 / ratio - 1) * 100:.0f} % above linear theory's for a "
        f"delta of that sweep (Stewart 1946); with that lift the margin is "
        f"{stability.margin_text(low, a.thresholds)} cal, below the {a.thresholds.stable:g} cal required."))


def _state_margin(name: str, where: str, m: float, t) -> Check:
    """A flight state's margin ``m`` (calibers) against the required one: below it (or unstable) a fail."""
    def texts() -> tuple[str, str, str]:
        shown, need = f"{stability.margin_text(m, t)} cal" if math.isfinite(m) else _cal(m), f"≥ {t.stable:g} cal"
        if not m >= t.unstable:
            return shown, need, (f"Unstable {where}: the CP is {_cal(-m)} ahead of the CG." if math.isfinite(m)
                                 else f"Unstable {where}: nothing gives a restoring normal force.")
        if m < t.stable:
            return shown, need, f"The margin {where} is {shown}, below the {t.stable:g} cal required."
        return shown, need, f"The margin {where} is {shown}."
    return Check.said(name, "fail" if not m >= t.unstable or m < t.stable else "pass", m, t.stable, "cal", texts)


def _overstable(m: float, where: str, t) -> Check:
    """The largest finite margin ``m``, at ``where``, past the overstable band's edge (a warning)."""
    def texts() -> tuple[str, str, str]:
        shown = f"{stability.margin_text(m, t)} cal"
        return shown, f"≤ {t.overstable:g} cal", (f"Overstable {where} ({shown}): more margin than it needs, and it "
                                                  "swings into each gust at once (fly --wind shows how far it turns).")
    return Check.said("overstable", "warn", m, t.overstable, "cal", texts)


def _memo_rule(memo: float) -> Check:
    """The memo's conservative design rule (information): the smallest CG ahead of the centre of lateral area."""
    def texts() -> tuple[str, str, str]:
        # Not met, it only informs: the envelope (the crosswind check) decides; met, nothing is left to decide.
        return (f"{sided(memo, 1.0, 2, 'at_least')} cal", "≥ 1 cal",
                f"Conservative design rule {'met' if memo >= 1.0 else 'not met'}: CG ≥ 1 cal ahead of the lateral "
                "area's centre at all α (memo fig. 9-17)" + ("." if memo >= 1.0 else "; the crosswind check decides."))
    return Check.said("memo_rule", "info", memo, 1.0, "cal", texts)


def burnout_unknown(a) -> Check:
    """The burnout margin of an assumed build whose launch CG is measured (--cg): the CG there rests on the mass,
    which is not known. Which way it moves does not: the propellant burning aft of the launch CG moves it forward,
    so the margin at burnout is at least the launch's (the verdict's, analysis.analyze)."""
    forward = a.burnout.cg <= a.launch.cg   # (the assumed mass's burnout CG: its side of the launch CG is the same)
    said = "The margin at burnout is not assessed: the mass is only assumed (weigh it: --mass)"
    if forward:
        return Check("margin_burnout", "info", NOT_ASSESSED, f"≥ {a.thresholds.stable:g} cal", None, None, "cal",
                     f"{said}; the propellant burns aft of the measured CG, so the CG moves forward and the margin "
                     "at burnout is at least the launch's.")
    return Check("margin_burnout", "warn", NOT_ASSESSED, f"≥ {a.thresholds.stable:g} cal", None, None, "cal",
                 f"{said}; the propellant burns ahead of the measured CG, so the margin shrinks by burnout, by as much "
                 "as the mass decides.")


def _fins_at_speed(a) -> list[Check]:
    """``fin_flutter`` at the max Mach of analyze's flight (none without one; its margin not assessed there, the
    flight's top speed still)."""
    fastest = a.extras.get("max_mach") or a.extras.get("fastest_unassessed")
    found = fin_flutter(a.rocket, fastest["mach"], fastest["speed"]) if fastest else None
    return [found] if found is not None else []


def fin_flutter(rocket, mach: float, speed: float) -> Check | None:
    """``fin_flutter`` (warn): past FLUTTER_MACH the fins' flutter and strength decide whether they stay on, and
    neither is modelled here: said, never passed over (a balsa fin at Mach 2 got GO with no word). None: slower,
    or no fins."""
    walls = [(f.thickness, f"fins '{f.name}'") for f in rocket.fins] + \
        [(t.outer_radius - t.inner_radius, f"tube fins' walls '{t.name}'") for t in rocket.tube_fins]
    if not walls or not mach >= FLUTTER_MACH:
        return None
    thinnest, u = min(walls, key=lambda w: w[0]), rocket.length_unit   # (the first to flutter, all else alike)
    which = ("the thinnest, " if len(walls) > 1 else "") + f"its {units.to(thinnest[0], u):.3g} {u} {thinnest[1]}"
    return Check("fin_flutter", "warn", f"Mach {mach:.2f}", "not assessed", mach, FLUTTER_MACH, "",
                 f"At Mach {mach:.2f} ({speed:.0f} m/s) fin flutter and the fins' strength decide whether they stay "
                 f"on, and neither is assessed here: check the flutter speed of {which} by NACA TN 4197 against that "
                 "speed, or fly fins of a material and thickness known to hold it.")


def _flight_states(a) -> list[tuple[str, str, float]]:
    """(check name, state, margin) where the flight is fastest (flight/max_mach.py: the CP at that Mach,
    the CG at that instant), one state when max Mach and max q fall together."""
    fastest, hardest = a.extras.get("max_mach"), a.extras.get("max_q")
    if not fastest or not hardest:
        return []
    stack = " of the first burn, the whole stack" if a.rocket.upper_motors else ""   # (an upper stage flies faster)
    if abs(fastest["time"] - hardest["time"]) < 0.02:
        return [("margin_max_mach", f"max Mach and max q{stack} (Mach {fastest['mach']:.2f})", fastest["margin_cal"])]
    return [("margin_max_mach", f"max Mach{stack} ({fastest['mach']:.2f})", fastest["margin_cal"]),
            ("margin_max_q", f"max q{stack} (Mach {hardest['mach']:.2f})", hardest["margin_cal"])]


def wind_flight_check(a, flight, rail) -> Check:
    """The margin at the largest angle of attack the rigid flight in the wind reaches after rail exit: aero/alpha.py's
    CP at that α and the flight's Mach there, the CG at that moment (the rail exit's, moved on by the burn since).
    In turbulence that flight is one draw of the gusts (its seed, said): the margin is judged too at the gust
    launch_wind states, at the rail's top (gust.py, ``_at_gust``), and the worse of the two governs."""
    dyn = flight.dynamics
    wind = air = f"{dyn.wind['speed']:.3g} m/s of wind" if dyn.wind else "still air"
    seeded = dyn.wind and dyn.wind.get("seed") is not None   # (a turbulent wind's: Wind.to_dict)
    if seeded:
        wind += f" (gust seed {dyn.wind['seed']}, one possible flight)"
    gust = _at_gust(a, flight, rail)
    if dyn.tumbled:
        return _tumbles(a, f"Unstable in flight in {wind}: {dyn.tumbled}" + ("" if gust is None else
                                                                             " " + _gust_words(gust)), gust)
    cg, since = (rail.cg, (flight.rail_exit or rail).time) if rail is not None else (a.launch.cg, 0.0)
    cg = cg_moved(a.rocket, cg, since, dyn.alpha_max_time)
    alpha, m = margin_at(a, dyn.alpha_max, cg, dyn.alpha_max_mach)
    where = (f"α {math.degrees(alpha):.1f}° (Mach {dyn.alpha_max_mach:.2f}), the most the flight in {wind} reaches "
             "after rail exit")
    if gust is None:
        return _in_wind_check(a, m, f"The margin at {where}, is {_cal(m)}.", air)
    gust["flight"] = {"seed": dyn.wind["seed"], "alpha_deg": math.degrees(alpha), "mach": dyn.alpha_max_mach,
                      "margin_cal": m}
    # the smaller margin shown; a gust past the CP's crossing fails whatever the margin there reads
    worse = min(m, gust["margin_cal"], key=_ordered)
    text = (f"{_gust_words(gust)} The seeded flight in {wind} reaches α {math.degrees(alpha):.1f}° (Mach "
            f"{dyn.alpha_max_mach:.2f}) at most after rail exit: margin {_cal(m)}.")
    which = "the seeded flight's margin" if _ordered(m) < _ordered(gust["margin_cal"]) else "the stated gust's margin"
    return _in_wind_check(a, worse, text, air, gust, fail=gust["status"] == "fail", which=which)


def _at_gust(a, flight, rail) -> dict | None:
    """The margin at the stated gust (gust.py) of a rigid flight's turbulent wind, met at rail exit (``rail``, else
    the flight's own): its α there, the margin at that α, the least over the states a crosswind meets there (the
    launch and rail-exit CGs, envelope.AT_RAIL_EXIT) with the CP at the rail exit's Mach, and the envelope's
    crosswind at rail exit where the CP passes ahead of the CG (``unstable_crosswind``; None: not by 90°); its
    ``status`` fail where the gust reaches that crosswind (or the margin there is below the unstable band), as the
    JSON's ``gust`` object (docs/json.md). None in a steady wind or without a rail exit or an envelope."""
    from .gust import stated_gust
    rail = rail or flight.rail_exit
    found = stated_gust(flight, rail.speed) if rail is not None and a.envelope is not None else None
    return _gust_margin(a, found, rail)


def _gust_margin(a, found, rail) -> dict | None:
    """``_at_gust``'s dict of the stated gust ``found`` (gust.Gust, None: none) met at the rail exit ``rail``."""
    env = a.envelope
    if found is None or rail is None or env is None:
        return None
    if env.rail_speed != rail.speed:   # (fly's analysis: the envelope at its rail exit, as analyze's assess makes it)
        env = with_rail_exit(env, rail.cg, rail.speed, None, at_mach(env.model, a.rocket, rail.mach))
    cgs = [a.launch.cg, rail.cg]   # (envelope.AT_RAIL_EXIT's states)
    m = min((margin_at(a, found.alpha, cg, rail.mach)[1] for cg in cgs), key=_ordered)
    w0 = env.crosswind(env.alpha_unstable)
    w0 = None if w0 is None or not math.isfinite(w0) else w0
    t = a.thresholds
    # (the day's gust, as its mean: below the required margin in it is a no-go, _in_wind_check's rule)
    status = "fail" if (w0 is not None and found.speed >= w0) or not m >= t.stable else "pass"
    return {"stated": found.stated, "reference_height": found.reference_height, "height": found.height,
            "mean": found.mean, "speed": found.speed, "sigmas": GUST_SIGMAS, "rail_speed": rail.speed,
            "alpha_deg": math.degrees(found.alpha), "margin_cal": m, "unstable_crosswind": w0, "status": status}


def _gust_words(gust: dict) -> str:
    """The sentence of the margin at the stated gust (``_at_gust``'s)."""
    w0 = gust["unstable_crosswind"]
    said = (f"At the stated gust, not one sample: {gust['speed']:.1f} m/s at the rail's top ({gust['height']:.1f} m "
            f"up; the profile's {gust['mean']:.1f} m/s mean there plus {gust['sigmas']:g} σ = "
            f"{gust['speed'] - gust['mean']:.1f} m/s, as launch_wind's {gust['stated']:.1f} m/s at "
            f"{units.height_text(gust['reference_height'])}) it leaves the rail at α {gust['alpha_deg']:.1f}°, "
            f"margin {_cal(gust['margin_cal'])}")
    if w0 is None:
        return said + " (the CP stays behind the CG to 90°)."
    if gust["speed"] >= w0:
        return said + (f": past the {w0:.1f} m/s crosswind at rail exit from which the CP passes ahead of the CG "
                       "(launch only if the gusts at the rail's top stay below it).")
    return said + f" (the CP passes ahead of the CG from a {w0:.1f} m/s crosswind at rail exit)."


MEASURED_FAR = 1.0   # calibers: a measured CG this far from the design's parts' is a slip in one or the other


def _measured_cg(a) -> list[Check]:
    """A measured CG (--cg) over MEASURED_FAR calibers from where the design's parts put it (warns): the margins
    then rest on the number given, and either the measurement (not ready to fly: the motor or the recovery out)
    or the design's masses is off; --cg 100 for a rocket whose parts balance at 240 mm read STABLE, GO, every check
    passing, for one 1.98 cal unstable."""
    if a.predicted_cg is None:
        span = a.rocket.mesh.parts_cg_span if a.rocket.mesh is not None else None
        return _measured_cg_from_tail(a, span) if span is not None else []
    measured, predicted, d, unit = a.launch.cg, a.predicted_cg, a.rocket.reference_diameter, a.rocket.length_unit
    off = abs(measured - predicted) / d
    if off <= MEASURED_FAR:
        return []
    way, shown = "ahead of" if measured < predicted else "behind", sided(off, MEASURED_FAR, 1, "at_most")
    # a mesh's CG is its stated build's (inputs/mesh/mass_model.py) with the masses given beside it
    whose, fix = (("the mesh's stated build and the masses given with it", "the build (--material, --density, "
                   "--wall, --infill) or those masses") if a.rocket.mesh is not None
                  else ("the design's parts", "the design's masses"))
    length = a.rocket.length
    # measured from the tail end, not the nose tip: taken from the tail, it agrees with the parts as closely as a
    # measurement needs to (MEASURED_FAR)
    from_tail = abs(length - measured - predicted) / d <= MEASURED_FAR
    tail = (f" (measured from the tail? {units.to(length, unit):.4g} − {units.to(measured, unit):.4g} = "
            f"{units.to(length - measured, unit):.4g} {unit} from the nose tip, within {MEASURED_FAR:g} cal of it)"
            if from_tail else "")
    message = (f"the measured CG ({units.to(measured, unit):.4g} {unit}, --cg) is "
               f"{units.to(abs(measured - predicted), unit):.4g} {unit} ({shown} cal) {way} the "
               f"{units.to(predicted, unit):.4g} {unit} {whose} put it at{tail}: measure it again ready to "
               f"fly (motor and recovery in, from the nose tip), or correct {fix}; the margins here are the "
               "measured CG's")
    # the tail reading, which the parts bear out: where the measured CG's launch margin passes and that reading's
    # does not, one reading is GO and the other NO-GO (as a finding's, ``_reading_flips``)
    shown_margin, required = static_margins(a)[0], a.thresholds.stable
    read = shown_margin - (length - 2 * measured) / d   # (the CP's place kept: the CG moved to length − measured)
    undecided = from_tail and shown_margin >= required > read
    if undecided:
        message = (f"One reading of the design is GO, the other NO-GO: {message}; read from the tail, the launch "
                   f"margin is {read:.2f} cal, below the {required:g} cal required.")
    return [Check("measured_cg", "warn", f"{shown} cal", f"≤ {MEASURED_FAR:g} cal", off, MEASURED_FAR, "cal",
                  message if undecided else _sentence(message), "at_most", undecided=undecided)]


def _probe_cg(a) -> list[Check]:
    """A mesh whose nose tip is a slender probe's (a pitot tube ahead of the nose cone: MeshData.probe) at a measured
    --cg: read from the nose cone's own tip, where a flyer measures, the CG is the probe's length further aft. Where
    that reading is NO-GO and the one given GO, undecided: the 500 mm test rocket with a 55 mm pitot tube, balanced
    at 380 mm from its cone's tip (0.62 cal), given so, read 1.99 cal, GO."""
    probe = a.rocket.mesh.probe if a.rocket.mesh is not None else None
    if probe is None or not a.cg_given:
        return []
    d, unit, measured = a.rocket.reference_diameter, a.rocket.length_unit, a.launch.cg
    shown, required = static_margins(a)[0], a.thresholds.stable
    read = shown - probe / d
    if not shown >= required > read:
        return []
    to = lambda x: f"{units.to(x, unit):.4g}"   # noqa: E731
    message = (f"One reading of the design is GO, the other NO-GO: the measured CG ({to(measured)} {unit}, --cg) is "
               f"taken from the tip of the probe ahead of the nose cone; measured from the nose cone's own tip, "
               f"{to(probe)} {unit} behind it, it is at {to(measured + probe)} {unit}, and the launch margin "
               f"{read:.2f} cal, below the {required:g} cal required: give --cg from the probe's tip.")
    return [Check("measured_cg", "warn", f"{read:.2f} cal", f"≥ {required:g} cal", read, required, "cal", message,
                  "at_least", undecided=True)]


def _measured_cg_from_tail(a, span: tuple[float, float]) -> list[Check]:
    """A mesh whose build is only assumed (--mass alone) at a measured --cg: no build is stated to check it against,
    but its bracketing readings (``span``: a uniform solid to a thin shell) are known. A --cg that, read from the tail,
    lies nearer them by over MEASURED_FAR calibers is questioned as a design's is (``_measured_cg``); where the two
    readings are one GO and one NO-GO, undecided: a 500 mm mesh weighed 250 g whose builds balance at 311–332 mm, at
    --cg 120 mm (its own mass placed at 58 mm, in the nose cone), read OVERSTABLE 7.12 cal, GO; from the tail it
    is 380 mm, 0.62 cal."""
    measured, d, unit, length = a.launch.cg, a.rocket.reference_diameter, a.rocket.length_unit, a.rocket.length
    lo, hi = span
    def off(x: float) -> float:   # calibers outside the span
        return max(lo - x, x - hi, 0.0) / d
    given, tail = off(measured), off(length - measured)
    item = a.rocket.mesh.item
    # the mesh's own mass placed for the tail reading (construction.balanced_at's moment balance) must lie inside
    tail_x = item.x + (length - 2 * measured) * a.launch.mass / item.mass if item is not None else -1.0
    if given <= MEASURED_FAR or tail > given - MEASURED_FAR or not 0.0 <= tail_x <= length:
        return []
    way = "ahead of" if measured < lo else "behind"
    near = lo if measured < lo else hi
    to = lambda x: f"{units.to(x, unit):.4g}"   # noqa: E731
    message = (f"the measured CG ({to(measured)} {unit}, --cg) is {to(abs(measured - near))} {unit} "
               f"({sided(given, MEASURED_FAR, 1, 'at_most')} cal) {way} where the mesh's builds put it "
               f"({to(lo)}–{to(hi)} {unit}, a uniform solid to a thin shell, with the masses given beside it): "
               f"measured from the tail? {to(length)} − {to(measured)} = {to(length - measured)} {unit} from the "
               "nose tip lies nearer them; measure it again ready to fly (motor and recovery in, from the nose tip); "
               "the margins here are the measured CG's")
    shown_margin, required = static_margins(a)[0], a.thresholds.stable
    read = shown_margin - (length - 2 * measured) / d   # (the CP's place kept: the CG moved to length − measured)
    undecided = shown_margin >= required > read
    if undecided:
        message = (f"One reading of the design is GO, the other NO-GO: {message}; read from the tail, the launch "
                   f"margin is {read:.2f} cal, below the {required:g} cal required.")
    return [Check("measured_cg", "warn", f"{sided(given, MEASURED_FAR, 1, 'at_most')} cal",
                  f"≤ {MEASURED_FAR:g} cal", given, MEASURED_FAR, "cal",
                  message if undecided else _sentence(message), "at_most", undecided=undecided)]


def _departure(a, checks, launch_of, wind_limit: float, launch_cg) -> list[Check]:
    """A slow departure (departure.py) flown in a crosswind at the wind limit: its turn by burnout. ``launch_of()``:
    the launch it leaves by, made only for a slow departure (most rockets' is not)."""
    motor = a.rocket.motor
    burn_ratio = motor.motor.average_thrust / (a.launch.mass * G0) if motor is not None else math.inf
    slow = slow_departure(checks, burn_ratio)
    judged = slow and in_wind_limit(a.rocket, launch_of(), wind_limit, *slow, burn_ratio,
                                    lambda day, roll: wind_flight(a.rocket, day, launch_cg, roll),
                                    turn_rolls(a.rocket, launch_cg))
    if not judged:
        return []
    status, value, number, message = judged
    if status != "pass" and motor is not None:   # bare masses read in kg for want of a units mass: that unit first
        lighter = _lighter(a, motor.motor, launch_of().rail_length)
        hint = outweighing_slip(a.rocket, lambda shed: lighter(shed)[0] >= RAIL_SPEED_GUIDELINE and
                                 lighter(shed)[1] >= THRUST_TO_WEIGHT_WARN)
        message = _unit_first(message, hint)
    return [Check("departure", status, value, f"≤ {PATH_WARN:g}° turn", number, PATH_WARN, "deg", message,
                  "at_most")]


def departure_from(rocket, launch, wind_limit: float = WIND_LIMIT) -> Check | None:
    """Analyze's ``departure`` check of ``rocket`` leaving the ``launch``'s rail in its air (``fly``'s words of it,
    whatever wind it flies in): None where analyze gives none (a fast departure, a model not assessed)."""
    from .analysis import analyze
    from .flight.rail import launch_in, rail_exit
    from .flight.vehicle import vehicle_of
    if rocket.motor is None or rocket.incomplete or not rocket.flies_whole:
        return None
    vehicle = vehicle_of(rocket, launch.atmosphere)
    rail = rail_exit(rocket, launch_in(launch.rail_length, vehicle), vehicle=vehicle)   # analyze's, on a plumb rail
    if rail is None:
        return None
    a = analyze(rocket)
    found = _departure(a, _motor(a, rail, launch.rail_length), lambda: launch, wind_limit, None)
    return found[0] if found else None

def path_turning_most(rocket, flight, day, cg: float | None = None) -> list[Check]:
    """``path_at_burnout`` of ``rocket``'s ``flight`` on the ``day`` (``wind_flight``'s), or of the same flight at the
    roll turning it further into the wind (departure.turning_most: a rocket whose normal force changes with roll)."""
    if day is None:
        return path_at_burnout(flight)
    turned, at_roll = turning_most(rocket, flight, lambda roll: wind_flight(rocket, day, cg, roll), cg)
    return path_at_burnout(turned, at_roll=at_roll)


def path_at_burnout(flight, offset: float = 0.0, stage: str = "", at_roll: str = "") -> list[Check]:
    """How far the flight in the wind has turned into it from its rail by burnout (``flight_path``: the weathercocking,
    flight/rigid.py's); in still air off a tilted rail, how far it has drooped under gravity. An overstable rocket in
    8 m/s turned 36° off a vertical rail (61° from the vertical off a 25° one: apogee 71 m, ejecting 43 m up at 31 m/s)
    with every other check passing. Past 30° (as far as the safety code lets a model rocket's launcher lean) it warns;
    past 45° its climb has become more sideways than up, and it fails. So does a path tilted past 45° from the vertical
    there, the rail's lean and the turn added (a legal 30° rail and a 17° turn in 20 mph: 47°, apogee 219 m of 379 m,
    was GO); the rail's own lean alone is the rail_angle check's. No check of a flight that tumbles (margin_in_wind
    says) or burns out on the ground. A staged flight's is its last upper ``stage``'s flight, whose turn is from the
    launch rail (``offset``: its clock's start, s after launch). ``at_roll``: the roll it was flown at, where its normal
    force changes with roll (``turning_most``)."""
    dyn = flight.dynamics
    if dyn.tumbled or flight.landing is None:
        return []
    if flight.burnout is None:   # burning to its apogee (the burnout check): no climb to judge, so said why not
        whose = f"the {stage} motor" if stage else "its motor"
        return [Check("flight_path", "info", "not judged", f"≤ {PATH_WARN:g}° turn", None, PATH_WARN, "deg",
                      f"Its {'turn into the wind' if in_wind(flight) else 'path'} is not judged: {whose} still "
                      f"burns at its apogee "
                      f"({flight.apogee.time + offset:.2f} s), with no burnout to judge it at (the burnout check).",
                      "at_most")]
    turn, tilt = math.degrees(abs(dyn.weathercock)), math.degrees(dyn.burnout_tilt)
    when = f"the {stage} motor's burnout" if stage else "burnout"
    # in still air (no wind to turn into) the path off a tilted rail only droops under gravity: the gravity turn
    still = not in_wind(flight)
    how = "drooped {} under gravity" if still else \
        f"turned {{}} {'into' if dyn.weathercock >= 0 else 'away from'} the wind"
    said = (f"By {when} ({flight.burnout.time + offset:.2f} s) the flight{', ' + at_roll + ',' if at_roll else ''} has "
            f"{how.format(turn_text(turn))} from its rail ({turn_text(tilt)} from the vertical)")
    limit = f"≤ {PATH_WARN:g}° turn"
    if tilt > PATH_FAIL and turn <= PATH_FAIL:   # a legal lean plus a modest turn: 30° + 17° flew 219 m, GO
        return [Check("flight_path", "fail", f"{turn_text(tilt)} tilt", f"≤ {PATH_FAIL:g}° tilt", tilt, PATH_FAIL,
                      "deg", f"{said}: {tilt_said(still=still)}; {'' if still else 'less wind, '}a launcher nearer "
                      "the vertical, a longer rail or faster off it.", "at_most")]
    if turn > PATH_FAIL:
        return [Check("flight_path", "fail", turn_text(turn), limit, turn, PATH_WARN, "deg",
                      f"{said}: past {PATH_FAIL:g}° it {'droops' if still else 'weathercocks'} more sideways than up "
                      f"({'a launcher nearer the vertical' if still else 'less wind'}, a longer rail or faster off it"
                      f"{'' if still else ', or a margin less overstable'}).", "at_most")]
    if turn > PATH_WARN:
        return [Check("flight_path", "warn", turn_text(turn), limit, turn, PATH_WARN, "deg",
                      f"{said}: more than {PATH_WARN:g}°, it "
                      f"{'droops far under gravity' if still else 'weathercocks strongly'}.", "at_most")]
    return [Check("flight_path", "pass", turn_text(turn), limit, turn, PATH_WARN, "deg", f"{said}.", "at_most")]


def wind_flight(rocket, day, cg: float | None = None, roll: float | None = None):
    """The rigid-body flight on the ``day`` (flight.rail.Launch: its wind, launcher and air; flight/rigid.py) whose
    largest angle of attack ``margin_in_wind`` weighs, as analyze and a study's row fly it; at a measured launch CG
    ``cg`` its pitch moment is about that CG (lumped.py: the structure moved as one to balance there); at the
    analysis's roll, or Barrowman's extra ``roll`` (departure.turn_rolls'). None without a motor, or when it never
    leaves the rail (the rail-exit check says so)."""
    from .flight.trajectory import fly
    from .lumped import balanced
    if rocket.motor is None:
        return None
    try:
        return fly(rocket if cg is None else balanced(rocket, cg), day, method="rigid", launch_cg=cg, roll=roll)
    except ValueError:
        return None


def cg_moved(rocket, cg: float, since: float, t: float | None) -> float:
    """``cg``, the CG at ``since`` (s on the motor's clock), moved on as the burn moves it by ``t`` (max_mach.cg_at:
    the motor's mass falling at its fixed CG, as the max-Mach margin's CG); ``cg`` itself at ``since`` (or no t)."""
    if t is None or t == since or rocket.motor is None:
        return cg
    from .flight.max_mach import cg_at
    then, now = cg_at(rocket, [since, t]).tolist()
    return cg + (now - then)


def margin_at(a, alpha: float, cg: float, mach: float) -> tuple[float, float]:
    """(α, the margin there in calibers) of analysis ``a``: aero/alpha.py's CP at α and ``mach`` (the flight's
    there, not the analysis's: a flight at Mach 0.06 read 1.53 cal at --mach 0.9, 1.30 at its own) against ``cg``;
    a nose-first flight's α, to 90° at most."""
    alpha = min(alpha, math.pi / 2)
    model = at_mach(a.envelope.model, a.rocket, mach)
    return alpha, float((model.cp(np.array([alpha]))[0] - cg) / a.rocket.reference_diameter)


def _in_wind_check(a, m: float, text: str, air: str, gust: dict | None = None, fail: bool = False,
                   which: str | None = None) -> Check:
    """The margin_in_wind check of margin ``m`` in ``air`` (its words: "5 m/s of wind"), ``which`` of the margins
    ``text`` gives it is (None: its one, said last); ``gust``: the margin at
    the stated gust (``_at_gust``), whose ``fail`` (the gust reaches the CP's crossing) fails it whatever ``m``
    reads. The wind is the day's as the user stated it (--wind, [launch] wind), not a hypothetical one: a margin
    below the required one in it fails (it warned, and a 0.89 cal flight in 5 m/s read GO under an envelope that
    said to fly only below 3.5 m/s); the envelope's check against the code's 20 mph is the one that warns."""
    t = a.thresholds
    status = "fail" if fail or not m >= t.stable else "pass"
    shown = _cal(m) if not math.isfinite(m) else f"{stability.margin_text(m, t)} cal"
    if math.isfinite(m) and t.unstable <= m < t.stable:   # (below the CP's crossing: its sentence says so)
        # (named where the text gives two: "That" followed the seeded flight's 1.07 cal, meaning the gust's 0.87)
        said = "That" if which is None else f"{which[:1].upper()}{which[1:]}, {_cal(m)},"
        text += f" {said} is below the {t.stable:g} cal required: no-go in {air}."
    return Check("margin_in_wind", status, shown, f"≥ {t.stable:g} cal", m, t.stable, "cal", text, gust=gust)


def _tumbles(a, text: str, gust: dict | None = None) -> Check:
    t = a.thresholds
    return Check("margin_in_wind", "fail", "tumbles", f"≥ {t.stable:g} cal", None, t.stable, "cal", text,
                 gust=gust)


def flies_the_day(day) -> bool:
    """Whether analyze's checks fly the rigid flight of the ``day`` (a flight.rail.Launch, or None) rather than the
    memo's still, vertical one: in a wind, or off a tilted launcher in still air (a 30° rail flew 167 m, deploying
    at 33 m/s, where the vertical flight read 254 m and 6.8 m/s: GO)."""
    return day is not None and (not day.wind.calm or tilted(day))


def tilted(day) -> bool:
    return day is not None and day.angle != 0.0


def in_wind(flight) -> bool:
    w = flight.dynamics.wind if flight.dynamics is not None else None
    return bool(w) and (w["speed"] > 0 or w["turbulence"] > 0)


def least_margin_after(upper, rocket, flight) -> tuple[tuple[float, float], float, float]:
    """((α, margin), Mach, t) where the upper stage's ``flight`` (``rocket``'s, analysis ``upper``; its clock from
    its separation) has its least margin in the wind, from the start to its apogee (or ejection) while the air grips
    as at the start (Mach at least the start's, as flight/rigid.dynamics' α_max): each sample's CP at its α and Mach
    (aero/alpha.py) against its CG then (``cg_moved``). Its α stays near 0 in a wind, so α_max fell on any sample
    (2.14–2.60 cal as the wind went 4–8 m/s) and the governing point is the Mach's and the burning CG's."""
    from .flight.max_mach import cg_at
    t, alpha, mach = flight.t, flight.alpha, flight.mach
    peak = flight.coast_apogee or flight.apogee
    end = min(peak.time, flight.ejection.time if flight.ejection else math.inf)
    window = np.flatnonzero((t >= 0.0) & (t <= end) & (mach >= mach[0]) & np.isfinite(alpha))
    dyn = flight.dynamics
    if window.size == 0:
        return margin_at(upper, dyn.alpha_max, cg_moved(rocket, upper.launch.cg, 0.0, dyn.alpha_max_time),
                         dyn.alpha_max_mach), dyn.alpha_max_mach, dyn.alpha_max_time
    a_k, m_k = np.minimum(alpha[window], math.pi / 2), mach[window]
    cg = upper.launch.cg + cg_at(rocket, t[window]) - cg_at(rocket, [0.0])[0]
    cp = np.empty(window.size)
    for m in np.unique(np.round(m_k, 2)):   # the CP at Mach bins of 0.01, the least then taken at its own Mach
        here = np.round(m_k, 2) == m
        cp[here] = at_mach(upper.envelope.model, upper.rocket, float(m)).cp(a_k[here])
    k = int(np.argmin(cp - cg))
    return margin_at(upper, float(a_k[k]), float(cg[k]), float(m_k[k])), float(m_k[k]), float(t[window][k])


def staged_wind_check(a, staged, rail) -> Check:
    """A staged flight in the wind: the margin at the largest angle of attack of the stack's boost (rail exit
    to separation, the stack's CP(α)) and of the last upper stage's flight after its separation (its own CP(α),
    aero/alpha.py), each CP at the flight's Mach there and the CG at that moment (the stack's from rail exit, the
    upper stage's from its launch CG, each moved on by its motor's burn: ``cg_moved``); the smaller
    governs. A middle configuration of a
    three-stage stack is checked statically only (``with_configurations``)."""
    from .analysis import analyze
    from .gust import staged_gust
    dyn = staged.flight.dynamics
    wind = air = f"{dyn.wind['speed']:.3g} m/s of wind"
    if dyn.wind.get("seed") is not None:   # (a turbulent wind's: Wind.to_dict)
        wind += f" (gust seed {dyn.wind['seed']}, one possible flight)"
    # in turbulence the stack too is judged at the stated gust at the rail's top (a single stage's rule, _at_gust):
    # its seeded flight alone read GO where the gust took it past its α limit (two_stage in 6 m/s, 45 %)
    gust = _gust_margin(a, staged_gust(staged, rail.speed) if rail is not None else None, rail)
    if dyn.tumbled:
        return _tumbles(a, f"Unstable in flight in {wind}: {staged.flight_name}: {dyn.tumbled}" + (
            "" if gust is None else " " + _gust_words(gust)), gust)
    upper = analyze(staged.last, mach=a.mach)
    boost_phase = staged.phases[0]
    since = boost_phase.rail_exit_time if rail is not None and boost_phase.rail_exit_time is not None else 0.0
    boost_cg = cg_moved(a.rocket, rail.cg if rail is not None else a.launch.cg, since, boost_phase.alpha_max_time)
    boost = margin_at(a, boost_phase.alpha_max, boost_cg, boost_phase.alpha_max_mach)
    coast, coast_mach, coast_time = least_margin_after(upper, staged.last, staged.flight)
    text = (f"In {wind} the margin is {_cal(boost[1])} at α {math.degrees(boost[0]):.1f}° (Mach "
            f"{boost_phase.alpha_max_mach:.2f}), the most the stack reaches from rail exit to separation, and "
            f"{_cal(coast[1])} at α {math.degrees(coast[0]):.1f}° (Mach {coast_mach:.2f}, "
            f"{'at its start' if coast_time < 0.005 else f'{coast_time:.2f} s into its own flight'}), the least "
            f"'{staged.flight_stage or staged.flight_name}' has after it.")
    stack_first = _ordered(boost[1]) <= _ordered(coast[1])
    which = "the stack's margin in its boost" if stack_first else "the margin after separation"
    m = min(boost[1], coast[1])
    if gust is None:
        return _in_wind_check(a, m, text, air, which=which)
    alpha, mach = (boost[0], boost_phase.alpha_max_mach) if stack_first else (coast[0], coast_mach)
    gust["flight"] = {"seed": dyn.wind["seed"], "alpha_deg": math.degrees(alpha), "mach": mach, "margin_cal": m}
    if _ordered(gust["margin_cal"]) <= _ordered(m):
        which = "the stated gust's margin"
    return _in_wind_check(a, min(m, gust["margin_cal"], key=_ordered), f"{_gust_words(gust)} {text}", air, gust,
                          fail=gust["status"] == "fail", which=which)


def _envelope_check(env, rail) -> Check:
    """The envelope's crosswind at rail exit against the wind limit, both at the height the limit is given at (10
    m, or the day's wind's: the envelope's ``wind_height``): the crosswind at the rail's top brought there on the
    day's profile (a 7.0 m/s crosswind at a 1.2 m rail's top, 9.9 m/s at 10 m, was no-go against a 20 mph limit
    whose wind is 6.3 m/s there), both heights said."""
    if env is None:
        return Check("envelope", "info", "—", "", None, None, "",
                     "No envelope: the rocket has no CP against angle of attack.")
    lim, unst = env.alpha_limit, env.alpha_unstable
    angle = "none up to 90°" if lim is None else f"{math.degrees(lim):.1f}°"
    wind = env.wind_limit
    if env.rail_speed is None:
        return Check("envelope", "info", angle, f"{env.required:g} cal", _deg(lim), None, "deg",
                     f"Below the {env.required:g} cal required already at α = 0." if lim == 0 else
                     f"The margin stays ≥ {env.required:g} cal up to α = {angle}" if lim is not None else
                     f"The margin stays ≥ {env.required:g} cal up to 90°; no rail exit to turn it into a crosswind.")
    w, w0 = env.at_wind_height(env.max_crosswind), env.at_wind_height(env.crosswind(unst))

    def shown() -> tuple[str, str]:   # (the crosswind, the limit's words)
        # (the crosswind and the wind limit to the digits that keep them apart: 8.86 against 8.94 is no "8.9 ≥ 8.9")
        ws, winds = pair(w, wind, 1, "at_least") if math.isfinite(w) else (f"{w:.1f}", f"{wind:.1f}")
        return ws, f"≥ {winds} m/s wind"
    if not (unst == 0 or lim == 0 or (w0 is not None and w0 < wind)):   # a warning or a pass: its words when read
        return Check.said("envelope", "warn" if w < wind else "pass", w, wind, "m/s",
                          lambda: _envelope_words(env, angle, w, wind, *shown()))
    ws, limit = shown()
    if unst == 0:
        return Check("envelope", "fail", "0 m/s", limit, 0.0, wind, "m/s",
                     "Unstable already at α = 0: no crosswind is safe.")
    if lim == 0:   # as below: a fail where a crosswind within the limit makes it unstable, else a warning
        unstable = w0 < wind   # (inf: the CP stays behind the CG to 90°)
        passes = ("the CP stays behind the CG to 90°" if not math.isfinite(w0) else
                  f"from a crosswind of {_at_heights(env, w0)}" + ("" if unstable else
                                                                  f", above the {_limit_said(env)},")
                  + " the CP passes ahead of the CG")
        return Check("envelope", "fail" if unstable else "warn", "0 m/s", limit, 0.0, wind, "m/s",
                     f"Below the {env.required:g} cal required already at α = 0; {passes}.")
    if w0 is not None and w0 < wind:
        return Check("envelope", "fail", f"{ws} m/s", limit, w, wind, "m/s",
                     f"A crosswind of {_at_heights(env, w0)} puts it at α = {math.degrees(unst):.0f}°, where the "
                     f"CP passes ahead of the CG ({_limit_said(env)}); " + (
                         f"fly only below {ws} m/s{_height(env)}." if env.max_crosswind >= 0.05 else
                         f"in the lightest crosswind its margin falls below {env.required:g} cal."))


def _envelope_words(env, angle: str, w: float, wind: float, ws: str, limit: str) -> tuple[str, str, str]:
    """(value, limit, message) of an envelope check that warns (a crosswind ``w`` below the ``wind`` limit keeps the
    required margin) or passes, both at the envelope's ``wind_height``: ``ws`` and ``limit`` the crosswind's words
    and the limit's, ``angle`` its α limit's."""
    if w < wind:
        # (either height's figure read as 0.0: no wind to fly in)
        return f"{ws} m/s", limit, ((f"Fly only in winds below {ws} m/s{_height(env)}{_at_top(env, w)}: above it"
                                     if env.max_crosswind >= 0.05 else "In the lightest crosswind")
                                    + f" the margin falls below {env.required:g} cal at rail exit{rail_said(env)} "
                                    f"(α {angle}, {env.governing or 'rail exit'} CG).")
    text = "any crosswind" if not math.isfinite(w) else f"winds up to {ws} m/s{_height(env)}{_at_top(env, w)}"
    # ("α up to none up to 90°", it read)
    reach = "at every α to 90°" if env.alpha_limit is None else f"α up to {angle}"
    return ("any" if not math.isfinite(w) else f"{ws} m/s", limit,
            f"The margin stays ≥ {env.required:g} cal in {text} at rail exit{rail_said(env)} ({reach}"
            + (f"; {_limit_said(env)})." if math.isfinite(w) else ")."))


def _profiled(env) -> bool:
    """Whether the wind at the rail's top differs from the wind at the envelope's ``wind_height`` (not a uniform
    profile, nor a rail's top at that height)."""
    return abs(env.rail_top_ratio - 1.0) >= 1e-3


def _height(env) -> str:
    """" at 10 m": the height the envelope's winds are given at, where the wind profile has one."""
    return f" at {units.height_text(env.wind_height)}" if _profiled(env) else ""


def _at_top(env, w: float) -> str:
    """" (6.2 m/s at the rail's top)": a wind ``w`` at the envelope's ``wind_height`` as the crosswind at rail exit
    that it is there (flight/wind.py's profile), "" where the two are the same."""
    return f" ({w * env.rail_top_ratio:.1f} m/s at the rail's top)" if _profiled(env) and math.isfinite(w) else ""


def _at_heights(env, w: float) -> str:
    """"9.9 m/s at 10 m (7.0 m/s at the rail's top, at rail exit)": a wind ``w`` at ``wind_height`` said at both."""
    if not _profiled(env):
        return f"{w:.1f} m/s at rail exit"
    return (f"{w:.1f} m/s at {units.height_text(env.wind_height)} ({w * env.rail_top_ratio:.1f} m/s at the rail's "
            "top, at rail exit)")


def _limit_said(env) -> str:
    """"the wind limit 8.9 m/s at 10 m, 6.2 m/s at the rail's top" (NFPA 1122 and the NAR code's 20 mph)."""
    return f"wind limit {env.wind_limit:.1f} m/s{_height(env)}" + (
        f", {env.limit_at_rail_top:.1f} m/s at the rail's top" if _profiled(env) else "")


def _envelope_beside_flight(checks: list[Check], env, wind: dict) -> list[Check]:
    """The envelope's "fly only below W" beside a flight in the day's stated wind above W (both at the height the
    wind is given at: the crosswind at the rail's top against a wind at 10 m said it of a 6 m/s flight under a
    7.0 m/s limit). That wind is no hypothetical one (the code's 20 mph, against which the envelope only warns): the
    rocket's own limit is passed, so it fails (freeform fins in 5 m/s under "fly only below 3.5 m/s" read GO), as
    the stated gust does past it (``_at_gust``). The envelope is a static estimate, the whole wind at the rail's top
    across the rocket at rail exit at once (α = atan(W/V)); a flight that turns into it as it leaves and keeps the
    margin is said beside it, so the two do not read as a contradiction."""
    flown = next(c for c in checks if c.name == "margin_in_wind")
    shown = next((c for c in checks if c.name == "envelope"), None)
    speed = (wind or {}).get("speed", 0.0)
    if shown is None or shown.status != "warn" or not speed > env.at_wind_height(env.max_crosswind):
        return checks
    said = (f" The day's {speed:.3g} m/s wind{_height(env)} is above it: no-go in this wind" +
            (f" (the flight in it turns into it as it leaves the rail and keeps {flown.value}, but the static "
             "estimate, the whole wind across the rocket at rail exit, is the one judged)." if flown.status == "pass"
             else "."))
    # (the code's limit still the one it warns under; the day's wind the one it fails under, as fail_bound says)
    limit = f"{shown.limit} (no-go < {speed:.3g}, the day's)"
    return [replace(c, status="fail", limit=limit, fail_bound=speed, message=c.message + said) if c is shown else c
            for c in checks]


NOT_CHECKED = "the rail exit, thrust-to-weight and recovery cannot be checked"   # what no flight leaves


def _not_flown(value_text: str, limit_text: str, message: str) -> list[Check]:
    """The motor check of a rocket not flown (no motor, one not found, a part or a mass missing): a warning."""
    return [Check("motor", "warn", value_text, limit_text, None, None, "", message)]


def _motor(a, rail, rail_length: float) -> list[Check]:
    """Rail-exit speed and thrust-to-weight (nothing without a motor but a note)."""
    rocket = a.rocket
    if rocket.motor is None and rocket.motors_missing:   # named in the design: the reason says what to give
        return _not_flown("not flown", "a motor", _sentence(f"{rocket.no_motor_words}: {NOT_CHECKED} (give its thrust "
                                                            "curve with --motor FILE.eng, or a motor windtunnel motors "
                                                            "lists)"))
    # a mass is missing (another motor's, the airframe's), or a mesh's is not known (its units a guess, shells
    # doubled): not flown; a mesh of a part alone is said to be one first (the coverage's reason leads with it)
    if rocket.motor is not None and rocket.mass_only and not part_alone(rocket):
        why = f"{rocket.no_motor_words}, so its mass is missing" if rocket.motors_missing else \
            "the mesh's mass is not known: see the coverage" if rocket.mesh is not None else \
            "the airframe's mass is missing"
        return _not_flown("not flown", "a rocket's mass",
                          f"The {rocket.motor.motor.designation} is not flown ({why}): {NOT_CHECKED}.")
    if rocket.motor is not None and not rocket.cp_assessed:   # a part is missing: its flight is another rocket's
        return _not_flown("not flown", "every part modelled",
                          f"The {rocket.motor.motor.designation} is not flown: the model is not of the whole rocket "
                          "(see the coverage), and a flight of the parts modelled is another rocket's, so "
                          f"{NOT_CHECKED}.")
    if rocket.motor is not None and rocket.mass_assumed:   # a bare mesh's solid-PLA weight: no rocket's flight
        from .refusals import MASS_ASSUMED, MASS_REMEDY
        return _not_flown("not flown", "a rocket's mass",
                          f"The {rocket.motor.motor.designation} is not flown: its mass is only assumed "
                          f"({MASS_ASSUMED}), so {NOT_CHECKED}; {MASS_REMEDY}.")
    if rocket.motor is None and rocket.unlit:   # OpenRocket flies nothing: no go, not a flight of another rocket
        return [Check("motor", "fail", "none lit", "one lit at launch", None, None, "", _sentence(rocket.unlit))]
    if rocket.motor is None:
        return _not_flown("none", "a motor", f"No motor in the design: {NOT_CHECKED} (add one: "
                                             f"{rocket.motor_advice}).")
    motor = rocket.motor.motor
    weight = a.launch.mass * G0
    t_end = rail.time if rail is not None else motor.burn_time
    ratio = _average_thrust(motor, t_end) / weight if weight > 0 else math.inf
    out, lighter = [], _lighter(a, motor, rail_length)

    def speed() -> str:   # the rail-exit speed as shown, on its side of the guideline
        return sided(rail.speed, RAIL_SPEED_GUIDELINE, 1, "at_least")
    if rail is None:
        # bare masses read in kg for want of a units mass (the Big Bertha's ounces, 820 g on a C6): that unit first
        hint = mass_unit_slip(rocket, lambda shed: _average_thrust(motor, t_end) > (a.launch.mass - shed) * G0)
        said = (f"{hint.read}: the {motor.designation} never lifts its {units.mass_words(a.launch.mass)} off a "
                f"{rail_length:g} m rail; {hint}" if hint else
                f"The {motor.designation} never lifts it off a {rail_length:g} m rail.")
        out.append(Check("rail_exit_speed", "fail", "0 m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s", 0.0,
                         RAIL_SPEED_GUIDELINE, "m/s", _sentence(said)))
    elif short := rail_short(rocket, rail_length):
        # No guidance at all, whatever the speed after a centimetre: the NAR Model Rocket Safety Code (6, Launcher)
        # asks for "rigid guidance until the rocket has attained a speed that ensures a stable flight".
        out.append(Check("rail_exit_speed", "fail", f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
                         rail.speed, RAIL_SPEED_GUIDELINE, "m/s",
                         f"It leaves the {rail_length:.3g} m rail at {speed()} m/s unguided: {short}."))
    elif rail.speed < RAIL_SPEED_GUIDELINE:
        hint = outweighing_slip(rocket, lambda shed: lighter(shed)[0] >= RAIL_SPEED_GUIDELINE)
        out.append(Check("rail_exit_speed", "warn", f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
                         rail.speed, RAIL_SPEED_GUIDELINE, "m/s",
                         _unit_first(f"It leaves the {rail_length:.3g} m rail at {speed()} m/s, below the "
                                     f"{RAIL_SPEED_GUIDELINE:g} m/s guideline: use a longer rail or a motor with more "
                                     f"thrust{_unguided(rocket, rail_length)}.", hint)))
    else:
        out.append(Check.said("rail_exit_speed", "pass", rail.speed, RAIL_SPEED_GUIDELINE, "m/s", lambda: (
            f"{speed()} m/s", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s",
            f"It leaves the {rail_length:.3g} m rail at {speed()} m/s{_unguided(rocket, rail_length)}.")))
    status = "fail" if ratio <= 1 else "warn" if ratio < THRUST_TO_WEIGHT_WARN else "pass"
    hint = outweighing_slip(rocket, lambda shed: lighter(shed)[1] >= THRUST_TO_WEIGHT_WARN) \
        if status != "pass" and rail is not None else None
    out.append(Check.said("thrust_to_weight", status, ratio, THRUST_TO_WEIGHT_WARN, "",
                          lambda: _thrust_to_weight_words(ratio, status, motor, hint)))
    return out


def _thrust_to_weight_words(ratio: float, status: str, motor, hint: str | None) -> tuple[str, str, str]:
    """(value, limit, message) of the thrust_to_weight check of ``motor``'s ``ratio`` (``hint``: ``_unit_first``'s)."""
    words = {"fail": "it cannot climb off the rail", "warn": f"below {THRUST_TO_WEIGHT_WARN:g}: a slow, "
             "wind-prone departure", "pass": f"at least {THRUST_TO_WEIGHT_WARN:g}"}
    # (beside the nearer of its two limits: 1.0004 is no "1.0", which "cannot climb"; 4.9987 no "5.0")
    shown = nearest(ratio, ((1.0, "at_most"), (THRUST_TO_WEIGHT_WARN, "at_least")), 1)
    return shown, f"≥ {THRUST_TO_WEIGHT_WARN:g}", _unit_first(
        f"Thrust-to-weight {shown} (the {motor.designation}'s average thrust until rail exit over the lift-off "
        f"weight): {words[status]}.", hint)


def _unguided(rocket, rail_length: float) -> str:
    """" (no launch lug or rail button in the design: …)" where the rail-exit speed assumes the whole rail guides
    it (``rail_unguided``), else ""."""
    said = rail_unguided(rocket, rail_length)
    return f" ({said})" if said else ""


def _unit_first(message: str, hint: str | None) -> str:
    """``message`` after the mass unit's ``hint`` (``mass_unit_slip``'s; None: ``message`` as it is): where bare masses
    read in kg make it so, the unit is the likelier slip than its remedy's."""
    if hint is None:
        return message
    return f"{capitalised(hint.read)}; {hint} As read, {message[:1].lower()}{message[1:]}"


def _lighter(a, motor, rail_length: float):
    """shed kg → (rail-exit speed m/s, thrust-to-weight to there) of ``a``'s rocket that much lighter (its bare
    masses read in another unit, ``mass_unit_slip``'s), each shed flown once, from the rail in the site's air."""
    found = {}
    def of(shed: float) -> tuple[float, float]:   # (made only when asked: a sweep's every variant has its motor checks)
        if shed not in found:
            from .flight.rail import Launch, lighter_rail_exit
            exit_ = lighter_rail_exit(a.rocket, Launch(rail_length, atmosphere=air_of(a.extras.get("site"))), shed)
            weight = (a.launch.mass - shed) * G0
            found[shed] = (0.0, 0.0) if exit_ is None or not weight > 0 else \
                (exit_[1], _average_thrust(motor, exit_[0]) / weight)
        return found[shed]
    return of


def _average_thrust(motor, t_end: float) -> float:
    """The mean thrust over [0, t_end] (trapezoids through every curve point)."""
    if t_end <= 0:
        return float(motor.thrust_at(0.0))
    if not math.isfinite(t_end):
        t = sorted({0.0, t_end, *(k for k in motor.time if k < t_end)})   # np.unique of them, without its cost
        f = motor.thrust_at(t).tolist()
        # a few trapezoids: summed on plain floats (numpy's sum of them agrees to rounding), without its overhead
        return sum(0.5 * (f[i + 1] + f[i]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)) / t_end
    # the trapezoids through the curve's points before t_end, summed in order as above (kept with the motor: each
    # variant of a sweep asks it to its own rail exit), and the last one to t_end
    t, f, sums = _curve_sums(motor)
    j = bisect_left(t, t_end)   # (0.0 among them: one at least)
    return (sums[j - 1] + 0.5 * (float(motor.thrust_at(t_end)) + f[j - 1]) * (t_end - t[j - 1])) / t_end


@kept.by_value(16)
def _curve_sums(motor) -> tuple[list, list, list]:
    """(the thrust curve's times and 0.0, in order, each once; the thrust at each; the sums of the trapezoids
    between them from the first, as ``sum`` adds them from 0: the k-th, of the first k) of ``_average_thrust``."""
    t = sorted({0.0, *motor.time})
    f = motor.thrust_at(t).tolist()
    return t, f, list(accumulate((0.5 * (f[i + 1] + f[i]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)),
                                 initial=0))


def _stage_words(name: str, number: int) -> str:
    """A stage's name, and its number from the top when the name is another stage's number (an .ork's booster
    named "Stage 1" is stage 3 of the check "Stage 3 spent": the officer read two stages)."""
    named = re.fullmatch(r"stage\s*(\d+)", name.strip(), re.IGNORECASE)
    return f"stage {number} (named '{name}' in the design)" if named and int(named[1]) != number else name


STAGING_TILT = 20.0   # deg from the vertical: beyond it an upper stage lit flies off low (NFPA 1127's limit for a
                      # launcher's tilt; high-power staging electronics lock out the ignition there)


def upper_ignitions(staged, wind=None) -> list[Check]:
    """Each upper stage's motor lighting (``staging_2``, … by the number from the top of the stage it leaves): its
    airspeed as it lights, below which its fins steer nothing (the rail-exit guideline: it lights wherever it has
    tipped to), and its axis's tilt from the vertical (along its airspeed: it flies at a small angle of attack),
    in the day's ``wind``. A lower motor with a delay lights it that much later, slowing towards the stack's apogee:
    a booster's motor has a 0 s delay (the makers' -0 motors). A stage lit by a timer after the separation coasts
    to its ignition first: its state there, not at the separation (86 m/s there passed a sustainer lit at 13.5).
    One lit coming down past the peak of its coast, or on the ground after it has landed unlit, fails whatever its
    speed (a sustainer falling tail first at 24 m/s, its path "180° from the vertical", was a warning; one lit
    5.9 s after it had landed, "at 47.1 m/s" of its landing, "flies off low")."""
    out, n = [], len(staged.phases) + 1
    for k, p in enumerate(staged.phases):
        upper = staged.phases[k + 1].stage if k + 1 < len(staged.phases) else staged.flight_stage
        lit = lighting(staged, k, wind)   # (flight/lighting.py)
        speed, altitude, tilt = lit.speed, lit.altitude, lit.tilt
        fast = sided(speed, RAIL_SPEED_GUIDELINE, 1, "at_least")
        where = (f"The {upper or 'upper stage'} lights at {fast} m/s, {altitude:.0f} m up and "
                 f"{tilt:.0f}° from the vertical")
        delay = (f"; the {p.motor} below it has a {p.delay:g} s delay: a booster's motor has none (a -0 motor), and "
                 "lights it at burnout" if p.delay and p.lit_by_charge else "")   # (a timer's light is its own)
        early = early_charge(staged, k, lit.time, wind)   # a charge below that fires first, into its nozzle
        if early is not None:   # (lit by a timer, or by that charge with an ignition delay after it)
            before, flown, remedy = (
                ("the stage is set to light (the ignition delay after that charge)", "after that delay",
                 "to light on the charge, give it no ignition delay; to light later, a timer (ignition = "
                 "\"burnout\") over a plugged motor") if p.lit_by_charge else
                ("the timer", "by the timer", "a timer-lit stage needs a plugged motor below it, or "
                 "ignition = \"ejection\""))
            delay += (f"; the {p.motor} below it has a {p.delay:g} s delay, and its charge fires at "
                      f"{early.time:.2f} s ({early.speed:.1f} m/s, {early.altitude:.0f} m up), "
                      f"{lit.time - early.time:.2f} s before {before}, straight into the "
                      f"{upper or 'upper stage'}'s nozzle with the stages still joined: that lights it there, as "
                      f"direct staging does, and may blow the stages apart (flown here lit {flown}); {remedy}")
        name, limit = f"staging_{n - k}", f"≥ {RAIL_SPEED_GUIDELINE:g} m/s"
        above = [q.stage for q in staged.phases[k + 2:]] + [staged.flight_stage] if k + 1 < len(staged.phases) \
            else []   # the stages it carries up: its mass at ignition is theirs too
        ratio, weak, lifting = _lit_thrust_to_weight(p.upper, upper, above)
        found = len(out)
        if lit.landed is not None:
            out.append(Check(name, "fail", "on the ground", "in flight", None, None, "",
                             f"The {upper or 'upper stage'} lights at {lit.time:.2f} s, on the ground: it came back "
                             f"down unlit at {lit.landed:.2f} s, {lit.time - lit.landed:.1f} s before, and its "
                             f"motor fires where people walk to recover it{delay}."))
        elif lit.peak is not None:   # (its axis: wherever it has turned over to, down or sideways)
            out.append(Check(name, "fail", "after apogee", "before apogee", None, None, "",
                             f"The {upper or 'upper stage'} lights at {lit.time:.2f} s coming down, "
                             f"{lit.time - lit.peak[0]:.2f} s past the peak of its coast ({lit.peak[1]:.0f} m at "
                             f"{lit.peak[0]:.2f} s), {altitude:.0f} m up at {speed:.1f} m/s through the air: past "
                             f"its apogee a rocket turns over, and its motor drives it wherever it then points, "
                             f"down or sideways{delay}."))
        elif speed < RAIL_SPEED_GUIDELINE:
            out.append(Check(name, "fail", f"{fast} m/s", limit, speed, RAIL_SPEED_GUIDELINE, "m/s",
                             f"{where}: too slow for its fins to steer it, it fires wherever it has tipped{delay}."))
        elif tilt > PATH_FAIL:   # (lit so, its motor drives it more sideways than up: 59° passed as a warning)
            out.append(Check(name, "fail", f"{turn_text(tilt)} tilt", f"≤ {PATH_FAIL:g}° tilt", tilt, PATH_FAIL,
                             "deg", f"{where}: {tilt_said()}{delay}."))
        elif weak == "fail" or (weak == "warn" and not (tilt > STAGING_TILT or delay)):   # its thrust the reason
            out.append(Check(name, weak, f"T/W {ratio[1]}", f"≥ {THRUST_TO_WEIGHT_WARN:g}", ratio[0],
                             THRUST_TO_WEIGHT_WARN, "", f"{where}{delay}."))
        elif tilt > STAGING_TILT or delay:
            out.append(Check(name, "warn", f"{fast} m/s", limit, speed, RAIL_SPEED_GUIDELINE, "m/s",
                             f"{where}" + (f": more than {STAGING_TILT:g}°, it flies off low" if tilt > STAGING_TILT
                                           else "") + f"{delay}."))
        else:
            out.append(Check(name, "pass", f"{fast} m/s", limit, speed, RAIL_SPEED_GUIDELINE, "m/s",
                             f"{where}."))
        if lifting and lit.landed is None and lit.peak is None:   # (stated beside its speed, whatever decides)
            out[found] = replace(out[found], message=f"{out[found].message} {lifting}")
    return out


def _lit_thrust_to_weight(rocket, upper: str, above=()) -> tuple[tuple | None, str, str]:
    """((ratio, as shown) or None, status, a sentence saying it) of an upper stage's thrust-to-weight as it
    lights: its motor's average thrust over its burn (the departure check's "over the burn") over its weight at
    ignition, against the single-stage thrust_to_weight's limits (NAR / Tripoli practice, THRUST_TO_WEIGHT_WARN):
    at 1 or less its motor cannot hold it up, below 5 it climbs slowly and the wind turns it (a sustainer of 2.0
    lit at 44 m/s read pass, and lit 23° off the vertical in 4 m/s of wind). None: not known (no motor, no mass).
    ``above``: the names of the stages it carries (a three-stage's middle carries the sustainer), their mass
    named as theirs too (it read "the middle's 74.1 g", the middle's and the sustainer's together)."""
    from .mass import at_time
    if rocket is None or rocket.motor is None:
        return None, "pass", ""
    mass = at_time(rocket).mass
    if not mass > 0:
        return None, "pass", ""
    motor = rocket.motor.motor
    ratio = motor.average_thrust / (mass * G0)
    status = "fail" if ratio <= 1 else "warn" if ratio < THRUST_TO_WEIGHT_WARN else "pass"
    shown = nearest(ratio, ((1.0, "at_most"), (THRUST_TO_WEIGHT_WARN, "at_least")), 1)
    judged = {"fail": "its motor cannot hold it up: it slows from ignition on, and any tilt grows",
              "warn": f"below the {THRUST_TO_WEIGHT_WARN:g}:1 of NAR / Tripoli practice (the single-stage "
                      "thrust_to_weight check's): a weak motor for its weight, and the slower it climbs the more the "
                      "wind turns it", "pass": f"at least {THRUST_TO_WEIGHT_WARN:g}"}[status]
    carried = " and the ".join(name or "upper stage" for name in above)
    whose = f"{units.mass_words(mass)} at ignition, the {upper or 'upper stage'} with the {carried} on it" if above \
        else f"the {upper or 'upper stage'}'s {units.mass_words(mass)} at ignition"
    return (ratio, shown), status, (f"Its thrust-to-weight as it lights is {shown} (the {motor.designation}'s average "
                                    f"thrust over its burn, {motor.average_thrust:.1f} N, over {whose}): {judged}.")


def _spent_stages(a, staged) -> list[Check]:
    """How each spent stage comes down (``spent_stage_2``, … by its number from the top), as ``flight/spent.py``
    classifies it. No stability verdict: a spent booster tumbles, or falls under its own recovery; what is
    checked is that it lands safely."""
    from .flight import spent
    from .present.spent_stage import unopened_why
    out, n = [], len(staged.phases) + 1
    parts = staged.spent_parts or (None,) * len(staged.phases)
    for k, (p, (_, f, _), how, part) in enumerate(zip(staged.phases, staged.dropped, staged.descents, parts)):
        name, who, land = f"spent_stage_{n - k}", f"The spent {_stage_words(p.stage, n - k)}", how.landing_speed
        if how.kind == spent.NOSE_FIRST:   # it comes in nose first: as a rocket with no recovery
            out.append(Check(name, "fail", f"{land:.1f} m/s", "recovery or tumbling", land, None, "m/s",
                             f"{who} is stable on its own with no recovery device: it can come down nose first "
                             f"at {land:.0f} m/s (NAR safety code: a streamer or a parachute, or let it tumble)."))
        elif how.kind == spent.TUMBLES:   # the landing check's limit: it lands as hard as one under a canopy
            status = spent_landing(how)
            out.append(Check(name, status, f"{landing_text(land)} m/s", f"≤ {DESCENT_WARN:g} m/s", land,
                             DESCENT_WARN, "m/s",
                             f"{who} has no recovery device and tumbles down (unstable on its own) from its "
                             f"apogee, {f.apogee.altitude:.0f} m at most (flown nose first), landing at "
                             f"{landing_text(land)} m/s ({spent.TUMBLE_BASIS})"
                             f"{SPENT_LANDING_WORDS[how.kind][status]}."))
        elif how.kind == spent.UNOPENED:
            why = unopened_why(part)   # a plugged motor: nothing fires it
            out.append(Check(name, "fail", "none", "before landing", None, None, "",
                             f"{who}'s recovery never deploys: it hits the ground at {land:.0f} m/s"
                             + (f". {why[0].upper()}{why[1:]}." if why else ".")))
        else:
            # (through the air: the canopy's load)
            fast = max([f.deployment_speed or 0.0] + ([f.main_deployment.airspeed] if f.main_deployment else []))
            low = opening_height(part, f, f"{who.lower()}'s") if part is not None else None
            if low is not None and low.status != "pass":   # deployed too low to open and slow it (opening_height)
                out.append(replace(low, name=name))
            else:
                out.append(_spent_recovery(a, name, who, how, fast, through_air(f.wind), part))
    return out


# the words after a spent stage's landing speed, by flight.spent's kind and spent_landing's status
SPENT_LANDING_WORDS = {"tumbles": {"info": "", "warn": ": fast enough to damage it on landing; a streamer slows it"},
                       "recovery": {"pass": "", "warn": ": fast enough to damage it on landing",
                                    "fail": f", more than twice the {DESCENT_WARN:g} m/s that damages a model"}}


def spent_landing(how) -> str:
    """The status of a spent stage's landing at ``how.landing_speed`` (``flight.spent``'s classification), by the
    landing check's limits: tumbling, information up to DESCENT_WARN and a warning above; under its own recovery,
    as descent_rate: a warning above DESCENT_WARN, no-go above DESCENT_FAIL. analyze's spent_stage_K and fly's
    notes judge by it."""
    from .flight import spent
    land = how.landing_speed
    if how.kind == spent.TUMBLES:
        return "warn" if land > DESCENT_WARN else "info"
    return "fail" if land > DESCENT_FAIL else "warn" if land > DESCENT_WARN else "pass"


_WORSE = {"pass": 0, "warn": 1, "fail": 2}   # a status's rank: the worse of two judgements stands


def _spent_recovery(a, name: str, who: str, how, fast: float, air: str, part=None) -> Check:
    """A spent stage under its own recovery, judged as the rocket's own two checks: its opening at ``fast`` m/s
    (deployment_speed's limits; ``air``: " through the air", in a wind) and its landing (``how``, as
    ``spent_landing`` judges it, and on a cd above any device's of its kind as the rocket's is, ``cd_above_any``:
    a booster's streamer at a canopy's 0.8 landed "slow"). The worse stands (the opening, first, on a tie) with both
    facts said: a fast opening must not hide a hard landing. ``part``: the stage's Rocket (None: not known)."""
    land, status = how.landing_speed, spent_landing(how)
    landing = Check(name, status, f"{landing_text(land)} m/s", f"≤ {DESCENT_WARN:g} m/s", land, DESCENT_WARN, "m/s",
                    f"{who} lands at {landing_text(land)} m/s under its own "
                    f"recovery{SPENT_LANDING_WORDS[how.kind][status]}.")
    if part is not None and (high := cd_above_any(part.recovery, land)) is not None:
        landing = replace(landing, status=max(status, high[0], key=_WORSE.get),
                          message=high[1].replace("It lands", f"{who} lands under its own recovery", 1))
    device = part.recovery if part is not None else None
    opening = _opening(a, name, fast, f"{who}'s recovery opens at {_opens(fast)} m/s{air}", None, device)
    if _WORSE[opening.status] >= _WORSE[landing.status] and opening.status != "pass":
        return replace(opening, message=f"{opening.message} {landing.message.replace(who, 'It', 1)}")
    also = _opening(a, name, fast, f"Its recovery opens at {_opens(fast)} m/s{air}", None, device).message
    return replace(landing, message=f"{landing.message} {also}")


def _recovery(a, flight, rocket) -> list[Check]:
    """Descent rate, deployment speed and ejection delay, from the flight to landing of ``rocket``: ``a``'s own, or
    a staged design's last upper stage (its motor's charge and delays, not the stack's booster's: a sustainer on a
    C6-0 deploys at its burnout, and nothing above it lights)."""
    if rocket.motor is None or flight is None:
        return []
    meant, rocket = rocket, as_flown(rocket, flight)   # (a main alone pushed out by the charge: judged as flown)
    out = []
    if flight.ejection is None:
        return [Check("deployment", "fail", "none", "before landing", None, None, "", _undeployed(rocket, flight))]
    v = flight.deployment_speed   # through the air (the canopy's load), in a wind not the speed over the ground
    air = through_air(flight.wind)
    main = flight.main_deployment
    high = main_set_above(rocket, flight.ejection)   # it opens at once, beside the drogue: the long drift
    never = main_never_opens(rocket, flight.ejection, main)   # its deployment delay outlasts the fall
    rate = flight.descent_rate
    low = opening_height(rocket, flight)
    if never is not None:   # it lands under the drogue, or falling free: that is the descent to judge
        out.append(_descent_without_main(rocket, rate))
    elif rocket.recovery is None and rocket.unopened:   # fitted, but set never to open (an .ork's deployevent)
        names = " and ".join(f"'{n}'" for n in rocket.unopened)
        out.append(_descent("fail", rate, f"Its {names} never open{'s' if len(rocket.unopened) == 1 else ''} (its "
                                          f"deployment event): it falls at {rate:.0f} m/s (NAR safety code: a "
                                          "parachute or streamer must open)."))
    elif rocket.recovery is None:
        out.append(_descent("fail", rate, f"No recovery device: it falls at {rate:.0f} m/s (NAR safety code: use a "
                                          "parachute or streamer)."))
    elif (sized := size_check(rocket, flight, low, a.extras.get("site"), a.burnout.mass)) is not None:
        out.append(sized)
    elif low is not None and low.status != "pass" and flight.terminal_speed:
        # it lands before its device has slowed it (opening_height): the descent judged is the one under it (eq. 26)
        sink = flight.terminal_speed
        out.append(_descent("fail" if sink > DESCENT_FAIL else "warn" if sink > DESCENT_WARN else "pass", sink,
                            f"Once open it sinks at {landing_text(sink)} m/s, but it deploys too low to open and slow "
                            "before the ground (opening_height)."))
    elif rate > DESCENT_FAIL:
        out.append(_descent("fail", rate, f"It lands at {landing_text(rate)} m/s, more than twice the "
                                          f"{DESCENT_WARN:g} m/s that damages a model: its "
                                          f"{rocket.recovery.kind} hardly slows it ({_goal_parachute(a, rate)} "
                                          f"gives {DESCENT_GOAL:g} m/s)."))
    elif (high_cd := cd_above_any(rocket.recovery, rate)) is not None:
        # judged at the highest cd a device of its kind has: a cd none has must not pass a landing none would
        out.append(_descent(high_cd[0], rate, high_cd[1]))
    elif rate > DESCENT_WARN:
        out.append(_descent("warn", rate, lambda: f"It lands at {landing_text(rate)} m/s: {_goal_parachute(a, rate)} "
                                                  f"gives {DESCENT_GOAL:g} m/s."))
    else:
        out.append(_descent("pass", rate,
                            lambda: f"It lands at {landing_text(rate)} m/s under {_devices(rocket.recovery)}."))
    if (said := cd_said(rocket.recovery)) and out[-1].name == "descent_rate":
        out[-1] = replace(out[-1], message=f"{out[-1].message} {said}")
    if rocket.recovery is None and rocket.drogue is None:   # its charge opens nothing: no opening, no delay to judge
        return out
    # A drogue-less dual deploy falls free to its main; one set above the first event opens there at once
    free_fall = (main is not None or never is not None) and rocket.drogue is None and not high
    if free_fall:   # nothing opens at the first event
        out.append(Check("deployment_speed", "info", f"{v:.1f} m/s", "", v, None, "m/s",
                         f"No drogue: nothing opens at the first event ({v:.1f} m/s{air}); it falls free to the main's "
                         f"{(main.altitude if main else rocket.recovery.deploy_altitude):.0f} m."))
    else:   # the first opening: a rocket with a drogue has one, so only an ejection nearer apogee slows it
        at_apogee = flight.ejection_error is not None and abs(flight.ejection_error) <= 0.5   # (its speed: the top's)
        advice = ("a larger drogue" if at_apogee else "a deployment nearer apogee") if rocket.drogue else \
            "a drogue" if at_apogee else "a drogue, a deployment nearer apogee"
        by = f" at the {_charged(rocket)[1]}'s own charge" if flight.charge_first else ""
        out.append(_opening(a, "deployment_speed", v,
                            lambda: f"{_first_opening(rocket, high)}{by} at {_opens(v)} m/s{air}", advice,
                            rocket.drogue or rocket.recovery))
    if main is not None:   # dual deploy: the main opens on the way down, at its altitude
        # Set above the first event it opens there, at that speed: the sentence after says to set it lower (with
        # a drogue, which then slows it); else a free fall, slowed by a drogue, or a fall under a drogue too small.
        if high:
            advice = "a deployment nearer apogee" if rocket.drogue is None else None
        else:
            advice = "a drogue" if free_fall else "a larger drogue"
        check = _opening(a, "main_opening", main.airspeed, f"The main opens at {main.altitude:.0f} m, falling at "
                         f"{_opens(main.airspeed)} m/s{air}" + (" after a free fall" if free_fall else ""), advice,
                         rocket.recovery)
        if not free_fall and (drogue_high := drogue_cd_above_any(rocket.drogue, main.airspeed)) is not None:
            # judged at the highest cd a drogue of its kind has: one none has must not pass an opening none would
            judged = _opening(a, "main_opening", drogue_high[1], "", advice, rocket.recovery).status
            check = replace(check, status=judged if judged == "fail" else "warn",
                            message=f"{check.message} {drogue_high[0]}")
        if check.status != "pass" and not free_fall and not high and \
                (slip := _drogue_slip(rocket, _sinking_speed(a), _thin_air(a))) is not None:
            # a drogue written in another unit than the file's: no-go, as a main's; units near (2.54×): warned
            check = replace(check, status="warn" if slip[1] < 5.0 and check.status == "warn" else "fail",
                            message=f"{check.message} {slip[0]}")
        if high:   # its own advice stands beside any other: set the altitude below the apogee
            check = replace(check, status="warn", message=_sentence(high)) if check.status == "pass" else \
                replace(check, message=f"{check.message} {_sentence(high)}")
        out.append(check)
    elif never is not None:   # a no-go: it lands under the drogue, or falling free, not under its main
        out.append(Check("main_opening", "fail", "none", "before landing", None, None, "",
                         _sentence(f"{never}, at {flight.descent_rate:.1f} m/s")))
    if low is not None:
        out.append(low)
    if untimed_charge(rocket):   # AeroTech's S-M-L, no seconds given: the deployment it times is not judged
        said = _sentence(untimed_sentence(rocket.motor.motor))
        return [c for c in out if c.name not in ("deployment_speed", "opening_height")] + \
            [Check(name, "warn", "not assessed", "", None, None, "", said)
             for name in ("deployment_speed", "ejection_delay")]
    err = flight.ejection_error
    live = live_charge(meant, flight, high_power(rocket, _lift_off_mass(a)))
    if flight.charge_first and live is not None:   # the motor's own charge deployed it: motor_charge judges it
        event = f"main's {meant.recovery.deploy_altitude:.0f} m" if main_alone(meant) else "apogee event"
        return out + [Check("ejection_delay", "info", live.value, "", live.number, None, "s",
                            f"The {event} (electronics) comes after the {_charged(rocket)[1]}'s own "
                            "charge has deployed the recovery (motor_charge)."), live]
    if flight.delay == 0 and not rocket.upper_motors:   # a stack's booster lights the stage above instead
        out.append(_booster(rocket, flight))
        return out
    made = delay_not_made(rocket.motor.motor, flight.delay)
    status = "fail" if made and made[0] else "warn" if made or abs(err) > EJECTION_SLACK else "pass"
    if free_fall and flight.delay is None:   # the altimeter's apogee opens nothing: no ejection to time
        out.append(Check.said("ejection_delay", "info", err, None, "s", lambda: (
            f"{_off(err)} s", "", f"Nothing deploys at apogee: the main waits for its "
            f"{rocket.recovery.deploy_altitude:.0f} m on the way down (electronics), so no ejection is timed "
            f"({_ideal(rocket, flight)}).")))
    else:
        out.append(Check.said("ejection_delay", status, err, EJECTION_SLACK, "s",
                              lambda: _ejection_words(rocket, flight, made)))
    if live is not None:   # electronics at apogee, and the motor's own charge before it
        out.append(live)
    return out


def _undeployed(rocket, flight) -> str:
    """The deployment check's words for a flight on which nothing opened: what still happens (a dual deploy's
    altimeter fires the main at its altitude, at the speed it has fallen to) and why (a plugged motor fires no
    charge: the field that gives the device electronics)."""
    plugged = plugged_charge(rocket) and rocket.recovery is not None
    why = f" {_sentence(plugged_fix(rocket))}" if plugged else ""
    main = unfired_main(rocket, flight.ejection, flight.z, flight.speed) if plugged else None
    if main is None:
        return f"Nothing deploys before landing: it hits the ground at {flight.landing.speed:.0f} m/s.{why}"
    return (f"The drogue never deploys: the rocket falls unslowed and the altimeter fires the main at {main[0]:.0f} m "
            f"at about {main[1]:.0f} m/s: risk of a torn canopy or zippered tube (a canopy opening above "
            f"{DEPLOYMENT_SPEED_WARNING:g} m/s).{why}")


def _ideal(rocket, flight) -> str:
    """The delay that ejects at apogee, and the nearest the motor is offered with, as the ejection_delay check says."""
    if flight.burnout is None:   # its apogee before its burnout: no delay after it is ideal (the burnout check)
        return "no delay is ideal: its motor still burns at apogee"
    return f"ideal delay {flight.ideal_delay:.1f} s" + (
        f", best offered {best_said(rocket.motor.motor, flight.best_delay)}" if flight.best_delay is not None else "")


def _ejection_words(rocket, flight, made) -> tuple[str, str, str]:
    """(value, limit, message) of the ejection_delay check of a timed ejection (``made``: ``delay_not_made``'s)."""
    err = flight.ejection_error
    when = "before" if err < 0 else "after"
    after = first_delay(rocket)   # an .ork's deploydelay: the device opens that long after the charge
    flown = f"The {flight.delay:g} s delay" if flight.delay is not None else "The ejection at apogee"
    if flight.delay is not None and rocket.motor.delay is None:   # none given: flown as fly flies it
        flown += (f" (none given: the {rocket.motor.motor.designation}'s closest to apogee"
                  f"{booster_passed_over(rocket, flight.delay, flight.ideal_delay)}, flown)")
    if after > 0:   # the charge fires `after` earlier than the opening judged: say what is timed
        flown += f" plus the device's {after:g} s deployment delay opens it"
    else:
        flown += " fires"
    shown, ideal = round(err, 1) + 0.0, _ideal(rocket, flight)   # "+0.0 s", never "-0.0 s" a few hundredths early
    return f"{_off(err)} s", f"±{EJECTION_SLACK:g} s", (
        (f"{flown} within 0.05 s of apogee ({ideal})." if shown == 0.0 else   # "+0.0 s"
         f"{flown} {_off(err)[1:]} s {when} apogee ({ideal}).")            # "0.0 s before"
        + (f" {made[1]}" if made else "") + delays_origin(rocket.motor.motor))


def opening_height(rocket, flight, owner: str = "") -> Check | None:
    """Whether the device that opens lowest (the one the charge deploys, or a dual deploy's main at its altitude)
    is open and has slowed the rocket before the ground (flight/opening.py): the flight sinks at the terminal
    speed from the deployment on, which an ejection a few metres up never gives. None: nothing opens. ``owner``:
    whose recovery, as the message names it ("the spent booster's")."""
    lowest = lowest_opening(rocket, flight)
    if lowest is None:
        return None
    o, device, event = lowest
    dual = rocket.recovery.deploy == "altitude"

    def what() -> str:   # the device, as the sentence names it
        return capitalised(f"{owner} " if owner else "the ") + \
            (("main" if device is rocket.recovery else "drogue") if dual else device.kind)
    if o.height >= o.needed:   # (said briefly: the figures behind it are the warning's)
        def texts() -> tuple[str, str, str]:
            height, needed = _heights(o.height, o.needed)
            return height, f"≥ {needed}", f"{what()} deploys {height} up; it opens and slows in {needed}."
        return Check.said("opening_height", "pass", o.height, o.needed, "m", texts, "at_least")
    height, needed = _heights(o.height, o.needed)
    sink = -event.climb
    how = f"falling at {sink:.1f} m/s" if sink >= 0.5 else f"still climbing at {-sink:.1f} m/s" if sink <= -0.5 \
        else "at the top of its flight"
    fill = f"Knacke's {FILL_DIAMETERS:g} canopy diameters" if device.kind == "parachute" else "its length, unrolling"
    late = event is flight.ejection and (flight.ejection_error or 0.0) > 0
    remedy = "the main set higher" if event is not flight.ejection else \
        "a shorter deploy_delay" if late and device.deploy_delay > 0 else \
        "a shorter delay" if late and flight.delay else "a deployment nearer apogee"
    message = (f"{what()} deploys {height} up, {how}: it needs about {needed} to open "
               f"({o.fill:.1f} m: {fill}) and slow to {o.target:.1f} m/s, so it lands at about {o.landing:.1f} m/s, "
               f"{'before it is open' if not o.opened else 'before it has slowed'} ({remedy}).")
    status = "fail" if o.landing > DESCENT_FAIL else "warn"   # (unopened under an open drogue: its speed)
    return Check("opening_height", status, height, f"≥ {needed}", o.height, o.needed, "m",
                 message, "at_least")


def lowest_opening(rocket, flight) -> tuple | None:
    """(its ``Opening``, the device, the Event where it deploys) of the device whose opening comes nearest the
    ground against the height it needs: the one the first event deploys, and a dual deploy's main at its altitude
    (a drogue already open holding its fall while it fills); None: nothing opens."""
    if rocket.recovery is None or flight.ejection is None or flight.terminal_speed is None:
        return None
    high = main_set_above(rocket, flight.ejection)
    dual = rocket.recovery.deploy == "altitude"
    both = recovery_cds(rocket)   # the main beside the drogue (or the one device)
    lands_under = device_cds(rocket.drogue) if dual and flight.main_deployment is None else both
    if not lands_under > 0:
        return None

    def terminal(cds):   # memo eq. 26 under ``cds``, from the flight's own under what it lands under
        return flight.terminal_speed * math.sqrt(lands_under / cds)
    first = rocket.drogue if dual and not high else rocket.recovery
    cases = []   # (the device, where it deploys, its terminal speed, that of what is open while it fills)
    if first is not None:
        cases.append((first, flight.ejection, terminal(device_cds(first) if first is rocket.drogue else both),
                      math.inf))
    if dual and not high and flight.main_deployment is not None:
        drogue = terminal(device_cds(rocket.drogue)) if rocket.drogue is not None else math.inf
        cases.append((rocket.recovery, flight.main_deployment, terminal(both), drogue))
    judged = [(opening(device, event.altitude, -event.climb, speed, DESCENT_WARN, before), device, event)
              for device, event, speed, before in cases]
    return min(judged, key=lambda j: j[0].height - j[0].needed, default=None)


def _heights(height: float, needed: float) -> tuple[str, str]:
    """A height and the height needed: a tenth of a metre below 10 m (5.6 against 5.8 must not read "6 m ≥ 6 m"),
    with more digits where those do not keep them apart (5.91 m against 5.93 m is no "5.9 m ≥ 5.9 m")."""
    alone = [f"{x:.1f}" if x < 10 else f"{x:.0f}" for x in (height, needed)]
    a, b = float(alone[0]), float(alone[1])
    if (a < b) if height < needed else (a >= b):   # each on its side as it is
        return f"{alone[0]} m", f"{alone[1]} m"
    shown = pair(height, needed, 1 if min(height, needed) < 10 else 0, "at_least")
    return f"{shown[0]} m", f"{shown[1]} m"


def delay_not_made(motor, delay: float | None) -> tuple[bool, str] | None:
    """(whether it cannot be made at all, the sentence) for a delay flown that the motor is not offered with (a
    design's `delay = 5.4` on a C6, offered with 0, 3, 5 and 7 s, was flown and passed); None for an offered one.
    A reload's delay grain can be drilled shorter (AeroTech's delay drilling tool), never longer: an adjustable one
    ("H128W-14A", ``Motor.adjustable``) is made with every delay up to its longest."""
    if delay is None or delay_offered(motor, delay):
        return None
    offered = numeric_delays(motor)
    made = f"The {motor.designation} is made with {delays_text(motor.delays)} delays, not {delay:g} s"
    if delay > max(offered):
        return True, (f"{made}: no motor of it has so long a delay (for a timer or an altimeter, fly it plugged "
                      "with the recovery's deploy = \"apogee\").")
    from .inputs.motors import catalogued_case
    longer, case = min(d for d in offered if d > delay), catalogued_case(motor)   # (an .rse's Type, or its namesake's)
    if case == "reloadable":
        return False, (f"{made}: a reload, its {longer:g} s delay can be drilled shorter to it (the maker's delay "
                       "drilling tool).")
    if case == "single-use":
        return False, f"{made}: a single-use motor's delay cannot be drilled shorter to it."
    return False, f"{made}: only a reload's delay can be drilled shorter to it; a single-use motor's cannot."


def _descent_without_main(rocket, rate: float) -> Check:
    """The landing of a dual deploy whose main never opens (main_opening says why, a no-go): under the drogue,
    judged as any descent, or with no drogue a free fall, as with no recovery device. No larger parachute
    is advised: the main it carries would do, opening in time."""
    if rocket.drogue is None:
        return _descent("fail", rate, f"It lands falling free at {rate:.0f} m/s: it has no drogue, and its main "
                                      "never opens.")
    return _descent("warn" if rate > DESCENT_WARN else "pass", rate,
                    f"It lands at {landing_text(rate)} m/s under the drogue alone, as its main never opens.")


NOMINAL_CD_MAX = 0.95   # no canopy exceeds it on its nominal area: 0.56–0.95 (Knacke 1992, table 5-1)


_CD_CEILING_OF = {"parachute": "canopy", "streamer": "streamer"}


def cd_ceiling(recovery) -> float:
    """The highest cd a device of ``recovery``'s kind has on the area it is referenced to: a canopy's on its nominal
    diameter (NOMINAL_CD_MAX), a streamer's on its L·W (OpenRocket computes none above STREAMER_CD_MAX)."""
    return NOMINAL_CD_MAX if recovery.kind == "parachute" else STREAMER_CD_MAX


def _high_cds(rec) -> tuple:
    """The devices ``rec`` comes down under (its own and those opening beside it, ``Recovery.together``) whose cd is
    above any of their kind's (``cd_ceiling``)."""
    return tuple(d for d in (rec, *rec.together) if d.cd > cd_ceiling(d))


def _usual_cd(d) -> float:
    """A device's cd where none is known: a parachute's usual (OpenRocket's 0.8), a streamer's OpenRocket estimate
    for its strip in ripstop nylon."""
    return PARACHUTE_CD if d.kind == "parachute" else streamer_cd(d.length, RIPSTOP)


def at_cds(rec, v: float, cd_of) -> float:
    """``v`` (m/s, a sink under ``rec`` and those opening beside it) with each device above its kind's ceiling at
    ``cd_of(device)`` instead: v ∝ 1/√(ΣC_D·S) at the same weight (memo eq. 26; the drag areas add, device_cds)."""
    def capped(d):
        return replace(d, cd=cd_of(d) if d.cd > cd_ceiling(d) else d.cd, together=tuple(map(capped, d.together)))
    return v * math.sqrt(device_cds(rec) / device_cds(capped(rec)))


def _high_cd_words(rec, highs) -> str:
    """"a parachute cd of 1.3 on its nominal diameter, above any canopy's there (…)", each of ``highs`` so said (one
    opening beside ``rec``'s own named so)."""
    def one(d):
        beside = "" if d is rec else f" (opening beside its {rec.kind})"
        if d.kind == "parachute":
            return (f"a parachute cd of {d.cd:g} on its nominal diameter{beside}, above any canopy's there (0.56–0.95, "
                    "Knacke 1992; the memo's 1.3 is on the inflated canopy's plan area)")
        return (f"a streamer cd of {d.cd:g} on its area L·W{beside}, above any streamer's (OpenRocket computes at most "
                f"{STREAMER_CD_MAX:g}; a parachute's {PARACHUTE_CD:g} is on a canopy's area)")
    return " and ".join(map(one, highs))


def _usual_words(highs) -> str:
    """"0.8", "OpenRocket's estimate for a 0.9 m strip of ripstop nylon, 0.0629,": the cd ``_usual_cd`` takes."""
    return " and ".join(f"{PARACHUTE_CD:g}" if d.kind == "parachute" else f"OpenRocket's estimate for a "
                        f"{d.length:g} m strip of ripstop nylon, {_usual_cd(d):.3g}," for d in highs)


def nominal_cd_above_any_canopy(recovery, rate: float) -> str | None:
    """The descent's sentence when it rests on a cd above any device's of its kind (``cd_ceiling``), its own or one
    opening beside it (``Recovery.together``): a parachute's on the nominal diameter it is referenced to (the memo's
    1.3 is on the inflated canopy's smaller plan area, model.Recovery), with OpenRocket's 0.8 it falls faster; a
    streamer's on its L·W (a canopy's 0.8 typed for a strip landed the Alpha at 3.1 m/s, at OpenRocket's estimate
    for the strip 11.1), at that estimate. v ∝ 1/√(C_D·S) at the same weight (memo eq. 25, ``at_cds``)."""
    if recovery is None or not (highs := _high_cds(recovery)):
        return None
    advice = " and ".join(dict.fromkeys("the maker's cd for this diameter" if d.kind == "parachute" else
                                        "the streamer's measured cd" for d in highs))
    return (f"It lands at {landing_text(rate)} m/s on {_high_cd_words(recovery, highs)}: at {_usual_words(highs)} it "
            f"lands at about {at_cds(recovery, rate, _usual_cd):.1f} m/s (give {advice}).")


def cd_above_any(recovery, rate: float) -> tuple[str, str, float] | None:
    """(status, sentence, the landing at the ceilings) of a descent at ``rate`` m/s resting on a cd above any
    device's of its kind (``nominal_cd_above_any_canopy``): judged at the highest cd each has (``cd_ceiling``), so
    that a cd none has passes no landing none would: warned, a no-go where even there it lands above DESCENT_FAIL.
    The rocket's descent_rate, a spent stage's landing (analyze and fly) judge by it. None: every cd is real."""
    if (said := nominal_cd_above_any_canopy(recovery, rate)) is None:
        return None
    highs = _high_cds(recovery)
    at_most = at_cds(recovery, rate, cd_ceiling)
    if at_most <= DESCENT_FAIL:
        return "warn", said, at_most
    ceilings = " and ".join(dict.fromkeys(f"{cd_ceiling(d):g}" for d in highs))
    kinds = " and ".join(dict.fromkeys(_CD_CEILING_OF[d.kind] for d in highs))
    return "fail", (f"{said} Even at {ceilings}, the highest any {kinds} has, it lands at {landing_text(at_most)} "
                    f"m/s, more than twice the {DESCENT_WARN:g} m/s that damages a model."), at_most


def drogue_cd_above_any(drogue, v_main: float) -> tuple[str, float] | None:
    """(the sentence, the main's opening speed at the ceiling) when a dual deploy's ``drogue`` (or one opening
    beside it) has a cd above any device's of its kind (``cd_ceiling``: the memo's 1.3 on a canopy's nominal
    diameter, a canopy's 0.8 on a streamer), so that it sinks too slowly to the main's altitude and the main opens
    slower (``v_main``, m/s) than it would: a 180 mm drogue at 1.3 opened a high-power main at 25.6 m/s, at
    OpenRocket's 0.8 at 32.6 m/s, a no-go. Scaled as v ∝ 1/√(C_D·S) (memo eq. 26, ``at_cds``), as if the drogue
    were all the drag: a little faster than the flight would fall, the side to err on. None: a cd a device of its
    kind has, or no drogue."""
    if drogue is None or not (highs := _high_cds(drogue)):
        return None
    ceilings = " and ".join(dict.fromkeys(f"{cd_ceiling(d):g}" for d in highs))
    at_usual, at_most = at_cds(drogue, v_main, _usual_cd), at_cds(drogue, v_main, cd_ceiling)
    words = _high_cd_words(drogue, highs)
    return (f"Its drogue rests on {words}: at {_usual_words(highs)} the main opens at about {_opens(at_usual)} m/s, "
            f"at {ceilings} at {_opens(at_most)} m/s, not {_opens(v_main)} (give the drogue's measured cd).", at_most)


def _devices(rec) -> str:
    """"the parachute", or with those opening beside it (``Recovery.together``) "its 2 parachutes", "its parachute
    and streamer"."""
    kinds = device_kinds(rec)
    if len(kinds) == 1:
        return f"the {rec.kind}"
    return f"its {len(kinds)} {rec.kind}s" if len(set(kinds)) == 1 else f"its {', '.join(kinds[:-1])} and {kinds[-1]}"


def _first_opening(rocket, high) -> str:
    """What opens at the first event, with its verb, as deployment_speed names it: a dual deploy's drogue, beside
    the main where that is set above the event (``high``: both open there); a drogue-less one's main so set; else
    the recovery's devices ("The parachute deploys", "Its parachute and streamer deploy")."""
    if rocket.drogue is not None:
        return "The drogue and the main deploy" if high else "The drogue deploys"
    if high:
        return "The main deploys"
    devices = _devices(rocket.recovery)
    return capitalised(devices) + (" deploy" if devices.startswith("its ") else " deploys")


def cd_said(rec) -> str:
    """The sentence on each C_D the file did not give of the devices ``rec`` lands under (``Recovery.cd_said``:
    an .ork streamer's OpenRocket estimate, a design file's assumed one); "" when every one was given."""
    if rec is None:
        return ""
    return " ".join(f"Its {d.kind}'s C_D {d.cd:.3g} is {d.cd_said}." for d in (rec, *rec.together) if d.cd_said)


def landing_text(rate: float) -> str:
    """A descent rate beside the nearest of the limits it is judged by (6.0008 m/s is no "6.0 m/s" beside "≤ 6"):
    the rocket's, and a spent stage's in analyze and fly."""
    return nearest(rate, ((DESCENT_FLOAT, "at_least"), (DESCENT_WARN, "at_most"), (DESCENT_FAIL, "at_most")), 1)


def _descent(status: str, rate: float, message) -> Check:
    """The descent_rate check of a landing at ``rate`` m/s against DESCENT_WARN (``message``: its sentence, or what
    makes it when read)."""
    return Check.said("descent_rate", status, rate, DESCENT_WARN, "m/s", lambda: (
        f"{landing_text(rate)} m/s", f"≤ {DESCENT_WARN:g} m/s", _read(message)))


def _opening(a, name: str, v: float, said, advice: str | None, device=None) -> Check:
    """A canopy opening at ``v`` m/s: pass up to DEPLOYMENT_SPEED_WARNING, then warn; no-go above OPENING_NO_GO
    for a high-power rocket (above), with ``advice``: how to slow it first (None: a sentence after says). Its
    limit is the rocket's, whatever the speed found (as descent_rate's): DEPLOYMENT_SPEED_WARNING, and for a
    high-power rocket the no-go beside it (it read "≤ 30 m/s" for one opening at 147 m/s, "≤ 25 m/s" for the
    same rocket at 4.5). ``said``: how it opens, the sentence's start (or what makes it when read). ``device``: the
    Recovery that opens (None: not known, judged as a canopy), for ``opening_no_go``."""
    high = high_power(a.rocket, _lift_off_mass(a))
    # (a stack's own opening, its upper motors unlit, is no flight: the staged flight's checks judge it, as before)
    bound = OPENING_NO_GO if high else None if a.rocket.upper_motors else opening_no_go(high, device)
    status = "fail" if bound is not None and v > bound else "warn" if v > DEPLOYMENT_SPEED_WARNING else "pass"

    def texts() -> tuple[str, str, str]:
        # (a lighter rocket's no-go said only past the warning: its every other row stays one line on page 1)
        said_bound = bound is not None and (high or status != "pass")
        limit = f"≤ {DEPLOYMENT_SPEED_WARNING:g} m/s" + (f" (no-go > {bound:g})" if said_bound else "")
        if status == "fail":
            why = (f"a high-power rocket's canopy opening above {OPENING_NO_GO:g} m/s (100 ft/s) tears or zippers"
                   if high else f"a canopy opening above {bound:g} m/s, four times the load of the "
                   f"{DEPLOYMENT_SPEED_WARNING:g} m/s that risks tearing it, tears or zippers")
            return f"{_opens(v)} m/s", limit, (
                f"{_read(said)}: {why} and brings it in ballistic"
                + (f"; slow it first ({advice})." if advice else "."))
        return f"{_opens(v)} m/s", limit, _read(said) + (": risk of a torn canopy or a zippered tube."
                                                         if status == "warn" else ".")
    return Check.said(name, status, v, DEPLOYMENT_SPEED_WARNING, "m/s", texts, fail_bound=bound)


def opening_no_go(high: bool, device=None) -> float | None:
    """The opening speed past which ``device`` (a Recovery, None: not known) is a no-go: OPENING_NO_GO on a
    high-power rocket, else DEPLOYMENT_SPEED_NO_GO where a parachute opens (four times the load that warns); None for
    a streamer alone on a lighter one: a strip has no canopy to burst open (Knacke's opening shock is a canopy's
    inflation), so it only warns, as before."""
    if high:
        return OPENING_NO_GO
    return DEPLOYMENT_SPEED_NO_GO if device is None or "parachute" in device_kinds(device) else None


def device_kinds(rec) -> list[str]:
    """The kinds of the devices ``rec`` opens together: its own and ``Recovery.together``'s."""
    return [rec.kind] + [d.kind for d in rec.together]


def _read(words) -> str:
    """Words as given, or made now by what was given to make them when read (``Check.said``)."""
    return words() if callable(words) else words


def _opens(v: float) -> str:
    """An opening speed beside the nearer of its limits (25.03 m/s is no "25.0 m/s" beside "≤ 25")."""
    return nearest(v, ((DEPLOYMENT_SPEED_WARNING, "at_most"), (OPENING_NO_GO, "at_most"),
                       (DEPLOYMENT_SPEED_NO_GO, "at_most")), 1)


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
    from .launch_rules import day_rules
    rules = day_rules(day.wind.speed, math.degrees(day.angle), high_power(a.rocket, _lift_off_mass(a)), wind_limit,
                      day.wind.turbulence, wind_aloft(a.rocket, day.wind, rail_length, day.angle))
    return [Check(r.name, "fail" if not r.ok else "warn" if r.warn else "pass",
                  f"{sided(r.value, r.bound, 1, 'at_most')} m/s" if r.unit == "m/s" else
                  f"{sided(r.value, r.bound, 0, 'at_most')}°",
                  f"≤ {r.bound:.1f} m/s" if r.unit == "m/s" else f"≤ {r.bound:.0f}°", r.value, r.bound, r.unit,
                  _sentence(r.sentence), "at_most") for r in rules]


def wind_aloft(rocket, wind, rail_length: float, angle: float) -> tuple:
    """launch_rules.day_rules' ``aloft`` of ``wind`` on a launcher (``rail_length`` m, ``angle`` rad)."""
    from .gust import rail_top
    return wind.reference_height, wind.mean_speed(rail_top(rocket, rail_length, angle)), wind.profile


def _class_of(rocket, launch_mass: float | None):
    """``safety_code.classify``, kept with the rocket: the class check and each canopy opening's ask it alike."""
    return kept.on(rocket, ("safety_code", launch_mass), lambda: classify(rocket, launch_mass))


def _safety_code(a) -> list[Check]:
    """The rocket's class (model rocket, NFPA 1122, or high power, NFPA 1127, with the certification level and FAA
    class): information, a warning when it cannot be told (a motor's propellant not given, a mass missing) or no
    certification level covers it; its numbers go in ``extras["safety_code"]``. No motor and within 1,500 g: none
    (the motor check says there is none to class it by)."""
    found = _class_of(a.rocket, _lift_off_mass(a))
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
    from .launch_site import launch_site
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
    from .safety_code import HIGH_POWER_THRUST_TO_WEIGHT as LEAST, pad_thrust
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


def _off(err: float) -> str:
    """A time off apogee, signed, beside ``EJECTION_SLACK`` ("+1.04", not "+1.0" for one outside "±1 s"; "+0.0",
    never "-0.0", for one a few hundredths early)."""
    off = sided(abs(err), EJECTION_SLACK, 1, "at_most")
    return f"{'-' if err < 0 and float(off) != 0 else '+'}{off}"


def _booster(rocket, flight) -> Check:
    """A booster motor (delay 0) deploying the recovery: its charge fires at burnout, still climbing fast, to
    light the stage above; as the rocket's own ejection it is no-go (NAR safety code: motors only as their
    maker intends; a -0 motor is a booster)."""
    from .inputs.motors import split_designation
    base = split_designation(rocket.motor.motor.designation)[0]
    err = flight.ejection_error
    best = flight.best_delay
    fires = (f"its charge fires at burnout, {abs(err):.1f} s before apogee, opening the recovery at "
             f"{flight.deployment_speed:.0f} m/s{through_air(flight.wind)}")
    if rocket.motor.motor.adjustable is not None:   # a reload's delay grain drilled away: no booster, a drilling
        return Check("ejection_delay", "fail", f"{err:+.1f} s", f"±{EJECTION_SLACK:g} s", err, EJECTION_SLACK, "s",
                     f"The {rocket.motor.sold_name}: {fires}; drill it to "
                     f"{f'{best:g} s' if best else 'the delay nearest apogee'} instead (the maker's delay drilling "
                     "tool).")
    if not best:   # a booster entry offers only its 0: the delays of its maker's same motor (the B6's, for B6-0)
        from .inputs.delays import seconds
        from .inputs.motors import same_product
        offered = [d for m in same_product(rocket.motor.motor) for d in seconds(m.delays) if d > 0]
        best = min(offered, key=lambda d: abs(d - flight.ideal_delay), default=None)
    named = f"{base}-{best:g}" if best else ""
    instead = f"fly {_article(named)} {named}" if best else \
        "fly a motor with a delay, or a plugged one with electronics deploying at apogee"
    return Check("ejection_delay", "fail", f"{err:+.1f} s", f"±{EJECTION_SLACK:g} s", err, EJECTION_SLACK, "s",
                 f"The {base}-0 is a booster motor: {fires}; boosters light an upper stage, so {instead}.")


def live_charge(rocket, flight, high: bool, event: str | None = None) -> Check | None:
    """A recovery deployed by electronics at apogee (``deploy = "apogee"``) or a main alone at its altitude
    (``ejection.main_alone``) on a motor whose own charge has a delay (C6-3, or a booster's C6-0) that fires before
    that event: electronics do not stop a motor's charge, which deploys the recovery there, fast (flown at apogee,
    the C6-0 read 'deploys at 0.0 m/s', a go; the flight now deploys at such a charge where it is known to be in the
    motor: ejection.live_delay). For an apogee deployment, one more than EJECTION_SLACK early; for a main alone,
    any before it opens (a C6-7 firing 1.2 s after apogee still pushes a 100 m main out 300 m up: an 8× drift).
    None: a plugged motor, no delay given (which is in it is not known), or a charge after the event (a backup). As
    ``ejection_delay`` judges a charge: a booster's a no-go (``_booster``), an early one a warning, a no-go at a
    speed ``_opening`` fails; a delay the motor is not made with, a warning to check. ``event``: the
    first event flown instead of the design's (``fly --eject apogee``). A flight deployed at that charge
    (``Flight.charge_first``: flown as it happens) passes one within EJECTION_SLACK of apogee."""
    delay = rocket.motor.delay
    if (event or first_event(rocket)) != "apogee" or delay is None or rocket.upper_motors or flight.burnout is None:
        return None
    fires = flight.burnout.time + delay
    early = (flight.coast_apogee or flight.apogee).time - fires
    alone = main_alone(rocket)
    opens = flight.main_deployment.time if flight.main_deployment is not None else flight.landing.time
    # measured against the opening the file sets: apogee plus the device's deployment delay (an .ork's
    # deploydelay; a C6-5 firing 0.96 s before apogee is 2.96 s before an apogee + 2 s opening, and frees it there)
    after = 0.0 if alone else first_delay(rocket)
    lead = early + after
    if not flight.charge_first and (fires >= opens if alone else lead <= EJECTION_SLACK):
        return None
    # (flown at it, opening at once: the speed deployment_speed says, at the flight's own step)
    # (through the air, as the flight flew there: the canopy's load)
    speed = flight.deployment_speed if flight.charge_first and first_delay(rocket) == 0 else \
        flight.airspeed_at(fires)
    base = _charged(rocket)[0]
    plugged = f"a plugged {base}-P" if PLUGGED in rocket.motor.motor.delays else "a motor sold plugged"
    # a delay the motor is not made with, or an .ork's (OpenRocket fires no charge at a device deployed at apogee
    # or an altitude, so its file's delay says nothing of one: its two-stage example's sustainer H148R has 0 s):
    # to be checked that it is plugged, not a no-go
    doubtful = delay_not_made(rocket.motor.motor, delay) is not None or rocket.source.lower().endswith(".ork")
    charge = f"If a charge is in it, the {base}-{delay:g}'s" if doubtful else f"The {base}-{delay:g}'s own charge"
    # (its times to 0.01 s, as fly's rows give them: "1.1 s" in fly beside "1.04 s" in analyze read as two)
    when = f"{early:.2f} s before apogee" if early >= 0 else f"{-early:.2f} s after apogee"
    if alone:   # the electronics deploy nothing at apogee, but the charge pushes the main out: any delay does
        height = float(np.interp(fires, flight.t, flight.z))
        said = (f"{charge} fires {when}, {height:.0f} m up at {_opens(speed)} m/s{through_air(flight.wind)}, where "
                f"the main is to deploy at {rocket.recovery.deploy_altitude:.0f} m on the way down (electronics): "
                "they do not stop a motor's charge, which deploys the main there"
                + (", as flown" if flight.charge_first else
                   f" and drifts it from {height:.0f} m: flown here as the file sets it, opening at "
                   f"{rocket.recovery.deploy_altitude:.0f} m") + f" (fly {plugged})")
    else:
        opening = "at apogee (electronics)" if after <= 0 else \
            (f"{after:g} s after apogee (electronics and the device's deployment delay), {lead:.2f} s after the "
             "charge")
        said = (f"{charge} fires {when}, at {_opens(speed)} m/s{through_air(flight.wind)}, where the recovery is "
                f"to deploy {opening}: they do not stop a motor's charge, which deploys it there"
                + (f", {float(np.interp(fires, flight.t, flight.z)):.0f} m up" if after > 0 else "")
                + (", as flown" if flight.charge_first else "")
                + (f" (fly {plugged}, or a delay near {flight.ideal_delay + after:.2f} s)" if lead > EJECTION_SLACK
                   else f", within {EJECTION_SLACK:g} s of {'apogee' if after <= 0 else 'that opening'}"))
    bound = opening_no_go(high, rocket.drogue or rocket.recovery)   # (``high``: a high-power rocket, as _opening's)
    torn = bound is not None and speed > bound
    status = "fail" if (delay == 0 or torn) and not doubtful else "warn" if lead > EJECTION_SLACK or alone \
        else "pass"
    return Check("motor_charge", status, f"{-early:+.2f} s" if alone else f"{-lead:.2f} s",
                 "" if alone else f"±{EJECTION_SLACK:g} s", -early if alone else -lead,
                 None if alone else EJECTION_SLACK, "s", f"{said}.")


def _charged(rocket) -> tuple[str, str]:
    """(the motor's name without its delay, with the design's: "C6", "C6-5")."""
    from .inputs.motors import split_designation
    base = split_designation(rocket.motor.motor.designation)[0]
    return base, f"{base}-{rocket.motor.delay:g}"


def recovery_sayings(rocket, flight, high: bool, event: str | None = None, site: dict | None = None) -> list[str]:
    """``fly``'s words for analyze's recovery findings of ``flight`` that warn or fail: a recovery deployed too low
    (opening_height), a motor's charge before an apogee deployment (motor_charge, where no charge is flown;
    ``high``: a high-power rocket; ``event``: as ``live_charge``'s), a recovery size implausible for it
    (descent_rate's ``size_check``: ``site``, the air it flew in, flight.rail.site_dict's), else a landing too
    fast (descent_rate), and a recovery C_D assumed (``cd_said``)."""
    live = live_charge(rocket, flight, high, event) if flight.delay is None or flight.charge_first else None
    rocket = as_flown(rocket, flight)   # (as _recovery judges it)
    low = opening_height(rocket, flight)
    said = [as_fly_says(c) for c in (low, live) if c is not None and c.status != "pass"]
    sized = None
    if rocket.recovery is not None and flight.ejection is not None and \
            main_never_opens(rocket, flight.ejection, flight.main_deployment) is None:   # (as _recovery's)
        from .mass import launch_and_burnout
        sized = size_check(rocket, flight, low, site, launch_and_burnout(rocket)[1].mass)
    landing = [as_fly_says(sized)] if sized else [hard] if (hard := hard_landing(rocket, flight)) else []
    # a C_D the file did not give, as descent_rate says it (an .ork's estimate is said on loading, a warning)
    assumed = cd_said(rocket.recovery) if flight.ejection is not None and not rocket.source.lower().endswith(
        ".ork") else ""
    return said + landing + ([assumed] if assumed else [])


def size_check(rocket, flight, low, site: dict | None, burnout_mass: float) -> Check | None:
    """descent_rate's check of a recovery size implausible for the rocket, as analyze and fly both say it: one that
    reads as another unit than the file's (``_size_slip``), of the landing or of the sink once open where it deploys
    too low to open (``low``: the opening_height check; a canopy too large to open in time may be 12 meant in
    inches, read as m): a no-go, where the units are near (inches in a cm file, 2.54×) warned (a chute merely small
    or large reads so too) unless it lands twice as fast as the warning's 6 m/s; else a parachute it lands under
    slower than DESCENT_FLOAT (3000 for 300, or a duration contest's: the drift is what the field must hold),
    warned. ``site``: the air it flew in (flight.rail.site_dict's; None: the standard sea level);
    ``burnout_mass``: the rocket's. None: neither (a dual deploy's main that never opens: said on its own)."""
    opens_low = low is not None and low.status != "pass" and flight.terminal_speed
    rate = flight.terminal_speed if opens_low else flight.descent_rate
    parachute = rocket.recovery.kind == "parachute"
    if not (rate > DESCENT_WARN or (rate < DESCENT_FLOAT and parachute)):
        return None
    slip = _size_slip(rocket, rate, _thin_at(site), sinking_speed(rocket, burnout_mass), flight.method == "memo")
    if slip is not None and opens_low:
        said = slip[0].replace("It lands at", "Once open it would sink at", 1)
        return _descent("fail", rate, f"{said} It deploys too low to open before the ground (opening_height).")
    if slip is not None:
        return _descent("warn" if slip[1] < 5.0 and rate <= 2.0 * DESCENT_WARN else "fail", rate, slip[0])
    if opens_low or rate >= DESCENT_FLOAT or nominal_cd_above_any_canopy(rocket.recovery, rate) is not None:
        return None   # (judged by the opening, the speed, or the cd no canopy has)
    drift = flight.apogee.altitude / rate * SAFETY_CODE_WIND
    return Check("descent_rate", "warn", f"{landing_text(rate)} m/s", f"≥ {DESCENT_FLOAT:g} m/s", rate, DESCENT_FLOAT,
                 "m/s", f"It lands at {landing_text(rate)} m/s under the parachute: from its "
                 f"{flight.apogee.altitude:.0f} m apogee it drifts about {drift / 1000:.1f} km in a 20 mph wind; "
                 f"{_parachute_for(rocket, burnout_mass, site, rate)} gives {DESCENT_GOAL:g} m/s (check its size).",
                 "at_least")


def as_fly_says(check: Check) -> str:
    """A check's message as ``fly`` notes it, a no-go said so."""
    return check.message + (" (analyze: no-go)" if check.status == "fail" else "")


def hard_landing(rocket, flight) -> str | None:
    """``fly``'s words for a landing under its recovery faster than DESCENT_FAIL (descent_rate's no-go), judged at the
    device's own sink rate (eq. 26); the landing said is the flight's, which the body's drag sets beside a canopy
    far too small (86 m/s under 0.3 mm, which alone sinks it at 3,043). None: none so fast, or nothing open to land
    under (said on its own)."""
    rate = flight.terminal_speed
    if rocket.recovery is None or flight.ejection is None or not rate or rate <= DESCENT_FAIL:
        return None
    kind, landing = rocket.recovery.kind, flight.descent_rate
    said = (f"it lands at {landing_text(landing)} m/s, its {kind} alone sinking it at {landing_text(rate)} m/s "
            "(eq. 26)") if abs(landing - rate) > 0.05 * rate else \
        f"it lands at {landing_text(rate)} m/s under its {kind}"
    return (f"{said}, more than twice the {DESCENT_WARN:g} m/s that damages a model: its recovery hardly slows it "
            "(analyze: no-go)")


def _thin_air(a) -> float:
    """How much faster the site's air lets a canopy sink than the standard sea level's: √(ρ₀/ρ) (memo eq. 26)."""
    return _thin_at(a.extras.get("site"))


def _thin_at(site: dict | None) -> float:
    """``_thin_air``'s factor of a ``site`` (flight.rail.site_dict's; None: the standard sea level)."""
    site = site or {}
    return _thinner(site.get("site_altitude", 0.0), site.get("ground_temperature_c"))


@functools.lru_cache(maxsize=64)   # (a sweep asks it of every variant on one site)
def _thinner(altitude: float, temperature: float | None) -> float:
    site = {"site_altitude": altitude, "ground_temperature_c": temperature}
    return math.sqrt(air_of(None).state(0.0).density / air_of(site).state(0.0).density)


# The units a recovery size may have been meant in: a metric file's in metric or inches (canopies are sold in
# both); an imperial file's in feet too (a "1" for a 1 ft canopy in an inch file), where a metric file's decimal
# feet are no one's habit (0.45 meant 0.45 m read as 0.45 ft, 137 mm)
SLIP_UNITS = {u: ("mm", "cm", "in", "m") + (("ft",) if u in ("in", "ft") else ()) for u in units.LENGTH}


# Rocket lengths: the widest parachute a unit reading may give where the swap of a drogue and its main is the
# other reading. A main is about a rocket's length across or less (a 1 m rocket on a 0.9–1.2 m main; a heavy 3 m one
# on 3.6 m); 2.5 leaves room for a short heavy one (a judgment, no published bound)
SWAP_PLAUSIBLE = 2.5
# Rocket lengths: the longest streamer a unit reading may give. Long streamers are the duration fliers' (NAR streamer
# duration, S6A: 10:1 strips of 1–1.5 m on 0.3–0.5 m models, 3–5 rocket lengths); 5 takes them, where 600 mm read
# as 600 cm (a 6 m strip on a 525 mm rocket, 11 lengths) is no one's (a judgment, no published bound)
STREAMER_PLAUSIBLE = 5.0


def _size_slip(rocket, rate: float, thin: float = 1.0, sinking: float | None = None,
               memo: bool = False) -> tuple[str, float] | None:
    """(the sentence, the units' ratio) for a design file's recovery size that reads as another unit: a parachute
    of "30" in a millimetre file (meant 30 cm) lands the rocket at 30 m/s, "300" in an inch file (meant mm) at
    0.1 m/s. The descent goes as 1/size (memo eq. 26: V ∝ 1/D, and a streamer's length and width scale together),
    so the reading (larger units for a landing too fast, smaller for one too slow) that brings it into the usual
    range (DESCENT_GOAL/2 … DESCENT_WARN), and nearer the goal than the file's own reading, is named; None if none
    does (a 60 cm canopy landing at 6.6 m/s is small, not in inches: 60 in would give 2.6 m/s, further from the
    4.5 m/s goal). A dual deploy's main and drogue are each read so, both open at landing; a main no larger than
    its drogue is itself the slip, so a reading that makes it the larger and lands in what passes (DESCENT_FLOAT …
    DESCENT_WARN) is named. ``thin``: ``_thin_air``'s factor, which the size is judged without (at 2,000 m the
    same 60 cm canopy lands at 7.3 m/s: the air, not the unit). ``memo``: the flight's descent is eq. 26's."""
    u = written_unit(rocket)   # (a mesh's --with file's: its bare 12 is 12 m, meant 12 in)
    if u not in units.LENGTH:
        return None
    # (``sinking``: eq. 26 under the devices alone at sea level; a landing's own rate does not go as 1/size where
    # the body's drag beside a canopy far too small sets it: 85 m/s in a wind flight under 0.3 mm, not 3,043)
    at_sea = sinking if sinking is not None else rate / thin
    main, drogue = rocket.recovery, rocket.drogue
    areas = {"main": device_cds(main), "drogue": device_cds(drogue)} if drogue is not None else \
        {"": device_cds(main)}
    total = sum(areas.values())
    misordered = drogue is not None and areas["main"] <= areas["drogue"]
    # A drogue larger than its main may be the two sizes swapped rather than a unit: a reading is named then only
    # where it leaves a parachute no wider than SWAP_PLAUSIBLE rocket lengths (610 mm read as 610 cm: a 6.1 m
    # main on a 1.9 m rocket), else the swap is asked
    swapped = misordered and areas["drogue"] > areas["main"] and drogue.kind == main.kind
    low = DESCENT_FLOAT if misordered else DESCENT_GOAL / 2
    fits = []
    for role in areas:
        for other in SLIP_UNITS[u]:
            k = units.LENGTH[other] / units.LENGTH[u]
            if (k > 1) != (at_sea > DESCENT_GOAL) or k == 1:   # too fast: a larger unit; too slow: a smaller
                continue
            read = {**areas, role: areas[role] * k * k}   # (a streamer's length and width alike)
            device = drogue if role == "drogue" else main
            if swapped and device.kind == "parachute" and device.diameter * k > SWAP_PLAUSIBLE * rocket.length:
                continue
            if device.kind == "streamer" and device.length * k > STREAMER_PLAUSIBLE * rocket.length:
                continue
            if drogue is not None and read["main"] <= read["drogue"]:   # a drogue as large as its main is none
                continue
            sink = at_sea * math.sqrt(total / sum(read.values()))
            off = abs(math.log(sink / DESCENT_GOAL))
            if low <= sink <= DESCENT_WARN and (misordered or off < abs(math.log(at_sea / DESCENT_GOAL))):
                fits.append((off, role, other, sink * thin, max(k, 1 / k)))
    under = f"{_sized(drogue, u)} drogue and {_sized(main, u)} main" if drogue is not None else \
        f"{_sized(main, u)} {main.kind}"
    if swapped and not fits and at_sea <= DESCENT_FAIL:   # their sum lands it near right: their order is the slip
        # (ratio 1: no unit apart; as near units, warned)
        return (f"{_landing_words(rate, at_sea * thin, under, memo)}: the drogue is larger than the main: are their "
                f"sizes swapped? The drogue opens first and should be the smaller (a main's canopy from apogee "
                f"drifts far)."), 1.0
    if not fits:
        return None
    _, role, other, landing, ratio = min(fits)
    device = drogue if role == "drogue" else main
    whose = f"the {role}'s" if role else "its"
    return (f"{_landing_words(rate, at_sea * thin, under, memo)}: is {whose} {_measure(device)} in {other}, not the "
            f"file's {u}? "
            f"As \"{_size_in(device, u)} {other}\" it would land at {landing:.1f} m/s."), ratio


def _drogue_slip(rocket, sinking: float, thin: float = 1.0) -> tuple[str, float] | None:
    """(the sentence, the units' ratio) for a dual deploy's drogue whose size reads as a larger unit than the
    file's: one so small it leaves the main to open faster than DEPLOYMENT_SPEED_WARNING, where a reading brings
    its own sinking speed (memo eq. 26 under it alone) into a drogue's (faster than DESCENT_GOAL, slow enough for
    the main to open: OPENING_NO_GO) and leaves it smaller than the main. ``sinking``: eq. 26 at sea level under
    what it lands under (main and drogue); ``thin``: as ``_size_slip``'s. None: no such reading."""
    drogue, u = rocket.drogue, written_unit(rocket)
    if drogue is None or u not in units.LENGTH:
        return None
    own = sinking * math.sqrt(recovery_cds(rocket) / device_cds(drogue))   # under the drogue alone, sea level
    if own * thin <= DEPLOYMENT_SPEED_WARNING:
        return None
    middle = math.sqrt(DESCENT_GOAL * OPENING_NO_GO)
    fits = [(abs(math.log(own / k / middle)), other, own * thin / k, k) for other in SLIP_UNITS[u]
            if (k := units.LENGTH[other] / units.LENGTH[u]) > 1 and DESCENT_GOAL <= own / k <= OPENING_NO_GO
            and device_cds(drogue) * k * k < device_cds(rocket.recovery)]
    if not fits:
        return None
    _, other, sink, k = min(fits)
    return (f"Under {_sized(drogue, u)} drogue it sinks at {own * thin:.1f} m/s (memo eq. 26): is its "
            f"{_measure(drogue)} in "
            f"{other}, not the file's {u}? As \"{_size_in(drogue, u)} {other}\" it would sink at {sink:.1f} m/s "
            f"to the main."), k


def _measure(device) -> str:
    """What sizes a recovery device: a parachute's diameter, a streamer's length and width."""
    return "diameter" if device.kind == "parachute" else "length and width"


def _size_in(device, u: str) -> str:
    """A recovery device's size (a parachute's diameter, a streamer's length) as the file writes it, in ``u``."""
    return f"{units.to(device.diameter if device.kind == 'parachute' else device.length, u):.4g}"


def _sized(device, u: str) -> str:
    """"a 0.45 mm", "an 8 mm": the article and the device's size as the file writes it."""
    size = _size_in(device, u)
    return f"{_article(size)} {size} {u}"


def _landing_words(rate: float, sink: float, under: str, memo: bool) -> str:
    """The words a slip's sentence opens with: the landing as the flight has it and, where they part, the sinking
    speed under the canopy alone (memo eq. 26, ``sink``): a canopy far too small leaves the body's drag to set
    the landing (85 m/s under 0.3 mm, not 3,043). The memo's flight descends at eq. 26 itself: past DESCENT_FAIL
    that is the canopy's sinking speed, not one the rocket is known to land at."""
    if memo and rate > DESCENT_FAIL:
        return f"It would sink at {landing_text(rate)} m/s under {under}"
    if abs(sink - rate) > 0.05 * rate:
        return (f"It lands at {landing_text(rate)} m/s under {under}, which alone would sink it at "
                f"{landing_text(sink)} m/s (memo eq. 26)")
    return f"It lands at {landing_text(rate)} m/s under {under}"


def _goal_parachute(a, rate: float) -> str:
    """``_parachute_for`` the analysis' rocket, at its burnout mass, in the air its flights flew in."""
    return _parachute_for(a.rocket, a.burnout.mass, a.extras.get("site"), rate)


def _parachute_for(rocket, burnout_mass: float, site: dict | None, rate: float) -> str:
    """The parachute diameter for the goal descent rate: memo eq. 26 solved for D (V ∝ 1/D at a fixed C_D);
    ``site``: the air the flight flew in (a streamer's parachute at its ground's density)."""
    from .units import to
    rec, u = rocket.recovery, rocket.length_unit
    if rec.kind == "parachute" and rec.diameter > 0 and rocket.drogue is not None:
        # a dual deploy's main: the drogue stays open beside it (recovery_cds), and C_D·S goes as 1/V² (eq. 26)
        need = recovery_cds(rocket) * (rate / DESCENT_GOAL) ** 2 - device_cds(rocket.drogue)
        d = rec.diameter * math.sqrt(max(need, 0.0) / device_cds(rec))
    elif rec.kind == "parachute" and rec.diameter > 0 and rec.together:   # one canopy for all that open with it
        d = rate / DESCENT_GOAL * math.sqrt(4 * device_cds(rec) / (math.pi * rec.cd))   # at its C_D (eq. 26)
    elif rec.kind == "parachute" and rec.diameter > 0:
        d = rec.diameter * rate / DESCENT_GOAL
    else:   # a streamer: the parachute (nominal diameter, model.PARACHUTE_CD) of that weight at the goal rate
        rho = air_of(site).state(0.0).density   # at the ground of the site the flights flew at
        d = math.sqrt(8 * burnout_mass * G0 / (math.pi * rho * PARACHUTE_CD * DESCENT_GOAL**2))
    size = f"{to(d, u):.4g}"
    return f"{_article(size)} {size} {u} parachute"
