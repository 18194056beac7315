"""The one description of a rocket that every input produces and every analysis reads.

SI units throughout (m, kg, s, rad). Every axial position is measured from the nose tip, aft positive.
The body is an axisymmetric profile made of segments (nose, tubes, transitions) in order; fin sets
carry their planform polygon; everything that has mass but no shape of its own is a ``MassItem``.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import NamedTuple

import numpy as np

from . import kept, shapes


@dataclass(frozen=True)
class Structure:
    """How a part's mass is found: density × its real volume, unless measured values override it."""
    density: float = 0.0            # kg/m³; 0 for geometry that carries no mass of its own
    thickness: float | None = None  # wall thickness; None for a solid part
    material: str = ""
    mass: float | None = None       # measured mass (overrides the computed one)
    cg: float | None = None         # measured CG from the nose tip (overrides the computed one)
    bare_kg: bool = False           # ``mass`` a bare number read in kg for want of a units mass (a slip's hint)
    bare_in: str = ""               # ... or the units table's mass unit a bare ``mass`` was read in (the same hint's)
    written: str = ""               # ``mass`` as written with its own unit ("20 kg"); "" for a bare number
    cg_written: str = ""            # ``cg`` as written with its own unit ("4 in"): no slip of the file's unit to hint
    thickness_bare: bool = False    # ``thickness`` a bare number of a design file (0.125, "1/8"): its unit may slip
    # said solid (an .ork's filled part, a design's ``solid = true``: its export), not a wall left out: meant so
    solid: bool = False
    # The component whose CG override covering its subcomponents moved this part's CG (an .ork's: ork/overrides
    # ._retarget), "" for none: the part's share of that override, which may lie past its own ends, not its own CG
    moved: str = ""
    # ... moved by that component's mass override covering its subcomponents (no CG override): the whole placed at
    # the component's own CG, as OpenRocket places it
    moved_by_mass: bool = False
    # An .ork component's own <overridemass> (not covering its subcomponents), on its first part: what it weighs its
    # own parts at against what their material gives (ork/overrides._weighed); the whole-rocket check asks it
    overridden: OwnOverride | None = None


class OwnOverride(NamedTuple):
    """An .ork component's own mass override as it weighs all its own parts (its shoulders too): kg, m from the nose
    tip; ``part_mass``: its first part's mass as the override left it (another override since has rescaled it)."""
    mass: float
    cg: float
    material_mass: float
    material_cg: float
    part_mass: float


@kept.hash_kept
@dataclass(frozen=True)
class BodySegment:
    """A nose cone, body tube or transition: a body of revolution from ``x0`` to ``x0 + length``."""
    kind: str                   # "nose" | "body" | "transition"
    name: str
    x0: float
    length: float
    r_fore: float
    r_aft: float
    shape: str = "conical"
    parameter: float | None = None
    structure: Structure = Structure()
    finish: str | None = None    # surface finish for skin friction (flight/drag.py FINISHES); None: the rocket's
    drag_given: bool = False     # its drag is in a typed-in C_D (Rocket.drag_overrides): the build-up leaves it out
    # A measured profile no named shape fits (a mesh's nose, say): (x from x0, r) points from (0, r_fore) to
    # (length, r_aft), r linear between them; ``shape`` is then "table".
    table: tuple[tuple[float, float], ...] | None = None

    @property
    def x1(self) -> float:
        return self.x0 + self.length

    def radius(self, x) -> np.ndarray:
        """Outer radius at absolute stations ``x`` (clipped to the segment)."""
        local = np.clip(np.asarray(x, dtype=float) - self.x0, 0.0, self.length)
        if self.table is not None:
            points = np.asarray(self.table, dtype=float)
            return np.interp(local, points[:, 0], points[:, 1])
        if self.kind == "body" or self.r_fore == self.r_aft:
            return np.full_like(local, self.r_fore)
        return shapes.radius(self.shape, local, self.length, self.r_fore, self.r_aft, self.parameter)

    def stations(self, n: int = 257) -> np.ndarray:
        """Axial stations for integrating over this segment, denser near a pointed tip."""
        if self.table is not None:   # every corner of the measured profile, and the cosine spacing between
            u = 0.5 * (1.0 - np.cos(np.linspace(0.0, math.pi, n)))
            return np.union1d(self.x0 + np.asarray(self.table, dtype=float)[:, 0], self.x0 + self.length * u)
        if self.kind == "body" or self.r_fore == self.r_aft:
            return np.linspace(self.x0, self.x1, 3)
        # Cosine spacing resolves the steep sqrt-like start of ogive/ellipsoid/Haack profiles.
        u = 0.5 * (1.0 - np.cos(np.linspace(0.0, math.pi, n)))
        return self.x0 + self.length * u


@dataclass(frozen=True)
class FinSet:
    """``count`` identical fins, evenly spaced in roll unless ``offsets`` gives each fin's roll (a mesh's).

    ``planform`` is the fin outline as (x aft of the root leading edge, y outward from the body surface),
    the root chord lying on y = 0. SI: lengths in m, ``roll`` and ``cant`` in **radians** (a design file's are
    degrees); past a design file's bounds (cant ±30° = 0.524 rad, roll ±360°) one is refused as degrees
    (api_rocket).
    """
    name: str
    count: int
    planform: tuple[tuple[float, float], ...]
    x_root_le: float
    thickness: float
    body_radius: float
    kind: str = "freeform"      # how it was described: trapezoidal | elliptical | freeform
    roll: float = 0.0           # roll angle of the first fin, rad
    cant: float = 0.0           # rad; recorded, not yet used by the aerodynamics
    structure: Structure = Structure()
    finish: str | None = None   # surface finish for skin friction; None: the rocket's
    section: str | None = None  # edge profile for drag: square | rounded | airfoil | wedge; None: the rocket's
    bevel: float | None = None  # m: a wedge's chordwise length of each sharpened edge; None: a double wedge (diamond)
    drag_given: bool = False     # its drag is in a typed-in C_D (Rocket.drag_overrides): the build-up leaves it out
    # Each fin's roll from the first fin's (the first 0), rad, when they are not evenly spaced (a mesh's fins as
    # found); None: evenly spaced, 2πk/count.
    offsets: tuple[float, ...] | None = None
    # False: a design's set with no ``position``, flush with the aft end by default (onto a tail cone there, maybe
    # not as built: plausibility asks); an .ork's or a mesh's fins, and a position given, are placed
    placed: bool = True
    # A mesh's fins of one set drawn in different sizes are one FinSet per size (inputs/mesh/fins.py): the number of
    # fins of the whole set at their station; None: ``count``, the set is whole.
    of_set: int | None = None

    # The planform's array and the numbers read off it: an assessment asks them of one fin set a hundred times
    # (Barrowman at each Mach, the lateral area, the mass, the drag); the fin set is frozen, so each is worked
    # out once (the array read-only: it is shared).
    @cached_property
    def points(self) -> np.ndarray:
        p = np.asarray(self.planform, dtype=float)
        p.setflags(write=False)
        return p

    @cached_property
    def span(self) -> float:
        return float(self.points[:, 1].max())

    @cached_property
    def root_chord(self) -> float:
        p = self.points
        root = p[np.abs(p[:, 1]) <= 1e-12]   # np.isclose(y, 0, atol=1e-12), without its generality
        return float(root[:, 0].max() - root[:, 0].min()) if len(root) >= 2 else 0.0

    @cached_property
    def x_aft(self) -> float:
        return self.x_root_le + float(self.points[:, 0].max())

    @cached_property
    def x_fore(self) -> float:
        """The fin's foremost point: the root's leading edge, or a forward-swept tip that leads it."""
        return self.x_root_le + float(self.points[:, 0].min())

    def fin_angles(self, extra_roll: float = 0.0) -> np.ndarray:
        """Roll angle of each fin's span direction, rad."""
        return span_angles(self.count, self.roll, extra_roll, self.offsets)

    @property
    def lift_depends_on_roll(self) -> bool:
        """Whether the set's normal force changes with the roll angle: Σ sin²φ over its fins is N/2 at every roll
        only for N ≥ 3 evenly spaced ones (aero/barrowman.py ``roll_factor``)."""
        return self.count < 3 or self.offsets is not None


