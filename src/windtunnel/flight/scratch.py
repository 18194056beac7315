"""Scratch arrays a sweep chunk's lock-step flights fill and the next chunk fills again: the climbs' samples
(lockstep.py) and the recovery flights' (landings.py), some 130 MB for a chunk of 1,000 supersonic.toml variants.

Made afresh for each chunk, every page of them is faulted in again (and zeroed by the kernel), and on a virtual
machine the host may back a fresh huge page only when first touched: measured on this project's 2-core
Firecracker VM, 5–10 ms a 2 MB page, up to 0.7 ms of a supersonic.toml variant's 1.5–2.4 (the chunk's varying
cost). Kept from one chunk to the next, they are written over in pages already in place. One is reused only
while nothing else holds it or a view of it (the chunk before's climbs and flights gone with its vehicles), else
made afresh, as before: nothing a caller keeps of a chunk is ever written over. One array per use is held, the
largest asked so far.
"""
from __future__ import annotations

import math
import sys

import numpy as np

_held: dict[str, np.ndarray] = {}


def room(use: str, shape: tuple[int, ...]) -> np.ndarray:
    """An uninitialised float array of ``shape`` (as ``np.empty``'s) for ``use``: the one held for it when nothing
    else refers to it and it is large enough, else a new one, held for the next."""
    size = math.prod(shape)
    held = _held.get(use)
    # (referred to by the dict, ``held`` and getrefcount's argument alone: no view of it is left anywhere)
    if held is None or held.size < size or sys.getrefcount(held) > 3:
        held = _held[use] = np.empty(size)
    return held[:size].reshape(shape)
