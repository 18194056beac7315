"""Centre of lateral area from a mesh's own side outline (the memo's cardboard cutout, from the CAD shape).

The outline seen along a view direction is built strip by strip from the mesh's cross-sections: at each
station the shadow is the union of the body's [−r, r] and the projection of every protruding piece (fin,
lug, …). Each piece's section is summarised by its box in its own (radial, tangential) frame, whose
projection is exact for flat plates at any view angle. The roll angle with the furthest-forward centroid is
found by a coarse then a fine scan, and reported as the first fin's angle from the outline's plane.
"""
from __future__ import annotations

import math

import numpy as np

from .. import geometry

COARSE = 180            # view angles over the half turn (mirror views give the same shadow)
FINE = 41               # around the best coarse angle, ± one coarse step


def _piece_boxes(rec):
    """Per (station, piece): the piece's (u_lo, u_hi, w_lo, w_hi) in the frame of its roll angle."""
    st, piece = rec.stations, rec.piece
    sel = piece >= 0
    k = st.station[sel]
    j = piece[sel]
    angles = np.array([p.angle for p in rec.protrusions]) if rec.protrusions else np.zeros(0)
    th = angles[j]
    c, s = np.cos(th), np.sin(th)
    out = []
    for pts in (st.a[sel], st.b[sel]):
        out.append((pts[:, 0] * c + pts[:, 1] * s, -pts[:, 0] * s + pts[:, 1] * c))
    u = np.concatenate([out[0][0], out[1][0]])
    w = np.concatenate([out[0][1], out[1][1]])
    key = np.concatenate([k, k]) * max(len(angles), 1) + np.concatenate([j, j])
    keys, inverse = np.unique(key, return_inverse=True)
    n = len(keys)
    u_lo, u_hi = np.full(n, np.inf), np.full(n, -np.inf)
    w_lo, w_hi = np.full(n, np.inf), np.full(n, -np.inf)
    np.minimum.at(u_lo, inverse, u)
    np.maximum.at(u_hi, inverse, u)
    np.minimum.at(w_lo, inverse, w)
    np.maximum.at(w_hi, inverse, w)
    n_pieces = max(len(angles), 1)
    return keys // n_pieces, keys % n_pieces, angles, (u_lo, u_hi, w_lo, w_hi)


def _intervals(rec, boxes, views: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shadow intervals (lo, hi) of shape (views, stations, 1 + pieces) in the outline plane's transverse axis."""
    k_count = len(rec.stations.x)
    stations, pieces, angles, (u_lo, u_hi, w_lo, w_hi) = boxes
    n_pieces = max(len(angles), 1)
    r = rec.radius
    lo = np.full((len(views), k_count, 1 + n_pieces), np.nan)
    hi = np.full_like(lo, np.nan)
    body = r > 0
    lo[:, body, 0] = -r[body]
    hi[:, body, 0] = r[body]
    if len(stations):
        rel = views[:, None] - angles[pieces][None, :]        # view axis relative to each piece's direction
        c, s = np.cos(rel), np.sin(rel)
        corners = np.stack([u_lo * c + w_lo * s, u_lo * c + w_hi * s, u_hi * c + w_lo * s, u_hi * c + w_hi * s])
        lo[:, stations, 1 + pieces] = corners.min(axis=0)
        hi[:, stations, 1 + pieces] = corners.max(axis=0)
    return lo, hi


def _centroids(rec, boxes, views):
    x = rec.stations.x
    dx = float(x[1] - x[0])
    width = geometry.union_length(*_intervals(rec, boxes, views))         # (views, stations)
    area = width.sum(axis=1) * dx
    return (width * x).sum(axis=1) * dx / area, area


def _outline(rec, boxes, view: float):
    """The shadow at one view angle as shapely geometry in (x, z): one stepped ribbon per piece, unioned."""
    import shapely

    x = rec.stations.x
    dx = float(x[1] - x[0])
    lo, hi = _intervals(rec, boxes, np.array([view]))
    ribbons = []
    for col in range(lo.shape[2]):
        have = np.flatnonzero(np.isfinite(lo[0, :, col]) & (hi[0, :, col] > lo[0, :, col]))
        for run in np.split(have, np.flatnonzero(np.diff(have) > 1) + 1):
            if len(run) == 0:
                continue
            xs = np.repeat(x[run], 2) + np.tile([-dx / 2, dx / 2], len(run))
            top, bottom = np.repeat(hi[0, run, col], 2), np.repeat(lo[0, run, col], 2)
            ring = np.column_stack([np.r_[xs, xs[::-1]], np.r_[top, bottom[::-1]]])
            ribbons.append(shapely.Polygon(ring).buffer(0))
    return shapely.union_all(ribbons)


def lateral_area(rocket, mesh):
    """The mesh's centre of lateral area at the roll angle that puts it furthest forward."""
    from .lateral import LateralArea

    rec = mesh.recognition
    boxes = _piece_boxes(rec)
    step = math.pi / COARSE
    views = np.arange(COARSE) * step
    centroid, _ = _centroids(rec, boxes, views)
    best = views[int(np.argmin(centroid))]
    fine = best + np.linspace(-step, step, FINE)
    centroid, area = _centroids(rec, boxes, fine)
    i = int(np.argmin(centroid))
    view = float(fine[i])
    roll = 0.0
    if rocket.fins:
        fins = rocket.fins[0]
        if fins.offsets is None:
            # A fin and one pointing the opposite way cast the same shadow: odd counts repeat every π/N.
            period = (math.pi if fins.count % 2 else 2 * math.pi) / fins.count
            roll = (fins.roll - view) % period
            roll = min(roll, period - roll)
        else:   # fins unevenly spaced repeat only after half a turn, and need not mirror
            roll = (fins.roll - view) % math.pi
    elif rec.protrusions:   # no fin set: from the first part standing out (a plate not cut, a pod), as of a fin
        roll = (rec.protrusions[0].angle - view) % math.pi
    return LateralArea(centroid=float(centroid[i]), area=float(area[i]), roll_angle=float(roll),
                       drawn=_outline(rec, boxes, view))
