"""Zero-lift drag coefficient of a rocket, as a function of Mach and Reynolds number.

The memo gives the friction drag (eq. 39: D_f = C_f q S_wet, C_f 0.0045 turbulent/rough, 0.0015
laminar/smooth) and says the form drag comes from low base pressure. The build-up here is Barrowman's as
written up in the OpenRocket technical documentation (Niskanen 2013, §3.4), term by term:

- skin friction with a Reynolds-number C_f: laminar 1.328/√Re (Blasius), turbulent 1/(1.50 ln Re − 5.6)²,
  the roughness limit 0.032 (R_s/L)^0.2 (Schlichting via Niskanen eq. 3.80–3.82), compressibility × (1 − 0.1 M²),
  Re = v L/ν and R_s/L over the rocket's whole length in the airflow (``aerodynamic_length``);
- body friction × (1 + 1/(2 f_B)) with fineness f_B = L/d, fins × (1 + 2t/c̄) (Niskanen eq. 3.84); f_B = L/d agrees
  with Hoerner's body form factor 1 + 1.5/f^1.5 + 7/f³ (1.0444 against 1.0446 at the Alpha's f 11.25). OpenRocket's
  code (BarrowmanCalculator.calculateFrictionCD) divides L by the largest radius instead: its body friction reads
  2.1 % lower there, the Alpha's whole friction C_D 1.3 % (what an .ork's --compare shows of it);
- nose and shoulder pressure drag 0.8 sin²φ at the joint angle φ (Hoerner, Niskanen eq. 3.86);
- boattail from the base drag, scaled by its length-to-height ratio γ (Niskanen eq. 3.88);
- base drag 0.12 + 0.13 M² on the aft area (Niskanen eq. 3.94) and on every step down;
- stagnation 0.85 (1 + M²/4 + M⁴/40) on blunt forward faces (Niskanen eq. 3.90);
- fin leading edge: rounded (1 − M²)^−0.417 − 1, square = stagnation, × cos² of the LE sweep; trailing
  edge: square = base drag, rounded = half of it, airfoil none (Niskanen eq. 3.89, 3.92);
- a sharp fin section, ``wedge`` (not OpenRocket's), no edge drag but the thickness wave drag past Mach 0.9
  (``drag_mach.wedge_wave``): a double wedge's 4 τ²/β on the planform, τ = t/c̄ over the mean chord c̄ = S/span,
  or with bevels of chordwise length a and a flat between (τ²/β)(c̄/a + c̄/a) (``_bevel``);
- each body segment and fin set with its own finish (roughness), each fin set with its own edge profile
  (OpenRocket BarrowmanCalculator: a Cf per component); the laminar and transitional C_f only when every part
  is polished, our choice: OpenRocket's laminar branch hangs on Rocket.perfectFinish, which no .ork file or
  dialog sets, so OpenRocket flies every design fully turbulent;
- launch lug as an open tube: 0.7 (stagnation + base) on its wall's annulus plus the bore's Darcy friction
  f·l/d (Swamee–Jain f) on the bore (OpenRocket TubeCalc); rail button: Gowen & Perkins' cylinder C_D at
  the mean speed through the boundary layer, × stagnation, on its side-on area (OpenRocket RailButtonCalc);
- tube fins: friction on their outer surface, the bore's pipe friction, 0.7 × (stagnation + base) on the
  tube ends and (stagnation + base) on the interstices between tubes and body (OpenRocket TubeFinSetCalc);
- pods: their noses, tubes, tails and fins as the main body's, once per pod.

Everything is referenced to the body's maximum cross-section A_ref = π d²/4. Above Mach 0.8 the terms
follow their transonic and supersonic forms in ``drag_mach.py`` (the nose wave drag, supersonic base,
stagnation, leading-edge and friction terms) up to ``MAX_MACH``; ``MACH_LIMIT`` is where that starts.
"""
from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .. import geometry, kept
from ..aero import tube_fins
from ..model import Rocket
from . import drag_mach
from .drag_mach import MAX_MACH

# Surface roughness heights R_s, m (OpenRocket's finishes; Niskanen Table 3.2).
FINISHES = {"rough": 500e-6, "unfinished": 150e-6, "regular": 60e-6, "smooth": 20e-6, "polished": 2e-6}
DEFAULT_FINISH = "regular"
FIN_SECTIONS = ("square", "rounded", "airfoil", "wedge")   # OpenRocket's three, and a sharp double wedge
ROUNDED_LE = ("rounded", "airfoil")   # the sections whose leading edge is rounded (Niskanen eq. 3.92)
DEFAULT_FIN_SECTION = "rounded"   # sanded balsa or plywood: rounded leading edge, rounded trailing edge
MACH_LIMIT = drag_mach.ONSET      # the subsonic build-up holds to about here; drag_mach.py above it


stagnation_cd = drag_mach.stagnation_cd   # blunt forward face, Niskanen eq. 3.90
base_cd = drag_mach.base_cd               # aft-facing area, Niskanen eq. 3.94


STALL_ALPHA = math.radians(17.0)   # where the axial drag peaks (Niskanen 2013 §3.4.7)
HALF_PI = math.pi / 2.0


