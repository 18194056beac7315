"""A motor given as a file: a RASP ``.eng`` or a RockSim ``.rse`` (thrustcurve.org publishes both), read
through ``files.py`` (a folder, a FIFO or a huge file is one clear error), or a bundled file by its name."""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from ..errors import InputError
from ..model import Motor
from . import files
from .motors import bundled_file, only_motor, parse_eng

SUFFIXES = (".eng", ".rse")


def load(path: str | Path) -> Motor:
    """The one motor of the file at ``path``; a bare file name not found there is the bundled file of that
    name ("AeroTech_G80.eng", as a design file's ``[motor] file`` has always found it)."""
    return only_motor(load_all(path), str(path))


def load_all(path: str | Path) -> list[Motor]:
    """Every motor of the file at ``path`` (a RASP file may hold several), found as ``load`` finds it."""
    path = Path(path)
    if not path.exists() and path.name == str(path) and path.suffix.lower() in SUFFIXES:
        path = bundled_file(path.name) or path
    if path.exists():
        files.regular(path, "motor file")     # a folder or a FIFO said as such, before its name is judged
    if path.suffix.lower() not in SUFFIXES:
        raise InputError(str(path), "", "not a motor file: give a RASP .eng or a RockSim .rse file (thrustcurve.org "
                                        "publishes both)" + files.added_txt(path, SUFFIXES))
    return list(_parsed(files.read_bytes(path, "motor file"), str(path), path.suffix.lower() == ".rse"))


@lru_cache(maxsize=8)
def _parsed(data: bytes, source: str, rse: bool) -> tuple[Motor, ...]:
    """The motors of a file's bytes. A sweep reads its design's motor file in every variant: the file is read
    each time (a changed file is seen), and bytes already parsed are not parsed again (Motors are frozen)."""
    if rse:
        from .rse import parse_rse
        files.refuse_disguised(data, source, "motor file")   # XML read as bytes (a .eng's decode checks it)
        return tuple(parse_rse(data, source))
    return tuple(parse_eng(files.decode(data, source, "motor file", lenient=True), source))


def looks_like_a_file(spec: str) -> bool:
    """Whether a ``--motor`` value names a file rather than a designation: it exists, ends in a file suffix
    (".eng", ".txt"; a designation never does) or holds a path separator other than a fractional class's
    ("1/2A6-2" and "Estes 1/4A3-3T" are designations)."""
    import re
    text = spec.strip()
    if Path(text).exists() or re.search(r"\.[A-Za-z][A-Za-z0-9]*$", text):
        return True
    without_class = re.sub(r"(?<![\w/])1/\d+A", "", text, flags=re.IGNORECASE)
    return "/" in without_class or "\\" in without_class
