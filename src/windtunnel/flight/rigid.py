"""The rigid flight: rail, powered flight and coast with pitch and yaw in wind, then the drift under canopy.

The 12-component state of ``body.RigidBody`` (three translations, the axis direction and the angular
velocity; no roll) is integrated by Dormand & Prince's 5(4) pair with error control (relative 1e-5): the
step follows what changes — short while a gust or the rail exit sets the rocket oscillating at its pitch
frequency (3–30 Hz for a sport rocket), long in a quiet coast (up to 0.25 s) — and steps on every point of
the thrust curve. The rail phase is classical RK4 (no rotation there). Events (rail exit, apogee,
ejection, landing) are located by re-stepping from the step before them (secant on the step length). Under a
recovery device the rocket is a point mass drifting with the mean wind (memo eq. 25 against the airspeed);
once it sinks at memo eq. 26's terminal speed V_p(z) and drifts at the wind's speed, the rest of the descent
is a closed form: t = ∫ dz / V_p(z), x = ∫ w(z) / V_p(z) dz (memo eq. 27 with the wind), so a long descent
costs no steps.

On the rail the rocket is guided along it (the along-rail forces only); it leaves when its aft launch lug
or rail button clears the rail's top end (OpenRocket's effective rod length), with no rotation.
"""
from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np

from .atmosphere import G0, Atmosphere
from .body import RigidBody
from .ejection import ejection_time
from .nose_first import NoseFirstBody
from .recovery import MAX_DESCENT, terminal_speed
from .vehicle import MIN_TRAVEL, rail_travel

RAIL_STEP = 5e-3        # s, largest step on the rail
COAST_STEP = 0.25       # s, largest step in free flight
BURN_STEP = 0.05        # s, largest step while the motor burns (every thrust-curve point is stepped on)
DESCENT_STEP = 0.05     # s, under canopy until it settles
SETTLED = 1e-3          # the canopy has settled: |v_rel − (0, 0, −V_p)| below this fraction of V_p


def axial_acceleration(s, k, along_path: bool = False) -> float:
    """dv/dt (``k[3:6]``) along the rocket's axis (``s[6:9]``), + forward: negative when drag and gravity slow
    it. Under a recovery device (``along_path``) the axis is frozen and means nothing: there, along the path."""
    ux, uy, uz = s[6], s[7], s[8]
    speed = math.sqrt(s[3] ** 2 + s[4] ** 2 + s[5] ** 2)
    if along_path and speed > 1e-9:
        ux, uy, uz = s[3] / speed, s[4] / speed, s[5] / speed
    return k[3] * ux + k[4] * uy + k[5] * uz


def _descent_step(s, k1, wind) -> float:
    """The descent's step: DESCENT_STEP once the canopy has slowed the rocket, shorter while the drag of a
    canopy opened at speed is still braking it (about a tenth of the airspeed lost per step; the braking
    is stiff: a time constant of V_t²/(g·V), milliseconds for a deployment at burnout speed), and never longer
    than the drag's own time constant (``_drag_time``): settled under a canopy far too large, V_t ≪ 1 m/s."""
    airspeed = math.sqrt((s[3] - wind[0]) ** 2 + (s[4] - wind[1]) ** 2 + (s[5] - wind[2]) ** 2)
    accel = math.sqrt(k1[3] ** 2 + k1[4] ** 2 + k1[5] ** 2)
    h = DESCENT_STEP if accel == 0.0 else min(DESCENT_STEP, 0.1 * max(airspeed, 5.0) / accel)
    drag = math.sqrt(k1[3] ** 2 + k1[4] ** 2 + (k1[5] + G0) ** 2)   # the drag's deceleration: k1 less gravity
    return h if drag == 0.0 else min(h, _drag_time(airspeed, drag))


def _drag_time(airspeed, drag):
    """The drag's time constant m/(ρ V C_D·S) = V/(2 D/m) (quadratic drag: d(D/m)/dV = 2 D/(m V)) from the
    airspeed V and the drag's deceleration D/m: RK4 diverges on steps past 2.8 of them (its stability bound on
    the real axis), so a settled descent at V_t sinks on steps ≤ V_t/(2g), shorter than DESCENT_STEP only where
    V_t < 1 m/s (a canopy far too large for the rocket). Elementwise on columns too (rigid_phases)."""
    return airspeed / (2.0 * drag)


def _rk4(fn, t, s, h, k1):
    """One classical Runge–Kutta step, written out over the 12 components as ``_dp45``."""
    half = 0.5 * h   # (0.5 h) k as 0.5 * h * k is evaluated
    y0, y1, y2, y3, y4, y5, y6, y7, y8, y9, y10, y11 = s
    p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11 = k1
    k2 = fn(t + half, [y0 + half * p0, y1 + half * p1, y2 + half * p2, y3 + half * p3, y4 + half * p4, y5 + half * p5,
                       y6 + half * p6, y7 + half * p7, y8 + half * p8, y9 + half * p9, y10 + half * p10,
                       y11 + half * p11])
    q0, q1, q2, q3, q4, q5, q6, q7, q8, q9, q10, q11 = k2
    k3 = fn(t + half, [y0 + half * q0, y1 + half * q1, y2 + half * q2, y3 + half * q3, y4 + half * q4, y5 + half * q5,
                       y6 + half * q6, y7 + half * q7, y8 + half * q8, y9 + half * q9, y10 + half * q10,
                       y11 + half * q11])
    r0, r1, r2, r3, r4, r5, r6, r7, r8, r9, r10, r11 = k3
    k4 = fn(t + h, [y0 + h * r0, y1 + h * r1, y2 + h * r2, y3 + h * r3, y4 + h * r4, y5 + h * r5, y6 + h * r6,
                    y7 + h * r7, y8 + h * r8, y9 + h * r9, y10 + h * r10, y11 + h * r11])
    u0, u1, u2, u3, u4, u5, u6, u7, u8, u9, u10, u11 = k4
    h6 = h / 6.0
    return [y0 + h6 * (p0 + 2.0 * (q0 + r0) + u0), y1 + h6 * (p1 + 2.0 * (q1 + r1) + u1),
            y2 + h6 * (p2 + 2.0 * (q2 + r2) + u2), y3 + h6 * (p3 + 2.0 * (q3 + r3) + u3),
            y4 + h6 * (p4 + 2.0 * (q4 + r4) + u4), y5 + h6 * (p5 + 2.0 * (q5 + r5) + u5),
            y6 + h6 * (p6 + 2.0 * (q6 + r6) + u6), y7 + h6 * (p7 + 2.0 * (q7 + r7) + u7),
            y8 + h6 * (p8 + 2.0 * (q8 + r8) + u8), y9 + h6 * (p9 + 2.0 * (q9 + r9) + u9),
            y10 + h6 * (p10 + 2.0 * (q10 + r10) + u10), y11 + h6 * (p11 + 2.0 * (q11 + r11) + u11)]


