"""A mesh's mass, CG and pitch inertia from its volume and surface integrals: as one solid material, as a 3D
print (walls at the surface as deep as the part is thick behind them, infill inside), as a thin shell (an open
mesh), or scaled to a measured ``--mass``."""
from __future__ import annotations

import math

from ... import materials, units
from ...errors import InputError
from ...limits import RANGES, check_density, light_density
from ...model import MassItem
from . import solid as mesh_solid
from .frame import Frame

DEFAULT_MATERIAL = "pla"
DEFAULT_INFILL = 20.0
SOLID_METHOD = ("The mesh's volume, CG and pitch inertia are the exact volume integrals of its closed surface "
                "(divergence theorem: a signed tetrahedron from a point to each triangle, Tonon 2004).")


def parse_option(value, kind: str, unit: str, option: str, file: str) -> float | None:
    if value is None:
        return None
    try:
        number = units.parse(value, kind, unit) if isinstance(value, str) else float(value) * units.KINDS[kind][unit]
    except units.UnitError as exc:
        raise InputError(file, option, str(exc)) from None
    if not math.isfinite(number) or number <= 0:
        raise InputError(file, option, f"must be > 0 (got {value!r})")
    return number


def density_of(material, density, file) -> tuple[float, str]:
    if material is not None and density is not None:
        raise InputError(file, "--density", "give either --material or --density, not both")
    if density is not None:     # kg/m³ bare, or with its unit ("1.24 g/cm3"), converted here at the edge
        rho = parse_option(density, "density", "kg/m3", "--density", file)
        if isinstance(density, str) and units.split(density, "")[1]:    # its unit given: no g/cm³ left bare
            RANGES["bulk_density"].check(rho, file, "--density")
        else:
            check_density(rho, file, "--density", "--density {}")
        return rho, f"{rho:g} kg/m³"
    if material is not None:
        try:
            return materials.density(material), material
        except KeyError:
            raise InputError(file, "--material", f"unknown material {material!r}{materials.unknown_hint(material)}; "
                                                 "or give --density") from None
    return materials.density(DEFAULT_MATERIAL), ""


def open_infill(wall_m, infill) -> float:
    """The infill (a fraction) a print of an open mesh has and its thin-shell mass leaves out: it has no volume."""
    return 0.0 if wall_m is None else (DEFAULT_INFILL if infill is None else infill) / 100.0


def build_words(material_label: str, rho: float, wall_m, infill, mass_kg) -> str:
    """The mesh's build as given (--material or --density, --wall, --infill, --mass), in the words page 1 and the
    sign-off name it by: the build alone can flip the verdict (solid PLA overstable, the print stable)."""
    label = material_label or DEFAULT_MATERIAL.upper()
    if wall_m is not None:
        fill = f"{infill:g} % infill" if infill is not None else f"{DEFAULT_INFILL:g} % infill (assumed)"
        built = f"a 3D print in {label}, {wall_m * 1000:g} mm walls, {fill}"
    else:
        built = f"solid {label}" + ("" if material_label else " (assumed)")
    if mass_kg is None:
        return built
    return f"weighed {mass_kg * 1000:g} g (--mass)" + (f", spread as {built}" if wall_m is not None else "")


def open_shell_note(wall_m, infill) -> str:
    """The open mesh's warning: a shell on the surface, and the print's infill it leaves out, said."""
    if not open_infill(wall_m, infill):
        return "open mesh: its mass is modelled as a thin shell on the surface" + (
            f" (the {wall_m * 1000:g} mm walls, --infill 0: printed hollow)" if wall_m else "")
    given = (f"the {infill:g} % infill" if infill is not None
             else f"the {DEFAULT_INFILL:g} % infill assumed (--infill not given)")
    return (f"open mesh: its mass is modelled as the {wall_m * 1000:g} mm walls on its surface alone: {given} is not "
            "counted, as an open mesh has no volume to fill, so the mass is short by it and the CG is the walls'")


# A rolled-card or wound-phenolic tube's wall, about (Estes BT-20 0.4 mm to a 98 mm phenolic's 1.6 mm): what a
# sheet material's walls weigh beside the solid block a mesh drawn solid makes of it.
SHEET_WALL = 1.0e-3
SHEET_SOLID = 2.0   # a solid weighing over this many times its walls: drawn solid, not as the walls of a tube


