"""A separate shell lying off the rocket's axis, running alongside it and reaching ahead of its nose tip: a launch rod
through the lug, a rail or a stand exported with the model. No part of the airframe reaches ahead of the nose tip off
the axis, but the frame's nose tip is the mesh's foremost point: a 3 mm rod 50 mm ahead of the test rocket's tip was
read as its tip, every station, the length and a --cg with it (STABLE 1.85 cal and GO for MARGINAL 0.60), and one
400 mm ahead as a fin standing off the body. Such shells are taken out of the mesh before it is read (``load``:
outline, length, mass) and named with their size and place, whether or not they touch the rocket (a rod may rest in
the lug's bore). One wholly ahead of the tip is a part apart (``classify.detached_ends``)."""
from __future__ import annotations

import math

import numpy as np

from .fins import CLEARANCE
from .main_body import boxes

OFF_AXIS = 0.1    # of the body radius: a shell whose box stays further than this from the axis lies off it (a nose
                  # cone, or half of one split along the axis, reaches it; a rod beside the tube is a radius off)
SLENDER = 5.0     # a rod, a rail or a stand's leg is at least this many times longer than it is wide, and no wider
                  # than the body: a second rocket beside the first (no one axis: classify) is neither


def past_the_tip(label: np.ndarray, t: np.ndarray, radius: float) -> np.ndarray:
    """The shells (indices of ``label``) that lie off the axis and run from further than CLEARANCE ahead of the
    foremost point of the shells on it to behind it, slender (SLENDER) (``t``: the triangles in the rocket frame, m,
    the nose toward −x; ``radius``: the body's). None unless the shell of the largest surface (the body's) is on the
    axis (two rockets side by side have no one axis, and none is the other's rod), or when every shell is."""
    lo, hi = boxes(t, label)
    t64 = t.astype(np.float64)
    area = np.bincount(label, weights=np.linalg.norm(np.cross(t64[:, 1] - t64[:, 0], t64[:, 2] - t64[:, 0]), axis=1))
    across = np.hypot(np.maximum(np.maximum(lo[:, 1], -hi[:, 1]), 0.0),
                      np.maximum(np.maximum(lo[:, 2], -hi[:, 2]), 0.0))   # from the axis to each shell's box
    on = across <= OFF_AXIS * radius
    if not on[int(area.argmax())] or on.all():
        return np.empty(0, np.int64)
    tip = float(lo[on, 0].min())
    width = (hi[:, 1:] - lo[:, 1:]).max(axis=1)
    slender = (width <= 2.0 * radius) & (hi[:, 0] - lo[:, 0] >= SLENDER * width)
    return np.flatnonzero(~on & slender & (lo[:, 0] < tip - CLEARANCE) & (hi[:, 0] > tip))


def named(pieces: np.ndarray, label: np.ndarray, frame, centre: np.ndarray, t: np.ndarray, scale: float,
          unit: str) -> str:
    """For ``Rocket.warnings``: the shells ``pieces`` (file coordinates; ``label``, which of them each triangle is)
    left out, each with its size, where it runs from the nose tip of the rocket ``t`` (rocket frame ``frame``) and
    how far off the axis."""
    p = frame.apply(pieces, centre).astype(np.float64)
    tip, aft = float(t[:, :, 0].min()), float(t[:, :, 0].max())
    shells = np.unique(label)
    said = []
    for s in shells[:3]:
        q = p[label == s].reshape(-1, 3)
        lo, hi = q.min(axis=0), q.max(axis=0)
        fore, rear = (lo[0] - tip) / scale, (hi[0] - tip) / scale
        end = (f"{(hi[0] - aft) / scale:.4g} {unit} behind the aft end" if hi[0] > aft
               else f"{rear:.4g} {unit} from the nose tip")
        across = max(hi[1] - lo[1], hi[2] - lo[2]) / scale
        off = math.hypot(0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])) / scale
        said.append(f"{across:.3g} {unit} across and {rear - fore:.4g} {unit} long, from {-fore:.4g} {unit} ahead of "
                    f"the nose tip to {end}, {off:.3g} {unit} off the axis")
    n = len(shells)
    who = "a separate part off the axis runs" if n == 1 else f"{n} separate parts off the axis run"
    it = "it" if n == 1 else "them"
    return (f"{who} past the nose tip ({'; '.join(said)}): a launch rod, rail or stand exported with the model? No "
            f"part of the airframe reaches ahead of its nose tip off the axis: {it} {'is' if n == 1 else 'are'} left "
            f"out of the rocket (its outline, length, stations and mass, from its own nose tip); remove {it} from "
            "the export")
