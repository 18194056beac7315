"""OpenRocket fin sets (trapezoidal, elliptical, freeform) → ``FinSet``s, with their tabs and fillets."""
from __future__ import annotations

import math

import numpy as np

from ... import limits
from ...model import FinSet, MassItem, Structure
from . import fin_root, overrides as ork_overrides
from .read import Frame, fin_section, finish, name_of

FIN_TAGS = ("trapezoidfinset", "ellipticalfinset", "freeformfinset")
# FinSet.CrossSection relative volumes (OpenRocket FinSet.java): square 1, rounded 0.99, airfoil 0.85.
CROSS_SECTION = {"square": 1.0, "rounded": 0.99, "airfoil": 0.85}
# OpenRocket TrapezoidFinSet(): this(3, 0.05, 0.05, 0.025, 0.03): count, root, tip, sweep, height.
TRAPEZOID_TIP, TRAPEZOID_SWEEP = 0.05, 0.025
ELLIPSE_POINTS = 181     # as inputs/design/fins.py, so an exported design file gives the identical planform


def fin_set(m, el, frame: Frame, in_pod: bool = False) -> None:
    """A fin set on the body, or (``in_pod``) on a pod's body, which may be a zero-radius phantom."""
    name = name_of(el)
    limits.check_count("fin_sets", len(m.out.fins) + 1, m.file, "fin sets")
    count = m.fin_count(el, 3, "fin_count")
    thickness = m.default(el, "thickness", 0.003, "FinSet's")
    if thickness <= 0:
        raise m.error(el, "thickness", "must be > 0")
    limits.check("fin_thickness", thickness, m.file, f"{el.tag} '{name}'.thickness")
    kind, points = planform(m, el)
    reach = float(np.abs(points).max())   # a sweep or a point is no length reader's: bounded here
    if reach > limits.RANGES["length"].high:
        field = "finpoints" if kind == "freeform" else "sweeplength"
        limits.check("length", reach, m.file, f"{el.tag} '{name}'.{field}")
    root = float(points[-1, 0] - points[0, 0])
    x_le = m.place(el, frame, root)
    if frame.outer is not None:
        r = frame.outer(x_le + np.array([0.0, root]))
        if not np.isclose(r[0], r[1], rtol=0, atol=1e-9):
            m.warnings.append(f"{name}: fin root on a tapering body; body radius taken at mid-root")
        if kind == "freeform":   # OpenRocket stores a freeform root that follows the body: re-measure heights
            points = _onto_surface(points, x_le, frame)
    if not (np.isclose(points[0, 1], 0.0) and np.isclose(points[-1, 1], 0.0)) or points[:, 1].max() <= 0:
        raise m.error(el, "finpoints", "the first and last points must be the root chord, on the body")
    if x_le + points[:, 0].min() < -1e-9:     # a forward sweep past the nose tip: the CP would lie ahead of it
        raise m.error(el, "sweep", "the fin reaches ahead of the nose tip")
    if kind == "freeform":
        from shapely.geometry import Polygon   # only freeform outlines can cross themselves
        if not Polygon(points).is_valid:
            raise m.error(el, "finpoints", "the fin outline crosses itself")
    density, material = m.material(el)
    cross = fin_section(m, el)
    density *= CROSS_SECTION.get(cross, 1.0)
    if cross in CROSS_SECTION and cross != "square":
        material = f"{material}, {cross} section ×{CROSS_SECTION[cross]:g}"
    r_body = float(m.partial.radius(np.array([x_le + 0.5 * root]))[0]) if m.partial is not None else 0.0
    if r_body <= 0 and not in_pod:
        m.warnings.append(f"{name}: the fin root is not on the body; fins not modelled")
        m.incomplete.append(f"the fins '{name}' are not on the body, so they are not modelled")
        return
    points, shift, inside = _exposed(m, el, name, points, r_body, frame, in_pod)
    if shift or inside is not None:
        kind = "freeform" if kind == "elliptical" else kind   # a cut ellipse is no ellipse of its root chord
        root = float(points[-1, 0] - points[0, 0])
    roll = math.radians(m.number(el, "angleoffset", m.number(el, "rotation", 0.0)))
    # degrees in the file (OpenRocket FinSetSaver), held to a design file's range: OpenRocket's own setter clamps to
    # 15° (FinSet.MAX_CANT), so more is a hand edit or a slip, and 89° (a fin broadside to the flow) read GO
    cant = math.radians(limits.check("cant", m.number(el, "cant", 0.0), m.file, m.field(el, "cant")))
    fins = FinSet(name=name, count=count, planform=tuple(map(tuple, points.tolist())), x_root_le=x_le + shift,
                  thickness=thickness, body_radius=r_body, kind=kind, roll=roll, cant=cant,
                  structure=Structure(density=density, thickness=thickness, material=material),
                  finish=finish(m, el), section=cross)
    mark = m.out.mark()
    m.out.fins.append(fins)
    _fin_extras(m, el, fins, density, root)
    if inside is not None:   # the fin inside the body: a through-the-wall fin's, mass only (as a tab is)
        area, x_mid = inside
        mass = density * thickness * area * count
        m.out.masses.append(MassItem(f"{name} inside the body", mass, x_le + x_mid, mass * root**2 / 12,
                                     origin="computed"))
    own = ork_overrides.refs_since(m, mark)
    ork_overrides.apply(m, el, x_le, own, own)


