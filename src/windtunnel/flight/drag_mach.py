"""The Mach-dependent drag terms from subsonic through transonic to supersonic speeds (to ``MAX_MACH``).

OpenRocket's build-up (Niskanen, OpenRocket technical documentation 2013, §3.4; its ``BarrowmanCalculator``,
``SymmetricComponentCalc`` and ``FinSetCalc``), term by term:

- stagnation pressure on blunt forward faces, 0.85 q_stag/q (Niskanen eq. 3.90):
  1 + M²/4 + M⁴/40 (M ≤ 1), 1.84 − 0.76/M² + 0.166/M⁴ + 0.035/M⁶ (M > 1);
- base drag 0.12 + 0.13 M² (M ≤ 1), 0.25/M (M > 1) (Niskanen eq. 3.94);
- rounded fin leading edges (1 − M²)^−0.417 − 1 (M < 0.9), 1 − 1.785 (M − 0.9) (0.9–1),
  1.214 − 0.502/M² + 0.1095/M⁴ (M ≥ 1) (Niskanen eq. 3.92);
- sharp (double-wedge) fin sections, not OpenRocket's: no leading-edge pressure drag subsonic (Hoerner,
  Fluid-Dynamic Drag 1965: a sharp edge at zero lift has none; the section's thickness drag is the
  friction's 1 + 2t/c̄), and the linearised supersonic wave drag of a symmetric double wedge, 4 τ²/β on the
  planform, β = √(M² − 1) (Ackeret 1925's linearised thin-airfoil theory), blended linearly
  over M 0.9–1.1 from none to its M 1.1 value as the friction's compressibility is (``wedge_wave``);
- skin-friction compressibility: × (1 − 0.1 M²) subsonic, × (1 + 0.15 M²)^−0.58 turbulent and
  × (1 + 0.18 M²)^−1 roughness-limited supersonic (Niskanen eq. 3.83–3.84), blended linearly over M 0.9–1.1
  (OpenRocket blends the roughness-limited factor there; blending both keeps C_D continuous);
- the transonic drag rise and supersonic wave drag of noses and shoulders (Niskanen §3.4.3): for cones
  and ogives C_D = sin φ at M 1, 2.1 sin²φ + 0.5 sin φ/√(M² − 1) from M 1.3, a cubic between (matching the
  slopes 4/(γ+1)(1 − ½ sin φ) and −1.1341 sin φ), × 0.72 (ψ − ½)² + 0.82 for an ogive of parameter ψ; for the
  other shapes the fineness-3 measurements of NASA TR-R-100 (Stoney 1961, as tabulated in OpenRocket)
  carried to the nose's fineness f by C_stag (C_3/C_stag)^(log(f + 1)/log 4).

One departure from OpenRocket's code, stated: the φ of an ogive's wave drag is the half-angle of the cone
of the same length and base (OpenRocket takes the angle at the ogive's base, which for a tangent ogive is
zero and would leave it with no wave drag at all); the shape factor 0.72 (ψ − ½)² + 0.82 then scales that
cone's drag, as for the pointed limits of its power and parabolic series. A tangent ogive then stays above the
measured drag of the von Kármán nose of its fineness (the least wave drag for a length and base, von Kármán
1935; NASA TR-R-100), where OpenRocket's is under a hundredth of it, so OpenRocket flies rockets with a
tangent-ogive nose higher past Mach 1.

The nose term keeps the subsonic build-up's Hoerner value 0.8 sin²φ (at the joint angle) up to ``ONSET``, so
a subsonic flight is not changed, and is OpenRocket's curve itself from ``FULL_CURVE`` (Mach 1) up; in between,
the part of the curve's transonic rise that it already has at ``ONSET`` (its a M^b fit, which the subsonic
build-up leaves out) fades in linearly. (Adding only the curve's rise above its value at ONSET would keep
that part out at every speed: at Mach 2 a 20° cone's C_D 0.07 and a fineness-3 power-1/4 nose's 0.14 short
of OpenRocket's, on their base areas.)
"""
from __future__ import annotations

import math

import numpy as np

from .. import kept, shapes
from ..aero.supersonic import GAMMA, MAX_MACH
from ..model import BodySegment

