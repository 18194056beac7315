"""An .ork's motor configurations, each judged as ``analyze --config N`` judges it (analyze --all-configs'
rows), and those whose go / no-go differs from the one judged (report's and batch's note of them)."""
from __future__ import annotations

from ..errors import InputError, NotCovered
from .load import load_input


# What one configuration may meet that the others need not (a motor refused, a flight outside the methods): its
# row says it, and the table goes on
ROW_ERRORS = (InputError, NotCovered)


def judged_rows(path, configs, inputs, **options) -> list[dict]:
    """One row per configuration of ``configs`` (ork.load.configurations'), each judged as ``analyze --config N``
    judges it (analyze.judged, with ``options``: its mach, margins and others as typed); one that cannot be
    judged holds its error. (analyze --all-configs, and the others of batch's and report's .ork: ``differing``)"""
    from ..studies.rows import check_names
    from .analysis import judged
    rows = []
    for c in configs:
        one = {**inputs, "config": str(c["number"])}
        try:
            _, rocket = load_input(str(path), **one)
            a = judged(path, rocket, one, **options)[0]
        except ROW_ERRORS as exc:
            rows.append(error_row(c, exc))
            continue
        rows.append({"config": c["number"], "name": c["name"], "default": c["default"],
                     "motor": a.rocket.motor.motor.designation if a.rocket.motor else None,
                     "launch_margin_cal": a.launch_margin.calibers,
                     "burnout_margin_cal": a.burnout_margin.calibers, "cp": a.aero.cp,
                     "launch_cg": a.launch.cg, "launch_mass": a.launch.mass, "verdict": a.verdict,
                     "ready": a.ready, "failed_checks": check_names(a, "fail"),
                     # no-go in the wind OpenRocket's saved run flew in, not in calm air (saved_wind.py)
                     "no_go_in_saved_wind": any(c.name == "saved_wind" and c.status == "fail" for c in a.checks)})
    return rows


def differing(path, result, inputs, **options) -> tuple[str, str]:
    """(a short cell, a sentence) naming the other motor configurations of an .ork whose go / no-go differs from
    ``result``'s (the one judged, the file's default unless --config), each judged by ``judged_rows`` as
    ``analyze --all-configs`` judges it; ("", "") for a file of one configuration (nothing more is read), or a
    motor replaced by --motor (the others fly their own). A go page for a file whose C6 configurations are no-go
    must not read as go for every motor the file names."""
    chosen = result.rocket.motor_configuration
    if chosen is None or chosen.count <= 1 or chosen.replaced:
        return "", ""
    from ..inputs.ork.load import configurations
    others = [c for c in configurations(path) if c["number"] != chosen.number]
    groups: dict[str, list[str]] = {}
    for r in judged_rows(path, others, inputs, **options):
        ready = "not analysed" if "error" in r else r["ready"]
        if ready != result.ready:
            groups.setdefault(ready, []).append(f"{r['config']} {r['name']}")
    if not groups:
        return "", ""
    said = "; ".join(f"{ready.upper() if ready != 'not analysed' else ready}: {', '.join(names)}"
                     for ready, names in groups.items())
    where = "--config N, --all-configs"
    return (f"{said} ({where})",
            f"Other motor configurations of this file differ from configuration {chosen.number}'s "
            f"{result.ready.upper()} judged here: {said} (see one with --config N, all with --all-configs)")


def error_row(c: dict, exc: BaseException) -> dict:
    """A configuration's row that says why it is not judged (its error as analyze --config N gives it)."""
    from ..studies.rows import failure
    return {"config": c["number"], "name": c["name"], "default": c["default"], "error": failure(exc)}

