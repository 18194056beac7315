"""A ``Finding``, and what the findings of every part share: a length in the rocket's unit (``_text``), the unit
the user's file wrote the rocket's loose parts in (``written_unit``), and the rocket read anew: its launch margin,
and how far parts read another way move its CG and that margin (``_reread``)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from .. import units
from ..mass import launch_and_burnout
from ..model import Rocket


@dataclass(frozen=True)
class Finding:
    name: str        # the check it belongs to: size | motor_fit | fins | body
    status: str      # fail | warn | info
    value: str
    limit: str
    message: str
    number: float | None = None      # the value as a number in ``unit`` (checks.Check)
    bound: float | None = None       # the limit as a number
    unit: str = ""
    comparison: str | None = None    # what the limit demands: "at_most", …
    # cal: how far the finding's other reading (a unit slip's, a span read tip to tip, a step's lift the CP leaves
    # out) takes the launch margin down; ``checks.assess`` judges it against the required margin: where the margin
    # shown passes and the other reading's does not, a verdict that flips must not stay GO (``_reading_flips``)
    lowers: float | None = None
    # what a flip makes it: False, the margin shown is known to be overstated (a fail); True, which reading is
    # meant only its builder knows (ready incomplete: one reading GO, the other NO-GO)
    undecided: bool = False


def _text(rocket: Rocket, x: float) -> str:
    return _text_in(rocket.length_unit, x)


def _text_in(unit: str, x: float, digits: int = 4) -> str:
    return f"{units.to(x, unit):.{digits}g} {unit}"


def written_unit(rocket) -> str | None:
    """The length unit the rocket's loose parts (masses, motor, recovery) were written in: a design file's, a
    mesh's --with file's own (its bare numbers metres, as a design file's: ``load_extras``); None where no file
    of the user's wrote them (an .ork's, a mesh's without --with), so no slip of a unit is theirs."""
    if rocket.mesh is not None:
        return rocket.mesh.extras_unit or None
    return rocket.length_unit if rocket.source.lower().endswith(".toml") else None


def units_table_of(rocket) -> str:
    """" in the --with file extras.toml" where the rocket's loose parts came from a mesh's --with file: the units
    table a mass unit's hint asks for is that file's, not the mesh's (which has none); "" for a design file."""
    mesh = rocket.mesh
    return f" in the --with file {mesh.extras_file}" if mesh is not None and mesh.extras_file else ""


IMPERIAL = ("in", "ft")   # length units no motor is sized in


def _launch_margin(rocket: Rocket) -> float | None:
    """``rocket``'s launch margin in calibers (Barrowman's CP, its parts' CG); None where none is judged."""
    from ..aero.barrowman import barrowman
    aero, launch = barrowman(rocket), launch_and_burnout(rocket)[0]
    if math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0:
        return (aero.cp - launch.cg) / rocket.reference_diameter
    return None


# cal: a mass slip that moves the margin more than this is larger than the method's own uncertainty (Barrowman
# against OpenRocket and the memo's tunnel, about 0.1–0.2 cal): the verdict rests on it, a no-go; less, a warning
MASS_MARGIN = 0.2


def _reread_said(rocket: Rocket, got: _Hollowed) -> tuple[str, bool]:
    """("0.87 cal further aft at launch (…), the launch margin 0.24 cal, not 1.11", whether the verdict rests on
    it: the margin falls by over MASS_MARGIN, its CG its parts' (not --cg's)) of a part read anew (``_reread``)."""
    said = _moved_words(got.moved, "at launch")
    if rocket.cg_measured:   # (--cg: the launch margin is the balance point's; the mass and the flights still not)
        said += "; the launch CG is measured, so the margin does not rest on it, the mass and the flights do"
    elif got.margin is not None and f"{got.margin - got.moved[0]:.2f}" != f"{got.margin:.2f}":
        said += f", the launch margin {got.margin - got.moved[0]:.2f} cal, not {got.margin:.2f}"
    return said, not rocket.cg_measured and max(got.moved) > MASS_MARGIN


class _Hollowed(NamedTuple):
    moved: list[float]          # cal: how far the CG moves (+ aft) at launch and at burnout, the parts read hollow
    margin: float | None        # cal: the launch margin as read solid; None: no margin to judge
    parts: list                 # [(solid Part, hollow Part, count)]


def _reread(rocket: Rocket, parts) -> _Hollowed:
    """How ``rocket``'s CG (each state's) moves when each of ``parts`` [(Part as read, Part read anew, how many)] is
    read anew, and its launch margin as read."""
    from ..aero.barrowman import barrowman
    d = rocket.reference_diameter
    launch, burnout, _ = launch_and_burnout(rocket)

    def hollow_cg(state) -> float:
        mass = state.mass + sum(n * (h.mass - p.mass) for p, h, n in parts)
        return (state.mass * state.cg + sum(n * (h.mass * h.cg - p.mass * p.cg) for p, h, n in parts)) / mass
    moved = [(hollow_cg(state) - state.cg) / d for state in (launch, burnout) if state.mass > 0]
    aero = barrowman(rocket)
    judged = math.isfinite(aero.cp) and aero.cn_alpha > 0 and launch.mass > 0
    return _Hollowed(moved, (aero.cp - launch.cg) / d if judged else None, parts)


def _moved_words(moved: list[float], at: str) -> str:
    """"0.73 cal further forward at launch (0.86 at burnout)": the way from the sign (+ aft)."""
    def way(m: float) -> str:
        return "aft" if m > 0 else "forward"
    later = ""
    if len(moved) > 1:
        later = f" ({abs(moved[1]):.2f}{'' if way(moved[1]) == way(moved[0]) else ' ' + way(moved[1])} at burnout)"
    return f"{abs(moved[0]):.2f} cal further {way(moved[0])} {at}{later}"
