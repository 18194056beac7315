"""Options and helpers shared by the commands."""
from __future__ import annotations

import math
import re
from pathlib import Path

import click

from .. import limits, units
from ..errors import InputError
from ..motor_choice import by_stage
from ..option_rules import CHOICES, SPANS
from ..plain import to_json


class Finite(click.FloatRange):
    """``click.FloatRange`` that also refuses NaN and ±inf (NaN passes every ``<``/``>`` bound check)."""
    name = "number"

    def convert(self, value, param, ctx):
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number.", param, ctx)
        return number

    def _describe_range(self) -> str:
        # click writes an unbounded range as "[x<=None]" in --help
        return "" if self.min is None and self.max is None else super()._describe_range()


class Percent(Finite):
    """A percentage, "20%" or a bare 20, in percent: the sign read as --turbulence reads it (``units.percent``), a
    bare number from 1 up a percentage as there (one below 1 is the caller's: --infill reads 0.2 as 20 %, said)."""
    name = "percentage"

    def convert(self, value, param, ctx):
        if isinstance(value, str):
            try:
                value = units.percent(value)[0]
            except ValueError:
                self.fail(f"expected a percentage such as \"20%\" or 20, got {value!r}", param, ctx)
        return super().convert(value, param, ctx)


class Infill(Percent):
    """--infill: a ``Percent`` by --turbulence's rule: a bare number below 1 is a fraction, 0.2 for 20 % (a slicer's),
    read so and said in a warning; a bare 1 is asked, not read as 1 %: it is a slicer's fraction 1.0 for a solid print
    as surely as a percentage (--turbulence's 1 is 1 %: 100 % is past its range); "1%" is 1 %."""

    def convert(self, value, param, ctx):
        try:
            number, signed = units.percent(value) if isinstance(value, str) else (None, True)
        except ValueError:
            number, signed = None, True
        if not signed and number == 1:
            self.fail(f"{value!r} is 1 %, or a slicer's fraction 1.0 for 100 % (a solid print)?: write \"1%\" or "
                      "100", param, ctx)
        if not signed and 0 < number < 1:
            value, note = units.fraction_said("--infill", value.strip(), number)
            click.echo(f"windtunnel: warning: {note}", err=True)
        return super().convert(value, param, ctx)


class _WithUnit(Finite):
    """A ``Finite`` bare in ``unit`` or with its unit of ``kind`` as ``units.parse`` reads one, in ``unit``; an
    unknown unit refused in one line rather than read as ``unit``."""
    kind, unit = "", ""

    def convert(self, value, param, ctx):
        if isinstance(value, str):
            try:
                value = units.parse(value, self.kind, self.unit)
            except units.UnitError as exc:
                self.fail(str(exc), param, ctx)
        return super().convert(value, param, ctx)


class Calibers(Finite):
    """A stability margin in calibers (body diameters), bare or with its unit ("1.5", "1.5 cal", "1.5 calibers"),
    as the README and the verdicts say it: "1.5 cal" was "not a valid number". A percentage (OpenRocket shows the
    margin in % of the length too) or a length is refused naming the unit taken, not read as calibers."""
    name = "number"
    UNITS = ("cal", "cals", "caliber", "calibers", "calibre", "calibres")

    def convert(self, value, param, ctx):
        if isinstance(value, str):
            text = value.strip()
            # (a comma decimal, "1,5 cal", is left to click's refusal, which says to write 1.5)
            number = re.fullmatch(r"([-+]?[\d.,]+(?:[eE][-+]?\d+)?)\s*([^\d\s.,].*)", text)
            unit = number.group(2).strip().rstrip(".").lower() if number else ""
            if number and unit in self.UNITS:
                value = number.group(1)
            elif number and unit == "%":
                self.fail(f"{value!r} is a percentage of the rocket's length (OpenRocket shows both); the margin here "
                          f"is in calibers (body diameters): give it in calibers, such as \"1.5 cal\"", param, ctx)
            elif number and unit:
                self.fail(f"{value!r}: the margin is in calibers (body diameters), not {unit!r}: give it in calibers, "
                          f"such as \"1.5 cal\"", param, ctx)
        return super().convert(value, param, ctx)