# Dormand & Prince (1980) 5(4) tableau; the 5th-order solution is propagated, FSAL.
_DP_A = ((1 / 5,), (3 / 40, 9 / 40), (44 / 45, -56 / 15, 32 / 9),
         (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
         (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656))
_DP_C = (1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0)
_DP_B = (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84)
_DP_E = (71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40)
# error scale per state component: position m, velocity m/s, axis, angular velocity rad/s
_ATOL = (1e-4,) * 3 + (1e-5,) * 3 + (1e-5,) * 3 + (1e-3,) * 3
RTOL = 1e-5


def _dp45(fn, t, s, h, k1):
    """One Dormand–Prince step: (new state, its derivative, scaled error norm ≤ 1 to accept).

    Written out over the 12 named components (a loop over them costs more than an evaluation of ``fn``): each
    component's expression is the tableau's sum in its order, y + h (a_1 k1 + a_2 k2 + …)."""
    (a21,), (a31, a32), (a41, a42, a43), (a51, a52, a53, a54), (a61, a62, a63, a64, a65) = _DP_A
    c2, c3, c4, c5, c6 = _DP_C
    b1, _, b3, b4, b5, b6 = _DP_B
    e1, _, e3, e4, e5, e6, e7 = _DP_E
    tp, tv, tu, tw = _ATOL[0], _ATOL[3], _ATOL[6], _ATOL[9]   # position, velocity, axis, rotation
    y0, y1, y2, y3, y4, y5, y6, y7, y8, y9, y10, y11 = s
    p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11 = k1
    h21 = h * a21   # (h a21) p as h * a21 * p is evaluated
    k2 = fn(t + c2 * h, [y0 + h21 * p0, y1 + h21 * p1, y2 + h21 * p2, y3 + h21 * p3, y4 + h21 * p4, y5 + h21 * p5,
                         y6 + h21 * p6, y7 + h21 * p7, y8 + h21 * p8, y9 + h21 * p9, y10 + h21 * p10, y11 + h21 * p11])
    q0, q1, q2, q3, q4, q5, q6, q7, q8, q9, q10, q11 = k2
    k3 = fn(t + c3 * h, [y0 + h * (a31 * p0 + a32 * q0), y1 + h * (a31 * p1 + a32 * q1), y2 + h * (a31 * p2 + a32 * q2),
                         y3 + h * (a31 * p3 + a32 * q3), y4 + h * (a31 * p4 + a32 * q4), y5 + h * (a31 * p5 + a32 * q5),
                         y6 + h * (a31 * p6 + a32 * q6), y7 + h * (a31 * p7 + a32 * q7), y8 + h * (a31 * p8 + a32 * q8),
                         y9 + h * (a31 * p9 + a32 * q9), y10 + h * (a31 * p10 + a32 * q10),
                         y11 + h * (a31 * p11 + a32 * q11)])
    r0, r1, r2, r3, r4, r5, r6, r7, r8, r9, r10, r11 = k3
    k4 = fn(t + c4 * h, [y0 + h * (a41 * p0 + a42 * q0 + a43 * r0), y1 + h * (a41 * p1 + a42 * q1 + a43 * r1),
                         y2 + h * (a41 * p2 + a42 * q2 + a43 * r2), y3 + h * (a41 * p3 + a42 * q3 + a43 * r3),
                         y4 + h * (a41 * p4 + a42 * q4 + a43 * r4), y5 + h * (a41 * p5 + a42 * q5 + a43 * r5),
                         y6 + h * (a41 * p6 + a42 * q6 + a43 * r6), y7 + h * (a41 * p7 + a42 * q7 + a43 * r7),
                         y8 + h * (a41 * p8 + a42 * q8 + a43 * r8), y9 + h * (a41 * p9 + a42 * q9 + a43 * r9),
                         y10 + h * (a41 * p10 + a42 * q10 + a43 * r10), y11 + h * (a41 * p11 + a42 * q11 + a43 * r11)])
    u0, u1, u2, u3, u4, u5, u6, u7, u8, u9, u10, u11 = k4
    k5 = fn(t + c5 * h, [y0 + h * (a51 * p0 + a52 * q0 + a53 * r0 + a54 * u0),
                         y1 + h * (a51 * p1 + a52 * q1 + a53 * r1 + a54 * u1),
                         y2 + h * (a51 * p2 + a52 * q2 + a53 * r2 + a54 * u2),
                         y3 + h * (a51 * p3 + a52 * q3 + a53 * r3 + a54 * u3),
                         y4 + h * (a51 * p4 + a52 * q4 + a53 * r4 + a54 * u4),
                         y5 + h * (a51 * p5 + a52 * q5 + a53 * r5 + a54 * u5),
                         y6 + h * (a51 * p6 + a52 * q6 + a53 * r6 + a54 * u6),
                         y7 + h * (a51 * p7 + a52 * q7 + a53 * r7 + a54 * u7),
                         y8 + h * (a51 * p8 + a52 * q8 + a53 * r8 + a54 * u8),
                         y9 + h * (a51 * p9 + a52 * q9 + a53 * r9 + a54 * u9),
                         y10 + h * (a51 * p10 + a52 * q10 + a53 * r10 + a54 * u10),
                         y11 + h * (a51 * p11 + a52 * q11 + a53 * r11 + a54 * u11)])
    w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11 = k5
    k6 = fn(t + c6 * h, [y0 + h * (a61 * p0 + a62 * q0 + a63 * r0 + a64 * u0 + a65 * w0),
                         y1 + h * (a61 * p1 + a62 * q1 + a63 * r1 + a64 * u1 + a65 * w1),
                         y2 + h * (a61 * p2 + a62 * q2 + a63 * r2 + a64 * u2 + a65 * w2),
                         y3 + h * (a61 * p3 + a62 * q3 + a63 * r3 + a64 * u3 + a65 * w3),
                         y4 + h * (a61 * p4 + a62 * q4 + a63 * r4 + a64 * u4 + a65 * w4),
                         y5 + h * (a61 * p5 + a62 * q5 + a63 * r5 + a64 * u5 + a65 * w5),
                         y6 + h * (a61 * p6 + a62 * q6 + a63 * r6 + a64 * u6 + a65 * w6),
                         y7 + h * (a61 * p7 + a62 * q7 + a63 * r7 + a64 * u7 + a65 * w7),
                         y8 + h * (a61 * p8 + a62 * q8 + a63 * r8 + a64 * u8 + a65 * w8),
                         y9 + h * (a61 * p9 + a62 * q9 + a63 * r9 + a64 * u9 + a65 * w9),
                         y10 + h * (a61 * p10 + a62 * q10 + a63 * r10 + a64 * u10 + a65 * w10),
                         y11 + h * (a61 * p11 + a62 * q11 + a63 * r11 + a64 * u11 + a65 * w11)])
    x0, x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11 = k6
    new = [y0 + h * (b1 * p0 + b3 * r0 + b4 * u0 + b5 * w0 + b6 * x0),
           y1 + h * (b1 * p1 + b3 * r1 + b4 * u1 + b5 * w1 + b6 * x1),
           y2 + h * (b1 * p2 + b3 * r2 + b4 * u2 + b5 * w2 + b6 * x2),
           y3 + h * (b1 * p3 + b3 * r3 + b4 * u3 + b5 * w3 + b6 * x3),
           y4 + h * (b1 * p4 + b3 * r4 + b4 * u4 + b5 * w4 + b6 * x4),
           y5 + h * (b1 * p5 + b3 * r5 + b4 * u5 + b5 * w5 + b6 * x5),
           y6 + h * (b1 * p6 + b3 * r6 + b4 * u6 + b5 * w6 + b6 * x6),
           y7 + h * (b1 * p7 + b3 * r7 + b4 * u7 + b5 * w7 + b6 * x7),
           y8 + h * (b1 * p8 + b3 * r8 + b4 * u8 + b5 * w8 + b6 * x8),
           y9 + h * (b1 * p9 + b3 * r9 + b4 * u9 + b5 * w9 + b6 * x9),
           y10 + h * (b1 * p10 + b3 * r10 + b4 * u10 + b5 * w10 + b6 * x10),
           y11 + h * (b1 * p11 + b3 * r11 + b4 * u11 + b5 * w11 + b6 * x11)]
    k7 = fn(t + h, new)
    z0, z1, z2, z3, z4, z5, z6, z7, z8, z9, z10, z11 = k7
    n0, n1, n2, n3, n4, n5, n6, n7, n8, n9, n10, n11 = new
    err = max(abs(h * (e1 * p0 + e3 * r0 + e4 * u0 + e5 * w0 + e6 * x0 + e7 * z0)) / (tp + RTOL * abs(n0)),
              abs(h * (e1 * p1 + e3 * r1 + e4 * u1 + e5 * w1 + e6 * x1 + e7 * z1)) / (tp + RTOL * abs(n1)),
              abs(h * (e1 * p2 + e3 * r2 + e4 * u2 + e5 * w2 + e6 * x2 + e7 * z2)) / (tp + RTOL * abs(n2)),
              abs(h * (e1 * p3 + e3 * r3 + e4 * u3 + e5 * w3 + e6 * x3 + e7 * z3)) / (tv + RTOL * abs(n3)),
              abs(h * (e1 * p4 + e3 * r4 + e4 * u4 + e5 * w4 + e6 * x4 + e7 * z4)) / (tv + RTOL * abs(n4)),
              abs(h * (e1 * p5 + e3 * r5 + e4 * u5 + e5 * w5 + e6 * x5 + e7 * z5)) / (tv + RTOL * abs(n5)),
              abs(h * (e1 * p6 + e3 * r6 + e4 * u6 + e5 * w6 + e6 * x6 + e7 * z6)) / (tu + RTOL * abs(n6)),
              abs(h * (e1 * p7 + e3 * r7 + e4 * u7 + e5 * w7 + e6 * x7 + e7 * z7)) / (tu + RTOL * abs(n7)),
              abs(h * (e1 * p8 + e3 * r8 + e4 * u8 + e5 * w8 + e6 * x8 + e7 * z8)) / (tu + RTOL * abs(n8)),
              abs(h * (e1 * p9 + e3 * r9 + e4 * u9 + e5 * w9 + e6 * x9 + e7 * z9)) / (tw + RTOL * abs(n9)),
              abs(h * (e1 * p10 + e3 * r10 + e4 * u10 + e5 * w10 + e6 * x10 + e7 * z10)) / (tw + RTOL * abs(n10)),
              abs(h * (e1 * p11 + e3 * r11 + e4 * u11 + e5 * w11 + e6 * x11 + e7 * z11)) / (tw + RTOL * abs(n11)))

    return new, k7, err


def drive(steps):
    """The value of ``steps``, a flight (or a part of one) written as steps: a generator that yields each phase it
    asks (``Rail``, ``Free``, ``Descent``) and is sent its ``alone()``, and each Dormand–Prince step it takes
    (``dp45_steps``) as (RigidBody, t, state, h, k1) and is sent ``_dp45``'s (new state, its derivative, error) for
    it; or thrown what the step raised (where it asked for it, as if taken there). Taken here one by one; a sweep
    chunk's flights fly their phases together (rigid_lockstep.py, rigid_phases.py), the same numbers."""
    try:
        step = next(steps)
        while True:
            try:
                taken = _dp45(step[0].free, *step[1:]) if type(step) is tuple else step.alone()
            except Exception as exc:   # noqa: BLE001 — raised in the flight, where it took the step
                step = steps.throw(exc)
            else:
                step = steps.send(taken)
    except StopIteration as done:
        return done.value


def _normalise(s):
    """Keep the axis a unit vector and the angular velocity perpendicular to it (no roll)."""
    ux, uy, uz = s[6], s[7], s[8]
    n = math.sqrt(ux * ux + uy * uy + uz * uz)
    ux, uy, uz = ux / n, uy / n, uz / n
    dot = s[9] * ux + s[10] * uy + s[11] * uz
    s[6:12] = [ux, uy, uz, s[9] - dot * ux, s[10] - dot * uy, s[11] - dot * uz]
    return s


def _crossing(fn, t, s, k1, h, g0, g1, g):
    """(τ, state) where g(state) crosses zero within the step of length h from (t, s): secant on τ."""
    lo, hi, g_lo, g_hi = 0.0, h, g0, g1
    tau, state = h, None
    for _ in range(40):
        tau = lo + (hi - lo) * g_lo / (g_lo - g_hi) if g_hi != g_lo else 0.5 * (lo + hi)
        state = _rk4(fn, t, s, tau, k1)
        value = g(state)
        if abs(value) < 1e-10 or hi - lo < 1e-9:
            break
        if (value > 0) == (g_lo > 0):
            lo, g_lo = tau, value
        else:
            hi, g_hi = tau, value
    return tau, state


class Recorder:
    """The samples of a run: times, states, and per sample the acceleration (magnitude, and signed along the
    axis), Mach and angle of attack."""

    def __init__(self):
        self.segments = []
        self._open()

    def _open(self):
        self.t, self.s, self.extra = [], [], []
        self._blocks = []   # the segment's samples so far as arrays (times, states, samples), before ``t``'s

    @property
    def empty(self) -> bool:
        """No sample in the open segment yet."""
        return not self.t and not self._blocks

    def add(self, t, s, accel, mach, alpha, axial):
        self.t.append(t)
        self.s.append(list(s))
        self.extra.append((accel, mach, alpha, axial))

    def add_block(self, t, s, extra):
        """Samples flown on columns (rigid_phases.py): times (m,), states (12, m), [accel, Mach, α, axial] (4, m),
        after those added so far; the same numbers as ``add`` of each."""
        if len(t):
            self._flush()
            self._blocks.append((t, s, extra))

    def _flush(self):
        if self.t:
            self._blocks.append((np.array(self.t), np.array(self.s).T, np.array(self.extra).T))
            self.t, self.s, self.extra = [], [], []

    def close(self, descending: bool):
        """End a segment: (t, [x, y, z, vx, vy, vz], descending, [accel, Mach, α, axial accel], full states)."""
        self._flush()
        if self._blocks:
            t, full, extra = (self._blocks[0] if len(self._blocks) == 1 else
                              [np.concatenate(part, axis=-1) for part in zip(*self._blocks)])
            self.segments.append((t, full[:6], descending, extra, full))
        self._open()


SETTLED_HEIGHTS = 97   # the heights a settled descent's closed form is sampled at (``RigidFlight._settled``)


def own_atmosphere(v) -> Atmosphere | None:
    """The vehicle's ``Atmosphere`` where its air is that atmosphere's own (``fast``), else None."""
    atmosphere = getattr(v, "atmosphere", None)
    return atmosphere if isinstance(atmosphere, Atmosphere) and v.air == atmosphere.fast else None


class RigidFlight:
    """One rigid flight of a rocket from the pad; the ascent (to the ballistic apogee) is flown once."""

    def __init__(self, rocket, v, launch, start=None, nose_first: bool = False, roll: float | None = None,
                 body: RigidBody | None = None):
        """``start``: (t, 12-state) to fly on from instead of the rail (an upper stage at separation; t is
        on its own motor's clock, negative while it waits for ignition). ``nose_first``: its axis held along its
        airspeed (``nose_first.NoseFirstBody``: a spent stage with no corrective moment of its own). ``roll``:
        Barrowman's extra roll it flies at (body.most_restoring_roll's); None: the analysis's, the least stable.
        ``body``: that body (of ``rocket`` and ``v`` in ``launch``'s wind, at ``roll``), built beforehand."""
        self.rocket, self.v, self.launch, self.start = rocket, v, launch, start
        if body is None:
            body = (NoseFirstBody if nose_first else RigidBody)(rocket, v, launch.wind, roll=roll)
        self.body = body
        self.rail_dir = launch.rail_direction()
        self.knots = sorted([tk for tk in v.times if tk >= 0]) or [0.0]   # 0: an upper stage lit in flight
        self._ascent = None
        self.h0 = 1e-3             # the next free-flight step, carried between phases

    # --- samples -------------------------------------------------------------------------------------
    def _sample(self, rec, t, s, k, along_path: bool = False):
        """Record state ``s`` with its kinematic acceleration |dv/dt| (from ``k`` = ds/dt, just evaluated at
        ``s``) and its signed component along the axis, Mach and α."""
        alpha, airspeed, a = self.body.last
        rec.add(t, s, math.sqrt(k[3] ** 2 + k[4] ** 2 + k[5] ** 2), airspeed / a, alpha,
                axial_acceleration(s, k, along_path))

    def _next_knot(self, t):
        """The first thrust-curve point after ``t`` (inf: none)."""
        i = bisect_right(self.knots, t + 1e-12)
        return self.knots[i] if i < len(self.knots) else math.inf

    # --- phases ----------------------------------------------------------------------------------------
    def rail(self, rec):
        """Along the rail to the lug's clearance: (time, state) at exit, or None if the rocket never leaves."""
        ux, uy, uz = self.rail_dir
        # A lug already above the rail's top (or no rail) guides nothing: the rocket still waits on the pad
        # until its thrust beats its weight, then is free after the first centimetre.
        travel = max(rail_travel(self.rocket, self.launch.rail_length), MIN_TRAVEL)
        s = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, ux, uy, uz, 0.0, 0.0, 0.0]
        fn = lambda t, y: self.body.rail(t, y, ux, uy, uz)   # noqa: E731
        t, end = 0.0, self.v.burn_time + 5.0
        h_max = min(RAIL_STEP, max(self.v.burn_time / 100.0, 1e-4))
        along = lambda y: y[0] * ux + y[1] * uy + y[2] * uz - travel   # noqa: E731
        while t < end:
            k1 = fn(t, s)
            self._sample(rec, t, s, k1)
            h = min(h_max, self._next_knot(t) - t)
            s1 = _rk4(fn, t, s, h, k1)
            if along(s1) >= 0:
                tau, s1 = _crossing(fn, t, s, k1, h, along(s), along(s1), along)
                return t + tau, s1
            t, s = t + h, s1
            if t > self.v.burn_time and s[3] * ux + s[4] * uy + s[5] * uz <= 0:
                return None
        return None

    def free(self, rec, t, s, stop: float, events: dict, want_apogee=True, until: float = math.inf):
        """Free flight from (t, s) until ``stop``, apogee (if wanted) or landing: (t, s, what ended it); or at its
        first sample at or past ``until`` ("until": the steps are those of the flight on, not shortened to it).

        Dormand–Prince 5(4) with error control: where nothing oscillates the step grows to what the
        translation needs (and the stability limit of the pitch motion); a gust or a tumble shortens it.
        """
        return drive(self.dp45_steps(rec, t, s, stop, events, want_apogee, until))

    def free_steps(self, rec, t, s, stop: float, events: dict, want_apogee=True, until: float = math.inf):
        """``free`` as steps (``drive``): the whole phase asked of the caller (``Free``)."""
        return (yield Free(self, rec, t, s, stop, events, want_apogee, until))

    def dp45_steps(self, rec, t, s, stop: float, events: dict, want_apogee=True, until: float = math.inf):
        """``free`` as steps (``drive``): each Dormand–Prince step asked of the caller."""
        fn = self.body.free
        burn = self.v.burn_time
        k1 = fn(t, s)
        h = self.h0
        while True:
            self._sample(rec, t, s, k1)
            if t >= stop - 1e-12:
                return t, s, "stop"
            if t >= until:
                return t, s, "until"
            h_cap = min(COAST_STEP if t >= burn else BURN_STEP, self._next_knot(t) - t, stop - t)
            while True:
                step = min(h, h_cap)
                s1, k7, err = yield self.body, t, s, step, k1
                if err <= 1.0:
                    break
                h = step * max(0.2, 0.9 * err ** -0.2)
            h = step * min(5.0, 0.9 * err ** -0.2) if err > 0 else step * 5.0
            self.h0 = min(h, COAST_STEP)
            s1 = _normalise(s1)
            if want_apogee and s[5] > 0 and s1[5] <= 0:
                tau, se = _crossing(fn, t, s, k1, step, s[5], s1[5], lambda y: y[5])
                te, se = t + tau, _normalise(se)
                events["apogee"] = (te, np.array(se[:6]))
                self._sample(rec, te, se, fn(te, se))
                return te, se, "apogee"
            if s[2] > 0 and s1[2] <= 0 and s1[5] < 0:
                tau, se = _crossing(fn, t, s, k1, step, s[2], s1[2], lambda y: y[2])
                te, se = t + tau, _normalise(se)
                events["landing"] = (te, np.array(se[:6]))
                self._sample(rec, te, se, fn(te, se))
                return te, se, "landing"
            t, s, k1 = t + step, s1, k7
            if t > MAX_DESCENT + burn:
                raise ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after launch")

    def ascent(self, until: float = math.inf):
        """Rail, burn and coast to the ballistic apogee (or landing): (segments, events, (t, state) at the end).
        ``until``: the coast ends at its first sample at or past it (a stack separating then, whose flight on is
        not read; nor kept), unless it peaks or lands before."""
        return drive(self.ascent_steps(until))

    def ascent_steps(self, until: float = math.inf):
        """``ascent`` as steps (``drive``)."""
        if self._ascent is not None:
            return self._ascent
        rec = Recorder()
        events = {}
        if self.start is not None:
            t, s = self.start[0], list(self.start[1])
            events["start"] = (t, np.array(s[:6]))
        else:
            exit_state = yield Rail(self, rec)
            if exit_state is None:
                raise ValueError("the rocket never leaves the launch rail")
            t, s = exit_state
            events["rail_exit"] = (t, np.array(s[:6]))
            rec.close(False)
        t_burn, why = self.v.burn_time, "stop"
        if t < 0:   # an upper stage coasting unlit to its ignition: a peak on the way is not its apogee, lit it
            # climbs on (a sustainer lit 0.66 s past its coast's peak, 272 m, climbed to 634 m), unless it lands first
            t, s, why = yield from self.free_steps(rec, t, s, 0.0, events, want_apogee=False)
        if why == "stop" and t < t_burn:
            t, s, why = yield from self.free_steps(rec, t, s, t_burn, events)
            if why == "stop":
                events["burnout"] = (t, np.array(s[:6]))
        elif why == "stop" and self.start is None:   # burnt out on the rail: its state then (as solve.py's point
            # mass), not the rail exit's (a 1/4A3T's 0.25 s burn read "burnout 17.6 m/s, 6 m" at the 0.44 s exit)
            events["burnout"] = (t_burn, np.array(_state_at(self, rec.segments, t_burn)[2][:6]))
        elif why == "stop":
            events["burnout"] = (t, np.array(s[:6]))
        if why == "stop":
            t, s, why = yield from self.free_steps(rec, t, s, t + MAX_DESCENT, events, until=until)
        rec.close(False)
        flown = (rec.segments, events, (t, s))
        if why != "until":
            self._ascent = flown
        return flown

    def descent_steps(self, rec, t, s, cds: float, events: dict, main=None, drogue=None):
        """``descent`` as steps (``drive``): the whole descent asked of the caller (``Descent``)."""
        yield Descent(self, rec, t, s, cds, events, main, drogue)

    def descent(self, rec, t, s, cds: float, events: dict, main=None, drogue=None):
        """Point mass under the recovery device (or the rocket's own drag) from (t, s) to the ground; ``main``
        (altitude, C_D·S, delay): the main of a dual deploy, opening ``delay`` s (OpenRocket's deployDelay) after
        it falls through that altitude, or after the rocket turns down below it (OpenRocket's DeployEvent.ALTITUDE);
        ``drogue`` (time, C_D·S): a first device still to open, beside a main whose event came first (a late
        charge: ``run_rigid_steps``). (A sweep chunk's descents are flown together: rigid_phases.py.)"""
        body = self.body
        weight = body.thrust_and_mass(t)[1] * G0
        opens = math.inf   # when the main opens, once it has fallen through its altitude
        if main is not None and s[2] <= main[0] and s[5] <= 1e-6:   # already below it, falling: its event is now
            opens = t + main[2]
        fn = body.descent_of(cds)
        while True:
            if drogue is not None and t >= drogue[0] - 1e-9:   # the first device opens beside the main
                events["ejection"] = (t, np.array(s[:6]))
                cds, drogue = cds + drogue[1], None
                fn = body.descent_of(cds)
            if t >= opens - 1e-9:   # (the step before it ends on it)
                events["main"] = (t, np.array(s[:6]))
                cds, main, opens = main[1] - (drogue[1] if drogue is not None else 0.0), None, math.inf
                fn = body.descent_of(cds)
            k1 = fn(t, s)
            self._sample(rec, t, s, k1, along_path=True)
            mean = body.wind_mean(s[2])
            if cds > 0 and opens == math.inf and drogue is None:
                vt = terminal_speed(weight, cds, self.v.air(max(s[2], -500.0))[0])
                gx, gy, _ = mean
                if math.sqrt((s[3] - gx) ** 2 + (s[4] - gy) ** 2 + (s[5] + vt) ** 2) < SETTLED * vt and s[2] > 0:
                    rec.close(True)
                    t, s = self._settled(rec, t, s, cds, weight, events, 0.0 if main is None else main[0])
                    if main is None:
                        return
                    opens = t + main[2]
                    continue
            h = min(_descent_step(s, k1, mean), opens - t, drogue[0] - t if drogue is not None else math.inf)
            try:
                s1 = _rk4(fn, t, s, h, k1)
            except (ZeroDivisionError, OverflowError):   # the state ran out of the atmosphere table
                s1 = [math.inf]
            if not all(map(math.isfinite, s1)) or abs(s1[2]) > 1e6:
                raise ValueError("the descent under the recovery device diverges with its fixed time step "
                                 "(deployed at high speed: try --eject apogee or a longer --delay)")
            if s[5] > 0 and s1[5] <= 0 and ("apogee" not in events or main is not None and opens == math.inf):
                tau, se = _crossing(fn, t, s, k1, h, s[5], s1[5], lambda y: y[5])
                events.setdefault("apogee", (t + tau, np.array(se[:6])))
                if main is not None and opens == math.inf and se[2] <= main[0]:   # it turns down below the main's
                    t, s = t + tau, list(se)   # altitude (ejected climbing): its event is now
                    opens = t + main[2]
                    continue
            if main is not None and opens == math.inf and s1[5] < 0 and s[2] > main[0] >= s1[2]:
                alt = main[0]   # falling through the main's altitude
                tau, se = _crossing(fn, t, s, k1, h, s[2] - alt, s1[2] - alt, lambda y: y[2] - alt)
                t, s = t + tau, list(se)
                opens = t + main[2]
                continue
            if s1[2] <= 0 and s1[5] < 0:
                tau, se = _crossing(fn, t, s, k1, h, s[2], s1[2], lambda y: y[2])
                events["landing"] = (t + tau, np.array(se[:6]))
                self._sample(rec, t + tau, se, fn(t + tau, se), along_path=True)
                rec.close(True)
                return
            t, s = t + h, s1
            if t > MAX_DESCENT + self.v.burn_time:
                raise ValueError(f"the rocket had not landed {MAX_DESCENT:.0f} s after launch")

    def _air_column(self, heights: list) -> tuple:
        """(density, speed of sound) at ``heights``, ``v.air``'s: on the column where it is its atmosphere's."""
        atmosphere = own_atmosphere(self.v)
        if atmosphere is not None:
            return atmosphere.density_and_sound(heights)
        rho, a, _ = np.array([self.v.air(z) for z in heights]).T
        return rho, a

    def _settled(self, rec, t0, s0, cds, weight, events, z_end: float = 0.0):
        """The settled descent in closed form: sinking at V_p(z) (memo eq. 26), drifting with the mean wind, to
        the ground (its landing) or to ``z_end`` (where a main opens): (t, 12-state) at its end."""
        z = np.linspace(float(s0[2]), z_end, SETTLED_HEIGHTS)
        heights = z.tolist()   # (plain floats: the same numbers, a fraction of numpy scalars' cost)
        rho, a = self._air_column(heights)
        vt = np.sqrt(2.0 * weight / (cds * rho))   # terminal_speed's (memo eq. 26) on the column: the same operations
        if self.body.wind.speed == 0.0:   # calm: the mean wind the same at every height
            mean = np.full((len(heights), 3), self.body.wind_mean(0.0))
        else:
            mean = np.array([self.body.wind_mean(zi) for zi in heights])
        dz = -np.diff(z)
        inverse = 1.0 / vt
        t = t0 + np.concatenate([[0.0], np.cumsum(0.5 * (inverse[1:] + inverse[:-1]) * dz)])
        drift = [np.concatenate([[s0[i]], s0[i] + np.cumsum(0.5 * (mean[1:, i] * inverse[1:]
                                                                 + mean[:-1, i] * inverse[:-1]) * dz)])
                 for i in (0, 1)]
        y = np.array([drift[0], drift[1], z, mean[:, 0], mean[:, 1], -vt])
        extra = np.array([np.zeros_like(z), vt / a, np.zeros_like(z), np.zeros_like(z)])
        rec.segments.append((t, y, True, extra, None))
        if z_end <= 0.0:
            events["landing"] = (float(t[-1]), y[:, -1])
        return float(t[-1]), list(y[:, -1]) + list(s0[6:12])


