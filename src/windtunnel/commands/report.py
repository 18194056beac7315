"""``windtunnel report``: the multi-page stability report PDF of a design, mesh or OpenRocket file."""
from __future__ import annotations

import shlex
import sys

import click

from ..errors import InputError
from ..judging.day import DAY_OPTIONS
from ..judging.load import INPUT_OPTIONS, load_input
from ..present.report_file import judged
from . import analyze as analyze_command
from .common import check_outputs, input_files, paper_option

# The analysis and input options are analyze's own, so both commands always accept the same ones.
SHARED = ("mach", "cg_text", "min_margin", "max_margin", "units", "axis", "nose", "material", "density", "wall",
          "infill", "mass_text", "extras", "stage", "config", "rail_text", "wind_limit_text", "flight_wind_text",
          "motor_specs", "site_text", "temperature", *DAY_OPTIONS)


@click.command("report")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("-o", "--output", type=click.Path(dir_okay=False), default="report.pdf", show_default=True,
              help="The PDF to write (replaced only when the new one is complete).")
@paper_option("Paper size; the side view is drawn to a true scale on it.")
@click.option("--png", type=click.Path(dir_okay=False),
              help="Also write a 1200×600 PNG for a forum post: the verdict with go / no-go, the side "
                   "view with CG and CP, the margins.")
def command(design, output, paper, png, **options):
    """Write the stability report of DESIGN (.toml, .stl or .ork; default: the bundled example)."""
    from ..present import report

    inputs = {k: options.get(k) for k in INPUT_OPTIONS}
    motor_specs = options.get("motor_specs") or ()
    path, rocket = load_input(design, **inputs, motor_specs=motor_specs)
    check_outputs(input_files(path, rocket, options.get("extras")), o=output, png=png)
    report.check_names(output, png)
    result, context = judged(path, rocket, inputs, motor_specs, options, _command_line())
    try:
        pages = report.write(result, output, paper=paper, png=png, context=context)
    except OSError as exc:         # full disk, no permission: the old files are still in place
        raise InputError(str(output), "-o", f"cannot write the report: {exc.strerror or exc}") from None
    click.echo(f"wrote {output} ({pages} pages){f' and {png}' if png else ''}: {outcome(result)}", err=True)


def command_line(path, output, given: dict) -> str:
    """The ``windtunnel report`` line that writes ``output`` of ``path`` with the options ``given`` (by their
    parameters' names; a default or None left out): the report's record of how it was made, where no report
    command was typed (batch --report-dir's)."""
    params = {p.name: p for p in command.params}
    words = ["windtunnel", "report", str(path), "-o", str(output)]
    for name, value in given.items():
        if value is not None and value != params[name].default:
            for each in value if isinstance(value, (tuple, list)) else (value,):   # (--motor: one a stage)
                words += [max(params[name].opts, key=len), str(each)]
    return " ".join(map(shlex.quote, words))


def outcome(result) -> str:
    """The verdict in one line; an incomplete model's reason, never a margin it does not assess (an incomplete no-go:
    both words and both reasons, as page 1's banner)."""
    if result.verdict == "incomplete":
        from ..present.report_summary import banner_words
        ready = f", {result.ready}" if result.ready not in ("", "incomplete") else ""
        return f"incomplete{ready} — {banner_words(result)[1]}"
    from ..present.report_text import governing_margin
    from ..stability import launch_state
    stack = f"{result.launch_margin.calibers:.2f} cal {launch_state(result.rocket)}"
    governing = governing_margin(result)   # an upper stage's margin the verdict is: it, then the stack's
    return f"{result.verdict}, {result.ready}, " + (f"margin {stack}" if governing is None else
                                                      f"{governing}; the full stack {stack}")


def _command_line() -> str:
    """The command as typed, for the report's record of how it was made."""
    args = sys.argv[1:] if sys.argv and sys.argv[0].endswith(("windtunnel", "cli.py")) else []
    return "windtunnel " + " ".join(shlex.quote(a) for a in args) if args else ""


command.params += [p for p in analyze_command.command.params if p.name in SHARED]
