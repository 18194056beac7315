"""A sweep chunk's variants read as ``design.from_dict`` reads each, the tables a variant shares with one read
before taken as read then.

A sweep's variants are its design's data with the varied fields' tables copied (``studies.vary.apply``): every
other table is the same object in each. A variant whose data differ from the last one read whole only in some of
its ``[[fins]]``, ``[[mass]]`` and ``[[lug]]`` tables is that rocket with those tables read again, each as
``from_dict`` reads it (kept by value, ``kept_parts``) and in the order it reads them, so its first error is the
one ``from_dict`` would meet first: the tables shared read the same (the same values read against the same
body), and none of them depends on another (a fin set on the body, a mass and a guide on its length); then, as
``design.parts`` does, its fin sets' places against one another (``design.overlaps``: a set moved into another's
place is refused, one standing partly in it makes the rocket incomplete). Any other difference (a body, a motor, a
key added) is read whole. A staged design's stage is read so too (``inputs.design_stages.read``, ``read_again``)."""
from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

from ..model import Rocket
from . import design, kept_parts
from .design.file_units import _tables
from .design.fins import _fins
from .design.keys import FIN_KEYS, LUG_KEYS, MASS_KEYS
from .design.mass_recovery_guides import _lug, _mass_item
from .design.overlaps import overlaps

# The tables read again alone, in ``from_dict``'s order: (key, the Rocket field, its reader, its keys, context)
# (the very readers from_dict keeps their parts by, so either finds what the other read)
_ALONE = (("fins", "fins", _fins, FIN_KEYS, "body"),
          ("mass", "masses", _mass_item, MASS_KEYS, "length"),
          ("lug", "lugs", _lug, LUG_KEYS, "length"))
_KEYS = {key for key, *_ in _ALONE}


@dataclass
class _Read:
    data: dict
    rocket: Rocket
    table: object    # design._tables' factory in the file's units
    body: Rocket     # the rocket's body alone, what its fin sets are read against (``from_dict``'s ``partial``)
    given: dict      # the rocket's fields as given to Rocket(): a variant's are these with its own tables' parts
    # (from_dict's ``incomplete`` before its fin sets' overlaps, after them): a variant's own overlaps go between
    around: tuple = ((), ())


class Reader:
    """``design.from_dict(data, file, base=base)`` of a chunk's variants' ``data``, one after another."""

    def __init__(self, file: str, base: Path):
        self.file, self.base = file, base
        self._last: _Read | None = None   # the last variant read whole that built

    def rocket(self, data: dict) -> Rocket:
        last = self._last
        changed = None if last is None else changed_tables(last.data, data)
        if changed is None:
            rocket = design.from_dict(data, self.file, base=self.base)
            table, _, _ = _tables(data, self.file)
            given = {f.name: getattr(rocket, f.name) for f in fields(Rocket) if f.init}   # dataclasses.replace's
            around = (design._incomplete(data, self.file), design._nose_alone(rocket.body, given))
            self._last = _Read(data, rocket, table, Rocket(name="", body=rocket.body), given, around)
            return rocket
        given, overlapping = read_again(last.given, data, changed, last.table, last.body, self.file)
        if overlapping is not None:
            given["incomplete"] = tuple(dict.fromkeys(last.around[0] + overlapping + last.around[1]))   # (from_dict's)
        return Rocket(**given)


def changed_tables(known: dict, data: dict) -> dict | None:
    """{key: indices} of the tables of ``_ALONE``'s arrays where ``data`` differs from ``known`` (tables not the
    same object), None where it differs elsewhere, or in an array's length or in one not all tables."""
    if data.keys() != known.keys() or "stage" in data:
        return None
    changed = {}
    for key, value in data.items():
        old = known[key]
        if value is old:
            continue
        if key not in _KEYS or not isinstance(value, list) or not isinstance(old, list) or len(value) != len(old) \
                or not all(isinstance(t, dict) for t in value):
            return None
        changed[key] = [i for i, (a, b) in enumerate(zip(value, old)) if a is not b]
    return changed


def read_again(given: dict, data: dict, changed: dict, table, body: Rocket, file: str,
               where: str = "") -> tuple[dict, tuple | None]:
    """(``given``, a rocket's fields as read, with the ``changed`` tables of ``data`` read in place of theirs, each
    as ``design.parts`` reads it on ``body`` with the ``table`` factory of the file's units and named ``where``…;
    ``design.overlaps`` of its fin sets as they are then, None where they are as they were: none changed, or one
    set alone)."""
    given = dict(given)
    for key, field, reader, keys, context in _ALONE:
        if key in changed:
            parts = list(given[field])
            for i in changed[key]:
                parts[i] = kept_parts.part(reader, table(data[key][i], f"{where}{key}[{i}]", keys),
                                           body if context == "body" else body.length)
            given[field] = tuple(parts)
    if "fins" not in changed or len(given["fins"]) < 2:   # (a lone fin set stands in no other's place, nor did)
        return given, None
    return given, overlaps(given["fins"], given["tube_fins"], given["pods"], file, where, body.body,
                                  table({}, "units", set()).length_unit)
