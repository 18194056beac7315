"""What a dispersion's samples say: percentiles, the landing ellipses, and how often each check fails."""
from __future__ import annotations

import math

import numpy as np

from ..units import compass_text, height_text

PERCENTILES = (5, 50, 95)
SPREAD = ("apogee_altitude", "landing_distance", "min_margin_cal", "alpha_max_deg", "max_speed", "descent_rate")
# For a 2-D normal the k-σ ellipse holds 1 − exp(−k²/2) of the points: 39 %, 86 %, 99 % for k = 1, 2, 3 (a line's:
# 68, 95, 99.7 %).
SIGMAS = (1, 2, 3)
# Fewer landings give a covariance too rough for a 99 % ellipse to mean anything: none is drawn or printed.
MIN_ELLIPSE_FLIGHTS = 10
# the normal quantile of a two-sided 95 % interval on a share of the samples
Z95 = 1.959964


def ellipse(east: np.ndarray, north: np.ndarray, k: float) -> dict:
    """The k-σ ellipse of the landing points: the centre, the semi-axes k√λ of their covariance's
    eigenvalues λ, and the major axis's bearing (degrees clockwise from north); a normal fit, so also what the
    sample shows of it: ``holds``, the share of the landings inside it, and ``beyond``, how far (m) either end of
    its major axis reaches past the farthest landing that way (a wind truncated at 0 m/s lands nobody upwind)."""
    centre = (float(np.mean(east)), float(np.mean(north)))
    values, vectors = np.linalg.eigh(np.cov(np.vstack([east, north])))
    major = vectors[:, 1]
    u, v = (np.vstack([east - centre[0], north - centre[1]]).T @ vectors[:, ::-1]).T   # along, across the major
    lam = np.maximum(values[::-1], 0.0)
    # Mahalanobis distance ≤ k; an axis with no spread (a fixed wind direction lands them on a line) not counted
    spread = [s > 1e-12 * max(lam[0], 1e-300) for s in lam]
    d2 = sum(w * w / s for w, s, kept in zip((u, v), lam, spread) if kept)
    # what a normal scatter puts inside: 1 − exp(−k²/2) in 2-D, erf(k/√2) along a line (68, 95, 99.7 %)
    normal = 1 - math.exp(-k * k / 2) if all(spread) else math.erf(k / math.sqrt(2))
    a = k * math.sqrt(lam[0])
    beyond = max(a - float(u.max()), a + float(u.min()), 0.0) if len(u) else 0.0
    return {"sigma": k, "east": centre[0], "north": centre[1], "semi_major": a,
            "semi_minor": k * math.sqrt(lam[1]),
            "bearing_deg": math.degrees(math.atan2(major[0], major[1])) % 180.0,
            "holds": float(np.mean(d2 <= k * k)), "normal_share": normal, "beyond": beyond}


def wilson(k: int, n: int, z: float = Z95) -> list[float]:
    """The 95 % score interval [low, high] of a share k/n (Wilson 1927): unlike p ± z√(p(1−p)/n) it does not
    shrink to 0–0 at 0 of n, where the share seen says only that the truth is below z²/(n + z²)."""
    p, z2 = k / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return [max(0.0, centre - half), min(1.0, centre + half)]


def share_text(e: dict) -> str:
    """"39 %", "99.7 %": the share of a normal scatter inside ellipse ``e`` (``ellipse``)."""
    share = 100 * e["normal_share"]
    return f"{share:.0f} %" if share < 99 else f"{share:.1f} %"


def summary(rows: list[dict], required: float) -> dict:
    flown = [r for r in rows if not r.get("error")]
    # a sample that never left the rail is assessed (no-go) though not flown: it counts in the probabilities
    assessed = [r for r in rows if r.get("ready")]
    out = {"samples": len(rows), "flown": len(flown), "errors": len(rows) - len(flown),
           "assessed": len(assessed),
           # flown past the Mach range the methods cover (dispersion.too_fast_columns): incomplete, not no-go
           "past_mach_range": sum(bool(r.get("error")) and r.get("ready") == "incomplete" for r in rows)}
    if assessed:
        names = sorted({n for r in assessed for n in r["failed_checks"].split()})
        out["p_fail"] = {n: sum(n in r["failed_checks"].split() for r in assessed) / len(assessed) for n in names}
        no_go = sum(r["ready"] == "no-go" for r in assessed)
        out["p_no_go"] = no_go / len(assessed)
        out["p_no_go_interval"] = wilson(no_go, len(assessed))
        out["p_incomplete"] = sum(r["ready"] == "incomplete" for r in assessed) / len(assessed)
    if not flown:
        return out
    out["percentiles"] = {key: _percentiles([r[key] for r in flown]) for key in SPREAD + spent_distances(flown)}
    east = np.array([r["landing_east"] for r in flown])
    north = np.array([r["landing_north"] for r in flown])
    out["landing_ellipses"] = [ellipse(east, north, k) for k in SIGMAS] if len(flown) >= MIN_ELLIPSE_FLIGHTS else []
    below = [r for r in flown if not r["min_margin_cal"] >= required]
    out["p_below_required_margin"] = len(below) / len(flown)
    out["p_below_required_margin_interval"] = wilson(len(below), len(flown))
    # below it and still go: none where every margin below the required fails (the static ones, and the one at
    # the angle of attack its stated wind gave: checks.margin_in_wind, as analyze --wind); kept as a count of it
    out["p_below_required_margin_go"] = sum(r["ready"] == "go" for r in below) / len(flown)
    out["required_margin_cal"] = required
    return out


