"""The report's Mach page: CP and CNα against Mach 0–3, and the margins at the flight's max Mach and max q."""
from __future__ import annotations

import numpy as np

from .. import stability
from ..analysis import Analysis
from ..sentences import capitalised
from . import drawing
from .report_layout import GREY, Column, Pages
from .report_text import assumed_text, caliber_text, cg_assumed_text, cg_drawn, length_text, margin_text

TABLE_MACHS = (0.0, 0.3, 0.8, 0.9, 1.2, 1.5, 2.0, 2.5, 3.0)


def mach_page(pages: Pages, a: Analysis) -> None:
    from .. import units
    from ..aero.mach_sweep import default_machs, mach_sweep
    from ..aero.supersonic import SUBSONIC_END, SUPERSONIC_START

    r = a.rocket
    u = r.length_unit
    pages.new_page("Mach number")
    try:
        sweep = mach_sweep(r, default_machs())
    except ValueError as exc:   # e.g. fins outside the supersonic CP formula's range: say so, draw nothing
        pages.text(f"CNα and the CP against Mach are not given: {exc}.", size=8.5)
        return
    pages.text("CNα and the CP from Mach 0 to 3: the body terms do not change with Mach (slender-body theory); "
               f"the fins follow Diederich's subsonic slope to Mach {SUBSONIC_END}, Barrowman's supersonic strip "
               f"theory (1967; both faces, the tip's Mach cone at half load) from Mach {SUPERSONIC_START} and a "
               "smooth interpolation between, their CP moving aft along the mean aerodynamic chord from Mach 0.5 "
               "(OpenRocket technical documentation §3.2.2).",
               size=8, after=2.0)
    if r.tube_fins:   # (analysis._tube_fin_warnings: no supersonic method for a ring wing here)
        pages.text(("Its tube fins" if not r.fins else "Its tube fins (not its flat fins)") + " keep their subsonic "
                   "ring-wing lift slope at every Mach: their CNα and CP do not change with Mach here.", size=8,
                   after=2.0)
    left, width = pages.left + 14, pages.text_width - 28
    pages.y += 6.0                                       # the plot's title
    ax = pages.axes(70.0, left=left, width=width)
    ax.axvspan(SUBSONIC_END, SUPERSONIC_START, color="#eceff1", lw=0)
    ax.plot(sweep.mach, units.to(sweep.cp, u), color=drawing.CP_COLOR, lw=1.4, label="CP")
    # (an airframe of no mass, a motor not found: no CG to draw; an assumed build's, said so)
    if cg_drawn(r, "launch"):
        ax.axhline(units.to(a.launch.cg, u), color="black", lw=0.8, ls="--",
                   label="CG " + stability.launch_state(a.rocket) + cg_assumed_text(a.rocket))
    if a.rocket.motor is not None and cg_drawn(r, "burnout"):
        ax.axhline(units.to(a.burnout.cg, u), color="black", lw=0.8, ls=":",
                   label="CG at burnout" + assumed_text(a.rocket))
    flight = [a.extras.get(k) for k in ("max_mach", "max_q") if a.extras.get(k)]
    # max q hollow and larger: where it is the instant of max Mach (a short burn's coast), both still show
    for point, style in zip(flight, ({"marker": "o", "ms": 4}, {"marker": "s", "ms": 7, "mfc": "none", "mew": 0.9})):
        ax.plot([point["mach"]], [units.to(point["cp"], u)], ls="none", color=drawing.CP_COLOR, **style)
        ax.plot([point["mach"]], [units.to(point["cg"], u)], ls="none", color="black", **style)
    ax.set_ylabel(f"from the nose tip, {u}")
    ax.set_xlabel("Mach number")
    ax.set_title("CP (red), CG (black) and CNα (dash-dot) against Mach; grey: transonic", loc="left",
                 fontsize=8)
    twin = ax.twinx()
    twin.plot(sweep.mach, sweep.cn_alpha, color="#455a64", lw=1.0, ls="-.")
    twin.set_ylabel("CNα per radian (dash-dot)", color="#455a64")
    twin.tick_params(axis="y", labelsize=7, colors="#455a64")
    twin.set_ylim(0, max(float(np.nanmax(sweep.cn_alpha)) * 1.15, 1.0))
    ax.grid(True, lw=0.3, color="#cfd8dc")
    ax.set_xlim(0, float(sweep.mach[-1]))
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7, loc="best")
    pages.y += 10.0
    # a stack's is its first motor's burn alone, as analyze's margin_max_mach says (an upper stage flies faster)
    whose = "the whole stack's first burn" if r.upper_motors else "the flight"
    if flight:
        pages.text(f"Markers: the CP and the CG at {whose}'s max Mach (●) and max q (□).", size=7, color=GREY)

    pages.heading("CNα, CP and the margins against Mach")
    cp = sweep.cp_at(TABLE_MACHS)
    cna = np.interp(TABLE_MACHS, sweep.mach, sweep.cn_alpha)
    # Without a motor there is one state, and so one margin column (named for what it is).
    states = ([("margin, launch CG", "launch", a.launch.cg), ("burnout CG", "burnout", a.burnout.cg)]
              if r.motor is not None else [("margin " + stability.launch_state(r), "launch", a.launch.cg)])
    rows = [[f"{m:g}" + ("  (transonic)" if SUBSONIC_END < m < SUPERSONIC_START else ""), f"{c:.2f}",
             length_text(x, u)] + [margin_text(r, x, cg, state) for _, state, cg in states]
            for m, c, x in zip(TABLE_MACHS, cna, cp)]
    w = pages.text_width
    pages.table([Column("Mach", w * 0.24), Column("CNα /rad", w * 0.16, "right"),
                 Column("CP from the nose tip", w * 0.22, "right")]
                + [Column(name, w * 0.38 / len(states), "right") for name, _, _ in states], rows, size=8)

    pages.heading("In flight: the first burn (the whole stack)" if r.upper_motors else "In flight")
    if not flight:
        pages.text(f"{_not_flown(a)}: no margin at the flight's maximum Mach.", size=8.5)
        return
    rows = [[label, f"{p['time']:.2f} s", f"{p['mach']:.2f}", f"{p['dynamic_pressure'] / 1e3:.1f} kPa",
             length_text(p["cg"], u), length_text(p["cp"], u),
             "not assessed" if r.incomplete else caliber_text(p["margin_cal"])]
            for label, p in zip(("max Mach", "max q"), flight)]
    pages.table([Column("", w * 0.16), Column("time", w * 0.12, "right"), Column("Mach", w * 0.10, "right"),
                 Column("½ρV²", w * 0.14, "right"), Column("CG", w * 0.16, "right"), Column("CP", w * 0.16, "right"),
                 Column("margin", w * 0.16, "right")], rows, size=8)
    from .summary import site_words
    stages = (" of the whole stack's first burn, its upper stages' motors unlit (each upper stage's own max Mach "
              "and max q are on its flight configuration's page)") if r.upper_motors else ""
    pages.text(f"From the point-mass powered flight{stages} (vertical, the analysis's rail length, "
               f"{site_words(a.extras.get('site'))}): the CG at that instant's mass and the CP at that instant's "
               "Mach. The verdict takes the smallest of the launch, burnout, max-Mach and max-q margins.", size=7,
               color=GREY)


def _not_flown(a: Analysis) -> str:
    """Why there is no powered flight to take margins from: the one reason analyze's checks give (no motor, one
    not flown, never off the rail, the CP at its max Mach not covered); all three where it has no checks (the API's)."""
    r = a.rocket
    if r.motor is None:
        return capitalised(r.no_motor_words)
    unflown = [c.message for c in a.checks
               if (c.name, c.value) in (("motor", "not flown"), ("rail_exit_speed", "0 m/s"))]
    if unflown:   # checks._motor: the mass only assumed, a part missing; the thrust under the weight
        return unflown[0].rstrip(".")
    uncovered = [line.split(": not assessed: ", 1)[1] for line in a.extras.get("summary_lines", ())
                 if line.startswith("margin at max Mach") and ": not assessed: " in line]   # max_mach.add_max_mach
    if uncovered:
        return f"The CP at the flight's max Mach is not covered ({uncovered[0].rstrip('.')})"
    return "The powered flight was not computed (or the rocket never leaves the rail, or its CP there is not covered)"
