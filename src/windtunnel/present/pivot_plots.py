"""Plots of the pivot experiment: CP against angle of attack, and the moment map over pivot × α.

The map is meant for a class: its regions are named (returns, holds, turns away) and the rocket is drawn
at its true shape beneath; how strong the moment is only deepens the colour.

Public entry points (the report uses them): ``cp_vs_alpha_figure(exp)``, ``pivot_map_figure(exp)`` and,
for drawing into axes of one's own, ``draw_cp_vs_alpha(ax, exp)`` and ``draw_pivot_map(ax_map, ax_outline,
exp)``. ``exp`` is a ``windtunnel.pivot.Experiment`` (from ``windtunnel.pivot.run(rocket)``).
Positions are shown in the design's length unit.
"""
from __future__ import annotations

import math

import numpy as np

from .. import units
from .literal import literal_text

MARKS = {"cg": ("CG (launch)", "tab:blue", "-"), "barrowman": ("Barrowman CP", "tab:red", "--"),
         "lateral": ("centre of lateral area", "tab:green", ":")}


def _scale(exp) -> tuple[float, str]:
    unit = exp.rocket.length_unit
    return units.to(1.0, unit), unit


def _mark(exp, key: str) -> tuple[str, str, str]:
    """A mark's (label, colour, line style); the CG of a design with no motor is named so ("CG without a
    motor", analyze's words), not "launch", and one that only a mesh's assumed build gives says so."""
    label, color, style = MARKS[key]
    if key == "cg":
        from ..stability import cg_name
        from .report_text import cg_assumed_text
        label = cg_name(exp.rocket) + cg_assumed_text(exp.rocket)
    return label, color, style


def _marks(exp) -> dict:
    """The lines marked; no CG of a model whose mass is missing (Rocket.mass_only: an airframe of no mass) unless
    measured (--cg), as the pivot command's table."""
    cg = {} if exp.rocket.mass_only and not exp.rocket.cg_measured else {"cg": exp.cg}
    return {**cg, "barrowman": exp.barrowman_cp, "lateral": exp.lateral_centroid}


def _two_lines(label: str, width: int) -> str:
    """``label`` wrapped at ``width`` characters, a parenthesis kept whole: "CG without a motor\n(assumed: as solid
    PLA) 90.49 mm", its assumption never split from itself."""
    import re
    import textwrap
    kept = re.sub(r"\([^)]*\)", lambda m: m.group(0).replace(" ", "\u00a0"), label)   # (no break inside)
    return textwrap.fill(kept, width, break_long_words=False).replace("\u00a0", " ")


