"""One analysis (and flight) as one table row of plain numbers and words (SI; the names of docs/json.md:
the nested keys joined by "_", `launch.margin_cal` → `launch_margin_cal`),
and the table as CSV."""
from __future__ import annotations

import csv
import io
import math

from ..analysis import without_unassessed

# Every result column, in table order (a row holds those its study computed; the rest stay empty).
ANALYSIS_COLUMNS = ("motor_configuration", "other_configurations", "ready", "verdict", "failed_checks",
                    "warned_checks", "min_margin_cal", "launch_margin_cal",
                    "burnout_margin_cal", "at_max_mach_margin_cal", "at_max_q_margin_cal",
                    "wind_margin_cal", "cp", "launch_cg", "burnout_cg", "launch_mass",
                    "lateral_area_centroid", "memo_rule_ok", "envelope_alpha_limit_deg",
                    "envelope_alpha_unstable_deg", "envelope_max_crosswind", "warning_count", "incomplete")
RAIL_COLUMNS = ("rail_exit_speed", "rail_exit_margin_cal")
# A batch row's, each in every row (null where a file failed): a script reads row["ready"] of any batch
BATCH_COLUMNS = ANALYSIS_COLUMNS + RAIL_COLUMNS + ("warning_text",)
FLIGHT_COLUMNS = ("apogee_altitude", "max_speed", "max_mach", "deployment_speed", "descent_rate")


def analysis_row(result) -> dict:
    """The go / no-go, margins, CP, CG, envelope and verdict of an ``analysis.Analysis`` (from ``assess``);
    ``failed_checks`` names the checks that fail, space-separated, ``warned_checks`` those that warn (a deployment
    too fast, a margin in wind below the required: go, warned); ``min_margin_cal`` is the smallest margin of
    the flight, as a dispersion's (launch, rail exit, burnout, max Mach and max q with a motor, each upper stage's
    flight configuration, and in a [launch] wind the one at the α it reaches); ``warning_count`` counts the
    warnings; ``incomplete`` says why the go / no-go is incomplete;
    ``motor_configuration``: an .ork of several, the one judged ("configuration 4 of 5, [C6-5]")."""
    margins = {"launch_margin_cal": result.launch_margin.calibers, "burnout_margin_cal": result.burnout_margin.calibers}
    for key in ("max_mach", "max_q"):
        if result.extras.get(key):
            margins[f"at_{key}_margin_cal"] = result.extras[key]["margin_cal"]
    in_wind, named = _read_checks(result.checks)
    # a multi-stage rocket's upper configurations (checks.with_configurations) are weighed too
    stages = [c.number for c in named.get("margin_stage", ()) if c.number is not None]
    row = {"ready": result.ready, "verdict": result.verdict,
           "failed_checks": " ".join(named["fail"]), "warned_checks": " ".join(named["warn"]),
           "min_margin_cal": min([*margins.values(), *stages]), **margins,
           "cp": result.aero.cp,
           "launch_cg": result.launch.cg, "burnout_cg": result.burnout.cg, "launch_mass": result.launch.mass,
           "lateral_area_centroid": result.lateral.centroid, "memo_rule_ok": result.memo_rule_ok,
           "warning_count": len(result.warnings)}
    if result.rocket.configuration_words:   # which of an .ork's configurations the row judged, as analyze names it
        row["motor_configuration"] = result.rocket.motor_configuration.short()
    if in_wind is not None:   # flown in the design's [launch] wind: the margin at the α it reaches (-inf: tumbles)
        row["wind_margin_cal"] = -math.inf if in_wind.number is None else in_wind.number
    env = result.envelope
    if env is not None:   # how far off the wind it may fly (envelope.py), as analyze's envelope gives it
        limit = env.alpha_limit   # (its max_crosswind is the crosswind there)
        row.update(envelope_alpha_limit_deg=_deg(limit),
                   envelope_alpha_unstable_deg=_deg(env.alpha_unstable), envelope_max_crosswind=env.crosswind(limit))
    rail = result.extras.get("rail_exit")
    if rail:
        row.update(rail_exit_speed=rail["speed"], rail_exit_margin_cal=rail["margin_cal"])
    # the margins in the wind and at rail exit are the flight's too (a tumble's -inf is the smallest)
    flown = [m for m in (row["min_margin_cal"], row.get("rail_exit_margin_cal"), row.get("wind_margin_cal"))
             if m is not None and not math.isnan(m)]
    row["min_margin_cal"] = min(flown, default=math.nan)
    # no margin (nor CG, CP…) of what the model cannot assess, not even in a spreadsheet: analyze --json's nulls
    row = without_unassessed(row, result.rocket, missing=math.nan)
    if result.ready == "incomplete":   # and why, as analyze's ready line says it (a bare mesh's build, no motor)
        from ..ready_line import headline
        row["incomplete"] = headline(result)
    return _plain(row)


