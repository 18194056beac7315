"""The staged flight's plot: each stage's altitude and speed against the time since launch, the stack up to its
separation and then every stage on its own (the last upper stage and each spent one) to its landing, with the
events marked; the flight path and the ground track beside them.

The look is the single-stage plot's (flight_plots.py: the broken time axis for a long descent, the events as
dotted lines named with their time, the curves resampled densely by cubic Hermite interpolation on the
sampled velocities). A stage is told apart by its colour; the line is thick while a motor burns and dashed
from the ejection on (under its recovery device, tumbling from its apogee, or with none falling on its own
drag).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..flight import spent
from ..units import compass_text
from .flight_plots import (BREAK_AFTER, DENSE_STEP, LABEL_ROOM, MAX_POINTS, PAD_MARK, _mark_events, _time_axes,
                           dense_phases, write_figure)
from .literal import literal_text

# the stack, then each configuration it becomes as a booster drops (a three-stage's "stack without the booster"):
# greys and hues of their own, apart from the stages' (matplotlib's tab10 brown, pink, olive)
STACK_COLOURS = ("#444444", "#8c564b", "#e377c2", "#bcbd22")
STACK_COLOUR = STACK_COLOURS[0]
STAGE_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd")   # the last upper stage first, then each spent one
ALSO_WIDTH = 80        # characters of the "also:" line above the altitude panel (its width at 8 pt)
SAME_TIME = 0.05       # s: events closer than this share one line and one label
STYLE = {"powered": {"lw": 2.4}, "rail": {"lw": 2.4}, "coast": {"lw": 1.4}, "descent": {"lw": 1.4, "ls": "--"}}


def _dense_track(track):
    """A phase's samples resampled densely: (t, x, y, z, speed), positions by cubic Hermite on the velocities."""
    from scipy.interpolate import CubicHermiteSpline, PchipInterpolator
    t = track.t
    n = int(min(MAX_POINTS, max(2, math.ceil((t[-1] - t[0]) / DENSE_STEP) + 1)))
    grid = np.union1d(np.linspace(t[0], t[-1], n), t)
    pos = [CubicHermiteSpline(t, p, v)(grid) for p, v in ((track.x, track.vx), (track.y, track.vy),
                                                           (track.z, track.vz))]
    return grid, *pos, PchipInterpolator(t, track.speed)(grid)


def curves(staged) -> list[dict]:
    """What is drawn, per stage: {"label", "colour", "pieces": [(phase, t, x, y, z, speed)], "flight", "offset"}
    (times since launch; ``flight`` None for the stack, whose pieces are its phases to each separation)."""
    out = []
    for k, p in enumerate(staged.phases):
        if p.track is None or p.track.t.size < 2:
            continue
        label = "stack" if k == 0 else f"stack without the {staged.phases[k - 1].stage}"
        t, x, y, z, v = _dense_track(p.track)
        burnout = p.burnout.time if p.burnout is not None else t[-1]   # a separation delay: it coasts till then
        pieces = [(name, *(a[sel] for a in (t, x, y, z, v))) for name, sel in
                  (("powered", t <= burnout), ("coast", t >= burnout)) if sel.sum() >= 2]
        out.append({"label": label, "colour": STACK_COLOURS[k % len(STACK_COLOURS)], "flight": None, "offset": 0.0,
                    "stage": p.stage,
                    "pieces": pieces})
    for i, (label, f, off) in enumerate(_flown(staged)):
        pieces = [(ph.name, ph.t + off, ph.x, ph.y, ph.z, ph.speed) for ph in dense_phases(f)]
        out.append({"label": label + (" (spent)" if i else ""), "colour": STAGE_COLOURS[i % len(STAGE_COLOURS)],
                    "flight": f, "offset": off, "stage": label, "pieces": pieces})
    return out


