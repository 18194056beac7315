"""Page 2 of the report: the components table, the mass breakdown and the burn history."""
from __future__ import annotations

import numpy as np

from .. import stability, units
from ..analysis import NOT_ASSESSED, Analysis, assessed, cg_assumed
from ..model import LaunchLug
from ..sentences import capitalised
from . import drawing
from .report_layout import GREY, Column, Pages
from .report_text import assumed_text, length_text, mass_text

MAX_BARS = 14       # the mass breakdown's bars; lighter parts are summed into one
TITLE_ROOM = 7.5    # mm above each burn panel for its title: clear of the tick marks of the panel above


def _named_structures(rocket) -> list:
    """(name, part, structure) of the body segments, fins, tube fins, pods' parts and lugs, in that order."""
    items = [(s.name, s, s.structure) for s in rocket.body] + [(f.name, f, f.structure) for f in rocket.fins]
    items += [(t.name, t, t.structure) for t in rocket.tube_fins]
    items += [(f"{p.name}: {part.name}", part, part.structure) for p in rocket.pods for part in p.body + p.fins]
    return items + [(g.name, g, g.structure) for g in rocket.lugs]


def _how(rocket, part, st) -> str:
    """How one part's mass was found: measured, or its material with its wall or plate thickness."""
    if st.moved:   # not measured: its share of an override covering its subcomponents (model.moved_note)
        return f"in the override of '{st.moved}'"
    if st.mass is not None:
        return "measured mass" + (" and CG" if st.cg is not None else "")
    what = st.material or (f"{st.density:g} kg/m³" if st.density else "no mass")
    if hasattr(part, "planform"):            # a fin set: flat plates
        what += f", plates {drawing.units_text(part.thickness, rocket.length_unit, si=True)} thick"
    elif st.thickness is not None:
        what += f", wall {drawing.units_text(st.thickness, rocket.length_unit, si=True)}"
    elif isinstance(part, LaunchLug) and part.inner_diameter > 0:   # weighed as a tube of its diameters (lug_part)
        wall = (part.outer_diameter - part.inner_diameter) / 2
        what += f", tube, wall {drawing.units_text(wall, rocket.length_unit, si=True)}"
    elif isinstance(part, LaunchLug) and part.volume is not None:   # an .ork's button: base, post and flange
        what += ", base, post and flange"
    elif st.density:
        what += ", solid"
    return what


def mass_source(rocket, part) -> str:
    """How the mass of ``part`` (a model part, found by identity) was found."""
    for _, obj, st in _named_structures(rocket):
        if obj is part:
            return _how(rocket, obj, st)
    if any(m is part for m in rocket.masses):
        return origin_text(rocket, part)
    return ""


# How each ``MassItem.origin`` reads in the "mass from" column and the method page's list of masses given.
ORIGINS = {"given": "given mass", "weighed": "given with --mass (weighed)",
           "computed": "computed from its material and size", "assumed": "assumed: not weighed, no material given",
           "motor": "the motor's catalogue mass"}


def origin_text(rocket, item) -> str:
    if item.moved:
        return f"in the override of '{item.moved}'"
    if item.origin == "computed" and rocket.mesh is not None and item is rocket.mesh.item:
        return "computed from the mesh's volume and density"
    return ORIGINS[item.origin]


def motor_source(rocket) -> str:
    m = rocket.motor.motor
    return "RockSim file mass table" if m.mass_curve is not None else "motor file masses, burned with impulse"


def mass_sources(rocket) -> dict[str, str]:
    """Part name → how its mass was found (material and wall, or measured)."""
    out = {}
    for name, obj, st in _named_structures(rocket):
        out.setdefault(name, _how(rocket, obj, st))
    for m in rocket.masses:
        out.setdefault(m.name, origin_text(rocket, m))
    if rocket.motor is not None:
        out[rocket.motor.part_name] = motor_source(rocket)
    return out


def material_densities(rocket) -> dict[str, float]:
    """Material (or "unnamed") → density, for the parts whose mass is computed from their volume."""
    out: dict[str, float] = {}
    for _, _, st in _named_structures(rocket):
        if st.mass is None and st.density:
            out.setdefault(st.material or "unnamed material", st.density)
    return out


