"""Rigid flights stepped together: a sweep chunk's staged flights, each written as steps (``rigid.drive``), take
their Dormand–Prince steps in rounds, every round's steps of bodies in calm air as one set of array operations.

A flight as steps is a generator that yields each step it takes, (RigidBody, t, state, h, k1), and is sent the
step's (new state, its derivative, error) (``rigid._dp45``'s). Here each round collects the step every flight
asks next (one each: each flight goes on its own clock, its own step lengths, its own events), works them out
together (``dp45_rows``: the tableau's sums on columns, one per flight, in ``_dp45``'s order, and the derivatives
by ``body.FreeRows``, each column its body's ``free`` to the bit), and sends each flight its own. A flight in a
wind takes its steps one by one, as ``drive`` takes them. A whole phase a flight asks (``rigid.Descent``) waits
until every flight waits for one (or is done); then they are flown together (rigid_phases.py).
"""
from __future__ import annotations

import numpy as np

from .body import FreeRows
from .rigid import _dp45
from .rigid_phases import _dp45_columns, phases_together


def fly_together(flights: list) -> list:
    """Each of ``flights`` (generators of steps) run to its end together: its value, or the exception it raised."""
    out: list = [None] * len(flights)
    asked: dict = {}

    def go_on(n: int, sent) -> None:
        try:
            asked[n] = flights[n].throw(sent) if isinstance(sent, Exception) else flights[n].send(sent)
        except StopIteration as done:
            out[n] = done.value
        except Exception as exc:   # noqa: BLE001 — the flight's own refusal, raised where its value is asked
            out[n] = exc

    for n in range(len(flights)):
        go_on(n, None)
    columns: dict = {}   # the FreeRows of each set of bodies met (the set changes as the flights go on)
    waiting: dict = {}   # the flights that ask a whole phase, by their numbers
    while asked or waiting:
        for n in [n for n, step in asked.items() if type(step) is not tuple]:
            waiting[n] = asked.pop(n)
        if not asked:   # (the flights are independent: one waiting for the others changes none of its numbers)
            phases, keys = list(waiting.values()), list(waiting)
            waiting.clear()
            for n, result in zip(keys, phases_together(phases)):
                go_on(n, result)
            continue
        round_, keys = list(asked.values()), list(asked)
        asked.clear()
        for n, result in zip(keys, dp45_rows(round_, columns)):
            go_on(n, result)
    return out


def dp45_rows(steps: list, columns: dict | None = None) -> list:
    """``_dp45(body.free, t, s, h, k1)`` of each of ``steps`` [(body, t, s, h, k1)], or the exception it raises:
    those in calm air together (each body's ``last`` left as its own last evaluation leaves it), unless a float
    overflows, is divided by zero or comes out NaN there (Python's floats raise or go on their own way): then
    each alone. ``columns``: the ``FreeRows`` of the sets of bodies met before, by their identities (filled)."""
    columns = {} if columns is None else columns
    out: list = [None] * len(steps)
    calm = [n for n, (body, *_) in enumerate(steps) if body.wind.speed == 0.0]
    alone = sorted(set(range(len(steps))) - set(calm))
    if calm:
        try:
            with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
                _together(steps, calm, columns, out)
        except Exception:   # noqa: BLE001 — each alone, as drive takes it (its own exception, if it has one)
            alone = range(len(steps))
    for n in alone:
        body, t, s, h, k1 = steps[n]
        try:
            out[n] = _dp45(body.free, t, s, h, k1)
        except Exception as exc:   # noqa: BLE001 — thrown into its flight where it took the step
            out[n] = exc
    return out


def _together(steps: list, calm: list, columns: dict, out: list) -> None:
    """``dp45_rows``' steps ``calm`` worked out as columns, into ``out``."""
    bodies = [steps[n][0] for n in calm]
    key = tuple(map(id, bodies))
    free = columns.get(key)
    if free is None:
        free = columns[key] = FreeRows(bodies)
    t, h = (np.array([steps[n][i] for n in calm]) for i in (1, 3))
    s, k1 = (np.array([steps[n][i] for n in calm]).T for i in (2, 4))
    new, k7, err = _dp45_columns(free, t, s, h, k1)
    for n, body, seen, row, slope, e in zip(calm, bodies, free.last, new.T.tolist(), k7.T.tolist(), err):
        body.last = seen
        out[n] = (row, slope, e)
