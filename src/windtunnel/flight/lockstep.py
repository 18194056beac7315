"""The three flights an assessment's checks need, for many vehicles at once, stepping in lock-step over arrays.

``checks.assess`` flies, per vehicle, the rail phase (``rail._rail_rk4``), the powered flight to burnout
(``max_mach.powered_flight``) and the memo's climb (``memo_steps.Climb``). A sweep chunk's variants fly the same
motor in the same air, so here they step together (``fleet.Fleet``: one numpy operation for every variant of a
group where the scalar flights make one Python call each), by the same equations term by term, and each result
goes into the variant's ``Vehicle.kept`` under the key the scalar flight looks up first (``rail.rail_key``,
``max_mach.powered_key``, ``memo_steps.climb_key``), as the very object the scalar code would make: the
assessment then runs unchanged and finds its flights flown. The recovery flight the checks fly on from the climb
is made for the chunk at once too (landings.py).

A variant meeting anything its scalar flight would raise on (divergence, a nose without transonic data past
Mach 0.8, a climb that never ends), or any number that is not finite, is left unfilled, as is a vehicle the
arrays do not cover (``fleet.group_key``): its scalar flight runs as before, and raises as before.
"""
from __future__ import annotations

import math

import numpy as np

from .atmosphere import G0
from .ejection import first_delay, numeric_delays, plan_ejection
from .fleet import Fleet, group_key
from .landings import land_ahead
from .max_mach import POWERED_STEP, peaks_key, powered_key
from .memo_steps import Climb, climb_key
from .rail import RAIL_RK4_STEP, rail_key
from .recovery import MAX_DESCENT
from .scratch import room
from .vehicle import Vehicle, direction

LEFT = object()   # a flight left to the scalar code
# Fewer vehicles than this fly faster one by one: a lock-step step costs about a hundred numpy calls whatever
# the group's size (on 2 cores, 20 alpha.toml variants: 9 ms each in lock-step, 8 ms one by one; 50: 2 and 6).
MIN_GROUP = 24


def fly_ahead(entries, dt: float, recovery: bool = True) -> None:
    """Fly the checks' flights of ``entries`` [(rocket, vehicle, launch)] in lock-step, grouped by ``group_key``,
    into each vehicle's ``kept`` (``launch``: in the vehicle's air, still, as ``rail.launch_in`` makes it for
    the checks); ``dt``: the memo climb's step (``checks.FLIGHT_STEP``). ``recovery``: their recovery flights too
    (a staged design's are its staged flight's: only its stack's rail exit and powered flight are asked)."""
    groups: dict = {}
    for rocket, v, launch in entries:
        key = group_key(v)
        if key is not None:
            groups.setdefault(key, []).append((rocket, v, launch))
    with np.errstate(all="ignore"):   # what is not finite is found and left to the scalar flights
        for members in groups.values():
            if len(members) >= MIN_GROUP:
                _fly_group(members, dt, recovery)


def _fly_group(members, dt: float, recovery: bool) -> None:
    vehicles = [v for _, v, _ in members]
    fleet = Fleet(vehicles)
    ux, uz = (np.array(c) for c in zip(*(direction(launch.angle) for _, _, launch in members)))
    travel = np.array([v.rail_travel(launch.rail_length) for _, v, launch in members])
    exits = _rails(fleet, vehicles, travel, ux, uz)
    for (_, v, launch), state in zip(members, exits):
        if state is not LEFT:
            v.kept.setdefault(rail_key(v, launch), state)
    off = [i for i, state in enumerate(exits) if isinstance(state, tuple)]
    if off:   # only these fly on (a rocket that never leaves the rail has no flight in the checks)
        rows = np.array(off)
        flying = fleet.take(rows)
        for i, flown in zip(off, _powered(flying, [exits[i] for i in off], ux[rows], uz[rows])):
            if flown is not LEFT:
                v, launch = members[i][1], members[i][2]
                run, peaks = flown
                if v.kept.setdefault(powered_key(v, launch, POWERED_STEP), run) is run:
                    v.kept[peaks_key(run)] = (run, peaks)   # (held with the run: its id is not reused)
        if not recovery:
            return
        aloft = [members[i] for i in off]   # (rocket, vehicle, launch) of the rows of ``flying``
        climbs = _climbs(flying, aloft, travel[rows].tolist(), dt)
        land_ahead(flying, [(row, *aloft[row], c) for row, c in climbs], dt)


