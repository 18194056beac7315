"""OpenRocket body components (nose cones, body tubes, transitions) → ``BodySegment``s, and their shoulders.

Body components stack aft inside each stage. Shapes map one to one (OpenRocket tech. doc. §3.1); nose and
transition shoulders become ``MassItem``s (OpenRocket's Transition shoulder: a tube capped by a disc).
"""
from __future__ import annotations

from ... import limits, mass as mass_mod
from ... import shapes
from ...model import BodySegment, MassItem, Structure
from .parts import tube
from .read import Frame, finish, is_auto, kids, name_of

BODY_TAGS = ("nosecone", "bodytube", "transition")
# OpenRocket Transition.Shape names → windtunnel shapes (same profiles: OpenRocket tech. doc. §3.1).
SHAPES = {"conical": "conical", "ogive": "ogive", "ellipsoid": "ellipsoid", "power": "power",
          "parabolic": "parabolic", "haack": "haack"}
CLIPPABLE = {"ogive", "ellipsoid", "power", "parabolic", "haack"}
# The shape a component has before its loader reads the file (OpenRocket NoseCone(): OGIVE; Transition(): CONICAL)
DEFAULT_SHAPE = {"nosecone": ("ogive", "NoseCone's"), "transition": ("conical", "Transition's")}
# Each shape's parameter: (default, min, max) as Transition.Shape gives them (setShapeParameter clamps to the range)
PARAMETERS = {"ogive": (1.0, 0.0, 1.0), "power": (0.5, 0.0, 1.0), "parabolic": (1.0, 0.0, 1.0),
              "haack": (0.0, 0.0, 1.0 / 3.0)}


def stack(m, stages, every=None) -> list[tuple[Frame, list]]:
    """Stack the nose cones, tubes and transitions of each of ``stages`` into ``m.out.segments``; returns each
    stage's frame and its (spec, segment index) pairs. ``every``: all the design's stages, ``stages`` among
    them: "auto" radii are resolved once on the whole rocket, as OpenRocket searches fore and aft across every
    stage whatever is flown (SymmetricComponent.getPrevious/NextSymmetricComponent), so a spent booster's auto
    tube takes the sustainer's radius ahead of it, and each piece has the radii the stack has."""
    every = stages if every is None else every
    # A body tube of no length is OpenRocket's too (a phantom tube; an auto radius's search passes through it)
    whole = [body_spec(m, comp, allow_zero=comp.tag == "bodytube") for st in every for comp in kids(st)
             if comp.tag in BODY_TAGS]
    resolve_auto_radii(m, whole)
    resolved = {id(spec["el"]): spec for spec in whole}
    specs, stage_of = [], []
    x = 0.0
    for index, st in enumerate(stages):
        for comp in kids(st):
            if comp.tag not in BODY_TAGS:
                continue
            spec = resolved[id(comp)]
            if spec["length"] == 0 and _phantom(m, comp):
                continue
            method, value = m.placement(comp)
            if method not in ("", "after") or abs(value) > 1e-9:   # RocketComponent.setAfter: offset 0, always
                m.say(f"{name_of(comp)}: a body component placed '{method} {value:g} m'; stacked right after the "
                      "previous one, as OpenRocket stacks every nose, tube and transition (no gap, no overlap)")
            spec["x0"] = x
            x += spec["length"]
            specs.append(spec)
            stage_of.append(index)
    for spec in specs:
        _airframe_width(m, spec)
    frames: list[tuple[Frame, list]] = []
    for index in range(len(stages)):
        mine = [i for i, s in enumerate(stage_of) if s == index]
        x0 = specs[mine[0]]["x0"] if mine else x
        x1 = specs[mine[-1]]["x0"] + specs[mine[-1]]["length"] if mine else x
        r = max((max(specs[i]["r_fore"], specs[i]["r_aft"]) for i in mine), default=0.0)
        frames.append((Frame(x0, x1 - x0, r), []))
    for spec, index in zip(specs, stage_of):
        m.out.segments.append(segment(m, spec))
        frames[index][1].append((spec, len(m.out.segments) - 1))
    return frames


def _phantom(m, el) -> bool:
    """A body tube of no length, said and left out (it adds neither mass nor area, as in OpenRocket); one that
    holds parts or is given a mass is refused: where they sit on it is not read."""
    held = [name_of(c) for c in kids(el)]
    if held or el.find("motormount") is not None or (m.number(el, "overridemass") or 0) > 0:
        what = f"holds {', '.join(map(repr, held))}" if held else "is a motor mount or has a mass override"
        raise m.error(el, "length", f"is 0 m, and the tube {what}: parts on a tube of no length are not read; "
                                    "give it its length")
    m.say(f"{name_of(el)}: a body tube of length 0; it adds nothing to the rocket, as in OpenRocket")
    return True


