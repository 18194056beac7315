"""How to turn a real model on its pin for the pivot test: the fins as the side view is drawn, the pin upright in it.

The model swings in the plane square to the pin, and the crossflow lies in that plane: the side view the answers use
(aero/lateral.py: the roll whose centre of lateral area is furthest forward; 45° for 4 fins) is the crossflow's,
seen from the side with the pin upright in it, so the view's vertical is the pin. A fin at roll ψ from it lies at
acos|cos ψ| to the pin: 0° along it (drawn at its full span, broadside to the crossflow: its plate's |cos ψ| and
Barrowman's sin²φ = cos²ψ, aero/alpha.shadow_roll, both full), 90° square to it (edge-on in the view, in the swing
plane, lifting nothing). At another roll the fins' crossflow shadow, and so the high-α CP, is another (0.5 caliber
for a 4-fin rocket at 0° instead of 45°).
"""
from __future__ import annotations

import math
from collections import Counter

from ..aero.lateral import turns_with_roll

WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight")


# Fin sets whose roots start within this share of the root chord stand at one station (inputs/mesh/fins.STAGGER)
ONE_STATION = 0.05


def _count(n: int) -> str:
    return WORDS[n] if n < len(WORDS) else str(n)


def shown(deg: float) -> float:
    """An angle as said: whole degrees, but to a tenth where it lies a quarter degree or more from a whole one
    (``--roll 45.5``: 45.5, its fins 44.5 and 45.5 to the pin, not a "46°" roll of fins "at 44°, 45° and 46°"; a
    mesh's measured 44.9° roll stays 45°)."""
    tenth = round(deg, 1)
    return float(round(tenth)) if abs(tenth - round(tenth)) < 0.25 else tenth


def degrees(deg: float) -> str:
    """``shown``, with its degree sign: "45°", "45.5°"."""
    return f"{shown(deg) + 0.0:g}°"


def fins_to_pin(sets, roll: float) -> str:
    """The fins of the sets at one station at the side view's ``roll`` (rad), said against the pin: "every fin at 45°
    to the pin", "one fin along the pin, two at 60° to it"."""
    angles = Counter(shown(math.degrees(math.acos(min(abs(math.cos(psi)), 1.0))))
                     for fins in sets for psi in fins.fin_angles(roll))
    said = []
    for deg, n in sorted(angles.items()):
        where = "along" if deg == 0 else "square to" if deg == 90 else f"at {degrees(deg)} to"
        said.append((n, where))
    if len(said) == 1:
        n, where = said[0]
        return f"{'every fin' if n > 1 else 'its fin'} {where} the pin"
    first = f"{_count(said[0][0])} fin{'s' if said[0][0] > 1 else ''} {said[0][1]} the pin"
    return ", ".join([first] + [f"{_count(n)} {where} it" for n, where in said[1:]])


def pin_roll(rocket, roll: float, view: str | None = "on the cutout") -> str:
    """How a real model is turned about its length on the pin, as a clause ("" where roll changes nothing): its fins
    seen from the side, the pin upright, as ``view`` shows them (None: at the roll), the roll named and where the fins
    then lie against the pin."""
    if not turns_with_roll(rocket):
        return ""
    # Sets at one station are one ring of fins on the pin (a mesh's fins of two sizes, split into a set per size:
    # 3 + 3 interleaved were said as "one fin at 10° to the pin, one at 50°, one at 70°", three of the six).
    rings: list[list] = []
    for fins in rocket.fins:
        ring = next((r for r in rings if abs(fins.x_root_le - r[0].x_root_le)
                     <= ONE_STATION * max(fins.root_chord, r[0].root_chord)), None)
        if ring is None:
            rings.append([fins])
        else:
            ring.append(fins)
    said = {}   # per station, named only where the rings lie differently
    for sets in rings:
        said.setdefault(fins_to_pin(sets, roll), sets[0].name)
    fins = "" if not said else f": {next(iter(said))}" if len(said) == 1 else \
        ": " + "; ".join(f"{name}, {text}" for text, name in said.items())
    deg = degrees(math.degrees(roll))
    look = f"look as {view} (a {deg} roll{fins})" if view else f"are at a {deg} roll{fins}"
    return f"turn it about its length so that, seen from the side with the pin upright, its fins {look}"
