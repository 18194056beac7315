"""What a recognised mesh is: a whole rocket, a part of one, or an assembly whose parts do not touch.

Only a whole rocket (a pointed nose, a body, fins standing on it) gets a margin verdict. A nose cone, a fin
can or a tube alone, or an exploded view (fins off the body, a nose floating ahead of the tube, a spare part
beside the rocket) keeps the geometry it has, and ``Rocket.incomplete`` says why no verdict can be given; so
does a mesh holding a copy of itself or of a part (``doubled_shells``), whose mass is counted twice, and one
whose fins of a set stand at different stations (``fins.staggered``). A motor modelled as a solid in the
motor tube (``modelled_motor``) is weighed as the mesh's material: it is said.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...model import UNROUND   # Kind.what of a mesh with no one axis: nothing recognised along it is a part
from . import print_aids
from .fins import CLEARANCE, FIN_MIN_CHORD, FIN_MIN_SPAN, ROOT_CLIP, is_fin
from .protrusions import PLATE_RATIO, copies, reference_radius
from .recognise import Recognition
from .stages import stacked

EXPORT_HINT = "export the whole assembled rocket as one file"
ASSEMBLED_HINT = "export the assembled rocket (parts in place, touching) as one file"
NOSE_ALONE = 1.5      # body diameters: less than this behind a nose, and no fins: a nose cone alone
PINCH = 0.2           # of the widest radius: an outline narrowing below it between parts at least half as wide meets
                      # only near a point on the axis (a nose tip on the next part's tail: two EP-R1s end to end, 9 %)
NOT_ROUND = 0.2       # of the body radius: a wider spread of the outline around the axis (10th to 90th
                      # percentile of the rays) is no body of revolution (a 12-sided facet export spreads 3 %,
                      # a hexagon 12 %, a square 33 %); the fins' rays are left out (four fins 2 mm thick on a
                      # 16 mm tube cover 8 % of them, and in a fin can they run its whole length), a lug
                      # covers too few to matter
THIN_CHORD = 0.1      # of the chord: a plate no thicker is thin in Barrowman's sense (his fins are thin airfoils:
                      # thickness small against the chord; model fins run 1–5 %, EP-R1's 0.8 on 60 mm 1.3 %)
POD_HEIGHT = 1.5      # of its width: a protrusion standing out less than this is as round as a pod, not a fin
LUG_WIDTH = (0.4, 0.016)   # a round protrusion no wider than this share of the body diameter and m is a launch guide:
                      # a 1/8 in rod's lug is 4.8 mm across (35 % of a 13.8 mm BT-5), a 1515 rail button 16 mm;
                      # the side pods of test_side_pods_too_thick_for_fins… stand out as wide as 50 %
COARSE = 0.033        # of the body radius: an outline round the axis spreading more (_out_of_round) is a polygon of
                      # under 12 sides (an octagon spreads 5.3 %, a decagon 3.9 %, a 12-gon 2.8 %, a 16-gon 1.5 %):
                      # its fins' roots lie on facets, their edges cut by its corners (an octagon's fins read with a
                      # root chord of 306 for 80, a decagon's as misassembled)
SIDES = 0.36          # a polygon of n sides spreads about SIDES (π/n)² so (the 10th to 90th percentile of its rays)
PLATE_LENGTH = 0.03   # of the rocket's length: an end plate is no longer than this …
PLATE_STEP = 0.1      # … stands out more than this of the body radius inside it, and more than it is thick
PLATE_INSIDE = 4      # stations just inside the plate it is measured against
BASE_LENGTH = 1.0     # of its own width: a base stepping out at the tail is no longer than this (a display stand's
                      # pedestal, 13–30 mm on 40–80 mm; a wider booster or tail tube runs several of its widths)
TWIN = 0.25           # a copy's volume within this of the shell it copies (the facets of a re-export differ)
# Motor diameters, m (NAR / Tripoli standard mounts: 10.5 micro, 13 mini, 18, 24, 29, 38, 54, 75, 98 mm)
MOTOR_DIAMETERS = (0.0105, 0.013, 0.018, 0.024, 0.029, 0.038, 0.054, 0.075, 0.098)
MOTOR_FIT = 0.025     # a shell this close (of the diameter) to one of them is motor-sized
MOTOR_LENGTH = (2.0, 25.0)   # diameters: motors run 2.5 (an Estes 1/2A 13 × 45 mm: 3.5) to 22 (a 54 mm 6XL)
MOTOR_FILL = 0.9      # of its bounding cylinder a solid motor fills (a cylinder cut by a nozzle); a hollow tube
                      # fills a few %, a hexagonal block 83 %, a stepped or tapered plug less
PULLED_OFF = 0.5      # body diameters: at most this much air along the axis between two parts pulled apart, their
                      # shoulder still bridging the joint (a shoulder is about a diameter long); more is a waist:
                      # jorvik's 110 mm tail tube runs 128 mm (0.9 diameters) from the body's step to a ring
RELIEF = 0.002        # m: at most this much air outside a joint seated inside the outline (a recessed rim) is a relief
# A fin-sized plate this wide (of the body radius) or more is no single surface (those read ~0: facet noise).
SURFACE_WIDTH = 0.01
JOINT_SIZE = 0.025    # m across: a seated joint's allowances (its faces touching within CLEARANCE, a RELIEF outside)
                      # hold up to a body this wide and grow in proportion beyond it, as a rocket drawn or printed
                      # larger (scaled in CAD) does: EP-R1's seated nose base has 1.69 mm of air outside on its 25 mm
                      # (6.8 %), dom_rocket_seated's nose pulled 5 mm off 5.25 mm on 49.6 mm (10.6 %; relief 3.97 mm)
EVEN = 0.85           # of the widest air outside a joint, its median in a sector where two faces stand apart evenly
GROOVE = 2.0          # the air outside a joint this many times longer at its outer edge than at its inner, the faces
                      # touching inside: a groove between a part seated on the next and a surface tapering away (a
                      # retainer ring on a boattail's aft face), not the even air of a part pulled off
DOUBLED = 0.75        # of a shell's volume inside other shells: a copy, not a part fitted into another (a fin tab
                      # through the wall, a shoulder in a tube, a glue fillet overlap a few % of theirs)


@dataclass(frozen=True)
class Kind:
    kind: str                    # "whole" | "part" | "exploded"
    what: str                    # "rocket", "nose cone", "fin can", "body tube", "transition", "nose and body", …
    reasons: tuple[str, ...]     # for Rocket.incomplete; empty for a whole rocket


def _gaps(rec: Recognition, t: np.ndarray | None = None) -> list[tuple[float, float]]:
    """Axial stretches with nothing on the axis between parts (x from the nose tip, m): to within the stations'
    spacing, or, given the triangles ``t`` (rocket frame), from where the parts on either side end."""
    r = rec.radius
    inside = np.flatnonzero(r > 0)
    if len(inside) == 0:
        return []
    x = rec.stations.x - rec.stations.x[0]
    empty = np.flatnonzero(r[inside[0]:inside[-1] + 1] <= 0) + inside[0]
    if len(empty) == 0:
        return []
    runs = np.split(empty, np.flatnonzero(np.diff(empty) > 1) + 1)
    dx = float(x[1] - x[0])
    gaps = [(float(x[g[0]] - dx / 2), float(x[g[-1]] + dx / 2)) for g in runs]
    if t is None:
        return gaps
    lo, hi = t[:, :, 0].min(axis=1).astype(float), t[:, :, 0].max(axis=1).astype(float)
    tip = float(lo.min())
    exact = []
    for a, b in gaps:       # the stations' strips: the parts end and begin within a strip of them
        mid = float(rec.stations.x[0]) + 0.5 * (a + b)
        before, after = hi[hi < mid], lo[lo > mid]
        exact.append((float(before.max()) - tip, float(after.min()) - tip) if len(before) and len(after)
                     else (a, b))
    return exact


def _pinch(rec: Recognition) -> tuple[float, float] | None:
    """(x from the nose tip, radius), m: the narrowest station, under PINCH of the widest radius, between the first
    and the last stations at least half as wide as it: two parts meeting only near a point on the axis. A nose tip,
    a probe or a plume at an end lies outside those stations; a gap (nothing on the axis) is ``_gaps``'."""
    r = rec.radius
    wide = np.flatnonzero(r >= 0.5 * float(r.max()))
    if len(wide) < 2:
        return None
    between = np.arange(wide[0], wide[-1] + 1)
    k = between[np.argmin(r[between])]
    if r[k] >= PINCH * float(r.max()):
        return None
    return float(rec.stations.x[k] - rec.stations.x[0]), float(r[k])


