"""Stages of one rocket: a part list moved along the axis, and the motor of a stage that is not yet burning.

Used by every multi-stage input (``inputs/ork``, ``inputs/design_stages.py``) and the design-file exporter, so
a stage's parts mean the same wherever the stage sits in the stack.
"""
from __future__ import annotations

from dataclasses import replace

from .model import MassItem, MotorMount, Rocket, Structure


def _structure(st: Structure, dx: float) -> Structure:
    return st if st.cg is None else replace(st, cg=st.cg + dx)


def shifted(rocket: Rocket, dx: float) -> Rocket:
    """``rocket`` with every axial position moved ``dx`` aft (a stage placed in, or taken out of, its stack)."""
    def seg(s):
        return replace(s, x0=s.x0 + dx, structure=_structure(s.structure, dx))

    def fin(f):
        return replace(f, x_root_le=f.x_root_le + dx, structure=_structure(f.structure, dx))
    return replace(
        rocket, body=tuple(map(seg, rocket.body)), fins=tuple(map(fin, rocket.fins)),
        masses=tuple(replace(m, x=m.x + dx) for m in rocket.masses),
        motor=None if rocket.motor is None else replace(
            rocket.motor, x_aft=rocket.motor.x_aft + dx,
            mount_fore=None if rocket.motor.mount_fore is None else rocket.motor.mount_fore + dx),
        lugs=tuple(replace(g, x=g.x + dx, structure=_structure(g.structure, dx)) for g in rocket.lugs),
        tube_fins=tuple(replace(t, x0=t.x0 + dx, structure=_structure(t.structure, dx)) for t in rocket.tube_fins),
        pods=tuple(replace(p, body=tuple(map(seg, p.body)), fins=tuple(map(fin, p.fins))) for p in rocket.pods))


AFTER_SEPARATION = "ignites after separation"   # (an upper stage's motor: the staged flight burns it)


def of_the_stack_alone(warning: str) -> bool:
    """Whether ``warning`` is of the stack analysed as one rocket only (an upper stage's motor carried unlit), not
    of its staged flight, which lights that motor (fly's staged flight leaves it unsaid)."""
    return f"' {AFTER_SEPARATION}: counted as a fixed mass" in warning


def unlit_motor(mount: MotorMount, owner: str, burning: str, same_stage: bool = False) -> tuple[MassItem, str]:
    """A motor that does not burn in this configuration (a later stage's): a fixed mass at its CG, with the
    pitch inertia of a solid cylinder (I = m (r²/4 + L²/12)), and the warning that says so."""
    mo = mount.motor
    item = MassItem(f"motor {mo.designation} ({owner})", mo.total_mass, mount.cg,
                    mo.total_mass * ((mo.diameter / 2) ** 2 / 4 + mo.length**2 / 12), origin="motor")
    when = "is a second motor in the same stage" if same_stage else AFTER_SEPARATION
    return item, (f"motor {mo.designation} in '{owner}' {when}: counted as a fixed mass of "
                  f"{1000 * mo.total_mass:.0f} g; the burn analysed is that of {burning}")
