"""The staged flight: the stack from the pad to separation, then each upper stage from the state it is left in.

Memo (staging): the burnout state of stage a is the starting state of stage b. Each phase is its own Rocket
configuration (the full stack, then stages 1…k from the nose) flown by the rigid integrator
(``rigid.RigidFlight``); at the separation event the phase's 12-component state (position, velocity, axis,
pitch and yaw rate) becomes the next configuration's starting state, on that configuration's own motor clock
(negative until its motor ignites, so it coasts unpowered with its motor unburned until then). The stage that
drops off is flown from the same state by itself to its landing (``spent.py``): under its own recovery
device (deployed at its recovery's own event (apogee), else its motor's ejection, or at once if that is
past), tumbling from its apogee when it has no device and no corrective moment of its own, else falling
nose first on its own drag.

Events (OpenRocket's, ``inputs/ork/staging.py``): the upper motor ignites at the lower motor's burnout
("burnout") or its ejection charge ("automatic", "ejection"), plus the ignition delay; the lower stage
separates at its burnout, its ejection or the upper ignition, plus the separation delay.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .rail import Launch
from .results import Event, Flight, unique_times
from .rigid import RigidFlight, _cut, drive
from .spent import fly_spent_steps
from .vehicle import Vehicle, structure_mass
from .. import kept
from ..errors import NotCovered


@dataclass(frozen=True)
class Track:
    """A phase's samples: times since launch, positions (east, north, altitude) and velocities, m and m/s."""
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    vz: np.ndarray

    @property
    def speed(self) -> np.ndarray:
        return np.sqrt(self.vx ** 2 + self.vy ** 2 + self.vz ** 2)


@dataclass(frozen=True)
class Phase:
    """One configuration's powered part of the flight, up to the separation; times since launch."""
    name: str
    motor: str
    ignition: float
    burnout: Event | None
    separation: Event
    rail_exit_speed: float | None     # the first phase only
    stage: str = ""                   # the own name of the stage that separates (``StagedFlight.dropped``'s)
    rail_exit_time: float | None = None
    track: Track | None = None        # the configuration's samples from its start to the separation
    delay: float | None = None        # its motor's delay charge (a booster's 0: it lights the stage above)
    lit_by_charge: bool = True        # the stage above lights on that charge ("ejection", "automatic"), not a timer
    alpha_max: float = 0.0            # rad: the largest angle of attack from rail exit (or its start) to separation
    alpha_max_mach: float = 0.0       # the Mach there
    alpha_max_time: float | None = None   # s on its motor's clock, when (None: no sample)
    upper: object = None              # the configuration lit above it (the next phase's Rocket), as flown
    alpha_rail_exit: float | None = None   # rad: the stack's angle of attack as it leaves the rail (the first phase)
    max_acceleration: float = math.nan    # m/s²: the highest of its samples (``Flight.max_acceleration``'s measure)