def _floating_fins(rec: Recognition) -> list[float]:
    """For each fin-sized plate standing off the body, how far (m) its inner edge is from the body surface."""
    base = reference_radius(rec.radius)
    r_max = float(rec.radius.max())
    out = []
    for p in rec.protrusions:
        r_b = float(np.median(base[p.stations]))
        if is_fin(p, r_max) and p.inner - r_b > CLEARANCE + ROOT_CLIP * r_b:   # (fins.CLEARANCE)
            out.append(p.inner - r_b)
    return out


def _unmeasured_fins(rec: Recognition) -> tuple[int, float]:
    """Fin-sized plates that are in no fin set (their outline could not be cut from the mesh), and their median
    tangential width (m; about 0 for a single surface)."""
    members = {i for m in rec.fin_members for i in m}
    r_max = float(rec.radius.max())
    left = [p.width for i, p in enumerate(rec.protrusions) if i not in members and is_fin(p, r_max)]
    return len(left), float(np.median(left)) if left else 0.0


def _thick_fins(rec: Recognition) -> str | None:
    """Rotational copies standing out and running as far as fins, but too thick to be read as plates: a fin
    set Barrowman's thin-plate fins do not model (left out, the margin would be that of a finless body)."""
    r_max = float(rec.radius.max())
    base = reference_radius(rec.radius)
    dx = float(rec.stations.x[1] - rec.stations.x[0])
    for group in copies(rec.protrusions, dx):
        ps = [rec.protrusions[i] for i in group]
        if any(p.plate or p.height < FIN_MIN_SPAN * r_max or p.x1 - p.x0 < FIN_MIN_CHORD * r_max for p in ps):
            continue
        width = float(np.median([p.width for p in ps]))
        diameter = 2 * float(np.median(base[ps[0].stations]))
        round_ = ps[0].height < POD_HEIGHT * width
        if round_ and width <= min(LUG_WIDTH[0] * diameter, LUG_WIDTH[1]):   # lugs at several rolls, not a fin set
            continue
        pods = "side pods or blisters (as wide as they stand out), or " if round_ else ""
        chord = ps[0].x1 - ps[0].x0
        said = (f"{len(ps)} protrusions {width * 1000:.1f} mm thick, as thick as {width / diameter:.0%} of the body "
                f"diameter, standing out {ps[0].height * 1000:.1f} mm along {chord * 1000:.1f} mm: ")
        if width <= THIN_CHORD * chord and not round_:   # thin by Barrowman's measure (the chord's), low for a plate
            return (f"{said}strakes or low fins, thin against their chord ({width / chord:.1%}) but standing out "
                    f"less than {PLATE_RATIO:g} times their thickness, are not read as fins (a mesh's fins are plates "
                    "standing out further), and their lift is not in the CP; give them in a design file as a "
                    "[[fins]] set")
        return f"{said}{pods}fins this thick are not modelled (Barrowman's fins are thin plates)"
    return None


def _out_of_round(rec: Recognition) -> float:
    """The median over the body's stations of the outline's spread around the axis, in body radii, on the
    rays no fin stands on."""
    inside = rec.radius > 0
    if not inside.any():
        return 0.0
    envelope = rec.envelope.astype(float)
    r_max = float(rec.radius.max())
    for p in rec.protrusions:
        if is_fin(p, r_max):
            envelope[np.ix_(p.stations, p.bins)] = np.nan
    lo, hi = np.nanpercentile(envelope[inside], [10, 90], axis=1)
    return float(np.median((hi - lo) / rec.radius[inside]))


def end_plate(rec: Recognition) -> str | None:
    """A thin plate across the axis at the aft end or the front (a print brim, a base plate, a stand): the
    profile steps out and the mesh ends within a length shorter than PLATE_LENGTH of the rocket and than the
    step itself. Barrowman would read it as a flare whose width becomes the reference diameter (an aft one
    moves the CP far aft), so it is described for ``Rocket.incomplete``; a real flare or a motor retainer's
    lip is longer than it stands out."""
    inside = np.flatnonzero(rec.radius > 0)
    if len(inside) < 4 * PLATE_INSIDE:
        return None
    r = rec.radius[inside[0]: inside[-1] + 1]
    dx = float(rec.stations.x[1] - rec.stations.x[0])
    most = max(1, int(PLATE_LENGTH * len(r)))
    for where, run in (("at the tail", r[::-1]), ("at the front", r)):
        for k in range(1, most + 1):     # the plate: the first k stations from that end
            step = float(run[:k].min() - run[k: k + PLATE_INSIDE].max())
            # its inner face lies between its last station and the next: within (k ± ½) strips of the end
            thickness = (k + 0.5) * dx
            if step > max(PLATE_STEP * float(run[k: k + PLATE_INSIDE].max()), thickness):
                return (f"a plate at most {thickness * 1000:.1f} mm thick, {2 * float(run[:k].max()) * 1000:.1f} mm "
                        f"across, {where}: a print brim or a stand? It would be modelled as a flare (its width the "
                        "reference diameter); remove it from the export")
    return None


def tail_base(rec: Recognition) -> str | None:
    """A part at the tail wider than the whole body ahead of it, reached across a face (the profile rising more
    than it runs, steeper than 45°) and running to the aft end within BASE_LENGTH of its own width: a display
    stand's pedestal or base left in the export, too thick for ``end_plate``. Barrowman's (1967) transition term is
    for a body widening gradually; read so, its width became the reference diameter and its face a flare's lift,
    the CP moving aft (EP-R1 on a 13 × 50 mm ring: 347.5 mm for 320.5, GO at 1.06 cal for NO-GO at 0.86). A real
    flare widens gradually, a boat tail's retainer stays inside the body's width, a booster runs longer."""
    body = [s for s in rec.body if s.length > 0]
    for k, step in enumerate(body):
        ahead = max((max(s.r_fore, s.r_aft) for s in body[:k]), default=0.0)
        behind = body[k:]
        base = min(min(s.r_fore, s.r_aft) for s in behind[1:]) if len(behind) > 1 else step.r_aft
        rise = step.r_aft - step.r_fore
        if (step.kind != "transition" or ahead <= 0 or rise <= step.length
                or base <= (1.0 + PLATE_STEP) * ahead or step.r_aft < base):
            continue
        length = rec.length - step.x0
        width = 2.0 * max(max(s.r_fore, s.r_aft) for s in behind)
        if length <= BASE_LENGTH * width:
            return (f"a part {width * 1000:.1f} mm across and {length * 1000:.1f} mm long at the tail, wider than "
                    f"the {2 * ahead * 1000:.1f} mm body ahead of it and stepping out to it across a face: a stand "
                    "or display base? It would be modelled as a flare (its width the reference diameter, moving the "
                    "CP aft); remove it from the export")
    return None


