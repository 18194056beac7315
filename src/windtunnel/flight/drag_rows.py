"""``DragModel.cd`` for many drag models at once: their constants stacked in arrays, one row per model.

The lock-step flights (lockstep.py) step many variants of a sweep together; their drag is the scalar
build-up's (drag.py, Niskanen 2013 §3.4 term by term: ``DragModel.cd``), evaluated with the same operations
in the same order on arrays, so each row gives the scalar's number (numpy's log and powers may differ from
math's by an ulp). Only models of one structure stack (``signature``): the same finish groups, fin-edge
sections, lugs, rail buttons and nose-wave grid, turbulent flow. Tube fins, a polished (laminar) rocket and a
measured C_D are left to the scalar flights.
"""
from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np

from .drag import CYLINDER_CD, CYLINDER_MACH, LAMINAR_PIPE, MACH_LIMIT, MAX_MACH, DragModel
from .libm import each_float, pow_each


def signature(model) -> tuple | None:
    """What must be the same for models to stack; None: a model the arrays do not cover."""
    if type(model) is not DragModel:
        return None
    k = model._constants
    if k.laminar_possible or model.tube_wet or model.tube_bores:
        return None
    return (len(k.friction), tuple(section for section, _, _ in model.fin_edges), k.rounded_edges,
            tuple(bore for _, bore, _, _, _ in k.lugs), len(model.buttons),
            model.nose_wave[0] if model.nose_wave else ())


def _rows(values) -> np.ndarray:
    return np.array(values, dtype=float)


def _stack(per_model, width: int) -> np.ndarray:
    """Each model's list of parts' ``width`` numbers as one (parts, width, models) array."""
    return _rows(per_model).reshape(len(per_model), len(per_model[0]), width).transpose(1, 2, 0)


