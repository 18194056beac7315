"""Flight plots: altitude, speed and the signed acceleration along the axis against time, and the flight path;
for a rigid flight also the angle of attack against time and the ground track (plan view of flight and drift).

The whole flight is shown to landing: where the descent is long, each time panel is broken in two (the
ascent on a wide axis, the descent on a narrow one), so the climb is not squashed. The curves are the
flight's samples resampled densely within each phase: positions by cubic Hermite interpolation on the
sampled velocities (the integrator's own third-order dense output), the rest by monotone cubics (PCHIP),
so no straight segments show and nothing overshoots. Agg, written atomically.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..outputs import atomic_path
from ..units import compass_text
from .literal import literal_text

PHASE_COLOURS = {"rail": "#7f7f7f", "powered": "#d62728", "coast": "#1f77b4", "descent": "#2ca02c"}
DENSE_STEP = 0.01     # s between resampled points (at most MAX_POINTS per phase)
MAX_POINTS = 4000
BREAK_AFTER = 2.5     # break the time axes when the landing comes later than this × the ascent shown
LABEL_ROOM = 0.035    # of an axis's width: an event's rotated label beside its line


@dataclass(frozen=True)
class Phase:
    """One phase of the flight resampled densely: time, positions, speed, axial acceleration, α (rad)."""
    name: str
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    alpha: np.ndarray | None


def dense_phases(flight) -> list[Phase]:
    """The flight's phases resampled on a fine time grid (see the module's docstring)."""
    from scipy.interpolate import CubicHermiteSpline, PchipInterpolator

    t = flight.t
    y = flight.y if flight.y is not None else np.zeros_like(t)
    vy = flight.vy if flight.vy is not None else np.zeros_like(t)
    accel = flight.axial_acceleration if flight.axial_acceleration is not None else flight.acceleration
    out = []
    for name, start, end in flight.phases:
        sel = (t >= start) & (t <= end)
        ts = t[sel]
        if ts.size < 2:
            continue
        n = int(min(MAX_POINTS, max(2, math.ceil((ts[-1] - ts[0]) / DENSE_STEP) + 1)))
        grid = np.union1d(np.linspace(ts[0], ts[-1], n), ts)   # keep every sample: peaks stay where they are

        def hermite(p, dp):
            return CubicHermiteSpline(ts, p[sel], dp[sel])(grid)

        def pchip(v):
            return PchipInterpolator(ts, v[sel])(grid)
        out.append(Phase(name, grid, hermite(flight.x, flight.vx), hermite(y, vy), hermite(flight.z, flight.vz),
                         pchip(flight.speed), pchip(accel),
                         pchip(flight.alpha) if flight.alpha is not None else None))
    return out


def events(flight, opening: str = "ejection", charge=None) -> list[tuple[str, float]]:
    """(label, time) of the flight's events that happened, in time order. ``opening``: the name of
    ``flight.ejection`` ("deployment" where the device opens a deployment delay after its event, as fly's rows
    say); ``charge``: the motor's charge before it (``ejection.charge_event``), marked as its own event."""
    marks = [("rail exit", flight.rail_exit.time if flight.rail_exit else None),
             ("burnout", flight.burnout.time if flight.burnout else None), ("apogee", flight.apogee.time),
             ("ejection charge", charge.time if charge is not None else None),
             # (a main alone flown as set: the apogee opens nothing, so no opening is marked there)
             (opening, flight.ejection.time if flight.ejection and not flight.opens_nothing else None),
             ("main opens", _main_time(flight)), ("landing", flight.landing.time)]
    return sorted(((label, when) for label, when in marks if when is not None), key=lambda m: m[1])


def _main_time(flight) -> float | None:
    """When a dual deploy's main opened on the way down; None without one, or when it opened with the first
    device (set above where that deployed: the ejection's mark is its)."""
    main, first = flight.main_deployment, flight.ejection
    if main is None or (first is not None and main.time - first.time < 1e-6):
        return None
    return main.time


def _event_altitudes(flight, opening: str, charge) -> dict[str, float]:
    return {"rail exit": 0.0, "burnout": flight.burnout.altitude if flight.burnout else 0.0,
            "apogee": flight.apogee.altitude, opening: flight.ejection.altitude if flight.ejection else 0.0,
            "ejection charge": charge.altitude if charge is not None else 0.0,
            "main opens": flight.main_deployment.altitude if flight.main_deployment else 0.0, "landing": 0.0}


def time_split(flight) -> float | None:
    """Where the broken time axes switch from the ascent to the descent (None: one unbroken axis)."""
    ascent = (flight.ejection.time if flight.ejection else flight.apogee.time) * 1.15
    return ascent if flight.landing.time > BREAK_AFTER * ascent else None


@literal_text
def plot_flight(flight, path: str | Path, title: str = "", opening: str = "ejection", charge=None) -> Path:
    """Write ``flight_figure`` as a PNG (or any format matplotlib writes by the file's suffix)."""
    return write_figure(flight_figure(flight, title, opening, charge), path)


