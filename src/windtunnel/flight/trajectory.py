"""The flight: launch rail, powered flight, coast, ejection, recovery descent and landing.

Three methods. ``method="rigid"`` (rigid.py; the CLI's default) flies the rocket as a rigid body in three
dimensions with pitch and yaw in the wind of ``Launch.wind``: its normal force at CP(α), its pitch inertia
and damping, weathercocking, drift under the canopy and the dynamic-stability figures. In still air on a
vertical rail it flies the point mass below. ``method="point"`` (the default of this function) is the
memo's general equations of motion (eqs. 28–35) for a point mass that keeps its nose along its path (zero
angle of attack, as the memo assumes), in two dimensions and still air:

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
negligible for model rockets).

This module is ``fly()`` and the façade: the pieces live beside it, and their public names are importable
from here.

    vehicle.py     thrust, mass and drag of the rocket; the equations of motion on and off the rail
    rail.py        Launch, RailExit, the scipy-free rail phase and ``add_rail_exit`` (what ``analyze`` uses)
    recovery.py    the recovery device's C_D·S, memo eq. 26's terminal speed, the settled descent (eq. 27)
    ejection.py    when the recovery deploys: the delay flown, apogee or never
    solve.py       the solve_ivp flight with events (ascent, powered phase, descent)
    memo_steps.py  the memo's fixed-step recipe (``method="memo"``)
    lockstep.py    the checks' flights of a sweep chunk's variants at once (landings.py: their recovery flights)
    results.py     Flight, Event and Dynamics, and their assembly from a run
    wind.py        the wind: profile with height and seeded gusts
    body.py        the rigid body's forces and moments (CN(α) at CP(α), damping), the stability figures
    rigid.py       the rigid flight: rail, Dormand–Prince ascent with events, drift under the canopy
    rigid_lockstep.py  a sweep chunk's staged rigid flights flown together, phase by phase
    rigid_phases.py    their rail phases, free flights and descents in lock-step on columns
"""
from __future__ import annotations

import dataclasses
import math

from ..model import Rocket
from .atmosphere import G0
from .ejection import (booster_passed_over, first_delay, flyable_delay, live_delay, main_alone, main_deployment,
                       plan_ejection)
from .memo_steps import climb, run_memo
from .rail import RAIL_SPEED_GUIDELINE, Launch, RailExit, add_rail_exit, rail_exit
from .recovery import MAX_DESCENT, device_cds, recovery_cds, terminal_speed
from .results import DEPLOYMENT_SPEED_WARNING, Event, Flight, assemble, drag_table
from .body import FAST_TOP
from .rigid import RigidFlight, drive, run_rigid_steps
from .rigid import dynamics as rigid_dynamics
from .solve import ATOL, ascent_events, run_solve
from .vehicle import Vehicle, structure_mass, vehicle_of

__all__ = ["ATOL", "DEPLOYMENT_SPEED_WARNING", "Event", "Flight", "Launch", "MAX_DESCENT", "RAIL_SPEED_GUIDELINE",
           "RailExit", "add_rail_exit", "drag_table", "fly", "rail_exit", "recovery_cds", "structure_mass",
           "terminal_speed"]


METHODS = ("rigid", "point", "memo")
# Below this Mach nothing a rigid flight's dynamics and C_D table work out can raise (the fin CP's refusal of
# stubby fins starts at aero/supersonic.CP_SUBSONIC_END, 0.5; the transonic drag's at drag.MACH_LIMIT): a
# ``recovery_only`` rigid flight slower than it leaves them out
QUIET_MACH = 0.45


def fly(rocket: Rocket, launch: Launch = Launch(), drag=None, eject: str | None = None, delay: float | None = None,
        method: str = "point", dt: float = 0.005, rtol: float = 1e-7, launch_cg: float | None = None,
        start=None, vehicle: Vehicle | None = None, descent_cds: float | None = None,
        recovery_only: bool = False, roll: float | None = None) -> Flight:
    """Fly ``rocket`` from the launch rail to landing; a pure function of the rocket and the conditions.

    ``method``: "rigid" (pitch and yaw in the wind of ``launch.wind``, rigid.py), "point" (a point mass
    whose nose follows its path in still air, solve.py) or "memo" (the memo's fixed steps, memo_steps.py).

    ``drag``: a ``drag.DragModel`` (default: built from the rocket) or ``drag.ConstantDrag`` (a measured C_D).
    ``eject``: None (the recovery's own deployment event: apogee, else the motor's delay as below),
    "delay" (the motor's delay: ``delay``, else the design's, else the best one it offers),
    "apogee" (a plugged motor with electronic deployment) or "none".
    ``start``: (t, rigid 12-state) to fly on from instead of the launch rail (staging.py: an upper stage
    at separation, t on its own motor's clock); rigid method only.
    ``vehicle``: the rocket's ``Vehicle`` (vehicle.vehicle_of) in ``launch``'s air, instead of ``drag``: shared
    with the other flights of one assessment (``checks.assess``), it keeps what they have in common.
    ``descent_cds``: the C_D·S it comes down on from the ejection instead of its recovery's: a tumbling spent
    stage's (flight/spent.py).
    ``recovery_only``: a flight only its events and recovery figures are read of (``results.assemble``: the
    checks' recovery flight; a rigid one's spent stage, flight/spent.py, also without its dynamics where they
    cannot raise: ``QUIET_MACH``).
    ``roll``: the rigid flight's Barrowman extra roll (flight/body.py ``most_restoring_roll``: the roll turning it
    most into a crosswind); None: the analysis's, the least stable.
    """
    return drive(fly_steps(rocket, launch, drag, eject, delay, method, dt, rtol, launch_cg, start, vehicle,
                           descent_cds, recovery_only, roll=roll))