class DragRows:
    """The stacked constants of models of one ``signature``; every array has the models on its last axis."""

    def __init__(self, models):
        first = models[0]
        _, self.sections, self.rounded, self.bores, _, _ = signature(first)
        self.grid = np.array(first.nose_wave[0]) if first.nose_wave else None
        ks = [m._constants for m in models]
        self.reference_area = _rows([m.reference_area for m in models])
        self.length = _rows([m.length for m in models])
        self.stagnation_area = _rows([m.stagnation_area for m in models])
        self.base_area = _rows([m.base_area for m in models])
        self.nose_pressure = _rows([m.nose_pressure for m in models])
        self.given = _rows([m.given for m in models])
        self.any_given = bool(self.given.any())   # none: adding the zeros is left out (x + 0.0 is x)
        # per part: (its numbers, the models) arrays, shaped (parts, numbers, models)
        self.friction = _stack([k.friction for k in ks], 2)                                  # (R_s limit, area)
        self.edges = _stack([[(le, te) for _, le, te in m.fin_edges] for m in models], 2)
        self.lugs = _stack([[(a, r, e, d) for a, _, r, e, d in k.lugs] for k in ks], 4)
        self.buttons = _stack([[(b.x + b.length / 2, b.outer_diameter, b.frontal_area) for b in m.buttons]
                               for m in models], 3)
        self.wave = _rows([m.nose_wave[1] for m in models]).T if self.grid is not None else None  # (Mach, models)
        self.unknown_wave = np.array([bool(m.unknown_wave) for m in models])
        self.any_unknown_wave = bool(self.unknown_wave.any())   # none: no row's ``cd`` raises
        # the stagnation C_D is asked only by blunt faces, square fin edges, lugs and buttons (stag × 0.0 added to
        # the friction is the friction: left out)
        self.any_stagnation = bool(self.stagnation_area.any()) or "square" in self.sections or bool(
            self.bores) or bool(len(self.buttons))
        self.nose_steps = _nose_steps(self)
        self.parts = _parts(self)

    def take(self, rows) -> "DragRows":
        """The rows ``rows`` (an index array, or a slice: views) of every array."""
        out = object.__new__(DragRows)
        for name, value in vars(self).items():
            setattr(out, name, value[..., rows] if isinstance(value, np.ndarray) and name != "grid" else value)
        out.parts = _parts(out)
        return out

    def cd(self, mach, reynolds):
        """(C_D per row, rows where the scalar ``cd`` raises: a nose of unknown wave drag past MACH_LIMIT)."""
        m = np.minimum(mach, MAX_MACH)
        top = m.max()
        m2 = m * m
        least = m.min() if top > 0.9 else 0.0   # (past 0.9 the branches all rows take alone, NaN: none, are left out)
        stag = _stagnation(m2, top, least) if self.any_stagnation else None
        if top <= 1.0:   # drag_mach.base_cd
            base = 0.12 + 0.13 * m * m
        elif least > 1.0:
            base = 0.25 / m
        else:
            base = np.where(m <= 1.0, 0.12 + 0.13 * m * m, 0.25 / m)
        # friction: _turbulent_cf per group, the Reynolds-number part shared (Niskanen eq. 3.81–3.82)
        if top <= 0.9:   # drag_mach.friction_compressibility
            turbulent = rough_factor = 1.0 - 0.1 * m2   # m ** 2: numpy squares it, m * m
        else:
            turbulent, rough_factor = _compressibility(m, m2, top, least)
        cf = 1.0 / (1.50 * np.log(reynolds) - 5.6) ** 2
        low = reynolds < 1e4
        if np.count_nonzero(low):   # the where only where it picks something (a launch's first steps)
            cf = np.where(low, 1.48e-2, cf)
        cf = cf * turbulent
        # max(cf, limit) × area per group (where the limit is NaN, so is cf: both of a NaN Mach), summed in order
        friction_parts, _, lug_parts = self.parts
        terms = [np.maximum(rough * rough_factor, cf) * area for rough, area in friction_parts]
        friction = sum(terms[1:], terms[0]) if terms else 0.0
        out = friction + stag * self.stagnation_area + base * self.base_area if stag is not None else (
            friction + base * self.base_area)
        if self.sections:
            rounded_le = _rounded_le(m, m2, top, least) if self.rounded else 0.0
            wave = _wedge_wave(m, top) if "wedge" in self.sections else 0.0
            out = self._with_edges(out, stag, base, rounded_le, wave)
        if self.bores:
            lug_pressure = 0.7 * (stag + base)
            for bore, (annulus, re_scale, eps, darcy) in zip(self.bores, lug_parts):
                out = out + lug_pressure * annulus
                if bore:   # drag.lug_cd_area: Hagen–Poiseuille below LAMINAR_PIPE, else Swamee–Jain
                    re_d = np.maximum(reynolds * re_scale, 1.0)
                    f = 0.25 / np.log10(eps + 5.74 / re_d ** 0.9) ** 2
                    laminar = re_d < LAMINAR_PIPE
                    if np.count_nonzero(laminar):
                        f = np.where(laminar, 64.0 / re_d, f)
                    out = out + f * darcy
        if len(self.buttons):   # drag.button_cd_area each (OpenRocket RailButtonCalc)
            buttons = 0.0
            for x, height, frontal in self.buttons:
                re_x = np.maximum(reynolds * x / self.length, 1.0)
                delta = 0.37 * x / re_x**0.2
                ratio = np.where(height > delta, (height - 0.5 * delta) / height, height / 2 / delta)
                cd = np.interp(ratio * m, CYLINDER_MACH, CYLINDER_CD) * ratio * ratio
                buttons = buttons + cd * stag * frontal
            out = out + buttons
        nose, bad = self.nose_pressure, None
        if not top <= MACH_LIMIT:   # DragModel.nose_cd (a NaN row among them too: not one of those past it)
            mixed = not least > MACH_LIMIT   # (every row past it: each its own)
            fast = m > MACH_LIMIT if mixed or self.any_unknown_wave else None
            if self.any_unknown_wave:
                bad = fast & self.unknown_wave
            if self.grid is not None:
                grid = self.grid
                if self.nose_steps is not None:   # one nose in every row: its intervals' numbers looked up
                    nose = _nose_looked_up(self.nose_steps, grid, m, top, least)
                else:
                    i = np.minimum(np.searchsorted(grid, m, side="right"), len(grid) - 1)
                    values, cols = self.wave, np.arange(len(m))
                    lo, hi = values[i - 1, cols], values[i, cols]
                    w = (m - grid[i - 1]) / (grid[i] - grid[i - 1])
                    nose = self.nose_pressure + lo + w * (hi - lo)
                if mixed:
                    nose = np.where(fast, nose, self.nose_pressure)
        cd = out / self.reference_area + nose
        return (cd + self.given if self.any_given else cd), bad

    def _with_edges(self, out, stag, base, rounded_le, wave):
        """``out`` plus the fin edges' C_D × area, each edge profile's in order (Niskanen eq. 3.89, 3.92; a double
        wedge's wave drag, ``drag_mach.wedge_wave``)."""
        for section, (le_area, te_area) in zip(self.sections, self.parts[1]):
            if section == "square":
                out = out + (stag * le_area + base * te_area)
            elif section == "rounded":
                out = out + (rounded_le * le_area + base / 2.0 * te_area)
            elif section == "wedge":
                out = out + wave * le_area
            else:                                       # airfoil: no trailing-edge base drag
                out = out + rounded_le * le_area
        return out

    def cd_with(self, m, reynolds, terms: tuple, cf_reynolds):
        """``DragModel.cd_with`` of every row, its operations in its order elementwise (numpy's arithmetic rounds as
        Python's; the bores' log10 and powers Python's, of each distinct value): ``m`` (≤ ``MACH_LIMIT`` where an
        array; a number: any Mach to ``MAX_MACH``), ``reynolds``, the ``terms`` and ``cf_reynolds`` numbers (a drag
        table's grid corner, the same for every row) or arrays over the rows. Rows of a nose of unknown wave drag
        past ``MACH_LIMIT`` are not covered (``DragModel.nose_cd`` raises there)."""
        stag, base, turbulent, rough_factor, rounded_le, wave = terms
        cf = cf_reynolds * turbulent
        friction_parts, _, lug_parts = self.parts
        friction = 0.0
        for rough, area in friction_parts:
            limit = rough * rough_factor
            friction = friction + np.where(limit > cf, limit, cf) * area   # max(cf, limit) × area
        out = friction + stag * self.stagnation_area + base * self.base_area
        out = self._with_edges(out, stag, base, rounded_le, wave)
        if self.bores:
            lug_pressure = 0.7 * (stag + base)
            for bore, (annulus, re_scale, eps, darcy) in zip(self.bores, lug_parts):
                out = out + lug_pressure * annulus
                if bore:
                    out = out + _darcy(np.maximum(reynolds * re_scale, 1.0), eps) * darcy
        if len(self.buttons):
            raise ValueError("DragRows.cd_with covers no rail buttons")
        if np.ndim(m) or m <= MACH_LIMIT or self.grid is None:   # (an array: m ≤ MACH_LIMIT)
            nose = self.nose_pressure
        else:   # DragModel.nose_cd at one Mach: its grid interval the same in every row
            grid = self.grid
            i = min(int(np.searchsorted(grid, m, side="right")), len(grid) - 1)   # bisect_right's
            w = (m - grid[i - 1]) / (grid[i] - grid[i - 1])
            lo, hi = self.wave[i - 1], self.wave[i]
            nose = self.nose_pressure + lo + w * (hi - lo)
        return out / self.reference_area + nose + self.given


