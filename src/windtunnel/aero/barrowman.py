"""Low-angle-of-attack normal-force slope and centre of pressure (Barrowman 1966/1967).

All CNα per radian, normalised by the reference area π d²/4 of the maximum body diameter d.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .. import geometry, kept
from ..model import BodySegment, FinSet, Pod, Rocket, blunt_front
from . import roll_search, supersonic, tube_fins

# Fin–fin interference for 5–8 fins (MIL-HDBK-762 via OpenRocket tech. doc. §3.2.2, eq. 3.51); more than
# 8 fins at one station: 0.75 (OpenRocket FinSetCalc, "assume 75 % efficiency").
FIN_INTERFERENCE = {5: 0.948, 6: 0.913, 7: 0.854, 8: 0.81}
MANY_FINS_INTERFERENCE = 0.75
OVERLAP = 0.005        # m: root chords overlapping by more than this share a station (OpenRocket FinSetCalc)
SHORT_ROOT = 0.007     # m: a shorter root chord counts only its own fins (OpenRocket FinSetCalc)


@dataclass(frozen=True)
class ComponentCP:
    name: str
    kind: str
    cn_alpha: float     # per radian
    cp: float           # from the nose tip, m
    part: object = field(default=None, compare=False, repr=False)  # the model part it is of (identity)


@dataclass(frozen=True)
class Barrowman:
    cn_alpha: float
    cp: float
    components: tuple[ComponentCP, ...]
    mach: float
    roll: float = 0.0   # extra roll angle that governs 1- and 2-fin sets (rad)


def body_component(seg: BodySegment, reference_area: float, front: bool = False) -> ComponentCP:
    """Any body of revolution (Barrowman 1967 eqs. 3-64, 3-67): CNα = 2(A1 − A0)/A_ref, X = (l·A1 − V)/(A1 − A0).
    ``front``: the rocket's foremost, its flat face counted in it (A0 = 0: ``body_components``)."""
    a0, a1 = 0.0 if front else math.pi * seg.r_fore**2, math.pi * seg.r_aft**2
    if math.isclose(a0, a1):
        return ComponentCP(seg.name, seg.kind, 0.0, seg.x0 + seg.length / 2, seg)  # a cylinder: nothing at small α
    volume = geometry.revolution(seg).volume
    x_cp = (seg.length * a1 - volume) / (a1 - a0)
    return ComponentCP(seg.name, seg.kind, 2.0 * (a1 - a0) / reference_area, seg.x0 + x_cp, seg)


def body_components(body, reference_area: float) -> list[ComponentCP]:
    """Each segment's ``body_component``, the foremost's with the flat face it starts with (model.blunt_front: a
    blunted nose, a transition forward) in it. Slender-body theory's local normal force 2α dS/dx (Barrowman 1967)
    gives a face of area A0 at the very front 2·A0/A_ref at its station; his 2(A1 − A0)/A_ref leaves A0 to the
    component ahead, and there is none. The sum is the pointed nose's form, X = (l·A1 − V)/A1 from its front: a
    CP forward of one without the face (OpenRocket's SymmetricComponentCalc leaves it out), the conservative side."""
    face = blunt_front(body) > 0
    return [body_component(s, reference_area, front=face and i == 0) for i, s in enumerate(body)]


def front_face_cn_alpha(rocket: Rocket) -> float:
    """The CNα of the flat face ``body_components`` counts at the rocket's front (0 where none), 2·A0/A_ref."""
    return 2.0 * math.pi * blunt_front(rocket.body) ** 2 / rocket.reference_area


def roll_factor(fins: FinSet, extra_roll: float = 0.0) -> float:
    """Σ sin²φ over the fins, φ measured from the pitch plane: each fin lifts as one fin alone × sin²φ, and the
    fins' lifts add (the superposition OpenRocket's FinSetCalc sums fin by fin, tech. doc. §3.2.2); for N ≥ 3
    evenly spaced fins that is N/2 at any roll (Barrowman 1967's rule). One or two fins in the plane of the flow,
    or fins unevenly spaced, lift less at some rolls than N/2: there the roll search finds the least stable one.
    """
    if not fins.lift_depends_on_roll:
        return fins.count / 2.0
    return float(np.sum(np.sin(fins.fin_angles(extra_roll)) ** 2))


