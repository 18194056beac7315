"""``windtunnel batch``: many design, mesh and OpenRocket files, one table row each (and each one's report)."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from ..errors import InputError
from ..judging.analysis import thresholds, wind_limit
from . import analyze as analyze_command
from .common import (check_table_target, engine_options, exit_on_bugs, paper_option, study_table, to_json, write_table,
                     wrote_line)

SHARED = ("mach", "min_margin", "max_margin", "rail_text", "wind_limit_text", "units", "axis", "nose", "material",
          "density", "wall", "infill")   # analyze's own options; the mesh ones apply to the meshes alone


@click.command("batch")
@click.argument("files", nargs=-1, required=True)
@click.option("-o", "--output", type=click.Path(dir_okay=False), metavar="FILE.csv|.json",
              help="Write the table as CSV, or as the --json document.")
@click.option("--json", "as_json", is_flag=True, help="Print the table as one JSON object (SI units).")
@click.option("--report-dir", type=click.Path(file_okay=False), metavar="DIR",
              help="Also write each file's report PDF into DIR (made if missing, in a folder that exists), named "
                   "after the file.")
@click.option("--motor", "motor_specs", multiple=True, metavar="[STAGE=]MOTOR",
              help='Fly every file on this motor, as analyze FILE --motor MOTOR: "C6-5", a .eng/.rse file, or '
                   "FILE:DESIGNATION; it replaces a file's own motor (the row's motor column names both); a staged "
                   "file takes one per stage: --motor 1=C6-7 --motor 2=C6-0.")
@paper_option("Paper size of the reports.")
@engine_options
def command(files, output, as_json, report_dir, paper, workers, scheduler, timeout, motor_specs, mach, min_margin,
            max_margin, rail_text, wind_limit_text, **mesh):
    """Analyse FILES (designs, meshes, .ork; folders and quoted globs too): one row each, errors in their row."""
    from ..studies import batch, engine
    from ..studies.rows import BATCH_COLUMNS, columns
    from ..judging.day import rail_length

    thresholds(min_margin, max_margin)   # 0 ≤ min < max, as analyze asks
    paths, left_out, notes = batch.expand(list(files))
    for line in notes:   # one empty folder among the class's does not stop the batch; a repeat is one row
        click.echo(f"batch: {line}", err=True)
    if left_out:   # a folder's README, its photos, its subfolders: said, so no file is missed unseen
        click.echo(f"batch: left out {len(left_out)} (not a design, mesh or .ork file; a folder inside is not "
                   f"searched: name it, or a glob such as 'dir/**/*.stl'): {', '.join(left_out)}", err=True)
    if rail_text is not None and _bare(rail_text):
        from ..limits import rail_readings
        raise InputError("", "--rail", f'{rail_text!r} has no unit, and the files of a batch have their own length '
                         f'units: give one ({rail_readings(float(rail_text))})')
    check_table_target(output, paths)
    if motor_specs:   # a motor not found is one line before the batch, not every row's error
        from ..motor_choice import stage_motors
        stage_motors(motor_specs)
    _check_mesh_options(paths, {k: v for k, v in mesh.items() if v is not None})
    _say_bare_turbulence(paths)
    reports = [None] * len(paths)
    if report_dir:
        folder = Path(report_dir)
        if folder.exists() and not folder.is_dir():
            raise InputError(report_dir, "--report-dir", "is a file, not a folder: give the folder to write the "
                                                         "reports in (a new name makes one)")
        parent = folder.parent if str(folder.parent) else Path(".")
        if not folder.exists() and not parent.is_dir():   # as -o's refusal: a slip in the path makes no tree
            raise InputError(report_dir, "--report-dir", f"the folder {parent} does not exist (the report folder "
                                                         "itself is made if missing, in a folder that exists)")
        try:
            folder.mkdir(exist_ok=True)
        except OSError as exc:
            raise InputError(report_dir, "--report-dir", f"cannot make the folder ({exc.strerror or exc})") from None
        from ..present.report import is_report
        keep = {p.name for p in folder.iterdir() if p.name.lower().endswith(".pdf") and not is_report(p)}
        named = batch.report_names(paths, folder, keep)
        apart = []   # reports named apart from their file, its name another file's too ('b-alpha.pdf', 'alpha-2.pdf')
        for path, report in zip(paths, named):   # a student's own PDF in the folder: kept, and said
            if (wanted := f"{path.stem}.pdf").casefold() in {k.casefold() for k in keep} and report.name != wanted:
                click.echo(f"batch: {folder / wanted} is not a windtunnel report: left as it is; the report of "
                           f"{path} is {report}", err=True)
            elif report.name != wanted:
                apart.append(f"{path} → {report}")
        if apart:   # which PDF is whose: the table on the terminal has no report column
            whose = "reports named apart from their files" if len(apart) > 1 else "report named apart from its file"
            click.echo(f"batch: {len(apart)} {whose}, another file's name being the same: {', '.join(apart)}", err=True)
        reports = [str(p) for p in named]
    options = batch.BatchOptions(mach=mach, min_margin=min_margin, max_margin=max_margin,
                                 wind_limit=wind_limit(wind_limit_text),
                                 rail_length=rail_length(rail_text), rail_given=rail_text is not None, paper=paper,
                                 mesh={k: v for k, v in mesh.items() if v is not None},
                                 typed=dict(rail_text=rail_text, wind_limit_text=wind_limit_text),
                                 motors=tuple(motor_specs))
    options = dataclasses.replace(options, report_lines=_report_lines(paths, reports, options))
    items = [(i, str(p), r) for i, (p, r) in enumerate(zip(paths, reports))]
    rows = engine.run(batch.run_chunk, lambda chunk: (chunk, options), items, workers=workers, scheduler=scheduler,
                      progress=not as_json, timeout=timeout, label="batch")
    for row, path in zip(rows, paths):
        row["file"] = str(path)
    # the same columns whether or not a file was read (an all-failed batch had file, name, error alone)
    first = ("file", "name", "motor") if motor_specs else ("file", "name")   # (--motor: the motor each flew)
    names = columns(rows, first, BATCH_COLUMNS + (("report",) if report_dir else ()))
    document = {"columns": names, "rows": [{n: row.get(n) for n in names} for row in rows]}
    if output:
        write_table(output, rows, names, document)
    if as_json:
        click.echo(to_json(document))
    else:
        shown = [n for n in columns(rows, first) if n != "warning_text"]   # (sentences: the CSV's and JSON's)
        click.echo(study_table(rows, shown, list(first), output, files=True, required=min_margin))
    if output or report_dir:
        wrote = " and ".join(p for p in (output, report_dir and f"the reports in {report_dir}") if p)
        click.echo(wrote_line(wrote, rows, "files"), err=True)
    exit_on_bugs(rows)
    _exit_if_none_read(rows)


command.params += [p for p in analyze_command.command.params if p.name in SHARED]


def _report_lines(paths: list[Path], reports: list[str | None], options) -> dict:
    """Each report's record of how it was made, by its path: the ``windtunnel report`` line that writes it with the
    batch's ``options`` (the mesh options for a mesh alone)."""
    from ..inputs import MESH_SUFFIXES
    from .report import command_line
    given = {"mach": options.mach, "min_margin": options.min_margin, "max_margin": options.max_margin,
             **options.typed, "paper": options.paper, "motor_specs": options.motors}
    return {report: command_line(path, report, {**(options.mesh if path.suffix.lower() in MESH_SUFFIXES else {}),
                                                **given})
            for path, report in zip(paths, reports) if report is not None}