def axial_factor(alpha: float) -> float:
    """C_A / C_D0: the axial-force coefficient at angle of attack ``alpha`` (rad, 0 … π) over the zero-lift
    drag coefficient (Niskanen 2013 §3.4.7, as OpenRocket's BarrowmanCalculator.calculateAxialCD flies it):
    1 at α = 0, rising to 1.3 at 17° (more frontal area, fin-tip vortices), then down to 0 at 90°, with zero
    slope at all three and zero curvature at 90°; mirrored and negative past 90° (flying tail first).

    The two cubic/quartic pieces in closed form: 1 + 0.3 t²(3 − 2t), t = α/17°, and 1.3 (1 − s)³(1 + 3s),
    s = (α − 17°)/(90° − 17°).
    """
    a = alpha if alpha <= HALF_PI else math.pi - alpha
    if a < STALL_ALPHA:
        t = a / STALL_ALPHA
        factor = 1.0 + 0.3 * t * t * (3.0 - 2.0 * t)
    else:
        s = (a - STALL_ALPHA) / (HALF_PI - STALL_ALPHA)
        factor = 1.3 * (1.0 - s) ** 3 * (1.0 + 3.0 * s)
    return factor if alpha < HALF_PI else -factor


def axial_factors(alphas: list) -> np.ndarray:
    """``axial_factor`` of each of ``alphas`` (rad, 0 … π: many flights' at once): below the stall angle, on either
    side, its operations elementwise (arithmetic, which numpy rounds as Python does); past it, where the quartic's
    cube is a power (numpy's may round otherwise than libm's), each one's own ``axial_factor``."""
    alpha = np.asarray(alphas, dtype=float)
    a = np.where(alpha <= HALF_PI, alpha, math.pi - alpha)
    t = a / STALL_ALPHA
    factor = 1.0 + 0.3 * t * t * (3.0 - 2.0 * t)
    out = np.where(alpha < HALF_PI, factor, -factor)
    past = np.flatnonzero(~(a < STALL_ALPHA))   # (NaN among them, as axial_factor takes it)
    if len(past):
        out[past] = [axial_factor(x) for x in alpha[past].tolist()]
    return out


def skin_friction(reynolds: float, mach: float, roughness: float, length: float) -> float:
    """Skin-friction coefficient C_f (Niskanen §3.4.1, as OpenRocket computes it).

    A ``polished`` surface (R_s ≤ 2 µm) keeps a laminar boundary layer to Re 5.4e5, then turns
    transitional (Prandtl–Schlichting 1700/Re correction); any rougher finish is taken fully turbulent
    from the nose. Either way C_f never falls below the roughness-limited value 0.032 (R_s/L)^0.2
    (for the polished case only above Re 1e6, where the layer is turbulent).
    """
    compressibility = drag_mach.turbulent_compressibility(mach)
    rough = 0.032 * (roughness / length) ** 0.2 * drag_mach.roughness_compressibility(mach) if roughness > 0 else 0.0
    if roughness <= FINISHES["polished"]:
        if reynolds < 1e4:
            cf = 1.33e-2
        elif reynolds < 5.39e5:
            cf = 1.328 / math.sqrt(reynolds)                                    # Blasius, laminar
        else:
            cf = 1.0 / (1.50 * math.log(reynolds) - 5.6) ** 2 - 1700.0 / reynolds  # transitional
        if reynolds > 1e6:  # the compressibility correction applies as the layer turns turbulent
            ramp = min((reynolds - 1e6) / 2e6, 1.0)
            cf *= 1.0 - (1.0 - compressibility) * ramp
            return max(cf, rough)
        return cf
    cf = 1.48e-2 if reynolds < 1e4 else 1.0 / (1.50 * math.log(reynolds) - 5.6) ** 2  # turbulent
    return max(cf * compressibility, rough)


def _turbulent_cf(reynolds: float, mach: float, roughness: float, length: float) -> float:
    """A turbulent layer's C_f, not below the roughness limit (Niskanen eq. 3.81–3.82): every part of a
    rocket that is not polished all over (laminar flow only with a polished finish everywhere)."""
    cf = 1.48e-2 if reynolds < 1e4 else 1.0 / (1.50 * math.log(reynolds) - 5.6) ** 2
    return max(cf * drag_mach.turbulent_compressibility(mach),
               0.032 * (roughness / length) ** 0.2 * drag_mach.roughness_compressibility(mach))


def mach_terms(m: float, rounded_edges: bool = True) -> tuple[float, float, float, float, float, float]:
    """What ``DragModel.cd`` takes of the Mach number alone, the same for every model: the stagnation and base C_D,
    the turbulent and roughness-limited C_f's compressibility factors, a rounded leading edge's C_D (0.0 without
    ``rounded_edges``: no model's edges need it), a double wedge's wave drag over its τ² (``wedge_wave``)."""
    turbulent, rough_factor = drag_mach.friction_compressibility(m)
    return (drag_mach.stagnation_scalar(m), base_cd(m), turbulent, rough_factor,
            drag_mach.rounded_le_cd(m) if rounded_edges else 0.0, drag_mach.wedge_wave(m))


def reynolds_cf(reynolds: float) -> float:
    """A turbulent layer's C_f before its compressibility factor (Niskanen eq. 3.81), as ``DragModel.cd`` takes it."""
    return 1.48e-2 if reynolds < 1e4 else 1.0 / (1.50 * math.log(reynolds) - 5.6) ** 2


def friction_cd_area(groups, reynolds: float, mach: float, length: float) -> float:
    """Σ C_f(finish) × wetted area over (roughness, area) groups, m² (divide by A_ref for a coefficient)."""
    if all(r <= FINISHES["polished"] for r, _ in groups):
        return sum(skin_friction(reynolds, mach, r, length) * a for r, a in groups)
    return sum(_turbulent_cf(reynolds, mach, r, length) * a for r, a in groups)


# Gowen & Perkins, NACA TN 2960 fig. 7: a circular cylinder's C_D against Mach (via OpenRocket RailButtonCalc).
CYLINDER_MACH = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.0, 1.6, 2.0, 2.8, 100.0)
CYLINDER_CD = (1.2, 1.22, 1.25, 1.3, 1.4, 1.5, 1.6, 2.1, 1.5, 1.45, 1.33, 1.33)


