"""The flight: launch rail, powered flight, coast, ejection, recovery descent and landing, in two dimensions.

The equations are the memo's general equations of motion (eqs. 28–35) for a point mass that keeps its
nose along its path (zero angle of attack, as the memo assumes):

    along the path   dV/dt = (T − D)/m − g sin θ                    (memo eq. 28, with m = W/g)
    across it        dθ/dt = −g cos θ / V                           (memo eq. 34; θ from the horizontal)
    mass             m(t) from the motor curve, propellant burned in proportion to impulse (memo eqs. 32–33)

``solve_ivp`` integrates them in their Cartesian form (the same two components of Newton's law, written for
the velocity vector), which stays regular where V → 0 at the top of a vertical flight; events find the rail
exit, apogee and landing. ``method="memo"`` steps the memo's own recipe, eqs. 29–35, with a fixed Δt.

On the rail the rocket is guided: only the along-rail component of the forces acts (``angle`` from the
vertical), and it sits on the pad until the thrust exceeds its weight. After ejection the recovery device's
drag D_p = C_Dp ½ρV² S_p (memo eq. 25) replaces the rocket's, so the descent settles at memo eq. 26's
terminal speed. Gravity is the standard 9.80665 m/s² everywhere and the Earth flat (memo: curvature is
negligible for model rockets); the air is still (no wind).
"""
from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass, field

import numpy as np

from ..model import Rocket
from . import drag as drag_mod
from .atmosphere import G0, Atmosphere

RAIL_SPEED_GUIDELINE = 15.0   # m/s; RockSim warns below 13.4 m/s (44 ft/s), about 15 m/s is the common rule
DEPLOYMENT_SPEED_WARNING = 25.0  # m/s; a parachute opened faster than this risks a zipper or a torn canopy
MAX_DESCENT = 3600.0          # s: give up on a descent that has not landed in an hour
ATOL = (1e-6, 1e-6, 1e-7, 1e-7)   # m, m, m/s, m/s


@dataclass(frozen=True)
class Launch:
    """Where and how the rocket leaves: rail length (m), angle from the vertical (rad), the air."""
    rail_length: float = 1.0
    angle: float = 0.0
    atmosphere: Atmosphere = Atmosphere()


@dataclass(frozen=True)
class Event:
    name: str
    time: float
    x: float          # horizontal distance downrange, m
    altitude: float   # above the launch site, m
    speed: float


@dataclass(frozen=True)
class RailExit:
    time: float
    speed: float
    acceleration: float
    mach: float
    mass: float
    cg: float
    cp: float
    margin_calibers: float

    @property
    def guideline_ok(self) -> bool:
        return self.speed >= RAIL_SPEED_GUIDELINE

    def to_dict(self) -> dict:
        return {"time": self.time, "speed": self.speed, "acceleration": self.acceleration, "mach": self.mach,
                "mass": self.mass, "cg": self.cg, "cp": self.cp, "margin_calibers": self.margin_calibers,
                "guideline_speed": RAIL_SPEED_GUIDELINE, "guideline_ok": self.guideline_ok}


@dataclass(frozen=True)
class Flight:
    method: str
    t: np.ndarray
    x: np.ndarray
    z: np.ndarray
    vx: np.ndarray
    vz: np.ndarray
    acceleration: np.ndarray     # magnitude of the kinematic acceleration dv/dt, m/s²
    mach: np.ndarray
    phases: tuple[tuple[str, float, float], ...]   # (name, start, end)
    rail_exit: RailExit | None
    burnout: Event
    apogee: Event
    ejection: Event | None
    landing: Event
    max_speed: float
    max_mach: float
    max_acceleration: float      # during the ascent (up to ejection), m/s²
    delay: float | None          # the ejection delay flown, s after burnout
    ideal_delay: float           # apogee time − burnout time
    best_delay: float | None     # the motor's offered delay closest to the ideal one
    deployment_speed: float | None
    descent_rate: float          # vertical speed at landing, m/s
    terminal_speed: float | None  # memo eq. 26 at the landing site's density
    cd_table: tuple[tuple[float, float], ...]
    coast_apogee: Event | None = None    # the ballistic apogee: where the climb peaks with nothing deployed
    warnings: tuple[str, ...] = ()
    extras: dict = field(default_factory=dict)

    @property
    def speed(self) -> np.ndarray:
        return np.hypot(self.vx, self.vz)

    @property
    def ejection_error(self) -> float | None:
        """Ejection time minus the ballistic apogee time: + late (falling), − early (still climbing)."""
        peak = self.coast_apogee or self.apogee
        return None if self.ejection is None else self.ejection.time - peak.time

    def summary(self) -> dict:
        def ev(e):
            return None if e is None else {"time": e.time, "x": e.x, "altitude": e.altitude, "speed": e.speed}
        return {
            "method": self.method,
            "rail_exit": self.rail_exit.to_dict() if self.rail_exit else None,
            "burnout": ev(self.burnout), "apogee": ev(self.apogee), "ballistic_apogee": ev(self.coast_apogee),
            "ejection": ev(self.ejection),
            "landing": ev(self.landing),
            "max_speed": self.max_speed, "max_mach": self.max_mach, "max_acceleration": self.max_acceleration,
            "delay": self.delay, "ideal_delay": self.ideal_delay, "best_delay": self.best_delay,
            "ejection_minus_apogee": self.ejection_error, "deployment_speed": self.deployment_speed,
            "descent_rate": self.descent_rate, "terminal_speed_eq26": self.terminal_speed,
            "landing_distance": abs(self.landing.x), "cd_table": [list(p) for p in self.cd_table],
            "warnings": list(self.warnings),
        }