class Free:
    """A flight's free-flight phase (``RigidFlight.free``'s arguments) asked of the caller of its steps as one phase
    (``Descent``'s way): flown ``alone()`` (``dp45_steps``, driven), or a sweep chunk's with the others'
    (rigid_phases.frees_together)."""

    def __init__(self, flight: RigidFlight, rec: Recorder, t, s, stop: float, events: dict, want_apogee: bool,
                 until: float):
        self.flight, self.rec, self.t, self.s, self.stop = flight, rec, t, s, stop
        self.events, self.want_apogee, self.until = events, want_apogee, until

    def alone(self):
        return drive(self.flight.dp45_steps(self.rec, self.t, self.s, self.stop, self.events, self.want_apogee,
                                            self.until))

    @property
    def together(self) -> bool:
        """Whether ``rigid_phases.frees_together`` covers it: in calm air (``FreeRows``, a nose-held body too)."""
        return self.flight.body.wind.speed == 0.0


class Rail:
    """A flight's rail phase (``RigidFlight.rail``) asked of the caller of its steps as one phase (``Descent``'s
    way): flown ``alone()``, or a sweep chunk's with the others' (rigid_phases.rails_together)."""

    def __init__(self, flight: RigidFlight, rec: Recorder):
        self.flight, self.rec = flight, rec

    def alone(self):
        return self.flight.rail(self.rec)

    @property
    def together(self) -> bool:
        """Whether ``rigid_phases.rails_together`` covers it: in calm air, its samples the first of its recorder's."""
        return self.flight.body.wind.speed == 0.0 and self.rec.empty


