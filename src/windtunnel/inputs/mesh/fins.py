"""A mesh's fins: each fin plate's thickness, cant and roll measured from its sections, its planform cut from
the mesh in its own plane, and the plates that overlap along the axis grouped into fin sets (a set whose fins
stand at different stations said to be misassembled); what stands out and is not a fin becomes a lug."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ...model import FinSet, LaunchLug
from . import sections as mesh_sections
from .profile import NO_MASS
from .protrusions import Protrusion, reference_radius

FIN_MIN_SPAN = 0.25     # of the body radius: a plate standing out less is a ridge or sliver, not a fin
FIN_MIN_CHORD = 0.5     # of the body radius: the shortest fin root
TIP_LEVEL = 1e-3        # of the span: outline corners this close below the highest are on the fin's tip edge
CUT_SPAN = 0.5          # of the height a plate stands out: a cut outline reaching less missed the plate
SURFACE_PLANE = 1e-4    # rad: a single-surface fin's triangle has its corners at one roll angle, to this
SURFACE_NEAR = 0.02     # rad: and lies this close to the roll angle its plate was seen at
SURFACE_ROOT = 0.05     # of the body radius: a 12-sided body's corners stand 3.4 % above its median radius
ROOT_CLIP = 5e-3        # of the body radius: the cut is clipped this far above it, beyond the body polygon's facets
# A gap between parts up to this is a fit modelled in CAD (a glue line under a fin, a nose shoulder's: FDM prints
# fit at 0.1–0.4 mm), whatever the rocket's size: a fin so far off stands on the body. More, under a fin or along
# the axis between parts, is an exploded view (classify).
CLEARANCE = 0.5e-3      # m
# A fin's own root edge rising from the body no steeper than this (rise over run) is still its root: a mesh
# decimated on a grid tilts it (rt_demo on a 1 mm grid: 0.8 %); a leading edge, even a fillet's, rises steeper.
ROOT_TILT = 0.05
# A fin plate whose mid-plane lies between these (of its thickness) off the plane through the axis at its roll
# angle is cut in its own plane: the plane through the axis crosses it only along a band (a 1 mm fin 0.4 mm off
# read 41 mm of its 50 mm span), or grazes its face at half its thickness off (a sketch extruded to one side).
# Further off is no such sketch but a plate measured wrong (a decimated fin's collapsed faces: 10 t) or drawn off
# the axis: cut as it is.
OFF_PLANE = (0.1, 1.5)
# Openings through a fin plate (of its outline's area): above the first, said, the outline read as a solid plate
# (a pin or bolt hole); above the second, no reading: an open frame lifts less than the plate, by an amount
# Barrowman's method does not give. A judgement call.
OPENINGS = (0.005, 0.05)
# A fin's planform against its own sections seen from the side (``disagreement``): a root edge shorter than the
# stretch it stands on the body along by more than this of it (and 3 stations), or an area differing by more
# than this of the larger, is no reading of that fin.
SIDE_ROOT = 0.25
SIDE_AREA = 0.15
# Fins of one set share a station: root edges further apart than this (of the root chord) are a misassembly.
# The real meshes' cut edges agree to 0.003 % of it; a coarse body polygon's facets move a swept root's end by
# about 1 % (its corners stand 3.4 % of the radius above the median).
STAGGER = 0.05
# Fins of one set spaced further than this (°) from evenly are taken at their own roll angles (aero/barrowman.py
# roll_factor); within it, as evenly spaced: the measured roll angles' noise, not the design.
UNEVEN = 2.0
# Fins of one set whose areas differ by more than this (of the larger) are of different sizes, each lifting as its
# own (a fin edited in CAD and not the others); the real meshes' identical fins agree to 0.003 %.
SIZES = 0.03


@dataclass(frozen=True)
class Plate:
    """A fin plate as measured from its sections."""
    thickness: float      # normal to the plate
    cant: float           # rad: the plate's chord turned from the axis about its span line
    angle: float          # rad: the roll angle of its span line
    pivot: float          # x where its plane meets the axis (the span line it is canted about)
    offset: float = 0.0   # an uncanted plate's mid-plane off the plane through the axis at ``angle`` (m, tangential)


def fin_plate_measure(st: mesh_sections.Stations, radius: np.ndarray, piece: np.ndarray, p: Protrusion,
                      index: int) -> Plate:
    """Thickness, cant and roll angle of a fin from where its section edges cross fixed heights.

    At each station the crossings' tangential spread at mid-span is the plate's thickness seen across the
    section, their middle the plate's offset from the plane through the axis at the fin's roll angle θ. The
    plate's plane is fitted as offset = a + b·x + c·ρ over several heights ρ: b = tan δ (the cant δ), c the
    roll angle's error (a plane through the axis at θ + c), and −a/b where it crosses the axis; the thickness
    normal to the plate is the spread · cos δ. Crossings of the edges, not their end points: a fin exported
    as its own shell has corners only at its root and tip, none in between.
    """
    sel = np.flatnonzero(piece == index)
    none = Plate(0.0, 0.0, p.angle, 0.5 * (p.x0 + p.x1))
    if len(sel) == 0:
        return none
    c, s_ = math.cos(p.angle), math.sin(p.angle)
    a, b = st.a[sel], st.b[sel]
    ra, rb = a[:, 0] * c + a[:, 1] * s_, b[:, 0] * c + b[:, 1] * s_
    ta, tb = -a[:, 0] * s_ + a[:, 1] * c, -b[:, 0] * s_ + b[:, 1] * c
    k = st.station[sel]
    top = np.zeros(len(st.x))
    np.maximum.at(top, k, np.maximum(ra, rb))
    r_b = float(np.median(reference_radius(radius)[p.stations]))
    rows, spread, cos_cant = [], [], 1.0
    for f in (0.2, 0.35, 0.5, 0.65, 0.8):
        height = r_b + f * p.height
        crosses = (ra - height) * (rb - height) < 0
        t = (height - ra) / np.where(rb != ra, rb - ra, 1.0)
        tang = ta + t * (tb - ta)
        for kk in np.unique(k[crosses]):
            m = crosses & (k == kk)
            if np.count_nonzero(m) == 2:          # one crossing of each face
                rows.append((float(st.x[kk]), height, 0.5 * float(tang[m].max() + tang[m].min())))
                spread.append(float(tang[m].max() - tang[m].min()))
    if not spread:
        return none
    rows = np.asarray(rows)
    cant, angle, pivot, offset = 0.0, p.angle, 0.5 * (p.x0 + p.x1), 0.0
    if len(rows) >= 6 and np.ptp(rows[:, 0]) > 0 and np.ptp(rows[:, 1]) > 0:
        design = np.column_stack([np.ones(len(rows)), rows[:, 0], rows[:, 1]])
        (off, slope, turn), *_ = np.linalg.lstsq(design, rows[:, 2], rcond=None)
        turned = abs(turn) < 0.1
        if turned:
            angle = (p.angle + math.atan(turn)) % (2 * math.pi)
        if abs(slope) > math.tan(math.radians(0.5)):    # less is faceting and fillets, not a cant
            cant = math.atan(slope)
            pivot = -off / slope
            cos_cant = math.cos(cant)
        else:     # a canted plate's offset is its pivot; an uncanted one's is its plane's own distance off the axis
            offset = float(off) * (math.cos(math.atan(turn)) if turned else 1.0)   # normal to the turned plane
    return Plate(float(np.median(spread)) * cos_cant, cant, angle, pivot, offset)


def _uncanted(tris: np.ndarray, p: Protrusion, plate: Plate, dx: float) -> np.ndarray:
    """The triangles near a canted fin turned by −cant about its span line, so the fin's own plane becomes
    the plane through the axis at its roll angle."""
    tx = tris[:, :, 0]
    near = np.flatnonzero((tx.max(axis=1) >= p.x0 - 3 * dx) & (tx.min(axis=1) <= p.x1 + 3 * dx))
    sub = tris[near].astype(np.float64)
    xc, cant = plate.pivot, plate.cant
    c, s_ = math.cos(plate.angle), math.sin(plate.angle)
    x = sub[:, :, 0] - xc
    radial = sub[:, :, 1] * c + sub[:, :, 2] * s_
    tangential = -sub[:, :, 1] * s_ + sub[:, :, 2] * c
    cc, sc = math.cos(cant), math.sin(cant)
    x2, t2 = x * cc + tangential * sc, -x * sc + tangential * cc       # the plate's chord onto the axis
    out = np.empty_like(sub)
    out[:, :, 0] = x2 + xc
    out[:, :, 1] = radial * c - t2 * s_
    out[:, :, 2] = radial * s_ + t2 * c
    return out.astype(np.float32)


def _centred(tris: np.ndarray, p: Protrusion, plate: Plate, dx: float) -> np.ndarray:
    """The triangles near a fin whose plane is parallel to the plane through the axis at its roll angle but off
    it (a sketch on a plane through the axis extruded to one side of it: the offset half the thickness) moved
    across by −offset, so the fin's own plane becomes that plane through the axis, where its outline is cut."""
    tx = tris[:, :, 0]
    near = np.flatnonzero((tx.max(axis=1) >= p.x0 - 3 * dx) & (tx.min(axis=1) <= p.x1 + 3 * dx))
    out = tris[near].astype(np.float64)
    out[:, :, 1] += plate.offset * math.sin(plate.angle)
    out[:, :, 2] -= plate.offset * math.cos(plate.angle)
    return out.astype(np.float32)


