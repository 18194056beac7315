"""How thick a closed mesh is behind its surface, for a 3D print's walls.

A slicer lays its walls ``w`` deep behind the surface, but no deeper than the part is: where it is thinner than two
walls, the walls from its two faces meet and it prints solid. So each bit of surface holds min(w, d/2) of wall, d
the thickness behind it along its normal; the rest of the volume is infill. (A sum of area × w against the volume
over the whole mesh mixed a 1 mm tube, solid, and a solid nose, walls and infill, into one answer.)

The thickness is read off grids of rays along each of the file's three axes (``shells.rays``): where a ray crosses
the surface, the run of solid behind the crossing, times the cosine of the surface's normal to the ray, is the
thickness of a slab so crossed. Each triangle is read by the rays of the axis its normal is nearest (the cosine at
least 1/√3), each crossing standing for the cell² / cosine of surface around it."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import shells, solid as mesh_solid

RAYS_ACROSS = 400         # rays along the mesh's largest extent (the grid's spacing; the runs along them are exact)
SOLID_SHARE = 0.5         # of a shell's surface thinner than two walls, from which the note calls it solid


@dataclass(frozen=True)
class Walls:
    """A print's walls on a closed surface, in the file's units. ``held``: ∫min(w, d/2) dA and its moments, the
    walls' volume (a shell's no more than its own volume); ``solid``: per shell mostly thinner than two walls,
    (its corners about ``origin``, its median thickness where thin, the share of its area);
    ``thin_share``: the share of the whole surface thinner than two walls."""
    held: mesh_solid.Integrals
    solid: tuple[tuple[np.ndarray, float, float], ...]
    thin_share: float


def walls(tris: np.ndarray, origin: np.ndarray, wall: float, shell: np.ndarray, skip: np.ndarray | None = None
          ) -> Walls:
    """The walls of ``wall`` (file units) on the closed surface ``tris`` (file coordinates), its triangles'
    shells ``shell``; ``skip``: triangles that are no wall (buried in another shell's solid: they bound no run)."""
    t = np.asarray(tris, dtype=np.float64) - origin
    normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    area = 0.5 * np.linalg.norm(normal, axis=1)
    unit = np.divide(normal, 2.0 * area[:, None], out=np.zeros_like(normal), where=area[:, None] > 0)
    nearest = np.argmax(np.abs(unit), axis=1)
    skip = np.zeros(len(t), bool) if skip is None else skip
    spacing = float(np.ptp(t.reshape(-1, 3), axis=0).max()) / RAYS_ACROSS
    points, weight, depth, owner, owner_tri = [], [], [], [], []
    for k in range(3):
        axes = [k, (k + 1) % 3, (k + 2) % 3]
        r = shells.rays(t[:, :, axes], shell, spacing)
        d = _runs(r, skip[r.tri]) * np.abs(unit[r.tri, k])
        read = (nearest[r.tri] == k) & ~skip[r.tri]
        p = np.empty((int(read.sum()), 3))
        p[:, axes[0]] = r.x[read]
        p[:, axes[1:]] = r.across(r.ray[read])
        points.append(p)
        weight.append(r.cell / np.abs(unit[r.tri[read], k]))     # the surface a crossing stands for
        depth.append(d[read])
        owner.append(r.shell[read])
        owner_tri.append(r.tri[read])
    p, a, d, s = (np.concatenate(v) for v in (points, weight, depth, owner))
    count = int(shell.max(initial=-1)) + 1
    # the crossings' share of each shell's surface is scaled to its area (the triangles' own): the grid's
    # count of a shell's surface is a few tenths of a per cent off it, and a thin shell's wall is all missing
    kept = ~skip
    exact = np.bincount(shell[kept], weights=area[kept], minlength=count)
    sampled = np.bincount(s, weights=a, minlength=count)
    a = a * np.divide(exact, sampled, out=np.zeros(count), where=sampled > 0)[s]
    thin = d < 2.0 * wall
    # per shell: w × its surface's integrals, less (w − d/2) at each thin crossing
    moments = _per_shell(_surface_moments(t[kept]) * wall, shell[kept], count)
    q = p[thin]
    moments -= _per_shell(_point_moments(q, a[thin] * (wall - 0.5 * d[thin])), s[thin], count)
    # where a shell's walls come to more than its volume (a thin tube's end faces counted as walls over the
    # walls already reaching its ends: the thin-shell approximation's corners), it is solid: its own volume
    # integrals, not the surface's scaled down (those keep the surface's centroid, the end faces' w × area in it)
    own = _per_shell(_volume_moments(t), shell, count)
    volume = own[:, 0]
    over = (volume > 0) & (moments[:, 0] > volume)
    # elsewhere each crossing's wall, h = min(w, d/2) deep, lies behind the surface, not on it, and is narrower
    # than the surface where it curves: a slab's centroid h/2 inside, less the edges' overlaps (``_edge_rows``)
    h = np.minimum(wall, 0.5 * d)
    tri = np.concatenate(owner_tri)
    per_area = np.divide(a * h * h, area[tri], out=np.zeros(len(a)), where=area[tri] > 0)
    moments += _per_shell(_depth_rows(p, unit[tri], a, h) - _edge_rows(t, shell, skip)[tri] * per_area[:, None],
                          s, count)
    moments[over] = own[over]
    total = moments.sum(axis=0)
    held = mesh_solid.Integrals(float(total[0]), total[1:4], total[4:].reshape(3, 3), np.asarray(origin, float))
    thin_area = np.bincount(s[thin], weights=a[thin], minlength=count)
    solid = tuple((t[shell == i].reshape(-1, 3), _weighted_median(d[thin][s[thin] == i], a[thin][s[thin] == i]),
                   float(thin_area[i] / exact[i])) for i in np.flatnonzero(thin_area > SOLID_SHARE * exact))
    everything = float(exact.sum())
    return Walls(held, solid, float(thin_area.sum()) / everything if everything > 0 else 0.0)


def _depth_rows(p: np.ndarray, n: np.ndarray, a: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Per crossing at ``p`` (outward unit normal ``n``, area ``a``), a slab h deep behind it less the same mass at
    ``p``: ∫₀ʰ (p − n s) ds = h p − h²/2 n,
    ∫₀ʰ (p − n s)(p − n s)ᵀ ds = h p pᵀ − h²/2 (p nᵀ + n pᵀ) + h³/3 n nᵀ."""
    pn = np.einsum("ni,nj->nij", p, n)
    second = (-0.5 * h * h)[:, None, None] * (pn + pn.transpose(0, 2, 1)) \
        + (h ** 3 / 3.0)[:, None, None] * np.einsum("ni,nj->nij", n, n)
    first = -0.5 * (h * h * a)[:, None] * n
    return np.column_stack([np.zeros(len(p)), first, (second * a[:, None, None]).reshape(-1, 9)])


EDGE_TAN_MAX = 2.0   # a convex edge's tan(θ/2) at most (θ ≈ 127°): sharper is a thin wedge, its walls its solid


def _edge_rows(t: np.ndarray, shell: np.ndarray, skip: np.ndarray) -> np.ndarray:
    """Per triangle, the walls' volume its edges take away per h² of wall (and that volume's moments), as 13
    columns: walls h deep behind two faces meeting at a convex edge of exterior angle θ overlap by h² tan(θ/2) per
    length of edge, and leave h² θ/2 between them at a concave one (a polyhedron's inner parallel body,
    Steiner's formula to h²; both h² θ/2 as θ → 0: ∫ h² H dA on a curved surface, H its mean curvature); each
    edge's share lies on the edge itself, half of it given to each of its two faces."""
    rows = np.zeros((len(t), 13))
    corners, index = np.unique(t.reshape(-1, 3), axis=0, return_inverse=True)
    v = index.reshape(-1, 3)
    ends = np.concatenate([v[:, [0, 1]], v[:, [1, 2]], v[:, [2, 0]]])
    face = np.tile(np.arange(len(t)), 3)
    opposite = np.concatenate([v[:, 2], v[:, 0], v[:, 1]])
    key = np.sort(ends, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    key, face, opposite = key[order], face[order], opposite[order]
    starts = np.flatnonzero(np.r_[True, (key[1:] != key[:-1]).any(axis=1)])
    first = starts[np.diff(np.r_[starts, len(key)]) == 2]           # edges of exactly two faces
    f1, f2 = face[first], face[first + 1]
    ok = (shell[f1] == shell[f2]) & ~skip[f1] & ~skip[f2]
    first, f1, f2 = first[ok], f1[ok], f2[ok]
    normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    unit = normal / np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
    a, b = corners[key[first, 0]], corners[key[first, 1]]
    cos = np.clip(np.einsum("ij,ij->i", unit[f1], unit[f2]), -1.0, 1.0)
    theta = np.arccos(cos)
    convex = np.einsum("ij,ij->i", unit[f1], corners[opposite[first + 1]] - a) < 0.0
    per_length = np.where(convex, np.minimum(np.tan(0.5 * theta), EDGE_TAN_MAX), -0.5 * theta)
    length = np.linalg.norm(b - a, axis=1)
    m = 0.5 * per_length * length                                   # each face's half
    ab = np.einsum("ni,nj->nij", a, b)
    second = (np.einsum("ni,nj->nij", a, a) + np.einsum("ni,nj->nij", b, b) + 0.5 * (ab + ab.transpose(0, 2, 1)))
    second /= 3.0                                                   # ∫ r rᵀ along the segment ab, per length
    edge = np.column_stack([m, 0.5 * (a + b) * m[:, None], (second * m[:, None, None]).reshape(-1, 9)])
    for f in (f1, f2):
        np.add.at(rows, f, edge)
    return rows


def _surface_moments(t: np.ndarray) -> np.ndarray:
    """Per triangle (corners about the origin), (A, ∫r dA, ∫r rᵀ dA) as 13 columns: ∫r dA = A (a + b + c)/3,
    ∫r rᵀ dA = A/12 (Σ_k p_k p_kᵀ + s sᵀ), s = a + b + c (as ``solid.surface_integrals``)."""
    area = 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    s = t.sum(axis=1)
    second = (np.einsum("nki,nkj->nij", t, t) + np.einsum("ni,nj->nij", s, s)) * (area / 12.0)[:, None, None]
    return np.column_stack([area, s * (area / 3.0)[:, None], second.reshape(-1, 9)])


def _volume_moments(t: np.ndarray) -> np.ndarray:
    """Per triangle (corners about the origin), the signed tetrahedron (origin, a, b, c)'s (V, ∫r dV, ∫r rᵀ dV) as
    13 columns: V = a·(b×c)/6, ∫r dV = V s/4, ∫r rᵀ dV = V/20 (Σ_k p_k p_kᵀ + s sᵀ) (as ``solid.volume_integrals``,
    Tonon 2004)."""
    v = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])) / 6.0
    s = t.sum(axis=1)
    second = (np.einsum("nki,nkj->nij", t, t) + np.einsum("ni,nj->nij", s, s)) * (v / 20.0)[:, None, None]
    return np.column_stack([v, s * (v / 4.0)[:, None], second.reshape(-1, 9)])