class _Vehicle:
    """Thrust, mass and drag as plain-float functions of time and state: the integrator's inner loop."""

    def __init__(self, rocket: Rocket, drag, atmosphere: Atmosphere, structure_mass: float):
        motor = rocket.motor.motor if rocket.motor else None
        self.times = list(motor.time) if motor else [0.0, 1e-9]
        self.thrusts = list(motor.thrust) if motor else [0.0, 0.0]
        cumulative = motor._cumulative_impulse() if motor else np.zeros(2)
        self.cumulative = [float(c) for c in cumulative]
        self.impulse = self.cumulative[-1]
        self.burn_time = self.times[-1] if motor else 0.0
        self.propellant = motor.propellant_mass if motor else 0.0
        self.launch_mass = structure_mass + (motor.total_mass if motor else 0.0)
        self.drag = drag
        self.cd = drag.cd
        self.area = drag.reference_area
        self.length = rocket.length
        self.air = atmosphere.fast
        self.atmosphere = atmosphere
        self.recovery_cds = 0.0          # C_D·S of the deployed recovery device, m²

    def thrust(self, t: float) -> float:
        i = bisect_right(self.times, t) - 1
        if i < 0 or i >= len(self.times) - 1:
            return 0.0
        t0, t1 = self.times[i], self.times[i + 1]
        return self.thrusts[i] + (self.thrusts[i + 1] - self.thrusts[i]) * (t - t0) / (t1 - t0)

    def mass(self, t: float) -> float:
        """Propellant consumed in proportion to impulse delivered (as Motor.mass_at)."""
        if t >= self.burn_time:
            return self.launch_mass - self.propellant
        i = bisect_right(self.times, t) - 1
        if i < 0 or self.impulse <= 0:
            return self.launch_mass
        t0, t1 = self.times[i], self.times[i + 1]
        f0 = self.thrusts[i]
        f_t = self.thrust(t)
        burned = self.cumulative[i] + 0.5 * (f0 + f_t) * (t - t0)
        return self.launch_mass - self.propellant * burned / self.impulse

    def thrust_array(self, t) -> np.ndarray:
        return np.interp(t, self.times, self.thrusts, left=0.0, right=0.0)

    def mass_array(self, t) -> np.ndarray:
        """``mass`` for an array of times: the impulse integral is exact for the piecewise-linear curve."""
        t = np.asarray(t, dtype=float)
        if self.impulse <= 0:
            return np.full_like(t, self.launch_mass)
        times, thrusts = np.asarray(self.times), np.asarray(self.thrusts)
        i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
        burned = np.asarray(self.cumulative)[i] + 0.5 * (thrusts[i] + self.thrust_array(t)) * (t - times[i])
        burned = np.clip(np.where(t >= self.burn_time, self.impulse, np.where(t <= 0, 0.0, burned)), 0.0,
                         self.impulse)
        return self.launch_mass - self.propellant * burned / self.impulse

    def drag_force(self, speed: float, z: float, descending: bool) -> tuple[float, float]:
        """(drag N, Mach) at ``speed`` and height ``z`` above the site."""
        rho, a, nu = self.air(max(z, -500.0))
        q = 0.5 * rho * speed * speed
        mach = speed / a
        if descending and self.recovery_cds > 0:
            return q * self.recovery_cds, mach
        return q * self.area * self.cd(mach, max(speed * self.length / nu, 1.0)), mach


def structure_mass(rocket: Rocket) -> float:
    from .. import mass
    return float(mass.combine(mass.structure_parts(rocket)).mass)


def recovery_cds(rocket: Rocket) -> float:
    """C_D·S of the recovery device: parachute on its plan-view area π D²/4 (memo eq. 25), streamer L·W."""
    rec = rocket.recovery
    if rec is None:
        return 0.0
    if rec.kind == "parachute":
        return rec.cd * math.pi * rec.diameter**2 / 4.0
    return rec.cd * rec.length * rec.width


def terminal_speed(weight: float, cds: float, density: float) -> float:
    """Memo eq. 26: V_p = sqrt(2W / (S_p ρ C_Dp))."""
    return math.sqrt(2.0 * weight / (cds * density))


def _direction(angle: float) -> tuple[float, float]:
    return math.sin(angle), math.cos(angle)


