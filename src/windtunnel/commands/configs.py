"""``analyze --all-configs`` and ``fly --all-configs``: one row per motor configuration of an .ork file.

Each configuration is loaded as ``--config N`` would load it. ``fly`` flies a configuration whose motors sit
in more than one stage staged (flight/staging.py): its row is the last upper stage's flight.
"""
from __future__ import annotations

from ..errors import InputError, NotCovered
from .common import load_input, resolve_design, to_json

# What one configuration may meet that the others need not (a motor refused, a flight outside the methods): its
# row says it, and the table goes on
ROW_ERRORS = (InputError, NotCovered)


def _configs(design, inputs) -> tuple:
    path = resolve_design(design)
    if path.suffix.lower() != ".ork":
        raise InputError(str(path), "--all-configs", "applies to OpenRocket (.ork) files only")
    if inputs.get("config"):
        raise InputError(str(path), "--all-configs", "lists every configuration; leave out --config")
    from ..inputs.ork.load import configurations
    configs = configurations(path)
    if not configs:
        raise InputError(str(path), "--all-configs", "the design has no motor configurations")
    return path, configs


def analyze_all(design, inputs, mach, min_margin, max_margin, as_json) -> str:
    """Each configuration's margins, verdict and go / no-go, judged as ``analyze --config N`` judges it
    (analyze.judged: its flights, rail exit, envelope, a staged one's staged flight and upper stages)."""
    path, configs = _configs(design, inputs)
    rows = judged_rows(path, configs, inputs, mach=mach, min_margin=min_margin, max_margin=max_margin)
    if as_json:
        return to_json({"source": str(path), "motor_configurations": rows})
    lines = [f"{path}: {len(rows)} motor configuration{'s' if len(rows) != 1 else ''} (the stack's margins at "
             "launch and burnout; verdict and ready as analyze --config N judges each)",
             f"  {'#':>2}  {'configuration':<28}{'mass':>9}{'CG':>9}{'launch':>9}{'burnout':>9}  {'verdict':<12}"
             f"{'ready':<12}failed checks",
             f"  {'':>2}  {'':<28}{'g':>9}{'mm':>9}{'cal':>9}{'cal':>9}"]
    for r in rows:
        mark = "*" if r["default"] else " "
        if "error" in r:
            lines.append(f"  {r['config']:>2}{mark} {r['name'][:27]:<28}not analysed: {r['error']}")
            continue
        lines.append(f"  {r['config']:>2}{mark} {r['name'][:27]:<28}{r['launch_mass'] * 1000:>9.1f}"
                     f"{r['launch_cg'] * 1000:>9.1f}{r['launch_margin_cal']:>9.2f}"
                     f"{r['burnout_margin_cal']:>9.2f}  {r['verdict']:<12}{r['ready'].upper():<12}"
                     f"{r['failed_checks'] or '—'}")
    lines.append(_footer(rows, "analyse", " (it says why a check fails)"))
    return "\n".join(lines)


def judged_rows(path, configs, inputs, **options) -> list[dict]:
    """One row per configuration of ``configs`` (ork.load.configurations'), each judged as ``analyze --config N``
    judges it (analyze.judged, with ``options``: its mach, margins and others as typed); one that cannot be
    judged holds its error. (analyze --all-configs, and the others of batch's and report's .ork: ``differing``)"""
    from ..studies.rows import check_names
    from .analyze import judged
    rows = []
    for c in configs:
        one = {**inputs, "config": str(c["number"])}
        try:
            _, rocket = load_input(str(path), **one)
            a = judged(path, rocket, one, **options)[0]
        except ROW_ERRORS as exc:
            rows.append(_error_row(c, exc))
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


