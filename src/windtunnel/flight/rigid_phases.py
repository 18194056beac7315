"""Whole phases of rigid flights flown together: a sweep chunk's rail phases, and descents under their devices, in
calm air.

A flight written as steps (``rigid.drive``) asks its rail phase and its descent each as one phase (``rigid.Rail``,
``rigid.Descent``); ``fly_together`` (rigid_lockstep.py) hands those of its flights to ``phases_together`` once
every flight waits for one. ``rails_together`` flies the rail phases in lock-step as ``RigidFlight.rail`` steps
each (``body.RailRows``; the rail exit's crossing each one's own scalar code), the same way as these descents.
``descents_together`` flies them in lock-step: each step of ``RigidFlight.descent`` (the derivative at the step's
start by ``body.FallRows``, its sample, the settled test, the step's length, the RK4 step) on columns, one per
descent, in the descent's order of operations (numpy's +, −, ×, ÷ and square roots round as Python's floats do; the
squares ``descent`` takes as ``x ** 2``, libm's pow, are taken so here too). What befalls one descent (settling into
the closed form, crossing the apogee or the ground, an error) is the descent's own scalar code on the same numbers.
So each descent is ``RigidFlight.descent``'s to the bit; a step that overflows, divides by zero or comes out NaN
(where Python's floats raise or go on their own way) has them all flown alone instead, from their start.
"""
from __future__ import annotations

import math

import numpy as np

from .body import FallRows, RailRows
from .recovery import MAX_DESCENT, terminal_speed
from .rigid import DESCENT_STEP, RAIL_STEP, SETTLED, Descent, Rail, _crossing, axial_acceleration
from .vehicle import MIN_TRAVEL, rail_travel


def phases_together(phases: list) -> list:
    """What each of ``phases`` (``rigid.Rail``, ``rigid.Descent``) is sent: its value, or the exception it raised."""
    out: list = [None] * len(phases)
    flown: set = set()
    for kind, together in ((Rail, rails_together), (Descent, descents_together)):
        these = [n for n, phase in enumerate(phases) if type(phase) is kind and phase.together]
        if these:
            for n, result in zip(these, together([phases[n] for n in these])):
                out[n] = result
            flown.update(these)
    for n in sorted(set(range(len(phases))) - flown):
        out[n] = _alone(phases[n])
    return out


def _alone(phase):
    try:
        return phase.alone()
    except Exception as exc:   # noqa: BLE001 — thrown into its flight, where it asked the phase
        return exc


def descents_together(descents: list) -> list:
    """Each of ``descents`` (``rigid.Descent``, each ``together``) flown: None, or the exception it raised."""
    try:
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            flown = _descend(descents)
    except Exception:   # noqa: BLE001 — a float that overflowed, was divided by zero or came out NaN: each alone
        return [_alone(d) for d in descents]
    times, states, extras, ends, apogees = flown
    return [_finish(d, end, apogees.get(n), times[:, n], states[:, :, n], extras[:, :, n])
            for n, (d, end) in enumerate(zip(descents, ends))]


def _rk4_columns(fn, t: np.ndarray, s: np.ndarray, h: np.ndarray, k1: np.ndarray) -> np.ndarray:
    """``rigid._rk4`` on columns (``fn``: a ``FallRows`` or ``RailRows``), its sums in its order."""
    half = 0.5 * h
    k2 = fn(t + half, s + half * k1)
    k3 = fn(t + half, s + half * k2)
    k4 = fn(t + h, s + h * k3)
    return s + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)


def _squares(x: np.ndarray) -> np.ndarray:
    """``x ** 2`` of each element as Python takes it (libm's pow: not always x · x to the last bit)."""
    return np.array([v ** 2 for v in x.tolist()])