def doubled_shells(label: np.ndarray, t: np.ndarray, rays, scale: float, unit: str) -> tuple[str, ...]:
    """For ``Rocket.incomplete``: closed shells most of whose volume another shell also encloses (a copy of
    the rocket, or a part exported twice in the same place, whatever its triangulation): the mesh's volume
    integral counts that volume twice, so its mass and CG are no rocket's. ``label``: each triangle's shell
    (``shells.labels``), ``t``: the triangles in the rocket frame (m), ``rays`` cast through them (``shells.rays``),
    ``scale`` the metres of ``unit``."""
    from . import shells

    volume, overlapped = shells.overlaps(rays, int(label.max()) + 1)
    # a shell of no volume (two coincident faces paired up where two shells touch) is none of them
    enclosed = np.flatnonzero((overlapped > DOUBLED * volume) & (volume > 1e-3 * volume.sum()))
    # A copy: what encloses it is a shell of its size (or a second layer of its own), not a bigger part it is
    # set into (a retainer's lip into a body drawn solid, a motor drawn solid inside it).
    copies = [s for s in enclosed
              if any(shells.shared(rays, s, o) > DOUBLED * volume[s] for o in enclosed
                     if o == s or abs(volume[o] / volume[s] - 1.0) <= TWIN)]
    pair = _nested(label, t, rays, enclosed, copies, volume)
    if not copies and pair is None:
        return ()
    listed = copies or [pair[0]]      # (an inner wall alone: no copy of its size, the part around it thick)
    x = t[:, :, 0]
    said = []
    for s in listed[:3]:
        mine = label == s
        said.append(f"{float(x[mine].min()) / scale:.4g}–{float(x[mine].max()) / scale:.4g} {unit} from the nose, "
                    f"{overlapped[s] / volume[s]:.0%} of it enclosed twice")
    more = f", and {len(listed) - 3} more" if len(listed) > 3 else ""
    shells_with_volume = int(np.count_nonzero(volume > 1e-6 * volume.sum()))
    cause = ("a copy of the rocket or a part exported twice, its mass counted twice; delete the copy in CAD and "
             "export again")
    if not copies:   # no copy: a part drawn solid inside one drawn solid is the other reading (weighed as their union)
        cause = ("a part drawn solid inside another drawn solid (a weight in a solid nose) reads so too, its "
                 "material taken for the other's: give --mass and --cg")
    if pair is not None:
        inner, outer = (f"{float(x[label == k].min()) / scale:.4g}–{float(x[label == k].max()) / scale:.4g} {unit}"
                        for k in pair)
        cause = (f"the shell at {inner} lies wholly inside the one at {outer}: a hollow part's inner wall exported as "
                 "its own shell with its faces the wrong way (normals outward, a solid, not a cavity) reads so; flip "
                 "that wall's normals or export the part as one solid; else " + cause)
    return (f"{len(listed)} of the mesh's {shells_with_volume} shells occupy the same space as another "
            f"({'; '.join(said)}{more}): {cause}",)


NESTED = 0.99   # of a shell's volume inside a bigger one: wholly inside it (the rays' cells blur its surface a little)
WALL = 0.02     # of the inner shell's volume: the least the outer encloses beyond it (a copy re-exported differs less)
FILLS = 0.4     # of the outer's solid on the rays through the inner: an inner wall, the part around it a wall thick (a
                # 40 mm cone nose shelled 2.5 mm: 0.65; 5 mm: 0.5 by hand), not a part set deep into a bigger one
                # drawn solid (a 60 mm shoulder in the Alpha's solid 270 mm body: 0.25)


def _nested(label: np.ndarray, t: np.ndarray, rays, enclosed, copies, volume: np.ndarray) -> tuple[int, int] | None:
    """(inner, outer): a shell of ``enclosed`` wholly inside another (``doubled_shells``), both closed and outward,
    the outer bigger by a wall and reaching beyond it along the axis and around it, and one of ``copies`` or
    filled by it (FILLS, along the rays through it): the inner wall of a hollow part written outward (a solid where
    its cavity is), not a copy of it. None: no such pair. (Only an outer among the copies was asked before: a nose
    shelled 2.5 mm, its inner wall 61 % of its volume, was weighed solid as their union, GO for NO-GO.)"""
    from . import shells

    count = int(label.max()) + 1
    p = np.asarray(t, dtype=np.float64)
    lo, hi = np.full(count, np.inf), np.full(count, -np.inf)
    np.minimum.at(lo, label, p[:, :, 0].min(axis=1))
    np.maximum.at(hi, label, p[:, :, 0].max(axis=1))
    reach = np.zeros(count)
    np.maximum.at(reach, label, np.hypot(p[:, :, 1], p[:, :, 2]).max(axis=1))
    for s in enclosed:
        around = np.flatnonzero((lo <= lo[s]) & (hi >= hi[s]) & (reach > reach[s])
                                & (volume >= (1.0 + WALL) * volume[s]))
        for o in around:
            if o == s or shells.shared(rays, s, o) < NESTED * volume[s]:
                continue
            if o in copies or shells.filled(rays, s, o) >= FILLS:
                return int(s), int(o)
    return None


