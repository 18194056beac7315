"""The static margin where the flight is fastest: at its maximum Mach and at its maximum dynamic pressure.

The CP moves with Mach (aero/supersonic.py: aft towards Mach 1.5, forward past it as the fins' slope falls), the CG
forward as the propellant burns, so the margin at burnout speed is not the margin on the pad. Here:

- ``cg_at``: the CG at any instants (propellant burned in proportion to impulse, the motor's CG fixed);
- ``peaks``: the max-Mach and max-q instants of a flight and the margins there (CP by ``barrowman`` at the
  exact Mach);
- ``powered_flight``: the flight from ignition to burnout alone (both peaks lie in it: after burnout drag and
  gravity only slow the rocket while the air thins), stepped by a scipy-free RK4 so that ``analyze`` can
  give these margins without importing scipy;
- ``add_max_mach``: attaches them to an ``Analysis``; ``margin_check``: the go/no-go line they give.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import mass, stability, units
from ..aero.barrowman import barrowman_cp, edge_bound_margin, keep_cps, lift_not_covered
from ..analysis import changed
from ..errors import NotCovered, TooFast
from ..model import Rocket
from ..stability import Thresholds
from . import drag as drag_mod
from .rail import Launch, exit_mach, launch_in, rail_key, rail_phase, rail_track
from .vehicle import DIVERGED, Vehicle, direction, diverged, free_rhs, rk4_step, structure_sum, vehicle_of


@dataclass(frozen=True, init=False)
class FlightPoint:
    """One instant of a flight and the static margin there."""
    what: str                 # "max Mach" | "max q"
    time: float               # s after ignition (a staged flight's upper stage's: after launch, add_max_mach)
    mach: float
    speed: float              # m/s
    altitude: float           # above the site, m
    dynamic_pressure: float   # ½ρV², Pa
    cg: float                 # m from the nose tip
    cp: float                 # m from the nose tip, at this Mach
    margin_calibers: float

    def __init__(self, what: str, time: float, mach: float, speed: float, altitude: float, dynamic_pressure: float,
                 cg: float, cp: float, margin_calibers: float):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: a sweep's every variant
        # makes two)
        self.__dict__.update(what=what, time=time, mach=mach, speed=speed, altitude=altitude,
                             dynamic_pressure=dynamic_pressure, cg=cg, cp=cp, margin_calibers=margin_calibers)

    def to_dict(self) -> dict:
        return {"time": self.time, "mach": self.mach, "speed": self.speed, "altitude": self.altitude,
                "dynamic_pressure": self.dynamic_pressure, "cg": self.cg, "cp": self.cp,
                "margin_cal": self.margin_calibers}


def cg_at(rocket: Rocket, t, launch_cg: float | None = None, parts=None) -> np.ndarray:
    """The rocket's CG at times ``t`` (array): the structure fixed, the motor's mass falling at its fixed CG.

    ``launch_cg`` (a measured balance point) moves the curve so that it starts there (``mass.measured_cg``).
    ``parts``: the structure's (``mass.structure_parts``) when already known; None: the rocket's own, their sum kept
    with it (each flight point asks it).
    """
    structure = structure_sum(rocket) if parts is None else mass.combine(parts)
    t = np.asarray(t, dtype=float)
    if rocket.motor is None:
        return np.full_like(t, structure.cg)
    m_motor = rocket.motor.motor.mass_at(t)
    cg = (structure.moment + m_motor * rocket.motor.cg) / (structure.mass + m_motor)
    if launch_cg is not None:
        cg = mass.measured_cg(launch_cg, mass.at_time(rocket, None, parts), structure.mass + m_motor, cg)
    return cg


def keep_cgs(pairs) -> None:
    """``cg_at(rocket, t)`` (no launch CG given, the rocket's own parts) of each (rocket, t) of ``pairs`` (a sweep
    chunk's max-Mach and max-q instants), worked out together and kept with the rocket for ``_point``: the rockets
    of one motor as rows, each by ``cg_at``'s operations (elementwise: to the last bit)."""
    by_motor: dict = {}
    for rocket, t in pairs:
        if rocket.motor is not None and type(getattr(rocket, "kept", None)) is dict:
            by_motor.setdefault(id(rocket.motor.motor), []).append((rocket, t))
    for group in by_motor.values():
        structures = [structure_sum(rocket) for rocket, _ in group]
        m_motor = group[0][0].motor.motor.mass_at(np.array([t for _, t in group], dtype=float))
        moment, total = np.array([s.moment for s in structures]), np.array([s.mass for s in structures])
        cg = (moment + m_motor * np.array([rocket.motor.cg for rocket, _ in group])) / (total + m_motor)
        for (rocket, t), x in zip(group, cg.tolist()):
            rocket.kept[("cg at", t)] = x


def _point(rocket: Rocket, what: str, i: int, speed: float, t, mach, altitude, q, launch_cg, parts) -> FlightPoint:
    cp = barrowman_cp(rocket, float(mach[i]))
    found = getattr(rocket, "kept", {}).get(("cg at", float(t[i]))) if launch_cg is None and parts is None else None
    # (at one instant: no array of one around it)
    cg = found if found is not None else float(cg_at(rocket, t[i], launch_cg, parts))
    return FlightPoint(what=what, time=float(t[i]), mach=float(mach[i]), speed=speed,
                       altitude=float(altitude[i]), dynamic_pressure=float(q[i]), cg=cg, cp=cp,
                       margin_calibers=(cp - cg) / rocket.reference_diameter)


def keep_ahead(flown) -> None:
    """For a sweep chunk's flown variants [(rocket, rail length, vehicle)]: Barrowman's CP at the Machs of their rail
    exit, max Mach and max q (barrowman.keep_cps) and the CG at the last two's instants (``keep_cgs``), worked out
    together and kept where their assessments' ``rail.rail_exit_state`` and ``_point`` find them."""
    machs, instants = [], []
    for rocket, rail_length, vehicle in flown:
        launch = launch_in(rail_length, vehicle)
        machs += [(rocket, m) for m in (exit_mach(rocket, launch, vehicle),) if m is not None]
        for t, m in _peak_samples(rocket, launch, vehicle):
            machs.append((rocket, m))
            instants.append((rocket, t))
    keep_cps(machs)
    keep_cgs(instants)


def _peak_samples(rocket: Rocket, launch: Launch, vehicle: Vehicle) -> list[tuple[float, float]]:
    """(time, Mach) of ``add_max_mach``'s max-Mach and max-q points (its powered flight's, kept on ``vehicle``);
    none where it has no such points."""
    if rocket.motor is None:
        return []
    try:
        run = powered_flight(rocket, launch, vehicle=vehicle)
    except ValueError:   # it diverges: add_max_mach meets it in its own place
        return []
    if run is None:
        return []
    top, fastest, hardest, _ = run_peaks(vehicle, run)
    if float(top) > drag_mod.MAX_MACH:
        return []
    t, mach = run[0], run[2]
    return [(float(t[i]), float(mach[i])) for i in (fastest, hardest)]


def peaks(rocket: Rocket, t, mach, speed, altitude, q, launch_cg: float | None = None, parts=None):
    """(max-Mach point, max-q point) of the samples given (the ascent); ``parts`` as for ``cg_at``."""
    fastest, hardest = int(mach.argmax()), int(q.argmax())   # (np.argmax: the same, through a wrapper)
    return _peaks(rocket, fastest, hardest, (float(speed[fastest]), float(speed[hardest])),
                  (t, mach, altitude, q, launch_cg, parts))


def _peaks(rocket: Rocket, fastest: int, hardest: int, speeds: tuple, args: tuple):
    """``peaks`` of its samples' max Mach and max q at samples ``fastest`` and ``hardest``, at ``speeds`` there;
    ``args``: (t, mach, altitude, q, launch_cg, parts) as ``peaks`` takes them."""
    mach = args[1]
    # (one sample both: its Mach asked once)
    why = next((w for w in (lift_not_covered(rocket, float(mach[i])) for i in dict.fromkeys((fastest, hardest)))
                if w), None)
    if why:   # (as a fin CP not covered there: the margin is not assessed)
        raise NotCovered(why)
    at_mach = _point(rocket, "max Mach", fastest, speeds[0], *args)
    if hardest == fastest:   # one sample: its CP (a Barrowman build-up) is not worked out twice
        return at_mach, FlightPoint(**{**vars(at_mach), "what": "max q"})   # (replace's, without its overhead)
    return at_mach, _point(rocket, "max q", hardest, speeds[1], *args)


def peaks_key(run) -> tuple:
    """Where a powered flight's ``run`` has its peaks kept in its vehicle's ``kept`` (lockstep.py keeps them with
    the run): by the run's identity, the run kept beside them."""
    return ("powered peaks", id(run))


def run_peaks(v: Vehicle, run) -> tuple:
    """(the max Mach, its sample, the max q's sample, (the speed at each)) of a powered flight's ``run`` (t, [x, z,
    vx, vz], Mach, q): those kept with it where the lock-step flights flew it (the run itself, not one with the
    rail before it: ``_with_rail``), else worked out of it, the same numbers (a maximum and the first sample at
    it, each row's; the speeds ``np.hypot``'s, elementwise)."""
    found = v.kept.get(peaks_key(run))
    if found is not None and found[0] is run:
        return found[1]
    t, y, mach, q = run
    fastest, hardest = int(mach.argmax()), int(q.argmax())
    speeds = np.hypot(y[2][[fastest, hardest]], y[3][[fastest, hardest]])
    return mach.max(), fastest, hardest, (float(speeds[0]), float(speeds[1]))


POWERED_STEP = 0.02   # s: the powered flight's longest RK4 step


def powered_key(v: Vehicle, launch: Launch, h_max: float) -> tuple:
    """A powered flight's key in ``Vehicle.kept``: what it depends on besides the vehicle (its rail phase's)."""
    return ("powered", *rail_key(v, launch)[1:], h_max)


def powered_flight(rocket: Rocket, launch: Launch = Launch(), drag=None, h_max: float = POWERED_STEP,
                   vehicle: Vehicle | None = None):
    """(t, [x, z, vx, vz], Mach, ½ρV²) from ignition to burnout: the rail by ``rail._rail_rk4``, then RK4
    on a grid through every thrust-curve point (memo eqs. 28 and 34 as ``vehicle.free_rhs``).

    None if the rocket never leaves the rail. ``vehicle``: the rocket's ``Vehicle`` in ``launch``'s air,
    shared with the assessment's other flights (the rail phase is flown once for them all); a flight kept on
    it (``powered_key``: flown with others in lock-step, lockstep.py) is taken as it is.
    """
    v = vehicle or vehicle_of(rocket, launch.atmosphere, drag)
    ux, uz = direction(launch.angle)
    exit_state = rail_phase(v, launch)
    if exit_state is None:
        return None
    kept = v.kept.get(powered_key(v, launch, h_max))
    if kept is not None:
        return _with_rail(v, launch, kept)
    t, y = float(exit_state[0]), [float(c) for c in exit_state[1]]
    rhs = free_rhs(v, ux, uz, False)
    ts, ys = [t], [y]
    for knot in [tk for tk in v.times if tk > t] or [t]:
        n = max(1, math.ceil((knot - t) / h_max))
        h = (knot - t) / n
        for _ in range(n):
            try:
                y = rk4_step(rhs, t, y, h)
            except (ZeroDivisionError, OverflowError):   # the state ran out of the atmosphere: diverged
                raise ValueError(DIVERGED) from None
            if diverged(y):
                raise ValueError(DIVERGED)
            t += h
            ts.append(t)
            ys.append(y)
    return _with_rail(v, launch, _sampled(launch, np.array(ts), np.array(ys).T))


def _sampled(launch: Launch, t_arr: np.ndarray, y_arr: np.ndarray):
    """(t, states, Mach, ½ρV²) of the states ``y_arr`` [x, z, vx, vz] at ``t_arr`` in the launch's air."""
    rho, a, _ = launch.atmosphere.fast_array(np.maximum(y_arr[1], -500.0))
    speed = np.hypot(y_arr[2], y_arr[3])
    return t_arr, y_arr, speed / a, 0.5 * rho * speed**2


def _with_rail(v: Vehicle, launch: Launch, run):
    """``run`` (the powered flight from the rail exit) with the rail before it where the motor burns out on the rail:
    its max speed and max q are at that burnout, not at the exit (a 1/4A3T's 0.25 s burn off a 10 m rail read max q
    at the 0.69 s exit, 14.8 m/s, where it burnt out at 20 m/s)."""
    t_exit = float(run[0][0])
    if v.burn_time >= t_exit:
        return run
    ts, ys = rail_track(v, launch, v.burn_time)
    rail = _sampled(launch, np.array(ts), np.array(ys).T)
    return tuple(np.concatenate([a, b], axis=-1) for a, b in zip(rail, run))


def too_fast(mach: float, climb: float | None = None, rocket: Rocket | None = None) -> str:
    """Why a flight past ``MAX_MACH`` is refused, and what to do: its methods are not extrapolated. ``climb``: the
    fastest Mach of its climb where only its descent passes it: no fall outruns the climb it falls from (its speed
    at a height at most what the climb had there, less its drag), so the descent is what failed, not the motor.
    ``rocket``: the one flown, whose motor, where it does not fit (analyze's motor_fit fail), is said first: that,
    not the Mach, is what is wrong (a 75 mm M motor in a 54 mm bore was told only to fly a smaller motor)."""
    if rocket is not None:
        from ..plausibility.motor_mount import motor_fit   # (lazily: the checks' module, not the flight's)
        misfit = next((f.message for f in motor_fit(rocket) if f.status == "fail"), None)
        if misfit:
            return f"{misfit}; flown anyway, {too_fast(mach, climb)}"
    if climb is not None:
        return (f"the descent reaches Mach {mach:.2f}, above {drag_mod.MAX_MACH:g}, where the climb peaks at Mach "
                f"{climb:.2f}: a fall cannot outrun the climb it falls from, so the descent under the recovery was not "
                "flown right (not the motor's doing): check the recovery device's size and units")
    return (f"the flight reaches Mach {mach:.2f}, above {drag_mod.MAX_MACH:g}, the range the aerodynamics and "
            f"drag cover: nothing is extrapolated past it, so fly a smaller motor (one that keeps it below Mach "
            f"{drag_mod.MAX_MACH:g}) or check this flight with a tool made for higher speeds")


def margin_check(point: FlightPoint, thresholds: Thresholds = Thresholds()) -> tuple[bool, str]:
    """(go, one line) for the margin at a flight point against the stable threshold (the go/no-go list)."""
    ok = point.margin_calibers >= thresholds.stable
    word = "ok" if ok else ("UNSTABLE" if point.margin_calibers < thresholds.unstable else "LOW")
    return ok, (f"margin at {point.what} (Mach {point.mach:.2f}, {point.time:.2f} s): "
                f"{point.margin_calibers:.2f} cal ({word}: {thresholds.stable:g} cal required)")


def edge_bound_line(rocket: Rocket, point: FlightPoint, thresholds: Thresholds = Thresholds()) -> str | None:
    """The warning where a margin at ``point`` that passes rests on strip theory's lift of fins whose leading edge
    is subsonic there, and linear theory's lift (aero/barrowman.py ``cp_edge_bound``) puts it below the required
    one (checks._edge_bounded says it so in analyze's margin_max_mach); None otherwise."""
    if not point.margin_calibers >= thresholds.stable:
        return None
    bound = edge_bound_margin(rocket, point.mach, point.cg)
    if bound is None or bound[0] >= thresholds.stable:
        return None
    low, fins, ratio, sweep = bound
    return (f"margin at {point.what} (Mach {point.mach:.2f}): {point.margin_calibers:.2f} cal on strip theory's fin "
            f"lift, but the fins '{fins.name}' have a subsonic leading edge there (swept {sweep:.0f}°), lifting "
            f"{(1 - ratio) * 100:.0f} % less by linear theory (Stewart 1946): {low:.2f} cal with that lift, below the "
            f"{thresholds.stable:g} cal required")


def add_max_mach(analysis, rail_length: float = 1.0, launch_cg: float | None = None, flight=None,
                 vehicle: Vehicle | None = None, summary: bool = True, since: float = 0.0):
    """The ``Analysis`` with the margins at max Mach and max q of its powered flight attached (extras
    "max_mach", "max_q" and summary lines), its verdict governed by the smallest of the launch, burnout,
    max-Mach and max-q margins. ValueError if the flight passes the Mach range the methods cover.

    ``flight``: a ``Flight`` already flown (a dispersion sample's, in its wind), whose own max-Mach and max-q
    points are taken instead of flying the powered flight again. ``vehicle``: as for ``powered_flight``.
    ``summary``: its summary lines too (a report's: a sweep's row reads none). ``since``: the time of ``flight``'s
    start after launch, added to its points' times (a staged flight's last upper stage flies on its own motor's
    clock: "Mach 2.14, 2.03 s" said of a sustainer lit 2.24 s after launch)."""
    rocket = analysis.rocket
    if rocket.motor is None:
        return analysis
    lines = analysis.extras.setdefault("summary_lines", []) if summary else []
    if flight is not None and flight.at_max_mach is not None:
        fastest, hardest = (FlightPoint(**{**vars(p), "time": p.time + since}) if since else p
                            for p in (flight.at_max_mach, flight.at_max_q))
    else:
        vehicle = vehicle or vehicle_of(rocket)
        run = powered_flight(rocket, launch_in(rail_length, vehicle), vehicle=vehicle)
        if run is None:
            return analysis   # add_rail_exit already says it never leaves the rail
        t, y, mach, q = run
        top, i_fast, i_hard, speeds = run_peaks(vehicle, run)
        if float(top) > drag_mod.MAX_MACH:
            raise TooFast(too_fast(float(top), rocket=rocket))
        try:
            # (the vehicle's parts are the rocket's own: vehicle_of)
            fastest, hardest = _peaks(rocket, i_fast, i_hard, speeds, (t, mach, y[1], q, launch_cg, None))
        except ValueError as exc:   # the CP at that Mach is outside what the method covers for this rocket
            analysis.extras["max_mach"] = analysis.extras["max_q"] = None
            k = int(mach.argmax())   # the flight's top speed is known still: fin flutter is warned of at it
            analysis.extras["fastest_unassessed"] = {"mach": float(mach[k]), "speed": float(np.hypot(y[2][k], y[3][k]))}
            lines.append(f"margin at max Mach ({mach.max():.2f}): not assessed: {exc}")
            why = f"Cannot assess the margin in flight at Mach {mach.max():.2f}: {exc}."
            if analysis.verdict == "unstable":   # the verdict is the smallest margin's, and one not known cannot
                # raise the smallest out of the unstable band: unstable whatever it is (a −0.79 cal rocket read
                # INCOMPLETE); what is not assessed still keeps it from a go (checks.go_no_go's coverage)
                analysis.extras["not_assessed_in_flight"] = why
                return changed(analysis, reason=f"{analysis.reason} {why}")
            return changed(analysis, verdict="incomplete", reason=why)
    analysis.extras["max_mach"] = fastest.to_dict()
    analysis.extras["max_q"] = hardest.to_dict()
    lu = rocket.length_unit
    same = abs(fastest.time - hardest.time) < 0.02
    for point in ((fastest,) if same else (fastest, hardest)) if summary else ():
        line = margin_check(point, analysis.thresholds)[1]
        if rocket.incomplete:   # no margin of what the model cannot assess (the JSON's is null too)
            line = line.split(": ")[0] + ": not assessed"
        if same:
            line = line.replace("max Mach", "max Mach and max q", 1)
        if rocket.upper_motors:   # a stack's: its own max speed, not the flight's (an upper stage goes faster)
            line = line.replace(" (Mach", " of the first burn, the whole stack (Mach", 1)
        lines.append(f"{line}, {point.speed:.0f} m/s, CP {units.to(point.cp, lu):.4g} {lu}")
    if rocket.incomplete:
        return analysis
    margins = (analysis.launch_margin.calibers, analysis.burnout_margin.calibers, fastest.margin_calibers,
               hardest.margin_calibers)
    i = min(range(len(margins)), key=margins.__getitem__)   # (the first smallest, as min of the pairs took it)
    # the words of the governing one alone (the static states' as analysis.analyze says them)
    when = (("at launch", "at burnout")[i] + stability.with_cp_at(analysis.mach) if i < 2 else
            f"at max Mach ({fastest.mach:.2f})" if i == 2 else f"at max q (Mach {hardest.mach:.2f})")
    word, reason = stability.verdict(margins[i], analysis.thresholds, when)
    return changed(analysis, verdict=word, reason=reason)