def events(staged) -> list[tuple[str, str, float, float]]:
    """(label, colour, time since launch, altitude) of every event of the staged flight, in time order: the
    staging events in the stack's colour, each stage's own in its colour; events at the same moment (a
    booster's burnout, its separation and the next ignition) share one label."""
    marks = []      # (what, colour, time, altitude): the stack's staging events, then each stage's own
    first = staged.phases[0]
    if first.rail_exit_time is not None:
        marks.append(("rail exit", STACK_COLOUR, first.rail_exit_time, 0.0))
    ignitions = [p.ignition for p in staged.phases[1:]] + [staged.offset]
    for k, (p, ignition) in enumerate(zip(staged.phases, ignitions)):
        colour = STACK_COLOURS[k % len(STACK_COLOURS)]   # the configuration's that burns out and separates
        if p.burnout is not None:
            marks.append(("burnout", colour, p.burnout.time, p.burnout.altitude))
        marks.append(("separation", colour, p.separation.time, p.separation.altitude))
        marks.append(("ignition", colour, ignition, p.separation.altitude))
    for i, ((_, f, off), how) in enumerate(zip(_flown(staged), (None, *staged.descents))):
        colour = STAGE_COLOURS[i % len(STAGE_COLOURS)]
        # a spent stage's descent begins where its device opens or it starts to tumble (none: it falls on)
        start = "ejection" if how is None else {spent.RECOVERY: "recovery", spent.TUMBLES: "tumbles"}.get(how.kind)
        for what, e in (("burnout", f.burnout if how is None else None), ("apogee", f.apogee),
                        (start, f.ejection if start else None), ("main", f.main_deployment), ("landing", f.landing)):
            if e is not None:
                marks.append((what, colour, e.time + off, e.altitude))
    marks.sort(key=lambda m: m[2])
    groups = []     # [[what, …], colour, time, altitude]
    for what, colour, when, altitude in marks:
        if groups and when - groups[-1][2] < SAME_TIME:
            if what not in groups[-1][0]:
                groups[-1][0].append(what)
            groups[-1][1] = groups[-1][1] if groups[-1][1] == colour else "k"
            groups[-1][3] = max(groups[-1][3], altitude)
        else:
            groups.append([[what], colour, when, altitude])
    return [(", ".join(whats), colour, when, altitude) for whats, colour, when, altitude in groups]


def _flown(staged) -> list[tuple[str, object, float]]:
    """(stage's own name, Flight, offset) of the last upper stage and each spent one, flown to its landing."""
    return [(staged.flight_stage or "upper stage", staged.flight, staged.offset)] + \
        [(p.stage, f, off) for p, (_, f, off) in zip(staged.phases, staged.dropped)]


def time_split(staged) -> float | None:
    """Where the broken time axes switch from the ascents to the descents (None: one unbroken axis): after the
    last stage's ejection (or apogee), and after a spent stage's landing where that comes soon after it, or
    early enough that the axes can still be broken after it (its label then stays clear of the break)."""
    f, off, end = staged.flight, staged.offset, landing(staged)
    ascent = max([(f.ejection.time if f.ejection else f.apogee.time) + off]
                 + [d.apogee.time + o for _, d, o in staged.dropped])
    landings = [d.landing.time + o for _, d, o in staged.dropped]
    ascent = max([ascent] + [t for t in landings if t < BREAK_AFTER * ascent or BREAK_AFTER * 1.15 * t < end]) * 1.15
    return ascent if end > BREAK_AFTER * ascent else None


def landing(staged) -> float:
    """The last landing, s since launch."""
    return max(f.landing.time + off for _, f, off in _flown(staged))


def _priority(mark) -> int:
    """Which labels get the room first: staging, apogees, deployments, landings, burnouts, the rail exit."""
    words = mark[0].split(", ")
    order = ("separation", "apogee", "ejection", "main", "recovery", "tumbles", "landing", "burnout", "rail exit")
    return min(order.index(w) for w in words if w in order) if any(w in order for w in words) else len(order)