class Seconds(_WithUnit):
    """A time, bare in seconds or with its unit ("5", "5 s", "5 sec", "5000 ms"), in seconds, as the other options
    take their units; an unknown unit ("5 h") refused in one line rather than read as seconds."""
    name, kind, unit = "seconds", "time", "s"

    def convert(self, value, param, ctx):
        bare = _bare(value)
        # milliseconds written bare ("--delay 5000"), asked as a design's "delay = 5000" is (limits.bare_ms_meant)
        if bare is not None and self.min is not None and self.max is not None \
                and (meant := limits.bare_ms_meant(bare, self.min, self.max)):
            self.fail(f"{bare:g} s is outside {self.min:g}–{self.max:g} s; {meant}", param, ctx)
        return super().convert(value, param, ctx)


class Degrees(_WithUnit):
    """An angle in degrees, bare or with its unit ("15", "15°", "15 deg"): `demo --from 15°` was refused as "not a
    valid number"."""
    name, kind, unit = "degrees", "angle", "deg"


class AngleNotRadians(Degrees):
    """As ``Degrees``; a bare fraction that reads as radians (``units.bare_radians``) said on stderr, as ``Tilt``
    does: --high 1.5708 gave "high-α CP (displaced 1.5708°)", the Barrowman CP, without a word."""

    def __init__(self, *args, upto: float = math.pi / 2, **kwargs):
        super().__init__(*args, **kwargs)
        self.upto = upto

    def convert(self, value, param, ctx):
        angle = super().convert(value, param, ctx)
        bare = _bare(value)
        if bare is not None and units.bare_radians(bare, self.upto):
            # as typed: demo's --from is the parameter ``start``
            name = next((o for o in getattr(param, "opts", ()) if o.startswith("--")), "the angle")
            click.echo(f"windtunnel: warning: {name} {bare:g} reads as radians ({bare:g} rad = "
                       f"{math.degrees(bare):.4g}°), but {name} is in degrees: taken as {bare:g}°; give "
                       f"{name} {math.degrees(bare):.3g} if that is meant (\"{bare:g} deg\" keeps it)", err=True)
        return angle


def _bare(value) -> float | None:
    """An angle option's value typed as a bare number, else None (it had a unit: said what it is)."""
    if not isinstance(value, str):
        return None
    try:
        return float(value.strip())
    except ValueError:
        return None


def radians_as_degrees(start: float, stop: float, step: float, option: str, typed: str) -> str | None:
    """A warning when an angle range typed in degrees reads as radians (``units.reads_as_radians``), else None."""
    if not units.reads_as_radians(start, stop, step):
        return None
    meant = f"{math.degrees(start):.4g}:{math.degrees(stop):.4g}:{math.degrees(step):.3g}"
    return (f"{option} {typed} reads as radians ({start:g}–{stop:g} rad is {math.degrees(start):.4g}–"
            f"{math.degrees(stop):.4g}°), but {option} is in degrees: taken as {start:g}–{stop:g}°; "
            f"for the degrees meant give {option} {meant}")


class Tilt(Degrees):
    """A launcher's tilt in degrees, as ``Degrees``; a bare one below 1 said on stderr as reading as radians
    (``limits.radian_tilt_note``: --angle 0.17 flew at 0.17°, not the 9.7° of 0.17 rad, without a word)."""

    def convert(self, value, param, ctx):
        from ..limits import radian_tilt_note
        angle = super().convert(value, param, ctx)
        if (note := radian_tilt_note(_bare(value), f"--{param.name}" if param is not None else "the angle")):
            click.echo(f"windtunnel: warning: {note}", err=True)
        return angle


class MeshUnit(click.Choice):
    """A mesh's length unit, short or spelled out as a design file's ``units`` takes it ("inches" → "in")."""

    def __init__(self):
        super().__init__(list(CHOICES["length_unit"]))

    def convert(self, value, param, ctx):
        try:
            value = units.unit_name(str(value), "length")
        except units.UnitError:
            pass              # click's own message, with the choices
        return super().convert(value, param, ctx)


