"""Whole phases of rigid flights flown together: a sweep chunk's rail phases, free flights and descents under their
devices, in calm air.

A flight written as steps (``rigid.drive``) asks its rail phase, each free-flight phase and its descent as one phase
(``rigid.Rail``, ``rigid.Free``, ``rigid.Descent``); ``fly_together`` (rigid_lockstep.py) hands those its flights ask
to ``phases_together``, which flies those of each kind in lock-step: every step of the phase's own loop
(``RigidFlight.rail``, ``RigidFlight.dp45_steps``, ``RigidFlight.descent``) on columns, one per flight, in that
loop's order of operations: the derivatives by ``body.RailRows``, ``body.FreeRows`` and ``body.FallRows``, the
samples, the step's length (and error control), the RK4 or Dormand–Prince step (numpy's +, −, ×, ÷ and square
roots round as Python's floats do; what the loop takes as ``x ** 2`` or another power, libm's pow, is taken so here
too).
What befalls one flight (its rail exit, apogee or landing crossed, a settled descent's closed form, an error) is its
phase's own scalar code on the same numbers. So each flight's numbers are those it flies alone, to the bit. Where a
step overflows, divides by zero or comes out NaN on columns (where Python's floats raise or go on their own way),
a free-flight step is taken body by body, and a rail phase or a descent is flown alone, from its start.
"""
from __future__ import annotations

import math

import numpy as np

from .atmosphere import G0, Atmosphere
from .body import FallRows, FreeRows, RailRows, powers, squares
from .recovery import MAX_DESCENT, terminal_speed
from .rigid import (_ATOL, _DP_A, _DP_B, _DP_C, _DP_E, BURN_STEP, COAST_STEP, DESCENT_STEP, RAIL_STEP, RTOL, SETTLED,
                    SETTLED_HEIGHTS, Descent, Free, Rail, _crossing, _dp45, _drag_time, _normalise, _with_column,
                    axial_acceleration, own_atmosphere)
from .vehicle import MIN_TRAVEL, rail_travel

_TOLERANCE = np.array(_ATOL)[:, None]   # per state component, as _dp45 takes them

REBUILD = 0.7   # the free flights' columns are gathered anew once fewer than this share of them still fly


def phases_together(phases: list, kept: dict | None = None) -> list:
    """What each of ``phases`` (``rigid.Rail``, ``rigid.Free``, ``rigid.Descent``) is sent: its value, or the exception
    it raised. ``kept``: what the rounds of one set of flights keep from one round to the next (``fly_together``'s:
    the free flights' ``FreeRows``, ``frees_together``)."""
    out: list = [None] * len(phases)
    flown: set = set()
    for kind, together in ((Rail, rails_together), (Free, frees_together), (Descent, descents_together)):
        these = [n for n, phase in enumerate(phases) if type(phase) is kind and phase.together]
        if these:
            asked = [phases[n] for n in these]
            for n, result in zip(these, together(asked, kept) if kind is Free else together(asked)):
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
    settling: list = []
    results = [_finish(d, end, apogees.get(n), times[:, n], states[:, :, n], extras[:, :, n], settling)
               for n, (d, end) in enumerate(zip(descents, ends))]
    _settle_together(settling)
    return results


def _dp45_columns(fn, t, s, h, k1):
    """``_dp45`` on columns (``fn``: a ``FreeRows``): (new states, their derivatives, each column's error as a
    float)."""
    (a21,), (a31, a32), (a41, a42, a43), (a51, a52, a53, a54), (a61, a62, a63, a64, a65) = _DP_A
    c2, c3, c4, c5, c6 = _DP_C
    b1, _, b3, b4, b5, b6 = _DP_B
    e1, _, e3, e4, e5, e6, e7 = _DP_E
    k2 = fn(t + c2 * h, s + (h * a21) * k1, False)   # (only the last evaluation's α and airspeed are kept)
    k3 = fn(t + c3 * h, s + h * (a31 * k1 + a32 * k2), False)
    k4 = fn(t + c4 * h, s + h * (a41 * k1 + a42 * k2 + a43 * k3), False)
    k5 = fn(t + c5 * h, s + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), False)
    k6 = fn(t + c6 * h, s + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), False)
    new = s + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6)
    k7 = fn(t + h, new)
    scaled = np.abs(h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7)) / (_TOLERANCE + RTOL * np.abs(new))
    err = scaled.max(axis=0).tolist()
    for n in np.flatnonzero(np.isnan(scaled).any(axis=0)).tolist():   # Python's max of them, in their order
        err[n] = max(scaled[:, n].tolist())
    return new, k7, err


