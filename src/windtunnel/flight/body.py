"""The rocket as a rigid body in moving air: the forces and moments the rigid flight integrates.

State s = [x, y, z, vx, vy, vz, ux, uy, uz, wx, wy, wz]: CG position and velocity (x east, y north, z up),
the unit vector of the body axis (nose direction) and the angular velocity. Roll is left out: a model rocket
spins slowly and symmetrically, and with no roll the attitude is the axis alone (ω stays ⟂ the axis).

With v_rel = v − wind (the airspeed vector), α the angle between the axis and v_rel, q = ½ρ|v_rel|²:
- axial force −q A C_D(M, Re) f(α) along the axis: the zero-lift drag build-up of ``drag.py`` scaled by
  ``drag.axial_factor`` (Niskanen 2013 §3.4.7, OpenRocket's axial drag coefficient: 1.3 × at 17°, 0 at 90°);
- normal force q A CN(α) towards the crossflow, from ``aero/alpha.py`` (Barrowman at small α, body and fin
  crossflow to 90°), acting at CP(α): restoring moment q A (Σ CN_i x_i − CN x_cg) about the CG;
- thrust along the axis, weight m g down (memo eq. 28 in vector form);
- pitch damping −(C2A + C2R) ω, with the aerodynamic C2A = ½ ρ V A Σ CNα_i (x_i − x_cg)² over the
  components (Barrowman 1967; Mandell, Caporaso & Bengen, *Topics in Advanced Model Rocketry*, the chapter
  on dynamic stability) and the jet damping C2R = ṁ (x_nozzle − x_cg)² (Mandell et al., ibid.);
- I(t) dω/dt = M with the pitch inertia of ``mass.py`` (structure + motor as a uniform cylinder whose mass
  falls with impulse delivered). The İ ω term is left out: for the Alpha-like example İ/I ≈ 0.1 /s during
  the burn against a damping rate C2/I ≈ 3.5 /s.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from .. import kept
from ..aero.alpha import Angles, Coefficients, alpha_model, kept_model, shadow_roll
from ..aero.barrowman import barrowman, lifting_cn_alpha
from ..aero.lateral import lateral_area, plates_only
from ..aero.mach_sweep import lifting_sums
from ..aero.supersonic import CP_SUBSONIC_END, MAX_MACH as AERO_MAX_MACH, STUBBY_CP_END
from .drag import MACH_LIMIT, MAX_MACH, DragModel, axial_factor, axial_factors, mach_terms, reynolds_cf
from .drag_rows import DragRows, signature, subsonic_terms
from .libm import each_float, pow_each
from ..model import Rocket
from .atmosphere import G0
from .motor_curve import thrust_and_mass
from .vehicle import Vehicle, structure_sum

ALPHA_POINTS = 721          # CN(α) table over 0–180° (0.25° apart)
AIR_STEP = 5.0              # m between the rows of the tabulated atmosphere (error ~1e-7 relative)
AIR_BOTTOM = -500.0         # m, the lowest height tabulated
AIR_TOP = 30000.0           # m, the highest (above it the atmosphere is asked directly)


class DragTable:
    """The drag build-up's C_D(M, Re) on a grid (M every 0.01, Re every 0.02 in log10), cells filled as the
    flight reaches them and interpolated bilinearly: the transonic and supersonic build-up costs several
    microseconds a call, the grid a fraction (within 0.1 % of the build-up, at its kinks; 1e-4 elsewhere)."""

    MACH_STEP, LOG_RE_STEP = 0.01, 0.02
    # What every drag model takes of a grid column's Mach number and of a row's Reynolds number (drag.mach_terms,
    # drag.reynolds_cf), worked out once for every table: (M, its terms) by column i, (Re, its C_f) by row j
    _mach_terms: dict = {}
    _reynolds_cf: dict = {}

    def __init__(self, cd):
        self.cd, self.values = cd, {}
        self.cells: dict = {}    # (i, j) → the cell's bilinear coefficients: one look-up a call
        model = getattr(cd, "__self__", None)   # a build-up's own cd: its corners from the terms shared
        self.model = model if type(model) is DragModel and cd == model.cd else None
        self.shared = None   # the ``SharedCorners`` its corners are worked out in, with others' (and its row there)
        self.row = 0

    def _at(self, i: int, j: int) -> float:
        value = self.values.get((i, j))
        if value is None:
            if self.shared is not None:
                value = self.shared.at(i, j).item(self.row)
            elif self.model is None:
                value = self.cd(i * self.MACH_STEP, 10.0 ** (j * self.LOG_RE_STEP))
            else:   # DragModel.cd's operations, its Mach's and Reynolds number's terms found
                m, terms = self._mach_terms.get(i) or self._mach_column(i)
                reynolds, cf = self._reynolds_cf.get(j) or self._reynolds_row(j)
                value = self.model.cd_with(m, reynolds, terms, cf)
            self.values[(i, j)] = value
        return value

    @classmethod
    def _mach_column(cls, i: int) -> tuple[float, tuple]:
        mach = i * cls.MACH_STEP
        m = MAX_MACH if MAX_MACH < mach else mach   # DragModel.cd's min(mach, MAX_MACH)
        found = cls._mach_terms[i] = (m, mach_terms(m))
        return found

    @classmethod
    def _reynolds_row(cls, j: int) -> tuple[float, float]:
        reynolds = 10.0 ** (j * cls.LOG_RE_STEP)
        found = cls._reynolds_cf[j] = (reynolds, reynolds_cf(reynolds))
        return found

    def cell(self, i: int, j: int) -> tuple[float, float, float, float]:
        """A cell's C_D at its corner (i, j) and its bilinear coefficients from the corners c00, c10 = (i + 1, j),
        c01, c11, kept: (c00, c10 − c00, c01 − c00, c11 − c01 − c10 + c00)."""
        c00, c10, c01, c11 = self._at(i, j), self._at(i + 1, j), self._at(i, j + 1), self._at(i + 1, j + 1)
        coefficients = self.cells[(i, j)] = (c00, c10 - c00, c01 - c00, c11 - c01 - c10 + c00)
        return coefficients

    def __call__(self, mach: float, reynolds: float) -> float:
        x = mach / self.MACH_STEP
        y = math.log10(reynolds if reynolds > 1.0 else 1.0) / self.LOG_RE_STEP
        i, j = int(x), int(y)
        wx, wy = x - i, y - j
        c00, c_x, c_y, c_xy = self.cells.get((i, j)) or self.cell(i, j)
        return c00 + wx * c_x + wy * (c_y + wx * c_xy)


class _CellBlocks:
    """Drag cells' bilinear coefficients of one or more tables, (4, tables) a cell, kept in one array by cell in the
    order they are first asked (its room doubled as it fills): ``FreeRows._cells`` takes every body's coefficients of
    the cells it is in with one index of it."""

    ROOM = 64   # cells the array first has room for

    def __init__(self, size: int):
        self.size = size             # tables
        self.slots: dict = {}        # (i, j) → the cell's row k of ``store``
        self.store = np.empty((self.ROOM, 4, size))   # (room, 4, tables): rows 0 … len(slots) − 1 filled

    def slot(self, i: int, j: int) -> int:
        """Cell (i, j)'s row in ``store``, its coefficients worked out (``_coefficients``) when first asked."""
        k = self.slots.get((i, j))
        if k is None:
            k = len(self.slots)
            if k == len(self.store):   # full: a new array of twice the room (what was taken of the old is a copy)
                self.store = np.concatenate([self.store, np.empty_like(self.store)])
            self.store[k] = self._coefficients(i, j)
            self.slots[(i, j)] = k
        return k

    def cells(self, i: int, j: int) -> np.ndarray:
        """The bilinear coefficients (4, tables) of cell (i, j) of every table, as ``DragTable.cell`` makes them."""
        k = self.slot(i, j)
        return self.store[k]

    def _coefficients(self, i: int, j: int):
        raise NotImplementedError


class SharedCorners(_CellBlocks):
    """The grid corners of many drag tables worked out together: a sweep chunk's flights, flown in lock-step, reach
    much the same corners of their tables at much the same time, each corner's C_D of every table at once
    (``DragRows.cd_with``: ``DragModel.cd_with``'s operations elementwise, so each table's corner is its model's
    own to the bit), kept as one array by corner."""

    SMALLEST = 8   # fewer tables alike are left to fill their corners each alone

    def __init__(self, tables: list):
        super().__init__(len(tables))   # every table's cell coefficients, (4, tables) a cell
        self.rows = DragRows([t.model for t in tables])
        self.corners: dict = {}   # (i, j) → every table's C_D there, in the order of ``tables``
        for n, t in enumerate(tables):
            t.shared, t.row = self, n

    def at(self, i: int, j: int) -> np.ndarray:
        """Each table's C_D at corner (i, j)."""
        values = self.corners.get((i, j))
        if values is None:
            m, terms = DragTable._mach_terms.get(i) or DragTable._mach_column(i)
            reynolds, cf = DragTable._reynolds_cf.get(j) or DragTable._reynolds_row(j)
            values = self.corners[(i, j)] = self.rows.cd_with(m, reynolds, terms, cf)
        return values

    def _coefficients(self, i: int, j: int) -> tuple:
        """Cell (i, j)'s coefficients of every table, ``DragTable.cell``'s operations elementwise (kept: the chunk's
        flights come back to the same cells)."""
        c00, c10, c01, c11 = (self.at(a, b) for a, b in ((i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)))
        return c00, c10 - c00, c01 - c00, c11 - c01 - c10 + c00

    @classmethod
    def share(cls, tables: list) -> None:
        """Give the tables not yet sharing their corners, whose models' build-ups stack (``drag_rows.signature``;
        no rail buttons, no nose of unknown wave drag), a ``SharedCorners`` with the others alike."""
        free = [t for t in {id(t): t for t in tables}.values()
                if t.shared is None and t.model is not None and not t.model.unknown_wave]
        for members in _stacking([t.model for t in free]):
            cls([free[n] for n in members])


