"""Page 3 of the report: CP against angle of attack and the memo's pivot experiment, emulated."""
from __future__ import annotations

import math

import numpy as np

from .. import stability
from ..aero.lateral import turns_with_roll
from ..analysis import Analysis
from .report_layout import GREY, Column, Pages
from .report_text import length_text, margin_text

PIVOTS = 200                          # pivot stations from the nose tip to the tail
DISPLACEMENTS = (15.0, 90.0)          # deg: the memo's readings, "about 15°" (low-α CP) and "almost 90°" (high-α)
EXTRA_READING = 5.0                   # deg: one more reading for the table, close to Barrowman's limit
MAP_MIN = 45.0                        # mm: the pivot map's least height, so a wide rocket's tall outline and the
                                      # tables below still fit on the page
MAP_LEGEND = 13.0                     # mm below the map's outline for its legend (inside, it hid the CG and CLA lines)
CP_LEGEND = 12.0                      # mm the CP(α) plot gives up for its legend when no band is kept below the map
AXIS_LABEL = 11.0                     # mm below a plot for its tick labels and axis label


def experiment(a: Analysis):
    """The emulated pivot experiment (pivot.run) on the analysed rocket, marked with the analysis's own CG
    (which may be a measured --cg) and at its Mach number."""
    from dataclasses import replace

    from .. import pivot
    exp = pivot.experiment(a.rocket, pivots=PIVOTS, displacements=DISPLACEMENTS, mach=a.mach)
    return replace(exp, cg=a.launch.cg)


def alpha_grid_text(exp) -> str:
    """The experiment's angle-of-attack grid in words ("α grid 0°–90° in 1° steps")."""
    grid = np.degrees(exp.sweep.alpha)
    return f"α grid {grid[0]:g}°–{grid[-1]:g}° in {grid[1] - grid[0]:g}° steps"


def alpha_page(pages: Pages, a: Analysis):
    """The page of CP against α and the pivot experiment; returns the experiment (None when unavailable).
    The pivot map's legend stands below its panels, or in the map's corner when below it the page would
    spill onto the next (a tall outline)."""
    start = len(pages.figures)
    exp = _alpha_page(pages, a, legend_below=True)
    if exp is not None and len(pages.figures) - start > 1:
        del pages.figures[start:]
        _alpha_page(pages, a, legend_below=False, exp=exp)
    return exp


