"""The fins on the body: a fin set on a taper or a tail cone, spanning, trailing or tipped as no built one is, a
span typed tip to tip, a wedge's mass, fins close in roll, canards ahead of the CG; tube fins crossing, on a taper,
or long enough for two readings of their lift."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .. import geometry, kept, units
from ..close_fins import close_fins
from ..mass import launch_and_burnout
from ..model import BodySegment, Rocket, TubeFinSet, body_radius_at, touching_radius
from ..stability import Thresholds
from ..tube_pod_overlap import APART
from .finding import Finding, _launch_margin, _text, written_unit
from .motor_mount import RULER_READINGS
from .thickness import FIN_BLOCK, _thin_fins


TAPER_SHARE, TAPER_STEP = 0.05, 0.02   # fins on a taper: over 5 % of the root chord, 2 % of the body radius
FIN_SPAN = 6.0    # body diameters: no model rocket's fins reach further (built: under 3; an Estes Big Bertha's 1.2)
FIN_WIDE = 3.0    # ... and from this many a design's span is warned of: the fins' width tip to tip, 2s + d, typed?
# ... and from this many it is said (info; a warning where the tip-to-tip reading flips the verdict): the bundled
# examples and OpenRocket's reference files span 0.2–2.4 diameters (a three-stage booster's 2.42), a Centuri Arrow
# 300's 2.8; LOC-IV-like 3.5 in fins on a 4 in tube typed as their 11 in width read 2.75 and GO for NO-GO
FIN_TIPWIDE = 2.5
# Fins' tips trailing the aft end by more than this many root chords, and as many body diameters: a slip of the sweep
# or the tip chord (sweep 200 for 20). Built swept fins trail it by half a root chord at most (OpenRocket's
# examples: 25 mm on a 51 mm root, over a 25 mm tube), their tips unsupported, and the first to break on landing.
FIN_BEHIND = 1.0
FIN_TRAIL = 0.5   # ... more than half of them, as no built one does (OpenRocket's default fins trail by half): warned
# m: a mesh's lengths held to those limits are its float32 vertices' and fitted outlines' (a design's tips exactly one
# root chord behind, exported, read 30.000001 mm behind on a 29.9998 mm root: a fail its design does not have)
MESH_SLACK = 1e-5
FIN_TIP = 2.0     # a tip chord over this many root chords (built: 0–1, a reverse taper a little over 1): 150 for 15?


def _fins(rocket: Rocket) -> list[Finding]:
    """The fin findings of the rocket's fins, and of each pod's against the pod's own body (its aft end, its
    tapers, its diameter: a pod's fins stand on it; a pod of fins alone, OpenRocket's phantom body, on nothing)."""
    out = []
    for f in rocket.fins:
        out += _fin_set(rocket, f, rocket.body, rocket.length, f"'{f.name}'", "")
    for pod in rocket.pods:
        aft = max((s.x1 for s in pod.body), default=rocket.length)
        for f in pod.fins:
            out += _fin_set(rocket, f, pod.body, aft, f"'{f.name}' of the pod '{pod.name}'",
                            f" of the pod '{pod.name}'" if pod.body else "", pod.count, pod)
    return out


def _close_fins(rocket: Rocket) -> list[Finding]:
    """Fins at one station much closer in roll than evenly spaced ones (close_fins.py): Barrowman's sum counts each
    plate's lift, with the fin–fin factor of as many evenly spaced fins, where plates so close lift little more than
    one. The truth lies between the sum and the reading of each close group as one fin: where the margin shown
    passes and that reading's does not, which holds is not known (``Finding.undecided``: ready incomplete)."""
    if len(rocket.fins) < 2 and all(f.offsets is None for f in rocket.fins):   # one evenly spaced set (or none)
        return []
    out = []
    for found in close_fins(rocket):
        shown, read = _launch_margin(rocket), _launch_margin_at_cg(found.reduced, rocket)
        names = _quoted(found.sets)
        gap, even = math.degrees(found.gap), 360.0 / found.count
        said = (f"; read so, the launch margin is {read:.2f} cal, not {shown:.2f}"
                if shown is not None and read is not None else "")
        out.append(Finding("fins", "warn", f"{gap:.1f}°", f"≥ {0.5 * even:.0f}° apart",
                           f"{names} put {found.count} fins at one station, two of them only {gap:.1f}° apart in roll "
                           f"({even:.0f}° evenly spaced): Barrowman's sum counts every plate's lift, with the fin–fin "
                           f"interference of {found.count} evenly spaced fins, but plates so close lift little more "
                           f"than one, and no model here says how much; the margin lies between the sum's and that "
                           f"of each close group read as one fin{said}", gap, 0.5 * even, "°", "at_least",
                           lowers=None if not said else shown - read, undecided=True))
    return out


