"""``windtunnel analyze``: the static-stability analysis of a design, mesh or OpenRocket file."""
from __future__ import annotations

import click

from .common import parse_length, resolve_design, to_json

MESH_OPTIONS = ("units", "axis", "nose", "material", "density", "wall", "infill", "mass", "extras")


@click.command("analyze")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("--mach", type=click.FloatRange(0.0, 0.95), default=0.3, show_default=True,
              help="Mach number for the fin lift slope (Prandtl–Glauert).")
@click.option("--cg", "cg_text", metavar="X", help='Measured balance point from the nose tip, e.g. "221 mm".')
@click.option("--alpha", type=click.FloatRange(0.0, 90.0), metavar="DEG",
              help="Also give the CP and normal-force coefficient at this angle of attack.")
@click.option("--min-margin", type=float, default=1.0, show_default=True,
              help="Calibers below which the verdict is marginal.")
@click.option("--max-margin", type=float, default=3.0, show_default=True,
              help="Calibers above which the verdict is overstable.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (SI units).")
@click.option("--units", type=click.Choice(["mm", "cm", "m", "in"]), help="Mesh: the file's length unit.")
@click.option("--axis", type=click.Choice(["x", "y", "z"]), help="Mesh: the rocket's long axis.")
@click.option("--nose", type=click.Choice(["+", "-"]), help="Mesh: the nose is at the + or − end of the axis.")
@click.option("--material", help="Mesh: one material for the whole solid (from the built-in table).")
@click.option("--density", type=click.FloatRange(min=0, min_open=True), help="Mesh: solid density, kg/m³.")
@click.option("--wall", help='Mesh, 3D print: wall (perimeter) thickness, e.g. "1.2 mm".')
@click.option("--infill", type=click.FloatRange(0, 100), help="Mesh, 3D print: infill percentage.")
@click.option("--mass", "mass_text", help='Mesh: measured total mass of the printed/built part, e.g. "85 g".')
@click.option("--with", "extras", type=click.Path(dir_okay=False, exists=True),
              help="Mesh: a TOML file with [[mass]] and [motor] tables for parts the mesh lacks.")
@click.option("--stage", type=click.IntRange(min=1), help="OpenRocket: analyse from this stage up.")
@click.option("--compare", is_flag=True, help="OpenRocket: show OpenRocket's stored CG/CP next to ours.")
@click.option("--rail", "rail_text", metavar="LENGTH", help='Launch rail length for the rail-exit speed and '
              'margin when the design names a motor [default: 1 m], e.g. "36 in".')
def command(design, mach, cg_text, alpha, min_margin, max_margin, as_json, units, axis, nose, material, density,
            wall, infill, mass_text, extras, stage, compare, rail_text):
    """Analyse DESIGN (.toml, .stl or .ork; default: the bundled Alpha-like example)."""
    from .. import analyze, load
    from ..present import summary
    from ..stability import Thresholds

    path = resolve_design(design)
    given = dict(units=units, axis=axis, nose=nose, material=material, density=density, wall=wall,
                 infill=infill, mass=mass_text, extras=extras, stage=stage)
    rocket = load(path, **{k: v for k, v in given.items() if v is not None})
    cg = parse_length(cg_text, "--cg", rocket.length_unit)
    options = {"alpha": alpha} if alpha is not None else {}
    result = analyze(rocket, mach=mach, cg=cg, thresholds=Thresholds(0.0, min_margin, max_margin), **options)
    if compare:
        from ..inputs.ork import compare_with_openrocket
        result = compare_with_openrocket(result)
    if rocket.motor is not None:   # the margin where the rocket is slowest (windtunnel.flight)
        from ..flight.trajectory import add_rail_exit
        from .fly import rail_length
        add_rail_exit(result, rail_length(rail_text), launch_cg=cg)
    click.echo(to_json(result.to_dict()) if as_json else summary.render(result))
