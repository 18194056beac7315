"""A CAD mesh (STL, 3MF, or OBJ/PLY through trimesh) → the same ``Rocket`` a design file gives.

Steps, each assumption recorded in ``rocket.warnings``: read the triangles; check they are finite and the
surface closed (repair otherwise); exact volume integrals (divergence theorem); the axis from the principal
axes, or where they are close the one the mesh is round about (or ``--axis``), refined to the body's own
centre line; the nose away from the fins or at the tapered end (or ``--nose``); the units the file declares,
or from the body's length and fin thickness (or ``--units``); then the recognition of the body profile and
the fins (``recognise``) for the Barrowman CP, what the mesh is (``classify``: a whole rocket, a part, an
exploded view; ``Rocket.incomplete`` for the last two), and one ``MassItem`` for the mesh's mass.

    read.py, solid.py   the triangles; closure, repair, shells turned outward, the volume integrals
    shells.py           the shells, and where each lies in the others (rays along the axis)
    frame.py            the rocket frame: axis, centre line, nose end
    scale.py            the unit the mesh is drawn in
    recognise.py        the body profile, fins and lugs; classify.py what the mesh is
    mass_model.py       its mass, CG and inertia (thickness.py: how deep a print's walls reach); construction.py
                        the CG when that is only assumed
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ... import materials, units
from ...errors import InputError
from ...model import MassItem, Rocket, mesh_subject
from . import bore as mesh_bore, classify as mesh_classify, construction, fins as mesh_fins
from . import alongside as mesh_alongside, protrusions as mesh_protrusions
from . import read as mesh_read, recognise as mesh_recognise, scale as mesh_scale, sections as mesh_sections
from . import shells as mesh_shells, solid as mesh_solid, stray as mesh_stray, thickness as mesh_thickness
from . import frame as mesh_frame, main_body, probe as mesh_probe, union as mesh_union
from .mass_model import (DEFAULT_MATERIAL, SHEET_WALL, build_words, density_of, mass_item, open_infill, parse_option,
                         sheet_note)

COARSE_STATIONS, COARSE_BINS = 48, 360
AXIS_ACROSS = 45.0   # degrees: an --axis this far off the long principal axis lies across the rocket
ACROSS = "off the mesh's long axis"   # the words of the reason that says so


@dataclass
class MeshData:
    """What the analyses need from the source mesh (``Rocket.mesh``): sections for the true side outline."""
    triangles: np.ndarray                     # (n, 3, 3) float32, rocket frame, m
    recognition: mesh_recognise.Recognition
    info: dict = field(default_factory=dict)  # the ``mesh`` key of --json
    item: MassItem | None = None              # the mesh's own mass among ``Rocket.masses`` (by identity)
    units_read_as: str | None = None          # the unit its size reads as, when the one given or declared is questioned
    units_open: tuple[str, ...] = ()          # the readings its sizes leave open, the first taken, when a guess
    extras_unit: str | None = None            # the --with file's length unit, which its [motor] position is in
    extras_file: str | None = None            # the --with file as given: its units table is the one a hint names
    mass_method: str = ""                     # how its mass was had, in words (the report's method page)
    build: str = ""                           # its build as given, in words (mass_model.build_words)
    # The launch CG its stated build gives (--material, --density, --wall), kept when ``construction.balanced_at``
    # moves its mass to balance at a measured --cg, so the measured one is checked against it (checks.measured_cg);
    # None: not moved, or its own CG is not known (--mass alone, or a bare mesh's assumed build)
    parts_cg: float | None = None
    # Where a build only assumed (--mass alone, or none) puts the launch CG, lowest and highest of its bracketing
    # readings (a uniform solid, a thin shell), kept as parts_cg is, for a --cg read from the tail to be questioned
    parts_cg_span: tuple[float, float] | None = None
    probe: float | None = None                # a slender probe's length ahead of the nose cone (probe.probe_ahead), m
    bores: dict = field(default_factory=dict, repr=False)   # (x0, x1, tube) → mesh_bore.Bore, each worked out once

    def motor_seat(self) -> float | None:
        """Where a motor's aft end sits when its mount is recessed into the tail (m from the nose tip,
        ``bore.mount_seat``), None when at the tail (flush, standing out, no mount, or an open mesh's unknown
        inside). Kept, as the bores are."""
        if "seat" not in self.bores:
            rec = self.recognition
            closed = self.info.get("watertight") or self.info.get("repaired")
            self.bores["seat"] = mesh_bore.mount_seat(self.triangles, rec.stations.x,
                                                      rec.radius, rec.length) \
                if closed and self.info.get("kind") == "whole" else None
        return self.bores["seat"]

    def motor_bore(self, x0: float, x1: float, tube) -> mesh_bore.Bore:
        """The bore the mesh gives a motor spanning ``x0``…``x1`` (m) in the body tube ``tube`` (``bore.py``); an
        open mesh's normals cannot tell its inside from its outside: none. Kept: a sweep asks it of every variant."""
        key = (x0, x1, tube.name)
        if key not in self.bores:
            closed = self.info.get("watertight") or self.info.get("repaired")
            self.bores[key] = mesh_bore.motor_bore(self.triangles, x0, x1, tube.name) if closed \
                else mesh_bore.Bore(None, why="open")
        return self.bores[key]


@dataclass(frozen=True)
class _Options:
    """How the user says the mesh is to be read and built (the command line's options, SI)."""
    units: str | None
    axis: str | None
    nose: str | None
    wall: float | None         # m: a 3D print's wall (--wall)
    infill: float | None       # %
    mass: float | None         # kg, weighed (--mass)
    density: float             # kg/m³
    material: str              # its name as given, "" when only the default is assumed
    extras: object = None      # the --with file: masses, motor, recovery
    mass_text: str | None = None   # --mass as typed ("143 oz"), for the readings a refused one may have meant
    part_unit: str | None = None   # a part alone's unit, inferred on a first reading as a rocket (_build)


