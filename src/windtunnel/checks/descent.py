"""How it comes down: the descent rate (the limits, the sinking speed under its recovery by memo eq. 26, a cd
above any device's of its kind judged at the ceiling) and each canopy's opening: its speed (the canopy's load) and
whether it is open and has slowed the rocket before the ground."""
from __future__ import annotations

import math
from dataclasses import replace

from ..sided import nearest, pair
from ..flight.atmosphere import G0
from ..flight.ejection import main_first, opened_together
from ..flight.opening import FILL_DIAMETERS, opening
from ..flight.recovery import RIPSTOP, STREAMER_CD_MAX, device_cds, recovery_cds, streamer_cd
from ..flight.results import DEPLOYMENT_SPEED_NO_GO, DEPLOYMENT_SPEED_WARNING
from ..model import PARACHUTE_CD
from ..sentences import capitalised
from .check import Check, _read
from .safety import _lift_off_mass, high_power


DESCENT_WARN = 6.0              # m/s: above it a model is likely damaged on landing
DESCENT_GOAL = 4.5              # m/s: the usual target descent rate under a parachute
DESCENT_FAIL = 2 * DESCENT_WARN   # m/s: four times the landing energy that damages a model: a recovery that hardly
#                                   slows it (a 45 mm canopy on the Alpha lands it at 20 m/s; with none, 43 m/s)
DESCENT_FLOAT = 1.5             # m/s: below it a parachute is three times the goal's size (a slip of its size)


# A canopy opening faster than about 100 ft/s (30 m/s, the top of the 50–100 ft/s drogue descent rates high-power
# fliers use) on a high-power rocket is a no-go: the opening load goes as V² (Knacke, Parachute Recovery Systems
# Design Manual, 1992, ch. 5), a torn canopy or zippered tube brings a heavy rocket in ballistic, and the NAR
# High Power and Tripoli safety codes ask for a recovery that returns it "safely and undamaged". Low and mid power:
# a warning (DEPLOYMENT_SPEED_WARNING), a light rocket's worst case is its own damage, up to four times that load
# (DEPLOYMENT_SPEED_NO_GO, 50 m/s): past it any canopy or cord gives way and it comes in ballistic, a no-go.
OPENING_NO_GO = 30.0            # m/s


def _sinking_speed(a) -> float:
    """``sinking_speed`` of the analysis' rocket at its burnout mass."""
    return sinking_speed(a.rocket, a.burnout.mass)


def sinking_speed(rocket, burnout_mass: float) -> float:
    """Memo eq. 26 under its recovery alone, at the burnout mass in sea-level air (m/s): the speed that goes as
    1/size, where a landing's own (body drag beside a canopy far too small) does not."""
    from ..flight.atmosphere import R_AIR, standard
    temperature, pressure = standard(0.0)
    return math.sqrt(2.0 * burnout_mass * G0 / (recovery_cds(rocket) * pressure / (R_AIR * temperature)))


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
    together = opened_together(flight)   # (a main set above the apogee, the drogue opening there)
    dual = rocket.recovery.deploy == "altitude"
    both = recovery_cds(rocket)   # the main beside the drogue (or the one device)
    lands_under = device_cds(rocket.drogue) if dual and flight.main_deployment is None else both
    if not lands_under > 0:
        return None

    def terminal(cds):   # memo eq. 26 under ``cds``, from the flight's own under what it lands under
        return flight.terminal_speed * math.sqrt(lands_under / cds)
    first = rocket.drogue if dual and not together else rocket.recovery
    late = main_first(flight)   # the main opened first, the drogue (if any) beside it after
    cases = []   # (the device, where it deploys, its terminal speed, that of what is open while it fills)
    if first is not None:
        own = both - device_cds(rocket.drogue)
        cases.append((first, flight.ejection, terminal(device_cds(first) if first is rocket.drogue else both),
                      terminal(own) if late and own > 0 else math.inf))
    if dual and not together and flight.main_deployment is not None:
        drogue = terminal(device_cds(rocket.drogue)) if rocket.drogue is not None and not late else math.inf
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


def cd_said(rec) -> str:
    """The sentence on each C_D the file did not give of the devices ``rec`` lands under (``Recovery.cd_said``:
    an .ork streamer's OpenRocket estimate, a design file's assumed one); "" when every one was given."""
    if rec is None:
        return ""
    return " ".join(f"Its {d.kind}'s C_D {d.cd:.3g} is {d.cd_said}." for d in (rec, *rec.together) if d.cd_said)


def turned_device(rec):
    """``rec`` read with its length and width the other way round, at OpenRocket's estimate for that length: a
    streamer written wider than long whose C_D is the estimate, which the length alone decides (Streamer.
    getComponentCD: the shorter the strip, the higher, up to 0.4): one written 50 mm long and 600 mm wide took the
    0.4 cap and landed the Alpha at 6.6 m/s, the 600 × 50 mm strip it describes (0.079) at 14.8. A streamer is a
    long strip, so the swap is asked wherever one is flown (the rocket's, a drogue, a spent stage's). None: no such
    streamer (a cd given is the same C_D·L·W either way)."""
    if rec is None or rec.kind != "streamer" or rec.width <= rec.length or not rec.material:
        return None
    return replace(rec, length=rec.width, width=rec.length, cd=streamer_cd(rec.width, rec.material))


