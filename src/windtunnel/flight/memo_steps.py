"""``fly(method="memo")``: the memo's own recipe, eqs. 28–35 stepped with a fixed Δt, descent by eqs. 26–27."""
from __future__ import annotations

import math
from bisect import bisect_left

import numpy as np

from .atmosphere import G0
from .rail import Launch
from .recovery import MAX_DESCENT, settled_descent, terminal_speed
from .vehicle import Vehicle


def run_memo(rocket, v: Vehicle, launch: Launch, mode: str, delay, cds: float, dt: float, rtol, main=None,
             after: float = 0.0) -> dict:
    """Memo eqs. 28–35 stepped with a fixed Δt; the descent at memo eq. 26's terminal speed (eq. 27).

    An early ejection is recorded and the climb stepped on without it to its ballistic apogee (for the
    ideal delay); the flight then continues from the ejection, rising on under its device to its apogee
    (``deployed_climb``) before the settled descent. The climb is the vehicle's ``Climb``, shared
    with any other flight of it. ``rocket`` and ``rtol`` are unused: the signature is the one
    ``solve.run_solve`` has, so ``fly`` calls either.
    """
    c = climb(v, launch, dt)
    events, e, landed = climb_events(c, v, mode, delay, after)
    # the main's event before the first device opens (a late drogue): the first sample from the apogee on at or
    # below its altitude, falling (OpenRocket's DeployEvent.ALTITUDE, which waits for nothing else)
    k = _main_sample(c, events, e, main) if mode != "none" and not landed else None
    end = e if k is None else k
    # The drag the climb found at each sample it stepped from; the last one's is left to the kinematics (NaN),
    # whether or not a longer flight of this vehicle stepped on from it: the same flight either way.
    drag = np.append(c.drag[:end], np.nan)
    segments = [(np.array(c.t[:end + 1]), np.array([c.x[:end + 1], c.z[:end + 1], c.vx[:end + 1],
                                                    c.vz[:end + 1]]), False, drag)]
    if landed:
        return {"segments": segments, **events}
    if k is not None:
        return _main_first(v, c, k, c.t[e], cds, dt, main, segments, events)
    t, x, h, m, vz = c.t[e], c.x[e], c.z[e], c.m[e], c.vz[e]
    if mode != "none":
        events["ejection"] = (t, np.array([x, h, c.vx[e], vz]))
    if mode != "none" and cds > 0 and vz > 0.0:   # ejected climbing: it rises on under the device to its apogee
        rise, (t, x, h, vx_top, vz) = deployed_climb(v, m, (t, x, h, c.vx[e], vz), dt, cds)
        segments.append(rise)
        events["apogee"] = (t, np.array([x, h, vx_top, vz]))
    # Descent: the memo's parachute flight at the terminal speed of eq. 26, t_p = h4 / V_p (eq. 27), with
    # the density following the altitude; without a recovery device, a ballistic fall stepped like the ascent.
    # A dual deploy's main (``main``: altitude, C_D·S) takes over from the drogue (``cds``) at its altitude, or
    # where the rocket turns down below it (set above the apogee); its delay is counted from there.
    if mode != "none" and main is not None:
        if h > main[0]:
            if cds > 0:
                segments.append(settled_descent(v.atmosphere, cds, m * G0, t, np.array([x, h, 0.0, 0.0]), main[0]))
                t, vz = float(segments[-1][0][-1]), float(segments[-1][1][3][-1])
            else:
                fall, t, vz = _fall(v, m, x, h, vz, t, dt, main[0])
                segments.append(fall)
            h = main[0]
        if main[2] > 0:   # it opens main[2] s after falling through its altitude (OpenRocket's deployDelay)
            if cds > 0:   # sinking at the drogue's eq. 26 speed there, its change over the delay neglected
                drop = terminal_speed(m * G0, cds, v.air(h)[0]) * main[2]
                segments.append(settled_descent(v.atmosphere, cds, m * G0, t, np.array([x, h, 0.0, 0.0]),
                                                max(h - drop, 0.0)))
                t, h, vz = float(segments[-1][0][-1]), float(segments[-1][1][1][-1]), float(segments[-1][1][3][-1])
            else:
                fall, t, vz = _fall(v, m, x, h, vz, t, dt, 0.0, t + main[2])
                segments.append(fall)
                h = float(fall[1][1][-1]) if len(fall[0]) else h
            if h <= 0.0:   # down before the main opens
                events["landing"] = (t, np.array([x, 0.0, 0.0, vz]))
                return {"segments": segments, **events}
        events["main"] = (t, np.array([x, h, 0.0, vz]))
        cds = main[1]
    if mode != "none" and cds > 0:
        segments.append(settled_descent(v.atmosphere, cds, m * G0, t, np.array([x, h, 0.0, 0.0])))
        events["landing"] = (float(segments[-1][0][-1]), segments[-1][1][:, -1])
        return {"segments": segments, **events}
    fall, t, vz = _fall(v, m, x, h, vz, t, dt, 0.0)
    segments.append(fall)
    events["landing"] = (t, np.array([x, 0.0, 0.0, vz]))
    return {"segments": segments, **events}


