"""A mass component named like a motor ("Estes C6-5 motor", "D12-0", "engine"): a motor modelled as a mass, as
users do when a motor is not in OpenRocket's database, or one left in after the real motor went into the mount.
OpenRocket counts both, and so does windtunnel, so the one the user did not mean is said: beside a motor flown, its
mass counted twice over (the simple rocket with a 24.5 g "Estes C6-5 motor" beside its C6: 93.8 g and 1.40 cal,
69.3 g without that mass); with none, a mass that flies no thrust, and the --motor the "no motor" line offers would
count it twice."""
from __future__ import annotations

import re

# A motor's designation with its delay or plug (NAR/TRA: impulse class, average thrust, propellant letters, delay,
# Estes' T of a mini motor: "C6-5", "H128W-14", "B6-P", "1/2A3-4T"), or the words themselves, not a part of the
# motor's mount ("motor block", "engine hook")
DESIGNATION = re.compile(r"(?<![\w/])(?:1/[248])?[A-O]\d{1,4}[A-Z]{0,3}-(?:\d{1,2}|P)T?\b", re.IGNORECASE)
WORD = re.compile(r"\b(?:motor|engine|reload)s?\b(?!\s*(?:block|mount|tube|hook|retainer|clip|adapter|bay|"
                  r"casing|case|closure|stop|holder))", re.IGNORECASE)
# A place in the airframe a designation-like label numbers ("Bay A2-1", "Section B2-3", "A1-2 tube"): a label
PLACE = (r"(?:bay|section|compartment|station|tube|ring|cell|deck|sled|coupler|bulkhead|payload|avionics|part|zone|"
         r"level|frame|panel|slot)")
PLACE_BEFORE, PLACE_AFTER = re.compile(rf"\b{PLACE}\s*$", re.IGNORECASE), re.compile(rf"^\s*{PLACE}\b", re.IGNORECASE)


def named_like_a_motor(name: str) -> bool:
    """Whether a mass component's ``name`` names a motor (not a part of its mount, nor a place numbered like one)."""
    if WORD.search(name):
        return True
    return any(not (PLACE_BEFORE.search(name[:m.start()]) or PLACE_AFTER.match(name[m.end():]))
               for m in DESIGNATION.finditer(name))


def sentences(masses: list[tuple[str, float]], motor) -> list[str]:
    """The warning for each (name, kg) of the mass components named like a motor, beside ``motor`` (the
    MotorMount flown, None: no motor)."""
    out = []
    for name, mass in masses:
        if motor is not None:
            flown = f"{motor.motor.manufacturer} {motor.motor.designation}".strip()
            out.append(f"mass component '{name}' ({1000 * mass:.3g} g) is named like a motor, beside the {flown} "
                       "this configuration flies: both are counted, as OpenRocket counts them; if the mass stands "
                       "for the motor, delete it (the motor's mass is otherwise counted twice, and the CG with it)")
        else:
            out.append(f"mass component '{name}' ({1000 * mass:.3g} g) is named like a motor: a mass flies no "
                       "thrust; put the motor in the motor mount in OpenRocket, and delete the mass (with --motor "
                       "it would be counted twice)")
    return out