class Descent:
    """A flight's descent (``RigidFlight.descent``'s arguments) asked of the caller of its steps as one phase:
    ``drive`` flies it ``alone()``, a sweep chunk's flights with the others' (rigid_phases.descents_together)."""

    def __init__(self, flight: RigidFlight, rec: Recorder, t, s, cds: float, events: dict, main, drogue=None):
        self.flight, self.rec, self.t, self.s, self.cds, self.events, self.main = flight, rec, t, s, cds, events, main
        self.drogue = drogue

    def alone(self) -> None:
        self.flight.descent(self.rec, self.t, self.s, self.cds, self.events, self.main, self.drogue)

    @property
    def together(self) -> bool:
        """Whether ``rigid_phases.descents_together`` covers it: under one device in calm air, from its start."""
        return (self.flight.body.wind.speed == 0.0 and self.cds > 0 and self.main is None
                and self.rec.empty)


def run_rigid_steps(rocket, v, launch, mode: str, delay, cds: float, flight: RigidFlight, main=None,
                    after: float = 0.0):
    """The run dict ``results.assemble`` reads, as steps (``drive``): segments (t, [x, y, z, vx, vy, vz],
    descending, extras) and events; ejection at the delay (or apogee, or never) and ``after`` s more
    (``ejection.first_delay``), then the descent (``main``: see ``descent``)."""
    segments, ascent_events, (t_end, s_end) = yield from flight.ascent_steps()
    segments, events = list(segments), dict(ascent_events)
    events["coast_apogee"] = events.get("apogee")
    if "landing" in events:
        return {"segments": segments, **events}
    t_apogee = events["apogee"][0]
    t_eject = ejection_time(mode, delay, v.burn_time, t_apogee, after)
    if t_eject is not None and flight.start is not None:
        t_eject = max(t_eject, flight.start[0])   # a dropped stage whose charge fired before it separated
    rec = Recorder()
    if t_eject is not None and t_eject <= t_apogee:
        t0, s0 = _cut(flight, segments, t_eject)
        if t_eject < t_apogee:
            del events["apogee"]
    else:
        t0, s0, why = yield from flight.free_steps(rec, t_end, list(s_end), t_eject if t_eject is not None else
                                                   math.inf, events, want_apogee=False)
        rec.close(False)
        segments += rec.segments
        rec = Recorder()
        if why == "landing":
            return {"segments": segments, **events}
        t_main = _main_time(flight, segments, events["apogee"], main) if main is not None else None
        if t_main is not None and t_main < t0:   # the main's event before the drogue opens (a late charge)
            t_main, s_main = _cut(flight, segments, t_main)
            yield from flight.descent_steps(rec, t_main, list(s_main), 0.0, events, main, (t0, cds))
            segments += rec.segments
            return {"segments": segments, **events}
    events["ejection"] = (t0, np.array(s0[:6]))
    yield from flight.descent_steps(rec, t0, list(s0), cds, events, main)
    segments += rec.segments
    return {"segments": segments, **events}