def _canards(rocket: Rocket) -> list[Finding]:
    """Fin sets lifting ahead of the launch CG (canards) with others behind it: Barrowman's sum takes each set in
    undisturbed air (Barrowman 1966, assumption 1: potential flow, no vortices; OpenRocket's FinSetCalc alike), but
    fins ahead at an angle of attack shed a downwash onto the fins behind, which then lift less than counted: the
    margin shown is likely high, by an amount no model here gives (a warning; the verdict stands on the sum)."""
    if len({f.x_root_le for f in rocket.fins}) < 2:   # (one station: no set ahead of another)
        return []
    from ..aero.barrowman import barrowman, fin_cp
    launch = launch_and_burnout(rocket)[0]
    if not launch.mass > 0 or not math.isfinite(launch.cg) or all(fin_cp(f) > launch.cg for f in rocket.fins):
        return []   # (every set's CP behind the CG, as a sweep's variants mostly are: no whole Barrowman sum asked)
    own = {id(f) for f in rocket.fins}
    sets = [c for c in barrowman(rocket).components if id(c.part) in own and c.cn_alpha > 1e-6]   # (lifting)
    ahead, behind = [c for c in sets if c.cp < launch.cg], [c for c in sets if c.cp > launch.cg]
    if not ahead or not behind:
        return []
    share = sum(c.cn_alpha for c in ahead) / sum(c.cn_alpha for c in behind)
    return [Finding("fins", "warn", _quoted(ahead), "fins in undisturbed air",
                    f"{_quoted(ahead)} lift ahead of the CG (CP {_text(rocket, ahead[0].cp)}, the launch CG "
                    f"{_text(rocket, launch.cg)}), {share:.0%} of the lift of {_quoted(behind)} behind it: Barrowman's "
                    "sum takes each fin set in undisturbed air, but fins ahead shed a downwash onto the fins behind, "
                    "which then lift less than counted (not modelled here, nor by OpenRocket): the margin is likely "
                    "below the one shown; fly them with a margin to spare, or test the rocket's stability (a swing "
                    "test)")]


def _quoted(parts) -> str:
    """The parts' (or Barrowman components') names, quoted, joined by "and"."""
    return " and ".join(f"'{p.name}'" for p in parts)


def _launch_margin_at_cg(aero_of: Rocket, rocket: Rocket) -> float | None:
    """The launch margin in calibers of ``aero_of``'s Barrowman CP against ``rocket``'s launch CG (its parts')."""
    from ..aero.barrowman import barrowman
    aero, launch = barrowman(aero_of), launch_and_burnout(rocket)[0]
    if math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0:
        return (aero.cp - launch.cg) / rocket.reference_diameter
    return None