def _airframe_width(m, spec: dict) -> None:
    """Refuse an airframe part no rocket is as wide as (limits "airframe_width"), as a fin thickness is refused
    (fins.fin_set): a radius in millimetres written as metres read a 25 mm tube as a 25 m one of 1,351 kg. A part
    of no radius (a phantom tube) is left to the other checks."""
    r = max(spec["r_fore"], spec["r_aft"])
    bounds = limits.RANGES["airframe_width"]
    if r <= 0 or bounds.low <= 2 * r <= bounds.high:
        return
    tag = {"bodytube": "radius", "nosecone": "aftradius"}.get(spec["tag"]) or \
        ("foreradius" if spec["r_fore"] >= spec["r_aft"] else "aftradius")
    hint = ("; millimetres written as metres?" if bounds.low <= 2 * r / 1000 <= bounds.high else "")
    raise m.error(spec["el"], tag, f"{r:g} m makes the airframe {2 * r:g} m wide, outside {bounds.low:g}–"
                                   f"{bounds.high:g} m ({bounds.what}){hint}")


def _radius(m, el, tag: str) -> float | None:
    """A radius, None when it is "auto" (taken from the neighbour by ``resolve_auto_radii``)."""
    return None if is_auto(el, tag) else m.length(el, tag)


def body_spec(m, el, allow_zero: bool = False) -> dict:
    """Length, radii (None: auto) and orientation of a body component, before it is placed."""
    length = m.length(el, "length", required=True)
    if length <= 0 and not (allow_zero and length == 0):
        raise m.error(el, "length", f"must be > 0 (got {length:g} m)")
    spec = {"el": el, "tag": el.tag, "length": length, "flipped": False}
    if el.tag == "bodytube":
        spec["r_fore"] = spec["r_aft"] = _radius(m, el, "radius")
        fields = {"r_fore": "radius", "r_aft": "radius"}
    elif el.tag == "nosecone":
        r = _radius(m, el, "aftradius")
        spec["flipped"] = m.flag(el, "isflipped")
        spec["r_fore"], spec["r_aft"] = (r, 0.0) if spec["flipped"] else (0.0, r)
        fields = {"r_fore": "aftradius", "r_aft": "aftradius"}
    else:
        spec["r_fore"], spec["r_aft"] = _radius(m, el, "foreradius"), _radius(m, el, "aftradius")
        fields = {"r_fore": "foreradius", "r_aft": "aftradius"}
    spec["fields"] = fields   # each end's radius field, and whether the file leaves it out (not "auto")
    spec["left_out"] = {key for key, tag in fields.items() if el.find(tag) is None}
    return spec


def resolve_auto_radii(m, specs: list[dict]) -> None:
    """Each "auto" radius from the nearest component along the stack that gives one, as OpenRocket resolves
    them (SymmetricComponent / BodyTube.getOuterRadius): a tube looks fore, then aft, through other auto
    tubes; a nose or transition end looks at its neighbour on that side (fore end: fore, aft end: aft),
    through auto tubes; a chain ending at another auto transition end gives nothing on that side."""
    given = [(s["r_fore"], s["r_aft"]) for s in specs]

    def along(i: int, step: int) -> float | None:
        j = i + step
        while 0 <= j < len(specs):
            fore, aft = given[j]
            if specs[j]["tag"] != "bodytube":
                return aft if step < 0 else fore      # the facing end of a nose or transition (None: auto)
            if fore is not None:
                return fore
            j += step                                 # an auto tube passes the search on
        return None

    for i, spec in enumerate(specs):
        if spec["tag"] == "bodytube":
            if spec["r_fore"] is None:
                r = along(i, -1)
                spec["r_fore"] = spec["r_aft"] = r if r is not None else along(i, +1)
        else:
            for key, step in (("r_fore", -1), ("r_aft", +1)):
                if spec[key] is None:
                    r = along(i, step)
                    spec[key] = r if r is not None else along(i, -step)
        for key in ("r_fore", "r_aft"):
            if spec[key] is None:
                tag = spec.get("fields", {}).get(key, "radius")
                if key in spec.get("left_out", ()):   # (read as automatic, as the file gives no number)
                    raise m.error(spec["el"], tag, f"is missing from the file (not 'auto'), and no component fore "
                                                   f"or aft of it gives a radius to take: give <{tag}> in metres")
                raise m.error(spec["el"], tag, "is 'auto' but no component fore or aft of it gives a radius")
        if max(spec["r_fore"], spec["r_aft"]) <= 0 and spec["tag"] != "bodytube":
            raise m.error(spec["el"], "aftradius", "a nose cone or transition needs a non-zero radius")
        _nose_default_said(m, spec)