def sheet_note(material: str, solid_mass: float, wall_mass: float) -> str | None:
    """The warning for a sheet or tube material (materials.SHEETS) weighing a mesh drawn solid as a solid block of
    it: its mass against what ``SHEET_WALL`` walls of it weigh (``wall_mass``, kg); None where the mesh is drawn as
    thin walls (its solid no more than ``SHEET_SOLID`` times those walls) or the material is no sheet."""
    if not materials.sheet(material) or solid_mass <= SHEET_SOLID * wall_mass:
        return None
    wall = f"{SHEET_WALL * 1000:g} mm"
    return (f"--material {material}: {materials.known(material)} is sheet or tube stock, but the mesh is drawn "
            f"solid, so it is weighed as a solid block of it ({solid_mass * 1000:.4g} g); walls of {wall} of it "
            f"would weigh {wall_mass * 1000:.3g} g: give --wall \"{wall}\" --infill 0 (its walls' own thickness), or --mass "
            "(weighed)")


SOLID_LISTED = 4    # shells printing solid named in the note at most (the rest counted)


def _print_note(w, wall_m: float, fill: float, frame: Frame, scale: float) -> str:
    """The 3D-print warning: the walls' model, and which shells print solid (thinner than two walls)."""
    two = f"{2 * wall_m * 1000:g} mm"
    note = (f"3D print: walls of {wall_m * 1000:g} mm behind the surface (area × wall, centred half a wall in, "
            "less the overlap where it curves), "
            f"each no deeper than half the part is thick behind it, and {fill * 100:g} % infill in the rest")
    if not w.solid:
        return note + (f"; {w.thin_share:.0%} of the surface is thinner than two walls ({two}) and prints solid there"
                       if w.thin_share >= 0.005 else f"; no part is thinner than two walls ({two})")
    spans = []
    for points, depth, share in sorted(w.solid, key=lambda s: float(frame.point(s[0])[:, 0].min())):
        x = frame.point(points)[:, 0] * 1000
        spans.append(f"{x.min():.0f}–{x.max():.0f} mm{' from the nose tip' if not spans else ''} "
                     f"({depth * scale * 1000:.2g} mm thick" + ("" if share > 0.95 else f" over {share:.0%} of it")
                     + ")")
    listed = spans[:SOLID_LISTED] + ([f"{len(spans) - SOLID_LISTED} more"] if len(spans) > SOLID_LISTED else [])
    said = listed[0] if len(listed) == 1 else ", ".join(listed[:-1]) + " and " + listed[-1]
    return note + f"; printed solid, being thinner than two walls ({two}): the part{'s' * (len(spans) > 1)} at {said}"


