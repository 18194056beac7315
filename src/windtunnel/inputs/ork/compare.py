"""Our CG, CP and margin next to the values OpenRocket stored in the .ork file's simulation data.

OpenRocket saves every simulation's flight data, including the columns "CG location", "CP location" and
"Stability margin calibers". The comparable point is the first one after lift-off where OpenRocket gives
a CP (it gives none while the rocket is on the launch rod): there the motor has burned only briefly, the
Mach number is low, but the angle of attack is not zero (the rocket meets the wind on leaving the rod).
So our CG is taken at the same time after ignition, our Barrowman CP at the same Mach number, and a third
figure adds OpenRocket's body-lift term at the stored angle of attack to our own geometry, which shows
how much of a CP difference is that term rather than a difference in the methods at α = 0.
"""
from __future__ import annotations

import math
from dataclasses import replace

from ... import geometry, mass as mass_mod
from ...aero.barrowman import barrowman
from ...analysis import NOT_ASSESSED, Analysis, unassessed_keys
from ...model import Rocket
from .columns import english, unread_language

BODY_LIFT_K = 1.1   # OpenRocket's body-lift constant (Galejs; OpenRocket tech. doc. §3.2.1: CN = K·A_plan/A_ref·sin²α)
COLUMNS = {"time": "Time", "cp": "CP location", "cg": "CG location", "margin": "Stability margin calibers",
           "mach": "Mach number", "alpha": "Angle of attack", "mass": "Mass"}


def stored_point(root, config_id: str | None, stages_total: int, stage: int | None) -> dict | None:
    """The first stored data point after lift-off (or after the separation that leaves ``stage`` stages)
    with a CP, from the simulation of the motor configuration analysed; None when the file has none."""
    sims = root.find("simulations")
    if sims is None:
        return None
    chosen = [s for s in sims if (s.findtext("conditions/configid") or "") == (config_id or "")] if config_id \
        else list(sims)
    for sim in chosen:
        branch = sim.find("flightdata/databranch")
        if branch is None:
            continue
        types = english((branch.get("types") or "").split(","))
        if not all(c in types for c in ("Time", "CP location", "CG location")):
            continue
        index = {k: types.index(v) for k, v in COLUMNS.items() if v in types}
        events = [(float(e.get("time", "nan")), e.get("type", "")) for e in branch.findall("event")]
        liftoff = min((t for t, kind in events if kind == "liftoff"), default=0.0)
        separations = sorted(t for t, kind in events if kind == "stageseparation")
        dropped = stages_total - (stage or stages_total)
        if dropped == 0:
            start, ignition = liftoff, 0.0
        elif dropped <= len(separations):
            start = separations[dropped - 1]
            ignition = min((t for t, kind in events if kind == "ignition" and t >= start - 1e-9), default=start)
        else:
            continue
        for dp in branch.findall("datapoint"):
            values = (dp.text or "").split(",")
            try:
                row = {k: float(values[i]) for k, i in index.items()}
            except (ValueError, IndexError):
                continue
            if row["time"] < start or not (math.isfinite(row["cp"]) and math.isfinite(row["cg"])):
                continue
            if row["time"] == start and dropped > 0:
                continue   # the separation instant belongs to the stack before it
            row.update(simulation=(sim.findtext("name") or "").strip(), status=sim.get("status", ""),
                       since_ignition=row["time"] - ignition)
            return row
    return None


def summary_only(root, config_id: str | None):
    """The configuration's stored <simulation> that keeps its summary (<flightdata maxaltitude=…>) but no time series
    with a CP to compare (OpenRocket keeps an outdated run's so), or None; not one whose columns are in a language
    not read (said so instead)."""
    sims = root.find("simulations")
    return next((s for s in (sims if sims is not None else [])
                 if (not config_id or (s.findtext("conditions/configid") or "") == config_id)
                 and s.find("flightdata") is not None and s.find("flightdata").get("maxaltitude")
                 and not _unread(s.find("flightdata/databranch"))), None)


def _unread(branch) -> bool:
    """A stored databranch whose columns are named in a language windtunnel does not read."""
    return branch is not None and unread_language((branch.get("types") or "").split(","))


