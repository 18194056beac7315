"""``analyze --all-configs`` and ``fly --all-configs``: one row per motor configuration of an .ork file.

Each configuration is loaded as ``--config N`` would load it. ``fly`` flies a configuration whose motors sit
in more than one stage staged (flight/staging.py): its row is the last upper stage's flight.
"""
from __future__ import annotations

from ..errors import InputError
from ..judging.configs import ROW_ERRORS, error_row, judged_rows
from .common import to_json
from ..judging.load import load_input, resolve_design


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
            rows.append(error_row(c, exc))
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
    from ..judging.ork_notes import THIS_CONFIGURATION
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
