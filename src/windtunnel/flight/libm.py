"""libm's plain-float functions of each element of an array, as Python's floats work them out: numpy's own
transcendental loops (its SIMD ``power``, ``log``, ``arccos``) may round otherwise in the last bit, and the
lock-step flights (rigid_phases.py, body.py's ``*Rows``) must give each column its flight's own numbers."""
from __future__ import annotations

import math
from itertools import repeat

import numpy as np


def each_float(fn, x: np.ndarray) -> np.ndarray:
    """``fn`` (a plain-float function: libm's, not numpy's) of each element of the 1-d ``x``, as an array (filled
    straight from the values: no list between)."""
    return np.fromiter(map(fn, x.tolist()), float, len(x))


def pow_each(x: np.ndarray, y: float) -> np.ndarray:
    """libm's pow(v, ``y``) of each element v of the 1-d ``x``, the pow float's ``**`` calls: numpy's ``float_power``
    calls it element by element (``power`` has its own SIMD loops, which round otherwise), four times faster than
    ``math.pow`` of each. Where a result is not finite (an overflow, a negative base: ``math.pow`` raises there, or
    an infinite or NaN base), ``math.pow`` of each, its errors raised as they were."""
    with np.errstate(all="ignore"):
        out = np.float_power(x, y)
    if np.isfinite(out).all():
        return out
    return np.fromiter(map(math.pow, x.tolist(), repeat(y)), float, len(x))
