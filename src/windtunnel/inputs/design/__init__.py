"""The TOML design file → ``Rocket``.

Components stack from the nose tip aft in the order listed; positions are distances from the nose tip.
Lengths are in ``units.length`` and masses in ``units.mass`` unless a value carries its own unit.

Here: the entry points, ``load`` (a design file), ``from_dict`` (its parsed data) and ``load_extras`` (a mesh's
--with file). Their pieces:

- ``toml_syntax``: the file's TOML read, and what a line TOML refuses meant;
- ``keys``: the keys each table takes, and the hint for an unknown one;
- ``table``: ``_Table``, one table's fields read into SI and checked;
- ``file_units``: the ``[units]`` table, and a length unit left unsaid;
- ``body``: the ``[[component]]`` stack;
- ``assembly``: everything on a body (``parts``, ``parts_sized``);
- ``fins``: fin sets, tube fins and pods;
- ``motor``: the ``[motor]`` table;
- ``mass_recovery_guides``: ``[[mass]]`` items, ``[recovery]`` devices, ``[[lug]]`` launch guides;
- ``overlaps``: a table pasted twice, and sets in one another's place;
- ``launch``: the ``[launch]`` table, and the turbulence intensity.
"""
from __future__ import annotations

import shlex
from dataclasses import replace
from pathlib import Path

from ...errors import InputError
from ...model import Rocket
from .assembly import _loose_parts, parts_sized
from .body import EXTRAS_KEYS, body_of
from .file_units import _tables
from .keys import FINISHES, FIN_SECTIONS, SECTION_SPELLINGS, TOP_KEYS
from .launch import launch_table
from .table import _Table
from .toml_syntax import _read_toml


def load(path: str | Path, stage: int | None = None, motors: dict | None = None) -> Rocket:
    """Read a design file into a ``Rocket`` (``from_dict``), carrying its own ``[launch]`` table in SI (its
    ``launch_table``; a direction or gusts of no wind are kept for a wind given elsewhere, as fly's --wind); every
    problem is an ``InputError``."""
    path = Path(path)
    data = _read_toml(path, "design file")
    rocket = from_dict(data, str(path), base=path.parent, stage=stage, motors=motors)
    launch = launch_table(data, str(path), wind_elsewhere=True)
    return replace(rocket, launch_table=tuple(sorted(launch.items()))) if launch else rocket


def from_dict(data: dict, file: str = "<design>", base: Path = Path("."), stage: int | None = None,
              motors: dict | None = None) -> Rocket:
    """The rocket of a design file; a multi-stage one (``[[stage]]``) as its stages 1…``stage`` from the top
    (None: the whole stack) with ``motors`` {stage number: (Motor, delay)} replacing theirs."""
    top = _Table(data, "", file, TOP_KEYS, "m", "kg")
    if "stage" in data:
        from .. import design_stages
        return design_stages.build(data, file, base, stage, motors)
    if stage not in (None, 1):
        raise InputError(file, "--stage", "the design has one stage (no [[stage]] groups): give 1 or leave it out")
    table, length_unit, mass_unit = _tables(data, file)
    body = body_of(data, table, file)
    partial = Rocket(name="", body=tuple(body))
    name = top.text("name", Path(file).stem)
    try:
        placed = parts_sized(data, table, base, partial, file)
        overlapping = placed.pop("incomplete")
    except InputError:   # a part refused in a rocket of no model's size (an inch file declared mm: "the motor
        from ...plausibility.size import size_error   # reaches ahead of the nose tip"): the units are what is off
        error = size_error(replace(partial, length_unit=length_unit), "units", file) if "units" in data else None
        if error is not None:
            raise error from None
        raise
    return Rocket(name=name, body=tuple(body), **placed,
                  finish=top.text("finish", choices=FINISHES),
                  fin_section=top.text("fin_section", choices=FIN_SECTIONS, spellings=SECTION_SPELLINGS),
                  source=file, length_unit=length_unit, mass_unit=mass_unit,
                  # (once each: an exported design lists the reasons its own parts give again, a pod's place)
                  incomplete=tuple(dict.fromkeys(_incomplete(data, file) + overlapping + _nose_alone(body, placed))))


def _nose_alone(body, placed: dict) -> tuple[str, ...]:
    """A nose cone with no body tube and no fins is a part, not a rocket: no margin verdict (as for a mesh of one,
    inputs/mesh/classify.py), where it got one, UNSTABLE, and a batch row of numbers."""
    if all(seg.kind in ("nose", "transition") for seg in body) and not placed["fins"] and not placed["tube_fins"] \
            and not placed["pods"]:   # (a nose on a transition alone too)
        what = "a nose cone alone" if len(body) == 1 else "a nose cone and transitions alone"
        if any(seg.kind == "transition" and seg.r_aft > seg.r_fore for seg in body):
            # a flare is a real stabiliser (Barrowman's transition term gives its lift): not presumed unfinished
            return (f"{what}, one a flare, no body tube and no fins: a flare-stabilised rocket, or the front of one "
                    "whose tube and fins are not yet in the file; the file cannot tell which, so it is not assessed "
                    "(a flare-stabilised rocket's body tube goes between nose and flare as a [[component]] kind = "
                    "\"body\"; a finned one's with its [[fins]])",)
        return (f"{what}: no body tube and no fins (add the body tube's [[component]] and the [[fins]])",)
    return ()


def _incomplete(data: dict, file: str) -> tuple[str, ...]:
    """``incomplete = ["…"]``: parts of the real rocket this file does not describe (an export of tube fins,
    pods): each a sentence, and no margin verdict is given."""
    raw = data.get("incomplete", [])
    if not isinstance(raw, list) or not all(isinstance(r, str) for r in raw):
        raise InputError(file, "incomplete", f"expected a list of sentences, got {raw!r}")
    return tuple(raw)


def load_extras(path: str | Path, rocket_length: float, alone: bool = False, seat: float | None = None):
    """The ``[[mass]]``, ``[motor]`` and ``[recovery]`` tables of a design-format file, for the parts a mesh
    lacks (``analyze rocket.stl --with extras.toml``): (masses, motor mount or None, recovery or None, drogue
    or None, the file's length unit: the one its advice is given in). ``alone``: the mesh is of a part alone;
    ``seat``: where its motor mount, recessed into the tail, ends (a [motor] with no position sits there)."""
    path = Path(path)
    from ..motor_file import SUFFIXES
    if path.suffix.lower() in SUFFIXES:   # a thrust curve, not a file of parts: TOML's "Invalid statement" named none
        # (its path as typed, from where the user is: --motor reads it from there, not from the bundled motors)
        raise InputError(str(path), "--with", f"is a motor file, not a file of parts: give it with --motor "
                                              f"{shlex.quote(str(path))}, or name it in a --with file beside it "
                                              f"([motor] file = \"{path.name}\")")
    data = _read_toml(path, "extras file")
    if "component" in data:
        raise InputError(str(path), "--with", "is a whole design file; --with takes a file of [[mass]], [motor] "
                                              "and [recovery] tables only")
    _Table(data, "", str(path), EXTRAS_KEYS, "m", "kg")
    table, unit, _ = _tables(data, str(path))
    return _loose_parts(data, table, path.parent, rocket_length, str(path), alone=alone, seat=seat) + (unit,)
