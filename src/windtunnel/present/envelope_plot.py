"""The stability envelope as a small plot: margin against angle of attack, the required margin, the crosswind."""
from __future__ import annotations

import math

import numpy as np

from .report_layout import GREY, INK, WARN
from ..units import height_text

STATE_STYLE = {"launch": ("-", 1.0), "rail exit": ("--", 1.0), "burnout": ("-", 0.45)}


def envelope_plot(ax, env, names: dict[str, str] | None = None) -> None:
    """Margin (calibers) against α for each state, the required-margin line, the limit angle and, with a rail
    exit, the crosswind scale along the top (Envelope.crosswind: V·tan α off a plumb rail). ``names``: a state's
    legend label in place of its own name (the launch state of a design with no motor is "without a motor")."""
    deg = np.degrees(env.alpha)
    for s in env.states:
        style, alpha = STATE_STYLE.get(s.state, ("-", 1.0))
        ax.plot(deg, s.margin, style, color=INK, alpha=alpha, lw=1.0, label=(names or {}).get(s.state, s.state))
    ax.axhline(env.required, color=WARN, lw=0.8)
    ax.axhline(0.0, color=GREY, lw=0.6)
    lim = env.alpha_limit
    if lim is not None:
        ax.axvline(math.degrees(lim), color=WARN, lw=0.6, ls=":")
    ax.set_xlim(0, 90)
    ax.set_xticks(range(0, 91, 15))
    finite = np.concatenate([s.margin[np.isfinite(s.margin)] for s in env.states] + [np.array([env.required, 0.0])])
    low, high = float(finite.min()), float(finite.max())
    ax.set_ylim(low - 0.1 * (high - low + 1e-9), high + 0.15 * (high - low + 1e-9))
    x, y, ha, va = _required_label_place(ax, env, deg)
    ax.text(x, y, f"{env.required:g} cal required", color=WARN, fontsize=6, ha=ha, va=va)
    ax.set_xlabel("angle of attack α (°)", fontsize=6.5, labelpad=1)
    ax.set_ylabel("margin (cal)", fontsize=6.5, labelpad=1)
    ax.tick_params(labelsize=6, pad=1)
    # Where no curve, line or label runs (matplotlib's "best" weighs the lines and texts drawn so far).
    ax.legend(fontsize=5.5, loc="best", frameon=False, handlelength=1.6)
    if env.rail_speed is not None and env.rail_speed > 0:
        forward, inverse, reach = _crosswind_scale(env)
        top = ax.secondary_xaxis("top", functions=(forward, inverse))
        ticks = [w for w in (0, 2, 5, 10, 20, 50) if inverse(w) <= min(80.0, reach)]
        top.set_xticks(ticks)
        top.tick_params(labelsize=6, pad=1)
        w = env.max_crosswind
        wind = "no max" if w is None or not math.isfinite(w) else f"max {w:.1f}"
        # (the limit is a wind given at 10 m: the crosswind it gives at the rail's top, on the day's profile)
        limit = f"{env.limit_at_rail_top:.1f}" + ("" if abs(env.rail_top_ratio - 1.0) < 1e-3 else
                                                  f" ({env.wind_limit:.1f} at {height_text(env.wind_height)})")
        top.set_xlabel(f"crosswind at rail exit, m/s · {wind} · limit {limit}", fontsize=6.5,
                       labelpad=2, color=WARN if w is not None and w < env.limit_at_rail_top else INK)
    else:
        ax.set_title("margin against α (no rail exit: no crosswind scale)", fontsize=6.5, pad=2)


def _crosswind_scale(env):
    """(α° -> W, W -> α°, the largest α° a wind reaches) of the top scale: W = V·tan α off a plumb rail; off a
    tilted one Envelope.crosswind (V sin α / cos(α − β)), so the scale meets the α limit at the max crosswind its
    label gives (it drew V·tan α: 9.4 m/s at alpha.toml's α limit off a 20° rail leaning downwind, the label 8.6).
    W rises with α (dW/dα ∝ cos β); past where no wind reaches α (leaning into it) the scale, kept invertible over
    the plot's 0-90°, rises on steeply and bears no ticks."""
    v = env.rail_speed
    if not env.rail_tilt:
        return (lambda a: v * np.tan(np.radians(np.clip(a, 0, 89.9))),
                lambda w: np.degrees(np.arctan(np.asarray(w) / v)), 90.0)
    deg = np.linspace(0.0, 90.0, 1801)
    w = np.array([env.crosswind(math.radians(d)) for d in deg])
    finite = np.isfinite(w)
    reach = float(deg[finite].max() if finite.all() else deg[int(np.argmax(~finite)) - 1])
    w = np.where(deg <= reach, w, np.interp(reach, deg, w) * 2.0 ** (deg - reach))
    return lambda a: np.interp(a, deg, w), lambda x: np.interp(x, w, deg), reach


LABEL_SPAN_DEG, LABEL_HEIGHT = 24.0, 0.09   # the required-margin label: its width in α, its height in axes


def _required_label_place(ax, env, deg) -> tuple[float, float, str, str]:
    """(x, y, ha, va) of the required-margin label: at the left or right end of its line, above or below it,
    wherever the curves keep furthest from it (and the limit angle's line does not cross it)."""
    low, high = ax.get_ylim()
    h = LABEL_HEIGHT * (high - low)
    lim = math.degrees(env.alpha_limit) if env.alpha_limit is not None else None
    best, place = -math.inf, None
    for x0, x1, x, ha in ((0.0, LABEL_SPAN_DEG, 1.0, "left"), (90.0 - LABEL_SPAN_DEG, 90.0, 89.0, "right")):
        inside = (deg >= x0) & (deg <= x1)
        for y0, y1, va in ((env.required, env.required + h, "bottom"), (env.required - h, env.required, "top")):
            # each curve's distance from the label's band (negative: it runs through it)
            gaps = [np.nanmin(np.maximum(y0 - m, m - y1)) for m in (s.margin[inside] for s in env.states)
                    if np.isfinite(m).any()]
            clearance = min(gaps, default=math.inf)
            if lim is not None and x0 <= lim <= x1:
                clearance = min(clearance, 0.0)
            if clearance > best + 1e-9:
                best, place = clearance, (x, env.required, ha, va)
    return place