def _no_point(root, config_id: str | None, flown: bool = False) -> str:
    """Why there is nothing to compare at lift-off: no stored data, or data whose columns are in a language not
    read. ``flown``: a summary kept alone is set beside our flight in the lines after (its figures there)."""
    sims = root.find("simulations")
    branches = [s.find("flightdata/databranch") for s in (sims if sims is not None else [])
                if not config_id or (s.findtext("conditions/configid") or "") == config_id]
    unread = [b for b in branches if _unread(b)]
    if unread:
        first = (unread[0].get("types") or "").split(",")[0].strip()
        return ("OpenRocket comparison: the file's stored flight data for this motor configuration name their "
                f"columns in a language windtunnel does not read (the first is '{first[:40]}'): resave the "
                "simulation from an OpenRocket in English")
    summary = summary_only(root, config_id)
    if summary is not None:   # OpenRocket keeps an outdated run's summary, without its time series
        data = summary.find("flightdata")
        figures = "" if flown else (f" (apogee {_number(data.get('maxaltitude'))} m, max "
                                    f"{_number(data.get('maxvelocity'))} m/s)")
        return (f"OpenRocket comparison: the file's '{(summary.findtext('name') or '').strip()[:60]}' for this motor "
                f"configuration ({summary.get('status', 'no status')}) keeps its summary only{figures}, no flight "
                "data to compare the CG, CP and margin at lift-off (run and save it again in OpenRocket)")
    return ("OpenRocket comparison: the file stores no simulation data for this motor configuration "
            "(run and save a simulation in OpenRocket)")


def _number(text: str | None) -> str:
    """A stored summary figure as written, to 4 significant figures ("?" if it is no number)."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return "?"
    return f"{value:.4g}" if math.isfinite(value) else "?"


def cp_with_body_lift(rocket: Rocket, mach: float, alpha: float, aero=None) -> float:
    """Our Barrowman terms at α plus OpenRocket's body lift K·(A_plan/A_ref)·sin²α at the planform centroid,
    summed over the body's segments and every pod's (OpenRocket SymmetricComponentCalc, each instance)."""
    aero = aero if aero is not None else barrowman(rocket, mach)
    pieces = [geometry.side_area(s) for s in rocket.body]
    pieces += [tuple(pod.count * v for v in geometry.side_area(s)) for pod in rocket.pods for s in pod.body]
    plan, moment = sum(a for a, _ in pieces), sum(m for _, m in pieces)
    cn_lift = BODY_LIFT_K * plan / rocket.reference_area * math.sin(alpha) ** 2
    cn_pot = aero.cn_alpha * alpha
    if cn_pot + cn_lift <= 0:
        return float("nan")
    return (cn_pot * aero.cp + cn_lift * moment / plan) / (cn_pot + cn_lift)


def _configuration(rocket: Rocket, config: str | None = None):
    """Re-read the .ork: its root, the motor configuration, the stage count and which stage was analysed."""
    from . import container as ork_container
    from .map import Mapper
    root = ork_container.parse(rocket.source)
    subs = root.find("rocket/subcomponents")
    total = len([s for s in subs if s.tag == "stage"]) if subs is not None else 1
    stage = None
    if total > 1:
        for n in range(1, total + 1):
            candidate = Mapper(rocket.source, root, config).build(n)
            if candidate.body == rocket.body and candidate.masses == rocket.masses:
                stage = None if n == total else n
                break
    mapper = Mapper(rocket.source, root, config)
    return root, mapper._motor_configuration(root.find("rocket")), total, stage


def _calibers(values: dict) -> dict:
    """The comparison's numbers as JSON keys: a margin (calibers) carries ``_cal`` (docs/json.md)."""
    return {f"{k}_cal" if k.startswith("margin") else k: v for k, v in values.items()}


# The two models' masses at the same time agree within 2 % on the reference files (a gram at lift-off; 41 g of 2.5 kg
# on the two-stage's first point): past this share a stored simulation is more likely of another version of the
# design (a file edited since, its results kept: a 16 g nose weight added read "mass +16.4 g" with no word).
STALE_MASS = 0.05
# Past these the same question is asked of the CP at the stored α (share of the length), the margin there (calibers)
# and the apogee (share of OpenRocket's): the reference files agree within 0.7 %, 0.12 cal and 1.1 % (2.7 % for an
# outdated run's summary); fins moved forward after the run read CP −103 mm, margin −3.57 cal, apogee −92 % unasked.
STALE_CP, STALE_MARGIN, STALE_APOGEE = 0.05, 0.5, 0.2
STALE_QUESTION = ("is the stored simulation of an earlier version of the design? (OpenRocket keeps a simulation's "
                  "results, marked up to date, until it is run again)")