def _exit_if_none_read(rows: list[dict]) -> None:
    """Exit 2 once the table is out when no file gave a result (each row its error): exit 0 told a script that
    ran a class's files all read in the wrong unit, or with a misspelt option value, that the batch went well."""
    import sys
    if rows and all(row.get("error") and not row.get("verdict") for row in rows):
        what = "the one file could not" if len(rows) == 1 else f"none of the {len(rows)} files could"
        click.echo(f"windtunnel: error: {what} be analysed: see the error in the table", err=True)
        sys.exit(2)


def _say_bare_turbulence(paths: list[Path]) -> None:
    """Each design file's bare [launch] turbulence fraction, said as analyze says it (its gusts are in the
    launch_wind check); a file that cannot be read says so in its own row."""
    from ..inputs.design.launch import launch_turbulence_note
    for path in paths:
        try:
            note = launch_turbulence_note(path)
        except InputError:
            continue
        if note:
            click.echo(f"batch: warning: {note}", err=True)


def _check_mesh_options(paths: list[Path], given: dict) -> None:
    """The mesh options checked once, before the batch: one wrong for every mesh (--density 1.24, --material PLAA)
    was each mesh's row error, exit 0; and given where no file is a mesh, refused as analyze refuses them."""
    if not given:
        return
    from ..inputs import MESH_SUFFIXES
    from ..inputs.mesh.load import checked_options
    if not any(p.suffix.lower() in MESH_SUFFIXES for p in paths):
        option = f"--{next(iter(given))}"
        raise InputError("", option, "applies to mesh input only (.stl, .3mf, .obj, .ply), and no "
                                     "file of this batch is a mesh")
    checked_options("", **given)


def _bare(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