def _stacking(models: list) -> list[list[int]]:
    """The drag build-ups of ``models`` that stack (one ``drag_rows.signature``, no rail buttons), group by group
    (their indices, ascending), each group of at least ``SharedCorners.SMALLEST``."""
    groups: dict = {}
    for n, model in enumerate(models):
        key = None if model.buttons else signature(model)
        if key is not None:
            groups.setdefault(key, []).append(n)
    return [members for members in groups.values() if len(members) >= SharedCorners.SMALLEST]


class _OwnCells(_CellBlocks):
    """A drag table that shares its corners with none, as ``SharedCorners`` of it alone (``FreeRows._cells``): the
    coefficients of a cell, (4, 1), its own ``DragTable.cell``'s."""

    def __init__(self, table: DragTable):
        super().__init__(1)
        self.table = table

    def _coefficients(self, i: int, j: int) -> np.ndarray:
        table = self.table
        return np.array(table.cells.get((i, j)) or table.cell(i, j))[:, None]


_CELL_CODE = 1 << 20   # a drag cell's (i, j), 0 ≤ i, j < this, and its SharedCorners' index as one number


FIRST_TOP = 3000.0   # m, the rows every table starts with


def _rows(atmosphere, start: int, top: float) -> list:
    """``AirTable``'s rows from the ``start``-th to the first past ``top``."""
    top = min(top, AIR_TOP)
    n = int((top - AIR_BOTTOM) / AIR_STEP) + 2
    heights = AIR_BOTTOM + AIR_STEP * np.arange(start, n)
    return list(zip(*(column.tolist() for column in atmosphere.fast_array(heights))))


@functools.lru_cache(maxsize=8)
def _first_rows_array(atmosphere) -> np.ndarray:
    """``_first_rows`` as one (3, rows) array, the rows' (density, speed of sound, viscosity) each along one
    (``FreeRows``' look-ups of many heights at once take along it: twice as fast as rows of three)."""
    return np.ascontiguousarray(np.array(_first_rows(atmosphere)).T)


@functools.lru_cache(maxsize=8)
def _first_rows(atmosphere) -> tuple:
    """The rows to ``FIRST_TOP`` of an atmosphere (a value), worked out as every table's first: the flights of a
    sweep or a dispersion share them."""
    return tuple(_rows(atmosphere, 0, FIRST_TOP))


class AirTable:
    """``Atmosphere.fast`` tabulated every 5 m and interpolated linearly: the same air, ten times cheaper."""

    def __init__(self, atmosphere):
        self.atmosphere = atmosphere
        try:
            self.first = _first_rows(atmosphere)   # the rows every table of this air starts with (shared)
            self.rows: list = list(self.first)
        except TypeError:   # an atmosphere that cannot be hashed: its own
            self.first = None
            self.rows = _rows(atmosphere, 0, FIRST_TOP)

    def _extend(self, top: float) -> None:
        self.rows += _rows(self.atmosphere, len(self.rows), top)   # in place: ds/dt holds the list

    def __call__(self, z: float) -> tuple[float, float, float]:
        if z >= AIR_TOP - AIR_STEP:
            return self.atmosphere.fast(z)
        x = (max(z, AIR_BOTTOM) - AIR_BOTTOM) / AIR_STEP
        i = int(x)
        if i + 1 >= len(self.rows):
            self._extend(2.0 * z + 1000.0)
        w = x - i
        r0, r1 = self.rows[i], self.rows[i + 1]
        return r0[0] + w * (r1[0] - r0[0]), r0[1] + w * (r1[1] - r0[1]), r0[2] + w * (r1[2] - r0[2])


@dataclass(frozen=True)
class Stability:
    """The linear pitch dynamics at one instant (Mandell et al.): I θ̈ + C2 θ̇ + C1 θ = 0."""
    name: str
    time: float
    airspeed: float
    corrective: float        # C1 = ½ρV² A CNα (x_cp − x_cg), N·m/rad
    damping: float           # C2 = C2A + C2R, N·m·s/rad
    aerodynamic_damping: float
    jet_damping: float
    inertia: float           # kg·m²
    cg: float
    cp: float

    @property
    def natural_frequency(self) -> float:
        """f_n = sqrt(C1/I)/2π, Hz (nan when C1 ≤ 0: no oscillation, the disturbance grows)."""
        return math.sqrt(self.corrective / self.inertia) / (2 * math.pi) if self.corrective > 0 else float("nan")

    @property
    def damping_ratio(self) -> float:
        """ζ = C2 / (2 sqrt(C1 I))."""
        return self.damping / (2 * math.sqrt(self.corrective * self.inertia)) if self.corrective > 0 else float("nan")

    @property
    def regime(self) -> str:
        """The dynamics in one word: unstable (C1 ≤ 0), underdamped (ζ < 0.05), well_behaved, overdamped
        (ζ > 0.3)."""
        if self.corrective <= 0:
            return "unstable"
        z = self.damping_ratio
        return "underdamped" if z < 0.05 else "well_behaved" if z <= 0.3 else "overdamped"

    @property
    def guidance(self) -> str:
        # Mandell's "overdamped" is ζ past his 0.3; a second-order system still overshoots below ζ = 1 (critical)
        heavy = ("overdamped: returns slowly, without oscillating" if self.damping_ratio >= 1.0
                 else "heavily damped: returns slowly, overshooting less (ζ below 1 still oscillates)")
        return {"unstable": "unstable: no corrective moment",
                "underdamped": "underdamped: oscillates long after a gust", "well_behaved": "well behaved",
                "overdamped": heavy}[self.regime]

    def guidance_beside(self, diameter: float, required: float, flown: tuple | None = None) -> str:
        """``guidance``, and where the static margin here, (CP − CG)/d at small α (what C1 is made of), is below
        ``required`` calibers, that it is low: ζ alone reads as reassurance (a weak C1 gives a "well behaved" ζ).
        ``flown``: (α rad, the margin at that α) the flight had here: ζ is of small α, and where the CP at the α
        flown has moved forward past the required margin, or past the CG, the word says so (a rail exit at α 30.8°,
        −0.22 cal there, read "well behaved" beside its 1.35 cal at α 0); never "well behaved" then."""
        margin = (self.cp - self.cg) / diameter
        alpha, at_alpha = flown if flown is not None else (0.0, margin)
        lowered = math.degrees(alpha) >= 0.5 and at_alpha < margin   # (still air: α 0, the margin there as at rest)
        if self.corrective <= 0 or (margin >= required and not (lowered and at_alpha < required)):
            return self.guidance
        if lowered and at_alpha < required:   # the α flown is what lowers it
            deg = f"{math.degrees(alpha):.1f}°"
            if at_alpha < 0:   # (no word of its damping: it is not flying about a stable trim)
                unstable = f"unstable at its α {deg}: the CP ahead of the CG ({at_alpha:.2f} cal)"
                return unstable if self.regime == "well_behaved" else f"{self.guidance}; {unstable}"
            low = f"a low margin at its α {deg} ({at_alpha:.2f} cal, {required:g} cal required)"
        else:
            low = f"a low margin ({margin:.2f} cal, {required:g} cal required)"
        return f"damped well, but {low}" if self.regime == "well_behaved" else f"{self.guidance}; {low}"

    def to_dict(self) -> dict:
        return {"time": self.time, "airspeed": self.airspeed, "corrective_moment_coefficient": self.corrective,
                "damping_moment_coefficient": self.damping, "aerodynamic_damping": self.aerodynamic_damping,
                "jet_damping": self.jet_damping, "inertia": self.inertia, "cg": self.cg, "cp": self.cp,
                "natural_frequency": self.natural_frequency, "damping_ratio": self.damping_ratio,
                "regime": self.regime}


LIFTING = ("fin", "tube")            # alpha.py's terms whose lift slope changes with Mach (Diederich, ring wing)
LIFTING_KINDS = ("fins", "tube fins")  # the same parts among barrowman.py's components
MACH_GRID_M2 = (0.0, 0.27, 0.54, 0.81)  # M² where the lift of fins and tube fins is taken (to M 0.9)
TABLE_MACH = math.sqrt(MACH_GRID_M2[-1])  # above it the lift is ``NormalForce.fast``'s, tabulated in Mach
FAST_FROM = CP_SUBSONIC_END   # from here the fins' CP moves aft (aero/supersonic.py): ``NormalForce.fast``
FAST_STEP = 0.01              # Mach between its rows (linear between them: the slope within 3e-4, at Mach 1.5)
FAST_POINTS = round((AERO_MAX_MACH - FAST_FROM) / FAST_STEP) + 1
FAST_TOP = AERO_MAX_MACH      # above it the lift and CP are held at their values there


