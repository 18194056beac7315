"""What stands out beyond a mesh's body of revolution: connected regions of its cross-sections in station × roll,
each a ``Protrusion`` (a fin plate, a lug, a button), and which section segments belong to which.

The body radius at each station is the median outer radius over roll (recognise.body_radius); a region is
what stands out more than PROTRUSION of the largest radius; a lug touching a fin is split off the plate.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import sections as mesh_sections

PROTRUSION = 0.03       # of the maximum body radius: what stands out less is surface detail
PLATE_RATIO = 3.0       # a plate (a fin) stands out more than this times its width
COPY_HEIGHT = 0.05      # of the taller: rotational copies (fins of one set) stand out alike to this …
COPY_WIDTH = 0.2        # … are as wide to this of the wider (the roll bins cut each copy differently) …
COPY_STATIONS = 2       # … and start and end within this many stations of each other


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
    plate_as: bool | None = None   # its rotational copies' common reading, where theirs differed (``copies``)
    air: float = 0.0      # between the body surface and its inner edge (0 standing on the body: ``inner_reach``)

    @property
    def plate(self) -> bool:
        """Standing out, itself, more than PLATE_RATIO times its width: the air under a part standing off is not
        its own height (a spare nose 13.8 mm across, lying 17.6 mm beside rt_demo's tube, was a 'fin')."""
        return self.plate_as if self.plate_as is not None else self.height - self.air > PLATE_RATIO * self.width


def copies(protrusions: list[Protrusion], dx: float) -> list[list[int]]:
    """Groups of two or more protrusions alike in height, width and axial extent: rotational copies (a fin
    set, thick or thin), each group in the order found."""
    groups: list[list[int]] = []
    for i, p in enumerate(protrusions):
        for g in groups:
            q = protrusions[g[0]]
            if abs(p.x0 - q.x0) <= COPY_STATIONS * dx and abs(p.x1 - q.x1) <= COPY_STATIONS * dx \
                    and abs(p.height - q.height) <= COPY_HEIGHT * max(p.height, q.height) \
                    and abs(p.width - q.width) <= COPY_WIDTH * max(p.width, q.width):
                g.append(i)
                break
        else:
            groups.append([i])
    return [g for g in groups if len(g) > 1]


def _read_copies_alike(protrusions: list[Protrusion], dx: float) -> None:
    """Rotational copies on either side of the plate's height-to-width limit (one of three identical fins
    10 mm thick read as a fin, two as lugs: the roll bins cut each a little differently) are all read as
    the median copy is."""
    for group in copies(protrusions, dx):
        ratios = [(protrusions[i].height - protrusions[i].air) / max(protrusions[i].width, 1e-300) for i in group]
        readings = {protrusions[i].plate for i in group}
        if len(readings) > 1:
            plate = bool(np.median(ratios) > PLATE_RATIO)
            for i in group:
                protrusions[i].plate_as = plate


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
    _read_copies_alike(regions, dx)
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


def inner_reach(st: mesh_sections.Stations, piece: np.ndarray, protrusions: list[Protrusion],
                radius: np.ndarray) -> None:
    """Each protrusion's least distance from the axis (its ``inner``): near the body radius when it
    stands on the body, well beyond it when it floats off (an exploded view); and the air under it, from the
    body surface (``radius``'s reference, its median over the protrusion's stations) to that, and its width
    measured where it stands (``_describe`` takes the roll it spans at half its height above the body)."""
    rho = np.minimum(np.hypot(st.a[:, 0], st.a[:, 1]), np.hypot(st.b[:, 0], st.b[:, 1]))
    base = reference_radius(radius)
    for i, p in enumerate(protrusions):
        sel = piece == i
        p.inner = float(rho[sel].min()) if np.any(sel) else 0.0
        r_b = float(np.median(base[p.stations]))
        p.air = max(0.0, p.inner - r_b) if np.any(sel) else 0.0
        if p.air > 0:   # its width, an angle times the radius half its height out, at its own half-height
            p.width *= (r_b + 0.5 * (p.air + p.height)) / (r_b + 0.5 * p.height)
