"""``lateral_area`` of a sweep chunk's rockets worked out together, each kept on its rocket for ``lateral_area``.

Rockets of plate fins alike in structure (the same fin sets: counts, rolls and outline point counts) are a
group: their roll searches run side by side (``roll_search.searching``), each round's shadows at every rocket's
rolls worked out as arrays with a leading rocket axis, then the exact outline's moments at the rolls found.
Every number is worked out as ``lateral.shadow_centroids`` and ``lateral.plate_moments`` work it out for one
rocket, the same operations in the same order (sums over the same contiguous last axis; maxima and minima, which
do not round, in any order), so each result is the one-rocket one to the last bit; where a fin's interval
starts off the body (a slice off the root: a tip past the root's trailing edge; a body narrower than the fins'
root) the union of the intervals there is worked out as the one-rocket code works it out, at those points only.
Groups of fewer rockets alike than ``SMALLEST_GROUP`` are left to ``lateral_area`` to work out rocket by rocket.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .. import geometry
from . import lateral, roll_search

SMALLEST_GROUP = 8     # fewer rockets alike are worked out one by one
BLOCK = 30_000         # elements of a block of the shadows' (rockets, rolls, stations) arrays: in cache


def fill(rockets) -> None:
    """Keep ``lateral.lateral_area`` on each of ``rockets`` (None: a variant that failed) that a group covers.
    Rockets alike in value (a staged sweep's spent stage that the varied field leaves alone: the same in every
    variant) have it worked out once, by their first, alone."""
    alike: dict[tuple, dict] = {}   # value → {id: rocket} of the distinct rockets of that value
    seen: dict[int, int] = {}       # id → how many times given (a spent stage: once a variant, the same object)
    for rocket in rockets:
        if id(rocket) in seen:
            seen[id(rocket)] += 1
        elif _coverable(rocket):
            seen[id(rocket)] = 1
            alike.setdefault(_value(rocket), {})[id(rocket)] = rocket
    groups: dict[tuple, list] = {}
    for same in alike.values():
        same = list(same.values())
        if len(same) > 1 or seen[id(same[0])] > 1:
            _share(same)
        else:
            groups.setdefault(structure(same[0]), []).append(same[0])
    for members in groups.values():
        if len(members) >= SMALLEST_GROUP:
            for rocket, found in zip(members, _lateral_areas(members)):
                if found is not None:
                    rocket.kept[lateral.KEPT] = found


def _coverable(rocket) -> bool:
    return (rocket is not None and isinstance(getattr(rocket, "kept", None), dict)
            and lateral.KEPT not in rocket.kept and lateral.plates_only(rocket) and bool(rocket.fins))


def _value(rocket) -> tuple:
    """What a plate-finned rocket's lateral area is worked out of: its body and its fin sets, by value."""
    return rocket.body, tuple((f.count, f.roll, f.offsets, f.planform, f.x_root_le, f.thickness, f.body_radius)
                              for f in rocket.fins)


def _share(same: list) -> None:
    """Keep on each of ``same`` (rockets of one ``_value``) the lateral area of the first, worked out alone."""
    found = lateral.lateral_area(same[0])
    for rocket in same[1:]:
        rocket.kept[lateral.KEPT] = dataclasses.replace(found, rocket=rocket)


def structure(rocket) -> tuple:
    """What the rockets of a group share: their fin sets' counts, first fins' rolls (and the others' offsets from
    them) and outline point counts (so one roll grid and one layout of every array)."""
    return tuple((f.count, f.roll, f.offsets, len(f.points)) for f in rocket.fins)


def _identity(body: tuple) -> tuple:
    """A body told by its segments' identity (a sweep's variants share them: kept by value) within one chunk."""
    return tuple(map(id, body))