def _main_time(flight: RigidFlight, segments: list, apogee, main) -> float | None:
    """When a dual deploy's main has its event on the free fall from the ``apogee`` (t, state) that ``segments``
    end with: the apogee itself where it is at or below the main's altitude, else where the fall passes down
    through it (OpenRocket's DeployEvent.ALTITUDE), found on the samples and refined on the re-stepped state; None:
    not within them."""
    t_top, alt = apogee[0], main[0]
    if apogee[1][2] <= alt:
        return t_top
    ts, ys = segments[-1][0], segments[-1][1]
    below = np.flatnonzero((ts > t_top) & (ys[2] <= alt))
    if not below.size or below[0] == 0:
        return None
    i = below[0]
    t = float(ts[i - 1] + (ts[i] - ts[i - 1]) * (ys[2, i - 1] - alt) / (ys[2, i - 1] - ys[2, i]))
    for _ in range(2):   # Newton on the height: dz/dt is the vertical speed
        state = _state_at(flight, segments, t)[2]
        t = min(max(t - (state[2] - alt) / state[5], float(ts[i - 1])), float(ts[i]))
    return t


def _state_at(flight: RigidFlight, segments: list, t_cut: float) -> tuple:
    """(the segment's index, its ds/dt, the full state at ``t_cut``), re-stepped from the sample before it."""
    for k, (ts, ys, desc, extra, full) in enumerate(segments):
        if ts[0] <= t_cut <= ts[-1] and full is not None:
            break
    else:
        raise ValueError(f"{t_cut:.3f} s falls outside the flown ascent")
    i = max(int(np.searchsorted(ts, t_cut, side="right")) - 1, 0)
    s0 = full[:, i].tolist()
    fn = flight.body.free if k > 0 else (lambda t, y: flight.body.rail(t, y, *flight.rail_dir))
    tau = t_cut - float(ts[i])
    return k, fn, (_normalise(_rk4(fn, float(ts[i]), s0, tau, fn(float(ts[i]), s0))) if tau > 0 else s0)


