"""A dispersion on one page: the landing scatter with its 1σ/2σ/3σ ellipses (a normal fit) and its own extent around
the pad, and the
apogee and smallest-margin histograms (the required margin marked)."""
from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np

from ..outputs import atomic_path
from .literal import literal_text


SIGMA_LINES = ("-", "-.", ":")   # 1σ, 2σ, 3σ


@literal_text
def dispersion_plot(rows: list[dict], facts: dict, path: str, required: float, title: str,
                    staged: bool = False) -> None:
    """``staged``: a design flown staged (its upper configurations' margins in the smallest too)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Ellipse

    from ..studies.dispersion_summary import margins_words, share_text, spent_distances

    flown = [r for r in rows if not r.get("error")]
    fig, (ground, apogee, margin) = plt.subplots(1, 3, figsize=(13, 4.4), gridspec_kw={"width_ratios": [1.3, 1, 1]})
    missing = len(rows) - len(flown)
    fig.suptitle(title + (f" ({missing} not flown: see the table's error)" if missing else ""))
    if not flown:   # every sample grounded (or failed): empty panels say so rather than show bare axes
        for ax in (ground, apogee, margin):
            ax.text(0.5, 0.5, "no sample was flown", ha="center", va="center", transform=ax.transAxes)
            ax.set_xticks([])
            ax.set_yticks([])
        _save(fig, path)
        return
    east = np.array([r["landing_east"] for r in flown])
    north = np.array([r["landing_north"] for r in flown])
    ready = np.array([r["ready"] for r in flown])
    # (neither go nor no-go: one reading of the design GO and the other NO-GO; not drawn as a go)
    for word, size, alpha, colour in (("go", 6, 0.5, "tab:blue"), ("no-go", 8, 0.7, "tab:red"),
                                      ("incomplete", 8, 0.7, "tab:gray")):
        if (ready == word).any():
            ground.scatter(east[ready == word], north[ready == word], s=size, alpha=alpha, color=colour,
                           label=f"landing ({word})", zorder=3)
    for k, key in enumerate(d[:-len("_distance")] for d in spent_distances(flown)):
        ground.scatter([r[f"{key}_east"] for r in flown], [r[f"{key}_north"] for r in flown], s=10, marker="x",
                       linewidths=0.8, alpha=0.6, color=("tab:gray", "tab:brown", "tab:olive")[k % 3],
                       label=f"spent stage {key.split('_')[2]} lands")   # a staged design's
    # hollow and under the landings: a calm day's all land on it
    ground.plot([0], [0], marker="^", color="black", mfc="none", markersize=9, linestyle="none", label="pad",
                zorder=2)
    for e in facts.get("landing_ellipses", []):
        # the patch's angle is counter-clockwise from east; the ellipse's bearing is clockwise from north
        ground.add_patch(Ellipse((e["east"], e["north"]), 2 * e["semi_major"], 2 * e["semi_minor"],
                                 # over the landings (unfilled: a line, hiding none): under 1,000 dots the
                                 # 1σ one, the summary's first, was covered whole
                                 angle=90.0 - e["bearing_deg"], fill=False, color="tab:orange", zorder=4,
                                 # one colour, told apart by line (the extent's green is dashed)
                                 linewidth=1.6 - 0.3 * e["sigma"], linestyle=SIGMA_LINES[(e["sigma"] - 1) % 3],
                                 label=f"{e['sigma']}σ normal fit: holds {100 * e['holds']:.0f} % "
                                       f"({share_text(e)} if normal)"))
    if facts.get("landing_ellipses"):   # what the sample shows, beside the fit (none lands upwind in a wind ≥ 0)
        hull = _hull(east, north)
        ground.plot(*hull.T, color="tab:green", linestyle="--", linewidth=1.2, label="the landings' extent",
                    zorder=2.5)
        ends = _line_ends(hull)
        if ends is not None:   # landings on a line (a wind from one direction): its ends marked, or it hides
            ground.plot(*ends.T, color="tab:green", linestyle="none", marker="D", mfc="none", markersize=8, zorder=2.5)
    ground.set_aspect("equal", adjustable="datalim")
    _at_least(ground, GROUND_HALF_WIDTH)
    ground.set_xlabel("east of the pad (m)")
    ground.set_ylabel("north of the pad (m)")
    ground.set_title("where it lands (ellipses: a normal fit)" if facts.get("landing_ellipses") else
                     f"where it lands (no ellipses: {len(flown)} flights)")
    ground.grid(alpha=0.3)
    # below the panel: over it, the legend hid a line of landings (a wind from one direction)
    ground.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2)
    _histogram(apogee, [r["apogee_altitude"] for r in flown], "apogee (m)", "apogee", facts, "apogee_altitude")
    margins = [r["min_margin_cal"] for r in flown if math.isfinite(r["min_margin_cal"])]
    # a tumble has no margin to put on an axis (-inf): counted in words, so an empty panel is not read as none
    tumbled = sum(r["min_margin_cal"] == -math.inf for r in flown)
    go = facts.get("p_below_required_margin_go", 0)
    _histogram(margin, margins,
               textwrap.fill(f"smallest margin (cal): {margins_words(staged)}, at the α of its wind", 52)
               + (f"\n({tumbled} tumbled: no margin, not drawn)" if tumbled else ""),
               # one probability a line: side by side they ran past the figure's right edge ("100.0 %, … 100.0 9")
               f"margin: P(< {required:g} cal) = {100 * facts.get('p_below_required_margin', 0):.1f} %\n"
               f"P(no-go) = {100 * facts.get('p_no_go', 0):.1f} % of {facts.get('assessed', len(flown))} samples\n"
               # the share below it that is go, where there is one (a margin below the required fails: checks.py)
               + (f"({100 * go:.1f} % below {required:g} cal yet go)\n" if go else ""), facts, "min_margin_cal",
               edge=required)
    if not margins:
        margin.text(0.5, 0.5, f"every flight tumbled ({tumbled})" if tumbled == len(flown) else
                    "no margin assessed", ha="center", va="center", transform=margin.transAxes)
        margin.set_yticks([])
    margin.axvline(required, color="tab:red", linewidth=1.5, label=f"required {required:g} cal")
    margin.legend(fontsize=7)
    _save(fig, path)


# m: the least half-width of the ground plot, so landings within a few cm of the pad (a calm day) read as at the
# pad rather than spread over a plot ±0.03 m wide (about twice the NAR model code's 15 ft from the pad)
GROUND_HALF_WIDTH = 10.0


def _at_least(ax, half: float) -> None:
    """Each axis of ``ax`` at least ``half`` either side of its middle (the data's own limits where wider): the
    data limits widened, not the view's fixed, so the equal aspect still adjusts them (fixed limits on both axes,
    matplotlib said on stderr "Ignoring fixed y limits to fulfill fixed data aspect with adjustable data limits")."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    ax.update_datalim([(mx - half, my - half), (mx + half, my + half)])
    ax.autoscale_view()


