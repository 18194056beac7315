"""Recognise a rocket in a mesh that is already in the rocket frame (x from the nose tip aft, metres).

Cross-sections give the body's own radius at each station (the median of the outer radius over roll, so
thin fins and lugs, which cover a small part of the circumference, do not count); what stands out beyond
it is grouped into protrusions; thin tall ones big enough are fins (a lug touching one split off), whose
planform is the mesh's own cut by the fin's own plane (through the axis, or turned by its cant). The profile
becomes continuous body segments: tubes, and one nose or transition per stretch between them, each the named
shape that fits it by least squares or else the measured profile as one tabulated segment.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ... import shapes
from ...model import BodySegment, FinSet, LaunchLug, Structure
from . import sections as mesh_sections

STATIONS = 400          # axial stations for the profile and the outline
ROLL_BINS = 1024        # rays around the axis per station
PROTRUSION = 0.03       # of the maximum body radius: what stands out less is surface detail
FIT_TOLERANCE = 0.005   # of the base radius: the RMS gap a named shape may leave from the measured profile
FIT_WORST = 0.02        # … and the largest gap anywhere along it
FIN_MIN_SPAN = 0.25     # of the body radius: a plate standing out less is a ridge or sliver, not a fin
FIN_MIN_CHORD = 0.5     # of the body radius: the shortest fin root
POINTED = 0.3           # of the maximum radius: an aft end narrower than this "narrows to a point"
TAIL_TUBE = 1.0         # body diameters: a narrower tube reaching further than this aft of the fins is named
NO_MASS = Structure(density=0.0, material="mesh (mass from the volume integrals)")


@dataclass
class Protrusion:
    angle: float          # roll angle of its centre, rad
    height: float         # beyond the body surface, m
    x0: float
    x1: float
    width: float          # tangential width at mid-height, m
    stations: np.ndarray  # station indices it covers
    bins: np.ndarray      # roll bins it covers
    inner: float = 0.0    # the least distance from the axis of its own surface (≈ body radius if it touches)

    @property
    def plate(self) -> bool:
        return self.height > 3.0 * self.width


@dataclass
class Recognition:
    stations: mesh_sections.Stations
    radius: np.ndarray                     # body radius at each station
    envelope: np.ndarray                   # (K, bins) outer radius along each ray
    length: float                          # body length (nose tip to the aft end of the body)
    body: tuple[BodySegment, ...]
    fins: tuple[FinSet, ...]
    lugs: tuple[LaunchLug, ...]
    protrusions: list[Protrusion]
    piece: np.ndarray                      # per section segment: protrusion index, or −1 (body)
    warnings: list[str] = field(default_factory=list)
    front_face: bool = False               # the mesh starts with a flat face, not a pointed nose
    fin_members: tuple[tuple[int, ...], ...] = ()   # per fin set, the protrusions that are its fins


def station_grid(x_min: float, x_max: float, count: int = STATIONS) -> np.ndarray:
    """Station positions at the centres of ``count`` equal strips (never exactly on a flat end face)."""
    dx = (x_max - x_min) / count
    return x_min + (np.arange(count) + 0.5) * dx


def body_radius(envelope: np.ndarray) -> np.ndarray:
    """The median outer radius over roll: the body's own, unaffected by parts covering < ½ of the circumference."""
    return np.median(envelope, axis=1)


def label_cylinder(mask: np.ndarray) -> np.ndarray:
    """Connected regions (4-neighbour) of a (station, roll) mask whose roll axis wraps round: labels 1, 2, …

    Runs along each row are joined with the overlapping runs of the next row (union–find over runs, of which
    there are only a few per station), so no image library is needed.
    """
    k_count, bins = mask.shape
    padded = np.zeros((k_count, bins + 2), bool)
    padded[:, 1:-1] = mask
    edges = np.diff(padded.astype(np.int8), axis=1)
    rows_s, starts = np.nonzero(edges == 1)
    rows_e, ends = np.nonzero(edges == -1)              # runs [start, end) per row, in row order
    n = len(starts)
    labels = np.zeros(mask.shape, dtype=np.int64)
    if n == 0:
        return labels
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    def join(a, b):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    by_row: dict[int, list[int]] = {}
    for i, k in enumerate(rows_s.tolist()):
        by_row.setdefault(k, []).append(i)
    for k, runs in by_row.items():
        if runs and starts[runs[0]] == 0 and ends[runs[-1]] == bins:   # across the θ = 0 seam
            join(runs[0], runs[-1])
        for i in runs:
            for j in by_row.get(k + 1, []):
                if starts[i] < ends[j] and starts[j] < ends[i]:
                    join(i, j)
    roots = np.array([find(i) for i in range(n)])
    _, ids = np.unique(roots, return_inverse=True)
    for i in range(n):
        labels[rows_s[i], starts[i]:ends[i]] = ids[i] + 1
    return labels