def _cut(flight: RigidFlight, segments: list, t_cut: float):
    """Cut the ascent's samples at ``t_cut`` (in place) and give the state there, re-stepped from the sample
    before it."""
    k, fn, state = _state_at(flight, segments, t_cut)
    ts, ys, desc, extra, full = segments[k]
    a = flight.v.air(max(state[2], -500.0))[1]
    k1 = fn(t_cut, state)
    row = [math.sqrt(k1[3] ** 2 + k1[4] ** 2 + k1[5] ** 2), flight.body.airspeed(t_cut, state) / a,
           flight.body.alpha(t_cut, state), axial_acceleration(state, k1)]
    keep = ts < t_cut
    n = int(np.count_nonzero(keep))
    keep = slice(0, n) if keep[:n].all() else keep   # (a segment's samples in time order: those before, a first run)
    segments[k] = (np.append(ts[keep], t_cut), _with_column(ys[:, keep], state[:6]), desc,
                   _with_column(extra[:, keep], row), _with_column(full[:, keep], state))
    del segments[k + 1:]
    return t_cut, state


def _with_column(rows: np.ndarray, column) -> np.ndarray:
    """``np.column_stack([rows, column])`` of a 2-d ``rows``, filled in place."""
    out = np.empty((rows.shape[0], rows.shape[1] + 1))
    out[:, :-1] = rows
    out[:, -1] = column
    return out