def fly_all(design, inputs, fly_one, as_json, fly_stack, cd_given: bool = False, rail: float | None = None,
            notes=None) -> str:
    """``fly_one(rocket)`` → Flight for each single-stage configuration; ``fly_stack(number)`` →
    StagedFlight for a multi-stage one. ``cd_given``: a --cd, which no staged configuration takes. ``rail``: the
    rail they all leave (m), named in the header; ``notes(path, number)``: the sentences fly --config N notes of
    its launch against OpenRocket's run (common.ork_launch_notes), said once for the configurations they share."""
    from .fly_staged import warnings as staged_warnings
    path, configs = _configs(design, inputs)
    staged = next((c["number"] for c in configs if len(c["motor_stages"]) > 1), None)
    if cd_given and staged is not None:   # the user's option, not one configuration's error: refused whole
        raise InputError(str(design), "--cd", f"configuration {staged} flies staged, and the stack and its upper "
                                              f"stage do not share a C_D: fly it alone with one --cd per stage "
                                              f"(--config {staged} --cd 2=… --cd 1=…), or leave out --cd")
    rows = []
    for c in configs:
        try:
            rows.append(_flown_row(c, path, inputs, fly_one, fly_stack, staged_warnings))
        except ROW_ERRORS as exc:
            rows.append(_error_row(c, exc))
    if as_json:
        return to_json({"source": str(path), **({} if rail is None else {"rail_length": rail}),
                        "motor_configurations": rows})
    lines = [f"{path}: {len(rows)} motor configuration{'s' if len(rows) != 1 else ''}"
             + ("" if rail is None else f", from a {rail:.3g} m rail"),
             f"  {'#':>2}  {'configuration':<28}{'apogee':>8}{'at':>7}{'max v':>8}{'rail':>7}{'delay':>7}"
             f"{'ideal':>7}  warnings", f"  {'':>2}  {'':<28}{'m':>8}{'s':>7}{'m/s':>8}{'m/s':>7}{'s':>7}{'s':>7}"]
    for r in rows:
        mark = "*" if r["default"] else " "
        if "not_flown" in r or "error" in r:
            why = r.get("not_flown") or f"not flown: {r['error']}"
            lines.append(f"  {r['config']:>2}{mark} {r['name'][:27]:<28}{why}")
            continue
        delay = "apogee" if r["delay"] is None else f"{r['delay']:g}"
        rail = f"{r['rail_exit_speed']:.1f}" if r["rail_exit_speed"] is not None else "—"
        lines.append(f"  {r['config']:>2}{mark} {r['name'][:27]:<28}{r['apogee_altitude']:>8.0f}"
                     f"{r['apogee_time']:>7.2f}"
                     f"{r['max_speed']:>8.1f}{rail:>7}{delay:>7}{r['ideal_delay']:>7.2f}  {len(r['warnings']) or '—'}")
    lines.append(_footer(rows, "fly", " (it gives its warnings)"))
    if notes is not None:
        lines += _shared_notes(path, [r for r in rows if "apogee_altitude" in r], notes)
    return "\n".join(lines)


def _shared_notes(path, rows, notes) -> list[str]:
    """Each note once, with the configurations it is of ("of this configuration" → "of configurations 1 and 2")."""
    from .common import THIS_CONFIGURATION
    said: dict[str, list[int]] = {}
    for r in rows:
        for note in notes(path, r["config"]):
            said.setdefault(note, []).append(r["config"])
    out = []
    for note, numbers in said.items():
        which = (f"configuration {numbers[0]}" if len(numbers) == 1 else
                 "every configuration" if len(numbers) == len(rows) > 2 else
                 f"configurations {', '.join(map(str, numbers[:-1]))} and {numbers[-1]}")
        out.append(f"  note: {note.replace(THIS_CONFIGURATION, which)}")
    return out


def _error_row(c: dict, exc: BaseException) -> dict:
    """A configuration's row that says why it is not judged (its error as analyze --config N gives it)."""
    from ..studies.rows import failure
    return {"config": c["number"], "name": c["name"], "default": c["default"], "error": failure(exc)}


def _flown_row(c: dict, path, inputs, fly_one, fly_stack, staged_warnings) -> dict:
    """One configuration's row of ``fly_all``: its flight as ``fly --config N`` flies it."""
    row = {"config": c["number"], "name": c["name"], "default": c["default"]}
    if len(c["motor_stages"]) > 1:
        staged = fly_stack(c["number"])
        f, t0 = staged.flight, staged.offset
        row.update(motor=staged.motors,
                   staged=True, apogee_altitude=f.apogee.altitude, apogee_time=f.apogee.time + t0,
                   max_speed=max([f.max_speed] + [p.separation.speed for p in staged.phases]),
                   rail_exit_speed=staged.phases[0].rail_exit_speed, delay=f.delay,
                   ideal_delay=f.ideal_delay, landing_time=f.landing.time + t0,
                   warnings=staged_warnings(staged))
        return row
    _, rocket = load_input(str(path), **{**inputs, "config": str(c["number"])})
    if rocket.motor is None:
        row["not_flown"] = "no motor from the bundled library in this configuration"
        return row
    f = fly_one(rocket)
    row.update(motor=rocket.motor.motor.designation, apogee_altitude=f.apogee.altitude, apogee_time=f.apogee.time,
               max_speed=f.max_speed, rail_exit_speed=f.rail_exit.speed if f.rail_exit else None,
               delay=f.delay, ideal_delay=f.ideal_delay, landing_time=f.landing.time, warnings=list(f.warnings))
    return row


def _footer(rows, verb: str, why: str = "") -> str:
    """What the ``*`` marks, or that nothing is marked: then the first is the one flown without --config
    (ork/motor.choose_configuration); ``why``: what --config N adds."""
    if any(r["default"] for r in rows):
        return f"  * the file's default configuration; {verb} one with --config N{why}"
    return f"  the file marks none its default: without --config, the first; {verb} one with --config N{why}"
