"""The file's ``[units]``: the factory of ``_Table`` readers in them, and a file read in metres for want of a
length unit checked for the unit it missed.
"""
from __future__ import annotations

from ... import units
from ...errors import InputError
from .table import _Table


def _tables(data: dict, file: str):
    """A factory of ``_Table`` readers in the file's ``units`` (validated here)."""
    written = data.get("units", {})
    if not isinstance(written, dict):
        raise InputError(file, "units", _units_form(written))
    unit_table = _Table(written, "units", file, {"length", "mass"}, "m", "kg")
    length_unit, mass_unit = (_unit(unit_table, kind, default) for kind, default in (("length", "m"), ("mass", "kg")))
    said = unit_table.has("mass")   # else a bare mass is read in kg: kept, to name that unit where it is the slip

    def table(raw, where, allowed):
        return _Table(raw, where, file, allowed, length_unit, mass_unit, said)
    return table, length_unit, mass_unit


def _units_form(written) -> str:
    """What to write for a ``units`` that is no table (``units = "mm"``): the table, with the unit given in it and
    the other kind's (a table without ``mass`` reads bare masses in kg, ``plausibility.mass_unit_slip``)."""
    said = f"expected a table, got {written!r}"[:120]
    text = written.strip() if isinstance(written, str) else ""
    if _named(text, "length"):
        weight = "oz" if units.unit_name(text, "length") in ("in", "ft") else "g"
        return (f'{said}: write units = {{ length = "{text}", mass = "{weight}" }} (mass: the unit its masses are '
                "in; left out, they are kg)")
    if _named(text, "mass"):
        return (f'{said}: write units = {{ length = "mm", mass = "{text}" }} (length: the unit its sizes are in; '
                "left out, they are metres)")
    return f'{said}: write units = {{ length = "mm", mass = "g" }} (the units its numbers are written in)'


def _named(text: str, kind: str) -> bool:
    try:
        units.unit_name(text, kind)
    except units.UnitError:
        return False
    return True


def _unit(unit_table: _Table, kind: str, default: str) -> str:
    """``units.length`` / ``units.mass`` as written ("in", "inches", "grams") → the unit's name in units.py."""
    written = unit_table.text(kind, default)
    try:
        return units.unit_name(written, kind)
    except units.UnitError as exc:
        raise unit_table.error(kind, str(exc)) from None


def _units_unsaid(data: dict, file: str, body, motor=None) -> None:
    """``units_missing`` of a file read in metres (``data``: its top level), with its ``motor`` as a ruler."""
    from ...plausibility.size import motor_ruler, units_missing
    _units_misplaced(data, file)
    units_missing(body[-1].x1, file, "units" in data, motor_ruler(tuple(body), motor))


def _units_misplaced(data: dict, file: str) -> None:
    """``units = …`` written at the end of the file, under a table's header: TOML puts it in that table (the
    last ``[[lug]]``), and the file has none of its own."""
    if "units" in data:
        return
    for key, value in data.items():
        for i, table in enumerate(value if isinstance(value, list) else [value]):
            if isinstance(table, dict) and "units" in table:
                where, header = (f"{key}[{i}]", f"[[{key}]]") if isinstance(value, list) else (key, f"[{key}]")
                raise InputError(file, f"{where}.units", f"is inside a {header} table (TOML puts a "
                                                         "key after a table's header in that table): move the units "
                                                         "line to the top of the file, before the first table")


def in_metres_unsaid(data: dict) -> bool:
    """Whether a design file's lengths are read in metres for want of a length unit: no ``units`` table, or one
    naming only the mass (`units = { mass = "g" }` read an inch file's Alpha as 10.6 m long, in silence)."""
    written = data.get("units")
    return written is None or (isinstance(written, dict) and "length" not in written)
