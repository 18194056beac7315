"""A bare mesh's CG is an assumption: the triangles give the rocket's shape, not how it is built (solid,
a thin printed shell, a tube with a solid nose…), and the CG, so the margin, depends on that.

Without a measured balance point (``--cg``), a 3D-print model (``--wall``) or one declared solid material
(``--material`` / ``--density``) the mesh's mass is only assumed, and ``Rocket.incomplete`` says so with the
rocket's launch CG (its ``--with`` masses and motor included) in readings that bracket it.
"""
from __future__ import annotations

import dataclasses

from ... import mass, units
from ...model import AssumedCG, MassItem, Rocket

# The thin printed shell reading: Cura's default wall (two 0.4 mm lines), no infill. Its CG is the surface's
# own, the farthest aft a print of the shape puts it; the wall sets its weight against the motor's.
NOMINAL_WALL = 0.8e-3
REMEDY = "give --cg (measured), --wall and --infill (a 3D print) or --material (one solid material)"


def assume(rocket: Rocket, item: MassItem, readings: tuple[tuple[str, MassItem], ...], why: str,
           remedy: str = REMEDY) -> Rocket:
    """``rocket`` with ``item`` (one of its masses) marked as an assumption: its reason in ``incomplete``."""
    return restate(dataclasses.replace(rocket, assumed_cg=AssumedCG(item, readings, why, remedy)))


def restate(rocket: Rocket) -> Rocket:
    """The reason said again for the rocket as it is now (after ``--motor`` replaced its motor, say)."""
    a = rocket.assumed_cg
    if a is None:
        return rocket
    unit = rocket.length_unit

    def balance(piece: MassItem) -> str:
        masses = tuple(piece if m is a.item else m for m in rocket.masses)
        x = mass.at_time(dataclasses.replace(rocket, masses=masses)).cg
        return f"{units.to(x, unit):.4g} {unit}"
    said = ", ".join(f"{how}{' the rocket balances' if i == 0 else ''} at {balance(piece)}"
                     for i, (how, piece) in enumerate(a.readings))
    reason = f"the CG is not known: {a.why} ({said}); {a.remedy}"
    kept = tuple(r for r in rocket.incomplete if r != a.reason)
    return dataclasses.replace(rocket, assumed_cg=dataclasses.replace(a, reason=reason), incomplete=kept + (reason,))
