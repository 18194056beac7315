"""Cross-sections of a triangle soup in the rocket frame (x along the axis, y and z transverse).

``stations``: every triangle cut by the planes x = x_k at once (each triangle only by the planes its x-range
spans), giving segments in (y, z). ``radial_envelope``: the outer radius ρ(x_k, θ_j) along rays at fixed roll
angles. ``axial_section``: the cut by a plane containing the axis, as shapely geometry in (x, ρ).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Stations:
    x: np.ndarray          # (K,) station positions
    station: np.ndarray    # (M,) station index of each segment
    a: np.ndarray          # (M, 2) one end (y, z)
    b: np.ndarray          # (M, 2) the other end
    triangle: np.ndarray   # (M,) the triangle each segment came from


def stations(tris: np.ndarray, x: np.ndarray) -> Stations:
    """Cut all triangles by the equally spaced planes x = x[0] + k·dx (each only by the planes it spans)."""
    x = np.asarray(x, dtype=float)
    x0, dx, k_count = x[0], (x[1] - x[0]) if len(x) > 1 else 1.0, len(x)
    xa, xb, xc = tris[:, 0, 0], tris[:, 1, 0], tris[:, 2, 0]
    lo_x = np.minimum(np.minimum(xa, xb), xc)
    hi_x = np.maximum(np.maximum(xa, xb), xc)
    k0 = np.ceil((lo_x - x0) / dx).clip(0, k_count).astype(np.int64)
    k1 = np.floor((hi_x - x0) / dx).clip(-1, k_count - 1).astype(np.int64)
    count = (k1 - k0 + 1).clip(min=0)
    count[hi_x <= lo_x] = 0
    hit = np.flatnonzero(count)
    count, k0 = count[hit], k0[hit]
    # Each cut triangle's corners ordered by x: lowest, middle, highest.
    a, b, c = xa[hit], xb[hit], xc[hit]
    i_lo = np.where(a <= b, np.where(a <= c, 0, 2), np.where(b <= c, 1, 2))
    i_hi = np.where(a > b, np.where(a > c, 0, 2), np.where(b > c, 1, 2))
    i_hi = np.where(i_hi == i_lo, (i_lo + 1) % 3, i_hi)
    i_mid = 3 - i_lo - i_hi
    sub = tris[hit]
    rows = np.arange(len(hit))
    lo, mid, hi = sub[rows, i_lo], sub[rows, i_mid], sub[rows, i_hi]
    # A fine mesh's triangles mostly meet one plane: those are cut directly; the rest, one row per plane.
    single = count == 1
    idx = [np.flatnonzero(single)]
    many = np.flatnonzero(~single)
    rep = np.repeat(many, count[many])
    first = np.cumsum(count[many]) - count[many]
    idx.append(rep)
    rep_all = np.concatenate(idx)
    k = np.concatenate([k0[idx[0]], k0[rep] + (np.arange(len(rep)) - np.repeat(first, count[many]))])
    xs = (x0 + k * dx).astype(tris.dtype)
    lo, mid, hi = lo[rep_all], mid[rep_all], hi[rep_all]
    # The long edge lo→hi is always cut; the plane cuts lo→mid below the middle corner, mid→hi above it.
    upper = (xs >= mid[:, 0])[:, None]
    a_pt = _cut(lo, hi, xs)
    b_pt = _cut(np.where(upper, mid, lo), np.where(upper, hi, mid), xs)
    return Stations(x=x, station=k, a=a_pt, b=b_pt, triangle=hit[rep_all])


def _cut(p: np.ndarray, q: np.ndarray, xs: np.ndarray) -> np.ndarray:
    """(y, z) where the edges p→q meet the planes x = xs (p where the edge lies in the plane)."""
    span = q[:, 0] - p[:, 0]
    safe = np.where(span != 0, span, 1)
    t = np.where(span != 0, (xs - p[:, 0]) / safe, 0)[:, None]
    return p[:, 1:] + t * (q[:, 1:] - p[:, 1:])


def radial_envelope(st: Stations, bins: int, surfaces: bool = False):
    """ρ(x_k, θ_j): the farthest crossing of the section boundary along the ray at θ_j = (j + ½)·2π/bins.

    Each segment is tested only against the rays inside its own angular span. 0 where a ray meets nothing.
    With ``surfaces`` (a file that was not closed, which may draw a fin as one surface with no thickness),
    a segment that runs outward between two rays (such a fin cut edge-on) counts at the ray nearest it, as
    far out as it reaches; a closed file's envelope stays the exact crossings, whatever its triangulation.
    """
    a, b = st.a, st.b
    ta, tb, d, n, rep, j, rho = _crossings(st, bins)
    step = 2 * np.pi / bins
    if surfaces:
        ra, rb = np.hypot(a[:, 0], a[:, 1]), np.hypot(b[:, 0], b[:, 1])
        lone = np.flatnonzero((n == 0) & (np.abs(rb - ra) > np.maximum(ra, rb) * np.abs(d)))
        rep = np.concatenate([rep, lone])
        j = np.concatenate([j, np.floor((ta[lone] + 0.5 * d[lone]) / step).astype(np.int64)])
        rho = np.concatenate([rho, np.maximum(ra[lone], rb[lone])])
    out = np.zeros(len(st.x) * bins)
    cell = st.station[rep] * bins + (j % bins)
    np.maximum.at(out, cell, rho)
    return out.reshape(len(st.x), bins)


def _crossings(st: Stations, bins: int):
    """Every crossing of a section segment with a ray at θ_j = (j + ½)·2π/bins (each segment tested only against
    the rays inside its own angular span): (each segment's angles ta, tb, signed span d and ray count n; per
    crossing its segment ``rep``, ray ``j`` and distance ρ from the axis)."""
    a, b = st.a, st.b
    ta, tb = np.arctan2(a[:, 1], a[:, 0]), np.arctan2(b[:, 1], b[:, 0])
    step = 2 * np.pi / bins
    d = np.angle(np.exp(1j * (tb - ta)))                           # signed angular span in (−π, π]
    start = np.minimum(ta, ta + d)
    j0 = np.ceil(start / step - 0.5).astype(np.int64)
    j1 = np.floor(np.maximum(ta, ta + d) / step - 0.5).astype(np.int64)
    n = (j1 - j0 + 1).clip(min=0)
    rep = np.repeat(np.arange(len(a)), n)
    first = np.cumsum(n) - n
    j = j0[rep] + (np.arange(len(rep)) - first[rep])
    phi = (j + 0.5) * step
    ux, uy = np.cos(phi), np.sin(phi)
    pa, dd = a[rep], b[rep] - a[rep]
    denom = ux * dd[:, 1] - uy * dd[:, 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        rho = (pa[:, 0] * dd[:, 1] - pa[:, 1] * dd[:, 0]) / denom
    rho = np.where(np.isfinite(rho), rho, np.hypot(pa[:, 0], pa[:, 1]))
    return ta, tb, d, n, rep, j, rho


def ray_hits(st: Stations, bins: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every crossing of the sections with the rays of ``radial_envelope``: (its cell, station × bins + ray; its
    distance ρ from the axis; the segment crossed), for the nearest crossing along a ray, not only the farthest."""
    _, _, _, _, rep, j, rho = _crossings(st, bins)
    return st.station[rep] * bins + (j % bins), rho, rep