def draw_cp_vs_alpha(ax, exp, legend_at=None) -> None:
    """CP(α) of the model with CG, Barrowman CP and centre of lateral area marked, and the memo's readings.

    Everything is named in the legend (no annotations to collide with the curve); the readings' markers
    are drawn unclipped so one at the end of the α range is whole. The legend stands outside the axes, as no
    place inside is sure to be clear (the marks span the plot's width, one at its top or foot, the curve between:
    inside it hid the CG or the Barrowman CP line): ``legend_at`` its top centre (figure fractions), else below the
    plot in the axes' own (sub)figure, which a constrained layout makes room for."""
    from .report_text import length_text   # the pivot table's digits (66.7 mm, not :.4g's 66.67 beside 274.1)
    k, unit = _scale(exp)
    s = exp.sweep
    deg = np.degrees(s.alpha)
    ax.plot(deg, s.cp * k, color="black", lw=2, label="CP(α), this model")
    for key, x in _marks(exp).items():
        label, color, style = _mark(exp, key)
        ax.axhline(x * k, color=color, ls=style, lw=1.3, label=f"{label} {length_text(x, unit)}")
    for r, marker in zip(exp.readings, "os^D"):
        if math.isfinite(r.cp):
            ax.plot(math.degrees(r.displacement), r.cp * k, marker, ms=7, mfc="white", mec="black", zorder=5,
                    clip_on=False, ls="none",
                    label=f"pivot reading at {math.degrees(r.displacement):g}°: {length_text(r.cp, unit)}")
    # a reading past the α grid asked for (--alpha 0:45:1 with --high 90) is still the model's: shown, not cut off
    ax.set_xlim(0, max([deg[-1]] + [math.degrees(r.displacement) for r in exp.readings if math.isfinite(r.cp)]))
    ax.set_xlabel("angle of attack α (°)")
    ax.set_ylabel(f"position from the nose tip ({unit})")
    ax.invert_yaxis()    # the nose at the top, as the rocket stands on the pad
    ax.set_title("centre of pressure against angle of attack")
    ax.grid(alpha=0.3)
    if legend_at is None:
        # ax.figure: the (sub)figure the plot is on, alike in matplotlib 3.8 and 3.10 (get_figure(root=) is 3.10's)
        ax.figure.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncol=2, fontsize=7,
                         frameon=False)
    else:   # in half the page beside the map's legend: a label longer than the usual widest (the CLA's, 31
        # characters) in two lines; "CG without a motor (assumed: as solid PLA) 90.49 mm" ran over the map's legend
        handles, labels = ax.get_legend_handles_labels()
        ax.legend(handles, [_two_lines(t, 32) for t in labels], loc="upper center", bbox_to_anchor=legend_at,
                  bbox_transform=ax.figure.transFigure, ncol=2, fontsize=6, frameon=False,
                  borderaxespad=0.0)


def _outline(exp):
    """The side outline at the lateral-area roll (the experiment's own, else drawn from the rocket)."""
    if exp.outline is not None:
        return exp.outline
    from ..aero.lateral import outline
    return outline(exp.rocket, exp.model.roll)


def draw_outline(ax, exp, k: float) -> tuple[float, float]:
    """The side outline (at the lateral-area roll) at its true shape, nose to the left, with the marks; returns
    its axial extent (fins may reach past the aft end).

    Equal aspect by shrinking the axes' height: the x axis may be shared with the map above."""
    from matplotlib.patches import Polygon as Patch

    shape = _outline(exp)
    geoms = getattr(shape, "geoms", [shape])
    for g in geoms:
        xy = np.asarray(g.exterior.coords) * k
        ax.add_patch(Patch(xy, closed=True, fc="0.85", ec="0.2", lw=0.8))
    for key, x in _marks(exp).items():
        label, color, style = MARKS[key]
        ax.axvline(x * k, color=color, ls=style, lw=1.3)
    lo, hi = shape.bounds[1] * k, shape.bounds[3] * k
    pad = 0.08 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_yticks([])
    # True shape: the box shrinks to the outline's proportions, keeping its width (the shared x scale).
    ax.set_aspect("equal", adjustable="box", anchor="N")
    return shape.bounds[0] * k, shape.bounds[2] * k


REGIONS = {"returns": "#2c7bb6", "turns away": "#d7191c"}


def region_colours(cm: np.ndarray) -> np.ndarray:
    """RGB per cell: blue where the moment restores (returns), red where it diverges (turns away); the
    strength only lightens or deepens the colour (1/1000 of the largest moment and below is palest)."""
    limit = float(np.nanmax(np.abs(cm))) or 1.0
    strength = np.clip((np.log10(np.maximum(np.abs(cm), 1e-300) / limit) + 3.0) / 3.0, 0.0, 1.0)
    weight = (0.22 + 0.5 * np.nan_to_num(strength))[..., None]
    blue, red = (np.array(_rgb(REGIONS[n])) for n in ("returns", "turns away"))
    base = np.where((cm > 0)[..., None], blue, red)
    return 1.0 - weight * (1.0 - base)


def _rgb(hex_colour: str) -> tuple[float, float, float]:
    return tuple(int(hex_colour[i:i + 2], 16) / 255 for i in (1, 3, 5))


