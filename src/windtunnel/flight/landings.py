"""The checks' recovery flights of a sweep chunk at once: ``fly(method="memo", recovery_only=True)`` on climbs
flown in lock-step (lockstep.py), its array work done for every variant together.

Each variant's flight is the scalar one's: its ejection plan and climb events by the scalar code
(``trajectory.ejection_plan``, ``memo_steps.climb_events``), its settled descent (``recovery.descent_times``) and
its samples' Mach (``results.air_and_drag``'s, and whether their drag raises where it works it out: ``_air_and_drag``)
evaluated on arrays holding every variant's samples one after another, by the same operations, and its Flight made
by ``results.flight_of``. It goes into the variant's ``Vehicle.kept`` under ``trajectory.recovery_key``, where
``fly`` finds it.

Covered: a still-air launch, an ejection by the motor's delay or at apogee under a parachute or streamer with no
dual deploy (one ejected climbing rises on under it first, ``memo_steps.deployed_climb``, its samples the climb's
after the ejection's: those rises stepped together, ``_rises``), and a flight that lands under it. Anything else,
a sample series ``np.unique`` would reorder and whatever the scalar flight raises on, is left to ``fly``, which
flies it (and raises) as before.
"""
from __future__ import annotations

import math

import numpy as np

from .atmosphere import G0, kinematic_viscosity
from .fleet import Fleet
from .memo_steps import climb_events
from .recovery import DESCENT_POINTS, descent_times
from .results import Samples, downrange, flight_of
from .scratch import room


def land_ahead(fleet: Fleet, members, dt: float) -> None:
    """The recovery flight of each of ``members`` [(its row in ``fleet``, rocket, vehicle, launch, its climb)]
    into its vehicle's ``kept`` (the climbs: the memo's, step ``dt``, kept on the vehicles)."""
    from .trajectory import ejection_plan, recovery_key
    plans = [plan for plan in (_plan(member, dt, ejection_plan) for member in members) if plan is not None]
    with np.errstate(all="ignore"):
        plans = _rises(fleet.model.atmosphere, plans, dt)
        if not plans:
            return
        flights = _flights(fleet, plans)
    for (_, _, v, launch, *_), flight in zip(plans, flights):
        if flight is not None:
            v.kept[recovery_key(launch, dt)] = flight


def _plan(member, dt: float, ejection_plan):
    """(row, rocket, vehicle, launch, [the climb's samples to its ejection (``Climb.columns``), the ejection's
    sample, its state (t, x, z, vx, vz) where it is ejected climbing, else None], run, mode, delay, C_D·S, first,
    after, warnings) of a flight ``_flights`` covers, as ``fly`` and ``run_memo`` begin it (its rise under the
    device after an ejection climbing: ``_rises``); None: one left to ``fly``. ``ejection_plan``: trajectory's
    (imported by the caller once for all)."""
    row, rocket, v, launch, c = member
    if rocket.motor is None or not launch.wind.calm or v.atmosphere != launch.atmosphere or (
            v.thrusts and max(v.thrusts) <= v.launch_mass * G0 * math.cos(launch.angle)):
        return None
    warnings: list[str] = []
    try:
        mode, delay, cds, main, first, after = ejection_plan(rocket, v, launch, "memo", None, None, None, dt, 1e-7,
                                                             None, warnings)
        if mode == "none" or main is not None or not cds > 0:   # a ballistic fall or a dual deploy
            return None
        run, e, landed = climb_events(c, v, mode, delay, after)
    except Exception:   # noqa: BLE001 — fly meets it again in its own place (the assessment's), as before
        return None
    if landed or "rail_exit" not in run:
        return None
    state = c.state(e)
    if not state[1] / (DESCENT_POINTS - 1) > 0.0:   # its descent's heights would not fall
        return None
    run["ejection"] = (c.t[e], state)
    # ejected climbing: it rises on under its device to its apogee, as run_memo flies it (``_rises``)
    rising = (c.t[e], *state.tolist()) if state[3] > 0.0 else None
    return row, rocket, v, launch, [c.columns()[:e + 1], e, rising], run, mode, delay, cds, first, after, warnings