LAMINAR_PIPE = 2300.0   # pipe flow is laminar below this Reynolds number (Reynolds 1883; any fluids text)


def lug_cd_area(lug, reynolds: float, mach: float, length: float, roughness: float) -> float:
    """Pressure drag × area of one launch lug, m² (OpenRocket TubeCalc): 0.7 (stagnation + base) on the
    wall's annulus, and on the bore the Darcy–Weisbach loss f·l/d with Swamee–Jain's
    f = 0.25 / log10(ε/(3.7 d) + 5.74/Re_d^0.9)², Re_d from the rocket's Reynolds number scaled to the bore;
    in laminar flow (Re_d < 2300) Hagen–Poiseuille's f = 64/Re_d, where Swamee–Jain (fitted for Re_d ≥ 5000)
    has a pole near Re_d = 7 that a rocket creeping off the pad reaches."""
    d = lug.inner_diameter
    bore = math.pi / 4 * d * d
    annulus = math.pi / 4 * lug.outer_diameter**2 - bore
    cd_area = 0.7 * (stagnation_cd(mach) + base_cd(mach)) * annulus
    if bore > 1e-12:
        re_d = max(reynolds * d / length, 1.0)
        if re_d < LAMINAR_PIPE:
            f = 64.0 / re_d
        else:
            f = 0.25 / math.log10(roughness / (3.7 * d) + 5.74 / re_d**0.9) ** 2
        cd_area += f * lug.length / d * bore
    return cd_area


def button_cd_area(button, reynolds: float, mach: float, length: float) -> float:
    """Pressure drag × area of one rail button, m² (OpenRocket RailButtonCalc): the boundary layer
    δ = 0.37 x / Re_x^0.2 at the button slows the flow over it; the cylinder C_D at that mean Mach, rescaled
    to the free-stream dynamic pressure, × stagnation, on the button's side-on area."""
    x = button.x + button.length / 2
    h = button.outer_diameter
    re_x = max(reynolds * x / length, 1.0)
    delta = 0.37 * x / re_x**0.2
    ratio = (h - 0.5 * delta) / h if h > delta else h / 2 / delta   # mean speed over the button / free stream
    cd = float(np.interp(ratio * mach, CYLINDER_MACH, CYLINDER_CD)) * ratio * ratio
    return cd * stagnation_cd(mach) * button.frontal_area


def aerodynamic_length(rocket: Rocket) -> float:
    """The length L of the Reynolds number v L/ν and of the roughness limit 0.032 (R_s/L)^0.2: the rocket's
    whole length in the airflow, nose tip to the aft-most part (Niskanen 2013 §3.4.2, L "the length of the
    rocket"; OpenRocket FlightConfiguration.getLengthAerodynamic, the axial span of every aerodynamic part's
    bounds): fins whose tips sweep past the tail, lugs, tube fins and pods count to their ends."""
    spans = [(s.x0, s.x1) for s in rocket.body]
    spans += [(f.x_fore, f.x_aft)   # kept on the fin set, which the lateral area and Barrowman ask too
              for f in rocket.fins + tuple(f for p in rocket.pods for f in p.fins)]
    spans += [(s.x0, s.x1) for p in rocket.pods for s in p.body]
    spans += [(g.x, g.x + g.length) for g in rocket.lugs]
    spans += [(t.x0, t.x1) for t in rocket.tube_fins]
    return max(aft for _, aft in spans) - min(fore for fore, _ in spans)


def _frustum_area(x: np.ndarray, r: np.ndarray) -> float:
    """Lateral (wetted) area of a surface of revolution through stations (x, r): Σ π (r1 + r2) · slant."""
    return float(np.sum(np.pi * (r[1:] + r[:-1]) * np.hypot(np.diff(x), np.diff(r))))


# cos² of the LE sweep of a sweep chunk's fin outlines worked out together (``le_sweep_cos2_rows``; drag_chunk.py)
LE_SWEEPS_AHEAD = kept.Ahead()
SWEEP_LEVELS = 64   # spanwise stations of the LE sweep's average


@kept.by_value(256)   # a sweep of other fields than the fins' builds the drag of the same outline in every variant
def _le_sweep_cos2(outline: tuple) -> float:
    """Span-averaged cos² of the leading-edge sweep angle of a fin outline (``FinSet.planform``)."""
    found = LE_SWEEPS_AHEAD.get(outline)
    if found is not None:
        return found
    points = np.asarray(outline, dtype=float)
    span = float(points[:, 1].max())
    ys = span * (np.arange(SWEEP_LEVELS) + 0.5) / SWEEP_LEVELS
    starts, _ = geometry.slice_intervals(points, ys, axis=1)
    x_le = np.nanmin(starts, axis=1)
    slope = np.gradient(x_le, ys)
    return float(np.mean(1.0 / (1.0 + slope**2)))