def fly_steps(rocket: Rocket, launch: Launch = Launch(), drag=None, eject: str | None = None,
              delay: float | None = None, method: str = "point", dt: float = 0.005, rtol: float = 1e-7,
              launch_cg: float | None = None, start=None, vehicle: Vehicle | None = None,
              descent_cds: float | None = None, recovery_only: bool = False, checks_only: bool = False,
              nose_first: bool = False, roll: float | None = None, body=None):
    """``fly`` as steps (``rigid.drive``): a rigid flight's phases (rail, free flights, descent) asked of it.
    ``checks_only``: a rigid flight only analyze's checks read (a staged design's last upper stage in a sweep's
    row): where nothing left out can raise (``QUIET_MACH``), without its C_D table and with the first of its
    dynamics' stability figures alone. ``nose_first``: a rigid flight with its axis held along its airspeed
    until its device opens (``nose_first.py``: a spent stage with no corrective moment of its own). ``body``: the
    rigid flight's ``body.RigidBody`` (a ``NoseFirstBody`` for ``nose_first``), built beforehand (spent.py)."""
    if recovery_only and method == "memo" and vehicle is not None and (drag, eject, delay, start, descent_cds) == (
            None,) * 5 and (kept := vehicle.kept.get(recovery_key(launch, dt))) is not None:
        return kept   # flown with its sweep chunk's (landings.py) as below, having passed the checks below
    if rocket.motor is None:
        raise ValueError(f"the design has no motor: a flight needs one ({rocket.where_a_motor_goes})")
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r} ({', '.join(METHODS)})")
    if start is not None and method != "rigid":
        raise ValueError(f"a flight from a given state (an upper stage) needs the rigid method, not {method}")
    warnings: list[str] = []
    if method != "rigid" and not launch.wind.calm:
        warnings.append(f"the {method} flight is flown in still air: the wind needs --method rigid")
    if vehicle is not None and (drag is not None or vehicle.atmosphere != launch.atmosphere):
        raise ValueError("a flight's vehicle brings its own drag, in the launch's air")
    v = vehicle or vehicle_of(rocket, launch.atmosphere, drag)
    if start is None and v.thrusts and max(v.thrusts) <= v.launch_mass * G0 * math.cos(launch.angle):
        raise ValueError(f"the motor's peak thrust {max(v.thrusts):.1f} N never exceeds the rocket's weight "
                         f"{v.launch_mass * G0:.1f} N: it cannot lift off")
    body = RigidFlight(rocket, v, launch, start, nose_first, roll, body) if method == "rigid" else None
    mode, chosen, cds, main, first, after = ejection_plan(rocket, v, launch, method, eject, delay, descent_cds, dt,
                                                          rtol, body, warnings)
    if body is not None:
        run = yield from run_rigid_steps(rocket, v, launch, mode, chosen, first, body, main, after)
        quiet = None   # the flight without what nothing reads, when nothing left out could raise
        if recovery_only or checks_only:
            quiet = assemble(rocket, v, launch, run, mode, chosen, cds, method, list(warnings), launch_cg, first,
                             after, recovery_only, with_cd_table=False)
            if float(quiet.mach.max()) >= QUIET_MACH:
                quiet = None   # (the whole flight below, to raise where its dynamics or C_D table raise)
            elif recovery_only:
                return quiet
        flight = quiet if quiet is not None else assemble(rocket, v, launch, run, mode, chosen, cds, method,
                                                          warnings, launch_cg, first, after)
        extra = rigid_dynamics(flight, body, run, every_figure=quiet is None)
        notes = ((extra.tumbled,) if extra.tumbled else ()) + flight.warnings
        if flight.max_mach > FAST_TOP:
            notes += (f"above Mach {FAST_TOP:g} the rigid flight holds the fins' lift and CP at their Mach "
                      f"{FAST_TOP:g} values (the margins and the dynamic-stability figures use the exact Mach)",)
        return dataclasses.replace(flight, warnings=notes, dynamics=extra)
    runner = run_memo if method == "memo" else run_solve
    run = runner(rocket, v, launch, mode, chosen, first, dt, rtol, main, after)
    return assemble(rocket, v, launch, run, mode, chosen, cds, method, warnings, launch_cg, first, after,
                    recovery_only)