def spent_distances(flown: list[dict]) -> tuple[str, ...]:
    """The distances from the pad where the spent stages of a staged design's samples land (``spent_stage_K_…``)."""
    return tuple(sorted({k for r in flown for k in r if k.startswith("spent_stage_") and k.endswith("_distance")}))


def _percentiles(values) -> dict:
    """The 5th, 50th and 95th percentiles. A tumble's margin is -inf: interpolating next to it gives NaN (-inf
    minus -inf), so with one the percentile is a sample's own value (numpy's "inverted_cdf"): -inf, "tumbles",
    where that share of the flights tumbled."""
    values = np.asarray(values, dtype=float)
    method = "inverted_cdf" if np.isneginf(values).any() else "linear"
    return dict(zip((f"p{p}" for p in PERCENTILES), np.nanpercentile(values, PERCENTILES, method=method).tolist()))


def flights(n: int) -> str:
    return f"{n} flight{'' if n == 1 else 's'}"


def summary_text(facts: dict, u, launch, rocket, bare: dict | None = None, warnings=(),
                 staged: str | None = None) -> str:
    """The summary on the terminal; ``bare``: {input: the bare spread typed, read as a fraction} (each spread shows
    its reading), ``warnings`` said last; ``staged``: the last upper stage of a design flown staged."""
    from ..flight.rail import site_dict
    from ..present.summary import site_words
    from ..errors import printable
    bare = bare or {}
    # (the wind's height named: the design's [launch] wind_height, else 10 m, is where --wind's speed is)
    lines = [f"{rocket.name}: {flights(facts['samples'])} (rigid body, wind given at "
             f"{height_text(launch.wind.reference_height)} with a {launch.wind.profile} profile"
             + (f", turbulence {100 * launch.wind.turbulence:g} %" if launch.wind.turbulence else "")
             + f"; {site_words(site_dict(launch.atmosphere))})"]
    if rocket.configuration_words:   # the .ork motor configuration every sample flies (no --all-configs here)
        lines.append(f"  {printable(rocket.motor_configuration.words('--config N'), 400)}")
    if staged:
        lines.append(f"  flown staged: the apogee, speeds, landing and descent are the last upper stage's "
                     f"('{staged}'); each spent stage's fall is checked (spent_stage_K), and where it lands given")
    spreads = [f"{k} " + (f"{bare[k]} → " if k in bare else "") + _normal(getattr(u, k), k)   # a bare ±0.1: 10 %
               + (" (each motor its own)" if staged and k == "impulse" else "")
               for k in ("wind", "wind_from", "mass", "cg", "cd", "angle", "impulse") if getattr(u, k).sigma > 0]
    same = "" if spreads or launch.wind.turbulence else (" — every flight is the same: give a spread "
                                                         "(--wind \"4 m/s±2\", --mass ±2%, …) or --turbulence")
    lines.append("  uncertain (normal, ± 1σ): " + (", ".join(spreads) or "nothing") + same)
    if fixed := _fixed(u, launch):   # what every sample flies in, as read: a bare --wind 4 is 4 m/s
        lines.append("  fixed: " + ", ".join(fixed))
    if facts["errors"]:
        fast = facts.get("past_mach_range", 0)
        grounded = facts["assessed"] - facts["flown"] - fast
        lines.append(f"  {facts['errors']} sample(s) could not be flown (see their error in -o)"
                     + (f"; {grounded} judged without a flight (their error says why): no-go, and counted so below"
                        if grounded else "")
                     + (f"; {fast} past the Mach range the methods cover, not assessed: incomplete, and counted so "
                        "below" if fast else ""))
    if facts["flown"]:
        lines.append(f"  {'':<24}{'5 %':>10}{'50 %':>10}{'95 %':>10}")
        spent = [(key, f"spent stage {key.split('_')[2]} landing, m") for key in facts["percentiles"]
                 if key.startswith("spent_stage_")]   # (its distance from the pad)
        for key, label in (("apogee_altitude", "apogee, m"), ("landing_distance", "landing from the pad, m"),
                           ("min_margin_cal", "smallest margin, cal"), ("alpha_max_deg", "max angle of attack, °"),
                           ("max_speed", "max speed, m/s"), ("descent_rate", "descent rate, m/s"), *spent):
            p = facts["percentiles"][key]
            lines.append(f"  {label:<24}" + "".join(f"{_figures(p[f'p{q}']):>10}" for q in PERCENTILES))
        if not facts["landing_ellipses"]:
            lines.append(f"  landing ellipses: too few flights ({facts['flown']}; at least {MIN_ELLIPSE_FLIGHTS})")
        lines += ellipse_lines(facts["landing_ellipses"])
        if launch.wind.turbulence:   # (flight/rigid.py: under a device the rocket drifts with the mean wind)
            lines.append("  the landings hold the climb's gusts only: under its recovery device each flight drifts "
                         "in the mean wind, without gusts, so the descent's own scatter is not in them")
    if facts["assessed"]:
        lines += _probabilities(facts, bool(staged))
    return "\n".join(lines + [f"  warning: {w}" for w in warnings])


