"""Normal force and centre of pressure from 0° to 90° angle of attack, component by component.

Each component contributes one or two *terms*, each a normal-force curve CN(α) (on the reference area
π d²/4) acting at its own CP x(α) from the nose tip:

- body segment, potential term: (CNα/2)·sin 2α·cos(α/2) at the segment's Barrowman CP
  (Jorgensen 1977, NASA TR R-474, eq. 1; its slope at α = 0 is Barrowman's CNα);
- body segment, crossflow term: η·C_dc·(A_plan/A_ref)·sin²α at the centroid of the segment's side
  (planform) area (Jorgensen 1977; Galejs, "Wind instability: what Barrowman left out");
- fin set: Barrowman's lift slope with fin–body interference at small α, saturating to a flat plate's
  normal force C_N90 on the fins' own projected planform (Hoerner 1965), CN = CN90·tanh(k sin α)/tanh(k)
  with k set so the slope at 0 is Barrowman's, and shaded by sin²α toward the share of that plate the body
  and the other fins leave in the side shadow at 90° (a fin hidden behind the body at 90° still lifts at
  small α); its CP stays at the MAC quarter chord in attached flow and then travels toward the centroid
  of the fins' shadow by Joessel's law for flat plates, x/c = 0.2 + 0.3 sin α (from c/4 at α ≈ 10° to
  c/2 at 90°).

At α = 0 the model is Barrowman's exactly (the slopes are Barrowman's component CNα). At 90° only the
crossflow terms remain: the CP is the side outline's centroid with weights η·C_dc (body) and C_N90 (fins),
so with equal weights it is the centre of lateral area (memo: the high-α CP "very close to the center of
lateral area"). The fins' shadow is taken at one roll angle: by default the one ``lateral_area`` finds
(the furthest-forward centroid, the conservative reading); 3 fins cast a different shadow from 4.

Beyond 90° (used only by the pivot animation, when a model turns to point downstream) the crossflow and
fin terms are mirrored and the body's potential term is dropped: an approximation for reversed flow.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .. import geometry, kept
from ..kept import cached
from ..model import Rocket, span_angles
from .barrowman import Barrowman, barrowman, of_part

SOURCES = {
    "potential": "Jorgensen 1977 (NASA TR R-474): (CNα/2)·sin2α·cos(α/2), at the Barrowman CP",
    "crossflow": "Jorgensen 1977 / Galejs: η·C_dc·(A_plan/A_ref)·sin²α, at the planform centroid",
    "fin": ("Barrowman 1967 CNα with K_fb at small α → flat plate C_N90 on the side shadow at 90° (Hoerner "
            "1965); CP at the MAC quarter chord, then toward the shadow centroid by Joessel's law"),
    "tube": ("Ribner 1947 ring-wing CNα (OpenRocket TubeFinSetCalc) at small α → cylinder crossflow C_dc on "
             "the tubes' side shadow at 90°; CP at the quarter chord, then toward the shadow centroid (Joessel)"),
}


@dataclass(frozen=True)
class Coefficients:
    """The model's empirical coefficients (all exposed as options)."""
    cdc: float = 1.2              # crossflow drag coefficient of a circular cylinder, subcritical Re (Jorgensen 1977)
    eta: float | None = None      # finite-length crossflow factor; None: from the fineness ratio (see crossflow_eta)
    fin_cn90: float = 1.2         # flat-plate normal-force coefficient at 90°, aspect ratio ~1–5 (Hoerner 1965)
    # the fins' roll, rad, as the side outline's (``shadow_roll``), for the small-α (Barrowman) and high-α terms
    # alike; None: the centre-of-lateral-area search's roll for the high-α terms, the least stable for Barrowman's
    roll: float | None = None


DEFAULT_COEFFICIENTS = Coefficients()


# Jorgensen 1977 (NASA TR R-474) fig. 3: η, the finite-length cylinder's crossflow drag over the infinite
# one's, against fineness l/d (read off the curve; Goldstein 1938's subcritical cylinder data).
_ETA_FINENESS = (1.5, 2.5, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 25.0, 30.0, 35.0, 40.0)
_ETA = (0.557, 0.580, 0.611, 0.639, 0.662, 0.682, 0.701, 0.718, 0.730, 0.741, 0.753, 0.776, 0.793, 0.806, 0.814)


@kept.by_value(256)   # a sweep of other fields than the body's asks it of the same fineness in every variant
def crossflow_eta(fineness: float) -> float:
    """Jorgensen's η at the body's fineness (his fig. 3), held at the curve's ends outside 1.5–40."""
    return float(np.interp(fineness, _ETA_FINENESS, _ETA))