def _rail_rhs(v: _Vehicle, ux: float, uz: float):
    def rhs(t, y):
        vel = y[2] * ux + y[3] * uz
        f = v.thrust(t)
        m = v.mass(t)
        d, _ = v.drag_force(abs(vel), y[1], False)
        a = (f - math.copysign(d, vel)) / m - G0 * uz
        if vel <= 0.0 and a < 0.0 and y[0] * ux + y[1] * uz <= 1e-9:
            a = 0.0          # resting on the pad / the rail's stop
        return [vel * ux, vel * uz, a * ux, a * uz]
    return rhs


def _free_rhs(v: _Vehicle, ux0: float, uz0: float, descending: bool):
    def rhs(t, y):
        vx, vz = y[2], y[3]
        speed = math.hypot(vx, vz)
        f = v.thrust(t)
        m = v.mass(t)
        d, _ = v.drag_force(speed, y[1], descending)
        if speed > 1e-9:
            ux, uz = vx / speed, vz / speed
        else:
            ux, uz = ux0, uz0
        # Thrust along the path (nose on the velocity), drag against it, weight down (memo eq. 28, 34).
        k = (f - d) / m if speed > 1e-9 or f > 0 else 0.0
        return [vx, vz, k * ux, k * uz - G0]
    return rhs


def _event(fn, terminal: bool, direction: float):
    fn.terminal, fn.direction = terminal, direction
    return fn


def rail_exit(rocket: Rocket, launch: Launch = Launch(), drag=None, launch_cg: float | None = None,
              vehicle: _Vehicle | None = None) -> RailExit | None:
    """The state where the rocket leaves the rail and its static margin there (None: it never leaves).

    ``launch_cg`` replaces the computed launch CG with a measured one; the CG then moves by the computed shift.
    """
    if rocket.motor is None:
        return None
    if drag is None:
        drag = drag_mod.build(rocket)
    v = vehicle or _Vehicle(rocket, drag, launch.atmosphere, structure_mass(rocket))
    ux, uz = _direction(launch.angle)
    state = _rail_rk4(v, launch.rail_length, ux, uz)
    if state is None:
        return None
    return _rail_exit_state(rocket, v, state[0], state[1], ux, uz, launch_cg)


def _rail_rk4(v: _Vehicle, length: float, ux: float, uz: float, h_max: float = 1e-3):
    """The rail phase alone by classical RK4 on a grid that steps through every thrust-curve point.

    Between curve points the forces are smooth, so RK4 keeps its 4th order; ``analyze`` uses this to
    avoid importing scipy (a quarter of a second). The tests check it against the solve_ivp flight.
    Returns (exit time, state [x, z, vx, vz]) or None if the rocket never leaves the rail.
    """
    rhs = _rail_rhs(v, ux, uz)

    def rk4(t, y, h):
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, [y[i] + h / 2 * k1[i] for i in range(4)])
        k3 = rhs(t + h / 2, [y[i] + h / 2 * k2[i] for i in range(4)])
        k4 = rhs(t + h, [y[i] + h * k3[i] for i in range(4)])
        return [y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(4)]

    if length <= 0:
        return 0.0, np.zeros(4)
    knots = [tk for tk in v.times if tk > 0] + [v.burn_time + 5.0]
    t, y = 0.0, [0.0, 0.0, 0.0, 0.0]
    for knot in knots:
        n = max(1, math.ceil((knot - t) / h_max))
        h = (knot - t) / n
        for _ in range(n):
            y1 = rk4(t, y, h)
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
            t, y = t + h, y1
            if t > v.burn_time and y[2] * ux + y[3] * uz <= 0:
                return None     # burned out on the rail and stopped
    return None


def _integrate_rail(solve_ivp, v: _Vehicle, launch: Launch, ux: float, uz: float):
    """Integrate along the rail: (exit time, exit state, solution) or None if the rocket never leaves."""
    if launch.rail_length <= 0:
        return 0.0, np.zeros(4), None
    length = launch.rail_length
    off_rail = _event(lambda t, y: y[0] * ux + y[1] * uz - length, True, 1.0)
    t_end = v.burn_time + 5.0
    sol = solve_ivp(_rail_rhs(v, ux, uz), (0.0, t_end), [0.0, 0.0, 0.0, 0.0], method="RK45", rtol=1e-7,
                    atol=ATOL, events=[off_rail], max_step=_burn_step(v))
    if not sol.t_events[0].size:
        return None
    return float(sol.t_events[0][0]), sol.y_events[0][0], sol


def _rail_exit_state(rocket, v: _Vehicle, t: float, y, ux, uz, launch_cg) -> RailExit:
    from .. import mass
    from ..aero.barrowman import barrowman
    speed = math.hypot(y[2], y[3])
    d, mach = v.drag_force(speed, y[1], False)
    m = v.mass(t)
    accel = (v.thrust(t) - d) / m - G0 * uz
    props = mass.at_time(rocket, t)
    cg = props.cg
    if launch_cg is not None:
        cg = launch_cg + (props.cg - mass.at_time(rocket, None).cg)
    cp = barrowman(rocket, min(mach, 0.8)).cp
    return RailExit(time=t, speed=speed, acceleration=accel, mach=mach, mass=m, cg=cg, cp=cp,
                    margin_calibers=(cp - cg) / rocket.reference_diameter)