def _main_sample(c: "Climb", events: dict, e: int, main) -> int | None:
    """The climb's sample, before its ejection sample ``e``, where a dual deploy's main has its event (falling, from
    the apogee on, at or below its altitude); None: no main, ejected at or before the apogee, or not below it yet."""
    if main is None or "apogee" not in events:
        return None
    top = c.found["apogee"][0]   # (the highest sample: an ejection at apogee is the one after it, falling)
    return next((k for k in range(top + 1, e) if c.z[k] <= main[0]), None)


def _main_first(v: Vehicle, c: "Climb", k: int, t_eject: float, first: float, dt: float, main, segments,
                events) -> dict:
    """The descent from the climb's sample ``k``, the main's event, when the first device (C_D·S ``first``) opens
    later, at ``t_eject`` (as solve._main_first): each opens at its own time, a free fall stepped (``_fall``) until
    one is open, then each device's settled sink (eq. 26) held over the time to the next opening, and from the
    last the settled descent under both (eq. 27)."""
    t, x, h, m, vz = c.t[k], c.x[k], c.z[k], c.m[k], c.vz[k]
    cds = 0.0
    for when, name in sorted([(t + main[2], "main"), (t_eject, "ejection")]):
        if when > t and cds > 0:   # sinking at its eq. 26 speed there, its change over the wait neglected
            drop = terminal_speed(m * G0, cds, v.air(h)[0]) * (when - t)
            segments.append(settled_descent(v.atmosphere, cds, m * G0, t, np.array([x, h, 0.0, 0.0]),
                                            max(h - drop, 0.0)))
            t, h, vz = float(segments[-1][0][-1]), float(segments[-1][1][1][-1]), float(segments[-1][1][3][-1])
        elif when > t:
            fall, t, vz = _fall(v, m, x, h, vz, t, dt, 0.0, when)
            segments.append(fall)
            h = float(fall[1][1][-1]) if len(fall[0]) else h
        if h <= 0.0:   # down before it opens
            events["landing"] = (t, np.array([x, 0.0, 0.0, vz]))
            return {"segments": segments, **events}
        events[name] = (t, np.array([x, h, 0.0, vz]))
        cds += main[1] - first if name == "main" else first
    segments.append(settled_descent(v.atmosphere, cds, m * G0, t, np.array([x, h, 0.0, 0.0])))
    events["landing"] = (float(segments[-1][0][-1]), segments[-1][1][:, -1])
    return {"segments": segments, **events}


def climb_events(c: "Climb", v: Vehicle, mode: str, delay, after: float) -> tuple[dict, int, bool]:
    """(the events the flight's climb saw, the sample of its ejection or landing, whether it landed first): the
    climb ``c`` stepped as far as the flight needs (``run_memo``'s arguments)."""
    # The climb stops at the first step that has both the apogee and the ejection (at or after burnout).
    # (``after``: the first device opens that many seconds after its event, ``ejection.first_delay``)
    if mode in ("delay", "charge"):   # ("charge": the motor's, ahead of the electronics' apogee)
        t_stop = v.burn_time + delay + after
    elif mode == "apogee" and after > 0 and not c.until(-math.inf)[1]:
        t_stop = c.event("apogee")[0] + after
    else:
        t_stop = -math.inf if mode == "apogee" else math.inf
    n, landed = c.until(t_stop)
    events = {name: c.event(name) for name, (_, at) in c.found.items() if at <= n}   # what this flight saw
    events["coast_apogee"] = events.get("apogee")
    # The ejection: at apogee, or at the delay's step (the climb may have gone on past it to the apogee).
    e = bisect_left(c.t, t_stop) if math.isfinite(t_stop) and not landed else n
    if "apogee" in events and not landed and events["apogee"][0] > c.t[e]:
        del events["apogee"]      # the recovery device changes the rest of the climb (run_memo: deployed_climb)
    return events, e, landed


