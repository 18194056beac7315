"""What stands out of the body: fin sets (trapezoidal, elliptical, freeform), tube fins and pods.
"""
from __future__ import annotations

import math

import numpy as np

from ... import geometry, limits, units
from ...model import FinSet, Pod, Rocket, TubeFinSet, body_radius_at, touching_radius
from .. import kept_parts
from .body import _body
from .keys import COMPONENT_KEYS, FINISHES, FIN_KEYS, FIN_SECTIONS, SECTION_SPELLINGS
from .table import _Table, _array


SWEEP_ANGLE = 80.0   # degrees: a trapezoidal fin's sweep angle below it (tan 80° puts the tip 5.7 spans aft)


ELLIPSE_POINTS = 181  # planform vertices for an elliptical fin (area error < 0.01 %)
# (1 − cos φ, sin φ) of the ellipse's vertices between its root's ends, worked out once (by math's cos and sin)
_ELLIPSE = np.array([(1.0 - math.cos(p), math.sin(p)) for p in np.linspace(0.0, math.pi, ELLIPSE_POINTS)[1:-1]]).T


def _fins(t: _Table, rocket: Rocket, pod_aft: float | None = None, rocket_length: float | None = None,
          phantom_ok: bool = False) -> FinSet:
    """A fin set on ``rocket``'s body; for a pod, ``rocket`` is the pod's body (whose aft end ``pod_aft`` is the
    default position's reference) inside a rocket of ``rocket_length``; a pod with no body of its own
    (``phantom_ok``) carries fins with no body around their root."""
    kind = t.kind("fins", ["trapezoidal", "elliptical", "freeform"])
    raw_count, fin_count = t.data.get("count"), limits.RANGES["fin_count"]
    count = _whole(raw_count)
    if count is None or not fin_count.low <= count <= fin_count.high:
        raise t.error("count", f"must be a whole number of fins from {fin_count.low:g} to {fin_count.high:g} "
                               f"(got {raw_count!r})")
    if kind == "freeform":   # the points kept by their value: a sweep of another field reads the same ones
        planform = kept_parts.part(_freeform_points, _Table({"points": t.data["points"]} if "points" in t.data
                                                            else {}, t.where, t.file, {"points"}, t.length_unit,
                                                            t.mass_unit))
    else:
        root = t.length("root_chord", required=True, positive=True)
        span = t.length("span", required=True, positive=True)
        if kind == "trapezoidal":
            tip = t.length("tip_chord", required=True, nonnegative=True)
            sweep = _sweep(t, span)
            planform = ((0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0))
            if tip == 0:
                planform = ((0.0, 0.0), (sweep, span), (root, 0.0))
        else:
            # Ellipse with the root chord as major axis: x_le(y) = c_r/2 (1 − sqrt(1 − (y/s)²)).
            # (each product an IEEE one, numpy's as Python's; an outline of many points: its hash and array kept)
            points = np.zeros((ELLIPSE_POINTS, 2))   # the root chord exactly on y = 0
            points[1:-1, 0], points[1:-1, 1], points[-1, 0] = root / 2.0 * _ELLIPSE[0], span * _ELLIPSE[1], root
            planform = geometry.Outline.of_points(points)
    thickness = t.length("thickness", required=True, positive=True)
    # The root's trailing edge: the aftmost point on y = 0 (np.isclose(y, 0) written out), as numpy's max gave it;
    # an ellipse's is its root chord (every point's x, c_r/2 (1 − cos φ), is no more)
    root_te = np.float64(root if kind == "elliptical" else max(x for x, y in planform if abs(y) <= 1e-8))
    if thickness > root_te:     # a plate thicker than its own chord is not a fin (a slip of unit or digit)
        raise t.error("thickness", f"is thicker than the fin's root chord ({units.to(root_te, t.length_unit):.4g} "
                                   f"{t.length_unit})")
    if t.bare_length("thickness"):   # a number without its unit (0.125, "1/8"): it may be the slip
        from ...plausibility.thickness import fin_thickness_slip
        slip = fin_thickness_slip(units.to(thickness, t.length_unit), t.length_unit, float(root_te))
        if slip is not None:
            raise t.error("thickness", slip)
    length = rocket.length if rocket_length is None else rocket_length
    x_le = t.length("position", default=(length if pod_aft is None else pod_aft) - root_te, nonnegative=True)
    # The root must lie on the body; a swept tip may reach behind the tail (the Aerobee 350, many sport
    # rockets): plausibility.review notes it.
    overhang = x_le + root_te - length
    if overhang > 1e-9:
        raise t.error("position", f"the fin root reaches {units.to(overhang, t.length_unit):.4g} "
                                  f"{t.length_unit} behind the rocket's aft end")
    if x_le < -1e-9:   # flush with the aft end by default: a root longer than the rocket starts ahead of the tip
        u, where = t.length_unit, "rocket" if pod_aft is None else "length to its pod's aft end"
        # (a root in a smaller ruler unit than the file's, mm in an inch file, that fits the rocket: that slip named)
        fits = [v for v in ("mm", "cm", "in") if units.LENGTH[v] < units.LENGTH[u] and t.bare_length("root_chord")
                and units.to(root_te, u) * units.LENGTH[v] < x_le + root_te]
        meant = f"; did you mean {units.plain(units.to(root_te, u), 4)} {fits[0]}?" if fits else ""
        raise t.error("root_chord" if t.has("root_chord") else "points",
                      f"the {units.to(root_te, u):.4g} {u} root is longer than the {units.to(x_le + root_te, u):.4g} "
                      f"{u} {where} (a fin sits flush with the aft end unless its position says): it reaches ahead "
                      f"of the nose tip{meant}")
    fore = 0.0 if kind == "elliptical" else min(x for x, _ in planform)   # (an ellipse's x are ≥ 0)
    if x_le + fore < -1e-9:   # a forward sweep past the nose tip: the CP would lie ahead of it
        raise t.error("sweep", "the fin reaches ahead of the nose tip")
    root_mid = x_le + 0.5 * root_te
    body_radius = body_radius_at(rocket.body, root_mid)
    if body_radius <= 0 and not phantom_ok:
        raise t.error("position", _off_body(t, rocket.body, x_le, root_te, "the fin root"))
    aft = root_te if kind == "elliptical" else max(x for x, _ in planform)   # (a swept tip may pass the root's end)
    structure = t.structure(solid_default=True, extent=(x_le + fore, x_le + aft))
    section = t.text("fin_section", choices=FIN_SECTIONS, spellings=SECTION_SPELLINGS)
    return FinSet(name=t.text("name", f"{count} {kind} fin{'s' if count != 1 else ''}"), count=count, planform=planform,
                  x_root_le=x_le, thickness=thickness, body_radius=body_radius, kind=kind,
                  roll=t.angle("roll"), cant=t.angle("cant", "cant"), structure=structure,
                  finish=t.text("finish", choices=FINISHES), section=section,
                  bevel=_bevel(t, section, root_te), placed=t.has("position"))


