"""The launch rail: the launch conditions, the rail phase by a scipy-free RK4 and the state at rail exit.

On the rail the rocket is guided: only the along-rail component of the forces acts (``angle`` from the
vertical), and it sits on the pad until the thrust exceeds its weight. ``windtunnel analyze`` imports only
this (through ``add_rail_exit``), never scipy.
"""
from __future__ import annotations

import math
from dataclasses import InitVar, dataclass
from functools import lru_cache

import numpy as np

from .. import kept, mass
from ..aero.barrowman import barrowman_cp
from ..model import Rocket
from .atmosphere import G0, Atmosphere
from .vehicle import DIVERGED, Vehicle, direction, diverged, rail_rhs, rail_short, rail_unguided, rk4_step, \
    vehicle_of
from .wind import CALM, Wind

RAIL_SPEED_GUIDELINE = 15.0   # m/s; RockSim warns below 13.4 m/s (44 ft/s), about 15 m/s is the common rule


@kept.hash_kept
@dataclass(frozen=True)
class Launch:
    """Where and how the rocket leaves: rail length (m), ``angle`` from the vertical in **radians** (as every angle
    inside; ``angle_deg``: the same in degrees, as the design's ``rail_angle`` and --angle, in its place), the air,
    the wind.

    ``bearing``: the direction the rail leans towards, degrees clockwise from north (a compass bearing, as
    ``Wind.from_bearing``); None leans it into the wind (the range's practice, and OpenRocket's "launch into the
    wind"), or east in still air. ``Launch(angle_deg=5) == Launch(angle=math.radians(5))``.
    """
    rail_length: float = 1.0
    angle: float = 0.0
    atmosphere: Atmosphere = Atmosphere()
    wind: Wind = CALM
    bearing: float | None = None
    angle_deg: InitVar[float | None] = None   # not kept: the Launch holds its angle once, in radians

    def __post_init__(self, angle_deg):
        if angle_deg is None:
            return
        from ..api_args import real
        from ..errors import InputError
        if self.angle != 0.0:   # both given: which one is meant?
            raise InputError("", "launch.angle_deg", "give the tilt once: angle (radians) or angle_deg (degrees)")
        object.__setattr__(self, "angle", math.radians(real(angle_deg, "launch.angle_deg", "degrees")))

    @classmethod
    def from_conditions(cls, c: dict) -> "Launch":
        """The launch of a design's ``[launch]`` conditions (``inputs.design.launch_conditions``: SI, angles in
        degrees), with the defaults for what they leave out: a 1 m rail, vertical, still air, sea level."""
        from .wind import REFERENCE_HEIGHT
        wind = Wind(speed=c.get("wind", 0.0), from_bearing=c.get("wind_from", 270.0),
                    profile=c.get("wind_profile", "power"), reference_height=c.get("wind_height", REFERENCE_HEIGHT),
                    turbulence=c.get("turbulence", 0.0), seed=c.get("seed", 1))
        # a calm day's wind_from given (--wind 0 --wind-from NW) still names where the rail leans: dropped, a
        # launcher the conditions lean north-west leaned east, the still-air default
        bearing = c.get("rail_bearing", c.get("wind_from") if wind.calm else None)
        return cls(rail_length=c.get("rail_length", 1.0), angle=math.radians(c.get("rail_angle", 0.0)),
                   atmosphere=site_air(c), wind=wind, bearing=bearing)

    @property
    def rail_bearing(self) -> float:
        if self.bearing is not None:
            return self.bearing
        return 90.0 if self.wind.calm else self.wind.from_bearing % 360.0

    def rail_direction(self) -> tuple[float, float, float]:
        """Unit vector (east, north, up) along the rail."""
        b = math.radians(self.rail_bearing)
        h = math.sin(self.angle)
        return h * math.sin(b), h * math.cos(b), math.cos(self.angle)


def site_air(c: dict) -> Atmosphere:
    """The air of launch conditions ``c`` (as ``Launch.from_conditions``): ``site_altitude`` m above sea level,
    ``temperature`` °C at the ground (absent: the standard day there)."""
    temperature = c.get("temperature")
    return Atmosphere.at_site(c.get("site_altitude", 0.0), None if temperature is None else temperature + 273.15)


def site_dict(atmosphere: Atmosphere) -> dict:
    """The site's JSON keys (docs/json.md), as ``fly --json`` gives them in its conditions."""
    return {"site_altitude": atmosphere.site_altitude, "ground_temperature_c": _ground_celsius(atmosphere)}


@lru_cache(maxsize=64)   # by value (a frozen Atmosphere): every variant of a sweep asks it of the same air
def _ground_celsius(atmosphere: Atmosphere) -> float:
    return atmosphere.state(0.0).temperature - 273.15