def _hull(east: np.ndarray, north: np.ndarray) -> np.ndarray:
    """The convex hull of the landings, closed ((n, 2) points; a line's two ends where they lie on one):
    Andrew's monotone chain (Andrew 1979)."""
    points = sorted(set(zip(east.tolist(), north.tolist())))
    if len(points) < 3:
        return np.array(points + points[:1])

    def half(ps):
        out = []
        for p in ps:
            while len(out) >= 2 and (out[-1][0] - out[-2][0]) * (p[1] - out[-2][1]) - \
                    (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0]) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]
    ring = half(points) + half(points[::-1])
    return np.array(ring + ring[:1])


def _line_ends(hull: np.ndarray) -> np.ndarray | None:
    """The two farthest-apart corners of ``hull`` where it is a line (its area under a millionth of its length
    squared: a float's scatter off one direction); None for an area."""
    x, y = hull[:, 0], hull[:, 1]
    area = abs(float(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1]))) / 2   # the shoelace formula
    gaps = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
    i, j = np.unravel_index(int(np.argmax(gaps)), gaps.shape)
    return hull[[i, j]] if area <= 1e-6 * gaps[i, j] ** 2 else None


def _save(fig, path: str) -> None:
    import matplotlib.pyplot as plt
    fig.tight_layout()
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=90, format=target.suffix.lstrip(".").lower() or "png")
    plt.close(fig)


def bins(values, edge: float | None = None):
    """The histogram's bins: a tenth of the flights, 5 to 40; with ``edge`` (the required margin) within the values'
    range, their edges laid on it, so that no bar straddles its line: P(< 1 cal) 81.7 % (49 of 60 flights) was drawn
    as 50 left of it, a 1.001 cal flight in a bar from 0.802 to 1.008 cal."""
    count = min(40, max(5, len(values) // 10))
    low, high = (min(values), max(values)) if len(values) else (0.0, 0.0)
    if edge is None or not low <= edge <= high or high == low:
        return count
    width = (high - low) / count
    below = math.ceil((edge - low) / width)
    above = max(1, math.ceil((high - edge) / width))   # (a flight at the edge itself is not below it: right of it)
    return [edge + width * k for k in range(-below, above + 1)]


def _histogram(ax, values, xlabel: str, title: str, facts: dict, key: str, edge: float | None = None) -> None:
    from matplotlib.ticker import MaxNLocator
    ax.hist(values, bins=bins(values, edge), color="tab:gray", alpha=0.8)
    p = facts.get("percentiles", {}).get(key, {})
    for name, style in (("p5", ":"), ("p50", "-"), ("p95", ":")):
        if name in p and p[name] is not None and math.isfinite(p[name]):
            ax.axvline(p[name], color="black", linestyle=style, linewidth=1)
    ax.set_xlabel(xlabel, fontsize=8)
    ax.set_ylabel("flights")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))   # a count of flights: no 17.5 on the axis
    ax.set_title(f"{title} (5/50/95 %)", fontsize=9)
    ax.grid(alpha=0.3)
