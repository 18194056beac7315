"""Exact integrals over polygons and bodies of revolution, shared by mass, aerodynamics and outlines."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import kept
from .model import BodySegment

# Gauss–Legendre nodes on [0, 1]: 3 per piece integrates the quadratic chord moments of a polygon exactly.
_G3_X, _G3_W = np.polynomial.legendre.leggauss(3)
_G3_X, _G3_W = 0.5 * (_G3_X + 1.0), 0.5 * _G3_W
_G48_X, _G48_W = np.polynomial.legendre.leggauss(48)
_G48_X, _G48_W = 0.5 * (_G48_X + 1.0), 0.5 * _G48_W


SEQUENTIAL_SUM = 8   # numpy sums fewer numbers than this one after another, left to right (its pairwise sum's base)


def polygon_moments(points: np.ndarray) -> tuple[float, float, float, float, float]:
    """Area, centroid (cx, cy) and second moments ∫x² dA, ∫y² dA of a simple polygon (shoelace/Green)."""
    if len(points) < SEQUENTIAL_SUM:
        return _polygon_moments_floats(points.tolist())
    return _polygon_moments_arrays(points)


def _polygon_moments_arrays(points: np.ndarray) -> tuple:
    x, y = points[:, 0], points[:, 1]
    xn, yn = np.concatenate([x[1:], x[:1]]), np.concatenate([y[1:], y[:1]])   # the next vertex, round the loop
    cross = x * yn - xn * y
    area = cross.sum() / 2.0
    cx = ((x + xn) * cross).sum() / (6.0 * area)
    cy = ((y + yn) * cross).sum() / (6.0 * area)
    ixx = ((x * x + x * xn + xn * xn) * cross).sum() / (12.0 * area) * area  # ∫x² dA
    iyy = ((y * y + y * yn + yn * yn) * cross).sum() / (12.0 * area) * area  # ∫y² dA
    sign = 1.0 if area > 0 else -1.0
    return abs(area), cx, cy, ixx * sign, iyy * sign


def _polygon_moments_floats(points: list) -> tuple:
    """``polygon_moments`` of a polygon of fewer than ``SEQUENTIAL_SUM`` corners in plain floats, numpy's overhead on
    so few numbers being most of its cost: the same operations, each sum added left to right as numpy adds so
    few, and numpy's float64 results."""
    n = len(points)
    area2 = cx6 = cy6 = ixx12 = iyy12 = 0.0
    for i in range(n):
        x, y = points[i]
        xn, yn = points[i + 1 - n]   # the next vertex, round the loop
        cross = x * yn - xn * y
        area2 += cross
        cx6 += (x + xn) * cross
        cy6 += (y + yn) * cross
        ixx12 += (x * x + x * xn + xn * xn) * cross
        iyy12 += (y * y + y * yn + yn * yn) * cross
    area = area2 / 2.0
    if area == 0.0:   # no area: numpy's infinities and NaNs, where plain floats would raise
        return _polygon_moments_arrays(np.asarray(points, dtype=float))
    ixx = ixx12 / (12.0 * area) * area
    iyy = iyy12 / (12.0 * area) * area
    sign = 1.0 if area > 0 else -1.0
    f = np.float64
    return f(abs(area)), f(cx6 / (6.0 * area)), f(cy6 / (6.0 * area)), f(ixx * sign), f(iyy * sign)


def sorted_unique(values: np.ndarray) -> np.ndarray:
    """``np.unique`` of finite numbers (sorted, each once), without its generality: on the few numbers of an
    outline's corners its overhead is most of the cost."""
    v = np.sort(values)
    return v[np.concatenate(([True], v[1:] != v[:-1]))]


