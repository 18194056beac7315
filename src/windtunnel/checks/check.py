"""The row of a go / no-go (``Check``: pass | warn | fail | info with one sentence, its JSON row), its words
made when first read, and a plausibility finding said as one."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ..sentences import capitalised


@dataclass(frozen=True, init=False)
class Check:
    name: str
    status: str                 # pass | warn | fail | info
    value: str                  # as shown: "20.8 m/s", "tumbles"
    limit: str                  # as shown: "≥ 15 m/s", "before landing"
    number: float | None        # the value as a number, in ``unit`` (None: a word, not a number)
    bound: float | None         # the limit as a number, in ``unit`` (None: no numeric limit)
    unit: str                   # "cal", "m/s", "s", "deg", "m", "" (a ratio)
    message: str
    comparison: str | None = None   # what the limit demands (None: as the limit's sign says, "≥ 1 cal")
    # where ``bound`` only warns, the value past which it fails, in ``unit`` (a high-power rocket's canopy opening:
    # "≤ 25 m/s (no-go > 30)"); None: ``bound`` is the one limit
    fail_bound: float | None = None
    # margin_in_wind in turbulence: the margin at the stated gust and the seeded flight's (checks._at_gust; the
    # JSON row's ``gust`` object, docs/json.md); None otherwise
    gust: dict | None = None
    # a warning one of whose readings gives GO and the other NO-GO (``_reading_flips``): ready is then incomplete,
    # and the ready line leads with it (the JSON row's ``undecided``)
    undecided: bool = False

    def __init__(self, name: str, status: str, value: str, limit: str, number: float | None, bound: float | None,
                 unit: str, message: str, comparison: str | None = None, fail_bound: float | None = None,
                 gust: dict | None = None, undecided: bool = False):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: an assessment makes a
        # dozen checks, a sweep's every variant as many)
        self.__dict__.update(name=name, status=status, value=value, limit=limit, number=number, bound=bound,
                             unit=unit, message=message, comparison=comparison, fail_bound=fail_bound, gust=gust,
                             undecided=undecided)

    @classmethod
    def said(cls, name: str, status: str, number: float | None, bound: float | None, unit: str, texts,
             comparison: str | None = None, fail_bound: float | None = None) -> "Check":
        """A check whose words, ``texts()``: (value, limit, message) as shown, are worked out when first read: a
        sweep's row reads only its checks' names, statuses and numbers (every variant's dozen sentences and the
        digits that keep each number on its side of its limit, ``sided``, are a third of a row's checks). Not for
        a check that says it was not flown or not assessed (``NOT_FLOWN``, read without its words made)."""
        check = object.__new__(cls)
        check.__dict__.update(name=name, status=status, number=number, bound=bound, unit=unit, comparison=comparison,
                              fail_bound=fail_bound, gust=None, undecided=False, _texts=texts)
        return check

    def __getattr__(self, attr: str):
        """(Only asked for a field not set: the words of a check made by ``said``, worked out now.)"""
        found = self.__dict__
        if attr not in _WORDS:
            raise AttributeError(attr)
        texts = found.get("_texts")
        if texts is not None:
            value, limit, message = texts()
            found.update(value=value, limit=limit, message=message)
            found.pop("_texts", None)
        try:
            return found[attr]
        except KeyError:
            raise AttributeError(attr) from None

    def __getstate__(self) -> dict:
        """Its fields, the words worked out (pickled or copied: what works them out is neither)."""
        if "_texts" in self.__dict__:
            self.__getattr__("value")
        return dict(self.__dict__)

    def to_dict(self) -> dict:
        """The JSON row (docs/json.md): ``value`` and ``limit`` as numbers with their ``unit`` and the
        ``comparison`` the limit makes; the shown words as ``value_text`` / ``limit_text`` only where a
        number cannot say it (a word such as "tumbles", an unbounded crosswind, a geometry finding); ``fail_limit``
        where ``limit`` only warns and a value past another fails (a high-power rocket's canopy opening above 30
        m/s, beside its 25)."""
        out = {"name": self.name, "status": self.status, "value": self.number, "limit": self.bound,
               "unit": self.unit,
               "comparison": (self.comparison or _comparison(self.limit)) if self.bound is not None else None}
        if self.number is None or not math.isfinite(self.number):
            out["value_text"] = self.value
        if self.bound is None and self.limit:
            out["limit_text"] = self.limit
        if self.fail_bound is not None:
            out["fail_limit"] = self.fail_bound
        if self.gust is not None:
            out["gust"] = self.gust
        if self.undecided:
            out["undecided"] = True
        out["message"] = self.message
        return out


_WORDS = ("value", "limit", "message")   # a Check's fields that ``Check.said`` works out when first read


def _comparison(limit: str) -> str | None:
    """What a limit as shown demands: "≥ 1 cal" → "at_least", "≤ 6 m/s" → "at_most", "±1 s" → "within"."""
    return {"≥": "at_least", "≤": "at_most", "±": "within"}.get(limit.strip()[:1])


def _ordered(margin: float) -> float:
    """A margin as it ranks: one that is not a number (no restoring force at all) is the worst."""
    return margin if math.isfinite(margin) else -math.inf


def _of_finding(f, message: str | None = None) -> Check:
    """A plausibility finding (plausibility.review's, motor_curve's) as a check, its ``message`` (default the
    finding's) a sentence."""
    return Check.said(f.name, f.status, f.number, f.bound, f.unit,
                      lambda: (f.value, f.limit, _sentence(message or f.message)), f.comparison)


def _reading_flips(f, shown: float | None, required: float) -> Check:
    """A finding as a check (``_of_finding``), judged by its other reading (``Finding.lowers``): where the launch
    margin ``shown`` passes the ``required`` one and that reading's (shown − lowers) does not, the verdict rests on
    which is right. A margin known to be overstated (a step's lift) fails; an ambiguous reading (a span tip to tip,
    a mass in another unit) leaves ready incomplete, its warning first on the ready line."""
    if f.lowers is None or shown is None or not (shown >= required > shown - f.lowers) or f.status == "fail":
        return _of_finding(f)
    below = f"below the {required:g} cal required"
    said = f"{f.message}; that is {below}" if "the launch margin is" in f.message else (
        f"{f.message}: read so, the launch margin is {shown - f.lowers:.2f} cal, {below}")
    if not f.undecided:
        return _of_finding(replace(f, status="fail"), said)
    # (a finding only said, an info, warns where its other reading flips the verdict: a span of 2.5–3 diameters)
    check = _of_finding(replace(f, status="warn") if f.status == "info" else f,
                        f"One reading of the design is GO, the other NO-GO: {said}")
    check.__dict__["undecided"] = True
    return check


def _sentence(text: str) -> str:
    """``text`` as a sentence: capitalised (a first word naming a file kept as written) and ended."""
    return capitalised(text) + ("" if text.endswith((".", "?")) else ".")


def _cal(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{x:.2f} cal"


def _read(words) -> str:
    """Words as given, or made now by what was given to make them when read (``Check.said``)."""
    return words() if callable(words) else words
