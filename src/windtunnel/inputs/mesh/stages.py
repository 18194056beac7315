"""A mesh that may be a stack of stages: a second full fin set ahead of the aft one, in the body's aft half, is
an upper stage's fins at its aft end (the joint with the booster below), not canards. The mesh is one outline, so
the stack at launch is all it shows: the upper stage after separation (its own length, mass and CP, no booster
fins behind it) is a rocket the mesh does not give, and its margin is the one that most often fails."""
from __future__ import annotations

from ...model import FinSet

FULL_SPAN = 0.5   # body diameters: a forward set standing out at least this far is a fin set of its own (a stage's:
                  # a sport two-stager's sustainer fins 0.8–1.7, as meshes/two_stage.stl's); canards stand out less
AFT_PART = 0.5    # of the body's length from the nose: a forward set starting behind this is no canard (canards sit
                  # ahead of the CG, near the nose, to steer or look the part)

HOW = ("give a design file with a [[stage]] table per stage (each stage is then assessed after separation), or "
       "analyse the upper stage's own mesh (exported alone) with its motor")


def upper_stage_fins(fins: FinSet, main: FinSet, length: float) -> bool:
    """Whether ``fins``, a set ahead of the ``main`` (aft-most) one on a body ``length`` long (m from the nose
    tip), is an upper stage's: a full set (FULL_SPAN), starting in the body's aft part (AFT_PART) and ending
    ahead of the main set's root."""
    return (fins.span >= FULL_SPAN * 2.0 * fins.body_radius and fins.x_root_le >= AFT_PART * length
            and fins.x_root_le + fins.root_chord <= main.x_root_le)


def stacked(fin_sets: tuple[FinSet, ...], length: float, unit: str = "mm") -> str | None:
    """For ``Rocket.incomplete``: why a mesh whose forward fin sets include an upper stage's
    (``upper_stage_fins``) gets no verdict, and how to assess it; None when none is."""
    from ... import units
    if len(fin_sets) < 2:
        return None
    upper = [f for f in fin_sets[1:] if upper_stage_fins(f, fin_sets[0], length)]
    if not upper:
        return None
    f = upper[0]
    joint = units.to(f.x_root_le + f.root_chord, unit)
    return (f"a two-stage stack? a second full set of {f.count} fins ends at x = {joint:.4g} {unit}, "
            f"{units.to(fin_sets[0].x_root_le - (f.x_root_le + f.root_chord), unit):.3g} {unit} ahead of the aft "
            "fins (an upper stage's at its joint with the booster, not canards): the mesh is the stack as one "
            "rocket, and the upper stage alone after separation is not assessed; " + HOW)