def _rk4(rhs, y, h, forces):
    """``vehicle.rk4_step`` on a (4, n) state, ``h`` one number or one per row, ``forces`` the thrust and mass at
    the step's start, middle and end (``_forces``); (state, bad rows)."""
    half = h / 2
    (f0, m0), (f1, m1), (f2, m2) = forces
    k1, b1 = rhs(y, f0, m0)
    k2, b2 = rhs(y + half * k1, f1, m1)
    k3, b3 = rhs(y + half * k2, f1, m1)
    k4, b4 = rhs(y + h * k3, f2, m2)
    sixth = h / 6
    return y + sixth * (k1 + 2 * k2 + 2 * k3 + k4), b1 | b2 | b3 | b4


def _forces(fleet: Fleet, t, h) -> list:
    """The thrust and mass at ``t``, ``t + h/2`` and ``t + h``: ``Vehicle.thrust_and_mass`` where RK4 asks."""
    return [fleet.thrust_and_mass(at) for at in (t, t + h / 2, t + h)]


def _diverged(y) -> np.ndarray:
    """``vehicle.diverged`` of each row."""
    return ~np.isfinite(y).all(axis=0) | (np.abs(y[1]) > 1e6) | (np.abs(y[2]) + np.abs(y[3]) > 1e5)


def _rail_rhs(fleet: Fleet, ux, uz):
    """``vehicle.rail_rhs`` of each row, given the thrust ``f`` and mass ``m``."""
    def rhs(y, f, m):
        vel = y[2] * ux + y[3] * uz
        d, bad = fleet.drag_force(np.abs(vel), y[1])
        a = (f - np.copysign(d, vel)) / m - G0 * uz
        resting = vel <= 0.0
        if np.count_nonzero(resting):   # (a row may be on the pad: none is, past the first steps)
            a = np.where(resting & (a < 0.0) & (y[0] * ux + y[1] * uz <= 1e-9), 0.0, a)   # on the pad
        return np.array([vel * ux, vel * uz, a * ux, a * uz]), bad
    return rhs


def _free_rhs(fleet: Fleet, ux0, uz0):
    """``vehicle.free_rhs`` of each row, not descending, given the thrust ``f`` and mass ``m``."""
    def rhs(y, f, m):
        vx, vz = y[2], y[3]
        speed = np.hypot(vx, vz)
        d, bad = fleet.drag_force(speed, y[1])
        moving = speed > 1e-9
        if np.count_nonzero(moving) == len(speed):   # every row moving: each where would pick its first
            ux, uz, k = vx / speed, vz / speed, (f - d) / m
        else:
            ux, uz = np.where(moving, vx / speed, ux0), np.where(moving, vz / speed, uz0)
            k = np.where(moving | (f > 0), (f - d) / m, 0.0)
        return np.array([vx, vz, k * ux, k * uz - G0]), bad
    return rhs