def keep_planform_numbers(fin_sets) -> None:
    """Work out what ``FinSet`` keeps of its planform (``points``, ``span``, ``root_chord``, ``x_aft``, ``x_fore``)
    for many fin sets at once (a sweep chunk's), as arrays over the sets of as many outline points, each kept on
    its set as the set would keep it: maxima and minima do not round, so every number is the set's own to the bit.
    A set that has them already is left as it is."""
    alike: dict[int, list] = {}
    for fins in {id(f): f for f in fin_sets}.values():
        if "points" not in fins.__dict__:
            alike.setdefault(len(fins.planform), []).append(fins)
    for group in alike.values():
        try:
            points = np.array([f.planform for f in group], dtype=float)   # (sets, points, 2)
        except ValueError:   # a planform not of (x, y) pairs: each set works its numbers out alone
            continue
        if points.ndim != 3 or points.shape[2] != 2:
            continue
        x, y = points[..., 0], points[..., 1]
        root = np.abs(y) <= 1e-12   # as root_chord finds the root
        root_aft, root_fore = np.where(root, x, -np.inf).max(axis=1), np.where(root, x, np.inf).min(axis=1)
        chords = np.where(root.sum(axis=1) >= 2, root_aft - root_fore, 0.0).tolist()
        spans, aft, fore = y.max(axis=1).tolist(), x.max(axis=1).tolist(), x.min(axis=1).tolist()
        points.setflags(write=False)
        for j, fins in enumerate(group):
            fins.__dict__.update(points=points[j], span=spans[j], root_chord=chords[j],
                                 x_aft=fins.x_root_le + aft[j], x_fore=fins.x_root_le + fore[j])


def span_angles(count: int, roll: float, extra_roll: float = 0.0,
                offsets: tuple[float, ...] | None = None) -> np.ndarray:
    """The span directions of ``count`` fins, the first at ``roll``, turned by ``extra_roll``, rad: evenly spaced, or
    at ``offsets`` from the first (``FinSet.offsets``)."""
    if offsets is not None:
        return roll + extra_roll + np.asarray(offsets, dtype=float)
    return roll + extra_roll + 2.0 * math.pi * np.arange(count) / count


def touching_radius(body_radius: float, count: int) -> float:
    """The outer radius of ``count`` tubes round a body of ``body_radius`` that touch it and their neighbours too,
    R·sin(π/N)/(1 − sin(π/N)) for N > 2 (OpenRocket TubeFinSet, automatic); the body's radius for one or two."""
    s = math.sin(math.pi / count)
    return body_radius * s / (1 - s) if count > 2 else body_radius


@dataclass(frozen=True)
class TubeFinSet:
    """``count`` open tubes around the body (tube fins), parallel to the axis, evenly spaced in roll.

    Each tube's axis is ``body_radius + outer_radius`` from the rocket's axis: the tubes touch the body.
    """
    name: str
    count: int
    x0: float                   # fore end from the nose tip
    length: float
    outer_radius: float
    inner_radius: float
    body_radius: float          # the body's radius along the tubes
    roll: float = 0.0           # roll angle of the first tube, rad
    structure: Structure = Structure()
    finish: str | None = None   # surface finish for skin friction; None: the rocket's
    drag_given: bool = False     # its drag is in a typed-in C_D (Rocket.drag_overrides): the build-up leaves it out
    # False: a design's set with no ``position``, flush with the aft end by default (FinSet.placed's)
    placed: bool = True

    @property
    def x1(self) -> float:
        return self.x0 + self.length

    @property
    def axis_distance(self) -> float:
        return self.body_radius + self.outer_radius

    def tube_angles(self, extra_roll: float = 0.0) -> np.ndarray:
        return self.roll + extra_roll + 2.0 * math.pi * np.arange(self.count) / self.count


@dataclass(frozen=True)
class Pod:
    """``count`` identical pods evenly spaced in roll, each a small body of its own beside the main one.

    ``body`` and ``fins`` describe one pod as if it stood on the rocket's axis (axial positions from the
    rocket's nose tip, radii about the pod's own axis, fin roll about the pod's axis); the pod's axis is
    ``radial_offset`` from the rocket's, at roll ``roll`` (+ 2πk/count for pod k). A pod may have no body
    of its own (OpenRocket's phantom body holding fins only).
    """
    name: str
    count: int
    radial_offset: float
    roll: float = 0.0
    body: tuple[BodySegment, ...] = ()
    fins: tuple[FinSet, ...] = ()

    def pod_angles(self) -> np.ndarray:
        return self.roll + 2.0 * math.pi * np.arange(self.count) / self.count


@dataclass(frozen=True)
class MassItem:
    """A mass with no aerodynamic shape: parachute, payload, nose weight, or a whole mesh's mass."""
    name: str
    mass: float
    x: float                 # its CG from the nose tip
    inertia: float = 0.0     # pitch moment of inertia about its own CG, kg·m²
    # Where the mass came from, for the report: "given" (stated: a design's [[mass]], an OpenRocket mass
    # component or override), "weighed" (a mesh's --mass), "computed" (a volume and a density: an OpenRocket
    # part's material, a mesh's --material, --density or --wall), "assumed" (a bare mesh as solid PLA) or "motor"
    # (a motor carried unlit, an upper stage's: its catalogue mass, ``stacking.unlit_motor``).
    origin: str = "given"
    # Its mass a bare number read in kg for want of a mass in its file's units (``plausibility.mass_unit_slip``).
    bare_kg: bool = False
    bare_in: str = ""   # ... or the units table's mass unit its bare mass was read in (the same hint's)
    # Its mass as written with its own unit ("20 kg" in a file of grams): a slip of it is no slip of the units table.
    written: str = ""
    # Its position as written with its own unit ("1 in"): a unit the user wrote is no slip of the file's to hint at.
    position_written: str = ""
    # False where an .ork's override moved it with its subtree to the override's CG (``overrides._retarget``): no
    # one placed it there, so the room check (``plausibility._crammed``) does not hold it to its position.
    placed: bool = True
    moved: str = ""   # the component whose override moved it (as ``Structure.moved``); "" for none
    moved_by_mass: bool = False   # (as ``Structure.moved_by_mass``)


