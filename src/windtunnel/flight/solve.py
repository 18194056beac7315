"""The flight by scipy's ``solve_ivp`` with events: rail, powered phase, coast to apogee, ejection, descent.

Events find the rail exit, apogee, landing and the moment the descent under canopy has settled at memo
eq. 26's terminal speed (after which ``recovery.settled_descent`` finishes it by eq. 27). scipy is
imported inside the functions, so importing this module stays cheap.
"""
from __future__ import annotations

import math

import numpy as np

from .atmosphere import G0
from .ejection import ejection_time
from .rail import Launch
from .recovery import MAX_DESCENT, settled_descent, terminal_speed
from .vehicle import Vehicle, direction, free_rhs, rail_rhs

ATOL = (1e-6, 1e-6, 1e-7, 1e-7)   # m, m, m/s, m/s


def _event(fn, terminal: bool, sense: float):
    """Mark ``fn`` as a solve_ivp event: whether it stops the integration, and its crossing sense."""
    fn.terminal, fn.direction = terminal, sense
    return fn


def _falling_through(index: int, terminal: bool):
    """An event where state component ``index`` crosses zero downwards: vz (apogee) or z (landing)."""
    return _event(lambda t, y: y[index], terminal, -1.0)


def _first(sol, k: int):
    """(time, state) of event ``k``'s first occurrence."""
    return float(sol.t_events[k][0]), sol.y_events[k][0]


def _burn_step(v: Vehicle) -> float:
    """Largest step while the motor burns: small enough to sample every feature of the thrust curve."""
    return max(v.burn_time / 60.0, 2e-3)


def ascent_events(v: Vehicle, launch: Launch, rtol: float) -> dict:
    """The events of the climb with nothing deployed: rail exit, burnout, apogee (or landing)."""
    from scipy.integrate import solve_ivp
    return _ascent(solve_ivp, v, launch, *direction(launch.angle), rtol)["events"]


def run_solve(rocket, v: Vehicle, launch: Launch, mode: str, delay, cds: float, dt, rtol, main=None,
              after: float = 0.0) -> dict:
    """Rail, burn and coast to the ballistic apogee (flown once), then ejection, descent and landing;
    ``main`` (altitude, C_D·S, delay): a main opening on the way down (dual deploy), ``cds`` the drogue's until
    then; ``after``: the seconds from the first event to the first device's opening (``ejection.first_delay``)."""
    from scipy.integrate import solve_ivp
    ux, uz = direction(launch.angle)
    ascent = _ascent(solve_ivp, v, launch, ux, uz, rtol)
    segments, events = list(ascent["segments"]), dict(ascent["events"])
    events["coast_apogee"] = events.get("apogee")
    if "landing" in events:
        return {"segments": segments, **events}
    t_apogee, y_apogee = events["apogee"]
    ground = _falling_through(1, True)
    t_eject = ejection_time(mode, delay, v.burn_time, t_apogee, after)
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
        watch = main is not None and t_eject is not None   # the main's altimeter, from apogee on
        if watch and y0[1] <= main[0]:   # a main set above the apogee: its event is the apogee
            _main_first(solve_ivp, v, ux, uz, t0, y0, cds, t_eject, rtol, segments, events, main)
            return {"segments": segments, **events}
        sol = solve_ivp(free_rhs(v, ux, uz, False), (t0, stop), y0, method="RK45", rtol=rtol, atol=ATOL,
                        events=[ground] + ([_main_event(main)] if watch else []))
        segments.append((sol.t, sol.y, False))
        t0, y0 = float(sol.t[-1]), sol.y[:, -1]
        if sol.t_events[0].size:
            events["landing"] = _first(sol, 0)
            return {"segments": segments, **events}
        if watch and sol.t_events[1].size:   # it falls through the main's altitude before the drogue opens
            _main_first(solve_ivp, v, ux, uz, *_first(sol, 1), cds, t_eject, rtol, segments, events, main)
            return {"segments": segments, **events}
    events["ejection"] = (t0, y0)
    _descend(solve_ivp, v, ux, uz, t0, y0, cds, rtol, segments, events, main)
    return {"segments": segments, **events}