def reference_radius(radius: np.ndarray) -> np.ndarray:
    """The body radius to measure protrusions from: beyond the body's ends (fins reaching aft of the tube)
    the nearest end's radius, so what stands there is measured from the body surface, not from the axis."""
    inside = np.flatnonzero(radius > 0)
    if len(inside) == 0:
        return radius
    return np.interp(np.arange(len(radius)), inside, radius[inside])


def _split_off_plate(cells: tuple[np.ndarray, np.ndarray], excess: np.ndarray, envelope: np.ndarray, bins: int):
    """Which cells of a region are the plate's own (the rest: a lug or button touching the fin), and the
    plate's roll angle.

    The plate's core is what stands out more than half its height. A ray just off the plate's plane meets
    its side face, so every cell of the plate lies within its half-thickness (tangentially) of the core's
    plane, as the core's own cells do, give or take a roll bin; a lug beside the fin lies further off.
    """
    ks, js = cells
    w = excess[ks, js]
    core = w > 0.5 * w.max()
    step = 2 * math.pi / bins
    theta = (js + 0.5) * step
    centre = math.atan2(float(np.sin(theta[core]).sum()), float(np.cos(theta[core]).sum()))
    rho = envelope[ks, js]
    off = rho * np.abs(np.sin(np.angle(np.exp(1j * (theta - centre)))))    # tangential distance from the plane
    keep = off <= float(off[core].max()) + 2.0 * step * rho
    return keep, centre % (2 * math.pi)


def find_protrusions(st: mesh_sections.Stations, envelope: np.ndarray, radius: np.ndarray) -> list[Protrusion]:
    """Connected regions (in station × roll) standing out beyond the body by more than PROTRUSION·r_max.

    A thin plate (fin) and a lug touching it form one region: the part off the plate's plane is split off.
    """
    k_count, bins = envelope.shape
    r_max = float(radius.max())
    base = reference_radius(radius)
    excess = envelope - base[:, None]
    mask = excess > PROTRUSION * r_max
    labels = label_cylinder(mask)
    if labels.max() == 0:
        return []
    step = 2 * math.pi / bins
    dx = st.x[1] - st.x[0] if len(st.x) > 1 else 1.0
    regions = []
    for lab in range(1, int(labels.max()) + 1):
        ks, js = np.nonzero(labels == lab)
        if len(ks) == 0:
            continue
        keep, centre = _split_off_plate((ks, js), excess, envelope, bins)
        if not keep.all():
            rest = np.zeros_like(mask)
            rest[ks[~keep], js[~keep]] = True
            sub = label_cylinder(rest)
            span = ks[keep].max() - ks[keep].min() + 1
            parts = []
            for lab2 in range(1, int(sub.max()) + 1):
                k2, j2 = np.nonzero(sub == lab2)
                if len(np.unique(k2)) < 2:
                    continue                     # a stray cell or two at the fin's foot is not a part
                if k2.max() - k2.min() + 1 >= 0.6 * span or _describe(k2, j2, excess, base, st.x, dx, step,
                                                                     None).plate:
                    # Along the whole fin, or itself thin: the fin's own fillet or thicker root.
                    keep |= np.isin(ks * bins + js, k2 * bins + j2)
                else:                              # a lug or button beside the fin: a small tube
                    parts.append((k2, j2))
            plate = _describe(ks[keep], js[keep], excess, base, st.x, dx, step, centre)
            if plate.plate and parts:
                regions.append(plate)
                regions += [_describe(k2, j2, excess, base, st.x, dx, step, None) for k2, j2 in parts]
                continue
        regions.append(_describe(ks, js, excess, base, st.x, dx, step, None))
    return regions


def _describe(ks, js, excess, base, x, dx, step, angle) -> Protrusion:
    w = excess[ks, js]
    theta = (js + 0.5) * step
    if angle is None:
        angle = math.atan2(float((w * np.sin(theta)).sum()), float((w * np.cos(theta)).sum())) % (2 * math.pi)
    widths = []
    for k in np.unique(ks):
        row = excess[k]
        sel = js[ks == k]
        local = row[sel].max()
        n_half = int(np.count_nonzero(row[sel] > 0.5 * local))
        widths.append(n_half * step * (base[k] + 0.5 * local))
    return Protrusion(angle=angle, height=float(w.max()), x0=float(x[ks.min()] - dx / 2),
                      x1=float(x[ks.max()] + dx / 2), width=float(np.median(widths)),
                      stations=np.unique(ks), bins=np.unique(js))


