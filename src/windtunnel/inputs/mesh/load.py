"""A CAD mesh (STL, 3MF, or OBJ/PLY through trimesh) → the same ``Rocket`` a design file gives.

Steps, each assumption recorded in ``rocket.warnings``: read the triangles; check they are finite and the
surface closed (repair otherwise); exact volume integrals (divergence theorem); the axis from the principal
axes, or where they are close the one the mesh is round about (or ``--axis``), refined to the body's own
centre line; the nose away from the fins or at the tapered end (or ``--nose``); the units the file declares,
or from the body's length and fin thickness (or ``--units``); then the recognition of the body profile and
the fins (``recognise``) for the Barrowman CP, what the mesh is (``classify``: a whole rocket, a part, an
exploded view; ``Rocket.incomplete`` for the last two), and one ``MassItem`` for the mesh's mass.

    read.py, solid.py   the triangles; closure, repair, shells turned outward, the volume integrals
    frame.py            the rocket frame: axis, centre line, nose end
    scale.py            the unit the mesh is drawn in
    recognise.py        the body profile, fins and lugs; classify.py what the mesh is
    mass_model.py       its mass, CG and inertia; construction.py the CG when that is only assumed
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ...errors import InputError
from ...model import Rocket
from . import classify as mesh_classify, construction, fins as mesh_fins, protrusions as mesh_protrusions
from . import read as mesh_read, recognise as mesh_recognise, scale as mesh_scale, sections as mesh_sections
from . import solid as mesh_solid
from .frame import SYMMETRY_CHECK, Frame, axis_name, basis, circle_centres, nose_at_plus, symmetry_axis
from .mass_model import DEFAULT_MATERIAL, density_of, mass_item, parse_option

COARSE_STATIONS, COARSE_BINS = 48, 360


@dataclass
class MeshData:
    """What the analyses need from the source mesh (``Rocket.mesh``): sections for the true side outline."""
    triangles: np.ndarray                     # (n, 3, 3) float32, rocket frame, m
    recognition: mesh_recognise.Recognition
    info: dict = field(default_factory=dict)  # the ``mesh`` key of --json


def load(path: str | Path, units: str | None = None, axis: str | None = None, nose: str | None = None,
         material: str | None = None, density: float | None = None, wall=None, infill: float | None = None,
         mass=None, extras=None) -> Rocket:
    path = Path(path)
    file = str(path)
    warnings: list[str] = []
    unit_option = units
    from ... import units as units_mod

    wall_m = parse_option(wall, "length", "mm", "--wall", file)
    mass_kg = parse_option(mass, "mass", "g", "--mass", file)
    rho, material_label = density_of(material, density, file)
    if infill is not None and wall_m is None:
        raise InputError(file, "--infill", "needs --wall (the 3D-print model: walls at the surface, infill inside)")
    if infill is not None and not 0 <= infill <= 100:
        raise InputError(file, "--infill", f"must be a percentage from 0 to 100 (got {infill!r})")

    tris32, fmt, read_notes = mesh_read.read(path)
    declared = mesh_read.declared_unit(path) if unit_option is None else None
    warnings += read_notes
    if declared == "um":      # 3MF's micron: read in mm, the smallest unit shown
        tris32, declared = tris32 * np.float32(1e-3), "mm"
        warnings.append("the file's unit is micron: read in mm (÷ 1000)")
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

    # Flatness first: a plane has no thickness, whatever its edges.
    centre = 0.5 * (lo + hi)
    sample = tris32.reshape(-1, 3)[:: max(1, 3 * n // 200_000)].astype(np.float64) - centre
    spread = np.linalg.eigvalsh(np.cov(sample.T))
    if spread[-1] <= 0 or math.sqrt(max(spread[0], 0.0)) < 1e-6 * math.sqrt(spread[-1]):
        raise InputError(file, "", "the mesh is flat (all its points lie in one plane): it encloses no volume")

    closure = mesh_solid.closure(tris32)
    watertight, repaired = closure.closed, False
    if not closure.closed:
        fixed, now_closed, notes = mesh_solid.repair(tris32)
        what = "its triangles were not consistently wound" if closure.paired else \
            f"{closure.unmatched} edges had no partner"
        if now_closed:
            warnings.append(f"the mesh was not watertight ({what}): repaired by merging vertices and fixing the "
                            f"winding{'; ' + '; '.join(notes) if notes else ''}")
            tris32, repaired = fixed, True
            n = len(tris32)
        else:
            warnings.append(f"the mesh is open ({what}; repair could not close it): its volume is undefined")
    closed = watertight or repaired

    def build(tris32: np.ndarray, checked: bool) -> Rocket:
        """Everything from the volume integrals on; run again once if shells had to be turned outward."""
        mark = len(warnings)
        solid = mesh_solid.volume_integrals(tris32, centre) if closed else None
        extent_scale = float(np.max(hi - lo))
        if solid is not None:
            if abs(solid.size) < 1e-9 * extent_scale**3:
                raise InputError(file, "", "the mesh encloses no volume (a flat or zero-thickness surface)")
            if solid.size < 0:
                warnings.append("the mesh's normals point inwards (inside out): flipped, so the volume is positive")
                tris32 = np.ascontiguousarray(tris32[:, ::-1])
                solid = mesh_solid.Integrals(-solid.size, -solid.first, -solid.second, solid.origin)
        # How it is built: a print (--wall) or one declared solid material; otherwise the CG is an assumption.
        built = wall_m is not None or (solid is not None and bool(material_label))
        surface = None
        if solid is None or wall_m is not None or not built:
            surface = mesh_solid.surface_integrals(tris32, centre)
        shape_moments = solid if solid is not None else surface

        # --- orientation: the long axis, or the axis the mesh is a body of revolution about ---------------
        cov = shape_moments.central_second()
        values, vectors = np.linalg.eigh(cov)
        principal = vectors[:, -1]
        principal = principal * np.sign(principal[np.argmax(np.abs(principal))])
        centroid = shape_moments.first / shape_moments.size
        if axis is not None:
            e1 = np.eye(3)["xyz".index(axis)]
            tilt = math.degrees(math.acos(min(1.0, abs(float(principal @ e1)))))
            if tilt > 1.0:
                warnings.append(f"--axis {axis}: the mesh's principal axis is {tilt:.1f}° away from it; using {axis}")
        else:
            e1 = principal
            if values[-2] > 0 and values[-1] / values[-2] < SYMMETRY_CHECK:
                e1 = symmetry_axis(tris32, centre, vectors, centroid)
                e1 = e1 * np.sign(e1[np.argmax(np.abs(e1))])
                if abs(float(e1 @ principal)) < 0.9:
                    warnings.append("the mesh is not clearly longer than it is wide: its axis is taken as the one "
                                    "it is most nearly a body of revolution about, not its longest (give --axis)")
                elif values[-1] / values[-2] < 1.5:
                    warnings.append("the mesh is not clearly longer than it is wide: its long axis is uncertain "
                                    "(give --axis)")
        frame = Frame(basis(e1), -centroid @ basis(e1).T)      # file units until the units are known

        # --- the centre line, and which end is the nose (coarse sections) --------------------------------------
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
        env, outer = mesh_sections.radial_envelope(st, COARSE_BINS, hits=True)
        radius = mesh_recognise.body_radius(env)
        if radius.max() <= 0:
            raise InputError(file, "", "no body of revolution found along the long axis (is it a rocket?)")
        if closed and not checked:
            fixed = mesh_solid.turn_shells_outward(tris32, t[outer], cut[outer], warnings)
            if fixed is not None:
                turned = warnings.pop()
                del warnings[mark:]          # the second pass states its own assumptions
                warnings.append(turned)
                return build(fixed, checked=True)
        prot = mesh_protrusions.find_protrusions(st, env, radius)
        plates = [q for q in prot if mesh_fins.is_fin(q, float(radius.max()))]
        shape_notes = len(warnings)     # from here on, notes about the rocket's shape (nose end, profile, fins)
        flip = nose_at_plus(st, radius, plates, nose, warnings)
        cx, cy, cz = circle_centres(st, radius)
        if len(cx) >= 3:
            if axis is None:
                (by, ay), (bz, az) = np.polyfit(cx, cy, 1), np.polyfit(cx, cz, 1)
            else:
                by = bz = 0.0
                ay, az = float(np.median(cy)), float(np.median(cz))
            d = np.array([1.0, by, bz])
            r1 = basis(d / np.linalg.norm(d))
            frame = frame.then(r1, -np.array([0.0, ay, az]) @ r1.T)
            tilt = math.degrees(math.atan(math.hypot(by, bz)))
            if tilt > 0.5:
                warnings.append(f"the body's centre line is {tilt:.1f}° off the principal axis (asymmetric parts?): "
                                "the centre line is used")

        # --- units: declared by the file, given, or from the body's length and the fins' thickness ----------
        # The body is measured from the nose to the fins' aft end: a motor or plume sticking out of the tail
        # does not count.
        if plates:
            extent = (x_hi - min(q.x0 for q in plates)) if flip else (max(q.x1 for q in plates) - x_lo)
            piece = mesh_protrusions.segment_pieces(st, radius, prot, COARSE_BINS)
            thick = float(np.median([mesh_fins.fin_plate_measure(st, radius, piece, q, prot.index(q)).thickness
                                     for q in plates]))
        else:
            extent, thick = x_hi - x_lo, None
        units_from = len(warnings)
        unit, guessed = mesh_scale.choose_unit(extent, thick, unit_option, declared, warnings)
        units_notes = warnings[units_from:]
        scale = units_mod.LENGTH[unit]
        frame = Frame(frame.a * scale, frame.b * scale)
        if flip:
            frame = frame.then(np.diag([-1.0, 1.0, -1.0]), np.zeros(3))
        t = frame.apply(tris32, centre)
        x_tip = float(t[:, :, 0].min())
        t[:, :, 0] -= np.float32(x_tip)
        frame = frame.then(np.eye(3), np.array([-x_tip, 0.0, 0.0]))
        axis_vector = frame.a[0] / np.linalg.norm(frame.a[0])
        axis_label = axis_name(axis_vector)
        off_axis = math.degrees(math.acos(min(1.0, float(np.max(np.abs(axis_vector))))))
        if off_axis > 0.5:
            warnings.append(f"the rocket's axis is not along a coordinate axis ({off_axis:.1f}° from {axis_label[1]}): "
                            "measured along its own axis")

        # --- recognition -----------------------------------------------------------------------------------
        try:
            rec = mesh_recognise.recognise(t, warnings)
        except ValueError as exc:
            raise InputError(file, "", f"cannot recognise a rocket in the mesh: {exc}") from None
        length = rec.length
        kind = mesh_classify.classify(rec)
        if kind.what == mesh_classify.UNROUND:
            # No one axis: the nose end, profile, fins and protrusions found along it are noise, not parts; only
            # the mesh's own volume, mass and CG (and the units they are in) stay.
            del warnings[shape_notes:]
            warnings.extend(units_notes)
            rec = dataclasses.replace(rec, fins=(), lugs=(), fin_members=())
        if rec.fins and rec.fins[0].roll != 0.0:
            # Roll the frame so the first fin points along +y (roll 0), as in a design file: the roll
            # reference of a mesh is otherwise arbitrary.
            angle = rec.fins[0].roll
            c, s_ = math.cos(angle), math.sin(angle)
            turn = np.array([[1.0, 0.0, 0.0], [0.0, c, s_], [0.0, -s_, c]])
            frame = frame.then(turn, np.zeros(3))
            y, z = t[:, :, 1].copy(), t[:, :, 2]
            t[:, :, 1] = np.float32(c) * y + np.float32(s_) * z
            t[:, :, 2] = np.float32(-s_) * y + np.float32(c) * z
            rec = mesh_recognise.turned(rec, angle)

        # --- mass ------------------------------------------------------------------------------------------
        item, volume = mass_item(solid, surface, frame, scale, rho, material_label, wall_m, infill, mass_kg,
                                  rec, file, warnings)
        masses, motor, recovery, drogue = (item,), None, None, None
        if extras is not None:
            from ..design import load_extras
            more, motor, recovery, drogue = load_extras(extras, length)
            masses = masses + more

        mass_unit = {"mm": "g", "cm": "g", "m": "kg", "in": "oz", "ft": "oz"}[unit]   # ft: a 3MF's "foot"
        info = {"triangles": int(n), "watertight": bool(watertight), "repaired": repaired, "format": fmt,
                # The long axis as a file coordinate ("x", or "x~" when tilted), the end the nose is at, and
                # the exact direction from nose to tail in file coordinates.
                "units_assumed": unit, "units_inferred": unit_option is None and declared is None,
                "axis": axis_label[1] + ("~" if off_axis > 0.5 else ""), "nose": "-" if axis_label[0] == "+" else "+",
                "axis_vector": [float(v) for v in axis_vector],
                "volume": volume, "kind": kind.kind, "part": kind.what}
        if declared is not None:
            info["units_declared"] = declared
        rocket = Rocket(name=path.stem, body=rec.body, fins=rec.fins, masses=masses, motor=motor, recovery=recovery,
                        drogue=drogue, lugs=rec.lugs, source=file, length_unit=unit, mass_unit=mass_unit,
                        warnings=tuple(warnings),
                        incomplete=kind.reasons + (guessed if extras is not None or wall_m is not None else ()),
                        mesh=MeshData(triangles=t.astype(np.float32), recognition=rec, info=info))
        if built or kind.reasons:   # a part or an exploded view has no margin to question the CG of
            return rocket
        if solid is None:    # open: only the shell it is already spread as
            return construction.assume(rocket, item, (("spread as a thin shell", item),),
                                       "the mesh is open and --mass gives the mass, not where it is",
                                       "give --cg (measured) or --wall and --infill (a 3D print)")
        shell, _ = mass_item(solid, surface, frame, scale, rho, material_label, construction.NOMINAL_WALL, 0.0,
                              mass_kg, rec, file, [])
        why = ("--mass gives the mass, not where it is" if mass_kg is not None
               else "a mesh gives the shape, not how it is built")
        return construction.assume(rocket, item, (
            ("as a uniform solid" if mass_kg is not None else f"as solid {DEFAULT_MATERIAL.upper()}", item),
            (f"as a thin shell printed with a {construction.NOMINAL_WALL * 1000:g} mm wall and no infill", shell)), why)

    return build(tris32, checked=False)