def input_options(f):
    """The mesh and OpenRocket options of ``windtunnel analyze``, so every input works here too."""
    opts = [
        click.option("--units", type=MeshUnit(), help="Mesh: the file's length unit (\"inches\", \"feet\" too)."),
        click.option("--axis", type=click.Choice(list(CHOICES["axis"]), case_sensitive=False),
                     help="Mesh: the rocket's long axis."),
        click.option("--nose", type=click.Choice(list(CHOICES["nose"])),
                     help="Mesh: the nose is at the + or − end of the axis."),
        click.option("--material", help="Mesh: one material for the whole solid (from the built-in table)."),
        click.option("--density", help='Mesh: solid density, kg/m³, or with its unit ("1.24 g/cm3", "0.045 lb/in3").'),
        click.option("--wall", help='Mesh, 3D print: wall (perimeter) thickness, e.g. "1.2 mm" (a bare number '
                     'is in mm).'),
        click.option("--infill", type=Infill(**SPANS["infill"].click),
                     help='Mesh, 3D print: infill percentage, e.g. "20%" or 20.'),
        click.option("--mass", "mass_text",
                     help='Mesh: the weighed mass of what the mesh shows, e.g. "85 g" (a bare number is in grams; '
                          '--with parts are added).'),
        click.option("--with", "extras", type=click.Path(dir_okay=False, exists=True),
                     help="Mesh: a TOML file with [[mass]] and [motor] tables for parts the mesh lacks."),
        click.option("--stage", type=click.IntRange(**SPANS["stage"].click),
                     help="OpenRocket: analyse from this stage up."),
        click.option("--config", "config", metavar="NAME|N", help="OpenRocket: the motor configuration, by its "
                     "number from 1 or its name [default: the file's default]."),
    ]
    for opt in reversed(opts):
        f = opt(f)
    return f


def as_it_is(rocket) -> str:
    """What a pivot test or flight of an incomplete model is of, for its first line: a part (or what the
    model lacks) is not the whole rocket; a whole mesh whose build is only assumed flies at an assumed CG."""
    only_cg = rocket.assumed_cg is not None and rocket.incomplete == (rocket.assumed_cg.reason,)
    return "as it is, at the CG assumed" if only_cg else "as it is, not of a whole rocket"


def needs_a_body(path, rocket, what: str) -> None:
    """Refuse a mesh that is no body of revolution for ``what`` (a pivot test, a demo, a worksheet)."""
    from ..judging.load import refused
    from ..refusals import no_body
    refused(path, no_body(rocket, what))


def stage_drag_coefficients(specs) -> dict[int, float]:
    """``--cd`` values → {stage number (0: not given) → a measured C_D}: "0.55" or "2=0.62"."""
    from .. import limits
    return {stage: limits.check("drag_coefficient", text, "", "--cd")
            for stage, text in by_stage(specs, "--cd", "CD", "2=0.62").items()}


def paper_option(help: str):
    """``--paper``: A4 or US Letter, in any case ("A4" as "a4"), as the page layouts name them (report_layout)."""
    return click.option("--paper", type=click.Choice(list(CHOICES["paper"]), case_sensitive=False), default="a4",
                        show_default=True, help=help)


def mach_option(default: float | None, help: str):
    """``--mach``: checked against the range the aerodynamics covers (limits.py), as one line on error (None: not
    given, the command works it out)."""
    def check(ctx, param, value):
        from .. import limits
        return value if value is None else limits.check("mach", value, "", "--mach")
    return click.option("--mach", type=float, default=default, show_default=default is not None, callback=check,
                        help=help)


def input_files(path, rocket, *more) -> list:
    """The files a command reads: the design or mesh, the motor file it names, and ``more`` (``--with``, …)."""
    found = [path, *more]
    source = rocket.motor.motor.source if rocket.motor is not None else ""
    if source and not source.startswith("bundled:"):
        found.append(source)
    return found


def check_outputs(inputs, **targets) -> None:
    """Refuse each output option (``{"-o": "x.pdf"}`` given as ``o="x.pdf"``…) that would destroy a file."""
    for option, target in targets.items():
        check_target(("-" if len(option) == 1 else "--") + option.replace("_", "-"), target, inputs)


def engine_options(f):
    """Where a study runs (``windtunnel.studies.engine``): local processes, or an existing Dask cluster."""
    opts = [
        click.option("--workers", type=int, metavar="N", help="Worker processes on this machine [default: one "
                     "per core when the study is long enough to pay for starting them]; 1 runs in this process."),
        click.option("--scheduler", metavar="ADDRESS", help="Run on an existing Dask cluster instead, e.g. "
                     "tcp://10.0.0.5:8786 (its workers need windtunnel installed)."),
        click.option("--timeout", type=Seconds(), default=10.0, show_default=True, metavar="S",
                     help="How long to wait for the --scheduler and its first worker, s."),
    ]
    for opt in reversed(opts):
        f = opt(f)
    return f


def check_target(option: str, target: str | None, inputs=()) -> None:
    """An output may be written: an existing, writable folder, a regular file or a new name, and none of the
    ``inputs`` files (``outputs.check_target``)."""
    if target is not None:
        from ..outputs import check_target as check
        check(target, option, inputs)