def _tail_cone_fins(rocket: Rocket, f, tapered: list[BodySegment], pod, label: str) -> Finding | None:
    """A design's fin set or tube-fin set given no ``position`` that the default (flush with the aft end: the
    rocket's, or its pod's for ``pod``'s fins) stands on a tail cone (``tapered``, narrowing aft): where built fins end
    at the tail cone's front, as OpenRocket places a fin set at the aft end of its own tube, the CP lies well ahead (Big
    Von Kármán's 5 cm fins, 5 of their 14 cm root on its boat tail: 1.36 cal, GO; ahead of it 0.58, NO-GO; six tube
    fins 40 of their 60 mm on a boat tail, 1.36 cal GO, ahead of it 0.10). Both readings are said, with the launch
    margin of the set moved so; where the one shown passes and that one does not, one reading is GO and the other
    NO-GO (``Finding.undecided``). None where no body tube stands ahead of the tail cone to end them on (a nose and
    one long transition, a cone-bodied rocket: ahead of it lies the nose, where none builds fins), nothing to ask."""
    cone, tubes = max(tapered, key=lambda s: s.x1), isinstance(f, TubeFinSet)
    fore, length = (f.x0, f.length) if tubes else (f.x_root_le, f.root_chord)
    x0, u = cone.x0 - length, rocket.length_unit
    body = pod.body if pod is not None else rocket.body
    ahead = [s for s in body if s.x0 < cone.x0 - 1e-9 and s.x1 > x0 + 1e-9]
    if x0 < 0.0 or not ahead or any(s.kind != "body" for s in ahead):
        return None
    said, lowers = "", None
    radius = body_radius_at(pod.body if pod is not None else rocket.body, x0 + 0.5 * length)
    if x0 >= 0.0 and radius > 0:
        cg = f.structure.cg   # (a weighed cg moves with them)
        structure = replace(f.structure, cg=None if cg is None else cg + x0 - fore)
        moved = {"x0": x0} if tubes else {"x_root_le": x0}
        if tubes and abs(f.outer_radius - touching_radius(f.body_radius, f.count)) < 1e-9:
            # the default diameter (touching the body there) is the one touching it where they are moved
            wall = f.outer_radius - f.inner_radius
            moved.update(outer_radius=touching_radius(radius, f.count), inner_radius=touching_radius(radius, f.count)
                         - wall)
        ahead = replace(f, body_radius=radius, structure=structure, **moved)
        margins = [m for m in map(_launch_margin, (rocket, _with_part(rocket, f, ahead, pod))) if m is not None]
        if len(margins) == 2:
            said, lowers = (f"; ending at the front of '{cone.name}' (position = {units.to(x0, u):.4g}) the launch "
                            f"margin is {margins[1]:.2f} cal, not {margins[0]:.2f}"), margins[0] - margins[1]
    whose, edge = "the pod's" if pod is not None else "the", "fore end" if tubes else "root's leading edge"
    return Finding("fins", "warn", f.name, "root on a cylinder",
                   f"{label} have no position, so they sit flush with {whose} aft end, "
                   f"{_text(rocket, min(length, fore + length - cone.x0))} of their {'length' if tubes else 'root'} on "
                   f"'{cone.name}', a tapering surface the model takes at one radius: give their position (their "
                   f"{edge} from the nose tip){said}", lowers=lowers, undecided=True)


def _with_part(rocket: Rocket, f, moved, pod=None) -> Rocket:
    """``rocket`` with its fin set or tube-fin set ``f`` (a fin set of ``pod``'s) replaced by ``moved``."""
    if pod is not None:
        pods = tuple(replace(p, fins=tuple(moved if g is f else g for g in p.fins)) if p is pod else p
                     for p in rocket.pods)
        return replace(rocket, pods=pods)
    if isinstance(f, TubeFinSet):
        return replace(rocket, tube_fins=tuple(moved if g is f else g for g in rocket.tube_fins))
    return replace(rocket, fins=tuple(moved if g is f else g for g in rocket.fins))


def _tip_chord(points: np.ndarray, span: float) -> float:
    """The chord across an outline's points at its ``span`` (within 1e-9 m; 0 with fewer than two there): a few
    points (a trapezoid's 4) as plain floats, many (an elliptical outline's 181) by numpy, the same numbers either
    way (four numpy calls on a trapezoid's cost more than its loop)."""
    if len(points) <= 16:
        tip = [x for x, y in points.tolist() if y >= span - 1e-9]
        return max(tip) - min(tip) if len(tip) >= 2 else 0.0
    tip = points[points[:, 1] >= span - 1e-9, 0]
    return float(tip.max() - tip.min()) if len(tip) >= 2 else 0.0


