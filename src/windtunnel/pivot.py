"""The memo's wind-tunnel pivot experiment (fig. 9-16), emulated: sweep, readings and dynamics.

A model on a pivot at x_p in an airstream feels the aerodynamic moment about the pivot
    M(α) = q·A_ref·CN(α)·(X_cp(α) − x_p)        (notes/physics.md, "The memo's pivot test")
positive when restoring (nose back into the wind). Its sign over α tells what the model does:
restoring → returns to zero; zero → holds; negative → turns away and ends pointing downstream. An
equilibrium α* (X_cp(α*) = x_p) is stable when the moment changes from negative below to positive above.

The memo's readings: the pivot at which a model displaced by about 15° no longer tends to return is the
low-α CP; the same at nearly 90° is the high-α CP. On a pivot grid the reading is where the moment at the
displacement changes sign; since the moment is linear in x_p, that is X_cp at the displacement exactly.
"""
from __future__ import annotations

import math
import sys
import types
from dataclasses import dataclass, field

import numpy as np

from .aero.alpha import AlphaModel

RHO_AIR = 1.225          # kg/m³, US Standard Atmosphere 1976 sea level


@dataclass(frozen=True)
class Sweep:
    """The moment coefficient about each pivot at each angle: cm[i, j] at pivots[i], alpha[j]."""
    pivots: np.ndarray       # m from the nose tip, ascending
    alpha: np.ndarray        # rad, ascending, starting at 0
    cn: np.ndarray           # CN(α)
    cp: np.ndarray           # X_cp(α), m (α = 0: Barrowman's limit)
    cm: np.ndarray           # CN(α)·(X_cp(α) − x_p)/d, on A_ref·d; positive restoring
    reference_diameter: float
    model: AlphaModel = field(compare=False, repr=False)

    @property
    def spacing(self) -> float:
        return float(self.pivots[1] - self.pivots[0]) if len(self.pivots) > 1 else 0.0