def segment_pieces(st: mesh_sections.Stations, radius: np.ndarray, protrusions: list[Protrusion],
                   bins: int) -> np.ndarray:
    """Which protrusion each section segment belongs to (−1: the body)."""
    k_count = len(st.x)
    grid = np.full((k_count, bins), -1, dtype=np.int64)
    for i, p in enumerate(protrusions):
        ks = p.stations
        # The protrusion's roll bins widened by two bins each side, at the stations it spans.
        js = np.unique(np.concatenate([(p.bins + d) % bins for d in (-2, -1, 0, 1, 2)]))
        grid[np.ix_(ks, js)] = i
    mid = 0.5 * (st.a + st.b)
    rho = np.hypot(mid[:, 0], mid[:, 1])
    far = np.maximum(np.hypot(st.a[:, 0], st.a[:, 1]), np.hypot(st.b[:, 0], st.b[:, 1]))
    j = (np.floor((np.arctan2(mid[:, 1], mid[:, 0]) % (2 * np.pi)) / (2 * np.pi / bins))).astype(np.int64) % bins
    piece = grid[st.station, j]
    r_max = float(radius.max())
    beyond = far > reference_radius(radius)[st.station] + 0.25 * PROTRUSION * r_max
    return np.where(beyond & (rho > 0), piece, -1)


def inner_reach(st: mesh_sections.Stations, piece: np.ndarray, protrusions: list[Protrusion]) -> None:
    """Each protrusion's least distance from the axis (its ``inner``): near the body radius when it
    stands on the body, well beyond it when it floats off (an exploded view)."""
    rho = np.minimum(np.hypot(st.a[:, 0], st.a[:, 1]), np.hypot(st.b[:, 0], st.b[:, 1]))
    for i, p in enumerate(protrusions):
        sel = piece == i
        p.inner = float(rho[sel].min()) if np.any(sel) else 0.0


# --- the body profile ----------------------------------------------------------------------------------

def _shape_candidates():
    """Every named shape, those with a parameter over a grid of it (OpenRocket's ranges, shapes.PARAMETERS)."""
    for shape in shapes.SHAPES:
        if shape == "power":
            for n in np.arange(0.25, 1.0001, 0.025):
                yield shape, float(n)
        elif shape == "parabolic":
            for k in np.arange(0.0, 1.0001, 0.0625):
                yield shape, float(k)
        elif shape == "haack":
            for c in np.arange(1, 16) / 48.0:        # between von Kármán (C = 0) and LV-Haack (C = 1/3)
                yield shape, float(c)
        elif shape == "ogive":
            for p in np.arange(0.1, 1.0001, 0.1):    # secant ogives up to the tangent ogive (p = 1)
                yield shape, float(p)
        else:
            yield shape, None


@dataclass(frozen=True)
class Fit:
    shape: str
    parameter: float | None
    x0: float
    x1: float
    rms: float      # RMS gap over the fitted stretch / the larger end radius
    worst: float    # largest gap / the larger end radius

    @property
    def good(self) -> bool:
        return self.rms <= FIT_TOLERANCE and self.worst <= FIT_WORST


def fit_shape(x: np.ndarray, r: np.ndarray, starts: np.ndarray, ends: np.ndarray, r_fore: float,
              r_aft: float) -> Fit:
    """The named profile, start and end that fit the measured (x, r) best in the least-squares sense
    (cylinders of r_fore/r_aft outside it). A tangent ogive or a Haack nose meets its body tube so gently
    that where it ends is only found by fitting, hence the search over ends."""
    scale = max(r_fore, r_aft, 1e-300)
    best = Fit("conical", None, float(starts[0]), float(ends[-1]), math.inf, math.inf)
    xs0, xe0 = np.meshgrid(starts, ends, indexing="ij")
    xs0, xe0 = xs0.ravel(), xe0.ravel()
    ok = xe0 > xs0
    xs0, xe0 = xs0[ok], xe0[ok]
    if len(xs0) == 0 or r_fore == r_aft:
        return best
    length = (xe0 - xs0)[:, None]
    local = x[None, :] - xs0[:, None]
    for shape, parameter in _shape_candidates():
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            model = shapes.radius(shape, np.clip(local, 0.0, length), length, r_fore, r_aft, parameter)
        model = np.where(local < 0, r_fore, np.where(local > length, r_aft, model))
        gap = np.abs(model - r[None, :])
        rms = np.sqrt(np.mean(gap**2, axis=1)) / scale
        i = int(np.nanargmin(np.where(np.isfinite(rms), rms, np.inf)))
        if rms[i] < best.rms:
            best = Fit(shape, parameter, float(xs0[i]), float(xe0[i]), float(rms[i]), float(gap[i].max() / scale))
    return best


