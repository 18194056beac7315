"""``windtunnel sweep``: the full grid of a design file's fields (``--vary``), each variant analysed (and flown)."""
from __future__ import annotations

import math
import shlex
from pathlib import Path

import click

from ..errors import InputError
from ..judging.analysis import thresholds, wind_limit
from . import analyze as analyze_command
from .common import (check_plot_format, check_table_target, check_target, engine_options, exit_on_bugs, study_table,
                     to_json, write_table, wrote_line)

SHARED = ("mach", "min_margin", "max_margin", "rail_text", "wind_limit_text")   # analyze's, so both read alike
# the wind's fields a calm flight never reads (wind_from and turbulence without a wind the reader refuses itself;
# a tilted rail's bearing sets where even a calm flight lands)
CALM_IDLE = {("launch", key) for key in ("wind_height", "wind_profile", "seed")}


@click.command("sweep")
@click.argument("design", type=click.Path(dir_okay=False))
@click.option("--vary", "specs", multiple=True, required=True, metavar="FIELD=START:STOP:COUNT",
              help='A field of the design file by its TOML path and its values: a range '
                   '(fins[0].span="30 mm:60 mm:16", ends included) or a list (motor.designation=C6-5,D12-5). '
                   'Repeat for the full grid of several fields.')
@click.option("--fly", is_flag=True, help="Also fly each variant as fly does (apogee, speeds; the design needs a "
                   "motor; a staged design staged, its row the last upper stage's flight).")
@click.option("-o", "--output", type=click.Path(dir_okay=False), metavar="FILE.csv|.json",
              help="Write the table as CSV, or as the --json document.")
@click.option("--json", "as_json", is_flag=True, help="Print the table as one JSON object (SI units).")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False), metavar="FILE.png",
              help="Draw the margin against the varied field (one curve per value of the others), or a map "
                   "over two numeric fields with the 1-caliber and --min-margin contours.")
@engine_options
def command(design, specs, fly, output, as_json, plot_path, workers, scheduler, timeout, mach, min_margin,
            max_margin, rail_text, wind_limit_text):
    """Analyse every variant of DESIGN (.toml) over the grid of the --vary fields; one table row each."""
    from .. import limits
    from ..inputs.design.toml_syntax import read_toml_text
    from ..studies import engine, vary
    from ..studies.rows import columns
    from ..studies.sweep import CHUNK, FLOWN_CHUNK, SweepOptions, run_chunk
    from ..judging.day import rail_length

    thresholds(min_margin, max_margin)   # 0 ≤ min < max, as analyze asks
    path = Path(design)
    if path.suffix.lower() == ".ork":   # export writes the design file a sweep can vary
        raise InputError(design, "", "sweep varies the fields of a design file (.toml): export this one first "
                         f"(windtunnel export {shlex.quote(design)} -o {shlex.quote(path.stem + '.toml')}) and sweep "
                         "that; batch analyses .ork files")
    if path.suffix.lower() != ".toml":
        raise InputError(design, "", "sweep varies the fields of a design file (.toml); batch analyses meshes "
                         "and .ork files")
    text, data = read_toml_text(path, "design file")
    check_table_target(output, (path,))
    check_target("--plot", plot_path, (path,))
    check_plot_format(plot_path)
    stages = data.get("stage") if isinstance(data.get("stage"), list) else [data]
    if fly and not any(isinstance(s, dict) and "motor" in s for s in stages):   # each row would only say so
        raise InputError(design, "--fly", "the design has no [motor] table to fly: add one (then --vary "
                                          "motor.designation=… sweeps motors too), or leave out --fly")
    varies = [vary.parse(spec, data, design) for spec in specs]
    still = next((v.path for v in varies if (v.steps[0][0], v.steps[-1][0]) in vary.WIND_ONLY), None)
    windy = any(v.path == "launch.wind" for v in varies) or _design_wind(data, design) > 0
    if still and not fly and not windy:
        raise InputError(design, f"--vary {still}", "changes only a flight in a wind, and the design's checks fly "
                                                    "in still air, so every row would be the same: add --fly, or "
                                                    "a [launch] wind")
    idle = next((v.path for v in varies if (v.steps[0][0], v.steps[-1][0]) in CALM_IDLE), None)
    if idle and fly and not windy:   # --fly in still air too: each row the same flight
        raise InputError(design, f"--vary {idle}", "changes only a flight in a wind, and every variant flies in "
                                                   "still air, so every row would be the same: add a [launch] wind, "
                                                   "or vary launch.wind too")
    twice = sorted({v.path for v in varies if [w.path for w in varies].count(v.path) > 1})
    if twice:
        raise InputError(design, "--vary", f"{twice[0]} is varied twice")
    if rail_text is not None and any(v.path == "launch.rail_length" for v in varies):   # --rail is every row's
        raise InputError(design, "--vary launch.rail_length", f"--rail {rail_text} sets every variant's rail, over "
                                 "the [launch] rail_length varied, so every row would fly that one rail: leave out "
                                 "--rail, or this --vary")
    limits.check("study_variants", math.prod(len(v.values) for v in varies), design, "--vary")
    if plot_path:
        from ..present.study_plots import check_plottable
        check_plottable(varies)
    options = SweepOptions(mach=mach, min_margin=min_margin, max_margin=max_margin, fly=fly,
                           wind_limit=wind_limit(wind_limit_text, vary.bare_unit(data, "rail_length")),
                           rail_given=rail_text is not None,
                           rail_length=rail_length(rail_text, vary.bare_unit(data, "rail_length"),
                                                   _design_length(path) if rail_text is not None else None))
    grid = vary.grid(varies)
    _say_bare_turbulence(varies, path)   # (once the sweep is not refused)
    items = [(i, tuple(v.values[j] for v, j in zip(varies, combo))) for i, combo in enumerate(grid)]
    paths = tuple(v.path for v in varies)
    # variants per task while every worker has one (studies/sweep.py); in a wind each variant flies it alone
    size = FLOWN_CHUNK if fly or windy else CHUNK
    rows = engine.run(run_chunk, lambda chunk: (text, design, paths, chunk, options), items, workers=workers,
                      scheduler=scheduler, progress=not as_json, timeout=timeout, label="sweep",
                      least=size, most=size)
    _refuse_if_none_read(rows)
    # (above the table; a sweep refused whole says its values' unit in its error)
    for note in filter(None, (vary.bare_note(v, data) for v in varies)):
        click.echo(f"windtunnel: note: {note}", err=True)
    for row, combo in zip(rows, grid):
        row.update({v.column: v.cell(j) for v, j in zip(varies, combo)})
    names = columns(rows, ("variant", *(v.column for v in varies)))
    document = {"design": design, "fields": [{"path": v.path, "unit": v.unit, "values": list(v.values)}
                                             for v in varies],
                "columns": names, "rows": [{n: row.get(n) for n in names} for row in rows]}
    if output:
        write_table(output, rows, names, document)
    if plot_path and not any(row.get("verdict") not in (None, "incomplete") for row in rows):
        click.echo(f"no plot written to {plot_path}: no variant has a margin to draw (each failed or is incomplete: "
                   "see the table)", err=True)
        plot_path = None
    if plot_path:
        from ..present.study_plots import sweep_plot
        sweep_plot(varies, grid, rows, plot_path, min_margin, title=data.get("name") or path.stem)
    if as_json:
        click.echo(to_json(document))
    else:
        click.echo(study_table(rows, names, [v.column for v in varies], output, required=min_margin))
    if output or plot_path:
        click.echo(wrote_line(" and ".join(p for p in (output, plot_path) if p), rows, "variants"), err=True)
    exit_on_bugs(rows)


