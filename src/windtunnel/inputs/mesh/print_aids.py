"""Print aids left in an export: a brim, a raft or "mouse ears" (thin pads at the fins' tips) a slicer or the
user adds on the print bed, which is one end of the rocket. One a layer or two thick lies between the stations
the profile is read at (``recognise.STATIONS``: a strip of 1 mm on a 400 mm rocket), so ``classify.end_plate``
does not see it, but the fins' planforms are cut from the mesh itself and took it in (a 0.2 mm brim 120 mm
across on fins of 20 mm span: span 40, tip 0.2, sweep 49.6; a NO-GO at 0.34 cal read GO at 1.62).

Here the outline is read along each ray round the axis on planes a tenth of a strip apart near each end: a
plate is where the outline stands out from the one just inside it by more than ASPECT times the plate's thickness
(and by more than ``classify.PLATE_STEP`` of the body radius), on any ray — a brim all round, mouse ears at the
fins' tips.
"""
from __future__ import annotations

import numpy as np

from . import sections

FINE = 10            # planes per strip of the profile's stations, near each end
DEPTH = 3            # strips from the end searched: a pad up to this thick (3 mm on a 400 mm rocket)
INSIDE = 4           # planes just inside the plate it is measured against
BINS = 360
MIN_RAYS = 2         # rays it must stand out on (one alone could be a facet's corner)
# A print aid stands out this many times its thickness at least: a brim's 0.2 mm layers run 3 mm and more (a
# slicer's default brim 5–8 mm), mouse ears 10–20 mm across; a part standing out about its own thickness is real (a
# 1.5 mm retainer ring standing 3 mm beyond a boattail's aft face, touching it)
ASPECT = 4.0


def thin_end_plate(t: np.ndarray, strip: float, body_radius: float, plate_step: float) -> str | None:
    """For ``Rocket.incomplete``: a plate at either end of the triangles ``t`` (rocket frame, m) ASPECT times thinner
    than it stands out beyond the outline just inside it, on at least MIN_RAYS rays; ``strip`` the profile's station
    spacing, ``body_radius`` the body's widest, ``plate_step`` of it the least a plate stands out."""
    x = t[:, :, 0]
    lo, hi = x.min(axis=1), x.max(axis=1)
    step = strip / FINE
    count = DEPTH * FINE + INSIDE
    for where, end, sign in (("at the tail", float(hi.max()), -1.0), ("at the front", float(lo.min()), 1.0)):
        depth = (np.arange(count) + 0.5) * step       # from the end, never exactly on its face
        near = lo <= end + depth[-1] if sign > 0 else hi >= end - depth[-1]
        planes = end + sign * depth
        order = np.argsort(planes)
        env = sections.radial_envelope(sections.stations(t[near], planes[order]), BINS)
        env = env[np.argsort(order)]                  # by depth from the end again
        found = _plate(env, step, body_radius * plate_step)
        if found is not None:
            k, rays, reach, out = found
            shape = "all round the axis" if rays >= 0.9 * BINS else f"on {rays} of {BINS} rays round the axis"
            return (f"a plate at most {(k + 0.5) * step * 1000:.2g} mm thick {where}, reaching {reach * 1000:.1f} mm "
                    f"from the axis {shape}, standing up to {out * 1000:.1f} mm beyond the outline just inside it: "
                    "a print brim, a raft or mouse ears left in the export? Far thinner than it stands out, it is no "
                    "part of the rocket, and the fins (or the body) would be read with it; remove it from the "
                    "export")
    return None


def _plate(env: np.ndarray, step: float, least: float) -> tuple[int, int, float, float] | None:
    """(planes it spans, rays it stands out on, its reach, how far it stands out) of the thinnest plate found in
    the envelope ``env`` (planes by depth from the end, ``step`` apart), or None."""
    for k in range(1, len(env) - INSIDE):
        inner = env[k: k + INSIDE].max(axis=0)
        stands = env[:k].min(axis=0) - inner
        out = stands > max(least, ASPECT * (k + 0.5) * step)
        if np.count_nonzero(out) >= MIN_RAYS:
            return k, int(np.count_nonzero(out)), float(env[:k].min(axis=0)[out].max()), float(stands[out].max())
    return None