def deployed_climb(v: Vehicle, m: float, state, dt: float, cds: float) -> tuple:
    """The climb on from an early ejection, state (t, x, z, vx, vz), under the device just opened (C_D·S ``cds``,
    its drag alone as the point flight's descent, solve._descend) to its apogee, stepped as ``_fall``: (segment,
    the apogee's (t, x, z, vx, vz)). The memo's settled descent (eq. 26) then starts there: from the ejection it
    put the apogee where the rocket was still climbing (a 38 mm H143 ejected at 16 m/s: 754 m at 9.7 s, the
    point and rigid flights' 758 m at 10.4 s)."""
    t, x, h, vx, vz = state
    ts, xs, zs, vxs, vzs = [], [], [], [], []
    while True:
        # the drag ½ρv²·C_D·S over the mass, per m/s of speed, taken at the step's end (implicit: a canopy opening
        # fast slows a light rocket in less than a step, where an explicit step would reverse it)
        slow = 1.0 + 0.5 * v.air(h)[0] * math.hypot(vx, vz) * cds / m * dt
        up = (vz - G0 * dt) / slow
        if up <= 0.0:   # the next step turns it over: this sample is its apogee (the climb's, within a step)
            break
        vx, vz = vx / slow, up
        x, h, t = x + vx * dt, h + vz * dt, t + dt
        ts.append(t)
        xs.append(x)
        zs.append(h)
        vxs.append(vx)
        vzs.append(vz)
    return (np.array(ts), np.array([xs, zs, vxs, vzs]), True), (t, x, h, vx, vz)


def _fall(v: Vehicle, m: float, x: float, h: float, vz: float, t: float, dt: float, z_end: float,
          t_end: float = math.inf):
    """A ballistic fall on the rocket's own drag, stepped like the ascent, down to ``z_end`` (or until
    ``t_end``): (segment, time, vertical speed) at its end."""
    dts, dzs, dvz = [], [], []
    while h > z_end and t < t_end - 1e-9:
        if t > v.burn_time + MAX_DESCENT:
            raise ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after burnout")
        d, _ = v.drag_force(abs(vz), h, False)
        vz += (-G0 + math.copysign(d, -vz) / m) * dt
        h += vz * dt
        t += dt
        dts.append(t)
        dzs.append(max(h, z_end))
        dvz.append(vz)
    n = len(dts)
    return (np.array(dts), np.array([np.full(n, x), dzs, np.zeros(n), dvz]), True), t, vz


def climb(v: Vehicle, launch: Launch, dt: float) -> "Climb":
    """The vehicle's climb from ``launch`` with step ``dt``, kept on it for the flights that follow."""
    key = climb_key(launch, dt)
    if key not in v.kept:
        v.kept[key] = Climb(v, launch, dt)
    return v.kept[key]


def climb_key(launch: Launch, dt: float) -> tuple:
    """A climb's key in ``Vehicle.kept``."""
    return ("memo climb", launch, dt)


SAMPLES = ("x", "z", "vx", "vz", "m", "drag")   # a Climb's lists of samples besides their times
STATE = np.array([0, 1, 3, 4])   # the columns of x, z, vx, vz in ``Climb.keep_columns``' samples