def _descend(descents: list) -> tuple:
    """The lock-step: (times (steps, descents), states (steps, 12, descents), the samples' (acceleration, Mach,
    axial acceleration) (steps, 3, descents), how each ended: ("settled", step, t, state, weight, its body's
    ``last``), ("landed", step, landing, its sample) or ("error", exception, its body's ``last``); the apogees crossed
    on the way)."""
    flights = [d.flight for d in descents]
    bodies = [f.body for f in flights]
    cds = [d.cds for d in descents]
    rows = FallRows(bodies, cds)
    weights = [b.thrust_and_mass(d.t)[1] * 9.80665 for b, d in zip(bodies, descents)]
    weight = np.array(weights)
    limit = np.array([MAX_DESCENT + f.v.burn_time for f in flights])
    gx, gy = rows.mean
    t = np.array([d.t for d in descents], dtype=float)
    s = np.array([d.s for d in descents], dtype=float).T
    live = np.ones(len(descents), dtype=bool)
    ends: list = [None] * len(descents)
    apogees: dict = {}   # a descent's apogee crossed on the way (ejected before it)
    times, states, extras = [], [], []
    while live.any():
        step = len(times)
        k1 = rows(t, s)
        airspeed, a, rho = rows.seen
        accel = np.sqrt(_squares(k1[3]) + _squares(k1[4]) + _squares(k1[5]))
        speed = np.sqrt(_squares(s[3]) + _squares(s[4]) + _squares(s[5]))   # axial_acceleration along the path
        moving = speed > 1e-9
        path = np.where(moving, s[3:6] / np.where(moving, speed, 1.0), s[6:9])
        times.append(t)
        states.append(s)
        extras.append((accel, airspeed / a, k1[3] * path[0] + k1[4] * path[1] + k1[5] * path[2]))
        # settled: the exact test (the atmosphere's density) where the table's density puts it within reach
        near = np.sqrt(2.0 * weight / (rows.cds * rho))
        off = np.sqrt((s[3] - gx) ** 2 + (s[4] - gy) ** 2 + (s[5] + near) ** 2)
        for n in np.flatnonzero(live & (s[2] > 0) & (off < 2.0 * SETTLED * near)).tolist():
            z, vx, vy, vz = s[2:6, n].tolist()
            vt = terminal_speed(weights[n], cds[n], flights[n].v.air(max(z, -500.0))[0])
            mx, my, _ = bodies[n].wind_mean(z)
            if math.sqrt((vx - mx) ** 2 + (vy - my) ** 2 + (vz + vt) ** 2) < SETTLED * vt and z > 0:
                live[n] = False
                ends[n] = ("settled", step, float(t[n]), s[:, n].tolist(), weights[n],
                           (0.0, float(airspeed[n]), float(a[n])))
        wind = np.sqrt(_squares(s[3] - gx) + _squares(s[4] - gy) + _squares(s[5] - 0.0))   # _descent_step
        h = np.where(accel == 0.0, DESCENT_STEP, np.minimum(DESCENT_STEP, 0.1 * np.maximum(wind, 5.0)
                                                              / np.where(accel == 0.0, 1.0, accel)))
        s1 = _rk4_columns(rows, t, s, h, k1)
        airspeed, a, _ = rows.seen   # (k4's: a descent that ends in an error leaves its body's ``last`` so)
        for n in np.flatnonzero(live & (~np.isfinite(s1).all(axis=0) | (np.abs(s1[2]) > 1e6))).tolist():
            live[n] = False
            ends[n] = ("error", ValueError("the descent under the recovery device diverges with its fixed time "
                                           "step (deployed at high speed: try --eject apogee or a longer --delay)"),
                       (0.0, float(airspeed[n]), float(a[n])))
        peaks = live & (s[5] > 0) & (s1[5] <= 0)
        lands = live & (s1[2] <= 0) & (s1[5] < 0)
        for n in np.flatnonzero(peaks | lands).tolist():
            ends[n] = _crossed(descents[n], apogees, n, bool(peaks[n]), bool(lands[n]), step, float(t[n]),
                               s[:, n].tolist(), k1[:, n].tolist(), float(h[n]), s1[:, n].tolist())
            live[n] = ends[n] is None
        t1 = t + h
        for n in np.flatnonzero(live & (t1 > limit)).tolist():
            live[n] = False
            ends[n] = ("error", ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after launch"),
                       (0.0, float(airspeed[n]), float(a[n])))
        t, s = np.where(live, t1, t), np.where(live, s1, s)
    return np.array(times), np.array(states), np.array(extras), ends, apogees


def _crossed(d: Descent, apogees: dict, n: int, peaks: bool, lands: bool, step: int, t: float, s: list, k1: list,
             h: float, s1: list):
    """A step of descent ``n`` that crosses its apogee (``peaks``; into ``apogees``, unless it has one) or the
    ground (``lands``), as ``descent`` takes it: its end ("landed", …; or "error", …), or None if it goes on."""
    fn = d.flight.body.descent_of(d.cds)
    try:
        if peaks and "apogee" not in d.events and n not in apogees:
            tau, se = _crossing(fn, t, s, k1, h, s[5], s1[5], lambda y: y[5])
            apogees[n] = (t + tau, np.array(se[:6]))
        if not lands:
            return None
        tau, se = _crossing(fn, t, s, k1, h, s[2], s1[2], lambda y: y[2])
        k = fn(t + tau, se)
        alpha, airspeed, a = d.flight.body.last
        sample = (t + tau, se, (math.sqrt(k[3] ** 2 + k[4] ** 2 + k[5] ** 2), airspeed / a, alpha,
                                axial_acceleration(se, k, True)))
    except Exception as exc:   # noqa: BLE001 — its descent's own error
        return "error", exc, d.flight.body.last
    return "landed", step, (t + tau, np.array(se[:6])), sample