def _rk4_columns(fn, t: np.ndarray, s: np.ndarray, h: np.ndarray, k1: np.ndarray) -> np.ndarray:
    """``rigid._rk4`` on columns (``fn``: a ``FallRows`` or ``RailRows``), its sums in its order."""
    half = 0.5 * h
    k2 = fn(t + half, s + half * k1)
    k3 = fn(t + half, s + half * k2)
    k4 = fn(t + h, s + h * k3)
    return s + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)


def _descend(descents: list) -> tuple:
    """The lock-step: (times (steps, descents), states (steps, 12, descents), the samples' (acceleration, Mach,
    axial acceleration) (steps, 3, descents), how each ended: ("settled", step, t, state, weight, its body's
    ``last``), ("landed", step, landing, its sample) or ("error", exception, its body's ``last``); the apogees crossed
    on the way)."""
    flights = [d.flight for d in descents]
    bodies = [f.body for f in flights]
    cds = [d.cds for d in descents]
    rows = FallRows(bodies, cds)
    weights = [b.thrust_and_mass(d.t)[1] * G0 for b, d in zip(bodies, descents)]
    weight = np.array(weights)
    limit = np.array([MAX_DESCENT + f.v.burn_time for f in flights])
    gx, gy = rows.mean
    still = not (gx.any() or gy.any())   # no mean wind: _descent_step's airspeed is the speed (x − 0.0 is x)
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
        accel = np.sqrt(squares(k1[3]) + squares(k1[4]) + squares(k1[5]))
        speed = np.sqrt(squares(s[3]) + squares(s[4]) + squares(s[5]))   # axial_acceleration along the path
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
        wind = speed if still else np.sqrt(squares(s[3] - gx) + squares(s[4] - gy) + squares(s[5] - 0.0))
        h = np.where(accel == 0.0, DESCENT_STEP, np.minimum(DESCENT_STEP, 0.1 * np.maximum(wind, 5.0)
                                                              / np.where(accel == 0.0, 1.0, accel)))
        drag = np.sqrt(squares(k1[3]) + squares(k1[4]) + squares(k1[5] + G0))   # (_descent_step's)
        h = np.where(drag == 0.0, h, np.minimum(h, _drag_time(wind, np.where(drag == 0.0, 1.0, drag))))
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


def _finish(d: Descent, end: tuple, apogee, times: np.ndarray, states: np.ndarray, extras: np.ndarray,
            settling: list):
    """Descent ``d``'s samples (its columns of the lock-step's) and events (``apogee``: crossed on the way) put
    where ``descent`` puts them; one that settled is put in ``settling`` (d, t, state, weight) for its closed form."""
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
        t, full, extra = np.append(t, tl), _with_column(full, sl), _with_column(extra, row)
        events["landing"] = landing
        d.rec.segments.append((t, full[:6], True, extra, full))
        return None
    _, _, t0, s0, weight, last = end
    d.rec.segments.append((t.copy(), full[:6], True, extra, full))
    flight.body.last = last
    settling.append((d, t0, s0, weight))
    return None


def _settle_together(settling: list) -> None:
    """The settled descents' closed forms to the ground (``RigidFlight._settled``, after each one's lock-step
    samples) on columns, one per descent, of each atmosphere together: its operations elementwise. One whose air is
    not its atmosphere's own, or whose height step is 0 (linspace's other branch), alone."""
    groups: dict = {}
    for item in settling:
        d, t0, s0, weight = item
        atmosphere = own_atmosphere(d.flight.v)
        if atmosphere is not None and (0.0 - s0[2]) / (SETTLED_HEIGHTS - 1) != 0.0:
            groups.setdefault(atmosphere, []).append(item)
        else:
            d.flight._settled(d.rec, t0, s0, d.cds, weight, d.events, 0.0)
    for atmosphere, items in groups.items():
        _settle_columns(atmosphere, items)