def _rails(fleet: Fleet, vehicles, travel, ux, uz) -> list:
    """``rail._rail_rk4`` of each row: (exit time, state), None (never leaves) or LEFT."""
    out: list = [LEFT] * len(vehicles)
    live = []
    for i, v in enumerate(vehicles):
        if travel[i] <= 0:
            out[i] = (0.0, np.zeros(4))
        elif not v.can_lift(float(uz[i])):
            out[i] = None
        else:
            live.append(i)
    if not live:
        return out
    model = fleet.model
    rows = np.array(live)
    group, length, x_dir, z_dir = fleet.take(rows), travel[rows], ux[rows], uz[rows]
    rhs = _rail_rhs(group, x_dir, z_dir)
    crossed = []   # (rows, step start t, state there, after the step, step) of the rows that left in a step
    t, y = 0.0, np.zeros((4, len(rows)))
    for knot in [tk for tk in model.times if tk > 0] + [model.burn_time + 5.0]:
        n = max(1, math.ceil((knot - t) / RAIL_RK4_STEP))
        h = (knot - t) / n
        for _ in range(n):
            y1, bad = _rk4(rhs, y, h, _forces(group, t, h))
            bad |= _diverged(y1)
            over = ~bad & (y1[0] * x_dir + y1[1] * z_dir >= length)
            if over.any():
                crossed.append((rows[over], t, y[:, over], y1[:, over], h))
            keep = ~bad & ~over
            t, y = t + h, y1
            if t > model.burn_time:   # burned out on the rail and stopped
                stopped = keep & (y[2] * x_dir + y[3] * z_dir <= 0)
                for i in rows[stopped]:
                    out[i] = None
                keep &= ~stopped
            if not keep.all():
                rows, y, length, x_dir, z_dir = rows[keep], y[:, keep], length[keep], x_dir[keep], z_dir[keep]
                group = group.take(np.flatnonzero(keep))
                rhs = _rail_rhs(group, x_dir, z_dir)
                if not len(rows):
                    break
        if not len(rows):
            break
    for i in rows:
        out[i] = None
    if crossed:
        _secants(fleet, crossed, travel, ux, uz, out)
    return out


def _secants(fleet: Fleet, crossed, travel, ux, uz, out) -> None:
    """The exact exits of the rows that crossed the rail's end in a step: ``_rail_rk4``'s secant on the step
    size, for all of them at once (each from its own step's start)."""
    rows = np.concatenate([r for r, *_ in crossed])
    t0 = starts = np.concatenate([np.full(len(r), t) for r, t, *_ in crossed])
    y0 = np.concatenate([y for _, _, y, _, _ in crossed], axis=1)
    y1 = np.concatenate([y for _, _, _, y, _ in crossed], axis=1)
    hi = np.concatenate([np.full(len(r), h) for r, *_, h in crossed])
    group, length, x_dir, z_dir = fleet.take(rows), travel[rows], ux[rows], uz[rows]
    lo = np.zeros(len(rows))
    s_lo, s_hi = y0[0] * x_dir + y0[1] * z_dir - length, y1[0] * x_dir + y1[1] * z_dir - length
    tol = 1e-12 * np.maximum(length, 1.0)
    mid_at, y_at, bad_at = np.zeros(len(rows)), np.zeros((4, len(rows))), np.zeros(len(rows), dtype=bool)
    left = np.arange(len(rows))   # the rows still iterating, as indices into ``rows``
    for _ in range(30):
        mid = np.where(s_hi != s_lo, lo + (hi - lo) * s_lo / (s_lo - s_hi), 0.5 * (lo + hi))
        ym, bad = _rk4(_rail_rhs(group, x_dir, z_dir), y0, mid, _forces(group, t0, mid))
        s_mid = ym[0] * x_dir + ym[1] * z_dir - length
        mid_at[left], y_at[:, left] = mid, ym
        bad_at[left] |= bad | ~np.isfinite(ym).all(axis=0)
        below = s_mid < 0
        lo, s_lo = np.where(below, mid, lo), np.where(below, s_mid, s_lo)
        hi, s_hi = np.where(below, hi, mid), np.where(below, s_hi, s_mid)
        go_on = ~(np.abs(s_mid) < tol)
        if not go_on.any():
            break
        left, group = left[go_on], group.take(np.flatnonzero(go_on))
        lo, hi, s_lo, s_hi, t0, y0 = lo[go_on], hi[go_on], s_lo[go_on], s_hi[go_on], t0[go_on], y0[:, go_on]
        length, x_dir, z_dir, tol = length[go_on], x_dir[go_on], z_dir[go_on], tol[go_on]
    for j, i in enumerate(rows):
        if not bad_at[j]:
            out[i] = (float(starts[j] + mid_at[j]), y_at[:, j].copy())


