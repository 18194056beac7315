"""A design table's part kept by the table's value. A sweep builds every variant from data whose tables are nearly
all the same (only the varied fields differ), and a part is a frozen value: a table read before (the same fields in
the same place of a file with the same units, read against the same things) gives the part it gave then. Only a
part read whole is kept: a table that fails is read again, and its error is its own.

Parts are compared by identity only within one rocket (``barrowman``'s ``c.part is part``); the table's place
(``fins[1]``) is in the key, so two places of one rocket never share a part."""
from __future__ import annotations

from .. import kept


def part(reader, table, *context):
    """``reader(table, *context)``, or what it gave for a ``_Table`` (or a tuple of them, a body's) of the same
    value and the same ``context`` (hashable values: the rocket the part goes on, a length)."""
    return _kept(reader, _Read(table), *context)


# A design's tables that stay the same are asked for again in every variant, so they stay among the last asked; a
# varied one is new in each (a few more than a design's tables, never a whole sweep, which would be seen once).
# Each reader's parts are kept apart: a sweep chunk reads its design whole once (its body, its motor) and only the
# varied tables again (inputs/variant_reader.py), which would push the others out of one shared store; each chunk's
# body would then be read anew, objects equal to (not the same as) those every store by value holds, compared
# field by field at each look-up there (about 15 a variant).
_BY_READER: dict = {}   # reader → its parts kept (kept.by_value of it)


def _kept(reader, read: "_Read", *context):
    found = _BY_READER.get(reader)
    if found is None:
        found = _BY_READER[reader] = kept.by_value(64)(lambda read, *context: reader(read.table, *context))
    return found(read, *context)


def _clear() -> None:
    """Nothing kept (a test's fresh read to compare the kept one with)."""
    for found in _BY_READER.values():
        found.cache_clear()


_kept.cache_clear = _clear


class _Read:
    """A table to read (or a tuple of them) and the value it is kept by: its place, file, units and fields, the
    fields by their ``repr``, Python's literal of parsed TOML: it tells 1, 1.0 and true apart (equal in Python)
    and a float by its bits (-0.0 from 0.0), and a number put in by hand by its type too (numpy's)."""
    __slots__ = ("table", "key", "hash")

    def __init__(self, table):
        self.table = table
        tables = table if isinstance(table, tuple) else (table,)
        self.key = tuple((t.where, t.file, t.length_unit, t.mass_unit, t.mass_said, repr(t.data)) for t in tables)
        self.hash = hash(self.key)

    def __eq__(self, other) -> bool:
        return isinstance(other, _Read) and self.key == other.key

    def __hash__(self) -> int:
        return self.hash