def modelled_motor(label: np.ndarray, t: np.ndarray, rec: Recognition, material: str,
                   weighed: bool = False) -> str | None:
    """For ``Rocket.warnings``: a closed shell that is a solid cylinder of a motor's size on the axis, inside the
    body (a wider body around most of its length) and ending within a body diameter of the aft end: the motor
    casing a CAD export includes. It is weighed as ``material`` (a loaded motor is about as dense as a plastic,
    so the mass is near), but a motor given as well (--motor, a [motor] table) is then counted twice. In mm, as
    the recognition's notes are (the motor sizes are). ``weighed``: the mass is --mass, the rocket as weighed,
    spread over the volume: the motor given beside it counts once, but a share of that mass sits in its place."""
    t = np.asarray(t, dtype=np.float64)
    count = int(label.max()) + 1
    volume = np.bincount(label, weights=np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])) / 6.0,
                         minlength=count)
    body_x = rec.stations.x - rec.stations.x[0]
    r_body = float(rec.radius.max())
    order = np.argsort(label, kind="stable")     # each shell's triangles together, sorted once
    starts = np.searchsorted(label[order], np.arange(count + 1))

    def shell(k: int) -> np.ndarray:
        return t[order[starts[k]:starts[k + 1]]]

    def extent(k: int) -> tuple[float, float, float]:
        p = shell(k).reshape(-1, 3)
        return float(p[:, 0].min()), float(p[:, 0].max()), float(np.hypot(p[:, 1], p[:, 2]).max())
    cavities = [(o, *extent(o)) for o in np.flatnonzero(volume < 0)]
    found = []
    for s in np.flatnonzero(volume > 0):
        x0, x1, r_max = extent(s)
        if x1 < rec.length - 2.0 * r_body:
            continue
        p = shell(s).reshape(-1, 3)
        r = _casing_radius(shell(s))   # a casing's thrust ring or flange, a few mm of it, is not its size
        d, length = 2.0 * r, x1 - x0
        motor = min(MOTOR_DIAMETERS, key=lambda m: abs(m - d))
        off_axis = float(np.abs(p[:, 1:].max(axis=0) + p[:, 1:].min(axis=0)).max()) / 2.0
        if abs(d - motor) > MOTOR_FIT * motor or not MOTOR_LENGTH[0] * d <= length <= MOTOR_LENGTH[1] * d \
                or off_axis > 0.05 * r:
            continue
        # the cavities it holds (inward shells within it): a tube drawn as an outer and an inner surface
        inner = [o for o, c0, c1, cr in cavities if c0 >= x0 and c1 <= x1 and cr <= r_max]
        if (volume[s] + volume[inner].sum()) < MOTOR_FILL * math.pi * r * r * length:
            continue
        along = (body_x >= x0) & (body_x <= x1)
        fore = along & (body_x <= x0 + 0.1 * length)
        if np.count_nonzero(rec.radius[along] > 1.03 * r) < 0.5 * np.count_nonzero(along) or \
                not np.all(rec.radius[fore] > 1.03 * r):
            continue       # the body's own outside (a small rocket's solid body, a sleeve over its aft end), not a
            #                part inside it: a motor's fore end is always inside the body
        found.append((x1, x0, d, motor))
    if not found:
        return None
    x1, x0, d, motor = max(found)     # the aft-most (the file's order of shells says nothing)
    found = (f"a closed shell, a solid cylinder {d * 1000:.3g} mm across and {(x1 - x0) * 1000:.3g} mm long at "
             f"{x0 * 1000:.4g}–{x1 * 1000:.4g} mm from the nose, inside the aft body, has the size of a motor "
             f"({motor * 1000:g} mm): a motor modelled in the export?")
    if weighed:   # --mass: the rocket as weighed (without its motor, which is given beside it)
        return (f"{found} --mass is spread over the whole volume, this solid's share too: part of the airframe's "
                "mass is placed where the motor is (its CG too, unless --cg gives the balance point); delete the "
                "motor from the export")
    return (f"{found} It is weighed in '{material}', and a motor given "
            "as well (--motor, or [motor] in --with) is counted twice, its mass and CG wrong; delete the motor from "
            "the export (and give it with --motor), or leave out --motor and give the rocket's weighed mass with "
            "--mass")


def _casing_radius(tri: np.ndarray) -> float:
    """The radius most of a shell's side stands at: the area-weighted median of its side faces' (normal within 25°
    of radial) centroid radii. A solid cylinder's own; a flange or a nozzle recess moves it little."""
    c = tri.mean(axis=1)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = np.linalg.norm(n, axis=1)
    rc = np.hypot(c[:, 1], c[:, 2])
    radial = np.abs(n[:, 1] * c[:, 1] + n[:, 2] * c[:, 2]) > 0.9 * area * np.maximum(rc, 1e-12)
    if not radial.any():
        return 0.0
    order = np.argsort(rc[radial])
    weight = np.cumsum(area[radial][order])
    return float(rc[radial][order][np.searchsorted(weight, 0.5 * weight[-1])])


def apart_shells(t: np.ndarray, rays, rec: Recognition, scale: float, unit: str,
                 notes: list[str] | None = None) -> tuple[str, ...]:
    """For ``Rocket.incomplete`` (an exploded view): two shells whose faces stand more than CLEARANCE apart along
    the axis all round it, with air open to the outside between them (a nose pulled a few mm off its tube, its
    shoulder still in the bore, so that nothing is missing on the axis). ``rays``: ``shells.rays`` through the
    triangles ``t`` (rocket frame, m), ``rec`` their recognition; a fin (one roll angle) or a bulkhead inside a
    tube (not outside) is none, nor a groove where two parts meet (it narrows to nothing). Only the stretches
    outside the body's outline along them count (a shoulder's radius, across the joint): the shortest of the
    two shells' stretches anywhere was asked before, and one inside the bore (0.25 mm between a shoulder's end
    and a ledge of the payload tube) hid a nose pulled 5 to 14.5 mm off a real assembly; so did the air in a
    tube's chamfered mouth, outside the outline where it is read between two stations across the step. Air longer than
    PULLED_OFF body diameters is a waist (dom_rocket_seated's 44 mm tube, 187 mm long between wider parts), not a
    part pulled off: its shoulder would have left the bore, and the parts stand apart on the axis (``_gaps``). A seated
    joint's allowances grow with a body wider than JOINT_SIZE (EP-R1 scaled to 120 % was "exploded" by a fixed 2 mm).
    The air quoted is the least met all round (``_all_round``): the closest sector's was a ridge's, less the
    further the part was pulled (dom_rocket_seated's nose 8 mm off: 0.407 mm, not 8.25). A seated
    joint read as a relief, with more air outside than a fit's clearance, is put in ``notes`` (a nose 3 mm short
    of home: read in place, but said). With no such air outside, a part fitted into or over the next and standing off
    it inside the outline all round is one too (``_socket_gap``: a fin can pulled aft off the tube it sleeves)."""
    from . import shells

    x_body = rec.stations.x
    waist = PULLED_OFF * 2.0 * float(rec.radius.max())   # longer: a narrower tube between two wider parts
    grown = max(1.0, 2.0 * float(rec.radius.max()) / JOINT_SIZE)   # a seated joint drawn larger: its fit and relief
    touching, relief = CLEARANCE * grown, RELIEF * grown
    found, relieved = [], []
    last = len(x_body) - 1
    for rows in shells.facing(rays).values():
        y, z = rays.across(rows[:, 2].astype(np.int64)).T
        # the body's radius along the air: at the first and last stations within it, or, none within, at those on
        # either side (an air shorter than a station's strip, where the outline steps, is not seen outside it)
        first = np.searchsorted(x_body, rows[:, 1], side="right").clip(0, last)
        end = (np.searchsorted(x_body, rows[:, 1] + rows[:, 0], side="left") - 1).clip(0, last)
        end = np.where(end >= first, end, first)
        first = np.where(end > first, first, (first - 1).clip(0))
        inner = np.maximum(rec.radius[first], rec.radius[end])
        out = (rows[:, 3] > 0) & (np.hypot(y, z) > inner) & (rows[:, 0] <= waist)
        if not out.any():
            continue
        # the closest the two come in each twelfth of the way round, and the least of those in 9 of them: all round
        # the axis (a fin's edge facing another part is not), a feature in a few (a fillet nested in a chamfer)
        sector = np.floor((np.arctan2(z[out], y[out]) + math.pi) / (math.pi / 6)).astype(int) % 12
        closest, widest = np.full(12, np.inf), np.zeros(12)
        np.minimum.at(closest, sector, rows[out, 0])
        np.maximum.at(widest, sector, rows[out, 0])
        closest[~np.isfinite(closest)] = 0.0             # no air there
        gap, opening = float(np.sort(closest)[::-1][8]), float(np.sort(widest)[::-1][8])
        even = _evenly_apart(rows[out, 0], sector, widest)
        if gap <= CLEARANCE and even and opening > CLEARANCE:   # a ridge by the joint came closer in a few sectors
            gap = opening
        if gap <= CLEARANCE:
            continue
        gap = float(closest[closest >= gap - CLEARANCE].min())    # the joint's closest, of the sectors it is in
        near = out & (rows[:, 0] >= gap) & (rows[:, 0] <= gap + CLEARANCE)
        # the faces seated inside the outline, all round, where the air ends, and the air outside no longer than a
        # relief: a seated joint (EP-R1's nose base, recessed 0.35 mm deep and about a mm along outside its fit of
        # 0.25 mm), not a part pulled off (dom_rocket_seated 5 mm off: 5.25 mm, a shoulder's ridge in the mouth)
        joint = rows[near, 1] + rows[near, 0]
        seated = (rows[:, 0] <= touching) & (np.hypot(y, z) < inner) \
            & (rows[:, 1] >= joint.min() - touching) & (rows[:, 1] <= joint.max() + touching)
        seated = len(np.unique(np.floor((np.arctan2(z[seated], y[seated]) + math.pi) / (math.pi / 6)).astype(int)
                               % 12)) >= 9
        if seated and opening <= relief:
            if opening > touching:   # in place, but air the user sees: said (a nose 3 mm short of home was silent)
                relieved.append((float(np.median(rows[near, 1])), opening))
            continue
        if not even and _seated_groove(rows, y, z, joint, gap, closest, widest):
            continue
        air = _all_round(rows[out, 0], sector, gap)
        faces = None if seated else _faces_apart(rows, y, z, inner, joint, touching)
        faces = faces if faces is not None and touching < faces < air else None
        found.append((float(np.median(rows[near, 1])), air, seated, faces))
    across = f"on a body {2.0 * float(rec.radius.max()) / scale:.3g} {unit} across"
    if notes is not None:
        notes.extend(f"a joint at x = {x / scale:.4g} {unit} has {air / scale:.3g} {unit} of air outside all round, "
                     f"its faces seated inside the outline: read as a relief (a recessed rim: at most "
                     f"{relief / scale:.2g} {unit} {across}), the parts in place; if a part is not pushed home "
                     "(a nose short of its tube), seat it in CAD: the length and the CP are read as drawn"
                     for x, air in sorted(relieved))
    if not found:
        socket = _socket_gap(rays, rec, touching, waist)
        if socket is None:
            if notes is not None:
                notes.extend(_pushed_in(t, rays, rec, touching, scale, unit))
            return ()
        x, gap = socket
        return (f"an exploded assembly: the parts stand apart along the axis ({gap / scale:.3g} {unit} of air between "
                f"two shells at x = {x / scale:.4g} {unit}, all round it inside the outline, where one fits into the "
                "other: a part pulled off the next, the gap hidden in its socket; a fit's clearance is at most "
                f"{touching / scale:.2g} {unit}); {ASSEMBLED_HINT}",)
    x, gap, seated, faces = min(found)       # the foremost joint (the file's order of shells says nothing)
    allowed = (f"a fit's clearance is at most {CLEARANCE / scale:.2g} {unit}" if not seated else
               f"seated, with more air outside than a relief: a relief's is at most {relief / scale:.2g} {unit} "
               f"{across}")
    # the air outside a recessed rim is the recess's and the pull's: the faces inside, closer, say how far apart the
    # parts are (EP-R1's nose 0.3 mm short of home: 1.43 mm outside, said as a 1.43 mm pull; its faces 0.57 mm)
    where = "" if faces is None else f" outside the outline, their faces inside it {faces / scale:.3g} {unit} apart"
    return (f"an exploded assembly: the parts stand apart along the axis ({gap / scale:.3g} {unit} of air between "
            f"two shells at x = {x / scale:.4g} {unit}, all round it{where}: a part pulled off the next"
            f"{', or not pushed home' if faces is not None else ', its shoulder showing'}; {allowed}); "
            f"{ASSEMBLED_HINT}",)