def subsonic_terms(m: np.ndarray, reynolds: np.ndarray, rounded_edges: bool) -> tuple:
    """(``drag.mach_terms(m, rounded_edges)``, ``drag.reynolds_cf(reynolds)``) of each row at Mach ``m`` ≤
    ``MACH_LIMIT`` (their subsonic branches), as ``DragModel.cd`` takes them: the arithmetic elementwise, the powers
    (Python's ``**``: libm's pow) and the log libm's of each row (libm.py; a loop of Python floats over the rows
    took a rail phase's lock-step a third of its time)."""
    m2 = m * m
    subsonic = 1.0 - 0.1 * pow_each(m, 2.0)   # friction_compressibility: both factors
    rounded_le = pow_each(1.0 - m2, -0.417) - 1.0 if rounded_edges else 0.0
    # (no wave drag below Mach 0.9: drag_mach.wedge_wave)
    terms = (0.85 * (1.0 + m2 / 4.0 + m2 * m2 / 40.0), 0.12 + 0.13 * m * m, subsonic, subsonic, rounded_le, 0.0)
    # reynolds_cf's two branches
    cf = np.full(len(reynolds), 1.48e-2)
    turbulent = np.flatnonzero(~(reynolds < 1e4))
    if len(turbulent):
        cf[turbulent] = 1.0 / pow_each(1.50 * each_float(math.log, reynolds[turbulent]) - 5.6, 2.0)
    return terms, cf