@dataclass(frozen=True)
class _Read:
    """The file's triangles, checked: finite, not flat; closed, repaired, or open."""
    path: Path
    tris32: np.ndarray         # (n, 3, 3) float32, file coordinates
    format: str
    declared: str | None       # the unit the file states
    lo: np.ndarray
    hi: np.ndarray
    watertight: bool
    repaired: bool
    file_unit: str | None = None   # the unit of the file's own numbers as it declares it (3MF's micron: "um")
    open_because: str = ""         # what is still open after the repair, when it could not close the surface
    stray: mesh_stray.Aside | None = None   # small open pieces apart from the rest, set aside (not in tris32)
    sheets: mesh_stray.Aside | None = None  # open sheets inside the rest (solid or air), set aside (not in tris32)

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (self.lo + self.hi)

    @property
    def closed(self) -> bool:
        return self.watertight or self.repaired


def _printed_wall(wall_m, given, file: str):
    """``wall_m`` (m) if a printer prints such a wall (limits' print_wall), else refused in one line naming the unit
    it was likely typed in: a bare 0.0008 read as mm is 0.8 µm ("did you mean 0.0008 m = 0.8 mm?")."""
    from ... import units
    from ...limits import RANGES
    span = RANGES["print_wall"]
    if wall_m is None or span.low <= wall_m <= span.high:
        return wall_m
    number, unit = units.split(given, "")   # (unit "": a bare number, read as mm)
    meant = [f"{number:g} {u} = {number * units.KINDS['length'][u] * 1000:g} mm" for u in ("m", "cm", "in")
             if span.low <= number * units.KINDS["length"][u] <= span.high]
    hint = f"; did you mean {' or '.join(meant)}?" if meant and not unit else ""
    raise InputError(file, "--wall", f"{wall_m * 1000:g} mm is no printed wall (one from {span.low * 1000:g} to "
                                     f"{span.high * 1000:g} mm; a bare number is in mm){hint}")


def checked_options(file: str, units: str | None = None, axis: str | None = None, nose: str | None = None,
                    material: str | None = None, density: float | None = None, wall=None,
                    infill: float | None = None, mass=None, extras=None) -> _Options:
    """The mesh options read and checked, whatever the mesh (``file``: named in a refusal; "" for a batch's,
    checked once before any mesh is read: wrong for one, they are wrong for every one)."""
    wall_m = _printed_wall(parse_option(wall, "length", "mm", "--wall", file), wall, file)
    mass_kg = parse_option(mass, "mass", "g", "--mass", file)
    rho, material_label = density_of(material, density, file)
    if infill is not None and wall_m is None:
        raise InputError(file, "--infill", "needs --wall (the 3D-print model: walls at the surface, infill inside)")
    if infill is not None and not 0 <= infill <= 100:
        raise InputError(file, "--infill", f"must be a percentage from 0 to 100 (got {infill!r})")
    if infill is not None and 0 < infill < 1:   # a slicer's fraction: 0.2 for 20 %, else a hollow print
        raise InputError(file, "--infill", f"is a percentage (0–100): {infill:g} % is next to none; for "
                                           f"{infill * 100:g} % give --infill {infill * 100:g} (no infill: 0)")
    return _Options(units, axis, nose, wall_m, infill, mass_kg, rho, material_label, extras,
                    mass if isinstance(mass, str) else None)


def load(path: str | Path, units: str | None = None, axis: str | None = None, nose: str | None = None,
         material: str | None = None, density: float | None = None, wall=None, infill: float | None = None,
         mass=None, extras=None) -> Rocket:
    path = Path(path)
    file = str(path)
    options = checked_options(file, units, axis, nose, material, density, wall, infill, mass, extras)
    warnings: list[str] = []
    read = _read(path, units, warnings)
    try:
        try:
            rocket = _build(read, options, read.tris32, warnings, checked=False)
        except mesh_stray.OutsideOutline:    # a sheet in the open air beside the rocket: read as any open piece
            del warnings[:]
            read = _read(path, units, warnings, in_air=False)
            rocket = _build(read, options, read.tris32, warnings, checked=False)
    except InputError as exc:
        # The --with file measured against a mesh read in the wrong unit (a motor longer than a 13 mm
        # rocket, a mass behind the aft end of a 0.27 mm one): the unit, declared, inferred or given with
        # --units, is the fault to name, so the mesh's size is checked first.
        if extras is None or exc.file != str(extras):
            raise
        bare = _build(read, dataclasses.replace(options, extras=None), read.tris32, [], checked=False)
        if units is not None and (error := _given_size_error(bare, file)) is not None:
            raise error from None
        # --axis across the rocket reads it short or no rocket: that, not the --with file, is the fault to name
        across = [why for why in bare.incomplete[:1] if why.startswith(f"--axis {axis} lies ") and ACROSS in why]
        if axis is not None and across:
            raise InputError(file, "--axis", f"{across[0][len('--axis '):]}; read so, the --with file does not fit "
                                             f"it ({exc})") from None
        if bare.mesh.info.get("part") == mesh_classify.UNROUND:   # no one axis: its length along it is no rocket's
            raise InputError(file, "", f"{bare.incomplete[0]}; so the --with file does not fit it ({exc})") from None
        _refuse_size(bare, read, units, file)
        raise
    _refuse_size(rocket, read, units, file)
    return rocket


def _given_size_error(rocket: Rocket, file: str) -> InputError | None:
    """The refusal of --units that makes the mesh no rocket's length, as without a --with file."""
    from ...plausibility.size import size_error
    return size_error(rocket, "--units", file)


def _refuse_size(rocket: Rocket, read: _Read, units: str | None, file: str) -> None:
    if read.file_unit is not None:
        _refuse_declared_size(rocket, read.file_unit, file)
    elif units is None:
        _refuse_unreadable_size(rocket, file)


def _refuse_unreadable_size(rocket: Rocket, file: str) -> None:
    """A mesh declaring no unit whose size no reading --units takes makes a rocket's: refused saying so, and
    naming micron when that reading fits (a model exported 1000× too large), which --units does not take."""
    from ... import units as units_mod
    from ...limits import RANGES, READINGS, fitting_unit
    from ...plausibility.size import size_problem
    problem = size_problem(rocket)
    r = RANGES["rocket_length"]
    number = units_mod.to(rocket.length, rocket.length_unit)        # in the file's own numbers
    if problem is None or fitting_unit(number, r.low, r.high, exclude=rocket.length_unit) is not None:
        return      # a plausible size, or a reading --units takes fits: the size check names it
    micron = number * 1e-6
    hint = (f"; read as micron it is {micron:.3g} m long: the export is 1000× too large (scale it by 0.001 in "
            "CAD)" if r.low <= micron <= r.high else "")
    raise InputError(file, "", f"{problem}; no unit --units takes ({', '.join(READINGS)}) gives a rocket's "
                               f"length{hint}")


