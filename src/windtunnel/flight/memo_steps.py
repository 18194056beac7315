"""``fly(method="memo")``: the memo's own recipe, eqs. 28–35 stepped with a fixed Δt, descent by eqs. 26–27."""
from __future__ import annotations

import math

import numpy as np

from .atmosphere import G0
from .rail import Launch
from .recovery import MAX_DESCENT, settled_descent
from .vehicle import Vehicle


def run_memo(rocket, v: Vehicle, launch: Launch, mode: str, delay, cds: float, dt: float, rtol, main=None) -> dict:
    """Memo eqs. 28–35 stepped with a fixed Δt; the descent at memo eq. 26's terminal speed (eq. 27).

    An early ejection is recorded and the climb stepped on without it to its ballistic apogee (for the
    ideal delay); the flight then continues from the ejection. ``rocket`` and ``rtol`` are unused: the
    signature is the one ``solve.run_solve`` has, so ``fly`` calls either.
    """
    eject_at = None
    theta = math.pi / 2 - launch.angle          # path angle from the horizontal
    if launch.rail_length > 0 and not v.can_lift(math.sin(theta)):
        raise ValueError("the rocket never leaves the launch rail (its thrust never exceeds its weight)")
    speed, s, x, h, t = 0.0, 0.0, 0.0, 0.0, 0.0
    m = v.launch_mass
    rate = v.propellant / v.impulse if v.impulse > 0 else 0.0   # kg per N·s: Ẇ = T/I_sp (eq. 33)
    ts, xs, zs, vxs, vzs = [0.0], [0.0], [0.0], [0.0], [0.0]
    events: dict[str, tuple[float, np.ndarray]] = {}
    t_eject = None if mode != "delay" else v.burn_time + delay
    on_rail = launch.rail_length > 0
    travel = v.rail_travel(launch.rail_length)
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
        if on_rail and s >= travel:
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
    # A dual deploy's main (``main``: altitude, C_D·S) takes over from the drogue (``cds``) at its altitude.
    vz = vzs[-1]
    if mode != "none" and main is not None:
        if h > main[0]:
            if cds > 0:
                segments.append(settled_descent(v.air, cds, m * G0, t, np.array([x, h, 0.0, 0.0]), main[0]))
                t, vz = float(segments[-1][0][-1]), float(segments[-1][1][3][-1])
            else:
                fall, t, vz = _fall(v, m, x, h, vz, t, dt, main[0])
                segments.append(fall)
            h = main[0]
        events["main"] = (t, np.array([x, h, 0.0, vz]))
        cds = main[1]
    if mode != "none" and cds > 0:
        segments.append(settled_descent(v.air, cds, m * G0, t, np.array([x, h, 0.0, 0.0])))
        events["landing"] = (float(segments[-1][0][-1]), segments[-1][1][:, -1])
        return {"segments": segments, **events}
    fall, t, vz = _fall(v, m, x, h, vz, t, dt, 0.0)
    segments.append(fall)
    events["landing"] = (t, np.array([x, 0.0, 0.0, vz]))
    return {"segments": segments, **events}


def _fall(v: Vehicle, m: float, x: float, h: float, vz: float, t: float, dt: float, z_end: float):
    """A ballistic fall on the rocket's own drag, stepped like the ascent, down to ``z_end``:
    (segment, time, vertical speed) at its end."""
    dts, dzs, dvz = [], [], []
    while h > z_end:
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