def le_sweep_cos2_rows(points: np.ndarray) -> list[float | None]:
    """``_le_sweep_cos2`` of each row's outline (``points`` (n, P, 2)), the same operations row by row (numpy.gradient's
    with its stations as given, or as evenly spaced where their steps are all equal, as it tests); None where a
    row's leading edge is not found at every station (left to ``_le_sweep_cos2`` alone)."""
    points = np.asarray(points, dtype=float)
    if points.ndim != 3 or not len(points) or not np.isfinite(points).all():
        return [None] * len(points)
    span = points[..., 1].max(axis=-1)
    ys = span[:, None] * (np.arange(SWEEP_LEVELS) + 0.5) / SWEEP_LEVELS
    starts, _ = geometry.slice_intervals_rows(points, ys, axis=1)
    x_le = np.fmin.reduce(starts, axis=-1)                # np.nanmin's
    step = np.diff(ys, axis=-1)
    even = (step == step[:, :1]).all(axis=-1)
    d1, d2 = step[:, :-1], step[:, 1:]
    with np.errstate(divide="ignore", invalid="ignore"):
        uneven_inside = (-(d2) / (d1 * (d1 + d2)) * x_le[:, :-2] + (d2 - d1) / (d1 * d2) * x_le[:, 1:-1]
                         + d1 / (d2 * (d1 + d2)) * x_le[:, 2:])
        even_inside = (x_le[:, 2:] - x_le[:, :-2]) / (2. * step[:, :1])
        slope = np.empty(x_le.shape)   # C order: the mean sums each row as the one-outline code sums it
        slope[:, 1:-1] = np.where(even[:, None], even_inside, uneven_inside)
        slope[:, 0] = (x_le[:, 1] - x_le[:, 0]) / step[:, 0]
        slope[:, -1] = (x_le[:, -1] - x_le[:, -2]) / np.where(even, step[:, 0], step[:, -1])
        cos2 = np.mean(np.ascontiguousarray(1.0 / (1.0 + slope**2)), axis=-1)
    found = np.isfinite(x_le).all(axis=-1) & np.isfinite(cos2)
    return [c if ok else None for ok, c in zip(found.tolist(), cos2.tolist())]


@dataclass(frozen=True)
class Terms:
    """Drag coefficients by source, each referenced to A_ref."""
    friction: float
    nose_pressure: float
    stagnation: float
    base: float
    fin_edges: float
    lugs: float
    tube_fins: float = 0.0   # their pressure drag: bore friction, tube ends and interstices (friction is above)
    given: float = 0.0       # drag coefficients typed in for components (Rocket.drag_overrides)

    @property
    def total(self) -> float:
        return (self.friction + self.nose_pressure + self.stagnation + self.base + self.fin_edges + self.lugs
                + self.tube_fins + self.given)


@dataclass(frozen=True)
class _Constants:
    laminar_possible: bool   # every part polished: skin_friction's laminar and transitional branches apply
    friction: tuple          # (0.032 (R_s/L)^0.2, wetted area) per finish group: the roughness-limited C_f
    lugs: tuple              # (annulus m², has a bore, bore d/L, ε/(3.7 d), l/d × bore area m²) per lug
    rounded_edges: bool = False   # some fin edges rounded (ROUNDED_LE): the rounded leading edge's C_D is needed