def roll_factors(fins: FinSet, rolls: np.ndarray) -> np.ndarray:
    """``roll_factor`` at each of the extra ``rolls`` (the roll search)."""
    if not fins.lift_depends_on_roll:
        return np.full(len(rolls), fins.count / 2.0)
    return np.sum(np.sin(fins.fin_angles(rolls[:, None])) ** 2, axis=1)


def least_lift_roll(fins: FinSet) -> float:
    """The extra roll in [0, π) at which the fins' Σ sin²(ψ_i + θ) is least: it is N/2 − ½ Re(e^{2iθ} Σ e^{2iψ_i}),
    least at θ = −½ arg Σ e^{2iψ_i}, where it is N/2 − ½ |Σ e^{2iψ_i}| (0 for a set no roll changes)."""
    total = np.sum(np.exp(2j * fins.fin_angles()))
    return float(np.mod(-0.5 * np.angle(total), math.pi)) if abs(total) > 1e-12 else 0.0


def single_fin_cn_alpha(fins: FinSet, reference_area: float, mach: float) -> float:
    """One fin alone, subsonic to supersonic (aero/supersonic.py: Diederich's form below M 0.9, as in
    Barrowman 1967 eq. 3-5 and OpenRocket eq. 3.47; Barrowman's Busemann strip theory, both faces, from M 1.5;
    a smooth quartic between).

    ``mach`` may be an array (aero/mach_sweep.py); so may ``fin_cp``'s."""
    pf = geometry.fin_planform(fins)
    return supersonic.fin_cn_alpha(mach, pf.span, pf.area, pf.midchord_sweep_cos, reference_area, fins.planform)


def fins_at_station(fins: FinSet, all_fins) -> int:
    """The fins that interfere with ``fins``: its own and those of every set whose root chord overlaps its
    root by more than 5 mm (OpenRocket FinSetCalc.calculateInterferenceFinCount; two 4-fin sets at one
    station count as 8 fins)."""
    if all(f is fins for f in all_fins):   # no other set (its root chord, worked out from its outline, not asked)
        return fins.count
    lead, trail = fins.x_root_le, fins.x_root_le + fins.root_chord
    if trail - lead < SHORT_ROOT:
        return fins.count
    others = sum(f.count for f in all_fins if f is not fins
                 and f.x_root_le < trail - OVERLAP and f.x_root_le + f.root_chord > lead + OVERLAP)
    return fins.count + others


def fin_fin_factor(count: int) -> float:
    """Fin–fin interference for ``count`` fins at one station: 1 up to 4, the table to 8, 0.75 beyond."""
    return 1.0 if count <= 4 else FIN_INTERFERENCE.get(count, MANY_FINS_INTERFERENCE)


def interference(fins: FinSet, count: int | None = None) -> float:
    """Fin–body interference K_fb = 1 + r/(s + r) (Barrowman 1967 eq. 3-101) × the fin–fin factor for the
    ``count`` fins at its station (default: its own)."""
    r, s = fins.body_radius, fins.span
    return (1.0 + r / (s + r)) * fin_fin_factor(fins.count if count is None else count)


def fin_cp(fins: FinSet, mach: float = 0.0) -> float:
    """Along the mean aerodynamic chord: its quarter chord to M 0.5 (Barrowman 1967 eq. 3-33), moving aft
    towards mid-chord at supersonic speeds (OpenRocket tech. doc. eq. 3.51–3.52, aero/supersonic.py)."""
    pf = geometry.fin_planform(fins)
    fraction = supersonic.cp_fraction(mach, _aspect_ratio(pf))
    return fins.x_root_le + pf.mac_le + fraction * pf.mac


def lift_not_covered(rocket: Rocket, mach: float) -> str | None:
    """Why the lift of ``rocket``'s fins (``fin_lift_not_covered``) or tube fins (``tube_lift_not_covered``) is not
    covered at ``mach``, the first found, or None: no margin in flight is taken at such a Mach."""
    return fin_lift_not_covered(rocket, mach) or tube_lift_not_covered(rocket, mach)