def ellipse_lines(ellipses: list[dict]) -> list[str]:
    """The summary's lines of the landing ellipses (``ellipse``): each with what it holds of the landings."""
    lines = [f"  landing {e['sigma']}σ ellipse: {e['semi_major']:.0f} m × {e['semi_minor']:.0f} m"
             f" (semi-axes), major axis {compass_text(e['bearing_deg'], 180.0)}, "
             f"centre {_towards(e['east'], 'east', 'west')}, {_towards(e['north'], 'north', 'south')}"
             f"; holds {100 * e['holds']:.0f} % of the landings ({share_text(e)} if normal)"
             + (f", reaches {e['beyond']:.0f} m past the farthest that way" if e["beyond"] >= 0.5 else "")
             for e in ellipses]
    # (a wind drawn below 0 is drawn again: no normal scatter, and none lands upwind)
    return lines + ["  the ellipses are a normal fit to the landings' covariance, not where they can land: what "
                    "each holds of these landings is said beside it"] if lines else []


def _towards(metres: float, ahead: str, behind: str) -> str:
    """An offset from the pad along one axis in whole metres, named by its side: "24 m south", not "-24 m north"
    (and no "-0 m")."""
    whole = round(metres)
    return f"{abs(whole)} m {ahead if whole >= 0 else behind}"


def _probabilities(facts: dict, staged: bool) -> list[str]:
    """The probabilities' lines, and what each counts."""
    lines = []
    below = (f"; P(smallest margin below {facts['required_margin_cal']:g} cal) "
             f"{100 * facts['p_below_required_margin']:.1f} %"
             + (" of those flown" if facts["flown"] < facts["assessed"] else "") if facts["flown"] else "")
    lines.append(f"  P(no-go) {100 * facts['p_no_go']:.1f} %{below}")
    lines.append("  " + interval_words(facts))
    if facts["flown"]:
        lines.append("  " + counts_words(facts, staged))
    if facts["p_fail"]:
        lines.append("  checks that fail: " + ", ".join(f"{n} {100 * p:.1f} %" for n, p in
                                                       sorted(facts["p_fail"].items(), key=lambda kv: -kv[1])))
    else:
        lines.append("  no check fails in any sample")
    if facts["p_incomplete"]:   # neither go nor no-go: "no check fails" would read as all go
        fast = facts.get("past_mach_range", 0)
        lines.append(f"  P(incomplete) {100 * facts['p_incomplete']:.1f} %: neither go nor no-go, each sample's "
                     "incomplete column says why"
                     + (f" ({fast} past the Mach range the methods cover: their error column)" if fast else ""))
    return lines


def interval_words(facts: dict) -> str:
    """How sure the probabilities are from so many samples: their 95 % intervals (``wilson``)."""
    def span(low_high):
        return f"{100 * low_high[0]:.1f}–{100 * low_high[1]:.1f} %"
    fewer = f" of the {facts['flown']} flown" if facts["flown"] < facts["assessed"] else ""
    below = (f", P(smallest margin below {facts['required_margin_cal']:g} cal) "
             f"{span(facts['p_below_required_margin_interval'])}{fewer}" if facts["flown"] else "")
    return (f"from {facts['assessed']} samples, 95 % intervals (Wilson): P(no-go) {span(facts['p_no_go_interval'])}"
            + below)