@kept.hash_kept   # (a staged sweep's flights find each body's drag table by its model: 3 look-ups a variant)
@dataclass(frozen=True)
class DragModel:
    """A rocket's drag build-up with its geometry reduced to a handful of areas (fast to evaluate)."""
    reference_area: float
    length: float            # ``aerodynamic_length``: the Reynolds number's length (the flights use it too)
    roughness: float         # the rocket's own (default) finish
    finish: str              # its name, or the parts' names "rough/unfinished" when they differ
    fin_section: str         # likewise for the fin edges
    nose_pressure: float     # Σ 0.8 sin²φ · ΔA / A_ref over nose and shoulders
    stagnation_area: float   # blunt forward faces, m²
    base_area: float         # aft end, steps down and short boattails (weighted), m²
    friction: tuple = ()     # (roughness, wetted area) per finish; body × (1 + 1/(2 f_B)), fins × (1 + 2t/c̄)
    fin_edges: tuple = ()    # (section, Σ N·span·t·cos²Γ_LE, Σ N·span·t) per edge profile, m²; for a ``wedge``
    #                          (its wave drag over wedge_wave's 4/β: Σ N·t²·span/(2a), a ``_bevel``'s; 0.0)
    lugs: tuple = ()         # (LaunchLug, bore roughness) per launch lug
    buttons: tuple = ()      # LaunchLug of kind "button" per rail button
    wet_body: float = 0.0    # body wetted area × (1 + 1/(2 f_B)), m² (all finishes)
    wet_fins: float = 0.0    # fin wetted area (both sides) × (1 + 2t/c̄), m²
    tube_wet: float = 0.0            # tube fins' outer wetted area, m² (no thickness correction; in ``friction``)
    tube_pressure_area: float = 0.0  # Σ N·(0.7·end annulus + interstice), m², × (stagnation + base)
    tube_bores: tuple = ()           # (N·bore area m², length m, bore diameter m, roughness m) per tube-fin set
    nose_wave: tuple = ()            # (Mach grid, noses' and shoulders' transonic rise): drag_mach.nose_wave_rise
    unknown_wave: str = ""           # a nose or shoulder whose shape has no transonic data (a measured profile)
    given: float = 0.0               # Σ typed-in C_D (Rocket.drag_overrides), on A_ref, the same at every Mach

    def nose_cd(self, mach: float) -> float:
        """Nose and shoulder pressure drag at ``mach``: Hoerner's value, with the transonic rise above M 0.8."""
        if mach <= MACH_LIMIT:
            return self.nose_pressure
        if self.unknown_wave:   # subsonic flights need no wave drag; a faster one cannot be given it
            raise ValueError(f"the flight passes Mach {MACH_LIMIT:g}, where the nose's wave drag sets in, and the "
                             f"transonic drag of {self.unknown_wave} is not known (no named shape fits it): a "
                             "slower motor, or a design file naming the nose's shape")
        if not self.nose_wave:
            return self.nose_pressure
        grid, values = self.nose_wave
        i = min(bisect_right(grid, mach), len(grid) - 1)
        w = (mach - grid[i - 1]) / (grid[i] - grid[i - 1])
        return self.nose_pressure + values[i - 1] + w * (values[i] - values[i - 1])

    def _tube_cd(self, reynolds: float, stag_plus_base: float) -> float:
        """Tube fins' pressure drag × A_ref (OpenRocket TubeCalc/TubeFinSetCalc): the bore's Darcy friction
        f·L/D on its area, f by Swamee–Jain at the bore's Reynolds number, plus the ends and interstices."""
        out = stag_plus_base * self.tube_pressure_area
        for area, length, diameter, roughness in self.tube_bores:
            re_d = max(reynolds * diameter / self.length, 1.0)
            f = 0.25 / math.log10(roughness / (3.7 * diameter) + 5.74 / re_d**0.9) ** 2   # Swamee–Jain 1976
            out += f * length / diameter * area                                             # Darcy–Weisbach
        return out

    @property
    def fin_le_area(self) -> float:
        """The blunt (square or rounded) leading edges' area, Σ N·span·t·cos²Γ_LE, m²."""
        return sum(le for section, le, _ in self.fin_edges if section != "wedge")

    @property
    def fin_te_area(self) -> float:
        return sum(te for section, _, te in self.fin_edges if section != "wedge")

    def _edges(self, m: float) -> float:
        """Σ (leading-edge + trailing-edge drag) × area over the fin edge profiles, m² (Niskanen eq. 3.89, 3.92),
        and a double wedge's wave drag (``drag_mach.wedge_wave``)."""
        stag, base = stagnation_cd(m), base_cd(m)
        rounded_le, wave = drag_mach.rounded_le_cd(m), drag_mach.wedge_wave(m)
        out = 0.0
        for section, le_area, te_area in self.fin_edges:
            le, te = {"square": (stag, base), "rounded": (rounded_le, base / 2.0),
                      "wedge": (wave, 0.0)}.get(section, (rounded_le, 0.0))
            out += le * le_area + te * te_area
        return out

    def _protrusions(self, m: float, reynolds: float) -> float:
        """Launch lugs and rail buttons: Σ C_D × area, m²."""
        return (sum(lug_cd_area(g, reynolds, m, self.length, r) for g, r in self.lugs)
                + sum(button_cd_area(b, reynolds, m, self.length) for b in self.buttons))

    def terms(self, mach: float, reynolds: float) -> Terms:
        m = min(mach, MAX_MACH)
        a = self.reference_area
        return Terms(friction=friction_cd_area(self.friction, reynolds, m, self.length) / a,
                     nose_pressure=self.nose_cd(m), stagnation=stagnation_cd(m) * self.stagnation_area / a,
                     base=base_cd(m) * self.base_area / a, fin_edges=self._edges(m) / a,
                     lugs=self._protrusions(m, reynolds) / a,
                     tube_fins=self._tube_cd(reynolds, stagnation_cd(m) + base_cd(m)) / a, given=self.given)

    def cd(self, mach: float, reynolds: float) -> float:
        """Total drag coefficient; the flight's inner loop (plain floats, no arrays): ``terms(...).total``
        with each Mach factor computed once and each part's constants taken from ``_constants``.

        Above ``MAX_MACH`` the value is held there; ``fly`` refuses a flight that gets so fast.
        """
        m = MAX_MACH if MAX_MACH < mach else mach          # min(mach, MAX_MACH)
        return self.cd_with(m, reynolds, mach_terms(m, self._constants.rounded_edges), reynolds_cf(reynolds))

    def cd_with(self, m: float, reynolds: float, terms: tuple, cf_reynolds: float) -> float:
        """``cd`` at Mach ``m`` (≤ ``MAX_MACH``) given what every model takes of ``m`` and of ``reynolds`` alike,
        ``mach_terms(m)`` and ``reynolds_cf(reynolds)``: a drag table's grid corners, the same in every table,
        have them worked out once (flight/body.py)."""
        stag, base, turbulent, rough_factor, rounded_le, wave = terms
        k = self._constants
        if k.laminar_possible:
            friction = friction_cd_area(self.friction, reynolds, m, self.length)
        else:   # _turbulent_cf per group, the Reynolds-number part shared (Niskanen eq. 3.81–3.82)
            cf = cf_reynolds * turbulent
            friction = 0.0
            for rough, area in k.friction:
                limit = rough * rough_factor
                friction += (limit if limit > cf else cf) * area   # max(cf, limit)
        out = friction + stag * self.stagnation_area + base * self.base_area
        if self.fin_edges:
            for section, le_area, te_area in self.fin_edges:
                if section == "square":
                    out += stag * le_area + base * te_area
                elif section == "rounded":
                    out += rounded_le * le_area + base / 2.0 * te_area
                elif section == "wedge":                    # sharp edges: the thickness's wave drag alone
                    out += wave * le_area
                else:                                       # airfoil: no trailing-edge base drag
                    out += rounded_le * le_area
        if k.lugs:
            lug_pressure = 0.7 * (stag + base)
            for annulus, bore, re_scale, eps, darcy in k.lugs:
                out += lug_pressure * annulus
                if bore:
                    re_d = max(reynolds * re_scale, 1.0)
                    f = 64.0 / re_d if re_d < LAMINAR_PIPE else 0.25 / math.log10(eps + 5.74 / re_d**0.9) ** 2
                    out += f * darcy
        if self.buttons:
            out += sum(button_cd_area(b, reynolds, m, self.length) for b in self.buttons)
        if self.tube_wet:
            out += self._tube_cd(reynolds, stag + base)
        nose = self.nose_pressure if m <= MACH_LIMIT else self.nose_cd(m)
        return out / self.reference_area + nose + self.given

    @cached_property
    def _constants(self) -> "_Constants":
        """What ``cd`` needs of the parts that does not change with Mach or Reynolds number."""
        polished = all(r <= FINISHES["polished"] for r, _ in self.friction)
        friction = tuple((0.032 * (r / self.length) ** 0.2 if r > 0 else 0.0, a) for r, a in self.friction)
        lugs = []
        for lug, roughness in self.lugs:   # lug_cd_area's terms (OpenRocket TubeCalc)
            d = lug.inner_diameter
            bore = math.pi / 4 * d * d
            lugs.append((math.pi / 4 * lug.outer_diameter**2 - bore, bore > 1e-12, d / self.length,
                         roughness / (3.7 * d) if bore > 1e-12 else 0.0,
                         lug.length / d * bore if bore > 1e-12 else 0.0))
        return _Constants(laminar_possible=polished, friction=friction, lugs=tuple(lugs),
                          rounded_edges=any(section in ROUNDED_LE for section, _, _ in self.fin_edges))

    def cd_array(self, mach, reynolds) -> np.ndarray:
        """``cd`` for arrays of Mach and Reynolds numbers (a flight's samples); the same formulas."""
        cd = self.cd
        return np.array([cd(m, r) for m, r in zip(np.ravel(mach).tolist(), np.ravel(reynolds).tolist())])

    def table(self, machs, kinematic_viscosity: float, speed_of_sound: float) -> list[tuple[float, float]]:
        """(Mach, C_D) pairs in air of the given kinematic viscosity and speed of sound."""
        return [(float(m), self.cd(float(m), max(m * speed_of_sound * self.length / kinematic_viscosity, 1.0)))
                for m in machs]