def _read_checks(checks) -> tuple:
    """What a row reads of its checks, in one pass (a sweep's every variant has a dozen or more): the first
    ``margin_in_wind`` (a warning, not the verdict; None: none), and {"fail": the failing checks' names, each once,
    "warn": the warning ones', "margin_stage": the upper configurations' margin checks}, in the checks' order."""
    in_wind, named = None, {"fail": {}, "warn": {}}
    for c in checks:
        name = c.name
        if c.status in named:
            named[c.status][name] = None
        if name == "margin_in_wind" and in_wind is None:
            in_wind = c
        elif name[:12] == "margin_stage":   # (a slice, not a call: startswith)
            named.setdefault("margin_stage", []).append(c)
    return in_wind, named


def check_names(result, status: str) -> str:
    """The names of the checks of ``result`` (an Analysis from ``assess``) whose status is ``status`` ("fail",
    "warn"), space-separated, each once: a row's ``failed_checks`` and ``warned_checks`` (a check may give several
    findings: a cut-short curve's motor_curve and its namesakes' were "motor_curve motor_curve")."""
    return " ".join(dict.fromkeys(c.name for c in result.checks if c.status == status))


def flight_row(flight) -> dict:
    """Apogee, peak speed and the recovery speeds of a ``flight.Flight`` (the rail exit is the analysis's)."""
    return _plain({"apogee_altitude": flight.apogee.altitude, "max_speed": flight.max_speed,
                   "max_mach": flight.max_mach,   # (a main alone flown as set: nothing deploys at apogee)
                   "deployment_speed": None if flight.opens_nothing else flight.deployment_speed,
                   "descent_rate": flight.descent_rate})


def _deg(angle: float | None) -> float | None:
    return None if angle is None else math.degrees(angle)


def _plain(row: dict) -> dict:
    """numpy scalars as Python numbers: the row is written as CSV text and JSON as it is."""
    out = {}
    for k, v in row.items():
        if type(v) not in _PLAIN:
            try:   # (a numpy scalar's: one call, not hasattr's and then its own)
                v = v.item()
            except AttributeError:
                pass
        out[k] = v
    return out


_PLAIN = frozenset((float, int, str, bool, type(None)))   # (what a row mostly holds: nothing to ask of them)


def failure(exc: BaseException) -> str:
    """The one line a row shows for what went wrong: a user's mistake as the CLI says it, a file that cannot be
    read or written as the system says it, else marked a bug (a ValueError too: the CLI shows ours as a traceback)."""
    from ..errors import NotCovered
    from ..errors import InputError
    if isinstance(exc, InputError):
        return exc.line()
    if isinstance(exc, NotCovered):   # a case the methods do not cover (stubby fins past Mach 0.9): not a bug
        return f"not assessed: {exc}"
    if isinstance(exc, OSError):
        return str(exc)
    return f"internal error (a bug, please report it): {type(exc).__name__}: {exc}"


def columns(rows: list[dict], first: tuple[str, ...], always: tuple[str, ...] = ()) -> list[str]:
    """``first`` (the inputs), then the result columns any row has or ``always`` names, in table order (a batch's
    ``report`` path last), then ``error``."""
    present = set().union(*rows, always) if rows else set(always)
    results = [c for c in ANALYSIS_COLUMNS + RAIL_COLUMNS + FLIGHT_COLUMNS + ("warning_text", "report") if c in present]
    return [*first, *results, "error"]


def to_csv(rows: list[dict], names: list[str]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(names)
    for row in rows:
        writer.writerow([_cell(row.get(name)) for name in names])
    return out.getvalue()


def _cell(value):
    """A CSV cell: empty for no value or one not assessed (NaN); a tumble's margin, -inf, as "-inf" (a spreadsheet's
    or pandas's minimum then finds it, where an empty cell would read as no wind, no flight)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float) and math.isinf(value):
        return "-inf" if value < 0 else "inf"
    if isinstance(value, float):
        return repr(value)   # every digit: a CSV read back gives the same numbers
    return value
