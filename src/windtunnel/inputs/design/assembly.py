"""Everything on a body, read into ``Rocket`` fields: fins, masses, motor, recovery, launch guides, tube fins and
pods (``parts``), the file's units checked against them (``parts_sized``).
"""
from __future__ import annotations

from pathlib import Path

from ... import limits
from ...errors import InputError
from ...model import Rocket
from .. import kept_parts
from .file_units import _units_unsaid, in_metres_unsaid
from .fins import _fins, _pod, _tube_fins
from .keys import (FIN_KEYS, FIN_SECTIONS, LUG_KEYS, MASS_KEYS, MOTOR_KEYS, POD_KEYS, RECOVERY_KEYS, SECTION_SPELLINGS,
                   TOP_KEYS, TUBE_FIN_KEYS)
from .mass_recovery_guides import _lug, _mass_item, _recovery
from .motor import _motor
from .overlaps import _lugs_apart, overlaps
from .table import _Table, _array


def _loose_parts(data: dict, table, base: Path, rocket_length: float, file: str, where: str = "", alone=False,
                 seat: float | None = None):
    """The ``[[mass]]``, ``[motor]`` and ``[recovery]`` tables: (masses, motor mount or None, recovery or None,
    drogue or None); ``where`` prefixes their names in messages ("stage 2."); ``alone``: of a mesh of a part alone
    (``_read_motor``)."""
    masses = tuple(kept_parts.part(_mass_item, table(m, f"{where}mass[{i}]", MASS_KEYS), rocket_length)
                   for i, m in enumerate(_array(data, "mass", file, where + "mass")))
    motor = _motor(table(data["motor"], where + "motor", MOTOR_KEYS), base, rocket_length, alone, seat) \
        if "motor" in data else None
    return (masses, motor) + _recoveries(data, table, file, where + "recovery")


def _recoveries(data: dict, table, file: str, where: str) -> tuple:
    """(what it lands under, the drogue before it): ``[recovery]``, or a dual deploy as ``[[recovery]]``, a
    drogue opening at the first event and a main with ``deploy = "altitude"`` (or a main alone, falling free
    to its altitude)."""
    raw = data.get("recovery")
    if raw is None:
        return None, None
    if isinstance(raw, dict):
        return kept_parts.part(_recovery, table(raw, where, RECOVERY_KEYS)), None
    devices = [kept_parts.part(_recovery, table(r, f"{where}[{i}]", RECOVERY_KEYS))
               for i, r in enumerate(_array(data, "recovery", file, where))]
    mains = [i for i, d in enumerate(devices) if d.deploy == "altitude"]
    if len(devices) > 2 or len(devices) == 2 and len(mains) != 1:
        raise InputError(file, where, "give one device, or two for a dual deploy: a drogue and a main with "
                                      "deploy = \"altitude\" and its deploy_altitude")
    if not devices:
        return None, None
    if len(devices) == 1:
        return devices[0], None
    return devices[mains[0]], devices[1 - mains[0]]


def parts(data: dict, table, base: Path, partial: Rocket, file: str, where: str = "") -> dict:
    """Everything on a body (``partial``, whose aft end is where fins and motor sit by default): the fin sets,
    masses, motor, recovery, lugs, tube fins and pods, as ``Rocket`` fields; ``where`` as for ``_loose_parts``."""
    raw_fins = _array(data, "fins", file, where + "fins")
    limits.check_count("fin_sets", len(raw_fins), file, where + "fins")
    fins = tuple(kept_parts.part(_fins, table(f, f"{where}fins[{i}]", FIN_KEYS), partial)
                 for i, f in enumerate(raw_fins))
    masses, motor, recovery, drogue = _loose_parts(data, table, base, partial.length, file, where)
    lugs = tuple(kept_parts.part(_lug, table(g, f"{where}lug[{i}]", LUG_KEYS), partial.length)
                 for i, g in enumerate(_array(data, "lug", file, where + "lug")))
    _lugs_apart(lugs, file, f"{where}lug")
    tube_fins = tuple(kept_parts.part(_tube_fins, table(g, f"{where}tube_fins[{i}]", TUBE_FIN_KEYS), partial)
                      for i, g in enumerate(_array(data, "tube_fins", file, where + "tube_fins")))
    pods = tuple(_pod(table(g, f"{where}pod[{i}]", POD_KEYS), table, partial)
                 for i, g in enumerate(_array(data, "pod", file, where + "pod")))
    return dict(fins=fins, masses=masses, motor=motor, recovery=recovery, drogue=drogue, lugs=lugs,
                tube_fins=tube_fins, pods=pods, incomplete=overlaps(fins, tube_fins, pods, file, where, partial.body,
                                                                    table({}, "units", set()).length_unit))


def parts_sized(data: dict, table, base: Path, partial: Rocket, file: str, where: str = "",
                top: dict | None = None) -> dict:
    """``parts`` on ``partial``'s body; a file read in metres for want of a length unit (``top``: the file's top
    level, where ``data`` is a stage's table) is checked first against the body's length and its motor's bore
    (``plausibility.units_missing``): a size no rocket has, or a motor far from its bore where another unit fits
    both, means every number was written in another unit."""
    top = data if top is None else top
    metres = in_metres_unsaid(top)
    bevelled = _bevelled(data, where)
    if bevelled:   # (the file's own section read first: a misspelt one is answered as such)
        section = _Table(top, "", file, TOP_KEYS, "m", "kg").text("fin_section", choices=FIN_SECTIONS,
                                                                   spellings=SECTION_SPELLINGS)
        _bevels_on_wedges(bevelled, section, file)
    try:
        placed = parts(data, table, base, partial, file, where)
    except InputError:   # a part refused in a rocket read in the wrong unit: the unit is the slip
        if metres:
            _units_unsaid(top, file, partial.body)
        raise
    if metres:
        _units_unsaid(top, file, partial.body, placed["motor"])
    return placed


def _bevelled(data: dict, where: str) -> list[tuple[str, dict]]:
    """(its name, its table) of each ``[[fins]]`` table on the body or a pod of ``data`` that gives a ``bevel``."""
    def arrays(table, name):
        raw = table.get(name) if isinstance(table, dict) else None
        return list(enumerate(raw)) if isinstance(raw, list) else []
    found = [(f"{where}fins[{i}]", f) for i, f in arrays(data, "fins")]
    found += [(f"{where}pod[{k}].fins[{i}]", f) for k, pod in arrays(data, "pod") for i, f in arrays(pod, "fins")]
    return [(name, f) for name, f in found if isinstance(f, dict) and "bevel" in f]


def _bevels_on_wedges(bevelled: list, section: str | None, file: str) -> None:
    """A fin set's ``bevel`` (the chordwise length of a sharpened edge) where its section, the file's ``section``
    (its own is answered by ``_fins``), is not a wedge: the drag would leave the bevel out unsaid."""
    for name, fins in bevelled:
        if "fin_section" not in fins and section != "wedge":
            raise InputError(file, f"{name}.bevel", f"a bevel is a wedge section's, and these fins' section is the "
                             f"design's {section or 'rounded (the default)'}: give fin_section = \"wedge\" (or "
                             "leave the bevel out)")