def turned_question(rec, turned, unit: str, who: str, reads: str) -> str:
    """The sentence asking whether ``rec`` (``who``: "streamer", "drogue streamer") has its length and width
    swapped, ``reads`` what its ``turned`` reading gives ("lands it at 14.8 m/s")."""
    from ..units import to
    wide, long = f"{to(rec.width, unit):.4g} {unit}", f"{to(rec.length, unit):.4g} {unit}"
    return (f"Its {who} is written {wide} wide and {long} long, but a streamer is a long strip: are the two swapped? "
            f"Read as {wide} long, OpenRocket's estimate for it, {turned.cd:.3g}, {reads}.")


def turned_streamer(rocket, rate: float) -> tuple[str, str] | None:
    """(the status, the sentence) of the streamer ``rocket`` lands under at ``rate`` m/s read the other way round
    (``turned_device``), the status being the turned reading's landing's (descent_rate's limits). v ∝ 1/√(C_D·S)
    at one weight (memo eq. 26). None: no such streamer."""
    rec = rocket.recovery
    if (turned := turned_device(rec)) is None:
        return None
    v = rate * math.sqrt(recovery_cds(rocket) / recovery_cds(replace(rocket, recovery=turned)))
    status = "fail" if v > DESCENT_FAIL else "warn"
    hard = f", more than twice the {DESCENT_WARN:g} m/s that damages a model" if status == "fail" else ""
    reads = f"lands it at {landing_text(v)} m/s{hard}"
    return status, turned_question(rec, turned, rocket.length_unit, "streamer", reads)


def with_turned(check: Check, status: str, said: str) -> Check:
    """``check`` with a ``turned_device`` question: a no-go as written stays one; where only the turned reading is,
    ready is incomplete (``undecided``), that warning first on the ready line; else a warning."""
    if check.status == "fail":
        return replace(check, message=f"{check.message} {said}")
    if status == "fail":
        return replace(check, status="warn", undecided=True,
                       message=f"One reading of the design is GO, the other NO-GO: {check.message} {said}")
    return replace(check, status="warn", message=f"{check.message} {said}")


def landing_text(rate: float) -> str:
    """A descent rate beside the nearest of the limits it is judged by (6.0008 m/s is no "6.0 m/s" beside "≤ 6"):
    the rocket's, and a spent stage's in analyze and fly."""
    return nearest(rate, ((DESCENT_FLOAT, "at_least"), (DESCENT_WARN, "at_most"), (DESCENT_FAIL, "at_most")), 1)


def _descent(status: str, rate: float, message) -> Check:
    """The descent_rate check of a landing at ``rate`` m/s against DESCENT_WARN (``message``: its sentence, or what
    makes it when read)."""
    return Check.said("descent_rate", status, rate, DESCENT_WARN, "m/s", lambda: (
        f"{landing_text(rate)} m/s", f"≤ {DESCENT_WARN:g} m/s", _read(message)))


def _opening(a, name: str, v: float, said, advice: str | None, device=None, unlit_stack: bool | None = None) -> Check:
    """A canopy opening at ``v`` m/s: pass up to DEPLOYMENT_SPEED_WARNING, then warn; no-go above OPENING_NO_GO
    for a high-power rocket (above), with ``advice``: how to slow it first (None: a sentence after says). Its
    limit is the rocket's, whatever the speed found (as descent_rate's): DEPLOYMENT_SPEED_WARNING, and for a
    high-power rocket the no-go beside it (it read "≤ 30 m/s" for one opening at 147 m/s, "≤ 25 m/s" for the
    same rocket at 4.5). ``said``: how it opens, the sentence's start (or what makes it when read). ``device``: the
    Recovery that opens (None: not known, judged as a canopy), for ``opening_no_go``. ``unlit_stack``: whether the
    flight judged is a stack's own, its upper motors unlit (None: whether ``a.rocket`` is such a stack); a staged
    flight's stage, flying or spent, is not."""
    high = high_power(a.rocket, _lift_off_mass(a))
    unlit = bool(a.rocket.upper_motors) if unlit_stack is None else unlit_stack
    # (a stack's own opening, its upper motors unlit, is no flight: the staged flight's checks judge it, where a
    # parachute opening past 50 m/s is the no-go it is on one stage: a sustainer's at 54.4 m/s read warn, GO)
    bound = OPENING_NO_GO if high else None if unlit else opening_no_go(high, device)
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


def _opens(v: float) -> str:
    """An opening speed beside the nearer of its limits (25.03 m/s is no "25.0 m/s" beside "≤ 25")."""
    return nearest(v, ((DEPLOYMENT_SPEED_WARNING, "at_most"), (OPENING_NO_GO, "at_most"),
                       (DEPLOYMENT_SPEED_NO_GO, "at_most")), 1)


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