ONSET = 0.8                                     # the subsonic build-up holds to about here
FULL_CURVE = 1.0                                # OpenRocket's nose curve in full from here (cones', ogives' data start)
GRID = np.round(np.arange(0.0, MAX_MACH + 1e-9, 0.02), 2)   # Mach points of a nose's tabulated curve
GRID_POINTS = tuple(GRID.tolist())   # the same as plain floats, as every drag model holds them

# Nose pressure drag at fineness 3 against Mach (NASA TR-R-100 p. 16, via OpenRocket SymmetricComponentCalc);
# beyond the last point the value is held.
TR_R_100 = {
    "ellipsoid": ((1.2, 1.25, 1.3, 1.4, 1.6, 2.0, 2.4), (0.110, 0.128, 0.140, 0.148, 0.152, 0.159, 0.162)),
    "power 1/4": ((1.2, 1.3, 1.4, 1.6, 1.8, 2.2, 2.6, 3.0, 3.6),
                  (0.140, 0.156, 0.169, 0.192, 0.206, 0.227, 0.241, 0.249, 0.252)),
    "power 1/2": ((0.925, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.7, 2.0),
                  (0.0, 0.014, 0.050, 0.060, 0.059, 0.081, 0.084, 0.085, 0.078)),
    "power 3/4": ((0.8, 0.9, 1.0, 1.06, 1.2, 1.4, 1.6, 2.0, 2.8, 3.4),
                  (0.0, 0.015, 0.078, 0.121, 0.110, 0.098, 0.090, 0.084, 0.078, 0.074)),
    "von karman": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0, 3.0),
                   (0.0, 0.010, 0.027, 0.055, 0.070, 0.081, 0.095, 0.097, 0.091, 0.083)),
    "lv-haack": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0),
                 (0.0, 0.010, 0.024, 0.066, 0.084, 0.100, 0.114, 0.117, 0.113)),
    "parabolic 1": ((0.95, 0.975, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7),
                    (0.0, 0.016, 0.041, 0.092, 0.109, 0.119, 0.113, 0.108)),
    "parabolic 1/2": ((0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.3, 1.5, 1.8),
                      (0.0, 0.016, 0.042, 0.100, 0.126, 0.125, 0.100, 0.090, 0.088)),
    "parabolic 3/4": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7),
                      (0.0, 0.023, 0.073, 0.098, 0.107, 0.106, 0.089, 0.082)),
}


def stagnation_cd(mach):
    """Blunt forward face: 0.85 q_stag/q∞ (Niskanen eq. 3.90). A number (the flight's inner loop) or an array."""
    if isinstance(mach, (float, int)):
        return stagnation_scalar(mach)
    return np.array([stagnation_scalar(float(m)) for m in np.ravel(mach)]).reshape(np.shape(mach))


def stagnation_scalar(mach: float) -> float:
    """``stagnation_cd`` of a number."""
    m2 = mach * mach
    if m2 <= 1.0:
        return 0.85 * (1.0 + m2 / 4.0 + m2 * m2 / 40.0)
    return 0.85 * (1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2))


def base_cd(mach: float) -> float:
    """Base pressure drag on an aft-facing area (Niskanen eq. 3.94)."""
    return 0.12 + 0.13 * mach * mach if mach <= 1.0 else 0.25 / mach


def rounded_le_cd(mach: float) -> float:
    """A rounded fin leading edge (Niskanen eq. 3.92)."""
    if mach < 0.9:
        return (1.0 - mach * mach) ** -0.417 - 1.0
    if mach < 1.0:
        return 1.0 - 1.785 * (mach - 0.9)
    m2 = mach * mach
    return 1.214 - 0.502 / m2 + 0.1095 / (m2 * m2)


def wedge_wave(mach: float) -> float:
    """The wave drag of a symmetric double-wedge fin section over its τ² (its C_D on the planform = τ² × this):
    none to M 0.9, Ackeret's 4/β from M 1.1 (β = √(M² − 1)), linear between (``_blend``: linear theory has
    no transonic answer, its 4/β growing without bound at M 1)."""
    if mach <= 0.9:
        return 0.0
    top = max(mach, 1.1)
    return _blend(mach, 0.0, 4.0 / math.sqrt(top * top - 1.0))


