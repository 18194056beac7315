"""Many ``Vehicle``s of one motor, one site's air and one drag structure, as arrays: their thrust, mass and drag
for the lock-step flights (lockstep.py), each row the scalar ``Vehicle``'s number by the same operations."""
from __future__ import annotations

from bisect import bisect_right

import numpy as np

from .. import kept
from . import drag_rows
from .vehicle import Vehicle


def group_key(v: Vehicle):
    """What the vehicles that step together share (the motor's curve, the air, the drag's structure); None: a
    vehicle left to the scalar flights (a drag model the arrays do not cover, a curve with repeated times)."""
    structure, times = drag_rows.signature(v.drag), tuple(v.times)
    if structure is None or v.recovery_cds or not _rising(times):
        return None
    return (structure, times, tuple(v.thrusts), tuple(v.cumulative), v.propellant, v.mass_table is None,
            v.atmosphere)


@kept.by_value(64)
def _rising(times: tuple) -> bool:
    """Whether a curve's ``times`` rise point by point (a chunk's variants share their motor's: asked once)."""
    return not any(b <= a for a, b in zip(times, times[1:]))


def _rows(values) -> np.ndarray:
    return np.array(values, dtype=float)


class Fleet:
    """The vehicles of one ``group_key``; per-vehicle numbers in arrays with the vehicles on the last axis."""

    def __init__(self, vehicles: list[Vehicle]):
        v = vehicles[0]
        self.model = v                     # the shared curve and air: the scalar's own functions where t is one
        self.times, self.thrusts = np.array(v.times), np.array(v.thrusts)
        self.cumulative = np.array(v.cumulative)
        self.launch_mass = _rows([u.launch_mass for u in vehicles])
        self.burnt = _rows([u.launch_mass - u.propellant for u in vehicles])
        self.length = _rows([u.length for u in vehicles])
        self.area = _rows([u.area for u in vehicles])
        self.table = self.slope = None
        if v.mass_table is not None:       # a motor file's mass table (Vehicle.mass: np.interp)
            self.table = _rows([u.mass_table for u in vehicles]).T                       # (K, n)
            self.slope = (self.table[1:] - self.table[:-1]) / np.diff(self.times)[:, None]
        self.drag = drag_rows.DragRows([u.drag for u in vehicles])

    def __len__(self) -> int:
        return len(self.launch_mass)

    def take(self, rows) -> "Fleet":
        out = object.__new__(Fleet)
        for name, value in vars(self).items():
            if name in ("times", "thrusts", "cumulative"):
                setattr(out, name, value)
            elif isinstance(value, np.ndarray):
                setattr(out, name, value[..., rows])
            else:
                setattr(out, name, value.take(rows) if name == "drag" else value)
        return out

    def thrust(self, t):
        """``Vehicle.thrust``: of one time (a float, every row's) or of each row's."""
        if isinstance(t, float):
            return self.model.thrust(t)
        times, thrusts = self.times, self.thrusts
        i = np.searchsorted(times, t, side="right") - 1
        j = np.clip(i, 0, len(times) - 2)
        t0, t1, f0 = times[j], times[j + 1], thrusts[j]
        inside = (i >= 0) & (i < len(times) - 1)
        return np.where(inside, f0 + (thrusts[j + 1] - f0) * (t - t0) / (t1 - t0), 0.0)

    def thrust_and_mass(self, t):
        """(``thrust(t)``, ``mass(t, thrust(t))``); of each row's times, the curve's segment looked up once for
        both."""
        v = self.model
        if isinstance(t, float) or self.table is not None or v.burn_time != v.times[-1]:
            f = self.thrust(t)
            return f, self.mass(t, f)
        times, thrusts = self.times, self.thrusts
        i = np.searchsorted(times, t, side="right") - 1
        j = np.clip(i, 0, len(times) - 2)
        t0, f0 = times[j], thrusts[j]
        since = t - t0
        inside = (i >= 0) & (i < len(times) - 1)
        f = np.where(inside, f0 + (thrusts[j + 1] - f0) * since / (times[j + 1] - t0), 0.0)
        # ``mass``'s segment j is this one wherever its number is taken: past the last point (i = len − 1, where
        # the two differ) t is at or past the burn time, and the mass the burnt one
        burned = self.cumulative[j] + 0.5 * (f0 + f) * since
        during = np.where((i < 0) | (v.impulse <= 0), self.launch_mass,
                          self.launch_mass - v.propellant * burned / v.impulse)
        return f, np.where(t >= v.burn_time, self.burnt, during)

    def mass(self, t, thrust):
        """``Vehicle.mass`` with ``thrust`` = ``thrust(t)``, of one time or of each row's."""
        v = self.model
        if self.table is not None:
            return self._interp(t)
        if isinstance(t, float):
            if t >= v.burn_time:
                return self.burnt
            i = bisect_right(v.times, t) - 1
            if i < 0 or v.impulse <= 0:
                return self.launch_mass
            burned = v.cumulative[i] + 0.5 * (v.thrusts[i] + thrust) * (t - v.times[i])
            return self.launch_mass - v.propellant * burned / v.impulse
        i = np.searchsorted(self.times, t, side="right") - 1
        j = np.clip(i, 0, len(self.times) - 1)
        burned = self.cumulative[j] + 0.5 * (self.thrusts[j] + thrust) * (t - self.times[j])
        during = np.where((i < 0) | (v.impulse <= 0), self.launch_mass,
                          self.launch_mass - v.propellant * burned / v.impulse)
        return np.where(t >= v.burn_time, self.burnt, during)

    def _interp(self, t):
        """``np.interp(t, times, table)`` row by row, as numpy computes it (its slope × (t − x_j) + y_j), the rows on
        the last axis."""
        times, table = self.times, self.table
        if isinstance(t, float):
            if t < times[0]:
                return table[0]
            if t >= times[-1]:
                return table[-1]
            j = bisect_right(self.model.times, t) - 1
            return table[j] if times[j] == t else self.slope[j] * (t - times[j]) + table[j]
        j = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
        cols = np.arange(t.shape[-1])
        x_j, y_j = times[j], table[j, cols]
        out = np.where(x_j == t, y_j, self.slope[j, cols] * (t - x_j) + y_j)
        return np.where(t < times[0], table[0, cols], np.where(t >= times[-1], table[-1, cols], out))

    def drag_force(self, speed, z):
        """(``Vehicle.drag_force``'s drag, N, not descending; rows whose scalar flight would raise or whose drag
        is not finite), at each row's speed and height."""
        rho, a, nu = self.model.atmosphere.fast_array(np.maximum(z, -500.0))
        q = 0.5 * rho * speed * speed
        reynolds = speed * self.length / nu
        cd, bad = self.drag.cd(speed / a, np.maximum(reynolds, 1.0))   # Re at least 1 (NaN stays NaN)
        d = q * self.area * cd
        finite = np.isfinite(d)
        return d, ~finite if bad is None else bad | ~finite