def _refuse_declared_size(rocket: Rocket, declared: str, file: str) -> None:
    """A size no rocket has in the unit the file declares is that declaration's fault (a millimetre export
    declared micron): refused naming it, with the --units reading of the file's own numbers that their sizes
    fit, as for a file declaring none (``mesh_scale.infer_units``). The size check after loading named
    --units, not given, and a reading of the numbers converted from micron: it led from one unit to the next."""
    from ... import units as units_mod
    from ...plausibility.size import size_problem
    from .read import unit_declared
    raw = 1e-6 if declared == "um" else units_mod.LENGTH[declared]      # one of the file's units, in m
    size = mesh_scale.Size(rocket.length / raw, rocket.reference_diameter / raw,
                           rocket.fins[0].thickness / raw if rocket.fins else None)
    unit, fitting, how = mesh_scale.infer_units(size)
    problem = size_problem(rocket)
    if problem is None and declared != "um" and declared not in fitting \
            and (beyond := mesh_scale.beyond_any(size, declared)):
        # A length some rocket has, but a width or fins no rocket has (millimetre numbers declared inch: 8.3 m
        # long, fins 76 mm thick; inch numbers converted to mm twice, 25.4× too large: 3.24 m long, fins 51 mm
        # thick, where no reading fits): the declaration is wrong, whether or not another reading fits.
        problem = (f"its sizes as declared ({declared}: {size.length * units_mod.LENGTH[declared]:.3g} m long, "
                   f"{', '.join(beyond)}) are no model or high-power rocket's")
        if not fitting:
            problem += f"; no unit --units takes gives a model rocket's sizes{_twice_converted(size)}"
    if problem is None:
        return
    readings = [u for u in (fitting if how != "out of range" else ()) if u != declared]   # each named: cm numbers
    hint = ("; did you mean " + " or ".join(f"--units {u} ({size.length * units_mod.LENGTH[u]:.3g} m)"  # fit cm and
                                            for u in readings) + "?" if readings else "")               # in alike
    raise InputError(file, f"{unit_declared(declared)} declared in the 3MF", problem + hint)


def _twice_converted(size: mesh_scale.Size) -> str:
    """The hint for a mesh whose numbers fit a model rocket's sizes once divided by 25.4 (inch numbers converted to
    mm twice), "" otherwise."""
    shrunk = mesh_scale.Size(size.length / 25.4, size.diameter / 25.4,
                             size.fin_thickness / 25.4 if size.fin_thickness else None)
    if mesh_scale.misfits(shrunk, "mm"):
        return ""
    return (f"; divided by 25.4 it is {shrunk.length / 1000:.3g} m long: inch numbers converted to mm twice? (scale it "
            "by 1/25.4 in CAD)")