def _blend(mach: float, subsonic: float, supersonic: float) -> float:
    """Linear in Mach between the subsonic value at 0.9 and the supersonic one at 1.1."""
    if mach <= 0.9:
        return subsonic
    if mach >= 1.1:
        return supersonic
    w = (mach - 0.9) / 0.2
    return (1.0 - w) * subsonic + w * supersonic


def turbulent_compressibility(mach: float) -> float:
    """Factor on the turbulent C_f (Niskanen eq. 3.83)."""
    return _blend(mach, 1.0 - 0.1 * min(mach, 0.9) ** 2, (1.0 + 0.15 * max(mach, 1.1) ** 2) ** -0.58)


def roughness_compressibility(mach: float) -> float:
    """Factor on the roughness-limited C_f (Niskanen eq. 3.84)."""
    return _blend(mach, 1.0 - 0.1 * min(mach, 0.9) ** 2, 1.0 / (1.0 + 0.18 * max(mach, 1.1) ** 2))


def friction_compressibility(mach: float) -> tuple[float, float]:
    """(``turbulent_compressibility``, ``roughness_compressibility``) at once: the flight's inner loop, where
    below Mach 0.9 both are the subsonic 1 − 0.1 M²."""
    if mach <= 0.9:
        subsonic = 1.0 - 0.1 * mach ** 2
        return subsonic, subsonic
    return turbulent_compressibility(mach), roughness_compressibility(mach)


def joint_sin(seg: BodySegment) -> float:
    """sin φ of the profile's angle at the aft joint of a nose or shoulder."""
    x = seg.stations()
    r = seg.radius(x)
    return math.sin(math.atan2(float(r[-1] - r[-2]), float(x[-1] - x[-2])))


def _cone_curve(sin_phi: float, machs: np.ndarray) -> np.ndarray:
    """A cone's pressure drag from M 1 up (Niskanen eq. 3.87–3.88); below M 1 the M = 1 value is held."""
    v1, v13 = sin_phi, 2.1 * sin_phi**2 + 0.6019 * sin_phi
    s1, s13 = 4.0 / (GAMMA + 1.0) * (1.0 - 0.5 * sin_phi), -1.1341 * sin_phi
    h = 0.3
    t = np.clip((machs - 1.0) / h, 0.0, 1.0)              # Hermite cubic on M 1–1.3
    cubic = ((2 * t**3 - 3 * t**2 + 1) * v1 + (t**3 - 2 * t**2 + t) * h * s1
             + (-2 * t**3 + 3 * t**2) * v13 + (t**3 - t**2) * h * s13)
    with np.errstate(divide="ignore", invalid="ignore"):
        above = 2.1 * sin_phi**2 + 0.5 * sin_phi / np.sqrt(np.maximum(machs**2 - 1.0, 1e-12))
    return np.where(machs <= 1.3, cubic, above)


def _fineness3_curve(seg: BodySegment, cone: np.ndarray, machs: np.ndarray) -> tuple[np.ndarray, float]:
    """The TR-R-100 curve (fineness 3) for the segment's shape, blending the tabulated parameter values,
    and the Mach where its data start."""
    shape, p = seg.shape, seg.parameter
    stag = (stagnation_cd(machs), 0.0)
    cone_start = (cone, 1.0)

    def table(name):
        xs, ys = TR_R_100[name]
        return np.interp(machs, xs, ys), xs[0]

    if shape == "ellipsoid":
        return table("ellipsoid")
    if shape in ("haack", "vonkarman", "lvhaack"):
        n = {"vonkarman": 0.0, "lvhaack": 1.0 / 3.0}.get(shape, p or 0.0)
        steps = [(0.0, table("von karman")), (1.0 / 3.0, table("lv-haack"))]
    elif shape == "power":
        n = 0.5 if p is None else p
        steps = [(0.0, stag), (0.25, table("power 1/4")), (0.5, table("power 1/2")), (0.75, table("power 3/4")),
                 (1.0, cone_start)]
    elif shape == "parabolic":
        n = 1.0 if p is None else p
        steps = [(0.0, cone_start), (0.5, table("parabolic 1/2")), (0.75, table("parabolic 3/4")),
                 (1.0, table("parabolic 1"))]
    else:
        raise ValueError(f"no transonic nose-drag data for the shape {shape!r}")
    for (p0, (c0, m0)), (p1, (c1, m1)) in zip(steps, steps[1:]):
        if n <= p1 + 1e-12:
            w = (n - p0) / (p1 - p0)
            return (1 - w) * c0 + w * c1, min(m0, m1)
    return steps[-1][1]