def _point_moments(q: np.ndarray, m: np.ndarray) -> np.ndarray:
    """(m, m q, m q qᵀ) per point, as 13 columns."""
    return np.column_stack([m, q * m[:, None], (np.einsum("ni,nj->nij", q, q) * m[:, None, None]).reshape(-1, 9)])


def _per_shell(rows: np.ndarray, shell: np.ndarray, count: int) -> np.ndarray:
    """The rows summed per shell, (count, columns)."""
    return np.stack([np.bincount(shell, weights=col, minlength=count) for col in rows.T], axis=1)


def _runs(r: shells.Rays, buried: np.ndarray) -> np.ndarray:
    """Per crossing, the length of solid behind it along its ray: from where the ray enters (or back from where
    it leaves) to the next crossing of the same shell's surface, or to where it leaves every shell's solid (a
    buried face, ``buried``, inside another shell's solid, bounds no run: the solid goes on through it). A shell
    set against another (a ring in a tube) ends at its own face, as the part is printed on its own."""
    n = len(r.x)
    idx = np.arange(n)
    total, _ = r.runs(r.step)          # how many shells enclose the ray just past each crossing
    outside = total == 0               # every ray's last crossing is one: the searches stay on their ray
    next_out = np.minimum.accumulate(np.where(outside, idx, n)[::-1])[::-1]
    last_out = np.r_[-1, np.maximum.accumulate(np.where(outside, idx, -1))[:-1]]
    # the same shell's next and last unburied crossing along the ray
    order = np.lexsort((r.x, r.ray, r.shell))
    order = order[~buried[order]]
    same = (r.shell[order][1:] == r.shell[order][:-1]) & (r.ray[order][1:] == r.ray[order][:-1])
    ahead, behind = np.full(n, np.inf), np.full(n, -np.inf)
    ahead[order[:-1][same]] = r.x[order[1:][same]]
    behind[order[1:][same]] = r.x[order[:-1][same]]
    entering = r.step > 0
    forward = np.minimum(ahead, r.x[next_out]) - r.x
    back = r.x - np.maximum(behind, r.x[np.minimum(last_out + 1, n - 1)])
    return np.where(entering, forward, back)


def _weighted_median(values: np.ndarray, weights: np.ndarray) -> float:
    order = np.argsort(values)
    cum = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cum, 0.5 * cum[-1])])