def fin_lift_not_covered(rocket: Rocket, mach: float) -> str | None:
    """Why no fin set's supersonic lift of ``rocket`` (pods' too) is covered at ``mach`` (supersonic.lift_not_covered),
    the first found, or None."""
    if not mach > 1.0:   # (supersonic.lift_not_covered's own first test: none of them is, up to Mach 1)
        return None
    sets = list(rocket.fins) + [fins for pod in rocket.pods for fins in pod.fins]
    return next((f"'{f.name}': {why}" for f in sets
                 for why in (supersonic.lift_not_covered(mach, _aspect_ratio(geometry.fin_planform(f))),) if why),
                None)


def tube_lift_not_covered(rocket: Rocket, mach: float) -> str | None:
    """Why the tube fins' lift of ``rocket`` is not covered at ``mach``, or None: past the subsonic end (Mach 0.9) their
    slope is still Ribner's subsonic ring wing (aero/tube_fins.py), and none is here for a tube's transonic or
    supersonic flow (a shock at its mouth, its bore choking), so no margin resting on it is given."""
    if not rocket.tube_fins or not mach > supersonic.SUBSONIC_END:
        return None
    return (f"'{rocket.tube_fins[0].name}': at Mach {mach:.2f} tube fins lift by Ribner's subsonic ring-wing slope, "
            f"and no transonic or supersonic method for them is here (past Mach {supersonic.SUBSONIC_END:g})")


def edge_lift(rocket: Rocket, mach: float) -> list[tuple[FinSet, float, float]]:
    """(fin set, ``supersonic.edge_lift_ratio``, its leading edge's sweep in degrees) of each fin set of ``rocket``
    (pods' too) whose leading edge is subsonic at ``mach``, where the CNα here overstates its lift."""
    if not mach > 1.0:   # (every edge is subsonic below Mach 1, where no strip theory is taken)
        return []
    sets = list(rocket.fins) + [fins for pod in rocket.pods for fins in pod.fins]
    found = []
    for f in sets:
        p = f.points
        tip, root = p[p[:, 1] >= f.span - 1e-12], p[np.abs(p[:, 1]) <= 1e-12]
        if not len(tip) or not len(root) or not f.span > 0:
            continue
        tan_sweep = (float(tip[:, 0].min()) - float(root[:, 0].min())) / f.span   # root LE to tip LE, mean
        ratio = supersonic.edge_lift_ratio(mach, tan_sweep)
        if ratio < 1.0:
            found.append((f, ratio, math.degrees(math.atan(abs(tan_sweep)))))
    return found


def cp_edge_bound(rocket: Rocket, mach: float, cg: float) -> float | None:
    """The CP at ``mach`` with each fin set of ``edge_lift`` aft of ``cg`` lifting its linear-theory fraction (less
    lift aft of the CG: a lower bound on the margin; a canard's is left as it is, its lift lowering none); None
    where no such fin set's leading edge is subsonic there."""
    ratios = {id(f): r for f, r, _ in _edge_lift_aft(rocket, mach, cg)}
    if not ratios:
        return None
    # in the transonic blend (to Mach 1.5) only its rise toward the overstated Mach 1.5 value is in doubt: the fins
    # lift no less than at its start, Mach 0.9
    floor = {id(c.part): c.cn_alpha for c in barrowman(rocket, supersonic.SUBSONIC_END).components} \
        if mach < supersonic.SUPERSONIC_START else {}
    parts = [(max(c.cn_alpha * ratios[id(c.part)], floor.get(id(c.part), 0.0)) if id(c.part) in ratios
              else c.cn_alpha, c.cp) for c in barrowman(rocket, mach).components]
    total = sum(cn for cn, _ in parts)
    return sum(cn * x for cn, x in parts) / total if total > 0 else None