def _runs(x: np.ndarray, r: np.ndarray, tol: float, min_length: float) -> list[list]:
    """Split the stations into runs [first, last, is_cylinder]: a cylinder's radii stay within ``tol`` of each
    other over at least ``min_length`` (and four stations); the stretches between vary."""
    n = len(r)
    tube = np.zeros(n, np.int64)       # 0: varying, else the number of the tube the station is in
    i = 0
    while i < n:
        j, lo, hi = i, r[i], r[i]
        while j + 1 < n and max(hi, r[j + 1]) - min(lo, r[j + 1]) <= tol:
            j += 1
            lo, hi = min(lo, r[j]), max(hi, r[j])
        if j - i >= 3 and x[j] - x[i] >= min_length and r[i] > 0:
            tube[i:j + 1] = tube.max() + 1
            i = j + 1
        else:
            i += 1
    runs: list[list] = []
    for k in range(n):
        if runs and tube[runs[-1][0]] == tube[k]:
            runs[-1][1] = k
        else:
            runs.append([k, k, bool(tube[k])])
    return runs


def _turns(r: np.ndarray, lo: int, hi: int, tol: float) -> list[int]:
    """Stations in (lo, hi) where the radius turns from rising to falling or back by more than ``tol``
    (a nose's base before a narrower shoulder, say): each monotonic stretch is then fitted on its own."""
    turns, direction, extreme = [], 0, lo
    for i in range(lo + 1, hi + 1):
        if direction >= 0 and r[i] >= r[extreme]:
            extreme = i if direction > 0 or r[i] > r[extreme] + tol else extreme
            direction = 1 if r[i] > r[lo] + tol else direction
        elif direction <= 0 and r[i] <= r[extreme]:
            extreme = i if direction < 0 or r[i] < r[extreme] - tol else extreme
            direction = -1 if r[i] < r[lo] - tol else direction
        elif abs(r[i] - r[extreme]) > tol:
            if lo < extreme < hi:
                turns.append(extreme)
            direction, extreme = -direction, i
    return turns


def _join_tubes(pieces: list[tuple[str, int, int]], r: np.ndarray, tol: float) -> list[tuple[str, int, int]]:
    """Two tubes of the same radius with only a small bump between them (a lug's foot, a seam) are one."""
    out = list(pieces)
    k = 0
    while k + 2 < len(out):
        (ka, a0, a1), (ks, s0, s1), (kb, b0, b1) = out[k:k + 3]
        if ka == kb == "tube" and ks != "tube":
            ra, rb = float(np.median(r[a0:a1 + 1])), float(np.median(r[b0:b1 + 1]))
            if abs(ra - rb) <= tol and float(np.max(np.abs(r[s0:s1 + 1] - ra))) <= 3 * tol:
                out[k:k + 3] = [("tube", a0, b1)]
                continue
        k += 1
    return out


def _table(x: np.ndarray, r: np.ndarray, tolerance: float) -> tuple[tuple[float, float], ...]:
    """The measured profile as (x − x[0], r) corners: a Douglas–Peucker simplification within ``tolerance``."""
    if len(x) > 2:
        from shapely.geometry import LineString

        simple = np.asarray(LineString(np.column_stack([x, r])).simplify(tolerance).coords)
        x, r = simple[:, 0], simple[:, 1]
    keep = np.r_[True, np.diff(x) > 0]          # strictly increasing x for interpolation
    x, r = x[keep], r[keep]
    return tuple((float(a - x[0]), float(b)) for a, b in zip(x, r))


