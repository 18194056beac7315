"""A fin's normal-force slope and CP from Mach 0 through the transonic range to supersonic speeds.

The subsonic and transonic forms and the CP are OpenRocket's (``FinSetCalc``; Niskanen, OpenRocket technical
documentation 2013, §3.2.2); the supersonic slope is Barrowman's strip theory (his thesis, 1967, NASA
TM-2001-209983, §3.1.4, and its FIN program), with both faces of the fin:

- subsonic, M ≤ 0.9: Diederich's lifting-surface slope with the Prandtl–Glauert β = √(1 − M²)
  (Barrowman 1967 eq. 3-5; Niskanen eq. 3.47);
- supersonic, M ≥ 1.5: each streamwise strip a flat plate in Busemann's supersonic thin-airfoil theory, whose
  pressure coefficient on a face inclined at η to the flow is C_P = K1 η + K2 η² + K3 η³, K1 = 2/β,
  β = √(M² − 1) (Barrowman 1967 eqs. 3-26 to 3-28). At α the fin's windward face is at η = α and its leeward
  face at −α, so the strip's normal force is their difference, ΔC_P = 2 K1 α + 2 K3 α³: the K2 terms cancel
  (a symmetric section), K3's vanishes in the α → 0 slope used here, and the slope is Ackeret's 2 K1 = 4/β on
  the planform. Aft of the Mach line from the tip's leading edge the strip's load is taken at half (Barrowman's
  tip Mach-cone correction; aero/tip_cone.py, the part of the cone past the root reflected back, the body side
  a reflection plane), so CNα1 = 4 (A_fin − ½ A_cone) / (A_ref β). For a rectangular fin with β AR ≥ 1
  (AR = 2 s²/A_fin) that is linear theory's (4/β)(1 − 1/(2 β AR)) (Anderson, Aircraft Performance and Design,
  eq. 2.18c, after Hoerner and Borst; Bonney 1947); below it no margin in flight is taken (``lift_not_covered``).
  Niskanen's eq. 3.43, CNα1 = A_fin (K1 + K2 α + K3 α²) / A_ref, which OpenRocket's code follows, takes one
  face's C_P as the fin's normal-force coefficient: half the slope;
- transonic, 0.9 < M < 1.5: the quartic that matches both ends' values and slopes and has zero curvature at
  M 0.9 (Niskanen §3.2.2, "a smooth interpolation"; OpenRocket's PolyInterpolator with the same conditions).

The CP along the mean aerodynamic chord (Niskanen eq. 3.51–3.52): the quarter chord up to M 0.5; from M 2 the
empirical (AR β − 0.67)/(2 AR β − 1) with AR = 2 s²/A_fin (Niskanen after Fleeman; for a rectangular fin whose
tip cone stays off its root it is the strip theory above's own CP, (β AR − 2/3)/(2 β AR − 1): the full load's
centroid at mid-chord less the tip triangle's half load at 2/3 of the chord); between them the quintic with
value and slope 0.25, 0 at M 0.5 and the formula's value and slope, zero second and third derivatives at M 2.

Every function takes Mach as a number or an array (a Mach sweep is one call) and returns the same: a
numpy float (a ``float``) for a number, an array for an array. Above ``MAX_MACH`` the
methods are not validated (thin-airfoil theory loses accuracy towards hypersonic speeds, and the flight's
drag terms stop at the same Mach): a ``ValueError`` says so instead of extrapolating.
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import NotCovered
from ..limits import RANGES
from . import tip_cone

GAMMA = 1.4                 # ratio of specific heats of air
SUBSONIC_END = 0.9          # the subsonic CNα formula holds to here (Niskanen §3.2.2)
SUPERSONIC_START = 1.5      # Busemann's theory from here
CP_SUBSONIC_END = 0.5       # the fin CP stays at the quarter chord to here
CP_SUPERSONIC_START = 2.0   # the empirical supersonic CP formula from here
MAX_MACH = RANGES["mach"].high   # the highest Mach the aerodynamics and drag here are taken to cover
MIN_SUPERSONIC_AR_BETA = 0.84   # below it the empirical CP formula puts the CP ahead of the quarter chord
# Fins too stubby for that formula keep Barrowman's quarter-chord CP to the end of subsonic flow (the lift slope's
# SUBSONIC_END): the transonic blend toward it is all that moves any fin's CP there, and the blend would run to a
# CP ahead of the quarter chord. Past it no fin CP is given for them (NotCovered).
STUBBY_CP_END = SUBSONIC_END
# The fin and its image in the body (aero/tip_cone.py) lose each tip cone's load added up, which is linear theory's
# own answer while the image tip's Mach cone stays off the fin's tip (β AR ≥ 1 for a rectangular fin, AR = 2 s²/A;
# Bonney 1947). Below it the cone from the image tip reaches the fin's own tip and is reflected there, which the
# sum does not take: it overstates the lift (a rectangular fin's 2 AR per planform against slender-wing theory's
# π AR/2 as β AR → 0), so no margin in flight rests on it (``lift_not_covered``).
MIN_LIFT_AR_BETA = 1.0


def check_mach(mach, what: str = "the aerodynamics") -> np.ndarray:
    """Mach as a float array, or a ValueError naming the range the methods cover."""
    m = np.asarray(mach, dtype=float)
    if isinstance(mach, float) and 0 <= mach <= MAX_MACH:   # one Mach (a flight's) in range: no array tests
        return m
    bad = ~np.isfinite(m) | (m < 0) | (m > MAX_MACH)
    if np.any(bad):
        worst = float(np.atleast_1d(m)[np.atleast_1d(bad)][0])
        raise ValueError(f"Mach {worst:g} is outside 0–{MAX_MACH:g}, the range {what} covers")
    return m


def _subsonic(mach, span: float, area: float, cos_sweep: float, reference_area: float):
    """Diederich's slope and its derivative d/dM (Barrowman 1967 eq. 3-5; Niskanen eq. 3.47)."""
    k2 = (span * span / (area * cos_sweep)) ** 2
    root = np.sqrt(1.0 + (1.0 - mach * mach) * k2)
    value = 2.0 * np.pi * span * span / reference_area / (1.0 + root)
    slope = 2.0 * np.pi * span * span / reference_area * mach * k2 / (root * (1.0 + root) ** 2)
    return value, slope