def _exposed(m, el, name: str, points: np.ndarray, r_body: float, frame: Frame, in_pod: bool):
    """(the exposed outline, how far aft its root's leading edge moved, (area, x) of one fin's part inside the body
    or None) for fins whose root stands where ``fin_root.root_radius`` puts it. A root off the body by more than a
    glue gap: fins off the body (incomplete), flown on the surface as OpenRocket flies them."""
    parent = frame.tube_radius if frame.tube_radius is not None else r_body
    at, value, method = fin_root.root_radius(m, el, parent)
    if frame.tube_radius is None and at == r_body:
        return points, 0.0, None
    if in_pod and r_body <= 0:   # a phantom pod's fins: no body to stand on or in
        m.warnings.append(f"{name}: radial offset of the fins on a pod's phantom body ignored")
        return points, 0.0, None
    from ..mesh.fins import CLEARANCE   # the mesh reader's glue gap: fins this near the body are on it
    gap = at - r_body
    where = (f"on the inner tube '{frame.name}' ({1000 * frame.tube_radius:.4g} mm radius)"
             if frame.tube_radius is not None else "on the body")
    if value or method not in fin_root.SURFACE_METHODS:
        where += f", at a radial offset of {1000 * value:g} mm, method {method}"
    if abs(gap) <= CLEARANCE:
        if value:
            m.warnings.append(f"{name}: its root stands {1000 * gap:+.2g} mm from the body's surface ({where}): "
                              "within a glue gap, fins on the surface")
        return points, 0.0, None
    if gap > 0:
        said = (f"its root stands {1000 * gap:.4g} mm off the {1000 * r_body:.4g} mm radius body's surface ({where})")
        m.warnings.append(f"{name}: {said}; flown on the surface, as OpenRocket flies a fin set (it ignores a fin "
                          "set's radial offset)")
        m.incomplete.append(f"the fins '{name}' stand {1000 * gap:.4g} mm off the body ({where}), so they are not "
                            "modelled as they are")
        return points, 0.0, None
    depth = -gap
    span = float(points[:, 1].max())
    exposed = fin_root.cut(points, depth)
    total_area, total_x = fin_root.area_and_x(points)
    if span <= depth + CLEARANCE or len(exposed) < 3 or exposed[-1, 0] <= 0:
        raise m.error(el, "height", f"the {1000 * span:.4g} mm fins stand {where} with their root "
                                    f"{1000 * depth:.4g} mm inside the body's surface: no fin is outside the body")
    shift = _first_cut_x(points, depth)
    out_area, out_x = fin_root.area_and_x(exposed)
    in_area = max(total_area - out_area, 0.0)
    in_x = (total_area * total_x - out_area * (out_x + shift)) / in_area if in_area > 0 else shift
    m.warnings.append(f"{name}: its root stands {1000 * depth:.4g} mm inside the {1000 * r_body:.4g} mm radius body's "
                      f"surface ({where}): only the fin outside the body meets the flow, so it is cut at the surface "
                      f"(span {1000 * span:.4g} → {1000 * (span - depth):.4g} mm, root chord "
                      f"{1000 * (points[-1, 0] - points[0, 0]):.4g} → {1000 * exposed[-1, 0]:.4g} mm); the part "
                      "inside counts as mass only")
    return exposed, shift, (in_area, in_x)


def _first_cut_x(points: np.ndarray, height: float) -> float:
    """x where the outline first reaches ``height`` (its leading edge there)."""
    for (x0, y0), (x1, y1) in zip(points[:-1], points[1:]):
        if y0 >= height:
            return float(x0)
        if y1 > height:
            return float(x0 + (height - y0) / (y1 - y0) * (x1 - x0))
    return float(points[-1, 0])


def _cross_section(el) -> str:
    return (el.findtext("crosssection") or "square").strip().lower()