def _settle_columns(atmosphere: Atmosphere, items: list) -> None:
    """``_settle_together``'s closed forms of the descents in one ``atmosphere`` (calm: one mean wind each)."""
    descents = [d for d, _, _, _ in items]
    t0 = np.array([t for _, t, _, _ in items])
    s0 = np.array([s for _, _, s, _ in items]).T
    weight, cds = np.array([w for _, _, _, w in items]), np.array([d.cds for d in descents])
    z = np.linspace(s0[2], 0.0, SETTLED_HEIGHTS)   # (heights, descents)
    rho, a = atmosphere.density_and_sound(z)
    vt = np.sqrt(2.0 * weight / (cds * rho))
    mean = np.array([d.flight.body.wind_mean(0.0) for d in descents]).T
    dz = -np.diff(z, axis=0)
    inverse = 1.0 / vt
    start = np.zeros((1, len(items)))
    t = t0 + np.concatenate([start, np.cumsum(0.5 * (inverse[1:] + inverse[:-1]) * dz, axis=0)])
    drift = [np.concatenate([s0[i][None], s0[i] + np.cumsum(0.5 * (mean[i] * inverse[1:] + mean[i] * inverse[:-1])
                                                            * dz, axis=0)]) for i in (0, 1)]
    y = np.array([drift[0], drift[1], z, np.broadcast_to(mean[0], z.shape), np.broadcast_to(mean[1], z.shape), -vt])
    mach, zeros = vt / a, np.zeros(SETTLED_HEIGHTS)
    for n, d in enumerate(descents):
        t_n, y_n = t[:, n].copy(), y[:, :, n].copy()
        d.rec.segments.append((t_n, y_n, True, np.array([zeros, mach[:, n], zeros, zeros]), None))
        d.events["landing"] = (float(t_n[-1]), y_n[:, -1])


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
        r.rec.add_block(times[:step + 1, n], states[:step + 1, :, n].T, extras[:step + 1, :, n].T)   # its samples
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
    h_max = np.array([min(RAIL_STEP, max(f.v.burn_time / 100.0, 1e-4)) for f in flights])
    knots = _Knots(flights)
    t = np.zeros(len(rails))
    s = np.zeros((12, len(rails)))
    s[6:9] = rows.u
    live = t < burn + 5.0
    ends: list = [None if go else ("none", -1, flights[n].body.last) for n, go in enumerate(live.tolist())]
    times, states, extras = [], [], []
    exits = []   # (n, step, travel, t, s, k1, h, s1) of each step past its rail's top
    while live.any():
        step = len(times)
        k1 = rows(t, s)
        alpha, airspeed, a = rows.seen
        times.append(t)
        states.append(s)
        extras.append((np.sqrt(squares(k1[3]) + squares(k1[4]) + squares(k1[5])), airspeed / a, alpha,
                       k1[3] * s[6] + k1[4] * s[7] + k1[5] * s[8]))
        h = np.minimum(h_max, knots.after(t) - t)
        s1 = _rk4_columns(rows, t, s, h, k1)
        alpha, airspeed, a = rows.seen   # (k4's: a rail phase that never ends leaves its body's ``last`` so)
        for n in np.flatnonzero(live & (s1[0] * ux + s1[1] * uy + s1[2] * uz - travel >= 0)).tolist():
            live[n] = False   # (its exit found with the others', at the end)
            exits.append((n, step, float(travel[n]), float(t[n]), s[:, n].tolist(), k1[:, n].tolist(), float(h[n]),
                          s1[:, n].tolist()))
        t1 = t + h
        stop = live & (((t1 > burn) & (s1[3] * ux + s1[4] * uy + s1[5] * uz <= 0)) | ~(t1 < burn + 5.0))
        for n in np.flatnonzero(stop).tolist():
            live[n] = False
            ends[n] = ("none", step, (float(alpha[n]), float(airspeed[n]), float(a[n])))
        t, s = np.where(live, t1, t), np.where(live, s1, s)
    for (n, step, *_), found in zip(exits, _exits(flights, exits)):
        ends[n] = ("exit", step, found)
    return np.array(times), np.array(states), np.array(extras), ends


