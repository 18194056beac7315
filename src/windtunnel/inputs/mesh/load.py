"""A CAD mesh (STL, 3MF, or OBJ/PLY through trimesh) → the same ``Rocket`` a design file gives.

Steps, each assumption recorded in ``rocket.warnings``: read the triangles; check they are finite and the
surface closed (repair otherwise); exact volume integrals (divergence theorem); the axis from the principal
axes, or where they are close the one the mesh is round about (or ``--axis``), refined to the body's own
centre line; the nose away from the fins or at the tapered end (or ``--nose``); the units the file declares,
or from the body's length and fin thickness (or ``--units``); then the recognition of the body profile and
the fins (``recognise``) for the Barrowman CP, what the mesh is (``classify``: a whole rocket, a part, an
exploded view; ``Rocket.incomplete`` for the last two), and one ``MassItem`` for the mesh's mass.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ... import limits, materials, units
from ...errors import InputError
from ...model import MassItem, Rocket
from . import classify as mesh_classify, construction, fins as mesh_fins, protrusions as mesh_protrusions
from . import read as mesh_read, recognise as mesh_recognise, sections as mesh_sections, solid as mesh_solid

DEFAULT_MATERIAL = "pla"
DEFAULT_INFILL = 20.0
# A model rocket is about 0.05–3 m long: the length in the file's units says which unit it was drawn in.
# 50–120 could be a mini rocket in mm or a big one in inches: mm, the CAD default, wins (and it is said).
# Centimetres are taken only where a length reads as both and the fins are implausibly thin in mm.
UNIT_BANDS = (("mm", 50.0, 3000.0), ("in", 4.0, 50.0), ("cm", 5.0, 300.0), ("m", 0.05, 3.0))
SYMMETRY_CHECK = 4.0    # principal moments closer than this: check which axis the mesh is round about
COARSE_STATIONS, COARSE_BINS = 48, 360


@dataclass
class MeshData:
    """What the analyses need from the source mesh (``Rocket.mesh``): sections for the true side outline."""
    triangles: np.ndarray                     # (n, 3, 3) float32, rocket frame, m
    recognition: mesh_recognise.Recognition
    info: dict = field(default_factory=dict)  # the ``mesh`` key of --json


def _axis_name(v: np.ndarray) -> str:
    i = int(np.argmax(np.abs(v)))
    return ("+" if v[i] > 0 else "-") + "xyz"[i]


def _basis(e1: np.ndarray) -> np.ndarray:
    """Rows e1, e2, e3 of a right-handed orthonormal frame with e1 given."""
    e1 = e1 / np.linalg.norm(e1)
    helper = np.eye(3)[int(np.argmin(np.abs(e1)))]
    e2 = helper - (helper @ e1) * e1
    e2 /= np.linalg.norm(e2)
    return np.stack([e1, e2, np.cross(e1, e2)])


def infer_units(extent: float, fin_thickness: float | None = None) -> tuple[str, str]:
    """(unit, how it was decided) from the body's length (and, where lengths allow two readings, the fins'
    thickness) in file units."""
    fitting = [unit for unit, lo, hi in UNIT_BANDS if lo <= extent <= hi]
    if fitting:
        candidates = fitting
        if fin_thickness is not None and fin_thickness > 0:
            plausible = limits.RANGES["fin_thickness"]
            buildable = [u for u in fitting if plausible.low <= fin_thickness * units.LENGTH[u] <= plausible.high]
            if buildable and buildable[0] != fitting[0]:
                return buildable[0], "fin thickness"
            candidates = buildable or fitting
        if len(candidates) > 1 and "mm" not in candidates:
            return fitting[0], "ambiguous"    # inches or centimetres (2.54×): the mesh does not say which
        return fitting[0], "in range"
    # Outside every band: the unit that makes it closest to a 0.1–3 m rocket (in log length).
    def distance(band):
        unit, lo, hi = band
        return min(abs(math.log(extent / lo)), abs(math.log(extent / hi)))
    return min(UNIT_BANDS, key=distance)[0], "out of range"


def _circle_centres(st: mesh_sections.Stations, radius: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Least-squares circle (Kåsa) through the body's section points at each station: (x, cy, cz) where good."""
    pts = np.concatenate([st.a, st.b])
    k = np.concatenate([st.station, st.station])
    rho = np.hypot(pts[:, 0], pts[:, 1])
    near = np.abs(rho - radius[k]) < 0.03 * np.maximum(radius[k], 1e-12)
    pts, k = pts[near], k[near]
    y, z = pts[:, 0], pts[:, 1]
    w = y * y + z * z
    n = len(st.x)

    def s(v):
        return np.bincount(k, weights=v, minlength=n)
    m = np.stack([np.stack([4 * s(y * y), 4 * s(y * z), 2 * s(y)], -1),
                  np.stack([4 * s(y * z), 4 * s(z * z), 2 * s(z)], -1),
                  np.stack([2 * s(y), 2 * s(z), s(np.ones_like(y))], -1)], -2)
    rhs = np.stack([2 * s(y * w), 2 * s(z * w), s(w)], -1)
    count = np.bincount(k, minlength=n)
    good = (count >= 8) & (radius > 0.3 * radius.max())
    good &= np.abs(np.linalg.det(np.where(good[:, None, None], m, np.eye(3)))) > 0
    sol = np.linalg.solve(np.where(good[:, None, None], m, np.eye(3)[None]),
                          np.where(good[:, None], rhs, 0.0)[..., None])[..., 0]
    return st.x[good], sol[good, 0], sol[good, 1]