@dataclass(frozen=True)
class StagedFlight:
    phases: tuple                     # Phase per configuration that separates (the full stack first)
    flight: Flight                    # the last upper stage from separation to landing, on its motor's clock
    offset: float                     # add to ``flight``'s times for the time since launch
    dropped: tuple                    # (name, Flight, offset) per spent stage, from separation to landing
    flight_name: str = ""             # the last upper stage's configuration
    flight_motor: str = ""            # and its motor
    flight_stage: str = ""            # the own name of its top stage ("sustainer")
    descents: tuple = ()              # spent.SpentDescent per spent stage: how it comes down
    last: object = None               # the last upper stage's Rocket (its configuration), as flown
    spent_parts: tuple = ()           # each spent stage's Rocket, as flown (``dropped``'s order)

    @property
    def motors(self) -> str:
        """The motors in firing order, "H148R → H148R"."""
        return " → ".join([p.motor for p in self.phases] + [self.flight_motor])

    @property
    def motors_fired(self) -> str:
        """The motors in firing order as sold, each with its own delay: "C6-0 → C6-7", "H180W-P → J350W-14",
        "H128W-14A drilled to 8 s" (``MotorMount.sold_name``, as the configuration line and sign-off name them: a
        sustainer deployed at apogee by electronics, no delay flown, is still the H148R-0 it was sold as; no delay
        given: the delay flown, else the designation alone)."""
        def text(designation, delay, part):   # a designation that already names its delay ("I59WN-P") keeps it
            if part is not None and part.motor is not None and part.motor.motor.designation == designation:
                mount = part.motor
                return (mount if mount.delay is not None else replace(mount, delay=delay)).sold_name
            return designation + (f"-{delay:g}" if delay is not None and "-" not in designation else "")
        parts = self.spent_parts or (None,) * len(self.phases)
        return " → ".join([text(p.motor, p.delay, part) for p, part in zip(self.phases, parts)]
                          + [text(self.flight_motor, self.flight.delay, self.last)])

    @property
    def apogee(self) -> float:
        return self.flight.apogee.altitude

    @property
    def max_acceleration(self) -> float:
        """m/s²: the highest acceleration from the pad to the last stage's ejection, over every phase (single-stage
        ``Flight.max_acceleration``'s meaning; NaN: none sampled)."""
        peaks = [a for a in (*(p.max_acceleration for p in self.phases), self.flight.max_acceleration)
                 if not math.isnan(a)]
        return max(peaks, default=math.nan)

    def summary(self) -> dict:
        def shifted(f: Flight, offset: float) -> dict:
            out = {}
            for name in ("burnout", "apogee", "ejection", "main_deployment", "landing"):
                e = getattr(f, name)
                out[name] = None if e is None else e.to_dict(offset)
            return out
        return {"max_acceleration": self.max_acceleration,
                "phases": [{"name": p.name, "motor": p.motor, "ignition_time": p.ignition,
                            "burnout": None if p.burnout is None else p.burnout.to_dict(),
                            "separation": p.separation.to_dict(),
                            "rail_exit_speed": p.rail_exit_speed, "rail_exit_time": p.rail_exit_time,
                            "alpha_rail_exit_deg": None if p.alpha_rail_exit is None
                            else math.degrees(p.alpha_rail_exit),
                            "max_acceleration": p.max_acceleration, "stage": p.stage} for p in self.phases],
                "upper_stage": {"name": self.flight_name, "stage": self.flight_stage, "motor": self.flight_motor,
                                **shifted(self.flight, self.offset),
                                "max_speed": self.flight.max_speed, "max_mach": self.flight.max_mach,
                                "max_acceleration": self.flight.max_acceleration,
                                "descent_rate": self.flight.descent_rate,
                                "drogue_descent_rate": self.flight.drogue_rate},
                "dropped": [{"name": name, "stage": p.stage, **shifted(f, off), "descent_rate": f.descent_rate,
                             **d.to_dict()}
                            for p, (name, f, off), d in zip(self.phases, self.dropped, self.descents)]}


# How OpenRocket's separation events (StageSeparationConfiguration) read in a sentence.
_SEPARATES = {"burnout": "its motor's burnout", "ejection": "its motor's ejection charge", "launch": "launch"}


@kept.by_value(64)   # (a sweep chunk's staged variants mostly share the stack's lower motor mount)
def _charge_delay(mount) -> tuple[float | None, str]:
    """(the lower motor's charge delay in s, or None, and then why there is none): the one chosen, else the one its
    file offers (a B6-0 .eng's "0", a booster's, was flown as plugged)."""
    from ..inputs.delays import delays_text
    from .ejection import numeric_delays
    offered = numeric_delays(mount.motor)
    if mount.delay is not None or len(offered) == 1:
        return (mount.delay if mount.delay is not None else offered[0]), ""
    name = mount.motor.designation
    booster = f", as {name}-0 for a booster" if 0.0 in offered else ""   # (a reload is made with none: H148R)
    return None, (f"no delay of the {name} is chosen (it offers {delays_text(mount.motor.delays)}: give it{booster})"
                  if offered else f"the {name} is plugged (no ejection charge)")


def _time_of(event: str, delay: float, t_burn: float, charge, t_ignition, what: str) -> float:
    """When ``event`` (+ ``delay``) happens on the lower phase's motor clock."""
    if event == "burnout":
        return t_burn + delay
    if event in ("ejection", "automatic"):
        ejection_delay, none_because = charge
        if ejection_delay is None:
            raise NotCovered(f"{what} waits for the lower motor's ejection charge, but {none_because}")
        return t_burn + ejection_delay + delay
    if event == "upperignition" and t_ignition is not None:
        return t_ignition + delay
    raise NotCovered(f"{what} at OpenRocket event '{event}' is not flown (burnout, ejection and upper-stage "
                     "ignition are)")