def _off_body(t: _Table, body, x0: float, length: float, what: str) -> str:
    """Why a part from ``x0`` (``length`` long) is not on ``body`` (a pod's own; the rocket's starts at 0), with
    where the body is and, where the position read from the pod's front end puts it there (a pod's fins measured
    from the pod's nose tip), that position."""
    u, fore, aft = t.length_unit, body[0].x0, body[-1].x1
    said = (f"{what} ({units.to(x0, u):.4g}–{units.to(x0 + length, u):.4g} {u}) is not on the body "
            f"({units.to(fore, u):.4g}–{units.to(aft, u):.4g} {u}): positions are from the rocket's nose tip")
    meant = x0 + fore
    if fore > 0 and meant + length <= aft + 1e-9 and body_radius_at(body, meant + 0.5 * length) > 0:
        said += f"; did you mean position = {round(units.to(meant, u), 4):g} (read from the pod's front end)?"
    return said


def _bevel(t: _Table, section: str | None, root: float) -> float | None:
    """A wedge section's ``bevel``: the chordwise length of each sharpened edge, a flat between them; none, a
    double wedge (diamond) thickest at mid-chord. Two bevels longer together than the root chord cannot be cut."""
    bevel = t.length("bevel", positive=True)
    if bevel is None:
        return None
    if section not in (None, "wedge"):
        raise t.error("bevel", f"a bevel is a wedge section's, and these fins' fin_section is {section}: give "
                               'fin_section = "wedge" (or leave the bevel out)')
    if bevel > root / 2 + 1e-12:
        u = t.length_unit
        raise t.error("bevel", f"the two {units.to(bevel, u):.4g} {u} bevels are longer than the "
                               f"{units.to(root, u):.4g} {u} root chord: leave the bevel out for a double wedge "
                               "(diamond), thickest at mid-chord")
    return bevel


