"""Page 4 of the report: the formulas and their sources, the conditions, the inputs, warnings and limits."""
from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

from .. import units
from ..aero.lateral import turns_with_roll
from ..analysis import Analysis
from .report_alpha import alpha_grid_text
from .report_components import mass_sources, material_densities
from .report_layout import MONO, Pages
from .report_text import area_text, length_text, mass_text

if TYPE_CHECKING:
    from .report import Context


BURN = ("The propellant burns with the impulse delivered, the motor's CG at mid-length (RASP .eng), or as a .rse file "
        "tabulates.")
FORMULAS = [
    ("Mass and CG",
     "Each part's mass is its density times its exact volume (shells: outer minus inner solid of revolution; "
     "fins: flat plates); measured masses and CGs replace computed ones. CG = Σ mᵢxᵢ / Σ mᵢ. " + BURN),
    ("Body lift at small α",
     "Any body of revolution: CNα = 2 (A₁ − A₀) / A_ref, acting at X = (l·A₁ − V) / (A₁ − A₀) from its fore end "
     "(Barrowman 1967, eqs. 3-64 and 3-67); a cylinder adds nothing, a boattail has negative CNα."),
    ("Fin lift and the whole rocket's CP",
     "One fin: CNα₁ = 2π s²/A_ref / (1 + √(1 + (β s² / (A cos Γc))²)), β = √(1 − M²) (Diederich's form as in "
     "Barrowman 1967 eq. 3-5 and the OpenRocket technical documentation eq. 3.47) to Mach 0.9; from Mach 1.5 "
     "Barrowman's supersonic strip theory, both faces: CNα₁ = 4 (A_fin − ½ A_cone) / (A_ref √(M² − 1)), Busemann's "
     "first-order pressure on each face (Barrowman 1967 eq. 3-26) and half load aft of the fin tip's Mach line; "
     "a quartic matching both in value and slope between (OpenRocket §3.2.2). N ≥ 3 evenly spaced fins: "
     "N/2 single fins; 1 or 2 fins, or fins unevenly spaced: Σ sin²φᵢ over their angles φᵢ from the pitch "
     "plane, at the worst roll angle. Fin–body interference K = 1 + r/(s + r) "
     "(Barrowman 1967 eq. 3-101); fin–fin factors for the fins at one station, 5–8 (MIL-HDBK-762, via "
     "OpenRocket), 0.75 beyond. "
     "Fin CP at the quarter chord of the mean aerodynamic chord (Barrowman 1967 eq. 3-33) to Mach 0.5, from "
     "Mach 2 at (AR β − 0.67)/(2 AR β − 1) of it (OpenRocket eq. 3.52), a quintic between. Whole rocket: "
     "CNα = Σ CNαᵢ and X_cp = Σ CNαᵢ Xᵢ / Σ CNαᵢ (Barrowman 1967 eqs. 3-106, 3-107)."),
    ("Centre of lateral area",
     "The centroid of the side outline (the memo's cardboard cutout, NASA TM X-52396), the body and the "
     "projected fins united; with fins in roll the roll angle giving the furthest-forward centroid is used."),
    ("Static margin and verdict",
     "Margin = (X_cp − X_cg) / d in calibers and (X_cp − X_cg) / L in % of length (Barrowman; the memo: the "
     "CP must lie behind the CG). The smallest of the launch and burnout margins (and, with a motor, the "
     "margins at the powered flight's max Mach and max q, the CP at that Mach) governs the verdict. "
     "Memo rule (fig. 9-17): CG at least one caliber ahead of the centre of lateral area."),
]