def moved_by(part) -> str:
    """The component whose CG override covering its subcomponents moved ``part``'s CG (a model part: a segment,
    fin set, lug, … by its ``Structure.moved``, or a ``MassItem``'s ``moved``); "" for none."""
    return getattr(getattr(part, "structure", part), "moved", "") or ""


def moved_by_mass(part) -> bool:
    """Whether ``moved_by``'s override is a mass override alone (``Structure.moved_by_mass``), not a CG override."""
    return bool(getattr(getattr(part, "structure", part), "moved_by_mass", False))


def moved_note(names, by_mass=()) -> str:
    """The part tables' footnote to the parts marked moved (``moved_by``) by the overrides of ``names``; those in
    ``by_mass`` by a mass override covering the subcomponents with no CG override (a file with no CG override read
    "moved by the CG override")."""
    names = list(dict.fromkeys(names))
    cg = [n for n in names if n not in by_mass]
    mass = [n for n in names if n in by_mass]

    def named(ns):
        return " and ".join(f"'{n}'" for n in ns)
    said = []
    if cg:
        said.append(f"the CG override of {named(cg)}, covering its subcomponents (as OpenRocket applies it): placed "
                    "so that the component and all inside it have that CG together")
    if mass:
        said.append(f"the mass override of {named(mass)}, covering its subcomponents, with no CG override (as "
                    "OpenRocket applies it): placed so that the component and all inside it have the component's "
                    "own CG together")
    return f"CG moved by {'; and by '.join(said)}, not at the part's own (it may lie past the part's ends)"


def impulse_class_number(impulse: float) -> int:
    """The impulse class as a number: A (1.25–2.5 N·s) is 0, B 1, …; 1/2A (0.625–1.25 N·s) is −1, 1/4A −2
    (NFPA 1122: each class doubles the one below; a class includes its upper bound)."""
    return math.ceil(math.log2(max(impulse, 1e-9) / 1.25) - 1e-12) - 1


def impulse_class_name(impulse: float) -> str:
    """The impulse class as written: "1/2A", "A", …, "G", "H" (``impulse_class_number``)."""
    return class_letter(impulse_class_number(impulse))


def class_letter(number: int) -> str:
    """An impulse class number as written: −1 "1/2A", 0 "A", 7 "H"."""
    return f"1/{2 ** -number}A" if number < 0 else chr(ord("A") + number)


def class_top(number: int) -> float:
    """The highest total impulse of impulse class ``number``, N·s (A's 2.5; each class doubles the one below)."""
    return 2.5 * 2.0 ** number


# "C6-5", "1/2A3T", "G101T", Cesaroni's "2245-K1075-SK-P" (its impulse first) and "O25,000-VM-P"; not "Micro
# Maxx", nor a fraction that is no class ("1/3A", "1/0A": each fractional class halves the one above). The number
# after the letter is the average thrust in newtons (NFPA 1125's motor code), loosely.
_CLASS_LETTER = re.compile(r"(?:\d+[- ]?)?(?:1/(2|4|8|16|32|64)A|([A-Z]))(\d+(?:,\d{3})*(?:\.\d+)?)")


def named_class(designation: str) -> tuple[int, str] | None:
    """(the impulse class number its designation's letter names, the class as written): "C6-5" → (2, "C"),
    "1/2A6" → (−1, "1/2A"); None for a designation that names no class."""
    letter = _CLASS_LETTER.match(designation.strip().upper())
    if letter is None:
        return None
    return ((-int(math.log2(int(letter[1]))), f"1/{letter[1]}A") if letter[1] else
            (ord(letter[2]) - ord("A"), letter[2]))


# The share of the peak thrust that starts and ends a certified burn time (NFPA 1125, as the NAR's and Tripoli's motor
# testing defines it).
CERTIFIED_BURN_SHARE = 0.05
# How far a curve's impulse may lie outside the class its designation's letter names and still be that motor's
# certified class: a measured curve strays from the certification's own figure. Of the ~1,300 bundled curves, the 17
# above their letter's class all lie within 4.2 % of its bound (AeroTech's G138T 166.7 N·s, its I600R 640.14) but
# the black-powder WECO A8 and B4 (7 %, 5.6 %); 5 % is the spread ork/motor.py allows an .ork's stored burn too.
CERTIFIED_SPREAD = 0.05


def certified_class_number(designation: str, impulse: float) -> int:
    """The impulse class (``impulse_class_number``) a motor of ``designation`` whose curve gives ``impulse`` N·s is
    certified in: the class its letter names where ``impulse`` is within CERTIFIED_SPREAD of that class's bounds,
    else the curve's own (a curve two classes off is another motor's, or in other units: motor_curve fails it)."""
    named = named_class(designation)
    own = impulse_class_number(impulse)
    if named is None or named[0] == own:
        return own
    top = class_top(named[0])
    return named[0] if top / 2 * (1 - CERTIFIED_SPREAD) <= impulse <= top * (1 + CERTIFIED_SPREAD) else own


def named_thrust(designation: str) -> float | None:
    """The average thrust, N, the number after its designation's letter names: "C6-5" → 6, "O25,000-VM-P" → 25000;
    None for a designation that names no class."""
    letter = _CLASS_LETTER.match(designation.strip().upper())
    return None if letter is None else float(letter[3].replace(",", ""))