def _label_place(mask: np.ndarray, x: np.ndarray, y: np.ndarray, at: float = 0.3,
                 avoid: tuple[float, ...] = ()) -> tuple[float, float] | None:
    """A place for a region's name: the middle of its widest run along x, on the row nearest the fraction
    ``at`` of the α range among the rows where the region is nearly as wide as it gets. The vertical lines
    at ``avoid`` (the CG's, the CPs') cut the runs, so the name sits between them, not across one."""
    mask = mask.copy()
    for xm in avoid:
        if x[0] <= xm <= x[-1]:
            mask[:, int(np.argmin(np.abs(x - xm)))] = False
    runs = []
    for j, row in enumerate(mask):
        idx = np.flatnonzero(row)
        if len(idx):
            run = max(np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1), key=len)
            runs.append((j, run))
    if not runs:
        return None
    widest = max(len(r) for _, r in runs)
    target = at * (len(y) - 1)
    j, run = min(((j, r) for j, r in runs if len(r) >= 0.8 * widest), key=lambda jr: abs(jr[0] - target))
    return float(x[run].mean()), float(y[j])


def draw_pivot_map(ax_map, ax_outline, exp, colorbar: bool = False, legend_at=None) -> None:
    """What a model released at α does on each pivot: the regions where it returns (blue) and turns away
    (red), split by the line where it holds, which is CP(α); the rocket's true outline beneath on the same
    axial scale (``ax_outline`` shares the x axis). ``colorbar`` is accepted for old callers; the colour's
    strength is secondary and only noted in the legend. ``legend_at``: the legend's top centre (figure
    fractions), below the panels, in place of the map's upper left corner."""
    from matplotlib.patches import Patch

    k, unit = _scale(exp)
    s = exp.sweep
    deg = np.degrees(s.alpha)
    x = s.pivots * k
    cm = s.cm.T                                       # (α, pivot)
    dx = (x[-1] - x[0]) / max(len(x) - 1, 1)
    da = (deg[-1] - deg[0]) / max(len(deg) - 1, 1)
    # α = 0 has no moment on any pivot, and its row read "turns away" (red) on every pin: it takes the colour of the
    # limit α → 0 (the next angle's side, where the Barrowman CP decides, as the pivot table judges each pin), palest
    shown = cm.copy()
    if len(deg) > 1 and deg[0] == 0.0:
        shown[0] = np.copysign(1e-300, cm[1])
    ax_map.imshow(region_colours(shown), origin="lower", aspect="auto", interpolation="nearest",
                  extent=(x[0] - dx / 2, x[-1] + dx / 2, deg[0] - da / 2, deg[-1] + da / 2), rasterized=True)
    # α = 0 is zero for every pivot (no force): the holding line is drawn over α > 0 only.
    ax_map.contour(x, deg[1:], cm[1:], levels=[0.0], colors="black", linewidths=2.0)
    handles = [Patch(fc=REGIONS["returns"], alpha=0.6, label="returns (nose back into the wind)"),
               Patch(fc=REGIONS["turns away"], alpha=0.6, label="turns away"),
               ax_map.plot([], [], color="black", lw=2.0, label="holds: the balance line, CP(α)")[0]]
    marks = _marks(exp)
    for key, xm in marks.items():
        label, color, style = _mark(exp, key)
        handles.append(ax_map.axvline(xm * k, color=color, ls=style, lw=1.4, label=label))
    for name, mask in (("returns", cm[1:] > 0), ("turns\naway", cm[1:] < 0)):
        place = _label_place(mask, x, deg[1:], avoid=tuple(xm * k for xm in marks.values()))
        if place:
            ax_map.text(*place, name, ha="center", va="center", fontsize=9.5, weight="bold", color="black",
                        alpha=0.8, clip_on=True, linespacing=1.0)
    ax_map.set_ylabel("released at α (°)")
    ax_map.set_ylim(0, deg[-1])
    ax_map.set_title("moment about the pivot:\nwhere a model returns, holds or turns away")
    # Upper left: pivots near the nose return from every angle, so the legend hides little there.
    where = (dict(loc="upper left") if legend_at is None else
             dict(loc="upper center", bbox_to_anchor=legend_at, bbox_transform=ax_map.figure.transFigure, ncol=2,
                  frameon=False, borderaxespad=0.0))
    if legend_at is not None:   # in half the page beside the CP(α) legend: a label longer than "returns (nose back
        for h in handles:       # into the wind)" in two lines (the CG's "(assumed: as solid PLA)" ran into the other)
            h.set_label(_two_lines(h.get_label(), 33))
    ax_map.legend(handles=handles, fontsize=6, framealpha=0.92, title="deeper colour: stronger turn",
                  title_fontsize=5.5, **where)
    fore, aft = draw_outline(ax_outline, exp, k)
    ax_map.set_xlim(min(x[0], fore), max(x[-1], aft))   # (shared: fins swept past the aft end shown whole)
    ax_outline.set_xlabel(f"pivot position from the nose tip ({unit})")
    ax_map.tick_params(labelbottom=False)