def _socket_gap(rays, rec: Recognition, touching: float, waist: float) -> tuple[float, float] | None:
    """(where it starts, how long) the air along the axis inside the body's outline between two shells that overlap
    along it, one fitted into the other, where they come no nearer than ``touching`` in 9 of the 12 sectors round
    the axis: a part pulled off the one it fits into or over, the gap hidden in the socket, none outside (a fin can
    sleeved over a tube's end pulled 5 mm aft: its rim still over the tube, the tube's end 5 mm off the can's
    floor). Seated, such parts touch along the axis all round (dom_rocket_seated's joints), or stand a fit apart
    (EP-R1's nose: 0.25-0.33 mm). The foremost such joint; None where there is none."""
    from . import shells

    x_body, last = rec.stations.x, len(rec.stations.x) - 1
    extent = {int(k): (float(rays.x[rays.shell == k].min()), float(rays.x[rays.shell == k].max()))
              for k in np.unique(rays.shell)}
    found = []
    for (a, b), rows in shells.facing(rays).items():
        lo, hi = max(extent[a][0], extent[b][0]), min(extent[a][1], extent[b][1])
        if hi - lo <= touching:      # they do not overlap along the axis: no fit of one into the other
            continue
        y, z = rays.across(rows[:, 2].astype(np.int64)).T
        station = np.searchsorted(x_body, rows[:, 1], side="right").clip(0, last)
        joint = (np.hypot(y, z) < rec.radius[station]) & (rows[:, 1] <= hi + touching) \
            & (rows[:, 1] + rows[:, 0] >= lo - touching)
        sharing = _shared_along(rays, a, b)[rows[:, 2].astype(np.int64)] > touching
        if _sectors(y, z, joint & sharing & (rows[:, 0] > touching)) >= 9:
            continue         # one's end pushed through the other's wall, into a cavity beyond it
        joint &= ~sharing    # a socket drawn tighter than its tube: its sleeve's rays neither touch nor stand apart
        if not joint.any():
            continue
        sector = np.floor((np.arctan2(z[joint], y[joint]) + math.pi) / (math.pi / 6)).astype(int) % 12
        closest = np.full(12, np.inf)
        np.minimum.at(closest, sector, rows[joint, 0])
        apart = np.isfinite(closest) & (closest > touching) & (closest <= waist)
        if np.count_nonzero(apart) >= 9:
            gap = float(np.sort(closest[apart])[::-1][8])       # the least met in 9 sectors
            near = joint & (rows[:, 0] >= gap - touching) & (rows[:, 0] <= gap + touching)
            found.append((float(np.median(rows[near, 1])), gap))
    return min(found) if found else None