def _powered(fleet: Fleet, exits, ux, uz) -> list:
    """``max_mach.powered_flight``'s (t, [x, z, vx, vz], Mach, q) of each row from its rail exit with its peaks
    (``max_mach.run_peaks``'), or LEFT."""
    model = fleet.model
    T, H, counts = _grids(model.times, [float(t_exit) for t_exit, _ in exits])
    order = np.argsort(-counts, kind="stable")   # the rows still stepping: a prefix
    T, H, counts = T[:, order], H[:, order], counts[order]
    longest = int(counts[0])
    Y = np.zeros((longest + 1, 4, len(order)))
    Y[0] = np.array([exits[i][1] for i in order], dtype=float).T
    bad = np.zeros(len(order), dtype=bool)
    group, x0, z0, active = fleet.take(order), ux[order], uz[order], len(order)
    # the thrust and mass at every time RK4 asks them: each step's start and middle (its end, T[:-1] + H, is the
    # next step's start, as _grids adds it), of every step at once
    F, M = group.thrust_and_mass(T)
    F_mid, M_mid = group.thrust_and_mass(T[:-1] + H / 2)
    rhs = _free_rhs(group, x0, z0)
    for k in range(longest):
        n = int(np.count_nonzero(counts > k))
        if n < active:
            active, group = n, group.take(slice(0, n))   # (a prefix: views)
            rhs = _free_rhs(group, x0[:n], z0[:n])
        y, b = _rk4(rhs, Y[k, :, :n], H[k, :n], [(F[k, :n], M[k, :n]), (F_mid[k, :n], M_mid[k, :n]),
                                                 (F[k + 1, :n], M[k + 1, :n])])
        bad[:n] |= b | _diverged(y)
        Y[k + 1, :, :n] = y
    rho, a, _ = model.atmosphere.air_array(np.maximum(Y[:, 1], -500.0))   # as powered_flight's last lines
    speed = np.hypot(Y[:, 2], Y[:, 3])
    mach, q = speed / a, 0.5 * rho * speed**2
    # each row's peaks, as run_peaks finds them in its run alone: past a row's last sample its states are zeros,
    # its Mach and q 0.0 (a maximum and its first sample the run's own: a run's numbers are at least 0, its
    # first sample at the maximum before them; a row of a number not finite is bad, not kept)
    columns = np.arange(len(order))
    fastest, hardest = mach.argmax(axis=0), q.argmax(axis=0)
    found = zip(mach.max(axis=0).tolist(), fastest.tolist(), hardest.tolist(),
                speed[fastest, columns].tolist(), speed[hardest, columns].tolist())
    # each row's run as views of the arrays turned row-major: one copy each, not one per row
    T, Y, mach, q = T.T.copy(), Y.transpose(2, 1, 0).copy(), mach.T.copy(), q.T.copy()
    for shared in (T, Y, mach, q):   # one row's result changed in place would change the others'
        shared.flags.writeable = False
    out: list = [LEFT] * len(exits)
    for j, (i, end, (top, k_mach, k_q, *speeds)) in enumerate(zip(order.tolist(), (counts + 1).tolist(), found)):
        if not bad[j]:
            out[i] = (T[j, :end], Y[j, :, :end], mach[j, :end], q[j, :end]), (top, k_mach, k_q, tuple(speeds))
    return out


def _grids(knots, starts: list) -> tuple:
    """``powered_flight``'s grid of each row from its rail exit ``starts[row]`` through the curve's points
    ``knots`` after it (a step of nothing where none is after it), stepped for all rows at once by the same
    operations (``t += h`` as the scalar loop adds): (times (steps + 1, rows), steps (steps, rows), steps per
    row), zeros past a row's last."""
    points = np.array(knots, dtype=float)
    t = np.array(starts, dtype=float)
    first = np.searchsorted(points, t, side="right")   # the row's first point after its exit (tk > t)
    count = np.zeros(len(t), dtype=int)
    records = []   # (rows, their step's index, time after it, its size)
    for q in range(int(first.min()), len(points) + 1):
        rows = np.flatnonzero(first <= q) if q < len(points) else np.flatnonzero(first == len(points))
        if not len(rows):
            continue
        at = t[rows]
        knot = points[q] if q < len(points) else at   # (none after: ``or [t]``)
        n = np.maximum(1.0, np.ceil((knot - at) / POWERED_STEP))
        h = (knot - at) / n
        for k in range(int(n.max())):
            stepping = n > k
            if np.count_nonzero(stepping) == len(rows):
                at = at + h
                records.append((rows, count[rows], at, h))
                count[rows] += 1
            else:
                at = np.where(stepping, at + h, at)
                moved = rows[stepping]
                records.append((moved, count[moved], at[stepping], h[stepping]))
                count[moved] += 1
        t[rows] = at
    T, H = np.zeros((int(count.max()) + 1, len(t))), np.zeros((int(count.max()), len(t)))
    T[0] = starts
    for rows, k, at, h in records:
        T[k + 1, rows], H[k, rows] = at, h
    return T, H, count


