"""The thrust and the mass at one instant as plain floats, for the rigid integrator's inner loop.

``thrust_and_mass(v)`` gives ``(v.thrust(t), v.mass(t))`` with one search of the thrust curve for both; a motor
file's mass table is interpolated by ``interp``, ``np.interp``'s own arithmetic on a float (a numpy call on a
scalar costs microseconds). Every value is the vehicle's own, to the bit.
"""
from __future__ import annotations

from bisect import bisect_right

import numpy as np


def interp(t: float, xs: list, ys: list) -> float:
    """``float(np.interp(t, xs, ys))`` for a float ``t`` and non-decreasing ``xs``, by numpy's own operations
    (``arr_interp``, numpy/_core/src/multiarray/compiled_base.c): the end values outside ``xs``, y_j on a knot x_j,
    else (y_{j+1} − y_j) / (x_{j+1} − x_j) · (t − x_j) + y_j with x_j ≤ t < x_{j+1}; numpy itself for a NaN."""
    j = bisect_right(xs, t) - 1
    if j < 0:
        return ys[0]
    if j >= len(xs) - 1:   # at or past the last knot (or NaN, which bisects past it)
        return ys[-1] if t == t else float(np.interp(t, xs, ys))
    return _within(j, t, xs, ys)


def _within(j: int, t: float, xs: list, ys: list) -> float:
    """``interp`` with x_j ≤ t < x_{j+1}."""
    x0, y0 = xs[j], ys[j]
    if t == x0:
        return y0
    value = (ys[j + 1] - y0) / (xs[j + 1] - x0) * (t - x0) + y0
    return value if value == value else float(np.interp(t, xs, ys))   # numpy retries a NaN from the other end


def thrust_and_mass(v):
    """``at(t)`` → ``(v.thrust(t), v.mass(t))`` of a ``vehicle.Vehicle``: the same operations on the same floats,
    the curve searched once for both."""
    times, thrusts, cumulative, table = v.times, v.thrusts, v.cumulative, v.mass_table
    last = len(times) - 1
    launch, propellant, impulse, burn = v.launch_mass, v.propellant, v.impulse, v.burn_time

    def at(t: float) -> tuple[float, float]:
        i = bisect_right(times, t) - 1
        if i < 0 or i >= last:
            f = 0.0
        else:
            t0, f0 = times[i], thrusts[i]
            f = f0 + (thrusts[i + 1] - f0) * (t - t0) / (times[i + 1] - t0)
        if table is not None:   # within the curve, np.interp's interval is the thrust's
            return f, interp(t, times, table) if i < 0 or i >= last else _within(i, t, times, table)
        if t >= burn:
            return f, launch - propellant
        if i < 0 or impulse <= 0:
            return f, launch
        burned = cumulative[i] + 0.5 * (thrusts[i] + f) * (t - times[i])
        return f, launch - propellant * burned / impulse
    return at