class _Knots:
    """``RigidFlight._next_knot`` of many flights at once: those on one thrust curve's points (a chunk's flights are on
    a few) looked up together, ``bisect_right`` as ``np.searchsorted(side="right")`` (the same comparisons)."""

    def __init__(self, flights: list):
        groups: dict = {}
        for n, f in enumerate(flights):
            groups.setdefault(tuple(f.knots), []).append(n)
        self.groups = [(np.array(knots), np.array(members)) for knots, members in groups.items()]
        self.size = len(flights)

    def after(self, t: np.ndarray, which: np.ndarray | None = None) -> np.ndarray:
        """Each flight's first thrust-curve point after its ``t`` (inf: none after it); of the flights ``which``
        (a mask) only, the others' inf."""
        out = np.full(self.size, math.inf)
        x = t + 1e-12
        for knots, members in self.groups:
            at = members if which is None else members[which[members]]
            if len(at):
                i = np.searchsorted(knots, x[at], side="right")
                inside = i < len(knots)
                out[at[inside]] = knots[i[inside]]
        return out


def _exits(flights: list, exits: list) -> list:
    """``_exit`` of each of ``exits`` (n, step, travel, t, s, k1, h, s1: flight n's step past its rail's top): the
    secants' RK4 steps on columns (``_secant_columns`` on the rails' ``RailRows``), each body's ``last`` left as its
    own secant's last ``rail`` call leaves it; or (where that raises) each flight's own."""
    if len(exits) > 1:
        try:
            with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
                return _exits_together([flights[e[0]] for e in exits], exits)
        except Exception:   # noqa: BLE001 — each alone
            pass
    return [_exit(flights[n], travel, t, s, k1, h, s1) for n, _, travel, t, s, k1, h, s1 in exits]


def _exits_together(flights: list, exits: list) -> list:
    """``_exits`` on columns, one per exit: (time, state) of each."""
    rows = RailRows([f.body for f in flights], [f.rail_dir for f in flights])
    ux, uy, uz = rows.u
    travel = np.array([e[2] for e in exits])

    def along(y):   # (RigidFlight.rail's, elementwise in its order)
        return y[0] * ux + y[1] * uy + y[2] * uz - travel
    t, s, k1, h, s1 = (np.array(column, dtype=float) for column in list(zip(*exits))[3:8])
    s, k1, s1 = s.T, k1.T, s1.T
    tau, state = _secant_columns(rows, t, s, k1, h, along(s), along(s1), along)
    for f, last in zip(flights, zip(*(x.tolist() for x in rows.seen))):   # the last RK4 step's k4
        f.body.last = last
    return [(tn + dt, se) for tn, dt, se in zip(t.tolist(), tau.tolist(), state.T.tolist())]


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


def frees_together(frees: list, kept: dict | None = None) -> list:
    """Each of ``frees`` (``rigid.Free``, each ``together``) flown: (t, state, what ended it), or the exception it
    raised. ``kept``: the ``FreeRows`` of an earlier round's free flights (``phases_together``'s), taken again for
    the same bodies (a staged flight's burn, then its coast: the columns' constants not gathered again)."""
    records, ends, h0 = _fly_free(frees, {} if kept is None else kept)
    out = []
    for f, end, samples, first in zip(frees, ends, _samples(records, len(frees)), h0.tolist()):
        rec, flight = f.rec, f.flight
        rec.add_block(*samples)
        flight.h0 = first
        how = end[0]
        if how == "error":
            flight.body.last = end[2]
            out.append(end[1])
            continue
        if how in ("apogee", "landing"):
            _, te, se, sample, last = end
            f.events[how] = (te, np.array(se[:6]))
            rec.add(te, se, *sample)
        else:
            _, te, se, last = end
        flight.body.last = last
        out.append((te, se, how))
    return out


def _samples(records: list, n_all: int) -> list:
    """Each flight's samples of the lock-step's rounds (``_fly_free``'s records): (times, states (12, k), samples
    (4, k)) of the rounds that sampled it, in their order; gathered for all flights at once, flight by flight, and
    cut (the same numbers, laid out as a gather of each flight's own would lay them out)."""
    if not records:
        return [(np.zeros(0), np.zeros((12, 0)), np.zeros((4, 0)))] * n_all
    mask, times, states, extras = (np.array(column) for column in zip(*records))
    which = mask.T   # (flights, rounds)
    t, s, e = times.T[which], states.transpose(2, 0, 1)[which], extras.transpose(2, 0, 1)[which]
    ends = np.cumsum(which.sum(axis=1)).tolist()
    return [(t[a:b], s[a:b].T, e[a:b].T) for a, b in zip([0] + ends[:-1], ends)]