def _numeric_delays(motor) -> list[float]:
    out = []
    for d in motor.delays:
        try:
            out.append(float(d))
        except ValueError:
            pass
    return out


def _plan_ejection(rocket: Rocket, eject: str, delay: float | None, warnings: list[str]) -> tuple[str, float | None]:
    """('delay', s) | ('apogee', None) | ('none', None): when the recovery is deployed."""
    if eject == "apogee":
        return "apogee", None
    if eject == "none":
        return "none", None
    motor = rocket.motor.motor
    if delay is None and rocket.motor.delay is not None:
        delay = rocket.motor.delay
    offered = _numeric_delays(motor)
    if delay is None:
        if not offered:
            warnings.append(f"{motor.designation} is plugged (no ejection charge): no recovery deployment; "
                            "use --eject apogee for electronic deployment")
            return "none", None
        if offered == [0.0]:
            warnings.append(f"{motor.designation} is a booster (delay 0): it ejects at burnout")
            return "delay", 0.0
        return "best", None
    if delay == 0:
        warnings.append("delay 0: the ejection fires at burnout, far below apogee")
    return "delay", delay


def fly(rocket: Rocket, launch: Launch = Launch(), drag=None, eject: str = "delay", delay: float | None = None,
        method: str = "solve", dt: float = 0.005, rtol: float = 1e-7, launch_cg: float | None = None) -> Flight:
    """Fly ``rocket`` from the launch rail to landing; a pure function of the rocket and the conditions.

    ``drag``: a ``drag.DragModel`` (default: built from the rocket) or ``drag.ConstantDrag`` (a measured C_D).
    ``eject``: "delay" (the motor's delay: ``delay``, else the design's, else the best one it offers),
    "apogee" (a plugged motor with electronic deployment) or "none".
    """
    if rocket.motor is None:
        raise ValueError("the design has no motor: a flight needs one ([motor] in the design file)")
    if method not in ("solve", "memo"):
        raise ValueError(f"unknown method {method!r} (solve or memo)")
    warnings: list[str] = []
    if drag is None:
        drag = drag_mod.build(rocket)
    v = _Vehicle(rocket, drag, launch.atmosphere, structure_mass(rocket))
    if v.thrusts and max(v.thrusts) <= v.launch_mass * G0 * math.cos(launch.angle):
        raise ValueError(f"the motor's peak thrust {max(v.thrusts):.1f} N never exceeds the rocket's weight "
                         f"{v.launch_mass * G0:.1f} N: it cannot lift off")
    mode, chosen = _plan_ejection(rocket, eject, delay, warnings)
    cds = recovery_cds(rocket)
    if rocket.recovery is None:
        warnings.append("no [recovery] in the design: the rocket falls ballistically after ejection")
    runner = _run_memo if method == "memo" else _run_solve
    if mode == "best":
        # Fly to the ballistic apogee first (no ejection), then fly the offered delay closest to it.
        ideal = _ballistic_apogee_time(runner, rocket, v, launch, dt, rtol) - v.burn_time
        offered = _numeric_delays(rocket.motor.motor)
        chosen = min(offered, key=lambda d: abs(d - ideal))
        mode = "delay"
        warnings.append(f"no delay given: flying {chosen:g} s, the {rocket.motor.motor.designation} delay "
                        "closest to apogee")
    run = runner(rocket, v, launch, mode, chosen, cds, dt, rtol)
    return _assemble(rocket, v, launch, run, mode, chosen, cds, method, warnings, launch_cg)


# ---------------------------------------------------------------- scipy solve_ivp with events

def _ballistic_apogee_time(runner, rocket, v: _Vehicle, launch: Launch, dt: float, rtol: float) -> float:
    """When the climb would peak with no ejection (for the best delay); landing time if it never turns."""
    if runner is _run_solve:
        from scipy.integrate import solve_ivp
        events = _ascent(solve_ivp, v, launch, *_direction(launch.angle), rtol)["events"]
    else:   # the memo's steps to apogee; the recovery area only shapes the descent that follows
        events = _run_memo(rocket, v, launch, "apogee", None, 1.0, dt, rtol)
    return (events.get("apogee") or events["landing"])[0]