def _edge_lift_aft(rocket: Rocket, mach: float, cg: float) -> list[tuple[FinSet, float, float]]:
    """``edge_lift``'s fin sets whose CP is aft of ``cg`` (a canard's lift lowers no margin)."""
    found = edge_lift(rocket, mach)
    if not found:
        return []
    aft = {id(c.part) for c in barrowman(rocket, mach).components if c.cp > cg}
    return [e for e in found if id(e[0]) in aft]


def edge_bound_margin(rocket: Rocket, mach: float, cg: float) -> tuple[float, FinSet, float, float] | None:
    """(the margin in calibers with ``cp_edge_bound``'s CP, and the first such fin set aft of the CG, its ratio and
    sweep in degrees) at ``mach`` with the CG at ``cg``; None where no fin set aft of the CG has a subsonic leading
    edge."""
    bound = cp_edge_bound(rocket, mach, cg)
    if bound is None:
        return None
    return ((bound - cg) / rocket.reference_diameter, *_edge_lift_aft(rocket, mach, cg)[0])


def _aspect_ratio(pf) -> float:
    """2 s²/A_fin of a fin planform: the fin pair's aspect ratio, that the supersonic fin CP takes."""
    return 2.0 * pf.span**2 / pf.area


def fin_terms(fins: FinSet, reference_area: float, mach: float, station_count: int | None = None) -> tuple:
    """What a fin set's component takes that its roll does not change: (one fin's CNα, the interference
    factor for ``station_count`` fins at its station, its CP)."""
    return single_fin_cn_alpha(fins, reference_area, mach), interference(fins, station_count), fin_cp(fins, mach)


def fin_component(fins: FinSet, reference_area: float, mach: float, extra_roll: float = 0.0,
                  station_count: int | None = None, terms: tuple | None = None) -> ComponentCP:
    """The fin set at ``extra_roll``: CNα = CNα₁ × Σ sin²φ × K (``terms``: its ``fin_terms``, when known)."""
    one, k, cp = terms or fin_terms(fins, reference_area, mach, station_count)
    return ComponentCP(fins.name, "fins", one * roll_factor(fins, extra_roll) * k, cp, fins)


def pod_body_components(rocket: Rocket, reference_area: float) -> list[ComponentCP]:
    """Each pod's nose, tubes and tail as bodies of their own × the pod count (OpenRocket's
    BarrowmanCalculator sums every instance of a pod's components alike; Barrowman 1967 eqs. 3-64, 3-67)."""
    out = []
    for pod in rocket.pods:
        for seg in pod.body:
            c = body_component(seg, reference_area)
            out.append(ComponentCP(pod_part_name(pod, seg), seg.kind, c.cn_alpha * pod.count, c.cp, seg))
    return out


def pod_fin_components(rocket: Rocket, reference_area: float, mach: float, extra_roll: float = 0.0):
    """A pod's fin sets, one term per set summed over the pods: each pod's fins at their roll about the pod's
    axis plus the pod's own roll angle, with the pod's radius for the fin–body interference (OpenRocket
    FinSetCalc per instance: CNα1·sin²(θ − φ))."""
    return _pod_fins_at(_pod_fin_sets(rocket, reference_area, mach), reference_area, mach, extra_roll)


def _pod_fin_sets(rocket: Rocket, reference_area: float, mach: float) -> list[tuple]:
    """(pod, fin set, its instances on the pods, their ``fin_terms``) per pod fin set: the instances differ
    only in roll, so they share the terms."""
    return [(pod, fins, pod_instance_fins(pod, fins), fin_terms(fins, reference_area, mach))
            for pod in rocket.pods for fins in pod.fins]


def _pod_fins_at(sets: list[tuple], reference_area: float, mach: float, extra_roll: float) -> list[ComponentCP]:
    return [ComponentCP(pod_part_name(pod, fins), "fins",
                        sum(fin_component(f, reference_area, mach, extra_roll, terms=terms).cn_alpha
                            for f in instances), terms[2], fins)
            for pod, fins, instances, terms in sets]


def pod_instance_fins(pod: Pod, fins: FinSet) -> list[FinSet]:
    """The fin set as it sits on each of the pods: rolled by the pod's angle about the rocket's axis."""
    return [replace(fins, roll=fins.roll + float(a)) for a in pod.pod_angles()]