def components_page(pages: Pages, a: Analysis, side_view: bool = False) -> None:
    """The components table, the mass breakdown and the burn; ``side_view``: open with the side view to scale
    (when page 1 had no room for it)."""
    r = a.rocket
    u, mu = r.length_unit, r.mass_unit
    pages.new_page("Components")
    if side_view:
        from .report_summary import side_view_block
        side_view_block(pages, a)
    total = a.launch.mass
    known = assessed(r, "launch.mass")   # the rocket's mass: not when missing, nor of a part alone
    rows = []
    for part, c in a.component_pairs():      # paired by identity: two parts may share a name
        mass = part.mass if part else 0.0
        how = (motor_source(r) if part.kind == "motor" else mass_source(r, part.source)) if part else ""
        cn = c.cn_alpha if c else 0.0
        # a share of the rocket's mass; its mass missing (a motor not found) or a part alone, no rocket's total: none
        share = f"{100 * mass / total:.1f} %" if total > 0 and mass > 0 and known else ""
        rows.append([(part or c).name, (part or c).kind, how, mass_text(mass, mu) if mass else "—", share,
                     "not known" if cg_assumed(r, part) else   # an assumed build's (as the states table)
                     length_text(part.cg if part and part.mass > 0 else None, u),   # no mass, no CG (as the terminal)
                     f"{cn:.2f}" if cn else "—",
                     length_text(c.cp, u) if cn else "—"])
    whole = "whole rocket" + (" at launch" if r.motor is not None else "") + assumed_text(r)   # no motor: one state
    # Incomplete in its mass or aerodynamics: each part's own numbers stand; their sum would not be the rocket's
    aero = [f"{a.aero.cn_alpha:.2f}", length_text(a.aero.cp, u)] if r.cp_assessed else ["—", "—"]
    # its mass not known: the words of the states table (report_summary._states), a CG measured with --cg shown
    weighed = ([NOT_ASSESSED, "", length_text(a.launch.cg, u) if assessed(r, "launch.cg") else "not known"]
               if not known else [mass_text(total, mu), "100 %" if total > 0 else "", length_text(a.launch.cg, u)])
    label = whole if r.cp_assessed and not r.mass_only else whole.replace("whole rocket", "whole: not assessed")
    rows.append([label, "", "", *weighed, *aero])
    w = pages.text_width
    cols = [Column("component", w * 0.21), Column("kind", w * 0.09), Column("mass from", w * 0.22),
            Column("mass", w * 0.11, "right"), Column("share", w * 0.07, "right"), Column("CG", w * 0.11, "right"),
            Column("CNα /rad", w * 0.08, "right"), Column("CP", w * 0.11, "right")]
    pages.table(cols, rows, size=7.5, bold_rows={len(rows) - 1})
    pages.text("Positions from the nose tip. CNα per radian on the reference area π d²/4; parts with no CNα "
               "(masses, lugs, cylinders at small α) carry no normal force in Barrowman's method.", size=7,
               color=GREY, after=2.0)

    mass_chart(pages, a, total if known else None)
    if not r.cp_assessed:
        pages.heading("Angle of attack and Mach number")
        pages.text("Not assessed: the model is not of a whole rocket (see the summary), so a CP against angle of "
                   "attack or Mach, or a pivot test, would be of no rocket. Each part's own CNα and CP are above.",
                   size=8.5)
    if r.motor is None or not r.flies_whole:   # a part or a mass missing: the burn would be another rocket's
        words = capitalised(r.no_motor_words)
        pages.heading("Through the burn")
        pages.text(f"{words}: no burn to follow." if r.motor is None else
                   f"{words}: its mass is missing, no burn to follow." if r.motors_missing else
                   "The airframe's mass is missing: no burn to follow." if r.mass_only else
                   "Not flown: the mesh's mass is only assumed (as solid PLA): weigh it (--mass) to follow the burn."
                   if r.mass_assumed and r.cp_assessed else
                   "Not flown: the model is not of the whole rocket (see the summary), and a burn of the parts "
                   "modelled would be another rocket's.", size=8.5)
        return
    # The heading, three panels (27 mm each, down to 20 mm to stay on this page) and their note together.
    fixed = 3 * TITLE_ROOM + 30.0
    panel = float(np.clip((pages.bottom - pages.y - fixed) / 3.0, 20.0, 27.0))
    pages.ensure(3 * panel + fixed)
    if pages.y + 3 * 27.0 + fixed <= pages.bottom:
        panel = 27.0
    # a stack's is its first motor's burn alone (the upper stages' motors ride as masses: unlit_motor)
    pages.heading("Through the first burn (the whole stack)" if r.upper_motors else
                  "Through the burn")
    axes = []
    for _ in range(3):
        pages.y += TITLE_ROOM                           # each panel's title clear of the ticks above it
        axes.append(pages.axes(panel, left=pages.left + 14, width=pages.text_width - 28,
                               **({"sharex": axes[0]} if axes else {})))
    burn_plot(axes, a)
    pages.y += 9.0
    from .summary import site_words
    pages.text("The CP is Barrowman's at each instant's Mach of the point-mass powered flight (vertical, "
               f"{site_words(a.extras.get('site'))}); the propellant burns in proportion to the impulse delivered, "
               "the motor's CG fixed at its mid-length. Margin bands: red unstable, yellow marginal, blue "
               "overstable.", size=7, color=GREY)