def climb_stop(rocket, v: Vehicle):
    """How the recovery flight (``checks._flight``: ``fly(method="memo")`` with its default ejection) asks for the
    climb (``Climb.until``): (whether it asks for the apogee first, which stops the stepping at the apogee's step
    before its landing check; the time it then asks for, given the apogee's): the motor's delay, the offered one
    nearest the ballistic apogee, the apogee (+ the drogue's delay) or the landing. A bound on the stepping only:
    a climb stepped less far is stepped on by ``until``, one stepped farther has samples no flight reads."""
    mode, chosen = plan_ejection(rocket, None, None, [])
    after, burn = first_delay(rocket), v.burn_time
    if mode == "delay":
        return False, lambda t_apogee: burn + chosen + after
    if mode == "best":   # trajectory._ballistic_apogee first
        offered = numeric_delays(rocket.motor.motor)
        return True, lambda t_apogee: burn + min(offered, key=lambda d: abs(d - (t_apogee - burn - after))) + after
    if mode == "apogee":
        return True, lambda t_apogee: t_apogee + after
    return False, lambda t_apogee: math.inf


# The room a chunk's climbs start with, in steps (82 s at the checks' 0.02 s; pages not written to cost nothing):
# doubling it copies every sample written so far into fresh pages (supersonic.toml's 1081 steps, past 1024: up to
# 0.3 ms a variant)
CLIMB_STEPS = 4096
EVENTS = ("rail_exit", "burnout", "apogee", "landing")   # the order Climb._steps finds them in within a step