def _descend(solve_ivp, v: Vehicle, ux, uz, t0, y0, cds, rtol, segments, events, main) -> None:
    """The descent under C_D·S ``cds`` from (t0, y0) to the landing, or to the ``main``'s altitude and on
    under it."""
    if main is not None and y0[1] <= main[0] and y0[3] <= 1e-6:   # already below it, falling: its event is now
        return _open_main(solve_ivp, v, ux, uz, t0, y0, cds, rtol, segments, events, main)
    v.recovery_cds = cds
    found = [_falling_through(3, False), _falling_through(1, True)]   # a late apogee (deployed climbing), landing
    weight = v.mass(t0) * G0
    if cds > 0:
        def settled(t, y):   # within 0.1 % of memo eq. 26's local terminal speed, straight down
            vt = terminal_speed(weight, cds, v.air(y[1])[0])
            return math.hypot(y[2], y[3] + vt) - 1e-3 * vt
        found.append(_event(settled, True, -1.0))
    if main is not None:     # falling through the main's altitude (or below it as a climb under the drogue turns)
        found.append(_main_event(main))
    try:
        sol = solve_ivp(free_rhs(v, ux, uz, True), (t0, t0 + MAX_DESCENT), y0, method="RK45",
                        rtol=rtol, atol=ATOL, events=found)
    finally:
        v.recovery_cds = 0.0
    segments.append((sol.t, sol.y, True))
    if sol.t_events[0].size and "apogee" not in events:
        events["apogee"] = _first(sol, 0)
    if main is not None and sol.t_events[-1].size:
        _open_main(solve_ivp, v, ux, uz, *_first(sol, len(found) - 1), cds, rtol, segments, events, main)
    elif cds > 0 and sol.t_events[2].size and not sol.t_events[1].size:
        end = 0.0 if main is None else main[0]
        segments.append(settled_descent(v.atmosphere, cds, weight, float(sol.t[-1]), sol.y[:, -1], end))
        t1, y1 = float(segments[-1][0][-1]), segments[-1][1][:, -1]
        if main is None:
            events["landing"] = (t1, y1)
        else:
            _open_main(solve_ivp, v, ux, uz, t1, y1, cds, rtol, segments, events, main)
    elif sol.t_events[1].size:
        events["landing"] = _first(sol, 1)
    else:
        raise ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after ejection")


def _main_event(main):
    """The main's event: falling through its altitude, or below it the moment the rocket turns down (OpenRocket's
    DeployEvent.ALTITUDE: below the altitude and descending, after apogee), whatever else has opened."""
    return _event(lambda t, y: y[1] - main[0] if y[3] < 0 else 1.0, True, -1.0)


def _main_first(solve_ivp, v: Vehicle, ux, uz, t, y, first, t_eject, rtol, segments, events, main) -> None:
    """A main whose event (at (t, y)) comes before the first device opens at ``t_eject`` (C_D·S ``first``: a drogue
    on a late charge or a long deployment delay): its altimeter fires it regardless, ``main[2]`` s on, and the
    drogue opens beside it at its own time; each drags from its opening (the main's own C_D·S: ``main[1]``, both,
    less the drogue's), then the descent under both to the landing."""
    cds = 0.0
    for when, name in sorted([(t + main[2], "main"), (t_eject, "ejection")]):
        if when > t:
            v.recovery_cds = cds
            try:
                sol = solve_ivp(free_rhs(v, ux, uz, cds > 0), (t, when), y, method="RK45", rtol=rtol, atol=ATOL,
                                events=[_falling_through(1, True)])
            finally:
                v.recovery_cds = 0.0
            segments.append((sol.t, sol.y, cds > 0))
            if sol.t_events[0].size:   # it lands first
                events["landing"] = _first(sol, 0)
                return
            t, y = float(sol.t[-1]), sol.y[:, -1]
        events[name] = (t, np.asarray(y, dtype=float))
        cds += main[1] - first if name == "main" else first
    _descend(solve_ivp, v, ux, uz, t, y, main[1], rtol, segments, events, None)


def _open_main(solve_ivp, v: Vehicle, ux, uz, t1, y1, cds, rtol, segments, events, main) -> None:
    """From the main's event (falling through its altitude) at (t1, y1): on under C_D·S ``cds`` for its delay
    (OpenRocket's deployDelay, ``main[2]`` s), then the main opens and it descends under it to the landing."""
    if main[2] > 0:
        v.recovery_cds = cds
        try:
            sol = solve_ivp(free_rhs(v, ux, uz, True), (t1, t1 + main[2]), y1, method="RK45", rtol=rtol, atol=ATOL,
                            events=[_falling_through(1, True)])
        finally:
            v.recovery_cds = 0.0
        segments.append((sol.t, sol.y, True))
        if sol.t_events[0].size:   # it lands before the main opens
            events["landing"] = _first(sol, 0)
            return
        t1, y1 = float(sol.t[-1]), sol.y[:, -1]
    events["main"] = (t1, y1)
    _descend(solve_ivp, v, ux, uz, t1, y1, main[1], rtol, segments, events, None)