def mass_chart(pages: Pages, a: Analysis, total: float | None) -> None:
    """The mass breakdown with its heading, kept on one page with its tick and axis labels below the bars (they ran
    over the footer where the bars alone just fitted); ``total``: the rocket's mass, None where it is not known."""
    r = a.rocket
    parts = breakdown(a.parts)
    if not parts:
        return
    height = 8.0 + (BAR_TWO_LINES if any("\n" in _bar_label(p.name) for p in parts) else BAR) * len(parts)
    heading = ("Mass breakdown of the airframe without its motor (named but not found)"
               if r.motors_missing and r.motor is None else
               "Mass breakdown of the parts modelled (not of a whole rocket)" if not r.cp_assessed else
               f"Mass breakdown {stability.launch_state(r)}")
    # the chart with its heading and its labels (heading() counts its line, not the 2.6 mm around it)
    pages.heading(heading, keep=height + LABELS_BELOW + 2.6)
    _mass_bars(pages.axes(height, left=pages.left + 48, width=pages.text_width - 68), parts, total, r.mass_unit,
               bool(r.unlit_motors or r.pod_motors))
    pages.y += 7.0   # (its axis label clear of the heading below)


def burn_mach(a: Analysis, t: np.ndarray) -> np.ndarray | None:
    """The Mach number at times ``t`` of the point-mass powered flight (flight/max_mach.py); None if it
    never leaves the rail."""
    from ..flight.max_mach import powered_flight
    from ..flight.rail import Launch, air_of
    rail = (a.extras.get("rail_exit") or {}).get("rail_length", 1.0)
    # in the air the checks' flights flew in
    run = powered_flight(a.rocket, Launch(rail_length=rail, atmosphere=air_of(a.extras.get("site"))))
    return None if run is None else np.interp(t, run[0], run[2], left=0.0)


def burn_history(a: Analysis, samples: int = 121):
    """(t, thrust, mass, CG, margin) through the burn, the CP at each instant's Mach of the powered flight
    (the analysis's CP if it never leaves the rail or the CP is not covered at those Mach numbers); with a
    measured --cg the CG curve is shifted to it."""
    from .. import mass as mass_mod
    from ..aero.mach_sweep import mach_sweep
    r = a.rocket
    motor = r.motor.motor
    t = np.linspace(0.0, motor.burn_time, samples)
    parts = mass_mod.structure_parts(r)
    props = [mass_mod.at_time(r, float(ti), parts) for ti in t]
    launch = mass_mod.at_time(r, None, parts)
    # as the analysis moves them from a measured --cg (the computed CG otherwise)
    cg = mass_mod.measured_cg(a.launch.cg, launch, np.array([p.mass for p in props]), np.array([p.cg for p in props]))
    mach = burn_mach(a, t)
    cp = np.full_like(t, a.aero.cp)
    if mach is not None:
        try:
            cp = mach_sweep(r, np.linspace(0.0, max(float(mach.max()), 0.01), 201)).cp_at(mach)
        except ValueError:      # the CP is not covered at those Mach numbers (the Mach page says why)
            pass
    margin = (cp - cg) / r.reference_diameter
    return t, motor.thrust_at(t), np.array([p.mass for p in props]), cg, margin