def _open_area(tris: np.ndarray, fin, angle: float, reach: float) -> float:
    """The area of the holes in the cut outline ``fin`` (x, ρ in the plane through the axis at ``angle``) that
    go through the plate: the line normal to the plane through a point of the hole meets none of ``tris``
    within ``reach`` (Möller & Trumbore 1997). A hole no line passes (a hollow fin's cavity) is no opening."""
    from shapely.geometry import Polygon

    n = np.array([0.0, -math.sin(angle), math.cos(angle)])
    v0 = tris[:, 0].astype(np.float64)
    e1, e2 = tris[:, 1] - v0, tris[:, 2] - v0
    h = np.cross(n, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > 1e-30
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    total = 0.0
    for ring in fin.interiors:
        hole = Polygon(ring)
        q = hole.representative_point()
        origin = np.array([q.x, q.y * math.cos(angle), q.y * math.sin(angle)]) - reach * n
        s_ = origin - v0
        u = np.einsum("ij,ij->i", s_, h) * inv
        qv = np.cross(s_, e1)
        v = (qv @ n) * inv
        t = np.einsum("ij,ij->i", e2, qv) * inv
        if not np.any(ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 2 * reach)):
            total += hole.area
    return total


def fin_planform(tris: np.ndarray, p: Protrusion, root_radius: float, dx: float,
                 x_range: tuple[np.ndarray, np.ndarray] | None = None, notes: list[str] | None = None,
                 opened: list[float] | None = None):
    """The fin's planform from the mesh cut by the plane through the axis and the fin: ((x, y) points, x_le).
    ``opened`` gets the fraction of the outline's area open through the plate (lightening holes), which the
    outline (its exterior) leaves out.

    The cut is clipped just above the body surface (ρ > r_b + δ, δ = ROOT_CLIP · r_b, beyond the facets of the
    body's polygon) and the clipped edge is lowered onto the root (y = 0); a fin whose own root edge stands
    off the body by at most CLEARANCE (a glue clearance) has that edge lowered onto it, and ``notes`` say so.
    """
    import shapely

    delta = ROOT_CLIP * root_radius

    def above(root: float):
        return shapely.box(p.x0 - 2 * dx, root + delta, p.x1 + 2 * dx, root + 4 * p.height + 1.0)
    clip = above(root_radius)
    # A hair off the fin's centre plane, so the plane does not pass exactly through body vertices. First only
    # the triangles near the fin (enough for a fin that is its own shell); if that linework does not close
    # into the fin (a fin fused with the body into one shell), the whole mesh.
    fin = near = None
    if x_range is not None:
        near = np.flatnonzero((x_range[1] >= p.x0 - 3 * dx) & (x_range[0] <= p.x1 + 3 * dx))
        fin = shapely.intersection(mesh_sections.axial_section(tris, p.angle + 1e-5, near), clip)
        if fin.is_empty or fin.area < 0.5 * p.height * (p.x1 - p.x0) * 0.3:
            fin = None
    if fin is None:
        fin = shapely.intersection(mesh_sections.axial_section(tris, p.angle + 1e-5), clip)
    if fin.is_empty or fin.bounds[3] - root_radius < CUT_SPAN * p.height:
        # Nothing, or a sliver: a fin drawn as one surface has no inside for the plane to cut. Its root edge
        # may stand on a coarse body polygon's corner, above the median radius: the root is then that edge.
        surface = _surface_outline(tris if near is None else tris[near], p)   # its triangles are all near
        if not surface.is_empty and root_radius < surface.bounds[1] <= (1 + SURFACE_ROOT) * root_radius:
            root_radius = surface.bounds[1]
            clip = above(root_radius)
        fin = shapely.intersection(surface, clip)
    if fin.is_empty:
        return None
    if fin.geom_type != "Polygon":
        pieces = [g for g in getattr(fin, "geoms", [fin]) if g.geom_type == "Polygon" and g.area > 0]
        if not pieces:
            return None
        fin = max(pieces, key=lambda g: g.area)
        lost = sum(g.area for g in pieces) - fin.area
        if notes is not None and lost > 0.02 * fin.area:
            notes.append(f"a fin's outline above the body is in {len(pieces)} pieces; the largest is used "
                         f"({lost / (lost + fin.area):.0%} of its area left out)")
    if opened is not None and fin.interiors:
        own = tris if near is None else tris[near]
        opened.append(_open_area(own, fin, p.angle + 1e-5, p.height) / shapely.Polygon(fin.exterior).area)
    off = float(fin.bounds[1]) - root_radius                # the fin's own root edge above the body, if clear of it
    if delta * (1 + 1e-6) < off <= CLEARANCE + delta:
        root_radius = float(fin.bounds[1])
        if notes is not None:
            notes.append(f"fins stand {off * 1000:.1f} mm off the body (a glue clearance, at most "
                         f"{CLEARANCE * 1000:g} mm): read as standing on it, its span from its own root")
    # Douglas–Peucker keeps different corners from different starting points: start the ring at its
    # canonical corner (normalize), so the outline does not depend on the order of the file's triangles.
    fin = shapely.normalize(fin).simplify(1e-4 * p.height, preserve_topology=True)
    ring = np.asarray(fin.exterior.coords)[:-1]
    y = ring[:, 1] - root_radius
    clipped = y <= delta * (1 + 1e-9) + 1e-12
    if not np.any(clipped):
        return None
    on_root = _tilted_root(ring[:, 0], y, clipped, delta)
    # Lower each clipped vertex onto the root along the fin edge it belongs to (not straight down); a fin's own
    # root corner (a tilted root) keeps its station.
    xr = ring[:, 0].copy()
    n = len(ring)
    for i in np.flatnonzero(clipped):
        for j in ((i - 1) % n, (i + 1) % n):
            if not on_root[j] and y[j] > y[i]:
                xr[i] = ring[i, 0] + (ring[j, 0] - ring[i, 0]) * (0.0 - y[i]) / (y[j] - y[i])
                break
    y = np.where(on_root, 0.0, y)
    pts = np.column_stack([xr, y])
    root = np.flatnonzero(on_root)
    le = root[np.argmin(pts[root, 0])]
    pts = np.roll(pts, -le, axis=0)
    if pts[1, 1] == 0.0:           # walk up the leading edge first, come back along the root
        pts = np.concatenate([pts[:1], pts[1:][::-1]])
    above = np.flatnonzero(pts[:, 1] > 0)
    if len(above) == 0:
        return None
    last = above[-1]
    keep = list(range(0, last + 1))
    if last + 1 < len(pts):
        tail = np.arange(last + 1, len(pts))
        keep.append(int(tail[np.argmax(pts[tail, 0])]))
    pts = _without_ledges(pts[keep], delta + CLEARANCE, 2 * dx)
    # One tip edge, not corners microns apart: the axis fitted to a faceted body is off by ~1e-5 rad, which
    # tilts a straight tip over its chord; the mid-chord sweep is taken between the root's and the tip's
    # mid-chord, and a tip read as one corner would be the wrong end of it.
    span = pts[:, 1].max()
    pts[pts[:, 1] >= (1.0 - TIP_LEVEL) * span, 1] = span
    x_le = float(pts[0, 0])
    pts[:, 0] -= x_le
    return pts, x_le