def openrocket_nose_curve(seg: BodySegment, machs: np.ndarray) -> np.ndarray:
    """OpenRocket's pressure-drag curve of a nose or shoulder (on its frontal annulus) at ``machs``.

    Below the Mach where its data start, C_D = a M^b + 0.8 sin²φ, matching the data's value and slope there
    (Niskanen §3.4.3; φ the joint angle); where that fit is degenerate the first value is held.
    """
    rise = seg.r_aft - seg.r_fore
    fineness = seg.length / (2.0 * rise)
    sin_cone = 1.0 / math.sqrt(1.0 + 4.0 * fineness**2)     # the cone of the same length and base
    m = np.asarray(machs, dtype=float)
    probe = np.array([0.0, 1e-4])   # the slope where the data start, one-sided

    def curve(at):
        if seg.shape == "conical":
            return _cone_curve(sin_cone, at), 1.0
        if seg.shape == "ogive":
            psi = 1.0 if seg.parameter is None else seg.parameter
            return (0.72 * (psi - 0.5) ** 2 + 0.82) * _cone_curve(sin_cone, at), 1.0
        c3, start = _fineness3_curve(seg, _cone_curve(sin_cone, at), at)
        stag = stagnation_cd(at)
        return stag * (np.maximum(c3, 0.0) / stag) ** (math.log(fineness + 1.0) / math.log(4.0)), start

    values, start = curve(m)
    v0, v1 = curve(start + probe)[0]
    cd0 = 0.8 * joint_sin(seg) ** 2
    slope = (v1 - v0) / probe[1]
    if start > 0 and v0 >= 0.001 and v0 - cd0 > 0.01 and slope > 0.01:
        b = start * slope / (v0 - cd0)
        a = (v0 - cd0) / start**b
        values = np.where(m < start, a * np.minimum(m, start) ** b + cd0, values)
    return values


def has_wave_data(seg: BodySegment) -> bool:
    """Whether TR-R-100 / OpenRocket give the transonic rise of this nose or shoulder's shape (a measured
    profile, ``table``, has none)."""
    return seg.shape in shapes.SHAPES


def nose_wave_rise(bodies, reference_area: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(Mach grid, Σ transonic and supersonic rise of the nose and shoulder C_D on A_ref) over ``bodies``,
    (segments, count) pairs: what the subsonic build-up's Hoerner 0.8 sin²φ needs on top to make OpenRocket's
    curve (``_rise``), zero up to ``ONSET``. A shape without data (``has_wave_data``) is left out here: the
    drag model refuses a Mach above ONSET for it."""
    total = np.zeros_like(GRID)
    for segments, count in bodies:
        for seg in segments:
            if not seg.r_aft > seg.r_fore or not has_wave_data(seg):
                continue
            area = count * math.pi * (seg.r_aft**2 - seg.r_fore**2) / reference_area
            total += _rise(seg) * area
    return GRID_POINTS, tuple(total.tolist())


@kept.by_value(64)
def _rise(seg: BodySegment) -> np.ndarray:
    """A nose's or shoulder's C_D on its annulus above Hoerner's 0.8 sin²φ, on GRID: 0 up to ``ONSET``,
    OpenRocket's curve − 0.8 sin²φ from ``FULL_CURVE``, and between them that less the curve's own excess at
    ONSET, faded out linearly (continuous at both ends). Every variant of a sweep (and every sample of a
    dispersion) asks it of the same nose; a segment is a frozen value, so the last ones asked are kept, by
    value (as ``geometry.revolution``)."""
    curve = openrocket_nose_curve(seg, np.append(GRID, ONSET))
    hoerner = 0.8 * joint_sin(seg) ** 2                     # the subsonic build-up's value (Niskanen eq. 3.86)
    fading = np.clip((FULL_CURVE - GRID) / (FULL_CURVE - ONSET), 0.0, 1.0) * (curve[-1] - hoerner)
    rise = np.maximum(curve[:-1] - hoerner - fading, 0.0) * (GRID > ONSET)
    rise.flags.writeable = False   # kept and shared
    return rise