def burn_plot(axes, a: Analysis) -> None:
    r = a.rocket
    u, mu = r.length_unit, r.mass_unit
    t, thrust, mass, cg, margin = burn_history(a)
    thrust_ax, cg_ax, margin_ax = axes
    thrust_ax.fill_between(t, thrust, color="#cfd8dc", lw=0)
    thrust_ax.plot(t, thrust, color="#455a64", lw=1.0)
    thrust_ax.set_ylabel("thrust, N")
    mass_ax = thrust_ax.twinx()
    mass_ax.plot(t, units.to(mass, mu, "mass"), color="#6a1b9a", lw=1.0, ls="--")   # dashed: told apart in grey too
    mass_ax.set_ylabel(f"mass, {mu}", color="#6a1b9a")
    mass_ax.tick_params(axis="y", labelsize=7, colors="#6a1b9a")
    thrust_ax.set_title(f"{r.motor.motor.manufacturer} {r.motor.motor.designation}: thrust (grey) and "
                        f"rocket mass (dashed, purple)", loc="left")

    cp = cg + margin * r.reference_diameter
    cg_ax.plot(t, units.to(cg, u), color="black")
    cg_ax.plot(t, units.to(cp, u), color=drawing.CP_COLOR, lw=0.8, ls="--")
    cg_ax.set_ylabel(f"CG, {u}")
    cg_ax.set_title(f"CG from the nose tip (dashed: the CP at each instant's Mach, {length_text(cp[0], u)} → "
                    f"{length_text(cp[-1], u)})", loc="left")
    lo, hi = min(cg.min(), cp.min()), max(cg.max(), cp.max())
    pad = 0.12 * (hi - lo) if hi > lo else 0.01
    cg_ax.set_ylim(units.to(lo - pad, u), units.to(hi + pad, u))

    margin_ax.set_xlabel("time after ignition, s")
    if r.incomplete:        # no margin of a part or of an unrecognised model (Rocket.incomplete)
        margin_ax.set_yticks([])
        margin_ax.set_title("Static margin: not assessed (see the summary)", loc="left")
    else:
        _margin_panel(margin_ax, t, margin, a.thresholds)
    for ax in axes:
        ax.grid(True, lw=0.3, color="#cfd8dc")
        ax.set_xlim(t[0], t[-1])
        ax.tick_params(labelsize=7)
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)


def breakdown(parts, largest: int = MAX_BARS):
    """The heaviest parts, heaviest first; beyond ``largest`` the rest summed into one "other parts" bar."""
    from ..mass import Part
    parts = sorted((p for p in parts if p.mass > 0), key=lambda p: p.mass, reverse=True)
    if len(parts) <= largest:
        return parts
    rest = parts[largest - 1:]
    other = Part(f"{len(rest)} other parts", "other", sum(p.mass for p in rest), 0.0, 0.0)
    return parts[:largest - 1] + [other]


BAR, BAR_TWO_LINES = 4.6, 6.6   # mm of chart per bar; with a label on two lines
LABELS_BELOW = 9.5               # mm below the bars for their tick labels and axis label (measured: 9.0)
LABEL_CHARS = 30               # of a bar's label line in the chart's left margin


def _bar_label(name: str) -> str:
    """A bar's label in the chart's margin: on two lines where it is long ("mesh (solid PLA), placed to b…" read as
    nothing), shortened only past them (the table above gives every name in full)."""
    import textwrap
    return "\n".join(textwrap.wrap(name, LABEL_CHARS, max_lines=2, placeholder="…")) or name


# The bars' colours by part kind, and their key's words (a kind not named here: a body's grey, its own name)
BAR_COLOURS = {"nose": "#90a4ae", "body": "#b0bec5", "transition": "#90a4ae", "fins": "#81c784",
               "mass": "#ffb74d", "motor": "#e57373", "lug": "#ce93d8", "other": "#e0e0e0"}
BAR_KEY = {"nose": "nose", "body": "body tube", "transition": "transition", "fins": "fins",
           "motor": "motor lit at launch", "lug": "launch lug", "other": "other parts"}
# A mass item's words by its ``MassItem.origin`` (an .ork's rings and bulkheads, a mesh's solid: computed, not given)
MASS_ITEM_KEY = {"given": "given mass", "weighed": "weighed mass", "computed": "computed mass",
                 "assumed": "assumed mass", "motor": "motor carried unlit"}