@dataclass(frozen=True)
class SideView:
    """A fin's own section segments seen along its roll angle: per station it crosses, how near the axis and how
    far out they reach (radius, m)."""
    x: np.ndarray
    inner: np.ndarray
    outer: np.ndarray


def side_view(st: mesh_sections.Stations, piece: np.ndarray, index: int) -> SideView:
    """The side view of the protrusion ``index`` from the segments ``piece`` gives it."""
    sel = np.flatnonzero(piece == index)
    rho = np.hypot(np.concatenate([st.a[sel, 0], st.b[sel, 0]]), np.concatenate([st.a[sel, 1], st.b[sel, 1]]))
    k = np.concatenate([st.station[sel], st.station[sel]])
    ks = np.unique(k)
    inner, outer = np.full(len(st.x), np.inf), np.zeros(len(st.x))
    np.minimum.at(inner, k, rho)
    np.maximum.at(outer, k, rho)
    return SideView(st.x[ks], inner[ks], outer[ks])


def disagreement(pts: np.ndarray, cant: float, side: SideView, r_b: float, dx: float) -> str | None:
    """Why the planform ``pts`` (as ``fin_planform`` gives it) cannot be the fin the side view ``side`` shows
    (its own segments at each station): a root edge shorter than the stretch the fin stands on the body along
    (standing out of it further than a glue clearance), or an area other than the side view's. None when they
    agree."""
    from shapely.geometry import Polygon

    if len(side.x) == 0:
        return None
    band = r_b * (1 + ROOT_CLIP) + CLEARANCE        # on the body, to a glue clearance; a ledge no higher is none
    standing = side.x[(side.inner <= band) & (side.outer > band)]
    root = _root_chord(pts) * math.cos(cant)
    if len(standing):
        along = float(standing.max() - standing.min()) + dx
        if root < along - max(3 * dx, SIDE_ROOT * along):
            return (f"its root edge cut from the mesh is {root * 1000:.3g} mm long, but the fin stands on the body "
                    f"along {along * 1000:.3g} mm")
    seen = float(np.sum((side.outer - np.maximum(side.inner, r_b)).clip(min=0.0))) * dx
    area = Polygon(pts).area * math.cos(cant)
    if abs(area - seen) > SIDE_AREA * max(area, seen):
        return (f"its outline cut from the mesh is {area * 1e6:.4g} mm², but its sections seen from the side cover "
                f"{seen * 1e6:.4g} mm²")
    return None