def air_of(site: dict | None) -> Atmosphere:
    """The air of a ``site_dict`` (an analysis's extras["site"]; None: the standard day at sea level)."""
    site = site or {}
    return site_air({"site_altitude": site.get("site_altitude", 0.0), "temperature": site.get("ground_temperature_c")})


def launch_in(rail_length: float, vehicle: Vehicle | None) -> Launch:
    """The still-air launch from a ``rail_length`` rail in ``vehicle``'s air (the standard air without one):
    the checks' flights share the vehicle, so their air is the one it was made for."""
    if vehicle is None:
        return _still_launch(rail_length, Atmosphere())
    # kept on the vehicle by the rail's length (an assessment asks it of its vehicle a few times; the cache below
    # hashes the air, a dataclass, each time)
    try:
        return vehicle.kept[("still launch", rail_length)]
    except KeyError:
        found = vehicle.kept[("still launch", rail_length)] = _still_launch(rail_length, vehicle.atmosphere)
        return found


@lru_cache(maxsize=64)   # by value (a frozen Launch of frozen air): every variant of a sweep asks the same
def _still_launch(rail_length: float, atmosphere: Atmosphere) -> Launch:
    return Launch(rail_length=rail_length, atmosphere=atmosphere)


@dataclass(frozen=True, init=False)
class RailExit:
    time: float
    speed: float
    acceleration: float
    mach: float
    mass: float
    cg: float
    cp: float
    margin_calibers: float

    def __init__(self, time: float, speed: float, acceleration: float, mach: float, mass: float, cg: float,
                 cp: float, margin_calibers: float):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: a sweep's every variant
        # makes one)
        self.__dict__.update(time=time, speed=speed, acceleration=acceleration, mach=mach, mass=mass, cg=cg, cp=cp,
                             margin_calibers=margin_calibers)

    @property
    def guideline_ok(self) -> bool:
        return self.speed >= RAIL_SPEED_GUIDELINE

    def to_dict(self) -> dict:
        """Plain numbers (``plain.plain`` of them: numpy scalars as Python's), each of which is one."""
        out = {"time": self.time, "speed": self.speed, "acceleration": self.acceleration, "mach": self.mach,
               "mass": self.mass, "cg": self.cg, "cp": self.cp, "margin_cal": self.margin_calibers,
               "guideline_speed": RAIL_SPEED_GUIDELINE, "guideline_ok": self.guideline_ok}
        return {k: v.tolist() if hasattr(v, "tolist") else v for k, v in out.items()}


def rail_exit(rocket: Rocket, launch: Launch = Launch(), drag=None, launch_cg: float | None = None,
              vehicle: Vehicle | None = None) -> RailExit | None:
    """The state where the rocket leaves the rail and its static margin there (None: it never leaves).

    ``launch_cg`` replaces the computed launch CG with a measured one; the CG then moves as ``mass.measured_cg``.
    ``vehicle``: the rocket's ``Vehicle`` in ``launch``'s air, shared with the assessment's other flights.
    """
    if rocket.motor is None:
        return None
    v = vehicle or vehicle_of(rocket, launch.atmosphere, drag)
    state = rail_phase(v, launch)
    if state is None:
        return None
    # kept on the vehicle with the rocket it is of (by identity): a sweep chunk's pass asks it first (its CG for the
    # envelope, envelope_chunk.py), the assessment after
    key = ("rail exit", *rail_key(v, launch)[1:], launch_cg)
    found = v.kept.get(key)
    if found is not None and found[0] is rocket:
        return found[1]
    exit_state = rail_exit_state(rocket, v, state[0], state[1], direction(launch.angle)[1], launch_cg)
    v.kept[key] = (rocket, exit_state)
    return exit_state


def rail_phase(v: Vehicle, launch: Launch):
    """``_rail_rk4`` from ``launch``'s rail (exit time, state [x, z, vx, vz]; None: it never leaves), kept on
    the vehicle: the rail exit and the max-Mach flight of one assessment share it."""
    if v.atmosphere != launch.atmosphere:
        raise ValueError("the vehicle was made for other air than the launch's")
    key = rail_key(v, launch)
    try:   # (read first, as kept.on reads it: a sweep's every variant asks it five times)
        return v.kept[key]
    except KeyError:
        found = v.kept[key] = _rail_rk4(v, *key[1:])
        return found


def rail_key(v: Vehicle, launch: Launch) -> tuple:
    """What the rail phase depends on besides the vehicle: ("rail", travel, ux, uz), its key in ``Vehicle.kept``
    (itself kept there by the rail's length and angle: one assessment's flights ask it a few times)."""
    asked = ("rail key", launch.rail_length, launch.angle)
    try:   # (read first, as kept.on reads it: a sweep's every variant asks it some eleven times)
        return v.kept[asked]
    except KeyError:
        found = v.kept[asked] = ("rail", v.rail_travel(launch.rail_length), *direction(launch.angle))
        return found