def _fly_free(frees: list, kept: dict) -> tuple:
    """The free flights' lock-step, ``RigidFlight.dp45_steps`` on columns: (per round (which sampled, times, states,
    samples (4, frees))), how each ended: (what, t, state[, its crossing's sample], its body's ``last``) or ("error",
    exception, its body's ``last``), each one's next first step ``h0``). ``kept``: ``frees_together``'s."""
    flights = [f.flight for f in frees]
    bodies = [fl.body for fl in flights]
    n_all = len(frees)
    t = np.array([f.t for f in frees], dtype=float)
    s = np.array([f.s for f in frees], dtype=float).T
    stop = np.array([f.stop for f in frees], dtype=float)
    until = np.array([f.until for f in frees], dtype=float)
    burn = np.array([fl.v.burn_time for fl in flights])
    knots = _Knots(flights)
    want_apogee = np.array([f.want_apogee for f in frees], dtype=bool)
    h = np.array([fl.h0 for fl in flights], dtype=float)
    h0 = h.copy()
    live = np.ones(n_all, dtype=bool)
    ends: list = [None] * n_all
    cols = np.arange(n_all)
    rows = full = _free_rows(bodies, kept)
    k1, seen = _first(rows, bodies, t, s, ends, live)
    fresh = live.copy()
    h_cap = np.zeros(n_all)
    records = []
    crossed = []   # (n, what, t, s, k1, step, s1) of each step that crosses the apogee or the ground: found at the end
    while live.any():
        if fresh.any():   # a new state: its sample, the end of the phase, the cap of the step from it
            alpha, airspeed, a = seen
            at = np.flatnonzero(fresh)
            accel = np.zeros(n_all)   # (the others' samples are not read: only the new states' worked out)
            accel[at] = np.sqrt(squares(k1[3, at]) + squares(k1[4, at]) + squares(k1[5, at]))
            records.append((fresh, t, s, (accel, airspeed / a, alpha, k1[3] * s[6] + k1[4] * s[7] + k1[5] * s[8])))
            stops = t >= stop - 1e-12
            done = fresh & (stops | (t >= until))
            for n in np.flatnonzero(done).tolist():
                live[n] = False
                ends[n] = ("stop" if stops[n] else "until", float(t[n]), s[:, n].tolist(),
                           (float(alpha[n]), float(airspeed[n]), float(a[n])))
            fresh = fresh & ~done   # (a new array: the one recorded stays)
            knot = knots.after(t, fresh)   # the next thrust-curve point (none past the last: _next_knot's)
            cap = np.minimum(np.minimum(np.where(t >= burn, COAST_STEP, BURN_STEP), knot - t), stop - t)
            h_cap = np.where(fresh, cap, h_cap)
            if not live.any():
                break
        step = np.minimum(h, h_cap)
        # (its step raises; a flight that has ended is no longer live)
        failed = any(ends[n] is not None and ends[n][0] == "error" for n in cols[~live[cols]].tolist())
        if failed or live[cols].sum() < REBUILD * len(cols):
            kept = np.flatnonzero(live)
            rows, cols = rows.take(np.searchsorted(cols, kept)), kept   # (those still flying: among the columns)
        new, k7, err, seen7 = _attempt(rows, cols, bodies, t, s, step, k1, live, ends)
        accepted = live & (err <= 1.0)
        for n in np.flatnonzero(live & ~accepted).tolist():
            h[n] = float(step[n]) * max(0.2, 0.9 * float(err[n]) ** -0.2)
        s1, zero = _normalise_columns(new)
        for n in np.flatnonzero(accepted & zero).tolist():   # Python's floats raise there
            accepted[n] = live[n] = False
            ends[n] = ("error", ZeroDivisionError("float division by zero"), tuple(float(x[n]) for x in seen7))
        taken = np.flatnonzero(accepted)
        e = err[taken]
        grow = powers(e, -0.2)   # (libm's pow, as Python's floats)
        h[taken] = step[taken] * np.where(e > 0, np.minimum(5.0, 0.9 * grow), 5.0)
        h0[taken] = np.minimum(h[taken], COAST_STEP)
        peaks = accepted & (s[5] > 0) & (s1[5] <= 0) & want_apogee
        lands = accepted & ~peaks & (s[2] > 0) & (s1[2] <= 0) & (s1[5] < 0)
        for n in np.flatnonzero(peaks | lands).tolist():
            live[n] = False
            crossed.append((n, "apogee" if peaks[n] else "landing", float(t[n]), s[:, n].tolist(), k1[:, n].tolist(),
                            float(step[n]), s1[:, n].tolist()))
        t1 = t + step
        for n in np.flatnonzero(accepted & live & (t1 > MAX_DESCENT + burn)).tolist():
            live[n] = False
            ends[n] = ("error", ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after launch"),
                       tuple(float(x[n]) for x in seen7))
        go = accepted & live
        t, s, k1 = np.where(go, t1, t), np.where(go, s1, s), np.where(go, k7, k1)
        seen = tuple(np.where(go, x, y) for x, y in zip(seen7, seen))
        fresh = go
    crossed.sort(key=lambda c: c[0])   # (in the order of the columns: their rows taken from the phase's)
    for (n, *_), end in zip(crossed, _crosses(flights, crossed, full)):
        ends[n] = end
    return records, ends, h0


