"""A mesh's measured body profile (x, r) as continuous body segments: tubes, and one nose or transition per
stretch between them, each the named shape that fits it by least squares or else the measured profile as
one tabulated segment."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ... import shapes
from ...model import BodySegment, Structure

FIT_TOLERANCE = 0.005   # of the base radius: the RMS gap a named shape may leave from the measured profile
FIT_WORST = 0.02        # … and the largest gap anywhere along it
NO_MASS = Structure(density=0.0, material="mesh (mass from the volume integrals)")   # parts recognised in a mesh


def _shape_candidates():
    """Every named shape, those with a parameter over a grid of it (OpenRocket's ranges, shapes.PARAMETERS)."""
    for shape in shapes.SHAPES:
        if shape == "power":
            for n in np.arange(0.25, 1.0001, 0.025):
                yield shape, float(n)
        elif shape == "parabolic":
            for k in np.arange(0.0, 1.0001, 0.0625):
                yield shape, float(k)
        elif shape == "haack":
            for c in np.arange(1, 16) / 48.0:        # between von Kármán (C = 0) and LV-Haack (C = 1/3)
                yield shape, float(c)
        elif shape == "ogive":
            for p in np.arange(0.1, 1.0001, 0.1):    # secant ogives up to the tangent ogive (p = 1)
                yield shape, float(p)
        else:
            yield shape, None


@dataclass(frozen=True)
class Fit:
    shape: str
    parameter: float | None
    x0: float
    x1: float
    rms: float      # RMS gap over the fitted stretch / the larger end radius
    worst: float    # largest gap / the larger end radius

    @property
    def good(self) -> bool:
        return self.rms <= FIT_TOLERANCE and self.worst <= FIT_WORST


def fit_shape(x: np.ndarray, r: np.ndarray, starts: np.ndarray, ends: np.ndarray, r_fore: float,
              r_aft: float) -> Fit:
    """The named profile, start and end that fit the measured (x, r) best in the least-squares sense
    (cylinders of r_fore/r_aft outside it). A tangent ogive or a Haack nose meets its body tube so gently
    that where it ends is only found by fitting, hence the search over ends."""
    scale = max(r_fore, r_aft, 1e-300)
    best = Fit("conical", None, float(starts[0]), float(ends[-1]), math.inf, math.inf)
    xs0, xe0 = np.meshgrid(starts, ends, indexing="ij")
    xs0, xe0 = xs0.ravel(), xe0.ravel()
    ok = xe0 > xs0
    xs0, xe0 = xs0[ok], xe0[ok]
    if len(xs0) == 0 or r_fore == r_aft:
        return best
    length = (xe0 - xs0)[:, None]
    local = x[None, :] - xs0[:, None]
    for shape, parameter in _shape_candidates():
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            model = shapes.radius(shape, np.clip(local, 0.0, length), length, r_fore, r_aft, parameter)
        model = np.where(local < 0, r_fore, np.where(local > length, r_aft, model))
        gap = np.abs(model - r[None, :])
        rms = np.sqrt(np.mean(gap**2, axis=1)) / scale
        i = int(np.nanargmin(np.where(np.isfinite(rms), rms, np.inf)))
        if rms[i] < best.rms:
            best = Fit(shape, parameter, float(xs0[i]), float(xe0[i]), float(rms[i]), float(gap[i].max() / scale))
    return best


def _runs(x: np.ndarray, r: np.ndarray, tol: float, min_length: float) -> list[list]:
    """Split the stations into runs [first, last, is_cylinder]: a cylinder's radii stay within ``tol`` of each
    other over at least ``min_length`` (and four stations); the stretches between vary."""
    n = len(r)
    tube = np.zeros(n, np.int64)       # 0: varying, else the number of the tube the station is in
    i = 0
    while i < n:
        j, lo, hi = i, r[i], r[i]
        while j + 1 < n and max(hi, r[j + 1]) - min(lo, r[j + 1]) <= tol:
            j += 1
            lo, hi = min(lo, r[j]), max(hi, r[j])
        if j - i >= 3 and x[j] - x[i] >= min_length and r[i] > 0:
            tube[i:j + 1] = tube.max() + 1
            i = j + 1
        else:
            i += 1
    runs: list[list] = []
    for k in range(n):
        if runs and tube[runs[-1][0]] == tube[k]:
            runs[-1][1] = k
        else:
            runs.append([k, k, bool(tube[k])])
    return runs


def _turns(r: np.ndarray, lo: int, hi: int, tol: float) -> list[int]:
    """Stations in (lo, hi) where the radius turns from rising to falling or back by more than ``tol``
    (a nose's base before a narrower shoulder, say): each monotonic stretch is then fitted on its own."""
    turns, direction, extreme = [], 0, lo
    for i in range(lo + 1, hi + 1):
        if direction >= 0 and r[i] >= r[extreme]:
            extreme = i if direction > 0 or r[i] > r[extreme] + tol else extreme
            direction = 1 if r[i] > r[lo] + tol else direction
        elif direction <= 0 and r[i] <= r[extreme]:
            extreme = i if direction < 0 or r[i] < r[extreme] - tol else extreme
            direction = -1 if r[i] < r[lo] - tol else direction
        elif abs(r[i] - r[extreme]) > tol:
            if lo < extreme < hi:
                turns.append(extreme)
            direction, extreme = -direction, i
    return turns


def _join_tubes(pieces: list[tuple[str, int, int]], r: np.ndarray, tol: float) -> list[tuple[str, int, int]]:
    """Two tubes of the same radius with only a small bump between them (a lug's foot, a seam) are one."""
    out = list(pieces)
    k = 0
    while k + 2 < len(out):
        (ka, a0, a1), (ks, s0, s1), (kb, b0, b1) = out[k:k + 3]
        if ka == kb == "tube" and ks != "tube":
            ra, rb = float(np.median(r[a0:a1 + 1])), float(np.median(r[b0:b1 + 1]))
            if abs(ra - rb) <= tol and float(np.max(np.abs(r[s0:s1 + 1] - ra))) <= 3 * tol:
                out[k:k + 3] = [("tube", a0, b1)]
                continue
        k += 1
    return out


def _tail_step(pieces: list[tuple[str, int, int]], x: np.ndarray, r: np.ndarray, tol: float,
               warnings: list[str]) -> list[tuple[str, int, int]]:
    """A tube at the aft end too short to be a run (fewer than four stations: a motor tube sticking out a few mm
    of a long rocket) after a step down from the last tube: the step and that tube, said, not a boat tail of no
    named shape. Barrowman's CNα of the step (negative) is kept."""
    if len(pieces) < 2 or pieces[-2][0] != "tube" or pieces[-1][0] != "stretch":
        return pieces
    _, lo, hi = pieces[-1]
    tail, before = r[lo + 1:hi + 1], float(np.median(r[pieces[-2][1]:lo + 1]))
    if hi - lo < 2 or float(np.ptp(tail)) > tol or not float(tail.max()) < before - tol:
        return pieces
    step = 0.5 * float(x[lo] + x[lo + 1])
    across = 2 * float(np.median(tail)) * 1000
    warnings.append(f"the tail steps down at x = {step * 1000:.1f} mm to a tube {across:.1f} mm across reaching "
                    f"{(float(x[-1]) - step) * 1000:.1f} mm further aft (a motor tube sticking out?): modelled as a "
                    "step down and that tube")
    return pieces[:-1] + [("step", lo, lo + 1), ("tube", lo + 1, hi)]


def _table(x: np.ndarray, r: np.ndarray, tolerance: float) -> tuple[tuple[float, float], ...]:
    """The measured profile as (x − x[0], r) corners: a Douglas–Peucker simplification within ``tolerance``."""
    if len(x) > 2:
        from shapely.geometry import LineString

        simple = np.asarray(LineString(np.column_stack([x, r])).simplify(tolerance).coords)
        x, r = simple[:, 0], simple[:, 1]
    keep = np.r_[True, np.diff(x) > 0]          # strictly increasing x for interpolation
    x, r = x[keep], r[keep]
    return tuple((float(a - x[0]), float(b)) for a, b in zip(x, r))


def profile_segments(x: np.ndarray, r: np.ndarray, warnings: list[str]) -> tuple[BodySegment, ...]:
    """Body segments following the measured profile from x[0] to x[-1], continuous (no gaps or overlaps).

    Constant-radius runs are tubes; each stretch between them is one nose or transition: the named shape
    that fits it (least squares over the whole stretch, its ends free to move into the neighbouring tubes),
    or, where none fits, the measured profile itself as one tabulated segment. A jump of the radius between
    two stations (a shoulder's face) is its own short step; a stretch is split where it turns from rising to
    falling. ``r[0] == 0``: a pointed nose.
    """
    r_max = float(r.max())
    n = len(x)
    pointed = r[0] == 0.0
    runs = _runs(x, r, 2e-3 * r_max, 0.3 * r_max)
    # Pieces: ("tube", a, b) over stations a..b; ("stretch", lo, hi), monotonic, sharing its end stations
    # with its neighbours; ("step", i, i + 1) between two tubes.
    pieces: list[tuple[str, int, int]] = []
    for a, b, is_flat in runs:
        if is_flat:
            if pieces and pieces[-1][0] == "tube":      # two tubes meeting at a face between two stations
                pieces.append(("step", pieces[-1][2], a))
            pieces.append(("tube", a, b))
            continue
        lo, hi = max(a - 1, 0), min(b + 1, n - 1)
        if lo == hi:
            continue
        cut = lo
        for i in _turns(r, lo, hi, 5e-3 * r_max):
            pieces.append(("stretch", cut, i))
            cut = i
        pieces.append(("stretch", cut, hi))
    pieces = _join_tubes(pieces, r, 2e-3 * r_max)
    pieces = _tail_step(pieces, x, r, 2e-3 * r_max, warnings)
    tube_r = {k: float(np.median(r[a:b + 1])) for k, (kind, a, b) in enumerate(pieces) if kind == "tube"}

    def end_radius(k, station):
        """The radius where piece k meets a neighbour at ``station``: a tube's own, else the measured one."""
        for j in (k - 1, k + 1):
            if j in tube_r and pieces[j][1] <= station <= pieces[j][2]:
                return tube_r[j]
        return float(r[station])

    segments: list[BodySegment] = []
    counts: dict[str, int] = {}

    def name_for(kind):
        counts[kind] = counts.get(kind, 0) + 1
        return kind if counts[kind] == 1 else f"{kind} {counts[kind]}"

    def add(kind, x0, x1, r0, r1, **shape):
        if x1 > x0:
            segments.append(BodySegment(kind, name_for(kind), x0, x1 - x0, r0, r1, structure=NO_MASS, **shape))
        return max(x0, x1)

    cursor = float(x[0])           # where the profile modelled so far ends
    for k, (kind, lo, hi) in enumerate(pieces):
        if kind == "tube":
            nxt = pieces[k + 1] if k + 1 < len(pieces) else None
            end = float(x[-1]) if nxt is None else None
            if end is not None:
                cursor = add("body", cursor, end, tube_r[k], tube_r[k])
            continue                # its aft end is where the next piece starts (fitted or not)
        prev_tube = k - 1 in tube_r
        next_tube = k + 1 in tube_r
        r_fore = 0.0 if (lo == 0 and pointed) else end_radius(k, lo)
        r_aft = end_radius(k, hi)
        seg_kind = "nose" if (lo == 0 and pointed) else "transition"
        fit = None
        if kind == "stretch" and hi - lo >= 2 and r_fore != r_aft:
            reach = max(4, (hi - lo) // 3)
            s_lo = max(pieces[k - 1][1] + 1, lo - reach) if prev_tube else lo
            e_hi = min(pieces[k + 1][2] - 1, hi + reach) if next_tube else hi
            # A sharp junction with a tube lies between its last station and the tube's first (lo, lo + 1 and
            # hi − 1, hi): the ends searched span that strip too, and into the tubes for a tangent one.
            starts = np.linspace(x[s_lo], x[lo + 1], 4 * (lo + 1 - s_lo) + 1) if prev_tube else np.array([x[lo]])
            starts = starts[starts >= cursor]
            if len(starts) == 0:
                starts = np.array([max(cursor, float(x[lo]))])
            ends = np.linspace(x[hi - 1], x[e_hi], 4 * (e_hi - hi + 1) + 1) if next_tube else np.array([x[hi]])
            fit = fit_shape(x[s_lo:e_hi + 1], r[s_lo:e_hi + 1], starts, ends, r_fore, r_aft)
        # a fit that would end where the profile modelled so far already ends (its end searched back into the
        # strip before a tube) leaves no room for itself: the measured profile, which always has
        good = fit is not None and fit.good and fit.x1 > max(fit.x0, cursor)
        x0 = max(fit.x0, cursor) if good else max(float(x[lo]), cursor)
        x1 = fit.x1 if good else float(x[hi])
        if prev_tube:
            cursor = add("body", cursor, x0, r_fore, r_fore)
        x0 = cursor                  # a flat front face or the previous piece's end: no gap
        if good:
            cursor = add(seg_kind, x0, x1, r_fore, r_aft, shape=fit.shape, parameter=fit.parameter)
        elif kind == "step" or hi - lo < 2:
            cursor = add(seg_kind, x0, x1, r_fore, r_aft)
        else:
            px = np.concatenate([[x0], x[lo + 1:hi], [x1]])
            pr = np.concatenate([[r_fore], r[lo + 1:hi], [r_aft]])
            keep = np.r_[True, np.diff(px) > 0]
            if fit is not None and math.isfinite(fit.rms):
                warnings.append(f"{seg_kind}{'' if seg_kind == 'nose' else ' at x = %.1f mm' % (x0 * 1000)}: no named "
                                f"shape fits within {FIT_TOLERANCE:.1%} RMS of the radius (best {_shape_label(fit)}, "
                                f"{fit.rms:.1%} RMS, {fit.worst:.1%} at worst): the measured profile is used as it is")
            cursor = add(seg_kind, x0, x1, r_fore, r_aft, shape="table",
                         table=_table(px[keep], pr[keep], 1e-3 * r_max))
    return tuple(segments)


def _shape_label(fit: Fit) -> str:
    return fit.shape if fit.parameter is None else f"{fit.shape} {fit.parameter:.3g}"