def slice_intervals(points: np.ndarray, levels: np.ndarray, axis: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Where lines ``coordinate[axis] = level`` cross a polygon: (starts, ends), each (len(levels), k).

    Pairs of sorted crossings are the covered intervals along the other coordinate; unused slots are NaN.
    Levels exactly at a vertex are the caller's to avoid (use interior quadrature points).
    """
    other = 1 - axis
    a, b = points, np.concatenate([points[1:], points[:1]])   # each edge's two ends, round the loop
    la, lb = a[:, axis], b[:, axis]
    lv = np.asarray(levels, dtype=float)
    edge, level = _crossing_pairs(la, lb, lv)
    pos = a[edge, other] + (lv[level] - la[edge]) / (lb - la)[edge] * (b[:, other] - a[:, other])[edge]
    # Each level's crossings in order along the other axis, paired: slot j of a level's row is its j-th
    count = np.bincount(level, minlength=len(lv))
    k = max(int(count.max(initial=0)) // 2, 1)
    by = np.lexsort((pos, level))
    level, pos = level[by], pos[by]
    rank = np.arange(len(level)) - (np.cumsum(count) - count)[level]
    keep = rank < 2 * k
    out = np.full((len(lv), 2 * k), np.inf)
    out[level[keep], rank[keep]] = pos[keep]
    return _paired(out)


def _crossing_pairs(la: np.ndarray, lb: np.ndarray, lv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(edge, level) of every crossing of edges from ``la`` to ``lb`` (along the slicing axis) by levels ``lv``,
    lo < level < hi, found per edge as a run of the sorted levels (not tested level by level against every
    edge: an elliptical fin's outline has hundreds of edges), edge by edge."""
    order = np.argsort(lv, kind="stable")
    ranked = lv[order]
    first = np.searchsorted(ranked, np.minimum(la, lb), side="right")
    n = np.maximum(np.searchsorted(ranked, np.maximum(la, lb), side="left") - first, 0)
    edge = np.repeat(np.arange(len(la)), n)
    return edge, order[np.arange(n.sum()) - np.repeat(np.cumsum(n) - n - first, n)]


def same_crossings(heights: np.ndarray, levels: np.ndarray) -> bool:
    """Whether in each row (n rows of vertex ``heights`` (n, P) and ``levels`` (n, L)) the same levels lie below
    each vertex as in the first row, and none on it: then each level crosses the same edges in every row (the
    order of vertices of about one height among themselves may differ: an ellipse's pairs, rounded apart)."""
    if (heights == heights[0]).all() and (levels == levels[0]).all():
        return True
    if levels.shape[1] and np.isfinite(levels).all() and (np.diff(levels, axis=1) >= 0).all():
        # Levels in order in every row (slices' stations): the first row's count of levels under each vertex is
        # every row's, and none on it, where in every row the vertex lies strictly between that many levels'
        # last and the next
        n_levels = levels.shape[1]
        below = np.searchsorted(levels[0], heights[0], side="left")
        with np.errstate(invalid="ignore"):
            under = np.take(levels, np.maximum(below - 1, 0), axis=1) < heights
            over = np.take(levels, np.minimum(below, n_levels - 1), axis=1) > heights
        return bool(((below == 0) | under).all() and ((below == n_levels) | over).all())
    n, p = heights.shape
    both = np.concatenate([heights, levels], axis=1)
    order = np.argsort(both, axis=1, kind="stable")
    is_level = order >= p
    ranked = np.take_along_axis(both, order, axis=1)
    if ((ranked[:, 1:] == ranked[:, :-1]) & (is_level[:, 1:] != is_level[:, :-1])).any():   # a level on a vertex
        return False
    below = np.empty((n, p), dtype=np.intp)   # each vertex's count of levels under it
    row, at = np.nonzero(~is_level)
    below[row, order[row, at]] = np.cumsum(is_level, axis=1)[row, at]
    return bool((below == below[0]).all())


def _paired(out: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(starts, ends) of a level's crossings in order along the last axis (inf after the last): pairs of them,
    NaN where a slot has none."""
    starts, ends = out[..., 0::2], out[..., 1::2]
    empty = np.isinf(ends)   # the crossings lead each row: an end after the last of them has none
    return np.where(empty, np.nan, starts), np.where(empty, np.nan, ends)


def slice_intervals_rows(points: np.ndarray, levels: np.ndarray, axis: int = 1,
                         crossed_alike: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``slice_intervals`` of each row's polygon (``points`` (n, P, 2), every row's of P points) at its own
    ``levels`` (n, L): (starts, ends), each (n, L, k), with k the most slots of any row (a row's own fewer slots
    are followed by NaN ones, as empty as its own unused ones). Each crossing is worked out as
    ``slice_intervals`` works it out, to the last bit. Where every row's levels fall among its vertices as the
    first row's do (``same_crossings``: a sweep of the span, the chord or the thickness; ``crossed_alike``: the
    caller found so already), which edges each level crosses is found once."""
    other = 1 - axis
    a, b = points, np.concatenate([points[:, 1:], points[:, :1]], axis=1)
    la, lb, lv = a[..., axis], b[..., axis], np.asarray(levels, dtype=float)
    n, n_levels = lv.shape
    if crossed_alike or same_crossings(la, lv):
        edge, level = _crossing_pairs(la[0], lb[0], lv[0])
        alike = (la == la[0]).all() and (lv == lv[0]).all()   # each crossing's fraction of its edge alike in all rows

        def crossed(at, one_a_level: bool = False) -> np.ndarray:
            """The crossings ``at``' places along the other axis (rows, at); ``one_a_level``: one of each level's,
            in the levels' order (their levels are the rows' own)."""
            e = edge[at]
            at_levels = lv if one_a_level else np.take(lv, level[at], axis=1)
            if alike:
                t = ((at_levels[0] - la[0, e]) / (lb[0] - la[0])[e])[None]
            else:
                t = (at_levels - np.take(la, e, axis=1)) / np.take(lb - la, e, axis=1)
            return np.take(a[..., other], e, axis=1) + t * np.take(b[..., other] - a[..., other], e, axis=1)
        count = np.bincount(level, minlength=n_levels)
        order = np.argsort(level, kind="stable")   # each level's crossings as a row of a table, inf after them
        if n_levels and count.min() == count.max() == 2:   # a pair at every level (a convex outline): in order,
            p0, p1 = crossed(order[0::2], True), crossed(order[1::2], True)   # each level's two worked out apart
            return np.minimum(p0, p1)[..., None], np.maximum(p0, p1)[..., None]
        pos = crossed(slice(None))
        rank = np.arange(len(level)) - (np.cumsum(count) - count)[level[order]]
        table = np.full((n, n_levels, max(int(count.max(initial=0)), 1)), np.inf)
        table[:, level[order], rank] = pos[:, order]
    else:   # every level against every edge
        low, high = np.minimum(la, lb)[:, None, :], np.maximum(la, lb)[:, None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            pos = a[:, None, :, other] + (lv[:, :, None] - la[:, None, :]) / (lb - la)[:, None, :] * (
                b[..., other] - a[..., other])[:, None, :]
        table = np.where((low < lv[..., None]) & (lv[..., None] < high), pos, np.inf)
        count = np.isfinite(table).sum(axis=-1)
    table.sort(axis=-1)
    k = max(int(count.max(initial=0)) // 2, 1)
    if table.shape[-1] < 2 * k:   # a level crossed once at most: one slot, empty
        table = np.concatenate([table, np.full(table.shape[:-1] + (2 * k - table.shape[-1],), np.inf)], axis=-1)
    return _paired(table[..., :2 * k])


class Outline(tuple):
    """A fin outline's points ((x, y), …) as a tuple (``FinSet.planform``) whose hash is worked out once and whose
    numpy array is kept: the outline is a key of what is kept by value (its planform, its fin set's drag and
    Barrowman terms), asked a dozen times a variant, and an elliptical fin's 181 points take 4 µs to hash each
    time and 40 µs to make an array of (``FinSet.points``; a sweep chunk's outlines stacked together,
    ``model.keep_planform_numbers``)."""

    @classmethod
    def of_points(cls, points: np.ndarray) -> "Outline":
        """The outline of ``points`` (P, 2), kept (read-only) as its array."""
        outline = cls(zip(*points.T.tolist()))
        points.setflags(write=False)
        outline.__dict__["array"] = points
        return outline

    def __hash__(self) -> int:
        try:
            return self.__dict__["hash"]
        except KeyError:
            found = self.__dict__["hash"] = tuple.__hash__(self)
            return found

    def __array__(self, dtype=None, copy=None) -> np.ndarray:
        points = self.__dict__.get("array")
        if points is None:   # (an outline of tuples: its array made once)
            points = np.array(tuple(self))
            points.setflags(write=False)
            self.__dict__["array"] = points
        if dtype is not None and np.dtype(dtype) != points.dtype:
            return points.astype(dtype)
        return points.copy() if copy else points

    def __reduce__(self):   # pickled as its points (the hash and the array are worked out again where it is read)
        return Outline, (tuple(self),)


@dataclass(frozen=True)
class Planform:
    """Chord integrals of a fin planform (Barrowman 1967 §3.3; OpenRocket tech. doc. §3.2.2)."""
    area: float
    span: float
    mac: float             # mean aerodynamic chord, ∫c² dy / A
    mac_le: float          # x of its leading edge, ∫x_le c dy / A (aft of the root LE)
    mac_y: float           # spanwise station of the MAC, ∫y c dy / A
    midchord_sweep_cos: float
    centroid_x: float      # area centroid, aft of the root LE
    centroid_y: float


def planform(points: np.ndarray) -> Planform:
    """Integrate chord c(y) over the span: exact for polygons (c is piecewise linear between vertex heights)."""
    y_levels = sorted_unique(points[:, 1])
    keep = np.diff(y_levels) > 1e-12 * (y_levels[-1] - y_levels[0])
    lo, hi = y_levels[:-1][keep], y_levels[1:][keep]
    ys = (lo[:, None] + (hi - lo)[:, None] * _G3_X[None, :]).ravel()
    ws = ((hi - lo)[:, None] * _G3_W[None, :]).ravel()
    starts, ends = slice_intervals(points, ys, axis=1)
    lengths = ends - starts
    chord = np.where(np.isnan(lengths), 0.0, lengths).sum(axis=1)   # np.nansum's sum, without its checks
    x_le = np.fmin.reduce(starts, axis=1)                            # np.nanmin's
    area = float((chord * ws).sum())
    mac = float((chord**2 * ws).sum() / area)
    mac_le = float((x_le * chord * ws).sum() / area)
    mac_y = float((ys * chord * ws).sum() / area)
    span = float(points[:, 1].max())
    y = points[:, 1]   # np.isclose's test (atol 1e-8, rtol 1e-5), written out: isclose costs more than the rest
    root = points[np.abs(y) <= 1e-8][:, 0]
    tip = points[np.abs(y - span) <= 1e-8 + 1e-5 * abs(span)][:, 0]
    dx = 0.5 * (tip.min() + tip.max()) - 0.5 * (root.min() + root.max())
    _, cx, cy, _, _ = polygon_moments(points)
    return Planform(area=area, span=span, mac=mac, mac_le=mac_le, mac_y=mac_y,
                    midchord_sweep_cos=float(span / np.hypot(span, dx)), centroid_x=float(cx), centroid_y=float(cy))


def fin_planform(fins) -> Planform:
    """``planform`` of a fin set's outline (``FinSet.planform``). One assessment asks it of the same fins a
    dozen times (Barrowman at each Mach, the drag, the CP against α); the outline is an immutable tuple of
    points, so the planforms of the last outlines asked are kept, by value."""
    return _planform_of(fins.planform)


# Planforms of a sweep chunk's fin outlines worked out together (``planform_rows``; flight/drag_chunk.py)
PLANFORMS_AHEAD = kept.Ahead()


@kept.by_value(256)   # an outline built by hand with lists is worked out each time
def _planform_of(outline: tuple) -> Planform:
    found = PLANFORMS_AHEAD.get(outline)
    return found if found is not None else planform(np.asarray(outline, dtype=float))


# Levels × edges of one row past which rows whose levels cross different edges are each left to ``planform``:
# slice_intervals_rows then tests every level against every edge, for an elliptical fin's 181-point outline
# (270 levels) 10× the cost of its own planform (which finds each edge's levels as a run of them).
_DENSE_MOST = 2048


def planform_rows(points: np.ndarray) -> list[Planform | None]:
    """``planform`` of each row's outline (``points`` (n, P, 2), every row's of P points), the same operations on
    rows (sums over the same contiguous last axis; minima and maxima, which do not round, in any order), so each is
    ``planform``'s to the last bit. None for a row left to ``planform`` alone: one with no root or tip vertex or no
    area (where ``planform`` fails or warns), one whose slices have fewer slots than its group's (its chord
    summed over more slots), and rows of many vertices whose levels cross different edges (``_DENSE_MOST``)."""
    points = np.asarray(points, dtype=float)
    out: list[Planform | None] = [None] * len(points)
    if points.ndim != 3 or not len(points) or not np.isfinite(points).all():
        return out
    y_sorted = np.sort(points[..., 1], axis=-1)
    # sorted_unique's levels, their repeats left in: a repeat's zero gap is never kept, the others are the same
    keep = np.diff(y_sorted, axis=-1) > 1e-12 * (y_sorted[:, -1:] - y_sorted[:, :1])
    pieces = keep.sum(axis=-1)
    for m in np.unique(pieces[pieces > 0]).tolist():
        rows = np.flatnonzero(pieces == m)
        for i, found in zip(rows.tolist(), _planform_rows(points[rows], y_sorted[rows], keep[rows], m)):
            out[i] = found
    return out


def _planform_rows(points: np.ndarray, y_sorted: np.ndarray, keep: np.ndarray, m: int) -> list[Planform | None]:
    """``planform_rows`` of rows whose outlines have ``m`` spans of chord between vertex heights each."""
    n = len(points)
    lo, hi = y_sorted[:, :-1][keep].reshape(n, m), y_sorted[:, 1:][keep].reshape(n, m)
    ys = (lo[:, :, None] + (hi - lo)[:, :, None] * _G3_X[None, None, :]).reshape(n, -1)
    checked = points.shape[1] * ys.shape[1] > _DENSE_MOST
    if checked and not same_crossings(points[..., 1], ys):
        return [None] * n   # slice_intervals_rows would test every level against every edge
    ws = ((hi - lo)[:, :, None] * _G3_W[None, None, :]).reshape(n, -1)
    starts, ends = slice_intervals_rows(points, ys, axis=1, crossed_alike=checked)
    lengths = ends - starts
    chord = _row_sums(np.where(np.isnan(lengths), 0.0, lengths))
    x_le = np.fmin.reduce(starts, axis=-1)
    own_slots = (~np.isnan(starts)).sum(axis=-1).max(axis=-1)   # slice_intervals' slots of each row alone
    area = _row_sums(chord * ws)
    with np.errstate(divide="ignore", invalid="ignore"):
        mac = _row_sums(chord**2 * ws) / area
        mac_le = _row_sums(x_le * chord * ws) / area
        mac_y = _row_sums(ys * chord * ws) / area
        x, y = points[..., 0], points[..., 1]
        span = y.max(axis=-1)
        root, tip = np.abs(y) <= 1e-8, np.abs(y - span[:, None]) <= 1e-8 + 1e-5 * np.abs(span)[:, None]
        dx = (0.5 * (np.where(tip, x, np.inf).min(axis=-1) + np.where(tip, x, -np.inf).max(axis=-1))
              - 0.5 * (np.where(root, x, np.inf).min(axis=-1) + np.where(root, x, -np.inf).max(axis=-1)))
        sweep_cos = span / np.hypot(span, dx)
        cx, cy = _polygon_centroids(points)
    good = (area > 0) & root.any(axis=-1) & tip.any(axis=-1) & (np.maximum(own_slots, 1) == starts.shape[-1])
    good &= np.isfinite(mac) & np.isfinite(cx) & np.isfinite(cy) & np.isfinite(sweep_cos)
    columns = zip(good.tolist(), area.tolist(), span.tolist(), mac.tolist(), mac_le.tolist(), mac_y.tolist(),
                  sweep_cos.tolist(), cx.tolist(), cy.tolist())
    return [Planform(area=a, span=s, mac=c, mac_le=le, mac_y=my, midchord_sweep_cos=sc, centroid_x=x0, centroid_y=y0)
            if ok else None for ok, a, s, c, le, my, sc, x0, y0 in columns]


def _polygon_centroids(points: np.ndarray, second: bool = False) -> tuple[np.ndarray, ...]:
    """``polygon_moments``' centroid (cx, cy) of each row's polygon (``points`` (n, P, 2)), its operations row-wise
    (each row's sums over its contiguous last axis: for fewer than ``SEQUENTIAL_SUM`` corners left to right, as
    ``_polygon_moments_floats`` adds them); with ``second``, also its signed area and ∫x² dA, ∫y² dA before
    their sign is taken."""
    x, y = points[..., 0], points[..., 1]
    xn, yn = np.concatenate([x[:, 1:], x[:, :1]], axis=1), np.concatenate([y[:, 1:], y[:, :1]], axis=1)
    cross = x * yn - xn * y
    area = _row_sums(cross) / 2.0
    cx, cy = _row_sums((x + xn) * cross) / (6.0 * area), _row_sums((y + yn) * cross) / (6.0 * area)
    if not second:
        return cx, cy
    ixx = _row_sums((x * x + x * xn + xn * xn) * cross) / (12.0 * area) * area
    iyy = _row_sums((y * y + y * yn + yn * yn) * cross) / (12.0 * area) * area
    return cx, cy, area, ixx, iyy


def polygon_moments_rows(points: np.ndarray) -> list[tuple | None]:
    """``polygon_moments`` of each row's polygon (``points`` (n, P, 2)), to the last bit (numpy float64s as it
    gives them); None for a row of no area or a number not finite (left to ``polygon_moments``)."""
    points = np.asarray(points, dtype=float)
    if points.ndim != 3 or not len(points):
        return [None] * len(points)
    with np.errstate(divide="ignore", invalid="ignore"):
        cx, cy, area, ixx, iyy = _polygon_centroids(points, second=True)
    sign = np.where(area > 0, 1.0, -1.0)
    rows = np.stack([np.abs(area), cx, cy, ixx * sign, iyy * sign], axis=1)
    good = (area != 0) & np.isfinite(rows).all(axis=1)
    return [tuple(row) if ok else None for ok, row in zip(good.tolist(), rows)]


# polygon_moments of a sweep chunk's fin outlines worked out together (``polygon_moments_rows``;
# flight/drag_chunk.py), for ``fin_moments``
MOMENTS_AHEAD = kept.Ahead()


def fin_moments(fins) -> tuple:
    """``polygon_moments`` of a fin set's outline (``FinSet.planform``; its mass, mass.py)."""
    found = MOMENTS_AHEAD.get(fins.planform)
    return found if found is not None else polygon_moments(fins.points)


def _row_sums(a: np.ndarray) -> np.ndarray:
    """Each row's sum over the last axis, laid out contiguous: numpy then sums a row as it sums that row alone
    (pairwise, in the same order); along a strided axis it would add in another order."""
    return np.ascontiguousarray(a).sum(axis=-1)


@dataclass(frozen=True)
class Revolution:
    """Integrals over a body of revolution's length: V = ∫πr², ∫x πr², ∫x² πr², ∫πr⁴/4 (x absolute)."""
    volume: float
    first: float
    second: float
    quartic: float

    def __sub__(self, other: "Revolution") -> "Revolution":
        return Revolution(self.volume - other.volume, self.first - other.first,
                          self.second - other.second, self.quartic - other.quartic)


def nodes(seg: BodySegment) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature stations and weights over a segment, with u² clustering at a pointed end (where r ~ √x)."""
    if seg.table is not None:
        # Piecewise linear r: 3 Gauss points per piece integrate r²·x² (degree 4) exactly.
        corners = seg.x0 + np.asarray(seg.table, dtype=float)[:, 0]
        width = np.diff(corners)
        x = corners[:-1, None] + width[:, None] * _G3_X[None, :]
        return x.ravel(), (width[:, None] * _G3_W[None, :]).ravel()
    if seg.r_fore == seg.r_aft:
        return seg.x0 + seg.length * _G3_X, seg.length * _G3_W
    u, w = _G48_X, _G48_W
    s = u * u
    weights = 2.0 * u * w * seg.length
    narrow_fore = seg.r_fore < seg.r_aft
    x = seg.x0 + seg.length * (s if narrow_fore else 1.0 - s)
    return x, weights


def inner_radius(seg: BodySegment, x: np.ndarray) -> np.ndarray:
    """The radius of the cavity inside the segment's wall at absolute stations ``x`` (0 where the wall fills it).
    The wall thickness is normal to the surface: r − t·sqrt(1 + r'²) (as OpenRocket). A hollow part only."""
    r = seg.radius(x)
    t = seg.structure.thickness
    h = 1e-7 * seg.length
    slope = (seg.radius(np.minimum(x + h, seg.x1)) - seg.radius(np.maximum(x - h, seg.x0))) / (
        np.minimum(x + h, seg.x1) - np.maximum(x - h, seg.x0))
    return np.maximum(r - t * np.sqrt(1.0 + slope**2), 0.0)


@kept.by_value(256)
def revolution(seg: BodySegment, inner: bool = False) -> Revolution:
    """Integrals of the segment's outer solid, or (``inner``) of the cavity left by its wall thickness.

    The mass and Barrowman's body terms ask them of the same segments many times in one assessment (and a
    sweep of other fields, over all its variants); a segment is a frozen value, so the last ones asked are
    kept, by value."""
    x, w = nodes(seg)
    r = inner_radius(seg, x) if inner else seg.radius(x)
    a = np.pi * r * r
    return Revolution(volume=float((a * w).sum()), first=float((a * x * w).sum()),
                      second=float((a * x * x * w).sum()), quartic=float((a * r * r / 4.0 * w).sum()))


@kept.by_value(256)
def side_area(seg: BodySegment) -> tuple[float, float]:
    """Side (planform) area ∫2r dx of a segment and its first moment ∫2r x dx (kept by value, as
    ``revolution``: the lateral area's search and the CP against α ask it of the same segments)."""
    x, w = nodes(seg)
    r = seg.radius(x)
    return float((2 * r * w).sum()), float((2 * r * x * w).sum())


def union_length(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Total length covered by a set of intervals along the last axis (NaN slots are empty)."""
    n = lo.shape[-1]
    if 1 < n < FEW:
        return union_of_columns(list(np.moveaxis(lo, -1, 0)), list(np.moveaxis(hi, -1, 0)))
    lo, hi = np.fmin(lo, np.inf), np.fmax(hi, -np.inf)   # NaN → ±inf, every other value as it is
    # In order of start (a stable sort: equal starts keep their order), each interval adds what reaches past
    # every interval before it. The sort's permutation is applied by flat indices (cheaper than
    # take_along_axis) and the running reach stepped column by column, far cheaper than maximum.accumulate
    # along so short an axis.
    order = np.argsort(lo, axis=-1, kind="stable")
    order += n * np.arange(math.prod(order.shape[:-1])).reshape(order.shape[:-1] + (1,))
    lo, hi = lo.reshape(-1)[order], hi.reshape(-1)[order]
    covered = np.empty_like(lo)
    reach = np.full(lo.shape[:-1], -np.inf)
    for j in range(n):
        covered[..., j] = hi[..., j] - np.maximum(lo[..., j], reach)
        reach = np.maximum(reach, hi[..., j])
    covered = np.clip(covered, 0.0, None)
    return np.where(np.isfinite(covered), covered, 0.0).sum(axis=-1)


FEW = 8   # fewer intervals a row than this, ``union_length`` works them column by column (numpy sums rows so
#           short left to right, from 8 on pairwise)


def union_of_columns(lo: list, hi: list) -> np.ndarray:
    """``union_length`` of rows whose intervals are [lo[j], hi[j]] (arrays of one shape, one a row's slot
    each), the same numbers: each row's intervals in order of start (equal starts in their order, a stable
    sort's), each adding what reaches past every interval before it, their sum left to right (as numpy sums a
    row of fewer than ``FEW``).

    The columns are put in order by a sorting network (compare-and-swap of whole columns: no scatter), which is
    the stable sort's order wherever no two finite starts are equal; rows with such a tie (mirrored fins' repeated
    intervals, a start on the body's edge) are ordered again by ``_in_order``. Starts of +inf (absent intervals)
    may tie in any order: each adds nothing and reaches nowhere (−inf), after every other."""
    if not 1 < len(lo) < FEW:
        return union_length(np.stack(lo, axis=-1), np.stack(hi, axis=-1))
    shape = np.shape(lo[0])
    lo, hi = [np.fmin(a, np.inf).reshape(-1) for a in lo], [np.fmax(b, -np.inf).reshape(-1) for b in hi]
    starts, ends = list(lo), list(hi)
    for i, j in _NETWORKS[len(lo)]:
        swap = starts[j] < starts[i]
        starts[i], starts[j] = np.minimum(starts[i], starts[j]), np.maximum(starts[i], starts[j])
        ends[i], ends[j] = np.where(swap, ends[j], ends[i]), np.where(swap, ends[i], ends[j])
    tie = np.zeros(starts[0].shape, dtype=bool)
    for a, b in zip(starts[:-1], starts[1:]):
        tie |= (a == b) & (a != np.inf)
    total = _covered(starts, ends)
    if tie.any():
        at = np.flatnonzero(tie)
        total[at] = _covered(*_in_order([a[at] for a in lo], [b[at] for b in hi]))
    return total.reshape(shape)


def _covered(lo, hi) -> np.ndarray:
    """``union_of_columns``' sum of rows whose intervals [lo[j], hi[j]] are in order of start (columns)."""
    total, reach = np.zeros(lo[0].shape), hi[0]
    for j, (a, b) in enumerate(zip(lo, hi)):   # (the first past no reach: reach −inf, max(a, −inf) = a)
        covered = np.maximum(b - (np.maximum(a, reach) if j else a), 0.0)   # clip's (but for a zero's sign)
        total += np.where(np.isfinite(covered), covered, 0.0)
        if j:
            reach = np.maximum(reach, b)
    return total


# Sorting networks (Knuth, TAOCP vol. 3, 5.3.4: the fewest comparators known for 2–7 inputs): compare-and-swap
# the pairs in turn and any column of starts is in order (tests/test_geometry.py checks each by the 0–1 principle)
_NETWORKS = {2: [(0, 1)], 3: [(0, 1), (1, 2), (0, 1)], 4: [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)],
             5: [(0, 3), (1, 4), (0, 2), (1, 3), (0, 1), (2, 4), (1, 2), (3, 4), (2, 3)],
             6: [(0, 5), (1, 3), (2, 4), (1, 2), (3, 4), (0, 3), (2, 5), (0, 1), (2, 3), (4, 5), (1, 2), (3, 4)],
             7: [(0, 6), (2, 3), (4, 5), (0, 2), (1, 4), (3, 6), (0, 1), (2, 5), (3, 4), (1, 2), (4, 6), (2, 3),
                 (4, 5), (1, 2), (3, 4), (5, 6)]}


def _in_order(lo: list, hi: list) -> tuple[np.ndarray, np.ndarray]:
    """Columns ``lo`` and ``hi`` (n of (rows,)) as (n, rows) with each row in order of ``lo``, equal ones in
    their order (a stable sort's): each interval's place is how many come before it, the lesser ones and the
    equal ones ahead of it (n² comparisons of whole columns, far cheaper than a sort of each short row)."""
    n, rows = len(lo), len(lo[0])
    out_lo, out_hi = np.empty(n * rows), np.empty(n * rows)
    every = np.arange(rows)
    for i, a in enumerate(lo):
        place = np.zeros(rows, dtype=np.intp)
        for j, other in enumerate(lo):
            if j != i:
                place += other <= a if j < i else other < a
        at = place * rows + every
        out_lo[at], out_hi[at] = a, hi[i]
    return out_lo.reshape(n, rows), out_hi.reshape(n, rows)