def _fin_set(rocket: Rocket, f, body: tuple[BodySegment, ...], aft: float, label: str, of: str,
             count: int = 1, pod=None) -> list[Finding]:
    """The findings of one fin set ``f`` (named ``label`` in them) on ``body``, whose aft end is ``aft`` (``of``
    says whose: "" for the rocket's; ``count``: how many of it, a pod's its pods; ``pod``: the pod it is on)."""
    out = []
    x0, x1 = f.x_root_le, f.x_root_le + f.root_chord
    under = [s for s in body if s.x0 < x1 - 1e-9 and s.x1 > x0 + 1e-9]
    tapered = [s for s in under if s.kind in ("nose", "transition") and _tapers_under(s, f, x0, x1)]
    if tapered:
        kinds = " and ".join(sorted({"the nose cone" if s.kind == "nose" else "a transition" for s in tapered}))
        tail = [s for s in tapered if s.kind == "transition" and s.r_aft < s.r_fore]   # (narrowing aft)
        mine = f in rocket.fins or pod is not None
        moved = _tail_cone_fins(rocket, f, tail, pod, label) if tail and mine and not f.placed else None
        out.append(moved or Finding("fins", "warn", f.name, "root on a cylinder",
                                    f"{label} stand on {kinds}: their root follows a tapering surface the "
                                    "model takes at one radius"))
    elif rocket.mesh is None:   # (a mesh's fitted parts: its reader says how the radius varies along the root)
        for s in under:   # on a part that barely tapers there, still not the cylinder Barrowman's fin term takes
            a, b = max(x0, s.x0), min(x1, s.x1)
            if s.kind in ("nose", "transition") and b - a >= TAPER_SHARE * f.root_chord:
                what = "the nose cone" if s.kind == "nose" else "a transition"
                out.append(Finding("fins", "warn", _text(rocket, b - a), "root on a cylinder",
                                   f"{label} run {_text(rocket, b - a)} onto {what} (from {_text(rocket, a)} to "
                                   f"{_text(rocket, b)} of their root, {_text(rocket, x0)} to {_text(rocket, x1)}): "
                                   "Barrowman's fin term takes the root on a cylindrical body"
                                   + (", and a root across the nose cone's joint would glue the nose on"
                                      if s.kind == "nose" else "")))
    if f.root_chord <= 0.0:   # an outline touching the body at one point at most: nothing to divide by
        out.append(Finding("fins", "fail", f.name, "a root chord > 0",
                           f"{label} have no root chord (their outline meets the body at one point at most): "
                           "they do not stand on the body; check the fins' outline"))
    elif f.thickness > FIN_BLOCK * f.root_chord:   # a slip of the decimal point or the unit: its mass and drag off
        out.append(Finding("fins", "warn", _text(rocket, f.thickness), f"≤ {FIN_BLOCK:.0%} of the root chord",
                           f"{label} are {_text(rocket, f.thickness)} thick on a {_text(rocket, f.root_chord)} "
                           f"root chord ({f.thickness / f.root_chord:.0%}): a block, not a fin; check the "
                           "thickness, which sets their mass and drag", f.thickness / f.root_chord, FIN_BLOCK, "",
                           "at_most"))
    film = _thin_fins(rocket, f, label, count)
    out += [film] if film else []
    reach = f.span / (2.0 * f.body_radius) if f.body_radius > 0 else 0.0
    if reach > FIN_SPAN:   # 500 for 50 mm: their lift dwarfs the body's, a margin no one could fly; a no-go,
        # as the size of a rocket none is built as is: a GO for it would judge a rocket that does not exist
        out.append(Finding("fins", "fail", _text(rocket, f.span), f"≤ {FIN_SPAN:g} body diameters",
                           f"{label} span {_text(rocket, f.span)}, {reach:.0f} diameters of the body they stand "
                           f"on: no model rocket's fins reach so far; check the span{_span_unit(rocket, f)}",
                           reach, FIN_SPAN, "", "at_most"))
    elif _may_span_tip_to_tip(rocket, reach):
        out.append(_wide_fins(rocket, f, label, reach))
    tip_chord = _tip_chord(f.points, f.span)
    if f.root_chord > 0 and tip_chord > FIN_TIP * f.root_chord + (0.0 if rocket.mesh is None else MESH_SLACK):
        # (a slip of its digits or its unit)
        out.append(Finding("fins", "warn", _text(rocket, tip_chord), f"≤ {FIN_TIP:g} root chords",
                           f"{label} are {_text(rocket, tip_chord)} long at the tip on a "
                           f"{_text(rocket, f.root_chord)} root ({tip_chord / f.root_chord:.1f} times): fins are "
                           "rarely built so; check the tip chord", tip_chord / f.root_chord, FIN_TIP, "",
                           "at_most"))
    overhang, diameter = f.x_aft - aft, 2.0 * f.body_radius
    behind = FIN_BEHIND * max(f.root_chord, diameter)
    slack = 1e-9 if rocket.mesh is None else MESH_SLACK
    if overhang > behind + slack:   # a slip of the sweep or the tip chord: the fins' lift, the CP far aft, a false GO
        out.append(Finding("fins", "fail", _text(rocket, overhang), f"≤ {_text(rocket, behind)}",
                           f"the swept tips of {label} reach {_text(rocket, overhang)} behind the aft end{of}, "
                           f"more than their {_text(rocket, f.root_chord)} root chord and the body's "
                           f"{_text(rocket, diameter)} diameter: no model rocket's fins trail so far; "
                           + ("check the sweep and the tip chord" if f.kind == "trapezoidal" else
                              "check the outline's points"), overhang, behind, "m",
                           "at_most"))
    elif overhang > FIN_TRAIL * max(f.root_chord, diameter) * (1 + 1e-9) + 1e-9:   # (OpenRocket's half: a built one)
        out.append(Finding("fins", "warn", _text(rocket, overhang), f"≤ {_text(rocket, FIN_TRAIL * behind)}",
                           f"the swept tips of {label} reach {_text(rocket, overhang)} behind the aft end{of}, "
                           f"more than half their {_text(rocket, f.root_chord)} root chord and the body's "
                           f"{_text(rocket, diameter)} diameter: built fins trail by half a root chord at most (their "
                           "tips unsupported, the first to break on landing); counted in the CP and the outline, but "
                           + ("check the sweep and the tip chord" if f.kind == "trapezoidal" else
                              "check the outline's points"), overhang, FIN_TRAIL * behind, "m", "at_most"))
    elif overhang > 1e-6:
        out.append(Finding("fins", "info", f.name, "", f"the swept tips of {label} reach "
                           f"{_text(rocket, overhang)} behind the aft end{of} (counted in the CP and the outline)"))
    return out + _wedge_mass(rocket, f, label)


