"""Plots of the pivot experiment: CP against angle of attack, and the moment map over pivot × α.

Public entry points (the report uses them): ``cp_vs_alpha_figure(exp)``, ``pivot_map_figure(exp)`` and,
for drawing into axes of one's own, ``draw_cp_vs_alpha(ax, exp)`` and ``draw_pivot_map(ax_map, ax_outline,
exp)``. ``exp`` is a ``windtunnel.pivot.Experiment`` (from ``windtunnel.pivot.run(rocket)``).
Positions are shown in the design's length unit.
"""
from __future__ import annotations

import math

import numpy as np

from .. import units

MARKS = {"cg": ("CG (launch)", "tab:blue", "-"), "barrowman": ("Barrowman CP", "tab:red", "--"),
         "lateral": ("centre of lateral area", "tab:green", ":")}


def _scale(exp) -> tuple[float, str]:
    unit = exp.rocket.length_unit
    return units.to(1.0, unit), unit


def _marks(exp) -> dict:
    return {"cg": exp.cg, "barrowman": exp.barrowman_cp, "lateral": exp.lateral_centroid}


def draw_cp_vs_alpha(ax, exp) -> None:
    """CP(α) of the model with CG, Barrowman CP and centre of lateral area marked, and the memo's readings."""
    k, unit = _scale(exp)
    s = exp.sweep
    deg = np.degrees(s.alpha)
    ax.plot(deg, s.cp * k, color="black", lw=2, label="CP (this model)")
    for key, x in _marks(exp).items():
        label, color, style = MARKS[key]
        ax.axhline(x * k, color=color, ls=style, lw=1.3, label=f"{label} {x * k:.4g} {unit}")
    for r in exp.readings:
        if math.isfinite(r.cp):
            ax.plot(math.degrees(r.displacement), r.cp * k, "o", ms=7, mfc="white", mec="black", zorder=5)
            ax.annotate(f"pivot reading at {math.degrees(r.displacement):g}°: {r.cp * k:.4g} {unit}",
                        (math.degrees(r.displacement), r.cp * k), textcoords="offset points",
                        xytext=(-6, 10) if r.displacement > math.radians(45) else (6, 10), fontsize=8,
                        ha="right" if r.displacement > math.radians(45) else "left")
    ax.set_xlim(0, deg[-1])
    ax.set_xlabel("angle of attack α (°)")
    ax.set_ylabel(f"position from the nose tip ({unit})")
    ax.invert_yaxis()    # the nose at the top, as the rocket stands on the pad
    ax.set_title("centre of pressure against angle of attack")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def draw_outline(ax, exp, k: float) -> None:
    """The side outline (at the lateral-area roll) to scale, nose to the left, with the marks."""
    from matplotlib.patches import Polygon as Patch

    shape = exp.outline
    if shape is None:
        from ..aero.lateral import outline
        shape = outline(exp.rocket, exp.model.roll)
    geoms = getattr(shape, "geoms", [shape])
    zmax = 0.0
    for g in geoms:
        xy = np.asarray(g.exterior.coords) * k
        zmax = max(zmax, float(np.abs(xy[:, 1]).max()))
        ax.add_patch(Patch(xy, closed=True, fc="0.85", ec="0.2", lw=0.8))
    for key, x in _marks(exp).items():
        label, color, style = MARKS[key]
        ax.axvline(x * k, color=color, ls=style, lw=1.3)
    ax.set_ylim(-1.3 * zmax, 1.3 * zmax)
    ax.set_yticks([])
    ax.set_aspect("auto")


def draw_pivot_map(ax_map, ax_outline, exp, colorbar: bool = True) -> None:
    """Moment coefficient about the pivot over (pivot position × α), diverging colours, zero contour (= CP(α)),
    and the rocket's outline beneath on the same axial scale (``ax_outline`` shares the x axis)."""
    from matplotlib.colors import SymLogNorm

    k, unit = _scale(exp)
    s = exp.sweep
    deg = np.degrees(s.alpha)
    cm = s.cm.T                                       # (α, pivot)
    limit = float(np.nanmax(np.abs(cm))) or 1.0
    # Symmetric-log colours: the moment spans orders of magnitude, and the interest is near its zero.
    mesh = ax_map.pcolormesh(s.pivots * k, deg, cm, cmap="RdBu", shading="auto", rasterized=True,
                             norm=SymLogNorm(linthresh=0.01 * limit, vmin=-limit, vmax=limit))
    # α = 0 is zero for every pivot (no force): the contour is drawn over α > 0 only.
    ax_map.contour(s.pivots * k, deg[1:], cm[1:], levels=[0.0], colors="black", linewidths=1.8)
    ax_map.plot([], [], color="black", lw=1.8, label="moment zero = CP(α)")
    for key, x in _marks(exp).items():
        label, color, style = MARKS[key]
        ax_map.axvline(x * k, color=color, ls=style, lw=1.3, label=label)
    ax_map.set_ylabel("displacement α (°)")
    ax_map.set_ylim(0, deg[-1])
    ax_map.set_title("moment about the pivot: blue restoring (returns), red diverging")
    ax_map.legend(fontsize=7, loc="upper right")
    if colorbar:
        cb = ax_map.figure.colorbar(mesh, ax=[ax_map, ax_outline], shrink=0.9, pad=0.02)
        cb.set_label("C_m about the pivot (on A_ref·d)")
    draw_outline(ax_outline, exp, k)
    ax_outline.set_xlim(s.pivots[0] * k, s.pivots[-1] * k)
    ax_outline.set_xlabel(f"pivot position from the nose tip ({unit})")
    ax_map.tick_params(labelbottom=False)


def _outline_height_ratio(exp) -> float:
    """Height of the outline panel relative to the map's, so the outline is drawn close to true shape."""
    span = 2 * max(exp.sweep.reference_diameter / 2 + max((f.span for f in exp.rocket.fins), default=0.0), 1e-9)
    return float(np.clip(1.3 * span / exp.rocket.length * 3.0, 0.12, 0.5))


def cp_vs_alpha_figure(exp, figsize=(6.4, 4.4)):
    """A Figure with the CP-vs-α plot."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    draw_cp_vs_alpha(fig.add_subplot(), exp)
    fig.suptitle(exp.rocket.name, fontsize=10)
    return fig


def pivot_map_figure(exp, figsize=(7.2, 5.0)):
    """A Figure with the pivot × α moment map over the rocket's outline."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    ax_map, ax_out = fig.subplots(2, 1, sharex=True, height_ratios=[1.0, _outline_height_ratio(exp)])
    draw_pivot_map(ax_map, ax_out, exp)
    fig.suptitle(exp.rocket.name, fontsize=10)
    return fig


def pivot_figure(exp, figsize=(13.0, 5.2)):
    """Both plots side by side: what ``windtunnel pivot --plot`` writes."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    left, right = fig.subfigures(1, 2, width_ratios=[1.0, 1.25])
    draw_cp_vs_alpha(left.add_subplot(), exp)
    ax_map, ax_out = right.subplots(2, 1, sharex=True, height_ratios=[1.0, _outline_height_ratio(exp)])
    draw_pivot_map(ax_map, ax_out, exp)
    fig.suptitle(f"{exp.rocket.name}: the emulated pivot experiment", fontsize=11)
    return fig


def save(fig, path, dpi: int = 120) -> None:
    """Write a figure atomically (format from the suffix)."""
    from ..outputs import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else "png")