def _darcy(re_d: np.ndarray, eps: np.ndarray) -> np.ndarray | float:
    """A lug bore's friction factor (``DragModel.cd_with``'s: Hagen–Poiseuille below LAMINAR_PIPE, else
    Swamee–Jain) at bore Reynolds numbers ``re_d`` with roughnesses ``eps``, each row's by math's log10 and Python's
    powers: one number where every row has the same."""
    if re_d.min() == re_d.max() and eps.min() == eps.max():
        re, e = float(re_d[0]), float(eps[0])
        return 64.0 / re if re < LAMINAR_PIPE else 0.25 / math.log10(e + 5.74 / re**0.9) ** 2
    f = 64.0 / re_d
    turbulent = np.flatnonzero(~(re_d < LAMINAR_PIPE))
    if len(turbulent):
        log10 = math.log10
        f[turbulent] = [0.25 / log10(e + 5.74 / re**0.9) ** 2
                        for re, e in zip(re_d[turbulent].tolist(), eps[turbulent].tolist())]
    return f


def _parts(rows: DragRows) -> tuple:
    """The friction groups', fin edges' and lugs' numbers of ``rows`` as tuples of per-row arrays, made once (a
    step's ``cd`` would make each array's views anew, looping over it)."""
    return tuple(tuple(map(tuple, parts)) for parts in (rows.friction, rows.edges, rows.lugs))


def _stagnation(m2, top, least):
    """``drag_mach.stagnation_scalar`` on an array (Niskanen eq. 3.90); ``m2``: m * m, ``top`` and ``least``: the
    greatest and least m."""
    if top <= 1.0:
        return 0.85 * (1.0 + m2 / 4.0 + m2 * m2 / 40.0)
    if least > 1.0:   # every row supersonic (m > 1 is m² > 1)
        return 0.85 * (1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2))
    return np.where(m2 <= 1.0, 0.85 * (1.0 + m2 / 4.0 + m2 * m2 / 40.0),
                    0.85 * (1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2)))


def _nose_steps(rows: DragRows) -> tuple | None:
    """Where every row has the same nose wave and Hoerner nose C_D (a sweep of anything but the nose), the numbers
    of ``DragModel.nose_cd``'s interpolation on each grid interval, indexed by its upper point i: (the grid as
    floats, then per interval the nose C_D + the wave rise at its start, its start's Mach, its width, the rise
    across it), each as ``cd`` works it out per row (the same floats by the same operations); None otherwise."""
    if rows.grid is None or not len(rows.nose_pressure):
        return None
    wave, hoerner = rows.wave, rows.nose_pressure
    if not ((wave == wave[:, :1]).all() and (hoerner == hoerner[0]).all()):
        return None
    column, grid = wave[:, 0], rows.grid
    first = np.array([np.nan])   # (i is at least 1: no interval ends at the grid's first point)
    return (tuple(grid.tolist()),) + tuple(np.concatenate([first, part]) for part in (
        hoerner[0] + column[:-1], grid[:-1], grid[1:] - grid[:-1], column[1:] - column[:-1]))