def _read(path: Path, unit_option: str | None, warnings: list[str], in_air: bool = True) -> _Read:
    """The triangles of the file, refused when empty, not finite or flat; repaired when not closed (``in_air``:
    open sheets in air taken as inside the rocket's outline until its axis says otherwise)."""
    file = str(path)
    tris32, fmt, read_notes = mesh_read.read(path)
    declared = file_unit = mesh_read.declared_unit(path) if unit_option is None else None
    warnings += read_notes
    if unit_option is not None:
        _say_overridden(path, unit_option, tris32, warnings)
    if declared == "um":      # 3MF's micron: read in mm, the smallest unit shown
        tris32, declared = tris32 * np.float32(1e-3), "mm"
    n = len(tris32)
    if n == 0:
        raise InputError(file, "", "the mesh holds no triangles")
    corners = tris32.reshape(-1, 3)
    # Column by column: numpy's reductions over a short (size-3) axis are ten times slower.
    lo = np.array([float(corners[:, i].min()) for i in range(3)])
    hi = np.array([float(corners[:, i].max()) for i in range(3)])
    if not (np.isfinite(lo).all() and np.isfinite(hi).all()):     # NaN and ±inf show in the bounds
        bad = np.flatnonzero(~np.isfinite(tris32).all(axis=(1, 2)))
        raise InputError(file, f"triangle {bad[0]}", f"NaN or infinite coordinates ({len(bad)} of {n} triangles)")

    sample = corners[:: max(1, 3 * n // 200_000)].astype(np.float64) - 0.5 * (lo + hi)
    _refuse_far_vertex(corners, sample, lo, hi, file)
    tris32, lo, hi = _centred_if_far(tris32, lo, hi)
    # Flatness first: a plane has no thickness, whatever its edges.
    spread = np.linalg.eigvalsh(np.cov(sample.T))
    if spread[-1] <= 0 or math.sqrt(max(spread[0], 0.0)) < 1e-6 * math.sqrt(spread[-1]):
        raise InputError(file, "", "the mesh is flat (all its points lie in one plane): it encloses no volume")

    closure = mesh_solid.closure(tris32)
    sheets = mesh_stray.inside_solid(tris32, in_air) if not closure.closed else None
    if sheets is not None:  # the rest closed, these inside it: checked and said once the rocket's frame is known
        return _Read(path, sheets.rest, fmt, declared, lo, hi, True, False, file_unit, sheets=sheets)
    stray = mesh_stray.set_aside(tris32) if not closure.closed else None
    if stray is not None:   # the rest closed without small open pieces apart from it: it is weighed, they named
        notes: list[str] = []
        rest, rest_closure, repaired, _ = _closed_up(stray.rest, mesh_solid.closure(stray.rest), notes)
        if repaired or rest_closure.closed:
            warnings += notes
            return _Read(path, rest, fmt, declared, lo, hi, False, True, file_unit, stray=stray)
    tris32, closure, repaired, open_because = _closed_up(tris32, closure, warnings)
    return _Read(path, tris32, fmt, declared, lo, hi, closure.closed, repaired, file_unit, open_because)


def _closed_up(tris32: np.ndarray, closure, warnings: list[str]):
    """(the triangles, their closure as read, whether repaired closed them, what is still open if not): dropped
    slivers or repaired (``solid.repair``), said in ``warnings``."""
    if not closure.closed:      # zero-area slivers (corners in a line) whose edges nothing matches: dropped
        kept, slivers = mesh_solid.without_slivers(tris32)     # only when the mesh is closed without them
        if slivers and (without := mesh_solid.closure(kept)).closed:
            warnings.append(f"{slivers:,} zero-area triangles (their corners in one line) were dropped: the mesh "
                            "is closed without them")
            tris32, closure = kept, without
    if closure.closed:
        return tris32, closure, False, ""
    fixed, now_closed, notes, left = mesh_solid.repair(tris32)
    what = closure.open_words
    if now_closed:
        warnings.append(f"the mesh was not watertight ({what}): repaired by merging vertices and fixing the "
                        f"winding{'; ' + '; '.join(notes) if notes else ''}")
        return fixed, closure, True, ""
    # what is still open after the repair (the count as read can be of a hole it filled)
    done = f" ({'; '.join(notes)})" if notes else ""
    warnings.append(f"the mesh is open ({what}; after repair{done}: {left}): its volume is undefined")
    return tris32, closure, False, left


def _say_overridden(path: Path, given: str, tris32: np.ndarray, warnings: list[str]) -> None:
    """Say it when --units overrides another unit the file declares (--units cm on a 3MF declaring inch was
    taken without a word: 15.75 cm and 34.4 g for 0.4 m and 564 g), with both readings of its longest extent."""
    from ... import units as units_mod
    try:
        declared = mesh_read.declared_unit(path)
    except InputError:       # a unit no 3MF writes: --units is given for just that
        return
    if declared is None or declared == given:
        return
    extent = float(np.ptp(tris32.reshape(-1, 3), axis=0).max())
    as_declared = extent * (1e-6 if declared == "um" else units_mod.LENGTH[declared])
    default = ", the 3MF default when none is written" if declared == "mm" else ""
    warnings.append(f"units: {given}, as --units gives, overriding the unit the file declares "
                    f"({mesh_read.unit_declared(declared)}{default}): its longest extent, "
                    f"{extent:.4g} units, is {extent * units_mod.LENGTH[given]:.3g} m so and {as_declared:.3g} m as "
                    "declared; leave --units out to read it as declared")


def _centred_if_far(tris32: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The triangles moved (in float64) to be centred on the origin when they lie further from it than their own
    size, with their bounds; else as they are (a mesh near the origin reads bit for bit as before). Every later
    step works in float32 with the file's offset in it: 250 m out, its rounding (1/64 mm) in each product moved a
    fin's root corner off the root, and the fin was read with no root chord."""
    centre = 0.5 * (lo + hi)
    if float(np.abs(centre).max()) <= float((hi - lo).max()):
        return tris32, lo, hi
    centred = np.empty_like(tris32)
    for i in range(3):       # column by column: one float64 temporary of n × 3, not of n × 9
        centred[:, :, i] = tris32[:, :, i].astype(np.float64) - centre[i]
    return centred, lo - centre, hi - centre


# A vertex this many times the size of the rest of the mesh away from it is no part of a rocket (fins reach a
# few body diameters out; a stray shell in the same print bed is within a few times the rocket's length).
FAR_VERTEX = 1000.0


def _refuse_far_vertex(corners: np.ndarray, sample: np.ndarray, lo: np.ndarray, hi: np.ndarray, file: str) -> None:
    """Refuse a mesh one of whose vertices lies far from all the others (a broken export writing 1e30), named
    rather than read as a flat mesh (every other point squeezed into one plane beside it) or a huge rocket.
    "The others" are the 0.1–99.9 percentiles of a sample of the corners, on each axis."""
    bulk_lo, bulk_hi = np.percentile(sample, [0.1, 99.9], axis=0) + 0.5 * (lo + hi)
    size = float((bulk_hi - bulk_lo).max())
    if not size > 0 or float((hi - lo).max()) <= FAR_VERTEX * size:
        return
    outside = np.maximum(corners - bulk_hi, bulk_lo - corners).clip(min=0.0).astype(np.float64)
    distance = np.sqrt((outside ** 2).sum(axis=1))
    k = int(distance.argmax())
    raise InputError(file, f"triangle {k // 3}", f"a vertex lies {distance[k]:.3g} from the others (in the "
                                                 f"file's units; the rest of the mesh spans {size:.4g}): a broken "
                                                 "export")


def _without(loose: np.ndarray, label: np.ndarray, frame, t: np.ndarray, warnings: list[str], surfaces: bool,
             unit: str):
    """(frame, triangles, their shells, recognition) of the mesh without the shells ``loose``, its x from the
    nose tip of what is left (``unit``: the file's)."""
    keep = ~np.isin(label, loose)
    t = t[keep]
    tip = float(t[:, :, 0].min())
    t[:, :, 0] -= np.float32(tip)
    frame = frame.then(np.eye(3), np.array([-tip, 0.0, 0.0]))
    return frame, t, label[keep], mesh_recognise.recognise(t, warnings, surfaces=surfaces, unit=unit)


def _body_moments(tris32: np.ndarray, label: np.ndarray, solid, surface, centre: np.ndarray):
    """(the moments the axis is found from, the triangles they are of): the body's own shells' (``main_body``),
    without parts lying apart from them; the whole mesh's when every shell is of the body."""
    moments = solid if solid is not None else surface
    body = np.isin(label, main_body.main_shells(tris32, label))
    if body.all():
        return moments, tris32
    own = tris32[body]
    part = mesh_solid.volume_integrals(own, centre) if solid is not None else mesh_solid.surface_integrals(own, centre)
    return (part, own) if part.size > 0 else (moments, tris32)


def _plate_ends(t: np.ndarray, st, piece: np.ndarray, index: int, plate) -> tuple[float, float]:
    """A fin plate's fore and aft ends along the axis, from the corners of its own triangles the coarse planes cut
    (``piece``: each section segment's protrusion), within the half strip its stations place them in (a plate's
    ``x0``, ``x1`` are its first and last station's, ± half a strip: 403.1 for fins ending at 400 in a 430 body)."""
    half = 0.5 * float(st.x[1] - st.x[0])
    x = t[st.triangle[piece == index]][:, :, 0]
    if not x.size:
        return plate.x0, plate.x1
    return (float(np.clip(x.min(), plate.x0 - half, plate.x0 + half)),
            float(np.clip(x.max(), plate.x1 - half, plate.x1 + half)))


def _build(read: _Read, o: _Options, tris32: np.ndarray, warnings: list[str], checked: bool,
           aside: tuple[np.ndarray, np.ndarray] | None = None) -> Rocket:
    """Everything from the volume integrals on; run again once if shells had to be turned outward, and once
    without the shells ``alongside.past_the_tip`` finds (then ``aside``: their triangles and shells, named)."""
    from ... import units as units_mod
    file, centre = str(read.path), read.centre
    mark, given = len(warnings), tris32
    as_given = tris32    # (``given`` is reused for the integrals below)
    solid = mesh_solid.volume_integrals(tris32, centre) if read.closed else None
    flipped = False
    if solid is not None:
        if abs(solid.size) < 1e-9 * float(np.max(read.hi - read.lo)) ** 3:
            raise InputError(file, "", "the mesh encloses no volume (a flat or zero-thickness surface)")
        if solid.size < 0:
            warnings.append("the mesh's normals point inwards (inside out): flipped, so the volume is positive")
            tris32, flipped = np.ascontiguousarray(tris32[:, ::-1]), True
            solid = mesh_solid.Integrals(-solid.size, -solid.first, -solid.second, solid.origin)
    # How it is built: a print (--wall) or one declared solid material; otherwise the CG is an assumption.
    built = o.wall is not None or (solid is not None and bool(o.material))
    surface = None
    if solid is None or o.wall is not None or not built:
        surface = mesh_solid.surface_integrals(tris32, centre)
    label = mesh_shells.labels(tris32)     # its shells, closed or not
    mesh_shells.check_count(label, file)
    frame, tilt = mesh_frame.principal_frame(*_body_moments(tris32, label, solid, surface, centre), centre,
                                             o.axis, warnings)

    # --- the centre line, and which end is the nose (coarse sections) ------------------------------------------
    # Only the triangles the coarse planes cut are turned into the frame (the axial coordinate first).
    ax = frame.axial(tris32, centre)
    t_lo = np.minimum(np.minimum(ax[:, 0], ax[:, 1]), ax[:, 2])
    t_hi = np.maximum(np.maximum(ax[:, 0], ax[:, 1]), ax[:, 2])
    x_lo, x_hi = float(t_lo.min()), float(t_hi.max())
    grid = mesh_recognise.station_grid(x_lo, x_hi, COARSE_STATIONS)
    dx = grid[1] - grid[0]
    cut = np.flatnonzero(np.floor((t_hi - grid[0]) / dx) >= np.ceil((t_lo - grid[0]) / dx))
    t = frame.apply(tris32[cut], centre)
    st = mesh_sections.stations(t, grid)
    env = mesh_sections.radial_envelope(st, COARSE_BINS, surfaces=not read.watertight)
    # (the median ray: the coarse rays resolve no fine body's corners, and a ridge over part of the round could pass
    # for them; this reading only finds the axis, the nose end and the units)
    radius = mesh_recognise.body_radius(env, polygon=False)
    if solid is not None and not checked:
        # a shell inside out in the file (its volume negative: a fin can exported apart, inverted) tilts the axis
        # found from the volume integrals away from the rocket's (dom_rocket_seated's: "no body of revolution"):
        # asked before that is refused, the rays along the axis found, tilted or not (inside or outside another's
        # solid reads the same along any axis); with every shell outward the axis is found
        fixed = mesh_solid.turn_shells_outward(tris32, label, lambda: frame.apply(tris32, centre), warnings,
                                               flipped)
        if fixed is not None:
            turned = warnings.pop()
            del warnings[mark:]          # the second pass states its own assumptions
            warnings.append(turned)
            return _build(read, o, fixed, warnings, checked=True, aside=aside)
    if radius.max() <= 0:
        raise InputError(file, "", "no body of revolution found along the long axis (is it a rocket?)")
    prot = mesh_protrusions.find_protrusions(st, env, radius)
    piece = mesh_protrusions.segment_pieces(st, radius, prot, COARSE_BINS)
    mesh_protrusions.inner_reach(st, piece, prot, radius)     # (a part standing off: the air under it not its own)
    plates = [q for q in prot if mesh_fins.is_fin(q, float(radius.max()))]
    shape_notes = len(warnings)     # from here on, notes about the rocket's shape (nose end, profile, fins)
    flip = mesh_frame.nose_at_plus(st, radius, plates, o.nose, warnings)
    # the ends' shapes against the fins' place: no guess taken for the nose (``frame.nose_doubt``)
    nose_doubt = mesh_frame.nose_doubt(st, radius, plates, mesh_frame.axis_name(frame.a[0])) if o.nose is None \
        else None
    # --nose given at the end the fins stand at, the other end pointed: said with the verdict it leads to ("a fin
    # can alone"; a fin can alone has no pointed end); with no fins, at the flat end of a pointed part (a nose cone
    # read as "a transition")
    against, found = None, mesh_frame.nose_at_plus(st, radius, plates, None, [])
    if o.nose is not None and flip != found \
            and mesh_recognise.pointed_end(radius, at_plus=not flip) \
            and (plates or not mesh_recognise.pointed_end(radius, at_plus=flip)):   # (no fins: the one pointed end)
        end, taken = ("the fins' end", "the end away from the fins") if plates else ("its flat end", "the pointed end")
        against = (f"--nose {o.nose} puts the nose at {end}: leave --nose out ({taken} is taken), or give "
                   f"--nose {'-' if o.nose == '+' else '+'}")
    frame = mesh_frame.on_centre_line(frame, st, env, radius, o.axis, warnings)
    if mesh_stray.outside_outline(read.sheets, frame, centre, st.x, radius):   # (the coarse outline: at once)
        raise mesh_stray.OutsideOutline

    # --- units: declared by the file, given, or from what the body, the fins (and --mass) measure ------------
    # The body is measured from the nose to the fins' aft end: a motor or plume sticking out of the tail
    # does not count.
    # (a --nose against the mesh's own nose end is said in the verdict: its units are read the mesh's own way round,
    # not from the fins' end to the nose tip, as a fin can's short length)
    if plates:
        ahead = found if against else flip
        ends = [_plate_ends(t, st, piece, prot.index(q), q) for q in plates]
        extent = (x_hi - min(e[0] for e in ends)) if ahead else (max(e[1] for e in ends) - x_lo)
        thick = float(np.median([mesh_fins.fin_plate_measure(st, radius, piece, q, prot.index(q)).thickness
                                 for q in plates]))
    else:
        extent, thick = x_hi - x_lo, None
    units_from = len(warnings)
    size = mesh_scale.Size(extent, 2.0 * float(radius.max()), thick, o.mass,
                           solid.size if solid is not None else None)
    # --mass over the volume in the unit taken, whoever says it: inferred, given, or declared
    how = "as --units gives" if o.units else "as the file declares" if read.declared else ""
    declared = read.declared is not None and read.file_unit != "um"    # (then refused by its size, if no rocket's)
    if wrong := mesh_scale.mass_misfit(size, o.units or read.declared, how, declared, o.mass_text):
        raise InputError(file, "--mass", wrong)
    unit, guessed, fitting = mesh_scale.choose_unit(size, o.units, read.declared, warnings, read.file_unit)
    unit = o.part_unit or unit     # (read again as a part alone: below)
    units_notes = warnings[units_from:]
    centred = frame

    # --- recognition -----------------------------------------------------------------------------------------
    recognition_notes = [0]     # where the notes of the last recognition start

    def recognised(unit):
        frame, t, axis_vector = mesh_frame.in_rocket_frame(centred, units_mod.LENGTH[unit], flip, tris32, centre,
                                                           warnings)
        recognition_notes[0] = len(warnings)
        try:
            return frame, t, axis_vector, mesh_recognise.recognise(t, warnings, surfaces=not read.watertight,
                                                                   unit=unit)
        except ValueError as exc:
            raise InputError(file, "", f"cannot recognise a rocket in the mesh: {exc}") from None
    frame, t, axis_vector, rec = recognised(unit)
    if mesh_stray.outside_outline(read.sheets, frame, centre, rec.stations.x, rec.radius):
        raise mesh_stray.OutsideOutline
    if aside is None and tilt <= AXIS_ACROSS \
            and len(rods := mesh_alongside.past_the_tip(label, t, float(rec.radius.max()))):
        out = np.isin(label, rods)   # a launch rod through the lug: the mesh read again without it
        del warnings[mark:]
        return _build(read, o, given[~out], warnings, checked, aside=(given[out], label[out]))
    tubes = [2.0 * s.r_fore / units_mod.LENGTH[unit] for s in rec.body if s.kind == "body"]
    # the sizes fit two readings: the airframe (the widest tube) on a tube sold: the likelier (not once read as a part)
    if guessed and tubes and o.part_unit is None:
        airframe = max(tubes)
        settled = mesh_scale.on_sold_tube(airframe, fitting)
        if settled is not None:
            units_notes = [mesh_scale.tube_note(size, *settled, airframe, fitting)]
            if settled[0] == unit:
                warnings[units_from] = units_notes[0]
            else:   # recognised again in the unit's own metres (its notes say them)
                warnings[units_from:] = units_notes
                frame, t, axis_vector, rec = recognised(settled[0])
            # Only a coincidence of sizes decides it (a rocket drawn in cm on a 26 mm tube is 2.6 units across, a
            # BT-80 in inches: read so, 8.67 cal and GO for 2.84): the likelier reading, still a guess.
            unit, guessed = settled[0], (mesh_scale.tube_guess(size, *settled, fitting),)
    scale = units_mod.LENGTH[unit]
    kind = mesh_classify.classify(rec, t)
    shell_of, buried = label, None         # (tris32's shells, and those triangles buried in another's solid)
    loose = np.empty(0, np.int64)          # those apart from the rocket, beside it or along its axis
    rays = mesh_shells.rays(t, label) if solid is not None else None
    # only a rocket read whole otherwise: a plate or a print aid at an end stands apart from the nose's slope too
    apart = mesh_classify.apart_shells(t, rays, rec, scale, unit, warnings) \
        if rays is not None and not kind.reasons else ()
    if apart:
        kind = mesh_classify.Kind("exploded", "exploded assembly", kind.reasons + apart)
    if kind.kind != "exploded":    # parts apart from it: beside it, ahead of its nose or behind its tail
        ends, along = mesh_classify.detached_ends(label, t, rec, scale, unit) \
            if mesh_classify.outside_along_axis(t, rec).any() else ((), loose)
        stray, beside = mesh_classify.stray_shells(label, t, rec, scale, unit, along)
        if stray or ends:
            kind = mesh_classify.Kind("exploded", "exploded assembly", kind.reasons + ends + stray)
            loose = np.concatenate([along, beside])
    doubled, united = (), False    # a copy among its shells: its mass counted twice, its outline the rocket's
    if rays is not None:           # closed: a copy among its shells
        doubled = mesh_classify.doubled_shells(label, t, rays, scale, unit)
        kind = dataclasses.replace(kind, reasons=kind.reasons + doubled)
        if not doubled:            # a part set into another (a shoulder in a body drawn solid): their union weighed
            given = solid
            solid, surface, buried = mesh_union.as_union(solid, surface, rays, t, label, frame, tris32, centre,
                                                         scale, warnings)
            united = solid is not given
    if len(loose):   # the rocket's own outline, length and stations, from its nose tip; the loose parts still weighed
        del warnings[recognition_notes[0]:]
        frame, t, label, rec = _without(loose, label, frame, t, warnings, not read.watertight, unit)
    if read.sheets is not None:
        warnings.extend(mesh_stray.said_inside(read.sheets, frame, centre, t, scale, unit))
    if read.stray is not None:   # named whatever the options (the rest weighed or not), as a separate part is
        kind = mesh_classify.Kind("exploded", "exploded assembly", kind.reasons + (
            mesh_stray.named(read.stray, frame, centre, t, scale, unit),))
    if kind.kind == "exploded":   # said once: no verdict to give, its pieces' protrusions each said were noise
        mesh_fins.said_once(warnings, rec.protrusions, {i for m in rec.fin_members for i in m},
                            float(rec.radius.max()), unit)
    # The option turned the mesh round, said in the verdict's one line: what is read of it so (a plume at the
    # nose tip, a motor mount in the nose) is not said as well (the motor's fit is not checked: checks.motor_fit)
    turned = bool(against) and (kind.what == "fin can" or kind.kind == "part")
    if against and kind.what == "fin can":   # not a part: the option turned the rocket round
        kind = dataclasses.replace(kind, reasons=(f"{against} (so, it reads as a fin can with no nose cone ahead)",))
    elif against and kind.kind == "part":    # a nose alone turned round reads as a transition: the option first
        kind = dataclasses.replace(kind, reasons=(f"{against} (so, {kind.reasons[0]})", *kind.reasons[1:]))
    elif against:
        warnings.append(against)
    nose_doubt = nose_doubt if kind.kind != "exploded" and kind.what != mesh_classify.UNROUND else None
    if nose_doubt:   # what is read of it one way round (a fin can, a plume) is no reason: the nose end first
        kind = dataclasses.replace(kind, reasons=(nose_doubt,))
    if kind.what == mesh_classify.UNROUND and tilt > AXIS_ACROSS:   # --axis across a body that is round along its own
        kind = dataclasses.replace(kind, reasons=(
            f"--axis {o.axis} lies {tilt:.0f}° {ACROSS}, and the mesh is not round about it: leave "
            "--axis out (the axis it is round about is found), or give the file axis it lies along",))
    elif tilt > AXIS_ACROSS and kind.reasons:   # the axis first: read across, a rocket is faceted or a part
        kind = dataclasses.replace(kind, reasons=(
            f"--axis {o.axis} lies {tilt:.0f}° {ACROSS} (does the rocket lie along another? leave "
            f"--axis out, and its long axis is found); read so, {kind.reasons[0]}", *kind.reasons[1:]))
    # The unit was inferred from a whole rocket's sizes (none given or declared: choose_unit's fitting is then
    # empty), but a part alone is shorter: the readings are those that fit it, where they add one (a 31 mm BT-5
    # nose cone fits mm; read as a rocket it was 31 in long, 844 oz, mm "ruled out"), the first in ORDER taken.
    # (a rocket turned round by --nose, read as a fin can, is a whole rocket's size, as read above)
    alone = kind.kind == "part" and not (against and plates)
    unround = kind.what == mesh_classify.UNROUND
    inferred = o.units is None and read.declared is None
    part_fit = mesh_scale.part_fitting(size) if alone and kind.what != mesh_classify.UNROUND and inferred else ()
    if part_fit and (set(part_fit) - set(fitting) or unit not in part_fit):
        if unit != part_fit[0] and o.part_unit is None:   # read again in it: the recognition is in metres
            del warnings[mark:]
            return _build(read, dataclasses.replace(o, part_unit=part_fit[0]), as_given, warnings, checked,
                          aside=aside)
        part = mesh_scale.part_guess(size, unit, kind.what)
        # one reading fits the part (with --mass, its density too: the nose weighed 2 g is mm): taken, as a rocket's
        guessed = (part[0],) if part else ()
        note = part[1] if part else mesh_scale.units_note(size, unit, part_fit, "")
        units_notes, fitting = [note] + units_notes[1:], part_fit
        warnings[units_from] = note
    elif alone and o.units is not None:   # --units questioned by the part's sizes, not a rocket's
        note = mesh_scale.given_note(size, o.units, mesh_subject(kind.kind, kind.what))
        warnings[units_from:units_from + len(units_notes)] = units_notes = [note] if note else []
    elif alone and read.declared is not None and not unround:   # a declared unit likewise
        note = mesh_scale.declared_note(size, read.declared, read.file_unit, mesh_subject(kind.kind, kind.what))
        warnings[units_from:units_from + len(units_notes)] = units_notes = [note]
    # the unit given or declared, when the size reads as another (for a --cg hint not to lead further wrong); not
    # of a mesh with no one axis, whose length along the one taken is no part's (a rocket and its copy on a second
    # plate 300 mm off, the axis across them: "the part is 0.0719 m long … check the units (--units mm?)" of inch)
    held = (o.units or (read.declared if read.file_unit != "um" else None)) if not unround else None
    read_as = held and mesh_scale.reads_as(size, held, mesh_subject(kind.kind, kind.what))
    if read_as and o.units and kind.reasons:   # the unit first: --units cm on a mm export opens a fin's 0.2 mm glue
        # line to 2 mm, "an exploded assembly", which the unit explains
        doubt = mesh_scale.given_note(size, o.units, mesh_subject(kind.kind, kind.what))
        kind = dataclasses.replace(kind, reasons=(f"{doubt} (--units {read_as}?); read so, {kind.reasons[0]}",
                                                  *kind.reasons[1:]))
    elif read.declared is not None and kind.reasons and not unround:   # a unit declared likewise (mm numbers
        # declared inch: 10.4 m long; declared micron: 87 µm), in the file's own numbers
        doubt = mesh_scale.declared_doubt(*mesh_scale.as_written(size, read.declared, read.file_unit),
                                          mesh_subject(kind.kind, kind.what))
        if doubt:
            kind = dataclasses.replace(kind, reasons=(f"{doubt}; read so, {kind.reasons[0]}", *kind.reasons[1:]))
    if kind.what == mesh_classify.UNROUND or turned or nose_doubt:
        # No one axis: the nose end, profile, fins and protrusions found along it are noise, not parts; only
        # the mesh's own volume, mass and CG (and the units they are in) stay. Turned round: what is read so (a
        # plume at the nose tip) is not said beside the verdict that says so.
        del warnings[shape_notes:]
        warnings.extend(units_notes)
    if kind.what == mesh_classify.UNROUND:
        rec = dataclasses.replace(rec, fins=(), lugs=(), fin_members=())
    if rec.fins and rec.fins[0].roll != 0.0:
        frame = mesh_frame.rolled(frame, t, rec.fins[0].roll)
        rec = mesh_recognise.turned(rec, rec.fins[0].roll)
    if aside is not None:   # said whatever the reading (a part, turned round): it is out of every reading
        warnings.append(mesh_alongside.named(*aside, frame, centre, t, scale, unit))

    # --- mass ------------------------------------------------------------------------------------------------
    def walls(wall):   # a print's walls, each no deeper than half the part is thick behind it (file units)
        return mesh_thickness.walls(tris32, centre, wall, shell_of, buried)

    def mass_of(wall, infill, notes):
        return mass_item(solid, surface, frame, scale, o.density, o.material, wall, infill, o.mass, rec, file, notes,
                         read.open_because, walls)
    item, volume, mass_method = mass_of(o.wall, o.infill, warnings)
    if solid is not None and o.material and o.wall is None and o.mass is None and materials.sheet(o.material):
        sheet = sheet_note(o.material, item.mass, mass_of(SHEET_WALL, 0.0, [])[0].mass)   # (its walls alone)
        if sheet:
            warnings.append(sheet)
    if united:
        mass_method += (" Shells that overlap are weighed as their union: what two of them enclose, measured along "
                        "rays cast through the mesh, is taken out of the integrals once.")
    if guessed:   # its mass is as good as the unit: each view that shows it says which reading it is
        name = item.name[:-1] + f", in {unit}?)" if item.name.endswith(")") else f"{item.name} (in {unit}?)"
        item = dataclasses.replace(item, name=name)
    probe = mesh_probe.probe_ahead(rec.stations.x, rec.radius, float(rec.radius.max()))
    if probe is not None:
        warnings.append(f"a slender probe reaches {units.to(probe, unit):.4g} {unit} ahead of the nose cone's own tip "
                        "(a pitot tube, an antenna?): the length and every position, --cg's too, are from the "
                        "probe's tip; a balance point measured from the nose cone's tip is that much further aft")
    motor_shell = solid is not None and mesh_classify.modelled_motor(label, t, rec, item.name, o.mass is not None)
    if motor_shell:
        warnings.append(motor_shell)
    masses, motor, recovery, drogue, extras_unit = (item,), None, None, None, None
    if o.extras is not None:
        from ..design import load_extras
        seat = mesh_bore.mount_seat(t, rec.stations.x, rec.radius, rec.length) \
            if read.closed and kind.kind == "whole" else None
        more, motor, recovery, drogue, extras_unit = load_extras(o.extras, rec.length, kind.kind != "whole", seat)
        masses = masses + more

    label = mesh_frame.axis_name(axis_vector)
    tilted = mesh_frame.off_axis(axis_vector) > 0.5
    info = {"triangles": int(len(tris32)), "watertight": bool(read.watertight), "repaired": read.repaired,
            "format": read.format,
            # The long axis as a file coordinate ("x", or "x~" when tilted), the end the nose is at, and
            # the exact direction from nose to tail in file coordinates.
            "units_assumed": unit, "units_inferred": o.units is None and read.declared is None,
            "axis": label[1] + ("~" if tilted else ""), "nose": "-" if label[0] == "+" else "+",
            "axis_inferred": o.axis is None, "nose_inferred": o.nose is None,   # (not --axis, --nose)
            "axis_vector": [float(v) for v in axis_vector],
            "volume": volume, "kind": kind.kind, "part": kind.what,
            "nose_turned": turned}   # --nose against the mesh's own nose end: the verdict says so
    if read.declared is not None:     # as the file declares it: "um" for micron, whose numbers are read in mm
        info["units_declared"] = read.file_unit
    mass_unit = {"mm": "g", "cm": "g", "m": "kg", "in": "oz", "ft": "oz"}[unit]   # ft: a 3MF's "foot"
    rocket = Rocket(name=read.path.stem, body=rec.body, fins=rec.fins, masses=masses, motor=motor,
                    recovery=recovery, drogue=drogue, lugs=rec.lugs, source=file, length_unit=unit,
                    mass_unit=mass_unit, warnings=tuple(warnings),
                    incomplete=kind.reasons + guessed, mass_only=guessed + doubled,
                    mass_assumed=item.origin == "assumed",   # neither weighed nor of a material given (mass_item)
                    mesh=MeshData(triangles=t.astype(np.float32), recognition=rec, info=info, item=item,
                                  mass_method=mass_method, probe=probe,
                                  build=build_words(o.material, o.density, o.wall, o.infill, o.mass),
                                  units_read_as=read_as or None, extras_unit=extras_unit,
                                  units_open=(unit, *(u for u in fitting if u != unit)) if guessed and
                                  len(fitting) > 1 else (),
                                  extras_file=None if o.extras is None else str(o.extras)))
    if solid is None and open_infill(o.wall, o.infill) and not kind.reasons:
        # an open print: its infill has no volume to fill, so its mass and CG are the walls' alone
        return construction.assume(rocket, item, (("with the walls alone", item),),
                                   "the mesh is open, so a print's infill has no volume to fill, and its "
                                   f"{open_infill(o.wall, o.infill) * 100:g} % is not counted",
                                   "close the mesh in CAD, give --infill 0 if it is printed hollow, or --cg "
                                   "(measured) and --mass (weighed)")
    if built or kind.reasons:   # a part or an exploded view has no margin to question the CG of
        return rocket
    if solid is None:    # open: only the shell it is already spread as
        return construction.assume(rocket, item, (("spread as a thin shell", item),),
                                   "the mesh is open and --mass gives the mass, not where it is",
                                   "give --cg (measured) or --wall and --infill (a 3D print)")
    shell, _, _ = mass_of(construction.NOMINAL_WALL, 0.0, [])
    why = ("--mass gives the mass, not where it is" if o.mass is not None
           else "a mesh gives the shape, not how it is built")
    return construction.assume(rocket, item, (
        ("as a uniform solid" if o.mass is not None else f"as solid {DEFAULT_MATERIAL.upper()}", item),
        (f"as a thin shell printed with a {construction.NOMINAL_WALL * 1000:g} mm wall and no infill", shell)), why)