def _subsonic_value(mach: float, span: float, area: float, cos_sweep: float, reference_area: float) -> float:
    """``_subsonic``'s value at one Mach to 0.9, the same operations on plain floats (a numpy float, as the array
    path's; the square root's argument is ≥ 1 or NaN there, so math.sqrt meets nothing numpy would not take)."""
    k2 = (span * span / (area * cos_sweep)) ** 2
    root = math.sqrt(1.0 + (1.0 - mach * mach) * k2)
    return np.float64(2.0 * math.pi * span * span / reference_area / (1.0 + root))


def _supersonic(mach, area: float, reference_area: float, outline: tuple, cone=None):
    """Both faces' Busemann first-order load, 2 K1 = 4/β on the planform, the part in the tip's Mach cone at half
    (Barrowman's strip theory, aero/tip_cone.py): 4 (A − ½ A_cone(β)) / (A_ref β), and its derivative d/dM
    (``cone``: the outline's ``TipCone``, when at hand)."""
    b2 = mach * mach - 1.0
    beta = np.sqrt(b2)
    cone_area, cone_slope = tip_cone.area(tip_cone.of(outline) if cone is None else cone, beta)
    loaded = area - 0.5 * cone_area
    value = 4.0 * loaded / (reference_area * beta)
    return value, -4.0 * mach * (loaded / beta + 0.5 * cone_slope) / (reference_area * b2)


def fin_cn_alpha(mach, span: float, area: float, cos_sweep: float, reference_area: float,
                 outline: tuple) -> np.ndarray:
    """One fin's CNα (per radian, on ``reference_area``) at Mach ``mach`` (number or array), α → 0; ``outline`` the
    fin's planform (``FinSet.planform``), whose tip Mach cone the supersonic slope takes."""
    if isinstance(mach, float) and 0 <= mach <= SUBSONIC_END:   # one subsonic Mach (a flight's): plain floats
        return _subsonic_value(mach, span, area, cos_sweep, reference_area)
    m = check_mach(mach)
    sub, _ = _subsonic(np.minimum(m, SUBSONIC_END), span, area, cos_sweep, reference_area)
    if m.ndim == 0 and m <= SUBSONIC_END:   # one subsonic Mach (a flight's): nothing to blend
        return sub[()]
    out = sub
    if np.any(m > SUBSONIC_END) and not np.all(m >= SUPERSONIC_START):
        a, b, d, e = transonic_quartic(span, area, cos_sweep, reference_area, outline)
        u = m - SUBSONIC_END
        out = np.where(m <= SUBSONIC_END, sub, a + b * u + d * u**3 + e * u**4)
    if np.any(m >= SUPERSONIC_START):
        sup, _ = _supersonic(np.maximum(m, SUPERSONIC_START), area, reference_area, outline)
        out = np.where(m >= SUPERSONIC_START, sup, out)
    return out[()]