def joessel_travel(alpha, sin_alpha=None) -> np.ndarray:
    """Share of the fin CP's way from the quarter chord (0) to mid-chord (1) at α: Joessel's flat-plate law
    x/c = 0.2 + 0.3 sin α (Hoerner 1965), held at the quarter chord of attached flow (Barrowman) below ~10°.
    ``sin_alpha``: sin α when already worked out."""
    s = np.sin(np.asarray(alpha, dtype=float)) if sin_alpha is None else sin_alpha
    return np.minimum(np.maximum((0.3 * s - 0.05) / 0.25, 0.0), 1.0)   # np.clip's, without its overhead


class Angles:
    """An α array (rad) and what the terms take of it, each worked out once for all of a model's terms: sin α,
    the side of 90° it is on, the potential terms' sin 2α and cos α/2, the fins' CP travel.

    ``shared``: a fixed grid kept and asked again by every model (the envelope's): the sums of a model's body
    terms on it are then kept by value (``_body_sums``), the same in every variant of a sweep of its fins."""

    def __init__(self, alpha, shared: bool = False):
        self.a = np.asarray(alpha, dtype=float)
        self.s = np.sin(self.a)
        self.shared = shared

    def __array__(self, dtype=None, copy=None) -> np.ndarray:
        """The α array itself: a model that is not an ``AlphaModel`` (a stand-in) takes the angles as an array."""
        return np.array(self.a, dtype=dtype, copy=True) if copy or dtype is not None else self.a

    @cached
    def ahead(self) -> np.ndarray:
        """α ≤ 90°: the flow meets the nose (beyond, reversed flow: see the module note)."""
        return self.a <= math.pi / 2

    @cached
    def all_ahead(self) -> bool:
        """Every α ≤ 90° (the envelope's grids): no reversed flow to mirror."""
        return bool(self.ahead.all())

    @cached
    def any_zero(self) -> bool:
        """Some α is 0, where the CP is its limit (``AlphaModel.cn_and_cp``)."""
        return bool((self.a == 0).any())

    @cached
    def potential(self) -> tuple[np.ndarray, np.ndarray]:
        return np.sin(2 * self.a), np.cos(self.a / 2)

    @cached
    def travel(self) -> np.ndarray:
        return joessel_travel(self.a, self.s)


@dataclass(frozen=True, init=False)
class Term:
    """One normal-force term: CN(α) and its CP x(α); ``cn_alpha`` is its slope at α = 0 (per rad)."""
    name: str
    kind: str            # nose | body | transition | fins
    term: str            # potential | crossflow | fin
    cn_alpha: float      # slope at 0, per rad
    cn90: float          # value at 90°
    x0: float            # CP at α → 0, m from the nose tip
    x90: float           # CP at 90°
    k: float = 0.0       # fin saturation constant (0: linear + crossflow form)
    plate: float = 0.0   # fins: C_N90 on their own projected planform, unshaded (≥ cn90); sets k

    def __init__(self, name: str, kind: str, term: str, cn_alpha: float, cn90: float, x0: float, x90: float,
                 k: float = 0.0, plate: float = 0.0):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: a model is a dozen terms,
        # a sweep's every variant as many)
        self.__dict__.update(name=name, kind=kind, term=term, cn_alpha=cn_alpha, cn90=cn90, x0=x0, x90=x90, k=k,
                             plate=plate)

    @property
    def source(self) -> str:
        return SOURCES[self.term]

    def cn(self, alpha: np.ndarray) -> np.ndarray:
        """Normal-force coefficient at α (rad, 0–π), ≥ 0 in the sense of the crossflow."""
        return self._cn(Angles(alpha))

    def _cn(self, angles: Angles) -> np.ndarray:
        """``cn`` at ``angles`` (a model's terms share what they take of them)."""
        a, s = angles.a, angles.s
        if self.term == "potential":
            # Jorgensen's potential term; dropped beyond 90° (reversed flow, see the module note).
            sin_2a, cos_half = angles.potential
            cn = 0.5 * self.cn_alpha * sin_2a * cos_half
            return cn if angles.all_ahead else np.where(angles.ahead, cn, 0.0)
        if self.term == "crossflow":
            return self.cn90 * s * s
        if self.k > 0:
            shade = 1.0 - (1.0 - self.cn90 / self.plate) * s * s
            return self.plate * np.tanh(self.k * s) / math.tanh(self.k) * shade
        # Lift slope below the plate's C_N90 (tiny fins, or fins edge-on): linear + crossflow form.
        return self.cn_alpha * s * np.abs(np.cos(a)) + self.cn90 * s * s

    def cp(self, alpha: np.ndarray) -> np.ndarray:
        angles = Angles(alpha)
        x = self._cp(angles)
        return x if isinstance(x, np.ndarray) else np.full_like(angles.a, x)

    def _cp(self, angles: Angles):
        """``cp`` at ``angles``: a number where it does not move with α (body terms)."""
        if self.term not in ("fin", "tube"):
            return self.x0 if self.term == "potential" else self.x90
        travel = angles.travel
        x = self.x0 + (self.x90 - self.x0) * travel
        if angles.all_ahead:
            return x
        # mirrored beyond 90° (the trailing edge now leads)
        return np.where(angles.ahead, x, self.x90 + (self.x90 - self.x0) * (1.0 - travel))