@kept.hash_kept
@dataclass(frozen=True)
class Motor:
    """A motor from a RASP .eng or RockSim .rse curve.

    The propellant burns in proportion to impulse delivered, unless the file tabulates the motor's mass and
    CG through the burn (RockSim .rse): then ``mass_curve`` (kg, the whole motor) and ``cg_curve`` (m from
    the motor's fore end) give them at each ``time`` point.
    """
    designation: str
    manufacturer: str
    diameter: float
    length: float
    delays: tuple[str, ...]
    propellant_mass: float
    total_mass: float
    time: tuple[float, ...]     # s, starting at 0 with zero thrust
    thrust: tuple[float, ...]   # N
    source: str = ""
    mass_curve: tuple[float, ...] | None = None   # kg at each ``time`` point (None: proportional to impulse)
    cg_curve: tuple[float, ...] | None = None     # m from the fore end at each ``time`` (None: mid-length)
    notes: tuple[str, ...] = ()   # what reading the file changed in its curve (points put in time order)
    # why the library flew this motor for a name whose first motor is another (motors.find: "C6-4" is Apogee's
    # C6, the Estes C6 that "C6" names having no 4 s delay); "" for a motor as its name alone names it
    chosen: str = ""
    # the bundled motors of this name and maker whose impulse or mass differ from this one's, in a sentence that
    # names them and how to fly another (motors.namesakes_said: "L1500T" flies the certification .eng's 5,056 N·s,
    # not a user's .rse of 3,616 N·s); "" when the name names one motor. Words, not data: no part of equality
    namesakes: str = field(default="", compare=False)
    # what its file states of it that its curve contradicts (an .rse's Itot 88.17 N·s beside a curve of 8.82 N·s:
    # rse.stated_impulse), in a sentence; "" when nothing does. Words, not data: no part of equality
    contradicts: str = field(default="", compare=False)
    # who measured the curve, as thrustcurve.org's 00INDEX.txt states it for a bundled file of these points:
    # "cert" (a NAR, TRA or CAR certification test), "mfr" (the maker), "user" (a user digitised it); "": not
    # stated (a user's own file, one the index leaves out)
    data_source: str = ""
    # s: the longest delay of an adjustable one its name gives (AeroTech's "H128W-14A", Cesaroni's "K711-WH-18A": the
    # flyer drills it shorter with the maker's tool, never longer), which offers every delay up to it; None: its
    # delays are the ones it is made with
    adjustable: float | None = None
    # the motor's case as its file says it (a RockSim .rse's Type): "reloadable" (a reload: its forward closure may be
    # plugged, no ejection charge, for electronic deployment), "single-use", "hybrid"; "" when not said (RASP .eng)
    case: str = field(default="", compare=False)
    # what reading the motor assumed of it, in a sentence said as a warning ("J350W-P" of a motor whose case no file
    # gives: flown as a plugged reload); ""
    assumed: str = field(default="", compare=False)
    # whose its delays are when not its own file's ("the bundled AeroTech H55W's (…), as AeroTech_H55.eng lists 0,
    # RASP's placeholder …"): a motor file's lone placeholder "0" (inputs/delays.placeholder) given the catalogue's
    # delays of that motor; "" for a file's own delays
    delays_from: str = field(default="", compare=False)
    # the delays ``delays_from`` speaks of, kept where the delays flown are narrowed to the one given (a "P" asked
    # for: ``delays`` then ("P",), which are not the motor's listed ones); () where ``delays_from`` is ""
    delays_listed: tuple[str, ...] = field(default=(), compare=False)
    # True: its file states no delays at all (a RockSim engine with no ``delays``, or ``delays=""``), read as none
    # listed (inputs/delays.NONE_LISTED, RASP's placeholder "0"), never plugged; what a sentence about it says
    delays_unstated: bool = field(default=False, compare=False)
    # kg: the step its masses were rounded to where they are inferred from rounded numbers (an .ork's stored
    # simulation's motor mass, to the gram: 0.001); 0: as its file writes them
    mass_step: float = 0.0
    # s: the certified burn time its file states, where it says its curve is drawn to its certification's numbers
    # (inputs/stated_burn.py): that curve ends at it, its tails already cut; None: not stated (NFPA 1125's on the curve)
    stated_burn: float | None = None

    @property
    def burnout_mass(self) -> float:
        return self.total_mass - self.propellant_mass

    def clustered(self, count: int) -> "Motor":
        """``count`` of this motor burning together on a symmetric cluster (an .ork's inner-tube cluster, its pods):
        thrust and masses × count, as OpenRocket sums a cluster's motors."""
        return replace(self, designation=f"{count}×{self.designation}", propellant_mass=self.propellant_mass * count,
                       total_mass=self.total_mass * count, thrust=tuple(f * count for f in self.thrust),
                       mass_curve=None if self.mass_curve is None else tuple(x * count for x in self.mass_curve))

    def _cumulative_impulse(self) -> np.ndarray:
        """The impulse delivered by each ``time`` point, N·s (read-only)."""
        return self._impulses

    @cached_property
    def _impulses(self) -> np.ndarray:
        # An assessment asks it a score of times of one motor (the total impulse, the mass along each flight):
        # the curve is frozen, so it is worked out once.
        t, f = np.asarray(self.time), np.asarray(self.thrust)
        out = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))])
        out.setflags(write=False)
        return out

    @property
    def total_impulse(self) -> float:
        return float(self._cumulative_impulse()[-1])

    @property
    def burn_time(self) -> float:
        return float(self.time[-1])

    @property
    def average_thrust(self) -> float:
        return self.total_impulse / self.burn_time if self.burn_time > 0 else 0.0

    @cached_property
    def certified_average_thrust(self) -> float:
        """The average thrust as a motor is certified, N: the total impulse over its certified burn time, the one its
        file states (``stated_burn``) or else NFPA 1125's on the curve (``nfpa_burn_time``). The NAR codes' "certified
        average thrust" (the high-power lift-off weight) is this, not ``average_thrust``, whose time runs to the
        curve's last point through its low tail: 3.5 % lower at the median of the bundled H–M curves, 11 % at the 5th
        percentile (the H128W 137.5 N against 153 N). A curve drawn to its certification's numbers ends at the
        certified burn time, its tail already cut: cut again at 5 %, the AeroTech I65W's averaged 89 N, not the NAR's
        76.3 N (which its certification test's curve gives by NFPA 1125)."""
        burn = self.stated_burn or self.nfpa_burn_time
        return self.total_impulse / burn if burn > 0 else 0.0

    @cached_property
    def nfpa_burn_time(self) -> float:
        """NFPA 1125's burn time of the curve, s: from the thrust first reaching 5 % of its peak to its last falling to
        5 % (the curve linear between its points); the whole curve where that gives none; 0 for a curve of no
        thrust."""
        t, f = np.asarray(self.time), np.asarray(self.thrust)
        level = CERTIFIED_BURN_SHARE * f.max() if len(f) else 0.0
        above = np.flatnonzero(f >= level)
        if level <= 0 or not len(above):
            return 0.0
        first, last = above[0], above[-1]
        start = t[first] if first == 0 else np.interp(level, f[first - 1:first + 1], t[first - 1:first + 1])
        end = t[last] if last == len(f) - 1 else np.interp(level, f[last:last + 2][::-1], t[last:last + 2][::-1])
        return float(end - start) if end > start else self.burn_time

    @property
    def impulse_class(self) -> str:
        """NAR/Tripoli class of the curve's impulse: A is 1.25–2.5 N·s, each letter doubles (NFPA 1122)."""
        return impulse_class_name(self.total_impulse)

    @property
    def certified_class(self) -> str:
        """The class the motor is certified in (``certified_class_number``): its designation's letter where its
        curve's impulse is within CERTIFIED_SPREAD of that class, else the curve's."""
        return class_letter(certified_class_number(self.designation, self.total_impulse))

    def cg_at(self, t):
        """The motor's CG from its fore end at time t (mid-length unless tabulated)."""
        if self.cg_curve is None:
            return np.full_like(np.asarray(t, dtype=float), self.length / 2.0)
        return np.interp(t, self.time, self.cg_curve)

    def thrust_at(self, t):
        return np.interp(t, self.time, self.thrust, left=0.0, right=0.0)

    def mass_at(self, t):
        """Motor mass at time t: tabulated when the file gives it, else propellant consumed in proportion to
        impulse delivered."""
        if self.mass_curve is not None:
            return np.interp(t, self.time, self.mass_curve)
        cumulative = self._cumulative_impulse()
        burned = np.interp(t, self.time, cumulative) / cumulative[-1] if cumulative[-1] > 0 else 1.0
        return self.total_mass - self.propellant_mass * burned