# OpenRocket's NoseCone(): its base radius fixed (not automatic) at SymmetricComponent.DEFAULT_RADIUS
NOSE_DEFAULT_RADIUS = 0.025


def _nose_default_said(m, spec: dict) -> None:
    """A nose cone whose file leaves out <aftradius> (another program's, or a hand's) takes its neighbour's radius
    here, as its writer surely meant; OpenRocket opens it at its NoseCone default, a fixed 25 mm, so OpenRocket's
    view, CP and stored runs are of another rocket (the simple rocket's 25 mm tube under a 50 mm nose): said."""
    if spec["tag"] != "nosecone" or not spec.get("left_out"):
        return
    r = spec["r_fore"] if spec["flipped"] else spec["r_aft"]
    if abs(r - NOSE_DEFAULT_RADIUS) > 1e-9:
        m.say(f"{name_of(spec['el'])}: no <aftradius> in the file: its base taken as {1000 * r:g} mm in radius, "
              f"its neighbour's; OpenRocket reads a nose cone without one at its NoseCone default, "
              f"{1000 * NOSE_DEFAULT_RADIUS:g} mm (a {2000 * NOSE_DEFAULT_RADIUS:g} mm base), so its view and "
              "any simulation it saves are of that rocket: give <aftradius> to say which is meant")


def segment(m, spec: dict) -> BodySegment:
    el = spec["el"]
    name = name_of(el)
    kind = {"bodytube": "body", "transition": "transition"}.get(el.tag, "nose")
    if kind == "nose" and spec["flipped"]:
        kind = "transition"   # a nose cone turned round is a tail cone
    shape, parameter = "conical", None
    if el.tag != "bodytube":
        shape, parameter = _shape(m, el, spec)
    density, material = m.material(el)
    r_max = max(spec["r_fore"], spec["r_aft"])
    thickness_text = (el.findtext("thickness") or "").strip()
    if thickness_text == "filled" or m.flag(el, "filled"):
        thickness = None                      # a solid part
    else:
        # None given: SymmetricComponent.DEFAULT_THICKNESS, clamped to the radius (setThickness)
        thickness = m.default(el, "thickness", 0.002, "SymmetricComponent's wall")
        if thickness > 2 * r_max:             # OpenRocket never writes a wall over the radius (it clamps it)
            raise m.error(el, "thickness", f"{1000 * thickness:g} mm is more than the whole diameter "
                                           f"({2000 * r_max:g} mm); a solid part is <thickness>filled</thickness>")
        if thickness >= r_max:
            thickness = None                  # a wall as thick as the radius is solid
        elif thickness == 0:
            if m.number(el, "overridemass") is None:   # an override gives it its mass, at its middle
                m.warnings.append(f"{name}: zero wall thickness; counted as massless")
            # A wall of 0, not a solid: no volume, so its CG is at half its length (mass.body_part), as
            # OpenRocket's SymmetricComponent puts a volumeless one's, where an override's mass then sits.
            return _segment(m, spec, kind, name, shape, parameter, Structure(density=0.0, thickness=0.0,
                                                                          material=material))
    if density == 0:
        m.warnings.append(f"{name}: material density 0 in the file; counted as massless")
    return _segment(m, spec, kind, name, shape, parameter,
                    Structure(density=density, thickness=thickness, material=material, solid=thickness is None))


def _segment(m, spec, kind, name, shape, parameter, structure: Structure) -> BodySegment:
    why = shapes.impossible(shape, spec["length"], spec["r_fore"], spec["r_aft"], parameter)
    if why:
        raise m.error(spec["el"], "shape", why)
    return BodySegment(kind=kind, name=name, x0=spec["x0"], length=spec["length"], r_fore=spec["r_fore"],
                       r_aft=spec["r_aft"], shape=shape, parameter=parameter, structure=structure,
                       finish=finish(m, spec["el"]))