def recovery_key(launch: Launch, dt: float) -> tuple:
    """The checks' recovery flight's key in ``Vehicle.kept``: ``fly(method="memo", dt=dt, recovery_only=True)``
    from ``launch`` with the recovery's own ejection (its ``launch_cg`` is not read of such a flight)."""
    return ("recovery flight", launch, dt)


def ejection_plan(rocket: Rocket, v: Vehicle, launch: Launch, method: str, eject, delay, descent_cds, dt: float,
                  rtol: float, body, warnings: list) -> tuple:
    """``fly``'s (mode, delay, C_D·S it lands under, the main's deployment, the first device's C_D·S, the seconds
    from the first event to its opening), the best delay flown out when the design asks for it."""
    mode, chosen = plan_ejection(rocket, eject, delay, warnings)
    cds = recovery_cds(rocket) if descent_cds is None else descent_cds
    # Dual deploy: the drogue (or nothing) from the first event, the main from its altitude on the way down.
    main = main_deployment(rocket) if mode != "none" and descent_cds is None else None
    first = cds if main is None else device_cds(rocket.drogue)
    after = first_delay(rocket) if descent_cds is None else 0.0   # the first device's deployDelay (OpenRocket)
    if rocket.recovery is None and descent_cds is None:
        warnings.append("no [recovery] in the design: the rocket falls ballistically after ejection")
    if mode == "apogee" and eject is None and (live := live_delay(rocket)) is not None and \
            _charge_first(rocket, v.burn_time + live, _ballistic_apogee(method, rocket, v, launch, dt, rtol, body)):
        # the motor's own charge fires before the electronics' event and deploys the recovery (a dual deploy's
        # drogue; a main alone, pushed out at once: ejection.charged_main) there: electronics do not stop it
        mode, chosen = "charge", live
        if main is not None and rocket.drogue is None:
            main, first, cds, after = None, cds, cds, 0.0
    if mode == "best":
        # Fly to the ballistic apogee first (no ejection), then fly the offered delay closest to it.
        ideal = _ballistic_apogee(method, rocket, v, launch, dt, rtol, body)[0] - v.burn_time - after
        chosen = flyable_delay(rocket, ideal)   # (never a booster's 0 s for a single stage with a recovery)
        mode = "delay"
        warnings.append(f"no delay given: flying {chosen:g} s, the {rocket.motor.motor.designation} delay "
                        f"closest to apogee{booster_passed_over(rocket, chosen, ideal)}"
                        + (f"; its delays are {rocket.motor.motor.delays_from}" if rocket.motor.motor.delays_from
                           else ""))
    return mode, chosen, cds, main, first, after


def _charge_first(rocket: Rocket, fires: float, apogee: tuple[float, float]) -> bool:
    """Whether a live charge at ``fires`` (s) comes before the device's own event, the ballistic ``apogee`` (t, z):
    apogee itself, or for a main alone (``ejection.main_alone``) its altitude on the way down, reached no sooner
    than a drag-free fall from the apogee (t = √(2h/g), a lower bound: drag slows the fall) and its delay after it.
    (A charge later than that bound, but before a slowed fall reaches the altitude, is flown as set;
    checks.live_charge judges it against the flown main.)"""
    t_top, z_top = apogee
    if not main_alone(rocket):
        return fires < t_top
    rec = rocket.recovery
    return fires < t_top + math.sqrt(2.0 * max(z_top - rec.deploy_altitude, 0.0) / G0) + rec.deploy_delay


def _ballistic_apogee(method: str, rocket: Rocket, v: Vehicle, launch: Launch, dt: float,
                      rtol: float, body: RigidFlight | None) -> tuple[float, float]:
    """(when, how high) the climb would peak with no ejection (for the best delay); the landing (t, 0) if it never
    turns."""
    if method == "memo":   # the memo's climb to apogee, kept on ``v`` for the flight that follows ([x, z, vx, vz])
        c = climb(v, launch, dt)
        n, landed = c.until(-math.inf)
        if landed:
            return c.t[n], 0.0
        t, state = c.event("apogee")
        return t, float(state[1])
    if body is not None:  # the rigid ascent, cached on ``body`` for the flight that follows ([x, y, z, …])
        events, z = body.ascent()[1], 2
    else:                  # the solve_ivp ascent, cached on ``v`` for the flight that follows ([x, z, vx, vz])
        events, z = ascent_events(v, launch, rtol), 1
    if "apogee" not in events:
        return events["landing"][0], 0.0
    return events["apogee"][0], float(events["apogee"][1][z])
