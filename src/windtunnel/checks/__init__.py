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
- motor fit and geometry (the ``plausibility`` package);
- the safety code it flies under (``safety_code.py``): a model rocket (NFPA 1122) or high power (NFPA 1127) and
  the certification level, from every motor it carries, their propellant and its lift-off mass;
- recovery: descent rate (warn above 6 m/s, naming the parachute that gives 4.5 m/s), deployment speed,
  ejection delay against the optimum;
- the memo's conservative design rule, as information.

``ready`` is ``no-go`` if any check fails, else ``incomplete`` when the model cannot assess the rocket
(``Rocket.incomplete``: no margin is then judged) or has no motor to check the flight with, else ``go``.

What is where (this package's ``__init__``: ``assess``, the flight it flies for the recovery facts, and those facts):

- ``check.py``: ``Check``, the row every check is, and a plausibility finding as one;
- ``margins.py``: the static margins of each flight state, overstability, the memo's rule, fin flutter, a measured
  CG questioned;
- ``wind.py``: the envelope's crosswind at rail exit, the margin in the day's wind as flown (and at its stated
  gust), the rigid flight on the day;
- ``climb.py``: the motor, rail-exit speed and thrust-to-weight, a slow departure and the flight path by burnout;
- ``safety.py``: the safety code's class, lift-off weight, launch site and the day's wind and launcher tilt;
- ``descent.py``: the descent rate, the cd ceilings it is judged at, and each canopy's opening (speed, height);
- ``sizes.py``: a recovery size implausible for the rocket (a unit slip, a parachute far too large);
- ``ejection.py``: the ejection delay, a booster motor's charge, a motor's own charge before electronics;
- ``recovery.py``: the recovery checks of a flight to landing, put together (and fly's words of them);
- ``stages.py``: a multi-stage design's: its upper configurations' margins, each upper stage's lighting, how each
  spent stage comes down.
"""
from __future__ import annotations

import functools
import math
from dataclasses import replace

from ..aero.alpha import at_mach
from ..analysis import changed
from ..departure import burning_past_apogee
from ..envelope import WIND_LIMIT, with_rail_exit
from ..flight.lighting import ignition_margins
from ..flight.rail import launch_in, rail_exit_into
from ..flight.wind import CALM
from ..gust import rail_top
from ..lumped import design_of
from ..ready_line import NOT_FLOWN
from ..plausibility import review
from .check import Check, _reading_flips, _sentence
from .wind import _envelope_beside_flight, _wind_of, in_wind, staged_wind_check, tilted, wind_flight_check
from .margins import _fins_at_speed, _measured_cg, _probe_cg, _stability, static_margins
from .climb import _departure, _motor, path_at_burnout, path_turning_most
from .safety import _day, _launch_site, _safety_code
from .recovery import _recovery, _unflown_recovery
from .stages import _spent_stages, upper_ignitions


_NOT_FLOWN_NAMES = frozenset(name for name, _ in NOT_FLOWN)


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
    line too, and the extras only a report or the JSON reads (``flight_facts``, ``safety_code``): a sweep's row
    reads none."""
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
               *_safety_code(a, summary), *_launch_site(a, flight),
               *_recovery(a, flight, staged.last if staged is not None else a.rocket)]
    if unflyable and rocket.motor is not None:
        checks.append(_unflown_recovery(a, unflyable))
    # how it leaves, beside the rail-exit and thrust-to-weight checks
    names = [c.name for c in checks]
    after = names.index("thrust_to_weight") + 1 if "thrust_to_weight" in names else len(checks)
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
    # No motor, or one not flown (a mass only assumed: a mesh's CG measured, its weight not), nor its recovery timed:
    # what flies cannot be checked, so no go either.
    # (a check whose words are made when read, Check.said's, never says either: its words are not made for this)
    failed = not_flown = undecided = False
    for c in checks:   # (one pass, no generator per flag: a sweep's every variant reads a dozen or more)
        failed = failed or (c.status == "fail" and c.name != "coverage")
        not_flown = not_flown or (c.name in _NOT_FLOWN_NAMES and (c.name, c.__dict__.get("value")) in NOT_FLOWN)
        undecided = undecided or c.undecided
    ready = "no-go" if failed else "incomplete" if unassessed or rocket.motor is None or not_flown or undecided \
        else "go"
    if flight is not None and summary:
        leaning = day is not None and (flight is wind_flight or staged) and day.angle   # (the memo's: vertical)
        a.extras["flight_facts"] = _facts(flight, offset, staged is not None, day.angle if leaning else 0.0,
                                          day.rail_bearing if leaning else None)
    if staged is not None:
        a.extras["staged_flight"] = staged   # for with_configurations: the last upper stage's own burn
    return changed(a, checks=tuple(checks), ready=ready)


def envelope_aloft(rocket, day, rail_length: float) -> tuple:
    """``envelope.with_rail_exit``'s ``aloft`` of an assessment: the day's wind (else one given at 10 m,
    flight/wind.py's default) and the rail's top on its launcher (gust.rail_top)."""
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
    from ..flight.trajectory import fly
    return fly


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
