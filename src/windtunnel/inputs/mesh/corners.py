"""A round body exported as a polygon: its radius read at the polygon's corners.

CAD tools tessellate a round tube as a regular N-gon with its corners on the true circle. The median ray of such a
section (``recognise.body_radius``) meets a side between corners, at R·cos(π/N)/cos(π/2N): 1.5 % narrow at
N = 16, 2.6 % at 12, 5.8 % at 8, which moves the CP, the reference area and the margins. Where a station's outline
is clearly such a polygon, the circle through its corners is read instead; a fine round mesh reads the same either
way, and an outline that is not one (a lug, a flat, a body off its axis) keeps its median.
"""
from __future__ import annotations

import math

import numpy as np

FEWEST_SIDES = 7     # a polygon of fewer sides is no round body's tessellation (a hexagon's corners stand 11.5 % out)
REACH = 1.09         # of the median ray: corners looked for no further out (a heptagon's stand at 1.082)
ON_CIRCLE = 0.003    # of their radius: a CAD export's corners lie on one circle (a lug's top stands apart)
SHARE = 0.7          # of the corners found at least this many on it (a fin hides a corner or two; a lug adds one)
MEDIAN_AGREES = 0.003   # the median ray against the corners' radius as a regular N-gon's, cos(π/N)/cos(π/2N)


def corner_radius(envelope: np.ndarray, median: np.ndarray) -> np.ndarray:
    """Per station, the radius of the circle through the corners of ``envelope``'s outline (K stations × rays)
    where it is clearly a regular polygon of FEWEST_SIDES or more sides, else its ``median`` ray."""
    out = np.asarray(median, dtype=float).copy()
    left, right = np.roll(envelope, 1, axis=1), np.roll(envelope, -1, axis=1)
    peaks = (envelope >= left) & (envelope > right) & (envelope > median[:, None]) \
        & (envelope <= REACH * median[:, None])   # (each corner: the ray nearest it, the local maximum)
    for k in np.flatnonzero((median > 0) & (peaks.sum(axis=1) >= 4)):
        r = _corners(envelope[k], np.flatnonzero(peaks[k]), float(median[k]))
        if r is not None:
            out[k] = r
    return out


def _corners(row: np.ndarray, at: np.ndarray, median: float) -> float | None:
    """The corner circle's radius of one station's rays ``row``, its local maxima at ``at``; None where they are no
    regular polygon's corners on one circle whose sides the median ray meets where a regular polygon's would."""
    values = row[at]
    radius = float(np.median(values))
    on = np.abs(values - radius) <= ON_CIRCLE * radius
    if on.sum() < max(4, SHARE * len(at)):
        return None
    at = at[on]
    gaps = np.diff(np.append(at, at[0] + len(row)))
    sides = len(row) / float(np.median(gaps))   # (a corner hidden by a fin: one gap twice the others)
    if sides < FEWEST_SIDES:
        return None
    # the median ray meets a side a quarter of the way across it: a / cos(π/2N), the apothem a = R·cos(π/N)
    expected = math.cos(math.pi / sides) / math.cos(math.pi / (2 * sides))
    if abs(median / radius - expected) > MEDIAN_AGREES:
        return None
    return radius
