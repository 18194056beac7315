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
    at: dict[str, list[str]] = {}   # readings that agree are said together (walls thinner than the nominal
    for how, piece in a.readings:   # print's: the print is the solid)
        at.setdefault(balance(piece), []).append(how)
    said = ", ".join(f"{' and '.join(hows)}{' the rocket balances' if i == 0 else ''} at {x}"
                     for i, (x, hows) in enumerate(at.items()))
    reason = f"the CG is not known: {a.why} ({said}); {a.remedy}"
    kept = tuple(r for r in rocket.incomplete if r != a.reason)
    return dataclasses.replace(rocket, assumed_cg=dataclasses.replace(a, reason=reason), incomplete=kept + (reason,))


def balanced_at(rocket: Rocket, x: float, file: str = "", option: str = "--cg") -> Rocket:
    """The mesh's rocket with the mesh's own mass moved along the axis so that, ready to fly (its motor and
    the masses given with it in place), it balances at ``x``, a measured balance point: the moment balance
    m_mesh·Δx = M·(x − CG). Its mass and its inertia about its own CG stay; the assumed build no longer decides
    the CG (``Rocket.with_measured_cg``). A point the mesh's mass cannot reach inside the rocket is refused."""
    from ...errors import InputError
    item = rocket.mesh.item
    launch = mass.at_time(rocket)
    moved_x = item.x + (x - launch.cg) * launch.mass / item.mass
    if not 0.0 <= moved_x <= rocket.length:
        unit = rocket.length_unit
        raise InputError(file, option, f"for the rocket to balance at {units.to(x, unit):.4g} {unit} the mesh's own "
                                       f"{item.mass * 1000:.4g} g would sit at {units.to(moved_x, unit):.4g} {unit}, "
                                       "outside the rocket: measure the balance point with the motor and everything "
                                       f"carried in place (and give their masses with --with){_guessed(rocket)}")
    moved = dataclasses.replace(item, name=f"{item.name}, placed to balance at the measured CG", x=moved_x)
    masses = tuple(moved if m is item else m for m in rocket.masses)
    # where the stated build puts the CG (already placed: the first placing's), for the measured one to be checked
    parts_cg = rocket.mesh.parts_cg if rocket.cg_measured else launch.cg if rocket.parts_cg_known else None
    span = rocket.mesh.parts_cg_span if rocket.cg_measured else _assumed_span(rocket, item, launch)
    return dataclasses.replace(rocket, masses=masses, mesh=dataclasses.replace(rocket.mesh, item=moved,
                                                                               parts_cg=parts_cg, parts_cg_span=span)
                               ).with_measured_cg()


def _guessed(rocket: Rocket) -> str:
    """What ``balanced_at``'s refusal adds where the mesh's unit is a guess: the rocket the point was held to may
    be the wrong one (a cm export read in inches), so the unit comes first."""
    readings = rocket.mesh.units_open
    if len(readings) < 2:
        return ""
    others = " or ".join(readings[1:])
    return (f"; or give --units: the mesh's units are a guess, taken as {readings[0]} (the rocket "
            f"{units.to(rocket.length, readings[0]):.4g} {readings[0]} long), where {others} fits it alike")


def _assumed_span(rocket: Rocket, item: MassItem, launch) -> tuple[float, float] | None:
    """The launch CGs (lowest, highest) of an assumed build's bracketing readings, the mesh's own mass as it is
    (weighed or assumed) centred where each reading centres it: m_mesh·(x_reading − x) moves the rocket's CG by
    that over its mass. None where the build is stated (its CG is ``parts_cg``)."""
    if rocket.assumed_cg is None:
        return None
    cgs = [launch.cg + (piece.x - item.x) * item.mass / launch.mass for _, piece in rocket.assumed_cg.readings]
    return min(cgs), max(cgs)


def measured(rocket: Rocket, x: float, file: str = "", option: str = "--cg") -> Rocket:
    """The rocket at a measured balance point ``x``, as analyze --cg judges it (the one rule of analyze, report,
    demo and the API's ``assess``): a mesh's own mass placed so it balances there (``balanced_at``), a design's
    parts left where its file puts them, its assumed CG no longer deciding (``Rocket.with_measured_cg``)."""
    return balanced_at(rocket, x, file, option) if rocket.mesh is not None else rocket.with_measured_cg()


def weighed_with_parts(rocket: Rocket, given: str) -> str | None:
    """The warning that ``--mass`` (``given``, as typed) is the mesh's own mass, the parts it lacks (its --with
    masses and its motor) added to it: a rocket weighed ready to fly (143 g, and a measured --cg beside it) flew
    as 166.1 g, its C6 counted twice, and failed its rail exit. The --mass that weighs ``given`` ready to fly is
    named. None: not a weighed mesh, or nothing added."""
    item = rocket.mesh.item if rocket.mesh is not None else None
    if item is None or item.origin != "weighed":
        return None
    parts = [(m.name, m.mass) for m in rocket.masses if m.origin == "given" and m.mass > 0]
    if rocket.motor is not None:
        parts.append((f"motor {rocket.motor.motor.designation}", rocket.motor.motor.total_mass))
    if not parts:
        return None
    added = sum(m for _, m in parts)
    listed = ", ".join(f"{name} {m * 1000:.1f} g" for name, m in parts)
    said = (f"--mass {given} is the mesh's own mass, what it shows: with the parts it lacks ({listed}) the rocket "
            f"weighs {(item.mass + added) * 1000:.1f} g at launch")
    if item.mass > added:   # (else no rocket ready to fly weighs so little with these parts in it)
        said += f"; if {given} is the rocket ready to fly, give --mass \"{(item.mass - added) * 1000:.1f} g\""
    return said