def profile_segments(x: np.ndarray, r: np.ndarray, warnings: list[str]) -> tuple[BodySegment, ...]:
    """Body segments following the measured profile from x[0] to x[-1], continuous (no gaps or overlaps).

    Constant-radius runs are tubes; each stretch between them is one nose or transition: the named shape
    that fits it (least squares over the whole stretch, its ends free to move into the neighbouring tubes),
    or, where none fits, the measured profile itself as one tabulated segment. A jump of the radius between
    two stations (a shoulder's face) is its own short step; a stretch is split where it turns from rising to
    falling. ``r[0] == 0``: a pointed nose.
    """
    r_max = float(r.max())
    n = len(x)
    pointed = r[0] == 0.0
    runs = _runs(x, r, 2e-3 * r_max, 0.3 * r_max)
    # Pieces: ("tube", a, b) over stations a..b; ("stretch", lo, hi), monotonic, sharing its end stations
    # with its neighbours; ("step", i, i + 1) between two tubes.
    pieces: list[tuple[str, int, int]] = []
    for a, b, is_flat in runs:
        if is_flat:
            if pieces and pieces[-1][0] == "tube":      # two tubes meeting at a face between two stations
                pieces.append(("step", pieces[-1][2], a))
            pieces.append(("tube", a, b))
            continue
        lo, hi = max(a - 1, 0), min(b + 1, n - 1)
        if lo == hi:
            continue
        cut = lo
        for i in _turns(r, lo, hi, 5e-3 * r_max):
            pieces.append(("stretch", cut, i))
            cut = i
        pieces.append(("stretch", cut, hi))
    pieces = _join_tubes(pieces, r, 2e-3 * r_max)
    tube_r = {k: float(np.median(r[a:b + 1])) for k, (kind, a, b) in enumerate(pieces) if kind == "tube"}

    def end_radius(k, station):
        """The radius where piece k meets a neighbour at ``station``: a tube's own, else the measured one."""
        for j in (k - 1, k + 1):
            if j in tube_r and pieces[j][1] <= station <= pieces[j][2]:
                return tube_r[j]
        return float(r[station])

    segments: list[BodySegment] = []
    counts: dict[str, int] = {}

    def name_for(kind):
        counts[kind] = counts.get(kind, 0) + 1
        return kind if counts[kind] == 1 else f"{kind} {counts[kind]}"

    def add(kind, x0, x1, r0, r1, **shape):
        if x1 > x0:
            segments.append(BodySegment(kind, name_for(kind), x0, x1 - x0, r0, r1, structure=NO_MASS, **shape))
        return max(x0, x1)

    cursor = float(x[0])           # where the profile modelled so far ends
    for k, (kind, lo, hi) in enumerate(pieces):
        if kind == "tube":
            nxt = pieces[k + 1] if k + 1 < len(pieces) else None
            end = float(x[-1]) if nxt is None else None
            if end is not None:
                cursor = add("body", cursor, end, tube_r[k], tube_r[k])
            continue                # its aft end is where the next piece starts (fitted or not)
        prev_tube = k - 1 in tube_r
        next_tube = k + 1 in tube_r
        r_fore = 0.0 if (lo == 0 and pointed) else end_radius(k, lo)
        r_aft = end_radius(k, hi)
        seg_kind = "nose" if (lo == 0 and pointed) else "transition"
        fit = None
        if kind == "stretch" and hi - lo >= 2 and r_fore != r_aft:
            reach = max(4, (hi - lo) // 3)
            s_lo = max(pieces[k - 1][1] + 1, lo - reach) if prev_tube else lo
            e_hi = min(pieces[k + 1][2] - 1, hi + reach) if next_tube else hi
            starts = np.linspace(x[s_lo], x[lo], 4 * (lo - s_lo) + 1) if prev_tube else np.array([x[lo]])
            starts = starts[starts >= cursor]
            if len(starts) == 0:
                starts = np.array([max(cursor, float(x[lo]))])
            ends = np.linspace(x[hi], x[e_hi], 4 * (e_hi - hi) + 1) if next_tube else np.array([x[hi]])
            fit = fit_shape(x[s_lo:e_hi + 1], r[s_lo:e_hi + 1], starts, ends, r_fore, r_aft)
        good = fit is not None and fit.good
        x0 = max(fit.x0, cursor) if good else max(float(x[lo]), cursor)
        x1 = fit.x1 if good else float(x[hi])
        if prev_tube:
            cursor = add("body", cursor, x0, r_fore, r_fore)
        x0 = cursor                  # a flat front face or the previous piece's end: no gap
        if good:
            cursor = add(seg_kind, x0, x1, r_fore, r_aft, shape=fit.shape, parameter=fit.parameter)
        elif kind == "step" or hi - lo < 2:
            cursor = add(seg_kind, x0, x1, r_fore, r_aft)
        else:
            px = np.concatenate([[x0], x[lo + 1:hi], [x1]])
            pr = np.concatenate([[r_fore], r[lo + 1:hi], [r_aft]])
            keep = np.r_[True, np.diff(px) > 0]
            if fit is not None and math.isfinite(fit.rms):
                warnings.append(f"{seg_kind}{'' if seg_kind == 'nose' else ' at x = %.1f mm' % (x0 * 1000)}: no named "
                                f"shape fits within {FIT_TOLERANCE:.1%} RMS of the radius (best {_shape_label(fit)}, "
                                f"{fit.rms:.1%} RMS, {fit.worst:.1%} at worst): the measured profile is used as it is")
            cursor = add(seg_kind, x0, x1, r_fore, r_aft, shape="table",
                         table=_table(px[keep], pr[keep], 1e-3 * r_max))
    return tuple(segments)


def _shape_label(fit: Fit) -> str:
    return fit.shape if fit.parameter is None else f"{fit.shape} {fit.parameter:.3g}"


# --- fins ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Plate:
    """A fin plate as measured from its sections."""
    thickness: float      # normal to the plate
    cant: float           # rad: the plate's chord turned from the axis about its span line
    angle: float          # rad: the roll angle of its span line
    pivot: float          # x where its plane meets the axis (the span line it is canted about)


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
    cant, angle, pivot = 0.0, p.angle, 0.5 * (p.x0 + p.x1)
    if len(rows) >= 6 and np.ptp(rows[:, 0]) > 0 and np.ptp(rows[:, 1]) > 0:
        design = np.column_stack([np.ones(len(rows)), rows[:, 0], rows[:, 1]])
        (off, slope, turn), *_ = np.linalg.lstsq(design, rows[:, 2], rcond=None)
        if abs(turn) < 0.1:
            angle = (p.angle + math.atan(turn)) % (2 * math.pi)
        if abs(slope) > math.tan(math.radians(0.5)):    # less is faceting and fillets, not a cant
            cant = math.atan(slope)
            pivot = -off / slope
            cos_cant = math.cos(cant)
    return Plate(float(np.median(spread)) * cos_cant, cant, angle, pivot)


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


def fin_planform(tris: np.ndarray, p: Protrusion, root_radius: float, dx: float,
                 x_range: tuple[np.ndarray, np.ndarray] | None = None, notes: list[str] | None = None):
    """The fin's planform from the mesh cut by the plane through the axis and the fin: ((x, y) points, x_le).

    The cut is clipped just above the body surface (ρ > r_b + δ, δ = 0.5 % r_b, beyond the facets of the
    body's polygon) and the clipped edge is lowered onto the root (y = 0).
    """
    import shapely

    delta = 5e-3 * root_radius
    clip = shapely.box(p.x0 - 2 * dx, root_radius + delta, p.x1 + 2 * dx, root_radius + 4 * p.height + 1.0)
    # A hair off the fin's centre plane, so the plane does not pass exactly through body vertices. First only
    # the triangles near the fin (enough for a fin that is its own shell); if that linework does not close
    # into the fin (a fin fused with the body into one shell), the whole mesh.
    fin = None
    if x_range is not None:
        near = np.flatnonzero((x_range[1] >= p.x0 - 3 * dx) & (x_range[0] <= p.x1 + 3 * dx))
        fin = shapely.intersection(mesh_sections.axial_section(tris, p.angle + 1e-5, near), clip)
        if fin.is_empty or fin.area < 0.5 * p.height * (p.x1 - p.x0) * 0.3:
            fin = None
    if fin is None:
        fin = shapely.intersection(mesh_sections.axial_section(tris, p.angle + 1e-5), clip)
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
    # Douglas–Peucker keeps different corners from different starting points: start the ring at its
    # canonical corner (normalize), so the outline does not depend on the order of the file's triangles.
    fin = shapely.normalize(fin).simplify(1e-4 * p.height, preserve_topology=True)
    ring = np.asarray(fin.exterior.coords)[:-1]
    y = ring[:, 1] - root_radius
    on_root = y <= delta * (1 + 1e-9) + 1e-12
    if not np.any(on_root):
        return None
    # Lower each clipped vertex onto the root along the fin edge it belongs to (not straight down).
    xr = ring[:, 0].copy()
    n = len(ring)
    for i in np.flatnonzero(on_root):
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
    pts = pts[keep]
    x_le = float(pts[0, 0])
    pts[:, 0] -= x_le
    return pts, x_le


def is_fin(p: Protrusion, body_radius: float) -> bool:
    """A thin plate standing out at least FIN_MIN_SPAN and running at least FIN_MIN_CHORD body radii."""
    return p.plate and p.height >= FIN_MIN_SPAN * body_radius and p.x1 - p.x0 >= FIN_MIN_CHORD * body_radius


def fin_sets(tris, st, radius, protrusions, piece, warnings):
    """Group the fins (plates big enough) that overlap axially into fin sets; the aft-most set first.

    Returns (fin sets, the protrusion indices of each set's fins)."""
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
    x_range = (np.minimum(np.minimum(tx[:, 0], tx[:, 1]), tx[:, 2]), np.maximum(np.maximum(tx[:, 0], tx[:, 1]), tx[:, 2]))
    out, member_sets = [], []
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
        planforms, notes = [], []
        plates = {i: fin_plate_measure(st, radius, piece, protrusions[i], i) for i in members}
        cant = float(np.median([plates[i].cant for i in members]))
        for i in members:
            try:
                if cant:   # cut in the fin's own plane, not across it
                    plate = plates[i]
                    aligned = dataclasses.replace(protrusions[i], angle=plate.angle)
                    res = fin_planform(_uncanted(tris, aligned, plate, dx), aligned, r_b, dx, None, notes)
                    if res is not None:
                        res = (res[0], plate.pivot + (res[1] - plate.pivot) * math.cos(cant))
                else:
                    res = fin_planform(tris, protrusions[i], r_b, dx, x_range, notes)
            except (GEOSException, ValueError, IndexError) as exc:   # degenerate linework
                notes.append(f"a fin's outline could not be cut from the mesh ({type(exc).__name__}): that fin "
                             "is left out of the set's planform")
                res = None
            if res is not None:
                planforms.append((i, res))
        warnings += sorted(set(notes))
        if not planforms:
            warnings.append(f"could not cut a planform from the fins at x = {lead.x0 * 1000:.1f} mm: left out of the CP")
            continue
        areas = []
        from shapely.geometry import Polygon
        for _, (pts, _) in planforms:
            areas.append(Polygon(pts).area)
        areas = np.asarray(areas)
        ref = int(np.argsort(areas)[len(areas) // 2])       # the median fin stands for the set
        i_ref, (pts, x_le) = planforms[ref]
        count = len(members)
        if areas.max() - areas.min() > 0.03 * areas.max():
            warnings.append(f"the {count} fins differ in area by {(areas.max() - areas.min()) / areas.max():.0%}: "
                            "the median one is used for all")
        angles = np.array([protrusions[i].angle for i in members])
        spacing = np.diff(np.r_[angles, angles[0] + 2 * math.pi])
        uneven = float(np.max(np.abs(spacing - 2 * math.pi / count)))
        if count > 1 and uneven > math.radians(2):
            warnings.append(f"the {count} fins are not evenly spaced (off by up to {math.degrees(uneven):.0f}°): "
                            "treated as evenly spaced")
        thickness = float(np.median([plates[i].thickness for i in members]))
        if cant:
            warnings.append(f"the {count} fins are canted by {math.degrees(cant):.1f}°: their planform is measured "
                            "in their own plane")
        name = f"{count} fins" if g_index == 0 else f"{count} forward fins (canards?)"
        if g_index > 0:
            warnings.append(f"a second set of {count} fins ahead of the main fins at x = {x_le * 1000:.1f} mm "
                            "(canards?) is treated as another fin set; no fin–fin interference between sets")
        out.append(FinSet(name=name, count=count, planform=tuple(map(tuple, pts)), x_root_le=x_le,
                          thickness=thickness, body_radius=r_b, kind="freeform", roll=float(angles[0]),
                          cant=cant, structure=NO_MASS))
        member_sets.append(tuple(members))
    return tuple(out), tuple(member_sets)    # the main (aft-most) set first, as a design lists it


def other_parts(protrusions: list[Protrusion], fins: set[int], warnings: list[str]) -> tuple[LaunchLug, ...]:
    """Protrusions that are not fins: recorded as lugs/buttons (drag and outline, no lift), each explained."""
    out = []
    for i, p in enumerate(protrusions):
        if i in fins:
            continue
        out.append(LaunchLug(name=f"protrusion {len(out) + 1} (lug?)", x=p.x0, length=p.x1 - p.x0, outer_diameter=p.height,
                             structure=Structure(density=0.0)))
        warnings.append(f"a protrusion that is not a fin ({p.height * 1000:.1f} mm high, {(p.x1 - p.x0) * 1000:.1f} mm "
                        f"long at x = {p.x0 * 1000:.1f} mm, roll {math.degrees(p.angle):.0f}°: a launch lug, rail "
                        "button or pod?) is in the mass and the lateral outline but not in the Barrowman CP")
    return tuple(out)


def turned(rec: Recognition, angle: float) -> Recognition:
    """The recognition seen in a frame rolled by ``angle`` about the axis (sections, roll angles)."""
    dtype = rec.stations.a.dtype
    c, s = dtype.type(math.cos(angle)), dtype.type(math.sin(angle))

    def roll(p):   # y' = c·y + s·z, z' = −s·y + c·z, element-wise (a BLAS product stalls on busy cores)
        return np.column_stack([c * p[:, 0] + s * p[:, 1], c * p[:, 1] - s * p[:, 0]])
    st = dataclasses.replace(rec.stations, a=roll(rec.stations.a), b=roll(rec.stations.b))
    prot = [dataclasses.replace(p, angle=(p.angle - angle) % (2 * math.pi)) for p in rec.protrusions]
    fins = tuple(dataclasses.replace(f, roll=(f.roll - angle) % (2 * math.pi)) for f in rec.fins)
    shift = int(round(angle / (2 * math.pi / rec.envelope.shape[1])))
    return dataclasses.replace(rec, stations=st, protrusions=prot, fins=fins,
                               envelope=np.roll(rec.envelope, -shift, axis=1))   # to the nearest bin


def recognise(tris: np.ndarray, warnings: list[str], stations_count: int = STATIONS,
              bins: int = ROLL_BINS) -> Recognition:
    x_min, x_max = float(tris[:, :, 0].min()), float(tris[:, :, 0].max())
    x = station_grid(x_min, x_max, stations_count)
    st = mesh_sections.stations(tris, x)
    env = mesh_sections.radial_envelope(st, bins)
    radius = body_radius(env)
    if radius.max() <= 0:
        raise ValueError("no body of revolution found")
    prot = find_protrusions(st, env, radius)
    piece = segment_pieces(st, radius, prot, bins)
    inner_reach(st, piece, prot)
    inside = np.flatnonzero(radius > 0)
    k_first, k_last = int(inside.min()), int(inside.max())
    dx = x[1] - x[0]
    if k_last == len(x) - 1:
        length = x_max
    else:
        length = float(x[k_last] + 0.5 * dx)
        warnings.append("parts extend behind the aft end of the body (fins?): the body's end is placed to within "
                        f"{dx * 500:.2f} mm")
    # A pointed nose starts near the axis; a flat front face (a fin can or tube alone) at once at full radius.
    near = radius[k_first: k_first + max(4, stations_count // 20)]
    front_face = bool(radius[k_first] > 0.5 * near.max())
    start = x_min if k_first == 0 else float(x[k_first] - 0.5 * dx)
    # The aft end lies half a strip behind the last station: continue the profile's last slope to it.
    slope = (radius[k_last] - radius[k_last - 1]) / dx if k_last > k_first else 0.0
    r_end = max(float(radius[k_last] + slope * (length - x[k_last])), 0.0)
    body_x, body_r = x[k_first: k_last + 1], radius[k_first: k_last + 1]
    if front_face:
        px, pr = np.concatenate([[start], body_x, [length]]), np.concatenate([[body_r[0]], body_r, [r_end]])
    else:
        px, pr = np.concatenate([[start], body_x, [length]]), np.concatenate([[0.0], body_r, [r_end]])
    # Gaps (stations with nothing on the axis, between parts apart along it: an exploded view) are bridged
    # at the radius either side so the profile stays one piece; ``classify`` reports them.
    gap = pr <= 0
    gap[0] = gap[-1] = False
    if gap.any():
        pr[gap] = np.interp(px[gap], px[~gap], pr[~gap])
    body = profile_segments(px - x_min, pr, warnings)
    fins, members = fin_sets(tris, st, radius, prot, piece, warnings)
    lugs = other_parts(prot, {i for m in members for i in m}, warnings)
    _report_pointed_tail(body, fins, warnings)
    _report_tail_tube(body, fins, warnings)
    return Recognition(stations=st, radius=radius, envelope=env, length=length - x_min, body=body, fins=fins,
                       lugs=lugs, protrusions=prot, piece=piece, warnings=warnings, front_face=front_face,
                       fin_members=members)


def _report_pointed_tail(body: tuple[BodySegment, ...], fins: tuple[FinSet, ...], warnings: list[str]) -> None:
    """A last piece aft of the fins narrowing to a point is most likely a visual plume or a nozzle model."""
    if len(body) < 2 or not fins:
        return
    last, r_max = body[-1], max(max(s.r_fore, s.r_aft) for s in body)
    main = fins[0]
    # From the fin root's trailing edge on (a fitted shape's start may move a little into the tube before it).
    fins_end = main.x_root_le + 0.9 * main.root_chord
    if last.kind == "transition" and last.r_aft < POINTED * last.r_fore and last.x0 >= fins_end \
            and last.r_aft < POINTED * r_max:
        warnings.append(f"'{last.name}': the mesh narrows to a point over the last {last.length * 1000:.1f} mm, aft "
                        "of the fins (a visual flame plume or a motor nozzle model?): modelled as a tail cone, which "
                        "moves the CP forward; remove it from the export if it is not part of the rocket")


def _report_tail_tube(body: tuple[BodySegment, ...], fins: tuple[FinSet, ...], warnings: list[str]) -> None:
    """Narrower tubes reaching more than TAIL_TUBE calibers aft of the fins: most likely a motor or a motor
    tube left in the export (an OpenSCAD model that places the inner tube so). They count, so they are named."""
    if not fins:
        return
    r_max = max(max(s.r_fore, s.r_aft) for s in body)
    fins_end = max(f.x_root_le + f.root_chord for f in fins)
    tail = [s for s in body if s.kind == "body" and s.x0 >= fins_end - 0.02 * r_max and s.r_fore < 0.9 * r_max]
    reach = body[-1].x1 - fins_end
    if tail and reach > TAIL_TUBE * 2 * r_max:
        d = 2 * max(s.r_fore for s in tail)
        warnings.append(f"a tube {d * 1000:.1f} mm across, narrower than the body ({2 * r_max * 1000:.1f} mm), reaches "
                        f"{reach * 1000:.1f} mm behind the fins (a motor or motor tube left in the export?): it "
                        "counts in the mass and the outline, and the step down to it moves the CP forward; remove "
                        "it from the export if the rocket does not fly with it")