def _climbs(fleet: Fleet, members, travels: list, dt: float) -> list:
    """``memo_steps.Climb`` of each row, stepped as ``Climb._steps`` steps it to ``climb_stop``'s time or the
    landing (or while enough rows are left, or until it rests on the pad burnt out), put in its vehicle's
    ``kept`` for ``until`` to go on from there; [(row, its climb)] of those put there. ``travels``: each member's
    ``rail_travel``, as the rail phase has it."""
    climbs, rows = [], []
    for i, (rocket, v, launch) in enumerate(members):
        if climb_key(launch, dt) in v.kept:
            continue
        try:
            climbs.append((Climb(v, launch, dt, travels[i]), *climb_stop(rocket, v), v, launch))
        except ValueError:   # it cannot lift off: the scalar Climb says so
            continue
        rows.append(i)
    if not rows:
        return []
    model = fleet.model
    group = fleet.take(np.array(rows))
    n = len(rows)
    rate = model.propellant / model.impulse if model.impulse > 0 else 0.0   # kg per N·s (memo eq. 33)
    burn_time, limit = model.burn_time, model.burn_time + MAX_DESCENT
    theta = np.array([c.theta for c, *_ in climbs])
    pause = np.array([first for _, first, *_ in climbs])
    on_rail = np.array([c.on_rail for c, *_ in climbs])
    travel = np.array([c.travel for c, *_ in climbs])
    speed, s, x, h, vz_before = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    m, burnt = group.launch_mass.copy(), group.burnt
    exit_at = np.where(on_rail, -1, 0)
    apogee_at, stop = np.full(n, -1), np.full(n, math.inf)
    first_stop = math.inf   # the least of ``stop`` (a row has stopped once t reaches it: no pass over the rows)
    z_top, z_arg = np.zeros(n), np.zeros(n, dtype=int)
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    ts, burnout_at = [0.0], -1
    ends: list = [None] * n       # per row: (end step, found, state) once it stops, LEFT if left to the scalar
    # per sample and row, its x, z, m, vx, vz, the drag of the step from it and t (``Climb.keep_columns``): written
    # as stepped, a row's seven numbers side by side (read so: each climb's samples, landings.py), in the room the
    # chunk before's climbs had (scratch.py)
    samples, ids, cols = room("climbs", (CLIMB_STEPS, n, 7)), np.arange(n), slice(0, n)   # (rows ``ids`` stepping)
    t, i, alive, n_alive = 0.0, 0, np.ones(n, dtype=bool), n
    railed = bool(np.count_nonzero(on_rail))   # whether a row is on the rail: the pad's and the rail's checks
    while True:
        f = model.thrust(t)
        magnitude = np.abs(speed)
        d, bad = group.drag_force(magnitude, h)
        if i + 1 == len(samples):   # more steps than room: twice the room
            samples = np.concatenate([samples, np.empty_like(samples)])
        samples[i, cols, 5] = d
        accel = (f - np.copysign(d, speed)) / m - G0 * sin_t                         # eq. 28
        if railed:                                                                    # sitting on the pad
            accel = np.where(on_rail & (speed <= 0.0) & (accel < 0.0) & (s <= 0.0), 0.0, accel)
        dv = accel * dt                                                               # eq. 29
        ds = (speed + 0.5 * dv) * dt                                                  # eq. 31
        if not railed and magnitude.min() > G0 * dt:   # every row turns (a NaN speed: told row by row)
            turning = len(magnitude)
        else:
            turn = (magnitude > G0 * dt) & ~on_rail if railed else magnitude > G0 * dt
            turning = np.count_nonzero(turn)
        if turning:                                                                   # eqs. 34–35
            turned = np.maximum(theta + -G0 * cos_t * dt / speed, -math.pi / 2)
            theta = turned if turning == len(magnitude) else np.where(turn, turned, theta)
            sin_t, cos_t = np.sin(theta), np.cos(theta)
        speed = speed + dv                                                            # eq. 30
        s = s + ds
        x = x + ds * cos_t
        h = h + ds * sin_t
        if f != 0.0:   # burnt out, the mass stays (m − 0 is m, and m is at least ``burnt`` already)
            m = np.maximum(m - f * rate * dt, burnt)                                  # eqs. 32–33
        t += dt
        i += 1
        ts.append(t)
        vz = speed * sin_t
        samples[i, cols, 0], samples[i, cols, 1], samples[i, cols, 3] = x, h, speed * cos_t
        # (the time too, while the rows' lines are at hand: not in a pass over every row's samples after)
        samples[i, cols, 4], samples[i, cols, 2], samples[i, cols, 6] = vz, m, t
        if railed:
            leaving = on_rail & (s >= travel)
            if np.count_nonzero(leaving):
                exit_at, on_rail = np.where(leaving, i, exit_at), on_rail & ~leaving
                railed = bool(np.count_nonzero(on_rail))
        if burnout_at < 0 and t >= burn_time:
            burnout_at = i
        higher = h > z_top
        np.copyto(z_top, h, where=higher)   # (z_top and z_arg are this loop's own: changed in place)
        np.copyto(z_arg, i, where=higher)
        # turned over in this step (then: still looking, off the rail); None: none did (a NaN: told row by row)
        top = None if vz.min() >= 0.0 else (vz < 0.0) & (0.0 <= vz_before)
        if top is not None and np.count_nonzero(top):
            top &= alive & (apogee_at < 0)
            if railed:   # off the rail every row has its exit
                top &= exit_at >= 0
            for j in np.flatnonzero(top):
                apogee_at[j] = i
                stop[j] = climbs[ids[j]][2](ts[z_arg[j]])
                first_stop = min(first_stop, stop[j])
        vz_before = vz
        if t <= limit and not (railed and t > burn_time) and n_alive >= MIN_GROUP // 2 and not (
                t >= first_stop or np.count_nonzero(bad) or not h.min() >= 0.0):
            continue   # none stops, lands or is left to the scalar climb: none ends in this step
        stopped = t >= stop   # (inf until its apogee is found)
        # the rows whose scalar stepping goes on to this step's last checks
        going = ~stopped if top is None else ~stopped & ~(top & pause)
        landed = going & (h < 0.0) & (exit_at >= 0) if railed else going & (h < 0.0)
        over = alive & (bad | (going & ~landed)) if t > limit else alive & bad
        ending = stopped | landed | over
        if railed and t > burn_time:   # on the rail, burnt out and at rest: its climb never ends (the scalar one
            ending |= on_rail & (speed <= 0.0)   # raises at ``limit``)
        ending &= alive
        n_end = int(np.count_nonzero(ending))
        if n_alive - n_end < MIN_GROUP // 2:   # too few left to pay: scalar from this step on
            ending, n_end = alive, n_alive
        if not n_end:
            continue
        for j in np.flatnonzero(ending):
            if over[j]:
                ends[ids[j]] = LEFT
                continue
            found = [("rail_exit", (int(exit_at[j]),) * 2), ("burnout", (burnout_at, burnout_at)),
                     ("apogee", (int(z_arg[j]), int(apogee_at[j]))), ("landing", (i, i) if landed[j] else (-1, -1))]
            found = sorted(((name, at) for name, at in found if 0 <= at[1] <= i),
                           key=lambda item: (item[1][1], EVENTS.index(item[0])))
            ends[ids[j]] = (i, dict(found), float(speed[j]), float(s[j]), float(theta[j]), bool(on_rail[j]))
        alive &= ~ending
        n_alive -= n_end
        if not n_alive or n_alive * 2 < len(alive):   # the rest on their own
            if not n_alive:
                break
            keep = np.flatnonzero(alive)
            ids, group, alive = ids[keep], group.take(keep), alive[keep]
            cols = _as_slice(ids)
            theta, on_rail, travel, speed, s, x, h, m, burnt, pause = (
                a[keep] for a in (theta, on_rail, travel, speed, s, x, h, m, burnt, pause))
            vz_before, exit_at, apogee_at, stop = vz_before[keep], exit_at[keep], apogee_at[keep], stop[keep]
            first_stop = float(np.fmin.reduce(stop, initial=math.inf))   # (a NaN stop never stops: left out)
            z_top, z_arg, sin_t, cos_t = z_top[keep], z_arg[keep], sin_t[keep], cos_t[keep]
            railed = bool(np.count_nonzero(on_rail))
    return [(rows[k], climbs[k][0]) for k in _fill(climbs, ends, samples, ts)]


