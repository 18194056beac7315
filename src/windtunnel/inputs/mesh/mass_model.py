"""A mesh's mass, CG and pitch inertia from its volume and surface integrals: as one solid material, as a 3D
print (walls at the surface, infill inside, fin plates corrected), as a thin shell (an open mesh), or scaled
to a measured ``--mass``."""
from __future__ import annotations

import math

import numpy as np

from ... import materials, units
from ...errors import InputError
from ...limits import RANGES, check_density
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


def mass_item(solid, surface, frame: Frame, scale: float, rho: float, material_label: str, wall_m, infill,
               mass_kg, rec, file: str, warnings: list[str], open_because: str = ""
               ) -> tuple[MassItem, float | None, str]:
    """The mesh's mass, CG and pitch inertia from its volume (and surface) integrals, in the rocket frame, its
    volume, and the method in a sentence or two (the report's method page); ``open_because``: why an open mesh was
    not closed as read (its triangles not consistently wound, …)."""
    label = material_label or DEFAULT_MATERIAL.upper()
    print_fill = None
    # All integrals stay in the file's units; only totals and the final moments are converted to SI.
    volume = solid.size * scale**3 if solid is not None else None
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
                                       "so its mass and CG are undefined; close it in CAD, or give --wall (thin-shell "
                                       "model) or --mass")
        dist = surface                                       # a shell: mass spread over the surface
        name = f"mesh shell ({label}, {wall_m * 1000:g} mm wall)" if wall_m else "mesh shell"
        warnings.append("open mesh: its mass is modelled as a thin shell on the surface")
        total = rho * surface.size * scale**2 * (wall_m or 1.0)      # without --wall, --mass sets it below
        method = ("The mesh is open, so it has no volume: its mass is spread over its surface as a thin shell, "
                  "from the surface integrals ∫dA, ∫r dA over its triangles"
                  + (f", {label} ({rho:g} kg/m³) × the area × the {wall_m * 1000:g} mm wall." if wall_m else "."))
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
        method = (f"{SOLID_METHOD} As a 3D print of {label} ({rho:g} kg/m³) whose {wall_m * 1000:g} mm walls "
                  "would fill the whole part: solid." if dist is solid else
                  f"{SOLID_METHOD} As a 3D print of {label} ({rho:g} kg/m³): walls of {wall_m * 1000:g} mm at the "
                  f"surface (the surface integrals × the wall, a thin-shell approximation) and {fill * 100:g} % infill "
                  "in the rest, ρ[(1 − f) w·dA + f·dV]; the fins found are corrected to plates printed solid where "
                  "thinner than two walls.")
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
    if print_fill is not None:
        total, cg, c = _print_fin_correction(rec.fins, rho, wall_m, print_fill, total, cg, c)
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