@dataclass(frozen=True, init=False)
class AlphaModel:
    """The rocket's CN(α) and CP(α), term by term; evaluate at any α array (rad)."""
    terms: tuple[Term, ...]
    reference_area: float
    reference_diameter: float
    length: float
    mach: float
    coefficients: Coefficients
    eta: float                  # the η used
    roll: float                 # the extra fin roll used for the high-α terms, rad (the outline's)
    barrowman: Barrowman = field(compare=False, repr=False)
    # CP grids asked of it more than once (the envelope's, envelope._cp_on), by what they are on; init=False: a
    # model made from this one by ``replace`` starts with none
    kept: dict = field(default_factory=dict, init=False, compare=False, repr=False)

    def __init__(self, terms: tuple[Term, ...], reference_area: float, reference_diameter: float, length: float,
                 mach: float, coefficients: Coefficients, eta: float, roll: float, barrowman: Barrowman):
        # the fields set at once, as ``Term``'s (a sweep makes a model for every variant)
        self.__dict__.update(terms=terms, reference_area=reference_area, reference_diameter=reference_diameter,
                             length=length, mach=mach, coefficients=coefficients, eta=eta, roll=roll,
                             barrowman=barrowman, kept={})

    @property
    def cn_alpha(self) -> float:
        return float(sum(t.cn_alpha for t in self.terms))

    @cached   # (its terms do not change: a sweep chunk's envelope asks it of every model, envelope_chunk.py)
    def cp0(self) -> float:
        """The α → 0 limit of the CP: Barrowman's Σ CNα_i x_i / Σ CNα_i."""
        total = self.cn_alpha
        return float(sum(t.cn_alpha * t.x0 for t in self.terms) / total) if total > 0 else float("nan")

    def cn(self, alpha) -> np.ndarray:
        a = np.asarray(alpha, dtype=float)
        return sum((t.cn(a) for t in self.terms), np.zeros_like(a))

    def moment(self, alpha) -> np.ndarray:
        """Σ CN_i(α)·x_i(α) (m): the normal force's first moment about the nose tip."""
        a = np.asarray(alpha, dtype=float)
        return sum((t.cn(a) * t.cp(a) for t in self.terms), np.zeros_like(a))

    @cached
    def _body_lead(self) -> int:
        """How many of the terms lead with the body's own (potential and crossflow, before any fin's): their sums
        on a shared grid are kept by value (``_body_sums``)."""
        return next((i for i, t in enumerate(self.terms) if t.term not in BODY_TERMS), len(self.terms))

    @cached
    def _numbers(self) -> tuple:
        """Its terms' numbers as ``cp_rows`` takes them (``_numbers``'), one term's after another."""
        found: list = []
        for t in self.terms:
            found += _numbers(t)
        return tuple(found)

    @cached
    def _kinds(self) -> tuple | None:
        """Its terms' kinds in order, as ``cp_rows`` groups models (None: a term of another type than ``Term``)."""
        if not all(type(t) is Term for t in self.terms):
            return None
        return tuple((t.term, t.k > 0) for t in self.terms)

    def cn_and_cp(self, alpha) -> tuple[np.ndarray, np.ndarray]:
        """CN and CP at α (rad, or ``Angles``); at α = 0 the CP is its limit, Barrowman's CP. On a shared grid
        CN may be read-only (the body's sums, kept)."""
        angles = alpha if isinstance(alpha, Angles) else Angles(alpha)
        lead = self._body_lead if angles.shared else 0
        cn, mom = _body_sums(self.terms[:lead], angles) if lead else _sums((), angles)
        cn, mom = _add_terms(cn, mom, self.terms[lead:], angles)
        lifting = cn > 0
        cp = np.where(lifting, mom / np.where(lifting, cn, 1.0), np.nan)
        return cn, (np.where(angles.a == 0, self.cp0, cp) if angles.any_zero else cp)

    def cp(self, alpha) -> np.ndarray:
        return self.cn_and_cp(alpha)[1]


BODY_TERMS = ("potential", "crossflow")