def _wedge_mass(rocket: Rocket, f, label: str) -> list[Finding]:
    """A design's wedge fins (sharpened edges) whose mass is their material's: the flat plate's, as for every
    section in a design file, where the bevels cut 1 − a/c̄ of it away (a double wedge, a = c̄/2: half)."""
    if (f.section or rocket.fin_section) != "wedge" or f.structure.mass is not None or rocket.mesh is not None \
            or not f.span > 0:
        return []
    half = 0.5 * geometry.fin_planform(f).area / f.span   # the mean chord's half: drag._bevel's cap
    cut = 0.5 if f.bevel is None or f.bevel >= half else f.bevel / (2.0 * half)
    shape = "a double wedge leaves" if cut == 0.5 else "their bevels leave"
    return [Finding("fins", "info", f.name, "", f"{label} are a wedge section whose mass is taken as the flat "
                    f"plate's, where {shape} about {1.0 - cut:.0%} of it: give their weighed mass")]


def _span_unit(rocket: Rocket, f) -> str:
    """"; did you mean 57 mm (2.244 in)?" where a fin span too long for any rocket, its number read in a smaller
    ruler unit than its design file's, spans what built fins do (under FIN_WIDE body diameters): an inch file's fins
    measured with a metric ruler. "" where none does, or no design file of the user's wrote it."""
    u = written_unit(rocket)
    if u is None or rocket.mesh is not None or f.body_radius <= 0:
        return ""
    number = units.to(f.span, u)
    for v in RULER_READINGS:
        span = number * units.KINDS["length"][v]
        if v != u and span < f.span and span <= FIN_WIDE * 2.0 * f.body_radius:
            return f"; did you mean {units.plain(number, 4)} {v} ({_text(rocket, span)})?"
    return ""