def _free_rows(bodies: list, kept: dict) -> FreeRows:
    """``FreeRows(bodies)``, or the one ``kept`` of these very bodies (an earlier phase's of the same flights: its
    columns' constants, and the table rows and drag cells it last looked up, still theirs); kept for the next."""
    rows = kept.get("free rows")
    if rows is None or len(rows.bodies) != len(bodies) or any(a is not b for a, b in zip(rows.bodies, bodies)):
        rows = kept["free rows"] = FreeRows(bodies)
    return rows


def _first(rows: FreeRows, bodies: list, t: np.ndarray, s: np.ndarray, ends: list, live: np.ndarray) -> tuple:
    """The derivative at each free flight's start (``dp45_steps``' first ``fn(t, s)``) and its (α, airspeed, speed of
    sound): on columns, or (where that raises) body by body; a flight whose own raises ends in it."""
    try:
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            k1 = rows(t, s)
        return k1, rows.last
    except Exception:   # noqa: BLE001 — each alone
        pass
    k1, seen = np.zeros_like(s), np.zeros((3, len(bodies)))
    for n, body in enumerate(bodies):
        try:
            k1[:, n] = body.free(float(t[n]), s[:, n].tolist())
        except Exception as exc:   # noqa: BLE001 — its flight's own error
            live[n] = False
            ends[n] = ("error", exc, body.last)
        seen[:, n] = body.last
    return k1, tuple(seen)


def _attempt(rows: FreeRows, cols: np.ndarray, bodies: list, t, s, step, k1, live, ends) -> tuple:
    """A Dormand–Prince step of each flight from (t, s) of length ``step`` (``_dp45``'s): (new states, their
    derivatives, errors, (α, airspeed, speed of sound) at the new states), on ``rows``' columns ``cols`` (those
    still flying, and some done: their numbers not read), or (where that raises) body by body, a flight whose own
    raises ending in it."""
    new, k7 = np.zeros_like(s), np.zeros_like(s)
    err = np.full(len(bodies), np.nan)
    seen = np.zeros((3, len(bodies)))
    try:
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            new_c, k7_c, err_c = _dp45_columns(rows, t[cols], s[:, cols], step[cols], k1[:, cols])
        new[:, cols], k7[:, cols], err[cols] = new_c, k7_c, err_c
        seen[:, cols] = rows.last
        return new, k7, err, tuple(seen)
    except Exception:   # noqa: BLE001 — each alone
        pass
    for n in np.flatnonzero(live).tolist():
        body = bodies[n]
        try:
            row, slope, e = _dp45(body.free, float(t[n]), s[:, n].tolist(), float(step[n]), k1[:, n].tolist())
        except Exception as exc:   # noqa: BLE001 — its flight's own error, where it took the step
            live[n] = False
            ends[n] = ("error", exc, body.last)
            continue
        new[:, n], k7[:, n], err[n] = row, slope, e
        seen[:, n] = body.last
    return new, k7, err, tuple(seen)


def _normalise_columns(s: np.ndarray) -> tuple:
    """``rigid._normalise`` of each column (a copy), and where its axis is zero (which it cannot normalise)."""
    out = s.copy()
    ux, uy, uz = s[6:9]
    norm = np.sqrt(ux * ux + uy * uy + uz * uz)
    zero = norm == 0.0
    with np.errstate(divide="ignore", invalid="ignore"):   # (columns not stepped: their numbers not read)
        ux, uy, uz = ux / norm, uy / norm, uz / norm
    dot = s[9] * ux + s[10] * uy + s[11] * uz
    out[6], out[7], out[8] = ux, uy, uz
    out[9], out[10], out[11] = s[9] - dot * ux, s[10] - dot * uy, s[11] - dot * uz
    return out, zero