def _add_terms(cn: np.ndarray, mom: np.ndarray, terms, angles: Angles) -> tuple[np.ndarray, np.ndarray]:
    """``cn`` and ``mom`` (Σ CN·x) with ``terms`` added in their order, each term's CN(α) worked out once."""
    for t in terms:
        term_cn = t._cn(angles)
        cn, mom = cn + term_cn, mom + term_cn * t._cp(angles)
    return cn, mom


def _sums(terms: tuple, angles: Angles) -> tuple[np.ndarray, np.ndarray]:
    a = angles.a
    return _add_terms(np.zeros_like(a), np.zeros_like(a), terms, angles)


@kept.by_value(512)
def _body_sums(terms: tuple, angles: Angles) -> tuple[np.ndarray, np.ndarray]:
    """``_sums`` of a model's leading body ``terms`` on a shared grid (hashed by identity), kept by value: the fins'
    terms are added after them in the same order, so the totals are as if summed at once. Read-only."""
    sums = _sums(terms, angles)
    for array in sums:
        array.setflags(write=False)
    return sums


@dataclass(frozen=True)
class AlphaCurve:
    """CN and CP over an α grid, in total and per term (for tables, JSON and plots)."""
    alpha: np.ndarray            # rad
    cn: np.ndarray
    cp: np.ndarray               # m from the nose tip
    term_cn: dict                # "name/term" → CN array
    term_cp: dict                # "name/term" → CP array

    def to_dict(self) -> dict:
        return {"alpha_deg": np.degrees(self.alpha).tolist(), "cn": self.cn.tolist(), "cp": self.cp.tolist(),
                "terms": {k: {"cn": v.tolist(), "cp": self.term_cp[k].tolist()} for k, v in self.term_cn.items()}}


def _segment_planform(seg) -> tuple[float, float]:
    """Side (planform) area ∫2r dx of a body segment and its centroid."""
    area, moment = geometry.side_area(seg)
    return area, moment / area if area > 0 else seg.x0 + seg.length / 2


def _body_polygon_moments(rocket: Rocket) -> tuple[float, float]:
    """Area and axial centroid of the body's side profile polygon, exactly as ``lateral.outline`` draws it."""
    from .lateral import side_profile
    return side_profile(rocket)[2:]


def fin_shadows(rocket: Rocket, roll: float, whole=None) -> list[tuple[float, float]]:
    """Per fin set: (area, axial centroid) of the side shadow it adds beyond the body's, at ``roll``.

    This is the fins' share of the memo's cardboard cutout: fins turned away from the view plane cast a
    foreshortened shadow, fins behind one another or behind the body cast none. ``whole``: (area, centroid)
    of the whole rocket's outline at this roll, reused for a single fin set.
    """
    alone = len(rocket.fins) == 1 and not rocket.tube_fins and not rocket.pods
    if whole is not None and alone:
        fins = rocket.fins[0]
        return [_beyond_body(rocket, *whole, fins.x_root_le + geometry.fin_planform(fins).centroid_x)]
    return [_fin_set_shadow(rocket.body, fins, roll) for fins in rocket.fins]


@kept.by_value(256)   # a sweep of one fin set asks the other sets' of the same body, sets and roll in every variant
def _fin_set_shadow(body: tuple, fins, roll: float) -> tuple[float, float]:
    """``fin_shadows``' (area, centroid) of one fin set on ``body``: the outline of the body and this set alone
    (lateral.outline's), its area and centroid exactly (``plate_moments`` reads only the body and the fins, or
    ``keep_shadows_ahead`` worked them out); the pods' and tubes' shadows are their own terms."""
    part = Rocket(name="", body=body, fins=(fins,))
    moments = SHADOWS_AHEAD.get((body, fins, roll))
    if moments is None:
        from .lateral import plate_moments
        moments = plate_moments(part, roll)
    return _beyond_body(part, *moments, fins.x_root_le + geometry.fin_planform(fins).centroid_x)


# (body, fin set, roll) → ``plate_moments`` of the body with that set alone: a sweep chunk's, worked out together
SHADOWS_AHEAD = kept.Ahead()


