"""Small open pieces apart from the rest of a mesh (a face left over in an export, a few triangles off beside the
rocket): set aside before the repair, so that the rest is weighed as the solid it is, whatever the options, and
named with where they lie. Left in, one made the whole mesh open ("close it in CAD": the user looks for a hole in
the rocket), or was filled into a flat pancake of no volume and named an exploded part. Open sheets wholly inside
the rest's solid (a boolean's leftover faces), or in the air inside its outline (a leftover surface in a tube's bore),
are set aside too, and said as no part of the hull."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

AREA = 1e-3     # of the mesh's surface at most: a leftover face, no part's hull (a fin drawn as one surface is 5–15%)
APART = 1e-4    # of the mesh's size from every corner of the rest at least: a hundred times the weld's millionth
                # (``solid.repair``); nearer, it may be a patch of the hull to weld
INSIDE = 0.75   # the winding number of the closed rest about a point inside its solid (1; 0 outside, ½ on it)
IN_AIR = 0.25   # … and at most, about a point in air (outside it, or in a cavity of a hollow part)
WITHIN = 0.98   # of the body's radius at its station at most, a sheet's every corner in air: inside the outline
SAMPLED = 64    # of an open shell's triangles at most, spread through it, asked whether inside the solid
SHEETS = 16     # open shells at most: more is a broken export (a soup of pieces), no boolean's leftover faces


@dataclass(frozen=True)
class Aside:
    rest: np.ndarray       # (n, 3, 3) the triangles without the pieces
    pieces: np.ndarray     # (k, 3, 3) the pieces' triangles
    label: np.ndarray      # (k,) which piece each is (0 …)
    in_air: np.ndarray | None = None   # (pieces,) whether each lies in air, not in solid (``inside_solid``'s)


class OutsideOutline(Exception):
    """An open sheet ``inside_solid`` took as in the air inside the rocket lies outside its outline: the mesh is
    read again without that taken (``load``)."""


def set_aside(tris32: np.ndarray) -> Aside | None:
    """The open shells (``shells.labels``; one of their edges has no partner) of at most AREA of the mesh's
    surface whose corners all lie further than APART of its size from the rest's; None if there are none, or
    nothing else."""
    from scipy.spatial import cKDTree

    from . import shells, solid

    label = shells.labels(tris32)
    t = np.asarray(tris32, dtype=np.float64)
    area = np.bincount(label, weights=np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1))
    candidate = np.unique(label[solid.unmatched_triangles(tris32)])
    candidate = candidate[area[candidate] <= AREA * area.sum()]
    inside = np.isin(label, candidate)
    if len(candidate) == 0 or inside.all():
        return None
    distance, _ = cKDTree(np.unique(t[~inside].reshape(-1, 3), axis=0)).query(t[inside].reshape(-1, 3))
    near = np.full(int(label.max()) + 1, np.inf)
    np.minimum.at(near, np.repeat(label[inside], 3), distance)
    apart = candidate[near[candidate] > APART * float(np.ptp(t.reshape(-1, 3), axis=0).max())]
    if len(apart) == 0:
        return None
    out = np.isin(label, apart)
    return Aside(tris32[~out], tris32[out], np.searchsorted(apart, label[out]))


def inside_solid(tris32: np.ndarray, in_air: bool = True) -> Aside | None:
    """The open shells (``shells.labels``; an edge of theirs has no partner) lying wholly inside the solid the
    closed rest encloses (their triangles' centres at a winding number of at least INSIDE, up to SAMPLED of them
    asked): a sheet a boolean left inside a part (a face of a cut or of a solid merged into another); with
    ``in_air``, or wholly in air (at most IN_AIR), to be found inside the rocket's outline once its axis is
    (``outside_outline``: a leftover surface in a tube's bore). No surface of the rocket and enclosing no volume,
    either opened the whole mesh ("close it in CAD"); None if there are none, one lies partly in solid and partly
    in air, or the rest is not closed without them."""
    from . import shells, solid

    unmatched = solid.unmatched_triangles(tris32)
    if not unmatched.any():
        return None
    label = shells.labels(tris32)
    candidate = np.unique(label[unmatched])
    if len(candidate) > SHEETS:
        return None
    rest = ~np.isin(label, candidate)
    if not rest.any() or not solid.closure(tris32[rest]).closed:
        return None
    centres = tris32.astype(np.float64).mean(axis=1)
    first = _winding(tris32[rest], centres[[int(np.argmax(label == k)) for k in candidate]])
    lo, hi = tris32[rest].reshape(-1, 3).min(axis=0), tris32[rest].reshape(-1, 3).max(axis=0)
    # in air and within the rest's box (a fin drawn as one surface reaches out of it: not sampled, 7 s on 40k faces)
    air = (first <= IN_AIR) & np.array([bool((tris32[label == k] >= lo).all() and (tris32[label == k] <= hi).all())
                                        for k in candidate])
    if not ((first >= INSIDE) | (air & in_air)).all():
        return None          # one on the hull, or in air not asked: asked of one triangle each first
    for k, airy in zip(candidate, air):      # one partly in solid, partly in air: the mesh is open as it was
        own = np.flatnonzero(label == k)
        asked = _winding(tris32[rest], centres[own[np.linspace(0, len(own) - 1, min(len(own), SAMPLED))
                                                   .astype(np.int64)]])
        if not ((asked <= IN_AIR).all() if airy else (asked >= INSIDE).all()):
            return None
    out = ~rest
    return Aside(tris32[rest], tris32[out], np.searchsorted(candidate, label[out]), air)


def outside_outline(aside: Aside | None, frame, centre: np.ndarray, x: np.ndarray, radius: np.ndarray) -> bool:
    """Whether a sheet ``inside_solid`` found in air has a corner (in ``frame``) beyond WITHIN of the body's radius
    ``radius`` at its station (the stations ``x``, the frame's), or ahead of or behind the body: in the open air
    beside it (a fin drawn as one surface), no leftover inside it."""
    if aside is None or not aside.in_air.any():
        return False
    p = frame.apply(aside.pieces[aside.in_air[aside.label]], centre).reshape(-1, 3).astype(np.float64)
    reach = np.interp(p[:, 0], x, radius, left=0.0, right=0.0)
    return bool((np.hypot(p[:, 1], p[:, 2]) > WITHIN * reach).any())


def _winding(tris32: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The winding number of the closed triangles about each point: their solid angles summed over 4π (Van
    Oosterom & Strackee 1983, tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|)), 1 inside an
    outward shell, 0 outside."""
    total = np.zeros(len(points))
    chunk = 1_000_000 // len(points) + 1          # (points × triangles) a chunk: memory bounded
    for j in range(0, len(tris32), chunk):
        d = tris32[None, j:j + chunk].astype(np.float64) - points[:, None, None, :]     # (P, N, 3, 3)
        a, b, c = d[:, :, 0], d[:, :, 1], d[:, :, 2]
        la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
        num = np.einsum("pnk,pnk->pn", a, np.cross(b, c))
        den = la * lb * lc + np.einsum("pnk,pnk->pn", a, b) * lc + np.einsum("pnk,pnk->pn", b, c) * la \
            + np.einsum("pnk,pnk->pn", c, a) * lb
        total += np.arctan2(num, den).sum(axis=1) / (2.0 * math.pi)
    return total


def said_inside(aside: Aside, frame, centre: np.ndarray, t: np.ndarray, scale: float, unit: str) -> list[str]:
    """For the warnings: the sheets ``inside_solid`` set aside, their area and where they lie (along the rocket
    from its nose tip, in ``frame``; ``t`` the rocket's triangles), those in solid and those in air each said."""
    p = frame.apply(aside.pieces, centre).astype(np.float64)
    tip = float(t[:, :, 0].min())
    length = (float(t[:, :, 0].max()) - tip) / scale
    area = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1) / 2.0
    out = []
    for airy, where in ((False, "inside the solid"), (True, "in the air inside the rocket's outline")):
        which = np.flatnonzero(aside.in_air == airy)
        if not len(which):
            continue
        said = []
        for k in which[:3]:
            x = p[aside.label == k, :, 0]
            size = float(area[aside.label == k].sum()) / scale ** 2
            said.append(f"{size:.3g} {unit}² "
                        f"{_along((x.min() - tip) / scale, (x.max() - tip) / scale, length, unit)}")
        one = len(which) == 1
        who = "an open sheet lies" if one else f"{len(which)} open sheets lie"
        what = "a face a boolean left inside a part? No surface of the rocket" if not airy else \
            "a surface left over inside a hollow part (a tube's bore)? No surface of the rocket's outside"
        out.append(f"{who} {where} ({'; '.join(said)}): {what} and enclosing no volume, "
                   f"{'it is' if one else 'they are'} set aside; the rest is closed")
    return out


def named(aside: Aside, frame, centre: np.ndarray, t: np.ndarray, scale: float, unit: str) -> str:
    """For ``Rocket.incomplete``: the pieces, how many triangles, where (along the rocket from its nose tip, in
    ``frame``, the rocket's triangles ``t``), and how far from the rocket."""
    from . import shells

    p = frame.apply(aside.pieces, centre)
    count = int(aside.label.max()) + 1
    gap, _ = shells.gaps(np.concatenate([t, p]), np.r_[np.zeros(len(t), np.int64), aside.label + 1],
                         np.arange(1, count + 1))
    tip = float(t[:, :, 0].min())
    length = (float(t[:, :, 0].max()) - tip) / scale
    said = []
    for k in range(min(count, 3)):
        q = p[aside.label == k].reshape(-1, 3).astype(np.float64)
        lo, hi = q.min(axis=0), q.max(axis=0)
        n = int(np.count_nonzero(aside.label == k))
        said.append(f"{n} triangle{'s' if n > 1 else ''}, {float((hi - lo).max()) / scale:.3g} {unit} across "
                    f"{_along((lo[0] - tip) / scale, (hi[0] - tip) / scale, length, unit)}, "
                    f"{gap[k] / scale:.3g} {unit} from the rocket")
    who = "a stray open piece lies" if count == 1 else f"{count} stray open pieces lie"
    return (f"{who} apart from the rocket ({'; '.join(said)}): a face left over in the export? No part of the "
            f"rocket's hull and enclosing no volume, {'it is' if count == 1 else 'they are'} left out of its "
            f"outline and its volume; remove {'it' if count == 1 else 'them'} from the export")


def _along(lo: float, hi: float, length: float, unit: str) -> str:
    """Where a piece spanning ``lo`` … ``hi`` from the nose tip lies along a rocket ``length`` long (to the
    length's fourth digit): ahead of its tip or behind its aft end named so, as ``classify.detached_ends`` does."""
    step = 10.0 ** (math.floor(math.log10(length)) - 3)
    lo, hi = (round(v / step) * step + 0.0 for v in (lo, hi))
    a, b, where = (-hi, -lo, "ahead of the nose tip") if hi < 0 else (lo - length, hi - length, "behind the aft end") \
        if lo > length else (lo, hi, "from the nose tip")
    span = f"{a:.4g}" if f"{a:.4g}" == f"{b:.4g}" else f"{a:.4g}–{b:.4g}"
    return f"{span} {unit} {where}" if where != "from the nose tip" else f"at {span} {unit} {where}"
