"""A multi-stage design's checks: each upper flight configuration's margin (the worst governs the verdict), its
motor's fit and curve, each upper stage's motor lighting (speed, tilt, thrust-to-weight), and how each spent stage
comes down."""
from __future__ import annotations

import math
import re
from dataclasses import replace

from .. import stability, units
from ..sided import sided, nearest
from ..departure import PATH_FAIL, tilt_said, turn_text
from ..flight.atmosphere import G0
from ..flight.lighting import early_charge, lighting
from ..flight.rail import RAIL_SPEED_GUIDELINE
from ..flight.results import through_air
from ..lumped import design_of
from ..plausibility.motor_file import motor_curve
from ..plausibility.motor_mount import stage_motor_position
from ..plausibility.thickness import SHELL_LIMIT, solid_shells
from .check import Check, _cal, _of_finding, _ordered, _sentence
from .margins import _edge_bounded, _fins_at_speed, static_margins
from .climb import THRUST_TO_WEIGHT_WARN
from .descent import (DESCENT_FAIL, DESCENT_WARN, _opening, _opens, cd_above_any, landing_text, opening_height,
                      turned_device, turned_question, with_turned)


def with_configurations(analysis, configs):
    """A multi-stage rocket: (``analysis`` with a check per upper flight configuration, the configurations).

    ``analysis`` is the full stack's (from ``assess``), ``configs`` [(label, Analysis)] from
    ``configurations.each``, the full stack first. Each upper configuration's smallest margin — at its
    ignition and burnout, and for the last upper stage, when ``assess`` was given the staged flight, at the
    max Mach and max q of its own burn (the CP at that Mach) — is checked against the required one, and the
    worst governs the verdict and ``ready``: a stack stable on the pad whose sustainer flies on unstable is
    no-go."""
    from ..stability import verdict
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
    from ..flight.max_mach import add_max_mach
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
    from ..mass import at_time
    if rocket is None or rocket.motor is None:
        return None, "pass", ""
    mass = at_time(rocket).mass
    if not mass > 0:
        return None, "pass", ""
    motor = rocket.motor.motor
    ratio = motor.average_thrust / (mass * G0)
    status = "fail" if ratio <= 1 else "warn" if ratio < THRUST_TO_WEIGHT_WARN else "pass"
    shown = nearest(ratio, ((1.0, "at_most"), (THRUST_TO_WEIGHT_WARN, "at_least")), 1)
    # (the one said made alone: a sweep's every staged variant asks it)
    judged = ("its motor cannot hold it up: it slows from ignition on, and any tilt grows" if status == "fail" else
              f"below the {THRUST_TO_WEIGHT_WARN:g}:1 of NAR / Tripoli practice (the single-stage thrust_to_weight "
              "check's): a weak motor for its weight, and the slower it climbs the more the wind turns it"
              if status == "warn" else f"at least {THRUST_TO_WEIGHT_WARN:g}")
    carried = " and the ".join(name or "upper stage" for name in above)
    whose = f"{units.mass_words(mass)} at ignition, the {upper or 'upper stage'} with the {carried} on it" if above \
        else f"the {upper or 'upper stage'}'s {units.mass_words(mass)} at ignition"
    return (ratio, shown), status, (f"Its thrust-to-weight as it lights is {shown} (the {motor.designation}'s average "
                                    f"thrust over its burn, {motor.average_thrust:.1f} N, over {whose}): {judged}.")


def _spent_stages(a, staged) -> list[Check]:
    """How each spent stage comes down (``spent_stage_2``, … by its number from the top), as ``flight/spent.py``
    classifies it. No stability verdict: a spent booster tumbles, or falls under its own recovery; what is
    checked is that it lands safely."""
    from ..flight import spent
    from ..present.spent_stage import unopened_why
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
    from ..flight import spent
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
    # (a spent stage flies in the staged flight, not the stack's own: a parachute past 50 m/s is a no-go, README)
    opening = _opening(a, name, fast, f"{who}'s recovery opens at {_opens(fast)} m/s{air}", None, device, False)
    if _WORSE[opening.status] >= _WORSE[landing.status] and opening.status != "pass":
        return _turned_spent(replace(opening, message=f"{opening.message} {landing.message.replace(who, 'It', 1)}"),
                             part, land)
    also = _opening(a, name, fast, f"Its recovery opens at {_opens(fast)} m/s{air}", None, device, False).message
    return _turned_spent(replace(landing, message=f"{landing.message} {also}"), part, land)


def _turned_spent(check: Check, part, land: float) -> Check:
    """``check`` asking of a spent stage's streamer written wider than long (``turned_device``) whether the two are
    swapped, its landing read so (v ∝ 1/√(C_D·S), memo eq. 26) judged by ``spent_landing``'s limits."""
    from ..flight.recovery import recovery_cds
    if part is None or (turned := turned_device(part.recovery)) is None:
        return check
    v = land * math.sqrt(recovery_cds(part) / recovery_cds(replace(part, recovery=turned)))
    status = "fail" if v > DESCENT_FAIL else "warn"
    return with_turned(check, status, turned_question(part.recovery, turned, part.length_unit, "streamer",
                                                      f"lands it at {landing_text(v)} m/s"))