def mass_item(solid, surface, frame: Frame, scale: float, rho: float, material_label: str, wall_m, infill,
               mass_kg, rec, file: str, warnings: list[str], open_because: str = "", walls=None
               ) -> tuple[MassItem, float | None, str]:
    """The mesh's mass, CG and pitch inertia from its volume (and surface) integrals, in the rocket frame, its
    volume, and the method in a sentence or two (the report's method page); ``open_because``: why an open mesh was
    not closed as read (its triangles not consistently wound, …); ``walls``: a closed mesh's print walls of a
    thickness in the file's units (``thickness.walls``)."""
    label = material_label or DEFAULT_MATERIAL.upper()
    # All integrals stay in the file's units; only totals and the final moments are converted to SI.
    volume = solid.size * scale**3 if solid is not None else None
    light = light_density(rho, "--density {}") if mass_kg is None else None
    if light:   # (lb/ft³ typed bare: a part lighter than any foam)
        warnings.append(f"--density: {light}")
    if wall_m is not None and not material_label and mass_kg is None:   # as the infill is, when not given
        warnings.append(f"3D print: --material not given, assumed {label} ({rho:g} kg/m³)")
    if solid is None:
        if wall_m is None and mass_kg is None and any(f.thickness == 0.0 for f in rec.fins):
            # the fins were measured from their single surfaces (fins.fin_planform): the lift is known
            raise InputError(file, "--material" if material_label else "", (
                "the fins are single surfaces with no thickness (a Blender plane?), so the mesh is open and a "
                "material cannot weigh it; give --mass (the rocket weighed), or give the fins their thickness in "
                "CAD (Blender: a Solidify modifier, applied) and export again"))
        if wall_m is None and mass_kg is None:
            why = f": {open_because}" if open_because else ""
            raise InputError(file, "", f"the mesh is open (not watertight, even after repair{why}): its volume and "
                                       "so its mass and CG are undefined; close it in CAD, or give --wall with "
                                       "--infill 0 (a shell printed hollow) or --mass")
        dist = surface                                       # a shell: mass spread over the surface
        name = f"mesh shell ({label}, {wall_m * 1000:g} mm wall)" if wall_m else "mesh shell"
        warnings.append(open_shell_note(wall_m, infill))
        total = rho * surface.size * scale**2 * (wall_m or 1.0)      # without --wall, --mass sets it below
        method = ("The mesh is open, so it has no volume: its mass is spread over its surface as a thin shell, "
                  "from the surface integrals ∫dA, ∫r dA over its triangles"
                  + (f", {label} ({rho:g} kg/m³) × the area × the {wall_m * 1000:g} mm wall." if wall_m else "."))
    elif wall_m is not None:
        fill = (DEFAULT_INFILL if infill is None else infill) / 100.0
        if infill is None:
            warnings.append(f"3D print: --infill not given, assumed {DEFAULT_INFILL:g} %")
        held = walls(wall_m / scale)
        # Walls at the surface, each no deeper than half the part is thick behind it (thickness.py), infill in
        # the rest: ρ[(1 − f)·∫min(w, d/2) dA + f·V]; a part thinner than two walls prints solid.
        shell = held.held.scaled(1.0 - fill)
        dist = mesh_solid.Integrals(shell.size + fill * solid.size, shell.first + fill * solid.first,
                                    shell.second + fill * solid.second, solid.origin)
        warnings.append(_print_note(held, wall_m, fill, frame, scale))
        name = f"mesh print ({label} {wall_m * 1000:g} mm {fill * 100:g}%)"
        total = rho * dist.size * scale**3
        method = (f"{SOLID_METHOD} As a 3D print of {label} ({rho:g} kg/m³): walls of {wall_m * 1000:g} mm at the "
                  "surface (the surface integrals × the wall, each slab's mass half its depth in, less the slabs' "
                  "overlap at the edges between faces: the inner offset's to the wall squared), each no deeper than "
                  "half the part is thick behind it (the run of solid along rays on three axes, times the cosine of "
                  f"the normal), and {fill * 100:g} % infill in the rest, ρ[(1 − f)·∫min(w, d/2) dA + f·V]: where "
                  "the part is thinner than two walls it prints solid.")
    else:
        dist = solid
        name = f"mesh (solid {label})"
        total = rho * solid.size * scale**3
        method = (f"{SOLID_METHOD} Its mass is that volume × the density of {label} ({rho:g} kg/m³), one solid "
                  "material throughout" + (" (assumed: none was given)." if not material_label and mass_kg is None
                                           else "."))
        if not material_label and mass_kg is None:
            warnings.append(f"no --material, --density or --mass: the mesh weighs {total * 1000:.4g} g as solid "
                            f"{label} ({rho:g} kg/m³), which sets the motor's share of the weight and the flight; "
                            "give --mass (weighed), or --wall and --infill for a 3D print")
    cg = frame.point(dist.first / dist.size)
    c = frame.a @ (dist.central_second() / dist.size) @ frame.a.T * total   # frame.a carries the scale
    if mass_kg is not None:
        name = f"mesh (measured {mass_kg * 1000:g} g" + (", print distribution)" if wall_m else ")")
        if wall_m is None and solid is not None:
            warnings.append("--mass: the measured mass is spread as a uniform solid, for its pitch inertia, and "
                            "for its CG unless --cg gives the balance point measured")
        c = c * (mass_kg / total)
        total = mass_kg
        uniform = solid is not None and wall_m is None   # no density in it: the volume's shape alone
        method = ((SOLID_METHOD if uniform else method) + f" Its mass is the {mass_kg * 1000:g} g measured (--mass), "
                  + ("spread as a uniform solid, for its pitch inertia and, unless --cg gives the balance point "
                     "measured, its CG." if uniform else "spread as that model spreads it (its CG and pitch inertia)."))
    # as Rocket.mass_assumed: neither weighed nor built of a material given (--density's label is its material)
    origin = "weighed" if mass_kg is not None else "computed" if material_label or wall_m is not None else "assumed"
    inertia = float(c[0, 0] + 0.5 * (c[1, 1] + c[2, 2]))   # pitch: mean of the two transverse axes
    d = 2 * max(s.r_fore for s in rec.body) if rec.body else 0.0
    offset = math.hypot(cg[1], cg[2])
    if d > 0 and offset > 0.01 * d:
        warnings.append(f"the mesh's CG is {offset * 1000:.1f} mm off the axis (asymmetric parts, such as a "
                        "launch lug): the axial CG is used")
    return MassItem(name=name, mass=float(total), x=float(cg[0]), inertia=inertia, origin=origin), volume, method
