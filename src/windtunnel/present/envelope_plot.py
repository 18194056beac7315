"""The stability envelope as a small plot: margin against angle of attack, the required margin, the crosswind."""
from __future__ import annotations

import math

import numpy as np

from .report_layout import GREY, INK, WARN

STATE_STYLE = {"launch": ("-", 1.0), "rail exit": ("--", 1.0), "burnout": ("-", 0.45)}


def envelope_plot(ax, env, names: dict[str, str] | None = None) -> None:
    """Margin (calibers) against α for each state, the required-margin line, the limit angle and, with a rail
    exit, the crosswind scale W = V·tan α along the top (envelope.py). ``names``: a state's legend label in
    place of its own name (the launch state of a design with no motor is "without a motor")."""
    deg = np.degrees(env.alpha)
    for s in env.states:
        style, alpha = STATE_STYLE.get(s.state, ("-", 1.0))
        ax.plot(deg, s.margin, style, color=INK, alpha=alpha, lw=1.0, label=(names or {}).get(s.state, s.state))
    ax.axhline(env.required, color=WARN, lw=0.8)
    ax.axhline(0.0, color=GREY, lw=0.6)
    ax.text(1, env.required, f"{env.required:g} cal required", color=WARN, fontsize=6, ha="left", va="bottom")
    lim = env.alpha_limit
    if lim is not None:
        ax.axvline(math.degrees(lim), color=WARN, lw=0.6, ls=":")
    ax.set_xlim(0, 90)
    ax.set_xticks(range(0, 91, 15))
    finite = np.concatenate([s.margin[np.isfinite(s.margin)] for s in env.states] + [np.array([env.required, 0.0])])
    low, high = float(finite.min()), float(finite.max())
    ax.set_ylim(low - 0.1 * (high - low + 1e-9), high + 0.15 * (high - low + 1e-9))
    ax.set_xlabel("angle of attack α (°)", fontsize=6.5, labelpad=1)
    ax.set_ylabel("margin (cal)", fontsize=6.5, labelpad=1)
    ax.tick_params(labelsize=6, pad=1)
    ax.legend(fontsize=5.5, loc="lower left", frameon=False, handlelength=1.6)
    if env.rail_speed is not None and env.rail_speed > 0:
        v = env.rail_speed
        top = ax.secondary_xaxis("top", functions=(lambda a: v * np.tan(np.radians(np.clip(a, 0, 89.9))),
                                                   lambda w: np.degrees(np.arctan(np.asarray(w) / v))))
        ticks = [w for w in (0, 2, 5, 10, 20, 50) if math.degrees(math.atan(w / v)) <= 80]
        top.set_xticks(ticks)
        top.tick_params(labelsize=6, pad=1)
        w = env.max_crosswind
        wind = "any" if w is None or not math.isfinite(w) else f"{w:.1f}"
        top.set_xlabel(f"crosswind at rail exit, m/s · max {wind} · limit {env.wind_limit:.1f}", fontsize=6.5,
                       labelpad=2, color=WARN if w is not None and w < env.wind_limit else INK)
    else:
        ax.set_title("margin against α (no rail exit: no crosswind scale)", fontsize=6.5, pad=2)
