"""Centre of lateral area: the memo's cardboard cutout of the rocket's side outline (shadow).

With three or more fins the shadow depends on the roll angle (fins overlap or turn edge-on), so the
roll angle that puts the centroid furthest forward (the conservative one) is searched and reported.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .. import geometry, kept
from ..model import FinSet, Rocket, body_radius, span_angles
from . import roll_search

ROLL_SAMPLES = 16        # tubes and pods: exact outlines over the period,
OUTLINE_REFINE = (6, 5)  # then (rounds, samples) between the best one's neighbours: each round 2× finer
ROLL_STEP = math.radians(2.0)   # plates: strips at rolls this far apart and at the corners,
PLATE_REFINE = (2, 17)          # then each round 8× finer
FIN_STATIONS = 400       # axial strips across the finned region for the roll search


@dataclass(frozen=True)
class LateralArea:
    centroid: float          # axial position of the outline's centroid from the nose tip, m
    area: float              # m²
    roll_angle: float        # rad, of the first fin from the viewing plane's vertical
    drawn: object = field(default=None, compare=False, repr=False)   # the outline when already drawn (a mesh's)
    rocket: Rocket | None = field(default=None, compare=False, repr=False)   # else the rocket to draw it of

    @cached_property
    def outline(self):
        """The side outline as shapely geometry in (x, z), drawn the first time a picture asks for it (the
        centroid and area are worked out without it)."""
        return self.drawn if self.drawn is not None else outline(self.rocket, self.roll_angle)

    def outline_moments(self) -> tuple[float, float]:
        """(area, centroid) of ``outline`` itself, without drawing it where it is not drawn yet (a mesh's drawn
        outline need not have the numbers of the shadow found from the mesh)."""
        if self.drawn is None:
            return self.area, self.centroid
        return float(self.drawn.area), float(self.drawn.centroid.x)


def body_side_area(rocket: Rocket) -> tuple[float, float]:
    """Planform area ∫2r dx of the body and its first moment ∫2r x dx."""
    pieces = [geometry.side_area(seg) for seg in rocket.body]
    return sum(a for a, _ in pieces), sum(m for _, m in pieces)


def _roll_terms(fins: FinSet, rolls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """cos ψ and the half thickness seen from the side, h = t/2·|sin ψ|, of every fin at every extra roll:
    (n_roll, N) each."""
    psi = fins.fin_angles()[None, :] + rolls[:, None]
    return np.cos(psi), 0.5 * fins.thickness * np.abs(np.sin(psi))


def projected(radius, y0, y1, c, h) -> tuple[np.ndarray, np.ndarray]:
    """A fin's slice [y0, y1] along its span, on a body of ``radius`` r_b, seen from the side: (lo, hi) of
    (r_b + y)·cos ψ ± h (broadcast)."""
    z0, z1 = (radius + y0) * c, (radius + y1) * c
    return np.minimum(z0, z1) - h, np.maximum(z0, z1) + h


def _fin_intervals(fins: FinSet, x: np.ndarray, rolls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Projected z-intervals of every fin at stations x for every extra roll: (n_roll, n_x, n_fins·k)."""
    starts, ends = geometry.slice_intervals(fins.points, x - fins.x_root_le, axis=0)   # (n_x, k) in y
    c, h = _roll_terms(fins, rolls)
    # Worked out as (n_roll, n_x, N, k): the exact outline's stations (plate_moments) are too few for another
    # order to pay.
    lo, hi = projected(fins.body_radius, starts[:, None, :], ends[:, None, :], c[:, None, :, None], h[:, None, :, None])
    shape = (len(rolls), len(x), -1)
    return lo.reshape(shape), hi.reshape(shape)