class _Frame:
    """The affine map from the file's (centred) coordinates to the rocket frame: X = P Aᵀ + b."""

    def __init__(self, a: np.ndarray, b: np.ndarray):
        self.a, self.b = a, b

    def then(self, a: np.ndarray, b: np.ndarray) -> "_Frame":
        return _Frame(a @ self.a, self.b @ a.T + b)

    def apply(self, tris32: np.ndarray, centre: np.ndarray) -> np.ndarray:
        """The file's float32 triangles (uncentred) in the rocket frame, float32 (one matrix product)."""
        a = self.a.astype(np.float32)
        b = (self.b - centre @ self.a.T).astype(np.float32)
        v = tris32.reshape(-1, 3)
        out = np.empty_like(v)
        # Column by column, not a BLAS product: with busy cores threaded BLAS on (N, 3) stalls badly.
        for i in range(3):
            col = out[:, i]
            np.multiply(v[:, 0], a[i, 0], out=col)
            col += v[:, 1] * a[i, 1]
            col += v[:, 2] * a[i, 2]
            col += b[i]
        return out.reshape(tris32.shape)

    def axial(self, tris32: np.ndarray, centre: np.ndarray) -> np.ndarray:
        """Only the rocket-frame x of every corner, (n, 3) float32."""
        a = self.a[0].astype(np.float32)
        b = np.float32(self.b[0] - centre @ self.a[0])
        out = tris32[:, :, 0] * a[0]
        out += tris32[:, :, 1] * a[1]
        out += tris32[:, :, 2] * a[2]
        out += b
        return out

    def point(self, p: np.ndarray) -> np.ndarray:
        """A point given in the centred file coordinates, in the rocket frame (float64)."""
        return p @ self.a.T + self.b


def _parse(value, kind: str, unit: str, option: str, file: str) -> float | None:
    if value is None:
        return None
    try:
        number = units.parse(value, kind, unit) if isinstance(value, str) else float(value) * units.KINDS[kind][unit]
    except units.UnitError as exc:
        raise InputError(file, option, str(exc)) from None
    if not math.isfinite(number) or number <= 0:
        raise InputError(file, option, f"must be > 0 (got {value!r})")
    return number


