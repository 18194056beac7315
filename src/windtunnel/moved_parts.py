"""Parts whose CG an .ork override moved past their own ends, brought back within them for a design file.

OpenRocket's CG override covering a component's subcomponents gives the whole subtree that CG; the .ork reader
shifts the parts' CGs to match (inputs/ork/overrides._retarget), which may put one past its own ends (a fin set's
CG behind the tail). A design file refuses a part's CG outside it (inputs/design/table.py ``_cg_within``, a [[mass]]
behind the aft end), so the writer places the parts of each override anew, each within its own ends, with the
same masses and the same first moment: the rocket's mass and CG, hence its margins, are unchanged.
"""
from __future__ import annotations

from dataclasses import replace

from .errors import InputError
from .model import Rocket

TOLERANCE = 1e-9   # m: the design reader's own (``_cg_within``)


def _fin_extent(fins) -> tuple[float, float]:
    """A fin set's CG bounds as the design reader sets them: its planform's fore and aft x (a swept tip's too)."""
    xs = [x for x, _ in fins.planform]
    return fins.x_root_le + min(xs), fins.x_root_le + max(xs)


def _slots(rocket: Rocket):
    """(list name, index, pod index or None, part, mass, CG, fore, aft) of every part with a CG it was given."""
    lo, hi = rocket.body[0].x0, rocket.body[-1].x1
    for name, items, extent in (("body", rocket.body, lambda s: (s.x0, s.x1)), ("fins", rocket.fins, _fin_extent),
                                ("tube_fins", rocket.tube_fins, lambda t: (t.x0, t.x0 + t.length)),
                                ("lugs", rocket.lugs, lambda g: (g.x, g.x + g.length))):
        for i, part in enumerate(items):
            st = part.structure
            if st.cg is not None and st.mass:
                yield (name, i, None, part, st.mass, st.cg, *extent(part))
    for k, pod in enumerate(rocket.pods):   # each pod's part, weighed as all the pods' (mass.pod_parts)
        for i, part in enumerate(pod.body + pod.fins):
            st = part.structure
            if st.cg is not None and st.mass:
                bounds = (part.x0, part.x1) if i < len(pod.body) else _fin_extent(part)
                yield ("pod", i, k, part, st.mass * pod.count, st.cg, *bounds)
    for i, m in enumerate(rocket.masses):   # (one not moved is held to the rocket's length by the reader itself)
        if m.mass > 0 and m.moved:
            yield ("masses", i, None, m, m.mass, m.x, lo, hi)


def _mover(part) -> str:
    """The override a part's CG is from; a part with its own CG (none moved it) is a group of its own."""
    from .model import moved_by
    return moved_by(part) or f"\0{id(part)}"


def within(rocket: Rocket, file: str) -> Rocket:
    """``rocket`` with each override's moved parts (``model.moved_by``) placed within their own ends: clamped
    there, the first moment they lose shared out among the group's parts by the room each has left (so none
    passes an end); the same masses, and the same mass × CG for the group, so the same rocket's CG. A group whose
    CG cannot be had so (an override CG behind its parts), or a part's own CG outside it, is refused."""
    groups: dict[str, list] = {}
    for slot in _slots(rocket):
        groups.setdefault(_mover(slot[3]), []).append(slot)
    new: dict[tuple, float] = {}
    inertia: dict[int, float] = {}   # [[mass]] index → its own pitch inertia, kg·m²
    for key, slots in groups.items():
        if all(fore - TOLERANCE <= x <= aft + TOLERANCE for *_, x, fore, aft in slots):
            continue
        slots = [_roomy(rocket, s) for s in slots]
        placed = [min(max(x, fore), aft) for *_, x, fore, aft in slots]
        lost = sum(s[4] * (s[5] - c) for s, c in zip(slots, placed))   # kg·m the clamping took
        room = [s[4] * ((s[7] - c) if lost > 0 else (c - s[6])) for s, c in zip(slots, placed)]
        if sum(room) < abs(lost) * (1 - 1e-9):
            raise _unwritable(file, key, slots)
        share = lost / sum(room) if sum(room) > 0 else 0.0   # signed: aft (+) or forward (−), by each one's room
        for s, c, r in zip(slots, placed, room):
            new[s[:3]] = c + share * r / s[4]
        # The same first moment, so the pitch inertia about any point differs by Σ m (x² − x'²) (parallel axes):
        # given to the group's heaviest [[mass]], whose own inertia a design file holds, where it can take it
        gained = sum(s[4] * (s[5] ** 2 - new[s[:3]] ** 2) for s in slots)
        items = [s for s in slots if s[0] == "masses"]
        if items:
            heaviest = max(items, key=lambda s: s[4])
            inertia[heaviest[1]] = max(heaviest[3].inertia + gained, 0.0)
    if not new:
        return rocket
    return _placed(rocket, new, inertia)