def keep_shadows_ahead(rockets) -> None:
    """The outline moments ``_fin_set_shadow`` asks of ``rockets``' (None: a variant that failed) with more than one
    set of plate fins, each set alone on the body at the roll of the rocket's lateral area kept (the roll its α
    model takes: ``alpha_model``), worked out together for parts alike (aero/lateral_chunk.py: each the one-rocket
    ``plate_moments`` to the bit) and held for it to find. Fewer parts alike are left to it."""
    from . import lateral, lateral_chunk
    parts: dict = {}
    for rocket in rockets:
        area = rocket.kept.get(lateral.KEPT) if isinstance(getattr(rocket, "kept", None), dict) else None
        if area is None or len(rocket.fins) < 2 or not lateral.plates_only(rocket):
            continue
        try:
            for fins in rocket.fins:
                key = (rocket.body, fins, area.roll_angle)
                if key not in parts:
                    parts[key] = Rocket(name="", body=rocket.body, fins=(fins,))
        except Exception:   # noqa: BLE001 — (a part that cannot be hashed or built) left to _fin_set_shadow
            continue
    groups: dict = {}
    for key, part in parts.items():
        groups.setdefault(lateral_chunk.structure(part), []).append(key)
    found = {}
    for keys in groups.values():
        if len(keys) >= lateral_chunk.SMALLEST_GROUP:
            try:
                moments = lateral_chunk.plate_moments_together([parts[k] for k in keys], [k[2] for k in keys])
            except Exception:   # noqa: BLE001 — left to _fin_set_shadow, which meets it in its own variant
                continue
            found.update((k, m) for k, m in zip(keys, moments) if m is not None)
    SHADOWS_AHEAD.keep(found)


def _added_shadow(rocket: Rocket, part: Rocket, roll: float, fallback_x: float) -> tuple[float, float]:
    """(area, centroid) of the side shadow ``part`` (the body with one set of tubes or one pod) adds to the
    body's at ``roll``."""
    from .lateral import outline as side_outline
    shape = side_outline(part, roll)
    return _beyond_body(rocket, float(shape.area), float(shape.centroid.x), fallback_x)


def _beyond_body(rocket: Rocket, shape_area: float, shape_x: float, fallback_x: float) -> tuple[float, float]:
    """(area, centroid) of what an outline of ``shape_area`` and centroid ``shape_x`` (the body's and a part's)
    adds to the body's profile polygon; none (at ``fallback_x``) where it adds nothing."""
    body_area, body_x = _body_polygon_moments(rocket)
    area = shape_area - body_area
    if area <= 1e-12 * body_area:
        return 0.0, fallback_x
    return area, (shape_area * shape_x - body_area * body_x) / area


def _tube_and_pod_terms(rocket: Rocket, aero: Barrowman, roll: float, eta: float, c: Coefficients) -> list[Term]:
    """Tube fins: ring-wing lift saturating to a cylinder's crossflow C_dc on their side shadow; pods: each
    segment's potential and crossflow terms × the pod count (its planform counted whole), each fin set's
    lift saturating to a flat plate's C_N90 on the pods' fins' shadow (as the body's and fins' terms above)."""
    if not rocket.tube_fins and not rocket.pods:
        return []
    a_ref = rocket.reference_area
    bare = replace(rocket, fins=(), tube_fins=(), pods=())
    terms = []
    for tubes in rocket.tube_fins:
        tc = of_part(aero, tubes)
        shadow, x_shadow = _added_shadow(rocket, replace(bare, tube_fins=(tubes,)), roll, tubes.x0 + tubes.length / 2)
        cn90 = c.cdc * shadow / a_ref
        terms.append(_lifting_term(tubes.name, "tube fins", "tube", tc.cn_alpha, cn90, cn90, tc.cp, x_shadow))
    for pod in rocket.pods:
        for seg in pod.body:
            bc = of_part(aero, seg)
            if bc.cn_alpha != 0:
                terms.append(Term(bc.name, seg.kind, "potential", bc.cn_alpha, 0.0, bc.cp, bc.cp))
            area, xc = _segment_planform(seg)
            terms.append(Term(bc.name, seg.kind, "crossflow", 0.0, pod.count * eta * c.cdc * area / a_ref, xc, xc))
        for fins in pod.fins:
            fc = of_part(aero, fins)
            shadow, x_shadow = _added_shadow(rocket, replace(bare, pods=(replace(pod, body=(), fins=(fins,)),)),
                                             roll, fins.x_root_le + geometry.fin_planform(fins).centroid_x)
            plate = c.fin_cn90 * sum(_projected_planform(fins, pod.pod_angles() + roll)) / a_ref
            terms.append(_lifting_term(fc.name, "fins", "fin", fc.cn_alpha, c.fin_cn90 * shadow / a_ref, plate,
                                       fc.cp, x_shadow))
    return terms


def _projected_planform(fins, rolls) -> list[float]:
    """The fins' planform area as the 90° crossflow sees it at each extra roll (outline convention: a fin at
    ψ = 0 from the view's vertical is seen flat), before the body or the other fins hide any of it."""
    area = geometry.fin_planform(fins).area
    return [area * _abs_cos_sum(fins.count, fins.roll, float(r), fins.offsets) for r in rolls]