def pod_part_name(pod: Pod, part) -> str:
    """The name of a pod's part in the component lists (the mass parts carry the same)."""
    return f"{pod.name}: {part.name}"


MIN_CN_ALPHA = 1e-6   # per rad: below this (or negative) the rocket has no restoring normal force


def _total(comps: list[ComponentCP]) -> tuple[float, float]:
    total = sum(c.cn_alpha for c in comps)
    return total, (sum(c.cn_alpha * c.cp for c in comps) / total if total > MIN_CN_ALPHA else float("nan"))


def _forward_cps(bodies: list[ComponentCP], own: list[tuple], pods: list[tuple], rolls: np.ndarray) -> np.ndarray:
    """The CP at each of ``rolls`` at once, −inf where nothing gives a normal force (the worst case): ``_total``
    of ``barrowman``'s components at each roll, summed in their order."""
    fins = [(one * roll_factors(f, rolls) * k, cp) for f, (one, k, cp) in own]
    fins += [(sum(one * roll_factors(f, rolls) * k for f in instances), cp)
             for _, _, instances, (one, k, cp) in pods]
    terms = [(c.cn_alpha, c.cp) for c in bodies] + fins
    total = sum(cna for cna, _ in terms)
    moment = sum(cna * cp for cna, cp in terms)
    with np.errstate(divide="ignore", invalid="ignore"):
        cp = np.where(total > MIN_CN_ALPHA, moment / total, np.nan)
    return np.where(np.isnan(cp), -np.inf, cp)


def roll_candidates(rocket: Rocket) -> np.ndarray:
    """The rolls in [0, π] searched for the least stable one with sets whose lift changes with roll (1 or 2 fins,
    or fins unevenly spaced): a 1° grid, the rolls that put a fin of a 1- or 2-fin set in the pitch plane (the
    set's own worst, where it lifts nothing; the grid alone gave 0.13 mm of CP for a fin rolled 1.5°) and each
    unevenly spaced set's roll of least lift (``least_lift_roll``: its own worst, a smooth minimum)."""
    few = [f for f in rocket.fins if f.count < 3]
    angles = [f.fin_angles() for f in few]
    angles += [f.fin_angles(a) for p in rocket.pods for f in p.fins if f.count < 3 for a in p.pod_angles()]
    in_plane = np.mod(-np.concatenate(angles), math.pi) if angles else np.zeros(0)
    uneven = [f for f in rocket.fins if f.count >= 3 and f.lift_depends_on_roll]
    uneven += [replace(f, roll=f.roll + float(a)) for p in rocket.pods for f in p.fins
               if f.count >= 3 and f.lift_depends_on_roll for a in p.pod_angles()]
    least = np.array([least_lift_roll(f) for f in uneven])
    return roll_search.merged(np.linspace(0.0, math.pi, 181), np.concatenate([in_plane, least]))


def _worst_roll(rocket: Rocket, bodies: list[ComponentCP], own: list[tuple], pods: list[tuple]) -> float:
    """The roll that puts the CP furthest forward: the candidates, then finer between the best one's neighbours
    (with several such sets the CP's minimum is a smooth one between them)."""
    return roll_search.lowest(lambda r: _forward_cps(bodies, own, pods, r), roll_candidates(rocket), rocket.length,
                              4, 9)


def barrowman(rocket: Rocket, mach: float = 0.3, roll: float | None = None) -> Barrowman:
    """Whole rocket: CNα = Σ CNα_i, X_cp = Σ CNα_i X_i / Σ CNα_i (Barrowman 1967 eqs. 3-106, 3-107).

    With 1- or 2-fin sets, or fins unevenly spaced, the result depends on the roll angle; the roll that puts
    the CP furthest forward (the least stable) governs, taken for all fin sets together. Kept with the rocket: one
    assessment asks it at the rail exit's Mach twice (its check, and the memo flight's).
    """
    return kept.on(rocket, ("barrowman", mach, roll), lambda: _barrowman(rocket, mach, roll))