def _crosses(flights: list, crossed: list, rows: FreeRows | None = None) -> list:
    """``_cross`` of each of ``crossed`` (n, what, t, s, k1, step, s1: flight n's step): the secants' RK4 steps on
    columns (``_secants``), or (where that raises) each flight's own. ``rows``: the ``FreeRows`` of all the
    ``flights``, whose columns n (``crossed`` in their order) are taken, instead of gathering them anew."""
    found = [None] * len(crossed)
    if len(crossed) > 1:
        try:
            with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
                at = [c[0] for c in crossed]
                found = _secants(FreeRows([flights[n].body for n in at]) if rows is None else
                                 rows.take(np.array(at)), crossed)
        except Exception:   # noqa: BLE001 — each alone
            pass
    return [_cross(flights[n], what, t, s, k1, step, s1, at)
            for (n, what, t, s, k1, step, s1), at in zip(crossed, found)]


def _secants(rows: FreeRows, crossed: list) -> list:
    """``rigid._crossing`` of each of ``crossed`` on ``rows``' columns, one per crossing (``_secant_columns``):
    (τ, state) of each."""
    t, s, k1, h = (np.array(column, dtype=float) for column in list(zip(*crossed))[2:6])
    s, k1 = s.T, k1.T
    at = np.arange(len(crossed))
    row = np.array([5 if what == "apogee" else 2 for _, what, *_ in crossed])   # g(y): y[5] or y[2]
    tau, state = _secant_columns(rows, t, s, k1, h, s[row, at], np.array([c[6][i] for c, i in zip(crossed, row)]),
                                 lambda y: y[row, at])
    return list(zip(tau.tolist(), state.T.tolist()))


def _secant_columns(rows, t, s, k1, h, g_lo, g_hi, g) -> tuple:
    """``rigid._crossing`` on ``rows``' columns, one per crossing (of the steps from (``t``, ``s``) of length ``h``,
    g going from ``g_lo`` to ``g_hi``; ``g``: of states on columns): each column its own secant on τ (its own
    iterations; one that has stopped keeps its τ and state), the RK4 steps ``_rk4_columns``: (τ, states)."""
    lo, hi = np.zeros(len(t)), h
    tau, going = h, np.ones(len(t), dtype=bool)
    for _ in range(40):
        same = g_hi == g_lo
        tau = np.where(going, np.where(same, 0.5 * (lo + hi), lo + (hi - lo) * g_lo / np.where(same, 1.0, g_lo - g_hi)),
                       tau)
        state = _rk4_columns(rows, t, s, tau, k1)
        value = g(state)
        going = going & ~((np.abs(value) < 1e-10) | (hi - lo < 1e-9))
        if not going.any():
            break
        low = going & ((value > 0) == (g_lo > 0))
        high = going & ~low
        lo, g_lo = np.where(low, tau, lo), np.where(low, value, g_lo)
        hi, g_hi = np.where(high, tau, hi), np.where(high, value, g_hi)
    return tau, state


def _cross(flight, what: str, t: float, s: list, k1: list, step: float, s1: list, found=None) -> tuple:
    """The apogee or landing (``what``) within a step of ``flight``, as ``dp45_steps`` finds it: (what, its time,
    state, sample, its body's ``last``), or ("error", exception, its body's ``last``). ``found``: the secant's
    (τ, state), found with others' (``_secants``)."""
    fn, i = flight.body.free, 5 if what == "apogee" else 2
    try:
        tau, se = found or _crossing(fn, t, s, k1, step, s[i], s1[i], lambda y: y[i])
        te, se = t + tau, _normalise(se)
        k = fn(te, se)
    except Exception as exc:   # noqa: BLE001 — its flight's own error
        return "error", exc, flight.body.last
    alpha, airspeed, a = last = flight.body.last
    return what, te, se, (math.sqrt(k[3] ** 2 + k[4] ** 2 + k[5] ** 2), airspeed / a, alpha,
                          axial_acceleration(se, k)), last