def transonic_quartic(span: float, area: float, cos_sweep: float, reference_area: float, outline: tuple) -> tuple:
    """(a, b, d, e) of ``fin_cn_alpha``'s transonic quartic in u = M − 0.9 over h = 0.6: p = a + b u + d u³ + e u⁴
    (p''(0) = 0), b the slope at M 0.9 itself (OpenRocket's code evaluates that slope at the current Mach
    instead, a slip)."""
    a, b = _subsonic(SUBSONIC_END, span, area, cos_sweep, reference_area)
    v1, s1 = _supersonic(SUPERSONIC_START, area, reference_area, outline)
    h = SUPERSONIC_START - SUBSONIC_END
    r1, r2 = v1 - a - b * h, s1 - b
    e = (r2 - 3.0 * r1 / h) / h**3
    d = (r1 - e * h**4) / h**3
    return a, b, d, e


def _supersonic_cp(mach, aspect_ratio: float):
    """(AR β − 0.67)/(2 AR β − 1) and its derivative d/dM (Niskanen eq. 3.52, empirical)."""
    beta = np.sqrt(mach * mach - 1.0)
    g = aspect_ratio * beta
    return (g - 0.67) / (2.0 * g - 1.0), 0.34 * aspect_ratio * mach / beta / (2.0 * g - 1.0) ** 2


def cp_fraction(mach, aspect_ratio: float) -> np.ndarray:
    """The fin CP as a fraction of the mean aerodynamic chord aft of its leading edge (Niskanen eq. 3.51–3.52).

    ``aspect_ratio`` is 2 s²/A_fin (the fin pair's). Fins so stubby that
    the empirical supersonic formula would put the CP ahead of the quarter chord keep the quarter chord to Mach 0.9
    (STUBBY_CP_END); past it they raise NotCovered.
    """
    if isinstance(mach, float) and 0 <= mach <= CP_SUBSONIC_END:   # one Mach (a flight's): the quarter chord
        return np.float64(0.25)
    m = check_mach(mach)
    if np.any(m > CP_SUBSONIC_END) and cp_too_stubby(aspect_ratio):
        if np.any(m > STUBBY_CP_END):
            raise NotCovered(f"fin aspect ratio 2s²/A = {aspect_ratio:.3f} is below the "
                             f"{MIN_SUPERSONIC_AR_BETA / np.sqrt(3.0):.2f} the supersonic fin-CP formula covers: no "
                             f"fin CP past Mach {STUBBY_CP_END:g} for it")
        return np.full(m.shape, 0.25)[()]
    if m.ndim == 0 and m <= CP_SUBSONIC_END:   # one Mach (a flight's) with the CP at the quarter chord
        return np.float64(0.25)
    f2, s2, big_a, big_b = cp_quintic(aspect_ratio)
    u = m - CP_SUPERSONIC_START
    trans = f2 + s2 * u + big_a * u**4 + big_b * u**5
    sup, _ = _supersonic_cp(np.maximum(m, CP_SUPERSONIC_START), aspect_ratio)
    return np.where(m <= CP_SUBSONIC_END, 0.25, np.where(m >= CP_SUPERSONIC_START, sup, trans))[()]


def lift_not_covered(mach: float, aspect_ratio: float) -> str | None:
    """Why the supersonic lift of fins of ``aspect_ratio`` (2 s²/A) is not covered at ``mach``, or None: past
    Mach 1, β AR below MIN_LIFT_AR_BETA, with β at ``mach`` or at SUPERSONIC_START, which the transonic blend
    below it runs to."""
    if not mach > 1.0:
        return None
    at = max(mach, SUPERSONIC_START)
    product = aspect_ratio * math.sqrt(at * at - 1.0)
    if product >= MIN_LIFT_AR_BETA:
        return None
    where = f"Mach {mach:.2f}" if at == mach else f"Mach {SUPERSONIC_START:g}, where the transonic blend ends,"
    return (f"at {where} fins of aspect ratio 2s²/A = {aspect_ratio:.3f} have β·AR = {product:.2f}, below the "
            f"{MIN_LIFT_AR_BETA:g} the supersonic fin lift covers (the Mach cone from the fin's image across the body "
            "reaches its tip, and linear theory's lift there is less than the tip-cone losses give)")


def edge_lift_ratio(mach: float, tan_sweep: float) -> float:
    """Linear theory's supersonic fin lift over the strip theory's 4/β here, for a leading edge swept tan Λ: 1 past
    Mach 1 where the edge is supersonic (M cos Λ ≥ 1) or at Mach 1 and below; where it is subsonic (m = β cot Λ < 1,
    β at ``mach`` or at SUPERSONIC_START, where the transonic blend ends) the fin and its image across the body
    are a delta of semi-apex cot Λ, whose CNα is 2π cot Λ / E(√(1 − m²)) (Stewart 1946; Jones & Cohen 1957,
    High Speed Wing Theory §B.8): (π/2) m / E of 4/β, 0.69 at m 0.55 (Λ 74°, Mach 2.16). Strip theory takes
    each strip as two-dimensional, which only a supersonic edge is."""
    if not mach > 1.0 or tan_sweep == 0.0:
        return 1.0
    at = max(mach, SUPERSONIC_START)
    m = math.sqrt(at * at - 1.0) / abs(tan_sweep)
    return 1.0 if m >= 1.0 else 0.5 * math.pi * m / _ellipe(1.0 - m * m)