# A rise under the device stepped longer than this is left to ``fly`` (each step slows its climb by g·Δt at least)
MOST_RISE_STEPS = 100_000
LEFT = object()   # a plan left to ``fly``


def _rises(atmosphere, plans: list, dt: float) -> list:
    """``plans`` with the rise of each one ejected climbing (``memo_steps.deployed_climb``, its samples as a climb's
    columns (x, z, m, vx, vz, drag, t) in place of its state there, (7, steps), and its apogee into its run), the
    rises stepped together, each step one array operation for all, by the same operations as the scalar step (the
    air's density ``fast``'s, to the bit: ``Atmosphere.density_and_sound``; the speed ``math.hypot``'s); one whose
    rise does not end (a number not finite) left to ``fly``."""
    rising = [p for p in plans if p[4][2] is not None]
    if not rising:
        return plans
    t, x, h, vx, vz = (np.array(column) for column in zip(*(p[4][2] for p in rising)))
    m = m_start = np.array([p[4][0][-1, 2] for p in rising])   # the mass at the ejection, as the climb has it
    cds = np.array([p[8] for p in rising])
    k = len(rising)
    top = np.empty((5, k))   # each rise's last state (t, x, z, vx, vz): its apogee
    left = np.zeros(k, dtype=bool)
    steps = []   # per step, the rows stepped and their (x, z, vx, vz, t) after it
    rows = np.arange(k)
    fall = G0 * dt
    while True:
        if len(steps) == MOST_RISE_STEPS:
            left[rows] = True
            break
        # the drag ½ρv²·C_D·S over the mass, per m/s of speed, at the step's end (deployed_climb's implicit step)
        speed = np.array(list(map(math.hypot, vx.tolist(), vz.tolist())))
        slow = 1.0 + 0.5 * atmosphere.density_and_sound(h)[0] * speed * cds / m * dt
        up = (vz - fall) / slow
        going = up > 0.0
        if not going.all():   # these turn over in this step: their last sample is their apogee
            done = ~going
            top[:, rows[done]] = t[done], x[done], h[done], vx[done], vz[done]
            left[rows[done]] = np.isnan(up[done])   # (the scalar rise, which never ends)
            rows, t, x, h, vx, vz, slow, up, m, cds = (a[going] for a in (rows, t, x, h, vx, vz, slow, up, m, cds))
            if not len(rows):
                break
        vx, vz = vx / slow, up
        x, h, t = x + vx * dt, h + vz * dt, t + dt
        steps.append((rows, x, h, vx, vz, t))
    counts = np.zeros(k, dtype=int)
    # each rise's samples as a climb's columns (x, z, m: the ejection's, vx, vz, drag: 0, t); under the device the
    # rocket's own drag is not worked out (none to find), as the scalar flight's descent's
    samples = np.zeros((k, 7, len(steps)))
    samples[:, 2] = m_start[:, None]
    for i, (at, *values) in enumerate(steps):
        for column, value in zip((0, 1, 3, 4, 6), values):
            samples[at, column, i] = value
        counts[at] += 1
    for p, (t_top, *state), n, stuck, own in zip(rising, top.T.tolist(), counts.tolist(), left.tolist(), samples):
        if stuck:
            p[4][2] = LEFT
        else:
            p[5]["apogee"] = (t_top, np.array(state))
            p[4][2] = own[:, :n]
    return [p for p in plans if p[4][2] is not LEFT]