@kept.by_value(1024)
def _abs_cos_sum(count: int, roll: float, extra_roll: float, offsets: tuple[float, ...] | None = None) -> float:
    """Σ |cos ψ| over ``count`` fins (the first at ``roll``, the others ``offsets`` from it when not evenly spaced) at
    the ``extra_roll``: kept by those numbers, all their angles depend on, so the same in every variant of a sweep
    of their outline."""
    return float(np.sum(np.abs(np.cos(span_angles(count, roll, extra_roll, offsets)))))


def _lifting_term(name, kind, term, cn_alpha, cn90, plate, x0, x90) -> Term:
    """A fin or tube term: the lift slope saturating toward ``plate`` (≥ the shadow's ``cn90``)."""
    plate = max(plate, cn90)
    return Term(name, kind, term, cn_alpha, cn90, x0, x90, k=_fin_k(cn_alpha, plate), plate=plate)


def _fin_k(cn_alpha: float, cn90: float) -> float:
    """k with k/tanh k = CNα/CN90, so CN90·tanh(k sin α)/tanh k has slope CNα at 0 (0: no such k)."""
    if cn90 <= 0 or cn_alpha <= cn90 * (1 + 1e-9):
        return 0.0
    ratio = float(cn_alpha) / float(cn90)   # plain floats (numpy scalars cost 3× as much in the steps), same values
    k = ratio if ratio > 2 else math.sqrt(3 * (ratio - 1))   # k/tanh k ≈ k for large k, 1 + k²/3 for small
    for _ in range(50):                                      # Newton on f(k) = k/tanh k − ratio
        t = math.tanh(k)
        f = k / t - ratio
        df = 1 / t - k * (1 - t * t) / (t * t)
        step = f / df
        k -= step
        if k < 1e-12:   # (max(k − step, 1e-12)'s, without its call: a NaN kept as there)
            k = 1e-12
        if abs(step) < 1e-14 * k:
            break
    return k


def shadow_roll(flight_roll: float) -> float:
    """The extra roll of the side outline that looks along the crossflow of a flight at Barrowman's extra
    roll ``flight_roll``: a fin lifts fully at φ = 90° from the pitch plane (barrowman.roll_factor) and is
    seen flat in the outline at ψ = 0 from the view's vertical (lateral.outline), so ψ = φ − 90°."""
    return flight_roll - math.pi / 2


def barrowman_roll(outline_roll: float) -> float:
    """``shadow_roll``'s inverse: Barrowman's extra roll φ of the fins seen at the side outline's roll ψ."""
    return outline_roll + math.pi / 2


def alpha_model(rocket: Rocket, mach: float = 0.3, coefficients: Coefficients = Coefficients(),
                aero: Barrowman | None = None, lateral=None) -> AlphaModel:
    """Build the 0–90° model of ``rocket``; ``aero`` and ``lateral`` reuse results already computed."""
    c = coefficients
    if c.cdc < 0 or c.fin_cn90 < 0 or (c.eta is not None and c.eta < 0):
        raise ValueError("crossflow and fin normal-force coefficients must be ≥ 0")
    if aero is None:   # a roll given sets the small-α slopes' too (1–2 fin sets: Σ sin²φ), one rocket at one roll
        aero = barrowman(rocket, mach, None if c.roll is None else barrowman_roll(c.roll))
    a_ref, d = rocket.reference_area, rocket.reference_diameter
    eta = c.eta if c.eta is not None else crossflow_eta(rocket.length / d)
    if c.roll is not None:
        roll = c.roll
    elif lateral is not None:
        roll = lateral.roll_angle
    else:
        from .lateral import search_roll
        roll = search_roll(rocket)
    whole = lateral.outline_moments() if lateral is not None and math.isclose(lateral.roll_angle, roll) else None

    terms: list[Term] = []
    for seg in rocket.body:
        bc = of_part(aero, seg)
        terms += _segment_terms(seg, bc.cn_alpha, bc.cp, eta * c.cdc, a_ref)
    for fins, (shadow, x_shadow) in zip(rocket.fins, fin_shadows(rocket, roll, whole)):
        fc = of_part(aero, fins)
        plate = c.fin_cn90 * _projected_planform(fins, [roll])[0] / a_ref
        terms.append(_lifting_term(fins.name, "fins", "fin", fc.cn_alpha, c.fin_cn90 * shadow / a_ref, plate,
                                   fc.cp, x_shadow))
    terms += _tube_and_pod_terms(rocket, aero, roll, eta, c)
    return AlphaModel(terms=tuple(terms), reference_area=a_ref, reference_diameter=d, length=rocket.length,
                      mach=mach, coefficients=c, eta=eta, roll=roll, barrowman=aero)