# s: RK4 steps on the rail, between the thrust curve's points. Against 1e-4 s on the bundled examples the exit
# speed differs by at most 1.2e-5 and the exit time by 2.2e-5 s (1e-3 s: 2.8e-6), at a fifth of the cost.
RAIL_RK4_STEP = 5e-3


def _rail_rk4(v: Vehicle, length: float, ux: float, uz: float, h_max: float = RAIL_RK4_STEP):
    """The rail phase alone by classical RK4 on a grid that steps through every thrust-curve point (``_steps``).

    ``analyze`` uses this to avoid importing scipy (a quarter of a second). The tests check it against the
    solve_ivp flight.
    Returns (exit time, state [x, z, vx, vz]) or None if the rocket never leaves the rail; a ValueError if
    the fixed step diverges (a drag far beyond the weight).
    """
    rhs = rail_rhs(v, ux, uz)

    def rk4(t, y, h):
        return rk4_step(rhs, t, y, h)

    if length <= 0:
        return 0.0, np.zeros(4)
    if not v.can_lift(uz):
        return None
    y = [0.0, 0.0, 0.0, 0.0]
    for t, h in _steps(v.times, v.burn_time + 5.0, h_max):
        try:
            y1 = rk4(t, y, h)
        except (ZeroDivisionError, OverflowError):   # the state ran out of the atmosphere: diverged
            raise ValueError(DIVERGED) from None
        if diverged(y1):
            raise ValueError(DIVERGED)
        if y1[0] * ux + y1[1] * uz >= length:
            # Secant on the step size for the exact exit (the distance is smooth within the step).
            lo, hi, s_lo, s_hi = 0.0, h, y[0] * ux + y[1] * uz - length, y1[0] * ux + y1[1] * uz - length
            for _ in range(30):
                mid = lo + (hi - lo) * s_lo / (s_lo - s_hi) if s_hi != s_lo else 0.5 * (lo + hi)
                ym = rk4(t, y, mid)
                s_mid = ym[0] * ux + ym[1] * uz - length
                if abs(s_mid) < 1e-12 * max(length, 1.0):
                    break
                if s_mid < 0:
                    lo, s_lo = mid, s_mid
                else:
                    hi, s_hi = mid, s_mid
            return t + mid, np.array(ym)
        y = y1
        if t + h > v.burn_time and y[2] * ux + y[3] * uz <= 0:
            return None     # burned out on the rail and stopped
    return None


def rail_track(v: Vehicle, launch: Launch, until: float) -> tuple[list[float], list[list[float]]]:
    """(times, states [x, z, vx, vz]) on the rail from ignition to ``until`` s (before its exit), on
    ``_rail_rk4``'s grid through the thrust curve's points: a motor burnt out on the rail is fastest there."""
    _, _, ux, uz = rail_key(v, launch)
    rhs = rail_rhs(v, ux, uz)
    y = [0.0, 0.0, 0.0, 0.0]
    ts, ys = [0.0], [y]
    for t, h in _steps(v.times, until, RAIL_RK4_STEP):
        y = [float(c) for c in rk4_step(rhs, t, y, h)]
        ts.append(t + h)
        ys.append(y)
    return ts, ys


def _steps(times, end: float, h_max: float):
    """(t, h) of each RK4 step from 0 to ``end`` s, on a grid that steps through every thrust-curve point of
    ``times`` before it (between them the forces are smooth, so RK4 keeps its 4th order), none longer than h_max."""
    t = 0.0
    for knot in [tk for tk in times if 0 < tk < end] + [end]:
        n = max(1, math.ceil((knot - t) / h_max))
        h = (knot - t) / n
        for _ in range(n):
            yield t, h
            t += h


def exit_mach(rocket: Rocket, launch: Launch, vehicle: Vehicle) -> float | None:
    """The Mach at rail exit, as ``rail_exit_state`` takes it (for a sweep chunk to work Barrowman's CP there out
    ahead, barrowman.keep_cps); None: no motor, or it never leaves the rail (or diverges on it)."""
    if rocket.motor is None:
        return None
    try:
        state = rail_phase(vehicle, launch)
    except ValueError:
        return None
    if state is None:
        return None
    y = state[1]
    return _drag_at(vehicle, math.hypot(y[2], y[3]), y[1])[1]


def _drag_at(v: Vehicle, speed: float, z) -> tuple[float, float]:
    """``v.drag_force(speed, z, False)``, kept on the vehicle: a sweep chunk asks the rail exit's Mach ahead
    (``exit_mach``), its assessment the drag there (``rail_exit_state``)."""
    key = ("drag at", speed, z)
    try:
        return v.kept[key]
    except KeyError:
        found = v.kept[key] = v.drag_force(speed, z, False)
        return found