@dataclass(frozen=True)
class _AtEveryMach:
    """What Barrowman takes of a rocket that is the same at every Mach one assessment asks it at (the
    analysis's, the rail exit's, max Mach, max q), kept with the rocket."""
    reference_area: float
    bodies: tuple[ComponentCP, ...]   # the body's, the tube fins' and the pods' bodies' components
    stations: tuple[int, ...]         # the fins at each own fin set's station (``fins_at_station``)
    few: bool                         # a set of 1 or 2 fins, or unevenly spaced: the roll is searched


def _at_every_mach(rocket: Rocket) -> _AtEveryMach:
    def make():
        a_ref = rocket.reference_area
        bodies = body_components(rocket.body, a_ref)
        bodies += [ComponentCP(t.name, "tube fins", tube_fins.cn_alpha(t, a_ref), tube_fins.cp(t), t)
                   for t in rocket.tube_fins]
        few = any(f.lift_depends_on_roll for f in rocket.fins) or \
            any(f.lift_depends_on_roll for p in rocket.pods for f in p.fins)
        return _AtEveryMach(a_ref, tuple(bodies + pod_body_components(rocket, a_ref)),
                            tuple(fins_at_station(f, rocket.fins) for f in rocket.fins), few)
    return kept.on(rocket, "barrowman at every Mach", make)


def _barrowman(rocket: Rocket, mach: float, roll: float | None) -> Barrowman:
    supersonic.check_mach(mach)
    fixed = _at_every_mach(rocket)
    a_ref, bodies = fixed.reference_area, list(fixed.bodies)
    ahead = rocket.kept.get((FINS_KEPT, mach)) if roll is None and isinstance(getattr(rocket, "kept", None), dict) \
        else None
    if ahead is not None:   # its fin sets' components worked out with a sweep chunk's (keep_cps: no roll searched)
        comps = bodies + [ComponentCP(f.name, "fins", cn_alpha, cp, f) for f, (cn_alpha, cp) in zip(rocket.fins, ahead)]
        total, cp = _total(comps)
        return Barrowman(cn_alpha=total, cp=cp, components=tuple(comps), mach=mach, roll=0.0)

    # The roll changes only each fin set's Σ sin²φ: the rest is worked out once for the roll search.
    own = [(f, fin_terms(f, a_ref, mach, n)) for f, n in zip(rocket.fins, fixed.stations)]
    pods = _pod_fin_sets(rocket, a_ref, mach) if rocket.pods else []

    def at(roll: float) -> list[ComponentCP]:
        return bodies + [fin_component(f, a_ref, mach, roll, terms=terms) for f, terms in own] \
            + _pod_fins_at(pods, a_ref, mach, roll)

    if roll is None:
        roll = _worst_roll(rocket, bodies, own, pods) if fixed.few else 0.0
    comps = at(roll)
    total, cp = _total(comps)
    return Barrowman(cn_alpha=total, cp=cp, components=tuple(comps), mach=mach, roll=float(roll))


LIFTING_KINDS = ("fins", "tube fins")   # the components whose lift slope changes with Mach


def lifting_cn_alpha(rocket: Rocket, mach: float) -> float:
    """Σ CNα of the fin sets' and tube fins' components of ``barrowman(rocket, mach)``, in their order, raising where
    it raises (a Mach out of range; fins too stubby for the fin CP past Mach 0.5): worked out without its CP sums
    where no roll is searched and there are no pods (the flight's lift at its Mach grid, flight/body.py), else
    taken of it."""
    fixed = _at_every_mach(rocket)
    if fixed.few or rocket.pods:
        return sum(c.cn_alpha for c in barrowman(rocket, mach).components if c.kind in LIFTING_KINDS)
    supersonic.check_mach(mach)
    a_ref = fixed.reference_area
    tubes, fins = kept.on(rocket, "lift at every Mach", lambda: _lift_at_every_mach(rocket, fixed))
    slopes = list(tubes)
    for f, stubby, (span, area, cos_sweep), roll, k_fb in fins:   # fin_component's at roll 0 (no roll searched)
        if stubby:
            fin_cp(f, mach)   # the fin CP's refusal past Mach 0.5, as ``fin_terms`` meets it
        # (single_fin_cn_alpha's, of the planform's numbers kept)
        slopes.append(supersonic.fin_cn_alpha(mach, span, area, cos_sweep, a_ref, f.planform) * roll * k_fb)
    return sum(slopes)