class _Group:
    """Rockets alike, their fin sets as arrays over the rockets (points (n, P, 2); root LE, body radius and
    thickness (n,); span angles (N,), the same for all)."""

    def __init__(self, members):
        self.members = members
        self.fin_sets = fin_sets = list(zip(*(m.fins for m in members)))
        self.points = [np.stack([f.points for f in fs]) for fs in fin_sets]
        self.x_root_le = [np.array([f.x_root_le for f in fs]) for fs in fin_sets]
        self.body_radius = [np.array([f.body_radius for f in fs]) for fs in fin_sets]
        self.half_thickness = [0.5 * np.array([f.thickness for f in fs]) for fs in fin_sets]
        self.angles = [fs[0].fin_angles() for fs in fin_sets]

    def roll_terms(self, s: int, rows: np.ndarray, rolls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``lateral._roll_terms`` of set ``s`` of rockets ``rows`` at their ``rolls`` (m, R): (m, R, N) each."""
        psi = self.angles[s][None, None, :] + rolls[:, :, None]
        return np.cos(psi), self.half_thickness[s][rows, None, None] * np.abs(np.sin(psi))

    def slices(self, s: int, rows: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Set ``s``'s fin slices (y from its root) of rockets ``rows`` at their stations ``x`` (m, L): (m, L, k)."""
        return geometry.slice_intervals_rows(self.points[s][rows], x - self.x_root_le[s][rows, None], axis=0)


def _lateral_areas(members) -> list:
    """``lateral_area`` of each of ``members`` (rockets alike), None where it is left to be worked out alone."""
    group = _Group(members)
    shadows = _Shadows(group)
    rolls = _settable(group, shadows, *_search(group, shadows))
    moments = _moments(group, rolls)
    return [None if m is None else lateral.LateralArea(centroid=float(m[1]), area=float(m[0]), roll_angle=roll,
                                                        rocket=rocket)
            for rocket, roll, m in zip(members, rolls, moments)]


def _settable(group: _Group, shadows: "_Shadows", found: list, first: tuple) -> list:
    """``lateral.settable_roll`` of each rocket's roll ``found`` (None: not found), the centroids at every rocket's
    candidates worked out together; ``first``: the search's first round's (rolls, centroids) of every rocket, whose
    centroids at the very rolls asked are taken as they are (the same numbers: each (rocket, roll)'s is worked
    out alone, whatever else is worked out with it)."""
    rows = [i for i, roll in enumerate(found) if roll is not None and roll != 0.0]
    if not rows:
        return found
    asked = {i: np.array([found[i], *lateral.settable_candidates(group.members[i])]) for i in rows}
    rolls, centroids = first[0][rows], first[1][rows]
    match = rolls[:, :, None] == np.array([asked[i] for i in rows])[:, None, :]   # (rows, first rolls, asked)
    taken = centroids[np.arange(len(rows))[:, None], match.argmax(axis=1)]
    values = {i: taken[k] for k, i in enumerate(rows) if match[k].any(axis=0).all()}
    left = [i for i in rows if i not in values]
    values.update(zip(left, shadows.at(left, [asked[i] for i in left]) if left else ()))
    out = list(found)
    for i in rows:
        out[i] = lateral.settable_roll(group.members[i], found[i], lambda at, i=i: values[i])
    return out


class _Shadows:
    """``lateral.shadow_centroids`` of a group's rockets: their strips and fin slices once, the centroids at any
    rolls of theirs (``at``)."""

    def __init__(self, group: _Group):
        self.group = group
        # a sweep's variants share their body (one object) and often their finned region: each worked out once
        strips, sides, keys = {}, {}, []
        for m in group.members:
            keys.append((_identity(m.body), min(f.x_fore for f in m.fins), max(f.x_aft for f in m.fins)))
            if keys[-1] not in strips:
                strips[keys[-1]] = lateral.shadow_strips(m.body, *keys[-1][1:])
            if keys[-1][0] not in sides:
                sides[keys[-1][0]] = lateral.body_side_area(m)
        n = len(group.members)
        if len(strips) == 1:   # one set of strips: rows of one array (read-only views)
            x, r, dx = next(iter(strips.values()))
            self.x, self.r, self.dx = np.broadcast_to(x, (n, len(x))), np.broadcast_to(r, (n, len(r))), np.full(n, dx)
        else:
            each = [strips[k] for k in keys]
            self.x, self.r = np.stack([s[0] for s in each]), np.stack([s[1] for s in each])
            self.dx = np.array([s[2] for s in each])
        body = np.array([sides[key[0]] for key in keys])
        self.body_area, self.body_moment = body[:, 0], body[:, 1]
        every = np.arange(len(group.members))
        self.slices = [group.slices(s, every, self.x) for s in range(len(group.points))]
        self.slots = _own_slots(self.slices)
        # Where a slice starts off the fins' root or the body is narrower than their root, shadow_centroids
        # tests for intervals detached from the body (elsewhere none is: lo ≤ r_b·|cos ψ| ≤ r, hi ≥ −r)
        self.tested = np.zeros(self.r.shape, dtype=bool)
        for (starts, _), radius in zip(self.slices, group.body_radius):
            self.tested |= (~np.isnan(starts) & ((starts != 0) | (self.r[..., None] < radius[:, None, None]))).any(
                axis=-1)

    def at(self, rows: list[int], rolls: list[np.ndarray]) -> list[np.ndarray]:
        """The centroids of rockets ``rows`` at their ``rolls`` each (as many as each asks: the shorter lists
        padded with their last roll, whose centroid is that roll's again)."""
        most = max(len(r) for r in rolls)
        if most == 0:
            return [np.zeros(0) for _ in rows]
        padded = np.array([np.concatenate([r, np.full(most - len(r), r[-1] if len(r) else 0.0)]) for r in rolls])
        return [c[:len(r)] for c, r in zip(self.at_rows(np.asarray(rows), padded), rolls)]

    def at_rows(self, rows: np.ndarray, rolls: np.ndarray) -> np.ndarray:
        """The centroids of rockets ``rows`` (m,) at their ``rolls`` (m, R), block by block: (m, R)."""
        step = max(BLOCK // (rolls.shape[1] * self.x.shape[1]), 1)
        terms = [_SetTerms(self.group, s, rows, rolls, *slices) for s, slices in enumerate(self.slices)]
        united = self._unions(rows, terms)
        return np.concatenate([self._centroids(rows[i:i + step], rolls.shape, [t.rows(i, i + step) for t in terms],
                                               None if united is None else (united[0], united[1][i:i + step],
                                                                            united[2][i:i + step]))
                               for i in range(0, len(rows), step)])

    def _centroids(self, rows: np.ndarray, shape: tuple, terms: list, united: tuple) -> np.ndarray:
        """``shadow_centroids``' centroids of rockets ``rows`` at their rolls (``shape``: (m, R)): (m, R), of each
        fin set's ``terms`` (``_SetTerms.rows``' of these rows) and the unions' widths ``united`` (``_unions``' of
        these rows, or None).

        A fin's slice [y0, y1] seen from the side spans ((r_b + y0)·c, (r_b + y1)·c) ± h: its top is the greater
        of (r_b + y1)·c + h and (r_b + y0)·c + h, which are what the scalar's ``max(z0, z1) + h`` rounds to
        (rounding keeps order), its bottom likewise; so the body's side is widened by each fin's two ends in
        turn, for a slice from the root (y0 = 0) the root's once per roll. Where an interval starts off the body
        the union's width is put in (``_unions``). The bottom is kept as its depth below the axis, ``under`` =
        −bottom (the greatest of −(z − h) = h − z, exactly: rounding is symmetric), so the scalar's (−r) − bottom
        is under − r to the bit and the body's edge is never copied out as −r."""
        shape = (len(rows), shape[1], self.r.shape[-1])
        side = self.r[rows][:, None, :]   # the body's edge (m, 1, stations), the same at every roll
        top, under, spare, end = np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape)
        widened = [False, False]   # whether top, under hold a greatest yet (else the body's edge is theirs)

        def widen(which: int, out: np.ndarray, by: np.ndarray, span=slice(None)) -> None:   # out = fmax(out, by)
            if span != every and not widened[which]:   # (at some stations: the edge's elsewhere)
                out[...] = side
                widened[which] = True
            np.fmax(out[..., span] if widened[which] else side, by, out=out[..., span])
            widened[which] = True

        def widen_at(which: int, out: np.ndarray, at: np.ndarray, by, span) -> None:   # at (rocket, roll)s ``at``
            if not widened[which]:
                out[...] = side
                widened[which] = True
            out[at[0], at[1], span] = np.fmax(out[at[0], at[1], span], by)
        every = slice(None)
        for c, h, root_top, root_under, slots in terms:
            for fins, root_needed, cut in slots:
                for reach, ups, downs, i, (up_all, up_any, down_all, down_any), span in fins:
                    whole = up_all or down_all
                    if whole:   # (r_b + y)·c, an outer product
                        if span == every:
                            np.einsum("mr,mx->mrx", c[:, :, i], reach, out=end)
                        else:
                            np.multiply(c[:, :, i, None], reach[:, None, :], out=end[..., span])
                    ends, extra_h = end[..., span], spare[..., span]
                    if up_all:
                        widen(0, top, np.add(ends, h[:, :, i, None], out=extra_h), span)
                    elif up_any:   # at the rolls where it may be the greatest: the same products, fewer
                        at = np.nonzero(ups[:, :, i])
                        ends_at = ends[at] if whole else c[:, :, i][at][:, None] * reach[at[0]]
                        widen_at(0, top, at, ends_at + h[:, :, i][at][:, None], span)
                    if down_all:
                        widen(1, under, np.subtract(h[:, :, i, None], ends, out=extra_h), span)
                    elif down_any:
                        at = np.nonzero(downs[:, :, i])
                        ends_at = ends[at] if whole else c[:, :, i][at][:, None] * reach[at[0]]
                        widen_at(1, under, at, h[:, :, i][at][:, None] - ends_at, span)
                if not root_needed:
                    continue   # every roll's root term is a fin's taken in, whose outer end is past it
                if cut is None:   # a slice at every station
                    widen(0, top, root_top[..., None])
                    widen(1, under, root_under[..., None])
                else:
                    widen(0, top, np.where(cut, root_top[..., None], np.nan))
                    widen(1, under, np.where(cut, root_under[..., None], np.nan))
        for which, out in enumerate((top, under)):
            if not widened[which]:
                out[...] = side
        extra = np.add(np.subtract(top, side, out=top), np.subtract(under, side, out=under), out=top)
        if united is not None:
            at, found, width = united
            extra[:, :, at] = np.where(found, width, extra[:, :, at])
        dx = self.dx[rows, None]
        area = self.body_area[rows, None] + extra.sum(axis=-1) * dx
        return (self.body_moment[rows, None] + np.multiply(extra, self.x[rows][:, None, :], out=under).sum(
            axis=-1) * dx) / area

    def _unions(self, rows: np.ndarray, terms: list) -> tuple | None:
        """``shadow_centroids``' union of rockets ``rows`` at the rolls of their ``terms`` (``_SetTerms``): where
        an interval beyond the body starts off it (at the stations ``tested``), the fins' added width is their
        union's with the body, less it (``lateral.union_width`` of every fin's interval, set by set, fin by fin,
        slot by slot). Worked out for many rockets at a time (few, larger array operations): each point's.
        (the stations tested, where the union stands (m, R, those stations), its width there), or None."""
        at = np.flatnonzero(self.tested[rows].any(axis=0))
        if not len(at):
            return None
        rolls = terms[0].c.shape[1]
        each = sum(t.c.shape[-1] * starts.shape[-1] for t, (starts, _) in zip(terms, self.slices))   # intervals
        step = max(BLOCK // (rolls * len(at) * each), 1)   # in cache
        found, width = np.zeros((len(rows), rolls, len(at)), dtype=bool), np.empty((len(rows), rolls, len(at)))
        for a in range(0, len(rows), step):
            sub = rows[a:a + step]
            r = self.r[sub][:, at]
            side = r[:, None, :]   # (m, 1, S) against the intervals (N, k, m, R, S)
            detached, intervals = found[a:a + step], []
            for s, (starts, ends) in enumerate(self.slices):
                c, h = (t[a:a + step].transpose(2, 0, 1)[:, None, :, :, None] for t in (terms[s].c, terms[s].h))
                y0, y1 = (y[sub][:, at].transpose(2, 0, 1)[None, :, :, None, :] for y in (starts, ends))
                lo, hi = lateral.projected(self.group.body_radius[s][sub, None, None], y0, y1, c, h)
                detached |= ((lo > side) | (hi < -side)).any(axis=(0, 1))
                intervals.append((lo, hi))
            if detached.mean() > 0.5:   # most points: the union at every one (no gathering), kept where it stands
                m = np.repeat(np.arange(len(sub)), rolls * len(at))
                width[a:a + step] = _united(np.broadcast_to(side, detached.shape).reshape(-1), [tuple(
                    end.reshape(end.shape[:2] + (-1,)) for end in ends) for ends in intervals], self.slots[sub],
                    m).reshape(detached.shape)
                continue
            flat = np.flatnonzero(detached)
            m, roll = np.divmod(flat, rolls * len(at))   # (np.unravel_index's, cheaper)
            roll, j = np.divmod(roll, len(at))
            width[a:a + step][m, roll, j] = _united(r[m, j], [tuple(np.take(end.reshape(end.shape[:2] + (-1,)),
                                                                            flat, axis=2) for end in ends)
                                                              for ends in intervals], self.slots[sub], m)
        if at[-1] - at[0] == len(at) - 1:   # a run of stations: a view of the arrays' (no copy)
            at = slice(at[0], at[-1] + 1)
        return at, found, width


class _SetTerms:
    """One fin set's terms of ``_Shadows._centroids`` for rockets ``rows`` at their ``rolls``, worked out for them
    all at once (a block takes its rows'): ``roll_terms``' c and h (m, R, N), the greatest of the roots' tops and
    depths (m, R), and for each of the set's slots (``starts``, ``ends`` (n, stations, k), the slices' ends) its
    reaches r_b + y (m, stations): its outer ends', and where a slice starts off the root its inner ends', over
    the stations from the first such to the last (elsewhere the root's terms stand for them), each with the fins'
    ends needed there (up, down: (m, R, N) each; which fins may be the greatest top or depth at a roll,
    ``_not_below``); whether the root's terms can be left out, and where they are needed."""

    def __init__(self, group: _Group, s: int, rows: np.ndarray, rolls: np.ndarray, starts: np.ndarray,
                 ends: np.ndarray):
        c, h = group.roll_terms(s, rows, rolls)
        radius = group.body_radius[s][rows]
        root = radius[:, None, None] * c
        root_ups, root_downs = root + h, root - h
        self.c, self.h = c, h
        self.root_top, self.root_under = np.fmax.reduce(root_ups, axis=-1), -np.fmin.reduce(root_downs, axis=-1)
        self.slots = []
        every = slice(None)
        for k in range(ends.shape[-1]):
            reach = radius[:, None] + ends[rows, :, k]
            inner = starts[rows, :, k]
            cut = ~np.isnan(reach)
            ends_terms = _reach_terms(reach, c, h, every)
            reaches, root_cut = [ends_terms], cut
            off = np.flatnonzero((cut & (inner != 0)).any(axis=0))
            if len(off):   # slices off the root: their inner ends' terms over the stations from the first to the last
                # (elsewhere the inner end is the root's, r_b + 0 = r_b: the root's terms stand for it)
                span = slice(off[0], off[-1] + 1)
                reaches.append(_reach_terms(radius[:, None] + inner[:, span], c, h, span))
                root_cut = cut.copy()
                root_cut[:, span] = False
            ups, downs = ends_terms[1], ends_terms[2]
            # A root's terms widen nothing where the greatest is a fin's taken in whose end lies past it: c ≥ 0
            # (up; c ≤ 0 down) and a reach no less than the root's radius
            past = ~(reach < radius[:, None]).any(axis=1) & _past_root(root_ups, self.root_top, (c >= 0) & ups) \
                & _past_root(-root_downs, self.root_under, (c <= 0) & downs)
            past |= ~root_cut.any(axis=1)   # (no station of the root's)
            self.slots.append((reaches, past.tolist(), root_cut, root_cut.all(axis=1).tolist()))

    def rows(self, a: int, b: int) -> tuple:
        """(c, h, root top, root depth, slots) of rows ``a``…``b``: each slot ([(reach, up, down, fin, (up at every
        roll, up at some, down at every, at some)) of each fin taken in at each of its reaches], whether the
        roots' terms are needed, where a slice is (None: at every station))."""
        slots = []
        for reaches, past, cut, cut_all in self.slots:
            slots.append(([(reach[a:b], ups[a:b], downs[a:b], i,
                            (all(up_all[a:b]), any(up_any[a:b]), all(down_all[a:b]), any(down_any[a:b])), span)
                           for reach, ups, downs, fins, span in reaches
                           for i, up_all, up_any, down_all, down_any in fins],
                          not all(past[a:b]), None if all(cut_all[a:b]) else cut[a:b, None, :]))
        return self.c[a:b], self.h[a:b], self.root_top[a:b], self.root_under[a:b], slots


def _reach_terms(reach: np.ndarray, c: np.ndarray, h: np.ndarray, span: slice) -> tuple:
    """``_SetTerms``' of one reach (m, stations: those of ``span``): (it, up, down, the fins taken in, each with
    whether it is up at every roll and at some, down at every roll and at some, per row as lists; ``span``)."""
    # Over the rocket's reaches [ρ_lo, ρ_hi] each fin's end is a line in ρ (up: ρ·c + h; down: h − ρ·c)
    lo, hi = np.fmin.reduce(reach, axis=1)[:, None, None], np.fmax.reduce(reach, axis=1)[:, None, None]
    ups, downs = (_not_below(slope * lo + h, slope * hi + h, 1e-9 * hi, (slope > 0).any(axis=(0, 1)))
                  for slope in (c, -c))
    fins = [(i, ups[:, :, i].all(axis=1).tolist(), ups[:, :, i].any(axis=1).tolist(),
             downs[:, :, i].all(axis=1).tolist(), downs[:, :, i].any(axis=1).tolist())
            for i in np.flatnonzero(ups.any(axis=(0, 1)) | downs.any(axis=(0, 1)))]
    return reach, ups, downs, fins, span


def _own_slots(slices: list) -> np.ndarray:
    """How many slots each rocket's own ``slice_intervals`` of each fin set has at these stations (n, sets): its
    slices' most at a station, one at least (a chunk's arrays have the most of any rocket's, the rest NaN)."""
    return np.stack([np.maximum((~np.isnan(ends)).any(axis=1).sum(axis=-1), 1) for _, ends in slices], axis=1)


def _united(r: np.ndarray, intervals: list, slots: np.ndarray, of: np.ndarray) -> np.ndarray:
    """``lateral.union_width`` at points of a body's radius ``r`` (p,) and each fin set's intervals (lo, hi)
    (N, k, p), each point's rocket (``of`` (p,), a row of ``slots``) taking its intervals as its own slices give
    them, fin by fin, slot by slot: its ``slots`` (rockets, sets) of each."""
    out = np.empty(len(r))
    if not len(r):
        return out
    if (slots == slots[0]).all():
        kinds, which = slots[:1], None
    else:
        kinds, rocket_kind = np.unique(slots, axis=0, return_inverse=True)
        which = rocket_kind.reshape(-1)[of]
    for kind, own in enumerate(kinds):
        at = slice(None) if which is None else which == kind
        lo, hi = ([ends[end][i, j][at] for ends, k in zip(intervals, own) for i in range(len(ends[end]))
                   for j in range(k)] for end in (0, 1))
        out[at] = lateral.union_width_of_columns(r[at], lo, hi)
    return out


def _not_below(at_lo: np.ndarray, at_hi: np.ndarray, margin: np.ndarray, turned: np.ndarray) -> np.ndarray:
    """``_SetTerms``' test of one direction: the fins (of those ``turned`` that way, (N,)) whose line, ``at_lo`` and
    ``at_hi`` (m, R, N) at the reach's ends, is not below the best one's at both by more than ``margin``."""
    best = np.where(turned, at_lo + at_hi, -np.inf).argmax(axis=-1)[..., None]
    lo_best, hi_best = np.take_along_axis(at_lo, best, axis=-1), np.take_along_axis(at_hi, best, axis=-1)
    return turned & ~((at_lo < lo_best - margin) & (at_hi < hi_best - margin))


def _past_root(terms: np.ndarray, greatest: np.ndarray, past: np.ndarray) -> np.ndarray:
    """Whether at every roll of each rocket (m,) the ``greatest`` (m, R) of the fins' root ``terms`` (m, R, N) is
    the term of a fin whose outer ends were taken in and lie past its root (``past``, (m, R, N): up, c ≥ 0, for
    the top; down, c ≤ 0, for the bottom), where each station's reach is no less than the root's radius:
    (r_b + y)·c ≥ r_b·c for c ≥ 0 (and ≤ for c ≤ 0) after rounding too, which keeps order. Then the root's term
    widens nothing."""
    return (np.fmax.reduce(np.where(past, terms, -np.inf), axis=-1) == greatest).all(axis=1)


def _search(group: _Group, shadows: _Shadows) -> tuple[list, tuple]:
    """(``lateral.search_roll`` of each rocket of the group, the first round's (rolls, centroids) of every rocket),
    the searches run side by side: each round, the centroids at the rolls every search asks for worked out
    together. The first round's test (``roll_search.searching``'s), whether the least centroid is at a corner,
    which ends most searches, is made for them all at once, ``roll_search.first_lowest`` row by row."""
    found = [None] * len(group.members)
    rolls, counts, corners = _first_rolls(group)
    rows = np.arange(len(group.members))
    values = first = shadows.at_rows(rows, rolls[rows])   # each row padded with its last roll's centroid
    lengths = np.array([group.members[i].length for i in rows])
    best = (values <= (values.min(axis=1) + 1e-12 * lengths)[:, None]).argmax(axis=1)
    at_best = rolls[rows, best]
    stops = ~np.isnan(values).any(axis=1) & (np.abs(corners[rows] - at_best[:, None]).min(axis=1) < 1e-9)
    if lateral.PLATE_REFINE[0] < 1:   # no round: no test
        stops[:] = False
    for j in np.flatnonzero(stops):
        found[rows[j]] = float(at_best[j])
    searches, asked = {}, {}
    for j in np.flatnonzero(~stops):   # the others go on as searching goes, sent the first round's centroids
        i, n = rows[j], counts[rows[j]]
        searches[i] = roll_search.searching(rolls[i, :n], group.members[i].length, *lateral.PLATE_REFINE,
                                            corners[i])
        next(searches[i])
        try:
            asked[i] = searches[i].send(values[j, :n])
        except StopIteration as done:
            found[i] = done.value
    while asked:
        rows = list(asked)
        answers, asked = shadows.at(rows, [asked[i] for i in rows]), {}
        for i, values in zip(rows, answers):
            try:
                asked[i] = searches[i].send(values)
            except StopIteration as done:
                found[i] = done.value
    return found, (rolls, first)


def _first_rolls(group: _Group) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``lateral.plate_search``'s first rolls and corners of each rocket of the group: one grid and the fins'
    crossings for them all (their fin angles are the same), the rolls where a tip hides each rocket's own;
    the rolls as ``roll_search.merged_rows`` gives them (padded; how many each)."""
    period, grid = lateral.roll_grid(group.members[0].fins)
    crossings = lateral.fin_crossings(group.members[0].fins)
    n = len(group.members)
    hiding = [(np.array([lateral.tip_hiding(f) for f in fs])[:, :, None] - angles).reshape(n, -1)
              for fs, angles in zip(group.fin_sets, group.angles)]
    corners = np.mod(np.concatenate([np.broadcast_to(crossings, (n, len(crossings))), *hiding], axis=1), period)
    return *roll_search.merged_rows(grid, corners), corners


def plate_moments_together(rockets: list, rolls: list) -> list:
    """``lateral.plate_moments`` (area, centroid) of each of ``rockets`` (plate fins, of one ``structure``) at its
    roll in ``rolls`` (None: not found), worked out together, each the one-rocket one to the bit."""
    return _moments(_Group(rockets), rolls)


def _moments(group: _Group, rolls: list) -> list:
    """``lateral.plate_moments`` (area, centroid) of each rocket of the group at its roll (None: not found),
    worked out together for the rockets of as many stations."""
    out = [None] * len(group.members)
    profiles, by_body = [], {}
    for m in group.members:   # each body's once (its segments kept by value: the same objects in each variant)
        key = _identity(m.body)
        if key not in by_body:
            by_body[key] = lateral.side_profile(m)
        profiles.append(by_body[key])
    one_body = all(p[0] is profiles[0][0] for p in profiles)   # the profiles kept by value: one object
    one_outline = one_body and all((x == x[0]).all() for x in group.x_root_le) and all(
        (p[..., 0] == p[0, :, 0]).all() for p in group.points)
    edges, by_count = {}, {}
    for i, roll in enumerate(rolls):
        if roll is not None:
            edges[i] = edges[next(iter(edges))] if one_outline and edges else lateral.plate_edges(
                group.members[i], profiles[i][0])
            by_count.setdefault(len(edges[i]), []).append(i)
    ends_per_station = 2 * (1 + sum(len(a) for a in group.angles))   # with one slot a fin: most outlines'
    resampled: dict[tuple, list] = {}   # the rockets whose intervals are split alike, from every block
    for same in by_count.values():
        pairs = (len(edges[same[0]]) - 1) * ends_per_station * (ends_per_station - 1) // 2   # a rocket's crossings
        step = max(8 * BLOCK // pairs, 1)
        for start in range(0, len(same), step):
            _moments_of(group, profiles, one_body, one_outline, out, np.array(same[start:start + step]),
                        np.stack([edges[i] for i in same[start:start + step]]),
                        np.array([rolls[i] for i in same[start:start + step]])[:, None], resampled)
    _resampled(group, profiles, one_body, out, list(resampled.values()))
    return out


def _resampled(group: _Group, profiles: list, one_body: bool, out: list, alike: list) -> None:
    """``_moments_of``' rockets whose intervals with a crossing are split there: their moments, into ``out``.
    ``alike``: lists of the parts (rows, roll, the new stations and weights, the unsplit intervals' stations,
    weights and widths) of rockets split alike (the same intervals, as many new stations), whose new stations
    cross their outlines' edges alike (``geometry.same_crossings``): their slices are worked out together, then
    every rocket's widths at once (each station's its own: each row padded with its last station)."""
    if not alike:
        return
    sets = []
    for parts in alike:
        rows, x = np.concatenate([p[0] for p in parts]), np.concatenate([p[2] for p in parts])
        sets.append((rows, x, [group.slices(s, rows, x) for s in range(len(group.points))]))
    most = max(x.shape[1] for _, x, _ in sets)
    slots = [max(found[s][0].shape[-1] for _, _, found in sets) for s in range(len(group.points))]

    def padded(a: np.ndarray, slots: int = 0) -> np.ndarray:   # (rows, most[, slots]): the last station again
        out = np.full((len(a), most) + ((slots,) if slots else ()), np.nan)   # (slots past a's: NaN, none)
        fill = out[..., :a.shape[2]] if slots else out
        fill[:, :a.shape[1]], fill[:, a.shape[1]:] = a, a[:, -1:]
        return out
    rows = np.concatenate([r for r, _, _ in sets])
    x = np.concatenate([padded(x) for _, x, _ in sets])
    found = [tuple(np.concatenate([padded(f[s][end], slots[s]) for _, _, f in sets]) for end in (0, 1))
             for s in range(len(group.points))]
    roll = np.concatenate([p[1] for parts in alike for p in parts])
    _, widths = _added(group, profiles, one_body, rows, x, roll, found)
    start = 0
    for parts in alike:
        for sub, _, x_new, w_new, x_whole, w_whole, width_whole in parts:
            width_new = widths[start:start + len(sub), :x_new.shape[1]]
            start += len(sub)
            _put(out, profiles, sub, np.concatenate([width_whole, width_new], axis=1),
                 np.concatenate([x_whole, x_new], axis=1), np.concatenate([w_whole, w_new], axis=1))


def _moments_of(group: _Group, profiles: list, one_body: bool, one_outline: bool, out: list, rows: np.ndarray,
                e: np.ndarray, roll: np.ndarray, resampled: dict) -> None:
    """``_moments``' of rockets ``rows`` of as many ``edges`` at their ``roll`` (m, 1), into ``out``; those with
    intervals to split, into ``resampled`` (by how they are split: ``_resampled``'s parts)."""
    xg, wg = lateral.gauss2(e)
    ends, width = _added(group, profiles, one_body, rows, xg, roll)
    split, (at, _), cross = lateral.crossings_of_columns(e, xg, ends)   # split: (rockets, intervals)
    plain = ~split.any(axis=1)
    _put(out, profiles, rows[plain], width[plain], xg[plain], wg[plain])
    # The others as plate_moments splits them: the intervals with a crossing split there, sampled again. The
    # edges and crossings sorted, each once (split_at_crossings' sorted_unique), for rockets of as many.
    order = np.argsort(at, kind="stable")   # the rocket of each crossing, the rockets' in turn
    at, cross = at[order], cross[order]
    count = np.bincount(at, minlength=len(rows))
    table = np.full((len(rows), max(count.max(initial=0), 1)), np.inf)
    table[at, np.arange(len(at)) - (np.cumsum(count) - count)[at]] = cross
    ends = np.sort(np.concatenate([e, table], axis=1), axis=1)
    first = np.isfinite(ends) & np.concatenate([np.ones((len(rows), 1), dtype=bool), ends[:, 1:] != ends[:, :-1]],
                                                axis=1)
    alike: dict[tuple, list] = {}
    for j in np.flatnonzero(split.any(axis=1)):
        alike.setdefault((split[j].tobytes(), int(first[j].sum())), []).append(j)
    for key, sub in alike.items():
        sub = np.array(sub)
        fine = ends[sub][first[sub]].reshape(len(sub), -1)
        if one_outline:   # one set of edges
            within = np.searchsorted(e[0], fine[:, :-1], side="right") - 1
        else:             # searchsorted's, side="right", row by row
            within = (fine[:, :-1, None] >= e[sub][:, None, :]).sum(axis=-1) - 1
        inner = np.repeat(np.take_along_axis(split[sub], within, axis=1), 2, axis=1)   # in a split interval
        xf, wf = lateral.gauss2(fine)
        whole = ~np.repeat(split[sub[0]], 2)   # the stations of the intervals not split, alike in all
        resampled.setdefault((e.shape[1],) + key, []).append(
            (rows[sub], roll[sub], xf[inner].reshape(len(sub), -1), wf[inner].reshape(len(sub), -1),
             xg[sub][:, whole], wg[sub][:, whole], width[sub][:, whole]))


def _put(out: list, profiles: list, rows: np.ndarray, width: np.ndarray, x: np.ndarray, w: np.ndarray) -> None:
    """``lateral.outline_moments`` of rockets ``rows`` (m,), the fins' ``width`` at stations ``x`` of weights ``w``
    (m, L) each, into ``out``: each row's sums are the one-rocket ones (over its contiguous last axis)."""
    body_area = np.array([profiles[i][2] for i in rows])
    body_x = np.array([profiles[i][3] for i in rows])
    area = body_area + (width * w).sum(axis=-1)
    centroid = (body_area * body_x + (width * x * w).sum(axis=-1)) / area
    for i, a, c in zip(rows, area.tolist(), centroid.tolist()):
        out[i] = (a, c)


def _added(group: _Group, profiles: list, one_body: bool, rows: np.ndarray, x: np.ndarray, roll: np.ndarray,
           slices: list | None = None):
    """``plate_moments``' ``extra`` of rockets ``rows`` at their stations ``x`` (m, L) and ``roll`` (m, 1): the
    ends as columns (m, L) each (the profile's lower, every fin's slots' lower, the profile's upper, the fins'
    upper, as ``extra``'s lo and hi), and the fins' width beyond the profile (m, L) (``added_width``'s: where an
    interval starts off the body, the union's). ``one_body``: every rocket's profile is the first's; ``slices``:
    each fin set's ``_Group.slices`` there, when worked out already."""
    if one_body:
        r = np.interp(x.ravel(), profiles[0][0], profiles[0][1], left=0.0, right=0.0).reshape(x.shape)
    else:
        r = np.stack([np.interp(x[j], profiles[i][0], profiles[i][1], left=0.0, right=0.0)
                      for j, i in enumerate(rows)])
    los, his, sets = [], [], []   # each fin's slots in turn, set by set (``_fin_intervals``' order)
    for s in range(len(group.points)):
        starts, ends = group.slices(s, rows, x) if slices is None else slices[s]
        c, h = group.roll_terms(s, rows, roll)   # (m, 1, N)
        radius = group.body_radius[s][rows, None]
        sets.append((c.shape[-1], starts.shape[-1], len(los), ends))
        for i in range(c.shape[-1]):
            for k in range(starts.shape[-1]):
                lo, hi = lateral.projected(radius, starts[:, :, k], ends[:, :, k], c[:, :, i], h[:, :, i])
                los.append(lo)
                his.append(hi)
    width, detached = lateral.attached_added_width_of_columns(r, los, his)
    if detached.any():
        at = np.nonzero(detached)
        intervals = [tuple(np.array([column[at] for column in columns[first:first + n * k]]).reshape(n, k, -1)
                           for columns in (los, his)) for n, k, first, _ in sets]   # each set's (N, k, points)
        width[at] = _united(r[at], intervals, _own_slots([(None, ends) for _, _, _, ends in sets]), at[0])
    return [-r, *los, r, *his], width
