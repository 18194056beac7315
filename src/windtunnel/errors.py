"""The one exception for a user's bad input; the CLI turns it into a single line and exit code 2."""
from __future__ import annotations

import re

MAX_PART = 240      # characters of a file name or field shown (a 2 MB name must not flood the terminal)
MAX_MESSAGE = 600   # of the message: ours, with its remedy at the end, may quote the user's words
# The command line's exit code for a bug in windtunnel (0: done, go with --check; 1: not go with --check; 2: a
# mistake in the input)
INTERNAL_ERROR = 3
# ... and for Ctrl-C: the shell's 128 + SIGINT, never 1, which a script reads as "not go"
INTERRUPTED = 130
# C0 controls (newline, escape, BEL, NUL, …), DEL and C1 controls: never written raw to a terminal.
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def printable(text: str, limit: int | None = None) -> str:
    """``text`` with every control character shown as an escape (``\\n``, ``\\x1b``), cut to ``limit``."""
    text = _CONTROL.sub(lambda m: repr(m.group())[1:-1], str(text))
    if limit is not None and len(text) > limit:
        text = text[:limit - 1] + "…"
    return text


class InputError(Exception):
    """Bad input: names the file, the field and what is wrong."""

    def __init__(self, file: str, field: str, message: str):
        self.file, self.field, self.message = str(file), field, message
        super().__init__(self.line())

    def __reduce__(self):   # rebuilt from its three parts when it crosses to or from a Dask worker
        return InputError, (self.file, self.field, self.message)

    def line(self) -> str:
        """One line, whatever the file, field or message hold (control characters escaped, long parts cut)."""
        parts = [(p, limit) for p, limit in ((self.file, MAX_PART), (self.field, MAX_PART),
                                             (self.message, MAX_MESSAGE)) if p]
        return ": ".join(printable(p, limit) for p, limit in parts)


class UnitWarning(UserWarning):
    """A number of the Python API read in one unit where the caller may have meant another (a bare mass read in
    grams, an α grid in radians that reads as degrees too): what it was read as, and how to say the other."""


class NotCovered(ValueError):
    """A case the methods here do not cover (fins too stubby for a fin CP at that Mach, a staging event not
    flown): said as the reason a result is not given, never guessed."""


class TooFast(NotCovered):
    """A flight past the highest Mach the aerodynamics and drag cover (flight.max_mach.too_fast says why): a limit
    of the methods, not a bug, so a study's row says it is not assessed and a dispersion counts it incomplete."""