def _run_solve(rocket, v: _Vehicle, launch: Launch, mode: str, delay, cds: float, dt, rtol) -> dict:
    """Rail, burn and coast to the ballistic apogee (flown once), then ejection, descent and landing."""
    from scipy.integrate import solve_ivp
    ux, uz = _direction(launch.angle)
    ascent = _ascent(solve_ivp, v, launch, ux, uz, rtol)
    segments, events = list(ascent["segments"]), dict(ascent["events"])
    events["coast_apogee"] = events.get("apogee")
    if "landing" in events:
        return {"segments": segments, **events}
    t_apogee, y_apogee = events["apogee"]
    ground = _event(lambda t, y: y[1], True, -1.0)
    t_eject = {"apogee": t_apogee, "none": None}.get(mode, v.burn_time + (delay or 0.0))
    if t_eject is not None and t_eject <= t_apogee:
        # Cut the coast at the ejection: its samples up to then and the dense solution at that instant.
        coast_t, coast_y, _ = segments.pop()
        keep = coast_t < t_eject
        y_eject = ascent["dense"](t_eject) if t_eject > coast_t[0] else coast_y[:, 0]
        segments.append((np.append(coast_t[keep], t_eject), np.column_stack([coast_y[:, keep], y_eject]), False))
        t0, y0 = t_eject, np.asarray(y_eject, dtype=float)
        if t_eject < t_apogee:
            del events["apogee"]     # deploying early: the recovery device changes the rest of the climb
    else:
        t0, y0 = t_apogee, np.asarray(y_apogee, dtype=float)
        stop = t_eject if t_eject is not None else t0 + MAX_DESCENT
        sol = solve_ivp(_free_rhs(v, ux, uz, False), (t0, stop), y0, method="RK45", rtol=rtol, atol=ATOL,
                        events=[ground])
        segments.append((sol.t, sol.y, False))
        t0, y0 = float(sol.t[-1]), sol.y[:, -1]
        if sol.t_events[0].size:
            events["landing"] = (float(sol.t_events[0][0]), sol.y_events[0][0])
            return {"segments": segments, **events}
    events["ejection"] = (t0, y0)
    v.recovery_cds = cds
    late_apogee = _event(lambda t, y: y[3], False, -1.0)
    found = [late_apogee, ground]
    weight = v.mass(t0) * G0
    if cds > 0:
        def settled(t, y):   # within 0.1 % of memo eq. 26's local terminal speed, straight down
            vt = terminal_speed(weight, cds, v.air(y[1])[0])
            return math.hypot(y[2], y[3] + vt) - 1e-3 * vt
        found.append(_event(settled, True, -1.0))
    try:
        sol = solve_ivp(_free_rhs(v, ux, uz, True), (t0, t0 + MAX_DESCENT), y0, method="RK45",
                        rtol=rtol, atol=ATOL, events=found)
    finally:
        v.recovery_cds = 0.0
    segments.append((sol.t, sol.y, True))
    if sol.t_events[0].size and "apogee" not in events:
        events["apogee"] = (float(sol.t_events[0][0]), sol.y_events[0][0])
    if len(found) == 3 and sol.t_events[2].size and not sol.t_events[1].size:
        segments.append(_settled_descent(v, cds, weight, float(sol.t[-1]), sol.y[:, -1]))
        events["landing"] = (float(segments[-1][0][-1]), segments[-1][1][:, -1])
    elif sol.t_events[1].size:
        events["landing"] = (float(sol.t_events[1][0]), sol.y_events[1][0])
    else:
        raise ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after ejection")
    return {"segments": segments, **events}


def _ascent(solve_ivp, v: _Vehicle, launch: Launch, ux: float, uz: float, rtol: float) -> dict:
    """Rail, burn and drag-bearing coast to the ballistic apogee: the same whatever the ejection, so cached."""
    key = (launch, rtol)
    if getattr(v, "ascent_key", None) == key:
        return v.ascent
    powered = _powered_phase(solve_ivp, v, launch, ux, uz, rtol)
    segments, events = list(powered["segments"]), dict(powered["events"])
    dense = None
    if "landing" not in events and "apogee" not in events:
        t0, y0 = powered["end"]
        apogee = _event(lambda t, y: y[3], True, -1.0)
        ground = _event(lambda t, y: y[1], True, -1.0)
        sol = solve_ivp(_free_rhs(v, ux, uz, False), (t0, t0 + MAX_DESCENT), y0, method="RK45", rtol=rtol,
                        atol=ATOL, events=[apogee, ground], dense_output=True)
        segments.append((sol.t, sol.y, False))
        dense = sol.sol
        if sol.t_events[1].size:
            events["landing"] = (float(sol.t_events[1][0]), sol.y_events[1][0])
        elif sol.t_events[0].size:
            events["apogee"] = (float(sol.t_events[0][0]), sol.y_events[0][0])
        else:
            raise ValueError("the rocket never reached apogee")
    v.ascent_key, v.ascent = key, {"segments": segments, "events": events, "dense": dense}
    return v.ascent


def _settled_descent(v: _Vehicle, cds: float, weight: float, t0: float, y0) -> tuple:
    """Once the canopy has settled, the rocket sinks at the local terminal speed V_p(z) of memo eq. 26.

    Landing time t = t0 + ∫ dz / V_p(z) (memo eq. 27 with the density following the altitude). The speed
    lags V_p by about (dV_p/dt)·V_p/2g ≈ 1e-4 relative (density scale height 9 km), which this neglects.
    """
    z = np.linspace(float(y0[1]), 0.0, 65)
    vt = np.array([terminal_speed(weight, cds, v.air(zi)[0]) for zi in z])
    inverse = 1.0 / vt
    dt = 0.5 * (inverse[1:] + inverse[:-1]) * -np.diff(z)
    t = t0 + np.concatenate([[0.0], np.cumsum(dt)])
    n = len(z)
    return t, np.array([np.full(n, y0[0]), z, np.zeros(n), -vt]), True