@kept.by_value(256)   # a sweep of the fins has the same body segments, at the same Mach, in every variant
def _segment_terms(seg, cn_alpha: float, cp: float, crossflow: float, a_ref: float) -> tuple[Term, ...]:
    """A body segment's potential term (none where Barrowman's ``cn_alpha`` there is 0; at its ``cp``) and its
    crossflow term (``crossflow``: η·C_dc, on its planform over ``a_ref``), as ``alpha_model`` takes them."""
    area, xc = _segment_planform(seg)
    potential = (Term(seg.name, seg.kind, "potential", cn_alpha, 0.0, cp, cp),) if cn_alpha != 0 else ()
    return (*potential, Term(seg.name, seg.kind, "crossflow", 0.0, crossflow * area / a_ref, xc, xc))


def kept_model(rocket: Rocket, mach: float, aero: Barrowman, lateral) -> AlphaModel:
    """``alpha_model`` of ``rocket`` at ``mach`` with the analysis's ``aero`` (``barrowman`` at that Mach) and
    ``lateral`` (``lateral_area``), kept with the rocket: a sweep chunk's pass makes it first (envelope_chunk.py)."""
    return kept.on(rocket, ("alpha model", mach), lambda: alpha_model(rocket, mach, aero=aero, lateral=lateral))


def at_mach(model: AlphaModel, rocket: Rocket, mach: float) -> AlphaModel:
    """``model`` (of ``rocket``) at another ``mach``: its coefficients, Barrowman's slopes and CPs at that Mach (a
    rail exit's, a flight's at its largest α: analyze's ``--mach`` is the CP it shows). A model of the default
    coefficients is ``kept_model``'s, so what a sweep chunk made of it ahead is found (envelope_chunk.py)."""
    if mach == model.mach:
        return model
    default = model.coefficients == DEFAULT_COEFFICIENTS
    if default and not rocket.tube_fins and not rocket.pods and \
            getattr(rocket, "kept", {}).get(("alpha model", model.mach)) is model:
        # kept_model's own: its terms but the fins' lift are the same at every Mach
        return kept.on(rocket, ("alpha model", mach), lambda: _at_other_mach(model, rocket, mach))
    from .lateral import lateral_area   # (after the return above, a sweep's every variant's: an import costs 2 µs)
    if default:
        return kept_model(rocket, mach, barrowman(rocket, mach), lateral_area(rocket))
    return alpha_model(rocket, mach, model.coefficients, lateral=lateral_area(rocket))


def _at_other_mach(model: AlphaModel, rocket: Rocket, mach: float) -> AlphaModel:
    """``alpha_model(rocket, mach)`` as ``kept_model`` makes it, from ``model`` (kept_model's at another Mach, of a
    rocket of body and plate fins): Barrowman's body components, the crossflow, the fins' shadows and plates do
    not change with Mach (its roll is the lateral area's), so each term is ``model``'s but the fin sets', whose
    slope and CP are Barrowman's at ``mach`` (and their saturation with them), by ``alpha_model``'s operations."""
    aero = barrowman(rocket, mach)
    lift = iter([of_part(aero, f) for f in rocket.fins])   # the fin sets' components, in their terms' order
    terms = []
    for t in model.terms:
        if t.term == "fin":
            c = next(lift)
            t = _lifting_term(t.name, t.kind, t.term, c.cn_alpha, t.cn90, t.plate, c.cp, t.x90)
        terms.append(t)
    return AlphaModel(terms=tuple(terms), reference_area=model.reference_area,
                      reference_diameter=model.reference_diameter, length=model.length, mach=mach,
                      coefficients=model.coefficients, eta=model.eta, roll=model.roll, barrowman=aero)


