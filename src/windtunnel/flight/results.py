"""The flown trajectory as a ``Flight``: its samples, events, phases, peaks, delays and warnings, from a run.

A run (``solve.run_solve`` or ``memo_steps.run_memo``) is a dict of segments (t, y = [x, z, vx, vz],
descending) and events (name → (time, state)); ``assemble`` joins the segments and derives the rest.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TooFast
from ..sided import sided
from . import drag as drag_mod
from .atmosphere import G0, kinematic_viscosity
from .ejection import (best_said, charged_main, flyable_delay, ideal_said, main_alone, main_never_opens,
                       main_set_above, unfired_main)
from .max_mach import FlightPoint, edge_bound_line, margin_check, peaks, too_fast
from .rail import RAIL_SPEED_GUIDELINE, Launch, RailExit, rail_exit_state
from .recovery import terminal_speed
from .vehicle import Vehicle, direction
from .wind import Wind

DEPLOYMENT_SPEED_WARNING = 25.0  # m/s; a parachute opened faster than this risks a zipper or a torn canopy
# Twice that is four times its opening load (the load goes as V², Knacke 1992 ch. 5): a no-go for any rocket, as a
# landing at twice the speed that warns is (checks.DESCENT_FAIL); a high-power rocket's no-go is lower (30 m/s)
DEPLOYMENT_SPEED_NO_GO = 2 * DEPLOYMENT_SPEED_WARNING   # (a parachute's: a streamer has no canopy to burst open)


@dataclass(frozen=True)
class Event:
    name: str
    time: float
    x: float          # m east of the pad (the point mass: downrange along the rail's lean)
    altitude: float   # above the launch site, m
    speed: float
    y: float = 0.0    # m north of the pad
    climb: float = math.nan   # vertical speed, m/s, + up (flight/opening.py: how fast it sinks as a device opens)
    # speed through the air where a device opens (the ejection, a dual deploy's main), m/s: what loads the canopy
    # (its dynamic pressure), not ``speed`` over the ground; None: not worked out (an event that opens nothing)
    air: float | None = None

    def to_dict(self, offset: float = 0.0) -> dict:
        """The event as JSON (``offset`` s added to the time: a staged flight's own clock)."""
        return {"time": self.time + offset, "east": self.x, "north": self.y, "altitude": self.altitude,
                "speed": self.speed, "distance": self.distance,
                **({"airspeed": self.air} if self.air is not None else {})}

    @property
    def airspeed(self) -> float:
        """Speed through the air, m/s (``speed`` where not worked out: still air)."""
        return self.speed if self.air is None else self.air

    @property
    def distance(self) -> float:
        """Horizontal distance from the pad, m."""
        return math.hypot(self.x, self.y)

    @property
    def bearing(self) -> float:
        """Direction from the pad, degrees clockwise from north (0 at the pad itself), to 0.01° (a landing due east
        was 89.99999999999999° in --json; 0.01° is 0.2 m at a kilometre)."""
        return round(math.degrees(math.atan2(self.x, self.y)) % 360.0, 2) % 360.0 if self.distance > 1e-9 else 0.0


@dataclass(frozen=True)
class Flight:
    method: str
    t: np.ndarray
    x: np.ndarray
    z: np.ndarray
    vx: np.ndarray
    vz: np.ndarray
    acceleration: np.ndarray | None   # magnitude of the kinematic acceleration dv/dt, m/s² (None: recovery_only)
    mach: np.ndarray
    phases: tuple[tuple[str, float, float], ...]   # (name, start, end)
    rail_exit: RailExit | None
    burnout: Event
    apogee: Event
    ejection: Event | None
    landing: Event
    max_speed: float
    max_mach: float
    max_acceleration: float      # during the ascent (up to ejection), m/s² (NaN: recovery_only)
    delay: float | None          # the ejection delay flown, s after burnout
    ideal_delay: float           # apogee time − burnout time
    best_delay: float | None     # the motor's offered delay closest to the ideal one
    deployment_speed: float | None
    descent_rate: float          # vertical speed at landing, m/s
    terminal_speed: float | None  # memo eq. 26 at the landing site's density
    cd_table: tuple[tuple[float, float], ...]
    coast_apogee: Event | None = None    # the ballistic apogee: where the climb peaks with nothing deployed
    warnings: tuple[str, ...] = ()
    at_max_mach: FlightPoint | None = None   # the margin there, the CP at that Mach (max_mach.py)
    at_max_q: FlightPoint | None = None
    y: np.ndarray | None = None          # m north of the pad
    vy: np.ndarray | None = None
    alpha: np.ndarray | None = None      # angle of attack at every sample, rad (the rigid flight)
    axial_acceleration: np.ndarray | None = None   # dv/dt along the axis, + forward (under canopy: the path)
    dynamics: "Dynamics | None" = None   # the rigid flight's angle of attack and stability figures
    main_deployment: Event | None = None   # dual deploy: where the main opened on the way down
    drogue_rate: float | None = None       # and the sink rate just before, under the drogue (or falling free)
    # the motor's own charge (``delay``) deployed it, ahead of the electronics' apogee event (ejection.live_delay)
    charge_first: bool = False
    wind: Wind | None = None   # the wind a rigid flight flew in (None: a point mass's, flown in still air)
    # s from the motor's charge to the opening it fires (the first device's deploy delay, ejection.first_delay;
    # 0: the charge opens it at once): where the charge fired is ``charge``
    charge_lead: float = 0.0
    # a main alone at its altitude (ejection.main_alone) flown as set: ``ejection`` is the apogee that ends the climb,
    # where nothing opens; ``charge_at`` the time the motor's charge fires (burnout + its delay; None: none known)
    opens_nothing: bool = False
    charge_at: float | None = None
    # the climb's own peaks (launch to the ballistic apogee, or an earlier ejection): ``max_speed`` runs to the
    # ejection, so a late one's fall can be faster than the climb; ``fall`` is then its fastest sample (else None)
    ascent_max_speed: float | None = None
    ascent_max_mach: float | None = None
    fall: Event | None = None

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from ..summaries import flight
        return flight(self)

    @property
    def speed(self) -> np.ndarray:
        if self.vy is None:
            return np.hypot(self.vx, self.vz)
        return np.sqrt(self.vx**2 + self.vy**2 + self.vz**2)

    def airspeed_at(self, t: float) -> float:
        """Speed through the air at ``t`` s on the way up (before the ejection: in the wind as it flew, gusts and
        all), the samples' state interpolated there, m/s (still air: their speed interpolated)."""
        if self.wind is None or self.wind.calm:
            return float(np.interp(t, self.t, self.speed))
        z, vx, vy, vz = (float(np.interp(t, self.t, r)) for r in (self.z, self.vx, self.vy, self.vz))
        gx, gy, gz = self.wind.at(z, t)
        return math.sqrt((vx - gx) ** 2 + (vy - gy) ** 2 + (vz - gz) ** 2)

    @property
    def climb_max_speed(self) -> float:
        """The climb's max speed, m/s (``max_speed`` where the climb's own is not worked out)."""
        return self.max_speed if self.ascent_max_speed is None else self.ascent_max_speed

    @property
    def climb_max_mach(self) -> float:
        return self.max_mach if self.ascent_max_mach is None else self.ascent_max_mach

    @property
    def charge(self) -> "Event | None":
        """Where the motor's charge fired, ``charge_lead`` before the ``ejection`` it opens (``ejection.charge_event``);
        None when it opens at once, or the first event is apogee."""
        from .ejection import charge_before, event_at
        if self.opens_nothing:   # the motor's charge, opening nothing flown, if it fires before the landing
            return event_at(self, self.charge_at) if self.charge_at is not None and \
                self.charge_at < self.landing.time else None
        return charge_before(self, self.charge_lead)

    @property
    def ejection_error(self) -> float | None:
        """Ejection time minus the ballistic apogee time: + late (falling), − early (still climbing)."""
        peak = self.coast_apogee or self.apogee
        return None if self.ejection is None else self.ejection.time - peak.time

    def to_dict(self) -> dict:
        """The flight's events and figures (what ``fly --json`` prints under "flight"), plain floats."""
        return self.summary()

    def summary(self) -> dict:
        from ..plain import plain

        def ev(e):
            return None if e is None else e.to_dict()
        return plain({
            "method": self.method,
            "rail_exit": self.rail_exit.to_dict() if self.rail_exit else None,
            "burnout": ev(self.burnout), "apogee": ev(self.apogee), "ballistic_apogee": ev(self.coast_apogee),
            # (a main alone flown as set: no ejection, nothing deploys at apogee, as analyze's ejection_delay says)
            "ejection": None if self.opens_nothing else ev(self.ejection), "main_deployment": ev(self.main_deployment),
            "landing": ev(self.landing),
            "max_speed": self.max_speed, "max_mach": self.max_mach, "max_acceleration": self.max_acceleration,
            "ascent_max_speed": self.climb_max_speed, "ascent_max_mach": self.climb_max_mach,
            "fall_before_ejection": ev(self.fall),
            "delay": self.delay, "ideal_delay": self.ideal_delay, "best_delay": self.best_delay,
            "ejection_minus_apogee": None if self.opens_nothing else self.ejection_error,
            "deployment_speed": None if self.opens_nothing else self.deployment_speed,
            "descent_rate": self.descent_rate, "terminal_speed_eq26": self.terminal_speed,
            "drogue_descent_rate": self.drogue_rate,
            "landing_distance": self.landing.distance, "landing_bearing_deg": self.landing.bearing,
            "apogee_distance": self.apogee.distance, "apogee_bearing_deg": self.apogee.bearing,
            "cd_table": [list(p) for p in self.cd_table],
            "at_max_mach": self.at_max_mach.to_dict() if self.at_max_mach else None,
            "at_max_q": self.at_max_q.to_dict() if self.at_max_q else None,
            **(self.dynamics.to_dict() if self.dynamics else {}),
            "warnings": list(self.warnings),
            "charge": ev(self.charge),
        })


@dataclass(frozen=True)
class Dynamics:
    """What the rigid flight adds: the angle of attack it reaches, the weathercocking and the pitch dynamics."""
    alpha_rail_exit: float            # rad
    alpha_max: float                  # rad, after rail exit while the airspeed is above its rail-exit value
    weathercock: float                # rad: the path's turn from the rail by burnout, + into the wind
    burnout_tilt: float               # rad: the path at burnout from the vertical
    stability: tuple                  # body.Stability at rail exit, max speed, burnout
    tumbled: str | None = None        # why the flight is not a stable one (None: it flew nose first)
    wind: dict | None = None
    alpha_max_mach: float | None = None   # the Mach (of the airspeed) where it reaches ``alpha_max``
    alpha_max_time: float | None = None   # s, when (on the flight's clock): the CG there (checks.margin_in_wind)

    def to_dict(self) -> dict:
        return {"alpha_rail_exit_deg": math.degrees(self.alpha_rail_exit),
                "alpha_max_deg": math.degrees(self.alpha_max),
                "weathercock_deg": math.degrees(self.weathercock),
                "burnout_tilt_deg": math.degrees(self.burnout_tilt),
                # the state at max speed as "at_max_speed" (``max_speed`` is the speed itself, m/s)
                "dynamic_stability": {("at_" if s.name == "max_speed" else "") + s.name: s.to_dict()
                                      for s in self.stability},
                "tumbled": self.tumbled, "wind": self.wind}


@dataclass(frozen=True)
class Samples:
    """A run's samples, joined and in time order, and what the kinematics found at each: the states are
    [x, y, z, vx, vy, vz] (the point mass's turned onto the ground by its downrange direction)."""
    t: np.ndarray
    y: np.ndarray
    speed: np.ndarray
    accel: np.ndarray | None     # None: a recovery-only flight (``assemble``)
    mach: np.ndarray
    axial: np.ndarray | None
    alpha: np.ndarray | None     # the rigid flight's angle of attack
    rho: np.ndarray | None       # None: a recovery-only flight's (``flight_of`` reads neither then: landings.py)
    sound: np.ndarray | None
    # (the highest sample's index, the max speed and Mach up to the ejection, the max Mach) when worked out for many
    # flights at once (landings.py), by the same operations; None: ``flight_of`` works them out
    peaks: tuple[int, float, float, float] | None = None


def assemble(rocket, v: Vehicle, launch: Launch, run: dict, mode, delay, cds, method, warnings,
             launch_cg, first_cds=None, after: float = 0.0, recovery_only: bool = False,
             with_cd_table: bool = True) -> Flight:
    """The Flight of a run. A point-mass run's states are [x, z, vx, vz]; a rigid run's [x, y, z, vx, vy, vz]
    with a fourth segment item [acceleration, Mach, α] per sample. ``cds``: C_D·S of the device it lands
    under once its main opens; ``first_cds``: of the one opened at the ejection when a main opens later (dual
    deploy); ``after``: the seconds from the charge to that device's opening (``ejection.first_delay``).
    ``recovery_only``: a flight only its events and recovery figures are read of (the checks' recovery flight,
    whose assessment has its own rail exit and max-Mach margins): no rail-exit state, no margins at max Mach
    and max q, no C_D table, nor their warnings, and no accelerations (a point mass's: None, their peak NaN).
    ``with_cd_table``: False leaves out its C_D table alone (a flight whose table nobody reads)."""
    ux, uz = direction(launch.angle)
    t = np.concatenate([s[0] for s in run["segments"]])
    y = np.concatenate([s[1] for s in run["segments"]], axis=1)
    descending = np.concatenate([np.full(len(s[0]), s[2]) for s in run["segments"]])
    t, keep = unique_times(t)
    y, descending = y[:, keep], descending[keep]
    if y.shape[0] == 6:      # rigid: acceleration, Mach and α recorded with each sample
        extra = np.concatenate([s[3] for s in run["segments"]], axis=1)[:, keep]
        accel, mach, alpha, axial = extra
        speed = np.sqrt(y[3] ** 2 + y[4] ** 2 + y[5] ** 2)
        # (a recovery-only flight's air is not read: ``flight_of`` reads it for the margins at max Mach and max q)
        rho, sound, _ = (None, None, None) if recovery_only else v.atmosphere.air_array(np.maximum(y[2], -500.0))
        samples = Samples(t, y, speed, accel, mach, axial, alpha, rho, sound)
    else:
        landing_cds = _landing_cds(run, cds, first_cds)
        under = landing_cds if "main" not in run else _under(run, t, cds, first_cds)
        # the drag a run's steps found at its samples (the memo's climb), NaN where it is to be worked out
        drag = np.concatenate([s[3] if len(s) > 3 else np.full(len(s[0]), np.nan) for s in run["segments"]])[keep]

        def build_up(need, q, mach, speed, nu):   # the rocket's own drag where the run did not find it
            return q[need] * v.area * v.drag.cd_array(mach[need], np.maximum(speed[need] * v.length / nu[need], 1.0))
        if recovery_only:   # the Mach its peaks are read of, the drag where the flight meets it (it may raise)
            _, mach, (rho, sound), _ = air_and_drag(v.atmosphere, y, descending, under, drag, build_up)
            accel = axial = None
        else:
            accel, mach, axial, (rho, sound) = point_kinematics(v.thrust_array(t), v.mass_array(t), v.atmosphere, y,
                                                                t, descending, under, _start(run)[0], ux, uz, drag,
                                                                build_up)
        east, north = downrange(launch)
        samples = Samples(t, on_ground(y, east, north), np.hypot(y[2], y[3]), accel, mach, axial, None, rho, sound)
    return flight_of(rocket, v, launch, run, mode, delay, cds, method, warnings, launch_cg, first_cds, after,
                     recovery_only, samples, with_cd_table)


def unique_times(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(t, return_index=True)`` of a run's sample times: each time once, in order, and the index of its
    first sample. Times already in order (a run's segments, each from where the one before it ended) are taken in
    one pass, without np.unique's sort."""
    if len(t) > 1 and (t[1:] >= t[:-1]).all():
        keep = np.flatnonzero(np.concatenate(([True], t[1:] != t[:-1])))
        return t[keep], keep
    return np.unique(t, return_index=True)


def _landing_cds(run: dict, cds, first_cds):
    """What it lands under: the main (beside the drogue) once it opens; a main that never opens (its deployment
    delay outlasts the fall, ejection.main_never_opens) leaves the first device, the drogue or nothing."""
    return cds if "main" in run or first_cds is None else first_cds


def _under(run: dict, t, cds, first_cds):
    """A dual deploy's C_D·S at the times ``t`` of its descent: the first device's (``first_cds``) from the
    ejection, the main's own (``cds``, both, less it) from its opening, in whichever order they came (a main fired
    falling through its altitude before a late drogue: solve._main_first)."""
    t_first = run["ejection"][0] if "ejection" in run else -math.inf
    return np.where(t >= t_first, first_cds, 0.0) + np.where(t >= run["main"][0], cds - first_cds, 0.0)


def on_ground(y, east, north) -> np.ndarray:
    """A point mass's states [x, z, vx, vz] as [x, y, z, vx, vy, vz]: downrange along (``east``, ``north``)."""
    out = np.empty((6, y.shape[1]))   # (filled row by row: one pass fewer over many flights' samples)
    np.multiply(y[0], east, out=out[0])
    np.multiply(y[0], north, out=out[1])
    out[2] = y[1]
    np.multiply(y[2], east, out=out[3])
    np.multiply(y[2], north, out=out[4])
    out[5] = y[3]
    return out


def rail_exit_warnings(margin: float | None, speed: float | None, assuming: str | None = None,
                       at: str = "at rail exit") -> list[str]:
    """What a flight says of its rail exit (None: not said): a margin below 0 or the rule's caliber, a speed below
    the guideline. ``assuming``: what assumes nose-first flight ("trajectory"; None: a body that turns as it will);
    ``at``: where the margin is (an upper stage's: at its ignition, fly_staged.upper_margin_warnings)."""
    said = []
    if margin is None:
        pass
    elif margin < 0:
        said.append(f"UNSTABLE: the CP is {-margin:.2f} calibers ahead of the CG {at}"
                    + (f"; this {assuming} assumes nose-first flight, which an unstable rocket will not fly"
                       if assuming else ""))
    elif margin < 1:   # (the digits that keep it below the rule it misses: sided.py)
        said.append(f"the margin {at} is only {sided(margin, 1.0, 2, 'at_least')} calibers (rule: 1)")
    if speed is not None and speed < RAIL_SPEED_GUIDELINE:
        said.append(f"rail-exit speed {sided(speed, RAIL_SPEED_GUIDELINE, 1, 'at_least')} m/s is below the "
                    f"{RAIL_SPEED_GUIDELINE:g} m/s guideline: use a "
                    "longer rail or a motor with more initial thrust")
    return said


def flight_of(rocket, v: Vehicle, launch: Launch, run: dict, mode, delay, cds, method, warnings, launch_cg,
              first_cds, after: float, recovery_only: bool, samples: Samples, with_cd_table: bool = True) -> Flight:
    """``assemble``'s Flight from the run's ``samples``: its events, peaks, delays and warnings."""
    if mode == "charge":   # a main alone deployed at the motor's charge: its altitude is not what it waited for
        rocket = charged_main(rocket)
    ux, uz = direction(launch.angle)
    t, y, speed, accel, mach, alpha = samples.t, samples.y, samples.speed, samples.accel, samples.mach, samples.alpha
    landing_cds = _landing_cds(run, cds, first_cds)
    t_exit = _start(run)[0]
    east, north = downrange(launch)

    def event(name, wind=None):
        """The run's event ``name``; ``wind``: (z, t) → the wind velocity the flight flew in there, its ``air``
        (speed through the air) worked out against it (None: left None)."""
        if name not in run or run[name] is None:
            return None
        te, ye = run[name]
        if len(ye) == 4:     # the point mass: downrange along the rail's lean (in plain floats, the same numbers)
            x, z, vx, vz = ye.tolist() if isinstance(ye, np.ndarray) else map(float, ye)
            speed = math.hypot(vx, vz)   # (flown in still air: its airspeed)
            return Event(name, float(te), x * east, z, speed, x * north, vz, None if wind is None else speed)
        air = None
        if wind is not None:
            gx, gy, gz = wind(float(ye[2]), float(te))
            air = float(math.sqrt((ye[3] - gx) ** 2 + (ye[4] - gy) ** 2 + (ye[5] - gz) ** 2))
        return Event(name, float(te), float(ye[0]), float(ye[2]), float(math.sqrt(ye[3]**2 + ye[4]**2 + ye[5]**2)),
                     float(ye[1]), float(ye[5]), air)

    apogee = event("apogee")
    if apogee is None:   # landed before turning over (e.g. a flat trajectory): the highest sample
        i = int(np.argmax(y[2])) if samples.peaks is None else samples.peaks[0]
        apogee = Event("apogee", float(t[i]), float(y[0, i]), float(y[2, i]), float(speed[i]), float(y[1, i]))
    burnout, landing = event("burnout"), event("landing")
    # a rigid flight's openings through the wind it flew there (rigid.py): the ejection ends the flight in the wind
    # as it is, gusts and all; a main opens in the descent, which drifts in the mean wind (body.descent_of)
    wind = launch.wind
    ejection, main = event("ejection", wind.at), event("main", lambda z, t: wind.mean(z))
    flown_in = wind if method == "rigid" else None   # (a point mass is flown in still air)
    high = main_set_above(rocket, apogee) if main is not None else None
    if high is not None:
        warnings.append(high)
    if (never := main_never_opens(rocket, ejection, main)) is not None:
        warnings.append(never)
    coast_apogee = event("coast_apogee") or apogee   # the ballistic peak, had nothing deployed
    # the charge's delay that opens the device at apogee (it opens ``after`` s after the charge)
    ideal = coast_apogee.time - v.burn_time - (after if mode in ("delay", "charge") else 0.0)
    best = flyable_delay(rocket, ideal)
    rho_ground = launch.atmosphere.fast(0.0)[0]
    m_end = v.mass(landing.time)
    terminal = terminal_speed(m_end * G0, landing_cds, rho_ground) if landing_cds > 0 and mode != "none" else None
    deployment = ejection.airspeed if ejection else None   # what loads the canopy: its speed through the air

    rail = None
    if "rail_exit" in run and launch.rail_length > 0 and not recovery_only:
        te, ye = run["rail_exit"]
        if len(ye) == 6:   # along the rail: (distance across, height, speed across, vertical speed)
            ye = (math.hypot(ye[0], ye[1]), ye[2], math.hypot(ye[3], ye[4]), ye[5])
        rail = rail_exit_state(rocket, v, te, ye, uz, launch_cg)
        warnings += rail_exit_warnings(rail.margin_calibers, rail.speed, None if alpha is not None else "trajectory")
    if ejection is not None:
        error = ejection.time - coast_apogee.time
        if abs(error) > 1.0 and mode != "charge":   # (a live charge's: checks.live_charge says it)
            when = "before" if error < 0 else "after"
            warnings.append(f"ejection {abs(error):.1f} s {when} apogee ({ideal_said(ideal)}"
                            + (f", best offered {best_said(rocket.motor.motor, best)})" if best is not None else ")"))
        first = cds if first_cds is None else first_cds
        if deployment is not None and deployment > DEPLOYMENT_SPEED_WARNING and first > 0:
            first = "drogue" if first_cds is not None and rocket.drogue is not None else "recovery"   # (dual deploy)
            warnings.append(f"{first} deploys at {deployment:.0f} m/s{through_air(flown_in)}: risk of a torn canopy "
                            "or zippered tube" + opening_no_go_mark(deployment, rocket.drogue or rocket.recovery))
        if main is not None and main.airspeed > DEPLOYMENT_SPEED_WARNING:
            warnings.append(f"the main opens at {main.airspeed:.0f} m/s{through_air(flown_in)}: risk of a torn "
                            "canopy or zippered tube" + opening_no_go_mark(main.airspeed, rocket.recovery))
    else:
        unfired = unfired_main(rocket, None, y[2], speed) if mode == "none" else None   # its altimeter still fires
        warnings.append(f"no ejection before landing: the rocket hits the ground at {landing.speed:.0f} m/s"
                        if unfired is None else
                        f"the drogue never deploys: the rocket falls unslowed and the altimeter fires the main at "
                        f"{unfired[0]:.0f} m at about {unfired[1]:.0f} m/s, risking a torn canopy or zippered tube "
                        f"(flown with neither, it hits the ground at {landing.speed:.0f} m/s)")
    if samples.peaks is None or accel is not None:
        # the samples up to the ejection (or the landing): a leading run of them, the samples in time order
        ascent = slice(0, int(np.searchsorted(t, ejection.time if ejection else landing.time, side="right")))
        max_mach, fastest, max_speed = float(mach[ascent].max()), float(mach.max()), float(speed[ascent].max())
        # the climb: to the ballistic apogee (a late ejection's fall before it is no part of it, nor its margins)
        climb = slice(0, min(ascent.stop, int(np.searchsorted(t, coast_apogee.time, side="right"))))
        climb_speed, climb_mach = float(speed[climb].max()), float(mach[climb].max())
        fall = None
        if max_speed > climb_speed:   # the fall to a late ejection outruns the climb
            k = climb.stop + int(np.argmax(speed[climb.stop:ascent.stop]))
            fall = Event("fall", float(t[k]), float(y[0, k]), float(y[2, k]), float(speed[k]), float(y[1, k]),
                         float(y[5, k]))
    else:   # a recovery-only flight's (no accelerations, no margins: nothing else reads ``ascent``)
        ascent = climb = fall = None
        _, max_speed, max_mach, fastest = samples.peaks
        climb_speed, climb_mach = max_speed, max_mach
    if fastest > drag_mod.MAX_MACH:   # (the climb within the range: only its descent passes it)
        raise TooFast(too_fast(fastest, max_mach if max_mach <= drag_mod.MAX_MACH else None, rocket))
    if max_mach > drag_mod.MACH_LIMIT:
        warnings.append(f"max Mach {max_mach:.2f}: above Mach {drag_mod.MACH_LIMIT} the drag follows OpenRocket's "
                        "transonic and supersonic build-up and the CP Barrowman's supersonic fin theory, less "
                        "certain than the subsonic methods (most of all between Mach 0.9 and 1.5)")
    at_mach = at_q = None
    free = None   # the climb before ejection, the rail too: the CP at its Mach (a motor burnt out on the rail is
    # fastest there: a 1/4A3T off a 10 m rail read max q at the 0.69 s exit, 14.8 m/s, for 20 m/s at its burnout)
    if not recovery_only:
        free = np.zeros(len(t), dtype=bool)
        free[climb] = True
    if free is not None and free.any():
        airspeed = mach * samples.sound    # the rigid flight's through the wind; the point mass's own speed
        q = 0.5 * samples.rho * airspeed**2
        try:
            at_mach, at_q = peaks(rocket, t[free], mach[free], airspeed[free], y[2][free], q[free], launch_cg, v.parts)
        except ValueError as exc:   # the CP at that Mach is outside what the method covers for this rocket
            warnings.append(f"no margin at max Mach {max_mach:.2f}: {exc}")
        else:
            warnings += [line for ok, line in map(margin_check, (at_mach, at_q)) if not ok]
            warnings += [w for p in ((at_mach,) if at_q.time == at_mach.time else (at_mach, at_q))
                         if (w := edge_bound_line(rocket, p)) is not None]
    cd_table = ()
    if not recovery_only and with_cd_table:
        top = min(drag_mod.MAX_MACH, max(0.8, math.ceil(max_mach * 10.0) / 10.0))
        machs = np.round(np.arange(0.0, top + 1e-9, 0.1), 2)
        _, a0, nu0 = launch.atmosphere.fast(0.0)
        cd_table = tuple(drag_table(v.drag, machs, a0, nu0))
    alone = mode == "apogee" and main_alone(rocket) and ejection is not None and rocket.motor is not None
    return Flight(method=method, t=t, x=y[0], z=y[2], vx=y[3], vz=y[5], acceleration=accel, mach=mach,
                  phases=_phases(t_exit, v.burn_time, ejection, landing),
                  rail_exit=rail, burnout=burnout, apogee=apogee, ejection=ejection, landing=landing,
                  max_speed=max_speed, max_mach=max_mach, ascent_max_speed=climb_speed, ascent_max_mach=climb_mach,
                  fall=fall,
                  max_acceleration=math.nan if accel is None else float(accel[ascent].max()),
                  delay=delay if mode in ("delay", "charge") else None, charge_first=mode == "charge",
                  charge_lead=after,
                  ideal_delay=ideal, best_delay=best, deployment_speed=deployment,
                  descent_rate=abs(landing.speed if method == "memo" else float(y[5, -1])),
                  terminal_speed=terminal, cd_table=cd_table,
                  coast_apogee=coast_apogee, at_max_mach=at_mach, at_max_q=at_q, y=y[1], vy=y[4],
                  alpha=alpha, axial_acceleration=samples.axial, warnings=tuple(dict.fromkeys(warnings)),
                  main_deployment=main, drogue_rate=abs(float(run["main"][1][-1])) if main is not None else None,
                  wind=flown_in, opens_nothing=alone, charge_at=burnout.time + rocket.motor.delay
                  if alone and burnout is not None and rocket.motor.delay is not None and not rocket.upper_motors
                  else None)


def opening_no_go_mark(speed: float, device) -> str:
    """fly's mark on a parachute among ``device``'s (a Recovery) opening past DEPLOYMENT_SPEED_NO_GO, analyze's no-go
    for any rocket ("": none)."""
    canopy = device is not None and "parachute" in [device.kind] + [d.kind for d in device.together]
    return " (analyze: no-go)" if canopy and speed > DEPLOYMENT_SPEED_NO_GO else ""


def through_air(wind: Wind | None) -> str:
    """" through the air" after an opening's speed in a flight flown in ``wind`` (``Flight.wind``), where that is
    not its speed over the ground; nothing in still air (the two are one)."""
    return " through the air" if wind is not None and not wind.calm else ""


def _start(run: dict):
    """Where free flight began: the rail exit, or the given start of a flight from a state (an upper stage)."""
    return run["rail_exit"] if "rail_exit" in run else run["start"]


def downrange(launch: Launch) -> tuple[float, float]:
    """(east, north) components of the point mass's downrange direction: the rail's lean."""
    b = math.radians(launch.rail_bearing)
    return math.sin(b), math.cos(b)


def air_and_drag(atmosphere, y, descending, cds, drag, build_up) -> tuple:
    """(speed, Mach, (density, speed of sound), drag N) at every sample of a point-mass run (``point_kinematics``'s
    arguments; ``cds`` may be one per sample: landings.py, many flights' samples at once)."""
    speed = np.hypot(y[2], y[3])
    rho, a, temperature = atmosphere.air_array(np.maximum(y[1], -500.0))
    q = 0.5 * rho * speed**2
    mach = speed / a
    d = np.where(descending & (cds > 0), q * cds, drag)     # under a canopy its C_D·S drags, not the rocket
    need = np.isnan(d)
    nu = np.full(len(d), np.nan)   # the kinematic viscosity where the build-up asks it (``fast_array``'s there)
    nu[need] = kinematic_viscosity(temperature[need], rho[need])
    d[need] = build_up(need, q, mach, speed, nu)
    return speed, mach, (rho, a), d


def point_kinematics(f, m, atmosphere, y, t, descending, cds, t_exit, ux, uz, drag, build_up):
    """Kinematic acceleration (magnitude, and signed along the path: the nose follows it), Mach and the air
    (density, speed of sound) at every sample of a point-mass run, from its force model (vectorised): ``f``
    and ``m`` the thrust and mass at each sample; ``drag``: the drag where the run's steps found it already, N
    (NaN elsewhere), ``build_up(need, q, mach, speed, nu)`` the rocket's own drag at the samples ``need``."""
    speed, mach, (rho, a), d = air_and_drag(atmosphere, y, descending, cds, drag, build_up)
    k = (f - d) / m
    moving = speed > 1e-9
    ux_s = np.where(moving, y[2] / np.where(moving, speed, 1.0), ux)
    uz_s = np.where(moving, y[3] / np.where(moving, speed, 1.0), uz)
    accel = np.hypot(k * ux_s, k * uz_s - G0)
    axial = k - G0 * uz_s                  # memo eq. 28: dV/dt = (T − D)/m − g sin θ
    on_rail = t < t_exit
    along = k - G0 * uz
    accel = np.where(on_rail, np.where(speed <= 0, np.maximum(along, 0.0), np.abs(along)), accel)
    axial = np.where(on_rail, np.where(speed <= 0, np.maximum(along, 0.0), along), axial)
    accel = np.where(~on_rail & ~moving & (f <= 0), G0, accel)
    return accel, mach, axial, (rho, a)


def drag_table(model, machs, speed_of_sound: float, kinematic_viscosity: float):
    """(Mach, C_D) rows of a drag model at the given Machs (Mach 0 left out: no flow, no meaningful C_D)."""
    return model.table(machs[1:] if machs[0] == 0 else machs, kinematic_viscosity, speed_of_sound)


def _phases(t_exit, t_burn, ejection, landing):
    """(name, start, end) of the rail, powered, coast and descent phases that last."""
    marks = [("rail", 0.0, t_exit), ("powered", t_exit, max(t_exit, t_burn))]
    end_coast = ejection.time if ejection else landing.time
    marks.append(("coast", max(t_exit, t_burn), end_coast))
    if ejection:
        marks.append(("descent", ejection.time, landing.time))
    return tuple(m for m in marks if m[2] > m[1])
