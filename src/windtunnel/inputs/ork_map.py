"""OpenRocket's component tree (the ``<rocket>`` element) → the one ``Rocket`` model.

OpenRocket stores SI units and angles in degrees. Body components (nose cone, tubes, transitions) stack
aft inside each stage; every other component is placed relative to its parent by ``axialoffset``
(top | middle | bottom | absolute | after). Parts with no aerodynamic shape in the model (inner tubes,
rings, bulkheads, couplers, engine blocks, shoulders, recovery gear, motors of later-igniting stages,
pods) become ``MassItem``s with the mass, CG and pitch inertia OpenRocket's own component formulas give
(OpenRocket 24.12 ``core/rocketcomponent``). What cannot be mapped is named in ``Rocket.warnings``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .. import mass as mass_mod
from ..errors import InputError
from ..model import BodySegment, FinSet, LaunchLug, MassItem, Motor, MotorMount, Recovery, Rocket, Structure
from . import motors

BODY_TAGS = ("nosecone", "bodytube", "transition")
FIN_TAGS = ("trapezoidfinset", "ellipticalfinset", "freeformfinset")
POD_TAGS = ("podset", "parallelstage", "boosterset")
# OpenRocket Transition.Shape names → windtunnel shapes (same profiles: OpenRocket tech. doc. §3.1).
SHAPES = {"conical": "conical", "ogive": "ogive", "ellipsoid": "ellipsoid", "power": "power",
          "parabolic": "parabolic", "haack": "haack"}
CLIPPABLE = {"ogive", "ellipsoid", "power", "parabolic", "haack"}
# FinSet.CrossSection relative volumes (OpenRocket FinSet.java): square 1, rounded 0.99, airfoil 0.85.
CROSS_SECTION = {"square": 1.0, "rounded": 0.99, "airfoil": 0.85}
PARACHUTE_CD = 0.8       # OpenRocket Parachute.DEFAULT_CD, used when the file says "auto"
STREAMER_CD = 0.3        # the design-file default for streamers (OpenRocket estimates one from the aspect ratio)
CLUSTER = {"single": 1, "double": 2, "triple": 3, "3-row": 3, "triangle": 3, "quad": 4, "4-row": 4,
           "4-ring": 4, "5-ring": 5, "6-ring": 6, "7-ring": 7, "8-ring": 8, "9-ring": 9, "3-ring": 3,
           "5-dice": 5, "6-dice": 6}
ELLIPSE_POINTS = 181     # as inputs/design.py, so an exported design file gives the identical planform


@dataclass
class _Frame:
    """A parent component as its children see it."""
    name: str
    x0: float
    length: float
    inner_radius: float          # the radius an "auto" ring or coupler inside it takes
    outer: object = None         # r(x) of the body surface, for fins on it (None: not a body of revolution)


@dataclass
class _Lists:
    segments: list = field(default_factory=list)
    fins: list = field(default_factory=list)
    lugs: list = field(default_factory=list)
    masses: list = field(default_factory=list)
    motors: list = field(default_factory=list)       # (stage index, MotorMount, mount name)
    recovery: list = field(default_factory=list)     # (stage index, Recovery, name)

    def mark(self) -> tuple[int, int, int, int]:
        return len(self.segments), len(self.fins), len(self.lugs), len(self.masses)


class Mapper:
    def __init__(self, file: str, root):
        self.file = file
        self.root = root
        self.warnings: list[str] = []
        self.out = _Lists()

    # ---- reading fields ---------------------------------------------------------------------------
    def error(self, el, tag: str, message: str) -> InputError:
        return InputError(self.file, f"{el.tag} '{el.findtext('name', '?')}'.{tag}", message)

    def number(self, el, tag: str, default: float | None = None, required: bool = False) -> float | None:
        text = el.findtext(tag)
        if text is None or not text.strip():
            if required:
                raise self.error(el, tag, "missing")
            return default
        text = text.strip()
        if text.startswith("auto"):
            text = text[4:].strip()
            if not text:
                return default
        try:
            value = float(text)
        except ValueError:
            raise self.error(el, tag, f"not a number ({text[:40]!r})") from None
        if not math.isfinite(value):
            raise self.error(el, tag, f"not a finite number ({text[:40]!r})")
        return value

    def length(self, el, tag: str, default=None, required=False) -> float | None:
        value = self.number(el, tag, default, required)
        if value is not None and value < 0:
            raise self.error(el, tag, f"must be ≥ 0 (got {value:g} m)")
        return value

    @staticmethod
    def is_auto(el, tag: str) -> bool:
        text = (el.findtext(tag) or "").strip()
        return text == "auto"

    @staticmethod
    def flag(el, tag: str, default: bool = False) -> bool:
        text = el.findtext(tag)
        return default if text is None else text.strip().lower() == "true"

    def material(self, el, tag: str = "material") -> tuple[float, str]:
        m = el.find(tag)
        if m is None:
            return 0.0, ""
        try:
            density = float(m.get("density", "0"))
        except ValueError:
            raise self.error(el, tag, f"density {m.get('density')!r} is not a number") from None
        if density < 0 or not math.isfinite(density):
            raise self.error(el, tag, f"density must be ≥ 0 (got {m.get('density')})")
        return density, (m.text or "").strip()

    def placement(self, el) -> tuple[str, float]:
        """(method, value) of ``axialoffset`` (1.5+) or ``position`` (older files)."""
        for tag, attr in (("axialoffset", "method"), ("position", "type")):
            p = el.find(tag)
            if p is not None:
                try:
                    return p.get(attr, "top").lower(), float((p.text or "0").strip())
                except ValueError:
                    raise self.error(el, tag, f"not a number ({p.text!r})") from None
        return "", 0.0

    def place(self, el, frame: _Frame, length: float) -> float:
        """Fore end of a component of ``length`` inside ``frame``, from the nose tip."""
        method, value = self.placement(el)
        if method in ("", "top"):
            return frame.x0 + value
        if method == "middle":
            return frame.x0 + (frame.length - length) / 2.0 + value
        if method == "bottom":
            return frame.x0 + frame.length - length + value
        if method == "absolute":
            return value
        if method == "after":
            return frame.x0 + frame.length + value
        raise self.error(el, "axialoffset", f"unknown method {method!r} (top, middle, bottom, absolute, after)")

    def overrides(self, el) -> tuple[float | None, float | None, bool, bool]:
        """(mass, CG from the component's fore end, mass covers subcomponents, CG covers subcomponents)."""
        mass = self.number(el, "overridemass")
        cg = self.number(el, "overridecg")
        legacy = self.flag(el, "overridesubcomponents")
        sub_mass = self.flag(el, "overridesubcomponentsmass", legacy)
        sub_cg = self.flag(el, "overridesubcomponentscg", legacy)
        if mass is not None and mass < 0:
            raise self.error(el, "overridemass", f"must be ≥ 0 (got {mass:g} kg)")
        return mass, cg, sub_mass, sub_cg

    # ---- the rocket ---------------------------------------------------------------------------------
    def build(self, stage: int | None) -> Rocket:
        rocket_el = self.root.find("rocket")
        subs = rocket_el.find("subcomponents")
        stages = [] if subs is None else [s for s in subs if s.tag == "stage"]
        if not stages:
            raise InputError(self.file, "rocket", "has no stages (an empty OpenRocket design)")
        if stage is not None and not 1 <= stage <= len(stages):
            raise InputError(self.file, "--stage", f"the design has {len(stages)} stage(s) "
                                                   f"({', '.join(s.findtext('name', '?') for s in stages)}); "
                                                   f"give 1–{len(stages)}")
        chosen = stages if stage is None else stages[:stage]
        self.config = self._motor_configuration(rocket_el)
        frames = self._body(chosen)
        if not self.out.segments:
            raise InputError(self.file, "rocket", "has no nose cone, body tube or transition")
        if self.out.segments[0].kind != "nose":
            self.warnings.append(f"the first body component '{self.out.segments[0].name}' is not a nose cone")
        self.partial = Rocket(name="", body=tuple(self.out.segments))
        for index, (st, (frame, comps)) in enumerate(zip(chosen, frames)):
            mark = self.out.mark()
            for comp, seg_index in comps:
                self._body_children(comp, seg_index, index)
            for comp in (c for c in _kids(st) if c.tag not in BODY_TAGS):
                self._child(comp, frame, index, [])
            subtree = [("seg", i) for _, i in comps] + [r for r in self._refs_since(mark) if r[0] != "seg"]
            self._apply_overrides(st, frame.x0, [], subtree)
        self._rocket_overrides(rocket_el)
        motor = self._choose_motor(len(chosen))
        recovery = self._choose_recovery()
        name = (rocket_el.findtext("name") or "OpenRocket design").strip()
        if stage is not None and stage < len(stages):
            upper = ", ".join(s.findtext("name", "?") for s in chosen)
            name = f"{name} (stage{'s' if stage > 1 else ''} 1–{stage} of {len(stages)}: {upper})" if stage > 1 \
                else f"{name} (stage 1 of {len(stages)}: {upper})"
        ref = (rocket_el.findtext("referencetype") or "maximum").strip()
        if ref not in ("maximum", ""):
            self.warnings.append(f"OpenRocket reference type '{ref}' replaced by the maximum body diameter")
        return Rocket(name=name, body=tuple(self.out.segments), fins=tuple(self.out.fins),
                      masses=tuple(m for m in self.out.masses if m.mass > 0), motor=motor, recovery=recovery,
                      lugs=tuple(self.out.lugs), source=self.file, length_unit="mm", mass_unit="g",
                      warnings=tuple(self.warnings))

    # ---- body components -----------------------------------------------------------------------------
    def _body(self, stages) -> list[tuple[_Frame, list]]:
        """Stack the nose cones, tubes and transitions of each stage; returns each stage's frame."""
        specs, stage_of = [], []
        x = 0.0
        for index, st in enumerate(stages):
            for comp in _kids(st):
                if comp.tag not in BODY_TAGS:
                    continue
                spec = self._body_spec(comp)
                method, value = self.placement(comp)
                if method in ("", "after"):
                    x0 = x + value
                elif method == "absolute":
                    x0 = value
                else:
                    self.warnings.append(f"{comp.findtext('name')}: body component placed '{method}' within its "
                                         "stage; stacked after the previous one instead")
                    x0 = x + value
                spec["x0"] = x0
                x = x0 + spec["length"]
                specs.append(spec)
                stage_of.append(index)
        _resolve_auto_radii(specs, self)
        frames: list[tuple[_Frame, list]] = []
        for index in range(len(stages)):
            mine = [i for i, s in enumerate(stage_of) if s == index]
            x0 = specs[mine[0]]["x0"] if mine else x
            x1 = specs[mine[-1]]["x0"] + specs[mine[-1]]["length"] if mine else x
            r = max((max(specs[i]["r_fore"], specs[i]["r_aft"]) for i in mine), default=0.0)
            frames.append((_Frame(stages[index].findtext("name", "stage"), x0, x1 - x0, r), []))
        for spec, index in zip(specs, stage_of):
            seg = self._segment(spec)
            self.out.segments.append(seg)
            frames[index][1].append((spec, len(self.out.segments) - 1))
        return frames

    def _body_spec(self, el, allow_zero: bool = False) -> dict:
        length = self.length(el, "length", required=True)
        if length <= 0 and not (allow_zero and length == 0):
            raise self.error(el, "length", f"must be > 0 (got {length:g} m)")
        spec = {"el": el, "tag": el.tag, "length": length, "flipped": False}
        if el.tag == "bodytube":
            r = self.length(el, "radius") if not self.is_auto(el, "radius") else None
            spec["r_fore"] = spec["r_aft"] = r
            spec["auto"] = r is None
        elif el.tag == "nosecone":
            r = self.length(el, "aftradius") if not self.is_auto(el, "aftradius") else None
            spec["flipped"] = self.flag(el, "isflipped")
            spec["r_fore"], spec["r_aft"] = (r, 0.0) if spec["flipped"] else (0.0, r)
            spec["auto"] = r is None
        else:
            rf = self.length(el, "foreradius") if not self.is_auto(el, "foreradius") else None
            ra = self.length(el, "aftradius") if not self.is_auto(el, "aftradius") else None
            spec["r_fore"], spec["r_aft"], spec["auto"] = rf, ra, rf is None or ra is None
        return spec

    def _segment(self, spec: dict) -> BodySegment:
        el = spec["el"]
        name = (el.findtext("name") or el.tag).strip()
        kind = {"bodytube": "body", "transition": "transition"}.get(el.tag, "nose")
        if kind == "nose" and spec["flipped"]:
            kind = "transition"   # a nose cone turned round is a tail cone
        shape, parameter = "conical", None
        if el.tag != "bodytube":
            shape, parameter = self._shape(el, spec)
        density, material = self.material(el)
        r_max = max(spec["r_fore"], spec["r_aft"])
        thickness_text = (el.findtext("thickness") or "").strip()
        if thickness_text == "filled" or self.flag(el, "filled"):
            thickness = None                      # a solid part
        else:
            thickness = self.length(el, "thickness", default=None)
            if thickness is not None and thickness >= r_max:
                thickness = None                  # a wall as thick as the radius is solid
            elif thickness == 0:
                self.warnings.append(f"{name}: zero wall thickness; counted as massless")
                return self._massless(spec, name, kind, shape, parameter, material)
        if density == 0:
            self.warnings.append(f"{name}: no material density in the file; counted as massless")
        structure = Structure(density=density, thickness=thickness, material=material)
        return BodySegment(kind=kind, name=name, x0=spec["x0"], length=spec["length"], r_fore=spec["r_fore"],
                           r_aft=spec["r_aft"], shape=shape, parameter=parameter, structure=structure)

    @staticmethod
    def _massless(spec, name, kind, shape, parameter, material) -> BodySegment:
        return BodySegment(kind=kind, name=name, x0=spec["x0"], length=spec["length"], r_fore=spec["r_fore"],
                           r_aft=spec["r_aft"], shape=shape, parameter=parameter,
                           structure=Structure(density=0.0, thickness=None, material=material))

    def _shape(self, el, spec) -> tuple[str, float | None]:
        name = (el.findtext("name") or el.tag).strip()
        raw = (el.findtext("shape") or "conical").strip().lower()
        if raw not in SHAPES:
            raise self.error(el, "shape", f"unknown shape {raw!r} (conical, ogive, ellipsoid, power, parabolic, haack)")
        shape = SHAPES[raw]
        p = self.number(el, "shapeparameter")
        if shape == "ogive":
            parameter = 1.0 if p is None else min(max(p, 0.0), 1.0)
        elif shape == "power":
            parameter = 0.5 if p is None else p
            if parameter <= 0:
                self.warnings.append(f"{name}: power-series parameter {parameter:g} (a blunt cylinder) "
                                     "replaced by 0.05")
                parameter = 0.05
        elif shape == "parabolic":
            parameter = 1.0 if p is None else min(max(p, 0.0), 1.0)
        elif shape == "haack":
            parameter = 0.0 if p is None else min(max(p, 0.0), 1.0 / 3.0)
        else:
            parameter = None
        if (el.tag == "transition" and shape in CLIPPABLE and self.flag(el, "shapeclipped", True)
                and min(spec["r_fore"], spec["r_aft"]) > 0):
            self.warnings.append(f"{name}: clipped {shape} transition approximated by the unclipped profile "
                                 "r = r_small + Δr·f(x/L)")
        return shape, parameter

    def _shoulders(self, spec, seg: BodySegment) -> None:
        """Nose and transition shoulders: a tube of the shoulder radius and wall, capped by a disc."""
        el = spec["el"]
        if el.tag == "bodytube":
            return
        density, _ = self.material(el)
        ends = [("aft", seg.x1, +1), ("fore", seg.x0, -1)]
        if spec["flipped"]:
            ends = [("aft", seg.x0, -1)]  # OpenRocket keeps the flipped nose's shoulder values under "aft"
        elif el.tag == "nosecone":
            ends = ends[:1]
        for which, x_joint, direction in ends:
            length = self.length(el, f"{which}shoulderlength", 0.0)
            radius = self.length(el, f"{which}shoulderradius", 0.0)
            if length <= 1e-3 or radius <= 0:   # OpenRocket ignores shoulders of 1 mm or less
                continue
            t = min(self.length(el, f"{which}shoulderthickness", radius), radius)
            inner = max(radius - t, 0.0)
            centre = x_joint + direction * length / 2.0
            parts = [_tube(density, radius, inner, length, centre)]
            if self.flag(el, f"{which}shouldercapped") and inner > 0:
                parts.append(_tube(density, inner, 0.0, t, x_joint + direction * (length - t / 2.0)))
            m, x, i = _combine(parts)
            self.out.masses.append(MassItem(f"{seg.name} shoulder", m, x, i))

    def _body_children(self, spec: dict, seg_index: int, stage_index: int) -> None:
        el = spec["el"]
        seg = self.out.segments[seg_index]
        r_max = max(seg.r_fore, seg.r_aft)
        t = seg.structure.thickness
        frame = _Frame(seg.name, seg.x0, seg.length, r_max - t if t else 0.0, outer=seg.radius)
        m0 = len(self.out.masses)
        self._shoulders(spec, seg)
        own = [("seg", seg_index)] + [("mass", i) for i in range(m0, len(self.out.masses))]
        mark = self.out.mark()
        siblings = _kids(el)
        tubes = self._inner_tube_ranges(siblings, frame)
        for comp in siblings:
            self._child(comp, frame, stage_index, tubes)
        mm = el.find("motormount")
        if mm is not None and el.tag == "bodytube":
            self._motor_mount(mm, seg.name, seg.x1, 1, stage_index)
        self._apply_overrides(el, seg.x0, own, own + self._refs_since(mark))

    # ---- everything else ---------------------------------------------------------------------------
    def _inner_tube_ranges(self, siblings, frame: _Frame) -> list[tuple[float, float, float]]:
        """(x0, x1, outer radius) of the inner tubes among siblings: an "auto" ring's inner radius fits them."""
        out = []
        for s in siblings:
            if s.tag == "innertube":
                length = self.length(s, "length", 0.0)
                x0 = self.place(s, frame, length)
                out.append((x0, x0 + length, self.length(s, "outerradius", 0.0)))
        return out

    def _child(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        tag = el.tag
        name = (el.findtext("name") or tag).strip()
        handler = {
            "innertube": self._inner_tube, "tubecoupler": self._coupler, "centeringring": self._ring,
            "bulkhead": self._ring, "engineblock": self._ring, "launchlug": self._launch_lug,
            "railbutton": self._rail_button, "masscomponent": self._mass_component,
            "parachute": self._recovery_device, "streamer": self._recovery_device, "shockcord": self._shock_cord,
            "tubefinset": self._tube_fins,
        }.get(tag)
        if tag in FIN_TAGS:
            self._fin_set(el, frame)
        elif tag in POD_TAGS:
            self._pod(el, frame)
        elif handler is not None:
            mark = self.out.mark()
            own, x0 = handler(el, frame, stage_index, tubes)
            self._apply_overrides(el, x0, own, self._refs_since(mark))
        elif tag in BODY_TAGS:
            self.warnings.append(f"{name}: a {tag} inside another component is not modelled; ignored")
        else:
            self.warnings.append(f"{name}: OpenRocket component <{tag}> is not mapped; ignored")

    def _fin_set(self, el, frame: _Frame) -> None:
        name = (el.findtext("name") or el.tag).strip()
        count = int(self.number(el, "fincount", self.number(el, "instancecount", 3)))
        if not 1 <= count <= 8:
            raise self.error(el, "fincount", f"must be 1–8 (got {count})")
        thickness = self.length(el, "thickness", required=True)
        if thickness <= 0:
            raise self.error(el, "thickness", "must be > 0")
        kind, points = self._planform(el)
        root = float(points[-1, 0] - points[0, 0])
        x_le = self.place(el, frame, root)
        if frame.outer is not None:
            r = frame.outer(x_le + np.array([0.0, root]))
            if not np.isclose(r[0], r[1], rtol=0, atol=1e-9):
                self.warnings.append(f"{name}: fin root on a tapering body; body radius taken at mid-root")
            if kind == "freeform":   # OpenRocket stores a freeform root that follows the body: re-measure heights
                points = self._onto_surface(points, x_le, frame)
        if not (np.isclose(points[0, 1], 0.0) and np.isclose(points[-1, 1], 0.0)) or points[:, 1].max() <= 0:
            raise self.error(el, "finpoints", "the first and last points must be the root chord, on the body")
        if kind == "freeform":
            from shapely.geometry import Polygon   # only freeform outlines can cross themselves
            if not Polygon(points).is_valid:
                raise self.error(el, "finpoints", "the fin outline crosses itself")
        density, material = self.material(el)
        cross = (el.findtext("crosssection") or "square").strip().lower()
        density *= CROSS_SECTION.get(cross, 1.0)
        if cross in CROSS_SECTION and cross != "square":
            material = f"{material}, {cross} section ×{CROSS_SECTION[cross]:g}"
        r_body = float(self.partial.radius(np.array([x_le + 0.5 * root]))[0])
        if r_body <= 0:
            self.warnings.append(f"{name}: the fin root is not on the body; fins not modelled")
            return
        if self.length(el, "radiusoffset", 0.0):
            self.warnings.append(f"{name}: radial offset of the fins ignored (fins on the body surface)")
        roll = math.radians(self.number(el, "angleoffset", self.number(el, "rotation", 0.0)))
        cant = math.radians(self.number(el, "cant", 0.0))
        fins = FinSet(name=name, count=count, planform=tuple(map(tuple, points.tolist())), x_root_le=x_le,
                      thickness=thickness, body_radius=r_body, kind=kind, roll=roll, cant=cant,
                      structure=Structure(density=density, thickness=thickness, material=material))
        mark = self.out.mark()
        self.out.fins.append(fins)
        self._fin_extras(el, fins, density, root)
        own = self._refs_since(mark)
        self._apply_overrides(el, x_le, own, own)

    def _planform(self, el) -> tuple[str, np.ndarray]:
        if el.tag == "freeformfinset":
            pts = []
            for p in el.iterfind("finpoints/point"):
                try:
                    pts.append((float(p.get("x")), float(p.get("y"))))
                except (TypeError, ValueError):
                    raise self.error(el, "finpoints", f"point {p.attrib} is not two numbers") from None
            if len(pts) < 3:
                raise self.error(el, "finpoints", "a freeform fin needs at least 3 points")
            arr = np.asarray(pts)
            arr[:, 0] -= arr[0, 0]
            return "freeform", arr
        root = self.length(el, "rootchord", required=True)
        span = self.length(el, "height", required=True)
        if root <= 0 or span <= 0:
            raise self.error(el, "rootchord" if root <= 0 else "height", "must be > 0")
        if el.tag == "ellipticalfinset":
            # As inputs/design.py: ellipse with the root chord as major axis.
            phi = np.linspace(0.0, math.pi, ELLIPSE_POINTS)
            pts = [(root / 2.0 * (1.0 - math.cos(p)), span * math.sin(p)) for p in phi]
            pts = [(0.0, 0.0)] + pts[1:-1] + [(root, 0.0)]
            return "elliptical", np.asarray(pts)
        tip = self.length(el, "tipchord", 0.0)
        sweep = self.number(el, "sweeplength", None)
        if sweep is None:
            sweep = span * math.tan(math.radians(self.number(el, "sweepangle", 0.0)))
        pts = [(0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0)] if tip > 0 else \
            [(0.0, 0.0), (sweep, span), (root, 0.0)]
        return "trapezoidal", np.asarray(pts)

    @staticmethod
    def _onto_surface(points: np.ndarray, x_le: float, frame: _Frame) -> np.ndarray:
        """Heights above the local body surface, for a freeform fin whose root follows a nose or transition."""
        r = frame.outer(x_le + points[:, 0]) - frame.outer(np.array([x_le]))[0]
        if np.allclose(r, 0.0, atol=1e-12):
            return points
        out = points.copy()
        out[:, 1] = np.maximum(points[:, 1] - r, 0.0)
        out[0, 1] = out[-1, 1] = 0.0
        return out

    def _fin_extras(self, el, fins: FinSet, density: float, root: float) -> None:
        """Fin tabs and fillets (OpenRocket FinSet: tab volume counted with the fins; fillet r²(1 − π/4) per side)."""
        tab_h, tab_l = self.length(el, "tabheight", 0.0), self.length(el, "tablength", 0.0)
        if tab_h > 0 and tab_l > 0:
            pos_el = el.find("tabposition")
            pos = self.number(el, "tabposition", 0.0)
            rel = (pos_el.get("relativeto", "front") if pos_el is not None else "front").lower()
            front = {"front": pos, "center": root / 2 - tab_l / 2 + pos, "end": root - tab_l + pos}.get(rel, pos)
            m = density * fins.thickness * tab_h * tab_l * fins.count
            self.out.masses.append(MassItem(f"{fins.name} tabs", m, fins.x_root_le + front + tab_l / 2,
                                            m * tab_l**2 / 12))
        fillet = self.length(el, "filletradius", 0.0)
        if fillet > 0:
            fd, _ = self.material(el, "filletmaterial")
            m = fd * 2 * fillet**2 * (1 - math.pi / 4) * root * fins.count
            self.out.masses.append(MassItem(f"{fins.name} fillets", m, fins.x_root_le + root / 2, m * root**2 / 12))

    def _inner_tube(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        name = (el.findtext("name") or "inner tube").strip()
        length = self.length(el, "length", required=True)
        ro = self.length(el, "outerradius", frame.inner_radius)
        t = self.length(el, "thickness", ro)
        ri = max(ro - t, 0.0)
        x0 = self.place(el, frame, length)
        config = (el.findtext("clusterconfiguration") or "single").strip().lower()
        count = CLUSTER.get(config) or next((int(c) for c in config if c.isdigit()), 1)
        density, _ = self.material(el)
        m, x, i = _tube(density, ro, ri, length, x0 + length / 2)
        self.out.masses.append(MassItem(name if count == 1 else f"{name} ×{count}", m * count, x, i * count))
        own = [("mass", len(self.out.masses) - 1)]
        mm = el.find("motormount")
        if mm is not None:
            self._motor_mount(mm, name, x0 + length, count, stage_index)
        sub = _Frame(name, x0, length, ri, outer=None)
        children = _kids(el)
        inner_tubes = self._inner_tube_ranges(children, sub)
        for c in children:
            self._child(c, sub, stage_index, inner_tubes)
        return own, x0

    def _coupler(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        name = (el.findtext("name") or "tube coupler").strip()
        length = self.length(el, "length", required=True)
        ro = frame.inner_radius if self.is_auto(el, "outerradius") else self.length(el, "outerradius",
                                                                                     frame.inner_radius)
        ri = max(ro - self.length(el, "thickness", ro), 0.0)
        x0 = self.place(el, frame, length)
        density, _ = self.material(el)
        self.out.masses.append(MassItem(name, *_tube(density, ro, ri, length, x0 + length / 2)))
        own = [("mass", len(self.out.masses) - 1)]
        sub = _Frame(name, x0, length, ri)
        children = _kids(el)
        inner_tubes = self._inner_tube_ranges(children, sub)
        for c in children:
            self._child(c, sub, stage_index, inner_tubes)
        return own, x0

    def _ring(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        """Centering ring, bulkhead or engine block: a ring of the parent's inner radius (OpenRocket
        RadiusRingComponent); an "auto" centering-ring hole fits the largest inner tube it overlaps."""
        name = (el.findtext("name") or el.tag).strip()
        length = self.length(el, "length", required=True)
        x0 = self.place(el, frame, length)
        ro = frame.inner_radius if self.is_auto(el, "outerradius") else self.length(el, "outerradius",
                                                                                     frame.inner_radius)
        if el.tag == "bulkhead":
            ri = 0.0
        elif el.tag == "engineblock":
            ri = max(ro - self.length(el, "thickness", ro), 0.0)
        elif self.is_auto(el, "innerradius") or el.find("innerradius") is None:
            ri = max((r for a, b, r in tubes if b >= x0 and a <= x0 + length), default=0.0)
        else:
            ri = self.length(el, "innerradius", 0.0)
        ri = min(ri, ro)
        density, _ = self.material(el)
        count = int(self.number(el, "instancecount", 1))
        sep = self.number(el, "instanceseparation", 0.0)
        m0 = len(self.out.masses)
        for k in range(max(count, 1)):
            label = name if count <= 1 else f"{name} {k + 1}"
            self.out.masses.append(MassItem(label, *_tube(density, ro, ri, length, x0 + k * sep + length / 2)))
        return [("mass", i) for i in range(m0, len(self.out.masses))], x0

    def _launch_lug(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        name = (el.findtext("name") or "launch lug").strip()
        length = self.length(el, "length", required=True)
        ro = self.length(el, "radius", required=True)
        ri = max(ro - self.length(el, "thickness", 0.0), 0.0)
        x0 = self.place(el, frame, length)
        density, material = self.material(el)
        count = int(self.number(el, "instancecount", 1))
        sep = self.number(el, "instanceseparation", 0.0)
        l0 = len(self.out.lugs)
        for k in range(max(count, 1)):
            self.out.lugs.append(LaunchLug(name if count <= 1 else f"{name} {k + 1}", x0 + k * sep, length, 2 * ro,
                                           2 * ri, Structure(density=density, material=material)))
        return [("lug", i) for i in range(l0, len(self.out.lugs))], x0

    def _rail_button(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        """A rail button (OpenRocket RailButton): base and flange discs of the outer diameter joined by a post;
        in the model a short lug whose outline is the button's footprint and height, with its real mass."""
        name = (el.findtext("name") or "rail button").strip()
        d_out = self.length(el, "outerdiameter", 0.0097)
        d_in = self.length(el, "innerdiameter", 0.008)
        height = self.length(el, "height", 0.0097)
        base, flange = self.length(el, "baseheight", 0.002), self.length(el, "flangeheight", 0.002)
        post = max(height - base - flange, 0.0)
        density, material = self.material(el)
        volume = math.pi / 4 * (d_out**2 * (base + flange) + d_in**2 * post)
        x0 = self.place(el, frame, d_out)
        count = int(self.number(el, "instancecount", 1))
        sep = self.number(el, "instanceseparation", 0.0)
        l0 = len(self.out.lugs)
        for k in range(max(count, 1)):
            x = x0 + k * sep
            self.out.lugs.append(LaunchLug(name if count <= 1 else f"{name} {k + 1}", x, d_out, height, 0.0,
                                           Structure(density=density, material=material, mass=density * volume,
                                                     cg=x + d_out / 2)))
        return [("lug", i) for i in range(l0, len(self.out.lugs))], x0

    def _packed(self, el, frame: _Frame, name: str, mass: float) -> MassItem:
        """A packed item (mass component, parachute, cord): CG at the middle of its packed length."""
        length = self.length(el, "packedlength", 0.0)
        radius = self.length(el, "packedradius", 0.0)
        x0 = self.place(el, frame, length)
        self._packed_x0 = x0
        return MassItem(name, mass, x0 + length / 2, mass * (radius**2 / 4 + length**2 / 12))

    def _mass_component(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        name = (el.findtext("name") or "mass").strip()
        self.out.masses.append(self._packed(el, frame, name, self.length(el, "mass", 0.0)))
        return [("mass", len(self.out.masses) - 1)], self._packed_x0

    def _shock_cord(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        name = (el.findtext("name") or "shock cord").strip()
        density, _ = self.material(el)   # line material, kg/m
        self.out.masses.append(self._packed(el, frame, name, density * self.length(el, "cordlength", 0.0)))
        return [("mass", len(self.out.masses) - 1)], self._packed_x0

    def _recovery_device(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        """Parachute: canopy area × surface density + lines × line density (OpenRocket Parachute)."""
        name = (el.findtext("name") or el.tag).strip()
        density, _ = self.material(el)    # surface material, kg/m²
        cd_text = (el.findtext("cd") or "auto").strip()
        if el.tag == "parachute":
            d = self.length(el, "diameter", required=True)
            line_density, _ = self.material(el, "linematerial")
            mass = density * math.pi * d * d / 4 + (self.number(el, "linecount", 0.0) *
                                                   self.length(el, "linelength", 0.0) * line_density)
            cd = PARACHUTE_CD if cd_text == "auto" else self.number(el, "cd")
            rec = Recovery(kind="parachute", diameter=d, cd=cd)
        else:
            length, width = self.length(el, "striplength", required=True), self.length(el, "stripwidth", required=True)
            mass = density * length * width
            cd = STREAMER_CD if cd_text == "auto" else self.number(el, "cd")
            rec = Recovery(kind="streamer", length=length, width=width, cd=cd)
        self.out.masses.append(self._packed(el, frame, name, mass))
        self.out.recovery.append((stage_index, rec, name))
        return [("mass", len(self.out.masses) - 1)], self._packed_x0

    def _tube_fins(self, el, frame: _Frame, stage_index: int, tubes) -> tuple[list, float]:
        """Tube fins: their mass only (tubes touching each other and the body when the radius is auto)."""
        name = (el.findtext("name") or "tube fins").strip()
        count = int(self.number(el, "fincount", self.number(el, "instancecount", 6)))
        length = self.length(el, "length", required=True)
        x0 = self.place(el, frame, length)
        r_body = float(self.partial.radius(np.array([x0 + length / 2]))[0])
        if self.is_auto(el, "radius") or el.find("radius") is None:
            s = math.sin(math.pi / count) if count > 2 else 1.0
            ro = r_body * s / (1 - s) if count > 2 and s < 1 else r_body
        else:
            ro = self.length(el, "radius", r_body)
        ri = max(ro - self.length(el, "thickness", 0.0), 0.0)
        density, _ = self.material(el)
        m, x, i = _tube(density, ro, ri, length, x0 + length / 2)
        self.out.masses.append(MassItem(name, m * count, x, i * count))
        own = [("mass", len(self.out.masses) - 1)]
        self.warnings.append(f"{name}: tube fins are not modelled aerodynamically (their lift is missing, so the CP "
                             f"is too far forward); their mass {1000 * m * count:.1f} g is counted")
        return own, x0

    def _pod(self, el, frame: _Frame) -> None:
        """Pods and side boosters: their parts' mass is counted, their aerodynamics is not modelled."""
        name = (el.findtext("name") or el.tag).strip()
        count = int(self.number(el, "instancecount", 1))
        sub = Mapper(self.file, self.root)
        sub.config = getattr(self, "config", None)
        bodies = [c for c in _kids(el) if c.tag in BODY_TAGS]
        specs = [sub._body_spec(c, allow_zero=True) for c in bodies]
        x = self.place(el, frame, sum(s["length"] for s in specs))
        for spec in specs:
            spec["x0"] = x
            x += spec["length"]
        solid = [s for s in specs if s["length"] > 0]
        _resolve_auto_radii(solid, sub)
        parts: list[mass_mod.Part] = []
        segs = {}
        for spec in solid:
            seg = sub._segment(spec)
            sub.out.segments.append(seg)
            sub._shoulders(spec, seg)
            segs[id(spec)] = seg
        sub.partial = Rocket(name="", body=tuple(sub.out.segments)) if sub.out.segments else None
        for spec in specs:
            seg = segs.get(id(spec))
            frame_s = _Frame(spec["el"].findtext("name", "pod"), spec["x0"], spec["length"], 0.0,
                             outer=seg.radius if seg else None)
            for c in _kids(spec["el"]):
                if c.tag in FIN_TAGS:
                    sub._pod_fins(c, frame_s, parts)
                elif c.tag not in POD_TAGS:
                    sub._child(c, frame_s, 0, [])
        parts += [mass_mod.body_part(s) for s in sub.out.segments]
        parts += [mass_mod.lug_part(g) for g in sub.out.lugs]
        parts += [mass_mod.Part(m.name, "mass", m.mass, m.x, m.inertia) for m in sub.out.masses]
        props = mass_mod.combine(parts)
        if props.mass > 0:
            self.out.masses.append(MassItem(f"{name} (pod{' ×' + str(count) if count > 1 else ''})",
                                            props.mass * count, props.cg, props.inertia * count))
        extra = "; its motors are ignored" if sub.out.motors else ""
        self.warnings.append(f"{name}: {el.tag} aerodynamics not modelled (its lift and drag are missing); "
                             f"mass {1000 * props.mass * count:.1f} g counted at {1000 * props.cg:.0f} mm{extra}")

    def _pod_fins(self, el, frame: _Frame, parts: list) -> None:
        """Fins inside a pod: plates of density × thickness × area (the pod body may be a zero-radius phantom)."""
        count = int(self.number(el, "fincount", 1))
        thickness = self.length(el, "thickness", 0.0)
        kind, points = self._planform(el)
        root = float(points[np.isclose(points[:, 1], 0.0)][:, 0].max())
        x_le = self.place(el, frame, root)
        density, _ = self.material(el)
        density *= CROSS_SECTION.get((el.findtext("crosssection") or "square").strip().lower(), 1.0)
        from .. import geometry
        area, cx, _, _, _ = geometry.polygon_moments(points)
        m = density * thickness * area * count
        parts.append(mass_mod.Part(el.findtext("name", "pod fins"), "fins", m, x_le + cx, 0.0))

    # ---- motors and recovery ---------------------------------------------------------------------------
    def _motor_configuration(self, rocket_el) -> str | None:
        """The default flight configuration's id (else the first); its motors are the ones analysed."""
        configs = rocket_el.findall("motorconfiguration")
        chosen = next((c for c in configs if c.get("default", "").lower() == "true"), configs[0] if configs else None)
        if chosen is None:
            return None
        off = [int(s.get("number", "0")) + 1 for s in chosen.findall("stage") if s.get("active", "true") == "false"]
        if off:
            self.warnings.append(f"OpenRocket's default configuration leaves out stage(s) {off}; windtunnel analyses "
                                 "the stages chosen with --stage (default: all)")
        return chosen.get("configid")

    def _motor_mount(self, mm, mount_name: str, mount_aft: float, count: int, stage_index: int) -> None:
        motors_el = mm.findall("motor")
        if not motors_el:
            return
        chosen = next((m for m in motors_el if m.get("configid") == self.config), None)
        if chosen is None:
            if self.config is not None and any(m.get("configid") for m in motors_el):
                return  # this mount is empty in the chosen configuration
            chosen = motors_el[0]
        designation = (chosen.findtext("designation") or "").strip()
        maker = (chosen.findtext("manufacturer") or "").strip() or None
        delay_text = (chosen.findtext("delay") or "").strip().lower()
        try:
            delay = float(delay_text)
            delay = delay if math.isfinite(delay) else None
        except ValueError:
            delay = None
        motor = self._find_motor(designation, maker, delay, mount_name)
        if motor is None:
            return
        ork_length = self.number(chosen, "length")
        if ork_length and abs(ork_length - motor.length) > 0.002:
            self.warnings.append(f"{motor.designation}: bundled motor is {1000 * motor.length:.0f} mm long, the .ork "
                                 f"says {1000 * ork_length:.0f} mm")
        if count > 1:
            motor = _clustered(motor, count)
        overhang = self.number(mm, "overhang", 0.0)
        self.out.motors.append((stage_index, MotorMount(motor=motor, x_aft=mount_aft + overhang, delay=delay),
                                mount_name))

    def _find_motor(self, designation: str, maker: str | None, delay: float | None, mount: str) -> Motor | None:
        if not designation:
            return None
        full = f"{designation}-{delay:g}" if delay is not None else designation
        try:
            return motors.find(full, maker)[0]
        except KeyError:
            pass
        try:
            motor = motors.find(designation, maker)[0]
        except KeyError:
            self.warnings.append(f"{mount}: motor {maker or ''} {full} is not in the bundled library; "
                                 "analysed without it (windtunnel motors lists the library)")
            return None
        self.warnings.append(f"{mount}: bundled {motor.manufacturer} {motor.designation} offers no {delay:g} s delay; "
                             f"its curve and masses are used with the {delay:g} s delay from the .ork")
        return motor

    def _choose_motor(self, n_stages: int) -> MotorMount | None:
        """The first motor to burn (the lowest stage's) is the model's motor; later ones are fixed masses."""
        found = sorted(self.out.motors, key=lambda item: -item[0])
        if not found:
            return None
        (_, mount, name), rest = found[0], found[1:]
        for index, other, other_name in rest:
            m = other.motor
            self.out.masses.append(MassItem(f"motor {m.designation} ({other_name})", m.total_mass, other.cg,
                                            m.total_mass * ((m.diameter / 2) ** 2 / 4 + m.length**2 / 12)))
            when = "ignites after separation" if index != found[0][0] else "is a second motor in the same stage"
            self.warnings.append(f"motor {m.designation} in '{other_name}' {when}: counted as a fixed mass of "
                                 f"{1000 * m.total_mass:.0f} g; the burn analysed is {mount.motor.designation}'s")
        return mount

    def _choose_recovery(self) -> Recovery | None:
        """The top stage's largest parachute (or streamer): what brings the nose section down."""
        if not self.out.recovery:
            return None
        top = min(i for i, _, _ in self.out.recovery)
        mine = [(r, n) for i, r, n in self.out.recovery if i == top]
        rec, name = max(mine, key=lambda rn: (rn[0].kind == "parachute", rn[0].diameter, rn[0].length))
        if len(self.out.recovery) > 1:
            self.warnings.append(f"{len(self.out.recovery)} recovery devices; descent uses '{name}'")
        return rec

    # ---- mass and CG overrides ---------------------------------------------------------------------
    def _refs_since(self, mark) -> list[tuple[str, int]]:
        s0, f0, l0, m0 = mark
        return ([("seg", i) for i in range(s0, len(self.out.segments))]
                + [("fin", i) for i in range(f0, len(self.out.fins))]
                + [("lug", i) for i in range(l0, len(self.out.lugs))]
                + [("mass", i) for i in range(m0, len(self.out.masses))])

    def _part(self, ref) -> mass_mod.Part:
        kind, i = ref
        if kind == "seg":
            return mass_mod.body_part(self.out.segments[i])
        if kind == "fin":
            return mass_mod.fin_part(self.out.fins[i])
        if kind == "lug":
            return mass_mod.lug_part(self.out.lugs[i])
        m = self.out.masses[i]
        return mass_mod.Part(m.name, "mass", m.mass, m.x, m.inertia)

    def _set(self, ref, mass: float, cg: float) -> None:
        kind, i = ref
        if kind == "seg":
            seg = self.out.segments[i]
            self.out.segments[i] = replace(seg, structure=replace(seg.structure, mass=mass, cg=cg))
        elif kind == "fin":
            f = self.out.fins[i]
            self.out.fins[i] = replace(f, structure=replace(f.structure, mass=mass, cg=cg))
        elif kind == "lug":
            g = self.out.lugs[i]
            self.out.lugs[i] = replace(g, structure=replace(g.structure, mass=mass, cg=cg))
        else:
            m = self.out.masses[i]
            scale = mass / m.mass if m.mass > 0 else 0.0
            self.out.masses[i] = MassItem(m.name, mass, cg, m.inertia * scale)

    def _retarget(self, refs, mass: float | None, cg: float | None) -> None:
        """Scale and shift a group of parts so that together they have ``mass`` at ``cg``."""
        if not refs:
            return
        parts = [self._part(r) for r in refs]
        total = mass_mod.combine(parts)
        mass = total.mass if mass is None else mass
        cg = total.cg if cg is None else cg
        if total.mass <= 0:
            self._set(refs[0], mass, cg)
            return
        scale, shift = mass / total.mass, cg - total.cg
        for r, p in zip(refs, parts):
            self._set(r, p.mass * scale, p.cg + shift)

    def _apply_overrides(self, el, x0: float, own: list, subtree: list) -> None:
        """OpenRocket's overrides: the component's own mass/CG, or (``overridesubcomponents…``) its subtree's,
        the override acting at the subtree's computed CG unless the CG is overridden too."""
        mass, cg, sub_mass, sub_cg = self.overrides(el)
        if mass is None and cg is None:
            return
        x_cg = None if cg is None else x0 + cg      # OpenRocket's override CG is from the component's fore end
        self._retarget(own, None if sub_mass else mass, None if sub_cg else x_cg)
        if not ((sub_mass and mass is not None) or (sub_cg and x_cg is not None)):
            return
        parts = [self._part(r) for r in subtree]
        total = mass_mod.combine(parts)
        target_m = mass if sub_mass and mass is not None else total.mass
        target_x = x_cg if sub_cg and x_cg is not None else total.cg
        rest_refs = [r for r in subtree if r not in own]
        rest = mass_mod.combine([self._part(r) for r in rest_refs])
        own_m = target_m - rest.mass
        if not own or own_m < 0:
            if own:
                name = (el.findtext("name") or el.tag).strip()
                self.warnings.append(f"{name}: mass override {1000 * target_m:.1f} g is lighter than its "
                                     "subcomponents; all of them scaled to match")
            self._retarget(subtree, target_m, target_x)
            return
        own_x = (target_m * target_x - rest.mass * rest.cg) / own_m if own_m > 1e-12 else target_x
        self._retarget(own, own_m, own_x)

    def _rocket_overrides(self, rocket_el) -> None:
        mass, cg, _, _ = self.overrides(rocket_el)
        if mass is not None or cg is not None:
            self.warnings.append("rocket-level mass/CG override ignored (override the stages or components instead)")


def _kids(el) -> list:
    """The components inside ``el`` (its ``<subcomponents>``), in file order."""
    sub = el.find("subcomponents")
    return [] if sub is None else list(sub)


def _resolve_auto_radii(specs: list[dict], mapper: Mapper) -> None:
    """An "auto" radius takes the neighbouring component's: the previous aft radius, else the next fore."""
    for i, spec in enumerate(specs):
        prev_aft = specs[i - 1]["r_aft"] if i > 0 else None
        nxt = specs[i + 1] if i + 1 < len(specs) else None
        next_fore = nxt["r_fore"] if nxt is not None else None
        for key, neighbour in (("r_fore", prev_aft if prev_aft is not None else next_fore),
                               ("r_aft", next_fore if next_fore is not None else prev_aft)):
            if spec[key] is None:
                if spec["tag"] == "bodytube":
                    neighbour = prev_aft if prev_aft is not None else next_fore
                if neighbour is None:
                    raise mapper.error(spec["el"], "radius", "is 'auto' but no neighbouring component gives a radius")
                spec[key] = neighbour
        if spec["tag"] == "bodytube":
            spec["r_aft"] = spec["r_fore"]
        if max(spec["r_fore"], spec["r_aft"]) <= 0 and spec["tag"] != "bodytube":
            raise mapper.error(spec["el"], "aftradius", "a nose cone or transition needs a non-zero radius")


def _tube(density: float, ro: float, ri: float, length: float, centre: float) -> tuple[float, float, float]:
    """(mass, CG, pitch inertia about its CG) of a tube: m = ρπ(ro² − ri²)L, I = m[(ro² + ri²)/4 + L²/12]."""
    m = density * math.pi * (ro * ro - ri * ri) * length
    return m, centre, m * ((ro * ro + ri * ri) / 4 + length * length / 12)


def _combine(parts) -> tuple[float, float, float]:
    props = mass_mod.combine([mass_mod.Part("", "", m, x, i) for m, x, i in parts])
    return props.mass, props.cg, props.inertia


def _clustered(motor: Motor, count: int) -> Motor:
    """``count`` identical motors burning together on a symmetric cluster: thrust and masses × count."""
    return replace(motor, designation=f"{count}×{motor.designation}", propellant_mass=motor.propellant_mass * count,
                   total_mass=motor.total_mass * count, thrust=tuple(f * count for f in motor.thrust))