def cp_rows(models, angles: Angles) -> list[np.ndarray]:
    """``model.cn_and_cp(angles)[1]`` of each of ``models`` (``AlphaModel``s), worked out together: those whose
    terms are of the same kinds in the same order as rows of one array, each row by the same operations, in the
    same order, as ``cn_and_cp`` on its model alone (elementwise: so to the last bit; its body terms' sums kept by
    value are the same sums from 0, ``_body_sums``). A model of another type is worked out alone. Each model's
    terms' numbers are taken once (``AlphaModel._numbers``): a sweep chunk's envelope asks them on several grids."""
    out: list = [None] * len(models)
    groups: dict = {}
    for n, m in enumerate(models):
        kinds = m._kinds if type(m) is AlphaModel else None
        if kinds is None:
            out[n] = m.cn_and_cp(angles)[1]
        else:
            groups.setdefault(kinds, []).append(n)
    shape = angles.a.shape
    for kinds, members in groups.items():
        group = [models[n] for n in members]
        table = np.array([m._numbers for m in group], dtype=float)   # (models, every term's numbers in turn)
        cn, mom = np.zeros((len(group), *shape)), np.zeros((len(group), *shape))
        at = 0
        for kind in kinds:
            term_cn, at = _rows_cn(kind, table, at, angles)
            term_cp, at = _rows_cp(kind, table, at, angles)
            cn, mom = cn + term_cn, mom + term_cn * term_cp
        lifting = cn > 0
        cp = np.where(lifting, mom / np.where(lifting, cn, 1.0), np.nan)
        if angles.any_zero:
            cp = np.where(angles.a == 0, np.array([m.cp0 for m in group])[:, None], cp)
        for n, row in zip(members, cp):
            out[n] = row
    return out


def _numbers(t: Term) -> tuple:
    """What ``_rows_cn`` and then ``_rows_cp`` take of a term (``cp_rows``), by its kind, in their order."""
    if t.term == "potential":
        cn = (0.5 * t.cn_alpha,)
    elif t.term == "crossflow":
        cn = (t.cn90,)
    elif t.k > 0:
        cn = (1.0 - t.cn90 / t.plate, t.plate, t.k, math.tanh(t.k))
    else:
        cn = (t.cn_alpha, t.cn90)
    if t.term not in ("fin", "tube"):
        return (*cn, t.x0 if t.term == "potential" else t.x90)
    return (*cn, t.x0, t.x90, t.x90 - t.x0)


def _rows_cn(kind: tuple, table: np.ndarray, at: int, angles: Angles) -> tuple[np.ndarray, int]:
    """(``Term._cn`` of terms of one ``kind`` (one each row), the same operations on columns of their numbers in
    ``table`` from column ``at`` (``_numbers``'), the column after them)."""
    a, s = angles.a, angles.s
    term, lifts = kind
    if term == "potential":
        sin_2a, cos_half = angles.potential
        cn = table[:, at:at + 1] * sin_2a * cos_half
        return (cn if angles.all_ahead else np.where(angles.ahead, cn, 0.0)), at + 1
    if term == "crossflow":
        return table[:, at:at + 1] * s * s, at + 1
    if lifts:
        unshaded, plate, k, tanh_k = (table[:, j:j + 1] for j in range(at, at + 4))
        shade = 1.0 - unshaded * s * s
        return plate * np.tanh(k * s) / tanh_k * shade, at + 4
    return table[:, at:at + 1] * s * np.abs(np.cos(a)) + table[:, at + 1:at + 2] * s * s, at + 2


def _rows_cp(kind: tuple, table: np.ndarray, at: int, angles: Angles) -> tuple[np.ndarray, int]:
    """(``Term._cp`` of terms of one ``kind`` (one each row), of their numbers in ``table`` from column ``at``: a
    column where it does not move with α (body terms), the column after them)."""
    if kind[0] not in ("fin", "tube"):
        return table[:, at:at + 1], at + 1
    travel = angles.travel
    x0, x90, span = (table[:, j:j + 1] for j in range(at, at + 3))
    x = x0 + span * travel
    if angles.all_ahead:
        return x, at + 3
    return np.where(angles.ahead, x, x90 + span * (1.0 - travel)), at + 3


def cp_vs_alpha(model: AlphaModel, alpha) -> AlphaCurve:
    """CN and CP over ``alpha`` (rad), in total and per term."""
    a = np.asarray(alpha, dtype=float)
    cn, cp = model.cn_and_cp(a)
    keys = _term_keys(model.terms)
    term_cn = {k: t.cn(a) for k, t in zip(keys, model.terms)}
    term_cp = {k: t.cp(a) for k, t in zip(keys, model.terms)}
    return AlphaCurve(alpha=a, cn=cn, cp=cp, term_cn=term_cn, term_cp=term_cp)


def _term_keys(terms) -> list[str]:
    """"name/term" per term; a second part of the same name gets " (2)", so no term hides another."""
    keys, seen = [], {}
    for t in terms:
        key = f"{t.name}/{t.term}"
        seen[key] = seen.get(key, 0) + 1
        keys.append(key if seen[key] == 1 else f"{t.name} ({seen[key]})/{t.term}")
    return keys


def high_alpha_weights_cp(model: AlphaModel) -> float:
    """The 90° CP written out as the weighted centroid of the side outline (a cross-check)."""
    num = sum(t.cn90 * t.x90 for t in model.terms)
    den = sum(t.cn90 for t in model.terms)
    return float(num / den) if den > 0 else float("nan")