@kept.hash_kept
@dataclass(frozen=True)
class MotorMount:
    motor: Motor
    x_aft: float                 # aft end of the motor from the nose tip
    delay: float | None = None   # ejection delay chosen, s (None: not given)
    bore: float | None = None    # inner diameter of the motor mount tube (None: the motor sits in the body tube)
    count: int = 1               # identical motors lit together (an .ork cluster): ``motor`` is their sum
    # The pod whose tube holds it (an .ork pod set's motors, fired with their stage): its fit is to that pod's
    # mount, never to the rocket's own tubes beside it. None: the rocket's own body holds it.
    pod: Pod | None = None
    # Where a burning motor sits, when others are carried unlit (a stack's stage, an .ork's mount): its row in the
    # part tables is told from theirs, which are named so (stacking.unlit_motor).
    owner: str = ""
    drilled_from: float | None = None   # s: the adjustable delay ("H128W-14A": 14) drilled down to ``delay``
    # m from the nose tip: the forward end of its motor mount tube (a design's [motor] mount_length, an .ork's inner
    # tube), which the motor must not run past (plausibility.motor_fit); None: the mount's length is not known
    mount_fore: float | None = None
    # m from the nose tip: the aft end of that tube, when the motor stands out behind it by an overhang (an .ork's
    # <overhang>); None: the motor's aft end is the mount's
    mount_aft: float | None = None

    @property
    def part_name(self) -> str:
        """Its row in the part tables: "motor C6", or "motor C6 (booster)" in a stack."""
        return f"motor {self.motor.designation}" + (f" ({self.owner})" if self.owner else "")

    @property
    def sold_name(self) -> str:
        """The motor as sold and as flown: "C6-3", "K550W-P" (plugged: no ejection charge), "H128W-14A drilled to
        8 s" (an adjustable delay, ``Motor.adjustable``, drilled shorter), "J350W" (no delay given)."""
        d, m = self.motor.designation, self.motor
        if self.delay is None:
            return f"{d}-P" if m.delays == ("P",) and not d.upper().endswith("-P") else d
        if m.adjustable is not None:
            return f"{d}-{m.adjustable:g}A" + (f" drilled to {self.delay:g} s" if self.delay < m.adjustable else "")
        if d.upper().endswith(f"-{self.delay:g}".upper()):   # a designation naming its delay: the booster "B6-0"
            return d
        return f"{d}-{self.delay:g}"

    @property
    def each(self) -> str:
        """The designation of one of its ``count`` motors ("G80" of a cluster's "3×G80")."""
        prefix = f"{self.count}×"
        d = self.motor.designation
        return d[len(prefix):] if self.count > 1 and d.startswith(prefix) else d

    @property
    def cg(self) -> float:
        """The motor's CG at ignition, from the nose tip."""
        return self.cg_at(0.0)

    def cg_at(self, t: float) -> float:
        motor = self.motor   # mid-length (``Motor.cg_at``) read off without its array
        return self.x_aft - motor.length + (motor.length / 2.0 if motor.cg_curve is None else float(motor.cg_at(t)))


@dataclass(frozen=True)
class LaunchLug:
    """A launch lug or rail button on the body surface: drag and outline, no lift (Barrowman neglects it).

    A rail button (``kind = "button"``) is outlined as a short lug: ``length`` is its diameter along the
    body, ``outer_diameter`` its height above the body, and ``frontal_area`` the side-on area its drag acts
    on (OpenRocket RailButtonCalc: height × diameter less the notch beside the post).
    """
    name: str
    x: float                 # fore end from the nose tip
    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    structure: Structure = Structure()
    finish: str | None = None    # the bore's roughness for its internal friction; None: the rocket's
    kind: str = "lug"            # lug | button
    frontal_area: float = 0.0    # rail button: the area its drag acts on, m²
    drag_given: bool = False     # its drag is in a typed-in C_D (Rocket.drag_overrides): the build-up leaves it out
    # rail button: the volume of its material, m³, where its shape is known (an .ork's base, post and flange); None:
    # a solid cylinder of its diameter and height. Computed, not weighed: its mass is ``structure.mass`` only if given
    volume: float | None = None


@dataclass(frozen=True)
class AssumedCG:
    """A mass distribution the input only assumes (a bare mesh gives the shape, not how it is built):
    ``item``, the one in ``Rocket.masses`` so assumed; ``readings``, (how built, MassItem) for the same shape
    built in ways that bracket it (``item`` among them); ``why`` and ``remedy``, the words of the reason,
    and ``reason``, the sentence it puts in ``Rocket.incomplete`` with the rocket's CG in each reading
    (inputs/mesh/construction.py). A measured balance point (``Rocket.with_measured_cg``) settles it."""
    item: MassItem
    readings: tuple[tuple[str, MassItem], ...]
    why: str
    remedy: str
    reason: str = ""


# What a missing mass leaves unknown, in the words of the reasons of ``Rocket.mass_only`` (inputs/ork writes them
# with these), and what it still leaves unknown when the launch CG is measured (``Rocket.with_measured_cg``): the
# burnout CG, as the tables say ("not known" at burnout only).
MOTOR_MASS_MISSING = "the motor's mass is missing from the CG"
STORED_SIMULATION = "OpenRocket's stored simulation"   # a Motor's source when flown from an .ork's stored thrust
AIRFRAME_CG_MISSING = "so it has no CG"
_MEASURED_CG = {MOTOR_MASS_MISSING: "the motor's mass and burn are missing from the rocket's mass and burnout CG (the "
                                    "launch CG is the one measured)",
                AIRFRAME_CG_MISSING: "so it has no burnout CG (the launch CG is the one measured)"}

UNROUND = "not round"   # a mesh's info["part"] when it has no one axis: nothing found along the one taken is a part
ONE_PART = ("nose cone", "fin can", "transition", "body tube")   # the kinds of part a mesh alone is (classify)


def mesh_subject(kind: str, what: str) -> str:
    """What a mesh of ``kind`` (its info["kind"]: "whole", "part", …) and ``what`` (info["part"]) is, as a
    sentence's subject: "rocket", the part it is ("nose cone"), else "part" (a nose and body, fins alone)."""
    return "rocket" if kind != "part" else what if what in ONE_PART else "part"