def _burn_step(v: _Vehicle) -> float:
    """Largest step while the motor burns: small enough to sample every feature of the thrust curve."""
    return max(v.burn_time / 60.0, 2e-3)


def _powered_phase(solve_ivp, v: _Vehicle, launch: Launch, ux: float, uz: float, rtol: float) -> dict:
    """The rail and the rest of the burn: segments, events (rail exit, burnout; landing if it crashes)."""
    exit_state = _integrate_rail(solve_ivp, v, launch, ux, uz)
    if exit_state is None:
        raise ValueError("the rocket never leaves the launch rail")
    t_exit, y, rail_sol = exit_state
    segments = [(rail_sol.t, rail_sol.y, False)] if rail_sol is not None else []
    events = {"rail_exit": (t_exit, np.asarray(y, dtype=float))}
    t0, y0 = t_exit, np.asarray(y, dtype=float)
    if t0 < v.burn_time:
        apogee = _event(lambda t, y: y[3], False, -1.0)
        ground = _event(lambda t, y: y[1], True, -1.0)
        # The step is capped so the integrator samples every feature of the thrust curve.
        sol = solve_ivp(_free_rhs(v, ux, uz, False), (t0, v.burn_time), y0, method="RK45", rtol=rtol,
                        atol=ATOL, events=[apogee, ground], max_step=_burn_step(v))
        segments.append((sol.t, sol.y, False))
        if sol.t_events[0].size:
            events["apogee"] = (float(sol.t_events[0][0]), sol.y_events[0][0])
        t0, y0 = float(sol.t[-1]), sol.y[:, -1]
        if sol.t_events[1].size:
            events["landing"] = (float(sol.t_events[1][0]), sol.y_events[1][0])
        else:
            events["burnout"] = (t0, y0)
    else:
        events["burnout"] = _state_at(segments, v.burn_time)
    return {"segments": segments, "events": events, "end": (t0, y0)}


def _state_at(segments, t: float):
    for ts, ys, _ in segments:
        if ts[0] <= t <= ts[-1]:
            return t, np.array([np.interp(t, ts, ys[i]) for i in range(4)])
    ts, ys, _ = segments[-1]
    return float(ts[-1]), ys[:, -1]


# ---------------------------------------------------------------- the memo's fixed-step recipe

def _run_memo(rocket, v: _Vehicle, launch: Launch, mode: str, delay, cds: float, dt: float, rtol) -> dict:
    """Memo eqs. 28–35 stepped with a fixed Δt; the descent at memo eq. 26's terminal speed (eq. 27).

    An early ejection is recorded and the climb stepped on without it to its ballistic apogee (for the
    ideal delay); the flight then continues from the ejection.
    """
    eject_at = None
    theta = math.pi / 2 - launch.angle          # path angle from the horizontal
    speed, s, x, h, t = 0.0, 0.0, 0.0, 0.0, 0.0
    m = v.launch_mass
    rate = v.propellant / v.impulse if v.impulse > 0 else 0.0   # kg per N·s: Ẇ = T/I_sp (eq. 33)
    ts, xs, zs, vxs, vzs = [0.0], [0.0], [0.0], [0.0], [0.0]
    events: dict[str, tuple[float, np.ndarray]] = {}
    t_eject = None if mode != "delay" else v.burn_time + delay
    on_rail = launch.rail_length > 0
    if not on_rail:
        events["rail_exit"] = (0.0, np.zeros(4))
    while True:
        f = v.thrust(t)
        d, _ = v.drag_force(abs(speed), h, False)
        accel = (f - math.copysign(d, speed)) / m - G0 * math.sin(theta)   # eq. 28
        if on_rail and speed <= 0.0 and accel < 0.0 and s <= 0.0:
            accel = 0.0                                                   # sitting on the pad
        dv = accel * dt                                                   # eq. 29
        ds = (speed + 0.5 * dv) * dt                                      # eq. 31
        if not on_rail and abs(speed) > G0 * dt:
            dtheta = -G0 * math.cos(theta) * dt / speed                   # eq. 34 (θ falls as gravity turns it)
            theta = max(theta + dtheta, -math.pi / 2)                     # eq. 35
        speed += dv                                                       # eq. 30
        s += ds
        x += ds * math.cos(theta)
        h += ds * math.sin(theta)
        m = max(m - f * rate * dt, v.launch_mass - v.propellant)          # eqs. 32–33
        t += dt
        ts.append(t)
        xs.append(x)
        zs.append(h)
        vxs.append(speed * math.cos(theta))
        vzs.append(speed * math.sin(theta))
        state = np.array([x, h, speed * math.cos(theta), speed * math.sin(theta)])
        if on_rail and s >= launch.rail_length:
            on_rail = False
            events["rail_exit"] = (t, state)
        if "burnout" not in events and t >= v.burn_time:
            events["burnout"] = (t, state)
        if "apogee" not in events and "rail_exit" in events and vzs[-1] < 0.0 <= vzs[-2]:
            i = int(np.argmax(zs))
            events["apogee"] = (ts[i], np.array([xs[i], zs[i], vxs[i], vzs[i]]))
            if mode == "apogee":
                break
        if t_eject is not None and eject_at is None and t >= t_eject and "burnout" in events:
            eject_at = (len(ts), t, x, h, m)
        if eject_at is not None and "apogee" in events:
            break
        if h < 0.0 and "rail_exit" in events:
            events["landing"] = (t, state)
            break
        if t > v.burn_time + MAX_DESCENT:
            raise ValueError("the memo method did not reach ejection")
    events["coast_apogee"] = events.get("apogee")
    if eject_at is not None:
        n, t, x, h, m = eject_at
        ts, xs, zs, vxs, vzs = ts[:n], xs[:n], zs[:n], vxs[:n], vzs[:n]
        if events["apogee"][0] > t:
            del events["apogee"]      # the recovery device ends the climb at the ejection (memo: at once)
    segments = [(np.array(ts), np.array([xs, zs, vxs, vzs]), False)]
    if "landing" in events:
        return {"segments": segments, **events}
    if mode != "none":
        events["ejection"] = (t, np.array([x, h, vxs[-1], vzs[-1]]))
    # Descent: the memo's parachute flight at the terminal speed of eq. 26, t_p = h4 / V_p (eq. 27), with
    # the density following the altitude; without a recovery device, a ballistic fall stepped like the ascent.
    if mode != "none" and cds > 0:
        segments.append(_settled_descent(v, cds, m * G0, t, np.array([x, h, 0.0, 0.0])))
        events["landing"] = (float(segments[-1][0][-1]), segments[-1][1][:, -1])
        return {"segments": segments, **events}
    dts, dzs, dvz = [], [], []
    vz = vzs[-1]
    while h > 0.0:
        d, _ = v.drag_force(abs(vz), h, False)
        vz += (-G0 + math.copysign(d, -vz) / m) * dt
        h += vz * dt
        t += dt
        dts.append(t)
        dzs.append(max(h, 0.0))
        dvz.append(vz)
    n = len(dts)
    segments.append((np.array(dts), np.array([np.full(n, x), dzs, np.zeros(n), dvz]), True))
    events["landing"] = (t, np.array([x, 0.0, 0.0, vz]))
    return {"segments": segments, **events}