NOT_COVERED = [
    "Above Mach 3 (refused); between Mach 0.9 and 1.5 the fin lift slope is an interpolation, the least "
    "certain part of the method; body lift is taken as Mach-independent (slender-body theory).",
    "Dynamic stability (pitch damping, natural frequency) and the flight in wind: windtunnel fly gives them; "
    "roll coupling and roll resonance are not covered.",
    "Canted fins and spin, asymmetric parts; launch lugs and rail buttons add mass and drag, no lift.",
    "Structural strength, fin flutter and the motor's retention; a cluster is flown as identical motors lit "
    "together (no failed or late ignition).",
    "Build tolerances: balance the finished rocket with its motor (memo fig. 9-15) and give the measured "
    "balance point with --cg; windtunnel dispersion shows what the tolerances do to the margins.",
]


def formulas(r) -> list[tuple[str, str]]:
    """FORMULAS as they apply to ``r``: a mesh's mass is its own surface's integrals (inputs/mesh/mass_model.py),
    not a design's parts."""
    method = getattr(r.mesh, "mass_method", "")   # (a mesh's: inputs/mesh/load.MeshData)
    if not method:
        return FORMULAS
    placed = (" A measured balance point (--cg) moves the mesh's own mass along the axis until the rocket balances "
              "there: m_mesh·Δx = M·(x − CG)." if r.cg_measured else "")
    return [("Mass and CG", f"{method} The masses given with it (--with) and the motor are added: "
                            f"CG = Σ mᵢxᵢ / Σ mᵢ.{placed} {BURN}")] + FORMULAS[1:]