def _lift_at_every_mach(rocket: Rocket, fixed: _AtEveryMach) -> tuple:
    """What ``lifting_cn_alpha`` takes of a rocket at every Mach (a flight's tables ask four): the tube fins' slopes,
    and per fin set (whether its CP is refused past Mach 0.5, its planform's span, area and mid-chord sweep's
    cosine, its roll factor at roll 0, its interference), the same numbers it worked out at each."""
    fins = []
    for f, n in zip(rocket.fins, fixed.stations):
        pf = geometry.fin_planform(f)
        fins.append((f, supersonic.cp_too_stubby(_aspect_ratio(pf)), (pf.span, pf.area, pf.midchord_sweep_cos),
                     roll_factor(f, 0.0), interference(f, n)))
    return tuple(c.cn_alpha for c in fixed.bodies if c.kind in LIFTING_KINDS), tuple(fins)


def barrowman_cp(rocket: Rocket, mach: float) -> float:
    """``barrowman(rocket, mach).cp``, as ``keep_cps`` kept it when a sweep chunk worked it out ahead."""
    found = getattr(rocket, "kept", {}).get(("barrowman cp", mach))
    return found if found is not None else barrowman(rocket, mach).cp


FINS_KEPT = "barrowman fins"   # a rocket's fin sets' (CNα, CP) at a Mach, kept by ``keep_cps``


def keep_cps(pairs) -> None:
    """``barrowman(rocket, mach).cp`` of each (rocket, mach) of ``pairs`` (a sweep chunk's rail-exit, max-Mach and
    max-q Machs), worked out together and kept with the rocket for ``barrowman_cp``: the rockets of one number of
    body components and fin sets as rows, each by ``_barrowman``'s operations in its order (elementwise: to the
    last bit; aero/supersonic.py's ``*_rows``). Only where no roll is searched, of rockets without pods, at Machs in
    the range covered (fins too stubby for the supersonic CP past Mach 0.5 raise there); the others are left to
    ``barrowman``. Each fin set's component there (its CNα and CP) is kept too (``FINS_KEPT``): ``barrowman`` at
    that Mach (the rail exit's α model asks it whole) is then only summed."""
    groups: dict = {}
    for rocket, mach in pairs:
        fixed = _chunk_terms(rocket, mach)
        if fixed is not None:
            groups.setdefault((len(fixed[0]), len(fixed[1])), []).append((rocket, mach, fixed))
    for group in groups.values():
        machs = np.array([mach for _, mach, _ in group])
        transonic = (machs > supersonic.SUBSONIC_END) & (machs < supersonic.SUPERSONIC_START)
        moving = machs > supersonic.CP_SUBSONIC_END   # the fins' CP moves aft of the quarter chord
        total = moment = np.zeros(len(group))
        for k in range(len(group[0][2][0])):   # the body's components, as summed from 0 by ``_total``
            total = total + np.array([bodies[k][0] for _, _, (bodies, _) in group])
            moment = moment + np.array([bodies[k][1] for _, _, (bodies, _) in group])
        fin_sets = []   # each fin set's (CNα, CP) of every row: its component's
        for k in range(len(group[0][2][1])):   # each fin set: one fin's CNα × Σ sin²φ × K at its CP
            sets = [fins[k] for _, _, (_, fins) in group]
            prefix, k2, area, a_ref, rf, kfb, base, mac, ar = _columns(t[:9] for t in sets)
            quartic = _where_needed(transonic, supersonic.transonic_quartic, [t[9] for t in sets])
            quintic = _where_needed(moving, supersonic.cp_quintic, [(t[8],) for t in sets])
            one = supersonic.fin_cn_alpha_rows(machs, prefix, k2, area, a_ref, quartic, [t[9][4] for t in sets])
            cp = base + supersonic.cp_fraction_rows(machs, ar, quintic) * mac
            cn_alpha = one * rf * kfb
            total, moment = total + cn_alpha, moment + cn_alpha * cp
            fin_sets.append((cn_alpha, cp))
        with np.errstate(divide="ignore", invalid="ignore"):
            cps = np.where(total > MIN_CN_ALPHA, moment / total, np.nan)
        fins = list(zip(*(zip(cn_alpha, cp) for cn_alpha, cp in fin_sets)))   # per row: each set's (CNα, CP)
        for (rocket, mach, _), cp, own in zip(group, cps, fins):
            rocket.kept[("barrowman cp", mach)] = cp
            rocket.kept[(FINS_KEPT, mach)] = own