@dataclass(frozen=True)
class ConstantDrag:
    """A measured drag coefficient (``--cd``) that replaces the build-up at every speed."""
    value: float
    reference_area: float
    finish: str = "measured"
    fin_section: str = ""

    def cd(self, mach: float, reynolds: float) -> float:
        return self.value

    def cd_array(self, mach, reynolds) -> np.ndarray:
        return np.full(np.shape(mach), self.value)

    def table(self, machs, kinematic_viscosity: float, speed_of_sound: float) -> list[tuple[float, float]]:
        return [(float(m), self.value) for m in machs]


def build(rocket: Rocket, finish: str | None = None, fin_section: str | None = None) -> DragModel:
    """Reduce the rocket's outline to the areas each drag term needs.

    Each part has its own finish and each fin set its own edge profile; a part that gives none takes the
    rocket's, else regular paint and rounded edges. ``finish`` and ``fin_section`` (the command line's)
    override every part.
    """
    default_finish = finish or rocket.finish or DEFAULT_FINISH
    default_section = fin_section or rocket.fin_section or DEFAULT_FIN_SECTION

    def finish_of(part) -> str:
        return _finish_of(part, finish, default_finish)

    def section_of(fins) -> str:
        name = fin_section or fins.section or default_section
        if name not in FIN_SECTIONS:
            raise ValueError(f"unknown fin section {name!r} (choose from {', '.join(FIN_SECTIONS)})")
        return name

    if default_finish not in FINISHES:
        raise ValueError(f"unknown surface finish {default_finish!r} (choose from {', '.join(FINISHES)})")
    if default_section not in FIN_SECTIONS:
        raise ValueError(f"unknown fin section {default_section!r} (choose from {', '.join(FIN_SECTIONS)})")
    a_ref, length, d = rocket.reference_area, aerodynamic_length(rocket), rocket.reference_diameter
    body = _body_drag(rocket.body, finish, default_finish)
    body_wet: dict[str, float] = dict(body.wet)
    nose_p, stag, base = body.nose_pressure, body.stagnation_area, body.base_area
    fin_wet: dict[str, float] = {}
    edges: dict[str, list[float]] = {}
    # A part whose drag a typed-in C_D replaces adds none of its own (OpenRocket BarrowmanCalculator: friction,
    # pressure and base drag skip a component isCDOverridden() or isCDOverriddenByAncestor()).
    fin_names = _fin_areas(_built(rocket.fins), finish_of, section_of, fin_wet, edges, 1)
    for pod in rocket.pods:     # each pod's nose, tubes, tail and fins as the main body's (OpenRocket: per instance)
        pn, ps, pb = _body_areas(pod.body, a_ref, finish_of, body_wet, pod.count, _inline_previous_r(rocket, pod))
        nose_p, stag, base = nose_p + pod.count * pn, stag + pod.count * ps, base + pod.count * pb
        fin_names += _fin_areas(_built(pod.fins), finish_of, section_of, fin_wet, edges, pod.count)
    # f_B: the body's own fineness, not the fins' reach (a body of no length or width: its error in its place)
    body_factor = body.factor if body.factor is not None else 1.0 + 1.0 / (2.0 * _body_span(rocket) / d)
    wet = {name: area * body_factor for name, area in body_wet.items()}
    for name, area in fin_wet.items():
        wet[name] = wet.get(name, 0.0) + area
    tube_wet = 0.0
    tubes = _built(rocket.tube_fins)
    for t in tubes:
        area = tube_fins.wetted_area(t)
        wet[finish_of(t)] = wet.get(finish_of(t), 0.0) + area
        tube_wet += area
    tube_pressure = sum(t.count * (0.7 * math.pi * (t.outer_radius**2 - t.inner_radius**2)
                                   + tube_fins.interstice_area(t)) for t in tubes)
    bores = tuple((t.count * math.pi * t.inner_radius**2, t.length, 2 * t.inner_radius, FINISHES[finish_of(t)])
                  for t in tubes if t.inner_radius > 0)
    lugs, buttons, lug_finishes = _guides(rocket.lugs, finish, default_finish)
    names = sorted(set(wet) | lug_finishes)
    if rocket.pods:
        bodies = [(_built(rocket.body), 1)] + [(_built(p.body), p.count) for p in rocket.pods]
        nose_wave, unknown_wave = drag_mach.nose_wave_rise(bodies, a_ref), _unknown_wave(bodies)
    else:
        nose_wave, unknown_wave = body.nose_wave, body.unknown_wave
    return DragModel(reference_area=a_ref, length=length, roughness=FINISHES[default_finish],
                     finish="/".join(names),   # none: every part's C_D typed in
                     fin_section=_described(fin_names, default_section), nose_pressure=nose_p,
                     stagnation_area=stag, base_area=base,
                     friction=tuple((FINISHES[n], a) for n, a in wet.items()),
                     fin_edges=tuple((k, le, te) for k, (le, te) in edges.items()), lugs=lugs, buttons=buttons,
                     wet_body=sum(body_wet.values()) * body_factor, wet_fins=sum(fin_wet.values()),
                     tube_wet=tube_wet, tube_pressure_area=tube_pressure, tube_bores=bores,
                     nose_wave=nose_wave, unknown_wave=unknown_wave,
                     given=sum(o.cd for o in rocket.drag_overrides))