def outline_height(exp, width: float) -> float:
    """The height (in ``width``'s unit) of an outline panel ``width`` wide that shows the rocket at its true
    shape over the pivot axis; a little more, so the panel's width, not its height, sets the scale."""
    x0, y0, x1, y1 = _outline(exp).bounds
    return float(1.16 * (y1 - y0) / max(x1 - x0, exp.rocket.overall_length) * width * 1.08)


MAP_HEIGHT = 3.6      # inches of the moment map in the stand-alone figures


@literal_text
def cp_vs_alpha_figure(exp, figsize=(6.4, 4.4)):
    """A Figure with the CP-vs-α plot."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    draw_cp_vs_alpha(fig.add_subplot(), exp)
    fig.suptitle(exp.rocket.name + caveat(exp.rocket), fontsize=10)
    return fig


@literal_text
def pivot_map_figure(exp, width: float = 7.2):
    """A Figure with the pivot × α moment map over the rocket's outline (at its true shape)."""
    from matplotlib.figure import Figure

    out = outline_height(exp, 0.86 * width)
    fig = Figure(figsize=(width, MAP_HEIGHT + out + 1.3), layout="constrained")
    ax_map, ax_out = fig.subplots(2, 1, sharex=True, height_ratios=[MAP_HEIGHT, out])
    draw_pivot_map(ax_map, ax_out, exp)
    fig.suptitle(exp.rocket.name + caveat(exp.rocket), fontsize=10)
    return fig


@literal_text
def pivot_figure(exp, width: float = 14.0):
    """Both plots side by side: what ``windtunnel pivot --plot`` writes."""
    from matplotlib.figure import Figure

    out = outline_height(exp, 0.92 * width * 1.35 / 2.35)
    fig = Figure(figsize=(width, MAP_HEIGHT + out + 1.3), layout="constrained")
    left, right = fig.subfigures(1, 2, width_ratios=[1.0, 1.35])
    draw_cp_vs_alpha(left.add_subplot(), exp)
    ax_map, ax_out = right.subplots(2, 1, sharex=True, height_ratios=[MAP_HEIGHT, out])
    draw_pivot_map(ax_map, ax_out, exp)
    fig.suptitle(f"{exp.rocket.name}: the emulated pivot experiment{caveat(exp.rocket)}", fontsize=11)
    return fig


def caveat(rocket) -> str:
    """What the title says of a model that is not a whole rocket as the pivot command's first line does (a part alone,
    named as the demo's title names it), or whose lengths rest on a guessed unit (every position on the axes)."""
    from ..inputs.mesh.scale import UNITS_GUESSED
    if not rocket.cp_assessed:
        return f" ({rocket.incomplete[0].split(':')[0]}: not a whole rocket)"
    if any(r.startswith(UNITS_GUESSED) for r in rocket.incomplete):
        return f" (the file's units guessed: {rocket.length_unit}; give --units)"
    return ""


@literal_text
def save(fig, path, dpi: int = 120) -> None:
    """Write a figure atomically (format from the suffix)."""
    from ..outputs import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else "png")