def _pushed_in(t: np.ndarray, rays, rec: Recognition, touching: float, scale: float, unit: str) -> list[str]:
    """For the warnings: two shells that share solid more than ``touching`` deep along the axis all round it (9 of
    12 sectors) and touch on no other rays all round: one pushed into the next, its mate off in CAD (a nose 3 mm into
    its tube: the rocket 3 mm shorter than seated, 3.480 cal for dom_rocket_seated's 3.498; its fin can 6 mm onto
    the fuselage 3.424). Read as drawn (the overlap a few tenths of a % of the volume, weighed twice under
    union.UNION_MIN), but said. A socket drawn tighter than its tube shares solid along its sleeve and touches at its
    floor: seated, not said."""
    from . import shells

    x_body, last = rec.stations.x, len(rec.stations.x) - 1
    extent = {int(k): (float(rays.x[rays.shell == k].min()), float(rays.x[rays.shell == k].max()))
              for k in np.unique(rays.shell)}
    tip = float(t[:, :, 0].min())

    def part(k: int) -> str:     # by where it lies (its crossed triangles' extent), the one at the tip the nose
        x = t[rays.tri[rays.shell == k], :, 0]
        x0, x1 = (float(x.min()) - tip) / scale, (float(x.max()) - tip) / scale
        return f"the nose (to x = {x1:.4g} {unit})" if x0 * scale <= touching else \
            f"the part at x = {x0:.4g}–{x1:.4g} {unit}"

    said = []
    for (a, b), rows in shells.facing(rays).items():
        lo, hi = max(extent[a][0], extent[b][0]), min(extent[a][1], extent[b][1])
        if hi - lo <= touching:
            continue
        deep = _shared_along(rays, a, b)
        sharing = np.flatnonzero(deep > touching)
        y, z = rays.across(sharing).T
        copy = deep.sum() > DOUBLED * min(_along(rays, a), _along(rays, b))     # doubled_shells' to say
        if copy or _sectors(y, z, np.ones(len(sharing), bool)) < 9:
            continue
        ry, rz = rays.across(rows[:, 2].astype(np.int64)).T
        station = np.searchsorted(x_body, rows[:, 1], side="right").clip(0, last)
        seated = (np.hypot(ry, rz) < rec.radius[station]) & (rows[:, 0] <= touching) \
            & (deep[rows[:, 2].astype(np.int64)] <= touching) & (rows[:, 1] >= lo - touching) \
            & (rows[:, 1] <= hi + touching)
        if _sectors(ry, rz, seated) >= 9:
            continue
        fore, aft = sorted((a, b), key=lambda k: extent[k])
        push = float(np.median(_pushed_along(rays, fore, aft))) / scale
        said.append(f"parts pushed into each other: {part(fore)} and {part(aft)} share solid all round, about "
                    f"{push:.2g} {unit} deep along the axis (the one pushed that far into the other), where seated "
                    f"parts touch (within {touching / scale:.2g} {unit}): a mate off in CAD? the rocket's length and "
                    "its parts' places are read as drawn, not as seated; seat the parts in CAD")
    return said


def _pushed_along(rays, fore: int, aft: int) -> np.ndarray:
    """Per ray where shells ``fore`` and ``aft`` (by where they lie along the axis) first both enclose it: how far
    the fore one's solid there runs past where the aft one's begins, the push that would part them on that ray. The
    solid they share is no push where one's end goes through the other's wall into a cavity beyond: dom_rocket_seated's
    fin can 3 or 6 mm further onto the fuselage, the tube's end through the can's 2 mm ledge, shared 2 mm either way."""
    own_f, _ = rays.runs(np.where(rays.shell == fore, rays.step, 0))
    own_a, _ = rays.runs(np.where(rays.shell == aft, rays.step, 0))
    both = np.flatnonzero((own_f >= 1) & (own_a >= 1))
    _, first = np.unique(rays.ray[both], return_index=True)
    first = both[first]
    ends = np.flatnonzero((rays.shell == fore) & (own_f == 0))                     # the fore solid's ends …
    starts = np.flatnonzero((rays.shell == aft) & (rays.step > 0) & (own_a == 1))  # … and the aft solid's starts
    end = ends[np.searchsorted(ends, first, side="right").clip(max=len(ends) - 1)]
    start = starts[(np.searchsorted(starts, first, side="right") - 1).clip(min=0)]
    return rays.x[end] - rays.x[start]


def _along(rays, k: int) -> float:
    """The length of the rays shell ``k`` encloses, summed (its volume over the rays' cell)."""
    own, length = rays.runs(np.where(rays.shell == k, rays.step, 0))
    return float(length[own >= 1].sum())


def _shared_along(rays, a: int, b: int) -> np.ndarray:
    """Per ray, how far along it shells ``a`` and ``b`` both enclose. Where that is more than a fit's clearance on
    the rays of the air between them, in 9 of 12 sectors, one's end is pushed through the other's wall, not pulled
    off it: dom_rocket_seated's fin can pushed 3 mm further onto the fuselage, the tube's end through the can's 2 mm
    ledge into its cavity, read "10 mm of air … hidden in its socket", exploded. Asked of every ray, as it was, a
    socket drawn tighter than its tube (sharing solid all round along its sleeve) read as pushed, and on those rays
    as touching: a fin can 3 mm off the tube's end read whole, 1.55 cal for 1.536 seated (drawn loose: exploded)."""
    own_a, length = rays.runs(np.where(rays.shell == a, rays.step, 0))
    own_b, _ = rays.runs(np.where(rays.shell == b, rays.step, 0))
    both = (own_a >= 1) & (own_b >= 1)
    deep = np.zeros(int(rays.ray.max(initial=0)) + 1)
    np.add.at(deep, rays.ray[both], length[both])
    return deep


def _sectors(y: np.ndarray, z: np.ndarray, which: np.ndarray) -> int:
    """In how many of the 12 sectors round the axis the rays at ``y``, ``z`` marked ``which`` lie."""
    return len(np.unique(np.floor((np.arctan2(z[which], y[which]) + math.pi) / (math.pi / 6)).astype(int) % 12))


def _faces_apart(rows: np.ndarray, y: np.ndarray, z: np.ndarray, inner: np.ndarray, joint: np.ndarray,
                 touching: float) -> float | None:
    """The air along the axis within which two shells' faces come, inside the body's outline at their joint (its x
    ``joint``, where the air outside ends), in 9 of the 12 sectors round the axis: how far a part seated there
    stands off the next (EP-R1's nose 0.3 mm short of home: 0.57 mm, its fit 0.25, where the air outside its
    recessed rim is 1.43 mm). None: they face each other there in fewer sectors."""
    inside = (np.hypot(y, z) < inner) & (rows[:, 1] + rows[:, 0] >= joint.min() - touching) \
        & (rows[:, 1] + rows[:, 0] <= joint.max() + touching)
    if not inside.any():
        return None
    sector = np.floor((np.arctan2(z[inside], y[inside]) + math.pi) / (math.pi / 6)).astype(int) % 12
    closest = np.full(12, np.inf)
    np.minimum.at(closest, sector, rows[inside, 0])
    least = float(np.sort(closest)[8])     # (the 9th least: met in 9 sectors)
    return least if np.isfinite(least) else None


def _evenly_apart(air: np.ndarray, sector: np.ndarray, widest: np.ndarray) -> bool:
    """Whether the air outside a joint (``air``, its rays' ``sector``) is mostly its widest in 9 of the 12 sectors
    (a median at least EVEN of it): two faces standing apart evenly, a part pulled off (dom_rocket_seated's nose
    6-13 mm off: 0.91-1.0), not a groove widening outward (a ring on a tapering boattail's face: 0.56-0.73), nor cut
    short by a ridge or step of the faces, which comes closer only along a few rays (0.23 mm of 11 pulled)."""
    even = [np.median(air[sector == k]) >= EVEN * widest[k] for k in range(12) if widest[k] > 0]
    return int(np.count_nonzero(even)) >= 9


def _all_round(air: np.ndarray, sector: np.ndarray, gap: float) -> float:
    """The least air along the axis met (to within CLEARANCE) in 9 of the 12 sectors round it: the parts' own
    faces apart, not a feature's (a shoulder's helical thread coming out of the mouth meets it at a different
    air in each sector); ``gap`` if none. ``air``: the rays' air outside the outline, ``sector`` theirs."""
    for v in np.unique(air[air > CLEARANCE]):
        if len(np.unique(sector[(air >= v) & (air <= v + CLEARANCE)])) >= 9:
            return float(v)
    return gap