def added_width(r: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The width that intervals [lo, hi] (NaN: none; the last axis) add to a body's [−r, r] at each station.

    Beyond each side of the body only what reaches past it counts. Where every interval that reaches past a
    side starts inside the body (a fin's slice from its root: the usual case), the union there is the body's
    edge to the farthest end; elsewhere (a swept tip past the root chord) the union of them all
    (``geometry.union_length``) less the body's width."""
    out, detached = attached_added_width(r, lo, hi)
    if detached.any():
        out[detached] = union_width(r[detached], lo[detached], hi[detached])
    return out


def attached_added_width(r: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``added_width`` where every interval that reaches past a side of the body starts inside it, and where
    one does not (``detached``: there the width is the union's)."""
    return attached_added_width_of_columns(r, list(np.moveaxis(lo, -1, 0)), list(np.moveaxis(hi, -1, 0)))


def attached_added_width_of_columns(r: np.ndarray, lo: list, hi: list) -> tuple[np.ndarray, np.ndarray]:
    """``attached_added_width`` of intervals given as columns, [lo[j], hi[j]] (each of r's shape) a row's slot
    j: each side of the body widened to the farthest end past it (fmax / fmin leave NaN, no interval, out;
    maxima and minima do not round), and ``detached`` where an interval lies wholly beyond a side (lo ≤ hi)."""
    top, bottom, detached = r, -r, np.zeros(np.shape(r), dtype=bool)
    for a, b in zip(lo, hi):
        detached |= (a > r) | (b < -r)
        top, bottom = np.fmax(top, b), np.fmin(bottom, a)
    return (top - r) + (-r - bottom), detached


def union_width(r: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The width intervals [lo, hi] (rows, the last axis) add to a body's [−r, r]: their union with it, less it."""
    return union_width_of_columns(r, list(np.moveaxis(lo, -1, 0)), list(np.moveaxis(hi, -1, 0)))


def union_width_of_columns(r: np.ndarray, lo: list, hi: list) -> np.ndarray:
    """``union_width`` of intervals given as columns, [lo[j], hi[j]] (each of r's shape) a row's slot j."""
    return geometry.union_of_columns([-r, *lo], [r, *hi]) - 2 * r


def _attached_width(fin_sets, x: np.ndarray, rolls: np.ndarray, r: np.ndarray):
    """(``added_width`` of the fins' intervals at stations ``x``, body radius ``r``, for every roll, and where it
    is not that, (n_roll, n_x) each, and ``intervals(at)``: every fin's (lo, hi) at the stations ``at``, as
    ``_fin_intervals`` gives them, for added_width's union there). Where every interval that reaches past a side
    of the body starts inside it, each side adds the body's edge to the farthest end, the greatest ``hi`` and
    least ``lo`` (NaN, no interval, left out by fmax / fmin), so the intervals are reduced over the fins as they
    are made, never gathered into one array; the stations where one starts off the body are marked ``detached``."""
    side = np.broadcast_to(r, (len(rolls), len(x)))
    top, bottom, detached = side, -side, np.zeros(side.shape, dtype=bool)
    made = []   # per fin set, each slot's (lo, hi), (n_roll, N, n_x)
    for fins in fin_sets:
        starts, ends = geometry.slice_intervals(fins.points, x - fins.x_root_le, axis=0)   # (n_x, k) in y
        c, h = _roll_terms(fins, rolls)
        c, h = c[:, :, None], h[:, :, None]
        made.append([])
        for k in range(starts.shape[1]):   # as _fin_intervals, (n_roll, N, n_x)
            lo, hi = projected(fins.body_radius, starts[:, k], ends[:, k], c, h)
            made[-1].append((lo, hi))
            cut = ~np.isnan(starts[:, k])
            # Slices from the root (y = 0) on a body no narrower than the fins' body radius start inside it
            # (lo ≤ r_b·|cos ψ| ≤ r, hi ≥ −r_b·|cos ψ| ≥ −r): only other slices need the test
            if (starts[cut, k] != 0).any() or (r[cut] < fins.body_radius).any():
                detached |= (np.fmax.reduce(lo, axis=1) > side) | (np.fmin.reduce(hi, axis=1) < -side)
            top, bottom = np.fmax(top, np.fmax.reduce(hi, axis=1)), np.fmin(bottom, np.fmin.reduce(lo, axis=1))

    def intervals(at: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        def gathered(end: int) -> np.ndarray:   # (n_roll, N, len(at), k) → (n_roll, len(at), N·k), set by set
            return np.concatenate([np.stack([slot[end][:, :, at] for slot in slots], axis=-1).transpose(0, 2, 1, 3)
                                   .reshape(len(rolls), len(at), -1) for slots in made], axis=-1)
        return gathered(0), gathered(1)
    return (top - r) + (-r - bottom), detached, intervals


def shadow_centroids(rocket: Rocket, rolls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(area, centroid) of the side shadow at each extra roll angle, by strips across the finned region."""
    body_area, body_moment = body_side_area(rocket)
    if not rocket.fins:
        return np.full(len(rolls), body_area), np.full(len(rolls), body_moment / body_area)
    x, r, dx = shadow_strips(rocket.body, min(f.x_fore for f in rocket.fins), max(f.x_aft for f in rocket.fins))
    extra, detached, intervals = _attached_width(rocket.fins, x, rolls, r)   # the fins' added width
    if detached.any():   # where an interval beyond the body starts off it: the union of them all (added_width's)
        at = np.flatnonzero(detached.any(axis=0))   # the stations where it does, at some roll
        lo, hi = intervals(at)
        rows, sub = detached[:, at], extra[:, at]
        sub[rows] = union_width(np.broadcast_to(r[at], rows.shape)[rows], lo[rows], hi[rows])
        extra[:, at] = sub
    area = body_area + extra.sum(axis=1) * dx
    return area, (body_moment + (extra * x).sum(axis=1) * dx) / area


@kept.by_value(64)
def shadow_strips(body, start: float, end: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(mid-stations x, the body's radius there, the width) of ``shadow_centroids``' strips from ``start`` to
    ``end``: a sweep of the fins' span or thickness asks them of the same body and finned region in every
    variant, so they are kept by value (read-only)."""
    edges = np.linspace(start, end, FIN_STATIONS + 1)
    x = 0.5 * (edges[1:] + edges[:-1])
    r = body_radius(body, x)
    x.setflags(write=False)
    r.setflags(write=False)
    return x, r, float(edges[1] - edges[0])


SETTABLE_TOLERANCE = 1e-4   # m: a roll a person can set (0°, between two fins) is taken where its CLA is this near


def search_roll(rocket: Rocket) -> float:
    """The extra roll angle whose shadow has the furthest-forward centroid, or a roll a person can set where its
    centroid is within ``SETTABLE_TOLERANCE`` of that one (a small three-fin rocket whose body hides its fins: the
    search's 4° moves it 0.002 mm; "fins at a 4° roll" is no instruction a class can follow): the first fin upright
    (0°), else half the fin spacing (between two fins; a four-fin rocket's 45°)."""
    return settable_roll(rocket, _furthest_forward_roll(rocket), lambda rolls: (
        np.array([outline(rocket, r).centroid.x for r in rolls]) if rocket.tube_fins or rocket.pods
        else shadow_centroids(rocket, rolls)[1]))


def settable_candidates(rocket: Rocket) -> list[float]:
    """The rolls a person can set, in the order preferred: the first fin upright, then between two fins."""
    first = rocket.fins[0].count if rocket.fins else (rocket.tube_fins or rocket.pods)[0].count
    return [0.0, math.pi / max(first, 1)]


def settable_roll(rocket: Rocket, best: float, centroids) -> float:
    """``search_roll``'s choice from the furthest-forward roll ``best``: 0°, else half the first set's fin spacing,
    where ``centroids`` (of an array of rolls) puts the CLA within ``SETTABLE_TOLERANCE`` of best's."""
    if best == 0.0 or not (rocket.fins or rocket.tube_fins or rocket.pods):
        return best
    candidates = settable_candidates(rocket)
    found = centroids(np.array([best, *candidates]))
    for roll, c in zip(candidates, found[1:]):
        if c - found[0] <= SETTABLE_TOLERANCE:
            return roll
    return best


def _furthest_forward_roll(rocket: Rocket) -> float:
    if rocket.tube_fins or rocket.pods:
        # Tubes and pods are not plates: search the exact outline over a whole period (pods need not be
        # mirror-symmetric in roll).
        counts = [f.count if f.offsets is None else 1 for f in rocket.fins] + \
            [t.count for t in rocket.tube_fins] + [p.count for p in rocket.pods]
        return roll_search.lowest(lambda rolls: np.array([outline(rocket, r).centroid.x for r in rolls]),
                                  np.linspace(0.0, shadow_period(counts), ROLL_SAMPLES + 1), rocket.length,
                                  *OUTLINE_REFINE)
    if not rocket.fins:
        return 0.0
    return roll_search.lowest(lambda r: shadow_centroids(rocket, r)[1], *plate_search(rocket))


def plate_search(rocket: Rocket) -> tuple:
    """``roll_search.lowest``'s arguments after ``values_at`` for a rocket of plate fins: the rolls first
    sampled (``roll_grid``'s and the corners in it), the length, the refinement and the corners."""
    period, grid = roll_grid(rocket.fins)
    corners = _corners(rocket.fins, period)
    return roll_search.merged(grid, corners), rocket.length, *PLATE_REFINE, corners


def roll_grid(fin_sets) -> tuple[float, np.ndarray]:
    """(the shadow's period in roll, the grid searched over it, or over half of it where the fins are
    mirror-symmetric)."""
    # (fins unevenly spaced repeat only as one fin does: after half a turn)
    period = shadow_period([f.count if f.offsets is None else 1 for f in fin_sets])
    mirrored = _mirror_symmetric(tuple((f.count, f.roll, f.offsets) for f in fin_sets))
    half = period / 2 if mirrored else period   # else the shadow at −φ is not φ's
    return period, np.linspace(0.0, half, math.ceil(half / ROLL_STEP) + 1)


def shadow_period(counts) -> float:
    """The roll period of the side shadow's centroid for sets of ``counts`` evenly spaced parts each: a turn
    of 2π/gcd brings every set onto itself (2π/lcm does not: a pair and a triple repeat only after 2π), and a
    half turn mirrors the shadow top to bottom, its centroid unmoved, so the period is that or π/gcd."""
    g = math.gcd(*counts)
    return 2 * math.pi / math.lcm(g, 2)


def _corners(fin_sets, period: float) -> np.ndarray:
    """The rolls in [0, period) where the shadow's centroid has a corner, often its minimum, which a grid steps
    over: where two fins' projections meet, or a fin stands vertical or edge-on in the view, cos(ψ_i + φ) =
    ±cos(ψ_j + φ) at φ = −(ψ_i + ψ_j)/2 + kπ/2 (two crossed pairs on their pairs' grid: 1.9 mm aft,
    four_fin_cone; 4.4 mm, supersonic); and where a fin's tip slips behind the body's shadow,
    (r + s)|cos θ| + h|sin θ| = r (two single fins 66.5° apart: a 6° grid settled 0.12 mm aft)."""
    hiding = [(np.array(tip_hiding(f))[:, None] - f.fin_angles()[None, :]).ravel() for f in fin_sets]
    return np.mod(np.concatenate([fin_crossings(fin_sets), *hiding]), period)


def fin_crossings(fin_sets) -> np.ndarray:
    """``_corners``' rolls where two fins' projections meet or a fin stands vertical or edge-on (not yet taken
    into the period)."""
    psi = np.concatenate([f.fin_angles() for f in fin_sets])
    base = -0.5 * (psi[:, None] + psi[None, :]).ravel()
    return (base[:, None] + 0.5 * math.pi * np.arange(4)[None, :]).ravel()


def tip_hiding(fins: FinSet) -> list[float]:
    """The view angles θ of a fin's span (from the vertical) at which its tip slips behind the body's shadow, four
    (``_corners``' less each fin's angle)."""
    reach, h = fins.body_radius + fins.span, 0.5 * fins.thickness
    tip = math.atan2(h, reach) + math.acos(min(fins.body_radius / math.hypot(reach, h), 1.0))
    return [tip, -tip, math.pi - tip, math.pi + tip]


@kept.by_value(64)
def _mirror_symmetric(sets: tuple[tuple[int, float, tuple | None], ...]) -> bool:
    """Whether the fins' span angles, all sets (count, roll of the first fin, ``FinSet.offsets``) together, mirrored
    (ψ → −ψ) are the same angles, or all of them turned half a turn: then the shadows at rolls φ and −φ have one
    centroid and half the period covers the search. Kept by value: a sweep of other fields asks it of the same
    angles."""
    psi = np.concatenate([span_angles(count, roll, 0.0, offsets) for count, roll, offsets in sets])

    def same(a, b):
        gap = np.abs(np.mod(a[:, None] - b[None, :] + math.pi, 2 * math.pi) - math.pi)
        return bool((gap.min(axis=1) < 1e-9).all())
    return same(-psi, psi) or same(-psi, psi + math.pi)


def _fin_pieces(fins: FinSet, angles, z_axis: float = 0.0) -> list:
    """Shapely polygons of fins at span angles ``angles`` (rad from the view's vertical) about an axis
    ``z_axis`` from the rocket's in the view."""
    import shapely
    from shapely.geometry import Polygon

    p = fins.points
    convex = _convex(p)
    pieces = []
    for psi in angles:
        c, h = math.cos(psi), 0.5 * fins.thickness * abs(math.sin(psi))
        if abs(c) < 1e-9 and h == 0:
            continue  # edge-on and of no thickness: nothing to see (with a thickness, a strip: on a pod with no
            # body of its own it is outside every body's shadow, and leaving it out moved a centroid 0.38 mm)
        pts = np.column_stack([fins.x_root_le + p[:, 0], z_axis + (fins.body_radius + p[:, 1]) * c])
        # The plate's thickness sweeps the projected planform by ±h in z (a Minkowski sum): for a convex
        # planform (its projection is one too) the hull of its two offset copies, else those copies and the
        # quad each edge sweeps.
        if convex and h > 0:
            pieces.append(shapely.convex_hull(shapely.multipoints(np.concatenate([pts + [0, -h], pts + [0, h]]))))
            continue
        a, b = pts, np.roll(pts, -1, axis=0)
        quads = np.stack([a + [0, -h], b + [0, -h], b + [0, h], a + [0, h]], axis=1)
        pieces += [Polygon(pts + [0, -h]), Polygon(pts + [0, h])]
        if h > 0:
            pieces += [q for q in shapely.polygons(quads) if q.area > 0]
    return pieces


def _convex(points: np.ndarray) -> bool:
    """Whether a planform outline is a convex polygon: it turns the same way at every vertex (straight runs
    aside, to 1e-12 rad) and goes round once."""
    u = np.roll(points, -1, axis=0) - points
    w = np.roll(u, -1, axis=0)
    cross = u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]
    tol = 1e-12 * np.hypot(u[:, 0], u[:, 1]) * np.hypot(w[:, 0], w[:, 1])
    one_way = bool((cross >= -tol).all() or (cross <= tol).all())
    return one_way and abs(abs(float(np.arctan2(cross, (u * w).sum(axis=1)).sum())) - 2 * math.pi) < 1e-6


def _profile_points(segments, z_axis: float = 0.0) -> np.ndarray:
    """The side profile of a body of revolution as a polygon's points (x, z), about an axis at ``z_axis``."""
    x = np.concatenate([s.stations() for s in segments])
    r = np.concatenate([s.radius(s.stations()) for s in segments])
    return np.column_stack([np.concatenate([x, x[::-1]]), z_axis + np.concatenate([r, -r[::-1]])])


def _profile_polygon(segments, z_axis: float = 0.0):
    from shapely.geometry import Polygon
    return Polygon(_profile_points(segments, z_axis))


def outline(rocket: Rocket, roll: float = 0.0):
    """The side outline as one shapely polygon in (x, z): body profile, the projected fins, tube fins
    (each a tube's side view) and pods (each pod's own profile and fins about its axis)."""
    import shapely
    from shapely.geometry import box

    pieces = [_profile_polygon(rocket.body)]
    for fins in rocket.fins:
        pieces += _fin_pieces(fins, fins.fin_angles(roll))
    for tubes in rocket.tube_fins:
        for psi in tubes.tube_angles(roll):
            z = tubes.axis_distance * math.cos(psi)
            pieces.append(box(tubes.x0, z - tubes.outer_radius, tubes.x1, z + tubes.outer_radius))
    for pod in rocket.pods:
        for phi in pod.pod_angles() + roll:
            z = pod.radial_offset * math.cos(phi)
            if pod.body:
                pieces.append(_profile_polygon(pod.body, z))
            for fins in pod.fins:
                pieces += _fin_pieces(fins, fins.fin_angles(phi), z)
    return shapely.union_all(pieces).buffer(0)


_GAUSS2 = 0.5 * np.array([1 - 1 / math.sqrt(3), 1 + 1 / math.sqrt(3)])   # the 2 Gauss–Legendre nodes on [0, 1]


def gauss2(edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """2-point Gauss–Legendre stations and weights on each interval between ``edges`` (the last axis; exact to
    cubics)."""
    a, w = edges[..., :-1], np.diff(edges, axis=-1)
    return (a[..., None] + w[..., None] * _GAUSS2).reshape(edges.shape[:-1] + (-1,)), np.repeat(0.5 * w, 2, axis=-1)


def plate_moments(rocket: Rocket, roll: float) -> tuple[float, float]:
    """(area, centroid) of ``outline(rocket, roll)`` for a body of revolution with plate fins (no tubes, pods
    or mesh), without building it: the body's profile polygon by the shoelace formula, plus the width the fins
    add beyond it, the union of the profile's and every fin's z-intervals (a fin's Minkowski sum with its
    thickness is its slice widened by ±h), integrated along x. Between the stations where a polygon has a
    vertex or two interval ends cross, every end is linear in x and so is the union's width: there 2-point
    Gauss–Legendre is exact."""
    px, pr, body_area, body_x = side_profile(rocket)
    if not rocket.fins:
        return body_area, body_x
    rolls = np.array([roll])

    def extra(x):   # the width the fins add beyond the profile's (whose polygon has no corner at these x)
        r = np.interp(x, px, pr, left=0.0, right=0.0)
        fins = [_fin_intervals(f, x, rolls) for f in rocket.fins]
        lo = np.concatenate([-r[:, None]] + [lo[0] for lo, _ in fins], axis=1)
        hi = np.concatenate([r[:, None]] + [hi[0] for _, hi in fins], axis=1)
        return lo, hi, added_width(r, lo[:, 1:], hi[:, 1:])

    edges = plate_edges(rocket, px)
    xg, wg = gauss2(edges)
    lo, hi, width = extra(xg)
    split, _, cross = crossings(edges, xg, lo, hi)
    if len(cross):   # the intervals with a crossing split there and sampled again, the others as they are
        xg, wg, width, x_new, w_new = split_at_crossings(edges, xg, wg, width, split, cross)
        xg, wg, width = np.concatenate([xg, x_new]), np.concatenate([wg, w_new]), np.concatenate(
            [width, extra(x_new)[2]])
    return outline_moments(body_area, body_x, width, xg, wg)


def plate_edges(rocket: Rocket, px: np.ndarray) -> np.ndarray:
    """The stations across the finned region between which ``plate_moments``' ends are linear in x but where
    two cross: its ends, and where the body's profile (stations ``px``) or a fin's outline has a corner."""
    start = min(f.x_fore for f in rocket.fins)
    end = max(f.x_aft for f in rocket.fins)
    corners = geometry.sorted_unique(np.concatenate([px] + [f.x_root_le + f.points[:, 0] for f in rocket.fins]))
    return np.concatenate([[start], corners[(corners > start) & (corners < end)], [end]])


def crossings(edges: np.ndarray, xg: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Where two interval ends (``lo``, ``hi``: (…, stations, ends) at ``gauss2(edges)``' stations ``xg``)
    cross inside an interval between ``edges``, from each end's values at the interval's two Gauss stations:
    (whether an interval has one (…, intervals), the index (…, interval) of each, the crossings), in no
    particular order. Leading axes: rockets."""
    return crossings_of_columns(edges, xg, [*np.moveaxis(lo, -1, 0), *np.moveaxis(hi, -1, 0)])


def crossings_of_columns(edges: np.ndarray, xg: np.ndarray, ends: list):
    """``crossings`` of ``ends`` given as columns (each of ``xg``'s shape). Each pair once: the pair turned round
    crosses where it does (a − b = −(b − a) exactly), an end and itself nowhere (0/0).

    Two ends' difference d1, d2 at the Gauss stations x1, x2 (at 0.211 and 0.789 of an interval [a, b]) is
    zero at x1 + t·(x2 − x1), t = d1 / (d1 − d2): inside the interval for t in (−0.366, 1.366). Only where t is
    in (−0.4, 1.4) is the crossing worked out and tested (outside it, it lies at least 0.019 (b − a) beyond
    the interval, far more than its rounding unless the interval is within 1e-9 of its stations: there every
    crossing is). A pair whose ends lie apart everywhere, their difference d within [d_lo, d_hi] of one sign with
    |d_lo| ≥ 0.3 |d_hi|, has every t at most −0.43 or at least 1.43 (and rounding keeps d in those bounds): unless
    an interval is that short it crosses nowhere, and is not tested."""
    first, second = [e[..., 0::2] for e in ends], [e[..., 1::2] for e in ends]
    x1, lower, upper = xg[..., 0::2], edges[..., :-1], edges[..., 1:]
    step = xg[..., 1::2] - x1
    tiny = upper - lower <= 1e-9 * (np.abs(lower) + np.abs(upper))
    apart = _apart(ends) if tiny.size and not tiny.any() else lambda i, j: False
    at, t_at = [], []
    with np.errstate(divide="ignore", invalid="ignore"):
        for i, j in zip(*_pairs(len(ends))):
            if apart(i, j):
                continue
            d1 = first[i] - first[j]
            t = d1 / (d1 - (second[i] - second[j]))
            near = (t > -0.4) & (t < 1.4) | tiny
            if near.any():
                at.append(np.nonzero(near))
                t_at.append(t[at[-1]])
    split = np.zeros(x1.shape, dtype=bool)
    if not at:
        return split, tuple(np.zeros(0, dtype=np.intp) for _ in x1.shape), np.zeros(0)
    at = tuple(np.concatenate(axis) for axis in zip(*at))
    cross = x1[at] + np.concatenate(t_at) * step[at]
    inside = np.isfinite(cross) & (cross > lower[at]) & (cross < upper[at])
    at = tuple(axis[inside] for axis in at)
    split[at] = True
    return split, at, cross[inside]


def _apart(ends: list):
    """``crossings_of_columns``' test of a pair (i, j) of ``ends``: whether their difference, bounded by each end's
    least and greatest (NaN, no end, left out), is of one sign and nowhere under 0.3 of its most."""
    least = [float(np.fmin.reduce(e, axis=None)) for e in ends]
    most = [float(np.fmax.reduce(e, axis=None)) for e in ends]

    def apart(i: int, j: int) -> bool:
        d_lo, d_hi = least[i] - most[j], most[i] - least[j]
        return (d_lo > 0 and d_lo >= 0.3 * d_hi) or (d_hi < 0 and d_hi <= 0.3 * d_lo)
    return apart


@functools.cache
def _pairs(n: int) -> tuple[np.ndarray, np.ndarray]:
    """The pairs (i < j) of ``n`` ends."""
    return np.triu_indices(n, 1)


def split_at_crossings(edges, xg, wg, width, split, cross) -> tuple:
    """The stations ``xg``, weights ``wg`` and widths of the intervals between ``edges`` with no crossing inside
    (``crossings``': ``split`` the others, ``cross`` the crossings), and the Gauss stations and weights of the
    others split at their crossings."""
    fine = geometry.sorted_unique(np.concatenate([edges, cross]))   # np.union1d's
    inner = np.repeat(split[np.searchsorted(edges, fine[:-1], side="right") - 1], 2)   # in a split interval
    xf, wf = gauss2(fine)
    whole = ~np.repeat(split, 2)   # the stations of the intervals not split
    return xg[whole], wg[whole], width[whole], xf[inner], wf[inner]


def outline_moments(body_area: float, body_x: float, width: np.ndarray, xg: np.ndarray, wg: np.ndarray):
    """(area, centroid) of the body's profile polygon (``body_area``, centroid ``body_x``) and the ``width`` the
    fins add beyond it at stations ``xg`` of weights ``wg``."""
    area = body_area + float((width * wg).sum())
    return area, (body_area * body_x + float((width * xg * wg).sum())) / area


def side_profile(rocket: Rocket) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(x, r) of the body's side profile as ``outline`` draws it (``Rocket.profile``), and that polygon's area and
    centroid. An assessment asks them several times of one body (and a sweep of the fins, of every variant); the
    segments are frozen values, so the last bodies asked are kept, by value (read-only arrays)."""
    return _profile_moments(rocket.body)


@kept.by_value(64)
def _profile_moments(body) -> tuple[np.ndarray, np.ndarray, float, float]:
    points = _profile_points(body)
    area, cx, _, _, _ = geometry.polygon_moments(points)
    x, r = points[: len(points) // 2].T.copy()
    x.setflags(write=False)
    r.setflags(write=False)
    return x, r, area, cx


def plates_only(rocket: Rocket) -> bool:
    """Whether the side outline is a body of revolution's profile and plate fins only (``plate_moments``)."""
    return rocket.mesh is None and not rocket.tube_fins and not rocket.pods


def turns_with_roll(rocket: Rocket) -> bool:
    """Whether the side view, and so the centre of lateral area, changes with roll (fins, tube fins, pods; a mesh's
    fins, or whatever its reader found standing out of its body of revolution: a fin-sized plate whose outline
    could not be cut, a pod, a lug): a body of revolution alone (a mesh's nose cone) has no roll to name."""
    if rocket.fins or rocket.tube_fins or rocket.pods:
        return True
    recognition = getattr(rocket.mesh, "recognition", None)
    return recognition is not None and bool(recognition.protrusions)


KEPT = "lateral area"   # the key of a rocket's ``lateral_area`` in its ``kept`` (aero/lateral_chunk.py fills it)


def lateral_area(rocket: Rocket) -> LateralArea:
    """Centre of lateral area at the conservative roll angle (from the true outline when built from a mesh),
    kept on the rocket: a sweep chunk works out its variants' together beforehand (aero/lateral_chunk.py)."""
    return kept.on(rocket, KEPT, lambda: _lateral_area(rocket))


def _lateral_area(rocket: Rocket) -> LateralArea:
    if rocket.mesh is not None:
        from .mesh_outline import lateral_area as from_mesh
        return from_mesh(rocket, rocket.mesh)
    roll = search_roll(rocket)
    if plates_only(rocket):
        area, centroid = plate_moments(rocket, roll)
        return LateralArea(centroid=float(centroid), area=float(area), roll_angle=roll, rocket=rocket)
    shape = outline(rocket, roll)
    return LateralArea(centroid=float(shape.centroid.x), area=float(shape.area), roll_angle=roll, drawn=shape)