def _wide_fins(rocket: Rocket, f, label: str, reach: float) -> Finding:
    """A design's fins spanning ``reach`` (FIN_TIPWIDE–FIN_SPAN) body diameters, where built ones span under 3 (from
    FIN_WIDE a warning whose other reading, flipping the verdict, leaves it undecided: ``checks._reading_flips``;
    below it, where a few built fins reach (a Centuri Arrow 300's 2.8, a minimum-diameter rocket's), said, and a
    warning where that reading's margin is under 1 cal, but never undecided: every such rocket whose fins it needs
    would be, with no way for its builder to say which span is meant): their width tip to tip (W = 2s + d) typed
    as the span, which is measured from the
    body surface, reads each fin (W − d)/2 too long and the CP far aft (the Alpha's 3.98 in read 1.56 cal, GO, for
    0.85). The margin with the span read so, for the rocket's own fins (the outline's spanwise coordinates scaled: a
    trapezoid's exactly)."""
    d = 2.0 * f.body_radius
    meant = (f.span - d) / 2.0
    said, lowers, read_so = "", None, None
    other = read_tip_to_tip(rocket, f)
    if other is not None:
        margins = [m for m in map(_launch_margin, (rocket, other)) if m is not None]
        if len(margins) == 2:
            said = f" (read so, the launch margin is {margins[1]:.2f} cal, not {margins[0]:.2f})"
            lowers, read_so = margins[0] - margins[1], margins[1]
    u = rocket.length_unit
    wide = reach >= FIN_WIDE
    warn = wide or (read_so is not None and read_so < Thresholds().stable)
    return Finding("fins", "warn" if warn else "info", _text(rocket, f.span),
                   f"< {FIN_WIDE if wide else FIN_TIPWIDE:g} body diameters",
                   f"{label} span {_text(rocket, f.span)}, {reach:.1f} diameters of the {_text(rocket, d)} body they "
                   f"stand on, where {'' if wide else 'most '}built fins span under "
                   f"{FIN_WIDE if wide else FIN_TIPWIDE:g}: the span is one fin's, measured from the "
                   "body surface to its tip; if it is the fins' width tip to tip, W, each spans (W − d)/2"
                   + (f": span = {units.to(meant, u):.4g}{said}" if meant > 0 else ""), reach,
                   FIN_WIDE if wide else FIN_TIPWIDE, "",
                   "at_most", lowers=lowers if wide else None, undecided=wide)   # (its builder knows which)


def _may_span_tip_to_tip(rocket: Rocket, reach: float) -> bool:
    """Whether a design's fin set spanning ``reach`` body diameters is said to be perhaps spanned tip to tip
    (``_wide_fins``; past FIN_SPAN it fails as no rocket's span)."""
    return FIN_TIPWIDE <= reach <= FIN_SPAN and written_unit(rocket) is not None and rocket.mesh is None


def read_tip_to_tip(rocket: Rocket, f) -> Rocket | None:
    """``rocket`` with its fin set ``f``'s span read as the fins' width tip to tip (each fin (W − d)/2: the outline's
    spanwise coordinates scaled, a trapezoid's exactly), kept with it; None where ``f`` is not its own or that
    reading spans nothing."""
    meant = (f.span - 2.0 * f.body_radius) / 2.0
    if f not in rocket.fins or not meant > 0:
        return None

    def make():
        k = meant / f.span
        narrow = replace(f, planform=tuple((x, y * k) for x, y in f.planform))
        return replace(rocket, fins=tuple(narrow if g is f else g for g in rocket.fins))
    return kept.on(rocket, ("fins read tip to tip", id(f)), make)


def tip_to_tip_readings(rocket: Rocket | None) -> list[Rocket]:
    """The rockets ``_wide_fins`` reads of ``rocket``'s (``read_tip_to_tip``; none of a failed variant's, None): a
    sweep chunk works their fins' planforms out with its variants' (flight/drag_chunk.fill)."""
    if rocket is None:
        return []
    found = [read_tip_to_tip(rocket, f) for f in rocket.fins if f.body_radius > 0
             and _may_span_tip_to_tip(rocket, f.span / (2.0 * f.body_radius))]
    return [r for r in found if r is not None]


def _tube_fins(rocket: Rocket) -> list[Finding]:
    """A tube fin set whose neighbours cross (twelve 18 mm tubes round a 24 mm body, where seven fit): no rocket is
    built so, and the sum over its tubes (Barrowman eq. 3-106) counts their shared place twice; a no-go, as fins no
    rocket has. Neighbours touching is how tube fins are built (OpenRocket's automatic diameter makes them touch)."""
    out = []
    for t in rocket.tube_fins:
        between = 2.0 * t.axis_distance * math.sin(math.pi / t.count) if t.count > 1 else math.inf
        if between < 2.0 * t.outer_radius - APART:   # neighbours' axes 2R sin(π/n) apart, nearer than a diameter
            fit = math.floor(math.pi / math.asin(min(1.0, t.outer_radius / t.axis_distance)))
            wide = _text(rocket, 2.0 * t.outer_radius)
            out.append(Finding("fins", "fail", f"{t.count} × {wide}", f"≤ {fit} tubes",
                               f"the {t.count} tubes of '{t.name}', {wide} across, cross one another round the "
                               f"{_text(rocket, 2.0 * t.body_radius)} body, where {fit} fit: no rocket is built so; "
                               "check the count and the diameter", t.count, fit, "", "at_most"))
        # tubes on a nose cone or tail cone: glued along a cylinder as built, set here at its radius at their middle
        tapered = [s for s in rocket.body if s.kind in ("nose", "transition") and s.x0 < t.x1 - 1e-9
                   and s.x1 > t.x0 + 1e-9 and _tapers_under(s, t, t.x0, t.x1)]
        tail = [s for s in tapered if s.kind == "transition" and s.r_aft < s.r_fore]   # (narrowing aft)
        if tail and not t.placed:
            out.append(_tail_cone_fins(rocket, t, tail, None, f"'{t.name}'"))
        elif tapered:
            kinds = " and ".join(sorted({"the nose cone" if s.kind == "nose" else "a transition" for s in tapered}))
            out.append(Finding("fins", "warn", t.name, "root on a cylinder",
                               f"'{t.name}' stand on {kinds}: the tubes are set at one radius of a tapering "
                               "surface, which they would not touch along their length"))
    return out