def _ascent(solve_ivp, v: Vehicle, launch: Launch, ux: float, uz: float, rtol: float) -> dict:
    """Rail, burn and drag-bearing coast to the ballistic apogee: the same whatever the ejection, so cached."""
    key = (launch, rtol)
    if getattr(v, "ascent_key", None) == key:
        return v.ascent
    powered = _powered_phase(solve_ivp, v, launch, ux, uz, rtol)
    segments, events = list(powered["segments"]), dict(powered["events"])
    dense = None
    if "landing" not in events and "apogee" not in events:
        t0, y0 = powered["end"]
        sol = solve_ivp(free_rhs(v, ux, uz, False), (t0, t0 + MAX_DESCENT), y0, method="RK45", rtol=rtol,
                        atol=ATOL, events=[_falling_through(3, True), _falling_through(1, True)],
                        dense_output=True)
        segments.append((sol.t, sol.y, False))
        dense = sol.sol
        if sol.t_events[1].size:
            events["landing"] = _first(sol, 1)
        elif sol.t_events[0].size:
            events["apogee"] = _first(sol, 0)
        else:
            raise ValueError("the rocket never reached apogee")
    v.ascent_key, v.ascent = key, {"segments": segments, "events": events, "dense": dense}
    return v.ascent


def _powered_phase(solve_ivp, v: Vehicle, launch: Launch, ux: float, uz: float, rtol: float) -> dict:
    """The rail and the rest of the burn: segments, events (rail exit, burnout; landing if it crashes)."""
    exit_state = _integrate_rail(solve_ivp, v, launch, ux, uz, v.rail_travel(launch.rail_length))
    if exit_state is None:
        raise ValueError("the rocket never leaves the launch rail")
    t_exit, y, rail_sol = exit_state
    segments = [(rail_sol.t, rail_sol.y, False)] if rail_sol is not None else []
    events = {"rail_exit": (t_exit, np.asarray(y, dtype=float))}
    t0, y0 = t_exit, np.asarray(y, dtype=float)
    if t0 < v.burn_time:
        # The step is capped so the integrator samples every feature of the thrust curve.
        sol = solve_ivp(free_rhs(v, ux, uz, False), (t0, v.burn_time), y0, method="RK45", rtol=rtol,
                        atol=ATOL, events=[_falling_through(3, False), _falling_through(1, True)],
                        max_step=_burn_step(v))
        segments.append((sol.t, sol.y, False))
        if sol.t_events[0].size:
            events["apogee"] = _first(sol, 0)
        t0, y0 = float(sol.t[-1]), sol.y[:, -1]
        if sol.t_events[1].size:
            events["landing"] = _first(sol, 1)
        else:
            events["burnout"] = (t0, y0)
    else:
        events["burnout"] = _state_at(segments, v.burn_time)
    return {"segments": segments, "events": events, "end": (t0, y0)}


def _integrate_rail(solve_ivp, v: Vehicle, launch: Launch, ux: float, uz: float, length: float):
    """Integrate along the rail: (exit time, exit state, solution) or None if the rocket never leaves."""
    if launch.rail_length <= 0:
        return 0.0, np.zeros(4), None
    if not v.can_lift(uz):
        return None
    off_rail = _event(lambda t, y: y[0] * ux + y[1] * uz - length, True, 1.0)
    t_end = v.burn_time + 5.0
    sol = solve_ivp(rail_rhs(v, ux, uz), (0.0, t_end), [0.0, 0.0, 0.0, 0.0], method="RK45", rtol=1e-7,
                    atol=ATOL, events=[off_rail], max_step=_burn_step(v))
    if not sol.t_events[0].size:
        return None
    return _first(sol, 0) + (sol,)


def _state_at(segments, t: float):
    for ts, ys, _ in segments:
        if ts[0] <= t <= ts[-1]:
            return t, np.array([np.interp(t, ts, ys[i]) for i in range(4)])
    ts, ys, _ = segments[-1]
    return float(ts[-1]), ys[:, -1]