def _tilted_root(x: np.ndarray, y: np.ndarray, clipped: np.ndarray, delta: float) -> np.ndarray:
    """The outline's vertices (x, y: height above the root radius, a ring) on the fin's root: those the clip cut
    (``clipped``), and the fin's own root edge where it rises from the clip no steeper than ROOT_TILT and no
    higher than CLEARANCE above it. A root not quite along the axis (a decimated mesh's corners moved by its
    grid: rt_demo clustered on a 1 mm grid stands its fin's root 0.13 mm above the body at one end and below
    the clip at the other) was cut by the clip part way along: the root read as 3.6 mm, not 20."""
    on = clipped.copy()
    n = len(x)
    grown = True
    while grown:
        grown = False
        for i in np.flatnonzero(on):
            for j in ((i - 1) % n, (i + 1) % n):
                rise, run = y[j] - y[i], abs(x[j] - x[i])
                if not on[j] and y[j] <= delta + CLEARANCE and 0.0 <= rise <= ROOT_TILT * run:
                    on[j] = grown = True
    return clipped if on.all() else on     # a sliver all within it is no fin's root: left as the clip cut it


def _without_ledges(pts: np.ndarray, band: float, run: float) -> np.ndarray:
    """The outline ``pts`` (from its root's leading corner up the leading edge, round to its trailing corner) with
    a ledge at either end of the root cut off: a strip no higher than ``band`` above the root, flat (rising no
    more than ROOT_TILT), running further than ``run`` ahead of (behind) where the fin's own edge meets the root.
    A coarse body polygon's corner at the fin's roll angle stands above the median radius the root is taken at
    (rt_demo clustered on a 2 mm grid: 0.15 mm, 9.5 mm ahead of the fin), and its cut read as the fin's root."""
    for _ in range(2):        # the leading end, then (turned round) the trailing one
        high = np.flatnonzero(pts[:, 1] > band)
        if len(high) and high[0] >= 2:
            a = int(high[0])
            (qx, qy), (px, py) = pts[a - 1], pts[a]
            meets = qx - qy * (px - qx) / (py - qy)           # the edge from the strip on, down to the root
            ahead = (meets - pts[0, 0]) * np.sign(qx - pts[0, 0])
            if qy <= ROOT_TILT * abs(qx - pts[0, 0]) and ahead > run:
                pts = np.concatenate([[[meets, 0.0]], pts[a:]])
        pts = pts[::-1]
    return pts