class Climb:
    """The climb with nothing deployed, memo eqs. 28–35 stepped with a fixed Δt from the pad: the same
    whatever the ejection (the memo's recovery device acts only from the ejection on), so it is stepped once,
    as far as it is asked, and kept on the ``Vehicle`` (``Vehicle.kept``) for every flight of
    that vehicle: the best-delay search's climb to apogee and the flight with that delay share it.

    Samples ``t, x, z, vx, vz`` and the mass ``m`` after each step; ``drag``: the drag at each sample that
    the step from it used, N (one fewer than the samples: the flight's kinematics take it rather than
    evaluate the build-up again); ``found``: event name → (sample index, index of the step that found it:
    the apogee is found one step after its highest sample).
    """

    def __init__(self, v: Vehicle, launch: Launch, dt: float, travel: float | None = None):
        """``travel``: ``v.rail_travel(launch.rail_length)`` when known (lockstep.py's, of its rail phase)."""
        theta = math.pi / 2 - launch.angle          # path angle from the horizontal
        if launch.rail_length > 0 and not v.can_lift(math.sin(theta)):
            raise ValueError("the rocket never leaves the launch rail (its thrust never exceeds its weight)")
        self.v, self.dt = v, dt
        self.t, self.x, self.z, self.vx, self.vz, self.m = [0.0], [0.0], [0.0], [0.0], [0.0], [v.launch_mass]
        self.drag: list[float] = []
        self.found: dict[str, tuple[int, int]] = {}
        self.on_rail = launch.rail_length > 0
        if not self.on_rail:
            self.found["rail_exit"] = (0, 0)
        self.travel = v.rail_travel(launch.rail_length) if travel is None else travel
        self.speed, self.s, self.theta = 0.0, 0.0, theta

    def event(self, name: str) -> tuple[float, np.ndarray]:
        i = self.found[name][0]
        return self.t[i], self.state(i)

    def state(self, i: int) -> np.ndarray:
        """[x, z, vx, vz] at sample ``i``."""
        if self.__dict__.get("_columns") is not None:
            return self._columns[i][STATE]   # (a copy)
        return np.array([self.x[i], self.z[i], self.vx[i], self.vz[i]])

    def keep_columns(self, columns: np.ndarray) -> None:
        """Take the samples of a climb stepped elsewhere (lockstep.py) as one (samples, 7) array of x, z, m, vx,
        vz, the drag of the step from each sample (NaN after the last) and t: listed only when first read
        (``t``, which ``until`` searches, is given as a list besides). (The mass between the height and the
        velocity: the recovery flights' samples, landings.py, turn the ground's in the rows they are copied to.)"""
        for name in SAMPLES:
            self.__dict__.pop(name, None)
        self._columns = columns

    def columns(self) -> np.ndarray:
        """The samples as ``keep_columns`` takes them."""
        if self.__dict__.get("_columns") is not None:
            return self._columns
        return np.array([self.x, self.z, self.m, self.vx, self.vz, self.drag + [np.nan], self.t]).T

    def __getattr__(self, name: str):
        """A sample list of a climb kept as columns (``keep_columns``): all of them listed now, as ``_steps`` keeps
        them."""
        columns = self.__dict__.get("_columns")
        if name not in SAMPLES or columns is None:
            raise AttributeError(name)
        self.x, self.z, self.m, self.vx, self.vz, drag = columns[:, :6].T.tolist()
        self.drag, self._columns = drag[:-1], None
        return getattr(self, name)

    def until(self, t_stop: float) -> tuple[int, bool]:
        """(index of the first step at or after ``t_stop`` with the apogee found, False), stepping on as far as
        needed (``t_stop`` −inf: the apogee's; inf: none), or (the landing's, True) if it lands first."""
        while True:
            if "apogee" in self.found:
                i = max(self.found["apogee"][1], bisect_left(self.t, t_stop))
                if i < len(self.t):
                    return i, False
            if "landing" in self.found:
                return self.found["landing"][1], True
            self._steps(t_stop)

    def _steps(self, t_stop: float) -> None:
        """Step on until ``until``'s stop or the landing (the loop's state in locals: the inner loop)."""
        v, dt, found = self.v, self.dt, self.found
        ts, xs, zs, vxs, vzs, ms = self.t, self.x, self.z, self.vx, self.vz, self.m
        speed, s, theta, on_rail, travel = self.speed, self.s, self.theta, self.on_rail, self.travel
        t, x, h, m = ts[-1], xs[-1], zs[-1], ms[-1]
        thrust, drag_force, sin, cos, copysign = v.thrust, v.drag_force, math.sin, math.cos, math.copysign
        record_drag = self.drag.append
        rate = v.propellant / v.impulse if v.impulse > 0 else 0.0   # kg per N·s: Ẇ = T/I_sp (eq. 33)
        burnt, burn_time, limit = v.launch_mass - v.propellant, v.burn_time, v.burn_time + MAX_DESCENT
        while True:
            f = thrust(t)
            d, _ = drag_force(abs(speed), h, False)
            record_drag(d)
            accel = (f - copysign(d, speed)) / m - G0 * sin(theta)            # eq. 28
            if on_rail and speed <= 0.0 and accel < 0.0 and s <= 0.0:
                accel = 0.0                                                   # sitting on the pad
            dv = accel * dt                                                   # eq. 29
            ds = (speed + 0.5 * dv) * dt                                      # eq. 31
            if not on_rail and abs(speed) > G0 * dt:
                dtheta = -G0 * cos(theta) * dt / speed                        # eq. 34 (θ falls as gravity turns it)
                theta = max(theta + dtheta, -math.pi / 2)                     # eq. 35
            speed += dv                                                       # eq. 30
            s += ds
            x += ds * cos(theta)
            h += ds * sin(theta)
            m = max(m - f * rate * dt, burnt)                                 # eqs. 32–33
            t += dt
            ts.append(t)
            xs.append(x)
            zs.append(h)
            vxs.append(speed * cos(theta))
            vzs.append(speed * sin(theta))
            ms.append(m)
            i = len(ts) - 1
            if on_rail and s >= travel:
                on_rail = False
                found["rail_exit"] = (i, i)
            if "burnout" not in found and t >= burn_time:
                found["burnout"] = (i, i)
            if "apogee" not in found and "rail_exit" in found and vzs[-1] < 0.0 <= vzs[-2]:
                found["apogee"] = (int(np.argmax(zs)), i)
            if "apogee" in found and t >= t_stop:
                break
            if h < 0.0 and "rail_exit" in found:
                found["landing"] = (i, i)
                break
            if t > limit:
                raise ValueError("the memo method did not reach ejection")
        self.speed, self.s, self.theta, self.on_rail = speed, s, theta, on_rail
