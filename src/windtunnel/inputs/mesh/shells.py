"""The shells of a closed triangle soup, and where each lies in the others' solid (rays along the axis).

``labels``: the shells, as the triangles joined across edges two triangles share (an edge more triangles
share, where shells touch, joins none; the open pieces that leaves are joined again along the edges each
uses an odd number of times). ``Rays``: a grid of rays along x through the mesh, each crossing signed by
the triangle's winding, so that along a ray the winding number W (how many shells enclose a point: 1 in
solid, 0 outside or in a cavity, 2 where two shells overlap) is a running sum; the lengths of the runs give
each shell's volume, the part of it that another shell also encloses, and the part inside the others' solid.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import InputError

RAYS_ACROSS = 200          # rays along the widest transverse extent of the mesh
MAX_PAIRS = 20_000_000     # (triangle, ray) candidates tested at most: time; the grid is coarsened beyond it
CHUNK_PAIRS = 1_000_000    # … tested at once: memory (some 15 float64 temporaries each)


# The most shells read: a rocket's parts with every lug, button and screw are tens; the per-shell steps (the
# body's shells, the gaps between them) cost shells x triangles, and 10^5 pieces of a failed export asked 107 GB.
MAX_SHELLS = 1_000


def check_count(label: np.ndarray, file: str) -> None:
    """Refuse more than MAX_SHELLS shells in ``label`` (``labels``'s), in one line naming the count."""
    count = int(label.max()) + 1 if len(label) else 0
    if count > MAX_SHELLS:
        raise InputError(file, "", f"{count:,} separate shells (pieces sharing no edge) is more than the "
                                   f"{MAX_SHELLS:,} read: a failed export, or triangles written without shared "
                                   "corners? Export the rocket again as closed solids (or merge its vertices)")


def _components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    graph = coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def labels(tris32: np.ndarray) -> np.ndarray:
    """Per triangle, the index of the shell it belongs to (0 …), corners matched by their exact coordinates."""
    from .solid import _vertex_hash

    n = len(tris32)
    _, vertex = np.unique(_vertex_hash(tris32).ravel(), return_inverse=True)
    vertex = vertex.reshape(-1, 3).astype(np.int64)
    directed = np.stack([vertex, vertex[:, [1, 2, 0]]], axis=2).reshape(-1, 2)
    forward = directed[:, 0] < directed[:, 1]
    ends = np.sort(directed, axis=1)
    key = ends[:, 0] * (int(vertex.max()) + 1) + ends[:, 1]
    order = np.argsort(key, kind="stable")          # corners by edge, each edge's uses in file order
    starts = np.flatnonzero(np.r_[True, key[order][1:] != key[order][:-1]])
    uses = np.diff(np.r_[starts, len(order)])
    tri = order // 3
    two = starts[uses == 2]
    a, b = [tri[two]], [tri[two + 1]]
    # An edge more triangles share (shells touching along it): each use joined to the nearest one after it in
    # the file that runs the other way (an exporter writes a shell's triangles together), as brackets pair.
    # Most such edges hold two shells' uses one after the other: paired by neighbours at once.
    many = uses > 2
    first_of = np.repeat(starts, uses)                      # per sorted corner, its edge's first position
    pos = np.arange(len(order)) - first_of
    even = np.flatnonzero(np.repeat(many & (uses % 2 == 0), uses) & (pos % 2 == 0))
    opposite = forward[order[even]] != forward[order[even + 1]]
    edge_ok = np.ones(len(starts), bool)
    edge_ok[np.searchsorted(starts, first_of[even[~opposite]])] = False
    ok = edge_ok[np.searchsorted(starts, first_of[even])]
    a.append(tri[even[ok]])
    b.append(tri[even[ok] + 1])
    rest = many & ~(edge_ok & (uses % 2 == 0))
    for start, count in zip(starts[rest], uses[rest]):
        waiting: dict[bool, list[int]] = {True: [], False: []}
        for k in order[start:start + count]:
            if waiting[not forward[k]]:
                a.append(np.array([waiting[not forward[k]].pop() // 3]))
                b.append(np.array([k // 3]))
            else:
                waiting[bool(forward[k])].append(k)
    shell = _components(n, np.concatenate(a), np.concatenate(b))
    return _closed_up(shell, key, np.arange(3 * n) // 3)


def _closed_up(shell: np.ndarray, key: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """The shells with those left open (an edge used an odd number of times in it) joined along such edges;
    ``key`` and ``tri``: each corner's edge and triangle."""
    per = np.unique(shell[tri].astype(np.int64) * (int(key.max()) + 1) + key, return_counts=True)
    odd = per[0][per[1] % 2 == 1]
    owner, at = odd // (int(key.max()) + 1), odd % (int(key.max()) + 1)
    by = np.argsort(at, kind="stable")
    owner, at = owner[by], at[by]
    same = np.flatnonzero(at[1:] == at[:-1])
    group = _components(int(shell.max()) + 1, owner[same], owner[same + 1])
    return np.unique(group[shell], return_inverse=True)[1]


@dataclass(frozen=True)
class Rays:
    """The crossings of a grid of rays along x, sorted along each ray; rays whose crossings do not close
    (a ray grazing an edge) are left out."""
    ray: np.ndarray        # (E,) the ray of each crossing
    x: np.ndarray          # (E,) where it crosses
    step: np.ndarray       # (E,) +1 entering the triangle's shell, −1 leaving it
    shell: np.ndarray      # (E,) the crossed triangle's shell
    tri: np.ndarray        # (E,) the crossed triangle
    cell: float            # the area each ray stands for
    origin: tuple[float, float]   # (y, z) of ray 0 …
    spacing: float         # … the rays' spacing, and how many rays one step in y is
    width: int

    def across(self, ray: np.ndarray) -> np.ndarray:
        """(y, z) of the rays ``ray``."""
        return np.asarray(self.origin) + self.spacing * np.column_stack([ray // self.width, ray % self.width])

    def runs(self, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(the running sum along each ray of ``weights`` after each crossing, the length from it to the next
        crossing of the same ray, 0 at a ray's last)."""
        running = np.cumsum(weights)
        length = np.zeros(len(self.x))
        same = self.ray[1:] == self.ray[:-1]
        length[:-1][same] = (self.x[1:] - self.x[:-1])[same]
        return running, length


def rays(t: np.ndarray, shell: np.ndarray, spacing: float | None = None) -> Rays:
    """Cast the grid of rays along x through the triangles ``t`` (rocket frame), ``spacing`` apart (RAYS_ACROSS
    along the widest transverse extent unless given; wider where that would test more than MAX_PAIRS)."""
    t = np.asarray(t, dtype=np.float64)
    y, z = t[:, :, 1], t[:, :, 2]
    lo = np.array([y.min(), z.min()])
    span = float(max(y.max() - lo[0], z.max() - lo[1]))
    h = span / RAYS_ACROSS if spacing is None else spacing
    # corners' bounding boxes in grid indices; the grid offset by an irrational fraction of a step, so that
    # no ray runs exactly along an edge of a mesh drawn on round numbers
    origin = lo - h * np.array([0.6180339887, 0.4142135624])
    while True:
        i0 = np.ceil((y.min(axis=1) - origin[0]) / h).astype(np.int64)
        i1 = np.floor((y.max(axis=1) - origin[0]) / h).astype(np.int64)
        j0 = np.ceil((z.min(axis=1) - origin[1]) / h).astype(np.int64)
        j1 = np.floor((z.max(axis=1) - origin[1]) / h).astype(np.int64)
        ni, nj = (i1 - i0 + 1).clip(min=0), (j1 - j0 + 1).clip(min=0)
        if int((ni * nj).sum()) <= MAX_PAIRS:
            break
        h *= 1.5
    count = ni * nj
    width = int(j1.max(initial=0)) + 1
    ends, parts, start = np.cumsum(count), [], 0
    while start < len(t):       # memory: the triangles in chunks of about CHUNK_PAIRS candidates
        stop = max(start + 1, int(np.searchsorted(ends, ends[start] - count[start] + CHUNK_PAIRS, side="right")))
        sel = np.arange(start, stop)
        parts.append(_hits(t, sel, count[sel], i0[sel], j0[sel], nj[sel], origin, h, width))
        start = stop
    ray, x, step, tri = (np.concatenate([p[k] for p in parts]) for k in range(4))
    order = np.lexsort((x, ray))
    ray, x, step, tri = ray[order], x[order], step[order], tri[order]
    sh = shell[tri]
    # every shell's crossings along a ray sum to zero, or the ray grazed an edge (counted twice or not at all)
    key = ray * (int(sh.max(initial=0)) + 1) + sh
    keys, inverse = np.unique(key, return_inverse=True)
    open_key = np.bincount(inverse, weights=step) != 0
    bad = np.unique(keys[open_key] // (int(sh.max(initial=0)) + 1))
    keep = ~np.isin(ray, bad)
    return Rays(ray[keep], x[keep], step[keep], sh[keep], tri[keep], h * h, tuple(origin), h, width)


def _hits(t: np.ndarray, sel: np.ndarray, count: np.ndarray, i0: np.ndarray, j0: np.ndarray, nj: np.ndarray,
          origin: np.ndarray, h: float, width: int):
    """(ray, x, step, triangle) of every ray the triangles ``sel`` are crossed by: the grid points in each one's
    bounding box inside its projection on (y, z)."""
    tri = np.repeat(sel, count)
    k = np.arange(len(tri)) - np.repeat(np.cumsum(count) - count, count)
    gi = np.repeat(i0, count) + k // np.repeat(nj, count)
    gj = np.repeat(j0, count) + k % np.repeat(nj, count)
    py, pz = origin[0] + gi * h, origin[1] + gj * h
    a, b, c = t[tri, 0], t[tri, 1], t[tri, 2]
    d = (b[:, 1] - a[:, 1]) * (c[:, 2] - a[:, 2]) - (c[:, 1] - a[:, 1]) * (b[:, 2] - a[:, 2])
    with np.errstate(divide="ignore", invalid="ignore"):
        u = ((py - a[:, 1]) * (c[:, 2] - a[:, 2]) - (c[:, 1] - a[:, 1]) * (pz - a[:, 2])) / d
        v = ((b[:, 1] - a[:, 1]) * (pz - a[:, 2]) - (py - a[:, 1]) * (b[:, 2] - a[:, 2])) / d
        hit = (d != 0) & (u >= 0) & (v >= 0) & (u + v <= 1)
    u, v, d = u[hit], v[hit], d[hit]
    x = (1 - u - v) * a[hit, 0] + u * b[hit, 0] + v * c[hit, 0]
    step = np.where(d < 0, 1, -1)          # the normal's x against the ray's direction: entering
    return gi[hit] * width + gj[hit], x, step, tri[hit]


def overlaps(r: Rays, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Per outward shell (0 for the others): (its volume, the part of it where W ≥ 2: another shell, or a
    second layer of its own (copies sharing corners), encloses it too)."""
    total, length = r.runs(r.step)
    volume, overlapped = np.zeros(count), np.zeros(count)
    for s in np.unique(r.shell):
        own, _ = r.runs(np.where(r.shell == s, r.step, 0))
        inside = own >= 1
        volume[s] = float(length[inside].sum()) * r.cell
        overlapped[s] = float(length[inside & (total >= 2)].sum()) * r.cell
    return volume, overlapped


def facing(r: Rays) -> dict[tuple[int, int], np.ndarray]:
    """Per pair of shells (a < b) that one leaves and the other enters next along a ray, each such stretch as a
    row (its length, where it starts, its ray; length 0 where the two touch or overlap there) and whether no
    shell encloses it (air between them)."""
    total, _ = r.runs(r.step)
    i = np.flatnonzero((r.ray[1:] == r.ray[:-1]) & (r.shell[1:] != r.shell[:-1]) & (r.step[1:] != r.step[:-1]))
    leave = np.where(r.step[i] < 0, i, i + 1)                  # the one left, and the one entered
    enter = np.where(r.step[i] < 0, i + 1, i)
    length = np.where(r.step[i] < 0, r.x[i + 1] - r.x[i], 0.0)  # entered first: they overlap along the ray
    empty = (r.step[i] < 0) & (total[i] == 0)
    a, b = np.minimum(r.shell[leave], r.shell[enter]), np.maximum(r.shell[leave], r.shell[enter])
    n = int(r.shell.max(initial=0)) + 1
    key = a * n + b
    order = np.argsort(key, kind="stable")
    rows = np.column_stack([length, r.x[i], r.ray[i], empty])[order]
    keys, starts = np.unique(key[order], return_index=True)
    return {(int(k // n), int(k % n)): part for k, part in zip(keys, np.split(rows, starts[1:]))}


def shared(r: Rays, a: int, b: int) -> float:
    """The volume that shell ``a`` encloses twice over (``a`` == ``b``: in two layers of its own) or that
    both ``a`` and ``b`` enclose."""
    own, length = r.runs(np.where(r.shell == a, r.step, 0))
    if a == b:
        return float(length[own >= 2].sum()) * r.cell
    other, _ = r.runs(np.where(r.shell == b, r.step, 0))
    return float(length[(own >= 1) & (other >= 1)].sum()) * r.cell


def filled(r: Rays, inner: int, outer: int) -> float:
    """The share of ``outer``'s solid, on the rays that cross ``inner``, that ``inner`` encloses too: near 1 where
    ``inner`` is a hollow part's inner wall (the part about it a wall thick), small where a part is set deep into a
    bigger one drawn solid (a shoulder in a solid body, the body going on past it)."""
    crossing = np.isin(r.ray, np.unique(r.ray[r.shell == inner]))
    own, length = r.runs(np.where(r.shell == outer, r.step, 0))
    size = float(length[crossing & (own >= 1)].sum()) * r.cell
    return shared(r, inner, outer) / size if size > 0 else 0.0


def inside_solid(r: Rays, shell: int, solid: np.ndarray) -> float:
    """The fraction of the region ``shell`` encloses (whichever way it is wound) that lies where the shells
    marked in ``solid`` (outward ones) enclose: W ≥ 1 counting only them. 0 when no ray crosses it."""
    own, length = r.runs(np.where(r.shell == shell, r.step, 0))
    others, _ = r.runs(np.where(solid[r.shell] & (r.shell != shell), r.step, 0))
    region = own != 0
    size = float(length[region].sum())
    return float(length[region & (others >= 1)].sum()) / size if size > 0 else 0.0


SAMPLES = 60_000       # points spread over the whole surface to measure the gaps between shells
FEW_POINTS = 256       # a shell sampled at fewer points is searched for in one tree of all of them
BOUND_POINTS = 256     # a bigger one's points first searched from: their nearest bounds the search from all


def gaps(t: np.ndarray, shell: np.ndarray, which: np.ndarray,
         beyond: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(for each shell in ``which``, the distance from it to the nearest other shell, to within the second
    value's (each shell's): the spacing of the points the surfaces are sampled at, their corners and points spread
    by area). Measured over the whole surface, then again over the triangles that can hold the nearest point
    alone (within the gap of the shell's box): SAMPLES over a lug and the strip of tube beside it, not over the
    whole rocket, which left a lug 1 mm off the body within its 2 mm of error.
    ``beyond`` (per shell of ``which``): the gap the caller asks ``gap - error > beyond`` of. Where the whole-surface
    reading already answers it as the finer one would (at most ``beyond``; or more than it by its error), that
    reading stands: the finer one took 0.4 s a shell, minutes for hundreds of debris pieces."""
    from scipy.spatial import cKDTree

    t = np.asarray(t, dtype=np.float64)
    area = 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    spacing = float(np.sqrt(area.sum() / SAMPLES))
    points, owner = _samples(t, area, shell, np.arange(len(t)), spacing)
    out, error = np.full(len(which), np.inf), np.full(len(which), 2.0 * spacing)
    lo, hi = t.min(axis=1), t.max(axis=1)
    sizes = np.bincount(owner, minlength=int(shell.max()) + 1)[which]
    every = cKDTree(points) if (sizes < FEW_POINTS).any() else None   # one tree for the small shells' searches
    for k, s in enumerate(which):
        rest = owner != s
        if not rest.any():
            continue
        if every is not None and sizes[k] < FEW_POINTS:
            # each of its n points' n + 1 nearest holds another shell's: the nearest of those is the gap
            # (a search over all the points for each piece took 0.15 s, minutes for a failed export's debris)
            d, i = every.query(points[~rest], k=int(sizes[k]) + 1)
            out[k] = float(np.where(owner[i] != s, d, np.inf).min())
        else:
            out[k] = _nearest(points[~rest], points[rest], cKDTree)
        if beyond is not None and (out[k] <= beyond[k] or out[k] - error[k] > beyond[k]):
            continue    # (the true gap lies in [out - error, out]: a finer reading falls on the same side)
        own = shell == s
        box_lo, box_hi = lo[own].min(axis=0) - out[k], hi[own].max(axis=0) + out[k]
        near = np.flatnonzero(own | (np.all((hi >= box_lo) & (lo <= box_hi), axis=1)))
        fine = float(np.sqrt(area[near].sum() / SAMPLES))
        if fine < 0.5 * spacing and not own.all():   # (the nearest point is among them: within the gap of it)
            local, by = _samples(t, area, shell, near, fine)
            if (by != s).any():
                out[k], error[k] = _nearest(local[by == s], local[by != s], cKDTree), 2.0 * fine
    # a triangle's points are at most about a spacing apart along it: a gap is seen to within that
    return out, error


def _samples(t: np.ndarray, area: np.ndarray, shell: np.ndarray, which: np.ndarray, spacing: float) -> tuple:
    """(points, their shells) on the triangles ``which``: their corners and points spread by area, about
    ``spacing`` apart (a seeded draw: the same points every time)."""
    t, area = t[which], area[which]
    count = np.ceil(area / spacing ** 2).astype(np.int64)
    tri = np.repeat(np.arange(len(t)), count)
    u, v = np.random.default_rng(0).random((2, len(tri)))
    fold = u + v > 1
    u[fold], v[fold] = 1 - u[fold], 1 - v[fold]
    points = np.concatenate([t.reshape(-1, 3), t[tri, 0] + u[:, None] * (t[tri, 1] - t[tri, 0])
                             + v[:, None] * (t[tri, 2] - t[tri, 0])])
    return points, np.concatenate([np.repeat(shell[which], 3), shell[which][tri]])


def _nearest(own: np.ndarray, rest: np.ndarray, tree) -> float:
    """The least distance from the points ``own`` to the points ``rest``. Only those of ``rest`` in ``own``'s box
    widened by ``reach`` are searched (a tree of all the others for each of many small parts took seconds),
    ``reach`` doubled until the nearest found lies within it: then it is the nearest of all. Every point of ``own``
    is searched only as far as the nearest found from a few of them (a tree's search for a point far from all took
    2 s for a tube's 26,000 points beside a second rocket in the file)."""
    lo, hi = own.min(axis=0), own.max(axis=0)
    reach = max(float((hi - lo).max()), 1e-12)
    few = own[::max(1, len(own) // BOUND_POINTS)]
    while True:
        near = rest[np.all((rest >= lo - reach) & (rest <= hi + reach), axis=1)]
        if len(near):
            search = tree(near)
            bound = float(search.query(few, k=1)[0].min())
            d = min(bound, float(search.query(own, k=1, distance_upper_bound=bound * (1.0 + 1e-9))[0].min()))
            if d <= reach:
                return d
        reach *= 2.0


def enclosed_twice(r: Rays) -> tuple[float, np.ndarray, np.ndarray]:
    """(∫dV, ∫X dV, ∫X Xᵀ dV) over what more than one shell encloses, each point counted as often as it is
    enclosed beyond once (W − 1 where W ≥ 2), in the frame the rays were cast in: what the volume integrals
    of all the shells count too often, and what taking it away leaves the integrals of their union. Along a
    ray the runs are exact; across it each ray stands for a square cell ``spacing`` wide (∫y² over it adds
    spacing²/12)."""
    total, length = r.runs(r.step)
    extra = np.clip(total - 1, 0, None) * (length > 0)
    if not extra.any():
        return 0.0, np.zeros(3), np.zeros((3, 3))
    i = np.flatnonzero(extra)
    w = extra[i] * r.cell
    x0, x1 = r.x[i], r.x[i] + length[i]
    y, z = r.across(r.ray[i]).T
    ln = length[i]
    mx = (x1 ** 2 - x0 ** 2) / 2.0          # ∫x dx over the run
    mxx = (x1 ** 3 - x0 ** 3) / 3.0
    spread = r.spacing ** 2 / 12.0
    first = np.array([np.sum(w * mx), np.sum(w * ln * y), np.sum(w * ln * z)])
    xy, xz, yz = np.sum(w * mx * y), np.sum(w * mx * z), np.sum(w * ln * y * z)
    second = np.array([[np.sum(w * mxx), xy, xz],
                       [xy, np.sum(w * ln * (y * y + spread)), yz],
                       [xz, yz, np.sum(w * ln * (z * z + spread))]])
    return float(np.sum(w * ln)), first, second


def inside_others(r: Rays, t: np.ndarray, shell: np.ndarray) -> np.ndarray:
    """Per triangle of ``t`` (the frame the rays were cast in, shells wound outward), whether its centroid, moved
    a hair into its own shell's solid, lies in another shell's solid: W there, counting the other shells only,
    ≥ 1 on the ray nearest it (a shoulder's walls inside a body drawn solid, which a print does not lay down).
    Moved, two faces that coincide where parts meet (a tube's end and a nose's base) are told apart: the one
    whose solid the other's covers is buried."""
    t = np.asarray(t, dtype=np.float64)
    normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    size = np.linalg.norm(normal, axis=1, keepdims=True)
    c = t.mean(axis=1) - 1e-3 * r.spacing * np.divide(normal, size, out=np.zeros_like(normal), where=size > 0)
    gi = np.rint((c[:, 1] - r.origin[0]) / r.spacing).astype(np.int64)
    gj = np.rint((c[:, 2] - r.origin[1]) / r.spacing).astype(np.int64)
    ray = gi * r.width + gj
    span = float(r.x.max() - r.x.min()) + 1.0 if len(r.x) else 1.0
    base = float(r.x.min()) if len(r.x) else 0.0
    # crossings sorted by (ray, x), and by (shell, ray, x): the steps summed up to a point by one search each
    key_all = r.ray * span + (r.x - base)
    cum_all = np.r_[0, np.cumsum(r.step)]
    before = np.searchsorted(key_all, ray * span + (c[:, 0] - base))
    start = np.searchsorted(key_all, ray * span)
    w_all = cum_all[before] - cum_all[start]
    order = np.lexsort((r.x, r.ray, r.shell))
    rays_n = int(r.ray.max(initial=0)) + 1
    key_own = (r.shell[order] * rays_n + r.ray[order]) * span + (r.x[order] - base)
    cum_own = np.r_[0, np.cumsum(r.step[order])]
    row = shell.astype(np.int64) * rays_n + ray
    valid = (gi >= 0) & (gj >= 0) & (gj < r.width) & (ray < rays_n)
    row = np.where(valid, row, 0)
    w_own = cum_own[np.searchsorted(key_own, row * span + (c[:, 0] - base))] - cum_own[np.searchsorted(key_own,
                                                                                                        row * span)]
    return valid & (w_all - w_own >= 1)