def _label_events(fig, axes: list, marks, drawn, top: float) -> None:
    """Name each event beside its line, in its stage's colour, the most telling first (``_priority``): at the top
    or the bottom of the altitude axis, whichever is away from the highest curve at its time, else further along
    its line, left or right of it, wherever its text's box (in display coordinates) crosses no curve, no marker
    and no label named before it; where there is no such place, it is named in a line above the axis instead."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)   # the axes' final sizes: the boxes are measured where they are drawn
    import textwrap
    # in the line above, in black, a stage's own event is named with it ("apogee, tumbles 4.6 s" read as whose?)
    owners = {c["colour"]: c["stage"] for c in drawn if c["flight"] is not None}
    crowded = _place_labels(axes, marks, drawn, top, renderer)
    while crowded:   # wrapped at the events, to stay over the altitude panel
        said = textwrap.wrap("; ".join(" ".join(filter(None, (owners.get(colour), f"{label} {when:.1f} s")))
                                       .replace(" ", "\u00a0") for label, colour, when, _ in crowded), ALSO_WIDTH - 6)
        axes[0].set_title("also: " + "\n".join(line.replace("\u00a0", " ") for line in said), fontsize=8,
                          loc="left")
        for ax in axes:   # the line above shrinks the axes: the rest placed again in the layout it leaves
            for t in [t for t in ax.texts if (t.get_gid() or "").startswith("event ")]:
                t.remove()
        fig.draw(renderer)
        more = _place_labels(axes, [m for m in marks if m not in crowded], drawn, top, renderer)
        if not more:
            break
        crowded += more


def _place_labels(axes: list, marks, drawn, top: float, renderer) -> list:
    """Place ``_label_events``'s labels; the marks of those with no free place are left out and returned."""
    crowded, taken = [], []
    for label, colour, when, altitude in sorted(marks, key=_priority):
        ax = next((a for a in axes if a.get_xlim()[0] <= when <= a.get_xlim()[1]), None)
        if ax is None:
            continue
        lo, hi = ax.get_xlim()
        curve = max([altitude] + [float(np.interp(when, p[1], p[4], left=0.0, right=0.0))
                                  for c in drawn for p in c["pieces"]]) / top
        ends = [(0.98, "top"), (0.02, "bottom")] if curve < 0.5 else [(0.02, "bottom"), (0.98, "top")]
        heights = ends + [(y, "center") for y in np.linspace(0.9, 0.1, 33)]
        sides = ("left", "right") if when - lo >= LABEL_ROOM * (hi - lo) else ("right",)
        note = None
        for (y, va), ha in ((h, s) for h in heights for s in sides):
            note = ax.annotate(f"{label} {when:.1f} s", (when, y), xycoords=("data", "axes fraction"),
                               rotation=90, va=va, ha="right" if ha == "left" else "left", fontsize=8,
                               color=colour, gid=f"event {label}")
            box = note.get_window_extent(renderer).padded(1.5)
            if _inside(box, ax.get_window_extent(renderer)) and not any(box.overlaps(b) for b in taken) \
                    and not _crosses(ax, box):
                taken.append(box)
                break
            note.remove()
            note = None
        if note is None:
            crowded.append((label, colour, when, altitude))
        else:
            note.set_in_layout(False)
    return crowded


def _inside(box, panel) -> bool:
    """Whether ``box`` lies within ``panel`` (display coordinates)."""
    return panel.x0 <= box.x0 and box.x1 <= panel.x1 and panel.y0 <= box.y0 and box.y1 <= panel.y1


def _crosses(ax, box) -> bool:
    """Whether any of ``ax``'s curves (and apogee markers) runs through ``box``, in display coordinates (the events'
    own dotted lines are not counted: a label stands beside them)."""
    for line in ax.get_lines():
        gid = line.get_gid() or ""
        if gid.startswith("stage "):
            if line.get_transform().transform_path(line.get_path()).intersects_bbox(box, filled=False):
                return True
        elif gid.startswith("apogee "):   # a marker: its point, grown by its size (points → pixels)
            x, y = line.get_transform().transform(line.get_xydata())[0]
            r = 0.5 * line.get_markersize() * ax.figure.dpi / 72
            if box.x0 - r <= x <= box.x1 + r and box.y0 - r <= y <= box.y1 + r:
                return True
    return False