command.params += [p for p in analyze_command.command.params if p.name in SHARED]


def _say_bare_turbulence(varies, path: Path) -> None:
    """A bare turbulence below 1 read as a fraction, said as analyze says it: the varied values' (``--vary
    launch.turbulence=0.1,0.3``) where they replace the design's own, else the design's own [launch] one."""
    from ..inputs.design.launch import turbulence_fraction, turbulence_note
    from ..judging.day import bare_turbulence_said
    varied = next((v for v in varies if v.path == "launch.turbulence"), None)
    if varied is None:
        return bare_turbulence_said(None, None, path)
    bare = []   # (as written, as read)
    for value in varied.values:
        try:
            fraction = turbulence_fraction(value, str(path), "--vary launch.turbulence")
        except InputError:   # its variant's row says what is wrong with it
            continue
        if turbulence_note(value, fraction, ""):
            bare.append((str(value).strip(), f"{100 * fraction:g} %"))
    if bare:
        click.echo(f"windtunnel: warning: --vary launch.turbulence {', '.join(w for w, _ in bare)}: read as "
                   f"fractions ({', '.join(r for _, r in bare)}); write each with % to say which", err=True)


def _refuse_if_none_read(rows: list[dict]) -> None:
    """A sweep no variant of which gives a result is refused, exit 2, with the first error and the count: in the same
    words, the file's own error whatever the values (a fin's thickness = -2); else each refused for its value
    (launch.rail_length=36,48, in mm: exit 0, a table of errors alone). Our own bug in a row is exit_on_bugs'."""
    errors = [row.get("error") if row.get("verdict") is None else None for row in rows]
    if not rows or not all(errors) or any(str(e).startswith("internal error") for e in errors):
        return
    if len(rows) == 1:
        raise InputError("", "", f"the one variant is refused: {errors[0]}")
    if len(set(errors)) == 1:
        raise InputError("", "", f"all {len(rows)} variants are refused alike: {errors[0]}")
    raise InputError("", "", f"all {len(rows)} variants are refused, each for its value; the first: {errors[0]}")


def _design_wind(data: dict, design: str) -> float:
    """The design's own [launch] wind, m/s (0: still air)."""
    from ..inputs.design.launch import launch_table
    return launch_table(data, design).get("wind", 0.0)


def _design_length(path: Path) -> float | None:
    """The length (m) of the rocket the design file describes, which a bare --rail is held to as analyze holds it;
    None where the file as it stands is not read (each variant's row then says why)."""
    from ..inputs import load
    try:
        return load(path).length
    except InputError:
        return None