def part_alone(rocket) -> bool:
    """A mesh read as no whole rocket (a part alone, parts apart: its verdict says which): a motor longer than it
    is not refused, nor fitted (motor_choice.with_motor, plausibility.motor_fit)."""
    return rocket.mesh is not None and rocket.mesh.info.get("kind", "whole") != "whole"


PARACHUTE_CD = 0.8   # on the nominal canopy area (OpenRocket Parachute.DEFAULT_CD; physics notes: 0.75–0.8)


def body_radius(body: tuple[BodySegment, ...], x) -> np.ndarray:
    """The radius of the body of ``body`` segments at absolute stations ``x`` (0 outside it)."""
    x = np.asarray(x, dtype=float)
    r = np.zeros_like(x)
    for seg in body:   # each segment's profile worked out at its own stations only
        inside = (x >= seg.x0) & (x <= seg.x1)
        if inside.any():
            r[inside] = np.maximum(r[inside], seg.radius(x[inside]))
    return r


def body_radius_at(body: tuple[BodySegment, ...], x: float) -> float:
    """``body_radius`` at the one station ``x``, as a float: a straight segment's radius read off (the design
    reader asks it of every fin set it reads), a shaped one's profile worked out as ``body_radius`` does."""
    r = 0.0
    for seg in body:
        if seg.x0 <= x <= seg.x1:
            if seg.table is not None or not (seg.kind == "body" or seg.r_fore == seg.r_aft):
                return float(body_radius(body, np.array([x]))[0])
            r = max(r, seg.r_fore)
    return r


def blunt_front(body) -> float:
    """The radius of the flat face the body's first segment starts with that the CP counts (a blunted nose's
    meplat, a transition forward: aero/barrowman.py ``body_components``), 0 where there is none; a face wider than
    half the segment's largest radius is ``open_front``'s (no margin; a spent booster alone is read as OpenRocket
    reads it), so 0 too."""
    first = body[0] if body else None
    if first is None or first.r_fore <= 0 or first.r_fore > 0.5 * max(first.r_fore, first.r_aft):
        return 0.0
    return first.r_fore


def open_front(body) -> str | None:
    """Why no margin can be given for a body whose first segment starts with a flat face (a bare tube, no nose
    cone), else None: the face's jump from nothing to the tube's area is a Barrowman area change (CNα = 2·A/A_ref
    at x = 0, Barrowman 1967) that neither Barrowman's sum nor OpenRocket counts (SymmetricComponentCalc: a
    tube's CNα is 0; BarrowmanCalculator only warns "open airframe forward"), so the CP would lie aft of the
    real one. A flat face is one more than half the segment's largest radius, as ``inputs/mesh/recognise`` finds
    a mesh's."""
    first = body[0]
    if first.r_fore <= 0.5 * max(first.r_fore, first.r_aft):
        return None
    return (f"the body starts with a flat face ('{first.name}', {2000 * first.r_fore:.0f} mm across), not a nose "
            "cone: its normal force at the front is not in the Barrowman CP (nor in OpenRocket's), which would lie "
            "aft of the real one; add the nose cone")


@dataclass(frozen=True)
class Recovery:
    kind: str = "parachute"      # parachute | streamer
    # One convention for every input: ``diameter`` is the canopy's nominal (flat, laid-out) diameter, the one
    # makers sell and OpenRocket stores, and ``cd`` is referenced to its area π d²/4. A flat circular canopy
    # gives 0.75–0.8 there (OpenRocket's default 0.8); the memo's 1.3 (eq. 25) is on the smaller plan-view
    # area of the inflated canopy, so it must not be used with a nominal diameter.
    diameter: float = 0.0
    cd: float = PARACHUTE_CD
    length: float = 0.0          # streamer
    width: float = 0.0
    # When it opens: "ejection" (the motor's charge, after its delay), "apogee" (electronics, or an
    # OpenRocket <deployevent> of apogee) or "altitude": a main opening on the way down as it falls through
    # ``deploy_altitude`` (m above the launch site), after the ``Rocket.drogue`` (or a free fall) from the
    # first event (OpenRocket's "altitude" deployevent; dual deploy).
    deploy: str = "ejection"
    deploy_altitude: float | None = None
    # Seconds from its event to its opening (OpenRocket's RecoveryDevice deployDelay: a drogue at apogee + 1 s).
    deploy_delay: float = 0.0
    # Devices of its stage opening with it, at its event and delay (an .ork's second parachute): their drag areas
    # add to its own (OpenRocket's BasicLandingStepper sums C_D·A over every deployed device).
    together: tuple = ()
    # How ``cd`` was had where the file gives none, as the descent says it ("OpenRocket's estimate …"); "": given
    # (or a parachute's usual 0.8).
    cd_said: str = ""
    # A streamer's fabric, kg/m², where its ``cd`` is OpenRocket's estimate for it (flight.recovery.streamer_cd, which
    # the length and it decide); 0: its cd given, or a parachute.
    material: float = 0.0


@dataclass(frozen=True)
class DragOverride:
    """A drag coefficient typed in for a component (OpenRocket's ``<overridecd>``), as OpenRocket flies it
    (BarrowmanCalculator.calculateOverrideCD): ``cd`` on the rocket's reference area at every Mach, added to the
    build-up of the parts it does not cover; the parts it covers (the component's own, or with its
    "override subcomponents" every part inside it too) carry ``drag_given`` and add nothing of their own."""
    name: str
    cd: float        # × the component's instances (a pod set's pods)


@dataclass(frozen=True)
class MotorConfiguration:
    """Which of an OpenRocket file's motor (flight) configurations the rocket is, and why that one: a file may
    hold several (a C6-5 and a B4-4, or a two-stage stack on two motor sets), each a different flight, and a view
    that gives only the motor cannot tell a reader which of them it covers."""
    number: int          # from 1, in the file's order (as --config N and --all-configs count them)
    count: int           # how many the file has
    name: str            # OpenRocket's name for it, else its motors as OpenRocket shows them ("[C6-5]")
    # Why it was chosen: "default" (the file marks it so), "config_option" (--config), "first" (the file marks
    # none: see ork/motor.choose_configuration for OpenRocket's own reading then)
    chosen_by: str
    configid: str = ""                     # its id in the file (<motorconfiguration configid>)
    default: tuple[int, str] | None = None  # the number and name of the one the file marks default, if any
    replaced: tuple[int, ...] = ()          # stages (from 1) whose motor --motor replaces

    @property
    def said(self) -> bool:
        """Whether the views name it: a file of one configuration has no other to confuse it with, and its motor
        line already says what flies (the JSON gives it anyway, for a program that reads every file alike)."""
        return self.count > 1

    def short(self) -> str:
        """Which it is, in a few words: "configuration 4 of 5, [C6-5]" (", stage 1's motor replaced by --motor")."""
        return f"configuration {self.number} of {self.count}, {self.name}{self._swapped()}"

    def _swapped(self) -> str:
        """", stages 1 and 2's motors replaced by --motor" (was "stage 1, 2's motor"), or nothing."""
        if not self.replaced:
            return ""
        *first, last = self.replaced
        stages = f"stages {', '.join(map(str, first))} and {last}'s motors" if first else f"stage {last}'s motor"
        return f", {stages} replaced by --motor"

    def words(self, others: str = "--config N, --all-configs") -> str:
        """The one sentence every view names it by (analyze's and fly's headers, the report's page 1); ``others``:
        the options of the command that shows it that reach another."""
        return f"{self.short()}: {self.why()} (others: {others})"

    def why(self) -> str:
        """Why this one: "the file's default", "chosen with --config; the file's default is 1, [C6-5]", …"""
        other = self.default is not None and self.default[0] != self.number
        asked = "chosen with --config" + (f"; the file's default is {self.default[0]}, {self.default[1]}" if other
                                          else "")
        return {"default": "the file's default", "config_option": asked,
                "first": "the first, as the file marks none its default"}[self.chosen_by]

    def to_dict(self) -> dict:
        return {"config": self.number, "count": self.count, "name": self.name, "chosen_by": self.chosen_by,
                "default_config": None if self.default is None else self.default[0], "configid": self.configid,
                "motor_replaced_stages": list(self.replaced)}