@literal_text
def write_figure(fig, path: str | Path) -> Path:
    """Save a figure atomically in the format its file's suffix names (PNG without one)."""
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=110, format=target.suffix.lstrip(".") or "png")
    return target


@literal_text
def flight_figure(flight, title: str = "", opening: str = "ejection", charge=None):
    """Four panels (six for a rigid flight): altitude, speed, acceleration against time, the flight path; α
    against time and the ground track. Each time panel is a list of one or two axes (broken time axis).
    ``opening``, ``charge``: as ``events`` names them."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    rigid = flight.alpha is not None
    fig = Figure(figsize=(12, 12 if rigid else 8.5), layout="constrained")
    grid = fig.add_gridspec(3 if rigid else 2, 2)
    phases = dense_phases(flight)
    split = time_split(flight)
    marks = events(flight, opening, charge)

    ax_h = _time_axes(fig, grid[0, 0], split, flight.landing.time)
    ax_v = _time_axes(fig, grid[0, 1], split, flight.landing.time)
    ax_a = _time_axes(fig, grid[1, 0], split, flight.landing.time)
    for p in phases:
        colour = PHASE_COLOURS.get(p.name, "k")
        for axes, values in ((ax_h, p.z), (ax_v, p.speed), (ax_a, p.acceleration)):
            for ax in axes:
                ax.plot(p.t, values, color=colour, label=p.name)
    ax_h[0].plot([flight.apogee.time], [flight.apogee.altitude], "k^")
    ax_h[0].set_ylabel("altitude above the pad (m)")
    ax_v[0].set_ylabel("speed over the ground (m/s)" if rigid else "speed (m/s)")
    ax_a[0].set_ylabel("acceleration along the axis (m/s²)\n+ speeding up, − slowing down")
    for ax in ax_a:
        ax.axhline(0.0, color="k", lw=0.6)
    top = max(float(flight.z.max()), 1e-9)
    heights = {name: altitude / top for name, altitude in _event_altitudes(flight, opening, charge).items()}
    for axes in (ax_h, ax_v, ax_a):
        _mark_events(axes, marks, label=axes is ax_h, heights=heights)

    ax_p = fig.add_subplot(grid[1, 1])
    for p in phases:
        ax_p.plot(p.x, p.z, color=PHASE_COLOURS.get(p.name, "k"), zorder=_under(p))
    ax_p.set_xlabel("east of the pad (m)" if rigid else "downrange distance (m)")
    ax_p.set_ylabel("altitude (m)")
    ax_p.grid(alpha=0.3)
    ax_p.legend(*ax_h[0].get_legend_handles_labels(), loc="upper right", fontsize=8, title="phase",
                title_fontsize=8)
    span = max(float(np.ptp(flight.x)), 1e-6)
    if span < 0.05 * max(float(flight.z.max()), 1.0):
        ax_p.set_xlim(-0.05 * flight.z.max(), 0.05 * flight.z.max())   # a vertical flight: keep it readable
    if rigid:
        ax_alpha = fig.add_subplot(grid[2, 0])
        _alpha_panel(ax_alpha, flight, phases, split or flight.landing.time)
        _mark_events([ax_alpha], [m for m in marks if m[1] <= ax_alpha.get_xlim()[1]], label=False)
        _ground_track(fig.add_subplot(grid[2, 1]), flight, phases)
    fig.suptitle(title or "flight")
    return fig


def _time_axes(fig, cell, split: float | None, landing: float, xlabel: str = "time after ignition (s)") -> list:
    """One time axis from launch to landing, or (split) a wide ascent axis and a narrow descent axis beside
    it sharing its y scale, with the break drawn as two slanted strokes."""
    if split is None:
        ax = fig.add_subplot(cell)
        ax.set_xlim(0.0, landing * 1.02)
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        return [ax]
    sub = cell.subgridspec(1, 2, width_ratios=(3, 1), wspace=0.04)
    left = fig.add_subplot(sub[0])
    right = fig.add_subplot(sub[1], sharey=left)
    left.set_xlim(0.0, split)
    right.set_xlim(split, landing + 0.02 * (landing - split))
    left.spines["right"].set_visible(False)
    right.spines["left"].set_visible(False)
    right.tick_params(axis="y", left=False, labelleft=False)
    left.set_xlabel(xlabel)
    right.set_xlabel("… descent (s)")
    for ax, x, d in ((left, 1.0, 0.012), (right, 0.0, 0.036)):   # the same stroke on axes 3:1 wide
        ax.grid(alpha=0.3)
        for y in (0.0, 1.0):
            ax.plot([x - d, x + d], [y - 0.02, y + 0.02], transform=ax.transAxes, color="k", lw=0.8, clip_on=False)
    return [left, right]


def _mark_events(axes: list, marks, label: bool, heights: dict | None = None) -> None:
    """A dotted line at each event on the axis whose time range holds it; named with its time if ``label``:
    beside the line on its left, or on its right where the event before it (or the axis's edge) is too close,
    and at the top or the bottom, whichever is away from the curve (``heights``: event → fraction of the
    y range the curve is at)."""
    previous = {}
    for name, when in marks:
        for ax in axes:
            lo, hi = ax.get_xlim()
            if not lo <= when <= hi:
                continue
            ax.axvline(when, color="k", lw=0.6, ls=":", gid=f"event {name}")
            if label:
                room = LABEL_ROOM * (hi - lo)
                right = when - max(previous.get(id(ax), lo), lo) < room and hi - when >= room
                top = (heights or {}).get(name, 0.0) < 0.5
                ax.annotate(f"{name} {when:.1f} s", (when, 0.98 if top else 0.02),
                            xycoords=("data", "axes fraction"), rotation=90, va="top" if top else "bottom",
                            ha="left" if right else "right", fontsize=8, gid=f"event {name}")
            previous[id(ax)] = when
            break


def _alpha_panel(ax, flight, phases, end: float) -> None:
    """Angle of attack against time from rail exit (on the pad it is the wind's angle, not flight) to ejection
    (under canopy it has no meaning)."""
    start = flight.rail_exit.time if flight.rail_exit else 0.0
    stop = flight.ejection.time if flight.ejection else flight.landing.time
    for p in phases:
        sel = (p.t >= start) & (p.t <= stop)
        if sel.any() and p.alpha is not None:
            ax.plot(p.t[sel], np.degrees(p.alpha[sel]), color="#9467bd")
    d = flight.dynamics
    if d is not None:
        ax.axhline(math.degrees(d.alpha_rail_exit), color="k", lw=0.6, ls=":")
        ax.annotate(f"rail exit {math.degrees(d.alpha_rail_exit):.1f}°", (start, math.degrees(d.alpha_rail_exit)),
                    fontsize=8, va="bottom")
    ax.set_xlim(0.0, end)
    ax.set_xlabel("time after ignition (s)")
    ax.set_ylabel("angle of attack (°)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)


def _under(phase) -> float:
    """A path's drawing order: the descent beneath the climb, which a vertical flight's fall back down the same line
    hid (a path of one green line, its rail, burn and coast unseen)."""
    return 1.9 if phase.name == "descent" else 2.0


# The pad on a ground track: an open square wider than the other marks, beneath them, so that a landing (or apogee)
# at the pad shows inside it (a filled square drawn over them hid a landing ▼ at the pad)
PAD_MARK = {"marker": "s", "ms": 11, "mfc": "none", "mec": "k", "mew": 1.2, "ls": "none", "zorder": 2.5}
OVERLAP = 0.02     # of the track's extent: apogee and landing nearer than this overlap on the plot
MARK_APART = 4.0   # points: each moved so far aside (a marker is 6 points across)


def _ground_track(ax, flight, phases) -> None:
    """Plan view: the flight's and the drift's track over the ground, pad, apogee and landing marked."""
    from matplotlib.transforms import offset_copy
    for p in phases:
        ax.plot(p.x, p.y, color=PHASE_COLOURS.get(p.name, "k"), label=p.name, zorder=_under(p))
    ax.plot([0], [0], label="pad", **PAD_MARK)
    land = flight.landing
    xs = [0.0, flight.apogee.x, land.x] + [float(v) for p in phases for v in (min(p.x), max(p.x)) if len(p.x)]
    ys = [0.0, flight.apogee.y, land.y] + [float(v) for p in phases for v in (min(p.y), max(p.y)) if len(p.y)]
    # apogee and landing at one spot (a vertical flight's, both at the pad): set apart side by side, a few points
    # each way, as one ▲ over one ▼ read as an hourglass
    span = max(max(xs) - min(xs), max(ys) - min(ys))
    together = math.hypot(flight.apogee.x - land.x, flight.apogee.y - land.y) <= OVERLAP * span or span == 0
    for event, mark, name, side in ((flight.apogee, "k^", "apogee", -1), (land, "kv", "landing", 1)):
        shifted = offset_copy(ax.transData, fig=ax.figure, x=side * MARK_APART, units="points") if together \
            else ax.transData
        ax.plot([event.x], [event.y], mark, label=name, zorder=3, transform=shifted)
    # the label towards the middle of the track, so that it never runs past the axes (a landing at the east end
    # of the track had "75 m towards 90°" cut by the frame)
    east = land.x > (min(xs) + max(xs)) / 2
    said = "at the pad" if round(land.distance) == 0 else f"{land.distance:.0f} m towards {compass_text(land.bearing)}"
    ax.annotate(said, (land.x, land.y), fontsize=8, textcoords="offset points",
                xytext=(-4 if east else 4 + (MARK_APART if together else 0), 6), ha="right" if east else "left")
    wind = flight.dynamics.wind if flight.dynamics else None
    if wind and wind.get("speed"):
        b = math.radians(wind["from_deg"])
        ax.annotate("", xy=(0.12 - 0.08 * math.sin(b), 0.85 - 0.08 * math.cos(b)), xytext=(0.12, 0.85),
                    xycoords="axes fraction", arrowprops={"arrowstyle": "->", "color": "#555"})
        ax.annotate(f"wind {wind['speed']:.3g} m/s", (0.12, 0.92), xycoords="axes fraction", fontsize=8, ha="center")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east of the pad (m)")
    ax.set_ylabel("north of the pad (m)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("ground track", fontsize=9)
