"""A number shown beside the limit it is judged by, with the digits that keep it on its own side: a value that
fails never prints as the limit it misses ("14.998 m/s" read "15.0 m/s, below the 15 m/s guideline"; a
thrust-to-weight of 4.9987 "5.0 … below 5"; a margin of 0.9996 "1.00 cal" beside its fail). Every check's value
and sentence, fly's text and the margin table show their numbers through it; JSON keeps the exact number."""
from __future__ import annotations

MORE = 4   # decimals beyond the fewest asked that may be added (0.9996 beside 1 needs 4 in all)


def sided(value: float, limit: float, least: int = 0, comparison: str | None = None) -> str:
    """``value`` to the fewest decimals (``least`` and up to ``MORE`` more) that show it on its side of ``limit``:
    "2.96" under 3, not "3.0"; "84.1" over 84, not "84". ``comparison`` is what passes ("at_least": a value at the
    limit passes, so one over it may read as the limit, one under may not; "at_most" the other way round; None:
    neither side may read as the limit). A value at the limit, or not finite, to ``least``; one no decimals part
    from it, as Python's shortest repr."""
    value = float(value)
    if value == limit or value != value or value in (float("inf"), float("-inf")):
        return f"{value:.{least}f}"
    over = value > limit
    may_meet = comparison == ("at_least" if over else "at_most")   # its side includes the limit
    for d in range(least, least + MORE + 1):   # (a loop, not a generator: every check's value comes through here)
        text = f"{value:.{d}f}"
        shown = float(text)
        if (shown > limit if over else shown < limit) or (may_meet and shown == limit):
            return text
    return repr(value)


def nearest(value: float, limits: tuple[tuple[float, str | None], ...], least: int = 0) -> str:
    """``sided`` the nearest of a check's several ``limits`` ((limit, comparison) each): a thrust-to-weight between
    "≤ 1 fails" and "≥ 5 passes", a landing between "≥ 1.5" and "≤ 6"."""
    limit, comparison = min(limits, key=lambda lc: abs(float(value) - lc[0]))
    return sided(value, limit, least, comparison)


def pair(value: float, limit: float, least: int = 0, comparison: str | None = None) -> tuple[str, str]:
    """(value, limit) to the fewest decimals, the same for both, that keep the value on its side of a limit that is
    itself no round number (a height against the height a canopy needs, 5.91 m against 5.93 m: not "5.9 m ≥ 5.9 m"
    for a fail). As ``sided`` otherwise."""
    value, limit = float(value), float(limit)
    if value == limit or not (abs(value) < float("inf") and abs(limit) < float("inf")):
        return f"{value:.{least}f}", f"{limit:.{least}f}"
    may_meet = comparison == ("at_least" if value > limit else "at_most")
    for d in range(least, least + MORE + 1):
        a, b = float(f"{value:.{d}f}"), float(f"{limit:.{d}f}")
        if (a > b if value > limit else a < b) or (may_meet and a == b):
            return f"{value:.{d}f}", f"{limit:.{d}f}"
    return repr(value), repr(limit)