def stale_line(found: list[str], rocket=None) -> list[str]:
    """The one line asking whether the stored run is of another version of the design, naming each disagreement
    ``found`` past what the two models differ by ("the masses by +49 %"); none when nothing is found. Where
    --motor replaced the stored run's motor (``rocket``'s ``motor_configuration``), that is the cause said, not
    asked: the stored run flew another motor, its mass and CG another rocket's."""
    if not found:
        return []
    head = f"  the stored run differs from this design more than the two models do ({'; '.join(found)})"
    chosen = getattr(rocket, "motor_configuration", None)
    if chosen is not None and chosen.replaced:
        return [f"{head}, as --motor replaced its motor ({chosen.name} in the stored run): compare without --motor "
                "to check the stored run against the design"]
    return [f"{head}: {STALE_QUESTION}"]


def apogee_gap(flight: dict | None) -> list[str]:
    """The apogee's disagreement past STALE_APOGEE, as ``stale_line`` names it (none: not flown, or within it)."""
    ours, theirs = ((flight or {}).get(side) or {} for side in ("ours", "openrocket"))
    mine, other = ours.get("apogee_altitude"), theirs.get("apogee_altitude")
    if not mine or not other or abs(mine - other) <= STALE_APOGEE * other:
        return []
    return [f"the apogee by {100 * (mine - other) / other:+.0f} %"]