def axial_section(tris: np.ndarray, theta: float, subset: np.ndarray | None = None):
    """The solid's cut by the half-plane at roll θ, as a shapely (Multi)Polygon in (x, ρ), ρ ≥ 0 side kept.

    Crossing points are computed from each edge's ends in a fixed order (negative side first), so the two
    triangles sharing an edge produce the bit-identical point and the linework closes without merging.
    """
    import shapely

    normal = np.array([-np.sin(theta), np.cos(theta)])
    along = np.array([np.cos(theta), np.sin(theta)])
    if subset is not None:
        tris = tris[subset]
    d = tris[:, :, 1] * normal[0] + tris[:, :, 2] * normal[1]
    pos = d > 0
    npos = pos[:, 0].astype(np.int8) + pos[:, 1] + pos[:, 2]
    cut = np.flatnonzero((npos == 1) | (npos == 2))
    if len(cut) == 0:
        return shapely.Polygon()
    t, dc, pc = tris[cut], d[cut], pos[cut]
    lone = np.where(npos[cut] == 1, np.argmax(pc, axis=1), np.argmin(pc, axis=1))
    others = np.stack([(lone + 1) % 3, (lone + 2) % 3], axis=1)
    rows = np.arange(len(cut))
    ends = []
    for col in range(2):
        o = others[:, col]
        lone_pos = pc[rows, lone]
        p_idx = np.where(lone_pos, o, lone)     # the negative-side end first
        q_idx = np.where(lone_pos, lone, o)
        p, q = t[rows, p_idx], t[rows, q_idx]
        dp, dq = dc[rows, p_idx], dc[rows, q_idx]
        s = (dp / (dp - dq))[:, None]
        point = p + s * (q - p)
        ends.append(np.column_stack([point[:, 0], point[:, 1] * along[0] + point[:, 2] * along[1]]))
    a, b = ends
    lines = shapely.linestrings(np.stack([a, b], axis=1))
    merged = shapely.union_all(lines)            # nodes crossing lines (overlapping shells)
    return shapely.build_area(merged)
