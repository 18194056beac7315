"""Where an OpenRocket fin set's root stands radially, and the exposed fin when the root is inside the body.

One notion of the root: the outer radius of the fin set's parent (an inner tube's for fins modelled on the motor
mount, through the wall; the body's otherwise) moved by the fin set's ``<radiusoffset>``, read as OpenRocket's
RadiusMethod reads an offset (position/RadiusMethod): coaxial 0 (on the axis); free: the value, from the axis;
relative: the parent's surface + the value (a fin set's bounding radius is 0, FinSet.getBoundingRadius);
surface: the parent's surface (+ the value: OpenRocket's editor writes 0 there; a value another program or a hand
wrote is a distance meant from the surface).

OpenRocket itself never moves a fin root: FinSet fixes its RadiusMethod at SURFACE @ 0 (setRadiusOffset is a
no-op) and InnerTube admits only internal components (InnerTube.isCompatible), so a fin set inside an inner tube is
no OpenRocket design (its TTW fins sit on the body tube, with a tab). Read physically instead: a root inside the
body's surface leaves only the fin outside the body exposed to the flow (cut parallel to the root, at the
surface), the part inside counts as mass; a root off the surface by more than a glue gap is fins off the body.
"""
from __future__ import annotations

import numpy as np

SURFACE_METHODS = ("surface", "relative")


def root_radius(m, el, parent_radius: float) -> tuple[float, float, str]:
    """(radius of the root from the rocket's axis, the offset value, its method) for fins on a parent of
    ``parent_radius``."""
    p = el.find("radiusoffset")
    value = m.number(el, "radiusoffset", 0.0)   # signed: a root below the parent's surface
    method = (p.get("method", "surface") if p is not None else "surface").strip().lower()
    if method == "coaxial":
        return 0.0, value, method
    if method == "free":
        return value, value, method
    return parent_radius + value, value, method


def cut(points: np.ndarray, height: float) -> np.ndarray:
    """The outline's part at ``height`` and above, lowered by ``height`` and starting at (0, 0): where a fin whose
    root is ``height`` below the body's surface leaves it. A trapezoid cut parallel to its root is a trapezoid (the
    root chord and sweep at that height); pieces above the cut (an outline dipping below it) join along the cut."""
    out = []
    for (x0, y0), (x1, y1) in zip(points[:-1], points[1:]):
        if y0 >= height:
            out.append((x0, y0))
        if (y0 - height) * (y1 - height) < 0:
            t = (height - y0) / (y1 - y0)
            out.append((x0 + t * (x1 - x0), height))
    if points[-1, 1] >= height:
        out.append(tuple(points[-1]))
    arr = np.asarray(out, dtype=float).reshape(-1, 2)
    if len(arr):
        arr -= (arr[0, 0], height)
        arr[np.abs(arr[:, 1]) < 1e-12, 1] = 0.0
    return arr


def area_and_x(points: np.ndarray) -> tuple[float, float]:
    """(area, x of the centroid) of the outline closed along its root (the shoelace formula)."""
    x, y = points[:, 0], points[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cross = x * y1 - x1 * y
    area = cross.sum() / 2.0
    if abs(area) < 1e-18:
        return 0.0, float(x.mean())
    return abs(area), float(((x + x1) * cross).sum() / (6.0 * area))