def _charge_after_separation(lower, upper, mount, t_burn: float, charge: float | None, t_sep: float,
                             offset: float) -> str:
    """Why the stage above never lights ("" when it may): lit by the lower motor's ejection charge ("ejection",
    "automatic": direct staging, the charge's flash up the upper motor's nozzle), it needs the stages still joined
    when that charge fires; a separation before it (at burnout, or a timer) leaves the charge firing in the dropped
    stage, with nothing above it to light. (OpenRocket lights it on the event anyway: its events are not physical.)"""
    if upper["ignition"][0] not in ("ejection", "automatic") or charge is None:
        return ""
    t_charge = t_burn + charge
    if t_sep >= t_charge - 1e-9:   # (a -0 booster separating at its burnout: the charge fires as they part)
        return ""
    event, delay = lower["separation"]
    when = _SEPARATES.get(event, event) + (f" + {delay:g} s" if delay else "")
    name = mount.sold_name if hasattr(mount, "sold_name") else mount.motor.designation
    return (f"the {lower['name']} separates at {when} ({t_sep + offset:.2f} s), {t_charge - t_sep:.2f} s before its "
            f"{name}'s ejection charge fires ({t_charge + offset:.2f} s), the charge that is to light the "
            f"{upper['name']} motor: it fires in the dropped {lower['name']}, and the "
            f"{upper['name']} never lights. Separate the stages at the upper stage's ignition (or at the charge), "
            f"use a booster motor with no delay (a -0), or light the {upper['name']} at the {lower['name']}'s "
            "burnout (a timer)")


def fly_staged(phases, dropped, events, launch: Launch, drag_for, eject: str | None = None,
               delay: float | None = None) -> StagedFlight:
    """``phases``: Rockets, the full stack first, stage 1 alone last; ``dropped[k]``: the stage separating
    from ``phases[k]`` by itself; ``events``: per stage from the nose, {"name", "separation": (event, delay),
    "ignition": (event, delay)}. ``drag_for(rocket)``: its drag model. Rigid flight in ``launch.wind``."""
    return drive(fly_staged_steps(phases, dropped, events, launch, drag_for, eject, delay))