def _columns(rows) -> tuple:
    """Rows of numbers as a tuple of column arrays."""
    return tuple(np.array(c) for c in zip(*rows))


def _where_needed(need: np.ndarray, make, args: list) -> tuple | None:
    """``make(*args[row])`` as column arrays, at the rows where ``need`` is (each worked out once for the rows of
    the same arguments: a rocket's max Mach and max q), NaN at the others (where the rows' functions do not pick
    it); None where no row needs it."""
    rows = np.flatnonzero(need).tolist()
    if not rows:
        return None
    made: dict = {}
    values = [made[a] if a in made else made.setdefault(a, make(*a)) for a in (args[row] for row in rows)]
    out = np.full((len(values[0]), len(need)), np.nan)
    out[:, rows] = np.array(values, dtype=float).T
    return tuple(out)


def _chunk_terms(rocket: Rocket, mach) -> tuple | None:
    """What ``keep_cps`` sums at ``mach`` of ``rocket``'s, kept with it: (the body's (CNα, CNα·x) per component, each
    fin set's (2π s²/A_ref, Diederich's k², A, A_ref, Σ sin²φ, K, the mean aerodynamic chord's leading edge from
    the nose, its length, 2 s²/A, ``supersonic.transonic_quartic``'s arguments, the outline last)); None where it
    leaves the rocket to ``barrowman``."""
    if type(mach) is not float or not 0 <= mach <= supersonic.MAX_MACH or rocket.pods or not rocket.fins \
            or type(getattr(rocket, "kept", None)) is not dict:
        return None

    def make():
        fixed = _at_every_mach(rocket)
        if fixed.few:
            return None
        a_ref = fixed.reference_area
        fins = []
        for f, n in zip(rocket.fins, fixed.stations):
            pf = geometry.fin_planform(f)
            # (supersonic.fin_cn_alpha's and fin_cp's operations on plain floats, in their order)
            prefix = 2.0 * math.pi * pf.span * pf.span / a_ref
            k2 = (pf.span * pf.span / (pf.area * pf.midchord_sweep_cos)) ** 2
            fins.append((prefix, k2, pf.area, a_ref, roll_factor(f, 0.0), interference(f, n),
                         f.x_root_le + pf.mac_le, pf.mac, _aspect_ratio(pf),
                         (pf.span, pf.area, pf.midchord_sweep_cos, a_ref, _hashable(f.planform))))
        return tuple((c.cn_alpha, c.cn_alpha * c.cp) for c in fixed.bodies), tuple(fins)
    fixed = kept.on(rocket, "barrowman in a chunk", make)
    if fixed is not None and mach > supersonic.CP_SUBSONIC_END \
            and any(supersonic.cp_too_stubby(fins[8]) for fins in fixed[1]):
        return None   # cp_fraction raises: barrowman says so in its place
    return fixed


def _hashable(outline):
    """A fin outline as it is, or as a tuple of tuples where it cannot be hashed (one built by hand with lists):
    ``_where_needed`` keys the transonic quartic's arguments."""
    try:
        hash(outline)
    except TypeError:
        return tuple(map(tuple, outline))
    return outline


def of_part(aero: Barrowman, part) -> ComponentCP | None:
    """The component computed for ``part`` (the same object, not one with the same name)."""
    return next((c for c in aero.components if c.part is part), None)