# ---------------------------------------------------------------- results

def _assemble(rocket, v: _Vehicle, launch: Launch, run: dict, mode, delay, cds, method, warnings,
              launch_cg) -> Flight:
    ux, uz = _direction(launch.angle)
    t = np.concatenate([s[0] for s in run["segments"]])
    y = np.concatenate([s[1] for s in run["segments"]], axis=1)
    descending = np.concatenate([np.full(len(s[0]), s[2]) for s in run["segments"]])
    t, keep = np.unique(t, return_index=True)
    y, descending = y[:, keep], descending[keep]
    speed = np.hypot(y[2], y[3])

    # Kinematic acceleration and Mach at every sample, from the same force model (vectorised).
    t_exit = run["rail_exit"][0]
    f, m = v.thrust_array(t), v.mass_array(t)
    rho, a, nu = v.atmosphere.fast_array(np.maximum(y[1], -500.0))
    q = 0.5 * rho * speed**2
    mach = speed / a
    cd = v.drag.cd_array(mach, np.maximum(speed * v.length / nu, 1.0))
    d = np.where(descending & (cds > 0), q * cds, q * v.area * cd)
    k = (f - d) / m
    moving = speed > 1e-9
    ux_s = np.where(moving, y[2] / np.where(moving, speed, 1.0), ux)
    uz_s = np.where(moving, y[3] / np.where(moving, speed, 1.0), uz)
    accel = np.hypot(k * ux_s, k * uz_s - G0)
    on_rail = t < t_exit
    along = k - G0 * uz
    accel = np.where(on_rail, np.where(speed <= 0, np.maximum(along, 0.0), np.abs(along)), accel)
    accel = np.where(~on_rail & ~moving & (f <= 0), G0, accel)

    def event(name):
        if name not in run or run[name] is None:
            return None
        te, ye = run[name]
        return Event(name, float(te), float(ye[0]), float(ye[1]), float(math.hypot(ye[2], ye[3])))

    apogee = event("apogee")
    if apogee is None:   # landed before turning over (e.g. a flat trajectory): the highest sample
        i = int(np.argmax(y[1]))
        apogee = Event("apogee", float(t[i]), float(y[0, i]), float(y[1, i]), float(speed[i]))
    burnout, ejection, landing = event("burnout"), event("ejection"), event("landing")
    ascent = t <= (ejection.time if ejection else landing.time)
    coast_apogee = event("coast_apogee") or apogee   # the ballistic peak, had nothing deployed
    ideal = coast_apogee.time - v.burn_time
    offered = _numeric_delays(rocket.motor.motor)
    best = min(offered, key=lambda d: abs(d - ideal)) if offered else None
    rho_ground = launch.atmosphere.fast(0.0)[0]
    m_end = v.mass(landing.time)
    terminal = terminal_speed(m_end * G0, cds, rho_ground) if cds > 0 and mode != "none" else None
    deployment = ejection.speed if ejection else None

    rail = None
    if "rail_exit" in run and launch.rail_length > 0:
        rail = _rail_exit_state(rocket, v, run["rail_exit"][0], run["rail_exit"][1], ux, uz, launch_cg)
        if rail.margin_calibers < 0:
            warnings.append(f"UNSTABLE: the CP is {-rail.margin_calibers:.2f} calibers ahead of the CG at rail exit; "
                            "this trajectory assumes nose-first flight, which an unstable rocket will not fly")
        elif rail.margin_calibers < 1:
            warnings.append(f"the margin at rail exit is only {rail.margin_calibers:.2f} calibers (rule: 1)")
        if not rail.guideline_ok:
            warnings.append(f"rail-exit speed {rail.speed:.1f} m/s is below the {RAIL_SPEED_GUIDELINE:g} m/s "
                            "guideline: use a longer rail or a motor with more initial thrust")
    if ejection is not None:
        error = ejection.time - coast_apogee.time
        if abs(error) > 1.0:
            when = "before" if error < 0 else "after"
            warnings.append(f"ejection {abs(error):.1f} s {when} apogee (ideal delay {ideal:.1f} s"
                            + (f", best offered {best:g} s)" if best is not None else ")"))
        if deployment is not None and deployment > DEPLOYMENT_SPEED_WARNING and cds > 0:
            warnings.append(f"recovery deploys at {deployment:.0f} m/s: risk of a torn canopy or zippered tube")
    else:
        warnings.append(f"no ejection before landing: the rocket hits the ground at {landing.speed:.0f} m/s")
    max_mach = float(mach[ascent].max())
    if max_mach > drag_mod.MACH_LIMIT:
        warnings.append(f"max Mach {max_mach:.2f} is above {drag_mod.MACH_LIMIT}: the subsonic drag build-up "
                        "misses the transonic drag rise, so speeds and apogee are optimistic")
    machs = np.round(np.arange(0.0, 0.81, 0.1), 2)
    _, a0, nu0 = launch.atmosphere.fast(0.0)
    return Flight(method=method, t=t, x=y[0], z=y[1], vx=y[2], vz=y[3], acceleration=accel, mach=mach,
                  phases=_phases(t_exit, v.burn_time, apogee, ejection, landing),
                  rail_exit=rail, burnout=burnout, apogee=apogee, ejection=ejection, landing=landing,
                  max_speed=float(speed[ascent].max()), max_mach=max_mach,
                  max_acceleration=float(accel[ascent].max()), delay=delay if mode == "delay" else None,
                  ideal_delay=ideal, best_delay=best, deployment_speed=deployment,
                  descent_rate=abs(landing.speed if method == "memo" else float(y[3, -1])),
                  terminal_speed=terminal, cd_table=tuple(drag_table(v.drag, machs, a0, nu0)),
                  coast_apogee=coast_apogee,
                  warnings=tuple(warnings))


