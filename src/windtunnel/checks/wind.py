"""The checks of the wind: the envelope's crosswind at rail exit against the wind limit, and the margin at the
largest angle of attack the rigid flight on the day reaches (margin_in_wind; in turbulence also at the stated gust,
gust.py), for a single stage and a staged flight."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .. import stability, units
from ..sided import pair
from ..aero.alpha import at_mach
from ..envelope import rail_said, with_rail_exit
from ..launch_rules import GUST_SIGMAS
from .check import Check, _cal, _ordered


def _wind_of(flight) -> float:
    """The wind speed a flight flew in, m/s (0: still air; a rigid flight's dynamics say its wind)."""
    wind = flight.dynamics.wind if flight.dynamics is not None else None
    return float(wind["speed"]) if wind else 0.0


def _deg(angle: float | None) -> float | None:
    return None if angle is None else math.degrees(angle)


def wind_flight_check(a, flight, rail) -> Check:
    """The margin at the largest angle of attack the rigid flight in the wind reaches after rail exit: aero/alpha.py's
    CP at that α and the flight's Mach there, the CG at that moment (the rail exit's, moved on by the burn since).
    In turbulence that flight is one draw of the gusts (its seed, said): the margin is judged too at the gust
    launch_wind states, at the rail's top (gust.py, ``_at_gust``), and the worse of the two governs."""
    dyn = flight.dynamics
    wind = air = f"{dyn.wind['speed']:.3g} m/s of wind" if dyn.wind else "still air"
    seeded = dyn.wind and dyn.wind.get("seed") is not None   # (a turbulent wind's: Wind.to_dict)
    if seeded:
        wind += f" (gust seed {dyn.wind['seed']}, one possible flight)"
    gust = _at_gust(a, flight, rail)
    if dyn.tumbled:
        return _tumbles(a, f"Unstable in flight in {wind}: {dyn.tumbled}" + ("" if gust is None else
                                                                             " " + _gust_words(gust)), gust)
    cg, since = (rail.cg, (flight.rail_exit or rail).time) if rail is not None else (a.launch.cg, 0.0)
    cg = cg_moved(a.rocket, cg, since, dyn.alpha_max_time)
    alpha, m = margin_at(a, dyn.alpha_max, cg, dyn.alpha_max_mach)
    where = (f"α {math.degrees(alpha):.1f}° (Mach {dyn.alpha_max_mach:.2f}), the most the flight in {wind} reaches "
             "after rail exit")
    if gust is None:
        return _in_wind_check(a, m, f"The margin at {where}, is {_cal(m)}.", air)
    gust["flight"] = {"seed": dyn.wind["seed"], "alpha_deg": math.degrees(alpha), "mach": dyn.alpha_max_mach,
                      "margin_cal": m}
    # the smaller margin shown; a gust past the CP's crossing fails whatever the margin there reads
    worse = min(m, gust["margin_cal"], key=_ordered)
    text = (f"{_gust_words(gust)} The seeded flight in {wind} reaches α {math.degrees(alpha):.1f}° (Mach "
            f"{dyn.alpha_max_mach:.2f}) at most after rail exit: margin {_cal(m)}.")
    which = "the seeded flight's margin" if _ordered(m) < _ordered(gust["margin_cal"]) else "the stated gust's margin"
    return _in_wind_check(a, worse, text, air, gust, fail=gust["status"] == "fail", which=which)


def _at_gust(a, flight, rail) -> dict | None:
    """The margin at the stated gust (gust.py) of a rigid flight's turbulent wind, met at rail exit (``rail``, else
    the flight's own): its α there, the margin at that α, the least over the states a crosswind meets there (the
    launch and rail-exit CGs, envelope.AT_RAIL_EXIT) with the CP at the rail exit's Mach, and the envelope's
    crosswind at rail exit where the CP passes ahead of the CG (``unstable_crosswind``; None: not by 90°); its
    ``status`` fail where the gust reaches that crosswind (or the margin there is below the unstable band), as the
    JSON's ``gust`` object (docs/json.md). None in a steady wind or without a rail exit or an envelope."""
    from ..gust import stated_gust
    rail = rail or flight.rail_exit
    found = stated_gust(flight, rail.speed) if rail is not None and a.envelope is not None else None
    return _gust_margin(a, found, rail)


def _gust_margin(a, found, rail) -> dict | None:
    """``_at_gust``'s dict of the stated gust ``found`` (gust.Gust, None: none) met at the rail exit ``rail``."""
    env = a.envelope
    if found is None or rail is None or env is None:
        return None
    if env.rail_speed != rail.speed:   # (fly's analysis: the envelope at its rail exit, as analyze's assess makes it)
        env = with_rail_exit(env, rail.cg, rail.speed, None, at_mach(env.model, a.rocket, rail.mach))
    cgs = [a.launch.cg, rail.cg]   # (envelope.AT_RAIL_EXIT's states)
    m = min((margin_at(a, found.alpha, cg, rail.mach)[1] for cg in cgs), key=_ordered)
    w0 = env.crosswind(env.alpha_unstable)
    w0 = None if w0 is None or not math.isfinite(w0) else w0
    t = a.thresholds
    # (the day's gust, as its mean: below the required margin in it is a no-go, _in_wind_check's rule)
    status = "fail" if (w0 is not None and found.speed >= w0) or not m >= t.stable else "pass"
    return {"stated": found.stated, "reference_height": found.reference_height, "height": found.height,
            "mean": found.mean, "speed": found.speed, "sigmas": GUST_SIGMAS, "rail_speed": rail.speed,
            "alpha_deg": math.degrees(found.alpha), "margin_cal": m, "unstable_crosswind": w0, "status": status}


def _gust_words(gust: dict) -> str:
    """The sentence of the margin at the stated gust (``_at_gust``'s)."""
    w0 = gust["unstable_crosswind"]
    said = (f"At the stated gust, not one sample: {gust['speed']:.1f} m/s at the rail's top ({gust['height']:.1f} m "
            f"up; the profile's {gust['mean']:.1f} m/s mean there plus {gust['sigmas']:g} σ = "
            f"{gust['speed'] - gust['mean']:.1f} m/s, as launch_wind's {gust['stated']:.1f} m/s at "
            f"{units.height_text(gust['reference_height'])}) it leaves the rail at α {gust['alpha_deg']:.1f}°, "
            f"margin {_cal(gust['margin_cal'])}")
    if w0 is None:
        return said + " (the CP stays behind the CG to 90°)."
    if gust["speed"] >= w0:
        return said + (f": past the {w0:.1f} m/s crosswind at rail exit from which the CP passes ahead of the CG "
                       "(launch only if the gusts at the rail's top stay below it).")
    return said + f" (the CP passes ahead of the CG from a {w0:.1f} m/s crosswind at rail exit)."


def wind_flight(rocket, day, cg: float | None = None, roll: float | None = None):
    """The rigid-body flight on the ``day`` (flight.rail.Launch: its wind, launcher and air; flight/rigid.py) whose
    largest angle of attack ``margin_in_wind`` weighs, as analyze and a study's row fly it; at a measured launch CG
    ``cg`` its pitch moment is about that CG (lumped.py: the structure moved as one to balance there); at the
    analysis's roll, or Barrowman's extra ``roll`` (departure.turn_rolls'). None without a motor, or when it never
    leaves the rail (the rail-exit check says so)."""
    from ..flight.trajectory import fly
    from ..lumped import balanced
    if rocket.motor is None:
        return None
    try:
        return fly(rocket if cg is None else balanced(rocket, cg), day, method="rigid", launch_cg=cg, roll=roll)
    except ValueError:
        return None


def cg_moved(rocket, cg: float, since: float, t: float | None) -> float:
    """``cg``, the CG at ``since`` (s on the motor's clock), moved on as the burn moves it by ``t`` (max_mach.cg_at:
    the motor's mass falling at its fixed CG, as the max-Mach margin's CG); ``cg`` itself at ``since`` (or no t)."""
    if t is None or t == since or rocket.motor is None:
        return cg
    from ..flight.max_mach import cg_at
    then, now = cg_at(rocket, [since, t]).tolist()
    return cg + (now - then)


def margin_at(a, alpha: float, cg: float, mach: float) -> tuple[float, float]:
    """(α, the margin there in calibers) of analysis ``a``: aero/alpha.py's CP at α and ``mach`` (the flight's
    there, not the analysis's: a flight at Mach 0.06 read 1.53 cal at --mach 0.9, 1.30 at its own) against ``cg``;
    a nose-first flight's α, to 90° at most."""
    alpha = min(alpha, math.pi / 2)
    model = at_mach(a.envelope.model, a.rocket, mach)
    return alpha, float((model.cp(np.array([alpha]))[0] - cg) / a.rocket.reference_diameter)


def _in_wind_check(a, m: float, text: str, air: str, gust: dict | None = None, fail: bool = False,
                   which: str | None = None) -> Check:
    """The margin_in_wind check of margin ``m`` in ``air`` (its words: "5 m/s of wind"), ``which`` of the margins
    ``text`` gives it is (None: its one, said last); ``gust``: the margin at
    the stated gust (``_at_gust``), whose ``fail`` (the gust reaches the CP's crossing) fails it whatever ``m``
    reads. The wind is the day's as the user stated it (--wind, [launch] wind), not a hypothetical one: a margin
    below the required one in it fails (it warned, and a 0.89 cal flight in 5 m/s read GO under an envelope that
    said to fly only below 3.5 m/s); the envelope's check against the code's 20 mph is the one that warns."""
    t = a.thresholds
    status = "fail" if fail or not m >= t.stable else "pass"
    shown = _cal(m) if not math.isfinite(m) else f"{stability.margin_text(m, t)} cal"
    if math.isfinite(m) and t.unstable <= m < t.stable:   # (below the CP's crossing: its sentence says so)
        # (named where the text gives two: "That" followed the seeded flight's 1.07 cal, meaning the gust's 0.87)
        said = "That" if which is None else f"{which[:1].upper()}{which[1:]}, {_cal(m)},"
        text += f" {said} is below the {t.stable:g} cal required: no-go in {air}."
    return Check("margin_in_wind", status, shown, f"≥ {t.stable:g} cal", m, t.stable, "cal", text, gust=gust)


def _tumbles(a, text: str, gust: dict | None = None) -> Check:
    t = a.thresholds
    return Check("margin_in_wind", "fail", "tumbles", f"≥ {t.stable:g} cal", None, t.stable, "cal", text,
                 gust=gust)


def flies_the_day(day) -> bool:
    """Whether analyze's checks fly the rigid flight of the ``day`` (a flight.rail.Launch, or None) rather than the
    memo's still, vertical one: in a wind, or off a tilted launcher in still air (a 30° rail flew 167 m, deploying
    at 33 m/s, where the vertical flight read 254 m and 6.8 m/s: GO)."""
    return day is not None and (not day.wind.calm or tilted(day))


def tilted(day) -> bool:
    return day is not None and day.angle != 0.0


def in_wind(flight) -> bool:
    w = flight.dynamics.wind if flight.dynamics is not None else None
    return bool(w) and (w["speed"] > 0 or w["turbulence"] > 0)


def least_margin_after(upper, rocket, flight) -> tuple[tuple[float, float], float, float]:
    """((α, margin), Mach, t) where the upper stage's ``flight`` (``rocket``'s, analysis ``upper``; its clock from
    its separation) has its least margin in the wind, from the start to its apogee (or ejection) while the air grips
    as at the start (Mach at least the start's, as flight/rigid.dynamics' α_max): each sample's CP at its α and Mach
    (aero/alpha.py) against its CG then (``cg_moved``). Its α stays near 0 in a wind, so α_max fell on any sample
    (2.14–2.60 cal as the wind went 4–8 m/s) and the governing point is the Mach's and the burning CG's."""
    from ..flight.max_mach import cg_at
    t, alpha, mach = flight.t, flight.alpha, flight.mach
    peak = flight.coast_apogee or flight.apogee
    end = min(peak.time, flight.ejection.time if flight.ejection else math.inf)
    window = np.flatnonzero((t >= 0.0) & (t <= end) & (mach >= mach[0]) & np.isfinite(alpha))
    dyn = flight.dynamics
    if window.size == 0:
        return margin_at(upper, dyn.alpha_max, cg_moved(rocket, upper.launch.cg, 0.0, dyn.alpha_max_time),
                         dyn.alpha_max_mach), dyn.alpha_max_mach, dyn.alpha_max_time
    a_k, m_k = np.minimum(alpha[window], math.pi / 2), mach[window]
    cg = upper.launch.cg + cg_at(rocket, t[window]) - cg_at(rocket, [0.0])[0]
    cp = np.empty(window.size)
    for m in np.unique(np.round(m_k, 2)):   # the CP at Mach bins of 0.01, the least then taken at its own Mach
        here = np.round(m_k, 2) == m
        cp[here] = at_mach(upper.envelope.model, upper.rocket, float(m)).cp(a_k[here])
    k = int(np.argmin(cp - cg))
    return margin_at(upper, float(a_k[k]), float(cg[k]), float(m_k[k])), float(m_k[k]), float(t[window][k])


def staged_wind_check(a, staged, rail) -> Check:
    """A staged flight in the wind: the margin at the largest angle of attack of the stack's boost (rail exit
    to separation, the stack's CP(α)) and of the last upper stage's flight after its separation (its own CP(α),
    aero/alpha.py), each CP at the flight's Mach there and the CG at that moment (the stack's from rail exit, the
    upper stage's from its launch CG, each moved on by its motor's burn: ``cg_moved``); the smaller
    governs. A middle configuration of a
    three-stage stack is checked statically only (``with_configurations``)."""
    from ..analysis import analyze
    from ..gust import staged_gust
    dyn = staged.flight.dynamics
    wind = air = f"{dyn.wind['speed']:.3g} m/s of wind"
    if dyn.wind.get("seed") is not None:   # (a turbulent wind's: Wind.to_dict)
        wind += f" (gust seed {dyn.wind['seed']}, one possible flight)"
    # in turbulence the stack too is judged at the stated gust at the rail's top (a single stage's rule, _at_gust):
    # its seeded flight alone read GO where the gust took it past its α limit (two_stage in 6 m/s, 45 %)
    gust = _gust_margin(a, staged_gust(staged, rail.speed) if rail is not None else None, rail)
    if dyn.tumbled:
        return _tumbles(a, f"Unstable in flight in {wind}: {staged.flight_name}: {dyn.tumbled}" + (
            "" if gust is None else " " + _gust_words(gust)), gust)
    upper = analyze(staged.last, mach=a.mach)
    boost_phase = staged.phases[0]
    since = boost_phase.rail_exit_time if rail is not None and boost_phase.rail_exit_time is not None else 0.0
    boost_cg = cg_moved(a.rocket, rail.cg if rail is not None else a.launch.cg, since, boost_phase.alpha_max_time)
    boost = margin_at(a, boost_phase.alpha_max, boost_cg, boost_phase.alpha_max_mach)
    coast, coast_mach, coast_time = least_margin_after(upper, staged.last, staged.flight)
    text = (f"In {wind} the margin is {_cal(boost[1])} at α {math.degrees(boost[0]):.1f}° (Mach "
            f"{boost_phase.alpha_max_mach:.2f}), the most the stack reaches from rail exit to separation, and "
            f"{_cal(coast[1])} at α {math.degrees(coast[0]):.1f}° (Mach {coast_mach:.2f}, "
            f"{'at its start' if coast_time < 0.005 else f'{coast_time:.2f} s into its own flight'}), the least "
            f"'{staged.flight_stage or staged.flight_name}' has after it.")
    stack_first = _ordered(boost[1]) <= _ordered(coast[1])
    which = "the stack's margin in its boost" if stack_first else "the margin after separation"
    m = min(boost[1], coast[1])
    if gust is None:
        return _in_wind_check(a, m, text, air, which=which)
    alpha, mach = (boost[0], boost_phase.alpha_max_mach) if stack_first else (coast[0], coast_mach)
    gust["flight"] = {"seed": dyn.wind["seed"], "alpha_deg": math.degrees(alpha), "mach": mach, "margin_cal": m}
    if _ordered(gust["margin_cal"]) <= _ordered(m):
        which = "the stated gust's margin"
    return _in_wind_check(a, min(m, gust["margin_cal"], key=_ordered), f"{_gust_words(gust)} {text}", air, gust,
                          fail=gust["status"] == "fail", which=which)


def _envelope_check(env, rail) -> Check:
    """The envelope's crosswind at rail exit against the wind limit, both at the height the limit is given at (10
    m, or the day's wind's: the envelope's ``wind_height``): the crosswind at the rail's top brought there on the
    day's profile (a 7.0 m/s crosswind at a 1.2 m rail's top, 9.9 m/s at 10 m, was no-go against a 20 mph limit
    whose wind is 6.3 m/s there), both heights said."""
    if env is None:
        return Check("envelope", "info", "—", "", None, None, "",
                     "No envelope: the rocket has no CP against angle of attack.")
    lim, unst = env.alpha_limit, env.alpha_unstable
    angle = "none up to 90°" if lim is None else f"{math.degrees(lim):.1f}°"
    wind = env.wind_limit
    if env.rail_speed is None:
        return Check("envelope", "info", angle, f"{env.required:g} cal", _deg(lim), None, "deg",
                     f"Below the {env.required:g} cal required already at α = 0." if lim == 0 else
                     f"The margin stays ≥ {env.required:g} cal up to α = {angle}" if lim is not None else
                     f"The margin stays ≥ {env.required:g} cal up to 90°; no rail exit to turn it into a crosswind.")
    w, w0 = env.at_wind_height(env.max_crosswind), env.at_wind_height(env.crosswind(unst))

    def shown() -> tuple[str, str]:   # (the crosswind, the limit's words)
        # (the crosswind and the wind limit to the digits that keep them apart: 8.86 against 8.94 is no "8.9 ≥ 8.9")
        ws, winds = pair(w, wind, 1, "at_least") if math.isfinite(w) else (f"{w:.1f}", f"{wind:.1f}")
        return ws, f"≥ {winds} m/s wind"
    if not (unst == 0 or lim == 0 or (w0 is not None and w0 < wind)):   # a warning or a pass: its words when read
        return Check.said("envelope", "warn" if w < wind else "pass", w, wind, "m/s",
                          lambda: _envelope_words(env, angle, w, wind, *shown()))
    ws, limit = shown()
    if unst == 0:
        return Check("envelope", "fail", "0 m/s", limit, 0.0, wind, "m/s",
                     "Unstable already at α = 0: no crosswind is safe.")
    if lim == 0:   # as below: a fail where a crosswind within the limit makes it unstable, else a warning
        unstable = w0 < wind   # (inf: the CP stays behind the CG to 90°)
        passes = ("the CP stays behind the CG to 90°" if not math.isfinite(w0) else
                  f"from a crosswind of {_at_heights(env, w0)}" + ("" if unstable else
                                                                  f", above the {_limit_said(env)},")
                  + " the CP passes ahead of the CG")
        return Check("envelope", "fail" if unstable else "warn", "0 m/s", limit, 0.0, wind, "m/s",
                     f"Below the {env.required:g} cal required already at α = 0; {passes}.")
    if w0 is not None and w0 < wind:
        return Check("envelope", "fail", f"{ws} m/s", limit, w, wind, "m/s",
                     f"A crosswind of {_at_heights(env, w0)} puts it at α = {math.degrees(unst):.0f}°, where the "
                     f"CP passes ahead of the CG ({_limit_said(env)}); " + (
                         f"fly only below {ws} m/s{_height(env)}." if env.max_crosswind >= 0.05 else
                         f"in the lightest crosswind its margin falls below {env.required:g} cal."))


def _envelope_words(env, angle: str, w: float, wind: float, ws: str, limit: str) -> tuple[str, str, str]:
    """(value, limit, message) of an envelope check that warns (a crosswind ``w`` below the ``wind`` limit keeps the
    required margin) or passes, both at the envelope's ``wind_height``: ``ws`` and ``limit`` the crosswind's words
    and the limit's, ``angle`` its α limit's."""
    if w < wind:
        # (either height's figure read as 0.0: no wind to fly in)
        return f"{ws} m/s", limit, ((f"Fly only in winds below {ws} m/s{_height(env)}{_at_top(env, w)}: above it"
                                     if env.max_crosswind >= 0.05 else "In the lightest crosswind")
                                    + f" the margin falls below {env.required:g} cal at rail exit{rail_said(env)} "
                                    f"(α {angle}, {env.governing or 'rail exit'} CG).")
    text = "any crosswind" if not math.isfinite(w) else f"winds up to {ws} m/s{_height(env)}{_at_top(env, w)}"
    # ("α up to none up to 90°", it read)
    reach = "at every α to 90°" if env.alpha_limit is None else f"α up to {angle}"
    return ("any" if not math.isfinite(w) else f"{ws} m/s", limit,
            f"The margin stays ≥ {env.required:g} cal in {text} at rail exit{rail_said(env)} ({reach}"
            + (f"; {_limit_said(env)})." if math.isfinite(w) else ")."))


def _profiled(env) -> bool:
    """Whether the wind at the rail's top differs from the wind at the envelope's ``wind_height`` (not a uniform
    profile, nor a rail's top at that height)."""
    return abs(env.rail_top_ratio - 1.0) >= 1e-3


def _height(env) -> str:
    """" at 10 m": the height the envelope's winds are given at, where the wind profile has one."""
    return f" at {units.height_text(env.wind_height)}" if _profiled(env) else ""


def _at_top(env, w: float) -> str:
    """" (6.2 m/s at the rail's top)": a wind ``w`` at the envelope's ``wind_height`` as the crosswind at rail exit
    that it is there (flight/wind.py's profile), "" where the two are the same."""
    return f" ({w * env.rail_top_ratio:.1f} m/s at the rail's top)" if _profiled(env) and math.isfinite(w) else ""


def _at_heights(env, w: float) -> str:
    """"9.9 m/s at 10 m (7.0 m/s at the rail's top, at rail exit)": a wind ``w`` at ``wind_height`` said at both."""
    if not _profiled(env):
        return f"{w:.1f} m/s at rail exit"
    return (f"{w:.1f} m/s at {units.height_text(env.wind_height)} ({w * env.rail_top_ratio:.1f} m/s at the rail's "
            "top, at rail exit)")


def _limit_said(env) -> str:
    """"the wind limit 8.9 m/s at 10 m, 6.2 m/s at the rail's top" (NFPA 1122 and the NAR code's 20 mph)."""
    return f"wind limit {env.wind_limit:.1f} m/s{_height(env)}" + (
        f", {env.limit_at_rail_top:.1f} m/s at the rail's top" if _profiled(env) else "")


def _envelope_beside_flight(checks: list[Check], env, wind: dict) -> list[Check]:
    """The envelope's "fly only below W" beside a flight in the day's stated wind above W (both at the height the
    wind is given at: the crosswind at the rail's top against a wind at 10 m said it of a 6 m/s flight under a
    7.0 m/s limit). That wind is no hypothetical one (the code's 20 mph, against which the envelope only warns): the
    rocket's own limit is passed, so it fails (freeform fins in 5 m/s under "fly only below 3.5 m/s" read GO), as
    the stated gust does past it (``_at_gust``). The envelope is a static estimate, the whole wind at the rail's top
    across the rocket at rail exit at once (α = atan(W/V)); a flight that turns into it as it leaves and keeps the
    margin is said beside it, so the two do not read as a contradiction."""
    flown = next(c for c in checks if c.name == "margin_in_wind")
    shown = next((c for c in checks if c.name == "envelope"), None)
    speed = (wind or {}).get("speed", 0.0)
    if shown is None or shown.status != "warn" or not speed > env.at_wind_height(env.max_crosswind):
        return checks
    said = (f" The day's {speed:.3g} m/s wind{_height(env)} is above it: no-go in this wind" +
            (f" (the flight in it turns into it as it leaves the rail and keeps {flown.value}, but the static "
             "estimate, the whole wind across the rocket at rail exit, is the one judged)." if flown.status == "pass"
             else "."))
    # (the code's limit still the one it warns under; the day's wind the one it fails under, as fail_bound says)
    limit = f"{shown.limit} (no-go < {speed:.3g}, the day's)"
    return [replace(c, status="fail", limit=limit, fail_bound=speed, message=c.message + said) if c is shown else c
            for c in checks]