def _flights(fleet: Fleet, plans) -> list:
    """The Flight of each plan (None: left to ``fly``), every variant's samples in one array, one after another:
    its climb's to the ejection, then its descent's after the first."""
    model = fleet.model
    k = len(plans)
    cds = np.array([p[8] for p in plans])
    # each climb's samples 0…e (x, z, m, vx, vz, drag, t), then any rise under its device to the apogee (``_rises``:
    # (7, steps))
    climbs = [p[4][0] for p in plans]
    rises = [p[4][2] for p in plans]
    ejected = np.array([p[4][1] for p in plans])   # the ejection's sample in each
    # where the settled descent starts: the ejection, or the apogee above
    top = np.array([c[-1] if r is None or not r.shape[1] else r[:, -1] for c, r in zip(climbs, rises)])
    heights = np.linspace(top[:, 1], 0.0, DESCENT_POINTS)                       # settled_descent's
    down_t, vt = descent_times(model.atmosphere, cds, top[:, 2] * G0, top[:, 6], heights)
    landed = np.zeros((k, 4))   # each landing's state [x, 0, 0, −v], one row a plan
    landed[:, 0] = top[:, 0]
    landed[:, 3] = -vt[-1]
    for p, t_land, state in zip(plans, down_t[-1].tolist(), landed):
        p[5]["landing"] = (t_land, state)
    # the climb's samples 0…e, then the descent's 1…: the samples np.unique keeps (in this order) when the descent's
    # times rise from the ejection's (a climb's times rise step by step)
    ok = (np.diff(down_t, axis=0) > 0.0).all(axis=0)
    climbed = np.array([len(c) + (0 if r is None else r.shape[1]) for c, r in zip(climbs, rises)])
    sizes = climbed + DESCENT_POINTS - 1
    ends = np.cumsum(sizes)
    starts = ends - sizes
    # each descent's samples 1… as a climb's columns (x, z, m: unread, vx, vz, drag: to be worked out, t), and
    # every flight's columns, climb then descent, one flight after another, in rows 1… of one (8, samples) array
    down = np.empty((k, 7, DESCENT_POINTS - 1))
    down[:, 0] = top[:, :1]
    down[:, 1], down[:, 3], down[:, 4] = heights[1:].T, 0.0, -vt[1:].T
    down[:, 2], down[:, 5] = np.nan, np.nan
    down[:, 6] = down_t[1:].T
    columns = room("flights", (8, int(ends[-1])))   # (the chunk before's flights' room: scratch.py)
    np.concatenate([part for c, r, d in zip(climbs, rises, down) for part in ((c.T, d) if r is None else (c.T, r, d))],
                   axis=1, out=columns[1:])
    columns[6, starts + ejected] = np.nan   # the ejection's drag: to be worked out
    t, drag = columns[7], columns[6]
    x, z, vx, vz = columns[1], columns[2], columns[4], columns[5]
    speed, mach, refused = _air_and_drag(fleet, plans, (x, z, vx, vz), drag, starts + climbed, ends, cds)
    ways = [downrange(p[3]) for p in plans]
    if len(set(ways)) == 1:   # one launch bearing for all (as a sweep's): its two numbers, not one per sample
        east, north = ways[0]
    else:
        east, north = (np.repeat(np.array(u), sizes) for u in zip(*ways))
    ground = _on_ground(columns, east, north)
    peaks = _peaks(z, speed, mach, starts, ejected + 1, sizes)
    out = []
    for i, (p, end, size) in enumerate(zip(plans, ends.tolist(), sizes.tolist())):
        _, rocket, v, launch, _, run, mode, delay, cds_i, first, after, warnings = p
        if not ok[i] or i in refused:
            out.append(None)
            continue
        at = slice(end - size, end)
        samples = Samples(t[at], ground[:, at], speed[at], None, mach[at], None, None, None, None, peaks[i])
        try:
            out.append(flight_of(rocket, v, launch, run, mode, delay, cds_i, "memo", warnings, None, first, after,
                                 True, samples))
        except Exception:   # noqa: BLE001 — fly raises it too, in its own place
            out.append(None)
    return out


