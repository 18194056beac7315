"""A delay given beside a designation that names one: a design's [motor] ``delay`` beside its ``designation``, or
fly's --delay beside its --motor, read the same way in both, and refused in the same words.

A designation naming a plugged motor ("C6-P": no ejection charge) or another fixed delay ("C6-5" with 7 s) beside
it is two values for one thing, refused. AeroTech's "A" ("H128W-14A") and Cesaroni's ("K711-WH-18A") is an
adjustable delay: the longest, which the flyer drills shorter (AeroTech's delay drilling tool, Cesaroni's delay
adjustment tool), never longer; a shorter delay beside it is that motor drilled down and is flown so.
A delay given as "P" (``delay = "P"``, ``--delay P``) flies the motor with no charge: a reload's forward closure
plugged for electronic deployment (the case its .rse file gives), or a motor sold plugged; a single-use motor made
only with delays cannot be. Each refusal's advice names only inputs the tool takes: the alternatives are looked up
before they are offered.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable

from .delays import PLUGGED, delays_text, seconds

PLUGGED_NAMED = re.compile(r"-\s*P\s*$", re.IGNORECASE)
ADJUSTABLE_NAMED = re.compile(r"-(?P<seconds>\d+(?:\.\d+)?)A$", re.IGNORECASE)   # "-14A": 14 s, drilled shorter


@dataclass(frozen=True)
class Wording:
    """How the input names a motor and its delay: a design's fields, or fly's options."""
    option: bool   # --motor/--delay (True) or designation/delay (False)
    stage: int | None = None   # a staged fly's --motor STAGE=MOTOR (its --delay is stage 1's)

    def motor(self, designation: str) -> str:
        if not self.option:
            return f'designation = "{designation}"'
        return f"--motor {designation}" if self.stage is None else f"--motor {self.stage}={designation}"

    def alone(self, designation: str) -> str:
        return f"{self.motor(designation)} alone"

    def plugged(self, designation: str) -> str:
        return f"{self.motor(designation)} --delay P" if self.option else f'{self.motor(designation)} with delay = "P"'

    def with_delay(self, designation: str, delay: float) -> str:
        return f"{self.motor(designation)} --delay {delay:g}" if self.option else \
            f'{self.motor(designation)} with delay = {delay:g}'


DESIGN = Wording(option=False)
OPTION = Wording(option=True)


def adjustable_seconds(designation: str) -> float | None:
    """The longest delay an adjustable one's designation names ("H128W-14A", "K711-WH-18A": 14, 18), else None."""
    m = ADJUSTABLE_NAMED.search(designation.strip())
    return float(m["seconds"]) if m else None


def with_named_adjustable(motor):
    """``motor`` adjustable (``Motor.adjustable``: made with every delay up to its longest) where its own file's
    designation names an adjustable delay and the file lists no other: thrustcurve.org's AeroTech G125T-14A,
    G25W-10A, H115DM-14A, I500T-14A and K456DM-14A list only their 14 (10) s, the delay AeroTech ships for its
    drilling tool. A file that lists the settings ("24-E22-SS-13A": 13-10-8-6-4, Cesaroni's adjustment tool's) is
    offered them as listed. As its file reads it, "G125T-10" was refused (no 10 s delay) and "G125T-14A" judged
    as if no shorter delay could be had."""
    from dataclasses import replace
    longest = adjustable_seconds(motor.designation)
    if longest is None or motor.adjustable is not None or any(s != longest for s in seconds(motor.delays)):
        return motor
    return replace(motor, adjustable=longest)


def plugged_only(motor) -> bool:
    """Whether ``motor`` is sold plugged only ("C6-P" as found, the AeroTech D2.3): no charge to fire a delay."""
    return bool(motor.delays) and all(d == PLUGGED for d in motor.delays)


PLUGGED_WORDS = ("P", "PLUGGED")   # a delay given as plugged: a design's delay = "P", fly's --delay P
FLOWN_PLUGGED = ("reloadable", "hybrid")   # the cases (Motor.case) flown with no charge by choice: a reload's
# forward closure plugged for electronic deployment (AeroTech RMS, Cesaroni Pro), a hybrid's


def plugged_word(value) -> bool:
    """Whether ``value`` gives a delay as plugged ("P", "plugged", any case)."""
    return isinstance(value, str) and value.strip().upper() in PLUGGED_WORDS


def as_plugged(motor, name: str = ""):
    """``motor`` flown plugged, with no ejection charge (its delays "P"): one sold plugged, a reload or a hybrid (flown
    so for electronic deployment; its case, where its file gives none, the bundled motor's of its name:
    ``motors.catalogued_case``), or one whose case no file gives, then with the assumption said (``Motor.assumed``);
    ValueError naming a single-use motor made only with delays, which cannot be.
    ``name``: the motor as written ("J350W-P")."""
    from dataclasses import replace
    from .motors import catalogued_case
    name = name or motor.designation
    if PLUGGED in motor.delays:
        return replace(motor, delays=(PLUGGED,))
    case = catalogued_case(motor)   # (a motor file's .eng gives none: the bundled motor of its name may)
    if case in FLOWN_PLUGGED:
        return replace(motor, delays=(PLUGGED,), case=case)
    if case:
        raise ValueError(f"the {motor.designation} is a {case} motor made with {delays_text(motor.delays)} "
                         "delays, not plugged: only a reload's forward closure (or a motor sold plugged) has no charge")
    said = (f"{name}: the {motor.designation}'s file does not say whether it is a reload: flown plugged (no ejection "
            "charge) as a reload with a plugged forward closure; a single-use motor made only with delays "
            f"({delays_text(motor.delays)}) cannot be")
    return replace(motor, delays=(PLUGGED,), assumed=said)


