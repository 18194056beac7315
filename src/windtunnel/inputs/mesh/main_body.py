"""The rocket's own shells among a mesh's: the largest shell and those touching it, one after another. A part
lying apart from them (a spare centering ring or nose on the print plate) is no part of the body its axis is
found from: 100 mm beside rt_demo, a 20 mm ring tilted the principal axis of the whole mesh 8.9°, and the
tilted rocket was read as an exploded assembly with a fin 26 mm off its body."""
from __future__ import annotations

import numpy as np

TOUCH = 0.02    # of the largest shell's longest extent: bounding boxes this near touch (a glue line, a fin's
                # clearance in an exploded view); rt_demo's fins touch its tube, a part on the plate lies
                # tens of mm off
SPARE = 0.5     # a shell apart at least this long (of the largest's extent) is a second body, not a spare part:
                # two rockets side by side on a plate have no one rocket to take the axis from


def boxes(tris32: np.ndarray, label: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi): each shell's bounding box in the file's coordinates, (shells, 3) each."""
    count = int(label.max()) + 1
    lo, hi = np.full((count, 3), np.inf), np.full((count, 3), -np.inf)
    for i in range(3):
        np.minimum.at(lo[:, i], label, tris32[:, :, i].min(axis=1))
        np.maximum.at(hi[:, i], label, tris32[:, :, i].max(axis=1))
    return lo, hi


def main_shells(tris32: np.ndarray, label: np.ndarray) -> np.ndarray:
    """The shells (indices) of the body: the shell of the longest bounding box, and every shell whose box comes
    within TOUCH of one already taken, until none does; every shell when one apart is a second body (SPARE)."""
    lo, hi = boxes(tris32, label)
    extent = (hi - lo).max(axis=1)
    first = int(extent.argmax())
    near = TOUCH * float(extent[first])
    taken = np.zeros(len(lo), bool)
    taken[first] = True
    new = np.array([first])
    while len(new):   # the shells near those taken last (memory: shells × those, not shells²)
        gap = np.maximum(lo[:, None, :] - hi[None, new, :], lo[None, new, :] - hi[:, None, :]).max(axis=2)
        new = np.flatnonzero(~taken & (gap <= near).any(axis=1))
        taken[new] = True
    if (extent[~taken] >= SPARE * extent[first]).any():
        return np.arange(len(lo))
    return np.flatnonzero(taken)