def _density(material, density, file) -> tuple[float, str]:
    if material is not None and density is not None:
        raise InputError(file, "--density", "give either --material or --density, not both")
    if density is not None:
        if not math.isfinite(float(density)) or float(density) <= 0:
            raise InputError(file, "--density", f"must be > 0 kg/m³ (got {density!r})")
        return float(density), f"{float(density):g} kg/m³"
    if material is not None:
        try:
            return materials.density(material), material
        except KeyError:
            import difflib
            near = difflib.get_close_matches(material.lower(), sorted(materials.DENSITY), n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise InputError(file, "--material", f"unknown material {material!r}{hint}; or give --density") from None
    return materials.density(DEFAULT_MATERIAL), ""


def load(path: str | Path, units: str | None = None, axis: str | None = None, nose: str | None = None,
         material: str | None = None, density: float | None = None, wall=None, infill: float | None = None,
         mass=None, extras=None) -> Rocket:
    path = Path(path)
    file = str(path)
    warnings: list[str] = []
    unit_option = units
    from ... import units as units_mod

    wall_m = _parse(wall, "length", "mm", "--wall", file)
    mass_kg = _parse(mass, "mass", "g", "--mass", file)
    rho, material_label = _density(material, density, file)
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
                e1 = _symmetry_axis(tris32, centre, vectors, centroid)
                e1 = e1 * np.sign(e1[np.argmax(np.abs(e1))])
                if abs(float(e1 @ principal)) < 0.9:
                    warnings.append("the mesh is not clearly longer than it is wide: its axis is taken as the one "
                                    "it is most nearly a body of revolution about, not its longest (give --axis)")
                elif values[-1] / values[-2] < 1.5:
                    warnings.append("the mesh is not clearly longer than it is wide: its long axis is uncertain "
                                    "(give --axis)")
        frame = _Frame(_basis(e1), -centroid @ _basis(e1).T)      # file units until the units are known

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
            fixed = _turn_shells_outward(tris32, t[outer], cut[outer], warnings)
            if fixed is not None:
                turned = warnings.pop()
                del warnings[mark:]          # the second pass states its own assumptions
                warnings.append(turned)
                return build(fixed, checked=True)
        prot = mesh_protrusions.find_protrusions(st, env, radius)
        plates = [q for q in prot if mesh_fins.is_fin(q, float(radius.max()))]
        shape_notes = len(warnings)     # from here on, notes about the rocket's shape (nose end, profile, fins)
        flip = _nose_at_plus(st, radius, plates, nose, warnings)
        cx, cy, cz = _circle_centres(st, radius)
        if len(cx) >= 3:
            if axis is None:
                (by, ay), (bz, az) = np.polyfit(cx, cy, 1), np.polyfit(cx, cz, 1)
            else:
                by = bz = 0.0
                ay, az = float(np.median(cy)), float(np.median(cz))
            d = np.array([1.0, by, bz])
            r1 = _basis(d / np.linalg.norm(d))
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
        units_from, guessed = len(warnings), ()
        if unit_option is not None:
            unit = unit_option
            implied = extent * units_mod.LENGTH[unit]
            sized, how = infer_units(extent, thick)
            if not 0.05 <= implied <= 5.0:
                warnings.append(f"with --units {unit} the rocket is {implied:.3g} m long: check the units")
            elif sized != unit and how in ("in range", "fin thickness"):   # its size says another unit clearly
                warnings.append(f"with --units {unit} the rocket is {implied:.3g} m long, but its size reads as "
                                f"{sized} ({extent * units_mod.LENGTH[sized]:.3g} m): check the units")
        elif declared is not None:
            unit = declared
            warnings.append(f"units: {unit}, as the file declares")
        else:
            unit, how = infer_units(extent, thick)
            note = (f"units: assumed {unit} (the body is {extent:.4g} units long, {extent * units_mod.LENGTH[unit]:.3g} m "
                    f"in {unit}); give --units if that is wrong")
            if how == "out of range":
                note += " — no unit gives a model rocket's usual 0.05–3 m length"
            elif how == "fin thickness":
                note += (f"; {unit}, not the usual mm, because the fins would be {thick * 1000 * units_mod.LENGTH['mm']:.2g}"
                         f" mm thick in mm but are {thick * units_mod.LENGTH[unit] * 1000:.2g} mm in {unit}")
            others = [f"{u}: {extent * units_mod.LENGTH[u]:.3g} m" for u in ("mm", "cm", "m", "in")
                      if u != unit and 0.05 <= extent * units_mod.LENGTH[u] <= 3.0]
            if others:
                note += f" (other readings: {', '.join(others)})"
            if how == "ambiguous":
                note += "; a guess: neither the length nor the fins tell these readings apart"
                guessed = (f"the units are a guess (the mesh is {extent:.4g} units long, read as {unit}; "
                           f"{', '.join(others)} fit as well), and what is given in real units (--with, --wall) "
                           "weighs against it differently in each: give --units",)
            warnings.append(note)
        units_notes = warnings[units_from:]
        scale = units_mod.LENGTH[unit]
        frame = _Frame(frame.a * scale, frame.b * scale)
        if flip:
            frame = frame.then(np.diag([-1.0, 1.0, -1.0]), np.zeros(3))
        t = frame.apply(tris32, centre)
        x_tip = float(t[:, :, 0].min())
        t[:, :, 0] -= np.float32(x_tip)
        frame = frame.then(np.eye(3), np.array([-x_tip, 0.0, 0.0]))
        axis_vector = frame.a[0] / np.linalg.norm(frame.a[0])
        axis_label = _axis_name(axis_vector)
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
        item, volume = _mass_item(solid, surface, frame, scale, rho, material_label, wall_m, infill, mass_kg,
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
        shell, _ = _mass_item(solid, surface, frame, scale, rho, material_label, construction.NOMINAL_WALL, 0.0,
                              mass_kg, rec, file, [])
        why = ("--mass gives the mass, not where it is" if mass_kg is not None
               else "a mesh gives the shape, not how it is built")
        return construction.assume(rocket, item, (
            ("as a uniform solid" if mass_kg is not None else f"as solid {DEFAULT_MATERIAL.upper()}", item),
            (f"as a thin shell printed with a {construction.NOMINAL_WALL * 1000:g} mm wall and no infill", shell)), why)

    return build(tris32, checked=False)


def _turn_shells_outward(tris32: np.ndarray, tri: np.ndarray, outer: np.ndarray,
                         warnings: list[str]) -> np.ndarray | None:
    """Shells on the outer envelope whose normals point inwards (a separately exported fin written inside
    out, say) are flipped; inward-facing shells not on the envelope are cavities and stay. None: all fine.

    Only when the cheap test fails (envelope triangles facing inwards) are the shells found (trimesh).
    """
    tri = tri.astype(np.float64)     # the envelope's triangles in the rocket frame; ``outer``: their indices
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    centre = tri.mean(axis=1)
    radial = normal[:, 1] * centre[:, 1] + normal[:, 2] * centre[:, 2]
    size = np.linalg.norm(normal[:, 1:], axis=1) * np.hypot(centre[:, 1], centre[:, 2])
    informative = size > 0.3 * np.linalg.norm(normal, axis=1) * np.hypot(centre[:, 1], centre[:, 2])
    inward = informative & (radial < 0)
    # Along a ray from the axis the last crossing leaves the solid, so an outward surface faces the ray there:
    # even a few clear exceptions (a small fin's tip face) mean a shell inside out.
    if np.count_nonzero(inward) < 3:
        return None
    import trimesh

    vertices = tris32.reshape(-1, 3).astype(np.float64)
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.arange(len(vertices)).reshape(-1, 3), process=True)
    labels = trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))
    if len(mesh.faces) != len(tris32):
        return None  # trimesh dropped faces: labels would not line up; keep the mesh as it is
    corners = mesh.triangles - vertices.mean(axis=0)
    six_v = np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2]))
    volume = np.bincount(labels, weights=six_v)
    on_envelope = np.bincount(labels[outer[inward]], minlength=len(volume)) > 0
    turn = on_envelope & (volume < 0)
    if not turn.any():
        return None
    cavities = int(np.count_nonzero(~on_envelope & (volume < 0)))
    warnings.append(f"{int(turn.sum())} of {len(volume)} shells had inward normals on the outside of the rocket: "
                    "turned outward" + (f"; {cavities} inward shell(s) inside others kept as cavities"
                                        if cavities else ""))
    out = tris32.copy()
    flip = turn[labels]
    out[flip] = out[flip][:, ::-1]
    return out