def plugged_beside(designation: str | None, named: float | None, motor, wording: Wording):
    """``motor`` flown plugged for a delay given as "P" beside ``designation`` (naming the delay ``named``, or None;
    None: a motor file's, no designation given): one naming a delay ("C6-5", "H128W-14A") is two values for one
    thing, refused; else ``as_plugged``'s, its refusal in the words of the input."""
    text = (designation or "").strip()
    longest = adjustable_seconds(text) if text else None
    if named is not None or longest is not None:
        base = ADJUSTABLE_NAMED.sub("", text) if longest is not None else re.sub(r"-[^-]*$", "", text)
        try:   # the same motor plugged is offered only where it can be
            as_plugged(motor)
            offer, why = f", or {wording.plugged(base)}", ""
        except ValueError as exc:
            offer, why = "", f"; {exc}"
        raise ValueError(f"P, but {wording.motor(text)} names a {named if named is not None else longest:g} s delay: "
                         f"give one ({wording.alone(text)}{offer}){why}")
    try:
        return as_plugged(motor, text)
    except ValueError as exc:
        raise ValueError(f"P, but {exc}") from None


def beside(designation: str, named: float | None, given: float, motor, wording: Wording,
           find: Callable | None = None) -> tuple[float, float | None]:
    """(the delay flown, the seconds it is drilled down from, or None) of a delay ``given`` beside ``designation``
    (which names the delay ``named``, or None) of ``motor``; ValueError with the words of a refusal. ``find``:
    ``motors.find`` for the designation's maker, to check the advice offered (None: a motor file's, none but the
    designation alone offered)."""
    from .motor_names import hyphens
    text = hyphens(designation.strip())   # (a dash pasted for its hyphen: "C6–5", as motors.find reads it)
    if PLUGGED_NAMED.search(text) or plugged_only(motor):
        offer = [wording.alone(text)] + _with_delay(motor.designation, given, wording, find)
        raise ValueError(f"{given:g} s, but {wording.motor(text)} names a plugged motor (no ejection charge): give "
                         f"one of them ({', or '.join(offer)})")
    longest = adjustable_seconds(text)
    if longest is not None:
        if given <= longest:
            return given, (longest if given < longest else None)
        offer = [wording.with_delay(text, longest)] + _longer_reload(text, given, motor, wording, find)
        raise ValueError(f"{given:g} s, but {wording.motor(text)} names an adjustable {longest:g} s delay, which is "
                         f"drilled shorter, never longer: give {longest:g} s or less ({', or '.join(offer)})")
    if named is not None and named != given:
        offer = (_with_delay(text.replace(f"-{named:g}", f"-{given:g}"), None, wording, find, expect=given)
                 + _with_delay(motor.designation, given, wording, find)) or [wording.alone(text)]
        raise ValueError(f"{given:g} s, but {wording.motor(text)} names a {named:g} s delay: give one "
                         f"({', or '.join(offer)}){_made_with(motor)}")
    return given, None


def _made_with(motor) -> str:
    shown = delays_text(motor.delays)
    return f"; the {motor.designation} is made with {shown}" if motor.delays and shown != "—" else ""


def _with_delay(designation: str, delay: float | None, wording: Wording, find, expect: float | None = None) \
        -> list[str]:
    """[how to write ``designation`` with ``delay`` (None: the designation alone, naming ``expect``)], if ``find``
    takes it (naming no other delay, not plugged) and its motor can be made with it (a delay no longer than its
    longest: a longer one is analyze's no-go, checks.delay_not_made), else []."""
    if find is None or PLUGGED_NAMED.search(designation):
        return []
    try:
        motor, named = find(designation)
    except KeyError:
        return []
    if delay is None:
        return [wording.alone(designation)] if named == expect else []
    made = seconds(motor.delays)
    if named is not None or adjustable_seconds(designation) is not None or not made or delay > max(made):
        return []
    return [wording.with_delay(designation, delay)]


def _longer_reload(text: str, given: float, motor, wording: Wording, find) -> list[str]:
    """[the same motor's adjustable reload with the shortest delay at least ``given``, drilled to it], if the
    bundled motor offers one and ``find`` takes its name."""
    if find is None:
        return []
    for longer in sorted(s for s in seconds(motor.delays) if s >= given):
        name = ADJUSTABLE_NAMED.sub(f"-{longer:g}A", text)
        try:
            find(name)
        except KeyError:
            continue
        return [wording.with_delay(name, given) if longer > given else wording.alone(name)]
    return []