def _seated_groove(rows: np.ndarray, y: np.ndarray, z: np.ndarray, joint: np.ndarray, gap: float,
                   closest: np.ndarray, widest: np.ndarray) -> bool:
    """Whether the air between two shells (``apart_shells``'s rows of one pair, their rays at ``y``, ``z``) is a
    groove: their faces touch along the axis all round (9 of 12 sectors) within ``gap`` of where the air ends
    (``joint``), and in 9 sectors the air outside widens outward GROOVE-fold (``closest`` … ``widest``). A 3.2 mm
    ring r 14.5–20 mm on a boattail's 17 mm aft face touches it over a 2.5 mm annulus; beyond 17 mm the boattail
    tapers away from it, 3.1 mm of air at the first ray outside the outline, 15 mm at 20 mm: no part pulled off,
    whose faces stand apart evenly (a nose 2 mm off: 2 mm at every radius) and touch nowhere along the axis."""
    touch = (rows[:, 0] <= 0.0) & (rows[:, 1] >= joint.min() - gap) & (rows[:, 1] <= joint.max() + gap)
    touched = np.unique(np.floor((np.arctan2(z[touch], y[touch]) + math.pi) / (math.pi / 6)).astype(int) % 12)
    return len(touched) >= 9 and np.count_nonzero((closest > 0) & (widest >= GROOVE * closest)) >= 9


def stray_shells(label: np.ndarray, t: np.ndarray, rec: Recognition, scale: float, unit: str,
                 along: np.ndarray) -> tuple[tuple[str, ...], np.ndarray]:
    """For ``Rocket.incomplete`` (an exploded view), and the shells it names: shells (``label``, closed or not)
    wholly outside the body's outline (its own radius at each corner's station) further than CLEARANCE (a glue
    line) from every other shell, to within the gap's measurement and the body's facets (``_chord_error``) (a
    spare fin lying on the print plate beside the rocket, a loose lug or cube a few mm off its side): no part of
    it, though weighed into it. A fin pushed into a slot, or standing on the body, touches it (and a fin standing
    off it is an exploded view already); a part inside the outline (a motor in its tube's bore) may stand free.
    1/4 of the body radius was asked before (a 2 mm lug 2 mm off rt_demo's tube was read as part of it), then the
    body's widest radius: a lug 2.5 mm off dom_rocket_seated's 44 mm tube, inside its 49.6 mm payload's radius.
    ``along``: the shells ``detached_ends`` names (wholly ahead of the nose tip or behind the aft end)."""
    from . import shells

    # the body's own radius where each corner stands, beyond its ends the nearest end's (reference_radius)
    x = t[:, :, 0].astype(float)
    station = np.clip(np.rint((x - rec.stations.x[0]) / (rec.stations.x[1] - rec.stations.x[0])), 0,
                      len(rec.stations.x) - 1).astype(np.int64)
    body = reference_radius(rec.radius)
    clear = (np.hypot(t[:, :, 1], t[:, :, 2]) - body[station]).min(axis=1)   # < 0: inside the outline
    count = int(label.max()) + 1
    nearest = np.full(count, np.inf)
    np.minimum.at(nearest, label, clear)
    nearest[along] = -np.inf
    outside = np.flatnonzero(nearest > 0.0)
    if len(outside) == 0 or count < 2:
        return (), outside[:0]
    chord = np.array([_chord_error(rec, np.arange(station[label == s].min(), station[label == s].max() + 1))
                      for s in outside])
    gap, error = shells.gaps(t, label, outside, CLEARANCE + chord)
    apart = gap - error - chord > CLEARANCE
    if not apart.any():
        return (), outside[:0]
    tip = float(t[~np.isin(label, np.r_[outside[apart], along])][:, :, 0].min())   # the rocket's own nose tip
    said = []
    named = outside[apart][:3]
    for s, g in zip(named, shells.gaps(t, label, named)[0]):     # the gaps said, each measured finely
        p = t[label == s].reshape(-1, 3).astype(np.float64)
        lo, hi = p.min(axis=0), p.max(axis=0)
        said.append(f"{float((hi - lo).max()) / scale:.3g} {unit} across at {(lo[0] - tip) / scale:.4g}–"
                    f"{(hi[0] - tip) / scale:.4g} {unit} from the nose tip, {g / scale:.3g} {unit} from the nearest")
    n = int(apart.sum())
    who = "a separate part beside the rocket touches" if n == 1 else f"{n} separate parts beside the rocket touch"
    return (f"{who} no other ({'; '.join(said)}): a spare part on the print plate, or a part come loose? "
            f"{'It is' if n == 1 else 'They are'} left out of the rocket's outline, but weighed into it; remove "
            f"{'it' if n == 1 else 'them'} from the export, or put {'it' if n == 1 else 'them'} in place",), \
        outside[apart]


def _chord_error(rec: Recognition, stations: np.ndarray) -> float:
    """How far the body's faceted outline at ``stations`` stands inside its own corners (m): the most its outer
    radius spreads round the axis there (1st to 99th percentile of the rays no protrusion stands on, the median
    over the stations: a part's end and its edges' rays left out). A part drawn touching the round body in CAD
    touches the exported polygon only at its corners: over a facet's middle it is off by the facet's sagitta,
    r (1 − cos π/n) (0.11 mm on a 44 mm 32-gon), which is no air between them."""
    envelope = rec.envelope[stations].astype(float)
    for p in rec.protrusions:
        envelope[np.ix_(np.isin(stations, p.stations), p.bins)] = np.nan
    envelope = envelope[(rec.radius[stations] > 0) & np.isfinite(envelope).any(axis=1)]
    if len(envelope) == 0:
        return 0.0
    lo, hi = np.nanpercentile(envelope, [1, 99], axis=1)
    return float(np.median(hi - lo))


def outside_along_axis(t: np.ndarray, rec: Recognition) -> np.ndarray:
    """Per triangle (rocket frame, m), whether it lies wholly ahead of the body's nose tip or behind its aft end
    (to within half a station's strip, where each is placed): what the body of revolution does not reach."""
    dx = float(rec.stations.x[1] - rec.stations.x[0])
    x = t[:, :, 0]
    return (x.max(axis=1) < rec.body[0].x0 - 0.5 * dx) | (x.min(axis=1) > rec.length + 0.5 * dx)