def _nose_at_plus(st, radius, plates, nose: str | None, warnings: list[str]) -> bool:
    """True if the nose is at the + end of the provisional x axis (then the frame is turned round)."""
    if nose is not None:
        return nose == "+"
    mid = 0.5 * (st.x[0] + st.x[-1])
    if plates:
        weight = np.array([q.height * (q.x1 - q.x0) for q in plates])
        centre = float(np.average([0.5 * (q.x0 + q.x1) for q in plates], weights=weight))
        return centre < mid
    k = max(2, len(radius) // 8)
    fore, aft = float(np.mean(radius[:k])), float(np.mean(radius[-k:]))
    warnings.append("no fins found: the nose is taken to be the narrower end (give --nose if it is not)")
    return aft < fore


def _symmetry_axis(tris32: np.ndarray, centre: np.ndarray, vectors: np.ndarray, centroid: np.ndarray) -> np.ndarray:
    """Of the principal axes, the one the mesh is most nearly a body of revolution about: its cross-sections
    across that axis, a least-squares circle (Kåsa 1976) through each, and the median relative misfit of the
    section points. A section whose points do not go round their circle (a flat side) counts as a misfit."""
    sub = tris32[:: max(1, len(tris32) // 100_000)]
    best, best_score = vectors[:, -1], math.inf
    for i in range(3):
        b = _basis(vectors[:, i])
        t = _Frame(b, -centroid @ b.T).apply(sub, centre)
        x_lo, x_hi = float(t[:, :, 0].min()), float(t[:, :, 0].max())
        st = mesh_sections.stations(t, mesh_recognise.station_grid(x_lo, x_hi, 24))
        pts = np.concatenate([st.a, st.b]).astype(np.float64)
        k = np.concatenate([st.station, st.station])
        misfit = []
        for kk in range(24):
            yy, zz = pts[k == kk, 0], pts[k == kk, 1]
            if len(yy) < 8:
                continue
            a = np.column_stack([yy, zz, np.ones_like(yy)])
            sol, *_ = np.linalg.lstsq(a, yy * yy + zz * zz, rcond=None)
            cy, cz = sol[0] / 2, sol[1] / 2
            rr = math.sqrt(max(sol[2] + cy * cy + cz * cz, 0.0))
            sectors = np.unique(np.floor((np.arctan2(zz - cz, yy - cy) + math.pi) / (math.pi / 4)))
            if rr <= 0 or len(sectors) < 7:
                misfit.append(1.0)
                continue
            misfit.append(float(np.median(np.abs(np.hypot(yy - cy, zz - cz) - rr))) / rr)
        score = float(np.median(misfit)) if misfit else math.inf
        if score < best_score:
            best, best_score = vectors[:, i], score
    return best


def _print_fin_correction(fins, rho: float, wall: float, fill: float, total: float, cg: np.ndarray,
                          c: np.ndarray):
    """The thin-shell print model counts a fin plate as two faces of wall plus infill; a plate thinner than
    two walls prints solid. Each fin's difference (true − counted volume) is added as a point mass at its
    planform centroid: (total, cg, covariance ∫(r − cg)(r − cg)ᵀ dm) in the rocket frame."""
    from ... import geometry

    masses, points = [], []
    for f in fins:
        area, cx, cy, _, _ = geometry.polygon_moments(f.points)
        t = f.thickness
        counted = area * ((1.0 - fill) * 2.0 * wall + fill * t)
        true = area * t if t <= 2.0 * wall else area * (2.0 * wall + fill * (t - 2.0 * wall))
        for psi in f.fin_angles():
            masses.append(rho * (true - counted))
            radial = f.body_radius + cy
            points.append([f.x_root_le + cx, radial * math.cos(psi), radial * math.sin(psi)])
    if not masses:
        return total, cg, c
    m, p = np.array(masses), np.array(points)
    new_total = total + float(m.sum())
    new_cg = (total * cg + (m[:, None] * p).sum(axis=0)) / new_total
    d = cg - new_cg
    e = p - new_cg
    new_c = c + total * np.outer(d, d) + (m[:, None, None] * e[:, :, None] * e[:, None, :]).sum(axis=0)
    return new_total, new_cg, new_c


def _mass_item(solid, surface, frame: _Frame, scale: float, rho: float, material_label: str, wall_m, infill,
               mass_kg, rec, file: str, warnings: list[str]) -> tuple[MassItem, float | None]:
    """The mesh's mass, CG and pitch inertia from its volume (and surface) integrals, in the rocket frame."""
    label = material_label or DEFAULT_MATERIAL.upper()
    print_fill = None
    # All integrals stay in the file's units; only totals and the final moments are converted to SI.
    volume = solid.size * scale**3 if solid is not None else None
    if solid is None:
        if wall_m is None and mass_kg is None:
            raise InputError(file, "", "the mesh is open (not watertight, even after repair): its volume and so "
                                       "its mass and CG are undefined; close it in CAD, or give --wall (thin-shell "
                                       "model) or --mass")
        dist = surface                                       # a shell: mass spread over the surface
        name = f"mesh shell ({label}, {wall_m * 1000:g} mm wall)" if wall_m else "mesh shell"
        warnings.append("open mesh: its mass is modelled as a thin shell on the surface")
        total = rho * surface.size * scale**2 * (wall_m or 1.0)      # without --wall, --mass sets it below
    elif wall_m is not None:
        fill = (DEFAULT_INFILL if infill is None else infill) / 100.0
        if infill is None:
            warnings.append(f"3D print: --infill not given, assumed {DEFAULT_INFILL:g} %")
        wall_file = wall_m / scale
        if surface.size * wall_file >= solid.size:
            warnings.append("3D print: the walls would fill the whole part: treated as solid")
            dist = solid
        else:
            # Walls at the surface (thin shell: area × wall), infill in the rest: ρ[(1 − f) w·dA + f·dV].
            shell = surface.scaled(wall_file * (1.0 - fill))
            dist = mesh_solid.Integrals(shell.size + fill * solid.size, shell.first + fill * solid.first,
                                        shell.second + fill * solid.second, solid.origin)
            warnings.append("3D print: walls counted as area × wall thickness (thin-shell approximation); "
                            "the recognised fins are corrected to plates printed solid where thinner than two walls")
            print_fill = fill
        name = f"mesh print ({label} {wall_m * 1000:g} mm {fill * 100:g}%)"
        total = rho * dist.size * scale**3
    else:
        dist = solid
        name = f"mesh (solid {label})"
        total = rho * solid.size * scale**3
        if not material_label and mass_kg is None:
            warnings.append(f"no --material, --density or --mass: the mesh weighs {total * 1000:.4g} g as solid "
                            f"{label} ({rho:g} kg/m³), which sets the motor's share of the weight and the flight; "
                            "give --mass (weighed), or --wall and --infill for a 3D print")
    cg = frame.point(dist.first / dist.size)
    c = frame.a @ (dist.central_second() / dist.size) @ frame.a.T * total   # frame.a carries the scale
    if print_fill is not None:
        total, cg, c = _print_fin_correction(rec.fins, rho, wall_m, print_fill, total, cg, c)
    if mass_kg is not None:
        name = f"mesh (measured {mass_kg * 1000:g} g" + (", print distribution)" if wall_m else ")")
        if wall_m is None and solid is not None:
            warnings.append("--mass: the measured mass is spread as a uniform solid (give --cg for a measured "
                            "balance point)")
        c = c * (mass_kg / total)
        total = mass_kg
    inertia = float(c[0, 0] + 0.5 * (c[1, 1] + c[2, 2]))   # pitch: mean of the two transverse axes
    d = 2 * max(s.r_fore for s in rec.body) if rec.body else 0.0
    offset = math.hypot(cg[1], cg[2])
    if d > 0 and offset > 0.01 * d:
        warnings.append(f"the mesh's CG is {offset * 1000:.1f} mm off the axis (asymmetric parts, such as a "
                        "launch lug): the axial CG is used")
    return MassItem(name=name, mass=float(total), x=float(cg[0]), inertia=inertia), volume