def _ellipe(k2: float) -> float:
    """The complete elliptic integral of the second kind E(k), k² = ``k2`` < 1, by the arithmetic-geometric mean
    (Abramowitz & Stegun 17.6): scipy-free, as ``analyze`` imports no scipy."""
    a, b, c2, total, weight = 1.0, math.sqrt(1.0 - k2), k2, 0.5 * k2, 0.5
    while c2 > 1e-30:
        a, b, c = 0.5 * (a + b), math.sqrt(a * b), 0.5 * (a - b)
        c2, weight = c * c, weight * 2.0
        total += weight * c2
    return 0.5 * math.pi / a * (1.0 - total)


def cp_too_stubby(aspect_ratio: float) -> bool:
    """Whether ``cp_fraction`` holds fins of ``aspect_ratio`` at the quarter chord above Mach 0.5, and refuses them
    past Mach 0.9 (the supersonic formula would put the CP ahead of the quarter chord)."""
    return aspect_ratio * np.sqrt(3.0) < MIN_SUPERSONIC_AR_BETA


def cp_quintic(aspect_ratio: float) -> tuple:
    """(f2, s2, A, B) of ``cp_fraction``'s quintic about M 2: p = f2 + s2 u + A u⁴ + B u⁵, u = M − 2;
    p(−1.5) = 0.25, p'(−1.5) = 0."""
    f2, s2 = _supersonic_cp(CP_SUPERSONIC_START, aspect_ratio)
    w = CP_SUBSONIC_END - CP_SUPERSONIC_START
    r1, r2 = 0.25 - f2 - s2 * w, -s2
    big_b = (r2 - 4.0 * r1 / w) / w**4            # from 4A w³ + 5B w⁴ = r2 and A w⁴ + B w⁵ = r1
    big_a = (r1 - big_b * w**5) / w**4
    return f2, s2, big_a, big_b


def fin_cn_alpha_rows(m: np.ndarray, prefix, k2, area, reference_area, quartic, outlines) -> np.ndarray:
    """``fin_cn_alpha`` of rows of fins, each at its Mach ``m`` (in range), each number by its operations in its
    order (elementwise: to the last bit): ``prefix`` 2π s²/A_ref, ``k2`` Diederich's (s²/(A cos Λ))², ``area`` A,
    per row; ``quartic``: the rows' ``transonic_quartic`` (a, b, d, e), None where no row is transonic;
    ``outlines``: each row's fin outline."""
    with np.errstate(invalid="ignore"):   # (the subsonic form past Mach 1: not picked)
        out = prefix / (1.0 + np.sqrt(1.0 + (1.0 - m * m) * k2))
    if quartic is not None:
        a, b, d, e = quartic
        u = m - SUBSONIC_END
        out = np.where(m <= SUBSONIC_END, out, a + b * u + d * u**3 + e * u**4)
    fast = np.flatnonzero(m >= SUPERSONIC_START).tolist()
    if fast:
        out = out.copy()
        alike: dict = {}   # the fast rows by their outline's number of points: their tip cones stacked
        for i in fast:
            alike.setdefault(len(outlines[i]), []).append(i)
        for rows in alike.values():
            cone = tip_cone.stacked([outlines[i] for i in rows])
            out[rows] = _supersonic(m[rows], area[rows], reference_area[rows], None, cone)[0]
    return out


def cp_fraction_rows(m: np.ndarray, aspect_ratio, quintic) -> np.ndarray:
    """``cp_fraction`` of rows of fins, each at its Mach ``m`` (in range, fins not ``cp_too_stubby`` where past
    Mach 0.5), by its operations (elementwise: to the last bit); ``quintic``: the rows' ``cp_quintic``
    (f2, s2, A, B), None where no row is past Mach 0.5."""
    if quintic is None:
        return np.full(len(m), 0.25)
    f2, s2, big_a, big_b = quintic
    u = m - CP_SUPERSONIC_START
    out = np.where(m <= CP_SUBSONIC_END, 0.25, f2 + s2 * u + big_a * u**4 + big_b * u**5)
    fast = m >= CP_SUPERSONIC_START
    if np.count_nonzero(fast):
        with np.errstate(invalid="ignore"):
            g = aspect_ratio * np.sqrt(m * m - 1.0)
            out = np.where(fast, (g - 0.67) / (2.0 * g - 1.0), out)
    return out
