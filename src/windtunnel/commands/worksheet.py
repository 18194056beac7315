"""``windtunnel worksheet``: the printable classroom kit for a design (cutout at 1:1, exercises, answers)."""
from __future__ import annotations

import click

from .common import check_outputs, input_files, input_options, needs_a_body, paper_option
from ..judging.load import load_input


@click.command("worksheet")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("-o", "--output", default="worksheet.pdf", show_default=True, type=click.Path(dir_okay=False),
              help="The worksheet PDF.")
@paper_option("Paper size (the cutout is tiled over as many sheets as it needs, at 1:1 on either).")
@click.option("--cg", "cg_text", metavar="X", help='Mesh: its measured balance point from the nose tip, e.g. "255 mm" '
              "(a bare number is in the mesh's unit): its own mass placed so, as fly places it.")
@input_options
def command(design, output, paper, cg_text, **inputs):
    """A printable worksheet for DESIGN (.toml, .stl or .ork; default: the bundled Alpha-like example):
    the side outline at 1:1 to cut from cardboard, the balance point, the pivot-test table, the memo's hand
    trajectory with blanks, plain-words explanations, and an answer page."""
    from ..errors import InputError
    from ..present import worksheet

    if not output.lower().endswith(".pdf"):
        raise InputError(output, "-o", "the worksheet is written as .pdf")
    path, rocket = load_input(design, **inputs)
    needs_a_body(path, rocket, "worksheet")
    given = rocket
    if cg_text is not None:   # a mesh weighed and balanced by the class (a design's CG is its parts')
        from .fly import balanced
        rocket = balanced(path, rocket, cg_text, "the worksheet draws")
    check_outputs(input_files(path, rocket, inputs.get("extras")), o=output)
    from ..judging.day import launch_from
    launch = launch_from(path, {})       # the design's [launch], as fly flies it
    word, said = _judged(path, given, inputs, cg_text)
    no_go = said if word == "no-go" else ""
    # incomplete where the model is not (no motor …): (b) says the model's own reasons where it is
    incomplete = said if word == "incomplete" and not rocket.incomplete else ""
    try:
        sheet = worksheet.write(rocket, output, paper, launch, no_go, incomplete)
    except ValueError as exc:
        raise InputError(str(path), "worksheet", str(exc)) from None
    from ..errors import printable
    if rocket.incomplete:     # as pivot, demo and fly say it: the model as it is (a part is not a whole rocket)
        from .common import as_it_is
        click.echo(f"incomplete — the worksheet of this model {as_it_is(rocket)}: "
                   f"{printable('; '.join(rocket.incomplete), 400)}")
    for said in sheet.slips:   # the answers are of another rocket than meant: as analyze's no-go says it
        click.echo(f"no-go — {printable(said, 600)} The worksheet's answers are of the rocket as the file describes "
                   "it.")
    if sheet.no_go and not sheet.slips:   # the answers' "verdict: stable" is no clearance to fly
        click.echo(f"no-go — {printable(sheet.no_go, 600)} (as analyze judges it; the answer page says so)")
    if sheet.incomplete and not sheet.slips:   # nor is "verdict: overstable" with no motor a judgement of it
        click.echo(f"incomplete — {printable(sheet.incomplete, 600)} (as analyze judges it; the answer page says so)")
    from ..present.report_text import length_text
    from ..present.worksheet import size_doubt
    click.echo(f"wrote {output}: {sheet.pages} pages ({sheet.sheets} cutout sheet"   # (its length: a size slip shows)
               f"{'s' if sheet.sheets != 1 else ''} at 1:1 of its {length_text(rocket.length, rocket.length_unit)}"
               f"{' as guessed' if size_doubt(rocket) else ''}; print at 100 %, \"actual size\")")


def _ready(path, rocket, inputs, cg_text) -> str:
    """analyze's ready line after "NO-GO — " for ``rocket`` as analyze judges it by default (the design's own
    [launch], --cg as given), "" when it is go or incomplete: the answers name the margin's verdict, "stable",
    where a crosswind or the recovery may still make it no-go (tube-fin-rocket.ork: 1.77 cal, NO-GO at 6.9 m/s)."""
    word, said = _judged(path, rocket, inputs, cg_text)
    return said if word == "no-go" else ""


def _judged(path, rocket, inputs, cg_text) -> tuple[str, str]:
    """analyze's ready word for ``rocket`` as ``_ready`` judges it, and its ready line ("" when it is go)."""
    from ..ready_line import headline
    from ..judging.analysis import judged
    result, _ = judged(path, rocket, inputs, cg_text=cg_text)
    return result.ready, headline(result, beside_verdict=True) if result.ready != "go" else ""