def _root_chord(pts: np.ndarray) -> float:
    """The length of a cut planform's root edge (its points on y = 0, as ``fin_planform`` puts them there)."""
    root = pts[pts[:, 1] == 0.0, 0]
    return float(np.ptp(root)) if len(root) >= 2 else 0.0


def _surface_outline(tris: np.ndarray, p: Protrusion):
    """A fin drawn as a single surface (a Blender plane): the union of its own triangles, those lying in one
    plane through the axis (their corners at one roll angle, within SURFACE_PLANE rad) near the plate's roll
    angle (the envelope's rays are 2 × SURFACE_NEAR apart at most), as (x, ρ) polygons."""
    import shapely

    roll = np.arctan2(tris[:, :, 2], tris[:, :, 1]).astype(np.float64)
    spread = np.abs(np.angle(np.exp(1j * (roll - roll[:, :1])))).max(axis=1)
    off = np.abs(np.angle(np.exp(1j * (roll[:, 0] - p.angle))))
    x = tris[:, :, 0]
    own = (spread <= SURFACE_PLANE) & (off <= SURFACE_NEAR) & (x.max(axis=1) >= p.x0) & (x.min(axis=1) <= p.x1)
    if not own.any():
        return shapely.Polygon()
    radial = np.hypot(tris[own, :, 1], tris[own, :, 2]).astype(np.float64)
    rings = np.stack([x[own].astype(np.float64), radial], axis=-1)
    return shapely.union_all(shapely.make_valid(shapely.polygons(rings)))


def is_fin(p: Protrusion, body_radius: float) -> bool:
    """A thin plate standing out at least FIN_MIN_SPAN and running at least FIN_MIN_CHORD body radii."""
    return p.plate and p.height >= FIN_MIN_SPAN * body_radius and p.x1 - p.x0 >= FIN_MIN_CHORD * body_radius