def _finish_of(part, finish: str | None, default_finish: str) -> str:
    """The finish a part's friction takes: ``finish`` (the command line's) over the part's own over the rocket's."""
    name = finish or part.finish or default_finish
    if name not in FINISHES:
        raise ValueError(f"unknown surface finish {name!r} (choose from {', '.join(FINISHES)})")
    return name


@dataclass(frozen=True)
class _BodyDrag:
    """What ``build`` takes of the body's segments alone: their pressure and base terms, wetted areas by finish
    (in the order the segments first name them, as ``_body_areas`` adds them), and, for a rocket without pods,
    the noses' wave drag."""
    nose_pressure: float
    stagnation_area: float
    base_area: float
    wet: tuple
    nose_wave: tuple
    unknown_wave: str
    factor: float | None   # f_B's 1 + 1/(2 f_B); None for a body of no length or width (build raises there)


@kept.by_value(64)   # a sweep of the fins (or the mass, the motor) builds the drag of the same body in every variant
def _body_drag(body: tuple, finish: str | None, default_finish: str) -> _BodyDrag:
    own = Rocket(name="", body=body)
    a_ref = own.reference_area   # the rocket's: its body's greatest section
    wet: dict[str, float] = {}
    nose_p, stag, base = _body_areas(body, a_ref, lambda part: _finish_of(part, finish, default_finish), wet, 1)
    alone = [(_built(body), 1)]
    span, d = _body_span(own), own.reference_diameter
    return _BodyDrag(nose_p, stag, base, tuple(wet.items()), drag_mach.nose_wave_rise(alone, a_ref),
                     _unknown_wave(alone), 1.0 + 1.0 / (2.0 * span / d) if span and d else None)


@kept.by_value(64)   # the same guides in every variant of a sweep of other parts
def _guides(lugs: tuple, finish: str | None, default_finish: str) -> tuple[tuple, tuple, frozenset]:
    """(the launch lugs with their bores' roughness, the rail buttons, the lugs' finishes) of the guides whose drag
    the build-up gives."""
    built = _built(lugs)
    return (tuple((g, FINISHES[_finish_of(g, finish, default_finish)]) for g in built if g.kind != "button"),
            tuple(g for g in built if g.kind == "button"),
            frozenset(_finish_of(g, finish, default_finish) for g in built if g.kind != "button"))


def _unknown_wave(bodies) -> str:
    """``DragModel.unknown_wave`` of ``bodies``, (segments, count) pairs."""
    return ", ".join(f"'{s.name}' (a measured profile)" for segs, _ in bodies for s in segs
                     if s.r_aft > s.r_fore and not drag_mach.has_wave_data(s))


def _built(parts) -> tuple:
    """The parts whose drag the build-up gives: not those a typed-in C_D covers (``drag_given``)."""
    return tuple(p for p in parts if not p.drag_given)


def _body_span(rocket: Rocket) -> float:
    """The length of the fineness f_B = L/d: the main body's span, nose tip to tail, over the segments whose drag
    is built (OpenRocket BarrowmanCalculator.calculateFrictionCD takes f_B over the components it builds); the
    pods never, whatever is typed in (the rule with nothing typed in, pinned by OpenRocket's stored flights). With
    every segment's drag typed in there is no body friction left: the rocket's length."""
    built = _built(rocket.body)
    if not built:
        return rocket.length
    return max(s.x1 for s in built) - min(s.x0 for s in built)


def _inline_previous_r(rocket, pod) -> float:
    """The radius a pod's front meets: a pod on the rocket's axis sits in line behind the body component it
    starts in, whose aft radius hides its front face as a tube's hides the next tube's (OpenRocket
    SymmetricComponent.getPreviousSymmetricComponent: an inline pod's grandparent); off the axis, none."""
    if abs(pod.radial_offset) > 1e-9 or not pod.body:
        return 0.0
    x = pod.body[0].x0
    return next((s.r_aft for s in rocket.body if s.x0 <= x <= s.x1), 0.0)   # flush behind one: that one