def rail_exit_state(rocket: Rocket, v: Vehicle, t: float, y, uz: float, launch_cg: float | None) -> RailExit:
    """Speed, acceleration along the rail (``uz`` its vertical component), mass and margin at exit time ``t``."""
    speed = math.hypot(y[2], y[3])
    d, mach = _drag_at(v, speed, y[1])
    m = v.mass(t)
    accel = (v.thrust(t) - d) / m - G0 * uz
    total, cg = mass.mass_and_cg(rocket, t, v.parts)
    if launch_cg is not None:
        cg = mass.measured_cg(launch_cg, mass.at_time(rocket, None, v.parts), total, cg)
    cp = barrowman_cp(rocket, mach)
    return RailExit(time=t, speed=speed, acceleration=accel, mach=mach, mass=m, cg=cg, cp=cp,
                    margin_calibers=(cp - cg) / rocket.reference_diameter)


def add_rail_exit(analysis, rail_length: float = 1.0, launch_cg: float | None = None,
                  vehicle: Vehicle | None = None) -> RailExit | None:
    """Attach the rail-exit state to an ``Analysis`` (extras["rail_exit"] and a summary line); return it.

    Used by ``checks.assess`` when the design names a motor: the margin where the rocket is slowest. The
    line states the numbers only; the judgement of each is a check. ``vehicle``: as for ``rail_exit``.
    """
    return rail_exit_into(analysis.extras, analysis.rocket, rail_length, launch_cg, vehicle)


def rail_words(rail_length: float, typed: str | None = None) -> str:
    """The rail as said beside its rail exit: "0.914 m", or as typed with its SI value, "3 ft = 0.914 m" (a
    --rail "3 ft" showed as 0.914 m here and 914.4 mm on the sign-off, "3 ft" nowhere)."""
    si = f"{rail_length:.3g} m"
    typed = (typed or "").strip()
    return f"{typed} = {si}" if typed and typed.replace(" ", "") != si.replace(" ", "") else si


def rail_exit_into(extras: dict, rocket: Rocket, rail_length: float = 1.0, launch_cg: float | None = None,
                   vehicle: Vehicle | None = None, rail_text: str | None = None, summary: bool = True
                   ) -> RailExit | None:
    """``add_rail_exit`` into an analysis's ``extras`` (``checks.assess`` makes the analysis it goes in after);
    ``rail_text``: the rail as the user typed it (--rail), said with its SI value; ``summary``: its summary line
    too (a report's: a sweep's row reads none)."""
    if rocket.motor is None:
        return None
    launch = launch_in(rail_length, vehicle)
    state = rail_exit(rocket, launch, launch_cg=launch_cg, vehicle=vehicle)
    extras["site"] = site_dict(launch.atmosphere)   # the air the checks' flights fly in
    lines = extras.setdefault("summary_lines", []) if summary else []
    if state is None:
        extras["rail_exit"] = None
        lines.append(f"rail exit ({rail_words(rail_length, rail_text)} rail): the rocket never leaves it (thrust below "
                     "weight)")
        return None
    extras["rail_exit"] = {"rail_length": rail_length, **({"rail_text": rail_text} if rail_text else {}),
                           **state.to_dict()}
    if not summary:
        return state
    from ..sided import sided
    from ..stability import margin_text
    margin = "" if rocket.incomplete else f", margin {margin_text(state.margin_calibers)} cal"   # none unassessed
    short = rail_short(rocket, rail_length) or rail_unguided(rocket, rail_length)   # (a guide's, or none)
    speed = sided(state.speed, RAIL_SPEED_GUIDELINE, 1, "at_least")   # (14.998 is no "15.0" beside "≥ 15")
    lines.append(f"rail exit ({rail_words(rail_length, rail_text)} rail): {speed} m/s at {state.time:.2f} s{margin}"
                 + (f"; {short}" if short else ""))
    return state


def lighter_rail_exit(rocket: Rocket, launch: Launch, shed: float) -> tuple[float, float] | None:
    """(time s, speed m/s) at rail exit of ``rocket`` flown ``shed`` kg lighter, in ``launch``'s air: its bare
    masses read in another unit (plausibility.mass_unit_slip's reading, whether it departs as the guideline asks).
    None: it never leaves the rail even so."""
    from .vehicle import Vehicle, structure_mass
    base = vehicle_of(rocket, launch.atmosphere)
    v = Vehicle(rocket, base.drag, launch.atmosphere, structure_mass(rocket) - shed)
    try:
        state = _rail_rk4(v, v.rail_travel(launch.rail_length), *direction(launch.angle))
    except ValueError:
        return None
    return None if state is None else (state[0], math.hypot(state[1][2], state[1][3]))
