"""OpenRocket inner parts → ``MassItem``s and ``LaunchLug``s: inner tubes, couplers, rings, lugs, rail
buttons and tube fins (``TubeFinSet``s), with the mass, CG and pitch inertia OpenRocket's component formulas give
(OpenRocket 24.12 ``core/rocketcomponent``).

Each handler takes the mapper, the component, its parent's frame, the stage index and the sibling inner
tubes, and returns (its own part references, its fore end) for the overrides.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ... import limits
from ...model import LaunchLug, MassItem, Structure, TubeFinSet
from .motor import motor_mount
from .read import Frame, finish, is_auto, kids, name_of

# OpenRocket's cluster layouts (ClusterConfiguration.CONFIGURATIONS, OpenRocket 24.12): each tube centre (x, y) in
# cluster separations (the closest tubes 1 apart; InnerTube.getClusterSeparation: the tube's outer diameter × its
# cluster scale). An n-star is n tubes round a centre one: "3-star" flies 4 motors. OpenRocket's
# ClusterConfigurationSetter takes only these names, exactly; any other it warns of and leaves the tube single.
_R5, _S2, _S3 = 1 / (2 * math.sin(math.pi / 5)), math.sqrt(2), math.sqrt(3)


def _around(n: int, r: float, centre: bool = False) -> tuple:
    """``n`` points on a circle of radius ``r`` from the top (OpenRocket's rings and stars); after (0, 0) with
    ``centre``."""
    ring = tuple((r * math.sin(2 * math.pi * k / n), r * math.cos(2 * math.pi * k / n)) for k in range(n))
    return ((0.0, 0.0),) + ring if centre else ring


CLUSTER_POINTS = {
    "single": ((0.0, 0.0),), "double": ((-0.5, 0.0), (0.5, 0.0)), "3-row": ((-1.0, 0.0), (0.0, 0.0), (1.0, 0.0)),
    "4-row": ((-1.5, 0.0), (-0.5, 0.0), (0.5, 0.0), (1.5, 0.0)),
    "3-ring": ((-0.5, -1 / (2 * _S3)), (0.5, -1 / (2 * _S3)), (0.0, 1 / _S3)),
    "4-ring": ((-0.5, 0.5), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)), "5-ring": _around(5, _R5),
    "6-ring": _around(6, 1.0),
    "3-star": _around(3, 1.0, True), "4-star": ((0.0, 0.0),) + tuple((x / _S2, y / _S2) for x, y in
                                                                       ((-1, 1), (1, 1), (1, -1), (-1, -1))),
    "5-star": _around(5, 1.0, True), "6-star": _around(6, 1.0, True),
    "9-grid": tuple((1.4 * i, 1.4 * j) for j in (1, 0, -1) for i in (-1, 0, 1)), "9-star": _around(8, 1.4, True)}
CLUSTER = {name: len(points) for name, points in CLUSTER_POINTS.items()}
# How far the farthest tube centre lies from the cluster's centre, in cluster separations.
CLUSTER_REACH = {name: max(math.hypot(x, y) for x, y in points) for name, points in CLUSTER_POINTS.items()}


def tube(density: float, ro: float, ri: float, length: float, centre: float) -> tuple[float, float, float]:
    """(mass, CG, pitch inertia about its CG) of a tube: m = ρπ(ro² − ri²)L, I = m[(ro² + ri²)/4 + L²/12]."""
    m = density * math.pi * (ro * ro - ri * ri) * length
    return m, centre, m * ((ro * ro + ri * ri) / 4 + length * length / 12)


def inner_tube_ranges(m, siblings, frame: Frame) -> list[tuple[float, float, float]]:
    """(x0, x1, outer radius) of the inner tubes among siblings: an "auto" ring's inner radius fits them."""
    out = []
    for s in siblings:
        if s.tag == "innertube":
            length = m.length(s, "length", 0.07)   # InnerTube(): 70 mm
            x0 = m.place(s, frame, length)
            out.append((x0, x0 + length, m.length(s, "outerradius", 0.0095)))   # InnerTube default
    return out


def _last_mass(m) -> list[tuple[str, int]]:
    return [("mass", len(m.out.masses) - 1)]


def inner_tube(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    name = name_of(el, "inner tube")
    length = m.default(el, "length", 0.07, "InnerTube's")
    ro = m.default(el, "outerradius", 0.0095, "InnerTube's, an A–C motor tube")
    ri = max(ro - m.default(el, "thickness", 0.0005, "InnerTube's"), 0.0)
    x0 = m.place(el, frame, length)
    _within_parent(m, el, name, x0, length, frame)
    config = cluster_layout(m, el)
    count = CLUSTER[config]
    _cluster_inside(m, el, frame, config, count, ro)
    axis = radial_place(m, el, frame)
    density, _ = m.material(el)
    mass, x, i = tube(density, ro, ri, length, x0 + length / 2)
    m.out.masses.append(MassItem(name if count == 1 else f"{name} ×{count}", mass * count, x, i * count,
                                 origin="computed"))
    own = _last_mass(m)
    mm = el.find("motormount")
    if mm is not None:
        before = len(m.out.motors)
        motor_mount(m, mm, name, x0 + length, count, stage_index, bore=2.0 * ri, fore=x0)
        _off_axis(m, el, name, m.out.motors[before:], axis)
        _into_block(m, el, name, before, Frame(x0, length, ri, name=name))
    m.children(el, Frame(x0, length, ri, name=name, tube_radius=ro, axis=axis), stage_index)
    return own, x0


BLOCK_FIT = 5e-4   # m: motor files give lengths in whole mm (plausibility.MOUNT_LENGTH_FIT's reason)


def _into_block(m, el, name: str, first: int, frame: Frame) -> None:
    """A motor whose forward end runs into an engine block in its own mount tube, the block's hole narrower than
    the motor (a Quest D16, 79.7 mm, in the pods example's 69.85 mm mount at the C6's <overhang>: 9.85 mm into its
    block): no motor sits there. OpenRocket places it as the file says (InnerTube.getMotorPosition: the tube's
    length less the motor's, plus the overhang), its CG as far forward; built, it stops against the block's aft
    face, so it is flown there (the pods' D16: 0.94 cal, not 1.03), and said. ``first``: its mount's index in
    m.out.motors."""
    for k in range(first, len(m.out.motors)):
        stage, mount, where = m.out.motors[k]
        front = mount.x_aft - mount.motor.length
        stops = []
        for block in (c for c in kids(el) if c.tag == "engineblock"):
            length = m.number(block, "length", 0.005)   # EngineBlock(): 5 mm
            b0 = m.place(block, frame, length)
            hole = m.outer_radius(block, frame) - m.number(block, "thickness", 0.005)   # (ring(): its bore)
            if front < b0 + length - BLOCK_FIT and mount.x_aft > b0 + length and hole < mount.motor.diameter / 2:
                stops.append((b0 + length, b0, block))
        if not stops:
            continue
        b1, b0, block = max(stops, key=lambda s: s[0])
        over = b1 - front
        overhang = mount.x_aft - (mount.mount_aft if mount.mount_aft is not None else frame.x0 + frame.length)
        m.say(f"{name}: the {mount.motor.designation}'s forward end ({1000 * front:.4g} mm from the nose tip) would "
              f"run {1000 * over:.3g} mm into '{name_of(block)}' ({1000 * b0:.4g}–{1000 * b1:.4g} mm), where no motor"
              f" fits: flown where it stops against the block, {1000 * over:.3g} mm further aft (<overhang> "
              f"{1000 * (overhang + over):.3g} mm, not {1000 * overhang:.3g} mm); OpenRocket places it as the file "
              "says, its CG that much forward (so --compare's CG differs)")
        m.out.motors[k] = (stage, replace(mount, x_aft=mount.x_aft + over), where)


def _within_parent(m, el, name: str, x0: float, length: float, frame: Frame) -> None:
    """An inner tube reaching past the fore end of the tube holding it: ahead of the nose tip it is refused (it
    would run through the nose cone, its CG and its motor's where no rocket has them); else it runs into the part
    ahead, read as placed and said (OpenRocket draws it so, and says nothing). One out of its tube's aft end is a
    motor tube standing out of the tail, as many do: read as placed."""
    tol = 1e-4   # (0.1 mm: a file's rounding)
    ahead = frame.x0 - x0
    if frame.length <= 0 or ahead <= tol:
        return
    method, value = m.placement(el)
    placed = f"{method or 'its default'} {1000 * value:g} mm" if method else "at its default place"
    tube = f"the {1000 * length:g} mm tube, placed {placed} in the {1000 * frame.length:g} mm '{frame.name}'"
    tip = m.partial.body[0].x0 if m.partial is not None and m.partial.body and m.ends[0] else -math.inf
    if x0 < tip - tol:
        raise m.error(el, "length", f"{tube}, reaches {1000 * (tip - x0):.4g} mm ahead of the nose tip, outside "
                                    "the rocket; is its length or its offset slipped?")
    m.say(f"{name}: {tube}, reaches {1000 * ahead:.4g} mm ahead of it, into the part ahead; read as placed")


def radial_place(m, el, frame: Frame) -> tuple[float, float]:
    """Where a ring component's axis stands (y, z) off the rocket's: its parent's axis plus its own
    <radialposition> (metres) in its <radialdirection> (degrees; OpenRocket RingComponentSaver writes the radians
    × 180/π), as OpenRocket's RingComponent.getInstanceOffsets adds them to its parent's location."""
    r = m.number(el, "radialposition", 0.0) or 0.0
    angle = math.radians(m.number(el, "radialdirection", 0.0) or 0.0)
    return frame.axis[0] + r * math.cos(angle), frame.axis[1] + r * math.sin(angle)


def _off_axis(m, el, name: str, mounted, axis: tuple[float, float]) -> None:
    """A motor mount tube off the rocket's axis (its <radialposition>, and those of the tubes it stands in, added
    as vectors: ``radial_place``) fires its motors off it: their thrust turns
    the rocket (357 N 25 mm off the axis, 8.9 N·m, against some 2.4 N·m/rad of restoring moment at rail exit), which
    no flight here models; as one pod off the axis, no verdict is given. A cluster's tubes are set round the tube's
    own axis (OpenRocket ClusterConfiguration: every layout is centred), so only that axis's offset counts; the
    pods of a set of two or more balance (map._pod), a single pod's own offset is said there."""
    offset = math.hypot(*axis)
    if not mounted or offset <= 1e-4 or m.pod_copies > 1:   # (0.1 mm: a file's rounding)
        return
    mount = mounted[0][1]
    peak = max(mount.motor.thrust, default=0.0)
    own = "<radialposition>" if math.isclose(offset, abs(m.number(el, "radialposition", 0.0) or 0.0)) \
        else "the <radialposition>s of the tubes it stands in added to its own"
    said = (f"its motor {mount.motor.designation} fires {1000 * offset:.3g} mm off the rocket's axis "
            f"({own}): {peak:.0f} N at its peak turns the rocket with {peak * offset:.2g} N·m")
    m.warnings.append(f"{name}: {said}; the flight and the margin are of thrust along the axis")
    m.incomplete.append(f"{name}: {said}, which windtunnel does not model (it pushes the rocket sideways)")


def cluster_layout(m, el) -> str:
    """The inner tube's cluster layout: one of OpenRocket's names as written (ClusterConfigurationSetter matches
    it exactly), else single, as OpenRocket keeps it, with its warning. A "7-ring" or "triple" is no layout there:
    flown as a cluster, its motors' thrust and mass, and no fit check, would be another rocket's."""
    text = el.findtext("clusterconfiguration")
    if text is None or text.strip() in CLUSTER:
        return "single" if text is None else text.strip()
    m.say(f"{name_of(el)}: cluster configuration {text.strip()[:40]!r} is not one of OpenRocket's "
          f"({', '.join(CLUSTER)}): one motor tube, as OpenRocket reads it (\"Illegal cluster configuration "
          "specified.\")")
    return "single"


def _cluster_inside(m, el, frame: Frame, config: str, count: int, ro: float) -> None:
    """Refuse a cluster of inner tubes that reaches outside the tube holding it (a cluster scale or a tube size
    slipped): its motors' thrust and mass would be flown inside a body they cannot fit in."""
    if count < 2 or not frame.inner_radius > 0:   # (no tube around it)
        return
    scale = m.number(el, "clusterscale", 1.0)
    offset = abs(m.number(el, "radialposition", 0.0) or 0.0)
    reach = offset + CLUSTER_REACH[config] * 2 * ro * scale + ro
    if reach > frame.inner_radius + 1e-4:   # (0.1 mm: a file's rounding)
        parent = f"'{frame.name}'" if frame.name else "the tube holding it"
        raise m.error(el, "clusterconfiguration",
                      f"the {count} mount tubes of {2000 * ro:g} mm in a {config} (cluster scale {scale:g}) reach "
                      f"{1000 * reach:.3g} mm from the axis, outside the {1000 * frame.inner_radius:.3g} mm inner "
                      f"radius of {parent}: no rocket is built so")


def coupler(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    name = name_of(el, "tube coupler")
    length = m.default(el, "length", 0.06, "TubeCoupler's")
    x0 = m.place(el, frame, length)
    ro = m.outer_radius(el, frame, x0, length)
    ri = max(ro - m.default(el, "thickness", 0.002, "TubeCoupler's"), 0.0)
    density, _ = m.material(el)
    m.out.masses.append(MassItem(name, *tube(density, ro, ri, length, x0 + length / 2), origin="computed"))
    own = _last_mass(m)
    m.children(el, Frame(x0, length, ri, axis=frame.axis), stage_index)   # (a coupler stands on its parent's axis)
    return own, x0


def ring(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    """Centering ring, bulkhead or engine block: a ring of the parent's inner radius (OpenRocket
    RadiusRingComponent); an "auto" centering-ring hole fits the largest inner tube it overlaps."""
    name = name_of(el)
    # CenteringRing(), Bulkhead(): 2 mm; EngineBlock(): 5 mm
    length = m.default(el, "length", 0.005 if el.tag == "engineblock" else 0.002, f"{el.tag}'s")
    x0 = m.place(el, frame, length)
    ro = m.outer_radius(el, frame, x0, length)
    if el.tag == "bulkhead":
        ri = 0.0
    elif el.tag == "engineblock":
        ri = max(ro - m.default(el, "thickness", 0.005, "EngineBlock's"), 0.0)
    elif is_auto(el, "innerradius") or el.find("innerradius") is None:
        ri = max((r for a, b, r in tubes if b >= x0 and a <= x0 + length), default=0.0)
    else:
        ri = m.length(el, "innerradius", 0.0)
    if ri > ro:   # OpenRocket draws and weighs it so too: no ring at all
        m.say(f"{name}: its inner radius {1000 * ri:.4g} mm is larger than its outer radius {1000 * ro:.4g} mm: a "
              "ring of no wall, counted with no mass (radii swapped?)")
    ri = min(ri, ro)
    density, _ = m.material(el)
    m0 = len(m.out.masses)
    for label, offset in m.instances(el, name):
        m.out.masses.append(MassItem(label, *tube(density, ro, ri, length, x0 + offset + length / 2),
                                     origin="computed"))
        if el.tag == "centeringring":
            m.out.rings.append((x0 + offset, x0 + offset + length, ri))
    return [("mass", i) for i in range(m0, len(m.out.masses))], x0


def launch_lug(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    name = name_of(el, "launch lug")
    length = m.default(el, "length", 0.03, "LaunchLug's")
    ro = m.default(el, "radius", 0.005, "LaunchLug's")
    _guide_width(m, el, "radius", ro, 2 * ro)
    ri = max(ro - m.default(el, "thickness", 0.001, "LaunchLug's"), 0.0)
    x0 = m.place(el, frame, length)
    density, material = m.material(el)
    l0 = len(m.out.lugs)
    for label, offset in m.instances(el, name, 2 * length):   # LaunchLug(): two lengths apart
        m.out.lugs.append(LaunchLug(label, x0 + offset, length, 2 * ro, 2 * ri,
                                    Structure(density=density, material=material), finish=finish(m, el)))
    return [("lug", i) for i in range(l0, len(m.out.lugs))], x0


def _guide_width(m, el, tag: str, value: float, width: float) -> None:
    """Refuse a launch lug or rail button wider than any rocket's airframe (limits "airframe_width", as
    body._airframe_width refuses a tube): a lug's radius in millimetres written as metres read a 7 mm lug as a 7 m
    one of 569 g, and the verdict blamed the motor ("never lifts it off")."""
    bounds = limits.RANGES["airframe_width"]
    if width <= bounds.high:
        return
    hint = "; millimetres written as metres?" if width / 1000 <= bounds.high else ""
    raise m.error(el, tag, f"{value:g} m makes the {el.tag} {width:g} m wide, wider than any rocket "
                           f"({bounds.high:g} m: {bounds.what}){hint}")


def rail_button(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    """A rail button (OpenRocket RailButton): base and flange discs of the outer diameter joined by a post;
    in the model a short lug whose outline is the button's footprint and height, with its real mass."""
    name = name_of(el, "rail button")
    d_out = m.length(el, "outerdiameter", 0.0097)
    _guide_width(m, el, "outerdiameter", d_out, d_out)
    d_in = m.length(el, "innerdiameter", 0.008)
    height = m.length(el, "height", 0.0097)
    base, flange = m.length(el, "baseheight", 0.002), m.length(el, "flangeheight", 0.002)
    post = max(height - base - flange, 0.0)
    density, material = m.material(el)
    volume = math.pi / 4 * (d_out**2 * (base + flange) + d_in**2 * post)
    x0 = m.place(el, frame, d_out)
    side_on = height * d_out - (d_out - d_in) * post   # OpenRocket RailButtonCalc: less the notch by the post
    l0 = len(m.out.lugs)
    for label, offset in m.instances(el, name, 6 * d_out):   # RailButton(): six diameters apart
        x = x0 + offset
        m.out.lugs.append(LaunchLug(label, x, d_out, height, 0.0, Structure(density=density, material=material),
                                    finish=finish(m, el), kind="button", frontal_area=side_on, volume=volume))
    return [("lug", i) for i in range(l0, len(m.out.lugs))], x0


def tube_fins(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    """Tube fins (OpenRocket TubeFinSet): an "auto" radius makes the tubes touch each other and the body,
    r = R sin(π/N)/(1 − sin(π/N)) for N > 2, else the body's radius R."""
    name = name_of(el, "tube fins")
    count = m.fin_count(el, 6, "tube_fin_count")
    length = m.length(el, "length", required=True)
    x0 = m.place(el, frame, length)
    r_body = float(m.partial.radius(np.array([x0 + length / 2]))[0]) if m.partial is not None else 0.0
    if is_auto(el, "radius") or el.find("radius") is None:
        s = math.sin(math.pi / count) if count > 2 else 1.0
        ro = r_body * s / (1 - s) if count > 2 and s < 1 else r_body
        if el.find("radius") is None:   # TubeFinSet's constructor: automatic (autoRadius = true)
            m.say(f"{name}: no <radius> in the file; OpenRocket's automatic radius used, {1000 * ro:.1f} mm ("
                  + ("the tubes touching each other and the body)" if count > 2 else "the body's)"))
    else:
        ro = m.length(el, "radius", r_body)
    ri = max(ro - m.length(el, "thickness", 0.0), 0.0)
    density, material = m.material(el)
    roll = math.radians(m.number(el, "angleoffset", m.number(el, "rotation", 0.0)))
    m.out.tube_fins.append(TubeFinSet(name, count, x0, length, ro, ri, r_body, roll,
                                      Structure(density=density, thickness=ro - ri, material=material),
                                      finish=finish(m, el)))
    return [("tube", len(m.out.tube_fins) - 1)], x0