def _body_areas(segments, a_ref: float, finish_of, wet: dict, count: int,
                previous_r: float = 0.0) -> tuple[float, float, float]:
    """(nose pressure C_D, blunt forward area, base area) of a stack of body segments that follows a radius
    ``previous_r``; their wetted area × ``count`` is added to ``wet`` by finish."""
    nose_p, stag, base = 0.0, 0.0, 0.0
    ahead = None                           # the segment before, whose base a step down is (OpenRocket calculateBaseCD)
    for seg in segments:
        # A radius jump between segments is a small base (aft: the segment before's) or a blunt face (forward).
        if seg.r_fore < previous_r and ahead is not None and not ahead.drag_given:   # an inline pod's parent has
            base += math.pi * (previous_r**2 - seg.r_fore**2)                          # its own base
        if not seg.drag_given:      # its drag typed in: none of its own terms (drag_overrides has its C_D)
            area, phi = _surface(seg)
            name = finish_of(seg)
            wet[name] = wet.get(name, 0.0) + count * area
            if seg.r_fore > previous_r:
                stag += math.pi * (seg.r_fore**2 - previous_r**2)
            if seg.r_aft > seg.r_fore:      # nose or shoulder: Hoerner's 0.8 sin²φ at the aft joint angle
                nose_p += 0.8 * math.sin(phi) ** 2 * math.pi * (seg.r_aft**2 - seg.r_fore**2) / a_ref
            elif seg.r_aft < seg.r_fore:    # boattail: base drag × 1, (3 − γ)/2 or 0 by γ = l/(d_fore − d_aft)
                gamma = seg.length / (2.0 * (seg.r_fore - seg.r_aft))
                weight = 1.0 if gamma <= 1.0 else 0.0 if gamma >= 3.0 else (3.0 - gamma) / 2.0
                base += weight * math.pi * (seg.r_fore**2 - seg.r_aft**2)
        previous_r, ahead = seg.r_aft, seg
    if segments and not segments[-1].drag_given:
        base += math.pi * previous_r**2     # the aft end
    return nose_p, stag, base


@kept.by_value(256)
def _surface(seg) -> tuple[float, float]:
    """(wetted area, profile angle at the aft joint) of a body segment. Every assessment's drag asks them, and a
    sweep of other fields asks them of the same segments in every variant; a segment is a frozen value, so the
    last ones asked are kept, by value."""
    x = seg.stations()
    r = seg.radius(x)
    return _frustum_area(x, r), math.atan2(float(r[-1] - r[-2]), float(x[-1] - x[-2]))


def _fin_areas(fin_sets, finish_of, section_of, wet: dict, edges: dict, count: int) -> list[str]:
    """Add fin sets' wetted areas × (1 + 2t/c̄) to ``wet`` by finish and their edge areas (N·span·t·cos²Γ_LE,
    N·span·t) to ``edges`` by section, × ``count``; a ``wedge``'s wave drag's area instead, N·t²·span/(2a) with a
    its bevel (``_bevel``; a double wedge's N·S·τ², τ = t/c̄ over the mean chord c̄ = S/span); returns their
    sections."""
    sections = []
    for fins in fin_sets:
        pf = geometry.fin_planform(fins)
        name = finish_of(fins)
        wet[name] = wet.get(name, 0.0) + count * 2.0 * fins.count * pf.area * (1.0 + 2.0 * fins.thickness / pf.mac)
        edge = count * fins.count * pf.span * fins.thickness
        section = section_of(fins)
        sections.append(section)
        le_te = edges.setdefault(section, [0.0, 0.0])
        if section == "wedge":
            le_te[0] += edge * fins.thickness / (2.0 * _bevel(fins, pf)) if pf.area > 0 else 0.0
            continue
        le_te[0] += edge * _le_sweep_cos2(fins.planform)
        le_te[1] += edge
    return sections


def _bevel(fins, pf) -> float:
    """The chordwise length a of each sharpened edge of a wedge section over the mean chord c̄ = S/span: its
    ``bevel``, at most c̄/2 (a double wedge, whose faces meet at mid-chord). Ackeret's wave drag of a section with
    bevels a and a flat between is (τ²/β)(c/a + c/a) on its chord c (each face's pressure 2θ/β, θ = t/2a), the
    double wedge's 4τ²/β where a = c/2: on a fin, N·(4/β)·t²·span/(2a)."""
    half = 0.5 * pf.area / pf.span
    return half if fins.bevel is None else min(fins.bevel, half)


def swept_wedges_said(rocket: Rocket, fin_section: str | None, max_mach: float) -> list[str]:
    """A warning for each fin set of ``wedge`` section (``fin_section``: the command line's, over the parts') whose
    leading edge stays behind the Mach cone in a flight that passes Mach 0.9 (M cos Λ < 1 at ``max_mach``, Λ its
    span-averaged LE sweep): its wave drag is taken as an unswept fin's (Ackeret's), where a swept wing's by the
    sweep principle is less (none from the flow normal to the edge; R. T. Jones, NACA Report 863, 1947)."""
    said = []
    for fins in _built(rocket.fins + tuple(f for p in rocket.pods for f in p.fins)):
        section = fin_section or fins.section or rocket.fin_section or DEFAULT_FIN_SECTION
        if section != "wedge" or not 0.9 < max_mach:
            continue
        cos_le = math.sqrt(_le_sweep_cos2(fins.planform))
        if max_mach * cos_le < 1.0:
            sweep = math.degrees(math.acos(cos_le))
            said.append(f"{fins.name}: a wedge section whose {sweep:.0f}° leading edge stays behind the Mach cone to "
                        f"this flight's Mach {max_mach:.2f} (M cos Λ ≤ {max_mach * cos_le:.2f}): its wave drag is "
                        "taken as an unswept fin's, likely more than its own, so the apogee is likely low (with no "
                        "wave drag at all, its upper bound, it flies higher)")
    return said


def _described(names: list[str], default: str) -> str:
    """One name when the parts agree, else "a/b" (the parts' own, e.g. "rough/unfinished")."""
    return "/".join(sorted(set(names)) or [default])


def constant(rocket: Rocket, cd: float) -> ConstantDrag:
    if not cd > 0:
        raise ValueError(f"a drag coefficient must be > 0 (got {cd})")
    return ConstantDrag(value=cd, reference_area=rocket.reference_area)