def detached_ends(label: np.ndarray, t: np.ndarray, rec: Recognition, scale: float,
                  unit: str) -> tuple[tuple[str, ...], np.ndarray]:
    """For ``Rocket.incomplete`` (an exploded view), and the shells it names: shells (``label``, closed or not)
    wholly ahead of the body's nose tip or behind its aft end, further than CLEARANCE from every other shell, off
    the axis (on it they are a gap along the body: ``classify``). One ahead was taken for the nose tip: every
    station, the length, a measured --cg were read from it (a 2 mm cube 40 mm ahead of rt_demo: 168.6 mm long,
    not 127.6, and GO where the rocket is NO-GO); one behind lengthened the outline. The rocket is read without
    them (``load``), and they are weighed into it: said."""
    from . import shells

    outside = outside_along_axis(t, rec)
    count = int(label.max()) + 1
    inside = np.bincount(label[~outside], minlength=count)
    candidates = np.flatnonzero((np.bincount(label[outside], minlength=count) > 0) & (inside == 0))
    if len(candidates) == 0 or count < 2:
        return (), candidates[:0]
    gap, error = shells.gaps(t, label, candidates, np.full(len(candidates), CLEARANCE))
    apart = candidates[gap - error > CLEARANCE]
    for _ in range(2):   # the rocket's own ends, the parts apart left out; those apart reaching within them are not
        rest = t[~np.isin(label, apart)][:, :, 0]
        tip, aft = float(rest.min()), float(rest.max())
        apart = np.array([s for s in apart if t[label == s][:, :, 0].max() < tip or t[label == s][:, :, 0].min() > aft],
                         np.int64)
    if len(apart) == 0:
        return (), apart
    said = []
    for s in apart[:3]:
        p = t[label == s].reshape(-1, 3).astype(np.float64)
        lo, hi = p.min(axis=0), p.max(axis=0)
        off = math.hypot(*(0.5 * (lo[1:] + hi[1:]))) / scale
        near, far = (tip - hi[0], tip - lo[0]) if hi[0] < tip else (lo[0] - aft, hi[0] - aft)
        reach = f"{near / scale:.4g}"
        if f"{far / scale:.4g}" != reach:     # a flat piece across the axis stands at one distance
            reach += f"–{far / scale:.4g}"
        where = f"{reach} {unit} {'ahead of the nose tip' if hi[0] < tip else 'behind the aft end'}"
        said.append(f"{float((hi - lo).max()) / scale:.3g} {unit} across, {where}, {off:.3g} {unit} off the axis")
    n = len(apart)
    who = "a separate part touching no other lies" if n == 1 else f"{n} separate parts touching no other lie"
    own, whole = (aft - tip) / scale, float(t[:, :, 0].max() - t[:, :, 0].min()) / scale
    taken = (f"{'it is' if n == 1 else 'they are'} left out of the rocket's outline (the rocket is read from its "
             f"own nose tip, {own:.4g} {unit} long; with {'it' if n == 1 else 'them'} the mesh is {whole:.4g} "
             f"{unit}), but weighed into it")
    return (f"{who} outside the rocket along its axis ({'; '.join(said)}): {taken}; remove "
            f"{'it' if n == 1 else 'them'} from the export",), apart


def classify(rec: Recognition, t: np.ndarray | None = None) -> Kind:
    """What the mesh recognised as ``rec`` is; ``t``, its triangles in the rocket frame, measures a gap."""
    spread = _out_of_round(rec)
    if spread > NOT_ROUND:
        return Kind("part", UNROUND, (
            f"not a body of revolution: the outline around the axis varies by {spread * 100:.0f} % of the radius "
            "(a flat-sided shape, or two bodies side by side?); windtunnel analyses a round body with fins — "
            f"{EXPORT_HINT}",))
    if spread > COARSE and any(is_fin(p, float(rec.radius.max())) for p in rec.protrusions):
        sides = math.pi * math.sqrt(SIDES / spread)
        return Kind("whole" if not rec.front_face else "part", "coarse body", (
            f"the body is faceted as a polygon of about {sides:.0f} sides (its outline round the axis varies by "
            f"{spread * 100:.1f} % of the radius): too coarse to read fins from, their roots on flat facets and "
            "their edges cut by its corners; export with more segments round the body (at least 16)",))
    gaps, floating = _gaps(rec, t), _floating_fins(rec)
    if gaps or floating:
        said = []
        if gaps:
            a, b = gaps[0]
            said.append(f"the parts stand apart along the axis ({(b - a) * 1000:.1f} mm of nothing at "
                        f"x = {a * 1000:.1f} mm: a nose or tube floating ahead of the next part)")
        if floating:
            said.append(f"{len(floating)} fin(s) stand up to {max(floating) * 1000:.1f} mm off the body (a glue "
                        f"clearance is at most {CLEARANCE * 1000:g} mm)")
        return Kind("exploded", "exploded assembly",
                    (f"an exploded assembly: {'; '.join(said)}; {ASSEMBLED_HINT}",))
    nose = not rec.front_face
    plate = end_plate(rec)
    if plate:
        return Kind("whole" if nose else "part", "end plate", (plate,))
    base = tail_base(rec)
    if base:
        return Kind("whole" if nose else "part", "tail base", (base,))
    aid = t is not None and print_aids.thin_end_plate(t, float(rec.stations.x[1] - rec.stations.x[0]),
                                                      float(rec.radius.max()), PLATE_STEP)
    if aid:     # a layer or two thick, between the stations end_plate reads: the fins were cut with it
        return Kind("whole" if nose else "part", "print aid", (aid,))
    if (pinch := _pinch(rec)) is not None:   # no rocket's body narrows to a point between its nose and its tail
        x, r = pinch
        return Kind("exploded", "exploded assembly", (
            f"an exploded assembly: the parts meet only near a point on the axis (the outline narrows to "
            f"{2.0 * r * 1000:.2g} mm across at x = {x * 1000:.1f} mm, between parts "
            f"{2.0 * float(rec.radius.max()) * 1000:.3g} mm wide: a nose tip against the next part's tail, two rockets "
            f"end to end?); {ASSEMBLED_HINT}",))
    body = rec.body
    r_max = max(max(s.r_fore, s.r_aft) for s in body)
    unmeasured, width = _unmeasured_fins(rec)
    if unmeasured:     # a fin left out of the CP moves it, either way: no verdict on the rest
        # A plate of some thickness that still cut to nothing is one whose plane misses the axis (a sketch on a
        # plane off it), not a single surface.
        solid = width > SURFACE_WIDTH * float(rec.radius.max())
        why, fix = (("plates with a thickness, whose plane misses the rocket's axis or is bent: fins sketched on a "
                     "plane off the axis?", "draw each fin flat, on a plane through the axis,")
                    if solid else ("fins drawn as single surfaces, with no thickness?",
                                   "give the fins their thickness in CAD"))
        return Kind("whole" if nose else "part", "unmeasured fins", (
            f"{unmeasured} fin-sized plate(s) stand out from the body, but no fin outline could be cut from them "
            f"({why}), so their lift and CP are unknown; {fix} and export again",))
    thick = _thick_fins(rec)
    if thick:
        return Kind("whole" if nose else "part", "thick fins", (thick,))
    if rec.unread:     # a planform the mesh's own sections contradict: its lift and CP are not known
        return Kind("whole" if nose else "part", "unreadable fins", rec.unread)
    if rec.holed:      # an open frame's lift is not a plate's: not known
        return Kind("whole" if nose else "part", "open fins", rec.holed)
    if nose and rec.staggered:    # a fin set's fins at different stations: no one set stands for them
        return Kind("whole", "staggered fins", rec.staggered)
    if nose and (stack := stacked(rec.fins, rec.length)):   # the upper stage alone is a rocket the mesh does not give
        return Kind("whole", "stacked stages", (stack,))
    if nose and rec.fins:
        return Kind("whole", "rocket", ())
    if rec.fins:
        return Kind("part", "fin can", (f"a fin can alone: no nose cone; {EXPORT_HINT}",) + rec.staggered)
    if nose:
        nose_end = body[0].x1
        if rec.length - nose_end < NOSE_ALONE * 2 * r_max:
            return Kind("part", "nose cone", (f"a nose cone alone: no body tube and no fins; {EXPORT_HINT}",))
        return Kind("part", "nose and body",
                    (f"no fins: a nose and body without fins (if the rocket has fins, {EXPORT_HINT})",))
    radii = [s.r_fore for s in body] + [s.r_aft for s in body]
    if max(radii) - min(radii) > 0.1 * r_max:
        return Kind("part", "transition", (f"a transition or body part alone: no nose cone and no fins; "
                                           f"{EXPORT_HINT}",))
    return Kind("part", "body tube", (f"a body tube alone: no nose cone and no fins; {EXPORT_HINT}",))
