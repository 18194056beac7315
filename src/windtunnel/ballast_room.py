"""The most ballast whose centre of mass can lie at a given station inside a rocket's body (``most_ballast``): the
physical bound ``plausibility``'s room check holds a placed mass to.

With A(s) the cross-section area free at station s, a region's volume is ∫φ and its moment about x ∫φ·(s - x),
0 ≤ φ ≤ A. The most volume with centre x maximises ∫φ subject to ∫φ·(s - x) = 0, a linear programme whose
Lagrangian ∫φ·(1 - λ(s - x)) is largest for φ = A on s - x < 1/λ (λ > 0) or on s - x > 1/λ (λ < 0): the region
filled from the fore end to some b, or from some a to the aft end, whose centre is x (the bathtub principle;
weak duality makes a feasible one optimal). The centre of [fore, b] grows with b (d/db = A(b)(b - centre)/V > 0),
from the fore end to the whole interior's centre, and that of [a, aft] likewise, so exactly one of them has its
centre at x: the fore fill where x is ahead of the interior's centre, else the aft fill. It holds for any
profile A(s), tapering or not.
"""
from __future__ import annotations

import numpy as np

from . import geometry

# kg/m³, tungsten (CRC Handbook of Chemistry and Physics): the densest ballast carried (tungsten cylinders and
# alloy 17,000–19,300; tungsten putty 10,000–12,000; lead 11,340), so a nose weight that fits is never refused
BALLAST = 19_300.0
STATIONS = 2049   # evenly over the span, besides each part's own (dense at a pointed tip): 0.2 mm on a 0.4 m rocket


def most_ballast(body: tuple, x: float, lo: float, hi: float, inner: bool = True, pods: tuple = ()) -> float:
    """The most mass, kg, of BALLAST whose centre is at ``x`` (m from the nose tip) and which lies within
    ``lo``…``hi`` inside ``body`` (the rocket's segments, or one part's) and ``pods``' bodies: inside each hollow
    part's wall (``inner``; a solid part's outline is its room), else within the outline (a part's own cg: its
    wall is its mass)."""
    if not lo <= x <= hi or not hi > lo:
        return 0.0
    parts = [(seg, 1) for seg in body] + [(seg, pod.count) for pod in pods for seg in pod.body]
    # every part's ends are among the stations (its own include them), so each interval lies in a part or out of it
    s = np.union1d(np.linspace(lo, hi, STATIONS), [t for seg, _ in parts for t in seg.stations() if lo < t < hi])
    fore, aft, h = s[:-1], s[1:], np.diff(s)
    volume, moment = np.zeros_like(h), np.zeros_like(h)
    for seg, count in parts:
        within = (fore >= seg.x0) & (aft <= seg.x1)
        if not within.any():
            continue
        a0, a1 = (count * np.pi * _radius(seg, ends[within], inner) ** 2 for ends in (fore, aft))
        f, b, w = fore[within], aft[within], h[within]
        volume[within] += 0.5 * w * (a0 + a1)   # exact for an area linear over the interval
        moment[within] += w * (a0 * (2 * f + b) + a1 * (f + 2 * b)) / 6 - x * 0.5 * w * (a0 + a1)
    if not volume.sum() > 0:
        return 0.0
    if moment.sum() < 0:   # x is behind the interior's centre: the aft fill, as the fore fill of the mirror image
        return BALLAST * _fore_fill(volume[::-1], -moment[::-1])
    return BALLAST * _fore_fill(volume, moment)


def _radius(seg, x: np.ndarray, inner: bool) -> np.ndarray:
    """The radius of the room at ``x`` in ``seg``: inside its wall (``inner``, a hollow part), else its outline."""
    return geometry.inner_radius(seg, x) if inner and seg.structure.thickness is not None else seg.radius(x)


def _fore_fill(volume: np.ndarray, moment: np.ndarray) -> float:
    """The volume of the fill from the first interval on whose moment about x comes back to zero (its centre at x):
    the running moment falls while the fill is ahead of x and rises behind it; interpolated in the interval where
    it crosses."""
    running = np.concatenate(([0.0], np.cumsum(moment)))
    filled = np.concatenate(([0.0], np.cumsum(volume)))
    lowest = int(np.argmin(running))
    # back to zero within the sums' rounding: at a part's very centre the whole part is the fill, and its running
    # moment ends a rounding off zero (-1e-19), which read as no fill at all: an Alpha's 250 mm tube weighed at its
    # middle, cg = 195, "has no room for it (nothing can be centred there)", NO-GO, where 195.01 was GO
    after = np.nonzero(running[lowest:] >= -1e-12 * float(np.abs(moment).sum()))[0]
    if running[lowest] >= 0.0 or not after.size:   # nothing ahead of x: no fill is centred there but an empty one
        return 0.0
    j = lowest + int(after[0])
    share = -running[j - 1] / (running[j] - running[j - 1])
    return float(filled[j - 1] + share * (filled[j] - filled[j - 1]))