def _nose_looked_up(steps: tuple, grid: np.ndarray, m, top, least):
    """``DragModel.nose_cd`` of each row by ``_nose_steps``' numbers: its interval i (``bisect_right``'s, at most
    the grid's last) searched for among those from the least Mach's to the greatest's alone (a few: the rows of a
    sweep fly close together) when every Mach is below the grid's last."""
    points, numbers = steps[0], steps[1:]
    if least >= 0.0 and top < points[-1]:   # (not NaN)
        first, last = bisect_right(points, least), bisect_right(points, top)
        i = np.searchsorted(grid[first:last], m, side="right")   # (grid[first - 1] <= least, grid[last] > top)
        numbers = tuple(part[first:] for part in numbers)
    else:
        i = np.minimum(np.searchsorted(grid, m, side="right"), len(grid) - 1)
    start, mach_at, width, rise = numbers
    return start[i] + (m - mach_at[i]) / width[i] * rise[i]


def _compressibility(m, m2, top, least):
    """(``drag_mach.turbulent_compressibility``, ``roughness_compressibility``) on arrays (Niskanen eq. 3.83–3.84);
    ``m2``: m * m, ``top`` and ``least``: the greatest and least m. A branch no row takes is not worked out (a NaN
    least or top: each row's own)."""
    if least >= 1.1:   # every row's the supersonic one (max(m, 1.1) is m, squared m * m)
        return (1.0 + 0.15 * m2) ** -0.58, 1.0 / (1.0 + 0.18 * m2)
    subsonic = 1.0 - 0.1 * np.minimum(m, 0.9) ** 2
    high = np.maximum(m, 1.1) ** 2
    w = (m - 0.9) / 0.2
    lower = (1.0 - w) * subsonic   # (both blends')
    below = None if least > 0.9 else m <= 0.9
    above = None if top < 1.1 else m >= 1.1

    def blend(supersonic):   # drag_mach._blend
        out = lower + w * supersonic
        if above is not None:
            out = np.where(above, supersonic, out)
        return out if below is None else np.where(below, subsonic, out)
    return blend((1.0 + 0.15 * high) ** -0.58), blend(1.0 / (1.0 + 0.18 * high))


def _wedge_wave(m, top):
    """``drag_mach.wedge_wave`` on an array: none to M 0.9, 4/β from 1.1, linear between (its ``_blend``'s
    operations elementwise); every row's 0.0 where none passes 0.9."""
    if top <= 0.9:   # (a NaN top, a row of NaN Mach among them: each row's own below)
        return 0.0
    high = np.maximum(m, 1.1)
    with np.errstate(invalid="ignore"):
        supersonic = 4.0 / np.sqrt(high * high - 1.0)
    w = (m - 0.9) / 0.2
    out = np.where(m >= 1.1, supersonic, (1.0 - w) * 0.0 + w * supersonic)
    return np.where(m <= 0.9, 0.0, out)


def _rounded_le(m, m2, top, least):
    """``drag_mach.rounded_le_cd`` on an array (Niskanen eq. 3.92); ``m2``: m * m, ``top`` and ``least``: the
    greatest and least m (``least`` 0 where ``top`` is at most 0.9). A branch no row takes is not worked out (a
    NaN least or top: each row's own)."""
    if least >= 1.0:   # every row's the supersonic one
        return 1.214 - 0.502 / m2 + 0.1095 / (m2 * m2)
    low = None if least >= 0.9 else (1.0 - m2) ** -0.417 - 1.0
    if top < 0.9:
        return low
    out = 1.0 - 1.785 * (m - 0.9)
    if not top < 1.0:
        out = np.where(m < 1.0, out, 1.214 - 0.502 / m2 + 0.1095 / (m2 * m2))
    return out if low is None else np.where(m < 0.9, low, out)

