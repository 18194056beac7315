"""Flight plots: altitude, speed and acceleration against time, and the flight path (Agg, written atomically)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..outputs import atomic_path

PHASE_COLOURS = {"rail": "#7f7f7f", "powered": "#d62728", "coast": "#1f77b4", "descent": "#2ca02c"}


def plot_flight(flight, path: str | Path, title: str = "") -> Path:
    """Four panels in one PNG (or any format matplotlib writes by the file's suffix)."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 8), layout="constrained")
    ax_h, ax_v, ax_a, ax_p = fig.subplots(2, 2).ravel()
    t, speed = flight.t, flight.speed
    for name, start, end in flight.phases:
        sel = (t >= start) & (t <= end)
        colour = PHASE_COLOURS.get(name, "k")
        ax_h.plot(t[sel], flight.z[sel], color=colour, label=name)
        ax_v.plot(t[sel], speed[sel], color=colour)
        ax_a.plot(t[sel], flight.acceleration[sel], color=colour)
        ax_p.plot(flight.x[sel], flight.z[sel], color=colour)
    # Time axes up to a little after ejection: the long descent would squash the interesting part.
    end = (flight.ejection.time if flight.ejection else flight.landing.time) * 1.25
    for ax in (ax_h, ax_v, ax_a):
        ax.set_xlim(0, min(end, flight.landing.time))
        ax.set_xlabel("time after ignition (s)")
        ax.grid(alpha=0.3)
    marks = [("rail exit", flight.rail_exit.time if flight.rail_exit else None),
             ("burnout", flight.burnout.time), ("apogee", flight.apogee.time),
             ("ejection", flight.ejection.time if flight.ejection else None)]
    top = ax_h.get_ylim()[1]
    for k, (label, when) in enumerate(marks):
        if when is not None:   # labels at staggered heights: apogee and ejection are often close together
            ax_h.axvline(when, color="k", lw=0.6, ls=":")
            ax_h.annotate(label, (when, top * (0.98 - 0.12 * (k % 2))), rotation=90, va="top", ha="right",
                          fontsize=8)
    ax_h.set_ylabel("altitude above the pad (m)")
    ax_h.legend(loc="lower right", fontsize=8)
    ax_h.plot([flight.apogee.time], [flight.apogee.altitude], "k^")
    ax_v.set_ylabel("speed (m/s)")
    ax_a.set_ylabel("acceleration (m/s²)")
    ax_p.set_xlabel("downrange distance (m)")
    ax_p.set_ylabel("altitude (m)")
    ax_p.grid(alpha=0.3)
    span = max(float(np.ptp(flight.x)), 1e-6)
    if span < 0.05 * max(float(flight.z.max()), 1.0):
        ax_p.set_xlim(-0.05 * flight.z.max(), 0.05 * flight.z.max())   # a vertical flight: keep it readable
    fig.suptitle(title or "flight")
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=110, format=target.suffix.lstrip(".") or "png")
    return target
