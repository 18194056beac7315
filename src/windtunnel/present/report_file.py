"""A file's report judged as ``windtunnel report`` judges it: its Analysis and the report's Context (the
report command's, and batch --report-dir's of each file)."""
from __future__ import annotations

from pathlib import Path

from ..judging.day import DAY_OPTIONS


def judged(path, rocket, inputs, motor_specs, options: dict, command: str = "", others: str | None = None):
    """(the Analysis, the ``present.report.Context``) of ``rocket``, read from ``path`` with the input options
    ``inputs`` and ``motor_specs``, as ``report`` judges and describes it: the worst flight configuration of a
    multi-stage design governing (with its page per configuration), an .ork's stored results beside ours and its
    notes. ``options``: report's others as typed (--mach, --min-margin, --max-margin always; any other left out
    not given); ``command``: the line that makes it; ``others``: configs.differing's sentence, where already made."""
    from ..judging.analysis import judged as analyze_judged
    from ..judging.configs import differing
    from . import report
    day = dict(mach=options["mach"], min_margin=options["min_margin"], max_margin=options["max_margin"],
               wind_limit_text=options.get("wind_limit_text"), rail_text=options.get("rail_text"),
               flight_wind_text=options.get("flight_wind_text"), site_text=options.get("site_text"),
               temperature=options.get("temperature"), day={name: options.get(name) for name in DAY_OPTIONS})
    result, configs = analyze_judged(path, rocket, inputs, motor_specs, cg_text=options.get("cg_text"),
                                     compare=path.suffix.lower() == ".ork", **day)
    # the .ork's other motor configurations whose go / no-go differs, judged on the same day (a --cg is one
    # configuration's balance point: none other is judged with it)
    if others is None:
        others = "" if options.get("cg_text") else differing(path, result, inputs, **day)[1]
    sources = tuple(p for p in (path, options.get("extras")) if p)
    return result, report.Context(sources=tuple(map(Path, sources)), command=command, configurations=tuple(configs),
                                  other_configurations=others)