def fin_sets(tris, st, radius, protrusions, piece, warnings, length: float | None = None):
    """Group the fins (plates big enough) that overlap axially into fin sets; the aft-most set first; ``length``:
    the body's aft end (m, from the nose tip), to tell a forward set an upper stage's from canards.

    Returns (fin sets, the protrusion indices of each set's fins, for ``Rocket.incomplete`` each set whose fins
    stand at different stations (``staggered``) and each whose planform disagrees with the mesh's sections
    (``disagreement``))."""
    from shapely.errors import GEOSException

    r_max = float(radius.max())
    plates = [i for i, p in enumerate(protrusions) if is_fin(p, r_max)]
    groups: list[list[int]] = []
    for i in sorted(plates, key=lambda i: protrusions[i].x0):
        p = protrusions[i]
        if groups and p.x0 < max(protrusions[j].x1 for j in groups[-1]):
            groups[-1].append(i)
        else:
            groups.append([i])
    dx = float(st.x[1] - st.x[0])
    tx = tris[:, :, 0]
    x_range = (np.minimum(np.minimum(tx[:, 0], tx[:, 1]), tx[:, 2]),
               np.maximum(np.maximum(tx[:, 0], tx[:, 1]), tx[:, 2]))
    out, member_sets, misassembled, unread, holed = [], [], [], [], []
    for g_index, group in enumerate(reversed(groups)):
        members = sorted(group, key=lambda i: protrusions[i].angle)
        lead = protrusions[members[0]]
        root_stations = np.unique(np.concatenate([protrusions[i].stations for i in members]))
        root_r = radius[root_stations]
        root_r = root_r[root_r > 0]
        if len(root_r) == 0:
            warnings.append(f"fins at x = {lead.x0 * 1000:.1f} mm do not stand on the body: left out of the CP")
            continue
        r_b = float(np.median(root_r))
        if root_r.max() - root_r.min() > 0.02 * r_b:
            warnings.append(f"the body radius varies by {(root_r.max() - root_r.min()) / r_b:.0%} along the fin root: "
                            "the fins' planform is measured from the median radius there")
        planforms, notes, opened = [], [], []
        plates = {i: fin_plate_measure(st, radius, piece, protrusions[i], i) for i in members}
        cant = float(np.median([plates[i].cant for i in members]))
        for i in members:
            try:
                if cant:   # cut in the fin's own plane, not across it
                    plate = plates[i]
                    aligned = dataclasses.replace(protrusions[i], angle=plate.angle)
                    res = fin_planform(_uncanted(tris, aligned, plate, dx), aligned, r_b, dx, None, notes, opened)
                    if res is not None:
                        res = (res[0], plate.pivot + (res[1] - plate.pivot) * math.cos(cant))
                elif (OFF_PLANE[0] * plates[i].thickness < abs(plates[i].offset)
                      <= OFF_PLANE[1] * plates[i].thickness):   # cut in its own plane
                    aligned = dataclasses.replace(protrusions[i], angle=plates[i].angle)
                    res = fin_planform(_centred(tris, aligned, plates[i], dx), aligned, r_b, dx, None, notes,
                                       opened)
                else:
                    res = fin_planform(tris, protrusions[i], r_b, dx, x_range, notes, opened)
            except (GEOSException, ValueError, IndexError) as exc:   # degenerate linework
                notes.append(f"a fin's outline could not be cut from the mesh ({type(exc).__name__}): that fin "
                             "is left out of the set's planform")
                res = None
            if res is not None and res[0][:, 1].max() < CUT_SPAN * protrusions[i].height:
                # The cut missed the plate (a fin with no thickness, cut edge-on): a sliver is no outline.
                notes.append(f"a fin's outline cut from the mesh reaches {res[0][:, 1].max() * 1000:.2f} mm out, "
                             f"not the {protrusions[i].height * 1000:.1f} mm the fin stands out: left out")
                res = None
            if res is not None and _root_chord(res[0]) <= 0.0:
                # Its root corners not found on the body (one corner on the root, or none): no fin stands on
                # it so, and Barrowman's fin lift has no root to stand on.
                notes.append("a fin's outline cut from the mesh has no root edge along the body (at most one of its "
                             "corners lies on it): left out")
                res = None
            if res is not None:
                planforms.append((i, res))
        warnings += sorted(set(notes))
        if opened and max(opened) > OPENINGS[0]:
            holes = sum(f > OPENINGS[0] for f in opened)
            which = f"the {holes} fins have" if holes == len(members) else f"{holes} of the {len(members)} fins have"
            said = (f"{which} openings through them (up to {max(opened):.0%} of the outline: lightening holes, a "
                    "skeleton fin?)")
            if max(opened) > OPENINGS[1]:
                holed.append(f"{said}: Barrowman's fin lift (1967) is a solid plate's, and how much less an open "
                             "one lifts is not modelled, so their lift and CP are unknown; to read them as solid "
                             "plates (their outline), give the fins in a design file")
            else:
                warnings.append(f"{said}: read as solid plates, their outline")
        # Outlines their own sections contradict (a coarse mesh's cut gone wrong) stand for no fin, nor at a station.
        wrong = [disagreement(pts, cant, side_view(st, piece, i), r_b, dx) for i, (pts, _) in planforms]
        fair = [k for k in range(len(planforms)) if wrong[k] is None] or list(range(len(planforms)))
        # each cut fin's root edges along the axis (its planform's chord turned by the cant)
        roots = [(x_le, x_le + float(pts[pts[:, 1] == 0.0, 0].max()) * math.cos(cant))
                 for _, (pts, x_le) in (planforms[k] for k in fair)]
        if why := staggered(roots):
            misassembled.append(why)
        if not planforms:
            warnings.append(f"could not cut a planform from the fins at x = {lead.x0 * 1000:.1f} mm: "
                            "left out of the CP")
            continue
        areas = []
        from shapely.geometry import Polygon
        for _, (pts, _) in planforms:
            areas.append(Polygon(pts).area)
        areas = np.asarray(areas)
        # the median fin stands for the set; of those whose outline agrees with their side view, if any do
        ref = fair[int(np.argsort(areas[fair])[len(fair) // 2])]
        if wrong[ref] is not None:
            unread.append(f"the {len(members)} fins' planform cannot be read from the mesh ({wrong[ref]}; a "
                          "coarse or decimated mesh?), so their lift and CP are unknown; export the fins at a finer "
                          "resolution")
        elif len(fair) < len(planforms):
            warnings.append(f"{len(planforms) - len(fair)} of the {len(members)} fins' outlines cut from the mesh "
                            f"do not match their sections ({next(w for w in wrong if w)}): the planform is one of "
                            "the others'")
        count = len(members)
        angles = np.array([protrusions[i].angle for i in members])
        spacing = np.diff(np.r_[angles, angles[0] + 2 * math.pi])
        uneven = float(np.max(np.abs(spacing - 2 * math.pi / count)))
        if count > 1 and uneven > math.radians(UNEVEN):
            gap = _fins_missing(spacing)
            missing = (f"; they stand where {gap[0]} fins {360 / gap[0]:.0f}° apart would, {gap[1]} not there: a fin "
                       "missing from the export?" if gap else "")
            warnings.append(f"the {count} fins are not evenly spaced (off by up to {math.degrees(uneven):.0f}°): "
                            f"each fin's lift is taken at its own roll angle{missing}")
        if cant:
            warnings.append(f"the {count} fins are canted by {math.degrees(cant):.1f}°: their planform is measured "
                            "in their own plane")
        sizes = _sizes(areas, fair, ref)
        if len(sizes) > 1:
            alike = areas[fair]
            big = sizes[-1]
            kinds = f"{len(big[0])} alike" if len(big[0]) > 1 else "1"
            kinds += "".join(f", {len(g)} at {areas[k] / areas[big[1]]:.0%}" for g, k in reversed(sizes[:-1]))
            kinds += " of its area" if len(big[0]) == 1 else " of their area"
            warnings.append(f"the {count} fins differ in area by {(alike.max() - alike.min()) / alike.max():.0%} "
                            f"({kinds}): each size is read as its own fins, each fin lifting at its own roll angle, "
                            "the roll that puts the CP furthest forward governing (one fin edited in CAD and not the "
                            "others, or clipped in the export?)")
        of_planform = {i: k for k, (i, _) in enumerate(planforms)}
        # a fin whose outline was not cut, or is not its own, is taken to be the median fin's size
        own_k = {i: of_planform[i] if of_planform.get(i) in fair else ref for i in members}
        share = {i: next(n for n, (g, _) in enumerate(sizes) if own_k[i] in g) for i in members}
        subsets = []
        for n, (_, k_ref) in enumerate(sizes):
            own = [j for j, i in enumerate(members) if share[i] == n]
            subsets.append((own, k_ref))
        # the most fins first (the rocket's frame is rolled to its first fin); then by roll
        subsets.sort(key=lambda o: (-len(o[0]), o[0][0]))
        for own, k_ref in subsets:
            i_ref, (pts, x_le) = planforms[k_ref]
            n_own = len(own)
            own_angles = angles[own]
            own_spacing = np.diff(np.r_[own_angles, own_angles[0] + 2 * math.pi])
            offsets = None   # evenly spaced to the measurement's noise
            if n_own > 1 and float(np.max(np.abs(own_spacing - 2 * math.pi / n_own))) > math.radians(UNEVEN):
                offsets = tuple(float(a) for a in own_angles - own_angles[0])
            thickness = float(np.median([plates[members[j]].thickness for j in own]))
            fins = "fin" if n_own == 1 else "fins"
            name = f"{n_own} {fins}" if len(subsets) == 1 else f"{n_own} of the {count} fins"
            fin_set = FinSet(name=name, count=n_own, planform=tuple(map(tuple, pts)), x_root_le=x_le,
                             thickness=thickness, body_radius=r_b, kind="freeform", roll=float(own_angles[0]),
                             cant=cant, structure=NO_MASS, offsets=offsets,
                             of_set=count if len(subsets) > 1 else None)
            if g_index > 0:
                from .stages import upper_stage_fins
                staged = bool(out) and length is not None and upper_stage_fins(fin_set, out[0], length)
                guess = "an upper stage's" if staged else f"canard{'s' * (count > 1)}"
                forward = f"{n_own} forward {fins}" if len(subsets) == 1 else f"{n_own} of the {count} forward fins"
                fin_set = dataclasses.replace(fin_set, name=f"{forward} ({guess}?)")
                if own is subsets[0][0]:
                    warnings.append(f"a second set of {count} fins ahead of the main fins at x = {x_le * 1000:.1f} "
                                    f"mm ({guess}?) is treated as another fin set; no fin–fin interference between "
                                    "sets")
            out.append(fin_set)
            member_sets.append(tuple(members[j] for j in own))
    # the main (aft-most) set first, as a design lists it
    return tuple(out), tuple(member_sets), tuple(misassembled), tuple(unread), tuple(holed)


def _sizes(areas: np.ndarray, fair: list[int], ref: int) -> list[tuple[list[int], int]]:
    """The ``fair`` planforms (indices into ``areas``) grouped by size, each group's areas within SIZES of its
    smallest: [(group, its median planform)], ``ref`` standing for the set where they are all one size."""
    order = sorted(fair, key=lambda k: areas[k])
    groups: list[list[int]] = []
    for k in order:
        if groups and areas[k] <= areas[groups[-1][0]] * (1.0 + SIZES):
            groups[-1].append(k)
        else:
            groups.append([k])
    if len(groups) == 1:
        return [(groups[0], ref)]
    return [(g, g[len(g) // 2]) for g in groups]


def _fins_missing(spacing: np.ndarray) -> tuple[int, int] | None:
    """(n, how many of n are missing) when fins spaced ``spacing`` apart (rad, round the body) stand where n evenly
    spaced ones would, some of them not there (2 fins 120° apart: 3 with one missing), the fewest n up to 8; None
    otherwise."""
    have = len(spacing)
    for n in range(have + 1, 9):
        steps = spacing / (2 * math.pi / n)
        if np.all(np.abs(steps - np.round(steps)) * (360 / n) <= UNEVEN) and np.all(np.round(steps) >= 1):
            return n, n - have
    return None


def staggered(roots: list[tuple[float, float]]) -> str | None:
    """For ``Rocket.incomplete``: the fins of one set, their roots' (leading, trailing) edges ``roots`` (x, m),
    standing at different stations (a fin or a pair moved along the body in CAD), which one fin set's planform
    and station cannot stand for; None when they share one (to STAGGER of the root chord)."""
    if len(roots) < 2:
        return None
    edges = np.asarray(roots)
    tolerance = STAGGER * float(np.median(edges[:, 1] - edges[:, 0]))
    for values, verb in ((edges[:, 0], "start"), (edges[:, 1], "end")):
        if np.ptp(values) <= tolerance:
            continue
        order = np.sort(values)
        stations = np.split(order, np.flatnonzero(np.diff(order) > tolerance) + 1)
        n = len(values)
        if len(stations) == 2:
            fore, aft = stations
            # the fewer fins are the ones moved (of as many at each, the forward ones)
            moved, others, where = (aft, fore, "behind") if len(aft) < len(fore) else (fore, aft, "ahead of")
            gap = abs(float(np.median(moved)) - float(np.median(others)))
            k = len(moved)
            what = f"{k} of the {n} fins {verb}{'s' if k == 1 else ''} {gap * 1000:.3g} mm {where} the others"
        else:
            what = f"the {n} fins {verb} at {len(stations)} stations over {np.ptp(values) * 1000:.3g} mm"
        return (f"{what}: fins of one set share a station, so either they were misassembled in CAD (move them to "
                "one station and export again) or these are two fin sets overlapping along the body, which a mesh "
                "is not read as (give them as two [[fins]] in a design file)")
    return None


NOT_A_FIN = "a protrusion that is not a fin"


def said_once(warnings: list[str], protrusions: list[Protrusion], fins: set[int], body_radius: float,
              unit: str = "mm") -> None:
    """An exploded assembly's protrusions that are not fins (``other_parts``' notes on ``protrusions`` not in
    ``fins``) in one line, not one a piece: read from parts out of place (dom_rocket_seated exploded: nine 1.1 mm
    ridges of its nose shoulder, each said), they say nothing of a rocket that gets no verdict."""
    from ... import units
    said = [k for k, w in enumerate(warnings) if w.startswith(NOT_A_FIN + " (")]
    ps = [p for i, p in enumerate(protrusions) if i not in fins and not is_fin(p, body_radius)]
    if len(said) < 2 or len(ps) != len(said):
        return
    high = [units.to(p.height, unit) for p in ps]
    at = [units.to(p.x0, unit) for p in ps]
    warnings[said[0]] = (f"{len(ps)} protrusions that are not fins ({min(high):.3g}–{max(high):.3g} {unit} high, at "
                         f"x = {min(at):.4g}–{max(at):.4g} {unit}: launch lugs, rail buttons, pods, or the ridges of "
                         "parts out of place in the exploded view?) are in the mass and the lateral outline but not "
                         "in the Barrowman CP")
    for k in reversed(said[1:]):
        del warnings[k]


def other_parts(protrusions: list[Protrusion], fins: set[int], body_radius: float, warnings: list[str],
                fin_sets: tuple = (), unit: str = "mm") -> tuple[LaunchLug, ...]:
    """Protrusions that are not fins: recorded as lugs/buttons (drag and outline, no lift), each explained, its
    sizes in the file's ``unit`` (as the mesh's other notes) and its roll from the first fin of ``fin_sets`` (the
    mesh's roll 0, recognise.turned's) and from the nearest fin (which fin is the first is the mesh's chance: the
    nearest one the rocket's own; no fins: no roll to give it from). A fin-sized plate whose outline could not be
    cut is among them, and said to be one."""
    from ... import units
    angles = np.concatenate([f.fin_angles() for f in fin_sets]) if fin_sets else np.empty(0)
    out = []
    for i, p in enumerate(protrusions):
        if i in fins:
            continue
        out.append(LaunchLug(name=f"protrusion {len(out) + 1} (lug?)", x=p.x0, length=p.x1 - p.x0,
                             outer_diameter=p.height, structure=NO_MASS))
        what, guess = ("a fin-sized plate whose outline could not be cut", "") if is_fin(p, body_radius) else \
            (NOT_A_FIN, ": a launch lug, rail button or pod?")
        roll = ""
        if len(angles):
            first = round(math.degrees((p.angle - angles[0]) % (2 * math.pi))) % 360   # (359.6° is 0°)
            nearest = math.degrees(float(np.abs(np.angle(np.exp(1j * (p.angle - angles)))).min()))
            roll = f", roll {first}°, {nearest:.0f}° from the nearest fin"
        warnings.append(f"{what} ({units.to(p.height, unit):.3g} {unit} high, {units.to(p.x1 - p.x0, unit):.3g} "
                        f"{unit} long at x = {units.to(p.x0, unit):.4g} {unit}{roll}{guess}) is in the mass and the "
                        "lateral outline but not in the Barrowman CP")
    return tuple(out)