def fly_staged_steps(phases, dropped, events, launch: Launch, drag_for, eject: str | None = None,
                     delay: float | None = None, checks_only: bool = False):
    """``fly_staged`` as steps (``rigid.drive``): a sweep chunk's staged flights step together
    (rigid_lockstep.py). ``checks_only``: a staged flight only analyze's checks read (a sweep's rows): its spent
    stages' flights their events and landings only (``spent.fly_spent_steps``' ``landing_only``), its last upper
    stage's what the checks read (``trajectory.fly_steps``' ``checks_only``)."""
    from .trajectory import fly_steps
    n = len(phases)
    for k in range(n - 1):   # (said before ``unflown``, which would call the stage above incomplete)
        if phases[k].motor is not None and phases[k + 1].motor is None:
            lower, upper = events[n - 1 - k]["name"], events[n - 2 - k]["name"]
            event = events[n - 1 - k]["separation"][0]
            raise NotWhole(f"the {lower} separates at {_SEPARATES.get(event, event)}, and the {upper} above it "
                             "has no motor in this configuration: an upper stage coasting on unpowered after a "
                             "separation is not flown, and the stack flown whole would be another flight")
    why = unflown(phases, dropped)
    if why:
        raise NotWhole(why)
    start, offset, done, spent, descents = None, 0.0, [], [], []
    for k, rocket in enumerate(phases[:-1]):
        lower, upper = events[n - 1 - k], events[n - 2 - k]
        if rocket.motor is None or phases[k + 1].motor is None:
            raise NotCovered(f"stage {n - k if rocket.motor is None else n - k - 1} has no motor in this "
                             "configuration: a staged flight needs one in every stage")
        v = Vehicle(rocket, drag_for(rocket), launch.atmosphere, structure_mass(rocket))
        body = RigidFlight(rocket, v, launch, start)
        charge = _charge_delay(rocket.motor)
        ejection_delay = charge[0]
        try:
            t_ign = _time_of(*upper["ignition"], v.burn_time, charge, None,
                             f"the {upper['name']} motor's ignition")
            t_sep = _time_of(*lower["separation"], v.burn_time, charge, t_ign,
                             f"the {lower['name']} separation")
        except ValueError:
            body.ascent()   # the ascent's own refusal (it never leaves the rail) is said first
            raise
        # The stack is flown to its separation (the first sample past it): what it would fly on is never read.
        segments, evs, _ = yield from body.ascent_steps(until=t_sep)
        if t_sep > t_ign + 1e-9:
            raise NotCovered(f"the {lower['name']} separates {t_sep - t_ign:.2f} s after the {upper['name']} motor "
                             "ignites: an upper motor firing inside the stack is not flown")
        unlit = _charge_after_separation(lower, upper, rocket.motor, v.burn_time, ejection_delay, t_sep, offset)
        if unlit:
            raise LateStaging(f"staging_{n - k}", unlit, value="separated", limit="joined at the charge",
                              unflown=f"its {upper['name']} never lights")
        peak = evs.get("apogee") or evs.get("landing")   # none: flown past the separation, so it peaks after it
        top = peak[0] if peak is not None else t_sep
        if t_sep > top:
            waits = (upper["ignition"][0] in ("ejection", "automatic") and ejection_delay
                     and t_ign > v.burn_time + upper["ignition"][1])
            raise LateStaging(f"staging_{n - k}", f"the {lower['name']} would separate at {t_sep + offset:.2f} s, "
                              f"after the stack's apogee or landing ({top + offset:.2f} s)"
                              + (f": the {upper['name']} motor waits for the {lower['name']} motor's ejection "
                                 f"charge, {ejection_delay:g} s after its burnout (a booster's motor has a 0 s "
                                 "delay)" if waits else "") + "; its upper stage would light coming down")
        flown = list(segments)
        t, s = _cut(body, flown, t_sep)
        burnout = evs.get("burnout")
        ts, keep = unique_times(np.concatenate([seg[0] for seg in flown]))   # (its samples' times, each once)
        done.append(Phase(rocket.name, rocket.motor.motor.designation, offset,
                          _event("burnout", burnout, offset), _event("separation", (t, s), offset),
                          _speed(evs["rail_exit"][1]) if "rail_exit" in evs else None, stage=lower["name"],
                          rail_exit_time=evs["rail_exit"][0] + offset if "rail_exit" in evs else None,
                          track=_track(flown, ts, keep, offset), delay=ejection_delay,
                          lit_by_charge=upper["ignition"][0] in ("ejection", "automatic"), upper=phases[k + 1],
                          alpha_rail_exit=_alpha_at(flown, ts, keep, evs["rail_exit"][0]) if "rail_exit" in evs
                          else None,
                          max_acceleration=_peak_acceleration(flown),
                          **_alpha_max(flown, (evs.get("rail_exit") or evs["start"])[0])))
        flight, descent = yield from fly_spent_steps(dropped[k], launch, drag_for(dropped[k]), (t, s), checks_only)
        spent.append((dropped[k].name, flight, offset))
        descents.append(descent)
        start, offset = (t - t_ign, s), offset + t_ign
    last = phases[-1]
    flight = yield from fly_steps(last, launch, drag=drag_for(last), eject=eject, delay=delay, method="rigid",
                                  start=start, checks_only=checks_only)
    return StagedFlight(tuple(done), _highest(_warned_since_launch(flight, offset)), offset, tuple(spent),
                        flight_name=last.name,
                        flight_motor=last.motor.motor.designation, flight_stage=events[0]["name"],
                        descents=tuple(descents), last=last, spent_parts=tuple(dropped[:len(done)]))


def _warned_since_launch(flight: Flight, offset: float) -> Flight:
    """The last upper stage's ``flight`` with its margin warnings at max Mach and max q (results.py's
    ``margin_check`` lines) timed since launch, as every other time a staged flight says: flown on its motor's
    clock, they said "1.82 s" of a sustainer at Mach 0.48 6.7 s after launch."""
    from .max_mach import margin_check
    said = {}
    for point in (flight.at_max_mach, flight.at_max_q):
        if point is not None and (line := margin_check(point)[1]) in flight.warnings:   # (a line said, timed anew)
            said[line] = margin_check(replace(point, time=point.time + offset))[1]
    warnings = tuple(said.get(w, w) for w in flight.warnings)
    return flight if warnings == flight.warnings else replace(flight, warnings=warnings)


def _highest(flight: Flight) -> Flight:
    """The last upper stage's ``flight`` with its apogee the highest point it reached: lit coming down past the peak
    of its coast, it may climb less high than it coasted (a heavy sustainer lit falling at 29 m/s peaked at 25 m
    after 76 m), its apogee then that peak; ``coast_apogee`` stays the peak after its burn, which its charge's delay
    is judged against."""
    i = int(np.argmax(flight.z))
    if flight.z[i] <= flight.apogee.altitude + 0.01:   # (1 cm: the crossing's interpolation against a sample's)
        return flight
    north = 0.0 if flight.y is None else float(flight.y[i])
    return replace(flight, apogee=Event("apogee", float(flight.t[i]), float(flight.x[i]), float(flight.z[i]),
                                        float(flight.speed[i]), north, float(flight.vz[i])))