def method_page(pages: Pages, a: Analysis, context: Context, exp=None, size: float = 8.0) -> None:
    """The formulas and their sources, the conditions, the inputs, the warnings and the limits, in ``size``
    points (the report sets them a little smaller when that saves a page)."""
    r = a.rocket
    u = r.length_unit
    pages.new_page("Method and assumptions")
    pages.heading("Formulas and their sources")
    for title, body in formulas(r):
        pages.text(title, size=size + 0.5, weight="bold", after=0.2)
        pages.text(body, size=size, indent=4.0, after=0.8)
    tumbling = _tumbling_text(a.extras.get("staged_flight"), u)
    if tumbling:
        pages.text("A spent stage that tumbles", size=size + 0.5, weight="bold", after=0.2)
        pages.text(tumbling, size=size, indent=4.0, after=0.8)
    if exp is not None:
        pages.text("Angle of attack to 90° and the pivot experiment", size=size + 0.5, weight="bold", after=0.2)
        sources = {}
        for term in exp.model.terms:
            sources.setdefault(term.term, term.source)
        labels = {"potential": "body, potential term", "crossflow": "body, crossflow term", "fin": "fins"}
        for key, source in sources.items():
            pages.text(f"{labels.get(key, key)}: {source}.", size=size, indent=4.0, after=0.4)
        pages.text("Moment about a pivot at x_p: M = q·A_ref·CN(α)·(X_cp(α) − x_p), restoring when positive (the "
                   "memo's fig. 9-16 experiment); a reading is the pivot where the moment at the displacement "
                   "changes sign.", size=size, indent=4.0, after=1.2)
    for line in a.extras.get("method_lines", []):
        pages.text(str(line), size=size, indent=4.0, after=1.2)

    pages.heading("Conditions")
    beta = math.sqrt(abs(1 - a.mach**2))
    t = a.thresholds
    env = a.envelope
    at_rail = env.model.mach if env is not None and env.rail_speed is not None and env.model is not None else None
    conditions = [f"Mach {a.mach:g} (β = √|1 − M²| = {beta:.3f}); the CP is the low-angle-of-attack (α → 0) "
                  "Barrowman CP" + ("." if at_rail is None else
                                    f"; the crosswind envelope is at the rail exit's Mach, {at_rail:.2f}, where that "
                                    "wind meets the rocket (its burnout curve at this Mach, as the burnout margin), "
                                    "and each margin in flight at its own."),
                  f"Reference diameter d = {length_text(r.reference_diameter, u)} (the largest body diameter), "
                  f"reference area {area_text(r.reference_area, u)}; length L = "
                  f"{length_text(r.overall_length, u)} overall (for % of length).",
                  (f"Centre of lateral area at a roll of {math.degrees(a.lateral.roll_angle):.1f}° (of the first fin "
                   "from the view's vertical), " if turns_with_roll(r) else "Centre of lateral area: ")
                  + f"area {area_text(a.lateral.area, u)}.",
                  f"Verdict bands: unstable below {t.unstable:g} cal, marginal below {t.stable:g} cal, overstable "
                  f"above {t.overstable:g} cal."]
    if exp is not None:
        c = exp.model.coefficients
        conditions.append(f"Angle of attack: {alpha_grid_text(exp)}, {len(exp.sweep.pivots)} pivots from nose to "
                          "tail, readings at "
                          + ", ".join(f"{math.degrees(x.displacement):g}°" for x in exp.readings)
                          + f"; C_dc = {c.cdc:g}, η = {exp.model.eta:.2f}"
                          + (f", fin C_N90 = {c.fin_cn90:g}." if turns_with_roll(r) else "."))
    elif not a.rocket.cp_assessed:
        conditions.append("Angle of attack and Mach number: not assessed (the model is not of a whole rocket).")
    else:
        conditions.append("Angle of attack: not analysed in this version (the CP is the small-α value only).")
    conditions += [str(x) for x in a.extras.get("conditions", [])]
    pages.bullets(conditions, size)

    if a.extras.get("openrocket_lines"):     # an .ork: OpenRocket's stored values beside ours
        pages.heading("OpenRocket's stored simulation beside this analysis")
        for line in a.extras["openrocket_lines"]:
            table = line.startswith("  ")       # the comparison's rows keep their columns, fixed-width
            pages.text(line[2:] if table else line, size=size - 0.5 if table else size, after=0.3,
                       family=MONO if table else None)

    pages.heading("Inputs and what was inferred")
    inputs = [f"Units as written in the input: lengths in {r.length_unit}, masses in {r.mass_unit} "
              "(everything is computed in SI and shown in these units)."]
    if len(context.sources) > 1:
        inputs.append("Input files: " + ", ".join(str(p) for p in context.sources) + ".")
    densities = material_densities(r)
    if densities:
        inputs.append("Densities used (each part's material is on the Components page): "
                      + ", ".join(f"{name} {rho:g} kg/m³" for name, rho in densities.items()) + ".")
    measured = [n for n, how in mass_sources(r).items() if how.startswith(("measured", "given"))]
    if measured:
        inputs.append("Masses given rather than computed: " + ", ".join(measured) + ".")
    if r.motor is not None:
        inputs.append(motor_line(r))
    if r.mesh is not None:
        info = getattr(r.mesh, "info", None)
        if isinstance(info, dict) and info:
            inputs.append("Mesh: " + mesh_text(info, u) + ".")
        inputs.append("Geometry recognised from the mesh: body profile from cross-sections, fins from "
                      "protrusions; the side view is the mesh's own outline.")
    if context.command:
        inputs.append(f"Made with: {context.command}")
    pages.bullets(inputs, size)

    pages.heading("Warnings")
    if a.warnings:
        pages.bullets(a.warnings, size)
    else:   # page 1 counts the checks that warn as warnings: a bare "None." here read as contradicting it
        warned = sum(c.status == "warn" for c in a.checks)
        pages.text("None on the model and its inputs" + (f" ({warned} check{'s warn' if warned > 1 else ' warns'}: "
                   "see Checks on page 1)." if warned else "."), size=size)
    # the flights the checks read are in still air, unless a wind was given (then flown in that one wind)
    windy = any(c.name == "margin_in_wind" for c in a.checks)
    flight = ("Gusts and winds other than the one flown here (--wind or the design's [launch] wind): windtunnel "
              "dispersion flies a spread of them." if windy else
              "Wind and weathercocking: the flights here are in still air; report --wind (or the design's [launch] "
              "wind) adds the margin at the angle of attack a wind gives, windtunnel fly --wind the flight in it."
              if a.extras.get("rail_exit") else
              "Wind, weathercocking and the speed at the end of the launch rail (see windtunnel fly).")
    limits = NOT_COVERED[:3] + [flight] + NOT_COVERED[3:]
    pages.heading("What this analysis does not cover", keep=pages.bullets_height(limits, size))   # kept whole
    pages.bullets(limits, size)