def _alpha_page(pages: Pages, a: Analysis, legend_below: bool, exp=None):
    r = a.rocket
    u = r.length_unit
    pages.new_page("Angle of attack")
    try:
        from .. import pivot
        from . import pivot_plots
        exp = exp or experiment(a)
    except (ImportError, AttributeError) as exc:   # a version without the angle-of-attack modules
        pages.text(f"The angle-of-attack analysis and the pivot experiment are not available in this version "
                   f"of windtunnel ({exc}), so this page is left without them rather than estimated.", size=8.5)
        return None
    pages.text("CP against angle of attack α from 0° to 90° (body: Jorgensen's potential and crossflow terms; fins: "
               "Barrowman's slope saturating to a flat plate's normal force), and the memo's wind-tunnel pivot "
               "experiment (fig. 9-16) emulated on that model.", size=8, after=2.0)
    left, width = pages.left + 14, pages.text_width - 16
    # The plots take what the tables below leave of the page (A4 and Letter alike), within limits.
    row = Pages.line_height(8) + 1.2
    wrapped = sum(len(Pages.wrap(g.behaviour, pages.text_width * 0.70 - 1.5, 8)) for g in exp.ranges)
    tables = 2 * 11.0 + (len(exp.readings) + 4) * row + wrapped * row + row + 22.0
    # Side by side: CP(α) on the left; on the right the map over the rocket at its true shape (which a
    # half-width panel keeps short enough for one page).
    gap = 16.0
    half = (width - gap) / 2
    outline = pivot_plots.outline_height(exp, half)
    pages.y += 8.0                                       # the plots' titles
    below = MAP_LEGEND if legend_below else 0.0
    map_height = float(np.clip(pages.bottom - pages.y - tables - outline - 24.0 - below, MAP_MIN, 95.0))
    top = pages.y
    # The CP(α) legend below its plot (inside, no place is sure to miss a line): in the map legend's band, or
    # where there is none, in room the plot gives up.
    ax_cp = pages.axes(map_height + 1.0 + outline - (0.0 if legend_below else CP_LEGEND), left=left, width=half)
    pages.y += AXIS_LABEL
    pivot_plots.draw_cp_vs_alpha(ax_cp, exp, legend_at=(pages.fx(left + half / 2), pages.fy(pages.y)))
    pages.y = top
    ax_map = pages.axes(map_height, left=left + half + gap, width=half)
    pages.y += 1.0
    ax_outline = pages.axes(outline, left=left + half + gap, width=half, sharex=ax_map)
    pages.y += AXIS_LABEL                                # the outline's axis label
    at = (pages.fx(left + half + gap + half / 2), pages.fy(pages.y)) if legend_below else None
    pivot_plots.draw_pivot_map(ax_map, ax_outline, exp, legend_at=at)
    pages.y += below + 1.0

    pages.heading("The memo's pivot readings, emulated")
    readings = [pivot.emulate(exp.sweep, math.radians(EXTRA_READING))] + list(exp.readings)

    cgs = [("launch", a.launch.cg)] + ([("burnout", a.burnout.cg)] if a.rocket.motor is not None else [])

    def row(label: str, cp: float) -> list[str]:
        """A position and the margins it gives at launch and at burnout (no motor: one state)."""
        return [label, length_text(cp, u)] + [margin_text(a.rocket, cp, cg, state) for state, cg in cgs]

    rows = [row("Barrowman CP (α → 0)", a.aero.cp)]
    for reading in readings:
        deg = round(math.degrees(reading.displacement), 6)
        label = f"pivot reading at {deg:g}°" + (" (memo: low-α CP)" if deg == DISPLACEMENTS[0] else
                                                 " (memo: high-α CP)" if deg == DISPLACEMENTS[-1] else "")
        rows.append(row(label, reading.cp))
    rows.append(row("centre of lateral area", a.lateral.centroid))
    w = pages.text_width
    states = ["margin " + stability.launch_state(a.rocket), "at burnout"][:len(cgs)]
    pages.table([Column("", w * 0.46), Column("from the nose tip", w * 0.18, "right")]
                + [Column(name, w * 0.36 / len(states), "right") for name in states], rows, size=8)
    note = pivot.high_behind_low(exp.readings, a.rocket.reference_diameter)
    pages.text("A reading is the pivot at which the model displaced by that angle no longer returns: the CP at that "
               "angle. Margins are (CP − CG) / d: negative puts the CP ahead of the CG at that angle."
               + (f" {pivot.high_behind_low_note(a.rocket, exp.model)}" if note else ""), size=7, color=GREY, after=1.5)

    pages.heading("Pivot positions and what the model does")
    rows = [[length_text(g.start, u) + (f" – {length_text(g.stop, u)}" if g.stop != g.start else " only"), g.behaviour]
            for g in exp.ranges]   # (a range of one pivot is that pivot)
    pages.table([Column("pivot from the nose tip", w * 0.30), Column("released from a displacement", w * 0.70)],
                rows, size=8)
    m = exp.model
    c = m.coefficients
    fins = (f"; fin C_N90 = {c.fin_cn90:g} on the fins' side shadow at a roll of {math.degrees(m.roll):.0f}°"
            if turns_with_roll(a.rocket) else "")
    from .pin_roll import pin_roll
    turn = pin_roll(a.rocket, m.roll, None)     # the roll these answers are for, said as a real pin needs it
    turn = f" A real model on a pin: {turn}." if turn else ""
    pages.text(f"Model coefficients: body crossflow C_dc = {c.cdc:g} with η = {m.eta:.2f}{fins}. "
               f"{alpha_grid_text(exp)}; {len(exp.sweep.pivots)} pivots.{turn}", size=7, color=GREY)
    return exp