def margins_words(staged: bool = False) -> str:
    """The margins a sample's smallest margin is the smallest of (``staged``: a design flown staged, whose upper
    configurations' margins count too), but for the one in its wind."""
    return "launch, rail exit, burnout, max Mach and max q" + (", each upper stage's" if staged else "")


def counts_words(facts: dict, staged: bool = False) -> str:
    """What P(no-go) and P(smallest margin below the required) each count, and why the second may be larger."""
    required = f"{facts['required_margin_cal']:g} cal"
    words = (f"no-go counts the samples a check fails in; the smallest margin is of {margins_words(staged)}, and "
             f"at the angle of attack its wind gave, in turbulence the smaller of its seeded flight's and its stated "
             f"gust's at the rail's top (below {required} it fails there too, as analyze --wind)")
    go = facts.get("p_below_required_margin_go", 0.0)
    return words + (f": {100 * go:.1f} % of the flights are below {required} yet go" if go else "")


def _fixed(u, launch) -> list[str]:
    """The launch inputs given without a spread (or left at the design's or the default), as flown; a rail
    bearing given (``launch.bearing``, a design's ``[launch] rail_bearing``) is kept in every sample, whatever its
    wind (Launch.rail_bearing: without one the rail leans into each sample's wind), and said so, as fly says it."""
    out = []
    windy = u.wind.nominal or u.wind.sigma
    blows_from = f" from {compass_text(u.wind_from.nominal)}" if not u.wind_from.sigma and windy else ""
    if not u.wind.sigma:
        out.append(f"wind {u.wind.nominal:.3g} m/s{blows_from}" if u.wind.nominal else "calm")
    elif blows_from:
        out.append(f"wind{blows_from}")
    leaning = launch.bearing is not None and (u.angle.nominal or u.angle.sigma)
    kept = (f"leaning towards {compass_text(launch.bearing)} in every sample (the design's rail_bearing), not into "
            "its wind") if leaning else ""
    if not u.angle.sigma:
        out.append(f"rail {u.angle.nominal:.3g}° from the vertical" + (f", {kept}" if kept else ""))
    elif kept:
        out.append(f"rail {kept}")
    if not u.cg.sigma and u.cg.nominal:
        out.append(f"cg shifted {1e3 * u.cg.nominal:+.3g} mm")
    return out


def _figures(value: float) -> str:
    """Three significant figures, a landing 1.2 km away as 1214 rather than 1.21e+03; a tumble's margin
    (-inf) as "tumbles", a number not assessed (NaN) as "—"."""
    if math.isnan(value):
        return "—"
    if value == -math.inf:
        return "tumbles"
    return f"{value:.0f}" if abs(value) >= 1000 else f"{value:.3g}"


def _normal(n, key: str) -> str:
    if key in ("mass", "cd", "impulse"):
        return f"±{100 * n.sigma:.3g} %"
    if key == "cg":
        return f"{1e3 * n.nominal:+.3g} ± {1e3 * n.sigma:.3g} mm"
    if key == "wind":
        return f"{n.nominal:.3g} ± {n.sigma:.3g} m/s" + _truncated(n)
    # the mean to the spread's decimals (4.7±0.5 read "5 ± 0.5°"); a bearing: 359.8 ± 1 reads 0, not 360
    sigma = f"{n.sigma:.3g}" if "e" not in f"{n.sigma:.3g}" else f"{n.sigma:.6f}".rstrip("0")
    places = len(sigma.partition(".")[2])
    mean = round(n.nominal, places) % 360.0 if key == "wind_from" else n.nominal
    return f"{mean:.{places}f} ± {sigma}°"


TRUNCATED_SAID = 0.05   # the winds flown averaging this much (of the mean given) above it: the truncation is said


def _truncated(n) -> str:
    """Where a wind's normal reaches below 0 (dispersion.draw draws such a draw again), the winds flown: a normal
    truncated at 0, whose mean is μ + σ φ(a)/(1 − Φ(a)), a = −μ/σ (Johnson, Kotz & Balakrishnan 1994, ch. 13
    §10.1): "2 ± 5" flew 4.8 m/s on average, its median landing 659 m off where a 2 m/s wind lands 330 m off."""
    a = -n.nominal / n.sigma
    below = 0.5 * (1.0 + math.erf(a / math.sqrt(2.0)))
    mean = n.nominal + n.sigma * math.exp(-0.5 * a * a) / math.sqrt(2.0 * math.pi) / (1.0 - below)
    if not mean - n.nominal > TRUNCATED_SAID * n.nominal:
        return ""
    return f" (truncated at 0: the {100 * below:.0f} % below drawn again, the winds flown average {mean:.2g} m/s)"
