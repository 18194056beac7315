"""The roll angle that makes a quantity least (the CP, the centroid of the side shadow furthest forward).

A grid over the period with the rolls where the quantity has a corner, then ``rounds`` of finer sampling
between the best roll's neighbours: a smooth minimum lies between two samples, a corner off the grid in
the sampled bracket.
"""
from __future__ import annotations

import numpy as np


def lowest(values_at, rolls: np.ndarray, length: float, rounds: int, samples: int,
           corners: np.ndarray | None = None) -> float:
    """The roll of the least ``values_at(rolls)`` (ties as ``first_lowest``), ``rolls`` sampled ``rounds`` times
    more finely (``samples`` across) between the best one's neighbours, unless the best is one of the
    ``corners`` (a V-shaped minimum is at its corner: nothing between it and its neighbours is lower)."""
    search = searching(rolls, length, rounds, samples, corners)
    asked = next(search)
    while True:
        try:
            asked = search.send(np.asarray(values_at(asked), dtype=float))
        except StopIteration as found:
            return found.value


def searching(rolls: np.ndarray, length: float, rounds: int, samples: int, corners: np.ndarray | None = None):
    """``lowest``'s search as a generator: it yields the rolls whose values it needs next, is sent them (a float
    array), and returns the roll found. A sweep chunk runs the searches of many rockets side by side this way,
    each round's values worked out for them all at once (aero/lateral_chunk.py)."""
    values = yield rolls
    for _ in range(rounds):
        best = first_lowest(values, length)
        if corners is not None and len(corners) and np.abs(corners - rolls[best]).min() < 1e-9:
            break
        new = merged(rolls, np.linspace(rolls[max(best - 1, 0)], rolls[min(best + 1, len(rolls) - 1)], samples))
        new = new[~np.isin(new, rolls)]
        rolls, values = np.concatenate([rolls, new]), np.concatenate([values, (yield new)])
        order = np.argsort(rolls, kind="stable")
        rolls, values = rolls[order], values[order]
    return float(rolls[first_lowest(values, length)])


def merged(grid: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """The grid and, in order, the extra rolls inside its range that are not already on it (to 1e-9 rad), so a
    corner that is a grid point keeps the grid's exact value (45°, not 45° − 2e-11)."""
    extra = extra[(extra <= grid[-1] + 1e-9) & (np.abs(extra[:, None] - grid[None, :]).min(axis=1) > 1e-9)]
    out = np.sort(np.concatenate([grid, extra]))
    return out[np.concatenate([[True], np.diff(out) > 1e-9])]


def merged_rows(grid: np.ndarray, extra: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``merged(grid, row)`` of each row of ``extra`` (n, k), the rows' tests done together (the extra rolls left
    out as +inf, sorted after the others): (the rows, each padded with its last roll to the longest's length;
    how many rolls each has)."""
    kept = (extra <= grid[-1] + 1e-9) & (_nearest_gap(grid, extra) > 1e-9)
    out = np.sort(np.concatenate([np.broadcast_to(grid, (len(extra), len(grid))), np.where(kept, extra, np.inf)],
                                 axis=1), axis=1)
    with np.errstate(invalid="ignore"):   # inf − inf past the last roll kept
        apart = np.diff(out, axis=1) > 1e-9
    new = np.isfinite(out) & np.concatenate([np.ones((len(out), 1), dtype=bool), apart], axis=1)
    counts = new.sum(axis=1)   # at least the grid's first roll each
    rolls = np.take_along_axis(out, np.argsort(~new, axis=1, kind="stable"), axis=1)[:, :counts.max(initial=1)]
    last = rolls[np.arange(len(rolls)), counts - 1]
    return np.where(np.arange(rolls.shape[1]) < counts[:, None], rolls, last[:, None]), counts


def _nearest_gap(grid: np.ndarray, values: np.ndarray) -> np.ndarray:
    """``np.abs(values[..., None] - grid).min(axis=-1)`` for a sorted ``grid``: the least is at one of each value's
    two neighbours on it, |v − g| rounded being no less further away (rounding keeps order)."""
    if len(grid) < 2:
        return np.abs(values[..., None] - grid).min(axis=-1)
    j = np.clip(np.searchsorted(grid, values), 1, len(grid) - 1)
    return np.minimum(np.abs(values - grid[j - 1]), np.abs(values - grid[j]))


def first_lowest(values, length: float) -> int:
    """The first roll whose value is the least, ties within 1e-12 of the length going to the smaller roll:
    mirror-image rolls (0 and π/3 for three fins) cast the same shadow, and rounding alone must not choose
    between them."""
    c = np.asarray(values, dtype=float)
    return int(np.flatnonzero(c <= c.min() + 1e-12 * length)[0])