def _finish(d: Descent, end: tuple, apogee, times: np.ndarray, states: np.ndarray, extras: np.ndarray):
    """Descent ``d``'s samples (its columns of the lock-step's) and events (``apogee``: crossed on the way) put
    where ``descent`` puts them."""
    if apogee is not None:
        d.events["apogee"] = apogee
    if end[0] == "error":
        d.flight.body.last = end[2]
        return end[1]
    m = end[1] + 1   # its samples: those of the steps up to its last
    t, full = times[:m], states[:m].T.copy()
    accel, mach, axial = extras[:m].T
    extra = np.array([accel, mach, np.zeros(m), axial])
    events, flight = d.events, d.flight
    if end[0] == "landed":
        _, _, landing, (tl, sl, row) = end
        t, full, extra = np.append(t, tl), np.column_stack([full, sl]), np.column_stack([extra, row])
        events["landing"] = landing
        d.rec.segments.append((t, full[:6], True, extra, full))
        return None
    _, _, t0, s0, weight, last = end
    d.rec.segments.append((t.copy(), full[:6], True, extra, full))
    flight.body.last = last
    flight._settled(d.rec, t0, s0, d.cds, weight, events, 0.0)
    return None


def rails_together(rails: list) -> list:
    """Each of ``rails`` (``rigid.Rail``, each ``together``) flown: (time, state) at its exit, None if it never
    leaves, or the exception it raised."""
    try:
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            times, states, extras, ends = _ride(rails)
    except Exception:   # noqa: BLE001 — a float that overflowed, was divided by zero or came out NaN: each alone
        return [_alone(r) for r in rails]
    out = []
    for n, (r, (how, step, result)) in enumerate(zip(rails, ends)):
        rec = r.rec   # its samples, as ``_sample`` adds them
        rec.t += times[:step + 1, n].tolist()
        rec.s += states[:step + 1, :, n].tolist()
        rec.extra += extras[:step + 1, :, n].tolist()
        if how == "none":
            r.flight.body.last = result
        out.append(result if how == "exit" else None)
    return out


def _ride(rails: list) -> tuple:
    """The rails' lock-step: (times (steps, rails), states (steps, 12, rails), samples (steps, 4, rails), how each
    ended: ("exit", step, (time, state) or the exception its crossing raised), or ("none", step, its body's
    ``last``): it never leaves)."""
    flights = [r.flight for r in rails]
    rows = RailRows([f.body for f in flights], [f.rail_dir for f in flights])
    ux, uy, uz = rows.u
    travel = np.array([max(rail_travel(f.rocket, f.launch.rail_length), MIN_TRAVEL) for f in flights])
    burn = np.array([f.v.burn_time for f in flights])
    h_max = [min(RAIL_STEP, max(f.v.burn_time / 100.0, 1e-4)) for f in flights]
    t = np.zeros(len(rails))
    s = np.zeros((12, len(rails)))
    s[6:9] = rows.u
    live = t < burn + 5.0
    ends: list = [None if go else ("none", -1, flights[n].body.last) for n, go in enumerate(live.tolist())]
    times, states, extras = [], [], []
    while live.any():
        step = len(times)
        k1 = rows(t, s)
        alpha, airspeed, a = rows.seen
        times.append(t)
        states.append(s)
        extras.append((np.sqrt(_squares(k1[3]) + _squares(k1[4]) + _squares(k1[5])), airspeed / a, alpha,
                       k1[3] * s[6] + k1[4] * s[7] + k1[5] * s[8]))
        h = np.array([min(cap, f._next_knot(tn) - tn) for cap, f, tn in zip(h_max, flights, t.tolist())])
        s1 = _rk4_columns(rows, t, s, h, k1)
        alpha, airspeed, a = rows.seen   # (k4's: a rail phase that never ends leaves its body's ``last`` so)
        for n in np.flatnonzero(live & (s1[0] * ux + s1[1] * uy + s1[2] * uz - travel >= 0)).tolist():
            live[n] = False
            ends[n] = ("exit", step, _exit(flights[n], float(travel[n]), float(t[n]), s[:, n].tolist(),
                                           k1[:, n].tolist(), float(h[n]), s1[:, n].tolist()))
        t1 = t + h
        stop = live & (((t1 > burn) & (s1[3] * ux + s1[4] * uy + s1[5] * uz <= 0)) | ~(t1 < burn + 5.0))
        for n in np.flatnonzero(stop).tolist():
            live[n] = False
            ends[n] = ("none", step, (float(alpha[n]), float(airspeed[n]), float(a[n])))
        t, s = np.where(live, t1, t), np.where(live, s1, s)
    return np.array(times), np.array(states), np.array(extras), ends


def _exit(flight, travel: float, t: float, s: list, k1: list, h: float, s1: list):
    """The rail exit within a step of ``flight`` (from (t, s), to s1), as ``RigidFlight.rail`` finds it: (time,
    state), or the exception it raised."""
    ux, uy, uz = flight.rail_dir
    body = flight.body

    def along(y):
        return y[0] * ux + y[1] * uy + y[2] * uz - travel
    try:
        tau, se = _crossing(lambda tn, y: body.rail(tn, y, ux, uy, uz), t, s, k1, h, along(s), along(s1), along)
    except Exception as exc:   # noqa: BLE001 — its rail phase's own error
        return exc
    return t + tau, se