@dataclass(frozen=True)
class NormalForce:
    """The CN(α) model of ``aero/alpha.py`` tabulated for the inner loop, split into the body (Mach-free in
    Barrowman's and Jorgensen's terms) and the lifting surfaces, whose lift slope and CP move with Mach
    (aero/supersonic.py: Diederich's β, the transonic blend, 4/β with the tip Mach cone; the fin CP aft of the
    quarter chord past Mach 0.5): CN(α, M) = CN_body(α) + r(M) CN_fins(α), r(M) = CNα_fins(M) / CNα_fins(M_model),
    and the fins' moment r(M) (Σ CN_i x_i)_fins(α) + q(M) CN_fins(α), q(M) = r(M) Δx̄(M) their CP's shift since the
    model's Mach: at α → 0 the flight's CNα and CP are then the static analysis's at its Mach (``fast``)."""
    step: float                          # α between table rows, rad
    ratio: tuple[float, ...]             # r at MACH_GRID_M2
    sums_body: tuple[float, float, float]    # Σ CNα_i, Σ CNα_i x_i, Σ CNα_i x_i² (Barrowman components)
    sums_lifting: tuple[float, float, float]
    # per row i (of ALPHA_POINTS − 1): the body's and the lifting surfaces' CN/sin α and Σ CN_i x_i / sin α, each
    # with its step to row i + 1 (the inner loop's), as [cn_b, d_cn_b, cn_f, d_cn_f, mom_b, d_mom_b, mom_f, d_mom_f]
    # (read-only; the NormalForce is never hashed or compared)
    columns: np.ndarray = None
    rocket: Rocket = None   # whose lifting sums past Mach 0.5 ``fast`` tabulates, when a flight first goes that fast
    roll: float | None = None   # Barrowman's extra roll flown (``most_restoring_roll``); None: the least stable

    @functools.cached_property
    def fast(self) -> np.ndarray:
        """Rows n = 0 … FAST_POINTS − 2 at Mach FAST_FROM + n FAST_STEP: [r, Δr, q, Δq, e, Δe], each with its step
        to row n + 1, e(M) = (Σ CNα x²)_fins(M) − r(M) (Σ CNα x²)_fins(M_model) (the pitch damping's); from
        ``mach_sweep.lifting_sums``, the static analysis's sums (at ``roll`` when one is fixed)."""
        return _fast_table(self.rocket, self.sums_lifting, self.roll)

    @functools.cached_property
    def fast_rows(self) -> list:
        """``fast`` as lists of plain floats (``free``'s look-ups)."""
        return self.fast.tolist()

    @functools.cached_property
    def rows(self) -> list:
        """``columns``' rows as lists of plain floats for ``free``'s look-ups, each made when ``free`` first reaches it
        (None till then): a body flown with others (``FreeRows``, which reads the array) mostly reaches few."""
        return [None] * len(self.columns)


def _sums(components) -> tuple[float, float, float]:
    """Σ CNα_i, Σ CNα_i x_i, Σ CNα_i x_i²: C2A = ½ρVA (S2 − 2 x_cg S1 + x_cg² S0) (Mandell et al.)."""
    comps = list(components)
    return (sum(c.cn_alpha for c in comps), sum(c.cn_alpha * c.cp for c in comps),
            sum(c.cn_alpha * c.cp ** 2 for c in comps))


def _table_angles() -> Angles:
    """The tables' α grid, 0–180°, its ends moved off the 0/0 limits of CN/sin α (shared by every table)."""
    alpha = np.linspace(0.0, math.pi, ALPHA_POINTS)
    alpha[0], alpha[-1] = 1e-7, math.pi - 1e-7
    return Angles(alpha)


TABLE_ANGLES = _table_angles()


@kept.by_value(256)   # a sweep of one fin set tabulates the body's and the other sets' same terms in every variant
def _term_arrays(term) -> tuple[np.ndarray, np.ndarray]:
    """A term's CN and CN·x on the tables' grid (``Term.cn``, ``Term.cp``: read-only)."""
    cn = term._cn(TABLE_ANGLES)
    arrays = cn, cn * term._cp(TABLE_ANGLES)
    for a in arrays:
        a.setflags(write=False)
    return arrays


def _table(terms: tuple) -> tuple[np.ndarray, np.ndarray]:
    """CN/sin α and Σ CN_i x_i / sin α of ``terms``, summed from 0 in their order: the force and moment need no
    division by sin α."""
    cn = moment = np.zeros_like(TABLE_ANGLES.a)
    for t in terms:
        term_cn, term_moment = _term_arrays(t)
        cn, moment = cn + term_cn, moment + term_moment
    arrays = cn / TABLE_ANGLES.s, moment / TABLE_ANGLES.s
    for a in arrays:
        a.setflags(write=False)   # (kept by value: shared)
    return arrays


_body_table = kept.by_value(64)(_table)   # the same body's terms in every variant of a sweep of other parts


def _tables(rocket: Rocket, mach: float, roll: float | None = None) -> NormalForce:
    # a plate-finned rocket's lateral area has ``alpha_model``'s own roll search (and its outline is the one fin
    # set's shadow): the one kept on the rocket (an assessment's, a sweep chunk's) is found, not searched again;
    # so is the α model itself, the one its assessment made at this Mach (the same call: its Barrowman and lateral
    # area are those kept on the rocket too). At a ``roll`` given (``most_restoring_roll``) the fins' shadow is the
    # one seen along that roll's crossflow (as ``inputs/ork/compare.py`` takes OpenRocket's unrolled flight).
    if roll is not None:
        model = alpha_model(rocket, mach, Coefficients(roll=shadow_roll(roll)), aero=barrowman(rocket, mach, roll))
    elif plates_only(rocket):
        lateral = lateral_area(rocket)   # (before Barrowman's, as alpha_model's argument was)
        model = kept_model(rocket, mach, barrowman(rocket, mach), lateral)
    else:
        model = alpha_model(rocket, mach)
    comps = model.barrowman.components
    lift_comps = [c for c in comps if c.kind in LIFTING_KINDS]
    base = sum(c.cn_alpha for c in lift_comps)
    ratio = []
    for m2 in MACH_GRID_M2:
        try:
            lift = lifting_cn_alpha(rocket, math.sqrt(m2)) if roll is None else \
                _lifting_sums_at(rocket, [math.sqrt(m2)], roll)[0][0]
        except ValueError:
            # Fins too stubby for the fin-CP method past Mach 0.5 (aero/supersonic.py): the lift is held at
            # the last Mach that has one; a flight that fast has its margin there refused as not assessed.
            ratio.append(ratio[-1])
            continue
        ratio.append(lift / base if base > 0 else 1.0)
    (body_cn, body_mom) = _body_table(tuple(t for t in model.terms if t.term not in LIFTING))
    lift_cn, lift_mom = _table(tuple(t for t in model.terms if t.term in LIFTING))
    four = np.array((body_cn, lift_cn, body_mom, lift_mom))
    columns = np.empty((ALPHA_POINTS - 1, 4, 2))   # (each row: the four values and their steps, in pairs)
    columns[:, :, 0] = four[:, :-1].T
    columns[:, :, 1] = (four[:, 1:] - four[:, :-1]).T   # row i + 1 − row i, as a float subtraction each (np.diff's)
    columns = columns.reshape(ALPHA_POINTS - 1, 8)
    columns.setflags(write=False)
    return NormalForce(step=math.pi / (ALPHA_POINTS - 1), ratio=tuple(ratio),
                       sums_body=_sums(c for c in comps if c.kind not in LIFTING_KINDS), sums_lifting=_sums(lift_comps),
                       columns=columns, rocket=rocket, roll=roll)