def compare_with_openrocket(result: Analysis, config: str | None = None) -> Analysis:
    """The analysis with an ``openrocket`` comparison attached (to_dict) and its lines in the summary.

    OpenRocket's stored CP and margin are at the flight's angle of attack there, so they are set beside our
    CP at that same α (aero/alpha.py), with the Barrowman α = 0 values beside, labelled.
    """
    rocket = result.rocket
    if not rocket.source.lower().endswith(".ork"):
        line = "OpenRocket comparison: only for .ork input"
        return replace(result, extras={**result.extras, "openrocket": None, "openrocket_lines": [line]})
    wanted = config   # (the configuration as asked: a number or name, for the staged flight)
    root, config, total, stage = _configuration(rocket, config)
    point = stored_point(root, config, total, stage)
    lines = []
    if point is None:
        from .stored_flight import flight_comparison
        kept = summary_only(root, config)
        if kept is None:
            lines.append(_no_point(root, config))
            return replace(result, extras={**result.extras, "openrocket": None, "openrocket_lines": lines})
        # a summary alone: no point to compare at lift-off, but its apogee and speeds beside our flight in its
        # conditions, as for a run with its time series
        name = (kept.findtext("name") or "").strip()
        flight, flown = flight_comparison(rocket, root, name, config, wanted, stage)
        data = {"simulation": name, "status": kept.get("status", ""), "summary_only": True, "flight": flight}
        lines += [_no_point(root, config, flown=bool(flown)), *flown, *stale_line(apogee_gap(flight), rocket)]
        return replace(result, extras={**result.extras, "openrocket": data, "openrocket_lines": lines})
    d, length = rocket.reference_diameter, rocket.length
    props = mass_mod.at_time(rocket, point["since_ignition"])
    mach = point.get("mach", result.mach)
    alpha = point.get("alpha", 0.0)
    from ...aero.alpha import Coefficients, alpha_model, shadow_roll
    aero0 = barrowman(rocket, mach)
    cp0 = aero0.cp
    # OpenRocket flies unrolled, its flow angle θ = 0 (FinSetCalc: CNα1·sin²(θ − φ) per fin), which is our
    # extra roll 0; it matters for 1- and 2-fin sets, where our α = 0 CP is the least stable roll's, and for
    # the fins' shadow in the crossflow (3 fins cast a different one at each roll), seen along that flow.
    unrolled = barrowman(rocket, mach, roll=0.0)
    cp_alpha = cp_with_body_lift(rocket, mach, alpha, unrolled)
    cp_at = float(alpha_model(rocket, mach, Coefficients(roll=shadow_roll(0.0)), aero=unrolled).cp(alpha))
    ours = {"cg": props.cg, "cp": cp0, "margin": (cp0 - props.cg) / d, "mass": props.mass,
            "cp_with_body_lift": cp_alpha, "margin_with_body_lift": (cp_alpha - props.cg) / d,
            "cp_at_alpha": cp_at, "margin_at_alpha": (cp_at - props.cg) / d}
    theirs = {k: point[k] for k in ("cg", "cp", "margin", "mass") if k in point}
    diff = {k: ours[k] - theirs[k] for k in theirs}
    data = {"simulation": point["simulation"], "status": point["status"], "time": point["time"],
            "time_since_ignition": point["since_ignition"], "mach": mach,
            "openrocket": _calibers(theirs), "ours": _calibers(ours), "difference": _calibers(diff),
            "difference_percent_of_length": {k: 100 * diff[k] / length for k in ("cg", "cp") if k in diff},
            "cp_with_body_lift_difference": cp_alpha - theirs["cp"], "alpha_deg": math.degrees(alpha),
            "cp_at_alpha_difference": cp_at - theirs["cp"],
            "cp_at_alpha_difference_percent_of_length": 100 * (cp_at - theirs["cp"]) / length}
    mm = 1000.0
    lines += [f"OpenRocket comparison: '{point['simulation']}' ({point['status']}) at t = {point['time']:.3f} s "
              f"(first point after lift-off with a CP), Mach {mach:.3f}, α {math.degrees(alpha):.1f}°",
              f"  {'':<30}{'ours':>10}{'OpenRocket':>12}{'difference':>12}{'% length':>10}"]
    a_deg = math.degrees(alpha)

    # An incomplete model's numbers as the JSON nulls them (analysis.unassessed_keys: no margin; no CG or mass when
    # its mass is missing; no CP when its aerodynamics is not all there): "not assessed". OpenRocket's own stay.
    unassessed = unassessed_keys(rocket)

    def row(label, value, other, shown=True, unit="mm", scale=mm, fmt=".1f", width=9, lead=7):
        if not shown:
            lines.append(f"  {label:<30}{NOT_ASSESSED:>{lead + 1 + len(unit)}}{other * scale:>{width}{fmt}} {unit}")
            return
        lines.append(f"  {label:<30}{value * scale:>{lead}{fmt}} {unit}{other * scale:>{width}{fmt}} {unit}"
                     f"{(value - other) * scale:>+{width}{fmt}} {unit}"
                     + (f"{100 * (value - other) / length:>+9.1f}%" if unit == "mm" else ""))
    row("CG (same time)", ours["cg"], theirs["cg"], "cg" not in unassessed)
    for label, value in ((f"CP at α {a_deg:.1f}° (ours)", cp_at), ("CP Barrowman α 0", cp0),
                         ("CP Barrowman + OR body lift", cp_alpha)):
        row(label, value, theirs["cp"], "cp" not in unassessed)
    if "margin" in theirs:
        for label, value in ((f"margin at α {a_deg:.1f}°", ours["margin_at_alpha"]), ("margin α 0", ours["margin"])):
            row(label, value, theirs["margin"], "margin_cal" not in unassessed, "cal", 1.0, ".2f", 8)
    if "mass" in theirs:
        row("mass (same time)", ours["mass"], theirs["mass"], "mass" not in unassessed, "g", mm, ".1f", 10, 8)
    lines.append(f"  OpenRocket's stored CP and margin are at the flight's α ({a_deg:.1f}°): compare the 'at α' rows; "
                 "the α 0 rows are the Barrowman values the verdict uses")
    found = []   # what disagrees more than the two models do (stale_line)
    if "mass" in theirs and "mass" not in unassessed and abs(diff["mass"]) > STALE_MASS * theirs["mass"]:
        found.append(f"the masses by {100 * diff['mass'] / theirs['mass']:+.0f} %")
    if "cp" not in unassessed and abs(cp_at - theirs["cp"]) > STALE_CP * length:
        gap = cp_at - theirs["cp"]
        found.append(f"the CP at α by {gap * mm:+.1f} mm, {100 * gap / length:+.0f} % of the length")
    if "margin" in theirs and "margin_cal" not in unassessed and \
            abs(ours["margin_at_alpha"] - theirs["margin"]) > STALE_MARGIN:
        found.append(f"the margin at α by {ours['margin_at_alpha'] - theirs['margin']:+.2f} cal")
    from .stored_flight import flight_comparison, mass_at_odds, simulation_named
    odds, said = mass_at_odds(simulation_named(root, point["simulation"], config), rocket)
    data["stored_mass_at_odds"] = odds
    lines += said
    if result.cg_given:   # a model-to-model comparison: the parts' CG, as OpenRocket computes its own
        lines.append(f"  our CG and margins here are from the parts, as OpenRocket computes them: the verdict's are "
                     f"from the CG given with --cg ({result.launch.cg * mm:.1f} mm at launch)")
    if not math.isclose(aero0.roll, 0.0):
        lines.append(f"  1- or 2-fin sets: our α = 0 CP is at the least stable roll ({math.degrees(aero0.roll):.0f}°); "
                     "the 'at α' and body-lift lines are at OpenRocket's unrolled flight (roll 0°)")
    data["flight"], flown = flight_comparison(rocket, root, point["simulation"], config, wanted, stage)
    lines += flown + stale_line(found + apogee_gap(data["flight"]), rocket)
    return replace(result, extras={**result.extras, "openrocket": data, "openrocket_lines": lines})
