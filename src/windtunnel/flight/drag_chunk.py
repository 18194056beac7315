"""What the drag build-up (``drag.build``) asks of a sweep chunk's fin outlines, worked out together.

Each variant's ``drag.build`` (and its Barrowman, mass and lateral area) asks the planform of every fin outline
(``geometry.fin_planform``) and the drag its leading-edge sweep (``drag._le_sweep_cos2``); one variant's outline
is a handful of points, and numpy's overhead on so few is most of their cost. Here the outlines of a chunk with
the same number of points are one array, their planforms and sweeps worked out row by row as the one-outline
code works them out (``geometry.planform_rows``, ``drag.le_sweep_cos2_rows``), and held where that code looks
first (``kept.Ahead``), by value. An outline not worked out here (too few alike, one the row code leaves alone)
is worked out by the one-outline code as ever.
"""
from __future__ import annotations

import numpy as np

from .. import geometry
from . import drag

SMALLEST_GROUP = 8   # fewer outlines alike (by point count) are left to the one-outline code


def fill(rockets) -> None:
    """Work out together the planforms and LE sweeps of the fin outlines of ``rockets`` (None: a variant that
    failed), held for ``geometry.fin_planform`` and ``drag._le_sweep_cos2`` in place of the chunk before."""
    groups: dict[int, dict] = {}
    for rocket in rockets:
        for fins in _fin_sets(rocket):
            outline = fins.planform
            try:   # (an outline of many points costs a few µs to hash: hashed once here)
                groups.setdefault(len(outline), {}).setdefault(outline, fins)
            except TypeError:   # one that cannot be hashed is left to the one-outline code
                continue
    planforms, sweeps, moments = {}, {}, {}
    for alike in groups.values():
        if len(alike) < SMALLEST_GROUP:
            continue
        points = np.stack([fins.points for fins in alike.values()])
        for outline, planform, sweep, found in zip(alike, geometry.planform_rows(points), drag.le_sweep_cos2_rows(points),
                                                   geometry.polygon_moments_rows(points)):
            if found is not None:
                moments[outline] = found
            if planform is not None:
                planforms[outline] = planform
            if sweep is not None:
                sweeps[outline] = sweep
    geometry.PLANFORMS_AHEAD.keep(planforms)
    drag.LE_SWEEPS_AHEAD.keep(sweeps)
    geometry.MOMENTS_AHEAD.keep(moments)


def let_go() -> None:
    """Hold none of the chunk's outlines any longer (its rows made): only its own variants ask them, and held, every
    one (new, as the chunk made it) is traced by Python's cyclic collector when it next runs (measured: 20 ms for
    a chunk of 1,000 elliptical fins). A chunk in another thread that finds its own gone works them out alone."""
    for ahead in (geometry.PLANFORMS_AHEAD, drag.LE_SWEEPS_AHEAD, geometry.MOMENTS_AHEAD):
        ahead.keep({})


def _fin_sets(rocket) -> tuple:
    """The rocket's fin sets and its pods'; none for a failed variant."""
    if rocket is None:
        return ()
    return tuple(rocket.fins) + tuple(f for pod in rocket.pods for f in pod.fins)