def _lifting_sums_at(rocket: Rocket, machs, roll: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``mach_sweep.lifting_sums`` at Barrowman's extra ``roll`` instead of the least stable one at each Mach."""
    rows = [_sums(c for c in barrowman(rocket, float(m), roll).components if c.kind in LIFTING_KINDS)
            for m in machs]
    return tuple(np.array(column, dtype=float) for column in zip(*rows))


def _fast_table(rocket: Rocket, model_sums: tuple, roll: float | None = None) -> np.ndarray:
    """``NormalForce.fast`` of ``rocket``, whose lifting surfaces' (Σ CNα, Σ CNα x, Σ CNα x²) at the model's Mach
    are ``model_sums``, at Barrowman's extra ``roll`` (None: the least stable at each Mach)."""
    machs = FAST_FROM + FAST_STEP * np.arange(FAST_POINTS)

    def sums_at(m):
        return lifting_sums(rocket, m) if roll is None else _lifting_sums_at(rocket, m, roll)
    try:
        sums = sums_at(machs)
    except ValueError:
        # Fins too stubby for the fin-CP method past Mach 0.9 (aero/supersonic.py): the lift and CP are held at the
        # last Mach that has them; a flight that fast has its margin there refused as not assessed.
        covered = int(np.count_nonzero(machs <= STUBBY_CP_END))
        sums = [np.concatenate([a, np.full(FAST_POINTS - covered, a[-1])]) for a in sums_at(machs[:covered])]
    f0, f1, f2 = model_sums
    s0, s1, s2 = sums
    if f0 > 0:
        r = s0 / f0
        table = np.stack([r, (s1 - r * f1) / f0, s2 - r * f2], axis=1)
    else:   # no lifting surface
        table = np.stack([np.ones(FAST_POINTS), np.zeros(FAST_POINTS), np.zeros(FAST_POINTS)], axis=1)
    rows = np.empty((FAST_POINTS - 1, 6))
    rows[:, 0::2], rows[:, 1::2] = table[:-1], table[1:] - table[:-1]
    rows.setflags(write=False)
    return rows


def roll_changes_lift(rocket: Rocket) -> bool:
    """Whether Barrowman's normal force changes with the roll (barrowman's roll search: a set of 1 or 2 fins, or
    fins unevenly spaced, on the body or a pod)."""
    return any(f.lift_depends_on_roll for f in rocket.fins) or \
        any(f.lift_depends_on_roll for p in rocket.pods for f in p.fins)


def most_restoring_roll(rocket: Rocket, cg: float, mach: float = 0.3) -> float | None:
    """Barrowman's extra roll in [0, π) of the greatest restoring moment Σ CNα_i (x_i − x_cg) about ``cg`` (the
    roll that turns it hardest into a crosswind, where the static margin's is the least stable one); None where no roll
    changes it (3 or more fins evenly spaced in each set, or two crossed equal pairs). Each fin lifts as
    sin²(ψ + θ) (barrowman.roll_factor), so the moment is A + B cos 2θ + C sin 2θ: its values at 0, π/4 and π/2
    give B and C, and it is greatest at 2θ = atan2(C, B)."""
    if not roll_changes_lift(rocket):
        return None
    m0, m45, m90 = (sum(c.cn_alpha * (c.cp - cg) for c in barrowman(rocket, mach, roll).components)
                    for roll in (0.0, math.pi / 4, math.pi / 2))
    b, c = (m0 - m90) / 2, m45 - (m0 + m90) / 2
    if math.hypot(b, c) <= 1e-9 * (abs(m0) + abs(m90) + abs(m45)):
        return None
    return (0.5 * math.atan2(c, b)) % math.pi


# A Rocket is immutable: flying it again (other winds, seeds, delays) reuses its tables (4–15 ms to build).
_normal_force_tables = functools.lru_cache(maxsize=16)(_tables)


@functools.lru_cache(maxsize=16)
def _kept_drag_table(drag) -> DragTable:
    return DragTable(drag.cd)


def drag_table(v: Vehicle) -> DragTable:
    """The drag table of ``v``'s drag model, shared by the flights of every equal model (C_D(M, Re) is a pure
    function of the model's value): a staged flight's spent stage is flown twice, a sweep's variants share a
    booster. A model that cannot be hashed, or a vehicle whose C_D is not its model's, has its own."""
    drag = getattr(v, "drag", None)
    if drag is not None and v.cd == drag.cd:
        try:
            return _kept_drag_table(drag)
        except TypeError:
            pass
    return DragTable(v.cd)


class RigidBody:
    """Plain-float forces and moments of a rocket in the air: the rigid integrator's inner loop."""

    nose_held = False   # its axis held along its airspeed (nose_first.NoseFirstBody; FreeRows holds it too)

    def __init__(self, rocket: Rocket, v: Vehicle, wind, mach: float = 0.3, roll: float | None = None):
        """``roll``: Barrowman's extra roll it flies at (``most_restoring_roll``); None: the least stable one."""
        self.rocket, self.v, self.wind, self.roll = rocket, v, wind, roll
        self.wind_at, self.wind_mean = wind.at_function(), wind.mean_function()   # wind.at and wind.mean
        self.air = AirTable(v.atmosphere)
        # (α, airspeed, speed of sound) of the latest ``free`` call (``last``): in a box its closures share, so
        # that they hold the box, not the body (a body holding its closure holding it: a cycle for the collector)
        self._seen = [(0.0, 0.0, 1.0)]
        self.normal = _normal_force_tables(rocket, mach, roll) if rocket.mesh is None else \
            _tables(rocket, mach, roll)
        structure = structure_sum(rocket)   # (kept with the rocket: its vehicle's mass asked it)
        self.m_s, self.i_s = structure.mass, structure.inertia
        self.x_s = structure.cg if structure.mass > 0 else rocket.motor.cg   # no mass, no CG: its terms vanish
        motor = rocket.motor.motor
        self.x_m = rocket.motor.cg
        self.k2_m = (motor.diameter / 2) ** 2 / 4 + motor.length ** 2 / 12
        self.x_nozzle = rocket.motor.x_aft
        self.mdot_per_newton = v.propellant / v.impulse if v.impulse > 0 else 0.0
        self.thrust_and_mass = thrust_and_mass(v)   # (v.thrust(t), v.mass(t))
        self._burnt = None
        self._burnt = self.mass_properties(v.burn_time)
        self.drag = drag_table(v)   # the C_D cells ``free`` fills (and ``FreeRows`` with it)

    @property
    def last(self) -> tuple:
        """(α, airspeed, speed of sound) of the latest ``free`` (or ``rail``, or descent) call."""
        return self._seen[0]

    @last.setter
    def last(self, value: tuple) -> None:
        self._seen[0] = value

    @functools.cached_property
    def free(self):
        """``_make_free``'s ds/dt, made when first asked (a body flown with others in ``FreeRows`` may never be)."""
        return self._make_free()

    def mass_properties(self, t: float) -> tuple[float, float, float]:
        """(mass, CG, pitch inertia about the CG) at ``t``: ``mass.at_time`` in closed form."""
        if t >= self.v.burn_time and self._burnt is not None:
            return self._burnt
        m = self.thrust_and_mass(t)[1]
        mm = m - self.m_s
        cg = (self.m_s * self.x_s + mm * self.x_m) / m
        inertia = (self.i_s + self.m_s * (self.x_s - cg) ** 2 + mm * self.k2_m + mm * (self.x_m - cg) ** 2)
        return m, cg, inertia

    def stability(self, name: str, t: float, airspeed: float, z: float) -> Stability:
        """C1, C2 and the inertia at ``t`` flying at ``airspeed`` (small α) at height ``z``."""
        m, cg, inertia = self.mass_properties(t)
        rho, a, _ = self.air(z)
        q = 0.5 * rho * airspeed * airspeed
        area = self.v.area
        s0, s1, s2 = _sums(barrowman(self.rocket, min(airspeed / a, MAX_MACH), self.roll).components)   # this Mach
        cp = s1 / s0
        c1 = q * area * s0 * (cp - cg)
        c2a = 0.5 * rho * airspeed * area * (s2 - 2 * cg * s1 + cg * cg * s0)
        c2r = self.mdot_per_newton * self.v.thrust(t) * (self.x_nozzle - cg) ** 2
        return Stability(name, t, airspeed, c1, c2a + c2r, c2a, c2r, inertia, cg, cp)

    def _make_free(self):
        """ds/dt in free flight, as a closure over the rocket's constants (the integrator's inner loop: local
        names instead of attribute look-ups make it a third faster; the air and drag tables' look-ups written out,
        the same operations as ``AirTable.__call__`` and ``DragTable.__call__``)."""
        v, wind, air, seen = self.v, self.wind, self.air, self._seen
        thrust_mass, area, length, burn = self.thrust_and_mass, v.area, v.length, v.burn_time
        drag = self.drag
        cells, drag_cell, mach_step, re_step = drag.cells, drag.cell, drag.MACH_STEP, drag.LOG_RE_STEP
        rows, air_top, air_bottom, air_step = air.rows, AIR_TOP - AIR_STEP, AIR_BOTTOM, AIR_STEP
        nf = self.normal
        rows_cn, columns_cn, step, last_index = nf.rows, nf.columns, nf.step, ALPHA_POINTS - 2
        (b0, b1, b2), (f0, f1, f2), ratio = nf.sums_body, nf.sums_lifting, nf.ratio
        m2_step, x_top, i_top = MACH_GRID_M2[1], (len(MACH_GRID_M2) - 1) * 1.0, len(MACH_GRID_M2) - 2
        fast_from, fast_step, fast_top, n_top, table_mach = FAST_FROM, FAST_STEP, FAST_POINTS - 1.0, FAST_POINTS - 2, \
            TABLE_MACH
        x_nozzle, mdot_per_newton = self.x_nozzle, self.mdot_per_newton
        m_s, x_s, i_s, x_m, k2_m, burnt = self.m_s, self.x_s, self.i_s, self.x_m, self.k2_m, self._burnt
        calm, wind_at = wind.speed == 0.0, self.wind_at
        acos, sqrt, log10 = math.acos, math.sqrt, math.log10

        def free(t: float, s) -> list:
            x, y, z, vx, vy, vz, ux, uy, uz, wx, wy, wz = s
            if t < burn:   # mass_properties(t), written out
                f, m = thrust_mass(t)
                mm = m - m_s
                cg = (m_s * x_s + mm * x_m) / m
                inertia = (i_s + m_s * (x_s - cg) ** 2 + mm * k2_m + mm * (x_m - cg) ** 2)
            else:
                m, cg, inertia = burnt
            if calm:
                rx, ry, rz = vx, vy, vz
            else:
                gx, gy, gz = wind_at(z, t)
                rx, ry, rz = vx - gx, vy - gy, vz - gz
            speed = sqrt(rx * rx + ry * ry + rz * rz)
            if z >= air_top:   # air(z): above the table, the atmosphere itself
                rho, a, nu = air(z)
            else:
                xa = ((air_bottom if air_bottom > z else z) - air_bottom) / air_step
                ia = int(xa)
                if ia + 1 >= len(rows):   # past the rows so far: air(z) extends them
                    rho, a, nu = air(z)
                else:
                    wa = xa - ia
                    r0, r1 = rows[ia], rows[ia + 1]
                    rho, a, nu = (r0[0] + wa * (r1[0] - r0[0]), r0[1] + wa * (r1[1] - r0[1]),
                                  r0[2] + wa * (r1[2] - r0[2]))
            fx = fy = fz = mx = my = mz = c2 = 0.0
            if speed > 1e-9:
                half_rho_v = 0.5 * rho * speed
                qa = half_rho_v * speed * area
                cos_a = (rx * ux + ry * uy + rz * uz) / speed
                cos_a = 1.0 if cos_a > 1.0 else -1.0 if cos_a < -1.0 else cos_a
                alpha = acos(cos_a)
                k = alpha / step
                i = int(k)
                if i > last_index:
                    i = last_index
                w = k - i
                mach = speed / a
                q = e = 0.0
                if mach > fast_from:   # the fins' CP shift q and damping e (and past Mach 0.9 r) of ``nf.fast``
                    xf = (mach - fast_from) / fast_step
                    if xf > fast_top:
                        xf = fast_top
                    n = int(xf)
                    if n > n_top:
                        n = n_top
                    uf = xf - n
                    fr, d_fr, fq, d_fq, fe, d_fe = nf.fast_rows[n]
                    q, e = fq + uf * d_fq, fe + uf * d_fe
                if mach > table_mach:
                    r = fr + uf * d_fr
                else:
                    xm = mach * mach / m2_step        # r(M), linear in M² between the grid points
                    if xm > x_top:
                        xm = x_top
                    j = int(xm)
                    if j > i_top:
                        j = i_top
                    r = ratio[j] + (xm - j) * (ratio[j + 1] - ratio[j])
                row = rows_cn[i]
                if row is None:
                    row = rows_cn[i] = columns_cn[i].tolist()
                cn_b, d_cn_b, cn_f, d_cn_f, mom_b, d_mom_b, mom_f, d_mom_f = row
                cn_fins = cn_f + w * d_cn_f
                cn_s = cn_b + w * d_cn_b + r * cn_fins
                mom_s = mom_b + w * d_mom_b + r * (mom_f + w * d_mom_f) + q * cn_fins
                reynolds = speed * length / nu                      # cd(mach, reynolds) of the drag table
                xd = mach / mach_step
                yd = log10(reynolds if reynolds > 1.0 else 1.0) / re_step
                id_, jd = int(xd), int(yd)
                wxd, wyd = xd - id_, yd - jd
                c00, c_x, c_y, c_xy = cells.get((id_, jd)) or drag_cell(id_, jd)
                cd = c00 + wxd * c_x + wyd * (c_y + wxd * c_xy)
                axial = -qa * cd * axial_factor(alpha)
                # normal force −qA (CN/sin α) v_⊥/V, v_⊥ = v_rel − (v_rel·u) u
                along = speed * cos_a
                kn = -qa * cn_s / speed
                fx = axial * ux + kn * (rx - along * ux)
                fy = axial * uy + kn * (ry - along * uy)
                fz = axial * uz + kn * (rz - along * uz)
                # restoring moment qA (Σ CN_i x_i − CN x_cg)/sin α · (u × v_rel)/V
                km = qa * (mom_s - cn_s * cg) / speed
                mx = km * (uy * rz - uz * ry)
                my = km * (uz * rx - ux * rz)
                mz = km * (ux * ry - uy * rx)
                # aerodynamic pitch damping ½ρVA Σ CNα_i (x_i − x_cg)² (Mandell et al.)
                c2 = half_rho_v * area * (b2 + r * f2 + e - 2 * cg * (b1 + r * f1 + q * f0) + cg * cg * (b0 + r * f0))
                seen[0] = (alpha, speed, a)
            else:
                seen[0] = (0.0, 0.0, a)
            if t < burn:
                c2 += mdot_per_newton * f * (x_nozzle - cg) ** 2      # jet damping ṁ (x_nozzle − x_cg)²
                fx += f * ux
                fy += f * uy
                fz += f * uz
            return [vx, vy, vz, fx / m, fy / m, fz / m - G0,
                    wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux,
                    (mx - c2 * wx) / inertia, (my - c2 * wy) / inertia, (mz - c2 * wz) / inertia]
        return free

    def alpha(self, t: float, s) -> float:
        """Angle of attack (rad) of state ``s``."""
        gx, gy, gz = self.wind.at(s[2], t)
        rx, ry, rz = s[3] - gx, s[4] - gy, s[5] - gz
        speed = math.sqrt(rx * rx + ry * ry + rz * rz)
        if speed <= 1e-9:
            return 0.0
        c = (rx * s[6] + ry * s[7] + rz * s[8]) / speed
        return math.acos(1.0 if c > 1.0 else -1.0 if c < -1.0 else c)

    def airspeed(self, t: float, s) -> float:
        gx, gy, gz = self.wind.at(s[2], t)
        return math.sqrt((s[3] - gx) ** 2 + (s[4] - gy) ** 2 + (s[5] - gz) ** 2)

    def rail(self, t: float, s, ux: float, uy: float, uz: float) -> list:
        """ds/dt on the rail along (ux, uy, uz): only the along-rail forces act; held on the pad until T > W."""
        v = self.v
        speed_along = s[3] * ux + s[4] * uy + s[5] * uz
        f, m = self.thrust_and_mass(t)
        gx, gy, gz = self.wind_at(s[2], t)
        rx, ry, rz = s[3] - gx, s[4] - gy, s[5] - gz
        speed = math.sqrt(rx * rx + ry * ry + rz * rz)
        drag = 0.0
        rho, a, nu = self.air(s[2])
        self.last = (0.0, speed, a)
        if speed > 1e-9:
            alpha = math.acos(max(-1.0, min(1.0, (rx * ux + ry * uy + rz * uz) / speed)))
            drag = (0.5 * rho * speed * speed * v.area * v.cd(speed / a, max(speed * v.length / nu, 1.0))
                    * axial_factor(alpha))
            self.last = (alpha, speed, a)
        acc = (f - drag) / m - G0 * uz
        if speed_along <= 0.0 and acc < 0.0 and s[0] * ux + s[1] * uy + s[2] * uz <= 1e-9:
            acc = 0.0          # resting on the pad / the rail's stop
        return [speed_along * ux, speed_along * uy, speed_along * uz, acc * ux, acc * uy, acc * uz,
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

    def descent_of(self, cds: float):
        """ds/dt of a point mass under its recovery device (C_D·S = ``cds``; 0: the rocket's own drag), as a
        closure over the rocket's constants (the descent's inner loop)."""
        v, seen, mean, air, thrust_mass = self.v, self._seen, self.wind_mean, self.air, self.thrust_and_mass
        area, cd, length, burn, burnt = v.area, v.cd, v.length, v.burn_time, self._burnt[0]
        sqrt = math.sqrt

        def descent(t: float, s) -> list:
            m = burnt if t >= burn else thrust_mass(t)[1]   # (the mass at burnout from then on)
            gx, gy, gz = mean(s[2])      # the gusts average out over a descent of a minute or more
            rx, ry, rz = s[3] - gx, s[4] - gy, s[5] - gz
            speed = sqrt(rx * rx + ry * ry + rz * rz)
            k = 0.0
            rho, a, nu = air(s[2])
            seen[0] = (0.0, speed, a)       # under canopy the rocket hangs below it: no angle of attack to speak of
            if speed > 1e-9:
                drag_area = cds if cds > 0 else area * cd(speed / a, max(speed * length / nu, 1.0))
                k = -0.5 * rho * speed * drag_area / m          # memo eq. 25 against the airspeed
            return [s[3], s[4], s[5], k * rx, k * ry, k * rz - G0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        return descent


def squares(x: np.ndarray) -> np.ndarray:
    """``v ** 2`` of each element v of the 1-d ``x`` as Python takes it (libm's pow(v, 2.0), which float's ``**``
    calls for the int 2 too: not always v · v to the last bit); +0 of ±0 without the call (pow(±0, y) is +0 for y > 0
    not an odd integer: C99 Annex F.9.4.4) where all are, the sideways components of a flight along its rail."""
    if not x.any():
        return np.zeros(len(x))
    return pow_each(x, 2.0)


def powers(x: np.ndarray, y: float) -> np.ndarray:
    """``v ** y`` of each element v of the 1-d ``x`` where v > 0 (libm's pow, as Python's floats), 0.0 elsewhere."""
    out = np.zeros(len(x))
    positive = np.flatnonzero(x > 0)
    if len(positive):
        out[positive] = pow_each(x[positive], y)
    return out


def angles_of(cos_a: np.ndarray) -> np.ndarray:
    """``math.acos`` of each element of the 1-d ``cos_a`` (libm's), +0 of 1.0 without the call (C99 Annex F.9.1.1):
    the angle of attack of a flight along its axis, most of a calm flight's."""
    out = np.zeros(len(cos_a))
    off = np.flatnonzero(cos_a != 1.0)
    if len(off):
        out[off] = each_float(math.acos, cos_a[off])
    return out


# a × b = a[_NEXT] b[_AFTER] − a[_AFTER] b[_NEXT], component by component (index arrays: a list costs its conversion)
_NEXT, _AFTER = np.array([1, 2, 0]), np.array([2, 0, 1])


class FreeRows:
    """``RigidBody.free`` of many bodies at once, in calm air (flight/rigid_lockstep.py: a sweep chunk's rigid
    flights stepped together): column n of the states is body n's, and every operation of ``free`` is done on the
    columns elementwise, in its order (float arithmetic and square roots round alike in numpy; three components
    at once where ``free`` writes the same expression for each); what looks a value up (the CN table's row, the
    drag cell, the air above the rows every table starts with), the motor's thrust and mass while it burns, acos,
    log10 and the axial factor (numpy's own acos, log10 and powers differ from libm's in the last bit) are each
    body's own plain-float calls. So each column is its body's ``free`` to the bit."""

    def __init__(self, bodies: list):
        self.bodies = bodies
        for b in bodies:
            if not b.wind.speed == 0.0:
                raise ValueError("FreeRows covers bodies in calm air")
        (self.burn, self.m_s, self.x_s, self.m_burnt, self.cg_burnt, self.i_burnt, self.area, self.length, b0, b1, b2,
         f0, f1, f2) = np.array([_constants(b) for b in bodies]).T
        self.sums = (b0, b1, b2, f0, f1, f2)
        self.ratio = np.array([b.normal.ratio for b in bodies])   # (bodies, Mach grid)
        self.at = np.arange(len(bodies))
        self.cn_rows = [b.normal.columns for b in bodies]
        self.motors = [(b.thrust_and_mass, b.m_s, b.x_s, b.x_m, b.i_s, b.k2_m, b.mdot_per_newton, b.x_nozzle)
                       for b in bodies]
        self.curves = _curves(bodies)
        self.motor_columns = np.array([(b.v.launch_mass, b.v.propellant, b.v.impulse, b.m_s, b.x_s, b.x_m, b.i_s,
                                        b.k2_m, b.mdot_per_newton, b.x_nozzle) for b in bodies]).T
        self.drag = [b.drag for b in bodies]
        SharedCorners.share(self.drag)
        # the tables' SharedCorners, and each body's table's (its index among them; -1: none) and row there
        # (a table that shares none, its own cells: one ``_OwnCells`` of it however many bodies fly it)
        owners = {id(t.shared if t.shared is not None else t): t for t in self.drag}
        self.corner_sharing = [t.shared if t.shared is not None else _OwnCells(t) for t in owners.values()]
        index = {key: n for n, key in enumerate(owners)}
        self.corner_groups = np.array([index[id(t.shared if t.shared is not None else t)] for t in self.drag])
        self.corner_rows = np.array([t.row if t.shared is not None else 0 for t in self.drag])
        self.air_rows = _shared_air_rows(bodies)   # air tables that all start with the same rows: looked up at once
        self.last = None   # (α, airspeed, speed of sound) of the latest call, each an array of every body's
        # the bodies whose axis is held along their airspeed (nose_first.NoseFirstBody): None if none is
        held = np.array([b.nose_held for b in bodies])
        self.held = held if held.any() else None

    def take(self, cols: np.ndarray) -> FreeRows:
        """``FreeRows`` of the bodies ``cols`` (indices here, ascending) alone, taken from these columns (a lock-step
        whose flights end gathers those still flying anew: the same numbers as built from the bodies, without
        building them again; their tables' corners shared as here, the latest rows and cells they looked up kept)."""
        out = object.__new__(FreeRows)
        out.bodies = [self.bodies[n] for n in cols.tolist()]
        (out.burn, out.m_s, out.x_s, out.m_burnt, out.cg_burnt, out.i_burnt, out.area, out.length) = (
            x[cols] for x in (self.burn, self.m_s, self.x_s, self.m_burnt, self.cg_burnt, self.i_burnt, self.area,
                              self.length))
        out.sums = tuple(x[cols] for x in self.sums)
        out.ratio, out.at = self.ratio[cols], np.arange(len(cols))
        out.cn_rows, out.motors = [self.cn_rows[n] for n in cols.tolist()], [self.motors[n] for n in cols.tolist()]
        out.curves = _taken_curves(self.curves, cols, len(self.bodies))
        out.motor_columns = self.motor_columns[:, cols]
        out.drag = [self.drag[n] for n in cols.tolist()]
        out.corner_sharing, out.corner_groups, out.corner_rows = (self.corner_sharing, self.corner_groups[cols],
                                                                  self.corner_rows[cols])
        out.air_rows, out.last = self.air_rows, None
        out.held = None if self.held is None or not self.held[cols].any() else self.held[cols]
        if self._fast is not None:
            out._fast = self._fast[cols]
        if self._rows_at is not None:
            out._rows_at = tuple(x[..., cols] for x in self._rows_at)
        if self._cells_at is not None:
            out._cells_at = tuple(x[..., cols] for x in self._cells_at)
        return out

    def __call__(self, t: np.ndarray, s: np.ndarray, last: bool = True) -> np.ndarray:
        """ds/dt (12, bodies) of states ``s`` (12, bodies) at times ``t`` (bodies); ``last``: keep every body's
        (α, airspeed, speed of sound) in ``self.last``, as three arrays (column n: what ``free`` keeps in
        ``RigidBody.last``). A body whose axis is held along its airspeed (in calm air, its velocity) is flown as
        ``NoseFirstBody.free`` flies it: its axis set to its velocity's direction and its rotation to none before
        the forces, the two not flown after."""
        if self.held is not None:
            s = self._nose_held(s)
        z, vel, u, w = s[2], s[3:6], s[6:9], s[9:12]
        m, cg, inertia = self.m_burnt.copy(), self.cg_burnt.copy(), self.i_burnt.copy()
        burning = t < self.burn
        thrust, jet = self._burning(t, burning, m, cg, inertia)
        square = vel * vel
        speed = np.sqrt(square[0] + square[1] + square[2])
        rho, a, nu = self._air(z)
        moving = speed > 1e-9
        v = np.where(moving, speed, 1.0)   # (at rest: no aerodynamic force, worked out on a stand-in speed)
        half_rho_v = 0.5 * rho * v
        qa = half_rho_v * v * self.area
        dot = vel * u
        cos_a = np.minimum(np.maximum((dot[0] + dot[1] + dot[2]) / v, -1.0), 1.0)
        alpha = angles_of(cos_a)
        k = alpha / (math.pi / (ALPHA_POINTS - 1))
        i = np.minimum(k.astype(np.int64), ALPHA_POINTS - 2)
        w_alpha = k - i
        mach = v / a
        xm = np.minimum(mach * mach / MACH_GRID_M2[1], (len(MACH_GRID_M2) - 1) * 1.0)
        j = np.minimum(xm.astype(np.int64), len(MACH_GRID_M2) - 2)
        r0 = self.ratio[self.at, j]
        r = r0 + (xm - j) * (self.ratio[self.at, j + 1] - r0)
        q = e = 0.0
        fast = mach > FAST_FROM
        if fast.any():   # free's ``nf.fast`` look-up, on the columns
            xf = np.minimum((mach - FAST_FROM) / FAST_STEP, FAST_POINTS - 1.0)
            n = np.minimum(np.maximum(xf.astype(np.int64), 0), FAST_POINTS - 2)
            uf = xf - n
            fr, d_fr, fq, d_fq, fe, d_fe = self._fast_tables()[self.at, n].T
            q, e = np.where(fast, fq + uf * d_fq, 0.0), np.where(fast, fe + uf * d_fe, 0.0)
            r = np.where(mach > TABLE_MACH, fr + uf * d_fr, r)
        cn_b, d_cn_b, cn_f, d_cn_f, mom_b, d_mom_b, mom_f, d_mom_f = self._cn_rows_at(i)
        cn_fins = cn_f + w_alpha * d_cn_f
        cn_s = cn_b + w_alpha * d_cn_b + r * cn_fins
        mom_s = mom_b + w_alpha * d_mom_b + r * (mom_f + w_alpha * d_mom_f) + q * cn_fins
        cd = self._cd(mach, v * self.length / nu, moving)
        axial = -qa * cd * axial_factors(alpha)
        along = v * cos_a
        kn = -qa * cn_s / v
        force = axial * u + kn * (vel - along * u)   # free's fx, fy, fz
        km = qa * (mom_s - cn_s * cg) / v
        moment = km * (u[_NEXT] * vel[_AFTER] - u[_AFTER] * vel[_NEXT])
        b0, b1, b2, f0, f1, f2 = self.sums
        c2 = half_rho_v * self.area * (b2 + r * f2 + e - 2 * cg * (b1 + r * f1 + q * f0) + cg * cg * (b0 + r * f0))
        if not moving.all():
            force, moment, c2 = (np.where(moving, q, 0.0) for q in (force, moment, c2))
        if burning.any():
            c2 = np.where(burning, c2 + jet, c2)
            force = np.where(burning, force + thrust * u, force)
        if last:   # (at rest: α and airspeed 0.0, as ``free`` keeps them)
            self.last = (alpha, speed, a) if moving.all() else (np.where(moving, alpha, 0.0),
                                                                 np.where(moving, speed, 0.0), a)
        out = np.empty_like(s)
        out[0:3] = vel
        out[3:6] = force / m
        out[5] -= G0
        out[6:9] = w[_NEXT] * u[_AFTER] - w[_AFTER] * u[_NEXT]
        out[9:12] = (moment - c2 * w) / inertia
        if self.held is not None:
            out[6:12, self.held] = 0.0   # (held: neither is flown, as NoseFirstBody.free's _STILL)
        return out

    _fast = None

    def _fast_tables(self) -> np.ndarray:
        """Every body's ``NormalForce.fast`` (bodies, rows, 6), stacked when the first of them goes that fast."""
        if self._fast is None:
            self._fast = np.array([b.normal.fast for b in self.bodies])
        return self._fast

    def _nose_held(self, s: np.ndarray) -> np.ndarray:
        """The states with each held body's axis its velocity's direction (calm air: its airspeed's; at rest, the
        axis it has) and its rotation none, as ``NoseFirstBody.free`` hands them to the rigid ``free``."""
        vel = s[3:6]
        square = vel * vel
        speed = np.sqrt(square[0] + square[1] + square[2])
        turn = self.held & (speed > 1e-9)
        s = s.copy()
        s[6:9] = np.where(turn, vel / np.where(turn, speed, 1.0), s[6:9])
        s[9:12, self.held] = 0.0
        return s

    def _burning(self, t: np.ndarray, burning: np.ndarray, m, cg, inertia) -> tuple:
        """(thrust, jet damping) of each body, the mass, CG and inertia (in place) of those still burning:
        ``mass_properties(t)`` and ṁ (x_nozzle − x_cg)², body by body as ``free`` works them out."""
        thrust, jet = np.zeros_like(t), np.zeros_like(t)
        if burning.any():
            for curve, members in self.curves:
                rows = np.flatnonzero(burning[members])
                if not len(rows):
                    continue
                at = members[rows]
                if curve is not None:
                    thrust[at], m[at], cg[at], inertia[at], jet[at] = self._on_curve(curve, t[at], at, rows)
                else:
                    times, motors = t.tolist(), self.motors
                    thrust[at], m[at], cg[at], inertia[at], jet[at] = np.array([_burning(*motors[n], times[n])
                                                                                 for n in at.tolist()]).T
        return thrust, jet

    def _on_curve(self, curve: tuple, t: np.ndarray, at: np.ndarray, rows: np.ndarray) -> tuple:
        """``_burning`` of the bodies ``at`` (their motors burning at ``t``; ``rows``: theirs in the curve's mass
        tables) on one thrust ``curve``:
        ``motor_curve.thrust_and_mass``'s operations on columns (a mass table's ``interp`` on a knot, between
        knots, before the first), its powers (libm's) body by body; a body whose mass comes out NaN (numpy's
        ``interp`` retries it) as ``_burning`` works it out alone."""
        launch, propellant, impulse, m_s, x_s, x_m, i_s, k2_m, mdot, x_nozzle = self.motor_columns[:, at]
        found = _thrust_and_mass_columns(curve, t, rows, launch, propellant, impulse)
        if found is None:
            motors = self.motors
            return np.array([_burning(*motors[n], tn) for n, tn in zip(at.tolist(), t.tolist())]).T
        f, m = found
        mm = m - m_s
        cg = (m_s * x_s + mm * x_m) / m

        inertia = i_s + m_s * squares(x_s - cg) + mm * k2_m + mm * squares(x_m - cg)
        return f, m, cg, inertia, mdot * f * squares(x_nozzle - cg)

    # each body's CN table row at the latest ``_cn_rows_at`` (its index, -1 before the first) and its numbers
    _rows_at = None

    def _cn_rows_at(self, i: np.ndarray) -> np.ndarray:
        """Each body's row ``i`` of its CN table (``NormalForce.columns``) as (8, bodies): the bodies whose row is the
        one of their latest call take it again (a flight's next stages mostly are), the others look theirs up."""
        if self._rows_at is None:
            self._rows_at = (np.full(len(i), -1), np.zeros((8, len(i))))
        last, rows = self._rows_at
        moved = np.flatnonzero(i != last)
        if len(moved):
            tables = self.cn_rows
            rows[:, moved] = np.array([tables[n][k] for n, k in zip(moved.tolist(), i[moved].tolist())]).T
            last[moved] = i[moved]
        return rows

    # each body's drag cell at the latest ``_cd`` (its (i, j) as two arrays, -1 where it was not moving) and that
    # cell's coefficients (4, bodies): a flight's next steps and stages are mostly in the same cell
    _cells_at = None

    def _cd(self, mach: np.ndarray, reynolds: np.ndarray, moving: np.ndarray) -> np.ndarray:
        """Each moving body's C_D(M, Re) from its drag table, as ``free`` reads it (the rest: 0); the bodies still
        in the cell of their latest call take its coefficients again (a table's cells never change)."""
        xd = mach / DragTable.MACH_STEP
        yd = each_float(math.log10, np.where(reynolds > 1.0, reynolds, 1.0)) / DragTable.LOG_RE_STEP
        id_, jd = xd.astype(np.int64), yd.astype(np.int64)
        wxd, wyd = xd - id_, yd - jd
        if self._cells_at is None:
            self._cells_at = (np.full(len(mach), -1), np.full(len(mach), -1), np.zeros((4, len(mach))))
        last_i, last_j, coefficients = self._cells_at
        moved = np.flatnonzero((id_ != last_i) | (jd != last_j) | ~moving)
        if len(moved):
            go = moving[moved]
            coefficients[:, moved] = self._cells(moved, go, id_[moved], jd[moved])
            last_i[moved], last_j[moved] = np.where(go, id_[moved], -1), np.where(go, jd[moved], -1)
        c00, c_x, c_y, c_xy = coefficients
        return c00 + wxd * c_x + wyd * (c_y + wxd * c_xy)

    def _cells(self, moved: np.ndarray, go: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
        """The coefficients (4, len(moved)) of the bodies ``moved`` in their drag cells (i, j) (0.0 where not ``go``):
        cell by cell of each table's corners (``SharedCorners``, or a table's own, ``_OwnCells``), all the bodies in
        one cell at once (a chunk's flights in lock-step are mostly in a few); a cell out of the grid, each body's
        own table's ``cell``."""
        out = np.zeros((4, len(moved)))
        inside = go & (i >= 0) & (i < _CELL_CODE) & (j >= 0) & (j < _CELL_CODE)
        alone = np.flatnonzero(go & ~inside)
        if len(alone):
            drag = self.drag
            out[:, alone] = np.array([drag[n].cells.get(key) or drag[n].cell(*key) for n, key in
                                      zip(moved[alone].tolist(), zip(i[alone].tolist(), j[alone].tolist()))]).T
        at = np.flatnonzero(inside)
        if len(at):
            rows, groups = self.corner_rows[moved[at]], self.corner_groups[moved[at]]
            code = (groups * _CELL_CODE + i[at]) * _CELL_CODE + j[at]   # (group, i, j) as one
            cells, which = np.unique(code, return_inverse=True)   # the cells looked up, and which each body's is
            slots = []   # each cell's row in its group's store
            for c in cells.tolist():
                g, ij = divmod(c, _CELL_CODE * _CELL_CODE)
                slots.append(self.corner_sharing[g].slot(*divmod(ij, _CELL_CODE)))
            k = np.array(slots)[which]
            sharing = self.corner_sharing   # (each store read once every cell is in it: a full one is replaced)
            if len(sharing) == 1:
                out[:, at] = sharing[0].store[k, :, rows].T
            else:
                for g, these in _members(groups):   # the bodies of each group at once
                    out[:, at[these]] = sharing[g].store[k[these], :, rows[these]].T
        return out

    def _air(self, z: np.ndarray) -> tuple:
        """Each body's ``air(z)``: in the rows its table starts with, looked up together (the same operations as
        ``AirTable.__call__``), else (above them) body by body."""
        rows = self.air_rows
        if rows is not None:
            xa = (np.maximum(z, AIR_BOTTOM) - AIR_BOTTOM) / AIR_STEP
            ia = xa.astype(np.int64)
            if (z < AIR_TOP - AIR_STEP).all() and (ia + 1 < rows.shape[1]).all():
                wa = xa - ia
                r0, r1 = rows.take(ia, axis=1), rows.take(ia + 1, axis=1)
                return r0 + wa * (r1 - r0)
        return np.array([b.air(zn) for b, zn in zip(self.bodies, z.tolist())]).T


def _members(keys: np.ndarray) -> list:
    """[(key, the indices of ``keys`` equal to it)] of each value among ``keys`` (the indices in one slice or
    array: no pass over them all per value)."""
    first = int(keys[0])
    if (keys == first).all():
        return [(first, slice(None))]
    values, which = np.unique(keys, return_inverse=True)
    order = np.argsort(which, kind="stable")
    ends = np.cumsum(np.bincount(which)).tolist()
    return [(key, order[start:end]) for key, start, end in zip(values.tolist(), [0] + ends[:-1], ends)]


def _curves(bodies: list) -> list:
    """[(thrust curve, the bodies on it)]: the bodies (indices) whose motors are on one thrust curve (times, thrusts,
    cumulative impulse as arrays; and each one's mass table, (bodies, times), or None) (``FreeRows._on_curve``),
    and (None, those whose mass table is not as long as the curve)."""
    groups: dict = {}
    for n, b in enumerate(bodies):
        v = b.v
        table = v.mass_table
        key = (tuple(v.times), tuple(v.thrusts), tuple(v.cumulative), table is not None) \
            if table is None or len(table) == len(v.times) else None
        groups.setdefault(key, []).append(n)
    out = []
    for key, members in groups.items():
        curve = None
        if key is not None:
            tables = np.array([bodies[n].v.mass_table for n in members]) if key[3] else None
            curve = (np.array(key[0]), np.array(key[1]), np.array(key[2]), tables)
        out.append((curve, np.array(members)))
    return out


def _taken_curves(curves: list, cols: np.ndarray, n: int) -> list:
    """``_curves`` of the bodies ``cols`` (indices, ascending, of ``n`` bodies) alone, from those of all ``n``."""
    index = np.full(n, -1)
    index[cols] = np.arange(len(cols))
    out = []
    for curve, members in curves:
        keep = index[members] >= 0
        if keep.any():
            if curve is not None and curve[3] is not None:
                curve = (*curve[:3], curve[3][keep])
            out.append((curve, index[members[keep]]))
    return out


def _thrust_and_mass_columns(curve: tuple, t: np.ndarray, rows: np.ndarray, launch: np.ndarray,
                             propellant: np.ndarray, impulse: np.ndarray) -> tuple | None:
    """(thrust, mass) of motors on one thrust ``curve`` (``_curves``; ``rows``: theirs in its mass tables) burning
    at ``t`` (before their burnout), as ``motor_curve.thrust_and_mass`` works them out, its operations on columns (a
    mass table's ``interp`` on a knot, between knots, before the first); None if a mass comes out NaN (numpy's
    ``interp`` retries it: each alone)."""
    times, thrusts, cumulative, tables = curve
    i = np.searchsorted(times, t, side="right") - 1   # bisect_right's; i < last: t is before burnout
    before = i < 0
    k = np.maximum(i, 0)
    t0, f0 = times[k], thrusts[k]
    f = np.where(before, 0.0, f0 + (thrusts[k + 1] - f0) * (t - t0) / (times[k + 1] - t0))
    if tables is None:
        burned = cumulative[k] + 0.5 * (thrusts[k] + f) * (t - times[k])
        m = np.where(before | (impulse <= 0), launch, launch - propellant * burned / impulse)
    else:
        table = tables[rows]
        y0 = table[np.arange(len(rows)), k]
        m = (table[np.arange(len(rows)), k + 1] - y0) / (times[k + 1] - t0) * (t - t0) + y0
        m = np.where(before, table[:, 0], np.where(t == t0, y0, m))
        if np.isnan(m).any():
            return None
    return f, m


def _burning(thrust_and_mass, m_s, x_s, x_m, i_s, k2_m, mdot_per_newton, x_nozzle, t: float) -> tuple:
    """(thrust, mass, CG, inertia, jet damping) of a body whose motor burns at ``t``, as ``free`` works them out."""
    f, m = thrust_and_mass(t)
    mm = m - m_s
    cg = (m_s * x_s + mm * x_m) / m
    return (f, m, cg, (i_s + m_s * (x_s - cg) ** 2 + mm * k2_m + mm * (x_m - cg) ** 2),
            mdot_per_newton * f * (x_nozzle - cg) ** 2)


def _constants(body: RigidBody) -> tuple:
    """``FreeRows``' columns of one body: what ``free`` takes of it as constants."""
    nf = body.normal
    return (body.v.burn_time, body.m_s, body.x_s, *body._burnt, body.v.area, body.v.length, *nf.sums_body,
            *nf.sums_lifting)


class FallRows:
    """``RigidBody.descent_of(cds)``'s function of many bodies at once, each under its device (C_D·S = ``cds[n]``
    > 0) in calm air (flight/rigid_phases.py: a sweep chunk's descents flown together): column n of the states is
    body n's, every operation of that function done on the columns elementwise in its order (the mass at burnout,
    or while the motor burns its own ``thrust_and_mass``; the calm air's mean wind, the body's own; the air looked
    up as ``FreeRows`` looks it up), so each column is its body's to the bit."""

    def __init__(self, bodies: list, cds: list):
        if not all(b.wind.speed == 0.0 for b in bodies) or not all(c > 0 for c in cds):
            raise ValueError("FallRows covers bodies under a device in calm air")
        self.bodies = bodies
        self.burn, self.burnt, self.cds = np.array([(b.v.burn_time, b._burnt[0], c) for b, c in zip(bodies, cds)]).T
        self.mean = np.array([b.wind_mean(0.0)[:2] for b in bodies]).T   # calm: the same at every height
        self.air_rows = _shared_air_rows(bodies)
        self.seen = None   # (airspeed, speed of sound, density) of each body at the latest call

    _air = FreeRows._air

    def __call__(self, t: np.ndarray, s: np.ndarray) -> np.ndarray:
        """ds/dt (12, bodies) of states ``s`` (12, bodies) at times ``t`` (bodies)."""
        m = self.burnt
        burning = t < self.burn
        if burning.any():
            m = m.copy()
            for n in np.flatnonzero(burning).tolist():
                m[n] = self.bodies[n].thrust_and_mass(float(t[n]))[1]
        rx, ry = s[3:5] - self.mean
        rz = s[5]   # (less the mean wind's vertical 0.0: the same)
        speed = np.sqrt(rx * rx + ry * ry + rz * rz)
        rho, a, _ = self._air(s[2])
        self.seen = speed, a, rho
        k = -0.5 * rho * speed * self.cds / m
        if not (speed > 1e-9).all():
            k = np.where(speed > 1e-9, k, 0.0)
        out = np.zeros_like(s)
        out[0:3] = s[3:6]
        out[3] = k * rx
        out[4] = k * ry
        out[5] = k * rz - G0
        return out


def _shared_air_rows(bodies: list) -> np.ndarray | None:
    """The rows all of ``bodies``' air tables start with, as one array (``FreeRows._air``), if they all start with
    the same; else None."""
    first = bodies[0].air.first
    if first is not None and all(b.air.first is first for b in bodies):
        return _first_rows_array(bodies[0].air.atmosphere)
    return None


class RailRows:
    """``RigidBody.rail`` of many bodies at once, each along its rail (``directions[n]``) in calm air
    (flight/rigid_phases.py: a sweep chunk's rail phases flown together): column n of the states is body n's, every
    operation of ``rail`` done on the columns elementwise in its order; the motor's thrust and mass, the drag
    build-up's C_D, acos and the axial factor each body's own plain-float calls (libm's, the drag model's); the air
    looked up as ``FreeRows`` looks it up. So each column is its body's ``rail`` to the bit."""

    def __init__(self, bodies: list, directions: list):
        if not all(b.wind.speed == 0.0 for b in bodies):
            raise ValueError("RailRows covers bodies in calm air")
        self.bodies = bodies
        self.u = np.array(directions, dtype=float).T   # (3, bodies)
        self.area, self.length = np.array([(b.v.area, b.v.length) for b in bodies]).T
        self.motors = [b.thrust_and_mass for b in bodies]
        self.curves = _curves(bodies)
        self.burn, self.launch, self.propellant, self.impulse = np.array(
            [(b.v.burn_time, b.v.launch_mass, b.v.propellant, b.v.impulse) for b in bodies]).T
        self.cd = [b.v.cd for b in bodies]
        self.stacks = _drag_stacks([b.v for b in bodies])
        self.stack_of, self.stack_rows = np.full(len(bodies), -1), np.zeros(len(bodies), dtype=np.int64)
        for g, (members, _) in enumerate(self.stacks):   # each body's stack (-1: none) and its row there
            self.stack_of[members], self.stack_rows[members] = g, np.arange(len(members))
        self.air_rows = _shared_air_rows(bodies)
        self.seen = None   # (α, airspeed, speed of sound) of each body at the latest call

    _air = FreeRows._air

    def __call__(self, t: np.ndarray, s: np.ndarray) -> np.ndarray:
        """ds/dt (12, bodies) of states ``s`` (12, bodies) at times ``t`` (bodies)."""
        ux, uy, uz = self.u
        speed_along = s[3] * ux + s[4] * uy + s[5] * uz
        f, m = self._thrust_and_mass(t)
        rx, ry, rz = s[3:6]   # (less the calm air's wind, 0.0: the same)
        speed = np.sqrt(rx * rx + ry * ry + rz * rz)
        rho, a, nu = self._air(s[2])
        alpha, drag = np.zeros_like(speed), np.zeros_like(speed)
        moving = np.flatnonzero(speed > 1e-9)
        if len(moving):
            on = speed[moving]
            cos_a = np.maximum(-1.0, np.minimum(1.0, (rx[moving] * ux[moving] + ry[moving] * uy[moving]
                                                     + rz[moving] * uz[moving]) / on))
            angles = angles_of(cos_a)
            reynolds = np.maximum(on * self.length[moving] / nu[moving], 1.0)
            cd = self._cd(moving, on / a[moving], reynolds)
            alpha[moving] = angles
            drag[moving] = 0.5 * rho[moving] * on * on * self.area[moving] * cd * axial_factors(angles)
        self.seen = alpha, speed, a
        acc = (f - drag) / m - G0 * uz
        resting = (speed_along <= 0.0) & (acc < 0.0) & (s[0] * ux + s[1] * uy + s[2] * uz <= 1e-9)
        if resting.any():
            acc = np.where(resting, 0.0, acc)   # resting on the pad / the rail's stop
        out = np.zeros_like(s)
        out[0:3] = speed_along * self.u
        out[3:6] = acc * self.u
        return out

    def _thrust_and_mass(self, t: np.ndarray) -> tuple:
        """Each body's ``thrust_and_mass(t)``: of those on a thrust curve before their burnout on columns
        (``_thrust_and_mass_columns``), the others' (and a NaN mass's) each its own."""
        f, m = np.empty_like(t), np.empty_like(t)
        alone = np.ones(len(t), dtype=bool)
        burning = t < self.burn
        for curve, members in self.curves:
            rows = np.flatnonzero(burning[members])
            if curve is not None and len(rows):
                at = members[rows]
                found = _thrust_and_mass_columns(curve, t[at], rows, self.launch[at], self.propellant[at],
                                                 self.impulse[at])
                if found is not None:
                    f[at], m[at] = found
                    alone[at] = False
        for n in np.flatnonzero(alone).tolist():
            f[n], m[n] = self.motors[n](float(t[n]))
        return f, m

    def _cd(self, moving: np.ndarray, mach: np.ndarray, reynolds: np.ndarray) -> np.ndarray:
        """C_D of the bodies ``moving`` at ``mach`` and ``reynolds`` (theirs), each its ``v.cd``: the build-ups that
        stack (``_drag_stacks``) on rows, below ``MACH_LIMIT`` (the subsonic terms: ``drag_rows.subsonic_terms``),
        the others each its own."""
        cd = np.empty(len(moving))
        alone = np.ones(len(moving), dtype=bool)
        stack_of = self.stack_of[moving]
        for g, (members, rows) in enumerate(self.stacks):
            mine = np.flatnonzero((stack_of == g) & (mach <= MACH_LIMIT))
            if len(mine):
                stack = rows if len(mine) == len(members) else rows.take(self.stack_rows[moving[mine]])
                terms, cf = subsonic_terms(mach[mine], reynolds[mine], stack.rounded)
                cd[mine] = stack.cd_with(mach[mine], reynolds[mine], terms, cf)
                alone[mine] = False
        for k in np.flatnonzero(alone).tolist():
            cd[k] = self.cd[moving[k]](float(mach[k]), float(reynolds[k]))
        return cd


def _drag_stacks(vehicles: list) -> list:
    """[(the vehicles (indices, ascending), their drag models' ``DragRows``)]: the vehicles whose C_D is their
    build-up's own, of one ``drag_rows.signature`` with no rail buttons, each stack of at least
    ``SharedCorners.SMALLEST``."""
    own = [n for n, v in enumerate(vehicles) if type(getattr(v, "drag", None)) is DragModel and v.cd == v.drag.cd]
    return [(np.array([own[k] for k in members]), DragRows([vehicles[own[k]].drag for k in members]))
            for members in _stacking([vehicles[n].drag for n in own])]