def _whole(raw) -> int | None:
    """A count as written: 3, or 3.0 (a whole number however typed; a spreadsheet's export writes it so); None
    for anything else (3.5, "3", true)."""
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        return None
    return int(raw) if isinstance(raw, int) or raw.is_integer() else None


def _count(t: _Table, limit: str, raw) -> int:
    count = _whole(raw)
    if count is None:
        raise t.error("count", f"must be a whole number (got {raw!r})")
    return int(limits.check(limit, count, t.file, t.name("count")))


def _tube_fins(t: _Table, rocket: Rocket) -> TubeFinSet:
    """Tube fins: ``count`` tubes of ``length`` around the body, touching it; ``diameter`` defaults to the one
    that makes neighbours touch too, D = 2R sin(π/N)/(1 − sin(π/N)) for N > 2 (OpenRocket TubeFinSet, auto)."""
    count = _count(t, "tube_fin_count", t.data.get("count"))
    length = t.length("length", required=True, positive=True)
    x0 = t.length("position", default=rocket.length - length, nonnegative=True)
    if x0 + length > rocket.length + 1e-9:
        raise t.error("position", "puts the tubes behind the rocket's aft end")
    body_radius = body_radius_at(rocket.body, x0 + length / 2)
    if body_radius <= 0:
        raise t.error("position", "the tubes are not on the body")
    outer = t.length("diameter", default=2 * touching_radius(body_radius, count), positive=True) / 2
    structure = t.structure(solid_default=False, extent=(x0, x0 + length))
    wall = structure.thickness
    if wall is None:
        raise t.error("thickness", "missing: tube fins need their wall thickness")
    if wall >= outer:   # (as thick as its radius: a rod, with no bore for the air a tube fin passes)
        raise t.error("thickness", f"is {'larger than' if wall > outer else 'the whole of'} the tube's radius: a "
                                   "tube fin needs its bore")
    return TubeFinSet(name=t.text("name", f"{count} tube fins"), count=count, x0=x0, length=length,
                      outer_radius=outer, inner_radius=outer - wall, body_radius=body_radius,
                      roll=t.angle("roll"), structure=structure, finish=t.text("finish", choices=FINISHES),
                      placed=t.has("position"))


def _pod(t: _Table, table, rocket: Rocket) -> Pod:
    """A pod set: ``count`` pods ``offset`` from the axis, each its own [[pod.component]] stack from
    ``position`` (nose tip first, or none) and its [[pod.fins]]."""
    count = _count(t, "pod_count", t.data.get("count", 1))
    offset = t.length("offset", required=True, nonnegative=True)
    x0 = t.length("position", required=True, nonnegative=True)
    comps = _array(t.data, "component", t.file, t.name("component"))
    fins_raw = _array(t.data, "fins", t.file, t.name("fins"))
    limits.check_count("fin_sets", len(fins_raw), t.file, t.name("fins"))
    if not comps and not fins_raw:
        raise t.error("component", "missing: a pod needs components or fins")
    body = _body([table(c, t.name(f"component[{i}]"), COMPONENT_KEYS) for i, c in enumerate(comps)], x0, pod=True)
    own = Rocket(name="", body=tuple(body))
    aft = body[-1].x1 if body else x0
    if aft > rocket.length + 1e-9:
        raise t.error("position", "puts the pod behind the rocket's aft end")
    fins = tuple(_fins(table(f, t.name(f"fins[{i}]"), FIN_KEYS), own, aft, rocket.length, phantom_ok=not body)
                 for i, f in enumerate(fins_raw))
    return Pod(name=t.text("name", "pod"), count=count, radial_offset=offset, roll=t.angle("roll"),
               body=tuple(body), fins=fins)


