"""The memo's hand method (eqs. 5–27): a flight worked out with a pencil, no drag, for comparison.

Powered flight with the motor's average thrust (the memo's constant-thrust curve of fig. 9-5) along a
straight path at the launch angle; coast as a drag-free parabola; parachute descent at the terminal speed
of eq. 26. The numerical flight with drag is printed beside it, so a class sees what drag changes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..model import Rocket
from .atmosphere import G0
from .ejection import main_deployment
from .recovery import device_cds
from .trajectory import Launch, recovery_cds, structure_mass, terminal_speed


@dataclass(frozen=True)
class Step:
    eq: str          # the memo's equation number(s)
    label: str
    value: float
    unit: str


@dataclass(frozen=True)
class HandMethod:
    steps: tuple[Step, ...]
    burnout_time: float
    burnout_speed: float
    burnout_altitude: float
    apogee: float
    apogee_time: float
    ejection_time: float | None
    ejection_altitude: float | None
    descent_rate: float | None
    landing_time: float
    landing_distance: float
    givens: tuple[Step, ...] = ()     # the numbers the steps start from (what a worksheet hands a class)
    # Dual deploy: where the main opens, when, and the sink rate above it (under the drogue; None: free fall)
    main_altitude: float | None = None
    main_time: float | None = None
    drogue_rate: float | None = None
    # V_v2 − g t_c: the drag-free path's vertical speed at the ejection (m/s; > 0 still climbing), None without one
    ejection_vertical_speed: float | None = None

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from ..summaries import hand_method
        return hand_method(self)

    def to_dict(self) -> dict:
        from ..plain import plain

        return plain({"burnout_time": self.burnout_time, "burnout_speed": self.burnout_speed,
                "burnout_altitude": self.burnout_altitude, "apogee_altitude": self.apogee,
                "apogee_time": self.apogee_time,
                "ejection_time": self.ejection_time, "ejection_altitude": self.ejection_altitude,
                "descent_rate": self.descent_rate, "landing_time": self.landing_time,
                "landing_distance": self.landing_distance, "main_deployment_altitude": self.main_altitude,
                "main_deployment_time": self.main_time, "drogue_descent_rate": self.drogue_rate,
                "ejection_vertical_speed": self.ejection_vertical_speed,
                "steps": [{"eq": s.eq, "label": s.label, "value": s.value, "unit": s.unit} for s in self.steps],
                "givens": [{"eq": s.eq, "label": s.label, "value": s.value, "unit": s.unit} for s in self.givens]})


def hand_method(rocket: Rocket, launch: Launch = Launch(), delay: float | None = None) -> HandMethod:
    """Eqs. 5–27 in order. ``delay`` after burnout (None: ejection at the peak, as with --eject apogee)."""
    if rocket.motor is None:
        raise ValueError("the design has no motor")
    motor = rocket.motor.motor
    g = G0
    m1 = structure_mass(rocket) + motor.total_mass
    m2 = m1 - motor.propellant_mass
    w1, w2 = m1 * g, m2 * g
    thrust, tb = motor.average_thrust, motor.burn_time
    theta = math.pi / 2 - launch.angle          # straight powered flight: θ1 = θ2
    sin_t, cos_t = math.sin(theta), math.cos(theta)
    steps: list[Step] = []
    cds = recovery_cds(rocket)
    givens = [Step("", "total impulse I_t", motor.total_impulse, "N·s"), Step("", "burn time t_b", tb, "s"),
              Step("", "launch mass m1 (W1 = m1 g)", m1, "kg"), Step("", "burnout mass m2 (W2 = m2 g)", m2, "kg"),
              Step("", "gravity g", g, "m/s²"), Step("", "path angle θ from the horizontal", math.degrees(theta), "°")]
    if delay is not None:
        givens.append(Step("", "ejection delay after burnout t_c", delay, "s"))
    main = main_deployment(rocket)
    if main is not None and device_cds(rocket.drogue) > 0:
        givens.append(Step("25", "drogue S_d·C_Dd", device_cds(rocket.drogue), "m²"))
    if cds > 0:
        both = " (main and drogue)" if main is not None and rocket.drogue is not None else ""
        device = rocket.recovery.kind if rocket.recovery is not None else "parachute"   # a streamer is named so
        givens += [Step("25", f"{device} S_p·C_Dp" + both, cds, "m²"),
                   *([Step("", "the main opens at h_main", main[0], "m")] if main is not None else []),
                   Step("", "air density ρ", launch.atmosphere.fast(0.0)[0], "kg/m³")]

    def step(eq, label, value, unit):
        steps.append(Step(eq, label, value, unit))
        return value

    step("", "average thrust T = I_t / t_b", thrust, "N")
    a1 = step("5", "A1 = (T/W1 − sin θ1) g, at ignition", (thrust / w1 - sin_t) * g, "m/s²")
    a2 = step("6", "A2 = (T/W2 − sin θ2) g, at burnout", (thrust / w2 - sin_t) * g, "m/s²")
    a_av = step("7", "A_av = (A1 + A2)/2", (a1 + a2) / 2, "m/s²")
    v2 = step("8", "V2 = A_av t_b", a_av * tb, "m/s")
    if v2 <= 0:   # its average thrust does not lift it: the memo's straight climb never starts (eqs. 5–8)
        step("8", "V2 ≤ 0: on its average thrust T it does not climb", 0.0, "m/s")
        return HandMethod(tuple(steps), tb, 0.0, 0.0, 0.0, 0.0, None, None, None, 0.0, 0.0, tuple(givens))
    step("12a", "V2 = I_t / ((W1 + W2)/2g) − g t_b sin θ (check)",
         motor.total_impulse / ((m1 + m2) / 2) - g * tb * sin_t, "m/s")
    v_av = step("9", "V_av = V2/2", v2 / 2, "m/s")
    ds = step("10", "Δs = V_av t_b", v_av * tb, "m")
    h2 = step("11", "h2 = Δs sin θ", ds * sin_t, "m")
    r2 = ds * cos_t
    vv2 = step("23", "V_v2 = V2 sin θ2", v2 * sin_t, "m/s")
    vh = step("24", "V_h = V2 cos θ2", v2 * cos_t, "m/s")
    h3 = step("18", "h3 = h2 + V_v2²/2g (peak)", h2 + vv2 * vv2 / (2 * g), "m")
    t_peak = step("14", "t3 = t_b + V_v2/g (time to peak)", tb + vv2 / g, "s")

    coast = vv2 / g if delay is None else delay
    h4 = h2 + vv2 * coast - 0.5 * g * coast * coast   # the vertical component falls freely (eqs. 13–17)
    if h4 <= 0:   # lands before the charge fires: the ballistic parabola meets the ground
        t_fall = (vv2 + math.sqrt(vv2 * vv2 + 2 * g * h2)) / g
        step("16", "lands before ejection, at t", tb + t_fall, "s")
        return HandMethod(tuple(steps), tb, v2, h2, h3, t_peak, None, None, None, tb + t_fall,
                          r2 + vh * t_fall, tuple(givens))
    t4 = step("", "t4 = t_b + delay (ejection)", tb + coast, "s")
    step("", "h4 = h2 + V_v2 t_c − g t_c²/2 (ejection altitude)", h4, "m")
    r_c = step("20", "R_c = V_h t_c (coasting range)", vh * coast, "m")
    rho = launch.atmosphere.fast(0.0)[0]
    h_main = t_main = v_d = None
    if main is not None and main[0] < h4:
        # Dual deploy, memo eqs. 26–27 per device: the drogue (or a free fall) from h4 to the main's altitude,
        # then the main with the drogue still open beside it (main_deployment's C_D·S) to the ground.
        h_main, cds = main[:2]   # (the worksheet opens it at its altitude: no deployDelay)
        drogue = device_cds(rocket.drogue)
        if drogue > 0:
            v_d = step("26", "V_d = sqrt(2W / (S_d ρ C_Dd)) (drogue)", terminal_speed(w2, drogue, rho), "m/s")
            t_d = step("27", "t_d = (h4 − h_main) / V_d (under the drogue)", (h4 - h_main) / v_d, "s")
        else:   # no drogue: the memo's free fall (eq. 16) from h4 down to the main's altitude
            vz4 = vv2 - g * coast
            t_d = step("16", "no drogue: free fall from h4 to h_main",
                       (vz4 + math.sqrt(vz4 * vz4 + 2 * g * (h4 - h_main))) / g, "s")
        t_main = step("", "t_m = t4 + t_d (the main opens)", t4 + t_d, "s")
    both = " (main and drogue)" if main is not None and rocket.drogue is not None else ""
    if cds > 0:   # (a charge that fires below the main's altitude opens the main at once: cds is its C_D·S)
        v_p = step("26", "V_p = sqrt(2W / (S_p ρ C_Dp))" + both,
                   terminal_speed(w2, cds, rho), "m/s")
        if h_main is None:
            t_p = step("27", "t_p = h4 / V_p", h4 / v_p, "s")
        else:
            t_p = step("27", "t_p = h_main / V_p (under the main)", h_main / v_p, "s")
    else:   # no parachute: the memo's coast continues to the ground (eq. 17)
        v_p = None
        vz4 = vv2 - g * coast
        t_p = step("16", "no parachute: free fall from h4", (vz4 + math.sqrt(vz4 * vz4 + 2 * g * h4)) / g, "s")
    if t_main is None:
        t5 = step("", "t5 = t4 + t_p (landing)", t4 + t_p, "s")
    else:
        t5 = step("", "t5 = t_m + t_p (landing)", t_main + t_p, "s")
    return HandMethod(tuple(steps), tb, v2, h2, h3, t_peak, t4, h4, v_p, t5, r2 + r_c, tuple(givens),
                      main_altitude=h_main, main_time=t_main, drogue_rate=v_d, ejection_vertical_speed=vv2 - g * coast)


CLIMBING = 0.5   # m/s: a drag-free vertical speed at the ejection above this is still climbing (at the peak: 0)


def still_climbing(hand: HandMethod) -> str:
    """"" unless the drag-free path is still climbing when the charge fires (the memo's method times it from
    burnout, t4 = t_b + t_c, while without drag the peak comes at t3 = t_b + V_v2/g, far later): then a line saying
    so, that the answers' ejection altitude and descent are not the peak's."""
    v = hand.ejection_vertical_speed
    if v is None or v <= CLIMBING:
        return ""
    return (f"the drag-free path is still climbing at ejection (at {v:.0f} m/s, {hand.ejection_time:.2f} s; its peak "
            f"at {hand.apogee_time:.2f} s): the memo's method times the charge from burnout (t4 = t_b + t_c), and a "
            "motor's delay suits a flight with drag, which peaks far sooner")

