"""``windtunnel analyze``: the static-stability analysis of a design, mesh or OpenRocket file."""
from __future__ import annotations

import click

from .common import parse_length, resolve_design, to_json


@click.command("analyze")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("--mach", type=click.FloatRange(0.0, 0.95), default=0.3, show_default=True,
              help="Mach number for the fin lift slope (Prandtl–Glauert).")
@click.option("--cg", "cg_text", metavar="X", help='Measured balance point from the nose tip, e.g. "221 mm".')
@click.option("--min-margin", type=float, default=1.0, show_default=True,
              help="Calibers below which the verdict is marginal.")
@click.option("--max-margin", type=float, default=3.0, show_default=True,
              help="Calibers above which the verdict is overstable.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (SI units).")
def command(design, mach, cg_text, min_margin, max_margin, as_json):
    """Analyse DESIGN (default: the bundled Alpha-like example)."""
    from .. import analyze, load
    from ..present import summary
    from ..stability import Thresholds

    path = resolve_design(design)
    rocket = load(path)
    cg = parse_length(cg_text, "--cg", rocket.length_unit)
    result = analyze(rocket, mach=mach, cg=cg, thresholds=Thresholds(0.0, min_margin, max_margin))
    click.echo(to_json(result.to_dict()) if as_json else summary.render(result))