def drag_table(model, machs, speed_of_sound: float, kinematic_viscosity: float):
    return model.table(machs[1:] if machs[0] == 0 else machs, kinematic_viscosity, speed_of_sound)


def _phases(t_exit, t_burn, apogee, ejection, landing):
    marks = [("rail", 0.0, t_exit), ("powered", t_exit, max(t_exit, t_burn))]
    end_coast = ejection.time if ejection else landing.time
    marks.append(("coast", max(t_exit, t_burn), end_coast))
    if ejection:
        marks.append(("descent", ejection.time, landing.time))
    return tuple(m for m in marks if m[2] > m[1])


def add_rail_exit(analysis, rail_length: float = 1.0, launch_cg: float | None = None) -> None:
    """Attach the rail-exit state to an ``Analysis`` (extras["rail_exit"] and a summary line).

    Used by ``windtunnel analyze`` when the design names a motor: the margin where the rocket is slowest.
    """
    rocket = analysis.rocket
    if rocket.motor is None:
        return
    state = rail_exit(rocket, Launch(rail_length=rail_length), launch_cg=launch_cg)
    lines = analysis.extras.setdefault("summary_lines", [])
    if state is None:
        analysis.extras["rail_exit"] = None
        lines.append(f"rail exit ({rail_length:g} m rail): the rocket never leaves it (thrust below weight)")
        return
    analysis.extras["rail_exit"] = {"rail_length": rail_length, **state.to_dict()}
    verdict = "ok" if state.guideline_ok else f"LOW: below the {RAIL_SPEED_GUIDELINE:g} m/s guideline"
    lines.append(f"rail exit ({rail_length:g} m rail): {state.speed:.1f} m/s ({verdict}) at {state.time:.2f} s, "
                 f"margin {state.margin_calibers:.2f} cal")