TUMBLE_ALPHA = math.radians(45.0)   # beyond this, with the air still gripping, the rocket is not flying nose first


def dynamics(flight, rf: RigidFlight, run: dict, every_figure: bool = True):
    """The angle of attack reached, the weathercocking and the pitch dynamics of a flown rigid Flight.
    ``every_figure``: False gives the stability figures' first alone (at rail exit or the start: what ``tumbled``
    reads), for a flight only the checks read (``trajectory.fly_steps``' ``checks_only``)."""
    from .results import Dynamics
    body, launch = rf.body, rf.launch
    t, alpha = flight.t, flight.alpha
    airspeed = flight.mach * rf.v.atmosphere.sound_array(np.maximum(flight.z, -500.0))   # fast_array's, alone
    t_exit, s_exit = run["rail_exit"] if "rail_exit" in run else run["start"]
    i_exit = int(np.searchsorted(t, t_exit))
    v_exit = float(airspeed[min(i_exit, len(t) - 1)])
    alpha_exit = float(np.interp(t_exit, t, alpha))
    peak = flight.coast_apogee or flight.apogee
    end = min(peak.time, flight.ejection.time if flight.ejection else math.inf)
    after = (t >= t_exit) & (t <= end)
    gripping = after & (airspeed >= v_exit)
    # the largest α and the Mach there (the CP there is at that Mach, checks.margin_at): at rail exit (or the start)
    # unless the flight meets a larger one after
    alpha_max, mach_there, t_there = alpha_exit, float(np.interp(t_exit, t, flight.mach)), float(t_exit)
    if gripping.any():
        k = int(np.flatnonzero(gripping)[np.argmax(alpha[gripping])])
        if alpha[k] >= alpha_exit:
            alpha_max, mach_there, t_there = float(alpha[k]), float(flight.mach[k]), float(t[k])

    figures = [body.stability("rail_exit" if "rail_exit" in run else "start", t_exit, v_exit, float(s_exit[2]))]
    if after.any() and every_figure:
        i = int(np.argmax(np.where(after, airspeed, -1.0)))
        figures.append(body.stability("max_speed", float(t[i]), float(airspeed[i]), float(flight.z[i])))
    if flight.burnout is not None and every_figure and flight.burnout.time >= t_exit:   # (on the rail: no pitching)
        tb = flight.burnout.time
        figures.append(body.stability("burnout", tb, float(np.interp(tb, t, airspeed)), flight.burnout.altitude))

    weathercock = tilt = 0.0
    if "burnout" in run:
        vb = np.asarray(run["burnout"][1][3:6], dtype=float)
        if np.linalg.norm(vb) > 1e-9:
            vb = vb / np.linalg.norm(vb)
            rail = np.array(rf.rail_dir)
            tilt = math.acos(min(1.0, float(vb[2])))
            weathercock = math.acos(max(-1.0, min(1.0, float(vb @ rail))))
            if not launch.wind.calm:
                ex, ey = launch.wind.downwind
                if (vb[0] - rail[0]) * -ex + (vb[1] - rail[1]) * -ey < 0:
                    weathercock = -weathercock    # turned downwind
    tumbled = None
    wild = gripping & (alpha > TUMBLE_ALPHA) if gripping.any() else after & (alpha > TUMBLE_ALPHA)
    if wild.any():
        k = int(np.argmax(wild))
        tumbled = (f"TUMBLED: the angle of attack reached {math.degrees(float(alpha[after].max())):.0f}° "
                   f"({math.degrees(float(alpha[k])):.0f}° at {t[k]:.2f} s, {airspeed[k]:.0f} m/s): the rocket "
                   "does not fly nose first, so the apogee, drift and landing here are not a flight to expect")
    elif figures[0].corrective <= 0:
        where = "rail exit" if "rail_exit" in run else "the start (separation)"
        tumbled = (f"UNSTABLE at {where}: no corrective moment, so the smallest disturbance grows instead of "
                   "dying out; nothing disturbs it here" + (" (still air)" if launch.wind.calm else "")
                   + ", and the trajectory shown is not one it would fly")
    return Dynamics(alpha_rail_exit=alpha_exit, alpha_max=alpha_max, weathercock=weathercock,
                    burnout_tilt=tilt, stability=tuple(figures), tumbled=tumbled, wind=launch.wind.to_dict(),
                    alpha_max_mach=mach_there, alpha_max_time=t_there)