def _fill(climbs, ends, samples, ts) -> list:
    """Each climb's samples, events and state as ``Climb._steps`` leaves them, into its vehicle's ``kept``; the
    rows (indices into ``climbs``) filled. ``samples``: (steps, rows, (x, z, m after the step, vx, vz, the drag of
    the step from it, t)), as ``_climbs`` stepped them (the start's x, z, m, vx, vz and t filled here)."""
    samples[0, :, :5] = 0.0
    samples[0, :, 2] = [v.launch_mass for *_, v, _ in climbs]
    samples[0, :, 6] = ts[0]
    filled = []
    for row, ((c, _, _, v, launch), end) in enumerate(zip(climbs, ends)):
        if end is None or end is LEFT:
            continue
        i, found, c.speed, c.s, c.theta, c.on_rail = end
        samples[i, row, 5] = np.nan   # not stepped from yet
        c.t = ts[:i + 1]
        c.keep_columns(samples[:i + 1, row])
        c.found = {**c.found, **found}
        v.kept[climb_key(launch, c.dt)] = c
        filled.append(row)
    return filled


def _as_slice(ids: np.ndarray):
    """Rows ``ids`` (ascending) as a slice where they are a run (a slice copies many times faster than an index
    array), else as they are."""
    if len(ids) and ids[-1] - ids[0] + 1 == len(ids):
        return slice(int(ids[0]), int(ids[-1]) + 1)
    return ids
