"""Tube fin sets and pod sets standing in one another's place, as fin_overlap.py finds fin sets that do: a tube of
one set crossing a tube of another (or a pod's body another pod's) where the two overlap along the body is one
part there, not two. The components' sum (Barrowman 1967 eq. 3-106, and the drag and mass built part by part)
would count it twice: a [[tube_fins]] table pasted twice read as twelve 18 mm tubes round a 24 mm body, where six
fit. Sets that stand apart (six tubes rolled 30° from six others of a size that fits between them, pods on either
side) are summed, as OpenRocket sums them.
"""
from __future__ import annotations

import math

import numpy as np

from .fin_overlap import SAME_ROLL, Overlap, overlaps as fin_overlaps
from .model import Pod, TubeFinSet

APART = 1e-4   # m: parts overlapping along the body, or across it, by no more than this only touch (neighbours
#                touching is how tube fins are built: OpenRocket's automatic diameter makes them touch)
SAME = 1e-9    # m: lengths this near are the same (a table given twice)
PLACE = {"tubes": "position, count and roll", "pods": "position, offset, count and roll"}   # what "same place" is


def tube_overlaps(sets: tuple[TubeFinSet, ...] | list[TubeFinSet]) -> list[Overlap]:
    """Each pair of tube fin ``sets`` of which a tube crosses a tube of the other, in order."""
    return _pairs(sets, lambda t: (t.x0, t.x1), lambda t: t.axis_distance, lambda t: t.tube_angles(),
                  lambda t: t.outer_radius, _same_tubes)


def pod_overlaps(pods: tuple[Pod, ...] | list[Pod]) -> list[Overlap]:
    """Each pair of pod sets of which a pod stands in the place of a pod of the other, in order: their bodies
    crossing, or (pods of fins alone, OpenRocket's phantom bodies) on one axis with fins in one another's place."""
    return _pairs(pods, _pod_extent, lambda p: p.radial_offset, lambda p: p.pod_angles(), _pod_radius, _same_pods,
                  _fins_meet)


def _pairs(sets, extent, distance, angles, radius, same, meet=None) -> list[Overlap]:
    out = []
    for j, a in enumerate(sets):
        for i in range(j + 1, len(sets)):
            b = sets[i]
            (a0, a1), (b0, b1) = extent(a), extent(b)
            if not (a0 < b1 - APART and b0 < a1 - APART):
                continue
            crossing = _crossing(distance(a), angles(a), radius(a), distance(b), angles(b), radius(b))
            if meet is not None and radius(a) == radius(b) == 0.0 and meet(a, b):   # fins only, on one axis
                crossing |= _crossing(distance(a), angles(a), APART, distance(b), angles(b), APART)
            shared, back = int(crossing.any(axis=1).sum()), int(crossing.any(axis=0).sum())
            if shared:
                whole = len(angles(a)) == len(angles(b)) == shared == back
                out.append(Overlap(j, i, shared, whole, whole and same(a, b)))
    return out


def _crossing(ra: float, angles_a: np.ndarray, sa: float, rb: float, angles_b: np.ndarray, sb: float) -> np.ndarray:
    """[k of b, j of a]: whether circles of radius ``sb`` and ``sa`` round axes at (``rb``, angle) and (``ra``,
    angle) from the rocket's axis cross by more than ``APART`` (the law of cosines gives the axes' distance)."""
    cos = np.cos(angles_b[:, None] - angles_a[None, :])
    apart = np.sqrt(np.maximum(ra * ra + rb * rb - 2.0 * ra * rb * cos, 0.0))
    return apart < sa + sb - APART


def _roll_same(a: np.ndarray, b: np.ndarray) -> bool:
    gap = np.abs(np.mod(b[:, None] - a[None, :] + math.pi, 2 * math.pi) - math.pi)
    return bool((gap.min(axis=1) < SAME_ROLL).all())


def _close(*pairs) -> bool:
    return all(math.isclose(x, y, abs_tol=SAME) for x, y in pairs)


def _same_tubes(a: TubeFinSet, b: TubeFinSet) -> bool:
    return _roll_same(a.tube_angles(), b.tube_angles()) and _close(
        (a.x0, b.x0), (a.length, b.length), (a.outer_radius, b.outer_radius), (a.inner_radius, b.inner_radius))


def _same_pods(a: Pod, b: Pod) -> bool:
    """The same pods at the same place: offset and roll, each body part's outline and each fin set's."""
    return _roll_same(a.pod_angles(), b.pod_angles()) and _close((a.radial_offset, b.radial_offset)) and \
        len(a.body) == len(b.body) and len(a.fins) == len(b.fins) and \
        all(s.kind == t.kind and s.shape == t.shape and s.table == t.table and s.parameter == t.parameter
            and _close((s.x0, t.x0), (s.length, t.length), (s.r_fore, t.r_fore), (s.r_aft, t.r_aft))
            for s, t in zip(a.body, b.body)) and \
        all(any(o.same for o in fin_overlaps([f, g])) for f, g in zip(a.fins, b.fins))


def _pod_extent(pod: Pod) -> tuple[float, float]:
    """Where a pod lies along the rocket: its body, or (a phantom body) its fins."""
    if pod.body:
        return min(s.x0 for s in pod.body), max(s.x1 for s in pod.body)
    return min((f.x_fore for f in pod.fins), default=0.0), max((f.x_aft for f in pod.fins), default=0.0)


def _pod_radius(pod: Pod) -> float:
    """The pod body's widest radius (its outline's, a nose's base or a tube's), 0 for fins alone."""
    return max((max(s.r_fore, s.r_aft, *(r for _, r in s.table or ())) for s in pod.body), default=0.0)


def _fins_meet(a: Pod, b: Pod) -> bool:
    """Whether a fin set of ``a`` stands in the place of one of ``b``'s, both on one axis (fin_overlap.py)."""
    return any(fin_overlaps([f, g]) for f in a.fins for g in b.fins)


def sentence(sets, overlap: Overlap, label, part: str) -> str:
    """Why the model cannot sum the pair (for ``Rocket.incomplete``), the sets named by ``label(index)`` and their
    members by ``part`` ("tubes", "pods")."""
    first, second = label(overlap.first), label(overlap.second)
    if overlap.same:
        what = f"are the same {part} in the same place ({PLACE[part]}): one set given twice"
    elif overlap.whole:
        what = f"stand in one another's place (each of the {part} of one crosses one of the other's)"
    else:
        count = len(sets[overlap.second].tube_angles() if part == "tubes" else sets[overlap.second].pod_angles())
        what = f"overlap, {overlap.shared} of the {count} {part} of {second} crossing one of {first}"
    return f"{first} and {second} {what}: one part there, which the sum of two sets would count twice"