PLOT_FORMATS = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def check_plot_format(plot_path: str | None) -> None:
    """``--plot FILE`` names one of the image formats the plots are written in (before any work is done)."""
    if plot_path and Path(plot_path).suffix.lower() not in PLOT_FORMATS:
        raise InputError(plot_path, "--plot", f"unknown image format (use {', '.join(PLOT_FORMATS)})")


def check_table_target(target: str | None, inputs=()) -> None:
    """``-o`` of a study's table: as ``check_target``, and named .csv or .json (a CSV named .xlsx is what a
    spreadsheet then refuses to open)."""
    check_target("-o", target, inputs)
    if target is not None and Path(target).suffix.lower() not in (".csv", ".json"):
        raise InputError(target, "-o", "writes the table as CSV (.csv) or as --json prints it (.json): name the "
                                       "file so")


def write_table(path: str, rows: list[dict], names: list[str], document: dict) -> None:
    """Write a study's table atomically (``check_table_target`` it before the study runs): the ``rows`` as CSV,
    or for a .json name the ``document`` ``--json`` prints."""
    from ..outputs import write_text
    from ..studies.rows import to_csv

    text = to_json(document) + "\n" if path.lower().endswith(".json") else to_csv(rows, names)
    try:
        write_text(path, text)
    except OSError as exc:
        raise InputError(path, "-o", f"cannot write the table: {exc.strerror or exc}") from None


# (warned_checks: a GO whose checks warn, a kg-for-g parachute or a wind limit of 0.5 m/s, is not read as clean)
TABLE_SHOWN = ("motor_configuration", "other_configurations", "ready", "verdict", "failed_checks", "warned_checks",
               "min_margin_cal",
               "launch_margin_cal", "burnout_margin_cal", "wind_margin_cal", "apogee_altitude")


# Left out, a group at a time, of a table that a narrow terminal cannot show whole with its long cells wrapped: the
# detail that the verdict, the failed and warned checks and the smallest margin sum up
NARROW_DROPS = (("apogee_altitude", "burnout_margin_cal", "wind_margin_cal", "launch_margin_cal"),
                ("name", "motor_configuration"))


# With the whole table written to a file, the terminal shows at most this many of a longer one's rows
SHOWN_ROWS = 40


def study_table(rows: list[dict], names: list[str], inputs: list[str], written: str | None = None,
                files: bool = False, required: float = 1.0) -> str:
    """A study's table on the terminal: the ``inputs`` columns, go / no-go, the verdict, the checks that fail
    (why a stable variant is no-go) and warn, the smallest, launch, burnout and in-wind margins (and apogee), and
    any error.
    ``written``: the file the whole table went to (``-o``): of a table longer than SHOWN_ROWS the terminal shows
    its first and last rows and those where go / no-go or the verdict changes, or (``files``: a batch's) every file
    not go (``_shown``), and names a few of the rows each reason of incompleteness holds for. A margin is shown
    as analyze shows it, to two decimals and as many more as keep it on its side of 0 and of ``required`` (the
    table read "0.0001834" and "-0.004968" beside analyze's "-0.00 cal")."""
    from ..sided import nearest
    shown = inputs + [n for n in TABLE_SHOWN if n in names] + ["error"]
    sides = ((0.0, None), (required, "at_least"))

    def fmt(value, name):
        if value is None:
            return ""
        if isinstance(value, float) and math.isnan(value):
            return "—"                # not assessed: an incomplete model's margins
        if isinstance(value, float) and name.endswith("_cal") and name not in inputs:
            return nearest(value, sides, 2)
        return f"{value:.4g}" if isinstance(value, float) else str(value)
    short = written is not None and len(rows) > SHOWN_ROWS
    at = _shown(rows, files) if short else range(len(rows))
    from ..present.text_table import laid_out, terminal_width
    cells: list = []
    gaps = []
    previous = -1
    for i in [*at, len(rows)]:
        if i > previous + 1:   # rows left out
            gaps.append(f"… {i - previous - 1} row{'s' if i - previous > 2 else ''} more in {written} …")
            cells.append(None)
        if i < len(rows):
            cells.append([fmt(rows[i].get(n), n) for n in shown])
        previous = i
    width = terminal_width()   # (a terminal narrower than the rows: their long cells wrapped; -o keeps them whole)
    laid, dropped = laid_out(shown, cells, width, NARROW_DROPS)
    said = iter(gaps)
    lines = [next(said) if line is None else line for line in laid]
    notes = _why_incomplete(rows, 5 if short else None, written if short else None)
    if dropped:
        kept = f"-o {written} keeps" if written else "-o FILE.csv or --json keep"
        notes.insert(0, f"(left out to fit the terminal's {width} characters: {', '.join(dropped)}; {kept} every "
                        "column)")
    if width is not None:
        import textwrap
        notes = [part for note in notes for part in textwrap.wrap(note, width, subsequent_indent="  ")]
    return "\n".join(lines + notes)