def _shape(m, el, spec) -> tuple[str, float | None]:
    """The shape and parameter OpenRocket gives the component: its loader calls the setters in the file's order,
    from the constructor's shape (DEFAULT_SHAPE); setShapeType to another shape resets the parameter to that
    shape's default, and setShapeParameter clamps to the shape's range (Transition.java)."""
    name = name_of(el)
    start, whose = DEFAULT_SHAPE[el.tag]
    shape_el = el.find("shape")
    raw = (el.findtext("shape") or "").strip().lower()
    if not raw:
        m.say(f"{name}: no <shape> in the file; OpenRocket's default {start} used ({whose})")
        raw = start
    if raw not in SHAPES:
        hint = "; a Von Kármán nose is haack with shapeparameter 0, an LV-Haack 0.333" if "karman" in raw or \
            "haack" in raw else ""
        raise m.error(el, "shape", f"unknown shape {raw!r} (conical, ogive, ellipsoid, power, parabolic, haack{hint})")
    shape = SHAPES[raw]
    p = m.number(el, "shapeparameter")
    children = list(el)
    if p is not None and shape_el is not None and shape != start and \
            children.index(el.find("shapeparameter")) < children.index(shape_el):
        m.say(f"{name}: <shapeparameter> {p:g} comes before <shape>; OpenRocket's loader then resets it to the "
              f"{shape} shape's default, as read here")
        p = None
    parameter = None
    if shape in PARAMETERS:
        default, low, high = PARAMETERS[shape]
        parameter = default if p is None else min(max(p, low), high)
        if p is not None and parameter != p:
            m.say(f"{name}: {shape} shape parameter {p:g} is outside {low:g}–{high:.3g}; {parameter:.3g} used, as "
                  "OpenRocket clamps it")
    if shape == "power" and parameter <= 0:
        m.warnings.append(f"{name}: power-series parameter {parameter:g} (a blunt cylinder) replaced by 0.05")
        parameter = 0.05
    if (el.tag == "transition" and shape in CLIPPABLE and m.flag(el, "shapeclipped", True)
            and min(spec["r_fore"], spec["r_aft"]) > 0):
        m.warnings.append(f"{name}: clipped {shape} transition approximated by the unclipped profile "
                          "r = r_small + Δr·f(x/L)")
    return shape, parameter


def shoulders(m, spec, seg: BodySegment) -> None:
    """Nose and transition shoulders: a tube of the shoulder radius and wall, capped by a disc."""
    el = spec["el"]
    if el.tag == "bodytube":
        return
    density, _ = m.material(el)
    ends = [("aft", seg.x1, +1), ("fore", seg.x0, -1)]
    if spec["flipped"]:
        ends = [("aft", seg.x0, -1)]  # OpenRocket keeps the flipped nose's shoulder values under "aft"
    elif el.tag == "nosecone":
        ends = ends[:1]
    for which, x_joint, direction in ends:
        length = m.length(el, f"{which}shoulderlength", 0.0)
        radius = m.length(el, f"{which}shoulderradius", 0.0)
        if length <= 1e-3 or radius <= 0:   # OpenRocket ignores shoulders of 1 mm or less
            continue
        t = min(m.length(el, f"{which}shoulderthickness", 0.0), radius)   # Transition: 0 unless given
        if t <= 0:
            if el.find(f"{which}shoulderthickness") is None:
                m.say(f"{seg.name}: the {which} shoulder has no <{which}shoulderthickness>; massless, as in "
                      "OpenRocket (Transition: 0 unless given)")
            continue
        inner = max(radius - t, 0.0)
        centre = x_joint + direction * length / 2.0
        parts = [tube(density, radius, inner, length, centre)]
        if m.flag(el, f"{which}shouldercapped") and inner > 0:
            parts.append(tube(density, inner, 0.0, t, x_joint + direction * (length - t / 2.0)))
        props = mass_mod.combine([mass_mod.Part("", "", *p) for p in parts])
        _shoulder_fit(m, seg, which, x_joint, direction, radius, props.mass)
        if props.mass > 0:   # of a material of no density: no mass, no CG
            m.out.masses.append(MassItem(f"{seg.name} shoulder", props.mass, props.cg, props.inertia,
                                         origin="computed"))


SHOULDER_SLACK = 0.25e-3   # m of radius a shoulder may stand over the bore it goes into (sanded, or the paper's give)


def _shoulder_fit(m, seg: BodySegment, which: str, x_joint: float, direction: int, radius: float,
                  mass: float) -> None:
    """A shoulder wider than the bore of the hollow part it goes into cannot go in: OpenRocket draws it so, without
    a word, and counts its mass at the size given. Said, with the sizes (read as given)."""
    into = next((s for s in m.out.segments if s is not seg and s.length > 0
                 and abs((s.x0 if direction > 0 else s.x1) - x_joint) < 1e-6), None)
    if into is None or not into.structure.thickness:   # (nothing there, or a solid part: no bore to judge)
        return
    outside = into.r_fore if direction > 0 else into.r_aft
    bore = max(outside - into.structure.thickness, 0.0)
    if radius <= bore + SHOULDER_SLACK:
        return
    wider = "wider than the part itself" if radius > outside else "wider than its bore"
    m.say(f"{seg.name}: its {which} shoulder is {2000 * radius:.1f} mm across, {wider}: '{into.name}', which it "
          f"goes into, is {2000 * bore:.1f} mm inside ({2000 * outside:.1f} mm outside), so it cannot fit "
          f"(OpenRocket draws it so); read as given, {1000 * mass:.1f} g: check the shoulder's diameter")