def motor_line(r) -> str:
    """The motor flown, its file (a bundled one said so, as the sign-off names it) and whose curve it is."""
    from .report_summary import _bundled
    m, u = r.motor.motor, r.length_unit
    bundled = m.source.startswith("bundled:") or (m.source and _bundled(m.source))
    tags = ["bundled"] if bundled else []
    if m.data_source:   # who measured the curve (thrustcurve.org: cert, mfr, user), for the officer who signs
        from ..inputs.motor_catalogue import SOURCE_WORDS
        tags.append(f"thrustcurve.org data source: {SOURCE_WORDS.get(m.data_source, m.data_source)}")
    src = f" from {Path(m.source.removeprefix('bundled:')).name}" if m.source else ""
    src += f" ({'; '.join(tags)})" if tags else ""
    return (f"Motor {m.designation}{src}: total {mass_text(m.total_mass, r.mass_unit)}, propellant "
            f"{mass_text(m.propellant_mass, r.mass_unit)}, Ø{length_text(m.diameter, u)} × {length_text(m.length, u)}.")


def _tumbling_text(staged, unit: str) -> str:
    """How the spent stages that tumble were flown, with each one's C_D·A and landing speed ("": none tumbles)."""
    from ..flight import spent, tumble
    found = [(p.stage, d) for p, d in zip(staged.phases, staged.descents) if d.kind == spent.TUMBLES] \
        if staged is not None else []
    if not found:
        return ""
    return ("No recovery device and no corrective moment of its own at separation: flown nose first to its apogee, "
            "its axis held along its airspeed (the highest it can climb: tumbling at once, it peaks lower), "
            f"then as a point mass on C_D·A = {tumble.BODY_CD:g}·A_body + {tumble.FIN_CD:g}·k_N·A_fin (the body's "
            f"side area; one fin's area, k_N {tumble.fin_efficiency(3):.2f} for three fins, "
            f"{tumble.fin_efficiency(4):.2f} for four: OpenRocket technical documentation §3.5, fitted to drop "
            "tests of five lower stages, predictions 3–14 % from them), landing at √(2mg / (ρ·C_D·A)). "
            + "; ".join(f"The {stage}: C_D·A {area_text(d.tumble_cds, unit)}, {d.landing_speed:.1f} m/s"
                        for stage, d in found) + ".")


def mesh_text(info: dict, unit: str) -> str:
    """The mesh facts a reader of the report needs, in words (units and axis say whether they were inferred)."""
    parts = []
    if "format" in info or "triangles" in info:
        parts.append(" ".join(str(x) for x in (info.get("format", ""), f"{info['triangles']:,} triangles"
                                               if "triangles" in info else "") if x))
    if "watertight" in info:
        parts.append(("watertight" if info["watertight"] else "not watertight")
                     + (", repaired" if info.get("repaired") else ""))
    if "units_assumed" in info:
        parts.append(f"units {info['units_assumed']}"
                     + (" (inferred from its size)" if info.get("units_inferred") else " (given)"))
    if "axis" in info:
        from .summary import mesh_axis_text
        parts.append(mesh_axis_text(info))
    if isinstance(info.get("volume"), (int, float)):
        parts.append(f"solid volume {info['volume'] / units.LENGTH[unit] ** 3:,.0f} {unit}³")
    known = {"format", "triangles", "watertight", "repaired", "units_assumed", "units_inferred", "axis", "nose",
             "axis_inferred", "nose_inferred", "volume", "axis_vector"}
    parts += [f"{k} {v}" for k, v in info.items() if k not in known and isinstance(v, (str, int, float, bool))]
    return ", ".join(parts)