@kept.hash_kept   # (a sweep chunk's flights hash the same rocket in each kept look-up: its tables, its drag)
@dataclass(frozen=True)
class Rocket:
    name: str
    body: tuple[BodySegment, ...]
    fins: tuple[FinSet, ...] = ()
    masses: tuple[MassItem, ...] = ()
    motor: MotorMount | None = None
    recovery: Recovery | None = None   # what it lands under (the main of a dual deploy)
    lugs: tuple[LaunchLug, ...] = ()
    tube_fins: tuple[TubeFinSet, ...] = ()
    pods: tuple[Pod, ...] = ()
    finish: str | None = None        # surface finish for skin friction (flight/drag.py FINISHES)
    fin_section: str | None = None   # fin edge profile: square | rounded | airfoil | wedge
    source: str = ""
    length_unit: str = "m"       # the units the input was written in, for display
    mass_unit: str = "kg"
    warnings: tuple[str, ...] = ()
    # Why no margin verdict can be given (a nose cone alone, an exploded assembly, parts the aerodynamics
    # does not model): each a sentence for the user. Empty for a rocket the analyses fully cover.
    incomplete: tuple[str, ...] = ()
    mesh: object | None = field(default=None, compare=False)  # the source mesh, when there is one
    # Dual deploy: the device that opens at the first event (apogee, or the motor's charge) when
    # ``recovery`` waits for its altitude; None there: a free fall to the main.
    drogue: Recovery | None = None
    # An .ork's devices of two first events (one at the motor's ejection, one at apogee): ((recovery, drogue)
    # flown with a charge, (recovery, drogue) flown with none), chosen by the motor flown (flight.ejection.by_charge)
    recovery_choices: tuple = ()
    assumed_cg: AssumedCG | None = None   # its reason is one of ``incomplete``; None: the CG is not assumed
    # Motors of stages above the burning one, carried as fixed masses (``stacking.unlit_motor``): the burning
    # motor's charge or burnout lights the next, so its delay (a booster's 0) is no recovery's.
    upper_motors: int = 0
    # Every motor carried as a fixed mass (``upper_motors`` and a second motor in the burning stage): the rocket's
    # motors together decide its class (safety_code.classify, NFPA 1122: no more than 320 N·s in all).
    unlit_motors: tuple[MotorMount, ...] = ()
    # Those of them lit beside the motor flown, in its stage (an .ork's core and pods, two mounts): one burn per stage
    # is modelled (the rocket is incomplete), and the motor line names them too.
    beside_motors: tuple[MotorMount, ...] = ()
    # Recovery devices of the nose section carried but never opened (an .ork's deployevent "never"): named where
    # its descent is judged, so a fall under none reads as that, not as no device fitted.
    unopened: tuple[str, ...] = ()
    # The motors of pods and side boosters (an .ork podset, parallelstage or boosterset), not fired but carried as a
    # fixed mass: each mount's ``count`` is every pod's motors together (pods × its cluster). They count in the
    # rocket's class as every other motor it carries (safety_code.carried).
    pod_motors: tuple[MotorMount, ...] = ()
    # The motors the input has but cannot fly, each said whole ("motor Estes Z999-3 in 'MMT' named but not found in
    # the bundled library", "a motor in 'MMT' that names no designation"), each with its reason in ``incomplete``:
    # the views say so, never that the design has none.
    motors_missing: tuple[str, ...] = ()
    # The reasons of ``incomplete`` about the mass alone (a motor not found, an airframe with no mass): the
    # aerodynamics is whole, so the CP still means something; the mass and CG do not.
    mass_only: tuple[str, ...] = ()
    # The launch CG was measured (``--cg``, ``with_measured_cg``): the rocket as it flies, its motor in place, so it
    # is the rocket's launch CG even when the model's mass is missing (``analysis.assessed``).
    cg_measured: bool = False
    # The mass itself is an assumption (a bare mesh read as solid PLA: no --mass, --material, --density or --wall);
    # ``--cg`` settles the CG, not this. Nothing that rests on the mass being the rocket's (its class by NFPA 1122's
    # 1,500 g, safety_code.classify; any flight, ``flies_whole``) is decided by it.
    mass_assumed: bool = False
    # Drag coefficients typed in for components (an .ork's <overridecd>): flight/drag.py adds them, and leaves out
    # the parts marked ``drag_given``.
    drag_overrides: tuple[DragOverride, ...] = ()
    # The OpenRocket motor configuration this rocket is (an .ork's; None for other inputs or a file of none)
    motor_configuration: MotorConfiguration | None = None
    # Why no motor lights on the pad in that configuration (an .ork's upper-stage motor waiting for a booster with
    # none: ork/staging.unlit_on_pad); "" when one does. Its motors are then carried (``unlit_motors``), none burns,
    # and it is no go: OpenRocket flies nothing.
    unlit: str = ""
    # The design file's own [launch] table in SI (inputs.design.launch_conditions: only the keys it gives), as
    # sorted (key, value) pairs (hashable): the launch the Python API assesses and flies a Rocket from unless given
    # another, as the commands take the file's. Empty for a mesh, an .ork (the CLI flies its saved simulations'
    # rod and site only where told: it notes them) and a design without one.
    launch_table: tuple[tuple[str, object], ...] = ()
    # Results of pure functions of this rocket that one assessment asks more than once (its structure's mass parts,
    # for analyze and its flights; Barrowman at the rail exit's Mach), kept with it (``kept.on``); a rocket made
    # from it by ``replace`` starts with none.
    kept: dict = field(default_factory=dict, init=False, compare=False, repr=False)

    # The rocket is frozen, so what is read off its parts (its length, reference diameter, whether it is assessed
    # whole) is worked out once: an assessment asks each of them hundreds of times.
    @cached_property
    def length(self) -> float:
        return max(s.x1 for s in self.body)

    @property
    def overall_length(self) -> float:
        """The rocket's overall length from the nose tip: its parts' extent, swept fin tips, tube fins or pods
        reaching behind the body's aft end included (OpenRocket's FlightConfiguration.getLength, its components'
        bounds; a motor is not one of them). ``length`` is the body's own; % of length margins are on this."""
        return self.lowest_point

    @cached_property
    def drawn_length(self) -> float:
        """``overall_length`` with a motor hanging out of the tail (a minimum-diameter build's): what a side
        view shows."""
        return max(self.overall_length, self.motor.x_aft if self.motor is not None else 0.0)

    @cached_property
    def lowest_point(self) -> float:
        """Where the rocket stands on the pad, from the nose tip: the body's aft end, or fin tips, tube fins or a pod
        reaching behind it (swept fins standing on their tips ride the rail that much less: OpenRocket's
        SimulationStatus takes its effective rod length to the configuration's bounds so)."""
        return max((self.length, *(f.x_aft for f in self.fins), *(t.x1 for t in self.tube_fins),
                    *(s.x1 for p in self.pods for s in p.body), *(f.x_aft for p in self.pods for f in p.fins)))

    @property
    def launch_conditions(self) -> dict:
        """``launch_table`` as the dict ``flight.rail.Launch.from_conditions`` and ``studies.assess.with_own_launch``
        take."""
        return dict(self.launch_table)

    def with_measured_cg(self) -> "Rocket":
        """The rocket when its launch CG is measured (``--cg``): an assumed mass distribution no longer
        decides the margin, so its reason leaves ``incomplete``; every other reason stays, a missing mass's saying
        what is still missing (a motor not found: the burnout CG and the mass, not the launch CG, the one measured)."""
        def said(reason: str) -> str:
            if reason in self.mass_only:
                for unknown, still in _MEASURED_CG.items():
                    reason = reason.replace(unknown, still)
            return reason
        assumed = self.assumed_cg.reason if self.assumed_cg is not None else None
        return replace(self, assumed_cg=None, incomplete=tuple(said(r) for r in self.incomplete if r != assumed),
                       mass_only=tuple(map(said, self.mass_only)), cg_measured=True)

    @cached_property
    def parts_cg_known(self) -> bool:
        """Whether the parts give the launch CG (before a measured --cg replaces it): no mass missing or only
        assumed, and no mesh whose own CG is an assumption (a bare mesh's build, or --mass alone: a weight, not where
        it is). A mesh built of what is stated (--material, --density, --wall) gives its CG as a design's parts do."""
        return not self.mass_only and not self.mass_assumed and self.assumed_cg is None

    @cached_property
    def cp_assessed(self) -> bool:
        """Whether the whole rocket's CP means something: a complete model, or one incomplete in its mass
        alone (``mass_only``, a mesh's assumed build), whose aerodynamics is all there. A part alone (a nose
        cone, a fin can), an exploded assembly or a component not modelled has a CP of no rocket."""
        own = set(self.mass_only) | ({self.assumed_cg.reason} if self.assumed_cg is not None else set())
        return all(reason in own for reason in self.incomplete)

    @cached_property
    def flies_whole(self) -> bool:
        """Whether a flight of the model is the rocket's: its mass and its aerodynamics all there. A part missing
        (a component not modelled, a pod inside a pod, side boosters) or a mass missing (``mass_only``) would fly
        another rocket, so nothing is flown; nor is a mass only assumed (``mass_assumed``: a bare mesh as solid
        PLA weighs what no printed or cardboard rocket does, and the flight rests on it)."""
        return self.cp_assessed and not self.mass_only and not self.mass_assumed

    @property
    def no_motor_words(self) -> str:
        """How the views say there is no motor: none in the design, one it names that was not found, or none lit
        on the pad (``unlit``)."""
        return self.unlit or " and ".join(self.motors_missing) or "no motor in the design"

    @property
    def beside_words(self) -> str:
        """", and beside it the Estes C6-5 (counted as a fixed mass: …)" after the motor line's motor, for the motors
        lit in its stage beside it (``beside_motors``: a mixed cluster, an .ork's C6 core and A3T pods), which the
        line named not; "" where there are none."""
        if not self.beside_motors:
            return ""
        named = " and ".join(f"{b.motor.manufacturer} {b.sold_name}".strip() for b in self.beside_motors)
        return f", and beside it the {named} (counted as a fixed mass: one burn per stage is modelled)"

    @property
    def configuration_words(self) -> str:
        """The motor configuration flown as every view names it (MotorConfiguration.words); "" when it is not said
        (no configuration, or the file's only one)."""
        c = self.motor_configuration
        return c.words() if c is not None and c.said else ""

    @property
    def unrecognised(self) -> bool:
        """A mesh with no one axis (two bodies side by side, a cube): the profile, fins and CP found along the
        axis taken are no parts of anything, so no view shows them; only the mesh's own volume, mass and CG."""
        return getattr(self.mesh, "info", {}).get("part") == UNROUND

    @property
    def where_a_motor_goes(self) -> str:
        """How a motor is added to this input, for the messages that miss one (the report's too, so no option
        only some commands have)."""
        if not self.source:   # built in code: no file to add one in, no command to give --motor to
            return ("motor=windtunnel.MotorMount(motor, x_aft, delay) to the Rocket (dataclasses.replace(rocket, "
                    "motor=…); a bundled Motor and its delay: windtunnel.inputs.motors.find(\"C6-5\"))")
        if self.mesh is not None:
            return "a [motor] table in --with extras.toml"
        if self.source.lower().endswith(".ork"):
            return "a motor in the OpenRocket design's motor configuration"
        return "[motor] in the design file"

    @property
    def motor_advice(self) -> str:
        """How to add a motor, for the warning and check that miss one: the input's own way, and the option the
        commands that print them (analyze, report) and fly and batch take, for a user trying motors out."""
        if not self.source:
            return self.where_a_motor_goes
        return f"{self.where_a_motor_goes}, or --motor C6-5 with analyze, report, fly or batch"

    @cached_property
    def reference_diameter(self) -> float:
        """The maximum body diameter (Barrowman's reference length)."""
        return 2.0 * max(max(s.r_fore, s.r_aft) for s in self.body)

    @cached_property
    def reference_area(self) -> float:
        return math.pi * self.reference_diameter**2 / 4.0

    def radius(self, x) -> np.ndarray:
        """Body radius at absolute stations (0 outside the body)."""
        return body_radius(self.body, x)

    def profile(self) -> tuple[np.ndarray, np.ndarray]:
        """(x, r) of the whole outer profile, nose tip to tail, with steps kept as vertical edges."""
        xs, rs = [], []
        for seg in self.body:
            x = seg.stations()
            xs.append(x)
            rs.append(seg.radius(x))
        return np.concatenate(xs), np.concatenate(rs)
