"""Where a pod set stands against the rocket's body, for every input's pods (a design file's [[pod]], an .ork's pod
set), as tube_pod_overlap.py is the rule for pods in one another's place.

Barrowman's sum (aero/barrowman.py ``pod_body_components``, ``pod_fin_components``) counts a pod's nose, tail and
fins whole wherever the pod stands. Three placements make that sum no rocket's:

* a pod far off the axis (more than ``POD_REACH`` body diameters: a radial offset in millimetres written as
  metres) is no part of one airframe;
* a pod's nose or tail standing inside the body (its axis within the body tube) or fins of a pod with their roots
  inside it (an offset of 0 or 3 mm for a pod meant beside a 24 mm body) meet no air there, yet their lift is
  counted whole:
  the tester's two 10 mm pods with 15 mm fins at offset 3 mm inside the Alpha's tube read STABLE 1.69 cal, GO; so
  are fins whose span runs into the body, or into another pod, by more than ``BURIED_SHARE`` of it and deeper than
  a pylon's tip glued into it (roll = 180 on pods 25 mm out: one fin of each points at the axis, 7 of its 15 mm
  inside; less is a warning). (A
  straight tube lifts nothing anywhere: an .ork's motor mount modelled as a pod on the axis is read as it is.)
  Neither is refused (OpenRocket accepts a pod sunk in its parent, and a pod may be faired into a body); the
  exposed share of a buried fin's lift and its interference with two bodies is no model here, and counting none of
  it would as silently read another rocket: so no margin is judged (``Rocket.incomplete``), the reason said;
* a pod whose tube surrounds the rocket's axis (a ring tail) lifts, as a ring, by nothing here or in OpenRocket
  (a tube lifts only by a change of diameter, SymmetricComponentCalc): its mass and drag only, and a warning.

A pod only sunk partly into the body (its axis outside it, its fins clear) is a built shape (a pod faired in): its
nose's lift is counted whole, the part inside the body with it, and a warning says so.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import units
from .model import BodySegment, Pod, body_radius
from .sided import sided
from .tube_pod_overlap import APART

# Body diameters from the rocket's axis beyond which no pod stands (OpenRocket's example wing pods: 2.2; side
# boosters touch the core, about 1)
POD_REACH = 5.0
STATIONS = 33   # stations along a part at which the body's radius is read
SPAN_STATIONS = 200   # stations along a pod fin's span at which it is found in a body or not (0.5% of the span)
CHORD_STATIONS = 9    # stations along a fin's chord there at which that body's radius is read
# A pod fin reaching into the body (or another pod) by more than this share of its span leaves no margin to judge;
# less is a tip touching it (a pylon fin joining the pod to the body is built so), a warning. A fin's CNα (Diederich's
# form, Barrowman 1967 eq. 3-5: aero/barrowman.py single_fin_cn_alpha) grows as its span squared for a short fin and
# as its span for a long one, so 5% of the span inside carries 5–10% of that one fin's lift, of the order of what a
# pod's sum leaves out anyway (no interference between two bodies); 8 of 15 mm inside carries most of it.
BURIED_SHARE = 0.05
# A tip set no deeper into the body than its wall and a glue joint of about the fin's own thickness (a slot's depth,
# a fillet's radius: the usual fillet runs about the fin's thickness) is a pylon glued to it, a built rocket (OpenRocket
# accepts it), a warning too: a pylon spanning pod to body meets a wall at both ends, which lifts at least as a free
# fin of its whole span (the wall's image doubles its aspect ratio), so its lift counted whole is no more than it
# gives. Deeper, it passes through the body (7 of 15 mm inside, past a 0.5 mm wall and a 1.5 mm fin).


class Place(NamedTuple):
    """A finding about a pod set's place: ``incomplete`` (no margin can be judged; ``sentence`` is a reason for
    ``Rocket.incomplete``) or a warning (plausibility/body.py shows it as a ``body`` check)."""
    pod: str
    incomplete: bool
    sentence: str


def places(body: tuple[BodySegment, ...], pods, unit: str = "mm") -> list[Place]:
    """Every finding about ``pods`` beside ``body`` (the rocket's, or its stages'), lengths said in ``unit``."""
    out = []
    for j, pod in enumerate(pods):
        far = _reach(body, pod, unit)
        if far:
            out += far
            continue
        found = _inside(body, pod, unit) + _fins_into(body, pods, j, unit)
        out += found if any(p.incomplete for p in found) else found + _ring_tail(body, pod, unit) + \
            _sunk(body, pod, unit)
    return out


def reasons(body: tuple[BodySegment, ...], pods, unit: str = "mm") -> tuple[str, ...]:
    """The sentences of ``places`` that make the rocket incomplete, for ``Rocket.incomplete``."""
    return tuple(p.sentence for p in places(body, pods, unit) if p.incomplete)


def _said(x: float, unit: str, digits: int = 4) -> str:
    return f"{units.to(x, unit):.{digits}g} {unit}"


def _radius_along(body, x0: float, x1: float) -> np.ndarray:
    """The body's radius at stations within ``x0``…``x1`` (its ends ``APART`` in: a pod in line behind the tail,
    touching it, is not along the body); 0 where there is no body."""
    if not x1 - x0 > 2 * APART:
        return np.zeros(1)
    return body_radius(body, np.linspace(x0 + APART, x1 - APART, STATIONS))


def _extent(pod: Pod) -> tuple[float, float]:
    ends = [(s.x0, s.x1) for s in pod.body] + [(f.x_fore, f.x_aft) for f in pod.fins]
    return min(a for a, _ in ends), max(b for _, b in ends)


def _roots_inside(body, pod: Pod, f, unit: str) -> Place | None:
    """Fins of a pod whose roots lie inside the body (an offset of 0 or 3 mm for a pod meant beside it)."""
    d = pod.radial_offset
    chord = max(f.root_chord, 0.0)
    big = float(_radius_along(body, f.x_root_le, f.x_root_le + chord if chord > 0 else f.x_aft).max())
    if not big > 0:
        return None
    roots, tips = [], []
    for a in pod.pod_angles():
        spans = f.fin_angles(float(a))
        where = d * np.array([np.cos(a), np.sin(a)])
        for radius, kept in ((f.body_radius, roots), (f.body_radius + f.span, tips)):
            kept += np.hypot(where[0] + radius * np.cos(spans), where[1] + radius * np.sin(spans)).tolist()
    buried = sum(r < big - APART for r in roots)
    if not buried:
        return None
    whole = sum(r < big - APART and t <= big for r, t in zip(roots, tips))
    how = f"{whole} of them wholly" if whole else "their tips outside it"
    return Place(pod.name, True, (
        f"{pod.name}: the fins '{f.name}' of its pod{'s' if pod.count > 1 else ''} stand with {buried} of "
        f"their {len(roots)} roots inside the body ({_said(big, unit)} radius; {how}), where no air meets "
        f"them, yet their lift would be counted whole (pods beside the body stand "
        f"{_said(big + f.body_radius, unit)} off its axis)"))


def _reach(body, pod: Pod, unit: str) -> list[Place]:
    """A pod more than ``POD_REACH`` body diameters (the body's along the pod, else its widest) from the axis."""
    along = float(_radius_along(body, *_extent(pod)).max())
    width = 2.0 * (along if along > 0 else max(max(s.r_fore, s.r_aft) for s in body))
    if not width > 0 or pod.radial_offset <= POD_REACH * width:
        return []
    axes = "its pods' axes stand" if pod.count > 1 else "its pod's axis stands"
    return [Place(pod.name, True, f"{pod.name}: {axes} {_said(pod.radial_offset, unit)} from the rocket's axis, "
                                  f"{sided(pod.radial_offset / width, POD_REACH, 0, 'at_most')} body diameters out "
                                  f"({_said(width, unit, 3)}), so far from the body that the rocket is no longer "
                                  "one airframe (is the offset in another unit?)")]


def _inside(body, pod: Pod, unit: str) -> list[Place]:
    """A pod whose axis lies inside the body along a part of it (not a tube around the body: a ring): its lift would
    be counted whole where no air meets it (its fins: ``_fins_into``)."""
    d = pod.radial_offset
    out = []
    for s in pod.body:
        if _lifts_nothing(s):   # (an .ork's motor mount as a pod on the axis, inside the body: OpenRocket's too)
            continue
        x = np.linspace(s.x0 + APART, s.x1 - APART, STATIONS) if s.length > 2 * APART else np.array([s.x0])
        big, rp = body_radius(body, x), s.radius(x)
        inside = (d < big - APART) & (rp < d + big - APART) & (rp > 0)
        if inside.any():
            r = float(big[inside].max())
            out.append(Place(pod.name, True, (
                f"{pod.name}: its pod's '{s.name}' stands inside the body, its axis {_said(d, unit)} from the "
                f"rocket's, within the body's {_said(r, unit)} radius, where no air meets it, yet its lift would be "
                f"counted (beside the body, its offset is {_said(r + float(rp[inside].max()), unit)})")))
            break
    return out


def _fins_into(body, pods, j: int, unit: str) -> list[Place]:
    """Fins of pod set ``j`` whose roots lie inside the body, or whose span (along its direction, at each fin's roll,
    against each body's radius over the fin's chord there) runs into the body or into another pod: Barrowman's sum
    counts a fin's lift whole, as if it stood in free air, where none meets the part inside."""
    pod, out = pods[j], []
    for f in pod.fins:
        roots = _roots_inside(body, pod, f, unit)
        if roots is not None:
            out.append(roots)
            continue
        y, xs = _fin_stations(f)
        targets = [("the body", np.zeros((1, 2)), body, None)] + [
            ("another of its pods" if i == j else f"the pod '{other.name}'", _centres(other), other.body,
             i == j) for i, other in enumerate(pods) if other.body]
        for said, centres, parts, same in targets:
            big = body_radius(parts, xs).max(axis=1)   # the radius there, over the fin's chord at each station
            if not big.max() > 0:
                continue
            points = _fin_points(pod, f, y)   # (pod, fin, station, 2)
            apart = np.hypot(*(points[:, :, None] - centres[None, None, :, None]).transpose(4, 0, 1, 2, 3))
            inside = apart < big   # (pod, fin, target, station)
            if same:   # a pod's fins stand on its own body: only its neighbours' are another
                inside &= ~np.eye(pod.count, dtype=bool)[:, None, :, None]
            buried = inside.mean(axis=3).max(axis=2) * f.span   # (pod, fin): the length of span inside
            if (inside & (apart < big - APART)).any():   # (a tip on the surface only touches it)
                out.append(_buried(pod, f, said, buried, float(big[inside.any(axis=(0, 1, 2))].max()), unit,
                                   _wall(parts, f)))
    return out


def _fin_stations(f) -> tuple[np.ndarray, np.ndarray]:
    """Stations along a fin's span (the middles of ``SPAN_STATIONS`` equal parts of it, from its root) and the
    axial stations across its outline at each ((station, ``CHORD_STATIONS``), from the nose tip)."""
    y = (np.arange(SPAN_STATIONS) + 0.5) / SPAN_STATIONS * f.span
    p, q = f.points, np.roll(f.points, -1, axis=0)   # the outline's edges, closed along the root
    lo, hi = np.minimum(p[:, 1], q[:, 1]), np.maximum(p[:, 1], q[:, 1])
    across = (lo[None, :] <= y[:, None]) & (y[:, None] <= hi[None, :]) & (hi > lo)[None, :]
    t = (y[:, None] - p[None, :, 1]) / np.where(hi > lo, q[:, 1] - p[:, 1], 1.0)[None, :]
    x = p[None, :, 0] + t * (q[:, 0] - p[:, 0])[None, :]
    fore, aft = np.where(across, x, np.inf).min(axis=1), np.where(across, x, -np.inf).max(axis=1)
    fore, aft = np.where(np.isfinite(fore), fore, 0.0), np.where(np.isfinite(aft), aft, 0.0)
    inset = np.where(aft - fore > 2 * APART, APART, 0.5 * (aft - fore))   # (a chord ending on the tail touches)
    u = np.linspace(0.0, 1.0, CHORD_STATIONS)[None, :]
    return y, f.x_root_le + (fore + inset)[:, None] + u * (aft - fore - 2 * inset)[:, None]


def _centres(pod: Pod) -> np.ndarray:
    """Each pod's axis in the rocket's cross-section, (pod, 2)."""
    a = pod.pod_angles()
    return pod.radial_offset * np.stack([np.cos(a), np.sin(a)], axis=1)


def _fin_points(pod: Pod, f, y: np.ndarray) -> np.ndarray:
    """Each of ``pod``'s fins ``f`` at the span stations ``y``, in the rocket's cross-section: (pod, fin, station, 2)
    (a pod's fins roll with it: ``FinSet.fin_angles`` turned by the pod's angle, as Barrowman's sum turns them)."""
    spans = np.array([f.fin_angles(float(a)) for a in pod.pod_angles()])   # (pod, fin)
    way = np.stack([np.cos(spans), np.sin(spans)], axis=-1)[:, :, None, :]
    return _centres(pod)[:, None, None, :] + (f.body_radius + y)[None, None, :, None] * way


def _wall(parts, f) -> float:
    """The thickest wall of ``parts`` along the fin's chord (0 where they are solid)."""
    return max([s.structure.thickness or 0.0 for s in parts if s.x0 < f.x_aft and f.x_fore < s.x1], default=0.0)


def _buried(pod: Pod, f, said: str, buried: np.ndarray, radius: float, unit: str, wall: float = 0.0) -> Place:
    """The finding of fins ``f`` of ``pod`` reaching ``buried`` (pod, fin) of their span into ``said``, whose wall
    there is ``wall`` thick: incomplete past both ``BURIED_SHARE`` of the span and a pylon's glued tip."""
    deepest, n, total = float(buried.max()), int((buried > 0).sum()), buried.size
    which = f"the fins '{f.name}' of its pod{'s' if pod.count > 1 else ''}"
    glued = wall + f.thickness
    if deepest > max(BURIED_SHARE * f.span, glued):
        return Place(pod.name, True, (
            f"{pod.name}: {which} run into {said} ({n} of their {total}, up to {_said(deepest, unit, 2)} of their "
            f"{_said(f.span, unit)} span inside its {_said(radius, unit)} radius, deeper than a tip glued into it, "
            f"{_said(glued, unit, 2)}), where no air meets them, yet their lift would be counted whole (shorten "
            "their span, or turn the fins or the pods clear of it)"))
    pylon = f", within its wall and a glue joint, {_said(glued, unit, 2)}: a pylon set into it" \
        if deepest > BURIED_SHARE * f.span else ""
    return Place(pod.name, False, (
        f"{pod.name}: {which} touch {said} ({n} of their {total} reaching up to {_said(deepest, unit, 2)} of their "
        f"{_said(f.span, unit)} span into it{pylon}): their lift is counted whole, as fins standing in free air"))


def _lifts_nothing(s: BodySegment) -> bool:
    """A straight tube: Barrowman gives it no lift, in the air or inside the body (SymmetricComponentCalc too)."""
    return s.kind == "body" and s.r_fore == s.r_aft and s.table is None


def _ring_tail(body, pod: Pod, unit: str) -> list[Place]:
    """A pod tube around the rocket's axis, wider than the body there (else it is inside it): a ring tail, whose
    lift neither the CP here nor OpenRocket's has; that lift aft of the CG would move the CP aft (the margin left
    out of it is the smaller, the safe side for a rocket that is not overstable)."""
    d = pod.radial_offset
    for s in pod.body:
        if s.kind != "body":
            continue
        along = _radius_along(body, s.x0, s.x1)
        # (a ring behind the tail stands round the tail's radius, as it stands on it)
        big = float(along.max()) if along.max() > 0 else float(body_radius(body, [min(s.x0, body[-1].x1)])[0])
        r = min(s.r_fore, s.r_aft)
        if d < r and r > big:
            return [Place(pod.name, False, (
                f"{pod.name}: its pod's tube '{s.name}' stands around the rocket's axis ({_said(d, unit)} off it, "
                f"{_said(s.r_fore, unit)} radius): a ring tail's lift is not in the CP (a tube lifts there only by a "
                "change of diameter, as in OpenRocket), only its mass and drag"))]
    return []


def _sunk(body, pod: Pod, unit: str) -> list[Place]:
    """A pod whose body sinks into the rocket's (its axis outside it): a nose or tail counted whole, part in."""
    d = pod.radial_offset
    for s in pod.body:
        if _lifts_nothing(s):
            continue
        x = np.linspace(s.x0 + APART, s.x1 - APART, STATIONS) if s.length > 2 * APART else np.array([s.x0])
        big, rp = body_radius(body, x), s.radius(x)
        depth = big + rp - d
        sunk = (depth > APART) & (big > 0) & (rp < d + big)
        if sunk.any():
            return [Place(pod.name, False, (
                f"{pod.name}: its pod's '{s.name}' sinks up to {_said(float(depth[sunk].max()), unit)} into the body: "
                "its lift is counted whole, as if it stood clear of it"))]
    return []