def _mass_key(ax, parts, unlit: bool):
    """The key to the bars' colours, of the kinds drawn, one entry a colour: a stack's booster motor (red) beside
    its sustainer's, a given mass (orange), read as two kinds of motor with no key; the orange entry names how
    each mass item drawn was found. ``unlit``: the rocket carries motors as masses (``Rocket.unlit_motors``,
    ``pod_motors``): said where no bar is one (a pod's motors are in its parts' sum)."""
    from matplotlib.patches import Patch
    said: dict[str, list[str]] = {}
    for p in parts:
        words = (MASS_ITEM_KEY.get(getattr(p.source, "origin", "given"), "given mass") if p.kind == "mass" else
                 BAR_KEY.get(p.kind, p.kind))
        colour = BAR_COLOURS.get(p.kind, BAR_COLOURS["body"])
        if words not in said.setdefault(colour, []):
            said[colour].append(words)
    orange = said.get(BAR_COLOURS["mass"])
    if unlit and orange and MASS_ITEM_KEY["motor"] not in orange:
        orange[-1] += " (a motor carried unlit too)"
    return ax.legend(handles=[Patch(color=c, label=", ".join(w)) for c, w in said.items()], loc="lower right",
                     fontsize=6, frameon=False, handlelength=1.0, title="colour", title_fontsize=6)


def _clear_of_key(ax, key, labels) -> None:
    """Widen the mass axis until no bar's value label runs under the colour key in the lower right (a mesh's one
    bar, "143.0 g (100.0 %)", was printed through "colour"); the key keeps its place on the axes, the bars
    shorten. Measured as drawn (display pixels), 2 pt clear."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    renderer = FigureCanvasAgg(ax.figure).get_renderer()
    box, keybox = ax.get_window_extent(renderer), key.get_window_extent(renderer)
    gap = 2.0 * ax.figure.dpi / 72.0
    xmax = ax.get_xlim()[1]
    for label in labels:
        b = label.get_window_extent(renderer)
        if b.y1 > keybox.y0 and b.y0 < keybox.y1 and b.x1 > keybox.x0 - gap:
            room = keybox.x0 - gap - box.x0 - b.width   # pixels left for where the label starts
            if room > 0:
                xmax = max(xmax, label.get_position()[0] * box.width / room)
    ax.set_xlim(0, xmax)


def _mass_bars(ax, parts, total: float | None, mu: str, unlit: bool = False) -> None:
    """Each part's mass, with its share of ``total`` (None: the rocket's mass is missing, no share is its), and the
    key to their colours (``_mass_key``)."""
    y = np.arange(len(parts))
    values = [units.to(p.mass, mu, "mass") for p in parts]
    ax.barh(y, values, color=[BAR_COLOURS.get(p.kind, BAR_COLOURS["body"]) for p in parts], height=0.7)
    key = _mass_key(ax, parts, unlit)
    ax.set_yticks(y, [_bar_label(p.name) for p in parts], fontsize=7)
    ax.invert_yaxis()
    top = max(values)
    labels = []
    for yi, v, p in zip(y, values, parts):
        share = f" ({100 * p.mass / total:.1f} %)" if total else ""
        labels.append(ax.text(v + 0.01 * top, yi, mass_text(p.mass, mu) + share, va="center", fontsize=7))
    ax.set_xlim(0, top * 1.32)
    _clear_of_key(ax, key, labels)
    ax.set_xlabel(f"mass, {mu}")
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.tick_params(labelsize=7)


def _margin_panel(ax, t, margin, th) -> None:
    """The static margin through the burn against the verdict's bands."""
    ax.plot(t, margin, color=drawing.CP_COLOR)
    ax.axhspan(min(margin.min(), th.unstable) - 1, th.unstable, color="#ffcdd2", lw=0)
    ax.axhspan(th.unstable, th.stable, color="#fff3c4", lw=0)
    ax.axhspan(th.overstable, max(margin.max(), th.overstable) + 1, color="#d6e4f5", lw=0)
    lo, hi = min(margin.min(), th.stable), max(margin.max(), th.stable)
    ax.set_ylim(lo - 0.25 * max(hi - lo, 0.5), hi + 0.25 * max(hi - lo, 0.5))
    ax.set_ylabel("margin, cal")
    ax.set_title(f"Static margin at the flight's Mach: {margin[0]:.2f} cal at launch, {margin[-1]:.2f} cal at "
                 "burnout", loc="left")