@literal_text
def plot_staged(staged, path: str | Path, title: str = "") -> Path:
    """Write ``staged_figure`` as a PNG (or any format matplotlib writes by the file's suffix)."""
    return write_figure(staged_figure(staged, title), path)


@literal_text
def staged_figure(staged, title: str = ""):
    """Four panels: altitude and speed against the time since launch, the flight path and the ground track."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    fig = Figure(figsize=(12, 9), layout="constrained")
    grid = fig.add_gridspec(2, 2)
    drawn = curves(staged)
    split, end = time_split(staged), landing(staged)
    marks = events(staged)
    ax_h = _time_axes(fig, grid[0, 0], split, end, "time after launch (s)")
    ax_v = _time_axes(fig, grid[0, 1], split, end, "time after launch (s)")
    ax_p, ax_g = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    landed = 0
    east = np.concatenate([[0.0]] + [p[2] for c in drawn for p in c["pieces"]])
    middle = 0.5 * (float(east.min()) + float(east.max()))
    for c in drawn:
        for phase, t, x, y, z, v in c["pieces"]:
            style = {"color": c["colour"], **STYLE.get(phase, {})}
            for axes, values in ((ax_h, z), (ax_v, v)):
                for ax in axes:
                    ax.plot(t, values, gid=f"stage {c['label']}", **style)
            ax_p.plot(x, z, **style)
            ax_g.plot(x, y, **style)
        f = c["flight"]
        if f is not None:
            ax_h[0].plot([f.apogee.time + c["offset"]], [f.apogee.altitude], "^", color=c["colour"],
                         gid=f"apogee {c['label']}")
            ax_g.plot([f.landing.x], [f.landing.y], "v", color=c["colour"], zorder=3)
            east_side = f.landing.x > middle    # its label towards the track, not off the panel's edge
            ax_g.annotate(f"{c['stage']}: {f.landing.distance:.0f} m towards {compass_text(f.landing.bearing)}"
                          if f.landing.distance >= 1 else f"{c['stage']}: at the pad", (f.landing.x, f.landing.y),
                          fontsize=8, textcoords="offset points", xytext=(-4 if east_side else 4, 6 + 11 * landed),
                          ha="right" if east_side else "left")
            landed += 1
    top = max(max(float(p[4].max()) for c in drawn for p in c["pieces"]), 1e-9)
    for axes in (ax_h, ax_v):
        _mark_events(axes, [(label, when) for label, _, when, _ in marks], label=False)
    ax_h[0].set_ylabel("altitude above the pad (m)")
    ax_v[0].set_ylabel("speed over the ground (m/s)")
    handles = [Line2D([], [], color=c["colour"], lw=2, label=c["label"]) for c in drawn]
    handles += [Line2D([], [], color="k", lw=2.4, label="motor burning"),
                Line2D([], [], color="k", lw=1.4, ls="--", label="descent, from the ejection (or the tumble)")]
    ax_p.set_xlabel("east of the pad (m)")
    ax_p.set_ylabel("altitude (m)")
    ax_p.grid(alpha=0.3)
    # Below the panels: inside one it covered the path of a vertical flight, which runs up its middle
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=8, title="stage",
               title_fontsize=8)
    span = max(float(np.ptp(np.concatenate([p[2] for c in drawn for p in c["pieces"]]))), 1e-6)
    if span < 0.05 * top:
        ax_p.set_xlim(-0.05 * top, 0.05 * top)   # a vertical flight: keep it readable
    ax_g.plot([0], [0], label="pad", **PAD_MARK)
    ax_g.set_aspect("equal", adjustable="datalim")
    ax_g.set_xlabel("east of the pad (m)")
    ax_g.set_ylabel("north of the pad (m)")
    ax_g.grid(alpha=0.3)
    ax_g.set_title("ground track (▼ landing)", fontsize=9)
    fig.suptitle(title or "staged flight")
    _label_events(fig, ax_h, marks, drawn, top)     # last: the boxes are measured in the figure's final layout
    return fig
