"""Ejection delays as motor files write them, and as a person reads them.

RASP writes ``4-7-10`` and RockSim ``4,7,10`` (either is read in either format); a plugged motor (no
ejection charge) is ``P``, and RockSim files (and the thrustcurve.org database) write it as ``100`` or
``1000`` seconds. AeroTech's ``S-M-L`` (short, medium, long) are adjustable delays whose seconds differ
from motor to motor and the file does not give: kept as the letters, never read as seconds nor as plugged.
Inside windtunnel a delay is a number of seconds as a string, ``"P"``, or one of those letters.
"""
from __future__ import annotations

import math
import re

from ..errors import InputError

PLUGGED = "P"
PLUGGED_SECONDS = 100.0    # RockSim's "100"/"1000": no delay charge at all
UNTIMED = ("S", "M", "L")   # AeroTech's short, medium and long delays: seconds not given


def normalise_delays(raw) -> tuple[str, ...]:
    """Delays in seconds (``"4"``, ``"6.5"``), ``"P"`` for plugged, without repeats, in ascending order."""
    out = set()
    for text in raw:
        text = str(text).strip()
        if not text:
            continue
        if text.upper() in (PLUGGED, *UNTIMED):
            out.add(text.upper())
            continue
        try:
            value = float(text)
        except ValueError:
            continue
        out.add(PLUGGED if value >= PLUGGED_SECONDS else f"{value:g}")
    return tuple(sorted(out, key=_order))


def _order(delay: str) -> tuple:
    """Seconds in order, then S, M, L, then P."""
    if delay == PLUGGED:
        return 2, 0.0
    return (1, UNTIMED.index(delay)) if delay in UNTIMED else (0, float(delay))


def seconds(delays) -> list[float]:
    """The delays that are seconds (not "P", not AeroTech's letters)."""
    return [float(d) for d in delays if d != PLUGGED and d not in UNTIMED]


def untimed(delays) -> bool:
    """Whether ``delays`` are only AeroTech's letters (or plugged): a charge whose seconds no one gave."""
    return any(d in UNTIMED for d in delays) and all(d in UNTIMED or d == PLUGGED for d in delays)


def read_delays(text: str, source: str, field: str) -> tuple[str, ...]:
    """A motor file's delays field, normalised: RASP's ``4-7-10`` or RockSim's ``4,7,10`` in either format (a
    hand-written file mixes them), ``5s``, ``P`` or ``Plugged``, AeroTech's ``S-M-L``. A field none of whose
    parts is a delay ("-") is an InputError naming it: read as no delays, the motor would fly as plugged."""
    parts = [p for p in re.split(r"[,;\-\s]+", text.strip()) if p]
    read = [_one_delay(p) for p in parts]
    if text.strip() and not any(read):
        raise InputError(source, field, f"{text.strip()[:30]!r} is not a list of delays: write seconds as "
                                        "4-7-10 (RASP) or 4,7,10 (RockSim), P for plugged, 0 for a booster")
    return normalise_delays(d for d in read if d)


def _one_delay(text: str) -> str | None:
    """One delay as ``normalise_delays`` reads it ("5s" is 5, "Plugged" is P), or None if it is none."""
    text = re.sub(r"(?i)(?<=\d)\s*(s|sec|seconds?)$", "", text)
    if text.upper() in (PLUGGED, "PLUGGED"):
        return PLUGGED
    if text.upper() in UNTIMED:
        return text.upper()
    try:
        return text if math.isfinite(float(text)) else None
    except ValueError:
        return None


def delays_text(delays) -> str:
    """``4, 7, 10 s``, ``P (plugged)``, ``0, 2 s or P``: how a person reads a motor's delays."""
    seconds = [d for d in delays if d != PLUGGED and d not in UNTIMED]
    letters = [d for d in delays if d in UNTIMED]
    text = f"{', '.join(seconds)} s" if seconds else ""
    if letters:
        text = ", ".join([text] * bool(text) + [f"{'-'.join(letters)} (seconds not given)"])
    if PLUGGED in delays:
        text = f"{text} or P" if text else "P (plugged)"
    return text or "—"