def planform(m, el) -> tuple[str, np.ndarray]:
    """(kind, outline points from the root leading edge, span in y)."""
    if el.tag == "freeformfinset":
        pts = []
        for p in el.iterfind("finpoints/point"):
            try:
                pts.append((float(p.get("x")), float(p.get("y"))))
            except (TypeError, ValueError):
                raise m.error(el, "finpoints", f"point {p.attrib} is not two numbers") from None
        if len(pts) > 3 and pts[-1] == pts[0]:   # a drawing program's closed outline: the first point again
            pts.pop()
            m.say(f"{name_of(el)}: the fin outline ends on its first point again (a closed polygon); that last "
                  "point dropped, as OpenRocket's outlines run from the root's leading edge to its trailing edge")
        if len(pts) < 3:
            raise m.error(el, "finpoints", "a freeform fin needs at least 3 points")
        arr = np.asarray(pts)
        arr[:, 0] -= arr[0, 0]
        if arr[-1, 0] <= 0:
            raise m.error(el, "finpoints", "the points must run from the root's leading edge (first) to its trailing "
                                           "edge (last); these end at or ahead of where they start")
        if arr[:, 1].min() < -1e-9:   # as a design file's [[fins]] points: the outline dips into the body
            low = arr[int(np.argmin(arr[:, 1]))]
            raise m.error(el, "finpoints", f"a point lies inside the body, y < 0 (x = {1000 * low[0]:.4g} mm, "
                                           f"y = {1000 * low[1]:.4g} mm from the root's leading edge)")
        return "freeform", arr
    root = m.length(el, "rootchord", required=True)
    span = m.length(el, "height", required=True)
    if root <= 0 or span <= 0:
        raise m.error(el, "rootchord" if root <= 0 else "height", "must be > 0")
    if el.tag == "ellipticalfinset":
        # As inputs/design/fins.py: ellipse with the root chord as major axis.
        phi = np.linspace(0.0, math.pi, ELLIPSE_POINTS)
        pts = [(root / 2.0 * (1.0 - math.cos(p)), span * math.sin(p)) for p in phi]
        pts = [(0.0, 0.0)] + pts[1:-1] + [(root, 0.0)]
        return "elliptical", np.asarray(pts)
    # A tip or sweep left out: OpenRocket opens the file with TrapezoidFinSet()'s (a 50 mm tip, 25 mm sweep), and
    # so do we, saying so: the file is then the rocket OpenRocket shows and flies.
    tip = m.default(el, "tipchord", TRAPEZOID_TIP, "TrapezoidFinSet's tip chord")
    sweep = m.number(el, "sweeplength", None)
    if sweep is None and el.find("sweepangle") is not None:
        sweep = span * math.tan(math.radians(m.number(el, "sweepangle", 0.0)))
    if sweep is None:
        sweep = TRAPEZOID_SWEEP
        m.say(f"{name_of(el)}: no <sweeplength> or <sweepangle> in the file; OpenRocket's default "
              f"{1000 * sweep:g} mm sweep used (TrapezoidFinSet's)")
    pts = [(0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0)] if tip > 0 else \
        [(0.0, 0.0), (sweep, span), (root, 0.0)]
    return "trapezoidal", np.asarray(pts)


def _onto_surface(points: np.ndarray, x_le: float, frame: Frame) -> np.ndarray:
    """Heights above the local body surface, for a freeform fin whose root follows a nose or transition."""
    r = frame.outer(x_le + points[:, 0]) - frame.outer(np.array([x_le]))[0]
    if np.allclose(r, 0.0, atol=1e-12):
        return points
    out = points.copy()
    out[:, 1] = np.maximum(points[:, 1] - r, 0.0)
    out[0, 1] = out[-1, 1] = 0.0
    return out


def fillet_section(r: float, body_radius: float) -> float:
    """Cross-section of one concave fillet of radius ``r`` in the corner between a fin and a tube of radius
    ``body_radius`` (OpenRocket FinSet.calculateFilletCrossSection): the triangle of the tube's axis, the fillet
    arc's centre (R + r from the axis, r off the fin) and its foot on the fin, less the arc's and the tube's
    sectors in it. On a flat body (R → ∞) r²(1 − π/4); on a tube less, the tube's curve filling the corner."""
    h = r + body_radius
    outer, inner = math.acos(r / h), math.asin(r / h)
    return max(math.tan(outer) * r * r / 2 - outer * r * r / 2 - inner * body_radius**2 / 2, 0.0)


def _fin_extras(m, el, fins: FinSet, density: float, root: float) -> None:
    """Fin tabs and fillets (OpenRocket FinSet: tab volume counted with the fins; a fillet on each side of each
    fin along the root, its section ``fillet_section`` on the body at mid-root)."""
    tab_h, tab_l = m.length(el, "tabheight", 0.0), m.length(el, "tablength", 0.0)
    if tab_h > 0 and tab_l > 0:
        pos_el = el.find("tabposition")
        pos = m.number(el, "tabposition", 0.0)
        rel = (pos_el.get("relativeto", "front") if pos_el is not None else "front").lower()
        # (TabRelativePosition's names, and the AxialMethod names a newer OpenRocket writes beside them)
        centre, end = root / 2 - tab_l / 2 + pos, root - tab_l + pos
        front = {"front": pos, "top": pos, "center": centre, "middle": centre, "end": end, "bottom": end}.get(rel, pos)
        mass = density * fins.thickness * tab_h * tab_l * fins.count
        m.out.masses.append(MassItem(f"{fins.name} tabs", mass, fins.x_root_le + front + tab_l / 2,
                                     mass * tab_l**2 / 12, origin="computed"))
    fillet = m.length(el, "filletradius", 0.0)
    if fillet > 0:
        fd, _ = m.material(el, "filletmaterial")
        mass = fd * 2 * fillet_section(fillet, fins.body_radius) * root * fins.count
        m.out.masses.append(MassItem(f"{fins.name} fillets", mass, fins.x_root_le + root / 2, mass * root**2 / 12,
                                     origin="computed"))