def _long_tube_fins(rocket: Rocket) -> list[Finding]:
    """Tube fins longer than 0.64 bores, read both ways (aero/tube_fins.py): Ribner's ring-wing slope, lifting-line
    theory for short rings, which the CP takes (as OpenRocket's), and slender-body theory's 4π r_i² a tube, the
    long-ring limit, which lifts less there. The truth lies between; where the margin shown passes and the slender
    reading's does not, which holds is not known (``Finding.undecided``: ready incomplete)."""
    if not rocket.tube_fins:   # (none: nothing to read, nor to import for it)
        return []
    from ..aero import tube_fins as tf
    from ..aero.barrowman import barrowman
    a_ref = rocket.reference_area
    slender = {id(t): (t, tf.slender_cn_alpha(t, a_ref)) for t in rocket.tube_fins}
    long = {k: (t, cn) for k, (t, cn) in slender.items() if cn < tf.cn_alpha(t, a_ref)}
    if not long:
        return []
    aero = barrowman(rocket)
    terms = [(long[id(c.part)][1] if id(c.part) in long else c.cn_alpha, c.cp) for c in aero.components]
    total = sum(cn for cn, _ in terms)
    if not (math.isfinite(aero.cp) and aero.cn_alpha > 0 and total > 0):
        return []
    forward = aero.cp - sum(cn * x for cn, x in terms) / total   # m: how far the slender reading's CP is ahead
    shown = _launch_margin(rocket)
    said = (f"; read so, the CP is {_text(rocket, forward)} further forward and the launch margin is "
            f"{shown - forward / rocket.reference_diameter:.2f} cal, not {shown:.2f}") if shown is not None else ""
    sets = [t for t, _ in long.values()]
    bores = ", ".join(f"{t.length / (2.0 * t.inner_radius):.2f}" for t in sets)
    return [Finding("fins", "warn", f"{bores} bores long", "ring-wing theory",
                    f"{_quoted(sets)}: tubes {bores} bores long. Their lift is Ribner's ring-wing slope (lifting-line "
                    f"theory, for rings shorter than wide; as OpenRocket), CNα "
                    f"{sum(tf.cn_alpha(t, a_ref) for t in sets):.2f} in all; slender-body theory, the limit for long "
                    f"rings, gives {sum(cn for _, cn in long.values()):.2f} (4π r² a tube). The truth lies between, "
                    f"nearer the slender one the longer the tubes{said}",
                    lowers=forward / rocket.reference_diameter if shown is not None else None, undecided=True)]


def _tapers_under(segment: BodySegment, fins, x0: float, x1: float) -> bool:
    """Whether the tapering ``segment`` changes the surface under the fins' root (x0–x1) enough to matter: over
    at least TAPER_SHARE of the root, by at least TAPER_STEP of the body radius. A mesh's tail step a fraction
    of a millimetre under the root's end, or a "transition" that barely tapers, does not."""
    a, b = max(x0, segment.x0), min(x1, segment.x1)
    step = abs(float(segment.radius(np.array([a]))[0]) - float(segment.radius(np.array([b]))[0]))
    return b - a >= TAPER_SHARE * (x1 - x0) and step >= TAPER_STEP * fins.body_radius   # (x1 − x0: the root chord)