def _on_ground(columns: np.ndarray, east, north) -> np.ndarray:
    """``results.on_ground`` of the samples ``_flights`` joins (rows x, z, m, vx, vz from the second), made in their
    own rows (no copy of every flight's samples): [x·east, x·north, z, vx·east, vx·north, vz], the first six (the
    mass, read by none, gives its row to vx·east)."""
    np.multiply(columns[1], east, out=columns[0])
    np.multiply(columns[4], east, out=columns[3])
    if not (isinstance(north, float) and north == 1.0):   # (x · 1.0 is x, to the bit)
        np.multiply(columns[1], north, out=columns[1])
        np.multiply(columns[4], north, out=columns[4])
    return columns[:6]


def _peaks(z, speed, mach, starts, climbed, sizes) -> list:
    """``Samples.peaks`` of every plan's flight (its samples ``starts``…, ``sizes`` of them, one flight after
    another, the first ``climbed`` its climb's to its ejection), as ``flight_of`` finds them on its own: the first
    highest sample (``np.argmax``), the max speed and Mach up to the ejection (those ``climbed``: the rest's times,
    where ``_flights`` keeps the flight, are all after the ejection's) and the max Mach, each a maximum by the same
    ``np.maximum`` of the same samples; None for a flight with a NaN height (``flight_of`` finds its own)."""
    bounds = np.stack([starts, starts + climbed], axis=1).ravel()   # each climb's samples, then the rest
    fast_up = np.maximum.reduceat(speed, bounds)[::2]
    mach_up = np.maximum.reduceat(mach, bounds)[::2]
    fastest = np.maximum.reduceat(mach, starts)
    top = np.maximum.reduceat(z, starts)
    # each flight's first sample at its top (none in a flight whose top is NaN: it takes the sentinel's, unread)
    at_top = np.append(np.flatnonzero(z == np.repeat(top, sizes)), 0)
    first = at_top[np.searchsorted(at_top[:-1], starts)] - starts
    whole = ~np.isnan(top)
    return [(i, a, b, c) if w else None for i, a, b, c, w in zip(first.tolist(), fast_up.tolist(), mach_up.tolist(),
                                                                   fastest.tolist(), whole.tolist())]


def _air_and_drag(fleet: Fleet, plans, y, drag, descents, ends, cds) -> tuple:
    """``results.air_and_drag`` of every plan's samples (``y``: their rows x, z, vx, vz; each plan's descent's
    samples from ``descents``, its flight's up to ``ends``, under its ``cds``) as a recovery flight needs it:
    (speed, Mach, the plans whose drag raises where ``fly`` works it out). Its drag is read by no recovery flight,
    only whether working it out raises (fly then raises too): so the rocket's drag (the scalar ``cd``, as fly's
    build-up) is worked out where fly works it out, the air's density only where that or the canopy's drag asks
    it, and elsewhere only the temperature the speed of sound asks."""
    atmosphere = fleet.model.atmosphere
    speed = np.hypot(y[2], y[3])
    z = np.maximum(y[1], -500.0)
    mach = speed / atmosphere.sound_array(z)
    need = np.isnan(drag)   # the climb's samples: where it found none (its ejection); under a canopy its C_D·S's
    down = (descents[:, None] + np.arange(DESCENT_POINTS - 1)).ravel()
    canopy = np.repeat(cds, DESCENT_POINTS - 1)   # each descent sample's C_D·S
    need[down] = np.isnan(np.where(canopy > 0, 0.5 * atmosphere.air_array(z[down])[0] * speed[down]**2 * canopy,
                                   drag[down]))
    at = np.flatnonzero(need)
    rho, _, temperature = atmosphere.air_array(z[at])
    owner = np.searchsorted(ends, at, side="right")   # each sample's plan
    rows = np.array([p[0] for p in plans])[owner]
    reynolds = np.maximum(speed[at] * fleet.length[rows] / kinematic_viscosity(temperature, rho), 1.0)
    refused = set()
    for i, m, r in zip(owner.tolist(), mach[at].tolist(), reynolds.tolist()):
        try:
            plans[i][2].drag.cd(m, r)
        except Exception:   # noqa: BLE001 — as fly does when it works this drag out
            refused.add(i)
    return speed, mach, refused
