"""The static margins' checks: each flight state's margin against the required one (the CP at GO_MACH; at max
Mach and max q bounded by linear theory's lift on a subsonic leading edge), overstability, the memo's conservative
rule, fin flutter past FLUTTER_MACH, and a measured CG (--cg) far from where the design's parts put it."""
from __future__ import annotations

import math
from dataclasses import replace

from .. import stability, units
from ..sided import sided
from ..aero.barrowman import barrowman, edge_bound_margin
from ..analysis import NOT_ASSESSED, assessed
from .check import Check, _cal, _sentence
from .wind import _envelope_check


# From here to past Mach 1 the flutter boundary of a thin fin is at its lowest (NACA TN 4197, Martin 1958)
FLUTTER_MACH = 0.8


GO_MACH = stability.GO_MACH   # (the static states' Mach for the go / no-go: stability.py says why)


def static_margins(a) -> tuple[float, float]:
    """(launch, burnout) margins of Analysis ``a``, calibers, with the CP at GO_MACH (its own at --mach 0.3)."""
    if a.mach == GO_MACH:
        return a.launch_margin.calibers, a.burnout_margin.calibers
    cp, d = barrowman(a.rocket, GO_MACH).cp, a.rocket.reference_diameter
    return (cp - a.launch.cg) / d, (cp - a.burnout.cg) / d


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
    memo = min([(a.lateral.centroid - p.cg) / a.rocket.reference_diameter
                for p in ((a.launch,) if unknown else (a.launch, a.burnout))])
    out.append(_memo_rule(memo))
    return out


_AT_SPEED = {"margin_max_mach": "max_mach", "margin_max_q": "max_q"}   # a margin check → its point


def _edge_bounded(a, check: Check, stage: bool = False) -> Check:
    """A passing margin at max Mach or max q whose fins' leading edge is subsonic there (aero/supersonic.py
    ``edge_lift_ratio``): strip theory's lift, which its CP takes, overstates theirs, so with linear theory's (the
    fin and its image a delta of that sweep) the margin is worked out again, and below the required one it warns:
    a swept fin at Mach 2 lifting 45 % more than it can read GO at any margin. ``stage``: ``a`` is an upper stage's
    configuration and ``check`` its margin_stage_k, its smallest margin, judged so at its own burn's max Mach and
    max q (a sustainer's supersonic burn passed on strip theory's lift alone)."""
    if check.status != "pass" or not (stage or check.name in _AT_SPEED):   # (the launch's, rail exit's, burnout's)
        return check
    names = ("max_mach", "max_q") if stage else (_AT_SPEED[check.name],)
    points = [(n, a.extras[n]) for n in names if a.extras.get(n)]
    if not points:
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