def sweep(model: AlphaModel, pivots, alpha) -> Sweep:
    """Vectorised: cm = (Σ CN_i x_i − x_p·CN)/d over the outer product pivots × α."""
    pivots = np.asarray(pivots, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    if alpha.ndim != 1 or len(alpha) < 2 or alpha[0] != 0 or np.any(np.diff(alpha) <= 0):
        raise ValueError("the α grid must ascend from 0")
    if pivots.ndim != 1 or len(pivots) < 2 or np.any(np.diff(pivots) <= 0):
        raise ValueError("the pivots must ascend")
    cn, mom = model.cn(alpha), model.moment(alpha)
    with np.errstate(divide="ignore", invalid="ignore"):
        cp = np.where(alpha == 0, model.cp0, np.where(cn > 0, mom / cn, np.nan))
    d = model.reference_diameter
    cm = (mom[None, :] - pivots[:, None] * cn[None, :]) / d
    return Sweep(pivots, alpha, cn, cp, cm, d, model)


def default_pivots(length: float, count: int = 200) -> np.ndarray:
    """``count`` pivots evenly from the nose tip to the tail."""
    if count < 2:
        raise ValueError("at least 2 pivots")
    return np.linspace(0.0, length, count)


def alpha_grid(start_deg: float = 0.0, stop_deg: float = 90.0, step_deg: float = 1.0) -> np.ndarray:
    """An α grid in rad from ``start:stop:step`` in degrees (start must be 0, the released state)."""
    if start_deg != 0 or step_deg <= 0 or not 0 < stop_deg <= 90:
        raise ValueError("the α grid is 0:STOP:STEP (from 0, the released state each pivot starts from) with "
                         "0 < STOP ≤ 90 and STEP > 0")
    n = int(math.floor(stop_deg / step_deg + 1e-9))
    deg = np.arange(n + 1) * step_deg
    if deg[-1] < stop_deg - 1e-9:
        deg = np.append(deg, stop_deg)
    return np.radians(deg)


# --- equilibria and behaviour ------------------------------------------------------------------------

@dataclass(frozen=True)
class Equilibrium:
    alpha: float      # rad
    stable: bool


def equilibria(s: Sweep, index: int) -> list[Equilibrium]:
    """Angles where the moment about pivot ``index`` vanishes, with their stability (α = 0 always first)."""
    m = s.cm[index, 1:]
    a = s.alpha[1:]
    sign = np.sign(m)
    first = start_signs(s)[index] or sign[0]
    out = [Equilibrium(0.0, bool(first > 0))]
    if sign[0] != 0 and first != sign[0]:   # the CP crosses the pin below the grid's first angle: where it does,
        # X_cp(α) linear between Barrowman's limit at 0 and its value there
        t = (s.pivots[index] - s.cp[0]) / (s.cp[1] - s.cp[0])
        out.append(Equilibrium(float(t * a[0]), bool(first < 0 < sign[0])))
    for j in range(len(m) - 1):
        if sign[j] != 0 and sign[j + 1] != 0 and sign[j] != sign[j + 1]:
            t = m[j] / (m[j] - m[j + 1])            # linear interpolation of the zero
            out.append(Equilibrium(float(a[j] + t * (a[j + 1] - a[j])), bool(sign[j] < 0 < sign[j + 1])))
        elif sign[j + 1] == 0 and j + 2 < len(m) and sign[j] != 0 and sign[j + 2] != 0 and sign[j] != sign[j + 2]:
            out.append(Equilibrium(float(a[j + 1]), bool(sign[j] < 0)))
    return out


def start_signs(s: Sweep) -> np.ndarray:
    """Per pivot, the moment's sign as α → 0+: the side of the pin the Barrowman CP is on (CN and the moment vanish at
    0 together, CN ∝ α). A pin between it and the CP at the grid's first angle turns away from 0° (pivot
    157.8–160.7 mm of a 1° grid read "returns to 0° from any angle" behind that CP)."""
    return np.sign(s.cp[0] - s.pivots)


def pattern(s: Sweep) -> np.ndarray:
    """Per pivot, the sign sequence of the moment from α → 0+ (``start_signs``) over α > 0 with repeats removed, as
    a string: '+', '+-', …"""
    signs = np.sign(s.cm[:, 1:])
    out = []
    for first, grid in zip(start_signs(s), signs):
        row = np.concatenate([[first], grid]) if first else grid
        keep = row[np.concatenate([[True], row[1:] != row[:-1]])]
        out.append("".join("+" if v > 0 else "-" if v < 0 else "0" for v in keep))
    return np.array(out)


def _span(angles_deg: list[float]) -> str:
    lo, hi = min(angles_deg), max(angles_deg)
    return _angle(lo) if hi - lo < 0.5 else f"{_angle(lo)}–{_angle(hi)}"


def _angle(degrees: float) -> str:
    """An angle of a balance in whole degrees, one below 1° to a tenth: a pivot just behind the CP trims a hair
    off 0°, which whole degrees said as "leaves 0° and trims at 0°"."""
    if degrees >= 0.95:
        return f"{degrees:.0f}°"
    return f"{degrees:.1f}°" if degrees >= 0.05 else "just off 0°"


DOWNSTREAM = math.radians(3)    # a trim this close to 180° is pointing downstream (as ``outcome_of`` says)


def trims_past(model: AlphaModel, pivots, start: float, step: float = math.radians(0.25)) -> np.ndarray:
    """Per pivot, where a model turned past ``start`` (rad) comes to rest on the way to 180°: the first
    angle at which the moment changes from turning away to restoring (a stable trim; the model's terms are
    defined to 180°, as the dynamics use them). NaN where it turns on to point downstream."""
    pivots = np.atleast_1d(np.asarray(pivots, dtype=float))
    a = np.arange(start, math.pi + 1e-12, step)
    cm = model.moment(a)[None, :] - pivots[:, None] * model.cn(a)[None, :]     # ∝ restoring moment
    out = np.full(len(pivots), np.nan)
    for i, row in enumerate(cm):
        idx = np.nonzero((row[:-1] < 0) & (row[1:] >= 0))[0]
        if len(idx):
            j = int(idx[0])
            t = row[j] / (row[j] - row[j + 1])
            out[i] = a[j] + t * (a[j + 1] - a[j])
    return np.where(out > math.pi - DOWNSTREAM, np.nan, out)


def describe(pat: str, alpha_max_deg: float, balances: list[list[float]], past: list[float] | None = None) -> str:
    """A sentence for a sign pattern; ``balances[n]`` are the n-th balance angles (deg) seen in the group,
    ``past`` the trims (deg) beyond 90° of a model that turns away there (None: it points downstream)."""
    if alpha_max_deg < 90:
        end = f"turns beyond {alpha_max_deg:g}°"
    elif past:
        end = f"turns past 90° and trims at {_span(past)}"
    else:
        end = "turns past 90° to point downstream (tail into the wind)"
    if pat == "+":
        return f"restoring: returns to 0° from any angle up to {alpha_max_deg:g}°"
    if pat == "-":
        return f"diverging: turns away from 0° at any angle, {end}" if alpha_max_deg >= 90 \
            else f"diverging: turns away from 0° at any angle up to {alpha_max_deg:g}°"
    if pat == "+-":
        return f"returns from below an unstable balance at {_span(balances[0])}; displaced beyond it, {end}"
    if pat == "-+":
        return f"leaves 0° and trims at {_span(balances[0])} (stable)"
    if pat == "+-+" and len(balances) == 2:
        return (f"returns from below {_span(balances[0])}; displaced beyond it, trims at "
                f"{_span(balances[1])}")
    if "0" in pat or len(balances) != len(pat) - 1:
        return f"moment signs {pat} over α; balances at " + ", ".join(_span(b) for b in balances)
    # any longer pattern in the words of the rows above: restoring (+) below a balance and turning away (-) above
    # it is an unstable balance, the other way round a stable trim
    first = f"returns from below an unstable balance at {_span(balances[0])}" if pat[0] == "+" else \
        f"leaves 0° and trims at {_span(balances[0])} (stable)"
    steps = [f"{'an unstable balance' if sign == '+' else 'a stable trim'} at {_span(b)}"
             for sign, b in zip(pat[1:], balances[1:])]
    return (first + "; further out, " + ", then ".join(steps)
            + (f"; displaced beyond the last, {end}" if pat[-1] == "-" else ""))


@dataclass(frozen=True)
class PivotRange:
    start: float          # first pivot of the group, m
    stop: float           # last pivot of the group, m
    pattern: str          # signs of the moment over α > 0, repeats removed ('+': restoring throughout)
    behaviour: str
    balances: tuple[tuple[float, float], ...]   # (min, max) over the group of each balance angle ≠ 0, rad
    trims_past: tuple[float, float] | None = None   # (min, max) trim beyond the sweep of a model turning away
    #                                                  there, rad; None when it points downstream or returns


def ranges(s: Sweep) -> list[PivotRange]:
    """Contiguous pivots that behave alike, nose to tail: the same signs over the sweep and, for those
    that turn away at its end (a sweep to 90°), the same fate beyond it (a trim, or pointing downstream)."""
    pats = pattern(s)
    alpha_max = float(np.degrees(s.alpha[-1]))
    past = np.full(len(pats), np.nan)
    if alpha_max >= 90:
        away = np.array([p.endswith("-") for p in pats])
        past[away] = trims_past(s.model, s.pivots[away], float(s.alpha[-1]))
    keys = [(p, bool(np.isnan(t))) for p, t in zip(pats, past)]
    out = []
    i = 0
    while i < len(pats):
        j = i
        while j + 1 < len(pats) and keys[j + 1] == keys[i]:
            j += 1
        rows = [[e.alpha for e in equilibria(s, k)[1:]] for k in range(i, j + 1)]
        count = min(len(r) for r in rows)
        balances = [[r[n] for r in rows] for n in range(count)]
        trims = past[i:j + 1]
        trims = None if np.isnan(trims).any() else (float(trims.min()), float(trims.max()))
        out.append(PivotRange(float(s.pivots[i]), float(s.pivots[j]), str(pats[i]),
                              describe(str(pats[i]), alpha_max, [[math.degrees(a) for a in b] for b in balances],
                                       None if trims is None else [math.degrees(t) for t in trims]),
                              tuple((min(b), max(b)) for b in balances), trims))
        i = j + 1
    return out


def moment_sign(s: Sweep, displacement: float) -> np.ndarray:
    """Per pivot at the displacement (rad): +1 restoring, 0 neutral (the zero lies within half a pivot
    spacing), −1 diverging."""
    cn, cp = s.model.cn_and_cp(np.array([displacement]))
    gap = float(cp[0]) - s.pivots
    sign = np.sign(gap) * (cn[0] > 0)
    return np.where(np.abs(gap) <= 0.5 * s.spacing, 0, sign).astype(int)


# --- the memo's readings -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Reading:
    displacement: float        # rad
    cp: float                  # the emulated CP: the pivot where the moment at the displacement changes sign
    returns_limit: float       # the most rearward pivot from which the model returns all the way to 0°
    model_cp: float            # the model's CP at the displacement (for comparison)


def emulate(s: Sweep, displacement: float) -> Reading:
    """The memo's reading at one displacement, found on the pivot grid (NaN if no sign change on it)."""
    cn, cp = s.model.cn_and_cp(np.array([displacement]))
    d = s.reference_diameter
    m = (s.model.moment(np.array([displacement]))[0] - s.pivots * cn[0]) / d    # cm at the displacement
    reading = float("nan")
    idx = np.nonzero((m[:-1] > 0) & (m[1:] <= 0))[0]
    if len(idx):
        i = int(idx[-1])
        t = m[i] / (m[i] - m[i + 1]) if m[i] != m[i + 1] else 0.0
        reading = float(s.pivots[i] + t * (s.pivots[i + 1] - s.pivots[i]))
    # Returning all the way needs a restoring moment at every angle up to the displacement.
    upto = np.concatenate([[0.0], s.alpha[(s.alpha > 0) & (s.alpha < displacement)], [displacement]])
    limit = float(np.nanmin(s.model.cp(upto)))      # α = 0 stands for its limit, the Barrowman CP
    return Reading(displacement, reading, limit, float(cp[0]))


# The memo (Luidens, under fig. 9-16): "The high-angle-of-attack C. P. is generally ahead of the low-angle-of-attack
# C. P." A rocket whose fins are small beside its body has it the other way round, and a class comparing its readings
# with fig. 9-17 would think they measured wrong: the views say so where they give both readings.
HIGH_BEHIND_LOW = ("This rocket is an exception to the memo's rule that the high-α CP is generally ahead of the "
                   "low-α one: its fins are small beside its body, so at small angles the nose's lift keeps the CP "
                   "forward, while side-on the body's crossflow lift, spread along its length, dominates them and "
                   "puts the CP near the centre of lateral area.")


def high_behind_low_note(rocket, model: AlphaModel | None = None) -> str:
    """HIGH_BEHIND_LOW, or the reason that holds where its "small fins" and "the nose's lift" do not: a rocket with
    no fins at all, or a part alone with no nose cone (a fin can), and, from ``model``'s terms (the one the readings
    are of), fins edge-on at its roll, fins ahead of the body's middle, or fins that carry most of the side-on force
    (each printed "its fins are small beside its body" before)."""
    exception = "an exception to the memo's rule that the high-α CP is generally ahead of the low-α one"
    sideways = ("while side-on the crossflow pushes on its whole side outline and puts the CP near the centre of "
                "lateral area.")
    if not (rocket.fins or rocket.tube_fins or any(p.fins for p in rocket.pods)):
        return (f"This rocket is {exception}: it has no fins, so at small angles the nose's lift alone keeps the CP "
                f"forward, {sideways}")
    if not rocket.body or rocket.body[0].kind != "nose":
        return (f"This model is {exception}: it has no nose cone (a part alone), so at small angles its CP is where "
                f"its fins' lift acts, {sideways}")
    if model is None:
        return HIGH_BEHIND_LOW
    fins = [t for t in model.terms if t.term in ("fin", "tube")]
    body = [t for t in model.terms if t.term not in ("fin", "tube")]
    fin_cna = sum(t.cn_alpha for t in fins)
    if fin_cna <= 0.01 * model.cn_alpha:      # a 2-fin set seen edge-on: Barrowman's Σ sin² of its roll is 0
        return (f"This rocket is {exception}: at the roll it is tested at, its fins are edge-on to the wind and give "
                f"no lift, so at small angles the nose's lift alone keeps the CP forward, {sideways}")
    fin_cn90, body_cn90 = sum(t.cn90 for t in fins), sum(t.cn90 for t in body)
    fin_x0 = sum(t.cn_alpha * t.x0 for t in fins) / fin_cna
    if body_cn90 > 0 and fin_x0 < sum(t.cn90 * t.x90 for t in body) / body_cn90:
        return (f"This rocket is {exception}: its fins stand ahead of the middle of its body, so at small angles "
                "their lift keeps the CP forward, while side-on the body's crossflow lift, spread along its length "
                "behind them, pulls the CP back towards the centre of lateral area.")
    if fin_cn90 + body_cn90 <= 0:    # --cdc 0 --fin-cn90 0: no crossflow term to name
        return (f"This rocket is {exception} with the crossflow coefficients given (--cdc and --fin-cn90 0): side-on "
                "only the lift terms are left.")
    if fin_cn90 >= body_cn90:     # side-on the fins' push is the most of it (Hoerner's flat plate against Jorgensen's)
        return (f"This rocket is {exception}: its fins carry most of the force at every angle, and it moves aft "
                "along them: at small angles their lift acts in the front of their chord (Barrowman's fin CP, about a "
                "quarter of the way back), "
                "side-on their push acts at the centre of their area, further aft.")
    return HIGH_BEHIND_LOW


def high_behind_low(readings, reference_diameter: float) -> bool:
    """Whether the last reading (the high-α CP) lies behind the first (the low-α CP) by more than 0.05 caliber
    (no reading's rounding makes an exception of two that agree)."""
    low, high = readings[0].cp, readings[-1].cp
    return len(readings) > 1 and math.isfinite(low) and math.isfinite(high) and \
        high - low > 0.05 * reference_diameter


# --- dynamics ------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Motion:
    """θ(t) of models on their pivots: theta[k, i] at time t[k] for pivot i (rad; 0 nose upstream; unwrapped as it
    turns, so +210° is a model that swung round past 180°)."""
    t: np.ndarray
    theta: np.ndarray
    pivots: np.ndarray
    outcome: tuple[str, ...]     # per pivot: returns | holds | trims | points downstream
    final_angle: np.ndarray      # rad, |θ| at the end
    # rad, θ where it comes to rest, signed and unwrapped as the model turns (a trim at 150° reached
    # through +180° is +210°: what the last frames show it heading to)
    final_theta: np.ndarray | None = None
    # per pivot: it comes to rest at ±final_angle, which side not yet decided (its swing still crosses 0° or 180°)
    either_side: np.ndarray | None = None
    # per pivot: still swinging when the integration stopped, its rest judged from the moment curve (``basin``)
    judged: np.ndarray | None = None


def pivot_inertia(inertia_cg: float, mass: float, cg: float, pivot: np.ndarray) -> np.ndarray:
    """Pitch inertia about the pivot: I_cg + m (x_cg − x_p)² (parallel-axis theorem)."""
    return inertia_cg + mass * (cg - np.asarray(pivot, dtype=float)) ** 2


def outcome_of(theta_end: float, theta0: float, tol: float = math.radians(3)) -> str:
    a = abs(theta_end)
    if a < tol:
        return "returns"
    if abs(a - abs(theta0)) < tol:
        return "holds"
    if a > math.pi - tol:
        return "points downstream"
    return "trims"


TABLE_POINTS = 3601      # the model tabulated every 0.05° over 0–180° for the integrator


@dataclass(frozen=True)
class Dynamics:
    """I·θ'' = M_aero(θ) − C_damp·θ' − friction for models on several pivots at once.

    The pivot axis is vertical (the model swings in a horizontal plane): gravity exerts no moment.
    Aerodynamic pitch damping C_damp = ½ρV·A_ref·Σ CNα_i (x_i − x_p)² (Barrowman/Mandell's damping
    moment coefficient: each component's lift at its local incidence ω(x − x_p)/V). Pivot friction is
    Coulomb friction of ``friction``·q·A_ref·d: a model whose aerodynamic moment is smaller stays put.
    """
    pivots: np.ndarray
    inertia: np.ndarray       # about each pivot, kg·m²
    damping: np.ndarray       # N·m·s
    friction_torque: float    # N·m
    q: float                  # dynamic pressure, Pa
    reference_area: float
    table_alpha: np.ndarray
    table_cn: np.ndarray
    table_moment: np.ndarray

    def aero_moment(self, theta: np.ndarray) -> np.ndarray:
        """Torque on each model (N·m), positive increasing θ; restoring moments push |θ| down."""
        a = np.abs(theta)
        cn = np.interp(a, self.table_alpha, self.table_cn)
        mom = np.interp(a, self.table_alpha, self.table_moment)
        return -np.sign(theta) * self.q * self.reference_area * (mom - self.pivots * cn)

    def step(self, theta: np.ndarray, omega: np.ndarray, dt: float,
             n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``n`` semi-implicit Euler steps of ``dt``: θ (wrapped to [−π, π)), ω and the angle turned, unwrapped
        step by step (a step turns far less than 180°, so the sum is the true turn however far it goes)."""
        tau_f = self.friction_torque
        turned = np.zeros_like(theta)
        for _ in range(n):
            m = self.aero_moment(theta) - self.damping * omega
            resting = omega == 0
            # Coulomb friction opposes the motion or, at rest, holds the model unless it is overcome.
            m = np.where(resting, np.where(np.abs(m) <= tau_f, 0.0, m - tau_f * np.sign(m)),
                         m - tau_f * np.sign(omega))
            new_omega = omega + dt * m / self.inertia
            # Friction stops a motion; it never reverses it within a step.
            omega = np.where(~resting & (np.sign(new_omega) != np.sign(omega)), 0.0, new_omega)
            theta = theta + dt * omega
            turned = turned + dt * omega
            theta = (theta + math.pi) % (2 * math.pi) - math.pi    # θ in [−π, π): ±π points downstream
        return theta, omega, turned


def dynamics(model: AlphaModel, pivots, speed: float, inertia_cg: float, mass: float, cg: float,
             friction: float = 2e-3, rho: float = RHO_AIR) -> Dynamics:
    pivots = np.atleast_1d(np.asarray(pivots, dtype=float))
    if speed <= 0:
        raise ValueError("the airspeed must be > 0")
    q = 0.5 * rho * speed**2
    inertia = pivot_inertia(inertia_cg, mass, cg, pivots)
    if np.any(inertia <= 0):
        raise ValueError("the model has no inertia about the pivot (no mass?)")
    damp = 0.5 * rho * speed * model.reference_area * sum(
        max(t.cn_alpha, 0.0) * (t.x0 - pivots) ** 2 for t in model.terms)
    table = np.linspace(0.0, math.pi, TABLE_POINTS)
    return Dynamics(pivots, inertia, np.asarray(damp, dtype=float) * np.ones(len(pivots)),
                    friction * q * model.reference_area * model.reference_diameter, q, model.reference_area,
                    table, model.cn(table), model.moment(table))


def potential(dyn: Dynamics) -> tuple[np.ndarray, np.ndarray]:
    """Per pivot on the model's table (pivots × angles 0–π): the restoring moment R(α) = q·A_ref·(Σ CN_i x_i −
    x_p·CN) (N·m, positive pushing |θ| down) and its potential U(α) = ∫₀^α R dα (J; I·θ'' = −U'(|θ|)·sign θ)."""
    arm = dyn.table_moment[None, :] - dyn.pivots[:, None] * dyn.table_cn[None, :]
    r = dyn.q * dyn.reference_area * arm
    steps = 0.5 * (r[:, 1:] + r[:, :-1]) * np.diff(dyn.table_alpha)[None, :]      # trapezoidal rule
    return r, np.concatenate([np.zeros((len(dyn.pivots), 1)), np.cumsum(steps, axis=1)], axis=1)


ENERGY_MARGIN = 1e-3   # of U's range: an energy this close to a barrier's top is taken to pass it (undecided)


def basin(dyn: Dynamics, r: np.ndarray, u: np.ndarray, theta: np.ndarray, omega: np.ndarray):
    """Where each model's motion from (θ, ω) can come to rest, from its moment curve: damping and friction only
    take energy away, so it stays where U ≤ its energy ½Iω² + U(|θ|) now (the stretch of angles about its own)
    and ends in a stable trim there (a minimum of U: R turning from − to +; 0° where R > 0 above it, 180° where
    R < 0 below it).

    Returns per model (decided, |θ| at rest, side known): decided when that stretch holds one stable trim; its
    side is unknown when the stretch reaches over 0° or 180° to the mirror trim (θ → −θ: the same |θ|)."""
    a = dyn.table_alpha
    n = len(a)
    mag = np.abs(theta)
    energy = 0.5 * dyn.inertia * omega**2 + np.array([np.interp(m, a, row) for m, row in zip(mag, u)])
    decided = np.zeros(len(theta), bool)
    rest = np.full(len(theta), np.nan)
    known = np.zeros(len(theta), bool)
    for i, (row, pot) in enumerate(zip(r, u)):
        room = pot <= energy[i] + ENERGY_MARGIN * float(np.ptp(pot))
        j = min(int(round(mag[i] / (a[1] - a[0]))), n - 1)
        room[j] = True                                # (where it is, whatever the rounding)
        below, above = np.nonzero(~room[:j])[0], np.nonzero(~room[j:])[0]
        lo = int(below[-1]) + 1 if len(below) else 0
        hi = j + int(above[0]) - 1 if len(above) else n - 1
        seg = row[lo:hi + 1]
        ups = np.nonzero((seg[:-1] < 0) & (seg[1:] >= 0))[0]
        trims = [a[lo + k] + seg[k] / (seg[k] - seg[k + 1]) * (a[lo + k + 1] - a[lo + k]) for k in ups]
        if lo == 0 and row[1] > 0:
            trims.append(0.0)
        if hi == n - 1 and row[-2] < 0:
            trims.append(math.pi)
        if len(trims) == 1:
            decided[i], rest[i] = True, trims[0]
            known[i] = not ((lo == 0 and trims[0] > 0) or (hi == n - 1 and trims[0] < math.pi))
    return decided, rest, known


SETTLE_LIMIT = 10     # × settle: the longest a model is followed while its energy still spans two trims


SOLVER_STEP = 1 / 800    # s: the integrator's step, the same at every frame rate (the old default 20 fps × 40)


def simulate(model: AlphaModel, pivots, theta0: float, speed: float, inertia_cg: float, mass: float,
             cg: float, duration: float, fps: float = 20.0, step: float = SOLVER_STEP, friction: float = 2e-3,
             rho: float = RHO_AIR, settle: float = 120.0) -> Motion:
    """Release the models at θ0 and record θ at ``fps`` for ``duration`` s (see ``Dynamics``).

    The motion is integrated on the solver's own ``step`` and unwrapped there; the frames only sample it (θ as
    recorded is continuous, never folded into ±180°), so where a model ends up does not depend on the frame rate
    (at 2 fps a swing of more than 180° between frames was unwrapped the wrong way: "−139°" for "+221°").
    The outcome is where each model comes to rest: the integration goes on (unrecorded) until the motion
    has died away or ``settle`` s have passed. A model still swinging then is judged by its moment curve
    (``basin``): the one stable trim its remaining energy can reach, not by where or about what the swing happens to
    be (a slow swing between trims at ±23° has its middle at 0°, an unstable balance); while its energy still spans
    two different trims the integration goes on, up to ``SETTLE_LIMIT`` × ``settle``.
    """
    if duration <= 0 or fps <= 0 or step <= 0:
        raise ValueError("duration, fps and the step must be > 0")
    dyn = dynamics(model, pivots, speed, inertia_cg, mass, cg, friction, rho)
    frames = max(int(round(duration * fps)), 1)          # samples at t = 0, 1/fps, … (one per frame)
    at_step = np.round(np.arange(frames) / (fps * step)).astype(int)   # the solver step nearest each frame
    theta = np.full(len(dyn.pivots), float(theta0))
    omega = np.zeros(len(dyn.pivots))
    total = theta.copy()                     # θ unwrapped on every solver step
    out = np.empty((frames, len(dyn.pivots)))
    out[0] = total
    for k in range(1, frames):
        theta, omega, turned = dyn.step(theta, omega, step, int(at_step[k] - at_step[k - 1]))
        total = total + turned
        out[k] = total
    end, w = theta, omega
    elapsed, at_rest = 0.0, np.ones(len(dyn.pivots), bool)
    count = len(dyn.pivots)
    decided, rest_abs, known = np.zeros(count, bool), np.zeros(count), np.ones(count, bool)
    r, u = potential(dyn) if settle > 0 else (None, None)
    per_second = max(int(round(1.0 / step)), 1)
    while settle > 0:
        end, w, moved = dyn.step(end, w, step, per_second)           # one more second at a time
        total = total + moved
        elapsed += 1.0
        at_rest = (np.abs(moved) < math.radians(0.05)) & (np.abs(w) < math.radians(0.5))
        if at_rest.all():
            break
        if elapsed >= settle:
            decided, rest_abs, known = basin(dyn, r, u, end, w)
            if (decided | at_rest).all() or elapsed >= SETTLE_LIMIT * settle:
                break
    final = total
    judged = decided & ~at_rest                                   # still swinging: where its energy lets it rest
    side = np.where(end < 0, -1.0, 1.0)                          # (on the side it is on, where that is decided)
    signed = side * np.where(judged, rest_abs, 0.0)
    rest = np.where(judged, signed, end)
    final = np.where(judged, final + (signed - end), final)
    either = judged & ~known
    t = np.arange(frames) / fps
    return Motion(t, out, dyn.pivots, tuple(outcome_of(th, theta0) for th in rest), np.abs(rest), final, either,
                  judged)


# --- the whole experiment, as the CLI, the plots and the report use it -------------------------------

@dataclass(frozen=True)
class Experiment:
    """Everything the pivot command shows: the model, the sweep, the readings and the marks to draw."""
    rocket: object = field(repr=False)
    model: AlphaModel = field(repr=False)
    sweep: Sweep = field(repr=False)
    readings: tuple[Reading, ...]
    ranges: tuple[PivotRange, ...]
    barrowman_cp: float
    lateral_centroid: float     # the side outline's centroid at the model's roll (lateral_at_roll), m
    lateral_roll: float
    cg: float                   # launch CG, m
    mass: float
    inertia: float              # about the CG, kg·m²
    outline: object = field(default=None, repr=False, compare=False)   # shapely side outline at lateral_roll

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from .summaries import experiment
        return experiment(self)

    @property
    def low_alpha(self) -> Reading:
        return self.readings[0]

    @property
    def high_alpha(self) -> Reading:
        return self.readings[-1]

    def to_dict(self) -> dict:
        from .plain import plain
        from .stability import launch_state

        s = self.sweep
        return plain({
            "name": self.rocket.name, "source": self.rocket.source, "length": self.rocket.length,
            "incomplete": list(self.rocket.incomplete),   # a part alone, an assumed CG: the test "as it is"
            "reference_diameter": s.reference_diameter,
            "cp": self.barrowman_cp, "cn_alpha": self.model.cn_alpha,
            "lateral_area": {"centroid": self.lateral_centroid, "roll_angle_deg": math.degrees(self.lateral_roll)},
            "launch": {"mass": self.mass, "cg": self.cg, "inertia": self.inertia,    # its state named as the text
                       "state": launch_state(self.rocket)},                        # names it: "without a motor"
            "model": {"cdc": self.model.coefficients.cdc, "eta": self.model.eta,
                      "fin_cn90": self.model.coefficients.fin_cn90, "roll_angle_deg": math.degrees(self.model.roll),
                      "terms": [{"name": t.name, "kind": t.kind, "term": t.term, "cn_alpha": t.cn_alpha,
                                 "cn90": t.cn90, "cp0": t.x0, "cp90": t.x90, "source": t.source}
                                for t in self.model.terms]},
            "cp_vs_alpha": {"alpha_deg": np.round(np.degrees(s.alpha), 9).tolist(), "cn": s.cn.tolist(),
                            "cp": s.cp.tolist()},
            "pivots": {"count": len(s.pivots), "first": float(s.pivots[0]), "last": float(s.pivots[-1])},
            "readings": [{"displacement_deg": round(math.degrees(r.displacement), 9), "cp": r.cp,
                          "returns_limit": r.returns_limit, "model_cp": r.model_cp} for r in self.readings],
            "ranges": [{"first_pivot": g.start, "last_pivot": g.stop, "pattern": g.pattern,
                        "balances_deg": [[math.degrees(a), math.degrees(b)] for a, b in g.balances],
                        "trims_past_90_deg": None if g.trims_past is None else [math.degrees(a) for a in g.trims_past]}
                       for g in self.ranges],
        })


def run(rocket, alpha=None, pivots: int | np.ndarray = 200, displacements=(15.0, 90.0), mach: float = 0.3,
        coefficients=None, alpha_deg=None) -> Experiment:
    """The emulated pivot experiment on ``rocket``: ``alpha`` the α grid in radians, or ``alpha_deg`` in degrees
    (default 0–90° by 1°; a radian grid of whole numbers or past π/2 reads as degrees and is refused), ``pivots`` a
    count spread nose to tail or the positions in m from the nose tip (refused where they find no reading),
    ``displacements`` in degrees, or each with its unit ("0.5 deg": the memo's ~15° and ~90°; a bare fraction up
    to π/2 reads as radians and is refused), ``mach`` 0–3. Each argument is held as
    the pivot command holds its option (``api_args.pivot_grid``), a Rocket built in code as ``windtunnel.load``
    holds a file: one ``InputError`` naming it. The commands, whose options click has checked, call ``experiment``.

        >>> import windtunnel
        >>> exp = windtunnel.pivot(windtunnel.load("examples/alpha.toml"))   # = windtunnel.pivot.run(…)
        >>> round(exp.low_alpha.cp * 1000)                                   # the low-α CP reading, mm
        215
    """
    from .api_args import coefficients as held, pivot_grid, pivot_readings
    from .api_launch import number
    from .api_rocket import checked
    mach = number(mach, "mach", "mach")
    rocket = checked(rocket)
    alpha, pivots, displacements = pivot_grid(rocket, alpha, pivots, displacements, alpha_grid().size, alpha_deg)
    return pivot_readings(experiment(rocket, alpha, pivots, displacements, mach, held(coefficients)), pivots)


def experiment(rocket, alpha=None, pivots: int | np.ndarray = 200, displacements=(15.0, 90.0), mach: float = 0.3,
               coefficients=None) -> Experiment:
    """``run`` of arguments already held (the commands' options, by click): α in radians, displacements in
    degrees."""
    from . import mass as mass_mod
    from .aero.alpha import Coefficients, alpha_model
    from .aero.lateral import lateral_area
    from .refusals import no_body, refuse

    refuse(no_body(rocket, "pivot"), rocket.source)   # the pivot command's rule: no profile to pivot along no one axis
    lateral = lateral_area(rocket)
    model = alpha_model(rocket, mach, coefficients or Coefficients(), lateral=lateral)
    alpha = alpha_grid() if alpha is None else np.asarray(alpha, dtype=float)
    grid = default_pivots(rocket.overall_length, pivots) if np.isscalar(pivots) else np.asarray(pivots, dtype=float)
    s = sweep(model, grid, alpha)
    if not displacements:
        raise ValueError("at least one displacement angle")
    readings = tuple(emulate(s, math.radians(d)) for d in displacements)
    props = mass_mod.at_time(rocket)
    centroid, roll, outline = lateral_at_roll(rocket, lateral, model.roll)
    return Experiment(rocket, model, s, readings, tuple(ranges(s)), model.cp0, centroid, roll, props.cg, props.mass,
                      props.inertia, outline)


def lateral_at_roll(rocket, lateral, roll: float):
    """(centre of lateral area, its roll, outline) of the side view at the model's roll: the cutout a class
    matches to the curve and outline drawn (--roll 0 of four fins is not the 45° outline the conservative search
    picks). The search's own where the roll is its; else the outline at ``roll``, the plates' moments without
    drawing it."""
    from .aero.lateral import outline, plate_moments, plates_only

    if math.isclose(roll, lateral.roll_angle):
        return lateral.centroid, lateral.roll_angle, lateral.outline
    if plates_only(rocket):
        return float(plate_moments(rocket, roll)[1]), roll, None       # (drawn when a picture asks: pivot_plots)
    shape = outline(rocket, roll)
    return float(shape.centroid.x), roll, shape


def demo_pivots(exp: Experiment, displacement: float) -> tuple[float, float, float]:
    """The memo's fig. 9-16 as three pivots: ahead of both CPs, at the low-α CP, behind both.

    "Behind both" is behind every CP from 0° to 180°, so the model really ends pointing downstream
    (in reversed flow the fins' CP moves aft); "ahead" is a caliber ahead of every CP.
    """
    model, d, length = exp.model, exp.sweep.reference_diameter, exp.rocket.length
    full = np.linspace(0.0, math.pi, 721)[1:-1]
    cps = np.concatenate([[model.cp0], model.cp(full)])
    ahead = max(float(np.nanmin(cps)) - d, 0.05 * length)
    at = float(model.cp(np.array([displacement]))[0])
    behind = min(float(np.nanmax(cps)) + 0.5 * d, length)
    return ahead, at, behind


class _CallableModule(types.ModuleType):
    """``windtunnel.pivot(design, …)`` is ``windtunnel.pivot.run(rocket, …)`` of a Rocket or a path (``api.pivot``):
    the API's pivot function is this module (a package attribute named like a submodule is replaced by the
    submodule on import)."""

    def __call__(self, design, *args, **kwargs) -> Experiment:
        from .api import pivot
        return pivot(design, *args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