class NotWhole(ValueError):
    """A staged flight refused: a stage flying or falling alone is not whole (``unflown``), or an upper stage
    left with no motor at a separation would coast on unpowered, which is not flown."""


class LateStaging(NotCovered):
    """A staged flight that stages only after the stack has peaked (a booster's motor with a delay), or whose upper
    stage is to be lit by a charge that fires after the stages have parted (``_charge_after_separation``): ``fly``
    cannot fly it, ``analyze`` judges it no-go by its check ``name`` (``staging_2``, …: the stage it leaves, from the
    top)."""

    def __init__(self, name: str, message: str, value: str = "after apogee", limit: str = "before apogee",
                 unflown: str = "it stages only after the stack's apogee"):
        super().__init__(message)
        self.value, self.limit, self.unflown = value, limit, unflown
        self.name = name

    @property
    def facts(self) -> tuple:
        """(check name, why, its value, its limit, why its flight is not flown): ``checks.assess``'s late_staging."""
        return self.name, str(self), self.value, self.limit, self.unflown

    def __reduce__(self):   # (it crosses to and from a Dask worker)
        return LateStaging, (self.name, str(self), self.value, self.limit, self.unflown)


def unflown(phases, dropped) -> str | None:
    """Why a staged flight of ``phases`` and ``dropped`` would not be the rocket's: a stack, an upper stage or a
    spent stage whose mass or parts are missing (``Rocket.flies_whole``) would fly another rocket; else None."""
    from ..refusals import no_flight
    for rocket in (*phases, *dropped):
        # (kept on it: a sweep chunk's variants that leave a stage alone share its spent stage, asked once a chunk)
        refused = kept.on(rocket, "no flight", lambda: no_flight(rocket))
        if refused:
            return f"{rocket.name} cannot be flown on its own: its {refused[0]} is {refused[1]}"
    return None


def _alpha_max(segments, t_from: float) -> dict:
    """``Phase``'s ``alpha_max``, the largest angle of attack of a phase's samples (Recorder rows: accel, Mach, α,
    axial) from ``t_from``, ``alpha_max_mach``, the Mach there (0 with none), and ``alpha_max_time``, when (on the
    segments' clock; None with none)."""
    rows = [(seg[3][1:3, seg[0] >= t_from], seg[0][seg[0] >= t_from]) for seg in segments]
    peaks = [(float(r[1].max()), float(r[0][np.argmax(r[1])]), float(ts[np.argmax(r[1])])) for r, ts in rows
             if r.shape[1]]
    alpha, mach, time = max(peaks, key=lambda peak: peak[0], default=(0.0, 0.0, None))
    return {"alpha_max": alpha, "alpha_max_mach": mach, "alpha_max_time": time}


def _peak_acceleration(segments) -> float:
    """The highest acceleration (m/s², Recorder row 0: the magnitude of dv/dt, as ``results.assemble`` reads it) of
    a phase's samples, from its start (the pad, for the stack) to its separation."""
    return max((float(seg[3][0].max()) for seg in segments if seg[3].shape[1]), default=math.nan)


def _alpha_at(segments, ts: np.ndarray, keep: np.ndarray, t: float) -> float:
    """The angle of attack (rad) at ``t`` of a phase's samples (Recorder rows: accel, Mach, α, axial), interpolated
    as single-stage fly's rail-exit α is (rigid.dynamics); ``ts``, ``keep``: ``unique_times`` of their times."""
    alpha = np.concatenate([seg[3][2] for seg in segments])
    return float(np.interp(t, ts, alpha[keep]))


def _track(segments, ts: np.ndarray, keep: np.ndarray, offset: float) -> Track:
    """The samples of a phase's ascent segments (cut at its separation), on the time since launch; ``ts``, ``keep``:
    ``unique_times`` of their times."""
    y = np.concatenate([seg[1] for seg in segments], axis=1)
    return Track(ts + offset, *y[:, keep])


def _speed(s) -> float:
    return float(np.sqrt(s[3] ** 2 + s[4] ** 2 + s[5] ** 2))


def _event(name: str, te, offset: float) -> Event | None:
    if te is None:
        return None
    t, s = te
    return Event(name, float(t) + offset, float(s[0]), float(s[2]), _speed(s), float(s[1]), float(s[5]))