def _shown(rows: list[dict], files: bool) -> list[int]:
    """The rows a long table shows (ascending): its first and last few, and the two on either side of each change
    of ``ready``, of the verdict or of a failure (in a one-field sweep: the size it takes to be go, and to be
    overstable), at most SHOWN_ROWS (where those are too many, the first and last rows alone); of a batch's
    ``files``, with its first and last few, every one not go (what needs a look)."""
    end = SHOWN_ROWS // 8
    ends = set(range(end)) | set(range(len(rows) - end, len(rows)))
    if files:
        return sorted(ends | {i for i, row in enumerate(rows) if row.get("ready") != "go"})

    def state(row):
        return row.get("ready"), row.get("verdict"), bool(row.get("error"))
    changes = {j for i in range(1, len(rows)) if state(rows[i]) != state(rows[i - 1]) for j in (i - 1, i)}
    at = sorted(ends | changes)
    if len(at) > SHOWN_ROWS:   # too many changes: the first and last rows alone
        half = SHOWN_ROWS // 2
        at = [*range(half), *range(len(rows) - half, len(rows))]
    return at


def _why_incomplete(rows: list[dict], at_most: int | None = None, written: str | None = None) -> list[str]:
    """Below the table, why each incomplete row is not assessed (a bare mesh's build, a part alone), once per
    reason with the files (or variants) it holds for (``at_most`` of them named, the rest counted): the table
    shows only "incomplete". Of a shortened table (``written``), at most ``at_most`` reasons too: a reason with
    its own numbers (a span read tip to tip, its margin) differs in every variant, 119 lines under a 40-row table."""
    reasons: dict[str, list[str]] = {}
    for row in rows:
        if row.get("incomplete"):
            reasons.setdefault(row["incomplete"], []).append(row.get("file") or f"variant {row.get('variant')}")
    lines = []
    for why, which in reasons.items():
        named = which if at_most is None or len(which) <= at_most else which[:at_most] + [
            f"{len(which) - at_most} more"]
        lines.append(f"incomplete: {', '.join(named)}: {why}")
    if written is not None and at_most is not None and len(lines) > at_most:
        more = len(lines) - at_most
        lines = lines[:at_most] + [f"… {more} more reason{'s' if more > 1 else ''} of incompleteness in {written} …"]
    return lines


def wrote_line(wrote: str, rows: list[dict], noun: str) -> str:
    """What a study says once it has written ``wrote``: its rows (``noun``: "variants", "files"), how many of them
    are go, no-go and incomplete, and how many failed ("wrote s.csv: 10 variants (7 go, 3 no-go), 0 with an
    error")."""
    counts: dict[str, int] = {}
    for row in rows:
        if row.get("ready"):
            counts[row["ready"]] = counts.get(row["ready"], 0) + 1
    ready = ", ".join(f"{counts[k]} {k}" for k in ("go", "no-go", "incomplete") if k in counts)
    failed = sum(1 for row in rows if row.get("error") and not row.get("ready"))
    # (a judged row's error, a batch report not written, said apart: counted in both, "3 files (1 go, 1 no-go),
    # 2 with an error" added up to 4)
    judged = sum(1 for row in rows if row.get("error") and row.get("ready"))
    also = f"; {judged} judged with an error too (see its error column)" if judged else ""
    noun = noun if len(rows) != 1 else noun[:-1]
    return f"wrote {wrote}: {len(rows)} {noun}{f' ({ready})' if ready else ''}, {failed} with an error{also}"


def exit_on_bugs(rows: list[dict]) -> None:
    """Exit 3 (``errors.INTERNAL_ERROR``, as for a bug anywhere) when a study's row holds one of our own errors
    (``studies.rows.failure`` marks them)."""
    import sys

    from ..errors import INTERNAL_ERROR
    bugs = sum(1 for row in rows if str(row.get("error") or "").startswith("internal error"))
    if bugs:
        click.echo(f"windtunnel: {bugs} row(s) hit an internal error (a bug in windtunnel: please report it)",
                   err=True)
        sys.exit(INTERNAL_ERROR)