def _freeform_points(t: _Table) -> tuple[tuple[float, float], ...]:
    raw = t.data.get("points")
    if not isinstance(raw, list) or len(raw) < 3:
        raise t.error("points", "a freeform fin needs at least 3 points [[x, y], …]")
    limits.check_count("components", len(raw), t.file, t.name("points"))
    points = []
    for j, p in enumerate(raw):
        if not isinstance(p, list) or len(p) != 2:
            raise t.error(f"points[{j}]", f"expected [x, y], got {p!r}")
        try:
            point = tuple(units.parse(v, "length", t.length_unit) for v in p)
        except units.UnitError as exc:
            raise t.error(f"points[{j}]", str(exc)) from None
        for v in point:
            if not math.isfinite(v):
                raise t.error(f"points[{j}]", f"must be finite numbers (got {p!r})")
            t._limit(f"points[{j}]", v, "length")
        points.append(point)
    arr = np.asarray(points)
    if not np.isclose(arr[0, 1], 0) or not np.isclose(arr[-1, 1], 0):
        raise t.error("points", "the first and last points must lie on the body (y = 0): they are the root chord")
    if arr[:, 1].min() < 0:
        raise t.error("points", "a point lies inside the body (y < 0)")
    if arr[:, 1].max() <= 0:
        raise t.error("points", "the fin has no span (all points at y = 0)")
    if not np.isclose(arr[0, 0], 0):
        backwards = np.isclose(arr[-1, 0], 0) and np.isclose(arr[-1, 1], 0)
        raise t.error("points", "run backwards (the last point is at x = 0): list them from the root leading edge "
                                "(x = 0) out to the tip and back to the root's trailing edge" if backwards else
                                "the first point is the root leading edge and must be at x = 0")
    if arr[-1, 0] <= 0:   # x is aft from the root LE: an outline drawn forward (its thickness was blamed)
        end = f"{units.to(arr[-1, 0], t.length_unit):g} {t.length_unit}"
        raise t.error("points", f"the root's trailing edge (the last point, x = {end}) lies ahead of its leading "
                                "edge: x is measured aft from the root leading edge (x = 0), so the root ends at a "
                                "positive x")
    from shapely.geometry import Polygon  # only freeform fins need the validity check
    if not Polygon(points).is_valid:
        raise t.error("points", "the outline crosses itself")
    return tuple(points)


def _sweep(t: _Table, span: float) -> float:
    """A trapezoidal fin's sweep: the length its tip's leading edge lies aft of the root's (the file's unit), or the
    leading edge's angle from the span ("35 deg", OpenRocket's sweep angle): span · tan θ."""
    raw = t.data.get("sweep")
    try:
        angle, unit = units.split(raw, "") if isinstance(raw, str) else (0.0, "")
    except units.UnitError:
        unit = ""   # (the length's own error says what is wrong with it)
    if unit and unit not in units.ANGLE and unit not in units.LENGTH:   # neither: say it may be either
        raise t.error("sweep", f"unknown unit {unit!r} in {raw!r}: a sweep is a length ({', '.join(units.LENGTH)}) "
                               f"or an angle ({', '.join(units.ANGLE)}), as \"20 mm\" or \"35 deg\"")
    if unit not in units.ANGLE:
        return t.length("sweep", default=0.0)
    angle *= units.ANGLE[unit]   # degrees ("0.6 rad": 34.4°)
    if not abs(angle) < SWEEP_ANGLE:
        raise t.error("sweep", f"{angle:g}° is not a fin's sweep angle (between −{SWEEP_ANGLE:g}° and "
                               f"{SWEEP_ANGLE:g}°, not either)")
    return span * math.tan(math.radians(angle))