def _roomy(rocket: Rocket, slot: tuple) -> tuple:
    """A [[mass]]'s or a body part's slot with its bounds drawn in to where the design reader finds room for its
    mass (plausibility._crammed: ballast_room.most_ballast at least its mass, inside the rocket for a [[mass]],
    within its own outline for a part's cg): clamped onto an end, where nothing can be centred, the exported design
    read NO-GO, a booster's 29.7 g ring on the rocket's aft face and the simple rocket's nose at its own aft end
    "no room for it". Other parts' slots, and one with no room even at its middle, as they are."""
    if slot[0] not in ("masses", "body"):
        return slot
    from .ballast_room import STATIONS, most_ballast
    mass, fore, aft = slot[4], slot[6], slot[7]
    parts, pods, inner = (rocket.body, rocket.pods, True) if slot[0] == "masses" else ((slot[3],), (), False)

    def fits(x: float) -> bool:
        return most_ballast(parts, x, fore, aft, inner, pods) >= mass
    mid = 0.5 * (fore + aft)
    if not fits(mid):
        return slot
    step = 2.0 * (aft - fore) / (STATIONS - 1)   # two of the room's stations: the design's own differ a little

    def edge(out: float) -> float:   # bisected between ``out``, an end, and the middle, which has room
        inner_x = mid
        if fits(out):
            return out
        for _ in range(40):   # (to 1e-12 of the span)
            half = 0.5 * (out + inner_x)
            out, inner_x = (out, half) if fits(half) else (half, inner_x)
        inward = inner_x + step if inner_x < mid else inner_x - step
        return inward if min(inner_x, mid) <= inward <= max(inner_x, mid) and fits(inward) else inner_x
    return (*slot[:6], edge(fore), edge(aft))


def _unwritable(file: str, key: str, slots: list) -> InputError:
    """The refusal of a group no placing within its parts' ends gives its CG (``within``)."""
    worst = max(slots, key=lambda s: max(s[6] - s[5], s[5] - s[7]))
    whose = "the rocket's" if worst[0] == "masses" else "its"   # a [[mass]] is held within the rocket
    at = f"{1000 * worst[5]:.1f} mm from the nose tip, past {whose} ends ({1000 * worst[6]:.1f}–" \
         f"{1000 * worst[7]:.1f} mm)"
    if key.startswith("\0"):   # a part's own override
        return InputError(file, worst[3].name, f"its CG override puts its CG {at}: a design file holds a part's CG "
                                               "within it; analyse the .ork")
    return InputError(file, key, f"its CG override covering its subcomponents puts theirs where no placing of them "
                                 f"within their own ends gives it ('{worst[3].name}' at {at}): a design file cannot "
                                 "hold it; analyse the .ork")


def _placed(rocket: Rocket, new: dict, inertia: dict) -> Rocket:
    """``rocket`` with the CGs of ``new`` ((list, index, pod) → CG) and the masses' inertias of ``inertia`` in
    place."""
    def cg(part, key):
        if key not in new:
            return part
        return replace(part, structure=replace(part.structure, cg=new[key]))
    lists = {name: tuple(cg(p, (name, i, None)) for i, p in enumerate(getattr(rocket, name)))
             for name in ("body", "fins", "tube_fins", "lugs")}
    masses = tuple(replace(m, x=new[("masses", i, None)], inertia=inertia.get(i, m.inertia))
                   if ("masses", i, None) in new else m for i, m in enumerate(rocket.masses))
    pods = []
    for k, pod in enumerate(rocket.pods):
        parts = [cg(p, ("pod", i, k)) for i, p in enumerate(pod.body + pod.fins)]
        pods.append(replace(pod, body=tuple(parts[:len(pod.body)]), fins=tuple(parts[len(pod.body):])))
    return replace(rocket, masses=masses, pods=tuple(pods), **lists)
